# cmake -DSOURCE_DIR=... -DVERSION=... -P CheckReleaseMetadata.cmake
# The files that name the version agree with project(... VERSION): CITATION.cff's version, and
# CHANGELOG.md has a section "## [VERSION] - YYYY-MM-DD" for it.
file(STRINGS "${SOURCE_DIR}/CITATION.cff" cff_version REGEX "^version: ")
if(NOT cff_version STREQUAL "version: ${VERSION}")
  message(FATAL_ERROR "CITATION.cff has '${cff_version}', the project is version ${VERSION}")
endif()
file(STRINGS "${SOURCE_DIR}/CITATION.cff" cff_head LIMIT_COUNT 1)
if(NOT cff_head STREQUAL "cff-version: 1.2.0")
  message(FATAL_ERROR "CITATION.cff does not start with cff-version: 1.2.0")
endif()
file(STRINGS "${SOURCE_DIR}/CHANGELOG.md" sections REGEX "^## \\[")
string(REPLACE "." "\\." version_re "${VERSION}")
if(NOT sections MATCHES "## \\[${version_re}\\] - [0-9][0-9][0-9][0-9]-[0-9][0-9]-[0-9][0-9]")
  message(FATAL_ERROR "CHANGELOG.md has no section '## [${VERSION}] - YYYY-MM-DD'; its sections: ${sections}")
endif()
message("CITATION.cff and CHANGELOG.md name version ${VERSION}")
