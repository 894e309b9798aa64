#!/usr/bin/env python3
"""The campaigns docs/campaigns.md reports, and that page from their numbers.

    python3 tools/campaign_study.py [--out build/out/campaigns] [--exe PATH]
        [--workers N | --scheduler ADDRESS] [--only random,sweep,myers_butler]
        [--seeds 500] [--sweep-seeds 100] [--mb-seeds 200] [--no-run]
        [--bench build/out/bench_campaign.json] [--fragment docs/campaigns.md]

Three campaigns, each into its own directory under --out (campaign.json, stats.json,
summary.md, figures/; an interrupted study resumes where it stopped):

  random        --seeds seeds of tools/scenarios/f4_mission_random.yaml (every error
                source drawn), designs A, B, C, both linearizations: the consistency table,
                the jamming distributions and the probabilities of the report's orderings;
  sweep         the report's closing claim (Section V: had jamming started at a higher
                altitude or the zero-setting error been smaller, C's errors would have been
                smaller): a grid of the jamming-onset altitude (the climb's target,
                maneuvers[7].altitude_ft, reached before the jamming starts at 685 s for
                every value, 13,000 to 31,000 ft) x the initial e_po (drawn no more:
                error_sources.e_po.draw=false, error_sources.e_po.x0_ft), designs B and C,
                the report's legacy linearization, --sweep-seeds seeds per point;
  myers_butler  design C with the report's random-walk scale factor against the random
                constant of Myers and Butler (filter.design_c.scale_factor), both
                linearizations, --mb-seeds seeds.

--fragment FILE writes the page (docs/campaigns.md) from the three stats.json and the
campaign benchmark's JSON (--bench, when it exists): the consistency table, the
probabilities, the sweep's answer to the claim, the Myers-Butler result and the
benchmark, with the command and the date.  Every conclusion in it is computed from the
numbers (igi.campaign.report).  --no-run writes the page from the directories as they are.
Exit 0 on success, 2 on a bad option, 1 when a campaign or the page fails.
"""

import argparse
import json
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))

from igi.campaign import report, study  # noqa: E402  (after the path)

SCENARIO = "tools/scenarios/f4_mission_random.yaml"
ALT_KEY = "maneuvers[7].altitude_ft"
EPO_KEY = "error_sources.e_po.x0_ft"
ALT_VALUES = [13000, 19000, 25000, 31000]
EPO_VALUES = [0, 250, 500, 1000]
CAMPAIGNS = ("random", "sweep", "myers_butler")


def definitions(a):
    """The three campaign definitions (docs/campaign.md format), by name."""
    return {
        "random": {"name": "all-random scenario, %d seeds" % a.seeds, "scenario": SCENARIO,
                   "designs": ["A", "B", "C"], "linearizations": ["legacy", "best_estimate"],
                   "seeds": {"first": 1, "count": a.seeds}, "block_size": 25, "set": {},
                   "grid": {}, "keep_runs": False},
        "sweep": {"name": "Section V sweep: jamming-onset altitude x initial e_po",
                  "scenario": SCENARIO, "designs": ["B", "C"], "linearizations": ["legacy"],
                  "seeds": {"first": 1, "count": a.sweep_seeds}, "block_size": 25,
                  "set": {"error_sources.e_po.draw": "false"},
                  "grid": {ALT_KEY: list(ALT_VALUES), EPO_KEY: list(EPO_VALUES)},
                  "keep_runs": False},
        "myers_butler": {"name": "Myers-Butler: design C's scale factor, random walk against "
                                 "random constant", "scenario": SCENARIO, "designs": ["C"],
                         "linearizations": ["legacy", "best_estimate"],
                         "seeds": {"first": 1, "count": a.mb_seeds}, "block_size": 25,
                         "set": {}, "grid": {report.MB_KEY: [report.MB_WALK,
                                                             report.MB_CONSTANT]},
                         "keep_runs": False},
    }


def section_random(st):
    out = ["## 1. Consistency over the all-random scenario", ""]
    p = (st.get("points") or [None])[0]
    if not p or not p.get("lin"):
        return out + ["No successful run.", ""]
    d = report.definition(st)
    out += ["%s seeds of `%s`, designs %s, linearizations %s; %s runs ok, %s failed (seeds × "
            "linearizations). ANEES "
            "of each state group (the mean over the window's cycles of the per-cycle average "
            "NEES), its two-sided 95 %% chi-square band for N runs, the verdict and the "
            "fraction of the window's cycles inside the band." % (
                report.get(d, "seeds", "count"), d.get("scenario"),
                ", ".join(d.get("designs") or []), ", ".join(d.get("linearizations") or []),
                report.get(p, "runs", "ok"), report.get(p, "runs", "failed")), ""]
    out += report.table(["group (dim)", "design", "linearization", "runs N", "95 % band",
                         "before jamming", "in jamming", "after jamming"],
                        report.consistency_rows(st, p))
    out += [""] + report.consistency_conclusions(st, p) + [""]
    out += ["## 2. The report's orderings as probabilities", ""]
    out += ["Over the same runs; Clopper-Pearson exact 95 % intervals.", ""]
    out += report.table(["event", "linearization", "P", "95 % CI", "runs k / n"],
                        report.probability_rows(st, p))
    out += [""] + report.probability_conclusions(st, p) + [""]
    for lin in report.point_lins(st, p):
        out += ["Jamming figures, %s (distribution over the runs):" % lin, ""]
        out += report.table(["figure", "design"] + list(report.DIST_COLS),
                            report.jam_rows(st, p, lin))
        out += [""] + report.jam_conclusions(st, p, lin) + [""]
    return out


def claim_answer(st, lin):
    """The report's Section V claim against the sweep: C's mean peak |dh| and |dvz|
    along the onset altitude (expected to fall as it rises) and along the initial e_po
    (expected to fall as it shrinks), each from the per-point means."""
    def c_mean(key):
        return lambda pd: (report.num(report.get(pd, "designs", "C", "jam", key, "mean")),
                           None, None)

    lines, holds = [], []
    for key, lab, unit in (("peak_abs_dh_ft", "C's mean peak |δh|", "ft"),
                           ("peak_abs_dvz_fps", "C's mean peak |δvz|", "ft/s")):
        for gk, want in ((ALT_KEY, "falls"), (EPO_KEY, "rises")):
            means, ends = report.trend(st, lin, gk, c_mean(key))
            if len(means) < 2:
                continue
            (v0, y0), (v1, y1) = means[0], means[-1]
            agree = sum(1 for s, e in ends if (e[0] < s[0] if want == "falls"
                                               else e[0] > s[0]))
            what = "higher onset altitude" if gk == ALT_KEY else "smaller initial e_po"
            if gk == ALT_KEY:
                frm, to, ya, yb = v0, v1, y0, y1
            else:
                frm, to, ya, yb = v1, v0, y1, y0
            smaller = yb < ya
            holds.append(smaller)
            lines.append("- %s, %s: from `%s` = %s to %s, %s goes from %s to %s %s "
                         "(%s; in %d of the %d rows of the other key)." % (
                             lin, what, gk, frm, to, lab, report.fmt(ya), report.fmt(yb),
                             unit, "smaller" if smaller else "not smaller", agree, len(ends)))
    if not holds:
        return ["- %s: the sweep has no numbers for design C." % lin]
    verdict = ("supports the claim on every count" if all(holds) else
               "does not support the claim on any count" if not any(holds) else
               "supports the claim on %d of %d counts" % (sum(holds), len(holds)))
    return lines + ["", "%s: the sweep %s." % (lin, verdict)]


def section_sweep(st):
    out = ["## 3. The Section V claim: jamming onset altitude and zero-setting error", ""]
    d = report.definition(st)
    grid = {k: (d.get("grid") or {})[k] for k in report.grid_keys(st)}
    out += ["The report closes (Section V): had the period of jamming started at a higher "
            "altitude or had the zero-setting error been smaller, C's errors would have been "
            "smaller. Grid: %s; fixed: %s; designs %s, %s seeds per point." % (
                "; ".join("`%s` in %s" % (k, ", ".join(str(v) for v in vs))
                          for k, vs in grid.items()),
                ", ".join("`%s=%s`" % kv for kv in report.set_items(st)) or "none",
                ", ".join(d.get("designs") or []), report.get(d, "seeds", "count")), ""]
    for lin in d.get("linearizations") or []:
        out += report.table(["point"] + ["`%s`" % k for k in grid]
                            + ["runs ok", "C − B peak |δh| (ft) [95 % CI]",
                               "C − B peak |δvz| (ft/s) [95 % CI]", "C mean peak |δh| (ft)",
                               "P(C |δh| > B) [CI]", "P(C |δvz| > B) [CI]"],
                            report.sweep_rows(st, lin))
        out += [""] + claim_answer(st, lin) + [""]
    return out


def section_mb(st):
    lines = report.section_myers_butler(st)
    lines[0] = "## 4. Myers-Butler: design C with a random-constant scale factor"
    return lines


def section_bench(bench):
    out = ["## 5. The campaign benchmark", ""]
    if not bench:
        return out + ["Not measured yet (`make bench-campaign` writes "
                      "build/out/bench_campaign.json).", ""]
    rows = [("missions x designs (linearization)", "%s x %s (%s)" % (
        bench.get("campaign_missions"), bench.get("campaign_designs"),
        bench.get("campaign_linearization"))),
        ("workers (cores of the machine)", "%s (%s)" % (bench.get("campaign_workers"),
                                                       bench.get("cpu_count"))),
        ("wall time, median of %d (s)" % len(bench.get("campaign_wall_s") or []),
         "%s (runs: %s)" % (report.fmt(bench.get("campaign_wall_median_s")),
                            ", ".join(report.fmt(x) for x in bench.get("campaign_wall_s")
                                      or []))),
        ("missions per second; per core", "%s; %s" % (
            report.fmt(bench.get("campaign_missions_per_s")),
            report.fmt(bench.get("campaign_missions_per_s_per_core")))),
        ("peak memory: orchestrator; largest worker (MB)", "%s; %s" % (
            report.fmt(bench.get("campaign_peak_rss_orchestrator_mb")),
            report.fmt(bench.get("campaign_peak_rss_largest_worker_mb")))),
        ("goal", "%s: %s" % (bench.get("campaign_goal"),
                             "met" if bench.get("campaign_goal_met") else "not met")),
        ("report (summary.md and figures, apart) (s)",
         report.fmt(bench.get("campaign_report_s")))]
    if bench.get("scaling_missions") is not None:
        rows.append(("scaling, %s missions: 1 worker; 2 workers (s)"
                     % bench["scaling_missions"], "%s; %s (speedup %s, efficiency %s)" % (
                         report.fmt(bench.get("scaling_wall_1_worker_s")),
                         report.fmt(bench.get("scaling_wall_2_workers_s")),
                         report.fmt(bench.get("scaling_speedup_2_workers")),
                         report.fmt(bench.get("scaling_efficiency_2_workers")))))
    return out + report.table(["", ""], rows) + [""]


def fragment(out, bench, date, command):
    """The text of docs/campaigns.md from the study's directories."""
    versions = set()
    body = []
    for name, fn in (("random", section_random), ("sweep", section_sweep),
                     ("myers_butler", section_mb)):
        st, err = study.load_stats(out, name)
        if st is None:
            title = {"random": "## 1. Consistency over the all-random scenario",
                     "sweep": "## 3. The Section V claim",
                     "myers_butler": "## 4. Myers-Butler"}[name]
            body += [title, "", "Not run (%s)." % err, ""]
            continue
        versions.add(str(st.get("software_version")))
        body += fn(st)
    body += section_bench(bench)
    head = ["# Monte Carlo campaigns: the design comparison as statistics", "",
            "Generated on %s by `%s` (tools/campaign_study.py; software version %s) from the "
            "campaigns' stats.json; do not edit by hand. What the statistics are and how they "
            "are computed: [campaign.md](campaign.md). Each campaign's full summary and "
            "figures are in its directory (`build/out/campaigns/<name>/summary.md`)." % (
                date, command, ", ".join(sorted(versions)) or "—"), ""]
    lines = head + body
    while lines and lines[-1] == "":
        lines.pop()
    return "\n".join(lines) + "\n"


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    study.add_run_options(ap, os.path.join("build", "out", "campaigns"), CAMPAIGNS)
    ap.add_argument("--sweep-seeds", type=int, default=100)
    ap.add_argument("--mb-seeds", type=int, default=200)
    study.add_no_run_option(ap)
    ap.add_argument("--bench", default=None)
    study.add_fragment_option(ap)
    study.add_date_option(ap)
    a = ap.parse_args(argv)
    study.check_only(ap, a, CAMPAIGNS)
    study.check_seeds(ap, (("--seeds", a.seeds), ("--sweep-seeds", a.sweep_seeds),
                           ("--mb-seeds", a.mb_seeds)))
    study.check_workers(ap, a)
    return a


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    a = parse_args(argv)
    study.absolute_paths(a, ("out", "exe", "bench", "fragment"))
    os.chdir(ROOT)  # the definitions name the scenario from the repository root
    if not a.no_run:
        defs = definitions(a)
        try:
            for name in a.only:
                study.run(a, name, defs[name], "campaign_study")
        except Exception as e:  # the runner's own failure: say it, keep what is finished
            print("campaign_study.py: campaign failed: %s" % e, file=sys.stderr)
            return 1
    if a.fragment:
        bench = None
        if a.bench and os.path.exists(a.bench):
            try:
                with open(a.bench, encoding="utf-8") as fh:
                    bench = json.load(fh)
            except (OSError, ValueError) as e:
                print("campaign_study.py: --bench %s: %s" % (a.bench, e), file=sys.stderr)
                return 1
        date = study.page_date(a.date)
        command = study.shown_command(argv, "tools/campaign_study.py")
        text = fragment(a.out, bench, date, command)
        try:
            study.write_atomic(a.fragment, text)
        except OSError as e:
            print("campaign_study.py: --fragment %s: %s" % (a.fragment, e.strerror),
                  file=sys.stderr)
            return 1
        print("wrote", a.fragment)
    return 0


if __name__ == "__main__":
    sys.exit(main())
