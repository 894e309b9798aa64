/*
 * filter_baro.c -- the baro-altitude measurement (docs/filter.md): z = the
 * baro altimeter's indicated altitude minus the INS-indicated altitude,
 * the difference the baro-inertial loop forms (Eq. 2-6, Eqs. 2-2..2-4),
 * predicted as z_hat = delta h_b(x) - delta h with the design's delta h_b
 * (the altimeter terms of F, igi_model_alt_terms).  Processed by the
 * pseudo-range's update path (igi__meas_process: gate, Bierman, envelope,
 * counters).
 */
#include "igi_internal.h"
#include "gps_internal.h"

/* The states the gradient can have nonzero: dh and the design's delta h_b
 * states (D: e_po, e_hsf, c_sp; A: the first two; B, C: the first only). */
static const unsigned char baro_nz[4] = {
    (unsigned char)IGI_ST_DH, (unsigned char)IGI_ST_ALT0, (unsigned char)IGI_ST_ALT1,
    (unsigned char)IGI_ST_ALT2
};
#define BARO_MAX_DHB 3u   /* delta h_b states at most (IGI_ST_ALT0 .. IGI_ST_ALT2) */

/* h_s (internal units, +0 off baro_nz), z_hat and the count of listed
 * nonzeros for f's design at the time of x (h = nav_x's altitude).
 * Returns IGI_OK; IGI_ERR_ORDER (the design not known: a struct
 * overwritten since init). */
static igi_status baro_gradient(const igi_filter *f, igi_real h_s[IGI_FILTER_MAX_STATES],
                                igi_real *z_hat, size_t *n_nz)
{
    const igi_real *const v = f->nav_x.v_enu_fps;
    igi_alt_terms alt;
    size_t n_dhb;
    size_t i;
    igi_real zh;
    /* at the INS altitude and 3-D speed of x (D's c_sp v^2, Eq. 2-6; the
     * speed changes only self terms for A, B, C) */
    igi_status st = igi_model_alt_terms(&f->cfg, f->nav_x.alt_ft,
                                        IGI_SQRT((v[0] * v[0]) + (v[1] * v[1]) + (v[2] * v[2])),
                                        &alt);
    if (st != IGI_OK) {
        return IGI_ERR_ORDER;
    }
    /* D: e_po, e_hsf, c_sp; A: e_po, e_hsf; B, C: their one state (the
     * filter's n says which, as igi_model_scales set it: 20, 17, 16) */
    if (f->n > (size_t)IGI_ST_D_ABY) {
        n_dhb = (size_t)BARO_MAX_DHB;
    } else if (f->n > (size_t)IGI_ST_ALT1) {
        n_dhb = (size_t)2u;
    } else if (f->n > (size_t)IGI_ST_ALT0) {
        n_dhb = (size_t)1u;
    } else {
        n_dhb = (size_t)0u;
    }
    for (i = 0u; i < IGI_N_MAX; ++i) {
        h_s[i] = IGI_R(0.0);
    }
    h_s[IGI_ST_DH] = IGI_R(-1.0) / f->scale[IGI_ST_DH];
    for (i = 0u; i < n_dhb; ++i) {
        const size_t k = IGI_N_COMMON + i;
        h_s[k] = alt.dhb[i] / f->scale[k];
    }
    zh = IGI_R(0.0);
    for (i = 0u; i < (1u + n_dhb); ++i) {
        zh += h_s[baro_nz[i]] * f->x[baro_nz[i]];
    }
    *z_hat = zh;
    *n_nz = 1u + n_dhb;
    return IGI_OK;
}

igi_status igi_filter_baro_altitude(igi_filter *f, int64_t t_us, igi_real z_ft,
                                    igi_meas_result *out)
{
    igi_real *h_s;
    igi_real z_hat = IGI_R(0.0);
    size_t n_nz = 0u;
    igi_status st;

    if ((f == NULL) || (out == NULL)) {
        return IGI_ERR_NULL;
    }
    st = igi__meas_ready(f);
    if (st == IGI_OK) {
        st = igi__meas_time_check(f, t_us);
    }
    if (st != IGI_OK) {
        return st;
    }
    if (!IGI_ISFINITE(z_ft)) {
        return IGI_ERR_NONFINITE;
    }
    h_s = &f->scratch->u.ud.w[IGI_MEAS_W_H];
    st = baro_gradient(f, h_s, &z_hat, &n_nz);
    if (st != IGI_OK) {
        return st;
    }
    return igi__meas_process(f, h_s, baro_nz, n_nz, z_hat, z_ft, f->cfg.sigma_baro_ft,
                             IGI_FILTER_MAX_ABS_BARO_RESID_FT, out);
}

igi_status igi_filter_predict_baro(const igi_filter *f,
                                   igi_real h_report[IGI_FILTER_MAX_STATES],
                                   igi_real *z_hat_ft)
{
    igi_real h_s[IGI_FILTER_MAX_STATES];
    igi_real z_hat = IGI_R(0.0);
    size_t n_nz = 0u;
    igi_status st;

    if ((f == NULL) || (h_report == NULL) || (z_hat_ft == NULL)) {
        return IGI_ERR_NULL;
    }
    st = igi__meas_ready(f);
    if (st != IGI_OK) {
        return st;
    }
    /* on the stack: a prediction touches no shared storage */
    st = baro_gradient(f, h_s, &z_hat, &n_nz);
    if (st != IGI_OK) {
        return st;
    }
    return igi__predict_out(f, h_s, z_hat, h_report, z_hat_ft);
}
