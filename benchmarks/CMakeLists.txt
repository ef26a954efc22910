# Benchmarks: OMPL Benchmark runs, Google Benchmark micro benchmarks, the per-query table
# (docs/benchmarks.md), and the paper reproduction in paper/.
find_package(Threads REQUIRED)
find_package(CLI11 REQUIRED)

add_library(ompl_aatsipp_benchmark_support STATIC BenchmarkSupport.cpp)
target_link_libraries(ompl_aatsipp_benchmark_support PUBLIC ompl_aatsipp::ompl_aatsipp PRIVATE ompl_aatsipp::io)
target_compile_definitions(ompl_aatsipp_benchmark_support PRIVATE OMPL_AATSIPP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# --shard I/N and --merge of the runners that sweep a grid (docs/cluster.md).
add_library(ompl_aatsipp_shard STATIC Shard.cpp)
target_include_directories(ompl_aatsipp_shard PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ompl_aatsipp_shard PRIVATE ompl_aatsipp::io)
target_compile_features(ompl_aatsipp_shard PUBLIC cxx_std_17)

add_executable(ompl_aatsipp_benchmark ompl_benchmark.cpp)
target_link_libraries(ompl_aatsipp_benchmark PRIVATE ompl_aatsipp_benchmark_support ompl_aatsipp_shard ompl_aatsipp::io CLI11::CLI11
  Threads::Threads)

# ST-RRT* exists from OMPL 1.6 on: compiled into the OMPL Benchmark program only when the OMPL found has it.
include(${PROJECT_SOURCE_DIR}/cmake/OmplStrrtStar.cmake)
if(OMPL_AATSIPP_HAVE_STRRTSTAR)
  message(STATUS "OMPL ${OMPL_AATSIPP_FOUND_OMPL_VERSION} has ST-RRT*: ompl_aatsipp_benchmark runs it")
  target_sources(ompl_aatsipp_benchmark PRIVATE SpaceTimeRrtStar.cpp)
  target_compile_definitions(ompl_aatsipp_benchmark PRIVATE OMPL_AATSIPP_HAVE_STRRTSTAR)
else()
  message(STATUS "OMPL ${OMPL_AATSIPP_FOUND_OMPL_VERSION} has no ST-RRT* (OMPL 1.6 and later): ompl_aatsipp_benchmark runs without it")
endif()

add_executable(ompl_aatsipp_query_table query_table.cpp)
target_link_libraries(ompl_aatsipp_query_table PRIVATE ompl_aatsipp_benchmark_support ompl_aatsipp::io CLI11::CLI11)

add_executable(ompl_aatsipp_micro_benchmarks micro_benchmarks.cpp)
target_link_libraries(ompl_aatsipp_micro_benchmarks PRIVATE ompl_aatsipp_benchmark_support ompl_aatsipp::control
  benchmark::benchmark)

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/paper/CMakeLists.txt")
  add_subdirectory(paper)
endif()
add_subdirectory(scale)
add_subdirectory(online)
