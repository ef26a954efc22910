"""What every part of the comparison shares: exit codes, the families, the robot, the error type
and small helpers (atomic writes, percentiles, digests, a portable random generator)."""
import hashlib
import math
import os
import tempfile
from pathlib import Path

EXIT_OK = 0
EXIT_FAILED = 1  # a planner crashed or wrote output that cannot be read; an instance could not be made
EXIT_USAGE = 2  # a bad option or input file
EXIT_SKIPPED = 77  # no --peer: nothing compared (the Automake convention for a skipped test)

REPO = Path(__file__).resolve().parents[3]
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
