/*
 * filter_readout.c -- what the filter reports: the estimate and corrected
 * navigation solution, the covariance in report units, the raw internal
 * state, and the per-design state count and names.
 */
#include "igi_internal.h"
#include "ud_internal.h"

igi_status igi_filter_design_states(igi_design design, size_t *n_states)
{
    igi_real scale[IGI_FILTER_MAX_STATES];
    size_t n = 0u;
    igi_status st;

    if (n_states == NULL) {
        return IGI_ERR_NULL;
    }
    st = igi_model_scales(design, &n, scale);
    if (st == IGI_OK) {
        *n_states = n;
    }
    return st;
}

igi_status igi_filter_state_name(igi_design design, size_t idx, const char **name)
{
    static const char *const common_names[IGI_FILTER_COMMON_STATES] = {
        "dlon", "dlat", "dh", "dve", "dvn", "dvz", "eps_e", "eps_n", "eps_z",
        "dtu", "dtru", "dxf", "dyf", "dzf", "daz"
    };
    igi_real scale[IGI_MAX_ALT_STATES];
    const char *alt_names[IGI_MAX_ALT_STATES];
    size_t n_alt = 0u;
    igi_status st;

    if (name == NULL) {
        return IGI_ERR_NULL;
    }
    st = igi_model_alt_info(design, &n_alt, scale, alt_names);
    if (st != IGI_OK) {
        return st;
    }
    if (idx >= (IGI_N_COMMON + n_alt)) {
        return IGI_ERR_RANGE;
    }
    *name = (idx < IGI_N_COMMON) ? common_names[idx] : alt_names[idx - IGI_N_COMMON];
    return IGI_OK;
}
igi_status igi_filter_get_estimate(const igi_filter *f, igi_filter_estimate *est)
{
    igi_filter_estimate e;
    igi_real var[IGI_FILTER_MAX_STATES];
    igi_alt_terms alt;
    const igi_real *v;
    size_t i;
    size_t k;
    igi_status st;

    if ((f == NULL) || (est == NULL)) {
        return IGI_ERR_NULL;
    }
    st = igi__filter_valid(f);
    if (st != IGI_OK) {
        return st;
    }
    st = igi_ud_variances(f->n, f->ud, var);   /* P_ii, internal units */
    if (st != IGI_OK) {
        return st;
    }
    e.design = f->cfg.design;
    e.n_states = f->n;
    e.t_us = f->nav_x.t_us;
    for (i = 0u; i < IGI_N_MAX; ++i) {
        e.x[i] = IGI_R(0.0);
        e.sigma[i] = IGI_R(0.0);
    }
    for (i = 0u; i < f->n; ++i) {
        e.x[i] = f->x[i] / f->scale[i];
        e.sigma[i] = IGI_SQRT(var[i]) / f->scale[i];
    }
    e.ins = f->nav_x;
    e.corrected = f->nav_x;
    e.corrected.lat_rad = f->nav_x.lat_rad - e.x[IGI_ST_DLAT];
    e.corrected.lon_rad = f->nav_x.lon_rad - e.x[IGI_ST_DLON];
    e.corrected.alt_ft = f->nav_x.alt_ft - e.x[IGI_ST_DH];
    for (k = 0u; k < 3u; ++k) {   /* IGI_ST_DVE + k: contiguous (igi_internal.h) */
        e.corrected.v_enu_fps[k] = f->nav_x.v_enu_fps[k] - e.x[(size_t)IGI_ST_DVE + k];
    }
    v = f->nav_x.v_enu_fps;
    /* cannot fail: the design was validated by init */
    st = igi_model_alt_terms(&f->cfg, f->nav_x.alt_ft,
                             IGI_SQRT((v[0] * v[0]) + (v[1] * v[1]) + (v[2] * v[2])), &alt);
    if (st != IGI_OK) {
        return IGI_ERR_ORDER;   /* unreachable unless the struct was overwritten */
    }
    e.baro_error_ft = IGI_R(0.0);
    for (k = 0u; k < alt.n_alt; ++k) {
        e.baro_error_ft += alt.dhb[k] * e.x[IGI_N_COMMON + k];
    }
    e.n_cycles = f->n_cycles;
    e.n_accepted = f->n_accepted;
    e.n_rejected = f->n_rejected;
    /* Every output finite, every variance P_ii / scale_i^2 a normal number
     * in the report's units: the test igi_filter_get_covariance makes
     * (igi_ud_to_cov_scaled), so the two readouts agree.  The updates
     * commit no state that fails it; a struct overwritten since is
     * refused. */
    {
        igi_real bad = e.baro_error_ft - e.baro_error_ft;
        uint32_t ok = 1u;
        bad += e.corrected.lat_rad - e.corrected.lat_rad;
        bad += e.corrected.lon_rad - e.corrected.lon_rad;
        bad += e.corrected.alt_ft - e.corrected.alt_ft;
        for (k = 0u; k < 3u; ++k) {
            bad += e.corrected.v_enu_fps[k] - e.corrected.v_enu_fps[k];
        }
        for (i = 0u; i < f->n; ++i) {
            bad += e.x[i] - e.x[i];
            const igi_real v_rep = var[i] / (f->scale[i] * f->scale[i]);
            ok &= ((v_rep >= IGI_REAL_MIN) && (v_rep <= IGI_REAL_MAX)) ? 1u : 0u;
        }
        if (!(bad == IGI_R(0.0)) || (ok == 0u)) {
            return IGI_ERR_NUMERIC;
        }
    }
    *est = e;
    return IGI_OK;
}

igi_status igi_filter_get_covariance(const igi_filter *f, igi_real *p, size_t ld)
{
    igi_status st;

    if ((f == NULL) || (p == NULL)) {
        return IGI_ERR_NULL;
    }
    st = igi__filter_valid(f);
    if (st != IGI_OK) {
        return st;
    }
    if (ld < f->n) {
        return IGI_ERR_DIMENSION;
    }
    /* report units, diagonal checked usable, before p is written */
    return igi_ud_to_cov_scaled(f->n, f->ud, f->scale, p, ld);
}

igi_status igi_filter_get_raw(const igi_filter *f, igi_filter_raw *raw)
{
    size_t i;
    igi_status st;

    if ((f == NULL) || (raw == NULL)) {
        return IGI_ERR_NULL;
    }
    st = igi__filter_valid(f);
    if (st != IGI_OK) {
        return st;
    }
    raw->n_states = f->n;
    for (i = 0u; i < IGI_N_MAX; ++i) {
        raw->scale[i] = f->scale[i];
        raw->x[i] = f->x[i];
        raw->q_last[i] = f->q_last[i];
    }
    for (i = 0u; i < IGI_UD_LEN(IGI_FILTER_MAX_STATES); ++i) {
        raw->ud[i] = f->ud[i];
    }
    return IGI_OK;
}

/* Phi(i, j) of the cycle's structured transition (igi_filter.phi_core,
 * phi_diag, phi_tu_tru), internal units. */
static igi_real phi_internal(const igi_filter *f, size_t i, size_t j)
{
    igi_real v = IGI_R(0.0);
    if (i < IGI_PHI_ROW_DAZ) {
        v = f->phi_core[i][j];
    } else if (i == (size_t)IGI_ST_DAZ) {
        v = f->phi_core[IGI_PHI_ROW_DAZ][j];
    } else if (i == j) {
        v = f->phi_diag[i];
    } else if ((i == (size_t)IGI_ST_TU) && (j == (size_t)IGI_ST_TRU)) {
        v = f->phi_tu_tru;
    } else {
        v = IGI_R(0.0);
    }
    return v;
}

igi_status igi_filter_get_transition(const igi_filter *f, igi_real *phi, size_t ld)
{
    igi_real bad = IGI_R(0.0);
    size_t i;
    size_t j;
    igi_status st;

    if ((f == NULL) || (phi == NULL)) {
        return IGI_ERR_NULL;
    }
    st = igi__filter_valid(f);
    if (st != IGI_OK) {
        return st;
    }
    if (ld < f->n) {
        return IGI_ERR_DIMENSION;
    }
    /* report units: x_report = x_internal / scale, so
     * Phi_report(i, j) = Phi(i, j) scale_j / scale_i; every entry finite
     * before phi is written */
    for (i = 0u; i < f->n; ++i) {
        for (j = 0u; j < f->n; ++j) {
            const igi_real v = (phi_internal(f, i, j) * f->scale[j]) / f->scale[i];
            bad += v - v;
        }
    }
    if (!(bad == IGI_R(0.0))) {
        return IGI_ERR_NUMERIC;
    }
    for (i = 0u; i < f->n; ++i) {
        for (j = 0u; j < f->n; ++j) {
            phi[(i * ld) + j] = (phi_internal(f, i, j) * f->scale[j]) / f->scale[i];
        }
    }
    return IGI_OK;
}

igi_status igi_filter_get_process_noise(const igi_filter *f, igi_real q[IGI_FILTER_MAX_STATES])
{
    igi_real out[IGI_FILTER_MAX_STATES];
    igi_real bad = IGI_R(0.0);
    size_t i;
    igi_status st;

    if ((f == NULL) || (q == NULL)) {
        return IGI_ERR_NULL;
    }
    st = igi__filter_valid(f);
    if (st != IGI_OK) {
        return st;
    }
    /* report units: Q_report(i) = Q(i) / scale_i^2; 0 past the design */
    for (i = 0u; i < IGI_N_MAX; ++i) {
        out[i] = IGI_R(0.0);
    }
    for (i = 0u; i < f->n; ++i) {
        out[i] = (f->q_last[i] / f->scale[i]) / f->scale[i];
        bad += out[i] - out[i];
    }
    if (!(bad == IGI_R(0.0))) {
        return IGI_ERR_NUMERIC;
    }
    for (i = 0u; i < IGI_N_MAX; ++i) {
        q[i] = out[i];
    }
    return IGI_OK;
}
