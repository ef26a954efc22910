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
