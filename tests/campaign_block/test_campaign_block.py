#!/usr/bin/env python3
"""Command-line tests of igi-campaign-block, the campaign worker.

Each CTest test runs one case:
    test_campaign_block.py --exe PATH/igi-campaign-block --sim PATH/igi-sim --work DIR CASE
The scenario is tests/cli/data/short_mission.yaml (60 s, 12 filter cycles, jamming
40-50 s), so a run takes a few tens of milliseconds.  The block file is read with the
standard library alone (json, struct): the header on line 2, then little-endian
binary64 arrays at the header's offsets.  Exit status 0 = pass, 1 = fail, 77 = skipped.
"""

import argparse
import json
import math
import os
import shutil
import struct
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SHORT = os.path.join(ROOT, "tests", "cli", "data", "short_mission.yaml")
MAGIC = b"IGICAMP 1\n"
DESIGNS = ["A", "B", "C"]
N_STATES = {"A": 17, "B": 16, "C": 16, "D": 20}
# The block's per-run figures and the summary.json key (per design) they are.
DESIGN_FIGURES = {
    "jam_peak_abs_dh_ft": "jam_peak_abs_dh_ft",
    "jam_min_dh_ft": "jam_min_dh_ft",
    "jam_max_dh_ft": "jam_max_dh_ft",
    "jam_peak_abs_dvz_fps": "jam_peak_abs_dvz_fps",
    "prejam_rms_east_ft": "prejam_rms_east_ft",
    "prejam_rms_north_ft": "prejam_rms_north_ft",
    "prejam_rms_dh_ft": "prejam_rms_dh_ft",
    "prejam_mean_north_ft": "prejam_mean_north_ft",
    "rejected": "rejected_measurements",
}
HELD_KEY = {"A": "held_e_hsf", "B": "held_e_bh_ft", "C": "held_e_seff"}
# summary.json prints 10 significant digits
REL_TOL_SUMMARY = 1e-9


class Failure(Exception):
    """A check of a case did not hold."""


class Skip(Exception):
    """The case cannot run in this build (exit 77)."""


def check(cond, what):
    """Raise Failure(what) unless cond."""
    if not cond:
        raise Failure(what)


def run(exe, args, **kw):
    """Run exe with args; return the CompletedProcess (bytes stdout, text stderr)."""
    p = subprocess.run([exe] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       timeout=240, **kw)
    p.stderr = p.stderr.decode("utf-8", "replace")
    return p


def worker_args(out, seeds="1:3", designs="A,B,C", lin="best_estimate", scenario=SHORT,
                extra=()):
    """The worker's usual command line."""
    return (["--scenario", scenario, "--linearization", lin, "--designs", designs,
             "--seeds", seeds, "--out", out, "--quiet"] + list(extra))


def parse_block(data):
    """(header, {name: (shape, flat list of floats)}) of a block file's bytes.

    Checks the layout as it reads: magic line, one-line JSON header, arrays packed
    back to back from the first byte after line 2 in header order, to the end."""
    check(data.startswith(MAGIC), "line 1 is not %r" % MAGIC)
    end = data.index(b"\n", len(MAGIC))
    header = json.loads(data[len(MAGIC):end].decode("utf-8"))
    base = end + 1
    arrays, expect = {}, 0
    for a in header["arrays"]:
        n = 1
        for s in a["shape"]:
            n *= s
        check(a["offset"] == expect, "array %s at offset %d, expected %d"
              % (a["name"], a["offset"], expect))
        vals = struct.unpack_from("<%dd" % n, data, base + a["offset"])
        arrays[a["name"]] = (a["shape"], list(vals))
        expect += 8 * n
    check(base + expect == len(data), "the arrays end at %d, the file at %d"
          % (base + expect, len(data)))
    return header, arrays


def read_block(path):
    """parse_block of a file."""
    with open(path, "rb") as f:
        return parse_block(f.read())


def close(a, b, rel, abs_tol=0.0):
    """a and b equal to rel (relative) or abs_tol; NaN equals NaN / None."""
    if a is None or b is None or (isinstance(a, float) and math.isnan(a)) or \
            (isinstance(b, float) and math.isnan(b)):
        na = a is None or math.isnan(a)
        nb = b is None or math.isnan(b)
        return na and nb
    return math.isclose(a, b, rel_tol=rel, abs_tol=abs_tol)


# --------------------------------------------------------------------------- cases

def case_header_parses_and_arrays_are_consistent(exe, sim, work):
    out = os.path.join(work, "b.blk")
    p = run(exe, worker_args(out, seeds="5:3", designs="A,C,D"))
    check(p.returncode == 0, "exit %d: %s" % (p.returncode, p.stderr))
    check(not os.path.exists(out + ".tmp"), "the temporary is left behind")
    h, arr = read_block(out)
    check(h["format"] == "igi-campaign-block" and h["version"] == 2, "format/version")
    check(h["precision"] in ("double", "float"), "precision %r" % h["precision"])
    v = run(exe, ["--version"])
    check(v.returncode == 0 and v.stdout.decode() == "igi-campaign-block %s %s\n"
          % (h["software_version"], h["precision"]), "--version %r" % v.stdout)
    check(h["scenario"] == SHORT and h["sets"] == [], "scenario/sets as given")
    check(h["linearization"] == "best_estimate", "linearization")
    check(h["designs"] == ["A", "C", "D"], "designs %r" % h["designs"])
    check((h["seed_first"], h["seed_count"], h["n_ok"]) == (5, 3, 3), "seeds / n_ok")
    check([r["seed"] for r in h["runs"]] == [5, 6, 7], "runs in seed order")
    check(all(r["status"] == "ok" and r["error"] is None for r in h["runs"]), "runs ok")
    check(h["n_cycles"] == 12, "n_cycles %r" % h["n_cycles"])
    check(h["windows"] == {"pre_jam_start_s": 100, "jam": [[40, 50]]} or
          h["windows"]["jam"] == [[40, 50]], "windows %r" % h["windows"])
    check(sorted(h["states"]) == ["A", "C", "D"], "states of the designs run")
    check(len(h["states"]["A"]) == 17 and h["states"]["A"][0] == "dlon" and
          h["states"]["A"][16] == "e_hsf" and h["states"]["C"][15] == "e_seff" and
          h["states"]["D"][15:] == ["e_po", "e_hsf", "c_sp", "ab_x", "ab_y"], "state names")
    common = [("position", [0, 1, 2]), ("velocity", [3, 4, 5]), ("attitude", [6, 7, 8]),
              ("clock", [9, 10])]
    check(list(h["groups"]["A"].items()) == common + [("altimeter", [15, 16])] and
          list(h["groups"]["C"].items()) == common + [("altimeter", [15])] and
          list(h["groups"]["D"].items()) == common + [("altimeter", [15, 16, 17]),
                                                      ("accelerometer", [18, 19])],
          "groups per design %r" % h["groups"])
    names = [a["name"] for a in h["arrays"]]
    per = ["sum_err", "sum_err2", "sum_var", "sum_nees1", "sum_nees_group", "sum_nis_pr",
           "n_pr", "sum_nis_prr", "n_prr", "sum_nis_baro", "n_baro"]
    want = (["cycle_t_s", "cycle_jammed", "cycle_ft_per_rad_e", "cycle_ft_per_rad_n"] +
            ["A." + x for x in per] + ["C." + x for x in per] + ["D." + x for x in per] +
            ["none.sum_err", "none.sum_err2", "runs"])
    check(names == want, "array order %r" % names)
    k = 12
    for d in ("A", "C", "D"):
        n = N_STATES[d]
        for x in ("sum_err", "sum_err2", "sum_var", "sum_nees1"):
            check(arr[d + "." + x][0] == [k, n], "%s.%s shape" % (d, x))
        check(arr[d + ".sum_nees_group"][0] == [k, 6 if d == "D" else 5], "nees_group shape")
        check(arr[d + ".n_pr"][0] == [k], "n_pr shape")
        # the baro measurement: D's alone, every cycle of the three runs (jamming too)
        check(arr[d + ".n_baro"][1] == [3.0 if d == "D" else 0.0] * k,
              "%s baro counts %r" % (d, arr[d + ".n_baro"][1]))
    check(arr["none.sum_err"][0] == [k, 6], "none shape")
    fields = h["run_fields"]
    check(arr["runs"][0] == [3, len(fields)], "runs shape")
    check(fields[0] == "seed" and "A.held_true" in fields and "C.rejected" in fields and
          "B.rejected" not in fields and fields[-5:] == [
              "none.jam_peak_abs_dh_ft", "none.jam_peak_abs_dvz_fps", "onset.alt_ft",
              "onset.e_po_ft", "onset.e_hsf"], "run_fields %r" % fields)
    check(arr["runs"][1][0::len(fields)] == [5.0, 6.0, 7.0], "seed column")
    check(arr["cycle_t_s"][1] == [5.0 * (i + 1) for i in range(k)], "cycle times")
    # three runs: every variance sum is positive, the counts are whole runs' counts
    check(all(v > 0 for v in arr["A.sum_var"][1]), "variance sums positive")
    check(arr["A.n_pr"][1] == [0.0 if i in (7, 8) else 12.0 for i in range(k)],
          "pseudo-range counts %r" % arr["A.n_pr"][1])


def _csv_rows(path):
    """After-update rows of a run_<D>.csv as dicts of floats."""
    with open(path) as f:
        lines = [ln for ln in f.read().splitlines() if not ln.startswith("#")]
    cols = lines[0].split(",")
    rows = [dict(zip(cols, map(float, ln.split(",")), strict=True)) for ln in lines[1:]]
    return [r for r in rows if r["after_update"] == 1.0]


def case_one_seed_block_matches_the_run_csv(exe, sim, work):
    out = os.path.join(work, "b.blk")
    rd = os.path.join(work, "runs")
    p = run(exe, worker_args(out, seeds="9:1", extra=["--run-dir", rd]))
    check(p.returncode == 0, "exit %d: %s" % (p.returncode, p.stderr))
    h, arr = read_block(out)
    # the run is igi-sim's run of that seed: its outputs byte for byte
    sdir = os.path.join(work, "sim")
    q = run(sim, ["--scenario", SHORT, "--seed", "9", "--linearization", "best_estimate",
                  "--design", "all", "--out", sdir, "--quiet"])
    check(q.returncode == 0, "igi-sim: %s" % q.stderr)
    for name in ("nav_none.csv", "run_A.csv", "run_B.csv", "run_C.csv"):
        with open(os.path.join(sdir, name), "rb") as f, \
                open(os.path.join(rd, "seed_9", name), "rb") as g:
            check(f.read() == g.read(), "%s differs from igi-sim's" % name)
    compared = 0
    fe = arr["cycle_ft_per_rad_e"][1]
    fn = arr["cycle_ft_per_rad_n"][1]
    # the CSV's err is true - est (docs/results.md); the block's est - true
    for d in DESIGNS:
        rows = _csv_rows(os.path.join(rd, "seed_9", "run_%s.csv" % d))
        n = N_STATES[d]
        names = h["states"][d]
        err, var = arr[d + ".sum_err"][1], arr[d + ".sum_var"][1]
        check(len(rows) == h["n_cycles"], "%s: %d csv rows" % (d, len(rows)))
        unit = {"dh": "ft", "dve": "fps", "dvn": "fps", "dvz": "fps", "dtu": "ft",
                "dtru": "fps", "e_po": "ft", "e_hsf": "1", "e_bh": "ft", "e_seff": "1"}
        for k, r in enumerate(rows):
            check(r["t_s"] == arr["cycle_t_s"][1][k], "cycle time")
            for i, s in enumerate(names):
                if s in ("dlon", "dlat"):
                    f = fe[k] if s == "dlon" else fn[k]
                    e_ft, sig_ft = -err[k * n + i] * f, math.sqrt(var[k * n + i]) * f
                    col = s + "_ft"
                elif s in unit:
                    e_ft, sig_ft = -err[k * n + i], math.sqrt(var[k * n + i])
                    col = s + "_" + unit[s]
                else:
                    continue
                check(close(e_ft, r["err_" + col], 1e-8, 1e-9 * abs(r["true_" + col]) + 1e-12),
                      "%s %s at %g s: block %r, csv %r" % (d, s, r["t_s"], e_ft,
                                                          r["err_" + col]))
                check(close(sig_ft, r["sig_" + col], 1e-8), "%s sigma %s" % (d, s))
                compared += 1
        # the unaided INS: the truth of dh in the CSV's ins_dh_ft column
        none = arr["none.sum_err"][1]
        for k, r in enumerate(rows):
            check(close(none[k * 6 + 2], r["ins_dh_ft"], 1e-8, 1e-9), "none dh")
    # 12 cycles x the states in the CSV's units: A 10 (with e_po, e_hsf), B and C 9
    check(compared == 12 * (10 + 9 + 9), "%d values compared" % compared)


def _summary(path):
    with open(path) as f:
        return json.load(f)


def case_run_figures_equal_igi_sim_summary(exe, sim, work):
    out = os.path.join(work, "b.blk")
    for lin in ("legacy", "best_estimate"):
        p = run(exe, worker_args(out, seeds="3:2", lin=lin))
        check(p.returncode == 0, "exit %d: %s" % (p.returncode, p.stderr))
        h, arr = read_block(out)
        fields = h["run_fields"]
        rows = arr["runs"][1]
        for j, seed in enumerate((3, 4)):
            row = dict(zip(fields, rows[j * len(fields):(j + 1) * len(fields)], strict=True))
            sdir = os.path.join(work, "sim_%s_%d" % (lin, seed))
            q = run(sim, ["--scenario", SHORT, "--seed", str(seed), "--linearization", lin,
                          "--design", "all", "--out", sdir, "--quiet"])
            check(q.returncode == 0, "igi-sim: %s" % q.stderr)
            s = _summary(os.path.join(sdir, "summary.json"))
            check(row["seed"] == seed, "seed column")
            for d in DESIGNS:
                for f, key in DESIGN_FIGURES.items():
                    check(close(row[d + "." + f], s[d][key], REL_TOL_SUMMARY, 1e-12),
                          "%s seed %d %s.%s: block %r, summary %r"
                          % (lin, seed, d, f, row[d + "." + f], s[d][key]))
                check(close(row[d + ".held_est"], s[d][HELD_KEY[d]], REL_TOL_SUMMARY, 1e-15),
                      "%s.held_est" % d)
                check(row[d + ".held_true"] == row[d + ".held_true"], "held_true is a number")
            check(close(row["none.jam_peak_abs_dh_ft"], s["none"]["jam_peak_abs_dh_ft"],
                        REL_TOL_SUMMARY), "none dh")
            check(close(row["none.jam_peak_abs_dvz_fps"], s["none"]["jam_peak_abs_dvz_fps"],
                        REL_TOL_SUMMARY), "none dvz")
            # truth at the first jamming cycle (t = 40 s): the altitude there
            check(20000 < row["onset.alt_ft"] < 30000, "onset altitude %r" % row["onset.alt_ft"])


def case_design_subset_gives_the_same_values(exe, sim, work):
    """A design's arrays and figures do not depend on the other designs run with it."""
    full, sub = os.path.join(work, "abc.blk"), os.path.join(work, "ac.blk")
    p = run(exe, worker_args(full, seeds="4:2"))
    q = run(exe, worker_args(sub, seeds="4:2", designs="A,C"))
    check(p.returncode == 0 and q.returncode == 0, "exit %d / %d" % (p.returncode, q.returncode))
    hf, af = read_block(full)
    hs, as_ = read_block(sub)
    for name, (shape, vals) in as_.items():
        if name != "runs":
            check(af[name] == (shape, vals), "%s differs with B run alongside" % name)
    for j in range(2):
        full_row = dict(zip(hf["run_fields"], af["runs"][1][j * len(hf["run_fields"]):
                                                           (j + 1) * len(hf["run_fields"])],
                            strict=True))
        sub_row = dict(zip(hs["run_fields"], as_["runs"][1][j * len(hs["run_fields"]):
                                                            (j + 1) * len(hs["run_fields"])],
                           strict=True))
        for f, v in sub_row.items():
            check(close(v, full_row[f], 0.0), "%s differs with B run alongside" % f)


def case_stdout_block_equals_file_block(exe, sim, work):
    out = os.path.join(work, "b.blk")
    p = run(exe, worker_args(out, seeds="1:2", designs="B"))
    q = run(exe, worker_args("-", seeds="1:2", designs="B"))
    check(p.returncode == 0 and q.returncode == 0, "exit %d / %d" % (p.returncode, q.returncode))
    with open(out, "rb") as f:
        check(f.read() == q.stdout, "the stdout block differs from the file block")


def _scenario_variant(work, old, new):
    with open(SHORT) as f:
        text = f.read()
    check(old in text, "the base scenario has %r" % old)
    path = os.path.join(work, "variant.yaml")
    with open(path, "w") as f:
        f.write(text.replace(old, new, 1))
    return path


def case_scenario_that_cannot_be_flown_gives_all_runs_failed(exe, sim, work):
    out = os.path.join(work, "b.blk")
    for old, new, word in (("elevation_mask_deg: 5", "elevation_mask_deg: 70",
                            "start.gps_epoch_s"),
                           ("rate_hz: 10", "rate_hz: 0.5", "trajectory.rate_hz")):
        scn = _scenario_variant(work, old, new)
        p = run(exe, worker_args(out, seeds="1:4", scenario=scn))
        check(p.returncode == 0, "exit %d: %s" % (p.returncode, p.stderr))
        h, arr = read_block(out)
        check(h["n_ok"] == 0 and h["n_cycles"] == 0, "n_ok %r" % h["n_ok"])
        check(len(h["runs"]) == 4 and all(r["status"] == "failed" and word in r["error"]
                                          for r in h["runs"]), "runs %r" % h["runs"][:1])
        check(all(math.isnan(v) for v in arr["runs"][1]), "failed rows NaN")
        check(arr["A.sum_err"][0] == [0, 17], "empty cycle arrays")


# (replaced base options, extra arguments, the option the message must name)
USAGE = [
    ({}, ["--bogus"], "--bogus"),
    ({}, ["--seeds", "1:1"], "--seeds"),                    # given twice
    ({}, ["--quiet", "--quiet"], "--quiet"),                # given twice
    ({"--designs": "B,A"}, [], "--designs"),
    ({"--designs": None}, ["--designs=A,A"], "--designs"),
    ({"--designs": "E"}, [], "--designs"),
    ({"--designs": "A,"}, [], "--designs"),
    ({"--designs": "AB"}, [], "--designs"),
    ({"--linearization": "exact"}, [], "--linearization"),
    ({"--seeds": "1"}, [], "--seeds"),
    ({"--seeds": "x:1"}, [], "--seeds"),
    ({"--seeds": "1:0"}, [], "--seeds"),
    ({"--seeds": "1:100001"}, [], "--seeds"),
    ({"--seeds": "9007199254740992:2"}, [], "--seeds"),
    ({"--seeds": "1:-2"}, [], "--seeds"),
    ({}, ["--set", "novalue"], "--set"),
    ({}, ["--set", "=3"], "--set"),
    ({"--out": "dir/"}, [], "--out"),
    ({}, ["--run-dir", "--quiet"], "--run-dir"),
    ({}, ["--run-dir="], "--run-dir"),
]
REQUIRED = ["--scenario", "--linearization", "--designs", "--seeds", "--out"]


def _base(out, replaced=None):
    """The base command line with options replaced (None: left out)."""
    base = {"--scenario": SHORT, "--linearization": "legacy", "--designs": "A",
            "--seeds": "1:1", "--out": out}
    base.update(replaced or {})
    args = []
    for k, v in base.items():
        if v is not None:
            args += [k, v]
    return args


def case_usage_errors_exit_2_naming_the_option(exe, sim, work):
    out = os.path.join(work, "b.blk")
    for replaced, extra, name in USAGE:
        p = run(exe, _base(out, replaced) + extra)
        what = "%r %r" % (replaced, extra)
        check(p.returncode == 2, "%s: exit %d (%s)" % (what, p.returncode, p.stderr))
        check(name in p.stderr and "usage:" in p.stderr, "%s: message %r" % (what, p.stderr))
        check(not os.path.exists(out) and not os.path.exists(out + ".tmp"),
              "%s: a block was written" % what)
    for opt in REQUIRED:
        p = run(exe, _base(out, {opt: None}))
        check(p.returncode == 2 and opt in p.stderr and "required" in p.stderr,
              "missing %s: exit %d (%s)" % (opt, p.returncode, p.stderr))
    copy = os.path.join(work, "scenario.yaml")
    shutil.copy(SHORT, copy)
    p = run(exe, _base(copy, {"--scenario": copy}))
    check(p.returncode == 2 and "is the scenario file" in p.stderr, "--out = scenario: %s"
          % p.stderr)
    with open(copy) as f, open(SHORT) as g:
        check(f.read() == g.read(), "the scenario was overwritten")
    p = run(exe, _base(out) + sum((["--set", "k%d=1" % i] for i in range(65)), []))
    check(p.returncode == 2 and "at most 64 sets" in p.stderr, "65 sets: %s" % p.stderr)
    p = run(exe, ["--help"])
    check(p.returncode == 0 and b"--seeds FIRST:COUNT" in p.stdout, "--help")
    check(not os.path.exists(out), "a block was written")


def case_unreadable_scenario_exits_2_writing_nothing(exe, sim, work):
    out = os.path.join(work, "b.blk")
    p = run(exe, worker_args(out, scenario=os.path.join(work, "missing.yaml")))
    check(p.returncode == 2 and "missing.yaml" in p.stderr, "exit %d: %s"
          % (p.returncode, p.stderr))
    scn = _scenario_variant(work, "duration_s: 60", "duration_s: 60\ncolour: blue")
    p = run(exe, worker_args(out, scenario=scn))
    check(p.returncode == 2 and "colour" in p.stderr, "unknown key: %s" % p.stderr)
    check(not os.path.exists(out) and not os.path.exists(out + ".tmp"), "a block was written")


def case_unwritable_output_exits_1_leaving_nothing(exe, sim, work):
    out = os.path.join(work, "no", "such", "b.blk")
    p = run(exe, worker_args(out, seeds="1:1"))
    check(p.returncode == 1 and "--out" in p.stderr, "exit %d: %s" % (p.returncode, p.stderr))
    check(not os.path.exists(os.path.dirname(out)), "a directory was made")
    blocker = os.path.join(work, "file")
    with open(blocker, "w") as f:
        f.write("x")
    p = run(exe, worker_args(os.path.join(work, "b.blk"), seeds="1:1",
                             extra=["--run-dir", os.path.join(blocker, "sub")]))
    check(p.returncode == 1 and "--run-dir" in p.stderr, "run-dir: exit %d: %s"
          % (p.returncode, p.stderr))
    check(not os.path.exists(os.path.join(work, "b.blk")), "a block was written")


def case_sets_reach_the_runs(exe, sim, work):
    out = os.path.join(work, "b.blk")
    p = run(exe, worker_args(out, seeds="2:1", extra=["--set", "gps.sigma_pr_ft=30"]))
    check(p.returncode == 0, "exit %d: %s" % (p.returncode, p.stderr))
    h, arr = read_block(out)
    check(h["sets"] == ["gps.sigma_pr_ft=30"], "sets as given")
    sdir = os.path.join(work, "sim")
    q = run(sim, ["--scenario", SHORT, "--set", "gps.sigma_pr_ft=30", "--seed", "2",
                  "--linearization", "best_estimate", "--design", "all", "--out", sdir,
                  "--quiet"])
    check(q.returncode == 0, "igi-sim --set: %s" % q.stderr)
    s = _summary(os.path.join(sdir, "summary.json"))
    row = dict(zip(h["run_fields"], arr["runs"][1], strict=True))
    check(close(row["A.prejam_rms_dh_ft"], s["A"]["prejam_rms_dh_ft"], REL_TOL_SUMMARY),
          "figures of the set run")


def case_bench_writes_its_figures(exe, sim, work, bench=None):
    """bench_campaign_block end to end on the short mission: every figure, consistent."""
    if bench is None:
        raise Skip("no --bench given")
    out = os.path.join(work, "bench.json")
    p = run(bench, [out, "--seeds", "2", "--reps", "1", "--scenario", SHORT])
    check(p.returncode == 0, "exit %d: %s" % (p.returncode, p.stderr))
    with open(out) as f:
        b = json.load(f)
    prec = "float" if any(k.endswith("_float") for k in b) else "double"
    keys = ["seeds", "reps", "path_ms", "ms", "ms_per_mission", "missions_per_s_per_core"]
    for k in keys:
        check("campaign_block_%s_%s" % (k, prec) in b, "key %s missing" % k)
    for k in ("own_path_ms_per_mission", "none_ms_per_mission", "none_own_path_ms_per_mission"):
        check(b["campaign_%s_%s" % (k, prec)] > 0, "%s not positive" % k)
    g = {k: b["campaign_block_%s_%s" % (k, prec)] for k in keys}
    check(g["seeds"] == 2 and g["reps"] == 1, "seeds / reps")
    check(math.isclose(g["ms_per_mission"], g["ms"] / 2, rel_tol=1e-5), "ms per mission")
    check(math.isclose(g["missions_per_s_per_core"], 2000.0 / g["ms"], rel_tol=1e-5),
          "missions per second")


CASES = {name[5:]: fn for name, fn in globals().items() if name.startswith("case_")}


def main():
    """Run one case; exit 0 pass, 1 fail, 77 skipped."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--exe", required=True)
    ap.add_argument("--sim", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--bench", help="bench_campaign_block (case bench_writes_its_figures)")
    ap.add_argument("case", choices=sorted(CASES))
    a = ap.parse_args()
    work = os.path.join(a.work, a.case)
    if os.path.exists(work):
        shutil.rmtree(work)
    os.makedirs(work)
    try:
        if a.case == "bench_writes_its_figures":
            CASES[a.case](a.exe, a.sim, work, bench=a.bench)
        else:
            CASES[a.case](a.exe, a.sim, work)
    except Skip as e:
        print("SKIP %s: %s" % (a.case, e))
        return 77
    except Failure as e:
        print("FAIL %s: %s" % (a.case, e))
        return 1
    print("PASS %s" % a.case)
    return 0


if __name__ == "__main__":
    sys.exit(main())
