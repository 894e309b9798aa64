/*
 * test_nav_trig.c -- the firmware's polynomial sin/cos (nav_trig.c) against
 * the C library in double: accuracy over the whole accepted range, exact odd
 * and even symmetry, and its error paths.  (Bit-identity host vs target
 * follows from using only IEEE +,-,*,/ with -ffp-contract=off; this suite
 * runs on both.)
 */
#include <math.h>

#include "unity.h"
#include "igi_internal.h"

void setUp(void) {}
void tearDown(void) {}

/* Tolerance: 2 units of the type's epsilon, absolute (|sin|, |cos| <= 1),
 * which covers the argument reduction (|x| <= 8, error ~ ulp(x) / 2) and the
 * Horner rounding; the Taylor truncation on [-pi/4, pi/4] is below 1e-19. */
static void test_sincos_matches_libm_over_accepted_range(void)
{
    const double tol = 2.0 * (double)IGI_REAL_EPS;
    double worst = 0.0;
    int i;
    for (i = -8000; i <= 8000; ++i) {
        igi_real x = (igi_real)(i * 1.0e-3 + 3.7e-5 * (i % 7));
        igi_real s, c;
        double es, ec;
        if (IGI_FABS(x) > IGI_TRIG_MAX_ARG) {
            continue;
        }
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_trig_sincos(x, &s, &c));
        es = fabs((double)s - sin((double)x));
        ec = fabs((double)c - cos((double)x));
        if (es > worst) {
            worst = es;
        }
        if (ec > worst) {
            worst = ec;
        }
    }
    TEST_ASSERT_DOUBLE_WITHIN(tol, 0.0, worst);
}

/* Small arguments keep relative accuracy (sin x ~ x). */
static void test_sincos_small_arguments_relative_accuracy(void)
{
    const igi_real xs[4] = { IGI_R(1.0e-9), IGI_R(-3.0e-6), IGI_R(2.5e-4), IGI_R(0.01) };
    int k;
    for (k = 0; k < 4; ++k) {
        igi_real s, c;
        double ref = sin((double)xs[k]);
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_trig_sincos(xs[k], &s, &c));
        TEST_ASSERT_DOUBLE_WITHIN(2.0 * (double)IGI_REAL_EPS * fabs(ref), ref, (double)s);
        TEST_ASSERT_DOUBLE_WITHIN(2.0 * (double)IGI_REAL_EPS, cos((double)xs[k]), (double)c);
    }
}

/* sin(-x) == -sin(x) and cos(-x) == cos(x) bit for bit (the reduction is
 * symmetric), so east/west and north/south results mirror exactly. */
static void test_sincos_is_exactly_odd_and_even(void)
{
    int i;
    for (i = 1; i <= 800; ++i) {
        igi_real x = (igi_real)(i * 0.00997);
        igi_real sp, cp, sm, cm;
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_trig_sincos(x, &sp, &cp));
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_trig_sincos(-x, &sm, &cm));
        TEST_ASSERT_TRUE(sm == -sp);
        TEST_ASSERT_TRUE(cm == cp);
    }
}

static void test_sincos_rejects_null_outputs(void)
{
    igi_real s = IGI_R(5.0), c = IGI_R(5.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_trig_sincos(IGI_R(0.5), NULL, &c));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_trig_sincos(IGI_R(0.5), &s, NULL));
    TEST_ASSERT_TRUE(s == IGI_R(5.0) && c == IGI_R(5.0));
}

static void test_sincos_rejects_nonfinite_argument(void)
{
    igi_real s = IGI_R(5.0), c = IGI_R(5.0);
    volatile igi_real zero = IGI_R(0.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_trig_sincos(zero / zero, &s, &c));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NONFINITE, igi_trig_sincos(IGI_R(1.0) / zero, &s, &c));
    TEST_ASSERT_TRUE(s == IGI_R(5.0) && c == IGI_R(5.0));
}

static void test_sincos_rejects_argument_beyond_8_rad(void)
{
    igi_real s = IGI_R(5.0), c = IGI_R(5.0);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_trig_sincos(IGI_R(8.001), &s, &c));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_trig_sincos(IGI_R(-8.001), &s, &c));
    TEST_ASSERT_TRUE(s == IGI_R(5.0) && c == IGI_R(5.0));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_trig_sincos(IGI_R(8.0), &s, &c));
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_sincos_matches_libm_over_accepted_range);
    RUN_TEST(test_sincos_small_arguments_relative_accuracy);
    RUN_TEST(test_sincos_is_exactly_odd_and_even);
    RUN_TEST(test_sincos_rejects_null_outputs);
    RUN_TEST(test_sincos_rejects_nonfinite_argument);
    RUN_TEST(test_sincos_rejects_argument_beyond_8_rad);
    return UNITY_END();
}
