#!/usr/bin/env python3
"""The per-query table on a small generated set: every table is there, every solved plan is
verified, and the one-planner mode runs both environments and sums what it reports."""
import argparse
import subprocess
import sys


def tables(text):
    """The Markdown tables of the output, each as a list of rows (lists of cells), header first."""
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


def by_header(all_tables, first_column, second_column):
    found = [t for t in all_tables if t[0][0] == first_column and t[0][1] == second_column]
    if not found:
        sys.exit(f"no table whose header starts with '{first_column} | {second_column}'")
    return found


def check_solved_verified(table, what):
    head = table[0]
    s, v = head.index("solved"), head.index("verified")
    for row in table[1:]:
        solved, total = (int(x) for x in row[s].split("/"))
        if int(row[v]) != solved:
            sys.exit(f"{what}: {row[0]} {row[1]}: {row[v]} verified of {solved} solved")
        if solved == 0 or total == 0:
            sys.exit(f"{what}: {row[0]} {row[1]}: nothing solved ({row[s]})")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--query-table", required=True)
    args = ap.parse_args()
    configs = ["AATSIPP", "AA-SIPP", "SIPP"]
    run = subprocess.run([args.query_table, "--obstacles", "16", "--tasks", "3", "--repeat", "2", "--one-planner"],
                         capture_output=True, text=True, timeout=120)
    if run.returncode != 0:
        sys.exit(f"query table failed ({run.returncode}):\n{run.stdout}\n{run.stderr}")
    all_tables = tables(run.stdout)

    with_environment = by_header(all_tables, "configuration", "environment")
    per_query = next((t for t in with_environment if "wall median ms" in t[0]), None)
    one_planner = next((t for t in with_environment if "first query ms" in t[0]), None)
    if per_query is None or one_planner is None:
        sys.exit("no per-query table or no one-planner table")
    check_solved_verified(per_query, "per-query table")
    check_solved_verified(one_planner, "one-planner table")
    for t, what in ((per_query, "per-query table"), (one_planner, "one-planner table")):
        rows = {(r[0], r[1]) for r in t[1:]}
        for c in configs:
            for env in ("dynamic", "static"):
                if (c, env) not in rows:
                    sys.exit(f"{what}: no row for {c} {env}")

    ratios = by_header(all_tables, "configuration", "ratio of median CPU times (dynamic / static)")[0]
    shared = by_header(all_tables, "configuration", "one planner: ratio of median CPU times (dynamic / static)")[0]
    for t, what in ((ratios, "ratio table"), (shared, "one-planner ratio table")):
        if sorted(r[0] for r in t[1:]) != sorted(configs):
            sys.exit(f"{what}: rows {[r[0] for r in t[1:]]}, expected {configs}")
        for r in t[1:]:
            if not all(float(x) > 0 for x in r[1:4]):
                sys.exit(f"{what}: {r} has a ratio that is not positive")

    # The sums of the one-planner rows: at least the largest query's time, at most every task at
    # that time.
    head = one_planner[0]
    mx, med, sv = head.index("CPU max ms"), head.index("CPU median ms"), head.index("solved")
    for r in shared[1:]:
        sums = [float(x) for x in r[4].split("/")]
        for env, total in zip(("dynamic", "static"), sums):
            row = next(x for x in one_planner[1:] if x[0] == r[0] and x[1] == env)
            tasks = int(row[sv].split("/")[1])
            if not (float(row[mx]) - 1e-3 <= total <= tasks * float(row[mx]) + 1e-3):
                sys.exit(f"{r[0]} {env}: CPU of all queries {total} ms against a largest query of {row[mx]} ms")
            if float(row[med]) > float(row[mx]) + 1e-9:
                sys.exit(f"{r[0]} {env}: median {row[med]} above max {row[mx]}")
    print("query table: tables, verification and one-planner sums consistent")


if __name__ == "__main__":
    main()
