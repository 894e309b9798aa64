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

#define SENT IGI_R(-7.25e7)

static igi_real nan_value(void)
{
    volatile igi_real zero = IGI_R(0.0);
    return zero / zero;
}

static igi_real inf_value(void)
{
    volatile igi_real zero = IGI_R(0.0);
    return IGI_R(1.0) / zero;
}

void setUp(void)
{
    ft_nav_default(&nav);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(IGI_DESIGN_A, &cfg));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &nav));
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
    TEST_ASSERT_EQUAL_MEMORY(snap.phi, f.phi, sizeof f.phi);
    TEST_ASSERT_EQUAL_MEMORY(snap.q_last, f.q_last, sizeof f.q_last);
    TEST_ASSERT_EQUAL_MEMORY(&snap.nav, &f.nav, sizeof f.nav);
    TEST_ASSERT_EQUAL_MEMORY(&snap.nav_x, &f.nav_x, sizeof f.nav_x);
    TEST_ASSERT_TRUE(snap.cyc_dt_s == f.cyc_dt_s && snap.n_pending == f.n_pending);
    TEST_ASSERT_TRUE(snap.n_cycles == f.n_cycles && snap.n_accepted == f.n_accepted
                     && snap.n_rejected == f.n_rejected);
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

static void fill_result(igi_meas_result *r)
{
    r->predicted = SENT;
    r->residual = SENT;
    r->innov_var = SENT;
    r->norm_innov = SENT;
    r->accepted = 77;
}

static void assert_result_untouched(const igi_meas_result *r)
{
    TEST_ASSERT_TRUE(r->predicted == SENT && r->residual == SENT && r->innov_var == SENT
                     && r->norm_innov == SENT && r->accepted == 77);
}

/* ---- configuration ---------------------------------------------------- */

static void test_default_config_null_is_err_null(void)
{
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_default_config(IGI_DESIGN_A, NULL));
}

static void test_default_config_unknown_design_is_err_design_cfg_unchanged(void)
{
    igi_filter_config c = cfg, c0 = cfg;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DESIGN, igi_filter_default_config((igi_design)0, &c));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DESIGN, igi_filter_default_config((igi_design)4, &c));
    TEST_ASSERT_EQUAL_MEMORY(&c0, &c, sizeof c);
}

static void test_design_states_errors(void)
{
    size_t n = 99u;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_design_states(IGI_DESIGN_B, NULL));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DESIGN, igi_filter_design_states((igi_design)7, &n));
    TEST_ASSERT_EQUAL_UINT(99u, (unsigned)n);
}

static void test_state_name_errors(void)
{
    const char *name = "untouched";
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_state_name(IGI_DESIGN_A, 0u, NULL));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DESIGN, igi_filter_state_name((igi_design)0, 0u, &name));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_state_name(IGI_DESIGN_B, 16u, &name));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_state_name(IGI_DESIGN_A, 17u, &name));
    TEST_ASSERT_EQUAL_STRING("untouched", name);
}

/* ---- init ----------------------------------------------------------------- */

static void test_init_null_arguments_are_err_null(void)
{
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_init(NULL, &cfg, &nav));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_init(&f, NULL, &nav));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_init(&f, &cfg, NULL));
    assert_unchanged();
}

static void test_init_unknown_design_is_err_design(void)
{
    cfg.design = (igi_design)5;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DESIGN, igi_filter_init(&f, &cfg, &nav));
    assert_unchanged();
}

static void test_init_nonfinite_config_is_err_nonfinite(void)
{
    igi_filter_config c = cfg;
    c.sigma0[IGI_ST_DVZ] = nan_value();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_init(&f, &c, &nav));
    c = cfg;
    c.n_gyro_r2ps3[2] = inf_value();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_init(&f, &c, &nav));
    c = cfg;
    c.earth_radius_ft = nan_value();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_init(&f, &c, &nav));
    assert_unchanged();
}

static void test_init_nonpositive_sigma_is_err_not_positive(void)
{
    cfg.sigma0[IGI_ST_A_EHSF] = IGI_R(0.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NOT_POSITIVE, igi_filter_init(&f, &cfg, &nav));
    cfg.sigma0[IGI_ST_A_EHSF] = IGI_R(-1.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NOT_POSITIVE, igi_filter_init(&f, &cfg, &nav));
    assert_unchanged();
}

static void test_init_nonpositive_parameter_is_err_not_positive(void)
{
    igi_filter_config c = cfg;
    c.earth_radius_ft = IGI_R(0.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NOT_POSITIVE, igi_filter_init(&f, &c, &nav));
    c = cfg;
    c.max_dt_s = IGI_R(0.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NOT_POSITIVE, igi_filter_init(&f, &c, &nav));
    c = cfg;
    c.sigma_pr_ft = IGI_R(-20.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NOT_POSITIVE, igi_filter_init(&f, &c, &nav));
    assert_unchanged();
}

static void test_init_negative_noise_or_gate_is_err_range(void)
{
    igi_filter_config c = cfg;
    c.n_abz_fps2sq_ps = IGI_R(-1.0e-12);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &c, &nav));
    c = cfg;
    c.gate_sigma = IGI_R(-3.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &c, &nav));
    c = cfg;
    c.k2_ps2 = IGI_R(-3.0e-4);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &c, &nav));
    assert_unchanged();
}

static void test_init_unknown_linearization_or_flag_is_err_range(void)
{
    igi_filter_config c = cfg;
    c.linearization = (igi_linearization)0;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &c, &nav));
    c = cfg;
    c.prr_position_terms = 2;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &c, &nav));
    assert_unchanged();
}

static void test_init_nonfinite_nav_is_err_nonfinite(void)
{
    igi_nav_state n2 = nav;
    n2.v_enu_fps[2] = nan_value();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_init(&f, &cfg, &n2));
    n2 = nav;
    n2.t_s = inf_value();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_init(&f, &cfg, &n2));
    assert_unchanged();
}

static void test_init_nav_out_of_range_is_err_range(void)
{
    igi_nav_state n2 = nav;
    n2.lat_rad = IGI_R(1.5707);            /* beyond 89.5 deg */
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &cfg, &n2));
    n2 = nav;
    n2.alt_ft = IGI_R(400000.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &cfg, &n2));
    n2 = nav;
    n2.lon_rad = IGI_R(7.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_init(&f, &cfg, &n2));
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

/* Each of the 12 fields in turn NaN, then infinite. */
static void test_ins_sample_nonfinite_field_is_err_nonfinite(void)
{
    igi_ins_sample s;
    igi_real *fields[12];
    int k, pass;
    for (pass = 0; pass < 2; ++pass) {
        for (k = 0; k < 12; ++k) {
            good_sample(&s);
            fields[0] = &s.t_s;
            fields[1] = &s.dt_s;
            fields[2] = &s.lat_rad;
            fields[3] = &s.lon_rad;
            fields[4] = &s.alt_ft;
            fields[5] = &s.v_enu_fps[0];
            fields[6] = &s.v_enu_fps[1];
            fields[7] = &s.v_enu_fps[2];
            fields[8] = &s.dv_enu_fps[0];
            fields[9] = &s.dv_enu_fps[1];
            fields[10] = &s.dv_enu_fps[2];
            fields[11] = &s.wander_rad;
            *fields[k] = pass ? inf_value() : nan_value();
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
    s.t_s = IGI_R(1.01);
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

static void test_ins_sample_time_not_increasing_is_err_order(void)
{
    igi_ins_sample s;
    good_sample(&s);
    s.t_s = nav.t_s;             /* equal to the state's time */
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_ins_sample(&f, &s));
    s.t_s = nav.t_s - IGI_R(1.0);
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

/* ---- measurements --------------------------------------------------------- */

static void test_pseudorange_null_is_err_null(void)
{
    igi_meas_result r;
    fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_pseudorange(NULL, sat, IGI_R(1.0), &r));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_pseudorange(&f, NULL, IGI_R(1.0), &r));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_pseudorange(&f, sat, IGI_R(1.0), NULL));
    assert_result_untouched(&r);
    assert_unchanged();
}

static void test_pseudorange_before_init_is_err_order(void)
{
    static igi_filter z;
    igi_meas_result r;
    memset(&z, 0, sizeof z);
    fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_pseudorange(&z, sat, IGI_R(1.0), &r));
    assert_result_untouched(&r);
}

static void test_pseudorange_with_samples_pending_is_err_order(void)
{
    igi_meas_result r;
    add_one_sample();
    fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_pseudorange(&f, sat, IGI_R(1.0), &r));
    assert_result_untouched(&r);
    assert_unchanged();
}

static void test_pseudorange_nonfinite_is_err_nonfinite(void)
{
    igi_meas_result r;
    igi_real bad[3];
    fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_pseudorange(&f, sat, nan_value(), &r));
    memcpy(bad, sat, sizeof bad);
    bad[1] = inf_value();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_pseudorange(&f, bad, IGI_R(1.0), &r));
    assert_result_untouched(&r);
    assert_unchanged();
}

/* Satellite at the user's own position: zero line of sight, both modes. */
static void test_pseudorange_zero_line_of_sight_is_err_geometry(void)
{
    igi_meas_result r;
    igi_real here[3];
    ft_sat_at((double)nav.lat_rad, (double)nav.lon_rad, (double)nav.alt_ft, 0.0, 0.0, 0.0, here);
    fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_GEOMETRY, igi_filter_pseudorange(&f, here, IGI_R(1.0), &r));
    assert_unchanged();
    cfg.linearization = IGI_LIN_LEGACY;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &nav));
    memcpy(&snap, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_GEOMETRY, igi_filter_pseudorange(&f, here, IGI_R(1.0), &r));
    assert_result_untouched(&r);
    assert_unchanged();
}

static void test_pseudorange_kernel_failure_changes_nothing(void)
{
    igi_meas_result r;
    f.ud[IGI_UD_IDX(IGI_ST_TU, IGI_ST_TU)] = IGI_R(0.0);
    memcpy(&snap, &f, sizeof f);
    fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NOT_POSDEF, igi_filter_pseudorange(&f, sat, IGI_R(1.0), &r));
    assert_result_untouched(&r);
    assert_state_unchanged();
}

/* A diverged best-estimate position (beyond the +-8 rad trig range). */
static void test_pseudorange_diverged_best_position_is_err_range(void)
{
    igi_meas_result r;
    f.x[IGI_ST_DLAT] = IGI_R(2.0e8);       /* ft of arc: ~9.6 rad */
    memcpy(&snap, &f, sizeof f);
    fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_pseudorange(&f, sat, IGI_R(1.0), &r));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_range_rate(&f, sat, satv, IGI_R(1.0), &r));
    assert_result_untouched(&r);
    assert_unchanged();
}

/* A non-finite state (legacy: prediction h.x) is reported, not processed. */
static void test_measurement_with_nonfinite_state_is_err_nonfinite(void)
{
    igi_meas_result r;
    cfg.linearization = IGI_LIN_LEGACY;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &nav));
    f.x[IGI_ST_TU] = nan_value();
    memcpy(&snap, &f, sizeof f);
    fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_pseudorange(&f, sat, IGI_R(1.0), &r));
    assert_result_untouched(&r);
    assert_unchanged();
}

static void test_range_rate_null_is_err_null(void)
{
    igi_meas_result r;
    fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_range_rate(NULL, sat, satv, IGI_R(1.0), &r));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_range_rate(&f, NULL, satv, IGI_R(1.0), &r));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_range_rate(&f, sat, NULL, IGI_R(1.0), &r));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_range_rate(&f, sat, satv, IGI_R(1.0), NULL));
    assert_result_untouched(&r);
    assert_unchanged();
}

static void test_range_rate_with_samples_pending_is_err_order(void)
{
    igi_meas_result r;
    add_one_sample();
    fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_range_rate(&f, sat, satv, IGI_R(1.0), &r));
    assert_result_untouched(&r);
    assert_unchanged();
}

static void test_range_rate_nonfinite_is_err_nonfinite(void)
{
    igi_meas_result r;
    igi_real bad[3];
    fill_result(&r);
    memcpy(bad, satv, sizeof bad);
    bad[0] = nan_value();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_range_rate(&f, sat, bad, IGI_R(1.0), &r));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_range_rate(&f, sat, satv, inf_value(), &r));
    assert_result_untouched(&r);
    assert_unchanged();
}

static void test_range_rate_zero_line_of_sight_is_err_geometry(void)
{
    igi_meas_result r;
    igi_real here[3];
    ft_sat_at((double)nav.lat_rad, (double)nav.lon_rad, (double)nav.alt_ft, 0.0, 0.0, 0.0, here);
    fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_GEOMETRY, igi_filter_range_rate(&f, here, satv, IGI_R(1.0), &r));
    assert_result_untouched(&r);
    assert_unchanged();
}

static void test_predict_errors(void)
{
    static igi_filter z;
    igi_real h[IGI_FILTER_MAX_STATES], zh = SENT, here[3], bad[3];
    memset(&z, 0, sizeof z);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_predict_pr(NULL, sat, h, &zh));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_predict_pr(&f, sat, NULL, &zh));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_predict_pr(&f, sat, h, NULL));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_predict_prr(&f, sat, NULL, h, &zh));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_predict_pr(&z, sat, h, &zh));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_predict_prr(&z, sat, satv, h, &zh));
    memcpy(bad, sat, sizeof bad);
    bad[2] = nan_value();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_predict_pr(&f, bad, h, &zh));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_predict_prr(&f, sat, bad, h, &zh));
    ft_sat_at((double)nav.lat_rad, (double)nav.lon_rad, (double)nav.alt_ft, 0.0, 0.0, 0.0, here);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_GEOMETRY, igi_filter_predict_pr(&f, here, h, &zh));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_GEOMETRY, igi_filter_predict_prr(&f, here, satv, h, &zh));
    TEST_ASSERT_TRUE(zh == SENT);
    assert_unchanged();
}

/* ---- readout -------------------------------------------------------------- */

static void test_get_estimate_errors(void)
{
    static igi_filter z;
    static igi_filter_estimate e, e0;
    memset(&z, 0, sizeof z);
    memset(&e, 0x5a, sizeof e);
    memcpy(&e0, &e, sizeof e);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_get_estimate(NULL, &e));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_get_estimate(&f, NULL));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_get_estimate(&z, &e));
    TEST_ASSERT_EQUAL_MEMORY(&e0, &e, sizeof e);
}

static void test_get_covariance_errors(void)
{
    static igi_filter z;
    static igi_real p[IGI_FILTER_MAX_STATES * IGI_FILTER_MAX_STATES];
    size_t i;
    memset(&z, 0, sizeof z);
    for (i = 0u; i < sizeof p / sizeof p[0]; ++i) {
        p[i] = SENT;
    }
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_get_covariance(NULL, p, 17u));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_get_covariance(&f, NULL, 17u));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_get_covariance(&z, p, 17u));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DIMENSION, igi_filter_get_covariance(&f, p, 16u));
    for (i = 0u; i < sizeof p / sizeof p[0]; ++i) {
        TEST_ASSERT_TRUE(p[i] == SENT);
    }
}

static void test_get_raw_errors(void)
{
    static igi_filter z;
    static igi_filter_raw r, r0;
    memset(&z, 0, sizeof z);
    memset(&r, 0x5a, sizeof r);
    memcpy(&r0, &r, sizeof r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_get_raw(NULL, &r));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_get_raw(&f, NULL));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_get_raw(&z, &r));
    TEST_ASSERT_EQUAL_MEMORY(&r0, &r, sizeof r);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_default_config_null_is_err_null);
    RUN_TEST(test_default_config_unknown_design_is_err_design_cfg_unchanged);
    RUN_TEST(test_design_states_errors);
    RUN_TEST(test_state_name_errors);
    RUN_TEST(test_init_null_arguments_are_err_null);
    RUN_TEST(test_init_unknown_design_is_err_design);
    RUN_TEST(test_init_nonfinite_config_is_err_nonfinite);
    RUN_TEST(test_init_nonpositive_sigma_is_err_not_positive);
    RUN_TEST(test_init_nonpositive_parameter_is_err_not_positive);
    RUN_TEST(test_init_negative_noise_or_gate_is_err_range);
    RUN_TEST(test_init_unknown_linearization_or_flag_is_err_range);
    RUN_TEST(test_init_nonfinite_nav_is_err_nonfinite);
    RUN_TEST(test_init_nav_out_of_range_is_err_range);
    RUN_TEST(test_ins_sample_null_is_err_null);
    RUN_TEST(test_ins_sample_before_init_is_err_order);
    RUN_TEST(test_ins_sample_nonfinite_field_is_err_nonfinite);
    RUN_TEST(test_ins_sample_nonpositive_dt_is_err_not_positive);
    RUN_TEST(test_ins_sample_too_long_dt_is_err_range);
    RUN_TEST(test_ins_sample_position_out_of_range_is_err_range);
    RUN_TEST(test_ins_sample_time_not_increasing_is_err_order);
    RUN_TEST(test_time_update_null_is_err_null);
    RUN_TEST(test_time_update_before_init_is_err_order);
    RUN_TEST(test_time_update_with_nothing_accumulated_is_err_order);
    RUN_TEST(test_time_update_kernel_failure_changes_nothing);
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
    RUN_TEST(test_predict_errors);
    RUN_TEST(test_get_estimate_errors);
    RUN_TEST(test_get_covariance_errors);
    RUN_TEST(test_get_raw_errors);
    return UNITY_END();
}
