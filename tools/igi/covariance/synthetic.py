"""A synthetic covariance file with known contents (numpy), for the tests and for trying
the tools before igi-covariance is built.

synthetic(...) returns (header, arrays) of a valid file: K 5-s cycles, one jamming window,
the designs' real state names and groups, one source per budget group plus a second
altimeter source, each source's contribution to a state's variance a known smooth function
of time (amplitude AMP[source] x the state's scale x a ramp that grows in the jamming
window for the vertical states), a small mean error, the filter's variance a fixed
fraction of the true one (so the NEES is known).  sample_stats(...) draws a Monte Carlo
"campaign" of N runs from those means and variances (independent normal errors per cycle)
and returns the part of a stats.json the cross-check reads.
"""

import numpy as np

from .covfile import FORMAT, NONE_STATES, VERSION

STATES = {
    "A": ["dlon", "dlat", "dh", "dve", "dvn", "dvz", "eps_e", "eps_n", "eps_z", "dtu",
          "dtru", "dxf", "dyf", "dzf", "daz", "e_po", "e_hsf"],
    "B": ["dlon", "dlat", "dh", "dve", "dvn", "dvz", "eps_e", "eps_n", "eps_z", "dtu",
          "dtru", "dxf", "dyf", "dzf", "daz", "e_bh"],
    "C": ["dlon", "dlat", "dh", "dve", "dvn", "dvz", "eps_e", "eps_n", "eps_z", "dtu",
          "dtru", "dxf", "dyf", "dzf", "daz", "e_seff"],
    "D": ["dlon", "dlat", "dh", "dve", "dvn", "dvz", "eps_e", "eps_n", "eps_z", "dtu",
          "dtru", "dxf", "dyf", "dzf", "daz", "e_po", "e_hsf", "c_sp", "ab_x", "ab_y"],
}
_COMMON_GROUPS = {"position": [0, 1, 2], "velocity": [3, 4, 5], "attitude": [6, 7, 8],
                  "clock": [9, 10]}
# The header's groups (version 2: per design, in GROUP_NAMES order; D's accelerometer).
GROUPS = {"A": dict(_COMMON_GROUPS, altimeter=[15, 16]),
          "B": dict(_COMMON_GROUPS, altimeter=[15]), "C": dict(_COMMON_GROUPS, altimeter=[15]),
          "D": dict(_COMMON_GROUPS, altimeter=[15, 16, 17], accelerometer=[18, 19])}
SOURCES = [
    {"name": "dve (initial)", "group": "initial navigation", "kind": "initial"},
    {"name": "DXf", "group": "gyro", "kind": "initial"},
    {"name": "ABz", "group": "accelerometer", "kind": "initial"},
    {"name": "dgz", "group": "gravity", "kind": "noise"},
    {"name": "e_po (initial)", "group": "altimeter e_po", "kind": "initial"},
    {"name": "e_po (noise)", "group": "altimeter e_po", "kind": "noise"},
    {"name": "e_hsf", "group": "altimeter e_hsf", "kind": "initial"},
    {"name": "c_sp", "group": "altimeter c_sp", "kind": "initial"},
    {"name": "tau_b", "group": "altimeter tau_b", "kind": "initial"},
    {"name": "tu", "group": "clock", "kind": "initial"},
    {"name": "pr noise", "group": "measurement noise", "kind": "measurement"},
    {"name": "rr noise", "group": "measurement noise", "kind": "measurement"},
    {"name": "baro noise", "group": "measurement noise", "kind": "measurement"},
]
# Relative size of each source's contribution (the same for every state): the e_po
# initial value is the largest, then the gyro, ... (the known answer of the table test).
AMP = np.array([0.5, 2.0, 1.0, 0.25, 8.0, 4.0, 3.0, 0.125, 0.0625, 1.5, 0.75, 0.375,
                0.03125])
FT_PER_RAD_E = 1.5486e7
FT_PER_RAD_N = 2.0907e7
FILTER_FRACTION = 0.5   # filter variance / true variance: NEES = (mean^2 + var) / (var / 2)
MEAN_FRACTION = 0.3     # mean error / true standard deviation


def _scale(name):
    """Typical standard deviation of a state, in its API units (rad, ft, ft/s, rad/s ...)."""
    return {"dlon": 5.0 / FT_PER_RAD_E, "dlat": 5.0 / FT_PER_RAD_N, "dh": 40.0,
            "dve": 0.1, "dvn": 0.1, "dvz": 0.5, "eps_e": 2e-5, "eps_n": 2e-5,
            "eps_z": 1e-4, "dtu": 10.0, "dtru": 0.1, "e_po": 100.0, "e_hsf": 0.01,
            "e_bh": 300.0, "e_seff": 0.02, "dh_ins": 300.0, "c_sp": 1e-4,
            "ab_x": 5e-3, "ab_y": 5e-3}.get(name, 1e-6)


def synthetic(k=60, designs=("A", "B", "C"), jam=(100.0, 200.0), amp=None):
    """(header, arrays) of a valid covariance file of k cycles at t = 5, 10, ... s with
    the jamming window jam = (start, end) s.  amp: the per-source amplitudes (default AMP).
    Contribution of source s to the variance of state i at cycle c:
        amp[s] / sum(amp) * scale_i^2 * ramp_i(t_c)
    ramp = 1 + 9 (t - start)/(end - start) inside the window for dh, dvz, dve, dvn and the
    position states (1 elsewhere, 10 after it), so the peak is at the window's end."""
    amp = AMP if amp is None else np.asarray(amp, dtype=float)
    t = 5.0 * np.arange(1, k + 1)
    jammed = ((t >= jam[0]) & (t < jam[1])).astype(float)
    w = amp / np.sum(amp)
    ramp = np.where(t < jam[0], 1.0,
                    np.where(t < jam[1], 1.0 + 9.0 * (t - jam[0]) / (jam[1] - jam[0]), 10.0))
    arrays = {"cycle_t_s": t, "cycle_jammed": jammed,
              "cycle_ft_per_rad_e": np.full(k, FT_PER_RAD_E),
              "cycle_ft_per_rad_n": np.full(k, FT_PER_RAD_N)}
    ns = len(SOURCES)
    for d in designs:
        names = STATES[d]
        n = len(names)
        var = np.empty((k, n))
        for i, s in enumerate(names):
            r = ramp if s in ("dlon", "dlat", "dh", "dve", "dvn", "dvz") else np.ones(k)
            var[:, i] = _scale(s) ** 2 * r
        vs = w[None, :, None] * var[:, None, :]
        arrays[d + ".var_src"] = vs
        arrays[d + ".var_total"] = np.sum(vs, axis=1)
        mean = MEAN_FRACTION * np.sqrt(var)
        arrays[d + ".mean_err"] = mean
        arrays[d + ".filter_var"] = FILTER_FRACTION * var
        nees = (mean ** 2 + var) / (FILTER_FRACTION * var)
        groups = [np.sum(nees[:, idx], axis=1) for idx in GROUPS[d].values()]
        arrays[d + ".nees_pred"] = np.stack(groups, axis=1)
    vi = np.stack([_scale(s) ** 2 * (4.0 if s in ("dh", "dvz") else 1.0) * np.ones(k)
                   for s in NONE_STATES], axis=1) * ramp[:, None]
    arrays["none.var_src"] = w[None, :, None] * vi[:, None, :] * np.ones((1, ns, 1))
    arrays["none.mean_err"] = MEAN_FRACTION * np.sqrt(vi)
    header = {"format": FORMAT, "version": VERSION, "software_version": "synthetic",
              "scenario": "synthetic", "sets": [], "linearization": "legacy",
              "designs": list(designs), "n_cycles": k,
              "windows": {"pre_jam_start_s": 20.0, "jam": [[float(jam[0]), float(jam[1])]]},
              "states": {d: STATES[d] for d in designs},
              "groups": {d: GROUPS[d] for d in designs},
              "sources": [dict(s) for s in SOURCES]}
    return header, arrays


def sample_stats(header, arrays, n_runs, seed=1):
    """The stats.json subset the cross-check reads (points[0].lin[linearization]: per
    design per_cycle rms_err, mean_err, groups.<g>.anees; none.per_cycle.rms_err; top-level
    t_s, jammed), from n_runs independent draws e ~ N(mean_err, var_total) per cycle and
    state (NEES from the filter variance, group sums of per-state squares: exact for the
    synthetic file's diagonal covariance)."""
    rng = np.random.default_rng(seed)
    lin = header["linearization"]
    out = {"designs": {}}
    for d in header["designs"]:
        m, v = arrays[d + ".mean_err"], arrays[d + ".var_total"]
        e = m[None] + np.sqrt(v)[None] * rng.standard_normal((n_runs,) + m.shape)
        nees1 = e ** 2 / arrays[d + ".filter_var"][None]
        groups = {}
        for g, idx in GROUPS[d].items():
            groups[g] = {"anees": np.mean(np.sum(nees1[:, :, idx], axis=2), axis=0),
                         "dim": len(idx)}
        out["designs"][d] = {"states": header["states"][d], "n_runs": n_runs,
                             "per_cycle": {"rms_err": np.sqrt(np.mean(e ** 2, axis=0)),
                                           "mean_err": np.mean(e, axis=0)},
                             "groups": groups}
    m = arrays["none.mean_err"]
    v = np.sum(arrays["none.var_src"], axis=1)
    e = m[None] + np.sqrt(v)[None] * rng.standard_normal((n_runs,) + m.shape)
    out["none"] = {"states": list(NONE_STATES),
                   "per_cycle": {"rms_err": np.sqrt(np.mean(e ** 2, axis=0)),
                                 "mean_err": np.mean(e, axis=0)}}
    return {"t_s": arrays["cycle_t_s"], "jammed": arrays["cycle_jammed"],
            "points": [{"index": 0, "runs": {"ok": n_runs}, "lin": {lin: out}}]}
