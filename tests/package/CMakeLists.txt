# The Debian package: built by cpack, installed into /usr with apt-get, used by the consumer
# project and the installed aatsipp, purged again (RunDebianPackage.sh). It changes the machine,
# so it runs alone (RUN_SERIAL); it skips (exit 77) when not root or without apt-get. A run
# killed before its purge leaves a marker in its work directory, and the next run purges first.
# Needs the aatsipp tool; a sanitized tree's binaries are not what a package ships, nor are those
# of a build against an OMPL that no Debian package provides (the package depends on libompl16).
if(TARGET aatsipp AND NOT OMPL_AATSIPP_SANITIZE AND NOT ompl_DIR STREQUAL "/usr/share/ompl/cmake")
  add_test(NAME package_deb_install_consumer_plan COMMAND ${CMAKE_COMMAND} -E echo
    "SKIP: the Debian package is made against Debian's OMPL (libompl-dev); this build uses OMPL ${OMPL_AATSIPP_FOUND_OMPL_VERSION} from ${ompl_DIR}")
  set_tests_properties(package_deb_install_consumer_plan PROPERTIES LABELS package SKIP_REGULAR_EXPRESSION "SKIP:")
elseif(TARGET aatsipp AND NOT OMPL_AATSIPP_SANITIZE)
  add_test(NAME package_deb_install_consumer_plan
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/RunDebianPackage.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work
      ${PROJECT_SOURCE_DIR}/tests/cmake_export/consumer ${PROJECT_VERSION})
  set_tests_properties(package_deb_install_consumer_plan PROPERTIES
    LABELS package RUN_SERIAL TRUE SKIP_RETURN_CODE 77 TIMEOUT 2400)
endif()
