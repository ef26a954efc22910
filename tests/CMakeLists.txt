include(GoogleTest)
set(OMPL_AATSIPP_DATA_DIR "${PROJECT_SOURCE_DIR}/data")

# add_aatsipp_test(name SOURCES ... LIBS ...): one GoogleTest executable, each TEST a ctest entry.
function(add_aatsipp_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE OMPL_AATSIPP_DATA_DIR="${OMPL_AATSIPP_DATA_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

add_subdirectory(ompl_aatsipp)
add_subdirectory(io)
add_subdirectory(control)
