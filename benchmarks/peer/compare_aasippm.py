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
import csv
import hashlib
import io
import json
import math
import os
import random
import re
import statistics
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path
from xml.sax.saxutils import quoteattr

EXIT_OK = 0
EXIT_FAILED = 1  # a planner crashed or wrote output that cannot be read; an instance could not be made
EXIT_USAGE = 2  # a bad option or input file
EXIT_SKIPPED = 77  # no --peer: nothing compared (the Automake convention for a skipped test)

REPO = Path(__file__).resolve().parents[2]
PEER_NAME = "AA-SIPP-m"
INSTANCE_FORMAT = 1  # bump when the files a family writes change, so cached instances are rebuilt

FAMILIES = {
    "paper": {"map": "data/warehouse-70x46.xml", "obstacles": 128, "tasks": 100, "traffic": "aatsipp"},
    "peer-traffic": {"map": "data/warehouse-70x46.xml", "obstacles": 128, "tasks": 100, "traffic": "peer"},
    "large": {"map": "data/warehouse-256x256.map", "obstacles": 500, "tasks": 150, "traffic": "peer"},
}

# The robot and the obstacles of every family: the paper's disk of radius 0.5 cells, 1 cell/s, and
# AA-SIPP-m's rotationspeed 1, which both planners read as 180 degrees/s (AA-SIPP-m times a turn
# of d degrees as d / (rotationspeed * 180), ours reads rotationspeed * pi rad/s).
AGENT = {"size": "0.5", "movespeed": "1", "rotationspeed": "1", "start.heading": "0", "goal.heading": "-1"}


class Failure(Exception):
    def __init__(self, message, code=EXIT_FAILED):
        super().__init__(message)
        self.code = code


# ------------------------------------------------------------------ small helpers

def write_atomic(path, text):
    """Writes text to path through a temporary file in the same folder and a rename."""
    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name + ".", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", newline="") as f:
            f.write(text)
        os.replace(tmp, path)
    except OSError as e:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise Failure(f"cannot write {path}: {e.strerror or e}") from e


def percentile(values, q):
    """Linear interpolation between the order statistics (numpy's default, PERCENTILE.INC)."""
    s = sorted(values)
    if not s:
        return math.nan
    pos = q * (len(s) - 1)
    lo = math.floor(pos)
    hi = min(lo + 1, len(s) - 1)
    return s[lo] + (s[hi] - s[lo]) * (pos - lo)


def median(values):
    return percentile(values, 0.5)


def file_digest(path):
    h = hashlib.sha256()
    try:
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
    except OSError as e:
        raise Failure(f"cannot read {path}: {e.strerror}", EXIT_USAGE) from e
    return h.hexdigest()[:16]


def lcg(seed):
    """A 64-bit linear congruential generator (Knuth's MMIX constants): the same numbers on every Python."""
    state = seed
    while True:
        state = (state * 6364136223846793005 + 1442695040888963407) % (1 << 64)
        yield state >> 33


# ------------------------------------------------------------------ maps

def warehouse_256():
    """The large family's map: 256x256 cells, racks of 2 rows by 8 to 14 cells in a free margin of
    6 cells, aisles of 2 cells between rack rows and 3 between rack ends, a cross aisle of 5 every
    10 rack rows and of 6 every 5 racks, one rack in about 12 left out. 28.7 % blocked, connected."""
    size, margin = 256, 6
    grid = [[0] * size for _ in range(size)]
    rnd = lcg(256)
    y, band = margin, 0
    while y + 2 <= size - margin:
        x, rack = margin, 0
        while True:
            length = 8 + next(rnd) % 7
            if x + length > size - margin:
                break
            if next(rnd) % 12 != 0:
                for yy in range(y, y + 2):
                    for xx in range(x, x + length):
                        grid[yy][xx] = 1
            rack += 1
            x += length + (6 if rack % 5 == 0 else 3)
        band += 1
        y += 2 + (5 if band % 10 == 0 else 2)
    return grid


def movingai_text(grid):
    rows = ["".join("@" if c else "." for c in row) for row in grid]
    return f"type octile\nheight {len(grid)}\nwidth {len(grid[0])}\nmap\n" + "\n".join(rows) + "\n"


def read_grid(path):
    """A grid of 0 (free) and 1 (blocked), row 0 at the top: an AA-SIPP-m map .xml or a MovingAI .map."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as e:
        raise Failure(f"cannot read map {path}: {e.strerror}", EXIT_USAGE) from e
    if path.suffix == ".map":
        lines = text.splitlines()
        head = {}
        for n, line in enumerate(lines[:4], 1):
            parts = line.split()
            if parts and parts[0] in ("type", "height", "width") and len(parts) == 2:
                head[parts[0]] = parts[1]
            elif parts != ["map"]:
                raise Failure(f"{path}:{n}: expected 'type', 'height', 'width' and 'map' lines, read '{line}'", EXIT_USAGE)
        try:
            h, w = int(head["height"]), int(head["width"])
        except (KeyError, ValueError) as e:
            raise Failure(f"{path}: no valid 'height' and 'width' lines", EXIT_USAGE) from e
        rows = lines[4:4 + h]
        if len(rows) != h:
            raise Failure(f"{path}: {len(rows)} rows, height says {h}", EXIT_USAGE)
        grid = []
        for n, row in enumerate(rows, 5):
            if len(row) != w:
                raise Failure(f"{path}:{n}: {len(row)} characters, width says {w}", EXIT_USAGE)
            bad = set(row) - set(".GS@OTW")
            if bad:
                raise Failure(f"{path}:{n}: unknown map character '{sorted(bad)[0]}'", EXIT_USAGE)
            grid.append([0 if c in ".GS" else 1 for c in row])
        return grid
    try:
        root = ET.fromstring(text)
    except ET.ParseError as e:
        raise Failure(f"{path}: not XML ({e})", EXIT_USAGE) from e
    g = root.find("map/grid")
    if g is None:
        raise Failure(f"{path}: no <map><grid> element", EXIT_USAGE)
    grid = []
    for n, row in enumerate(g.findall("row")):
        cells = (row.text or "").split()
        if any(c not in ("0", "1") for c in cells):
            raise Failure(f"{path}: <row> {n} holds a value other than 0 and 1", EXIT_USAGE)
        grid.append([int(c) for c in cells])
    try:
        w, h = int(g.get("width")), int(g.get("height"))
    except (TypeError, ValueError) as e:
        raise Failure(f"{path}: <grid> needs integer width and height", EXIT_USAGE) from e
    if len(grid) != h or any(len(r) != w for r in grid):
        raise Failure(f"{path}: the rows do not make a {w}x{h} grid", EXIT_USAGE)
    return grid


def free_cells(grid):
    return [(x, y) for y, row in enumerate(grid) for x, c in enumerate(row) if c == 0]


def is_connected(grid):
    cells = free_cells(grid)
    if not cells:
        return False
    seen, todo = {cells[0]}, [cells[0]]
    while todo:
        x, y = todo.pop()
        for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            if 0 <= ny < len(grid) and 0 <= nx < len(grid[0]) and grid[ny][nx] == 0 and (nx, ny) not in seen:
                seen.add((nx, ny))
                todo.append((nx, ny))
    return len(seen) == len(cells)


# ------------------------------------------------------------------ AA-SIPP-m files

def grid_xml(grid):
    rows = "".join(f"      <row>{' '.join(map(str, r))}</row>\n" for r in grid)
    return f'  <map>\n    <grid width="{len(grid[0])}" height="{len(grid)}">\n{rows}    </grid>\n  </map>\n'


def algorithm_xml(time_limit, loglevel, rescheduling="no"):
    return ("  <algorithm>\n"
            "    <allowanyangle>true</allowanyangle>\n"
            "    <connectedness>2</connectedness>\n"
            "    <planforturns>true</planforturns>\n"
            "    <inflatecollisionintervals>0</inflatecollisionintervals>\n"
            "    <waitbeforemove>0</waitbeforemove>\n"
            "    <startsafeinterval>0</startsafeinterval>\n"
            "    <prioritization>fifo</prioritization>\n"
            f"    <rescheduling>{rescheduling}</rescheduling>\n"
            f"    <timelimit>{time_limit:g}</timelimit>\n"
            "  </algorithm>\n"
            f"  <options>\n    <loglevel>{loglevel}</loglevel>\n    <logpath/>\n    <logfilename/>\n  </options>\n")


def agent_xml(i, start, goal):
    attrs = {"id": str(i), "start.x": start[0], "start.y": start[1], "goal.x": goal[0], "goal.y": goal[1], **AGENT}
    return "    <agent " + " ".join(f"{k}={quoteattr(str(v))}" for k, v in attrs.items()) + "/>\n"


def obstacles_xml(obstacles):
    """obstacles: list of (size, [section attribute dicts])."""
    out = ["  <dynamicobstacles>\n"]
    for i, (size, sections) in enumerate(obstacles):
        out.append(f'    <obstacle id="{i}" size={quoteattr(size)}>\n')
        for s in sections:
            out.append("      <section " + " ".join(f"{k}={quoteattr(v)}" for k, v in s.items()) + "/>\n")
        out.append("    </obstacle>\n")
    out.append("  </dynamicobstacles>\n")
    return "".join(out)


def instance_xml(agents, grid_part, algorithm_part, obstacles_part=""):
    body = "".join(agent_xml(i, s, g) for i, (s, g) in enumerate(agents))
    return (f'<?xml version="1.0" encoding="UTF-8"?>\n<root>\n  <agents number="{len(agents)}">\n{body}  </agents>\n'
            f"{grid_part}{algorithm_part}{obstacles_part}</root>\n")


SECTION_KEYS = ("id", "start.x", "start.y", "goal.x", "goal.y", "duration")


def parse_xml(path, what):
    try:
        return ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise Failure(f"{path}: cannot read {what}: {e}") from e


def sections_of(parent, path, owner):
    """The sections of a path or an obstacle, headings left out (AA-SIPP-m's logs mirror some)."""
    out = []
    for s in parent.findall("section"):
        missing = [k for k in SECTION_KEYS if s.get(k) is None]
        if missing:
            raise Failure(f"{path}: {owner}: <section> without '{missing[0]}'")
        out.append({k: s.get(k) for k in SECTION_KEYS})
    if not out:
        raise Failure(f"{path}: {owner} has no <section>")
    return out


def endpoints(sections):
    first, last = sections[0], sections[-1]
    return (int(first["start.x"]), int(first["start.y"])), (int(last["goal.x"]), int(last["goal.y"]))


# ------------------------------------------------------------------ running the planners

def run_process(cmd, cwd, timeout):
    begin = time.perf_counter()
    try:
        p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, timeout * 1e3
    except OSError as e:
        raise Failure(f"cannot run {cmd[0]}: {e.strerror or e}") from e
    return p, (time.perf_counter() - begin) * 1e3


def tail(text, lines=12):
    return "\n".join((text or "").strip().splitlines()[-lines:])


def run_peer(peer, xml, timeout):
    """AA-SIPP-m on one file: solved, cost (s), planning ms (<summary runtime>), process wall ms."""
    log = xml.with_name(xml.stem + "_log.xml")
    if log.exists():
        log.unlink()
    p, wall = run_process([str(peer), xml.name], xml.parent, timeout)
    if p is None:
        return {"solved": False, "cost": None, "ms": wall, "search_ms": None, "wall_ms": wall, "note": "process timeout"}
    # AA-SIPP-m returns 1 after a search and 0 when it rejects its input.
    if p.returncode != 1 or not log.exists():
        raise Failure(f"{PEER_NAME} failed on {xml} (exit {p.returncode}, log {'missing' if not log.exists() else log}):\n"
                      f"{tail(p.stdout)}\n{tail(p.stderr)}")
    root = parse_xml(log, f"{PEER_NAME}'s log")
    summary = root.find("log/summary")
    if summary is None or summary.get("runtime") is None:
        raise Failure(f"{log}: no <summary runtime=...>")
    solved = (summary.get("agentssolved") or "").split(" ")[0] == "1"
    cost, search = None, None
    path = root.find("log/agent/path")
    if path is not None and path.get("runtime") is not None:
        search = float(path.get("runtime")) * 1e3
    if solved:
        if path is None or path.get("pathfound") != "true" or path.get("duration") is None:
            raise Failure(f"{log}: the summary says solved but there is no <path pathfound=\"true\" duration=...>")
        cost = float(path.get("duration"))
    return {"solved": solved, "cost": cost, "ms": float(summary.get("runtime")) * 1e3, "search_ms": search, "wall_ms": wall,
            "note": ""}


OURS_LINE = {
    "status": re.compile(r"^status:\s+(.+?)\s*$", re.M),
    "cost": re.compile(r"^cost:\s+([0-9.eE+-]+) s", re.M),
    "expansions": re.compile(r"^expansions:\s+(\d+)", re.M),
    "time": re.compile(r"^time:\s+([0-9.eE+-]+) ms", re.M),
    "verified": re.compile(r"^verified:\s+(\w+)", re.M),
}


def run_ours(aatsipp, xml, time_limit, timeout):
    """`aatsipp plan FILE -o OUT`: solved (exact and verified), cost, expansions, `time:` ms, wall ms."""
    plan = xml.with_name(xml.stem + ".plan.json")
    if plan.exists():
        plan.unlink()
    p, wall = run_process([str(aatsipp), "plan", xml.name, "--time-limit", f"{time_limit:g}", "-o", plan.name],
                          xml.parent, timeout)
    if p is None:
        return {"solved": False, "cost": None, "expansions": None, "ms": wall, "wall_ms": wall, "status": "process timeout",
                "verified": ""}
    found = {k: r.search(p.stdout) for k, r in OURS_LINE.items()}
    # Exit 0: a plan was written; 1: no plan; anything else (or no status/time line) is an error.
    if p.returncode not in (0, 1) or found["status"] is None or found["time"] is None:
        raise Failure(f"aatsipp plan failed on {xml} (exit {p.returncode}):\n{tail(p.stdout)}\n{tail(p.stderr)}")
    status = found["status"].group(1)
    verified = found["verified"].group(1) if found["verified"] else ""
    solved = p.returncode == 0 and status == "Exact solution" and found["cost"] is not None and verified == "valid"
    return {
        "solved": solved,
        "cost": float(found["cost"].group(1)) if found["cost"] else None,
        "expansions": int(found["expansions"].group(1)) if found["expansions"] else None,
        "ms": float(found["time"].group(1)),
        "wall_ms": wall,
        "status": status,
        "verified": verified,
    }


# ------------------------------------------------------------------ instance families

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


# ------------------------------------------------------------------ the comparison

CSV_FIELDS = ["family", "task", "file", "first", "ours_solved", "ours_status", "ours_verified", "ours_cost",
              "ours_expansions", "ours_ms", "ours_wall_ms", "peer_solved", "peer_cost", "peer_ms", "peer_search_ms", "peer_wall_ms",
              "ratio", "wall_ratio", "note"]


def compare_family(fam, args, peer, aatsipp, log):
    rows = []
    timeout = args.time_limit * 2 + 30
    for t, f in enumerate(fam.files):
        xml = fam.folder / f
        ours, theirs, first = [], [], None
        for r in range(args.repeat):
            peer_first = (t + r) % 2 == 0
            if first is None:
                first = "peer" if peer_first else "ours"
            for who in (("peer", "ours") if peer_first else ("ours", "peer")):
                if who == "peer":
                    theirs.append(run_peer(peer, xml, timeout))
                else:
                    ours.append(run_ours(aatsipp, xml, args.time_limit, timeout))
        o, p = ours[0], theirs[0]
        note = []
        if any(x["solved"] != o["solved"] for x in ours) or any(x["solved"] != p["solved"] for x in theirs):
            note.append("solved differs between repeats")
        if o["status"] == "Exact solution" and o["verified"] != "valid":
            note.append(f"ours: verifier says {o['verified'] or 'nothing'}")
        if p["note"]:
            note.append(f"peer: {p['note']}")
        ours_ms, peer_ms = median([x["ms"] for x in ours]), median([x["ms"] for x in theirs])
        ours_wall, peer_wall = median([x["wall_ms"] for x in ours]), median([x["wall_ms"] for x in theirs])
        rows.append({
            "family": fam.name, "task": Path(f).stem, "file": str(xml), "first": first,
            "ours_solved": int(o["solved"]), "ours_status": o["status"], "ours_verified": o["verified"],
            "ours_cost": "" if o["cost"] is None else repr(o["cost"]),
            "ours_expansions": "" if o["expansions"] is None else o["expansions"],
            "ours_ms": repr(ours_ms), "ours_wall_ms": repr(ours_wall),
            "peer_solved": int(p["solved"]), "peer_cost": "" if p["cost"] is None else repr(p["cost"]),
            "peer_ms": repr(peer_ms), "peer_wall_ms": repr(peer_wall),
            "peer_search_ms": "" if any(x["search_ms"] is None for x in theirs) else repr(median([x["search_ms"] for x in theirs])),
            "ratio": repr(peer_ms / ours_ms) if ours_ms > 0 else "inf",
            "wall_ratio": repr(peer_wall / ours_wall) if ours_wall > 0 else "inf",
            "note": "; ".join(note),
        })
        if args.progress:
            log(f"  {fam.name} {Path(f).stem}: ours {ours_ms:.2f} ms ({'solved' if o['solved'] else o['status']}), "
                f"{PEER_NAME} {peer_ms:.2f} ms ({'solved' if p['solved'] else 'not solved'})")
    return rows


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


# ------------------------------------------------------------------ command line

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
    args = ap.parse_args(argv)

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

    all_rows, summaries, report = [], [], []
    head = (f"# `aatsipp plan` against {PEER_NAME}\n\n- ours: {aatsipp}\n- {PEER_NAME}: {peer}\n"
            f"- planning time: {PEER_NAME}'s <summary runtime> against the `time:` of `aatsipp plan`; "
            f"ratio = {PEER_NAME} / ours per task\n")
    print(head)
    for name in args.families:
        fam = make_family(name, args, peer, aatsipp, log)
        rows = compare_family(fam, args, peer, aatsipp, log)
        all_rows += rows
        write_csv(args.out / "results.csv", all_rows)
        text, s = family_report(fam, rows, args)
        print(text, flush=True)
        report.append(text)
        summaries.append((name, s))
    summary = "## all families\n\n" + overview(summaries)
    print(summary)
    write_atomic(args.out / "report.md", head + "\n" + "\n".join(report) + "\n" + summary)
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
