"""What the benchmark pipeline's test scripts share: checks that are counted, not fatal, a command
runner that echoes the command, and the lookup of OMPL's ompl_benchmark_statistics."""
import shutil
import subprocess

failures = []


def check(condition, message):
    """Prints ok/FAIL for one check and remembers a failure; the script ends with failures' count."""
    print(("ok:   " if condition else "FAIL: ") + message, flush=True)
    if not condition:
        failures.append(message)


def run(cmd, **kwargs):
    """Runs cmd (any items, made strings) with its output captured, after printing it."""
    print("$ " + " ".join(str(c) for c in cmd), flush=True)
    return subprocess.run([str(c) for c in cmd], text=True, capture_output=True, **kwargs)


def find_statistics(name):
    """The path of ompl_benchmark_statistics, or None after saying it is missing."""
    path = shutil.which(name)
    if path is None:
        print("FAIL: ompl_benchmark_statistics not found (Debian package ompl-demos)")
    return path
