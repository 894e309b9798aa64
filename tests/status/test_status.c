/*
 * test_status.c -- igi_status_name gives each status code its constant's
 * name, and a fixed fallback for values outside the enum.  Also the smallest
 * target test: it proves the qemu + semihosting path (output and exit status).
 */
#include "unity.h"

#include "igi/status.h"

void setUp(void)
{
}

void tearDown(void)
{
}

static void test_status_name_matches_each_code(void)
{
    TEST_ASSERT_EQUAL_STRING("IGI_OK", igi_status_name(IGI_OK));
    TEST_ASSERT_EQUAL_STRING("IGI_ERR_NULL", igi_status_name(IGI_ERR_NULL));
    TEST_ASSERT_EQUAL_STRING("IGI_ERR_DIMENSION", igi_status_name(IGI_ERR_DIMENSION));
    TEST_ASSERT_EQUAL_STRING("IGI_ERR_NONFINITE", igi_status_name(IGI_ERR_NONFINITE));
    TEST_ASSERT_EQUAL_STRING("IGI_ERR_NOT_POSITIVE", igi_status_name(IGI_ERR_NOT_POSITIVE));
    TEST_ASSERT_EQUAL_STRING("IGI_ERR_NOT_POSDEF", igi_status_name(IGI_ERR_NOT_POSDEF));
    TEST_ASSERT_EQUAL_STRING("IGI_ERR_RANGE", igi_status_name(IGI_ERR_RANGE));
    TEST_ASSERT_EQUAL_STRING("IGI_ERR_ORDER", igi_status_name(IGI_ERR_ORDER));
    TEST_ASSERT_EQUAL_STRING("IGI_ERR_DESIGN", igi_status_name(IGI_ERR_DESIGN));
    TEST_ASSERT_EQUAL_STRING("IGI_ERR_GEOMETRY", igi_status_name(IGI_ERR_GEOMETRY));
    TEST_ASSERT_EQUAL_STRING("IGI_ERR_NUMERIC", igi_status_name(IGI_ERR_NUMERIC));
    TEST_ASSERT_EQUAL_STRING("IGI_ERR_ENVELOPE", igi_status_name(IGI_ERR_ENVELOPE));
    TEST_ASSERT_EQUAL_STRING("IGI_ERR_ABI", igi_status_name(IGI_ERR_ABI));
    TEST_ASSERT_EQUAL_STRING("IGI_ERR_TIME", igi_status_name(IGI_ERR_TIME));
}

static void test_status_codes_keep_their_values(void)
{
    /* Logs record the numbers: they must never change. */
    TEST_ASSERT_EQUAL_INT(0, IGI_OK);
    TEST_ASSERT_EQUAL_INT(-1, IGI_ERR_NULL);
    TEST_ASSERT_EQUAL_INT(-2, IGI_ERR_DIMENSION);
    TEST_ASSERT_EQUAL_INT(-3, IGI_ERR_NONFINITE);
    TEST_ASSERT_EQUAL_INT(-4, IGI_ERR_NOT_POSITIVE);
    TEST_ASSERT_EQUAL_INT(-5, IGI_ERR_NOT_POSDEF);
    TEST_ASSERT_EQUAL_INT(-6, IGI_ERR_RANGE);
    TEST_ASSERT_EQUAL_INT(-7, IGI_ERR_ORDER);
    TEST_ASSERT_EQUAL_INT(-8, IGI_ERR_DESIGN);
    TEST_ASSERT_EQUAL_INT(-9, IGI_ERR_GEOMETRY);
    TEST_ASSERT_EQUAL_INT(-10, IGI_ERR_NUMERIC);
    TEST_ASSERT_EQUAL_INT(-11, IGI_ERR_ENVELOPE);
    TEST_ASSERT_EQUAL_INT(-12, IGI_ERR_ABI);
    TEST_ASSERT_EQUAL_INT(-13, IGI_ERR_TIME);
}

static void test_status_name_of_unknown_value_is_fallback(void)
{
    TEST_ASSERT_EQUAL_STRING("IGI_ERR_UNKNOWN", igi_status_name((igi_status)-14));
    TEST_ASSERT_EQUAL_STRING("IGI_ERR_UNKNOWN", igi_status_name((igi_status)1));
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_status_name_matches_each_code);
    RUN_TEST(test_status_codes_keep_their_values);
    RUN_TEST(test_status_name_of_unknown_value_is_fallback);
    return UNITY_END();
}
