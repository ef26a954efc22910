#!/usr/bin/env python3
"""Planner Arena (Debian's ompl-plannerarena) on the benchmark database, as a user opens it.

scripts/plannerarena.sh --install-only installs what is missing; then the script serves the
database on a free port of 127.0.0.1, headless Chromium loads the page and runs its JavaScript
until Shiny has drawn the "Overall performance" plot, and the rendered page must show the
benchmark's planner names, the table of runs per planner and the plot image. The server is
stopped whatever happens (its whole process group). Exit 77 (skip) only when the script cannot
install R (exit 3: not root, no apt-get, apt-get failed).
"""
import argparse
import base64
import html
import json
import os
import re
import select
import signal
import socket
import struct
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

PLANNERS = ["AATSIPP", "AA-SIPP", "SIPP", "AATSIPP inflate 0.2", "RRTConnect", "RRT", "RRT relaxed"]
SKIP = 77

failures = []


def check(condition, message):
    print(("ok:   " if condition else "FAIL: ") + message, flush=True)
    if not condition:
        failures.append(message)


def skip(reason):
    bar = "SKIP: " + "*" * 68
    print("\n".join([bar, "SKIP: plannerarena_serves_benchmark_db does not run: " + reason, bar]), flush=True)
    sys.exit(SKIP)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def stop(proc, name):
    """SIGTERM to the process group, SIGKILL after 10 s."""
    if proc is None or proc.poll() is not None:
        return
    try:
        os.killpg(proc.pid, signal.SIGTERM)
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        print("note: %s did not stop on SIGTERM; SIGKILL" % name)
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    except ProcessLookupError:
        pass


def run_bounded(cmd, timeout, name, env=None):
    """Runs cmd in a process group of its own and kills the group after timeout seconds."""
    print("$ " + " ".join(str(c) for c in cmd), flush=True)
    proc = subprocess.Popen([str(c) for c in cmd], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=env, start_new_session=True)
    try:
        out, err = proc.communicate(timeout=timeout)
        return proc.returncode, out, err
    except subprocess.TimeoutExpired:
        stop(proc, name)
        out, err = proc.communicate()
        return None, out, err


def wait_for_http(url, server, seconds):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if server.poll() is not None:
            return "the server ended with exit code %d" % server.returncode
        try:
            with urllib.request.urlopen(url, timeout=2) as r:
                if r.status == 200 and b"Planner Arena" in r.read():
                    return None
        except OSError:
            pass
        time.sleep(0.5)
    return "no answer from %s within %d s" % (url, seconds)


class DevToolsPage:
    """One page of headless Chromium, driven over the DevTools protocol on a pipe (--remote-debugging-pipe:
    JSON messages ending in NUL, read from fd 3 and written to fd 4), so no websocket client is needed."""

    def __init__(self, chromium, profile, width, height):
        r_in, w_in = os.pipe()    # this process writes, Chromium reads fd 3
        r_out, w_out = os.pipe()  # Chromium writes fd 4, this process reads

        def fds():
            os.dup2(r_in, 3)
            os.dup2(w_out, 4)
        cmd = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--no-first-run",
               "--remote-debugging-pipe", "--user-data-dir=%s" % profile, "--window-size=%d,%d" % (width, height),
               "--hide-scrollbars", "about:blank"]
        print("$ " + " ".join(str(c) for c in cmd), flush=True)
        self.proc = subprocess.Popen([str(c) for c in cmd], pass_fds=(3, 4, r_in, w_out), preexec_fn=fds,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        os.close(r_in)
        os.close(w_out)
        self._out = os.fdopen(w_in, "wb", buffering=0)
        self._in = os.fdopen(r_out, "rb", buffering=0)
        self._buffer = b""
        self._id = 0
        self.session = None
        try:
            target = self.send("Target.createTarget", {"url": "about:blank"}, timeout=30)["targetId"]
            self.session = self.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
            self.send("Emulation.setDeviceMetricsOverride", {"width": width, "height": height, "deviceScaleFactor": 1,
                                                             "mobile": False})
        except Exception:
            stop(self.proc, "chromium")
            raise

    def send(self, method, params=None, timeout=10):
        self._id += 1
        message = {"id": self._id, "method": method, "params": params or {}}
        if self.session:
            message["sessionId"] = self.session
        self._out.write(json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            while b"\0" not in self._buffer:
                remaining = deadline - time.monotonic()
                if remaining <= 0 or not select.select([self._in], [], [], remaining)[0]:
                    raise RuntimeError("Chromium did not answer %s within %g s" % (method, timeout))
                chunk = self._in.read(1 << 20)
                if not chunk:
                    raise RuntimeError("Chromium ended (exit code %s) during %s" % (self.proc.poll(), method))
                self._buffer += chunk
            raw, self._buffer = self._buffer.split(b"\0", 1)
            answer = json.loads(raw)
            if answer.get("id") == self._id:
                if "error" in answer:
                    raise RuntimeError("%s: %s" % (method, answer["error"]))
                return answer["result"]

    def evaluate(self, expression):
        return self.send("Runtime.evaluate", {"expression": expression, "returnByValue": True})["result"].get("value")

    def wait_for(self, expression, seconds):
        """Evaluates expression every 0.5 s until it is true or seconds have passed; the seconds it took."""
        started = time.monotonic()
        while time.monotonic() - started < seconds:
            try:
                if self.evaluate(expression):
                    return time.monotonic() - started
            except RuntimeError as e:  # the page is between documents while it loads
                if "Chromium" in str(e):
                    raise
            time.sleep(0.5)
        return None

    def close(self):
        try:
            self.send("Browser.close", timeout=5)
        except (RuntimeError, OSError):
            pass
        stop(self.proc, "chromium")


# Shiny has drawn the performance page: its plot image and the table of runs are there, and it is idle.
DRAWN = """!!document.querySelector('#perf_plot img') && !!document.querySelector('#perf_missing_data_table table')
           && !!document.querySelector('input[name=perf_planners]')
           && !document.documentElement.classList.contains('shiny-busy')"""


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--script", required=True, help="scripts/plannerarena.sh")
    parser.add_argument("--db", required=True, help="a database of ompl_aatsipp_benchmark's logs (ompl_benchmark_statistics -d)")
    parser.add_argument("--chromium", default="chromium")
    parser.add_argument("--work-dir", required=True)
    parser.add_argument("--screenshot", help="also write a PNG of the page here")
    parser.add_argument("--planners", default=",".join(PLANNERS), help="the database's planners, comma-separated")
    parser.add_argument("--install-timeout", type=float, default=480, help="s for installing R and the app")
    args = parser.parse_args()

    work = Path(args.work_dir)
    work.mkdir(parents=True, exist_ok=True)
    db = Path(args.db)
    check(db.is_file(), "the benchmark database %s exists (made by benchmark_statistics_pipeline)" % db)
    if failures:
        return 1
    env = dict(os.environ, OMPL_AATSIPP_CACHE_DIR=os.environ.get("OMPL_AATSIPP_CACHE_DIR", str(work / "cache")))

    rc, out, err = run_bounded(["bash", args.script, "--install-only"], args.install_timeout, "plannerarena.sh --install-only", env)
    print(out + err)
    if rc == 3:
        skip("R or Planner Arena cannot be installed here: " + err.strip().splitlines()[-1])
    check(rc == 0, "plannerarena.sh --install-only exits 0 (%s)" % ("timed out" if rc is None else rc))
    if failures:
        return 1

    port = free_port()
    url = "http://127.0.0.1:%d/" % port
    log_path = work / "plannerarena-server.log"
    server = None
    try:
        with open(log_path, "w") as log:
            print("$ bash %s --port %d %s" % (args.script, port, db), flush=True)
            server = subprocess.Popen(["bash", args.script, "--port", str(port), str(db)], stdout=log,
                                      stderr=subprocess.STDOUT, env=env, start_new_session=True)
        problem = wait_for_http(url, server, 60)
        check(problem is None, "Planner Arena answers on %s (%s)" % (url, problem or "ok"))
        if failures:
            return 1

        # Wait, with a bound, until Shiny has drawn the page: the first session of a fresh R process
        # loads dplyr and ggplot2 before it answers.
        page = DevToolsPage(args.chromium, work / "chromium-profile", 1400, 1000)
        try:
            page.send("Page.navigate", {"url": url})
            waited = page.wait_for(DRAWN, 90)
            check(waited is not None, "headless Chromium shows the drawn page (%s)"
                  % ("after %.1f s" % waited if waited is not None else "not within 90 s"))
            time.sleep(1)  # the browser paints what Shiny has put in place
            dom = page.evaluate("document.documentElement.outerHTML") or ""
            if args.screenshot:
                shot = Path(args.screenshot).resolve()
                shot.write_bytes(base64.b64decode(page.send("Page.captureScreenshot", {"format": "png"})["data"]))
                check(shot.read_bytes()[:4] == b"\x89PNG", "screenshot written to %s" % shot)
        finally:
            page.close()
        (work / "plannerarena.html").write_text(dom)
        dom = html.unescape(dom)
        check("Planner Arena" in dom, "the page is Planner Arena's")
        labels = re.findall(r'<input type="checkbox" name="perf_planners" value="geometric_([^"]+)"', dom)
        planners = args.planners.split(",")
        check(sorted(labels) == sorted(planners), "the planner checkboxes name the benchmark's planners (%s)" % labels)
        checked = re.findall(r'<input type="checkbox" name="perf_planners" value="geometric_([^"]+)" checked', dom)
        check(checked == planners[:4], "the first four planners are selected (%s)" % checked)
        table = re.search(r'id="perf_missing_data_table".*?</table>', dom, re.S)
        cells = re.findall(r"<td[^>]*>\s*([^<]*?)\s*</td>", table.group(0)) if table else []
        for p in planners[:4]:
            check(p in cells, "the runs table of the plot lists %s" % p)
        img = re.search(r'id="perf_plot".*?<img src="data:image/png;base64,([A-Za-z0-9+/=]+)"', dom, re.S)
        png = base64.b64decode(img.group(1)) if img else b""
        width, height = struct.unpack(">II", png[16:24]) if png.startswith(b"\x89PNG") and len(png) > 24 else (0, 0)
        check(width >= 300 and height >= 200 and len(png) > 2000,
              "the performance plot is drawn (PNG %dx%d, %d bytes)" % (width, height, len(png)))
        if png:
            (work / "perf_plot.png").write_bytes(png)
        check("No database loaded" not in dom, "the database is loaded")

    finally:
        stop(server, "plannerarena.sh")
        print("--- server log (%s) ---\n%s" % (log_path, log_path.read_text() if log_path.exists() else ""))
    check(server.returncode == 0, "plannerarena.sh ends with exit code 0 when stopped (%s)" % server.returncode)

    print("%d failed" % len(failures) if failures else "all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
