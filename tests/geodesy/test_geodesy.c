/*
 * test_geodesy.c -- WGS-84 helpers of host_sim/geodesy.c: radii, geodetic
 * <-> ECEF, the ENU rotation, normal gravity.
 */
#include "unity.h"

#include <math.h>

#include "geodesy.h"
#include "igi/filter.h"
#include "sim_types.h"

#define E2 (SIM_WGS84_F * (2.0 - SIM_WGS84_F))
#define B_FT (SIM_WGS84_A_FT * (1.0 - SIM_WGS84_F))

void setUp(void)
{
}

void tearDown(void)
{
}

static void test_radii_equal_closed_forms_at_equator_and_pole(void)
{
    double m, n;
    geo_radii(0.0, &m, &n);
    /* equator: M = a (1 - e^2), N = a; relative 1e-14 is rounding */
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, SIM_WGS84_A_FT * (1.0 - E2), m);
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, SIM_WGS84_A_FT, n);
    geo_radii(0.5 * SIM_PI, &m, &n);
    /* pole: M = N = a^2 / b */
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, SIM_WGS84_A_FT * SIM_WGS84_A_FT / B_FT, m);
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, SIM_WGS84_A_FT * SIM_WGS84_A_FT / B_FT, n);
}

static void test_to_ecef_puts_equator_and_pole_on_the_axes(void)
{
    double e[3];
    geo_to_ecef(0.0, 0.0, 0.0, e);
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, SIM_WGS84_A_FT, e[0]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, 0.0, e[1]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, 0.0, e[2]);
    geo_to_ecef(0.0, 0.5 * SIM_PI, 1000.0, e);
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, SIM_WGS84_A_FT + 1000.0, e[1]);
    geo_to_ecef(0.5 * SIM_PI, 0.3, -500.0, e);
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, 0.0, e[0]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, B_FT - 500.0, e[2]);
}

static void test_from_ecef_inverts_to_ecef_everywhere(void)
{
    /* latitudes from pole to pole, altitudes from -1000 ft to GPS orbit:
     * the header promises 1e-6 ft; 1e-6 ft / 2e7 ft = 5e-14 rad */
    static const double lat_deg[] = {-89.999, -60.0, -10.0, 0.0, 0.001, 42.5, 75.0, 89.9999};
    static const double h_ft[] = {-1000.0, 0.0, 23335.0, 6.6e7};
    size_t i, j;
    for (i = 0; i < sizeof lat_deg / sizeof lat_deg[0]; ++i) {
        for (j = 0; j < sizeof h_ft / sizeof h_ft[0]; ++j) {
            double e[3], lat, lon, h, lon0 = -2.0 + 0.5 * (double)i;
            geo_to_ecef(lat_deg[i] * SIM_DEG, lon0, h_ft[j], e);
            geo_from_ecef(e, &lat, &lon, &h);
            TEST_ASSERT_DOUBLE_WITHIN(1e-13, lat_deg[i] * SIM_DEG, lat);
            TEST_ASSERT_DOUBLE_WITHIN(1e-12, lon0, lon);
            TEST_ASSERT_DOUBLE_WITHIN(1e-6, h_ft[j], h);
        }
    }
}

static void test_enu_rotation_is_orthonormal_and_up_is_the_normal(void)
{
    double lat = 42.5 * SIM_DEG, lon = -71.0 * SIM_DEG;
    double basis[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    double col[3][3], back[3];
    int i, j;
    for (i = 0; i < 3; ++i) {
        geo_enu_to_ecef(lat, lon, basis[i], col[i]);
    }
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            double d = col[i][0] * col[j][0] + col[i][1] * col[j][1] + col[i][2] * col[j][2];
            TEST_ASSERT_DOUBLE_WITHIN(1e-15, i == j ? 1.0 : 0.0, d);
        }
    }
    /* right-handed: east x north = up */
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, col[2][0], col[0][1] * col[1][2] - col[0][2] * col[1][1]);
    /* up is the geodetic normal */
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, cos(lat) * cos(lon), col[2][0]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, cos(lat) * sin(lon), col[2][1]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, sin(lat), col[2][2]);
    {
        double v[3] = {3.0, -7.0, 11.0}, w[3];
        geo_enu_to_ecef(lat, lon, v, w);
        geo_ecef_to_enu(lat, lon, w, back);
        for (i = 0; i < 3; ++i) {
            TEST_ASSERT_DOUBLE_WITHIN(1e-13, v[i], back[i]);
        }
    }
}

static void test_small_moves_match_radii_and_enu_axes(void)
{
    /* a step dL north moves (M + h) dL along north; dlon east moves
     * (N + h) cos L dlon along east (first order: steps of 1e-6 rad give
     * second-order residuals ~ R dL^2 ~ 2e-5 ft) */
    double lat = 42.5 * SIM_DEG, lon = 0.3, h = 23335.0, d = 1e-6;
    double m, n, p0[3], p1[3], p2[3], dif[3], enu[3];
    int i;
    geo_radii(lat, &m, &n);
    geo_to_ecef(lat, lon, h, p0);
    geo_to_ecef(lat + d, lon, h, p1);
    geo_to_ecef(lat, lon + d, h, p2);
    for (i = 0; i < 3; ++i) {
        dif[i] = p1[i] - p0[i];
    }
    geo_ecef_to_enu(lat + 0.5 * d, lon, dif, enu);
    TEST_ASSERT_DOUBLE_WITHIN(1e-4, 0.0, enu[0]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-4, (m + h) * d, enu[1]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-4, 0.0, enu[2]);
    for (i = 0; i < 3; ++i) {
        dif[i] = p2[i] - p0[i];
    }
    geo_ecef_to_enu(lat, lon + 0.5 * d, dif, enu);
    TEST_ASSERT_DOUBLE_WITHIN(1e-4, (n + h) * cos(lat) * d, enu[0]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-4, 0.0, enu[1]);
}

static void test_normal_gravity_matches_wgs84_equator_pole_and_free_air(void)
{
    /* WGS-84 normal gravity: 9.7803253359 m/s^2 at the equator,
     * 9.8321849378 m/s^2 at the poles (NIMA TR8350.2, Table 3.4);
     * 1e-9 m/s^2 is the table's last digit */
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 9.7803253359, geo_gravity_fps2(0.0, 0.0) * 0.3048);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 9.8321849378, geo_gravity_fps2(0.5 * SIM_PI, 0.0) * 0.3048);
    {
        /* free-air gradient about -3.086e-6 /s^2 (0.3086 mGal/m) at mid
         * latitudes; the ellipsoidal formula varies by < 0.2 % with latitude */
        double lat = 45.0 * SIM_DEG, h = 10000.0;
        double grad = (geo_gravity_fps2(lat, h) - geo_gravity_fps2(lat, 0.0)) / h;
        TEST_ASSERT_DOUBLE_WITHIN(0.006e-6, -3.086e-6, grad);
    }
    /* monotonic with latitude */
    TEST_ASSERT_TRUE(geo_gravity_fps2(42.5 * SIM_DEG, 0.0) > geo_gravity_fps2(30.0 * SIM_DEG, 0.0));
}

static void test_trig_variants_equal_the_angle_forms_bit_for_bit(void)
{
    /* the _trig forms share one sin/cos evaluation between conversions;
     * they must give exactly the values of the functions taking angles */
    static const double lat_deg[4] = {-89.9, -12.5, 42.5, 89.0};
    static const double lon_deg[4] = {-179.0, -71.0, 0.0, 135.0};
    static const double vec[3] = {819.0, -33.5, 12.25};
    int i, j;
    for (i = 0; i < 4; ++i) {
        for (j = 0; j < 4; ++j) {
            double lat = lat_deg[i] * SIM_DEG, lon = lon_deg[j] * SIM_DEG, h = 23335.0;
            double a[3], b[3];
            geo_trig t;
            geo_trig_of(lat, lon, &t);
            geo_to_ecef(lat, lon, h, a);
            geo_to_ecef_trig(&t, h, b);
            TEST_ASSERT_EQUAL_MEMORY(a, b, sizeof a);
            geo_enu_to_ecef(lat, lon, vec, a);
            geo_enu_to_ecef_trig(&t, vec, b);
            TEST_ASSERT_EQUAL_MEMORY(a, b, sizeof a);
            geo_ecef_to_enu(lat, lon, vec, a);
            geo_ecef_to_enu_trig(&t, vec, b);
            TEST_ASSERT_EQUAL_MEMORY(a, b, sizeof a);
        }
    }
}

/* The flight code keeps its own copy of the ellipsoid (firmware/ depends on
 * nothing of the host's): it must be the host's, to the precision of igi_real. */
static void test_firmware_ellipsoid_and_g_are_the_simulators(void)
{
    TEST_ASSERT_TRUE((igi_real)SIM_WGS84_A_FT == IGI_WGS84_A_FT);
    TEST_ASSERT_TRUE((igi_real)SIM_WGS84_F == IGI_WGS84_F);
    TEST_ASSERT_TRUE((igi_real)SIM_G_FPS2 == IGI_G_UNIT_FPS2);
    /* and the host's constants are WGS-84's: a = 6378137 m, 1/f = 298.257223563 */
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, 6378137.0, SIM_WGS84_A_FT * 0.3048);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 298.257223563, 1.0 / SIM_WGS84_F);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_radii_equal_closed_forms_at_equator_and_pole);
    RUN_TEST(test_to_ecef_puts_equator_and_pole_on_the_axes);
    RUN_TEST(test_from_ecef_inverts_to_ecef_everywhere);
    RUN_TEST(test_enu_rotation_is_orthonormal_and_up_is_the_normal);
    RUN_TEST(test_small_moves_match_radii_and_enu_axes);
    RUN_TEST(test_normal_gravity_matches_wgs84_equator_pole_and_free_air);
    RUN_TEST(test_trig_variants_equal_the_angle_forms_bit_for_bit);
    RUN_TEST(test_firmware_ellipsoid_and_g_are_the_simulators);
    return UNITY_END();
}
