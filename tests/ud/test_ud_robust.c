/*
 * test_ud_robust.c -- the robustness case: why the filter carries U-D
 * factors instead of P.
 *
 * Sequence (tests/golden/ud_golden.c, gen_ud_golden.py): 4 states (position
 * ft, velocity ft/s, acceleration bias ft/s^2, clock bias ft), dt = 1 s; the
 * position prior is 2^33 ft^2 (sigma 92,700 ft) and a pseudo-range-like
 * measurement of position + clock has r = 2^-7 ft^2 (sigma 0.09 ft): each
 * step is a time update and that measurement, UD_ROBUST_STEPS times.  The
 * reference is the 50-digit conventional result.
 *
 * The same sequence runs through the U-D kernels and through the
 * conventional simple-Kalman and Joseph forms (conv_cov.c), all in igi_real.
 * Asserted, in both builds: U-D keeps every D > 0 (so U D U^T is positive
 * definite) and stays within its bound of the reference (ud_tol.h,
 * UT_TOL_DIRECT); the conventional simple and Joseph forms are at least 100
 * times less accurate.  Float build: the conventional simple form loses
 * positive definiteness (its P has a non-positive LDL^T pivot); indeed the
 * exact P rounded to float is not positive definite (the smallest
 * conditional variance is 1.5e-8 of its variance, below FLT_EPSILON), which
 * only a factored form survives.  Double build: P, the rebuilt U D U^T and
 * the conventional P all stay positive definite (asserted: that is what
 * holds there); the conventional loss is accuracy only, 10^4 to 10^5 times
 * the U-D error.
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

#define RN UD_ROBUST_N

static igi_ud_work g_work;
static conv_work g_cwork;

typedef struct robust_in {
    ut_mat p0;
    ut_mat phi;
    igi_real g[IGI_MAX_STATES][IGI_MAX_NOISE];
    igi_real q[IGI_MAX_NOISE];
    igi_real h[IGI_MAX_STATES];
    igi_real r;
} robust_in;

static robust_in g_in;

/* Per-form results over the whole sequence. */
typedef struct robust_out {
    double err_max;        /* max over steps of the scaled error */
    double asym_max;       /* max scaled asymmetry */
    int first_not_pd;      /* first step whose P is not positive definite, -1 */
    double min_pivot_rel;  /* min over steps of (LDL^T pivot / diagonal) */
    double var_err_max;    /* max relative error of a variance */
} robust_out;

void setUp(void)
{
    memset(&g_in, 0, sizeof g_in);
    ut_unpack(RN, ud_robust_p0, &g_in.p0[0][0]);
    ut_mat_from_double(RN, RN, ud_robust_phi, &g_in.phi[0][0], UT_LD);
    ut_mat_from_double(RN, UD_ROBUST_P, ud_robust_g, &g_in.g[0][0], IGI_MAX_NOISE);
    ut_from_double(g_in.q, ud_robust_q, UD_ROBUST_P);
    ut_from_double(g_in.h, ud_robust_h, RN);
    g_in.r = (igi_real)ud_robust_r;
}

void tearDown(void)
{
}

/*
 * Positive definiteness of the computed matrix itself: LDL^T of its
 * symmetric part in double (exact enough for a 4x4 whose entries are
 * igi_real).  Returns the smallest pivot over its diagonal element (<= 0:
 * not positive definite).
 */
static double min_pivot_rel(const igi_real *p)
{
    double a[RN][RN];
    double worst = 1.0;
    size_t i, j, k;
    for (i = 0U; i < RN; ++i) {
        for (j = 0U; j < RN; ++j) {
            a[i][j] = 0.5 * ((double)p[i * UT_LD + j] + (double)p[j * UT_LD + i]);
        }
    }
    for (k = 0U; k < RN; ++k) {
        const double diag = (double)p[k * UT_LD + k];
        const double piv = a[k][k];
        const double rel = (diag > 0.0) ? piv / diag : -1.0;
        if (rel < worst) {
            worst = rel;
        }
        if (!(piv > 0.0)) {
            return worst;
        }
        for (i = k + 1U; i < RN; ++i) {
            for (j = k + 1U; j < RN; ++j) {
                a[i][j] -= a[i][k] * a[k][j] / piv;
            }
        }
    }
    return worst;
}

static void record(robust_out *o, int step, const igi_real *p)
{
    const double e = ut_scaled_err(RN, p, UT_LD, ud_robust_p_ref[step]);
    const double asym = ut_asym(RN, p, UT_LD);
    const double piv = min_pivot_rel(p);
    size_t i;
    for (i = 0U; i < RN; ++i) {
        const double ref = ud_robust_p_ref[step][IGI_UD_IDX(i, i)];
        const double ev = fabs((double)p[i * UT_LD + i] - ref) / ref;
        if (!(ev <= o->var_err_max)) {
            o->var_err_max = ev;
        }
    }
    if (!(e <= o->err_max)) {
        o->err_max = e;
    }
    if (asym > o->asym_max) {
        o->asym_max = asym;
    }
    if (piv < o->min_pivot_rel) {
        o->min_pivot_rel = piv;
    }
    if (!(piv > 0.0) && o->first_not_pd < 0) {
        o->first_not_pd = step;
    }
}

static void out_init(robust_out *o)
{
    o->err_max = 0.0;
    o->asym_max = 0.0;
    o->first_not_pd = -1;
    o->min_pivot_rel = 1.0;
    o->var_err_max = 0.0;
}

static void run_ud(robust_out *o, double *min_d)
{
    igi_real ud[IGI_UD_MAX_LEN];
    ut_full p;
    igi_real dx[RN];
    int k;
    out_init(o);
    *min_d = 1e300;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_factor(RN, &g_in.p0[0][0], UT_LD, ud));
    for (k = 0; k < UD_ROBUST_STEPS; ++k) {
        double d;
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_thornton(RN, ud, &g_in.phi[0][0], UT_LD,
                                                      UD_ROBUST_P, &g_in.g[0][0],
                                                      IGI_MAX_NOISE, g_in.q, &g_work));
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_bierman(RN, ud, g_in.h, IGI_R(0.0), g_in.r,
                                                     &g_work, dx, NULL, NULL));
        d = ut_min_d(RN, ud);
        if (d < *min_d) {
            *min_d = d;
        }
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_ud_to_cov(RN, ud, p.v, UT_LD));
        record(o, k, p.v);
    }
}

static void run_conv(robust_out *o, int joseph)
{
    ut_full p;
    igi_real dx[RN];
    int k;
    out_init(o);
    memcpy(p.v, &g_in.p0[0][0], sizeof g_in.p0);
    for (k = 0; k < UD_ROBUST_STEPS; ++k) {
        conv_time_update(RN, p.v, UT_LD, &g_in.phi[0][0], UT_LD, UD_ROBUST_P,
                         &g_in.g[0][0], IGI_MAX_NOISE, g_in.q, &g_cwork);
        if (joseph) {
            (void)conv_joseph_update(RN, p.v, UT_LD, g_in.h, IGI_R(0.0), g_in.r,
                                     &g_cwork, dx);
        } else {
            (void)conv_kalman_update(RN, p.v, UT_LD, g_in.h, IGI_R(0.0), g_in.r,
                                     &g_cwork, dx);
        }
        record(o, k, p.v);
    }
}

/* s / r of the first measurement (the largest: later priors are small),
 * from the reference data in double. */
static double first_s_over_r(void)
{
    double pt[RN][RN];
    double s = ud_robust_r;
    size_t i, j, k, l;
    for (i = 0U; i < RN; ++i) {
        for (j = 0U; j < RN; ++j) {
            double sum = 0.0;
            for (k = 0U; k < RN; ++k) {
                for (l = 0U; l < RN; ++l) {
                    const size_t a = (k < l) ? k : l;
                    const size_t b = (k < l) ? l : k;
                    sum += ud_robust_phi[i * RN + k] * ud_robust_p0[IGI_UD_IDX(a, b)] *
                           ud_robust_phi[j * RN + l];
                }
            }
            for (k = 0U; k < UD_ROBUST_P; ++k) {
                sum += ud_robust_g[i * UD_ROBUST_P + k] * ud_robust_q[k] *
                       ud_robust_g[j * UD_ROBUST_P + k];
            }
            pt[i][j] = sum;
        }
    }
    for (i = 0U; i < RN; ++i) {
        for (j = 0U; j < RN; ++j) {
            s += ud_robust_h[i] * pt[i][j] * ud_robust_h[j];
        }
    }
    return s / ud_robust_r;
}

static void print_out(const char *name, const robust_out *o)
{
    printf("  %-20s error %.3g  variance error %.3g  asym %.3g  min pivot/diag %.3g"
           "  not PD from step %d\n", name, o->err_max, o->var_err_max, o->asym_max,
           o->min_pivot_rel, o->first_not_pd);
}

/* The reference P rounded to igi_real: is P even representable as a
 * positive definite matrix in this precision? */
static int rounded_reference_first_not_pd(void)
{
    robust_out o;
    ut_full p;
    int k;
    out_init(&o);
    for (k = 0; k < UD_ROBUST_STEPS; ++k) {
        ut_unpack(RN, ud_robust_p_ref[k], p.v);
        record(&o, k, p.v);
    }
    print_out("reference rounded", &o);
    return o.first_not_pd;
}

static void test_ud_stays_positive_definite_and_close_to_reference(void)
{
    robust_out ud;
    double min_d;
    const double tol = UT_TOL_DIRECT(RN, first_s_over_r());
    char msg[120];
    run_ud(&ud, &min_d);
    printf("  robust (%s): s/r = %.3g, U-D bound %.3g\n",
           IGI_REAL_IS_FLOAT ? "float" : "double", first_s_over_r(), tol);
    print_out("U-D", &ud);
    /* The factors are what the filter keeps: D > 0 makes U D U^T positive
     * definite exactly. */
    TEST_ASSERT_TRUE_MESSAGE(min_d > 0.0, "every D > 0 at every step");
#if IGI_REAL_IS_FLOAT
    /* The smallest conditional variance is 1.5e-8 of its variance, below
     * FLT_EPSILON: even the exact P rounded to float is not positive
     * definite, so no full-P float filter can keep it; only factors can. */
    TEST_ASSERT_TRUE_MESSAGE(rounded_reference_first_not_pd() >= 0,
                             "P itself not representable as PD in float");
#else
    TEST_ASSERT_EQUAL_INT_MESSAGE(-1, rounded_reference_first_not_pd(),
                                  "reference PD in double");
    TEST_ASSERT_EQUAL_INT_MESSAGE(-1, ud.first_not_pd, "rebuilt U D U^T PD in double");
#endif
    (void)snprintf(msg, sizeof msg, "U-D error %.3g > bound %.3g", ud.err_max, tol);
    TEST_ASSERT_TRUE_MESSAGE(ud.err_max <= tol, msg);
}

static void test_conventional_forms_are_measurably_worse(void)
{
    robust_out ud;
    robust_out kal;
    robust_out jos;
    double min_d;
    char msg[160];
    run_ud(&ud, &min_d);
    run_conv(&kal, 0);
    run_conv(&jos, 1);
    print_out("conventional Kalman", &kal);
    print_out("conventional Joseph", &jos);
    printf("  ratio conventional / U-D error: Kalman %.3g, Joseph %.3g\n",
           kal.err_max / ud.err_max, jos.err_max / ud.err_max);
    (void)snprintf(msg, sizeof msg, "Kalman %.3g vs U-D %.3g", kal.err_max, ud.err_max);
    TEST_ASSERT_TRUE_MESSAGE(kal.err_max >= 100.0 * ud.err_max, msg);
    (void)snprintf(msg, sizeof msg, "Joseph %.3g vs U-D %.3g", jos.err_max, ud.err_max);
    TEST_ASSERT_TRUE_MESSAGE(jos.err_max >= 100.0 * ud.err_max, msg);
#if IGI_REAL_IS_FLOAT
    TEST_ASSERT_TRUE_MESSAGE(kal.first_not_pd >= 0,
                             "float conventional Kalman loses positive definiteness");
#else
    TEST_ASSERT_EQUAL_INT_MESSAGE(-1, kal.first_not_pd,
                                  "double conventional Kalman stays positive definite");
#endif
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_ud_stays_positive_definite_and_close_to_reference);
    RUN_TEST(test_conventional_forms_are_measurably_worse);
    return UNITY_END();
}
