#!/usr/bin/env bash
# The merge job of scripts/slurm/submit.sh: runs OUT/slurm/command with --merge OUT/shard-0 ...
# OUT/shard-(N-1) into OUT/merged; for ompl_aatsipp_benchmark it then builds OUT/merged/benchmark.db
# from the merged logs with ompl_benchmark_statistics.
#SBATCH --job-name=aatsipp-merge
set -euo pipefail
out=${AATSIPP_SLURM_OUT:?submit with scripts/slurm/submit.sh}
shards=${AATSIPP_SLURM_SHARDS:?submit with scripts/slurm/submit.sh}
mapfile -d '' cmd < "$out/slurm/command"
case ${cmd[0]} in
  *.py) output=--out ;;
  *) output=--output ;;
esac
dirs=()
for ((i = 0; i < shards; ++i)); do dirs+=("$out/shard-$i"); done
echo "merge of $shards shards on $(hostname): ${cmd[*]}"
"${cmd[@]}" --merge "${dirs[@]}" "$output" "$out/merged"
case ${cmd[0]} in
  */ompl_aatsipp_benchmark|ompl_aatsipp_benchmark)
    "${AATSIPP_SLURM_SCRIPTS:?}/benchmark-db.sh" "$out/merged" ;;
esac
