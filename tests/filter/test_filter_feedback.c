/*
 * test_filter_feedback.c -- igi_filter_feedback: each group hands out its
 * estimates, zeroes only its states and moves the INS only by them; U-D
 * byte-equal; every error path (nothing changed); and a closed-loop flight
 * against the open-loop filter on the same measurements.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "unity.h"
#include "igi_internal.h"
#include "igi/gps.h"
#include "filter_test_util.h"

static igi_filter f, snap;
static igi_nav_state nav;

/* The filter's current time: a measurement's tag. */
static int64_t now_us(const igi_filter *flt)
{
    return flt->nav.t_us;
}

/* A nonzero estimate in every state, inside the envelope (report units). */
static void set_estimate(igi_filter *flt)
{
    static const double rep[IGI_FILTER_MAX_STATES] = {
        2.0e-5, -3.0e-5, 120.0, 1.5, -0.75, 0.25, 4.0e-5, -6.0e-5, 2.0e-4, 350.0, -2.5,
        1.0e-8, -2.0e-8, 3.0e-8, 1.0e-4, 80.0, 2.0e-3,
    };
    size_t i;
    for (i = 0u; i < flt->n; ++i) {
        flt->x[i] = (igi_real)(rep[i] * (double)flt->scale[i]);
    }
}

static void setup_design(igi_design d)
{
    ft_nav_default(&nav);
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&f, d, IGI_LIN_BEST_ESTIMATE, &nav));
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_cycle_straight(&f, &nav, 50, 0.1));
    set_estimate(&f);
    memcpy(&snap, &f, sizeof f);
}

void setUp(void)
{
    setup_design(IGI_DESIGN_A);
}
void tearDown(void) {}

static igi_real est(const igi_filter *flt, size_t i)
{
    return flt->x[i] / flt->scale[i];
}

/* 1 if state i belongs to group grp (of flt's design). */
static int in_group(uint32_t grp, const igi_filter *flt, size_t i)
{
    switch (grp) {
    case IGI_FB_POSITION:  return i == IGI_ST_DLAT || i == IGI_ST_DLON || i == IGI_ST_DH;
    case IGI_FB_VELOCITY:  return i == IGI_ST_DVE || i == IGI_ST_DVN || i == IGI_ST_DVZ;
    case IGI_FB_ATTITUDE:  return i == IGI_ST_EPS_E || i == IGI_ST_EPS_N || i == IGI_ST_EPS_Z;
    case IGI_FB_CLOCK:     return i == IGI_ST_TU || i == IGI_ST_TRU;
    /* the altimeter states; never D's c_sp, ab_x, ab_y */
    case IGI_FB_ALTIMETER: return i >= IGI_FILTER_COMMON_STATES && i < flt->n
                                  && i < IGI_ST_D_CSP;
    default:               return 0;
    }
}

/* One group on snap's copy: values handed out = estimate, exactly; only the
 * group's states zeroed; nav and nav_x moved by the position and velocity
 * corrections only; U-D, Phi, counters byte-equal. */
static void check_group(uint32_t grp)
{
    igi_feedback fb;
    size_t i;
    memcpy(&f, &snap, sizeof f);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_feedback(&f, grp, &fb));
    TEST_ASSERT_TRUE(grp == fb.groups);
    for (i = 0u; i < f.n; ++i) {
        if (in_group(grp, &f, i)) {
            TEST_ASSERT_TRUE(f.x[i] == IGI_R(0.0));
        } else {
            TEST_ASSERT_TRUE(f.x[i] == snap.x[i]);
        }
    }
    TEST_ASSERT_TRUE(fb.dlat_rad == (grp == IGI_FB_POSITION ? est(&snap, IGI_ST_DLAT) : 0));
    TEST_ASSERT_TRUE(fb.dlon_rad == (grp == IGI_FB_POSITION ? est(&snap, IGI_ST_DLON) : 0));
    TEST_ASSERT_TRUE(fb.dalt_ft == (grp == IGI_FB_POSITION ? est(&snap, IGI_ST_DH) : 0));
    TEST_ASSERT_TRUE(fb.dve_fps == (grp == IGI_FB_VELOCITY ? est(&snap, IGI_ST_DVE) : 0));
    TEST_ASSERT_TRUE(fb.dvn_fps == (grp == IGI_FB_VELOCITY ? est(&snap, IGI_ST_DVN) : 0));
    TEST_ASSERT_TRUE(fb.dvz_fps == (grp == IGI_FB_VELOCITY ? est(&snap, IGI_ST_DVZ) : 0));
    TEST_ASSERT_TRUE(fb.eps_e_rad == (grp == IGI_FB_ATTITUDE ? est(&snap, IGI_ST_EPS_E) : 0));
    TEST_ASSERT_TRUE(fb.eps_n_rad == (grp == IGI_FB_ATTITUDE ? est(&snap, IGI_ST_EPS_N) : 0));
    TEST_ASSERT_TRUE(fb.eps_z_rad == (grp == IGI_FB_ATTITUDE ? est(&snap, IGI_ST_EPS_Z) : 0));
    TEST_ASSERT_TRUE(fb.dtu_ft == (grp == IGI_FB_CLOCK ? est(&snap, IGI_ST_TU) : 0));
    TEST_ASSERT_TRUE(fb.dtru_fps == (grp == IGI_FB_CLOCK ? est(&snap, IGI_ST_TRU) : 0));
    if (grp == IGI_FB_ALTIMETER
        && (f.cfg.design == IGI_DESIGN_A || f.cfg.design == IGI_DESIGN_D)) {
        TEST_ASSERT_TRUE(fb.e_po_ft == est(&snap, IGI_ST_A_EPO) && fb.e_po_ft != 0);
        TEST_ASSERT_TRUE(fb.e_hsf == est(&snap, IGI_ST_A_EHSF) && fb.e_hsf != 0);
    } else {
        TEST_ASSERT_TRUE(fb.e_po_ft == 0 && fb.e_hsf == 0);
    }
    if (grp == IGI_FB_ALTIMETER && f.cfg.design == IGI_DESIGN_B) {
        TEST_ASSERT_TRUE(fb.e_bh_ft == est(&snap, IGI_ST_B_EBH) && fb.e_bh_ft != 0);
    } else {
        TEST_ASSERT_TRUE(fb.e_bh_ft == 0);
    }
    if (grp == IGI_FB_ALTIMETER && f.cfg.design == IGI_DESIGN_C) {
        TEST_ASSERT_TRUE(fb.e_seff == est(&snap, IGI_ST_C_ESEFF) && fb.e_seff != 0);
    } else {
        TEST_ASSERT_TRUE(fb.e_seff == 0);
    }
    /* the INS: INS minus the correction, the same in nav and nav_x */
    TEST_ASSERT_TRUE(f.nav.lat_rad == snap.nav.lat_rad - fb.dlat_rad);
    TEST_ASSERT_TRUE(f.nav.lon_rad == snap.nav.lon_rad - fb.dlon_rad);
    TEST_ASSERT_TRUE(f.nav.alt_ft == snap.nav.alt_ft - fb.dalt_ft);
    TEST_ASSERT_TRUE(f.nav.v_enu_fps[0] == snap.nav.v_enu_fps[0] - fb.dve_fps);
    TEST_ASSERT_TRUE(f.nav.v_enu_fps[1] == snap.nav.v_enu_fps[1] - fb.dvn_fps);
    TEST_ASSERT_TRUE(f.nav.v_enu_fps[2] == snap.nav.v_enu_fps[2] - fb.dvz_fps);
    TEST_ASSERT_TRUE(f.nav.wander_rad == snap.nav.wander_rad && f.nav.t_us == snap.nav.t_us);
    TEST_ASSERT_EQUAL_MEMORY(&f.nav, &f.nav_x, sizeof f.nav);   /* no step pending */
    if (grp != IGI_FB_POSITION && grp != IGI_FB_VELOCITY) {
        TEST_ASSERT_EQUAL_MEMORY(&snap.nav, &f.nav, sizeof f.nav);
    }
    TEST_ASSERT_TRUE(f.cyc_h0_ft == snap.cyc_h0_ft - fb.dalt_ft);
    TEST_ASSERT_EQUAL_MEMORY(snap.ud, f.ud, sizeof f.ud);
    FT_ASSERT_PHI_EQUAL(snap, f);
    TEST_ASSERT_TRUE(f.n_cycles == snap.n_cycles && f.n_accepted == snap.n_accepted
                     && f.n_rejected == snap.n_rejected && f.n_pending == 0u);
}

static void check_all_groups_one_by_one(void)
{
    check_group(IGI_FB_POSITION);
    check_group(IGI_FB_VELOCITY);
    check_group(IGI_FB_ATTITUDE);
    check_group(IGI_FB_CLOCK);
    check_group(IGI_FB_ALTIMETER);
}

static void test_each_group_hands_out_and_zeroes_only_its_states_design_a(void)
{
    check_all_groups_one_by_one();
}

static void test_each_group_hands_out_and_zeroes_only_its_states_design_b(void)
{
    setup_design(IGI_DESIGN_B);
    check_all_groups_one_by_one();
}

static void test_each_group_hands_out_and_zeroes_only_its_states_design_c(void)
{
    setup_design(IGI_DESIGN_C);
    check_all_groups_one_by_one();
}

/* D: the altimeter group hands out e_po and e_hsf (as A) and zeroes them;
 * c_sp, ab_x, ab_y are in no group (set nonzero here: kept by every group
 * and by all at once). */
static void test_each_group_hands_out_and_zeroes_only_its_states_design_d(void)
{
    igi_feedback fb;
    setup_design(IGI_DESIGN_D);
    snap.x[IGI_ST_D_CSP] = IGI_R(42.0);          /* micro-units: 4.2e-5 */
    snap.x[IGI_ST_D_ABX] = IGI_R(12.5);
    snap.x[IGI_ST_D_ABY] = IGI_R(-7.0);
    check_all_groups_one_by_one();
    memcpy(&f, &snap, sizeof f);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_feedback(&f, IGI_FB_ALL, &fb));
    TEST_ASSERT_TRUE(f.x[IGI_ST_D_CSP] == IGI_R(42.0));
    TEST_ASSERT_TRUE(f.x[IGI_ST_D_ABX] == IGI_R(12.5));
    TEST_ASSERT_TRUE(f.x[IGI_ST_D_ABY] == IGI_R(-7.0));
    TEST_ASSERT_TRUE(f.x[IGI_ST_D_EPO] == IGI_R(0.0) && f.x[IGI_ST_D_EHSF] == IGI_R(0.0));
}

/* All groups at once: every fed-back state zero, gyro drifts and daz kept;
 * the corrected navigation solution (INS minus estimate) unchanged to
 * rounding of the INS's type (1 ulp of each quantity). */
static void test_all_groups_keep_the_corrected_solution(void)
{
    igi_filter_estimate before, after;
    igi_feedback fb;
    size_t i;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &before));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_feedback(&f, IGI_FB_ALL, &fb));
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&f, &after));
    for (i = 0u; i < f.n; ++i) {
        int kept = (i >= IGI_ST_DXF && i <= IGI_ST_DAZ);
        TEST_ASSERT_TRUE(f.x[i] == (kept ? snap.x[i] : IGI_R(0.0)));
    }
    TEST_ASSERT_DOUBLE_WITHIN(2.0 * (double)IGI_REAL_EPS, (double)before.corrected.lat_rad,
                              (double)after.corrected.lat_rad);
    TEST_ASSERT_DOUBLE_WITHIN(4.0 * (double)IGI_REAL_EPS, (double)before.corrected.lon_rad,
                              (double)after.corrected.lon_rad);
    TEST_ASSERT_DOUBLE_WITHIN(2.0 * (double)IGI_REAL_EPS * 2.5e4, (double)before.corrected.alt_ft,
                              (double)after.corrected.alt_ft);
    for (i = 0u; i < 3u; ++i) {
        TEST_ASSERT_DOUBLE_WITHIN(2.0 * (double)IGI_REAL_EPS * 1024.0,
                                  (double)before.corrected.v_enu_fps[i],
                                  (double)after.corrected.v_enu_fps[i]);
    }
    for (i = 0u; i < f.n; ++i) {
        TEST_ASSERT_TRUE(before.sigma[i] == after.sigma[i]);
    }
}

static void test_no_group_changes_nothing(void)
{
    igi_feedback fb;
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_feedback(&f, 0u, &fb));
    TEST_ASSERT_EQUAL_MEMORY(&snap, &f, sizeof f);
    TEST_ASSERT_TRUE(fb.groups == 0u && fb.dlat_rad == 0 && fb.dtu_ft == 0 && fb.e_po_ft == 0);
}

/* ---- error paths ------------------------------------------------------- */

static void fill_fb(igi_feedback *fb)
{
    memset(fb, 0x5a, sizeof *fb);
}

static void assert_fb_untouched(const igi_feedback *fb)
{
    igi_feedback ref;
    fill_fb(&ref);
    TEST_ASSERT_EQUAL_MEMORY(&ref, fb, sizeof ref);
}

static void test_feedback_null_is_err_null(void)
{
    igi_feedback fb;
    fill_fb(&fb);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_feedback(NULL, IGI_FB_ALL, &fb));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_NULL, igi_filter_feedback(&f, IGI_FB_ALL, NULL));
    assert_fb_untouched(&fb);
    TEST_ASSERT_EQUAL_MEMORY(&snap, &f, sizeof f);
}

static void test_feedback_uninitialized_is_err_order(void)
{
    igi_feedback fb;
    igi_filter z;
    memset(&z, 0, sizeof z);
    fill_fb(&fb);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_feedback(&z, IGI_FB_ALL, &fb));
    assert_fb_untouched(&fb);
}

static void test_feedback_with_step_pending_is_err_order(void)
{
    igi_feedback fb;
    igi_ins_sample s;
    ft_step_straight(&nav, 0.1, &s);
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_ins_sample(&f, &s));
    memcpy(&snap, &f, sizeof f);
    fill_fb(&fb);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_ORDER, igi_filter_feedback(&f, IGI_FB_POSITION, &fb));
    assert_fb_untouched(&fb);
    TEST_ASSERT_EQUAL_MEMORY(&snap, &f, sizeof f);
}

static void test_feedback_unknown_group_bit_is_err_range(void)
{
    igi_feedback fb;
    fill_fb(&fb);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_feedback(&f, 0x20u, &fb));
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_feedback(&f, IGI_FB_ALL | 0x80000000u, &fb));
    assert_fb_untouched(&fb);
    TEST_ASSERT_EQUAL_MEMORY(&snap, &f, sizeof f);
}

/* INS minus estimate outside the navigation ranges: latitude beyond 89.5
 * deg, a velocity beyond 1e4 ft/s; refused, nothing changed. */
static void test_feedback_to_a_position_out_of_range_is_err_range(void)
{
    igi_feedback fb;
    f.nav.lat_rad = f.nav_x.lat_rad = IGI_R(1.5620);   /* 89.496 deg */
    f.x[IGI_ST_DLAT] = IGI_R(-1.0e-3) * f.scale[IGI_ST_DLAT];
    memcpy(&snap, &f, sizeof f);
    fill_fb(&fb);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_feedback(&f, IGI_FB_POSITION, &fb));
    assert_fb_untouched(&fb);
    TEST_ASSERT_EQUAL_MEMORY(&snap, &f, sizeof f);
    /* velocity is a separate group: the position alone is refused above,
     * velocity alone passes */
    TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_feedback(&f, IGI_FB_VELOCITY, &fb));
    memcpy(&f, &snap, sizeof f);
    f.nav.v_enu_fps[0] = f.nav_x.v_enu_fps[0] = IGI_R(9999.0);
    f.x[IGI_ST_DVE] = IGI_R(-5.0) * f.scale[IGI_ST_DVE];
    memcpy(&snap, &f, sizeof f);
    fill_fb(&fb);
    TEST_ASSERT_EQUAL_INT(IGI_ERR_RANGE, igi_filter_feedback(&f, IGI_FB_VELOCITY, &fb));
    assert_fb_untouched(&fb);
    TEST_ASSERT_EQUAL_MEMORY(&snap, &f, sizeof f);
}

/* ---- closed loop against open loop ------------------------------------- */

/*
 * A straight flight whose INS (the open-loop INS, ft_step_straight) has a
 * linear error e(t) of every common state and A's altimeter states,
 * propagated by the filter's own Phi (the linear error model); the truth is
 * INS - e and four fixed satellites give noise-free raw pseudo-ranges and
 * range rates (plus the clock error).  The closed-loop INS is the open-loop
 * one minus the accumulated feedback D propagated the same way (D(t_j) =
 * Phi(t_j, t_k) D(t_k), the open-loop filter's Phi within the cycle), and
 * its receiver subtracts D's clock phase and frequency from the raw values.
 * Feedback of every group after each cycle's measurements.  The corrected
 * navigation solutions (INS minus estimate) must agree: they differ only by
 * F evaluated at INS positions D apart and rounding.  Best-estimate mode
 * (legacy linearizes at the INS, which the feedback moves: not equivalent
 * beyond first order).
 */
#define CL_CYCLES 24
#define CL_STEPS 50
#define CL_NSAT 4
#if IGI_REAL_IS_FLOAT
#define CL_TOL_POS_FT 6.0     /* measured 1.84: the float INS lat/lon quantum is ~1 ft */
#define CL_TOL_VEL_FPS 1.0e-2  /* measured 3.4e-3 */
#else
#define CL_TOL_POS_FT 5.0e-3   /* measured 1.3e-3: F at INS states D apart */
#define CL_TOL_VEL_FPS 1.0e-4  /* measured 2.8e-5 */
#endif

static igi_filter fo, fc;

/* y = phi x (internal units, n states) */
static void phi_apply(const igi_filter *flt, const double x[IGI_NS], double y[IGI_NS])
{
    igi_real phi[IGI_NS][IGI_NS];
    size_t i, j;
    ft_phi_dense(flt, phi);
    for (i = 0u; i < flt->n; ++i) {
        double s = 0.0;
        for (j = 0u; j < flt->n; ++j) {
            s += (double)phi[i][j] * x[j];
        }
        y[i] = s;
    }
}

static void test_closed_loop_navigation_equals_open_loop(void)
{
    static const double azel[CL_NSAT][2] = {
        { 0.3, 0.9 }, { 2.1, 0.5 }, { 3.9, 0.7 }, { 5.2, 0.35 },
    };
    static const double e0_rep[IGI_FILTER_MAX_STATES] = {
        8.0e-5, -6.0e-5, 40.0, 0.8, -0.6, 0.05, 5.0e-5, -4.0e-5, 2.0e-4, 300.0, 0.4,
        0.0, 0.0, 0.0, 0.0, 60.0, 1.0e-3,
    };
    igi_nav_state ins = { 0 };
    igi_wide sat[CL_NSAT][3], satv[CL_NSAT][3];
    double e[IGI_NS] = { 0 }, d[IGI_NS] = { 0 }, tmp[IGI_NS], dj[IGI_NS];
    double max_pos = 0.0, max_vel = 0.0, rm, rn;
    size_t i, k;
    int c, j;
    char msg[160];

    ft_nav_default(&ins);
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&fo, IGI_DESIGN_A, IGI_LIN_BEST_ESTIMATE, &ins));
    TEST_ASSERT_EQUAL_INT(IGI_OK, ft_init(&fc, IGI_DESIGN_A, IGI_LIN_BEST_ESTIMATE, &ins));
    for (i = 0u; i < fo.n; ++i) {
        e[i] = e0_rep[i] * (double)fo.scale[i];
    }
    for (k = 0u; k < CL_NSAT; ++k) {
        igi_real s[3];
        ft_sat_at((double)ins.lat_rad, (double)ins.lon_rad, 0.0, azel[k][0], azel[k][1],
                  7.2e7, s);
        for (i = 0u; i < 3u; ++i) {
            sat[k][i] = (igi_wide)s[i];
            satv[k][i] = (i == 2u ? 1.0e4 : -5.0e3) * (k % 2u ? 1.0 : -1.0);
        }
    }
    for (c = 0; c < CL_CYCLES; ++c) {
        igi_filter_estimate eo, ec;
        igi_feedback fb;
        double dl, tru[3], vtru[3];
        for (j = 0; j < CL_STEPS; ++j) {
            igi_ins_sample so, sc;
            ft_step_straight(&ins, 0.1, &so);
            TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_ins_sample(&fo, &so));
            phi_apply(&fo, d, dj);
            sc = so;
            sc.lat_rad = (igi_real)((double)so.lat_rad - dj[IGI_ST_DLAT] / (double)fo.scale[IGI_ST_DLAT]);
            sc.lon_rad = (igi_real)((double)so.lon_rad - dj[IGI_ST_DLON] / (double)fo.scale[IGI_ST_DLON]);
            sc.alt_ft = (igi_real)((double)so.alt_ft - dj[IGI_ST_DH] / (double)fo.scale[IGI_ST_DH]);
            for (i = 0u; i < 3u; ++i) {
                sc.v_enu_fps[i] = (igi_real)((double)so.v_enu_fps[i]
                                             - dj[IGI_ST_DVE + i] / (double)fo.scale[IGI_ST_DVE + i]);
            }
            TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_ins_sample(&fc, &sc));
        }
        phi_apply(&fo, e, tmp);
        memcpy(e, tmp, sizeof e);
        phi_apply(&fo, d, tmp);
        memcpy(d, tmp, sizeof d);
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_time_update(&fo));
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_time_update(&fc));
        /* truth = INS - e */
        tru[0] = (double)ins.lat_rad - e[IGI_ST_DLAT] / (double)fo.scale[IGI_ST_DLAT];
        tru[1] = (double)ins.lon_rad - e[IGI_ST_DLON] / (double)fo.scale[IGI_ST_DLON];
        tru[2] = (double)ins.alt_ft - e[IGI_ST_DH] / (double)fo.scale[IGI_ST_DH];
        for (i = 0u; i < 3u; ++i) {
            vtru[i] = (double)ins.v_enu_fps[i] - e[IGI_ST_DVE + i] / (double)fo.scale[IGI_ST_DVE + i];
        }
        for (k = 0u; k < CL_NSAT; ++k) {
            igi_meas_result r;
            double pr = ft_range(sat[k], tru[0], tru[1], tru[2])
                        + e[IGI_ST_TU] / (double)fo.scale[IGI_ST_TU];
            double prr = ft_range_rate(sat[k], satv[k], tru[0], tru[1], tru[2], vtru)
                         + e[IGI_ST_TRU] / (double)fo.scale[IGI_ST_TRU];
            TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_pseudorange_raw(&fo, now_us(&fo), sat[k], pr, &r));
            TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_range_rate_raw(&fo, now_us(&fo), sat[k], satv[k],
                                                                    prr, &r));
            TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_pseudorange_raw(
                                      &fc, now_us(&fc), sat[k],
                                      pr - d[IGI_ST_TU] / (double)fo.scale[IGI_ST_TU], &r));
            TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_range_rate_raw(
                                      &fc, now_us(&fc), sat[k], satv[k],
                                      prr - d[IGI_ST_TRU] / (double)fo.scale[IGI_ST_TRU], &r));
        }
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&fo, &eo));
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_get_estimate(&fc, &ec));
        ft_radii((double)eo.corrected.lat_rad, &rm, &rn);
        dl = fabs((double)eo.corrected.lat_rad - (double)ec.corrected.lat_rad) * rm;
        max_pos = fmax(max_pos, dl);
        dl = fabs((double)eo.corrected.lon_rad - (double)ec.corrected.lon_rad) * rn
             * cos((double)eo.corrected.lat_rad);
        max_pos = fmax(max_pos, dl);
        max_pos = fmax(max_pos, fabs((double)eo.corrected.alt_ft - (double)ec.corrected.alt_ft));
        for (i = 0u; i < 3u; ++i) {
            max_vel = fmax(max_vel, fabs((double)eo.corrected.v_enu_fps[i]
                                         - (double)ec.corrected.v_enu_fps[i]));
        }
        /* feed everything back; D accumulates what was taken out */
        memcpy(tmp, d, sizeof d);
        for (i = 0u; i < fc.n; ++i) {
            tmp[i] = (double)fc.x[i];
        }
        TEST_ASSERT_EQUAL_INT(IGI_OK, igi_filter_feedback(&fc, IGI_FB_ALL, &fb));
        for (i = 0u; i < fc.n; ++i) {
            d[i] += tmp[i] - (double)fc.x[i];
        }
    }
    /* the filter converged: the open-loop estimate is the INS error */
    TEST_ASSERT_DOUBLE_WITHIN(5.0, e[IGI_ST_DLAT] / (double)fo.scale[IGI_ST_DLAT] * rm,
                              (double)(fo.x[IGI_ST_DLAT] / fo.scale[IGI_ST_DLAT]) * rm);
    (void)snprintf(msg, sizeof msg, "closed vs open loop: max |d pos| %.3g ft, |d vel| %.3g ft/s",
                   max_pos, max_vel);
    printf("%s\n", msg);
    TEST_ASSERT_TRUE_MESSAGE(max_pos <= CL_TOL_POS_FT, msg);
    TEST_ASSERT_TRUE_MESSAGE(max_vel <= CL_TOL_VEL_FPS, msg);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_each_group_hands_out_and_zeroes_only_its_states_design_a);
    RUN_TEST(test_each_group_hands_out_and_zeroes_only_its_states_design_b);
    RUN_TEST(test_each_group_hands_out_and_zeroes_only_its_states_design_c);
    RUN_TEST(test_each_group_hands_out_and_zeroes_only_its_states_design_d);
    RUN_TEST(test_all_groups_keep_the_corrected_solution);
    RUN_TEST(test_no_group_changes_nothing);
    RUN_TEST(test_feedback_null_is_err_null);
    RUN_TEST(test_feedback_uninitialized_is_err_order);
    RUN_TEST(test_feedback_with_step_pending_is_err_order);
    RUN_TEST(test_feedback_unknown_group_bit_is_err_range);
    RUN_TEST(test_feedback_to_a_position_out_of_range_is_err_range);
    RUN_TEST(test_closed_loop_navigation_equals_open_loop);
    return UNITY_END();
}
