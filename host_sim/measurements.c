/*
 * measurements.c -- nonlinear GPS difference measurements (see
 * measurements.h; Section 2.3 of AFAL-TR-77-208).
 */
#include "measurements.h"
#include "geodesy.h"

#include <math.h>

static int finite_d(double x)
{
    return x == x && x - x == 0.0;
}

void meas_default_cfg(meas_cfg *cfg)
{
    cfg->sigma_pr_ft = 20.0;
    cfg->sigma_rr_fps = 1.0 / sqrt(5.0);
    cfg->noise_on = 1;
}

int meas_is_jammed(double t_s, const double start_s[], const double end_s[], size_t n)
{
    size_t i;
    if (start_s == NULL || end_s == NULL) {
        return 0;
    }
    for (i = 0; i < n; ++i) {
        if (t_s >= start_s[i] && t_s < end_s[i]) {
            return 1;
        }
    }
    return 0;
}

/* range and unit line of sight from user to satellite */
static double los(const double sat[3], const double user[3], double u[3])
{
    double d0 = sat[0] - user[0], d1 = sat[1] - user[1], d2 = sat[2] - user[2];
    double r = sqrt(d0 * d0 + d1 * d1 + d2 * d2);
    u[0] = d0 / r;
    u[1] = d1 / r;
    u[2] = d2 / r;
    return r;
}

static int all_finite(const double v[], int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        if (!finite_d(v[i])) {
            return 0;
        }
    }
    return 1;
}

/* the inputs meas_generate needs whether or not the receiver is jammed */
static int inputs_valid(const constellation *c, const meas_cfg *cfg, const sim_traj_sample *s,
                        const double x[TS_COUNT], const int ids[], int n_sat,
                        const sim_rng *rng, const sim_meas out[], const size_t *n_out)
{
    if (c == NULL || cfg == NULL || s == NULL || x == NULL || n_out == NULL ||
        (n_sat > 0 && (ids == NULL || out == NULL)) || n_sat < 0 ||
        !(cfg->sigma_pr_ft >= 0.0) || !(cfg->sigma_rr_fps >= 0.0) ||
        (cfg->noise_on && rng == NULL) || !finite_d(s->t_s) || !finite_d(s->lat_rad) ||
        !finite_d(s->lon_rad) || !finite_d(s->alt_ft)) {
        return 0;
    }
    return all_finite(s->v_enu_fps, 3) && all_finite(x, TS_COUNT);
}

/* room for both measurements of every satellite, and every id in the constellation */
static int sats_valid(const int ids[], int n_sat, size_t cap)
{
    int k;
    if (cap < 2U * (size_t)n_sat) {
        return 0;
    }
    for (k = 0; k < n_sat; ++k) {
        if (ids[k] < 0 || ids[k] >= CONST_NSAT) {
            return 0;
        }
    }
    return 1;
}

/* the pseudo-range and range-rate pair of satellite id into out[0..1] */
static void sat_pair(const constellation *c, const meas_cfg *cfg, double t_s, int id,
                     const double r_true[3], const double v_true[3], const double r_ins[3],
                     const double v_ins[3], double clk_phase, double clk_freq,
                     sim_rng *rng, sim_meas out[2])
{
    double ps[3], vs[3], ut[3], ui[3], rho_t, rho_i, rr_t, rr_i, z_pr, z_rr;
    sim_meas *m;
    int i;
    (void)constellation_sat_ecef(c, id, t_s, ps, vs);
    rho_t = los(ps, r_true, ut);
    rho_i = los(ps, r_ins, ui);
    rr_t = ut[0] * (vs[0] - v_true[0]) + ut[1] * (vs[1] - v_true[1]) +
           ut[2] * (vs[2] - v_true[2]);
    rr_i = ui[0] * (vs[0] - v_ins[0]) + ui[1] * (vs[1] - v_ins[1]) +
           ui[2] * (vs[2] - v_ins[2]);
    z_pr = (rho_t + clk_phase) - rho_i;
    z_rr = (rr_t + clk_freq) - rr_i;
    for (i = 0; i < 2; ++i) {
        m = &out[i];
        m->t_s = t_s;
        m->sat_id = id;
        m->type = (i == 0) ? MEAS_PR : MEAS_RR;
        m->sat_pos_ft[0] = ps[0];
        m->sat_pos_ft[1] = ps[1];
        m->sat_pos_ft[2] = ps[2];
        m->sat_vel_fps[0] = vs[0];
        m->sat_vel_fps[1] = vs[1];
        m->sat_vel_fps[2] = vs[2];
    }
    out[0].noise_free = z_pr;
    out[1].noise_free = z_rr;
    out[0].value = z_pr;
    out[1].value = z_rr;
    if (cfg->noise_on) {
        out[0].value += cfg->sigma_pr_ft * rng_gauss(rng);
        out[1].value += cfg->sigma_rr_fps * rng_gauss(rng);
    }
}

int meas_generate(const constellation *c, const meas_cfg *cfg, const sim_traj_sample *s,
                  const double x[TS_COUNT], const int ids[], int n_sat, int jammed,
                  sim_rng *rng, sim_meas out[], size_t cap, size_t *n_out)
{
    double r_true[3], r_ins[3], v_true[3], v_ins[3], venu_ins[3];
    double lat_i, lon_i, h_i, clk_phase, clk_freq;
    geo_trig trig;
    int k;
    size_t n = 0;
    if (!inputs_valid(c, cfg, s, x, ids, n_sat, rng, out, n_out)) {
        return MEAS_ERR_ARG;
    }
    if (jammed) {
        *n_out = 0;
        return MEAS_OK;
    }
    if (!sats_valid(ids, n_sat, cap)) {
        return MEAS_ERR_ARG;
    }
    /* true and INS-indicated user position and ECEF velocity (the trig of
     * each latitude and longitude once) */
    geo_trig_of(s->lat_rad, s->lon_rad, &trig);
    geo_to_ecef_trig(&trig, s->alt_ft, r_true);
    geo_enu_to_ecef_trig(&trig, s->v_enu_fps, v_true);
    lat_i = s->lat_rad + x[TS_DLAT];
    lon_i = s->lon_rad + x[TS_DLON];
    h_i = s->alt_ft + x[TS_DH];
    geo_trig_of(lat_i, lon_i, &trig);
    geo_to_ecef_trig(&trig, h_i, r_ins);
    venu_ins[0] = s->v_enu_fps[0] + x[TS_DVE];
    venu_ins[1] = s->v_enu_fps[1] + x[TS_DVN];
    venu_ins[2] = s->v_enu_fps[2] + x[TS_DVZ];
    geo_enu_to_ecef_trig(&trig, venu_ins, v_ins);
    clk_phase = x[TS_TU];
    clk_freq = x[TS_BU] + x[TS_TRU];

    for (k = 0; k < n_sat; ++k) {
        sat_pair(c, cfg, s->t_s, ids[k], r_true, v_true, r_ins, v_ins, clk_phase, clk_freq,
                 rng, &out[n]);
        n += 2;
    }
    *n_out = n;
    return MEAS_OK;
}
