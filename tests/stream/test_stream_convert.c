/*
 * test_stream_convert.c -- the one record <-> filter API conversion
 * (igi_stream/convert.h) and the linearization's words (record.h): each
 * field lands where the filter expects it, cast to igi_real; a record of
 * the wrong kind is refused; the writer's direction restores the values
 * exactly.  Memory only: it runs on the target too.
 */
#include <string.h>

#include "igi_stream/convert.h"
#include "unity.h"

void setUp(void) {}
void tearDown(void) {}

/* A double record value and its igi_real conversion: the same after a cast. */
#define ASSERT_CAST(rec_value, real_value) \
    TEST_ASSERT_TRUE((igi_real)(rec_value) == (real_value))

static void test_ins_record_becomes_the_ins_sample(void)
{
    stream_record r, back;
    igi_ins_sample s;
    size_t k;
    memset(&r, 0, sizeof r);
    r.kind = STREAM_REC_INS;
    r.t_s = 5.1;
    r.dt_s = 0.1;
    r.lat_rad = 0.742;
    r.lon_rad = -1.239;
    r.alt_ft = 23335.5;
    for (k = 0; k < 3u; k++) {
        r.v_enu_fps[k] = 800.0 + (double)k;
        r.dv_enu_fps[k] = 0.25 * (double)k - 0.1;
    }
    r.wander_rad = 0.05;
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_record_to_ins_sample(&r, &s));
    TEST_ASSERT_TRUE(s.t_us == (int64_t)(r.t_s * 1.0e6 + 0.5));
    ASSERT_CAST(r.dt_s, s.dt_s);
    ASSERT_CAST(r.lat_rad, s.lat_rad);
    ASSERT_CAST(r.lon_rad, s.lon_rad);
    ASSERT_CAST(r.alt_ft, s.alt_ft);
    ASSERT_CAST(r.wander_rad, s.wander_rad);
    for (k = 0; k < 3u; k++) {
        ASSERT_CAST(r.v_enu_fps[k], s.v_enu_fps[k]);
        ASSERT_CAST(r.dv_enu_fps[k], s.dv_enu_fps[k]);
    }
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_record_from_ins_sample(r.t_s, &s, &back));
    TEST_ASSERT_EQUAL_INT(STREAM_REC_INS, back.kind);
    TEST_ASSERT_TRUE((double)s.dv_enu_fps[2] == back.dv_enu_fps[2]);
    TEST_ASSERT_TRUE((double)s.lat_rad == back.lat_rad);
}

static void test_init_record_becomes_the_nav_state(void)
{
    stream_record r, back;
    igi_nav_state n;
    memset(&r, 0, sizeof r);
    r.kind = STREAM_REC_INIT;
    r.t_s = 0.0;
    r.lat_rad = 0.74176493209759;
    r.lon_rad = -1.2391837689159;
    r.alt_ft = 23335.0;
    r.v_enu_fps[0] = 819.0;
    r.v_enu_fps[1] = 0.5;
    r.v_enu_fps[2] = -0.125;
    r.wander_rad = 0.05;
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_record_to_nav_state(&r, &n));
    ASSERT_CAST(r.lat_rad, n.lat_rad);
    ASSERT_CAST(r.lon_rad, n.lon_rad);
    ASSERT_CAST(r.alt_ft, n.alt_ft);
    ASSERT_CAST(r.v_enu_fps[1], n.v_enu_fps[1]);
    ASSERT_CAST(r.v_enu_fps[2], n.v_enu_fps[2]);
    ASSERT_CAST(r.wander_rad, n.wander_rad);
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_record_from_nav_state(r.t_s, &n, &back));
    TEST_ASSERT_EQUAL_INT(STREAM_REC_INIT, back.kind);
    TEST_ASSERT_TRUE((double)n.lon_rad == back.lon_rad);
}

static void test_measurement_records_become_the_call_arguments(void)
{
    stream_record r, back;
    stream_meas m;
    memset(&r, 0, sizeof r);
    r.kind = STREAM_REC_PRR;
    r.t_s = 5.0;
    r.sat_id = 17;
    r.sat_ecef_ft[0] = -45511234.125;
    r.sat_ecef_ft[1] = 12345678.5;
    r.sat_ecef_ft[2] = 70000000.25;
    r.sat_vel_ecef_fps[0] = 1234.5;
    r.sat_vel_ecef_fps[1] = -8000.25;
    r.sat_vel_ecef_fps[2] = 3000.125;
    r.z = -7.75;
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_record_to_meas(&r, &m));
    TEST_ASSERT_EQUAL_INT(1, m.is_prr);
    TEST_ASSERT_EQUAL_INT(17, m.sat_id);
    ASSERT_CAST(r.sat_ecef_ft[0], m.sat_ecef_ft[0]);
    ASSERT_CAST(r.sat_ecef_ft[2], m.sat_ecef_ft[2]);
    ASSERT_CAST(r.sat_vel_ecef_fps[1], m.sat_vel_ecef_fps[1]);
    ASSERT_CAST(r.z, m.z);
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_record_from_meas(IGI_R(5.0), &m, &back));
    TEST_ASSERT_EQUAL_INT(STREAM_REC_PRR, back.kind);
    TEST_ASSERT_TRUE((double)m.sat_vel_ecef_fps[2] == back.sat_vel_ecef_fps[2]);
    r.kind = STREAM_REC_PR;
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_record_to_meas(&r, &m));
    TEST_ASSERT_EQUAL_INT(0, m.is_prr);
    TEST_ASSERT_TRUE(m.sat_vel_ecef_fps[0] == IGI_R(1234.5)); /* carried, unused by pr */
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_record_from_meas(IGI_R(5.0), &m, &back));
    TEST_ASSERT_EQUAL_INT(STREAM_REC_PR, back.kind);
    TEST_ASSERT_TRUE(back.sat_vel_ecef_fps[0] == 0.0);       /* a pr has no velocity */
}

static void test_baro_record_becomes_the_call_arguments(void)
{
    stream_record r, back;
    stream_baro b;
    memset(&r, 0, sizeof r);
    r.kind = STREAM_REC_BARO;
    r.t_s = 5.0000004;                       /* the nearest microsecond: 5000000 */
    r.z = -123.45678901234567;
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_record_to_baro(&r, &b));
    TEST_ASSERT_TRUE(b.t_us == 5000000);
    ASSERT_CAST(r.z, b.z_ft);
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_record_from_baro(5.0, &b, &back));
    TEST_ASSERT_EQUAL_INT(STREAM_REC_BARO, back.kind);
    TEST_ASSERT_TRUE(back.t_s == 5.0);
    TEST_ASSERT_TRUE((double)b.z_ft == back.z);   /* igi_real -> double: exact */
    TEST_ASSERT_TRUE(back.sat_id == 0 && back.sat_ecef_ft[0] == 0.0);
}

static void test_wrong_kind_and_null_are_refused(void)
{
    stream_record r;
    igi_ins_sample s;
    igi_nav_state n;
    stream_meas m;
    stream_baro b;
    igi_meas_result res;
    memset(&r, 0, sizeof r);
    r.kind = STREAM_REC_TU;
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_KIND, stream_record_to_ins_sample(&r, &s));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_KIND, stream_record_to_nav_state(&r, &n));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_KIND, stream_record_to_meas(&r, &m));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_KIND, stream_record_to_baro(&r, &b));
    r.kind = STREAM_REC_BARO;
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_KIND, stream_record_to_meas(&r, &m));
    r.kind = STREAM_REC_TU;
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_record_to_baro(NULL, &b));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_record_to_baro(&r, NULL));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_record_from_baro(0.0, NULL, &r));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_record_from_baro(0.0, &b, NULL));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, stream_baro_apply(NULL, NULL, &res));
    memset(&b, 0, sizeof b);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, stream_baro_apply(NULL, &b, &res)); /* the filter's */
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_record_to_ins_sample(NULL, &s));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_record_to_ins_sample(&r, NULL));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_record_to_nav_state(NULL, &n));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_record_to_nav_state(&r, NULL));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_record_to_meas(NULL, &m));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_record_to_meas(&r, NULL));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_record_from_ins_sample(0.0, NULL, &r));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_record_from_nav_state(0.0, &n, NULL));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_record_from_meas(0.0, NULL, &r));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, stream_meas_apply(NULL, NULL, &res));
    memset(&m, 0, sizeof m);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, stream_meas_apply(NULL, &m, &res)); /* the filter's */
    m.is_prr = 1;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, stream_meas_apply(NULL, &m, &res));
}

static void test_linearization_words_are_one_table(void)
{
    igi_linearization lin = (igi_linearization)0;
    TEST_ASSERT_EQUAL_STRING("legacy", stream_linearization_name(IGI_LIN_LEGACY));
    TEST_ASSERT_EQUAL_STRING("best_estimate", stream_linearization_name(IGI_LIN_BEST_ESTIMATE));
    TEST_ASSERT_NULL(stream_linearization_name((igi_linearization)0));
    TEST_ASSERT_NULL(stream_linearization_name((igi_linearization)3));
    TEST_ASSERT_EQUAL_INT(0, stream_linearization_parse("legacy", &lin));
    TEST_ASSERT_EQUAL_INT(IGI_LIN_LEGACY, lin);
    TEST_ASSERT_EQUAL_INT(0, stream_linearization_parse("best_estimate", &lin));
    TEST_ASSERT_EQUAL_INT(IGI_LIN_BEST_ESTIMATE, lin);
    TEST_ASSERT_EQUAL_INT(-1, stream_linearization_parse("Legacy", &lin));
    TEST_ASSERT_EQUAL_INT(-1, stream_linearization_parse("", &lin));
    TEST_ASSERT_EQUAL_INT(-1, stream_linearization_parse(NULL, &lin));
    TEST_ASSERT_EQUAL_INT(-1, stream_linearization_parse("legacy", NULL));
    TEST_ASSERT_EQUAL_INT(IGI_LIN_BEST_ESTIMATE, lin);       /* untouched by failures */
}

/* Seconds to microseconds: the nearest integer (ties away from zero),
 * exact where the double is; beyond 2^63 us, NaN or infinite refused. */
static void test_time_converts_to_the_nearest_microsecond(void)
{
    int64_t t = 7;
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_time_to_us(0.30000000000000004, &t));
    TEST_ASSERT_TRUE(t == 300000);
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_time_to_us(12345.6, &t));
    TEST_ASSERT_TRUE(t == 12345600000);
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_time_to_us(-0.1, &t));
    TEST_ASSERT_TRUE(t == -100000);
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_time_to_us(2.5e-6, &t));    /* a tie, up */
    TEST_ASSERT_TRUE(t == 3);
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_time_to_us(-2.5e-6, &t));   /* a tie, down */
    TEST_ASSERT_TRUE(t == -3);
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_time_to_us(2592000.001, &t)); /* 30 days + 1 ms */
    TEST_ASSERT_TRUE(t == 2592000001000);
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_time_to_us(9.2e12, &t));    /* 2^53 us and more */
    TEST_ASSERT_TRUE(t == (int64_t)9200000000000000000);
}

static void test_time_without_a_microsecond_tag_is_a_value_error(void)
{
    stream_record r;
    igi_ins_sample s;
    igi_nav_state n;
    stream_meas m;
    volatile double zero = 0.0;
    int64_t t = 7;
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_VALUE, stream_time_to_us(zero / zero, &t));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_VALUE, stream_time_to_us(1.0 / zero, &t));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_VALUE, stream_time_to_us(9.3e12, &t)); /* > 2^63 us */
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_VALUE, stream_time_to_us(-9.3e12, &t));
    TEST_ASSERT_TRUE(t == 7);
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_time_to_us(1.0, NULL));
    memset(&r, 0, sizeof r);
    r.t_s = 1.0e13;
    r.dt_s = 0.1;
    r.kind = STREAM_REC_INS;
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_VALUE, stream_record_to_ins_sample(&r, &s));
    r.kind = STREAM_REC_INIT;
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_VALUE, stream_record_to_nav_state(&r, &n));
    r.kind = STREAM_REC_PR;
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_VALUE, stream_record_to_meas(&r, &m));
    r.kind = STREAM_REC_BARO;
    {
        stream_baro b;
        TEST_ASSERT_EQUAL_INT(STREAM_ERR_VALUE, stream_record_to_baro(&r, &b));
    }
}

/* The writers' time is the value's tag, or the record is not formed. */
static void test_writer_time_not_the_tag_is_a_value_error(void)
{
    stream_record r;
    igi_ins_sample s;
    igi_nav_state n;
    stream_meas m;
    memset(&s, 0, sizeof s);
    memset(&n, 0, sizeof n);
    memset(&m, 0, sizeof m);
    memset(&r, 0, sizeof r);
    s.t_us = 100000;
    s.dt_s = IGI_R(0.1);
    n.t_us = 0;
    m.t_us = 5000000;
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_VALUE, stream_record_from_ins_sample(0.100002, &s, &r));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_VALUE, stream_record_from_nav_state(1.0e-6, &n, &r));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_VALUE, stream_record_from_meas(5.1, &m, &r));
    TEST_ASSERT_EQUAL_INT(0, (int)r.kind);   /* out untouched */
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_record_from_ins_sample(0.1000004, &s, &r));
    TEST_ASSERT_TRUE(r.t_s == 0.1000004);    /* the writer's digits kept */
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_record_from_meas(5.0, &m, &r));
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_ins_record_becomes_the_ins_sample);
    RUN_TEST(test_init_record_becomes_the_nav_state);
    RUN_TEST(test_measurement_records_become_the_call_arguments);
    RUN_TEST(test_baro_record_becomes_the_call_arguments);
    RUN_TEST(test_wrong_kind_and_null_are_refused);
    RUN_TEST(test_linearization_words_are_one_table);
    RUN_TEST(test_time_converts_to_the_nearest_microsecond);
    RUN_TEST(test_time_without_a_microsecond_tag_is_a_value_error);
    RUN_TEST(test_writer_time_not_the_tag_is_a_value_error);
    return UNITY_END();
}
