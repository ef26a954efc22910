# The robustness study in closed loop (docs/online.md).
find_package(CLI11 REQUIRED)
add_executable(ompl_aatsipp_online_study online_study.cpp)
target_link_libraries(ompl_aatsipp_online_study PRIVATE ompl_aatsipp::online ompl_aatsipp::io ompl_aatsipp_shard CLI11::CLI11 Threads::Threads)
target_compile_definitions(ompl_aatsipp_online_study PRIVATE OMPL_AATSIPP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
