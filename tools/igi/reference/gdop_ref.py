"""gdop_ref.py -- numpy reference numbers for tests/constellation.

    PYTHONPATH=tools python3 -m igi.reference.gdop_ref            # the numbers the C test embeds
    PYTHONPATH=tools python3 -m igi.reference.gdop_ref --scan LAT_DEG LON_DEG ALT_FT T_END_S
                                                   # epochs with good geometry

An independent model of the report's constellation (Section 2.3; the
phasing of docs/spec/gps.md section 2): 24 satellites, 3 planes x 8, 63 deg, circular
orbits of 43200 s (radius from GM), planes 120 deg apart, Walker 24/3/1
(plane j advanced 15 deg * j); ECEF = ECI rotated by the earth angle
OMEGA_E * t (axes coincide at constellation time 0).  WGS-84 geodetic ->
ECEF for the user; 5-deg mask on the geodetic elevation; GDOP =
sqrt(trace((H^T H)^-1)), H rows [-u, 1]; best set by trying every
combination of four.
"""
import argparse
import itertools
import math

import numpy as np

FT = 1.0 / 0.3048
A = 6378137.0 * FT
F = 1.0 / 298.257223563
E2 = F * (2 - F)
GM = 3.986004418e14 * FT ** 3
OMEGA_E = 7.2921151467e-5
PERIOD = 43200.0
INC = math.radians(63.0)
MASK = math.radians(5.0)


def radius():
    n = 2 * math.pi / PERIOD
    return (GM / n ** 2) ** (1.0 / 3.0)


def sat_ecef(sid, tc):
    """ECEF position and ECEF-frame velocity at constellation time tc."""
    plane, slot = divmod(sid, 8)
    n = 2 * math.pi / PERIOD
    a = radius()
    u = math.radians(45.0 * slot + 15.0 * plane) + n * tc
    raan = math.radians(120.0 * plane)
    # orbit-plane to inertial: Rz(raan) Rx(inc) [cos u, sin u, 0]
    Rz = np.array([[math.cos(raan), -math.sin(raan), 0], [math.sin(raan), math.cos(raan), 0],
                   [0, 0, 1]])
    Rx = np.array([[1, 0, 0], [0, math.cos(INC), -math.sin(INC)],
                   [0, math.sin(INC), math.cos(INC)]])
    r_i = Rz @ Rx @ (a * np.array([math.cos(u), math.sin(u), 0.0]))
    v_i = Rz @ Rx @ (a * n * np.array([-math.sin(u), math.cos(u), 0.0]))
    th = OMEGA_E * tc
    Rt = np.array([[math.cos(th), math.sin(th), 0], [-math.sin(th), math.cos(th), 0], [0, 0, 1]])
    r_e = Rt @ r_i
    v_e = Rt @ v_i - np.cross([0.0, 0.0, OMEGA_E], r_e)
    return r_e, v_e


def geo_to_ecef(lat, lon, h):
    N = A / math.sqrt(1 - E2 * math.sin(lat) ** 2)
    return np.array([(N + h) * math.cos(lat) * math.cos(lon),
                     (N + h) * math.cos(lat) * math.sin(lon),
                     (N * (1 - E2) + h) * math.sin(lat)])


def elevation(lat, lon, h, sat):
    d = sat - geo_to_ecef(lat, lon, h)
    up = np.array([math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat)])
    return math.asin(d @ up / np.linalg.norm(d))


def gdop(user, sats):
    H = []
    for s in sats:
        d = s - user
        H.append(np.concatenate((-d / np.linalg.norm(d), [1.0])))
    H = np.array(H)
    return math.sqrt(np.trace(np.linalg.inv(H.T @ H)))


def visible(lat, lon, h, tc):
    return [i for i in range(24) if elevation(lat, lon, h, sat_ecef(i, tc)[0]) > MASK]


def best4(lat, lon, h, tc):
    vis = visible(lat, lon, h, tc)
    user = geo_to_ecef(lat, lon, h)
    pos = {i: sat_ecef(i, tc)[0] for i in vis}
    best = (math.inf, None)
    for combo in itertools.combinations(vis, 4):
        try:
            g = gdop(user, [pos[i] for i in combo])
        except np.linalg.LinAlgError:
            continue
        if g < best[0]:
            best = (g, combo)
    return vis, best


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scan", nargs=4, type=float, metavar=("LAT", "LON", "ALT", "TEND"))
    args = ap.parse_args()
    if args.scan:
        lat, lon, alt, tend = math.radians(args.scan[0]), math.radians(args.scan[1]), \
            args.scan[2], args.scan[3]
        print("epoch_s  min_visible  max_best_gdop (every 300 s over [0, %g] s)" % tend)
        for ep in range(0, 43200, 600):
            nv, gmax = 99, 0.0
            for t in np.arange(0.0, tend + 1.0, 300.0):
                vis, (g, _) = best4(lat, lon, alt, ep + t)
                nv, gmax = min(nv, len(vis)), max(gmax, g)
            print("%6d  %2d  %6.2f" % (ep, nv, gmax))
        return
    print("orbit radius %.6f ft, speed %.9f ft/s" % (radius(), radius() * 2 * math.pi / PERIOD))
    # known geometry: user on the equator at lon 0; four satellites
    user = geo_to_ecef(0.0, 0.0, 0.0)
    sats = [np.array([A + 2.0e7, 0.0, 0.0]), np.array([A + 1.0e7, 1.5e7, 0.0]),
            np.array([A + 1.0e7, -0.8e7, 1.3e7]), np.array([A + 1.0e7, -0.8e7, -1.3e7])]
    print("known-geometry GDOP %.12f" % gdop(user, sats))
    for sid, tc in ((0, 0.0), (13, 1234.5), (23, 40000.0)):
        r, v = sat_ecef(sid, tc)
        print("sat %d at %.1f s: r = %.6f %.6f %.6f  v = %.9f %.9f %.9f"
              % ((sid, tc) + tuple(r) + tuple(v)))
    lat, lon, h = math.radians(42.5), math.radians(-100.0), 23335.0
    for tc in (0.0, 3600.0, 20000.0):
        vis, (g, combo) = best4(lat, lon, h, tc)
        print("t %.0f: visible %s best %s gdop %.12f" % (tc, vis, list(combo), g))


if __name__ == "__main__":
    main()
