#!/usr/bin/env bash
# CI: an experiment on a real Slurm. Starts a one-node cluster on this machine (munged, slurmctld
# and slurmd in the foreground, children of this script, on ports of their own and a munge socket
# of their own in a scratch folder), submits a small paper experiment, OMPL Benchmark and online
# study as 4 shards and a merge each (scripts/slurm/submit.sh), and checks that the merged results
# equal an unsharded run on this machine except their timings (benchmarks/compare_results.py). Stops
# every daemon by its PID and removes the scratch folder on any exit. Installs slurm-wlm and munge
# when they are missing (as root, with apt-get); without them and without root it exits 77 (skipped).
#   scripts/ci-slurm.sh [--ctest] [BUILD_DIR]     (default: $OMPL_AATSIPP_BUILD_DIR or build/)
# --ctest (ctest slurm_array_merge, label slurm): skipped unless OMPL_AATSIPP_TEST_SLURM=1, so
# that the test suite neither installs packages nor starts daemons unasked.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
say() { echo "ci-slurm: [$(date +%T)] $*"; }
if [ "${1:-}" = --ctest ]; then
  shift
  if [ "${OMPL_AATSIPP_TEST_SLURM:-0}" != 1 ]; then
    say "set OMPL_AATSIPP_TEST_SLURM=1 to start a one-node Slurm (installing slurm-wlm and munge when missing): skipped"
    exit 77
  fi
fi
build=$(cd "${1:-${OMPL_AATSIPP_BUILD_DIR:-$root/build}}" && pwd)
paper=$build/benchmarks/paper/ompl_aatsipp_paper_experiment
bench=$build/benchmarks/ompl_aatsipp_benchmark
online=$build/benchmarks/online/ompl_aatsipp_online_study
for exe in "$paper" "$bench" "$online"; do
  [ -x "$exe" ] || { echo "ci-slurm: error: $exe is not built" >&2; exit 2; }
done

if ! command -v sbatch > /dev/null || ! command -v slurmctld > /dev/null || ! command -v slurmd > /dev/null ||
   ! command -v munged > /dev/null || ! command -v ompl_benchmark_statistics > /dev/null; then
  if [ "$(id -u)" != 0 ] || ! command -v apt-get > /dev/null; then
    say "slurm-wlm, munge or ompl-demos missing and no root to install them: skipped"
    exit 77
  fi
  say "installing slurm-wlm and munge"
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y --no-install-recommends slurm-wlm munge ompl-demos > /dev/null ||
    { apt-get update > /dev/null && apt-get install -y --no-install-recommends slurm-wlm munge ompl-demos > /dev/null; }
fi
if [ "$(id -u)" != 0 ]; then
  say "the one-node cluster runs its daemons as root and munged as munge: skipped without root"
  exit 77
fi

scratch=$(mktemp -d /tmp/ompl_aatsipp-slurm.XXXXXX)
chmod 755 "$scratch"
pids=()
status=1
cleanup() {
  set +e
  if [ -n "${SLURM_CONF:-}" ] && [ ${#pids[@]} -ge 2 ]; then
    scancel --quiet --full --user=root 2> /dev/null
    sleep 1
  fi
  for ((k = ${#pids[@]} - 1; k >= 0; --k)); do kill -TERM "${pids[k]}" 2> /dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2> /dev/null
    wait "$pid" 2> /dev/null
  done
  if [ "$status" != 0 ]; then
    for log in "$scratch"/*.stderr "$scratch"/munge/munged.log "$scratch"/slurmctld.log "$scratch"/slurmd.log \
               "$scratch"/out/*/slurm/*.out; do
      [ -f "$log" ] && { echo "---- $log"; tail -n 30 "$log"; }
    done
  fi
  rm -rf "$scratch"
}
trap 'status=$?; cleanup; exit $status' EXIT
trap 'exit 130' INT TERM

# munge: the package's key, the daemon as the munge user (setpriv: there is no sudo), and a socket,
# pid, log and seed file of its own in a folder owned by munge (0755: munged wants the socket's
# folder searchable by all and writable only by itself).
key=/etc/munge/munge.key
if [ ! -s "$key" ]; then
  mungekey --create --keyfile="$key"
  chown munge:munge "$key"
  chmod 0400 "$key"
fi
mkdir -p "$scratch/munge"
chown munge:munge "$scratch/munge"
chmod 0755 "$scratch/munge"
socket=$scratch/munge/munge.socket
setpriv --reuid=munge --regid=munge --init-groups munged --foreground --key-file="$key" --socket="$socket" \
  --pid-file="$scratch/munge/munged.pid" --log-file="$scratch/munge/munged.log" --seed-file="$scratch/munge/munged.seed" \
  2> "$scratch/munged.stderr" &
pids+=($!)
for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
munge -n --socket="$socket" | unmunge --socket="$socket" | grep -q 'STATUS: *Success' ||
  { say "error: munged does not answer on $socket"; exit 1; }

# slurm.conf for one node, this machine, on two free ports.
host=$(hostname -s)
read -r ctld_port slurmd_port < <(python3 -c '
import socket
ss = [socket.socket() for _ in range(2)]
for s in ss: s.bind(("", 0))
print(*[s.getsockname()[1] for s in ss])')
mkdir -p "$scratch/state" "$scratch/spool" "$scratch/out"
cat > "$scratch/slurm.conf" << CONF
ClusterName=aatsipp-ci
SlurmctldHost=$host
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/slurmctld.pid
SlurmdPidFile=$scratch/slurmd.pid
SlurmctldLogFile=$scratch/slurmctld.log
SlurmdLogFile=$scratch/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SchedulerParameters=sched_interval=2,bf_interval=1
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=ci Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$scratch/slurm.conf
slurmctld -D -i -f "$SLURM_CONF" 2> "$scratch/slurmctld.stderr" &
pids+=($!)
slurmd -D -f "$SLURM_CONF" 2> "$scratch/slurmd.stderr" &
pids+=($!)
for _ in $(seq 100); do
  state=$(sinfo -h -o %T 2> /dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || { say "error: the node is not idle after 20 s (state '$state')"; exit 1; }
say "one-node cluster up on $host (slurmctld port $ctld_port, slurmd port $slurmd_port, $(nproc) CPUs)"

paper_args=(--tasks 6 --obstacles 16 --a-max 5 15 --inflate 0 0.2 --threads 1 --no-progress)
bench_args=(--tasks 6 --obstacles 16 --planners AATSIPP,AA-SIPP,SIPP --time-limit 2)
online_args=(--tasks 2 --obstacles 12 --seeds 2 --a-max 8 --disturbance executed noise:0.05 --threads 1)
out=$scratch/out
say "submitting"
timeout 150 "$root/scripts/slurm/submit.sh" -n 4 -o "$out/paper" -w -- "$paper" "${paper_args[@]}"
say "paper merged"
timeout 150 "$root/scripts/slurm/submit.sh" -n 4 -o "$out/bench" -w -- "$bench" "${bench_args[@]}"
say "bench merged"
timeout 150 "$root/scripts/slurm/submit.sh" -n 4 -o "$out/online" -w -- "$online" "${online_args[@]}"
say "online merged"

say "unsharded runs on this machine"
"$paper" "${paper_args[@]}" --output "$out/paper-one" > /dev/null 2>&1
"$bench" "${bench_args[@]}" --output "$out/bench-one" > /dev/null 2>&1
"$online" "${online_args[@]}" --output "$out/online-one" > /dev/null 2>&1
"$root/scripts/slurm/benchmark-db.sh" "$out/bench-one"
python3 "$root/benchmarks/compare_results.py" paper "$out/paper-one" "$out/paper/merged"
python3 "$root/benchmarks/compare_results.py" ompl "$out/bench-one" "$out/bench/merged"
python3 "$root/benchmarks/compare_results.py" online "$out/online-one" "$out/online/merged"
say "the merged results of 4 Slurm shards equal one run on this machine"
