/*
 * test_filter_nav_check.c -- igi_filter_nav_check and igi_filter_ins_check:
 * every navigation field pushed past each of its bounds (and NaN) is named,
 * with its value and the bound broken; igi_filter_init and
 * igi_filter_ins_sample return the same status and leave the filter as it
 * was (one implementation of the checks).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "unity.h"
#include "filter_test_util.h"

static igi_filter f;
static igi_nav_state nav;
static igi_ins_sample s0;     /* a valid step from nav */

static igi_real nan_value(void)
{
    volatile igi_real zero = IGI_R(0.0);
    return zero / zero;
}

void setUp(void)
{
    igi_nav_state next;
    ft_nav_default(&nav);
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, IGI_DESIGN_A, IGI_LIN_BEST_ESTIMATE, &nav));
    next = nav;
    ft_step_straight(&next, 0.1, &s0);
}
void tearDown(void) {}

/* One field of igi_nav_state / igi_ins_sample, by member (both carry the
 * navigation fields under the same names) and its bounds. */
typedef struct nav_case {
    const char *name;
    size_t nav_off;      /* offset in igi_nav_state ((size_t)-1: not there) */
    size_t ins_off;      /* offset in igi_ins_sample */
    igi_real lo, hi;     /* the bounds (lo, hi broken by 1 % beyond them) */
} nav_case;

#define NONE ((size_t)-1)
#define NOFF(m) offsetof(igi_nav_state, m)
#define IOFF(m) offsetof(igi_ins_sample, m)
static const nav_case cases[] = {
    {"lat_rad", NOFF(lat_rad), IOFF(lat_rad), -IGI_FILTER_MAX_ABS_LAT_RAD,
     IGI_FILTER_MAX_ABS_LAT_RAD},
    {"lon_rad", NOFF(lon_rad), IOFF(lon_rad), -IGI_FILTER_MAX_ABS_ANGLE_RAD,
     IGI_FILTER_MAX_ABS_ANGLE_RAD},
    {"alt_ft", NOFF(alt_ft), IOFF(alt_ft), IGI_FILTER_MIN_ALT_FT, IGI_FILTER_MAX_ALT_FT},
    {"v_enu_fps[0]", NOFF(v_enu_fps[0]), IOFF(v_enu_fps[0]), -IGI_FILTER_MAX_ABS_VEL_FPS,
     IGI_FILTER_MAX_ABS_VEL_FPS},
    {"v_enu_fps[1]", NOFF(v_enu_fps[1]), IOFF(v_enu_fps[1]), -IGI_FILTER_MAX_ABS_VEL_FPS,
     IGI_FILTER_MAX_ABS_VEL_FPS},
    {"v_enu_fps[2]", NOFF(v_enu_fps[2]), IOFF(v_enu_fps[2]), -IGI_FILTER_MAX_ABS_VEL_FPS,
     IGI_FILTER_MAX_ABS_VEL_FPS},
    {"wander_rad", NOFF(wander_rad), IOFF(wander_rad), -IGI_FILTER_MAX_ABS_ANGLE_RAD,
     IGI_FILTER_MAX_ABS_ANGLE_RAD},
};
#define N_CASES (sizeof cases / sizeof cases[0])

static igi_real *member(void *base, size_t off)
{
    return (igi_real *)(void *)((unsigned char *)base + off);
}

/* The fault: st, field, reason prefix, value and limit exactly (limit
 * skipped when NaN is expected). */
static void expect(igi_status want, igi_status got, const igi_config_fault *fl,
                   const char *name, const char *reason, igi_real value, igi_real limit,
                   const char *msg)
{
    TEST_ASSERT_EQUAL_INT_MESSAGE(want, got, msg);
    TEST_ASSERT_NOT_NULL_MESSAGE(fl->field, msg);
    TEST_ASSERT_EQUAL_STRING_MESSAGE(name, fl->field, msg);
    TEST_ASSERT_NOT_NULL_MESSAGE(fl->reason, msg);
    TEST_ASSERT_EQUAL_INT_MESSAGE(0, strncmp(fl->reason, reason, strlen(reason)), fl->reason);
    TEST_ASSERT_TRUE_MESSAGE(isnan((double)value) ? isnan((double)fl->value)
                                                  : fl->value == value, msg);
    if (!isnan((double)limit)) {
        TEST_ASSERT_TRUE_MESSAGE(fl->limit == limit, msg);
    }
}

/* nav0 with one field changed: nav_check's fault, and init's status with
 * the filter untouched. */
static void nav_fault(const nav_case *c, igi_real v, igi_status st, const char *reason,
                      igi_real limit)
{
    static igi_filter f0;
    igi_nav_state n = nav;
    igi_config_fault fl;
    igi_filter_config cfg;
    char msg[120];
    (void)snprintf(msg, sizeof msg, "nav %s = %g", c->name, (double)v);
    *member(&n, c->nav_off) = v;
    expect(st, igi_filter_nav_check(&n, &fl), &fl, c->name, reason, v, limit, msg);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));
    memset(&f0, 0x5a, sizeof f0);
    memcpy(&f, &f0, sizeof f);
    TEST_ASSERT_EQUAL_INT_MESSAGE(st, igi_filter_init(&f, &cfg, &n, &ft_scratch), msg);
    TEST_ASSERT_EQUAL_MEMORY_MESSAGE(&f0, &f, sizeof f, msg);
}

/* s0 with one field changed: ins_check's fault, and ins_sample's status
 * with the filter untouched. */
static void ins_fault(const char *name, size_t off, igi_real v, igi_status st,
                      const char *reason, igi_real value, igi_real limit)
{
    static igi_filter f0;
    igi_ins_sample s = s0;
    igi_config_fault fl;
    char msg[120];
    (void)snprintf(msg, sizeof msg, "ins %s = %g", name, (double)v);
    *member(&s, off) = v;
    expect(st, igi_filter_ins_check(&f.cfg, &s, &fl), &fl, name, reason, value, limit, msg);
    memcpy(&f0, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT_MESSAGE(st, igi_filter_ins_sample(&f, &s), msg);
    TEST_ASSERT_EQUAL_MEMORY_MESSAGE(&f0, &f, sizeof f, msg);
}

static void test_valid_inputs_pass_with_the_fault_cleared(void)
{
    igi_config_fault fl;
    fl.field = "x";
    fl.reason = "x";
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_nav_check(&nav, &fl));
    TEST_ASSERT_NULL(fl.field);
    TEST_ASSERT_NULL(fl.reason);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_nav_check(&nav, NULL));
    fl.field = "x";
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_ins_check(&f.cfg, &s0, &fl));
    TEST_ASSERT_NULL(fl.field);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_ins_check(&f.cfg, &s0, NULL));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_ins_sample(&f, &s0));
}

static void test_null_inputs_are_err_null(void)
{
    igi_config_fault fl;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_nav_check(NULL, &fl));
    TEST_ASSERT_EQUAL_STRING("nav", fl.field);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_nav_check(NULL, NULL));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_ins_check(NULL, &s0, &fl));
    TEST_ASSERT_EQUAL_STRING("cfg", fl.field);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_ins_check(&f.cfg, NULL, &fl));
    TEST_ASSERT_EQUAL_STRING("s", fl.field);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_ins_check(&f.cfg, NULL, NULL));
}

/* Each field NaN, just past its lower and its upper bound; exactly at a
 * bound is accepted. */
static void test_every_nav_field_past_each_bound_is_named_and_init_agrees(void)
{
    const igi_real past = IGI_R(1.01);
    size_t k;
    for (k = 0u; k < N_CASES; ++k) {
        const nav_case *c = &cases[k];
        const igi_real lo_past = c->lo < IGI_R(0.0) ? c->lo * past : c->lo - IGI_R(1.0);
        igi_nav_state n = nav;
        nav_fault(c, nan_value(), IGI_ERR_NONFINITE, "not finite", nan_value());
        nav_fault(c, lo_past, IGI_ERR_RANGE, "below its lower bound", c->lo);
        nav_fault(c, c->hi * past, IGI_ERR_RANGE, "above its upper bound", c->hi);
        *member(&n, c->nav_off) = c->lo;
        TEST_ASSERT_EQUAL_INT_MESSAGE(IGI_OK, igi_filter_nav_check(&n, NULL), c->name);
        *member(&n, c->nav_off) = c->hi;
        TEST_ASSERT_EQUAL_INT_MESSAGE(IGI_OK, igi_filter_nav_check(&n, NULL), c->name);
    }
}

static void test_every_ins_field_past_each_bound_is_named_and_ins_sample_agrees(void)
{
    const igi_real past = IGI_R(1.01);
    const char *const dv[3] = {"dv_enu_fps[0]", "dv_enu_fps[1]", "dv_enu_fps[2]"};
    const igi_real fsp = IGI_FILTER_MAX_ABS_FSP_FPS2;
    size_t k;
    for (k = 0u; k < N_CASES; ++k) {
        const nav_case *c = &cases[k];
        const igi_real lo_past = c->lo < IGI_R(0.0) ? c->lo * past : c->lo - IGI_R(1.0);
        ins_fault(c->name, c->ins_off, nan_value(), IGI_ERR_NONFINITE, "not finite",
                  nan_value(), nan_value());
        ins_fault(c->name, c->ins_off, lo_past, IGI_ERR_RANGE, "below its lower bound",
                  lo_past, c->lo);
        ins_fault(c->name, c->ins_off, c->hi * past, IGI_ERR_RANGE, "above its upper bound",
                  c->hi * past, c->hi);
    }
    ins_fault("dt_s", IOFF(dt_s), nan_value(), IGI_ERR_NONFINITE, "not finite", nan_value(),
              nan_value());
    ins_fault("dt_s", IOFF(dt_s), IGI_R(0.0), IGI_ERR_NOT_POSITIVE, "not positive",
              IGI_R(0.0), IGI_R(0.0));
    ins_fault("dt_s", IOFF(dt_s), IGI_R(-0.1), IGI_ERR_NOT_POSITIVE, "not positive",
              IGI_R(-0.1), IGI_R(0.0));
    ins_fault("dt_s", IOFF(dt_s), IGI_R(1.5) * f.cfg.max_dt_s, IGI_ERR_RANGE,
              "above its upper bound", IGI_R(1.5) * f.cfg.max_dt_s, f.cfg.max_dt_s);
    for (k = 0u; k < 3u; ++k) {
        /* dt 0.1 s: dv = 0.1 * 1.01 * bound is 1 % past it, either way; the
         * value is the specific force dv / dt */
        const igi_real v = s0.dt_s * fsp * past;
        ins_fault(dv[k], IOFF(dv_enu_fps[k]), nan_value(), IGI_ERR_NONFINITE, "not finite",
                  nan_value(), nan_value());
        ins_fault(dv[k], IOFF(dv_enu_fps[k]), v, IGI_ERR_RANGE, "dv/dt_s beyond",
                  v / s0.dt_s, fsp);
        ins_fault(dv[k], IOFF(dv_enu_fps[k]), -v, IGI_ERR_RANGE, "dv/dt_s beyond",
                  -v / s0.dt_s, -fsp);
    }
}

/* A specific force that overflows to inf (finite dv, tiny dt) is refused
 * as out of range, not taken. */
static void test_specific_force_overflowing_to_inf_is_refused(void)
{
    igi_ins_sample s = s0;
    igi_config_fault fl;
    s.dt_s = IGI_REAL_MIN;
    s.dv_enu_fps[0] = IGI_R(1.0e30);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_ins_check(&f.cfg, &s, &fl));
    TEST_ASSERT_EQUAL_STRING("dv_enu_fps[0]", fl.field);
    TEST_ASSERT_TRUE(isinf((double)fl.value));
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_valid_inputs_pass_with_the_fault_cleared);
    RUN_TEST(test_null_inputs_are_err_null);
    RUN_TEST(test_every_nav_field_past_each_bound_is_named_and_init_agrees);
    RUN_TEST(test_every_ins_field_past_each_bound_is_named_and_ins_sample_agrees);
    RUN_TEST(test_specific_force_overflowing_to_inf_is_refused);
    return UNITY_END();
}
