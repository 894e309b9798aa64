/*
 * filter.c -- the navigation filter's public API (igi/filter.h): default
 * configuration, initialization, accumulation of the transition matrix
 * between updates, Thornton time update, Bierman scalar measurement updates
 * with the innovation gate, and the estimate readout.  The model itself is
 * in filter_model.c, alt_*.c and gps_meas.c.
 *
 * Every entry point checks all of its inputs before it writes anything; the
 * U-D kernels stage their results, so a kernel failure also leaves the
 * filter as it was.
 */
#include <string.h>

#include "igi_internal.h"
#include "ud_internal.h"

#define DEG_PER_HR    IGI_R(4.8481368110953599e-6)    /* 1 deg/hr in rad/s */
#define FT_PER_NMI    IGI_R(6076.115)

static const char *const common_names[IGI_FILTER_COMMON_STATES] = {
    "dlon", "dlat", "dh", "dve", "dvn", "dvz", "eps_e", "eps_n", "eps_z",
    "dtu", "dtru", "dxf", "dyf", "dzf", "daz"
};

static int design_known(igi_design d)
{
    return d == IGI_DESIGN_A || d == IGI_DESIGN_B || d == IGI_DESIGN_C;
}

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
    if (idx >= IGI_FILTER_COMMON_STATES + n_alt) {
        return IGI_ERR_RANGE;
    }
    *name = (idx < IGI_FILTER_COMMON_STATES) ? common_names[idx]
                                             : alt_names[idx - IGI_FILTER_COMMON_STATES];
    return IGI_OK;
}

igi_status igi_filter_default_config(igi_design design, igi_filter_config *cfg)
{
    igi_filter_config c;
    size_t i;

    if (cfg == NULL) {
        return IGI_ERR_NULL;
    }
    if (!design_known(design)) {
        return IGI_ERR_DESIGN;
    }
    c.design = design;
    c.linearization = IGI_LIN_BEST_ESTIMATE;
    c.legacy_radius = IGI_LEGACY_R_PRIME_VERTICAL_PLUS_H; /* Section 4.1 [inferred] */
    c.prr_position_terms = 1;
    for (i = 0u; i < IGI_FILTER_MAX_STATES; ++i) {
        c.sigma0[i] = IGI_R(1.0);
    }
    /* Table 3-1 */
    c.sigma0[IGI_ST_DLON] = IGI_R(3.94e-4);     /* Table 3-1: 8000 ft of longitude   */
    c.sigma0[IGI_ST_DLAT] = IGI_R(2.905e-4);    /* Table 3-1: 6076 ft of latitude    */
    c.sigma0[IGI_ST_DH] = IGI_R(1500.0);        /* Table 3-1                         */
    c.sigma0[IGI_ST_DVE] = IGI_R(5.0);          /* Table 3-1                         */
    c.sigma0[IGI_ST_DVN] = IGI_R(5.0);          /* Table 3-1                         */
    c.sigma0[IGI_ST_DVZ] = IGI_R(1.0);          /* Table 3-1                         */
    c.sigma0[IGI_ST_EPS_E] = IGI_R(2.91e-4);    /* Table 3-1: 1 arc min              */
    c.sigma0[IGI_ST_EPS_N] = IGI_R(2.91e-4);    /* Table 3-1: 1 arc min              */
    c.sigma0[IGI_ST_EPS_Z] = IGI_R(5.0e-4);     /* Table 3-1                         */
    c.sigma0[IGI_ST_TU] = IGI_R(1000.0);        /* Table 3-1                         */
    c.sigma0[IGI_ST_TRU] = IGI_R(10.0);         /* Table 3-1, Eq. 3-3 steady state   */
    c.sigma0[IGI_ST_DXF] = IGI_R(1.4554e-8);    /* Table 3-1: 0.003 deg/hr           */
    c.sigma0[IGI_ST_DYF] = IGI_R(1.4554e-8);    /* Table 3-1: 0.003 deg/hr           */
    c.sigma0[IGI_ST_DZF] = IGI_R(2.42e-8);      /* Table 3-1: 0.005 deg/hr           */
    c.sigma0[IGI_ST_DAZ] = IGI_R(9.1793e-3);    /* Table 3-1: 285 ug                 */
    /* Section 2.2, Table 2-3 */
    c.k1_ps = IGI_R(3.0e-2);                    /* Table 2-3, Eq. 2-2                */
    c.k2_ps2 = IGI_R(3.0e-4);                   /* Table 2-3, Eq. 2-3                */
    c.k3_ps3 = IGI_R(1.0e-6);                   /* Table 2-3, Eq. 3-6                */
    c.earth_radius_ft = IGI_WGS84_A_FT;         /* Table 2-3 R [choice: WGS-84 a]    */
    c.earth_rate_rps = IGI_R(7.2921151467e-5);  /* Table 2-3 Omega (WGS-84)          */
    c.g_fps2 = IGI_R(32.174);                   /* Table 2-3 g (F63)                 */
    /* Section 3.5 */
    c.sigma_pr_ft = IGI_R(20.0);                /* Section 3.5: pseudo-range noise   */
    c.sigma_prr_fps = IGI_R(0.45);              /* Section 3.5: range-rate noise     */
    c.gate_sigma = IGI_R(0.0);                  /* off: the report had no gate       */
    /* Section 3.1 */
    c.sigma_max_rad = IGI_R(8.73e-4);           /* Eq. 3-1: sigma_max, 3 arc min     */
    c.vel_floor_fps = IGI_R(5.0e-5);            /* Eq. 3-1: second term              */
    c.vel_floor_period_s = IGI_R(0.2);          /* Eq. 3-1: ... per 0.2 s            */
    c.sigma_asd_rps_per_fps2 = IGI_R(0.3) * DEG_PER_HR / IGI_G_UNIT_FPS2; /* Eq. 3-2: 0.3 deg/hr/g */
    c.n_abz_fps2sq_ps = (IGI_R(10.0e-6) * IGI_G_UNIT_FPS2) * (IGI_R(10.0e-6) * IGI_G_UNIT_FPS2)
                        / IGI_R(3600.0);        /* Eq. 3-7: (10 ug)^2/hr             */
    c.n_tu_ft2ps = IGI_R(1.0);                  /* Fig. 3-1: clock phase, 1 ft^2/s   */
    c.sigma_tru_fps = IGI_R(10.0);              /* Eq. 3-3: clock frequency sigma    */
    c.beta_tru_ps = IGI_R(1.0) / IGI_R(7200.0); /* Eq. 3-3: 2-hr correlation time    */
    c.n_gyro_r2ps3[0] = (IGI_R(0.003) * DEG_PER_HR) * (IGI_R(0.003) * DEG_PER_HR)
                        / IGI_R(3600.0);        /* Section 3.1: (0.003 deg/hr)^2/hr  */
    c.n_gyro_r2ps3[1] = c.n_gyro_r2ps3[0];      /* Section 3.1: y as x               */
    c.n_gyro_r2ps3[2] = (IGI_R(0.005) * DEG_PER_HR) * (IGI_R(0.005) * DEG_PER_HR)
                        / IGI_R(3600.0);        /* Section 3.1: (0.005 deg/hr)^2/hr  */
    /* Sections 3.2-3.4 */
    c.d_alt_ft = IGI_R(250.0) * FT_PER_NMI;     /* Eq. 3-10: 250 n.mi.               */
    c.sigma_alt_ft = IGI_R(500.0);              /* Eq. 3-11: e_po sigma              */
    c.sigma_hsf = IGI_R(0.03);                  /* Eq. 3-13: e_hsf sigma             */
    c.beta_hsf_ps = IGI_R(1.0) / IGI_R(7200.0); /* Eq. 3-12: 2-hr correlation time   */
    c.min_alt_c_ft = IGI_R(1000.0);             /* Eq. 3-27 floor on |h| [choice]    */
    c.max_dt_s = IGI_R(1.0);                    /* [choice]: the host's step is 0.1 s */
    c.max_cycle_s = IGI_R(60.0);                /* [choice]: the stream's cycle is 5 s */

    switch (design) {
    case IGI_DESIGN_A: (void)igi_alt_a_defaults(&c); break;
    case IGI_DESIGN_B: (void)igi_alt_b_defaults(&c); break;
    case IGI_DESIGN_C: (void)igi_alt_c_defaults(&c); break;
    }
    *cfg = c;
    return IGI_OK;
}

/* ---- validation --------------------------------------------------------- */

static int all_finite(const igi_real *v, size_t n)
{
    size_t i;
    for (i = 0u; i < n; ++i) {
        if (!IGI_ISFINITE(v[i])) {
            return 0;
        }
    }
    return 1;
}

/* |v[k]| <= lim for k < 3 (v finite). */
static int within3(const igi_real v[3], igi_real lim)
{
    return IGI_FABS(v[0]) <= lim && IGI_FABS(v[1]) <= lim && IGI_FABS(v[2]) <= lim;
}

static igi_status check_position(igi_real lat, igi_real lon, igi_real alt, igi_real wander,
                                 const igi_real v_enu_fps[3])
{
    if (IGI_FABS(lat) > IGI_FILTER_MAX_ABS_LAT_RAD
        || IGI_FABS(lon) > IGI_FILTER_MAX_ABS_ANGLE_RAD
        || IGI_FABS(wander) > IGI_FILTER_MAX_ABS_ANGLE_RAD
        || alt < IGI_FILTER_MIN_ALT_FT || alt > IGI_FILTER_MAX_ALT_FT
        || !within3(v_enu_fps, IGI_FILTER_MAX_ABS_VEL_FPS)) {
        return IGI_ERR_RANGE;
    }
    return IGI_OK;
}

static igi_status check_nav(const igi_nav_state *nav)
{
    const igi_real v[] = {
        nav->t_s, nav->lat_rad, nav->lon_rad, nav->alt_ft,
        nav->v_enu_fps[0], nav->v_enu_fps[1], nav->v_enu_fps[2], nav->wander_rad
    };
    if (!all_finite(v, sizeof v / sizeof v[0])) {
        return IGI_ERR_NONFINITE;
    }
    return check_position(nav->lat_rad, nav->lon_rad, nav->alt_ft, nav->wander_rad,
                          nav->v_enu_fps);
}

/* A variance the kernels will divide by or square: finite and at least the
 * smallest normal number (so 1/v and v*v neither overflow nor lose all
 * precision). */
static int variance_usable(igi_real v)
{
    return IGI_ISFINITE(v) && v >= IGI_REAL_MIN;
}

static igi_status check_config(const igi_filter_config *c, size_t *n_out)
{
    igi_real scale[IGI_FILTER_MAX_STATES];
    size_t n = 0u, i;
    igi_status st;
    /* must be > 0 */
    const igi_real pos[] = {
        c->earth_radius_ft, c->g_fps2, c->sigma_pr_ft, c->sigma_prr_fps,
        c->vel_floor_period_s, c->d_alt_ft, c->min_alt_c_ft, c->max_dt_s,
        c->max_cycle_s
    };
    /* must be >= 0 */
    const igi_real nonneg[] = {
        c->k1_ps, c->k2_ps2, c->k3_ps3, c->earth_rate_rps, c->gate_sigma,
        c->sigma_max_rad, c->vel_floor_fps, c->sigma_asd_rps_per_fps2,
        c->n_abz_fps2sq_ps, c->n_tu_ft2ps, c->sigma_tru_fps, c->beta_tru_ps,
        c->n_gyro_r2ps3[0], c->n_gyro_r2ps3[1], c->n_gyro_r2ps3[2],
        c->sigma_alt_ft, c->sigma_hsf, c->beta_hsf_ps
    };
    const size_t n_pos = sizeof pos / sizeof pos[0];
    const size_t n_nonneg = sizeof nonneg / sizeof nonneg[0];

    st = igi_model_scales(c->design, &n, scale);
    if (st != IGI_OK) {
        return st;
    }
    if (!all_finite(c->sigma0, n) || !all_finite(pos, n_pos)
        || !all_finite(nonneg, n_nonneg)) {
        return IGI_ERR_NONFINITE;
    }
    for (i = 0u; i < n; ++i) {
        if (!(c->sigma0[i] > IGI_R(0.0))) {
            return IGI_ERR_NOT_POSITIVE;
        }
    }
    for (i = 0u; i < n_pos; ++i) {
        if (!(pos[i] > IGI_R(0.0))) {
            return IGI_ERR_NOT_POSITIVE;
        }
    }
    for (i = 0u; i < n_nonneg; ++i) {
        if (nonneg[i] < IGI_R(0.0)) {
            return IGI_ERR_RANGE;
        }
    }
    if ((c->linearization != IGI_LIN_LEGACY && c->linearization != IGI_LIN_BEST_ESTIMATE)
        || (c->legacy_radius != IGI_LEGACY_R_PRIME_VERTICAL_PLUS_H
            && c->legacy_radius != IGI_LEGACY_R_FIXED)
        || (c->prr_position_terms != 0 && c->prr_position_terms != 1)) {
        return IGI_ERR_RANGE;
    }
    if (c->max_dt_s > IGI_FILTER_MAX_DT_CEIL_S || c->max_dt_s > c->max_cycle_s
        || c->max_cycle_s > IGI_FILTER_MAX_CYCLE_CEIL_S) {
        return IGI_ERR_RANGE;
    }
    /* the variances init and the measurement updates derive (D0, r) */
    for (i = 0u; i < n; ++i) {
        const igi_real s_int = c->sigma0[i] * scale[i];
        if (!variance_usable(s_int * s_int)) {
            return IGI_ERR_RANGE;
        }
    }
    if (!variance_usable(c->sigma_pr_ft * c->sigma_pr_ft)
        || !variance_usable(c->sigma_prr_fps * c->sigma_prr_fps)) {
        return IGI_ERR_RANGE;
    }
    *n_out = n;
    return IGI_OK;
}

/* The filter was set up by init: magic, a state count the storage holds and
 * a scratch pointer (else IGI_ERR_ORDER: never initialized, or overwritten). */
static igi_status filter_valid(const igi_filter *f)
{
    if (f->magic != IGI_FILTER_MAGIC || f->n < IGI_FILTER_COMMON_STATES
        || f->n > IGI_FILTER_MAX_STATES || f->scratch == NULL) {
        return IGI_ERR_ORDER;
    }
    return IGI_OK;
}

static void phi_identity(igi_filter *f)
{
    size_t i, j;
    for (i = 0u; i < IGI_NS; ++i) {
        for (j = 0u; j < IGI_NS; ++j) {
            f->phi[i][j] = IGI_R(0.0);
        }
    }
    for (i = 0u; i < IGI_NS; ++i) {
        f->phi[i][i] = IGI_R(1.0);
    }
}

static void cycle_reset(igi_filter *f)
{
    phi_identity(f);
    f->cyc_dt_s = IGI_R(0.0);
    f->cyc_dv_e_fps = IGI_R(0.0);
    f->cyc_dv_n_fps = IGI_R(0.0);
    f->cyc_h0_ft = f->nav.alt_ft;
    f->n_pending = 0u;
}

/* ---- init ----------------------------------------------------------------- */

igi_status igi_filter_init(igi_filter *f, const igi_filter_config *cfg,
                           const igi_nav_state *nav0, igi_filter_scratch *scratch)
{
    size_t n = 0u, i;
    igi_status st;

    if (f == NULL || cfg == NULL || nav0 == NULL || scratch == NULL) {
        return IGI_ERR_NULL;
    }
    st = check_config(cfg, &n);
    if (st == IGI_OK) {
        st = check_nav(nav0);
    }
    if (st != IGI_OK) {
        return st;
    }
    f->cfg = *cfg;
    f->scratch = scratch;
    (void)igi_model_scales(cfg->design, &f->n, f->scale);
    for (i = 0u; i < IGI_FILTER_MAX_STATES; ++i) {
        f->x[i] = IGI_R(0.0);
        f->q_last[i] = IGI_R(0.0);
    }
    for (i = 0u; i < IGI_UD_LEN(IGI_FILTER_MAX_STATES); ++i) {
        f->ud[i] = IGI_R(0.0);
    }
    for (i = 0u; i < n; ++i) {
        igi_real s = cfg->sigma0[i] * f->scale[i];
        f->ud[IGI_UD_IDX(i, i)] = s * s;   /* U = I, D = diag(sigma0^2) */
    }
    f->nav = *nav0;
    f->nav_x = *nav0;
    cycle_reset(f);
    f->n_cycles = 0u;
    f->n_accepted = 0u;
    f->n_rejected = 0u;
    f->magic = IGI_FILTER_MAGIC;
    return IGI_OK;
}

/* ---- accumulation ------------------------------------------------------- */

/* Per row of the n x n matrix m, the span [lo, hi) of its nonzero columns
 * (lo = hi = 0 for a zero row): scanned from both ends, so a dense row costs
 * a few comparisons. */
static void row_span(size_t n, igi_real m[IGI_NS][IGI_NS],
                     unsigned char lo[IGI_NS], unsigned char hi[IGI_NS])
{
    size_t i, l, h;
    for (i = 0u; i < n; ++i) {
        l = 0u;
        while (l < n && m[i][l] == IGI_R(0.0)) {
            ++l;
        }
        h = n;
        while (h > l && m[i][h - 1u] == IGI_R(0.0)) {
            --h;
        }
        lo[i] = (unsigned char)((l < h) ? l : 0u);
        hi[i] = (unsigned char)((l < h) ? h : 0u);
    }
}

/* s[j] += a p[j], lo <= j < hi, two elements at a time (independent). */
static void axpy_span(igi_real *restrict s, const igi_real *restrict p, igi_real a,
                      size_t lo, size_t hi)
{
    size_t j;
    for (j = lo; j + 2u <= hi; j += 2u) {
        s[j] += a * p[j];
        s[j + 1u] += a * p[j + 1u];
    }
    if (j < hi) {
        s[j] += a * p[j];
    }
}

/*
 * Phi <- (I + A) Phi with A = F dt + (F dt)^2 / 2 for the step's F (in
 * sc->u.acc.f_dt, row i written on [f_lo[i], f_hi[i]) only, replaced by
 * F dt).  F has about 60 nonzeros of 289, A about 120 and Phi about 150:
 * (F dt)^2 runs over the nonzero entries of F (a list per row), A Phi over
 * the nonzero span of each row of A and of Phi.  Each term left out is a
 * zero entry times a finite value, and every sum keeps the order of the
 * dense loops (k increasing), so the results are those of the dense
 * products.  Nothing outside the spans is read: the scratch is shared and
 * holds garbage there.  Once A is formed, f_dt is free and receives the
 * new rows of Phi.  The input limits (IGI_FILTER_MAX_ABS_VEL_FPS, ..._FSP,
 * max_dt_s, max_cycle_s) bound every entry of F and Phi, so none overflows.
 */
static void phi_accumulate(igi_filter *f, igi_real dt,
                           const unsigned char f_lo[IGI_NS], const unsigned char f_hi[IGI_NS])
{
    igi_real (*const fd)[IGI_NS] = f->scratch->u.acc.f_dt;
    igi_real (*const a)[IGI_NS] = f->scratch->u.acc.a;
    igi_real (*const m)[IGI_NS] = f->scratch->u.acc.f_dt;  /* after A is formed */
    unsigned char len[IGI_NS], col[IGI_NS][IGI_NS];  /* nonzeros of F dt    */
    unsigned char a_lo[IGI_NS], a_hi[IGI_NS];        /* row spans of A      */
    unsigned char lo[IGI_NS], hi[IGI_NS];            /* row spans of Phi    */
    const size_t n = f->n;
    size_t i, j, k, s, t;

    for (i = 0u; i < n; ++i) {
        unsigned char c = 0u;
        for (j = f_lo[i]; j < f_hi[i]; ++j) {
            if (fd[i][j] != IGI_R(0.0)) {
                fd[i][j] *= dt;
                col[i][c] = (unsigned char)j;
                ++c;
            }
        }
        len[i] = c;
    }
    /* row i of A is zero outside the union of row i's span of F and the
     * spans of the rows k of F that F_ik couples in */
    for (i = 0u; i < n; ++i) {
        unsigned char l = f_lo[i], h = f_hi[i];
        if (len[i] == 0u) {
            l = 0u;
            h = 0u;
        }
        for (s = 0u; s < len[i]; ++s) {
            const size_t kk = col[i][s];
            if (len[kk] != 0u) {
                l = (f_lo[kk] < l) ? f_lo[kk] : l;
                h = (f_hi[kk] > h) ? f_hi[kk] : h;
            }
        }
        a_lo[i] = l;
        a_hi[i] = h;
        for (j = l; j < h; ++j) {
            a[i][j] = IGI_R(0.0);
        }
        for (s = 0u; s < len[i]; ++s) {                /* A = F dt + ...      */
            a[i][col[i][s]] = fd[i][col[i][s]];
        }
    }
    for (i = 0u; i < n; ++i) {
        igi_real *a_i = a[i];
        for (s = 0u; s < len[i]; ++s) {
            const igi_real fik = IGI_R(0.5) * fd[i][col[i][s]];
            const igi_real *f_k = fd[col[i][s]];
            const unsigned char *col_k = col[col[i][s]];
            const size_t len_k = len[col[i][s]];
            if (fik != IGI_R(0.0)) {
                for (t = 0u; t < len_k; ++t) {
                    a_i[col_k[t]] += fik * f_k[col_k[t]];
                }
            }
        }
    }
    row_span(n, f->phi, lo, hi);
    memcpy(m, f->phi, sizeof f->phi);                  /* Phi + A Phi          */
    for (i = 0u; i < n; ++i) {
        for (k = a_lo[i]; k < a_hi[i]; ++k) {
            const igi_real aik = a[i][k];
            if (aik != IGI_R(0.0)) {
                axpy_span(m[i], f->phi[k], aik, lo[k], hi[k]);
            }
        }
    }
    memcpy(f->phi, m, sizeof f->phi);
}

igi_status igi_filter_ins_sample(igi_filter *f, const igi_ins_sample *s)
{
    unsigned char f_lo[IGI_NS], f_hi[IGI_NS];
    igi_real fsp[3], dt;
    size_t n, k;
    igi_status st;

    if (f == NULL || s == NULL) {
        return IGI_ERR_NULL;
    }
    st = filter_valid(f);
    if (st != IGI_OK) {
        return st;
    }
    {
        const igi_real vals[] = {
            s->t_s, s->dt_s, s->lat_rad, s->lon_rad, s->alt_ft,
            s->v_enu_fps[0], s->v_enu_fps[1], s->v_enu_fps[2],
            s->dv_enu_fps[0], s->dv_enu_fps[1], s->dv_enu_fps[2], s->wander_rad
        };
        if (!all_finite(vals, sizeof vals / sizeof vals[0])) {
            return IGI_ERR_NONFINITE;
        }
    }
    if (!(s->dt_s > IGI_R(0.0))) {
        return IGI_ERR_NOT_POSITIVE;
    }
    if (s->dt_s > f->cfg.max_dt_s || f->cyc_dt_s + s->dt_s > f->cfg.max_cycle_s) {
        return IGI_ERR_RANGE;
    }
    st = check_position(s->lat_rad, s->lon_rad, s->alt_ft, s->wander_rad, s->v_enu_fps);
    if (st != IGI_OK) {
        return st;
    }
    if (!(s->t_s > f->nav.t_s)) {
        return IGI_ERR_ORDER;
    }

    dt = s->dt_s;
    n = f->n;
    for (k = 0u; k < 3u; ++k) {
        fsp[k] = s->dv_enu_fps[k] / dt;    /* mean specific force of the step */
    }
    if (!all_finite(fsp, 3u) || !within3(fsp, IGI_FILTER_MAX_ABS_FSP_FPS2)) {
        return IGI_ERR_RANGE;
    }
    st = igi_model_build_f(&f->cfg, n, f->scale, s->lat_rad, s->alt_ft,
                           s->v_enu_fps, fsp, s->wander_rad,
                           f->scratch->u.acc.f_dt, f_lo, f_hi);
    if (st != IGI_OK) {
        return st;
    }
    /* A = F dt + (F dt)^2 / 2; Phi <- Phi + A Phi */
    phi_accumulate(f, dt, f_lo, f_hi);

    f->cyc_dt_s += dt;
    f->cyc_dv_e_fps += s->dv_enu_fps[0];
    f->cyc_dv_n_fps += s->dv_enu_fps[1];
    f->n_pending += 1u;
    f->nav.t_s = s->t_s;
    f->nav.lat_rad = s->lat_rad;
    f->nav.lon_rad = s->lon_rad;
    f->nav.alt_ft = s->alt_ft;
    for (k = 0u; k < 3u; ++k) {
        f->nav.v_enu_fps[k] = s->v_enu_fps[k];
    }
    f->nav.wander_rad = s->wander_rad;
    return IGI_OK;
}

/* ---- time update ---------------------------------------------------------- */

igi_status igi_filter_time_update(igi_filter *f)
{
    igi_real q_s[IGI_FILTER_MAX_STATES], qsel[IGI_FILTER_MAX_STATES];
    igi_real x_new[IGI_FILTER_MAX_STATES];
    size_t sel[IGI_FILTER_MAX_STATES];
    unsigned char lo[IGI_NS], hi[IGI_NS];
    igi_cycle c;
    const igi_real *v;
    size_t n, i, j, p;
    igi_status st;

    if (f == NULL) {
        return IGI_ERR_NULL;
    }
    st = filter_valid(f);
    if (st != IGI_OK) {
        return st;
    }
    if (f->n_pending == 0u) {
        return IGI_ERR_ORDER;
    }
    n = f->n;
    v = f->nav.v_enu_fps;
    c.dt_s = f->cyc_dt_s;
    c.speed_fps = IGI_SQRT(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    c.dvh_fps = IGI_SQRT(f->cyc_dv_e_fps * f->cyc_dv_e_fps
                         + f->cyc_dv_n_fps * f->cyc_dv_n_fps);
    c.alt_ft = f->nav.alt_ft;
    c.dalt_ft = f->nav.alt_ft - f->cyc_h0_ft;
    st = igi_model_q(&f->cfg, n, f->scale, &c, q_s);
    if (st != IGI_OK) {
        return st;
    }
    /* a NaN would fail the q > 0 test below and silently drop the noise */
    if (!all_finite(q_s, n)) {
        return IGI_ERR_NONFINITE;
    }

    /* x <- Phi x, over the nonzero span of each row of Phi (the terms left
     * out are zeros: the same sums as the dense loop) */
    row_span(n, f->phi, lo, hi);
    for (i = 0u; i < n; ++i) {
        igi_real acc = IGI_R(0.0);
        for (j = lo[i]; j < hi[i]; ++j) {
            acc += f->phi[i][j] * f->x[j];
        }
        x_new[i] = acc;
    }
    /* G selects the states with non-zero noise (positions have none) */
    p = 0u;
    for (i = 0u; i < n; ++i) {
        if (q_s[i] > IGI_R(0.0)) {
            sel[p] = i;
            qsel[p] = q_s[i];
            ++p;
        }
    }
    st = igi_ud_thornton_sel(n, f->ud, &f->phi[0][0], IGI_NS, p, sel, qsel,
                             &f->scratch->u.ud);
    if (st != IGI_OK) {
        return st;
    }
    for (i = 0u; i < IGI_FILTER_MAX_STATES; ++i) {
        f->x[i] = (i < n) ? x_new[i] : IGI_R(0.0);
        f->q_last[i] = q_s[i];
    }
    f->nav_x = f->nav;
    cycle_reset(f);
    f->n_cycles += 1u;
    return IGI_OK;
}

/* ---- measurement updates -------------------------------------------------- */

static igi_status meas_ready(const igi_filter *f)
{
    igi_status st = filter_valid(f);
    if (st == IGI_OK && f->n_pending != 0u) {
        st = IGI_ERR_ORDER;
    }
    return st;
}

/* Gate, then Bierman; out written only on success. */
static igi_status meas_process(igi_filter *f, const igi_real h_s[IGI_FILTER_MAX_STATES],
                               igi_real z_hat, igi_real z, igi_real sigma_meas,
                               igi_meas_result *out)
{
    igi_real dx[IGI_FILTER_MAX_STATES];
    igi_real r = sigma_meas * sigma_meas, s = IGI_R(0.0), nu, residual = z - z_hat;
    size_t i;
    igi_status st;

    if (!IGI_ISFINITE(residual) || !IGI_ISFINITE(z_hat)) {
        return IGI_ERR_NONFINITE;
    }
    /* The filter writes its factors only through the kernels: one
     * validation and one projection serve the gate and the update. */
    st = igi_ud_meas_prepare(f->n, f->ud, h_s, r, &f->scratch->u.ud, &s);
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
    st = igi_ud_meas_commit(f->n, f->ud, residual, r, &f->scratch->u.ud, dx);
    if (st != IGI_OK) {
        return st;
    }
    for (i = 0u; i < f->n; ++i) {
        f->x[i] += dx[i];
    }
    f->n_accepted += 1u;
    out->predicted = z_hat;
    out->residual = residual;
    out->innov_var = s;
    out->norm_innov = nu;
    out->accepted = 1;
    return IGI_OK;
}

igi_status igi_filter_pseudorange(igi_filter *f, const igi_real sat_ecef_ft[3],
                                  igi_real z_ft, igi_meas_result *out)
{
    igi_real h_s[IGI_FILTER_MAX_STATES], z_hat = IGI_R(0.0);
    igi_status st;

    if (f == NULL || sat_ecef_ft == NULL || out == NULL) {
        return IGI_ERR_NULL;
    }
    st = meas_ready(f);
    if (st != IGI_OK) {
        return st;
    }
    if (!all_finite(sat_ecef_ft, 3u) || !IGI_ISFINITE(z_ft)) {
        return IGI_ERR_NONFINITE;
    }
    st = igi_meas_pr(f, sat_ecef_ft, h_s, &z_hat);
    if (st != IGI_OK) {
        return st;
    }
    return meas_process(f, h_s, z_hat, z_ft, f->cfg.sigma_pr_ft, out);
}

igi_status igi_filter_range_rate(igi_filter *f, const igi_real sat_ecef_ft[3],
                                 const igi_real sat_vel_ecef_fps[3],
                                 igi_real z_fps, igi_meas_result *out)
{
    igi_real h_s[IGI_FILTER_MAX_STATES], z_hat = IGI_R(0.0);
    igi_status st;

    if (f == NULL || sat_ecef_ft == NULL || sat_vel_ecef_fps == NULL || out == NULL) {
        return IGI_ERR_NULL;
    }
    st = meas_ready(f);
    if (st != IGI_OK) {
        return st;
    }
    if (!all_finite(sat_ecef_ft, 3u) || !all_finite(sat_vel_ecef_fps, 3u)
        || !IGI_ISFINITE(z_fps)) {
        return IGI_ERR_NONFINITE;
    }
    st = igi_meas_prr(f, sat_ecef_ft, sat_vel_ecef_fps, h_s, &z_hat);
    if (st != IGI_OK) {
        return st;
    }
    return meas_process(f, h_s, z_hat, z_fps, f->cfg.sigma_prr_fps, out);
}

/* h in report units and z_hat, written only if all are finite (a diverged
 * state can make them NaN): IGI_ERR_NONFINITE, outputs untouched. */
static igi_status predict_out(const igi_filter *f, const igi_real h_s[IGI_FILTER_MAX_STATES],
                              igi_real z_hat, igi_real h_report[IGI_FILTER_MAX_STATES],
                              igi_real *z_hat_out)
{
    igi_real h[IGI_FILTER_MAX_STATES];
    size_t i;
    for (i = 0u; i < IGI_FILTER_MAX_STATES; ++i) {
        h[i] = (i < f->n) ? h_s[i] * f->scale[i] : IGI_R(0.0);
    }
    if (!all_finite(h, IGI_FILTER_MAX_STATES) || !IGI_ISFINITE(z_hat)) {
        return IGI_ERR_NONFINITE;
    }
    memcpy(h_report, h, sizeof h);
    *z_hat_out = z_hat;
    return IGI_OK;
}

igi_status igi_filter_predict_pr(const igi_filter *f, const igi_real sat_ecef_ft[3],
                                 igi_real h_report[IGI_FILTER_MAX_STATES],
                                 igi_real *z_hat_ft)
{
    igi_real h_s[IGI_FILTER_MAX_STATES], z_hat = IGI_R(0.0);
    igi_status st;

    if (f == NULL || sat_ecef_ft == NULL || h_report == NULL || z_hat_ft == NULL) {
        return IGI_ERR_NULL;
    }
    st = meas_ready(f);
    if (st != IGI_OK) {
        return st;
    }
    if (!all_finite(sat_ecef_ft, 3u)) {
        return IGI_ERR_NONFINITE;
    }
    st = igi_meas_pr(f, sat_ecef_ft, h_s, &z_hat);
    if (st != IGI_OK) {
        return st;
    }
    return predict_out(f, h_s, z_hat, h_report, z_hat_ft);
}

igi_status igi_filter_predict_prr(const igi_filter *f, const igi_real sat_ecef_ft[3],
                                  const igi_real sat_vel_ecef_fps[3],
                                  igi_real h_report[IGI_FILTER_MAX_STATES],
                                  igi_real *z_hat_fps)
{
    igi_real h_s[IGI_FILTER_MAX_STATES], z_hat = IGI_R(0.0);
    igi_status st;

    if (f == NULL || sat_ecef_ft == NULL || sat_vel_ecef_fps == NULL
        || h_report == NULL || z_hat_fps == NULL) {
        return IGI_ERR_NULL;
    }
    st = meas_ready(f);
    if (st != IGI_OK) {
        return st;
    }
    if (!all_finite(sat_ecef_ft, 3u) || !all_finite(sat_vel_ecef_fps, 3u)) {
        return IGI_ERR_NONFINITE;
    }
    st = igi_meas_prr(f, sat_ecef_ft, sat_vel_ecef_fps, h_s, &z_hat);
    if (st != IGI_OK) {
        return st;
    }
    return predict_out(f, h_s, z_hat, h_report, z_hat_fps);
}

/* ---- readout -------------------------------------------------------------- */

igi_status igi_filter_get_estimate(const igi_filter *f, igi_filter_estimate *est)
{
    igi_filter_estimate e;
    igi_real var[IGI_FILTER_MAX_STATES];
    igi_alt_terms alt;
    const igi_real *v;
    size_t i, k;
    igi_status st;

    if (f == NULL || est == NULL) {
        return IGI_ERR_NULL;
    }
    st = filter_valid(f);
    if (st != IGI_OK) {
        return st;
    }
    st = igi_ud_variances(f->n, f->ud, var);   /* P_ii, internal units */
    if (st != IGI_OK) {
        return st;
    }
    e.design = f->cfg.design;
    e.n_states = f->n;
    e.t_s = f->nav_x.t_s;
    for (i = 0u; i < IGI_FILTER_MAX_STATES; ++i) {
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
        e.corrected.v_enu_fps[k] = f->nav_x.v_enu_fps[k] - e.x[IGI_ST_DVE + k];
    }
    v = f->nav_x.v_enu_fps;
    /* cannot fail: the design was validated by init */
    st = igi_model_alt_terms(&f->cfg, f->nav_x.alt_ft,
                             IGI_SQRT(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), &alt);
    if (st != IGI_OK) {
        return IGI_ERR_ORDER;   /* unreachable unless the struct was overwritten */
    }
    e.baro_error_ft = IGI_R(0.0);
    for (k = 0u; k < alt.n_alt; ++k) {
        e.baro_error_ft += alt.dhb[k] * e.x[IGI_FILTER_COMMON_STATES + k];
    }
    e.n_cycles = f->n_cycles;
    e.n_accepted = f->n_accepted;
    e.n_rejected = f->n_rejected;
    *est = e;
    return IGI_OK;
}

igi_status igi_filter_get_covariance(const igi_filter *f, igi_real *p, size_t ld)
{
    size_t i, j;
    igi_status st;

    if (f == NULL || p == NULL) {
        return IGI_ERR_NULL;
    }
    st = filter_valid(f);
    if (st != IGI_OK) {
        return st;
    }
    if (ld < f->n) {
        return IGI_ERR_DIMENSION;
    }
    st = igi_ud_to_cov(f->n, f->ud, p, ld);
    if (st != IGI_OK) {
        return st;
    }
    for (i = 0u; i < f->n; ++i) {
        for (j = 0u; j < f->n; ++j) {
            p[i * ld + j] /= f->scale[i] * f->scale[j];
        }
    }
    return IGI_OK;
}

igi_status igi_filter_get_raw(const igi_filter *f, igi_filter_raw *raw)
{
    size_t i;
    igi_status st;

    if (f == NULL || raw == NULL) {
        return IGI_ERR_NULL;
    }
    st = filter_valid(f);
    if (st != IGI_OK) {
        return st;
    }
    raw->n_states = f->n;
    for (i = 0u; i < IGI_FILTER_MAX_STATES; ++i) {
        raw->scale[i] = f->scale[i];
        raw->x[i] = f->x[i];
        raw->q_last[i] = f->q_last[i];
    }
    for (i = 0u; i < IGI_UD_LEN(IGI_FILTER_MAX_STATES); ++i) {
        raw->ud[i] = f->ud[i];
    }
    return IGI_OK;
}
