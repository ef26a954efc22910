#!/usr/bin/env bash
# DIR/benchmark.db from the OMPL Benchmark logs DIR/task_*.log, by ompl_benchmark_statistics, made
# anew (the tool adds to an existing database) and renamed into place once written.
#   scripts/slurm/benchmark-db.sh DIR
set -euo pipefail
dir=${1:?usage: benchmark-db.sh DIR}
shopt -s nullglob
logs=("$dir"/task_*.log)
[ ${#logs[@]} -gt 0 ] || { echo "benchmark-db.sh: error: no task_*.log in $dir" >&2; exit 2; }
tmp=$(mktemp "$dir/benchmark.db.XXXXXX")
rm -f "$tmp"
ompl_benchmark_statistics "${logs[@]}" -d "$tmp" > /dev/null || { rm -f "$tmp"; exit 1; }
mv "$tmp" "$dir/benchmark.db"
echo "wrote $dir/benchmark.db from ${#logs[@]} logs"
