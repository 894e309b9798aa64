/*
 * selftest_pass.c -- every assertion of the Unity subset, used so that it must
 * pass (values on the accepting side of each rule, including the edges: the
 * relative float compare, |delta|, equal infinities, NaN vs NaN).  The
 * companion suite selftest_fail.c shows the rejecting side.
 */
#include "unity.h"

#include <math.h>
#include <string.h>

static int setup_calls;
static int teardown_calls;

void setUp(void)
{
    setup_calls++;
}

void tearDown(void)
{
    teardown_calls++;
}

static void test_setup_and_teardown_run_around_each_test(void)
{
    /* This is the first test: setUp ran once, tearDown not yet. */
    TEST_ASSERT_EQUAL_INT(1, setup_calls);
    TEST_ASSERT_EQUAL_INT(0, teardown_calls);
}

static void test_teardown_ran_after_previous_test(void)
{
    TEST_ASSERT_EQUAL_INT(2, setup_calls);
    TEST_ASSERT_EQUAL_INT(1, teardown_calls);
}

static void test_boolean_and_pointer_asserts_accept(void)
{
    int x = 0;
    TEST_ASSERT(1 + 1 == 2);
    TEST_ASSERT_TRUE(3);
    TEST_ASSERT_FALSE(0);
    TEST_ASSERT_NULL(NULL);
    TEST_ASSERT_NOT_NULL(&x);
    TEST_ASSERT_MESSAGE(1, "m");
    TEST_ASSERT_TRUE_MESSAGE(1, "m");
    TEST_ASSERT_FALSE_MESSAGE(0, "m");
    TEST_ASSERT_NULL_MESSAGE(NULL, "m");
    TEST_ASSERT_NOT_NULL_MESSAGE(&x, "m");
}

static void test_integer_asserts_accept(void)
{
    TEST_ASSERT_EQUAL_INT(-7, -7);
    TEST_ASSERT_EQUAL(42, 42);
    TEST_ASSERT_EQUAL_UINT(4000000000u, 4000000000u);
    TEST_ASSERT_EQUAL_INT_MESSAGE(1, 1, "m");
    TEST_ASSERT_EQUAL_MESSAGE(2, 2, "m");
    TEST_ASSERT_EQUAL_UINT_MESSAGE(3u, 3u, "m");
    /* size_t and enum arguments convert without warnings. */
    TEST_ASSERT_EQUAL_UINT(sizeof(int), sizeof(int));
}

static void test_string_and_memory_asserts_accept(void)
{
    const unsigned char a[4] = {1, 2, 3, 4};
    unsigned char b[4];
    memcpy(b, a, sizeof b);
    TEST_ASSERT_EQUAL_STRING("abc", "abc");
    TEST_ASSERT_EQUAL_STRING(NULL, NULL);
    TEST_ASSERT_EQUAL_STRING_MESSAGE("", "", "m");
    TEST_ASSERT_EQUAL_MEMORY(a, b, sizeof a);
    TEST_ASSERT_EQUAL_MEMORY_MESSAGE(a, a, 1, "m");
}

static void test_float_asserts_accept(void)
{
    float inf = INFINITY;
    float nan_f = NAN;
    TEST_ASSERT_FLOAT_WITHIN(0.1f, 1.0f, 1.05f);
    TEST_ASSERT_FLOAT_WITHIN(-0.1f, 1.0f, 0.95f);   /* |delta| is used */
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 2.5f, 2.5f);
    TEST_ASSERT_FLOAT_WITHIN(1.0f, inf, inf);        /* equal infinities */
    TEST_ASSERT_FLOAT_WITHIN(1.0f, nan_f, nan_f);    /* NaN vs NaN */
    /* Relative compare: 1e-5 of the expected value. */
    TEST_ASSERT_EQUAL_FLOAT(1000.0f, 1000.009f);
    TEST_ASSERT_EQUAL_FLOAT(-1000.0f, -1000.009f);
    TEST_ASSERT_EQUAL_FLOAT(0.0f, 0.0f);
    TEST_ASSERT_EQUAL_FLOAT(0.0f, -0.0f);
    TEST_ASSERT_LESS_THAN_FLOAT(1.0f, 0.999f);
    TEST_ASSERT_GREATER_THAN_FLOAT(1.0f, 1.001f);
    TEST_ASSERT_FLOAT_WITHIN_MESSAGE(0.1f, 1.0f, 1.0f, "m");
    TEST_ASSERT_EQUAL_FLOAT_MESSAGE(1.0f, 1.0f, "m");
    TEST_ASSERT_LESS_THAN_FLOAT_MESSAGE(1.0f, 0.0f, "m");
    TEST_ASSERT_GREATER_THAN_FLOAT_MESSAGE(0.0f, 1.0f, "m");
}

static void test_double_asserts_accept(void)
{
    double inf = (double)INFINITY;
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 1.0, 1.0 + 5e-10);
    TEST_ASSERT_DOUBLE_WITHIN(-1e-9, 1.0, 1.0 - 5e-10);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, -inf, -inf);
    /* Relative compare: 1e-12 of the expected value. */
    TEST_ASSERT_EQUAL_DOUBLE(1.0e6, 1.0e6 + 5e-7);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, 0.0);
    TEST_ASSERT_LESS_THAN_DOUBLE(1.0, 1.0 - 1e-15);
    TEST_ASSERT_GREATER_THAN_DOUBLE(-1.0, 0.0);
    /* A float argument converts explicitly, without -Wdouble-promotion. */
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 0.5, 0.5f);
    TEST_ASSERT_DOUBLE_WITHIN_MESSAGE(1e-9, 1.0, 1.0, "m");
    TEST_ASSERT_EQUAL_DOUBLE_MESSAGE(1.0, 1.0, "m");
    TEST_ASSERT_LESS_THAN_DOUBLE_MESSAGE(1.0, 0.0, "m");
    TEST_ASSERT_GREATER_THAN_DOUBLE_MESSAGE(0.0, 1.0, "m");
}

static void test_message_does_not_end_the_test(void)
{
    int reached = 0;
    TEST_MESSAGE("selftest info line");
    reached = 1;
    TEST_ASSERT_EQUAL_INT(1, reached);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_setup_and_teardown_run_around_each_test);
    RUN_TEST(test_teardown_ran_after_previous_test);
    RUN_TEST(test_boolean_and_pointer_asserts_accept);
    RUN_TEST(test_integer_asserts_accept);
    RUN_TEST(test_string_and_memory_asserts_accept);
    RUN_TEST(test_float_asserts_accept);
    RUN_TEST(test_double_asserts_accept);
    RUN_TEST(test_message_does_not_end_the_test);
    return UNITY_END();
}
