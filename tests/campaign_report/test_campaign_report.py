#!/usr/bin/env python3
"""Tests of the campaign outputs: tools/igi/campaign/report.py (summary.md), figures.py,
tools/campaign_study.py (docs/campaigns.md) and tools/bench_campaign.py's options.

Each CTest test runs one case:
    test_campaign_report.py --work DIR [--campaign-exe EXE] CASE
on the synthetic statistics of synth_stats.py (the stats.json schema of docs/campaign.md,
every number a known function of its place), so that each check names the value the
output must show.  No timing is ever checked.  Exit 0 = pass, 1 = fail (the differences
printed), 77 = skipped (what is missing said).
"""

import argparse
import filecmp
import json
import math
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools"))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, "tests"))

import synth_stats as S  # noqa: E402
from pycheck import case_status  # noqa: E402

from igi.campaign import report  # noqa: E402

STUDY = os.path.join(ROOT, "tools", "campaign_study.py")
BENCH = os.path.join(ROOT, "tools", "bench_campaign.py")
SKIP = 77
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def roundtrip(st):
    """The stats as a reader of stats.json sees them (keys sorted, as written)."""
    return json.loads(json.dumps(st, sort_keys=True))


def render(st, d="build/out/campaign"):
    return report.render_summary(roundtrip(st), d, [])


def line_starting(text, prefix):
    for ln in text.splitlines():
        if ln.startswith(prefix):
            return ln
    return None


def esc(s):
    """A label as it appears in a Markdown table cell."""
    return s.replace("|", "\\|")


# ---------------------------------------------------------------- summary.md


def case_fmt_rules(work):
    """The number format of every table: 3 significant digits, fixed between 1e-3 and 1e5."""
    for x, want in ((4.6213, "4.62"), (1303.2, "1303"), (0.0134, "0.0134"), (9.996, "10.0"),
                    (0.9996, "1.00"), (1e-5, "1.00e-05"), (123456.0, "1.23e+05"), (0, "0"),
                    (-0.412, "-0.412"), (None, "—"), (float("nan"), "—"), (float("inf"), "—"),
                    ("text", "—"), (True, "—"), (29.54, "29.5"), (-615.4, "-615")):
        check(report.fmt(x) == want, "fmt(%r) = %r, expected %r" % (x, report.fmt(x), want))
    check(report.fmt_signed(180.0) == "+180", "fmt_signed(180) = %r" % report.fmt_signed(180.0))
    check(report.fmt_ci([0.0760, 0.324]) == "[0.0760, 0.324]", "fmt_ci")
    check(report.fmt_ci(None) == "—", "fmt_ci(None)")
    check(report.fmt_pct(0.825) == "82 %" or report.fmt_pct(0.825) == "83 %",
          "fmt_pct(0.825) = %r" % report.fmt_pct(0.825))


def case_summary_sections(work):
    """A one-point campaign: every section present, in order; no grid sections."""
    text = render(S.single())
    want = ["# Monte Carlo campaign: synthetic", "## Definition", "## Main results",
            report.MAIN_BEGIN, "### Consistency: ANEES per state group",
            "### Probabilities over the runs (Clopper-Pearson 95 %)", report.MAIN_END,
            "## Details", "### Innovations: NIS of pseudo-range and range-rate",
            "### Jamming figures, legacy (distribution over the runs)",
            "### Before jamming, legacy (per-run figures)",
            "### Truth at the jamming onset, legacy",
            "### Paired differences, legacy (same seed, t interval)",
            "### Jamming figures, best_estimate (distribution over the runs)",
            "## Failures", "## Figures"]
    lines = text.splitlines()
    pos = -1
    for w in want:
        check(w in lines, "section %r missing" % w)
        if w in lines:
            check(lines.index(w) > pos, "section %r out of order" % w)
            pos = lines.index(w)
    for absent in ("## Sweep", "## Myers-Butler: design C with a random-constant scale factor"):
        check(absent not in lines, "%r present without a grid" % absent)
    check("Every run succeeded." in lines, "failures section of a campaign without failures")
    check("| seeds | 1 .. 40 (40) |" in lines, "seed range row")
    check("| fixed overrides | `gps.sigma_pr_ft=20` |" in lines, "fixed overrides row")
    check("| software version | 0.3.0-test |" in lines, "software version row")
    check("| runs (all points, linearizations) | 40 requested, 40 ok, 0 failed |" in lines,
          "runs row")
    cmd = ("    python3 tools/campaign.py run --scenario tools/scenarios/f4_mission_random.yaml "
           "--designs A,B,C --linearizations legacy,best_estimate --seeds 1:40 "
           "--set gps.sigma_pr_ft=20 --block-size 20 --out DIR")
    check(cmd in lines, "the command line:\n%s" % line_starting(text, "    python3"))
    check("Windows (s): before jamming [30, 150], in jamming [150, 225], after jamming "
          "[225, 300]" in lines, "windows line")


def case_consistency_numbers(work):
    """Every cell of the consistency table is the stats' ANEES, verdict and fraction."""
    st = roundtrip(S.single())
    text = report.render_summary(st, "d", [])
    p = st["points"][0]
    for g in report.GROUPS:
        for lin in S.LINS:
            for d in S.DESIGNS:
                grp = p["lin"][lin]["designs"][d]["groups"].get(g)
                if grp is None:
                    continue        # accelerometer: D's alone
                row = line_starting(text, "| %s (%d) | %s | %s | 40 |" % (g, grp["dim"], d, lin))
                check(row is not None, "no consistency row for %s %s %s" % (g, d, lin))
                if row is None:
                    continue
                cells = [c.strip() for c in row.strip("|").split("|")]
                check(cells[4] == report.fmt_ci(grp["band95"]), "band of %s %s %s: %s"
                      % (g, d, lin, cells[4]))
                for i, w in enumerate(report.WINDOWS):
                    e = grp["windows"][w]
                    want = "%s %s (%s in band)" % (report.fmt(e["anees"]), e["verdict"],
                                                   report.fmt_pct(e["frac_cycles_in_band"]))
                    check(cells[5 + i] == want, "%s %s %s %s: %r, expected %r"
                          % (g, d, lin, w, cells[5 + i], want))
    check("| attitude (3) | A | legacy | 40 | [0.760, 1.26] | 4.62 overconfident (3 % in band) "
          "| 2.43 overconfident (3 % in band) | 3.90 overconfident (3 % in band) |"
          in text.splitlines(), "the attitude row by hand")
    concl = line_starting(text, "- legacy, before jamming")
    check(concl == "- legacy, before jamming — consistent: position (A 1.00, B 1.01, C 1.02); "
          "velocity (A 0.810, B 0.820, C 0.830); clock (A 0.980, B 0.990, C 1.00); altimeter "
          "(A 1.21, B 1.22, C 1.23) — overconfident: attitude (A 4.62, B 4.63, C 4.64).",
          "the computed conclusion: %r" % concl)
    # a group whose verdict differs between designs is named per design
    concl = line_starting(text, "- best_estimate, before jamming")
    check(concl is not None and "overconfident: attitude (A 4.82, B 4.83, C 4.84); altimeter "
          "in A (1.41)" in concl, "per-design verdicts: %r" % concl)


def case_probability_numbers(work):
    """The probabilities with their intervals and counts; the sentence follows the CI."""
    st = roundtrip(S.single())
    text = report.render_summary(st, "d", [])
    lines = text.splitlines()
    check([k for k, _ in report.probabilities_of(st)] == [k for k, _ in report.PROBABILITIES
                                                        if not k.startswith("D_")],
          "a campaign without D lists D's probabilities")
    for key, label in report.probabilities_of(st):
        for lin in S.LINS:
            pr = st["points"][0]["lin"][lin]["probabilities"][key]
            want = "| %s | %s | %s | %s | %d / %d |" % (esc(label), lin, report.fmt(pr["p"]),
                                                       report.fmt_ci(pr["ci95"]), pr["k"],
                                                       pr["n"])
            check(want in lines, "probability row %r" % want)
    check("| A has the smallest peak \\|δh\\| in jamming (of A, B, C) | legacy | 0.825 | "
          "[0.707, 0.943] | 33 / 40 |" in lines, "the first probability row by hand")
    # the verdict of each sentence from the interval: above 1/2, below, straddling
    for pr, tail in (({"p": 0.825, "ci95": [0.707, 0.943]}, ": in most runs"),
                     ({"p": 0.2, "ci95": [0.076, 0.324]}, ": in a minority of the runs"),
                     ({"p": 0.525, "ci95": [0.37, 0.68]},
                      ": not decided either way at this number of runs"),
                     ({"p": None, "ci95": None}, None)):
        s = report.probability_sentence(pr, "X")
        check((s is None) if tail is None else (s is not None and s.endswith(tail)),
              "probability sentence for %r: %r" % (pr, s))


def case_design_d_marked(work):
    """With D: every table and figure legend names it as igi's design, not the report's;
    its accelerometer group, the baro NIS (in jamming too), the D - A paired rows, the
    probabilities and the goal ratios (at most 0.8) are shown with the stats' numbers."""
    st = roundtrip(S.single_d())
    text = report.render_summary(st, "d", [])
    lines = text.splitlines()
    lab = esc(report.D_LABEL)
    check(report.D_LABEL == "D (igi's design, not the report's)", "label")
    grp = st["points"][0]["lin"]["legacy"]["designs"]["D"]["groups"]["accelerometer"]
    check(grp["states"] == ["ab_x", "ab_y"] and grp["dim"] == 2, "D accelerometer group")
    alt = st["points"][0]["lin"]["legacy"]["designs"]["D"]["groups"]["altimeter"]
    check(alt["states"] == ["e_po", "e_hsf", "c_sp"] and alt["dim"] == 3,
          "D altimeter group %r" % alt["states"])
    row = line_starting(text, "| accelerometer (2) | %s | legacy | 40 |" % lab)
    check(row is not None and "1.53 overconfident (3 % in band)" in row,
          "accelerometer row %r" % row)
    check(line_starting(text, "| accelerometer (2) | A |") is None, "A has no accelerometer")
    row = line_starting(text, "| %s | legacy |" % lab)
    check(row is not None and row.rstrip().endswith(
        "| 0.950 consistent (90 % in band) | 0.960 consistent (90 % in band) "
        "| 0.970 consistent (90 % in band) |"), "baro NIS columns %r" % row)
    check("| baro before jamming | baro in jamming | baro after jamming |" in text,
          "baro NIS header")
    for d in "ABC":
        check(line_starting(text, "| %s | legacy |" % d).count("|") ==
              line_starting(text, "| %s | legacy |" % lab).count("|"), "NIS columns of " + d)
    check("| D − A peak \\|δh\\| (ft) | 40 | −150 | [−180, −120] | −140 |" in lines
          or "| D − A peak \\|δh\\| (ft) | 40 | -150 | [-180, -120] | -140 |" in lines,
          "paired D - A row")
    check("| D's peak \\|δh\\| is below A's | legacy | 0.900 | [0.807, 0.993] | 36 / 40 |"
          in lines, "probability D below A")
    check("| peak \\|δh\\|, median | 0.620 | yes |" in lines
          and "| peak \\|δh\\|, 90th percentile | 0.850 | no |" in lines
          and "| peak \\|δvz\\|, 90th percentile | 0.800 | yes |" in lines, "goal rows")
    row = line_starting(text, "| peak \\|δh\\| (ft) | %s |" % lab)
    check(row is not None, "D jamming row")
    from igi.campaign import figures

    d = os.path.join(work, "design_d")
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    one = ("legacy",)     # the figures of one linearization: enough, and quicker
    report.write_outputs(d, roundtrip(S.stats([S.point(0, {}, designs=S.ALL_DESIGNS, lins=one)],
                                              S.definition(designs=S.ALL_DESIGNS, lins=one))))
    have = set(os.listdir(os.path.join(d, "figures")))
    for f in ("alt_D_ab_x.png", "alt_D_ab_y.png", "alt_D_e_po.png", "alt_D_c_sp.png",
              "anees_legacy.png",
              "nis_legacy.png", "state_dh.png"):
        check(f in have, "figure %s not written" % f)
    check(figures.COLORS["D"] not in [figures.COLORS[x] for x in "ABC"], "D's colour")


def case_jamming_numbers(work):
    """The jamming distributions of A, B, C with the unaided INS beside them."""
    st = roundtrip(S.single())
    text = report.render_summary(st, "d", [])
    lines = text.splitlines()
    j = st["points"][0]["lin"]["legacy"]
    for key, label in report.JAM_FIGURES:
        for d in S.DESIGNS:
            dist = j["designs"][d]["jam"][key]
            cells = "| ".join(report.fmt(dist[c]) + " " if c != "n" else "40 "
                              for c in report.DIST_COLS)
            lab = label if key not in ("held_est", "held_err") else "%s: %s" % (
                label, report.HELD_STATE[d])
            check(("| %s | %s | %s|" % (esc(lab), d, cells)) in lines,
                  "jamming row %s %s" % (key, d))
    check("| peak \\|δh\\| (ft) | A | 40 | 400 | 464 | 516 | 405 | 300 | 530 |" in lines,
          "the peak |dh| row of A by hand")
    i = lines.index("| peak \\|δh\\| (ft) | C | 40 | 1000 | 1064 | 1116 | 1005 | 900 | 1130 |")
    check(lines[i + 1] == "| peak \\|δh\\| (ft) | none (INS) | 40 | 1200 | 1456 | 1666 | 1220 "
          "| 800 | 1720 |", "the INS row after C's: %r" % lines[i + 1])
    check("- legacy: median peak |δvz| in jamming, smallest to largest: A 2.10 < B 4.70 < C "
          "7.30; unaided INS 4.60 (B, C above it)." in lines, "the computed |dvz| order")
    check("| held altimeter state: e_bh (ft) | B | 40 | 1400 | 1579 | 1726 | 1414 | 1120 | "
          "1764 |" in lines, "B's held e_bh row")


def case_summary_deterministic(work):
    """The same stats.json gives the same summary.md, byte for byte, written twice; neither
    stats.json nor the blocks are changed; no temporary file is left."""
    d = os.path.join(work, "determinism")
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    S.dump(S.single(), os.path.join(d, "stats.json"))
    S.write_block(os.path.join(d, "blocks", "p0_legacy_s1.blk"), 0, "legacy", "ABC", 1,
                  {"seed": [1, 2], "A.jam_peak_abs_dh_ft": [1.0, 2.0]})
    keep = os.path.join(work, "determinism_keep")
    shutil.rmtree(keep, ignore_errors=True)
    shutil.copytree(d, keep)
    with open(os.path.join(d, "stats.json"), encoding="utf-8") as fh:
        st = json.load(fh)
    report.write_outputs(d, st)
    first = open(os.path.join(d, "summary.md"), "rb").read()
    with open(os.path.join(d, "stats.json"), encoding="utf-8") as fh:
        st2 = json.load(fh)
    report.write_outputs(d, st2, draw=False)  # the figures do not change the summary
    second = open(os.path.join(d, "summary.md"), "rb").read()
    check(first == second, "summary.md differs between two writes of the same stats")
    check(filecmp.cmp(os.path.join(d, "stats.json"), os.path.join(keep, "stats.json"),
                      shallow=False), "stats.json changed")
    check(filecmp.cmp(os.path.join(d, "blocks", "p0_legacy_s1.blk"),
                      os.path.join(keep, "blocks", "p0_legacy_s1.blk"), shallow=False),
          "a block changed")
    left = [f for f in os.listdir(d) if f.endswith(".tmp")]
    check(not left, "temporary files left: %s" % left)


def case_summary_from_memory(work):
    """The orchestrator's in-memory stats (numpy arrays, full-precision floats, NaN) give
    the summary of the stats.json it writes (9 significant digits, null): a value whose
    3-digit rounding the 9-digit one changes (2.67500000004 -> 2.675 -> "2.67") included."""
    import numpy as np

    st = S.single()
    g = st["points"][0]["lin"]["legacy"]["designs"]["A"]["groups"]["attitude"]
    g["windows"]["jam"]["anees"] = 2.67500000004
    g["anees"] = np.array(g["anees"], dtype=float)
    g["anees"][3] = np.nan
    st["t_s"] = np.array(st["t_s"])
    mem = report.render_summary(st, "a", [])
    file_form = json.loads(json.dumps(report.canonical(st), sort_keys=True, indent=1))
    check(file_form["points"][0]["lin"]["legacy"]["designs"]["A"]["groups"]["attitude"][
        "windows"]["jam"]["anees"] == 2.675, "the 9-digit form")
    text = json.dumps(file_form)
    check("NaN" not in text and "null" in text, "NaN written as null")
    disk = report.render_summary(json.loads(text), "b", [])
    check(mem == disk, "in-memory and stats.json summaries differ")
    check("| 2.67 overconfident (3 % in band) |" in mem, "the rounded ANEES")


def case_figures_written(work):
    """write_outputs draws every planned figure and, from the blocks, the histograms;
    summary.md lists the planned ones."""
    d = os.path.join(work, "figures")
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    st = roundtrip(S.single())
    for lin in S.LINS:
        vals = {"seed": list(range(1, 11))}
        for i, dd in enumerate(S.DESIGNS):
            for f in ("jam_peak_abs_dh_ft", "jam_peak_abs_dvz_fps", "jam_min_dh_ft",
                      "jam_max_dh_ft"):
                vals["%s.%s" % (dd, f)] = [100.0 * (i + 1) + r for r in range(10)]
        vals["none.jam_peak_abs_dh_ft"] = [1200.0 + r for r in range(9)] + [math.nan]
        S.write_block(os.path.join(d, "blocks", "p0_%s_s1.blk" % lin), 0, lin, "ABC", 1, vals)
    report.write_outputs(d, st)
    from igi.campaign import figures

    planned = figures.planned(st)
    have = set(os.listdir(os.path.join(d, "figures")))
    check(len(planned) == 15 + 4 + 4, "planned figures: %d (%s)" % (len(planned), planned))
    for f in planned + ["hist_legacy.png", "hist_best_estimate.png"]:
        check(f in have, "figure %s not written" % f)
        if f in have:
            with open(os.path.join(d, "figures", f), "rb") as fh:
                check(fh.read(8) == b"\x89PNG\r\n\x1a\n", "%s is not a PNG" % f)
    text = open(os.path.join(d, "summary.md"), encoding="utf-8").read()
    for f in planned:
        check("- `%s`" % f in text.splitlines(), "summary does not list %s" % f)


def case_block_reader(work):
    """The histograms' block reader: the per-run rows of a point's blocks, in seed order
    whatever the order of the files, NaN rows kept."""
    from igi.campaign import figures

    d = os.path.join(work, "blocks")
    shutil.rmtree(d, ignore_errors=True)
    S.write_block(os.path.join(d, "blocks", "p3_legacy_s11.blk"), 3, "legacy", "C", 11,
                  {"seed": [11, 12], "C.jam_peak_abs_dh_ft": [5.0, math.nan]})
    S.write_block(os.path.join(d, "blocks", "p3_legacy_s1.blk"), 3, "legacy", "C", 1,
                  {"seed": [1, 2], "C.jam_peak_abs_dh_ft": [1.5, 2.5]})
    S.write_block(os.path.join(d, "blocks", "p4_legacy_s1.blk"), 4, "legacy", "C", 1,
                  {"seed": [1], "C.jam_peak_abs_dh_ft": [99.0]})
    runs = figures.block_runs(d, 3, "legacy")
    check(runs is not None and list(runs["seed"]) == [1.0, 2.0, 11.0, 12.0],
          "seeds in order: %s" % (runs and list(runs["seed"])))
    v = runs["C.jam_peak_abs_dh_ft"] if runs else [0, 0, 0, 0]
    check(list(v[:3]) == [1.5, 2.5, 5.0] and math.isnan(v[3]), "values: %s" % list(v))
    check(figures.block_runs(d, 3, "best_estimate") is None, "no block: None")
    bad = os.path.join(d, "bad.blk")
    with open(bad, "wb") as fh:
        fh.write(b"NOTCAMP 1\n{}\n")
    try:
        figures.read_block(bad)
        check(False, "a file without the IGICAMP line was read")
    except ValueError as e:
        check("not a campaign block" in str(e), "message: %s" % e)


def case_grid_sweep(work):
    """A 2 x 2 grid without the Myers-Butler key: the sweep table's numbers, the computed
    trends, the sweep figure; no Myers-Butler section."""
    st = roundtrip(S.sweep())
    from igi.campaign import figures

    text = report.render_summary(st, "d", figures.planned(st))
    lines = text.splitlines()
    check("## Sweep" in lines, "no sweep section")
    check(not any(ln.startswith("## Myers-Butler") for ln in lines), "Myers-Butler without key")
    check("| point | `maneuvers[7].altitude_ft` | `error_sources.e_po.x0_ft` | runs ok |"
          in text, "grid columns in the definition's order (grid_keys)")
    check("| 2 | 25000 | 0 | 40 | +180 [+130, +230] | +1.80 [+1.40, +2.20] | 605 | "
          "0.525 [0.370, 0.680] | 0.875 [0.773, 0.977] |" in lines, "sweep row of point 2")
    check(any(ln.startswith("    python3 tools/campaign.py run ") and
              "--set error_sources.e_po.draw=false --grid 'maneuvers[7].altitude_ft=13000,25000' "
              "--grid error_sources.e_po.x0_ft=0,500 " in ln for ln in lines),
          "the command's grid in order")
    want = ("- legacy: as `maneuvers[7].altitude_ft` goes from 13000 to 25000, the mean C − B "
            "peak |δh| falls from 350 to 230 ft (mean over the other grid values); from the "
            "first to the last value it falls in 2 and rises in 0 of 2 rows of the other grid "
            "values, the 95 % intervals at the two ends apart in 2 of 2.")
    check(want in lines, "altitude trend sentence:\n%s" % "\n".join(
        ln for ln in lines if "altitude_ft` goes" in ln))
    check(any(ln.startswith("- legacy: as `error_sources.e_po.x0_ft` goes from 0 to 500, the "
                            "mean C − B peak |δh| rises from 240 to 340 ft") for ln in lines),
          "e_po trend sentence")
    check(any("apart in 0 of 2" in ln and "e_po" in ln and "δh|" in ln for ln in lines),
          "overlapping intervals counted")
    check("![sweep_legacy.png](figures/sweep_legacy.png)" in lines, "sweep figure link")
    d = os.path.join(work, "sweep")
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    report.write_outputs(d, st)
    check(os.path.exists(os.path.join(d, "figures", "sweep_legacy.png")), "sweep figure")


def case_grid_myers_butler(work):
    """A grid over filter.design_c.scale_factor: the comparison's numbers and the count of
    the report's argument, computed."""
    st = roundtrip(S.myers_butler())
    from igi.campaign import figures

    text = report.render_summary(st, "d", figures.planned(st))
    lines = text.splitlines()
    check("## Myers-Butler: design C with a random-constant scale factor" in lines,
          "no Myers-Butler section")
    check("| e_seff 1σ at the jamming start | 0.0100 | 5.00e-04 | 0.0500× |" in lines,
          "sigma at the jamming start (cycle %d)" % S.JAM_START_CYCLE)
    check("| rms δh before jamming (ft) | 20.0 (1σ 18.0) | 75.0 (1σ 18.0) | 3.75× |" in lines,
          "pre-jamming rms altitude")
    # dlat in feet: 1e-6 rad x (10 + k) over the cycles of [30, 150) s (the statistics'
    # before-jamming rule), times the point's feet per radian at each cycle
    ks = [k for k, t in enumerate(S.T_S) if 30.0 <= t < 150.0]
    rms = math.sqrt(sum(((10.0 + k) * 1e-6 * 1.2 * S.FT_PER_RAD_N[k]) ** 2 for k in ks)
                    / len(ks))
    row = line_starting(text, "| rms north position before jamming (ft) |")
    check(row is not None and row.split("|")[2].strip().startswith(report.fmt(rms)),
          "north rms in feet: %r, expected %s" % (row, report.fmt(rms)))
    check("- its e_seff 1σ at the jamming start is smaller (5.00e-04 against 0.0100): yes"
          in lines, "count 1")
    check("- its rms latitude, longitude and clock errors before jamming are larger (0 of 3; "
          "north 1.00×, east 1.00×, clock 1.00×): no" in lines, "count 3")
    check("- its altimeter state is overconfident before jamming (ANEES 37.5): yes" in lines,
          "count 4")
    check(sum(1 for ln in lines if "holds on 3 of these 4 counts" in ln) == 2,
          "the argument's count, per linearization")
    check("mb_legacy.png" in figures.planned(st), "Myers-Butler figure planned")


def case_point_axes_and_window_rule(work):
    """The report takes each point's own cycle axis (a grid may move the jamming window)
    and the statistics' one window rule (stats.point_window_masks): the cycles of each
    window, the jamming start cycle and the feet per radian are the point's, not point
    0's."""
    import numpy as np

    from igi.campaign import stats as cstats

    st = roundtrip(S.myers_butler())
    moved = roundtrip(S.point(1, {"filter.design_c.scale_factor": "random_constant"},
                              designs=("C",), seff_sigma=0.0005, jam=(100.0, 175.0)))
    moved["ft_per_rad_n"] = [2.0 * f for f in moved["ft_per_rad_n"]]
    t = np.array(S.T_S)
    jam = np.array(moved["jammed"]) != 0
    want = {"pre_jam": (t >= 30.0) & (t < 100.0), "jam": jam & (t >= 100.0) & (t <= 175.0),
            "post_jam": ~jam & (t > 175.0)}
    masks = cstats.window_masks(t, moved["jammed"], {"pre_jam_start_s": 30.0,
                                                     "jam": [[100.0, 175.0]]})
    for w, m in want.items():
        got = report.window_cycles(moved, w)
        check(got == [int(k) for k in np.nonzero(m)[0]] == list(np.nonzero(masks[w][0])[0]),
              "%s cycles %s" % (w, got))
    check(report.window_cycles(moved, "jam")[0] == 19 and
          report.window_cycles(moved, "post_jam")[0] == 35, "window edges")
    check(report.jam_start_cycle(moved) == 18, "jamming start cycle of the point")
    f = report.mb_figures(st, moved, "legacy")
    check(f["sigma_seff_jam"] == 0.0005, "sigma at the point's jamming start")
    ks = [k for k, tk in enumerate(S.T_S) if 30.0 <= tk < 100.0]
    rms = math.sqrt(sum(((10.0 + k) * 1e-6 * 1.2 * 2.0 * S.FT_PER_RAD_N[k]) ** 2 for k in ks)
                    / len(ks))
    check(abs(f["rms_dlat"] - rms) <= 1e-12 * rms, "north rms %r, expected %r"
          % (f["rms_dlat"], rms))
    # stats without the factors show no value in feet (no constant stands in)
    del moved["ft_per_rad_n"]
    check(report.mb_figures(st, moved, "legacy")["rms_dlat"] is None, "no factor, no feet")


def case_failed_points(work):
    """A point that cannot be flown and one that lost runs: recorded, not fatal."""
    st = roundtrip(S.with_failures())
    text = report.render_summary(st, "d", [])
    lines = text.splitlines()
    check("| runs (all points, linearizations) | 80 requested, 38 ok, 42 failed |" in lines,
          "runs row")
    check("| 0 | jamming[0].start_s=685 | 2 of 40 | `seed 7: filter A: IGI_ERR_ENVELOPE at t "
          "= 912 s` |" in lines, "failure row of point 0")
    check(any(ln.startswith("| 1 | jamming[0].start_s=5000 | 40 of 40 | "
                            "`f4_mission_random.yaml:118:") for ln in lines),
          "failure row of point 1")
    check("No run of this point succeeded: no statistics (see Failures)." in lines,
          "the empty point")
    check("### Point 1: jamming[0].start_s=5000 (0 of 40 runs ok)" in lines, "point heading")
    d = os.path.join(work, "failed")
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    report.write_outputs(d, st)
    have = os.listdir(os.path.join(d, "figures"))
    check("p0_state_dh.png" in have and not any(f.startswith("p1_") for f in have),
          "figures of the point that flew only: %s" % sorted(have)[:5])


def case_main_table(work):
    """The block `make campaign` prints: the consistency table and the probabilities."""
    text = render(S.single())
    m = report.main_table(text)
    check(m.startswith("### Consistency: ANEES per state group"), "main table start: %r"
          % m[:40])
    check("### Probabilities over the runs" in m and "## Details" not in m, "main table end")
    check(report.main_table("no markers") == "", "no markers: empty")


# ---------------------------------------------------------------- campaign_study.py


def study_dirs(work, name, sweep=None, mb=True):
    d = os.path.join(work, name)
    shutil.rmtree(d, ignore_errors=True)
    parts = [("random", S.single()), ("sweep", sweep or S.sweep())]
    if mb:
        parts.append(("myers_butler", S.myers_butler()))
    for n, st in parts:
        os.makedirs(os.path.join(d, n))
        S.dump(st, os.path.join(d, n, "stats.json"))
    return d


def run_study(args):
    return subprocess.run([sys.executable, STUDY] + args, capture_output=True, text=True)


def case_fragment(work):
    """docs/campaigns.md from three stats.json and a benchmark: every section, the date and
    command, the numbers of the stats, the claim's computed answer."""
    d = study_dirs(work, "study")
    bench = os.path.join(d, "bench.json")
    with open(bench, "w") as fh:
        json.dump({"campaign_missions": 1000, "campaign_designs": "A,B,C",
                   "campaign_linearization": "legacy", "campaign_workers": 2, "cpu_count": 2,
                   "campaign_wall_s": [41.2, 40.1, 43.0], "campaign_wall_median_s": 41.2,
                   "campaign_missions_per_s": 24.27, "campaign_missions_per_s_per_core": 12.14,
                   "campaign_peak_rss_orchestrator_mb": 61.0,
                   "campaign_peak_rss_largest_worker_mb": 9.5,
                   "campaign_goal": "1000 missions x A, B, C in <= 60 s, <= 500 MB",
                   "campaign_goal_met": True, "campaign_report_s": 7.5,
                   "scaling_missions": 200, "scaling_wall_1_worker_s": 16.0,
                   "scaling_wall_2_workers_s": 8.5, "scaling_speedup_2_workers": 1.882,
                   "scaling_efficiency_2_workers": 0.941}, fh)
    frag = os.path.join(d, "campaigns.md")
    p = run_study(["--no-run", "--out", d, "--bench", bench, "--fragment", frag,
                   "--date", "2026-12-17"])
    check(p.returncode == 0, "campaign_study exit %d: %s" % (p.returncode, p.stderr))
    if p.returncode:
        return
    text = open(frag, encoding="utf-8").read()
    lines = text.splitlines()
    for h in ("# Monte Carlo campaigns: the design comparison as statistics",
              "## 1. Consistency over the all-random scenario",
              "## 2. The report's orderings as probabilities",
              "## 3. The Section V claim: jamming onset altitude and zero-setting error",
              "## 4. Myers-Butler: design C with a random-constant scale factor",
              "## 5. The campaign benchmark"):
        check(h in lines, "fragment section %r" % h)
    check(re.search(r"^Generated on 2026-12-17 by `python3 tools/campaign_study.py --no-run "
                    r"--out \S+ --bench \S+ --fragment \S+` \(tools/campaign_study.py; "
                    r"software version 0.3.0-test\)", text, re.M) is not None,
          "date and command line")
    check("| attitude (3) | A | legacy | 40 | [0.760, 1.26] | 4.62 overconfident (3 % in band) "
          "| 2.43 overconfident (3 % in band) | 3.90 overconfident (3 % in band) |" in lines,
          "consistency row")
    check("| A has the smallest peak \\|δh\\| in jamming (of A, B, C) | legacy | 0.825 | "
          "[0.707, 0.943] | 33 / 40 |" in lines, "probability row")
    check("legacy: the sweep supports the claim on every count." in lines, "claim answer")
    check("- legacy, higher onset altitude: from `maneuvers[7].altitude_ft` = 13000 to 25000, "
          "C's mean peak |δh| goes from 1172 to 772 ft (smaller; in 2 of the 2 rows of the "
          "other key)." in lines, "altitude line of the claim")
    check("holds on 3 of these 4 counts." in text, "Myers-Butler count")
    check("| wall time, median of 3 (s) | 41.2 (runs: 41.2, 40.1, 43.0) |" in lines,
          "benchmark wall time")
    check("| scaling, 200 missions: 1 worker; 2 workers (s) | 16.0; 8.50 (speedup 1.88, "
          "efficiency 0.941) |" in lines, "benchmark scaling")
    check(not os.path.exists(frag + ".tmp"), "temporary file left")


def case_fragment_claim_refuted(work):
    """A sweep in which C's errors grow with the onset altitude and shrink with e_po: the
    computed answer says the claim is not supported."""
    st = roundtrip(S.sweep())
    for p in st["points"]:
        h = p["sets"]["maneuvers[7].altitude_ft"]
        e = p["sets"]["error_sources.e_po.x0_ft"]
        for lin in p["lin"].values():
            lin["designs"]["C"]["jam"]["peak_abs_dh_ft"]["mean"] = 500.0 + 0.01 * h - 0.1 * e
            lin["designs"]["C"]["jam"]["peak_abs_dvz_fps"]["mean"] = 5.0 + 1e-4 * h - 1e-3 * e
    d = study_dirs(work, "study_refuted", sweep=st, mb=False)
    frag = os.path.join(d, "campaigns.md")
    p = run_study(["--no-run", "--out", d, "--fragment", frag])
    check(p.returncode == 0, "exit %d: %s" % (p.returncode, p.stderr))
    text = open(frag, encoding="utf-8").read() if p.returncode == 0 else ""
    check("legacy: the sweep does not support the claim on any count." in text.splitlines(),
          "refuted claim")
    check("## 4. Myers-Butler\n\nNot run (" in text, "a missing campaign is said")
    check("Not measured yet (`make bench-campaign`" in text, "a missing benchmark is said")
    check(re.search(r"^Generated on \d{4}-\d\d-\d\d by ", text, re.M) is not None, "date")


def case_fragment_bad_options(work):
    """Bad options: exit 2, the option named, nothing written."""
    frag = os.path.join(work, "never.md")
    for args, name in ((["--only", "random,bogus"], "--only"), (["--seeds", "0"], "--seeds"),
                       (["--mb-seeds", "100001"], "--mb-seeds"), (["--workers", "0"],
                                                                  "--workers"),
                       (["--workers", "2", "--scheduler", "tcp://x:1"], "--scheduler")):
        p = run_study(args + ["--no-run", "--fragment", frag])
        check(p.returncode == 2 and name in p.stderr, "%s: exit %d, %s" % (args, p.returncode,
                                                                           p.stderr.strip()))
    check(not os.path.exists(frag), "a page was written after a bad option")
    d = os.path.join(work, "study_unwritable")
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    p = run_study(["--no-run", "--out", d, "--fragment", os.path.join(d, "no", "such.md")])
    check(p.returncode == 1 and "--fragment" in p.stderr, "unwritable page: exit %d %s"
          % (p.returncode, p.stderr.strip()))


# ---------------------------------------------------------------- bench_campaign.py


def run_bench(args):
    return subprocess.run([sys.executable, BENCH] + args, capture_output=True, text=True)


def case_bench_args(work):
    """bench_campaign.py refuses bad options with exit 2 naming the option, writes nothing;
    --dry-run prints the plan."""
    out = os.path.join(work, "bench.json")
    if os.path.exists(out):
        os.remove(out)
    exe = sys.executable  # any executable file passes the --exe check
    for args, name in ((["--missions", "0"], "--missions"), (["--missions", "x"], "--missions"),
                       (["--missions", "100001"], "--missions"), (["--repeat", "21"], "--repeat"),
                       (["--block-size", "0"], "--block-size"), (["--workers", "0"],
                                                                 "--workers"),
                       (["--scaling-missions", "-1"], "--scaling-missions"),
                       (["--designs", "B,A"], "--designs"), (["--designs", "A,A"], "--designs"),
                       (["--designs", "D"], "--designs"), (["--designs", ""], "--designs"),
                       (["--linearization", "exact"], "--linearization"),
                       (["--scenario", os.path.join(work, "none.yaml")], "--scenario")):
        p = run_bench(args + ["--exe", exe, "--out", out])
        check(p.returncode == 2 and name in p.stderr, "%s: exit %d, %r" % (
            args, p.returncode, p.stderr.strip()))
    p = run_bench(["--exe", os.path.join(work, "no-such-exe"), "--out", out])
    check(p.returncode == 2 and "--exe" in p.stderr, "missing exe: %r" % p.stderr.strip())
    check(not os.path.exists(out), "output written after a bad option")
    p = run_bench(["--dry-run", "--missions", "7", "--designs", "A,C", "--workers", "3",
                   "--scaling-missions", "5", "--out", out,
                   "--exe", os.path.join(work, "no-such-exe")])
    check(p.returncode == 0, "dry run: exit %d %s" % (p.returncode, p.stderr))
    if p.returncode == 0:
        plan = json.loads(p.stdout)
        check(plan["definition"]["seeds"] == {"first": 1, "count": 7}, "plan seeds")
        check(plan["definition"]["designs"] == ["A", "C"], "plan designs")
        check(plan["definition"]["linearizations"] == ["legacy"], "plan linearization")
        check([(r["what"], r["missions"], r["workers"]) for r in plan["runs"]]
              == [("campaign", 7, 3), ("scaling", 5, 1), ("scaling", 5, 2)],
              "plan runs: %s" % plan["runs"])
    p = run_bench(["--dry-run", "--no-scaling", "--out", out])
    check(p.returncode == 0 and len(json.loads(p.stdout or "{}").get("runs", [])) == 1,
          "--no-scaling plan")
    check(not os.path.exists(out), "a dry run wrote the output")


def case_bench_smoke(work, campaign_exe):
    """The benchmark end to end on 3 missions (needs the worker and the orchestrator):
    every key, counts as asked, positive times and memory; no timing is judged."""
    if not campaign_exe or not os.path.exists(campaign_exe):
        print("SKIP: no igi-campaign-block")
        return SKIP
    try:
        import igi.campaign.runner  # noqa: F401
    except ImportError as e:
        print("SKIP: igi.campaign.runner not importable (%s)" % e)
        return SKIP
    out = os.path.join(work, "bench_smoke.json")
    p = run_bench(["--exe", campaign_exe, "--missions", "3", "--repeat", "1",
                   "--scaling-missions", "2", "--block-size", "2", "--out", out,
                   "--work", os.path.join(work, "bench_smoke_work")])
    check(p.returncode == 0, "exit %d: %s%s" % (p.returncode, p.stdout, p.stderr))
    if p.returncode:
        return None
    with open(out) as fh:
        res = json.load(fh)
    check(res["campaign_missions"] == 3 and len(res["campaign_wall_s"]) == 1, "counts")
    for k in ("campaign_wall_median_s", "campaign_missions_per_s",
              "campaign_missions_per_s_per_core", "campaign_peak_rss_orchestrator_mb",
              "campaign_peak_rss_largest_worker_mb", "scaling_wall_1_worker_s",
              "scaling_wall_2_workers_s", "scaling_speedup_2_workers"):
        check(isinstance(res.get(k), (int, float)) and res[k] > 0, "%s = %r" % (k, res.get(k)))
    check(res["campaign_goal_met"] is False, "the goal needs 1000 missions")
    return None


CASES = {n[len("case_"):]: f for n, f in globals().items() if n.startswith("case_")}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--work", required=True)
    ap.add_argument("--campaign-exe", default=None)
    ap.add_argument("case", choices=sorted(CASES))
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    if a.case == "bench_smoke":
        rc = CASES[a.case](a.work, a.campaign_exe)
    else:
        rc = CASES[a.case](a.work)
    return case_status(rc, failures)


if __name__ == "__main__":
    sys.exit(main())
