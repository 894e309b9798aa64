/*
 * selftest_fail.c -- a suite that MUST fail: it proves that the Unity build
 * (the genuine Unity or the in-tree subset) really tests.  Each test_fail_*
 * function holds one assertion on the rejecting side of its rule; the comment
 * "EXPECT: <text>" above it gives text its FAIL line must contain (either
 * framework's wording: compared without case, ':' and '. ' read as blanks,
 * alternatives separated by " | ").  test_pass_* tests must pass and
 * test_ignore_* tests must be reported as ignored.  check_failing_suite.cmake
 * reads this file (and selftest_fail_nodouble.c), runs the executable and
 * checks every test's result line, the summary "N Tests M Failures K Ignored",
 * the final "FAIL" and that the exit status equals M.
 */
#include "unity.h"

#include <math.h>

void test_fail_double_disabled(void); /* selftest_fail_nodouble.c */

static int reached_after_failure;
static int teardown_calls;

void setUp(void)
{
}

void tearDown(void)
{
    teardown_calls++;
}

/* EXPECT: Expression Evaluated To FALSE */
static void test_fail_assert(void) { TEST_ASSERT(1 == 2); }

/* EXPECT: Expected TRUE Was FALSE */
static void test_fail_true(void) { TEST_ASSERT_TRUE(0); }

/* EXPECT: Expected FALSE Was TRUE */
static void test_fail_false(void) { TEST_ASSERT_FALSE(1); }

/* EXPECT: Expected NULL */
static void test_fail_null(void)
{
    int x = 0;
    TEST_ASSERT_NULL(&x);
}

/* EXPECT: Expected Non-NULL */
static void test_fail_not_null(void) { TEST_ASSERT_NOT_NULL(NULL); }

/* EXPECT: Expected 3 Was 4 */
static void test_fail_equal_int(void) { TEST_ASSERT_EQUAL_INT(3, 4); }

/* EXPECT: Expected -5 Was 5 */
static void test_fail_equal_int_negative(void) { TEST_ASSERT_EQUAL_INT(-5, 5); }

/* EXPECT: Expected 7 Was 8 */
static void test_fail_equal(void) { TEST_ASSERT_EQUAL(7, 8); }

/* EXPECT: Expected 4000000000 Was 1 */
static void test_fail_equal_uint(void) { TEST_ASSERT_EQUAL_UINT(4000000000u, 1u); }

/* EXPECT: Expected 1 Was 2. int message */
static void test_fail_equal_int_message(void)
{
    TEST_ASSERT_EQUAL_INT_MESSAGE(1, 2, "int message");
}

/* EXPECT: Expected 5 Was 6. uint message */
static void test_fail_equal_uint_message(void)
{
    TEST_ASSERT_EQUAL_UINT_MESSAGE(5u, 6u, "uint message");
}

/* EXPECT: true message */
static void test_fail_true_message(void) { TEST_ASSERT_TRUE_MESSAGE(0, "true message"); }

/* EXPECT: FAIL: null message */
static void test_fail_not_null_message(void)
{
    TEST_ASSERT_NOT_NULL_MESSAGE(NULL, "null message");
}

/* EXPECT: Expected 'abc' Was 'abd' */
static void test_fail_equal_string(void) { TEST_ASSERT_EQUAL_STRING("abc", "abd"); }

/* EXPECT: Expected 'abc' Was NULL */
static void test_fail_equal_string_null(void) { TEST_ASSERT_EQUAL_STRING("abc", NULL); }

/* EXPECT: Was 'a'. string message */
static void test_fail_equal_string_message(void)
{
    TEST_ASSERT_EQUAL_STRING_MESSAGE("", "a", "string message");
}

/* EXPECT: Memory Mismatch. Byte 2 Expected 0x03 Was 0x04 */
static void test_fail_equal_memory(void)
{
    const unsigned char e[4] = {1, 2, 3, 4};
    const unsigned char a[4] = {1, 2, 4, 4};
    TEST_ASSERT_EQUAL_MEMORY(e, a, sizeof e);
}

/* EXPECT: Compare Nothing */
static void test_fail_equal_memory_zero_length(void)
{
    const unsigned char e[1] = {1};
    TEST_ASSERT_EQUAL_MEMORY(e, e, 0);
}

/* EXPECT: Byte 0 Expected 0xFF Was 0x00. memory message */
static void test_fail_equal_memory_message(void)
{
    const unsigned char e[1] = {0xFF};
    const unsigned char a[1] = {0x00};
    TEST_ASSERT_EQUAL_MEMORY_MESSAGE(e, a, 1, "memory message");
}

/* EXPECT: Expected 1 Was 1.2 */
static void test_fail_float_within(void) { TEST_ASSERT_FLOAT_WITHIN(0.1f, 1.0f, 1.2f); }

/* EXPECT: Expected 1 Was 0.8 */
static void test_fail_float_within_negative_side(void)
{
    TEST_ASSERT_FLOAT_WITHIN(0.1f, 1.0f, 0.8f);
}

/* EXPECT: Expected 1 Was 2. float message */
static void test_fail_float_within_message(void)
{
    TEST_ASSERT_FLOAT_WITHIN_MESSAGE(0.1f, 1.0f, 2.0f, "float message");
}

/* EXPECT: Expected 0 Was */
static void test_fail_equal_float_zero_is_exact(void)
{
    TEST_ASSERT_EQUAL_FLOAT(0.0f, 1e-30f);
}

/* EXPECT: Expected 1000 Was 1000.02 */
static void test_fail_equal_float_relative(void)
{
    /* 2e-5 relative > UNITY_FLOAT_PRECISION (1e-5). */
    TEST_ASSERT_EQUAL_FLOAT(1000.0f, 1000.02f);
}

/* EXPECT: Expected 0 Was nan */
static void test_fail_float_nan_vs_number(void) { TEST_ASSERT_FLOAT_WITHIN(1e30f, 0.0f, NAN); }

/* EXPECT: Expected inf Was -inf | Expected Infinity Was Negative Infinity */
static void test_fail_float_opposite_infinities(void)
{
    TEST_ASSERT_FLOAT_WITHIN(1e30f, INFINITY, -INFINITY);
}

/* EXPECT: to be less than */
static void test_fail_less_than_float_equal(void) { TEST_ASSERT_LESS_THAN_FLOAT(1.0f, 1.0f); }

/* EXPECT: to be greater than */
static void test_fail_greater_than_float(void) { TEST_ASSERT_GREATER_THAN_FLOAT(1.0f, 0.5f); }

/* EXPECT: to be less than */
static void test_fail_less_than_float_nan(void) { TEST_ASSERT_LESS_THAN_FLOAT(1.0f, NAN); }

/* EXPECT: Expected 1 Was 1 */
static void test_fail_double_within(void) { TEST_ASSERT_DOUBLE_WITHIN(1e-9, 1.0, 1.0 + 2e-9); }

/* EXPECT: Expected 1 Was 1.1 */
static void test_fail_double_within_message(void)
{
    TEST_ASSERT_DOUBLE_WITHIN_MESSAGE(1e-9, 1.0, 1.1, "double message");
}

/* EXPECT: Expected 0 Was */
static void test_fail_equal_double_zero_is_exact(void)
{
    TEST_ASSERT_EQUAL_DOUBLE(0.0, 1e-300);
}

/* EXPECT: Expected 1 Was 1 */
static void test_fail_equal_double_relative(void)
{
    /* 1e-11 relative > UNITY_DOUBLE_PRECISION (1e-12). */
    TEST_ASSERT_EQUAL_DOUBLE(1.0, 1.0 + 1e-11);
}

/* EXPECT: Expected 0 Was nan */
static void test_fail_double_nan_vs_number(void)
{
    TEST_ASSERT_DOUBLE_WITHIN(1e300, 0.0, (double)NAN);
}

/* EXPECT: to be less than */
static void test_fail_less_than_double(void) { TEST_ASSERT_LESS_THAN_DOUBLE(1.0, 1.0); }

/* EXPECT: to be greater than 1. greater message */
static void test_fail_greater_than_double_message(void)
{
    TEST_ASSERT_GREATER_THAN_DOUBLE_MESSAGE(1.0, 1.0, "greater message");
}

/* EXPECT: FAIL: explicit failure */
static void test_fail_fail_message(void) { TEST_FAIL_MESSAGE("explicit failure"); }

/* EXPECT: :FAIL */
static void test_fail_fail(void) { TEST_FAIL(); }

/* EXPECT: Expected 1 Was 2 */
static void test_fail_stops_at_first_failure(void)
{
    TEST_ASSERT_EQUAL_INT(1, 2);
    reached_after_failure = 1;
    TEST_MESSAGE("MUST_NOT_PRINT: code after a failed assertion ran");
}

static void test_ignore_plain(void)
{
    TEST_IGNORE();
    TEST_FAIL_MESSAGE("MUST_NOT_PRINT: code after TEST_IGNORE ran");
}

static void test_ignore_with_message(void) { TEST_IGNORE_MESSAGE("not yet"); }

static void test_pass_failed_test_did_not_continue(void)
{
    TEST_ASSERT_EQUAL_INT(0, reached_after_failure);
}

static void test_pass_teardown_ran_after_every_earlier_test(void)
{
    /* 42 tests ran before this one (see main), each followed by tearDown. */
    TEST_ASSERT_EQUAL_INT(42, teardown_calls);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_fail_assert);
    RUN_TEST(test_fail_true);
    RUN_TEST(test_fail_false);
    RUN_TEST(test_fail_null);
    RUN_TEST(test_fail_not_null);
    RUN_TEST(test_fail_equal_int);
    RUN_TEST(test_fail_equal_int_negative);
    RUN_TEST(test_fail_equal);
    RUN_TEST(test_fail_equal_uint);
    RUN_TEST(test_fail_equal_int_message);
    RUN_TEST(test_fail_equal_uint_message);
    RUN_TEST(test_fail_true_message);
    RUN_TEST(test_fail_not_null_message);
    RUN_TEST(test_fail_equal_string);
    RUN_TEST(test_fail_equal_string_null);
    RUN_TEST(test_fail_equal_string_message);
    RUN_TEST(test_fail_equal_memory);
    RUN_TEST(test_fail_equal_memory_zero_length);
    RUN_TEST(test_fail_equal_memory_message);
    RUN_TEST(test_fail_float_within);
    RUN_TEST(test_fail_float_within_negative_side);
    RUN_TEST(test_fail_float_within_message);
    RUN_TEST(test_fail_equal_float_zero_is_exact);
    RUN_TEST(test_fail_equal_float_relative);
    RUN_TEST(test_fail_float_nan_vs_number);
    RUN_TEST(test_fail_float_opposite_infinities);
    RUN_TEST(test_fail_less_than_float_equal);
    RUN_TEST(test_fail_greater_than_float);
    RUN_TEST(test_fail_less_than_float_nan);
    RUN_TEST(test_fail_double_within);
    RUN_TEST(test_fail_double_within_message);
    RUN_TEST(test_fail_equal_double_zero_is_exact);
    RUN_TEST(test_fail_equal_double_relative);
    RUN_TEST(test_fail_double_nan_vs_number);
    RUN_TEST(test_fail_less_than_double);
    RUN_TEST(test_fail_greater_than_double_message);
    RUN_TEST(test_fail_fail_message);
    RUN_TEST(test_fail_fail);
    RUN_TEST(test_fail_stops_at_first_failure);
    RUN_TEST(test_ignore_plain);
    RUN_TEST(test_ignore_with_message);
    RUN_TEST(test_pass_failed_test_did_not_continue);
    RUN_TEST(test_pass_teardown_ran_after_every_earlier_test);
    RUN_TEST(test_fail_double_disabled);
    return UNITY_END();
}
