# Doxygen on the public headers must stay warning-free (the ompl_aatsipp_docs target's Doxyfile,
# WARN_AS_ERROR = FAIL_ON_WARNINGS). Skips only when Doxygen is not installed.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/docs/api)
  add_test(NAME docs_doxygen COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_BINARY_DIR}/Doxyfile.ompl_aatsipp_docs
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(docs_doxygen PROPERTIES LABELS docs TIMEOUT 120 FAIL_REGULAR_EXPRESSION "warning:|error:")
else()
  add_test(NAME docs_doxygen COMMAND ${CMAKE_COMMAND} -E echo "SKIP: doxygen is not installed (Debian's doxygen package)")
  set_tests_properties(docs_doxygen PROPERTIES LABELS docs SKIP_REGULAR_EXPRESSION "SKIP:")
endif()

# CITATION.cff and CHANGELOG.md name the version that project(... VERSION) sets.
add_test(NAME docs_release_metadata
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckReleaseMetadata.cmake)
set_tests_properties(docs_release_metadata PROPERTIES LABELS docs
  PASS_REGULAR_EXPRESSION "CITATION.cff and CHANGELOG.md name version ${PROJECT_VERSION}")

# The docs name OMPL's library by its SONAME with the OMPL version it belongs to
# ("`libompl.so.16` is 1.5"); the pair of the OMPL the build links must be right.
set(_ompl_type "")
if(TARGET ompl::ompl)
  get_target_property(_ompl_type ompl::ompl TYPE)
endif()
if(_ompl_type STREQUAL "SHARED_LIBRARY")
  set(OMPL_AATSIPP_OMPL_LIBRARY $<TARGET_FILE:ompl::ompl>)
else()
  find_library(OMPL_AATSIPP_OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIRS})
endif()
add_test(NAME docs_ompl_soname
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOMPL_LIBRARY=${OMPL_AATSIPP_OMPL_LIBRARY}
    -DOMPL_VERSION=${OMPL_AATSIPP_FOUND_OMPL_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckOmplSoname.cmake)
set_tests_properties(docs_ompl_soname PROPERTIES LABELS docs PASS_REGULAR_EXPRESSION "the docs name libompl\\.so\\.[0-9]+ [1-9]")
