/*
 * test_filter_config.c -- igi_filter_default_config and
 * igi_filter_config_check: every field of igi_filter_config pushed past
 * each of its bounds gives init's status, the field's name, the reason and
 * the value and bound; the combination rules name the field to change; the
 * design is given once (the old sigma0[] trap).
 */
#include <fenv.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "unity.h"
#include "filter_test_util.h"

static igi_filter_config cfg;
static igi_filter f;

static igi_real nan_value(void)
{
    volatile igi_real zero = IGI_R(0.0);
    return zero / zero;
}

void setUp(void)
{
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));
}
void tearDown(void) {}

/* cfg with *field = v checked: st, name, reason start, value v exactly,
 * limit (when finite) exactly; then init gives st too and leaves f alone. */
static void expect_fault(igi_real *field, igi_real v, igi_status st, const char *name,
                         const char *reason, igi_real limit)
{
    static igi_filter f0;
    igi_config_fault fl;
    igi_nav_state nav;
    const igi_real keep = *field;
    char msg[160];
    (void)snprintf(msg, sizeof msg, "%s = %g", name, (double)v);
    *field = v;
    TEST_ASSERT_EQUAL_INT_MESSAGE(st, igi_filter_config_check(&cfg, &fl), msg);
    TEST_ASSERT_NOT_NULL_MESSAGE(fl.field, msg);
    TEST_ASSERT_EQUAL_STRING_MESSAGE(name, fl.field, msg);
    TEST_ASSERT_NOT_NULL_MESSAGE(fl.reason, msg);
    TEST_ASSERT_EQUAL_INT_MESSAGE(0, strncmp(fl.reason, reason, strlen(reason)), fl.reason);
    TEST_ASSERT_TRUE_MESSAGE(isnan((double)v) ? isnan((double)fl.value) : fl.value == v, msg);
    if (!isnan((double)limit)) {
        TEST_ASSERT_TRUE_MESSAGE(fl.limit == limit, msg);
    }
    ft_nav_default(&nav);
    memset(&f, 0x5a, sizeof f);
    memcpy(&f0, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT_MESSAGE(st, igi_filter_init(&f, &cfg, &nav, &ft_scratch), msg);
    TEST_ASSERT_EQUAL_MEMORY_MESSAGE(&f0, &f, sizeof f, msg);
    *field = keep;
}

/* One igi_real field with its bounds (igi/filter.h, "Configuration bounds"). */
typedef struct bound_case {
    const char *name;
    igi_real *field;
    igi_real lo, hi;          /* hi < 0: no upper bound */
    int positive;             /* 1: lo is 0 and must be exceeded (NOT_POSITIVE) */
    const char *why_lo, *why_hi;
} bound_case;

#define NO_HI IGI_R(-1.0)

static size_t bound_cases(bound_case *c)
{
    const bound_case t[] = {
        {"k1_ps", &cfg.k1_ps, IGI_R(0.0), IGI_FILTER_MAX_K1_PS, 0, "negative",
         "above its upper bound"},
        {"k2_ps2", &cfg.k2_ps2, IGI_R(0.0), IGI_FILTER_MAX_K2_PS2, 0, "negative",
         "above its upper bound"},
        {"k3_ps3", &cfg.k3_ps3, IGI_R(0.0), IGI_FILTER_MAX_K3_PS3, 0, "negative",
         "above its upper bound"},
        {"earth_radius_ft", &cfg.earth_radius_ft, IGI_FILTER_MIN_EARTH_RADIUS_FT,
         IGI_FILTER_MAX_EARTH_RADIUS_FT, 0, "below its lower bound",
         "above its upper bound"},
        {"earth_rate_rps", &cfg.earth_rate_rps, IGI_R(0.0), IGI_FILTER_MAX_EARTH_RATE_RPS, 0,
         "negative", "above its upper bound"},
        {"g_fps2", &cfg.g_fps2, IGI_FILTER_MIN_G_FPS2, IGI_FILTER_MAX_G_FPS2, 0,
         "below its lower bound", "above its upper bound"},
        {"sigma_pr_ft", &cfg.sigma_pr_ft, IGI_FILTER_MIN_SIGMA_PR_FT,
         IGI_FILTER_MAX_SIGMA_PR_FT, 0, "below its lower bound",
         "above its upper bound"},
        {"sigma_prr_fps", &cfg.sigma_prr_fps, IGI_FILTER_MIN_SIGMA_PRR_FPS,
         IGI_FILTER_MAX_SIGMA_PRR_FPS, 0, "below its lower bound",
         "above its upper bound"},
        {"gate_sigma", &cfg.gate_sigma, IGI_R(0.0), NO_HI, 0, "negative", ""},
        {"sigma_baro_ft", &cfg.sigma_baro_ft, IGI_FILTER_MIN_SIGMA_BARO_FT,
         IGI_FILTER_MAX_SIGMA_BARO_FT, 0, "below its lower bound", "above its upper bound"},
        {"sigma_max_rad", &cfg.sigma_max_rad, IGI_R(0.0), IGI_FILTER_MAX_SIGMA_MAX_RAD, 0,
         "negative", "above its upper bound"},
        {"vel_floor_fps", &cfg.vel_floor_fps, IGI_R(0.0), IGI_FILTER_MAX_VEL_FLOOR_FPS, 0,
         "negative", "above its upper bound"},
        {"vel_floor_period_s", &cfg.vel_floor_period_s, IGI_FILTER_MIN_VEL_FLOOR_PERIOD_S,
         IGI_FILTER_MAX_VEL_FLOOR_PERIOD_S, 0, "below its lower bound",
         "above its upper bound"},
        {"sigma_asd_rps_per_fps2", &cfg.sigma_asd_rps_per_fps2, IGI_R(0.0),
         IGI_FILTER_MAX_SIGMA_ASD, 0, "negative", "above its upper bound"},
        {"n_abz_fps2sq_ps", &cfg.n_abz_fps2sq_ps, IGI_R(0.0), IGI_FILTER_MAX_N_ABZ, 0,
         "negative", "above its upper bound"},
        {"tilt_q_floor_rad2ps", &cfg.tilt_q_floor_rad2ps, IGI_R(0.0),
         IGI_FILTER_MAX_TILT_Q_FLOOR, 0, "negative", "above its upper bound"},
        {"n_tu_ft2ps", &cfg.n_tu_ft2ps, IGI_R(0.0), IGI_FILTER_MAX_N_TU_FT2PS, 0, "negative",
         "above its upper bound"},
        {"sigma_tru_fps", &cfg.sigma_tru_fps, IGI_FILTER_MIN_SIGMA_TRU_FPS,
         IGI_FILTER_ENV_CLOCK_FPS, 0, "below its lower bound",
         "above its upper bound"},
        {"beta_tru_ps", &cfg.beta_tru_ps, IGI_R(0.0), IGI_FILTER_MAX_BETA_PS, 0, "negative",
         "above its upper bound"},
        {"n_gyro_r2ps3[0]", &cfg.n_gyro_r2ps3[0], IGI_R(0.0), IGI_FILTER_MAX_N_GYRO, 0,
         "negative", "above its upper bound"},
        {"n_gyro_r2ps3[1]", &cfg.n_gyro_r2ps3[1], IGI_R(0.0), IGI_FILTER_MAX_N_GYRO, 0,
         "negative", "above its upper bound"},
        {"n_gyro_r2ps3[2]", &cfg.n_gyro_r2ps3[2], IGI_R(0.0), IGI_FILTER_MAX_N_GYRO, 0,
         "negative", "above its upper bound"},
        {"d_alt_ft", &cfg.d_alt_ft, IGI_FILTER_MIN_D_ALT_FT, IGI_FILTER_MAX_D_ALT_FT, 0,
         "below its lower bound", "above its upper bound"},
        {"sigma_alt_ft", &cfg.sigma_alt_ft, IGI_FILTER_MIN_SIGMA_ALT_FT, IGI_FILTER_ENV_ALT_FT,
         0, "below its lower bound", "above its upper bound"},
        {"sigma_hsf", &cfg.sigma_hsf, IGI_FILTER_MIN_SIGMA_HSF, IGI_FILTER_ENV_HSF, 0,
         "below its lower bound", "above its upper bound"},
        {"beta_hsf_ps", &cfg.beta_hsf_ps, IGI_R(0.0), IGI_FILTER_MAX_BETA_PS, 0, "negative",
         "above its upper bound"},
        {"min_alt_c_ft", &cfg.min_alt_c_ft, IGI_FILTER_MIN_MIN_ALT_C_FT,
         IGI_FILTER_MAX_MIN_ALT_C_FT, 0, "below its lower bound",
         "above its upper bound"},
        {"n_abh_fps2sq_ps", &cfg.n_abh_fps2sq_ps, IGI_R(0.0), IGI_FILTER_MAX_N_ABH, 0,
         "negative", "above its upper bound"},
        {"sigma_mis_v_rad", &cfg.sigma_mis_v_rad, IGI_R(0.0), IGI_FILTER_MAX_SIGMA_MIS_RAD, 0,
         "negative", "above its upper bound"},
        {"sigma_mis_h_rad", &cfg.sigma_mis_h_rad, IGI_R(0.0), IGI_FILTER_MAX_SIGMA_MIS_RAD, 0,
         "negative", "above its upper bound"},
        {"sigma_gz_fps2", &cfg.sigma_gz_fps2, IGI_R(0.0), IGI_FILTER_MAX_SIGMA_GZ_FPS2, 0,
         "negative", "above its upper bound"},
        {"d_gz_ft", &cfg.d_gz_ft, IGI_FILTER_MIN_D_ALT_FT, IGI_FILTER_MAX_D_ALT_FT, 0,
         "below its lower bound", "above its upper bound"},
        {"sigma_ge_fps2", &cfg.sigma_ge_fps2, IGI_R(0.0), IGI_FILTER_MAX_SIGMA_GZ_FPS2, 0,
         "negative", "above its upper bound"},
        {"sigma_gn_fps2", &cfg.sigma_gn_fps2, IGI_R(0.0), IGI_FILTER_MAX_SIGMA_GZ_FPS2, 0,
         "negative", "above its upper bound"},
        {"d_gh_ft", &cfg.d_gh_ft, IGI_FILTER_MIN_D_GH_FT, IGI_FILTER_MAX_D_ALT_FT, 0,
         "below its lower bound", "above its upper bound"},
        {"max_dt_s", &cfg.max_dt_s, IGI_R(0.0), IGI_FILTER_MAX_DT_CEIL_S, 1, "not positive",
         "above its upper bound"},
        {"max_cycle_s", &cfg.max_cycle_s, IGI_R(0.0), IGI_FILTER_MAX_CYCLE_CEIL_S, 1,
         "not positive", "above its upper bound"},
    };
    memcpy(c, t, sizeof t);
    return sizeof t / sizeof t[0];
}

static void test_default_config_passes_the_check_with_design_a(void)
{
    igi_config_fault fl;
    TEST_ASSERT_EQUAL_INT(IGI_DESIGN_A, cfg.design);
    fl.field = "x";
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_config_check(&cfg, &fl));
    TEST_ASSERT_NULL(fl.field);
    TEST_ASSERT_NULL(fl.reason);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_config_check(&cfg, NULL));
    cfg.design = IGI_DESIGN_B;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_config_check(&cfg, &fl));
    cfg.design = IGI_DESIGN_C;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_config_check(&cfg, &fl));
}

/* A valid configuration raises no floating-point exception: an integrator
 * may trap FE_INVALID, and the check's "no value" NaN must not come from
 * arithmetic (it was 0/0). */
static void test_config_check_and_init_of_a_valid_config_raise_no_fe_invalid(void)
{
#if defined(FE_INVALID)
    igi_config_fault fl;
    igi_nav_state nav;
    ft_nav_default(&nav);
    TEST_ASSERT_EQUAL_INT(0, feclearexcept(FE_INVALID));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_config_check(&cfg, &fl));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    TEST_ASSERT_EQUAL_INT(0, fetestexcept(FE_INVALID));
#else
    TEST_IGNORE_MESSAGE("no FE_INVALID in this C library's <fenv.h>");
#endif
}

static void test_config_check_null_is_err_null(void)
{
    igi_config_fault fl;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_config_check(NULL, &fl));
    TEST_ASSERT_EQUAL_STRING("cfg", fl.field);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_config_check(NULL, NULL));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_default_config(NULL));
}

/* Every field below its lower and above its upper bound: RANGE (or
 * NOT_POSITIVE at 0 for the > 0 fields), its name, reason, value, bound. */
static void test_every_field_past_each_bound_is_named(void)
{
    bound_case c[40];
    const size_t n = bound_cases(c);
    size_t k;
    TEST_ASSERT_EQUAL_UINT(37u, n);
    for (k = 0u; k < n; ++k) {
        const igi_real lo = c[k].lo, hi = c[k].hi;
        if (c[k].positive) {
            expect_fault(c[k].field, IGI_R(0.0), IGI_ERR_NOT_POSITIVE, c[k].name,
                         c[k].why_lo, IGI_R(0.0));
            expect_fault(c[k].field, IGI_R(-1.0), IGI_ERR_NOT_POSITIVE, c[k].name,
                         c[k].why_lo, IGI_R(0.0));
        } else if (lo > IGI_R(0.0)) {
            expect_fault(c[k].field, IGI_R(0.5) * lo, IGI_ERR_RANGE, c[k].name, c[k].why_lo,
                         lo);
        } else {
            expect_fault(c[k].field, IGI_R(-1.0e-30), IGI_ERR_RANGE, c[k].name, c[k].why_lo,
                         IGI_R(0.0));
        }
        if (hi > IGI_R(0.0)) {
            expect_fault(c[k].field, IGI_R(2.0) * hi, IGI_ERR_RANGE, c[k].name, c[k].why_hi,
                         hi);
        }
    }
}

/* The > 0 fields at 0: NOT_POSITIVE, named. */
static void test_positive_fields_at_zero_are_not_positive(void)
{
    expect_fault(&cfg.earth_radius_ft, IGI_R(0.0), IGI_ERR_NOT_POSITIVE, "earth_radius_ft",
                 "not positive", IGI_R(0.0));
    expect_fault(&cfg.g_fps2, IGI_R(0.0), IGI_ERR_NOT_POSITIVE, "g_fps2", "not positive",
                 IGI_R(0.0));
    expect_fault(&cfg.sigma_pr_ft, IGI_R(-20.0), IGI_ERR_NOT_POSITIVE, "sigma_pr_ft",
                 "not positive", IGI_R(0.0));
    expect_fault(&cfg.sigma_prr_fps, IGI_R(0.0), IGI_ERR_NOT_POSITIVE, "sigma_prr_fps",
                 "not positive", IGI_R(0.0));
    expect_fault(&cfg.vel_floor_period_s, IGI_R(0.0), IGI_ERR_NOT_POSITIVE,
                 "vel_floor_period_s", "not positive", IGI_R(0.0));
    expect_fault(&cfg.d_alt_ft, IGI_R(0.0), IGI_ERR_NOT_POSITIVE, "d_alt_ft", "not positive",
                 IGI_R(0.0));
    expect_fault(&cfg.min_alt_c_ft, IGI_R(0.0), IGI_ERR_NOT_POSITIVE, "min_alt_c_ft",
                 "not positive", IGI_R(0.0));
    expect_fault(&cfg.sigma_baro_ft, IGI_R(0.0), IGI_ERR_NOT_POSITIVE, "sigma_baro_ft",
                 "not positive", IGI_R(0.0));
    expect_fault(&cfg.d_gz_ft, IGI_R(-1.0), IGI_ERR_NOT_POSITIVE, "d_gz_ft", "not positive",
                 IGI_R(0.0));
    expect_fault(&cfg.d_gh_ft, IGI_R(0.0), IGI_ERR_NOT_POSITIVE, "d_gh_ft", "not positive",
                 IGI_R(0.0));
    expect_fault(&cfg.d_gh_ft, IGI_R(-1.0), IGI_ERR_NOT_POSITIVE, "d_gh_ft", "not positive",
                 IGI_R(0.0));
}

/* The new fields' defaults (igi/filter.h), each from its source: 10 ft;
 * the floor off; Table 2-5's ABx/ABy, XAy/YAx, gravity disturbance 35 ug
 * over 60 n.mi., deflections 26 ug and 17 ug over 10 n.mi., c_sp 1.54e-4;
 * XAz/YAz with ASF off (sigma_mis_h 0: Eq. 3-1's sigma_max term). */
static void test_design_d_and_floor_defaults_are_the_documented_values(void)
{
    const double rel = IGI_REAL_IS_FLOAT ? 1.0e-6 : 1.0e-12;
    const double arcsec = FT_PI / (180.0 * 3600.0);
    const double abh = sqrt(pow(50.0 * FT_UG, 2.0) + pow(30.0 * arcsec * FT_G, 2.0));
    const double n_abh = pow(10.0 * FT_UG, 2.0) / 3600.0;
    TEST_ASSERT_DOUBLE_WITHIN(10.0 * rel, 10.0, cfg.sigma_baro_ft);
    TEST_ASSERT_TRUE(cfg.tilt_q_floor_rad2ps == IGI_R(0.0));
    TEST_ASSERT_DOUBLE_WITHIN(abh * rel, abh, cfg.sigma0_abh_fps2);
    TEST_ASSERT_DOUBLE_WITHIN(4.9483e-3 * 1e-4, 4.9483e-3, cfg.sigma0_abh_fps2);
    TEST_ASSERT_DOUBLE_WITHIN(n_abh * rel, n_abh, cfg.n_abh_fps2sq_ps);
    TEST_ASSERT_DOUBLE_WITHIN(30.0 * arcsec * rel, 30.0 * arcsec, cfg.sigma_mis_v_rad);
    TEST_ASSERT_TRUE(cfg.sigma_mis_h_rad == IGI_R(0.0));
    TEST_ASSERT_DOUBLE_WITHIN(35.0 * FT_UG * rel, 35.0 * FT_UG, cfg.sigma_gz_fps2);
    TEST_ASSERT_DOUBLE_WITHIN(60.0 * FT_NMI * rel, 60.0 * FT_NMI, cfg.d_gz_ft);
    TEST_ASSERT_DOUBLE_WITHIN(26.0 * FT_UG * rel, 26.0 * FT_UG, cfg.sigma_ge_fps2);
    TEST_ASSERT_DOUBLE_WITHIN(17.0 * FT_UG * rel, 17.0 * FT_UG, cfg.sigma_gn_fps2);
    TEST_ASSERT_DOUBLE_WITHIN(60761.15 * rel, 60761.15, cfg.d_gh_ft);
    TEST_ASSERT_DOUBLE_WITHIN(1.54e-4 * rel, 1.54e-4, cfg.sigma0_csp);
    cfg.design = IGI_DESIGN_D;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_config_check(&cfg, NULL));
}


/* Every field NaN in turn: NONFINITE and its name. */
static void test_every_field_not_finite_is_named(void)
{
    bound_case c[40];
    const size_t n = bound_cases(c);
    size_t k;
    for (k = 0u; k < n; ++k) {
        expect_fault(c[k].field, nan_value(), IGI_ERR_NONFINITE, c[k].name, "not finite",
                     nan_value());
    }
}

/* The initial sigmas of each design: NaN, 0, above the state's envelope,
 * below IGI_FILTER_MIN_SIGMA0_REL of it; named by the sigma0_* member. */
static void test_every_initial_sigma_past_each_bound_is_named(void)
{
    static const char *const names[IGI_FILTER_MAX_STATES] = {
        "sigma0_dlon_rad", "sigma0_dlat_rad", "sigma0_dh_ft", "sigma0_dve_fps",
        "sigma0_dvn_fps", "sigma0_dvz_fps", "sigma0_eps_e_rad", "sigma0_eps_n_rad",
        "sigma0_eps_z_rad", "sigma0_tu_ft", "sigma0_tru_fps", "sigma0_dxf_rps",
        "sigma0_dyf_rps", "sigma0_dzf_rps", "sigma0_daz_fps2", NULL, NULL, NULL, NULL, NULL
    };
    const igi_design designs[4] = {IGI_DESIGN_A, IGI_DESIGN_B, IGI_DESIGN_C, IGI_DESIGN_D};
    const char *const alt[4][5] = {{"sigma0_epo_ft", "sigma0_ehsf", NULL, NULL, NULL},
                                   {"sigma0_ebh_ft", NULL, NULL, NULL, NULL},
                                   {"sigma0_eseff", NULL, NULL, NULL, NULL},
                                   {"sigma0_epo_ft", "sigma0_ehsf", "sigma0_csp",
                                    "sigma0_abh_fps2", "sigma0_abh_fps2"}};
    /* report-unit envelope of each state (igi/filter.h) */
    const igi_real env[IGI_FILTER_COMMON_STATES] = {
        IGI_FILTER_ENV_LON_RAD, IGI_FILTER_ENV_POS_RAD, IGI_FILTER_ENV_ALT_FT,
        IGI_FILTER_ENV_VEL_FPS, IGI_FILTER_ENV_VEL_FPS, IGI_FILTER_ENV_VEL_FPS,
        IGI_FILTER_ENV_ATT_RAD, IGI_FILTER_ENV_ATT_RAD, IGI_FILTER_ENV_ATT_RAD,
        IGI_FILTER_ENV_CLOCK_FT, IGI_FILTER_ENV_CLOCK_FPS, IGI_FILTER_ENV_DRIFT_RPS,
        IGI_FILTER_ENV_DRIFT_RPS, IGI_FILTER_ENV_DRIFT_RPS, IGI_FILTER_ENV_ACC_FPS2
    };
    const igi_real env_alt[4][5] = {{IGI_FILTER_ENV_ALT_FT, IGI_FILTER_ENV_HSF, 0, 0, 0},
                                    {IGI_FILTER_ENV_ALT_FT, IGI_R(0.0), 0, 0, 0},
                                    {IGI_FILTER_ENV_SEFF, IGI_R(0.0), 0, 0, 0},
                                    {IGI_FILTER_ENV_ALT_FT, IGI_FILTER_ENV_HSF,
                                     IGI_FILTER_ENV_CSP, IGI_FILTER_ENV_ACC_FPS2,
                                     IGI_FILTER_ENV_ACC_FPS2}};
    size_t d, i, n;
    for (d = 0u; d < 4u; ++d) {
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));
        cfg.design = designs[d];
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_design_states(designs[d], &n));
        for (i = 0u; i < n; ++i) {
            const char *name = i < IGI_FILTER_COMMON_STATES ? names[i]
                               : alt[d][i - IGI_FILTER_COMMON_STATES];
            const igi_real e = i < IGI_FILTER_COMMON_STATES ? env[i]
                               : env_alt[d][i - IGI_FILTER_COMMON_STATES];
            igi_real *p = ft_sigma0(&cfg, i);
            TEST_ASSERT_NOT_NULL(p);
            expect_fault(p, nan_value(), IGI_ERR_NONFINITE, name, "not finite", nan_value());
            expect_fault(p, IGI_R(0.0), IGI_ERR_NOT_POSITIVE, name, "not positive",
                         IGI_R(0.0));
            expect_fault(p, -e, IGI_ERR_NOT_POSITIVE, name, "not positive", IGI_R(0.0));
            expect_fault(p, IGI_R(1.5) * e, IGI_ERR_RANGE, name, "above its state's envelope",
                         nan_value());
            expect_fault(p, IGI_R(0.5e-12) * e, IGI_ERR_RANGE, name,
                         "below its state's envelope floor", nan_value());
        }
    }
}

/* Another design's initial sigmas are not looked at. */
static void test_other_designs_sigmas_are_ignored(void)
{
    igi_config_fault fl;
    cfg.design = IGI_DESIGN_B;
    cfg.sigma0_epo_ft = nan_value();
    cfg.sigma0_ehsf = IGI_R(-1.0);
    cfg.sigma0_eseff = IGI_R(0.0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_config_check(&cfg, &fl));
    cfg.design = IGI_DESIGN_A;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_config_check(&cfg, &fl));
    TEST_ASSERT_EQUAL_STRING("sigma0_epo_ft", fl.field);
}

/* The old trap: default_config for A, then cfg.design = C, used A's
 * e_po sigma (500 ft) as C's e_seff sigma.  Now C's own:
 * sqrt(0.03^2 + (500 / 23335)^2) = 0.036865 (docs/spec/filters.md). */
static void test_design_c_set_after_default_config_gets_the_eseff_sigma(void)
{
    igi_filter_estimate e;
    igi_nav_state nav;
    const double want = sqrt(0.03 * 0.03 + (500.0 / 23335.0) * (500.0 / 23335.0));
    cfg.design = IGI_DESIGN_C;
    TEST_ASSERT_DOUBLE_WITHIN(1e-6 * want, want, (double)cfg.sigma0_eseff);
    ft_nav_default(&nav);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &e));
    TEST_ASSERT_EQUAL_UINT(16u, e.n_states);
    TEST_ASSERT_DOUBLE_WITHIN(1e-5 * want, want, (double)e.sigma[IGI_ST_C_ESEFF]);
    cfg.design = IGI_DESIGN_B;   /* B: sqrt(500^2 + (0.03 h0)^2) ft = 895.4 ft */
    TEST_ASSERT_DOUBLE_WITHIN(0.1, sqrt(500.0 * 500.0 + (0.03 * 23335.0) * (0.03 * 23335.0)),
                              (double)cfg.sigma0_ebh_ft);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &e));
    TEST_ASSERT_DOUBLE_WITHIN(0.1, (double)cfg.sigma0_ebh_ft, (double)e.sigma[IGI_ST_B_EBH]);
}

static void test_unknown_design_and_enumerations_are_named(void)
{
    igi_config_fault fl;
    cfg.design = (igi_design)7;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DESIGN, igi_filter_config_check(&cfg, &fl));
    TEST_ASSERT_EQUAL_STRING("design", fl.field);
    TEST_ASSERT_TRUE(isnan((double)fl.value));
    cfg.design = IGI_DESIGN_A;
    cfg.linearization = (igi_linearization)9;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_config_check(&cfg, &fl));
    TEST_ASSERT_EQUAL_STRING("linearization", fl.field);
    cfg.linearization = IGI_LIN_LEGACY;
    cfg.legacy_radius = (igi_legacy_radius)0;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_config_check(&cfg, &fl));
    TEST_ASSERT_EQUAL_STRING("legacy_radius", fl.field);
    cfg.legacy_radius = IGI_LEGACY_R_FIXED;
    cfg.prr_position_terms = 2;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_config_check(&cfg, &fl));
    TEST_ASSERT_EQUAL_STRING("prr_position_terms", fl.field);
    cfg.prr_position_terms = 0;
    cfg.alt_c_model = (igi_alt_c_model)0;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_config_check(&cfg, &fl));
    TEST_ASSERT_EQUAL_STRING("alt_c_model", fl.field);
    TEST_ASSERT_TRUE(isnan((double)fl.value));
    cfg.alt_c_model = (igi_alt_c_model)3;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_config_check(&cfg, &fl));
    TEST_ASSERT_EQUAL_STRING("alt_c_model", fl.field);
}

/* Both e_seff models are accepted, for every design (A and B ignore it). */
static void test_alt_c_model_values_are_accepted(void)
{
    igi_config_fault fl;
    int d;
    TEST_ASSERT_EQUAL_INT(IGI_ALT_C_RANDOM_WALK, cfg.alt_c_model);
    TEST_ASSERT_EQUAL_INT(1, (int)IGI_ALT_C_RANDOM_WALK);
    TEST_ASSERT_EQUAL_INT(2, (int)IGI_ALT_C_RANDOM_CONSTANT);
    for (d = (int)IGI_DESIGN_A; d <= (int)IGI_DESIGN_C; ++d) {
        cfg.design = (igi_design)d;
        cfg.alt_c_model = IGI_ALT_C_RANDOM_WALK;
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_config_check(&cfg, &fl));
        cfg.alt_c_model = IGI_ALT_C_RANDOM_CONSTANT;
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_config_check(&cfg, &fl));
    }
}

/* The vertical loop (Routh-Hurwitz with 2g/R = 3.08e-6 /s^2): each
 * condition names the gain to change and its bound. */
static void test_unstable_vertical_loop_names_the_gain(void)
{
    const igi_real g2r = IGI_R(2.0) * cfg.g_fps2 / cfg.earth_radius_ft;
    expect_fault(&cfg.k1_ps, IGI_R(0.0), IGI_ERR_RANGE, "k1_ps", "vertical loop unstable",
                 IGI_R(0.0));
    expect_fault(&cfg.k2_ps2, IGI_R(1.0e-6), IGI_ERR_RANGE, "k2_ps2",
                 "vertical loop unstable", g2r);
    /* k1 (k2 - 2g/R) = 8.9e-6 < 1e-5 */
    expect_fault(&cfg.k3_ps3, IGI_R(1.0e-5), IGI_ERR_RANGE, "k3_ps3",
                 "vertical loop unstable", cfg.k1_ps * (cfg.k2_ps2 - g2r));
}

/* The rate rule at max_dt_s = 10 s: each rate names itself. */
static void test_rate_rule_names_the_rate(void)
{
    cfg.max_dt_s = IGI_R(10.0);
    expect_fault(&cfg.k1_ps, IGI_R(0.2), IGI_ERR_RANGE, "k1_ps", "rate rule",
                 nan_value());                         /* 2 > 1 */
    expect_fault(&cfg.k2_ps2, IGI_R(0.002), IGI_ERR_RANGE, "k2_ps2", "rate rule",
                 nan_value());                         /* 0.2 > 0.1 */
    expect_fault(&cfg.d_alt_ft, IGI_R(1.2e5), IGI_ERR_RANGE, "d_alt_ft", "rate rule",
                 nan_value());                         /* 1.73e5 ft > 1.2e5 ft */
}

/* max_dt_s beyond max_cycle_s names max_dt_s with max_cycle_s as bound. */
static void test_step_longer_than_cycle_names_max_dt(void)
{
    cfg.max_cycle_s = IGI_R(2.0);
    expect_fault(&cfg.max_dt_s, IGI_R(5.0), IGI_ERR_RANGE, "max_dt_s", "above max_cycle_s",
                 IGI_R(2.0));
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_default_config_passes_the_check_with_design_a);
    RUN_TEST(test_config_check_null_is_err_null);
    RUN_TEST(test_every_field_past_each_bound_is_named);
    RUN_TEST(test_positive_fields_at_zero_are_not_positive);
    RUN_TEST(test_every_field_not_finite_is_named);
    RUN_TEST(test_design_d_and_floor_defaults_are_the_documented_values);
    RUN_TEST(test_every_initial_sigma_past_each_bound_is_named);
    RUN_TEST(test_other_designs_sigmas_are_ignored);
    RUN_TEST(test_design_c_set_after_default_config_gets_the_eseff_sigma);
    RUN_TEST(test_unknown_design_and_enumerations_are_named);
    RUN_TEST(test_alt_c_model_values_are_accepted);
    RUN_TEST(test_unstable_vertical_loop_names_the_gain);
    RUN_TEST(test_rate_rule_names_the_rate);
    RUN_TEST(test_step_longer_than_cycle_names_max_dt);
    RUN_TEST(test_config_check_and_init_of_a_valid_config_raise_no_fe_invalid);
    return UNITY_END();
}
