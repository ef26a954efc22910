"""Running the two planners on one instance file, and both on every task of a family."""
import re
import subprocess
import time
from pathlib import Path

from .common import PEER_NAME, Failure, median
from .files import parse_xml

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


CSV_FIELDS = ["family", "task", "file", "first", "ours_solved", "ours_status", "ours_verified", "ours_cost",
              "ours_expansions", "ours_ms", "ours_wall_ms", "peer_solved", "peer_cost", "peer_ms", "peer_search_ms", "peer_wall_ms",
              "ratio", "wall_ratio", "note"]


def compare_family(fam, args, peer, aatsipp, log, only=None):
    """Both planners on every task of the family, or on the task indices in `only` (a shard's)."""
    rows = []
    timeout = args.time_limit * 2 + 30
    for t, f in enumerate(fam.files):
        if only is not None and t not in only:
            continue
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
