"""The campaign's statistics (stats.json, version 1) from the reduced sums and run tables.

Per point, linearization and design (N = the ok runs):
* per 5-s cycle and filter state: ensemble mean error sum_err / N, RMS error
  sqrt(sum_err2 / N), RMS 1-sigma sqrt(sum_var / N), and the normalized error squared
  sum_nees1 / N with its two-sided 95 % band chi2(N) / N;
* per state group (position, velocity, attitude, clock, altimeter (D's: e_po, e_hsf,
  c_sp), and for D alone accelerometer: ab_x, ab_y) the average NEES
  sum_nees_group / N (e_g^T P_gg^-1 e_g, chi-square with dim degrees of freedom for a
  consistent filter) with the band chi2(N dim) / N, and for each window (before, during,
  after jamming) the mean of the per-cycle ANEES, the fraction of cycles inside the band and
  the verdict (inside: consistent; above: overconfident, the filter's covariance is too
  small; below: underconfident);
* the normalized innovation squared of the pseudo-ranges, range-rates and baro
  measurements per cycle (mean over the cycle's accepted measurements of all runs; baro:
  D's, None where the design takes none) and per window;
* the distributions (n, mean, median, 90th and 99th percentile, min, max; numpy.percentile
  "linear") of the per-run jamming and pre-jamming figures, the held altimeter state and its
  error;
and per point and linearization: the unaided INS's per-cycle error, the probabilities of the
design comparison (A smallest, C above the INS or B: k of n runs, Clopper-Pearson 95 %
interval; with D: D's peak below A's), the paired C-minus-B and D-minus-A differences of
the jamming peaks (mean with its t interval, median), the ratios of D's median and 90th
percentile peaks to A's (the design-D goals), and the truth at the onset of jamming.

A point's "lin" holds the linearizations with at least one ok run (a refused point's is
empty); each point carries its own cycle axis ("t_s", "jammed", "windows",
"jam_windows_s", and the feet-per-radian factors "ft_per_rad_e", "ft_per_rad_n" of the
true path: a grid may move the jamming window or the path), and the top level repeats the
first such point's.  Override values are
the strings igi-sim's --set got.  Every quantile comes from dist.py.  dumps() writes the
text form docs/campaign.md gives: 9 significant digits, NaN and infinities as null, keys
sorted, indent 1 (fixed, so that the same statistics are the same bytes).
"""

import math

import numpy as np

from . import dist

FORMAT = "igi-campaign-stats"
VERSION = 1
MAX_ERRORS = 5
NONE_STATES = ("dlon", "dlat", "dh", "dve", "dvn", "dvz")
GROUP_ORDER = ("position", "velocity", "attitude", "clock", "altimeter", "accelerometer")
NIS_KINDS = ("pr", "prr", "baro")
JAM_FIGURES = (("peak_abs_dh_ft", "jam_peak_abs_dh_ft"), ("min_dh_ft", "jam_min_dh_ft"),
               ("max_dh_ft", "jam_max_dh_ft"), ("peak_abs_dvz_fps", "jam_peak_abs_dvz_fps"),
               ("held_est", "held_est"))
PREJAM_FIGURES = ("rms_east_ft", "rms_north_ft", "rms_dh_ft", "mean_north_ft")


# ---------------------------------------------------------------- small statistics

def distribution(values):
    """{"n", "mean", "median", "p90", "p99", "min", "max"} of the finite values."""
    v = np.asarray(values, dtype=np.float64)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return {"n": 0, "mean": None, "median": None, "p90": None, "p99": None,
                "min": None, "max": None}
    q = np.percentile(v, [50.0, 90.0, 99.0], method="linear")
    return {"n": int(v.size), "mean": float(np.mean(v)), "median": float(q[0]),
            "p90": float(q[1]), "p99": float(q[2]), "min": float(np.min(v)),
            "max": float(np.max(v))}


def probability(valid, cond):
    """{"k", "n", "p", "ci95"}: of the n runs where valid, the k where cond holds."""
    n = int(np.count_nonzero(valid))
    k = int(np.count_nonzero(valid & cond))
    if n == 0:
        return {"k": 0, "n": 0, "p": None, "ci95": None}
    return {"k": k, "n": n, "p": k / n, "ci95": dist.clopper_pearson(k, n)}


def paired_mean(diff):
    """{"n", "mean", "ci95", "median"} of paired differences (finite ones): the mean with
    mean +- t(0.975, n - 1) s / sqrt(n)."""
    d = np.asarray(diff, dtype=np.float64)
    d = d[np.isfinite(d)]
    n = int(d.size)
    if n == 0:
        return {"n": 0, "mean": None, "ci95": None, "median": None}
    m = float(np.mean(d))
    med = float(np.percentile(d, 50.0, method="linear"))
    if n < 2:
        return {"n": n, "mean": m, "ci95": None, "median": med}
    s = float(np.std(d, ddof=1))
    half = dist.t_ppf(0.975, float(n - 1)) * s / math.sqrt(n)
    return {"n": n, "mean": m, "ci95": [m - half, m + half], "median": med}


# ---------------------------------------------------------------- windows

def window_masks(t, jammed, windows):
    """{"pre_jam", "jam", "post_jam"} -> (bool mask over the cycles, [t0, t1] or None).

    pre_jam: pre_jam_start_s <= t < start of the first jamming window; jam: the jammed
    cycles inside the first window [start, end]; post_jam: the unjammed cycles after its
    end, up to the next window.  Without jamming pre_jam runs to the last cycle and the
    other two are empty."""
    t = np.asarray(t, dtype=np.float64)
    jam = np.asarray(jammed) != 0.0
    t0 = float(windows["pre_jam_start_s"])
    t_last = float(t[-1]) if t.size else t0
    jw = windows["jam"]
    if not jw:
        return {"pre_jam": (t >= t0, [t0, t_last]),
                "jam": (np.zeros(t.shape, dtype=bool), None),
                "post_jam": (np.zeros(t.shape, dtype=bool), None)}
    s, e = float(jw[0][0]), float(jw[0][1])
    nxt = float(jw[1][0]) if len(jw) > 1 else math.inf
    return {"pre_jam": ((t >= t0) & (t < s), [t0, s]),
            "jam": (jam & (t >= s) & (t <= e), [s, e]),
            "post_jam": ((~jam) & (t > e) & (t < nxt), [e, min(nxt, t_last)])}


def point_window_masks(point):
    """window_masks of a stats.json point (or of the stats' top level), from its own cycle
    axis: "t_s", "jammed", windows.pre_jam[0] (pre_jam_start_s) and "jam_windows_s" (the
    scenario's jamming windows; stats without it: windows.jam, the first one, alone).  The
    one rule for which cycles make a window, for the statistics and for the report."""
    t = point.get("t_s") or []
    jammed = point.get("jammed") or [0.0] * len(t)
    w = point.get("windows") or {}
    pre = w.get("pre_jam") or [t[0] if t else 0.0]
    jw = point.get("jam_windows_s")
    if jw is None:
        jw = [w["jam"]] if w.get("jam") else []
    return window_masks(np.asarray(t, dtype=np.float64),
                        np.asarray([0.0 if j is None else j for j in jammed], dtype=np.float64),
                        {"pre_jam_start_s": pre[0], "jam": jw})


def _verdict(x, band):
    if x is None or not math.isfinite(x):
        return None
    if x > band[1]:
        return "overconfident"
    if x < band[0]:
        return "underconfident"
    return "consistent"


def _window_figures(per_cycle, masks, band_of_cycle, band, key):
    """For each window: {key: mean per-cycle value, "frac_cycles_in_band", "verdict"}."""
    out = {}
    for wname, (mask, _) in masks.items():
        m = mask & np.isfinite(per_cycle)
        if not np.any(m):
            out[wname] = {key: None, "frac_cycles_in_band": None, "verdict": None}
            continue
        vals = per_cycle[m]
        lo, hi = band_of_cycle(m)
        inside = (vals >= lo) & (vals <= hi)
        x = float(np.mean(vals))
        b = band(m)
        out[wname] = {key: x, "frac_cycles_in_band": float(np.mean(inside)),
                      "verdict": _verdict(x, b)}
        if key == "nis":
            out[wname]["band95"] = b
    return out


# ---------------------------------------------------------------- per design

def _col(red, name):
    """The run table's column name ([n] array; all NaN when the block lacks it)."""
    runs = red.runs
    if red.run_fields and name in red.run_fields:
        return runs[:, red.run_fields.index(name)]
    return np.full(runs.shape[0], np.nan)


def _groups_of(red, d):
    """[(group name, [state indices])] of design d, in the block's column order."""
    g = red.groups[d]
    return [(name, [int(i) for i in g[name]]) for name in GROUP_ORDER if name in g]


def design_stats(red, d, masks):
    """The stats.json entry of design d of a Reduced with red.n_ok > 0."""
    n = red.n_ok
    s = red.sums
    states = red.states[d]
    per_cycle = {"mean_err": s[d + ".sum_err"] / n,
                 "rms_err": np.sqrt(s[d + ".sum_err2"] / n),
                 "rms_sigma": np.sqrt(s[d + ".sum_var"] / n),
                 "nees": s[d + ".sum_nees1"] / n}
    groups = {}
    for gi, (gname, idx) in enumerate(_groups_of(red, d)):
        dim = len(idx)
        band = dist.chi2_band95(n, dim)
        anees = s[d + ".sum_nees_group"][:, gi] / n
        groups[gname] = {
            "states": [states[i] for i in idx], "dim": dim, "anees": anees, "band95": band,
            "windows": _window_figures(anees, masks, lambda m, b=band: b,
                                       lambda m, b=band: b, "anees")}
    nis = {}
    for kind in NIS_KINDS:
        cnt = s["%s.n_%s" % (d, kind)]
        if kind == "baro" and not np.any(cnt > 0):
            continue            # a design the host feeds no baro measurement
        tot = s["%s.sum_nis_%s" % (d, kind)]
        with np.errstate(invalid="ignore", divide="ignore"):
            per = np.where(cnt > 0, tot / np.where(cnt > 0, cnt, 1.0), np.nan)

        def cycle_band(m, cnt=cnt):
            c = cnt[m]
            lo = np.array([dist.chi2_ppf(0.025, float(x)) / x for x in c])
            hi = np.array([dist.chi2_ppf(0.975, float(x)) / x for x in c])
            return lo, hi

        def window_band(m, cnt=cnt):
            c = float(np.mean(cnt[m]))
            return [dist.chi2_ppf(0.025, c) / c, dist.chi2_ppf(0.975, c) / c]

        nis[kind] = {"per_cycle": per, "n": cnt,
                     "windows": _window_figures(per, masks, cycle_band, window_band, "nis")}
    jam = {}
    for key, field in JAM_FIGURES:
        jam[key] = distribution(_col(red, "%s.%s" % (d, field)))
    jam["held_err"] = distribution(_col(red, d + ".held_est") - _col(red, d + ".held_true"))
    prejam = {key: distribution(_col(red, "%s.prejam_%s" % (d, key))) for key in PREJAM_FIGURES}
    return {"states": list(states), "n_runs": n, "per_cycle": per_cycle,
            "nees_band95_state": dist.chi2_band95(n, 1), "groups": groups, "nis": nis,
            "jam": jam, "prejam": prejam,
            "rejected": distribution(_col(red, d + ".rejected"))}


def _probabilities(red, designs):
    ok = np.array([st == "ok" for _, st, _ in red.statuses], dtype=bool)

    def col(name):
        return _col(red, name)

    def fin(*cols):
        v = ok.copy()
        for c in cols:
            v &= np.isfinite(c)
        return v

    have = set(designs)
    out = {k: None for k in ("A_smallest_peak_abs_dh", "A_smallest_peak_abs_dvz",
                             "A_smallest_both", "C_dvz_above_ins", "C_dh_above_B",
                             "C_dvz_above_B")}
    with np.errstate(invalid="ignore"):
        if {"A", "B", "C"} <= have:
            h = [col(x + ".jam_peak_abs_dh_ft") for x in "ABC"]
            v = [col(x + ".jam_peak_abs_dvz_fps") for x in "ABC"]
            ch = (h[0] < h[1]) & (h[0] < h[2])
            cv = (v[0] < v[1]) & (v[0] < v[2])
            out["A_smallest_peak_abs_dh"] = probability(fin(*h), ch)
            out["A_smallest_peak_abs_dvz"] = probability(fin(*v), cv)
            out["A_smallest_both"] = probability(fin(*h, *v), ch & cv)
        if "C" in have:
            c = col("C.jam_peak_abs_dvz_fps")
            i = col("none.jam_peak_abs_dvz_fps")
            out["C_dvz_above_ins"] = probability(fin(c, i), c > i)
        if {"B", "C"} <= have:
            bh, chh = col("B.jam_peak_abs_dh_ft"), col("C.jam_peak_abs_dh_ft")
            bv, cvv = col("B.jam_peak_abs_dvz_fps"), col("C.jam_peak_abs_dvz_fps")
            out["C_dh_above_B"] = probability(fin(bh, chh), chh > bh)
            out["C_dvz_above_B"] = probability(fin(bv, cvv), cvv > bv)
        if {"A", "D"} <= have:
            for key, field in (("D_dh_below_A", "jam_peak_abs_dh_ft"),
                               ("D_dvz_below_A", "jam_peak_abs_dvz_fps")):
                a, dd = col("A." + field), col("D." + field)
                out[key] = probability(fin(a, dd), dd < a)
    paired = {"C_minus_B_peak_abs_dh_ft": None, "C_minus_B_peak_abs_dvz_fps": None}
    for hi, lo in (("C", "B"), ("D", "A")):
        if {hi, lo} <= have:
            for what, field in (("peak_abs_dh_ft", "jam_peak_abs_dh_ft"),
                                ("peak_abs_dvz_fps", "jam_peak_abs_dvz_fps")):
                diff = col(hi + "." + field) - col(lo + "." + field)
                paired["%s_minus_%s_%s" % (hi, lo, what)] = paired_mean(np.where(ok, diff,
                                                                                 np.nan))
    if {"A", "D"} <= have:
        for what, field in (("peak_abs_dh_ft", "jam_peak_abs_dh_ft"),
                            ("peak_abs_dvz_fps", "jam_peak_abs_dvz_fps")):
            paired["D_over_A_" + what] = quantile_ratios(np.where(ok, col("D." + field), np.nan),
                                                         np.where(ok, col("A." + field), np.nan))
    return out, paired


def quantile_ratios(x, ref):
    """{"median", "p90"}: the ratios of x's median and 90th percentile to ref's (finite
    values of each; None where either has none or ref's is 0): the design-D goals (D's
    peak |dh| and |dvz| in jamming at most 0.8 x A's) read them."""
    out = {}
    dx, dr = distribution(x), distribution(ref)
    for q in ("median", "p90"):
        a, b = dx[q], dr[q]
        out[q] = a / b if a is not None and b is not None and b != 0.0 else None
    return out


def _counts(statuses):
    ok = sum(1 for _, st, _ in statuses if st == "ok")
    return {"requested": len(statuses), "ok": ok, "failed": len(statuses) - ok}


def lin_stats(red, designs):
    """The stats.json entry of one (point, linearization) (red.n_ok > 0), and its cycle
    axis {"t_s", "jammed", "windows", "jam_windows_s", "ft_per_rad_e", "ft_per_rad_n"}
    (the last two: feet per radian of dlon and dlat on the true path at each cycle, from
    the blocks' cycle_ft_per_rad_e / _n)."""
    t = red.cycle["cycle_t_s"]
    masks = window_masks(t, red.cycle["cycle_jammed"], red.windows)
    n = red.n_ok
    out = {"runs": _counts(red.statuses),
           "designs": {d: design_stats(red, d, masks) for d in designs},
           "none": {"states": list(NONE_STATES),
                    "per_cycle": {"rms_err": np.sqrt(red.sums["none.sum_err2"] / n),
                                  "mean_err": red.sums["none.sum_err"] / n},
                    "jam": {"peak_abs_dh_ft": distribution(_col(red, "none.jam_peak_abs_dh_ft")),
                            "peak_abs_dvz_fps":
                                distribution(_col(red, "none.jam_peak_abs_dvz_fps"))}},
           "onset": {k: distribution(_col(red, "onset." + k))
                     for k in ("alt_ft", "e_po_ft", "e_hsf")}}
    out["probabilities"], out["paired"] = _probabilities(red, designs)
    axis = {"t_s": t, "jammed": red.cycle["cycle_jammed"],
            "windows": {k: v[1] for k, v in masks.items()},
            "jam_windows_s": [[float(a), float(b)] for a, b in red.windows["jam"]],
            "ft_per_rad_e": red.cycle["cycle_ft_per_rad_e"],
            "ft_per_rad_n": red.cycle["cycle_ft_per_rad_n"]}
    return out, axis


def first_errors(statuses_lists):
    """The first MAX_ERRORS distinct failure messages, in plan order."""
    seen = []
    for statuses in statuses_lists:
        for _, st, err in statuses:
            if st != "ok" and err not in seen:
                seen.append(err)
                if len(seen) == MAX_ERRORS:
                    return seen
    return seen


# ---------------------------------------------------------------- the text form

def _num(x):
    if isinstance(x, (bool, np.bool_)):
        return "true" if x else "false"
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    x = float(x)
    if not math.isfinite(x):
        return "null"
    return "%.9g" % x


def _str(s):
    import json
    return json.dumps(s, ensure_ascii=True)


def _emit(obj, level, out):
    pad = "\n" + " " * (level + 1)
    if isinstance(obj, np.ndarray):
        obj = obj.tolist()
    if isinstance(obj, dict):
        if not obj:
            out.append("{}")
            return
        out.append("{")
        for i, k in enumerate(sorted(obj)):
            out.append(("," if i else "") + pad + _str(str(k)) + ": ")
            _emit(obj[k], level + 1, out)
        out.append("\n" + " " * level + "}")
    elif isinstance(obj, (list, tuple)):
        if not obj:
            out.append("[]")
            return
        out.append("[")
        for i, v in enumerate(obj):
            out.append(("," if i else "") + pad)
            _emit(v, level + 1, out)
        out.append("\n" + " " * level + "]")
    elif obj is None:
        out.append("null")
    elif isinstance(obj, str):
        out.append(_str(obj))
    else:
        out.append(_num(obj))


def dumps(stats):
    """stats as stats.json's JSON text (9 significant digits, null for NaN/inf, sorted
    keys, indent 1), ending in a newline."""
    out = []
    _emit(stats, 0, out)
    return "".join(out) + "\n"
