# Selecting planners by name: the registry, the planner_configs reader, the plugin, and the
# plugin application end to end (load, select by name, plan, OMPL Benchmark, OMPL's statistics).
set(OMPL_AATSIPP_EXAMPLES_DIR "${PROJECT_SOURCE_DIR}/examples")

add_aatsipp_test(test_planner_registry SOURCES test_PlannerRegistry.cpp LIBS ompl_aatsipp::ompl_aatsipp)
add_aatsipp_test(test_planner_config SOURCES test_PlannerConfig.cpp LIBS ompl_aatsipp::ompl_aatsipp)
target_compile_definitions(test_planner_registry PRIVATE OMPL_AATSIPP_EXAMPLES_DIR="${OMPL_AATSIPP_EXAMPLES_DIR}")
target_compile_definitions(test_planner_config PRIVATE OMPL_AATSIPP_EXAMPLES_DIR="${OMPL_AATSIPP_EXAMPLES_DIR}")

# Knows the plugin through its interface header only, as an application does (and the generated
# Version.h, which declares nothing the test links).
add_aatsipp_test(test_planner_plugin SOURCES test_PlannerPlugin.cpp LIBS ompl_aatsipp::plugin_interface)
target_include_directories(test_planner_plugin PRIVATE ${PROJECT_BINARY_DIR}/include)
add_dependencies(test_planner_plugin ompl_aatsipp_planner_plugin)
target_compile_definitions(test_planner_plugin PRIVATE
  OMPL_AATSIPP_PLUGIN_PATH="$<TARGET_FILE:ompl_aatsipp_planner_plugin>"
  OMPL_AATSIPP_EXAMPLES_DIR="${OMPL_AATSIPP_EXAMPLES_DIR}")

if(TARGET example_04_plugin_app)
  set(log "${CMAKE_CURRENT_BINARY_DIR}/plugin_app_benchmark.log")
  add_test(NAME plugin_app_select_plan_benchmark
    COMMAND example_04_plugin_app $<TARGET_FILE:ompl_aatsipp_planner_plugin> "${OMPL_AATSIPP_EXAMPLES_DIR}/planner_configs.yaml"
      AATSIPPkConfigInflated "${PROJECT_SOURCE_DIR}/data/warehouse-demo.json" --benchmark "${log}" --runs 2 --time 5)
  set_tests_properties(plugin_app_select_plan_benchmark PROPERTIES
    LABELS plugin_app FIXTURES_SETUP plugin_app_log TIMEOUT 120
    FAIL_REGULAR_EXPRESSION "Error:|Warning:"
    PASS_REGULAR_EXPRESSION "config:   AATSIPPkConfigInflated \\(type geometric::AATSIPP\\)\nstatus:   Exact solution\npath:     [0-9]+ states, dimension 4.*benchmark: 4 configurations x 2 runs written")
  # The log as OMPL's own tools read it: ompl_benchmark_statistics -> SQLite.
  add_test(NAME plugin_app_benchmark_statistics
    COMMAND ${CMAKE_COMMAND} -DLOG=${log} -DDB=${CMAKE_CURRENT_BINARY_DIR}/plugin_app_benchmark.db -DEXPECTED_RUNS=8
      "-DEXPECTED_PLANNERS=AATSIPPkConfigDefault;AATSIPPkConfigInflated;AASIPPkConfigDefault;SIPPkConfigDefault"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckBenchmarkLog.cmake")
  set_tests_properties(plugin_app_benchmark_statistics PROPERTIES
    LABELS plugin_app FIXTURES_REQUIRED plugin_app_log TIMEOUT 120 SKIP_REGULAR_EXPRESSION "SKIP:")
endif()
