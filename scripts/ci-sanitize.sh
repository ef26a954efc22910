#!/usr/bin/env bash
# CI job: the whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer, then the
# determinism check across build types (docs/hardening.md).
#
# A lean GCC build: -O1 with line tables, no examples, no benchmarks. (The fuzz targets need
# clang and have a build of their own, scripts/ci-fuzz.sh: with clang's static sanitizer
# runtimes the planner plugin's -Wl,--no-undefined cannot link.)
#   OMPL_AATSIPP_SANITIZE_BUILD_DIR  the build (default build-sanitize/)
#   OMPL_AATSIPP_BUILD_DIR           the Release build of scripts/setup.sh, for the determinism check (default build/)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${OMPL_AATSIPP_SANITIZE_BUILD_DIR:-$root/build-sanitize}
release=${OMPL_AATSIPP_BUILD_DIR:-$root/build}
jobs=$(nproc)

start=$(date +%s)
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
  -DOMPL_AATSIPP_SANITIZE=ON -DOMPL_AATSIPP_BUILD_BENCHMARKS=OFF -DOMPL_AATSIPP_BUILD_EXAMPLES=OFF
cmake --build "$build" -j "$jobs"
echo "ci-sanitize: build took $(( $(date +%s) - start )) s"

# Leaks and every UB check stop the test that hits them.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:check_initialization_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
start=$(date +%s)
# Two exceptions, both about the harness rather than the code (docs/hardening.md):
# - cmake_export_consumer builds a consumer of the installed package without -fsanitize, which
#   cannot link against sanitized static libraries; the Release run covers it.
# - after a dlclose() of the planner plugin, LeakSanitizer's tracer crashes at exit under ctest,
#   so the plugin tests run with leak detection off (ASan and UBSan stay on).
ctest --test-dir "$build" --output-on-failure -j "$jobs" -E '^(cmake_export_consumer|PlannerPlugin\.)'
ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" ctest --test-dir "$build" --output-on-failure -j "$jobs" -R '^PlannerPlugin\.'
echo "ci-sanitize: ctest took $(( $(date +%s) - start )) s"

# Bit-identical plans across build types: the Release (-O3) and this build (-O1, sanitized) answer the same sweep.
if [ -x "$release/tests/ompl_aatsipp/test_determinism" ]; then
  for b in "$release" "$build"; do
    OMPL_AATSIPP_DETERMINISM_DUMP="$build/determinism-$(basename "$b").txt" \
      "$b/tests/ompl_aatsipp/test_determinism" --gtest_filter=Determinism.FreshPlannersGiveBitIdenticalPlans >/dev/null
  done
  if ! cmp -s "$build/determinism-$(basename "$release").txt" "$build/determinism-$(basename "$build").txt"; then
    echo "ci-sanitize: plans differ between $release and $build:" >&2
    diff "$build/determinism-$(basename "$release").txt" "$build/determinism-$(basename "$build").txt" | head -20 >&2
    exit 1
  fi
  echo "ci-sanitize: $(wc -l < "$build/determinism-$(basename "$build").txt") plans bit-identical between $release and $build"
else
  echo "ci-sanitize: no Release build at $release, determinism across build types not checked"
fi
