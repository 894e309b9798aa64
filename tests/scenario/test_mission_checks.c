/*
 * test_mission_checks.c -- the driver's scenario checks (host_sim/mission.c)
 * that need the flight path: a scenario the navigation filter would refuse
 * at run time (igi/filter.h ranges: |lat| <= 89.5 deg, each velocity
 * component, each component of the step's specific force, INS step <=
 * max_dt_s; igi_filter_nav_check / igi_filter_ins_check)
 * is a scenario error "FILE:LINE: field '...'" (MIS_ERR_SCENARIO, exit 2)
 * found before the run; a mission shorter than one trajectory step names
 * duration_s at its own line; two outputs at one path are MIS_ERR_USAGE.
 * Each case is the report's scenario (tools/scenarios/f4_mission.yaml) with
 * fields changed in memory; no output directory unless stated (nothing is
 * written).  Messages are compared exactly up to the field name.
 */
#define _POSIX_C_SOURCE 200809L

#include "unity.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include "mission.h"
#include "scenario.h"
#include "sim_types.h"

#define MISSION IGI_SOURCE_DIR "/tools/scenarios/f4_mission.yaml"

static sim_scenario sc;
static mission_opts opts;
static char err[1024];

void setUp(void)
{
    int rc = scenario_load(MISSION, &sc, err, sizeof err);
    TEST_ASSERT_EQUAL_INT_MESSAGE(SCN_OK, rc, err);
    mission_default_opts(&opts);
    opts.quiet = 1;
    err[0] = '\0';
}

void tearDown(void)
{
}

/* err must start "MISSION:line: field 'field': " and contain fragment. */
static void expect_message(int line, const char *field, const char *fragment)
{
    char prefix[700];
    int lp = snprintf(prefix, sizeof prefix, "%s:%d: field '%s': ", MISSION, line, field);
    TEST_ASSERT_TRUE(lp > 0 && (size_t)lp < sizeof prefix);
    TEST_ASSERT_EQUAL_INT_MESSAGE(0, strncmp(err, prefix, (size_t)lp), err);
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, fragment), err);
}

/* One straight maneuver (the file's first, at its line) for the whole flight. */
static void single_straight_leg(double duration_s)
{
    sc.duration_s = duration_s;
    sc.n_maneuvers = 1;
    sc.maneuvers[0].until_t_s = duration_s;
    sc.n_jam = 0;
}

static void test_flight_past_the_filter_latitude_limit_is_a_scenario_error(void)
{
    /* From 85 N due north at 3000 ft/s: 89.5 deg (4.5 deg = 1.64e6 ft of arc)
     * is passed near t = 548 s, inside the first maneuver. */
    sc.lat0_rad = 85.0 * SIM_DEG;
    sc.heading0_rad = 0.0;
    sc.speed0_fps = 3000.0;
    single_straight_leg(600.0);
    opts.run_design[MIS_DESIGN_A] = 1;
    TEST_ASSERT_EQUAL_INT(MIS_ERR_SCENARIO, mission_run(&sc, &opts, NULL, err, sizeof err));
    expect_message(sc.maneuvers[0].line, "maneuvers[0]", "the true latitude reaches 89.5");
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, "above its upper bound 89.5000 deg"), err);
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, "(navigation filter input lat_rad, "
                                             "igi_filter_ins_check)"), err);
}

static void test_ins_indicated_start_past_the_latitude_limit_is_a_scenario_error(void)
{
    /* True start 85 N; dlat(0) = -eps_e(0) (Eq. 2-15) = +4.6 deg puts the INS-
     * indicated latitude fed to the filter at 89.6 deg. */
    sc.lat0_rad = 85.0 * SIM_DEG;
    sc.sources[TS_EPS_E].x0 = -4.6 * SIM_DEG;
    single_straight_leg(10.0);
    opts.run_design[MIS_DESIGN_B] = 1;
    TEST_ASSERT_EQUAL_INT(MIS_ERR_SCENARIO, mission_run(&sc, &opts, NULL, err, sizeof err));
    expect_message(sc.maneuvers[0].line, "maneuvers[0]",
                   "the INS-indicated latitude reaches 89.6000 deg at t = 0.0 s");
}

static void test_trajectory_step_longer_than_the_filter_accepts_is_a_scenario_error(void)
{
    /* 0.5 Hz: 2-s INS steps, the filter's max_dt_s is 1 s (igi_filter_default_config) */
    sc.traj_rate_hz = 0.5;
    single_straight_leg(60.0);
    opts.run_design[MIS_DESIGN_C] = 1;
    TEST_ASSERT_EQUAL_INT(MIS_ERR_SCENARIO, mission_run(&sc, &opts, NULL, err, sizeof err));
    expect_message(sc.line_rate_hz, "trajectory.rate_hz", "a trajectory step of 2 s");
}

/* The two ranges igi-sim's own copy of the filter's bounds lacked.  The
 * scenario reader keeps a file's speeds <= 3000 ft/s and accelerations <=
 * 200 ft/s^2, so these flights are set in memory (the igi-sim CLI test
 * scenario_cli_filter_ins_velocity reaches the velocity bound through an
 * INS error instead). */
static void test_true_velocity_component_past_the_filter_bound_is_a_scenario_error(void)
{
    /* due east at 10500 ft/s: the east component is 500 ft/s past 10000 */
    sc.heading0_rad = 90.0 * SIM_DEG;
    sc.speed0_fps = 10500.0;
    single_straight_leg(10.0);
    opts.run_design[MIS_DESIGN_A] = 1;
    TEST_ASSERT_EQUAL_INT(MIS_ERR_SCENARIO, mission_run(&sc, &opts, NULL, err, sizeof err));
    expect_message(sc.maneuvers[0].line, "maneuvers[0]",
                   "the true east velocity reaches 10500.0000 ft/s at t = 0.0 s: above its "
                   "upper bound 10000.0000 ft/s (navigation filter input v_enu_fps[0], "
                   "igi_filter_nav_check)");
}

static void test_true_specific_force_past_the_filter_bound_is_a_scenario_error(void)
{
    /* a speed change at up to 2000 ft/s^2 (62 g) due north, the autopilot's
     * lags shortened: the north specific force passes 1608.7 ft/s^2 (50 g)
     * within the first second of the maneuver */
    sc.autopilot.speed_tau_s = 0.5;
    sc.autopilot.accel_tau_s = 0.2;
    sc.heading0_rad = 0.0;
    sc.speed0_fps = 1000.0;
    single_straight_leg(1.0);
    sc.duration_s = 20.0;
    sc.n_maneuvers = 2;
    sc.maneuvers[1] = sc.maneuvers[0];
    sc.maneuvers[1].kind = MAN_SPEED_CHANGE;
    sc.maneuvers[1].speed_fps = 9000.0;
    sc.maneuvers[1].has_speed = 1;
    sc.maneuvers[1].accel_fps2 = 2000.0;
    sc.maneuvers[1].has_accel = 1;
    sc.maneuvers[1].until_t_s = 20.0;
    sc.maneuvers[1].line = sc.maneuvers[0].line + 1;
    opts.run_design[MIS_DESIGN_A] = 1;
    TEST_ASSERT_EQUAL_INT(MIS_ERR_SCENARIO, mission_run(&sc, &opts, NULL, err, sizeof err));
    expect_message(sc.maneuvers[1].line, "maneuvers[1]", "the true north specific force");
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, "dv/dt_s beyond IGI_FILTER_MAX_ABS_FSP_FPS2 "
                                             "1608.7000 ft/s^2"), err);
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, "(navigation filter input dv_enu_fps[1], "
                                             "igi_filter_ins_check)"), err);
}

static void test_same_flight_without_a_filter_is_not_checked_against_its_limits(void)
{
    /* the INS alone has no such input ranges: the 0.5-Hz flight runs */
    sc.traj_rate_hz = 0.5;
    single_straight_leg(60.0);
    TEST_ASSERT_EQUAL_INT_MESSAGE(MIS_OK, mission_run(&sc, &opts, NULL, err, sizeof err), err);
}

static void test_mission_shorter_than_one_step_names_duration_at_its_line(void)
{
    single_straight_leg(0.05);   /* < 0.1 s, one step at 10 Hz: a single sample */
    TEST_ASSERT_EQUAL_INT(MIS_ERR_SCENARIO, mission_run(&sc, &opts, NULL, err, sizeof err));
    expect_message(sc.line_duration, "duration_s", "at least two trajectory samples");
}

static void test_two_outputs_at_one_path_are_a_usage_error_writing_nothing(void)
{
    char out_dir[600], dump[700];
    struct stat st;
    (void)mkdir(MISSION_WORK_DIR, 0777);
    TEST_ASSERT_TRUE(snprintf(out_dir, sizeof out_dir, "%s/dup_out", MISSION_WORK_DIR) <
                     (int)sizeof out_dir);
    TEST_ASSERT_TRUE(snprintf(dump, sizeof dump, "%s/summary.json", out_dir) <
                     (int)sizeof dump);
    (void)rmdir(out_dir);
    TEST_ASSERT_TRUE(stat(out_dir, &st) != 0);
    single_straight_leg(10.0);
    opts.run_design[MIS_DESIGN_A] = 1;
    opts.out_dir = out_dir;
    opts.dump_inputs_path = dump;
    TEST_ASSERT_EQUAL_INT(MIS_ERR_USAGE, mission_run(&sc, &opts, NULL, err, sizeof err));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, "--dump-inputs: output"), err);
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, "is the same file as"), err);
    TEST_ASSERT_TRUE_MESSAGE(stat(out_dir, &st) != 0, "--out created by a refused run");
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_flight_past_the_filter_latitude_limit_is_a_scenario_error);
    RUN_TEST(test_ins_indicated_start_past_the_latitude_limit_is_a_scenario_error);
    RUN_TEST(test_trajectory_step_longer_than_the_filter_accepts_is_a_scenario_error);
    RUN_TEST(test_true_velocity_component_past_the_filter_bound_is_a_scenario_error);
    RUN_TEST(test_true_specific_force_past_the_filter_bound_is_a_scenario_error);
    RUN_TEST(test_same_flight_without_a_filter_is_not_checked_against_its_limits);
    RUN_TEST(test_mission_shorter_than_one_step_names_duration_at_its_line);
    RUN_TEST(test_two_outputs_at_one_path_are_a_usage_error_writing_nothing);
    return UNITY_END();
}
