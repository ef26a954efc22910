# The Debian package, made in the build tree by `cpack -G DEB` (docs/install.md): everything the
# install rules put under the prefix, i.e. the libraries, headers, CMake package, plugin, the
# aatsipp tool and its data. dpkg-shlibdeps computes the Depends of the shared libraries the
# binaries link (libompl16, libfcl0.7, ...); the -dev packages the CMake package's
# find_dependency calls need are Recommends, so that apt installs them by default and a user
# who wants the tool alone can leave them out (--no-install-recommends).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME ompl-aatsipp)
set(CPACK_PACKAGE_VENDOR "the ompl_aatsipp authors")
set(CPACK_PACKAGE_CONTACT "ompl_aatsipp developers <dev@ompl-aatsipp.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION "AAt-SIPP (any-angle Safe Interval Path Planning with turns) as an OMPL planner, with a
flatness-based path-following library, a planner plugin for OMPL applications, the aatsipp
command-line tool and the bundled warehouse scenario.")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
  "libompl-dev, libfcl-dev, libeigen3-dev, libboost-dev, libtinyxml2-dev, nlohmann-json3-dev, libyaml-cpp-dev")
include(CPack)
