# cmake -DBUILD_DIR=... -DWORK_DIR=... -DSOURCE_DIR=... -DCONFIG=... -DDATA_DIR=... -DLIBDIR=... -DCXX_COMPILER=...
#       -DWITH_CLI=0|1 -DCONSUMER_FLAGS=... -P RunConsumer.cmake
# Installs the already-built tree into a fresh prefix (no rebuild), checks what was installed,
# then configures, builds and runs tests/cmake_export/consumer against that prefix alone.
set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/consumer-build")
file(REMOVE_RECURSE "${prefix}" "${consumer_build}")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "${cmd}\nfailed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

set(config_args "")
if(CONFIG)
  set(config_args --config "${CONFIG}")
endif()
run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}" ${config_args})

foreach(file
    include/ompl_aatsipp/AATSIPP.h include/ompl_aatsipp/PlannerRegistry.h include/ompl_aatsipp/PlannerConfig.h
    include/ompl_aatsipp/io/LoadScenario.h include/ompl_aatsipp/render/Animation.h include/ompl_aatsipp/control/Tracker.h
    include/ompl_aatsipp/plugin/PlannerPlugin.h include/ompl_aatsipp/Version.h
    ${LIBDIR}/libompl_aatsipp.a ${LIBDIR}/libompl_aatsipp_control.a
    ${LIBDIR}/libompl_aatsipp_io.a ${LIBDIR}/libompl_aatsipp_render.a
    ${LIBDIR}/ompl_aatsipp/libompl_aatsipp_planner_plugin.so ${LIBDIR}/ompl_aatsipp/libompl_aatsipp_fcl.so
    ${LIBDIR}/cmake/ompl_aatsipp/ompl_aatsippConfig.cmake
    ${LIBDIR}/cmake/ompl_aatsipp/ompl_aatsippConfigVersion.cmake
    ${LIBDIR}/cmake/ompl_aatsipp/ompl_aatsippTargets.cmake
    share/doc/ompl_aatsipp/LICENSE share/doc/ompl_aatsipp/aa-sipp-m/LICENSE
    share/ompl_aatsipp/planner_configs.yaml share/ompl_aatsipp/examples/CMakeLists.txt
    share/ompl_aatsipp/examples/planner_configs.yaml share/ompl_aatsipp/examples/01_plan.cpp
    share/ompl_aatsipp/examples/02_plan_with_turns.cpp share/ompl_aatsipp/examples/03_track.cpp
    share/ompl_aatsipp/examples/04_plugin_app.cpp)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "cmake --install did not install ${file}")
  endif()
endforeach()
# Every file of data/, at the same place under share/ompl_aatsipp/.
file(GLOB_RECURSE data_files RELATIVE "${DATA_DIR}" "${DATA_DIR}/*")
list(LENGTH data_files data_count)
if(data_count LESS 10)
  message(FATAL_ERROR "DATA_DIR=${DATA_DIR} holds ${data_count} files, expected the project's data/")
endif()
foreach(file ${data_files})
  if(NOT EXISTS "${prefix}/share/ompl_aatsipp/${file}")
    message(FATAL_ERROR "cmake --install did not install data/${file} as share/ompl_aatsipp/${file}")
  endif()
endforeach()
file(GLOB_RECURSE private_headers "${prefix}/include/*/src/*.h")
if(private_headers)
  message(FATAL_ERROR "private headers were installed: ${private_headers}")
endif()

# The package config finds what the targets need.
file(READ "${prefix}/${LIBDIR}/cmake/ompl_aatsipp/ompl_aatsippConfig.cmake" config)
file(READ "${prefix}/${LIBDIR}/cmake/ompl_aatsipp/ompl_aatsippDependencies.cmake" dependencies)
foreach(dep ompl fcl Eigen3 Boost tinyxml2 nlohmann_json yaml-cpp)
  if(NOT "${config}${dependencies}" MATCHES "find_dependency\\(${dep}[ )]")
    message(FATAL_ERROR "the package config does not find_dependency(${dep})")
  endif()
endforeach()

# The installed command-line tool (built with the examples) runs on its own.
if(WITH_CLI)
  if(NOT EXISTS "${prefix}/bin/aatsipp")
    message(FATAL_ERROR "cmake --install did not install bin/aatsipp")
  endif()
  run("${prefix}/bin/aatsipp" plan "${prefix}/share/ompl_aatsipp/warehouse-demo.json")
  if(NOT last_output MATCHES "status:      Exact solution")
    message(FATAL_ERROR "installed aatsipp did not plan:\n${last_output}")
  endif()
endif()

# A consumer that sees only the prefix (and the system's packages).
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}/consumer" -B "${consumer_build}" "-DCMAKE_PREFIX_PATH=${prefix}"
  -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" "-DCMAKE_CXX_FLAGS=${CONSUMER_FLAGS}"
  "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_FLAGS}")
run("${CMAKE_COMMAND}" --build "${consumer_build}")
run("${consumer_build}/consumer")
message("${last_output}")
if(NOT last_output MATCHES "planned arrival [0-9.]+ s.*plugin ompl_aatsipp [0-9.]+ \\(OMPL .*ompl_aatsipp [0-9.]+, compiled against [0-9.]+\n")
  message(FATAL_ERROR "unexpected consumer output")
endif()
run("${consumer_build}/first_plan" "${DATA_DIR}/warehouse-demo.json")
if(NOT last_output MATCHES "^t   0.00 s   x  22.50 m   y   8.50 m   yaw  0.000 rad\n.*s   x  57.50 m   y   9.50 m   yaw [-0-9.]+ rad\n$")
  message(FATAL_ERROR "unexpected output of the user guide's first plan:\n${last_output}")
endif()

# The installed examples, built as a project of their own and run on the installed data alone.
set(examples_build "${WORK_DIR}/examples-build")
set(share "${prefix}/share/ompl_aatsipp")
file(REMOVE_RECURSE "${examples_build}")
run("${CMAKE_COMMAND}" -S "${share}/examples" -B "${examples_build}" "-DCMAKE_PREFIX_PATH=${prefix}"
  -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" "-DCMAKE_CXX_FLAGS=${CONSUMER_FLAGS}"
  "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_FLAGS}")
file(READ "${examples_build}/CMakeCache.txt" examples_cache)
string(FIND "${examples_cache}" "OMPL_AATSIPP_DATA_DIR:PATH=${share}\n" data_dir_entry)
if(data_dir_entry EQUAL -1)
  message(FATAL_ERROR "the installed examples do not default to the installed data ${share}")
endif()
run("${CMAKE_COMMAND}" --build "${examples_build}")
run("${examples_build}/example_03_track")
message("installed example_03_track: ${last_output}")
if(NOT last_output MATCHES "^planned arrival [0-9.]+ s, RMSE1 [0-9.]+ m, RMSE2 [0-9.]+ m, (collision-free|collided)\n$")
  message(FATAL_ERROR "unexpected output of the installed example_03_track on the installed data:\n${last_output}")
endif()
# The same plan and execution as the build tree's example on the source tree's data.
if(EXISTS "${BUILD_DIR}/examples/example_03_track")
  set(installed_output "${last_output}")
  run("${BUILD_DIR}/examples/example_03_track")
  if(NOT installed_output STREQUAL last_output)
    message(FATAL_ERROR "the installed example_03_track printed\n${installed_output}the build tree's\n${last_output}")
  endif()
endif()
run("${examples_build}/example_04_plugin_app" "${prefix}/${LIBDIR}/ompl_aatsipp/libompl_aatsipp_planner_plugin.so"
  "${share}/planner_configs.yaml" AATSIPPkConfigInflated "${share}/warehouse-demo.json")
message("installed example_04_plugin_app: ${last_output}")
if(NOT last_output MATCHES "config:   AATSIPPkConfigInflated \\(type geometric::AATSIPP\\)\nstatus:   Exact solution\n")
  message(FATAL_ERROR "unexpected output of the installed example_04_plugin_app on the installed data:\n${last_output}")
endif()
file(REMOVE_RECURSE "${prefix}" "${consumer_build}" "${examples_build}")
