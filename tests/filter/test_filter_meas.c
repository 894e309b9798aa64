/*
 * test_filter_meas.c -- measurement linearization (docs/filter.md):
 *  - legacy against best-estimate gradients: identical velocity and clock
 *    entries, position entries in the ratio of the radii (a vs RM+h, RN+h);
 *  - best-estimate gradients against finite differences of the nonlinear
 *    WGS-84 range and range rate computed here in double;
 *  - the range-rate position terms (on: match the finite differences, about
 *    1 ft/s per 7000 ft; off: the report's gradient);
 *  - the best-estimate prediction against the nonlinear difference, and the
 *    legacy prediction error that produces the Section 4.1 north bias.
 * The state estimate is set directly (white-box) to INS-error-sized values.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "unity.h"
#include "igi_internal.h"
#include "filter_test_util.h"

static igi_filter f;
static igi_nav_state nav;

void setUp(void)
{
    ft_nav_default(&nav);
}
void tearDown(void) {}

/* State estimate in report units (white-box: x is stored scaled). */
static void set_x(igi_filter *flt, size_t i, double v)
{
    flt->x[i] = (igi_real)(v * (double)flt->scale[i]);
}

/* INS-error-sized estimate: 7000 ft east, -6500 ft north, 1300 ft up, etc. */
static void set_big_estimate(igi_filter *flt)
{
    double lat = (double)nav.lat_rad, rm, rn;
    ft_radii(lat, &rm, &rn);
    set_x(flt, IGI_ST_DLON, 7000.0 / ((rn + (double)nav.alt_ft) * cos(lat)));
    set_x(flt, IGI_ST_DLAT, -6500.0 / (rm + (double)nav.alt_ft));
    set_x(flt, IGI_ST_DH, 1300.0);
    set_x(flt, IGI_ST_DVE, 3.0);
    set_x(flt, IGI_ST_DVN, -2.0);
    set_x(flt, IGI_ST_DVZ, 0.5);
    set_x(flt, IGI_ST_TU, 1000.0);
    set_x(flt, IGI_ST_TRU, 2.0);
}

/* Best-estimate geodetic point, in double, from the filter's own values. */
static void best_point(const igi_filter *flt, double *lat, double *lon, double *h,
                       double v[3])
{
    int k;
    *lat = (double)flt->nav_x.lat_rad - (double)flt->x[IGI_ST_DLAT] / (double)flt->scale[IGI_ST_DLAT];
    *lon = (double)flt->nav_x.lon_rad - (double)flt->x[IGI_ST_DLON] / (double)flt->scale[IGI_ST_DLON];
    *h = (double)flt->nav_x.alt_ft - (double)flt->x[IGI_ST_DH];
    for (k = 0; k < 3; ++k) {
        v[k] = (double)flt->nav_x.v_enu_fps[k] - (double)flt->x[IGI_ST_DVE + k];
    }
}

static void to_double3(const igi_real a[3], double b[3])
{
    b[0] = (double)a[0];
    b[1] = (double)a[1];
    b[2] = (double)a[2];
}

/* A satellite at (az, el), range 7e7 ft, moving 8000 ft/s north-ish and
 * 6000 ft/s east-ish plus 2000 ft/s along the line of sight. */
static void sat_state(double az_deg, double el_deg, igi_real s[3], igi_real vs[3])
{
    double lat = (double)nav.lat_rad, lon = (double)nav.lon_rad;
    double e[3], n[3], u[3], los[3], r[3];
    int k;
    ft_sat_at(lat, lon, (double)nav.alt_ft, az_deg * FT_DEG, el_deg * FT_DEG, 7.0e7, s);
    ft_enu_axes(lat, lon, e, n, u);
    ft_ecef(lat, lon, (double)nav.alt_ft, r);
    for (k = 0; k < 3; ++k) {
        los[k] = ((double)s[k] - r[k]) / 7.0e7;
    }
    for (k = 0; k < 3; ++k) {
        vs[k] = (igi_real)(8000.0 * n[k] + 6000.0 * e[k] + 2000.0 * los[k]);
    }
}

/* x = 0: both modes linearize at the INS point.  Velocity and clock entries
 * are identical; position entries differ exactly by the radius ratios
 * (RM+h)/a (latitude, -0.10 % here) and (RN+h)/a (longitude, +0.27 %). */
static void test_legacy_and_best_gradients_differ_only_by_radii(void)
{
    static igi_filter fl, fb;
    igi_real s[3], vs[3], hl[IGI_FILTER_MAX_STATES], hb[IGI_FILTER_MAX_STATES];
    igi_real zl, zb;
    double rm, rn, h = (double)nav.alt_ft, lat = (double)nav.lat_rad;
    const double rel = IGI_REAL_IS_FLOAT ? 2.0e-6 : 1.0e-12;
    const double az[3] = { 0.0, 120.0, 250.0 }, el[3] = { 30.0, 60.0, 15.0 };
    size_t i;
    int k;

    ft_radii(lat, &rm, &rn);
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&fl, IGI_DESIGN_A, IGI_LIN_LEGACY, &nav));
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&fb, IGI_DESIGN_A, IGI_LIN_BEST_ESTIMATE, &nav));
    for (k = 0; k < 3; ++k) {
        sat_state(az[k], el[k], s, vs);
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_predict_pr(&fl, s, hl, &zl));
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_predict_pr(&fb, s, hb, &zb));
        TEST_ASSERT_DOUBLE_WITHIN(rel * fabs((double)hl[IGI_ST_DLAT]),
                                  (double)hl[IGI_ST_DLAT] * (rm + h) / FT_A_FT,
                                  (double)hb[IGI_ST_DLAT]);
        TEST_ASSERT_DOUBLE_WITHIN(rel * fabs((double)hl[IGI_ST_DLON]),
                                  (double)hl[IGI_ST_DLON] * (rn + h) / FT_A_FT,
                                  (double)hb[IGI_ST_DLON]);
        TEST_ASSERT_DOUBLE_WITHIN(rel, (double)hl[IGI_ST_DH], (double)hb[IGI_ST_DH]);
        TEST_ASSERT_TRUE(hl[IGI_ST_TU] == IGI_R(1.0) && hb[IGI_ST_TU] == IGI_R(1.0));
        /* within 0.3 % of each other where they should agree */
        TEST_ASSERT_DOUBLE_WITHIN(0.003 * fabs((double)hl[IGI_ST_DLAT]),
                                  (double)hl[IGI_ST_DLAT], (double)hb[IGI_ST_DLAT]);
        TEST_ASSERT_DOUBLE_WITHIN(0.003 * fabs((double)hl[IGI_ST_DLON]),
                                  (double)hl[IGI_ST_DLON], (double)hb[IGI_ST_DLON]);
        /* zero estimate: both predict 0 */
        TEST_ASSERT_TRUE(zl == IGI_R(0.0) && zb == IGI_R(0.0));

        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_predict_prr(&fl, s, vs, hl, &zl));
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_predict_prr(&fb, s, vs, hb, &zb));
        for (i = IGI_ST_DVE; i <= IGI_ST_DVZ; ++i) {
            TEST_ASSERT_DOUBLE_WITHIN(rel, (double)hl[i], (double)hb[i]);
        }
        TEST_ASSERT_TRUE(hl[IGI_ST_TRU] == IGI_R(1.0) && hb[IGI_ST_TRU] == IGI_R(1.0));
        TEST_ASSERT_DOUBLE_WITHIN(0.003 * fabs((double)hl[IGI_ST_DLAT]) + 1e-9,
                                  (double)hl[IGI_ST_DLAT], (double)hb[IGI_ST_DLAT]);
    }
}

/*
 * Best-estimate pseudo-range gradient = derivative of rho(best) w.r.t. the
 * state, by central differences of the double WGS-84 range (steps 1e-7 rad,
 * 1 ft: rounding 7e7 * 2e-16 / 1e-7 ~ 1e-1 ft/rad against gradients of
 * ~1e7 ft/rad, i.e. 1e-8 relative).  Tolerance 1e-6 relative (double), 2e-5
 * (float gradient rounding).
 */
static void test_best_pr_gradient_matches_finite_differences(void)
{
    igi_real s[3], vs[3], h[IGI_FILTER_MAX_STATES], zh;
    double sd[3], lat, lon, hb, vb[3], d[3];
    const double rel = IGI_REAL_IS_FLOAT ? 2.0e-5 : 1.0e-6;
    const double step[3] = { 1.0e-7, 1.0e-7, 1.0 };
    int j;

    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, IGI_DESIGN_B, IGI_LIN_BEST_ESTIMATE, &nav));
    set_big_estimate(&f);
    sat_state(40.0, 35.0, s, vs);
    to_double3(s, sd);
    best_point(&f, &lat, &lon, &hb, vb);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_predict_pr(&f, s, h, &zh));
    for (j = 0; j < 3; ++j) {
        double p[3] = { lon, lat, hb }, m[3] = { lon, lat, hb };
        p[j] += step[j];
        m[j] -= step[j];
        /* z(x) = rho(INS - x) - rho(INS) + tu: dz/dx = -drho/dgeo at best */
        d[j] = -(ft_range(sd, p[1], p[0], p[2]) - ft_range(sd, m[1], m[0], m[2]))
               / (2.0 * step[j]);
    }
    TEST_ASSERT_DOUBLE_WITHIN(rel * fabs(d[0]), d[0], (double)h[IGI_ST_DLON]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * fabs(d[1]), d[1], (double)h[IGI_ST_DLAT]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * fabs(d[2]) + 1e-9, d[2], (double)h[IGI_ST_DH]);
    TEST_ASSERT_TRUE(h[IGI_ST_TU] == IGI_R(1.0));
}

/*
 * Range-rate gradient (position terms on, the default) against central
 * differences of the double range rate in position (1e-6 rad, 10 ft) and
 * velocity (1 ft/s, exact: linear).  The position entries carry the
 * line-of-sight change and the rotation of the local axes; they are
 * ~1e-4 /s, i.e. > 0.45 ft/s (the noise) for 7000 ft of position error.
 */
static void test_best_prr_gradient_matches_finite_differences(void)
{
    igi_real s[3], vs[3], h[IGI_FILTER_MAX_STATES], zh;
    double sd[3], vsd[3], lat, lon, hb, vb[3], d[6], rm, rn;
    const double rel = IGI_REAL_IS_FLOAT ? 1.0e-4 : 1.0e-6;
    const double step[6] = { 1.0e-6, 1.0e-6, 10.0, 1.0, 1.0, 1.0 };
    int j;

    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, IGI_DESIGN_C, IGI_LIN_BEST_ESTIMATE, &nav));
    set_big_estimate(&f);
    sat_state(300.0, 40.0, s, vs);
    to_double3(s, sd);
    to_double3(vs, vsd);
    best_point(&f, &lat, &lon, &hb, vb);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_predict_prr(&f, s, vs, h, &zh));
    for (j = 0; j < 6; ++j) {
        double p[6] = { lon, lat, hb, vb[0], vb[1], vb[2] };
        double m[6] = { lon, lat, hb, vb[0], vb[1], vb[2] };
        p[j] += step[j];
        m[j] -= step[j];
        d[j] = -(ft_range_rate(sd, vsd, p[1], p[0], p[2], &p[3])
                 - ft_range_rate(sd, vsd, m[1], m[0], m[2], &m[3])) / (2.0 * step[j]);
    }
    for (j = 0; j < 6; ++j) {
        char msg[64];
        (void)snprintf(msg, sizeof msg, "entry %d: fd %.9g", j, d[j]);
        TEST_ASSERT_DOUBLE_WITHIN_MESSAGE(rel * fabs(d[j]) + 1e-12, d[j],
                                          (double)h[IGI_ST_DLON + (size_t)j], msg);
    }
    /* size of the position terms: per ft of north position error */
    ft_radii(lat, &rm, &rn);
    TEST_ASSERT_TRUE(fabs(d[1]) / (rm + hb) * 7000.0 > 0.45);
}

/* prr_position_terms = 0: the report's gradient, velocity and clock only. */
static void test_prr_position_terms_off_is_report_gradient(void)
{
    igi_filter_config cfg;
    igi_real s[3], vs[3], h[IGI_FILTER_MAX_STATES], h_on[IGI_FILTER_MAX_STATES], zh;
    static igi_filter fon;
    size_t i;

    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(IGI_DESIGN_A, &cfg));
    cfg.linearization = IGI_LIN_LEGACY;
    cfg.prr_position_terms = 0;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &nav));
    cfg.prr_position_terms = 1;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&fon, &cfg, &nav));
    sat_state(10.0, 50.0, s, vs);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_predict_prr(&f, s, vs, h, &zh));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_predict_prr(&fon, s, vs, h_on, &zh));
    TEST_ASSERT_TRUE(h[IGI_ST_DLON] == IGI_R(0.0) && h[IGI_ST_DLAT] == IGI_R(0.0)
                     && h[IGI_ST_DH] == IGI_R(0.0));
    TEST_ASSERT_TRUE(h_on[IGI_ST_DLAT] != IGI_R(0.0));
    for (i = IGI_ST_DVE; i <= IGI_ST_DVZ; ++i) {
        TEST_ASSERT_TRUE(h[i] == h_on[i]);
    }
    TEST_ASSERT_TRUE(h[IGI_ST_TRU] == IGI_R(1.0));
    for (i = IGI_ST_EPS_E; i < f.n; ++i) {
        if (i != IGI_ST_TRU) {
            TEST_ASSERT_TRUE(h[i] == IGI_R(0.0));
        }
    }
}

/*
 * Best-estimate prediction against the nonlinear difference computed in
 * double.  Double: 1e-5 ft.  Float: 0.05 ft -- the correction is formed from
 * the 1e4-ft position estimate (relative rounding 6e-8, i.e. ~1e-3 ft); a
 * direct difference of two 7e7-ft float ranges would be off by ~4 ft.
 * The nonlinearity itself (|dr_perp|^2 / 2 rho) is ~0.5 ft here: the linear
 * prediction h.x misses it, the nonlinear one does not.
 */
static void test_best_pr_prediction_is_nonlinear_difference(void)
{
    igi_real s[3], vs[3], h[IGI_FILTER_MAX_STATES], zh;
    double sd[3], lat, lon, hb, vb[3], ref, lin = 0.0;
    const double tol = IGI_REAL_IS_FLOAT ? 0.05 : 1.0e-5;
    size_t i;
    int k;
    const double az[4] = { 0.0, 90.0, 200.0, 300.0 }, el[4] = { 20.0, 45.0, 70.0, 10.0 };

    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, IGI_DESIGN_A, IGI_LIN_BEST_ESTIMATE, &nav));
    set_big_estimate(&f);
    best_point(&f, &lat, &lon, &hb, vb);
    for (k = 0; k < 4; ++k) {
        sat_state(az[k], el[k], s, vs);
        to_double3(s, sd);
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_predict_pr(&f, s, h, &zh));
        ref = ft_range(sd, lat, lon, hb)
            - ft_range(sd, (double)nav.lat_rad, (double)nav.lon_rad, (double)nav.alt_ft)
            + 1000.0;
        TEST_ASSERT_DOUBLE_WITHIN(tol, ref, (double)zh);
        lin = 0.0;
        for (i = 0u; i < f.n; ++i) {
            lin += (double)h[i] * (double)f.x[i] / (double)f.scale[i];
        }
        {   /* the linear form h.x misses the second-order terms, which the
             * prediction keeps: chord drop |d|^2/2R (9600 ft: 2.2 ft) times
             * u_up, LOS curvature |d_perp|^2/2rho (< 0.7 ft), and the
             * 1300-ft altitude change of the 7000-ft lever arm (0.45 ft) */
            char msg[64];
            (void)snprintf(msg, sizeof msg, "h.x - ref = %.4g ft", lin - ref);
            TEST_ASSERT_TRUE_MESSAGE(fabs(lin - ref) < 4.0 && fabs(lin - ref) > 0.05, msg);
        }
    }
}

/* Same for the range rate.  Double 1e-7 ft/s; float 1e-3 ft/s (terms of
 * ~1-5 ft/s formed with relative rounding ~1e-7, 1000x margin kept for the
 * float sat velocity 1e4 ft/s). */
static void test_best_prr_prediction_is_nonlinear_difference(void)
{
    igi_real s[3], vs[3], h[IGI_FILTER_MAX_STATES], zh;
    double sd[3], vsd[3], lat, lon, hb, vb[3], vi[3], ref;
    const double tol = IGI_REAL_IS_FLOAT ? 1.0e-3 : 1.0e-7;
    const double az[3] = { 30.0, 150.0, 260.0 }, el[3] = { 25.0, 55.0, 12.0 };
    int k;

    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, IGI_DESIGN_A, IGI_LIN_BEST_ESTIMATE, &nav));
    set_big_estimate(&f);
    best_point(&f, &lat, &lon, &hb, vb);
    to_double3(nav.v_enu_fps, vi);
    for (k = 0; k < 3; ++k) {
        sat_state(az[k], el[k], s, vs);
        to_double3(s, sd);
        to_double3(vs, vsd);
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_predict_prr(&f, s, vs, h, &zh));
        ref = ft_range_rate(sd, vsd, lat, lon, hb, vb)
            - ft_range_rate(sd, vsd, (double)nav.lat_rad, (double)nav.lon_rad,
                            (double)nav.alt_ft, vi)
            + 2.0;
        TEST_ASSERT_DOUBLE_WITHIN(tol, ref, (double)zh);
    }
}

/*
 * Section 4.1: with a 7000-ft latitude-error estimate and a northern
 * satellite, the legacy prediction h.x (radius a, no altitude) differs from
 * the true change of range by u_n * 7000 ft * (a - (RM+h)) / (RM+h) -- the
 * gradient's radius error -- plus second-order terms the linear form lacks
 * (the 7000-ft chord drops 7000^2 / 2R = 1.2 ft, times u_up = 0.5, and the
 * line-of-sight curvature adds 0.1 ft: tolerance 1 ft); the best-estimate
 * prediction has neither.  This residual bias is what the
 * legacy filter cancels by biasing its latitude estimate.
 */
static void test_legacy_prediction_error_is_radius_error_times_latitude_error(void)
{
    static igi_filter fl, fb;
    igi_real s[3], vs[3], h[IGI_FILTER_MAX_STATES], zl, zb;
    double sd[3], e[3], n[3], u[3], r[3], rm, rn, lat0 = (double)nav.lat_rad;
    double lon0 = (double)nav.lon_rad, h0 = (double)nav.alt_ft, dlat, ref, un = 0.0;
    double expected;
    const double tol_b = IGI_REAL_IS_FLOAT ? 0.05 : 1.0e-5;
    int k;

    ft_radii(lat0, &rm, &rn);
    dlat = 7000.0 / (rm + h0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&fl, IGI_DESIGN_A, IGI_LIN_LEGACY, &nav));
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&fb, IGI_DESIGN_A, IGI_LIN_BEST_ESTIMATE, &nav));
    set_x(&fl, IGI_ST_DLAT, dlat);
    set_x(&fb, IGI_ST_DLAT, dlat);
    sat_state(0.0, 30.0, s, vs);
    to_double3(s, sd);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_predict_pr(&fl, s, h, &zl));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_predict_pr(&fb, s, h, &zb));
    ref = ft_range(sd, (double)fl.nav_x.lat_rad - (double)fl.x[IGI_ST_DLAT] / (double)fl.scale[IGI_ST_DLAT],
                   lon0, h0) - ft_range(sd, lat0, lon0, h0);
    ft_enu_axes(lat0, lon0, e, n, u);
    ft_ecef(lat0, lon0, h0, r);
    for (k = 0; k < 3; ++k) {
        un += (sd[k] - r[k]) * n[k];
    }
    un /= ft_range(sd, lat0, lon0, h0);
    expected = un * 7000.0 * (FT_A_FT - (rm + h0)) / (rm + h0);
    TEST_ASSERT_DOUBLE_WITHIN(1.0, expected,
                              (double)zl - ref);
    TEST_ASSERT_TRUE(fabs(expected) > 3.0);         /* several ft: a visible bias */
    TEST_ASSERT_DOUBLE_WITHIN(tol_b, ref, (double)zb);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_legacy_and_best_gradients_differ_only_by_radii);
    RUN_TEST(test_best_pr_gradient_matches_finite_differences);
    RUN_TEST(test_best_prr_gradient_matches_finite_differences);
    RUN_TEST(test_prr_position_terms_off_is_report_gradient);
    RUN_TEST(test_best_pr_prediction_is_nonlinear_difference);
    RUN_TEST(test_best_prr_prediction_is_nonlinear_difference);
    RUN_TEST(test_legacy_prediction_error_is_radius_error_times_latitude_error);
    return UNITY_END();
}
