# libFuzzer targets: one per input reader, one for the planner and one for the executor (docs/hardening.md). Included
# only with clang and OMPL_AATSIPP_BUILD_FUZZERS=ON, which also instruments every library of the
# build for coverage and turns on ASan and UBSan (top-level CMakeLists.txt).
set(OMPL_AATSIPP_FUZZ_TARGETS aasippm_xml movingai_map ros_map_pgm scenario_json plan_json planner executor)
foreach(name IN LISTS OMPL_AATSIPP_FUZZ_TARGETS)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ompl_aatsipp::io ompl_aatsipp::ompl_aatsipp ompl_aatsipp::control)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  if(OMPL_AATSIPP_BUILD_TESTS)
    # Replays the seed corpus and every input a past run found (-runs=0: load, execute, stop).
    set(dirs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
      list(APPEND dirs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
    add_test(NAME fuzz_${name}_replay COMMAND fuzz_${name} -runs=0 ${dirs})
    set_tests_properties(fuzz_${name}_replay PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
endforeach()
