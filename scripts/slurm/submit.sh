#!/usr/bin/env bash
# Submits an experiment to Slurm as N shards (an array job, shard.sbatch) and a merge job that
# starts when every shard has succeeded (merge.sbatch); docs/cluster.md.
#
#   scripts/slurm/submit.sh -n N -o OUT [-c CPUS] [-t TIME] [-p PARTITION] [-w] -- RUNNER [ARGS...]
#
# RUNNER is ompl_aatsipp_paper_experiment, ompl_aatsipp_online_study, ompl_aatsipp_benchmark (a
# path to the built program) or benchmarks/peer/compare_aasippm.py; ARGS are its options except
# --output/-o/--out, --shard and --merge. Shard I writes to OUT/shard-I, the merge to OUT/merged
# (for ompl_aatsipp_benchmark also OUT/merged/benchmark.db, by ompl_benchmark_statistics), the jobs'
# logs go to OUT/slurm/. OUT must be on a file system every node sees.
#   -c CPUS   cores per shard (--cpus-per-task; default 1); give the runner --threads CPUS to use them
#   -t TIME   time limit per job (sbatch --time)
#   -p PART   partition
#   -w        wait for the merge job: exit 0 when it completed, 1 when it or a shard failed
# Prints the two job ids. Exit codes: 0 submitted (with -w: merged); 1 (with -w) a job failed;
# 2 bad arguments; else sbatch's.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
usage() { echo "usage: $0 -n N -o OUT [-c CPUS] [-t TIME] [-p PARTITION] [-w] -- RUNNER [ARGS...]" >&2; exit 2; }
die() { echo "submit.sh: error: $*" >&2; exit 2; }

shards= out= cpus=1 time_limit= partition= wait=
while getopts "n:o:c:t:p:w" opt; do
  case $opt in
    n) shards=$OPTARG ;;
    o) out=$OPTARG ;;
    c) cpus=$OPTARG ;;
    t) time_limit=$OPTARG ;;
    p) partition=$OPTARG ;;
    w) wait=1 ;;
    *) usage ;;
  esac
done
shift $((OPTIND - 1))
[ "${1:-}" = "--" ] && shift
[ $# -ge 1 ] || usage
[[ $shards =~ ^[0-9]+$ ]] && [ "$shards" -ge 1 ] || die "-n: '$shards' is not a number of shards (1 or more)"
[[ $cpus =~ ^[0-9]+$ ]] && [ "$cpus" -ge 1 ] || die "-c: '$cpus' is not a number of cores (1 or more)"
[ -n "$out" ] || die "-o OUT is required"
runner=$1
[ -x "$runner" ] || [ -x "$(command -v "$runner" 2>/dev/null)" ] || die "$runner: not an executable program"
for a in "${@:2}"; do
  case $a in
    --shard|--shard=*|--merge|--merge=*|--output|--output=*|-o|--out|--out=*) die "$a: submit.sh sets it (give OUT with -o)" ;;
  esac
done

mkdir -p "$out/slurm"
out=$(cd "$out" && pwd)
runner=$(command -v "$runner" 2>/dev/null || echo "$runner")
case $runner in
  /*) ;;
  *) runner=$(pwd)/$runner ;;
esac
# The command, one NUL-terminated word each, for the jobs to read back without any quoting.
printf '%s\0' "$runner" "${@:2}" > "$out/slurm/command"

common=(--parsable --chdir="$out"
  --export=ALL,AATSIPP_SLURM_OUT="$out",AATSIPP_SLURM_SHARDS="$shards",AATSIPP_SLURM_SCRIPTS="$here")
[ -n "$time_limit" ] && common+=(--time="$time_limit")
[ -n "$partition" ] && common+=(--partition="$partition")
array=$(sbatch "${common[@]}" --job-name=aatsipp-shard --array="0-$((shards - 1))" --cpus-per-task="$cpus" \
  --output="$out/slurm/shard-%a.out" "$here/shard.sbatch")
array=${array%%;*}
merge=$(sbatch "${common[@]}" --job-name=aatsipp-merge --dependency="afterok:$array" --kill-on-invalid-dep=yes \
  --output="$out/slurm/merge.out" "$here/merge.sbatch")
merge=${merge%%;*}
echo "shards: job $array (array 0-$((shards - 1))), logs in $out/slurm/"
echo "merge: job $merge (after every shard succeeded) into $out/merged"
[ -n "$wait" ] || exit 0
# Polled once a second (sbatch --wait looks less often); the controller keeps a finished job's
# state for MinJobAge (300 s by default).
while :; do
  state=$(scontrol show job "$merge" 2> /dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 || true)
  case $state in
    COMPLETED) echo "merged: $out/merged"; exit 0 ;;
    PENDING | RUNNING | CONFIGURING | COMPLETING | SUSPENDED | REQUEUED | RESIZING) sleep 1 ;;
    "") echo "submit.sh: error: the controller no longer knows merge job $merge; see $out/slurm/" >&2; exit 1 ;;
    *) echo "submit.sh: error: merge job $merge ended $state (a shard failed?); see $out/slurm/" >&2; exit 1 ;;
  esac
done
