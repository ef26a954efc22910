#!/usr/bin/env python3
"""ompl_aatsipp_benchmark -> .log files -> ompl_benchmark_statistics -> SQLite, checked row by row.

Runs the benchmark program on a small set (2 tasks, 16 obstacles, 1 run), turns the logs into a
database with OMPL's own script, and checks what Planner Arena will read: the planner names, one
row per task and planner, and the columns the benchmark adds (expansions, verified, arrival time).
OMPL's plots of these logs are benchmark_statistics_plots (test_benchmark_plots.py), Planner
Arena on this database is plannerarena_serves_benchmark_db (test_plannerarena.py).
"""
import sqlite3
import sys
from pathlib import Path

from check_harness import benchmark_parser, build_database, check, failures, find_statistics, run_benchmark

TASKS = 2
OBSTACLES = 16
RUNS = 1
SIPP_FAMILY = ["AATSIPP", "AA-SIPP", "SIPP", "AATSIPP inflate 0.2"]
STOCK = ["RRTConnect", "RRT", "RRT relaxed"]
PLANNERS = SIPP_FAMILY + STOCK
REQUIRED_COLUMNS = ["time", "memory", "solved", "status", "correct_solution", "best_cost", "expansions",
                    "generated_states", "verified", "arrival_time", "verifier_violations", "min_dynamic_clearance",
                    "graph_states", "search_exhausted"]

def main():
    parser = benchmark_parser(__doc__, "ompl_aatsipp_benchmark executable")
    parser.add_argument("--ompl-version", required=True, help="major.minor.patch of the OMPL the benchmark was built against")
    args = parser.parse_args()

    statistics = find_statistics(args.statistics)
    if statistics is None:
        return 1

    work = Path(args.work_dir)
    # Short time limit: the stock planners use all of it when they fail; AAt-SIPP needs milliseconds.
    _, logs = run_benchmark(args.benchmark, work, TASKS, OBSTACLES, RUNS, 0.5, PLANNERS)
    if failures:
        return 1

    db = work / "benchmark.db"
    build_database(statistics, logs, db)
    if failures:
        return 1

    con = sqlite3.connect(str(db))
    cur = con.cursor()
    check(cur.execute("SELECT COUNT(*) FROM experiments").fetchone()[0] == TASKS, "one experiment per task")
    experiments = cur.execute("SELECT name, version, task, obstacles FROM experiments ORDER BY task").fetchall()
    check([e[0] for e in experiments] == ["warehouse_seed1_%dobstacles_task_%03d" % (OBSTACLES, i) for i in range(TASKS)],
          "experiment names name the task (%s)" % [e[0] for e in experiments])
    check(all(e[1] == "OMPL " + args.ompl_version for e in experiments),
          "OMPL version recorded (%s, built against %s)" % (experiments[0][1], args.ompl_version))
    check([(e[2], e[3]) for e in experiments] == [(i, OBSTACLES) for i in range(TASKS)], "task and obstacles columns")
    names = {n for (n,) in cur.execute("SELECT name FROM plannerConfigs")}
    for p in PLANNERS:
        check("geometric_" + p in names, "planner '%s' present" % p)
    check(len(names) == len(PLANNERS), "no other planner configurations (%s)" % sorted(names))
    columns = {row[1] for row in cur.execute("PRAGMA table_info(runs)")}
    for c in REQUIRED_COLUMNS:
        check(c in columns, "runs has column '%s'" % c)
    exp_columns = {row[1] for row in cur.execute("PRAGMA table_info(experiments)")}
    for c in ["seed", "obstacles", "task"]:
        check(c in exp_columns, "experiments has column '%s'" % c)
    total = cur.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
    check(total == TASKS * len(PLANNERS) * RUNS, "runs has %d rows (expected %d)" % (total, TASKS * len(PLANNERS) * RUNS))
    if failures:
        return 1

    def rows(planner):
        return cur.execute("""SELECT solved, verified, expansions, generated_states, correct_solution, arrival_time,
                              best_cost, time FROM runs JOIN plannerConfigs ON plannerConfigs.id = runs.plannerid
                              WHERE plannerConfigs.name = ?""", ("geometric_" + planner,)).fetchall()

    for p in SIPP_FAMILY:
        rs = rows(p)
        check(len(rs) == TASKS * RUNS, "%s: %d rows" % (p, len(rs)))
        check(all(r[0] == 1 for r in rs), "%s: every task solved" % p)
        check(all(r[2] is not None and r[2] > 0 for r in rs), "%s: expansions populated" % p)
        check(all(r[3] is not None and r[3] >= r[2] for r in rs), "%s: generated states populated, >= expansions" % p)
        check(all(r[1] == 1 for r in rs), "%s: every path passes verifyPlan" % p)
        check(all(r[4] == 1 for r in rs), "%s: every path passes PathGeometric::check (correct solution)" % p)
        check(all(r[5] is not None and r[6] is not None and abs(r[5] - r[6]) < 1e-3 for r in rs),
              "%s: best cost = arrival time" % p)
        check(all(r[7] is not None and r[7] < 0.5 for r in rs), "%s: time recorded, under the limit" % p)
    for p in STOCK:
        rs = rows(p)
        check(len(rs) == TASKS * RUNS, "%s: %d rows" % (p, len(rs)))
        check(all(r[1] in (0, 1) for r in rs), "%s: verified populated" % p)
        check(all(r[1] == 0 for r in rs), "%s: no path passes verifyPlan (none is expected to)" % p)
    check(all(r[0] == 0 for r in rows("RRTConnect")), "RRTConnect solves nothing (its goal tree cannot grow backwards in time)")

    status_names = {v: d for (v, d) in cur.execute("SELECT value, description FROM enums WHERE name = 'status'")}
    check(status_names.get(6) == "Exact solution", "status enum stored")
    con.close()

    print("%d failed" % len(failures) if failures else "all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
