# The planner plugin: a MODULE library an OMPL application opens with dlopen() (plugin/PlannerPlugin.h).
# Only the C entry points are exported; the static project libraries inside stay hidden, so
# the plugin cannot clash with another copy of them in the application.
add_library(ompl_aatsipp_plugin_interface INTERFACE)
add_library(ompl_aatsipp::plugin_interface ALIAS ompl_aatsipp_plugin_interface)
set_target_properties(ompl_aatsipp_plugin_interface PROPERTIES EXPORT_NAME plugin_interface)
# Included as <ompl_aatsipp/plugin/PlannerPlugin.h>, installed and in the build tree alike (the
# build tree gets a copy at that path); in this project's own sources also as "plugin/PlannerPlugin.h".
configure_file(PlannerPlugin.h ${PROJECT_BINARY_DIR}/include/ompl_aatsipp/plugin/PlannerPlugin.h COPYONLY)
target_include_directories(ompl_aatsipp_plugin_interface INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ompl_aatsipp_plugin_interface INTERFACE ompl::ompl ${CMAKE_DL_LIBS})
target_compile_features(ompl_aatsipp_plugin_interface INTERFACE cxx_std_17)

add_library(ompl_aatsipp_planner_plugin MODULE PlannerPlugin.cpp)
add_library(ompl_aatsipp::planner_plugin ALIAS ompl_aatsipp_planner_plugin)
target_link_libraries(ompl_aatsipp_planner_plugin PRIVATE ompl_aatsipp::plugin_interface ompl_aatsipp::ompl_aatsipp ompl_aatsipp::io)
set_target_properties(ompl_aatsipp_planner_plugin PROPERTIES
  EXPORT_NAME planner_plugin
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_options(ompl_aatsipp_planner_plugin PRIVATE -Wl,--exclude-libs,ALL)
if(NOT OMPL_AATSIPP_SANITIZE)
  # Every symbol resolved at link time; sanitizer runtimes (clang's are static) resolve theirs at load time.
  target_link_options(ompl_aatsipp_planner_plugin PRIVATE -Wl,--no-undefined)
endif()

install(TARGETS ompl_aatsipp_plugin_interface ompl_aatsipp_planner_plugin EXPORT ompl_aatsippTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/ompl_aatsipp)
install(FILES PlannerPlugin.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ompl_aatsipp/plugin)
