/*
 * test_campaign_block.c -- the campaign worker's library side
 * (host_sim/campaign_stats.h, campaign_run.h, campaign_block.h, and the
 * reusable flight path of mission.h).
 *
 * On the 60-s mission of tests/cli/data/short_mission.yaml (12 filter
 * cycles, jamming 40-50 s): a run on a path made once is the run that makes
 * its own, bit for bit; a 1-seed block's sums are that run's own values,
 * taken from the cycle records by a consumer of the test (err, err^2,
 * sigma^2 and err^2/sigma^2 exactly; the NEES of every state group
 * (position, velocity, attitude, clock, altimeter) of designs A, B and C
 * against an explicit inverse of the block to 1e-9 relative; the NIS of the accepted
 * measurements exactly); a 3-seed block is the sum of the three 1-seed
 * blocks to the last bit; a run failing mid-flight is recorded with its
 * message and adds nothing; a scenario whose path cannot be made, or that
 * cannot be flown, gives every run failed; the block file's layout; the
 * refused arguments.
 */
#define _POSIX_C_SOURCE 200809L

#include "unity.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "campaign_block.h"
#include "campaign_run.h"
#include "campaign_stats.h"
#include "mission.h"
#include "mission_record.h"
#include "scenario.h"

/* sizes and counts compared as unsigned long (this Unity has no size_t form) */
#define EQ_SIZE(want, got) \
    TEST_ASSERT_EQUAL_UINT_MESSAGE((unsigned long)(want), (unsigned long)(got), #got)

#define SHORT IGI_SOURCE_DIR "/tests/cli/data/short_mission.yaml"

static sim_scenario sc;
static char err[1024];
static camp_block b1, b2, b3, b123;
static igi_filter unstarted;

void setUp(void)
{
    err[0] = '\0';
    TEST_ASSERT_EQUAL_INT_MESSAGE(SCN_OK, scenario_load(SHORT, &sc, err, sizeof err), err);
}

void tearDown(void)
{
    camp_block_free(&b1);
    camp_block_free(&b2);
    camp_block_free(&b3);
    camp_block_free(&b123);
}

static camp_run_cfg cfg_of(uint64_t first, size_t count)
{
    camp_run_cfg c;
    memset(&c, 0, sizeof c);
    c.scenario_path = SHORT;
    c.sc = &sc;
    c.design_on[MIS_DESIGN_A] = c.design_on[MIS_DESIGN_B] = c.design_on[MIS_DESIGN_C] = 1;
    c.design_on[MIS_DESIGN_D] = 1;
    c.lin = IGI_LIN_BEST_ESTIMATE;
    c.seed_first = first;
    c.seed_count = count;
    c.quiet = 1;
    return c;
}

static void run_block(camp_block *b, uint64_t first, size_t count, const mis_consumer *extra)
{
    camp_run_cfg c = cfg_of(first, count);
    c.extra = extra;
    TEST_ASSERT_EQUAL_INT_MESSAGE(MIS_OK, camp_run_block(b, &c, err, sizeof err), err);
}

/* The summed part of a block's buffer, as bytes. */
static void assert_same_sums(const camp_block *x, const camp_block *y)
{
    EQ_SIZE(x->lay.total, y->lay.total);
    EQ_SIZE(x->k, y->k);
    TEST_ASSERT_EQUAL_MEMORY(x->sum, y->sum, x->lay.total * sizeof(double));
}

/* ------------------------------------------------------------------ */
/* The reusable path                                                   */

static void test_run_on_a_path_made_once_is_the_run_that_makes_its_own(void)
{
    mission_path path;
    mission_opts o;
    mission_result r_own, r_path;
    mis_consumer c;
    int d;
    TEST_ASSERT_EQUAL_INT(MIS_OK,
                          camp_block_init(&b1, (const int[MIS_N_DESIGNS]){1, 1, 1, 1}, 20, 1));
    TEST_ASSERT_EQUAL_INT(MIS_OK,
                          camp_block_init(&b2, (const int[MIS_N_DESIGNS]){1, 1, 1, 1}, 20, 2));
    mission_default_opts(&o);
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        o.run_design[d] = 1;
    }
    o.quiet = 1;
    o.has_seed = 1;
    o.seed = 7;
    camp_block_consumer(&b1, &c);
    o.consumers = &c;
    o.n_consumers = 1;
    TEST_ASSERT_EQUAL_INT_MESSAGE(MIS_OK, mission_run(&sc, &o, &r_own, err, sizeof err), err);
    TEST_ASSERT_EQUAL_INT(MIS_OK, camp_block_end_run(&b1, 7, 1, NULL));

    TEST_ASSERT_EQUAL_INT_MESSAGE(MIS_OK, mission_path_make(&path, &sc, err, sizeof err), err);
    o.path = &path;
    camp_block_consumer(&b2, &c);
    /* twice: the second run skips the flight check the first one passed */
    TEST_ASSERT_EQUAL_INT_MESSAGE(MIS_OK, mission_run(&sc, &o, &r_path, err, sizeof err), err);
    TEST_ASSERT_EQUAL_INT(1, path.flight_checked);
    TEST_ASSERT_EQUAL_INT(MIS_OK, camp_block_end_run(&b2, 7, 1, NULL));
    assert_same_sums(&b1, &b2);
    TEST_ASSERT_EQUAL_MEMORY(&r_own, &r_path, sizeof r_own);
    TEST_ASSERT_EQUAL_INT_MESSAGE(MIS_OK, mission_run(&sc, &o, &r_path, err, sizeof err), err);
    TEST_ASSERT_EQUAL_MEMORY(&r_own, &r_path, sizeof r_own);
    TEST_ASSERT_EQUAL_MEMORY(b1.rows + 1, b2.rows + 1, (b1.n_fields - 1) * sizeof(double));
    mission_path_free(&path);
    mission_path_free(&path); /* freeing twice is harmless */
}

static void test_path_of_another_scenario_is_a_usage_error(void)
{
    static sim_scenario other;
    mission_path path;
    mission_opts o;
    TEST_ASSERT_EQUAL_INT(SCN_OK, scenario_load(SHORT, &other, err, sizeof err));
    TEST_ASSERT_EQUAL_INT(MIS_OK, mission_path_make(&path, &other, err, sizeof err));
    mission_default_opts(&o);
    o.quiet = 1;
    o.path = &path;
    TEST_ASSERT_EQUAL_INT(MIS_ERR_USAGE, mission_run(&sc, &o, NULL, err, sizeof err));
    TEST_ASSERT_NOT_NULL(strstr(err, "not made of this scenario"));
    mission_path_free(&path);
    TEST_ASSERT_EQUAL_INT(MIS_ERR_RUN, mission_path_make(NULL, &sc, err, sizeof err));
    TEST_ASSERT_EQUAL_INT(MIS_ERR_RUN, mission_path_make(&path, NULL, NULL, 0));
}

static void test_path_too_short_to_fly_is_the_scenarios_error(void)
{
    mission_path path;
    sc.duration_s = 0.05;
    TEST_ASSERT_EQUAL_INT(MIS_ERR_SCENARIO, mission_path_make(&path, &sc, err, sizeof err));
    TEST_ASSERT_NOT_NULL(strstr(err, "duration_s"));
    TEST_ASSERT_NULL(path.traj);
}

/* ------------------------------------------------------------------ */
/* A 1-seed block holds the run's own values                           */

#define MAXK 20

/* The test's own gathering of design A's after-update rows. */
typedef struct own_sums {
    size_t k;
    double err[MAXK][IGI_FILTER_MAX_STATES], err2[MAXK][IGI_FILTER_MAX_STATES];
    double var[MAXK][IGI_FILTER_MAX_STATES], nees1[MAXK][IGI_FILTER_MAX_STATES];
    double nees_grp[MIS_N_DESIGNS][MAXK][CAMP_MAX_GROUPS];   /* every design's groups */
    double nis_pr[MAXK], n_pr[MAXK], nis_prr[MAXK], n_prr[MAXK];
    double nis_baro[MAXK], n_baro[MAXK];                      /* design D's */
    double t[MAXK], none_dh[MAXK];
} own_sums;

static own_sums own;

/* e^T P^-1 e of the 1x1, 2x2 or 3x3 block at first, by the explicit inverse
 * (adjugate over determinant). */
static double explicit_nees(const igi_real *p, size_t ld, const double *e, size_t first,
                            size_t dim)
{
    double a[3][3], inv[3][3], det, v = 0.0;
    size_t i, j;
    for (i = 0; i < dim; ++i) {
        for (j = 0; j < dim; ++j) {
            a[i][j] = (double)p[(first + i) * ld + first + j];
        }
    }
    if (dim == 1) {
        inv[0][0] = 1.0 / a[0][0];
    } else if (dim == 2) {
        det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        inv[0][0] = a[1][1] / det;
        inv[1][1] = a[0][0] / det;
        inv[0][1] = -a[0][1] / det;
        inv[1][0] = -a[1][0] / det;
    } else {
        det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
              a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
              a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
        inv[0][0] = (a[1][1] * a[2][2] - a[1][2] * a[2][1]) / det;
        inv[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) / det;
        inv[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) / det;
        inv[1][0] = (a[1][2] * a[2][0] - a[1][0] * a[2][2]) / det;
        inv[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) / det;
        inv[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) / det;
        inv[2][0] = (a[1][0] * a[2][1] - a[1][1] * a[2][0]) / det;
        inv[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) / det;
        inv[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) / det;
    }
    for (i = 0; i < dim; ++i) {
        for (j = 0; j < dim; ++j) {
            v += e[first + i] * inv[i][j] * e[first + j];
        }
    }
    return v;
}

/* The groups' first state and dimension (position, velocity, attitude,
 * clock, altimeter: A e_po, e_hsf; B e_bh; C e_seff; D e_po, e_hsf, c_sp;
 * D's accelerometer ab_x, ab_y); their number. */
static size_t group_span(int d, size_t g, size_t *first, size_t *dim)
{
    static const size_t f[CAMP_MAX_GROUPS] = {0, 3, 6, 9, 15, 18};
    static const size_t n[CAMP_MAX_GROUPS] = {3, 3, 3, 2, 2, 2};
    const size_t n_alt = d == MIS_DESIGN_D ? 3u : (d == MIS_DESIGN_A ? 2u : 1u);
    *first = f[g];
    *dim = (g == 4) ? n_alt : n[g];
    return d == MIS_DESIGN_D ? 6u : 5u;
}

static int own_cycle(void *ctx, const mis_cycle_rec *r, char *e, size_t elen)
{
    own_sums *o = ctx;
    const mis_design_rec *dr = &r->d[MIS_DESIGN_A];
    igi_real p[IGI_FILTER_MAX_STATES * IGI_FILTER_MAX_STATES];
    double ev[IGI_FILTER_MAX_STATES];
    size_t i, g, c = o->k;
    int d;
    (void)e;
    (void)elen;
    if (!r->after || c >= MAXK) {
        return MIS_OK;
    }
    for (i = 0; i < dr->n; ++i) {
        double x = (double)dr->est->x[i] - dr->tv[i];
        double s = (double)dr->est->sigma[i];
        o->err[c][i] = x;
        o->err2[c][i] = x * x;
        o->var[c][i] = s * s;
        o->nees1[c][i] = x * x / (s * s);
    }
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        const mis_design_rec *q = &r->d[d];
        for (i = 0; i < q->n; ++i) {
            ev[i] = (double)q->est->x[i] - q->tv[i];
        }
        if (igi_filter_get_covariance(q->filter, p, q->n) != IGI_OK) {
            return MIS_ERR_RUN;
        }
        for (g = 0; g < CAMP_MAX_GROUPS; ++g) {
            size_t first, dim;
            if (g < group_span(d, g, &first, &dim)) {
                o->nees_grp[d][c][g] = explicit_nees(p, q->n, ev, first, dim);
            }
        }
    }
    for (i = 0; i < dr->n_mres; ++i) {
        const igi_meas_result *q = &dr->mres[i].res;
        double nis = (double)q->residual * (double)q->residual / (double)q->innov_var;
        if (!q->accepted) {
            continue;
        }
        if (dr->mres[i].type == MEAS_PR) {
            o->nis_pr[c] += nis;
            o->n_pr[c] += 1.0;
        } else {
            o->nis_prr[c] += nis;
            o->n_prr[c] += 1.0;
        }
    }
    {
        const igi_meas_result *q = r->d[MIS_DESIGN_D].baro;
        if (q != NULL && q->accepted) {
            o->nis_baro[c] += (double)q->residual * (double)q->residual / (double)q->innov_var;
            o->n_baro[c] += 1.0;
        }
    }
    o->t[c] = r->s->t_s;
    o->none_dh[c] = r->x[TS_DH];
    o->k = c + 1;
    return MIS_OK;
}

static void test_one_seed_block_sums_are_the_runs_own_values(void)
{
    const mis_consumer c = {.ctx = &own, .cycle = own_cycle};
    const camp_design_layout *dl;
    const double *s;
    size_t k, i, n, g;
    int d;
    memset(&own, 0, sizeof own);
    run_block(&b1, 3, 1, &c);
    EQ_SIZE(1, b1.n_ok);
    EQ_SIZE(12, b1.k);   /* 60 s / 5 s */
    EQ_SIZE(own.k, b1.k);
    dl = &b1.lay.d[MIS_DESIGN_A];
    n = dl->n;
    EQ_SIZE(17, n);
    s = b1.sum;
    for (k = 0; k < b1.k; ++k) {
        TEST_ASSERT_EQUAL_DOUBLE(own.t[k], s[b1.lay.t + k]);
        TEST_ASSERT_EQUAL_DOUBLE(5.0 * (double)(k + 1), s[b1.lay.t + k]);
        /* jamming 40-50 s: the after rows at 40 and 45 s have no measurement */
        TEST_ASSERT_EQUAL_DOUBLE((k == 7 || k == 8) ? 1.0 : 0.0, s[b1.lay.jammed + k]);
        TEST_ASSERT_EQUAL_DOUBLE(own.none_dh[k], s[b1.lay.none_err + k * CAMP_N_NONE + 2]);
        TEST_ASSERT_EQUAL_DOUBLE(own.none_dh[k] * own.none_dh[k],
                                 s[b1.lay.none_err2 + k * CAMP_N_NONE + 2]);
        for (i = 0; i < n; ++i) {
            TEST_ASSERT_EQUAL_MEMORY(&own.err[k][i], &s[dl->err + k * n + i], sizeof(double));
            TEST_ASSERT_EQUAL_MEMORY(&own.err2[k][i], &s[dl->err2 + k * n + i], sizeof(double));
            TEST_ASSERT_EQUAL_MEMORY(&own.var[k][i], &s[dl->var + k * n + i], sizeof(double));
            TEST_ASSERT_EQUAL_MEMORY(&own.nees1[k][i], &s[dl->nees1 + k * n + i],
                                     sizeof(double));
        }
        for (d = 0; d < MIS_N_DESIGNS; ++d) {   /* every group of every design */
            const camp_design_layout *gl = &b1.lay.d[d];
            size_t first, dim, ng = group_span(d, 0, &first, &dim);
            EQ_SIZE(ng, gl->n_groups);
            for (g = 0; g < ng; ++g) {
                double want = own.nees_grp[d][k][g];
                TEST_ASSERT_TRUE(want > 0.0);
                TEST_ASSERT_DOUBLE_WITHIN(1e-9 * want, want, s[gl->nees_group + k * ng + g]);
            }
            /* the baro NIS: D's, every cycle (jamming too); none for A, B, C */
            TEST_ASSERT_EQUAL_DOUBLE(d == MIS_DESIGN_D ? own.nis_baro[k] : 0.0,
                                     s[gl->nis_baro + k]);
            TEST_ASSERT_EQUAL_DOUBLE(d == MIS_DESIGN_D ? 1.0 : 0.0, s[gl->n_baro + k]);
        }
        TEST_ASSERT_TRUE(own.nis_baro[k] > 0.0);
        TEST_ASSERT_EQUAL_DOUBLE(own.nis_pr[k], s[dl->nis_pr + k]);
        TEST_ASSERT_EQUAL_DOUBLE(own.n_pr[k], s[dl->n_pr + k]);
        TEST_ASSERT_EQUAL_DOUBLE(own.nis_prr[k], s[dl->nis_prr + k]);
        TEST_ASSERT_EQUAL_DOUBLE(own.n_prr[k], s[dl->n_prr + k]);
        /* four of each per cycle with GPS (no gate), none in jamming */
        TEST_ASSERT_EQUAL_DOUBLE((k == 7 || k == 8) ? 0.0 : 4.0, s[dl->n_pr + k]);
    }
    TEST_ASSERT_EQUAL_DOUBLE(3.0, b1.rows[0]);
}

/* ------------------------------------------------------------------ */
/* Blocks add up                                                       */

static void test_three_seed_block_is_the_sum_of_three_one_seed_blocks_bit_for_bit(void)
{
    size_t i;
    run_block(&b1, 11, 1, NULL);
    run_block(&b2, 12, 1, NULL);
    run_block(&b3, 13, 1, NULL);
    run_block(&b123, 11, 3, NULL);
    EQ_SIZE(3, b123.n_ok);
    for (i = b1.lay.sums; i < b1.lay.total; ++i) {
        double v = (b1.sum[i] + b2.sum[i]) + b3.sum[i];
        TEST_ASSERT_EQUAL_MEMORY(&v, &b123.sum[i], sizeof v);
    }
    TEST_ASSERT_EQUAL_MEMORY(b1.sum, b123.sum, b1.lay.sums * sizeof(double));
    TEST_ASSERT_EQUAL_MEMORY(b1.rows, b123.rows, b1.n_fields * sizeof(double));
    TEST_ASSERT_EQUAL_MEMORY(b2.rows, b123.rows + b1.n_fields, b1.n_fields * sizeof(double));
    TEST_ASSERT_EQUAL_MEMORY(b3.rows, b123.rows + 2 * b1.n_fields, b1.n_fields * sizeof(double));
}

/* A consumer that fails the run of seed fail_seed at t >= 30 s. */
typedef struct failer {
    uint64_t seed, fail_seed;
} failer;

static int fail_begin(void *ctx, const mis_run_info *info, char *e, size_t elen)
{
    failer *f = ctx;
    (void)e;
    (void)elen;
    f->seed = info->seed;
    return MIS_OK;
}

static int fail_cycle(void *ctx, const mis_cycle_rec *r, char *e, size_t elen)
{
    const failer *f = ctx;
    if (f->seed == f->fail_seed && r->s->t_s >= 30.0) {
        (void)snprintf(e, elen, "test consumer: failed at t = %g s", r->s->t_s);
        return MIS_ERR_RUN;
    }
    return MIS_OK;
}

static void test_run_failing_mid_flight_is_recorded_and_adds_nothing(void)
{
    failer f = {0, 22};
    const mis_consumer c = {.ctx = &f, .begin = fail_begin, .cycle = fail_cycle};
    size_t i;
    run_block(&b1, 21, 1, NULL);
    run_block(&b3, 23, 1, NULL);
    run_block(&b123, 21, 3, &c);
    EQ_SIZE(3, b123.n_runs);
    EQ_SIZE(2, b123.n_ok);
    TEST_ASSERT_EQUAL_INT(1, b123.runs[0].ok);
    TEST_ASSERT_EQUAL_INT(0, b123.runs[1].ok);
    EQ_SIZE(22, b123.runs[1].seed);
    TEST_ASSERT_EQUAL_STRING("test consumer: failed at t = 30 s", b123.runs[1].error);
    TEST_ASSERT_NULL(b123.runs[2].error);
    for (i = 0; i < b123.n_fields; ++i) {
        TEST_ASSERT_TRUE(isnan(b123.rows[b123.n_fields + i]));
    }
    for (i = b1.lay.sums; i < b1.lay.total; ++i) {
        double v = b1.sum[i] + b3.sum[i];
        TEST_ASSERT_EQUAL_MEMORY(&v, &b123.sum[i], sizeof v);
    }
}

static void test_scenario_that_cannot_be_flown_records_every_run_failed(void)
{
    size_t i;
    /* four satellites are never above a 70-deg mask here */
    sc.elev_mask_rad = 70.0 * SIM_DEG;
    run_block(&b1, 1, 3, NULL);
    EQ_SIZE(3, b1.n_runs);
    EQ_SIZE(0, b1.n_ok);
    EQ_SIZE(0, b1.k);
    for (i = 0; i < 3; ++i) {
        TEST_ASSERT_EQUAL_INT(0, b1.runs[i].ok);
        TEST_ASSERT_NOT_NULL(strstr(b1.runs[i].error, "start.gps_epoch_s"));
    }
    /* a path that cannot be made: the same, with the scenario's message */
    TEST_ASSERT_EQUAL_INT(SCN_OK, scenario_load(SHORT, &sc, err, sizeof err));
    sc.duration_s = 0.05;
    run_block(&b2, 5, 2, NULL);
    EQ_SIZE(0, b2.n_ok);
    EQ_SIZE(6, b2.runs[1].seed);
    TEST_ASSERT_NOT_NULL(strstr(b2.runs[1].error, "duration_s"));
}

/* ------------------------------------------------------------------ */
/* The block file                                                      */

static void test_block_file_is_magic_header_line_and_the_arrays_that_follow(void)
{
    const char *path = CAMP_WORK_DIR "/test_campaign_block.blk";
    const char *const sets[] = {"a\"b=\\c"};
    camp_run_cfg c = cfg_of(1, 2);
    camp_block_meta meta;
    FILE *fp;
    char line[64];
    long header_end, size;
    size_t total = 0, d_states = 17 + 16 + 16 + 20;
    int ch;
    run_block(&b1, 1, 2, NULL);
    camp_run_meta(&c, &meta);
    meta.sets = sets;
    meta.n_sets = 1;
    TEST_ASSERT_EQUAL_INT(1, camp_block_host_ok());
    TEST_ASSERT_EQUAL_INT_MESSAGE(MIS_OK, camp_block_write_path(path, &b1, &meta, err, sizeof err),
                                  err);
    fp = fopen(path, "rb");
    TEST_ASSERT_NOT_NULL(fp);
    TEST_ASSERT_NOT_NULL(fgets(line, sizeof line, fp));
    TEST_ASSERT_EQUAL_STRING(CAMP_BLOCK_MAGIC, line);
    TEST_ASSERT_NOT_NULL(fgets(line, 32, fp));
    TEST_ASSERT_EQUAL_STRING("{\"format\":\"igi-campaign-block\",", line);
    while ((ch = fgetc(fp)) != '\n' && ch != EOF) {
    }
    header_end = ftell(fp);
    TEST_ASSERT_EQUAL_INT(0, fseek(fp, 0, SEEK_END));
    size = ftell(fp);
    TEST_ASSERT_EQUAL_INT(0, fclose(fp));
    /* 4 cycle arrays, per design 4 [K][n] + [K][groups: 5, D 6] + 6 [K], none
     * 2 [K][6], runs */
    total = b1.k * (4 + 4 * d_states + 3 * (5 + 6) + (6 + 6) + 2 * 6) + 2 * b1.n_fields;
    EQ_SIZE(total * sizeof(double), size - header_end);
    TEST_ASSERT_EQUAL_INT(0, remove(path));
}

/* The buffer size a message is cut to (a variable: the cut is the test). */
static volatile size_t msg_cut = 7;

/* camp_block_json_str's output for s, in out (NUL-terminated). */
static void json_of(const char *s, char *out, size_t len)
{
    FILE *fp = tmpfile();
    size_t n;
    TEST_ASSERT_NOT_NULL(fp);
    camp_block_json_str(fp, s);
    TEST_ASSERT_EQUAL_INT(0, ferror(fp));
    rewind(fp);
    n = fread(out, 1, len - 1, fp);
    out[n] = '\0';
    TEST_ASSERT_EQUAL_INT(0, fclose(fp));
}

static void test_header_strings_are_valid_json_for_any_bytes(void)
{
    char msg[16], out[128];
    /* a message cut by snprintf inside its second e-acute (0xc3 0xa9) */
    (void)snprintf(msg, msg_cut, "ab %s", "\xc3\xa9\xc3\xa9\xc3\xa9");
    EQ_SIZE(6, strlen(msg));
    json_of(msg, out, sizeof out);
    TEST_ASSERT_EQUAL_STRING("\"ab \xc3\xa9\\ufffd\"", out);
    /* valid sequences of 2, 3 and 4 bytes pass through */
    json_of("\xc3\xa9 \xe2\x80\x94 \xf0\x9f\x9b\xa9", out, sizeof out);
    TEST_ASSERT_EQUAL_STRING("\"\xc3\xa9 \xe2\x80\x94 \xf0\x9f\x9b\xa9\"", out);
    /* a three-byte sequence cut after two bytes, then ASCII */
    json_of("x\xe2\x80y", out, sizeof out);
    TEST_ASSERT_EQUAL_STRING("\"x\\ufffd\\ufffdy\"", out);
    /* stray continuation, bytes never in UTF-8, overlong '/', a surrogate,
     * above U+10FFFF: one \ufffd per byte */
    json_of("\x80|\xfe\xff|\xc0\xaf|\xed\xa0\x80|\xf4\x90\x80\x80", out, sizeof out);
    TEST_ASSERT_EQUAL_STRING("\"\\ufffd|\\ufffd\\ufffd|\\ufffd\\ufffd|\\ufffd\\ufffd\\ufffd|"
                             "\\ufffd\\ufffd\\ufffd\\ufffd\"",
                             out);
    /* quotes, backslash and control characters escaped; NULL is "" */
    json_of("q\"b\\n\n\t\r\x01\x1f\x7f", out, sizeof out);
    TEST_ASSERT_EQUAL_STRING("\"q\\\"b\\\\n\\n\\t\\r\\u0001\\u001f\\u007f\"", out);
    json_of(NULL, out, sizeof out);
    TEST_ASSERT_EQUAL_STRING("\"\"", out);
}

static void test_block_path_that_cannot_be_written_is_an_io_error_leaving_nothing(void)
{
    const char *path = CAMP_WORK_DIR "/no/such/dir/x.blk";
    camp_run_cfg c = cfg_of(1, 1);
    camp_block_meta meta;
    run_block(&b1, 1, 1, NULL);
    camp_run_meta(&c, &meta);
    TEST_ASSERT_EQUAL_INT(CAMP_ERR_IO, camp_block_write_path(path, &b1, &meta, err, sizeof err));
    TEST_ASSERT_NOT_NULL(strstr(err, "--out"));
    TEST_ASSERT_EQUAL_INT(CAMP_ERR_ARG, camp_block_write_path("", &b1, &meta, err, sizeof err));
    meta.seed_count = 2; /* the block has one run */
    TEST_ASSERT_EQUAL_INT(CAMP_ERR_ARG, camp_block_write(stdout, &b1, &meta, err, sizeof err));
}

/* ------------------------------------------------------------------ */
/* Refused arguments                                                   */

static void test_refused_arguments(void)
{
    const int none[MIS_N_DESIGNS] = {0, 0, 0}, a_only[MIS_N_DESIGNS] = {1, 0, 0};
    camp_run_cfg c = cfg_of(1, 0);
    mis_consumer cons;
    mis_cycle_rec r;
    sim_traj_sample s;
    double x[TS_COUNT];
    igi_filter_estimate e;
    TEST_ASSERT_EQUAL_INT(CAMP_ERR_ARG, camp_block_init(&b1, none, 10, 1));
    TEST_ASSERT_EQUAL_INT(CAMP_ERR_ARG, camp_block_init(&b1, a_only, 10, 0));
    TEST_ASSERT_EQUAL_INT(CAMP_ERR_ARG, camp_block_init(NULL, a_only, 10, 1));
    TEST_ASSERT_EQUAL_INT(CAMP_ERR_ARG, camp_run_block(&b1, &c, err, sizeof err));
    TEST_ASSERT_EQUAL_INT(CAMP_ERR_ARG, camp_run_block(NULL, &c, err, sizeof err));
    EQ_SIZE(0, camp_cycles_max(NULL, 5.0));
    /* a block of one run takes one */
    TEST_ASSERT_EQUAL_INT(MIS_OK, camp_block_init(&b1, a_only, 10, 1));
    TEST_ASSERT_EQUAL_STRING("seed", camp_block_field_name(&b1, 0));
    TEST_ASSERT_EQUAL_STRING("A.jam_peak_abs_dh_ft", camp_block_field_name(&b1, 1));
    TEST_ASSERT_EQUAL_STRING("onset.e_hsf", camp_block_field_name(&b1, b1.n_fields - 1));
    EQ_SIZE(1 + 11 + 5, b1.n_fields);
    TEST_ASSERT_NULL(camp_block_field_name(&b1, b1.n_fields));
    TEST_ASSERT_EQUAL_INT(MIS_OK, camp_block_end_run(&b1, 1, 0, NULL));
    TEST_ASSERT_EQUAL_STRING("failed", b1.runs[0].error);
    TEST_ASSERT_EQUAL_INT(CAMP_ERR_ARG, camp_block_end_run(&b1, 2, 1, NULL));
    /* a cycle record without its filter fails the run, named */
    camp_block_consumer(&b1, &cons);
    memset(&r, 0, sizeof r);
    memset(&s, 0, sizeof s);
    memset(x, 0, sizeof x);
    memset(&e, 0, sizeof e);
    s.t_s = 5.0;
    r.after = 1;
    r.s = &s;
    r.x = x;
    r.d[MIS_DESIGN_A].est = &e;
    r.d[MIS_DESIGN_A].n = 17;
    TEST_ASSERT_EQUAL_INT(MIS_ERR_RUN, cons.cycle(cons.ctx, &r, err, sizeof err));
    TEST_ASSERT_EQUAL_STRING("filter A: cycle record without its filter at t = 5 s", err);
    /* a filter that refuses its covariance (never initialized) */
    memset(&unstarted, 0, sizeof unstarted);
    r.d[MIS_DESIGN_A].filter = &unstarted;
    TEST_ASSERT_EQUAL_INT(MIS_ERR_RUN, cons.cycle(cons.ctx, &r, err, sizeof err));
    TEST_ASSERT_NOT_NULL(strstr(err, "filter A: igi_filter_get_covariance at t = 5 s: "));
}

static void test_run_of_other_designs_or_another_cycle_count_is_refused(void)
{
    const int a_only[MIS_N_DESIGNS] = {1, 0, 0};
    mis_run_info info;
    mis_consumer cons;
    TEST_ASSERT_EQUAL_INT(MIS_OK, camp_block_init(&b1, a_only, 10, 3));
    camp_block_consumer(&b1, &cons);
    memset(&info, 0, sizeof info);
    info.sc = &sc;
    info.design_on[MIS_DESIGN_B] = 1;
    TEST_ASSERT_EQUAL_INT(MIS_ERR_RUN, cons.begin(cons.ctx, &info, err, sizeof err));
    TEST_ASSERT_EQUAL_STRING("campaign block: the run's designs are not the block's", err);
    /* the first ok run sets K; a later one with another K is recorded failed */
    b1.run_k = 3;
    TEST_ASSERT_EQUAL_INT(MIS_OK, camp_block_end_run(&b1, 1, 1, NULL));
    b1.run_k = 4;
    TEST_ASSERT_EQUAL_INT(MIS_OK, camp_block_end_run(&b1, 2, 1, NULL));
    EQ_SIZE(3, b1.k);
    EQ_SIZE(1, b1.n_ok);
    TEST_ASSERT_EQUAL_INT(0, b1.runs[1].ok);
    TEST_ASSERT_EQUAL_STRING("the run flew 4 filter cycles, the block's first ok run 3",
                             b1.runs[1].error);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_run_on_a_path_made_once_is_the_run_that_makes_its_own);
    RUN_TEST(test_path_of_another_scenario_is_a_usage_error);
    RUN_TEST(test_path_too_short_to_fly_is_the_scenarios_error);
    RUN_TEST(test_one_seed_block_sums_are_the_runs_own_values);
    RUN_TEST(test_three_seed_block_is_the_sum_of_three_one_seed_blocks_bit_for_bit);
    RUN_TEST(test_run_failing_mid_flight_is_recorded_and_adds_nothing);
    RUN_TEST(test_scenario_that_cannot_be_flown_records_every_run_failed);
    RUN_TEST(test_block_file_is_magic_header_line_and_the_arrays_that_follow);
    RUN_TEST(test_header_strings_are_valid_json_for_any_bytes);
    RUN_TEST(test_block_path_that_cannot_be_written_is_an_io_error_leaving_nothing);
    RUN_TEST(test_refused_arguments);
    RUN_TEST(test_run_of_other_designs_or_another_cycle_count_is_refused);
    return UNITY_END();
}
