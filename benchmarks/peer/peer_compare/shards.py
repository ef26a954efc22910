"""--shard I/N and --merge: a shard compares the tasks k (counted over the families in order)
with k % N = I and writes its rows and its families to OUT/shard.json; the merge gathers the
shards' rows, instances, logs and plans into one OUT, as one run writes it (docs/cluster.md)."""
import json
import re
from pathlib import Path

from .common import EXIT_USAGE, Failure, write_atomic
from .instances import FamilyInstances

SHARD_FILE = "shard.json"
RUNNER = "compare_aasippm"


def parse_shard(text):
    """(I, N) from "I/N"; ValueError with the message argparse prints."""
    m = re.fullmatch(r"(\d{1,9})/(\d{1,9})", text)
    if not m:
        raise ValueError(f"'{text}' is not I/N (two whole numbers, shard I of N, 0 <= I < N)")
    i, n = int(m.group(1)), int(m.group(2))
    if n == 0:
        raise ValueError(f"'{text}': N must be at least 1")
    if i >= n:
        raise ValueError(f"'{text}': I must be below N (shards are numbered 0 to N-1)")
    return i, n


def grid_key(args, peer, aatsipp):
    """The options that define the rows; the shards of one merge must agree on them."""
    return {"families": args.families, "tasks": args.tasks, "obstacles": args.obstacles, "seed": args.seed,
            "repeat": args.repeat, "time_limit": args.time_limit, "obstacle_time_limit": args.obstacle_time_limit,
            "min_distance": args.min_distance, "large_map": str(args.large_map or ""), "slowest": args.slowest,
            "generate_with": str(args.generate_with or ""), "peer": str(peer), "aatsipp": str(aatsipp)}


def copy_atomic(src, dst):
    try:
        text = src.read_text()
    except OSError as e:
        raise Failure(f"--merge: cannot read {src}: {e.strerror}", EXIT_USAGE) from e
    write_atomic(dst, text)


def write_shard(out, shard, key, families):
    """families: (FamilyInstances, rows) of this shard."""
    data = {"runner": RUNNER, "shard": f"{shard[0]}/{shard[1]}", "key": key, "out": str(out),
            "families": [{"name": f.name, "folder": str(f.folder), "files": f.files, "description": f.description,
                          "notes": f.notes, "rows": rows} for f, rows in families]}
    write_atomic(out / SHARD_FILE, json.dumps(data, indent=1) + "\n")


def read_shards(dirs, key):
    """The shards' data, by index; Failure (exit 2) unless they are shards 0..N-1 of one N, each once, of the same options."""
    shards, count = {}, None
    for d in dirs:
        path = Path(d) / SHARD_FILE
        try:
            data = json.loads(path.read_text())
        except OSError as e:
            raise Failure(f"--merge: cannot read {path} ({e.strerror}; is {d} the --out of a run with --shard?)", EXIT_USAGE) from e
        except ValueError as e:
            raise Failure(f"--merge: {path}: not JSON ({e})", EXIT_USAGE) from e
        if data.get("runner") != RUNNER:
            raise Failure(f"--merge: {path}: not a shard of {RUNNER}", EXIT_USAGE)
        if data.get("key") != key:
            raise Failure(f"--merge: {path}: shard of another comparison (its options {data.get('key')}, the merge's {key}; "
                          "give --merge the shards' own options)", EXIT_USAGE)
        i, n = parse_shard(data.get("shard", ""))
        if count is not None and n != count:
            raise Failure(f"--merge: {path}: shard {i}/{n}, the others are of {count}", EXIT_USAGE)
        count = n
        if i in shards:
            raise Failure(f"--merge: {path}: shard {i}/{n} given twice", EXIT_USAGE)
        shards[i] = data
    missing = [str(i) for i in range(count or 0) if i not in shards]
    if not dirs or missing:
        raise Failure(f"--merge: shards {', '.join(missing) or '(none given)'} of {count or 0} are missing", EXIT_USAGE)
    return [shards[i] for i in range(count)]


def merge_families(shards, out):
    """[(FamilyInstances in OUT, rows in task order)]: each task's instance, log and plan copied from the shard that ran it."""
    merged = []
    for k, first in enumerate(shards[0]["families"]):
        name = first["name"]
        folder = out / name
        folder.mkdir(parents=True, exist_ok=True)
        by_task = {}
        for data in shards:
            fam = data["families"][k]
            if fam["name"] != name or fam["files"] != first["files"]:
                raise Failure(f"--merge: the shards made different {name} instances", EXIT_USAGE)
            src = Path(fam["folder"])
            for row in fam["rows"]:
                if row["task"] in by_task:
                    raise Failure(f"--merge: {name} {row['task']} is in two shards", EXIT_USAGE)
                stem = row["task"]
                for f in (f"{stem}.xml", f"{stem}_log.xml", f"{stem}.plan.json"):
                    if (src / f).is_file():
                        copy_atomic(src / f, folder / f)
                row = dict(row, file=str(folder / Path(row["file"]).name))
                by_task[stem] = row
        if (Path(first["folder"]) / "instances.json").is_file():
            copy_atomic(Path(first["folder"]) / "instances.json", folder / "instances.json")
        rows = []
        for f in first["files"]:
            stem = Path(f).stem
            if stem not in by_task:
                raise Failure(f"--merge: no shard has {name} {stem}", EXIT_USAGE)
            rows.append(by_task[stem])
        # The notes name the folder the instances were made in: the merge's, as for one run in OUT.
        notes = [n.replace(shards[0]["out"], str(out)) for n in first["notes"]]
        merged.append((FamilyInstances(name, folder, first["files"], first["description"], notes), rows))
    return merged
