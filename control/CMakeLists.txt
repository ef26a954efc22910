# The tracking library: the paper's flatness-based path following (section 3.2), integrated with
# Boost.Odeint, and the execution report. Depends on Eigen and Boost only: no OMPL, no planner.
add_library(ompl_aatsipp_control
  src/TrackerParams.cpp
  src/IntegratorParams.cpp
  src/ThreePhaseProfile.cpp
  src/SegmentReference.cpp
  src/Tracker.cpp
  src/SettledMotion.cpp
  src/ExecutionReport.cpp
  src/CollisionCheck.cpp
  src/ReportWriter.cpp
  src/TrackingErrorBound.cpp
)
add_library(ompl_aatsipp::control ALIAS ompl_aatsipp_control)
set_target_properties(ompl_aatsipp_control PROPERTIES
  EXPORT_NAME control
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_features(ompl_aatsipp_control PUBLIC cxx_std_17)
target_include_directories(ompl_aatsipp_control PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ompl_aatsipp>)
target_link_libraries(ompl_aatsipp_control PUBLIC Eigen3::Eigen Boost::boost)

install(TARGETS ompl_aatsipp_control EXPORT ompl_aatsippTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ompl_aatsipp/control
  FILES_MATCHING PATTERN "*.h" PATTERN "src" EXCLUDE)
