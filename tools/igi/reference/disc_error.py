"""disc_error.py -- bound the discretization error of host_sim/truth_model.c.

    PYTHONPATH=tools python3 -m igi.reference.disc_error [--json FILE]

The C model propagates one step per trajectory interval: the error sources
by their exact scalar discretization (mid-step value = conditional mean given
both ends), the navigation block (states 1-9, 11) by classical RK4 with F
linear in time between the two samples.  This script re-implements that
scheme in numpy (scheme_step: a mirror for analysis; the C code itself is
checked against truth_ref.propagate by tests/truth/test_truth_golden.c) and
measures, on the synthetic segment of the golden vectors and on the severe
segment (3-g turn entered in 1.5 s, 5-g pull-up, push-over):

1. the deterministic error: scheme vs the converged fourth-order Magnus
   solution (truth_ref.propagate, 8 substeps), max over the segment of
   |error_i| / max_t |x_i|, over the 54 states, at 10 Hz (and 1 Hz);
2. the covariance error: P after the segment from the scheme's one-step
   map (x' = M x + G w, M and G obtained by applying scheme_step to unit
   vectors) against Van Loan's Phi, Qd (F at the midpoint of 4 substeps),
   from P0 = 0 (noise only), as max_i |P_ii - P_ii,ref| / P_ii,ref over the
   states with P_ii,ref > 0;
3. the trajectory-sampling effect: the exact solution with the severe
   segment sampled at 10 Hz vs 100 Hz (F linear between samples is the
   model; the difference is what the sample rate costs).
"""
import argparse
import json
import math
import sys

import numpy as np

from igi.reference import truth_ref as tr

NAV = tr.NAV
SRC = [i for i in range(tr.N) if i not in NAV]


def source_beta(src, speed):
    if src["model"] == "markov_t":
        return src["beta"]
    if src["model"] == "markov_d":
        return speed / src["d"]
    return 0.0


def scheme_step(x, s0, s1, params, sources, w=None, F0=None, F1=None):
    """One step of the C scheme.  w: standard normal inputs in the C order
    (one per random-walk / Markov source, in state order), or None.
    F0, F1: F at s0 and s1 when the caller has them."""
    if F0 is None:
        F0 = tr.build_F(s0, params, sources)
    if F1 is None:
        F1 = tr.build_F(s1, params, sources)
    Fm = 0.5 * (F0 + F1)
    dt = s1["t"] - s0["t"]
    xn = np.array(x, dtype=float)
    xm = np.array(x, dtype=float)
    m = 0
    for i in SRC:
        src = sources[i]
        if src["model"] in ("rw", "dyn"):
            q = src.get("q", 0.0)
            if q > 0.0:
                if w is not None:
                    xn[i] += math.sqrt(q * dt) * w[m]
                m += 1
            xm[i] = 0.5 * (x[i] + xn[i])
        elif src["model"] in ("markov_t", "markov_d"):
            b0, b1 = source_beta(src, s0["speed"]), source_beta(src, s1["speed"])
            a1, a2 = 0.125 * dt * (3 * b0 + b1), 0.125 * dt * (b0 + 3 * b1)
            p1, p2 = math.exp(-a1), math.exp(-a2)
            v1, v2, v12 = -math.expm1(-2 * a1), -math.expm1(-2 * a2), -math.expm1(-2 * (a1 + a2))
            xn[i] = p1 * p2 * x[i]
            if w is not None:
                xn[i] += src["sigma"] * math.sqrt(v12) * w[m]
            m += 1
            xm[i] = (p1 * v2 * x[i] + p2 * v1 * xn[i]) / v12 if v12 > 0 else 0.5 * (x[i] + xn[i])
    bu, tu, ag, tru = tr.I["bu"], tr.I["tu"], tr.I["aging"], tr.I["tru"]
    xn[bu] += 0.5 * dt * (x[ag] + xn[ag])
    xm[bu] = 0.5 * (x[bu] + xn[bu])
    xn[tu] += dt / 6 * (x[bu] + x[tru] + 4 * (xm[bu] + xm[tru]) + xn[bu] + xn[tru])

    def f(F, y, s):
        return F[NAV][:, NAV] @ y + F[NAV][:, SRC] @ s

    y = x[NAV]
    k1 = f(F0, y, x[SRC])
    k2 = f(Fm, y + 0.5 * dt * k1, xm[SRC])
    k3 = f(Fm, y + 0.5 * dt * k2, xm[SRC])
    k4 = f(F1, y + dt * k3, xn[SRC])
    xn[NAV] = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return xn


def n_noise(sources):
    return sum(1 for i in SRC
               if (sources[i]["model"] in ("rw", "dyn") and sources[i].get("q", 0) > 0)
               or sources[i]["model"] in ("markov_t", "markov_d"))


def deterministic_error(seg, params, sources, every=1):
    sub = seg[::every]
    x0 = tr.initial_state(sub[0], params, sources)
    ref = tr.propagate(seg, x0, params, sources, substeps=8)[::every]
    x = x0.copy()
    xs = [x]
    for k in range(1, len(sub)):
        x = scheme_step(x, sub[k - 1], sub[k], params, sources)
        xs.append(x)
    xs = np.array(xs)
    scale = np.max(np.abs(ref), axis=0)
    scale[scale == 0] = 1.0
    err = np.max(np.abs(xs - ref), axis=0) / scale
    return float(np.max(err)), tr.NAMES[int(np.argmax(err))]


def covariance_error(seg, params, sources):
    nw = n_noise(sources)
    D = tr.state_scale()
    P = np.zeros((tr.N, tr.N))
    Pr = np.zeros((tr.N, tr.N))
    zero = np.zeros(tr.N)
    for k in range(1, len(seg)):
        s0, s1 = seg[k - 1], seg[k]
        M = np.column_stack([scheme_step(np.eye(tr.N)[j], s0, s1, params, sources)
                             for j in range(tr.N)])
        G = np.column_stack([scheme_step(zero, s0, s1, params, sources, w=np.eye(nw)[m])
                             for m in range(nw)])
        P = M @ P @ M.T + G @ G.T
        # Van Loan on 4 substeps with F and q at each substep's midpoint
        F0, F1 = tr.build_F(s0, params, sources), tr.build_F(s1, params, sources)
        q0, q1 = tr.noise_density(s0, sources), tr.noise_density(s1, sources)
        dt = (s1["t"] - s0["t"]) / 4
        for j in range(4):
            a = (j + 0.5) / 4
            Phi, Qd = tr.van_loan((1 - a) * F0 + a * F1, (1 - a) * q0 + a * q1, dt, D)
            Pr = Phi @ Pr @ Phi.T + Qd
    d, dr = np.diag(P), np.diag(Pr)
    mask = dr > 0
    rel = np.abs(d[mask] - dr[mask]) / dr[mask]
    names = [tr.NAMES[i] for i in range(tr.N) if mask[i]]
    return float(np.max(rel)), names[int(np.argmax(rel))]


def sampling_effect(params, sources):
    fast = tr.severe_segment(60.0, 100.0)
    slow = tr.severe_segment(60.0, 10.0)
    x0 = tr.initial_state(slow[0], params, sources)
    xf = tr.propagate(fast, x0, params, sources, substeps=1)[::10]
    xs = tr.propagate(slow, x0, params, sources, substeps=4)
    scale = np.max(np.abs(xf), axis=0)
    scale[scale == 0] = 1.0
    err = np.max(np.abs(xs - xf), axis=0) / scale
    i = int(np.argmax(err))
    return float(err[i]), tr.NAMES[i], float(np.max(np.abs(xs[:, i] - xf[:, i])))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", help="write the figures to this JSON file")
    args = ap.parse_args()
    p = tr.default_params()
    src = tr.default_sources()
    out = {}
    for name, seg in (("golden", tr.synthetic_segment(60.0, 10.0)),
                      ("severe", tr.severe_segment(60.0, 10.0))):
        e10, s10 = deterministic_error(seg, p, src, 1)
        e1, s1 = deterministic_error(seg, p, src, 10)
        out[name + "_det_10hz"] = e10
        out[name + "_det_1hz"] = e1
        print("%-6s deterministic, 10 Hz steps: max scaled error %.2e (%s); 1 Hz steps: %.2e (%s)"
              % (name, e10, s10, e1, s1))
    seg = tr.severe_segment(20.0, 10.0)
    ce, cs = covariance_error(seg, p, src)
    out["severe_cov_rel_20s"] = ce
    print("severe covariance (20 s, 10 Hz, noise only): max relative diag error %.2e (%s)"
          % (ce, cs))
    se, ss, sa = sampling_effect(p, src)
    out["severe_sampling_10_vs_100hz"] = se
    print("severe trajectory sampled at 10 Hz vs 100 Hz: max scaled difference %.2e (%s, %.3g abs)"
          % (se, ss, sa))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(out, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
