#!/usr/bin/env python3
"""Per-planner summary of an ompl_benchmark_statistics database, as a Markdown table.

    benchmarks/summarize_benchmark_db.py benchmark.db

Aggregates over all experiments (one per task) of the database made from ompl_aatsipp_benchmark's
logs: runs, solved (exact), correct solution (PathGeometric::check), verified (verifyPlan), planning
time quantiles, arrival time and expansions. Columns a planner does not report show "-".
"""
import sqlite3
import sys


def quantile(values, q):
    """Linear interpolation between closest ranks, as the C++ benchmarks do."""
    v = sorted(values)
    if not v:
        return None
    pos = q * (len(v) - 1)
    lo = int(pos)
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (pos - lo) * (v[hi] - v[lo])


def fmt(x, spec):
    return "-" if x is None else format(x, spec)


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    con = sqlite3.connect(sys.argv[1])
    cols = {row[1] for row in con.execute("PRAGMA table_info(runs)")}

    def col(name):
        return name if name in cols else "NULL"

    planners = [row[0] for row in con.execute("SELECT name FROM plannerConfigs ORDER BY id")]
    print("| planner | runs | solved | correct solution | verified | time median ms | time p90 ms | time max ms | "
          "arrival time mean s (verified) | expansions median | memory median MB |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for name in planners:
        rows = con.execute(
            "SELECT solved, %s, %s, time, %s, %s, memory FROM runs JOIN plannerConfigs ON plannerConfigs.id = runs.plannerid "
            "WHERE plannerConfigs.name = ?" % (col("correct_solution"), col("verified"), col("arrival_time"), col("expansions")),
            (name,)).fetchall()
        times = [1e3 * r[3] for r in rows if r[3] is not None]
        arrivals = [r[4] for r in rows if r[2] == 1 and r[4] is not None]
        expansions = [r[5] for r in rows if r[5] is not None]
        memory = [r[6] for r in rows if r[6] is not None]
        print("| %s | %d | %d | %d | %d | %s | %s | %s | %s | %s | %s |" % (
            name.replace("geometric_", ""), len(rows), sum(r[0] or 0 for r in rows), sum(r[1] or 0 for r in rows),
            sum(r[2] or 0 for r in rows), fmt(quantile(times, 0.5), ".3f"), fmt(quantile(times, 0.9), ".3f"),
            fmt(quantile(times, 1.0), ".3f"), fmt(sum(arrivals) / len(arrivals) if arrivals else None, ".2f"),
            fmt(quantile(expansions, 0.5), ".0f"), fmt(quantile(memory, 0.5), ".2f")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
