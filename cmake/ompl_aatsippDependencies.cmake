# Dependencies shared by the build tree and the installed package config.
include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.3 NO_MODULE)
find_dependency(Boost 1.74)
find_dependency(fcl 0.7)

# OMPL 1.5 to 2.x. OMPL's version file accepts only requests of its own major version, so no
# single find_package version (or range) covers 1.5 and 2.0: the range is checked here.
# The installed config sets OMPL_AATSIPP_BUILT_WITH_OMPL_VERSION and _DIR (the OMPL the
# libraries were compiled against): that OMPL is searched first, and another one is refused.
set(OMPL_AATSIPP_OMPL_VERSION_MIN 1.5)
set(OMPL_AATSIPP_OMPL_VERSION_BELOW 3)
macro(ompl_aatsipp_refuse_ompl)
  string(CONCAT _ompl_aatsipp_reason ${ARGV})
  if(DEFINED OMPL_AATSIPP_BUILT_WITH_OMPL_VERSION)
    set(ompl_aatsipp_NOT_FOUND_MESSAGE "${_ompl_aatsipp_reason}")
    set(ompl_aatsipp_FOUND FALSE)
    return()
  endif()
  message(FATAL_ERROR "${_ompl_aatsipp_reason}")
endmacro()
if(DEFINED OMPL_AATSIPP_BUILT_WITH_OMPL_VERSION)
  find_dependency(ompl HINTS "${OMPL_AATSIPP_BUILT_WITH_OMPL_DIR}")
else()
  find_package(ompl REQUIRED)
endif()
set(OMPL_AATSIPP_FOUND_OMPL_VERSION "${ompl_VERSION}")
if(NOT OMPL_AATSIPP_FOUND_OMPL_VERSION)
  set(OMPL_AATSIPP_FOUND_OMPL_VERSION "${OMPL_VERSION}")
endif()
if(OMPL_AATSIPP_FOUND_OMPL_VERSION VERSION_LESS OMPL_AATSIPP_OMPL_VERSION_MIN
   OR NOT OMPL_AATSIPP_FOUND_OMPL_VERSION VERSION_LESS OMPL_AATSIPP_OMPL_VERSION_BELOW)
  ompl_aatsipp_refuse_ompl("ompl_aatsipp supports OMPL ${OMPL_AATSIPP_OMPL_VERSION_MIN} to 2.x, "
    "found OMPL ${OMPL_AATSIPP_FOUND_OMPL_VERSION} (ompl_DIR=${ompl_DIR}). Point ompl_DIR or "
    "CMAKE_PREFIX_PATH at a supported OMPL (docs/ompl-versions.md).")
endif()
if(DEFINED OMPL_AATSIPP_BUILT_WITH_OMPL_VERSION)
  # OMPL's ABI changes with each minor release (libompl.so.<ABI version>): major.minor must match.
  string(REGEX MATCH "^[0-9]+\\.[0-9]+" _ompl_aatsipp_built_minor "${OMPL_AATSIPP_BUILT_WITH_OMPL_VERSION}")
  string(REGEX MATCH "^[0-9]+\\.[0-9]+" _ompl_aatsipp_found_minor "${OMPL_AATSIPP_FOUND_OMPL_VERSION}")
  if(NOT _ompl_aatsipp_found_minor STREQUAL _ompl_aatsipp_built_minor)
    ompl_aatsipp_refuse_ompl("ompl_aatsipp was built against OMPL ${OMPL_AATSIPP_BUILT_WITH_OMPL_VERSION} "
      "(${OMPL_AATSIPP_BUILT_WITH_OMPL_DIR}), this project found OMPL ${OMPL_AATSIPP_FOUND_OMPL_VERSION} "
      "(ompl_DIR=${ompl_DIR}): linking both would put two OMPLs in one process. Use the same OMPL: set "
      "ompl_DIR=${OMPL_AATSIPP_BUILT_WITH_OMPL_DIR}, or rebuild ompl_aatsipp against OMPL ${OMPL_AATSIPP_FOUND_OMPL_VERSION}.")
  endif()
endif()

find_dependency(Threads)

# OMPL 1.5's config sets variables only; wrap them in an imported target.
if(NOT TARGET ompl::ompl)
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
