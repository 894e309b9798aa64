"""igi's mission figures beside the report's (AFAL-TR-77-208 Section IV,
docs/spec/results.md section 1), and the figures of Sections II and IV.

    python3 tools/report.py --out DIR [--igi-sim EXE] [--no-plots] [--no-compare-lin]
                            [--md-fragment FILE] [--random-seeds N] [--random-scenario FILE]

DIR holds an `igi-sim --design all` run (summary.json, nav_none.csv, run_A/B/C/D.csv; `make
run` writes build/out).  Design D is igi's, not the report's (docs/design_d.md): it has its
own column, marked so, and no report number; the report's findings and the diagnostics
concern A, B, C alone.  report.py
  * prints the table of summary.json figures beside the report's numbers and writes it to
    DIR/report_table.md and DIR/report_table.csv, with the report's findings on this run;
  * runs the same scenario with the other measurement linearization into DIR/<lin>/ (needs
    igi-sim: --igi-sim, default build/host-double/igi-sim) so that the legacy north bias and
    its removal by best_estimate stand side by side (--no-compare-lin skips it);
  * with --md-fragment FILE, writes the markdown table of every docs/spec/results.md
    section 1 figure (igi legacy and best_estimate beside the report) and the diagnostics
    behind docs/deviations.md
    (satellite geometry, the legacy north-bias prediction, the decomposition of the
    altitude errors in jamming, the terms of Eq. 2-18); tools/seed_study.py writes the same
    fragment together with the seed study (the one command for docs/results.md);
  * with --random-seeds N, runs tools/seed_study.py's study (N seeds of the all-random
    scenario, both linearizations; no report's case, no geometry scan) into DIR/random/
    (seed_study.md, seed_study.json);
  * draws Figures 2-3..2-9 (tools/plot_ins.py) and 4-1..4-16, Table 4-1
    (tools/plot_filter.py) into DIR, unless --no-plots.
Nothing here is tuned to the report: the report's numbers are printed, never used.
Exit status 0 unless a run or a file fails (a finding that differs is reported, not failed).
"""

import argparse
import os
import subprocess
import sys

from igi import scenario as scn
from igi import seed_study
from igi.common import ROOT, default_exe, load_json, read_csv, run_sim
from igi.report.case import (
    FINDINGS,
    build_table,
    case_figures,
    case_fragment,
    diagnostics,
    findings,
    holds_word,
    print_table,
    stats_windows,
    write_table_files,
)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True, help="directory of an igi-sim --design all run")
    ap.add_argument("--igi-sim", help="igi-sim executable (default build/host-double/igi-sim)")
    ap.add_argument("--no-plots", action="store_true")
    ap.add_argument("--no-compare-lin", action="store_true",
                    help="do not run the other linearization")
    ap.add_argument("--md-fragment", metavar="FILE",
                    help="write the markdown table of the docs/spec/results.md section 1 "
                         "figures and the "
                         "diagnostics (both linearizations; needs the other-linearization run)")
    ap.add_argument("--random-seeds", type=int, default=0)
    ap.add_argument("--random-scenario",
                    default=os.path.join(ROOT, "tools", "scenarios", "f4_mission_random.yaml"))
    a = ap.parse_args(argv)

    s = load_json(os.path.join(a.out, "summary.json"))
    exe = a.igi_sim or default_exe()
    other, odir = None, None
    lin = s.get("linearization", "legacy")
    olin = "best_estimate" if lin == "legacy" else "legacy"
    if not a.no_compare_lin and exe:
        odir = os.path.join(a.out, olin)
        try:
            other = run_sim(exe, s.get("scenario_abs", s["scenario"]), odir,
                            ["--linearization", olin, "--seed", str(s["seed"])], echo=True)
        except (subprocess.CalledProcessError, OSError) as e:
            print("report: the %s run failed: %s" % (olin, e))
    title = "igi (%s, seed %s, %s) beside AFAL-TR-77-208" % (
        os.path.basename(s.get("scenario", "?")), s.get("seed"), s.get("linearization"))
    # the scenario as igi-sim read it: its statistics windows (summary.json has none)
    sc = scn.load(s.get("scenario_abs", s["scenario"]), exe) if exe else None
    table = build_table(s, other, stats_windows(sc)[0] if sc else None)
    print_table(table, title)
    fnd = findings(s, other if olin == "legacy" else None,
                   other if olin == "best_estimate" else None)
    print("\nThe report's findings on this run:")
    for key, label in FINDINGS:
        ok, det = fnd[key]
        print("  (%s) %-76s %s (%s)" % (key, label, holds_word(ok), det))
    write_table_files(a.out, table, fnd, title)
    print("wrote", os.path.join(a.out, "report_table.md"), "and report_table.csv")

    if a.md_fragment:
        if other is None:
            print("report: --md-fragment needs the %s run (igi-sim)" % olin)
            return 1
        f_this, f_other = case_figures(a.out, s, sc), case_figures(odir, other, sc)
        d_this = diagnostics(a.out, s, sc)
        d_other = diagnostics(odir, other, sc)
        fl, fb = (f_this, f_other) if lin == "legacy" else (f_other, f_this)
        dl, db = (d_this, d_other) if lin == "legacy" else (d_other, d_this)
        cmd = "python3 tools/report.py " + " ".join(argv if argv is not None else sys.argv[1:])
        with open(a.md_fragment, "w") as fh:
            fh.write(case_fragment(fl, fb, dl, db, cmd))
        print("wrote", a.md_fragment)

    if a.random_seeds > 0:
        if not exe:
            print("report: --random-seeds needs igi-sim (--igi-sim EXE)")
            return 1
        seed_study.main(["--seeds", str(a.random_seeds), "--out",
                         os.path.join(a.out, "random"), "--igi-sim", exe,
                         "--scenario", a.random_scenario, "--no-report-case",
                         "--no-geometry-scan"])

    if not a.no_plots:
        from igi.plots import filter as plot_filter  # matplotlib only when drawing
        from igi.plots import ins as plot_ins
        n = len(plot_ins.plot_all(read_csv(os.path.join(a.out, "nav_none.csv")),
                                  a.out, plot_ins.jam_window(a.out)))
        if any(os.path.exists(os.path.join(a.out, "run_%s.csv" % d)) for d in "ABCD"):
            n += len(plot_filter.plot_all(a.out, a.out))
        print("wrote %d figure and table files into %s" % (n, a.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
