#!/usr/bin/env bash
# Installs what is missing (Debian 12), builds in Release, then runs the demo or the test suite.
#   scripts/setup.sh demo   plan and execute on the bundled warehouse scenario, the default pairing beside the paper's
#   scripts/setup.sh test   run the whole test suite with ctest in parallel
#   scripts/setup.sh build  only install and build
set -euo pipefail
mode=${1:-demo}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${OMPL_AATSIPP_BUILD_DIR:-$root/build}
jobs=$(nproc)

packages=(build-essential cmake pkg-config libompl-dev libfcl-dev libeigen3-dev libboost-dev
  libboost-filesystem-dev libboost-serialization-dev libboost-system-dev libgtest-dev libbenchmark-dev
  libtinyxml2-dev nlohmann-json3-dev libcli11-dev libyaml-cpp-dev ompl-demos python3 python3-matplotlib sqlite3 doxygen chromium
  dpkg-dev file)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$jobs"

case "$mode" in
  build) ;;
  demo)
    "$build/examples/aatsipp" run "$root/data/warehouse-demo.json" --compare --output "$build/demo" ;;
  test)
    ctest --test-dir "$build" --output-on-failure -j "$jobs" ;;
  *) echo "usage: $0 [demo|test|build]" >&2; exit 2 ;;
esac
