#!/usr/bin/env bash
# CI job: every libFuzzer target for a bounded time (docs/hardening.md). A clang build of its own
# with only the libraries and the fuzz targets (OMPL_AATSIPP_BUILD_FUZZERS implies ASan and UBSan).
# Each run starts from the seed corpus and the regression inputs in fuzz/ (all of which are
# executed first); new corpus entries stay in the build directory, crashes are saved there and
# fail the job.
#   OMPL_AATSIPP_FUZZ_SECONDS     seconds per target (default 10)
#   OMPL_AATSIPP_FUZZ_BUILD_DIR   the build (default build-fuzz/)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${OMPL_AATSIPP_FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=${OMPL_AATSIPP_FUZZ_SECONDS:-10}
targets=(aasippm_xml movingai_map scenario_json plan_json planner executor ros_map_pgm)

have_clang() { command -v clang++-14 >/dev/null && compgen -G "/usr/lib/llvm-14/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a" >/dev/null; }
if ! have_clang; then
  echo "Installing: clang-14 libclang-rt-14-dev"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends clang-14 libclang-rt-14-dev
fi

start=$(date +%s)
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" -DOMPL_AATSIPP_BUILD_FUZZERS=ON \
  -DOMPL_AATSIPP_BUILD_TESTS=OFF -DOMPL_AATSIPP_BUILD_EXAMPLES=OFF -DOMPL_AATSIPP_BUILD_BENCHMARKS=OFF
cmake --build "$build" -j "$(nproc)" --target "${targets[@]/#/fuzz_}"
echo "ci-fuzz: build took $(( $(date +%s) - start )) s"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

declare -A dict=([aasippm_xml]=xml.dict [movingai_map]=movingai.dict [scenario_json]=json.dict [plan_json]=json.dict [executor]=json.dict [ros_map_pgm]=pgm.dict)
declare -A maxlen=([aasippm_xml]=16384 [movingai_map]=4096 [scenario_json]=8192 [plan_json]=4096 [planner]=512 [executor]=8192 [ros_map_pgm]=4096)
failed=()
for name in "${targets[@]}"; do
  corpus="$build/fuzz-corpus/$name"
  artifacts="$build/fuzz-artifacts/$name"
  mkdir -p "$corpus" "$artifacts"
  args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="${maxlen[$name]}" -print_final_stats=1
        -artifact_prefix="$artifacts/")
  [ -n "${dict[$name]:-}" ] && args+=(-dict="$root/fuzz/dict/${dict[$name]}")
  seeds=("$root/fuzz/corpus/$name")
  [ -d "$root/fuzz/regressions/$name" ] && seeds+=("$root/fuzz/regressions/$name")
  echo "ci-fuzz: $name for $seconds s"
  if ! "$build/fuzz/fuzz_$name" "${args[@]}" "$corpus" "${seeds[@]}" > "$build/fuzz-$name.log" 2>&1; then
    failed+=("$name")
    tail -60 "$build/fuzz-$name.log" >&2
  fi
  grep -E "^stat::(number_of_executed_units|peak_rss_mb|new_units_added)|^#[0-9]+.*DONE" "$build/fuzz-$name.log" | tr '\n' ' '
  echo
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "ci-fuzz: findings in ${failed[*]}: inputs in $build/fuzz-artifacts/; add each to fuzz/regressions/<target>/" >&2
  exit 1
fi
echo "ci-fuzz: no findings"
