/*
 * test_truth_model.c -- the 54-state truth model (host_sim/truth_model.c)
 * as a navigation engineer checks an INS error model: Schuler period,
 * the baro-inertial vertical channel, the tilt biases of Eqs. 4-5 / 4-6,
 * the gyro and accelerometer sign conventions, prescribed realizations,
 * noise statistics, determinism, and the bad-input paths.
 */
#include "unity.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "geodesy.h"
#include "sim_types.h"
#include "truth_model.h"

static sim_source src[TS_COUNT];
static truth_params prm;
static truth_model tm, tm2;
static double Fd[TS_COUNT * TS_COUNT];

void setUp(void)
{
    truth_default_sources(src);
    truth_default_params(&prm);
}

void tearDown(void)
{
}

/* all sources constant zero, noise off, no Section 2.5 derivation */
static void quiet_sources(void)
{
    int i;
    memset(src, 0, sizeof src);
    for (i = 0; i < TS_COUNT; ++i) {
        src[i].model = SRC_CONSTANT;
    }
    prm.noise_on = 0;
    prm.derive_nav_x0 = 0;
}

/* stationary at 42.5 N, sea level: specific force = local gravity, up */
static sim_traj_sample stationary(double t_s)
{
    sim_traj_sample s;
    memset(&s, 0, sizeof s);
    s.t_s = t_s;
    s.lat_rad = 42.5 * SIM_DEG;
    s.fsp_enu_fps2[2] = geo_gravity_fps2(s.lat_rad, 0.0);
    return s;
}

/* run a stationary model for n steps of dt; calls back every step */
static void run_stationary(truth_model *m, int n, double dt,
                           void (*each)(const truth_model *, void *), void *ctx)
{
    int k;
    for (k = 1; k <= n; ++k) {
        sim_traj_sample a = stationary((double)(k - 1) * dt), b = stationary((double)k * dt);
        TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_step(m, &a, &b));
        if (each != NULL) {
            each(m, ctx);
        }
    }
}

/* ---- Schuler ---------------------------------------------------------- */

typedef struct zc_ctx {
    double prev, t_prev;
    double first, last;
    int n;
} zc_ctx;

static void zero_crossings(const truth_model *m, void *vctx)
{
    zc_ctx *c = (zc_ctx *)vctx;
    double e = truth_state(m)[TS_EPS_E], t = truth_time(m);
    if ((e < 0.0) != (c->prev < 0.0)) {
        double tz = c->t_prev + (t - c->t_prev) * c->prev / (c->prev - e);   /* linear */
        if (c->n == 0) {
            c->first = tz;
        }
        c->last = tz;
        c->n++;
    }
    c->prev = e;
    c->t_prev = t;
}

static void test_schuler_period_of_an_initial_tilt_is_84_4_minutes(void)
{
    zc_ctx c;
    sim_traj_sample s0 = stationary(0.0);
    double period_min;
    char msg[80];
    quiet_sources();
    src[TS_EPS_E].x0 = 1.0e-4;                  /* 20.6 arc sec tilt */
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_init(&tm, src, &prm, &s0, 1U));
    memset(&c, 0, sizeof c);
    c.prev = 1.0e-4;
    /* 4 periods (5.6 h) at 1-s steps: the Foucault modulation cos(Omega_z t)
     * has its first zero at 8.9 h, so every crossing is a Schuler one */
    run_stationary(&tm, 4 * 5064, 1.0, zero_crossings, &c);
    TEST_ASSERT_TRUE(c.n >= 7);
    period_min = 2.0 * (c.last - c.first) / (double)(c.n - 1) / 60.0;
    (void)sprintf(msg, "Schuler period measured %.3f min over %d zero crossings", period_min, c.n);
    TEST_MESSAGE(msg);
    TEST_ASSERT_DOUBLE_WITHIN_MESSAGE(0.01 * 84.4, 84.4, period_min, msg);
}

/* ---- vertical channel ------------------------------------------------- */

static void test_baro_loop_settles_dh_on_baro_error_with_100_s_time_constant(void)
{
    /* k1, k2, k3 = 3a, 3a^2, a^3 with a = 0.01/s: a triple pole at -a
     * (Section 2.2: "characteristic time constant of 100 secs").  For a
     * step dhb = 100 ft with dh(0) = dvz(0) = dahat(0) = 0,
     *   dh - dhb = -dhb e^{-at} (1 - 2at + (at)^2/2);
     * the gravity term 2g/R = 3.1e-6 /s^2 (1 % of k2) moves the poles by
     * about 1 %: tolerance 1.5 ft (1.5 % of the step). */
    static const double t_chk[] = {25.0, 50.0, 100.0, 200.0, 400.0, 800.0};
    sim_traj_sample s0 = stationary(0.0);
    double a = 0.01, t = 0.0;
    size_t j;
    quiet_sources();
    src[TS_EPO].x0 = 100.0;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_init(&tm, src, &prm, &s0, 1U));
    for (j = 0; j < sizeof t_chk / sizeof t_chk[0]; ++j) {
        int n = (int)((t_chk[j] - t) / 0.5 + 0.5);
        double at = a * t_chk[j];
        double expect, got;
        int k;
        for (k = 0; k < n; ++k) {
            sim_traj_sample p0 = stationary(t), p1 = stationary(t + 0.5);
            TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_step(&tm, &p0, &p1));
            t += 0.5;
        }
        expect = -100.0 * exp(-at) * (1.0 - 2.0 * at + 0.5 * at * at);
        {
            sim_traj_sample now = stationary(t);
            got = truth_state(&tm)[TS_DH] - truth_baro_error(&tm, &now, NULL);
        }
        TEST_ASSERT_DOUBLE_WITHIN(1.5, expect, got);
    }
}

static void test_vertical_channel_diverges_without_loop_gains(void)
{
    /* k = 0: dh'' = (2g/R) dh, so dh(t) = dh0 cosh(sqrt(2g/R) t) from rest
     * (time constant 570 s).  Earth rate off: its Coriolis loop through dve
     * (-2 Omega_n dvz, then 2 omega_n dve) would lower the rate by 0.2 %.
     * RK4 at 1-s steps: local error (lam dt)^5 / 120 ~ 1e-17; 1e-6 relative
     * is a loose bound on 3000 steps of rounding. */
    sim_traj_sample s0 = stationary(0.0);
    double lam = sqrt(2.0 * SIM_G_FPS2 / SIM_R_SPHERE_FT);
    quiet_sources();
    prm.loop_gains_on = 0;
    prm.omega_rps = 0.0;
    src[TS_DH].x0 = 100.0;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_init(&tm, src, &prm, &s0, 1U));
    run_stationary(&tm, 3000, 1.0, NULL, NULL);
    TEST_ASSERT_DOUBLE_WITHIN(1e-6 * 100.0 * cosh(lam * 3000.0), 100.0 * cosh(lam * 3000.0),
                              truth_state(&tm)[TS_DH]);
    TEST_ASSERT_TRUE(truth_state(&tm)[TS_DH] > 50.0 * 100.0);      /* > 50x growth */
    /* the same start with the LN-15 gains decays: triple pole at 0.01/s,
     * 100 ft * e^{-15} (1 + 15 + 112.5) < 0.01 ft after 1500 s */
    prm.loop_gains_on = 1;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_init(&tm, src, &prm, &s0, 1U));
    run_stationary(&tm, 1500, 1.0, NULL, NULL);
    TEST_ASSERT_DOUBLE_WITHIN(0.05, 0.0, truth_state(&tm)[TS_DH]);
}

/* ---- Eqs. 4-5 and 4-6 --------------------------------------------------- */

static double eq_4_5_arcsec(const double *x, double g)
{
    return (-x[TS_ABY] / g - x[TS_YAX] - x[TS_DGN] / g) / SIM_ARCSEC;
}

static double eq_4_6_arcsec(const double *x, double g)
{
    return (x[TS_ABX] / g - x[TS_XAY] + x[TS_DGE] / g) / SIM_ARCSEC;
}

static void test_velocity_equilibrium_tilts_are_eqs_4_5_and_4_6(void)
{
    /* Rows 4 and 5 of F with dv = 0, dlat = dh = 0 and the default sources:
     * solve dve' = dvn' = 0 for (eps_e, eps_n).  Stationary, level: the
     * result is Eqs. 4-5 / 4-6 with g = f_z exactly (1e-9 arc sec is
     * rounding), and the report's -44 / +46 arc sec to its printed digits. */
    sim_traj_sample s0 = stationary(0.0);
    double b[2] = {0.0, 0.0}, a11, a12, a21, a22, det, ee, en;
    const double *x;
    int j;
    prm.noise_on = 0;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_init(&tm, src, &prm, &s0, 1U));
    x = truth_state(&tm);
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_fill_F(&prm, src, &s0, Fd));
    for (j = TS_EHSF; j < TS_COUNT; ++j) {
        if (j == TS_DAHAT) {
            continue;
        }
        b[0] += Fd[TS_DVE * TS_COUNT + j] * x[j];
        b[1] += Fd[TS_DVN * TS_COUNT + j] * x[j];
    }
    a11 = Fd[TS_DVE * TS_COUNT + TS_EPS_E];
    a12 = Fd[TS_DVE * TS_COUNT + TS_EPS_N];
    a21 = Fd[TS_DVN * TS_COUNT + TS_EPS_E];
    a22 = Fd[TS_DVN * TS_COUNT + TS_EPS_N];
    det = a11 * a22 - a12 * a21;
    ee = (-b[0] * a22 + b[1] * a12) / det / SIM_ARCSEC;
    en = (-a11 * b[1] + a21 * b[0]) / det / SIM_ARCSEC;
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, eq_4_5_arcsec(x, s0.fsp_enu_fps2[2]), ee);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, eq_4_6_arcsec(x, s0.fsp_enu_fps2[2]), en);
    TEST_ASSERT_DOUBLE_WITHIN(0.5, -44.0, ee);
    TEST_ASSERT_DOUBLE_WITHIN(0.5, 46.0, en);
}

typedef struct mean_ctx {
    double se, sn;
    int n;
} mean_ctx;

static void accumulate_tilt(const truth_model *m, void *vctx)
{
    mean_ctx *c = (mean_ctx *)vctx;
    c->se += truth_state(m)[TS_EPS_E];
    c->sn += truth_state(m)[TS_EPS_N];
    c->n++;
}

static void test_stationary_run_oscillates_about_the_eq_4_5_4_6_tilts(void)
{
    /* From zero navigation errors, the accelerometer and gravity sources of
     * Table 2-5 (gyro sources off: Eqs. 4-5/4-6 do not contain them) make
     * the tilt oscillate (Schuler) about the equilibrium; its mean over one
     * period (5064 s) is the equilibrium to < 0.2 arc sec (the averaging
     * window is not an exact number of Foucault-modulated periods). */
    sim_traj_sample s0 = stationary(0.0);
    mean_ctx c;
    int i;
    double g = s0.fsp_enu_fps2[2];
    prm.noise_on = 0;
    prm.derive_nav_x0 = 0;
    for (i = 0; i <= TS_EPS_Z; ++i) {
        src[i].x0 = 0.0;
    }
    src[TS_DAHAT].x0 = 0.0;
    for (i = TS_DXF; i <= TS_ZGY; ++i) {
        src[i].x0 = 0.0;
    }
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_init(&tm, src, &prm, &s0, 1U));
    memset(&c, 0, sizeof c);
    run_stationary(&tm, 5064, 1.0, accumulate_tilt, &c);
    TEST_ASSERT_DOUBLE_WITHIN(0.2, eq_4_5_arcsec(truth_state(&tm), g), c.se / c.n / SIM_ARCSEC);
    TEST_ASSERT_DOUBLE_WITHIN(0.2, eq_4_6_arcsec(truth_state(&tm), g), c.sn / c.n / SIM_ARCSEC);
}

/* ---- sign conventions --------------------------------------------------- */

/* rotate vector v by angle th about axis ax (0 x, 1 y, 2 z), right hand */
static void rotate(int ax, double th, const double v[3], double out[3]);

/* first-order change of unit vector e under a rotation by sgn * theta about
 * axis ax, per radian (central difference: exact to O(theta^2) = 1e-12) */
static void rot_rate(int ax, double sgn, const double e[3], double d[3])
{
    double p[3], m[3], th = 1.0e-6;
    int i;
    rotate(ax, sgn * th, e, p);
    rotate(ax, -sgn * th, e, m);
    for (i = 0; i < 3; ++i) {
        d[i] = (p[i] - m[i]) / (2.0 * th);
    }
}

static void rotate(int ax, double th, const double v[3], double out[3])
{
    int a = (ax + 1) % 3, b = (ax + 2) % 3;
    double c = cos(th), s = sin(th);
    out[ax] = v[ax];
    out[a] = c * v[a] - s * v[b];
    out[b] = s * v[a] + c * v[b];
}

static void test_gyro_terms_follow_the_stated_misalignment_convention(void)
{
    /* Convention (truth_model.h): a gyro misalignment theta rotates the
     * input axis by -theta about the named axis; the resulting gyro error
     * (misaligned axis . w - nominal axis . w), with the scale-factor error
     * GSF (axis . w), is the drift added to eps'.  With Omega = 0 and zero
     * specific force, a north velocity makes the platform rate a pure x
     * rotation, an east velocity a pure y rotation: the F columns of the
     * gyro states must equal that prediction, and be zero elsewhere. */
    static const int mis[3][2] = {{TS_XGY, TS_XGZ}, {TS_YGX, TS_YGZ}, {TS_ZGX, TS_ZGY}};
    static const int mis_axis[3][2] = {{1, 2}, {0, 2}, {0, 1}};
    static const int gsf[3] = {TS_GSFX, TS_GSFY, TS_GSFZ};
    int axis;
    prm.omega_rps = 0.0;
    for (axis = 0; axis < 2; ++axis) {
        sim_traj_sample s;
        double w[3] = {0.0, 0.0, 0.0};
        int g, k, row, col;
        memset(&s, 0, sizeof s);
        s.lat_rad = 42.5 * SIM_DEG;
        if (axis == 0) {
            s.v_enu_fps[1] = 800.0;                 /* w_x = rho_e = -vn/R */
            w[0] = -800.0 / prm.r_ft;
        } else {
            s.v_enu_fps[0] = 800.0;                 /* w_y = rho_n = ve/R */
            w[1] = 800.0 / prm.r_ft;
        }
        s.speed_fps = 800.0;
        TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_fill_F(&prm, src, &s, Fd));
        for (g = 0; g < 3; ++g) {
            double e_g[3] = {0.0, 0.0, 0.0};
            e_g[g] = 1.0;
            /* scale factor: error = GSF * (axis . w) (z gyro: Omega_z = 0 here) */
            TEST_ASSERT_DOUBLE_WITHIN(1e-20, g < 2 ? w[g] : 0.0,
                                      Fd[(TS_EPS_E + g) * TS_COUNT + gsf[g]]);
            for (k = 0; k < 2; ++k) {
                double dn[3], err;
                rot_rate(mis_axis[g][k], -1.0, e_g, dn);
                err = dn[0] * w[0] + dn[1] * w[1];
                for (row = TS_EPS_E; row <= TS_EPS_Z; ++row) {
                    double expect = (row - TS_EPS_E == g) ? err : 0.0;
                    /* |w| = 3.8e-5 rad/s: 1e-15 is the difference's rounding */
                    TEST_ASSERT_DOUBLE_WITHIN(1e-15, expect, Fd[row * TS_COUNT + mis[g][k]]);
                }
            }
        }
        /* no other gyro column responds to a rotation without specific force */
        for (row = TS_EPS_E; row <= TS_EPS_Z; ++row) {
            for (col = TS_DXX; col <= TS_DZYZ; ++col) {
                TEST_ASSERT_TRUE(Fd[row * TS_COUNT + col] == 0.0);
            }
        }
    }
}

static void test_accelerometer_terms_follow_the_right_hand_rule(void)
{
    /* An accelerometer misalignment theta rotates the input axis by +theta
     * about the named axis (right-hand rule, Eq. 2-5): error = misaligned
     * axis . f - nominal axis . f.  Specific force along each platform axis
     * in turn (wander angle 0: x = E, y = N). */
    static const int mis[3][2] = {{TS_XAY, TS_XAZ}, {TS_YAX, TS_YAZ}, {TS_ZAX, TS_ZAY}};
    static const int mis_axis[3][2] = {{1, 2}, {0, 2}, {0, 1}};
    static const int asf[3] = {TS_ASFX, TS_ASFY, TS_ASFZ};
    int fax;
    for (fax = 0; fax < 3; ++fax) {
        sim_traj_sample s = stationary(0.0);
        double f[3] = {0.0, 0.0, 0.0};
        int a, k;
        f[fax] = 40.0;
        s.fsp_enu_fps2[0] = f[0];
        s.fsp_enu_fps2[1] = f[1];
        s.fsp_enu_fps2[2] = f[2];
        TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_fill_F(&prm, src, &s, Fd));
        for (a = 0; a < 3; ++a) {
            double e_a[3] = {0.0, 0.0, 0.0};
            e_a[a] = 1.0;
            TEST_ASSERT_DOUBLE_WITHIN(1e-12, f[a], Fd[(TS_DVE + a) * TS_COUNT + asf[a]]);
            for (k = 0; k < 2; ++k) {
                double dn[3], err;
                rot_rate(mis_axis[a][k], 1.0, e_a, dn);
                err = dn[0] * f[0] + dn[1] * f[1] + dn[2] * f[2];
                /* |f| = 40 ft/s^2: 1e-9 covers the difference's rounding */
                TEST_ASSERT_DOUBLE_WITHIN(1e-9, err, Fd[(TS_DVE + a) * TS_COUNT + mis[a][k]]);
            }
        }
    }
}

static void test_wander_angle_rotates_platform_errors_into_east_north(void)
{
    /* x accelerometer bias with wander angle alpha: df_e = c ABx, df_n = s ABx;
     * y gyro drift: eps_e' = -s DYf, eps_n' = c DYf (Tables 2-2c, 2-2d) */
    sim_traj_sample s = stationary(0.0);
    double al = 0.7;
    s.wander_rad = al;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_fill_F(&prm, src, &s, Fd));
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, cos(al), Fd[TS_DVE * TS_COUNT + TS_ABX]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, sin(al), Fd[TS_DVN * TS_COUNT + TS_ABX]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, -sin(al), Fd[TS_EPS_E * TS_COUNT + TS_DYF]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, cos(al), Fd[TS_EPS_N * TS_COUNT + TS_DYF]);
}

/* ---- sources -------------------------------------------------------------- */

static void test_prescribed_table_replaces_the_markov_model(void)
{
    /* e_po prescribed (0 s, 500 ft) .. (100 s, 800 ft) .. (200 s, 700 ft):
     * at 50 s it is 650 ft exactly (linear interpolation), whatever the
     * Markov model and the noise say */
    sim_traj_sample a, b;
    int k;
    src[TS_EPO].table_len = 3;
    src[TS_EPO].table_t_s[0] = 0.0;
    src[TS_EPO].table_val[0] = 500.0;
    src[TS_EPO].table_t_s[1] = 100.0;
    src[TS_EPO].table_val[1] = 800.0;
    src[TS_EPO].table_t_s[2] = 200.0;
    src[TS_EPO].table_val[2] = 700.0;
    a = stationary(0.0);
    a.speed_fps = 819.0;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_init(&tm, src, &prm, &a, 5U));
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 500.0, truth_state(&tm)[TS_EPO]);
    for (k = 1; k <= 500; ++k) {
        b = a;
        b.t_s = 0.1 * (double)k;
        TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_step(&tm, &a, &b));
        a = b;
    }
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 650.0, truth_state(&tm)[TS_EPO]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 750.0, truth_table_value(&src[TS_EPO], 150.0));
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 700.0, truth_table_value(&src[TS_EPO], 900.0));
}

static void test_noise_statistics_of_random_walk_and_markov_sources(void)
{
    /* 400 seeds, 100 steps of 10 s at 819 ft/s:
     *  - DXf random walk: var(x(T) - x0) = q T;
     *  - e_po Markov (beta = v/250 n.mi.), x0 drawn N(0, sigma^2):
     *    var x(T) = sigma^2 (stationary), E[x(T) x0] = sigma^2 e^{-beta T}.
     * With 400 samples a variance estimate has 7 % (1 sigma) scatter:
     * tolerance 25 % (3.5 sigma); the correlation 0.1 (2 sigma of 1/sqrt(400)). */
    const int runs = 400, steps = 100;
    const double dt = 10.0, T = 1000.0;
    double s_rw = 0.0, s_mk = 0.0, s_cross = 0.0;
    double q = src[TS_DXF].q_density, sig = src[TS_EPO].sigma;
    double beta = 819.0 / src[TS_EPO].corr_dist_ft;
    int r, k;
    src[TS_EPO].draw_x0 = 1;
    src[TS_EPO].sigma0 = sig;
    for (r = 0; r < runs; ++r) {
        sim_traj_sample a = stationary(0.0), b;
        double x0_rw, x0_mk, d;
        a.speed_fps = 819.0;
        TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_init(&tm, src, &prm, &a, (uint64_t)(1000 + r)));
        x0_rw = truth_state(&tm)[TS_DXF];
        x0_mk = truth_state(&tm)[TS_EPO];
        for (k = 1; k <= steps; ++k) {
            b = a;
            b.t_s = dt * (double)k;
            TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_step(&tm, &a, &b));
            a = b;
        }
        d = truth_state(&tm)[TS_DXF] - x0_rw;
        s_rw += d * d;
        s_mk += truth_state(&tm)[TS_EPO] * truth_state(&tm)[TS_EPO];
        s_cross += truth_state(&tm)[TS_EPO] * x0_mk;
    }
    TEST_ASSERT_DOUBLE_WITHIN(0.25 * q * T, q * T, s_rw / runs);
    TEST_ASSERT_DOUBLE_WITHIN(0.25 * sig * sig, sig * sig, s_mk / runs);
    TEST_ASSERT_DOUBLE_WITHIN(0.1, exp(-beta * T), s_cross / runs / (sig * sig));
}

static void test_same_seed_gives_bit_identical_history(void)
{
    /* noise on, initial values drawn: two runs with seed 42 agree bit for
     * bit at every step; seed 43 differs */
    static double h1[200][TS_COUNT], h2[200][TS_COUNT];
    sim_traj_sample a, b;
    int k, i, run;
    for (i = TS_EHSF; i < TS_COUNT; ++i) {
        src[i].draw_x0 = (i != TS_DAHAT);
        if (src[i].sigma0 == 0.0) {
            src[i].sigma0 = 1.0e-6;
        }
    }
    for (run = 0; run < 3; ++run) {
        double (*h)[TS_COUNT] = run == 1 ? h2 : h1;
        a = stationary(0.0);
        a.v_enu_fps[0] = 819.0;
        a.speed_fps = 819.0;
        TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_init(run == 0 ? &tm : &tm2, src, &prm, &a,
                                                   run == 2 ? 43U : 42U));
        for (k = 0; k < 200; ++k) {
            truth_model *m = run == 0 ? &tm : &tm2;
            b = a;
            b.t_s = 0.1 * (double)(k + 1);
            b.fsp_enu_fps2[1] = 30.0 * sin(0.05 * (double)k);
            TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_step(m, &a, &b));
            if (run < 2) {
                memcpy(h[k], truth_state(m), sizeof h[k]);
            } else if (k == 199) {
                TEST_ASSERT_TRUE(memcmp(h1[k], truth_state(m), sizeof h1[k]) != 0);
            }
            a = b;
        }
    }
    TEST_ASSERT_EQUAL_MEMORY(h1, h2, sizeof h1);
}

static void test_baro_error_is_the_sum_of_eq_2_6_terms(void)
{
    /* cruise: 500 + 0.03 * 23335 + 1.54e-4 * 819^2 - 0.25 * vz (vz = 20) */
    sim_traj_sample s = stationary(0.0);
    truth_baro_parts b;
    double tot;
    s.alt_ft = 23335.0;
    s.speed_fps = 819.0;
    s.v_enu_fps[0] = sqrt(819.0 * 819.0 - 400.0);
    s.v_enu_fps[2] = 20.0;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_init(&tm, src, &prm, &s, 1U));
    tot = truth_baro_error(&tm, &s, &b);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 500.0, b.e_po_ft);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 700.05, b.temp_ft);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 1.54e-4 * 819.0 * 819.0, b.sp_ft);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, -5.0, b.lag_ft);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, b.e_po_ft + b.temp_ft + b.sp_ft + b.lag_ft, tot);
    /* Section 2.5: dh(0) = dhb(0) (here with the lag term of Eq. 2-6) */
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, tot, truth_state(&tm)[TS_DH]);
}

static void test_init_state_takes_the_given_vector(void)
{
    double x0[TS_COUNT];
    sim_traj_sample s = stationary(0.0);
    int i;
    for (i = 0; i < TS_COUNT; ++i) {
        x0[i] = 0.001 * (double)(i + 1);
    }
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_init_state(&tm, src, &prm, &s, 9U, x0));
    TEST_ASSERT_EQUAL_MEMORY(x0, truth_state(&tm), sizeof x0);
}

/* ---- bad input ------------------------------------------------------------ */

static void test_step_rejects_null_nonfinite_and_bad_times_changing_nothing(void)
{
    sim_traj_sample a = stationary(0.0), b = stationary(0.1), bad;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_init(&tm, src, &prm, &a, 1U));
    memcpy(&tm2, &tm, sizeof tm);
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_step(NULL, &a, &b));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_step(&tm, NULL, &b));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_step(&tm, &a, NULL));
    bad = b;
    bad.fsp_enu_fps2[1] = NAN;
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_step(&tm, &a, &bad));
    bad = b;
    bad.lat_rad = 0.5 * SIM_PI;                 /* pole: 1/cos L */
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_step(&tm, &a, &bad));
    bad = b;
    bad.speed_fps = -1.0;
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_step(&tm, &a, &bad));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_TIME, truth_step(&tm, &a, &a));       /* dt = 0 */
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_TIME, truth_step(&tm, &b, &a));       /* dt < 0 */
    bad = stationary(0.5);
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_TIME, truth_step(&tm, &b, &bad));     /* not at model time */
    TEST_ASSERT_EQUAL_MEMORY(&tm2, &tm, sizeof tm);
}

static void test_table_source_is_the_table_at_every_step_across_breakpoints(void)
{
    /* the step looks its tables up from the last interval found: the value
     * must be exactly truth_table_value's (same interval, same
     * interpolation) at every step, with steps shorter than the intervals,
     * steps jumping over several breakpoints, and after a re-init */
    static const double tt[8] = {0.0, 0.25, 0.3, 7.0, 7.05, 20.0, 21.0, 40.0};
    static const double tv[8] = {500.0, 510.0, 490.0, 800.0, 805.0, 700.0, 650.0, 900.0};
    sim_traj_sample a, b;
    int k, pass;
    src[TS_EPO].table_len = 8;
    memcpy(src[TS_EPO].table_t_s, tt, sizeof tt);
    memcpy(src[TS_EPO].table_val, tv, sizeof tv);
    for (pass = 0; pass < 2; ++pass) {
        double t = 0.0;
        a = stationary(0.0);
        a.speed_fps = 819.0;
        TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_init(&tm, src, &prm, &a, 5U));
        for (k = 1; k <= 600; ++k) {
            t += (k % 97 == 0) ? 13.3 : 0.07;   /* now and then over several breakpoints */
            b = a;
            b.t_s = t;
            TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_step(&tm, &a, &b));
            TEST_ASSERT_TRUE(truth_state(&tm)[TS_EPO] == truth_table_value(&src[TS_EPO], t));
            a = b;
        }
    }
}

static void test_markov_sources_decay_by_the_integral_of_beta_as_speed_changes(void)
{
    /* noise off: a Markov source decays by exp(-integral of beta).  dge and
     * dgn (same correlation distance: the step shares their coefficients)
     * and dgz by distance, tru by time; speed ramps 819 -> 419 ft/s over
     * 100 s (beta linear within a step, the scheme's integral exact) then
     * holds.  Tolerance 1e-12 relative: 2000 steps of rounding. */
    static const int mk[4] = {TS_DGE, TS_DGN, TS_DGZ, TS_TRU};
    double integral[4] = {0.0, 0.0, 0.0, 0.0}, x0[4];
    sim_traj_sample a, b;
    int k, j;
    prm.noise_on = 0;
    a = stationary(0.0);
    a.speed_fps = 819.0;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_init(&tm, src, &prm, &a, 5U));
    for (j = 0; j < 4; ++j) {
        x0[j] = truth_state(&tm)[mk[j]];
        TEST_ASSERT_TRUE(x0[j] != 0.0);
    }
    for (k = 1; k <= 2000; ++k) {
        b = stationary(0.1 * (double)k);
        b.speed_fps = k <= 1000 ? 819.0 - 0.4 * (double)k : 419.0;
        TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_step(&tm, &a, &b));
        for (j = 0; j < 4; ++j) {
            const sim_source *s = &src[mk[j]];
            double b0 = s->model == SRC_MARKOV_TIME ? s->beta_ps : a.speed_fps / s->corr_dist_ft;
            double b1 = s->model == SRC_MARKOV_TIME ? s->beta_ps : b.speed_fps / s->corr_dist_ft;
            integral[j] += 0.5 * (b1 + b0) * (b.t_s - a.t_s);
            TEST_ASSERT_DOUBLE_WITHIN(1e-12 * fabs(x0[j]), x0[j] * exp(-integral[j]),
                                      truth_state(&tm)[mk[j]]);
        }
        a = b;
    }
}

static void test_nonfinite_in_any_field_of_either_sample_is_rejected_changing_nothing(void)
{
    /* every field the step reads, NaN, +inf and -inf, in the end sample and
     * in a start sample that is not the cached one */
    sim_traj_sample a = stationary(0.0), b = stationary(0.1), c;
    double *fields[2][12];
    const double bad[3] = {NAN, HUGE_VAL, -HUGE_VAL};
    int f, v, w;
    a.speed_fps = b.speed_fps = 819.0;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_init(&tm, src, &prm, &a, 1U));
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_step(&tm, &a, &b));
    memcpy(&tm2, &tm, sizeof tm);
    a = b;
    b = stationary(0.2);
    b.speed_fps = 819.0;
    for (w = 0; w < 2; ++w) {
        sim_traj_sample *s = w == 0 ? &b : &a;
        fields[w][0] = &s->t_s;
        fields[w][1] = &s->lat_rad;
        fields[w][2] = &s->lon_rad;
        fields[w][3] = &s->alt_ft;
        fields[w][4] = &s->v_enu_fps[0];
        fields[w][5] = &s->v_enu_fps[1];
        fields[w][6] = &s->v_enu_fps[2];
        fields[w][7] = &s->speed_fps;
        fields[w][8] = &s->fsp_enu_fps2[0];
        fields[w][9] = &s->fsp_enu_fps2[1];
        fields[w][10] = &s->fsp_enu_fps2[2];
        fields[w][11] = &s->wander_rad;
    }
    for (w = 0; w < 2; ++w) {
        for (f = 0; f < 12; ++f) {
            for (v = 0; v < 3; ++v) {
                double keep = *fields[w][f];
                *fields[w][f] = bad[v];
                c = w == 0 ? b : a;
                TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG,
                                      w == 0 ? truth_step(&tm, &a, &c) : truth_step(&tm, &c, &b));
                *fields[w][f] = keep;
            }
        }
    }
    TEST_ASSERT_EQUAL_MEMORY(&tm2, &tm, sizeof tm);
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_step(&tm, &a, &b));
}

static void test_init_rejects_invalid_sources_and_inputs(void)
{
    sim_traj_sample s = stationary(0.0), bad = s;
    double x0[TS_COUNT];
    memset(x0, 0, sizeof x0);
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_init(NULL, src, &prm, &s, 1U));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_init(&tm, NULL, &prm, &s, 1U));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_init(&tm, src, NULL, &s, 1U));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_init(&tm, src, &prm, NULL, 1U));
    bad.alt_ft = INFINITY;
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_init(&tm, src, &prm, &bad, 1U));
    prm.r_ft = 0.0;
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_init(&tm, src, &prm, &s, 1U));
    truth_default_params(&prm);
    src[TS_DGE].sigma = -1.0;                   /* negative sigma */
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_init(&tm, src, &prm, &s, 1U));
    truth_default_sources(src);
    src[TS_EPO].corr_dist_ft = 0.0;             /* Markov in distance, d = 0 */
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_init(&tm, src, &prm, &s, 1U));
    truth_default_sources(src);
    src[TS_DXF].q_density = -1e-20;             /* negative density */
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_init(&tm, src, &prm, &s, 1U));
    truth_default_sources(src);
    src[TS_ABX].model = (sim_source_model)99;   /* unknown model */
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_init(&tm, src, &prm, &s, 1U));
    truth_default_sources(src);
    src[TS_DH].table_len = 2;                   /* table on a navigation state */
    src[TS_DH].table_t_s[1] = 1.0;
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_init(&tm, src, &prm, &s, 1U));
    truth_default_sources(src);
    src[TS_EPO].table_len = 2;                  /* non-increasing table times */
    src[TS_EPO].table_t_s[0] = 5.0;
    src[TS_EPO].table_t_s[1] = 5.0;
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_init(&tm, src, &prm, &s, 1U));
    src[TS_EPO].table_len = SIM_MAX_TABLE + 1;  /* too long */
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_init(&tm, src, &prm, &s, 1U));
    truth_default_sources(src);
    src[TS_CSP].x0 = NAN;
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_init(&tm, src, &prm, &s, 1U));
    truth_default_sources(src);
    x0[TS_DVE] = NAN;                           /* explicit state not finite */
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_init_state(&tm, src, &prm, &s, 1U, x0));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_init_state(&tm, src, &prm, &s, 1U, NULL));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_fill_F(&prm, src, &bad, Fd));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_fill_F(&prm, src, &s, NULL));
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_schuler_period_of_an_initial_tilt_is_84_4_minutes);
    RUN_TEST(test_baro_loop_settles_dh_on_baro_error_with_100_s_time_constant);
    RUN_TEST(test_vertical_channel_diverges_without_loop_gains);
    RUN_TEST(test_velocity_equilibrium_tilts_are_eqs_4_5_and_4_6);
    RUN_TEST(test_stationary_run_oscillates_about_the_eq_4_5_4_6_tilts);
    RUN_TEST(test_gyro_terms_follow_the_stated_misalignment_convention);
    RUN_TEST(test_accelerometer_terms_follow_the_right_hand_rule);
    RUN_TEST(test_wander_angle_rotates_platform_errors_into_east_north);
    RUN_TEST(test_prescribed_table_replaces_the_markov_model);
    RUN_TEST(test_table_source_is_the_table_at_every_step_across_breakpoints);
    RUN_TEST(test_markov_sources_decay_by_the_integral_of_beta_as_speed_changes);
    RUN_TEST(test_noise_statistics_of_random_walk_and_markov_sources);
    RUN_TEST(test_same_seed_gives_bit_identical_history);
    RUN_TEST(test_baro_error_is_the_sum_of_eq_2_6_terms);
    RUN_TEST(test_init_state_takes_the_given_vector);
    RUN_TEST(test_step_rejects_null_nonfinite_and_bad_times_changing_nothing);
    RUN_TEST(test_nonfinite_in_any_field_of_either_sample_is_rejected_changing_nothing);
    RUN_TEST(test_init_rejects_invalid_sources_and_inputs);
    return UNITY_END();
}
