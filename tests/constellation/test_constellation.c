/*
 * test_constellation.c -- the GPS constellation (host_sim/constellation.c):
 * orbit radius and period, ECEF velocity, visibility, GDOP and the best-4
 * selection.  Reference numbers come from an independent numpy model:
 *     PYTHONPATH=tools python3 -m igi.reference.gdop_ref
 * (its output is quoted next to each constant).
 */
#include "unity.h"

#include <math.h>
#include <string.h>

#include "constellation.h"
#include "geodesy.h"
#include "sim_types.h"

static constellation cst;
static constellation_cfg cfg;

void setUp(void)
{
    constellation_default_cfg(&cfg);
    TEST_ASSERT_EQUAL_INT(0, constellation_init(&cst, &cfg));
}

void tearDown(void)
{
}

static void test_radius_from_gm_and_12_hour_period(void)
{
    double p0[3], v0[3], p1[3];
    int k;
    /* gdop_ref.py: "orbit radius 87303880.594849 ft, speed 12697.834717901 ft/s" */
    TEST_ASSERT_DOUBLE_WITHIN(1e-3, 87303880.594849, cst.radius_ft);
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, 12697.834717901, cst.speed_fps);
    /* circular: |r| constant; a satellite returns to the same inertial
     * point after one period (undo the earth rotation of 43200 s) */
    for (k = 0; k < CONST_NSAT; ++k) {
        double th = SIM_OMEGA_E * 43200.0, back[2];
        TEST_ASSERT_EQUAL_INT(0, constellation_sat_ecef(&cst, k, 100.0, p0, v0));
        TEST_ASSERT_EQUAL_INT(0, constellation_sat_ecef(&cst, k, 100.0 + 43200.0, p1, NULL));
        TEST_ASSERT_DOUBLE_WITHIN(1e-6, cst.radius_ft,
                                  sqrt(p0[0] * p0[0] + p0[1] * p0[1] + p0[2] * p0[2]));
        back[0] = cos(th) * p1[0] - sin(th) * p1[1];
        back[1] = sin(th) * p1[0] + cos(th) * p1[1];
        TEST_ASSERT_DOUBLE_WITHIN(1e-4, p0[0], back[0]);   /* 1e-12 of the radius */
        TEST_ASSERT_DOUBLE_WITHIN(1e-4, p0[1], back[1]);
        TEST_ASSERT_DOUBLE_WITHIN(1e-4, p0[2], p1[2]);
    }
}

static void test_positions_and_velocities_match_numpy(void)
{
    /* gdop_ref.py:
     * sat 0 at 0.0 s: r = 87303880.594849 0 0  v = 0 -601.603171324 11313.853576715
     * sat 13 at 1234.5 s: r = 46231374.027119 -11047135.653264 -73229696.273730
     *                     v = -4063.046029466 8293.261004024 -3816.170136121
     * printed to 1e-6 ft and 1e-9 ft/s; trig of different argument order
     * agrees to ~1e-8 ft at 8.7e7 ft */
    double p[3], v[3];
    TEST_ASSERT_EQUAL_INT(0, constellation_sat_ecef(&cst, 0, 0.0, p, v));
    TEST_ASSERT_DOUBLE_WITHIN(1e-5, 87303880.594849, p[0]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-5, 0.0, p[1]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-8, -601.603171324, v[1]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-8, 11313.853576715, v[2]);
    TEST_ASSERT_EQUAL_INT(0, constellation_sat_ecef(&cst, 13, 1234.5, p, v));
    TEST_ASSERT_DOUBLE_WITHIN(1e-5, 46231374.027119, p[0]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-5, -11047135.653264, p[1]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-5, -73229696.273730, p[2]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-8, -4063.046029466, v[0]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-8, 8293.261004024, v[1]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-8, -3816.170136121, v[2]);
}

static void test_ecef_velocity_is_the_derivative_of_ecef_position(void)
{
    /* central difference with h = 0.5 s: truncation a w^3 h^2 / 6 with
     * w = n + Omega = 2.2e-4 rad/s gives 4e-5 ft/s; tolerance 2e-4 ft/s */
    int k;
    for (k = 0; k < CONST_NSAT; k += 5) {
        double pp[3], pm[3], v[3];
        int i;
        (void)constellation_sat_ecef(&cst, k, 777.0 + 0.5, pp, NULL);
        (void)constellation_sat_ecef(&cst, k, 777.0 - 0.5, pm, NULL);
        (void)constellation_sat_ecef(&cst, k, 777.0, NULL, v);
        for (i = 0; i < 3; ++i) {
            TEST_ASSERT_DOUBLE_WITHIN(2e-4, (pp[i] - pm[i]) / 1.0, v[i]);
        }
    }
}

static void test_visible_sets_match_numpy_and_clear_the_mask(void)
{
    /* user 42.5 N, 100 W, 23335 ft; gdop_ref.py:
     * t 0: visible [9, 10, 11, 12, 16, 17, 23]
     * t 3600: visible [9, 10, 11, 16, 17, 23]
     * t 20000: visible [4, 5, 6, 8, 14, 15, 21, 22, 23] */
    static const int v0[] = {9, 10, 11, 12, 16, 17, 23};
    static const int v1[] = {9, 10, 11, 16, 17, 23};
    static const int v2[] = {4, 5, 6, 8, 14, 15, 21, 22, 23};
    double lat = 42.5 * SIM_DEG, lon = -100.0 * SIM_DEG, h = 23335.0;
    int ids[CONST_NSAT], n, k, minv = 99, maxv = 0;
    n = constellation_visible(&cst, 0.0, lat, lon, h, ids);
    TEST_ASSERT_EQUAL_INT(7, n);
    TEST_ASSERT_EQUAL_MEMORY(v0, ids, sizeof v0);
    n = constellation_visible(&cst, 3600.0, lat, lon, h, ids);
    TEST_ASSERT_EQUAL_INT(6, n);
    TEST_ASSERT_EQUAL_MEMORY(v1, ids, sizeof v1);
    n = constellation_visible(&cst, 20000.0, lat, lon, h, ids);
    TEST_ASSERT_EQUAL_INT(9, n);
    TEST_ASSERT_EQUAL_MEMORY(v2, ids, sizeof v2);
    /* over a day, every visible satellite is above 5 deg and at least four
     * are in view (24 satellites at 63 deg cover 42.5 N continuously) */
    for (k = 0; k < 144; ++k) {
        double t = 600.0 * (double)k;
        int j;
        n = constellation_visible(&cst, t, lat, lon, h, ids);
        if (n < minv) {
            minv = n;
        }
        if (n > maxv) {
            maxv = n;
        }
        for (j = 0; j < n; ++j) {
            double p[3], el;
            (void)constellation_sat_ecef(&cst, ids[j], t, p, NULL);
            constellation_el_az(lat, lon, h, p, &el, NULL);
            TEST_ASSERT_TRUE(el > 5.0 * SIM_DEG);
        }
    }
    TEST_ASSERT_TRUE(minv >= 4);
    TEST_ASSERT_TRUE(maxv <= 12);
}

static void test_elevation_and_azimuth_of_known_directions(void)
{
    /* a point straight up is at 90 deg; one due east on the local horizon
     * plane at 0 deg elevation and 90 deg azimuth */
    double lat = 42.5 * SIM_DEG, lon = 0.3, u[3], e[3], p[3], el, az;
    double up[3] = {0.0, 0.0, 1.0e7}, east[3] = {1.0e7, 0.0, 0.0};
    int i;
    geo_to_ecef(lat, lon, 0.0, u);
    geo_enu_to_ecef(lat, lon, up, e);
    for (i = 0; i < 3; ++i) {
        p[i] = u[i] + e[i];
    }
    constellation_el_az(lat, lon, 0.0, p, &el, NULL);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 0.5 * SIM_PI, el);
    geo_enu_to_ecef(lat, lon, east, e);
    for (i = 0; i < 3; ++i) {
        p[i] = u[i] + e[i];
    }
    constellation_el_az(lat, lon, 0.0, p, &el, &az);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 0.0, el);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 0.5 * SIM_PI, az);
}

static void test_gdop_of_a_known_geometry_matches_numpy(void)
{
    /* gdop_ref.py: "known-geometry GDOP 3.414158483473" */
    double user[3], sats[4][3];
    double g;
    geo_to_ecef(0.0, 0.0, 0.0, user);
    sats[0][0] = SIM_WGS84_A_FT + 2.0e7; sats[0][1] = 0.0; sats[0][2] = 0.0;
    sats[1][0] = SIM_WGS84_A_FT + 1.0e7; sats[1][1] = 1.5e7; sats[1][2] = 0.0;
    sats[2][0] = SIM_WGS84_A_FT + 1.0e7; sats[2][1] = -0.8e7; sats[2][2] = 1.3e7;
    sats[3][0] = SIM_WGS84_A_FT + 1.0e7; sats[3][1] = -0.8e7; sats[3][2] = -1.3e7;
    TEST_ASSERT_EQUAL_INT(0, constellation_gdop(user, (const double(*)[3])sats, 4, &g));
    TEST_ASSERT_DOUBLE_WITHIN(1e-10, 3.414158483473, g);
}

static void test_best_four_selection_matches_numpy_exhaustive_search(void)
{
    /* gdop_ref.py:
     * t 0: best [9, 12, 16, 23] gdop 2.294788813917
     * t 3600: best [9, 11, 16, 17] gdop 3.654518612825
     * t 20000: best [8, 14, 22, 23] gdop 2.568346041740 */
    static const int b0[4] = {9, 12, 16, 23}, b1[4] = {9, 11, 16, 17}, b2[4] = {8, 14, 22, 23};
    double lat = 42.5 * SIM_DEG, lon = -100.0 * SIM_DEG, h = 23335.0, g;
    int ids[4];
    TEST_ASSERT_EQUAL_INT(0, constellation_select(&cst, 0.0, lat, lon, h, ids, &g));
    TEST_ASSERT_EQUAL_MEMORY(b0, ids, sizeof b0);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 2.294788813917, g);
    TEST_ASSERT_EQUAL_INT(0, constellation_select(&cst, 3600.0, lat, lon, h, ids, &g));
    TEST_ASSERT_EQUAL_MEMORY(b1, ids, sizeof b1);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 3.654518612825, g);
    TEST_ASSERT_EQUAL_INT(0, constellation_select(&cst, 20000.0, lat, lon, h, ids, &g));
    TEST_ASSERT_EQUAL_MEMORY(b2, ids, sizeof b2);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 2.568346041740, g);
}

static void test_selection_gdop_is_constellation_gdop_of_the_chosen_four(void)
{
    /* the selection builds each satellite's line of sight once and reuses
     * it across combinations: its GDOP must be, to the last bit, that of
     * constellation_gdop on the chosen satellites, and no visible set of
     * four may have a smaller one (exhaustive check at three epochs) */
    static const double times[3] = {0.0, 7777.0, 30000.0};
    double lat = 42.5 * SIM_DEG, lon = -100.0 * SIM_DEG, h = 23335.0, user[3];
    int e, k;
    geo_to_ecef(lat, lon, h, user);
    for (e = 0; e < 3; ++e) {
        double pos[4][3], vpos[CONST_NSAT][3], g_sel, g_ref, g;
        int ids[4], vis[CONST_NSAT], n, a, b, c, d;
        TEST_ASSERT_EQUAL_INT(0, constellation_select(&cst, times[e], lat, lon, h, ids, &g_sel));
        for (k = 0; k < 4; ++k) {
            TEST_ASSERT_EQUAL_INT(0, constellation_sat_ecef(&cst, ids[k], times[e], pos[k], NULL));
        }
        TEST_ASSERT_EQUAL_INT(0, constellation_gdop(user, (const double(*)[3])pos, 4, &g_ref));
        TEST_ASSERT_TRUE(g_sel == g_ref);
        n = constellation_visible(&cst, times[e], lat, lon, h, vis);
        TEST_ASSERT_TRUE(n >= 4);
        for (k = 0; k < n; ++k) {
            TEST_ASSERT_EQUAL_INT(0, constellation_sat_ecef(&cst, vis[k], times[e], vpos[k], NULL));
        }
        for (a = 0; a < n; ++a) {
            for (b = a + 1; b < n; ++b) {
                for (c = b + 1; c < n; ++c) {
                    for (d = c + 1; d < n; ++d) {
                        int q;
                        for (q = 0; q < 3; ++q) {
                            pos[0][q] = vpos[a][q];
                            pos[1][q] = vpos[b][q];
                            pos[2][q] = vpos[c][q];
                            pos[3][q] = vpos[d][q];
                        }
                        if (constellation_gdop(user, (const double(*)[3])pos, 4, &g) == 0) {
                            TEST_ASSERT_TRUE(g >= g_sel);
                        }
                    }
                }
            }
        }
    }
}

static void test_epoch_shifts_constellation_time(void)
{
    double p0[3], p1[3];
    cfg.epoch_s = 5000.0;
    TEST_ASSERT_EQUAL_INT(0, constellation_init(&cst, &cfg));
    (void)constellation_sat_ecef(&cst, 7, 100.0, p0, NULL);
    cfg.epoch_s = 0.0;
    TEST_ASSERT_EQUAL_INT(0, constellation_init(&cst, &cfg));
    (void)constellation_sat_ecef(&cst, 7, 5100.0, p1, NULL);
    TEST_ASSERT_EQUAL_MEMORY(p1, p0, sizeof p0);
}

static void test_bad_arguments_and_too_few_satellites_are_reported(void)
{
    double p[3], g, user[3] = {0.0, 0.0, 0.0}, sats[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    int ids[4] = {-7, -7, -7, -7}, vis[CONST_NSAT];
    constellation_cfg bad = cfg;
    bad.period_s = 0.0;
    TEST_ASSERT_EQUAL_INT(CONST_ERR_ARG, constellation_init(&cst, &bad));
    bad = cfg;
    bad.epoch_s = NAN;
    TEST_ASSERT_EQUAL_INT(CONST_ERR_ARG, constellation_init(&cst, &bad));
    TEST_ASSERT_EQUAL_INT(CONST_ERR_ARG, constellation_init(NULL, &cfg));
    TEST_ASSERT_EQUAL_INT(CONST_ERR_ARG, constellation_sat_ecef(&cst, 24, 0.0, p, NULL));
    TEST_ASSERT_EQUAL_INT(CONST_ERR_ARG, constellation_sat_ecef(&cst, -1, 0.0, p, NULL));
    TEST_ASSERT_EQUAL_INT(CONST_ERR_ARG, constellation_sat_ecef(&cst, 0, INFINITY, p, NULL));
    TEST_ASSERT_EQUAL_INT(CONST_ERR_ARG, constellation_visible(&cst, 0.0, NAN, 0.0, 0.0, vis));
    TEST_ASSERT_EQUAL_INT(CONST_ERR_ARG, constellation_gdop(user, (const double(*)[3])sats, 3, &g));
    TEST_ASSERT_EQUAL_INT(CONST_ERR_ARG, constellation_select(&cst, 0.0, 0.0, 0.0, 0.0, NULL, &g));
    /* a mask of 60 deg leaves fewer than four in view */
    cfg.mask_rad = 60.0 * SIM_DEG;
    TEST_ASSERT_EQUAL_INT(0, constellation_init(&cst, &cfg));
    TEST_ASSERT_EQUAL_INT(CONST_ERR_FEW,
                          constellation_select(&cst, 0.0, 42.5 * SIM_DEG, -100.0 * SIM_DEG, 0.0, ids, &g));
    TEST_ASSERT_EQUAL_INT(-7, ids[0]);          /* output untouched */
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_radius_from_gm_and_12_hour_period);
    RUN_TEST(test_positions_and_velocities_match_numpy);
    RUN_TEST(test_ecef_velocity_is_the_derivative_of_ecef_position);
    RUN_TEST(test_visible_sets_match_numpy_and_clear_the_mask);
    RUN_TEST(test_elevation_and_azimuth_of_known_directions);
    RUN_TEST(test_gdop_of_a_known_geometry_matches_numpy);
    RUN_TEST(test_best_four_selection_matches_numpy_exhaustive_search);
    RUN_TEST(test_selection_gdop_is_constellation_gdop_of_the_chosen_four);
    RUN_TEST(test_epoch_shifts_constellation_time);
    RUN_TEST(test_bad_arguments_and_too_few_satellites_are_reported);
    return UNITY_END();
}
