# Sets OMPL_AATSIPP_HAVE_STRRTSTAR (ON/OFF): whether the OMPL found has ST-RRT*
# (ompl::geometric::STRRTstar over ompl::base::SpaceTimeStateSpace, OMPL 1.6 and later).
# ompl_aatsipp_benchmark compiles benchmarks/SpaceTimeRrtStar.cpp and its test runs only then.
include(CheckIncludeFileCXX)
set(OMPL_AATSIPP_HAVE_STRRTSTAR OFF)
if(NOT OMPL_AATSIPP_FOUND_OMPL_VERSION VERSION_LESS 1.6)
  set(CMAKE_REQUIRED_INCLUDES ${OMPL_INCLUDE_DIRS})
  set(CMAKE_REQUIRED_QUIET ON)
  check_include_file_cxx(ompl/geometric/planners/rrt/STRRTstar.h OMPL_AATSIPP_OMPL_HAS_STRRTSTAR)
  unset(CMAKE_REQUIRED_INCLUDES)
  unset(CMAKE_REQUIRED_QUIET)
  if(OMPL_AATSIPP_OMPL_HAS_STRRTSTAR)
    set(OMPL_AATSIPP_HAVE_STRRTSTAR ON)
  endif()
endif()
