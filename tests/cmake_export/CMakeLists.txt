# The installed package from the outside: cmake --install of this (already built) tree into a
# temporary prefix, then the consumer project in consumer/ configured, built and run against it.
# A sanitized tree's static libraries need the consumer built with the same sanitizers.
set(consumer_flags "")
if(OMPL_AATSIPP_SANITIZE)
  set(consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME cmake_export_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DCONFIG=$<CONFIG> -DDATA_DIR=${PROJECT_SOURCE_DIR}/data
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -DWITH_CLI=$<TARGET_EXISTS:aatsipp>
    "-DCONSUMER_FLAGS=${consumer_flags}" -P ${CMAKE_CURRENT_SOURCE_DIR}/RunConsumer.cmake)
set_tests_properties(cmake_export_consumer PROPERTIES LABELS cmake_export TIMEOUT 300)
