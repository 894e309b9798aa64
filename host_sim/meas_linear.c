/*
 * meas_linear.c -- first-order measurement and filter-truth sensitivities
 * (meas_linear.h).
 */
#include "meas_linear.h"

#include <math.h>
#include <string.h>

#include "geodesy.h"
#include "mission.h"
#include "mission_record.h"

static int finite_d(double x)
{
    return x == x && x - x == 0.0;
}

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

int ml_rows(const constellation *c, const sim_traj_sample *s, int sat_id,
            double h_pr[TS_COUNT], double h_rr[TS_COUNT])
{
    double ps[3], vs[3], r[3], v[3], u[3], g[3], q[3], rho, ug, rm, rn;
    double east[3], north[3], up[3], j_lat[3], j_lon[3], dv_lat[3], dv_lon[3];
    double sl, cl, so, co, ve, vn, vu;
    geo_trig t;
    int i;
    if (s == NULL || h_pr == NULL || h_rr == NULL || !finite_d(s->lat_rad) ||
        !finite_d(s->lon_rad) || !finite_d(s->alt_ft) || !finite_d(s->v_enu_fps[0]) ||
        !finite_d(s->v_enu_fps[1]) || !finite_d(s->v_enu_fps[2])) {
        return ML_ERR_ARG;
    }
    if (constellation_sat_ecef(c, sat_id, s->t_s, ps, vs) != 0) {
        return ML_ERR_ARG;          /* c NULL, sat_id out of range, t_s not finite */
    }
    geo_trig_of(s->lat_rad, s->lon_rad, &t);
    geo_to_ecef_trig(&t, s->alt_ft, r);
    geo_enu_to_ecef_trig(&t, s->v_enu_fps, v);
    geo_radii(s->lat_rad, &rm, &rn);
    sl = t.sl;
    cl = t.cl;
    so = t.so;
    co = t.co;
    ve = s->v_enu_fps[0];
    vn = s->v_enu_fps[1];
    vu = s->v_enu_fps[2];
    /* the local axes in ECEF (columns of geo_enu_to_ecef's rotation) */
    east[0] = -so;
    east[1] = co;
    east[2] = 0.0;
    north[0] = -sl * co;
    north[1] = -sl * so;
    north[2] = cl;
    up[0] = cl * co;
    up[1] = cl * so;
    up[2] = sl;
    for (i = 0; i < 3; ++i) {
        double d = ps[i] - r[i];
        u[i] = d;
        g[i] = vs[i] - v[i];
        /* d r / d lat, d r / d lon of the geodetic position */
        j_lat[i] = (rm + s->alt_ft) * north[i];
        j_lon[i] = (rn + s->alt_ft) * cl * east[i];
    }
    /* d C / d lat: east' = 0, north' = -up, up' = north;
     * d C / d lon: east' = (-co, -so, 0), north' = -sin L east, up' = cos L east */
    for (i = 0; i < 3; ++i) {
        dv_lat[i] = -vn * up[i] + vu * north[i];
        dv_lon[i] = -sl * vn * east[i] + cl * vu * east[i];
    }
    dv_lon[0] += -co * ve;
    dv_lon[1] += -so * ve;
    rho = sqrt(dot3(u, u));
    for (i = 0; i < 3; ++i) {
        u[i] /= rho;
    }
    ug = dot3(u, g);
    for (i = 0; i < 3; ++i) {
        q[i] = (g[i] - u[i] * ug) / rho;
    }
    for (i = 0; i < TS_COUNT; ++i) {
        h_pr[i] = 0.0;
        h_rr[i] = 0.0;
    }
    h_pr[TS_DLAT] = dot3(u, j_lat);
    h_pr[TS_DLON] = dot3(u, j_lon);
    h_pr[TS_DH] = dot3(u, up);
    h_pr[TS_TU] = 1.0;
    h_rr[TS_DLAT] = dot3(q, j_lat) + dot3(u, dv_lat);
    h_rr[TS_DLON] = dot3(q, j_lon) + dot3(u, dv_lon);
    h_rr[TS_DH] = dot3(q, up);
    h_rr[TS_DVE] = dot3(u, east);
    h_rr[TS_DVN] = dot3(u, north);
    h_rr[TS_DVZ] = dot3(u, up);
    h_rr[TS_BU] = 1.0;
    h_rr[TS_TRU] = 1.0;
    return ML_OK;
}

int ml_baro_row(const sim_traj_sample *s, double h_t[TS_COUNT])
{
    int i;
    if (s == NULL || h_t == NULL || !finite_d(s->alt_ft) || !finite_d(s->speed_fps) ||
        !finite_d(s->v_enu_fps[2])) {
        return ML_ERR_ARG;
    }
    for (i = 0; i < TS_COUNT; ++i) {
        h_t[i] = 0.0;
    }
    /* z = delta h_b - dh, delta h_b of Eq. 2-6 as truth_baro_error forms it */
    h_t[TS_EPO] = 1.0;
    h_t[TS_EHSF] = s->alt_ft;
    h_t[TS_CSP] = s->speed_fps * s->speed_fps;
    h_t[TS_TAUB] = -s->v_enu_fps[2];
    h_t[TS_DH] = -1.0;
    return ML_OK;
}

int ml_filter_truth_matrix(int d, const sim_traj_sample *s,
                           double T[IGI_FILTER_MAX_STATES][TS_COUNT])
{
    double x[TS_COUNT], tv[IGI_FILTER_MAX_STATES], extra;
    int i, j;
    if (s == NULL || T == NULL || d < MIS_DESIGN_A || d >= MIS_N_DESIGNS ||
        !finite_d(s->alt_ft) || s->alt_ft == 0.0) {
        return ML_ERR_ARG;
    }
    for (j = 0; j < TS_COUNT; ++j) {
        memset(x, 0, sizeof x);
        x[j] = 1.0;
        mis_filter_truth(d, s, x, 0.0, tv, &extra);
        for (i = 0; i < IGI_FILTER_MAX_STATES; ++i) {
            T[i][j] = tv[i];
        }
    }
    return ML_OK;
}
