# The planner library: scenario model, time-augmented OMPL space, FCL validity checking,
# safe intervals, AAt-SIPP. Knows nothing of file formats (see io/).
# Version.h carries project(... VERSION), the one place the version is written.
configure_file(Version.h.in ${PROJECT_BINARY_DIR}/include/ompl_aatsipp/Version.h @ONLY)
add_library(ompl_aatsipp
  src/Version.cpp
  src/Scenario.cpp
  src/Geometry.cpp
  src/ContinuousCollision.cpp
  src/ParamParsing.cpp
  src/TimeAugmentedStateSpace.cpp
  src/FclValidityChecker.cpp
  src/FclModule.cpp
  src/TimeAugmentedMotionValidator.cpp
  src/ScenarioSetup.cpp
  src/PlanVerifier.cpp
  src/CollisionRoots.cpp
  src/ObstacleIndex.cpp
  src/MoveCache.cpp
  src/CoveredCells.cpp
  src/SafeIntervals.cpp
  src/SippSearch.cpp
  src/GoalDistance.cpp
  src/AATSIPP.cpp
  src/PlanScenario.cpp
  src/PrioritizedPlanner.cpp
  src/InstanceGenerator.cpp
  src/ControlAdapter.cpp
  src/PlannerConfig.cpp
  src/PlannerRegistry.cpp
)
add_library(ompl_aatsipp::ompl_aatsipp ALIAS ompl_aatsipp)
target_compile_features(ompl_aatsipp PUBLIC cxx_std_17)
target_include_directories(ompl_aatsipp PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ompl_aatsipp PUBLIC ompl_aatsipp::control ompl::ompl Eigen3::Eigen Boost::boost ${CMAKE_DL_LIBS}
  PRIVATE yaml-cpp Threads::Threads)

# FCL's broadphase over the blocked cells, in a module of its own that FclValidityChecker opens
# on its first static query (src/FclBroadphase.h): a process that never asks, such as
# `aatsipp plan`, does not load FCL. Only its C entry points are exported.
add_library(ompl_aatsipp_fcl MODULE src/FclBroadphase.cpp)
target_link_libraries(ompl_aatsipp_fcl PRIVATE fcl Eigen3::Eigen)
target_compile_features(ompl_aatsipp_fcl PRIVATE cxx_std_17)
set_target_properties(ompl_aatsipp_fcl PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
if(NOT OMPL_AATSIPP_SANITIZE)
  target_link_options(ompl_aatsipp_fcl PRIVATE -Wl,--no-undefined)
endif()
add_dependencies(ompl_aatsipp ompl_aatsipp_fcl)
set_source_files_properties(src/FclModule.cpp PROPERTIES COMPILE_DEFINITIONS
  "OMPL_AATSIPP_FCL_MODULE_BUILD=\"$<TARGET_FILE:ompl_aatsipp_fcl>\";OMPL_AATSIPP_FCL_MODULE_INSTALL=\"${CMAKE_INSTALL_FULL_LIBDIR}/ompl_aatsipp/$<TARGET_FILE_NAME:ompl_aatsipp_fcl>\"")
install(TARGETS ompl_aatsipp_fcl LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/ompl_aatsipp)
set_target_properties(ompl_aatsipp PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

install(TARGETS ompl_aatsipp EXPORT ompl_aatsippTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ompl_aatsipp
  FILES_MATCHING PATTERN "*.h" PATTERN "src" EXCLUDE PATTERN "io" EXCLUDE)
install(FILES ${PROJECT_BINARY_DIR}/include/ompl_aatsipp/Version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ompl_aatsipp)

add_subdirectory(io)
add_subdirectory(render)
