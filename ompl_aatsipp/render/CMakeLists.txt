# Pictures and terminal output for people: the animated HTML page, the SVG figures, the progress
# bar. Reads the scenario model and the execution report; the planner and the controller never
# depend on it. Its headers are installed with the planner library's.
add_library(ompl_aatsipp_render
  src/Svg.cpp
  src/Animation.cpp
  src/Figures.cpp
  src/ProgressBar.cpp
)
add_library(ompl_aatsipp::render ALIAS ompl_aatsipp_render)
target_compile_features(ompl_aatsipp_render PUBLIC cxx_std_17)
target_link_libraries(ompl_aatsipp_render PUBLIC ompl_aatsipp::ompl_aatsipp ompl_aatsipp::control)
set_target_properties(ompl_aatsipp_render PROPERTIES
  EXPORT_NAME render
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

install(TARGETS ompl_aatsipp_render EXPORT ompl_aatsippTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
