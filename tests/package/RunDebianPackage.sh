#!/usr/bin/env bash
# RunDebianPackage.sh BUILD_DIR WORK_DIR CONSUMER_SOURCE_DIR VERSION
# The Debian package from the outside: cpack -G DEB in the (already built) build tree, then
# apt-get install of the .deb, the consumer project configured and built against the installed
# files alone, the installed aatsipp run on the installed data, and apt-get purge. The purge runs
# on every exit of this script once the install has started, whether a step failed or not.
# Exit 77 (ctest SKIP_RETURN_CODE) when it cannot install: not root, no apt-get or dpkg, or the
# package was already installed by someone else.
set -euo pipefail
build=$1
work=$2
consumer_src=$3
version=$4
package=ompl-aatsipp
marker="$work/installed-by-this-test"

skip() {
  echo "SKIP: ********************************************************************"
  echo "SKIP: package_deb_install_consumer_plan does not run: $*"
  echo "SKIP: ********************************************************************"
  exit 77
}
step() { echo; echo "== $*"; }
installed() { dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; }

[ "$(id -u)" -eq 0 ] || skip "it installs into /usr with apt-get and needs root"
command -v apt-get >/dev/null || skip "no apt-get on this machine"
command -v dpkg-query >/dev/null || skip "no dpkg on this machine"
command -v cpack >/dev/null || skip "no cpack on PATH"

mkdir -p "$work"
if installed; then
  if [ -e "$marker" ]; then
    step "purging $package left installed by an earlier run of this test that was killed"
    apt-get purge -y -q "$package"
  else
    skip "$package is already installed on this machine and this test would purge it; remove it first (apt-get purge $package)"
  fi
fi

purge() {
  local rc=$?
  trap - EXIT INT TERM HUP
  if [ -e "$marker" ]; then
    step "apt-get purge $package"
    if apt-get purge -y -q "$package" && ! installed; then
      rm -f "$marker"
    else
      echo "ERROR: apt-get purge $package failed: the package is still installed" >&2
      rc=1
    fi
  fi
  [ "$rc" -eq 0 ] && echo && echo "package test passed" || echo "package test FAILED (exit $rc)" >&2
  exit "$rc"
}
trap purge EXIT
trap 'exit 130' INT
trap 'exit 143' TERM HUP

step "cpack -G DEB in $build"
rm -rf "$work/cpack" "$work/consumer-build"
(cd "$build" && timeout 600 cpack -G DEB -B "$work/cpack")
deb=$(ls "$work"/cpack/${package}_"${version}"_*.deb)
depends=$(dpkg-deb -f "$deb" Depends)
echo "$deb"
echo "Depends: $depends"
for dep in libompl16 libfcl0.7; do
  [[ ", $depends," == *", $dep "* || ", $depends," == *", $dep,"* ]] || { echo "ERROR: Depends does not name $dep" >&2; exit 1; }
done

step "apt-get install $deb"
touch "$marker"
DEBIAN_FRONTEND=noninteractive timeout 300 apt-get install -y -q "$deb"
installed || { echo "ERROR: $package is not installed after apt-get install" >&2; exit 1; }

step "installed aatsipp --version"
out=$(/usr/bin/aatsipp --version)
echo "$out"
[[ "$out" == "aatsipp $version "* ]] || { echo "ERROR: expected 'aatsipp $version ...'" >&2; exit 1; }

step "installed data and examples"
for f in /usr/share/ompl_aatsipp/aa-sipp-m/all_in_one_example.xml /usr/share/ompl_aatsipp/planner_configs.yaml \
    /usr/share/ompl_aatsipp/examples/CMakeLists.txt /usr/share/ompl_aatsipp/examples/04_plugin_app.cpp; do
  [ -f "$f" ] || { echo "ERROR: the package does not install $f" >&2; exit 1; }
  echo "$f"
done

step "installed aatsipp plan on the installed data"
out=$(timeout 120 /usr/bin/aatsipp plan /usr/share/ompl_aatsipp/warehouse-demo.json -o "$work/plan.json")
echo "$out"
[[ "$out" == *"status:      Exact solution"* ]] || { echo "ERROR: the installed aatsipp did not plan" >&2; exit 1; }

step "consumer project against the installed package"
# No prefix path and no package registry: only what is installed under /usr can be found.
timeout 120 cmake -S "$consumer_src" -B "$work/consumer-build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF
found=$(grep '^ompl_aatsipp_DIR:' "$work/consumer-build/CMakeCache.txt")
echo "$found"
[[ "$found" == *"=/usr/"* ]] || { echo "ERROR: the consumer found ompl_aatsipp outside /usr" >&2; exit 1; }
timeout 600 cmake --build "$work/consumer-build"
timeout 120 "$work/consumer-build/consumer"
timeout 120 "$work/consumer-build/first_plan" /usr/share/ompl_aatsipp/warehouse-demo.json | tail -1
