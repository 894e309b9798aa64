#!/usr/bin/env python3
"""The campaign benchmark of `make bench`: Monte Carlo missions per second, end to end.

    python3 tools/bench_campaign.py [--exe build/host-double/igi-campaign-block]
        [--scenario tools/scenarios/f4_mission_random.yaml] [--missions 1000]
        [--designs A,B,C] [--linearization legacy] [--block-size 25] [--repeat 3]
        [--workers N] [--scaling-missions 200] [--scaling-repeat 1] [--no-scaling]
        [--work DIR] [--out build/out/bench_campaign.json] [--dry-run]

Runs a campaign of --missions seeds (designs A, B, C, one linearization) through the
orchestrator (igi.campaign.runner.run_campaign, local process pool of --workers, default
every core) --repeat times, each in a fresh Python process and a fresh directory, and
reports the median wall time, missions per second and per second per core, and the peak
resident memory, at the end of the campaign, of the orchestrator (getrusage RUSAGE_SELF)
and of the largest worker (RUSAGE_CHILDREN: Linux keeps the largest of every descendant
waited for).  Then the
scaling: --scaling-missions missions with 1 worker and with 2.  The wall time covers the
campaign's runs and the statistics (stats.json), not the report (summary.md and figures),
which is timed apart, once, after the first run (report_s).  The goal, 1000
missions x A, B, C in <= 60 s on the 2-core machine with <= 500 MB, is reported
(goal_met), never asserted: timings are not tests (docs/build.md).

--dry-run prints the plan (the campaign definitions and the measurements) as JSON and
exits without running anything.  Exit 0: the JSON was written (FILE.tmp, then renamed);
2: bad option (the message names it); 1: a campaign failed or the output could not be
written.  Standard library only here; the campaign needs igi.campaign and its packages.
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
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))

DEFAULT_EXE = os.path.join(ROOT, "build", "host-double", "igi-campaign-block")
DEFAULT_SCENARIO = os.path.join(ROOT, "tools", "scenarios", "f4_mission_random.yaml")
DEFAULT_OUT = os.path.join(ROOT, "build", "out", "bench_campaign.json")
GOAL_S = 60.0
GOAL_MB = 500.0
GOAL_MISSIONS = 1000
LINEARIZATIONS = ("legacy", "best_estimate")


class UsageError(Exception):
    pass


def bounded_int(name, text, lo, hi):
    try:
        v = int(text, 10)
    except ValueError:
        raise UsageError("%s: '%s' is not a whole number" % (name, text)) from None
    if not lo <= v <= hi:
        raise UsageError("%s: %d is outside %d..%d" % (name, v, lo, hi))
    return v


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--exe", default=DEFAULT_EXE, help="igi-campaign-block")
    ap.add_argument("--scenario", default=DEFAULT_SCENARIO)
    ap.add_argument("--missions", default="1000")
    ap.add_argument("--designs", default="A,B,C")
    ap.add_argument("--linearization", default="legacy")
    ap.add_argument("--block-size", default="25")
    ap.add_argument("--repeat", default="3")
    ap.add_argument("--workers", default=None, help="default: every core (os.cpu_count())")
    ap.add_argument("--scaling-missions", default="200")
    ap.add_argument("--scaling-repeat", default="1")
    ap.add_argument("--no-scaling", action="store_true")
    ap.add_argument("--work", default=None, help="scratch directory (default: next to --out)")
    ap.add_argument("--out", default=DEFAULT_OUT)
    ap.add_argument("--dry-run", action="store_true")
    ap.add_argument("--one", default=None, help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.one is not None:
        return a
    a.missions = bounded_int("--missions", a.missions, 1, 100000)
    a.block_size = bounded_int("--block-size", a.block_size, 1, 100000)
    a.repeat = bounded_int("--repeat", a.repeat, 1, 20)
    a.scaling_missions = bounded_int("--scaling-missions", a.scaling_missions, 1, 100000)
    a.scaling_repeat = bounded_int("--scaling-repeat", a.scaling_repeat, 1, 20)
    a.workers = (bounded_int("--workers", a.workers, 1, 1024) if a.workers is not None
                 else (os.cpu_count() or 1))
    designs = [d for d in a.designs.split(",")]
    if not designs or any(d not in ("A", "B", "C") for d in designs) or \
            designs != sorted(set(designs)):
        raise UsageError("--designs: '%s' is not a non-empty subset of A,B,C in that order"
                         % a.designs)
    a.designs = designs
    if a.linearization not in LINEARIZATIONS:
        raise UsageError("--linearization: '%s' is not legacy or best_estimate"
                         % a.linearization)
    if not os.path.isfile(a.scenario):
        raise UsageError("--scenario: %s: no such file" % a.scenario)
    if not a.dry_run and not (os.path.isfile(a.exe) and os.access(a.exe, os.X_OK)):
        raise UsageError("--exe: %s: not an executable (build it: cmake --build "
                         "build/host-double --target igi-campaign-block)" % a.exe)
    out_dir = os.path.dirname(os.path.abspath(a.out))
    a.work = a.work or os.path.join(out_dir, "bench_campaign_work")
    return a


def definition(a, missions):
    """The campaign of one measurement (no grid, no overrides)."""
    return {"name": "bench %d missions" % missions, "scenario": os.path.abspath(a.scenario),
            "designs": list(a.designs), "linearizations": [a.linearization],
            "seeds": {"first": 1, "count": missions}, "block_size": a.block_size,
            "set": {}, "grid": {}, "keep_runs": False}


def plan(a):
    runs = [{"what": "campaign", "missions": a.missions, "workers": a.workers,
             "repeat": a.repeat}]
    if not a.no_scaling:
        runs += [{"what": "scaling", "missions": a.scaling_missions, "workers": w,
                  "repeat": a.scaling_repeat} for w in (1, 2)]
    return {"exe": a.exe, "scenario": os.path.abspath(a.scenario), "out": a.out,
            "work": a.work, "definition": definition(a, a.missions), "runs": runs}


def one(spec_json):
    """Child mode: run one campaign, print {wall_s, report_s, maxrss_self_kb,
    maxrss_children_kb, n_ok} as JSON.  The report is kept out of the wall time: the
    runner's call of write_outputs is replaced before the runner is imported."""
    spec = json.loads(spec_json)
    from igi.campaign import report

    real_write = report.write_outputs
    report.write_outputs = lambda campaign_dir, stats: None
    from igi.campaign import runner

    t0 = time.perf_counter()
    stats = runner.run_campaign(spec["definition"], spec["dir"], workers=spec["workers"],
                                exe=spec["exe"], progress=False)
    wall = time.perf_counter() - t0
    rss_self = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    rss_children = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    report_s = None
    if spec.get("report"):
        t1 = time.perf_counter()
        real_write(spec["dir"], stats)
        report_s = time.perf_counter() - t1
    n_ok = sum(int(((p.get("runs") or {}).get("ok")) or 0) for p in stats.get("points", []))
    print(json.dumps({
        "wall_s": wall, "report_s": report_s, "n_ok": n_ok, "maxrss_self_kb": rss_self,
        "maxrss_children_kb": rss_children, "software_version": stats.get("software_version")}))
    return 0


def measure(a, missions, workers, repeat, tag):
    """repeat fresh runs of one campaign; the list of the children's results."""
    out = []
    for r in range(repeat):
        d = os.path.join(a.work, "%s_w%d_r%d" % (tag, workers, r))
        shutil.rmtree(d, ignore_errors=True)
        spec = {"definition": definition(a, missions), "dir": d, "workers": workers,
                "exe": os.path.abspath(a.exe), "report": tag == "campaign" and r == 0}
        p = subprocess.run([sys.executable, os.path.abspath(__file__), "--one",
                            json.dumps(spec)], capture_output=True, text=True)
        if p.returncode != 0:
            raise RuntimeError("campaign of %d missions, %d workers failed (exit %d):\n%s"
                               % (missions, workers, p.returncode, p.stderr.strip()))
        res = json.loads(p.stdout.strip().splitlines()[-1])
        if res["n_ok"] != missions:
            raise RuntimeError("campaign of %d missions: only %d runs ok (see %s)"
                               % (missions, res["n_ok"], d))
        print("  %s: %d missions, %d worker(s), run %d: %.2f s" % (tag, missions, workers,
                                                                  r + 1, res["wall_s"]))
        out.append(res)
        shutil.rmtree(d, ignore_errors=True)
    return out


def summarize(a, main, scaling):
    walls = [r["wall_s"] for r in main]
    med = statistics.median(walls)
    rss_self = max(r["maxrss_self_kb"] for r in main) / 1024.0
    rss_child = max(r["maxrss_children_kb"] for r in main) / 1024.0
    res = {
        "campaign_missions": a.missions, "campaign_designs": ",".join(a.designs),
        "campaign_linearization": a.linearization, "campaign_workers": a.workers,
        "campaign_block_size": a.block_size, "campaign_wall_s": walls,
        "campaign_wall_median_s": med, "campaign_missions_per_s": a.missions / med,
        "campaign_missions_per_s_per_core": a.missions / med / a.workers,
        "campaign_report_s": main[0]["report_s"],
        "campaign_peak_rss_orchestrator_mb": rss_self,
        "campaign_peak_rss_largest_worker_mb": rss_child,
        "campaign_goal": "%d missions x A, B, C in <= %g s, <= %g MB" % (GOAL_MISSIONS, GOAL_S,
                                                                       GOAL_MB),
        "campaign_goal_met": bool(a.missions >= GOAL_MISSIONS and a.designs == ["A", "B", "C"]
                                  and med <= GOAL_S and max(rss_self, rss_child) <= GOAL_MB),
        "cpu_count": os.cpu_count(), "machine": platform.machine(),
        "software_version": main[0].get("software_version"),
    }
    if scaling:
        w1 = statistics.median(r["wall_s"] for r in scaling[1])
        w2 = statistics.median(r["wall_s"] for r in scaling[2])
        res.update({"scaling_missions": a.scaling_missions, "scaling_wall_1_worker_s": w1,
                    "scaling_wall_2_workers_s": w2, "scaling_speedup_2_workers": w1 / w2,
                    "scaling_efficiency_2_workers": w1 / w2 / 2.0})
    return res


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    try:
        a = parse_args(argv)
    except UsageError as e:
        print("bench_campaign.py: %s" % e, file=sys.stderr)
        return 2
    if a.one is not None:
        return one(a.one)
    if a.dry_run:
        print(json.dumps(plan(a), indent=1, sort_keys=True))
        return 0
    os.makedirs(a.work, exist_ok=True)
    try:
        print("bench_campaign: %d missions x %s (%s), %d worker(s), %d runs"
              % (a.missions, ",".join(a.designs), a.linearization, a.workers, a.repeat))
        main_runs = measure(a, a.missions, a.workers, a.repeat, "campaign")
        scaling = None
        if not a.no_scaling:
            scaling = {w: measure(a, a.scaling_missions, w, a.scaling_repeat, "scaling")
                       for w in (1, 2)}
        res = summarize(a, main_runs, scaling)
        tmp = a.out + ".tmp"
        os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
        with open(tmp, "w") as fh:
            json.dump(res, fh, indent=1, sort_keys=True)
            fh.write("\n")
        os.replace(tmp, a.out)
    except (RuntimeError, OSError, ValueError) as e:
        print("bench_campaign.py: %s" % e, file=sys.stderr)
        return 1
    finally:
        try:
            os.rmdir(a.work)  # only when empty: the runs' directories are removed above
        except OSError:
            pass
    print("bench_campaign: median %.2f s (%.1f missions/s, %.2f per core; goal %g s: %s), "
          "peak RSS orchestrator %.0f MB, largest worker %.0f MB"
          % (res["campaign_wall_median_s"], res["campaign_missions_per_s"],
             res["campaign_missions_per_s_per_core"], GOAL_S,
             "met" if res["campaign_goal_met"] else "not met",
             res["campaign_peak_rss_orchestrator_mb"],
             res["campaign_peak_rss_largest_worker_mb"]))
    if scaling:
        print("bench_campaign: %d missions, 1 worker %.2f s, 2 workers %.2f s (speedup %.2f)"
              % (a.scaling_missions, res["scaling_wall_1_worker_s"],
                 res["scaling_wall_2_workers_s"], res["scaling_speedup_2_workers"]))
    print("wrote", a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
