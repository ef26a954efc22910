#!/usr/bin/env bash
# CI job: the whole test suite against OMPL 2.0.2 (docs/ompl-versions.md). When
# ../shared/deps/ompl-2.0.2 exists beside the clone, builds that OMPL into a cache outside the
# clone (only when its install there is missing or incomplete), then configures and builds
# ompl_aatsipp against it alone and runs every ctest test, the installed-package consumer
# included. Without the OMPL source it says so and exits 0.
#   OMPL_AATSIPP_OMPL2_BUILD_DIR  the build against OMPL 2.0.2 (default build-ompl2/)
#   XDG_CACHE_HOME                the cache's parent (default ~/.cache): ompl_aatsipp/ompl-2.0.2/{build,prefix}
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ompl_src=$root/../shared/deps/ompl-2.0.2
build=${OMPL_AATSIPP_OMPL2_BUILD_DIR:-$root/build-ompl2}
cache=${XDG_CACHE_HOME:-$HOME/.cache}/ompl_aatsipp/ompl-2.0.2
prefix=$cache/prefix
ompl_dir=$prefix/share/ompl/cmake
jobs=$(nproc)

if [ ! -f "$ompl_src/CMakeLists.txt" ]; then
  echo "ci-ompl2: ********************************************************************"
  echo "ci-ompl2: no OMPL 2.0.2 source at $ompl_src: the suite against OMPL 2.0.2 is SKIPPED"
  echo "ci-ompl2: ********************************************************************"
  exit 0
fi

# Complete: the config, its version file, the exported targets and the library itself.
installed() {
  [ -f "$ompl_dir/omplConfig.cmake" ] && [ -f "$ompl_dir/omplConfigVersion.cmake" ] &&
    [ -f "$ompl_dir/omplExport.cmake" ] && compgen -G "$prefix/lib*/libompl.so.*" >/dev/null
}

start=$(date +%s)
if ! installed; then
  echo "ci-ompl2: building OMPL 2.0.2 from $ompl_src into $prefix (about 25 min on 2 cores)"
  if ! dpkg-query -W -f='${Status}' libboost-program-options-dev 2>/dev/null | grep -q "install ok installed"; then
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends libboost-program-options-dev
  fi
  cmake -S "$ompl_src" -B "$cache/build" -DCMAKE_BUILD_TYPE=Release -DOMPL_BUILD_VAMP=OFF \
    -DOMPL_BUILD_PYTHON_BINDINGS=OFF -DOMPL_BUILD_DEMOS=OFF -DOMPL_BUILD_TESTS=OFF -DOMPL_REGISTRATION=OFF \
    "-DCMAKE_INSTALL_PREFIX=$prefix"
  cmake --build "$cache/build" -j "$jobs"
  cmake --install "$cache/build"
  installed || { echo "ci-ompl2: ERROR: the OMPL 2.0.2 install in $prefix is incomplete" >&2; exit 1; }
  echo "ci-ompl2: OMPL 2.0.2 took $(( $(date +%s) - start )) s"
fi

# OMPL 2.0.2 alone: its config directory named, Debian's OMPL 1.5 in /usr left as the second
# OMPL the test cmake_export_refuses_other_ompl must refuse.
start=$(date +%s)
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "-Dompl_DIR=$ompl_dir" "-DCMAKE_PREFIX_PATH=$prefix"
cmake --build "$build" -j "$jobs"
echo "ci-ompl2: build took $(( $(date +%s) - start )) s"

# The tool was compiled against OMPL 2.0.2 and loads that one library only.
version=$("$build/examples/aatsipp" --version)
echo "ci-ompl2: $version"
[[ "$version" == *"(OMPL 2.0.2)" ]] || { echo "ci-ompl2: ERROR: aatsipp was not compiled against OMPL 2.0.2" >&2; exit 1; }
libs=$(ldd "$build/examples/aatsipp" | grep 'libompl\.so' || true)
if [ "$(grep -c . <<<"$libs")" -ne 1 ] || [[ "$libs" != *"$prefix/"* ]]; then
  echo "ci-ompl2: ERROR: aatsipp should load libompl from $prefix alone, it loads:" >&2
  echo "$libs" >&2
  exit 1
fi

start=$(date +%s)
ctest --test-dir "$build" --output-on-failure -j "$jobs"
echo "ci-ompl2: ctest took $(( $(date +%s) - start )) s"
