/*
 * test_filter_transition.c -- the readouts of the cycle's transition and
 * process noise (igi_filter_get_transition, igi_filter_get_process_noise):
 * the Phi read before a time update is the one the update applies (x after
 * = Phi x before, report units), identity after init and after each time
 * update, the Q equals the last update's q_last scaled to report units, and
 * every error path (outputs untouched).
 */
#include <math.h>
#include <string.h>

#include "unity.h"
#include "igi_internal.h"
#include "filter_test_util.h"

#define N_MAX IGI_FILTER_MAX_STATES
#define UNTOUCHED IGI_R(-12345.0)

static igi_filter f;
static igi_nav_state nav;
static igi_real phi[N_MAX][N_MAX];

void setUp(void)
{
    ft_nav_default(&nav);
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, IGI_DESIGN_A, IGI_LIN_BEST_ESTIMATE, &nav));
}
void tearDown(void) {}

static void fill_untouched(igi_real *p, size_t n)
{
    size_t i;
    for (i = 0u; i < n; ++i) {
        p[i] = UNTOUCHED;
    }
}

static void assert_untouched(const igi_real *p, size_t n)
{
    size_t i;
    for (i = 0u; i < n; ++i) {
        TEST_ASSERT_TRUE(p[i] == UNTOUCHED);
    }
}

/* Feed n straight steps of dt, with a climb so that the vertical rows move. */
static void feed(igi_filter *flt, int n, double dt)
{
    int k;
    for (k = 0; k < n; ++k) {
        igi_ins_sample s;
        ft_step_straight(&nav, dt, &s);
        s.v_enu_fps[2] = IGI_R(20.0);
        s.dv_enu_fps[0] = IGI_R(0.5 * dt);
        s.dv_enu_fps[2] = IGI_R(32.2 * dt);
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_ins_sample(flt, &s));
    }
}

static void test_transition_after_init_is_identity(void)
{
    size_t i, j;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_transition(&f, &phi[0][0], N_MAX));
    for (i = 0u; i < f.n; ++i) {
        for (j = 0u; j < f.n; ++j) {
            TEST_ASSERT_TRUE(phi[i][j] == ((i == j) ? IGI_R(1.0) : IGI_R(0.0)));
        }
    }
}

/* x after the time update equals Phi x before, in report units, for every
 * design: |x_after - Phi x| <= FT_REL (|Phi| |x|) per row. */
static void check_phi_applies(igi_design d)
{
    static const double x_rep[N_MAX] = {2.0e-4, -1.5e-4, 800.0, 3.0, -2.0, 0.5,
                                        2.0e-4, -2.5e-4, 4.0e-4, 300.0, 5.0, 1.0e-8,
                                        -1.2e-8, 2.0e-8, 5.0e-3, 200.0, 0.01};
    igi_filter_estimate e;
    size_t i, j;
    ft_nav_default(&nav);
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, d, IGI_LIN_BEST_ESTIMATE, &nav));
    for (i = 0u; i < f.n; ++i) {
        /* design C's e_seff within its envelope of 10 */
        const double v = (d == IGI_DESIGN_C && i == IGI_ST_C_ESEFF) ? 0.02 : x_rep[i];
        f.x[i] = (igi_real)(v * (double)f.scale[i]);
    }
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &e));
    feed(&f, 50, 0.1);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_transition(&f, &phi[0][0], N_MAX));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_time_update(&f));
    {
        igi_filter_estimate a;
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &a));
        for (i = 0u; i < f.n; ++i) {
            double acc = 0.0, mag = 0.0;
            for (j = 0u; j < f.n; ++j) {
                acc += (double)phi[i][j] * (double)e.x[j];
                mag += fabs((double)phi[i][j] * (double)e.x[j]);
            }
            TEST_ASSERT_TRUE(fabs((double)a.x[i] - acc) <= 10.0 * FT_REL * mag + 1e-300);
        }
    }
    /* the update resets it */
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_transition(&f, &phi[0][0], N_MAX));
    TEST_ASSERT_TRUE(phi[IGI_ST_DH][IGI_ST_DVZ] == IGI_R(0.0));
    TEST_ASSERT_TRUE(phi[IGI_ST_DH][IGI_ST_DH] == IGI_R(1.0));
}

static void test_transition_is_what_the_time_update_applies_a(void)
{
    check_phi_applies(IGI_DESIGN_A);
}
static void test_transition_is_what_the_time_update_applies_b(void)
{
    check_phi_applies(IGI_DESIGN_B);
}
static void test_transition_is_what_the_time_update_applies_c(void)
{
    check_phi_applies(IGI_DESIGN_C);
}

/* Phi(dh, dvz) over 5 s is about 5 s (report units ft per ft/s), Phi(tu,
 * tru) the cycle's length less the Markov decay of tru, 5 (1 - 5 beta / 2)
 * = 4.99826 with beta = 1/7200 (Fig. 3-1): the scaling is the report's. */
static void test_transition_entries_in_report_units(void)
{
    feed(&f, 50, 0.1);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_transition(&f, &phi[0][0], N_MAX));
    TEST_ASSERT_DOUBLE_WITHIN(0.5, 5.0, (double)phi[IGI_ST_DH][IGI_ST_DVZ]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-4, 5.0 * (1.0 - 2.5 / 7200.0), (double)phi[IGI_ST_TU][IGI_ST_TRU]);
    TEST_ASSERT_TRUE(phi[IGI_ST_TRU][IGI_ST_TU] == IGI_R(0.0));
}

static void test_transition_leading_dimension_larger_than_n(void)
{
    igi_real big[N_MAX * (N_MAX + 3)];
    size_t i, j;
    fill_untouched(big, sizeof big / sizeof big[0]);
    feed(&f, 10, 0.1);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_transition(&f, &phi[0][0], N_MAX));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_transition(&f, big, N_MAX + 3u));
    for (i = 0u; i < f.n; ++i) {
        for (j = 0u; j < f.n; ++j) {
            TEST_ASSERT_TRUE(big[(i * (N_MAX + 3u)) + j] == phi[i][j]);
        }
        for (j = f.n; j < N_MAX + 3u; ++j) {
            TEST_ASSERT_TRUE(big[(i * (N_MAX + 3u)) + j] == UNTOUCHED);
        }
    }
}

static void test_process_noise_is_q_last_in_report_units(void)
{
    igi_real q[N_MAX];
    igi_filter_raw raw;
    size_t i;
    /* before the first time update: zeros */
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_process_noise(&f, q));
    for (i = 0u; i < N_MAX; ++i) {
        TEST_ASSERT_TRUE(q[i] == IGI_R(0.0));
    }
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_cycle_straight(&f, &nav, 50, 0.1));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_process_noise(&f, q));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_raw(&f, &raw));
    for (i = 0u; i < f.n; ++i) {
        const double want = (double)raw.q_last[i] / ((double)raw.scale[i] * (double)raw.scale[i]);
        TEST_ASSERT_TRUE(fabs((double)q[i] - want) <= 4.0 * FT_REL * fabs(want));
    }
    for (i = f.n; i < N_MAX; ++i) {
        TEST_ASSERT_TRUE(q[i] == IGI_R(0.0));
    }
    /* clock phase: N_tu dt = 1 ft^2/s x 5 s (Fig. 3-1), report units */
    TEST_ASSERT_DOUBLE_WITHIN(5.0 * FT_REL * 10.0, 5.0, (double)q[IGI_ST_TU]);
    /* positions carry no noise */
    TEST_ASSERT_TRUE(q[IGI_ST_DLAT] == IGI_R(0.0));
}

static void test_transition_errors_leave_output_untouched(void)
{
    igi_filter bad;
    fill_untouched(&phi[0][0], N_MAX * N_MAX);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_get_transition(NULL, &phi[0][0], N_MAX));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_get_transition(&f, NULL, N_MAX));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DIMENSION, igi_filter_get_transition(&f, &phi[0][0], f.n - 1u));
    memcpy(&bad, &f, sizeof bad);
    bad.magic = 0u;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_get_transition(&bad, &phi[0][0], N_MAX));
    memcpy(&bad, &f, sizeof bad);
    bad.phi_core[2][5] = (igi_real)INFINITY;   /* a struct overwritten since */
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NUMERIC, igi_filter_get_transition(&bad, &phi[0][0], N_MAX));
    assert_untouched(&phi[0][0], N_MAX * N_MAX);
}

static void test_process_noise_errors_leave_output_untouched(void)
{
    igi_filter bad;
    igi_real q[N_MAX];
    fill_untouched(q, N_MAX);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_get_process_noise(NULL, q));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_get_process_noise(&f, NULL));
    memcpy(&bad, &f, sizeof bad);
    bad.magic = 0u;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_get_process_noise(&bad, q));
    memcpy(&bad, &f, sizeof bad);
    bad.q_last[3] = (igi_real)NAN;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NUMERIC, igi_filter_get_process_noise(&bad, q));
    assert_untouched(q, N_MAX);
}

/* const readouts: the filter is not changed by either call. */
static void test_readouts_do_not_change_the_filter(void)
{
    static igi_filter snap;
    igi_real q[N_MAX];
    feed(&f, 20, 0.1);
    memcpy(&snap, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_transition(&f, &phi[0][0], N_MAX));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_process_noise(&f, q));
    TEST_ASSERT_EQUAL_MEMORY(&snap, &f, sizeof f);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_transition_after_init_is_identity);
    RUN_TEST(test_transition_is_what_the_time_update_applies_a);
    RUN_TEST(test_transition_is_what_the_time_update_applies_b);
    RUN_TEST(test_transition_is_what_the_time_update_applies_c);
    RUN_TEST(test_transition_entries_in_report_units);
    RUN_TEST(test_transition_leading_dimension_larger_than_n);
    RUN_TEST(test_process_noise_is_q_last_in_report_units);
    RUN_TEST(test_transition_errors_leave_output_untouched);
    RUN_TEST(test_process_noise_errors_leave_output_untouched);
    RUN_TEST(test_readouts_do_not_change_the_filter);
    return UNITY_END();
}
