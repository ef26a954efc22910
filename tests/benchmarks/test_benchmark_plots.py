#!/usr/bin/env python3
"""OMPL's own plots of the benchmark: ompl_benchmark_statistics LOGS -d DB -p writes DB's .pdf.

Reads the .log files that benchmark_statistics_pipeline made with ompl_aatsipp_benchmark, and
checks the PDF: one page per numeric column of the runs table, per column of the progress table,
and one page of experiment notes, as ompl_benchmark_statistics draws them. Needs matplotlib in the
Python named by the script's #! line (Debian's python3-matplotlib, which scripts/setup.sh installs).
"""
import argparse
import re
import shutil
import sqlite3
import subprocess
import sys
import zlib
from pathlib import Path

from check_harness import check, failures, find_statistics

PLANNERS = ["AATSIPP", "AA-SIPP", "SIPP", "AATSIPP inflate 0.2", "RRTConnect", "RRT", "RRT relaxed"]

def interpreter_of(script):
    """The interpreter named by a script's #! line (ompl_benchmark_statistics uses /usr/bin/python3)."""
    first = Path(script).read_text(errors="replace").splitlines()[0]
    return first[2:].strip().split() if first.startswith("#!") else [sys.executable]


def pdf_texts(data):
    """The strings matplotlib draws (Tj, and TJ arrays with their kerning dropped) in the PDF's content streams."""
    texts = []
    for stream in re.finditer(rb"stream\r?\n(.*?)\r?\nendstream", data, re.S):
        try:
            content = zlib.decompress(stream.group(1))
        except zlib.error:
            continue
        for array in re.finditer(rb"\[(.*?)\]\s*TJ", content, re.S):
            texts.append(b"".join(re.findall(rb"\(((?:[^()\\]|\\.)*)\)", array.group(1))).decode("latin-1"))
        texts += [t.decode("latin-1") for t in re.findall(rb"\(((?:[^()\\]|\\.)*)\)\s*Tj", content)]
    return texts


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--statistics", default="ompl_benchmark_statistics", help="OMPL's ompl_benchmark_statistics")
    parser.add_argument("--logs-dir", required=True, help="the task_*.log files of ompl_aatsipp_benchmark")
    parser.add_argument("--work-dir", required=True, help="scratch folder (emptied first)")
    args = parser.parse_args()

    statistics = find_statistics(args.statistics)
    if statistics is None:
        return 1
    python = interpreter_of(statistics)
    mpl = subprocess.run(python + ["-c", "import matplotlib, numpy"], capture_output=True, text=True)
    check(mpl.returncode == 0, "%s has matplotlib and numpy (apt-get install python3-matplotlib; scripts/setup.sh "
          "installs it): %s" % (" ".join(python), mpl.stderr.strip()[-300:]))
    logs = sorted(Path(args.logs_dir).glob("task_*.log"))
    check(len(logs) > 0, "benchmark logs in %s" % args.logs_dir)
    if failures:
        return 1

    work = Path(args.work_dir)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    db = work / "plots.db"
    pdf = db.with_suffix(".pdf")
    cmd = [statistics] + [str(l) for l in logs] + ["-d", str(db), "-p"]
    print("$ " + " ".join(cmd), flush=True)
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=100)
    print(r.stdout[-2000:] + r.stderr[-2000:])
    check(r.returncode == 0, "ompl_benchmark_statistics -p exits 0")
    check("disabling plotting" not in r.stdout, "plotting is enabled")
    check(pdf.is_file(), "the plots are written to %s" % pdf)
    if failures:
        return 1

    con = sqlite3.connect(str(db))
    numeric = [c for c in con.execute("PRAGMA table_info(runs)").fetchall()[3:]
               if c[2] in ("BOOLEAN", "ENUM", "INTEGER", "REAL")]
    progress = con.execute("PRAGMA table_info(progress)").fetchall()[2:]
    con.close()
    expected = len(numeric) + len(progress) + 1
    data = pdf.read_bytes()
    pages = len(re.findall(rb"/Type\s*/Page\b(?!s)", data))
    check(data.startswith(b"%PDF-") and data.rstrip().endswith(b"%%EOF"), "a complete PDF (%d bytes)" % len(data))
    check(pages == expected, "%d pages: %d run attributes (verified, arrival_time, expansions, ...), %d progress "
          "attributes, 1 of notes (expected %d)" % (pages, len(numeric), len(progress), expected))
    texts = pdf_texts(data)
    # A plot shows the planners with values for its attribute: the AAt-SIPP family has most of them.
    for p in PLANNERS:
        least = len(numeric) // 2 if p in PLANNERS[:4] else 1
        check(texts.count(p) >= least, "the plots label planner '%s' (%d times, at least %d)" % (p, texts.count(p), least))
    for column in ["verified", "arrival_time", "expansions"]:
        check(any(c[1] == column for c in numeric), "the benchmark's column '%s' is plotted" % column)

    print("%d failed" % len(failures) if failures else "all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
