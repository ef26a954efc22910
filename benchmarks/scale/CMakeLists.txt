# The scale study and the termination-latency benchmark (docs/scale.md, docs/hardening.md).
add_executable(ompl_aatsipp_scale_study scale_study.cpp)
target_link_libraries(ompl_aatsipp_scale_study PRIVATE ompl_aatsipp::ompl_aatsipp CLI11::CLI11)

add_executable(ompl_aatsipp_termination_latency termination_latency.cpp)
target_link_libraries(ompl_aatsipp_termination_latency PRIVATE ompl_aatsipp::ompl_aatsipp CLI11::CLI11)
