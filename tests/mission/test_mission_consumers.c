/*
 * test_mission_consumers.c -- the consumers of the mission's records
 * (host_sim/mission_record.h).
 *
 * The statistics consumer is fed synthetic records (exact values chosen so
 * that every figure is known in closed form): the Table 4-1 times, the
 * pre-jamming start and the altitude-minimum start come from the windows it
 * is given, not from the report's constants.  The stream consumer's text is
 * compared line for line.  mission_run is flown on a 30-s cut of the
 * report's scenario with consumers of the test's own: they see begin, every
 * sample, two records per cycle and end, in order; one that fails fails the
 * run with nothing written; the scenario's windows reach summary.json.
 */
#define _POSIX_C_SOURCE 200809L

#include "unity.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mission.h"
#include "mission_record.h"
#include "mission_stats.h"
#include "scenario.h"
#include "stream_out.h"

#define MISSION IGI_SOURCE_DIR "/tools/scenarios/f4_mission.yaml"
#define SHORT_S 30.0

static sim_scenario sc;
static char err[1024];

void setUp(void)
{
    err[0] = '\0';
}

void tearDown(void)
{
}

/* ------------------------------------------------------------------ */
/* Statistics over the windows                                         */

typedef struct fake_run {
    sim_traj_sample traj[1];
    double x[TS_COUNT];
    double x0[TS_COUNT];
    igi_nav_state nav0;
    igi_filter_estimate est;
    mis_run_info info;
} fake_run;

static fake_run fr;

static void fake_begin(mis_consumer *c, double jam_start_s, double jam_end_s)
{
    memset(&fr, 0, sizeof fr);
    fr.traj[0].alt_ft = 10000.0;
    fr.info.sc = &sc;
    fr.info.design_on[MIS_DESIGN_A] = 1;
    fr.info.n_states[MIS_DESIGN_A] = IGI_ST_A_EHSF + 1;
    fr.info.traj = fr.traj;
    fr.info.n_samples = 1;
    fr.info.x0 = fr.x0;
    fr.info.nav0 = &fr.nav0;
    fr.info.jam_start_s = jam_start_s;
    fr.info.jam_end_s = jam_end_s;
    TEST_ASSERT_EQUAL_INT(MIS_OK, c->begin(c->ctx, &fr.info, err, sizeof err));
}

/* A design-A cycle record at t: true e_po = t ft, estimate t / 2 ft, every
 * other state zero. */
static void fake_cycle(mis_consumer *c, double t_s, int after)
{
    mis_cycle_rec r;
    sim_traj_sample s;
    memset(&r, 0, sizeof r);
    memset(&s, 0, sizeof s);
    s.t_s = t_s;
    s.alt_ft = 10000.0;
    fr.est.x[IGI_ST_A_EPO] = (igi_real)(0.5 * t_s);
    r.after = after;
    r.s = &s;
    r.x = fr.x;
    r.d[MIS_DESIGN_A].est = &fr.est;
    r.d[MIS_DESIGN_A].n = IGI_ST_A_EHSF + 1;
    r.d[MIS_DESIGN_A].tv[IGI_ST_A_EPO] = t_s;
    TEST_ASSERT_EQUAL_INT(MIS_OK, c->cycle(c->ctx, &r, err, sizeof err));
}

static void windows(sim_stats_windows *w, double pre_jam_start_s, double alt_min_after_s)
{
    memset(w, 0, sizeof *w);
    w->pre_jam_start_s = pre_jam_start_s;
    w->alt_min_after_s = alt_min_after_s;
    w->n_report_times = 2;
    w->report_times_s[0] = 10.0;
    w->report_times_s[1] = 22.0;
}

static void test_report_times_take_the_first_after_row_at_or_past_each_window_time(void)
{
    static mis_stats st;
    sim_stats_windows w;
    mis_consumer c;
    double t;
    windows(&w, 0.0, 0.0);
    mis_stats_consumer(&st, &w, &c);
    fake_begin(&c, (double)NAN, (double)NAN);
    for (t = 5.0; t <= 30.0; t += 5.0) {
        fake_cycle(&c, t, 0);
        fake_cycle(&c, t, 1);
    }
    /* 10 s: the row at 10 s; 22 s: the next cycle, 25 s (e_po true = t) */
    TEST_ASSERT_EQUAL_INT(1, st.d[MIS_DESIGN_A].t41_have[0]);
    TEST_ASSERT_EQUAL_DOUBLE(10.0, st.d[MIS_DESIGN_A].t41_true[0]);
    TEST_ASSERT_EQUAL_DOUBLE(5.0, st.d[MIS_DESIGN_A].t41_est[0]);
    TEST_ASSERT_EQUAL_INT(1, st.d[MIS_DESIGN_A].t41_have[1]);
    TEST_ASSERT_EQUAL_DOUBLE(25.0, st.d[MIS_DESIGN_A].t41_true[1]);
    TEST_ASSERT_EQUAL_DOUBLE(12.5, st.d[MIS_DESIGN_A].t41_est[1]);
    TEST_ASSERT_EQUAL_INT(0, st.d[MIS_DESIGN_A].t41_have[2]); /* beyond the two given */
}

static void test_report_time_after_the_last_cycle_stays_unset(void)
{
    static mis_stats st;
    sim_stats_windows w;
    mis_consumer c;
    windows(&w, 0.0, 0.0);
    w.report_times_s[1] = 1000.0;
    mis_stats_consumer(&st, &w, &c);
    fake_begin(&c, (double)NAN, (double)NAN);
    fake_cycle(&c, 10.0, 0);
    fake_cycle(&c, 10.0, 1);
    TEST_ASSERT_EQUAL_INT(1, st.d[MIS_DESIGN_A].t41_have[0]);
    TEST_ASSERT_EQUAL_INT(0, st.d[MIS_DESIGN_A].t41_have[1]);
}

/* Pre-jamming: after-update rows from pre_jam_start_s to before the jamming
 * start; jamming: its start to its end, the before-update row at the end
 * included and the after-update row there not. */
static void test_prejam_and_jam_windows_follow_the_windows_and_the_jamming_interval(void)
{
    static mis_stats st;
    sim_stats_windows w;
    mis_consumer c;
    double t;
    windows(&w, 15.0, 0.0);
    mis_stats_consumer(&st, &w, &c);
    fake_begin(&c, 30.0, 40.0);
    for (t = 5.0; t <= 50.0; t += 5.0) {
        fake_cycle(&c, t, 0);
        fake_cycle(&c, t, 1);
    }
    TEST_ASSERT_EQUAL_UINT(3, st.d[MIS_DESIGN_A].pre_n);   /* 15, 20, 25 s */
    /* 30, 35 s both rows, 40 s before only */
    TEST_ASSERT_EQUAL_UINT(5, st.d[MIS_DESIGN_A].jam_n);
    /* held at the jamming start: the estimate of the first row in it */
    TEST_ASSERT_EQUAL_DOUBLE(15.0, st.d[MIS_DESIGN_A].held_alt0);
}

static void test_altitude_minimum_is_searched_from_the_window_start(void)
{
    static mis_stats st;
    static const double alt_ft[5] = {9000.0, 5000.0, 8000.0, 7000.0, 7500.0};
    sim_stats_windows w;
    mis_consumer c;
    mis_sample_rec r;
    sim_traj_sample s;
    int ids[MIS_N_SATS] = {1, 2, 3, 4};
    size_t k;
    windows(&w, 0.0, 20.0);
    mis_stats_consumer(&st, &w, &c);
    fake_begin(&c, (double)NAN, (double)NAN);
    memset(&r, 0, sizeof r);
    memset(&s, 0, sizeof s);
    r.s = &s;
    r.x = fr.x;
    r.sat_ids = ids;
    for (k = 0; k < 5; ++k) {
        s.t_s = 10.0 * (double)k;      /* 0, 10, 20, 30, 40 s */
        s.alt_ft = alt_ft[k];
        r.k = k;
        r.reselected = (k == 0);
        TEST_ASSERT_EQUAL_INT(MIS_OK, c.sample(c.ctx, &r, err, sizeof err));
    }
    TEST_ASSERT_EQUAL_DOUBLE(7000.0, st.alt_min_after);  /* not 5000 ft at 10 s */
    TEST_ASSERT_EQUAL_DOUBLE(9000.0, st.alt_max);
    TEST_ASSERT_EQUAL_UINT(1, st.n_sel);
    TEST_ASSERT_EQUAL_INT(4, st.sel[0].ids[3]);
}

/* ------------------------------------------------------------------ */
/* The filter input stream                                             */

static void test_stream_consumer_writes_header_init_ins_tu_and_measurements(void)
{
    static const char *const expect =
        "# filter input stream written by igi-sim (docs/filter_inputs.md)\n"
        "# scenario s.yaml seed 7 linearization legacy\n"
        "stream 1\n"
        "design B linearization legacy\n"
        "init 0 0.5 -0.25 1000 1 2 3 0.125\n"
        "ins 0.5 0.5 0.5 -0.25 1000 1 2 3 0.5 0.25 -32 0.125\n"
        "tu 0.5\n"
        "pr 0.5 9 1 2 3 -4.5\n"
        "prr 0.5 16 1 2 3 0.5 -0.5 0.25 0.75\n";
    char text[1024];
    stream_out so;
    mis_consumer c;
    mis_run_info info;
    mis_sample_rec sr;
    mis_cycle_rec cr;
    igi_nav_state nav0;
    igi_ins_sample in;
    sim_traj_sample s;
    sim_meas meas[2];
    size_t n;
    FILE *fp = tmpfile();
    TEST_ASSERT_NOT_NULL(fp);
    memset(&sc, 0, sizeof sc);
    (void)snprintf(sc.path, sizeof sc.path, "%s", "s.yaml");
    memset(&info, 0, sizeof info);
    info.sc = &sc;
    info.seed = 7;
    info.lin = IGI_LIN_LEGACY;
    info.design_on[MIS_DESIGN_B] = 1;
    memset(&nav0, 0, sizeof nav0);
    nav0.lat_rad = (igi_real)0.5;
    nav0.lon_rad = (igi_real)-0.25;
    nav0.alt_ft = (igi_real)1000.0;
    nav0.v_enu_fps[0] = (igi_real)1.0;
    nav0.v_enu_fps[1] = (igi_real)2.0;
    nav0.v_enu_fps[2] = (igi_real)3.0;
    nav0.wander_rad = (igi_real)0.125;
    info.nav0 = &nav0;
    memset(&in, 0, sizeof in);
    in.t_us = 500000;
    in.dt_s = (igi_real)0.5;
    in.lat_rad = (igi_real)0.5;
    in.lon_rad = (igi_real)-0.25;
    in.alt_ft = (igi_real)1000.0;
    in.v_enu_fps[0] = (igi_real)1.0;
    in.v_enu_fps[1] = (igi_real)2.0;
    in.v_enu_fps[2] = (igi_real)3.0;
    in.dv_enu_fps[0] = (igi_real)0.5;
    in.dv_enu_fps[1] = (igi_real)0.25;
    in.dv_enu_fps[2] = (igi_real)-32.0;
    in.wander_rad = (igi_real)0.125;
    memset(&s, 0, sizeof s);
    s.t_s = 0.5;
    memset(meas, 0, sizeof meas);
    meas[0].type = MEAS_PR;
    meas[0].sat_id = 9;
    meas[0].sat_pos_ft[0] = 1.0;
    meas[0].sat_pos_ft[1] = 2.0;
    meas[0].sat_pos_ft[2] = 3.0;
    meas[0].value = -4.5;
    meas[1] = meas[0];
    meas[1].type = MEAS_RR;
    meas[1].sat_id = 16;
    meas[1].sat_vel_fps[0] = 0.5;
    meas[1].sat_vel_fps[1] = -0.5;
    meas[1].sat_vel_fps[2] = 0.25;
    meas[1].value = 0.75;

    stream_out_consumer(&so, fp, &c);
    TEST_ASSERT_EQUAL_INT(MIS_OK, c.begin(c.ctx, &info, err, sizeof err));
    memset(&sr, 0, sizeof sr);
    sr.s = &s;
    TEST_ASSERT_EQUAL_INT(MIS_OK, c.sample(c.ctx, &sr, err, sizeof err)); /* k = 0: nothing */
    sr.k = 1;
    sr.ins = &in;
    TEST_ASSERT_EQUAL_INT(MIS_OK, c.sample(c.ctx, &sr, err, sizeof err));
    memset(&cr, 0, sizeof cr);
    cr.s = &s;
    TEST_ASSERT_EQUAL_INT(MIS_OK, c.cycle(c.ctx, &cr, err, sizeof err));
    cr.after = 1;
    cr.meas = meas;
    cr.n_meas = 2;
    TEST_ASSERT_EQUAL_INT(MIS_OK, c.cycle(c.ctx, &cr, err, sizeof err));
    TEST_ASSERT_TRUE(c.end == NULL); /* a function pointer: no cast to void * */

    rewind(fp);
    n = fread(text, 1, sizeof text - 1, fp);
    text[n] = '\0';
    (void)fclose(fp);
    TEST_ASSERT_EQUAL_STRING(expect, text);
}

/* A diverged value or a scenario path with a newline would make a stream
 * no reader reads: the consumer fails the run with a message instead. */
static void test_stream_consumer_fails_on_a_value_no_reader_accepts(void)
{
    stream_out so;
    mis_consumer c;
    mis_run_info info;
    mis_cycle_rec cr;
    igi_nav_state nav0;
    sim_traj_sample s;
    sim_meas m;
    FILE *fp = tmpfile();
    TEST_ASSERT_NOT_NULL(fp);
    memset(&sc, 0, sizeof sc);
    (void)snprintf(sc.path, sizeof sc.path, "%s", "a\nstream 1.yaml");
    memset(&info, 0, sizeof info);
    info.sc = &sc;
    info.lin = IGI_LIN_LEGACY;
    memset(&nav0, 0, sizeof nav0);
    info.nav0 = &nav0;
    stream_out_consumer(&so, fp, &c);
    err[0] = '\0';
    TEST_ASSERT_EQUAL_INT(MIS_ERR_RUN, c.begin(c.ctx, &info, err, sizeof err));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, "filter input stream: a value no reader accepts"),
                                 err);
    (void)snprintf(sc.path, sizeof sc.path, "%s", "s.yaml");
    TEST_ASSERT_EQUAL_INT_MESSAGE(MIS_OK, c.begin(c.ctx, &info, err, sizeof err), err);
    memset(&s, 0, sizeof s);
    s.t_s = 0.5;
    memset(&m, 0, sizeof m);
    m.type = MEAS_PR;
    m.sat_id = 9;
    m.value = (double)NAN;
    memset(&cr, 0, sizeof cr);
    cr.s = &s;
    cr.after = 1;
    cr.meas = &m;
    cr.n_meas = 1;
    err[0] = '\0';
    TEST_ASSERT_EQUAL_INT(MIS_ERR_RUN, c.cycle(c.ctx, &cr, err, sizeof err));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, "filter input stream: a value no reader accepts"),
                                 err);
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, "not finite"), err);
    (void)fclose(fp);
}

/* ------------------------------------------------------------------ */
/* Consumers added to mission_run                                      */

typedef struct order_check {
    int n_begin, n_end;
    size_t n_samples, n_before, n_after, n_meas_after;
    size_t next_k;
    double last_sample_t;
    int expect_after;           /* the next cycle record must be "after" */
    int out_of_order;
    int fail_at_sample;         /* > 0: fail at that sample */
    int fail_code;              /* the code it fails with (0: MIS_ERR_RUN with a message) */
} order_check;

static int oc_begin(void *ctx, const mis_run_info *info, char *e, size_t elen)
{
    order_check *oc = ctx;
    (void)info;
    (void)e;
    (void)elen;
    oc->out_of_order |= (oc->n_begin != 0 || oc->n_samples != 0);
    oc->n_begin++;
    return MIS_OK;
}

static int oc_sample(void *ctx, const mis_sample_rec *r, char *e, size_t elen)
{
    order_check *oc = ctx;
    oc->out_of_order |= (oc->n_begin != 1 || r->k != oc->next_k || oc->expect_after ||
                         (r->k == 0) != (r->ins == NULL));
    oc->next_k = r->k + 1;
    oc->last_sample_t = r->s->t_s;
    oc->n_samples++;
    if (oc->fail_at_sample > 0 && (size_t)oc->fail_at_sample == r->k) {
        if (oc->fail_code != 0) {
            return oc->fail_code; /* no message */
        }
        (void)snprintf(e, elen, "test consumer refuses sample %lu", (unsigned long)r->k);
        return MIS_ERR_RUN;
    }
    return MIS_OK;
}

static int oc_cycle(void *ctx, const mis_cycle_rec *r, char *e, size_t elen)
{
    order_check *oc = ctx;
    (void)e;
    (void)elen;
    oc->out_of_order |= (r->after != oc->expect_after || r->s->t_s != oc->last_sample_t ||
                         r->d[MIS_DESIGN_A].est == NULL || r->d[MIS_DESIGN_B].est != NULL);
    oc->expect_after = !r->after;
    if (r->after) {
        oc->n_after++;
        oc->n_meas_after += r->n_meas;
    } else {
        oc->n_before++;
        oc->out_of_order |= (r->n_meas != 0);
    }
    return MIS_OK;
}

static int oc_end(void *ctx, const mis_run_info *info, char *e, size_t elen)
{
    order_check *oc = ctx;
    (void)e;
    (void)elen;
    oc->out_of_order |= (info->n_cycles != oc->n_after || oc->expect_after);
    oc->n_end++;
    return MIS_OK;
}

static void order_consumer(order_check *oc, mis_consumer *c)
{
    memset(oc, 0, sizeof *oc);
    c->ctx = oc;
    c->begin = oc_begin;
    c->sample = oc_sample;
    c->cycle = oc_cycle;
    c->end = oc_end;
}

static void short_mission(mission_opts *o)
{
    int rc = scenario_load(MISSION, &sc, err, sizeof err);
    TEST_ASSERT_EQUAL_INT_MESSAGE(SCN_OK, rc, err);
    sc.duration_s = SHORT_S;
    mission_default_opts(o);
    o->quiet = 1;
    o->run_design[MIS_DESIGN_A] = 1;
}

static void test_added_consumer_sees_begin_every_sample_two_records_per_cycle_and_end(void)
{
    order_check oc;
    mis_consumer c;
    mission_opts o;
    mission_result res;
    short_mission(&o);
    order_consumer(&oc, &c);
    o.consumers = &c;
    o.n_consumers = 1;
    TEST_ASSERT_EQUAL_INT_MESSAGE(MIS_OK, mission_run(&sc, &o, &res, err, sizeof err), err);
    TEST_ASSERT_EQUAL_INT(0, oc.out_of_order);
    TEST_ASSERT_EQUAL_INT(1, oc.n_begin);
    TEST_ASSERT_EQUAL_INT(1, oc.n_end);
    TEST_ASSERT_EQUAL_UINT(res.n_samples, oc.n_samples);
    TEST_ASSERT_EQUAL_UINT(301, oc.n_samples);        /* 30 s at 10 Hz, both ends */
    TEST_ASSERT_EQUAL_UINT(6, oc.n_before);           /* 5, 10, ..., 30 s */
    TEST_ASSERT_EQUAL_UINT(6, oc.n_after);
    TEST_ASSERT_EQUAL_UINT(res.n_cycles, oc.n_after);
    /* no jamming in the first 30 s: 4 pr + 4 prr per cycle */
    TEST_ASSERT_EQUAL_UINT(6 * MEAS_PER_EPOCH, oc.n_meas_after);
}

static int dir_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static void test_failing_consumer_fails_the_run_with_its_message_and_writes_nothing(void)
{
    char dir[512];
    order_check oc;
    mis_consumer c;
    mission_opts o;
    short_mission(&o);
    order_consumer(&oc, &c);
    oc.fail_at_sample = 100;
    o.consumers = &c;
    o.n_consumers = 1;
    (void)snprintf(dir, sizeof dir, "%s/failing", MISSION_WORK_DIR);
    o.out_dir = dir;
    TEST_ASSERT_EQUAL_INT(MIS_ERR_RUN, mission_run(&sc, &o, NULL, err, sizeof err));
    TEST_ASSERT_EQUAL_STRING("test consumer refuses sample 100", err);
    TEST_ASSERT_EQUAL_INT(0, oc.n_end);
    TEST_ASSERT_FALSE(dir_exists(dir));
}

/* Whatever code a consumer fails with (-1 is MIS_ERR_SCENARIO's value, -3
 * MIS_ERR_USAGE's), the run fails with MIS_ERR_RUN (exit status 1), and a
 * message says which callback failed when the consumer left none. */
static void test_consumer_failing_with_any_code_is_a_run_error_with_a_message(void)
{
    static const int codes[] = {-1, -3, 7};
    static const char *const msgs[] = {
        "a consumer's sample callback returned -1 without a message",
        "a consumer's sample callback returned -3 without a message",
        "a consumer's sample callback returned 7 without a message"};
    char dir[512];
    order_check oc;
    mis_consumer c;
    mission_opts o;
    size_t i;
    for (i = 0; i < 3u; ++i) {
        short_mission(&o);
        order_consumer(&oc, &c);
        oc.fail_at_sample = 50;
        oc.fail_code = codes[i];
        o.consumers = &c;
        o.n_consumers = 1;
        (void)snprintf(dir, sizeof dir, "%s/failing_code", MISSION_WORK_DIR);
        o.out_dir = dir;
        TEST_ASSERT_EQUAL_INT(MIS_ERR_RUN, mission_run(&sc, &o, NULL, err, sizeof err));
        TEST_ASSERT_EQUAL_STRING(msgs[i], err);
        TEST_ASSERT_EQUAL_INT(0, oc.n_end);
        TEST_ASSERT_FALSE(dir_exists(dir));
    }
}

static void test_too_many_or_missing_consumers_are_a_usage_error(void)
{
    mis_consumer c[MIS_MAX_EXTRA_CONSUMERS + 1];
    mission_opts o;
    short_mission(&o);
    memset(c, 0, sizeof c);
    o.consumers = c;
    o.n_consumers = MIS_MAX_EXTRA_CONSUMERS + 1;
    TEST_ASSERT_EQUAL_INT(MIS_ERR_USAGE, mission_run(&sc, &o, NULL, err, sizeof err));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, "at most 8"), err);
    o.consumers = NULL;
    o.n_consumers = 1;
    TEST_ASSERT_EQUAL_INT(MIS_ERR_USAGE, mission_run(&sc, &o, NULL, err, sizeof err));
}

/* The scenario's windows (sim_scenario.stats) reach summary.json. */
static void test_summary_table_4_1_lists_the_scenarios_report_times(void)
{
    char dir[512], path[600], text[65536];
    const char *p, *q;
    mission_opts o;
    FILE *fp;
    size_t n;
    short_mission(&o);
    sc.stats.pre_jam_start_s = 5.0;
    sc.stats.alt_min_after_s = 10.0;
    sc.stats.n_report_times = 2;
    sc.stats.report_times_s[0] = 12.0;
    sc.stats.report_times_s[1] = 25.0;
    (void)snprintf(dir, sizeof dir, "%s/windows", MISSION_WORK_DIR);
    o.out_dir = dir;
    TEST_ASSERT_EQUAL_INT_MESSAGE(MIS_OK, mission_run(&sc, &o, NULL, err, sizeof err), err);
    (void)snprintf(path, sizeof path, "%s/summary.json", dir);
    fp = fopen(path, "r");
    TEST_ASSERT_NOT_NULL(fp);
    n = fread(text, 1, sizeof text - 1, fp);
    text[n] = '\0';
    (void)fclose(fp);
    p = strstr(text, "\"table_4_1\": [");
    TEST_ASSERT_NOT_NULL(p);
    q = strchr(p, ']');
    TEST_ASSERT_NOT_NULL(q);
    p = strstr(p, "\"t_s\": 12,");
    TEST_ASSERT_TRUE_MESSAGE(p != NULL && p < q, "12 s");
    p = strstr(p, "\"t_s\": 25,");
    TEST_ASSERT_TRUE_MESSAGE(p != NULL && p < q, "25 s");
    TEST_ASSERT_TRUE_MESSAGE(strstr(p + 1, "\"t_s\": ") == NULL ||
                                 strstr(p + 1, "\"t_s\": ") > q,
                             "exactly two report times");
}

/* ------------------------------------------------------------------ */
/* Design D: the baro measurement and the truth of its states          */

#define BARO_MAX_CYCLES 8

typedef struct baro_check {
    size_t n_after, n_jammed_after, n_baro;
    int bad_presence;              /* a baro result where none belongs, or none where due */
    int bad_states;                /* D not 20 states, or A not 17 */
    double max_abs_z_err;          /* |z - (dhb - dh)| over the after records */
    double max_abs_resid_err;      /* |residual - (z - predicted)| (the filter's z) */
    double max_abs_ab_err;         /* |tv(ab_x, ab_y) - Eq. 2-5| */
    double max_abs_csp_err;        /* |tv(c_sp) - the truth's c_sp (Eq. 2-6)| */
    double z[BARO_MAX_CYCLES];     /* the cycles' z, in order */
} baro_check;

static int bc_cycle(void *ctx, const mis_cycle_rec *r, char *e, size_t elen)
{
    baro_check *bc = ctx;
    const mis_design_rec *a = &r->d[MIS_DESIGN_A], *d = &r->d[MIS_DESIGN_D];
    const double *x = r->x, *f = r->s->fsp_plat_fps2;
    double abx, aby;
    (void)e;
    (void)elen;
    bc->bad_states |= (d->n != 20u || a->n != 17u);
    abx = x[TS_ABX] + x[TS_ASFX] * f[0] - x[TS_XAY] * f[2] + x[TS_XAZ] * f[1];
    aby = x[TS_ABY] + x[TS_ASFY] * f[1] + x[TS_YAX] * f[2] - x[TS_YAZ] * f[0];
    bc->max_abs_ab_err = fmax(bc->max_abs_ab_err, fabs(d->tv[IGI_ST_D_ABX] - abx));
    bc->max_abs_ab_err = fmax(bc->max_abs_ab_err, fabs(d->tv[IGI_ST_D_ABY] - aby));
    bc->max_abs_csp_err = fmax(bc->max_abs_csp_err, fabs(d->tv[IGI_ST_D_CSP] - x[TS_CSP]));
    if (!r->after) {
        bc->bad_presence |= (d->baro != NULL || a->baro != NULL);
        return MIS_OK;
    }
    bc->n_after++;
    bc->n_jammed_after += r->jammed ? 1u : 0u;
    bc->bad_presence |= (d->baro == NULL || a->baro != NULL || !r->has_baro);
    if (d->baro != NULL) {
        bc->n_baro++;
        if (bc->n_after <= BARO_MAX_CYCLES) {
            bc->z[bc->n_after - 1] = r->baro_z_ft;
        }
        bc->max_abs_z_err = fmax(bc->max_abs_z_err, fabs(r->baro_z_ft - (r->baro_ft - x[TS_DH])));
        bc->max_abs_resid_err =
            fmax(bc->max_abs_resid_err, fabs((double)d->baro->residual -
                                             ((double)(igi_real)r->baro_z_ft -
                                              (double)d->baro->predicted)));
    }
    return MIS_OK;
}

/* Fly 30 s of the report's case with A and D and a jamming window over 10..20 s,
 * the baro reading's noise sigma_baro_ft; the checks of bc. */
static void fly_baro(double sigma_baro_ft, baro_check *bc, mission_result *res)
{
    mis_consumer c;
    mission_opts o;
    short_mission(&o);
    o.run_design[MIS_DESIGN_D] = 1;
    sc.n_jam = 1;
    sc.jam[0].start_s = 10.0;
    sc.jam[0].end_s = 20.0;
    sc.sigma_baro_ft = sigma_baro_ft;
    memset(bc, 0, sizeof *bc);
    memset(&c, 0, sizeof c);
    c.ctx = bc;
    c.cycle = bc_cycle;
    o.consumers = &c;
    o.n_consumers = 1;
    TEST_ASSERT_EQUAL_INT_MESSAGE(MIS_OK, mission_run(&sc, &o, res, err, sizeof err), err);
}

static void test_design_d_takes_the_baro_measurement_every_cycle_jammed_too(void)
{
    static baro_check bc;
    mission_result res;
    fly_baro(0.0, &bc, &res);
    TEST_ASSERT_EQUAL_INT(0, bc.bad_states);
    TEST_ASSERT_EQUAL_INT_MESSAGE(0, bc.bad_presence, "D alone, every after record");
    TEST_ASSERT_EQUAL_UINT(6, bc.n_after);
    TEST_ASSERT_EQUAL_UINT(2, bc.n_jammed_after);          /* 10 and 15 s */
    TEST_ASSERT_EQUAL_UINT(6, bc.n_baro);
    /* noiseless: z = (h + dhb) - (h + dh), the rounding of h ~ 2.3e4 ft only */
    TEST_ASSERT_DOUBLE_WITHIN(1e-8, 0.0, bc.max_abs_z_err);
    /* the filter's residual is its z (igi_real) minus its prediction: in float a
     * rounding of the residual (|z| ~ 1e3 ft: 1e-4 ft), exact in double */
    TEST_ASSERT_DOUBLE_WITHIN(1e-3, 0.0, bc.max_abs_resid_err);
    /* D's ab truth is Eq. 2-5's platform x, y accelerometer errors */
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 0.0, bc.max_abs_ab_err);
    /* ... and its c_sp's the truth's static-pressure coefficient */
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 0.0, bc.max_abs_csp_err);
}

static void test_baro_noise_is_its_own_stream_and_scales_with_its_sigma(void)
{
    static baro_check b0, b1, b10;
    mission_result r0, r1, r10;
    size_t k;
    fly_baro(0.0, &b0, &r0);
    fly_baro(1.0, &b1, &r1);
    fly_baro(10.0, &b10, &r10);
    /* A flies on GPS alone: its figures do not move with the baro noise */
    TEST_ASSERT_TRUE(r0.jam_peak_abs_dh_ft[MIS_DESIGN_A] == r10.jam_peak_abs_dh_ft[MIS_DESIGN_A]);
    TEST_ASSERT_TRUE(r0.jam_peak_abs_dvz_fps[MIS_DESIGN_A] ==
                     r10.jam_peak_abs_dvz_fps[MIS_DESIGN_A]);
    /* ... and D's do (its altimeter measurement changed) */
    TEST_ASSERT_TRUE(r0.jam_peak_abs_dh_ft[MIS_DESIGN_D] != r10.jam_peak_abs_dh_ft[MIS_DESIGN_D]);
    /* n = sigma N(0, 1), the same N(0, 1) draws: z(10) - z(0) = 10 (z(1) - z(0)) */
    for (k = 0; k < 6u; ++k) {
        double n1 = b1.z[k] - b0.z[k], n10 = b10.z[k] - b0.z[k];
        TEST_ASSERT_TRUE_MESSAGE(fabs(n1) > 1e-3, "a noise draw of 0");
        TEST_ASSERT_DOUBLE_WITHIN(1e-9 * (1.0 + fabs(b0.z[k])), 10.0 * n1, n10);
    }
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_report_times_take_the_first_after_row_at_or_past_each_window_time);
    RUN_TEST(test_report_time_after_the_last_cycle_stays_unset);
    RUN_TEST(test_prejam_and_jam_windows_follow_the_windows_and_the_jamming_interval);
    RUN_TEST(test_altitude_minimum_is_searched_from_the_window_start);
    RUN_TEST(test_stream_consumer_writes_header_init_ins_tu_and_measurements);
    RUN_TEST(test_stream_consumer_fails_on_a_value_no_reader_accepts);
    RUN_TEST(test_added_consumer_sees_begin_every_sample_two_records_per_cycle_and_end);
    RUN_TEST(test_failing_consumer_fails_the_run_with_its_message_and_writes_nothing);
    RUN_TEST(test_consumer_failing_with_any_code_is_a_run_error_with_a_message);
    RUN_TEST(test_too_many_or_missing_consumers_are_a_usage_error);
    RUN_TEST(test_summary_table_4_1_lists_the_scenarios_report_times);
    RUN_TEST(test_design_d_takes_the_baro_measurement_every_cycle_jammed_too);
    RUN_TEST(test_baro_noise_is_its_own_stream_and_scales_with_its_sigma);
    return UNITY_END();
}
