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
    cfg->plane_spacing_rad = 120.0 * SIM_DEG;   /* choice, MODEL_NOTES 3 */
    cfg->phase_step_rad = 15.0 * SIM_DEG;       /* Walker 24/3/1: 360 * F / T */
    cfg->mask_rad = 5.0 * SIM_DEG;              /* Section 2.3 */
}

int constellation_init(constellation *c, const constellation_cfg *cfg)
{
    double n;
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
    return 0;
}

int constellation_sat_ecef(const constellation *c, int id, double t_s,
                           double pos_ft[3], double vel_fps[3])
{
    int plane, slot;
    double tc, u, raan, ci, si, cu, su, co, so, th, ct, st;
    double r[3], v[3], a, an;
    if (c == NULL || id < 0 || id >= CONST_NSAT || !finite_d(t_s)) {
        return CONST_ERR_ARG;
    }
    plane = id / CONST_PER_PLANE;
    slot = id % CONST_PER_PLANE;
    tc = c->cfg.epoch_s + t_s;
    u = c->cfg.u0_rad + (2.0 * SIM_PI / CONST_PER_PLANE) * (double)slot +
        c->cfg.phase_step_rad * (double)plane + c->mean_motion_rps * tc;
    raan = c->cfg.raan0_rad + c->cfg.plane_spacing_rad * (double)plane;
    ci = cos(c->cfg.incl_rad);
    si = sin(c->cfg.incl_rad);
    cu = cos(u);
    su = sin(u);
    co = cos(raan);
    so = sin(raan);
    a = c->radius_ft;
    an = a * c->mean_motion_rps;
    /* inertial position and velocity of a circular orbit */
    r[0] = a * (cu * co - su * ci * so);
    r[1] = a * (cu * so + su * ci * co);
    r[2] = a * su * si;
    v[0] = an * (-su * co - cu * ci * so);
    v[1] = an * (-su * so + cu * ci * co);
    v[2] = an * cu * si;
    /* ECEF = Rz(theta)^T ECI, theta = earth rotation angle since time 0 */
    th = SIM_OMEGA_E * tc;
    ct = cos(th);
    st = sin(th);
    {
        double xe = ct * r[0] + st * r[1];
        double ye = -st * r[0] + ct * r[1];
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
    return 0;
}

void constellation_el_az(double lat_rad, double lon_rad, double h_ft,
                         const double sat_ft[3], double *el_rad, double *az_rad)
{
    double user[3], d[3], enu[3], hor;
    geo_to_ecef(lat_rad, lon_rad, h_ft, user);
    d[0] = sat_ft[0] - user[0];
    d[1] = sat_ft[1] - user[1];
    d[2] = sat_ft[2] - user[2];
    geo_ecef_to_enu(lat_rad, lon_rad, d, enu);
    hor = sqrt(enu[0] * enu[0] + enu[1] * enu[1]);
    if (el_rad != NULL) {
        *el_rad = atan2(enu[2], hor);
    }
    if (az_rad != NULL) {
        double az = atan2(enu[0], enu[1]);
        *az_rad = az < 0.0 ? az + 2.0 * SIM_PI : az;
    }
}

int constellation_visible(const constellation *c, double t_s, double lat_rad,
                          double lon_rad, double h_ft, int ids[CONST_NSAT])
{
    int id, n = 0;
    if (c == NULL || ids == NULL || !finite_d(t_s) || !finite_d(lat_rad) ||
        !finite_d(lon_rad) || !finite_d(h_ft)) {
        return CONST_ERR_ARG;
    }
    for (id = 0; id < CONST_NSAT; ++id) {
        double p[3], el;
        (void)constellation_sat_ecef(c, id, t_s, p, NULL);
        constellation_el_az(lat_rad, lon_rad, h_ft, p, &el, NULL);
        if (el > c->cfg.mask_rad) {
            ids[n++] = id;
        }
    }
    return n;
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

int constellation_gdop(const double user_ft[3], const double sat_ft[][3], int n,
                       double *gdop)
{
    double hth[4][4] = {{0.0}};
    double tr;
    int k, i, j;
    if (user_ft == NULL || sat_ft == NULL || gdop == NULL || n < 4) {
        return CONST_ERR_ARG;
    }
    for (k = 0; k < n; ++k) {
        double d[3], rng, h[4];
        d[0] = sat_ft[k][0] - user_ft[0];
        d[1] = sat_ft[k][1] - user_ft[1];
        d[2] = sat_ft[k][2] - user_ft[2];
        rng = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (!(rng > 0.0)) {
            return CONST_ERR_ARG;
        }
        h[0] = -d[0] / rng;
        h[1] = -d[1] / rng;
        h[2] = -d[2] / rng;
        h[3] = 1.0;
        for (i = 0; i < 4; ++i) {
            for (j = 0; j < 4; ++j) {
                hth[i][j] += h[i] * h[j];
            }
        }
    }
    if (trace_inv4((const double(*)[4])hth, &tr) != 0 || !(tr > 0.0)) {
        return CONST_ERR_ARG;
    }
    *gdop = sqrt(tr);
    return 0;
}

int constellation_select(const constellation *c, double t_s, double lat_rad,
                         double lon_rad, double h_ft, int ids_out[4], double *gdop)
{
    int vis[CONST_NSAT];
    double pos[CONST_NSAT][3];
    double user[3];
    double best = HUGE_VAL;
    int best_ids[4] = {-1, -1, -1, -1};
    int n, a, b, cc, d, k;
    if (ids_out == NULL) {
        return CONST_ERR_ARG;
    }
    n = constellation_visible(c, t_s, lat_rad, lon_rad, h_ft, vis);
    if (n < 0) {
        return n;
    }
    if (n < 4) {
        return CONST_ERR_FEW;
    }
    for (k = 0; k < n; ++k) {
        (void)constellation_sat_ecef(c, vis[k], t_s, pos[k], NULL);
    }
    geo_to_ecef(lat_rad, lon_rad, h_ft, user);
    for (a = 0; a < n - 3; ++a) {
        for (b = a + 1; b < n - 2; ++b) {
            for (cc = b + 1; cc < n - 1; ++cc) {
                for (d = cc + 1; d < n; ++d) {
                    double s4[4][3], g;
                    int q;
                    for (q = 0; q < 3; ++q) {
                        s4[0][q] = pos[a][q];
                        s4[1][q] = pos[b][q];
                        s4[2][q] = pos[cc][q];
                        s4[3][q] = pos[d][q];
                    }
                    if (constellation_gdop(user, (const double(*)[3])s4, 4, &g) == 0 && g < best) {
                        best = g;
                        best_ids[0] = vis[a];
                        best_ids[1] = vis[b];
                        best_ids[2] = vis[cc];
                        best_ids[3] = vis[d];
                    }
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
