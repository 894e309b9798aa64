"""Figures 4-1 to 4-16 and Table 4-1 of AFAL-TR-77-208 (Section IV) from an igi-sim run.

    python3 tools/plot_filter.py --out DIR [--fig-dir DIR]

Reads DIR/run_A.csv, run_B.csv, run_C.csv, run_D.csv (whichever exist; igi-sim --design
all writes the four) and DIR/summary.json, and writes PNG files fig_4_NN_*.png plus
table_4_1.png and table_4_1.csv; with design D also fig_D_01_filter_D_states.png.

Design D is igi's fourth vertical channel, not the report's (docs/design_d.md): where the
report compares its designs D is drawn beside them in its own colour, labelled
"D (igi's design, not the report's)"; the figures of one named design stay the report's,
and D's own states (e_po, e_hsf, c_sp, ab_x, ab_y) have a figure of their own.

Each curve is the estimation error (true minus estimated, docs/results.md) at every 5-s
filter cycle, before and after the measurement update (the rows alternate, so the curve
shows the update's jump), with the filter's +-1 sigma.  Where the report compares the
designs (Figures 4-6, 4-7, 4-11 to 4-15) the three are drawn together, each with its own
+-1 sigma (dashed); the y scale fits the curves after the first 30 s (the initial
transient, 1 n.mi. of position error at the first cycle, is left off scale); elsewhere
the design the report names (A for 4-1 to 4-5 and 4-8, B for 4-9, C for 4-10 and 4-16),
with the others faint for reference.  The report's figures are
missing from its text: these are drawn from its descriptions (Section IV), not traced.
"""

import argparse
import csv
import json
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from igi.common import read_csv

# summary.json's jamming window and the PNG writer of Section II
from igi.plots.ins import finish, jam_window

COLORS = {"A": "tab:blue", "B": "tab:orange", "C": "tab:green", "D": "tab:red"}
D_LABEL = "D (igi's design, not the report's)"


def name(d):
    """A design's name in a legend: D marked as igi's, not the report's."""
    return D_LABEL if d == "D" else d

# Table 4-1 of the report: time, true e_po, filter A estimate, error (ft).
REPORT_TABLE_4_1 = [(700, 785, 795, -10), (800, 914, 752, 162), (900, 1084, 711, 370),
                    (1000, 1067, 673, 393), (1100, 989, 636, 353)]

# (figure, file stem, title, state column stem, y label, mode, design(s))
#   mode "one": the named design with its band, others faint; "all": the three compared.
FIGURES = [
    ("4-1", "east_position", "GPS/Inertial east position errors", "dlon_ft",
     "east position error (ft)", "one", "A"),
    ("4-2", "north_position", "GPS/Inertial north position errors", "dlat_ft",
     "north position error (ft)", "one", "A"),
    ("4-3", "east_velocity", "GPS/Inertial east velocity errors", "dve_fps",
     "east velocity error (ft/s)", "one", "A"),
    ("4-4", "north_velocity", "GPS/Inertial north velocity errors", "dvn_fps",
     "north velocity error (ft/s)", "one", "A"),
    ("4-5", "altitude_A_expanded", "GPS/Inertial altitude errors for case A (expanded scale)",
     "dh_ft", "altitude error (ft)", "expanded", "A"),
    ("4-6", "altitude", "GPS/Inertial altitude errors", "dh_ft", "altitude error (ft)",
     "all", "ABC"),
    ("4-7", "vertical_velocity", "GPS/Inertial vertical velocity errors", "dvz_fps",
     "vertical velocity error (ft/s)", "all", "ABC"),
    ("4-11", "east_attitude", "GPS/Inertial east attitude errors", "eps_e_arcsec",
     "east attitude error (arc sec)", "all", "ABC"),
    ("4-12", "north_attitude", "GPS/Inertial north attitude errors", "eps_n_arcsec",
     "north attitude error (arc sec)", "all", "ABC"),
    ("4-13", "azimuth", "GPS/Inertial azimuth errors", "eps_z_arcsec",
     "azimuth error (arc sec)", "all", "ABC"),
    ("4-14", "clock_phase", "Clock phase errors", "dtu_ft", "clock phase error (ft)", "all",
     "ABC"),
    ("4-15", "clock_frequency", "Clock frequency errors", "dtru_fps",
     "clock frequency error (ft/s)", "all", "ABC"),
    ("4-16", "clock_phase_C_expanded", "Clock phase errors for case C (expanded scale)",
     "dtu_ft", "clock phase error (ft)", "expanded", "C"),
]


def shade(ax, jam):
    if jam:
        ax.axvspan(jam[0], jam[1], color="0.9", zorder=0)


def band(ax, run, stem, d, strong=True, label_prefix=""):
    t = run["t_s"]
    err, sig = run["err_" + stem], run["sig_" + stem]
    c = COLORS[d]
    if strong:
        ax.plot(t, err, color=c, lw=1.0, label="%s%s error" % (label_prefix, name(d)))
        ax.plot(t, sig, color=c, lw=0.7, ls="--", label="%s +-1 sigma" % d)
        ax.plot(t, -sig, color=c, lw=0.7, ls="--")
    else:
        ax.plot(t, err, color=c, lw=0.5, alpha=0.45, label="%s error" % name(d))


def expanded_ylim(run, stem, jam):
    """A scale that shows the GPS-aided error: 3x the largest |error| and sigma outside the
    jamming window after the first 100 s."""
    t = run["t_s"]
    sel = t >= 100.0
    if jam:
        sel &= (t < jam[0]) | (t > jam[1] + 60.0)
    if not np.any(sel):
        return None
    m = max(np.max(np.abs(run["err_" + stem][sel])), np.max(run["sig_" + stem][sel]))
    return (-3.0 * m, 3.0 * m)


SETTLE_S = 30.0  # the initial transient (errors of 1 n.mi. at t = 5 s) is left off scale


def settled_ylim(runs, stems, designs):
    """Limits that fit every error and +-sigma after the first SETTLE_S seconds."""
    lo, hi = 0.0, 0.0
    for d in designs:
        r = runs[d]
        sel = r["t_s"] >= SETTLE_S
        for stem in stems:
            if not np.any(sel) or ("err_" + stem) not in r:
                continue
            e, s = r["err_" + stem][sel], r["sig_" + stem][sel]
            lo = min(lo, np.nanmin(e), -np.nanmax(s))
            hi = max(hi, np.nanmax(e), np.nanmax(s))
    if hi - lo <= 0.0:
        return None
    pad = 0.08 * (hi - lo)
    return (lo - pad, hi + pad)


def finish_axes(ax, lim, ylabel, title=None, xlabel=True, ncol=1):
    """y limits (None: automatic), zero line, labels, grid and legend of one error panel."""
    if lim:
        ax.set_ylim(*lim)
    ax.axhline(0.0, color="0.5", lw=0.4)
    if xlabel:
        ax.set_xlabel("time (s)")
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(True, lw=0.3)
    ax.legend(loc="best", fontsize=7, ncol=ncol)


def fig_name(num, stem):
    major, minor = num.split("-")
    return "fig_%s_%02d_%s.png" % (major, int(minor), stem)


def plot_state_figures(runs, fig_dir, jam, written):
    for num, stem, title, col, ylabel, mode, ds in FIGURES:
        present = [d for d in "ABC" if d in runs]
        if not present:
            return
        fig, ax = plt.subplots(figsize=(8, 4.2))
        shade(ax, jam)
        main = ds if ds in runs else present[0]
        if mode == "all":               # the report's comparison, with igi's D beside it
            if "D" in runs and ("err_" + col) in runs["D"]:
                present = present + ["D"]
            for d in present:
                band(ax, runs[d], col, d)
        else:
            for d in present:
                if d != main and mode == "one":
                    band(ax, runs[d], col, d, strong=False)
            band(ax, runs[main], col, main)
        lim = settled_ylim(runs, [col], present if mode == "all" else [main])
        if mode == "expanded":
            lim = expanded_ylim(runs[main], col, jam)
        finish_axes(ax, lim, ylabel, "Figure %s  %s" % (num, title), ncol=2)
        finish(fig, os.path.join(fig_dir, fig_name(num, stem)), written)


def plot_altimeter_figures(runs, fig_dir, jam, written):
    if "A" in runs:
        r = runs["A"]
        fig, axs = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
        for ax, col, lab in ((axs[0], "e_po_ft", "altimeter bias error (ft)"),
                             (axs[1], "e_hsf_1", "altimeter scale factor error")):
            shade(ax, jam)
            band(ax, r, col, "A")
            finish_axes(ax, settled_ylim(runs, [col], ["A"]), lab, xlabel=False)
        axs[1].set_xlabel("time (s)")
        axs[0].set_title("Figure 4-8  Filter A altimeter bias and scale factor errors")
        finish(fig, os.path.join(fig_dir, fig_name("4-8", "filter_A_altimeter")), written)
    if "B" in runs:
        r = runs["B"]
        fig, ax = plt.subplots(figsize=(8, 4.2))
        shade(ax, jam)
        band(ax, r, "e_bh_ft", "B")
        ax.plot(r["t_s"], r["err_e_bh_full_ft"], color="k", lw=0.7, ls=":",
                label="with c_sp v^2 - tau_b v_z")
        finish_axes(ax, settled_ylim(runs, ["e_bh_ft"], ["B"]), "e_po + e_hsf h - e_bh (ft)",
                    "Figure 4-9  Filter B altimeter bias error (Eq. 4-3)")
        finish(fig, os.path.join(fig_dir, fig_name("4-9", "filter_B_altimeter")), written)
    if "C" in runs:
        r = runs["C"]
        fig, ax = plt.subplots(figsize=(8, 4.2))
        shade(ax, jam)
        band(ax, r, "e_seff_1", "C")
        ax.plot(r["t_s"], r["err_e_seff_full_1"], color="k", lw=0.7, ls=":",
                label="with the total baro error / h")
        # expanded: "the dive drives the first term off scale", as the report's
        finish_axes(ax, expanded_ylim(r, "e_seff_1", jam), "e_po/h + e_hsf - e_seff",
                    "Figure 4-10  Filter C altimeter effective scale factor error (Eq. 4-4)")
        finish(fig, os.path.join(fig_dir, fig_name("4-10", "filter_C_altimeter")), written)


def table_4_1_rows(out_dir, runs):
    """igi's Table 4-1 (design A at 700..1100 s, after the update) beside the report's."""
    ours = {}
    try:
        with open(os.path.join(out_dir, "summary.json")) as fh:
            for e in json.load(fh).get("A", {}).get("table_4_1", []):
                ours[int(round(e["t_s"]))] = tuple(
                    float("nan") if e[k] is None else float(e[k])
                    for k in ("true_e_po_ft", "est_e_po_ft", "err_ft"))
    except (OSError, ValueError):
        pass
    if not ours and "A" in runs:
        r = runs["A"]
        for t, *_ in REPORT_TABLE_4_1:
            k = np.where((r["t_s"] >= t - 1e-6) & (r["after_update"] == 1))[0]
            if len(k):
                i = k[0]
                ours[t] = (r["true_e_po_ft"][i], r["est_e_po_ft"][i], r["err_e_po_ft"][i])
    rows = []
    for t, rt, re_, rerr in REPORT_TABLE_4_1:
        o = ours.get(t, (float("nan"),) * 3)
        rows.append((t, o[0], o[1], o[2], rt, re_, rerr))
    return rows


def write_table_4_1(out_dir, fig_dir, runs, written):
    rows = table_4_1_rows(out_dir, runs)
    header = ["time_s", "igi_true_ft", "igi_estimate_ft", "igi_error_ft", "report_true_ft",
              "report_estimate_ft", "report_error_ft"]
    path = os.path.join(fig_dir, "table_4_1.csv")
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        for r in rows:
            w.writerow([r[0]] + ["%.1f" % v for v in r[1:4]] + list(r[4:]))
    written.append(path)
    fig, ax = plt.subplots(figsize=(8, 2.6))
    ax.axis("off")
    cells = [[str(r[0])] + ["%.0f" % v for v in r[1:4]] + [str(v) for v in r[4:]]
             for r in rows]
    tab = ax.table(cellText=cells,
                   colLabels=["time (s)", "igi true (ft)", "igi estimate (ft)", "igi error (ft)",
                              "report true (ft)", "report estimate (ft)", "report error (ft)"],
                   loc="center", cellLoc="center")
    tab.auto_set_font_size(False)
    tab.set_fontsize(8)
    tab.scale(1.0, 1.4)
    ax.set_title("Table 4-1  Altimeter bias true values and filter estimates, case A")
    finish(fig, os.path.join(fig_dir, "table_4_1.png"), written)


def state_stem(run, state):
    """The column stem of a filter state in a run CSV (err_<stem>, sig_<stem>): the state's
    name and its unit suffix, found by the name; None when the run has no such column."""
    for key in run:
        if key.startswith("err_%s_" % state) and ("sig_" + key[4:]) in run:
            return key[4:]
    return None


def plot_design_d(runs, fig_dir, jam, written):
    """Design D's own states (igi's design, not the report's): the altimeter bias and scale
    factor (as A's, Eqs. 3-8..3-13), the static-pressure coefficient c_sp (Eq. 2-6) and the
    horizontal accelerometer errors along the platform axes, each error with its +-1
    sigma."""
    if "D" not in runs:
        return
    r = runs["D"]
    panels = [(st, stem) for st, stem in ((st, state_stem(r, st)) for st in
                                          ("e_po", "e_hsf", "c_sp", "ab_x", "ab_y")) if stem]
    if not panels:
        return
    fig, axs = plt.subplots(len(panels), 1, figsize=(8, 2.4 * len(panels) + 0.8),
                            sharex=True, squeeze=False)
    for ax, (st, stem) in zip(axs[:, 0], panels, strict=True):
        shade(ax, jam)
        band(ax, r, stem, "D")
        finish_axes(ax, settled_ylim(runs, [stem], ["D"]), "%s error (%s)" % (
            st, stem[len(st) + 1:]), xlabel=False)
    axs[-1, 0].set_xlabel("time (s)")
    axs[0, 0].set_title("Design D (igi's design, not the report's): altimeter and "
                        "accelerometer states")
    finish(fig, os.path.join(fig_dir, "fig_D_01_filter_D_states.png"), written)


def plot_all(out_dir, fig_dir):
    runs = {}
    for d in "ABCD":
        p = os.path.join(out_dir, "run_%s.csv" % d)
        if os.path.exists(p):
            runs[d] = read_csv(p)
    if not runs:
        raise SystemExit("plot_filter: no run_<design>.csv in %s (run igi-sim --design all)"
                         % out_dir)
    jam = jam_window(out_dir)
    written = []
    plot_state_figures(runs, fig_dir, jam, written)
    plot_altimeter_figures(runs, fig_dir, jam, written)
    plot_design_d(runs, fig_dir, jam, written)
    write_table_4_1(out_dir, fig_dir, runs, written)
    return written


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True, help="igi-sim output directory")
    ap.add_argument("--fig-dir", help="where the PNG/CSV files go (default: OUT)")
    a = ap.parse_args(argv)
    fig_dir = a.fig_dir or a.out
    os.makedirs(fig_dir, exist_ok=True)
    for p in plot_all(a.out, fig_dir):
        print("wrote", p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
