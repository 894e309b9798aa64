/*
 * test_abi_mismatch.c -- a caller compiled with another configuration than
 * the library it links (tests/abi/CMakeLists.txt builds this file several
 * times, each with one of: the other precision, another IGI_MAX_STATES,
 * another IGI_MAX_NOISE) gets IGI_ERR_ABI from igi_filter_init,
 * igi_filter_default_config and igi_abi_check, and nothing of its storage is written; no crash (the
 * host-asan preset runs it too).
 */
#include <string.h>

#include "igi/filter.h"
#include "igi/version.h"
#include "unity.h"

void setUp(void) {}
void tearDown(void) {}

#define SENTINEL 0xA5u

/* The caller's structs with room behind them: a library of another layout
 * writing a struct of its own size would change the guard bytes (and the
 * sanitizers would see nothing, since the storage is the caller's). */
#define GUARD_BYTES(t) (2u * sizeof(t) + 64u)
static struct { igi_filter f; unsigned char guard[GUARD_BYTES(igi_filter)]; } g_f;
static struct {
    igi_filter_scratch s;
    unsigned char guard[GUARD_BYTES(igi_filter_scratch)];
} g_scr;
static struct {
    igi_filter_config c;
    unsigned char guard[GUARD_BYTES(igi_filter_config)];
} g_cfg;
static struct { igi_nav_state n; unsigned char guard[GUARD_BYTES(igi_nav_state)]; } g_nav;
static struct { igi_ins_sample s; unsigned char guard[GUARD_BYTES(igi_ins_sample)]; } g_ins;
static struct {
    igi_config_fault fl;
    unsigned char guard[GUARD_BYTES(igi_config_fault)];
} g_fault;

static int all_sentinel(const void *p, size_t len)
{
    const unsigned char *b = (const unsigned char *)p;
    size_t i;
    for (i = 0u; i < len; ++i) {
        if (b[i] != SENTINEL) {
            return 0;
        }
    }
    return 1;
}

static void fill_sentinel(void)
{
    memset(&g_f, (int)SENTINEL, sizeof g_f);
    memset(&g_scr, (int)SENTINEL, sizeof g_scr);
    memset(&g_cfg, (int)SENTINEL, sizeof g_cfg);
    memset(&g_nav, (int)SENTINEL, sizeof g_nav);
    memset(&g_ins, (int)SENTINEL, sizeof g_ins);
    memset(&g_fault, (int)SENTINEL, sizeof g_fault);
}

static void test_mismatched_caller_fails_abi_check(void)
{
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ABI, igi_abi_check(IGI_ABI_SIGNATURE));
}

static void test_mismatched_init_is_refused_and_writes_nothing(void)
{
    fill_sentinel();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ABI, igi_filter_init(&g_f.f, &g_cfg.c, &g_nav.n, &g_scr.s));
    TEST_ASSERT_TRUE(all_sentinel(&g_f, sizeof g_f));
    TEST_ASSERT_TRUE(all_sentinel(&g_scr, sizeof g_scr));
    TEST_ASSERT_TRUE(all_sentinel(&g_cfg, sizeof g_cfg));
    TEST_ASSERT_TRUE(all_sentinel(&g_nav, sizeof g_nav));
}

/* The signature is checked before the arguments: even NULLs give IGI_ERR_ABI. */
static void test_mismatched_init_with_nulls_is_refused(void)
{
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ABI, igi_filter_init(NULL, NULL, NULL, NULL));
}

/* default_config writes a caller-sized struct: refused, nothing written. */
static void test_mismatched_default_config_is_refused_and_writes_nothing(void)
{
    fill_sentinel();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ABI, igi_filter_default_config(&g_cfg.c));
    TEST_ASSERT_TRUE(all_sentinel(&g_cfg, sizeof g_cfg));
}

/* The field-by-field checks write a caller-sized fault: refused, nothing
 * written or read. */
static void test_mismatched_checks_are_refused_and_write_nothing(void)
{
    fill_sentinel();
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ABI, igi_filter_config_check(&g_cfg.c, &g_fault.fl));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ABI, igi_filter_nav_check(&g_nav.n, &g_fault.fl));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ABI, igi_filter_ins_check(&g_cfg.c, &g_ins.s, &g_fault.fl));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ABI, igi_filter_config_check(NULL, NULL));
    TEST_ASSERT_TRUE(all_sentinel(&g_fault, sizeof g_fault));
    TEST_ASSERT_TRUE(all_sentinel(&g_cfg, sizeof g_cfg));
    TEST_ASSERT_TRUE(all_sentinel(&g_nav, sizeof g_nav));
    TEST_ASSERT_TRUE(all_sentinel(&g_ins, sizeof g_ins));
}

/* igi_version_get's layout is the same in every build: the caller can read
 * what the library is and see that it differs from itself. */
static void test_version_get_says_how_the_library_differs(void)
{
    igi_version_info v;
    memset(&v, 0, sizeof v);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_version_get(&v));
    TEST_ASSERT_EQUAL_STRING(IGI_VERSION_STRING, v.string);
    TEST_ASSERT_TRUE(v.abi_signature != (uint32_t)IGI_ABI_SIGNATURE);
    TEST_ASSERT_TRUE(v.real_bytes != (uint32_t)sizeof(igi_real)
                     || v.max_states != (uint32_t)IGI_MAX_STATES
                     || v.max_noise != (uint32_t)IGI_MAX_NOISE);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_abi_check(v.abi_signature));
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_mismatched_caller_fails_abi_check);
    RUN_TEST(test_mismatched_init_is_refused_and_writes_nothing);
    RUN_TEST(test_mismatched_init_with_nulls_is_refused);
    RUN_TEST(test_mismatched_default_config_is_refused_and_writes_nothing);
    RUN_TEST(test_mismatched_checks_are_refused_and_write_nothing);
    RUN_TEST(test_version_get_says_how_the_library_differs);
    return UNITY_END();
}
