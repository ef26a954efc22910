#!/usr/bin/env python3
"""The side-by-side benchmark against AA-SIPP-m (benchmarks/peer/compare_aasippm.py).

Always: --help names the exit codes; without --peer the comparison is skipped with exit 77 and
nothing is written; a missing peer or an unknown family is refused with exit 2; the committed
large map is what the harness generates. With the peer's executable in OMPL_AATSIPP_PEER_AASIPPM:
the harness runs on a tiny set of every family, and every row of its tables is recomputed from
its CSV (solved counts, costs, times, ratios and their percentiles, the slowest tasks), the counts
add up, and a second run reuses the instances and gets the same solved tasks and costs. No timing
is checked against a threshold."""
import argparse
import csv
import math
import os
import statistics
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

FAMILIES = ["paper", "peer-traffic", "large"]
PEER = "AA-SIPP-m"
TASKS, OBSTACLES = 3, 6


def fail(msg):
    sys.exit(f"FAIL: {msg}")


def run(cmd, timeout=900):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)


def tables(text):
    """The Markdown tables of the output, each a list of rows (lists of cells), header first."""
    out, cur = [], []
    for line in text.splitlines():
        if line.startswith("|"):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if not all(set(c) <= {"-"} for c in cells):
                cur.append(cells)
        elif cur:
            out.append(cur)
            cur = []
    if cur:
        out.append(cur)
    return out


def table_starting(all_tables, first_cell):
    found = [t for t in all_tables if t[0][0] == first_cell]
    if len(found) != 1:
        fail(f"{len(found)} tables whose header starts with '{first_cell}', expected 1")
    return found[0]


def rows_by_label(table, labels, what):
    got = {r[0]: r for r in table[1:]}
    for label in labels:
        if label not in got:
            fail(f"{what}: no row '{label}' (rows: {list(got)})")
    return got


def close(printed, value, decimals, what):
    """printed was value formatted with this many decimals (half a unit of the last digit, plus float noise)."""
    try:
        p = float(printed)
    except ValueError:
        fail(f"{what}: '{printed}' is not a number")
    if not abs(p - value) <= 0.5 * 10 ** -decimals + 1e-9 * max(1.0, abs(value)):
        fail(f"{what}: printed {printed}, the CSV gives {value:.{decimals + 3}f}")


def deciles(values):
    """10th and 90th percentiles (linear interpolation: statistics' inclusive method)."""
    if len(values) == 1:
        return values[0], values[0]
    q = statistics.quantiles(values, n=10, method="inclusive")
    return q[0], q[8]


def check_help_and_refusals(harness, aatsipp, work):
    h = run([sys.executable, harness, "--help"])
    if h.returncode != 0 or "exit codes" not in h.stdout or "77" not in h.stdout:
        fail(f"--help (exit {h.returncode}) does not document the exit codes:\n{h.stdout}{h.stderr}")

    out = work / "skipped"
    s = run([sys.executable, harness, "--aatsipp", aatsipp, "--family", "paper", "--tasks", "1", "--out", str(out)])
    if s.returncode != 77 or "skipped" not in s.stdout:
        fail(f"without --peer: exit {s.returncode}, expected 77 and a message that the comparison is skipped:\n"
             f"{s.stdout}{s.stderr}")
    if (out / "results.csv").exists() or (out / "report.md").exists():
        fail("without --peer the harness still wrote results")

    missing = work / "no-such-dir" / PEER
    m = run([sys.executable, harness, "--peer", str(missing), "--aatsipp", aatsipp, "--out", str(work / "missing")])
    if m.returncode != 2 or str(missing) not in m.stderr:
        fail(f"a missing --peer: exit {m.returncode}, expected 2 and the path in the message:\n{m.stdout}{m.stderr}")
    u = run([sys.executable, harness, "--peer", sys.executable, "--family", "paper,nope", "--out", str(work / "u")])
    if u.returncode != 2 or "nope" not in u.stderr:
        fail(f"an unknown family: exit {u.returncode}, expected 2 naming it:\n{u.stderr}")

    generated = work / "large.map"
    g = run([sys.executable, harness, "--write-large-map", str(generated)])
    committed = Path(harness).resolve().parents[2] / "data" / "warehouse-256x256.map"
    if g.returncode != 0 or "connected" not in g.stdout or "NOT connected" in g.stdout:
        fail(f"--write-large-map (exit {g.returncode}): {g.stdout}{g.stderr}")
    if generated.read_text() != committed.read_text():
        fail(f"{committed} is not what --write-large-map generates")


def check_instance(path, obstacles):
    root = ET.parse(path).getroot()
    agents = root.findall("agents/agent")
    if len(agents) != 1:
        fail(f"{path}: {len(agents)} agents, expected 1")
    a = agents[0]
    for k, v in (("size", "0.5"), ("movespeed", "1"), ("rotationspeed", "1"), ("goal.heading", "-1")):
        if a.get(k) != v:
            fail(f"{path}: agent {k} = {a.get(k)}, expected {v}")
    n = len(root.findall("dynamicobstacles/obstacle"))
    if n != obstacles:
        fail(f"{path}: {n} obstacles, expected {obstacles}")
    if (a.get("start.x"), a.get("start.y")) == (a.get("goal.x"), a.get("goal.y")):
        fail(f"{path}: start and goal are the same cell")


def check_family(name, rows, all_tables, slowest):
    n = len(rows)
    if n != TASKS:
        fail(f"{name}: {n} CSV rows, expected {TASKS}")
    f = lambda r, k: float(r[k])
    for r in rows:
        if not Path(r["file"]).is_file():
            fail(f"{name}: {r['file']} of the CSV does not exist")
        for k in ("ours_ms", "peer_ms", "ours_wall_ms", "peer_wall_ms"):
            if not f(r, k) > 0:
                fail(f"{name} {r['task']}: {k} = {r[k]} is not positive")
        close(r["ratio"], f(r, "peer_ms") / f(r, "ours_ms"), 9, f"{name} {r['task']} ratio column")
        close(r["wall_ratio"], f(r, "peer_wall_ms") / f(r, "ours_wall_ms"), 9, f"{name} {r['task']} wall_ratio column")
        for who in ("ours", "peer"):
            if r[f"{who}_solved"] not in ("0", "1"):
                fail(f"{name} {r['task']}: {who}_solved = {r[who + '_solved']}")
            if r[f"{who}_solved"] == "1" and not f(r, f"{who}_cost") > 0:
                fail(f"{name} {r['task']}: solved by {who} without a positive cost")
        if r["ours_solved"] == "1" and r["ours_verified"] != "valid":
            fail(f"{name} {r['task']}: counted as solved by ours, but the verifier says '{r['ours_verified']}'")
    firsts = [r["first"] for r in rows]
    if any(a == b for a, b in zip(firsts, firsts[1:])) or set(firsts) != {"peer", "ours"}:
        fail(f"{name}: the planner that runs first does not alternate: {firsts}")

    main = table_starting(all_tables, name)
    if main[0] != [name, "ours", PEER]:
        fail(f"{name}: main table header {main[0]}")
    labels = ["solved", f"solved by {PEER}, not by ours", f"solved by ours, not by {PEER}", "plans the verifier rejected",
              "planning time, median ms", "planning time, sum ms", "slowest query of ours", f"slowest query of {PEER}",
              "tasks where ours is slower", "whole process, median ms"]
    got = rows_by_label(main, labels, f"{name} main table")

    ours_ok = sum(r["ours_solved"] == "1" for r in rows)
    peer_ok = sum(r["peer_solved"] == "1" for r in rows)
    both = [r for r in rows if r["ours_solved"] == "1" and r["peer_solved"] == "1"]
    peer_only = [r for r in rows if r["peer_solved"] == "1" and r["ours_solved"] == "0"]
    ours_only = [r for r in rows if r["ours_solved"] == "1" and r["peer_solved"] == "0"]
    neither = [r for r in rows if r["ours_solved"] == "0" and r["peer_solved"] == "0"]
    if len(both) + len(peer_only) + len(ours_only) + len(neither) != n:
        fail(f"{name}: solved classes do not add up to {n}")
    if got["solved"][1:] != [f"{ours_ok}/{n}", f"{peer_ok}/{n}"]:
        fail(f"{name}: solved row {got['solved']}, the CSV gives {ours_ok}/{n} and {peer_ok}/{n}")
    if int(got[f"solved by {PEER}, not by ours"][1]) != len(peer_only):
        fail(f"{name}: tasks only {PEER} solves: printed {got[f'solved by {PEER}, not by ours'][1]}, CSV {len(peer_only)}")
    if int(got[f"solved by ours, not by {PEER}"][1]) != len(ours_only):
        fail(f"{name}: tasks only ours solves: printed {got[f'solved by ours, not by {PEER}'][1]}, CSV {len(ours_only)}")
    if peer_ok - len(peer_only) != len(both) or ours_ok - len(ours_only) != len(both):
        fail(f"{name}: solved counts do not add up")

    cost_label = f"mean cost on the {len(both)} tasks both solved, s"
    cost = rows_by_label(main, [cost_label], f"{name} main table")[cost_label]
    if both:
        mo = statistics.fmean(f(r, "ours_cost") for r in both)
        mp = statistics.fmean(f(r, "peer_cost") for r in both)
        ours_cell, pct = cost[1].split(" (")
        close(ours_cell, mo, 3, f"{name} mean cost of ours")
        close(cost[2], mp, 3, f"{name} mean cost of {PEER}")
        close(pct.rstrip(" %)"), (mo / mp - 1) * 100, 2, f"{name} cost difference")

    ours_ms, peer_ms = [f(r, "ours_ms") for r in rows], [f(r, "peer_ms") for r in rows]
    close(got["planning time, median ms"][1], statistics.median(ours_ms), 3, f"{name} median of ours")
    close(got["planning time, median ms"][2], statistics.median(peer_ms), 3, f"{name} median of {PEER}")
    close(got["planning time, sum ms"][1], sum(ours_ms), 1, f"{name} sum of ours")
    close(got["planning time, sum ms"][2], sum(peer_ms), 1, f"{name} sum of {PEER}")
    close(got["whole process, median ms"][1], statistics.median(f(r, "ours_wall_ms") for r in rows), 1, f"{name} process")
    close(got["whole process, median ms"][2], statistics.median(f(r, "peer_wall_ms") for r in rows), 1, f"{name} process")
    so = max(rows, key=lambda r: f(r, "ours_ms"))
    sp = max(rows, key=lambda r: f(r, "peer_ms"))
    cell = got["slowest query of ours"][1]
    if so["task"] not in cell or f"{so['ours_expansions']} expansions" not in cell:
        fail(f"{name}: slowest query of ours '{cell}', the CSV gives {so['task']} with {so['ours_expansions']} expansions")
    close(cell.split(" ms")[0], f(so, "ours_ms"), 3, f"{name} slowest of ours")
    cell = got[f"slowest query of {PEER}"][2]
    if sp["task"] not in cell:
        fail(f"{name}: slowest query of {PEER} '{cell}', the CSV gives {sp['task']}")
    close(cell.split(" ms")[0], f(sp, "peer_ms"), 3, f"{name} slowest of {PEER}")
    ratios = [f(r, "ratio") for r in rows]
    if int(got["tasks where ours is slower"][1]) != sum(x < 1 for x in ratios):
        fail(f"{name}: tasks where ours is slower: printed {got['tasks where ours is slower'][1]}")

    rt = table_starting(all_tables, f"{name}: ratio {PEER} / ours")
    if rt[0][1:] != ["min", "p10", "median", "p90", "ratio of the sums"]:
        fail(f"{name}: ratio table header {rt[0]}")
    rr = rows_by_label(rt, ["planning time", "whole process"], f"{name} ratio table")
    wall = [f(r, "wall_ratio") for r in rows]
    for label, values, num, den in (("planning time", ratios, sum(peer_ms), sum(ours_ms)),
                                    ("whole process", wall, sum(f(r, "peer_wall_ms") for r in rows),
                                     sum(f(r, "ours_wall_ms") for r in rows))):
        p10, p90 = deciles(values)
        for printed, value, what in zip(rr[label][1:], (min(values), p10, statistics.median(values), p90, num / den),
                                        ("min", "p10", "median", "p90", "ratio of the sums")):
            close(printed, value, 2, f"{name} {label} {what}")
        if not float(rr[label][1]) <= float(rr[label][2]) <= float(rr[label][3]) <= float(rr[label][4]):
            fail(f"{name} {label}: min, p10, median, p90 are not in order: {rr[label]}")

    st = table_starting(all_tables, f"{name}: slowest {min(slowest, n)} of ours")
    want = [r["task"] for r in sorted(rows, key=lambda r: -f(r, "ours_ms"))[:slowest]]
    if [r[0] for r in st[1:]] != want:
        fail(f"{name}: slowest tasks {[r[0] for r in st[1:]]}, the CSV gives {want}")
    return ours_ok, peer_ok, len(peer_only)


def check_with_peer(harness, aatsipp, peer, work):
    out = work / "run"
    cmd = [sys.executable, harness, "--peer", peer, "--aatsipp", aatsipp, "--family", ",".join(FAMILIES),
           "--tasks", str(TASKS), "--obstacles", str(OBSTACLES), "--min-distance", "100", "--repeat", "2",
           "--slowest", "2", "--out", str(out)]
    p = run(cmd)
    if p.returncode != 0:
        fail(f"harness exit {p.returncode}:\n{p.stdout}\n{p.stderr}")
    with open(out / "results.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    all_tables = tables(p.stdout)
    report = (out / "report.md").read_text()
    overview = table_starting(all_tables, "family")
    by_family = {r[0]: r for r in overview[1:]}
    for name in FAMILIES:
        mine = [r for r in rows if r["family"] == name]
        for r in mine:
            check_instance(r["file"], OBSTACLES)
        ours_ok, peer_ok, peer_only = check_family(name, mine, all_tables, 2)
        o = by_family.get(name)
        if o is None:
            fail(f"overview: no row for {name}")
        if o[1] != str(TASKS) or o[2] != f"{ours_ok} / {peer_ok}" or o[3] != str(peer_only):
            fail(f"overview row {o}: the CSV gives {TASKS} tasks, {ours_ok} / {peer_ok} solved, {peer_only} {PEER} only")
        ratios = [float(r["ratio"]) for r in mine]
        close(o[5], min(ratios), 2, f"overview {name} min")
        close(o[7], statistics.median(ratios), 2, f"overview {name} median")
        if f"## {name}:" not in report:
            fail(f"report.md has no section for {name}")
    if len(rows) != TASKS * len(FAMILIES):
        fail(f"{len(rows)} CSV rows, expected {TASKS * len(FAMILIES)}")

    # The instances are deterministic and cached: the same options reuse them, and the plans agree.
    again = run(cmd[:cmd.index("--family") + 1] + ["peer-traffic"] + cmd[cmd.index("--family") + 2:])
    if again.returncode != 0 or "reusing" not in again.stderr:
        fail(f"second run (exit {again.returncode}) did not reuse the instances:\n{again.stderr}")
    with open(out / "results.csv", newline="") as fh:
        second = list(csv.DictReader(fh))
    first = [r for r in rows if r["family"] == "peer-traffic"]
    for a, b in zip(first, second):
        for k in ("task", "ours_solved", "peer_solved", "ours_cost", "peer_cost", "ours_expansions"):
            if a[k] != b[k]:
                fail(f"peer-traffic {a['task']}: {k} was {a[k]}, is {b[k]} on the same instance")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--harness", required=True)
    ap.add_argument("--aatsipp", required=True)
    ap.add_argument("--work-dir", required=True, type=Path)
    args = ap.parse_args()
    args.work_dir.mkdir(parents=True, exist_ok=True)
    check_help_and_refusals(args.harness, args.aatsipp, args.work_dir)
    peer = os.environ.get("OMPL_AATSIPP_PEER_AASIPPM", "")
    if not peer or not os.path.isfile(peer):
        print(f"OMPL_AATSIPP_PEER_AASIPPM is {'unset' if not peer else 'not a file: ' + peer}: checked the skip path "
              "and the refusals only (scripts/ci-peer.sh runs this test against a built AA-SIPP-m)")
        return
    check_with_peer(args.harness, args.aatsipp, peer, args.work_dir)
    print(f"the tables of every family agree with the CSV ({PEER}: {peer})")


if __name__ == "__main__":
    main()
