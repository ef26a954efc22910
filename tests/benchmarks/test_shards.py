#!/usr/bin/env python3
"""--shard I/N and --merge of every runner that sweeps a grid, on one machine (no Slurm).

For the paper experiment, the online study, the OMPL Benchmark (through ompl_benchmark_statistics)
and, with the peer's executable in OMPL_AATSIPP_PEER_AASIPPM, the peer comparison: an unsharded
run, the same run as shards (more shards than units for one of them, so that a shard has nothing
to do), the merge, and benchmarks/compare_results.py between the two. Then the refusals, exit 2
with a message naming the value: --shard 4/4, 0/0, x/2, 1/-1; a merge with a shard missing, given
twice, or of other options. Timings are not compared (compare_results.py leaves them out)."""
import argparse
import os
import shutil
import subprocess
import sys
from pathlib import Path


def fail(msg):
    sys.exit(f"FAIL: {msg}")


def run(cmd, code=0, what=None):
    p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=600)
    if p.returncode != code:
        fail(f"{what or cmd[0]}: exit {p.returncode}, expected {code}\n{' '.join(map(str, cmd))}\n{p.stdout[-2000:]}\n"
             f"{p.stderr[-2000:]}")
    return p


def same(kind, a, b, compare):
    p = subprocess.run([sys.executable, compare, kind, str(a), str(b)], capture_output=True, text=True)
    if p.returncode != 0:
        fail(f"{kind}: the merged results differ from one run:\n{p.stdout}{p.stderr}")
    print(p.stdout.strip())


def refusals(name, cmd, out_opt, work, shard_dirs, other_options):
    for bad, words in (("4/4", "below N"), ("0/0", "at least 1"), ("x/2", "not I/N"), ("1/-1", "not I/N"), ("3", "not I/N")):
        p = run(cmd + ["--shard", bad, out_opt, work / "refused"], 2, f"{name} --shard {bad}")
        if "--shard" not in p.stderr or bad not in p.stderr or words not in p.stderr:
            fail(f"{name} --shard {bad}: the message does not name the option, the value and '{words}': {p.stderr.strip()}")
    p = run(cmd + ["--merge"] + shard_dirs[:-1] + [out_opt, work / "refused"], 2, f"{name} --merge without the last shard")
    if "missing" not in p.stderr:
        fail(f"{name}: a merge without a shard does not say one is missing: {p.stderr.strip()}")
    p = run(cmd + ["--merge"] + shard_dirs + shard_dirs[:1] + [out_opt, work / "refused"], 2, f"{name} --merge a shard twice")
    if "twice" not in p.stderr:
        fail(f"{name}: a merge with a shard twice does not say so: {p.stderr.strip()}")
    p = run(other_options + ["--merge"] + shard_dirs + [out_opt, work / "refused"], 2, f"{name} --merge of other options")
    if "another" not in p.stderr:
        fail(f"{name}: a merge with other options does not refuse the shards: {p.stderr.strip()}")
    if (work / "refused" / "tables.md").exists() or (work / "refused" / "report.md").exists():
        fail(f"{name}: a refused merge wrote tables")


def sharded(name, cmd, out_opt, shards, work, kind, compare, other_options, after=None):
    one = work / f"{name}-one"
    run(cmd + [out_opt, one], what=f"{name} unsharded")
    dirs = []
    for i in range(shards):
        d = work / f"{name}-shard-{i}"
        run(cmd + ["--shard", f"{i}/{shards}", out_opt, d], what=f"{name} shard {i}/{shards}")
        if (d / "tables.md").exists() or (d / "report.md").exists():
            fail(f"{name}: shard {i} wrote the tables, which need every shard")
        dirs.append(d)
    merged = work / f"{name}-merged"
    run(cmd + ["--merge"] + dirs + [out_opt, merged], what=f"{name} merge")
    if after:
        after(one)
        after(merged)
    same(kind, one, merged, compare)
    refusals(name, cmd, out_opt, work, dirs, other_options)


def main():
    ap = argparse.ArgumentParser()
    for opt in ("paper", "online", "benchmark", "aatsipp", "statistics", "harness", "compare", "db-script", "work-dir"):
        ap.add_argument("--" + opt, required=True)
    a = ap.parse_args()
    work = Path(a.work_dir)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)

    paper = [a.paper, "--tasks", "5", "--obstacles", "12", "--a-max", "5", "15", "--inflate", "0", "0.2", "--threads", "2",
             "--no-progress"]
    paper_other = [a.paper, "--tasks", "5", "--obstacles", "12", "--a-max", "5", "--inflate", "0", "0.2", "--no-progress"]
    sharded("paper", paper, "--output", 3, work, "paper", a.compare, paper_other)

    online = [a.online, "--tasks", "2", "--obstacles", "12", "--seeds", "2", "--a-max", "8", "--disturbance", "executed",
              "noise:0.05", "--threads", "2"]
    online_other = [("1" if k > 0 and online[k - 1] == "--seeds" else x) for k, x in enumerate(online)]
    sharded("online", online, "--output", 9, work, "online", a.compare, online_other)  # 8 runs: shard 8 has none

    if shutil.which(a.statistics) is None and not Path(a.statistics).is_file():
        print(f"no {a.statistics} (Debian package ompl-demos): the OMPL Benchmark's database is not compared")
    else:
        bench = [a.benchmark, "--tasks", "4", "--obstacles", "12", "--planners", "AATSIPP,AA-SIPP,SIPP", "--time-limit", "2"]
        bench_other = bench + ["--seed", "2"]
        env_db = lambda d: run(["bash", a.db_script, d], what="benchmark-db.sh")
        sharded("ompl", bench, "--output", 3, work, "ompl", a.compare, bench_other, env_db)

    peer = os.environ.get("OMPL_AATSIPP_PEER_AASIPPM")
    harness = [sys.executable, a.harness, "--aatsipp", a.aatsipp]
    p = run(harness + ["--shard", "2/2", "--out", work / "refused"], 2, "compare_aasippm.py --shard 2/2")
    if "--shard" not in p.stderr or "2/2" not in p.stderr:
        fail(f"compare_aasippm.py --shard 2/2: the message does not name the option and the value: {p.stderr.strip()}")
    if not peer:
        print("no OMPL_AATSIPP_PEER_AASIPPM: the peer comparison's shards are not run (scripts/ci-peer.sh builds the peer)")
    else:
        cmd = harness + ["--peer", peer, "--family", "paper,peer-traffic", "--tasks", "2", "--obstacles", "6", "--time-limit", "10"]
        other = cmd + ["--seed", "2"]
        sharded("peer", cmd, "--out", 3, work, "peer", a.compare, other)
    print("PASS")


if __name__ == "__main__":
    main()
