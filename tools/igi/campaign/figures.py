"""The figures of a Monte Carlo campaign (docs/campaign.md, "Reading the figures").

    write_figures(campaign_dir, stats, fig_dir) -> [file names written]
    planned(stats) -> [file names that follow from the stats alone]

Drawn with matplotlib (Agg) in the style of tools/igi/plots (the jamming window shaded,
designs A, B, C in the same colours as the report's Figures 4-x there; D, igi's own design,
in purple and named "D (igi's design, not the report's)" in every legend):

    state_<s>.png          per filter state common to A, B, C: the ensemble rms of the
                           estimation error (solid) and the rms of the filter's 1-sigma
                           (dashed) of the three designs, one panel per linearization; the
                           shaded band around each 1-sigma curve is where the rms error of
                           N runs lies for an honest filter (1-sigma x sqrt of the per-state
                           NEES band); the unaided INS (grey) on dh and dvz
    alt_<D>_<s>.png        the same for each design's own states (the altimeter states,
                           D's c_sp among them;
                           D's ab_x, ab_y too)
    anees_<lin>.png        per state group: the ANEES of each design against its 95 % band
    nis_<lin>.png          the mean NIS per measurement of pseudo-range and range-rate (and
                           of the baro measurement, a third panel, when D is flown)
    hist_<lin>.png         histograms of the per-run jamming figures per design (peak |dh|,
                           min and max dh, peak |dvz|; the INS's beside them), read from the
                           blocks' per-run rows (docs/campaign.md: block format); left out
                           when the blocks are not in DIR/blocks
    sweep_<lin>.png        for a grid: C - B mean of peak |dh| and peak |dvz| over the grid
                           (two keys: a surface with the mean and 95 % interval in each cell,
                           and the same as lines with error bars)
    mb_<lin>.png           for a grid over filter.design_c.scale_factor: design C's e_seff
                           1-sigma and its rms errors before jamming, both variants

For a campaign of more than FIG_POINTS_MAX grid points the per-point figures are drawn for
the first point only (prefixed p<i>_ when there are several points); the sweep figure
covers them all.  Every curve is drawn on its own point's cycle axis (t_s, the jamming
window).  Units: dlon, dlat in feet (the feet per radian of the point's true path at each
cycle, its "ft_per_rad_e", "ft_per_rad_n"; stats without them draw no dlon, dlat curve),
attitude in arc seconds, gyro drifts in deg/hr, the vertical accelerometer bias in
micro-g.
"""

import glob
import json
import math
import os

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from igi.campaign import report

COLORS = {"A": "tab:blue", "B": "tab:orange", "C": "tab:green", "D": "tab:purple"}
INS_COLOR = "0.45"
FIG_POINTS_MAX = 2

ARCSEC_PER_RAD = 180.0 / math.pi * 3600.0
DEG_HR_PER_RAD_S = 180.0 / math.pi * 3600.0
UG_PER_FPS2 = 1.0e6 / 32.174

# state -> (label, unit, factor or "e"/"n" for the per-cycle feet per radian)
STATE_UNITS = {
    "dlon": ("east position (dlon)", "ft", "e"),
    "dlat": ("north position (dlat)", "ft", "n"),
    "dh": ("altitude", "ft", 1.0),
    "dve": ("east velocity", "ft/s", 1.0),
    "dvn": ("north velocity", "ft/s", 1.0),
    "dvz": ("vertical velocity", "ft/s", 1.0),
    "eps_e": ("east attitude", "arc sec", ARCSEC_PER_RAD),
    "eps_n": ("north attitude", "arc sec", ARCSEC_PER_RAD),
    "eps_z": ("azimuth", "arc sec", ARCSEC_PER_RAD),
    "dtu": ("clock phase", "ft", 1.0),
    "dtru": ("clock frequency", "ft/s", 1.0),
    "dxf": ("x gyro drift", "deg/hr", DEG_HR_PER_RAD_S),
    "dyf": ("y gyro drift", "deg/hr", DEG_HR_PER_RAD_S),
    "dzf": ("z gyro drift", "deg/hr", DEG_HR_PER_RAD_S),
    "daz": ("vertical accelerometer bias", "micro-g", UG_PER_FPS2),
    "e_po": ("altimeter bias e_po", "ft", 1.0),
    "e_hsf": ("altimeter scale factor e_hsf", "", 1.0),
    "e_bh": ("altimeter bias e_bh", "ft", 1.0),
    "e_seff": ("effective scale factor e_seff", "", 1.0),
    "c_sp": ("static-pressure coefficient c_sp", "ft/(ft/s)^2", 1.0),
    "ab_x": ("platform-x horizontal accelerometer error ab_x", "micro-g", UG_PER_FPS2),
    "ab_y": ("platform-y horizontal accelerometer error ab_y", "micro-g", UG_PER_FPS2),
}
# The unaided INS's columns of none.per_cycle (dlon, dlat, dh, dve, dvn, dvz).
NONE_STATES = ("dlon", "dlat", "dh", "dve", "dvn", "dvz")
INS_DRAWN = ("dh", "dvz")

HIST_FIGURES = (("jam_peak_abs_dh_ft", "peak |dh| in jamming (ft)"),
                ("jam_peak_abs_dvz_fps", "peak |dvz| in jamming (ft/s)"),
                ("jam_min_dh_ft", "min dh in jamming (ft)"),
                ("jam_max_dh_ft", "max dh in jamming (ft)"))


# ---------------------------------------------------------------- which figures

def figure_points(stats):
    points = stats.get("points") or []
    sel = points if len(points) <= FIG_POINTS_MAX else points[:1]
    return [p for p in sel if int(report.get(p, "runs", "ok") or 0) > 0 and p.get("lin")]


def prefix(stats, point):
    return "p%s_" % point.get("index") if len(stats.get("points") or []) > 1 else ""


def common_states(point):
    """The states of the first design present that every design present shares, and the
    altimeter states of each design: ([common], {D: [alt states]})."""
    lins = point.get("lin") or {}
    names = {}
    for lin in lins.values():
        for d in report.DESIGNS:
            st = report.get(lin, "designs", d, "states")
            if st and d not in names:
                names[d] = list(st)
    if not names:
        return [], {}
    first = names[min(names)]
    common = [s for s in first if all(s in v for v in names.values())]
    alt = {d: [s for s in v if s not in common] for d, v in sorted(names.items())}
    return common, alt


def planned(stats):
    """The figure file names that follow from the stats alone, in a fixed order."""
    out = []
    for p in figure_points(stats):
        pre = prefix(stats, p)
        common, alt = common_states(p)
        out += ["%sstate_%s.png" % (pre, s) for s in common]
        for d in alt:
            out += ["%salt_%s_%s.png" % (pre, d, s) for s in alt[d]]
        for lin in report.point_lins(stats, p):
            out += ["%sanees_%s.png" % (pre, lin), "%snis_%s.png" % (pre, lin)]
    lins = list(report.definition(stats).get("linearizations") or report.LINS)
    if report.grid_keys(stats):
        out += ["sweep_%s.png" % lin for lin in lins]
    if report.MB_KEY in report.grid_keys(stats) and report.mb_pairs(stats):
        out += ["mb_%s.png" % lin for lin in lins]
    return out


# ---------------------------------------------------------------- helpers

def arr(x):
    """A stats array (lists with nulls) as float numpy, NaN for null."""
    if x is None:
        return None
    return np.array([[np.nan if v is None else v for v in r] if isinstance(r, list)
                     else (np.nan if r is None else r) for r in x], dtype=float)


def factor(point, how, k_count):
    """The conversion factor per cycle ([K]) of a state's unit; for dlon / dlat the point's
    feet per radian of the true path (NaN when the stats do not carry them)."""
    if how == "e" or how == "n":
        f = point.get("ft_per_rad_" + how)
        if f is not None and len(f) == k_count:
            return arr(f)
        return np.full(k_count, np.nan)
    return np.full(k_count, float(how))


def axis_t(stats, point):
    """The cycle times of a point (its own axis; the top level's for older stats)."""
    return np.array(point.get("t_s") or stats.get("t_s") or [], dtype=float)


def shade_jam(ax, point):
    w = report.get(point, "windows", "jam")
    if w and report.num(w[0]) is not None and report.num(w[1]) is not None:
        ax.axvspan(w[0], w[1], color="0.9", zorder=0, label="GPS jamming")


def finish(fig, path, written):
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    written.append(os.path.basename(path))


def settled_limits(curves, t, settle_s=30.0):
    """y limits that fit the curves after the first settle_s seconds (the initial
    transient, a mile of position error at the first cycle, is left off scale)."""
    sel = t >= settle_s
    if not np.any(sel):
        sel = np.ones_like(t, dtype=bool)
    vals = np.concatenate([c[sel] for c in curves if c is not None]) if curves else []
    vals = vals[np.isfinite(vals)] if len(vals) else vals
    if not len(vals):
        return None
    hi = float(np.max(vals))
    return (0.0, 1.1 * hi) if hi > 0.0 else None


# ---------------------------------------------------------------- per-state figures

def plot_state(stats, point, state, designs, path, written):
    t = axis_t(stats, point)
    lins = report.point_lins(stats, point)
    label, unit, how = STATE_UNITS.get(state, (state, "", 1.0))
    f = factor(point, how, len(t))
    fig, axs = plt.subplots(len(lins), 1, figsize=(8, 3.4 * len(lins)), sharex=True,
                            squeeze=False)
    for ax, lin in zip(axs[:, 0], lins, strict=True):
        shade_jam(ax, point)
        curves = []
        for d in designs:
            ds = report.get(point, "lin", lin, "designs", d)
            i = report.state_index(ds or {}, state)
            if i is None:
                continue
            rms = arr(report.get(ds, "per_cycle", "rms_err"))
            sig = arr(report.get(ds, "per_cycle", "rms_sigma"))
            if rms is None or sig is None or rms.shape[0] != len(t):
                continue
            e, s = rms[:, i] * f, sig[:, i] * f
            band = ds.get("nees_band95_state") or [None, None]
            if report.num(band[0]) is not None and report.num(band[1]) is not None:
                ax.fill_between(t, s * math.sqrt(band[0]), s * math.sqrt(band[1]),
                                color=COLORS[d], alpha=0.15, lw=0)
            name = report.design_label(d)
            ax.plot(t, e, color=COLORS[d], lw=1.0, label="%s rms error" % name)
            ax.plot(t, s, color=COLORS[d], lw=0.8, ls="--", label="%s rms 1 sigma" % name)
            curves += [e, s]
        if state in INS_DRAWN:
            none = arr(report.get(point, "lin", lin, "none", "per_cycle", "rms_err"))
            if none is not None and none.shape[0] == len(t):
                e = none[:, NONE_STATES.index(state)]
                ax.plot(t, e, color=INS_COLOR, lw=0.9, label="unaided INS rms error")
                curves.append(e)
        lim = settled_limits(curves, t)
        if lim:
            ax.set_ylim(*lim)
        ax.set_ylabel("%s%s" % (label, " (%s)" % unit if unit else ""))
        ax.set_title("%s error, %s: ensemble rms and rms 1 sigma (band: 95 %% for N runs)"
                     % (label, lin), fontsize=9)
        ax.grid(True, lw=0.3)
        ax.legend(loc="best", fontsize=7, ncol=2)
    axs[-1, 0].set_xlabel("time (s)")
    finish(fig, path, written)


def plot_anees(stats, point, lin, path, written):
    t = axis_t(stats, point)
    groups = [g for g in report.GROUPS
              if any(report.get(point, "lin", lin, "designs", d, "groups", g)
                     for d in report.DESIGNS)]
    fig, axs = plt.subplots(len(groups), 1, figsize=(8, 2.3 * len(groups)), sharex=True,
                            squeeze=False)
    axs = axs[:, 0]
    for ax, g in zip(axs, groups, strict=True):
        shade_jam(ax, point)
        for d in report.DESIGNS:
            grp = report.get(point, "lin", lin, "designs", d, "groups", g)
            a = arr(report.get(grp, "anees"))
            if a is None or len(a) != len(t):
                continue
            ax.plot(t, a, color=COLORS[d], lw=0.9, label=report.design_label(d))
            band = grp.get("band95") or [None, None]
            if report.num(band[0]) is not None and report.num(band[1]) is not None:
                ax.axhline(band[0], color=COLORS[d], lw=0.6, ls=":")
                ax.axhline(band[1], color=COLORS[d], lw=0.6, ls=":")
        ax.set_yscale("log")
        ax.set_ylabel("ANEES %s" % g, fontsize=8)
        ax.grid(True, lw=0.3)
        ax.legend(loc="upper right", fontsize=7, ncol=3)
    axs[0].set_title("Average NEES per state group, %s (dotted: 95 %% band for N runs)" % lin,
                     fontsize=9)
    axs[-1].set_xlabel("time (s)")
    finish(fig, path, written)


def plot_nis(stats, point, lin, path, written):
    t = axis_t(stats, point)
    panels = [("pr", "pseudo-range"), ("prr", "range-rate")]
    if report.has_baro(stats, point):
        panels.append(("baro", "baro"))
    fig, axs = plt.subplots(len(panels), 1, figsize=(8, 2.5 * len(panels)), sharex=True)
    for ax, (m, lab) in zip(axs, panels, strict=True):
        shade_jam(ax, point)
        for d in report.DESIGNS:
            v = arr(report.get(point, "lin", lin, "designs", d, "nis", m, "per_cycle"))
            if v is None or len(v) != len(t):
                continue
            ax.plot(t, v, color=COLORS[d], lw=0.9, label=report.design_label(d))
        ax.axhline(1.0, color="k", lw=0.6, ls=":", label="1 (consistent)")
        ax.set_ylabel("mean NIS %s" % lab, fontsize=8)
        ax.grid(True, lw=0.3)
        ax.legend(loc="upper right", fontsize=7, ncol=4)
    axs[0].set_title("Normalized innovation squared per measurement, %s" % lin, fontsize=9)
    axs[-1].set_xlabel("time (s)")
    finish(fig, path, written)


# ---------------------------------------------------------------- histograms (blocks)

def read_block(path):
    """(header, {array name: numpy array}) of a block file (format version 1)."""
    with open(path, "rb") as fh:
        data = fh.read()
    first = data.index(b"\n")
    if data[:first] != b"IGICAMP 1":
        raise ValueError("%s: not a campaign block (version 1)" % path)
    second = data.index(b"\n", first + 1)
    header = json.loads(data[first + 1:second].decode("utf-8"))
    base = second + 1
    arrays = {}
    for a in header.get("arrays", []):
        shape = tuple(int(n) for n in a["shape"])
        count = int(np.prod(shape)) if shape else 1
        arrays[a["name"]] = np.frombuffer(data, dtype="<f8", count=count,
                                          offset=base + int(a["offset"])).reshape(shape)
    return header, arrays


def block_runs(campaign_dir, point_index, lin):
    """{run field: values over the point's ok runs in seed order} from DIR/blocks, or None
    when there is no block of that point and linearization."""
    pat = os.path.join(campaign_dir, "blocks", "p%s_%s_s*.blk" % (point_index, lin))
    blocks = []
    for path in glob.glob(pat):
        try:
            h, a = read_block(path)
        except (OSError, ValueError, KeyError):
            continue
        if "runs" in a:
            blocks.append((int(h.get("seed_first", 0)), h.get("run_fields") or [], a["runs"]))
    if not blocks:
        return None
    cols = {}
    for _, fields, rows in sorted(blocks, key=lambda b: b[0]):
        for j, name in enumerate(fields):
            cols.setdefault(name, []).append(rows[:, j])
    return {k: np.concatenate(v) for k, v in cols.items()}


def plot_hist(runs, designs, lin, path, written):
    fig, axs = plt.subplots(2, 2, figsize=(9, 6.2))
    for ax, (field, lab) in zip(axs.flat, HIST_FIGURES, strict=True):
        series = []
        for d in designs:
            v = runs.get("%s.%s" % (d, field))
            if v is not None:
                series.append((report.design_label(d), COLORS[d], v[np.isfinite(v)]))
        ins = runs.get("none." + field)
        if ins is not None:
            series.append(("INS", INS_COLOR, ins[np.isfinite(ins)]))
        allv = np.concatenate([s[2] for s in series]) if series else np.array([])
        if not len(allv):
            ax.set_axis_off()
            continue
        lo, hi = float(np.min(allv)), float(np.max(allv))
        bins = np.linspace(lo, hi if hi > lo else lo + 1.0, 31)
        for name, c, v in series:
            ax.hist(v, bins=bins, histtype="step", color=c, lw=1.1,
                    label="%s (median %s)" % (name, report.fmt(np.median(v)) if len(v)
                                              else "—"))
        ax.set_xlabel(lab, fontsize=8)
        ax.set_ylabel("runs", fontsize=8)
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("Jamming figures over the runs, %s" % lin, fontsize=10)
    finish(fig, path, written)


# ---------------------------------------------------------------- sweep, Myers-Butler

def sweep_value(point, lin, key):
    pr = report.get(point, "lin", lin, "paired", key)
    m = report.num(report.get(pr, "mean"))
    ci = report.get(pr, "ci95") or [None, None]
    lo, hi = report.num(ci[0]), report.num(ci[1])
    return (np.nan if m is None else m, np.nan if lo is None else lo,
            np.nan if hi is None else hi)


def grid_axis(stats, key):
    """The grid values of a key in increasing order (numeric) or as given, and their
    positions on the axis."""
    vals = list((report.definition(stats).get("grid") or {}).get(key) or [])
    nums = [report.numeric(v) for v in vals]
    if all(n is not None for n in nums):
        order = sorted(range(len(vals)), key=lambda i: nums[i])
        return [vals[i] for i in order], [nums[i] for i in order]
    return vals, list(range(len(vals)))


def plot_sweep(stats, lin, path, written):
    keys = report.grid_keys(stats)
    points = stats.get("points") or []
    figs = (("C_minus_B_peak_abs_dh_ft", "C - B peak |dh| (ft)"),
            ("C_minus_B_peak_abs_dvz_fps", "C - B peak |dvz| (ft/s)"))
    if len(keys) == 2:
        v1, x1 = grid_axis(stats, keys[0])
        v2, x2 = grid_axis(stats, keys[1])
        lab1 = [report.label_value(v) for v in v1]
        lab2 = [report.label_value(v) for v in v2]
        fig, axs = plt.subplots(2, 2, figsize=(11, 8.5))
        for col, (key, lab) in enumerate(figs):
            m = np.full((len(v1), len(v2)), np.nan)
            lo, hi = m.copy(), m.copy()
            for p in points:
                s = report.point_sets(p)
                a, b = report.label_value(s.get(keys[0])), report.label_value(s.get(keys[1]))
                if a in lab1 and b in lab2:
                    i, j = lab1.index(a), lab2.index(b)
                    m[i, j], lo[i, j], hi[i, j] = sweep_value(p, lin, key)
            ax = axs[0, col]
            lim = np.nanmax(np.abs(m)) if np.any(np.isfinite(m)) else 1.0
            im = ax.imshow(m.T, origin="lower", cmap="RdBu_r", vmin=-lim, vmax=lim,
                           aspect="auto")
            for i in range(len(v1)):
                for j in range(len(v2)):
                    if np.isfinite(m[i, j]):
                        dark = abs(m[i, j]) > 0.6 * lim  # white text on the deep colours
                        ax.text(i, j, "%s\n[%s, %s]" % (report.fmt_signed(m[i, j]),
                                                        report.fmt_signed(lo[i, j]),
                                                        report.fmt_signed(hi[i, j])),
                                ha="center", va="center", fontsize=7,
                                color="white" if dark else "black")
            ax.set_xticks(range(len(v1)), lab1)
            ax.set_yticks(range(len(v2)), lab2)
            ax.set_xlabel(keys[0], fontsize=8)
            ax.set_ylabel(keys[1], fontsize=8)
            ax.set_title("%s, mean [95 %% CI], %s" % (lab, lin), fontsize=9)
            fig.colorbar(im, ax=ax)
            ax = axs[1, col]
            for j, b in enumerate(lab2):
                ok = np.isfinite(m[:, j])
                if not np.any(ok):
                    continue
                xs = np.array(x1, dtype=float)[ok]
                err = np.vstack([m[ok, j] - lo[ok, j], hi[ok, j] - m[ok, j]])
                ax.errorbar(xs, m[ok, j], yerr=err, marker="o", ms=3, capsize=3, lw=0.9,
                            label="%s = %s" % (keys[1], b))
            ax.axhline(0.0, color="k", lw=0.6)
            ax.set_xlabel(keys[0], fontsize=8)
            ax.set_ylabel(lab, fontsize=8)
            ax.grid(True, lw=0.3)
            ax.legend(fontsize=7)
    else:
        fig, axs = plt.subplots(1, 2, figsize=(11, 4.2))
        if len(keys) == 1:
            vals, xs = grid_axis(stats, keys[0])
            labs = [report.label_value(v) for v in vals]
        for col, (key, lab) in enumerate(figs):
            ax = axs[col]
            pts, ys, los, his = [], [], [], []
            for n, p in enumerate(points):
                if len(keys) == 1:
                    a = report.label_value(report.point_sets(p).get(keys[0]))
                    if a not in labs:
                        continue
                    x = xs[labs.index(a)]
                else:
                    x = n
                m, lo, hi = sweep_value(p, lin, key)
                pts.append(x)
                ys.append(m)
                los.append(m - lo)
                his.append(hi - m)
            if pts:
                ax.errorbar(pts, ys, yerr=np.vstack([los, his]), marker="o", ms=3,
                            capsize=3, lw=0.9)
            ax.axhline(0.0, color="k", lw=0.6)
            ax.set_xlabel(keys[0] if len(keys) == 1 else "grid point", fontsize=8)
            ax.set_ylabel(lab, fontsize=8)
            ax.set_title("%s, mean and 95 %% CI, %s" % (lab, lin), fontsize=9)
            ax.grid(True, lw=0.3)
    finish(fig, path, written)


def plot_myers_butler(stats, lin, path, written):
    pairs = report.mb_pairs(stats)
    if not pairs:
        return
    _, pw, pc = pairs[0]
    t = axis_t(stats, pw)
    panels = (("e_seff", "e_seff", True), ("dh", "altitude (ft)", False),
              ("dlat", "north position (ft)", False), ("dlon", "east position (ft)", False),
              ("dtu", "clock phase (ft)", False))
    fig, axs = plt.subplots(3, 2, figsize=(11, 9), sharex=True)
    for ax, (state, lab, logy) in zip(axs.flat, panels, strict=False):
        shade_jam(ax, pw)
        how = STATE_UNITS[state][2]
        for p, name, c in ((pw, report.MB_WALK, "tab:green"),
                           (pc, report.MB_CONSTANT, "tab:red")):
            f = factor(p, how, len(t))
            ds = report.get(p, "lin", lin, "designs", "C")
            i = report.state_index(ds or {}, state)
            if i is None:
                continue
            rms = arr(report.get(ds, "per_cycle", "rms_err"))
            sig = arr(report.get(ds, "per_cycle", "rms_sigma"))
            if rms is None or sig is None or rms.shape[0] != len(t):
                continue
            ax.plot(t, rms[:, i] * f, color=c, lw=0.9, label="%s rms error" % name)
            ax.plot(t, sig[:, i] * f, color=c, lw=0.8, ls="--", label="%s rms 1 sigma" % name)
        if logy:
            ax.set_yscale("log")
        ax.set_ylabel(lab, fontsize=8)
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=6)
    ax = axs.flat[5]
    shade_jam(ax, pw)
    for p, name, c in ((pw, report.MB_WALK, "tab:green"), (pc, report.MB_CONSTANT, "tab:red")):
        grp = report.get(p, "lin", lin, "designs", "C", "groups", "altimeter")
        a = arr(report.get(grp, "anees"))
        if a is not None and len(a) == len(t):
            ax.plot(t, a, color=c, lw=0.9, label=name)
            band = grp.get("band95") or [None, None]
            if report.num(band[1]) is not None:
                ax.axhline(band[1], color=c, lw=0.6, ls=":")
    ax.set_yscale("log")
    ax.set_ylabel("ANEES altimeter (dotted: upper 95 %)", fontsize=8)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=6)
    for ax in axs[-1]:
        ax.set_xlabel("time (s)")
    fig.suptitle("Design C: random-walk against random-constant scale factor "
                 "(Myers and Butler), %s" % lin, fontsize=10)
    finish(fig, path, written)


# ---------------------------------------------------------------- all

def write_figures(campaign_dir, stats, fig_dir):
    """Every figure of the campaign into fig_dir; returns the names written."""
    written = []
    for p in figure_points(stats):
        pre = prefix(stats, p)
        common, alt = common_states(p)
        present = [d for d in report.DESIGNS if d in alt]
        for s in common:
            plot_state(stats, p, s, present, os.path.join(fig_dir, "%sstate_%s.png"
                                                          % (pre, s)), written)
        for d in alt:
            for s in alt[d]:
                plot_state(stats, p, s, [d], os.path.join(fig_dir, "%salt_%s_%s.png"
                                                          % (pre, d, s)), written)
        for lin in report.point_lins(stats, p):
            plot_anees(stats, p, lin, os.path.join(fig_dir, "%sanees_%s.png" % (pre, lin)),
                       written)
            plot_nis(stats, p, lin, os.path.join(fig_dir, "%snis_%s.png" % (pre, lin)),
                     written)
            runs = block_runs(campaign_dir, p.get("index"), lin)
            if runs:
                plot_hist(runs, present, lin, os.path.join(fig_dir, "%shist_%s.png"
                                                           % (pre, lin)), written)
    lins = list(report.definition(stats).get("linearizations") or report.LINS)
    if report.grid_keys(stats):
        for lin in lins:
            plot_sweep(stats, lin, os.path.join(fig_dir, "sweep_%s.png" % lin), written)
    if report.MB_KEY in report.grid_keys(stats) and report.mb_pairs(stats):
        for lin in lins:
            plot_myers_butler(stats, lin, os.path.join(fig_dir, "mb_%s.png" % lin), written)
    return written
