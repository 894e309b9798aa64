/*
 * test_filter_model.c -- the filter's F and Q against the report's
 * equations, computed independently here in double:
 *  - the 9x9 navigation block (Table 2-2a, docs/spec/truth_model.md section 2 fix) against a
 *    numerical Jacobian of the spherical-earth navigation equations
 *    (lon' = ve/(r cos L), L' = vn/r, h' = vz, v' = f - (2 Omega + rho) x v
 *    + g(h), eps' = -omega x eps + d omega) -- the table is not retyped;
 *  - printed entries F42, F52, F63, F92 and row 1 col 2 = rho_z / cos L;
 *  - vertical channel and altimeter columns per design (Table 2-2b,
 *    Eqs. 3-6, 3-8, 3-14, 3-17), gyro columns with the wander angle
 *    (Table 2-2c), clock (Fig. 3-1);
 *  - Q: Eqs. 3-1, 3-2, 3-3, 3-7, gyro random walks, 3-11/3-13, 3-16, 3-27,
 *    with the report's numbers written here (not taken from the config);
 *  - the accumulated Phi against exp(F T), and the scaling ranges.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "unity.h"
#include "igi_internal.h"
#include "filter_test_util.h"

void setUp(void) {}
void tearDown(void) {}

/* Nav state of the F tests: h = 0 so that the report's constant R equals
 * the r = R + h of the nonlinear equations differentiated here. */
static const double T_LAT = 42.5 * FT_DEG;
static const double T_VE = 700.0, T_VN = -300.0, T_VZ = 50.0;
static const double T_FE = 3.0, T_FN = -5.0, T_FZ = 35.0;
static const double T_WANDER = 0.3;

/* x = (lon, lat, h, ve, vn, vz): rates of the navigation equations. */
static void nav_rates(const double x[6], const double fsp[3], double xd[6],
                      double omega[3])
{
    const double R = FT_A_FT, r = R + x[2];
    const double lat = x[1], ve = x[3], vn = x[4], vz = x[5];
    const double rho[3] = { -vn / r, ve / r, ve * tan(lat) / r };
    const double W[3] = { 0.0, FT_OMEGA * cos(lat), FT_OMEGA * sin(lat) };
    double a[3];
    int k;
    for (k = 0; k < 3; ++k) {
        a[k] = 2.0 * W[k] + rho[k];
        omega[k] = rho[k] + W[k];
    }
    xd[0] = ve / (r * cos(lat));
    xd[1] = vn / r;
    xd[2] = vz;
    xd[3] = fsp[0] - (a[1] * vz - a[2] * vn);
    xd[4] = fsp[1] - (a[2] * ve - a[0] * vz);
    xd[5] = fsp[2] - (a[0] * vn - a[1] * ve) - FT_G * (R / r) * (R / r);
}

/* Expected F (report units) at h = 0: numerical Jacobian for the navigation
 * and attitude-rate terms, plus the structural entries. */
static void expected_f(igi_design design, double E[IGI_NS][IGI_NS])
{
    const double x0[6] = { -71.0 * FT_DEG, T_LAT, 0.0, T_VE, T_VN, T_VZ };
    const double fsp[3] = { T_FE, T_FN, T_FZ };
    const double step[6] = { 1e-4, 1e-4, 1000.0, 1.0, 1.0, 1.0 };
    const double ca = cos(T_WANDER), sa = sin(T_WANDER);
    double xd0[6], om0[3];
    int i, j;

    memset(E, 0, sizeof(double) * IGI_NS * IGI_NS);
    nav_rates(x0, fsp, xd0, om0);
    for (j = 0; j < 6; ++j) {
        double xp[6], xm[6], dp[6], dm[6], op[3], om[3];
        memcpy(xp, x0, sizeof xp);
        memcpy(xm, x0, sizeof xm);
        xp[j] += step[j];
        xm[j] -= step[j];
        nav_rates(xp, fsp, dp, op);
        nav_rates(xm, fsp, dm, om);
        for (i = 0; i < 6; ++i) {
            E[i][j] = (dp[i] - dm[i]) / (2.0 * step[j]);
        }
        for (i = 0; i < 3; ++i) {       /* d omega / dx drives eps' */
            E[IGI_ST_EPS_E + i][j] = (op[i] - om[i]) / (2.0 * step[j]);
        }
    }
    /* eps' = -omega x eps */
    E[IGI_ST_EPS_E][IGI_ST_EPS_N] = om0[2];
    E[IGI_ST_EPS_E][IGI_ST_EPS_Z] = -om0[1];
    E[IGI_ST_EPS_N][IGI_ST_EPS_E] = -om0[2];
    E[IGI_ST_EPS_N][IGI_ST_EPS_Z] = om0[0];
    E[IGI_ST_EPS_Z][IGI_ST_EPS_E] = om0[1];
    E[IGI_ST_EPS_Z][IGI_ST_EPS_N] = -om0[0];
    /* dv' = f x eps */
    E[IGI_ST_DVE][IGI_ST_EPS_N] = -fsp[2];
    E[IGI_ST_DVE][IGI_ST_EPS_Z] = fsp[1];
    E[IGI_ST_DVN][IGI_ST_EPS_E] = fsp[2];
    E[IGI_ST_DVN][IGI_ST_EPS_Z] = -fsp[0];
    E[IGI_ST_DVZ][IGI_ST_EPS_E] = -fsp[1];
    E[IGI_ST_DVZ][IGI_ST_EPS_N] = fsp[0];
    /* Table 2-2c lower-left: platform drifts rotated by alpha */
    E[IGI_ST_EPS_E][IGI_ST_DXF] = ca;
    E[IGI_ST_EPS_E][IGI_ST_DYF] = -sa;
    E[IGI_ST_EPS_N][IGI_ST_DXF] = sa;
    E[IGI_ST_EPS_N][IGI_ST_DYF] = ca;
    E[IGI_ST_EPS_Z][IGI_ST_DZF] = 1.0;
    /* Fig. 3-1 */
    E[IGI_ST_TU][IGI_ST_TRU] = 1.0;
    E[IGI_ST_TRU][IGI_ST_TRU] = -1.0 / 7200.0;
    /* Table 2-2b, Eq. 3-6 (h = 0 here: h e_hsf, h e_seff columns vanish) */
    E[IGI_ST_DH][IGI_ST_DH] += -3.0e-2;
    E[IGI_ST_DVZ][IGI_ST_DH] += -3.0e-4;
    E[IGI_ST_DVZ][IGI_ST_DAZ] = -1.0;
    E[IGI_ST_DAZ][IGI_ST_DH] = 1.0e-6;
    if (design == IGI_DESIGN_D) {
        /* platform (x at alpha from east) to E, N: dv' += C ab */
        E[IGI_ST_DVE][IGI_ST_D_ABX] = ca;
        E[IGI_ST_DVE][IGI_ST_D_ABY] = -sa;
        E[IGI_ST_DVN][IGI_ST_D_ABX] = sa;
        E[IGI_ST_DVN][IGI_ST_D_ABY] = ca;
    }
    if ((design == IGI_DESIGN_A) || (design == IGI_DESIGN_D)) {
        double v = sqrt(T_VE * T_VE + T_VN * T_VN + T_VZ * T_VZ);
        E[IGI_ST_DH][IGI_ST_A_EPO] = 3.0e-2;
        E[IGI_ST_DVZ][IGI_ST_A_EPO] = 3.0e-4;
        E[IGI_ST_DAZ][IGI_ST_A_EPO] = -1.0e-6;
        E[IGI_ST_A_EPO][IGI_ST_A_EPO] = -v / (250.0 * FT_NMI);
        E[IGI_ST_A_EHSF][IGI_ST_A_EHSF] = -1.0 / 7200.0;
        if (design == IGI_DESIGN_D) {
            /* Eq. 2-6: delta h_b's c_sp v^2, v the 3-D speed; c_sp constant */
            E[IGI_ST_DH][IGI_ST_D_CSP] = 3.0e-2 * v * v;
            E[IGI_ST_DVZ][IGI_ST_D_CSP] = 3.0e-4 * v * v;
            E[IGI_ST_DAZ][IGI_ST_D_CSP] = -1.0e-6 * v * v;
        }
    } else if (design == IGI_DESIGN_B) {
        E[IGI_ST_DH][IGI_ST_B_EBH] = 3.0e-2;
        E[IGI_ST_DVZ][IGI_ST_B_EBH] = 3.0e-4;
        E[IGI_ST_DAZ][IGI_ST_B_EBH] = -1.0e-6;
    }
    (void)xd0;
}

/* Firmware F in report units at (lat, alt, v, f, wander). */
static size_t firmware_f(igi_design design, double lat, double alt,
                         const double v[3], const double fsp[3], double wander,
                         double F[IGI_NS][IGI_NS])
{
    static igi_real fs[IGI_NS][IGI_NS];  /* zero outside the spans build_f writes */
    unsigned char f_lo[IGI_NS], f_hi[IGI_NS];
    igi_real scale[IGI_FILTER_MAX_STATES], vr[3], fr[3];
    igi_filter_config cfg;
    size_t n = 0u, i, j;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));
    cfg.design = design;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_scales(design, &n, scale));
    for (i = 0u; i < 3u; ++i) {
        vr[i] = (igi_real)v[i];
        fr[i] = (igi_real)fsp[i];
    }
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_build_f(&cfg, n, scale, (igi_real)lat,
                                                    (igi_real)alt, vr, fr,
                                                    (igi_real)wander, fs, f_lo, f_hi));
    for (i = 0u; i < IGI_NS; ++i) {
        for (j = 0u; j < IGI_NS; ++j) {
            F[i][j] = (i < n && j < n)
                ? (double)fs[i][j] * (double)scale[j] / (double)scale[i] : 0.0;
        }
    }
    return n;
}

/*
 * Every entry of F against the independent expectation.  Tolerance per entry:
 * relative 2e-6 (central differences with the steps above are exact for the
 * quadratic velocity terms; the truncation in lat/h is ~1e-8 relative, the
 * rounding noise ~1e-10 relative) plus, in float, the float rounding of F
 * (relative 1e-6) -- and an absolute floor of 1e-15 in report units for the
 * entries the Jacobian gives as rounding noise around an exact zero.
 */
static void check_design_f(igi_design design)
{
    static double E[IGI_NS][IGI_NS], F[IGI_NS][IGI_NS];
    const double v[3] = { T_VE, T_VN, T_VZ }, fsp[3] = { T_FE, T_FN, T_FZ };
    char msg[96];
    size_t n, i, j;
    double rel = IGI_REAL_IS_FLOAT ? 2.0e-5 : 2.0e-6;

    expected_f(design, E);
    n = firmware_f(design, T_LAT, 0.0, v, fsp, T_WANDER, F);
    for (i = 0u; i < n; ++i) {
        for (j = 0u; j < n; ++j) {
            double tol = rel * fabs(E[i][j]) + 1.0e-15;
            if (!(fabs(F[i][j] - E[i][j]) <= tol)) {
                (void)snprintf(msg, sizeof msg, "F[%u][%u] = %.9g, expected %.9g",
                               (unsigned)i, (unsigned)j, F[i][j], E[i][j]);
                TEST_FAIL_MESSAGE(msg);
            }
        }
    }
}

static void test_f_design_a_every_entry_matches_independent_model(void)
{
    check_design_f(IGI_DESIGN_A);
}

static void test_f_design_b_every_entry_matches_independent_model(void)
{
    check_design_f(IGI_DESIGN_B);
}

static void test_f_design_c_every_entry_matches_independent_model(void)
{
    check_design_f(IGI_DESIGN_C);
}

/* D: A's entries plus ab_x, ab_y in the dve, dvn rows at wander 0.3 rad
 * (cos and sin both nonzero); the ab rows zero (random walks). */
static void test_f_design_d_every_entry_matches_independent_model(void)
{
    static double F[IGI_NS][IGI_NS];
    const double v[3] = { T_VE, T_VN, T_VZ }, fsp[3] = { T_FE, T_FN, T_FZ };
    const double rel = IGI_REAL_IS_FLOAT ? 2.0e-7 : 1.0e-15;
    size_t j;
    check_design_f(IGI_DESIGN_D);
    TEST_ASSERT_EQUAL_UINT(20u, firmware_f(IGI_DESIGN_D, T_LAT, 0.0, v, fsp, T_WANDER, F));
    TEST_ASSERT_DOUBLE_WITHIN(rel, cos(0.3), F[IGI_ST_DVE][IGI_ST_D_ABX]);
    TEST_ASSERT_DOUBLE_WITHIN(rel, -sin(0.3), F[IGI_ST_DVE][IGI_ST_D_ABY]);
    TEST_ASSERT_DOUBLE_WITHIN(rel, sin(0.3), F[IGI_ST_DVN][IGI_ST_D_ABX]);
    TEST_ASSERT_DOUBLE_WITHIN(rel, cos(0.3), F[IGI_ST_DVN][IGI_ST_D_ABY]);
    for (j = 0u; j < IGI_NS; ++j) {
        TEST_ASSERT_TRUE(F[IGI_ST_D_ABX][j] == 0.0);
        TEST_ASSERT_TRUE(F[IGI_ST_D_ABY][j] == 0.0);
        if (j != IGI_ST_DVE && j != IGI_ST_DVN) {
            TEST_ASSERT_TRUE(F[j][IGI_ST_D_ABX] == 0.0);
            TEST_ASSERT_TRUE(F[j][IGI_ST_D_ABY] == 0.0);
        }
        /* c_sp: a random constant (zero row), in delta h_b only (dh, dvz, daz) */
        TEST_ASSERT_TRUE(F[IGI_ST_D_CSP][j] == 0.0);
        if (j != IGI_ST_DH && j != IGI_ST_DVZ && j != IGI_ST_DAZ) {
            TEST_ASSERT_TRUE(F[j][IGI_ST_D_CSP] == 0.0);
        }
    }
}

/* Printed Table 2-3 formulas at cruise altitude (R constant, as printed). */
static void test_f_table_2_2a_printed_entries_at_cruise(void)
{
    static double F[IGI_NS][IGI_NS];
    const double v[3] = { T_VE, T_VN, T_VZ }, fsp[3] = { T_FE, T_FN, T_FZ };
    const double R = FT_A_FT, L = T_LAT, ve = T_VE, vn = T_VN, vz = T_VZ;
    const double rho_e = -vn / R, rho_n = ve / R, rho_z = ve * tan(L) / R;
    const double Om_n = FT_OMEGA * cos(L), Om_z = FT_OMEGA * sin(L), kz = vz / R;
    const double rel = IGI_REAL_IS_FLOAT ? 2.0e-6 : 1.0e-12;
    const double F42 = 2.0 * (Om_n * vn + Om_z * vz) + rho_n * vn / (cos(L) * cos(L));
    const double F52 = -2.0 * Om_n * ve - rho_n * ve / (cos(L) * cos(L));
    const double F63 = 2.0 * FT_G / R - (rho_n * rho_n + rho_e * rho_e);
    const double F92 = rho_n + Om_n + rho_z * tan(L);
    const double F43 = rho_z * rho_e + rho_n * kz;

    (void)firmware_f(IGI_DESIGN_B, L, 23335.0, v, fsp, 0.0, F);
    /* docs/spec/truth_model.md section 2: row 1 col 2 is rho_z / cos L (the OCR's rho_e is wrong) */
    TEST_ASSERT_DOUBLE_WITHIN(rel * fabs(rho_z / cos(L)), rho_z / cos(L),
                              F[IGI_ST_DLON][IGI_ST_DLAT]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * fabs(F42), F42, F[IGI_ST_DVE][IGI_ST_DLAT]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * fabs(F43), F43, F[IGI_ST_DVE][IGI_ST_DH]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * fabs(F52), F52, F[IGI_ST_DVN][IGI_ST_DLAT]);
    /* vertical channel adds -k2 to F63 */
    TEST_ASSERT_DOUBLE_WITHIN(rel * fabs(F63 - 3.0e-4), F63 - 3.0e-4,
                              F[IGI_ST_DVZ][IGI_ST_DH]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * fabs(F92), F92, F[IGI_ST_EPS_Z][IGI_ST_DLAT]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * fabs(tan(L) / R), tan(L) / R,
                              F[IGI_ST_EPS_Z][IGI_ST_DVE]);
}

/* Table 2-2b with each design's delta h_b at h = 23335 ft. */
static void test_f_vertical_channel_altimeter_columns_per_design(void)
{
    static double F[IGI_NS][IGI_NS];
    const double v[3] = { 819.0, 0.0, 0.0 }, fsp[3] = { 0.0, 0.0, FT_G };
    const double h = 23335.0, k1 = 3.0e-2, k2 = 3.0e-4, k3 = 1.0e-6;
    const double rel = IGI_REAL_IS_FLOAT ? 2.0e-6 : 1.0e-12;
    const double dhb_a[2] = { 1.0, h };      /* Eq. 3-8 */

    size_t k;
    (void)firmware_f(IGI_DESIGN_A, T_LAT, h, v, fsp, 0.0, F);
    for (k = 0u; k < 2u; ++k) {
        size_t c = IGI_ST_ALT0 + k;
        TEST_ASSERT_DOUBLE_WITHIN(rel * k1 * dhb_a[k], k1 * dhb_a[k], F[IGI_ST_DH][c]);
        TEST_ASSERT_DOUBLE_WITHIN(rel * k2 * dhb_a[k], k2 * dhb_a[k], F[IGI_ST_DVZ][c]);
        TEST_ASSERT_DOUBLE_WITHIN(rel * k3 * dhb_a[k], -k3 * dhb_a[k], F[IGI_ST_DAZ][c]);
    }
    TEST_ASSERT_DOUBLE_WITHIN(rel * 819.0 / (250.0 * FT_NMI), -819.0 / (250.0 * FT_NMI),
                              F[IGI_ST_A_EPO][IGI_ST_A_EPO]);       /* Eq. 3-10 */

    (void)firmware_f(IGI_DESIGN_B, T_LAT, h, v, fsp, 0.0, F);      /* Eq. 3-14 */
    TEST_ASSERT_DOUBLE_WITHIN(rel * k1, k1, F[IGI_ST_DH][IGI_ST_B_EBH]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * k2, k2, F[IGI_ST_DVZ][IGI_ST_B_EBH]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * k3, -k3, F[IGI_ST_DAZ][IGI_ST_B_EBH]);
    TEST_ASSERT_TRUE(F[IGI_ST_B_EBH][IGI_ST_B_EBH] == 0.0);        /* random walk */

    (void)firmware_f(IGI_DESIGN_C, T_LAT, h, v, fsp, 0.0, F);      /* Eq. 3-17 */
    TEST_ASSERT_DOUBLE_WITHIN(rel * k1 * h, k1 * h, F[IGI_ST_DH][IGI_ST_C_ESEFF]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * k2 * h, k2 * h, F[IGI_ST_DVZ][IGI_ST_C_ESEFF]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * k3 * h, -k3 * h, F[IGI_ST_DAZ][IGI_ST_C_ESEFF]);
    TEST_ASSERT_TRUE(F[IGI_ST_C_ESEFF][IGI_ST_C_ESEFF] == 0.0);
    /* common vertical-channel entries */
    TEST_ASSERT_DOUBLE_WITHIN(rel * k1, -k1, F[IGI_ST_DH][IGI_ST_DH]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * k3, k3, F[IGI_ST_DAZ][IGI_ST_DH]);
    TEST_ASSERT_DOUBLE_WITHIN(rel, -1.0, F[IGI_ST_DVZ][IGI_ST_DAZ]);
}

/* ---- Q ------------------------------------------------------------------ */

static void firmware_q_floor(igi_design design, double floor_rad2ps, const igi_cycle *c,
                             double q[IGI_NS])
{
    igi_real scale[IGI_FILTER_MAX_STATES], qs[IGI_FILTER_MAX_STATES];
    igi_filter_config cfg;
    size_t n = 0u, i;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));
    cfg.design = design;
    cfg.tilt_q_floor_rad2ps = (igi_real)floor_rad2ps;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_scales(design, &n, scale));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_q(&cfg, n, scale, c, qs));
    for (i = 0u; i < IGI_NS; ++i) {
        q[i] = (i < n) ? (double)qs[i] / ((double)scale[i] * (double)scale[i]) : 0.0;
    }
}

static void firmware_q(igi_design design, const igi_cycle *c, double q[IGI_NS])
{
    firmware_q_floor(design, 0.0, c, q);
}

static void make_cycle(igi_cycle *c, double dt, double v, double dvh, double h, double dh)
{
    c->dt_s = (igi_real)dt;
    c->speed_fps = (igi_real)v;
    c->dvh_fps = (igi_real)dvh;
    c->alt_ft = (igi_real)h;
    c->dalt_ft = (igi_real)dh;
    c->dfz_fps2 = IGI_R(0.0);
    c->dfh_fps2 = IGI_R(0.0);
}

/* Design D's Q of a 5-s cycle of a 3-g turn whose mean specific force
 * changed by dfz = 2 ft/s^2 (up) and |dfh| = 40 ft/s^2 from the previous
 * cycle's: every term of the contract, with the numbers of Table 2-5 and
 * Eq. 3-1 written here.  At 819 ft/s d_gh / v = 74 s is below the
 * Schuler time sqrt(R / g) = 806 s. */
static void test_q_design_d_terms_in_a_turn_with_a_change_of_specific_force(void)
{
    igi_cycle c;
    double q[IGI_NS];
    const double dt = 5.0, v = 819.0, dvh = 3.0 * FT_G * 5.0, h = 23335.0;
    const double arcsec = FT_PI / (180.0 * 3600.0);
    const double smax = 8.73e-4, sasd = 0.3 * FT_DEG_HR / FT_G;
    const double q_vel = smax * smax * 2.0 * v * dvh + 5e-5 * 5e-5 * (dt / 0.2); /* Eq. 3-1 */
    const double tau_h = 10.0 * FT_NMI / v;
    const double q_ge = 2.0 * (26.0 * FT_UG) * (26.0 * FT_UG) * tau_h * dt;
    const double q_gn = 2.0 * (17.0 * FT_UG) * (17.0 * FT_UG) * tau_h * dt;
    const double q_att = sasd * sasd * 2.0 * v * dvh;        /* Eq. 3-2 */
    const double sgz = 35.0 * FT_UG, dgz = 60.0 * FT_NMI;
    const double q_daz = (10.0 * FT_UG) * (10.0 * FT_UG) / 3600.0 * dt
                         + 2.0 * (v / dgz) * sgz * sgz * dt;
    const double mis_v = 30.0 * arcsec;
    /* sigma_mis_h 0 by default: Eq. 3-1's sigma_max term has that error */
    const double q_ab = (10.0 * FT_UG) * (10.0 * FT_UG) / 3600.0 * dt + pow(mis_v * 2.0, 2.0);
    const double qpo = 2.0 * (v / (250.0 * FT_NMI)) * 500.0 * 500.0 * dt;
    const double qsf = 2.0 * (1.0 / 7200.0) * 0.03 * 0.03 * dt;
    const double rel = IGI_REAL_IS_FLOAT ? 1.0e-5 : 1.0e-12;
    size_t i;

    make_cycle(&c, dt, v, dvh, h, 0.0);
    c.dfz_fps2 = IGI_R(2.0);
    c.dfh_fps2 = IGI_R(40.0);
    firmware_q(IGI_DESIGN_D, &c, q);
    TEST_ASSERT_DOUBLE_WITHIN(rel * (q_vel + q_ge), q_vel + q_ge, q[IGI_ST_DVE]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * (q_vel + q_gn), q_vel + q_gn, q[IGI_ST_DVN]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * q_vel, q_vel, q[IGI_ST_DVZ]);
    TEST_ASSERT_TRUE(q[IGI_ST_D_CSP] == 0.0);                 /* c_sp: a constant */
    for (i = IGI_ST_EPS_E; i <= IGI_ST_EPS_Z; ++i) {
        TEST_ASSERT_DOUBLE_WITHIN(rel * q_att, q_att, q[i]);
    }
    TEST_ASSERT_DOUBLE_WITHIN(rel * q_daz, q_daz, q[IGI_ST_DAZ]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * qpo, qpo, q[IGI_ST_D_EPO]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * qsf, qsf, q[IGI_ST_D_EHSF]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * q_ab, q_ab, q[IGI_ST_D_ABX]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * q_ab, q_ab, q[IGI_ST_D_ABY]);
    /* the change terms dominate the bias walk here (a check of the case) */
    TEST_ASSERT_TRUE(q_ab > 100.0 * (10.0 * FT_UG) * (10.0 * FT_UG) / 3600.0 * dt);

    /* no change of specific force: only the random walk of ABx, ABy */
    c.dfz_fps2 = IGI_R(0.0);
    c.dfh_fps2 = IGI_R(0.0);
    firmware_q(IGI_DESIGN_D, &c, q);
    TEST_ASSERT_DOUBLE_WITHIN(rel * 2.876e-11 * dt, (10.0 * FT_UG) * (10.0 * FT_UG) / 3600.0 * dt,
                              q[IGI_ST_D_ABX]);
}

/* A, B, C keep Eq. 3-1 and Eq. 3-7 alone on daz, bit for bit whatever D's
 * fields (the report's Q); D's vertical velocity Q is A's, its level ones
 * A's plus the gravity deflections. */
static void test_q_designs_a_b_c_ignore_design_d_terms(void)
{
    const igi_design d[3] = { IGI_DESIGN_A, IGI_DESIGN_B, IGI_DESIGN_C };
    igi_real scale[IGI_FILTER_MAX_STATES], q0[IGI_FILTER_MAX_STATES];
    igi_real q1[IGI_FILTER_MAX_STATES];
    igi_filter_config cfg;
    igi_cycle c;
    double qa[IGI_NS], qd[IGI_NS];
    size_t n = 0u, k, i;
    make_cycle(&c, 5.0, 819.0, 3.0 * FT_G * 5.0, 23335.0, 0.0);
    c.dfz_fps2 = IGI_R(2.0);
    c.dfh_fps2 = IGI_R(40.0);
    firmware_q(IGI_DESIGN_A, &c, qa);
    firmware_q(IGI_DESIGN_D, &c, qd);
    TEST_ASSERT_TRUE(qa[IGI_ST_DVZ] == qd[IGI_ST_DVZ]);
    TEST_ASSERT_TRUE(qa[IGI_ST_DVE] < qd[IGI_ST_DVE]);
    TEST_ASSERT_TRUE(qa[IGI_ST_DVN] < qd[IGI_ST_DVN]);
    TEST_ASSERT_TRUE(qa[IGI_ST_DAZ] < qd[IGI_ST_DAZ]);
    TEST_ASSERT_DOUBLE_WITHIN(1.0e-5 * qa[IGI_ST_DAZ],
                              (10.0 * FT_UG) * (10.0 * FT_UG) / 3600.0 * 5.0, qa[IGI_ST_DAZ]);
    for (k = 0u; k < 3u; ++k) {
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));
        cfg.design = d[k];
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_scales(d[k], &n, scale));
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_q(&cfg, n, scale, &c, q0));
        cfg.sigma_ge_fps2 = IGI_FILTER_MAX_SIGMA_GZ_FPS2;
        cfg.sigma_gn_fps2 = IGI_FILTER_MAX_SIGMA_GZ_FPS2;
        cfg.d_gh_ft = IGI_FILTER_MIN_D_GH_FT;
        cfg.sigma_mis_h_rad = IGI_FILTER_MAX_SIGMA_MIS_RAD;
        cfg.sigma_gz_fps2 = IGI_FILTER_MAX_SIGMA_GZ_FPS2;
        cfg.sigma0_csp = IGI_R(1.0e-3);
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_q(&cfg, n, scale, &c, q1));
        for (i = 0u; i < IGI_N_MAX; ++i) {
            TEST_ASSERT_TRUE(memcmp(&q0[i], &q1[i], sizeof q0[i]) == 0);
        }
    }
}

/* D's gravity-deflection Q: tau_h = min(d_gh / v, sqrt(R / g)); at v = 0
 * and below d_gh sqrt(g / R) the Schuler cap (no division by zero), above
 * it d_gh / v, and at the speed limit finite and small (no overflow). */
static void test_q_design_d_gravity_deflection_tau_capped_by_schuler_time(void)
{
    const double t_s = sqrt(FT_A_FT / FT_G), dgh = 10.0 * FT_NMI, dt = 5.0;
    const double v[4] = { 0.0, 50.0, 1000.0, 17320.508 };
    const double rel = IGI_REAL_IS_FLOAT ? 1.0e-5 : 1.0e-12;
    igi_real scale[IGI_FILTER_MAX_STATES], qs[IGI_FILTER_MAX_STATES];
    igi_filter_config cfg;
    igi_cycle c;
    double qa[IGI_NS], qd[IGI_NS];
    size_t k, n = 0u;
    for (k = 0u; k < 4u; ++k) {
        const double tau = (v[k] * t_s > dgh) ? dgh / v[k] : t_s;
        const double ge = 2.0 * (26.0 * FT_UG) * (26.0 * FT_UG) * tau * dt;
        const double gn = 2.0 * (17.0 * FT_UG) * (17.0 * FT_UG) * tau * dt;
        make_cycle(&c, dt, v[k], 0.0, 23335.0, 0.0);
        firmware_q(IGI_DESIGN_A, &c, qa);
        firmware_q(IGI_DESIGN_D, &c, qd);
        TEST_ASSERT_TRUE(isfinite(qd[IGI_ST_DVE]) && isfinite(qd[IGI_ST_DVN]));
        TEST_ASSERT_DOUBLE_WITHIN(rel * ge, ge, qd[IGI_ST_DVE] - qa[IGI_ST_DVE]);
        TEST_ASSERT_DOUBLE_WITHIN(rel * gn, gn, qd[IGI_ST_DVN] - qa[IGI_ST_DVN]);
    }
    /* the largest accepted inputs: finite in either precision */
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));
    cfg.design = IGI_DESIGN_D;
    cfg.sigma_ge_fps2 = IGI_FILTER_MAX_SIGMA_GZ_FPS2;
    cfg.sigma_gn_fps2 = IGI_FILTER_MAX_SIGMA_GZ_FPS2;
    cfg.d_gh_ft = IGI_FILTER_MAX_D_ALT_FT;
    cfg.earth_radius_ft = IGI_FILTER_MAX_EARTH_RADIUS_FT;
    cfg.g_fps2 = IGI_FILTER_MIN_G_FPS2;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_scales(IGI_DESIGN_D, &n, scale));
    make_cycle(&c, 600.0, 17320.508, 0.0, 23335.0, 0.0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_q(&cfg, n, scale, &c, qs));
    TEST_ASSERT_TRUE(isfinite(qs[IGI_ST_DVE]) && qs[IGI_ST_DVE] < IGI_R(2.0e5));
    make_cycle(&c, 600.0, 0.0, 0.0, 23335.0, 0.0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_q(&cfg, n, scale, &c, qs));
    TEST_ASSERT_TRUE(isfinite(qs[IGI_ST_DVN]) && qs[IGI_ST_DVN] < IGI_R(2.0e5));
}

/* sigma_mis_h, off by default, adds (sigma_mis_h |dfh|)^2 to ab when set. */
static void test_q_design_d_mis_h_adds_when_set(void)
{
    igi_real scale[IGI_FILTER_MAX_STATES], q0[IGI_FILTER_MAX_STATES];
    igi_real q1[IGI_FILTER_MAX_STATES];
    igi_filter_config cfg;
    igi_cycle c;
    size_t n = 0u;
    const double mh = 8.854623365602692e-4, add = pow(mh * 40.0, 2.0);
    const double rel = IGI_REAL_IS_FLOAT ? 1.0e-5 : 1.0e-12;
    double d;
    make_cycle(&c, 5.0, 819.0, 0.0, 23335.0, 0.0);
    c.dfh_fps2 = IGI_R(40.0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));
    TEST_ASSERT_TRUE(cfg.sigma_mis_h_rad == IGI_R(0.0));
    cfg.design = IGI_DESIGN_D;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_scales(IGI_DESIGN_D, &n, scale));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_q(&cfg, n, scale, &c, q0));
    cfg.sigma_mis_h_rad = (igi_real)mh;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_q(&cfg, n, scale, &c, q1));
    d = ((double)q1[IGI_ST_D_ABX] - (double)q0[IGI_ST_D_ABX])
        / ((double)scale[IGI_ST_D_ABX] * (double)scale[IGI_ST_D_ABX]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * add + (IGI_REAL_IS_FLOAT ? 1.0e-12 : 0.0), add, d);
}

/* The tilt floor: off by default (Q bit for bit as without it); set, it
 * adds floor * dt to eps_e and eps_n only, in every design. */
static void test_tilt_floor_adds_floor_times_dt_to_level_axes_in_every_design(void)
{
    const igi_design d[4] = { IGI_DESIGN_A, IGI_DESIGN_B, IGI_DESIGN_C, IGI_DESIGN_D };
    const double fl = 4.65e-12, dt = 5.0;
    const double rel = IGI_REAL_IS_FLOAT ? 1.0e-5 : 1.0e-12;
    igi_cycle c;
    igi_filter_config cfg;
    double q0[IGI_NS], q1[IGI_NS];
    size_t k, i;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));
    TEST_ASSERT_TRUE(cfg.tilt_q_floor_rad2ps == IGI_R(0.0));
    for (k = 0u; k < 4u; ++k) {
        /* straight flight: Eq. 3-2 gives 0, the floor is all there is */
        make_cycle(&c, dt, 819.0, 0.0, 23335.0, 0.0);
        firmware_q(d[k], &c, q0);
        firmware_q_floor(d[k], fl, &c, q1);
        TEST_ASSERT_TRUE(q0[IGI_ST_EPS_E] == 0.0);
        TEST_ASSERT_DOUBLE_WITHIN(rel * fl * dt, fl * dt, q1[IGI_ST_EPS_E]);
        TEST_ASSERT_DOUBLE_WITHIN(rel * fl * dt, fl * dt, q1[IGI_ST_EPS_N]);
        TEST_ASSERT_TRUE(q1[IGI_ST_EPS_Z] == q0[IGI_ST_EPS_Z]);
        for (i = 0u; i < IGI_NS; ++i) {
            if (i != IGI_ST_EPS_E && i != IGI_ST_EPS_N) {
                TEST_ASSERT_TRUE(q1[i] == q0[i]);
            }
        }
        /* in a turn: the floor adds to Eq. 3-2's term */
        make_cycle(&c, dt, 819.0, 3.0 * FT_G * 5.0, 23335.0, 0.0);
        firmware_q(d[k], &c, q0);
        firmware_q_floor(d[k], fl, &c, q1);
        TEST_ASSERT_DOUBLE_WITHIN(rel * (q0[IGI_ST_EPS_N] + fl * dt),
                                  q0[IGI_ST_EPS_N] + fl * dt, q1[IGI_ST_EPS_N]);
    }
}

/* D's Q from the filter's own accumulation: the first cycle after init
 * has no change of specific force (ab Q = n_abh dt); the second, whose
 * mean specific force differs from the first's, adds the misalignment
 * terms of the change of the cycle means (not of step-to-step noise: the
 * steps of the second cycle alternate, their mean is what counts). */
static void test_q_design_d_from_the_cycle_means_of_two_cycles(void)
{
    static igi_filter flt;
    igi_nav_state nav;
    igi_ins_sample s;
    igi_real q[IGI_FILTER_MAX_STATES];
    const double arcsec = FT_PI / (180.0 * 3600.0);
    const double mis_v = 30.0 * arcsec;
    const double n_abh = (10.0 * FT_UG) * (10.0 * FT_UG) / 3600.0;
    const double rel = IGI_REAL_IS_FLOAT ? 2.0e-5 : 1.0e-9;
    const double rel_dfz = IGI_REAL_IS_FLOAT ? 2.0e-4 : 1.0e-9;
    /* cycle 1: f = (0, 0, g); cycle 2: mean f = (3, -4, g + 1.5) */
    const double f2[3] = { 3.0, -4.0, FT_G + 1.5 };
    double expect;
    int k;
    ft_nav_default(&nav);
    nav.wander_rad = IGI_R(0.2);
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&flt, IGI_DESIGN_D, IGI_LIN_BEST_ESTIMATE, &nav));
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_cycle_straight(&flt, &nav, 50, 0.1));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_process_noise(&flt, q));
    TEST_ASSERT_DOUBLE_WITHIN(rel * n_abh * 5.0, n_abh * 5.0, q[IGI_ST_D_ABX]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * n_abh * 5.0, n_abh * 5.0, q[IGI_ST_D_ABY]);
    for (k = 0; k < 50; ++k) {
        const double w = (k % 2 == 0) ? 1.5 : 0.5;   /* alternating, mean 1 */
        ft_step_straight(&nav, 0.1, &s);
        s.dv_enu_fps[0] = (igi_real)(f2[0] * w * 0.1);
        s.dv_enu_fps[1] = (igi_real)(f2[1] * w * 0.1);
        s.dv_enu_fps[2] = (igi_real)((FT_G + 1.5 * w) * 0.1);
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_ins_sample(&flt, &s));
    }
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_time_update(&flt));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_process_noise(&flt, q));
    /* sigma_mis_h 0 by default: the vertical change alone, dfz = 1.5 the
     * difference of two cycle means near g, each a float sum of 50 steps
     * (relative ~5e-5 in float, squared here) */
    expect = n_abh * 5.0 + pow(mis_v * 1.5, 2.0);
    TEST_ASSERT_DOUBLE_WITHIN(rel_dfz * expect, expect, q[IGI_ST_D_ABX]);
    TEST_ASSERT_DOUBLE_WITHIN(rel_dfz * expect, expect, q[IGI_ST_D_ABY]);
}

/* Common states: Eqs. 3-1, 3-2, 3-3, 3-7 and the gyro random walks, for a
 * 5-s cycle of a 3-g turn (|dv_h| = 3 g * 5 s). */
static void test_q_common_states_follow_eqs_3_1_3_2_3_3_3_7(void)
{
    igi_cycle c;
    double q[IGI_NS];
    const double dt = 5.0, v = 819.0, dvh = 3.0 * FT_G * 5.0;
    const double smax = 8.73e-4, sasd = 0.3 * FT_DEG_HR / FT_G;
    const double qv = smax * smax * 2.0 * v * dvh + 5e-5 * 5e-5 * (dt / 0.2);
    const double qa = sasd * sasd * 2.0 * v * dvh;
    const double qaz = (10.0 * FT_UG) * (10.0 * FT_UG) / 3600.0 * dt;
    const double qtru = 2.0 * (1.0 / 7200.0) * 10.0 * 10.0 * dt;
    const double qgxy = (0.003 * FT_DEG_HR) * (0.003 * FT_DEG_HR) / 3600.0 * dt;
    const double qgz = (0.005 * FT_DEG_HR) * (0.005 * FT_DEG_HR) / 3600.0 * dt;
    const double rel = IGI_REAL_IS_FLOAT ? 1.0e-5 : 1.0e-12;
    size_t i;

    make_cycle(&c, dt, v, dvh, 20000.0, -300.0);
    firmware_q(IGI_DESIGN_A, &c, q);
    for (i = IGI_ST_DLON; i <= IGI_ST_DH; ++i) {
        TEST_ASSERT_TRUE_MESSAGE(q[i] == 0.0, "no position process noise (Section 3.1)");
    }
    for (i = IGI_ST_DVE; i <= IGI_ST_DVZ; ++i) {
        TEST_ASSERT_DOUBLE_WITHIN(rel * qv, qv, q[i]);
    }
    for (i = IGI_ST_EPS_E; i <= IGI_ST_EPS_Z; ++i) {
        TEST_ASSERT_DOUBLE_WITHIN(rel * qa, qa, q[i]);
    }
    TEST_ASSERT_DOUBLE_WITHIN(rel * dt, 1.0 * dt, q[IGI_ST_TU]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * qtru, qtru, q[IGI_ST_TRU]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * qgxy, qgxy, q[IGI_ST_DXF]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * qgxy, qgxy, q[IGI_ST_DYF]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * qgz, qgz, q[IGI_ST_DZF]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * qaz, qaz, q[IGI_ST_DAZ]);
    /* Section 3.1 quotes N_DXF = (2.42e-10 rad/s)^2/s, 3 digits of 2.424e-10:
     * the same to 0.5 % */
    TEST_ASSERT_DOUBLE_WITHIN(0.005 * qgxy, 2.42e-10 * 2.42e-10 * dt, q[IGI_ST_DXF]);
}

/* Straight and level: the maneuver terms vanish, the velocity floor stays. */
static void test_q_straight_flight_keeps_only_velocity_floor(void)
{
    igi_cycle c;
    double q[IGI_NS];
    const double rel = IGI_REAL_IS_FLOAT ? 1.0e-5 : 1.0e-12;
    const double floor_q = 5e-5 * 5e-5 * (5.0 / 0.2);
    make_cycle(&c, 5.0, 819.0, 0.0, 23335.0, 0.0);
    firmware_q(IGI_DESIGN_B, &c, q);
    TEST_ASSERT_DOUBLE_WITHIN(rel * floor_q, floor_q, q[IGI_ST_DVE]);
    TEST_ASSERT_TRUE(q[IGI_ST_EPS_E] == 0.0);
}

static void test_q_design_a_markov_states_eqs_3_11_3_13(void)
{
    igi_cycle c;
    double q[IGI_NS];
    const double rel = IGI_REAL_IS_FLOAT ? 1.0e-5 : 1.0e-12;
    const double qpo = 2.0 * (819.0 / (250.0 * FT_NMI)) * 500.0 * 500.0 * 5.0;
    const double qsf = 2.0 * (1.0 / 7200.0) * 0.03 * 0.03 * 5.0;
    make_cycle(&c, 5.0, 819.0, 10.0, 23335.0, 500.0);
    firmware_q(IGI_DESIGN_A, &c, q);
    TEST_ASSERT_DOUBLE_WITHIN(rel * qpo, qpo, q[IGI_ST_A_EPO]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * qsf, qsf, q[IGI_ST_A_EHSF]);
}

static void test_q_design_b_eq_3_16_in_a_dive(void)
{
    igi_cycle c;
    double q[IGI_NS];
    const double rel = IGI_REAL_IS_FLOAT ? 1.0e-5 : 1.0e-12;
    const double h = 15000.0, dh = -1200.0;
    const double qbh = 2.0 * (900.0 / (250.0 * FT_NMI)) * 500.0 * 500.0 * 5.0
                     + 0.03 * 0.03 * 2.0 * h * fabs(dh);
    make_cycle(&c, 5.0, 900.0, 40.0, h, dh);
    firmware_q(IGI_DESIGN_B, &c, q);
    TEST_ASSERT_DOUBLE_WITHIN(rel * qbh, qbh, q[IGI_ST_B_EBH]);
}

static void test_q_design_c_eq_3_27_in_a_climb(void)
{
    igi_cycle c;
    double q[IGI_NS];
    const double rel = IGI_REAL_IS_FLOAT ? 1.0e-5 : 1.0e-12;
    const double h = 12000.0, dh = 800.0, v = 700.0, dt = 5.0;
    const double qsf = 2.0 * (1.0 / 7200.0) * 0.03 * 0.03 * dt
                     + 2.0 * (v / (250.0 * FT_NMI)) * 500.0 * 500.0 * dt / (h * h)
                     + 500.0 * 500.0 * 2.0 * (1.0 / (h * h * h)) * fabs(dh);
    make_cycle(&c, dt, v, 40.0, h, dh);
    firmware_q(IGI_DESIGN_C, &c, q);
    TEST_ASSERT_DOUBLE_WITHIN(rel * qsf, qsf, q[IGI_ST_C_ESEFF]);
}

/* The documented floor: below min_alt_c_ft (1000 ft) h is held at 1000 ft. */
static void test_q_design_c_floors_altitude_at_min_alt(void)
{
    igi_cycle c;
    double q[IGI_NS];
    const double rel = IGI_REAL_IS_FLOAT ? 1.0e-5 : 1.0e-12;
    const double hf = 1000.0, dh = -50.0, v = 300.0, dt = 5.0;
    const double qsf = 2.0 * (1.0 / 7200.0) * 0.03 * 0.03 * dt
                     + 2.0 * (v / (250.0 * FT_NMI)) * 500.0 * 500.0 * dt / (hf * hf)
                     + 500.0 * 500.0 * 2.0 * fabs(dh) / (hf * hf * hf);
    make_cycle(&c, dt, v, 1.0, 20.0, dh);
    firmware_q(IGI_DESIGN_C, &c, q);
    TEST_ASSERT_DOUBLE_WITHIN(rel * qsf, qsf, q[IGI_ST_C_ESEFF]);
}

/* The Myers-Butler variant (alt_c_model = IGI_ALT_C_RANDOM_CONSTANT): the
 * same climb gives e_seff no driving noise at all, exactly 0, and leaves
 * every other state's Q as the random walk's, bit for bit; the default is
 * the random walk. */
static void test_q_design_c_random_constant_is_exactly_zero(void)
{
    igi_real scale[IGI_FILTER_MAX_STATES], q_rw[IGI_FILTER_MAX_STATES];
    igi_real q_rc[IGI_FILTER_MAX_STATES];
    igi_filter_config cfg;
    igi_cycle c;
    size_t n = 0u, i;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));
    TEST_ASSERT_EQUAL_INT(IGI_ALT_C_RANDOM_WALK, cfg.alt_c_model);
    cfg.design = IGI_DESIGN_C;
    make_cycle(&c, 5.0, 700.0, 40.0, 12000.0, 800.0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_scales(IGI_DESIGN_C, &n, scale));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_q(&cfg, n, scale, &c, q_rw));
    cfg.alt_c_model = IGI_ALT_C_RANDOM_CONSTANT;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_q(&cfg, n, scale, &c, q_rc));
    TEST_ASSERT_TRUE(q_rw[IGI_ST_C_ESEFF] > IGI_R(0.0));
    TEST_ASSERT_TRUE(q_rc[IGI_ST_C_ESEFF] == IGI_R(0.0));
    for (i = 0u; i < n; ++i) {
        if (i != (size_t)IGI_ST_C_ESEFF) {
            TEST_ASSERT_EQUAL_MEMORY(&q_rw[i], &q_rc[i], sizeof q_rw[i]);
        }
    }
}

/* Through init and a time update: with the random constant the filter's
 * last Q of e_seff is exactly 0 and its variance (the U-D diagonal: e_seff
 * is the last state) is unchanged by a cycle of straight flight. */
static void test_random_constant_e_seff_keeps_its_variance_over_a_cycle(void)
{
    static igi_filter f;
    igi_filter_config cfg;
    igi_nav_state nav;
    igi_filter_raw before, after;
    const size_t d = IGI_UD_IDX(IGI_ST_C_ESEFF, IGI_ST_C_ESEFF);
    ft_nav_default(&nav);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));
    cfg.design = IGI_DESIGN_C;
    cfg.alt_c_model = IGI_ALT_C_RANDOM_CONSTANT;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_raw(&f, &before));
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_cycle_straight(&f, &nav, 50, 0.1));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_raw(&f, &after));
    TEST_ASSERT_TRUE(after.q_last[IGI_ST_C_ESEFF] == IGI_R(0.0));
    TEST_ASSERT_TRUE(after.q_last[IGI_ST_DVN] > IGI_R(0.0));
    TEST_ASSERT_EQUAL_MEMORY(&before.ud[d], &after.ud[d], sizeof before.ud[d]);
}

/* Through the API: |dv_h| is the magnitude of the SUMMED increments, v and h
 * are the end-of-cycle INS values, dh the altitude change of the cycle. */
static void test_q_from_accumulated_samples_of_a_turn(void)
{
    static igi_filter f;
    igi_nav_state nav;
    igi_ins_sample s;
    igi_filter_raw raw;
    const double fe = 40.0, fn = -60.0, dt = 0.1;
    const double rel = IGI_REAL_IS_FLOAT ? 2.0e-5 : 1.0e-10;
    double dvh, qv, qbh, v_end;
    int k;

    ft_nav_default(&nav);
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, IGI_DESIGN_B, IGI_LIN_LEGACY, &nav));
    for (k = 0; k < 50; ++k) {
        ft_step_straight(&nav, dt, &s);
        s.dv_enu_fps[0] = (igi_real)(fe * dt);
        s.dv_enu_fps[1] = (igi_real)(fn * dt);
        s.alt_ft = (igi_real)(23335.0 - 4.0 * (k + 1));   /* 200 ft descent */
        s.v_enu_fps[0] = (igi_real)(819.0 + (k + 1));
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_ins_sample(&f, &s));
    }
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_time_update(&f));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_raw(&f, &raw));
    dvh = sqrt(fe * fe + fn * fn) * 5.0;
    v_end = 869.0;
    qv = 8.73e-4 * 8.73e-4 * 2.0 * v_end * dvh + 5e-5 * 5e-5 * (5.0 / 0.2);
    qbh = 2.0 * (v_end / (250.0 * FT_NMI)) * 500.0 * 500.0 * 5.0
        + 0.03 * 0.03 * 2.0 * 23135.0 * 200.0;
    TEST_ASSERT_DOUBLE_WITHIN(rel * qv, qv, (double)raw.q_last[IGI_ST_DVN]);
    TEST_ASSERT_DOUBLE_WITHIN(rel * qbh, qbh, (double)raw.q_last[IGI_ST_B_EBH]);
}

/* ---- Phi accumulation ---------------------------------------------------- */

/* exp(A) by scaling and squaring with a 12-term Taylor series, double. */
static void expm(size_t n, double A[IGI_NS][IGI_NS], double X[IGI_NS][IGI_NS])
{
    static double T[IGI_NS][IGI_NS], Y[IGI_NS][IGI_NS], B[IGI_NS][IGI_NS];
    size_t i, j, k;
    int s, m;
    for (i = 0u; i < n; ++i) {
        for (j = 0u; j < n; ++j) {
            B[i][j] = A[i][j] / 1024.0;            /* 2^-10 */
            X[i][j] = (i == j) ? 1.0 : 0.0;
            T[i][j] = X[i][j];
        }
    }
    for (m = 1; m <= 12; ++m) {
        for (i = 0u; i < n; ++i) {
            for (j = 0u; j < n; ++j) {
                double acc = 0.0;
                for (k = 0u; k < n; ++k) {
                    acc += T[i][k] * B[k][j];
                }
                Y[i][j] = acc / (double)m;
            }
        }
        for (i = 0u; i < n; ++i) {
            for (j = 0u; j < n; ++j) {
                T[i][j] = Y[i][j];
                X[i][j] += T[i][j];
            }
        }
    }
    for (s = 0; s < 10; ++s) {
        for (i = 0u; i < n; ++i) {
            for (j = 0u; j < n; ++j) {
                double acc = 0.0;
                for (k = 0u; k < n; ++k) {
                    acc += X[i][k] * X[k][j];
                }
                Y[i][j] = acc;
            }
        }
        for (i = 0u; i < n; ++i) {
            for (j = 0u; j < n; ++j) {
                X[i][j] = Y[i][j];
            }
        }
    }
}

/*
 * 50 identical 0.1-s steps (a steady turn: constant F) accumulate Phi =
 * (I + F dt + F^2 dt^2/2)^50, which equals exp(5 F) up to the third-order
 * term: |F dt| <= ~0.05 (the f x eps entries in arcsec per ft/s), so the
 * per-step error is ~|F dt|^3/6 = 2e-5 of the largest entries and 50 steps
 * give < 1e-3 relative to max |Phi_ij|; a wrong accumulation (missing
 * F^2, wrong order) is off by > 1e-2.
 */
static void test_phi_accumulates_to_matrix_exponential(void)
{
    static igi_filter f;
    static double A[IGI_NS][IGI_NS], X[IGI_NS][IGI_NS];
    static igi_real fs[IGI_NS][IGI_NS];  /* zero outside the spans build_f writes */
    static igi_real phi[IGI_NS][IGI_NS];
    unsigned char f_lo[IGI_NS], f_hi[IGI_NS];
    igi_nav_state nav;
    igi_ins_sample s;
    double maxabs = 0.0, maxerr = 0.0;
    size_t i, j;
    int k;

    ft_nav_default(&nav);
    nav.alt_ft = IGI_R(20000.0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, IGI_DESIGN_A, IGI_LIN_LEGACY, &nav));
    for (k = 0; k < 50; ++k) {
        s.t_us = 100000 * (int64_t)(k + 1);
        s.dt_s = IGI_R(0.1);
        s.lat_rad = nav.lat_rad;
        s.lon_rad = nav.lon_rad;
        s.alt_ft = nav.alt_ft;
        s.v_enu_fps[0] = IGI_R(600.0);
        s.v_enu_fps[1] = IGI_R(500.0);
        s.v_enu_fps[2] = IGI_R(-30.0);
        s.dv_enu_fps[0] = IGI_R(-6.0);
        s.dv_enu_fps[1] = IGI_R(7.0);
        s.dv_enu_fps[2] = IGI_R(9.0);
        s.wander_rad = IGI_R(0.2);
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_ins_sample(&f, &s));
    }
    {
        const igi_real fsp[3] = { IGI_R(-60.0), IGI_R(70.0), IGI_R(90.0) };
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_build_f(&f.cfg, f.n, f.scale, nav.lat_rad,
                                                        nav.alt_ft, s.v_enu_fps, fsp,
                                                        s.wander_rad, fs, f_lo, f_hi));
    }
    for (i = 0u; i < f.n; ++i) {
        for (j = 0u; j < f.n; ++j) {
            A[i][j] = 5.0 * (double)fs[i][j];
        }
    }
    expm(f.n, A, X);
    ft_phi_dense(&f, phi);
    for (i = 0u; i < f.n; ++i) {
        for (j = 0u; j < f.n; ++j) {
            double e = fabs((double)phi[i][j] - X[i][j]);
            if (fabs(X[i][j]) > maxabs) {
                maxabs = fabs(X[i][j]);
            }
            if (e > maxerr) {
                maxerr = e;
            }
        }
    }
    TEST_ASSERT_TRUE(maxabs > 1.0);
    TEST_ASSERT_DOUBLE_WITHIN(1.0e-3 * maxabs, 0.0, maxerr);
}

/* ---- scaling -------------------------------------------------------------- */

/* Every default initial sigma, in internal units, lies in [1e-2, 1e4]. */
static void test_scaled_initial_sigmas_lie_in_fixed_point_range(void)
{
    const igi_design d[3] = { IGI_DESIGN_A, IGI_DESIGN_B, IGI_DESIGN_C };
    igi_real scale[IGI_FILTER_MAX_STATES];
    igi_filter_config cfg;
    char msg[64];
    size_t n = 0u, i;
    int k;
    for (k = 0; k < 3; ++k) {
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));
        cfg.design = d[k];
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_scales(d[k], &n, scale));
        for (i = 0u; i < n; ++i) {
            double s = (double)FT_SIGMA0(&cfg, i) * (double)scale[i];
            (void)snprintf(msg, sizeof msg, "design %d state %u: %g", k + 1, (unsigned)i, s);
            TEST_ASSERT_TRUE_MESSAGE(s >= 1.0e-2 && s <= 1.0e4, msg);
        }
    }
}

/* F is written only on the per-row spans of igi_model_f_spans (the scratch
 * elsewhere may hold anything: here a sentinel, which must survive exactly;
 * a model term placed outside its span would add to it), and every entry in
 * a span is written (zeroed, then the model's terms).  At a maneuvering,
 * climbing state with wander, for all three designs. */
static void test_f_written_only_inside_its_row_spans(void)
{
    static igi_real fs[IGI_NS][IGI_NS];
    unsigned char lo[IGI_NS], hi[IGI_NS];
    const igi_design designs[3] = { IGI_DESIGN_A, IGI_DESIGN_B, IGI_DESIGN_C };
    const igi_real v[3] = { IGI_R(700.0), IGI_R(-300.0), IGI_R(40.0) };
    const igi_real fsp[3] = { IGI_R(20.0), IGI_R(-15.0), IGI_R(40.0) };
    igi_real scale[IGI_FILTER_MAX_STATES];
    igi_filter_config cfg;
    const igi_real sent = IGI_R(12345.0);
    size_t n = 0u, d, i, j;
    for (d = 0u; d < 3u; ++d) {
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));
        cfg.design = designs[d];
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_scales(designs[d], &n, scale));
        for (i = 0u; i < IGI_NS; ++i) {
            for (j = 0u; j < IGI_NS; ++j) {
                fs[i][j] = sent;
            }
        }
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_build_f(&cfg, n, scale, IGI_R(0.7),
                                                        IGI_R(20000.0), v, fsp, IGI_R(0.3),
                                                        fs, lo, hi));
        for (i = 0u; i < IGI_NS; ++i) {
            for (j = 0u; j < IGI_NS; ++j) {
                int inside = i < n && j >= lo[i] && j < hi[i];
                TEST_ASSERT_TRUE_MESSAGE(inside ? fs[i][j] != sent : fs[i][j] == sent,
                                         "entry written outside its span, or unwritten inside");
            }
        }
    }
}

/* The model's error paths: a dimension outside [common, max] is
 * IGI_ERR_DIMENSION, an angle outside the trig range IGI_ERR_RANGE and an
 * unknown design IGI_ERR_DESIGN, from F, F dt, Q, the spans and the
 * envelope, and F's output is left as it was. */
static void test_model_rejects_bad_dimension_and_unknown_design_unchanged(void)
{
    static igi_real fs[IGI_NS][IGI_NS], fs0[IGI_NS][IGI_NS];
    static igi_real core[IGI_FILTER_PHI_CORE_ROWS][IGI_NS];
    unsigned char lo[IGI_NS], hi[IGI_NS];
    const igi_real v[3] = { IGI_R(700.0), IGI_R(-300.0), IGI_R(40.0) };
    const igi_real fsp[3] = { IGI_R(20.0), IGI_R(-15.0), IGI_R(40.0) };
    igi_real scale[IGI_FILTER_MAX_STATES], env[IGI_FILTER_MAX_STATES];
    igi_real qs[IGI_FILTER_MAX_STATES], diag[IGI_NS], tu_tru = IGI_R(0.0);
    igi_filter_config cfg;
    igi_alt_terms t;
    igi_cycle c;
    size_t n = 0u;
    const size_t bad_n[2] = { IGI_N_COMMON - 1u, IGI_N_MAX + 1u };
    size_t k;
    memset(&c, 0, sizeof c);
    memset(fs, 0x5a, sizeof fs);
    memcpy(fs0, fs, sizeof fs);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_scales(IGI_DESIGN_A, &n, scale));
    for (k = 0u; k < 2u; ++k) {
        TEST_ASSERT_EQUAL_INT(IGI_ERR_DIMENSION, igi_model_f_spans(bad_n[k], lo, hi));
        TEST_ASSERT_EQUAL_INT(IGI_ERR_DIMENSION,
                              igi_model_build_f(&cfg, bad_n[k], scale, IGI_R(0.7),
                                                IGI_R(20000.0), v, fsp, IGI_R(0.3),
                                                fs, lo, hi));
        TEST_ASSERT_EQUAL_MEMORY(fs0, fs, sizeof fs);
        TEST_ASSERT_EQUAL_INT(IGI_ERR_DIMENSION,
                              igi_model_build_fdt(&cfg, bad_n[k], scale, IGI_R(0.1),
                                                  IGI_R(0.7), IGI_R(20000.0), v, fsp,
                                                  IGI_R(0.3), core, diag, &tu_tru));
    }
    /* a latitude / wander angle outside the trig kernel's range */
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE,
                          igi_model_build_fdt(&cfg, n, scale, IGI_R(0.1), IGI_R(100.0),
                                              IGI_R(20000.0), v, fsp, IGI_R(0.3), core, diag,
                                              &tu_tru));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE,
                          igi_model_build_fdt(&cfg, n, scale, IGI_R(0.1), IGI_R(0.7),
                                              IGI_R(20000.0), v, fsp, IGI_R(100.0), core, diag,
                                              &tu_tru));
    cfg.design = (igi_design)7;
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DESIGN, igi_model_envelope(cfg.design, env));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DESIGN,
                          igi_model_alt_terms(&cfg, IGI_R(20000.0), IGI_R(700.0), &t));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DESIGN,
                          igi_model_build_f(&cfg, n, scale, IGI_R(0.7), IGI_R(20000.0), v,
                                            fsp, IGI_R(0.3), fs, lo, hi));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_DESIGN, igi_model_q(&cfg, n, scale, &c, qs));
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_f_written_only_inside_its_row_spans);
    RUN_TEST(test_model_rejects_bad_dimension_and_unknown_design_unchanged);
    RUN_TEST(test_f_design_a_every_entry_matches_independent_model);
    RUN_TEST(test_f_design_b_every_entry_matches_independent_model);
    RUN_TEST(test_f_design_c_every_entry_matches_independent_model);
    RUN_TEST(test_f_design_d_every_entry_matches_independent_model);
    RUN_TEST(test_q_design_d_terms_in_a_turn_with_a_change_of_specific_force);
    RUN_TEST(test_q_designs_a_b_c_ignore_design_d_terms);
    RUN_TEST(test_q_design_d_gravity_deflection_tau_capped_by_schuler_time);
    RUN_TEST(test_q_design_d_mis_h_adds_when_set);
    RUN_TEST(test_tilt_floor_adds_floor_times_dt_to_level_axes_in_every_design);
    RUN_TEST(test_q_design_d_from_the_cycle_means_of_two_cycles);
    RUN_TEST(test_f_table_2_2a_printed_entries_at_cruise);
    RUN_TEST(test_f_vertical_channel_altimeter_columns_per_design);
    RUN_TEST(test_q_common_states_follow_eqs_3_1_3_2_3_3_3_7);
    RUN_TEST(test_q_straight_flight_keeps_only_velocity_floor);
    RUN_TEST(test_q_design_a_markov_states_eqs_3_11_3_13);
    RUN_TEST(test_q_design_b_eq_3_16_in_a_dive);
    RUN_TEST(test_q_design_c_eq_3_27_in_a_climb);
    RUN_TEST(test_q_design_c_floors_altitude_at_min_alt);
    RUN_TEST(test_q_design_c_random_constant_is_exactly_zero);
    RUN_TEST(test_random_constant_e_seff_keeps_its_variance_over_a_cycle);
    RUN_TEST(test_q_from_accumulated_samples_of_a_turn);
    RUN_TEST(test_phi_accumulates_to_matrix_exponential);
    RUN_TEST(test_scaled_initial_sigmas_lie_in_fixed_point_range);
    return UNITY_END();
}
