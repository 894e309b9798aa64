/*
 * test_ud_golden.c -- the U-D kernels against the numpy golden vectors
 * (tests/golden/ud_golden.[ch], tools/igi/reference/gen_ud_golden.py): factor
 * and rebuild, Thornton time update, Bierman measurement update, the
 * innovation and the variances, for n = 1..17 well-conditioned systems and
 * ill-conditioned ones (variances over 20 decades, very precise
 * measurements).  Every output buffer carries guard words.  Bounds and
 * their reasons: ud_tol.h.
 */
#include "unity.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "conv_cov.h"
#include "igi/ud.h"
#include "ud_golden.h"
#include "ud_test_util.h"
#include "ud_tol.h"

static igi_ud_work g_work;
static conv_work g_cwork;

/* Inputs of one golden case converted to igi_real. */
typedef struct ut_case {
    const ud_golden_case *c;
    ut_mat p0;
    ut_mat phi;
    igi_real g[IGI_MAX_STATES][IGI_MAX_NOISE];
    igi_real q[IGI_MAX_NOISE];
    igi_real h[IGI_MAX_STATES];
    igi_real r;
    igi_real res;
} ut_case;

static ut_case g_case;

/* Printed for the record: the worst e / (n eps) over the cases held to
 * UT_TOL, and the worst fraction of its bound over all cases. */
static double g_worst;
static double g_worst_frac;

static void load(const ud_golden_case *c)
{
    memset(&g_case, 0, sizeof g_case);
    g_case.c = c;
    ut_unpack(c->n, c->p0, &g_case.p0[0][0]);
    ut_mat_from_double(c->n, c->n, c->phi, &g_case.phi[0][0], UT_LD);
    if (c->p > 0U) {
        ut_mat_from_double(c->n, c->p, c->g, &g_case.g[0][0], IGI_MAX_NOISE);
        ut_from_double(g_case.q, c->q, c->p);
    }
    ut_from_double(g_case.h, c->h, c->n);
    g_case.r = (igi_real)c->r;
    g_case.res = (igi_real)c->residual;
}

/* Record e against the bound tol for dimension n; fail with the case name. */
static void check_err(double e, double tol, size_t n, const char *what)
{
    char msg[160];
    const double ratio = e / ((double)n * (double)IGI_REAL_EPS);
    if (tol <= UT_TOL(n) && !(ratio <= g_worst)) {
        g_worst = ratio;
    }
    if (!(e / tol <= g_worst_frac)) {
        g_worst_frac = e / tol;
    }
    (void)snprintf(msg, sizeof msg, "%s %s: error %.3g > bound %.3g",
                   g_case.c->name, what, e, tol);
    TEST_ASSERT_TRUE_MESSAGE(e <= tol, msg);
}

/* Every element of a full buffer outside the n x n block still holds the
 * sentinel (the rows' tails and the guard words after the last row). */
static int full_guard_ok(const ut_full *b, size_t n)
{
    size_t i, j;
    for (i = 0U; i < IGI_MAX_STATES; ++i) {
        for (j = 0U; j < UT_LD; ++j) {
            if ((i >= n || j >= n) && !(b->v[i * UT_LD + j] == UT_SENTINEL)) {
                return 0;
            }
        }
    }
    return ut_guard_ok(b->v, IGI_MAX_STATES * UT_LD);
}

static void full_guard_set(ut_full *b)
{
    size_t i;
    for (i = 0U; i < IGI_MAX_STATES * UT_LD + UT_GUARD; ++i) {
        b->v[i] = UT_SENTINEL;
    }
}

/* Factor the case's P0 into out (guarded). */
static void factor_p0(ut_packed *out)
{
    const size_t n = g_case.c->n;
    ut_guard_set(out->v, IGI_UD_LEN(n));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_factor(n, &g_case.p0[0][0], UT_LD, out->v));
    TEST_ASSERT_TRUE_MESSAGE(ut_guard_ok(out->v, IGI_UD_LEN(n)), "guard after ud");
}

static void time_update(ut_packed *ud)
{
    const ud_golden_case *c = g_case.c;
    TEST_ASSERT_EQUAL_INT(IGI_OK,
        igi_ud_thornton(c->n, ud->v, &g_case.phi[0][0], UT_LD, c->p,
                        c->p > 0U ? &g_case.g[0][0] : NULL, IGI_MAX_NOISE,
                        c->p > 0U ? g_case.q : NULL, &g_work));
    TEST_ASSERT_TRUE_MESSAGE(ut_guard_ok(ud->v, IGI_UD_LEN(c->n)), "guard after ud");
}

static void rebuild(const ut_packed *ud, ut_full *p)
{
    const size_t n = g_case.c->n;
    full_guard_set(p);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_to_cov(n, ud->v, p->v, UT_LD));
    TEST_ASSERT_TRUE_MESSAGE(full_guard_ok(p, n), "guard around P");
}

void setUp(void)
{
    g_worst = 0.0;
    g_worst_frac = 0.0;
}

void tearDown(void)
{
}

static void report(const char *what)
{
    printf("  [%s] worst error / (n eps) = %.3g (cases bound by UT_TOL); "
           "worst error / bound = %.3g\n", what, g_worst, g_worst_frac);
}

static void test_golden_set_covers_n_1_to_17_and_ill_conditioned(void)
{
    unsigned seen = 0U;
    size_t i, ill = 0U;
    for (i = 0U; i < ud_golden_case_count; ++i) {
        const ud_golden_case *c = &ud_golden_cases[i];
        TEST_ASSERT_TRUE(c->n >= 1U && c->n <= IGI_MAX_STATES);
        TEST_ASSERT_TRUE(c->p <= IGI_MAX_NOISE);
        if (c->kind == UD_GOLDEN_WELL) {
            seen |= 1U << (c->n - 1U);
        } else {
            ++ill;
        }
    }
    TEST_ASSERT_EQUAL_UINT(0x1FFFFU, seen);
    TEST_ASSERT_TRUE(ill >= 4U);
}

static void test_factor_then_rebuild_reproduces_p0(void)
{
    size_t i;
    for (i = 0U; i < ud_golden_case_count; ++i) {
        ut_packed ud;
        ut_full p;
        load(&ud_golden_cases[i]);
        factor_p0(&ud);
        rebuild(&ud, &p);
        check_err(ut_scaled_err(g_case.c->n, p.v, UT_LD, g_case.c->p0),
                  UT_TOL(g_case.c->n), g_case.c->n, "factor/rebuild");
    }
    report("factor/rebuild");
}

/* Independent of igi_ud_to_cov: form U (unit upper, zero below) and D
 * explicitly, multiply in double, and check D > 0. */
static void test_factor_gives_unit_upper_u_and_positive_d(void)
{
    size_t i, j, k, t;
    for (t = 0U; t < ud_golden_case_count; ++t) {
        ut_packed ud;
        double u[IGI_MAX_STATES][IGI_MAX_STATES];
        double worst = 0.0;
        size_t n;
        load(&ud_golden_cases[t]);
        n = g_case.c->n;
        factor_p0(&ud);
        for (i = 0U; i < n; ++i) {
            for (j = 0U; j < n; ++j) {
                u[i][j] = (i == j) ? 1.0 : (i < j ? (double)ud.v[IGI_UD_IDX(i, j)] : 0.0);
            }
            TEST_ASSERT_TRUE_MESSAGE(ud.v[IGI_UD_IDX(i, i)] > IGI_R(0.0), "D > 0");
        }
        for (i = 0U; i < n; ++i) {
            for (j = 0U; j < n; ++j) {
                double sum = 0.0;
                double scale;
                double e;
                for (k = 0U; k < n; ++k) {
                    sum += u[i][k] * (double)ud.v[IGI_UD_IDX(k, k)] * u[j][k];
                }
                scale = sqrt((double)g_case.p0[i][i] * (double)g_case.p0[j][j]);
                e = fabs(sum - (double)g_case.p0[i][j]) / scale;
                worst = e > worst ? e : worst;
            }
        }
        check_err(worst, UT_TOL(n), n, "explicit U D U^T");
    }
    report("explicit U D U^T");
}

static void test_thornton_matches_numpy_time_update(void)
{
    size_t i;
    for (i = 0U; i < ud_golden_case_count; ++i) {
        ut_packed ud;
        ut_full p;
        load(&ud_golden_cases[i]);
        factor_p0(&ud);
        time_update(&ud);
        TEST_ASSERT_TRUE_MESSAGE(ut_min_d(g_case.c->n, ud.v) > 0.0, "D > 0");
        rebuild(&ud, &p);
        check_err(ut_scaled_err(g_case.c->n, p.v, UT_LD, g_case.c->p_time),
                  UT_TOL(g_case.c->n), g_case.c->n, "Thornton P");
    }
    report("Thornton");
}

/* Bound on the measurement update: see ud_tol.h (UT_TOL_MEAS). */
static double meas_tol(const ud_golden_case *c)
{
    return c->kind == UD_GOLDEN_ILL_DIRECT ? UT_TOL_DIRECT(c->n, c->innov_var / c->r)
                                           : UT_TOL(c->n);
}

static void test_bierman_matches_numpy_measurement_update(void)
{
    size_t t, i;
    for (t = 0U; t < ud_golden_case_count; ++t) {
        ut_packed ud;
        ut_full p;
        ut_vec dx;
        igi_real s = IGI_R(-1.0);
        igi_real nu = IGI_R(-1.0);
        double worst_dx = 0.0;
        size_t n;
        const ud_golden_case *c;
        load(&ud_golden_cases[t]);
        c = g_case.c;
        n = c->n;
        factor_p0(&ud);
        time_update(&ud);
        ut_guard_set(dx.v, n);
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_bierman(n, ud.v, g_case.h, g_case.res,
                                                     g_case.r, &g_work, dx.v, &s, &nu));
        TEST_ASSERT_TRUE_MESSAGE(ut_guard_ok(ud.v, IGI_UD_LEN(n)), "guard after ud");
        TEST_ASSERT_TRUE_MESSAGE(ut_guard_ok(dx.v, n), "guard after dx");
        TEST_ASSERT_TRUE_MESSAGE(ut_min_d(n, ud.v) > 0.0, "D > 0");
        rebuild(&ud, &p);
        check_err(ut_scaled_err(n, p.v, UT_LD, c->p_meas), meas_tol(c), n, "Bierman P");
        /* s relative; dx in units of sqrt(P_time_ii) |residual| / sqrt(s),
         * the size of the correction a one-sigma-correlated state gets. */
        check_err(fabs((double)s - c->innov_var) / c->innov_var, UT_TOL(n), n, "s");
        for (i = 0U; i < n; ++i) {
            const double unit = sqrt(c->p_time[IGI_UD_IDX(i, i)]) *
                                fabs(c->residual) / sqrt(c->innov_var);
            const double e = fabs((double)dx.v[i] - c->dx[i]);
            if (unit > 0.0) {
                worst_dx = (e / unit > worst_dx) ? e / unit : worst_dx;
            } else {
                TEST_ASSERT_TRUE_MESSAGE(e == 0.0, "zero residual gives dx = 0");
            }
        }
        check_err(worst_dx, meas_tol(c), n, "dx");
        check_err(fabs((double)nu - c->residual / sqrt(c->innov_var)) /
                      (fabs(c->residual / sqrt(c->innov_var)) + 1.0),
                  UT_TOL(n), n, "normalized innovation");
    }
    report("Bierman");
}

static void test_innovation_matches_golden_and_leaves_factors_unchanged(void)
{
    size_t t;
    for (t = 0U; t < ud_golden_case_count; ++t) {
        ut_packed ud;
        ut_packed before;
        igi_real s[1 + UT_GUARD];
        const ud_golden_case *c;
        load(&ud_golden_cases[t]);
        c = g_case.c;
        factor_p0(&ud);
        time_update(&ud);
        before = ud;
        ut_guard_set(s, 1U);
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_innovation(c->n, ud.v, g_case.h, g_case.r,
                                                        &g_work, s));
        TEST_ASSERT_TRUE_MESSAGE(ut_guard_ok(s, 1U), "guard after innov_var");
        TEST_ASSERT_EQUAL_MEMORY(before.v, ud.v, sizeof ud.v);
        check_err(fabs((double)s[0] - c->innov_var) / c->innov_var, UT_TOL(c->n),
                  c->n, "innovation s");
    }
    report("innovation");
}

static void test_variances_equal_diagonal_of_rebuilt_p(void)
{
    size_t t, i;
    for (t = 0U; t < ud_golden_case_count; ++t) {
        ut_packed ud;
        ut_full p;
        ut_vec var;
        double worst = 0.0;
        size_t n;
        load(&ud_golden_cases[t]);
        n = g_case.c->n;
        factor_p0(&ud);
        time_update(&ud);
        rebuild(&ud, &p);
        ut_guard_set(var.v, n);
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_variances(n, ud.v, var.v));
        TEST_ASSERT_TRUE_MESSAGE(ut_guard_ok(var.v, n), "guard after var");
        for (i = 0U; i < n; ++i) {
            const double pii = (double)p.v[i * UT_LD + i];
            const double e = fabs((double)var.v[i] - pii) / pii;
            TEST_ASSERT_TRUE(var.v[i] > IGI_R(0.0));
            worst = e > worst ? e : worst;
        }
        check_err(worst, UT_TOL(n), n, "variances");
    }
    report("variances");
}

/* A measurement never increases a variance (P' = P - k k^T s), and the
 * result stays positive: checked on every golden case. */
static void test_bierman_never_increases_a_variance(void)
{
    size_t t, i;
    for (t = 0U; t < ud_golden_case_count; ++t) {
        ut_packed ud;
        ut_vec before;
        ut_vec after;
        ut_vec dx;
        size_t n;
        load(&ud_golden_cases[t]);
        n = g_case.c->n;
        factor_p0(&ud);
        time_update(&ud);
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_variances(n, ud.v, before.v));
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_bierman(n, ud.v, g_case.h, g_case.res,
                                                     g_case.r, &g_work, dx.v, NULL, NULL));
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_variances(n, ud.v, after.v));
        for (i = 0U; i < n; ++i) {
            /* rounding may lift an unobserved variance by a few eps */
            const double slack = UT_TOL(n) * (double)before.v[i];
            TEST_ASSERT_TRUE(after.v[i] > IGI_R(0.0));
            TEST_ASSERT_TRUE_MESSAGE((double)after.v[i] <= (double)before.v[i] + slack,
                                     g_case.c->name);
        }
    }
}

/* Phi = I and no noise: the time update must give back the same P. */
static void test_thornton_with_identity_and_no_noise_keeps_p(void)
{
    size_t t, i, j;
    for (t = 0U; t < ud_golden_case_count; ++t) {
        ut_packed ud;
        ut_full p;
        ut_mat eye;
        size_t n;
        load(&ud_golden_cases[t]);
        n = g_case.c->n;
        for (i = 0U; i < IGI_MAX_STATES; ++i) {
            for (j = 0U; j < UT_LD; ++j) {
                eye[i][j] = (i == j) ? IGI_R(1.0) : IGI_R(0.0);
            }
        }
        factor_p0(&ud);
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_thornton(n, ud.v, &eye[0][0], UT_LD, 0U,
                                                      NULL, 0U, NULL, &g_work));
        rebuild(&ud, &p);
        check_err(ut_scaled_err(n, p.v, UT_LD, g_case.c->p0), UT_TOL(n), n,
                  "identity time update");
    }
    report("identity time update");
}

/* The conventional C forms (used by the robustness case and the bench)
 * agree with numpy on the well-conditioned cases. */
static void test_conventional_forms_match_numpy_on_well_conditioned(void)
{
    size_t t;
    for (t = 0U; t < ud_golden_case_count; ++t) {
        ut_full pk;
        ut_full pj;
        ut_vec dx;
        const ud_golden_case *c = &ud_golden_cases[t];
        size_t n = c->n;
        if (c->kind != UD_GOLDEN_WELL) {
            continue;
        }
        load(c);
        memcpy(pk.v, &g_case.p0[0][0], sizeof g_case.p0);
        conv_time_update(n, pk.v, UT_LD, &g_case.phi[0][0], UT_LD, c->p,
                         &g_case.g[0][0], IGI_MAX_NOISE, g_case.q, &g_cwork);
        check_err(ut_scaled_err(n, pk.v, UT_LD, c->p_time), UT_TOL(n), n, "conv time");
        pj = pk;
        (void)conv_kalman_update(n, pk.v, UT_LD, g_case.h, g_case.res, g_case.r,
                                 &g_cwork, dx.v);
        check_err(ut_scaled_err(n, pk.v, UT_LD, c->p_meas), UT_TOL(n), n, "conv Kalman");
        (void)conv_joseph_update(n, pj.v, UT_LD, g_case.h, g_case.res, g_case.r,
                                 &g_cwork, dx.v);
        check_err(ut_scaled_err(n, pj.v, UT_LD, c->p_meas), UT_TOL(n), n, "conv Joseph");
    }
    report("conventional");
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_golden_set_covers_n_1_to_17_and_ill_conditioned);
    RUN_TEST(test_factor_then_rebuild_reproduces_p0);
    RUN_TEST(test_factor_gives_unit_upper_u_and_positive_d);
    RUN_TEST(test_thornton_matches_numpy_time_update);
    RUN_TEST(test_bierman_matches_numpy_measurement_update);
    RUN_TEST(test_innovation_matches_golden_and_leaves_factors_unchanged);
    RUN_TEST(test_variances_equal_diagonal_of_rebuilt_p);
    RUN_TEST(test_bierman_never_increases_a_variance);
    RUN_TEST(test_thornton_with_identity_and_no_noise_keeps_p);
    RUN_TEST(test_conventional_forms_match_numpy_on_well_conditioned);
    return UNITY_END();
}
