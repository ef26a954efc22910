# File formats for the scenario model: AA-SIPP-m XML, MovingAI maps, ROS map_server maps, JSON scenarios and plans.
# The planner library never sees a file; everything about formats lives here.
add_library(ompl_aatsipp_io
  src/FormatError.cpp
  src/Text.cpp
  src/WriteFile.cpp
  src/XmlDocument.cpp
  src/AASippMMap.cpp
  src/AASippMSections.cpp
  src/AASippMReader.cpp
  src/AASippMWriter.cpp
  src/AASippMPrioritized.cpp
  src/MovingAi.cpp
  src/Pgm.cpp
  src/RosMap.cpp
  src/MapFile.cpp
  src/JsonNode.cpp
  src/ScenarioJson.cpp
  src/PlanJson.cpp
  src/LoadScenario.cpp
)
add_library(ompl_aatsipp::io ALIAS ompl_aatsipp_io)
target_compile_features(ompl_aatsipp_io PUBLIC cxx_std_17)
target_link_libraries(ompl_aatsipp_io
  PUBLIC ompl_aatsipp::ompl_aatsipp
  PRIVATE tinyxml2::tinyxml2 nlohmann_json::nlohmann_json yaml-cpp)
set_target_properties(ompl_aatsipp_io PROPERTIES
  EXPORT_NAME io
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

install(TARGETS ompl_aatsipp_io EXPORT ompl_aatsippTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ompl_aatsipp/io
  FILES_MATCHING PATTERN "*.h" PATTERN "src" EXCLUDE)
