# The online executor: closed-loop execution with replanning. World (the true motion), Sensor,
# Predictor (the robot's belief), Replanner (AATSIPP through the OMPL API) and the loop that
# ties them to the tracker. Uses the planner and the control library; neither depends on it.
add_library(ompl_aatsipp_online
  src/Disturbance.cpp
  src/Conditions.cpp
  src/World.cpp
  src/Sensor.cpp
  src/Predictor.cpp
  src/Replanner.cpp
  src/OnlineResult.cpp
  src/OnlineExecutor.cpp
  src/PlanMonitor.cpp
  src/ResultJson.cpp
)
add_library(ompl_aatsipp::online ALIAS ompl_aatsipp_online)
set_target_properties(ompl_aatsipp_online PROPERTIES
  EXPORT_NAME online
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_features(ompl_aatsipp_online PUBLIC cxx_std_17)
target_include_directories(ompl_aatsipp_online PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ompl_aatsipp>)
target_link_libraries(ompl_aatsipp_online PUBLIC ompl_aatsipp::ompl_aatsipp ompl_aatsipp::control
  PRIVATE nlohmann_json::nlohmann_json)

install(TARGETS ompl_aatsipp_online EXPORT ompl_aatsippTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ompl_aatsipp/online
  FILES_MATCHING PATTERN "*.h" PATTERN "src" EXCLUDE)
