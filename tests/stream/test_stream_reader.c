/*
 * test_stream_reader.c -- the filter input stream reader (stream/) on
 * text held in memory: values come back bit-exact, every malformed record
 * and every order violation of docs/filter_inputs.md is an error naming its
 * line.
 */
#include <string.h>

#include "igi_stream/reader.h"
#include "unity.h"

static stream_reader rd;
static stream_record rec;

void setUp(void) { memset(&rec, 0, sizeof rec); }
void tearDown(void) { stream_reader_close(&rd); }

static const char good[] =
    "# a comment line\n"
    "stream 1   # trailing comment\n"
    "\n"
    "design C linearization best_estimate\n"
    "init 0 0.74176493209759 -1.2391837689159 23335 819 0 0.1 0.05\n"
    "ins 0.10000000000000001 0.10000000000000001 0.7417649 -1.23918 23335.5 "
    "819.25 -0.125 0.0625 1e-3 -2.5e-4 3.2174 0.049999999999999996\n"
    "\ttu\t5\r\n"
    "pr 5 17 -45511234.125 12345678.5 70000000.25 1234.5625\n"
    "prr 5 17 -45511234.125 12345678.5 70000000.25 1234.5 -8000.25 3000.125 -7.75\n"
    "baro 5 -123.45678901234567\n";

static void open_text(const char *text)
{
    stream_reader_open_mem(&rd, text, strlen(text), "mem");
}

/* Reads records until the expected error; returns its message. */
static const char *first_error(const char *text)
{
    int res;
    open_text(text);
    do {
        res = stream_reader_next(&rd, &rec);
    } while (res == STREAM_RECORD);
    TEST_ASSERT_EQUAL_INT_MESSAGE(STREAM_ERROR, res, "expected an error");
    return rd.msg;
}

static void test_well_formed_stream_gives_every_record_with_exact_values(void)
{
    open_text(good);
    TEST_ASSERT_EQUAL_INT(STREAM_RECORD, stream_reader_next(&rd, &rec));
    TEST_ASSERT_EQUAL_INT(STREAM_REC_VERSION, rec.kind);
    TEST_ASSERT_EQUAL_INT(1, rec.version);
    TEST_ASSERT_EQUAL_INT(2, rec.line);

    TEST_ASSERT_EQUAL_INT(STREAM_RECORD, stream_reader_next(&rd, &rec));
    TEST_ASSERT_EQUAL_INT(STREAM_REC_DESIGN, rec.kind);
    TEST_ASSERT_EQUAL_INT('C', rec.design);
    TEST_ASSERT_EQUAL_INT(IGI_LIN_BEST_ESTIMATE, rec.linearization);
    TEST_ASSERT_EQUAL_INT(4, rec.line);

    TEST_ASSERT_EQUAL_INT(STREAM_RECORD, stream_reader_next(&rd, &rec));
    TEST_ASSERT_EQUAL_INT(STREAM_REC_INIT, rec.kind);
    /* strtod of the same text is the same double: compare exactly (delta 0). */
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 0.74176493209759, rec.lat_rad);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, -1.2391837689159, rec.lon_rad);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 23335.0, rec.alt_ft);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 819.0, rec.v_enu_fps[0]);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 0.1, rec.v_enu_fps[2]);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 0.05, rec.wander_rad);

    TEST_ASSERT_EQUAL_INT(STREAM_RECORD, stream_reader_next(&rd, &rec));
    TEST_ASSERT_EQUAL_INT(STREAM_REC_INS, rec.kind);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 0.1, rec.t_s);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 0.1, rec.dt_s);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 23335.5, rec.alt_ft);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, -0.125, rec.v_enu_fps[1]);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 1e-3, rec.dv_enu_fps[0]);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, -2.5e-4, rec.dv_enu_fps[1]);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 3.2174, rec.dv_enu_fps[2]);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 0.049999999999999996, rec.wander_rad);

    TEST_ASSERT_EQUAL_INT(STREAM_RECORD, stream_reader_next(&rd, &rec));
    TEST_ASSERT_EQUAL_INT(STREAM_REC_TU, rec.kind);       /* tabs and CR accepted */
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 5.0, rec.t_s);

    TEST_ASSERT_EQUAL_INT(STREAM_RECORD, stream_reader_next(&rd, &rec));
    TEST_ASSERT_EQUAL_INT(STREAM_REC_PR, rec.kind);
    TEST_ASSERT_EQUAL_INT(17, rec.sat_id);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, -45511234.125, rec.sat_ecef_ft[0]);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 70000000.25, rec.sat_ecef_ft[2]);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 1234.5625, rec.z);

    TEST_ASSERT_EQUAL_INT(STREAM_RECORD, stream_reader_next(&rd, &rec));
    TEST_ASSERT_EQUAL_INT(STREAM_REC_PRR, rec.kind);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 1234.5, rec.sat_vel_ecef_fps[0]);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 3000.125, rec.sat_vel_ecef_fps[2]);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, -7.75, rec.z);
    TEST_ASSERT_EQUAL_INT(9, rec.line);

    TEST_ASSERT_EQUAL_INT(STREAM_RECORD, stream_reader_next(&rd, &rec));
    TEST_ASSERT_EQUAL_INT(STREAM_REC_BARO, rec.kind);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 5.0, rec.t_s);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, -123.45678901234567, rec.z);
    TEST_ASSERT_EQUAL_INT(10, rec.line);

    TEST_ASSERT_EQUAL_INT(STREAM_END, stream_reader_next(&rd, &rec));
    TEST_ASSERT_EQUAL_INT(STREAM_END, stream_reader_next(&rd, &rec));
}

static void test_seventeen_digit_values_round_trip_bit_exact(void)
{
    /* %.17g of 0.1 + 0.2 and of a tiny dv: must come back as the same bits. */
    const double a = 0.30000000000000004, b = -6.7349925006420983e-19;
    open_text("stream 1\ninit 0 0.30000000000000004 0 0 0 0 0 -6.7349925006420983e-19\n");
    TEST_ASSERT_EQUAL_INT(STREAM_RECORD, stream_reader_next(&rd, &rec));
    TEST_ASSERT_EQUAL_INT(STREAM_RECORD, stream_reader_next(&rd, &rec));
    TEST_ASSERT_EQUAL_MEMORY(&a, &rec.lat_rad, sizeof a);
    TEST_ASSERT_EQUAL_MEMORY(&b, &rec.wander_rad, sizeof b);
}

static void test_missing_version_is_an_error_on_line_one(void)
{
    TEST_ASSERT_EQUAL_STRING("mem:1: the first record must be 'stream 1'",
                             first_error("init 0 0 0 0 0 0 0 0\n"));
}

static void test_unsupported_version_is_an_error(void)
{
    TEST_ASSERT_NOT_NULL(strstr(first_error("stream 2\n"), "mem:1: unsupported stream version"));
}

static void test_empty_stream_is_an_error(void)
{
    TEST_ASSERT_EQUAL_STRING("mem: empty stream", first_error("# nothing\n\n"));
}

static void test_unknown_keyword_is_an_error_naming_it(void)
{
    TEST_ASSERT_EQUAL_STRING("mem:3: unknown record 'alt'",
                             first_error("stream 1\ninit 0 0 0 0 0 0 0 0\nalt 5 100\n"));
}

static void test_missing_field_is_an_error(void)
{
    TEST_ASSERT_EQUAL_STRING("mem:3: pr needs 6 fields",
                             first_error("stream 1\ninit 0 0 0 0 0 0 0 0\npr 5 3 1 2 3\n"));
}

static void test_malformed_baro_record_is_an_error(void)
{
    TEST_ASSERT_EQUAL_STRING("mem:3: baro needs 2 fields",
                             first_error("stream 1\ninit 0 0 0 0 0 0 0 0\nbaro 5\n"));
    stream_reader_close(&rd);
    TEST_ASSERT_EQUAL_STRING("mem:3: baro needs 2 fields",
                             first_error("stream 1\ninit 0 0 0 0 0 0 0 0\nbaro 5 1 2\n"));
    stream_reader_close(&rd);
    TEST_ASSERT_EQUAL_STRING("mem:3: not a finite number: 'inf'",
                             first_error("stream 1\ninit 0 0 0 0 0 0 0 0\nbaro 5 inf\n"));
    stream_reader_close(&rd);
    TEST_ASSERT_EQUAL_STRING("mem:2: record before init", first_error("stream 1\nbaro 5 1\n"));
}

static void test_extra_field_is_an_error(void)
{
    TEST_ASSERT_EQUAL_STRING("mem:3: tu needs 1 field",
                             first_error("stream 1\ninit 0 0 0 0 0 0 0 0\ntu 5 6\n"));
}

static void test_non_numeric_field_is_an_error(void)
{
    TEST_ASSERT_EQUAL_STRING("mem:2: not a finite number: '0.1x'",
                             first_error("stream 1\ninit 0 0.1x 0 0 0 0 0 0\n"));
}

static void test_non_finite_field_is_an_error(void)
{
    TEST_ASSERT_EQUAL_STRING("mem:2: not a finite number: 'nan'",
                             first_error("stream 1\ninit 0 nan 0 0 0 0 0 0\n"));
    stream_reader_close(&rd);
    TEST_ASSERT_EQUAL_STRING("mem:2: not a finite number: 'inf'",
                             first_error("stream 1\ninit 0 0 inf 0 0 0 0 0\n"));
    stream_reader_close(&rd);
    TEST_ASSERT_EQUAL_STRING("mem:2: not a finite number: '1e999'",
                             first_error("stream 1\ninit 0 0 1e999 0 0 0 0 0\n"));
}

/* Subnormals and underflow to zero are finite values the writer prints
 * (and Python's float reads): kept, bit-exact; only overflow is refused. */
static void test_subnormal_and_underflowing_fields_read_back_exactly(void)
{
    open_text("stream 1\ninit 0 1e-310 -4.9406564584124654e-324 1e-400 0 0 0 0\n");
    TEST_ASSERT_EQUAL_INT_MESSAGE(STREAM_RECORD, stream_reader_next(&rd, &rec), rd.msg);
    TEST_ASSERT_EQUAL_INT_MESSAGE(STREAM_RECORD, stream_reader_next(&rd, &rec), rd.msg);
    TEST_ASSERT_EQUAL_INT(STREAM_REC_INIT, rec.kind);
    TEST_ASSERT_TRUE(rec.lat_rad == 1e-310);                  /* exact */
    TEST_ASSERT_TRUE(rec.lon_rad == -4.9406564584124654e-324); /* the smallest subnormal */
    TEST_ASSERT_TRUE(rec.lon_rad < 0.0);
    TEST_ASSERT_TRUE(rec.alt_ft == 0.0);                       /* 1e-400 rounds to 0 */
    TEST_ASSERT_EQUAL_INT(STREAM_END, stream_reader_next(&rd, &rec));
    stream_reader_close(&rd);
    TEST_ASSERT_EQUAL_STRING("mem:2: not a finite number: '-1e309'",
                             first_error("stream 1\ninit 0 0 -1e309 0 0 0 0 0\n"));
}

static void test_non_positive_ins_step_is_an_error(void)
{
    TEST_ASSERT_EQUAL_STRING("mem:3: ins dt_s must be > 0: '0'",
                             first_error("stream 1\ninit 0 0 0 0 0 0 0 0\n"
                                         "ins 0.1 0 0 0 0 0 0 0 0 0 0 0\n"));
}

static void test_bad_sat_id_is_an_error(void)
{
    TEST_ASSERT_EQUAL_STRING("mem:3: bad sat_id: '2.5'",
                             first_error("stream 1\ninit 0 0 0 0 0 0 0 0\npr 5 2.5 1 2 3 4\n"));
    stream_reader_close(&rd);
    TEST_ASSERT_EQUAL_STRING("mem:3: bad sat_id: '100001'",
                             first_error("stream 1\ninit 0 0 0 0 0 0 0 0\npr 5 100001 1 2 3 4\n"));
    stream_reader_close(&rd);
    TEST_ASSERT_EQUAL_STRING("mem:3: bad sat_id: '-1'",
                             first_error("stream 1\ninit 0 0 0 0 0 0 0 0\npr 5 -1 1 2 3 4\n"));
}

static void test_bad_design_record_is_an_error(void)
{
    TEST_ASSERT_EQUAL_STRING("mem:2: bad design record",
                             first_error("stream 1\ndesign E linearization legacy\n"));
    stream_reader_close(&rd);
    TEST_ASSERT_EQUAL_STRING("mem:2: unknown linearization: 'exact'",
                             first_error("stream 1\ndesign A linearization exact\n"));
}

static void test_design_after_init_is_an_error(void)
{
    TEST_ASSERT_EQUAL_STRING("mem:3: design record repeated or after init",
                             first_error("stream 1\ninit 0 0 0 0 0 0 0 0\n"
                                         "design A linearization legacy\n"));
}

static void test_record_before_init_is_an_error(void)
{
    TEST_ASSERT_EQUAL_STRING("mem:2: record before init", first_error("stream 1\ntu 5\n"));
}

static void test_repeated_init_is_an_error(void)
{
    TEST_ASSERT_EQUAL_STRING("mem:3: repeated init record",
                             first_error("stream 1\ninit 0 0 0 0 0 0 0 0\n"
                                         "init 0 0 0 0 0 0 0 0\n"));
}

static void test_too_long_line_is_an_error(void)
{
    static char text[STREAM_MAX_LINE + 64];
    memset(text, ' ', sizeof text);
    memcpy(text, "stream 1\n", 9);
    text[sizeof text - 2] = '\n';
    text[sizeof text - 1] = '\0';
    TEST_ASSERT_EQUAL_STRING("mem:2: line too long", first_error(text));
}

static void test_reader_stays_failed_after_an_error(void)
{
    (void)first_error("stream 1\nbogus\ninit 0 0 0 0 0 0 0 0\n");
    TEST_ASSERT_EQUAL_INT(STREAM_ERROR, stream_reader_next(&rd, &rec));
}

static void test_null_arguments_are_errors(void)
{
    char msg[64];
    TEST_ASSERT_EQUAL_INT(STREAM_ERROR, stream_reader_next(NULL, &rec));
    open_text(good);
    TEST_ASSERT_EQUAL_INT(STREAM_ERROR, stream_reader_next(&rd, NULL));
    TEST_ASSERT_EQUAL_INT(-1, stream_parse_line(NULL, &rec, msg, sizeof msg));
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_well_formed_stream_gives_every_record_with_exact_values);
    RUN_TEST(test_seventeen_digit_values_round_trip_bit_exact);
    RUN_TEST(test_missing_version_is_an_error_on_line_one);
    RUN_TEST(test_unsupported_version_is_an_error);
    RUN_TEST(test_empty_stream_is_an_error);
    RUN_TEST(test_unknown_keyword_is_an_error_naming_it);
    RUN_TEST(test_missing_field_is_an_error);
    RUN_TEST(test_malformed_baro_record_is_an_error);
    RUN_TEST(test_extra_field_is_an_error);
    RUN_TEST(test_non_numeric_field_is_an_error);
    RUN_TEST(test_non_finite_field_is_an_error);
    RUN_TEST(test_subnormal_and_underflowing_fields_read_back_exactly);
    RUN_TEST(test_non_positive_ins_step_is_an_error);
    RUN_TEST(test_bad_sat_id_is_an_error);
    RUN_TEST(test_bad_design_record_is_an_error);
    RUN_TEST(test_design_after_init_is_an_error);
    RUN_TEST(test_record_before_init_is_an_error);
    RUN_TEST(test_repeated_init_is_an_error);
    RUN_TEST(test_too_long_line_is_an_error);
    RUN_TEST(test_reader_stays_failed_after_an_error);
    RUN_TEST(test_null_arguments_are_errors);
    return UNITY_END();
}
