"""The cross-check of a covariance analysis against a Monte Carlo campaign of the same
scenario, design and linearization (docs/covariance.md, "The cross-check").

The analysis gives, per cycle and filter state, the exact mean m and variance v of the
estimation error e, so the true RMS r = sqrt(m^2 + v).  A campaign of N independent runs
estimates it by r_hat = sqrt((1/N) sum e_i^2).  With e normal, e^2 has mean m^2 + v and
variance 2 v^2 + 4 m^2 v, so to first order

    sd(r_hat) / r = rho / sqrt(N),   rho = sqrt((v^2 + 2 m^2 v) / 2) / (m^2 + v) <= 1/sqrt(2)

(rho = 1/sqrt(2) for m = 0: the issue's +-1/sqrt(2N)).  The band of a cycle is
r (1 +- z rho / sqrt(N)).  The campaign's average NEES of a group of the ensemble, with
A = P^-1 C and b = m^T P^-1 m, has mean nu = tr A + b (what the analysis predicts) and
variance 2 tr(A^2) + 4 m^T P^-1 C P^-1 m <= 2 nu^2 per run, so its band is
nu (1 +- z sqrt(2) / sqrt(N)) (conservative: exact for a rank-one A).

compare() returns, per design and state (and the unaided INS's six), the fraction of
cycles inside the band, the largest relative difference, and every stretch of consecutive
cycles outside the band with its size; per design, group and window the analysis's NEES,
the campaign's ANEES and the band.
"""

import math

import numpy as np

from igi.campaign.stats import window_masks

from .covfile import NONE_STATES

DEFAULT_Z = 3.0


class CrossCheckError(Exception):
    """A campaign that cannot be compared with the analysis (the message says why)."""


def rms_rho(mean, var):
    """rho of the module docstring (elementwise; NaN where m^2 + v = 0)."""
    m2 = np.asarray(mean, dtype=float) ** 2
    v = np.asarray(var, dtype=float)
    ms = m2 + v
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(ms > 0, np.sqrt((v * v + 2.0 * m2 * v) / 2.0) / ms, np.nan)


def rms_band(mean, var, n_runs, z=DEFAULT_Z):
    """(lo, hi) of the campaign's RMS error of n_runs runs around the analysis's RMS."""
    r = np.sqrt(np.asarray(mean, dtype=float) ** 2 + np.asarray(var, dtype=float))
    half = z * rms_rho(mean, var) / math.sqrt(n_runs)
    return r * (1.0 - half), r * (1.0 + half)


def nees_band(nu, n_runs, z=DEFAULT_Z):
    """(lo, hi) of a campaign's ANEES of n_runs runs around the predicted NEES nu."""
    nu = np.asarray(nu, dtype=float)
    half = z * math.sqrt(2.0) / math.sqrt(n_runs)
    return np.maximum(nu * (1.0 - half), 0.0), nu * (1.0 + half)


def _stretches(t, outside, rel):
    """[{t0_s, t1_s, n_cycles, max_rel_diff}] of the runs of consecutive True in outside."""
    out = []
    k = 0
    n = len(outside)
    while k < n:
        if not outside[k]:
            k += 1
            continue
        j = k
        while j + 1 < n and outside[j + 1]:
            j += 1
        seg = rel[k:j + 1]
        i = int(np.argmax(np.abs(seg)))
        out.append({"t0_s": float(t[k]), "t1_s": float(t[j]), "n_cycles": j - k + 1,
                    "max_rel_diff": float(seg[i])})
        k = j + 1
    return out


def _align(t_cov, t_mc):
    """Indices (into the analysis, into the campaign) of the cycles both have."""
    a = {round(float(x), 6): i for i, x in enumerate(t_cov)}
    ia, ib = [], []
    for j, x in enumerate(t_mc):
        i = a.get(round(float(x), 6))
        if i is not None:
            ia.append(i)
            ib.append(j)
    return np.array(ia, dtype=int), np.array(ib, dtype=int)


def _states_check(t, mean, var, rms_mc, n_runs, z, names):
    lo, hi = rms_band(mean, var, n_runs, z)
    r = np.sqrt(mean ** 2 + var)
    out = {}
    for i, s in enumerate(names):
        ok = r[:, i] > 0
        with np.errstate(invalid="ignore", divide="ignore"):
            rel = np.where(ok, rms_mc[:, i] / np.where(ok, r[:, i], 1.0) - 1.0, np.nan)
        outside = ok & ((rms_mc[:, i] < lo[:, i]) | (rms_mc[:, i] > hi[:, i]))
        n_cmp = int(np.count_nonzero(ok))
        out[s] = {"n_cycles": n_cmp,
                  "frac_in_band": (float(1.0 - np.count_nonzero(outside) / n_cmp)
                                   if n_cmp else None),
                  "max_abs_rel_diff": (float(np.nanmax(np.abs(rel))) if n_cmp else None),
                  "band_rel_halfwidth_max": (float(np.nanmax(z * rms_rho(mean[:, i], var[:, i])
                                                             / math.sqrt(n_runs)))
                                             if n_cmp else None),
                  "outside": _stretches(t, outside, np.nan_to_num(rel))}
    return out


def _lin_entry(stats, lin):
    for p in stats.get("points") or []:
        if lin in (p.get("lin") or {}):
            return p["lin"][lin]
    raise CrossCheckError("the campaign has no ok runs of linearization %s" % lin)


def compare(cov, stats, z=DEFAULT_Z):
    """The cross-check of CovFile cov against the campaign stats (a stats.json dict, point
    0's entry of cov's linearization)."""
    h = cov.header
    lin = h["linearization"]
    entry = _lin_entry(stats, lin)
    t_mc = stats.get("t_s")
    if t_mc is None:
        raise CrossCheckError("the campaign's stats have no cycle axis t_s")
    ia, ib = _align(cov["cycle_t_s"], t_mc)
    if ia.size == 0:
        raise CrossCheckError("the campaign's cycles and the analysis's have no time in "
                              "common")
    t = np.asarray(cov["cycle_t_s"], dtype=float)[ia]
    wins = window_masks(t, np.asarray(cov["cycle_jammed"])[ia], h["windows"])
    out = {"z": z, "linearization": lin, "n_cycles_compared": int(ia.size),
           "n_cycles_analysis": int(h["n_cycles"]), "designs": {}}
    for d in h["designs"]:
        de = (entry.get("designs") or {}).get(d)
        if de is None:
            continue
        n_runs = int(de["n_runs"])
        names = cov.states(d)
        if list(de["states"]) != names:
            raise CrossCheckError("design %s: the campaign's states %s differ from the "
                                  "analysis's %s" % (d, de["states"], names))
        mean = cov[d + ".mean_err"][ia]
        var = cov[d + ".var_total"][ia]
        rms_mc = np.array(de["per_cycle"]["rms_err"], dtype=float)[ib]
        states = _states_check(t, mean, var, rms_mc, n_runs, z, names)
        groups = {}
        for gi, (g, _) in enumerate(cov.group_indices(d)):
            nu = np.asarray(cov[d + ".nees_pred"][:, gi], dtype=float)[ia]
            mc = np.array([np.nan if x is None else x
                           for x in de["groups"][g]["anees"]], dtype=float)[ib]
            lo, hi = nees_band(nu, n_runs, z)
            wout = {}
            for w, (m, _) in wins.items():
                m = m & np.isfinite(mc)
                if not np.any(m):
                    wout[w] = None
                    continue
                a = float(np.mean(nu[m]))
                b = float(np.mean(mc[m]))
                blo, bhi = nees_band(a, n_runs, z)
                wout[w] = {"predicted": a, "campaign": b, "band": [float(blo), float(bhi)],
                           "inside": bool(blo <= b <= bhi),
                           "frac_cycles_in_band": float(np.mean((mc[m] >= lo[m])
                                                                & (mc[m] <= hi[m])))}
            groups[g] = {"dim": int(de["groups"][g].get("dim", 0)), "windows": wout}
        out["designs"][d] = {"n_runs": n_runs, "states": states, "nees": groups}
    ne = entry.get("none")
    if ne is not None and entry.get("designs"):
        n_runs = min(int(v["n_runs"]) for v in entry["designs"].values())
        mean = cov["none.mean_err"][ia]
        var = np.sum(cov["none.var_src"], axis=1)[ia]
        rms_mc = np.array(ne["per_cycle"]["rms_err"], dtype=float)[ib]
        out["none"] = {"n_runs": n_runs,
                       "states": _states_check(t, mean, var, rms_mc, n_runs, z,
                                               list(NONE_STATES))}
    return out


def summary_rows(check):
    """[(design, state, frac_in_band, max_abs_rel_diff, n_stretches)] in file order."""
    rows = []
    for d, de in list(check["designs"].items()) + ([("none", check["none"])]
                                                   if "none" in check else []):
        for s, e in de["states"].items():
            rows.append((d, s, e["frac_in_band"], e["max_abs_rel_diff"], len(e["outside"])))
    return rows
