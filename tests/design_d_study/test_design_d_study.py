#!/usr/bin/env python3
"""Tests of tools/design_d_study.py's table logic on synthetic campaign statistics.

Each CTest test runs one case:
    test_design_d_study.py --work DIR CASE
on stats in the stats.json schema (docs/campaign.md) whose every number is a closed-form
function of its place (design, group, window), with two jamming windows and design D's
accelerometer group, so that each check names the value or the verdict the study must
compute.  No campaign is flown and no timing is checked.  Exit 0 = pass, 1 = fail (the
differences printed), 77 = skipped (what is missing said).
"""

import argparse
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools"))
sys.path.insert(0, os.path.join(ROOT, "tests"))

from pycheck import case_status  # noqa: E402

SKIP = 77
STUDY = os.path.join(ROOT, "tools", "design_d_study.py")
failures = []

try:
    import design_d_study as S  # needs numpy

    from igi.campaign import stats as cstats
except ImportError as e:  # pragma: no cover - the CTest wrapper checks numpy first
    print("SKIP: %s" % e)
    sys.exit(SKIP)

# ---------------------------------------------------------------- synthetic stats

K = 40
T_S = [5.0 * (k + 1) for k in range(K)]                 # 5 .. 200 s
JAM_WINDOWS = [[60.0, 90.0], [130.0, 160.0]]
JAMMED = [1 if any(a <= t <= b for a, b in JAM_WINDOWS) else 0 for t in T_S]
PRE_START = 20.0
FT_E, FT_N = 2.0e7, 3.0e7                               # ft per rad of dlon, dlat
COMMON = ["dlon", "dlat", "dh", "dve", "dvn", "dvz", "eps_e", "eps_n", "eps_z", "dtu", "dtru",
          "dxf", "dyf", "dzf", "daz"]
STATES = {"A": COMMON + ["e_po", "e_hsf"], "B": COMMON + ["e_bh"], "C": COMMON + ["e_seff"],
          "D": COMMON + ["e_po", "e_hsf", "c_sp", "ab_x", "ab_y"]}
GROUPS = {"position": 3, "velocity": 3, "attitude": 3, "clock": 2, "altimeter": 2,
          "accelerometer": 2}
BAND = {1: [0.8, 1.2], 2: [1.7, 2.3], 3: [2.6, 3.4]}
WINDOW_NAMES = ("pre_jam", "jam_1", "post_jam_1", "jam_2", "post_jam_2")

# ANEES per (design, group) and window; every unnamed one sits at the group's dimension.
ANEES = {("A", "attitude"): {"pre_jam": 13.0, "jam_1": 5.5, "post_jam_1": 30.0,
                             "jam_2": 6.0, "post_jam_2": 31.0},
         ("D", "accelerometer"): {"jam_2": 9.0},      # D's one judged miss
         ("D", "position"): {"post_jam_1": 7.0}}      # after jamming: shown, not judged
# The tilt floor's attitude ANEES (design A): inside the band in every window.
ANEES_FLOOR = {("A", "attitude"): {"pre_jam": 3.0, "jam_1": 3.1, "post_jam_1": 3.2,
                                   "jam_2": 2.9, "post_jam_2": 3.3}}
# Jamming distributions: (median, p90) of peak |dh| and |dvz|, per design.
JAM = {"A": {"peak_abs_dh_ft": (400.0, 600.0), "peak_abs_dvz_fps": (2.0, 3.0)},
       "D": {"peak_abs_dh_ft": (300.0, 500.0), "peak_abs_dvz_fps": (1.5, 2.0)}}
JAM_CASE = {"A": {"peak_abs_dh_ft": (350.0, 500.0), "peak_abs_dvz_fps": (2.0, 2.5)},
            "D": {"peak_abs_dh_ft": (340.0, 520.0), "peak_abs_dvz_fps": (1.0, 1.2)}}
# Before-jamming per-cycle RMS (dlon, dlat in rad; dve, dvn in ft/s) and each design's scale.
RMS_PRE = {"dlon": 1.0e-6, "dlat": 1.0e-6, "dve": 0.3, "dvn": 0.4}
SCALE_POS = {"A": 1.0, "B": 1.0, "C": 1.0, "D": 1.03}
SCALE_VEL = {"A": 1.0, "B": 1.0, "C": 1.0, "D": 1.08}
POS_A = math.hypot(1.0e-6 * FT_E, 1.0e-6 * FT_N)        # 36.06 ft
VEL_A = 0.5                                              # ft/s


def window_of(t, jammed):
    """The window of a cycle, by the rule of stats.window_masks."""
    if t < PRE_START:
        return None
    if t < JAM_WINDOWS[0][0]:
        return "pre_jam"
    for k, (a, b) in enumerate(JAM_WINDOWS):
        nxt = JAM_WINDOWS[k + 1][0] if k + 1 < len(JAM_WINDOWS) else math.inf
        if a <= t <= b and jammed:
            return "jam_%d" % (k + 1)
        if b < t < nxt and not jammed:
            return "post_jam_%d" % (k + 1)
    return None


def dist(median, p90):
    return {"n": 50, "mean": median, "median": median, "p90": p90, "p99": p90 * 1.2,
            "min": 0.5 * median, "max": 1.5 * p90}


def design(d, anees_table, jam_table, scale=1.0):
    states = STATES[d]
    rms = []
    for t in T_S:
        w = window_of(t, JAMMED[T_S.index(t)])
        # outside the window before jamming every RMS is 100 x larger: a wrong window shows
        f = 1.0 if w == "pre_jam" else 100.0
        row = [0.1] * len(states)
        for s, v in RMS_PRE.items():
            sc = SCALE_POS[d] if s in ("dlon", "dlat") else SCALE_VEL[d]
            row[states.index(s)] = v * f * sc * scale
        rms.append(row)
    groups = {}
    for g, dim in GROUPS.items():
        if g == "accelerometer" and d != "D":
            continue
        if g == "altimeter" and d in ("B", "C"):
            dim = 1
        if g == "altimeter" and d == "D":
            dim = 3           # e_po, e_hsf, c_sp
        per = []
        for k, t in enumerate(T_S):
            w = window_of(t, JAMMED[k])
            per.append(None if w is None else
                       anees_table.get((d, g), {}).get(w, float(dim)))
        groups[g] = {"dim": dim, "band95": BAND[dim], "anees": per, "states": [],
                     "windows": {}}
    jt = jam_table.get(d, {"peak_abs_dh_ft": (700.0, 900.0), "peak_abs_dvz_fps": (4.0, 6.0)})
    # NIS windows as stats.json has them: pseudo-range of every design, baro of D alone
    # (no GPS in jamming: None there)
    nis = {"pr": {"windows": {"pre_jam": {"nis": 1.01, "band95": [0.9, 1.1],
                                          "verdict": "consistent"},
                              "jam": {"nis": None, "band95": None, "verdict": None},
                              "post_jam": {"nis": 1.3, "band95": [0.9, 1.1],
                                           "verdict": "overconfident"}}}}
    if d == "D":
        nis["baro"] = {"windows": {w: {"nis": 0.95, "band95": [0.8, 1.2],
                                       "verdict": "consistent"}
                                   for w in ("pre_jam", "jam", "post_jam")}}
    return {"states": states, "n_runs": 50, "groups": groups, "nis": nis,
            "per_cycle": {"rms_err": rms},
            "jam": {k: dist(*v) for k, v in jt.items()}}


def stats(designs, anees_table=None, jam_table=None, scale=1.0, version="9.9.9",
          scenario="tools/scenarios/x.yaml", seeds=50):
    anees_table = ANEES if anees_table is None else anees_table
    jam_table = JAM if jam_table is None else jam_table
    lin = {li: {"designs": {d: design(d, anees_table, jam_table, scale) for d in designs}}
           for li in ("legacy", "best_estimate")}
    point = {"t_s": T_S, "jammed": JAMMED, "jam_windows_s": JAM_WINDOWS,
             "windows": {"pre_jam": [PRE_START, 60.0], "jam": [60.0, 90.0],
                         "post_jam": [90.0, 130.0]},
             "ft_per_rad_e": [FT_E] * K, "ft_per_rad_n": [FT_N] * K,
             "runs": {"requested": 2 * seeds, "ok": 2 * seeds, "failed": 0}, "lin": lin}
    return json.loads(json.dumps({
        "definition": {"designs": list(designs), "linearizations": ["legacy", "best_estimate"],
                       "scenario": scenario, "seeds": {"first": 1, "count": seeds}},
        "software_version": version, "points": [point]}))


def write_study(work, names):
    """A study directory with the named campaigns' synthetic stats.json."""
    made = {"random": lambda: stats(["A", "B", "C", "D"]),
            "report_case": lambda: stats(["A", "D"], jam_table=JAM_CASE, seeds=20),
            "cruise": lambda: stats(["A", "D"]),
            "tilt": lambda: stats(["A", "B", "C"], anees_table=ANEES_FLOOR, scale=1.02),
            "tilt_cruise": lambda: stats(["A"], anees_table=ANEES_FLOOR, scale=1.02)}
    for n in names:
        os.makedirs(os.path.join(work, n), exist_ok=True)
        with open(os.path.join(work, n, "stats.json"), "w", encoding="utf-8") as fh:
            json.dump(made[n](), fh)


# ---------------------------------------------------------------- helpers

def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def close(x, y, rel=1e-9):
    return x is not None and y is not None and abs(x - y) <= rel * max(abs(y), 1e-300)


def run_study(*args):
    p = subprocess.run([sys.executable, STUDY] + list(args), stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, check=False)
    return p.returncode, p.stdout.decode(), p.stderr.decode()


# ---------------------------------------------------------------- cases

def case_window_rule(work):
    """The study's windows: pre_jam, then jam_k / post_jam_k for each jamming window;
    jam_1 and post_jam_1 are exactly stats.json's jam and post_jam (point_window_masks)."""
    p = stats(["A"])["points"][0]
    m = S.window_masks(p)
    check(list(m) == list(WINDOW_NAMES), "window names %s" % list(m))
    want = {w: sum(1 for k, t in enumerate(T_S) if window_of(t, JAMMED[k]) == w)
            for w in WINDOW_NAMES}
    got = {w: int(m[w][0].sum()) for w in m}
    check(got == want, "cycles per window %s, expected %s" % (got, want))
    ref = cstats.point_window_masks(p)
    for a, b in (("pre_jam", "pre_jam"), ("jam_1", "jam"), ("post_jam_1", "post_jam")):
        check(bool((m[a][0] == ref[b][0]).all()), "%s differs from stats' %s" % (a, b))
    check(m["jam_2"][1] == [130.0, 160.0], "jam_2 span %s" % m["jam_2"][1])
    check(S.window_title("post_jam_2") == "after jamming 2", "window title")
    return 0


def case_jam_goal(work):
    """D / A of the median and p90 of peak |dh| and |dvz| against 0.8: dh median 300/400
    = 0.75 met, dh p90 500/600 = 0.833 missed, dvz 0.75 and 0.667 met."""
    rows, oks = S.jam_goal_rows(stats(["A", "D"]), ["legacy"])
    check(len(rows) == 4, "4 rows, got %d" % len(rows))
    check(oks == [True, False, True, True], "verdicts %s" % oks)
    check(rows[0][3:6] == ("300", "400", "0.750"), "dh median row %s" % (rows[0],))
    check(rows[1][5] == "0.833" and rows[1][6] == "missed (D/A 0.833 > 0.8)",
          "dh p90 row %s" % (rows[1],))
    check(rows[3][5] == "0.667" and rows[3][6] == "met", "dvz p90 row %s" % (rows[3],))
    st = stats(["A", "D"])
    st["points"][0]["lin"]["legacy"]["paired"] = {
        "D_over_A_peak_abs_dh_ft": {"median": 0.81, "p90": 0.79}}
    rows, oks = S.jam_goal_rows(st, ["legacy"])
    check(oks == [False, True, True, True] and rows[0][5] == "0.810",
          "stats.json's ratios first: %s %s" % (oks, rows[0]))
    rows, oks = S.jam_goal_rows(stats(["A", "B"]))
    check(rows == [] and oks == [], "no D: no rows")
    check(S.all_met([True, None]) is True and S.all_met([None]) is None
          and S.all_met([True, False]) is False, "all_met")
    return 0


def case_case_goal(work):
    """The report's case: D no worse than A: dh median 340 <= 350 met, dh p90 520 > 500
    missed by 20, dvz met."""
    rows, oks = S.case_goal_rows(stats(["A", "D"], jam_table=JAM_CASE, seeds=20))
    check(len(rows) == 8, "8 rows (2 linearizations), got %d" % len(rows))
    check(oks[:4] == [True, False, True, True], "verdicts %s" % oks[:4])
    check(rows[1][1] == 50 and rows[1][6] == "1.04" and rows[1][7] == "missed (D above A by 20.0)",
          "dh p90 row %s" % (rows[1],))
    return 0


def case_nees_goal(work):
    """Every group of every design in every window; D judged before and in each jamming
    window only: its one miss is the accelerometer group in jamming 2 (its overconfident
    position after jamming 1 is shown, not judged)."""
    st = stats(["A", "D"])
    rows, judged, windows = S.nees_rows(st)
    check(windows == list(WINDOW_NAMES), "windows %s" % windows)
    check(len(rows) == 2 * (5 + 6), "rows: 2 linearizations x (5 + 6) groups, got %d"
          % len(rows))
    att = [r for r in rows if r[0] == "legacy" and r[1] == "A" and r[2] == "attitude (3)"]
    check(len(att) == 1 and att[0][3] == "[2.60, 3.40]"
          and att[0][4] == "13.0 overconfident (0 %)"
          and att[0][7] == "6.00 overconfident (0 %)", "A attitude row %s" % att)
    acc = [r for r in rows if r[1] == S.D_LABEL and r[2] == "accelerometer (2)"]
    check(len(acc) == 2 and acc[0][7] == "9.00 overconfident (0 %)"
          and acc[0][4] == "2.00 consistent (100 %)", "D accelerometer row %s" % acc)
    v = S.nees_verdicts(judged)
    check(v == {"legacy": (False, ["accelerometer in jamming 2"]),
                "best_estimate": (False, ["accelerometer in jamming 2"])},
          "D's verdicts %s" % v)
    ok = S.nees_verdicts(S.nees_rows(stats(["D"], anees_table={}))[1])
    check(ok == {"legacy": (True, []), "best_estimate": (True, [])}, "consistent D %s" % ok)
    return 0


def case_nis_rows(work):
    """The NIS table: each design's measurement kinds per stats.json window, D's baro in
    jamming too, a window without measurements a dash."""
    rows = S.nis_rows(stats(["A", "D"]))
    check(len(rows) == 2 * 3, "rows: 2 linearizations x (A pr, D pr, D baro), got %d"
          % len(rows))
    check(rows[0] == ["legacy", "A", "pseudo-range", "1.01 [0.900, 1.10] consistent", "—",
                      "1.30 [0.900, 1.10] overconfident"], "A's row %s" % rows[0])
    check(rows[2] == ["legacy", S.D_LABEL, "baro"] + ["0.950 [0.800, 1.20] consistent"] * 3,
          "D's baro row %s" % rows[2])
    return 0


def case_prejam_goal(work):
    """The ensemble RMS before jamming from per_cycle.rms_err ([cycle][state]) and the
    feet per radian: A 36.06 ft, 0.5 ft/s; D x1.03 (met), x1.08 (missed)."""
    st = stats(["A", "D"])
    p = st["points"][0]
    pa = S.prejam_rms(p, p["lin"]["legacy"]["designs"]["A"])
    check(close(pa[0], POS_A) and close(pa[1], VEL_A), "A's RMS %s, expected %s, %s"
          % (pa, POS_A, VEL_A))
    rows, oks = S.prejam_goal_rows(st)
    check(oks == [True, False, True, False], "verdicts %s" % oks)
    check(rows[0][2:5] == ("37.1", "36.1", "1.03"), "position row %s" % (rows[0],))
    check(rows[1][5] == "missed (D/A 1.08 > 1.05)", "velocity row %s" % (rows[1],))
    bad = dict(p["lin"]["legacy"]["designs"]["A"], states=COMMON[2:])
    check(S.prejam_rms(p, bad) == (None, None), "missing states give None")
    return 0


def case_tilt_trade(work):
    """The floor's trade: A's attitude ANEES 13.0 -> 3.00 before jamming, in its band in
    every judged window (met); the RMS cost x1.02."""
    rows, cons = S.tilt_rows(stats(["A", "B", "C", "D"]),
                             stats(["A"], anees_table=ANEES_FLOOR, scale=1.02))
    check(cons == {("legacy", "A"): True, ("best_estimate", "A"): True}, "verdicts %s" % cons)
    r = rows[0]
    check(r[1] == "A" and r[3] == "13.0 → 3.00" and r[6] == "6.00 → 2.90",
          "attitude cells %s" % r)
    check(r[8] == "36.1 → 36.8 (×1.02)" and r[-1] == "met", "cost cells %s" % r)
    rows, cons = S.tilt_rows(stats(["A"]), stats(["A"]))
    check(cons[("legacy", "A")] is False and rows[0][-1] == "missed (not every window in band)",
          "no floor: A's attitude not in band %s" % cons)
    return 0


def case_fragment(work):
    """The study's page from its directories: the goal lines with their computed
    verdicts, D marked as igi's, the campaigns not run named; --paste replaces only the
    text between the markers."""
    d = os.path.join(work, "fragment")
    write_study(d, ["random", "report_case", "cruise", "tilt"])
    doc = os.path.join(work, "doc.md")
    with open(doc, "w", encoding="utf-8") as fh:
        fh.write("# head\n\n%s\nold text\n%s\n\ntail\n" % (S.PASTE_BEGIN, S.PASTE_END))
    frag = os.path.join(work, "frag.md")
    rc, out, err = run_study("--out", d, "--no-run", "--fragment", frag, "--paste", doc,
                             "--date", "2000-01-01")
    check(rc == 0, "exit %d (%s)" % (rc, err))
    with open(frag, encoding="utf-8") as fh:
        text = fh.read()
    with open(doc, encoding="utf-8") as fh:
        pasted = fh.read()
    check(pasted == "# head\n\n%s\n%s%s\n\ntail\n" % (S.PASTE_BEGIN, text, S.PASTE_END),
          "pasted document")
    check("Generated on 2000-01-01" in text and "software version 9.9.9" in text, "header")
    check("Not run: tilt_cruise (" in text, "the missing campaign named")
    want = [
        "- jamming, all-random, legacy (median and p90 of peak |δh|, |δvz| ≤ 0.8 × A): "
        "**missed** — peak |δh| (ft) median D/A 0.750; peak |δh| (ft) p90 D/A 0.833; "
        "peak |δvz| (ft/s) median D/A 0.750; peak |δvz| (ft/s) p90 D/A 0.667",
        "- NEES, all-random, best_estimate (every group of D inside its band before and in "
        "jamming): **missed** — outside: accelerometer in jamming 2",
        "- NEES, six-hour cruise, legacy (every group of D inside its band before and in "
        "jamming): **missed** — outside: accelerometer in jamming 2",
        "- no loss before jamming (horizontal position and velocity RMS ≤ 1.05 × A): "
        "**missed** — legacy horizontal position RMS (ft) D/A 1.03; legacy horizontal "
        "velocity RMS (ft/s) D/A 1.08; best_estimate horizontal position RMS (ft) D/A 1.03; "
        "best_estimate horizontal velocity RMS (ft/s) D/A 1.08"]
    for w in want:
        check(w in text.splitlines(), "goal line missing: %s" % w)
    check(any(ln.startswith("- jamming, the report's case (D no worse than A): **missed**")
              for ln in text.splitlines()), "report's case line")
    check("| legacy | A | [2.60, 3.40] | 13.0 → 3.00 |" in text, "tilt row")
    check("against the default 0 (the same 50 seeds)" in text, "tilt seeds named")
    check(S.D_LABEL in text, "D marked as igi's")
    with open(doc, "w", encoding="utf-8") as fh:
        fh.write("no markers\n")
    rc, _, err = run_study("--out", d, "--no-run", "--paste", doc)
    check(rc == 1 and "markers" in err, "no markers: exit 1 (%d, %s)" % (rc, err))
    empty = os.path.join(work, "empty")
    os.makedirs(empty, exist_ok=True)
    rc, _, err = run_study("--out", empty, "--no-run", "--fragment", frag)
    with open(frag, encoding="utf-8") as fh:
        text = fh.read()
    check(rc == 0 and "No campaign with design D has run yet." in text
          and "Not run: random (" in text, "empty study: %d %s" % (rc, text[:200]))
    return 0


def case_bad_options(work):
    """Every bad option exits 2 and names the option."""
    for args, name in ((["--only", "random,bogus"], "--only"), (["--designs", "A,E"], "--designs"),
                       (["--cruise-designs", "A,A"], "--cruise-designs"),
                       (["--cruise-lins", "legacy,exact"], "--cruise-lins"),
                       (["--seeds", "0"], "--seeds"), (["--tilt-seeds", "0"], "--tilt-seeds"),
                       (["--cruise-seeds", "100001"], "--cruise-seeds"),
                       (["--tilt-floor", "-1"], "--tilt-floor"),
                       (["--tilt-floor", "nan"], "--tilt-floor"),
                       (["--workers", "0"], "--workers")):
        rc, _, err = run_study("--no-run", *args)
        check(rc == 2 and name in err, "%s: exit %d, %s" % (args, rc, err.strip()[-120:]))
    return 0


def summary(designs):
    """A synthetic igi-sim summary.json: peak |dh| in jamming A 100, B 200, C 300, D 80 ft,
    the INS 1000 ft; D's fraction within 1 sigma with its accelerometer group."""
    peak = {"A": 100.0, "B": 200.0, "C": 300.0, "D": 80.0}
    s = {"linearization": "legacy", "none": {"jam_peak_abs_dh_ft": 1000.0}}
    for d in designs:
        s[d] = {"jam_peak_abs_dh_ft": peak[d], "rejected_measurements": 0,
                "frac_within_1sigma": {"position": 0.5, "velocity": 0.6, "attitude": 0.25,
                                       "clock": 0.7, "altimeter": 0.8, "accelerometer": 0.9}}
    return s


def case_report_d_column(work):
    """tools/report.py's table: D in a column of its own after C, headed as igi's design,
    with no report number; without D the table is the report's six columns."""
    from igi.report import case

    t = case.build_table(summary("ABCD"))
    head = case.table_header(case.table_designs(summary("ABCD")))
    check(head == ["quantity", "A", "B", "C", S.D_LABEL, "none", "report"], "header %s" % head)
    check(t[0][:6] == ["altitude error in jamming, peak |dh| (ft)", "100.0", "200.0", "300.0",
                       "80.0", "1000.0"] and "D" not in t[0][6].split("; ")[0][:1],
          "first row %s" % t[0])
    check(all(len(r) == 7 for r in t), "every row has 7 cells")
    frac = [r for r in t if r[0].startswith("D: fraction")]
    check(len(frac) == 1 and frac[0][0].endswith("(pos/vel/att/clk/alt/acc)")
          and frac[0][4] == "0.5000/0.6000/0.2500/0.7000/0.8000/0.9000" and frac[0][1] == "",
          "D's fraction row %s" % frac)
    t3 = case.build_table(summary("ABC"))
    check(all(len(r) == 6 for r in t3) and t3[0][1:5] == ["100.0", "200.0", "300.0", "1000.0"],
          "A, B, C alone: six columns %s" % t3[0])
    d = os.path.join(work, "report_table")
    os.makedirs(d, exist_ok=True)
    for tab, want in ((t, "| quantity | A | B | C | %s | none | report |" % S.D_LABEL),
                      (t3, "| quantity | A | B | C | none | report |")):
        case.write_table_files(d, tab, {k: (True, "x") for k, _ in case.FINDINGS}, "title")
        with open(os.path.join(d, "report_table.md"), encoding="utf-8") as fh:
            lines = fh.read().splitlines()
        check(lines[2] == want and lines[3] == "|" + "|".join(
            "---" for _ in want.strip("| ").split(" | ")) + "|", "md header %s" % lines[2:4])
    return 0


CASES = {"report_d_column": case_report_d_column, "window_rule": case_window_rule,
         "jam_goal": case_jam_goal, "nis_rows": case_nis_rows,
         "case_goal": case_case_goal, "nees_goal": case_nees_goal,
         "prejam_goal": case_prejam_goal, "tilt_trade": case_tilt_trade,
         "fragment": case_fragment, "bad_options": case_bad_options}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--work", required=True)
    ap.add_argument("case", choices=sorted(CASES))
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    rc = CASES[a.case](a.work)
    return case_status(rc, failures)


if __name__ == "__main__":
    sys.exit(main())
