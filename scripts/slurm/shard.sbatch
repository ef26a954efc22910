#!/usr/bin/env bash
# One shard of an experiment, as an element of the array job that scripts/slurm/submit.sh submits:
# runs OUT/slurm/command with --shard I/N into OUT/shard-I (I = SLURM_ARRAY_TASK_ID).
#SBATCH --job-name=aatsipp-shard
set -euo pipefail
out=${AATSIPP_SLURM_OUT:?submit with scripts/slurm/submit.sh}
shards=${AATSIPP_SLURM_SHARDS:?submit with scripts/slurm/submit.sh}
index=${SLURM_ARRAY_TASK_ID:?not an array job}
mapfile -d '' cmd < "$out/slurm/command"
case ${cmd[0]} in
  *.py) output=--out ;;
  *) output=--output ;;
esac
echo "shard $index/$shards on $(hostname): ${cmd[*]}"
exec "${cmd[@]}" --shard "$index/$shards" "$output" "$out/shard-$index"
