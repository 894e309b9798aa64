#!/usr/bin/env python3
"""The campaigns that test design D's goals (docs/design_d.md), and their table.

    python3 tools/design_d_study.py [--out build/out/design_d] [--exe PATH]
        [--workers N | --scheduler ADDRESS] [--only random,report_case,cruise,tilt,
        tilt_cruise] [--seeds 500] [--case-seeds 100] [--cruise-seeds 100]
        [--designs A,B,C,D] [--cruise-designs A,D] [--cruise-lins legacy,best_estimate]
        [--tilt-floor 4.65e-12] [--no-figures]
        [--no-run] [--fragment FILE] [--paste docs/design_d.md]

Design D is igi's fourth vertical channel (not the report's): design A plus the
baro-inertial loop's difference as a measurement and the horizontal accelerometer errors
as two states (docs/design_d.md).  The issue sets it measured goals; this script flies
the campaigns that measure them through the campaign runner (igi.campaign.runner, the
statistics of stats.json; nothing is re-computed that stats.json holds) and writes a
table whose every verdict is computed from the numbers:

  random       --seeds seeds of tools/scenarios/f4_mission_random.yaml (every error source
               drawn), --designs (A, B, C, D), both linearizations: the median and 90th
               percentile of peak |dh| and |dvz| in jamming, D / A against 0.8; the ANEES of
               every state group in every window against its 95 % band; the horizontal
               position and velocity RMS before jamming, D / A against 1.05;
  report_case  --case-seeds seeds of tools/scenarios/f4_mission.yaml (the report's case:
               e_po prescribed, the seed drawing the measurement and process noise), A and
               D: D's peak |dh| and |dvz| in jamming no worse than A's (median and p90);
  cruise       --cruise-seeds seeds of tools/scenarios/cruise_6h.yaml (six hours, two
               jamming windows), --cruise-designs (A, D), --cruise-lins (both
               linearizations): the ANEES of every group before, in and after each jamming
               window;
  tilt         the tilt process-noise floor (filter.tilt_q_floor_rad2ps = --tilt-floor, the
               documented value) on A, B, C over the random campaign's seeds: attitude
               ANEES and the position / velocity RMS before jamming against the default
               (floor 0: the random campaign's A, B, C, the same seeds unless --tilt-seeds
               says otherwise);
  tilt_cruise  the same floor on the cruise's report designs (--cruise-designs without D),
               against the cruise campaign (--tilt-cruise-seeds, default --cruise-seeds).

Each campaign goes to its own directory under --out (campaign.json, stats.json, summary.md,
figures/, which --no-figures leaves undrawn; an interrupted study resumes where it
stopped).  A campaign that cannot run (a
design or a key this build does not know) is reported as not run, with the reason; the
others go on.  --fragment FILE writes the Markdown of the results alone; --paste DOC
replaces the text between the markers PASTE_BEGIN and PASTE_END of DOC with it.  --no-run
writes them from the directories as they are.  Exit 0 on success, 2 on a bad option, 1
when a campaign fails or a file cannot be written.
"""

import argparse
import math
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))

from igi.campaign import report, study  # noqa: E402  (after the path)
from igi.campaign import stats as cstats  # noqa: E402

RANDOM = "tools/scenarios/f4_mission_random.yaml"
CASE = "tools/scenarios/f4_mission.yaml"
CRUISE = "tools/scenarios/cruise_6h.yaml"
CAMPAIGNS = ("random", "report_case", "cruise", "tilt", "tilt_cruise")
ALL_DESIGNS = ("A", "B", "C", "D")
LINS = ("legacy", "best_estimate")
TILT_KEY = "filter.tilt_q_floor_rad2ps"
# (sigma_abh0 / g)^2 / T_s: 153.8 micro-g of tilt-equivalent accelerometer error spread
# over one Schuler period, 5063.7 s (docs/design_d.md, the contract's documented value).
TILT_FLOOR = 4.65e-12
# Goals of the issue.
JAM_RATIO_MAX = 0.8      # D's median and p90 of peak |dh|, |dvz| in jamming <= 0.8 x A's
PREJAM_RATIO_MAX = 1.05  # D's horizontal position and velocity RMS before jamming <= 1.05 x A
JUDGED_WINDOWS = ("pre_jam", "jam")  # the NEES goal: before and during jamming
GROUP_ORDER = ("position", "velocity", "attitude", "clock", "altimeter", "accelerometer")
JAM_KEYS = (("peak_abs_dh_ft", "peak |δh| (ft)"), ("peak_abs_dvz_fps", "peak |δvz| (ft/s)"))
D_LABEL = "D (igi's design, not the report's)"

PASTE_BEGIN = "<!-- BEGIN design-d-study -->"
PASTE_END = "<!-- END design-d-study -->"


# ---------------------------------------------------------------- the campaigns

def definitions(a):
    """The campaign definitions (docs/campaign.md format), by name."""
    def camp(name, scenario, designs, seeds, set_=None, lins=LINS):
        return {"name": name, "scenario": scenario, "designs": list(designs),
                "linearizations": list(lins), "seeds": {"first": 1, "count": seeds},
                "block_size": 25, "set": dict(set_ or {}), "grid": {}, "keep_runs": False}

    report_designs = [d for d in a.designs if d != "D"]
    cruise_report = [d for d in a.cruise_designs if d != "D"]
    floor = {TILT_KEY: "%.6g" % a.tilt_floor}
    return {
        "random": camp("design D goals: all-random scenario, %d seeds" % a.seeds, RANDOM,
                       a.designs, a.seeds),
        "report_case": camp("design D goals: the report's case, %d seeds" % a.case_seeds,
                            CASE, [d for d in ("A", "D") if d in a.designs] or ["A"],
                            a.case_seeds),
        "cruise": camp("design D goals: six-hour cruise, %d seeds" % a.cruise_seeds, CRUISE,
                       a.cruise_designs, a.cruise_seeds, lins=a.cruise_lins),
        "tilt": camp("tilt process-noise floor on the report's designs, all-random, %d seeds"
                     % a.tilt_seeds, RANDOM, report_designs or ["A"], a.tilt_seeds, floor),
        "tilt_cruise": camp("tilt process-noise floor on the report's designs, six-hour "
                            "cruise, %d seeds" % a.tilt_cruise_seeds, CRUISE,
                            cruise_report or ["A"], a.tilt_cruise_seeds, floor,
                            lins=a.cruise_lins),
    }


# ---------------------------------------------------------------- the figures

def lin_entry(st, lin):
    """(point, the point's stats of linearization lin) of the campaign's one point."""
    p = (st.get("points") or [None])[0]
    if not p:
        return None, None
    return p, (p.get("lin") or {}).get(lin)


def design_of(st, lin, d):
    _, e = lin_entry(st, lin)
    return report.get(e, "designs", d)


def lins_of(st):
    p = (st.get("points") or [None])[0]
    return report.point_lins(st, p) if p and p.get("lin") else []


def designs_of(st, lin):
    _, e = lin_entry(st, lin)
    have = (e or {}).get("designs") or {}
    return [d for d in ALL_DESIGNS if d in have]


def ratio(x, y):
    """x / y, None when either is missing or y is 0."""
    x, y = report.num(x), report.num(y)
    if x is None or y is None or y == 0.0:
        return None
    return x / y


def window_masks(point):
    """The windows of a point, by name, as stats.window_masks draws them: pre_jam, then for
    each jamming window k (1, 2, ...) jam_k (its jammed cycles) and post_jam_k (the
    unjammed cycles after it, up to the next window).  jam_1 and post_jam_1 are the
    windows stats.json names jam and post_jam."""
    t = np.asarray(point.get("t_s") or [], dtype=np.float64)
    jammed = np.asarray([0.0 if j is None else j for j in point.get("jammed") or [0.0] * t.size],
                        dtype=np.float64)
    pre = (point.get("windows") or {}).get("pre_jam") or [t[0] if t.size else 0.0]
    jw = point.get("jam_windows_s") or []
    out = {"pre_jam": cstats.window_masks(t, jammed, {"pre_jam_start_s": pre[0],
                                                      "jam": jw})["pre_jam"]}
    for k in range(len(jw)):
        m = cstats.window_masks(t, jammed, {"pre_jam_start_s": pre[0], "jam": jw[k:]})
        out["jam_%d" % (k + 1)] = m["jam"]
        out["post_jam_%d" % (k + 1)] = m["post_jam"]
    return out


def window_title(w):
    if w == "pre_jam":
        return "before jamming"
    kind, k = w.rsplit("_", 1)
    return ("in jamming %s" if kind == "jam" else "after jamming %s") % k


def group_windows(point, ds):
    """{group: (dim, band95, {window: {"anees", "frac_cycles_in_band", "verdict"}})} of a
    design's stats over every window of window_masks, by the reduction's own rule
    (stats._window_figures: the mean of the per-cycle ANEES, its band, the verdict)."""
    masks = window_masks(point)
    out = {}
    groups = ds.get("groups") or {}
    for g in GROUP_ORDER:
        gs = groups.get(g)
        if not gs or not gs.get("dim"):
            continue
        band = gs.get("band95")
        per = np.asarray([np.nan if x is None else x for x in gs.get("anees") or []],
                         dtype=np.float64)
        if band is None or per.size != masks["pre_jam"][0].size:
            continue
        out[g] = (gs["dim"], band, cstats._window_figures(
            per, masks, lambda m, b=band: b, lambda m, b=band: b, "anees"))
    return out


def prejam_rms(point, ds):
    """(horizontal position RMS ft, horizontal velocity RMS ft/s) before jamming: the
    per-cycle ensemble RMS errors of stats.json (dlon, dlat in feet on the true path by the
    point's ft_per_rad_e / _n; dve, dvn) combined as sqrt of the mean over the window's
    cycles of e^2 + n^2.  None when a state or the window is missing."""
    states = ds.get("states") or []
    rms = report.get(ds, "per_cycle", "rms_err")
    need = ("dlon", "dlat", "dve", "dvn")
    if not rms or any(s not in states for s in need):
        return None, None
    mask = window_masks(point)["pre_jam"][0]
    if not np.any(mask):
        return None, None

    i_of = {s: states.index(s) for s in need}

    def col(name):  # per_cycle arrays are [cycle][state]
        return np.asarray([np.nan if row is None or row[i_of[name]] is None
                           else row[i_of[name]] for row in rms], dtype=np.float64)

    fe = np.asarray(point.get("ft_per_rad_e") or [], dtype=np.float64)
    fn = np.asarray(point.get("ft_per_rad_n") or [], dtype=np.float64)
    if fe.size != mask.size or fn.size != mask.size:
        return None, None
    pos2 = (col("dlon") * fe) ** 2 + (col("dlat") * fn) ** 2
    vel2 = col("dve") ** 2 + col("dvn") ** 2
    out = []
    for v2 in (pos2, vel2):
        m = mask & np.isfinite(v2)
        out.append(float(math.sqrt(np.mean(v2[m]))) if np.any(m) else None)
    return tuple(out)


def dlabel(d):
    """A design's name in the tables: D marked as igi's, not the report's."""
    return D_LABEL if d == "D" else d


def verdict(ok, how):
    """'met' / 'missed (how)' / '—' (not measured)."""
    if ok is None:
        return "—"
    return "met" if ok else "missed (%s)" % how


# ---------------------------------------------------------------- the goals

def jam_goal_rows(st, lins=None):
    """Rows (linearization, figure, statistic, D, A, D/A, verdict) of the jamming goal, and
    the list of verdicts (True / False / None per row).  D/A is stats.json's
    paired.D_over_A_<figure> (the reduction's quantile ratios) where it has it."""
    rows, oks = [], []
    for lin in lins or lins_of(st):
        a, dd = design_of(st, lin, "A"), design_of(st, lin, "D")
        if a is None or dd is None:
            continue
        _, e = lin_entry(st, lin)
        for key, lab in JAM_KEYS:
            for q in ("median", "p90"):
                xa = report.get(a, "jam", key, q)
                xd = report.get(dd, "jam", key, q)
                r = report.num(report.get(e, "paired", "D_over_A_" + key, q))
                if r is None:
                    r = ratio(xd, xa)
                ok = None if r is None else r <= JAM_RATIO_MAX
                oks.append(ok)
                rows.append((lin, lab, q, report.fmt(xd), report.fmt(xa), report.fmt(r),
                             verdict(ok, "D/A %s > %s" % (report.fmt(r), JAM_RATIO_MAX))))
    return rows, oks


def case_goal_rows(st):
    """Rows of the report's-case goal: D no worse than A (median and p90)."""
    rows, oks = [], []
    for lin in lins_of(st):
        a, dd = design_of(st, lin, "A"), design_of(st, lin, "D")
        if a is None or dd is None:
            continue
        n = report.get(dd, "n_runs")
        for key, lab in JAM_KEYS:
            for q in ("median", "p90"):
                xa = report.num(report.get(a, "jam", key, q))
                xd = report.num(report.get(dd, "jam", key, q))
                ok = None if xa is None or xd is None else xd <= xa
                oks.append(ok)
                rows.append((lin, n, lab, q, report.fmt(xd), report.fmt(xa),
                             report.fmt(ratio(xd, xa)),
                             verdict(ok, "D above A by %s" % report.fmt(
                                 None if ok is None else xd - xa))))
    return rows, oks


def nees_rows(st, designs=None):
    """Rows (linearization, design, group (dim), band, one cell per window) of every
    group's ANEES, and {(lin, design): [verdict ok of each judged window cell]}."""
    rows, judged = [], {}
    windows = None
    for lin in lins_of(st):
        point, _ = lin_entry(st, lin)
        for d in designs or designs_of(st, lin):
            ds = design_of(st, lin, d)
            if ds is None:
                continue
            gw = group_windows(point, ds)
            if windows is None:
                windows = list(window_masks(point))
            oks = judged.setdefault((lin, d), [])
            for g, (dim, band, wf) in gw.items():
                cells = []
                for w in windows:
                    f = wf.get(w) or {}
                    if f.get("anees") is None:
                        cells.append("—")
                        continue
                    cells.append("%s %s (%s)" % (report.fmt(f["anees"]), f["verdict"],
                                                 report.fmt_pct(f["frac_cycles_in_band"])))
                    if w == "pre_jam" or w.startswith("jam"):
                        oks.append((g, w, f["verdict"] == "consistent"))
                rows.append([lin, dlabel(d), "%s (%d)" % (g, dim), report.fmt_ci(band)] + cells)
    return rows, judged, windows or []


def nees_verdicts(judged, d="D"):
    """Per linearization: (all judged windows consistent, the failing 'group window's)."""
    out = {}
    for (lin, dd), oks in judged.items():
        if dd != d or not oks:
            continue
        bad = ["%s %s" % (g, window_title(w)) for g, w, ok in oks if not ok]
        out[lin] = (not bad, bad)
    return out


NIS_KINDS = (("pr", "pseudo-range"), ("prr", "range-rate"), ("baro", "baro"))


def nis_rows(st):
    """Rows (linearization, design, measurement, one cell per stats.json window) of the NIS
    of every measurement kind a design has (stats.json's windows and verdicts)."""
    rows = []
    for lin in lins_of(st):
        for d in designs_of(st, lin):
            nis = report.get(design_of(st, lin, d), "nis") or {}
            for kind, lab in NIS_KINDS:
                w = (nis.get(kind) or {}).get("windows")
                if not w:
                    continue
                cells = []
                for wn in report.WINDOWS:
                    f = w.get(wn) or {}
                    cells.append("—" if f.get("nis") is None else "%s %s %s" % (
                        report.fmt(f["nis"]), report.fmt_ci(f.get("band95")), f.get("verdict")))
                rows.append([lin, dlabel(d), lab] + cells)
    return rows


def prejam_goal_rows(st):
    """Rows (linearization, figure, D, A, D/A, verdict) of the no-loss-before-jamming goal."""
    rows, oks = [], []
    for lin in lins_of(st):
        point, _ = lin_entry(st, lin)
        a, dd = design_of(st, lin, "A"), design_of(st, lin, "D")
        if a is None or dd is None:
            continue
        ra, rd = prejam_rms(point, a), prejam_rms(point, dd)
        for i, lab in enumerate(("horizontal position RMS (ft)",
                                 "horizontal velocity RMS (ft/s)")):
            r = ratio(rd[i], ra[i])
            ok = None if r is None else r <= PREJAM_RATIO_MAX
            oks.append(ok)
            rows.append((lin, lab, report.fmt(rd[i]), report.fmt(ra[i]), report.fmt(r),
                         verdict(ok, "D/A %s > %s" % (report.fmt(r), PREJAM_RATIO_MAX))))
    return rows, oks


def tilt_rows(base, floor):
    """Rows of the tilt floor's trade: per linearization and report design the attitude
    ANEES per window (default -> floor) and the RMS before jamming (default, floor, ratio);
    and {(lin, design): attitude consistent in every judged window with the floor}."""
    rows, cons = [], {}
    for lin in lins_of(floor):
        pf, _ = lin_entry(floor, lin)
        pb, _ = lin_entry(base, lin)
        for d in designs_of(floor, lin):
            if d == "D":
                continue
            fs, bs = design_of(floor, lin, d), design_of(base, lin, d)
            if bs is None:
                continue
            gf = group_windows(pf, fs).get("attitude")
            gb = group_windows(pb, bs).get("attitude")
            if not gf or not gb:
                continue
            cells, oks = [], []
            for w in gf[2]:
                xf = report.get(gf[2], w, "anees")
                xb = report.get(gb[2], w, "anees")
                cells.append("%s → %s" % (report.fmt(xb), report.fmt(xf)))
                if xf is not None and (w == "pre_jam" or w.startswith("jam")):
                    oks.append(report.get(gf[2], w, "verdict") == "consistent")
            cons[(lin, d)] = all(oks) if oks else None
            rb, rf = prejam_rms(pb, bs), prejam_rms(pf, fs)
            cost = ["%s → %s (×%s)" % (report.fmt(rb[i]), report.fmt(rf[i]),
                                       report.fmt(ratio(rf[i], rb[i]))) for i in (0, 1)]
            rows.append([lin, d, report.fmt_ci(gf[1])] + cells + cost
                        + [verdict(cons[(lin, d)], "not every window in band")])
    return rows, cons


# ---------------------------------------------------------------- the text

def all_met(oks):
    """True when every measured verdict is met and at least one was measured; None when
    none was measured."""
    m = [x for x in oks if x is not None]
    if not m:
        return None
    return all(m)


def goal_line(name, ok, detail):
    state = {True: "**met**", False: "**missed**", None: "**not measured**"}[ok]
    return "- %s: %s%s" % (name, state, (" — " + detail) if detail else "")


def section_random(st):
    out = ["### All-random scenario", ""]
    p = (st.get("points") or [None])[0]
    if not p or not p.get("lin"):
        return out + ["No successful run.", ""]
    d = report.definition(st)
    out += ["%s seeds of `%s`, designs %s, linearizations %s; %s runs ok, %s failed." % (
        report.get(d, "seeds", "count"), d.get("scenario"),
        ", ".join(dlabel(x) for x in d.get("designs") or []),
        ", ".join(d.get("linearizations") or []), report.get(p, "runs", "ok"),
        report.get(p, "runs", "failed")), ""]
    out += ["Jamming figures (distribution over the runs) of every design:", ""]
    rows = []
    for lin in lins_of(st):
        for x in designs_of(st, lin):
            ds = design_of(st, lin, x)
            for key, lab in JAM_KEYS:
                dist = report.get(ds, "jam", key) or {}
                rows.append((lin, dlabel(x), lab, report.fmt(dist.get("median")),
                             report.fmt(dist.get("p90")), report.fmt(dist.get("mean")),
                             report.fmt(dist.get("max"))))
    out += report.table(["linearization", "design", "figure", "median", "p90", "mean", "max"],
                        rows) + [""]
    pr_rows = []
    for lin in lins_of(st):
        _, e = lin_entry(st, lin)
        for key, lab in JAM_KEYS:
            name = "D_%s_below_A" % ("dh" if "dh" in key else "dvz")
            pb = report.get(e, "probabilities", name)
            pd = report.get(e, "paired", "D_minus_A_" + key)
            if pb is None and pd is None:
                continue
            pr_rows.append((lin, lab, report.fmt_pct(report.get(pb, "p")),
                            report.fmt_ci([100.0 * x for x in report.get(pb, "ci95") or []]
                                          or None),
                            "%s / %s" % (report.get(pb, "k"), report.get(pb, "n")),
                            report.fmt_signed(report.get(pd, "mean")),
                            report.fmt_ci(report.get(pd, "ci95"), signed=True)))
    if pr_rows:
        out += ["Same seed, D against A (stats.json's probabilities, Clopper-Pearson 95 % "
                "interval in percent, and paired differences D − A with their t interval):",
                ""]
        out += report.table(["linearization", "figure", "P(D below A)", "95 % CI (%)",
                             "runs k / n", "mean D − A", "95 % CI"], pr_rows) + [""]
    jr, _ = jam_goal_rows(st)
    if jr:
        out += ["Goal: D's median and 90th percentile at most %s × A's:" % JAM_RATIO_MAX, ""]
        out += report.table(["linearization", "figure", "statistic", "D", "A", "D / A",
                             "verdict"], jr) + [""]
    pr, _ = prejam_goal_rows(st)
    if pr:
        out += ["Goal: before jamming, D's horizontal errors within 5 % of A's (the ensemble "
                "RMS over the runs and the window's cycles):", ""]
        out += report.table(["linearization", "figure", "D", "A", "D / A", "verdict"], pr)
        out += [""]
    nr, _, windows = nees_rows(st)
    out += ["ANEES of every state group: \"ANEES verdict (fraction of the window's cycles in "
            "the band)\" against the two-sided 95 % chi-square band for the N runs "
            "(docs/campaign.md); the goal judges D before and in jamming:", ""]
    out += report.table(["linearization", "design", "group (dim)", "95 % band"]
                        + [window_title(w) for w in windows], nr) + [""]
    nis = nis_rows(st)
    if nis:
        out += ["NIS of the accepted measurements per window (\"NIS [95 % band] verdict\", "
                "stats.json's; D's baro measurement goes on in jamming):", ""]
        out += report.table(["linearization", "design", "measurement"]
                            + [report.WINDOW_TITLE[w] for w in report.WINDOWS], nis) + [""]
    return out


def section_case(st):
    out = ["### The report's case (prescribed e_po)", ""]
    p = (st.get("points") or [None])[0]
    if not p or not p.get("lin"):
        return out + ["No successful run.", ""]
    d = report.definition(st)
    out += ["%s seeds of `%s` (e_po prescribed along the report's realization; the seed "
            "draws the measurement noise and the random processes), designs %s; %s runs "
            "ok, %s failed. Goal: D no worse than A." % (
                report.get(d, "seeds", "count"), d.get("scenario"),
                ", ".join(dlabel(x) for x in d.get("designs") or []),
                report.get(p, "runs", "ok"), report.get(p, "runs", "failed")), ""]
    rows, _ = case_goal_rows(st)
    if not rows:
        return out + ["Design D was not in this campaign.", ""]
    return out + report.table(["linearization", "runs", "figure", "statistic", "D", "A",
                               "D / A", "verdict"], rows) + [""]


def section_cruise(st):
    out = ["### Six-hour cruise, two jamming windows", ""]
    p = (st.get("points") or [None])[0]
    if not p or not p.get("lin"):
        return out + ["No successful run.", ""]
    d = report.definition(st)
    out += ["%s seeds of `%s` (jamming %s), designs %s; %s runs ok, %s failed. ANEES of every "
            "group, as above:" % (
                report.get(d, "seeds", "count"), d.get("scenario"),
                ", ".join("%s-%s s" % (report.fmt_time(a), report.fmt_time(b))
                          for a, b in p.get("jam_windows_s") or []),
                ", ".join(dlabel(x) for x in d.get("designs") or []),
                report.get(p, "runs", "ok"), report.get(p, "runs", "failed")), ""]
    nr, _, windows = nees_rows(st)
    return out + report.table(["linearization", "design", "group (dim)", "95 % band"]
                              + [window_title(w) for w in windows], nr) + [""]


def section_tilt(base, floor, title, floor_value):
    out = ["### %s" % title, ""]
    if floor is None or base is None:
        return out + ["Not run (%s)." % ("the floor's campaign" if floor is None
                                        else "its baseline campaign"), ""]
    rows, _ = tilt_rows(base, floor)
    if not rows:
        return out + ["No design of the report in both campaigns.", ""]
    p = (floor.get("points") or [None])[0]
    windows = list(window_masks(p))
    nb = report.get(report.definition(base), "seeds", "count")
    nf = report.get(report.definition(floor), "seeds", "count")
    seeds = ("the same %s seeds" % nf if nb == nf else
             "%s seeds with the floor, %s without" % (nf, nb))
    out += ["`%s=%s` against the default 0 (%s): attitude ANEES per window "
            "(default → floor), the horizontal RMS before jamming (default → floor, ratio), "
            "and whether the attitude is inside its band before and in jamming with the "
            "floor:" % (TILT_KEY, floor_value, seeds), ""]
    out += report.table(["linearization", "design", "attitude 95 % band"]
                        + ["attitude %s" % window_title(w) for w in windows]
                        + ["position RMS (ft)", "velocity RMS (ft/s)", "attitude in band"],
                        rows)
    return out + [""]


def goals_summary(stats):
    """The goal lines (each verdict computed from the tables)."""
    out = ["### The goals", ""]
    rnd, case, cru = stats.get("random"), stats.get("report_case"), stats.get("cruise")
    for lin in LINS:
        jr = jam_goal_rows(rnd, [lin])[1] if rnd else []
        if not jr:
            continue
        ok = all_met(jr)
        rows = jam_goal_rows(rnd, [lin])[0]
        detail = "; ".join("%s %s D/A %s" % (r[1], r[2], r[5]) for r in rows)
        out.append(goal_line("jamming, all-random, %s (median and p90 of peak |δh|, |δvz| ≤ "
                             "%s × A)" % (lin, JAM_RATIO_MAX), ok, detail))
    if case:
        rows, oks = case_goal_rows(case)
        if rows:
            detail = "; ".join("%s %s %s D %s, A %s" % (r[0], r[2], r[3], r[4], r[5])
                               for r in rows)
            out.append(goal_line("jamming, the report's case (D no worse than A)",
                                 all_met(oks), detail))
    for name, st in (("all-random", rnd), ("six-hour cruise", cru)):
        if not st:
            continue
        _, judged, _ = nees_rows(st, ["D"])
        for lin, (ok, bad) in sorted(nees_verdicts(judged).items()):
            out.append(goal_line("NEES, %s, %s (every group of D inside its band before and "
                                 "in jamming)" % (name, lin), ok,
                                 "outside: " + ", ".join(bad) if bad else ""))
    if rnd:
        rows, oks = prejam_goal_rows(rnd)
        if rows:
            detail = "; ".join("%s %s D/A %s" % (r[0], r[1], r[4]) for r in rows)
            out.append(goal_line("no loss before jamming (horizontal position and velocity "
                                 "RMS ≤ %s × A)" % PREJAM_RATIO_MAX, all_met(oks), detail))
    if len(out) == 2:
        out.append("No campaign with design D has run yet.")
    return out + [""]


def fragment(out, date, command, floor_value=TILT_FLOOR):
    """The Markdown of the study's results from its directories."""
    stats, missing, versions = {}, [], set()
    for name in CAMPAIGNS:
        st, err = study.load_stats(out, name, study.shown_dir)
        if st is None:
            missing.append("%s (%s)" % (name, err))
            continue
        stats[name] = st
        versions.add(str(st.get("software_version")))
    body = ["Generated on %s by `%s` (tools/design_d_study.py; software version %s) from the "
            "campaigns' stats.json; do not edit by hand. Each campaign's full summary and "
            "figures: `%s/<name>/summary.md`." % (
                date, command, ", ".join(sorted(versions)) or "—", study.shown_dir(out)), ""]
    if missing:
        body += ["Not run: %s." % "; ".join(missing), ""]
    body += goals_summary(stats)
    if "random" in stats:
        body += section_random(stats["random"])
    if "report_case" in stats:
        body += section_case(stats["report_case"])
    if "cruise" in stats:
        body += section_cruise(stats["cruise"])
    body += section_tilt(stats.get("random"), stats.get("tilt"),
                         "The tilt floor on A, B, C: all-random scenario", floor_value)
    body += section_tilt(stats.get("cruise"), stats.get("tilt_cruise"),
                         "The tilt floor on the report's designs: six-hour cruise",
                         floor_value)
    while body and body[-1] == "":
        body.pop()
    return "\n".join(body) + "\n"


# ---------------------------------------------------------------- command line

def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    study.add_run_options(ap, os.path.join("build", "out", "design_d"), CAMPAIGNS)
    ap.add_argument("--case-seeds", type=int, default=100)
    ap.add_argument("--cruise-seeds", type=int, default=100)
    ap.add_argument("--designs", default="A,B,C,D")
    ap.add_argument("--tilt-seeds", type=int, default=None,
                    help="seeds of the tilt campaign (default --seeds: paired with random)")
    ap.add_argument("--tilt-cruise-seeds", type=int, default=None,
                    help="seeds of the tilt_cruise campaign (default --cruise-seeds)")
    ap.add_argument("--cruise-designs", default="A,D")
    ap.add_argument("--cruise-lins", default=",".join(LINS))
    ap.add_argument("--tilt-floor", type=float, default=TILT_FLOOR)
    study.add_no_run_option(ap)
    ap.add_argument("--no-figures", action="store_true",
                    help="write each campaign's summary.md without its figures")
    study.add_fragment_option(ap)
    ap.add_argument("--paste", default=None, metavar="DOC")
    study.add_date_option(ap)
    a = ap.parse_args(argv)
    study.check_only(ap, a, CAMPAIGNS)
    for opt in ("designs", "cruise_designs"):
        v = [x for x in getattr(a, opt).split(",") if x]
        if not v or any(x not in ALL_DESIGNS for x in v) or len(set(v)) != len(v):
            ap.error("--%s: '%s' is not a list of distinct designs of %s"
                     % (opt.replace("_", "-"), getattr(a, opt), ",".join(ALL_DESIGNS)))
        setattr(a, opt, [x for x in ALL_DESIGNS if x in v])
    lins = [x for x in a.cruise_lins.split(",") if x]
    if not lins or any(x not in LINS for x in lins) or len(set(lins)) != len(lins):
        ap.error("--cruise-lins: '%s' is not a list of distinct linearizations of %s"
                 % (a.cruise_lins, ",".join(LINS)))
    a.cruise_lins = [x for x in LINS if x in lins]
    a.tilt_seeds = a.seeds if a.tilt_seeds is None else a.tilt_seeds
    a.tilt_cruise_seeds = a.cruise_seeds if a.tilt_cruise_seeds is None else a.tilt_cruise_seeds
    study.check_seeds(ap, (("--seeds", a.seeds), ("--case-seeds", a.case_seeds),
                           ("--tilt-seeds", a.tilt_seeds),
                           ("--tilt-cruise-seeds", a.tilt_cruise_seeds),
                           ("--cruise-seeds", a.cruise_seeds)))
    if not (math.isfinite(a.tilt_floor) and a.tilt_floor > 0.0):
        ap.error("--tilt-floor: %r is not a positive finite rad^2/s" % a.tilt_floor)
    study.check_workers(ap, a)
    return a


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    a = parse_args(argv)
    study.absolute_paths(a, ("out", "exe", "fragment", "paste"))
    os.chdir(ROOT)  # the definitions name the scenarios from the repository root
    rc = 0
    if not a.no_run:
        defs = definitions(a)
        for name in a.only:
            try:
                study.run(a, name, defs[name], "design_d_study", draw=not a.no_figures)
            except Exception as e:  # one campaign's failure: say it, go on with the others
                print("design_d_study.py: campaign %s failed: %s" % (name, e), file=sys.stderr)
                rc = 1
    if a.fragment or a.paste:
        date = study.page_date(a.date)
        text = fragment(a.out, date, study.shown_command(argv, "tools/design_d_study.py"),
                        a.tilt_floor)
        try:
            if a.fragment:
                study.write_atomic(a.fragment, text)
                print("wrote", a.fragment)
            if a.paste:
                with open(a.paste, encoding="utf-8") as fh:
                    doc = fh.read()
                study.write_atomic(a.paste, study.paste(doc, text, PASTE_BEGIN, PASTE_END))
                print("pasted the results into", a.paste)
        except OSError as e:
            print("design_d_study.py: %s: %s" % (e.filename, e.strerror), file=sys.stderr)
            return 1
        except ValueError as e:
            print("design_d_study.py: --paste %s: %s" % (a.paste, e), file=sys.stderr)
            return 1
    return rc


if __name__ == "__main__":
    sys.exit(main())
