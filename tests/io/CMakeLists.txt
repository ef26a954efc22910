add_aatsipp_test(test_io_aasippm SOURCES test_AASippM.cpp LIBS ompl_aatsipp::io)
add_aatsipp_test(test_io_movingai SOURCES test_MovingAi.cpp LIBS ompl_aatsipp::io)
add_aatsipp_test(test_io_json SOURCES test_Json.cpp LIBS ompl_aatsipp::io)
add_aatsipp_test(test_io_load_scenario SOURCES test_LoadScenario.cpp LIBS ompl_aatsipp::io)
