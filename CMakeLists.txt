cmake_minimum_required(VERSION 3.16)
project(ompl_aatsipp VERSION 0.1.0 DESCRIPTION "AAt-SIPP for OMPL and flatness-based path following" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OMPL_AATSIPP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(OMPL_AATSIPP_BUILD_EXAMPLES "Build the examples and the aatsipp command-line tool" ON)
option(OMPL_AATSIPP_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(OMPL_AATSIPP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(GNUInstallDirs)
include(FeatureSummary)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra -Wpedantic)
if(OMPL_AATSIPP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(ompl_aatsippDependencies)
find_package(tinyxml2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(control)
add_subdirectory(ompl_aatsipp)
if(OMPL_AATSIPP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(OMPL_AATSIPP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(OMPL_AATSIPP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()

# Installed package: find_package(ompl_aatsipp) gives ompl_aatsipp::ompl_aatsipp, ::io and ::control.
include(CMakePackageConfigHelpers)
set(OMPL_AATSIPP_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/ompl_aatsipp")
install(EXPORT ompl_aatsippTargets NAMESPACE ompl_aatsipp:: DESTINATION "${OMPL_AATSIPP_CMAKE_DIR}")
configure_package_config_file(cmake/ompl_aatsippConfig.cmake.in "${CMAKE_CURRENT_BINARY_DIR}/ompl_aatsippConfig.cmake"
  INSTALL_DESTINATION "${OMPL_AATSIPP_CMAKE_DIR}")
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/ompl_aatsippConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/ompl_aatsippConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/ompl_aatsippConfigVersion.cmake"
  cmake/ompl_aatsippDependencies.cmake DESTINATION "${OMPL_AATSIPP_CMAKE_DIR}")

feature_summary(WHAT ENABLED_FEATURES DISABLED_FEATURES PACKAGES_FOUND)
