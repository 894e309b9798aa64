"""Write a synthetic filter input stream (docs/filter_inputs.md) for tests.

A stand-in for `igi-sim --dump-inputs` until that exists: a short, kinematically consistent
flight at the F-4 mission's start (42.5 N, 23,335 ft, 819 ft/s heading east), with a
coordinated 45-degree-bank turn to the south (40-80 s), a 5-degree descent (90-150 s) and
GPS jamming from 160 s to the end (200 s); a 24-satellite Walker 24/3/1 constellation of
circular 12-hour orbits at 63 degrees, of which the four of least GDOP above 5 degrees are
used; and measured-minus-computed pseudo-range and range-rate differences formed
nonlinearly on the WGS-84 ellipsoid from the true and the INS-indicated states.

With `--flight d` (the stream of design D's golden vectors, tests/golden/filter_stream_synth_d.txt)
the flight goes on maneuvering in jamming -- a 30-degree-bank turn (165-190 s) with a pull-up
into a 3-degree climb (170-175 s) and a push-over back to level (183-188 s), so that the
vertical and the horizontal specific force change between cycles with and without GPS --
the wander angle starts at 0.6 rad, and every cycle, jamming included, ends with a baro
record: the altimeter's reading minus the INS altitude, z = dh_b - dh + noise, with the true
baro error dh_b = e_po + e_hsf h + c_sp v^2 (Eq. 2-6 without the tau_b term, which the truth
here does not have) and white noise of 10 ft from a random stream of its own, so that no other
draw changes.

The INS errors come from a *linear* truth: the 17-state error model of filter design A
(filter_ref.f_matrix, evaluated along the true trajectory, a 4th-order series per 0.1-s
step) driven by the Section III noise densities, plus unmodelled terms that a real INS has
and the filters do not (horizontal accelerometer biases of 50 micro-g, a constant
static-pressure altimeter error c_sp v^2 and a constant altimeter scale factor).  The truth
is written to a second file when --truth is given.

Fixed seed and only machine-independent arithmetic (detmath.py: no BLAS, correctly
rounded sin/cos/tan/pow, numpy's legacy normal deviates from the frozen RandomState
stream with a correctly rounded log), so that the same command writes the same bytes on
any machine.

    PYTHONPATH=tools python3 -m igi.reference.make_stream --out tests/golden/filter_stream_synth.txt
    PYTHONPATH=tools python3 -m igi.reference.make_stream --flight d \
        --out tests/golden/filter_stream_synth_d.txt
"""

import argparse
import itertools
import math
import sys

import numpy as np

from igi.reference import detmath as dm
from igi.reference import filter_ref as fr
from igi.reference.detmath import cos, sin, tan

MU_FT3S2 = 3.986004418e14 * dm.cube(fr.FT_PER_M)
SIDEREAL_DAY_S = 86164.0905
GOLDEN_REL = "tests/golden/filter_stream_synth.txt"   # the committed stream this script writes
GOLDEN_D_REL = "tests/golden/filter_stream_synth_d.txt"  # ... with --flight d
INS_DT = 0.1               # 10 Hz INS (igi-sim's default rate)
SUB = 2                    # integration sub-steps per INS step (Simpson on the halves)
CYCLE_S = 5.0
DURATION_S = 200.0
JAM_START_S = 160.0        # no measurements for t > JAM_START_S
SEED = 20240611
BARO_SEED_TAG = 0x6261726F  # "baro": the baro noise's own stream, seeded seed ^ tag
SIGMA_BARO_FT = 10.0        # white noise of the altimeter reading (the filters' default)


# ---------------------------------------------------------------------------------------
# Trajectory: speed constant, bank and flight-path angle scheduled (piecewise linear).
# ---------------------------------------------------------------------------------------
LAT0 = 42.5 * fr.DEG
LON0 = -71.0 * fr.DEG
H0_FT = 23335.0
V_FPS = 819.0
HEADING0 = 90.0 * fr.DEG   # east
WANDER0 = 0.05             # rad, so that c = cos(alpha), s = sin(alpha) are exercised


def ramp(t, pts):
    """Piecewise-linear function through (t, value) points, constant outside."""
    if t <= pts[0][0]:
        return pts[0][1]
    for (t0, v0), (t1, v1) in itertools.pairwise(pts):
        if t <= t1:
            return v0 + (v1 - v0) * (t - t0) / (t1 - t0)
    return pts[-1][1]


def dramp(t, pts):
    """Derivative of ramp (right-continuous)."""
    for (t0, v0), (t1, v1) in itertools.pairwise(pts):
        if t0 <= t < t1:
            return (v1 - v0) / (t1 - t0)
    return 0.0


BANK = [(40.0, 0.0), (43.0, 45.0 * fr.DEG), (77.0, 45.0 * fr.DEG), (80.0, 0.0)]
GAMMA = [(90.0, 0.0), (95.0, -5.0 * fr.DEG), (145.0, -5.0 * fr.DEG), (150.0, 0.0)]


class Flight:
    """A flight profile: bank and flight-path schedules, initial wander angle, and
    whether the stream carries baro records."""

    def __init__(self, bank, gamma, wander0, baro):
        self.bank, self.gamma, self.wander0, self.baro = bank, gamma, wander0, baro


FLIGHTS = {
    # The stream of the A, B, C golden vectors (its bytes are fixed).
    "base": Flight(BANK, GAMMA, WANDER0, False),
    # Design D's: the base flight, then maneuvers in jamming, a larger wander angle and
    # baro records every cycle.
    "d": Flight(BANK + [(165.0, 0.0), (168.0, 30.0 * fr.DEG), (187.0, 30.0 * fr.DEG),
                        (190.0, 0.0)],
                GAMMA + [(170.0, 0.0), (175.0, 3.0 * fr.DEG), (183.0, 3.0 * fr.DEG),
                         (188.0, 0.0)],
                0.6, True),
}


def gravity(lat, h):
    """Normal gravity (Somigliana, WGS-84) with the free-air correction, ft/s^2."""
    s2 = dm.sq(sin(lat))
    g0 = 9.7803253359 * (1.0 + 0.00193185265241 * s2) / math.sqrt(1.0 - fr.WGS84_E2 * s2)
    return g0 * fr.FT_PER_M * (1.0 - 2.0 * h / fr.WGS84_A_FT)


def traj_rates(t, y, fl):
    """y = [lat, lon, h, heading, wander]; returns dy/dt and the ENU velocity."""
    lat, _lon, h, psi, _alpha = y
    gam = ramp(t, fl.gamma)
    phi = ramp(t, fl.bank)
    v_enu = (V_FPS * cos(gam) * sin(psi), V_FPS * cos(gam) * cos(psi),
             V_FPS * sin(gam))
    m, n = fr.radii(lat)
    psi_dot = fr.G_FPS2 * tan(phi) / V_FPS          # coordinated turn
    rho_z = v_enu[0] * tan(lat) / (n + h)
    return [v_enu[1] / (m + h), v_enu[0] / ((n + h) * cos(lat)), v_enu[2], psi_dot,
            -rho_z], v_enu                                # wander azimuth: alpha' = -rho_z


def specific_force(t, y, fl):
    """f = dv/dt + (2 Omega_ie + omega_en) x v - g, resolved in ENU (ft/s^2)."""
    lat, _lon, h, psi, _alpha = y
    gam = ramp(t, fl.gamma)
    gdot = dramp(t, fl.gamma)
    psi_dot = fr.G_FPS2 * tan(ramp(t, fl.bank)) / V_FPS
    ve = V_FPS * cos(gam) * sin(psi)
    vn = V_FPS * cos(gam) * cos(psi)
    vu = V_FPS * sin(gam)
    vdot = (V_FPS * (-sin(gam) * gdot * sin(psi) + cos(gam) * cos(psi) * psi_dot),
            V_FPS * (-sin(gam) * gdot * cos(psi) - cos(gam) * sin(psi) * psi_dot),
            V_FPS * cos(gam) * gdot)
    m, n = fr.radii(lat)
    w = (-vn / (m + h),
         ve / (n + h) + 2.0 * fr.OMEGA_E * cos(lat),
         ve * tan(lat) / (n + h) + 2.0 * fr.OMEGA_E * sin(lat))
    cross = (w[1] * vu - w[2] * vn, w[2] * ve - w[0] * vu, w[0] * vn - w[1] * ve)
    return (vdot[0] + cross[0], vdot[1] + cross[1], vdot[2] + cross[2] + gravity(lat, h))


def rk4(t, y, dt, fl):
    def f(tt, yy):
        return traj_rates(tt, yy, fl)[0]
    k1 = f(t, y)
    k2 = f(t + dt / 2, [a + dt / 2 * b for a, b in zip(y, k1, strict=True)])
    k3 = f(t + dt / 2, [a + dt / 2 * b for a, b in zip(y, k2, strict=True)])
    k4 = f(t + dt, [a + dt * b for a, b in zip(y, k3, strict=True)])
    return [a + dt / 6 * (b + 2 * c + 2 * d + e)
            for a, b, c, d, e in zip(y, k1, k2, k3, k4, strict=True)]


def true_trajectory(fl):
    """List of INS-rate samples: (t, y, v_enu, dv_enu over the step ending at t)."""
    y = [LAT0, LON0, H0_FT, HEADING0, fl.wander0]
    t = 0.0
    out = [(0.0, list(y), traj_rates(0.0, y, fl)[1], (0.0, 0.0, 0.0))]
    nsteps = int(round(DURATION_S / INS_DT))
    h = INS_DT / SUB
    for k in range(1, nsteps + 1):
        dv = [0.0, 0.0, 0.0]
        for _ in range(SUB // 2):
            fa = specific_force(t, y, fl)
            ym = rk4(t, y, h, fl)
            fm = specific_force(t + h, ym, fl)
            yb = rk4(t + h, ym, h, fl)
            fb = specific_force(t + 2 * h, yb, fl)
            for i in range(3):                      # Simpson over the pair of sub-steps
                dv[i] += (2 * h / 6.0) * (fa[i] + 4.0 * fm[i] + fb[i])
            y = yb
            t += 2 * h
        t = k * INS_DT
        out.append((t, list(y), traj_rates(t, y, fl)[1], tuple(dv)))
    return out


# ---------------------------------------------------------------------------------------
# Constellation: Walker 24/3/1, 63 deg, circular 12-hour (half sidereal day) orbits.
# ---------------------------------------------------------------------------------------
T_ORBIT = SIDEREAL_DAY_S / 2.0
A_ORBIT = dm.pow(MU_FT3S2 * dm.sq(T_ORBIT) / (4.0 * dm.sq(math.pi)), 1.0 / 3.0)
N_MOTION = 2.0 * math.pi / T_ORBIT
INCL = 63.0 * fr.DEG


def satellites(t_gps):
    """ECEF positions and ECEF-frame velocities of the 24 satellites at GPS time t (s)."""
    theta = fr.OMEGA_E * t_gps
    ct, st = cos(theta), sin(theta)
    sats = []
    for p in range(3):
        raan = 120.0 * fr.DEG * p
        cr, sr = cos(raan), sin(raan)
        ci, si = cos(INCL), sin(INCL)
        for j in range(8):
            u = 45.0 * fr.DEG * j + 15.0 * fr.DEG * p + N_MOTION * t_gps
            cu, su = cos(u), sin(u)
            r = (A_ORBIT * (cr * cu - sr * su * ci), A_ORBIT * (sr * cu + cr * su * ci),
                 A_ORBIT * su * si)
            v = (A_ORBIT * N_MOTION * (-cr * su - sr * cu * ci),
                 A_ORBIT * N_MOTION * (-sr * su + cr * cu * ci), A_ORBIT * N_MOTION * cu * si)
            # ECI -> ECEF: rotate by -theta about z; velocity relative to the earth.
            re = np.array([ct * r[0] + st * r[1], -st * r[0] + ct * r[1], r[2]])
            ve = np.array([ct * v[0] + st * v[1], -st * v[0] + ct * v[1], v[2]])
            ve = ve - np.array([-fr.OMEGA_E * re[1], fr.OMEGA_E * re[0], 0.0])
            sats.append((8 * p + j + 1, re, ve))
    return sats


def best_four(t_gps, lat, lon, h):
    """The four satellites above 5 deg elevation with the least GDOP; (ids, gdop)."""
    r_user = fr.geodetic_to_ecef(lat, lon, h)
    c = fr.enu_to_ecef_matrix(lat, lon)
    vis = []
    for sid, rs, _vs in satellites(t_gps):
        d = rs - r_user
        u = d / math.sqrt(fr.dot(d, d))
        if fr.dot(u, c[:, 2]) > sin(5.0 * fr.DEG):
            vis.append((sid, u))
    best = (None, float("inf"))
    for combo in itertools.combinations(vis, 4):
        g = np.array([[-u[0], -u[1], -u[2], 1.0] for _, u in combo])
        try:
            gi = dm.inv(dm.mm(g.T.copy(), g))
        except ZeroDivisionError:
            continue
        gd = math.sqrt(((gi[0, 0] + gi[1, 1]) + gi[2, 2]) + gi[3, 3])
        if gd < best[1]:
            best = ([sid for sid, _ in combo], gd)
    return best


# ---------------------------------------------------------------------------------------
# Linear truth of the INS and clock errors.
# ---------------------------------------------------------------------------------------
def truth_initial():
    """Initial truth errors (Section 2.5, docs/spec/truth_model.md section 7), design-A order."""
    x = np.zeros(17)
    eps_e, eps_n = -1.0 / 60.0 * fr.DEG, 1.0 / 60.0 * fr.DEG
    x[fr.DLAT] = -eps_e
    x[fr.DLON] = eps_n / cos(LAT0)
    x[fr.DVE] = 5.0
    x[fr.DVN] = 5.0
    x[fr.DVZ] = 0.1
    x[fr.EPS_E] = eps_e
    x[fr.EPS_N] = eps_n
    x[fr.EPS_Z] = 5.0e-4
    x[fr.TU] = 1000.0
    x[fr.TRU] = 10.0
    x[fr.DXF] = 0.003 * fr.DEG_PER_HR
    x[fr.DYF] = 0.003 * fr.DEG_PER_HR
    x[fr.DZF] = 0.005 * fr.DEG_PER_HR
    x[fr.EPO] = 500.0
    x[fr.EHSF] = 0.03
    x[fr.DH] = x[fr.EPO] + x[fr.EHSF] * H0_FT + CSP * dm.sq(V_FPS)   # settled on the baro
    x[fr.DAZ] = 4.0e-3
    return x


def truth_config():
    """The truth's parameters: filter_ref's defaults with the choices the truth depends
    on pinned here, so that a change of a filter option does not change the stream."""
    cfg = fr.default_config()
    cfg.update({"speed": "ground", "r_plus_h": False, "r_earth_ft": fr.WGS84_A_FT,
                "k1": 3.0e-2, "k2": 3.0e-4, "k3": 1.0e-6, "beta_tru": 1.0 / 7200.0,
                "sigma_tru_fps": 10.0, "n_tu": 1.0, "d_alt_ft": 250.0 * fr.FT_PER_NMI,
                "sigma_alt_ft": 500.0, "beta_hsf": 1.0 / 7200.0, "vel_floor_fps": 5.0e-5,
                "vel_floor_dt_s": 0.2, "sigma_pr_ft": 20.0, "sigma_prr_fps": 0.45,
                "n_dxf": dm.sq(0.003 * fr.DEG_PER_HR) / 3600.0,
                "n_dyf": dm.sq(0.003 * fr.DEG_PER_HR) / 3600.0,
                "n_dzf": dm.sq(0.005 * fr.DEG_PER_HR) / 3600.0,
                "n_abz": dm.sq(10.0 * fr.UG_FPS2) / 3600.0})
    return cfg


CSP = 1.54e-4              # ft/(ft/s)^2, static-pressure coefficient (Table 2-5)
AB_H = 50.0 * fr.UG_FPS2   # horizontal accelerometer biases, not filter states


def truth_step(x, t, y, v_enu, dv, dt, cfg, rng):
    """Advance the truth errors over one INS step (4th-order series, Euler forcing)."""
    nav = (y[0], y[1], y[2], v_enu[0], v_enu[1], v_enu[2])
    f_enu = (dv[0] / dt, dv[1] / dt, dv[2] / dt)
    F = fr.f_matrix("A", nav, f_enu, y[4], cfg)
    F[fr.EHSF, fr.EHSF] = 0.0                  # truth: scale factor is a random constant
    phi = fr.phi_step(F, dt, 4)
    # Unmodelled forcing: accelerometer biases; baro error c_sp v^2 through the loop gains.
    b = np.zeros(17)
    b[fr.DVE] = AB_H
    b[fr.DVN] = AB_H
    csp_err = CSP * (dm.sq(v_enu[0]) + dm.sq(v_enu[1]) + dm.sq(v_enu[2]))
    b[fr.DH] = cfg["k1"] * csp_err
    b[fr.DVZ] = cfg["k2"] * csp_err
    b[fr.DAZ] = -cfg["k3"] * csp_err
    # White noise with the Section III densities (velocity floor of Eq. 3-1 included).
    v = math.sqrt(dm.sq(v_enu[0]) + dm.sq(v_enu[1]))
    dens = np.zeros(17)
    dens[fr.DVE] = dens[fr.DVN] = dens[fr.DVZ] = dm.sq(cfg["vel_floor_fps"]) / cfg["vel_floor_dt_s"]
    dens[fr.TU] = cfg["n_tu"]
    dens[fr.TRU] = 2.0 * cfg["beta_tru"] * dm.sq(cfg["sigma_tru_fps"])
    dens[fr.DXF], dens[fr.DYF], dens[fr.DZF] = cfg["n_dxf"], cfg["n_dyf"], cfg["n_dzf"]
    dens[fr.DAZ] = cfg["n_abz"]
    dens[fr.EPO] = 2.0 * v / cfg["d_alt_ft"] * dm.sq(cfg["sigma_alt_ft"])
    w = rng.normal(17) * np.sqrt(dens * dt)
    return fr.mv(phi, x) + b * dt + w


# ---------------------------------------------------------------------------------------
# Measurements: nonlinear measured-minus-computed differences on the ellipsoid.
# ---------------------------------------------------------------------------------------
def measurements(t_gps, ids, true_nav, ins_nav, x, rng, sig_pr, sig_prr):
    out = []
    sats = {sid: (rs, vs) for sid, rs, vs in satellites(t_gps)}
    r_t = fr.geodetic_to_ecef(*true_nav[:3])
    r_i = fr.geodetic_to_ecef(*ins_nav[:3])
    v_t = fr.mv(fr.enu_to_ecef_matrix(true_nav[0], true_nav[1]), np.array(true_nav[3:]))
    v_i = fr.mv(fr.enu_to_ecef_matrix(ins_nav[0], ins_nav[1]), np.array(ins_nav[3:]))
    for sid in ids:
        rs, vs = sats[sid]
        d_t, d_i = rs - r_t, rs - r_i
        rng_t, rng_i = math.sqrt(fr.dot(d_t, d_t)), math.sqrt(fr.dot(d_i, d_i))
        u_t, u_i = d_t / rng_t, d_i / rng_i
        z_pr = (rng_t + x[fr.TU] + sig_pr * rng.normal()) - rng_i
        z_prr = (fr.dot(u_t, vs - v_t) + x[fr.TRU] + sig_prr * rng.normal()) \
            - fr.dot(u_i, vs - v_i)
        out.append((sid, rs, vs, z_pr, z_prr))
    return out


def baro_difference(x, y, v_enu, rng):
    """The baro record's z: altimeter reading minus INS altitude, ft.

    h_baro = h_true + dh_b + n with the true baro error dh_b = e_po + e_hsf h + c_sp v^2
    (Eq. 2-6; this truth has no tau_b term) and h_INS = h_true + dh, so
    z = dh_b - dh + n.
    """
    v2 = dm.sq(v_enu[0]) + dm.sq(v_enu[1]) + dm.sq(v_enu[2])
    dhb = x[fr.EPO] + x[fr.EHSF] * y[2] + CSP * v2
    return (dhb - x[fr.DH]) + SIGMA_BARO_FT * rng.normal()


def g17(x):
    return "%.17g" % x


def main(argv=None):
    ap = argparse.ArgumentParser(description="write a synthetic filter input stream")
    ap.add_argument("--out", required=True)
    ap.add_argument("--truth", help="also write the true INS errors per cycle")
    ap.add_argument("--seed", type=int, default=SEED)
    ap.add_argument("--flight", choices=sorted(FLIGHTS), default="base",
                    help="flight profile: base (the A, B, C stream) or d (design D's, "
                         "with baro records)")
    args = ap.parse_args(argv)

    fl = FLIGHTS[args.flight]
    cfg = truth_config()
    rng = dm.Normal(args.seed)
    rng_baro = dm.Normal(args.seed ^ BARO_SEED_TAG)
    traj = true_trajectory(fl)

    # GPS epoch: the first of a fixed list of candidate start times with GDOP < 3.
    t_epoch = 0.0
    for k in range(48):
        ids, gd = best_four(k * 1800.0, LAT0, LON0, H0_FT)
        if ids is not None and gd < 3.0:
            t_epoch = k * 1800.0
            break
    sel_ids, sel_gdop = best_four(t_epoch, LAT0, LON0, H0_FT)
    sel_time = 0.0

    x = truth_initial()
    lines = []
    truth_lines = []
    lines.append("# filter input stream (docs/filter_inputs.md), synthetic, written by")
    # The exact command that regenerates the committed file (run from the repository root).
    if args.flight == "base":
        lines.append("#   PYTHONPATH=tools python3 -m igi.reference.make_stream --out %s --seed %d"
                     % (GOLDEN_REL, args.seed))
    else:
        lines.append("#   PYTHONPATH=tools python3 -m igi.reference.make_stream --flight %s "
                     "--out %s --seed %d" % (args.flight, GOLDEN_D_REL, args.seed))
    lines.append("# flight: 42.5 N 23335 ft 819 ft/s east; 45-deg-bank turn to south 40-80 s;")
    lines.append("# 5-deg descent 90-150 s; jamming (no pr/prr) after %.0f s; INS 10 Hz."
                 % JAM_START_S)
    if args.flight == "d":
        lines.append("# in jamming: 30-deg-bank turn 165-190 s, 3-deg climb 170-188 s;")
        lines.append("# wander angle from %g rad; a baro record every cycle (sigma %g ft)."
                     % (fl.wander0, SIGMA_BARO_FT))
    lines.append("# GPS epoch t_gps = t + %.1f s; satellites %s (GDOP %.2f)"
                 % (t_epoch, " ".join(str(i) for i in sel_ids), sel_gdop))
    lines.append("stream 1")
    lines.append("design B linearization legacy")

    def ins_nav_of(y, v_enu, x):
        return (y[0] + x[fr.DLAT], y[1] + x[fr.DLON], y[2] + x[fr.DH],
                v_enu[0] + x[fr.DVE], v_enu[1] + x[fr.DVN], v_enu[2] + x[fr.DVZ])

    t0, y0, v0, _ = traj[0]
    nav = ins_nav_of(y0, v0, x)
    lines.append(" ".join(["init", g17(t0)] + [g17(a) for a in nav] + [g17(y0[4])]))
    steps_per_cycle = int(round(CYCLE_S / INS_DT))
    for k in range(1, len(traj)):
        t, y, v_enu, dv = traj[k]
        tp, yp, vp, _ = traj[k - 1]
        # The step's dynamics from its start state (truth only; the filter chooses its own).
        x = truth_step(x, tp, yp, vp, dv, INS_DT, cfg, rng)
        nav = ins_nav_of(y, v_enu, x)
        lines.append(" ".join(["ins", g17(t), g17(t - tp)] + [g17(a) for a in nav]
                              + [g17(d) for d in dv] + [g17(y[4])]))
        if k % steps_per_cycle == 0:
            lines.append("tu " + g17(t))
            truth_lines.append(" ".join([g17(t)] + [g17(a) for a in x]))
            if t - sel_time >= 300.0 - 1e-9:
                sel_ids, sel_gdop = best_four(t_epoch + t, y[0], y[1], y[2])
                sel_time = t
            if t <= JAM_START_S + 1e-9:
                true_nav = (y[0], y[1], y[2], v_enu[0], v_enu[1], v_enu[2])
                for sid, rs, vs, z_pr, z_prr in measurements(
                        t_epoch + t, sel_ids, true_nav, nav, x, rng,
                        cfg["sigma_pr_ft"], cfg["sigma_prr_fps"]):
                    lines.append(" ".join(["pr", g17(t), str(sid)] + [g17(a) for a in rs]
                                          + [g17(z_pr)]))
                    lines.append(" ".join(["prr", g17(t), str(sid)] + [g17(a) for a in rs]
                                          + [g17(a) for a in vs] + [g17(z_prr)]))
            if fl.baro:              # after the GPS measurements, in jamming too
                lines.append("baro %s %s" % (g17(t), g17(baro_difference(x, y, v_enu,
                                                                          rng_baro))))
    with open(args.out, "w", encoding="ascii") as fh:
        fh.write("\n".join(lines) + "\n")
    if args.truth:
        with open(args.truth, "w", encoding="ascii") as fh:
            fh.write("# t_s then the 17 design-A true error states (filter_ref units)\n")
            fh.write("\n".join(truth_lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
