/*
 * filter_config.c -- the filter's configuration: the report's defaults
 * (igi_filter_default_config, Table 3-1, Table 2-3, Sections 3.1-3.5) and
 * their validation (igi__check_config, called by init).
 */
#include "igi_internal.h"

#define DEG_PER_HR    IGI_R(4.8481368110953599e-6)    /* 1 deg/hr in rad/s */
#define FT_PER_NMI    IGI_R(6076.115)

static int design_known(igi_design d)
{
    return d == IGI_DESIGN_A || d == IGI_DESIGN_B || d == IGI_DESIGN_C;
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


/* A variance the kernels will divide by or square: finite and at least the
 * smallest normal number (so 1/v and v*v neither overflow nor lose all
 * precision). */
static int variance_usable(igi_real v)
{
    return IGI_ISFINITE(v) && v >= IGI_REAL_MIN;
}

/* lo <= v <= hi */
static int within(igi_real v, igi_real lo, igi_real hi)
{
    return v >= lo && v <= hi;
}

/* Every field inside what the model can carry (igi/filter.h,
 * "Configuration bounds"; the sign checks come first).  One expression,
 * no table on the stack. */
static int fields_within_bounds(const igi_filter_config *c)
{
    const igi_real z = IGI_R(0.0);
    return within(c->k1_ps, z, IGI_FILTER_MAX_K1_PS)
        && within(c->k2_ps2, z, IGI_FILTER_MAX_K2_PS2)
        && within(c->k3_ps3, z, IGI_FILTER_MAX_K3_PS3)
        && within(c->earth_radius_ft, IGI_FILTER_MIN_EARTH_RADIUS_FT,
                  IGI_FILTER_MAX_EARTH_RADIUS_FT)
        && within(c->earth_rate_rps, z, IGI_FILTER_MAX_EARTH_RATE_RPS)
        && within(c->g_fps2, IGI_FILTER_MIN_G_FPS2, IGI_FILTER_MAX_G_FPS2)
        && within(c->sigma_pr_ft, IGI_FILTER_MIN_SIGMA_PR_FT, IGI_FILTER_MAX_SIGMA_PR_FT)
        && within(c->sigma_prr_fps, IGI_FILTER_MIN_SIGMA_PRR_FPS, IGI_FILTER_MAX_SIGMA_PRR_FPS)
        && within(c->sigma_max_rad, z, IGI_FILTER_MAX_SIGMA_MAX_RAD)
        && within(c->vel_floor_fps, z, IGI_FILTER_MAX_VEL_FLOOR_FPS)
        && within(c->vel_floor_period_s, IGI_FILTER_MIN_VEL_FLOOR_PERIOD_S,
                  IGI_FILTER_MAX_VEL_FLOOR_PERIOD_S)
        && within(c->sigma_asd_rps_per_fps2, z, IGI_FILTER_MAX_SIGMA_ASD)
        && within(c->n_abz_fps2sq_ps, z, IGI_FILTER_MAX_N_ABZ)
        && within(c->n_tu_ft2ps, z, IGI_FILTER_MAX_N_TU_FT2PS)
        && within(c->sigma_tru_fps, IGI_FILTER_MIN_SIGMA_TRU_FPS, IGI_FILTER_ENV_CLOCK_FPS)
        && within(c->beta_tru_ps, z, IGI_FILTER_MAX_BETA_PS)
        && within(c->n_gyro_r2ps3[0], z, IGI_FILTER_MAX_N_GYRO)
        && within(c->n_gyro_r2ps3[1], z, IGI_FILTER_MAX_N_GYRO)
        && within(c->n_gyro_r2ps3[2], z, IGI_FILTER_MAX_N_GYRO)
        && within(c->d_alt_ft, IGI_FILTER_MIN_D_ALT_FT, IGI_FILTER_MAX_D_ALT_FT)
        && within(c->sigma_alt_ft, IGI_FILTER_MIN_SIGMA_ALT_FT, IGI_FILTER_ENV_ALT_FT)
        && within(c->sigma_hsf, IGI_FILTER_MIN_SIGMA_HSF, IGI_FILTER_ENV_HSF)
        && within(c->beta_hsf_ps, z, IGI_FILTER_MAX_BETA_PS)
        && within(c->min_alt_c_ft, IGI_FILTER_MIN_MIN_ALT_C_FT, IGI_FILTER_MAX_MIN_ALT_C_FT);
}

/* Each rate of F times max_dt_s at most 1 (filter.h): the baro loop's
 * k1, sqrt(k2), cbrt(k3) (as k2 dt^2, k3 dt^3), the Markov rates and A's
 * v / d_alt at the largest speed. */
static int rates_fit_step(const igi_filter_config *c)
{
    /* 1 plus the rounding of up to three products (a rate set to exactly
     * 1 / max_dt_s in the type passes) */
    const igi_real one = IGI_R(1.0) + IGI_R(4.0) * IGI_REAL_EPS;
    const igi_real dt = c->max_dt_s;
    return c->k1_ps * dt <= one
        && c->k2_ps2 * dt * dt <= IGI_FILTER_MAX_K2_DT2 * one
        && c->k3_ps3 * dt * dt * dt <= one
        && c->beta_tru_ps * dt <= one
        && c->beta_hsf_ps * dt <= one
        && IGI_FILTER_MAX_SPEED_FPS * dt <= one * c->d_alt_ft;
}

/* The baro-inertial vertical loop is stable (Eqs. 2-2, 2-3, 3-6): its
 * characteristic polynomial s^3 + k1 s^2 + (k2 - F63) s + k3, F63 <= 2g/R
 * (Table 2-3), passes Routh-Hurwitz with 2g/R: k1 > 0, k2 > 2g/R,
 * k1 (k2 - 2g/R) > k3 (k3 >= 0 is checked with the signs).  The report's
 * gains: 8.9e-6 > 1e-6. */
static int vertical_loop_stable(const igi_filter_config *c)
{
    const igi_real a1 = c->k2_ps2 - IGI_R(2.0) * c->g_fps2 / c->earth_radius_ft;
    return c->k1_ps > IGI_R(0.0) && a1 > IGI_R(0.0) && c->k1_ps * a1 > c->k3_ps3;
}

igi_status igi__check_config(const igi_filter_config *c, size_t *n_out)
{
    igi_real scale[IGI_FILTER_MAX_STATES], env[IGI_FILTER_MAX_STATES];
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
    if (!igi__all_finite(c->sigma0, n) || !igi__all_finite(pos, n_pos)
        || !igi__all_finite(nonneg, n_nonneg)) {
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
    if (!fields_within_bounds(c) || !rates_fit_step(c) || !vertical_loop_stable(c)) {
        return IGI_ERR_RANGE;
    }
    /* the variances init and the measurement updates derive (D0, r), in
     * the internal units and in the report's (what get_covariance returns),
     * and sigma0 inside the state envelope */
    (void)igi_model_envelope(c->design, env);
    for (i = 0u; i < n; ++i) {
        const igi_real s_int = c->sigma0[i] * scale[i];
        if (!variance_usable(s_int * s_int) || !variance_usable(c->sigma0[i] * c->sigma0[i])
            || s_int > env[i] || s_int < IGI_FILTER_MIN_SIGMA0_REL * env[i]) {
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
