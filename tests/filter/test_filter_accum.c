/*
 * test_filter_accum.c -- the INS step's accumulation of Phi
 * (igi_filter_ins_sample, filter_accum.c, igi_model_build_fdt) against a
 * dense reference of the algorithm it replaces, kept here: F by put() on a
 * dense 17 x 17 matrix (the model code as it was), F dt, A = F dt +
 * (F dt)^2 / 2 and Phi + A Phi by dense loops in k order that skip zero
 * factors.  Bit for bit (every entry of the dense Phi, zero signs
 * included), on random nav states and random Phi of the filter's
 * structure, for the four designs, in the build's precision, host and
 * target; the shared scratch holds NaN before each step (nothing stale in it
 * may be read).  Also: a step whose new Phi would not be finite is refused and
 * changes nothing.
 */
#include <math.h>
#include <string.h>

#include "unity.h"
#include "igi_internal.h"
#include "filter_test_util.h"

void setUp(void) {}
void tearDown(void) {}

static igi_filter f;
static igi_filter snap;
static igi_real ref_fs[IGI_NS][IGI_NS];
static igi_real ref_a[IGI_NS][IGI_NS];
static igi_real ref_m[IGI_NS][IGI_NS];
static igi_real ref_phi[IGI_NS][IGI_NS];
static igi_real got_phi[IGI_NS][IGI_NS];

/* ---- the reference: F as the model code built it (report units, put) -- */

static void ref_put(igi_real f_s[IGI_NS][IGI_NS], const igi_real *scale,
                size_t i, size_t j, igi_real v)
{
    f_s[i][j] += v * (scale[i] / scale[j]);
}

static igi_status ref_build_f(const igi_filter_config *cfg, size_t n,
                             const igi_real scale[IGI_FILTER_MAX_STATES],
                             igi_real lat_rad, igi_real alt_ft,
                             const igi_real v_enu_fps[3],
                             const igi_real fsp_enu_fps2[3],
                             igi_real wander_rad,
                             igi_real f_s[IGI_NS][IGI_NS],
                             unsigned char lo[IGI_NS], unsigned char hi[IGI_NS])
{
    const igi_real r_earth_ft = cfg->earth_radius_ft;
    const igi_real ve = v_enu_fps[0];
    const igi_real vn = v_enu_fps[1];
    const igi_real vz = v_enu_fps[2];
    const igi_real fe = fsp_enu_fps2[0];
    const igi_real fn = fsp_enu_fps2[1];
    const igi_real fz = fsp_enu_fps2[2];
    igi_real sl;
    igi_real cl;
    igi_real sa;
    igi_real ca;
    igi_real tl;
    igi_real cl2;
    igi_real speed;
    igi_real rho_e;
    igi_real rho_n;
    igi_real rho_z;
    igi_real om_n;
    igi_real om_z;
    igi_real w_e;
    igi_real w_n;
    igi_real w_z;
    igi_real kz;
    igi_alt_terms alt;
    size_t i;
    size_t j;
    igi_status st;

    st = igi_trig_sincos(lat_rad, &sl, &cl);
    if (st == IGI_OK) {
        st = igi_trig_sincos(wander_rad, &sa, &ca);
    }
    if (st != IGI_OK) {
        return st;
    }
    speed = IGI_SQRT((ve * ve) + (vn * vn) + (vz * vz));
    st = igi_model_alt_terms(cfg, alt_ft, speed, &alt);
    if (st != IGI_OK) {
        return st;
    }

    (void)n;
    (void)lo;
    (void)hi;
    (void)j;
    memset(f_s, 0, sizeof(igi_real) * IGI_NS * IGI_NS);

    /* Table 2-3 notation */
    tl = sl / cl;
    cl2 = cl * cl;
    rho_e = -vn / r_earth_ft;
    rho_n = ve / r_earth_ft;
    rho_z = ve * tl / r_earth_ft;
    om_n = cfg->earth_rate_rps * cl;
    om_z = cfg->earth_rate_rps * sl;
    w_e = rho_e;
    w_n = rho_n + om_n;
    w_z = rho_z + om_z;
    kz = vz / r_earth_ft;

    /* Table 2-2a, row 1 (col 2 is rho_z / cos L: docs/spec/truth_model.md section 2) */
    ref_put(f_s, scale, IGI_ST_DLON, IGI_ST_DLAT, rho_z / cl);
    ref_put(f_s, scale, IGI_ST_DLON, IGI_ST_DH, -rho_n / (r_earth_ft * cl));
    ref_put(f_s, scale, IGI_ST_DLON, IGI_ST_DVE, IGI_R(1.0) / (r_earth_ft * cl));
    /* row 2 */
    ref_put(f_s, scale, IGI_ST_DLAT, IGI_ST_DH, rho_e / r_earth_ft);
    ref_put(f_s, scale, IGI_ST_DLAT, IGI_ST_DVN, IGI_R(1.0) / r_earth_ft);
    /* row 3 */
    ref_put(f_s, scale, IGI_ST_DH, IGI_ST_DVZ, IGI_R(1.0));
    /* row 4 */
    ref_put(f_s, scale, IGI_ST_DVE, IGI_ST_DLAT,
        (IGI_R(2.0) * ((om_n * vn) + (om_z * vz))) + ((rho_n * vn) / cl2)); /* F42 */
    ref_put(f_s, scale, IGI_ST_DVE, IGI_ST_DH, (rho_z * rho_e) + (rho_n * kz)); /* F43 */
    ref_put(f_s, scale, IGI_ST_DVE, IGI_ST_DVE, (-rho_e * tl) - kz);       /* F44 */
    ref_put(f_s, scale, IGI_ST_DVE, IGI_ST_DVN, w_z + om_z);
    ref_put(f_s, scale, IGI_ST_DVE, IGI_ST_DVZ, -(w_n + om_n));
    ref_put(f_s, scale, IGI_ST_DVE, IGI_ST_EPS_N, -fz);
    ref_put(f_s, scale, IGI_ST_DVE, IGI_ST_EPS_Z, fn);
    /* row 5 */
    ref_put(f_s, scale, IGI_ST_DVN, IGI_ST_DLAT,
        (-IGI_R(2.0) * om_n * ve) - ((rho_n * ve) / cl2));             /* F52 */
    ref_put(f_s, scale, IGI_ST_DVN, IGI_ST_DH, (rho_n * rho_z) - (rho_e * kz)); /* F53 */
    ref_put(f_s, scale, IGI_ST_DVN, IGI_ST_DVE, -IGI_R(2.0) * w_z);
    ref_put(f_s, scale, IGI_ST_DVN, IGI_ST_DVN, -kz);
    ref_put(f_s, scale, IGI_ST_DVN, IGI_ST_DVZ, rho_e);
    ref_put(f_s, scale, IGI_ST_DVN, IGI_ST_EPS_E, fz);
    ref_put(f_s, scale, IGI_ST_DVN, IGI_ST_EPS_Z, -fe);
    /* row 6 */
    ref_put(f_s, scale, IGI_ST_DVZ, IGI_ST_DLAT, -IGI_R(2.0) * om_z * ve);
    ref_put(f_s, scale, IGI_ST_DVZ, IGI_ST_DH,
        (IGI_R(2.0) * cfg->g_fps2 / r_earth_ft)
        - ((rho_n * rho_n) + (rho_e * rho_e)));                      /* F63 */
    ref_put(f_s, scale, IGI_ST_DVZ, IGI_ST_DVE, IGI_R(2.0) * w_n);
    ref_put(f_s, scale, IGI_ST_DVZ, IGI_ST_DVN, -IGI_R(2.0) * rho_e);
    ref_put(f_s, scale, IGI_ST_DVZ, IGI_ST_EPS_E, -fn);
    ref_put(f_s, scale, IGI_ST_DVZ, IGI_ST_EPS_N, fe);
    /* row 7 */
    ref_put(f_s, scale, IGI_ST_EPS_E, IGI_ST_DH, -rho_e / r_earth_ft);
    ref_put(f_s, scale, IGI_ST_EPS_E, IGI_ST_DVN, -IGI_R(1.0) / r_earth_ft);
    ref_put(f_s, scale, IGI_ST_EPS_E, IGI_ST_EPS_N, w_z);
    ref_put(f_s, scale, IGI_ST_EPS_E, IGI_ST_EPS_Z, -w_n);
    /* row 8 */
    ref_put(f_s, scale, IGI_ST_EPS_N, IGI_ST_DLAT, -om_z);
    ref_put(f_s, scale, IGI_ST_EPS_N, IGI_ST_DH, -rho_n / r_earth_ft);
    ref_put(f_s, scale, IGI_ST_EPS_N, IGI_ST_DVE, IGI_R(1.0) / r_earth_ft);
    ref_put(f_s, scale, IGI_ST_EPS_N, IGI_ST_EPS_E, -w_z);
    ref_put(f_s, scale, IGI_ST_EPS_N, IGI_ST_EPS_Z, w_e);
    /* row 9 */
    ref_put(f_s, scale, IGI_ST_EPS_Z, IGI_ST_DLAT, w_n + (rho_z * tl));   /* F92 */
    ref_put(f_s, scale, IGI_ST_EPS_Z, IGI_ST_DH, -rho_z / r_earth_ft);
    ref_put(f_s, scale, IGI_ST_EPS_Z, IGI_ST_DVE, tl / r_earth_ft);
    ref_put(f_s, scale, IGI_ST_EPS_Z, IGI_ST_EPS_E, w_n);
    ref_put(f_s, scale, IGI_ST_EPS_Z, IGI_ST_EPS_N, -w_e);

    /* Table 2-2c lower-left 3x3: platform drifts rotated by the wander angle */
    ref_put(f_s, scale, IGI_ST_EPS_E, IGI_ST_DXF, ca);
    ref_put(f_s, scale, IGI_ST_EPS_E, IGI_ST_DYF, -sa);
    ref_put(f_s, scale, IGI_ST_EPS_N, IGI_ST_DXF, sa);
    ref_put(f_s, scale, IGI_ST_EPS_N, IGI_ST_DYF, ca);
    ref_put(f_s, scale, IGI_ST_EPS_Z, IGI_ST_DZF, IGI_R(1.0));

    /* Fig. 3-1: tu' = tru, tru' = -beta tru */
    ref_put(f_s, scale, IGI_ST_TU, IGI_ST_TRU, IGI_R(1.0));
    ref_put(f_s, scale, IGI_ST_TRU, IGI_ST_TRU, -cfg->beta_tru_ps);

    /* Table 2-2b: vertical channel, delta h_b = sum dhb_k x_alt_k */
    ref_put(f_s, scale, IGI_ST_DH, IGI_ST_DH, -cfg->k1_ps);               /* Eq. 2-2 */
    ref_put(f_s, scale, IGI_ST_DVZ, IGI_ST_DH, -cfg->k2_ps2);             /* Eq. 2-3 */
    ref_put(f_s, scale, IGI_ST_DVZ, IGI_ST_DAZ, IGI_R(-1.0));
    ref_put(f_s, scale, IGI_ST_DAZ, IGI_ST_DH, cfg->k3_ps3);              /* Eq. 3-6 */
    for (i = 0u; i < alt.n_alt; ++i) {
        size_t k = IGI_N_COMMON + i;
        ref_put(f_s, scale, IGI_ST_DH, k, cfg->k1_ps * alt.dhb[i]);
        ref_put(f_s, scale, IGI_ST_DVZ, k, cfg->k2_ps2 * alt.dhb[i]);
        ref_put(f_s, scale, IGI_ST_DAZ, k, -cfg->k3_ps3 * alt.dhb[i]);
        ref_put(f_s, scale, k, k, alt.self_ps[i]);
    }
    /* design D: the platform accelerometer errors rotated to E, N */
    if (cfg->design == IGI_DESIGN_D) {
        ref_put(f_s, scale, IGI_ST_DVE, IGI_ST_D_ABX, ca);
        ref_put(f_s, scale, IGI_ST_DVE, IGI_ST_D_ABY, -sa);
        ref_put(f_s, scale, IGI_ST_DVN, IGI_ST_D_ABX, sa);
        ref_put(f_s, scale, IGI_ST_DVN, IGI_ST_D_ABY, ca);
    }
    return IGI_OK;
}


/* Phi + A Phi, A = F dt + (F dt)^2 / 2, dense, k increasing, zero
 * factors skipped (the algorithm the structured code replaces). */
static void ref_accumulate(size_t n, igi_real dt, igi_real phi[IGI_NS][IGI_NS])
{
    size_t i, j, k;
    for (i = 0u; i < n; ++i) {
        for (j = 0u; j < n; ++j) {
            if (ref_fs[i][j] != IGI_R(0.0)) {
                ref_fs[i][j] *= dt;
            }
        }
    }
    for (i = 0u; i < n; ++i) {
        for (j = 0u; j < n; ++j) {
            ref_a[i][j] = ref_fs[i][j];
        }
        for (k = 0u; k < n; ++k) {
            const igi_real fik = IGI_R(0.5) * ref_fs[i][k];
            if (ref_fs[i][k] == IGI_R(0.0) || fik == IGI_R(0.0)) {
                continue;
            }
            for (j = 0u; j < n; ++j) {
                if (ref_fs[k][j] != IGI_R(0.0)) {
                    ref_a[i][j] += fik * ref_fs[k][j];
                }
            }
        }
    }
    memcpy(ref_m, phi, sizeof ref_m);
    for (i = 0u; i < n; ++i) {
        for (k = 0u; k < n; ++k) {
            if (ref_a[i][k] == IGI_R(0.0)) {
                continue;
            }
            for (j = 0u; j < n; ++j) {
                if (phi[k][j] != IGI_R(0.0)) {
                    ref_m[i][j] += ref_a[i][k] * phi[k][j];
                }
            }
        }
    }
    memcpy(phi, ref_m, sizeof ref_m);
}

/* ---- random inputs ------------------------------------------------------ */

static uint32_t rng = 12345u;

/* uniform in [lo, hi) (a 32-bit LCG: the same sequence on every target) */
static double uni(double lo, double hi)
{
    rng = rng * 1664525u + 1013904223u;
    return lo + (hi - lo) * ((double)(rng >> 8) / 16777216.0);
}

/* A Phi of the filter's structure: core rows random on every column but
 * DLON (its own diagonal 1), TU and TRU and those past n; the diagonal of
 * TRU and the altimeter states near 1, drifts and TU exactly 1; Phi(tu,
 * tru) random.  Some entries exactly zero. */
static void random_phi(igi_filter *flt)
{
    size_t r, j;
    for (r = 0u; r < (size_t)IGI_FILTER_PHI_CORE_ROWS; ++r) {
        for (j = 0u; j < IGI_N_MAX; ++j) {
            double v = uni(-2.0, 2.0);
            if (uni(0.0, 1.0) < 0.1) {
                v = 0.0;
            }
            flt->phi_core[r][j] = (j == 0u || j == (size_t)IGI_ST_TU || j == (size_t)IGI_ST_TRU
                                   || j >= flt->n) ? IGI_R(0.0) : (igi_real)v;
        }
    }
    flt->phi_core[0][0] = IGI_R(1.0);
    for (j = 0u; j < IGI_N_MAX; ++j) {
        flt->phi_diag[j] = IGI_R(0.0);
    }
    flt->phi_diag[IGI_ST_TU] = IGI_R(1.0);
    flt->phi_diag[IGI_ST_TRU] = (igi_real)uni(0.9, 1.0);
    flt->phi_diag[IGI_ST_DXF] = IGI_R(1.0);
    flt->phi_diag[IGI_ST_DYF] = IGI_R(1.0);
    flt->phi_diag[IGI_ST_DZF] = IGI_R(1.0);
    for (j = IGI_N_COMMON; j < IGI_N_MAX; ++j) {
        flt->phi_diag[j] = (j < flt->n) ? (igi_real)uni(0.5, 1.0) : IGI_R(1.0);
    }
    flt->phi_tu_tru = (igi_real)uni(0.0, 5.0);
}

/* A step of a random INS state within the input ranges (the tag follows
 * the filter's time by dt). */
static void random_sample(const igi_filter *flt, igi_ins_sample *s)
{
    const double dt = uni(0.01, 0.2);
    size_t k;
    s->dt_s = (igi_real)dt;
    s->t_us = flt->nav.t_us + (int64_t)floor((double)s->dt_s * 1.0e6 + 0.5);
    s->lat_rad = (igi_real)uni(-1.4, 1.4);
    s->lon_rad = (igi_real)uni(-3.0, 3.0);
    s->alt_ft = (igi_real)uni(-1000.0, 60000.0);
    for (k = 0u; k < 3u; ++k) {
        s->v_enu_fps[k] = (igi_real)uni(-3000.0, 3000.0);
        s->dv_enu_fps[k] = (igi_real)(dt * uni(-300.0, 300.0));
    }
    s->wander_rad = (igi_real)uni(-3.0, 3.0);
}

/* ---- the tests ------------------------------------------------------------ */

/* One design: 200 random steps, each from a fresh random Phi, every entry
 * of the new Phi equal to the reference's, bit for bit. */
static void check_design(igi_design design, igi_linearization lin)
{
    igi_nav_state nav;
    igi_ins_sample s;
    igi_real fsp[3];
    unsigned char lo[IGI_NS], hi[IGI_NS];
    int it;
    size_t k;
    ft_nav_default(&nav);
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, design, lin, &nav));
    for (it = 0; it < 200; ++it) {
        random_phi(&f);
        f.cyc_dt_s = IGI_R(0.0);
        random_sample(&f, &s);
        ft_phi_dense(&f, ref_phi);
        memset(&ft_scratch, 0xff, sizeof ft_scratch);   /* NaN: nothing stale read */
        for (k = 0u; k < 3u; ++k) {
            fsp[k] = s.dv_enu_fps[k] / s.dt_s;
        }
        TEST_ASSERT_EQUAL_INT(IGI_OK, ref_build_f(&f.cfg, f.n, f.scale, s.lat_rad, s.alt_ft,
                                                  s.v_enu_fps, fsp, s.wander_rad, ref_fs,
                                                  lo, hi));
        ref_accumulate(f.n, s.dt_s, ref_phi);
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_ins_sample(&f, &s));
        ft_phi_dense(&f, got_phi);
        TEST_ASSERT_EQUAL_MEMORY(ref_phi, got_phi, sizeof ref_phi);
    }
}

static void test_phi_step_equals_dense_reference_bit_for_bit_design_a(void)
{
    check_design(IGI_DESIGN_A, IGI_LIN_LEGACY);
}

static void test_phi_step_equals_dense_reference_bit_for_bit_design_b(void)
{
    check_design(IGI_DESIGN_B, IGI_LIN_BEST_ESTIMATE);
}

static void test_phi_step_equals_dense_reference_bit_for_bit_design_c(void)
{
    check_design(IGI_DESIGN_C, IGI_LIN_LEGACY);
}

static void test_phi_step_equals_dense_reference_bit_for_bit_design_d(void)
{
    check_design(IGI_DESIGN_D, IGI_LIN_BEST_ESTIMATE);
}

/* A cycle of 50 steps from Phi = I, the steps of a straight flight:
 * the accumulated Phi equals the reference's, bit for bit, at every step
 * (zero entries of F and Phi at the start of the cycle). */
static void test_cycle_from_identity_equals_dense_reference(void)
{
    const igi_design d[4] = { IGI_DESIGN_A, IGI_DESIGN_B, IGI_DESIGN_C, IGI_DESIGN_D };
    igi_nav_state nav;
    igi_ins_sample s;
    igi_real fsp[3];
    unsigned char lo[IGI_NS], hi[IGI_NS];
    size_t di, k;
    int it;
    for (di = 0u; di < 4u; ++di) {
        ft_nav_default(&nav);
        nav.wander_rad = IGI_R(0.4);   /* D's ab columns: both sin and cos */
        TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, d[di], IGI_LIN_LEGACY, &nav));
        ft_phi_dense(&f, ref_phi);
        for (it = 0; it < 50; ++it) {
            ft_step_straight(&nav, 0.1, &s);
            memset(&ft_scratch, 0xff, sizeof ft_scratch);
            for (k = 0u; k < 3u; ++k) {
                fsp[k] = s.dv_enu_fps[k] / s.dt_s;
            }
            TEST_ASSERT_EQUAL_INT(IGI_OK, ref_build_f(&f.cfg, f.n, f.scale, s.lat_rad,
                                                      s.alt_ft, s.v_enu_fps, fsp,
                                                      s.wander_rad, ref_fs, lo, hi));
            ref_accumulate(f.n, s.dt_s, ref_phi);
            TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_ins_sample(&f, &s));
            ft_phi_dense(&f, got_phi);
            TEST_ASSERT_EQUAL_MEMORY(ref_phi, got_phi, sizeof ref_phi);
        }
    }
}

/* A core-row entry of Phi near the overflow threshold: the step's new
 * Phi is not finite, IGI_ERR_NUMERIC, and the filter is as it was. */
static void test_nonfinite_new_phi_is_refused_and_changes_nothing(void)
{
    igi_nav_state nav;
    igi_ins_sample s;
    ft_nav_default(&nav);
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, IGI_DESIGN_A, IGI_LIN_LEGACY, &nav));
    f.phi_core[IGI_ST_DVN][IGI_ST_DH] = IGI_REAL_MAX;
    f.phi_core[IGI_ST_DVE][IGI_ST_DH] = IGI_REAL_MAX;
    memcpy(&snap, &f, sizeof f);
    ft_step_straight(&nav, 0.1, &s);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NUMERIC, igi_filter_ins_sample(&f, &s));
    TEST_ASSERT_EQUAL_MEMORY(&snap, &f, sizeof f);
}

/* A non-core entry (the clock's Phi(tu, tru)) that the step would carry
 * to inf is refused the same way. */
static void test_nonfinite_clock_entry_is_refused_and_changes_nothing(void)
{
    igi_nav_state nav;
    igi_ins_sample s;
    ft_nav_default(&nav);
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, IGI_DESIGN_B, IGI_LIN_LEGACY, &nav));
    f.phi_tu_tru = IGI_REAL_MAX;
    f.phi_diag[IGI_ST_TRU] = IGI_REAL_MAX;
    memcpy(&snap, &f, sizeof f);
    ft_step_straight(&nav, 0.1, &s);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NUMERIC, igi_filter_ins_sample(&f, &s));
    TEST_ASSERT_EQUAL_MEMORY(&snap, &f, sizeof f);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_phi_step_equals_dense_reference_bit_for_bit_design_a);
    RUN_TEST(test_phi_step_equals_dense_reference_bit_for_bit_design_b);
    RUN_TEST(test_phi_step_equals_dense_reference_bit_for_bit_design_c);
    RUN_TEST(test_phi_step_equals_dense_reference_bit_for_bit_design_d);
    RUN_TEST(test_cycle_from_identity_equals_dense_reference);
    RUN_TEST(test_nonfinite_new_phi_is_refused_and_changes_nothing);
    RUN_TEST(test_nonfinite_clock_entry_is_refused_and_changes_nothing);
    return UNITY_END();
}
