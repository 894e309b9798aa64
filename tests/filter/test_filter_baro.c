/*
 * test_filter_baro.c -- igi_filter_baro_altitude and igi_filter_predict_baro
 * (filter_baro.c): the prediction z_hat = delta h_b(x) - delta h and its
 * gradient per design (A, D: e_po + h e_hsf; B: e_bh; C: h e_seff), the
 * update against a scalar Kalman update computed here by hand on a case
 * whose P is diagonal, the gate and the counters, every error status with
 * nothing changed, in the build's precision.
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

static void init_design(igi_design d)
{
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));
    cfg.design = d;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
}

void setUp(void)
{
    ft_nav_default(&nav);           /* h = 23335 ft */
    init_design(IGI_DESIGN_D);
}
void tearDown(void) {}

static void assert_unchanged(void)
{
    TEST_ASSERT_EQUAL_MEMORY(&snap, &f, sizeof f);
}

/* Set state i of f to v in report units. */
static void set_x(size_t i, double v)
{
    f.x[i] = (igi_real)(v * (double)f.scale[i]);
}

/* ---- prediction and gradient per design ------------------------------- */

static void check_prediction(igi_design d, const double h_exp[IGI_FILTER_MAX_STATES],
                             double z_exp)
{
    igi_real h[IGI_FILTER_MAX_STATES], zh = IGI_R(0.0);
    const double tol = IGI_REAL_IS_FLOAT ? 1.0e-5 : 1.0e-12;
    size_t i;
    (void)d;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_predict_baro(&f, h, &zh));
    for (i = 0u; i < IGI_FILTER_MAX_STATES; ++i) {
        TEST_ASSERT_DOUBLE_WITHIN(tol * (fabs(h_exp[i]) + 1.0), h_exp[i], (double)h[i]);
    }
    TEST_ASSERT_DOUBLE_WITHIN(tol * 1000.0, z_exp, (double)zh);
}

static void test_prediction_and_gradient_of_each_design(void)
{
    const double h = 23335.0;
    double he[IGI_FILTER_MAX_STATES];

    /* A: dhb = e_po + h e_hsf (Eq. 3-8); D: + c_sp v^2 (Eq. 2-6, v the 3-D
     * INS speed, 819 ft/s); D's ab_x, ab_y not in it */
    const double v2 = 819.0 * 819.0;
    const igi_design ad[2] = { IGI_DESIGN_A, IGI_DESIGN_D };
    size_t k;
    for (k = 0u; k < 2u; ++k) {
        init_design(ad[k]);
        set_x(IGI_ST_DH, 120.0);
        set_x(IGI_ST_A_EPO, 40.0);
        set_x(IGI_ST_A_EHSF, 0.002);
        set_x(IGI_ST_DVZ, 3.0);          /* not in the row */
        memset(he, 0, sizeof he);
        he[IGI_ST_DH] = -1.0;
        he[IGI_ST_A_EPO] = 1.0;
        he[IGI_ST_A_EHSF] = h;
        if (ad[k] == IGI_DESIGN_D) {
            set_x(IGI_ST_D_CSP, 1.0e-4);
            set_x(IGI_ST_D_ABX, 1.0e-3);
            set_x(IGI_ST_D_ABY, -2.0e-3);
            he[IGI_ST_D_CSP] = v2;
            check_prediction(ad[k], he, 40.0 + h * 0.002 + 1.0e-4 * v2 - 120.0);
        } else {
            check_prediction(ad[k], he, 40.0 + h * 0.002 - 120.0);
        }
    }
    /* B: dhb = e_bh (Eq. 3-14) */
    init_design(IGI_DESIGN_B);
    set_x(IGI_ST_DH, -50.0);
    set_x(IGI_ST_B_EBH, 300.0);
    memset(he, 0, sizeof he);
    he[IGI_ST_DH] = -1.0;
    he[IGI_ST_B_EBH] = 1.0;
    check_prediction(IGI_DESIGN_B, he, 350.0);
    /* C: dhb = h e_seff (Eq. 3-17) */
    init_design(IGI_DESIGN_C);
    set_x(IGI_ST_DH, 10.0);
    set_x(IGI_ST_C_ESEFF, 0.01);
    memset(he, 0, sizeof he);
    he[IGI_ST_DH] = -1.0;
    he[IGI_ST_C_ESEFF] = h;
    check_prediction(IGI_DESIGN_C, he, h * 0.01 - 10.0);
}

/* ---- the update against a hand-computed Kalman update ----------------- */

/* Design B at init: P diagonal, so the measurement h = [-1 at dh, 1 at
 * e_bh] touches two states only:
 *   s = P_dh + P_bh + r,  K = [-P_dh, P_bh] / s,  x+ = K nu,
 *   P+_dh = P_dh - P_dh^2 / s,  P+_bh = P_bh - P_bh^2 / s,
 *   P+(dh, bh) = P_dh P_bh / s. */
static void test_update_equals_hand_computed_scalar_kalman_update(void)
{
    igi_meas_result r;
    igi_filter_estimate e;
    static igi_real p[IGI_FILTER_MAX_STATES * IGI_FILTER_MAX_STATES];
    const double h0 = 23335.0;
    const double p_dh = 1500.0 * 1500.0;
    const double p_bh = 500.0 * 500.0 + (0.03 * h0) * (0.03 * h0);
    const double rr = 10.0 * 10.0, z = 250.0;
    const double s = p_dh + p_bh + rr;
    const double rel = IGI_REAL_IS_FLOAT ? 2.0e-6 : 1.0e-12;
    const size_t ld = IGI_FILTER_MAX_STATES;
    init_design(IGI_DESIGN_B);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_baro_altitude(&f, FT_NOW(&f), (igi_real)z, &r));
    TEST_ASSERT_EQUAL_INT(1, r.accepted);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 0.0, (double)r.predicted);
    TEST_ASSERT_DOUBLE_WITHIN(rel * z, z, (double)r.residual);
    TEST_ASSERT_DOUBLE_WITHIN(rel * s, s, (double)r.innov_var);
    TEST_ASSERT_DOUBLE_WITHIN(rel, z / sqrt(s), (double)r.norm_innov);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &e));
    TEST_ASSERT_DOUBLE_WITHIN(rel * 200.0, -p_dh / s * z, (double)e.x[IGI_ST_DH]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * 200.0, p_bh / s * z, (double)e.x[IGI_ST_B_EBH]);
    TEST_ASSERT_TRUE(e.x[IGI_ST_DVZ] == IGI_R(0.0));
    TEST_ASSERT_EQUAL_UINT32(1u, e.n_accepted);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_covariance(&f, p, ld));
    TEST_ASSERT_DOUBLE_WITHIN(rel * p_dh, p_dh - p_dh * p_dh / s,
                              (double)p[IGI_ST_DH * ld + IGI_ST_DH]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * p_bh, p_bh - p_bh * p_bh / s,
                              (double)p[IGI_ST_B_EBH * ld + IGI_ST_B_EBH]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * p_dh, p_dh * p_bh / s,
                              (double)p[IGI_ST_DH * ld + IGI_ST_B_EBH]);
    /* the other states untouched */
    TEST_ASSERT_DOUBLE_WITHIN(rel * 25.0, 25.0, (double)p[IGI_ST_DVE * ld + IGI_ST_DVE]);
}

/* D after a cycle: the baro measurement moves e_po against dh, and the
 * accepted update reduces the variance of dh. */
static void test_design_d_update_reduces_dh_variance_and_counts(void)
{
    igi_meas_result r;
    igi_filter_estimate e0, e1;
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_cycle_straight(&f, &nav, 50, 0.1));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &e0));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_baro_altitude(&f, FT_NOW(&f), IGI_R(-80.0), &r));
    TEST_ASSERT_EQUAL_INT(1, r.accepted);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &e1));
    TEST_ASSERT_TRUE(e1.sigma[IGI_ST_DH] < e0.sigma[IGI_ST_DH]);
    TEST_ASSERT_TRUE(e1.x[IGI_ST_DH] > IGI_R(0.0));       /* z = dhb - dh < 0 */
    TEST_ASSERT_TRUE(e1.x[IGI_ST_D_EPO] < IGI_R(0.0));
    TEST_ASSERT_EQUAL_UINT32(e0.n_accepted + 1u, e1.n_accepted);
    TEST_ASSERT_EQUAL_UINT32(e0.n_rejected, e1.n_rejected);
}

/* ---- gate and counters ------------------------------------------------- */

static void test_gate_rejects_counts_and_changes_only_the_counter(void)
{
    igi_meas_result r;
    const double s = 1500.0 * 1500.0 + 500.0 * 500.0 + 0.03 * 0.03 * 23335.0 * 23335.0
                     + (1.54e-4 * 819.0 * 819.0) * (1.54e-4 * 819.0 * 819.0) + 100.0;
    cfg.gate_sigma = IGI_R(3.0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    memcpy(&snap, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(IGI_OK,
                          igi_filter_baro_altitude(&f, FT_NOW(&f), (igi_real)(4.0 * sqrt(s)), &r));
    TEST_ASSERT_EQUAL_INT(0, r.accepted);
    TEST_ASSERT_DOUBLE_WITHIN(1e-3, 4.0, (double)r.norm_innov);
    TEST_ASSERT_EQUAL_UINT32(1u, f.n_rejected);
    TEST_ASSERT_EQUAL_UINT32(0u, f.n_accepted);
    snap.n_rejected = 1u;
    TEST_ASSERT_EQUAL_MEMORY(snap.x, f.x, sizeof f.x);
    TEST_ASSERT_EQUAL_MEMORY(snap.ud, f.ud, sizeof f.ud);
    /* inside the gate: accepted, counted */
    TEST_ASSERT_EQUAL_INT(IGI_OK,
                          igi_filter_baro_altitude(&f, FT_NOW(&f), (igi_real)(2.0 * sqrt(s)), &r));
    TEST_ASSERT_EQUAL_INT(1, r.accepted);
    TEST_ASSERT_EQUAL_UINT32(1u, f.n_accepted);
    TEST_ASSERT_EQUAL_UINT32(1u, f.n_rejected);
}

/* ---- error paths: status, nothing changed ------------------------------ */

static void expect_error(igi_status st, int64_t t_us, igi_real z)
{
    igi_meas_result r;
    memcpy(&snap, &f, sizeof f);
    ft_fill_result(&r);
    TEST_ASSERT_EQUAL_INT(st, igi_filter_baro_altitude(&f, t_us, z, &r));
    ft_assert_result_untouched(&r);
    assert_unchanged();
}

static void test_null_is_err_null(void)
{
    igi_meas_result r;
    igi_real h[IGI_FILTER_MAX_STATES], zh;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_baro_altitude(NULL, 0, IGI_R(1.0), &r));
    memcpy(&snap, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_baro_altitude(&f, FT_NOW(&f), IGI_R(1.0),
                                                                 NULL));
    assert_unchanged();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_predict_baro(NULL, h, &zh));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_predict_baro(&f, NULL, &zh));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_predict_baro(&f, h, NULL));
}

static void test_not_initialized_or_step_pending_is_err_order(void)
{
    static igi_filter z, z0;
    igi_meas_result r;
    igi_ins_sample s;
    igi_real h[IGI_FILTER_MAX_STATES], zh = IGI_R(7.0);
    memset(&z, 0, sizeof z);
    memcpy(&z0, &z, sizeof z);
    ft_fill_result(&r);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_baro_altitude(&z, 0, IGI_R(1.0), &r));
    ft_assert_result_untouched(&r);
    TEST_ASSERT_EQUAL_MEMORY(&z0, &z, sizeof z);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_predict_baro(&z, h, &zh));
    ft_step_straight(&nav, 0.1, &s);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_ins_sample(&f, &s));
    expect_error(IGI_ERR_ORDER, FT_NOW(&f), IGI_R(1.0));
    ft_fill_reals(h, IGI_FILTER_MAX_STATES);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_predict_baro(&f, h, &zh));
    ft_assert_reals_untouched(h, IGI_FILTER_MAX_STATES);
    TEST_ASSERT_TRUE(zh == IGI_R(7.0));
}

static void test_time_tag_not_the_filters_is_err_time(void)
{
    expect_error(IGI_ERR_TIME, FT_NOW(&f) + 1, IGI_R(1.0));
    expect_error(IGI_ERR_TIME, FT_NOW(&f) - 100000, IGI_R(1.0));
}

static void test_nonfinite_reading_or_prediction_is_err_nonfinite(void)
{
    igi_real h[IGI_FILTER_MAX_STATES], zh = IGI_R(7.0);
    expect_error(IGI_ERR_NONFINITE, FT_NOW(&f), ft_nan());
    expect_error(IGI_ERR_NONFINITE, FT_NOW(&f), ft_inf());
    expect_error(IGI_ERR_NONFINITE, FT_NOW(&f), -ft_inf());
    f.x[IGI_ST_D_EPO] = ft_nan();          /* a diverged state */
    expect_error(IGI_ERR_NONFINITE, FT_NOW(&f), IGI_R(1.0));
    ft_fill_reals(h, IGI_FILTER_MAX_STATES);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_filter_predict_baro(&f, h, &zh));
    ft_assert_reals_untouched(h, IGI_FILTER_MAX_STATES);
    TEST_ASSERT_TRUE(zh == IGI_R(7.0));
}

/* Residual beyond IGI_FILTER_MAX_ABS_BARO_RESID_FT (gate on or off: not
 * counted), and an update whose dh would leave the 1e5-ft envelope. */
static void test_residual_or_resulting_state_outside_envelope_is_err_envelope(void)
{
    expect_error(IGI_ERR_ENVELOPE, FT_NOW(&f), IGI_R(2.0) * IGI_FILTER_MAX_ABS_BARO_RESID_FT);
    cfg.gate_sigma = IGI_R(3.0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    expect_error(IGI_ERR_ENVELOPE, FT_NOW(&f), -IGI_R(2.0) * IGI_FILTER_MAX_ABS_BARO_RESID_FT);
    cfg.gate_sigma = IGI_R(0.0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    /* K_dh ~ -0.6: a 5e6-ft residual moves dh by ~3e6 ft */
    expect_error(IGI_ERR_ENVELOPE, FT_NOW(&f), IGI_R(5.0e6));
}

static void test_kernel_breakdown_is_err_not_posdef_or_numeric(void)
{
    f.ud[IGI_UD_IDX(IGI_ST_D_EPO, IGI_ST_D_EPO)] = IGI_R(0.0);
    expect_error(IGI_ERR_NOT_POSDEF, FT_NOW(&f), IGI_R(1.0));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    f.ud[IGI_UD_IDX(IGI_ST_DH, IGI_ST_D_EHSF)] = IGI_R(4.0) * IGI_SQRT(IGI_REAL_MAX);
    expect_error(IGI_ERR_NUMERIC, FT_NOW(&f), IGI_R(1.0));
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_prediction_and_gradient_of_each_design);
    RUN_TEST(test_update_equals_hand_computed_scalar_kalman_update);
    RUN_TEST(test_design_d_update_reduces_dh_variance_and_counts);
    RUN_TEST(test_gate_rejects_counts_and_changes_only_the_counter);
    RUN_TEST(test_null_is_err_null);
    RUN_TEST(test_not_initialized_or_step_pending_is_err_order);
    RUN_TEST(test_time_tag_not_the_filters_is_err_time);
    RUN_TEST(test_nonfinite_reading_or_prediction_is_err_nonfinite);
    RUN_TEST(test_residual_or_resulting_state_outside_envelope_is_err_envelope);
    RUN_TEST(test_kernel_breakdown_is_err_not_posdef_or_numeric);
    return UNITY_END();
}
