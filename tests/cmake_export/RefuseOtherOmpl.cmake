# cmake -DBUILD_DIR=... -DWORK_DIR=... -DSOURCE_DIR=... -DPROJECT_SOURCE=... -DCONFIG=... -DLIBDIR=...
#       -DBUILT_OMPL=<version> -DOTHER_OMPL_DIR=<config dir of another OMPL, or empty> -P RefuseOtherOmpl.cmake
# The installed package refuses an OMPL other than the one it was built against, and the build
# refuses an OMPL outside 1.5 to 2.x, each with a message naming both versions. Stand-in OMPL
# configs (a version and nothing else) give the versions; OTHER_OMPL_DIR, when set, is a real one.
set(prefix "${WORK_DIR}/refuse-prefix")
set(stand_ins "${WORK_DIR}/refuse-ompl")
set(consumer_build "${WORK_DIR}/refuse-consumer-build")
file(REMOVE_RECURSE "${prefix}" "${stand_ins}" "${consumer_build}")

set(config_args "")
if(CONFIG)
  set(config_args --config "${CONFIG}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}" ${config_args}
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} failed (${rc}):\n${err}")
endif()

# An OMPL config that says its version and nothing else.
function(stand_in version)
  set(dir "${stand_ins}/${version}")
  file(WRITE "${dir}/omplConfig.cmake" "set(OMPL_VERSION ${version})\nset(OMPL_INCLUDE_DIRS \"\")\nset(OMPL_LIBRARIES \"\")\n")
  file(WRITE "${dir}/omplConfigVersion.cmake" "set(PACKAGE_VERSION ${version})\nset(PACKAGE_VERSION_COMPATIBLE TRUE)\n")
endfunction()

# Configures `project` with `args`; it must fail, and its output must match every regex in `expected`.
function(expect_refusal what project build)
  cmake_parse_arguments(E "" "" "ARGS;EXPECT" ${ARGN})
  file(REMOVE_RECURSE "${build}")
  execute_process(COMMAND "${CMAKE_COMMAND}" -S "${project}" -B "${build}" ${E_ARGS}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  # CMake wraps long messages at spaces: compare with every run of blanks as one space.
  string(REGEX REPLACE "[ \n]+" " " text "${out} ${err}")
  if(rc EQUAL 0)
    message(FATAL_ERROR "${what}: the configure succeeded, it should have refused:\n${out}\n${err}")
  endif()
  foreach(pattern IN LISTS E_EXPECT)
    if(NOT text MATCHES "${pattern}")
      message(FATAL_ERROR "${what}: the refusal does not say '${pattern}':\n${out}\n${err}")
    endif()
  endforeach()
  message("${what}: refused as expected")
endfunction()

string(REGEX MATCH "^([0-9]+)\\.([0-9]+)" _ "${BUILT_OMPL}")
math(EXPR other_minor "${CMAKE_MATCH_2} + 1")
set(other "${CMAKE_MATCH_1}.${other_minor}.0")
string(REPLACE "." "\\." built_re "${BUILT_OMPL}")
string(REPLACE "." "\\." other_re "${other}")
stand_in(${other})
stand_in(3.0.0)
stand_in(1.4.0)

set(consumer "${SOURCE_DIR}/consumer")
set(consumer_args "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release)
expect_refusal("consumer with OMPL ${other}" "${consumer}" "${consumer_build}"
  ARGS ${consumer_args} "-Dompl_DIR=${stand_ins}/${other}"
  EXPECT "ompl_aatsipp was built against OMPL ${built_re}" "found OMPL ${other_re} \\(ompl_DIR=${stand_ins}/${other}\\)"
         "two OMPLs in one process")
expect_refusal("consumer with OMPL 3.0.0" "${consumer}" "${consumer_build}"
  ARGS ${consumer_args} "-Dompl_DIR=${stand_ins}/3.0.0"
  EXPECT "ompl_aatsipp supports OMPL 1\\.5 to 2\\.x, found OMPL 3\\.0\\.0")
if(OTHER_OMPL_DIR)
  expect_refusal("consumer with the OMPL in ${OTHER_OMPL_DIR}" "${consumer}" "${consumer_build}"
    ARGS ${consumer_args} "-Dompl_DIR=${OTHER_OMPL_DIR}"
    EXPECT "ompl_aatsipp was built against OMPL ${built_re}" "\\(ompl_DIR=${OTHER_OMPL_DIR}\\)")
else()
  message("no second OMPL installed (OMPL_AATSIPP_TEST_OTHER_OMPL_DIR): stand-ins only")
endif()
# The build itself: an OMPL outside the range stops the configure at once.
expect_refusal("build with OMPL 1.4.0" "${PROJECT_SOURCE}" "${WORK_DIR}/refuse-project-build"
  ARGS "-Dompl_DIR=${stand_ins}/1.4.0" -DOMPL_AATSIPP_BUILD_TESTS=OFF -DOMPL_AATSIPP_BUILD_BENCHMARKS=OFF
       -DOMPL_AATSIPP_BUILD_EXAMPLES=OFF
  EXPECT "ompl_aatsipp supports OMPL 1\\.5 to 2\\.x, found OMPL 1\\.4\\.0")
file(REMOVE_RECURSE "${prefix}" "${stand_ins}" "${consumer_build}" "${WORK_DIR}/refuse-project-build")
