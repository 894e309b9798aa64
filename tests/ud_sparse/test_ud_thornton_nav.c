/*
 * test_ud_thornton_nav.c -- igi__ud_thornton_nav (filter_thornton.c), the
 * Thornton time update specialised to the navigation filter's structured
 * Phi (igi/filter.h: phi_core, phi_diag, phi_tu_tru), against the generic
 * igi_ud_thornton_sel_stage on the same Phi written out dense.
 *
 * The kernel claims the generic kernel's results bit for bit (every term
 * it leaves out or adds is an exact zero, every sum keeps the dense
 * order), and the generic kernel's error codes in its order.  So each
 * case here compares the staged factors with memcmp, and each error case
 * the status, on randomized inputs of the filter's structure: core rows
 * 0..8 and delta a_z with zero tu and tru columns and a zero longitude
 * column (but for Phi(0, 0)), diagonal rows for the other states (the
 * drifts and tu exactly 1), Phi(tu, tru); noise on the states from dve on,
 * some of it zero (left out of the selection, as filter_tu.c does).
 */
#include "unity.h"

#include <math.h>
#include <string.h>

#include "igi/filter.h"
#include "ud_internal.h"

#define NC IGI_FILTER_PHI_CORE_ROWS
#define NS IGI_FILTER_MAX_STATES

static igi_ud_work g_work;
static igi_ud_work g_work_ref;
static igi_real g_ud[IGI_UD_MAX_LEN];
static igi_real g_ud_snap[IGI_UD_MAX_LEN];
static igi_real g_core[NC][NS];
static igi_real g_diag[NS];
static igi_real g_tu_tru;
static igi_real g_dense[IGI_MAX_STATES][IGI_MAX_STATES];
static size_t g_sel[IGI_MAX_NOISE];
static igi_real g_q[IGI_MAX_NOISE];
static size_t g_p;

/* Deterministic uniform numbers in [-1, 1). */
static unsigned long g_lcg;
static igi_real uniform(void)
{
    g_lcg = (g_lcg * 1103515245UL + 12345UL) & 0x7fffffffUL;
    return (igi_real)((double)g_lcg / 1073741824.0 - 1.0);
}

/* One value in eight an exact zero (the kernel must treat those as the
 * generic one, which skips them). */
static igi_real sparse_uniform(void)
{
    const igi_real z = uniform();
    return (uniform() < IGI_R(-0.75)) ? IGI_R(0.0) : z;
}

static size_t state_of_core_row(size_t r)
{
    return (r + 1U < (size_t)NC) ? r : (size_t)IGI_ST_DAZ;
}

static int is_core_state(size_t i)
{
    return (i <= (size_t)IGI_ST_EPS_Z) || (i == (size_t)IGI_ST_DAZ);
}

/* Factors of a random SPD P0 = B B^T / n + I / 2, U then sparsified a
 * little (still valid factors). */
static void make_ud(size_t n)
{
    igi_real b[IGI_MAX_STATES][IGI_MAX_STATES];
    static igi_real p0[IGI_MAX_STATES][IGI_MAX_STATES];
    size_t i;
    size_t j;
    size_t k;
    for (i = 0U; i < n; ++i) {
        for (j = 0U; j < n; ++j) {
            b[i][j] = uniform();
        }
    }
    for (i = 0U; i < n; ++i) {
        for (j = 0U; j < n; ++j) {
            igi_real s = (i == j) ? IGI_R(0.5) : IGI_R(0.0);
            for (k = 0U; k < n; ++k) {
                s += b[i][k] * b[j][k] / (igi_real)n;
            }
            p0[i][j] = s;
        }
    }
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_factor(n, &p0[0][0], IGI_MAX_STATES, g_ud));
    for (j = 1U; j < n; ++j) {
        for (i = 0U; i < j; ++i) {
            if (uniform() < IGI_R(-0.8)) {
                g_ud[IGI_UD_IDX(i, j)] = IGI_R(0.0);
            }
        }
    }
}

/* A structured Phi of the filter's shape for n states, and its dense
 * form (as igi__phi_expand writes it). */
static void make_phi(size_t n)
{
    size_t r;
    size_t i;
    size_t j;
    memset(g_core, 0, sizeof g_core);
    memset(g_diag, 0, sizeof g_diag);
    for (r = 0U; r < (size_t)NC; ++r) {
        const size_t s = state_of_core_row(r);
        for (j = 1U; j < n; ++j) {
            if ((j != (size_t)IGI_ST_TU) && (j != (size_t)IGI_ST_TRU)) {
                g_core[r][j] = IGI_R(0.2) * sparse_uniform();
            }
        }
        g_core[r][s] = IGI_R(1.0) + IGI_R(0.05) * uniform();
    }
    for (i = 0U; i < n; ++i) {
        if (!is_core_state(i)) {
            g_diag[i] = IGI_R(0.75) + IGI_R(0.25) * uniform();
        }
    }
    g_diag[IGI_ST_TU] = IGI_R(1.0);
    g_diag[IGI_ST_DXF] = IGI_R(1.0);
    g_diag[IGI_ST_DYF] = IGI_R(1.0);
    g_diag[IGI_ST_DZF] = IGI_R(1.0);
    g_tu_tru = IGI_R(5.0) * uniform();
    memset(g_dense, 0, sizeof g_dense);
    for (r = 0U; r < (size_t)NC; ++r) {
        for (j = 0U; j < n; ++j) {
            g_dense[state_of_core_row(r)][j] = g_core[r][j];
        }
    }
    for (i = 0U; i < n; ++i) {
        if (!is_core_state(i)) {
            g_dense[i][i] = g_diag[i];
        }
    }
    g_dense[IGI_ST_TU][IGI_ST_TRU] = g_tu_tru;
}

/* Noise on the states from dve on (positions have none); about one in
 * six zero, left out as filter_tu.c leaves it out. */
static void make_q(size_t n)
{
    size_t i;
    g_p = 0U;
    for (i = (size_t)IGI_ST_DVE; i < n; ++i) {
        if (uniform() > IGI_R(-0.66)) {
            g_sel[g_p] = i;
            g_q[g_p] = IGI_R(0.01) + IGI_R(0.25) * (uniform() + IGI_R(1.0));
            ++g_p;
        }
    }
}

static void make_case(size_t n, unsigned long seed)
{
    g_lcg = seed;
    make_ud(n);
    make_phi(n);
    make_q(n);
    memcpy(g_ud_snap, g_ud, sizeof g_ud);
}

static igi_status run_nav(size_t n)
{
    memset(&g_work, 0xff, sizeof g_work);    /* NaN everywhere: nothing stale is read */
    return igi__ud_thornton_nav(n, g_ud, &g_core[0][0], g_diag, g_tu_tru, g_p, g_sel,
                                g_q, &g_work);
}

static igi_status run_ref(size_t n)
{
    return igi_ud_thornton_sel_stage(n, g_ud, &g_dense[0][0], IGI_MAX_STATES, g_p, g_sel,
                                     g_q, &g_work_ref);
}

void setUp(void)
{
    memset(&g_work, 0, sizeof g_work);
    memset(&g_work_ref, 0, sizeof g_work_ref);
}

void tearDown(void) {}

/* n = 19 (design D), 17 (design A), 16 (B and C: one altimeter state),
 * 15 (none). */
static void check_random_cases(size_t n, unsigned long seed0)
{
    unsigned long c;
    for (c = 0UL; c < 60UL; ++c) {
        make_case(n, seed0 + 7919UL * c);
        TEST_ASSERT_EQUAL_INT(IGI_OK, run_ref(n));
        TEST_ASSERT_EQUAL_INT(IGI_OK, run_nav(n));
        TEST_ASSERT_EQUAL_MEMORY(g_work_ref.ud, g_work.ud, IGI_UD_LEN(n) * sizeof(igi_real));
        TEST_ASSERT_EQUAL_MEMORY(g_ud_snap, g_ud, sizeof g_ud);
    }
}

static void test_design_d_structure_equals_generic_kernel_bit_for_bit(void)
{
    check_random_cases(19U, 2026UL);
}

static void test_design_a_structure_equals_generic_kernel_bit_for_bit(void)
{
    check_random_cases(17U, 1977UL);
}

static void test_design_b_c_structure_equals_generic_kernel_bit_for_bit(void)
{
    check_random_cases(16U, 208UL);
}

static void test_fifteen_states_equal_generic_kernel_bit_for_bit(void)
{
    check_random_cases(15U, 77UL);
}

/* Every noise present, and none at all. */
static void test_full_and_empty_noise_selection_equal_generic_kernel(void)
{
    size_t i;
    make_case(17U, 4242UL);
    g_p = 0U;
    for (i = (size_t)IGI_ST_DVE; i < 17U; ++i) {
        g_sel[g_p] = i;
        g_q[g_p] = IGI_R(0.125);
        ++g_p;
    }
    TEST_ASSERT_EQUAL_INT(IGI_OK, run_ref(17U));
    TEST_ASSERT_EQUAL_INT(IGI_OK, run_nav(17U));
    TEST_ASSERT_EQUAL_MEMORY(g_work_ref.ud, g_work.ud, IGI_UD_LEN(17U) * sizeof(igi_real));
    g_p = 0U;
    TEST_ASSERT_EQUAL_INT(IGI_OK, run_ref(17U));
    TEST_ASSERT_EQUAL_INT(IGI_OK, run_nav(17U));
    TEST_ASSERT_EQUAL_MEMORY(g_work_ref.ud, g_work.ud, IGI_UD_LEN(17U) * sizeof(igi_real));
}

/* Phi = I and U = I (the first cycle's shape): zeros everywhere. */
static void test_identity_phi_and_factors_equal_generic_kernel(void)
{
    size_t i;
    size_t r;
    make_case(17U, 99UL);
    memset(g_ud, 0, sizeof g_ud);
    for (i = 0U; i < 17U; ++i) {
        g_ud[IGI_UD_IDX(i, i)] = IGI_R(1.0) + (igi_real)i;
    }
    memset(g_core, 0, sizeof g_core);
    memset(g_dense, 0, sizeof g_dense);
    for (r = 0U; r < (size_t)NC; ++r) {
        g_core[r][state_of_core_row(r)] = IGI_R(1.0);
    }
    for (i = 0U; i < 17U; ++i) {
        g_diag[i] = is_core_state(i) ? IGI_R(0.0) : IGI_R(1.0);
        g_dense[i][i] = IGI_R(1.0);
    }
    g_tu_tru = IGI_R(0.0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, run_ref(17U));
    TEST_ASSERT_EQUAL_INT(IGI_OK, run_nav(17U));
    TEST_ASSERT_EQUAL_MEMORY(g_work_ref.ud, g_work.ud, IGI_UD_LEN(17U) * sizeof(igi_real));
}

/* ---- error paths: the generic kernel's code, ud untouched ------------- */

static void expect_same_error(size_t n, igi_status code)
{
    TEST_ASSERT_EQUAL_INT(code, run_ref(n));
    TEST_ASSERT_EQUAL_INT(code, run_nav(n));
    TEST_ASSERT_EQUAL_MEMORY(g_ud_snap, g_ud, sizeof g_ud);
}

static void test_state_count_outside_filter_range_is_err_dimension(void)
{
    make_case(17U, 5UL);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DIMENSION, run_nav(14U));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DIMENSION, run_nav((size_t)IGI_FILTER_MAX_STATES + 1U));
    g_p = 18U;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DIMENSION, run_nav(17U));
}

static void test_nan_in_a_core_row_is_err_nonfinite(void)
{
    make_case(17U, 6UL);
    g_core[3][12] = (igi_real)NAN;
    g_dense[3][12] = g_core[3][12];
    expect_same_error(17U, IGI_ERR_NONFINITE);
}

static void test_inf_in_the_delta_az_row_is_err_nonfinite(void)
{
    make_case(16U, 7UL);
    g_core[NC - 1U][1] = (igi_real)INFINITY;
    g_dense[IGI_ST_DAZ][1] = g_core[NC - 1U][1];
    expect_same_error(16U, IGI_ERR_NONFINITE);
}

static void test_nan_on_the_diagonal_or_in_phi_tu_tru_is_err_nonfinite(void)
{
    make_case(17U, 8UL);
    g_diag[IGI_ST_A_EHSF] = (igi_real)NAN;
    g_dense[IGI_ST_A_EHSF][IGI_ST_A_EHSF] = g_diag[IGI_ST_A_EHSF];
    expect_same_error(17U, IGI_ERR_NONFINITE);
    make_case(17U, 9UL);
    g_tu_tru = -(igi_real)INFINITY;
    g_dense[IGI_ST_TU][IGI_ST_TRU] = g_tu_tru;
    expect_same_error(17U, IGI_ERR_NONFINITE);
}

/* A non-finite U element in each kind of row it can be read by: a core
 * state's, longitude's, tu's, tru's, a drift's, an altimeter state's. */
static void test_nonfinite_u_element_is_err_nonfinite(void)
{
    static const size_t rows[] = { 0U, 4U, 9U, 10U, 12U, 14U, 15U };
    size_t t;
    for (t = 0U; t < sizeof rows / sizeof rows[0]; ++t) {
        make_case(17U, 10UL + t);
        g_ud[IGI_UD_IDX(rows[t], 16U)] = (t % 2U == 0U) ? (igi_real)NAN : (igi_real)INFINITY;
        memcpy(g_ud_snap, g_ud, sizeof g_ud);
        expect_same_error(17U, IGI_ERR_NONFINITE);
    }
}

/* NaN D, D <= 0, and D <= 0 with a NaN elsewhere (non-finite first). */
static void test_bad_d_gives_the_generic_kernels_code(void)
{
    make_case(17U, 20UL);
    g_ud[IGI_UD_IDX(5U, 5U)] = (igi_real)NAN;
    memcpy(g_ud_snap, g_ud, sizeof g_ud);
    expect_same_error(17U, IGI_ERR_NONFINITE);
    make_case(17U, 21UL);
    g_ud[IGI_UD_IDX(11U, 11U)] = IGI_R(0.0);
    memcpy(g_ud_snap, g_ud, sizeof g_ud);
    expect_same_error(17U, IGI_ERR_NOT_POSDEF);
    make_case(17U, 22UL);
    g_ud[IGI_UD_IDX(2U, 2U)] = IGI_R(-1.0);
    g_ud[IGI_UD_IDX(1U, 7U)] = (igi_real)NAN;
    memcpy(g_ud_snap, g_ud, sizeof g_ud);
    expect_same_error(17U, IGI_ERR_NONFINITE);
    make_case(16U, 23UL);
    g_ud[IGI_UD_IDX(15U, 15U)] = (igi_real)INFINITY;
    memcpy(g_ud_snap, g_ud, sizeof g_ud);
    expect_same_error(16U, IGI_ERR_NONFINITE);
}

/* A finite U element whose row norm overflows: breakdown, not a bad
 * input. */
static void test_row_norm_overflow_is_err_numeric(void)
{
    make_case(17U, 30UL);
    g_ud[IGI_UD_IDX(IGI_ST_TU, IGI_ST_TRU)] = IGI_R(4.0) * (igi_real)sqrt((double)IGI_REAL_MAX);
    memcpy(g_ud_snap, g_ud, sizeof g_ud);
    expect_same_error(17U, IGI_ERR_NUMERIC);
}

/* Two equal core rows and no noise on them: the predicted P is singular. */
static void test_singular_prediction_is_err_numeric(void)
{
    size_t j;
    make_case(17U, 31UL);
    for (j = 0U; j < NS; ++j) {
        g_core[1][j] = g_core[2][j];
        g_dense[1][j] = g_dense[2][j];
    }
    g_p = 0U;
    expect_same_error(17U, IGI_ERR_NUMERIC);
}

/* ---- through the filter: a non-finite Phi or U refused, nothing changed - */

static igi_filter g_f;
static igi_filter g_f_snap;
static igi_filter_scratch g_scratch;

/* A design A filter one 0.1-s INS step into its first cycle (east at 819
 * ft/s, 23335 ft, 42.5 deg N, spherical-earth step of the position). */
static void filter_one_step(void)
{
    igi_filter_config cfg;
    igi_nav_state nav;
    igi_ins_sample s;
    const double lat = 42.5 * 3.14159265358979323846 / 180.0;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));
    nav.t_us = 0;
    nav.lat_rad = (igi_real)lat;
    nav.lon_rad = (igi_real)(-71.0 * 3.14159265358979323846 / 180.0);
    nav.alt_ft = IGI_R(23335.0);
    nav.v_enu_fps[0] = IGI_R(819.0);
    nav.v_enu_fps[1] = IGI_R(0.0);
    nav.v_enu_fps[2] = IGI_R(0.0);
    nav.wander_rad = IGI_R(0.0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&g_f, &cfg, &nav, &g_scratch));
    s.t_us = 100000;
    s.dt_s = IGI_R(0.1);
    s.lat_rad = nav.lat_rad;
    s.lon_rad = (igi_real)((double)nav.lon_rad
                           + 81.9 / ((20925646.3 + 23335.0) * cos(lat)));
    s.alt_ft = nav.alt_ft;
    s.v_enu_fps[0] = nav.v_enu_fps[0];
    s.v_enu_fps[1] = IGI_R(0.0);
    s.v_enu_fps[2] = IGI_R(0.0);
    s.dv_enu_fps[0] = IGI_R(0.0);
    s.dv_enu_fps[1] = IGI_R(0.0);
    s.dv_enu_fps[2] = IGI_R(3.2174);
    s.wander_rad = IGI_R(0.0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_ins_sample(&g_f, &s));
}

static void expect_time_update_refused(igi_status code)
{
    memcpy(&g_f_snap, &g_f, sizeof g_f);
    TEST_ASSERT_EQUAL_INT(code, igi_filter_time_update(&g_f));
    TEST_ASSERT_EQUAL_MEMORY(&g_f_snap, &g_f, sizeof g_f);
}

static void test_filter_time_update_refuses_nonfinite_u_and_changes_nothing(void)
{
    filter_one_step();
    g_f.ud[IGI_UD_IDX(IGI_ST_DVE, IGI_ST_EPS_Z)] = (igi_real)NAN;
    expect_time_update_refused(IGI_ERR_NONFINITE);
}

/* x = Phi x reads every entry of the structured Phi that the kernel reads,
 * so a non-finite one makes x non-finite first: refused as outside the
 * envelope (x is checked before Thornton runs, as it was with the dense
 * Phi). */
static void test_filter_time_update_refuses_nonfinite_phi_and_changes_nothing(void)
{
    filter_one_step();
    g_f.phi_core[IGI_ST_DH][IGI_ST_DVZ] = (igi_real)NAN;
    expect_time_update_refused(IGI_ERR_ENVELOPE);
    filter_one_step();
    g_f.phi_diag[IGI_ST_TRU] = (igi_real)INFINITY;
    expect_time_update_refused(IGI_ERR_ENVELOPE);
    filter_one_step();
    g_f.phi_tu_tru = (igi_real)NAN;
    expect_time_update_refused(IGI_ERR_ENVELOPE);
}

/* The same filter with nothing corrupted: the time update goes through. */
static void test_filter_time_update_of_the_uncorrupted_step_is_ok(void)
{
    filter_one_step();
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_time_update(&g_f));
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_design_d_structure_equals_generic_kernel_bit_for_bit);
    RUN_TEST(test_design_a_structure_equals_generic_kernel_bit_for_bit);
    RUN_TEST(test_design_b_c_structure_equals_generic_kernel_bit_for_bit);
    RUN_TEST(test_fifteen_states_equal_generic_kernel_bit_for_bit);
    RUN_TEST(test_full_and_empty_noise_selection_equal_generic_kernel);
    RUN_TEST(test_identity_phi_and_factors_equal_generic_kernel);
    RUN_TEST(test_state_count_outside_filter_range_is_err_dimension);
    RUN_TEST(test_nan_in_a_core_row_is_err_nonfinite);
    RUN_TEST(test_inf_in_the_delta_az_row_is_err_nonfinite);
    RUN_TEST(test_nan_on_the_diagonal_or_in_phi_tu_tru_is_err_nonfinite);
    RUN_TEST(test_nonfinite_u_element_is_err_nonfinite);
    RUN_TEST(test_bad_d_gives_the_generic_kernels_code);
    RUN_TEST(test_row_norm_overflow_is_err_numeric);
    RUN_TEST(test_singular_prediction_is_err_numeric);
    RUN_TEST(test_filter_time_update_refuses_nonfinite_u_and_changes_nothing);
    RUN_TEST(test_filter_time_update_refuses_nonfinite_phi_and_changes_nothing);
    RUN_TEST(test_filter_time_update_of_the_uncorrupted_step_is_ok);
    return UNITY_END();
}
