/*
 * test_cli_replay.c -- `igi-sim --dump-inputs` writes the filter input stream
 * exactly as it fed the filters: replaying the dumped stream through a fresh
 * filter reproduces the estimates igi-sim wrote to run_<design>.csv.  The
 * stream of --design all has a baro record every cycle (design D takes it):
 * D's replay feeds it to igi_filter_baro_altitude, A, B and C skip it, as
 * igi-sim did.
 *
 * The CTest fixture cli_replay_run (tests/cli/CMakeLists.txt) runs
 *   igi-sim --scenario tests/cli/data/short_mission.yaml --design all
 *           --linearization best_estimate --gate off --dump-inputs DIR/stream.txt --out DIR
 * in this build (same precision), then this suite replays DIR/stream.txt.
 * Configuration: the filter defaults with the scenario's k1..k3 and
 * measurement sigmas, which equal the defaults (Table 3-1 / Section 2.3).
 *
 * Tolerance: run_<design>.csv prints %.10g, so a value and its replay agree to
 * 10 significant digits: |a - b| <= 1e-9 |a| + 1e-12 (the absolute part covers
 * values printed as exact zeros).  Anything the stream lost or reordered
 * (a measurement, an INS step, a rounding of %.17g) would show far above that
 * after 12 cycles of a 16-19 state filter.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "igi/filter.h"
#include "igi_stream/convert.h"
#include "igi_stream/reader.h"
#include "igi_stream/writer.h"
#include "unity.h"

#ifndef CLI_REPLAY_DIR
#error "CLI_REPLAY_DIR must name the fixture's output directory"
#endif

#define MAX_ROWS 64
#define MAX_COLS 128
#define LINE_MAX_CHARS 8192

/* Columns compared: states whose CSV unit is the API unit (factor 1). */
static const char *const compared[] = {"est_dh_ft", "est_dve_fps", "est_dvn_fps",
                                       "est_dvz_fps", "est_dtu_ft", "est_dtru_fps"};
#define N_COMPARED (sizeof compared / sizeof compared[0])

typedef struct csv_table {
    size_t n_rows;
    double v[MAX_ROWS][N_COMPARED + 2]; /* t_s, after_update, compared... */
    double alt[MAX_ROWS];               /* est of the first altimeter state */
} csv_table;

void setUp(void) {}
void tearDown(void) {}

static int col_index(char *header, const char *name)
{
    char buf[LINE_MAX_CHARS];
    char *tok;
    int i = 0;
    (void)snprintf(buf, sizeof buf, "%s", header);
    for (tok = strtok(buf, ",\n"); tok != NULL; tok = strtok(NULL, ",\n"), ++i) {
        if (strcmp(tok, name) == 0) {
            return i;
        }
    }
    return -1;
}

static void split(char *line, double out[MAX_COLS], int *n)
{
    char *tok;
    *n = 0;
    for (tok = strtok(line, ",\n"); tok != NULL && *n < MAX_COLS; tok = strtok(NULL, ",\n")) {
        out[(*n)++] = strtod(tok, NULL);
    }
}

static void load_csv(const char *path, const char *alt_col, csv_table *t)
{
    static char line[LINE_MAX_CHARS], header[LINE_MAX_CHARS];
    int idx[N_COMPARED + 3];
    double vals[MAX_COLS];
    size_t k;
    int n;
    FILE *fp = fopen(path, "r");
    TEST_ASSERT_NOT_NULL_MESSAGE(fp, path);
    memset(t, 0, sizeof *t);
    do {
        TEST_ASSERT_NOT_NULL(fgets(header, sizeof header, fp));
    } while (header[0] == '#');
    idx[0] = col_index(header, "t_s");
    idx[1] = col_index(header, "after_update");
    for (k = 0; k < N_COMPARED; ++k) {
        idx[k + 2] = col_index(header, compared[k]);
        TEST_ASSERT_TRUE_MESSAGE(idx[k + 2] >= 0, compared[k]);
    }
    idx[N_COMPARED + 2] = col_index(header, alt_col);
    TEST_ASSERT_TRUE_MESSAGE(idx[N_COMPARED + 2] >= 0, alt_col);
    while (fgets(line, sizeof line, fp) != NULL && t->n_rows < MAX_ROWS) {
        split(line, vals, &n);
        for (k = 0; k < N_COMPARED + 2; ++k) {
            t->v[t->n_rows][k] = vals[idx[k]];
        }
        t->alt[t->n_rows] = vals[idx[N_COMPARED + 2]];
        t->n_rows++;
    }
    (void)fclose(fp);
}

static void assert_close(double want, double got, const char *what, double t_s)
{
    char msg[160];
    (void)snprintf(msg, sizeof msg, "%s at t = %g s: csv %.10g replay %.10g", what, t_s, want,
                   got);
    TEST_ASSERT_TRUE_MESSAGE(fabs(want - got) <= 1e-9 * fabs(want) + 1e-12, msg);
}

static void compare_row(const csv_table *t, size_t row, const igi_filter *f, double after)
{
    igi_filter_estimate e;
    static const size_t st[N_COMPARED] = {IGI_ST_DH,  IGI_ST_DVE, IGI_ST_DVN,
                                          IGI_ST_DVZ, IGI_ST_TU,  IGI_ST_TRU};
    size_t k;
    TEST_ASSERT_TRUE_MESSAGE(row < t->n_rows, "stream has more cycles than the csv");
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(f, &e));
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, after, t->v[row][1]);
    assert_close(t->v[row][0], (double)e.t_us * 1.0e-6, "t_s", t->v[row][0]);
    for (k = 0; k < N_COMPARED; ++k) {
        assert_close(t->v[row][k + 2], (double)e.x[st[k]], compared[k], t->v[row][0]);
    }
    assert_close(t->alt[row], (double)e.x[IGI_ST_ALT0], "altimeter state", t->v[row][0]);
}

static void replay(igi_design design, const char *csv_name, const char *alt_col)
{
    static csv_table t;
    static igi_filter f;
    static igi_filter_scratch scratch;
    igi_filter_config cfg;
    stream_reader r;
    stream_record rec;
    char path[512];
    size_t row = 0, n_baro = 0;
    int rc, pending_after = 0;

    (void)snprintf(path, sizeof path, "%s/%s", CLI_REPLAY_DIR, csv_name);
    load_csv(path, alt_col, &t);
    TEST_ASSERT_EQUAL_INT(24, (int)t.n_rows); /* 12 cycles x (before, after) */

    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));

    cfg.design = design;
    cfg.linearization = IGI_LIN_BEST_ESTIMATE;
    cfg.gate_sigma = IGI_R(0.0);
    (void)snprintf(path, sizeof path, "%s/stream.txt", CLI_REPLAY_DIR);
    TEST_ASSERT_EQUAL_INT_MESSAGE(0, stream_reader_open_file(&r, path), r.msg);
    while ((rc = stream_reader_next(&r, &rec)) == STREAM_RECORD) {
        igi_nav_state n0;
        igi_ins_sample s;
        stream_meas zm;
        igi_meas_result res;
        if (pending_after && rec.kind != STREAM_REC_PR && rec.kind != STREAM_REC_PRR &&
            rec.kind != STREAM_REC_BARO) {
            compare_row(&t, row++, &f, 1.0); /* the cycle's measurements are done */
            pending_after = 0;
        }
        switch (rec.kind) {
        case STREAM_REC_INIT:
            TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_record_to_nav_state(&rec, &n0));
            TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &n0, &scratch));
            break;
        case STREAM_REC_INS:
            TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_record_to_ins_sample(&rec, &s));
            TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_ins_sample(&f, &s));
            break;
        case STREAM_REC_TU:
            TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_time_update(&f));
            compare_row(&t, row++, &f, 0.0);
            pending_after = 1;
            break;
        case STREAM_REC_PR:
        case STREAM_REC_PRR:
            TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_record_to_meas(&rec, &zm));
            TEST_ASSERT_EQUAL_INT(IGI_OK, stream_meas_apply(&f, &zm, &res));
            break;
        case STREAM_REC_BARO:
            n_baro++;
            if (design == IGI_DESIGN_D) {
                stream_baro zb;
                TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_record_to_baro(&rec, &zb));
                TEST_ASSERT_EQUAL_INT(IGI_OK, stream_baro_apply(&f, &zb, &res));
            }
            break;
        default:
            break;
        }
    }
    TEST_ASSERT_EQUAL_INT_MESSAGE(STREAM_END, rc, r.msg);
    stream_reader_close(&r);
    if (pending_after) {
        compare_row(&t, row++, &f, 1.0);
    }
    TEST_ASSERT_EQUAL_INT((int)t.n_rows, (int)row);
    TEST_ASSERT_EQUAL_INT(12, (int)n_baro); /* one a cycle, the 2 jammed ones too */
}

static void test_replay_of_dumped_stream_reproduces_design_A(void)
{
    replay(IGI_DESIGN_A, "run_A.csv", "est_e_po_ft");
}

static void test_replay_of_dumped_stream_reproduces_design_B(void)
{
    replay(IGI_DESIGN_B, "run_B.csv", "est_e_bh_ft");
}

static void test_replay_of_dumped_stream_reproduces_design_C(void)
{
    replay(IGI_DESIGN_C, "run_C.csv", "est_e_seff_1");
}

static void test_replay_of_dumped_stream_reproduces_design_D(void)
{
    replay(IGI_DESIGN_D, "run_D.csv", "est_e_po_ft");
}

/* The stream library's writer formats every record of igi-sim's dump back
 * into the very line igi-sim wrote (comment lines aside). */
static void test_dumped_stream_written_back_is_byte_identical(void)
{
    static char line[STREAM_MAX_LINE + 2], out[STREAM_LINE_BYTES];
    char path[512];
    stream_reader r;
    stream_record rec;
    FILE *fp;
    long n = 0;
    int rc = STREAM_RECORD;
    (void)snprintf(path, sizeof path, "%s/stream.txt", CLI_REPLAY_DIR);
    fp = fopen(path, "r");
    TEST_ASSERT_NOT_NULL_MESSAGE(fp, path);
    TEST_ASSERT_EQUAL_INT_MESSAGE(0, stream_reader_open_file(&r, path), r.msg);
    while (fgets(line, (int)sizeof line, fp) != NULL) {
        if (line[0] == '#') {
            continue;
        }
        rc = stream_reader_next(&r, &rec);
        TEST_ASSERT_EQUAL_INT_MESSAGE(STREAM_RECORD, rc, r.msg);
        TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_format_record(&rec, out, sizeof out, NULL));
        TEST_ASSERT_EQUAL_STRING(line, out);
        n++;
    }
    (void)fclose(fp);
    TEST_ASSERT_EQUAL_INT_MESSAGE(STREAM_END, stream_reader_next(&r, &rec), r.msg);
    stream_reader_close(&r);
    /* 60 s: 600 ins, 12 tu, 96 measurements, stream, design-less init */
    TEST_ASSERT_TRUE(n >= 600L + 12L + 2L);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_dumped_stream_written_back_is_byte_identical);
    RUN_TEST(test_replay_of_dumped_stream_reproduces_design_A);
    RUN_TEST(test_replay_of_dumped_stream_reproduces_design_B);
    RUN_TEST(test_replay_of_dumped_stream_reproduces_design_C);
    RUN_TEST(test_replay_of_dumped_stream_reproduces_design_D);
    return UNITY_END();
}
