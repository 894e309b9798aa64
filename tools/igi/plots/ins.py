"""Figures 2-3 to 2-9 of AFAL-TR-77-208 (the F-4 mission and the unaided baro-inertial INS)
from an igi-sim run.

    python3 tools/plot_ins.py --out DIR [--nav DIR/nav_none.csv] [--fig-dir DIR]

Reads DIR/nav_none.csv (igi-sim --design none or any design; columns in docs/results.md)
and DIR/summary.json (for the jamming window, if present), and writes PNG files:

    fig_2_3_ground_track.png            ground track (n.mi. east / north of the start)
    fig_2_4_altitude.png                altitude profile
    fig_2_5_yaw.png                     yaw (heading) profile
    fig_2_6_ins_position_errors.png     INS east and north position errors (ft)
    fig_2_7_ins_velocity_errors.png     INS east and north velocity errors (ft/s)
    fig_2_8_ins_vertical_errors.png     INS altitude error with the baro error, vertical
                                        velocity error
    fig_2_9_accel_misalignment.png      X (Y) accelerometer effective misalignment from east
                                        (north) about the vertical: eps_z + XAz (eps_z + YAz)

The jamming window is shaded.  The report's figures are missing from its text, so these
are drawn from the quantities its Section 2.5 describes, not traced from it.
"""

import argparse
import json
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from igi.common import read_csv


def jam_window(out_dir):
    path = os.path.join(out_dir, "summary.json")
    try:
        with open(path) as fh:
            m = json.load(fh).get("mission", {})
        j0, j1 = m.get("jam_start_s"), m.get("jam_end_s")
        if j0 is not None and j1 is not None:
            return float(j0), float(j1)
    except (OSError, ValueError):
        pass
    return None


def shade(ax, jam):
    if jam:
        ax.axvspan(jam[0], jam[1], color="0.9", zorder=0, label="GPS jamming")


def finish(fig, path, written):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    written.append(path)


def time_axes(ax, ylabel, title):
    """Time axis, y label, title and grid of one panel."""
    ax.set_xlabel("time (s)")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, lw=0.3)


# Figures 2-6 and 2-7: (east column, north column, line width, y label, title, file)
HORIZONTAL_ERRORS = [
    ("dlon_ft", "dlat_ft", 1.2, "position error (ft)",
     "Figure 2-6  INS horizontal position errors (no GPS)", "fig_2_6_ins_position_errors.png"),
    ("dve_fps", "dvn_fps", 1.0, "velocity error (ft/s)",
     "Figure 2-7  INS horizontal velocity errors (no GPS)", "fig_2_7_ins_velocity_errors.png"),
]


def plot_all(nav, fig_dir, jam):
    t = nav["t_s"]
    written = []

    fig, ax = plt.subplots(figsize=(7, 5.5))
    ax.plot(nav["track_east_nmi"], nav["track_north_nmi"], lw=1.2)
    ax.plot(nav["track_east_nmi"][0], nav["track_north_nmi"][0], "go", label="start")
    ax.plot(nav["track_east_nmi"][-1], nav["track_north_nmi"][-1], "rs", label="end")
    if jam:
        sel = (t >= jam[0]) & (t <= jam[1])
        ax.plot(nav["track_east_nmi"][sel], nav["track_north_nmi"][sel], "r-", lw=2,
                alpha=0.5, label="jamming")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("east of start (n.mi.)")
    ax.set_ylabel("north of start (n.mi.)")
    ax.set_title("Figure 2-3  F-4 mission ground track")
    ax.grid(True, lw=0.3)
    ax.legend(loc="best", fontsize=8)
    finish(fig, os.path.join(fig_dir, "fig_2_3_ground_track.png"), written)

    fig, ax = plt.subplots(figsize=(8, 4))
    shade(ax, jam)
    ax.plot(t, nav["alt_ft"], lw=1.2)
    time_axes(ax, "altitude (ft)", "Figure 2-4  F-4 mission altitude profile")
    finish(fig, os.path.join(fig_dir, "fig_2_4_altitude.png"), written)

    fig, ax = plt.subplots(figsize=(8, 4))
    shade(ax, jam)
    yaw = np.degrees(np.unwrap(np.radians(nav["heading_deg"])))
    ax.plot(t, yaw, lw=1.0)
    time_axes(ax, "yaw (heading from north, deg)", "Figure 2-5  F-4 mission yaw profile")
    finish(fig, os.path.join(fig_dir, "fig_2_5_yaw.png"), written)

    for east, north, lw, what, title, fname in HORIZONTAL_ERRORS:
        fig, axs = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
        for ax, col, name in ((axs[0], east, "east"), (axs[1], north, "north")):
            shade(ax, jam)
            ax.plot(t, nav[col], lw=lw)
            ax.set_ylabel("%s %s" % (name, what))
            ax.grid(True, lw=0.3)
        axs[1].set_xlabel("time (s)")
        axs[0].set_title(title)
        finish(fig, os.path.join(fig_dir, fname), written)

    fig, axs = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    shade(axs[0], jam)
    axs[0].plot(t, nav["dh_ft"], lw=1.2, label="INS altitude error")
    axs[0].plot(t, nav["baro_err_ft"], lw=0.8, ls="--", label="baro altimeter error")
    axs[0].plot(t, nav["baro_epo_ft"], lw=0.6, ls=":", label="e_po (bias)")
    axs[0].plot(t, nav["baro_temp_ft"], lw=0.6, ls="-.", label="h e_hsf (scale factor)")
    axs[0].set_ylabel("altitude error (ft)")
    axs[0].legend(loc="best", fontsize=7)
    axs[0].grid(True, lw=0.3)
    shade(axs[1], jam)
    axs[1].plot(t, nav["dvz_fps"], lw=0.8)
    axs[1].set_ylabel("vertical velocity error (ft/s)")
    axs[1].set_xlabel("time (s)")
    axs[1].grid(True, lw=0.3)
    axs[0].set_title("Figure 2-8  INS altitude and vertical velocity errors (baro-inertial)")
    finish(fig, os.path.join(fig_dir, "fig_2_8_ins_vertical_errors.png"), written)

    fig, ax = plt.subplots(figsize=(8, 4))
    shade(ax, jam)
    ax.plot(t, nav["mis_x_from_east_arcsec"], lw=1.2, label="X accelerometer from east")
    ax.plot(t, nav["mis_y_from_north_arcsec"], lw=1.2, label="Y accelerometer from north")
    time_axes(ax, "misalignment about vertical (arc sec)",
              "Figure 2-9  X and Y accelerometer misalignment from east and north")
    ax.legend(loc="best", fontsize=8)
    finish(fig, os.path.join(fig_dir, "fig_2_9_accel_misalignment.png"), written)
    return written


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True, help="igi-sim output directory")
    ap.add_argument("--nav", help="nav_none.csv (default: OUT/nav_none.csv)")
    ap.add_argument("--fig-dir", help="where the PNG files go (default: OUT)")
    a = ap.parse_args(argv)
    nav_path = a.nav or os.path.join(a.out, "nav_none.csv")
    fig_dir = a.fig_dir or a.out
    os.makedirs(fig_dir, exist_ok=True)
    nav = read_csv(nav_path)
    for p in plot_all(nav, fig_dir, jam_window(a.out)):
        print("wrote", p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
