"""truth_ref.py -- independent numpy model of the 54-state truth error model
of AFAL-TR-77-208 (Tables 2-1 to 2-5), for golden vectors and for bounding
the discretization error of host_sim/truth_model.c.

Written from the report's tables and docs/spec/truth_model.md,
not from the C code: F is assembled as a dense matrix from its physical
pieces (Table 2-2a literally, the baro loop as a gradient of dhb, the gyro and
accelerometer error vectors in platform axes rotated by the wander angle).
Propagation: fourth-order Magnus integrator (two Gauss points) of
x' = F(t) x with F linear in time between trajectory samples, each step by a
scaled matrix exponential (scaling and squaring, Taylor series).

Determinism: the golden files made from this model regenerate byte for byte
on any machine, so every product goes through detmath.mm/mv/dot (no BLAS) and
every sin, cos, tan, exp through detmath's correctly rounded ones (neither
numpy's SIMD functions nor the C library's); see detmath.py.

A sample is a dict with keys t, lat, lon, alt, ve, vn, vu, speed, fe, fn,
fu, wander (report units: ft, s, rad).

Usage as a library (gen_truth_golden.py, disc_error.py); run directly
    PYTHONPATH=tools python3 -m igi.reference.truth_ref
to print the Section 2.5 initial values and a self-check.
"""
import math

import numpy as np

from igi.reference import detmath as dm
from igi.reference.detmath import cos, sin, tan

# ---- constants (report units; same values as host_sim/sim_types.h) -------
FT_PER_M = 1.0 / 0.3048
FT_PER_NMI = 6076.115
G_STD = 32.174
OMEGA_E = 7.2921151467e-5
A_WGS84_FT = 6378137.0 * FT_PER_M
DEG = math.pi / 180.0
ARCSEC = DEG / 3600.0
ARCMIN = DEG / 60.0
UG = 1.0e-6 * G_STD
DPH = DEG / 3600.0          # deg/hr in rad/s

NAMES = ["dlon", "dlat", "dh", "dve", "dvn", "dvz", "eps_e", "eps_n", "eps_z",
         "e_hsf", "dahat", "tu", "bu", "DXf", "DYf", "DZf",
         "DXx", "DXy", "DYx", "DYy", "DZy", "DZz", "DXxy", "DYxy", "DZyz",
         "GSFx", "GSFy", "GSFz", "XGy", "XGz", "YGx", "YGz", "ZGx", "ZGy",
         "ABx", "ABy", "ABz", "ASFx", "ASFy", "ASFz",
         "XAy", "XAz", "YAx", "YAz", "ZAx", "ZAy",
         "e_po", "dge", "dgn", "dgz", "aging", "tru", "c_sp", "tau_b"]
N = len(NAMES)
assert N == 54
I = {name: k for k, name in enumerate(NAMES)}
NAV = [I[n] for n in ("dlon", "dlat", "dh", "dve", "dvn", "dvz",
                      "eps_e", "eps_n", "eps_z", "dahat")]
SAMPLE_KEYS = ("t", "lat", "lon", "alt", "ve", "vn", "vu", "speed",
               "fe", "fn", "fu", "wander")


def default_params():
    """LN-15 loop gains (Section 2.2), g, R, Omega."""
    return {"k1": 3.0e-2, "k2": 3.0e-4, "k3": 1.0e-6, "g": G_STD,
            "R": A_WGS84_FT, "omega": OMEGA_E, "gains_on": True}


def default_sources():
    """Table 2-5 with the signs of docs/truth_model.md.  Each entry: model
    ('const', 'rw', 'markov_t', 'markov_d', 'dyn'), x0, and q (rw: density),
    beta (markov_t), d (markov_d, ft), sigma (markov)."""
    s = [{"model": "dyn", "x0": 0.0} for _ in range(N)]

    def const(name, x0):
        s[I[name]] = {"model": "const", "x0": x0}

    def rw(name, x0, q):
        s[I[name]] = {"model": "rw", "x0": x0, "q": q}

    def mk_d(name, sigma, d_nmi):
        s[I[name]] = {"model": "markov_d", "x0": sigma, "sigma": sigma,
                      "d": d_nmi * FT_PER_NMI}

    s[I["dve"]]["x0"] = 5.0
    s[I["dvn"]]["x0"] = 5.0
    s[I["dvz"]]["x0"] = 0.1
    s[I["eps_e"]]["x0"] = -1.0 * ARCMIN
    s[I["eps_n"]]["x0"] = 1.0 * ARCMIN
    s[I["eps_z"]]["x0"] = 5.0e-4
    level_q = dm.sq(0.003 * DPH) / 3600.0
    rw("DXf", 0.003 * DPH, level_q)
    rw("DYf", 0.003 * DPH, level_q)
    rw("DZf", -0.295 * DPH, dm.sq(0.005 * DPH) / 3600.0)
    rw("tu", 1000.0, 1.0)
    acc_q = dm.sq(10.0 * UG) / 3600.0
    rw("ABx", 50.0 * UG, acc_q)
    rw("ABy", 50.0 * UG, acc_q)
    rw("ABz", 100.0 * UG, acc_q)
    mk_d("e_po", 500.0, 250.0)
    mk_d("dge", 26.0 * UG, 10.0)
    mk_d("dgn", 17.0 * UG, 10.0)
    mk_d("dgz", 35.0 * UG, 60.0)
    s[I["tru"]] = {"model": "markov_t", "x0": 10.0, "sigma": 10.0, "beta": 1.0 / 7200.0}
    for name in ("DXx", "DXy", "DYx", "DYy", "DZy", "DZz"):
        const(name, 0.3 * DPH / G_STD)
    for name in ("DXxy", "DYxy", "DZyz"):
        const(name, 0.04 * DPH / dm.sq(G_STD))
    const("GSFx", 300e-6)
    const("GSFy", 300e-6)
    const("GSFz", 1000e-6)
    for name, sign in (("XGy", 1), ("XGz", -1), ("YGx", -1), ("YGz", 1),
                       ("ZGx", 1), ("ZGy", -1)):
        const(name, sign * 40.0 * ARCSEC)
    for name in ("ASFx", "ASFy", "ASFz"):
        const(name, 150e-6)
    const("XAy", -30.0 * ARCSEC)
    const("XAz", 180.0 * ARCSEC)
    const("YAx", 30.0 * ARCSEC)
    const("YAz", -180.0 * ARCSEC)
    const("ZAx", 30.0 * ARCSEC)
    const("ZAy", -30.0 * ARCSEC)
    const("e_hsf", 0.03)
    const("aging", 2.0e-7)
    const("bu", 1.0)
    const("c_sp", 1.54e-4)
    const("tau_b", 0.25)
    return s


def baro_gradient(smp):
    """d(dhb)/dx of Eq. 2-6: dhb = e_po + h e_hsf + c_sp v^2 - tau_b vz."""
    b = np.zeros(N)
    b[I["e_po"]] = 1.0
    b[I["e_hsf"]] = smp["alt"]
    b[I["c_sp"]] = dm.sq(smp["speed"])
    b[I["tau_b"]] = -smp["vu"]
    return b


def initial_state(smp, params, sources):
    """x(0): the sources' x0, then Section 2.5 (Eqs. 2-15 to 2-18; dh(0) is
    dhb(0), which is Eq. 2-17 in level flight)."""
    x = np.array([src["x0"] for src in sources], dtype=float)
    g, R = params["g"], params["R"]
    x[I["dlat"]] = -x[I["eps_e"]]
    x[I["dlon"]] = x[I["eps_n"]] / cos(smp["lat"])
    x[I["dh"]] = dm.dot(baro_gradient(smp), x)
    x[I["dahat"]] = (x[I["ABz"]] + x[I["ASFz"]] * g + x[I["dgz"]]
                     + 2.0 * g / R * x[I["dh"]])
    return x


def build_F(smp, params, sources):
    """Dense 54x54 fundamental matrix for one trajectory sample."""
    R, W, g = params["R"], params["omega"], params["g"]
    on = 1.0 if params["gains_on"] else 0.0
    k1, k2, k3 = on * params["k1"], on * params["k2"], on * params["k3"]
    L, v = smp["lat"], smp["speed"]
    ve, vn, vz = smp["ve"], smp["vn"], smp["vu"]
    fe, fn, fz = smp["fe"], smp["fn"], smp["fu"]
    cosL, tanL = cos(L), tan(L)
    # Table 2-3
    rho_e, rho_n, rho_z = -vn / R, ve / R, ve * tanL / R
    Om_n, Om_z = W * cos(L), W * sin(L)
    w_e, w_n, w_z = rho_e, rho_n + Om_n, rho_z + Om_z
    kz = vz / R
    F42 = 2 * (Om_n * vn + Om_z * vz) + rho_n * vn / dm.sq(cosL)
    F43 = rho_z * rho_e + rho_n * kz
    F44 = -rho_e * tanL - kz
    F52 = -2 * Om_n * ve - rho_n * ve / dm.sq(cosL)
    F53 = rho_n * rho_z - rho_e * kz
    F63 = 2 * g / R - (dm.sq(rho_n) + dm.sq(rho_e))
    F92 = w_n + rho_z * tanL
    # Table 2-2a, row by row, columns 1..9 (row 1 col 2: rho_z / cos L, the
    # OCR's rho_e corrected, docs/spec/truth_model.md section 2)
    A9 = [
        [0, rho_z / cosL, -rho_n / (R * cosL), 1 / (R * cosL), 0, 0, 0, 0, 0],
        [0, 0, rho_e / R, 0, 1 / R, 0, 0, 0, 0],
        [0, 0, 0, 0, 0, 1, 0, 0, 0],
        [0, F42, F43, F44, w_z + Om_z, -(w_n + Om_n), 0, -fz, fn],
        [0, F52, F53, -2 * w_z, -kz, rho_e, fz, 0, -fe],
        [0, -2 * Om_z * ve, F63, 2 * w_n, -2 * rho_e, 0, -fn, fe, 0],
        [0, 0, -rho_e / R, 0, -1 / R, 0, 0, w_z, -w_n],
        [0, -Om_z, -rho_n / R, 1 / R, 0, 0, -w_z, 0, w_e],
        [0, F92, -rho_z / R, tanL / R, 0, 0, w_n, -w_e, 0],
    ]
    F = np.zeros((N, N))
    F[:9, :9] = np.array(A9, dtype=float)
    # Table 2-2b and the dhb columns: loop on (dh - dhb), Eqs. 2-2 to 2-4
    e = baro_gradient(smp)
    e[I["dh"]] -= 1.0                     # d(dhb - dh)/dx
    F[I["dh"]] += k1 * e
    F[I["dvz"]] += k2 * e
    F[I["dahat"]] -= k3 * e
    F[I["dvz"], I["dahat"]] -= 1.0
    # platform axes: x = c E + s N, y = -s E + c N (wander angle alpha)
    c, s = cos(smp["wander"]), sin(smp["wander"])
    rot = np.array([[c, -s], [s, c]])     # platform (x, y) -> (E, N)
    fx, fy = dm.mv(rot.T.copy(), np.array([fe, fn]))
    wx, wy = dm.mv(rot.T.copy(), np.array([w_e, w_n]))
    # gyro drift rates in platform axes (Table 2-2c, docs/spec/truth_model.md section 4)
    Gp = np.zeros((3, N))
    for col, val in (("DXf", 1), ("DXx", fx), ("DXy", fy), ("DXxy", fx * fy),
                     ("GSFx", wx), ("XGy", Om_z), ("XGz", -wy)):
        Gp[0, I[col]] = val
    for col, val in (("DYf", 1), ("DYx", fx), ("DYy", fy), ("DYxy", fx * fy),
                     ("GSFy", wy), ("YGx", -Om_z), ("YGz", wx)):
        Gp[1, I[col]] = val
    for col, val in (("DZf", 1), ("DZy", fy), ("DZz", fz), ("DZyz", fy * fz),
                     ("GSFz", Om_z), ("ZGx", wy), ("ZGy", -wx)):
        Gp[2, I[col]] = val
    F[I["eps_e"]:I["eps_n"] + 1] += dm.mm(rot, Gp[:2])
    F[I["eps_z"]] += Gp[2]
    # accelerometer errors in platform axes (Eq. 2-5, Table 2-2d)
    Ap = np.zeros((3, N))
    for col, val in (("ABx", 1), ("ASFx", fx), ("XAy", -fz), ("XAz", fy)):
        Ap[0, I[col]] = val
    for col, val in (("ABy", 1), ("ASFy", fy), ("YAx", fz), ("YAz", -fx)):
        Ap[1, I[col]] = val
    for col, val in (("ABz", 1), ("ASFz", fz), ("ZAx", -fy), ("ZAy", fx)):
        Ap[2, I[col]] = val
    F[I["dve"]:I["dvn"] + 1] += dm.mm(rot, Ap[:2])
    F[I["dvz"]] += Ap[2]
    # gravity disturbances
    F[I["dve"], I["dge"]] += 1.0
    F[I["dvn"], I["dgn"]] += 1.0
    F[I["dvz"], I["dgz"]] += 1.0
    # Table 2-2e clock
    F[I["tu"], I["bu"]] = 1.0
    F[I["tu"], I["tru"]] = 1.0
    F[I["bu"], I["aging"]] = 1.0
    # sources' own dynamics
    for k, src in enumerate(sources):
        if src["model"] == "markov_t":
            F[k, k] -= src["beta"]
        elif src["model"] == "markov_d":
            F[k, k] -= v / src["d"]
    return F


def noise_density(smp, sources):
    """Diagonal of the Table 2-4 noise density matrix at a sample."""
    q = np.zeros(N)
    for k, src in enumerate(sources):
        if src["model"] == "rw":
            q[k] = src["q"]
        elif src["model"] == "markov_t":
            q[k] = 2.0 * src["beta"] * dm.sq(src["sigma"])
        elif src["model"] == "markov_d":
            q[k] = 2.0 * smp["speed"] / src["d"] * dm.sq(src["sigma"])
    return q


# ---- matrix exponential (scaling and squaring, Taylor) --------------------
def expm(A):
    """exp(A) by scaling and squaring with a degree-18 Taylor sum."""
    nrm = float(np.max(np.add.reduce(np.abs(A), axis=1)))
    sq = 0                    # smallest sq with nrm / 2^sq <= 0.25 (halving is exact)
    while nrm > 0.25:
        nrm *= 0.5
        sq += 1
    As = A / (2.0 ** sq)
    E = np.eye(A.shape[0])
    term = np.eye(A.shape[0])
    for k in range(1, 19):
        term = dm.mm(term, As) / k
        E = E + term
    for _ in range(sq):
        E = dm.mm(E, E)
    return E


# Balancing: typical magnitudes of the states (the exponential is taken of
# D^-1 F D, whose entries are of comparable size).
def state_scale():
    d = np.ones(N)
    d[I["dlon"]] = d[I["dlat"]] = 1e-4
    d[I["eps_e"]] = d[I["eps_n"]] = d[I["eps_z"]] = 1e-4
    d[I["dh"]] = 1e3
    d[I["dahat"]] = 1e-2
    d[I["tu"]] = 1e3
    for name in ("DXf", "DYf", "DZf"):
        d[I[name]] = 1e-7
    for name in ("DXx", "DXy", "DYx", "DYy", "DZy", "DZz"):
        d[I[name]] = 1e-8
    for name in ("DXxy", "DYxy", "DZyz"):
        d[I[name]] = 1e-10
    for name in ("GSFx", "GSFy", "GSFz", "ASFx", "ASFy", "ASFz"):
        d[I[name]] = 1e-4
    for name in ("XGy", "XGz", "YGx", "YGz", "ZGx", "ZGy",
                 "XAy", "XAz", "YAx", "YAz", "ZAx", "ZAy"):
        d[I[name]] = 1e-4
    for name in ("ABx", "ABy", "ABz", "dge", "dgn", "dgz"):
        d[I[name]] = 1e-3
    d[I["e_po"]] = 1e2
    d[I["e_hsf"]] = 1e-2
    d[I["aging"]] = 1e-7
    d[I["c_sp"]] = 1e-4
    d[I["tau_b"]] = 1e-1
    return d


def magnus_omega(F0, F1, dt, D):
    """Balanced Magnus exponent D^-1 Omega D over one step of x' = F(t) x, F
    linear from F0 to F1: fourth order, two Gauss points."""
    Dinv = 1.0 / D
    a = 0.5 - math.sqrt(3.0) / 6.0
    A1 = (1 - a) * F0 + a * F1
    A2 = a * F0 + (1 - a) * F1
    Om = 0.5 * dt * (A1 + A2) + (math.sqrt(3.0) / 12.0) * dt * dt * (dm.mm(A2, A1) - dm.mm(A1, A2))
    return Dinv[:, None] * Om * D[None, :]


def expm_mv(A, v):
    """exp(A) v with expm's scaling and Taylor sum, applied to the vector (2^sq
    times the degree-18 sum of A / 2^sq) instead of forming the matrix."""
    nrm = float(np.max(np.add.reduce(np.abs(A), axis=1)))
    sq = 0
    while nrm > 0.25:
        nrm *= 0.5
        sq += 1
    As = A / (2.0 ** sq)
    for _ in range(2 ** sq):
        term = v
        for k in range(1, 19):
            term = dm.mv(As, term) / k
            v = v + term
    return v


def propagate(samples, x0, params, sources, substeps=1):
    """Noise-free propagation along the sample list; returns the state at
    every sample (len(samples) x N).  substeps > 1 splits each interval
    (F still linear between the samples) for convergence checks."""
    D = state_scale()
    xs = np.zeros((len(samples), N))
    xs[0] = x0
    x = np.array(x0, dtype=float)
    Fk = build_F(samples[0], params, sources)
    for k in range(1, len(samples)):
        Fn = build_F(samples[k], params, sources)
        dt = samples[k]["t"] - samples[k - 1]["t"]
        for j in range(substeps):
            Fa = Fk + (Fn - Fk) * (j / substeps)
            Fb = Fk + (Fn - Fk) * ((j + 1) / substeps)
            x = D * expm_mv(magnus_omega(Fa, Fb, dt / substeps, D), x / D)
        xs[k] = x
        Fk = Fn
    return xs


def van_loan(F, q_diag, dt, D):
    """Phi and the discrete noise covariance Qd over dt for constant F and
    white-noise density diag(q) (Van Loan 1978), balanced by D."""
    n = F.shape[0]
    Dinv = 1.0 / D
    Fb = Dinv[:, None] * F * D[None, :]
    Qb = np.diag(q_diag * dm.sq(Dinv))
    M = np.zeros((2 * n, 2 * n))
    M[:n, :n] = -Fb * dt
    M[:n, n:] = Qb * dt
    M[n:, n:] = Fb.T * dt
    E = expm(M)
    Phib = E[n:, n:].T
    Qdb = dm.mm(Phib, E[:n, n:])
    Phi = D[:, None] * Phib * Dinv[None, :]
    Qd = D[:, None] * Qdb * D[None, :]
    return Phi, 0.5 * (Qd + Qd.T)


# ---- synthetic maneuvering segment -----------------------------------------
def synthetic_segment(duration_s=60.0, rate_hz=10.0, lat0_deg=42.5, lon0_deg=-71.0,
                      h0_ft=23335.0, speed_fps=819.0):
    """A short maneuvering flight path, analytic in time: a speed change,
    a heading sweep through a 3-g bank and back, a pull-up/push-over in
    flight-path angle, and a non-zero, varying wander angle.  Position is
    integrated from the velocity (trapezoid on a fine grid); specific force
    = acceleration + g up (Coriolis and transport terms left out: this path
    exercises F, it is not a flight-dynamics check)."""
    n = int(round(duration_s * rate_hz)) + 1
    t = np.arange(n) / rate_hz
    T = duration_s

    def kin(tt):
        s2 = dm.vsin(2 * np.pi * tt / T)
        spd = speed_fps + 40.0 * s2
        psi = np.deg2rad(90.0) + np.deg2rad(120.0) * dm.sq(dm.vsin(np.pi * tt / T))
        gam = np.deg2rad(12.0) * s2 * dm.vexp(-tt / T)
        cg = dm.vcos(gam)
        ve = spd * cg * dm.vsin(psi)
        vn = spd * cg * dm.vcos(psi)
        vu = spd * dm.vsin(gam)
        return spd, ve, vn, vu

    eps = 1e-4
    spd, ve, vn, vu = kin(t)
    _, ve_p, vn_p, vu_p = kin(t + eps)
    _, ve_m, vn_m, vu_m = kin(t - eps)
    ae, an, au = ((ve_p - ve_m) / (2 * eps), (vn_p - vn_m) / (2 * eps),
                  (vu_p - vu_m) / (2 * eps))
    # integrate position on a 100x finer grid
    fine = 100
    tf = np.linspace(0.0, t[-1], (n - 1) * fine + 1)
    _, vef, vnf, vuf = kin(tf)
    lat = np.zeros_like(tf)
    lon = np.zeros_like(tf)
    alt = np.zeros_like(tf)
    lat[0], lon[0], alt[0] = np.deg2rad(lat0_deg), np.deg2rad(lon0_deg), h0_ft
    R = A_WGS84_FT
    for k in range(1, len(tf)):
        dt = tf[k] - tf[k - 1]
        alt[k] = alt[k - 1] + 0.5 * dt * (vuf[k] + vuf[k - 1])
        lat[k] = lat[k - 1] + 0.5 * dt * (vnf[k] + vnf[k - 1]) / (R + alt[k - 1])
        lon[k] = lon[k - 1] + (0.5 * dt * (vef[k] + vef[k - 1])
                               / ((R + alt[k - 1]) * cos(float(lat[k - 1]))))
    out = []
    for k in range(n):
        j = k * fine
        out.append({"t": float(t[k]), "lat": float(lat[j]), "lon": float(lon[j]),
                    "alt": float(alt[j]), "ve": float(ve[k]), "vn": float(vn[k]),
                    "vu": float(vu[k]), "speed": float(spd[k]),
                    "fe": float(ae[k]), "fn": float(an[k]), "fu": float(au[k] + G_STD),
                    "wander": float(0.3 + 0.004 * t[k])})
    return out


def severe_segment(duration_s=60.0, rate_hz=10.0, lat0_deg=42.5, h0_ft=15000.0,
                   speed_fps=819.0):
    """A harsher path for the discretization bound: a 3-g level turn
    entered and left in 1.5 s (bank 70.5 deg), then a 5-g pull-up and a
    push-over, speed 819 ft/s; the load factor n(t) and the turn rate follow
    smooth steps (specific force ramps of about 2 g/s).  Specific force =
    acceleration + g up (frame terms left out, as in synthetic_segment).
    Only for disc_error's bound (no golden file): plain numpy sin/cos."""
    def smooth(t, t0, t1):
        u = np.clip((t - t0) / (t1 - t0), 0.0, 1.0)
        return u * u * (3 - 2 * u)

    def state(tt):
        # heading rate of a 3-g coordinated turn: g sqrt(n^2-1) / V
        turn = smooth(tt, 5.0, 6.5) - smooth(tt, 25.0, 26.5)
        psid = G_STD * math.sqrt(8.0) / speed_fps * turn
        # vertical: flight-path rate of a 5-g pull-up then a push-over
        pull = smooth(tt, 32.0, 33.0) - smooth(tt, 36.0, 37.0)
        push = smooth(tt, 40.0, 41.0) - smooth(tt, 44.0, 45.0)
        gamd = G_STD * (4.0 * pull - 2.0 * push) / speed_fps
        return psid, gamd

    fine = 200
    n = int(round(duration_s * rate_hz)) + 1
    tf = np.linspace(0.0, duration_s, (n - 1) * fine + 1)
    psid = np.zeros_like(tf)
    gamd = np.zeros_like(tf)
    for k, tt in enumerate(tf):
        psid[k], gamd[k] = state(tt)
    dtf = tf[1] - tf[0]
    psi = np.deg2rad(90.0) + np.concatenate(([0.0], np.cumsum(0.5 * dtf * (psid[1:] + psid[:-1]))))
    gam = np.concatenate(([0.0], np.cumsum(0.5 * dtf * (gamd[1:] + gamd[:-1]))))
    V = speed_fps
    ve = V * np.cos(gam) * np.sin(psi)
    vn = V * np.cos(gam) * np.cos(psi)
    vu = V * np.sin(gam)
    # accelerations of the velocity vector
    ae = V * (-np.sin(gam) * gamd * np.sin(psi) + np.cos(gam) * np.cos(psi) * psid)
    an = V * (-np.sin(gam) * gamd * np.cos(psi) - np.cos(gam) * np.sin(psi) * psid)
    au = V * np.cos(gam) * gamd
    R = A_WGS84_FT
    lat = np.zeros_like(tf)
    lon = np.zeros_like(tf)
    alt = np.zeros_like(tf)
    lat[0], alt[0] = np.deg2rad(lat0_deg), h0_ft
    for k in range(1, len(tf)):
        alt[k] = alt[k - 1] + 0.5 * dtf * (vu[k] + vu[k - 1])
        lat[k] = lat[k - 1] + 0.5 * dtf * (vn[k] + vn[k - 1]) / (R + alt[k - 1])
        lon[k] = lon[k - 1] + (0.5 * dtf * (ve[k] + ve[k - 1])
                               / ((R + alt[k - 1]) * math.cos(lat[k - 1])))
    out = []
    for k in range(n):
        j = k * fine
        out.append({"t": float(tf[j]), "lat": float(lat[j]), "lon": float(lon[j]),
                    "alt": float(alt[j]), "ve": float(ve[j]), "vn": float(vn[j]),
                    "vu": float(vu[j]), "speed": V, "fe": float(ae[j]), "fn": float(an[j]),
                    "fu": float(au[j] + G_STD), "wander": 0.0})
    return out


if __name__ == "__main__":
    p = default_params()
    src = default_sources()
    s0 = {"t": 0.0, "lat": 42.5 * DEG, "lon": 0.0, "alt": 23335.0, "ve": 819.0, "vn": 0.0,
          "vu": 0.0, "speed": 819.0, "fe": 0.0, "fn": 0.0, "fu": G_STD, "wander": 0.0}
    x0 = initial_state(s0, p, src)
    print("dh(0)  = %.3f ft (Eq. 2-17)" % x0[I["dh"]])
    print("dahat(0) = %.5e ft/s^2 (Eq. 2-18; the report prints 1.38e-2)" % x0[I["dahat"]])
    seg = synthetic_segment(10.0)
    xa = propagate(seg, initial_state(seg[0], p, src), p, src)
    xb = propagate(seg, initial_state(seg[0], p, src), p, src, substeps=4)
    print("Magnus self-convergence over 10 s (max rel): %.2e"
          % np.max(np.abs(xa[-1] - xb[-1]) / (np.abs(xb[-1]) + 1e-30)))
