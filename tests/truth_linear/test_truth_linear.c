/*
 * test_truth_linear.c -- the truth model as a linear system
 * (host_sim/truth_linear.h, meas_linear.h, sources.h; truth_step_linear of
 * truth_model.h), checked against what igi-sim itself computes:
 *  - Phi x + Gamma xi + u equals truth_step on random states and draws, and
 *    step by step along seeded runs of f4_mission_random.yaml (every source
 *    drawn, maneuvering: figure eight, zig-zags, 5-g pull-up, climb) and of
 *    the report's case f4_mission.yaml (prescribed e_po), whose truth the
 *    replica reproduces bit for bit;
 *  - the source rows follow Table 2-5's discretizations; only the dynamic
 *    rows couple states;
 *  - x0 = m0 + M d against mission.c's x0 for several seeds;
 *  - H_t against central differences of meas_generate (noise off);
 *  - T x against mis_filter_truth; the budget's sources and groups;
 *  - every error path.
 * Tolerances: the linear form sums the same terms in another order, so each
 * state agrees to 1e-12 of the sum of the magnitudes of its terms.
 */
#include "unity.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "constellation.h"
#include "meas_linear.h"
#include "measurements.h"
#include "mission.h"
#include "mission_record.h"
#include "rng.h"
#include "scenario.h"
#include "sources.h"
#include "truth_linear.h"
#include "truth_model.h"

#define RANDOM_SCN IGI_SOURCE_DIR "/tools/scenarios/f4_mission_random.yaml"
#define REPORT_SCN IGI_SOURCE_DIR "/tools/scenarios/f4_mission.yaml"
/* mission.c's generator stream of the initial-value draws (SEED_X0_XOR):
 * a test of the decomposition needs the run's d; a change there fails
 * test_initial_decomposition_gives_each_seeds_x0 loudly. */
#define MISSION_SEED_X0_XOR 0x6a09e667f3bcc908ULL
/* 0-700 s: the straight start, the figure eight (300-400 s), the
 * zig-zags, the 5-g pull-up (575 s) and the climb */
#define SEGMENT_S 700.0
#define MAX_SAMPLES 12001
#define STEP_TOL 1.0e-12

static sim_scenario sc;
static mission_path path;
static int have_path;
static tl_ctx ctx, ctx2;
static tl_step st;
static truth_model tm;
static char err[512];
static double xs[MAX_SAMPLES][TS_COUNT];      /* a mission's truth at every sample */
static double x0_run[TS_COUNT];
static size_t n_rec;

void setUp(void)
{
    have_path = 0;
    err[0] = '\0';
}

void tearDown(void)
{
    if (have_path) {
        mission_path_free(&path);
    }
    have_path = 0;
    tl_free(&ctx);
    tl_free(&ctx2);
}

/* the scenario cut to duration_s, its path and the linear context */
static void load(const char *file, double duration_s)
{
    int rc = scenario_load(file, &sc, err, sizeof err);
    TEST_ASSERT_EQUAL_INT_MESSAGE(SCN_OK, rc, err);
    sc.duration_s = duration_s;
    rc = mission_path_make(&path, &sc, err, sizeof err);
    TEST_ASSERT_EQUAL_INT_MESSAGE(MIS_OK, rc, err);
    have_path = 1;
    TEST_ASSERT_TRUE(path.n_samples <= MAX_SAMPLES);
    rc = tl_init(&ctx, &sc, path.traj, path.n_samples, err, sizeof err);
    TEST_ASSERT_EQUAL_INT_MESSAGE(TL_OK, rc, err);
}

/* ---- a mission's truth, recorded by a consumer -------------------------- */

static int rec_begin(void *c, const mis_run_info *info, char *e, size_t elen)
{
    (void)c;
    (void)e;
    (void)elen;
    memcpy(x0_run, info->x0, sizeof x0_run);
    n_rec = 0;
    return MIS_OK;
}

static int rec_sample(void *c, const mis_sample_rec *r, char *e, size_t elen)
{
    (void)c;
    (void)e;
    (void)elen;
    if (r->k < MAX_SAMPLES) {
        memcpy(xs[r->k], r->x, sizeof xs[0]);
        n_rec = r->k + 1;
    }
    return MIS_OK;
}

/* igi-sim's run of the loaded scenario with seed (INS alone, no outputs) */
static void run_mission(uint64_t seed)
{
    mission_opts o;
    mis_consumer c;
    memset(&c, 0, sizeof c);
    c.begin = rec_begin;
    c.sample = rec_sample;
    mission_default_opts(&o);
    o.quiet = 1;
    o.has_seed = 1;
    o.seed = seed;
    o.path = &path;
    o.consumers = &c;
    o.n_consumers = 1;
    TEST_ASSERT_EQUAL_INT_MESSAGE(MIS_OK, mission_run(&sc, &o, NULL, err, sizeof err), err);
    TEST_ASSERT_EQUAL_UINT(path.n_samples, n_rec);
}

/* ---- the step map against a value ---------------------------------------- */

/* Phi x + Gamma xi + u of step k against xn, per state within STEP_TOL of
 * the sum of the terms' magnitudes; returns the largest relative error. */
static double check_step(size_t k, const double *x, const double *xi, const double *xn)
{
    double worst = 0.0;
    int i, j;
    TEST_ASSERT_EQUAL_INT(TL_OK, tl_step_at(&ctx, k, &st));
    for (i = 0; i < TS_COUNT; ++i) {
        double lin = st.u[i], mag = fabs(st.u[i]), d;
        for (j = 0; j < TS_COUNT; ++j) {
            lin += st.phi[i][j] * x[j];
            mag += fabs(st.phi[i][j] * x[j]);
        }
        for (j = 0; j < st.n_noise; ++j) {
            lin += st.gamma[i][j] * xi[j];
            mag += fabs(st.gamma[i][j] * xi[j]);
        }
        d = fabs(lin - xn[i]);
        if (d > STEP_TOL * mag) {
            char msg[160];
            (void)snprintf(msg, sizeof msg, "step %u state %d: linear %.17g truth_step %.17g",
                           (unsigned)k, i, lin, xn[i]);
            TEST_FAIL_MESSAGE(msg);
        }
        if (mag > 0.0 && d / mag > worst) {
            worst = d / mag;
        }
    }
    return worst;
}

/* a state scale for random inputs: the size of its initial value */
static double state_scale(int i)
{
    double s = fabs(ctx.m0[i]);
    int j;
    for (j = 0; j < ctx.n_drawn; ++j) {
        s += fabs(ctx.M[i][j]);
    }
    return s > 0.0 ? s : 1.0;
}

static void test_step_map_equals_truth_step_on_random_states_and_draws(void)
{
    sim_rng r, rcopy;
    double x[TS_COUNT], xi[TL_MAX_NOISE], worst = 0.0, w;
    size_t k;
    int i, n = 0;
    load(RANDOM_SCN, SEGMENT_S);
    rng_seed(&r, 42u);
    for (k = 2900; k + 1 < path.n_samples; k += 37) {
        for (i = 0; i < TS_COUNT; ++i) {
            x[i] = state_scale(i) * rng_gauss(&r);
        }
        TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_init_state(&tm, sc.sources, &ctx.tm.p,
                                                         &path.traj[k], 1000u + k, x));
        memcpy(x, truth_state(&tm), sizeof x);
        rcopy = tm.rng;                         /* the draws truth_step will make */
        rng_gauss_fill(&rcopy, xi, (size_t)tm.n_noise);
        TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_step(&tm, &path.traj[k], &path.traj[k + 1]));
        w = check_step(k, x, xi, truth_state(&tm));
        worst = w > worst ? w : worst;
        ++n;
    }
    TEST_ASSERT_TRUE(n > 100);
    printf("random states: %d steps, largest relative difference %.2e\n", n, worst);
}

/* A replica of the run's truth (the context's sources and parameters, the
 * run's x0 and seed) equals the mission's bit for bit, and each of its steps
 * is Phi x + Gamma xi + u with xi the draws truth_step made. */
static double follow_run(uint64_t seed)
{
    sim_rng rcopy;
    double xi[TL_MAX_NOISE], worst = 0.0, w;
    size_t k;
    run_mission(seed);
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_init_state(&tm, sc.sources, &ctx.tm.p, &path.traj[0],
                                                     seed, x0_run));
    TEST_ASSERT_EQUAL_INT(0, memcmp(truth_state(&tm), xs[0], sizeof xs[0]));
    for (k = 0; k + 1 < path.n_samples; ++k) {
        rcopy = tm.rng;
        rng_gauss_fill(&rcopy, xi, (size_t)tm.n_noise);
        TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_step(&tm, &path.traj[k], &path.traj[k + 1]));
        TEST_ASSERT_EQUAL_INT_MESSAGE(0, memcmp(truth_state(&tm), xs[k + 1], sizeof xs[0]),
                                      "replica differs from the mission's truth");
        w = check_step(k, xs[k], xi, xs[k + 1]);
        worst = w > worst ? w : worst;
    }
    return worst;
}

static void test_step_map_follows_a_seeded_run_of_the_all_random_mission(void)
{
    double worst;
    load(RANDOM_SCN, SEGMENT_S);
    worst = follow_run(1977u);
    printf("f4_mission_random seed 1977: %u steps, largest relative difference %.2e\n",
           (unsigned)(path.n_samples - 1), worst);
}

static void test_step_map_follows_the_reports_case_with_its_prescribed_e_po(void)
{
    double worst;
    size_t k;
    int j;
    load(REPORT_SCN, 1000.0);
    worst = follow_run(sc.seed);
    printf("f4_mission seed %u: %u steps, largest relative difference %.2e\n",
           (unsigned)sc.seed, (unsigned)(path.n_samples - 1), worst);
    /* nothing drawn: x0 is m0, bit for bit */
    TEST_ASSERT_EQUAL_INT(0, ctx.n_drawn);
    TEST_ASSERT_EQUAL_INT(0, memcmp(ctx.m0, x0_run, sizeof x0_run));
    /* e_po is the table: u carries it, its row of Phi and Gamma is 0 */
    for (k = 6840; k < 6860; ++k) {
        TEST_ASSERT_EQUAL_INT(TL_OK, tl_step_at(&ctx, k, &st));
        TEST_ASSERT_EQUAL_DOUBLE(truth_table_value(&sc.sources[TS_EPO], path.traj[k + 1].t_s),
                                 st.u[TS_EPO]);
        for (j = 0; j < TS_COUNT; ++j) {
            TEST_ASSERT_EQUAL_DOUBLE(0.0, st.phi[TS_EPO][j]);
        }
        for (j = 0; j < TL_MAX_NOISE; ++j) {
            TEST_ASSERT_EQUAL_DOUBLE(0.0, st.gamma[TS_EPO][j]);
        }
        /* the table reaches dh through the baro loop (+k1 e_po) */
        TEST_ASSERT_TRUE(fabs(st.u[TS_DH]) > 1.0e-3);
    }
}

/* ---- structure ----------------------------------------------------------- */

static void test_only_the_navigation_block_and_the_clock_rows_couple_states(void)
{
    int rows[TS_COUNT], n, i, j, r, dyn[TS_COUNT];
    size_t k;
    const int expect[12] = {TS_DLON, TS_DLAT, TS_DH, TS_DVE, TS_DVN, TS_DVZ, TS_EPS_E,
                            TS_EPS_N, TS_EPS_Z, TS_DAHAT, TS_TU, TS_BU};
    load(RANDOM_SCN, SEGMENT_S);
    n = tl_dynamic_rows(&ctx, rows);
    TEST_ASSERT_EQUAL_INT(12, n);
    memset(dyn, 0, sizeof dyn);
    for (r = 0; r < n; ++r) {
        TEST_ASSERT_EQUAL_INT(expect[r], rows[r]);
        dyn[rows[r]] = 1;
    }
    for (k = 3000; k < 3600; k += 50) {
        TEST_ASSERT_EQUAL_INT(TL_OK, tl_step_at(&ctx, k, &st));
        for (i = 0; i < TS_COUNT; ++i) {
            if (dyn[i]) {
                continue;
            }
            for (j = 0; j < TS_COUNT; ++j) {
                if (j != i) {
                    TEST_ASSERT_EQUAL_DOUBLE(0.0, st.phi[i][j]);
                }
            }
            for (j = 0; j < TL_MAX_NOISE; ++j) {
                if (j >= st.n_noise || tl_noise_state(&ctx, j) != i) {
                    TEST_ASSERT_EQUAL_DOUBLE(0.0, st.gamma[i][j]);
                }
            }
        }
        /* the dynamic rows are coupled: dve sees the tilt, tu the frequency */
        TEST_ASSERT_TRUE(st.phi[TS_DVE][TS_EPS_N] != 0.0);
        TEST_ASSERT_TRUE(st.phi[TS_TU][TS_BU] != 0.0);
    }
}

/* the draws of a step: random walks, then Markov sources, in state order */
static void test_noise_columns_are_truth_steps_draws_in_its_order(void)
{
    const int expect[12] = {TS_TU, TS_DXF, TS_DYF, TS_DZF, TS_ABX, TS_ABY, TS_ABZ,
                            TS_EPO, TS_DGE, TS_DGN, TS_DGZ, TS_TRU};
    int j;
    load(RANDOM_SCN, SEGMENT_S);
    TEST_ASSERT_EQUAL_INT(12, ctx.n_noise);
    TEST_ASSERT_EQUAL_INT(12, ctx.tm.n_noise);
    for (j = 0; j < 12; ++j) {
        TEST_ASSERT_EQUAL_INT(expect[j], tl_noise_state(&ctx, j));
    }
    TEST_ASSERT_EQUAL_INT(TL_OK, tl_step_at(&ctx, 10, &st));
    TEST_ASSERT_EQUAL_INT(12, st.n_noise);
}

/* Table 2-5's discretizations: Markov in distance exp(-integral of v/d),
 * sigma sqrt(1 - phi^2); random walk sqrt(q dt); clock Table 2-2e. */
static void test_source_columns_follow_the_table_2_5_discretizations(void)
{
    const sim_source *epo, *dxf, *tru;
    double dt, a, phi, b0, b1;
    size_t k = 3500;                    /* 350 s: in the figure eight */
    int j, col_epo = -1, col_dxf = -1, col_tru = -1;
    load(RANDOM_SCN, SEGMENT_S);
    epo = &sc.sources[TS_EPO];
    dxf = &sc.sources[TS_DXF];
    tru = &sc.sources[TS_TRU];
    for (j = 0; j < ctx.n_noise; ++j) {
        col_epo = tl_noise_state(&ctx, j) == TS_EPO ? j : col_epo;
        col_dxf = tl_noise_state(&ctx, j) == TS_DXF ? j : col_dxf;
        col_tru = tl_noise_state(&ctx, j) == TS_TRU ? j : col_tru;
    }
    TEST_ASSERT_EQUAL_INT(TL_OK, tl_step_at(&ctx, k, &st));
    dt = path.traj[k + 1].t_s - path.traj[k].t_s;
    TEST_ASSERT_DOUBLE_WITHIN(1.0e-12, 0.1, dt);
    b0 = path.traj[k].speed_fps / epo->corr_dist_ft;
    b1 = path.traj[k + 1].speed_fps / epo->corr_dist_ft;
    a = 0.5 * dt * (b0 + b1);
    phi = exp(-a);
    TEST_ASSERT_DOUBLE_WITHIN(1.0e-15, phi, st.phi[TS_EPO][TS_EPO]);
    TEST_ASSERT_DOUBLE_WITHIN(1.0e-9 * epo->sigma * sqrt(2.0 * a),
                              epo->sigma * sqrt(1.0 - phi * phi), st.gamma[TS_EPO][col_epo]);
    TEST_ASSERT_DOUBLE_WITHIN(1.0e-12 * sqrt(dxf->q_density * dt), sqrt(dxf->q_density * dt),
                              st.gamma[TS_DXF][col_dxf]);
    TEST_ASSERT_EQUAL_DOUBLE(1.0, st.phi[TS_DXF][TS_DXF]);
    TEST_ASSERT_EQUAL_DOUBLE(1.0, st.phi[TS_ASFZ][TS_ASFZ]);
    phi = exp(-dt * tru->beta_ps);
    TEST_ASSERT_DOUBLE_WITHIN(1.0e-15, phi, st.phi[TS_TRU][TS_TRU]);
    /* clock (Table 2-2e): bu' = aging, tu' = bu + tru */
    TEST_ASSERT_DOUBLE_WITHIN(1.0e-15, dt, st.phi[TS_BU][TS_AGING]);
    TEST_ASSERT_DOUBLE_WITHIN(1.0e-15, dt, st.phi[TS_TU][TS_BU]);
    TEST_ASSERT_DOUBLE_WITHIN(1.0e-17, 0.5 * dt * dt, st.phi[TS_TU][TS_AGING]);
    /* tu integrates tru, which decays by beta dt / 2 on average over the step */
    TEST_ASSERT_DOUBLE_WITHIN(1.0e-9 * dt, dt * (1.0 - 0.5 * tru->beta_ps * dt),
                              st.phi[TS_TU][TS_TRU]);
    TEST_ASSERT_TRUE(st.gamma[TS_TU][col_tru] > 0.0);   /* the frequency noise integrates */
    /* no tables in this scenario: u = 0 */
    for (j = 0; j < TS_COUNT; ++j) {
        TEST_ASSERT_EQUAL_DOUBLE(0.0, st.u[j]);
    }
}

/* ---- initial values ------------------------------------------------------ */

static void test_initial_decomposition_gives_each_seeds_x0(void)
{
    const uint64_t seeds[3] = {1977u, 5u, 123456789u};
    double m0[TS_COUNT], d[TS_COUNT], x0, mag, g = SIM_G_FPS2;
    static double M[TS_COUNT][TS_COUNT];
    int n_drawn, drawn[TS_COUNT], s, i, j, c_ehsf = -1, c_epse = -1, c_abz = -1, c_epo = -1;
    sim_rng r0;
    load(RANDOM_SCN, 30.0);
    TEST_ASSERT_EQUAL_INT(TL_OK, tl_initial(&ctx, m0, M, &n_drawn, drawn));
    TEST_ASSERT_EQUAL_INT(48, n_drawn);     /* all but dlon, dlat, dh, da_hat, DZf, DZz */
    for (j = 0; j < n_drawn; ++j) {
        c_ehsf = drawn[j] == TS_EHSF ? j : c_ehsf;
        c_epse = drawn[j] == TS_EPS_E ? j : c_epse;
        c_abz = drawn[j] == TS_ABZ ? j : c_abz;
        c_epo = drawn[j] == TS_EPO ? j : c_epo;
        TEST_ASSERT_EQUAL_DOUBLE(sc.sources[drawn[j]].sigma0, M[drawn[j]][j]);
    }
    /* Eqs. 2-15, 2-17, 2-18 in the columns */
    TEST_ASSERT_EQUAL_DOUBLE(-sc.sources[TS_EPS_E].sigma0, M[TS_DLAT][c_epse]);
    TEST_ASSERT_DOUBLE_WITHIN(1.0e-9, sc.alt0_ft * 0.03, M[TS_DH][c_ehsf]);
    TEST_ASSERT_DOUBLE_WITHIN(1.0e-20, sc.sources[TS_ABZ].sigma0, M[TS_DAHAT][c_abz]);
    TEST_ASSERT_DOUBLE_WITHIN(1.0e-18, 2.0 * g / SIM_R_SPHERE_FT * 500.0, M[TS_DAHAT][c_epo]);
    /* the non-drawn values: DZf, DZz at their given x0 */
    TEST_ASSERT_EQUAL_DOUBLE(sc.sources[TS_DZF].x0, m0[TS_DZF]);
    TEST_ASSERT_EQUAL_DOUBLE(sc.sources[TS_DZZ].x0, m0[TS_DZZ]);
    for (s = 0; s < 3; ++s) {
        run_mission(seeds[s]);
        rng_seed(&r0, seeds[s] ^ MISSION_SEED_X0_XOR);
        for (j = 0; j < n_drawn; ++j) {
            d[j] = rng_gauss(&r0);
        }
        for (i = 0; i < TS_COUNT; ++i) {
            x0 = m0[i];
            mag = fabs(m0[i]);
            for (j = 0; j < n_drawn; ++j) {
                x0 += M[i][j] * d[j];
                mag += fabs(M[i][j] * d[j]);
            }
            TEST_ASSERT_DOUBLE_WITHIN(1.0e-13 * mag, x0_run[i], x0);
        }
    }
}

/* ---- measurement sensitivity --------------------------------------------- */

/* the step of the central difference of each state the measurements read */
static double fd_step(int j)
{
    switch (j) {
    case TS_DLAT:
    case TS_DLON:
        return 5.0e-6;                  /* rad: ~100 ft */
    case TS_DH:
        return 100.0;                   /* truncation (100 ft / range)^2 ~ 2e-12 */
    case TS_DVE:
    case TS_DVN:
    case TS_DVZ:
        return 1.0;                     /* the range rate is linear in the velocity */
    default:
        return 1.0;
    }
}

static void test_measurement_rows_match_central_differences_of_meas_generate(void)
{
    const size_t ks[4] = {100, 3500, 5760, 6200};  /* cruise, figure eight, pull-up, climb */
    meas_cfg cfg;
    sim_meas mp[MEAS_PER_EPOCH], mm[MEAS_PER_EPOCH];
    double h_pr[TS_COUNT], h_rr[TS_COUNT], x[TS_COUNT], gdop, worst = 0.0;
    int ids[4], q, s, j;
    size_t n;
    load(RANDOM_SCN, SEGMENT_S);
    meas_default_cfg(&cfg);
    cfg.noise_on = 0;
    for (q = 0; q < 4; ++q) {
        const sim_traj_sample *smp = &path.traj[ks[q]];
        TEST_ASSERT_EQUAL_INT(0, constellation_select(&path.cons, smp->t_s, smp->lat_rad,
                                                      smp->lon_rad, smp->alt_ft, ids, &gdop));
        for (s = 0; s < 4; ++s) {
            TEST_ASSERT_EQUAL_INT(ML_OK, ml_rows(&path.cons, smp, ids[s], h_pr, h_rr));
            /* the pseudo-range's altitude sensitivity is the sine of the
             * elevation: above the 5-deg mask */
            TEST_ASSERT_TRUE(h_pr[TS_DH] > sin(5.0 * SIM_DEG) - 1.0e-9 && h_pr[TS_DH] <= 1.0);
            TEST_ASSERT_EQUAL_DOUBLE(1.0, h_pr[TS_TU]);
            TEST_ASSERT_EQUAL_DOUBLE(1.0, h_rr[TS_BU]);
            TEST_ASSERT_EQUAL_DOUBLE(1.0, h_rr[TS_TRU]);
            for (j = 0; j < TS_COUNT; ++j) {
                double hj = fd_step(j), fpr, frr, tpr, trr;
                memset(x, 0, sizeof x);
                x[j] = hj;
                TEST_ASSERT_EQUAL_INT(MEAS_OK, meas_generate(&path.cons, &cfg, smp, x, &ids[s], 1,
                                                             0, NULL, mp, MEAS_PER_EPOCH, &n));
                x[j] = -hj;
                TEST_ASSERT_EQUAL_INT(MEAS_OK, meas_generate(&path.cons, &cfg, smp, x, &ids[s], 1,
                                                             0, NULL, mm, MEAS_PER_EPOCH, &n));
                fpr = (mp[0].value - mm[0].value) / (2.0 * hj);
                frr = (mp[1].value - mm[1].value) / (2.0 * hj);
                /* per unit of the step: 1e-7 relative, with a floor at the
                 * rounding of the ranges (7e7 ft) and range rates */
                tpr = 1.0e-7 * fabs(h_pr[j]) + 1.0e-8 / hj;
                trr = 1.0e-7 * fabs(h_rr[j]) + 1.0e-11 / hj;
                TEST_ASSERT_DOUBLE_WITHIN(tpr, h_pr[j], fpr);
                TEST_ASSERT_DOUBLE_WITHIN(trr, h_rr[j], frr);
                if (h_rr[j] != 0.0 && fabs(frr - h_rr[j]) / fabs(h_rr[j]) > worst) {
                    worst = fabs(frr - h_rr[j]) / fabs(h_rr[j]);
                }
                if (h_pr[j] != 0.0 && fabs(fpr - h_pr[j]) / fabs(h_pr[j]) > worst) {
                    worst = fabs(fpr - h_pr[j]) / fabs(h_pr[j]);
                }
            }
        }
    }
    printf("H_t against central differences: largest relative difference %.2e\n", worst);
}

/* ---- filter truth -------------------------------------------------------- */

static void test_filter_truth_matrix_reproduces_mis_filter_truth(void)
{
    static double T[IGI_FILTER_MAX_STATES][TS_COUNT];
    double x[TS_COUNT], tv[IGI_FILTER_MAX_STATES], extra, h;
    const sim_traj_sample *smp;
    sim_rng r;
    int d, i, j;
    load(RANDOM_SCN, SEGMENT_S);
    smp = &path.traj[3500];
    h = smp->alt_ft;
    rng_seed(&r, 7u);
    for (i = 0; i < TS_COUNT; ++i) {
        x[i] = state_scale(i) * rng_gauss(&r);
    }
    for (d = MIS_DESIGN_A; d < MIS_N_DESIGNS; ++d) {
        TEST_ASSERT_EQUAL_INT(ML_OK, ml_filter_truth_matrix(d, smp, T));
        mis_filter_truth(d, smp, x, 0.0, tv, &extra);
        for (i = 0; i < IGI_FILTER_MAX_STATES; ++i) {
            double v = 0.0, mag = 0.0;
            for (j = 0; j < TS_COUNT; ++j) {
                v += T[i][j] * x[j];
                mag += fabs(T[i][j] * x[j]);
            }
            TEST_ASSERT_DOUBLE_WITHIN(1.0e-15 * mag, tv[i], v);
        }
        /* the net z drift at 1 g; Eq. 3-4's delta a_z; the clock frequency */
        TEST_ASSERT_EQUAL_DOUBLE(SIM_G_FPS2, T[IGI_ST_DZF][TS_DZZ]);
        TEST_ASSERT_EQUAL_DOUBLE(-SIM_G_FPS2, T[IGI_ST_DAZ][TS_ASFZ]);
        TEST_ASSERT_EQUAL_DOUBLE(1.0, T[IGI_ST_TRU][TS_BU]);
        TEST_ASSERT_EQUAL_DOUBLE(1.0, T[IGI_ST_TRU][TS_TRU]);
    }
    TEST_ASSERT_EQUAL_INT(ML_OK, ml_filter_truth_matrix(MIS_DESIGN_A, smp, T));
    TEST_ASSERT_EQUAL_DOUBLE(1.0, T[IGI_ST_A_EHSF][TS_EHSF]);
    TEST_ASSERT_EQUAL_INT(ML_OK, ml_filter_truth_matrix(MIS_DESIGN_B, smp, T));
    TEST_ASSERT_EQUAL_DOUBLE(h, T[IGI_ST_B_EBH][TS_EHSF]);           /* Eq. 4-3 */
    TEST_ASSERT_EQUAL_DOUBLE(0.0, T[IGI_ST_ALT1][TS_EHSF]);
    TEST_ASSERT_EQUAL_INT(ML_OK, ml_filter_truth_matrix(MIS_DESIGN_C, smp, T));
    TEST_ASSERT_EQUAL_DOUBLE(1.0 / h, T[IGI_ST_C_ESEFF][TS_EPO]);    /* Eq. 4-4 */
    /* D: A's altimeter states; c_sp the truth's c_sp (Eq. 2-6) alone; ab_x = ABx +
     * ASFx fx - XAy fz + XAz fy, ab_y = ABy + ASFy fy + YAx fz - YAz fx (Eq. 2-5), f
     * the sample's platform specific force */
    TEST_ASSERT_EQUAL_INT(ML_OK, ml_filter_truth_matrix(MIS_DESIGN_D, smp, T));
    TEST_ASSERT_EQUAL_DOUBLE(1.0, T[IGI_ST_D_EPO][TS_EPO]);
    TEST_ASSERT_EQUAL_DOUBLE(1.0, T[IGI_ST_D_EHSF][TS_EHSF]);
    for (j = 0; j < TS_COUNT; ++j) {
        TEST_ASSERT_EQUAL_DOUBLE(j == TS_CSP ? 1.0 : 0.0, T[IGI_ST_D_CSP][j]);
    }
    for (i = 0; i < IGI_FILTER_MAX_STATES; ++i) {   /* no other state of D holds c_sp */
        TEST_ASSERT_EQUAL_DOUBLE(i == IGI_ST_D_CSP ? 1.0 : 0.0, T[i][TS_CSP]);
    }
    TEST_ASSERT_EQUAL_DOUBLE(1.0, T[IGI_ST_D_ABX][TS_ABX]);
    TEST_ASSERT_EQUAL_DOUBLE(smp->fsp_plat_fps2[0], T[IGI_ST_D_ABX][TS_ASFX]);
    TEST_ASSERT_EQUAL_DOUBLE(-smp->fsp_plat_fps2[2], T[IGI_ST_D_ABX][TS_XAY]);
    TEST_ASSERT_EQUAL_DOUBLE(smp->fsp_plat_fps2[1], T[IGI_ST_D_ABX][TS_XAZ]);
    TEST_ASSERT_EQUAL_DOUBLE(1.0, T[IGI_ST_D_ABY][TS_ABY]);
    TEST_ASSERT_EQUAL_DOUBLE(smp->fsp_plat_fps2[1], T[IGI_ST_D_ABY][TS_ASFY]);
    TEST_ASSERT_EQUAL_DOUBLE(smp->fsp_plat_fps2[2], T[IGI_ST_D_ABY][TS_YAX]);
    TEST_ASSERT_EQUAL_DOUBLE(-smp->fsp_plat_fps2[0], T[IGI_ST_D_ABY][TS_YAZ]);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, T[IGI_ST_D_ABX][TS_ABY]);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, T[IGI_ST_D_ABY][TS_ABZ]);
}

static void test_baro_row_is_the_truths_altimeter_error_minus_dh(void)
{
    static truth_model bm;
    double h_t[TS_COUNT], z = 0.0;
    const sim_traj_sample *smp;
    sim_traj_sample s;
    sim_rng r;
    int i;
    load(RANDOM_SCN, SEGMENT_S);
    smp = &path.traj[2500];
    rng_seed(&r, 11u);
    memset(&bm, 0, sizeof bm);
    for (i = 0; i < TS_COUNT; ++i) {
        bm.x[i] = state_scale(i) * rng_gauss(&r);
    }
    TEST_ASSERT_EQUAL_INT(ML_OK, ml_baro_row(smp, h_t));
    for (i = 0; i < TS_COUNT; ++i) {
        z += h_t[i] * bm.x[i];
    }
    /* z = h_baro - h_INS without noise: Eq. 2-6's delta h_b minus dh */
    TEST_ASSERT_DOUBLE_WITHIN(1e-12 * (fabs(z) + 1.0), truth_baro_error(&bm, smp, NULL) -
                                                           bm.x[TS_DH], z);
    TEST_ASSERT_EQUAL_DOUBLE(-1.0, h_t[TS_DH]);
    TEST_ASSERT_EQUAL_DOUBLE(smp->alt_ft, h_t[TS_EHSF]);
    TEST_ASSERT_EQUAL_DOUBLE(smp->speed_fps * smp->speed_fps, h_t[TS_CSP]);
    TEST_ASSERT_EQUAL_DOUBLE(-smp->v_enu_fps[2], h_t[TS_TAUB]);
    TEST_ASSERT_EQUAL_DOUBLE(0.0, h_t[TS_DVZ]);
    TEST_ASSERT_EQUAL_INT(ML_ERR_ARG, ml_baro_row(NULL, h_t));
    TEST_ASSERT_EQUAL_INT(ML_ERR_ARG, ml_baro_row(smp, NULL));
    s = *smp;
    s.alt_ft = (double)NAN;
    TEST_ASSERT_EQUAL_INT(ML_ERR_ARG, ml_baro_row(&s, h_t));
    s = *smp;
    s.speed_fps = (double)INFINITY;
    TEST_ASSERT_EQUAL_INT(ML_ERR_ARG, ml_baro_row(&s, h_t));
    s = *smp;
    s.v_enu_fps[2] = (double)NAN;
    TEST_ASSERT_EQUAL_INT(ML_ERR_ARG, ml_baro_row(&s, h_t));
}

/* ---- the budget's sources ------------------------------------------------ */

static void test_budget_sources_name_and_group_every_column(void)
{
    static budget_source b[TS_COUNT + TL_MAX_NOISE + 3];
    size_t n, i;
    int g, known;
    load(RANDOM_SCN, SEGMENT_S);
    n = budget_sources(&ctx, NULL, 0);
    TEST_ASSERT_EQUAL_UINT((size_t)(ctx.n_drawn + ctx.n_noise + 3), n);
    TEST_ASSERT_EQUAL_UINT(n, budget_sources(&ctx, b, sizeof b / sizeof b[0]));
    TEST_ASSERT_EQUAL_STRING("dve", b[0].name);
    TEST_ASSERT_EQUAL_STRING("initial navigation", b[0].group);
    TEST_ASSERT_EQUAL_INT(SRC_K_INITIAL, b[0].kind);
    TEST_ASSERT_EQUAL_INT(TS_DVE, b[0].state);
    for (i = 0; i < n; ++i) {
        known = 0;
        for (g = 0; g < SRC_N_GROUPS; ++g) {
            known |= strcmp(b[i].group, budget_group_name(g)) == 0;
        }
        TEST_ASSERT_TRUE_MESSAGE(known, b[i].name);
        if (strcmp(b[i].name, "e_po (initial)") == 0 || strcmp(b[i].name, "e_po (noise)") == 0) {
            TEST_ASSERT_EQUAL_STRING("altimeter e_po", b[i].group);
        }
        if (strcmp(b[i].name, "ASFz") == 0) {
            TEST_ASSERT_EQUAL_STRING("accelerometer", b[i].group);
            TEST_ASSERT_EQUAL_INT(SRC_K_INITIAL, b[i].kind);
        }
    }
    /* the first noise column: the clock phase, which is also drawn */
    TEST_ASSERT_EQUAL_STRING("tu (noise)", b[ctx.n_drawn].name);
    TEST_ASSERT_EQUAL_STRING("clock", b[ctx.n_drawn].group);
    TEST_ASSERT_EQUAL_INT(SRC_K_NOISE, b[ctx.n_drawn].kind);
    TEST_ASSERT_EQUAL_STRING("DZf", b[ctx.n_drawn + 3].name);   /* not drawn: noise only */
    TEST_ASSERT_EQUAL_STRING("gyro", b[ctx.n_drawn + 3].group);
    TEST_ASSERT_EQUAL_STRING("pr noise", b[n - 3].name);
    TEST_ASSERT_EQUAL_STRING("rr noise", b[n - 2].name);
    TEST_ASSERT_EQUAL_STRING("baro noise", b[n - 1].name);
    TEST_ASSERT_EQUAL_STRING("measurement noise", b[n - 1].group);
    TEST_ASSERT_EQUAL_STRING("measurement noise", b[n - 2].group);
    TEST_ASSERT_EQUAL_INT(SRC_K_MEAS, b[n - 1].kind);
    TEST_ASSERT_EQUAL_INT(-1, b[n - 1].state);
    /* a short buffer: only cap written */
    memset(b, 0x5a, sizeof b);
    TEST_ASSERT_EQUAL_UINT(n, budget_sources(&ctx, b, 2));
    TEST_ASSERT_EQUAL_STRING("dvn", b[1].name);
    TEST_ASSERT_EQUAL_INT(0x5a, (unsigned char)b[2].name[0]);
    /* every state's group */
    TEST_ASSERT_EQUAL_STRING("gravity", budget_state_group(TS_DGN));
    TEST_ASSERT_EQUAL_STRING("altimeter e_hsf", budget_state_group(TS_EHSF));
    TEST_ASSERT_EQUAL_STRING("altimeter c_sp", budget_state_group(TS_CSP));
    TEST_ASSERT_EQUAL_STRING("altimeter tau_b", budget_state_group(TS_TAUB));
    TEST_ASSERT_EQUAL_STRING("clock", budget_state_group(TS_AGING));
    TEST_ASSERT_EQUAL_STRING("initial navigation", budget_state_group(TS_DAHAT));
    TEST_ASSERT_EQUAL_STRING("gyro", budget_state_group(TS_ZGY));
    TEST_ASSERT_EQUAL_STRING("accelerometer", budget_state_group(TS_ABX));
    TEST_ASSERT_NULL(budget_state_group(-1));
    TEST_ASSERT_NULL(budget_state_group(TS_COUNT));
    TEST_ASSERT_NULL(budget_group_name(-1));
    TEST_ASSERT_NULL(budget_group_name(SRC_N_GROUPS));
    TEST_ASSERT_EQUAL_UINT(0, budget_sources(NULL, b, 4));
}

/* ---- error paths --------------------------------------------------------- */

static void test_tl_refuses_bad_arguments_samples_and_indices(void)
{
    static sim_traj_sample tr[3];
    double m0[TS_COUNT];
    int rows[TS_COUNT];
    load(RANDOM_SCN, 30.0);
    TEST_ASSERT_EQUAL_INT(TL_ERR_ARG, tl_init(NULL, &sc, path.traj, path.n_samples, err, 512));
    TEST_ASSERT_EQUAL_INT(TL_ERR_ARG, tl_init(&ctx2, NULL, path.traj, path.n_samples, err, 512));
    TEST_ASSERT_EQUAL_INT(TL_ERR_ARG, tl_init(&ctx2, &sc, NULL, path.n_samples, NULL, 0));
    TEST_ASSERT_EQUAL_INT(TL_ERR_ARG, tl_init(&ctx2, &sc, path.traj, 1, err, sizeof err));
    TEST_ASSERT_NOT_NULL(strstr(err, "fewer than two trajectory samples"));
    /* a source the truth model refuses */
    sc.sources[TS_EPO].sigma = -1.0;
    TEST_ASSERT_EQUAL_INT(TL_ERR_ARG, tl_init(&ctx2, &sc, path.traj, path.n_samples, err,
                                              sizeof err));
    TEST_ASSERT_NOT_NULL(strstr(err, "truth_init_state refused"));
    sc.sources[TS_EPO].sigma = 500.0;
    /* step index and samples */
    TEST_ASSERT_EQUAL_INT(TL_ERR_ARG, tl_step_at(NULL, 0, &st));
    TEST_ASSERT_EQUAL_INT(TL_ERR_ARG, tl_step_at(&ctx, 0, NULL));
    TEST_ASSERT_EQUAL_INT(TL_ERR_RANGE, tl_step_at(&ctx, path.n_samples - 1, &st));
    TEST_ASSERT_EQUAL_INT(TL_OK, tl_step_at(&ctx, path.n_samples - 2, &st));
    memcpy(tr, path.traj, sizeof tr);
    TEST_ASSERT_EQUAL_INT(TL_OK, tl_init(&ctx2, &sc, tr, 3, err, sizeof err));
    tr[1].lat_rad = (double)NAN;
    TEST_ASSERT_EQUAL_INT(TL_ERR_ARG, tl_step_at(&ctx2, 0, &st));
    tr[1] = path.traj[1];
    tr[2].t_s = tr[1].t_s;
    TEST_ASSERT_EQUAL_INT(TL_ERR_ARG, tl_step_at(&ctx2, 1, &st));
    TEST_ASSERT_EQUAL_INT(TL_OK, tl_step_at(&ctx2, 0, &st));
    /* the queries */
    TEST_ASSERT_EQUAL_INT(TL_ERR_ARG, tl_initial(NULL, m0, NULL, NULL, NULL));
    TEST_ASSERT_EQUAL_INT(TL_OK, tl_initial(&ctx, NULL, NULL, NULL, NULL));
    TEST_ASSERT_EQUAL_INT(TL_ERR_ARG, tl_noise_state(NULL, 0));
    TEST_ASSERT_EQUAL_INT(TL_ERR_RANGE, tl_noise_state(&ctx, -1));
    TEST_ASSERT_EQUAL_INT(TL_ERR_RANGE, tl_noise_state(&ctx, ctx.n_noise));
    TEST_ASSERT_EQUAL_INT(TL_ERR_ARG, tl_dynamic_rows(NULL, rows));
    TEST_ASSERT_EQUAL_INT(TL_ERR_ARG, tl_dynamic_rows(&ctx, NULL));
    tl_free(NULL);
}

static void test_truth_step_linear_refuses_bad_arguments(void)
{
    static double phi[TS_COUNT * TS_COUNT], gam[TS_COUNT * TL_MAX_NOISE];
    double u[TS_COUNT];
    sim_traj_sample a, b;
    truth_model *m = &ctx.tm;
    load(RANDOM_SCN, 30.0);
    a = path.traj[0];
    b = path.traj[1];
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_step_linear(m, &a, &b, phi, gam, TL_MAX_NOISE, u));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_step_linear(NULL, &a, &b, phi, gam, 64, u));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_step_linear(m, NULL, &b, phi, gam, 64, u));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_step_linear(m, &a, NULL, phi, gam, 64, u));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_step_linear(m, &a, &b, NULL, gam, 64, u));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_step_linear(m, &a, &b, phi, gam, 64, NULL));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_step_linear(m, &a, &b, phi, NULL, 64, u));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG,
                          truth_step_linear(m, &a, &b, phi, gam, (size_t)m->n_noise - 1, u));
    b.speed_fps = (double)NAN;
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_step_linear(m, &a, &b, phi, gam, 64, u));
    a.alt_ft = (double)INFINITY;
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_step_linear(m, &a, &path.traj[1], phi, gam, 64,
                                                           u));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_TIME, truth_step_linear(m, &path.traj[1], &path.traj[0],
                                                            phi, gam, 64, u));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_TIME, truth_step_linear(m, &path.traj[1], &path.traj[1],
                                                            phi, gam, 64, u));
}

static void test_ml_refuses_bad_arguments(void)
{
    static double T[IGI_FILTER_MAX_STATES][TS_COUNT];
    double h_pr[TS_COUNT], h_rr[TS_COUNT];
    sim_traj_sample s;
    load(RANDOM_SCN, 30.0);
    s = path.traj[10];
    TEST_ASSERT_EQUAL_INT(ML_OK, ml_rows(&path.cons, &s, 0, h_pr, h_rr));
    TEST_ASSERT_EQUAL_INT(ML_ERR_ARG, ml_rows(NULL, &s, 0, h_pr, h_rr));
    TEST_ASSERT_EQUAL_INT(ML_ERR_ARG, ml_rows(&path.cons, NULL, 0, h_pr, h_rr));
    TEST_ASSERT_EQUAL_INT(ML_ERR_ARG, ml_rows(&path.cons, &s, 0, NULL, h_rr));
    TEST_ASSERT_EQUAL_INT(ML_ERR_ARG, ml_rows(&path.cons, &s, 0, h_pr, NULL));
    TEST_ASSERT_EQUAL_INT(ML_ERR_ARG, ml_rows(&path.cons, &s, -1, h_pr, h_rr));
    TEST_ASSERT_EQUAL_INT(ML_ERR_ARG, ml_rows(&path.cons, &s, CONST_NSAT, h_pr, h_rr));
    s.v_enu_fps[2] = (double)NAN;
    TEST_ASSERT_EQUAL_INT(ML_ERR_ARG, ml_rows(&path.cons, &s, 0, h_pr, h_rr));
    s = path.traj[10];
    s.t_s = (double)INFINITY;
    TEST_ASSERT_EQUAL_INT(ML_ERR_ARG, ml_rows(&path.cons, &s, 0, h_pr, h_rr));
    s = path.traj[10];
    TEST_ASSERT_EQUAL_INT(ML_ERR_ARG, ml_filter_truth_matrix(-1, &s, T));
    TEST_ASSERT_EQUAL_INT(ML_ERR_ARG, ml_filter_truth_matrix(MIS_N_DESIGNS, &s, T));
    TEST_ASSERT_EQUAL_INT(ML_ERR_ARG, ml_filter_truth_matrix(MIS_DESIGN_A, NULL, T));
    TEST_ASSERT_EQUAL_INT(ML_ERR_ARG, ml_filter_truth_matrix(MIS_DESIGN_A, &s, NULL));
    s.alt_ft = 0.0;
    TEST_ASSERT_EQUAL_INT(ML_ERR_ARG, ml_filter_truth_matrix(MIS_DESIGN_C, &s, T));
    s.alt_ft = (double)NAN;
    TEST_ASSERT_EQUAL_INT(ML_ERR_ARG, ml_filter_truth_matrix(MIS_DESIGN_B, &s, T));
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_step_map_equals_truth_step_on_random_states_and_draws);
    RUN_TEST(test_step_map_follows_a_seeded_run_of_the_all_random_mission);
    RUN_TEST(test_step_map_follows_the_reports_case_with_its_prescribed_e_po);
    RUN_TEST(test_only_the_navigation_block_and_the_clock_rows_couple_states);
    RUN_TEST(test_noise_columns_are_truth_steps_draws_in_its_order);
    RUN_TEST(test_source_columns_follow_the_table_2_5_discretizations);
    RUN_TEST(test_initial_decomposition_gives_each_seeds_x0);
    RUN_TEST(test_measurement_rows_match_central_differences_of_meas_generate);
    RUN_TEST(test_filter_truth_matrix_reproduces_mis_filter_truth);
    RUN_TEST(test_budget_sources_name_and_group_every_column);
    RUN_TEST(test_baro_row_is_the_truths_altimeter_error_minus_dh);
    RUN_TEST(test_tl_refuses_bad_arguments_samples_and_indices);
    RUN_TEST(test_truth_step_linear_refuses_bad_arguments);
    RUN_TEST(test_ml_refuses_bad_arguments);
    return UNITY_END();
}
