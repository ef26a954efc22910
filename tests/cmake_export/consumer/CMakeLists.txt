# A project of its own that uses the installed package, as a user's would.
cmake_minimum_required(VERSION 3.16)
project(ompl_aatsipp_consumer LANGUAGES CXX)

find_package(ompl_aatsipp 0.1 REQUIRED)

# The version file refuses what this package is not.
find_package(ompl_aatsipp 99 QUIET)
if(ompl_aatsipp_FOUND)
  message(FATAL_ERROR "find_package(ompl_aatsipp 99) succeeded against version ${ompl_aatsipp_VERSION}")
endif()
find_package(ompl_aatsipp 0.1 REQUIRED)

foreach(target ompl_aatsipp::ompl_aatsipp ompl_aatsipp::control ompl_aatsipp::io ompl_aatsipp::render
               ompl_aatsipp::planner_plugin ompl_aatsipp::plugin_interface)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "the installed package has no ${target}")
  endif()
endforeach()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ompl_aatsipp::ompl_aatsipp ompl_aatsipp::control ompl_aatsipp::plugin_interface)
target_compile_definitions(consumer PRIVATE PLANNER_PLUGIN="$<TARGET_FILE:ompl_aatsipp::planner_plugin>")

# docs/user-guide.md's first plan, verbatim.
add_executable(first_plan first_plan.cpp)
target_link_libraries(first_plan PRIVATE ompl_aatsipp::ompl_aatsipp ompl_aatsipp::io)
