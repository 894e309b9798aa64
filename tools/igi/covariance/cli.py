"""The covariance-analysis command line (tools/covariance.py).

    covariance.py run [--scenario F] [--set K=V]... [--designs A,B,C,D]
                      [--linearization legacy|best_estimate] --out DIR
                      [--exe PATH] [--cov FILE]
    covariance.py check [the same options] [--seeds N | FIRST:COUNT] [--campaign DIR]
                      [--workers N] [--campaign-exe PATH] [--z Z] [--no-progress]
    covariance.py report DIR
    covariance.py synthetic --out FILE [--cycles K]

run: igi-covariance (build/host-double/) on the scenario -> DIR/covariance.blk, then
DIR/budget.json, DIR/summary.md and DIR/figures/ (sandpile_<D>.png, rms_<D>.png).  --cov
reads an existing covariance file instead of running the executable.
check: run, then the Monte Carlo campaign of the same scenario, overrides, designs and
linearization (tools/igi/campaign run_campaign into DIR/campaign, or the campaign directory
--campaign DIR when its stats.json is there), and the comparison: DIR/crosscheck.json,
DIR/covariance.md, DIR/figures/check_<D>.png.
report: budget.json, summary.md and the figures again from DIR/covariance.blk.
synthetic: a valid covariance file with known contents (synthetic.py), to try the tools
without igi-covariance (run --cov FILE).

Without --scenario the scenario is tools/scenarios/f4_mission_random.yaml (every error
source drawn; the analysis treats each drawn value as a source); the linearization
defaults to legacy (the report's).  Outputs are all-or-nothing: every file is written to a
temporary name and renamed.  Exit status: 0 done; 1 the analysis or the campaign failed
(the message says why); 2 a usage error (the message names the option).
"""

import argparse
import json
import os
import subprocess
import sys
import time

from igi.common import ROOT

from . import budget as bud
from . import covfile, crosscheck, report

DEFAULT_SCENARIO = os.path.join(ROOT, "tools", "scenarios", "f4_mission_random.yaml")
EXE_NAME = "igi-covariance"
DESIGNS = ("A", "B", "C", "D")
LINEARIZATIONS = ("legacy", "best_estimate")


class UsageError(Exception):
    """A bad option; exit status 2."""


class RunError(Exception):
    """The analysis or the campaign failed; exit status 1."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.print_usage(sys.stderr)
        raise UsageError(message)


def default_exe():
    """build/host-double/igi-covariance of this repository."""
    return os.path.join(ROOT, "build", "host-double", EXE_NAME)


def write_atomic(path, data):
    """Write bytes to path through a temporary file in the same directory and a rename."""
    tmp = os.path.join(os.path.dirname(path) or ".", ".%s.tmp.%d" % (os.path.basename(path),
                                                                      os.getpid()))
    with open(tmp, "wb") as fh:
        fh.write(data)
    os.replace(tmp, path)


def _designs(text):
    names = [x.strip() for x in text.split(",") if x.strip()]
    if not names or any(x not in DESIGNS for x in names) or len(set(names)) != len(names):
        raise UsageError("--designs '%s': needs a comma list of A, B, C, D" % text)
    return [d for d in DESIGNS if d in names]


def _sets(values):
    for s in values:
        if "=" not in s or not s.split("=", 1)[0]:
            raise UsageError("--set '%s': needs KEY=VALUE" % s)
    return list(values)


def run_analysis(exe, scenario, sets, designs, linearization, out_path, quiet=True):
    """Run igi-covariance into out_path; return the wall time in seconds."""
    if not (os.path.isfile(exe) and os.access(exe, os.X_OK)):
        raise RunError("--exe %s: no such executable (build it: cmake --build "
                       "build/host-double --target %s)" % (exe, EXE_NAME))
    argv = [exe, "--scenario", scenario]
    for s in sets:
        argv += ["--set", s]
    argv += ["--linearization", linearization, "--designs", ",".join(designs),
             "--out", out_path]
    if quiet:
        argv.append("--quiet")
    t0 = time.monotonic()
    p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, check=False)
    el = time.monotonic() - t0
    if p.returncode != 0:
        msg = p.stderr.decode("utf-8", "replace").strip().splitlines()
        raise RunError("%s exited %d: %s" % (EXE_NAME, p.returncode,
                                             msg[0] if msg else "(no message)"))
    return el


def write_outputs(out_dir, cov, elapsed_s=None, check=None, stats=None):
    """budget.json, summary.md, figures/ (and with a check: crosscheck.json, covariance.md);
    returns the budget."""
    from . import figures

    b = bud.analyze(cov)
    write_atomic(os.path.join(out_dir, "budget.json"), bud.dumps(b).encode("ascii"))
    write_atomic(os.path.join(out_dir, "summary.md"),
                 report.summary_md(b, elapsed_s).encode("utf-8"))
    entry = None
    if check is not None:
        entry = crosscheck._lin_entry(stats, cov.header["linearization"])
        pub = {k: v for k, v in check.items() if not k.startswith("_")}
        write_atomic(os.path.join(out_dir, "crosscheck.json"), bud.dumps(pub).encode("ascii"))
        write_atomic(os.path.join(out_dir, "covariance.md"),
                     report.covariance_md(b, check).encode("utf-8"))
    figures.write_figures(b, os.path.join(out_dir, "figures"), cov, entry, check)
    return b


def _common(p):
    p.add_argument("--scenario", default=DEFAULT_SCENARIO,
                   help="scenario file (default: tools/scenarios/f4_mission_random.yaml)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="a scenario override, as igi-sim --set (repeatable)")
    p.add_argument("--designs", default="A,B,C,D",
                   help="comma list of A,B,C,D (default all; D: igi's design, not the "
                        "report's)")
    p.add_argument("--linearization", default="legacy", choices=LINEARIZATIONS,
                   help="the filter's linearization (default legacy)")
    p.add_argument("--out", required=True, help="output directory")
    p.add_argument("--exe", default=None, help="igi-covariance (default build/host-double/)")
    p.add_argument("--cov", default=None,
                   help="an existing covariance file instead of running igi-covariance")


def _analysis(args):
    """(CovFile, elapsed or None) for run and check."""
    designs = _designs(args.designs)
    sets = _sets(args.set)
    if not os.path.isfile(args.scenario):
        raise UsageError("--scenario %s: no such file" % args.scenario)
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "covariance.blk")
    elapsed = None
    if args.cov:
        cov = covfile.read_cov(args.cov)
        if os.path.abspath(args.cov) != os.path.abspath(path):
            with open(args.cov, "rb") as fh:
                write_atomic(path, fh.read())
    else:
        tmp = path + ".part"
        elapsed = run_analysis(args.exe or default_exe(), args.scenario, sets, designs,
                               args.linearization, tmp)
        cov = covfile.read_cov(tmp)
        os.replace(tmp, path)
        cov.path = path
    return cov, elapsed


def _seeds(text):
    import re

    m = re.match(r"^([0-9]+)(?::([0-9]+))?$", text)
    if not m:
        raise UsageError("--seeds '%s': needs N or FIRST:COUNT" % text)
    if m.group(2) is None:
        first, count = 1, int(m.group(1))
    else:
        first, count = int(m.group(1)), int(m.group(2))
    if count < 2:
        raise UsageError("--seeds '%s': needs at least 2 runs" % text)
    return "%d:%d" % (first, count)


def load_or_run_campaign(args, cov):
    """The stats.json dict of the campaign to compare with."""
    from igi.campaign import definition as defn
    from igi.campaign import runner

    if args.campaign and os.path.isfile(os.path.join(args.campaign, "stats.json")):
        path = os.path.join(args.campaign, "stats.json")
        try:
            with open(path, encoding="utf-8") as fh:
                return json.load(fh)
        except (OSError, ValueError) as e:
            raise RunError("%s: cannot read the campaign's statistics: %s" % (path, e)) from e
    out = args.campaign or os.path.join(args.out, "campaign")
    try:
        d, scen = defn.from_sources(scenario=args.scenario, designs=",".join(cov.designs),
                                    linearizations=cov.header["linearization"],
                                    seeds=_seeds(args.seeds), sets=args.set)
        return runner.run_campaign(d, out, workers=args.workers, exe=args.campaign_exe,
                                   progress=not args.no_progress, scenario_path=scen,
                                   report=False)
    except defn.DefinitionError as e:
        raise UsageError(str(e)) from e
    except runner.CampaignError as e:
        raise RunError(str(e)) from e


def cmd_run(args):
    cov, elapsed = _analysis(args)
    write_outputs(args.out, cov, elapsed)
    if elapsed is not None:
        print("covariance: %s in %.2f s -> %s" % (", ".join(cov.designs), elapsed, args.out))
    return 0


def cmd_check(args):
    if args.z <= 0:
        raise UsageError("--z %g: must be positive" % args.z)
    _seeds(args.seeds)
    cov, elapsed = _analysis(args)
    stats = load_or_run_campaign(args, cov)
    try:
        chk = crosscheck.compare(cov, stats, args.z)
    except crosscheck.CrossCheckError as e:
        raise RunError("the campaign cannot be compared: %s" % e) from e
    chk["_t_mc"] = stats["t_s"]
    write_outputs(args.out, cov, elapsed, chk, stats)
    rows = crosscheck.summary_rows(chk)
    bad = [r for r in rows if r[4]]
    print("covariance check: %d of %d states inside the band at every cycle (z = %g); "
          "report %s" % (len(rows) - len(bad), len(rows), args.z,
                         os.path.join(args.out, "covariance.md")))
    return 0


def cmd_report(args):
    path = os.path.join(args.dir, "covariance.blk")
    cov = covfile.read_cov(path)
    write_outputs(args.dir, cov)
    return 0


def cmd_synthetic(args):
    from . import synthetic

    if args.cycles < 1:
        raise UsageError("--cycles %d: must be positive" % args.cycles)
    h, arrays = synthetic.synthetic(k=args.cycles)
    write_atomic(args.out, covfile.write_cov(h, arrays))
    return 0


def parser():
    p = _Parser(prog="covariance.py", description=__doc__.split("\n")[0])
    sub = p.add_subparsers(dest="cmd", required=True, parser_class=_Parser)
    r = sub.add_parser("run", help="the analysis, its budget, tables and figures")
    _common(r)
    c = sub.add_parser("check", help="the analysis against a Monte Carlo campaign")
    _common(c)
    c.add_argument("--seeds", default="500", help="N or FIRST:COUNT (default 500)")
    c.add_argument("--campaign", default=None,
                   help="a campaign directory to reuse (its stats.json) or to run into")
    c.add_argument("--workers", type=int, default=None, help="campaign worker processes")
    c.add_argument("--campaign-exe", default=None,
                   help="igi-campaign-block (default build/host-double/)")
    c.add_argument("--z", type=float, default=crosscheck.DEFAULT_Z,
                   help="band half-width in standard errors (default 3)")
    c.add_argument("--no-progress", action="store_true", help="no progress bar")
    rp = sub.add_parser("report", help="budget, tables and figures again from DIR")
    rp.add_argument("dir", help="a directory written by run or check")
    sy = sub.add_parser("synthetic", help="a synthetic covariance file (known contents)")
    sy.add_argument("--out", required=True, help="the file to write")
    sy.add_argument("--cycles", type=int, default=60, help="cycles (default 60)")
    return p


def main(argv=None):
    try:
        args = parser().parse_args(argv)
        return {"run": cmd_run, "check": cmd_check, "report": cmd_report,
                "synthetic": cmd_synthetic}[args.cmd](args)
    except UsageError as e:
        print("covariance.py: %s" % e, file=sys.stderr)
        return 2
    except (RunError, covfile.CovError) as e:
        print("covariance.py: %s" % e, file=sys.stderr)
        return 1
    except OSError as e:
        print("covariance.py: %s: %s" % (e.filename, e.strerror), file=sys.stderr)
        return 1
