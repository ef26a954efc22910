#!/usr/bin/env bash
# CI job: the side-by-side benchmark against the authors' AA-SIPP-m (docs/peer-comparison.md) on
# the tiny set of ctest peer_comparison. When ../shared/peers/AA-SIPP-m exists beside the clone,
# builds it out of tree into a cache outside the clone (rebuilt only when the executable is
# missing) and runs that test against it; without the peer's source it says so and exits 0.
#   OMPL_AATSIPP_BUILD_DIR   the configured and built tree the test runs in (default build/)
#   XDG_CACHE_HOME           the cache's parent (default ~/.cache): ompl_aatsipp/aa-sipp-m/
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
peer_src=$root/../shared/peers/AA-SIPP-m
build=${OMPL_AATSIPP_BUILD_DIR:-$root/build}
cache=${XDG_CACHE_HOME:-$HOME/.cache}/ompl_aatsipp/aa-sipp-m

if [ ! -d "$peer_src" ]; then
  echo "ci-peer: no AA-SIPP-m source at $peer_src: the comparison with AA-SIPP-m is skipped"
  exit 0
fi
if [ ! -x "$cache/AA-SIPP-m" ]; then
  echo "ci-peer: building AA-SIPP-m from $peer_src into $cache"
  cmake -S "$peer_src" -B "$cache" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$cache" -j "$(nproc)"
fi
OMPL_AATSIPP_PEER_AASIPPM=$cache/AA-SIPP-m \
  ctest --test-dir "$build" -R '^(peer_comparison|paper_peer_plans)$' --no-tests=error --output-on-failure
