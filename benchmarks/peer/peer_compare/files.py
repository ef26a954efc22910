"""Maps (the large family's generated warehouse, MovingAI and AA-SIPP-m grids) and AA-SIPP-m's
all-in-one XML files: writing instances, reading sections back from logs and task files."""
import xml.etree.ElementTree as ET
from pathlib import Path
from xml.sax.saxutils import quoteattr

from .common import AGENT, EXIT_USAGE, Failure, lcg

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
