#!/usr/bin/env python3
"""Side-by-side benchmark of `aatsipp plan` against the authors' planner AA-SIPP-m.

Every instance is an AA-SIPP-m all-in-one XML file (one agent, the grid, the dynamic obstacles).
Both planners run on the same file, one after the other, the order alternating from task to task
(and from repeat to repeat). Planning time is AA-SIPP-m's <summary runtime> (constraints from the
obstacles plus the search) against the `time:` line of `aatsipp plan` (a fresh planner: table plus
search); each whole process is also timed by wall clock. Costs are arrival times at the goal: ours
`cost:`, AA-SIPP-m's <path duration> (the g of its goal node, which counts moves, waits and turns;
with a goal heading it includes the final turn, as ours does).

Instance families (deterministic from --seed):
  paper         the paper's set: `aatsipp generate --map data/warehouse-70x46.xml --xml`
  peer-traffic  the paper's map, obstacles planned by AA-SIPP-m's own prioritized mode
  large         data/warehouse-256x256.map, 500 obstacles planned by AA-SIPP-m's prioritized
                mode, queries at least --min-distance cells long

Standard library only. Without --peer nothing is compared: the script says so and exits 77.
"""
import argparse
import os
import sys
from pathlib import Path

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from peer_compare.common import EXIT_OK, EXIT_FAILED, EXIT_SKIPPED, EXIT_USAGE, FAMILIES, PEER_NAME, REPO, Failure, write_atomic
from peer_compare.files import is_connected, movingai_text, warehouse_256
from peer_compare.instances import make_family
from peer_compare.planners import compare_family
from peer_compare.report import family_report, overview, write_csv
from peer_compare.shards import grid_key, merge_families, parse_shard, read_shards, write_shard


def default_aatsipp():
    build = os.environ.get("OMPL_AATSIPP_BUILD_DIR") or str(REPO / "build")
    return Path(build) / "examples" / "aatsipp"


def parse_args(argv):
    ap = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog=("families: paper, peer-traffic, large (default: all three). Instances go to OUT/<family>/task_NNN.xml\n"
                "(with AA-SIPP-m's task_NNN_log.xml and our task_NNN.plan.json beside them); they are reused while\n"
                "seed, sizes, map and generator are the same. The tables go to stdout and OUT/report.md, one row\n"
                "per task to OUT/results.csv.\n\n"
                f"exit codes: {EXIT_OK} compared; {EXIT_FAILED} a planner crashed, or wrote output that cannot be read,\n"
                f"or an instance could not be made; {EXIT_USAGE} a bad option or input; {EXIT_SKIPPED} no --peer given, "
                "nothing compared."))
    ap.add_argument("--peer", type=Path, help=f"the {PEER_NAME} executable; without it the comparison is skipped")
    ap.add_argument("--aatsipp", type=Path, default=default_aatsipp(),
                    help="our command-line tool (default: $OMPL_AATSIPP_BUILD_DIR or build/, then examples/aatsipp: %(default)s)")
    ap.add_argument("--generate-with", type=Path, metavar="AATSIPP",
                    help="the aatsipp whose `generate` makes the paper family (default: --aatsipp), to compare builds on one set")
    ap.add_argument("--family", action="append", help="a family, or several separated by commas; may be repeated")
    ap.add_argument("--tasks", type=int, help="tasks per family (default: paper 100, peer-traffic 100, large 150)")
    ap.add_argument("--obstacles", type=int, help="obstacles per family (default: paper 128, peer-traffic 128, large 500)")
    ap.add_argument("--seed", type=int, default=1, help="seed of the obstacles and tasks (default %(default)s)")
    ap.add_argument("--out", type=Path, help="folder for the instances, logs, plans, report.md and results.csv")
    ap.add_argument("--repeat", type=int, default=1, help="runs of each planner per task; times are medians (default %(default)s)")
    ap.add_argument("--time-limit", type=float, default=60.0,
                    help="s per query: ours' --time-limit and AA-SIPP-m's <timelimit> (default %(default)s)")
    ap.add_argument("--obstacle-time-limit", type=float, default=600.0,
                    help="s: AA-SIPP-m's <timelimit> when it plans a family's obstacles (default %(default)s)")
    ap.add_argument("--min-distance", type=float, default=128.0,
                    help="large family: cells between start and goal at least (default %(default)s)")
    ap.add_argument("--large-map", type=Path, help="large family: the map (default data/warehouse-256x256.map)")
    ap.add_argument("--slowest", type=int, default=5, help="rows of the table of our slowest tasks (default %(default)s)")
    ap.add_argument("--regenerate", action="store_true", help="make the instances again even when the cached ones match")
    ap.add_argument("--progress", action="store_true", help="a line per task on stderr")
    ap.add_argument("--write-large-map", type=Path, metavar="PATH",
                    help="write the large family's generated map (MovingAI format) to PATH and exit")
    ap.add_argument("--shard", metavar="I/N",
                    help="compare only shard I of N: the tasks k (counted over the families in order) with k %% N = I; "
                         "OUT gets their rows and shard.json, the merge writes the tables")
    ap.add_argument("--merge", nargs="+", type=Path, metavar="DIR",
                    help="shard folders: write into --out what one run writes (give the shards' other options)")
    args = ap.parse_args(argv)
    if args.shard is not None:
        if args.merge:
            ap.error("--shard and --merge exclude each other")
        try:
            args.shard = parse_shard(args.shard)
        except ValueError as e:
            ap.error(f"--shard: {e}")

    names = []
    for item in args.family or ["paper,peer-traffic,large"]:
        for name in filter(None, (x.strip() for x in item.split(","))):
            if name not in FAMILIES:
                ap.error(f"--family: '{name}' is not one of {', '.join(FAMILIES)}")
            if name not in names:
                names.append(name)
    args.families = names
    for opt, lo in (("tasks", 1), ("obstacles", 1), ("repeat", 1), ("slowest", 0)):
        v = getattr(args, opt)
        if v is not None and v < lo:
            ap.error(f"--{opt.replace('_', '-')}: {v} is below {lo}")
    for opt in ("time_limit", "obstacle_time_limit"):
        if not getattr(args, opt) > 0:
            ap.error(f"--{opt.replace('_', '-')}: {getattr(args, opt)} is not positive")
    if args.min_distance < 0:
        ap.error(f"--min-distance: {args.min_distance} is negative")
    if args.write_large_map is None and args.peer is not None and args.out is None:
        ap.error("--out is required")
    return args


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    log = lambda msg: print(msg, file=sys.stderr, flush=True)
    if args.write_large_map is not None:
        grid = warehouse_256()
        write_atomic(args.write_large_map, movingai_text(grid))
        blocked = sum(map(sum, grid)) / (len(grid) * len(grid[0]))
        print(f"wrote {args.write_large_map}: {len(grid[0])}x{len(grid)}, {blocked * 100:.1f} % blocked, "
              f"{'connected' if is_connected(grid) else 'NOT connected'}")
        return EXIT_OK
    if args.peer is None:
        print(f"no --peer given: the comparison with {PEER_NAME} is skipped (exit {EXIT_SKIPPED}). Build {PEER_NAME} "
              "(see ../shared/peers/README.md or scripts/ci-peer.sh) and pass its executable as --peer PATH.")
        return EXIT_SKIPPED
    for what, exe in ((f"--peer ({PEER_NAME})", args.peer), ("--aatsipp", args.aatsipp), ("--generate-with", args.generate_with)):
        if exe is not None and (not exe.is_file() or not os.access(exe, os.X_OK)):
            raise Failure(f"{what}: {exe} is not an executable file", EXIT_USAGE)
    if args.generate_with is not None:
        args.generate_with = args.generate_with.resolve()
    peer, aatsipp = args.peer.resolve(), args.aatsipp.resolve()
    if args.large_map is not None:
        args.large_map = args.large_map.resolve()
    try:
        args.out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise Failure(f"--out: cannot create {args.out}: {e.strerror}", EXIT_USAGE) from e
    args.out = args.out.resolve()

    key = grid_key(args, peer, aatsipp)
    if args.merge:
        families = iter(merge_families(read_shards(args.merge, key), args.out))
    elif args.shard is not None:
        shard_rows, first = [], 0
        for name in args.families:
            fam = make_family(name, args, peer, aatsipp, log)
            only = {t for t in range(len(fam.files)) if (first + t) % args.shard[1] == args.shard[0]}
            first += len(fam.files)
            shard_rows.append((fam, compare_family(fam, args, peer, aatsipp, log, only)))
        write_csv(args.out / "results.csv", [r for _, rows in shard_rows for r in rows])
        write_shard(args.out, args.shard, key, shard_rows)
        (args.out / "report.md").unlink(missing_ok=True)  # an earlier run's, not this shard's
        print(f"shard {args.shard[0]}/{args.shard[1]}: {sum(len(rows) for _, rows in shard_rows)} tasks compared; wrote "
              f"{args.out / 'results.csv'} and {args.out / 'shard.json'} (the merge writes report.md)")
        return EXIT_OK
    else:
        families = ((fam, compare_family(fam, args, peer, aatsipp, log))
                    for fam in (make_family(name, args, peer, aatsipp, log) for name in args.families))

    all_rows, summaries, report = [], [], []
    head = (f"# `aatsipp plan` against {PEER_NAME}\n\n- ours: {aatsipp}\n- {PEER_NAME}: {peer}\n"
            f"- planning time: {PEER_NAME}'s <summary runtime> against the `time:` of `aatsipp plan`; "
            f"ratio = {PEER_NAME} / ours per task\n")
    print(head)
    for fam, rows in families:
        name = fam.name
        all_rows += rows
        write_csv(args.out / "results.csv", all_rows)
        text, s = family_report(fam, rows, args)
        print(text, flush=True)
        report.append(text)
        summaries.append((name, s))
    summary = "## all families\n\n" + overview(summaries)
    print(summary)
    write_atomic(args.out / "report.md", head + "\n" + "\n".join(report) + "\n" + summary)
    (args.out / "shard.json").unlink(missing_ok=True)  # an earlier shard's
    print(f"wrote {args.out / 'results.csv'} and {args.out / 'report.md'}")
    return EXIT_OK


if __name__ == "__main__":
    try:
        sys.exit(main())
    except Failure as e:
        print(f"compare_aasippm: {e}", file=sys.stderr)
        sys.exit(e.code)
    except KeyboardInterrupt:
        sys.exit(130)
