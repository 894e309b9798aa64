/*
 * test_cov_engine.c -- the covariance analysis (host_sim/cov_engine.h):
 * the core on a toy system against its closed-form steady state, the
 * contributions adding up to the total (toy and real mission), the whole
 * chain against the firmware filter flown on one noise-free realization,
 * and the error paths of the core and the driver.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "unity.h"
#include "constellation.h"
#include "cov_engine.h"
#include "measurements.h"
#include "mission.h"
#include "mission_designs.h"
#include "mission_limits.h"
#include "mission_record.h"
#include "scenario.h"
#include "truth_model.h"

#define RANDOM_SCN IGI_SOURCE_DIR "/tools/scenarios/f4_mission_random.yaml"

void setUp(void) {}
void tearDown(void) {}

/* ---- The toy system ---------------------------------------------------
 * Truth (2 states, one step per cycle): x1 a random walk, x1' = x1 + u +
 * w1, w1 ~ N(0, q); x2 a first-order Markov, x2' = a x2 + w2, w2 ~ N(0,
 * qm), qm = (1 - a^2) s2 (stationary variance s2).  Measurement z = x1 +
 * x2 + v, v ~ N(0, R).  Filter (1 state): x1 as a random walk with Q_f =
 * q, the same R; it ignores x2 and the drift u.  T = [1 0]: e = x_hat - x1.
 *
 * The filter's steady state (the scalar Riccati equation): P^- = (Q_f +
 * sqrt(Q_f^2 + 4 Q_f R)) / 2, K = P^- / (P^- + R).  The error after each
 * update obeys e' = (1 - K)(e - w1 - u) + K (a x2 + w2) + K v, x2' = a x2
 * + w2, i.e. s' = F s + n for s = [e; x2], F = [[1 - K, K a], [0, a]],
 * Cov(n) = [[(1 - K)^2 q + K^2 (qm + R), K qm], [K qm, qm]].  The
 * stationary covariance S = F S F^T + Cov(n) element by element:
 *   s22 = s2,
 *   s12 = (F12 F22 s22 + K qm) / (1 - F11 F22),
 *   s11 = (2 F11 F12 s12 + F12^2 s22 + Cov(n)11) / (1 - F11^2),
 * and the mean m' = (1 - K)(m - u): m = -(1 - K) u / K. */
#define TOY_Q 4.0
#define TOY_A 0.9
#define TOY_S2 9.0
#define TOY_R 25.0
#define TOY_U 0.5
#define TOY_P0 100.0

typedef struct toy_ref {
    double k, p_minus, var_e, mean_e;
} toy_ref;

static toy_ref toy_closed_form(void)
{
    toy_ref r;
    const double qm = (1.0 - TOY_A * TOY_A) * TOY_S2;
    double f11, f12, f22, n11, s12;
    r.p_minus = 0.5 * (TOY_Q + sqrt(TOY_Q * TOY_Q + 4.0 * TOY_Q * TOY_R));
    r.k = r.p_minus / (r.p_minus + TOY_R);
    f11 = 1.0 - r.k;
    f12 = r.k * TOY_A;
    f22 = TOY_A;
    n11 = f11 * f11 * TOY_Q + r.k * r.k * (qm + TOY_R);
    s12 = (f12 * f22 * TOY_S2 + r.k * qm) / (1.0 - f11 * f22);
    r.var_e = (2.0 * f11 * f12 * s12 + f12 * f12 * TOY_S2 + n11) / (1.0 - f11 * f11);
    r.mean_e = -(1.0 - r.k) * TOY_U / r.k;
    return r;
}

/* Fly the toy for n cycles; stats of e after the last update. */
static void toy_fly(cov_core *c, int n, double *mean, double var_src[5], double *var_tot)
{
    const double qm = (1.0 - TOY_A * TOY_A) * TOY_S2;
    const double phi[4] = {1.0, 0.0, 0.0, TOY_A};
    const double gamma[4] = {sqrt(TOY_Q), 0.0, 0.0, sqrt(qm)};
    const int noise_mat[2] = {0, 1};
    const double u[2] = {TOY_U, 0.0};
    const double m0[2] = {0.0, 0.0};
    const double M[4] = {sqrt(TOY_P0), 0.0, 0.0, sqrt(TOY_S2)};
    const double pf0[1] = {TOY_P0};
    const double T[2] = {1.0, 0.0};
    const double h_t[2] = {1.0, 1.0}, h[1] = {1.0}, phi_f[1] = {1.0}, q_f[1] = {TOY_Q};
    const double G[3] = {0.0, 0.0, 1.0};
    int k;
    TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_init(c, 2, 1, 2, 3));
    TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_start(c, m0, M, 2, pf0));
    TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_set_T(c, T, 2));
    for (k = 0; k < n; ++k) {
        TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_truth_step(c, phi, 2, gamma, 2, 2, noise_mat, u));
        TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_time_update(c, phi_f, 1, q_f));
        TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_measure(c, h_t, h, NULL, TOY_R, TOY_R, 2));
    }
    TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_stats(c, G, 3, 1, mean, var_src, var_tot, NULL));
}

static void test_toy_steady_state_matches_the_closed_form(void)
{
    cov_core c;
    double mean, var_src[5], var_tot;
    const toy_ref r = toy_closed_form();
    toy_fly(&c, 3000, &mean, var_src, &var_tot);
    /* the filter's own covariance after the update: (1 - K) P^- */
    TEST_ASSERT_DOUBLE_WITHIN(1e-9 * r.p_minus, (1.0 - r.k) * r.p_minus, cov_core_filter_cov(&c)[0]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9 * r.var_e, r.var_e, var_tot);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9 * fabs(r.mean_e), r.mean_e, mean);
    TEST_ASSERT_TRUE(cov_core_mean(&c)[2] == mean);   /* y is e itself */
    /* the filter is suboptimal: its own 1-sigma is below the true error's */
    TEST_ASSERT_TRUE(cov_core_filter_cov(&c)[0] < var_tot);
    cov_core_free(&c);
}

static void test_toy_contributions_add_up_to_the_total(void)
{
    cov_core c;
    double mean, var_src[5], var_tot, sum = 0.0;
    int s;
    toy_fly(&c, 200, &mean, var_src, &var_tot);
    for (s = 0; s < 5; ++s) {
        TEST_ASSERT_TRUE(var_src[s] >= 0.0);
        sum += var_src[s];
    }
    TEST_ASSERT_DOUBLE_WITHIN(1e-12 * var_tot, var_tot, sum);
    /* the initial x1 is forgotten, the three noises stay */
    TEST_ASSERT_TRUE(var_src[0] < 1e-12 * var_tot);
    TEST_ASSERT_TRUE(var_src[2] > 0.01 * var_tot && var_src[3] > 0.01 * var_tot &&
                     var_src[4] > 0.01 * var_tot);
    cov_core_free(&c);
}

/* A given gain equal to the filter's optimal one gives the same result. */
static void test_toy_given_gain_equals_the_cores_own(void)
{
    cov_core a, b;
    const double phi[4] = {1.0, 0.0, 0.0, TOY_A}, gamma[4] = {2.0, 0.0, 0.0, 1.0};
    const int nm[2] = {0, 1};
    const double u[2] = {0.0, 0.0}, m0[2] = {1.0, 2.0}, M[4] = {3.0, 0.0, 0.0, 1.0};
    const double pf0[1] = {9.0}, T[2] = {1.0, 0.0}, h_t[2] = {1.0, 1.0}, h[1] = {1.0};
    const double one[1] = {1.0}, q[1] = {4.0}, G[3] = {0.0, 0.0, 1.0};
    double ma, mb, sa[5], sb[5], ta, tb;
    int k, s;
    TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_init(&a, 2, 1, 2, 3));
    TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_init(&b, 2, 1, 2, 3));
    TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_start(&a, m0, M, 2, pf0));
    TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_start(&b, m0, M, 2, pf0));
    TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_set_T(&a, T, 2));
    TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_set_T(&b, T, 2));
    for (k = 0; k < 20; ++k) {
        double kg[1];
        TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_truth_step(&a, phi, 2, gamma, 2, 2, nm, u));
        TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_truth_step(&b, phi, 2, gamma, 2, 2, nm, u));
        TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_time_update(&a, one, 1, q));
        TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_time_update(&b, one, 1, q));
        kg[0] = cov_core_filter_cov(&b)[0] / (cov_core_filter_cov(&b)[0] + TOY_R);
        TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_measure(&a, h_t, h, NULL, TOY_R, TOY_R, 2));
        TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_measure(&b, h_t, h, kg, TOY_R, TOY_R, 2));
    }
    TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_stats(&a, G, 3, 1, &ma, sa, &ta, NULL));
    TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_stats(&b, G, 3, 1, &mb, sb, &tb, NULL));
    TEST_ASSERT_DOUBLE_WITHIN(1e-12 * fabs(ma), ma, mb);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12 * ta, ta, tb);
    for (s = 0; s < 5; ++s) {
        TEST_ASSERT_DOUBLE_WITHIN(1e-12 * ta, sa[s], sb[s]);
    }
    cov_core_free(&a);
    cov_core_free(&b);
}

static void test_core_refuses_bad_arguments(void)
{
    cov_core c;
    const double z[4] = {0.0, 0.0, 0.0, 0.0}, one[4] = {1.0, 0.0, 0.0, 1.0};
    const int bad_nm[1] = {3};
    double m, v[4], t;
    TEST_ASSERT_EQUAL_INT(COV_ERR_ARG, cov_core_init(NULL, 2, 1, 0, 1));
    TEST_ASSERT_EQUAL_INT(COV_ERR_ARG, cov_core_init(&c, 0, 1, 0, 1));
    TEST_ASSERT_EQUAL_INT(COV_ERR_ARG, cov_core_init(&c, 2, 0, 0, 1));
    TEST_ASSERT_EQUAL_INT(COV_ERR_ARG, cov_core_init(&c, COV_MAX_NX + 1, 1, 0, 1));
    TEST_ASSERT_EQUAL_INT(COV_ERR_ARG, cov_core_init(&c, 2, COV_MAX_NF + 1, 0, 1));
    TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_init(&c, 2, 1, 1, 1));
    TEST_ASSERT_EQUAL_INT(COV_ERR_ARG, cov_core_start(&c, NULL, one, 1, z));
    TEST_ASSERT_EQUAL_INT(COV_ERR_ARG, cov_core_start(&c, z, NULL, 1, z));
    TEST_ASSERT_EQUAL_INT(COV_ERR_ARG, cov_core_start(&c, z, one, 0, z));
    TEST_ASSERT_EQUAL_INT(COV_OK, cov_core_start(&c, z, one, 1, one));
    TEST_ASSERT_EQUAL_INT(COV_ERR_ARG, cov_core_truth_step(&c, NULL, 2, NULL, 0, 0, NULL, z));
    TEST_ASSERT_EQUAL_INT(COV_ERR_ARG, cov_core_truth_step(&c, one, 1, NULL, 0, 0, NULL, z));
    TEST_ASSERT_EQUAL_INT(COV_ERR_ARG, cov_core_truth_step(&c, one, 2, one, 1, 1, bad_nm, z));
    TEST_ASSERT_EQUAL_INT(COV_ERR_ARG, cov_core_truth_step(&c, one, 2, NULL, 1, 1, bad_nm, z));
    TEST_ASSERT_EQUAL_INT(COV_ERR_ARG, cov_core_time_update(&c, NULL, 1, z));
    TEST_ASSERT_EQUAL_INT(COV_ERR_ARG, cov_core_time_update(&c, one, 0, z));
    TEST_ASSERT_EQUAL_INT(COV_ERR_ARG, cov_core_measure(&c, one, one, NULL, 1.0, 1.0, 1));
    TEST_ASSERT_EQUAL_INT(COV_ERR_ARG, cov_core_measure(&c, one, one, NULL, 1.0, -1.0, 0));
    TEST_ASSERT_EQUAL_INT(COV_ERR_NUMERIC, cov_core_measure(&c, one, z, NULL, 0.0, 1.0, 0));
    TEST_ASSERT_EQUAL_INT(COV_ERR_ARG, cov_core_set_T(&c, one, 1));
    TEST_ASSERT_EQUAL_INT(COV_ERR_ARG, cov_core_stats(&c, one, 3, 0, &m, v, &t, NULL));
    TEST_ASSERT_EQUAL_INT(COV_ERR_ARG, cov_core_stats(&c, one, 2, 1, &m, v, &t, NULL));
    TEST_ASSERT_TRUE(cov_core_column(&c, 1) == NULL);
    cov_core_free(&c);
}

/* ---- The real mission ---------------------------------------------------- */

static sim_scenario sc;

static void load(const char *const *sets, size_t n_sets)
{
    char err[512];
    int rc = scenario_load_with(RANDOM_SCN, sets, n_sets, &sc, err, sizeof err);
    if (rc != SCN_OK) {
        TEST_FAIL_MESSAGE(err);
    }
}

/* Every design, every state, every cycle: the sum of the contributions
 * equals the directly propagated total.  Tolerance 1e-10 relative: the two
 * differ by rounding only, amplified where the contributions cancel (the
 * measurement updates shrink the position variance 1e3-fold); measured
 * 8.8e-12 (filters) and 2.4e-13 (unaided INS) over these 300 s, 9.3e-12 at
 * the end of the 1500-s mission. */
static void test_mission_contributions_add_up_to_the_total(void)
{
    static const char *const sets[] = {"duration_s=300", "jamming[0].start_s=150",
                                       "jamming[0].end_s=200"};
    cov_run_cfg cfg;
    cov_result res;
    char err[512];
    double worst = 0.0, worst_none = 0.0;
    size_t k, s, i;
    int d;
    load(sets, 3);
    memset(&cfg, 0, sizeof cfg);
    cfg.sc = &sc;
    cfg.lin = IGI_LIN_LEGACY;
    cfg.design_on[0] = cfg.design_on[1] = cfg.design_on[2] = 1;
    cfg.quiet = 1;
    TEST_ASSERT_EQUAL_INT_MESSAGE(MIS_OK, cov_run(&cfg, &res, err, sizeof err), err);
    TEST_ASSERT_EQUAL_UINT(60, res.k);
    TEST_ASSERT_TRUE(res.n_src > 50);
    TEST_ASSERT_TRUE(res.max_abs_estimate == 0.0);   /* the nominal stays at 0 */
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        const cov_design_out *o = &res.d[d];
        for (k = 0; k < res.k; ++k) {
            for (i = 0; i < o->n; ++i) {
                double sum = 0.0, tot = o->var_total[k * o->n + i];
                for (s = 0; s < res.n_src; ++s) {
                    const double v = o->var_src[(k * res.n_src + s) * o->n + i];
                    TEST_ASSERT_TRUE(v >= 0.0);
                    sum += v;
                }
                TEST_ASSERT_TRUE(tot > 0.0);
                worst = fmax(worst, fabs(sum - tot) / tot);
            }
        }
    }
    TEST_ASSERT_TRUE(worst <= 1e-10);
    /* the unaided INS's too */
    for (k = 0; k < res.k; ++k) {
        for (i = 0; i < COV_N_NONE; ++i) {
            double sum = 0.0, tot = res.none_var_total[k * COV_N_NONE + i];
            for (s = 0; s < res.n_src; ++s) {
                sum += res.none_var_src[(k * res.n_src + s) * COV_N_NONE + i];
            }
            worst_none = fmax(worst_none, fabs(sum - tot) / tot);
        }
    }
    (void)printf("contributions vs total: worst relative difference %.3g (filters), %.3g "
                 "(unaided INS)\n", worst, worst_none);
    TEST_ASSERT_TRUE(worst_none <= 1e-10);
    cov_result_free(&res);
}

/* The firmware filters flown, as igi-sim flies them, on the noise-free
 * realization x0 (truth noise off, measurements noise-free): the error of
 * each state after each cycle's update into err [K][3][17]. */
static size_t fly_realization(const double x0[TS_COUNT], igi_linearization lin, double *err_out,
                              size_t k_max)
{
    static mis_designs ds;
    static truth_model tm;
    mission_path p;
    truth_params tp;
    igi_nav_state nav0;
    meas_cfg mcfg;
    char err[512];
    double max_dt, nav_d[6], next_cycle_t = sc.meas_interval_s, next_select_t;
    double jam_s[SIM_MAX_JAM], jam_e[SIM_MAX_JAM];
    int ids[MIS_N_SATS], d;
    size_t k, row = 0, j;
    memset(&ds, 0, sizeof ds);
    TEST_ASSERT_EQUAL_INT_MESSAGE(MIS_OK, mission_path_make(&p, &sc, err, sizeof err), err);
    truth_default_params(&tp);
    tp.k1_ps = sc.k1_ps;
    tp.k2_ps2 = sc.k2_ps2;
    tp.k3_ps3 = sc.k3_ps3;
    tp.derive_nav_x0 = 0;
    tp.noise_on = 0;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_init_state(&tm, sc.sources, &tp, &p.traj[0], 1u, x0));
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        ds.d[d].on = 1;
    }
    TEST_ASSERT_EQUAL_INT(MIS_OK, mis_designs_configure(&ds, &sc, lin, 0.0, &max_dt, err,
                                                        sizeof err));
    {
        const double *x = truth_state(&tm);
        const sim_traj_sample *s0 = &p.traj[0];
        const double n0[6] = {s0->lat_rad + x[TS_DLAT], s0->lon_rad + x[TS_DLON],
                              s0->alt_ft + x[TS_DH], s0->v_enu_fps[0] + x[TS_DVE],
                              s0->v_enu_fps[1] + x[TS_DVN], s0->v_enu_fps[2] + x[TS_DVZ]};
        TEST_ASSERT_TRUE(mis_nav_state_of(s0->t_s, n0, s0->wander_rad, &nav0));
    }
    TEST_ASSERT_EQUAL_INT(MIS_OK, mis_designs_start(&ds, &nav0, err, sizeof err));
    meas_default_cfg(&mcfg);
    mcfg.sigma_pr_ft = sc.sigma_pr_ft;
    mcfg.sigma_rr_fps = sc.sigma_prr_fps;
    mcfg.noise_on = 0;
    for (j = 0; j < sc.n_jam; ++j) {
        jam_s[j] = sc.jam[j].start_s;
        jam_e[j] = sc.jam[j].end_s;
    }
    {
        double gdop;
        const sim_traj_sample *s0 = &p.traj[0];
        TEST_ASSERT_EQUAL_INT(0, constellation_select(&p.cons, s0->t_s, s0->lat_rad, s0->lon_rad,
                                                      s0->alt_ft, ids, &gdop));
    }
    next_select_t = sc.reselect_interval_s;
    for (k = 1; k < p.n_samples; ++k) {
        const sim_traj_sample *prev = &p.traj[k - 1], *s = &p.traj[k];
        const double *x;
        igi_ins_sample in;
        int jammed;
        TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_step(&tm, prev, s));
        x = truth_state(&tm);
        nav_d[0] = s->lat_rad + x[TS_DLAT];
        nav_d[1] = s->lon_rad + x[TS_DLON];
        nav_d[2] = s->alt_ft + x[TS_DH];
        nav_d[3] = s->v_enu_fps[0] + x[TS_DVE];
        nav_d[4] = s->v_enu_fps[1] + x[TS_DVN];
        nav_d[5] = s->v_enu_fps[2] + x[TS_DVZ];
        TEST_ASSERT_TRUE(mis_ins_sample_of(prev, s, nav_d, &in));
        TEST_ASSERT_EQUAL_INT(MIS_OK, mis_designs_ins(&ds, &in, nav_d, s->t_s, err, sizeof err));
        jammed = meas_is_jammed(s->t_s, jam_s, jam_e, sc.n_jam);
        if (s->t_s + MIS_TIME_TOL_S < next_cycle_t) {
            continue;
        }
        if (s->t_s + MIS_TIME_TOL_S >= next_select_t) {
            double gdop;
            TEST_ASSERT_EQUAL_INT(0, constellation_select(&p.cons, s->t_s, s->lat_rad,
                                                          s->lon_rad, s->alt_ft, ids, &gdop));
            next_select_t += sc.reselect_interval_s;
        }
        TEST_ASSERT_EQUAL_INT(MIS_OK, mis_designs_time_update(&ds, s->t_s, err, sizeof err));
        if (!jammed) {
            sim_meas meas[MEAS_PER_EPOCH];
            sim_rng rng;
            size_t n_meas = 0;
            rng_seed(&rng, 1u);
            TEST_ASSERT_EQUAL_INT(MEAS_OK, meas_generate(&p.cons, &mcfg, s, x, ids, MIS_N_SATS, 0,
                                                         &rng, meas, MEAS_PER_EPOCH, &n_meas));
            for (j = 0; j < n_meas; ++j) {
                TEST_ASSERT_EQUAL_INT(MIS_OK, mis_designs_measurement(&ds, &meas[j], s->t_s, err,
                                                                      sizeof err));
            }
        }
        TEST_ASSERT_TRUE(row < k_max);
        for (d = 0; d < MIS_N_DESIGNS; ++d) {
            igi_filter_estimate est;
            double tv[IGI_FILTER_MAX_STATES], extra;
            TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&ds.d[d].f, &est));
            mis_filter_truth(d, s, x, truth_baro_error(&tm, s, NULL), tv, &extra);
            for (j = 0; j < ds.d[d].n; ++j) {
                err_out[(row * MIS_N_DESIGNS + (size_t)d) * IGI_FILTER_MAX_STATES + j] =
                    (double)est.x[j] - tv[j];
            }
        }
        ++row;
        next_cycle_t += sc.meas_interval_s;
    }
    mission_path_free(&p);
    return row;
}

/* The engine's error of one realization (its mean and initial-value
 * columns) against the firmware filters flown on it: what the linear
 * analysis leaves out (the filters' F at the INS-indicated instead of the
 * true state, the measurements' second-order terms) grows with the
 * errors; at a tenth of each source's 1-sigma it is below 1e-3 of each
 * state's largest error over the run. */
static double check_realization(igi_linearization lin, double amp)
{
    /* DZf and DZz, the only values not drawn, at 0: x0 = sum d_s M_s, so
     * every error scales with amp */
    static const char *const sets[] = {"duration_s=300", "jamming[0].start_s=150",
                                       "jamming[0].end_s=200",
                                       "error_sources.DZf.x0_deg_hr=0",
                                       "error_sources.DZz.x0_deg_hr_g=0"};
    static double flown[70 * MIS_N_DESIGNS * IGI_FILTER_MAX_STATES];
    static double M[TS_COUNT][TS_COUNT];
    static tl_ctx tl;
    double m0[TS_COUNT], x0[TS_COUNT], draw[2 * TS_COUNT + 2];
    int drawn_state[TS_COUNT], n_drawn = 0, j, d;
    budget_source src[2 * TS_COUNT + 2];
    size_t n_src, s, k, i, rows;
    cov_run_cfg cfg;
    cov_result res;
    char err[512];
    double worst = 0.0;
    mission_path p;
    load(sets, 5);
    TEST_ASSERT_EQUAL_INT_MESSAGE(MIS_OK, mission_path_make(&p, &sc, err, sizeof err), err);
    TEST_ASSERT_EQUAL_INT_MESSAGE(0, tl_init(&tl, &sc, p.traj, p.n_samples, err, sizeof err),
                                  err);
    TEST_ASSERT_EQUAL_INT(0, tl_initial(&tl, m0, M, &n_drawn, drawn_state));
    n_src = budget_sources(&tl, src, 2 * TS_COUNT + 2);
    /* d_s: +-amp alternating over the initial-value sources */
    for (i = 0; i < TS_COUNT; ++i) {
        TEST_ASSERT_TRUE(m0[i] == 0.0);
    }
    memcpy(x0, m0, sizeof x0);
    for (s = 0; s < n_src; ++s) {
        draw[s] = 0.0;
        if (src[s].kind != SRC_K_INITIAL) {
            continue;
        }
        draw[s] = (s % 2 == 0) ? amp : -amp;
        for (j = 0; j < n_drawn && drawn_state[j] != src[s].state; ++j) {
        }
        TEST_ASSERT_TRUE(j < n_drawn);
        for (i = 0; i < TS_COUNT; ++i) {
            x0[i] += draw[s] * M[i][j];
        }
    }
    tl_free(&tl);
    mission_path_free(&p);
    rows = fly_realization(x0, lin, flown, 70);
    memset(&cfg, 0, sizeof cfg);
    cfg.sc = &sc;
    cfg.lin = lin;
    cfg.design_on[0] = cfg.design_on[1] = cfg.design_on[2] = 1;
    cfg.quiet = 1;
    cfg.draw = draw;
    TEST_ASSERT_EQUAL_INT_MESSAGE(MIS_OK, cov_run(&cfg, &res, err, sizeof err), err);
    TEST_ASSERT_EQUAL_UINT(rows, res.k);
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        const cov_design_out *o = &res.d[d];
        for (i = 0; i < o->n; ++i) {
            double scale = 0.0, dmax = 0.0;
            for (k = 0; k < rows; ++k) {
                const double f = flown[(k * MIS_N_DESIGNS + (size_t)d) * IGI_FILTER_MAX_STATES + i];
                scale = fmax(scale, fabs(f));
                dmax = fmax(dmax, fabs(o->real_err[k * o->n + i] - f));
            }
            TEST_ASSERT_TRUE(scale > 0.0);
            worst = fmax(worst, dmax / scale);
        }
    }
    (void)printf("realization at %g sigma vs the flown filters (%s): worst %.3g of each "
                 "state's range\n", amp, lin == IGI_LIN_LEGACY ? "legacy" : "best_estimate",
                 worst);
    cov_result_free(&res);
    return worst;
}

/* The residual is the flown filters' second-order part: at 1/100 of each
 * source's 1-sigma it is below 1e-2 of each state's range (measured 7.7e-3
 * legacy, 1.6e-3 best estimate; the float build: below 5e-2 at 4/100), and it halves
 * (relative to the errors, which scale with the amplitude) when the
 * amplitude halves -- a first-order mistake in the chain would not. */
#if IGI_REAL_IS_FLOAT
/* The float filters' own rounding is ~4e-3 of the ranges at 1/200 sigma,
 * the order of the best-estimate filter's second-order part: the float
 * build checks the bound at a larger amplitude, not the halving. */
#define REAL_AMP 0.04
#define REAL_TOL 5e-2
#define REAL_HALVING 0
#else
#define REAL_AMP 0.01
#define REAL_TOL 1e-2
#define REAL_HALVING 1
#endif

static void check_realization_first_order(igi_linearization lin)
{
    const double w1 = check_realization(lin, REAL_AMP);
    TEST_ASSERT_TRUE(w1 <= REAL_TOL);
    if (REAL_HALVING) {
        const double w2 = check_realization(lin, 0.5 * REAL_AMP);
        TEST_ASSERT_TRUE(w2 <= 0.65 * w1);
    }
}

static void test_realization_equals_the_flown_filters_legacy(void)
{
    check_realization_first_order(IGI_LIN_LEGACY);
}

static void test_realization_equals_the_flown_filters_best_estimate(void)
{
    check_realization_first_order(IGI_LIN_BEST_ESTIMATE);
}

static void test_run_refuses_bad_configurations(void)
{
    static const char *const sets[] = {"duration_s=30", "jamming[0].start_s=10",
                                       "jamming[0].end_s=20", "gps.elevation_mask_deg=85"};
    cov_run_cfg cfg;
    cov_result res;
    char err[512];
    memset(&cfg, 0, sizeof cfg);
    TEST_ASSERT_EQUAL_INT(MIS_ERR_RUN, cov_run(NULL, &res, err, sizeof err));
    TEST_ASSERT_EQUAL_INT(MIS_ERR_RUN, cov_run(&cfg, &res, err, sizeof err));
    load(sets, 3);
    cfg.sc = &sc;
    cfg.lin = IGI_LIN_LEGACY;
    cfg.quiet = 1;
    TEST_ASSERT_EQUAL_INT(MIS_ERR_RUN, cov_run(&cfg, &res, err, sizeof err));   /* no design */
    TEST_ASSERT_NOT_NULL(strstr(err, "no design"));
    load(sets, 4);
    cfg.design_on[0] = 1;
    TEST_ASSERT_EQUAL_INT_MESSAGE(MIS_ERR_SCENARIO, cov_run(&cfg, &res, err, sizeof err), err);
    TEST_ASSERT_NOT_NULL(strstr(err, "f4_mission_random.yaml:"));
    TEST_ASSERT_NOT_NULL(strstr(err, "elevation mask"));
    cov_result_free(&res);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_toy_steady_state_matches_the_closed_form);
    RUN_TEST(test_toy_contributions_add_up_to_the_total);
    RUN_TEST(test_toy_given_gain_equals_the_cores_own);
    RUN_TEST(test_core_refuses_bad_arguments);
    RUN_TEST(test_mission_contributions_add_up_to_the_total);
    RUN_TEST(test_realization_equals_the_flown_filters_legacy);
    RUN_TEST(test_realization_equals_the_flown_filters_best_estimate);
    RUN_TEST(test_run_refuses_bad_configurations);
    return UNITY_END();
}
