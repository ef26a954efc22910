"""What the benchmark pipeline's test scripts share: checks that are counted, not fatal, a command
runner that echoes the command, the lookup of OMPL's ompl_benchmark_statistics, a benchmark run
into a fresh folder and the database built from its logs."""
import argparse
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


def run_benchmark(benchmark, work, tasks, obstacles, runs, time_limit, planners):
    """Runs ompl_aatsipp_benchmark into work/logs (work emptied first) and checks that it exits 0 and
    writes one task_*.log per task; returns the run and the sorted logs."""
    shutil.rmtree(work, ignore_errors=True)
    logs_dir = work / "logs"
    r = run([benchmark, "--tasks", tasks, "--obstacles", obstacles, "--runs", runs, "--time-limit", time_limit,
             "--planners", ",".join(planners), "--output", logs_dir])
    print(r.stdout)
    check(r.returncode == 0, "benchmark exits 0 (stderr: %s)" % r.stderr.strip()[-500:])
    logs = sorted(logs_dir.glob("task_*.log"))
    check(len(logs) == tasks, "one .log per task (%d found)" % len(logs))
    return r, logs


def build_database(statistics, logs, db):
    """ompl_benchmark_statistics LOGS -d DB, checked."""
    r = run([statistics] + logs + ["-d", db])
    check(r.returncode == 0 and db.exists(), "ompl_benchmark_statistics builds the database (%s)" % r.stderr.strip()[-500:])


def benchmark_parser(description, benchmark_help):
    """The options of a script that runs ompl_aatsipp_benchmark: --benchmark, --statistics, --work-dir."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--benchmark", required=True, help=benchmark_help)
    parser.add_argument("--statistics", default="ompl_benchmark_statistics", help="OMPL's ompl_benchmark_statistics")
    parser.add_argument("--work-dir", required=True, help="scratch folder (emptied first)")
    return parser
