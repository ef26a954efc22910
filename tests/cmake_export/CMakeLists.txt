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

# The installed package refuses another OMPL than its own, the build one outside 1.5 to 2.x.
# A second OMPL installed on the machine is tried as well: Debian's when the build uses another.
set(other_ompl_default "")
if(NOT ompl_DIR STREQUAL "/usr/share/ompl/cmake" AND EXISTS "/usr/share/ompl/cmake/omplConfig.cmake")
  set(other_ompl_default "/usr/share/ompl/cmake")
endif()
set(OMPL_AATSIPP_TEST_OTHER_OMPL_DIR "${other_ompl_default}" CACHE PATH
  "Config directory of an OMPL other than the build's, for the test cmake_export_refuses_other_ompl")
add_test(NAME cmake_export_refuses_other_ompl
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DPROJECT_SOURCE=${PROJECT_SOURCE_DIR} -DCONFIG=$<CONFIG>
    -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -DBUILT_OMPL=${OMPL_AATSIPP_FOUND_OMPL_VERSION}
    -DOTHER_OMPL_DIR=${OMPL_AATSIPP_TEST_OTHER_OMPL_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/RefuseOtherOmpl.cmake)
set_tests_properties(cmake_export_refuses_other_ompl PROPERTIES LABELS cmake_export TIMEOUT 300)
