"""gen_ud_golden.py -- write the U-D kernel golden vectors as C sources.

    PYTHONPATH=tools python3 -m igi.reference.gen_ud_golden --out tests/golden

writes tests/golden/ud_golden.h and tests/golden/ud_golden.c (CMSIS-DSP
style: numpy-made test patterns compiled into the test as const data, so
they run on the target too).  The C test that checks regeneration runs this
with --out <temporary dir> and compares the files byte for byte.

Reproducibility: inputs come from numpy's legacy RandomState (its stream is
frozen) drawn as integers and scaled by powers of two, so every input is a
short dyadic rational, exact in float and in double (the float build starts
from the very same numbers) and printed exactly.  Expected values are
computed with 50-digit decimal arithmetic (ud_ref.hp_*), never with BLAS,
then rounded once to double and printed with %.17g: the files do not depend
on the CPU, the BLAS or the numpy version.

Cases (see ud_golden.h for the layout):
* "well" n = 1..17: P0 = (B B^T + 8 (n + 4) I) / 64 with B integers in
  [-8, 8] (correlation condition number about 10), Phi = I + k/256 (|k| <=
  32), G = k/16, q = k/64 >= 0 (some zero), h = k/16, r = k/64 > 0.
* "ill": the same structure scaled by S = diag(2^e_i), e_i in [-18, 18]
  with both ends present (initial variances spread over 2^72 ~ 10^21.7),
  Phi = S Phi_c S^-1, G = S G_c, and a very precise measurement:
  r = 2^-40 h^T P_time h (direct: h = e_0, the state with the huge prior;
  dense: h = h_c S^-1).
* robustness sequence (n = 4: position ft, velocity ft/s, acceleration bias
  ft/s^2, clock bias ft; dt = 1 s): a huge position prior and a very precise
  pseudo-range-like measurement of position + clock, time update and
  measurement repeated UD_ROBUST_STEPS times; the reference P after each
  step.
"""
import argparse
import math
import os
import sys

import numpy as np

from igi.reference import ud_ref

SEED = 77208            # from the report number AFAL-TR-77-208
REGEN = "PYTHONPATH=tools python3 -m igi.reference.gen_ud_golden --out tests/golden"
# noise inputs p for the well-conditioned case of dimension n (p = 0, p > n,
# p < n and p = n all appear)
P_OF_N = {1: 2, 2: 0, 3: 3, 4: 1, 5: 5, 6: 2, 7: 7, 8: 3, 9: 9, 10: 4,
          11: 11, 12: 5, 13: 13, 14: 6, 15: 15, 16: 7, 17: 17}
# ill-conditioned cases: (n, p, kind of measurement)
ILL_CASES = [(2, 1, "direct"), (5, 3, "dense"), (9, 4, "direct"),
             (17, 6, "dense"), (17, 2, "direct")]
ILL_EXP = 18            # scales 2^-18 .. 2^18 (variances 2^-36 .. 2^36)
PRECISE = 40            # r = 2^-PRECISE * h^T P h (very precise measurement)

# Robustness sequence (all values dyadic, exact in float).
ROBUST_STEPS = 20
ROBUST_P0 = [            # ft, ft/s, ft/s^2, ft
    [2.0**33, 2.0**21, 0.0, 2.0**26],
    [2.0**21, 2.0**14, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [2.0**26, 0.0, 0.0, 2.0**20]]
ROBUST_PHI = [[1.0, 1.0, 0.5, 0.0],
              [0.0, 1.0, 1.0, 0.0],
              [0.0, 0.0, 1.0, 0.0],
              [0.0, 0.0, 0.0, 1.0]]
ROBUST_G = [[0.0, 0.0], [1.0, 0.0], [0.0, 0.0], [0.0, 1.0]]
ROBUST_Q = [2.0**-6, 2.0**-2]   # (ft/s)^2, ft^2 per step
ROBUST_H = [1.0, 0.0, 0.0, 1.0]
ROBUST_R = 2.0**-7              # ft^2: sigma 0.09 ft against a 92,700 ft prior


class Rng:
    """Integer draws from the frozen legacy stream."""

    def __init__(self, seed):
        self.rs = np.random.RandomState(seed)

    def ints(self, lo, hi, shape):
        """Integers in [lo, hi] inclusive, as a nested list of Python ints."""
        return self.rs.randint(lo, hi + 1, size=shape, dtype=np.int64).tolist()


def corr_block(rng, n, ridge):
    """Integer matrix B B^T + ridge I (symmetric positive definite)."""
    b = rng.ints(-8, 8, (n, n))
    c = [[sum(b[i][k] * b[j][k] for k in range(n)) for j in range(n)]
         for i in range(n)]
    for i in range(n):
        c[i][i] += ridge
    return c


def base_inputs(rng, n, p):
    """Unscaled inputs (dyadic floats)."""
    c = corr_block(rng, n, 8 * (n + 4))
    p0 = [[c[i][j] / 64.0 for j in range(n)] for i in range(n)]
    k = rng.ints(-32, 32, (n, n))
    phi = [[(1.0 if i == j else 0.0) + k[i][j] / 256.0 for j in range(n)]
           for i in range(n)]
    g = [[x / 16.0 for x in row] for row in rng.ints(-16, 16, (n, p))] \
        if p > 0 else [[] for _ in range(n)]
    q = [x / 64.0 for x in rng.ints(0, 64, (p,))] if p > 0 else []
    h = [x / 16.0 for x in rng.ints(-16, 16, (n,))]
    if all(x == 0.0 for x in h):
        h[0] = 1.0
    r = rng.ints(1, 64, (1,))[0] / 64.0
    res = rng.ints(-32, 32, (1,))[0] / 16.0
    return p0, phi, g, q, h, r, res


def expected(p0, phi, g, q, h, r, res):
    """High-precision P_time, P_meas, dx, s (rounded to double)."""
    hp = ud_ref.to_hp
    pt = ud_ref.hp_time_update(hp(p0), hp(phi), hp(g), hp(q))
    pm, dx, s = ud_ref.hp_meas_update(pt, hp(h), hp(r), hp(res))
    return pt, pm, dx, s


def make_well(rng, n):
    p = P_OF_N[n]
    p0, phi, g, q, h, r, res = base_inputs(rng, n, p)
    if n == 5:
        q[0] = 0.0          # a zero noise weight is legal
    return dict(name="well_n%02d" % n, kind="UD_GOLDEN_WELL", n=n, p=p,
                p0=p0, phi=phi, g=g, q=q, h=h, r=r, res=res)


def make_ill(rng, n, p, how):
    c0, phic, gc, q, hc, _, _ = base_inputs(rng, n, p)
    e = rng.ints(-ILL_EXP, ILL_EXP, (n,))
    e[0] = ILL_EXP
    if n > 1:
        e[n - 1] = -ILL_EXP
    p0 = [[math.ldexp(c0[i][j], e[i] + e[j]) for j in range(n)] for i in range(n)]
    phi = [[math.ldexp(phic[i][j], e[i] - e[j]) for j in range(n)]
           for i in range(n)]
    g = [[math.ldexp(x, e[i]) for x in gc[i]] for i in range(n)]
    if how == "direct":
        h = [1.0] + [0.0] * (n - 1)
    else:
        h = [math.ldexp(hc[i], -e[i]) for i in range(n)]
    # very precise measurement relative to the predicted h^T P h
    pt = ud_ref.hp_time_update(*(ud_ref.to_hp(a) for a in (p0, phi, g, q)))
    hph = float(sum(ud_ref.to_hp(h)[i] * pt[i][j] * ud_ref.to_hp(h)[j]
                    for i in range(n) for j in range(n)))
    ex = math.frexp(hph)[1]
    k = rng.ints(16, 31, (2,))
    r = math.ldexp(k[0] / 16.0, ex - PRECISE)
    res = math.ldexp((k[1] - 24) / 8.0, ex // 2)
    kind = "UD_GOLDEN_ILL_DIRECT" if how == "direct" else "UD_GOLDEN_ILL_DENSE"
    return dict(name="ill_n%02d_%s" % (n, how), kind=kind, n=n, p=p,
                p0=p0, phi=phi, g=g, q=q, h=h, r=r, res=res)


def robust_reference():
    """Reference P after each (time update, measurement) step."""
    hp = ud_ref.to_hp
    P = hp(ROBUST_P0)
    out = []
    for _ in range(ROBUST_STEPS):
        P = ud_ref.hp_time_update(P, hp(ROBUST_PHI), hp(ROBUST_G), hp(ROBUST_Q))
        P, _, _ = ud_ref.hp_meas_update(P, hp(ROBUST_H), hp(ROBUST_R), hp(0.0))
        out.append(ud_ref.to_float(P))
    return out


# --------------------------------------------------------------------------
# Self-checks (stdout only, never written to the files)
# --------------------------------------------------------------------------
def selfcheck(cases, robust):
    worst = 0.0
    for c in cases:
        pt, pm = c["exp"][0], c["exp"][1]
        ptf, pmf = ud_ref.to_float(pt), ud_ref.to_float(pm)
        # the numpy U-D algorithms in double agree with the 50-digit result
        u, d = ud_ref.ud_factor(c["p0"])
        if c["p"] > 0:
            u, d = ud_ref.ud_thornton(u, d, c["phi"], c["g"], c["q"])
        else:
            u, d = ud_ref.ud_thornton(u, d, c["phi"], np.zeros((c["n"], 0)), [])
        e_t = ud_ref.scaled_error(ud_ref.ud_to_cov(u, d), ptf)
        u, d, _, _ = ud_ref.ud_bierman(u, d, c["h"], c["r"], c["res"])
        e_m = ud_ref.scaled_error(ud_ref.ud_to_cov(u, d), pmf)
        if c["kind"] == "UD_GOLDEN_WELL":
            worst = max(worst, e_t, e_m)
        print("  %-16s n=%2d p=%2d  cond(corr) P_time %.1e P_meas %.1e  "
              "numpy-UD64 err %.1e %.1e" % (c["name"], c["n"], c["p"],
                                             ud_ref.corr_cond(ptf),
                                             ud_ref.corr_cond(pmf), e_t, e_m))
    if worst > 1e-12:
        raise SystemExit("self-check failed: numpy U-D vs 50-digit %.3g" % worst)
    cc = max(ud_ref.corr_cond(P) for P in robust)
    print("  robust: max cond(corr(P_ref)) over the sequence %.2e" % cc)
    for dt in (np.float32, np.float64):
        u, d = ud_ref.ud_factor(ROBUST_P0, dt)
        pk = np.array(ROBUST_P0, dtype=dt)
        e_ud = e_k = 0.0
        for s in range(ROBUST_STEPS):
            u, d = ud_ref.ud_thornton(u, d, ROBUST_PHI, ROBUST_G, ROBUST_Q, dt)
            u, d, _, _ = ud_ref.ud_bierman(u, d, ROBUST_H, ROBUST_R, 0.0, dt)
            pk = ud_ref.conv_time_update(pk, ROBUST_PHI, ROBUST_G, ROBUST_Q, dt)
            pk, _, _ = ud_ref.kalman_update(pk, ROBUST_H, ROBUST_R, 0.0, dt)
            e_ud = max(e_ud, ud_ref.scaled_error(ud_ref.ud_to_cov(u, d), robust[s]))
            e_k = max(e_k, ud_ref.scaled_error(pk, robust[s]))
        print("  robust preview (numpy %s): UD err %.2e, conventional %.2e"
              % (dt.__name__, e_ud, e_k))


# --------------------------------------------------------------------------
# C output
# --------------------------------------------------------------------------
def fmt(x):
    s = "%.17g" % x
    if not any(ch in s for ch in ".en"):
        s += ".0"
    return s


def c_array(name, values, per_line=4):
    vals = [fmt(v) for v in values]
    lines = []
    for i in range(0, len(vals), per_line):
        lines.append("    " + ", ".join(vals[i:i + per_line]) + ",")
    return "static const double %s[%d] = {\n%s\n};\n" % (name, len(vals),
                                                       "\n".join(lines))


def flat(m):
    return [x for row in m for x in row]


HEADER_NOTE = """ * GENERATED by tools/igi/reference/gen_ud_golden.py -- do not edit.
 * Regenerate from the repository root with exactly:
 *     %s
 * (CTest test ud_golden_regen checks that this reproduces the file.)""" % REGEN


def write_h(path):
    text = """/*
 * ud_golden.h -- golden vectors for the U-D kernel tests (tests/ud/).
%s
 *
 * Every value is a double; inputs are short dyadic numbers (exact in float
 * too), expected values come from 50-digit arithmetic rounded to double.
 * Symmetric matrices are packed like igi/ud.h: the upper triangle column by
 * column, element (i, j), i <= j, at j*(j+1)/2 + i.  Full matrices are
 * row-major with leading dimension = their column count.
 */
#ifndef UD_GOLDEN_H
#define UD_GOLDEN_H

#include <stddef.h>

#define UD_GOLDEN_SEED %d

/* ILL cases: scales 2^-%d..2^%d, r = 2^-%d h^T P_time h. */
typedef enum ud_golden_kind {
    UD_GOLDEN_WELL = 0,       /* correlation condition number ~10, unit scales */
    UD_GOLDEN_ILL_DENSE = 1,  /* h = h_c S^-1: all states in the measurement */
    UD_GOLDEN_ILL_DIRECT = 2  /* h = e_0: the state with the 2^36 prior */
} ud_golden_kind;

typedef struct ud_golden_case {
    const char *name;
    ud_golden_kind kind;
    size_t n;               /* states */
    size_t p;               /* noise inputs (columns of G), may be 0 */
    const double *p0;       /* packed initial covariance */
    const double *phi;      /* n x n transition */
    const double *g;        /* n x p noise input (NULL when p == 0) */
    const double *q;        /* p noise variances (NULL when p == 0) */
    const double *h;        /* n measurement gradient */
    double r;               /* measurement variance */
    double residual;        /* z - h^T x */
    const double *p_time;   /* packed Phi P0 Phi^T + G diag(q) G^T */
    const double *p_meas;   /* packed P_time - P_time h h^T P_time / s */
    const double *dx;       /* n: P_time h residual / s */
    double innov_var;       /* s = h^T P_time h + r */
} ud_golden_case;

extern const ud_golden_case ud_golden_cases[];
extern const size_t ud_golden_case_count;

/* Robustness sequence: UD_ROBUST_STEPS times (time update, then the scalar
 * measurement h, r); ud_robust_p_ref[k] is the packed reference P after
 * step k. */
#define UD_ROBUST_N %d
#define UD_ROBUST_P %d
#define UD_ROBUST_STEPS %d
#define UD_ROBUST_LEN %d
extern const double ud_robust_p0[UD_ROBUST_LEN];
extern const double ud_robust_phi[UD_ROBUST_N * UD_ROBUST_N];
extern const double ud_robust_g[UD_ROBUST_N * UD_ROBUST_P];
extern const double ud_robust_q[UD_ROBUST_P];
extern const double ud_robust_h[UD_ROBUST_N];
extern const double ud_robust_r;
extern const double ud_robust_p_ref[UD_ROBUST_STEPS][UD_ROBUST_LEN];

#endif /* UD_GOLDEN_H */
""" % (HEADER_NOTE, SEED, ILL_EXP, ILL_EXP, PRECISE, len(ROBUST_P0),
       len(ROBUST_Q), ROBUST_STEPS, len(ROBUST_P0) * (len(ROBUST_P0) + 1) // 2)
    with open(path, "w", newline="\n") as f:
        f.write(text)


def write_c(path, cases, robust):
    out = ["""/*
 * ud_golden.c -- golden vectors for the U-D kernel tests (tests/ud/).
%s
 * Seed %d.  Layout: ud_golden.h.
 */
#include "ud_golden.h"
""" % (HEADER_NOTE, SEED)]
    for i, c in enumerate(cases):
        pt, pm, dx, s = c["exp"]
        tag = "c%02d" % i
        out.append("\n/* %s: n = %d, p = %d */\n" % (c["name"], c["n"], c["p"]))
        out.append(c_array(tag + "_p0", ud_ref.packed(c["p0"])))
        out.append(c_array(tag + "_phi", flat(c["phi"])))
        if c["p"] > 0:
            out.append(c_array(tag + "_g", flat(c["g"])))
            out.append(c_array(tag + "_q", c["q"]))
        out.append(c_array(tag + "_h", c["h"]))
        out.append(c_array(tag + "_p_time", ud_ref.to_float(ud_ref.packed(pt))))
        out.append(c_array(tag + "_p_meas", ud_ref.to_float(ud_ref.packed(pm))))
        out.append(c_array(tag + "_dx", ud_ref.to_float(dx)))
    out.append("\nconst ud_golden_case ud_golden_cases[] = {\n")
    for i, c in enumerate(cases):
        tag = "c%02d" % i
        gq = ("%s_g, %s_q" % (tag, tag)) if c["p"] > 0 else "NULL, NULL"
        out.append("    {\"%s\", %s, %d, %d, %s_p0, %s_phi, %s, %s_h,\n"
                   "     %s, %s, %s_p_time, %s_p_meas, %s_dx, %s},\n"
                   % (c["name"], c["kind"], c["n"], c["p"], tag, tag, gq, tag,
                      fmt(c["r"]), fmt(c["res"]), tag, tag, tag,
                      fmt(float(c["exp"][3]))))
    out.append("};\n\nconst size_t ud_golden_case_count =\n"
               "    sizeof ud_golden_cases / sizeof ud_golden_cases[0];\n")
    out.append("\n/* Robustness sequence. */\n")
    for name, vals in (("ud_robust_p0", ud_ref.packed(ROBUST_P0)),
                       ("ud_robust_phi", flat(ROBUST_PHI)),
                       ("ud_robust_g", flat(ROBUST_G)),
                       ("ud_robust_q", ROBUST_Q),
                       ("ud_robust_h", ROBUST_H)):
        out.append(c_array(name, vals).replace("static const", "const"))
    out.append("const double ud_robust_r = %s;\n" % fmt(ROBUST_R))
    out.append("const double ud_robust_p_ref[UD_ROBUST_STEPS][UD_ROBUST_LEN] = {\n")
    for P in robust:
        vals = [fmt(v) for v in ud_ref.packed(P)]
        out.append("    {\n")
        for i in range(0, len(vals), 4):
            out.append("        " + ", ".join(vals[i:i + 4]) + ",\n")
        out.append("    },\n")
    out.append("};\n")
    with open(path, "w", newline="\n") as f:
        f.write("".join(out))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True, help="output directory")
    ap.add_argument("--quiet", action="store_true", help="no self-check report")
    args = ap.parse_args(argv)
    rng = Rng(SEED)
    cases = [make_well(rng, n) for n in range(1, 18)]
    cases += [make_ill(rng, n, p, how) for (n, p, how) in ILL_CASES]
    for c in cases:
        c["exp"] = expected(c["p0"], c["phi"], c["g"], c["q"], c["h"], c["r"],
                            c["res"])
    robust = robust_reference()
    if not args.quiet:
        selfcheck(cases, robust)
    os.makedirs(args.out, exist_ok=True)
    write_h(os.path.join(args.out, "ud_golden.h"))
    write_c(os.path.join(args.out, "ud_golden.c"), cases, robust)
    return 0


if __name__ == "__main__":
    sys.exit(main())
