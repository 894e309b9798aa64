#!/usr/bin/env python3
"""The covariance-analysis benchmark of `make bench`: the analysis's wall time.

    python3 tools/bench_covariance.py [--exe build/host-double/igi-covariance]
        [--scenario tools/scenarios/f4_mission_random.yaml] [--designs A,B,C]
        [--linearization legacy] [--repeat 3] [--work DIR]
        [--out build/out/bench_covariance.json]

Runs igi-covariance on the scenario (the 1500-s mission, every error source drawn: each a
column of the budget) --repeat times and reports the median wall time of the executable
(the whole budget of the designs in one pass), the size of its file, the number of cycles
and sources, the peak resident memory of the largest run (RUSAGE_CHILDREN), and the time
of the Python side (reading the file, the sum check and the budget, not the figures),
budget_s.  The issue's goal, A, B and C in <= 30 s on this machine, is reported
(goal_met), never asserted: timings are not tests (docs/build.md).

Exit 0: the JSON was written (FILE.tmp, then renamed); 2: bad option (the message names
it); 1: the analysis failed or the output could not be written.
"""

import argparse
import json
import os
import platform
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))
GOAL_S = 30.0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "host-double",
                                                  "igi-covariance"))
    ap.add_argument("--scenario", default=os.path.join(ROOT, "tools", "scenarios",
                                                       "f4_mission_random.yaml"))
    ap.add_argument("--designs", default="A,B,C")
    ap.add_argument("--linearization", default="legacy",
                    choices=("legacy", "best_estimate"))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--work", default=None, help="scratch directory (default: a temporary one)")
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "out",
                                                  "bench_covariance.json"))
    a = ap.parse_args(argv)
    if a.repeat < 1:
        print("bench_covariance.py: --repeat %d: needs at least 1" % a.repeat, file=sys.stderr)
        return 2
    if not (os.path.isfile(a.exe) and os.access(a.exe, os.X_OK)):
        print("bench_covariance.py: --exe %s: no such executable (cmake --build "
              "build/host-double --target igi-covariance)" % a.exe, file=sys.stderr)
        return 1
    if not os.path.isfile(a.scenario):
        print("bench_covariance.py: --scenario %s: no such file" % a.scenario, file=sys.stderr)
        return 2
    work = a.work or tempfile.mkdtemp(prefix="igi-bench-cov-")
    os.makedirs(work, exist_ok=True)
    path = os.path.join(work, "covariance.blk")
    walls = []
    for _ in range(a.repeat):
        argv = [a.exe, "--scenario", a.scenario, "--linearization", a.linearization,
                "--designs", a.designs, "--out", path, "--quiet"]
        t0 = time.monotonic()
        p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, check=False)
        walls.append(time.monotonic() - t0)
        if p.returncode != 0:
            print("bench_covariance.py: igi-covariance exited %d: %s"
                  % (p.returncode, p.stderr.decode("utf-8", "replace").strip()),
                  file=sys.stderr)
            return 1
    from igi.covariance import budget, covfile

    t0 = time.monotonic()
    cov = covfile.read_cov(path)
    budget.dumps(budget.analyze(cov))
    budget_s = time.monotonic() - t0
    med = statistics.median(walls)
    res = {"benchmark": "covariance", "scenario": os.path.relpath(a.scenario, ROOT),
           "designs": a.designs.split(","), "linearization": a.linearization,
           "repeat": a.repeat, "wall_s": [round(w, 3) for w in walls],
           "median_s": round(med, 3), "goal_s": GOAL_S, "goal_met": med <= GOAL_S,
           "file_bytes": os.path.getsize(path), "n_cycles": cov.header["n_cycles"],
           "n_sources": len(cov.sources), "budget_s": round(budget_s, 3),
           "peak_rss_mb": round(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
                                / 1024.0, 1),
           "machine": {"cpus": os.cpu_count(), "platform": platform.platform()}}
    if a.work is None:
        shutil.rmtree(work, ignore_errors=True)
    try:
        os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
        with open(a.out + ".tmp", "w", encoding="utf-8") as fh:
            json.dump(res, fh, indent=1, sort_keys=True)
            fh.write("\n")
        os.replace(a.out + ".tmp", a.out)
    except OSError as e:
        print("bench_covariance.py: %s: %s" % (a.out, e.strerror), file=sys.stderr)
        return 1
    print("covariance analysis %s (%s): median %.2f s over %d runs (goal %.0f s: %s); "
          "%d cycles x %d sources, %.1f MB; budget %.2f s -> %s"
          % (a.designs, a.linearization, med, a.repeat, GOAL_S,
             "met" if res["goal_met"] else "NOT met", res["n_cycles"], res["n_sources"],
             res["file_bytes"] / 1e6, budget_s, a.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
