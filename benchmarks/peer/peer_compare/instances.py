"""The instance families: made once from --seed and cached in OUT/<family> while seed, sizes,
map and generator stay the same."""
import json
import math
import random

from .common import EXIT_USAGE, FAMILIES, INSTANCE_FORMAT, PEER_NAME, REPO, Failure, file_digest, write_atomic
from .files import (algorithm_xml, endpoints, free_cells, grid_xml, instance_xml, obstacles_xml, parse_xml, read_grid,
                    sections_of)
from .planners import run_process, tail

class FamilyInstances:
    def __init__(self, name, folder, files, description, notes):
        self.name, self.folder, self.files, self.description, self.notes = name, folder, files, description, notes


def manifest_matches(folder, key):
    m = folder / "instances.json"
    try:
        stored = json.loads(m.read_text())
    except (OSError, ValueError):
        return None
    if stored.get("key") != key or not all((folder / f).is_file() for f in stored.get("files", [])):
        return None
    return stored


def draw_tasks(rng, free, count, avoid, min_distance=0.0):
    """count (start, goal) pairs of free cells, start != goal, neither among avoid, at least min_distance apart."""
    usable = [c for c in free if c not in avoid]
    if len(usable) < 2:
        raise Failure("fewer than two free cells are left for the tasks")
    tasks, tries = [], 0
    while len(tasks) < count:
        tries += 1
        if tries > 1000 * count + 10000:
            raise Failure(f"could not draw {count} tasks at least {min_distance:g} cells long")
        s, g = rng.choice(usable), rng.choice(usable)
        if s != g and math.dist(s, g) >= min_distance:
            tasks.append((s, g))
    return tasks


def peer_prioritized(peer, folder, grid, count, rng, time_limit, key, log):
    """count obstacles: random distinct start and goal cells, planned by AA-SIPP-m as agents in its
    prioritized mode (fifo, random rescheduling until every agent has a path), read from its log.
    The log is reused while key (seed, count, map, peer) is the same: only the tasks are drawn again."""
    free = free_cells(grid)
    if len(free) < 2 * count:
        raise Failure(f"{len(free)} free cells are too few for {count} obstacles", EXIT_USAGE)
    cells = rng.sample(free, 2 * count)
    agents = [(cells[2 * i], cells[2 * i + 1]) for i in range(count)]
    src, logfile, stamp = folder / "obstacles.xml", folder / "obstacles_log.xml", folder / "obstacles.json"
    try:
        cached = json.loads(stamp.read_text()) == key and logfile.is_file()
    except (OSError, ValueError):
        cached = False
    wall = None
    if cached:
        log(f"  reusing the {count} obstacles {PEER_NAME} planned in {logfile}")
    else:
        write_atomic(src, instance_xml(agents, grid_xml(grid), algorithm_xml(time_limit, 2, rescheduling="random")))
        log(f"  planning {count} obstacles with {PEER_NAME}'s prioritized mode ({src})")
        if logfile.exists():
            logfile.unlink()
        p, wall = run_process([str(peer), src.name], folder, time_limit * 2 + 60)
        if p is None or p.returncode != 1 or not logfile.exists():
            raise Failure(f"{PEER_NAME} did not plan the obstacles in {src}" +
                          (" within its time" if p is None else f" (exit {p.returncode}):\n{tail(p.stdout)}"))
    root = parse_xml(logfile, f"{PEER_NAME}'s log")
    summary = root.find("log/summary")
    obstacles = []
    for a in root.findall("log/agent"):
        path = a.find("path")
        if path is None or path.get("pathfound") != "true":
            continue
        obstacles.append(("0.5", sections_of(path, logfile, f"agent {a.get('id')}")))
    if summary is None or len(obstacles) != count:
        raise Failure(f"{logfile}: {PEER_NAME} planned {len(obstacles)} of {count} obstacles in "
                      f"{summary.get('tries') if summary is not None else '?'} orders within <timelimit> {time_limit:g} s; "
                      "try another --seed or a larger --obstacle-time-limit")
    if not cached:
        write_atomic(stamp, json.dumps(key) + "\n")
    note = (f"{count} obstacles planned by {PEER_NAME}'s prioritized mode in {float(summary.get('runtime')):.2f} s "
            f"({summary.get('tries')} orders" + (f", process {wall / 1e3:.1f} s)" if wall is not None else ")"))
    return obstacles, note


def aatsipp_traffic(aatsipp, folder, map_path, count, tasks, seed, log):
    """The paper's set: `aatsipp generate --xml`; returns the obstacles and the tasks it drew."""
    gen = folder / "generate"
    cmd = [str(aatsipp), "generate", "--map", str(map_path), "--obstacles", str(count), "--tasks", str(tasks),
           "--seed", str(seed), "--xml", "--output", str(gen)]
    log("  " + " ".join(cmd))
    p, wall = run_process(cmd, folder, 3600)
    if p is None or p.returncode != 0:
        raise Failure("aatsipp generate failed" + ("" if p is None else f" (exit {p.returncode}):\n{tail(p.stdout)}\n{tail(p.stderr)}"))
    obstacles, pairs = None, []
    for t in range(tasks):
        f = gen / f"task_{t:03d}.xml"
        root = parse_xml(f, "a generated task")
        a = root.find("agents/agent")
        if a is None:
            raise Failure(f"{f}: no <agents><agent>")
        pairs.append(((int(a.get("start.x")), int(a.get("start.y"))), (int(a.get("goal.x")), int(a.get("goal.y")))))
        if obstacles is None:
            obstacles = [(o.get("size", "0.5"), sections_of(o, f, f"obstacle {o.get('id')}"))
                         for o in root.findall("dynamicobstacles/obstacle")]
    return obstacles, pairs, f"`aatsipp generate` ({aatsipp}): {tail(p.stdout, 1)}"


def make_family(name, args, peer, aatsipp, log):
    spec = FAMILIES[name]
    folder = args.out / name
    folder.mkdir(parents=True, exist_ok=True)
    tasks = args.tasks if args.tasks is not None else spec["tasks"]
    count = args.obstacles if args.obstacles is not None else spec["obstacles"]
    map_path = REPO / spec["map"] if name != "large" or args.large_map is None else args.large_map
    generator = (args.generate_with or aatsipp) if spec["traffic"] == "aatsipp" else peer
    key = {"format": INSTANCE_FORMAT, "family": name, "seed": args.seed, "tasks": tasks, "obstacles": count,
           "map": file_digest(map_path), "generator": file_digest(generator), "time_limit": args.time_limit,
           "min_distance": args.min_distance if name == "large" else 0}
    stored = None if args.regenerate else manifest_matches(folder, key)
    if stored:
        log(f"{name}: reusing the {len(stored['files'])} instances in {folder} (same seed, sizes, map and generator)")
        return FamilyInstances(name, folder, stored["files"], stored["description"], stored["notes"])

    grid = read_grid(map_path)
    rng = random.Random(f"{name}:{args.seed}")
    log(f"{name}: making {tasks} tasks among {count} obstacles on {map_path.name} in {folder}")
    if spec["traffic"] == "aatsipp":
        obstacles, pairs, note = aatsipp_traffic(generator, folder, map_path, count, tasks, args.seed, log)
    else:
        obstacle_key = {"format": INSTANCE_FORMAT, "family": name, "seed": args.seed, "obstacles": count,
                        "map": key["map"], "peer": key["generator"], "time_limit": args.obstacle_time_limit}
        obstacles, note = peer_prioritized(peer, folder, grid, count, rng, args.obstacle_time_limit, obstacle_key, log)
        avoid = set()
        for _, sections in obstacles:
            avoid.update(endpoints(sections))
        pairs = draw_tasks(rng, free_cells(grid), tasks, avoid, args.min_distance if name == "large" else 0.0)
    grid_part, algorithm_part, obstacles_part = grid_xml(grid), algorithm_xml(args.time_limit, 1), obstacles_xml(obstacles)
    files = []
    for t, pair in enumerate(pairs):
        f = f"task_{t:03d}.xml"
        write_atomic(folder / f, instance_xml([pair], grid_part, algorithm_part, obstacles_part))
        files.append(f)
    description = (f"{tasks} tasks among {len(obstacles)} obstacles on {map_path.name} ({len(grid[0])}x{len(grid)}), "
                   f"seed {args.seed}")
    notes = [note] + ([f"queries at least {args.min_distance:g} cells long"] if name == "large" else [])
    write_atomic(folder / "instances.json",
                 json.dumps({"key": key, "files": files, "description": description, "notes": notes}, indent=1) + "\n")
    return FamilyInstances(name, folder, files, description, notes)
