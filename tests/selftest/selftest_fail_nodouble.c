/*
 * selftest_fail_nodouble.c -- part of the failing self-test suite: compiled
 * WITHOUT UNITY_INCLUDE_DOUBLE, as a default Unity build is, to show that a
 * double assertion then fails instead of silently passing.
 */
#undef UNITY_INCLUDE_DOUBLE
#include "unity.h"

void test_fail_double_disabled(void);

/* EXPECT: Unity Double Precision Disabled */
void test_fail_double_disabled(void)
{
    TEST_ASSERT_DOUBLE_WITHIN(1.0, 1.0, 1.0);
}
