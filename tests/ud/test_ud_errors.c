/*
 * test_ud_errors.c -- every error path of every U-D kernel, one test each:
 * the status returned, and that every output (ud, P, dx, s, the normalized
 * innovation, variances) is left exactly as it was (byte compare against a
 * snapshot).  Also the accepted edge cases next to them (the threshold's
 * other side, p = 0 with NULL G and q, the lower triangle of P not read).
 */
#include "unity.h"

#include <math.h>
#include <string.h>

#include "igi/ud.h"
#include "ud_test_util.h"

#define N3 3U

static igi_ud_work g_work;

/* A valid 3-state system, rebuilt before every test. */
static ut_mat g_p;                        /* P, full */
static igi_real g_ud[IGI_UD_MAX_LEN];     /* its factors */
static ut_mat g_phi;
static igi_real g_g[IGI_MAX_STATES][IGI_MAX_NOISE];
static igi_real g_q[IGI_MAX_NOISE];
static igi_real g_h[IGI_MAX_STATES];
static igi_real g_r;
static igi_real g_res;

/* Outputs and their snapshots. */
static ut_packed g_out_ud;
static ut_full g_out_p;
static ut_vec g_out_dx;
static ut_vec g_out_var;
static igi_real g_out_s;
static igi_real g_out_nu;
static ut_packed g_snap_ud;
static ut_full g_snap_p;
static ut_vec g_snap_dx;
static ut_vec g_snap_var;
static igi_real g_snap_s;
static igi_real g_snap_nu;

static void snapshot(void)
{
    g_snap_ud = g_out_ud;
    g_snap_p = g_out_p;
    g_snap_dx = g_out_dx;
    g_snap_var = g_out_var;
    g_snap_s = g_out_s;
    g_snap_nu = g_out_nu;
}

static void assert_outputs_unchanged(void)
{
    TEST_ASSERT_EQUAL_MEMORY(&g_snap_ud, &g_out_ud, sizeof g_out_ud);
    TEST_ASSERT_EQUAL_MEMORY(&g_snap_p, &g_out_p, sizeof g_out_p);
    TEST_ASSERT_EQUAL_MEMORY(&g_snap_dx, &g_out_dx, sizeof g_out_dx);
    TEST_ASSERT_EQUAL_MEMORY(&g_snap_var, &g_out_var, sizeof g_out_var);
    TEST_ASSERT_EQUAL_MEMORY(&g_snap_s, &g_out_s, sizeof g_out_s);
    TEST_ASSERT_EQUAL_MEMORY(&g_snap_nu, &g_out_nu, sizeof g_out_nu);
}

void setUp(void)
{
    static const double p3[3][3] = {{4.0, 1.0, 0.5}, {1.0, 3.0, -0.25}, {0.5, -0.25, 2.0}};
    static const double phi3[3][3] = {{1.0, 0.5, 0.0}, {0.0, 1.0, 0.25}, {0.0, 0.0, 1.0}};
    size_t i, j;
    memset(g_p, 0, sizeof g_p);
    memset(g_phi, 0, sizeof g_phi);
    memset(g_g, 0, sizeof g_g);
    for (i = 0U; i < N3; ++i) {
        for (j = 0U; j < N3; ++j) {
            g_p[i][j] = (igi_real)p3[i][j];
            g_phi[i][j] = (igi_real)phi3[i][j];
        }
        g_g[i][0] = IGI_R(1.0);
        g_g[i][1] = (igi_real)i;
        g_h[i] = (igi_real)(i + 1U);
    }
    g_q[0] = IGI_R(0.5);
    g_q[1] = IGI_R(0.25);
    g_r = IGI_R(0.5);
    g_res = IGI_R(1.5);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_factor(N3, &g_p[0][0], UT_LD, g_ud));
    /* Outputs: the in-place ud starts as the valid factors; the rest hold
     * a recognizable pattern. */
    for (i = 0U; i < IGI_UD_MAX_LEN + UT_GUARD; ++i) {
        g_out_ud.v[i] = (i < IGI_UD_LEN(N3)) ? g_ud[i] : UT_SENTINEL;
    }
    for (i = 0U; i < IGI_MAX_STATES * UT_LD + UT_GUARD; ++i) {
        g_out_p.v[i] = UT_SENTINEL;
    }
    for (i = 0U; i < IGI_MAX_STATES + UT_GUARD; ++i) {
        g_out_dx.v[i] = UT_SENTINEL;
        g_out_var.v[i] = UT_SENTINEL;
    }
    g_out_s = UT_SENTINEL;
    g_out_nu = UT_SENTINEL;
    snapshot();
}

void tearDown(void)
{
}

/* ---- shorthands: the kernels on the fixture, one argument varied ------- */
static igi_status factor_call(size_t n, const igi_real *p, size_t ld, igi_real *ud)
{
    return igi_ud_factor(n, p, ld, ud);
}
static igi_status bierman_call(size_t n, igi_real *ud, const igi_real *h,
                               igi_real res, igi_real r, igi_ud_work *w, igi_real *dx)
{
    return igi_ud_bierman(n, ud, h, res, r, w, dx, &g_out_s, &g_out_nu);
}
static igi_status thornton_call(size_t n, igi_real *ud, const igi_real *phi,
                                size_t ld_phi, size_t p, const igi_real *g,
                                size_t ld_g, const igi_real *q, igi_ud_work *w)
{
    return igi_ud_thornton(n, ud, phi, ld_phi, p, g, ld_g, q, w);
}

#define EXPECT_ERR(code, call)                  \
    do {                                        \
        TEST_ASSERT_EQUAL_INT((code), (call));  \
        assert_outputs_unchanged();             \
    } while (0)

#define P_ (&g_p[0][0])
#define PHI_ (&g_phi[0][0])
#define G_ (&g_g[0][0])
#define UD_ g_out_ud.v
#define NAN_ ((igi_real)NAN)
#define INF_ ((igi_real)INFINITY)

/* ---- igi_ud_factor ------------------------------------------------------ */
static void test_factor_rejects_null_p(void)
{ EXPECT_ERR(IGI_ERR_NULL, factor_call(N3, NULL, UT_LD, UD_)); }
static void test_factor_rejects_null_ud(void)
{ EXPECT_ERR(IGI_ERR_NULL, factor_call(N3, P_, UT_LD, NULL)); }
static void test_factor_rejects_n_zero(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, factor_call(0U, P_, UT_LD, UD_)); }
static void test_factor_rejects_n_above_max(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, factor_call(IGI_MAX_STATES + 1U, P_, UT_LD, UD_)); }
static void test_factor_rejects_ld_below_n(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, factor_call(N3, P_, N3 - 1U, UD_)); }
static void test_factor_rejects_nan_in_upper_triangle(void)
{
    g_p[0][2] = NAN_;
    EXPECT_ERR(IGI_ERR_NONFINITE, factor_call(N3, P_, UT_LD, UD_));
}
static void test_factor_rejects_infinite_diagonal(void)
{
    g_p[1][1] = INF_;
    EXPECT_ERR(IGI_ERR_NONFINITE, factor_call(N3, P_, UT_LD, UD_));
}
static void test_factor_does_not_read_lower_triangle(void)
{
    g_p[2][0] = NAN_;
    TEST_ASSERT_EQUAL_INT(IGI_OK, factor_call(N3, P_, UT_LD, UD_));
    TEST_ASSERT_EQUAL_MEMORY(g_ud, UD_, IGI_UD_LEN(N3) * sizeof(igi_real));
    TEST_ASSERT_TRUE(ut_guard_ok(UD_, IGI_UD_LEN(N3)));
}
static void test_factor_rejects_nonpositive_diagonal(void)
{
    g_p[0][0] = IGI_R(0.0);
    EXPECT_ERR(IGI_ERR_NOT_POSDEF, factor_call(N3, P_, UT_LD, UD_));
}
static void test_factor_rejects_indefinite_matrix(void)
{
    g_p[0][1] = IGI_R(4.0);         /* 4^2 > 4 * 3: 2x2 minor negative */
    EXPECT_ERR(IGI_ERR_NOT_POSDEF, factor_call(N3, P_, UT_LD, UD_));
}
/* Pivot threshold: d_0 = P_00 - P_01^2 / P_11 against eps P_00. */
static void test_factor_rejects_pivot_within_rounding_of_zero(void)
{
    ut_mat p;
    memset(p, 0, sizeof p);
    p[0][0] = IGI_R(1.0) + IGI_REAL_EPS;      /* pivot = eps <= eps (1 + eps) */
    p[0][1] = IGI_R(1.0);
    p[1][1] = IGI_R(1.0);
    EXPECT_ERR(IGI_ERR_NOT_POSDEF, factor_call(2U, &p[0][0], UT_LD, UD_));
}
static void test_factor_accepts_pivot_just_above_rounding(void)
{
    ut_mat p;
    memset(p, 0, sizeof p);
    p[0][0] = IGI_R(1.0) + IGI_R(4.0) * IGI_REAL_EPS;
    p[0][1] = IGI_R(1.0);
    p[1][1] = IGI_R(1.0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, factor_call(2U, &p[0][0], UT_LD, UD_));
    TEST_ASSERT_FLOAT_WITHIN(1e-6f, 4.0f, (float)(UD_[IGI_UD_IDX(0, 0)] / IGI_REAL_EPS));
}

/* ---- igi_ud_to_cov ------------------------------------------------------ */
static void test_to_cov_rejects_null_ud(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_to_cov(N3, NULL, g_out_p.v, UT_LD)); }
static void test_to_cov_rejects_null_p(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_to_cov(N3, g_ud, NULL, UT_LD)); }
static void test_to_cov_rejects_n_zero(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, igi_ud_to_cov(0U, g_ud, g_out_p.v, UT_LD)); }
static void test_to_cov_rejects_n_above_max(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, igi_ud_to_cov(IGI_MAX_STATES + 1U, g_ud, g_out_p.v, UT_LD)); }
static void test_to_cov_rejects_ld_below_n(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, igi_ud_to_cov(N3, g_ud, g_out_p.v, N3 - 1U)); }
static void test_to_cov_rejects_nan_in_u(void)
{
    g_ud[IGI_UD_IDX(0, 2)] = NAN_;
    EXPECT_ERR(IGI_ERR_NONFINITE, igi_ud_to_cov(N3, g_ud, g_out_p.v, UT_LD));
}
static void test_to_cov_rejects_nonpositive_d(void)
{
    g_ud[IGI_UD_IDX(1, 1)] = IGI_R(-1.0);
    EXPECT_ERR(IGI_ERR_NOT_POSDEF, igi_ud_to_cov(N3, g_ud, g_out_p.v, UT_LD));
}
/*
 * Finite factors whose P is not representable: D = (1, 1, 1/2), U_12 =
 * 2^(M-1) (M = UT_EMAX), else U = I.  P_12 = U_12 D_2 = 2^(M-2) is finite,
 * P_11 = 1 + U_12^2 D_2 = 1 + 2^(2M-3) overflows.  P_00 and P_01 come
 * before P_11 and P_02, P_12, P_22 after it: none may be written.
 */
static void overflowing_p_factors(void)
{
    memset(g_ud, 0, sizeof g_ud);
    g_ud[IGI_UD_IDX(0, 0)] = IGI_R(1.0);
    g_ud[IGI_UD_IDX(1, 1)] = IGI_R(1.0);
    g_ud[IGI_UD_IDX(2, 2)] = IGI_R(0.5);
    g_ud[IGI_UD_IDX(1, 2)] = ut_pow2(UT_EMAX - 1);
}
static void test_to_cov_reports_overflow_of_an_element(void)
{
    overflowing_p_factors();
    EXPECT_ERR(IGI_ERR_NUMERIC, igi_ud_to_cov(N3, g_ud, g_out_p.v, UT_LD));
}
/* The same factors with U_12 = 2^((M-1)/2): P_11 = 1 + 2^(M-2), large
 * but finite, is accepted.  Every product is a power of two, so the values
 * are exact but for the 1 lost in rounding P_11: P_11 == 2^(M-2). */
static void test_to_cov_accepts_large_finite_elements(void)
{
    overflowing_p_factors();
    g_ud[IGI_UD_IDX(1, 2)] = ut_pow2((UT_EMAX - 1) / 2);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_to_cov(N3, g_ud, g_out_p.v, UT_LD));
    TEST_ASSERT_TRUE(g_out_p.v[1 * UT_LD + 1] == ut_pow2(UT_EMAX - 2));
    TEST_ASSERT_TRUE(g_out_p.v[1 * UT_LD + 2] == ut_pow2((UT_EMAX - 3) / 2));
    TEST_ASSERT_TRUE(g_out_p.v[2 * UT_LD + 1] == ut_pow2((UT_EMAX - 3) / 2));
    TEST_ASSERT_TRUE(g_out_p.v[0] == IGI_R(1.0));
}

/* ---- igi_ud_variances --------------------------------------------------- */
static void test_variances_rejects_null_ud(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_variances(N3, NULL, g_out_var.v)); }
static void test_variances_rejects_null_var(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_variances(N3, g_ud, NULL)); }
static void test_variances_rejects_n_zero(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, igi_ud_variances(0U, g_ud, g_out_var.v)); }
static void test_variances_rejects_n_above_max(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, igi_ud_variances(IGI_MAX_STATES + 1U, g_ud, g_out_var.v)); }
static void test_variances_rejects_infinite_d(void)
{
    g_ud[IGI_UD_IDX(2, 2)] = INF_;
    EXPECT_ERR(IGI_ERR_NONFINITE, igi_ud_variances(N3, g_ud, g_out_var.v));
}
static void test_variances_rejects_zero_d(void)
{
    g_ud[IGI_UD_IDX(0, 0)] = IGI_R(0.0);
    EXPECT_ERR(IGI_ERR_NOT_POSDEF, igi_ud_variances(N3, g_ud, g_out_var.v));
}
/* As for igi_ud_to_cov: var_1 = 1 + U_12^2 D_2 overflows, var_0 (before
 * it) and var_2 (after it) are finite and must not be written either. */
static void test_variances_reports_overflow(void)
{
    overflowing_p_factors();
    EXPECT_ERR(IGI_ERR_NUMERIC, igi_ud_variances(N3, g_ud, g_out_var.v));
}

/* Reproducer: U_01 huge, D_1 tiny, P_00 = 1 + U_01^2 D_1 finite (10001),
 * but U_01^2 alone overflows: igi_ud_variances returned IGI_ERR_NUMERIC
 * while igi_ud_to_cov ((U D) U) gave P_00.  Both now agree bit for bit. */
static void test_variances_finite_when_only_u_squared_overflows(void)
{
    igi_real ud[3], var[2], p[4];
#if IGI_REAL_IS_FLOAT
    ud[0] = IGI_R(1.0); ud[1] = IGI_R(1.0e20); ud[2] = IGI_R(1.0e-36);
#else
    ud[0] = IGI_R(1.0); ud[1] = IGI_R(1.0e155); ud[2] = IGI_R(1.0e-306);
#endif
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_variances(2U, ud, var));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_to_cov(2U, ud, p, 2U));
    TEST_ASSERT_TRUE(var[0] == p[0]);
    TEST_ASSERT_TRUE(var[1] == p[3]);
    TEST_ASSERT_TRUE(IGI_FABS(var[0] - IGI_R(10001.0)) <= IGI_R(1.0e-3) * IGI_R(10001.0));
    TEST_ASSERT_TRUE(var[1] == ud[2]);
}

/* ---- igi_ud_innovation -------------------------------------------------- */
static void test_innovation_rejects_null_ud(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_innovation(N3, NULL, g_h, g_r, &g_work, &g_out_s)); }
static void test_innovation_rejects_null_h(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_innovation(N3, UD_, NULL, g_r, &g_work, &g_out_s)); }
static void test_innovation_rejects_null_work(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_innovation(N3, UD_, g_h, g_r, NULL, &g_out_s)); }
static void test_innovation_rejects_null_output(void)
{ EXPECT_ERR(IGI_ERR_NULL, igi_ud_innovation(N3, UD_, g_h, g_r, &g_work, NULL)); }
static void test_innovation_rejects_n_zero(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, igi_ud_innovation(0U, UD_, g_h, g_r, &g_work, &g_out_s)); }
static void test_innovation_rejects_n_above_max(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION,
             igi_ud_innovation(IGI_MAX_STATES + 1U, UD_, g_h, g_r, &g_work, &g_out_s)); }
static void test_innovation_rejects_nan_in_h(void)
{
    g_h[1] = NAN_;
    EXPECT_ERR(IGI_ERR_NONFINITE, igi_ud_innovation(N3, UD_, g_h, g_r, &g_work, &g_out_s));
}
static void test_innovation_rejects_nan_r(void)
{ EXPECT_ERR(IGI_ERR_NONFINITE, igi_ud_innovation(N3, UD_, g_h, NAN_, &g_work, &g_out_s)); }
static void test_innovation_rejects_zero_r(void)
{ EXPECT_ERR(IGI_ERR_NOT_POSITIVE,
             igi_ud_innovation(N3, UD_, g_h, IGI_R(0.0), &g_work, &g_out_s)); }
static void test_innovation_rejects_nan_in_ud(void)
{
    UD_[IGI_UD_IDX(0, 1)] = NAN_;
    snapshot();
    EXPECT_ERR(IGI_ERR_NONFINITE, igi_ud_innovation(N3, UD_, g_h, g_r, &g_work, &g_out_s));
}
static void test_innovation_rejects_negative_d(void)
{
    UD_[IGI_UD_IDX(2, 2)] = IGI_R(-0.5);
    snapshot();
    EXPECT_ERR(IGI_ERR_NOT_POSDEF, igi_ud_innovation(N3, UD_, g_h, g_r, &g_work, &g_out_s));
}
static void test_innovation_reports_overflow(void)
{
    UD_[IGI_UD_IDX(0, 0)] = IGI_REAL_MAX;     /* h^T P h = 4 MAX */
    g_h[0] = IGI_R(2.0);
    snapshot();
    EXPECT_ERR(IGI_ERR_NUMERIC, igi_ud_innovation(N3, UD_, g_h, g_r, &g_work, &g_out_s));
}

/* ---- igi_ud_bierman ----------------------------------------------------- */
static void test_bierman_rejects_null_ud(void)
{ EXPECT_ERR(IGI_ERR_NULL, bierman_call(N3, NULL, g_h, g_res, g_r, &g_work, g_out_dx.v)); }
static void test_bierman_rejects_null_h(void)
{ EXPECT_ERR(IGI_ERR_NULL, bierman_call(N3, UD_, NULL, g_res, g_r, &g_work, g_out_dx.v)); }
static void test_bierman_rejects_null_work(void)
{ EXPECT_ERR(IGI_ERR_NULL, bierman_call(N3, UD_, g_h, g_res, g_r, NULL, g_out_dx.v)); }
static void test_bierman_rejects_null_dx(void)
{ EXPECT_ERR(IGI_ERR_NULL, bierman_call(N3, UD_, g_h, g_res, g_r, &g_work, NULL)); }
static void test_bierman_rejects_n_zero(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, bierman_call(0U, UD_, g_h, g_res, g_r, &g_work, g_out_dx.v)); }
static void test_bierman_rejects_n_above_max(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION,
             bierman_call(IGI_MAX_STATES + 1U, UD_, g_h, g_res, g_r, &g_work, g_out_dx.v)); }
static void test_bierman_rejects_infinite_h(void)
{
    g_h[2] = -INF_;
    EXPECT_ERR(IGI_ERR_NONFINITE, bierman_call(N3, UD_, g_h, g_res, g_r, &g_work, g_out_dx.v));
}
static void test_bierman_rejects_nan_r(void)
{ EXPECT_ERR(IGI_ERR_NONFINITE, bierman_call(N3, UD_, g_h, g_res, NAN_, &g_work, g_out_dx.v)); }
static void test_bierman_rejects_nan_residual(void)
{ EXPECT_ERR(IGI_ERR_NONFINITE, bierman_call(N3, UD_, g_h, NAN_, g_r, &g_work, g_out_dx.v)); }
static void test_bierman_rejects_negative_r(void)
{ EXPECT_ERR(IGI_ERR_NOT_POSITIVE,
             bierman_call(N3, UD_, g_h, g_res, IGI_R(-1.0), &g_work, g_out_dx.v)); }
static void test_bierman_rejects_nan_in_ud(void)
{
    UD_[IGI_UD_IDX(1, 1)] = NAN_;
    snapshot();
    EXPECT_ERR(IGI_ERR_NONFINITE, bierman_call(N3, UD_, g_h, g_res, g_r, &g_work, g_out_dx.v));
}
static void test_bierman_rejects_zero_d(void)
{
    UD_[IGI_UD_IDX(1, 1)] = IGI_R(0.0);
    snapshot();
    EXPECT_ERR(IGI_ERR_NOT_POSDEF, bierman_call(N3, UD_, g_h, g_res, g_r, &g_work, g_out_dx.v));
}
static void test_bierman_reports_overflow_of_innovation_variance(void)
{
    UD_[IGI_UD_IDX(0, 0)] = IGI_REAL_MAX;
    g_h[0] = IGI_R(2.0);
    snapshot();
    EXPECT_ERR(IGI_ERR_NUMERIC, bierman_call(N3, UD_, g_h, g_res, g_r, &g_work, g_out_dx.v));
}
/* n = 1: d' = d r / (r + d h^2) = MIN / 4 with r = MIN, d = 1, h = 2. */
static void test_bierman_reports_underflow_of_new_d(void)
{
    igi_real h1 = IGI_R(2.0);
    UD_[0] = IGI_R(1.0);
    snapshot();
    EXPECT_ERR(IGI_ERR_NUMERIC, bierman_call(1U, UD_, &h1, g_res, IGI_REAL_MIN, &g_work,
                                             g_out_dx.v));
}
/* n = 1: dx = d h res / (r + d h^2) = 10^3 MAX / 2 with d = 10^6,
 * h = 10^-3, r = 1, res = MAX. */
static void test_bierman_reports_overflow_of_correction(void)
{
    igi_real h1 = IGI_R(1e-3);
    UD_[0] = IGI_R(1e6);
    snapshot();
    EXPECT_ERR(IGI_ERR_NUMERIC, bierman_call(1U, UD_, &h1, IGI_REAL_MAX, IGI_R(1.0), &g_work,
                                             g_out_dx.v));
}
/* Only the new U_01 overflows (ut_u_overflow_case): s = 2 and both new D
 * elements are normal, so the kernel must see the U column itself. */
static void test_bierman_reports_overflow_of_new_u(void)
{
    igi_real h2[2], r2 = IGI_R(0.0), s = IGI_R(0.0);
    ut_u_overflow_case(1, UD_, h2, &r2);
    snapshot();
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_innovation(2U, UD_, h2, r2, &g_work, &s));
    TEST_ASSERT_TRUE(s == IGI_R(2.0));
    EXPECT_ERR(IGI_ERR_NUMERIC, bierman_call(2U, UD_, h2, g_res, r2, &g_work, g_out_dx.v));
}
/* The other side: U'_01 = 1.75 * 2^M, finite, accepted; every value exact. */
static void test_bierman_accepts_new_u_just_below_overflow(void)
{
    igi_real h2[2], r2 = IGI_R(0.0);
    ut_u_overflow_case(0, UD_, h2, &r2);
    snapshot();
    TEST_ASSERT_EQUAL_INT(IGI_OK, bierman_call(2U, UD_, h2, g_res, r2, &g_work, g_out_dx.v));
    TEST_ASSERT_TRUE(UD_[IGI_UD_IDX(0, 1)] == IGI_R(1.75) * ut_pow2(UT_EMAX));
    TEST_ASSERT_TRUE(UD_[IGI_UD_IDX(0, 0)] == ut_pow2(UT_EMAX - 1));
    TEST_ASSERT_TRUE(UD_[IGI_UD_IDX(1, 1)] == ut_pow2(2 - UT_EMAX));
    TEST_ASSERT_TRUE(g_out_s == IGI_R(2.0));
    /* nothing written past the n = 2 factors and dx */
    TEST_ASSERT_EQUAL_MEMORY(&g_snap_ud.v[IGI_UD_LEN(2U)], &UD_[IGI_UD_LEN(2U)],
                             (IGI_UD_MAX_LEN + UT_GUARD - IGI_UD_LEN(2U)) * sizeof(igi_real));
    TEST_ASSERT_TRUE(ut_guard_ok(g_out_dx.v, 2U));
}
static void test_bierman_accepts_null_optional_outputs(void)
{
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_bierman(N3, UD_, g_h, g_res, g_r, &g_work,
                                                 g_out_dx.v, NULL, NULL));
    TEST_ASSERT_TRUE(ut_guard_ok(g_out_dx.v, N3));
    TEST_ASSERT_TRUE(ut_guard_ok(UD_, IGI_UD_LEN(N3)));
    TEST_ASSERT_TRUE(g_out_dx.v[0] != UT_SENTINEL);
}

/* ---- igi_ud_thornton ---------------------------------------------------- */
static void test_thornton_rejects_null_ud(void)
{ EXPECT_ERR(IGI_ERR_NULL, thornton_call(N3, NULL, PHI_, UT_LD, 2U, G_, IGI_MAX_NOISE, g_q, &g_work)); }
static void test_thornton_rejects_null_phi(void)
{ EXPECT_ERR(IGI_ERR_NULL, thornton_call(N3, UD_, NULL, UT_LD, 2U, G_, IGI_MAX_NOISE, g_q, &g_work)); }
static void test_thornton_rejects_null_work(void)
{ EXPECT_ERR(IGI_ERR_NULL, thornton_call(N3, UD_, PHI_, UT_LD, 2U, G_, IGI_MAX_NOISE, g_q, NULL)); }
static void test_thornton_rejects_null_g_with_noise(void)
{ EXPECT_ERR(IGI_ERR_NULL, thornton_call(N3, UD_, PHI_, UT_LD, 2U, NULL, IGI_MAX_NOISE, g_q, &g_work)); }
static void test_thornton_rejects_null_q_with_noise(void)
{ EXPECT_ERR(IGI_ERR_NULL, thornton_call(N3, UD_, PHI_, UT_LD, 2U, G_, IGI_MAX_NOISE, NULL, &g_work)); }
static void test_thornton_rejects_n_zero(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, thornton_call(0U, UD_, PHI_, UT_LD, 2U, G_, IGI_MAX_NOISE, g_q, &g_work)); }
static void test_thornton_rejects_n_above_max(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, thornton_call(IGI_MAX_STATES + 1U, UD_, PHI_, UT_LD, 2U, G_,
                                              IGI_MAX_NOISE, g_q, &g_work)); }
static void test_thornton_rejects_p_above_max(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, thornton_call(N3, UD_, PHI_, UT_LD, IGI_MAX_NOISE + 1U, G_,
                                              IGI_MAX_NOISE + 1U, g_q, &g_work)); }
static void test_thornton_rejects_ld_phi_below_n(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, thornton_call(N3, UD_, PHI_, N3 - 1U, 2U, G_, IGI_MAX_NOISE, g_q, &g_work)); }
static void test_thornton_rejects_ld_g_below_p(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, thornton_call(N3, UD_, PHI_, UT_LD, 2U, G_, 1U, g_q, &g_work)); }
static void test_thornton_rejects_nan_in_phi(void)
{
    g_phi[2][1] = NAN_;
    EXPECT_ERR(IGI_ERR_NONFINITE, thornton_call(N3, UD_, PHI_, UT_LD, 2U, G_, IGI_MAX_NOISE, g_q, &g_work));
}
static void test_thornton_rejects_infinite_g(void)
{
    g_g[1][1] = INF_;
    EXPECT_ERR(IGI_ERR_NONFINITE, thornton_call(N3, UD_, PHI_, UT_LD, 2U, G_, IGI_MAX_NOISE, g_q, &g_work));
}
static void test_thornton_rejects_nan_q(void)
{
    g_q[1] = NAN_;
    EXPECT_ERR(IGI_ERR_NONFINITE, thornton_call(N3, UD_, PHI_, UT_LD, 2U, G_, IGI_MAX_NOISE, g_q, &g_work));
}
static void test_thornton_rejects_nan_in_ud(void)
{
    UD_[IGI_UD_IDX(0, 2)] = NAN_;
    snapshot();
    EXPECT_ERR(IGI_ERR_NONFINITE, thornton_call(N3, UD_, PHI_, UT_LD, 2U, G_, IGI_MAX_NOISE, g_q, &g_work));
}
static void test_thornton_rejects_negative_d(void)
{
    UD_[IGI_UD_IDX(0, 0)] = IGI_R(-2.0);
    snapshot();
    EXPECT_ERR(IGI_ERR_NOT_POSDEF, thornton_call(N3, UD_, PHI_, UT_LD, 2U, G_, IGI_MAX_NOISE, g_q, &g_work));
}
static void test_thornton_rejects_negative_q(void)
{
    g_q[0] = IGI_R(-0.125);
    EXPECT_ERR(IGI_ERR_NOT_POSITIVE, thornton_call(N3, UD_, PHI_, UT_LD, 2U, G_, IGI_MAX_NOISE, g_q, &g_work));
}
/* Phi with two equal rows and no noise: the predicted P is singular. */
static void test_thornton_reports_singular_prediction(void)
{
    size_t j;
    for (j = 0U; j < N3; ++j) {
        g_phi[1][j] = g_phi[0][j];
    }
    EXPECT_ERR(IGI_ERR_NUMERIC, thornton_call(N3, UD_, PHI_, UT_LD, 0U, NULL, 0U, NULL, &g_work));
}
/* n = 2, U D U^T = I, Phi rows (1, 0) and (1, delta): the new D_0 is
 * delta^2 (the part of row 0 not along row 1).  At delta = eps / 4 that is
 * below eps^2 times the row's variance: numerically singular. */
static void near_parallel_rows(igi_real delta, ut_mat phi)
{
    memset(phi, 0, sizeof(ut_mat));
    phi[0][0] = IGI_R(1.0);
    phi[1][0] = IGI_R(1.0);
    phi[1][1] = delta;
    UD_[IGI_UD_IDX(0, 0)] = IGI_R(1.0);
    UD_[IGI_UD_IDX(0, 1)] = IGI_R(0.0);
    UD_[IGI_UD_IDX(1, 1)] = IGI_R(1.0);
    snapshot();
}
static void test_thornton_reports_rank_loss_within_rounding(void)
{
    ut_mat phi;
    near_parallel_rows(IGI_REAL_EPS / IGI_R(4.0), phi);
    EXPECT_ERR(IGI_ERR_NUMERIC, thornton_call(2U, UD_, &phi[0][0], UT_LD, 0U, NULL, 0U, NULL,
                                              &g_work));
}
static void test_thornton_accepts_rank_just_above_rounding(void)
{
    ut_mat phi;
    near_parallel_rows(IGI_R(4.0) * IGI_REAL_EPS, phi);
    TEST_ASSERT_EQUAL_INT(IGI_OK, thornton_call(2U, UD_, &phi[0][0], UT_LD, 0U, NULL, 0U, NULL,
                                                &g_work));
    /* D_0 = delta^2 = 16 eps^2 (up to rounding of 1 + delta^2) */
    TEST_ASSERT_FLOAT_WITHIN(0.01f, 16.0f,
                             (float)(UD_[IGI_UD_IDX(0, 0)] / (IGI_REAL_EPS * IGI_REAL_EPS)));
}
/* n = 1, D = 4 MIN or MIN (MIN the smallest normal), Phi = 1/2, no noise:
 * D' = D / 4 = MIN is accepted, MIN / 4 (subnormal) is an underflow (the
 * relative test alone, D' > eps^2 D', would pass it). */
static void test_thornton_reports_underflow_of_new_d(void)
{
    igi_real phi1 = IGI_R(0.5);
    UD_[0] = IGI_REAL_MIN;
    snapshot();
    EXPECT_ERR(IGI_ERR_NUMERIC, thornton_call(1U, UD_, &phi1, 1U, 0U, NULL, 0U, NULL, &g_work));
}
static void test_thornton_accepts_new_d_at_smallest_normal(void)
{
    igi_real phi1 = IGI_R(0.5);
    UD_[0] = IGI_R(4.0) * IGI_REAL_MIN;
    TEST_ASSERT_EQUAL_INT(IGI_OK, thornton_call(1U, UD_, &phi1, 1U, 0U, NULL, 0U, NULL,
                                                &g_work));
    TEST_ASSERT_TRUE(UD_[0] == IGI_REAL_MIN);
}
static void test_thornton_reports_overflow(void)
{
    g_phi[0][0] = IGI_REAL_MAX;     /* (Phi U D U^T Phi^T)_00 overflows */
    EXPECT_ERR(IGI_ERR_NUMERIC, thornton_call(N3, UD_, PHI_, UT_LD, 2U, G_, IGI_MAX_NOISE, g_q, &g_work));
}
static void test_thornton_accepts_no_noise_with_null_g_and_q(void)
{
    TEST_ASSERT_EQUAL_INT(IGI_OK, thornton_call(N3, UD_, PHI_, UT_LD, 0U, NULL, 0U, NULL, &g_work));
    TEST_ASSERT_TRUE(ut_guard_ok(UD_, IGI_UD_LEN(N3)));
    TEST_ASSERT_TRUE(ut_min_d(N3, UD_) > 0.0);
}
static void test_thornton_accepts_zero_q(void)
{
    g_q[0] = IGI_R(0.0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, thornton_call(N3, UD_, PHI_, UT_LD, 2U, G_, IGI_MAX_NOISE, g_q, &g_work));
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_factor_rejects_null_p);
    RUN_TEST(test_factor_rejects_null_ud);
    RUN_TEST(test_factor_rejects_n_zero);
    RUN_TEST(test_factor_rejects_n_above_max);
    RUN_TEST(test_factor_rejects_ld_below_n);
    RUN_TEST(test_factor_rejects_nan_in_upper_triangle);
    RUN_TEST(test_factor_rejects_infinite_diagonal);
    RUN_TEST(test_factor_does_not_read_lower_triangle);
    RUN_TEST(test_factor_rejects_nonpositive_diagonal);
    RUN_TEST(test_factor_rejects_indefinite_matrix);
    RUN_TEST(test_factor_rejects_pivot_within_rounding_of_zero);
    RUN_TEST(test_factor_accepts_pivot_just_above_rounding);
    RUN_TEST(test_to_cov_rejects_null_ud);
    RUN_TEST(test_to_cov_rejects_null_p);
    RUN_TEST(test_to_cov_rejects_n_zero);
    RUN_TEST(test_to_cov_rejects_n_above_max);
    RUN_TEST(test_to_cov_rejects_ld_below_n);
    RUN_TEST(test_to_cov_rejects_nan_in_u);
    RUN_TEST(test_to_cov_rejects_nonpositive_d);
    RUN_TEST(test_to_cov_reports_overflow_of_an_element);
    RUN_TEST(test_to_cov_accepts_large_finite_elements);
    RUN_TEST(test_variances_rejects_null_ud);
    RUN_TEST(test_variances_rejects_null_var);
    RUN_TEST(test_variances_rejects_n_zero);
    RUN_TEST(test_variances_rejects_n_above_max);
    RUN_TEST(test_variances_rejects_infinite_d);
    RUN_TEST(test_variances_rejects_zero_d);
    RUN_TEST(test_variances_reports_overflow);
    RUN_TEST(test_variances_finite_when_only_u_squared_overflows);
    RUN_TEST(test_innovation_rejects_null_ud);
    RUN_TEST(test_innovation_rejects_null_h);
    RUN_TEST(test_innovation_rejects_null_work);
    RUN_TEST(test_innovation_rejects_null_output);
    RUN_TEST(test_innovation_rejects_n_zero);
    RUN_TEST(test_innovation_rejects_n_above_max);
    RUN_TEST(test_innovation_rejects_nan_in_h);
    RUN_TEST(test_innovation_rejects_nan_r);
    RUN_TEST(test_innovation_rejects_zero_r);
    RUN_TEST(test_innovation_rejects_nan_in_ud);
    RUN_TEST(test_innovation_rejects_negative_d);
    RUN_TEST(test_innovation_reports_overflow);
    RUN_TEST(test_bierman_rejects_null_ud);
    RUN_TEST(test_bierman_rejects_null_h);
    RUN_TEST(test_bierman_rejects_null_work);
    RUN_TEST(test_bierman_rejects_null_dx);
    RUN_TEST(test_bierman_rejects_n_zero);
    RUN_TEST(test_bierman_rejects_n_above_max);
    RUN_TEST(test_bierman_rejects_infinite_h);
    RUN_TEST(test_bierman_rejects_nan_r);
    RUN_TEST(test_bierman_rejects_nan_residual);
    RUN_TEST(test_bierman_rejects_negative_r);
    RUN_TEST(test_bierman_rejects_nan_in_ud);
    RUN_TEST(test_bierman_rejects_zero_d);
    RUN_TEST(test_bierman_reports_overflow_of_innovation_variance);
    RUN_TEST(test_bierman_reports_underflow_of_new_d);
    RUN_TEST(test_bierman_reports_overflow_of_correction);
    RUN_TEST(test_bierman_reports_overflow_of_new_u);
    RUN_TEST(test_bierman_accepts_new_u_just_below_overflow);
    RUN_TEST(test_bierman_accepts_null_optional_outputs);
    RUN_TEST(test_thornton_rejects_null_ud);
    RUN_TEST(test_thornton_rejects_null_phi);
    RUN_TEST(test_thornton_rejects_null_work);
    RUN_TEST(test_thornton_rejects_null_g_with_noise);
    RUN_TEST(test_thornton_rejects_null_q_with_noise);
    RUN_TEST(test_thornton_rejects_n_zero);
    RUN_TEST(test_thornton_rejects_n_above_max);
    RUN_TEST(test_thornton_rejects_p_above_max);
    RUN_TEST(test_thornton_rejects_ld_phi_below_n);
    RUN_TEST(test_thornton_rejects_ld_g_below_p);
    RUN_TEST(test_thornton_rejects_nan_in_phi);
    RUN_TEST(test_thornton_rejects_infinite_g);
    RUN_TEST(test_thornton_rejects_nan_q);
    RUN_TEST(test_thornton_rejects_nan_in_ud);
    RUN_TEST(test_thornton_rejects_negative_d);
    RUN_TEST(test_thornton_rejects_negative_q);
    RUN_TEST(test_thornton_reports_singular_prediction);
    RUN_TEST(test_thornton_reports_rank_loss_within_rounding);
    RUN_TEST(test_thornton_accepts_rank_just_above_rounding);
    RUN_TEST(test_thornton_reports_underflow_of_new_d);
    RUN_TEST(test_thornton_accepts_new_d_at_smallest_normal);
    RUN_TEST(test_thornton_reports_overflow);
    RUN_TEST(test_thornton_accepts_no_noise_with_null_g_and_q);
    RUN_TEST(test_thornton_accepts_zero_q);
    return UNITY_END();
}
