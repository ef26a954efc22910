#!/usr/bin/env python3
"""The paper runner's Table 2 for AA-SIPP-m's own plans (--peer-aasippm).

Always: a --peer-aasippm that is not a file is refused before any work. With the peer's
executable in OMPL_AATSIPP_PEER_AASIPPM: the runner plans 3 tasks among 6 obstacles at inflate 0
and 0.2 with both planners; aa-sipp-m-runs.csv has one row per task, inflate and a_max; every
solved row's cost is the duration of the log AA-SIPP-m wrote, and written with the inflate it was
given; the success rates and costs of the table are recomputed from the CSV. Without the
executable the rest is skipped (exit 77)."""
import argparse
import csv
import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

INFLATES, A_MAX, TASKS = ["0", "0.2"], "5", 3


def fail(msg):
    sys.exit(f"FAIL: {msg}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runner", required=True)
    ap.add_argument("--work-dir", required=True)
    args = ap.parse_args()
    work = Path(args.work_dir)
    work.mkdir(parents=True, exist_ok=True)
    base = [args.runner, "--tasks", str(TASKS), "--obstacles", "6", "--inflate", *INFLATES, "--a-max", A_MAX,
            "--threads", "2", "--no-progress"]

    r = subprocess.run(base + ["--peer-aasippm", str(work / "missing"), "--output", str(work / "refused")],
                       capture_output=True, text=True, timeout=60)
    if r.returncode == 0 or "missing" not in r.stderr + r.stdout:
        fail(f"a missing --peer-aasippm was not refused by name: {r.returncode} {r.stderr}")
    if (work / "refused").exists():
        fail("the refused run wrote its output folder")

    peer = os.environ.get("OMPL_AATSIPP_PEER_AASIPPM")
    if not peer:
        print("OMPL_AATSIPP_PEER_AASIPPM is not set: the runs with AA-SIPP-m are skipped")
        sys.exit(77)
    out = work / "out"
    r = subprocess.run(base + ["--peer-aasippm", peer, "--output", str(out)], capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        fail(f"runner exited {r.returncode}: {r.stderr[-2000:]}")
    with open(out / "aa-sipp-m-runs.csv") as f:
        rows = list(csv.DictReader(f))
    if len(rows) != TASKS * len(INFLATES):
        fail(f"{len(rows)} rows in aa-sipp-m-runs.csv, expected {TASKS * len(INFLATES)}")
    for d, inflate in enumerate(INFLATES):
        for row in (x for x in rows if x["inflate"] == inflate):
            xml = out / "aa-sipp-m" / f"inflate_{d}" / f"task_{int(row['task']):03d}.xml"
            written = ET.parse(xml).getroot().find("algorithm/inflatecollisionintervals").text
            if float(written) != float(inflate):
                fail(f"{xml}: inflatecollisionintervals {written}, expected {inflate}")
            path = ET.parse(xml.with_name(xml.stem + "_log.xml")).getroot().find("log/agent/path")
            if (path.get("pathfound") == "true") != (row["solved"] == "1"):
                fail(f"{xml}: pathfound {path.get('pathfound')} but solved {row['solved']}")
            if row["solved"] == "1" and abs(float(path.get("duration")) - float(row["cost"])) > 1e-3:
                fail(f"{xml}: logged duration {path.get('duration')}, cost in the CSV {row['cost']}")
    if not any(x["solved"] == "1" for x in rows):
        fail("AA-SIPP-m solved none of the tasks")

    text = (out / "tables.md").read_text()
    head = "Table 2 for AA-SIPP-m's own plans"
    if head not in text:
        fail(f"tables.md has no '{head}'")
    lines = text[text.index(head):].splitlines()
    row = next(l for l in lines if l.startswith(f"| {A_MAX} |"))
    cells = [c.strip() for c in row.strip().strip("|").split("|")][1:]
    base0 = {x["task"]: float(x["cost"]) for x in rows if x["inflate"] == "0" and x["solved"] == "1"}
    for d, inflate in enumerate(INFLATES):
        sel = [x for x in rows if x["inflate"] == inflate and x["solved"] == "1"]
        success = 100.0 * sum(x["dynamic_free"] == "1" for x in sel) / max(len(sel), 1)
        got = float(cells[2 * d].split()[0])
        if abs(got - success) > 0.01 * max(1.0, success):
            fail(f"inflate {inflate}: success {got} in the table, {success} from the CSV")
        rel = [100.0 * float(x["cost"]) / base0[x["task"]] for x in sel if x["task"] in base0]
        cost = float(cells[2 * d + 1].split()[0])
        if rel and abs(cost - sum(rel) / len(rel)) > 0.01 * cost:
            fail(f"inflate {inflate}: cost {cost} in the table, {sum(rel) / len(rel)} from the CSV")
    print(f"ok: {len(rows)} runs of AA-SIPP-m's plans, table recomputed from the CSV")


if __name__ == "__main__":
    main()
