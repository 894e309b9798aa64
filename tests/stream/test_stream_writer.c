/*
 * test_stream_writer.c -- the stream writer (igi_stream/writer.h): every
 * record the reader gives, formatted back, is the line it came from, byte
 * for byte, for the committed mission stream (written by igi-sim) and the
 * synthetic stream (written by tools/igi/reference/make_stream.py); each kind's
 * line; nothing the reader would refuse is written; each error path.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "igi_stream/reader.h"
#include "igi_stream/writer.h"
#include "unity.h"

void setUp(void) {}
void tearDown(void) {}

/* The whole file in memory (NUL-terminated; the caller frees). */
static char *slurp(const char *path, size_t *len)
{
    FILE *fp = fopen(path, "rb");
    char *buf;
    long n;
    TEST_ASSERT_NOT_NULL_MESSAGE(fp, path);
    TEST_ASSERT_EQUAL_INT(0, fseek(fp, 0L, SEEK_END));
    n = ftell(fp);
    TEST_ASSERT_TRUE(n > 0);
    rewind(fp);
    buf = (char *)malloc((size_t)n + 1u);
    TEST_ASSERT_NOT_NULL(buf);
    TEST_ASSERT_EQUAL_INT((int)n, (int)fread(buf, 1u, (size_t)n, fp));
    buf[n] = '\0';
    (void)fclose(fp);
    *len = (size_t)n;
    return buf;
}

/* The text without its comment-only and blank lines (the reader skips
 * them; the writer writes records only). */
static size_t records_only(const char *text, char *out)
{
    size_t used = 0u;
    const char *p = text;
    while (*p != '\0') {
        const char *nl = strchr(p, '\n');
        size_t n = (nl != NULL) ? (size_t)(nl - p) + 1u : strlen(p);
        if (p[0] != '#' && p[0] != '\n') {
            memcpy(out + used, p, n);
            used += n;
        }
        p += n;
    }
    out[used] = '\0';
    return used;
}

/* Read path with the library's reader, format every record back and compare
 * with the file's record lines. */
static void assert_round_trip_is_byte_identical(const char *path, long min_records)
{
    stream_reader rd;
    stream_record rec;
    size_t len, want_len, used = 0u;
    char *text = slurp(path, &len);
    char *want = (char *)malloc(len + 1u);
    char *got = (char *)malloc(len + 1u);
    long n = 0;
    int res;
    TEST_ASSERT_NOT_NULL(want);
    TEST_ASSERT_NOT_NULL(got);
    want_len = records_only(text, want);
    TEST_ASSERT_EQUAL_INT_MESSAGE(0, stream_reader_open_file(&rd, path), rd.msg);
    while ((res = stream_reader_next(&rd, &rec)) == STREAM_RECORD) {
        size_t k = 0u;
        TEST_ASSERT_TRUE(used < len);
        TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_format_record(&rec, got + used, len + 1u - used, &k));
        used += k;
        n++;
    }
    TEST_ASSERT_EQUAL_INT_MESSAGE(STREAM_END, res, rd.msg);
    stream_reader_close(&rd);
    TEST_ASSERT_TRUE(n >= min_records);
    TEST_ASSERT_EQUAL_UINT((unsigned)want_len, (unsigned)used);
    TEST_ASSERT_EQUAL_INT(0, memcmp(want, got, used));
    free(text);
    free(want);
    free(got);
}

static void test_mission_stream_written_back_is_byte_identical(void)
{
    /* 690 s of 10-Hz ins, 138 tu, the measurements up to 685 s */
    assert_round_trip_is_byte_identical(IGI_SOURCE_DIR "/tests/golden/filter_stream_mission.txt",
                                        6900L + 138L);
}

static void test_synthetic_stream_written_back_is_byte_identical(void)
{
    /* the counts of test_stream_reader_file: 2 + 1 + 2000 + 40 + 256 */
    assert_round_trip_is_byte_identical(IGI_SOURCE_DIR "/tests/golden/filter_stream_synth.txt",
                                        2299L);
}

static void test_each_kind_formats_with_17_significant_digits(void)
{
    stream_record r;
    char line[STREAM_LINE_BYTES];
    size_t len = 0u;
    memset(&r, 0, sizeof r);
    r.kind = STREAM_REC_VERSION;
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_format_record(&r, line, sizeof line, &len));
    TEST_ASSERT_EQUAL_STRING("stream 1\n", line);
    TEST_ASSERT_EQUAL_INT(9, (int)len);
    r.kind = STREAM_REC_DESIGN;
    r.design = 'B';
    r.linearization = IGI_LIN_BEST_ESTIMATE;
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_format_record(&r, line, sizeof line, NULL));
    TEST_ASSERT_EQUAL_STRING("design B linearization best_estimate\n", line);
    memset(&r, 0, sizeof r);
    r.kind = STREAM_REC_TU;
    r.t_s = 0.1;
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_format_record(&r, line, sizeof line, NULL));
    TEST_ASSERT_EQUAL_STRING("tu 0.10000000000000001\n", line);
    r.kind = STREAM_REC_PR;
    r.t_s = 5.0;
    r.sat_id = 17;
    r.sat_ecef_ft[0] = -1.5;
    r.sat_ecef_ft[1] = 2.0;
    r.sat_ecef_ft[2] = 1e20;
    r.z = -0.25;
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_format_record(&r, line, sizeof line, NULL));
    TEST_ASSERT_EQUAL_STRING("pr 5 17 -1.5 2 1e+20 -0.25\n", line);
    r.kind = STREAM_REC_PRR;
    r.sat_vel_ecef_fps[0] = 3.0;
    r.sat_vel_ecef_fps[1] = -4.0;
    r.sat_vel_ecef_fps[2] = 0.5;
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_format_record(&r, line, sizeof line, NULL));
    TEST_ASSERT_EQUAL_STRING("prr 5 17 -1.5 2 1e+20 3 -4 0.5 -0.25\n", line);
    memset(&r, 0, sizeof r);
    r.kind = STREAM_REC_BARO;
    r.t_s = 5.0;
    r.z = 0.1;
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_format_record(&r, line, sizeof line, NULL));
    TEST_ASSERT_EQUAL_STRING("baro 5 0.10000000000000001\n", line);
    r.kind = STREAM_REC_DESIGN;
    r.design = 'D';
    r.linearization = IGI_LIN_LEGACY;
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_format_record(&r, line, sizeof line, NULL));
    TEST_ASSERT_EQUAL_STRING("design D linearization legacy\n", line);
}

static void test_typed_writers_write_what_the_reader_reads_back(void)
{
    igi_nav_state nav;
    igi_ins_sample s;
    stream_meas m;
    stream_baro b;
    stream_reader rd;
    stream_record rec;
    char buf[4096];
    FILE *fp = tmpfile();
    size_t n;
    TEST_ASSERT_NOT_NULL(fp);
    memset(&nav, 0, sizeof nav);
    memset(&s, 0, sizeof s);
    memset(&m, 0, sizeof m);
    nav.t_us = 0;
    nav.lat_rad = IGI_R(0.7417649);
    nav.alt_ft = IGI_R(23335.0);
    nav.v_enu_fps[0] = IGI_R(819.0);
    nav.wander_rad = IGI_R(0.05);
    s.t_us = 100000;
    m.t_us = 100000;
    s.dt_s = IGI_R(0.1);
    s.dv_enu_fps[2] = IGI_R(3.2174);
    m.is_prr = 1;
    m.sat_id = 3;
    m.sat_ecef_ft[0] = IGI_R(6.6e7);
    m.sat_vel_ecef_fps[1] = IGI_R(-1.0e4);
    m.z = IGI_R(0.45);
    b.t_us = 100000;
    b.z_ft = IGI_R(-87.3);
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_write_comment(fp, "test stream"));
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_write_version(fp));
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_write_design(fp, 'A', IGI_LIN_LEGACY));
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_write_init(fp, 0.0, &nav));
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_write_ins(fp, 0.1, &s));
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_write_tu(fp, 0.1));
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_write_meas(fp, 0.1, &m));
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_write_baro(fp, 0.1, &b));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_VALUE, stream_write_baro(fp, 0.2, &b));  /* not its tag */
    rewind(fp);
    n = fread(buf, 1u, sizeof buf - 1u, fp);
    buf[n] = '\0';
    (void)fclose(fp);
    TEST_ASSERT_EQUAL_INT(0, strncmp(buf, "# test stream\nstream 1\ndesign A linearization legacy\ninit 0 ", 60));
    stream_reader_open_mem(&rd, buf, n, "tmp");
    TEST_ASSERT_EQUAL_INT(STREAM_RECORD, stream_reader_next(&rd, &rec));
    TEST_ASSERT_EQUAL_INT(STREAM_REC_VERSION, rec.kind);
    TEST_ASSERT_EQUAL_INT(STREAM_RECORD, stream_reader_next(&rd, &rec));
    TEST_ASSERT_EQUAL_INT(IGI_LIN_LEGACY, rec.linearization);
    TEST_ASSERT_EQUAL_INT(STREAM_RECORD, stream_reader_next(&rd, &rec));
    TEST_ASSERT_TRUE((double)nav.lat_rad == rec.lat_rad);   /* exact */
    TEST_ASSERT_TRUE((double)nav.wander_rad == rec.wander_rad);
    TEST_ASSERT_EQUAL_INT(STREAM_RECORD, stream_reader_next(&rd, &rec));
    TEST_ASSERT_TRUE((double)s.dv_enu_fps[2] == rec.dv_enu_fps[2]);
    TEST_ASSERT_EQUAL_INT(STREAM_RECORD, stream_reader_next(&rd, &rec));
    TEST_ASSERT_EQUAL_INT(STREAM_REC_TU, rec.kind);
    TEST_ASSERT_EQUAL_INT(STREAM_RECORD, stream_reader_next(&rd, &rec));
    TEST_ASSERT_EQUAL_INT(STREAM_REC_PRR, rec.kind);
    TEST_ASSERT_EQUAL_INT(3, rec.sat_id);
    TEST_ASSERT_TRUE((double)m.sat_vel_ecef_fps[1] == rec.sat_vel_ecef_fps[1]);
    TEST_ASSERT_TRUE((double)m.z == rec.z);
    TEST_ASSERT_EQUAL_INT(STREAM_RECORD, stream_reader_next(&rd, &rec));
    TEST_ASSERT_EQUAL_INT(STREAM_REC_BARO, rec.kind);
    TEST_ASSERT_TRUE(0.1 == rec.t_s);
    TEST_ASSERT_TRUE((double)b.z_ft == rec.z);              /* exact */
    TEST_ASSERT_EQUAL_INT(STREAM_END, stream_reader_next(&rd, &rec));
    stream_reader_close(&rd);
}

static void test_writer_errors_are_reported(void)
{
    stream_record r;
    char line[STREAM_LINE_BYTES];
    char tiny[8];
    memset(&r, 0, sizeof r);
    r.kind = STREAM_REC_TU;
    r.t_s = 0.1;
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_format_record(NULL, line, sizeof line, NULL));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_format_record(&r, NULL, sizeof line, NULL));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_format_record(&r, line, 0u, NULL));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_SPACE, stream_format_record(&r, tiny, sizeof tiny, NULL));
    TEST_ASSERT_EQUAL_STRING("", tiny);
    r.kind = (stream_kind)99;
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_KIND, stream_format_record(&r, line, sizeof line, NULL));
    r.kind = STREAM_REC_DESIGN;
    r.design = 'E';
    r.linearization = IGI_LIN_LEGACY;
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_KIND, stream_format_record(&r, line, sizeof line, NULL));
    r.design = 'A';
    r.linearization = (igi_linearization)0;
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_KIND, stream_format_record(&r, line, sizeof line, NULL));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_write_record(NULL, &r));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_write_comment(NULL, "x"));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_write_version(NULL));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_write_init(stdout, 0.0, NULL));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_write_ins(stdout, 0.0, NULL));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_write_meas(stdout, 0.0, NULL));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_write_baro(stdout, 0.0, NULL));
}

/* Format r expecting STREAM_ERR_VALUE and an emptied buffer. */
static void assert_value_refused(const stream_record *r)
{
    char line[STREAM_LINE_BYTES];
    memset(line, 'x', sizeof line);
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_VALUE, stream_format_record(r, line, sizeof line, NULL));
    TEST_ASSERT_EQUAL_STRING("", line);
}

/* Format r, read the line back with the reader: the same record. */
static void assert_reads_back(const stream_record *r)
{
    char line[STREAM_LINE_BYTES], msg[128];
    stream_record back;
    msg[0] = '\0';
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_format_record(r, line, sizeof line, NULL));
    TEST_ASSERT_EQUAL_INT_MESSAGE(1, stream_parse_line(line, &back, msg, sizeof msg), msg);
    TEST_ASSERT_EQUAL_INT(r->kind, back.kind);
    TEST_ASSERT_EQUAL_MEMORY(&r->t_s, &back.t_s, sizeof back.t_s);
    TEST_ASSERT_EQUAL_INT(r->sat_id, back.sat_id);
    TEST_ASSERT_EQUAL_MEMORY(r->sat_ecef_ft, back.sat_ecef_ft, sizeof back.sat_ecef_ft);
    TEST_ASSERT_EQUAL_MEMORY(r->sat_vel_ecef_fps, back.sat_vel_ecef_fps,
                             sizeof back.sat_vel_ecef_fps);
    TEST_ASSERT_EQUAL_MEMORY(&r->z, &back.z, sizeof back.z);
    TEST_ASSERT_EQUAL_MEMORY(&r->lat_rad, &back.lat_rad, sizeof back.lat_rad);
    TEST_ASSERT_EQUAL_MEMORY(&r->dt_s, &back.dt_s, sizeof back.dt_s);
}

/* What the writer writes the reader reads: a value the reader would refuse
 * (not finite, an ins step not > 0, a sat_id outside 0..100000) is refused
 * here; a subnormal is written and reads back bit-exact. */
static void test_values_the_reader_refuses_are_not_written(void)
{
    stream_record r;
    memset(&r, 0, sizeof r);
    r.kind = STREAM_REC_TU;
    r.t_s = (double)NAN;
    assert_value_refused(&r);
    r.t_s = (double)INFINITY;
    assert_value_refused(&r);
    r.t_s = 1e-310;
    assert_reads_back(&r);

    memset(&r, 0, sizeof r);
    r.kind = STREAM_REC_INIT;
    r.wander_rad = (double)NAN;
    assert_value_refused(&r);
    r.wander_rad = 0.0;
    r.v_enu_fps[2] = -(double)INFINITY;
    assert_value_refused(&r);
    r.v_enu_fps[2] = 0.0;
    r.lat_rad = 4.9406564584124654e-324;
    assert_reads_back(&r);

    memset(&r, 0, sizeof r);
    r.kind = STREAM_REC_BARO;
    r.z = (double)NAN;
    assert_value_refused(&r);
    r.z = -(double)INFINITY;
    assert_value_refused(&r);
    r.z = -4.9406564584124654e-324;
    assert_reads_back(&r);

    memset(&r, 0, sizeof r);
    r.kind = STREAM_REC_INS;
    r.dt_s = 0.0;
    assert_value_refused(&r);
    r.dt_s = -0.1;
    assert_value_refused(&r);
    r.dt_s = 0.1;
    r.dv_enu_fps[1] = (double)NAN;
    assert_value_refused(&r);
    r.dv_enu_fps[1] = 0.0;
    r.alt_ft = (double)INFINITY;
    assert_value_refused(&r);
    r.alt_ft = 0.0;
    assert_reads_back(&r);

    memset(&r, 0, sizeof r);
    r.kind = STREAM_REC_PR;
    r.sat_id = -1;
    assert_value_refused(&r);
    r.sat_id = 100001;
    assert_value_refused(&r);
    r.sat_id = 100000;
    r.z = (double)NAN;
    assert_value_refused(&r);
    r.z = -2.5e-320;
    assert_reads_back(&r);
    r.sat_ecef_ft[2] = (double)INFINITY;
    assert_value_refused(&r);

    memset(&r, 0, sizeof r);
    r.kind = STREAM_REC_PRR;
    r.sat_id = 0;
    r.sat_vel_ecef_fps[0] = (double)NAN;
    assert_value_refused(&r);
    r.sat_vel_ecef_fps[0] = 3.0;
    assert_reads_back(&r);
    r.sat_id = 100001;
    assert_value_refused(&r);
}

/* A newline would end the comment and put the rest on a line of its own:
 * refused, nothing written. */
static void test_comment_with_a_newline_is_refused_and_writes_nothing(void)
{
    FILE *fp = tmpfile();
    TEST_ASSERT_NOT_NULL(fp);
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_VALUE, stream_write_comment(fp, "path a\nstream 1"));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_VALUE, stream_write_comment(fp, "\n"));
    TEST_ASSERT_EQUAL_INT(0, (int)ftell(fp));
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_write_comment(fp, "one line\t(tab kept)"));
    TEST_ASSERT_EQUAL_INT(22, (int)ftell(fp));
    (void)fclose(fp);
}

static void test_a_full_file_is_an_io_error(void)
{
    FILE *fp = fopen("/dev/full", "w");
    if (fp == NULL) {
        TEST_IGNORE_MESSAGE("no /dev/full on this host");
    }
    (void)setvbuf(fp, NULL, _IONBF, 0);
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_IO, stream_write_version(fp));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_IO, stream_write_comment(fp, "x"));
    (void)fclose(fp);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_mission_stream_written_back_is_byte_identical);
    RUN_TEST(test_synthetic_stream_written_back_is_byte_identical);
    RUN_TEST(test_each_kind_formats_with_17_significant_digits);
    RUN_TEST(test_typed_writers_write_what_the_reader_reads_back);
    RUN_TEST(test_writer_errors_are_reported);
    RUN_TEST(test_values_the_reader_refuses_are_not_written);
    RUN_TEST(test_comment_with_a_newline_is_refused_and_writes_nothing);
    RUN_TEST(test_a_full_file_is_an_io_error);
    return UNITY_END();
}
