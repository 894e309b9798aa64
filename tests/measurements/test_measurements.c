/*
 * test_measurements.c -- GPS difference measurements (host_sim/
 * measurements.c): the nonlinear measured-minus-computed values against
 * their linearization z_pr = u.dr + dtu, z_rr = u.dv + dbu + dtru (+ the
 * line-of-sight term), noise statistics, jamming, outputs, bad input.
 */
#include "unity.h"

#include <math.h>
#include <string.h>

#include "constellation.h"
#include "geodesy.h"
#include "measurements.h"
#include "rng.h"
#include "sim_types.h"

static constellation cst;
static meas_cfg mcfg;
static sim_traj_sample smp;
static double x[TS_COUNT];
static sim_meas out[MEAS_PER_EPOCH];
static const int ids4[4] = {9, 12, 16, 23};    /* the best set at t = 0 (test_constellation) */

void setUp(void)
{
    constellation_cfg c;
    constellation_default_cfg(&c);
    TEST_ASSERT_EQUAL_INT(0, constellation_init(&cst, &c));
    meas_default_cfg(&mcfg);
    memset(&smp, 0, sizeof smp);
    smp.t_s = 0.0;
    smp.lat_rad = 42.5 * SIM_DEG;
    smp.lon_rad = -100.0 * SIM_DEG;
    smp.alt_ft = 23335.0;
    smp.v_enu_fps[0] = 800.0;
    smp.v_enu_fps[1] = -150.0;
    smp.v_enu_fps[2] = 30.0;
    memset(x, 0, sizeof x);
}

void tearDown(void)
{
}

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* The INS position errors of the linearization tests: dlat = 2e-5 rad (420 ft),
 * dlon = -3e-5 rad (470 ft), dh = 300 ft; rt the true ECEF position,
 * dr = r_ins - r_true (ECEF). */
static void set_position_error(double rt[3], double dr[3])
{
    double ri[3];
    int i;
    x[TS_DLAT] = 2.0e-5;
    x[TS_DLON] = -3.0e-5;
    x[TS_DH] = 300.0;
    geo_to_ecef(smp.lat_rad, smp.lon_rad, smp.alt_ft, rt);
    geo_to_ecef(smp.lat_rad + x[TS_DLAT], smp.lon_rad + x[TS_DLON], smp.alt_ft + x[TS_DH], ri);
    for (i = 0; i < 3; ++i) {
        dr[i] = ri[i] - rt[i];
    }
}

/* u = unit line of sight from the user at r to the satellite at sat; returns the range. */
static double unit_los(const double sat[3], const double r[3], double u[3])
{
    double rho;
    int i;
    for (i = 0; i < 3; ++i) {
        u[i] = sat[i] - r[i];
    }
    rho = sqrt(dot3(u, u));
    for (i = 0; i < 3; ++i) {
        u[i] /= rho;
    }
    return rho;
}

static void test_clock_alone_gives_phase_and_frequency(void)
{
    size_t n = 0, k;
    mcfg.noise_on = 0;
    x[TS_TU] = 1234.5;
    x[TS_BU] = 1.25;
    x[TS_TRU] = -0.5;
    TEST_ASSERT_EQUAL_INT(MEAS_OK, meas_generate(&cst, &mcfg, &smp, x, ids4, 4, 0, NULL, out,
                                                 MEAS_PER_EPOCH, &n));
    TEST_ASSERT_EQUAL_UINT(8, n);
    for (k = 0; k < n; k += 2) {
        /* ranges of 7e7 ft: differences exact to ~1e-8 ft */
        TEST_ASSERT_DOUBLE_WITHIN(1e-6, 1234.5, out[k].value);
        TEST_ASSERT_DOUBLE_WITHIN(1e-9, 0.75, out[k + 1].value);
    }
}

static void test_pseudo_range_difference_linearizes_to_u_dot_dr_plus_clock(void)
{
    /* INS errors of set_position_error, u = unit line of sight from the
     * user to the satellite.  Second-order residual |dr|^2 / (2 range)
     * = (730 ft)^2 / 1.3e8 ft = 4e-3 ft: tolerance 1e-2 ft.  A sign error
     * (u from satellite to user, or dr true - INS) is off by 2 u.dr, ~1000 ft. */
    double rt[3], dr[3];
    size_t n = 0, k;
    mcfg.noise_on = 0;
    set_position_error(rt, dr);
    x[TS_TU] = 50.0;
    TEST_ASSERT_EQUAL_INT(MEAS_OK, meas_generate(&cst, &mcfg, &smp, x, ids4, 4, 0, NULL, out,
                                                 MEAS_PER_EPOCH, &n));
    for (k = 0; k < 4; ++k) {
        double u[3];
        const sim_meas *m = &out[2 * k];
        TEST_ASSERT_EQUAL_INT(MEAS_PR, m->type);
        (void)unit_los(m->sat_pos_ft, rt, u);
        TEST_ASSERT_DOUBLE_WITHIN(1e-2, dot3(u, dr) + 50.0, m->value);
        TEST_ASSERT_TRUE(fabs(dot3(u, dr)) > 10.0);     /* the test has teeth */
    }
}

static void test_range_rate_difference_linearizes_to_u_dot_dv_plus_clock(void)
{
    /* velocity errors (2, -1, 0.5) ft/s with the position errors of the
     * previous test, clock frequency 0.3 + 0.2 ft/s.  First order:
     *   z_rr = u . dv + dbu + dtru + ((I - u u^T) dr / range) . (v_sat - v)
     * with dv = v_ins - v_true in ECEF (v_ins rotated with the INS-indicated
     * position).  The product term -du . dv (2e-5 ft/s here) is added to the
     * expectation; what remains is second order in du, |dr|^2 |v_rel| /
     * range^2 ~ 1e-6 ft/s: tolerance 1e-5 ft/s.  The line-of-sight term itself is
     * ~0.05 ft/s here, so leaving it out would fail. */
    double rt[3], dr[3], vt[3], vi[3], dv[3], venu_i[3];
    size_t n = 0, k;
    int i;
    mcfg.noise_on = 0;
    set_position_error(rt, dr);
    x[TS_DVE] = 2.0;
    x[TS_DVN] = -1.0;
    x[TS_DVZ] = 0.5;
    x[TS_BU] = 0.3;
    x[TS_TRU] = 0.2;
    geo_enu_to_ecef(smp.lat_rad, smp.lon_rad, smp.v_enu_fps, vt);
    for (i = 0; i < 3; ++i) {
        venu_i[i] = smp.v_enu_fps[i] + x[TS_DVE + i];
    }
    geo_enu_to_ecef(smp.lat_rad + x[TS_DLAT], smp.lon_rad + x[TS_DLON], venu_i, vi);
    for (i = 0; i < 3; ++i) {
        dv[i] = vi[i] - vt[i];
    }
    TEST_ASSERT_EQUAL_INT(MEAS_OK, meas_generate(&cst, &mcfg, &smp, x, ids4, 4, 0, NULL, out,
                                                 MEAS_PER_EPOCH, &n));
    for (k = 0; k < 4; ++k) {
        const sim_meas *m = &out[2 * k + 1];
        double u[3], rho, vrel[3], du[3], udr, los_term;
        TEST_ASSERT_EQUAL_INT(MEAS_RR, m->type);
        rho = unit_los(m->sat_pos_ft, rt, u);
        for (i = 0; i < 3; ++i) {
            vrel[i] = m->sat_vel_fps[i] - vt[i];
        }
        udr = dot3(u, dr);
        for (i = 0; i < 3; ++i) {
            du[i] = -(dr[i] - u[i] * udr) / rho;    /* change of u from true to INS */
        }
        los_term = dot3(du, vrel);
        TEST_ASSERT_DOUBLE_WITHIN(1e-5, dot3(u, dv) + 0.5 - los_term + dot3(du, dv), m->value);
        TEST_ASSERT_TRUE(fabs(los_term) > 1e-3);
    }
}

static void test_noise_has_the_stated_sigmas(void)
{
    /* 2500 epochs x 4 satellites = 10000 draws of each kind: the relative
     * sd of an sd estimate is 1/sqrt(2 * 10000) = 0.7 %; tolerance 5 % */
    sim_rng r;
    double s_pr = 0.0, s_rr = 0.0;
    int e;
    size_t n = 0, k;
    rng_seed(&r, 99U);
    for (e = 0; e < 2500; ++e) {
        smp.t_s = 5.0 * (double)e;
        TEST_ASSERT_EQUAL_INT(MEAS_OK, meas_generate(&cst, &mcfg, &smp, x, ids4, 4, 0, &r, out,
                                                     MEAS_PER_EPOCH, &n));
        for (k = 0; k < n; k += 2) {
            double a = out[k].value - out[k].noise_free, b = out[k + 1].value - out[k + 1].noise_free;
            s_pr += a * a;
            s_rr += b * b;
        }
    }
    TEST_ASSERT_DOUBLE_WITHIN(0.05 * 20.0, 20.0, sqrt(s_pr / 10000.0));
    TEST_ASSERT_DOUBLE_WITHIN(0.05 * 0.4472, 1.0 / sqrt(5.0), sqrt(s_rr / 10000.0));
}

static void test_outputs_carry_time_ids_and_ephemeris(void)
{
    size_t n = 0, k;
    mcfg.noise_on = 0;
    smp.t_s = 305.0;
    TEST_ASSERT_EQUAL_INT(MEAS_OK, meas_generate(&cst, &mcfg, &smp, x, ids4, 4, 0, NULL, out,
                                                 MEAS_PER_EPOCH, &n));
    TEST_ASSERT_EQUAL_UINT(8, n);
    for (k = 0; k < n; ++k) {
        double p[3], v[3];
        TEST_ASSERT_DOUBLE_WITHIN(0.0, 305.0, out[k].t_s);
        TEST_ASSERT_EQUAL_INT(ids4[k / 2], out[k].sat_id);
        TEST_ASSERT_EQUAL_INT(k % 2 == 0 ? MEAS_PR : MEAS_RR, out[k].type);
        (void)constellation_sat_ecef(&cst, ids4[k / 2], 305.0, p, v);
        TEST_ASSERT_EQUAL_MEMORY(p, out[k].sat_pos_ft, sizeof p);
        TEST_ASSERT_EQUAL_MEMORY(v, out[k].sat_vel_fps, sizeof v);
        TEST_ASSERT_TRUE(out[k].value == out[k].noise_free);   /* noise off */
    }
}

static void test_jamming_windows_suppress_measurements(void)
{
    static const double js[1] = {685.0}, je[1] = {1110.0};
    sim_rng r, r0;
    size_t n = 99;
    TEST_ASSERT_EQUAL_INT(0, meas_is_jammed(684.9, js, je, 1));
    TEST_ASSERT_EQUAL_INT(1, meas_is_jammed(685.0, js, je, 1));
    TEST_ASSERT_EQUAL_INT(1, meas_is_jammed(1109.99, js, je, 1));
    TEST_ASSERT_EQUAL_INT(0, meas_is_jammed(1110.0, js, je, 1));
    TEST_ASSERT_EQUAL_INT(0, meas_is_jammed(700.0, js, je, 0));
    rng_seed(&r, 3U);
    r0 = r;
    TEST_ASSERT_EQUAL_INT(MEAS_OK, meas_generate(&cst, &mcfg, &smp, x, ids4, 4, 1, &r, out,
                                                 MEAS_PER_EPOCH, &n));
    TEST_ASSERT_EQUAL_UINT(0, n);
    TEST_ASSERT_EQUAL_MEMORY(&r0, &r, sizeof r);    /* no draws while jammed */
}

static void test_bad_input_writes_nothing(void)
{
    static const int bad_ids[4] = {9, 12, 24, 23};
    sim_rng r, r0;
    sim_meas sentinel[MEAS_PER_EPOCH];
    size_t n = 77;
    rng_seed(&r, 3U);
    r0 = r;
    memset(out, 0x5a, sizeof out);
    memcpy(sentinel, out, sizeof out);
    TEST_ASSERT_EQUAL_INT(MEAS_ERR_ARG, meas_generate(NULL, &mcfg, &smp, x, ids4, 4, 0, &r, out, 8, &n));
    TEST_ASSERT_EQUAL_INT(MEAS_ERR_ARG, meas_generate(&cst, NULL, &smp, x, ids4, 4, 0, &r, out, 8, &n));
    TEST_ASSERT_EQUAL_INT(MEAS_ERR_ARG, meas_generate(&cst, &mcfg, NULL, x, ids4, 4, 0, &r, out, 8, &n));
    TEST_ASSERT_EQUAL_INT(MEAS_ERR_ARG, meas_generate(&cst, &mcfg, &smp, NULL, ids4, 4, 0, &r, out, 8, &n));
    TEST_ASSERT_EQUAL_INT(MEAS_ERR_ARG, meas_generate(&cst, &mcfg, &smp, x, bad_ids, 4, 0, &r, out, 8, &n));
    TEST_ASSERT_EQUAL_INT(MEAS_ERR_ARG, meas_generate(&cst, &mcfg, &smp, x, ids4, 4, 0, &r, out, 7, &n));
    TEST_ASSERT_EQUAL_INT(MEAS_ERR_ARG, meas_generate(&cst, &mcfg, &smp, x, ids4, 4, 0, NULL, out, 8, &n));
    TEST_ASSERT_EQUAL_INT(MEAS_ERR_ARG, meas_generate(&cst, &mcfg, &smp, x, ids4, -1, 0, &r, out, 8, &n));
    mcfg.sigma_pr_ft = -1.0;
    TEST_ASSERT_EQUAL_INT(MEAS_ERR_ARG, meas_generate(&cst, &mcfg, &smp, x, ids4, 4, 0, &r, out, 8, &n));
    meas_default_cfg(&mcfg);
    x[TS_DH] = NAN;
    TEST_ASSERT_EQUAL_INT(MEAS_ERR_ARG, meas_generate(&cst, &mcfg, &smp, x, ids4, 4, 0, &r, out, 8, &n));
    x[TS_DH] = 0.0;
    smp.v_enu_fps[1] = INFINITY;
    TEST_ASSERT_EQUAL_INT(MEAS_ERR_ARG, meas_generate(&cst, &mcfg, &smp, x, ids4, 4, 0, &r, out, 8, &n));
    TEST_ASSERT_EQUAL_UINT(77, n);
    TEST_ASSERT_EQUAL_MEMORY(sentinel, out, sizeof out);
    TEST_ASSERT_EQUAL_MEMORY(&r0, &r, sizeof r);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_clock_alone_gives_phase_and_frequency);
    RUN_TEST(test_pseudo_range_difference_linearizes_to_u_dot_dr_plus_clock);
    RUN_TEST(test_range_rate_difference_linearizes_to_u_dot_dv_plus_clock);
    RUN_TEST(test_noise_has_the_stated_sigmas);
    RUN_TEST(test_outputs_carry_time_ids_and_ephemeris);
    RUN_TEST(test_jamming_windows_suppress_measurements);
    RUN_TEST(test_bad_input_writes_nothing);
    return UNITY_END();
}
