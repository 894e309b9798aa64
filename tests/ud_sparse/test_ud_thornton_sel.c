/*
 * test_ud_thornton_sel.c -- igi_ud_thornton_sel, the Thornton time update
 * for a G that selects states (noise input k drives state sel[k] alone),
 * and the structure the Thornton kernels exploit (zero entries of Phi,
 * columns of W that stay zero).
 *
 * The kernels claim the results of the plain dense algorithm: every term
 * they leave out is an exact zero and every remaining sum keeps the dense
 * order.  So the reference here is that dense algorithm, written out as
 * the textbook loops (row-major W = [Phi U | G], all n + p columns, rows
 * orthogonalized one at a time from the last up), and the comparison is
 * exact (==, which also equates -0 and +0).  A second check against the
 * conventional Phi P Phi^T + G Q G^T bounds the error itself.
 */
#include "unity.h"

#include <math.h>
#include <string.h>

#include "conv_cov.h"
#include "igi/ud.h"
#include "ud_test_util.h"
#include "ud_tol.h"

#define NS 17U

static igi_ud_work g_work;
static conv_work g_cwork;
static ut_mat g_p0;                         /* P of the test system       */
static igi_real g_ud0[IGI_UD_MAX_LEN];      /* its factors                */
static ut_mat g_phi;
static size_t g_sel[IGI_MAX_NOISE];
static igi_real g_q[IGI_MAX_NOISE];
static size_t g_p;                          /* noise inputs               */
static igi_real g_ud[IGI_UD_MAX_LEN + UT_GUARD];   /* output, guarded     */
static igi_real g_snap[IGI_UD_MAX_LEN + UT_GUARD];

/* Deterministic uniform numbers in [-1, 1). */
static unsigned long g_lcg;
static igi_real uniform(void)
{
    g_lcg = (g_lcg * 1103515245UL + 12345UL) & 0x7fffffffUL;
    return (igi_real)((double)g_lcg / 1073741824.0 - 1.0);
}

/* P0 = B B^T / n + I / 2 (well conditioned, dense U). */
static void make_p0(void)
{
    igi_real b[IGI_MAX_STATES][IGI_MAX_STATES];
    size_t i, j, k;
    for (i = 0U; i < NS; ++i) {
        for (j = 0U; j < NS; ++j) {
            b[i][j] = uniform();
        }
    }
    memset(g_p0, 0, sizeof g_p0);
    for (i = 0U; i < NS; ++i) {
        for (j = 0U; j < NS; ++j) {
            igi_real s = (i == j) ? IGI_R(0.5) : IGI_R(0.0);
            for (k = 0U; k < NS; ++k) {
                s += b[i][k] * b[j][k] / (igi_real)NS;
            }
            g_p0[i][j] = s;
        }
    }
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_factor(NS, &g_p0[0][0], UT_LD, g_ud0));
}

/*
 * A transition matrix shaped like the navigation filter's: state 0 feeds
 * nothing (column 0 is e_0), states 9 and 10 form a closed block, rows 11
 * to 13 are identity rows, about half the other entries are zero.
 */
static void make_nav_like_phi(void)
{
    size_t i, j;
    memset(g_phi, 0, sizeof g_phi);
    for (i = 0U; i < NS; ++i) {
        for (j = 0U; j < NS; ++j) {
            const int block = (i == 9U || i == 10U) != (j == 9U || j == 10U);
            const int feeds = (j != 0U) && !block && ((i * 7U + j * 3U) % 5U != 0U)
                              && !(i >= 11U && i <= 13U);
            g_phi[i][j] = (i == j) ? IGI_R(1.0) + IGI_R(0.01) * uniform()
                                   : (feeds ? IGI_R(0.1) * uniform() : IGI_R(0.0));
        }
    }
}

/* The filter's noise inputs: every state but the first three. */
static void make_sel(void)
{
    size_t k;
    g_p = NS - 3U;
    for (k = 0U; k < g_p; ++k) {
        g_sel[k] = k + 3U;
        g_q[k] = IGI_R(0.25) + IGI_R(0.125) * uniform();
    }
    g_q[4] = IGI_R(0.0);                    /* q = 0 is allowed */
}

void setUp(void)
{
    g_lcg = 77208UL;
    make_p0();
    make_nav_like_phi();
    make_sel();
    memset(g_ud, 0, sizeof g_ud);
    memcpy(g_ud, g_ud0, sizeof g_ud0);
    ut_guard_set(g_ud, IGI_UD_LEN(NS));
}

void tearDown(void) {}

/* ---- the dense reference ------------------------------------------------- */

/* G of the selection written out (n x p, leading dimension IGI_MAX_NOISE). */
static void dense_g(size_t n, igi_real g[IGI_MAX_STATES][IGI_MAX_NOISE])
{
    size_t i, k;
    for (i = 0U; i < n; ++i) {
        for (k = 0U; k < IGI_MAX_NOISE; ++k) {
            g[i][k] = (k < g_p && g_sel[k] == i) ? IGI_R(1.0) : IGI_R(0.0);
        }
    }
}

/* The textbook Thornton update (inputs valid; returns 0, or -1 where the
 * kernel reports IGI_ERR_NUMERIC). */
static igi_real r_w[IGI_MAX_STATES][IGI_MAX_STATES + IGI_MAX_NOISE];
static igi_real r_dw[IGI_MAX_STATES + IGI_MAX_NOISE];
static igi_real r_dwv[IGI_MAX_STATES + IGI_MAX_NOISE];
static igi_real r_sig[IGI_MAX_STATES];
static int ref_thornton(size_t n, igi_real *ud, ut_mat phi, size_t p,
                        igi_real g[IGI_MAX_STATES][IGI_MAX_NOISE], const igi_real *q)
{
    igi_real out[IGI_UD_MAX_LEN];
    const size_t m = n + p;
    size_t i, j, k, l;
    for (i = 0U; i < n; ++i) {
        for (k = 0U; k < n; ++k) {
            igi_real sum = phi[i][k];
            for (l = 0U; l < k; ++l) {
                sum += phi[i][l] * ud[IGI_UD_IDX(l, k)];
            }
            r_w[i][k] = sum;
        }
        for (k = 0U; k < p; ++k) {
            r_w[i][n + k] = g[i][k];
        }
    }
    for (k = 0U; k < n; ++k) {
        r_dw[k] = ud[IGI_UD_IDX(k, k)];
    }
    for (k = 0U; k < p; ++k) {
        r_dw[n + k] = q[k];
    }
    for (j = 0U; j < n; ++j) {
        igi_real sum = IGI_R(0.0);
        for (k = 0U; k < m; ++k) {
            sum += r_dw[k] * r_w[j][k] * r_w[j][k];
        }
        r_sig[j] = sum;
    }
    for (j = n; j-- > 0U;) {
        igi_real dj = IGI_R(0.0);
        for (k = 0U; k < m; ++k) {
            r_dwv[k] = r_dw[k] * r_w[j][k];
            dj += r_dwv[k] * r_w[j][k];
        }
        if (!(dj > IGI_REAL_EPS * IGI_REAL_EPS * r_sig[j])) {
            return -1;
        }
        out[IGI_UD_IDX(j, j)] = dj;
        for (i = 0U; i < j; ++i) {
            igi_real dot = IGI_R(0.0);
            igi_real u;
            for (k = 0U; k < m; ++k) {
                dot += r_w[i][k] * r_dwv[k];
            }
            u = dot / dj;
            out[IGI_UD_IDX(i, j)] = u;
            for (k = 0U; k < m; ++k) {
                r_w[i][k] -= u * r_w[j][k];
            }
        }
    }
    memcpy(ud, out, IGI_UD_LEN(n) * sizeof out[0]);
    return 0;
}

/* Elements equal (==: exact, -0 == +0): the count of those that are not. */
static void assert_same_values(size_t n, const igi_real *a, const igi_real *b)
{
    size_t i;
    int differ = 0;
    for (i = 0U; i < IGI_UD_LEN(n); ++i) {
        differ += !(a[i] == b[i]);
    }
    TEST_ASSERT_EQUAL_INT_MESSAGE(0, differ, "elements differing from the dense algorithm");
}

/* ---- results ----------------------------------------------------------- */

static void test_thornton_sel_equals_the_dense_algorithm_on_a_sparse_phi(void)
{
    igi_real g[IGI_MAX_STATES][IGI_MAX_NOISE];
    igi_real ref[IGI_UD_MAX_LEN];
    memcpy(ref, g_ud0, sizeof ref);
    dense_g(NS, g);
    TEST_ASSERT_EQUAL_INT(0, ref_thornton(NS, ref, g_phi, g_p, g, g_q));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_thornton_sel(NS, g_ud, &g_phi[0][0], UT_LD,
                                                      g_p, g_sel, g_q, &g_work));
    assert_same_values(NS, g_ud, ref);
    TEST_ASSERT_TRUE(ut_guard_ok(g_ud, IGI_UD_LEN(NS)));
}

/* Every state driven, a dense Phi: nothing to skip but the G triangle. */
static void test_thornton_sel_equals_the_dense_algorithm_with_all_states_driven(void)
{
    igi_real g[IGI_MAX_STATES][IGI_MAX_NOISE];
    igi_real ref[IGI_UD_MAX_LEN];
    size_t i, j;
    for (i = 0U; i < NS; ++i) {
        for (j = 0U; j < NS; ++j) {
            g_phi[i][j] = ((i == j) ? IGI_R(1.0) : IGI_R(0.0)) + IGI_R(0.1) * uniform();
        }
        g_sel[i] = i;
        g_q[i] = IGI_R(0.5);
    }
    g_p = NS;
    memcpy(ref, g_ud0, sizeof ref);
    dense_g(NS, g);
    TEST_ASSERT_EQUAL_INT(0, ref_thornton(NS, ref, g_phi, g_p, g, g_q));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_thornton_sel(NS, g_ud, &g_phi[0][0], UT_LD,
                                                      g_p, g_sel, g_q, &g_work));
    assert_same_values(NS, g_ud, ref);
}

/* igi_ud_thornton, given the same G written out, and on a dense G with
 * zero entries, also equals the dense algorithm. */
static void test_thornton_with_dense_g_equals_the_dense_algorithm(void)
{
    igi_real g[IGI_MAX_STATES][IGI_MAX_NOISE];
    igi_real ref[IGI_UD_MAX_LEN];
    size_t i, k;
    dense_g(NS, g);
    memcpy(ref, g_ud0, sizeof ref);
    TEST_ASSERT_EQUAL_INT(0, ref_thornton(NS, ref, g_phi, g_p, g, g_q));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_thornton(NS, g_ud, &g_phi[0][0], UT_LD, g_p,
                                                  &g[0][0], IGI_MAX_NOISE, g_q, &g_work));
    assert_same_values(NS, g_ud, ref);

    for (i = 0U; i < NS; ++i) {              /* dense G, some zeros */
        for (k = 0U; k < 6U; ++k) {
            g[i][k] = ((i + k) % 3U == 0U) ? IGI_R(0.0) : uniform();
        }
    }
    memcpy(g_ud, g_ud0, sizeof g_ud0);
    memcpy(ref, g_ud0, sizeof ref);
    TEST_ASSERT_EQUAL_INT(0, ref_thornton(NS, ref, g_phi, 6U, g, g_q));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_thornton(NS, g_ud, &g_phi[0][0], UT_LD, 6U,
                                                  &g[0][0], IGI_MAX_NOISE, g_q, &g_work));
    assert_same_values(NS, g_ud, ref);
}

/*
 * Against the conventional form: U'D'U'^T = Phi P0 Phi^T + G Q G^T within
 * 2 UT_TOL(n) in the scaled measure (each of the two computations is within
 * UT_TOL(n) of the exact result, ud_tol.h).
 */
static void test_thornton_sel_matches_the_conventional_time_update(void)
{
    igi_real g[IGI_MAX_STATES][IGI_MAX_NOISE];
    ut_mat p, pc;
    dense_g(NS, g);
    memcpy(pc, g_p0, sizeof pc);
    conv_time_update(NS, &pc[0][0], UT_LD, &g_phi[0][0], UT_LD, g_p, &g[0][0],
                     IGI_MAX_NOISE, g_q, &g_cwork);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_thornton_sel(NS, g_ud, &g_phi[0][0], UT_LD,
                                                      g_p, g_sel, g_q, &g_work));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_to_cov(NS, g_ud, &p[0][0], UT_LD));
    TEST_ASSERT_TRUE(ut_scaled_err_full(NS, &p[0][0], &pc[0][0], UT_LD) <= 2.0 * UT_TOL(NS));
}

static void test_thornton_sel_accepts_no_noise_with_null_sel_and_q(void)
{
    igi_real g[IGI_MAX_STATES][IGI_MAX_NOISE];
    igi_real ref[IGI_UD_MAX_LEN];
    memcpy(ref, g_ud0, sizeof ref);
    dense_g(NS, g);
    TEST_ASSERT_EQUAL_INT(0, ref_thornton(NS, ref, g_phi, 0U, g, g_q));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_thornton_sel(NS, g_ud, &g_phi[0][0], UT_LD,
                                                      0U, NULL, NULL, &g_work));
    assert_same_values(NS, g_ud, ref);
}

/* ---- errors: status, and ud exactly as it was ----------------------------- */

static igi_status call_sel(size_t n, igi_real *ud, const igi_real *phi, size_t ld,
                           size_t p, const size_t *sel, const igi_real *q,
                           igi_ud_work *w)
{
    memcpy(g_snap, g_ud, sizeof g_ud);
    return igi_ud_thornton_sel(n, ud, phi, ld, p, sel, q, w);
}

#define EXPECT_ERR(code, call)                                        \
    do {                                                              \
        TEST_ASSERT_EQUAL_INT((code), (call));                        \
        TEST_ASSERT_EQUAL_MEMORY(g_snap, g_ud, sizeof g_ud);          \
    } while (0)

#define PHI_ (&g_phi[0][0])

static void test_thornton_sel_rejects_null_ud(void)
{ EXPECT_ERR(IGI_ERR_NULL, call_sel(NS, NULL, PHI_, UT_LD, g_p, g_sel, g_q, &g_work)); }
static void test_thornton_sel_rejects_null_phi(void)
{ EXPECT_ERR(IGI_ERR_NULL, call_sel(NS, g_ud, NULL, UT_LD, g_p, g_sel, g_q, &g_work)); }
static void test_thornton_sel_rejects_null_work(void)
{ EXPECT_ERR(IGI_ERR_NULL, call_sel(NS, g_ud, PHI_, UT_LD, g_p, g_sel, g_q, NULL)); }
static void test_thornton_sel_rejects_null_sel_with_noise(void)
{ EXPECT_ERR(IGI_ERR_NULL, call_sel(NS, g_ud, PHI_, UT_LD, g_p, NULL, g_q, &g_work)); }
static void test_thornton_sel_rejects_null_q_with_noise(void)
{ EXPECT_ERR(IGI_ERR_NULL, call_sel(NS, g_ud, PHI_, UT_LD, g_p, g_sel, NULL, &g_work)); }
static void test_thornton_sel_rejects_n_zero(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, call_sel(0U, g_ud, PHI_, UT_LD, g_p, g_sel, g_q, &g_work)); }
static void test_thornton_sel_rejects_n_above_max(void)
{
    EXPECT_ERR(IGI_ERR_DIMENSION, call_sel(IGI_MAX_STATES + 1U, g_ud, PHI_, UT_LD, g_p, g_sel,
                                           g_q, &g_work));
}
static void test_thornton_sel_rejects_p_above_max(void)
{
    EXPECT_ERR(IGI_ERR_DIMENSION, call_sel(NS, g_ud, PHI_, UT_LD, IGI_MAX_NOISE + 1U, g_sel,
                                           g_q, &g_work));
}
static void test_thornton_sel_rejects_ld_phi_below_n(void)
{ EXPECT_ERR(IGI_ERR_DIMENSION, call_sel(NS, g_ud, PHI_, NS - 1U, g_p, g_sel, g_q, &g_work)); }
static void test_thornton_sel_rejects_state_index_out_of_range(void)
{
    g_sel[g_p - 1U] = NS;
    EXPECT_ERR(IGI_ERR_RANGE, call_sel(NS, g_ud, PHI_, UT_LD, g_p, g_sel, g_q, &g_work));
}
static void test_thornton_sel_rejects_repeated_state(void)
{
    g_sel[2] = g_sel[1];
    EXPECT_ERR(IGI_ERR_RANGE, call_sel(NS, g_ud, PHI_, UT_LD, g_p, g_sel, g_q, &g_work));
}
static void test_thornton_sel_rejects_decreasing_states(void)
{
    const size_t t = g_sel[0];
    g_sel[0] = g_sel[1];
    g_sel[1] = t;
    EXPECT_ERR(IGI_ERR_RANGE, call_sel(NS, g_ud, PHI_, UT_LD, g_p, g_sel, g_q, &g_work));
}
static void test_thornton_sel_rejects_nan_in_phi(void)
{
    g_phi[5][0] = (igi_real)NAN;   /* a structurally zero place: still seen */
    EXPECT_ERR(IGI_ERR_NONFINITE, call_sel(NS, g_ud, PHI_, UT_LD, g_p, g_sel, g_q, &g_work));
}
static void test_thornton_sel_rejects_infinite_phi(void)
{
    g_phi[16][16] = (igi_real)INFINITY;
    EXPECT_ERR(IGI_ERR_NONFINITE, call_sel(NS, g_ud, PHI_, UT_LD, g_p, g_sel, g_q, &g_work));
}
static void test_thornton_sel_rejects_nan_q(void)
{
    g_q[3] = (igi_real)NAN;
    EXPECT_ERR(IGI_ERR_NONFINITE, call_sel(NS, g_ud, PHI_, UT_LD, g_p, g_sel, g_q, &g_work));
}
static void test_thornton_sel_rejects_nan_in_ud(void)
{
    g_ud[IGI_UD_IDX(2, 9)] = (igi_real)NAN;
    EXPECT_ERR(IGI_ERR_NONFINITE, call_sel(NS, g_ud, PHI_, UT_LD, g_p, g_sel, g_q, &g_work));
}
static void test_thornton_sel_rejects_negative_d(void)
{
    g_ud[IGI_UD_IDX(4, 4)] = IGI_R(-1.0);
    EXPECT_ERR(IGI_ERR_NOT_POSDEF, call_sel(NS, g_ud, PHI_, UT_LD, g_p, g_sel, g_q, &g_work));
}
static void test_thornton_sel_rejects_negative_q(void)
{
    g_q[0] = IGI_R(-0.125);
    EXPECT_ERR(IGI_ERR_NOT_POSITIVE, call_sel(NS, g_ud, PHI_, UT_LD, g_p, g_sel, g_q, &g_work));
}
/* Rows 1 and 2 of Phi equal and neither state driven: P' singular. */
static void test_thornton_sel_reports_singular_prediction(void)
{
    size_t j;
    for (j = 0U; j < NS; ++j) {
        g_phi[2][j] = g_phi[1][j];
    }
    EXPECT_ERR(IGI_ERR_NUMERIC, call_sel(NS, g_ud, PHI_, UT_LD, g_p, g_sel, g_q, &g_work));
}
static void test_thornton_sel_reports_overflow(void)
{
    g_phi[3][3] = IGI_REAL_MAX;
    EXPECT_ERR(IGI_ERR_NUMERIC, call_sel(NS, g_ud, PHI_, UT_LD, g_p, g_sel, g_q, &g_work));
}

/* n = 1, D = MIN (the smallest normal), Phi = 1/2, the state driven with
 * q = 0: D' = MIN / 4 underflows (the relative test alone would pass it);
 * with D = 4 MIN, D' = MIN is accepted. */
static void test_thornton_sel_reports_underflow_of_new_d(void)
{
    ut_mat phi;
    const size_t sel1 = 0U;
    const igi_real q0 = IGI_R(0.0);
    memset(phi, 0, sizeof phi);
    phi[0][0] = IGI_R(0.5);
    g_ud[0] = IGI_REAL_MIN;
    EXPECT_ERR(IGI_ERR_NUMERIC, call_sel(1U, g_ud, &phi[0][0], UT_LD, 1U, &sel1, &q0, &g_work));
    g_ud[0] = IGI_R(4.0) * IGI_REAL_MIN;
    TEST_ASSERT_EQUAL_INT(IGI_OK, call_sel(1U, g_ud, &phi[0][0], UT_LD, 1U, &sel1, &q0,
                                           &g_work));
    TEST_ASSERT_TRUE(g_ud[0] == IGI_REAL_MIN);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_thornton_sel_equals_the_dense_algorithm_on_a_sparse_phi);
    RUN_TEST(test_thornton_sel_equals_the_dense_algorithm_with_all_states_driven);
    RUN_TEST(test_thornton_with_dense_g_equals_the_dense_algorithm);
    RUN_TEST(test_thornton_sel_matches_the_conventional_time_update);
    RUN_TEST(test_thornton_sel_accepts_no_noise_with_null_sel_and_q);
    RUN_TEST(test_thornton_sel_rejects_null_ud);
    RUN_TEST(test_thornton_sel_rejects_null_phi);
    RUN_TEST(test_thornton_sel_rejects_null_work);
    RUN_TEST(test_thornton_sel_rejects_null_sel_with_noise);
    RUN_TEST(test_thornton_sel_rejects_null_q_with_noise);
    RUN_TEST(test_thornton_sel_rejects_n_zero);
    RUN_TEST(test_thornton_sel_rejects_n_above_max);
    RUN_TEST(test_thornton_sel_rejects_p_above_max);
    RUN_TEST(test_thornton_sel_rejects_ld_phi_below_n);
    RUN_TEST(test_thornton_sel_rejects_state_index_out_of_range);
    RUN_TEST(test_thornton_sel_rejects_repeated_state);
    RUN_TEST(test_thornton_sel_rejects_decreasing_states);
    RUN_TEST(test_thornton_sel_rejects_nan_in_phi);
    RUN_TEST(test_thornton_sel_rejects_infinite_phi);
    RUN_TEST(test_thornton_sel_rejects_nan_q);
    RUN_TEST(test_thornton_sel_rejects_nan_in_ud);
    RUN_TEST(test_thornton_sel_rejects_negative_d);
    RUN_TEST(test_thornton_sel_rejects_negative_q);
    RUN_TEST(test_thornton_sel_reports_singular_prediction);
    RUN_TEST(test_thornton_sel_reports_overflow);
    RUN_TEST(test_thornton_sel_reports_underflow_of_new_d);
    return UNITY_END();
}
