#!/usr/bin/env python3
"""ST-RRT* side by side with AAt-SIPP in ompl_aatsipp_benchmark, through ompl_benchmark_statistics.

Runs the benchmark program on 3 tasks among 16 obstacles with a short time limit, then checks that
each task's .log holds both planners (ST-RRT*'s runs come from their own state space and are merged
into the task's log), that ompl_benchmark_statistics puts ST-RRT*'s rows in the database next to
AAt-SIPP's, and that the verdicts are consistent: a verified path was solved, has an arrival time no
earlier than the straight line at the robot's speed allows, and ST-RRT*'s first solution came
within the run's time; every ST-RRT* solution must pass verifyPlan, resting at the goal included.
"""
import sqlite3
import sys
from pathlib import Path

from check_harness import benchmark_parser, build_database, check, failures, find_statistics, run_benchmark

TASKS = 3
OBSTACLES = 16
TIME_LIMIT = 0.3
PLANNERS = ["AATSIPP", "ST-RRT*"]
SPEED = 1.0  # m/s, the warehouse robot's moveSpeed

def main():
    parser = benchmark_parser(__doc__, "ompl_aatsipp_benchmark executable built with ST-RRT*")
    args = parser.parse_args()

    statistics = find_statistics(args.statistics)
    if statistics is None:
        return 1
    work = Path(args.work_dir)
    r, logs = run_benchmark(args.benchmark, work, TASKS, OBSTACLES, 1, TIME_LIMIT, PLANNERS)
    check(any(line.startswith("ST-RRT*") for line in r.stdout.splitlines()), "summary has a ST-RRT* line")
    if failures:
        return 1
    for log in logs:
        text = log.read_text()
        check("\n2 planners\n" in text, "%s: 2 planners" % log.name)
        check("\ngeometric_ST-RRT*\n" in text and "\ngeometric_AATSIPP\n" in text, "%s: both planners' blocks" % log.name)

    db = work / "benchmark.db"
    build_database(statistics, logs, db)
    if failures:
        return 1
    con = sqlite3.connect(str(db))
    cur = con.cursor()
    check(cur.execute("SELECT COUNT(*) FROM experiments").fetchone()[0] == TASKS, "one experiment per task (not one per space)")
    names = sorted(n for (n,) in cur.execute("SELECT name FROM plannerConfigs"))
    check(names == sorted("geometric_" + p for p in PLANNERS), "planner configurations %s" % names)
    columns = {row[1] for row in cur.execute("PRAGMA table_info(runs)")}
    for c in ["verified", "arrival_time", "time_to_first_solution", "verifier_violations"]:
        check(c in columns, "runs has column '%s'" % c)
    if failures:
        return 1

    def rows(planner):
        return cur.execute("""SELECT solved, verified, arrival_time, time_to_first_solution, time, straight_line_distance
                              FROM runs JOIN plannerConfigs ON plannerConfigs.id = runs.plannerid
                              JOIN experiments ON experiments.id = runs.experimentid
                              WHERE plannerConfigs.name = ?""", ("geometric_" + planner,)).fetchall()

    for p in PLANNERS:
        rs = rows(p)
        check(len(rs) == TASKS, "%s: %d rows, one per task" % (p, len(rs)))
        check(all(v in (0, 1) for (_, v, *_) in rs), "%s: verified populated" % p)
        check(all(s == 1 for (s, v, *_) in rs if v == 1), "%s: every verified path was solved" % p)
        check(all(a is not None and a >= d / SPEED - 1e-6 for (_, v, a, _, _, d) in rs if v == 1),
              "%s: arrival time no earlier than the straight line allows" % p)
        check(all(f is not None and 0.0 < f <= t + 1e-6 for (s, _, _, f, t, _) in rs if s == 1),
              "%s: time to first solution recorded, within the run's time" % p)
    check(all(v == 1 for (_, v, *_) in rows("AATSIPP")), "AATSIPP: every path verified")
    check(all(v == 1 for (s, v, *_) in rows("ST-RRT*") if s == 1),
          "ST-RRT*: every solution passes verifyPlan (its goal asks that the robot can rest there from arrival on)")
    check(any(s == 1 for (s, *_) in rows("ST-RRT*")), "ST-RRT* solves at least one task (16 obstacles, %g s)" % TIME_LIMIT)
    con.close()
    print("%d failed" % len(failures) if failures else "all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
