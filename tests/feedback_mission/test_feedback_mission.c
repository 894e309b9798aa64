/*
 * test_feedback_mission.c -- the closed loop of igi-sim (mission_opts
 * feedback_groups, mission_feedback.h) on the report's F-4 mission, best
 * estimate linearization, designs A, B, C and D on one truth realization.
 *
 * Open loop, the corrected navigation solution of a design is INS - xhat =
 * truth + x - xhat; closed loop it is truth + (x - c) - xhat'.  With a
 * linear filter both are the same (xhat = c + xhat'); what differs is
 * second order: the filter's F, H and Q are evaluated at INS states the
 * open-loop INS error apart (up to 6,100 ft horizontally, 1,300 ft in
 * altitude at the start), so each product of an error with the state's
 * relative displacement, |x| * |x| / R ~ 6,100^2 / 2.09e7 ft = 1.8 ft.
 * Tolerances (docs/feedback.md, "igi-sim"):
 *   horizontal position 9 ft (5 times that 1.8 ft; measured 0.14 ft where
 *   GPS is measured, up to 4.9 ft in the 425-s outage, where the
 *   difference grows with the free propagation);
 *   horizontal velocity 0.05 ft/s (expected |dv| |dr| / R = 5 ft/s * 3e-4
 *   plus the Schuler rate 1.24e-3 /s times 1.8 ft: 4e-3 ft/s; measured up
 *   to 0.018 ft/s in the outage), both over the whole mission;
 *   altitude 10 ft and vertical velocity 0.1 ft/s where GPS is measured
 *   (before the jamming, and from ten cycles after it: a few of the
 *   vertical loop's 1/k1 = 33 s; measured up to 3.3 ft, 0.033 ft/s).
 *   Inside the outage the vertical channel is not compared:
 *   the filter models e_po (A), e_seff (C) and dtru as Markov processes
 *   whose estimate decays, whereas a fed-back correction is a constant the
 *   caller holds, a first-order model difference of beta c T (measured up to
 *   209 ft in A's altitude at the end of the outage).
 * Design D (its own tolerances, TOL_D_*): its baro measurement predicts
 * e_po + h e_hsf - dh with h the INS altitude, which the closed loop moves
 * by the fed-back c_dh (1,300 ft at the start): with D's e_hsf estimate of
 * 0.03 the two loops' predictions differ by 0.03 x 1,300 = 39 ft, first
 * order in the estimate and the correction, every cycle, jamming included.
 * Tolerances about 2.5 times the measured differences (horizontal 81 ft,
 * 0.49 ft/s, mostly in the outage; where measured altitude 6.6 ft, vertical
 * 0.065 ft/s): 200 ft, 1.2 ft/s, 16 ft, 0.16 ft/s; the exchanged attitude
 * axes (771 ft, 3.5 ft/s) still break them.
 * Negative controls: the attitude's east and north components exchanged in
 * the mapping break every design's tolerances; C's scale factor applied as
 * a bias breaks C's altitude only; the wrong sign doubles the INS error,
 * which the filter refuses at the next cycle.
 */
#include "unity.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "mission.h"
#include "mission_feedback.h"
#include "mission_record.h"
#include "scenario.h"

#define MISSION IGI_SOURCE_DIR "/tools/scenarios/f4_mission.yaml"
#define MAX_REC 1000          /* cycle records (two per 5-s cycle) */
#define RECOVERY_S 50.0       /* ten cycles after the jamming */

/* tolerances (see the head comment) */
#define TOL_POS_H_FT 9.0
#define TOL_VEL_H_FPS 0.05
#define TOL_ALT_FT 10.0
#define TOL_VZ_FPS 0.1
#define TOL_D_POS_H_FT 200.0
#define TOL_D_VEL_H_FPS 1.2
#define TOL_D_ALT_FT 16.0
#define TOL_D_VZ_FPS 0.16

enum { E_LON, E_LAT, E_H, E_VE, E_VN, E_VZ, N_ERR };

typedef struct nav_err_log {
    size_t n;
    double t_s[MAX_REC];
    double e[MIS_N_DESIGNS][MAX_REC][N_ERR];  /* true - estimate, ft and ft/s */
    double ins_h_ft[MIS_N_DESIGNS][MAX_REC];  /* |horizontal INS error| (truth of dlon, dlat) */
    int overflow;
} nav_err_log;

static nav_err_log open_log, closed_log;
static sim_scenario sc;
static char err[1024];

void setUp(void)
{
    err[0] = '\0';
}

void tearDown(void)
{
}

/* The corrected navigation solution's error of every design, per record. */
static int log_cycle(void *ctx, const mis_cycle_rec *r, char *e, size_t elen)
{
    nav_err_log *lg = ctx;
    double fe, fn;
    int d;
    (void)e;
    (void)elen;
    if (lg->n >= MAX_REC) {
        lg->overflow = 1;
        return MIS_OK;
    }
    mis_pos_ft_factors(r->s, &fe, &fn);
    lg->t_s[lg->n] = r->s->t_s;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        const mis_design_rec *dr = &r->d[d];
        double *row = lg->e[d][lg->n];
        const igi_real *x = dr->est->x;
        row[E_LON] = (dr->tv[IGI_ST_DLON] - (double)x[IGI_ST_DLON]) * fe;
        row[E_LAT] = (dr->tv[IGI_ST_DLAT] - (double)x[IGI_ST_DLAT]) * fn;
        row[E_H] = dr->tv[IGI_ST_DH] - (double)x[IGI_ST_DH];
        row[E_VE] = dr->tv[IGI_ST_DVE] - (double)x[IGI_ST_DVE];
        row[E_VN] = dr->tv[IGI_ST_DVN] - (double)x[IGI_ST_DVN];
        row[E_VZ] = dr->tv[IGI_ST_DVZ] - (double)x[IGI_ST_DVZ];
        lg->ins_h_ft[d][lg->n] = hypot(dr->tv[IGI_ST_DLON] * fe, dr->tv[IGI_ST_DLAT] * fn);
    }
    lg->n++;
    return MIS_OK;
}

static void fly(nav_err_log *lg, uint32_t groups, int fault)
{
    mission_opts o;
    mis_consumer c;
    int d;
    TEST_ASSERT_EQUAL_INT_MESSAGE(SCN_OK, scenario_load(MISSION, &sc, err, sizeof err), err);
    mission_default_opts(&o);
    o.quiet = 1;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        o.run_design[d] = 1;
    }
    o.has_linearization = 1;
    o.linearization = IGI_LIN_BEST_ESTIMATE;
    o.feedback_groups = groups;
    o.feedback_fault = fault;
    memset(&c, 0, sizeof c);
    memset(lg, 0, sizeof *lg);
    c.ctx = lg;
    c.cycle = log_cycle;
    o.consumers = &c;
    o.n_consumers = 1;
    TEST_ASSERT_EQUAL_INT_MESSAGE(MIS_OK, mission_run(&sc, &o, NULL, err, sizeof err), err);
    TEST_ASSERT_EQUAL_INT(0, lg->overflow);
    TEST_ASSERT_TRUE(lg->n > 500);
}

/* 1 where GPS is measured: before the jamming, or RECOVERY_S after it. */
static int measured(double t_s)
{
    size_t j;
    for (j = 0; j < sc.n_jam; ++j) {
        if (t_s >= sc.jam[j].start_s && t_s < sc.jam[j].end_s + RECOVERY_S) {
            return 0;
        }
    }
    return 1;
}

/* Largest open/closed differences of design d: [0] horizontal position,
 * [1] horizontal velocity (whole mission), [2] altitude, [3] vertical
 * velocity (where GPS is measured). */
static void max_diff(int d, double m[4])
{
    size_t k;
    memset(m, 0, 4 * sizeof m[0]);
    TEST_ASSERT_EQUAL_INT((int)open_log.n, (int)closed_log.n);
    for (k = 0; k < open_log.n; ++k) {
        const double *a = open_log.e[d][k], *b = closed_log.e[d][k];
        TEST_ASSERT_EQUAL_DOUBLE(open_log.t_s[k], closed_log.t_s[k]);
        m[0] = fmax(m[0], hypot(a[E_LON] - b[E_LON], a[E_LAT] - b[E_LAT]));
        m[1] = fmax(m[1], hypot(a[E_VE] - b[E_VE], a[E_VN] - b[E_VN]));
        if (measured(open_log.t_s[k])) {
            m[2] = fmax(m[2], fabs(a[E_H] - b[E_H]));
            m[3] = fmax(m[3], fabs(a[E_VZ] - b[E_VZ]));
        }
    }
}

/* Design d's tolerances: A, B, C's, or D's (head comment). */
static void tolerances(int d, double tol[4])
{
    const int is_d = d == MIS_DESIGN_D;
    tol[0] = is_d ? TOL_D_POS_H_FT : TOL_POS_H_FT;
    tol[1] = is_d ? TOL_D_VEL_H_FPS : TOL_VEL_H_FPS;
    tol[2] = is_d ? TOL_D_ALT_FT : TOL_ALT_FT;
    tol[3] = is_d ? TOL_D_VZ_FPS : TOL_VZ_FPS;
}

static int within(int d, const double m[4])
{
    double tol[4];
    tolerances(d, tol);
    return m[0] <= tol[0] && m[1] <= tol[1] && m[2] <= tol[2] && m[3] <= tol[3];
}

static void test_closed_loop_navigation_equals_open_loop_for_designs_a_b_c_d(void)
{
    int d;
    fly(&open_log, 0u, MIS_FB_FAULT_NONE);
    fly(&closed_log, IGI_FB_ALL, MIS_FB_FAULT_NONE);
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        double m[4], tol[4];
        max_diff(d, m);
        tolerances(d, tol);
        (void)printf("design %s: closed - open, max: horizontal %.3g ft, %.3g ft/s; "
                     "where measured: altitude %.3g ft, vertical %.3g ft/s\n",
                     mis_design_letter(d), m[0], m[1], m[2], m[3]);
        TEST_ASSERT_DOUBLE_WITHIN(tol[0], 0.0, m[0]);
        TEST_ASSERT_DOUBLE_WITHIN(tol[1], 0.0, m[1]);
        TEST_ASSERT_DOUBLE_WITHIN(tol[2], 0.0, m[2]);
        TEST_ASSERT_DOUBLE_WITHIN(tol[3], 0.0, m[3]);
    }
}

/* The corrections are applied: after the first cycles the closed loop's INS
 * error stays at the estimation error's size (measured 700 ft at most, in
 * the outage), the free INS's grows (measured 12,000 ft). */
static void test_closed_loop_ins_error_stays_at_the_estimation_error(void)
{
    double open_max = 0.0, closed_max = 0.0;
    size_t k;
    int d;
    fly(&open_log, 0u, MIS_FB_FAULT_NONE);
    fly(&closed_log, IGI_FB_ALL, MIS_FB_FAULT_NONE);
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        for (k = 0; k < open_log.n; ++k) {
            if (open_log.t_s[k] >= 30.0) {
                open_max = fmax(open_max, open_log.ins_h_ft[d][k]);
                closed_max = fmax(closed_max, closed_log.ins_h_ft[d][k]);
            }
        }
    }
    (void)printf("horizontal INS error after 30 s: open loop %.4g ft, closed loop %.4g ft\n",
                 open_max, closed_max);
    TEST_ASSERT_TRUE(open_max > 5000.0);
    TEST_ASSERT_TRUE(closed_max < 1000.0);
}

/* Fly with fault; *caught[d] = 1 where design d breaks a tolerance. */
static void fly_faulty(int fault, const char *what, int caught[MIS_N_DESIGNS])
{
    int d;
    fly(&closed_log, IGI_FB_ALL, fault);
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        double m[4];
        max_diff(d, m);
        (void)printf("%s, design %s: horizontal %.3g ft, %.3g ft/s; altitude %.3g ft, "
                     "vertical %.3g ft/s\n",
                     what, mis_design_letter(d), m[0], m[1], m[2], m[3]);
        caught[d] = !within(d, m);
    }
}

static void test_negative_control_attitude_axes_exchanged_is_detected_in_every_design(void)
{
    int caught[MIS_N_DESIGNS];
    fly(&open_log, 0u, MIS_FB_FAULT_NONE);
    fly_faulty(MIS_FB_FAULT_SWAP_EPS, "eps_e, eps_n exchanged", caught);
    TEST_ASSERT_EQUAL_INT(1, caught[MIS_DESIGN_A]);
    TEST_ASSERT_EQUAL_INT(1, caught[MIS_DESIGN_B]);
    TEST_ASSERT_EQUAL_INT(1, caught[MIS_DESIGN_C]);
    TEST_ASSERT_EQUAL_INT(1, caught[MIS_DESIGN_D]);
}

/* C's scale factor applied as a bias: only C's altitude is wrong. */
static void test_negative_control_scale_factor_as_bias_is_detected_in_design_c_only(void)
{
    int caught[MIS_N_DESIGNS];
    fly(&open_log, 0u, MIS_FB_FAULT_NONE);
    fly_faulty(MIS_FB_FAULT_SEFF_BIAS, "C's e_seff as a bias", caught);
    TEST_ASSERT_EQUAL_INT(0, caught[MIS_DESIGN_A]);
    TEST_ASSERT_EQUAL_INT(0, caught[MIS_DESIGN_B]);
    TEST_ASSERT_EQUAL_INT(1, caught[MIS_DESIGN_C]);
    TEST_ASSERT_EQUAL_INT(0, caught[MIS_DESIGN_D]);
}

/* The wrong sign doubles the INS error at every reset: the filter refuses
 * the first measurement after it (innovation outside the envelope). */
static void test_negative_control_wrong_sign_makes_the_filter_refuse_the_next_cycle(void)
{
    mission_opts o;
    TEST_ASSERT_EQUAL_INT_MESSAGE(SCN_OK, scenario_load(MISSION, &sc, err, sizeof err), err);
    mission_default_opts(&o);
    o.quiet = 1;
    o.run_design[MIS_DESIGN_A] = 1;
    o.has_linearization = 1;
    o.linearization = IGI_LIN_BEST_ESTIMATE;
    o.feedback_groups = IGI_FB_ALL;
    o.feedback_fault = MIS_FB_FAULT_SIGN;
    TEST_ASSERT_EQUAL_INT(MIS_ERR_RUN, mission_run(&sc, &o, NULL, err, sizeof err));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, "at t = 10 s: IGI_ERR_ENVELOPE"), err);
}

/* mission_run refuses groups outside IGI_FB_ALL and the filter input
 * stream with feedback (each design has its own inputs). */
static void test_feedback_usage_errors(void)
{
    mission_opts o;
    TEST_ASSERT_EQUAL_INT_MESSAGE(SCN_OK, scenario_load(MISSION, &sc, err, sizeof err), err);
    mission_default_opts(&o);
    o.quiet = 1;
    o.run_design[MIS_DESIGN_A] = 1;
    o.feedback_groups = IGI_FB_ALL + 1u;
    TEST_ASSERT_EQUAL_INT(MIS_ERR_USAGE, mission_run(&sc, &o, NULL, err, sizeof err));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, "IGI_FB_ALL"), err);
    o.feedback_groups = IGI_FB_POSITION;
    o.dump_inputs_path = "unused.txt";
    TEST_ASSERT_EQUAL_INT(MIS_ERR_USAGE, mission_run(&sc, &o, NULL, err, sizeof err));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, "--dump-inputs does not go with --feedback"), err);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_closed_loop_navigation_equals_open_loop_for_designs_a_b_c_d);
    RUN_TEST(test_closed_loop_ins_error_stays_at_the_estimation_error);
    RUN_TEST(test_negative_control_attitude_axes_exchanged_is_detected_in_every_design);
    RUN_TEST(test_negative_control_scale_factor_as_bias_is_detected_in_design_c_only);
    RUN_TEST(test_negative_control_wrong_sign_makes_the_filter_refuse_the_next_cycle);
    RUN_TEST(test_feedback_usage_errors);
    return UNITY_END();
}
