add_aatsipp_test(test_control_three_phase_profile SOURCES test_ThreePhaseProfile.cpp LIBS ompl_aatsipp::control)
add_aatsipp_test(test_control_segment_reference SOURCES test_SegmentReference.cpp LIBS ompl_aatsipp::control)
add_aatsipp_test(test_control_tracker SOURCES test_Tracker.cpp LIBS ompl_aatsipp::control)
add_aatsipp_test(test_control_execution_report SOURCES test_ExecutionReport.cpp LIBS ompl_aatsipp::control)
add_aatsipp_test(test_control_collision_check SOURCES test_CollisionCheck.cpp LIBS ompl_aatsipp::control)
add_aatsipp_test(test_control_params SOURCES test_Params.cpp LIBS ompl_aatsipp::control)
# nlohmann-json only reads the JSON back in the test; the library writes it by hand.
add_aatsipp_test(test_control_report_writer SOURCES test_ReportWriter.cpp LIBS ompl_aatsipp::control nlohmann_json::nlohmann_json)
add_aatsipp_test(test_control_tracking_error_bound SOURCES test_TrackingErrorBound.cpp LIBS ompl_aatsipp::control)
