# --shard I/N parsing and the shard record files (benchmarks/Shard.h).
if(OMPL_AATSIPP_BUILD_BENCHMARKS)
  add_aatsipp_test(test_shard SOURCES test_Shard.cpp LIBS ompl_aatsipp_shard)
endif()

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
      --work-dir ${CMAKE_CURRENT_BINARY_DIR}/benchmark_pipeline
      --ompl-version ${OMPL_AATSIPP_FOUND_OMPL_VERSION})
  set_tests_properties(benchmark_statistics_pipeline PROPERTIES TIMEOUT 120 LABELS benchmarks
    FIXTURES_SETUP benchmark_db)

  # OMPL's own plots of those logs: ompl_benchmark_statistics -p writes the PDF (needs python3-matplotlib).
  add_test(NAME benchmark_statistics_plots
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_benchmark_plots.py
      --statistics ${OMPL_BENCHMARK_STATISTICS}
      --logs-dir ${CMAKE_CURRENT_BINARY_DIR}/benchmark_pipeline/logs
      --work-dir ${CMAKE_CURRENT_BINARY_DIR}/benchmark_plots)
  set_tests_properties(benchmark_statistics_plots PROPERTIES TIMEOUT 120 LABELS benchmarks
    FIXTURES_REQUIRED benchmark_db)

  # Planner Arena (Debian's ompl-plannerarena) serving that database through scripts/plannerarena.sh,
  # read back from headless Chromium. Installs R on its first run (hence the timeout), then takes
  # about a minute; skips (77) only when R cannot be installed.
  find_program(OMPL_AATSIPP_CHROMIUM NAMES chromium chromium-browser)
  if(NOT OMPL_AATSIPP_CHROMIUM)
    set(OMPL_AATSIPP_CHROMIUM chromium)  # the test fails naming it (Debian package chromium, scripts/setup.sh)
  endif()
  add_test(NAME plannerarena_serves_benchmark_db
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_plannerarena.py
      --script ${PROJECT_SOURCE_DIR}/scripts/plannerarena.sh
      --db ${CMAKE_CURRENT_BINARY_DIR}/benchmark_pipeline/benchmark.db
      --chromium ${OMPL_AATSIPP_CHROMIUM}
      --work-dir ${CMAKE_CURRENT_BINARY_DIR}/plannerarena
      --screenshot ${CMAKE_CURRENT_BINARY_DIR}/plannerarena/plannerarena.png)
  add_test(NAME plannerarena_script_refuses_bad_input
    COMMAND ${CMAKE_COMMAND} -DSCRIPT=${PROJECT_SOURCE_DIR}/scripts/plannerarena.sh
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/plannerarena_refusals -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckPlannerArenaRefusals.cmake)
  set_tests_properties(plannerarena_script_refuses_bad_input PROPERTIES TIMEOUT 60 LABELS "benchmarks;plannerarena"
    PASS_REGULAR_EXPRESSION "plannerarena.sh refuses bad input")
  set_tests_properties(plannerarena_serves_benchmark_db PROPERTIES TIMEOUT 720 LABELS "benchmarks;plannerarena"
    FIXTURES_REQUIRED benchmark_db SKIP_RETURN_CODE 77)
endif()

# ST-RRT* side by side with AAt-SIPP (3 tasks, 0.3 s): its rows in each task's log and in the
# database. Only against an OMPL that has ST-RRT*; otherwise the program must refuse the name.
if(OMPL_AATSIPP_BUILD_BENCHMARKS)
  include(${PROJECT_SOURCE_DIR}/cmake/OmplStrrtStar.cmake)
  if(OMPL_AATSIPP_HAVE_STRRTSTAR)
    add_test(NAME benchmark_strrtstar_side_by_side
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_strrtstar_benchmark.py
        --benchmark $<TARGET_FILE:ompl_aatsipp_benchmark>
        --statistics ${OMPL_BENCHMARK_STATISTICS}
        --work-dir ${CMAKE_CURRENT_BINARY_DIR}/benchmark_strrtstar)
    set_tests_properties(benchmark_strrtstar_side_by_side PROPERTIES TIMEOUT 120 LABELS benchmarks)
  else()
    add_test(NAME benchmark_refuses_strrtstar_without_it
      COMMAND $<TARGET_FILE:ompl_aatsipp_benchmark> --tasks 1 --planners ST-RRT*
        --output ${CMAKE_CURRENT_BINARY_DIR}/benchmark_no_strrtstar)
    set_tests_properties(benchmark_refuses_strrtstar_without_it PROPERTIES LABELS benchmarks
      PASS_REGULAR_EXPRESSION "planner 'ST-RRT\\*' is not built: OMPL [0-9.]+ has no STRRTstar")
  endif()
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

# The online study's --dive-window: inf (its default, the whole bound) runs; a negative or NaN
# window is refused with exit 2.
if(OMPL_AATSIPP_BUILD_BENCHMARKS)
  add_test(NAME online_study_takes_an_infinite_dive_window
    COMMAND ompl_aatsipp_online_study --dive-window inf --tasks 1 --seeds 1 --a-max 15 --disturbance noise:0.05
      --output ${CMAKE_CURRENT_BINARY_DIR}/online_dive_window)
  set_tests_properties(online_study_takes_an_infinite_dive_window PROPERTIES LABELS benchmarks
    PASS_REGULAR_EXPRESSION "1 tasks x 1 seeds")
  foreach(window -1 nan)
    string(MAKE_C_IDENTIFIER "${window}" name)
    add_test(NAME online_study_refuses_dive_window_${name}
      COMMAND sh -c "\"$0\" \"$@\"; echo \"exit code $?\"" $<TARGET_FILE:ompl_aatsipp_online_study> --dive-window ${window}
        --output ${CMAKE_CURRENT_BINARY_DIR}/online_dive_window_refused)
    set_tests_properties(online_study_refuses_dive_window_${name} PROPERTIES LABELS benchmarks
      PASS_REGULAR_EXPRESSION "--dive-window: ${window} is not a number of seconds >= 0.*exit code 2")
  endforeach()
endif()

# --shard I/N and --merge of every runner that sweeps a grid, on one machine: the merged results
# equal one run except their timings (benchmarks/compare_results.py), bad shards and merges are
# refused with exit 2. The peer comparison's shards run when OMPL_AATSIPP_PEER_AASIPPM is set.
if(OMPL_AATSIPP_BUILD_BENCHMARKS AND OMPL_AATSIPP_BUILD_EXAMPLES)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_test(NAME benchmark_shards_merge
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_shards.py
      --paper $<TARGET_FILE:ompl_aatsipp_paper_experiment>
      --online $<TARGET_FILE:ompl_aatsipp_online_study>
      --benchmark $<TARGET_FILE:ompl_aatsipp_benchmark>
      --aatsipp $<TARGET_FILE:aatsipp>
      --statistics ${OMPL_BENCHMARK_STATISTICS}
      --harness ${PROJECT_SOURCE_DIR}/benchmarks/peer/compare_aasippm.py
      --compare ${PROJECT_SOURCE_DIR}/benchmarks/compare_results.py
      --db-script ${PROJECT_SOURCE_DIR}/scripts/slurm/benchmark-db.sh
      --work-dir ${CMAKE_CURRENT_BINARY_DIR}/shards)
  set_tests_properties(benchmark_shards_merge PROPERTIES TIMEOUT 600 LABELS "benchmarks;shards")

  # The same on a real Slurm: a one-node cluster started by the test itself (scripts/ci-slurm.sh,
  # which .ci/run calls; it installs slurm-wlm and munge when missing). Skipped unless
  # OMPL_AATSIPP_TEST_SLURM=1: `OMPL_AATSIPP_TEST_SLURM=1 ctest -L slurm`.
  add_test(NAME slurm_array_merge COMMAND ${PROJECT_SOURCE_DIR}/scripts/ci-slurm.sh --ctest ${PROJECT_BINARY_DIR})
  set_tests_properties(slurm_array_merge PROPERTIES TIMEOUT 300 LABELS "slurm;benchmarks" SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()
