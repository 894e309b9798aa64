/*
 * test_filter_run.c -- the filter as a whole on synthetic data generated
 * inside the test:
 *  - convergence on a linear truth (x' = F x propagated here, z = H x +
 *    noise with the filter's own legacy gradient, 4 satellites, 8
 *    measurements per 5-s cycle), straight flight then weaving, each design;
 *  - a gated-out measurement leaves the state and U-D bit-identical;
 *  - the covariance stays symmetric positive definite; sigma from U-D equals
 *    the diagonal of the formed P;
 *  - estimate readout: units round-trip, corrected = INS minus estimate;
 *  - time updates without measurements (jamming) grow the sigmas.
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

/* ---- a linear truth ------------------------------------------------------ */

typedef struct truth {
    size_t n;
    double x[IGI_NS];         /* report units */
} truth;

/* x <- exp(F dt) x by a 4th-order Taylor series of mat-vec products, with
 * F (report units) from the model at the step's INS state. */
static void truth_step(truth *t, const igi_filter *flt, const igi_ins_sample *s)
{
    static igi_real fs[IGI_NS][IGI_NS];  /* zero outside the spans build_f writes */
    unsigned char f_lo[IGI_NS], f_hi[IGI_NS];
    igi_real fsp[3];
    double term[IGI_NS], nxt[IGI_NS];
    const double dt = (double)s->dt_s;
    size_t i, j, k;
    int m;
    for (k = 0u; k < 3u; ++k) {
        fsp[k] = (igi_real)((double)s->dv_enu_fps[k] / dt);
    }
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_model_build_f(&flt->cfg, flt->n, flt->scale,
                                                    s->lat_rad, s->alt_ft, s->v_enu_fps,
                                                    fsp, s->wander_rad, fs, f_lo, f_hi));
    memcpy(term, t->x, sizeof term);
    for (m = 1; m <= 4; ++m) {
        for (i = 0u; i < t->n; ++i) {
            double acc = 0.0;
            for (j = 0u; j < t->n; ++j) {
                acc += (double)fs[i][j] * (double)flt->scale[j] / (double)flt->scale[i]
                       * term[j];
            }
            nxt[i] = acc * dt / (double)m;
        }
        for (i = 0u; i < t->n; ++i) {
            term[i] = nxt[i];
            t->x[i] += term[i];
        }
    }
}

static void satellites(const igi_nav_state *nv, int k, igi_real s[3], igi_real vs[3])
{
    static const double az[4] = { 20.0, 110.0, 200.0, 290.0 };
    static const double el[4] = { 70.0, 25.0, 35.0, 20.0 };
    double e[3], n[3], u[3];
    int c;
    ft_sat_at((double)nv->lat_rad, (double)nv->lon_rad, (double)nv->alt_ft,
              az[k] * FT_DEG, el[k] * FT_DEG, 7.0e7, s);
    ft_enu_axes((double)nv->lat_rad, (double)nv->lon_rad, e, n, u);
    for (c = 0; c < 3; ++c) {
        vs[c] = (igi_real)(7000.0 * n[c] - 5000.0 * e[c] + 1000.0 * (double)k * u[c]);
    }
}

static double dotr(const igi_real h[IGI_FILTER_MAX_STATES], const double x[IGI_NS], size_t n)
{
    double acc = 0.0;
    size_t i;
    for (i = 0u; i < n; ++i) {
        acc += (double)h[i] * x[i];
    }
    return acc;
}

/* One 5-s cycle: 50 INS steps (weaving if asked), tu, 8 measurements. */
static void run_cycle(igi_filter *flt, truth *t, int weave, int cycle, int measure,
                      unsigned long *rng)
{
    igi_ins_sample s;
    igi_meas_result res;
    igi_real sat[3], vs[3], h[IGI_FILTER_MAX_STATES], zh;
    int k;
    for (k = 0; k < 50; ++k) {
        ft_step_straight(&nav, 0.1, &s);
        if (weave) {   /* +-2 g lateral specific force, alternating every cycle */
            s.dv_enu_fps[1] = (igi_real)(((cycle % 2) ? 2.0 : -2.0) * FT_G * 0.1);
            s.dv_enu_fps[2] = (igi_real)(2.2 * FT_G * 0.1);
        }
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_ins_sample(flt, &s));
        truth_step(t, flt, &s);
    }
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_time_update(flt));
    if (!measure) {
        return;
    }
    for (k = 0; k < 4; ++k) {
        satellites(&nav, k, sat, vs);
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_predict_pr(flt, sat, h, &zh));
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_pseudorange(
            flt, FT_NOW(flt), sat, (igi_real)(dotr(h, t->x, t->n) + 20.0 * ft_gauss(rng)), &res));
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_predict_prr(flt, sat, vs, h, &zh));
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_range_rate(
            flt, FT_NOW(flt), sat, vs, (igi_real)(dotr(h, t->x, t->n) + 0.45 * ft_gauss(rng)),
            &res));
    }
}

static void truth_init(truth *t, const igi_filter *flt, unsigned long *rng)
{
    size_t i;
    t->n = flt->n;
    for (i = 0u; i < IGI_NS; ++i) {
        t->x[i] = (i < t->n) ? (double)FT_SIGMA0(&flt->cfg, i) * ft_gauss(rng) : 0.0;
    }
}

static int all_d_positive(const igi_filter *flt)
{
    size_t i;
    for (i = 0u; i < flt->n; ++i) {
        if (!(flt->ud[IGI_UD_IDX(i, i)] > IGI_R(0.0))) {
            return 0;
        }
    }
    return 1;
}

/*
 * 60 cycles (300 s): 20 straight, 40 weaving.  Checked at the end: the
 * position, velocity and clock errors lie within 4 sigma (a 1-in-16000
 * event per state for a consistent Gaussian filter; the seed is fixed, so
 * the outcome is deterministic), the horizontal position sigma has come down
 * from ~1 n.mi. to below 30 ft, and every D stayed positive throughout.
 */
static void check_convergence(igi_design design)
{
    truth t;
    igi_filter_estimate est;
    unsigned long rng = 12345ul + (unsigned long)design;
    const size_t chk[] = { IGI_ST_DLON, IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVE,
                           IGI_ST_DVN, IGI_ST_DVZ, IGI_ST_TU, IGI_ST_TRU };
    char msg[96];
    double sig_n_ft;
    size_t i;
    int c;

    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, design, IGI_LIN_LEGACY, &nav));
    truth_init(&t, &f, &rng);
    for (c = 0; c < 60; ++c) {
        run_cycle(&f, &t, c >= 20, c, 1, &rng);
        TEST_ASSERT_TRUE_MESSAGE(all_d_positive(&f), "a D element left (0, inf)");
    }
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &est));
    TEST_ASSERT_EQUAL_UINT(480u, est.n_accepted);
    for (i = 0u; i < sizeof chk / sizeof chk[0]; ++i) {
        size_t k = chk[i];
        double err = (double)est.x[k] - t.x[k];
        (void)snprintf(msg, sizeof msg, "state %u: error %.4g sigma %.4g",
                       (unsigned)k, err, (double)est.sigma[k]);
        TEST_ASSERT_TRUE_MESSAGE(fabs(err) <= 4.0 * (double)est.sigma[k], msg);
    }
    sig_n_ft = (double)est.sigma[IGI_ST_DLAT] * FT_A_FT;
    TEST_ASSERT_TRUE_MESSAGE(sig_n_ft < 30.0, "north sigma did not converge");
    TEST_ASSERT_TRUE((double)est.sigma[IGI_ST_DLON] * FT_A_FT * cos(42.5 * FT_DEG) < 30.0);
}

static void test_converges_on_linear_truth_design_a(void) { check_convergence(IGI_DESIGN_A); }
static void test_converges_on_linear_truth_design_b(void) { check_convergence(IGI_DESIGN_B); }
static void test_converges_on_linear_truth_design_c(void) { check_convergence(IGI_DESIGN_C); }

/* An outlier beyond the gate: IGI_OK, accepted = 0, counted, and x and U-D
 * bit-identical (memcmp); a consistent one right after is accepted. */
static void test_gated_out_measurement_leaves_state_bit_identical(void)
{
    igi_filter_config cfg;
    igi_real x0[IGI_FILTER_MAX_STATES], ud0[IGI_UD_LEN(IGI_FILTER_MAX_STATES)];
    igi_real sat[3], vs[3], h[IGI_FILTER_MAX_STATES], zh;
    igi_meas_result res;
    igi_filter_estimate est;
    truth t;
    unsigned long rng = 99ul;
    int c;

    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));

    cfg.design = IGI_DESIGN_B;
    cfg.linearization = IGI_LIN_LEGACY;
    cfg.gate_sigma = IGI_R(5.0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    truth_init(&t, &f, &rng);
    for (c = 0; c < 10; ++c) {
        run_cycle(&f, &t, 0, c, 1, &rng);
    }
    satellites(&nav, 1, sat, vs);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_predict_pr(&f, sat, h, &zh));
    memcpy(x0, f.x, sizeof x0);
    memcpy(ud0, f.ud, sizeof ud0);

    TEST_ASSERT_EQUAL_INT(IGI_OK,
                          igi_filter_pseudorange(&f, FT_NOW(&f), sat, zh + IGI_R(2000.0), &res));
    TEST_ASSERT_EQUAL_INT(0, res.accepted);
    TEST_ASSERT_TRUE((double)res.norm_innov > 5.0);
    TEST_ASSERT_DOUBLE_WITHIN(1e-3, 2000.0, (double)res.residual);
    TEST_ASSERT_EQUAL_MEMORY(x0, f.x, sizeof x0);
    TEST_ASSERT_EQUAL_MEMORY(ud0, f.ud, sizeof ud0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &est));
    TEST_ASSERT_EQUAL_UINT(1u, est.n_rejected);

    /* a range rate 100 sigma off is rejected as well */
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_predict_prr(&f, sat, vs, h, &zh));
    TEST_ASSERT_EQUAL_INT(IGI_OK,
                          igi_filter_range_rate(&f, FT_NOW(&f), sat, vs, zh - IGI_R(45.0), &res));
    TEST_ASSERT_EQUAL_INT(0, res.accepted);
    TEST_ASSERT_EQUAL_MEMORY(x0, f.x, sizeof x0);
    TEST_ASSERT_EQUAL_MEMORY(ud0, f.ud, sizeof ud0);

    /* 1 sigma off: accepted, state moves */
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_predict_pr(&f, sat, h, &zh));
    TEST_ASSERT_EQUAL_INT(IGI_OK,
                          igi_filter_pseudorange(&f, FT_NOW(&f), sat, zh + IGI_R(20.0), &res));
    TEST_ASSERT_EQUAL_INT(1, res.accepted);
    TEST_ASSERT_TRUE(memcmp(x0, f.x, sizeof x0) != 0);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &est));
    TEST_ASSERT_EQUAL_UINT(2u, est.n_rejected);
}

/* Gate 0 (the report's filter): nothing is rejected by a gate, however far
 * off -- here 500 sigma of noise, 1e4 ft (dh moves ~3,000 ft, inside the
 * state envelope; what would leave it is refused, test_filter_envelope). */
static void test_gate_off_accepts_any_measurement_inside_the_envelope(void)
{
    igi_real sat[3], vs[3];
    igi_meas_result res;
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, IGI_DESIGN_A, IGI_LIN_LEGACY, &nav));
    satellites(&nav, 0, sat, vs);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_pseudorange(&f, FT_NOW(&f), sat, IGI_R(1.0e4), &res));
    TEST_ASSERT_EQUAL_INT(1, res.accepted);
    TEST_ASSERT_TRUE(IGI_FABS(res.norm_innov) > IGI_R(3.5));   /* 3.69: a 3-sigma gate would reject it */
}

/*
 * After the converged, weaving run: P (formed once) symmetric to rounding,
 * positive diagonal, |correlations| <= 1 (+ rounding), and sigma_i from the
 * U-D factors equals sqrt(P_ii) (relative 1e-12 double, 1e-5 float).
 */
static void test_covariance_positive_and_sigmas_match_formed_p(void)
{
    static igi_real P[IGI_FILTER_MAX_STATES * IGI_FILTER_MAX_STATES];
    igi_filter_estimate est;
    truth t;
    unsigned long rng = 7ul;
    const double rel = IGI_REAL_IS_FLOAT ? 1.0e-5 : 1.0e-12;
    size_t i, j, n;
    int c;

    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, IGI_DESIGN_A, IGI_LIN_LEGACY, &nav));
    truth_init(&t, &f, &rng);
    for (c = 0; c < 30; ++c) {
        run_cycle(&f, &t, c >= 5, c, 1, &rng);
    }
    n = f.n;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_covariance(&f, P, IGI_FILTER_MAX_STATES));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &est));
    for (i = 0u; i < n; ++i) {
        double pii = (double)P[i * IGI_FILTER_MAX_STATES + i];
        TEST_ASSERT_TRUE(pii > 0.0);
        TEST_ASSERT_DOUBLE_WITHIN(rel * sqrt(pii), sqrt(pii), (double)est.sigma[i]);
        for (j = 0u; j < n; ++j) {
            double pij = (double)P[i * IGI_FILTER_MAX_STATES + j];
            double pji = (double)P[j * IGI_FILTER_MAX_STATES + i];
            double pjj = (double)P[j * IGI_FILTER_MAX_STATES + j];
            double sc = sqrt(pii * pjj);
            TEST_ASSERT_DOUBLE_WITHIN(rel * 10.0 * sc, pij, pji);
            TEST_ASSERT_TRUE(fabs(pij) <= sc * (1.0 + 1.0e-4));
        }
    }
}

/* Readout in report units: sigma after init = sigma0; x and corrected nav. */
static void test_estimate_readout_round_trips_units(void)
{
    igi_filter_config cfg;
    igi_filter_estimate est;
    igi_filter_raw raw;
    const double rel = IGI_REAL_IS_FLOAT ? 1.0e-6 : 1.0e-14;
    const double xs[5] = { 3.3e-4, -2.9e-4, 1234.0, 4.5, 2.0e-8 };
    const size_t xi[5] = { IGI_ST_DLON, IGI_ST_DLAT, IGI_ST_DH, IGI_ST_DVN, IGI_ST_DZF };
    size_t i;

    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_default_config(&cfg));

    cfg.design = IGI_DESIGN_C;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_init(&f, &cfg, &nav, &ft_scratch));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &est));
    TEST_ASSERT_EQUAL_UINT(IGI_FILTER_COMMON_STATES + 1u, (unsigned)est.n_states); /* C: 16 */
    TEST_ASSERT_EQUAL_INT(IGI_DESIGN_C, est.design);
    for (i = 0u; i < est.n_states; ++i) {
        TEST_ASSERT_DOUBLE_WITHIN(rel * (double)FT_SIGMA0(&cfg, i), (double)FT_SIGMA0(&cfg, i),
                                  (double)est.sigma[i]);
        TEST_ASSERT_TRUE(est.x[i] == IGI_R(0.0));
    }
    /* internal scales: the literal values of docs/state_scaling.md (printed
     * there to 7-10 digits: relative tolerance 1e-7, and float rounding) */
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_raw(&f, &raw));
    TEST_ASSERT_DOUBLE_WITHIN(20925646.33 * 1e-7, 20925646.33, (double)raw.scale[IGI_ST_DLON]);
    TEST_ASSERT_DOUBLE_WITHIN(20925646.33 * 1e-7, 20925646.33, (double)raw.scale[IGI_ST_DLAT]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 1.0, (double)raw.scale[IGI_ST_DH]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 1.0, (double)raw.scale[IGI_ST_DVN]);
    TEST_ASSERT_DOUBLE_WITHIN(206264.806 * 1e-7, 206264.806, (double)raw.scale[IGI_ST_EPS_Z]);
    TEST_ASSERT_DOUBLE_WITHIN(2.06264806e8 * 1e-7, 2.06264806e8, (double)raw.scale[IGI_ST_DXF]);
    TEST_ASSERT_DOUBLE_WITHIN(31080.997 * 1e-7, 31080.997, (double)raw.scale[IGI_ST_DAZ]);
    TEST_ASSERT_DOUBLE_WITHIN(1000.0 * 1e-7, 1000.0, (double)raw.scale[IGI_ST_C_ESEFF]);
    /* sigma of e_seff in milli-units, internally: 36.87 (docs/state_scaling.md,
     * printed to 4 digits) */
    TEST_ASSERT_DOUBLE_WITHIN(0.005, 36.87,
                              sqrt((double)raw.ud[IGI_UD_IDX(IGI_ST_C_ESEFF, IGI_ST_C_ESEFF)]));

    for (i = 0u; i < 5u; ++i) {
        f.x[xi[i]] = (igi_real)(xs[i] * (double)f.scale[xi[i]]);
    }
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &est));
    for (i = 0u; i < 5u; ++i) {
        TEST_ASSERT_DOUBLE_WITHIN(fabs(xs[i]) * (IGI_REAL_IS_FLOAT ? 3e-7 : 1e-15),
                                  xs[i], (double)est.x[xi[i]]);
    }
    TEST_ASSERT_TRUE(est.corrected.lat_rad == nav.lat_rad - est.x[IGI_ST_DLAT]);
    TEST_ASSERT_TRUE(est.corrected.lon_rad == nav.lon_rad - est.x[IGI_ST_DLON]);
    TEST_ASSERT_TRUE(est.corrected.alt_ft == nav.alt_ft - est.x[IGI_ST_DH]);
    TEST_ASSERT_TRUE(est.corrected.v_enu_fps[1] == nav.v_enu_fps[1] - est.x[IGI_ST_DVN]);
    TEST_ASSERT_TRUE(est.corrected.v_enu_fps[0] == nav.v_enu_fps[0]);
    TEST_ASSERT_TRUE(est.ins.lat_rad == nav.lat_rad);
}

/* Baro error readout = the design's delta h_b at the INS altitude. */
static void test_baro_error_follows_design_expression(void)
{
    igi_filter_estimate est;
    const double h = (double)nav.alt_ft;
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, IGI_DESIGN_A, IGI_LIN_LEGACY, &nav));
    f.x[IGI_ST_A_EPO] = IGI_R(700.0);
    f.x[IGI_ST_A_EHSF] = IGI_R(25.0);          /* milli-units: 0.025 */
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &est));
    TEST_ASSERT_DOUBLE_WITHIN(1e-3, 700.0 + 0.025 * h, (double)est.baro_error_ft);
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, IGI_DESIGN_C, IGI_LIN_LEGACY, &nav));
    f.x[IGI_ST_C_ESEFF] = IGI_R(79.0);         /* 0.079 */
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &est));
    TEST_ASSERT_DOUBLE_WITHIN(1e-2, 0.079 * h, (double)est.baro_error_ft);
    /* D: e_po + h e_hsf + c_sp v^2 (Eq. 2-6), v the 3-D speed of x */
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, IGI_DESIGN_D, IGI_LIN_LEGACY, &nav));
    f.x[IGI_ST_D_EPO] = IGI_R(700.0);
    f.x[IGI_ST_D_EHSF] = IGI_R(25.0);          /* 0.025 */
    f.x[IGI_ST_D_CSP] = IGI_R(120.0);          /* micro-units: 1.2e-4 */
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &est));
    {
        const double v2 = (double)nav.v_enu_fps[0] * (double)nav.v_enu_fps[0]
                          + (double)nav.v_enu_fps[1] * (double)nav.v_enu_fps[1]
                          + (double)nav.v_enu_fps[2] * (double)nav.v_enu_fps[2];
        TEST_ASSERT_TRUE(v2 > 1.0e4);
        TEST_ASSERT_DOUBLE_WITHIN(1e-2, 700.0 + 0.025 * h + 1.2e-4 * v2,
                                  (double)est.baro_error_ft);
    }
}

/* Jamming: time updates only.  The position sigmas grow (velocity error
 * and process noise feed them) and nothing is counted as processed. */
static void test_time_updates_without_measurements_grow_sigmas(void)
{
    igi_filter_estimate e0, e1;
    truth t;
    unsigned long rng = 3ul;
    int c;
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, IGI_DESIGN_B, IGI_LIN_LEGACY, &nav));
    truth_init(&t, &f, &rng);
    for (c = 0; c < 20; ++c) {
        run_cycle(&f, &t, 0, c, 1, &rng);
    }
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &e0));
    for (c = 0; c < 20; ++c) {
        run_cycle(&f, &t, 1, c, 0, &rng);
    }
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &e1));
    TEST_ASSERT_TRUE(e1.sigma[IGI_ST_DLAT] > e0.sigma[IGI_ST_DLAT]);
    TEST_ASSERT_TRUE(e1.sigma[IGI_ST_DLON] > e0.sigma[IGI_ST_DLON]);
    TEST_ASSERT_TRUE(e1.sigma[IGI_ST_TU] > e0.sigma[IGI_ST_TU]);
    TEST_ASSERT_EQUAL_UINT(e0.n_accepted, e1.n_accepted);
    TEST_ASSERT_EQUAL_UINT(e0.n_cycles + 20u, e1.n_cycles);
    /* integer microseconds: exact on every build */
    TEST_ASSERT_TRUE(e1.t_us == 200000000);
}

/* The report's state counts (Sections 3.2-3.4), as literals on purpose. */
#define STATES_A 17u
#define STATES_B 16u
#define STATES_C 16u
#define STATES_D 20u   /* igi's design D: A's 17, c_sp, ab_x, ab_y */

static void test_design_state_counts_and_names(void)
{
    size_t n = 0u;
    const char *name = NULL;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_design_states(IGI_DESIGN_A, &n));
    TEST_ASSERT_EQUAL_UINT(STATES_A, (unsigned)n);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_design_states(IGI_DESIGN_B, &n));
    TEST_ASSERT_EQUAL_UINT(STATES_B, (unsigned)n);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_design_states(IGI_DESIGN_C, &n));
    TEST_ASSERT_EQUAL_UINT(STATES_C, (unsigned)n);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_state_name(IGI_DESIGN_A, IGI_ST_A_EHSF, &name));
    TEST_ASSERT_EQUAL_STRING("e_hsf", name);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_state_name(IGI_DESIGN_B, IGI_ST_B_EBH, &name));
    TEST_ASSERT_EQUAL_STRING("e_bh", name);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_state_name(IGI_DESIGN_C, IGI_ST_C_ESEFF, &name));
    TEST_ASSERT_EQUAL_STRING("e_seff", name);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_state_name(IGI_DESIGN_C, IGI_ST_DAZ, &name));
    TEST_ASSERT_EQUAL_STRING("daz", name);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_design_states(IGI_DESIGN_D, &n));
    TEST_ASSERT_EQUAL_UINT(STATES_D, (unsigned)n);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_state_name(IGI_DESIGN_D, IGI_ST_D_EPO, &name));
    TEST_ASSERT_EQUAL_STRING("e_po", name);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_state_name(IGI_DESIGN_D, IGI_ST_D_EHSF, &name));
    TEST_ASSERT_EQUAL_STRING("e_hsf", name);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_state_name(IGI_DESIGN_D, IGI_ST_D_CSP, &name));
    TEST_ASSERT_EQUAL_STRING("c_sp", name);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_state_name(IGI_DESIGN_D, IGI_ST_D_ABX, &name));
    TEST_ASSERT_EQUAL_STRING("ab_x", name);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_state_name(IGI_DESIGN_D, IGI_ST_D_ABY, &name));
    TEST_ASSERT_EQUAL_STRING("ab_y", name);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE,
                          igi_filter_state_name(IGI_DESIGN_D, IGI_FILTER_MAX_STATES, &name));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE,
                          igi_filter_state_name(IGI_DESIGN_A, IGI_ST_D_ABX, &name));
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_converges_on_linear_truth_design_a);
    RUN_TEST(test_converges_on_linear_truth_design_b);
    RUN_TEST(test_converges_on_linear_truth_design_c);
    RUN_TEST(test_gated_out_measurement_leaves_state_bit_identical);
    RUN_TEST(test_gate_off_accepts_any_measurement_inside_the_envelope);
    RUN_TEST(test_covariance_positive_and_sigmas_match_formed_p);
    RUN_TEST(test_estimate_readout_round_trips_units);
    RUN_TEST(test_baro_error_follows_design_expression);
    RUN_TEST(test_time_updates_without_measurements_grow_sigmas);
    RUN_TEST(test_design_state_counts_and_names);
    return UNITY_END();
}
