"""Independent numpy reference of the igi navigation filter (AFAL-TR-77-208, Section III).

Conventional covariance form, float64 throughout: P is a full matrix, the time update is
P <- Phi P Phi^T + Q and each scalar GPS measurement is processed with the Joseph form.
It consumes the filter input stream of docs/filter_inputs.md and implements, from the
report's equations (not from the C code):

  * the 15 common states of Table 3-1 and the altimeter states of designs
    A (e_po, e_hsf: Eqs. 3-8 to 3-13), B (e_bh: Eqs. 3-14 to 3-16) and
    C (e_seff: Eqs. 3-17 to 3-27), and igi's design D (not the report's): A's states plus
    the horizontal accelerometer errors ab_x, ab_y along the platform axes;
  * the fundamental matrix F from the INS-indicated state: Table 2-2a (with the OCR fix
    rho_z / cos L in row 1, column 2; docs/spec/truth_model.md section 2), the vertical
    channel of Table 2-2b
    with each design's altimeter states, the gyro-drift 3x3 of Table 2-2c, the clock of
    Fig. 3-1 and the delta-a_z row of Eq. 3-6;
  * Phi over a filter cycle as the product of the per-INS-step transitions;
  * process noise by the CIRIS method (Eqs. 3-1, 3-2, 3-7), the clock and gyro densities of
    Section 3.1 and the altimeter Q of Eqs. 3-11, 3-13, 3-16 and 3-27;
  * pseudo-range and range-rate measurement gradients (Section 3.5) with the `legacy`
    (spherical earth about the INS-indicated position) and `best_estimate` (ellipsoid radii
    about the filter's best estimate) linearizations;
  * the baro measurement of every design: the baro-inertial loop's difference
    z = h_baro - h_INS = dh_b - dh (Eq. 2-6 with the loop of Eqs. 2-2 to 2-4), predicted
    from the design's modelled baro error;
  * the optional tilt process-noise floor of every design (off by default).

Determinism: golden files must regenerate byte for byte on any machine with the pinned
numpy, so the code avoids everything whose last bits depend on the CPU (detmath.py): BLAS
(matrix products are elementwise products plus an ordered reduction, detmath.mm/mv/dot),
numpy's SIMD and the C library's sin and cos (detmath's are correctly rounded), and
Python's x ** 2 (the C library's pow; detmath.sq).

Run as a script to print a per-cycle summary of one design:
    PYTHONPATH=tools python3 -m igi.reference.filter_ref STREAM --design B --linearization legacy
(--baro: A, B, C take the stream's baro records too; --tilt-floor RAD2PS: the tilt floor.)
"""

import argparse
import math
import sys

import numpy as np

from igi.reference import detmath as dm
from igi.reference.detmath import cos, dot, mm, mv, sin
from igi.stream import DESIGNS, LINEARIZATIONS, parse_stream

# ---------------------------------------------------------------------------------------
# Constants (units: ft, s, rad).  One g throughout (helper brief): 32.174 ft/s^2.
# ---------------------------------------------------------------------------------------
FT_PER_M = 1.0 / 0.3048
G_FPS2 = 32.174
OMEGA_E = 7.2921151467e-5                  # WGS-84 earth rate, rad/s
WGS84_A_FT = 6378137.0 * FT_PER_M
WGS84_F = 1.0 / 298.257223563
WGS84_E2 = WGS84_F * (2.0 - WGS84_F)
FT_PER_NMI = 6076.115
DEG = math.pi / 180.0
ARCSEC = DEG / 3600.0
DEG_PER_HR = DEG / 3600.0                  # 1 deg/hr in rad/s
UG_FPS2 = 1.0e-6 * G_FPS2                  # 1 micro-g in ft/s^2

# ---------------------------------------------------------------------------------------
# State indices (0-based).  Table 3-1 order for the 15 common states, then the altimeter
# states of each design.
# ---------------------------------------------------------------------------------------
DLON, DLAT, DH, DVE, DVN, DVZ, EPS_E, EPS_N, EPS_Z, TU, TRU, DXF, DYF, DZF, DAZ = range(15)
N_COMMON = 15
EPO, EHSF = 15, 16          # design A: altimeter bias (ft), scale factor (-)
EBH = 15                    # design B: random-walk bias (ft)
ESEFF = 15                  # design C: random-walk effective scale factor (-)
CSP = 17                    # design D (after A's e_po, e_hsf): static-pressure coeff. c_sp
ABX, ABY = 18, 19           # design D (after its altimeter block): platform x, y accel. errors


STATE_NAMES = {
    "A": ["dlon", "dlat", "dh", "dve", "dvn", "dvz", "eps_e", "eps_n", "eps_z",
          "dtu", "dtru", "dxf", "dyf", "dzf", "daz", "e_po", "e_hsf"],
    "B": ["dlon", "dlat", "dh", "dve", "dvn", "dvz", "eps_e", "eps_n", "eps_z",
          "dtu", "dtru", "dxf", "dyf", "dzf", "daz", "e_bh"],
    "C": ["dlon", "dlat", "dh", "dve", "dvn", "dvz", "eps_e", "eps_n", "eps_z",
          "dtu", "dtru", "dxf", "dyf", "dzf", "daz", "e_seff"],
    "D": ["dlon", "dlat", "dh", "dve", "dvn", "dvz", "eps_e", "eps_n", "eps_z",
          "dtu", "dtru", "dxf", "dyf", "dzf", "daz", "e_po", "e_hsf", "c_sp", "ab_x",
          "ab_y"],
}
STATE_UNITS = {
    "dlon": "rad", "dlat": "rad", "dh": "ft", "dve": "ft/s", "dvn": "ft/s", "dvz": "ft/s",
    "eps_e": "rad", "eps_n": "rad", "eps_z": "rad", "dtu": "ft", "dtru": "ft/s",
    "dxf": "rad/s", "dyf": "rad/s", "dzf": "rad/s", "daz": "ft/s^2",
    "e_po": "ft", "e_hsf": "1", "e_bh": "ft", "e_seff": "1",
    "c_sp": "ft/(ft/s)^2", "ab_x": "ft/s^2", "ab_y": "ft/s^2",
}


def n_states(design):
    """Number of filter states of a design (A 17, B 16, C 16, D 20)."""
    return {"A": 17, "B": 16, "C": 16, "D": 20}[design]


# ---------------------------------------------------------------------------------------
# Configuration: defaults from Table 3-1 and Section III.  Every entry can be overridden.
# ---------------------------------------------------------------------------------------
def default_config():
    """Filter parameters in the report's units (dict)."""
    h0_ft = 23335.0  # altitude at the start of the F-4 mission, for the altimeter sigmas
    cfg = {
        # Initial 1-sigma of the common states, Table 3-1.
        "sigma0": [3.94e-4, 2.905e-4, 1500.0, 5.0, 5.0, 1.0,
                   2.91e-4, 2.91e-4, 5.0e-4, 1000.0, 10.0,
                   1.4554e-8, 1.4554e-8, 2.42e-8, 9.1793e-3],
        # Altimeter initial sigmas [choice, docs/spec/filters.md section 1]: from the truth
        # statistics.
        "sigma0_epo_ft": 500.0,
        "sigma0_ehsf": 0.03,
        "sigma0_ebh_ft": math.sqrt(dm.sq(500.0) + dm.sq(0.03 * h0_ft)),
        "sigma0_eseff": math.sqrt(dm.sq(0.03) + dm.sq(500.0 / h0_ft)),
        # Baro-inertial loop gains, Eqs. 2-2 to 2-6.
        "k1": 3.0e-2, "k2": 3.0e-4, "k3": 1.0e-6,
        # Earth model of Tables 2-2/2-3 (R: a sphere).
        "r_earth_ft": WGS84_A_FT,
        "omega_e": OMEGA_E,
        # CIRIS velocity noise, Eq. 3-1.
        "sigma_max": 8.73e-4,                 # rad (180 arc sec)
        "vel_floor_fps": 5.0e-5,              # (5e-5 ft/s)^2 per 0.2 s
        "vel_floor_dt_s": 0.2,
        # CIRIS attitude noise, Eq. 3-2: 0.3 deg/hr/g as rad/s per ft/s^2.
        "sigma_asd": 0.3 * DEG_PER_HR / G_FPS2,
        # Clock, Fig. 3-1 and Eq. 3-3.
        "n_tu": 1.0,                          # ft^2/s
        "sigma_tru_fps": 10.0,
        "beta_tru": 1.0 / 7200.0,
        # Gyro random walks, Section 3.1 / Table 2-5: (0.003 deg/hr)^2/hr level and
        # (0.005 deg/hr)^2/hr azimuth, in (rad/s)^2/s (the report rounds the square
        # roots to 2.42e-10 and 4.03e-10 rad/s/sqrt(s)).
        "n_dxf": dm.sq(0.003 * DEG_PER_HR) / 3600.0,
        "n_dyf": dm.sq(0.003 * DEG_PER_HR) / 3600.0,
        "n_dzf": dm.sq(0.005 * DEG_PER_HR) / 3600.0,
        # Vertical acceleration, Eq. 3-7: (10 micro-g)^2/hr in (ft/s^2)^2/s.
        "n_abz": dm.sq(10.0 * UG_FPS2) / 3600.0,
        # Altimeter, Eqs. 3-9 to 3-13.
        "d_alt_ft": 250.0 * FT_PER_NMI,
        "sigma_alt_ft": 500.0,
        "beta_hsf": 1.0 / 7200.0,
        "sigma_hsf": 0.03,
        # Measurement noise, Section 3.5.
        "sigma_pr_ft": 20.0,
        "sigma_prr_fps": 0.45,
        # Innovation gate on |normalized innovation|; None: no gate (the report had none).
        "gate": None,
        # ---- discretization and linearization choices (must match docs/filter.md) ----
        # Nav state at which F of one INS step is evaluated: "end" (the record's own
        # indicated state), "start" (the previous record's), "mid" (their average).
        "f_eval": "end",
        # Terms of the per-step series Phi_k = sum_{j<=order} (F dt)^j / j!.
        "phi_order": 2,
        # Speed v of Eqs. 3-1, 3-2, 3-10 and 3-16: "total" (|v_enu|, 3-D, as
        # docs/filter.md) or "ground" (horizontal; Table 2-3 says "ground speed").
        "speed": "total",
        # Add the altitude h to R in Table 2-2a.
        "r_plus_h": False,
        # Legacy gradient: one spherical radius for both position elements.
        # "prime_vertical_plus_h" (default): R = RN(L) + h at the INS-indicated position,
        # the reading inferred from Section 4.1 (latitude element off by
        # (RN - RM)/(RM + h) ~ +0.37 % at 42.5 deg, longitude element exact);
        # "fixed": R = legacy_r_ft, with or without + h.
        "legacy_radius": "prime_vertical_plus_h",
        "legacy_r_ft": WGS84_A_FT,
        "legacy_r_plus_h": False,
        # best_estimate: predicted measurement "linear" (h . x) or "nonlinear"
        # (computed at the best estimate minus computed at the INS-indicated state).
        "best_prediction": "nonlinear",
        # Range-rate gradient with the position terms (line of sight and the rotation of
        # the local frame with latitude and longitude); 0: the report's (velocity, clock).
        "prr_position_terms": 1,
        # Design C: floor on |h| in the 1/h terms of Eq. 3-27 [choice, docs/filter.md], ft.
        "min_alt_c_ft": 1000.0,
        # ---- the baro measurement (every design) and the tilt floor (every design) ----
        # White noise of the altimeter reading [choice: the truth's default], ft.
        "sigma_baro_ft": 10.0,
        # Added to q of eps_e and eps_n per second, rad^2/s; 0: the report's Q.  The value
        # documented for users is (sigma0_abh / g)^2 / T_s, T_s the Schuler period.
        "tilt_q_floor_rad2ps": 0.0,
        # ---- design D (igi's) ----
        # Initial sigma of ab_x, ab_y: Table 2-5's horizontal bias (50 micro-g) and the
        # vertical misalignment XAy, YAx (30 arcsec) seen in level flight as 30 arcsec x g.
        "sigma0_abh_fps2": math.sqrt(dm.sq(50.0 * UG_FPS2) + dm.sq(30.0 * ARCSEC * G_FPS2)),
        # Random walk of ab_x, ab_y: (10 micro-g)^2/hr (Table 2-5), (ft/s^2)^2/s.
        "n_abh_fps2sq_ps": dm.sq(10.0 * UG_FPS2) / 3600.0,
        # Misalignments that turn a change of the vertical specific force into a
        # horizontal accelerometer error (XAy, YAx, 30 arcsec) and a change of the
        # horizontal one (XAz, YAz 180 arcsec with ASF 150 ppm), rad.
        # The horizontal one defaults to 0: Eq. 3-1's sigma_max term, which D's velocity
        # Q has, stands for the same error (Table 2-5's value is
        # sqrt((180 arcsec)^2 + (150 ppm)^2), for studies).
        "sigma_mis_v_rad": 30.0 * ARCSEC,
        "sigma_mis_h_rad": 0.0,
        # Vertical gravity disturbance (Table 2-5): 35 micro-g, correlated over 60 n.mi.
        "sigma_gz_fps2": 35.0 * UG_FPS2,
        "d_gz_ft": 60.0 * FT_PER_NMI,
        # Horizontal gravity deflections (Table 2-5): east 26, north 17 micro-g, correlated
        # over 10 n.mi.
        "sigma_ge_fps2": 26.0 * UG_FPS2,
        "sigma_gn_fps2": 17.0 * UG_FPS2,
        "d_gh_ft": 10.0 * FT_PER_NMI,
        # Initial sigma of c_sp, the static-pressure coefficient of Eq. 2-6 (Table 2-5),
        # ft/(ft/s)^2.
        "sigma0_csp": 1.54e-4,
    }
    return cfg


# ---------------------------------------------------------------------------------------
# WGS-84 geodesy (double, ft) -- the truth geometry of the GPS measurements.
# ---------------------------------------------------------------------------------------
def radii(lat):
    """Meridian (M) and prime-vertical (N) radii of curvature, ft."""
    s = sin(lat)
    w2 = 1.0 - WGS84_E2 * s * s
    w = math.sqrt(w2)
    n = WGS84_A_FT / w
    m = WGS84_A_FT * (1.0 - WGS84_E2) / (w2 * w)
    return m, n


def geodetic_to_ecef(lat, lon, h):
    """Geodetic latitude, longitude (rad) and height (ft) to ECEF (ft), ellipsoid."""
    _, n = radii(lat)
    cl, sl = cos(lat), sin(lat)
    co, so = cos(lon), sin(lon)
    return np.array([(n + h) * cl * co, (n + h) * cl * so, (n * (1.0 - WGS84_E2) + h) * sl])


def enu_to_ecef_matrix(lat, lon):
    """Columns: the local east, north, up unit vectors in ECEF axes."""
    cl, sl = cos(lat), sin(lat)
    co, so = cos(lon), sin(lon)
    return np.array([[-so, -sl * co, cl * co],
                     [co, -sl * so, cl * so],
                     [0.0, cl, sl]])


# ---------------------------------------------------------------------------------------
# Fundamental matrix.
# ---------------------------------------------------------------------------------------
def vehicle_speed(ve, vn, vu, cfg):
    """Vehicle speed v of Eqs. 3-1, 3-2, 3-10, 3-16: 3-D unless cfg["speed"] is "ground"."""
    if cfg["speed"] == "total":
        return math.sqrt(ve * ve + vn * vn + vu * vu)
    return math.sqrt(ve * ve + vn * vn)


def alt_partials(design, h_ft, v3_fps=0.0):
    """Partial derivatives of the modelled baro error delta-h_b w.r.t. the altimeter states.

    A: delta-h_b = e_po + e_hsf h (Eq. 3-8);  D: = e_po + e_hsf h + c_sp v^2 (Eq. 2-6 without
    its tau_b v_z term; v3_fps the INS's 3-D speed |v|);  B: = e_bh (Eq. 3-14);
    C: = h e_seff (Eq. 3-17).
    Returns a list of (state index, d delta-h_b / d state).
    """
    if design == "A":
        return [(EPO, 1.0), (EHSF, h_ft)]
    if design == "D":
        return [(EPO, 1.0), (EHSF, h_ft), (CSP, v3_fps * v3_fps)]
    if design == "B":
        return [(EBH, 1.0)]
    if design == "C":
        return [(ESEFF, h_ft)]
    raise ValueError("unknown design %r" % design)


def f_matrix(design, nav, f_enu, wander, cfg):
    """Continuous-time fundamental matrix F of the filter (n x n).

    nav = (lat, lon, h, ve, vn, vz): INS-indicated state (rad, ft, ft/s);
    f_enu = (fe, fn, fz): specific force (ft/s^2); wander: alpha (rad).
    """
    n = n_states(design)
    lat, _lon, h, ve, vn, vz = nav
    fe, fn, fz = f_enu
    big_r = cfg["r_earth_ft"] + (h if cfg["r_plus_h"] else 0.0)
    om = cfg["omega_e"]
    k1, k2, k3 = cfg["k1"], cfg["k2"], cfg["k3"]
    g = G_FPS2

    cos_l = cos(lat)
    sin_l = sin(lat)
    tan_l = sin_l / cos_l
    # Table 2-3 notation.
    om_n = om * cos_l
    om_z = om * sin_l
    rho_e = -vn / big_r
    rho_n = ve / big_r
    rho_z = ve * tan_l / big_r
    w_e = rho_e
    w_n = rho_n + om_n
    w_z = rho_z + om_z
    k_z = vz / big_r
    f42 = 2.0 * (om_n * vn + om_z * vz) + rho_n * vn / (cos_l * cos_l)
    f43 = rho_z * rho_e + rho_n * k_z
    f44 = -rho_e * tan_l - k_z
    f52 = -2.0 * om_n * ve - rho_n * ve / (cos_l * cos_l)
    f53 = rho_n * rho_z - rho_e * k_z
    f63 = 2.0 * g / big_r - (rho_n * rho_n + rho_e * rho_e)
    f92 = w_n + rho_z * tan_l

    F = np.zeros((n, n))
    # --- Table 2-2a, rows 1-9 (report numbering; 0-based indices here) ---
    # Row 1, longitude.  Column 2 is rho_z / cos L (the OCR prints rho_e / cos L).
    F[DLON, DLAT] = rho_z / cos_l
    F[DLON, DH] = -rho_n / (big_r * cos_l)
    F[DLON, DVE] = 1.0 / (big_r * cos_l)
    # Row 2, latitude.
    F[DLAT, DH] = rho_e / big_r
    F[DLAT, DVN] = 1.0 / big_r
    # Row 3, altitude.
    F[DH, DVZ] = 1.0
    # Row 4, east velocity.
    F[DVE, DLAT] = f42
    F[DVE, DH] = f43
    F[DVE, DVE] = f44
    F[DVE, DVN] = w_z + om_z
    F[DVE, DVZ] = -(w_n + om_n)
    F[DVE, EPS_N] = -fz
    F[DVE, EPS_Z] = fn
    # Row 5, north velocity.
    F[DVN, DLAT] = f52
    F[DVN, DH] = f53
    F[DVN, DVE] = -2.0 * w_z
    F[DVN, DVN] = -k_z
    F[DVN, DVZ] = rho_e
    F[DVN, EPS_E] = fz
    F[DVN, EPS_Z] = -fe
    # Row 6, vertical velocity.
    F[DVZ, DLAT] = -2.0 * om_z * ve
    F[DVZ, DH] = f63
    F[DVZ, DVE] = 2.0 * w_n
    F[DVZ, DVN] = -2.0 * rho_e
    F[DVZ, EPS_E] = -fn
    F[DVZ, EPS_N] = fe
    # Row 7, east attitude.
    F[EPS_E, DH] = -rho_e / big_r
    F[EPS_E, DVN] = -1.0 / big_r
    F[EPS_E, EPS_N] = w_z
    F[EPS_E, EPS_Z] = -w_n
    # Row 8, north attitude.
    F[EPS_N, DLAT] = -om_z
    F[EPS_N, DH] = -rho_n / big_r
    F[EPS_N, DVE] = 1.0 / big_r
    F[EPS_N, EPS_E] = -w_z
    F[EPS_N, EPS_Z] = w_e
    # Row 9, azimuth.
    F[EPS_Z, DLAT] = f92
    F[EPS_Z, DH] = -rho_z / big_r
    F[EPS_Z, DVE] = tan_l / big_r
    F[EPS_Z, EPS_E] = w_n
    F[EPS_Z, EPS_N] = -w_e

    # --- Table 2-2b: the baro-inertial vertical channel, added to 2-2a ---
    # dh' = dvz - k1 (dh - dh_b); dvz' = ... - k2 (dh - dh_b) - da_z;
    # da_z' = k3 (dh - dh_b) (Eq. 3-6).  dh_b from the design's altimeter states.
    F[DH, DH] += -k1
    F[DVZ, DH] += -k2
    F[DVZ, DAZ] = -1.0
    F[DAZ, DH] = k3
    # h, |v|: the INS altitude and 3-D speed of the step
    for idx, dhb in alt_partials(design, h, math.sqrt(ve * ve + vn * vn + vz * vz)):

        F[DH, idx] = k1 * dhb
        F[DVZ, idx] = k2 * dhb
        F[DAZ, idx] = -k3 * dhb

    # --- Table 2-2c, lower-left 3x3: gyro drifts into attitude, rotated by alpha ---
    c, s = cos(wander), sin(wander)
    F[EPS_E, DXF] = c
    F[EPS_E, DYF] = -s
    F[EPS_N, DXF] = s
    F[EPS_N, DYF] = c
    F[EPS_Z, DZF] = 1.0
    if design == "D":
        # Accelerometer errors along the platform axes into the level velocity errors:
        # the platform-to-ENU rotation by the wander angle (Eq. 2-5), the same c, s as the
        # gyro block above.  ab_x, ab_y themselves are random walks, c_sp a random
        # constant (zero rows).
        F[DVE, ABX] = c
        F[DVE, ABY] = -s
        F[DVN, ABX] = s
        F[DVN, ABY] = c

    # --- Fig. 3-1: clock phase driven by the Markov frequency error ---
    F[TU, TRU] = 1.0
    F[TRU, TRU] = -cfg["beta_tru"]

    # --- altimeter state dynamics ---
    if design in ("A", "D"):
        v = vehicle_speed(ve, vn, vz, cfg)
        F[EPO, EPO] = -v / cfg["d_alt_ft"]        # Eqs. 3-9, 3-10
        F[EHSF, EHSF] = -cfg["beta_hsf"]          # Eq. 3-12
    # B and C: random walks (Eqs. 3-15, 3-19): zero rows.
    return F


def expm(a):
    """Matrix exponential by scaling and squaring of an 18-term Taylor series.

    Used only to measure the truncation of the series that the filter uses (phi_order
    "expm"); the argument's 1-norm is scaled below 1/2, where 18 terms leave < 1e-20.
    """
    norm = float(np.max(np.add.reduce(np.abs(a), axis=0)))
    squarings = 0
    while norm > 0.5:
        norm *= 0.5
        squarings += 1
    a = a / float(2 ** squarings)
    n = a.shape[0]
    result = np.eye(n)
    term = np.eye(n)
    for j in range(1, 19):
        term = mm(term, a) / float(j)
        result = result + term
    for _ in range(squarings):
        result = mm(result, result)
    return result


def phi_step(F, dt, order):
    """Transition over one INS step: truncated series sum_{j=0..order} (F dt)^j / j!
    (order "expm": the matrix exponential)."""
    if order == "expm":
        return expm(F * dt)
    n = F.shape[0]
    a = F * dt
    phi = np.eye(n)
    term = np.eye(n)
    for j in range(1, order + 1):
        term = mm(term, a) / float(j)
        phi = phi + term
    return phi


# ---------------------------------------------------------------------------------------
# Process noise over one filter cycle (diagonal, added after Phi P Phi^T).
# ---------------------------------------------------------------------------------------
def q_diagonal(design, cyc, cfg):
    """Diagonal Q for one cycle.

    cyc: dict with dt_s (cycle length), dv_e, dv_n (integrated specific force, ft/s),
    v_fps (speed), h_ft (altitude) and dh_ft (altitude change over the cycle); for design
    D also dfz, dfh: the change of the cycle-mean specific force from the previous cycle's,
    up component and norm of the (E, N) part (ft/s^2; 0 at the first cycle after init).
    """
    n = n_states(design)
    q = np.zeros(n)
    dt = cyc["dt_s"]
    v = cyc["v_fps"]
    h = cyc["h_ft"]
    dvh = math.sqrt(dm.sq(cyc["dv_e"]) + dm.sq(cyc["dv_n"]))
    maneuver = 2.0 * v * dvh
    # Eq. 3-1: velocity, equal east/north/up variances (the floor term is not scaled by
    # sigma_max^2: the text says (5e-5 ft/s)^2 were added each 0.2-s update).
    q_floor = dm.sq(cfg["vel_floor_fps"]) * (dt / cfg["vel_floor_dt_s"])
    q_vel = dm.sq(cfg["sigma_max"]) * maneuver + q_floor
    q[DVE] = q[DVN] = q[DVZ] = q_vel
    if design == "D":
        # The horizontal gravity deflections (Table 2-5), first-order Markov over d_gh: the
        # driving density 2 sigma^2 tau of a Markov process of correlation time
        # tau = d_gh / v, capped at the Schuler time 1/omega_s = sqrt(R / g), which bounds
        # the INS's response to a constant deflection (and tau at v = 0).
        t_schuler = math.sqrt(cfg["r_earth_ft"] / G_FPS2)
        tau_h = t_schuler if v * t_schuler <= cfg["d_gh_ft"] else cfg["d_gh_ft"] / v
        q[DVE] += 2.0 * dm.sq(cfg["sigma_ge_fps2"]) * tau_h * dt
        q[DVN] += 2.0 * dm.sq(cfg["sigma_gn_fps2"]) * tau_h * dt
    # Eq. 3-2: attitude; the optional tilt floor on the level axes (every design).
    q_att = dm.sq(cfg["sigma_asd"]) * maneuver
    q_tilt = q_att + cfg["tilt_q_floor_rad2ps"] * dt
    q[EPS_E] = q[EPS_N] = q_tilt
    q[EPS_Z] = q_att
    # Clock: phase density 1 ft^2/s, frequency N = 2 beta sigma^2 (Eq. 3-3).
    q[TU] = cfg["n_tu"] * dt
    q[TRU] = 2.0 * cfg["beta_tru"] * dm.sq(cfg["sigma_tru_fps"]) * dt
    # Gyro drift random walks (Section 3.1).
    q[DXF] = cfg["n_dxf"] * dt
    q[DYF] = cfg["n_dyf"] * dt
    q[DZF] = cfg["n_dzf"] * dt
    # Eq. 3-7.
    q[DAZ] = cfg["n_abz"] * dt
    if design == "D":
        # The vertical gravity disturbance (Table 2-5), a first-order Markov process over
        # the distance d_gz, enters D as a random walk of the vertical acceleration error
        # with the Markov process's driving density 2 (v / d_gz) sigma_gz^2.
        q[DAZ] += 2.0 * (v / cfg["d_gz_ft"]) * dm.sq(cfg["sigma_gz_fps2"]) * dt
        # ab_x, ab_y: their random walk, and the misalignment errors that a change of the
        # specific force between cycles produces (vertical misalignment x vertical change,
        # horizontal misalignment and scale factor x horizontal change).
        q_ab = (cfg["n_abh_fps2sq_ps"] * dt + dm.sq(cfg["sigma_mis_v_rad"] * cyc["dfz"])
                + dm.sq(cfg["sigma_mis_h_rad"] * cyc["dfh"]))
        q[ABX] = q[ABY] = q_ab
        q[CSP] = 0.0                                   # c_sp: a random constant
    sig_alt2 = dm.sq(cfg["sigma_alt_ft"])
    sig_hsf2 = dm.sq(cfg["sigma_hsf"])
    q_epo = 2.0 * (v / cfg["d_alt_ft"]) * sig_alt2 * dt       # Eqs. 3-10, 3-11, 3-23
    q_ehsf = 2.0 * cfg["beta_hsf"] * sig_hsf2 * dt            # Eqs. 3-13, 3-22
    if design in ("A", "D"):
        q[EPO] = q_epo
        q[EHSF] = q_ehsf
    elif design == "B":
        # Eq. 3-16 (|h| keeps Q >= 0 below sea level [choice, docs/filter.md]).
        q[EBH] = q_epo + sig_hsf2 * 2.0 * abs(h) * abs(cyc["dh_ft"])
    elif design == "C":
        # Eq. 3-27, singular at h = 0: h -> max(|h|, min_alt_c_ft) [choice].
        h = max(abs(h), cfg["min_alt_c_ft"])
        q[ESEFF] = (q_ehsf + q_epo / (h * h)
                    + sig_alt2 * 2.0 * abs(cyc["dh_ft"]) / (h * h * h))  # Eq. 3-27
    return q


# ---------------------------------------------------------------------------------------
# Measurement geometry (Section 3.5).
# ---------------------------------------------------------------------------------------
def ecef_difference(lat, lon, h, dlat, dlon, dh):
    """r(lat, lon, h) - r(lat - dlat, lon - dlon, h - dh) on the ellipsoid, ft.

    Formed from the small differences with sum-to-product identities, so that the result
    does not lose digits by differencing two ECEF vectors of ~2e7 ft.
    """
    lat_b, lon_b, h_b = lat - dlat, lon - dlon, h - dh
    s_i, s_b = sin(lat), sin(lat_b)
    w_i = math.sqrt(1.0 - WGS84_E2 * s_i * s_i)
    w_b = math.sqrt(1.0 - WGS84_E2 * s_b * s_b)
    n_b = WGS84_A_FT / w_b
    # sin^2 a - sin^2 b = sin(a + b) sin(a - b); w_b - w_i = e2 (s_i^2 - s_b^2)/(w_i + w_b)
    dsin2 = sin(lat + lat_b) * sin(dlat)
    dn = WGS84_A_FT * (WGS84_E2 * dsin2 / (w_i + w_b)) / (w_i * w_b)       # n_i - n_b
    d_a = dn + dh                                  # A = N + h
    d_b = dn * (1.0 - WGS84_E2) + dh               # B = N (1 - e2) + h
    a_b = n_b + h_b
    # cos a - cos b = -2 sin((a+b)/2) sin((a-b)/2);  sin a - sin b = 2 cos((a+b)/2) sin((a-b)/2)
    d_cl = -2.0 * sin(0.5 * (lat + lat_b)) * sin(0.5 * dlat)
    d_sl = 2.0 * cos(0.5 * (lat + lat_b)) * sin(0.5 * dlat)
    d_co = -2.0 * sin(0.5 * (lon + lon_b)) * sin(0.5 * dlon)
    d_so = 2.0 * cos(0.5 * (lon + lon_b)) * sin(0.5 * dlon)
    cl_i, cl_b = cos(lat), cos(lat_b)
    co_i = cos(lon)
    so_i = sin(lon)
    # x = A cosL cos(lon): A_i c_i - A_b c_b = dA c_i + A_b (c_i - c_b), c = cosL cos(lon)
    d_clco = d_cl * co_i + cl_b * d_co
    d_clso = d_cl * so_i + cl_b * d_so
    dx = d_a * cl_i * co_i + a_b * d_clco
    dy = d_a * cl_i * so_i + a_b * d_clso
    dz = d_b * s_i + (n_b * (1.0 - WGS84_E2) + h_b) * d_sl
    return np.array([dx, dy, dz])


def to_enu(lat, lon, vec_ecef):
    """ECEF vector resolved in local east, north, up at (lat, lon)."""
    c = enu_to_ecef_matrix(lat, lon)
    return np.add.reduce(c * vec_ecef[:, None], axis=0)    # C^T vec


def los_geometry(sat, lat, lon, h, v_enu=None, sat_vel=None):
    """Line of sight from the user at (lat, lon, h) on the ellipsoid to the satellite.

    Returns (u_enu, rho, w_enu): the unit line of sight in ENU, the range, and (when the
    velocities are given) w = (I - u u^T)(v_sat - v_user) / rho in ENU, the change of the
    range rate per unit of user position error.
    """
    r_user = geodetic_to_ecef(lat, lon, h)
    d = sat - r_user
    rho = math.sqrt(dot(d, d))
    u = d / rho
    if v_enu is None:
        return to_enu(lat, lon, u), rho, None
    v_user = mv(enu_to_ecef_matrix(lat, lon), np.asarray(v_enu, dtype=float))
    rel = sat_vel - v_user
    w = (rel - u * dot(u, rel)) / rho
    return to_enu(lat, lon, u), rho, to_enu(lat, lon, w)


class FilterRef:
    """The filter in conventional covariance form for one design and linearization."""

    def __init__(self, design, linearization, cfg=None):
        if design not in DESIGNS:
            raise ValueError("unknown design %r" % design)
        if linearization not in LINEARIZATIONS:
            raise ValueError("unknown linearization %r" % linearization)
        self.design = design
        self.lin = linearization
        self.cfg = default_config() if cfg is None else cfg
        self.n = n_states(design)
        self.x = np.zeros(self.n)
        self.P = np.zeros((self.n, self.n))
        self.nav = None          # INS-indicated (lat, lon, h, ve, vn, vz) at the last record
        self.wander = 0.0
        self.t_s = None
        self.stats = {"updates": 0, "rejected": 0}
        self.f_prev = None
        self._reset_accumulators()

    # -- initialization ------------------------------------------------------------------
    def initial_sigmas(self):
        c = self.cfg
        s = list(c["sigma0"])
        if self.design == "A":
            s += [c["sigma0_epo_ft"], c["sigma0_ehsf"]]
        elif self.design == "D":
            s += [c["sigma0_epo_ft"], c["sigma0_ehsf"], c["sigma0_csp"],
                  c["sigma0_abh_fps2"], c["sigma0_abh_fps2"]]
        elif self.design == "B":
            s += [c["sigma0_ebh_ft"]]
        else:
            s += [c["sigma0_eseff"]]
        return np.array(s)

    def init(self, t_s, lat, lon, h, ve, vn, vz, wander):
        sig = self.initial_sigmas()
        self.P = np.diag(sig * sig)
        self.x = np.zeros(self.n)
        self.nav = (lat, lon, h, ve, vn, vz)
        self.wander = wander
        self.t_s = t_s
        self.h_at_last_tu = h
        self.f_prev = None       # previous cycle's mean specific force (E, N, U)
        self._reset_accumulators()

    def _reset_accumulators(self):
        self.phi = np.eye(self.n)
        self.dt_acc = 0.0
        self.dv_acc = [0.0, 0.0, 0.0]

    # -- accumulation at the INS rate ----------------------------------------------------
    def ins(self, t_s, dt, lat, lon, h, ve, vn, vz, dve, dvn, dvu, wander):
        new_nav = (lat, lon, h, ve, vn, vz)
        mode = self.cfg["f_eval"]
        if mode == "end":
            nav, alpha = new_nav, wander
        elif mode == "start":
            nav, alpha = self.nav, self.wander
        elif mode == "mid":
            nav = tuple(0.5 * (a + b) for a, b in zip(self.nav, new_nav, strict=True))
            alpha = 0.5 * (self.wander + wander)
        else:
            raise ValueError("f_eval %r" % mode)
        f_enu = (dve / dt, dvn / dt, dvu / dt)
        F = f_matrix(self.design, nav, f_enu, alpha, self.cfg)
        # Phi(cycle) = Phi_k ... Phi_2 Phi_1: the newest step multiplies from the left.
        self.phi = mm(phi_step(F, dt, self.cfg["phi_order"]), self.phi)
        self.dt_acc += dt
        self.dv_acc[0] += dve
        self.dv_acc[1] += dvn
        self.dv_acc[2] += dvu
        self.nav = new_nav
        self.wander = wander
        self.t_s = t_s

    # -- time update ---------------------------------------------------------------------
    def time_update(self):
        lat, lon, h, ve, vn, vz = self.nav
        cyc = {"dt_s": self.dt_acc, "dv_e": self.dv_acc[0], "dv_n": self.dv_acc[1],
               "v_fps": vehicle_speed(ve, vn, vz, self.cfg), "h_ft": h,
               "dh_ft": h - self.h_at_last_tu, "dfz": 0.0, "dfh": 0.0}
        # The cycle-mean specific force and its change from the previous cycle's (design
        # D's Q): means over the cycle, so that IMU noise at any rate does not enter.  A
        # cycle without INS steps [reference's choice] changes nothing and keeps f_prev.
        if self.dt_acc > 0.0:
            f_cyc = [a / self.dt_acc for a in self.dv_acc]
            if self.f_prev is not None:
                cyc["dfz"] = f_cyc[2] - self.f_prev[2]
                cyc["dfh"] = math.sqrt(dm.sq(f_cyc[0] - self.f_prev[0])
                                       + dm.sq(f_cyc[1] - self.f_prev[1]))
            self.f_prev = f_cyc
        q = q_diagonal(self.design, cyc, self.cfg)
        self.x = mv(self.phi, self.x)
        P = mm(mm(self.phi, self.P), self.phi.T.copy()) + np.diag(q)
        self.P = 0.5 * (P + P.T)
        self.last_q = q
        self.last_phi = self.phi
        self.h_at_last_tu = h
        self._reset_accumulators()

    # -- measurement geometry ------------------------------------------------------------
    def _lin_point(self):
        """State about which the gradients are taken, and the radii to use.

        legacy: the INS-indicated state, one spherical radius R for both directions
        (cfg legacy_radius: RN + h at the INS point, or the fixed legacy_r_ft).
        best_estimate: INS minus the estimated errors, the ellipsoid's RM + h, RN + h.
        Returns (lat, lon, h, v_enu, r_north, r_east).
        """
        lat, lon, h, ve, vn, vz = self.nav
        if self.lin == "legacy":
            mode = self.cfg["legacy_radius"]
            if mode == "prime_vertical_plus_h":
                _m, n = radii(lat)
                r = n + h
            elif mode == "fixed":
                r = self.cfg["legacy_r_ft"] + (h if self.cfg["legacy_r_plus_h"] else 0.0)
            else:
                raise ValueError("legacy_radius %r" % mode)
            return lat, lon, h, (ve, vn, vz), r, r
        x = self.x
        lat_b, lon_b, h_b = lat - x[DLAT], lon - x[DLON], h - x[DH]
        m, n = radii(lat_b)
        return (lat_b, lon_b, h_b, (ve - x[DVE], vn - x[DVN], vz - x[DVZ]),
                m + h_b, n + h_b)

    def pr_gradient(self, sat):
        """Eq. 3-28: z_pr = u . dr + dtu; dr (E, N, U) = (R_E cos L dlon, R_N dlat, dh)."""
        lat, lon, h, _v, r_north, r_east = self._lin_point()
        u, _, _ = los_geometry(sat, lat, lon, h)
        hv = np.zeros(self.n)
        hv[DLON] = u[0] * r_east * cos(lat)
        hv[DLAT] = u[1] * r_north
        hv[DH] = u[2]
        hv[TU] = 1.0
        return hv

    def prr_gradient(self, sat, sat_vel):
        """Eq. 3-29: z_prr = u . dv + dtru [+ position terms].

        With the position terms (cfg prr_position_terms), the range-rate difference also
        changes with the position error through the line of sight, w . dr with
        w = (I - u u^T)(v_sat - v)/rho, and through the rotation of the ENU axes in which
        the INS velocity is resolved: d(C v)/dL = -vn up + vu north,
        d(C v)/dlon = ve (sinL north - cosL up) + (vu cosL - vn sinL) east.
        """
        lat, lon, h, v, r_north, r_east = self._lin_point()
        u, _, w = los_geometry(sat, lat, lon, h, v, sat_vel)
        hv = np.zeros(self.n)
        hv[DVE] = u[0]
        hv[DVN] = u[1]
        hv[DVZ] = u[2]
        hv[TRU] = 1.0
        if self.cfg["prr_position_terms"]:
            ve, vn, vu = v
            sl, cl = sin(lat), cos(lat)
            rot_lat = u[1] * vu - u[2] * vn
            rot_lon = u[0] * (vu * cl - vn * sl) + u[1] * ve * sl - u[2] * ve * cl
            hv[DLON] = w[0] * r_east * cl + rot_lon
            hv[DLAT] = w[1] * r_north + rot_lat
            hv[DH] = w[2]
        return hv

    def _use_nonlinear(self):
        return self.lin == "best_estimate" and self.cfg["best_prediction"] == "nonlinear"

    def predict_pr(self, sat):
        """(gradient, predicted z) of a pseudo-range difference."""
        hv = self.pr_gradient(sat)
        if not self._use_nonlinear():
            return hv, dot(hv, self.x)                  # Eq. 3-28, h^T x (Eq. 4-1)
        # rho(best) - rho(INS) + dtu, from the small position difference:
        # |d_i + D|^2 - |d_i|^2 = 2 d_i . D + D . D with D = r_ins - r_best.
        lat, lon, h = self.nav[0], self.nav[1], self.nav[2]
        dd = ecef_difference(lat, lon, h, self.x[DLAT], self.x[DLON], self.x[DH])
        d_i = sat - geodetic_to_ecef(lat, lon, h)
        rho_i = math.sqrt(dot(d_i, d_i))
        d_b = d_i + dd
        rho_b = math.sqrt(dot(d_b, d_b))
        return hv, (2.0 * dot(d_i, dd) + dot(dd, dd)) / (rho_b + rho_i) + self.x[TU]

    def predict_prr(self, sat, sat_vel):
        """(gradient, predicted z) of a range-rate difference."""
        hv = self.prr_gradient(sat, sat_vel)
        if not self._use_nonlinear():
            return hv, dot(hv, self.x)                  # Eq. 3-29
        lat, lon, h, ve, vn, vz = self.nav
        x = self.x
        lat_b, lon_b = lat - x[DLAT], lon - x[DLON]
        r_i = geodetic_to_ecef(lat, lon, h)
        r_b = r_i - ecef_difference(lat, lon, h, x[DLAT], x[DLON], x[DH])
        v_i = mv(enu_to_ecef_matrix(lat, lon), np.array([ve, vn, vz]))
        v_b = mv(enu_to_ecef_matrix(lat_b, lon_b),
                 np.array([ve - x[DVE], vn - x[DVN], vz - x[DVZ]]))
        d_i, d_b = sat - r_i, sat - r_b
        rdot_i = dot(d_i, sat_vel - v_i) / math.sqrt(dot(d_i, d_i))
        rdot_b = dot(d_b, sat_vel - v_b) / math.sqrt(dot(d_b, d_b))
        return hv, rdot_b - rdot_i + x[TRU]

    def baro_gradient(self):
        """Gradient of the baro measurement z = h_baro - h_INS.

        h_baro = h_true + dh_b and h_INS = h_true + dh (errors INS minus true), so
        z = dh_b - dh: -1 at dh and the design's d dh_b / d state (alt_partials) at the
        INS altitude, the dh_b that drives the loop in F.  The same for both
        linearizations: z is linear in the states.  Design C's coefficient is h itself
        (Eq. 3-17 is regular at h = 0; min_alt_c_ft floors only the 1/h terms of its Q).
        """
        h = self.nav[2]
        ve, vn, vz = self.nav[3], self.nav[4], self.nav[5]
        hv = np.zeros(self.n)
        hv[DH] = -1.0
        for idx, coef in alt_partials(self.design, h, math.sqrt(ve * ve + vn * vn + vz * vz)):
            hv[idx] = coef
        return hv

    def predict_baro(self):
        """(gradient, predicted z) of a baro measurement: z_hat = dh_b(x) - dh = h . x."""
        hv = self.baro_gradient()
        return hv, dot(hv, self.x)

    # -- scalar measurement update (Joseph form) -----------------------------------------
    def scalar_update(self, hv, residual, r_var):
        """Conventional Kalman update with one scalar; returns (innov var, normalized)."""
        ph = mv(self.P, hv)
        s = dot(hv, ph) + r_var
        nu = residual / math.sqrt(s)
        gate = self.cfg["gate"]
        if gate is not None and abs(nu) > gate:
            self.stats["rejected"] += 1
            return s, nu
        k = ph / s
        self.x = self.x + k * residual
        a = np.eye(self.n) - k[:, None] * hv[None, :]
        P = mm(mm(a, self.P), a.T.copy()) + r_var * (k[:, None] * k[None, :])
        self.P = 0.5 * (P + P.T)
        self.stats["updates"] += 1
        return s, nu

    def pr(self, sat, z_ft):
        hv, pred = self.predict_pr(sat)
        return self.scalar_update(hv, z_ft - pred, dm.sq(self.cfg["sigma_pr_ft"]))

    def prr(self, sat, sat_vel, z_fps):
        hv, pred = self.predict_prr(sat, sat_vel)
        return self.scalar_update(hv, z_fps - pred, dm.sq(self.cfg["sigma_prr_fps"]))

    def baro(self, z_ft):
        hv, pred = self.predict_baro()
        return self.scalar_update(hv, z_ft - pred, dm.sq(self.cfg["sigma_baro_ft"]))

    # -- outputs -------------------------------------------------------------------------
    def sigmas(self):
        return np.sqrt(np.diag(self.P))


def run(records, design, linearization, cfg=None, max_cycles=None, on_cycle=None,
        use_baro=False):
    """Replay a parsed stream through FilterRef.

    Baro records are processed by design D, and by A, B, C only with use_baro (the host
    feeds them to D alone).

    on_cycle(k, t_s, filt, phase) is called after each time update (phase 'prior') and
    after the cycle's measurements (phase 'post').  Returns the filter.
    """
    filt = FilterRef(design, linearization, cfg)
    cycle = 0
    pending = False          # a prior has been reported but not its post

    def close_cycle():
        if on_cycle is not None:
            on_cycle(cycle, filt.t_s, filt, "post")

    for key, v in records:
        if key == "init":
            filt.init(*v)
        elif key == "ins":
            if pending:
                close_cycle()
                pending = False
                if max_cycles is not None and cycle >= max_cycles:
                    return filt
            filt.ins(*v)
        elif key == "tu":
            if pending:
                close_cycle()
                if max_cycles is not None and cycle >= max_cycles:
                    return filt
            filt.time_update()
            cycle += 1
            if on_cycle is not None:
                on_cycle(cycle, v[0], filt, "prior")
            pending = True
        elif key == "pr":
            filt.pr(np.array(v[2:5]), v[5])
        elif key == "prr":
            filt.prr(np.array(v[2:5]), np.array(v[5:8]), v[8])
        elif key == "baro" and (use_baro or design == "D"):
            filt.baro(v[1])
    if pending:
        close_cycle()
    return filt


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("stream")
    ap.add_argument("--design", choices=DESIGNS)
    ap.add_argument("--linearization", choices=LINEARIZATIONS)
    ap.add_argument("--cycles", type=int, default=None)
    ap.add_argument("--baro", action="store_true",
                    help="designs A, B, C take the stream's baro records too (D always does)")
    ap.add_argument("--tilt-floor", type=float, default=0.0, metavar="RAD2PS",
                    help="tilt process-noise floor, rad^2/s (default 0: off)")
    args = ap.parse_args(argv)
    hint, recs = parse_stream(args.stream)
    design = args.design or hint.get("design", "B")
    lin = args.linearization or hint.get("linearization", "legacy")
    names = STATE_NAMES[design]

    def show(k, t, f, phase):
        if phase != "post":
            return
        s = f.sigmas()
        print("cycle %3d t %7.1f  dh %9.2f (%7.2f)  dvz %7.3f (%6.3f)  north_ft %9.2f (%7.2f)"
              % (k, t, f.x[DH], s[DH], f.x[DVZ], s[DVZ], f.x[DLAT] * WGS84_A_FT,
                 s[DLAT] * WGS84_A_FT))
    cfg = default_config()
    cfg["tilt_q_floor_rad2ps"] = args.tilt_floor
    f = run(recs, design, lin, cfg, max_cycles=args.cycles, on_cycle=show, use_baro=args.baro)
    print("design %s %s: %d updates, %d rejected; states %s"
          % (design, lin, f.stats["updates"], f.stats["rejected"], " ".join(names)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
