find_package(CLI11 REQUIRED)

# The command-line tool: one file per subcommand, the options they share, and the steps they chain.
add_executable(aatsipp aatsipp/main.cpp aatsipp/Options.cpp aatsipp/Steps.cpp
  aatsipp/plan.cpp aatsipp/verify.cpp aatsipp/execute.cpp aatsipp/run.cpp aatsipp/render.cpp aatsipp/generate.cpp
  aatsipp/prioritized.cpp aatsipp/RunOnline.cpp)
target_link_libraries(aatsipp PRIVATE ompl_aatsipp::ompl_aatsipp ompl_aatsipp::io ompl_aatsipp::control ompl_aatsipp::render
  ompl_aatsipp::online CLI11::CLI11)
install(TARGETS aatsipp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

foreach(example 01_plan 02_plan_with_turns 03_track)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE ompl_aatsipp::ompl_aatsipp ompl_aatsipp::control)
  target_compile_definitions(example_${example} PRIVATE OMPL_AATSIPP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endforeach()
target_link_libraries(example_03_track PRIVATE ompl_aatsipp::io)

# 04 is written against OMPL and plugin/PlannerPlugin.h only: it loads the planner plugin at run time.
add_executable(example_04_plugin_app 04_plugin_app.cpp)
target_link_libraries(example_04_plugin_app PRIVATE ompl_aatsipp::plugin_interface)
add_dependencies(example_04_plugin_app ompl_aatsipp_planner_plugin)
