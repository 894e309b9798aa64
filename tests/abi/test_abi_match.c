/*
 * test_abi_match.c -- the build signature and version of a caller built
 * like the library (it links igi_firmware and so gets its configuration):
 * igi_abi_check accepts it, igi_version_get reports the macros, and the
 * signature changes with each of its inputs.
 */
#include <stdio.h>
#include <string.h>

#include "igi/filter.h"
#include "igi/version.h"
#include "unity.h"

void setUp(void) {}
void tearDown(void) {}

/* The library's inputs as this compilation sees them. */
#define SIG_WITH(real_b, ms, mn, maj, mnr, pat, fb, sb, wb) \
    IGI_ABI_SIGNATURE_OF((real_b), (ms), (mn), (maj), (mnr), (pat), (fb), (sb), (wb))
#define SIG_HERE                                                                       \
    SIG_WITH(sizeof(igi_real), IGI_MAX_STATES, IGI_MAX_NOISE, IGI_VERSION_MAJOR,       \
             IGI_VERSION_MINOR, IGI_VERSION_PATCH, sizeof(igi_filter),                 \
             sizeof(igi_filter_scratch), sizeof(igi_ud_work))

static void test_matching_caller_passes_abi_check(void)
{
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_abi_check(IGI_ABI_SIGNATURE));
    TEST_ASSERT_EQUAL_UINT(SIG_HERE, IGI_ABI_SIGNATURE);
}

static void test_any_other_signature_is_refused(void)
{
    const uint32_t sig = IGI_ABI_SIGNATURE;
    uint32_t bit;
    for (bit = 0u; bit < 32u; ++bit) {
        TEST_ASSERT_EQUAL_INT(IGI_ERR_ABI, igi_abi_check(sig ^ (UINT32_C(1) << bit)));
    }
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ABI, igi_abi_check(sig + 1u));
}

/* Each input of the signature, changed alone, changes it: the real type,
 * either maximum, each version number and each struct size. */
static void test_signature_changes_with_each_input(void)
{
    const uint32_t base = SIG_HERE;
    const size_t other_real = (sizeof(igi_real) == sizeof(float)) ? sizeof(double) : sizeof(float);
    TEST_ASSERT_TRUE(base != SIG_WITH(other_real, IGI_MAX_STATES, IGI_MAX_NOISE,
                                      IGI_VERSION_MAJOR, IGI_VERSION_MINOR, IGI_VERSION_PATCH,
                                      sizeof(igi_filter), sizeof(igi_filter_scratch),
                                      sizeof(igi_ud_work)));
    TEST_ASSERT_TRUE(base != SIG_WITH(sizeof(igi_real), IGI_MAX_STATES + 1, IGI_MAX_NOISE,
                                      IGI_VERSION_MAJOR, IGI_VERSION_MINOR, IGI_VERSION_PATCH,
                                      sizeof(igi_filter), sizeof(igi_filter_scratch),
                                      sizeof(igi_ud_work)));
    TEST_ASSERT_TRUE(base != SIG_WITH(sizeof(igi_real), IGI_MAX_STATES, IGI_MAX_NOISE + 1,
                                      IGI_VERSION_MAJOR, IGI_VERSION_MINOR, IGI_VERSION_PATCH,
                                      sizeof(igi_filter), sizeof(igi_filter_scratch),
                                      sizeof(igi_ud_work)));
    TEST_ASSERT_TRUE(base != SIG_WITH(sizeof(igi_real), IGI_MAX_STATES, IGI_MAX_NOISE,
                                      IGI_VERSION_MAJOR + 1, IGI_VERSION_MINOR, IGI_VERSION_PATCH,
                                      sizeof(igi_filter), sizeof(igi_filter_scratch),
                                      sizeof(igi_ud_work)));
    TEST_ASSERT_TRUE(base != SIG_WITH(sizeof(igi_real), IGI_MAX_STATES, IGI_MAX_NOISE,
                                      IGI_VERSION_MAJOR, IGI_VERSION_MINOR + 1, IGI_VERSION_PATCH,
                                      sizeof(igi_filter), sizeof(igi_filter_scratch),
                                      sizeof(igi_ud_work)));
    TEST_ASSERT_TRUE(base != SIG_WITH(sizeof(igi_real), IGI_MAX_STATES, IGI_MAX_NOISE,
                                      IGI_VERSION_MAJOR, IGI_VERSION_MINOR, IGI_VERSION_PATCH + 1,
                                      sizeof(igi_filter), sizeof(igi_filter_scratch),
                                      sizeof(igi_ud_work)));
    TEST_ASSERT_TRUE(base != SIG_WITH(sizeof(igi_real), IGI_MAX_STATES, IGI_MAX_NOISE,
                                      IGI_VERSION_MAJOR, IGI_VERSION_MINOR, IGI_VERSION_PATCH,
                                      sizeof(igi_filter) + 4u, sizeof(igi_filter_scratch),
                                      sizeof(igi_ud_work)));
    TEST_ASSERT_TRUE(base != SIG_WITH(sizeof(igi_real), IGI_MAX_STATES, IGI_MAX_NOISE,
                                      IGI_VERSION_MAJOR, IGI_VERSION_MINOR, IGI_VERSION_PATCH,
                                      sizeof(igi_filter), sizeof(igi_filter_scratch) + 4u,
                                      sizeof(igi_ud_work)));
    TEST_ASSERT_TRUE(base != SIG_WITH(sizeof(igi_real), IGI_MAX_STATES, IGI_MAX_NOISE,
                                      IGI_VERSION_MAJOR, IGI_VERSION_MINOR, IGI_VERSION_PATCH,
                                      sizeof(igi_filter), sizeof(igi_filter_scratch),
                                      sizeof(igi_ud_work) + 4u));
}

static void test_version_get_reports_the_library_build(void)
{
    igi_version_info v;
    char expect[32];
    memset(&v, 0, sizeof v);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_version_get(&v));
    TEST_ASSERT_EQUAL_UINT(IGI_VERSION_MAJOR, v.major);
    TEST_ASSERT_EQUAL_UINT(IGI_VERSION_MINOR, v.minor);
    TEST_ASSERT_EQUAL_UINT(IGI_VERSION_PATCH, v.patch);
    TEST_ASSERT_EQUAL_UINT(IGI_ABI_SIGNATURE, v.abi_signature);
    TEST_ASSERT_EQUAL_UINT(sizeof(igi_real), v.real_bytes);
    TEST_ASSERT_EQUAL_UINT(IGI_MAX_STATES, v.max_states);
    TEST_ASSERT_EQUAL_UINT(IGI_MAX_NOISE, v.max_noise);
    TEST_ASSERT_NOT_NULL(v.string);
    TEST_ASSERT_EQUAL_STRING(IGI_VERSION_STRING, v.string);
    /* The string says the numbers (the CMake project checks the same). */
    (void)snprintf(expect, sizeof expect, "%d.%d.%d", IGI_VERSION_MAJOR, IGI_VERSION_MINOR,
                   IGI_VERSION_PATCH);
    TEST_ASSERT_EQUAL_STRING(expect, v.string);
}

static void test_version_get_null_is_refused(void)
{
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_version_get(NULL));
}

/* With the caller's own signature init goes on to its argument checks. */
static void test_init_with_matching_signature_checks_arguments(void)
{
    static igi_filter f;
    static igi_filter_scratch scr;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_init(&f, NULL, NULL, &scr));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_init_abi(NULL, NULL, NULL, NULL,
                                                            IGI_ABI_SIGNATURE));
}

/* A wrong signature wins over every other error: checked first. */
static void test_init_with_wrong_signature_is_refused_first(void)
{
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ABI, igi_filter_init_abi(NULL, NULL, NULL, NULL,
                                                           IGI_ABI_SIGNATURE ^ 1u));
}

/* default_config: its own signature fills cfg, another is refused first,
 * cfg untouched. */
static void test_default_config_checks_the_signature_first(void)
{
    igi_filter_config cfg, keep;
    memset(&cfg, 0xa5, sizeof cfg);
    keep = cfg;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ABI,
                          igi_filter_default_config_abi(&cfg, IGI_ABI_SIGNATURE ^ 1u));
    TEST_ASSERT_EQUAL_MEMORY(&keep, &cfg, sizeof cfg);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ABI,
                          igi_filter_default_config_abi(NULL, IGI_ABI_SIGNATURE ^ 1u));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_default_config(NULL));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));
    TEST_ASSERT_EQUAL_INT(IGI_DESIGN_A, cfg.design);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_matching_caller_passes_abi_check);
    RUN_TEST(test_any_other_signature_is_refused);
    RUN_TEST(test_signature_changes_with_each_input);
    RUN_TEST(test_version_get_reports_the_library_build);
    RUN_TEST(test_version_get_null_is_refused);
    RUN_TEST(test_init_with_matching_signature_checks_arguments);
    RUN_TEST(test_init_with_wrong_signature_is_refused_first);
    RUN_TEST(test_default_config_checks_the_signature_first);
    return UNITY_END();
}
