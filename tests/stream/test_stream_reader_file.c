/*
 * test_stream_reader_file.c -- the stream reader's file source (host only):
 * a missing file is an error, and the committed synthetic stream
 * (tests/golden/filter_stream_synth.txt) reads to its end with the record
 * counts its generator wrote (tools/igi/reference/make_stream.py: 200 s of 10-Hz
 * INS steps, 40 cycles of 5 s, measurements in the 32 cycles up to 160 s,
 * 4 satellites each).
 */
#include <string.h>

#include "igi_stream/reader.h"
#include "unity.h"

static stream_reader rd;
static stream_record rec;

void setUp(void) { memset(&rec, 0, sizeof rec); }
void tearDown(void) { stream_reader_close(&rd); }

static void test_missing_file_is_an_error(void)
{
    TEST_ASSERT_EQUAL_INT(-1, stream_reader_open_file(&rd, "/nonexistent/igi/stream.txt"));
    TEST_ASSERT_EQUAL_STRING("cannot open /nonexistent/igi/stream.txt", rd.msg);
    TEST_ASSERT_EQUAL_INT(STREAM_ERROR, stream_reader_next(&rd, &rec));
}

static void test_synthetic_stream_reads_to_the_end_with_expected_counts(void)
{
    long count[8] = {0};
    int res;
    double last_tu = -1.0, last_ins = -1.0;
    TEST_ASSERT_EQUAL_INT_MESSAGE(0, stream_reader_open_file(&rd,
        IGI_SOURCE_DIR "/tests/golden/filter_stream_synth.txt"), rd.msg);
    while ((res = stream_reader_next(&rd, &rec)) == STREAM_RECORD) {
        count[rec.kind]++;
        if (rec.kind == STREAM_REC_INS) {
            last_ins = rec.t_s;
        } else if (rec.kind == STREAM_REC_TU) {
            /* tu carries the time of the last ins record exactly */
            TEST_ASSERT_DOUBLE_WITHIN(0.0, last_ins, rec.t_s);
            last_tu = rec.t_s;
        } else if (rec.kind == STREAM_REC_PR || rec.kind == STREAM_REC_PRR) {
            TEST_ASSERT_DOUBLE_WITHIN(0.0, last_tu, rec.t_s);
        }
    }
    TEST_ASSERT_EQUAL_INT_MESSAGE(STREAM_END, res, rd.msg);
    TEST_ASSERT_EQUAL_INT(1, count[STREAM_REC_VERSION]);
    TEST_ASSERT_EQUAL_INT(1, count[STREAM_REC_DESIGN]);
    TEST_ASSERT_EQUAL_INT(1, count[STREAM_REC_INIT]);
    TEST_ASSERT_EQUAL_INT(2000, count[STREAM_REC_INS]);
    TEST_ASSERT_EQUAL_INT(40, count[STREAM_REC_TU]);
    TEST_ASSERT_EQUAL_INT(128, count[STREAM_REC_PR]);
    TEST_ASSERT_EQUAL_INT(128, count[STREAM_REC_PRR]);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_missing_file_is_an_error);
    RUN_TEST(test_synthetic_stream_reads_to_the_end_with_expected_counts);
    return UNITY_END();
}
