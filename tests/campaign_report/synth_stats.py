"""Synthetic campaign statistics in the stats.json schema (docs/campaign.md), for the tests
of tools/igi/campaign/report.py, figures.py and tools/campaign_study.py.

Every number is a closed-form function of its place (design, linearization, group, window,
point), so that a test can name the value the summary must show; the schema (keys,
shapes [K][n], nulls for absent values) is the one the reduce step writes.  Also writes
a block file (format version 1) with per-run rows, for the histograms.  Standard library
only (the block's binary arrays with struct).
"""

import json
import math
import os
import struct

DESIGNS = ("A", "B", "C")
ALL_DESIGNS = ("A", "B", "C", "D")      # D: igi's design (single_d)
COMMON = ["dlon", "dlat", "dh", "dve", "dvn", "dvz", "eps_e", "eps_n", "eps_z", "dtu", "dtru",
          "dxf", "dyf", "dzf", "daz"]
ALT = {"A": ["e_po", "e_hsf"], "B": ["e_bh"], "C": ["e_seff"],
       "D": ["e_po", "e_hsf", "c_sp", "ab_x", "ab_y"]}
GROUPS = {"position": [0, 1, 2], "velocity": [3, 4, 5], "attitude": [6, 7, 8],
          "clock": [9, 10], "altimeter": None}
D_ACCEL = [18, 19]
K = 60
T_S = [5.0 * (k + 1) for k in range(K)]
JAM = (150.0, 225.0)
JAMMED = [1 if JAM[0] <= t < JAM[1] else 0 for t in T_S]
# as stats.window_masks reports them: [pre_jam_start_s, jamming start], the jamming
# window as the scenario gives it, [its end, the last cycle]
WINDOWS = {"pre_jam": [30.0, 150.0], "jam": [150.0, 225.0], "post_jam": [225.0, 300.0]}
JAM_START_CYCLE = JAMMED.index(1) - 1          # k = 28 (t = 145 s)
JAM_WINDOWS = [[150.0, 225.0]]
# feet per radian of dlon / dlat on a (made-up) true path, varying by cycle so that a test
# sees the per-cycle factor used, not a constant
FT_PER_RAD_E = [1.5e7 + 1000.0 * k for k in range(K)]
FT_PER_RAD_N = [2.09e7 + 2000.0 * k for k in range(K)]
LINS = ("legacy", "best_estimate")

# ANEES of each group in each window (design A, legacy); other designs and the other
# linearization add small offsets (anees()).
ANEES = {"position": (1.004, 0.412, 1.12), "velocity": (0.81, 0.33, 0.95),
         "attitude": (4.6213, 2.43, 3.9), "clock": (0.98, 0.57, 1.01),
         "altimeter": (1.21, 0.62, 1.05), "accelerometer": (1.5, 1.1, 0.9)}
BAND = {1: (0.62, 1.45), 2: (0.71, 1.32), 3: (0.76, 1.26)}    # per dim, N runs (made up)


def states(d):
    return COMMON + ALT[d]


def anees(g, w, d, lin):
    base = ANEES[g][("pre_jam", "jam", "post_jam").index(w)]
    return round(base + 0.01 * ALL_DESIGNS.index(d) + (0.2 if lin == "best_estimate" else 0.0), 6)


def verdict(a, band):
    return "consistent" if band[0] <= a <= band[1] else (
        "overconfident" if a > band[1] else "underconfident")


def dist(center, spread):
    """A distribution entry: n, mean, median, p90, p99, min, max."""
    return {"n": 40, "mean": center + 0.1 * spread, "median": center,
            "p90": center + 1.28 * spread, "p99": center + 2.33 * spread,
            "min": center - 2.0 * spread, "max": center + 2.6 * spread}


def prob(k, n):
    p = k / n
    half = 1.96 * math.sqrt(max(p * (1 - p), 0.01) / n)
    return {"k": k, "n": n, "p": p, "ci95": [max(0.0, p - half), min(1.0, p + half)]}


def design_stats(d, lin, scale=1.0, seff_sigma=0.01, dh_rms=20.0, alt_verdict_anees=None):
    n = len(states(d))
    di = ALL_DESIGNS.index(d)
    li = LINS.index(lin)
    rms = [[(10.0 + k) * (1 + 0.1 * di) * (1e-6 if j < 2 else 1.0) for j in range(n)]
           for k in range(K)]
    sig = [[(11.0 + k) * (1 + 0.1 * di) * (1e-6 if j < 2 else 1.0) for j in range(n)]
           for k in range(K)]
    i_dh = 2
    for k in range(K):
        rms[k][i_dh] = dh_rms * scale
        sig[k][i_dh] = 18.0
    if d == "C":
        for k in range(K):
            sig[k][n - 1] = 0.05 if k == 0 else seff_sigma
            rms[k][n - 1] = 0.004
    groups = {}
    design_groups = dict(GROUPS)
    if d == "D":
        design_groups.update(altimeter=[15, 16, 17], accelerometer=D_ACCEL)
    for g, idx in design_groups.items():
        idx = idx if idx is not None else list(range(15, n))
        dim = len(idx)
        band = list(BAND[min(dim, 3)])
        wins = {}
        for w in ("pre_jam", "jam", "post_jam"):
            a = anees(g, w, d, lin)
            if g == "altimeter" and alt_verdict_anees is not None and w == "pre_jam":
                a = alt_verdict_anees
            wins[w] = {"anees": a, "frac_cycles_in_band": 0.03 if a > band[1] else 0.93,
                       "verdict": verdict(a, band)}
        groups[g] = {"states": [states(d)[i] for i in idx], "dim": dim,
                     "anees": [anees(g, "pre_jam", d, lin)] * K, "band95": band,
                     "windows": wins}
    nis = {}
    for m, base in (("pr", 1.02), ("prr", 0.97)):
        per = [None if j else base + 0.01 * di for j in JAMMED]
        cnt = [0 if j else 8 for j in JAMMED]
        wins = {w: {"nis": base + 0.01 * di + 0.1 * li + (0.0 if w == "pre_jam" else 0.05),
                    "frac_cycles_in_band": 0.9, "verdict": "consistent"}
                for w in ("pre_jam", "post_jam")}
        wins["jam"] = {"nis": None, "frac_cycles_in_band": None, "verdict": None}
        nis[m] = {"per_cycle": per, "n": cnt, "windows": wins}
    if d == "D":      # the baro measurement: every cycle, in jamming too
        nis["baro"] = {"per_cycle": [0.95] * K, "n": [40] * K,
                       "windows": {w: {"nis": 0.95 + 0.01 * i, "frac_cycles_in_band": 0.9,
                                       "verdict": "consistent", "band95": [0.9, 1.1]}
                                   for i, w in enumerate(("pre_jam", "jam", "post_jam"))}}
    held = {"A": 0.004, "B": 1400.0, "C": 0.069, "D": 0.003}[d]
    return {
        "states": states(d), "n_runs": 40,
        "per_cycle": {"mean_err": [[0.1 * v for v in r] for r in rms], "rms_err": rms,
                      "rms_sigma": sig, "nees": [[1.0 + 0.01 * j for j in range(n)]
                                                 for _ in range(K)]},
        "nees_band95_state": [0.62, 1.45],
        "groups": groups, "nis": nis,
        "jam": {"peak_abs_dh_ft": dist((400.0 + 300.0 * di) * scale, 50.0),
                "min_dh_ft": dist(-300.0 - 100 * di, 40.0),
                "max_dh_ft": dist(500.0 + 200 * di, 60.0),
                "peak_abs_dvz_fps": dist((2.1 + 2.6 * di) * scale, 0.5),
                "held_est": dist(held, 0.1 * held), "held_err": dist(0.1 * held, 0.01 * held)},
        "prejam": {"rms_east_ft": dist(6.1 + di, 1.0), "rms_north_ft": dist(6.3 + di, 1.0),
                   "rms_dh_ft": dist(9.0 + di, 1.0),
                   "mean_north_ft": dist(29.5 if lin == "legacy" else 0.8, 2.0)},
    }


def lin_stats(lin, designs=DESIGNS, scale=1.0, cb_dh=300.0, cb_dvz=2.6, **kw):
    out = {"designs": {d: design_stats(d, lin, scale=scale, **kw) for d in designs}}
    out["none"] = {"per_cycle": {"rms_err": [[100.0 + k] * 6 for k in range(K)],
                                 "mean_err": [[10.0 + k] * 6 for k in range(K)]},
                   "jam": {"peak_abs_dh_ft": dist(1200.0, 200.0),
                           "peak_abs_dvz_fps": dist(4.6, 0.4)}}
    out["probabilities"] = {
        "A_smallest_peak_abs_dh": prob(33, 40), "A_smallest_peak_abs_dvz": prob(30, 40),
        "A_smallest_both": prob(25, 40), "C_dvz_above_ins": prob(8, 40),
        "C_dh_above_B": prob(21, 40), "C_dvz_above_B": prob(35, 40)}
    out["paired"] = {
        "C_minus_B_peak_abs_dh_ft": {"n": 40, "mean": cb_dh, "ci95": [cb_dh - 50.0,
                                                                      cb_dh + 50.0],
                                     "median": cb_dh - 10.0},
        "C_minus_B_peak_abs_dvz_fps": {"n": 40, "mean": cb_dvz, "ci95": [cb_dvz - 0.4,
                                                                         cb_dvz + 0.4],
                                       "median": cb_dvz - 0.1}}
    if "D" in designs and "A" in designs:
        out["probabilities"].update(D_dh_below_A=prob(36, 40), D_dvz_below_A=prob(38, 40))
        out["paired"].update(
            D_minus_A_peak_abs_dh_ft={"n": 40, "mean": -150.0, "ci95": [-180.0, -120.0],
                                      "median": -140.0},
            D_minus_A_peak_abs_dvz_fps={"n": 40, "mean": -1.2, "ci95": [-1.4, -1.0],
                                        "median": -1.1},
            D_over_A_peak_abs_dh_ft={"median": 0.62, "p90": 0.85},
            D_over_A_peak_abs_dvz_fps={"median": 0.41, "p90": 0.8})
    out["onset"] = {"alt_ft": dist(19000.0, 10.0), "e_po_ft": dist(770.0, 300.0),
                    "e_hsf": dist(0.0, 0.03)}
    return out


def axis(jam=JAM):
    """A point's own cycle axis, its jamming window jam = (start, end) s."""
    jammed = [1 if jam[0] <= t < jam[1] else 0 for t in T_S]
    return {"t_s": T_S, "jammed": jammed,
            "windows": {"pre_jam": [30.0, jam[0]], "jam": [jam[0], jam[1]],
                        "post_jam": [jam[1], T_S[-1]]},
            "jam_windows_s": [[jam[0], jam[1]]], "ft_per_rad_e": FT_PER_RAD_E,
            "ft_per_rad_n": FT_PER_RAD_N}


def point(index, sets, ok=40, failed=0, errors=(), lins=LINS, jam=JAM, **kw):
    p = {"index": index, "sets": dict(sets),
         "runs": {"requested": ok + failed, "ok": ok, "failed": failed},
         "errors": list(errors)}
    p["lin"] = {lin: lin_stats(lin, **kw) for lin in lins} if ok else {}
    if ok:
        p.update(axis(jam))
    return p


def definition(grid=None, designs=("A", "B", "C"), lins=LINS, count=40, name="synthetic"):
    return {"name": name, "scenario": "tools/scenarios/f4_mission_random.yaml",
            "designs": list(designs), "linearizations": list(lins),
            "seeds": {"first": 1, "count": count}, "block_size": 20,
            "set": {"gps.sigma_pr_ft": 20}, "grid": dict(grid or {}), "keep_runs": False}


def stats(points, defn):
    return {"format": "igi-campaign-stats", "version": 1, "software_version": "0.3.0-test",
            "definition": defn, "t_s": T_S, "jammed": JAMMED, "windows": WINDOWS,
            "jam_windows_s": JAM_WINDOWS, "ft_per_rad_e": FT_PER_RAD_E,
            "ft_per_rad_n": FT_PER_RAD_N, "points": points}


def single():
    """One point, A, B, C, both linearizations."""
    return stats([point(0, {})], definition())


def single_d():
    """One point, A, B, C and D (igi's design), both linearizations."""
    return stats([point(0, {}, designs=ALL_DESIGNS)], definition(designs=ALL_DESIGNS))


def sweep():
    """A 2 x 2 grid of onset altitude x initial e_po; C - B peak |dh| falls with altitude
    (300 - 0.01 (h - 13000)) and rises with e_po (+0.2 e_po)."""
    keys = {"maneuvers[7].altitude_ft": [13000, 25000], "error_sources.e_po.x0_ft": [0, 500]}
    pts = []
    i = 0
    for h in keys["maneuvers[7].altitude_ft"]:
        for e in keys["error_sources.e_po.x0_ft"]:
            cb = 300.0 - 0.01 * (h - 13000) + 0.2 * e
            pts.append(point(i, {"maneuvers[7].altitude_ft": h, "error_sources.e_po.x0_ft": e,
                                 "error_sources.e_po.draw": False},
                             designs=("B", "C"), cb_dh=cb, cb_dvz=cb / 100.0,
                             scale=cb / 300.0))
            i += 1
    defn = definition(grid=keys, designs=("B", "C"))
    defn["grid_keys"] = list(keys)   # the order stats.json keeps (its mappings are sorted)
    defn["set"] = {"error_sources.e_po.draw": "false"}
    defn["set_keys"] = ["error_sources.e_po.draw"]
    return stats(pts, defn)


def myers_butler():
    """Grid over the design-C variant: the random constant's e_seff 1-sigma collapses,
    its altitude error grows and its altimeter ANEES is overconfident."""
    key = "filter.design_c.scale_factor"
    pts = [point(0, {key: "random_walk"}, designs=("C",)),
           point(1, {key: "random_constant"}, designs=("C",), seff_sigma=0.0005,
                 dh_rms=75.0, alt_verdict_anees=37.5)]
    return stats(pts, definition(grid={key: ["random_walk", "random_constant"]},
                                 designs=("C",)))


def with_failures():
    """A grid whose second point cannot be flown (every run failed) and whose first lost
    two runs."""
    key = "jamming[0].start_s"
    pts = [point(0, {key: 685}, ok=38, failed=2,
                 errors=["seed 7: filter A: IGI_ERR_ENVELOPE at t = 912 s"]),
           point(1, {key: 5000}, ok=0, failed=40,
                 errors=["f4_mission_random.yaml:118: field 'jamming[0].start_s': outside "
                         "the mission (set by --set jamming[0].start_s=5000)"])]
    return stats(pts, definition(grid={key: [685, 5000]}))


def write_block(path, point_index, lin, designs, seed_first, values):
    """A block file (format version 1) with only the per-run rows: values[field] is a list
    over the runs (NaN for a failed run)."""
    fields = ["seed"] + sorted(k for k in values if k != "seed")
    n = len(values["seed"])
    payload = b"".join(struct.pack("<%dd" % len(fields), *[float(values[f][r]) for f in fields])
                       for r in range(n))
    header = {"format": "igi-campaign-block", "version": 1, "software_version": "0.3.0-test",
              "precision": "double", "scenario": "x.yaml", "sets": [], "linearization": lin,
              "designs": list(designs), "seed_first": seed_first, "seed_count": n, "n_ok": n,
              "runs": [{"seed": int(s), "status": "ok", "error": None}
                       for s in values["seed"]],
              "n_cycles": 0, "run_fields": fields,
              "arrays": [{"name": "runs", "shape": [n, len(fields)], "offset": 0}]}
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as fh:
        fh.write(b"IGICAMP 1\n")
        fh.write(json.dumps(header).encode() + b"\n")
        fh.write(payload)


def dump(st, path):
    """stats.json as the reduce step writes it (keys sorted, indent 1)."""
    with open(path, "w") as fh:
        json.dump(st, fh, sort_keys=True, indent=1)
        fh.write("\n")
