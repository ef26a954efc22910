#!/usr/bin/env python3
"""Compares two result folders of one runner, byte for byte except the columns that hold timings.

  compare_results.py paper|online|ompl|peer EXPECTED ACTUAL

Where each runner measures time (docs/cluster.md), the value is left out of the comparison:
  paper   runs.csv planning_ms; tables.md the "Wall time ... on N threads." of its first line
  online  runs.csv latency_max_ms, wall_s; replans.csv latency_ms, cpu_latency_ms; tables.md the
          columns "CPU latency p50 / p99 / max (ms)" and "wall p99 (ms)", and "wall ... threads."
  ompl    benchmark.db (ompl_benchmark_statistics of the folder's logs): experiments.totaltime,
          hostname, cpuinfo, date, seed, setup; runs.time, memory; the progress table (sampled in time)
  peer    results.csv ours_ms, ours_wall_ms, peer_ms, peer_search_ms, peer_wall_ms, ratio, wall_ratio;
          report.md only its rows without times (solved, solved by one only, rejected, mean cost);
          the paths of the folders themselves read as OUT
Exit 0 when equal; 1 with the first differences; 2 on a bad argument or a missing file.
Standard library only.
"""
import csv
import io
import re
import sqlite3
import sys
from pathlib import Path

TIMING_COLUMNS = {
    ("paper", "runs.csv"): {"planning_ms"},
    ("online", "runs.csv"): {"latency_max_ms", "wall_s"},
    ("online", "replans.csv"): {"latency_ms", "cpu_latency_ms"},
    ("peer", "results.csv"): {"ours_ms", "ours_wall_ms", "peer_ms", "peer_search_ms", "peer_wall_ms", "ratio", "wall_ratio"},
}
FILES = {
    "paper": ["runs.csv", "collisions.csv", "tables.md"],
    "online": ["runs.csv", "replans.csv", "tables.md"],
    "ompl": ["benchmark.db"],
    "peer": ["results.csv", "report.md"],
}
DB_TIMING = {"experiments": {"totaltime", "hostname", "cpuinfo", "date", "seed", "setup"}, "runs": {"time", "memory"}}
WALL = re.compile(r"[Ww]all (time )?[0-9.]+ s on [0-9]+ threads\.")
PEER_ROWS = ("| solved |", "| solved by ", "| plans the verifier rejected |", "| mean cost on the ")


def read(path):
    try:
        return path.read_bytes().decode()
    except OSError as e:
        print(f"compare_results: cannot read {path}: {e.strerror}", file=sys.stderr)
        sys.exit(2)


def csv_rows(text, drop):
    rows = list(csv.reader(io.StringIO(text)))
    if not rows:
        return rows
    keep = [k for k, name in enumerate(rows[0]) if name not in drop]
    return [[r[k] if k < len(r) else None for k in keep] for r in rows]


def md_lines(kind, text):
    lines = [WALL.sub("wall (timing)", line) for line in text.splitlines()]
    if kind == "peer":
        return [line for line in lines if line.startswith(PEER_ROWS) or line.startswith("## ")]
    if kind == "online":
        out, drop = [], set()
        for line in lines:
            if line.startswith("|"):
                cells = line.strip().strip("|").split("|")
                if "CPU latency" in line:
                    drop = {k for k, c in enumerate(cells) if "latency" in c or "wall p99" in c}
                line = "|".join(c for k, c in enumerate(cells) if k not in drop)
            out.append(line)
        return out
    return lines


def db_rows(path):
    if not path.is_file():
        print(f"compare_results: no {path}", file=sys.stderr)
        sys.exit(2)
    con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    out = {}
    for (table,) in con.execute("SELECT name FROM sqlite_master WHERE type='table' ORDER BY name"):
        if table in ("progress", "sqlite_sequence"):
            continue
        cols = [r[1] for r in con.execute(f"PRAGMA table_info('{table}')") if r[1] not in DB_TIMING.get(table, ())]
        out[table] = [cols] + [list(r) for r in con.execute(f"SELECT {', '.join(map(repr, cols))} FROM '{table}' ORDER BY rowid")]
    return out


def first_difference(name, a, b):
    for k, (x, y) in enumerate(zip(a, b)):
        if x != y:
            return f"{name}: item {k + 1} differs:\n  expected {x}\n  actual   {y}"
    if len(a) != len(b):
        return f"{name}: {len(a)} items expected, {len(b)} found"
    return None


def main(argv):
    if len(argv) != 3 or argv[0] not in FILES:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    kind, expected, actual = argv[0], Path(argv[1]), Path(argv[2])
    problems = []
    for name in FILES[kind]:
        if name.endswith(".db"):
            a, b = db_rows(expected / name), db_rows(actual / name)
            for table in sorted(set(a) | set(b)):
                d = first_difference(f"{name} table {table}", a.get(table, []), b.get(table, []))
                if d:
                    problems.append(d)
            continue
        a, b = read(expected / name), read(actual / name)
        if kind == "peer":  # paths of instances name the run's own folder
            a, b = a.replace(str(expected.resolve()), "OUT"), b.replace(str(actual.resolve()), "OUT")
        if name.endswith(".csv"):
            drop = TIMING_COLUMNS.get((kind, name), set())
            d = first_difference(name, csv_rows(a, drop), csv_rows(b, drop))
        else:
            d = first_difference(name, md_lines(kind, a), md_lines(kind, b))
        if d:
            problems.append(d)
    for p in problems:
        print(p)
    if not problems:
        print(f"{expected} and {actual}: the same {kind} results ({', '.join(FILES[kind])}; timings left out)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
