#!/usr/bin/env python3
"""Side-by-side table of AAt-SIPP-family planners and ST-RRT* from ompl_benchmark_statistics databases.

    benchmarks/compare_space_time_db.py 0.1=ompl_0.1.db 1=ompl_1.db 10=ompl_10.db

Each argument is TIME_LIMIT=DATABASE, a database made from the logs of one
`ompl_aatsipp_benchmark --time-limit TIME_LIMIT` run. Per database and planner: tasks, solved
(exact solution within the limit), valid (verifyPlan accepts the path), median time to the first
solution of the solved runs, and the mean arrival time of each planner on the tasks that it and
ST-RRT* both solve validly (with how many), in Markdown.
"""
import sqlite3
import statistics
import sys

REFERENCE = "ST-RRT*"


def rows(db):
    con = sqlite3.connect(db)
    cur = con.cursor()
    out = cur.execute("""SELECT plannerConfigs.name, experiments.task, runs.solved, runs.verified,
                                runs.time_to_first_solution, runs.arrival_time
                         FROM runs JOIN plannerConfigs ON plannerConfigs.id = runs.plannerid
                         JOIN experiments ON experiments.id = runs.experimentid""").fetchall()
    con.close()
    return [(n[len("geometric_"):] if n.startswith("geometric_") else n, t, s, v, f, a) for (n, t, s, v, f, a) in out]


def main():
    if len(sys.argv) < 2 or any("=" not in a for a in sys.argv[1:]):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    print("| time limit s | planner | tasks | solved | valid | time to first solution median ms | "
          "arrival time mean s, tasks both solve validly (n) |")
    print("|---|---|---|---|---|---|---|")
    for arg in sys.argv[1:]:
        limit, db = arg.split("=", 1)
        try:
            data = rows(db)
        except sqlite3.Error as e:
            print("compare_space_time_db.py: %s: %s" % (db, e), file=sys.stderr)
            return 2
        planners = []
        for r in data:
            if r[0] not in planners:
                planners.append(r[0])
        ref_valid = {t: a for (n, t, s, v, f, a) in data if n == REFERENCE and v == 1}
        for p in planners:
            mine = [r for r in data if r[0] == p]
            solved = [r for r in mine if r[2] == 1]
            valid = {t: a for (n, t, s, v, f, a) in mine if v == 1}
            first = [r[4] for r in solved if r[4] is not None]
            both = sorted(set(valid) & set(ref_valid))
            arrival = "%.1f (%d)" % (statistics.mean(valid[t] for t in both), len(both)) if both else "- (0)"
            print("| %s | %s | %d | %d | %d | %s | %s |" % (limit, p, len(mine), len(solved), len(valid),
                  "%.1f" % (1000 * statistics.median(first)) if first else "-", arrival))
    return 0


if __name__ == "__main__":
    sys.exit(main())
