# The numbered examples as a project of their own, built against the installed ompl_aatsipp and
# run on the data installed beside them (share/ompl_aatsipp/). Copy this folder anywhere:
#   cmake -S <prefix>/share/ompl_aatsipp/examples -B build-examples && cmake --build build-examples
#   build-examples/example_03_track
# The data folder defaults to the one above this file; -DOMPL_AATSIPP_DATA_DIR=... points elsewhere.
cmake_minimum_required(VERSION 3.16)
project(ompl_aatsipp_examples LANGUAGES CXX)

find_package(ompl_aatsipp 0.1 REQUIRED)
get_filename_component(default_data_dir "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
set(OMPL_AATSIPP_DATA_DIR "${default_data_dir}" CACHE PATH "the folder with warehouse-demo.json and aa-sipp-m/")
if(NOT EXISTS "${OMPL_AATSIPP_DATA_DIR}/aa-sipp-m/all_in_one_example.xml")
  message(FATAL_ERROR "OMPL_AATSIPP_DATA_DIR=${OMPL_AATSIPP_DATA_DIR} has no aa-sipp-m/all_in_one_example.xml")
endif()

foreach(example 01_plan 02_plan_with_turns 03_track)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE ompl_aatsipp::ompl_aatsipp ompl_aatsipp::control)
  target_compile_definitions(example_${example} PRIVATE OMPL_AATSIPP_DATA_DIR="${OMPL_AATSIPP_DATA_DIR}")
endforeach()
target_link_libraries(example_03_track PRIVATE ompl_aatsipp::io)

# 04 uses OMPL and the plugin interface only; the plugin is loaded from the path given on its command line
# ($<TARGET_FILE:ompl_aatsipp::planner_plugin>, printed below).
add_executable(example_04_plugin_app 04_plugin_app.cpp)
target_link_libraries(example_04_plugin_app PRIVATE ompl_aatsipp::plugin_interface)
get_target_property(plugin_location ompl_aatsipp::planner_plugin LOCATION)
message(STATUS "the planner plugin: ${plugin_location}")
