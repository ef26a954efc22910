add_aatsipp_test(test_online_disturbance SOURCES test_Disturbance.cpp LIBS ompl_aatsipp::online)
add_aatsipp_test(test_online_world_sensor SOURCES test_WorldSensor.cpp LIBS ompl_aatsipp::online)
add_aatsipp_test(test_online_predictor SOURCES test_Predictor.cpp LIBS ompl_aatsipp::online)
add_aatsipp_test(test_online_executor SOURCES test_OnlineExecutor.cpp LIBS ompl_aatsipp::online)
