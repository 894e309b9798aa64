/*
 * constellation.c -- Walker 24/3/1 GPS constellation, visibility, GDOP
 * selection (Section 2.3; see constellation.h).
 */
#include "constellation.h"
#include "geodesy.h"
#include "sim_types.h"

#include <math.h>
#include <stddef.h>

static int finite_d(double x)
{
    return x == x && x - x == 0.0;   /* rejects NaN and +-inf (C99 isfinite needs no macro games) */
}

void constellation_default_cfg(constellation_cfg *cfg)
{
    cfg->epoch_s = 0.0;
    cfg->period_s = 43200.0;                 /* 12 h, Section 2.3 */
    cfg->incl_rad = 63.0 * SIM_DEG;          /* Section 2.3 */
    cfg->raan0_rad = 0.0;
    cfg->u0_rad = 0.0;
    cfg->plane_spacing_rad = 120.0 * SIM_DEG;   /* choice, docs/spec/gps.md section 2 */
    cfg->phase_step_rad = 15.0 * SIM_DEG;       /* Walker 24/3/1: 360 * F / T */
    cfg->mask_rad = 5.0 * SIM_DEG;              /* Section 2.3 */
}

int constellation_init(constellation *c, const constellation_cfg *cfg)
{
    double n;
    int j;
    if (c == NULL || cfg == NULL || !finite_d(cfg->period_s) || cfg->period_s <= 0.0 ||
        !finite_d(cfg->epoch_s) || !finite_d(cfg->incl_rad) || !finite_d(cfg->raan0_rad) ||
        !finite_d(cfg->u0_rad) || !finite_d(cfg->plane_spacing_rad) ||
        !finite_d(cfg->phase_step_rad) || !finite_d(cfg->mask_rad)) {
        return CONST_ERR_ARG;
    }
    c->cfg = *cfg;
    n = 2.0 * SIM_PI / cfg->period_s;
    c->mean_motion_rps = n;
    /* Kepler's third law for a circular orbit: a^3 n^2 = GM */
    c->radius_ft = cbrt(SIM_WGS84_GM_FT3S2 / (n * n));
    c->speed_fps = c->radius_ft * n;
    c->cos_incl = cos(cfg->incl_rad);
    c->sin_incl = sin(cfg->incl_rad);
    for (j = 0; j < CONST_NPLANE; ++j) {
        double raan = cfg->raan0_rad + cfg->plane_spacing_rad * (double)j;
        c->cos_raan[j] = cos(raan);
        c->sin_raan[j] = sin(raan);
    }
    return 0;
}

/* Satellite id at constellation time tc; ct, st = cos, sin of the earth
 * rotation angle SIM_OMEGA_E tc.  vel_fps may be NULL. */
static void sat_ecef(const constellation *c, int id, double tc, double ct, double st,
                     double pos_ft[3], double vel_fps[3])
{
    int plane = id / CONST_PER_PLANE, slot = id % CONST_PER_PLANE;
    double u = c->cfg.u0_rad + (2.0 * SIM_PI / CONST_PER_PLANE) * (double)slot +
               c->cfg.phase_step_rad * (double)plane + c->mean_motion_rps * tc;
    double ci = c->cos_incl, si = c->sin_incl;
    double co = c->cos_raan[plane], so = c->sin_raan[plane];
    double cu = cos(u), su = sin(u);
    double a = c->radius_ft, an = a * c->mean_motion_rps;
    double r[3], v[3], xe, ye;
    /* inertial position and velocity of a circular orbit */
    r[0] = a * (cu * co - su * ci * so);
    r[1] = a * (cu * so + su * ci * co);
    r[2] = a * su * si;
    v[0] = an * (-su * co - cu * ci * so);
    v[1] = an * (-su * so + cu * ci * co);
    v[2] = an * cu * si;
    /* ECEF = Rz(theta)^T ECI, theta = earth rotation angle since time 0 */
    xe = ct * r[0] + st * r[1];
    ye = -st * r[0] + ct * r[1];
    if (pos_ft != NULL) {
        pos_ft[0] = xe;
        pos_ft[1] = ye;
        pos_ft[2] = r[2];
    }
    if (vel_fps != NULL) {
        /* v_ecef = R^T v_eci - omega x r_ecef */
        vel_fps[0] = ct * v[0] + st * v[1] + SIM_OMEGA_E * ye;
        vel_fps[1] = -st * v[0] + ct * v[1] - SIM_OMEGA_E * xe;
        vel_fps[2] = v[2];
    }
}

int constellation_sat_ecef(const constellation *c, int id, double t_s,
                           double pos_ft[3], double vel_fps[3])
{
    double tc, th;
    if (c == NULL || id < 0 || id >= CONST_NSAT || !finite_d(t_s)) {
        return CONST_ERR_ARG;
    }
    tc = c->cfg.epoch_s + t_s;
    th = SIM_OMEGA_E * tc;
    sat_ecef(c, id, tc, cos(th), sin(th), pos_ft, vel_fps);
    return 0;
}

/* Positions (ft) of all the satellites at mission time t_s, the earth
 * rotation evaluated once (the same values as constellation_sat_ecef). */
static void all_sats_ecef(const constellation *c, double t_s, double pos_ft[CONST_NSAT][3])
{
    double tc = c->cfg.epoch_s + t_s;
    double th = SIM_OMEGA_E * tc;
    double ct = cos(th), st = sin(th);
    int id;
    for (id = 0; id < CONST_NSAT; ++id) {
        sat_ecef(c, id, tc, ct, st, pos_ft[id], NULL);
    }
}

/* Elevation of a satellite above the geodetic horizon of a user at ECEF
 * user_ft, whose latitude and longitude have the sines and cosines t. */
static double elevation(const geo_trig *t, const double user_ft[3], const double sat_ft[3],
                        double enu[3])
{
    double d[3], hor;
    d[0] = sat_ft[0] - user_ft[0];
    d[1] = sat_ft[1] - user_ft[1];
    d[2] = sat_ft[2] - user_ft[2];
    geo_ecef_to_enu_trig(t, d, enu);
    hor = sqrt(enu[0] * enu[0] + enu[1] * enu[1]);
    return atan2(enu[2], hor);
}

void constellation_el_az(double lat_rad, double lon_rad, double h_ft,
                         const double sat_ft[3], double *el_rad, double *az_rad)
{
    double user[3], enu[3], el;
    geo_trig t;
    geo_trig_of(lat_rad, lon_rad, &t);
    geo_to_ecef_trig(&t, h_ft, user);
    el = elevation(&t, user, sat_ft, enu);
    if (el_rad != NULL) {
        *el_rad = el;
    }
    if (az_rad != NULL) {
        double az = atan2(enu[0], enu[1]);
        *az_rad = az < 0.0 ? az + 2.0 * SIM_PI : az;
    }
}

/* The satellites above the mask at t_s seen from the user (whose ECEF
 * position and trig values are given): ids in increasing order and their
 * positions; returns their number. */
static int visible_at(const constellation *c, double t_s, const geo_trig *t,
                      const double user_ft[3], int ids[CONST_NSAT], double pos_ft[][3])
{
    double p[CONST_NSAT][3];
    int id, q, n = 0;
    all_sats_ecef(c, t_s, p);
    for (id = 0; id < CONST_NSAT; ++id) {
        double enu[3];
        if (elevation(t, user_ft, p[id], enu) > c->cfg.mask_rad) {
            ids[n] = id;
            for (q = 0; q < 3; ++q) {
                pos_ft[n][q] = p[id][q];
            }
            n++;
        }
    }
    return n;
}

int constellation_visible(const constellation *c, double t_s, double lat_rad,
                          double lon_rad, double h_ft, int ids[CONST_NSAT])
{
    double user[3], pos[CONST_NSAT][3];
    geo_trig t;
    if (c == NULL || ids == NULL || !finite_d(t_s) || !finite_d(lat_rad) ||
        !finite_d(lon_rad) || !finite_d(h_ft)) {
        return CONST_ERR_ARG;
    }
    geo_trig_of(lat_rad, lon_rad, &t);
    geo_to_ecef_trig(&t, h_ft, user);
    return visible_at(c, t_s, &t, user, ids, pos);
}

/* trace of the inverse of a symmetric 4x4 matrix by Gauss-Jordan with
 * partial pivoting; returns 0, or -1 if a pivot is negligible. */
static int trace_inv4(const double m_in[4][4], double *tr)
{
    double m[4][8];
    int i, j, k;
    double scale = 0.0;
    for (i = 0; i < 4; ++i) {
        for (j = 0; j < 4; ++j) {
            m[i][j] = m_in[i][j];
            m[i][j + 4] = (i == j) ? 1.0 : 0.0;
            if (fabs(m_in[i][j]) > scale) {
                scale = fabs(m_in[i][j]);
            }
        }
    }
    for (k = 0; k < 4; ++k) {
        int p = k;
        double piv;
        for (i = k + 1; i < 4; ++i) {
            if (fabs(m[i][k]) > fabs(m[p][k])) {
                p = i;
            }
        }
        if (fabs(m[p][k]) <= 1.0e-12 * scale) {
            return -1;
        }
        if (p != k) {
            for (j = 0; j < 8; ++j) {
                double t = m[k][j];
                m[k][j] = m[p][j];
                m[p][j] = t;
            }
        }
        piv = m[k][k];
        for (j = 0; j < 8; ++j) {
            m[k][j] /= piv;
        }
        for (i = 0; i < 4; ++i) {
            if (i != k) {
                double f = m[i][k];
                for (j = 0; j < 8; ++j) {
                    m[i][j] -= f * m[k][j];
                }
            }
        }
    }
    *tr = m[0][4] + m[1][5] + m[2][6] + m[3][7];
    return 0;
}

/* H row [-u^T 1] of a satellite seen from the user (u the unit line of
 * sight); returns 0, or -1 when the satellite is at the user. */
static int gdop_row(const double user_ft[3], const double sat_ft[3], double h[4])
{
    double d[3], rng;
    d[0] = sat_ft[0] - user_ft[0];
    d[1] = sat_ft[1] - user_ft[1];
    d[2] = sat_ft[2] - user_ft[2];
    rng = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(rng > 0.0)) {
        return -1;
    }
    h[0] = -d[0] / rng;
    h[1] = -d[1] / rng;
    h[2] = -d[2] / rng;
    h[3] = 1.0;
    return 0;
}

/* H^T H += h h^T, upper triangle (the lower one is its mirror). */
static void hth_add(double hth[4][4], const double h[4])
{
    int i, j;
    for (i = 0; i < 4; ++i) {
        for (j = i; j < 4; ++j) {
            hth[i][j] += h[i] * h[j];
        }
    }
}

/* sqrt(trace((H^T H)^-1)) from the upper triangle; 0 or CONST_ERR_ARG. */
static int gdop_finish(double hth[4][4], double *gdop)
{
    double tr;
    int i, j;
    for (i = 1; i < 4; ++i) {
        for (j = 0; j < i; ++j) {
            hth[i][j] = hth[j][i];
        }
    }
    if (trace_inv4((const double(*)[4])hth, &tr) != 0 || !(tr > 0.0)) {
        return CONST_ERR_ARG;
    }
    *gdop = sqrt(tr);
    return 0;
}

int constellation_gdop(const double user_ft[3], const double sat_ft[][3], int n,
                       double *gdop)
{
    double hth[4][4] = {{0.0}};
    int k;
    if (user_ft == NULL || sat_ft == NULL || gdop == NULL || n < 4) {
        return CONST_ERR_ARG;
    }
    for (k = 0; k < n; ++k) {
        double h[4];
        if (gdop_row(user_ft, sat_ft[k], h) != 0) {
            return CONST_ERR_ARG;
        }
        hth_add(hth, h);
    }
    return gdop_finish(hth, gdop);
}

/* GDOP of the four satellites a, b, cc, d; kept in best/best_ids when lower */
static void consider_quad(double h[][4], const int ok[], const int vis[],
                          int a, int b, int cc, int d, double *best, int best_ids[4])
{
    double hth[4][4] = {{0.0}}, g;
    if (!(ok[a] && ok[b] && ok[cc] && ok[d])) {
        return;
    }
    hth_add(hth, h[a]);
    hth_add(hth, h[b]);
    hth_add(hth, h[cc]);
    hth_add(hth, h[d]);
    if (gdop_finish(hth, &g) == 0 && g < *best) {
        *best = g;
        best_ids[0] = vis[a];
        best_ids[1] = vis[b];
        best_ids[2] = vis[cc];
        best_ids[3] = vis[d];
    }
}

int constellation_select(const constellation *c, double t_s, double lat_rad,
                         double lon_rad, double h_ft, int ids_out[4], double *gdop)
{
    int vis[CONST_NSAT], ok[CONST_NSAT];
    double pos[CONST_NSAT][3], h[CONST_NSAT][4];
    double user[3];
    double best = HUGE_VAL;
    int best_ids[4] = {-1, -1, -1, -1};
    int n, a, b, cc, d, k;
    geo_trig t;
    if (c == NULL || ids_out == NULL || !finite_d(t_s) || !finite_d(lat_rad) ||
        !finite_d(lon_rad) || !finite_d(h_ft)) {
        return CONST_ERR_ARG;
    }
    geo_trig_of(lat_rad, lon_rad, &t);
    geo_to_ecef_trig(&t, h_ft, user);
    n = visible_at(c, t_s, &t, user, vis, pos);
    if (n < 4) {
        return CONST_ERR_FEW;
    }
    /* each satellite's row of H once, then every combination */
    for (k = 0; k < n; ++k) {
        ok[k] = gdop_row(user, pos[k], h[k]) == 0;
    }
    for (a = 0; a < n - 3; ++a) {
        for (b = a + 1; b < n - 2; ++b) {
            for (cc = b + 1; cc < n - 1; ++cc) {
                for (d = cc + 1; d < n; ++d) {
                    consider_quad(h, ok, vis, a, b, cc, d,
                                  &best, best_ids);
                }
            }
        }
    }
    if (best_ids[0] < 0) {
        return CONST_ERR_FEW;
    }
    for (k = 0; k < 4; ++k) {
        ids_out[k] = best_ids[k];
    }
    if (gdop != NULL) {
        *gdop = best;
    }
    return 0;
}
