# The OMPL Benchmark pipeline end to end: ompl_aatsipp_benchmark on a small set, OMPL's own
# ompl_benchmark_statistics into SQLite, then checks of the database (and the PDF of plots when
# matplotlib is there).
if(OMPL_AATSIPP_BUILD_BENCHMARKS)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  find_program(OMPL_BENCHMARK_STATISTICS ompl_benchmark_statistics)
  if(NOT OMPL_BENCHMARK_STATISTICS)
    set(OMPL_BENCHMARK_STATISTICS ompl_benchmark_statistics)  # the test says it is missing (Debian package ompl-demos)
  endif()
  add_test(NAME benchmark_statistics_pipeline
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_benchmark_pipeline.py
      --benchmark $<TARGET_FILE:ompl_aatsipp_benchmark>
      --statistics ${OMPL_BENCHMARK_STATISTICS}
      --work-dir ${CMAKE_CURRENT_BINARY_DIR}/benchmark_pipeline)
  set_tests_properties(benchmark_statistics_pipeline PROPERTIES TIMEOUT 120 LABELS benchmarks)
endif()

# The per-query table on 3 tasks among 16 obstacles, with the one-planner mode: its tables, plans
# verified, and the one-planner sums (no timing is checked: the targets are read from full runs).
if(OMPL_AATSIPP_BUILD_BENCHMARKS)
  add_test(NAME query_table_tables
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_query_table.py
      --query-table $<TARGET_FILE:ompl_aatsipp_query_table>)
  set_tests_properties(query_table_tables PROPERTIES TIMEOUT 120 LABELS benchmarks)
endif()

# The side-by-side benchmark against AA-SIPP-m (benchmarks/peer/compare_aasippm.py) on 3 tasks of
# each family among 6 obstacles: with the peer's executable in OMPL_AATSIPP_PEER_AASIPPM
# (scripts/ci-peer.sh builds it) every table row is recomputed from the CSV; without it, the skip
# path and the refusals. No timing is checked.
if(OMPL_AATSIPP_BUILD_BENCHMARKS AND OMPL_AATSIPP_BUILD_EXAMPLES)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_test(NAME peer_comparison
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_peer_comparison.py
      --harness ${PROJECT_SOURCE_DIR}/benchmarks/peer/compare_aasippm.py
      --aatsipp $<TARGET_FILE:aatsipp>
      --work-dir ${CMAKE_CURRENT_BINARY_DIR}/peer_comparison)
  set_tests_properties(peer_comparison PROPERTIES TIMEOUT 900 LABELS benchmarks)
endif()

# The paper runner's Table 2 for AA-SIPP-m's own plans on 3 tasks among 6 obstacles, with the
# peer's executable in OMPL_AATSIPP_PEER_AASIPPM (scripts/ci-peer.sh); without it, the refusal of a
# missing executable only, then skipped.
if(OMPL_AATSIPP_BUILD_BENCHMARKS)
  add_test(NAME paper_peer_plans
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_paper_peer_plans.py
      --runner $<TARGET_FILE:ompl_aatsipp_paper_experiment>
      --work-dir ${CMAKE_CURRENT_BINARY_DIR}/paper_peer_plans)
  set_tests_properties(paper_peer_plans PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 LABELS benchmarks)
endif()
