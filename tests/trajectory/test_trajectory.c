/*
 * test_trajectory.c -- host_sim/trajectory.c: the flight path is kinematically
 * consistent (position is the integral of velocity, specific force is the
 * acceleration minus gravity plus the frame terms, dv_plat is the integral of
 * the platform specific force, the wander angle and platform rate follow the
 * wander-azimuth mechanization), the maneuvers do what they say, and the
 * default F-4 mission hits the key points of Section 2.4 / docs/spec/trajectory.md.
 */
#include "unity.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "geodesy.h"
#include "scenario.h"
#include "sim_types.h"
#include "trajectory.h"

#define MISSION IGI_SOURCE_DIR "/tools/scenarios/f4_mission.yaml"
#define MAX_SAMPLES 160000

static sim_scenario base, sc;
static sim_traj_sample samples[MAX_SAMPLES];
static size_t n_samples;
static char err[1024];

void setUp(void)
{
    err[0] = '\0';
    if (base.duration_s <= 0.0) {
        int rc = scenario_load(MISSION, &base, err, sizeof err);
        TEST_ASSERT_EQUAL_INT_MESSAGE(SCN_OK, rc, err);
    }
    memcpy(&sc, &base, sizeof sc);
}

void tearDown(void)
{
}

static sim_maneuver man(sim_maneuver_kind kind)
{
    sim_maneuver m;
    memset(&m, 0, sizeof m);
    m.kind = kind;
    m.line = 1;
    return m;
}

/* Fly these maneuvers (copied into sc) for duration_s. */
static void plan(const sim_maneuver *legs, size_t n, double duration_s)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        sc.maneuvers[i] = legs[i];
    }
    sc.n_maneuvers = n;
    sc.duration_s = duration_s;
}

/* One maneuver flown for 60 s must stop with an envelope error naming where. */
static void expect_envelope_error(const sim_maneuver *m0, const char *where)
{
    size_t count = 0;
    plan(m0, 1u, 60.0);
    TEST_ASSERT_EQUAL_INT_MESSAGE(TRAJ_ERR_ENVELOPE,
                                  traj_generate(&sc, samples, MAX_SAMPLES, &count, err,
                                                sizeof err),
                                  err);
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, where), err);
}

static void generate(void)
{
    int rc = traj_generate(&sc, samples, MAX_SAMPLES, &n_samples, err, sizeof err);
    TEST_ASSERT_EQUAL_INT_MESSAGE(TRAJ_OK, rc, err);
    TEST_ASSERT_EQUAL_UINT((unsigned)traj_sample_count(&sc), (unsigned)n_samples);
}

/* Local north/east/up displacement from sample a to b (midpoint radii). */
static void displacement(const sim_traj_sample *a, const sim_traj_sample *b, double d[3])
{
    double rm, rn;
    double lat = 0.5 * (a->lat_rad + b->lat_rad), h = 0.5 * (a->alt_ft + b->alt_ft);
    geo_radii(lat, &rm, &rn);
    d[0] = (b->lon_rad - a->lon_rad) * (rn + h) * cos(lat);
    d[1] = (b->lat_rad - a->lat_rad) * (rm + h);
    d[2] = b->alt_ft - a->alt_ft;
}

/* (2 Omega_ie + omega_en) x v and gravity, computed here independently. */
static void frame_terms(const sim_traj_sample *s, double cor[3], double *g)
{
    double rm, rn;
    const double *v = s->v_enu_fps;
    double cl = cos(s->lat_rad), sl = sin(s->lat_rad), h = s->alt_ft;
    double w[3];
    geo_radii(s->lat_rad, &rm, &rn);
    w[0] = -v[1] / (rm + h);
    w[1] = 2.0 * SIM_OMEGA_E * cl + v[0] / (rn + h);
    w[2] = 2.0 * SIM_OMEGA_E * sl + v[0] * sl / cl / (rn + h);
    cor[0] = w[1] * v[2] - w[2] * v[1];
    cor[1] = w[2] * v[0] - w[0] * v[2];
    cor[2] = w[0] * v[1] - w[1] * v[0];
    *g = geo_gravity_fps2(s->lat_rad, s->alt_ft);
}

/* ---- Kinematic consistency on the default mission ----------------------- */

static void test_position_is_the_integral_of_velocity(void)
{
    size_t k;
    double worst = 0.0, sum[3] = {0.0, 0.0, 0.0}, total[3] = {0.0, 0.0, 0.0};
    double dt;
    generate();
    dt = samples[1].t_s - samples[0].t_s;
    for (k = 1; k < n_samples; ++k) {
        double d[3];
        int i;
        displacement(&samples[k - 1], &samples[k], d);
        for (i = 0; i < 3; ++i) {
            double trap = 0.5 * dt * (samples[k - 1].v_enu_fps[i] + samples[k].v_enu_fps[i]);
            double e = d[i] - trap;
            if (fabs(e) > worst) {
                worst = fabs(e);
            }
            sum[i] += trap;
            total[i] += d[i];
        }
    }
    printf("position vs trapezoid of velocity: worst step %.4f ft, mission drift "
           "E %.3f N %.3f U %.4f ft\n",
           worst, total[0] - sum[0], total[1] - sum[1], total[2] - sum[2]);
    /* Trapezoid error per 0.1-s step <= dt^3/12 max|jerk|; jerk <= g (n' + n phi')
     * ~ 32 (4 + 4 * 1.6) ~ 350 ft/s^3 in the roll-ins -> 0.03 ft; 0.05 ft allowed. */
    TEST_ASSERT_DOUBLE_WITHIN(0.05, 0.0, worst);
    /* Over the mission the step errors cancel (they integrate the jerk): 1 ft in
     * 250 n.mi. of flight. */
    TEST_ASSERT_DOUBLE_WITHIN(1.0, 0.0, total[0] - sum[0]);
    TEST_ASSERT_DOUBLE_WITHIN(1.0, 0.0, total[1] - sum[1]);
    TEST_ASSERT_DOUBLE_WITHIN(1.0, 0.0, total[2] - sum[2]);
}

/* Specific force against the finite-difference acceleration, at 100 Hz so
 * that the central difference is accurate (error dt^2/6 |v'''|). */
static void test_specific_force_is_acceleration_minus_gravity_plus_frame_terms(void)
{
    traj_state ts;
    sim_traj_sample w[3];
    double worst = 0.0, worst_noframe = 0.0, t_worst = 0.0, dt;
    size_t k = 0, skipped = 0;
    size_t man_prev[3] = {0, 0, 0};
    int sub_prev[3] = {0, 0, 0};
    int rc;
    sc.traj_rate_hz = 100.0;
    dt = 0.01;
    TEST_ASSERT_EQUAL_INT(TRAJ_OK, traj_init(&ts, &sc, err, sizeof err));
    while ((rc = traj_next(&ts, &w[k % 3], err, sizeof err)) == TRAJ_OK) {
        man_prev[k % 3] = ts.man;
        sub_prev[k % 3] = ts.sub;
        if (k >= 2) {
            const sim_traj_sample *a = &w[(k - 2) % 3], *m = &w[(k - 1) % 3], *b = &w[k % 3];
            double cor[3], g, e = 0.0, e0 = 0.0;
            int i;
            /* a maneuver switch puts a corner in the jerk: skip those samples */
            if (man_prev[k % 3] != man_prev[(k - 2) % 3] || sub_prev[k % 3] != sub_prev[(k - 2) % 3]) {
                skipped++;
            } else {
                frame_terms(m, cor, &g);
                for (i = 0; i < 3; ++i) {
                    double acc = (b->v_enu_fps[i] - a->v_enu_fps[i]) / (2.0 * dt);
                    double f = acc + cor[i] + (i == 2 ? g : 0.0);
                    double f0 = acc + (i == 2 ? g : 0.0);
                    e = fmax(e, fabs(f - m->fsp_enu_fps2[i]));
                    e0 = fmax(e0, fabs(f0 - m->fsp_enu_fps2[i]));
                }
                if (e > worst) {
                    worst = e;
                    t_worst = m->t_s;
                }
                worst_noframe = fmax(worst_noframe, e0);
            }
        }
        k++;
    }
    TEST_ASSERT_EQUAL_INT_MESSAGE(TRAJ_END, rc, err);
    printf("specific force vs finite difference (100 Hz): worst %.4f ft/s^2 at t = %.2f s "
           "(%lu samples at maneuver switches skipped); without the frame terms %.4f\n",
           worst, t_worst, (unsigned long)skipped, worst_noframe);
    /* dt^2/6 |v'''| with |v'''| up to ~2000 ft/s^4 in the fastest roll-ins
     * gives 0.03 ft/s^2; 0.05 allowed.  The Coriolis and transport terms are
     * ~0.15 ft/s^2 at 819 ft/s: leaving them out must fail the same check. */
    TEST_ASSERT_DOUBLE_WITHIN(0.05, 0.0, worst);
    TEST_ASSERT_TRUE(worst_noframe > 0.1);
}

static void test_dv_plat_is_the_integral_of_platform_specific_force(void)
{
    traj_state ts;
    sim_traj_sample prev, cur;
    double worst = 0.0, sum_dv[3] = {0.0, 0.0, 0.0}, sum_trap[3] = {0.0, 0.0, 0.0};
    const double dt = 0.01;
    size_t k = 0;
    int rc, i;
    sc.traj_rate_hz = 100.0;
    TEST_ASSERT_EQUAL_INT(TRAJ_OK, traj_init(&ts, &sc, err, sizeof err));
    memset(&prev, 0, sizeof prev);
    while ((rc = traj_next(&ts, &cur, err, sizeof err)) == TRAJ_OK) {
        if (k == 0) {
            for (i = 0; i < 3; ++i) {
                TEST_ASSERT_DOUBLE_WITHIN(0.0, 0.0, cur.dv_plat_fps[i]);
            }
        } else {
            for (i = 0; i < 3; ++i) {
                double trap = 0.5 * dt * (prev.fsp_plat_fps2[i] + cur.fsp_plat_fps2[i]);
                worst = fmax(worst, fabs(cur.dv_plat_fps[i] - trap));
                sum_dv[i] += cur.dv_plat_fps[i];
                sum_trap[i] += trap;
            }
        }
        prev = cur;
        k++;
    }
    TEST_ASSERT_EQUAL_INT_MESSAGE(TRAJ_END, rc, err);
    printf("dv_plat vs trapezoid of fsp_plat (100 Hz): worst %.2e ft/s per step; mission "
           "sums differ by %.2e %.2e %.2e ft/s\n",
           worst, sum_dv[0] - sum_trap[0], sum_dv[1] - sum_trap[1], sum_dv[2] - sum_trap[2]);
    /* The specific force is continuous but its rate steps when a load-factor
     * command reverses (up to 2 x 4 g/s): the trapezoid then misses up to
     * dt^2/8 x 260 ft/s^3 = 3e-3 ft/s in that step; 5e-3 allowed.  Elsewhere
     * dt^3/12 |f''| < 1e-4. */
    TEST_ASSERT_DOUBLE_WITHIN(5e-3, 0.0, worst);
    for (i = 0; i < 3; ++i) {
        TEST_ASSERT_DOUBLE_WITHIN(0.05, sum_trap[i], sum_dv[i]);
    }
}

static void test_wander_angle_and_platform_rate_follow_wander_azimuth(void)
{
    size_t k;
    double worst_alpha = 0.0, worst_w = 0.0, dt;
    generate();
    dt = samples[1].t_s - samples[0].t_s;
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 0.0, samples[0].wander_rad);
    for (k = 1; k + 1 < n_samples; ++k) {
        const sim_traj_sample *s = &samples[k];
        double rm, rn, rho_z, ca = cos(s->wander_rad), sa = sin(s->wander_rad);
        double oe, on, wx, wy, e;
        geo_radii(s->lat_rad, &rm, &rn);
        rho_z = s->v_enu_fps[0] * tan(s->lat_rad) / (rn + s->alt_ft);
        /* alpha' = -rho_z: the platform is not slewed about the vertical by rho_z */
        e = (samples[k + 1].wander_rad - samples[k - 1].wander_rad) / (2.0 * dt) + rho_z;
        worst_alpha = fmax(worst_alpha, fabs(e));
        /* rate = rho + Omega, vertical Omega_z only, in platform axes */
        oe = -s->v_enu_fps[1] / (rm + s->alt_ft);
        on = s->v_enu_fps[0] / (rn + s->alt_ft) + SIM_OMEGA_E * cos(s->lat_rad);
        wx = ca * oe + sa * on;
        wy = -sa * oe + ca * on;
        worst_w = fmax(worst_w, fabs(wx - s->w_plat_rps[0]));
        worst_w = fmax(worst_w, fabs(wy - s->w_plat_rps[1]));
        worst_w = fmax(worst_w, fabs(SIM_OMEGA_E * sin(s->lat_rad) - s->w_plat_rps[2]));
        /* platform-axis specific force is the ENU one rotated by alpha */
        TEST_ASSERT_DOUBLE_WITHIN(1e-9, ca * s->fsp_enu_fps2[0] + sa * s->fsp_enu_fps2[1],
                                  s->fsp_plat_fps2[0]);
        TEST_ASSERT_DOUBLE_WITHIN(1e-9, -sa * s->fsp_enu_fps2[0] + ca * s->fsp_enu_fps2[1],
                                  s->fsp_plat_fps2[1]);
    }
    printf("wander: alpha at end %.4f deg; alpha' + rho_z worst %.2e rad/s; platform rate "
           "worst %.2e rad/s\n",
           samples[n_samples - 1].wander_rad / SIM_DEG, worst_alpha, worst_w);
    /* central difference of alpha (rho_z changes by < 1e-6 rad/s^2 even in turns) */
    TEST_ASSERT_DOUBLE_WITHIN(1e-8, 0.0, worst_alpha);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 0.0, worst_w);
    /* alpha stays small (Section 4.3): a few degrees over the mission */
    TEST_ASSERT_TRUE(fabs(samples[n_samples - 1].wander_rad) < 5.0 * SIM_DEG);
}

static void test_streaming_gives_the_same_samples_as_generate(void)
{
    traj_state ts;
    sim_traj_sample s;
    size_t k = 0;
    int rc;
    generate();
    TEST_ASSERT_EQUAL_INT(TRAJ_OK, traj_init(&ts, &sc, err, sizeof err));
    while ((rc = traj_next(&ts, &s, err, sizeof err)) == TRAJ_OK) {
        TEST_ASSERT_TRUE(k < n_samples);
        TEST_ASSERT_EQUAL_MEMORY(&samples[k], &s, sizeof s);
        TEST_ASSERT_DOUBLE_WITHIN(1e-12, (double)k * 0.1, s.t_s);
        k++;
    }
    TEST_ASSERT_EQUAL_INT(TRAJ_END, rc);
    TEST_ASSERT_EQUAL_UINT((unsigned)n_samples, (unsigned)k);
    TEST_ASSERT_EQUAL_UINT(15001u, (unsigned)k);
    /* after the end: still END, output untouched */
    memset(&s, 0x3C, sizeof s);
    TEST_ASSERT_EQUAL_INT(TRAJ_END, traj_next(&ts, &s, err, sizeof err));
    TEST_ASSERT_EQUAL_INT(0x3C, ((unsigned char *)&s)[0]);
}

/* ---- Maneuvers ---------------------------------------------------------- */

static void setup_turn(double bank_deg, double heading_change_deg)
{
    sim_maneuver m0 = man(MAN_STRAIGHT), m1 = man(MAN_TURN), m2 = man(MAN_STRAIGHT);
    m0.until_t_s = 10.0;
    m1.bank_rad = bank_deg * SIM_DEG;
    m1.has_heading_change = 1;
    m1.heading_change_rad = heading_change_deg * SIM_DEG;
    m2.until_t_s = 1000.0;
    {
        const sim_maneuver legs[3] = {m0, m1, m2};
        plan(legs, 3u, 150.0);
    }
}

static void test_level_coordinated_turn_has_load_factor_one_over_cos_bank(void)
{
    size_t k, steady = 0;
    double worst_n = 0.0, worst_h = 0.0, worst_rate = 0.0, t_bank = -1.0;
    setup_turn(60.0, 720.0);
    sc.duration_s = 220.0;
    generate();
    for (k = 1; k + 1 < n_samples; ++k) {
        const sim_traj_sample *s = &samples[k];
        double phi = s->bank_rad;
        if (t_bank < 0.0 && fabs(phi - 60.0 * SIM_DEG) < 0.01 * SIM_DEG) {
            t_bank = s->t_s;
        }
        /* steady: at bank, 10 s after reaching it (the altitude loop has settled) */
        if (t_bank >= 0.0 && s->t_s > t_bank + 10.0 && fabs(phi - 60.0 * SIM_DEG) < 0.01 * SIM_DEG) {
            double cor[3], g;
            double dpsi = remainder(samples[k + 1].heading_rad - samples[k - 1].heading_rad,
                                    2.0 * SIM_PI) / 0.2;
            frame_terms(s, cor, &g);
            /* In a steady level turn the point-mass force has magnitude exactly
             * g/cos(phi); the true specific force adds (2 Omega + omega) x v, so
             * by the triangle inequality |n - 1/cos phi| <= |frame terms|/g. */
            worst_n = fmax(worst_n, fabs(traj_load_factor_g(s) - 1.0 / cos(phi)) -
                                        sqrt(cor[0] * cor[0] + cor[1] * cor[1] + cor[2] * cor[2]) / g);
            worst_h = fmax(worst_h, fabs(s->alt_ft - sc.alt0_ft));
            /* turn rate g tan(phi) / V */
            worst_rate = fmax(worst_rate, fabs(dpsi / (g * tan(phi) / s->speed_fps) - 1.0));
            steady++;
        }
    }
    printf("level turn at 60 deg: %lu steady samples, |n - 1/cos| - |frame|/g <= %.2e g, |dh| <= %.2f ft, "
           "turn-rate error %.2e\n",
           (unsigned long)steady, worst_n, worst_h, worst_rate);
    TEST_ASSERT_TRUE(steady > 1500u);    /* two circles of ~92 s at steady bank */
    /* 1e-4 g for the altitude hold's residual flight-path corrections */
    TEST_ASSERT_TRUE(worst_n <= 1e-4);
    TEST_ASSERT_DOUBLE_WITHIN(5.0, 0.0, worst_h);
    /* central difference of heading over 0.2 s: the turn rate is constant */
    TEST_ASSERT_DOUBLE_WITHIN(2e-3, 0.0, worst_rate);
    /* ends on the heading it started with, two circles later */
    TEST_ASSERT_DOUBLE_WITHIN(0.5 * SIM_DEG, 90.0 * SIM_DEG, samples[n_samples - 1].heading_rad);
}

static void test_turn_by_load_factor_banks_to_acos_of_inverse(void)
{
    size_t k;
    double peak_bank = 0.0, peak_n = 0.0, n_mid;
    setup_turn(acos(1.0 / 3.0) / SIM_DEG, 180.0);   /* what the parser makes of load_factor: 3 */
    generate();
    for (k = 0; k < n_samples; ++k) {
        peak_bank = fmax(peak_bank, samples[k].bank_rad);
        peak_n = fmax(peak_n, traj_load_factor_g(&samples[k]));
    }
    n_mid = traj_load_factor_g(&samples[(size_t)(10.0 + 8.0) * 10u]);   /* mid-turn */
    printf("turn at load factor 3: bank %.3f deg, mid-turn n %.4f g, peak n %.4f g\n",
           peak_bank / SIM_DEG, n_mid, peak_n);
    TEST_ASSERT_DOUBLE_WITHIN(0.05 * SIM_DEG, 70.53 * SIM_DEG, peak_bank);
    /* frame terms: 0.005 g (see the level turn) */
    TEST_ASSERT_DOUBLE_WITHIN(0.005, 3.0, n_mid);
    /* the roll-in does not overshoot the load factor (bank-rate / g-onset coupling) */
    TEST_ASSERT_TRUE(peak_n < 3.0 + 0.02);
    TEST_ASSERT_DOUBLE_WITHIN(1.0 * SIM_DEG, 270.0 * SIM_DEG, samples[n_samples - 1].heading_rad);
}

static void test_figure_eight_ends_near_its_entry_point_and_heading(void)
{
    sim_maneuver m0 = man(MAN_STRAIGHT), m1 = man(MAN_FIGURE_EIGHT), m2 = man(MAN_STRAIGHT);
    traj_state ts;
    sim_traj_sample s, entry, exit_s;
    double d[3], radius, along, cross;
    int rc, got_entry = 0, got_exit = 0;
    m0.until_t_s = 10.0;
    m1.bank_rad = 60.0 * SIM_DEG;
    m1.direction = 1;
    m2.until_t_s = 1000.0;
    {
        const sim_maneuver legs[3] = {m0, m1, m2};
        plan(legs, 3u, 230.0);
    }
    memset(&entry, 0, sizeof entry);
    memset(&exit_s, 0, sizeof exit_s);
    TEST_ASSERT_EQUAL_INT(TRAJ_OK, traj_init(&ts, &sc, err, sizeof err));
    while ((rc = traj_next(&ts, &s, err, sizeof err)) == TRAJ_OK) {
        if (!got_entry && ts.man == 1) {
            entry = s;
            got_entry = 1;
        }
        if (!got_exit && ts.man == 2) {
            exit_s = s;
            got_exit = 1;
        }
    }
    TEST_ASSERT_EQUAL_INT(TRAJ_END, rc);
    TEST_ASSERT_TRUE(got_entry && got_exit);
    displacement(&entry, &exit_s, d);
    radius = entry.speed_fps * entry.speed_fps / (SIM_G_FPS2 * tan(60.0 * SIM_DEG));
    along = d[0] * sin(entry.heading_rad) + d[1] * cos(entry.heading_rad);
    cross = d[0] * cos(entry.heading_rad) - d[1] * sin(entry.heading_rad);
    printf("figure eight (60 deg, radius %.0f ft): %.1f s; exit - entry: along %.0f ft, "
           "cross %.0f ft, up %.2f ft, heading %.3f deg\n",
           radius, exit_s.t_s - entry.t_s, along, cross, d[2],
           (exit_s.heading_rad - entry.heading_rad) / SIM_DEG);
    {
        /* Two closed circles would end exactly at the entry.  The roll-in,
         * the reversal and the roll-out take time flown nearly straight, so the
         * exit is ahead of the entry by about v * (T8 - 4 pi / psi'), psi' the
         * steady turn rate; sideways the two circles cancel. */
        double rate = SIM_G_FPS2 * tan(60.0 * SIM_DEG) / entry.speed_fps;
        double ahead = entry.speed_fps * (exit_s.t_s - entry.t_s - 4.0 * SIM_PI / rate);
        printf("  predicted along-track offset v (T8 - 4 pi/rate) = %.0f ft\n", ahead);
        TEST_ASSERT_DOUBLE_WITHIN(0.01 * radius, 0.0, cross);
        TEST_ASSERT_DOUBLE_WITHIN(0.2 * ahead, ahead, along);
        TEST_ASSERT_TRUE(along < 0.35 * radius);
    }
    TEST_ASSERT_DOUBLE_WITHIN(10.0, 0.0, d[2]);
    /* heading: back to the entry heading (the last turn completes within the
     * 1-deg tolerance; the heading hold then settles it) */
    TEST_ASSERT_DOUBLE_WITHIN(sc.autopilot.heading_tol_rad, entry.heading_rad,
                              exit_s.heading_rad);
    TEST_ASSERT_DOUBLE_WITHIN(0.05 * SIM_DEG, entry.heading_rad, s.heading_rad);
}

static void test_dive_holds_its_flight_path_angle_and_levels_at_the_target(void)
{
    sim_maneuver m0 = man(MAN_STRAIGHT), m1 = man(MAN_DIVE), m2 = man(MAN_STRAIGHT);
    size_t k;
    double min_gamma = 0.0, min_h = 1e9;
    m0.until_t_s = 5.0;
    m1.fpa_rad = -20.0 * SIM_DEG;
    m1.has_alt = 1;
    m1.alt_ft = 10000.0;
    m2.until_t_s = 1000.0;
    {
        const sim_maneuver legs[3] = {m0, m1, m2};
        plan(legs, 3u, 150.0);
    }
    generate();
    for (k = 0; k < n_samples; ++k) {
        min_gamma = fmin(min_gamma, samples[k].pitch_rad);
        min_h = fmin(min_h, samples[k].alt_ft);
    }
    printf("dive -20 deg to 10000 ft: min gamma %.3f deg, min h %.1f ft, end h %.1f ft\n",
           min_gamma / SIM_DEG, min_h, samples[n_samples - 1].alt_ft);
    /* the flight-path limit is approached from inside, without overshoot beyond 0.5 deg */
    TEST_ASSERT_DOUBLE_WITHIN(0.5 * SIM_DEG, -20.0 * SIM_DEG, min_gamma);
    TEST_ASSERT_DOUBLE_WITHIN(2.0, 10000.0, samples[n_samples - 1].alt_ft);
    TEST_ASSERT_TRUE(min_h > 10000.0 - 300.0);
}

static void test_pull_up_reaches_its_load_factor_and_flight_path(void)
{
    sim_maneuver m0 = man(MAN_STRAIGHT), m1 = man(MAN_PULL), m2 = man(MAN_CLIMB);
    size_t k;
    double peak_n = 0.0, peak_gamma = 0.0;
    m0.until_t_s = 5.0;
    m1.load_factor = 4.0;
    m1.fpa_rad = 25.0 * SIM_DEG;
    m2.fpa_rad = 25.0 * SIM_DEG;
    m2.has_alt = 1;
    m2.alt_ft = 40000.0;
    {
        const sim_maneuver legs[3] = {m0, m1, m2};
        plan(legs, 3u, 30.0);
    }
    generate();
    for (k = 0; k < n_samples; ++k) {
        peak_n = fmax(peak_n, traj_load_factor_g(&samples[k]));
        peak_gamma = fmax(peak_gamma, samples[k].pitch_rad);
    }
    printf("pull-up 4 g to 25 deg: peak n %.3f g, peak gamma %.2f deg\n", peak_n,
           peak_gamma / SIM_DEG);
    TEST_ASSERT_DOUBLE_WITHIN(0.05, 4.0, peak_n);
    TEST_ASSERT_DOUBLE_WITHIN(1.0 * SIM_DEG, 25.0 * SIM_DEG, peak_gamma);
    TEST_ASSERT_DOUBLE_WITHIN(0.5 * SIM_DEG, 25.0 * SIM_DEG, samples[n_samples - 1].pitch_rad);
}

static void test_speed_change_keeps_to_its_rate_limit(void)
{
    sim_maneuver m0 = man(MAN_SPEED_CHANGE), m1 = man(MAN_STRAIGHT);
    size_t k;
    double worst_rate = 0.0;
    m0.has_speed = 1;
    m0.speed_fps = 600.0;
    m0.has_accel = 1;
    m0.accel_fps2 = 5.0;
    m1.until_t_s = 1000.0;
    {
        const sim_maneuver legs[2] = {m0, m1};
        plan(legs, 2u, 120.0);
    }
    generate();
    for (k = 1; k < n_samples; ++k) {
        worst_rate = fmax(worst_rate, fabs(samples[k].speed_fps - samples[k - 1].speed_fps) / 0.1);
    }
    TEST_ASSERT_TRUE(worst_rate <= 5.0 + 1e-9);
    TEST_ASSERT_TRUE(worst_rate > 4.9);
    TEST_ASSERT_DOUBLE_WITHIN(0.5, 600.0, samples[n_samples - 1].speed_fps);
    TEST_ASSERT_DOUBLE_WITHIN(5.0, sc.alt0_ft, samples[n_samples - 1].alt_ft);
}

static void test_zigzag_reverses_heading_about_its_base(void)
{
    sim_maneuver m0 = man(MAN_ZIGZAG), m1 = man(MAN_STRAIGHT);
    size_t k;
    double hmin = 1e9, hmax = -1e9;
    int reversals = 0, last_sign = 0;
    m0.amplitude_rad = 30.0 * SIM_DEG;
    m0.swings = 4;
    m0.direction = 1;
    m0.bank_rad = 60.0 * SIM_DEG;
    m1.until_t_s = 1000.0;
    {
        const sim_maneuver legs[2] = {m0, m1};
        plan(legs, 2u, 120.0);
    }
    generate();
    for (k = 0; k < n_samples; ++k) {
        double h = samples[k].heading_rad / SIM_DEG;
        int sign = samples[k].bank_rad > 5.0 * SIM_DEG ? 1 : (samples[k].bank_rad < -5.0 * SIM_DEG ? -1 : 0);
        hmin = fmin(hmin, h);
        hmax = fmax(hmax, h);
        if (sign != 0 && sign != last_sign) {
            reversals++;
            last_sign = sign;
        }
    }
    printf("zigzag +-30 deg, 4 swings: heading %.2f .. %.2f deg, %d bank reversals\n", hmin,
           hmax, reversals);
    /* heading swings to 60 and 120 (heading hold overshoots < 1 deg), back to 90 */
    TEST_ASSERT_DOUBLE_WITHIN(1.0, 60.0, hmin);
    TEST_ASSERT_DOUBLE_WITHIN(1.0, 120.0, hmax);
    TEST_ASSERT_EQUAL_INT(5, reversals);     /* R, L, R, L, then R back to base */
    TEST_ASSERT_DOUBLE_WITHIN(0.5 * SIM_DEG, 90.0 * SIM_DEG, samples[n_samples - 1].heading_rad);
}

/* ---- The default mission's key points (Section 2.4, docs/spec/trajectory.md) ------ */

static double alt_at(double t_s)
{
    size_t k = (size_t)floor(t_s * 10.0 + 0.5);
    return samples[k].alt_ft;
}

static void test_default_mission_hits_the_key_points(void)
{
    size_t k, k_bottom = 0, k_top = 0, k_peak_n = 0;
    double bank_max = 0.0, bank_max_zz = 0.0, peak_n = 0.0, second_n = 0.0;
    double top = -1e9, bottom = 1e9, south_dev = 0.0;
    generate();
    for (k = 0; k < n_samples; ++k) {
        const sim_traj_sample *s = &samples[k];
        double n = traj_load_factor_g(s);
        bank_max = fmax(bank_max, fabs(s->bank_rad));
        if (s->t_s > 420.0 && s->t_s < 575.0) {
            bank_max_zz = fmax(bank_max_zz, fabs(s->bank_rad));
        }
        if (n > peak_n) {
            peak_n = n;
            k_peak_n = k;
        }
        if (s->alt_ft > top) {
            top = s->alt_ft;
            k_top = k;
        }
        if (s->t_s > 700.0 && s->t_s < 850.0 && s->alt_ft < bottom) {
            bottom = s->alt_ft;
        }
        if (s->t_s >= 900.0 && s->t_s <= 1100.0) {
            south_dev = fmax(south_dev, fabs(s->heading_rad - SIM_PI));
        }
    }
    for (k = 7000; k < 8500; ++k) {     /* the dive reaches its bottom (within 50 ft) */
        if (samples[k].alt_ft < bottom + 50.0) {
            k_bottom = k;
            break;
        }
    }
    for (k = 0; k < n_samples; ++k) {
        if (fabs(samples[k].t_s - samples[k_peak_n].t_s) > 10.0) {
            second_n = fmax(second_n, traj_load_factor_g(&samples[k]));
        }
    }
    printf("\nDefault F-4 mission, key points as built (tools/scenarios/f4_mission.yaml)\n");
    printf("  %-48s %10s %12s\n", "point", "built", "report");
    printf("  %-48s %10.0f %12s\n", "altitude at 0 s (ft)", alt_at(0.0), "23,335");
    printf("  %-48s %10.0f %12s\n", "altitude at 300 s, end of cruise (ft)", alt_at(300.0),
           "23,335");
    printf("  %-48s %10.0f %12s\n", "altitude at 400 s, after the figure eight (ft)",
           alt_at(400.0), "10,000");
    printf("  %-48s %10.0f %12s\n", "altitude at 685 s, jamming starts (ft)", alt_at(685.0),
           "~19,000");
    printf("  %-48s %10.0f %12s\n", "dive bottom (ft)", bottom, "~4,000");
    printf("  %-48s %10.1f %12s\n", "  reached (within 50 ft) at t (s)", samples[k_bottom].t_s,
           "~750");
    printf("  %-48s %10.0f %12s\n", "dive depth from 685 s (ft)", alt_at(685.0) - bottom,
           "15,000");
    printf("  %-48s %10.0f %12s\n", "altitude at 1110 s, jamming ends (ft)", alt_at(1110.0),
           "highest");
    printf("  %-48s %10.0f %12s\n", "highest altitude of the mission (ft)", top, "");
    printf("  %-48s %10.1f %12s\n", "max |bank| in the zig-zags 420-575 s (deg)",
           bank_max_zz / SIM_DEG, "70");
    printf("  %-48s %10.1f %12s\n", "max |bank| overall (figure eight) (deg)",
           bank_max / SIM_DEG, "~72");
    printf("  %-48s %10.2f %12s\n", "peak load factor (g)", peak_n, "5");
    printf("  %-48s %10.1f %12s\n", "  at t (s)", samples[k_peak_n].t_s, "");
    printf("  %-48s %10.2f %12s\n", "next highest load factor, > 10 s away (g)", second_n,
           "3.3");
    printf("  %-48s %10.1f %12s\n", "max |heading - 180| in 900-1100 s (deg)",
           south_dev / SIM_DEG, "southward");
    printf("  %-48s %10.2f %12s\n", "wander angle at 1500 s (deg)",
           samples[n_samples - 1].wander_rad / SIM_DEG, "small");
    (void)k_top;

    TEST_ASSERT_DOUBLE_WITHIN(0.01, 23335.0, alt_at(0.0));
    TEST_ASSERT_DOUBLE_WITHIN(1.0, 23335.0, alt_at(300.0));      /* level cruise */
    /* Section 4.2: "The vehicle descends to 10,000 feet at 400 sec" (docs/spec/trajectory.md section 1
     * [report]); a figure given to the thousand feet: +-500 ft, half its rounding step. */
    TEST_ASSERT_DOUBLE_WITHIN(500.0, 10000.0, alt_at(400.0));
    /* docs/spec/trajectory.md section 2 [inferred]: altitude at 685 s 18,500 to 19,500 ft. */
    TEST_ASSERT_DOUBLE_WITHIN(500.0, 19000.0, alt_at(685.0));
    /* Section V: the aircraft "dives 15,000 feet" (docs/spec/trajectory.md section 1 [report]), a figure
     * given to the thousand feet: +-500 ft, half its rounding step (was +-1000, which
     * with the two checks around it could not fail on its own). */
    TEST_ASSERT_DOUBLE_WITHIN(500.0, 15000.0, alt_at(685.0) - bottom);
    /* The bottom those two figures put at 19,000 - 15,000 = 4,000 ft, within the
     * rounding of the 15,000 (+-500 ft); independent of the two checks above, which
     * only imply +-1000 ft. */
    TEST_ASSERT_DOUBLE_WITHIN(500.0, 4000.0, bottom);
    TEST_ASSERT_DOUBLE_WITHIN(20.0, 755.0, samples[k_bottom].t_s);
    /* at 1110 s the aircraft is (within 50 ft) at the mission's highest altitude */
    TEST_ASSERT_DOUBLE_WITHIN(50.0, top, alt_at(1110.0));
    TEST_ASSERT_TRUE(top > 23335.0);
    /* 70 deg in the zig-zags; the figure eight's ~72-73 deg (docs/spec/trajectory.md section 2) is the margin */
    TEST_ASSERT_TRUE(bank_max_zz <= 70.0 * SIM_DEG + 1e-9);
    TEST_ASSERT_TRUE(bank_max <= 75.0 * SIM_DEG);
    /* one 5-g pull-up, nothing else near it */
    TEST_ASSERT_DOUBLE_WITHIN(0.1, 5.0, peak_n);
    TEST_ASSERT_TRUE(second_n < 4.5);
    TEST_ASSERT_TRUE(south_dev < 30.0 * SIM_DEG);
}

/* ---- Bad input ---------------------------------------------------------- */

static void test_init_refuses_null_and_bad_rate_leaving_state_untouched(void)
{
    traj_state ts, pattern;
    memset(&ts, 0x77, sizeof ts);
    memcpy(&pattern, &ts, sizeof ts);
    TEST_ASSERT_EQUAL_INT(TRAJ_ERR_ARG, traj_init(NULL, &sc, err, sizeof err));
    TEST_ASSERT_EQUAL_INT(TRAJ_ERR_ARG, traj_init(&ts, NULL, err, sizeof err));
    TEST_ASSERT_EQUAL_INT(TRAJ_ERR_ARG, traj_init(&ts, &sc, NULL, sizeof err));
    TEST_ASSERT_EQUAL_INT(TRAJ_ERR_ARG, traj_init(&ts, &sc, err, 0));
    sc.traj_rate_hz = 0.0;
    TEST_ASSERT_EQUAL_INT(TRAJ_ERR_ARG, traj_init(&ts, &sc, err, sizeof err));
    sc.traj_rate_hz = NAN;
    TEST_ASSERT_EQUAL_INT(TRAJ_ERR_ARG, traj_init(&ts, &sc, err, sizeof err));
    memcpy(&sc, &base, sizeof sc);
    sc.autopilot.substeps = 0;
    TEST_ASSERT_EQUAL_INT(TRAJ_ERR_ARG, traj_init(&ts, &sc, err, sizeof err));
    memcpy(&sc, &base, sizeof sc);
    sc.maneuvers[1].bank_rad = 0.5 * SIM_PI;
    TEST_ASSERT_EQUAL_INT(TRAJ_ERR_ARG, traj_init(&ts, &sc, err, sizeof err));
    TEST_ASSERT_EQUAL_MEMORY(&pattern, &ts, sizeof ts);
    TEST_ASSERT_EQUAL_UINT(0u, (unsigned)traj_sample_count(NULL));
}

static void test_next_refuses_null(void)
{
    traj_state ts;
    sim_traj_sample s;
    TEST_ASSERT_EQUAL_INT(TRAJ_OK, traj_init(&ts, &sc, err, sizeof err));
    TEST_ASSERT_EQUAL_INT(TRAJ_ERR_ARG, traj_next(NULL, &s, err, sizeof err));
    TEST_ASSERT_EQUAL_INT(TRAJ_ERR_ARG, traj_next(&ts, NULL, err, sizeof err));
    TEST_ASSERT_EQUAL_INT(TRAJ_ERR_ARG, traj_next(&ts, &s, NULL, sizeof err));
    TEST_ASSERT_EQUAL_INT(TRAJ_OK, traj_next(&ts, &s, err, sizeof err));
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 0.0, s.t_s);
}

static void test_generate_refuses_a_too_small_buffer_writing_nothing(void)
{
    size_t count = 12345;
    memset(samples, 0x42, 16 * sizeof samples[0]);
    TEST_ASSERT_EQUAL_INT(TRAJ_ERR_SPACE,
                          traj_generate(&sc, samples, 15000u, &count, err, sizeof err));
    TEST_ASSERT_EQUAL_UINT(12345u, (unsigned)count);
    TEST_ASSERT_EQUAL_INT(0x42, ((unsigned char *)samples)[0]);
    TEST_ASSERT_EQUAL_INT(TRAJ_ERR_ARG, traj_generate(NULL, samples, 10u, &count, err, sizeof err));
}

static void test_unreachable_goal_is_reported_with_the_maneuver_line(void)
{
    sim_maneuver m0 = man(MAN_SPEED_CHANGE);
    sim_traj_sample s;
    traj_state ts;
    char expected[128];
    int rc;
    m0.line = 42;
    m0.has_speed = 1;
    m0.speed_fps = 2000.0;
    m0.has_accel = 1;
    m0.accel_fps2 = 0.01;     /* 1181 ft/s at 0.01 ft/s^2: far beyond the 600-s timeout */
    plan(&m0, 1u, 900.0);
    TEST_ASSERT_EQUAL_INT(TRAJ_OK, traj_init(&ts, &sc, err, sizeof err));
    while ((rc = traj_next(&ts, &s, err, sizeof err)) == TRAJ_OK) {
    }
    TEST_ASSERT_EQUAL_INT_MESSAGE(TRAJ_ERR_GOAL, rc, err);
    (void)snprintf(expected, sizeof expected, "%s:42: field 'maneuvers[0]': goal not reached",
                   MISSION);
    TEST_ASSERT_EQUAL_INT_MESSAGE(0, strncmp(err, expected, strlen(expected)), err);
    /* the error sticks */
    TEST_ASSERT_EQUAL_INT(TRAJ_ERR_GOAL, traj_next(&ts, &s, err, sizeof err));
}

static void test_flight_below_minus_1000_ft_is_an_envelope_error(void)
{
    sim_maneuver m0 = man(MAN_PULL);
    m0.line = 7;
    m0.load_factor = -2.0;    /* push over to a 60-deg dive from 2,000 ft: no room to pull out */
    m0.fpa_rad = -60.0 * SIM_DEG;
    sc.alt0_ft = 2000.0;
    expect_envelope_error(&m0, ":7: field 'maneuvers[0]': altitude");
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, "below -1000 ft"), err);
}

static void test_speed_below_100_fps_is_an_envelope_error(void)
{
    sim_maneuver m0 = man(MAN_SPEED_CHANGE);
    m0.line = 9;
    m0.has_speed = 1;
    m0.speed_fps = 50.0;      /* the parser refuses it; built here directly */
    m0.has_accel = 1;
    m0.accel_fps2 = 30.0;
    expect_envelope_error(&m0, ":9: field 'maneuvers[0]': speed");
}

static void test_flight_path_beyond_80_deg_is_an_envelope_error(void)
{
    sim_maneuver m0 = man(MAN_PULL);
    m0.line = 11;
    m0.load_factor = 6.0;
    m0.fpa_rad = 60.0 * SIM_DEG;
    m0.duration_s = 30.0;          /* a 30-s pull at 6 g loops the aircraft */
    expect_envelope_error(&m0, ":11: field 'maneuvers[0]': flight-path angle");
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_position_is_the_integral_of_velocity);
    RUN_TEST(test_specific_force_is_acceleration_minus_gravity_plus_frame_terms);
    RUN_TEST(test_dv_plat_is_the_integral_of_platform_specific_force);
    RUN_TEST(test_wander_angle_and_platform_rate_follow_wander_azimuth);
    RUN_TEST(test_streaming_gives_the_same_samples_as_generate);
    RUN_TEST(test_level_coordinated_turn_has_load_factor_one_over_cos_bank);
    RUN_TEST(test_turn_by_load_factor_banks_to_acos_of_inverse);
    RUN_TEST(test_figure_eight_ends_near_its_entry_point_and_heading);
    RUN_TEST(test_dive_holds_its_flight_path_angle_and_levels_at_the_target);
    RUN_TEST(test_pull_up_reaches_its_load_factor_and_flight_path);
    RUN_TEST(test_speed_change_keeps_to_its_rate_limit);
    RUN_TEST(test_zigzag_reverses_heading_about_its_base);
    RUN_TEST(test_default_mission_hits_the_key_points);
    RUN_TEST(test_init_refuses_null_and_bad_rate_leaving_state_untouched);
    RUN_TEST(test_next_refuses_null);
    RUN_TEST(test_generate_refuses_a_too_small_buffer_writing_nothing);
    RUN_TEST(test_unreachable_goal_is_reported_with_the_maneuver_line);
    RUN_TEST(test_flight_below_minus_1000_ft_is_an_envelope_error);
    RUN_TEST(test_speed_below_100_fps_is_an_envelope_error);
    RUN_TEST(test_flight_path_beyond_80_deg_is_an_envelope_error);
    return UNITY_END();
}
