"""The figures of a covariance analysis (docs/covariance.md, "Reading the sandpile").

    write_figures(budget, fig_dir, check=None) -> [file names written]

    sandpile_<D>.png   per design, altitude and vertical velocity: the variance of the true
                       estimation error stacked by error-source group (Table 2-5's
                       grouping) with the squared mean error on top, so that the top edge
                       is the mean square error (the true RMS squared); the filter's own
                       variance P_ii dashed; the jamming windows shaded.  Stacked in
                       variance (ft^2, ft^2/s^2), where the contributions add; an RMS
                       scale is on the right-hand axis.
    rms_<D>.png        per design, the navigation outputs: true RMS error (solid) and the
                       filter's 1-sigma (dashed), the unaided INS (grey) on dh and dvz
    check_<D>.png      with a cross-check: the campaign's ensemble RMS error (dots) against
                       the analysis's RMS and its sampling band (shaded) on dh, dvz, the
                       horizontal position states and the attitude

Units are the report's (feet, ft/s, arc seconds).  The PNG files are not promised to be
byte-identical.
"""

import math
import os

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from igi.campaign.figures import INS_COLOR, settled_limits
from igi.campaign.report import design_label

from .budget import ARCSEC_PER_RAD
from .crosscheck import rms_band

GROUP_COLORS = {
    "initial navigation": "#4e79a7", "gyro": "#f28e2b", "accelerometer": "#e15759",
    "gravity": "#76b7b2", "altimeter e_po": "#59a14f", "altimeter e_hsf": "#edc948",
    "altimeter c_sp": "#b07aa1", "altimeter tau_b": "#ff9da7", "clock": "#9c755f",
    "measurement noise": "#bab0ac",
}
MEAN_COLOR = "#222222"
RMS_PANELS = ("horizontal", "dh", "dve", "dvn", "dvz", "eps_e", "eps_n", "eps_z")


def _shade(ax, budget):
    for i, (a, b) in enumerate(budget["windows"]["jam"]):
        ax.axvspan(a, b, color="0.9", zorder=0, label="GPS jamming" if i == 0 else None)


def _finish(fig, path, written):
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    written.append(os.path.basename(path))


def plot_sandpile(budget, d, path, written):
    """sandpile_<D>.png (module docstring)."""
    t = np.asarray(budget["t_s"], dtype=float)
    de = budget["designs"][d]
    fig, axs = plt.subplots(2, 1, figsize=(9, 7.5), sharex=True)
    for ax, name in zip(axs, ("dh", "dvz"), strict=True):
        o = de["outputs"][name]
        groups = [g for g in budget["source_groups"] if g in o["var_group"]]
        layers = [np.asarray(o["var_group"][g], dtype=float) for g in groups]
        layers.append(np.asarray(o["mean_sq"], dtype=float))
        labels = groups + ["mean error squared"]
        colors = [GROUP_COLORS.get(g, "0.5") for g in groups] + [MEAN_COLOR]
        _shade(ax, budget)
        ax.stackplot(t, *layers, labels=labels, colors=colors, linewidth=0)
        fv = np.asarray(o["filter_sigma"], dtype=float) ** 2
        ax.plot(t, fv, "k--", lw=1.2, label="filter variance P")
        total = np.sum(layers, axis=0)
        lim = settled_limits([total, fv], t)
        if lim:
            ax.set_ylim(*lim)
            sec = ax.twinx()
            sec.set_ylim(*lim)
            ticks = ax.get_yticks()
            ticks = ticks[(ticks >= lim[0]) & (ticks <= lim[1])]
            sec.set_yticks(ticks)
            sec.set_yticklabels(["%.3g" % math.sqrt(max(x, 0.0)) for x in ticks])
            sec.set_ylabel("RMS (%s)" % o["unit"])
        unit2 = "ft$^2$" if o["unit"] == "ft" else "(ft/s)$^2$"
        ax.set_ylabel("%s error variance (%s)" % (o["label"], unit2))
        ax.grid(alpha=0.3)
    axs[0].legend(loc="upper left", fontsize=7, ncol=2)
    axs[0].set_title("Design %s: error budget of altitude and vertical velocity\n"
                     "variance stacked by source group; top edge = mean square error"
                     % design_label(d), fontsize=10)
    axs[-1].set_xlabel("time (s)")
    _finish(fig, path, written)


def plot_rms(budget, d, path, written):
    """rms_<D>.png (module docstring)."""
    t = np.asarray(budget["t_s"], dtype=float)
    de = budget["designs"][d]
    ins = budget["none"]["outputs"]
    names = [n for n in RMS_PANELS if n in de["outputs"]]
    rows = (len(names) + 1) // 2
    fig, axs = plt.subplots(rows, 2, figsize=(11, 2.6 * rows), sharex=True, squeeze=False)
    for ax, name in zip(axs.ravel(), names, strict=False):
        o = de["outputs"][name]
        _shade(ax, budget)
        r = np.asarray(o["rms"], dtype=float)
        s = np.asarray(o["filter_sigma"], dtype=float)
        ax.plot(t, r, "C0-", lw=1.3, label="true RMS error")
        ax.plot(t, s, "C3--", lw=1.1, label="filter 1-sigma")
        curves = [r, s]
        if name in ("dh", "dvz") and name in ins:
            ri = np.asarray(ins[name]["rms"], dtype=float)
            ax.plot(t, ri, color=INS_COLOR, lw=1.0, label="unaided INS RMS")
            curves.append(ri)
            ax.legend(fontsize=7)
        lim = settled_limits(curves, t)
        if lim:
            ax.set_ylim(*lim)
        ax.set_ylabel("%s (%s)" % (o["label"], o["unit"]), fontsize=8)
        ax.grid(alpha=0.3)
    for ax in axs.ravel()[len(names):]:
        ax.set_visible(False)
    axs[0, 0].legend(fontsize=7)
    for ax in axs[-1]:
        ax.set_xlabel("time (s)")
    fig.suptitle("Design %s: true RMS estimation error (covariance analysis) and the "
                 "filter's 1-sigma" % design_label(d), fontsize=10)
    _finish(fig, path, written)


CHECK_PANELS = (("dlon", "ft", "e"), ("dlat", "ft", "n"), ("dh", "ft", 1.0),
                ("dvz", "ft/s", 1.0), ("eps_e", "arc sec", ARCSEC_PER_RAD),
                ("eps_n", "arc sec", ARCSEC_PER_RAD))


def plot_check(cov, stats_entry, check, d, path, written):
    """check_<D>.png (module docstring)."""
    from .crosscheck import _align

    t_all = np.asarray(cov["cycle_t_s"], dtype=float)
    ia, ib = _align(t_all, check["_t_mc"])
    t = t_all[ia]
    names = cov.states(d)
    n_runs = check["designs"][d]["n_runs"]
    rms_mc = np.array(stats_entry["designs"][d]["per_cycle"]["rms_err"], dtype=float)[ib]
    fig, axs = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
    for ax, (s, unit, f) in zip(axs.ravel(), CHECK_PANELS, strict=True):
        i = names.index(s)
        c = (cov["cycle_ft_per_rad_" + f][ia] if isinstance(f, str) else f)
        m = cov[d + ".mean_err"][ia, i]
        v = cov[d + ".var_total"][ia, i]
        lo, hi = rms_band(m, v, n_runs, check["z"])
        for a, b in cov.header["windows"]["jam"]:
            ax.axvspan(a, b, color="0.9", zorder=0)
        ax.fill_between(t, lo * c, hi * c, color="C0", alpha=0.25, lw=0,
                        label="band (z = %g, N = %d)" % (check["z"], n_runs))
        ax.plot(t, np.sqrt(m * m + v) * c, "C0-", lw=1.0, label="analysis RMS")
        ax.plot(t, rms_mc[:, i] * c, "k.", ms=2, label="campaign RMS")
        lim = settled_limits([hi * c, rms_mc[:, i] * c], t)
        if lim:
            ax.set_ylim(*lim)
        ax.set_ylabel("%s (%s)" % (s, unit), fontsize=8)
        ax.grid(alpha=0.3)
    axs[0, 0].legend(fontsize=7)
    for ax in axs[-1]:
        ax.set_xlabel("time (s)")
    fig.suptitle("Design %s: campaign ensemble RMS against the covariance analysis"
                 % design_label(d), fontsize=10)
    _finish(fig, path, written)


def write_figures(budget, fig_dir, cov=None, stats_entry=None, check=None):
    """Draw the figures into fig_dir (created); return the file names written."""
    os.makedirs(fig_dir, exist_ok=True)
    written = []
    for d in budget["designs_list"]:
        plot_sandpile(budget, d, os.path.join(fig_dir, "sandpile_%s.png" % d), written)
        plot_rms(budget, d, os.path.join(fig_dir, "rms_%s.png" % d), written)
        if check is not None and d in check["designs"]:
            plot_check(cov, stats_entry, check, d, os.path.join(fig_dir, "check_%s.png" % d),
                       written)
    return written
