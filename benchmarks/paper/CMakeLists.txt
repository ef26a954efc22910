# The paper's experiment: Tables 1 and 2 and the failure analysis (docs/paper-reproduction.md).
find_package(CLI11 REQUIRED)
add_executable(ompl_aatsipp_paper_experiment paper_experiment.cpp Experiment.cpp PeerPlans.cpp Report.cpp ShardRecords.cpp)
target_link_libraries(ompl_aatsipp_paper_experiment PRIVATE ompl_aatsipp::ompl_aatsipp ompl_aatsipp::io ompl_aatsipp::control
  ompl_aatsipp::render ompl_aatsipp_shard CLI11::CLI11 Threads::Threads)
target_compile_definitions(ompl_aatsipp_paper_experiment PRIVATE OMPL_AATSIPP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
