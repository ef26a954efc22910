"""Statistics and tables: one family's summary and report from its CSV rows, the overview of all
families, and the CSV file."""
import csv
import io
import math
import statistics

from .common import PEER_NAME, median, percentile, write_atomic
from .planners import CSV_FIELDS

def fmt_ratio(x):
    return "inf" if math.isinf(x) else f"{x:.2f}"


def family_summary(rows):
    """The numbers of one family's table, from its CSV rows (the test recomputes them the same way)."""
    n = len(rows)
    f = lambda r, k: float(r[k])
    ours_ok = [r for r in rows if r["ours_solved"] == 1]
    peer_ok = [r for r in rows if r["peer_solved"] == 1]
    both = [r for r in rows if r["ours_solved"] == 1 and r["peer_solved"] == 1]
    s = {
        "tasks": n,
        "ours_solved": len(ours_ok),
        "peer_solved": len(peer_ok),
        "both_solved": len(both),
        "peer_only": [r["task"] for r in rows if r["peer_solved"] == 1 and r["ours_solved"] != 1],
        "ours_only": [r["task"] for r in rows if r["ours_solved"] == 1 and r["peer_solved"] != 1],
        "rejected": [r["task"] for r in rows if r["ours_status"] == "Exact solution" and r["ours_verified"] != "valid"],
        "ours_sum": sum(f(r, "ours_ms") for r in rows),
        "peer_sum": sum(f(r, "peer_ms") for r in rows),
        "ours_median": median([f(r, "ours_ms") for r in rows]),
        "peer_median": median([f(r, "peer_ms") for r in rows]),
        "ours_wall_median": median([f(r, "ours_wall_ms") for r in rows]),
        "peer_wall_median": median([f(r, "peer_wall_ms") for r in rows]),
        "ours_wall_sum": sum(f(r, "ours_wall_ms") for r in rows),
        "peer_wall_sum": sum(f(r, "peer_wall_ms") for r in rows),
        "ours_slowest": max(rows, key=lambda r: f(r, "ours_ms")),
        "peer_slowest": max(rows, key=lambda r: f(r, "peer_ms")),
        "ratio": [f(r, "ratio") for r in rows],
        "wall_ratio": [f(r, "wall_ratio") for r in rows],
    }
    s["ours_cost"] = statistics.fmean(f(r, "ours_cost") for r in both) if both else math.nan
    s["peer_cost"] = statistics.fmean(f(r, "peer_cost") for r in both) if both else math.nan
    s["slower"] = sum(1 for x in s["ratio"] if x < 1.0)
    return s


def ratio_cells(values, num, den):
    return [fmt_ratio(min(values)), fmt_ratio(percentile(values, 0.1)), fmt_ratio(median(values)),
            fmt_ratio(percentile(values, 0.9)), fmt_ratio(num / den if den > 0 else math.inf)]


def family_report(fam, rows, args):
    s = family_summary(rows)
    out = io.StringIO()
    w = lambda line="": out.write(line + "\n")
    repeats = f"{args.repeat} repeat" + ("s" if args.repeat != 1 else "")
    w(f"## {fam.name}: {fam.description}, {repeats}")
    for note in fam.notes:
        w(f"- {note}")
    w(f"- instances and logs: {fam.folder}")
    w()
    n = s["tasks"]
    lst = lambda names: (", ".join(names[:10]) + (", ..." if len(names) > 10 else "")) if names else "-"
    os_, ps = s["ours_slowest"], s["peer_slowest"]
    exp = lambda r: r["ours_expansions"] if r["ours_expansions"] != "" else "?"
    w(f"| {fam.name} | ours | {PEER_NAME} |")
    w("|---|---|---|")
    w(f"| solved | {s['ours_solved']}/{n} | {s['peer_solved']}/{n} |")
    w(f"| solved by {PEER_NAME}, not by ours | {len(s['peer_only'])} | {lst(s['peer_only'])} |")
    w(f"| solved by ours, not by {PEER_NAME} | {len(s['ours_only'])} | {lst(s['ours_only'])} |")
    w(f"| plans the verifier rejected | {len(s['rejected'])} | {lst(s['rejected'])} |")
    if s["both_solved"]:
        diff = (s["ours_cost"] / s["peer_cost"] - 1.0) * 100.0
        w(f"| mean cost on the {s['both_solved']} tasks both solved, s | {s['ours_cost']:.3f} ({diff:+.2f} %) | "
          f"{s['peer_cost']:.3f} |")
    else:
        w("| mean cost on the 0 tasks both solved, s | - | - |")
    w(f"| planning time, median ms | {s['ours_median']:.3f} | {s['peer_median']:.3f} |")
    w(f"| planning time, sum ms | {s['ours_sum']:.1f} | {s['peer_sum']:.1f} |")
    w(f"| slowest query of ours | {float(os_['ours_ms']):.3f} ms, {os_['task']}, {exp(os_)} expansions | "
      f"{float(os_['peer_ms']):.3f} ms |")
    w(f"| slowest query of {PEER_NAME} | {float(ps['ours_ms']):.3f} ms, {exp(ps)} expansions | "
      f"{float(ps['peer_ms']):.3f} ms, {ps['task']} |")
    w(f"| tasks where ours is slower | {s['slower']} | |")
    w(f"| whole process, median ms | {s['ours_wall_median']:.1f} | {s['peer_wall_median']:.1f} |")
    w()
    w(f"| {fam.name}: ratio {PEER_NAME} / ours | min | p10 | median | p90 | ratio of the sums |")
    w("|---|---|---|---|---|---|")
    w("| planning time | " + " | ".join(ratio_cells(s["ratio"], s["peer_sum"], s["ours_sum"])) + " |")
    w("| whole process | " + " | ".join(ratio_cells(s["wall_ratio"], s["peer_wall_sum"], s["ours_wall_sum"])) + " |")
    w()
    k = min(args.slowest, n)
    w(f"| {fam.name}: slowest {k} of ours | ours ms | expansions | {PEER_NAME} ms | ratio | file |")
    w("|---|---|---|---|---|---|")
    for r in sorted(rows, key=lambda r: -float(r["ours_ms"]))[:k]:
        w(f"| {r['task']} | {float(r['ours_ms']):.3f} | {exp(r)} | {float(r['peer_ms']):.3f} | "
          f"{fmt_ratio(float(r['ratio']))} | {r['file']} |")
    w()
    return out.getvalue(), s


def overview(summaries):
    out = io.StringIO()
    out.write(f"| family | tasks | solved ours / {PEER_NAME} | {PEER_NAME} only | mean cost ours vs {PEER_NAME} | "
              "ratio min | p10 | median | ratio of the sums | whole process, ratio of medians |\n")
    out.write("|---|---|---|---|---|---|---|---|---|---|\n")
    for name, s in summaries:
        cost = f"{(s['ours_cost'] / s['peer_cost'] - 1.0) * 100.0:+.2f} %" if s["both_solved"] else "-"
        wall = s["peer_wall_median"] / s["ours_wall_median"] if s["ours_wall_median"] > 0 else math.inf
        out.write(f"| {name} | {s['tasks']} | {s['ours_solved']} / {s['peer_solved']} | {len(s['peer_only'])} | {cost} | "
                  f"{fmt_ratio(min(s['ratio']))} | {fmt_ratio(percentile(s['ratio'], 0.1))} | "
                  f"{fmt_ratio(median(s['ratio']))} | "
                  f"{fmt_ratio(s['peer_sum'] / s['ours_sum'] if s['ours_sum'] > 0 else math.inf)} | {fmt_ratio(wall)} |\n")
    return out.getvalue()


def write_csv(path, rows):
    buf = io.StringIO()
    wr = csv.DictWriter(buf, fieldnames=CSV_FIELDS, lineterminator="\n")
    wr.writeheader()
    wr.writerows(rows)
    write_atomic(path, buf.getvalue())
