/*
 * filter_meas.c -- scalar measurement processing: pseudo-range and
 * range-rate updates (innovation gate, then Bierman) and the predictions
 * igi_filter_predict_pr / _prr.  Gradients come from gps_meas.c; the
 * baro measurement (filter_baro.c) shares the update path.
 */
#include <string.h>

#include "igi_internal.h"
#include "gps_internal.h"
#include "ud_internal.h"

#define MEAS_W_H   IGI_MEAS_W_H     /* staging in the scratch: gps_internal.h */
#define MEAS_W_GEO IGI_MEAS_W_GEO

igi_status igi__meas_ready(const igi_filter *f)
{
    igi_status st = igi__filter_valid(f);
    if ((st == IGI_OK) && (f->n_pending != 0u)) {
        st = IGI_ERR_ORDER;
    }
    return st;
}

igi_status igi__meas_time_check(const igi_filter *f, int64_t t_us)
{
    if (f->n_pending != 0u) {
        return IGI_ERR_ORDER;
    }
    if (t_us != f->nav.t_us) {
        return IGI_ERR_TIME;
    }
    return IGI_OK;
}

/* Envelope (residual), gate, then Bierman staged, the resulting state
 * checked against the envelope and the new variances against the readouts'
 * floor, and only then committed; out written only on success.  |residual| <= max_resid keeps nu = residual / sqrt(s)
 * finite as well (s >= r >= IGI_REAL_MIN).  One sweep over the factors
 * (igi_ud_meas_sweep) gives s for the gate and stages the update; its own
 * failure is reported only once the gate has passed the measurement, as
 * the two-step update did. */
igi_status igi__meas_process(igi_filter *f, const igi_real h_s[IGI_FILTER_MAX_STATES],
                             const unsigned char *nz, size_t n_nz,
                             igi_real z_hat, igi_real z, igi_real sigma_meas,
                             igi_real max_resid, igi_meas_result *out)
{
    igi_real x_new[IGI_FILTER_MAX_STATES];
    const size_t n = f->n;   /* one read: both loops below visibly cover x_new[0..n) */
    const igi_real *dx = NULL;
    igi_real r = sigma_meas * sigma_meas;
    igi_real s = IGI_R(0.0);
    igi_real nu;
    igi_real residual = z - z_hat;
    size_t i;
    igi_status st;
    igi_status st_update = IGI_OK;

    if (!IGI_ISFINITE(residual) || !IGI_ISFINITE(z_hat)) {
        return IGI_ERR_NONFINITE;
    }
    if (!(IGI_FABS(residual) <= max_resid)) {
        return IGI_ERR_ENVELOPE;   /* before the gate: refused, not counted */
    }
    /* The filter writes its factors only through the kernels: one
     * validation and one sweep serve the gate and the update. */
    st = igi_ud_meas_sweep(f->n, f->ud, h_s, nz, n_nz, r, &f->scratch->u.ud, &s, &st_update);
    if (st != IGI_OK) {
        return st;
    }
    nu = residual / IGI_SQRT(s);
    if (f->cfg.gate_sigma > IGI_R(0.0) && !(IGI_FABS(nu) <= f->cfg.gate_sigma)) {
        f->n_rejected += 1u;   /* a normal outcome: state and U-D untouched */
        out->predicted = z_hat;
        out->residual = residual;
        out->innov_var = s;
        out->norm_innov = nu;
        out->accepted = 0;
        return IGI_OK;
    }
    if (st_update != IGI_OK) {
        return st_update;
    }
    st = igi_ud_meas_gain(f->n, residual, s, &f->scratch->u.ud, &dx);
    if (st != IGI_OK) {
        return st;
    }
    for (i = 0u; i < n; ++i) {
        x_new[i] = f->x[i] + dx[i];
    }
    if (!igi__in_envelope(f, x_new)) {
        return IGI_ERR_ENVELOPE;
    }
    /* a variance the readouts could no longer return (report units) */
    if (!igi__variances_readable(f, f->scratch->u.ud.ud)) {
        return IGI_ERR_NUMERIC;
    }
    (void)igi_ud_meas_apply(f->n, f->ud, &f->scratch->u.ud);  /* cannot fail: n, pointers checked */
    for (i = 0u; i < n; ++i) {
        f->x[i] = x_new[i];
    }
    f->n_accepted += 1u;
    out->predicted = z_hat;
    out->residual = residual;
    out->innov_var = s;
    out->norm_innov = nu;
    out->accepted = 1;
    return IGI_OK;
}

igi_status igi_filter_pseudorange(igi_filter *f, int64_t t_us, const igi_real sat_ecef_ft[3],
                                  igi_real z_ft, igi_meas_result *out)
{
    /* The states the gradient can have nonzero (gps_meas.c, Eq. 3-28;
     * every other h_s entry is +0): position and clock phase. */
    static const unsigned char pr_nz[4] = {
        (unsigned char)IGI_ST_DLON, (unsigned char)IGI_ST_DLAT, (unsigned char)IGI_ST_DH,
        (unsigned char)IGI_ST_TU
    };
    igi_real *h_s;
    igi_real z_hat = IGI_R(0.0);
    const igi_real *gc = NULL;
    int fresh = 0;
    igi_status st;

    if ((f == NULL) || (sat_ecef_ft == NULL) || (out == NULL)) {
        return IGI_ERR_NULL;
    }
    st = igi__meas_ready(f);
    if (st == IGI_OK) {
        st = igi__meas_time_check(f, t_us);
    }
    if (st != IGI_OK) {
        return st;
    }
    if (!igi__all_finite(sat_ecef_ft, 3u) || !IGI_ISFINITE(z_ft)) {
        return IGI_ERR_NONFINITE;
    }
    h_s = &f->scratch->u.ud.w[MEAS_W_H];
    st = igi__meas_geo(f, &f->scratch->u.ud.w[MEAS_W_GEO], &gc, &fresh);
    if (st == IGI_OK) {
        st = igi__meas_pr_at(f, gc, sat_ecef_ft, h_s, &z_hat);
    }
    if (st == IGI_OK) {
        st = igi__meas_process(f, h_s, pr_nz, sizeof pr_nz, z_hat, z_ft, f->cfg.sigma_pr_ft,
                          IGI_FILTER_MAX_ABS_PR_RESID_FT, out);
    }
    if ((st == IGI_OK) && (fresh != 0)) {
        igi__meas_geo_keep(f, gc);   /* for the cycle's other measurements */
    }
    return st;
}

igi_status igi_filter_range_rate(igi_filter *f, int64_t t_us, const igi_real sat_ecef_ft[3],
                                 const igi_real sat_vel_ecef_fps[3], igi_real z_fps,
                                 igi_meas_result *out)
{
    /* As pr_nz (Eq. 3-29): velocity and clock frequency, and the position
     * terms (zero when cfg.prr_position_terms is 0: a listed zero is
     * summed as the dense sum does). */
    static const unsigned char prr_nz[7] = {
        (unsigned char)IGI_ST_DLON, (unsigned char)IGI_ST_DLAT, (unsigned char)IGI_ST_DH,
        (unsigned char)IGI_ST_DVE, (unsigned char)IGI_ST_DVN, (unsigned char)IGI_ST_DVZ,
        (unsigned char)IGI_ST_TRU
    };
    igi_real *h_s;
    igi_real z_hat = IGI_R(0.0);
    const igi_real *gc = NULL;
    int fresh = 0;
    igi_status st;

    if ((f == NULL) || (sat_ecef_ft == NULL) || (sat_vel_ecef_fps == NULL) || (out == NULL)) {
        return IGI_ERR_NULL;
    }
    st = igi__meas_ready(f);
    if (st == IGI_OK) {
        st = igi__meas_time_check(f, t_us);
    }
    if (st != IGI_OK) {
        return st;
    }
    if (!igi__all_finite(sat_ecef_ft, 3u) || !igi__all_finite(sat_vel_ecef_fps, 3u)
        || !IGI_ISFINITE(z_fps)) {
        return IGI_ERR_NONFINITE;
    }
    h_s = &f->scratch->u.ud.w[MEAS_W_H];
    st = igi__meas_geo(f, &f->scratch->u.ud.w[MEAS_W_GEO], &gc, &fresh);
    if (st == IGI_OK) {
        st = igi__meas_prr_at(f, gc, sat_ecef_ft, sat_vel_ecef_fps, h_s, &z_hat);
    }
    if (st == IGI_OK) {
        st = igi__meas_process(f, h_s, prr_nz, sizeof prr_nz, z_hat, z_fps, f->cfg.sigma_prr_fps,
                          IGI_FILTER_MAX_ABS_PRR_RESID_FPS, out);
    }
    if ((st == IGI_OK) && (fresh != 0)) {
        igi__meas_geo_keep(f, gc);   /* for the cycle's other measurements */
    }
    return st;
}

/* h in report units and z_hat, written only if all are finite (a diverged
 * state can make them NaN): IGI_ERR_NONFINITE, outputs untouched. */
igi_status igi__predict_out(const igi_filter *f, const igi_real h_s[IGI_FILTER_MAX_STATES],
                            igi_real z_hat, igi_real h_report[IGI_FILTER_MAX_STATES],
                            igi_real *z_hat_out)
{
    igi_real h[IGI_FILTER_MAX_STATES];
    size_t i;
    for (i = 0u; i < IGI_N_MAX; ++i) {
        h[i] = (i < f->n) ? (h_s[i] * f->scale[i]) : IGI_R(0.0);
    }
    if (!igi__all_finite(h, IGI_FILTER_MAX_STATES) || !IGI_ISFINITE(z_hat)) {
        return IGI_ERR_NONFINITE;
    }
    (void)memcpy(h_report, h, sizeof h);
    *z_hat_out = z_hat;
    return IGI_OK;
}

igi_status igi_filter_predict_pr(const igi_filter *f, const igi_real sat_ecef_ft[3],
                                 igi_real h_report[IGI_FILTER_MAX_STATES],
                                 igi_real *z_hat_ft)
{
    igi_real h_s[IGI_FILTER_MAX_STATES];
    igi_real geo[IGI_FILTER_MEAS_GEO_LEN];
    igi_real z_hat = IGI_R(0.0);
    const igi_real *gc = NULL;
    int fresh = 0;
    igi_status st;

    if ((f == NULL) || (sat_ecef_ft == NULL) || (h_report == NULL) || (z_hat_ft == NULL)) {
        return IGI_ERR_NULL;
    }
    st = igi__meas_ready(f);
    if (st != IGI_OK) {
        return st;
    }
    if (!igi__all_finite(sat_ecef_ft, 3u)) {
        return IGI_ERR_NONFINITE;
    }
    /* on the stack, not in the scratch: a prediction is a readout of a
     * const filter and touches no shared storage (docs/filter.md) */
    st = igi__meas_geo(f, geo, &gc, &fresh);
    if (st == IGI_OK) {
        st = igi__meas_pr_at(f, gc, sat_ecef_ft, h_s, &z_hat);
    }
    if (st != IGI_OK) {
        return st;
    }
    return igi__predict_out(f, h_s, z_hat, h_report, z_hat_ft);
}

igi_status igi_filter_predict_prr(const igi_filter *f, const igi_real sat_ecef_ft[3],
                                  const igi_real sat_vel_ecef_fps[3],
                                  igi_real h_report[IGI_FILTER_MAX_STATES],
                                  igi_real *z_hat_fps)
{
    igi_real h_s[IGI_FILTER_MAX_STATES];
    igi_real geo[IGI_FILTER_MEAS_GEO_LEN];
    igi_real z_hat = IGI_R(0.0);
    const igi_real *gc = NULL;
    int fresh = 0;
    igi_status st;

    if ((f == NULL) || (sat_ecef_ft == NULL) || (sat_vel_ecef_fps == NULL)
        || (h_report == NULL) || (z_hat_fps == NULL)) {
        return IGI_ERR_NULL;
    }
    st = igi__meas_ready(f);
    if (st != IGI_OK) {
        return st;
    }
    if (!igi__all_finite(sat_ecef_ft, 3u) || !igi__all_finite(sat_vel_ecef_fps, 3u)) {
        return IGI_ERR_NONFINITE;
    }
    /* on the stack, as igi_filter_predict_pr */
    st = igi__meas_geo(f, geo, &gc, &fresh);
    if (st == IGI_OK) {
        st = igi__meas_prr_at(f, gc, sat_ecef_ft, sat_vel_ecef_fps, h_s, &z_hat);
    }
    if (st != IGI_OK) {
        return st;
    }
    return igi__predict_out(f, h_s, z_hat, h_report, z_hat_fps);
}
