add_aatsipp_test(test_safe_intervals SOURCES test_SafeIntervals.cpp LIBS ompl_aatsipp::ompl_aatsipp)
add_aatsipp_test(test_aatsipp SOURCES test_AATSIPP.cpp LIBS ompl_aatsipp::ompl_aatsipp)
