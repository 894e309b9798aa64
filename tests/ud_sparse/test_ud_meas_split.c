/*
 * test_ud_meas_split.c -- the filter's two-step Bierman update
 * (firmware/src/ud_internal.h): igi_ud_meas_prepare (the innovation
 * variance, for the gate) then igi_ud_meas_commit (the update), with one
 * validation and one projection between them.
 *
 * The pair must compute exactly what igi_ud_innovation followed by
 * igi_ud_bierman computes (same operations, so the comparison is bytewise),
 * and every error must leave every output as it was.  prepare checks h, r
 * and the D elements directly; a non-finite U element must come out as
 * IGI_ERR_NUMERIC through s (it enters f_j = h_j + sum U_ij h_i, and
 * 0 * inf is NaN).
 */
#include "unity.h"

#include <math.h>
#include <string.h>

#include "igi/ud.h"
#include "ud_internal.h"
#include "ud_test_util.h"

#define NS 17U
#define NAN_ ((igi_real)NAN)
#define INF_ ((igi_real)INFINITY)

static igi_ud_work g_work;
static igi_real g_ud[IGI_UD_MAX_LEN];
static igi_real g_h[IGI_MAX_STATES];
static const igi_real g_r = IGI_R(0.25);
static const igi_real g_res = IGI_R(1.5);

/* Outputs and their snapshots. */
static igi_real g_ud_snap[IGI_UD_MAX_LEN];
static igi_real g_dx[IGI_MAX_STATES], g_dx_snap[IGI_MAX_STATES];
static igi_real g_s, g_s_snap;

static unsigned long g_lcg;
static igi_real uniform(void)
{
    g_lcg = (g_lcg * 1103515245UL + 12345UL) & 0x7fffffffUL;
    return (igi_real)((double)g_lcg / 1073741824.0 - 1.0);
}

/* Factors with a dense U and D in [0.5, 1.5); a dense h with two zeros
 * (as a measurement gradient has). */
void setUp(void)
{
    size_t i, j;
    g_lcg = 4711UL;
    for (j = 0U; j < NS; ++j) {
        for (i = 0U; i < j; ++i) {
            g_ud[IGI_UD_IDX(i, j)] = IGI_R(0.5) * uniform();
        }
        g_ud[IGI_UD_IDX(j, j)] = IGI_R(1.0) + IGI_R(0.5) * uniform();
        g_h[j] = uniform();
    }
    g_h[3] = IGI_R(0.0);
    g_h[11] = IGI_R(0.0);
    for (i = 0U; i < NS; ++i) {
        g_dx[i] = IGI_R(-3.0);
    }
    g_s = IGI_R(-5.0);
}

void tearDown(void) {}

static void snapshot(void)
{
    memcpy(g_ud_snap, g_ud, sizeof g_ud);
    memcpy(g_dx_snap, g_dx, sizeof g_dx);
    g_s_snap = g_s;
}

#define EXPECT_ERR(code, call)                                          \
    do {                                                                \
        snapshot();                                                     \
        TEST_ASSERT_EQUAL_INT((code), (call));                          \
        TEST_ASSERT_EQUAL_MEMORY(g_ud_snap, g_ud, sizeof g_ud);         \
        TEST_ASSERT_EQUAL_MEMORY(g_dx_snap, g_dx, sizeof g_dx);         \
        TEST_ASSERT_EQUAL_MEMORY(&g_s_snap, &g_s, sizeof g_s);          \
    } while (0)

/* ---- results ----------------------------------------------------------- */

static void test_prepare_and_commit_equal_innovation_and_bierman_bytewise(void)
{
    igi_real ud_ref[IGI_UD_MAX_LEN], dx_ref[IGI_MAX_STATES], s_ref = IGI_R(0.0);
    igi_real s_b = IGI_R(0.0);
    memcpy(ud_ref, g_ud, sizeof g_ud);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_innovation(NS, ud_ref, g_h, g_r, &g_work, &s_ref));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_bierman(NS, ud_ref, g_h, g_res, g_r, &g_work, dx_ref,
                                                 &s_b, NULL));
    TEST_ASSERT_EQUAL_MEMORY(&s_ref, &s_b, sizeof s_b);

    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_meas_prepare(NS, g_ud, g_h, g_r, &g_work, &g_s));
    TEST_ASSERT_EQUAL_MEMORY(&s_ref, &g_s, sizeof g_s);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_meas_commit(NS, g_ud, g_res, g_r, &g_work, g_dx));
    TEST_ASSERT_EQUAL_MEMORY(ud_ref, g_ud, IGI_UD_LEN(NS) * sizeof g_ud[0]);
    TEST_ASSERT_EQUAL_MEMORY(dx_ref, g_dx, NS * sizeof g_dx[0]);
}

/* Odd and even n take different tails of the paired loops. */
static void test_prepare_and_commit_equal_bierman_for_every_n(void)
{
    size_t n;
    for (n = 1U; n <= NS; ++n) {
        igi_real ud_ref[IGI_UD_MAX_LEN], dx_ref[IGI_MAX_STATES], s = IGI_R(0.0);
        setUp();
        memcpy(ud_ref, g_ud, sizeof g_ud);
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_bierman(n, ud_ref, g_h, g_res, g_r, &g_work,
                                                     dx_ref, NULL, NULL));
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_meas_prepare(n, g_ud, g_h, g_r, &g_work, &s));
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_meas_commit(n, g_ud, g_res, g_r, &g_work, g_dx));
        TEST_ASSERT_EQUAL_MEMORY(ud_ref, g_ud, IGI_UD_LEN(n) * sizeof g_ud[0]);
        TEST_ASSERT_EQUAL_MEMORY(dx_ref, g_dx, n * sizeof g_dx[0]);
    }
}

/* ---- igi_ud_meas_prepare errors ------------------------------------------ */

static void test_prepare_rejects_null_ud(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_meas_prepare(NS, NULL, g_h, g_r, &g_work, &g_s)); }
static void test_prepare_rejects_null_h(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_meas_prepare(NS, g_ud, NULL, g_r, &g_work, &g_s)); }
static void test_prepare_rejects_null_work(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_meas_prepare(NS, g_ud, g_h, g_r, NULL, &g_s)); }
static void test_prepare_rejects_null_innov_var(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_meas_prepare(NS, g_ud, g_h, g_r, &g_work, NULL)); }
static void test_prepare_rejects_n_zero(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, igi_ud_meas_prepare(0U, g_ud, g_h, g_r, &g_work, &g_s)); }
static void test_prepare_rejects_n_above_max(void)
{
    EXPECT_ERR(IGI_ERR_DIMENSION,
               igi_ud_meas_prepare(IGI_MAX_STATES + 1U, g_ud, g_h, g_r, &g_work, &g_s));
}
static void test_prepare_rejects_nan_h(void)
{
    g_h[7] = NAN_;
    EXPECT_ERR(IGI_ERR_NONFINITE, igi_ud_meas_prepare(NS, g_ud, g_h, g_r, &g_work, &g_s));
}
static void test_prepare_rejects_infinite_r(void)
{ EXPECT_ERR(IGI_ERR_NONFINITE, igi_ud_meas_prepare(NS, g_ud, g_h, INF_, &g_work, &g_s)); }
static void test_prepare_rejects_zero_r(void)
{
    EXPECT_ERR(IGI_ERR_NOT_POSITIVE,
               igi_ud_meas_prepare(NS, g_ud, g_h, IGI_R(0.0), &g_work, &g_s));
}
/* A NaN D reports as non-finite even when an earlier D is negative. */
static void test_prepare_rejects_nan_d_before_negative_d(void)
{
    g_ud[IGI_UD_IDX(2, 2)] = IGI_R(-1.0);
    g_ud[IGI_UD_IDX(9, 9)] = NAN_;
    EXPECT_ERR(IGI_ERR_NONFINITE, igi_ud_meas_prepare(NS, g_ud, g_h, g_r, &g_work, &g_s));
}
static void test_prepare_rejects_infinite_d(void)
{
    g_ud[IGI_UD_IDX(16, 16)] = INF_;
    EXPECT_ERR(IGI_ERR_NONFINITE, igi_ud_meas_prepare(NS, g_ud, g_h, g_r, &g_work, &g_s));
}
static void test_prepare_rejects_zero_d(void)
{
    g_ud[IGI_UD_IDX(5, 5)] = IGI_R(0.0);
    EXPECT_ERR(IGI_ERR_NOT_POSDEF, igi_ud_meas_prepare(NS, g_ud, g_h, g_r, &g_work, &g_s));
}
/* U elements are not checked one by one: a NaN or an infinity in U, even
 * opposite a zero of h, makes s non-finite. */
static void test_prepare_reports_nan_in_u_as_numeric(void)
{
    g_ud[IGI_UD_IDX(0, 12)] = NAN_;
    EXPECT_ERR(IGI_ERR_NUMERIC, igi_ud_meas_prepare(NS, g_ud, g_h, g_r, &g_work, &g_s));
}
static void test_prepare_reports_infinite_u_opposite_a_zero_of_h_as_numeric(void)
{
    g_ud[IGI_UD_IDX(3, 8)] = INF_;          /* h[3] == 0 */
    EXPECT_ERR(IGI_ERR_NUMERIC, igi_ud_meas_prepare(NS, g_ud, g_h, g_r, &g_work, &g_s));
}
static void test_prepare_reports_overflow_of_s(void)
{
    g_ud[IGI_UD_IDX(0, 0)] = IGI_REAL_MAX;
    g_h[0] = IGI_R(2.0);
    EXPECT_ERR(IGI_ERR_NUMERIC, igi_ud_meas_prepare(NS, g_ud, g_h, g_r, &g_work, &g_s));
}

/* ---- igi_ud_meas_commit errors ------------------------------------------- */

static void test_commit_rejects_null_ud(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_meas_commit(NS, NULL, g_res, g_r, &g_work, g_dx)); }
static void test_commit_rejects_null_work(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_meas_commit(NS, g_ud, g_res, g_r, NULL, g_dx)); }
static void test_commit_rejects_null_dx(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_meas_commit(NS, g_ud, g_res, g_r, &g_work, NULL)); }
static void test_commit_rejects_n_zero(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, igi_ud_meas_commit(0U, g_ud, g_res, g_r, &g_work, g_dx)); }
static void test_commit_rejects_n_above_max(void)
{
    EXPECT_ERR(IGI_ERR_DIMENSION,
               igi_ud_meas_commit(IGI_MAX_STATES + 1U, g_ud, g_res, g_r, &g_work, g_dx));
}
/* n = 1: d' = d r / (r + d h^2) = MIN / 4 with r = MIN, d = 1, h = 2. */
static void test_commit_reports_underflow_of_new_d(void)
{
    igi_real h1 = IGI_R(2.0), s = IGI_R(0.0);
    g_ud[0] = IGI_R(1.0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_meas_prepare(1U, g_ud, &h1, IGI_REAL_MIN, &g_work, &s));
    EXPECT_ERR(IGI_ERR_NUMERIC, igi_ud_meas_commit(1U, g_ud, g_res, IGI_REAL_MIN, &g_work, g_dx));
}
/* n = 1: dx = d h res / (r + d h^2) = 10^3 MAX / 2 with d = 10^6,
 * h = 10^-3, r = 1, res = MAX. */
static void test_commit_reports_overflow_of_correction(void)
{
    igi_real h1 = IGI_R(1e-3), s = IGI_R(0.0);
    g_ud[0] = IGI_R(1e6);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_meas_prepare(1U, g_ud, &h1, IGI_R(1.0), &g_work, &s));
    EXPECT_ERR(IGI_ERR_NUMERIC, igi_ud_meas_commit(1U, g_ud, IGI_REAL_MAX, IGI_R(1.0), &g_work,
                                                   g_dx));
}

/* Only the new U_01 overflows (tests/ud/ud_test_util.h): prepare accepts
 * (s = 2), commit must refuse; the finite case next to it commits. */
static void test_commit_reports_overflow_of_new_u(void)
{
    igi_real h2[2], r2 = IGI_R(0.0), s = IGI_R(0.0);
    ut_u_overflow_case(1, g_ud, h2, &r2);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_meas_prepare(2U, g_ud, h2, r2, &g_work, &s));
    TEST_ASSERT_TRUE(s == IGI_R(2.0));
    EXPECT_ERR(IGI_ERR_NUMERIC, igi_ud_meas_commit(2U, g_ud, g_res, r2, &g_work, g_dx));
}
static void test_commit_accepts_new_u_just_below_overflow(void)
{
    igi_real h2[2], r2 = IGI_R(0.0), s = IGI_R(0.0);
    ut_u_overflow_case(0, g_ud, h2, &r2);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_meas_prepare(2U, g_ud, h2, r2, &g_work, &s));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_meas_commit(2U, g_ud, g_res, r2, &g_work, g_dx));
    TEST_ASSERT_TRUE(g_ud[IGI_UD_IDX(0, 1)] == IGI_R(1.75) * ut_pow2(UT_EMAX));
}

/* ---- igi_ud_meas_stage / igi_ud_meas_apply ------------------------------- */

/* stage then apply writes exactly what commit writes (bytes), and stage
 * alone writes nothing outside work. */
static void test_stage_then_apply_equals_commit_bytewise(void)
{
    igi_real ud_ref[IGI_UD_MAX_LEN], ud0[IGI_UD_MAX_LEN], dx_ref[IGI_MAX_STATES];
    igi_real s = IGI_R(0.0);
    const igi_real *dx = NULL;
    memcpy(ud_ref, g_ud, sizeof g_ud);
    memcpy(ud0, g_ud, sizeof g_ud);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_meas_prepare(NS, ud_ref, g_h, g_r, &g_work, &s));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_meas_commit(NS, ud_ref, g_res, g_r, &g_work, dx_ref));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_meas_prepare(NS, g_ud, g_h, g_r, &g_work, &s));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_meas_stage(NS, g_ud, g_res, g_r, &g_work, &dx));
    TEST_ASSERT_EQUAL_MEMORY(ud0, g_ud, sizeof g_ud);
    TEST_ASSERT_NOT_NULL(dx);
    TEST_ASSERT_EQUAL_MEMORY(dx_ref, dx, NS * sizeof dx_ref[0]);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_meas_apply(NS, g_ud, &g_work));
    TEST_ASSERT_EQUAL_MEMORY(ud_ref, g_ud, IGI_UD_LEN(NS) * sizeof g_ud[0]);
}

static const igi_real *g_dxp;
static void test_stage_rejects_null_ud(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_meas_stage(NS, NULL, g_res, g_r, &g_work, &g_dxp)); }
static void test_stage_rejects_null_work(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_meas_stage(NS, g_ud, g_res, g_r, NULL, &g_dxp)); }
static void test_stage_rejects_null_dx(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_meas_stage(NS, g_ud, g_res, g_r, &g_work, NULL)); }
static void test_stage_rejects_n_zero(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, igi_ud_meas_stage(0U, g_ud, g_res, g_r, &g_work, &g_dxp)); }
static void test_stage_rejects_n_above_max(void)
{
    EXPECT_ERR(IGI_ERR_DIMENSION,
               igi_ud_meas_stage(IGI_MAX_STATES + 1U, g_ud, g_res, g_r, &g_work, &g_dxp));
}
/* as commit: n = 1, r = MIN, d = 1, h = 2 gives d' = MIN / 4 */
static void test_stage_reports_underflow_of_new_d(void)
{
    igi_real h1 = IGI_R(2.0), s = IGI_R(0.0);
    g_ud[0] = IGI_R(1.0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_meas_prepare(1U, g_ud, &h1, IGI_REAL_MIN, &g_work, &s));
    EXPECT_ERR(IGI_ERR_NUMERIC, igi_ud_meas_stage(1U, g_ud, g_res, IGI_REAL_MIN, &g_work, &g_dxp));
}
static void test_apply_rejects_null_ud(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_meas_apply(NS, NULL, &g_work)); }
static void test_apply_rejects_null_work(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_meas_apply(NS, g_ud, NULL)); }
static void test_apply_rejects_n_zero(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, igi_ud_meas_apply(0U, g_ud, &g_work)); }
static void test_apply_rejects_n_above_max(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, igi_ud_meas_apply(IGI_MAX_STATES + 1U, g_ud, &g_work)); }

/* ---- igi_ud_to_cov_scaled -------------------------------------------------- */

static igi_real g_p[NS * NS], g_p_snap[NS * NS];
static igi_real g_scale[NS];

static void fill_scale_and_p(void)
{
    size_t i;
    for (i = 0U; i < NS; ++i) {
        g_scale[i] = IGI_R(1.0) + (igi_real)i;
    }
    for (i = 0U; i < NS * NS; ++i) {
        g_p[i] = IGI_R(-3.0);
    }
    memcpy(g_p_snap, g_p, sizeof g_p);
}

/* Each element is igi_ud_to_cov's divided by scale_i scale_j (one rounding). */
static void test_to_cov_scaled_equals_to_cov_over_scales(void)
{
    static igi_real p_ref[NS * NS];
    size_t i, j;
    fill_scale_and_p();
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_to_cov(NS, g_ud, p_ref, NS));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_to_cov_scaled(NS, g_ud, g_scale, g_p, NS));
    for (i = 0U; i < NS; ++i) {
        for (j = 0U; j < NS; ++j) {
            TEST_ASSERT_TRUE(g_p[i * NS + j] == p_ref[i * NS + j] / (g_scale[i] * g_scale[j])
                             || g_p[i * NS + j] == p_ref[i * NS + j] / (g_scale[j] * g_scale[i]));
        }
    }
}
static void test_to_cov_scaled_rejects_null_scale(void)
{
    fill_scale_and_p();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_ud_to_cov_scaled(NS, g_ud, NULL, g_p, NS));
    TEST_ASSERT_EQUAL_MEMORY(g_p_snap, g_p, sizeof g_p);
}
/* D_last = 1 over a scale of 2^70 (float: 1 / 2^140 is subnormal; double
 * 2^600: 1 / 2^1200 underflows): no usable variance, p untouched. */
static void test_to_cov_scaled_reports_underflowing_diagonal(void)
{
    fill_scale_and_p();
#if IGI_REAL_IS_FLOAT
    g_scale[NS - 1U] = IGI_R(1180591620717411303424.0);          /* 2^70 */
#else
    g_scale[NS - 1U] = IGI_R(4.149515568880993e180);              /* 2^600 */
#endif
    g_ud[IGI_UD_IDX(NS - 1U, NS - 1U)] = IGI_R(1.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NUMERIC, igi_ud_to_cov_scaled(NS, g_ud, g_scale, g_p, NS));
    TEST_ASSERT_EQUAL_MEMORY(g_p_snap, g_p, sizeof g_p);
}

/* D_last = 1 over a scale of 2^-70 (float: 2^140 > FLT_MAX; double 2^-600:
 * 2^1200): the variance in those units overflows although P is finite;
 * IGI_ERR_NUMERIC, p untouched.  (The filter's scales are all >= 1, so
 * there this branch cannot fire; the kernel takes any scale.) */
static void test_to_cov_scaled_reports_overflowing_diagonal(void)
{
    fill_scale_and_p();
#if IGI_REAL_IS_FLOAT
    g_scale[NS - 1U] = IGI_R(1.0) / IGI_R(1180591620717411303424.0);   /* 2^-70 */
#else
    g_scale[NS - 1U] = IGI_R(1.0) / IGI_R(4.149515568880993e180);      /* 2^-600 */
#endif
    g_ud[IGI_UD_IDX(NS - 1U, NS - 1U)] = IGI_R(1.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NUMERIC, igi_ud_to_cov_scaled(NS, g_ud, g_scale, g_p, NS));
    TEST_ASSERT_EQUAL_MEMORY(g_p_snap, g_p, sizeof g_p);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_prepare_and_commit_equal_innovation_and_bierman_bytewise);
    RUN_TEST(test_prepare_and_commit_equal_bierman_for_every_n);
    RUN_TEST(test_prepare_rejects_null_ud);
    RUN_TEST(test_prepare_rejects_null_h);
    RUN_TEST(test_prepare_rejects_null_work);
    RUN_TEST(test_prepare_rejects_null_innov_var);
    RUN_TEST(test_prepare_rejects_n_zero);
    RUN_TEST(test_prepare_rejects_n_above_max);
    RUN_TEST(test_prepare_rejects_nan_h);
    RUN_TEST(test_prepare_rejects_infinite_r);
    RUN_TEST(test_prepare_rejects_zero_r);
    RUN_TEST(test_prepare_rejects_nan_d_before_negative_d);
    RUN_TEST(test_prepare_rejects_infinite_d);
    RUN_TEST(test_prepare_rejects_zero_d);
    RUN_TEST(test_prepare_reports_nan_in_u_as_numeric);
    RUN_TEST(test_prepare_reports_infinite_u_opposite_a_zero_of_h_as_numeric);
    RUN_TEST(test_prepare_reports_overflow_of_s);
    RUN_TEST(test_commit_rejects_null_ud);
    RUN_TEST(test_commit_rejects_null_work);
    RUN_TEST(test_commit_rejects_null_dx);
    RUN_TEST(test_commit_rejects_n_zero);
    RUN_TEST(test_commit_rejects_n_above_max);
    RUN_TEST(test_commit_reports_underflow_of_new_d);
    RUN_TEST(test_commit_reports_overflow_of_correction);
    RUN_TEST(test_commit_reports_overflow_of_new_u);
    RUN_TEST(test_commit_accepts_new_u_just_below_overflow);
    RUN_TEST(test_stage_then_apply_equals_commit_bytewise);
    RUN_TEST(test_stage_rejects_null_ud);
    RUN_TEST(test_stage_rejects_null_work);
    RUN_TEST(test_stage_rejects_null_dx);
    RUN_TEST(test_stage_rejects_n_zero);
    RUN_TEST(test_stage_rejects_n_above_max);
    RUN_TEST(test_stage_reports_underflow_of_new_d);
    RUN_TEST(test_apply_rejects_null_ud);
    RUN_TEST(test_apply_rejects_null_work);
    RUN_TEST(test_apply_rejects_n_zero);
    RUN_TEST(test_apply_rejects_n_above_max);
    RUN_TEST(test_to_cov_scaled_equals_to_cov_over_scales);
    RUN_TEST(test_to_cov_scaled_rejects_null_scale);
    RUN_TEST(test_to_cov_scaled_reports_underflowing_diagonal);
    RUN_TEST(test_to_cov_scaled_reports_overflowing_diagonal);
    return UNITY_END();
}
