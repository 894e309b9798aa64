"""The report's case: igi's mission figures beside AFAL-TR-77-208's, the findings and
their criteria, the diagnostics behind docs/deviations.md (the library of tools/report.py;
its command line is igi.report.cli)."""

import csv
import datetime
import math
import os

import numpy as np

from igi import scenario as scn
from igi.common import read_csv
from igi.reference import filter_ref as ref

# WGS-84 as host_sim/sim_types.h writes it (SIM_WGS84_A_FT, the same double), feet.  The
# scenario dump does not carry the ellipsoid (its constants are g, micro-g and the sphere
# of Tables 2-2/2-3); g and micro-g are taken from the dump (scenario_constants).
WGS84_A_FT = 6378137.0 * (1.0 / 0.3048)
WGS84_F = 1.0 / 298.257223563
WGS84_E2 = WGS84_F * (2.0 - WGS84_F)
ARCSEC = math.pi / 180.0 / 3600.0
# The end of the early window, the report's "before 300 s" (Section 4.2): a figure of the
# report's own, host_sim/mission_stats.c MIS_EARLY_END_S, not a scenario window.
EARLY_END_S = 300.0

# The report's numbers (docs/spec/results.md section 1; Section IV and V of the report).
REPORT = {
    "jam_peak_abs_dh_ft": {"A": "~400", "B": "680", "C": "885", "none": "> 1000"},
    "jam_min_dh_ft": {"A": "", "B": "-340", "C": "-885", "none": ""},
    "jam_max_dh_ft": {"A": "~400", "B": "+680", "C": "+770", "none": ""},
    "jam_peak_abs_dvz_fps": {"A": "<= ~2", "B": "~3", "C": "> 4", "none": "3 and 4 (peaks)"},
    "prejam_sigma_east_ft": "10-12",
    "prejam_sigma_north_ft": "10-12",
    "prejam_mean_north_ft": {"legacy": "~20", "best_estimate": "~0 (the proposed fix)"},
    "prejam_rms_dh_ft": "~2x horizontal",
    "prejam_mean_err_eps_e_arcsec": "-44 (Eq. 4-5)",
    "prejam_mean_err_eps_n_arcsec": "+46 (Eq. 4-6)",
    "early_rms_dve_fps": "~0.2 (before 300 s)",
    "held_e_bh_ft": "1466",
    "held_e_seff": "0.079",
    "held_e_hsf_err": "< 0.01",
    "jam_end_sigma_e_hsf": "~0.02",
    "dh0_ft": "1303 (Eq. 2-17)",
    "da0_fps2": "1.38e-2 printed (Eq. 2-18 gives 1.32e-2)",
    "table_4_1_err_1000_ft": "393",
}

# Table 4-1 of the report: time, true e_po, filter A estimate, error (ft).
REPORT_TABLE_4_1 = [(700, 785, 795, -10), (800, 914, 752, 162), (900, 1084, 711, 370),
                    (1000, 1067, 673, 393), (1100, 989, 636, 353)]

# Design D is igi's fourth vertical channel, not one of the report's (docs/design_d.md):
# wherever it stands beside A, B, C it is marked so, and the report has no number for it.
D_LABEL = "D (igi's design, not the report's)"
D_REPORT = "- (igi's design)"


def table_designs(s):
    """The designs of a table: the report's A, B, C, then D when the run flew it."""
    return ["A", "B", "C"] + (["D"] if "D" in s else [])


def table_header(designs):
    """The header of build_table's rows for those designs."""
    return (["quantity"] + [D_LABEL if d == "D" else d for d in designs]
            + ["none", "report"])


ROWS = [
    # (label, key, where: "design" per A/B/C(/none), "single" a design-independent figure)
    ("altitude error in jamming, peak |dh| (ft)", "jam_peak_abs_dh_ft", "design+none"),
    ("altitude error in jamming, min (ft)", "jam_min_dh_ft", "design+none"),
    ("altitude error in jamming, max (ft)", "jam_max_dh_ft", "design+none"),
    ("vertical velocity error in jamming, peak |dvz| (ft/s)", "jam_peak_abs_dvz_fps",
     "design+none"),
    ("east position 1-sigma, 100 s..jam (ft)", "prejam_sigma_east_ft", "design"),
    ("north position 1-sigma, 100 s..jam (ft)", "prejam_sigma_north_ft", "design"),
    ("east position error rms, 100 s..jam (ft)", "prejam_rms_east_ft", "design"),
    ("north position error rms, 100 s..jam (ft)", "prejam_rms_north_ft", "design"),
    ("north position error mean, 100 s..jam (ft)", "prejam_mean_north_ft", "design"),
    ("altitude error rms, 100 s..jam (ft)", "prejam_rms_dh_ft", "design"),
    ("east attitude error mean, 100 s..jam (arc sec)", "prejam_mean_err_eps_e_arcsec",
     "design"),
    ("north attitude error mean, 100 s..jam (arc sec)", "prejam_mean_err_eps_n_arcsec",
     "design"),
    ("east velocity error rms, 100-300 s (ft/s)", "early_rms_dve_fps", "design"),
]


def fmt(v, nd=None):
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (float, np.floating)):
        v = float(v)
        if math.isnan(v):
            return "-"
        if nd is not None:
            return "%.*f" % (nd, v)
        a = abs(v)
        if a != 0.0 and (a < 0.01 or a >= 1e5):
            return "%.3g" % v
        if a < 1.0:
            return "%.4f" % v
        return "%.1f" % v
    return str(v)


def scenario_constants(sc):
    """(g, one micro-g) in ft/s^2 from an igi.scenario.load() dump: igi-sim's SIM_G_FPS2
    and SIM_UG_FPS2, the values its flight used."""
    c = sc["constants"]
    return float(c["g_fps2"]), float(c["ug_fps2"])


def stats_windows(sc):
    """The statistics windows of an igi.scenario.load() dump (docs/scenario.md
    `statistics`), as the mission takes them: (pre-jamming start s, altitude-minimum start s,
    Table 4-1 times s).  summary.json does not say them."""
    st = sc["statistics"]
    return (float(st["pre_jamming_start_s"]), float(st["altitude_minimum_after_s"]),
            [float(t) for t in st["report_times_s"]])


def _s(t):
    """A window time in a label: '100' for 100.0."""
    return "%g" % t


def read_runs(out_dir):
    runs = {}
    for d in "ABCD":
        p = os.path.join(out_dir, "run_%s.csv" % d)
        if os.path.exists(p):
            runs[d] = read_csv(p)
    return runs


def report_value(key, d, lin):
    r = REPORT.get(key, "")
    if isinstance(r, dict):
        if key == "prejam_mean_north_ft":
            return r.get(lin, "")
        return r.get(d, "")
    return r


def _window_label(label, t_pre):
    """A ROWS label with the pre-jamming window's start t_pre (s; None: not known, no igi-sim
    to read the scenario with) in place of the default 100 s."""
    if t_pre is None:
        return label.replace("100 s..jam", "pre-jamming window").replace("100-300 s",
                                                                        "pre-jamming..300 s")
    return label.replace("100 s..jam", "%s s..jam" % _s(t_pre)).replace(
        "100-300 s", "%s-300 s" % _s(t_pre))


def build_table(s, other=None, t_pre=None):
    """Rows of (quantity, A, B, C[, D], none, report) (table_header(table_designs(s))); t_pre
    the start of the pre-jamming window (stats_windows() of the scenario; None when not
    known).  D, when the run flew it, has its own column and no report number."""
    lin = s.get("linearization", "?")
    cols = table_designs(s)
    designs = [d for d in cols if d in s]

    def row(label, per_design, none, rep):
        return [label] + [per_design.get(d, "") for d in cols] + [none, rep]

    table = []
    for label, key, where in ROWS:
        vals = {d: s[d].get(key) for d in designs}
        none = s["none"].get(key) if where == "design+none" else None
        if key in ("jam_peak_abs_dh_ft", "jam_peak_abs_dvz_fps", "jam_min_dh_ft",
                   "jam_max_dh_ft"):
            rep = "; ".join("%s %s" % (d, report_value(key, d, lin))
                            for d in ["A", "B", "C", "none"] if report_value(key, d, lin))
        else:
            rep = report_value(key, "A", lin)
        label = _window_label(label, t_pre)
        table.append([label + " [%s]" % lin if key == "prejam_mean_north_ft" else label,
                      *[fmt(vals.get(d)) for d in cols], fmt(none), rep])
        if key == "prejam_mean_north_ft" and other is not None:
            olin = other.get("linearization", "?")
            table.append([_window_label("north position error mean, 100 s..jam (ft)", t_pre)
                          + " [%s]" % olin,
                          *[fmt(other.get(d, {}).get(key)) for d in cols], "-",
                          report_value(key, "A", olin)])
    if "A" in s:
        a = s["A"]
        err = a.get("held_e_hsf")
        table.append(row("A: scale factor held in jamming (true 0.03 - estimate)", {"A": fmt(
            0.03 - err if isinstance(err, float) else None)}, "", REPORT["held_e_hsf_err"]))
        table.append(row("A: scale factor 1-sigma at the end of jamming",
                         {"A": fmt(a.get("jam_end_sigma_e_hsf"))}, "",
                         REPORT["jam_end_sigma_e_hsf"]))
        t41 = {int(round(e["t_s"])): e for e in a.get("table_4_1", [])}
        if 1000 in t41:
            table.append(row("A: Table 4-1 bias error at 1000 s (ft)",
                             {"A": fmt(t41[1000]["err_ft"])}, "",
                             REPORT["table_4_1_err_1000_ft"]))
    if "B" in s:
        table.append(row("B: e_bh held in jamming (ft)", {"B": fmt(s["B"].get("held_e_bh_ft"))},
                         "", REPORT["held_e_bh_ft"]))
    if "C" in s:
        table.append(row("C: e_seff held in jamming", {"C": fmt(s["C"].get("held_e_seff"))}, "",
                         REPORT["held_e_seff"]))
    table.append(row("dh(0) (ft)", {}, fmt(s["none"].get("dh0_ft")), REPORT["dh0_ft"]))
    table.append(row("delta a_hat(0) (ft/s^2)", {}, fmt(s["none"].get("da0_fps2")),
                     REPORT["da0_fps2"]))
    for d in designs:
        f = s[d].get("frac_within_1sigma", {})
        groups = ["position", "velocity", "attitude", "clock", "altimeter"]
        if d == "D" and "accelerometer" in f:
            groups.append("accelerometer")
        table.append(row("%s: fraction |error| <= 1 sigma (pos/vel/att/clk/alt%s)"
                         % (d, "/acc" if len(groups) > 5 else ""),
                         {d: "/".join(fmt(f.get(g)) for g in groups)}, "",
                         "~0.68 if consistent"))
    for d in designs:
        table.append(row("%s: measurements rejected by the gate" % d,
                         {d: fmt(s[d].get("rejected_measurements"))}, "", "0 (no gate)"))
    return table


# --------------------------------------------------------------------------------------
# The report's findings, with numeric criteria (shared with tools/seed_study.py)

COINCIDE_TOL = 0.10        # (a): pre-jam rms of A, B, C within 10 % of each other
SIGMA_BAND_FT = (10.0, 12.0)   # (b): the report's "ten to twelve feet"
BIAS_BAND_FT = (10.0, 40.0)    # (c): "about twenty feet": within a factor of two
BIAS_REMOVED_FRAC = 0.25       # (c): best_estimate leaves at most a quarter of it

FINDINGS = [
    ("a", "before jamming A, B, C nearly coincide (pre-jam rms dh, east, north within 10 %)"),
    ("b", "horizontal 1-sigma before jamming within 10-12 ft (east and north, design A)"),
    ("c", "legacy north bias 10-40 ft, best_estimate leaves <= 1/4 of it (design A)"),
    ("d", "jamming: peak |dh| A < B < C"),
    ("e", "jamming: peak |dvz| A < B < C"),
    ("f", "jamming: C's peak |dvz| exceeds the unaided INS's"),
]


def _num(s, d, k):
    v = s.get(d, {}).get(k)
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else None


def spread(vals):
    """(max - min) / min of positive values, None if any is missing."""
    if any(v is None for v in vals) or min(vals) <= 0.0:
        return None
    return (max(vals) - min(vals)) / min(vals)


def findings(s, s_legacy=None, s_best=None):
    """The report's findings on one run: dict key -> (holds True/False/None, detail str).

    s is the run judged for (a), (b), (d)-(f); (c) needs the legacy and best_estimate
    runs of the same seed (s_legacy, s_best; None: taken from s when it is that one)."""
    out = {}
    spreads = {k: spread([_num(s, d, k) for d in "ABC"])
               for k in ("prejam_rms_dh_ft", "prejam_rms_east_ft", "prejam_rms_north_ft")}
    ok = None if any(v is None for v in spreads.values()) else \
        all(v <= COINCIDE_TOL for v in spreads.values())
    out["a"] = (ok, "spread dh/E/N %s %%" % "/".join(
        "-" if v is None else "%.1f" % (100 * v) for v in spreads.values()))
    se, sn = _num(s, "A", "prejam_sigma_east_ft"), _num(s, "A", "prejam_sigma_north_ft")
    ok = None if se is None or sn is None else \
        all(SIGMA_BAND_FT[0] <= v <= SIGMA_BAND_FT[1] for v in (se, sn))
    out["b"] = (ok, "1-sigma E %s N %s ft" % (fmt(se, 1), fmt(sn, 1)))
    lin = s.get("linearization")
    sl = s_legacy if s_legacy is not None else (s if lin == "legacy" else None)
    sb = s_best if s_best is not None else (s if lin == "best_estimate" else None)
    ml = _num(sl, "A", "prejam_mean_north_ft") if sl else None
    mb = _num(sb, "A", "prejam_mean_north_ft") if sb else None
    if ml is None or mb is None:
        ok = None
    else:
        ok = (BIAS_BAND_FT[0] <= abs(ml) <= BIAS_BAND_FT[1]
              and abs(mb) <= BIAS_REMOVED_FRAC * abs(ml))
    out["c"] = (ok, "mean N legacy %s, best_estimate %s ft" % (fmt(ml, 1), fmt(mb, 1)))
    dh = [_num(s, d, "jam_peak_abs_dh_ft") for d in "ABC"]
    dv = [_num(s, d, "jam_peak_abs_dvz_fps") for d in "ABC"]
    nv = _num(s, "none", "jam_peak_abs_dvz_fps")
    out["d"] = (None if None in dh else dh[0] < dh[1] < dh[2],
                "A %s B %s C %s ft" % tuple(fmt(v, 0) for v in dh))
    out["e"] = (None if None in dv else dv[0] < dv[1] < dv[2],
                "A %s B %s C %s ft/s" % tuple(fmt(v, 2) for v in dv))
    out["f"] = (None if dv[2] is None or nv is None else dv[2] > nv,
                "C %s INS %s ft/s" % (fmt(dv[2], 2), fmt(nv, 2)))
    return out


def holds_word(ok):
    return {True: "holds", False: "does NOT hold", None: "n/a"}[ok]


# --------------------------------------------------------------------------------------
# Figures of the report's case computed from the CSV files (beyond summary.json)

def radii(lat_rad):
    w = 1.0 - WGS84_E2 * np.sin(lat_rad) ** 2
    rn = WGS84_A_FT / np.sqrt(w)
    return rn * (1.0 - WGS84_E2) / w, rn          # meridian, prime vertical


def _rows(r, t0, t1, after=None, jam=False, j1=None):
    t = r["t_s"]
    m = (t >= t0 - 1e-6) & (t < t1 - 1e-6)
    if jam and j1 is not None:
        m = m | ((np.abs(t - j1) < 1e-6) & (r["after_update"] == 0))
    if after is not None:
        m = m & (r["after_update"] == after)
    return m


def _at(r, t, after=1):
    k = np.where((np.abs(r["t_s"] - t) < 1e-6) & (r["after_update"] == after))[0]
    return int(k[0]) if len(k) else None


def case_figures(out_dir, s, sc, runs=None):
    """Every docs/spec/results.md section 1 figure of one --design all run (summary.json,
    run_*.csv) of the scenario sc (igi.scenario.load(), for its statistics windows)."""
    runs = runs if runs is not None else read_runs(out_dir)
    m = s.get("mission", {})
    j0, j1 = m.get("jam_start_s"), m.get("jam_end_s")
    t_pre, _, report_times = stats_windows(sc)
    fig = {"linearization": s.get("linearization"), "seed": s.get("seed"),
           "none": dict(s.get("none", {})), "mission": m,
           "windows": {"pre_jamming_start_s": t_pre, "report_times_s": report_times}}
    for d, r in runs.items():
        try:
            fig[d] = _run_figures(d, r, s, t_pre, j0, j1)
        except (KeyError, ValueError, IndexError):
            if d != "D":
                raise
            # igi's design D: its run lacks a column the report's figures read; its
            # summary.json figures stand alone
            fig[d] = dict(s.get(d, {}))
    return fig


def _run_figures(d, r, s, t_pre, j0, j1):
    """case_figures' figures of design d from its run CSV r and summary.json s."""
    f = dict(s.get(d, {}))
    pre = _rows(r, t_pre, j0, after=1)
    man = _rows(r, EARLY_END_S, j0, after=1)
    jam = _rows(r, j0, j1, jam=True, j1=j1)
    f["peak_abs_dve_300_jam_fps"] = float(np.max(np.abs(r["err_dve_fps"][man])))
    f["peak_abs_dvn_300_jam_fps"] = float(np.max(np.abs(r["err_dvn_fps"][man])))
    f["jam_peak_abs_dve_fps"] = float(np.max(np.abs(r["err_dve_fps"][jam])))
    f["jam_peak_abs_dvn_fps"] = float(np.max(np.abs(r["err_dvn_fps"][jam])))
    f["ins_jam_swing_dve_fps"] = float(np.ptp(r["ins_dve_fps"][jam]))
    f["prejam_corr_dtu_dh"] = float(np.corrcoef(r["err_dtu_ft"][pre],
                                                r["err_dh_ft"][pre])[0, 1])
    f["prejam_ratio_sigma_dh_horiz"] = float(
        np.mean(r["sig_dh_ft"][pre]) /
        np.mean(0.5 * (r["sig_dlon_ft"][pre] + r["sig_dlat_ft"][pre])))
    i300 = _at(r, EARLY_END_S, after=1)
    f["sigma_eps_e_300_arcsec"] = float(r["sig_eps_e_arcsec"][i300])
    f["max_sigma_eps_e_300_jam_arcsec"] = float(np.max(r["sig_eps_e_arcsec"][man]))
    f["gyro_sigma_end_over_start"] = {
        g: float(r["sig_%s_deg_hr" % g][-1] / r["sig_%s_deg_hr" % g][0])
        for g in ("dxf", "dyf", "dzf")}
    f["jam_peak_abs_dh_t_s"] = float(r["t_s"][jam][np.argmax(np.abs(r["err_dh_ft"][jam]))])
    f["jam_min_dh_t_s"] = float(r["t_s"][jam][np.argmin(r["err_dh_ft"][jam])])
    f["jam_max_dh_t_s"] = float(r["t_s"][jam][np.argmax(r["err_dh_ft"][jam])])
    i0 = _at(r, j0, after=0)
    if d == "A":
        f["held_err_e_hsf"] = float(r["err_e_hsf_1"][i0])
        f["jam_max_abs_err_e_hsf"] = float(np.max(np.abs(r["err_e_hsf_1"][jam])))
        f["jam_sigma_e_hsf_range"] = [float(np.min(r["sig_e_hsf_1"][jam])),
                                      float(np.max(r["sig_e_hsf_1"][jam]))]
        lo = _rows(r, EARLY_END_S, j0, after=1)
        f["min_sigma_e_po_300_jam_ft"] = float(np.min(r["sig_e_po_ft"][lo]))
        f["held_err_e_po_ft"] = float(r["err_e_po_ft"][i0])
        f["jam_sigma_dh_at_peak_ft"] = float(
            r["sig_dh_ft"][jam][np.argmax(np.abs(r["err_dh_ft"][jam]))])
    if d == "B":
        f["true_e_bh_at_onset_ft"] = float(r["true_e_bh_ft"][i0])
        f["true_e_bh_full_at_onset_ft"] = float(r["true_e_bh_full_ft"][i0])
    if d == "C":
        f["true_e_seff_at_onset"] = float(r["true_e_seff_1"][i0])
        f["true_e_seff_full_at_onset"] = float(r["true_e_seff_full_1"][i0])
    return f


def _cell_range(f, d):
    return "%s .. %s (peak %s)" % (fmt(f[d]["jam_min_dh_ft"], 0), fmt(f[d]["jam_max_dh_ft"], 0),
                                   fmt(f[d]["jam_peak_abs_dh_ft"], 0))


def case_table_rows(fl, fb):
    """(quantity, design, report, igi legacy, igi best_estimate) for the report's case."""
    rows = []
    win = fl["windows"]
    designs = table_designs(fl)       # A, B, C, and igi's D when the run flew it
    pre = _s(win["pre_jamming_start_s"])        # the pre-jamming window: pre s .. jam

    def both(label, d, rep, fun):
        def one(f):
            try:
                return fun(f)
            except (KeyError, TypeError, IndexError):
                return "-"
        if d == "D":                  # igi's design: no report number
            d, rep = D_LABEL, D_REPORT
        rows.append((label, d, rep, one(fl), one(fb) if fb else "-"))

    rep_dh = {"A": "peak ~400", "B": "-340 .. +680", "C": "+770 .. -885",
              "none": "follows the baro error (> 1000)"}
    for d in designs:
        both("altitude error in jamming, min .. max (ft)", d, rep_dh.get(d, D_REPORT),
             lambda f, d=d: _cell_range(f, d))
    both("altitude error in jamming, min .. max (ft)", "INS", rep_dh["none"],
         lambda f: "%s .. %s" % (fmt(f["none"]["jam_min_dh_ft"], 0),
                                 fmt(f["none"]["jam_max_dh_ft"], 0)))
    rep_dv = {"A": "<= ~2", "B": "~3", "C": "> 4", "none": "peaks 3 and 4"}
    for d in designs:
        both("peak vertical velocity error in jamming (ft/s)", d, rep_dv.get(d, D_REPORT),
             lambda f, d=d: fmt(f[d]["jam_peak_abs_dvz_fps"], 2))
    both("peak vertical velocity error in jamming (ft/s)", "INS", rep_dv["none"],
         lambda f: fmt(f["none"]["jam_peak_abs_dvz_fps"], 2))
    both("altimeter state held in jamming", "B", "e_bh = 1466 ft",
         lambda f: "e_bh = %s ft (true e_po+e_hsf h %s, +c_sp v^2 %s)" % (
             fmt(f["B"]["held_e_bh_ft"], 0), fmt(f["B"]["true_e_bh_at_onset_ft"], 0),
             fmt(f["B"]["true_e_bh_full_at_onset_ft"], 0)))
    both("altimeter state held in jamming", "C", "e_seff = 0.079",
         lambda f: "e_seff = %s (true e_po/h+e_hsf %s, full %s)" % (
             fmt(f["C"]["held_e_seff"], 4), fmt(f["C"]["true_e_seff_at_onset"], 4),
             fmt(f["C"]["true_e_seff_full_at_onset"], 4)))
    both("scale-factor error in jamming, max abs (true - est)", "A", "< 0.01",
         lambda f: fmt(f["A"]["jam_max_abs_err_e_hsf"], 4))
    both("scale-factor 1-sigma in jamming (min .. max)", "A", "~0.02",
         lambda f: "%s .. %s" % tuple(fmt(v, 4) for v in f["A"]["jam_sigma_e_hsf_range"]))
    both("altimeter-bias 1-sigma, lowest 300 s .. jam (ft)", "A", "~200",
         lambda f: fmt(f["A"]["min_sigma_e_po_300_jam_ft"], 0))
    for d in designs:
        both("east / north position 1-sigma, %s s .. jam (ft)" % pre, d, "10-12",
             lambda f, d=d: "%s / %s" % (fmt(f[d]["prejam_sigma_east_ft"], 1),
                                         fmt(f[d]["prejam_sigma_north_ft"], 1)))
    for d in designs:
        both("north position error mean, %s s .. jam (ft)" % pre, d,
             "~20 legacy; ~0 best_estimate",
             lambda f, d=d: fmt(f[d]["prejam_mean_north_ft"], 1))
    both("east position error mean, %s s .. jam (ft)" % pre, "A", "(no east bias)",
         lambda f: fmt(f["A"]["prejam_mean_east_ft"], 1))
    both("altitude / horizontal 1-sigma, %s s .. jam" % pre, "A", "~2",
         lambda f: fmt(f["A"]["prejam_ratio_sigma_dh_horiz"], 2))
    both("east / north velocity error rms, %s-300 s (ft/s)" % pre, "A", "~0.2",
         lambda f: "%s / %s" % (fmt(f["A"]["early_rms_dve_fps"], 3),
                                fmt(f["A"]["early_rms_dvn_fps"], 3)))
    both("peak east / north velocity error, 300 s .. jam (ft/s)", "A", "east peaks > 1",
         lambda f: "%s / %s" % (fmt(f["A"]["peak_abs_dve_300_jam_fps"], 2),
                                fmt(f["A"]["peak_abs_dvn_300_jam_fps"], 2)))
    both("peak east / north velocity error in jamming (ft/s)", "A", "< 1",
         lambda f: "%s / %s" % (fmt(f["A"]["jam_peak_abs_dve_fps"], 2),
                                fmt(f["A"]["jam_peak_abs_dvn_fps"], 2)))
    both("INS east velocity error swing in jamming (ft/s)", "INS", "> 2",
         lambda f: fmt(f["A"]["ins_jam_swing_dve_fps"], 2))
    for d in designs:
        both("attitude error mean eps_e / eps_n, %s s .. jam (arc sec)" % pre, d,
             "-44 / +46 (Eqs. 4-5, 4-6)",
             lambda f, d=d: "%s / %s" % (fmt(f[d]["prejam_mean_err_eps_e_arcsec"], 1),
                                         fmt(f[d]["prejam_mean_err_eps_n_arcsec"], 1)))
    both("east attitude 1-sigma at 300 s / largest 300 s .. jam (arc sec)", "A",
         "< 10 before the maneuvers, then higher",
         lambda f: "%s / %s" % (fmt(f["A"]["sigma_eps_e_300_arcsec"], 1),
                                fmt(f["A"]["max_sigma_eps_e_300_jam_arcsec"], 1)))
    both("gyro drift 1-sigma, end / start (x, y, z)", "A", "not reduced (~1)",
         lambda f: "%s, %s, %s" % tuple(fmt(f["A"]["gyro_sigma_end_over_start"][g], 3)
                                        for g in ("dxf", "dyf", "dzf")))
    both("correlation of clock-phase and altitude errors, %s s .. jam" % pre, "C",
         "mirrored (sign reversed)", lambda f: fmt(f["C"]["prejam_corr_dtu_dh"], 2))
    t41 = {t: (tr, e, er) for t, tr, e, er in REPORT_TABLE_4_1}
    for t in (int(round(x)) for x in win["report_times_s"]):   # statistics.report_times_s
        rep = "%d / %d / %d" % t41[t] if t in t41 else "- (no report row)"
        both("Table 4-1 at %d s: true e_po / estimate / error (ft)" % t, "A", rep,
             lambda f, t=t: "%s / %s / %s" % tuple(
                 fmt(x[k], 0) for x in f["A"]["table_4_1"] if int(round(x["t_s"])) == t
                 for k in ("true_e_po_ft", "est_e_po_ft", "err_ft")))
    both("INS altitude error at t = 0, Eq. 2-17 (ft)", "INS", "~1300 (1303)",
         lambda f: fmt(f["none"]["dh0_ft"], 1))
    both("INS vertical-acceleration variable at t = 0, Eq. 2-18 (ft/s^2)", "INS",
         "1.38e-2 printed", lambda f: "%.4g" % f["none"]["da0_fps2"])
    for d in designs:
        both("fraction |error| <= 1-sigma: pos / vel / att / clock / alt", d,
             "~0.68 if consistent",
             lambda f, d=d: " / ".join(fmt(f[d]["frac_within_1sigma"][g], 2) for g in (
                 "position", "velocity", "attitude", "clock", "altimeter")))
    both("trajectory as built: altitude at 685 s / lowest in jamming / at 1110 s (ft)",
         "-", "~19,000 / ~4,000 (15,000-ft dive) / highest",
         lambda f: "%s / %s / %s" % (fmt(f["mission"]["alt_at_jam_start_ft"], 0),
                                     fmt(f["mission"]["alt_min_in_jam_ft"], 0),
                                     fmt(f["mission"]["alt_at_jam_end_ft"], 0)))
    return rows


def md_cell(c):
    """A markdown table cell: '|' escaped."""
    return str(c).replace("|", "\\|")


def case_table_md(fl, fb):
    lines = ["| figure | design | report | igi legacy | igi best_estimate |",
             "|---|---|---|---|---|"]
    for r in case_table_rows(fl, fb):
        lines.append("| " + " | ".join(md_cell(c) for c in r) + " |")
    return "\n".join(lines)


# --------------------------------------------------------------------------------------
# Diagnostics behind docs/deviations.md

def dops_from_inputs(path, t0, t1):
    """Mean EDOP, NDOP, VDOP, TDOP, GDOP of the selected sets, t0 <= t < t1, from an
    igi-sim --dump-inputs stream (satellite ECEF + the INS-indicated position)."""
    pos, sats, out = None, {}, []
    with open(path) as fh:
        for line in fh:
            p = line.split()
            if not p:
                continue
            if p[0] == "ins":
                pos = (float(p[3]), float(p[4]), float(p[5]))
            elif p[0] == "tu":
                sats = {}
            elif p[0] == "pr" and pos is not None:
                sats[p[2]] = np.array([float(x) for x in p[3:6]])
                t = float(p[1])
                if len(sats) == 4 and t0 <= t < t1:
                    lat, lon, h = pos
                    _, rn = radii(lat)
                    r = np.array([(rn + h) * math.cos(lat) * math.cos(lon),
                                  (rn + h) * math.cos(lat) * math.sin(lon),
                                  (rn * (1 - WGS84_E2) + h) * math.sin(lat)])
                    e = np.array([-math.sin(lon), math.cos(lon), 0.0])
                    n = np.array([-math.sin(lat) * math.cos(lon),
                                  -math.sin(lat) * math.sin(lon), math.cos(lat)])
                    u = np.array([math.cos(lat) * math.cos(lon),
                                  math.cos(lat) * math.sin(lon), math.sin(lat)])
                    H = []
                    for sv in sats.values():
                        los = (sv - r) / np.linalg.norm(sv - r)
                        H.append([-los @ e, -los @ n, -los @ u, 1.0])
                    Q = np.linalg.inv(np.array(H).T @ np.array(H))
                    d = np.sqrt(np.diag(Q))
                    out.append([d[0], d[1], d[2], d[3], math.sqrt(np.trace(Q))])
    if not out:
        return None
    mm = np.mean(np.array(out), axis=0)
    return dict(zip(("edop", "ndop", "vdop", "tdop", "gdop"), (float(v) for v in mm), strict=True))


def prr_terms_check(inputs, out_dir, j0, sc, design="A", linearization="legacy"):
    """The numpy reference (tools/igi/reference/filter_ref.py) on the dumped input stream, with
    and without the range-rate position terms (the report's Eq. 3-29 has none): horizontal
    1-sigma and mean / rms errors over sc's pre-jamming window (statistics), against the
    truth of run_<design>.csv."""
    t_pre = stats_windows(sc)[0]
    run = read_csv(os.path.join(out_dir, "run_%s.csv" % design))
    nav = read_csv(os.path.join(out_dir, "nav_none.csv"))
    _, recs = ref.parse_stream(inputs)
    res = {}
    for terms in (1, 0):
        cfg = ref.default_config()
        cfg["prr_position_terms"] = terms
        rows = []

        def cb(k, t, f, phase, rows=rows):
            if phase == "post" and t_pre <= t < j0:
                s = f.sigmas()
                rows.append((t, f.x[ref.DLON], f.x[ref.DLAT], s[ref.DLON], s[ref.DLAT]))
        n_cyc = int(round(j0 / 5.0))
        ref.run(recs, design, linearization, cfg=cfg, max_cycles=n_cyc, on_cycle=cb)
        o = np.array(rows)
        idx = [_at(run, t, 1) for t in o[:, 0]]
        k = _nav_at(nav, o[:, 0])
        lat, h = np.radians(nav["lat_deg"][k]), nav["alt_ft"][k]
        rm, rn = radii(lat)
        jn, je = rm + h, (rn + h) * np.cos(lat)
        en = run["true_dlat_ft"][idx] - o[:, 2] * jn
        ee = run["true_dlon_ft"][idx] - o[:, 1] * je
        res["terms_%s" % ("on" if terms else "off")] = {
            "sigma_east_ft": float(np.mean(o[:, 3] * je)),
            "sigma_north_ft": float(np.mean(o[:, 4] * jn)),
            "mean_east_ft": float(np.mean(ee)), "mean_north_ft": float(np.mean(en)),
            "rms_east_ft": float(np.sqrt(np.mean(ee ** 2))),
            "rms_north_ft": float(np.sqrt(np.mean(en ** 2)))}
    res["design"], res["linearization"] = design, linearization
    return res


def _nav_at(nav, times):
    idx = np.searchsorted(nav["t_s"], np.asarray(times) - 1e-6)
    return np.clip(idx, 0, len(nav["t_s"]) - 1)


def diagnostics(out_dir, s, sc, runs=None, inputs=None, truth=None):
    """The figures behind docs/deviations.md, from one --design all run of the scenario sc
    (igi.scenario.load(): its statistics windows, constants and initial values)."""
    runs = runs if runs is not None else read_runs(out_dir)
    # the diagnostics explain the report's designs: D (igi's) is not among them
    runs = {d: r for d, r in runs.items() if d in "ABC"}
    m = s.get("mission", {})
    j0, j1 = m.get("jam_start_s"), m.get("jam_end_s")
    t_pre = stats_windows(sc)[0]
    dg = {"linearization": s.get("linearization")}
    nav_path = os.path.join(out_dir, "nav_none.csv")
    nav = read_csv(nav_path) if os.path.exists(nav_path) else None
    if inputs and os.path.exists(inputs):
        dg["dop_100_jam"] = dops_from_inputs(inputs, t_pre, j0)
    dg["sat_sets"] = m.get("satellite_sets")
    # legacy north bias: a spherical gradient of radius R_N + h for latitude, where the
    # ellipsoid's is R_M + h: the filter settles at dL_est (R_N+h) = dL (R_M+h), so the
    # error (true - est) is dL_ft (1 - (R_M+h)/(R_N+h)).
    A = runs.get("A")
    if A is not None and nav is not None:
        pre = _rows(A, t_pre, j0, after=1)
        k = _nav_at(nav, A["t_s"][pre])
        lat = np.radians(nav["lat_deg"][k])
        h = nav["alt_ft"][k]
        rm, rn = radii(lat)
        frac = 1.0 - (rm + h) / (rn + h)
        dg["north_bias"] = {
            "radius_excess_pct": float(100.0 * np.mean((rn + h) / (rm + h) - 1.0)),
            "mean_ins_north_error_ft": float(np.mean(A["ins_dlat_ft"][pre])),
            "predicted_legacy_bias_ft": float(np.mean(A["ins_dlat_ft"][pre] * frac)),
            "measured_mean_north_ft": float(np.mean(A["err_dlat_ft"][pre])),
            "measured_mean_east_ft": float(np.mean(A["err_dlon_ft"][pre])),
            "mean_ins_east_error_ft": float(np.mean(A["ins_dlon_ft"][pre])),
        }
    # altitude error of each design in jamming against its baro-model error
    if nav is not None:
        for d, r in runs.items():
            jam = _rows(r, j0, j1, jam=True, j1=j1)
            i0 = _at(r, j0, after=0)
            k = _nav_at(nav, r["t_s"])
            epo, temp = nav["baro_epo_ft"][k], nav["baro_temp_ft"][k]
            sp, lag = nav["baro_sp_ft"][k], nav["baro_lag_ft"][k]
            hh, ehsf = r["alt_ft"], nav["e_hsf"][k]
            pts = {}
            ij = np.where(jam)[0]
            sel = {"peak": ij[np.argmax(np.abs(r["err_dh_ft"][jam]))],
                   "min": ij[np.argmin(r["err_dh_ft"][jam])],
                   "max": ij[np.argmax(r["err_dh_ft"][jam])]}
            i1000 = _at(r, 1000.0, after=0)
            if i1000 is not None and j0 <= 1000.0 < j1:
                sel["t1000"] = i1000
            for name, i in sel.items():
                e = {"t_s": float(r["t_s"][i]), "alt_ft": float(hh[i]),
                     "err_dh_ft": float(r["err_dh_ft"][i]),
                     "delta_h_from_onset_ft": float(hh[i] - hh[i0])}
                if d == "A":
                    e["err_e_po_ft"] = float(r["err_e_po_ft"][i])
                    e["err_e_hsf_times_h_ft"] = float(r["err_e_hsf_1"][i] * hh[i])
                    e["unmodeled_sp_lag_ft"] = float(sp[i] + lag[i])
                    e["baro_model_error_ft"] = float(r["baro_err_ft"][i] - r["est_e_po_ft"][i]
                                                     - r["est_e_hsf_1"][i] * hh[i])
                elif d == "B":
                    e["baro_model_error_ft"] = float(r["baro_err_ft"][i] - r["est_e_bh_ft"][i])
                    e["held_error_at_onset_ft"] = float(r["baro_err_ft"][i0]
                                                        - r["est_e_bh_ft"][i0])
                    e["delta_e_po_ft"] = float(epo[i] - epo[i0])
                    e["e_hsf_delta_h_ft"] = float(temp[i] - temp[i0])
                    e["delta_sp_lag_ft"] = float(sp[i] + lag[i] - sp[i0] - lag[i0])
                else:
                    es = r["est_e_seff_1"][i]
                    e["baro_model_error_ft"] = float(r["baro_err_ft"][i] - es * hh[i])
                    e["held_error_at_onset_ft"] = float(r["baro_err_ft"][i0] - es * hh[i0])
                    e["delta_e_po_ft"] = float(epo[i] - epo[i0])
                    e["scale_mismatch_delta_h_ft"] = float((ehsf[i] - es) * (hh[i] - hh[i0]))
                    e["delta_sp_lag_ft"] = float(sp[i] + lag[i] - sp[i0] - lag[i0])
                pts[name] = e
            dg["jam_%s" % d] = pts
        # e_po and altitude at the onset (docs/spec/results.md section 2)
        k0 = _nav_at(nav, [j0])[0]
        dg["onset"] = {"e_po_ft": float(nav["baro_epo_ft"][k0]),
                       "e_hsf": float(nav["e_hsf"][k0]), "alt_ft": float(nav["alt_ft"][k0]),
                       "sp_ft": float(nav["baro_sp_ft"][k0])}
        # e_po peak as prescribed / drawn in jamming, and its time
        jm = (nav["t_s"] >= j0) & (nav["t_s"] <= j1)
        kk = np.argmax(nav["baro_epo_ft"][jm])
        dg["onset"]["jam_max_e_po_ft"] = float(nav["baro_epo_ft"][jm][kk])
        dg["onset"]["jam_max_e_po_t_s"] = float(nav["t_s"][jm][kk])
        dg["onset"]["alt_at_e_po_max_ft"] = float(nav["alt_ft"][jm][kk])
    if A is not None:
        # the report's decay is over its 700 .. 1100 s rows: only when the scenario's
        # statistics.report_times_s hold both (summary.json's table_4_1 follows them)
        t41 = {int(round(e["t_s"])): e for e in s["A"].get("table_4_1", [])}
        if 700 in t41 and 1100 in t41:
            dg["A_e_po_estimate_decay_700_1100"] = float(t41[1100]["est_e_po_ft"] /
                                                         t41[700]["est_e_po_ft"])
            dg["report_e_po_estimate_decay_700_1100"] = 636.0 / 795.0
    # Eq. 2-18 term by term (from the scenario's initial values)
    try:
        x0 = scn.initial_state(sc)
        g_fps2, r_sphere_ft = sc["constants"]["g_fps2"], sc["constants"]["r_sphere_ft"]
        ug_fps2 = sc["constants"]["ug_fps2"]
        if not any(sc["error_sources"][n]["draw_x0"] for n in ("ABz", "ASFz", "dgz", "e_po")):
            terms = {"ABz": x0["ABz"], "ASFz_g": x0["ASFz"] * g_fps2, "dgz": x0["dgz"],
                     "2g_over_R_dh0": 2.0 * g_fps2 / r_sphere_ft * x0["dh"]}
            tot = sum(terms.values())
            gap = 1.38e-2 - tot
            dg["eq_2_18"] = {
                "terms_fps2": terms, "total_fps2": tot, "printed_fps2": 1.38e-2,
                "gap_fps2": gap, "gap_ug": gap / ug_fps2,
                # the single changes that would close the gap
                "dh0_needed_ft": x0["dh"] + gap / (2.0 * g_fps2 / r_sphere_ft),
                "ASFz_needed_ppm": 1e6 * (x0["ASFz"] + gap / g_fps2),
                "ABz_needed_ug": (x0["ABz"] + gap) / ug_fps2,
                "dgz_needed_ug": (x0["dgz"] + gap) / ug_fps2,
                "total_with_g_32_2": (x0["ABz"] + x0["dgz"]) / g_fps2 * 32.2
                + x0["ASFz"] * 32.2 + 2.0 * 32.2 / r_sphere_ft * x0["dh"],
            }
    except Exception as e:  # a diagnostic, never a failure
        dg["eq_2_18"] = {"error": str(e)}
    # Eqs. 4-5, 4-6 with the truth's error sources, mean over the pre-jamming window
    if truth and os.path.exists(truth):
        tr = read_csv(truth)
        w = (tr["t_s"] >= t_pre) & (tr["t_s"] < j0)
        g, ug = scenario_constants(sc)
        ee = (-tr["ABy"][w] / g - tr["YAx"][w] - tr["dgn"][w] / g) / ARCSEC
        en = (tr["ABx"][w] / g - tr["XAy"][w] + tr["dge"][w] / g) / ARCSEC
        ee0 = (-tr["ABy"][0] / g - tr["YAx"][0] - tr["dgn"][0] / g) / ARCSEC
        en0 = (tr["ABx"][0] / g - tr["XAy"][0] + tr["dge"][0] / g) / ARCSEC
        dg["attitude_bias_pred"] = {
            "eps_e_t0_arcsec": float(ee0), "eps_n_t0_arcsec": float(en0),
            "eps_e_mean_arcsec": float(np.mean(ee)), "eps_n_mean_arcsec": float(np.mean(en)),
            "dge_mean_ug": float(np.mean(tr["dge"][w]) / ug),
            "dgn_mean_ug": float(np.mean(tr["dgn"][w]) / ug)}
        if nav is not None and len(nav["t_s"]) == len(tr["t_s"]):
            # the maneuver-dependent accelerometer errors of Eq. 2-5 that no filter state
            # models (the CIRIS noise stands for them), integrated over the jamming window:
            # velocity error they deliver (ft/s), platform x ~ east, y ~ north (alpha ~ 0)
            jw = (tr["t_s"] >= j0) & (tr["t_s"] < j1)
            dt = float(np.median(np.diff(tr["t_s"])))
            fe, fn = nav["fe_fps2"], nav["fn_fps2"]
            terms = {"XAz_fy_east": tr["XAz"] * fn, "ASFx_fx_east": tr["ASFx"] * fe,
                     "minus_YAz_fx_north": -tr["YAz"] * fe, "ASFy_fy_north": tr["ASFy"] * fn}
            dg["jam_unmodeled_accel_dv_fps"] = {k: float(np.sum(v[jw]) * dt)
                                                for k, v in terms.items()}
            hf = np.hypot(fe, fn)
            k = int(np.argmax(np.where(jw, hf, 0.0)))
            dg["jam_max_horizontal_f"] = {"fps2": float(hf[k]), "t_s": float(tr["t_s"][k])}
    return dg


def diagnostics_md(dl, db, t_pre):
    """A markdown list of the diagnostics (legacy run dl, best_estimate run db or None; t_pre
    the start of the pre-jamming window they were taken over, statistics.pre_jamming_start_s)."""
    L = []
    pre = _s(t_pre)
    dop = dl.get("dop_100_jam")
    if dop:
        L.append("- Geometry of the selected sets, mean %s s .. jam: EDOP %.2f, NDOP %.2f, "
                 "VDOP %.2f, TDOP %.2f, GDOP %.2f (one 4-satellite pseudo-range fix: "
                 "east %.1f ft, north %.1f ft 1-sigma at 20 ft)." % (
                     pre, dop["edop"], dop["ndop"], dop["vdop"], dop["tdop"], dop["gdop"],
                     20 * dop["edop"], 20 * dop["ndop"]))
    sets = dl.get("sat_sets") or []
    if sets:
        L.append("- Satellite sets (t: ids, GDOP): " + "; ".join(
            "%d s: %s, %.2f" % (x["t_s"], "-".join(str(i) for i in x["ids"]), x["gdop"])
            for x in sets) + ".")
    nb = dl.get("north_bias")
    if nb:
        nbb = (db or {}).get("north_bias", {})
        L.append("- Legacy north bias: (R_N+h)/(R_M+h) - 1 = %.3f %% along the path; mean "
                 "INS north error %.0f ft (%s s .. jam); predicted bias %.1f ft; measured "
                 "mean north error %.1f ft legacy, %s ft best_estimate (mean east %.1f / "
                 "%s ft)." % (nb["radius_excess_pct"], nb["mean_ins_north_error_ft"], pre,
                              nb["predicted_legacy_bias_ft"], nb["measured_mean_north_ft"],
                              fmt(nbb.get("measured_mean_north_ft"), 1),
                              nb["measured_mean_east_ft"],
                              fmt(nbb.get("measured_mean_east_ft"), 1)))
    on = dl.get("onset")
    if on:
        L.append("- At the onset of jamming: e_po %.0f ft, e_hsf %.4f, h %.0f ft, e_hsf h %.0f "
                 "ft, c_sp v^2 %.0f ft; e_po's largest value in jamming %.0f ft at %.0f s, "
                 "with the aircraft at %.0f ft." % (
                     on["e_po_ft"], on["e_hsf"], on["alt_ft"], on["e_hsf"] * on["alt_ft"],
                     on["sp_ft"], on["jam_max_e_po_ft"], on["jam_max_e_po_t_s"],
                     on["alt_at_e_po_max_ft"]))
    ja = dl.get("jam_A")
    if ja:
        for nm in ("peak", "t1000"):
            if nm in ja:
                e = ja[nm]
                L.append("- A at %.0f s (%s): dh error %.0f ft = e_po error %.0f + e_hsf error "
                         "x h %.0f + unmodeled c_sp v^2 - tau_b v_z %.0f (sum %.0f; the rest, "
                         "%.0f, is the lag of the vertical loop); h %.0f ft." % (
                             e["t_s"], "A's peak" if nm == "peak" else "Table 4-1 row",
                             e["err_dh_ft"], e["err_e_po_ft"], e["err_e_hsf_times_h_ft"],
                             e["unmodeled_sp_lag_ft"], e["err_e_po_ft"]
                             + e["err_e_hsf_times_h_ft"] + e["unmodeled_sp_lag_ft"],
                             e["err_dh_ft"] - e["baro_model_error_ft"], e["alt_ft"]))
    if "A_e_po_estimate_decay_700_1100" in dl:
        L.append("- A's held e_po estimate, 1100 s / 700 s: %.3f (report %.3f): the Markov "
                 "decay of Eqs. 3-9, 3-10 over the same path length." % (
                     dl["A_e_po_estimate_decay_700_1100"],
                     dl["report_e_po_estimate_decay_700_1100"]))
    for d, key in (("B", "e_hsf_delta_h_ft"), ("C", "scale_mismatch_delta_h_ft")):
        jd = dl.get("jam_%s" % d)
        if not jd:
            continue
        for nm in ("min", "max"):
            e = jd[nm]
            L.append("- %s %s at %.0f s: dh error %.0f ft; its baro-model error %.0f = held "
                     "error at onset %.0f + change of e_po %.0f + %s %.0f + change of c_sp v^2 "
                     "- tau_b v_z %.0f; h %.0f ft (%+.0f from onset)." % (
                         d, nm, e["t_s"], e["err_dh_ft"], e["baro_model_error_ft"],
                         e["held_error_at_onset_ft"], e["delta_e_po_ft"],
                         "e_hsf x dh" if d == "B" else "(e_hsf - e_seff) x dh", e[key],
                         e["delta_sp_lag_ft"], e["alt_ft"], e["delta_h_from_onset_ft"]))
    q = dl.get("eq_2_18")
    if q and "terms_fps2" in q:
        t = q["terms_fps2"]
        L.append("- Eq. 2-18: ABz %.4e + ASFz g %.4e + dgz %.4e + (2g/R) dh(0) %.4e = %.4e "
                 "ft/s^2; printed 1.38e-2 is %.2e (%.1f ug) more.  Any one of: dh(0) = %.0f ft, "
                 "ASFz = %.0f ppm, ABz = %.0f ug, dgz = %.0f ug would give it; g = 32.2 gives "
                 "%.4e." % (t["ABz"], t["ASFz_g"], t["dgz"], t["2g_over_R_dh0"], q["total_fps2"],
                            q["gap_fps2"], q["gap_ug"], q["dh0_needed_ft"],
                            q["ASFz_needed_ppm"], q["ABz_needed_ug"], q["dgz_needed_ug"],
                            q["total_with_g_32_2"]))
    ab = dl.get("attitude_bias_pred")
    if ab:
        L.append("- Eqs. 4-5, 4-6 with the truth's sources: at t = 0 eps_e %.1f, eps_n %.1f "
                 "arc sec; averaged over %s s .. jam %.1f, %.1f (mean dge %.1f ug, dgn %.1f "
                 "ug: the deflections are Markov in distance, 10 n.mi.)." % (
                     ab["eps_e_t0_arcsec"], ab["eps_n_t0_arcsec"], pre, ab["eps_e_mean_arcsec"],
                     ab["eps_n_mean_arcsec"], ab["dge_mean_ug"], ab["dgn_mean_ug"]))
    pc = dl.get("prr_terms_check")
    if pc:
        on, off = pc["terms_on"], pc["terms_off"]
        L.append("- Range-rate position terms (numpy reference, design %s, %s, %s s .. jam): "
                 "with them 1-sigma E/N %.2f/%.2f ft, mean error E/N %.1f/%.1f ft, rms "
                 "%.1f/%.1f; without them (the report's Eq. 3-29) %.2f/%.2f, %.1f/%.1f, "
                 "%.1f/%.1f." % (pc["design"], pc["linearization"], pre, on["sigma_east_ft"],
                                 on["sigma_north_ft"], on["mean_east_ft"], on["mean_north_ft"],
                                 on["rms_east_ft"], on["rms_north_ft"], off["sigma_east_ft"],
                                 off["sigma_north_ft"], off["mean_east_ft"],
                                 off["mean_north_ft"], off["rms_east_ft"],
                                 off["rms_north_ft"]))
    ua = dl.get("jam_unmodeled_accel_dv_fps")
    if ua:
        mf = dl["jam_max_horizontal_f"]
        L.append("- Unmodeled accelerometer terms integrated over the jamming window: east "
                 "XAz f_y %.2f + ASFx f_x %.2f ft/s, north -YAz f_x %.2f + ASFy f_y %.2f ft/s "
                 "(largest horizontal specific force %.1f ft/s^2 at %.0f s)." % (
                     ua["XAz_fy_east"], ua["ASFx_fx_east"], ua["minus_YAz_fx_north"],
                     ua["ASFy_fy_north"], mf["fps2"], mf["t_s"]))
    return "\n".join(L)


def fragment_header(command):
    return ("<!-- generated by `%s` on %s; do not edit by hand -->" % (
        command, datetime.date.today().isoformat()))


def case_fragment(fl, fb, dl, db, command):
    """The report's-case part of the docs/results.md fragment."""
    return "\n\n".join([
        fragment_header(command),
        "### The report's case (`f4_mission.yaml`, seed %s, gate off)" % fl.get("seed"),
        case_table_md(fl, fb),
        "#### Diagnostics (docs/deviations.md)",
        diagnostics_md(dl, db, fl["windows"]["pre_jamming_start_s"])]) + "\n"


# --------------------------------------------------------------------------------------

def _header_of(table):
    """The header of build_table's rows, from their width (6: A, B, C; 7: and D)."""
    return table_header(["A", "B", "C"] + (["D"] if table and len(table[0]) == 7 else []))


def print_table(table, title, fh=None):
    head = _header_of(table)
    widths = [max(len(str(r[i])) for r in table + [head]) for i in range(len(head))]
    lines = [title, "  ".join(h.ljust(w) for h, w in zip(head, widths, strict=True)),
             "  ".join("-" * w for w in widths)]
    for r in table:
        lines.append("  ".join(str(c).ljust(w) for c, w in zip(r, widths, strict=True)))
    text = "\n".join(lines)
    print(text)
    return text


def write_table_files(out, table, fnd, title):
    with open(os.path.join(out, "report_table.csv"), "w", newline="") as fh:
        w = csv.writer(fh)
        head = _header_of(table)
        w.writerow(head)
        w.writerows(table)
    with open(os.path.join(out, "report_table.md"), "w") as fh:
        fh.write("# %s\n\n" % title)
        fh.write("| %s |\n|%s|\n" % (" | ".join(head), "|".join("---" for _ in head)))
        for r in table:
            fh.write("| " + " | ".join(md_cell(c) for c in r) + " |\n")
        fh.write("\n## The report's findings on this run\n\n")
        for key, label in FINDINGS:
            ok, det = fnd[key]
            fh.write("- (%s) %s: %s (%s)\n" % (key, label, holds_word(ok), det))
