/*
 * test_filter_errors.c -- every error path of igi/filter.h: the status code,
 * and that nothing changed (the whole filter struct compared byte for byte
 * for input errors, the state fields for kernel breakdowns, and every output
 * left at its sentinel).
 */
#include <math.h>
#include <string.h>

#include "unity.h"
#include "igi_internal.h"
#include "filter_test_util.h"

static igi_filter f;
static igi_filter snap;
static igi_nav_state nav;
static igi_filter_config cfg;
static igi_real sat[3], satv[3];

void setUp(void)
{
    ft_nav_default(&nav);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));
    cfg.design = IGI_DESIGN_A;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    ft_sat_at((double)nav.lat_rad, (double)nav.lon_rad, (double)nav.alt_ft,
              0.5, 0.6, 7.0e7, sat);
    satv[0] = IGI_R(1000.0);
    satv[1] = IGI_R(-8000.0);
    satv[2] = IGI_R(9000.0);
    memcpy(&snap, &f, sizeof f);
}
void tearDown(void) {}

static void assert_unchanged(void)
{
    TEST_ASSERT_EQUAL_MEMORY(&snap, &f, sizeof f);
}

/* The state fields (scratch excluded), for kernel failures. */
static void assert_state_unchanged(void)
{
    TEST_ASSERT_EQUAL_MEMORY(snap.x, f.x, sizeof f.x);
    TEST_ASSERT_EQUAL_MEMORY(snap.ud, f.ud, sizeof f.ud);
    FT_ASSERT_PHI_EQUAL(snap, f);
    TEST_ASSERT_EQUAL_MEMORY(snap.q_last, f.q_last, sizeof f.q_last);
    TEST_ASSERT_EQUAL_MEMORY(&snap.nav, &f.nav, sizeof f.nav);
    TEST_ASSERT_EQUAL_MEMORY(&snap.nav_x, &f.nav_x, sizeof f.nav_x);
    TEST_ASSERT_TRUE(snap.cyc_dt_s == f.cyc_dt_s && snap.n_pending == f.n_pending);
    TEST_ASSERT_TRUE(snap.n_cycles == f.n_cycles && snap.n_accepted == f.n_accepted
                     && snap.n_rejected == f.n_rejected);
    /* the measurements' geometry cache: kept only by a call that succeeds */
    TEST_ASSERT_EQUAL_MEMORY(snap.meas_wgeo, f.meas_wgeo, sizeof f.meas_wgeo);
    TEST_ASSERT_EQUAL_MEMORY(snap.meas_geo, f.meas_geo, sizeof f.meas_geo);
    TEST_ASSERT_EQUAL_MEMORY(snap.meas_geo_key, f.meas_geo_key, sizeof f.meas_geo_key);
    TEST_ASSERT_EQUAL_UINT32(snap.meas_geo_ok, f.meas_geo_ok);
}

static void good_sample(igi_ins_sample *s)
{
    igi_nav_state n2 = nav;
    ft_step_straight(&n2, 0.1, s);
}

static void add_one_sample(void)
{
    igi_ins_sample s;
    good_sample(&s);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_ins_sample(&f, &s));
    memcpy(&snap, &f, sizeof f);
}

/* ---- configuration ---------------------------------------------------- */

static void test_default_config_null_is_err_null(void)
{
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_default_config(NULL));
}

static void test_unknown_design_set_after_default_config_is_err_design(void)
{
    igi_filter_config c = cfg;
    igi_config_fault fl;
    c.design = (igi_design)0;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DESIGN, igi_filter_config_check(&c, &fl));
    TEST_ASSERT_EQUAL_STRING("design", fl.field);
    c.design = (igi_design)5;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DESIGN, igi_filter_config_check(&c, NULL));
}

static void test_design_states_null_is_err_null(void)
{
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_design_states(IGI_DESIGN_B, NULL));
}

static void test_design_states_unknown_design_is_err_design_n_unchanged(void)
{
    size_t n = 99u;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DESIGN, igi_filter_design_states((igi_design)7, &n));
    TEST_ASSERT_EQUAL_UINT(99u, (unsigned)n);
}

static void test_state_name_null_is_err_null(void)
{
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_state_name(IGI_DESIGN_A, IGI_ST_DLON, NULL));
}

static void test_state_name_unknown_design_is_err_design_name_unchanged(void)
{
    const char *name = "untouched";
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DESIGN, igi_filter_state_name((igi_design)0, IGI_ST_DLON, &name));
    TEST_ASSERT_EQUAL_STRING("untouched", name);
}

/* The first index past each design's last state (B: 16 states, A: 17). */
static void test_state_name_index_past_design_is_err_range_name_unchanged(void)
{
    const char *name = "untouched";
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE,
                          igi_filter_state_name(IGI_DESIGN_B, IGI_ST_B_EBH + 1u, &name));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE,
                          igi_filter_state_name(IGI_DESIGN_A, IGI_FILTER_MAX_STATES, &name));
    TEST_ASSERT_EQUAL_STRING("untouched", name);
}

/* ---- init ----------------------------------------------------------------- */

static void test_init_null_arguments_are_err_null(void)
{
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_init(NULL, &cfg, &nav, &ft_scratch));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_init(&f, NULL, &nav, &ft_scratch));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_init(&f, &cfg, NULL, &ft_scratch));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_init(&f, &cfg, &nav, NULL));
    assert_unchanged();
}

static void test_init_unknown_design_is_err_design(void)
{
    cfg.design = (igi_design)5;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DESIGN, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    assert_unchanged();
}

static void test_init_nonfinite_config_is_err_nonfinite(void)
{
    igi_filter_config c = cfg;
    FT_SIGMA0(&c, IGI_ST_DVZ) = ft_nan();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_init(&f, &c, &nav, &ft_scratch));
    c = cfg;
    c.n_gyro_r2ps3[2] = ft_inf();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_init(&f, &c, &nav, &ft_scratch));
    c = cfg;
    c.earth_radius_ft = ft_nan();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_init(&f, &c, &nav, &ft_scratch));
    assert_unchanged();
}

static void test_init_nonpositive_sigma_is_err_not_positive(void)
{
    FT_SIGMA0(&cfg, IGI_ST_A_EHSF) = IGI_R(0.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NOT_POSITIVE, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    FT_SIGMA0(&cfg, IGI_ST_A_EHSF) = IGI_R(-1.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NOT_POSITIVE, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    assert_unchanged();
}

static void test_init_nonpositive_parameter_is_err_not_positive(void)
{
    igi_filter_config c = cfg;
    c.earth_radius_ft = IGI_R(0.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NOT_POSITIVE, igi_filter_init(&f, &c, &nav, &ft_scratch));
    c = cfg;
    c.max_dt_s = IGI_R(0.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NOT_POSITIVE, igi_filter_init(&f, &c, &nav, &ft_scratch));
    c = cfg;
    c.sigma_pr_ft = IGI_R(-20.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NOT_POSITIVE, igi_filter_init(&f, &c, &nav, &ft_scratch));
    assert_unchanged();
}

static void test_init_negative_noise_or_gate_is_err_range(void)
{
    igi_filter_config c = cfg;
    c.n_abz_fps2sq_ps = IGI_R(-1.0e-12);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &c, &nav, &ft_scratch));
    c = cfg;
    c.gate_sigma = IGI_R(-3.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &c, &nav, &ft_scratch));
    c = cfg;
    c.k2_ps2 = IGI_R(-3.0e-4);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &c, &nav, &ft_scratch));
    assert_unchanged();
}

static void test_init_unknown_linearization_or_flag_is_err_range(void)
{
    igi_filter_config c = cfg;
    c.linearization = (igi_linearization)0;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &c, &nav, &ft_scratch));
    c = cfg;
    c.prr_position_terms = 2;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &c, &nav, &ft_scratch));
    assert_unchanged();
}

static void test_init_nonfinite_nav_is_err_nonfinite(void)
{
    igi_nav_state n2 = nav;
    n2.v_enu_fps[2] = ft_nan();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_init(&f, &cfg, &n2, &ft_scratch));
    assert_unchanged();
}

static void test_init_nav_out_of_range_is_err_range(void)
{
    igi_nav_state n2 = nav;
    n2.lat_rad = IGI_R(1.5707);            /* beyond 89.5 deg */
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &cfg, &n2, &ft_scratch));
    n2 = nav;
    n2.alt_ft = IGI_R(400000.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &cfg, &n2, &ft_scratch));
    n2 = nav;
    n2.lon_rad = IGI_R(7.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &cfg, &n2, &ft_scratch));
    assert_unchanged();
}

/* (sigma0 scale)^2 below the smallest normal: D0 would be denormal. */
static void test_init_underflowing_initial_variance_is_err_range(void)
{
    FT_SIGMA0(&cfg, IGI_ST_DVZ) = IGI_R(0.5) * IGI_SQRT(IGI_REAL_MIN);   /* scale 1 */
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    assert_unchanged();
}

/* (sigma0 scale)^2 overflows: the position scale is 2.1e7 ft/rad. */
static void test_init_overflowing_initial_variance_is_err_range(void)
{
    FT_SIGMA0(&cfg, IGI_ST_DLAT) = IGI_SQRT(IGI_REAL_MAX) / IGI_R(1.0e6);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    assert_unchanged();
}

/* r = sigma^2 must be usable: overflow (pseudo-range), underflow (range rate). */
static void test_init_unusable_measurement_variance_is_err_range(void)
{
    igi_filter_config c = cfg;
    c.sigma_pr_ft = IGI_R(2.0) * IGI_SQRT(IGI_REAL_MAX);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &c, &nav, &ft_scratch));
    c = cfg;
    c.sigma_prr_fps = IGI_R(0.5) * IGI_SQRT(IGI_REAL_MIN);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &c, &nav, &ft_scratch));
    assert_unchanged();
}

static void test_init_max_dt_above_ceiling_or_cycle_is_err_range(void)
{
    igi_filter_config c = cfg;
    c.max_dt_s = IGI_FILTER_MAX_DT_CEIL_S * IGI_R(1.5);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &c, &nav, &ft_scratch));
    c = cfg;
    c.max_cycle_s = IGI_R(0.5);                  /* below max_dt_s = 1 s */
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &c, &nav, &ft_scratch));
    assert_unchanged();
}

static void test_init_max_cycle_above_ceiling_is_err_range(void)
{
    cfg.max_cycle_s = IGI_FILTER_MAX_CYCLE_CEIL_S * IGI_R(2.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    assert_unchanged();
}

static void test_init_nonpositive_max_cycle_is_err_not_positive(void)
{
    cfg.max_cycle_s = IGI_R(0.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NOT_POSITIVE, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    assert_unchanged();
}

static void test_init_nav_velocity_out_of_range_is_err_range(void)
{
    igi_nav_state n2 = nav;
    n2.v_enu_fps[1] = -IGI_FILTER_MAX_ABS_VEL_FPS * IGI_R(1.01);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &cfg, &n2, &ft_scratch));
    assert_unchanged();
}

/* ---- ins_sample ----------------------------------------------------------- */

static void test_ins_sample_null_is_err_null(void)
{
    igi_ins_sample s;
    good_sample(&s);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_ins_sample(NULL, &s));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_ins_sample(&f, NULL));
    assert_unchanged();
}

static void test_ins_sample_before_init_is_err_order(void)
{
    static igi_filter z, z0;
    igi_ins_sample s;
    memset(&z, 0, sizeof z);
    memcpy(&z0, &z, sizeof z);
    good_sample(&s);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_ins_sample(&z, &s));
    TEST_ASSERT_EQUAL_MEMORY(&z0, &z, sizeof z);
}

/* Each of the 11 real fields in turn NaN, then infinite. */
#define N_SAMPLE_FIELDS 11
static void test_ins_sample_nonfinite_field_is_err_nonfinite(void)
{
    igi_ins_sample s;
    igi_real *fields[N_SAMPLE_FIELDS];
    int k, pass;
    for (pass = 0; pass < 2; ++pass) {
        for (k = 0; k < N_SAMPLE_FIELDS; ++k) {
            good_sample(&s);
            fields[0] = &s.dt_s;
            fields[1] = &s.lat_rad;
            fields[2] = &s.lon_rad;
            fields[3] = &s.alt_ft;
            fields[4] = &s.v_enu_fps[0];
            fields[5] = &s.v_enu_fps[1];
            fields[6] = &s.v_enu_fps[2];
            fields[7] = &s.dv_enu_fps[0];
            fields[8] = &s.dv_enu_fps[1];
            fields[9] = &s.dv_enu_fps[2];
            fields[10] = &s.wander_rad;
            *fields[k] = pass ? ft_inf() : ft_nan();
            TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_ins_sample(&f, &s));
        }
    }
    assert_unchanged();
}

static void test_ins_sample_nonpositive_dt_is_err_not_positive(void)
{
    igi_ins_sample s;
    good_sample(&s);
    s.dt_s = IGI_R(0.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NOT_POSITIVE, igi_filter_ins_sample(&f, &s));
    s.dt_s = IGI_R(-0.1);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NOT_POSITIVE, igi_filter_ins_sample(&f, &s));
    assert_unchanged();
}

static void test_ins_sample_too_long_dt_is_err_range(void)
{
    igi_ins_sample s;
    good_sample(&s);
    s.dt_s = IGI_R(1.01);            /* max_dt_s = 1 s */
    s.t_us = nav.t_us + 1010000;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_ins_sample(&f, &s));
    assert_unchanged();
}

static void test_ins_sample_position_out_of_range_is_err_range(void)
{
    igi_ins_sample s;
    good_sample(&s);
    s.lat_rad = IGI_R(-1.5707);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_ins_sample(&f, &s));
    good_sample(&s);
    s.alt_ft = IGI_R(-6000.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_ins_sample(&f, &s));
    good_sample(&s);
    s.wander_rad = IGI_R(-6.5);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_ins_sample(&f, &s));
    good_sample(&s);
    s.lon_rad = IGI_R(6.5);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_ins_sample(&f, &s));
    assert_unchanged();
}

static void test_ins_sample_velocity_out_of_range_is_err_range(void)
{
    igi_ins_sample s;
    good_sample(&s);
    s.v_enu_fps[2] = IGI_FILTER_MAX_ABS_VEL_FPS * IGI_R(1.01);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_ins_sample(&f, &s));
    assert_unchanged();
}

/* dv/dt beyond 50 g: 200 ft/s in 0.1 s is 2000 ft/s^2. */
static void test_ins_sample_specific_force_out_of_range_is_err_range(void)
{
    igi_ins_sample s;
    good_sample(&s);
    s.dv_enu_fps[0] = IGI_R(200.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_ins_sample(&f, &s));
    assert_unchanged();
}

/* A cycle may not outgrow max_cycle_s: with 1-s cycles, the eleventh
 * 0.1-s step (1.1 s) is refused. */
static void test_ins_sample_cycle_too_long_is_err_range(void)
{
    igi_ins_sample s;
    igi_nav_state n2 = nav;
    int k;
    cfg.max_cycle_s = IGI_R(1.05);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    for (k = 0; k < 10; ++k) {
        ft_step_straight(&n2, 0.1, &s);
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_ins_sample(&f, &s));
    }
    memcpy(&snap, &f, sizeof f);
    ft_step_straight(&n2, 0.1, &s);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_ins_sample(&f, &s));
    assert_unchanged();
}

static void test_ins_sample_time_not_increasing_is_err_order(void)
{
    igi_ins_sample s;
    good_sample(&s);
    s.t_us = nav.t_us;           /* equal to the state's time */
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_ins_sample(&f, &s));
    s.t_us = nav.t_us - 1000000;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_ins_sample(&f, &s));
    assert_unchanged();
}

/* ---- time update ---------------------------------------------------------- */

static void test_time_update_null_is_err_null(void)
{
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_time_update(NULL));
}

static void test_time_update_before_init_is_err_order(void)
{
    static igi_filter z, z0;
    memset(&z, 0, sizeof z);
    memcpy(&z0, &z, sizeof z);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_time_update(&z));
    TEST_ASSERT_EQUAL_MEMORY(&z0, &z, sizeof z);
}

static void test_time_update_with_nothing_accumulated_is_err_order(void)
{
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_time_update(&f));
    assert_unchanged();
}

/* A corrupted factor (D <= 0) makes the kernel fail: reported, nothing
 * propagated, accumulators kept. */
static void test_time_update_kernel_failure_changes_nothing(void)
{
    add_one_sample();
    f.ud[IGI_UD_IDX(IGI_ST_DVE, IGI_ST_DVE)] = IGI_R(-1.0);
    memcpy(&snap, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NOT_POSDEF, igi_filter_time_update(&f));
    assert_state_unchanged();
}

/* A process noise that comes out NaN (here from a noise parameter
 * overwritten after init, white box) is reported, not silently dropped. */
static void test_time_update_nonfinite_process_noise_is_err_nonfinite(void)
{
    add_one_sample();
    f.cfg.n_tu_ft2ps = ft_nan();
    memcpy(&snap, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_time_update(&f));
    assert_unchanged();
}

/* A finite U element so large that Thornton's weighted row norm overflows
 * (4 sqrt(max) times the clock's D of 100 ft^2/s^2): breakdown. */
static void test_time_update_kernel_overflow_is_err_numeric(void)
{
    add_one_sample();
    f.ud[IGI_UD_IDX(IGI_ST_TU, IGI_ST_TRU)] = IGI_R(4.0) * IGI_SQRT(IGI_REAL_MAX);
    memcpy(&snap, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NUMERIC, igi_filter_time_update(&f));
    assert_unchanged();
}

/* A struct whose state count is beyond the storage (overwritten after
 * init) is refused by every entry point as not initialized. */
static void test_entry_points_with_corrupted_state_count_are_err_order(void)
{
    igi_ins_sample s;
    igi_meas_result r;
    static igi_filter_estimate e;
    static igi_filter_raw raw;
    static igi_real p[IGI_FILTER_MAX_STATES * IGI_FILTER_MAX_STATES];
    igi_real h[IGI_FILTER_MAX_STATES], zh = FT_SENT;
    good_sample(&s);
    f.n = IGI_FILTER_MAX_STATES + 1u;
    memcpy(&snap, &f, sizeof f);
    ft_fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_ins_sample(&f, &s));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_time_update(&f));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER,
                          igi_filter_pseudorange(&f, FT_NOW(&f), sat, IGI_R(1.0), &r));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER,
                          igi_filter_range_rate(&f, FT_NOW(&f), sat, satv, IGI_R(1.0), &r));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_predict_pr(&f, sat, h, &zh));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_predict_prr(&f, sat, satv, h, &zh));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_get_estimate(&f, &e));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_get_covariance(&f, p, IGI_FILTER_MAX_STATES));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_get_raw(&f, &raw));
    TEST_ASSERT_TRUE(zh == FT_SENT);
    ft_assert_result_untouched(&r);
    assert_unchanged();
}

/* ---- measurements --------------------------------------------------------- */

static void test_pseudorange_null_is_err_null(void)
{
    igi_meas_result r;
    ft_fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_pseudorange(NULL, 0, sat, IGI_R(1.0), &r));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL,
                          igi_filter_pseudorange(&f, FT_NOW(&f), NULL, IGI_R(1.0), &r));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL,
                          igi_filter_pseudorange(&f, FT_NOW(&f), sat, IGI_R(1.0), NULL));
    ft_assert_result_untouched(&r);
    assert_unchanged();
}

static void test_pseudorange_before_init_is_err_order(void)
{
    static igi_filter z;
    igi_meas_result r;
    memset(&z, 0, sizeof z);
    ft_fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER,
                          igi_filter_pseudorange(&z, FT_NOW(&z), sat, IGI_R(1.0), &r));
    ft_assert_result_untouched(&r);
}

static void test_pseudorange_with_samples_pending_is_err_order(void)
{
    igi_meas_result r;
    add_one_sample();
    ft_fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER,
                          igi_filter_pseudorange(&f, FT_NOW(&f), sat, IGI_R(1.0), &r));
    ft_assert_result_untouched(&r);
    assert_unchanged();
}

static void test_pseudorange_nonfinite_is_err_nonfinite(void)
{
    igi_meas_result r;
    igi_real bad[3];
    ft_fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE,
                          igi_filter_pseudorange(&f, FT_NOW(&f), sat, ft_nan(), &r));
    memcpy(bad, sat, sizeof bad);
    bad[1] = ft_inf();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE,
                          igi_filter_pseudorange(&f, FT_NOW(&f), bad, IGI_R(1.0), &r));
    ft_assert_result_untouched(&r);
    assert_unchanged();
}

/* Satellite at the user's own position: zero line of sight, both modes. */
static void test_pseudorange_zero_line_of_sight_is_err_geometry(void)
{
    igi_meas_result r;
    igi_real here[3];
    ft_sat_at((double)nav.lat_rad, (double)nav.lon_rad, (double)nav.alt_ft, 0.0, 0.0, 0.0, here);
    ft_fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_GEOMETRY,
                          igi_filter_pseudorange(&f, FT_NOW(&f), here, IGI_R(1.0), &r));
    assert_unchanged();
    cfg.linearization = IGI_LIN_LEGACY;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    memcpy(&snap, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_GEOMETRY,
                          igi_filter_pseudorange(&f, FT_NOW(&f), here, IGI_R(1.0), &r));
    ft_assert_result_untouched(&r);
    assert_unchanged();
}

static void test_pseudorange_kernel_failure_changes_nothing(void)
{
    igi_meas_result r;
    f.ud[IGI_UD_IDX(IGI_ST_TU, IGI_ST_TU)] = IGI_R(0.0);
    memcpy(&snap, &f, sizeof f);
    ft_fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NOT_POSDEF,
                          igi_filter_pseudorange(&f, FT_NOW(&f), sat, IGI_R(1.0), &r));
    ft_assert_result_untouched(&r);
    assert_state_unchanged();
}

/* A diverged best-estimate position (beyond the +-8 rad trig range). */
static void test_pseudorange_diverged_best_position_is_err_range(void)
{
    igi_meas_result r;
    f.x[IGI_ST_DLAT] = IGI_R(2.0e8);       /* ft of arc: ~9.6 rad */
    memcpy(&snap, &f, sizeof f);
    ft_fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE,
                          igi_filter_pseudorange(&f, FT_NOW(&f), sat, IGI_R(1.0), &r));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE,
                          igi_filter_range_rate(&f, FT_NOW(&f), sat, satv, IGI_R(1.0), &r));
    ft_assert_result_untouched(&r);
    assert_unchanged();
}

/* A non-finite state (legacy: prediction h.x) is reported, not processed. */
static void test_measurement_with_nonfinite_state_is_err_nonfinite(void)
{
    igi_meas_result r;
    cfg.linearization = IGI_LIN_LEGACY;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    f.x[IGI_ST_TU] = ft_nan();
    memcpy(&snap, &f, sizeof f);
    ft_fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE,
                          igi_filter_pseudorange(&f, FT_NOW(&f), sat, IGI_R(1.0), &r));
    ft_assert_result_untouched(&r);
    assert_unchanged();
}

static void test_range_rate_null_is_err_null(void)
{
    igi_meas_result r;
    ft_fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_range_rate(NULL, 0, sat, satv, IGI_R(1.0), &r));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL,
                          igi_filter_range_rate(&f, FT_NOW(&f), NULL, satv, IGI_R(1.0), &r));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL,
                          igi_filter_range_rate(&f, FT_NOW(&f), sat, NULL, IGI_R(1.0), &r));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL,
                          igi_filter_range_rate(&f, FT_NOW(&f), sat, satv, IGI_R(1.0), NULL));
    ft_assert_result_untouched(&r);
    assert_unchanged();
}

static void test_range_rate_with_samples_pending_is_err_order(void)
{
    igi_meas_result r;
    add_one_sample();
    ft_fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER,
                          igi_filter_range_rate(&f, FT_NOW(&f), sat, satv, IGI_R(1.0), &r));
    ft_assert_result_untouched(&r);
    assert_unchanged();
}

static void test_range_rate_nonfinite_is_err_nonfinite(void)
{
    igi_meas_result r;
    igi_real bad[3];
    ft_fill_result(&r);
    memcpy(bad, satv, sizeof bad);
    bad[0] = ft_nan();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE,
                          igi_filter_range_rate(&f, FT_NOW(&f), sat, bad, IGI_R(1.0), &r));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE,
                          igi_filter_range_rate(&f, FT_NOW(&f), sat, satv, ft_inf(), &r));
    ft_assert_result_untouched(&r);
    assert_unchanged();
}

static void test_range_rate_zero_line_of_sight_is_err_geometry(void)
{
    igi_meas_result r;
    igi_real here[3];
    ft_sat_at((double)nav.lat_rad, (double)nav.lon_rad, (double)nav.alt_ft, 0.0, 0.0, 0.0, here);
    ft_fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_GEOMETRY,
                          igi_filter_range_rate(&f, FT_NOW(&f), here, satv, IGI_R(1.0), &r));
    ft_assert_result_untouched(&r);
    assert_unchanged();
}

/* s = h P h^T + r overflows through a finite U element (h_dh ~ 0.56 times
 * 4 sqrt(max), squared, times D_tu): breakdown, nothing changed. */
static void test_pseudorange_innovation_overflow_is_err_numeric(void)
{
    igi_meas_result r;
    f.ud[IGI_UD_IDX(IGI_ST_DH, IGI_ST_TU)] = IGI_R(4.0) * IGI_SQRT(IGI_REAL_MAX);
    memcpy(&snap, &f, sizeof f);
    ft_fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NUMERIC,
                          igi_filter_pseudorange(&f, FT_NOW(&f), sat, IGI_R(1.0), &r));
    ft_assert_result_untouched(&r);
    assert_unchanged();
}

static void test_range_rate_innovation_overflow_is_err_numeric(void)
{
    igi_meas_result r;
    f.ud[IGI_UD_IDX(IGI_ST_DVZ, IGI_ST_TRU)] = IGI_R(4.0) * IGI_SQRT(IGI_REAL_MAX);
    memcpy(&snap, &f, sizeof f);
    ft_fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NUMERIC,
                          igi_filter_range_rate(&f, FT_NOW(&f), sat, satv, IGI_R(1.0), &r));
    ft_assert_result_untouched(&r);
    assert_unchanged();
}

static void test_range_rate_zero_d_is_err_not_posdef(void)
{
    igi_meas_result r;
    f.ud[IGI_UD_IDX(IGI_ST_TRU, IGI_ST_TRU)] = IGI_R(0.0);
    memcpy(&snap, &f, sizeof f);
    ft_fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NOT_POSDEF,
                          igi_filter_range_rate(&f, FT_NOW(&f), sat, satv, IGI_R(1.0), &r));
    ft_assert_result_untouched(&r);
    assert_unchanged();
}

static void test_range_rate_before_init_is_err_order(void)
{
    static igi_filter z, z0;
    igi_meas_result r;
    memset(&z, 0, sizeof z);
    memcpy(&z0, &z, sizeof z);
    ft_fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER,
                          igi_filter_range_rate(&z, FT_NOW(&z), sat, satv, IGI_R(1.0), &r));
    ft_assert_result_untouched(&r);
    TEST_ASSERT_EQUAL_MEMORY(&z0, &z, sizeof z);
}

static void test_range_rate_nonfinite_satellite_position_is_err_nonfinite(void)
{
    igi_meas_result r;
    igi_real bad[3];
    memcpy(bad, sat, sizeof bad);
    bad[2] = ft_nan();
    ft_fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE,
                          igi_filter_range_rate(&f, FT_NOW(&f), bad, satv, IGI_R(1.0), &r));
    ft_assert_result_untouched(&r);
    assert_unchanged();
}

/* ---- predictions: h and z_hat untouched on every error -------------------- */

static igi_real h_out[IGI_FILTER_MAX_STATES], h_sent[IGI_FILTER_MAX_STATES];
static igi_real zh_out;

static void fill_prediction(void)
{
    size_t i;
    for (i = 0u; i < IGI_FILTER_MAX_STATES; ++i) {
        h_sent[i] = FT_SENT;
    }
    memcpy(h_out, h_sent, sizeof h_out);
    zh_out = FT_SENT;
}

static void assert_prediction_untouched(void)
{
    TEST_ASSERT_EQUAL_MEMORY(h_sent, h_out, sizeof h_out);
    TEST_ASSERT_TRUE(zh_out == FT_SENT);
}

static void test_predict_pr_null_is_err_null(void)
{
    fill_prediction();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_predict_pr(NULL, sat, h_out, &zh_out));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_predict_pr(&f, NULL, h_out, &zh_out));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_predict_pr(&f, sat, NULL, &zh_out));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_predict_pr(&f, sat, h_out, NULL));
    assert_prediction_untouched();
    assert_unchanged();
}

static void test_predict_prr_null_is_err_null(void)
{
    fill_prediction();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_predict_prr(NULL, sat, satv, h_out, &zh_out));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_predict_prr(&f, NULL, satv, h_out, &zh_out));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_predict_prr(&f, sat, NULL, h_out, &zh_out));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_predict_prr(&f, sat, satv, NULL, &zh_out));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_predict_prr(&f, sat, satv, h_out, NULL));
    assert_prediction_untouched();
    assert_unchanged();
}

static void test_predict_before_init_is_err_order(void)
{
    static igi_filter z;
    memset(&z, 0, sizeof z);
    fill_prediction();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_predict_pr(&z, sat, h_out, &zh_out));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_predict_prr(&z, sat, satv, h_out, &zh_out));
    assert_prediction_untouched();
}

static void test_predict_with_samples_pending_is_err_order(void)
{
    add_one_sample();
    fill_prediction();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_predict_pr(&f, sat, h_out, &zh_out));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_predict_prr(&f, sat, satv, h_out, &zh_out));
    assert_prediction_untouched();
    assert_unchanged();
}

static void test_predict_nonfinite_input_is_err_nonfinite(void)
{
    igi_real bad[3];
    memcpy(bad, sat, sizeof bad);
    bad[2] = ft_nan();
    fill_prediction();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_predict_pr(&f, bad, h_out, &zh_out));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_predict_prr(&f, sat, bad, h_out, &zh_out));
    assert_prediction_untouched();
    assert_unchanged();
}

static void test_predict_zero_line_of_sight_is_err_geometry(void)
{
    igi_real here[3];
    ft_sat_at((double)nav.lat_rad, (double)nav.lon_rad, (double)nav.alt_ft, 0.0, 0.0, 0.0, here);
    fill_prediction();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_GEOMETRY, igi_filter_predict_pr(&f, here, h_out, &zh_out));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_GEOMETRY, igi_filter_predict_prr(&f, here, satv, h_out, &zh_out));
    assert_prediction_untouched();
    assert_unchanged();
}

/* A diverged (NaN) clock state makes z_hat NaN: reported, outputs untouched
 * (formerly IGI_OK with a NaN prediction). */
static void test_predict_nonfinite_prediction_is_err_nonfinite(void)
{
    f.x[IGI_ST_TU] = ft_nan();
    f.x[IGI_ST_TRU] = ft_nan();
    memcpy(&snap, &f, sizeof f);
    fill_prediction();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_predict_pr(&f, sat, h_out, &zh_out));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_predict_prr(&f, sat, satv, h_out, &zh_out));
    assert_prediction_untouched();
    assert_unchanged();
}

/* ---- readout -------------------------------------------------------------- */

static igi_filter_estimate est_out, est_sent;

static void fill_estimate(void)
{
    memset(&est_out, 0x5a, sizeof est_out);
    memcpy(&est_sent, &est_out, sizeof est_out);
}

static void test_get_estimate_null_is_err_null(void)
{
    fill_estimate();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_get_estimate(NULL, &est_out));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_get_estimate(&f, NULL));
    TEST_ASSERT_EQUAL_MEMORY(&est_sent, &est_out, sizeof est_out);
}

static void test_get_estimate_before_init_is_err_order(void)
{
    static igi_filter z;
    memset(&z, 0, sizeof z);
    fill_estimate();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_get_estimate(&z, &est_out));
    TEST_ASSERT_EQUAL_MEMORY(&est_sent, &est_out, sizeof est_out);
}

/* Corrupted factors reach the readout only through igi_ud_variances. */
static void test_get_estimate_nonpositive_d_is_err_not_posdef(void)
{
    f.ud[IGI_UD_IDX(IGI_ST_DH, IGI_ST_DH)] = IGI_R(-1.0);
    fill_estimate();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NOT_POSDEF, igi_filter_get_estimate(&f, &est_out));
    TEST_ASSERT_EQUAL_MEMORY(&est_sent, &est_out, sizeof est_out);
}

static void test_get_estimate_nonfinite_factor_is_err_nonfinite(void)
{
    f.ud[IGI_UD_IDX(IGI_ST_DLON, IGI_ST_DH)] = ft_nan();
    fill_estimate();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_get_estimate(&f, &est_out));
    TEST_ASSERT_EQUAL_MEMORY(&est_sent, &est_out, sizeof est_out);
}

#define P_LEN (IGI_FILTER_MAX_STATES * IGI_FILTER_MAX_STATES)
static igi_real p_out[P_LEN];

static void test_get_covariance_null_is_err_null(void)
{
    ft_fill_reals(p_out, P_LEN);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_get_covariance(NULL, p_out, IGI_FILTER_MAX_STATES));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_get_covariance(&f, NULL, IGI_FILTER_MAX_STATES));
    ft_assert_reals_untouched(p_out, P_LEN);
}

static void test_get_covariance_before_init_is_err_order(void)
{
    static igi_filter z;
    memset(&z, 0, sizeof z);
    ft_fill_reals(p_out, P_LEN);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_get_covariance(&z, p_out, IGI_FILTER_MAX_STATES));
    ft_assert_reals_untouched(p_out, P_LEN);
}

/* Design A has 17 states: a leading dimension of 16 is too small. */
static void test_get_covariance_short_leading_dimension_is_err_dimension(void)
{
    ft_fill_reals(p_out, P_LEN);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DIMENSION,
                          igi_filter_get_covariance(&f, p_out, 16u));
    ft_assert_reals_untouched(p_out, P_LEN);
}

static void test_get_covariance_nonpositive_d_is_err_not_posdef(void)
{
    f.ud[IGI_UD_IDX(IGI_ST_TU, IGI_ST_TU)] = IGI_R(0.0);
    ft_fill_reals(p_out, P_LEN);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NOT_POSDEF,
                          igi_filter_get_covariance(&f, p_out, IGI_FILTER_MAX_STATES));
    ft_assert_reals_untouched(p_out, P_LEN);
}

static void test_get_covariance_nonfinite_factor_is_err_nonfinite(void)
{
    f.ud[IGI_UD_IDX(IGI_ST_DLAT, IGI_ST_DVN)] = ft_inf();
    ft_fill_reals(p_out, P_LEN);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE,
                          igi_filter_get_covariance(&f, p_out, IGI_FILTER_MAX_STATES));
    ft_assert_reals_untouched(p_out, P_LEN);
}

static igi_filter_raw raw_out, raw_sent;

static void test_get_raw_null_is_err_null(void)
{
    memset(&raw_out, 0x5a, sizeof raw_out);
    memcpy(&raw_sent, &raw_out, sizeof raw_out);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_get_raw(NULL, &raw_out));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_get_raw(&f, NULL));
    TEST_ASSERT_EQUAL_MEMORY(&raw_sent, &raw_out, sizeof raw_out);
}

static void test_get_raw_before_init_is_err_order(void)
{
    static igi_filter z;
    memset(&z, 0, sizeof z);
    memset(&raw_out, 0x5a, sizeof raw_out);
    memcpy(&raw_sent, &raw_out, sizeof raw_out);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_get_raw(&z, &raw_out));
    TEST_ASSERT_EQUAL_MEMORY(&raw_sent, &raw_out, sizeof raw_out);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_default_config_null_is_err_null);
    RUN_TEST(test_unknown_design_set_after_default_config_is_err_design);
    RUN_TEST(test_design_states_null_is_err_null);
    RUN_TEST(test_design_states_unknown_design_is_err_design_n_unchanged);
    RUN_TEST(test_state_name_null_is_err_null);
    RUN_TEST(test_state_name_unknown_design_is_err_design_name_unchanged);
    RUN_TEST(test_state_name_index_past_design_is_err_range_name_unchanged);
    RUN_TEST(test_init_null_arguments_are_err_null);
    RUN_TEST(test_init_unknown_design_is_err_design);
    RUN_TEST(test_init_nonfinite_config_is_err_nonfinite);
    RUN_TEST(test_init_nonpositive_sigma_is_err_not_positive);
    RUN_TEST(test_init_nonpositive_parameter_is_err_not_positive);
    RUN_TEST(test_init_negative_noise_or_gate_is_err_range);
    RUN_TEST(test_init_unknown_linearization_or_flag_is_err_range);
    RUN_TEST(test_init_nonfinite_nav_is_err_nonfinite);
    RUN_TEST(test_init_nav_out_of_range_is_err_range);
    RUN_TEST(test_init_underflowing_initial_variance_is_err_range);
    RUN_TEST(test_init_overflowing_initial_variance_is_err_range);
    RUN_TEST(test_init_unusable_measurement_variance_is_err_range);
    RUN_TEST(test_init_max_dt_above_ceiling_or_cycle_is_err_range);
    RUN_TEST(test_init_max_cycle_above_ceiling_is_err_range);
    RUN_TEST(test_init_nonpositive_max_cycle_is_err_not_positive);
    RUN_TEST(test_init_nav_velocity_out_of_range_is_err_range);
    RUN_TEST(test_ins_sample_null_is_err_null);
    RUN_TEST(test_ins_sample_before_init_is_err_order);
    RUN_TEST(test_ins_sample_nonfinite_field_is_err_nonfinite);
    RUN_TEST(test_ins_sample_nonpositive_dt_is_err_not_positive);
    RUN_TEST(test_ins_sample_too_long_dt_is_err_range);
    RUN_TEST(test_ins_sample_position_out_of_range_is_err_range);
    RUN_TEST(test_ins_sample_velocity_out_of_range_is_err_range);
    RUN_TEST(test_ins_sample_specific_force_out_of_range_is_err_range);
    RUN_TEST(test_ins_sample_cycle_too_long_is_err_range);
    RUN_TEST(test_ins_sample_time_not_increasing_is_err_order);
    RUN_TEST(test_time_update_null_is_err_null);
    RUN_TEST(test_time_update_before_init_is_err_order);
    RUN_TEST(test_time_update_with_nothing_accumulated_is_err_order);
    RUN_TEST(test_time_update_kernel_failure_changes_nothing);
    RUN_TEST(test_time_update_nonfinite_process_noise_is_err_nonfinite);
    RUN_TEST(test_time_update_kernel_overflow_is_err_numeric);
    RUN_TEST(test_entry_points_with_corrupted_state_count_are_err_order);
    RUN_TEST(test_pseudorange_null_is_err_null);
    RUN_TEST(test_pseudorange_before_init_is_err_order);
    RUN_TEST(test_pseudorange_with_samples_pending_is_err_order);
    RUN_TEST(test_pseudorange_nonfinite_is_err_nonfinite);
    RUN_TEST(test_pseudorange_zero_line_of_sight_is_err_geometry);
    RUN_TEST(test_pseudorange_kernel_failure_changes_nothing);
    RUN_TEST(test_pseudorange_diverged_best_position_is_err_range);
    RUN_TEST(test_measurement_with_nonfinite_state_is_err_nonfinite);
    RUN_TEST(test_range_rate_null_is_err_null);
    RUN_TEST(test_range_rate_with_samples_pending_is_err_order);
    RUN_TEST(test_range_rate_nonfinite_is_err_nonfinite);
    RUN_TEST(test_range_rate_zero_line_of_sight_is_err_geometry);
    RUN_TEST(test_pseudorange_innovation_overflow_is_err_numeric);
    RUN_TEST(test_range_rate_innovation_overflow_is_err_numeric);
    RUN_TEST(test_range_rate_zero_d_is_err_not_posdef);
    RUN_TEST(test_range_rate_before_init_is_err_order);
    RUN_TEST(test_range_rate_nonfinite_satellite_position_is_err_nonfinite);
    RUN_TEST(test_predict_pr_null_is_err_null);
    RUN_TEST(test_predict_prr_null_is_err_null);
    RUN_TEST(test_predict_before_init_is_err_order);
    RUN_TEST(test_predict_with_samples_pending_is_err_order);
    RUN_TEST(test_predict_nonfinite_input_is_err_nonfinite);
    RUN_TEST(test_predict_zero_line_of_sight_is_err_geometry);
    RUN_TEST(test_predict_nonfinite_prediction_is_err_nonfinite);
    RUN_TEST(test_get_estimate_null_is_err_null);
    RUN_TEST(test_get_estimate_before_init_is_err_order);
    RUN_TEST(test_get_estimate_nonpositive_d_is_err_not_posdef);
    RUN_TEST(test_get_estimate_nonfinite_factor_is_err_nonfinite);
    RUN_TEST(test_get_covariance_null_is_err_null);
    RUN_TEST(test_get_covariance_before_init_is_err_order);
    RUN_TEST(test_get_covariance_short_leading_dimension_is_err_dimension);
    RUN_TEST(test_get_covariance_nonpositive_d_is_err_not_posdef);
    RUN_TEST(test_get_covariance_nonfinite_factor_is_err_nonfinite);
    RUN_TEST(test_get_raw_null_is_err_null);
    RUN_TEST(test_get_raw_before_init_is_err_order);
    return UNITY_END();
}
