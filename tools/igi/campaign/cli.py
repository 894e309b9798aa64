"""The campaign command line (tools/campaign.py).

    campaign.py run [CAMPAIGN.yaml] [--scenario F] [--designs A,B,C,D]
                    [--linearizations legacy,best_estimate] [--seeds FIRST:COUNT]
                    [--set K=V]... [--grid K=v1,v2]... [--block-size N] [--keep-runs]
                    --out DIR [--workers N | --scheduler ADDRESS] [--exe PATH] [--no-progress]
    campaign.py prepare [same definition options] --out DIR [--exe PATH]
    campaign.py resume DIR [--workers N | --scheduler ADDRESS] [--exe PATH] [--no-progress]
    campaign.py worker DIR --share I/N [--exe PATH] [--no-progress]
    campaign.py reduce DIR
    campaign.py report DIR

run: the whole campaign (or the rest of it, when DIR holds the same campaign), then
stats.json and the report.  prepare: only DIR/campaign.json (the definition and the points'
pre-check), for `worker` tasks on a cluster (a Slurm array job: task I of N runs
`worker DIR --share I/N`, I = 0..N-1); reduce: stats.json once every block is there;
report: summary.md and figures from stats.json.  Without a campaign file and without
--scenario the scenario is tools/scenarios/f4_mission_random.yaml (every error source drawn
with the seed); seeds default to 1:200, designs to A,B,C,D, linearizations to both.

Exit status: 0 done; 1 the campaign could not be completed (I/O, blocks missing at reduce,
blocks that do not fit together); 2 a usage or definition error (the message names the
flag, or the file and the key).
"""

import argparse
import json
import os
import re
import sys

from igi.common import ROOT

from . import definition as defn
from . import reduce as red
from . import runner

DEFAULT_SCENARIO = os.path.join(ROOT, "tools", "scenarios", "f4_mission_random.yaml")


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.print_usage(sys.stderr)
        raise defn.DefinitionError(message)


def _definition_args(p):
    p.add_argument("campaign", nargs="?", help="campaign file (YAML); flags override it")
    p.add_argument("--scenario", help="scenario file (default: f4_mission_random.yaml)")
    p.add_argument("--designs", help="comma list of A,B,C,D (D: igi's design, not the report's)")
    p.add_argument("--linearizations", help="comma list of legacy,best_estimate")
    p.add_argument("--seeds", help="FIRST:COUNT")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="a fixed scenario override (repeatable)")
    p.add_argument("--grid", action="append", default=[], metavar="KEY=v1,v2",
                   help="a grid axis (repeatable; first given varies slowest)")
    p.add_argument("--block-size", help="runs per work unit (default 25)")
    p.add_argument("--keep-runs", action="store_true",
                   help="keep igi-sim's outputs of every run under DIR/runs/")
    p.add_argument("--out", required=True, help="campaign directory")
    p.add_argument("--exe", help="igi-campaign-block (default build/host-double/)")


def _exec_args(p):
    g = p.add_mutually_exclusive_group()
    g.add_argument("--workers", help="local worker processes (default: every core)")
    g.add_argument("--scheduler", help="Dask distributed scheduler address (tcp://host:port)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")


def build_parser():
    ap = _Parser(prog="campaign.py", description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="command", required=True, parser_class=_Parser)
    p = sub.add_parser("run", help="run a campaign")
    _definition_args(p)
    _exec_args(p)
    p = sub.add_parser("prepare", help="create the campaign directory only")
    _definition_args(p)
    for name in ("resume", "worker", "reduce", "report"):
        p = sub.add_parser(name)
        p.add_argument("dir", help="campaign directory")
        if name in ("resume", "worker"):
            p.add_argument("--exe", help="igi-campaign-block (default build/host-double/)")
        if name == "resume":
            _exec_args(p)
        if name == "worker":
            p.add_argument("--share", required=True, help="I/N: the I-th (0-based) of N shares")
            p.add_argument("--no-progress", action="store_true")
    return ap


def _definition(a):
    return defn.from_sources(path=a.campaign, scenario=a.scenario, designs=a.designs,
                             linearizations=a.linearizations, seeds=a.seeds, sets=a.set,
                             grids=a.grid, block_size=a.block_size, keep_runs=a.keep_runs,
                             default_scenario=DEFAULT_SCENARIO)


def _workers(a):
    if getattr(a, "workers", None) is None:
        return None
    if not re.match(r"^[0-9]+$", a.workers) or int(a.workers) < 1:
        raise defn.DefinitionError("--workers '%s': needs an integer >= 1" % a.workers)
    return int(a.workers)


def _print_summary(st, out_dir):
    """DIR/summary.md on stdout when the report wrote it; otherwise a short table: per
    point and linearization, the runs and the jamming peaks' medians."""
    md = os.path.join(out_dir, "summary.md")
    if os.path.isfile(md):
        with open(md, encoding="utf-8") as fh:
            sys.stdout.write(fh.read())
        print("stats: %s" % os.path.join(out_dir, "stats.json"))
        return
    print("campaign %s: %s" % (st["definition"]["name"], out_dir))
    for pt in st["points"]:
        sets = ", ".join("%s=%s" % kv for kv in sorted(pt["grid"].items()))
        print("point %d%s: %d runs, %d ok, %d failed" % (
            pt["index"], " (%s)" % sets if sets else "", pt["runs"]["requested"],
            pt["runs"]["ok"], pt["runs"]["failed"]))
        for e in pt["errors"]:
            print("  error: %s" % e)
        for lin, le in sorted(pt["lin"].items()):
            for d, de in sorted(le["designs"].items()):
                j = de["jam"]
                med_h = j["peak_abs_dh_ft"]["median"]
                med_v = j["peak_abs_dvz_fps"]["median"]
                print("  %-13s %s: median peak |dh| %s ft, |dvz| %s ft/s" % (
                    lin, d, "-" if med_h is None else "%.1f" % med_h,
                    "-" if med_v is None else "%.2f" % med_v))
    print("stats: %s" % os.path.join(out_dir, "stats.json"))


def main(argv=None):
    try:
        a = build_parser().parse_args(argv)
        if a.command in ("run", "prepare"):
            d, scen = _definition(a)
            workers = _workers(a) if a.command == "run" else None
            if a.command == "prepare":
                camp = runner.prepare(d, scen, a.out, a.exe)
                print("campaign %s: %d blocks in %s (campaign.py worker %s --share I/N)"
                      % (d["name"], camp["resolved"]["n_blocks"], a.out, a.out))
                return 0
            st = runner.run_campaign(d, a.out, workers, a.scheduler, a.exe,
                                     not a.no_progress, scenario_path=scen)
            _print_summary(st, a.out)
        elif a.command == "resume":
            st = runner.resume(a.dir, _workers(a), a.scheduler, a.exe, not a.no_progress)
            _print_summary(st, a.dir)
        elif a.command == "worker":
            m = re.match(r"^([0-9]+)/([0-9]+)$", a.share)
            if not m or not int(m.group(1)) < int(m.group(2)):
                raise defn.DefinitionError("--share '%s': needs I/N with 0 <= I < N" % a.share)
            flown, failed = runner.worker_share(a.dir, int(m.group(1)), int(m.group(2)),
                                                a.exe, not a.no_progress)
            print("share %s: %d runs flown, %d failed" % (a.share, flown, failed))
        elif a.command == "reduce":
            st = runner.finish(runner.load_campaign(a.dir), a.dir, report=False)
            _print_summary(st, a.dir)
        elif a.command == "report":
            path = os.path.join(a.dir, "stats.json")
            try:
                with open(path, encoding="utf-8") as fh:
                    st = json.load(fh)
            except (OSError, ValueError) as e:
                raise runner.CampaignError("%s: cannot read (run reduce first): %s"
                                           % (path, e)) from e
            if not runner.write_report(a.dir, st):
                return 1
    except defn.DefinitionError as e:
        print("campaign.py: %s" % e, file=sys.stderr)
        return 2
    except (runner.CampaignError, red.ReduceError, OSError, RuntimeError) as e:
        print("campaign.py: %s" % e, file=sys.stderr)
        return 1
    return 0
