cmake_minimum_required(VERSION 3.16)
project(ompl_aatsipp VERSION 0.1.0 DESCRIPTION "AAt-SIPP for OMPL and flatness-based path following" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OMPL_AATSIPP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(OMPL_AATSIPP_BUILD_EXAMPLES "Build the examples and the aatsipp command-line tool" ON)
option(OMPL_AATSIPP_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(OMPL_AATSIPP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OMPL_AATSIPP_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only; implies OMPL_AATSIPP_SANITIZE)" OFF)
if(OMPL_AATSIPP_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "OMPL_AATSIPP_BUILD_FUZZERS needs clang (libFuzzer), the compiler is ${CMAKE_CXX_COMPILER_ID}: no fuzz targets")
  set(OMPL_AATSIPP_BUILD_FUZZERS OFF)
endif()
if(OMPL_AATSIPP_BUILD_FUZZERS)
  set(OMPL_AATSIPP_SANITIZE ON)
endif()

include(GNUInstallDirs)
include(FeatureSummary)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Installed binaries keep the run path of libraries outside the system's directories (an OMPL
# built into its own prefix); against Debian's packages they get none.
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra -Wpedantic)
if(OMPL_AATSIPP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(OMPL_AATSIPP_BUILD_FUZZERS)
  # Coverage feedback from every library; the fuzz targets themselves add libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(ompl_aatsippDependencies)
find_package(tinyxml2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)

add_subdirectory(control)
add_subdirectory(ompl_aatsipp)
add_subdirectory(online)
add_subdirectory(plugin)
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
if(OMPL_AATSIPP_BUILD_FUZZERS)
  add_subdirectory(fuzz)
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
# The licences: BSD-3-Clause for the project, MIT for the bundled AA-SIPP-m instances.
install(FILES LICENSE README.md CHANGELOG.md DESTINATION "${CMAKE_INSTALL_DOCDIR}")
install(FILES data/aa-sipp-m/LICENSE DESTINATION "${CMAKE_INSTALL_DOCDIR}/aa-sipp-m")

# What a user runs, in share/ompl_aatsipp/: all of data/ (the maps, the demo scenario, the
# AA-SIPP-m instances), the planner configurations, and the numbered examples' sources with a
# CMakeLists.txt that builds them against the installed package and this data.
set(OMPL_AATSIPP_DATA_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/ompl_aatsipp")
install(DIRECTORY data/ DESTINATION "${OMPL_AATSIPP_DATA_INSTALL_DIR}")
install(FILES examples/planner_configs.yaml DESTINATION "${OMPL_AATSIPP_DATA_INSTALL_DIR}")
install(FILES examples/01_plan.cpp examples/02_plan_with_turns.cpp examples/03_track.cpp examples/04_plugin_app.cpp
  examples/planner_configs.yaml DESTINATION "${OMPL_AATSIPP_DATA_INSTALL_DIR}/examples")
install(FILES examples/installed/CMakeLists.txt DESTINATION "${OMPL_AATSIPP_DATA_INSTALL_DIR}/examples")

# API reference of the public headers: cmake --build <build> --target ompl_aatsipp_docs (not in ALL),
# HTML in <build>/docs/api/html. Any Doxygen warning fails the target (and the docs_doxygen test).
# Completeness is not a warning (a getter beside its documented setter needs no text of its own);
# wrong documentation is. File-format tags in comments are shown literally (cmake/DoxygenEscapeTags.pl).
find_package(Doxygen QUIET)
add_feature_info(Doxygen DOXYGEN_FOUND "API reference target ompl_aatsipp_docs")
if(DOXYGEN_FOUND)
  set(DOXYGEN_PROJECT_NAME "ompl_aatsipp")
  set(DOXYGEN_PROJECT_NUMBER "${PROJECT_VERSION}")
  set(DOXYGEN_PROJECT_BRIEF "${PROJECT_DESCRIPTION}")
  set(DOXYGEN_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/docs/api")
  set(DOXYGEN_FILE_PATTERNS "*.h")
  set(DOXYGEN_EXCLUDE_PATTERNS "*/detail/*" "*/src/*")
  set(DOXYGEN_STRIP_FROM_PATH "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}/include")
  set(DOXYGEN_STRIP_FROM_INC_PATH "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}/include")
  set(DOXYGEN_HAVE_DOT NO)
  set(DOXYGEN_QUIET YES)
  set(DOXYGEN_WARN_IF_UNDOCUMENTED NO)
  set(DOXYGEN_WARN_IF_INCOMPLETE_DOC NO)
  set(DOXYGEN_WARN_AS_ERROR FAIL_ON_WARNINGS)
  set(DOXYGEN_INPUT_FILTER "perl ${PROJECT_SOURCE_DIR}/cmake/DoxygenEscapeTags.pl")
  doxygen_add_docs(ompl_aatsipp_docs
    "${PROJECT_SOURCE_DIR}/ompl_aatsipp" "${PROJECT_SOURCE_DIR}/control" "${PROJECT_SOURCE_DIR}/online" "${PROJECT_SOURCE_DIR}/plugin"
    "${PROJECT_BINARY_DIR}/include/ompl_aatsipp/Version.h"
    COMMENT "Doxygen: API reference in ${CMAKE_CURRENT_BINARY_DIR}/docs/api/html")
endif()

include(ompl_aatsippPackaging)

feature_summary(WHAT ENABLED_FEATURES DISABLED_FEATURES PACKAGES_FOUND)
