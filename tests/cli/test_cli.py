#!/usr/bin/env python3
"""Command-line tests of igi-sim.

Each CTest test runs one case:
    test_cli.py --exe PATH/igi-sim --work DIR CASE
The base scenario is tests/cli/data/short_mission.yaml (60 s of flight, so a run
takes a few tens of milliseconds); each malformed variant is that file with ONE
line edited, written into the work directory, so the expected line number of the
error message is the line that was edited.  Only the Python standard library is
used.  Exit status 0 = pass; a failure prints what differed.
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
BASE = os.path.join(HERE, "data", "short_mission.yaml")

OPTIONS = ["--scenario", "--out", "--design", "--seed", "--set", "--linearization", "--gate",
           "--dump-inputs", "--dump-truth", "--dump-scenario-json", "--quiet", "--help"]
ROOT = os.path.dirname(os.path.dirname(HERE))
SCENARIOS = os.path.join(ROOT, "tools", "scenarios")

# The keys summary.json must have.
NONE_KEYS = ["dh0_ft", "da0_fps2", "jam_peak_abs_dh_ft", "jam_peak_abs_dvz_fps"]
DESIGN_KEYS = ["jam_peak_abs_dh_ft", "jam_min_dh_ft", "jam_max_dh_ft", "jam_peak_abs_dvz_fps",
               "prejam_rms_east_ft", "prejam_rms_north_ft", "prejam_mean_north_ft",
               "prejam_sigma_east_ft", "prejam_sigma_north_ft", "frac_within_1sigma",
               "rejected_measurements"]
GROUPS = ["position", "velocity", "attitude", "clock", "altimeter"]
HELD_KEY = {"A": None, "B": "held_e_bh_ft", "C": "held_e_seff", "D": "held_e_po_ft"}

# Malformed scenarios: (case, regex matching the ONE line to edit, replacement,
# field the message must name), one per kind of bad input.
MALFORMED = {
    "unknown_key": (r"^duration_s: 60\b.*$", "duration_s: 60\ncolour: blue", "colour"),
    "missing_field": (r"^duration_s: 60\b.*$", "", "duration_s"),
    "non_numeric": (r"^  speed_fps: 819\b.*$", "  speed_fps: fast", "start.speed_fps"),
    "negative_duration": (r"^duration_s: 60\b.*$", "duration_s: -60", "duration_s"),
    "bank_90_deg": (r"^  - \{type: turn, heading_change_deg: 30, bank_deg: 45\}$",
                    "  - {type: turn, heading_change_deg: 30, bank_deg: 90}",
                    "maneuvers[1].bank_deg"),
    "altitude_below_1000ft": (r"^  alt_ft: 23335\b.*$", "  alt_ft: -1500", "start.alt_ft"),
    # Fewer than four satellites at the epoch: with every epoch of the 24-satellite
    # constellation at least four are above 5 deg here, so the edit raises the mask;
    # the message names the epoch (the check is the driver's, mission.c).
    "epoch_few_satellites": (r"^  elevation_mask_deg: 5\b.*$", "  elevation_mask_deg: 70",
                             "start.gps_epoch_s"),
    "jamming_outside_mission": (r"^  - \{start_s: 40, end_s: 50\}$",
                                "  - {start_s: 40, end_s: 90}", "jamming[0].end_s"),
    "yaml_syntax": (r"^  k2_per_s2: 3.0e-4$", "  k2_per_s2: [3.0e-4", None),
    # The constellation fields, each refused at its own line (host_sim/constellation.h
    # builds 3 planes x 8 satellites; a period below ~5,060 s is an orbit inside the earth).
    "constellation_planes": (r"^    planes: 3$", "    planes: 4", "gps.constellation.planes"),
    "constellation_sats_per_plane": (r"^    sats_per_plane: 8$", "    sats_per_plane: 6",
                                     "gps.constellation.sats_per_plane"),
    "constellation_period": (r"^    period_s: 43200\b.*$", "    period_s: 3000",
                             "gps.constellation.period_s"),
    # A mission shorter than one trajectory step: the message names duration_s at its own
    # line (the jamming window, which would lie outside the mission, goes too).
    "duration_shorter_than_step": (r"^duration_s: 60\b.*$", "duration_s: 0.05", "duration_s"),
    # Flights the navigation filter would refuse at run time (igi/filter.h ranges), found
    # before the run: an INS step longer than max_dt_s (1 s) ...
    "rate_beyond_filter_step": (r"^  rate_hz: 10$", "  rate_hz: 0.5", "trajectory.rate_hz"),
    # ... and a flight east from 359.95 deg that crosses the filter's |longitude| <= 360 deg
    # (IGI_FILTER_MAX_ABS_ANGLE_RAD) ~16 s later, in the first maneuver (named at its line).
    "flight_beyond_filter_longitude": (r"^  lon_deg: -71.0\b.*$", "  lon_deg: 359.95",
                                       "maneuvers[0]"),
    # The baro reading's noise and the filter keys of design D and the tilt floor, each
    # refused at its own line (negative; a zero correlation distance; an unknown key).
    "baro_noise_negative": (r"^duration_s: 60\b.*$",
                            "measurements: {sigma_baro_ft: -1}\nduration_s: 60",
                            "measurements.sigma_baro_ft"),
    "filter_sigma_baro_negative": (r"^  linearization: legacy\b.*$", "  sigma_baro_ft: -2",
                                   "filter.sigma_baro_ft"),
    "filter_tilt_floor_negative": (r"^  linearization: legacy\b.*$",
                                   "  tilt_q_floor_rad2ps: -1e-12",
                                   "filter.tilt_q_floor_rad2ps"),
    "design_d_zero_correlation": (r"^  linearization: legacy\b.*$", "  design_d: {d_gz_ft: 0}",
                                  "filter.design_d.d_gz_ft"),
    "design_d_unknown_key": (r"^  linearization: legacy\b.*$", "  design_d: {d_gz: 5}",
                             "filter.design_d.d_gz"),
}

# Further edits of a variant (after the one whose line is checked, so that its line
# number stands): delete the lines matching these patterns.
EXTRA_DELETIONS = {
    "duration_shorter_than_step": [r"^jamming:$", r"^  - \{start_s: 40, end_s: 50\}$"],
}


class Failure(Exception):
    pass


def check(cond, what):
    if not cond:
        raise Failure(what)


def run(exe, args, expect_rc=None):
    p = subprocess.run([exe] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, timeout=120)
    if expect_rc is not None and p.returncode != expect_rc:
        raise Failure("igi-sim %s: exit status %d, expected %d\nstdout:\n%s\nstderr:\n%s"
                      % (" ".join(args), p.returncode, expect_rc, p.stdout, p.stderr))
    return p


def fresh(work, name):
    d = os.path.join(work, name)
    if os.path.exists(d):
        shutil.rmtree(d)
    os.makedirs(d)
    return d


def snapshot(d):
    """Every file under d with its bytes (to prove nothing changed)."""
    out = {}
    for root, dirs, files in os.walk(d):
        for f in files:
            p = os.path.join(root, f)
            with open(p, "rb") as fh:
                out[os.path.relpath(p, d)] = fh.read()
        for x in dirs:
            out[os.path.relpath(os.path.join(root, x), d) + "/"] = None
    return out


def make_variant(work, case):
    pattern, repl, field = MALFORMED[case]
    with open(BASE) as fh:
        lines = fh.read().split("\n")
    hits = [i for i, ln in enumerate(lines) if re.match(pattern, ln)]
    check(len(hits) == 1, "pattern %r matches %d lines of %s" % (pattern, len(hits), BASE))
    i = hits[0]
    new = lines[:i] + repl.split("\n") + lines[i + 1:]
    if repl == "":
        new = lines[:i] + lines[i + 1:]
    for pat in EXTRA_DELETIONS.get(case, []):
        gone = [k for k, ln in enumerate(new) if re.match(pat, ln)]
        check(len(gone) == 1 and gone[0] > i, "extra deletion %r: lines %s" % (pat, gone))
        del new[gone[0]]
    path = os.path.join(work, "bad_%s.yaml" % case)
    with open(path, "w") as fh:
        fh.write("\n".join(new))
    # The line the message must name: the edited one (1-based).  For a missing
    # field the parser names the enclosing mapping (the document, line 1).
    line = i + 1
    if case == "unknown_key":
        line = i + 2
    if case == "missing_field":
        line = None
    if case == "epoch_few_satellites":
        line = 1 + [k for k, ln in enumerate(new) if ln.startswith("  gps_epoch_s:")][0]
    if case == "flight_beyond_filter_longitude":
        # the maneuver being flown when the limit is crossed: the first one
        line = 1 + [k for k, ln in enumerate(new) if ln.startswith("  - {type: straight")][0]
    return path, line, field


# ------------------------------------------------------------------ cases

def case_unknown_option(exe, work):
    out = fresh(work, "out")
    p = run(exe, ["--scenario", BASE, "--out", out, "--frobnicate"], expect_rc=2)
    check("unknown option '--frobnicate'" in p.stderr, "no 'unknown option' message:\n" + p.stderr)
    check("usage: igi-sim" in p.stderr, "usage not printed on stderr:\n" + p.stderr)
    check(p.stdout == "", "stdout not empty: " + p.stdout)
    check(snapshot(out) == {}, "files written to --out: %s" % list(snapshot(out)))


def case_bad_option_values(exe, work):
    out = fresh(work, "out")
    bad = [["--design", "E"], ["--design", "D,A"], ["--design", "A,A"], ["--design", "A,"],
           ["--design", "a"], ["--design", "ABC"], ["--seed", "abc"], ["--seed", "-3"],
           ["--linearization", "exact"],
           ["--gate", "-1"], ["--gate", "nan"], ["--seed"]]
    for extra in bad:
        p = run(exe, ["--scenario", BASE, "--out", out] + extra, expect_rc=2)
        check("usage: igi-sim" in p.stderr, "%s: usage not printed" % extra)
    run(exe, ["--out", out], expect_rc=2)          # --scenario missing
    run(exe, ["--scenario", BASE], expect_rc=2)    # --out missing
    check(snapshot(out) == {}, "files written to --out: %s" % list(snapshot(out)))


def case_help(exe, work):
    p = run(exe, ["--help"], expect_rc=0)
    for opt in OPTIONS:
        check(opt in p.stdout, "--help does not document %s" % opt)
    for word in ["none", "all", "legacy", "best_estimate", "exit status"]:
        check(word in p.stdout, "--help does not mention %s" % word)


def malformed_case(case):
    def f(exe, work):
        path, line, field = make_variant(work, case)
        out = os.path.join(work, "out")
        if os.path.exists(out):
            shutil.rmtree(out)
        os.makedirs(out)
        # Pre-existing files must survive untouched.
        with open(os.path.join(out, "nav_none.csv"), "w") as fh:
            fh.write("old contents\n")
        with open(os.path.join(out, "keep.txt"), "w") as fh:
            fh.write("keep\n")
        before = snapshot(out)
        dump = os.path.join(out, "stream.txt")
        p = run(exe, ["--scenario", path, "--out", out, "--design", "all", "--quiet",
                      "--dump-inputs", dump], expect_rc=2)
        msg = p.stderr.strip()
        check(os.path.basename(path) in msg, "message does not name the file: " + msg)
        m = re.search(re.escape(path) + r":(\d+): field '([^']*)'", msg)
        check(m is not None, "message is not 'FILE:LINE: field ...': " + msg)
        if line is not None:
            # libyaml reports a syntax error where it detects it: the edited line
            # (an unclosed bracket) or the next one.
            ok = {line, line + 1} if case == "yaml_syntax" else {line}
            check(int(m.group(1)) in ok, "message names line %s, the edit is on line %d: %s"
                  % (m.group(1), line, msg))
        if field is not None:
            check(m.group(2) == field, "message names field '%s', expected '%s': %s"
                  % (m.group(2), field, msg))
        check(snapshot(out) == before, "--out changed: %s" % sorted(snapshot(out)))
        # A missing --out directory is not created either.
        out2 = os.path.join(work, "never_created")
        if os.path.exists(out2):
            shutil.rmtree(out2)
        run(exe, ["--scenario", path, "--out", out2, "--quiet"], expect_rc=2)
        check(not os.path.exists(out2), "--out directory created by a failed run")
    return f


def load_summary(out):
    with open(os.path.join(out, "summary.json")) as fh:
        return json.load(fh)


def case_design_none(exe, work):
    out = fresh(work, "out")
    p = run(exe, ["--scenario", BASE, "--out", out, "--design", "none", "--seed", "5"],
            expect_rc=0)
    check("igi-sim: t =" in p.stderr, "no progress on stderr without --quiet")
    files = sorted(os.listdir(out))
    check(files == ["nav_none.csv", "summary.json"], "files: %s" % files)
    s = load_summary(out)
    check(s["seed"] == 5, "seed in summary %r, expected 5 (the option overrides the file)"
          % s["seed"])
    for k in NONE_KEYS:
        check(k in s["none"], "summary.json none lacks %s" % k)
        check(isinstance(s["none"][k], (int, float)), "none.%s is not a number" % k)
    # dh(0) = e_po + e_hsf h + c_sp v^2 = 500 + 0.03*23335 + 1.54e-4*819^2 (Eq. 2-17; e_po
    # starts at +1 sigma = 500 ft in this file) = 1303.35 ft; tolerance 0.01 ft (printing).
    check(abs(s["none"]["dh0_ft"] - 1303.347194) < 0.01, "dh0_ft %r" % s["none"]["dh0_ft"])
    with open(os.path.join(out, "nav_none.csv")) as fh:
        rows = [ln for ln in fh if not ln.startswith("#")]
    header = rows[0].strip().split(",")
    for col in ["t_s", "lat_deg", "lon_deg", "alt_ft", "dlon_ft", "dlat_ft", "dlon_rad",
                "dlat_rad", "dh_ft", "dve_fps", "dvn_fps", "dvz_fps", "eps_e_arcsec",
                "eps_n_arcsec", "eps_z_arcsec", "baro_err_ft", "baro_epo_ft", "baro_temp_ft",
                "baro_sp_ft", "baro_lag_ft"]:
        check(col in header, "nav_none.csv lacks column %s" % col)
    # 60 s at 10 Hz: samples 0, 0.1, ..., 60 -> 601 rows after the header.
    check(len(rows) == 602, "nav_none.csv has %d data rows, expected 601" % (len(rows) - 1))
    p = run(exe, ["--scenario", BASE, "--out", fresh(work, "q"), "--design", "none",
                  "--quiet"], expect_rc=0)
    check(p.stderr == "", "--quiet still printed: " + p.stderr)


def case_design_all(exe, work):
    out = fresh(work, "out")
    dump = os.path.join(out, "sub", "stream.txt")
    truth = os.path.join(out, "truth.csv")
    run(exe, ["--scenario", BASE, "--out", out, "--design", "all", "--quiet",
              "--linearization", "best_estimate", "--dump-inputs", dump, "--dump-truth", truth],
        expect_rc=0)
    files = sorted(os.listdir(out))
    check(files == ["nav_none.csv", "run_A.csv", "run_B.csv", "run_C.csv", "run_D.csv", "sub",
                    "summary.json", "truth.csv"], "files: %s" % files)
    s = load_summary(out)
    check(s["linearization"] == "best_estimate", "linearization %r" % s["linearization"])
    check(s["designs"] == ["none", "A", "B", "C", "D"], "designs %r" % s["designs"])
    # D: 20 states, its accelerometer group, and one baro measurement a cycle (12)
    check(s["D"]["n_states"] == 20 and "accelerometer" in s["D"]["frac_within_1sigma"]
          and "accelerometer" not in s["A"]["frac_within_1sigma"], "D's states and groups")
    check(s["D"]["baro_accepted"] + s["D"]["baro_rejected"] == 12
          and "baro_accepted" not in s["A"], "D's baro counts %r" % s["D"])
    for d in "ABCD":
        check(d in s, "summary.json lacks design %s" % d)
        for k in DESIGN_KEYS:
            check(k in s[d], "summary.json %s lacks %s" % (d, k))
        for g in GROUPS:
            check(g in s[d]["frac_within_1sigma"], "%s frac_within_1sigma lacks %s" % (d, g))
        if HELD_KEY[d]:
            check(isinstance(s[d][HELD_KEY[d]], float), "%s.%s missing" % (d, HELD_KEY[d]))
        with open(os.path.join(out, "run_%s.csv" % d)) as fh:
            rows = [ln for ln in fh if not ln.startswith("#")]
        # 12 cycles (5, 10, ..., 60 s), each before and after the update.
        check(len(rows) == 1 + 24, "run_%s.csv has %d rows" % (d, len(rows) - 1))
    with open(dump) as fh:
        recs = [ln.split()[0] for ln in fh if ln.strip() and not ln.startswith("#")]
    check(recs[0] == "stream" and recs[1] == "init", "stream starts %s" % recs[:2])
    check(recs.count("ins") == 600 and recs.count("tu") == 12,
          "stream has %d ins, %d tu" % (recs.count("ins"), recs.count("tu")))
    # 12 cycles, 2 of them jammed (40, 45 s: window [40, 50)): 10 x 4 of each.
    check(recs.count("pr") == 40 and recs.count("prr") == 40,
          "stream has %d pr, %d prr" % (recs.count("pr"), recs.count("prr")))
    # D takes the baro measurement: one a cycle, after the GPS ones, jammed or not
    check(recs.count("baro") == 12, "stream has %d baro" % recs.count("baro"))
    check(all(recs[i + 1] in ("ins", "tu") for i, r in enumerate(recs[:-1]) if r == "baro")
          and recs[recs.index("baro") - 1] == "prr", "baro is not the cycle's last record")
    with open(truth) as fh:
        rows = [ln for ln in fh if not ln.startswith("#")]
    check(len(rows[0].split(",")) == 55, "truth header has %d columns" % len(rows[0].split(",")))
    check(len(rows) == 602, "truth history has %d rows" % (len(rows) - 1))
    # D's c_sp (ft/(ft/s)^2 = s^2/ft): its truth is the truth's c_sp (a constant), its
    # sigma starts at sigma0_csp (1.54e-4, Table 2-5) and only the measurements shrink it
    hdr = rows[0].strip().split(",")
    csp_true = float(rows[1].split(",")[hdr.index("c_sp")])
    with open(os.path.join(out, "run_D.csv")) as fh:
        dr = [ln.strip().split(",") for ln in fh if not ln.startswith("#")]
    cols = {c: i for i, c in enumerate(dr[0])}
    for k in ("true", "est", "err", "sig"):
        check("%s_c_sp_s2_ft" % k in cols, "run_D.csv lacks %s_c_sp_s2_ft" % k)
    check(cols["true_c_sp_s2_ft"] < cols["true_ab_x_ug"], "c_sp before ab_x")
    tv = [float(r[cols["true_c_sp_s2_ft"]]) for r in dr[1:]]
    sg = [float(r[cols["sig_c_sp_s2_ft"]]) for r in dr[1:]]
    check(all(v == csp_true for v in tv), "D's true c_sp %r, the truth's %r" % (tv[:2], csp_true))
    check(0.0 < min(sg) and max(sg) <= 1.54e-4 * (1.0 + 1e-6)
          and all(q <= p * (1.0 + 1e-6) for p, q in zip(sg, sg[1:], strict=False)),
          "D's c_sp sigma %r" % sg[:3])


def case_design_lists(exe, work):
    """--design report flies A, B, C (no baro record, no run_D.csv); a comma list flies its
    designs, each as it flies in --design all (same truth, same baro draws: run_D.csv of
    A,D equals D's of all); D alone writes the design record D."""
    outs = {}
    for d in ["report", "A,D", "D", "all"]:
        outs[d] = fresh(work, d.replace(",", "_"))
        run(exe, ["--scenario", BASE, "--out", outs[d], "--design", d, "--quiet", "--seed", "3",
                  "--dump-inputs", os.path.join(outs[d], "in.txt")], expect_rc=0)
    want = {"report": ["run_A.csv", "run_B.csv", "run_C.csv"], "A,D": ["run_A.csv", "run_D.csv"],
            "D": ["run_D.csv"]}
    for d, runs in want.items():
        files = sorted(f for f in os.listdir(outs[d]) if f.startswith("run_"))
        check(files == runs, "--design %s wrote %s" % (d, files))
        for f in runs:
            check(filecmp.cmp(os.path.join(outs[d], f), os.path.join(outs["all"], f),
                              shallow=False), "%s of --design %s differs from all's" % (f, d))
    with open(os.path.join(outs["report"], "in.txt")) as fh:
        text = fh.read()
    check("\nbaro " not in text, "a report-only stream has baro records")
    with open(os.path.join(outs["D"], "in.txt")) as fh:
        text = fh.read()
    check("\ndesign D linearization legacy\n" in text and text.count("\nbaro ") == 12,
          "--design D stream: design record or baro records missing")
    check(load_summary(outs["A,D"])["designs"] == ["none", "A", "D"], "A,D summary designs")


def case_filter_keys_checked_by_the_filter(exe, work):
    """A filter key the reader accepts (>= 0) but the filter's configuration check refuses
    (beyond its bound) is reported at the key, FILE:LINE: KEY = VALUE: REASON (filter field
    FIELD), exit 2, nothing written; the keys the filter takes fly (D's constants too)."""
    out = fresh(work, "out")
    for key, field in (("filter.sigma_baro_ft", "sigma_baro_ft"),
                       ("filter.tilt_q_floor_rad2ps", "tilt_q_floor_rad2ps"),
                       ("filter.design_d.sigma_gz_fps2", "sigma_gz_fps2"),
                       ("filter.design_d.d_gz_ft", "d_gz_ft"),
                       ("filter.design_d.sigma0_csp", "sigma0_csp"),
                       ("filter.design_d.d_gh_ft", "d_gh_ft")):
        p = run(exe, ["--scenario", BASE, "--out", out, "--design", "D", "--quiet",
                      "--set", key + "=1e30"], expect_rc=2)
        m = re.search(re.escape(BASE) + r":(\d+): " + re.escape(key) + r" = 1e\+30: .*"
                      r"\(filter field " + field + r"\)", p.stderr)
        check(m is not None, "%s=1e30: %s" % (key, p.stderr))
        check(snapshot(out) == {}, "files written: %s" % list(snapshot(out)))
    sets = ["filter.sigma_baro_ft=12", "filter.tilt_q_floor_rad2ps=4.65e-12",
            "filter.design_d.sigma0_abh_fps2=5e-3", "filter.design_d.n_abh_fps2sq_ps=3e-11",
            "filter.design_d.sigma_mis_v_rad=1.5e-4", "filter.design_d.sigma_mis_h_rad=9e-4",
            "filter.design_d.sigma_gz_fps2=1.1e-3", "filter.design_d.d_gz_ft=364560",
            "filter.design_d.sigma0_csp=2e-4", "filter.design_d.sigma_ge_fps2=8.4e-4",
            "filter.design_d.sigma_gn_fps2=5.5e-4", "filter.design_d.d_gh_ft=60761",
            "measurements.sigma_baro_ft=0"]
    args = []
    for s_ in sets:
        args += ["--set", s_]
    run(exe, ["--scenario", BASE, "--out", out, "--design", "all", "--quiet"] + args,
        expect_rc=0)
    p = run(exe, ["--scenario", BASE, "--dump-scenario-json", "-"] + args, expect_rc=0)
    js = json.loads(p.stdout)
    check(js["filter"]["config"]["design_d.d_gz_ft"] == 364560
          and js["filter"]["config"]["design_d.d_gh_ft"] == 60761
          and js["filter"]["config"]["design_d.sigma0_csp"] == 2e-4
          and js["filter"]["config"]["tilt_q_floor_rad2ps"] == 4.65e-12
          and js["measurements"]["sigma_baro_ft"] == 0, "config %r" % js["filter"]["config"])


def run_to(exe, work, name, seed):
    out = fresh(work, name)
    run(exe, ["--scenario", BASE, "--out", out, "--design", "all", "--quiet", "--seed",
              str(seed), "--dump-inputs", os.path.join(out, "stream.txt"),
              "--dump-truth", os.path.join(out, "truth.csv")], expect_rc=0)
    return out


def case_same_seed_identical(exe, work):
    a = run_to(exe, work, "a", 42)
    b = run_to(exe, work, "b", 42)
    names = sorted(os.listdir(a))
    check(names == sorted(os.listdir(b)), "different file sets")
    for n in names:
        check(filecmp.cmp(os.path.join(a, n), os.path.join(b, n), shallow=False),
              "%s differs between two runs with seed 42" % n)


def case_different_seeds_differ(exe, work):
    a = run_to(exe, work, "a", 42)
    b = run_to(exe, work, "b", 43)
    for n in ["nav_none.csv", "run_A.csv", "run_B.csv", "run_C.csv", "stream.txt",
              "truth.csv"]:
        check(not filecmp.cmp(os.path.join(a, n), os.path.join(b, n), shallow=False),
              "%s is identical for seeds 42 and 43" % n)


def case_overwrites_on_success(exe, work):
    """A successful run replaces old outputs and leaves no temporary behind."""
    out = fresh(work, "out")
    with open(os.path.join(out, "nav_none.csv"), "w") as fh:
        fh.write("old contents\n")
    with open(os.path.join(out, "keep.txt"), "w") as fh:
        fh.write("keep\n")
    run(exe, ["--scenario", BASE, "--out", out, "--design", "B", "--quiet"], expect_rc=0)
    check(sorted(os.listdir(out)) == ["keep.txt", "nav_none.csv", "run_B.csv", "summary.json"],
          "files: %s" % sorted(os.listdir(out)))
    with open(os.path.join(out, "nav_none.csv")) as fh:
        check(fh.readline().startswith("# igi-sim"), "nav_none.csv not replaced")


def case_designs_share_truth(exe, work):
    """--design all flies A, B, C on the truth realization each would get alone."""
    outs = {}
    for d in ["A", "C", "all", "none"]:
        outs[d] = fresh(work, d)
        run(exe, ["--scenario", BASE, "--out", outs[d], "--design", d, "--quiet", "--seed", "7"],
            expect_rc=0)
    for d in ["A", "C", "none"]:
        check(filecmp.cmp(os.path.join(outs[d], "nav_none.csv"),
                          os.path.join(outs["all"], "nav_none.csv"), shallow=False),
              "nav_none.csv of --design %s differs from --design all" % d)
    for d in ["A", "C"]:
        check(filecmp.cmp(os.path.join(outs[d], "run_%s.csv" % d),
                          os.path.join(outs["all"], "run_%s.csv" % d), shallow=False),
              "run_%s.csv alone differs from --design all" % d)


def no_leftovers(d):
    """igi-sim's temporaries (.NAME.igi-sim-tmp) or journals (.igi-sim-commit...) under d."""
    left = []
    for root, dirs, files in os.walk(d):
        left += [os.path.join(root, f) for f in files + dirs
                 if f.endswith(".igi-sim-tmp") or f.startswith(".igi-sim-commit")]
    return left


def case_seed_is_decimal_only(exe, work):
    """--seed is a decimal unsigned 64-bit integer: 010 is ten (not octal 8); hex, signs,
    blanks, trailing junk and values beyond 2^64 - 1 are usage errors, nothing written."""
    out = fresh(work, "out")
    run(exe, ["--scenario", BASE, "--out", out, "--design", "none", "--quiet", "--seed", "010"],
        expect_rc=0)
    check(load_summary(out)["seed"] == 10, "--seed 010 read as %r, expected 10 (decimal)"
          % load_summary(out)["seed"])
    out = fresh(work, "max")
    run(exe, ["--scenario", BASE, "--out", out, "--design", "none", "--quiet",
              "--seed=18446744073709551615"], expect_rc=0)
    check(load_summary(out)["seed"] == 2 ** 64 - 1, "seed 2^64-1 read as %r"
          % load_summary(out)["seed"])
    out = fresh(work, "bad")
    for bad in ["0x10", "12abc", "1e3", "-1", "-0", "+7", " 7", "7 ", "", "18446744073709551616",
                "99999999999999999999"]:
        p = run(exe, ["--scenario", BASE, "--out", out, "--quiet", "--seed=" + bad], expect_rc=2)
        check("--seed needs a decimal" in p.stderr and "usage: igi-sim" in p.stderr,
              "--seed=%r: no usage error:\n%s" % (bad, p.stderr))
    check(snapshot(out) == {}, "files written to --out: %s" % list(snapshot(out)))


def case_output_in_the_way_refused_before_flying(exe, work):
    """An output whose final name is an existing directory (summary.json here, or a
    --dump-inputs naming a directory) is refused before the mission is flown (exit 2, no
    progress line), and --out is exactly as it was: no temporary, no created directory."""
    out = fresh(work, "out")
    with open(os.path.join(out, "nav_none.csv"), "w") as fh:
        fh.write("old nav\n")
    with open(os.path.join(out, "keep.txt"), "w") as fh:
        fh.write("keep\n")
    os.makedirs(os.path.join(out, "summary.json"))
    with open(os.path.join(out, "summary.json", "inside.txt"), "w") as fh:
        fh.write("a directory in the way\n")
    before = snapshot(out)
    dump = os.path.join(out, "new_sub", "stream.txt")
    p = run(exe, ["--scenario", BASE, "--out", out, "--design", "A",
                  "--dump-inputs", dump], expect_rc=2)
    check("summary.json" in p.stderr and "is a directory" in p.stderr,
          "message does not name summary.json as a directory: " + p.stderr)
    check("igi-sim: t =" not in p.stderr, "the mission was flown before the refusal")
    check(snapshot(out) == before, "--out changed by a refused run: %s"
          % sorted(set(snapshot(out)) ^ set(before)))
    check(no_leftovers(out) == [], "left behind: %s" % no_leftovers(out))
    # --dump-inputs naming an existing directory: the same, before flying.
    shutil.rmtree(os.path.join(out, "summary.json"))
    before = snapshot(out)
    p = run(exe, ["--scenario", BASE, "--out", out, "--design", "A",
                  "--dump-inputs", work], expect_rc=2)
    check("--dump-inputs" in p.stderr and "is a directory" in p.stderr,
          "no message naming --dump-inputs as a directory: " + p.stderr)
    check("igi-sim: t =" not in p.stderr, "the mission was flown before the refusal")
    check(snapshot(out) == before, "--out changed: %s" % sorted(set(snapshot(out)) ^ set(before)))
    check(no_leftovers(work) == [], "left behind: %s" % no_leftovers(work))
    # The same set of outputs commits when nothing is in the way.
    run(exe, ["--scenario", BASE, "--out", out, "--design", "A", "--quiet",
              "--dump-inputs", dump], expect_rc=0)
    check(sorted(os.listdir(out)) == ["keep.txt", "nav_none.csv", "new_sub", "run_A.csv",
                                      "summary.json"], "files: %s" % sorted(os.listdir(out)))
    with open(os.path.join(out, "nav_none.csv")) as fh:
        check(fh.readline().startswith("# igi-sim"), "nav_none.csv not replaced")
    check(no_leftovers(out) == [], "left behind: %s" % no_leftovers(out))


# The visible outputs of the crash test: --out DIR's files (one commit, all or nothing),
# with the input dump in DIR too; the truth dump in DIR/sub is another directory, replaced
# by a rename of its own after them (CRASH_OWN).
CRASH_FINALS = ["nav_none.csv", "run_A.csv", "run_B.csv", "run_C.csv", "summary.json",
                "stream.txt"]
CRASH_OWN = os.path.join("sub", "truth.csv")


def finals_of(out, names=None):
    """The bytes of each final output name under out (None when absent)."""
    got = {}
    for n in names or CRASH_FINALS:
        p = os.path.join(out, n)
        got[n] = open(p, "rb").read() if os.path.isfile(p) else None
    return got


def copy_tree(src, dst):
    if os.path.exists(dst):
        shutil.rmtree(dst)
    shutil.copytree(src, dst, symlinks=True)


def dead_pid():
    """The PID of a process that has ended (a child waited for)."""
    p = subprocess.Popen([sys.executable, "-c", "pass"])
    p.wait()
    return p.pid


def case_crash_at_every_commit_step(exe, work):
    """igi-sim killed (SIGKILL, test hook IGI_SIM_TEST_CRASH_AT=k) at every step k of its
    commit, over a --out that holds the outputs of an earlier run (seed 1) and a foreign file:
    the final names are all-old or all-new right after the kill, or are made all-new by the
    next igi-sim run on the directory (here one that then fails on its scenario, so that
    what it leaves is the recovery alone); that run leaves no temporary, backup or journal;
    a full run after it gives the new outputs byte for byte.  The kill points are counted
    until a run passes the last one and exits 0 (at most 100)."""
    bad = os.path.join(work, "bad.yaml")
    with open(BASE) as fh:
        text = fh.read()
    check("  elevation_mask_deg: 5" in text, "base scenario changed")
    with open(bad, "w") as fh:
        fh.write(text.replace("  elevation_mask_deg: 5", "  elevation_mask_deg: 70"))

    def fly(out, seed, env=None, expect_rc=None):
        e = dict(os.environ)
        e.pop("IGI_SIM_TEST_CRASH_AT", None)
        e.update(env or {})
        p = subprocess.run([exe, "--scenario", BASE, "--out", out, "--design", "all", "--quiet",
                            "--seed", str(seed), "--dump-inputs",
                            os.path.join(out, "stream.txt"), "--dump-truth",
                            os.path.join(out, CRASH_OWN)],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=120, env=e)
        if expect_rc is not None:
            check(p.returncode == expect_rc, "exit %d, expected %d (%s):\n%s"
                  % (p.returncode, expect_rc, env, p.stderr))
        return p

    old_dir = fresh(work, "old")
    fly(old_dir, 1, expect_rc=0)
    with open(os.path.join(old_dir, "keep.txt"), "w") as fh:
        fh.write("not igi-sim's\n")
    new_dir = fresh(work, "new")
    fly(new_dir, 2, expect_rc=0)
    old, new = finals_of(old_dir), finals_of(new_dir)
    old_own, new_own = finals_of(old_dir, [CRASH_OWN]), finals_of(new_dir, [CRASH_OWN])
    check(all(old[n] is not None and old[n] != new[n] for n in CRASH_FINALS),
          "seeds 1 and 2 must give different outputs")
    out = os.path.join(work, "out")
    kills = 0
    for k in range(1, 101):
        copy_tree(old_dir, out)
        p = fly(out, 2, env={"IGI_SIM_TEST_CRASH_AT": str(k)})
        if p.returncode == 0:
            break
        check(p.returncode == -9, "crash step %d: exit %d, not SIGKILL:\n%s"
              % (k, p.returncode, p.stderr))
        kills += 1
        seen = finals_of(out)
        own = finals_of(out, [CRASH_OWN])
        journal = [f for f in os.listdir(out) if f == ".igi-sim-commit"]
        check(seen in (old, new) or journal != [],
              "crash step %d: old and new outputs mixed and no journal to finish the commit"
              % k)
        check(own == old_own or (own == new_own and seen == new),
              "crash step %d: %s is new before the other outputs" % (k, CRASH_OWN))
        # The next run on the directories: recovery, then the scenario refusal (exit 2).
        p = subprocess.run([exe, "--scenario", bad, "--out", out, "--quiet", "--dump-truth",
                            os.path.join(out, CRASH_OWN)],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=120)
        check(p.returncode == 2, "crash step %d: the next run exited %d:\n%s"
              % (k, p.returncode, p.stderr))
        after = finals_of(out)
        check(after in (old, new), "crash step %d: after the next run, outputs are mixed: %s"
              % (k, [n for n in CRASH_FINALS if after[n] not in (old[n], new[n])]))
        if journal:
            check(after == new, "crash step %d: a journal was left but the commit was "
                  "not finished" % k)
        check(finals_of(out, [CRASH_OWN]) == own, "crash step %d: %s changed by the recovery"
              % (k, CRASH_OWN))
        left = no_leftovers(out) + [f for f in os.listdir(out) if f.startswith(".igi-sim")]
        check(left == [], "crash step %d: the next run left %s" % (k, left))
        check(open(os.path.join(out, "keep.txt")).read() == "not igi-sim's\n",
              "crash step %d: a foreign file changed" % k)
        fly(out, 2, expect_rc=0)
        check(finals_of(out) == new and finals_of(out, [CRASH_OWN]) == new_own,
              "crash step %d: the run after recovery is not the new result" % k)
        check(no_leftovers(out) == [], "crash step %d: left %s" % (k, no_leftovers(out)))
    else:
        raise Failure("IGI_SIM_TEST_CRASH_AT up to 100 never let the run finish")
    check(kills >= 2 * len(CRASH_FINALS), "only %d kill points in the commit of %d files "
          "(the hook IGI_SIM_TEST_CRASH_AT must stop the run)" % (kills, len(CRASH_FINALS)))
    check(finals_of(out) == new, "the run past the last kill point did not commit")
    print("%d kill points" % kills)


def case_stale_debris_removed(exe, work):
    """igi-sim's own temporaries left by a run that died (.NAME.igi-sim-tmp,
    .igi-sim-commit.tmp) in --out and in a dump's directory are removed by the next run;
    files that only look like debris -- a user's .bashrc.bak-2024 and .notes.tmp-20240101
    next to a dump, .NAME.tmp-PID of any PID -- and foreign files stay."""
    out = fresh(work, "out")
    home = fresh(work, "home")
    dead = dead_pid()
    stale = [os.path.join(out, ".nav_none.csv.igi-sim-tmp"),
             os.path.join(out, ".igi-sim-commit.tmp"),
             os.path.join(home, ".truth.csv.igi-sim-tmp"),
             os.path.join(home, ".other.csv.igi-sim-tmp")]
    kept = [os.path.join(home, ".bashrc.bak-2024"), os.path.join(home, ".notes.tmp-20240101"),
            os.path.join(out, ".nav_none.csv.tmp-%d" % dead),
            os.path.join(out, ".summary.json.bak-%d" % dead),
            os.path.join(out, "notes.tmp-%d" % dead), os.path.join(out, "keep.txt")]
    for f in stale + kept:
        with open(f, "w") as fh:
            fh.write("x\n")
    run(exe, ["--scenario", BASE, "--out", out, "--design", "none", "--quiet",
              "--dump-truth", os.path.join(home, "truth.csv")], expect_rc=0)
    check([f for f in kept if not os.path.exists(f)] == [],
          "removed what was not igi-sim's debris: %s"
          % [f for f in kept if not os.path.exists(f)])
    check([f for f in stale if os.path.exists(f)] == [],
          "stale debris not removed: %s" % [f for f in stale if os.path.exists(f)])


def case_unfinishable_journal_stops_the_run(exe, work):
    """A commit journal left in --out that is not a complete journal (no "end" line) is
    not guessed at: the next run exits 1 naming it before reading the scenario, and leaves
    it, the temporary it names and the outputs as they were."""
    out = fresh(work, "out")
    tmp = os.path.join(out, ".nav_none.csv.igi-sim-tmp")
    with open(tmp, "w") as fh:
        fh.write("new\n")
    with open(os.path.join(out, "nav_none.csv"), "w") as fh:
        fh.write("old\n")
    journal = os.path.join(out, ".igi-sim-commit")
    with open(journal, "w") as fh:
        fh.write("igi-sim commit journal 2\nR 12 nav_none.csv\n")
    before = snapshot(out)
    p = run(exe, ["--scenario", os.path.join(work, "no_such.yaml"), "--out", out, "--quiet"],
            expect_rc=1)
    check(journal in p.stderr and "not a complete igi-sim commit journal" in p.stderr,
          "no message naming the journal:\n" + p.stderr)
    check(snapshot(out) == before, "--out changed: %s" % sorted(set(snapshot(out)) ^ set(before)))


def case_output_is_an_input(exe, work):
    """An output that is the scenario file itself -- --dump-inputs or --dump-truth naming it,
    the scenario stored as DIR/summary.json, an output that is a symbolic or hard link to
    it -- is a usage error (exit 2) found before flying; the scenario is unchanged."""
    scn = os.path.join(work, "scn.yaml")
    shutil.copyfile(BASE, scn)
    original = open(BASE, "rb").read()
    out = fresh(work, "out")
    os.symlink(scn, os.path.join(work, "link.yaml"))
    os.link(scn, os.path.join(work, "hard.yaml"))
    cases = [(scn, ["--out", out, "--dump-inputs", scn]),
             (scn, ["--out", out, "--dump-truth", os.path.join(work, ".", "scn.yaml")]),
             (scn, ["--out", out, "--dump-truth", os.path.join(work, "link.yaml")]),
             (scn, ["--out", out, "--dump-inputs", os.path.join(work, "hard.yaml")]),
             (os.path.join(work, "link.yaml"), ["--out", out, "--dump-inputs", scn])]
    in_out = fresh(work, "in_out")
    shutil.copyfile(BASE, os.path.join(in_out, "summary.json"))
    cases.append((os.path.join(in_out, "summary.json"), ["--out", in_out]))
    os.symlink(scn, os.path.join(out, "nav_none.csv"))
    cases.append((scn, ["--out", out]))
    for scenario, extra in cases:
        p = run(exe, ["--scenario", scenario, "--design", "all"] + extra, expect_rc=2)
        check("is the scenario file" in p.stderr and "usage: igi-sim" in p.stderr,
              "%s %s: no usage error naming the input:\n%s" % (scenario, extra, p.stderr))
        check("igi-sim: t =" not in p.stderr, "%s: flown before the refusal" % extra)
        for f in [scn, os.path.join(in_out, "summary.json")]:
            check(open(f, "rb").read() == original, "%s: input %s changed" % (extra, f))
        check(no_leftovers(work) == [], "left behind: %s" % no_leftovers(work))
    check(sorted(os.listdir(in_out)) == ["summary.json"], "in_out: %s" % os.listdir(in_out))


def case_deep_new_out_directories(exe, work):
    """A refused run whose --out has 40 new directory levels removes every one of them;
    a successful run creates them all."""
    top = os.path.join(work, "d0")
    deep = os.path.join(top, *["d%d" % i for i in range(1, 40)])
    run(exe, ["--scenario", BASE, "--out", deep, "--quiet", "--dump-inputs",
              os.path.join(deep, "summary.json")], expect_rc=2)
    check(not os.path.exists(top), "a refused run left new directories: %s"
          % [r for r, _, _ in os.walk(top)][-1:])
    run(exe, ["--scenario", BASE, "--out", deep, "--quiet", "--design", "none"], expect_rc=0)
    check(sorted(os.listdir(deep)) == ["nav_none.csv", "summary.json"],
          "files: %s" % os.listdir(deep))


def case_command_line_as_strict_as_the_file(exe, work):
    """--gate takes the scenario file's number syntax (decimal only: no hex, inf, nan,
    blanks, trailing junk; no out-of-range or subnormal value) within its documented range
    (0 / off, or a normal float: FLT_MIN to FLT_MAX); every option given twice is refused naming
    it; a dump path ending in '/' is refused (exit 2) before anything is written."""
    out = fresh(work, "out")
    for bad in ["0x10", "1e-300", "5e-324", "1e-310", "1e400", "inf", "-inf", "nan", "infinity",
                " 3", "3 ", "3x", ".", "", "+", "1e", "-1", "-0.5", "3e38x", "1e39", "0x1p3",
                "1.17e-38", "3.41e38"]:
        p = run(exe, ["--scenario", BASE, "--out", out, "--quiet", "--gate=" + bad], expect_rc=2)
        check("--gate" in p.stderr and "usage: igi-sim" in p.stderr,
              "--gate=%r: no usage error naming --gate:\n%s" % (bad, p.stderr))
    # FLT_MIN = 1.17549435e-38, FLT_MAX = 3.40282347e38: the bounds just inside are taken.
    for good, want in [("3", 3.0), ("3.5e0", 3.5), ("0", 0.0), ("off", 0.0),
                       ("1.1755e-38", 1.1755e-38), ("3.4028e38", 3.4028e38)]:
        o = fresh(work, "g")
        run(exe, ["--scenario", BASE, "--out", o, "--quiet", "--design", "none",
                  "--gate", good], expect_rc=0)
        check(load_summary(o)["gate_sigma"] == want, "--gate %s read as %r"
              % (good, load_summary(o)["gate_sigma"]))
    repeats = [["--seed", "1", "--seed", "2"], ["--out", out], ["--scenario", BASE],
               ["--design", "A", "--design", "B"], ["--gate", "3", "--gate=4"],
               ["--linearization", "legacy", "--linearization", "legacy"],
               ["--dump-inputs", os.path.join(work, "a"), "--dump-inputs",
                os.path.join(work, "b")],
               ["--dump-truth", os.path.join(work, "a"), "--dump-truth", os.path.join(work, "b")],
               ["--quiet"]]
    for extra in repeats:
        p = run(exe, ["--scenario", BASE, "--out", out, "--quiet"] + extra, expect_rc=2)
        check("%s given twice" % extra[0] in p.stderr and "usage: igi-sim" in p.stderr,
              "%s: no usage error naming the repeated option:\n%s" % (extra, p.stderr))
    for opt in ["--dump-inputs", "--dump-truth"]:
        target = os.path.join(work, "newdir") + "/"
        p = run(exe, ["--scenario", BASE, "--out", out, opt, target], expect_rc=2)
        check(opt in p.stderr and "ends in '/'" in p.stderr and "usage: igi-sim" in p.stderr,
              "%s %s: no usage error:\n%s" % (opt, target, p.stderr))
        check("igi-sim: t =" not in p.stderr, "%s: flown before the refusal" % opt)
        check(not os.path.exists(target), "%s: %s created" % (opt, target))
    # --out naming a file, or under one: refused before flying.
    afile = os.path.join(work, "afile")
    with open(afile, "w") as fh:
        fh.write("x\n")
    for o in [afile, os.path.join(afile, "sub")]:
        p = run(exe, ["--scenario", BASE, "--out", o], expect_rc=2)
        check("--out" in p.stderr and "igi-sim: t =" not in p.stderr,
              "--out %s: no usage error before flying:\n%s" % (o, p.stderr))
    check(snapshot(out) == {}, "files written to --out: %s" % list(snapshot(out)))
    check(no_leftovers(work) == [], "left behind: %s" % no_leftovers(work))


def case_duplicate_output_paths(exe, work):
    """Two outputs naming one file are a usage error (exit 2) found before the run: nothing
    written, a missing --out not created.  Spellings of the same file collide too."""
    out = fresh(work, "out")
    with open(os.path.join(out, "nav_none.csv"), "w") as fh:
        fh.write("old contents\n")
    before = snapshot(out)
    other = os.path.join(work, "elsewhere.txt")
    cases = [["--dump-inputs", os.path.join(out, "summary.json")],
             ["--dump-truth", out + "//nav_none.csv"],
             ["--dump-inputs", os.path.join(out, ".", "run_B.csv")],
             ["--dump-inputs", other, "--dump-truth", other]]
    for extra in cases:
        p = run(exe, ["--scenario", BASE, "--out", out, "--design", "all", "--quiet"] + extra,
                expect_rc=2)
        check("is the same file as" in p.stderr and "usage: igi-sim" in p.stderr,
              "%s: no usage error naming the collision:\n%s" % (extra, p.stderr))
        check(snapshot(out) == before, "%s: --out changed: %s" % (extra, sorted(snapshot(out))))
        check(not os.path.exists(other), "%s: %s written" % (extra, other))
        check(no_leftovers(out) == [] and no_leftovers(work) == [],
              "left behind: %s" % (no_leftovers(out) + no_leftovers(work)))
    missing = os.path.join(work, "never_created")
    run(exe, ["--scenario", BASE, "--out", missing, "--quiet", "--dump-inputs",
              os.path.join(missing, "summary.json")], expect_rc=2)
    check(not os.path.exists(missing), "--out directory created by a refused run")


def padded_path(path, length):
    """The same file as path, spelled with exactly length characters: "./" components
    before its name, and one doubled "/" ("a//b" is "a/b") for an odd difference."""
    d, name = os.path.split(path)
    extra = length - len(d) - 1 - len(name)
    check(extra >= 0, "path %s longer than %d already" % (path, length))
    pad = ("/" if extra % 2 == 1 else "") + "./" * (extra // 2)
    p = d + "/" + pad + name
    check(len(p) == length and os.path.samefile(p, path), "padding failed: %d" % len(p))
    return p


def case_scenario_path_too_long(exe, work):
    """A scenario path of SIM_PATH_MAX (512) characters or more is refused (exit 2, a clear
    message, nothing written) instead of silently truncated; 511 characters still work."""
    out = fresh(work, "out")
    long_path = padded_path(BASE, 512)
    p = run(exe, ["--scenario", long_path, "--out", out, "--quiet"], expect_rc=2)
    check("scenario file path too long (512 characters, at most 511)" in p.stderr,
          "no 'too long' message:\n" + p.stderr)
    check(snapshot(out) == {}, "files written to --out: %s" % list(snapshot(out)))
    ok_path = padded_path(BASE, 511)
    run(exe, ["--scenario", ok_path, "--out", out, "--design", "none", "--quiet"], expect_rc=0)
    check(load_summary(out)["scenario"] == ok_path, "summary.json names the scenario %r"
          % load_summary(out)["scenario"][:80])


def case_hostile_journal_refused(exe, work):
    """A journal igi-sim did not write is not followed: one of the former design's name
    (.igi-sim-commit-999999) naming a missing primary copy and a victim file elsewhere, and
    one naming ../victim.txt, each stop the run (exit 1, the journal named) with the victim,
    the journal and the directory as they were."""
    shared = fresh(work, "shared")
    victim = os.path.join(work, "victim.txt")
    with open(victim, "w") as fh:
        fh.write("precious\n")
    cases = [(".igi-sim-commit-999999",
              "igi-sim commit journal 1\nJ 28 /nonexistent/.igi-sim-commit\nR %d %s %d %s\nend\n"
              % (len(victim), victim, len(victim), victim), "unknown igi-sim commit journal"),
             (".igi-sim-commit", "igi-sim commit journal 2\nR 13 ../victim.txt\nend\n",
              "not a complete igi-sim commit journal")]
    for name, text, why in cases:
        for f in os.listdir(shared):
            os.remove(os.path.join(shared, f))
        with open(os.path.join(shared, name), "w") as fh:
            fh.write(text)
        before = snapshot(shared)
        p = run(exe, ["--scenario", BASE, "--out", os.path.join(work, "out"), "--quiet",
                      "--design", "none", "--dump-truth", os.path.join(shared, "truth.csv")],
                expect_rc=1)
        check(name in p.stderr and why in p.stderr, "%s: no message naming it:\n%s"
              % (name, p.stderr))
        check(open(victim).read() == "precious\n", "%s: the victim file changed" % name)
        check(snapshot(shared) == before, "%s: the directory changed" % name)


def case_locked_directory_refused(exe, work):
    """While another igi-sim holds an output directory (its lock: flock on the directory),
    a run writing there -- as --out or a dump's directory -- is refused before flying
    (exit 2, a clear message) and changes nothing; once released, it runs."""
    import fcntl
    out = fresh(work, "out")
    other = fresh(work, "other")
    with open(os.path.join(out, "nav_none.csv"), "w") as fh:
        fh.write("old\n")
    for held, args in [(out, []), (other, ["--dump-inputs", os.path.join(other, "s.txt")])]:
        fd = os.open(held, os.O_RDONLY)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            before = snapshot(out), snapshot(other)
            p = run(exe, ["--scenario", BASE, "--out", out, "--design", "none"] + args,
                    expect_rc=2)
            check("another igi-sim run is writing in" in p.stderr and held in p.stderr,
                  "%s: no message naming the locked directory:\n%s" % (held, p.stderr))
            check("igi-sim: t =" not in p.stderr, "%s: flown before the refusal" % held)
            check((snapshot(out), snapshot(other)) == before, "%s: outputs changed" % held)
        finally:
            os.close(fd)
        run(exe, ["--scenario", BASE, "--out", out, "--design", "none", "--quiet"] + args,
            expect_rc=0)


def case_option_value_starting_with_dashes(exe, work):
    """A separate value starting with '--' is the next option, not a value: '--out --quiet'
    is a usage error naming both (no directory '--quiet' made); --out=DIR takes any value."""
    out = fresh(work, "out")
    for opt in ["--out", "--scenario", "--dump-inputs", "--dump-truth", "--seed", "--gate",
                "--design", "--linearization"]:
        args = ["--scenario", BASE, "--out", out]
        args = [a for a in args if a not in (opt,)] if opt in ("--out", "--scenario") else args
        if opt == "--out":
            args = ["--scenario", BASE, "--out", "--quiet"]
        elif opt == "--scenario":
            args = ["--out", out, "--scenario", "--quiet"]
        else:
            args = args + [opt, "--quiet"]
        p = run(exe, args, expect_rc=2)
        check("option %s needs a value, and '--quiet' is an option" % opt in p.stderr and
              "usage: igi-sim" in p.stderr, "%s --quiet: no usage error:\n%s" % (opt, p.stderr))
        check(not os.path.exists("--quiet"), "%s: a file or directory '--quiet' made" % opt)
    check(snapshot(out) == {}, "files written to --out: %s" % list(snapshot(out)))


SKIP = 77  # CTest SKIP_RETURN_CODE: a tool's dependency is missing


def dump_json(exe, scenario, expect_rc=0):
    """igi-sim --dump-scenario-json - on scenario: (the JSON parsed, the number literals
    as printed)."""
    p = run(exe, ["--scenario", scenario, "--dump-scenario-json", "-"], expect_rc=expect_rc)
    literals = []

    def keep(text):
        literals.append(text)
        return float(text)
    return json.loads(p.stdout, parse_float=keep, parse_int=keep), literals


DEG = math.pi / 180.0
ARCSEC = DEG / 3600.0


def close(got, want, rel=1e-15):
    """Values converted from the file's units: one or two roundings apart at most."""
    return got == want or abs(got - want) <= rel * abs(want)


def case_scenario_json_values(exe, work):
    """--dump-scenario-json writes what the reader read: the report's case and the
    all-random scenario, spot-checked against their YAML (units converted; relative
    1e-15, one rounding), every number printed with %.17g (reads back to the same double
    and prints to the same text), every state's source present, and the file form
    byte-identical to the stdout form."""
    case = os.path.join(SCENARIOS, "f4_mission.yaml")
    sc, lits = dump_json(exe, case)
    st, tr, src = sc["start"], sc["trajectory"], sc["error_sources"]
    check(close(st["lat_rad"], 42.5 * DEG), "start.lat_rad %r, the file says 42.5 deg"
          % st["lat_rad"])
    check(st["alt_ft"] == 23335 and st["speed_fps"] == 819 and st["gps_epoch_s"] == 14400,
          "start %r, the file says 23335 ft, 819 ft/s, epoch 14400 s" % st)
    check(sc["duration_s"] == 1500 and tr["rate_hz"] == 10, "duration_s / rate_hz")
    check(close(tr["autopilot"]["roll_rate_max_rps"], 90 * DEG), "autopilot.roll_rate_max")
    check(tr["maneuvers"][0]["type"] == "straight" and tr["maneuvers"][0]["until_t_s"] == 300
          and tr["maneuvers"][0]["alt_ft"] is None, "maneuvers[0] %r" % tr["maneuvers"][0])
    m1 = tr["maneuvers"][1]
    check(m1["type"] == "figure_eight" and close(m1["bank_rad"], 73 * DEG)
          and m1["alt_ft"] == 10000 and close(m1["max_fpa_rad"], 10 * DEG),
          "maneuvers[1] %r" % m1)
    check(list(src)[:3] == ["dlon", "dlat", "dh"] and len(src) == 54,
          "error_sources: %d states, first %s" % (len(src), list(src)[:3]))
    check(src["XAy"]["model"] == "constant" and close(src["XAy"]["x0"], -30 * ARCSEC),
          "XAy %r, the file says constant, -30 arcsec" % src["XAy"])
    check(src["ABz"]["model"] == "random_walk"
          and close(src["ABz"]["x0"], 100 * 1e-6 * sc["constants"]["g_fps2"]),
          "ABz %r, the file says 100 micro-g" % src["ABz"])
    check(src["dh"]["x0_rule"] == "eq_2_17" and src["da_hat"]["x0_rule"] == "eq_2_18",
          "x0 rules of dh, da_hat")
    epo = src["e_po"]["table_t_s_value"]
    check(epo[0] == [0, 500.0] and [685, 770.0] in epo and epo[-1][0] == 1500,
          "e_po table %r ..." % epo[:2])
    check(src["e_po"]["model"] == "markov_dist" and src["e_po"]["sigma"] == 500
          and close(src["e_po"]["corr_dist_ft"], 250 * 6076.115), "e_po model %r" % src["e_po"])
    gps = sc["gps"]
    check(gps["sigma_pr_ft"] == 20 and gps["sigma_prr_fps"] == 0.45
          and gps["constellation"]["planes"] == 3 and close(gps["elevation_mask_rad"], 5 * DEG),
          "gps %r" % gps)
    check(gps["jamming"] == [{"start_s": 685, "end_s": 1110, "line": 89}],
          "jamming %r, the file says [685, 1110) at line 89" % gps["jamming"])
    check(sc["baro_loop"] == {"k1_per_s": 3.0e-2, "k2_per_s2": 3.0e-4, "k3_per_s3": 1.0e-6},
          "baro_loop %r" % sc["baro_loop"])
    keys = ("sigma_baro_ft", "tilt_q_floor_rad2ps", "design_d.sigma0_abh_fps2",
            "design_d.n_abh_fps2sq_ps", "design_d.sigma_mis_v_rad", "design_d.sigma_mis_h_rad",
            "design_d.sigma_gz_fps2", "design_d.d_gz_ft", "design_d.sigma0_csp",
            "design_d.sigma_ge_fps2", "design_d.sigma_gn_fps2", "design_d.d_gh_ft")
    check(sc["filter"] == {"gate_enabled": 0, "gate_sigma": 5.0, "linearization": "legacy",
                           "design_c_scale_factor": "random_walk",
                           "config": {k: None for k in keys}},
          "filter %r" % sc["filter"])
    check(sc["measurements"] == {"sigma_baro_ft": 10.0}, "measurements %r" % sc["measurements"])
    check(sc["seed"] == 1977, "seed %r" % sc["seed"])
    # Eq. 2-17 with the file's values: e_po(0) + e_hsf h + c_sp v^2 (1303 ft, README)
    x0 = sc["initial_state"]
    check(x0 is not None and abs(x0["dh"] - 1303.0) < 0.5 and x0["e_po"] == 500.0,
          "initial_state dh %r (1303 ft), e_po %r" % (x0 and x0["dh"], x0 and x0["e_po"]))
    rnd, rlits = dump_json(exe, os.path.join(SCENARIOS, "f4_mission_random.yaml"))
    check(rnd["error_sources"]["XAy"]["draw_x0"] == 1
          and close(rnd["error_sources"]["XAy"]["sigma0"], 30 * ARCSEC)
          and rnd["initial_state"] is None, "random XAy %r" % rnd["error_sources"]["XAy"])
    for text in lits + rlits:
        v = float(text)
        check("%.17g" % v == text and float("%.17g" % v) == v,
              "number %r is not printed with %%.17g" % text)
    check(len(lits) > 300, "only %d numbers in the dump" % len(lits))
    f = os.path.join(fresh(work, "json"), "scenario.json")
    run(exe, ["--scenario", case, "--dump-scenario-json", f], expect_rc=0)
    p = run(exe, ["--scenario", case, "--dump-scenario-json", "-"], expect_rc=0)
    with open(f) as fh:
        check(fh.read() == p.stdout, "the file differs from the stdout form")
    check(no_leftovers(os.path.dirname(f)) == [], "temporaries left")


def case_scenario_json_refuses(exe, work):
    """A bad scenario gets, from --dump-scenario-json and from igi.scenario (Python), the
    message and exit status 2 of a flight ("FILE:LINE: field ..."), and the JSON file
    keeps its old bytes; options of a flight do not go with it (exit 2); a missing
    directory for FILE is refused (exit 2), nothing created; a stdout that cannot be
    written is a failed run (exit 1, with a message)."""
    d = fresh(work, "json")
    path, line, field = make_variant(d, "non_numeric")
    f = os.path.join(d, "scenario.json")
    with open(f, "w") as fh:
        fh.write("old\n")
    fly = run(exe, ["--scenario", path, "--out", os.path.join(d, "out"), "--quiet"],
              expect_rc=2)
    dump = run(exe, ["--scenario", path, "--dump-scenario-json", f], expect_rc=2)
    want = "%s:%d: field '%s'" % (path, line, field)
    check(want in fly.stderr and dump.stderr == fly.stderr,
          "messages differ or miss %r:\nflight: %s\ndump:   %s" % (want, fly.stderr, dump.stderr))
    with open(f) as fh:
        check(fh.read() == "old\n", "the JSON file was changed by a refused dump")
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "tools"))
    py = subprocess.run([sys.executable, "-m", "igi.scenario", path, "--igi-sim", exe],
                        stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                        universal_newlines=True, env=env, timeout=120)
    check(py.returncode == 1 and py.stdout.strip() == "ERROR " + fly.stderr.strip()[9:],
          "igi.scenario: exit %d, %r; igi-sim: %r" % (py.returncode, py.stdout, fly.stderr))
    for extra in (["--out", d], ["--seed", "1"], ["--linearization", "legacy"],
                  ["--dump-inputs", f]):
        p = run(exe, ["--scenario", BASE, "--dump-scenario-json", f] + extra, expect_rc=2)
        check("does not go with --dump-scenario-json" in p.stderr, "%s: %s" % (extra, p.stderr))
    # --design is checked (a caller may ask whether a list is known), not used
    p = run(exe, ["--scenario", BASE, "--dump-scenario-json", "-", "--design", "report"],
            expect_rc=0)
    check(json.loads(p.stdout)["path"] == BASE, "the JSON with --design report")
    p = run(exe, ["--scenario", BASE, "--dump-scenario-json", f, "--design", "E"], expect_rc=2)
    check("--design needs" in p.stderr, p.stderr)
    p = run(exe, ["--dump-scenario-json", f], expect_rc=2)
    check("--scenario FILE is required" in p.stderr, p.stderr)
    gone = os.path.join(d, "no_such_dir", "s.json")
    run(exe, ["--scenario", BASE, "--dump-scenario-json", gone], expect_rc=2)
    check(not os.path.exists(os.path.dirname(gone)), "a directory was created")
    with open(f) as fh:
        check(fh.read() == "old\n", "the JSON file was changed by a refused command")
    if os.path.exists("/dev/full"):
        # stdout that cannot take the text: the run failed (exit 1), said so
        with open("/dev/full", "w") as full:
            p = subprocess.run([exe, "--scenario", BASE, "--dump-scenario-json", "-"],
                               stdout=full, stderr=subprocess.PIPE,
                               universal_newlines=True, timeout=120)
        check(p.returncode == 1 and "igi-sim:" in p.stderr,
              "stdout on /dev/full: exit %d, stderr %r" % (p.returncode, p.stderr))


def edited_copy(work, name, edits):
    """BASE with each (regex of ONE line, replacement line) applied, written to work/name."""
    with open(BASE) as fh:
        lines = fh.read().split("\n")
    for pattern, repl in edits:
        hits = [i for i, ln in enumerate(lines) if re.match(pattern, ln)]
        check(len(hits) == 1, "pattern %r matches %d lines of %s" % (pattern, len(hits), BASE))
        lines[hits[0]] = repl
    path = os.path.join(work, name)
    with open(path, "w") as fh:
        fh.write("\n".join(lines))
    return path


def line_of(pattern):
    """The 1-based line of BASE matching pattern (one)."""
    with open(BASE) as fh:
        hits = [i + 1 for i, ln in enumerate(fh.read().split("\n")) if re.match(pattern, ln)]
    check(len(hits) == 1, "pattern %r matches %d lines" % (pattern, len(hits)))
    return hits[0]


def outputs_alike(a, b, what):
    """Every output of two runs byte-identical, summary.json but for the scenario's path."""
    names = sorted(os.listdir(a))
    check(names == sorted(os.listdir(b)), "%s: outputs %s vs %s" % (what, names, os.listdir(b)))
    for n in names:
        if n == "summary.json":
            sa, sb = load_summary(a), load_summary(b)
            for s in (sa, sb):
                del s["scenario"], s["scenario_abs"]
            check(sa == sb, "%s: summary.json differs beyond the scenario path" % what)
        else:
            check(filecmp.cmp(os.path.join(a, n), os.path.join(b, n), shallow=False),
                  "%s: %s differs" % (what, n))


SETS = ["--set", "jamming[0].start_s=35", "--set=gps.sigma_pr_ft=25",
        "--set", "error_sources.e_po.sigma_ft=300"]
SET_EDITS = [(r"^  - \{start_s: 40, end_s: 50\}$", "  - {start_s: 35, end_s: 50}"),
             (r"^  sigma_pr_ft: 20$", "  sigma_pr_ft: 25"),
             (r"^  e_po: ", "  e_po:   {model: markov_dist, x0_ft: 500, sigma_ft: 300, "
                            "corr_dist_nmi: 250}")]


def case_set_flies_as_the_edited_file(exe, work):
    """--set KEY=VALUE (both spellings, several) flies what the scenario file edited by
    hand to those values flies: every output byte-identical (summary.json but for the
    scenario's path), and not what the file alone flies."""
    edited = edited_copy(work, "edited.yaml", SET_EDITS)
    a, b, c = fresh(work, "set"), fresh(work, "edited"), fresh(work, "plain")
    common = ["--design", "all", "--seed", "7", "--quiet"]
    run(exe, ["--scenario", BASE, "--out", a] + SETS + common, expect_rc=0)
    run(exe, ["--scenario", edited, "--out", b] + common, expect_rc=0)
    run(exe, ["--scenario", BASE, "--out", c] + common, expect_rc=0)
    outputs_alike(a, b, "--set against the edited file")
    check(not filecmp.cmp(os.path.join(a, "run_A.csv"), os.path.join(c, "run_A.csv"),
                          shallow=False), "the sets changed nothing")


def case_set_with_dump_scenario_json(exe, work):
    """--dump-scenario-json with --set shows the overridden values: the JSON of the edited
    file but for its path; the Myers-Butler model word and the e_po recipe (draw: false
    with x0_ft, keys the entry may lack) appear as set."""
    edited = edited_copy(work, "edited.yaml", SET_EDITS)
    p = run(exe, ["--scenario", BASE, "--dump-scenario-json", "-"] + SETS, expect_rc=0)
    q = run(exe, ["--scenario", edited, "--dump-scenario-json", "-"], expect_rc=0)
    js, je = json.loads(p.stdout), json.loads(q.stdout)
    check(js["gps"]["jamming"][0]["start_s"] == 35 and js["gps"]["sigma_pr_ft"] == 25
          and js["error_sources"]["e_po"]["sigma"] == 300, "values not overridden: %r"
          % js["gps"])
    js["path"] = je["path"]
    check(js == je, "the dump with --set differs from the edited file's")
    rnd = os.path.join(SCENARIOS, "f4_mission_random.yaml")
    p = run(exe, ["--scenario", rnd, "--dump-scenario-json", "-",
                  "--set", "filter.design_c.scale_factor=random_constant",
                  "--set", "error_sources.e_po.draw=false",
                  "--set", "error_sources.e_po.x0_ft=300"], expect_rc=0)
    js = json.loads(p.stdout)
    epo = js["error_sources"]["e_po"]
    check(js["filter"]["design_c_scale_factor"] == "random_constant", "filter %r" % js["filter"])
    check(epo["draw_x0"] == 0 and epo["x0"] == 300, "e_po %r" % epo)


def case_set_order_rule(exe, work):
    """Sets apply in order: the last of one KEY wins."""
    def sigma(*vals):
        args = ["--scenario", BASE, "--dump-scenario-json", "-"]
        for v in vals:
            args += ["--set", "gps.sigma_pr_ft=%s" % v]
        return json.loads(run(exe, args, expect_rc=0).stdout)["gps"]["sigma_pr_ft"]
    check(sigma(25, 30) == 30 and sigma(30, 25) == 25 and sigma(25) == 25,
          "order rule: %r %r %r" % (sigma(25, 30), sigma(30, 25), sigma(25)))


def case_set_errors(exe, work):
    """Every refused --set is a usage error (exit 2) with its message, before anything is
    flown or written: a malformed set or a path that does not resolve ("--set 'KEY=VALUE':
    why"), a bad value (the schema's FILE:LINE message ending "(set by --set KEY=VALUE)"),
    --set without a value or followed by an option, more than 64 sets; the same from
    --dump-scenario-json."""
    out = fresh(work, "out")
    # an added key carries its mapping's line: a block mapping's is its first key's
    sig_line = gps_line = line_of(r"^  sigma_pr_ft: 20$")
    jam_line = line_of(r"^  - \{start_s: 40, end_s: 50\}$")
    cases = [
        ("gps.sigma_pr_ft", "--set 'gps.sigma_pr_ft': no '=' (expected KEY=VALUE)"),
        ("=5", "--set '=5': empty key"),
        ("gps..sigma_pr_ft=5", "--set 'gps..sigma_pr_ft=5': empty name in the key"),
        ("gps.sigma-pr=5", "--set 'gps.sigma-pr=5': character '-' in the key (names are "
                           "letters, digits and '_', joined by '.', with [i] for list items)"),
        ("jamming[a].start_s=5", "--set 'jamming[a].start_s=5': bad index at '[a].start_s' "
                                 "(expected [0], [1], ... up to [999999], after a name)"),
        ("jamming[1].start_s=5", "--set 'jamming[1].start_s=5': 'jamming[1]': index out of "
                                 "range ('jamming' has 1 item)"),
        ("start.alt_ft.x=5", "--set 'start.alt_ft.x=5': 'start.alt_ft' is a scalar: no path "
                             "leads through it"),
        ("jamming.start_s=5", "--set 'jamming.start_s=5': 'jamming' is a list: give an index, "
                              "e.g. 'jamming[0]'"),
        ("gps[0]=5", "--set 'gps[0]=5': 'gps' is a mapping, not a list: no item [0]"),
        ("gps=5", "--set 'gps=5': 'gps' is a mapping, not a scalar (set its fields one by one)"),
        ("maneuvers=5", "--set 'maneuvers=5': 'maneuvers' is a list, not a scalar (set its "
                        "fields one by one)"),
        ("gps.x[0]=5", "--set 'gps.x[0]=5': 'gps.x' is not in the file (--set adds keys and "
                       "mappings, not lists)"),
        ("gps.sigma_pr_ft='5'", "--set 'gps.sigma_pr_ft='5'': VALUE is not a plain YAML "
                                "scalar that reads as itself (no quotes, comments, anchors, "
                                "tags, lists, mappings or line breaks)"),
        ("gps.sigma_pr_ft=-5", "%s:%d: field 'gps.sigma_pr_ft': must be > 0 (got -5) (set by "
                               "--set gps.sigma_pr_ft=-5)" % (BASE, sig_line)),
        ("jamming[0].end_s=90", "%s:%d: field 'jamming[0].end_s': window [40, 90] s lies "
                                "outside the mission [0, 60] s (set by --set "
                                "jamming[0].end_s=90)" % (BASE, jam_line)),
        ("gps.sigma=5", "%s:%d: field 'gps.sigma': unknown key (expected one of: sigma_pr_ft, "
                        "sigma_prr_fps, measurement_interval_s, reselection_interval_s, "
                        "elevation_mask_deg, constellation) (set by --set gps.sigma=5)"
         % (BASE, gps_line)),
        ("filter.design_c.scale_factor=walk", "field 'filter.design_c.scale_factor': 'walk' "
                                               "is not one of: random_walk, random_constant "
                                               "(set by --set filter.design_c.scale_factor="
                                               "walk)"),
    ]
    for s, want in cases:
        for mode in (["--out", out, "--quiet"], ["--dump-scenario-json", "-"]):
            p = run(exe, ["--scenario", BASE, "--set", "random.seed=3", "--set", s] + mode,
                    expect_rc=2)
            check(p.stdout == "", "%s: stdout %r" % (s, p.stdout))
            got = p.stderr.strip()
            check(got.startswith("igi-sim: ") and got.endswith(want),
                  "--set %s:\n got  %r\n want %r" % (s, got, want))
    for extra, want in ((["--set"], "option --set needs KEY=VALUE"),
                        (["--set", "--quiet"], "option --set needs KEY=VALUE, and '--quiet' "
                                               "is an option"),
                        (["--set", "a=1"] * 65, "option --set given more than 64 times")):
        p = run(exe, ["--scenario", BASE, "--out", out] + extra, expect_rc=2)
        check(want in p.stderr and "usage: igi-sim" in p.stderr, "%s: %s" % (extra[:2],
                                                                            p.stderr))
    check(snapshot(out) == {}, "files written to --out: %s" % list(snapshot(out)))


def case_set_myers_butler_variant(exe, work):
    """filter.design_c.scale_factor=random_constant changes design C alone: A and B fly
    byte-identical outputs, C's e_seff sigma never grows (no driving noise: after the
    first update it only shrinks), where the default random walk's does grow."""
    a, b = fresh(work, "rw"), fresh(work, "rc")
    common = ["--scenario", BASE, "--design", "all", "--quiet"]
    run(exe, common + ["--out", a], expect_rc=0)
    run(exe, common + ["--out", b, "--set", "filter.design_c.scale_factor=random_constant"],
        expect_rc=0)
    for n in ("nav_none.csv", "run_A.csv", "run_B.csv"):
        check(filecmp.cmp(os.path.join(a, n), os.path.join(b, n), shallow=False),
              "%s differs with design C's variant" % n)

    def sigmas(d):
        with open(os.path.join(d, "run_C.csv")) as fh:
            rows = [ln for ln in fh if not ln.startswith("#")]
        head = rows[0].strip().split(",")
        k = head.index("sig_e_seff_1")
        return [float(r.split(",")[k]) for r in rows[1:]]
    rw, rc = sigmas(a), sigmas(b)
    check(any(rw[k + 1] > rw[k] for k in range(1, len(rw) - 1)),
          "the random walk's sigma never grows")
    check(all(rc[k + 1] <= rc[k] for k in range(1, len(rc) - 1)),
          "the random constant's sigma grows")
    check(rc[-1] < rw[-1], "random constant sigma %g not below the random walk's %g"
          % (rc[-1], rw[-1]))


def case_plots_and_report(exe, work):
    """tools/report.py prints the table, re-flies the other linearization and draws every
    figure of Sections II and IV (tools/plot_ins.py, tools/plot_filter.py)."""
    try:
        import matplotlib  # noqa: F401
        import numpy  # noqa: F401
    except ImportError:
        print("SKIP plots_and_report: numpy/matplotlib not installed (make setup)")
        sys.exit(SKIP)
    out = fresh(work, "out")
    run(exe, ["--scenario", BASE, "--out", out, "--design", "all", "--quiet"], expect_rc=0)
    root = os.path.dirname(os.path.dirname(HERE))
    p = subprocess.run([sys.executable, os.path.join(root, "tools", "report.py"), "--out", out,
                        "--igi-sim", exe], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, timeout=300)
    check(p.returncode == 0, "report.py failed:\n%s\n%s" % (p.stdout, p.stderr))
    check("beside AFAL-TR-77-208" in p.stdout and "B: e_bh held in jamming" in p.stdout,
          "report table not printed:\n" + p.stdout)
    files = set(os.listdir(out))
    want = ["fig_2_%d_" % k for k in range(3, 10)] + ["fig_4_%02d_" % k for k in range(1, 17)]
    for stem in want:
        check(any(f.startswith(stem) and f.endswith(".png") for f in files),
              "no %s*.png among %s" % (stem, sorted(files)))
    for f in ["table_4_1.png", "table_4_1.csv", "report_table.md", "report_table.csv"]:
        check(f in files, "%s not written" % f)
    other = load_summary(os.path.join(out, "best_estimate"))
    check(other["linearization"] == "best_estimate", "the other linearization was not flown")


def case_report_follows_statistics_windows(exe, work):
    """tools/report.py --md-fragment takes the pre-jamming window and the Table 4-1 times
    from the scenario's statistics section (as igi-sim read it), not the report's 100 s and
    700..1100 s: its mean north error of design A over the window is summary.json's.  The
    report's mission (f4_mission.yaml, about a second a run) with other windows: the 60-s
    mission has no rows for the 300 s .. jam figures."""
    try:
        import numpy  # noqa: F401
    except ImportError:
        print("SKIP report_follows_statistics_windows: numpy not installed (make setup)")
        sys.exit(SKIP)
    with open(os.path.join(SCENARIOS, "f4_mission.yaml")) as fh:
        text = fh.read()
    scen = os.path.join(work, "windows.yaml")
    with open(scen, "w") as fh:
        fh.write(text + "\nstatistics:\n  pre_jamming_start_s: 150\n"
                 "  report_times_s: [750, 900, 1050]\n")
    out = fresh(work, "out")
    run(exe, ["--scenario", scen, "--out", out, "--design", "all", "--quiet",
              "--linearization", "legacy"], expect_rc=0)
    frag = os.path.join(work, "fragment.md")
    p = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "report.py"), "--out", out,
                        "--igi-sim", exe, "--no-plots", "--md-fragment", frag],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, timeout=300)
    check(p.returncode == 0, "report.py failed:\n%s\n%s" % (p.stdout, p.stderr))
    with open(frag) as fh:
        md = fh.read()
    want = "%.1f" % load_summary(out)["A"]["prejam_mean_north_ft"]
    m = re.search(r"measured mean north error (\S+) ft legacy", md)
    check(m is not None and m.group(1) == want,
          "mean north error over 150 s .. jam: fragment %s, summary.json %s"
          % (m.group(1) if m else None, want))
    for label in ("east / north position 1-sigma, 150 s .. jam (ft)",
                  "Table 4-1 at 750 s", "Table 4-1 at 900 s", "Table 4-1 at 1050 s"):
        check(label in md, "no %r in the fragment:\n%s" % (label, md))
    check("Table 4-1 at 700 s" not in md, "a 700-s row for a [750, 900, 1050] scenario")
    check("east position 1-sigma, 150 s..jam (ft)" in p.stdout
          and "100 s..jam" not in p.stdout, "printed table's window:\n" + p.stdout)


CASES = {
    "report_follows_statistics_windows": case_report_follows_statistics_windows,
    "scenario_json_values": case_scenario_json_values,
    "scenario_json_refuses": case_scenario_json_refuses,
    "plots_and_report": case_plots_and_report,
    "designs_share_truth": case_designs_share_truth,
    "unknown_option": case_unknown_option,
    "bad_option_values": case_bad_option_values,
    "help": case_help,
    "design_none": case_design_none,
    "design_all": case_design_all,
    "design_lists": case_design_lists,
    "filter_keys_checked_by_the_filter": case_filter_keys_checked_by_the_filter,
    "same_seed_identical": case_same_seed_identical,
    "different_seeds_differ": case_different_seeds_differ,
    "overwrites_on_success": case_overwrites_on_success,
    "seed_is_decimal_only": case_seed_is_decimal_only,
    "output_in_the_way_refused_before_flying": case_output_in_the_way_refused_before_flying,
    "crash_at_every_commit_step": case_crash_at_every_commit_step,
    "stale_debris_removed": case_stale_debris_removed,
    "output_is_an_input": case_output_is_an_input,
    "unfinishable_journal_stops_the_run": case_unfinishable_journal_stops_the_run,
    "deep_new_out_directories": case_deep_new_out_directories,
    "command_line_as_strict_as_the_file": case_command_line_as_strict_as_the_file,
    "duplicate_output_paths": case_duplicate_output_paths,
    "scenario_path_too_long": case_scenario_path_too_long,
    "hostile_journal_refused": case_hostile_journal_refused,
    "locked_directory_refused": case_locked_directory_refused,
    "option_value_starting_with_dashes": case_option_value_starting_with_dashes,
    "set_flies_as_the_edited_file": case_set_flies_as_the_edited_file,
    "set_with_dump_scenario_json": case_set_with_dump_scenario_json,
    "set_order_rule": case_set_order_rule,
    "set_errors": case_set_errors,
    "set_myers_butler_variant": case_set_myers_butler_variant,
}
for _c in MALFORMED:
    CASES["malformed_" + _c] = malformed_case(_c)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--exe", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("case", choices=sorted(CASES) + ["list"])
    a = ap.parse_args()
    if a.case == "list":
        print(";".join(sorted(CASES)))
        return 0
    work = os.path.join(a.work, a.case)
    if os.path.exists(work):
        shutil.rmtree(work)
    os.makedirs(work)
    try:
        CASES[a.case](a.exe, work)
    except Failure as e:
        print("FAIL %s: %s" % (a.case, e))
        return 1
    print("PASS %s" % a.case)
    return 0


if __name__ == "__main__":
    sys.exit(main())
