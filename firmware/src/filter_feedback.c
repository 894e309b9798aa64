/*
 * filter_feedback.c -- closed-loop reset (docs/feedback.md): the estimates
 * of the chosen groups handed out, zeroed in x, and the filter's own INS
 * state moved by the same correction.  U-D untouched: the estimation error
 * (true error minus estimate) is not changed by a deterministic shift of
 * both, so neither is its covariance.
 */
#include <string.h>

#include "igi_internal.h"

/* Report-unit value of state i (0 beyond the design). */
static igi_real est_of(const igi_filter *f, size_t i)
{
    return (i < f->n) ? (f->x[i] / f->scale[i]) : IGI_R(0.0);
}

/* The corrections of the chosen groups, and the states they zero (1 in
 * zero[i]). */
static void collect(const igi_filter *f, uint32_t groups, igi_feedback *fb,
                    unsigned char zero[IGI_FILTER_MAX_STATES])
{
    size_t i;
    (void)memset(fb, 0, sizeof *fb);
    for (i = 0u; i < IGI_N_MAX; ++i) {
        zero[i] = 0u;
    }
    fb->groups = groups;
    if ((groups & IGI_FB_POSITION) != 0u) {
        fb->dlat_rad = est_of(f, IGI_ST_DLAT);
        fb->dlon_rad = est_of(f, IGI_ST_DLON);
        fb->dalt_ft = est_of(f, IGI_ST_DH);
        zero[IGI_ST_DLAT] = 1u;
        zero[IGI_ST_DLON] = 1u;
        zero[IGI_ST_DH] = 1u;
    }
    if ((groups & IGI_FB_VELOCITY) != 0u) {
        fb->dve_fps = est_of(f, IGI_ST_DVE);
        fb->dvn_fps = est_of(f, IGI_ST_DVN);
        fb->dvz_fps = est_of(f, IGI_ST_DVZ);
        zero[IGI_ST_DVE] = 1u;
        zero[IGI_ST_DVN] = 1u;
        zero[IGI_ST_DVZ] = 1u;
    }
    if ((groups & IGI_FB_ATTITUDE) != 0u) {
        fb->eps_e_rad = est_of(f, IGI_ST_EPS_E);
        fb->eps_n_rad = est_of(f, IGI_ST_EPS_N);
        fb->eps_z_rad = est_of(f, IGI_ST_EPS_Z);
        zero[IGI_ST_EPS_E] = 1u;
        zero[IGI_ST_EPS_N] = 1u;
        zero[IGI_ST_EPS_Z] = 1u;
    }
    if ((groups & IGI_FB_CLOCK) != 0u) {
        fb->dtu_ft = est_of(f, IGI_ST_TU);
        fb->dtru_fps = est_of(f, IGI_ST_TRU);
        zero[IGI_ST_TU] = 1u;
        zero[IGI_ST_TRU] = 1u;
    }
    if ((groups & IGI_FB_ALTIMETER) != 0u) {
        if ((f->cfg.design == IGI_DESIGN_A) || (f->cfg.design == IGI_DESIGN_D)) {
            fb->e_po_ft = est_of(f, IGI_ST_A_EPO);   /* = IGI_ST_D_EPO */
            fb->e_hsf = est_of(f, IGI_ST_A_EHSF);    /* = IGI_ST_D_EHSF */
        } else if (f->cfg.design == IGI_DESIGN_B) {
            fb->e_bh_ft = est_of(f, IGI_ST_B_EBH);
        } else {
            fb->e_seff = est_of(f, IGI_ST_C_ESEFF);
        }
        /* the design's altimeter states; D's c_sp (the host applies no
         * airspeed correction) and ab_x, ab_y (the INS takes no
         * accelerometer compensation) are never fed back */
        for (i = IGI_FILTER_COMMON_STATES; i < f->n; ++i) {
            zero[i] = (i < (size_t)IGI_ST_D_CSP) ? 1u : 0u;
        }
    }
}

/* nav moved by the position and velocity corrections (wander, time kept). */
static void corrected(const igi_nav_state *nav, const igi_feedback *fb, igi_nav_state *out)
{
    *out = *nav;
    out->lat_rad = nav->lat_rad - fb->dlat_rad;
    out->lon_rad = nav->lon_rad - fb->dlon_rad;
    out->alt_ft = nav->alt_ft - fb->dalt_ft;
    out->v_enu_fps[0] = nav->v_enu_fps[0] - fb->dve_fps;
    out->v_enu_fps[1] = nav->v_enu_fps[1] - fb->dvn_fps;
    out->v_enu_fps[2] = nav->v_enu_fps[2] - fb->dvz_fps;
}

igi_status igi_filter_feedback(igi_filter *f, uint32_t groups, igi_feedback *fb)
{
    igi_feedback c;
    igi_nav_state nav;
    igi_nav_state nav_x;
    unsigned char zero[IGI_FILTER_MAX_STATES];
    size_t i;
    igi_status st;

    if ((f == NULL) || (fb == NULL)) {
        return IGI_ERR_NULL;
    }
    st = igi__filter_valid(f);
    if ((st == IGI_OK) && (f->n_pending != 0u)) {
        st = IGI_ERR_ORDER;   /* x belongs to the last time update, nav to later */
    }
    if ((st == IGI_OK) && ((groups & ~IGI_FB_ALL) != 0u)) {
        st = IGI_ERR_RANGE;
    }
    if (st != IGI_OK) {
        return st;
    }
    collect(f, groups, &c, zero);
    corrected(&f->nav, &c, &nav);
    corrected(&f->nav_x, &c, &nav_x);
    /* the envelope keeps INS minus estimate inside the trig range, not
     * inside the navigation input ranges (latitude 89.5 deg, velocity) */
    if (!igi__all_finite(&nav.lat_rad, 1u) || !igi__all_finite(&nav.lon_rad, 1u)
        || !igi__all_finite(&nav.alt_ft, 1u) || !igi__all_finite(nav.v_enu_fps, 3u)) {
        return IGI_ERR_RANGE;
    }
    st = igi__check_position(nav.lat_rad, nav.lon_rad, nav.alt_ft, nav.wander_rad,
                             nav.v_enu_fps);
    if (st == IGI_OK) {
        st = igi__check_position(nav_x.lat_rad, nav_x.lon_rad, nav_x.alt_ft,
                                 nav_x.wander_rad, nav_x.v_enu_fps);
    }
    if (st != IGI_OK) {
        return st;
    }
    for (i = 0u; i < f->n; ++i) {
        if (zero[i] != 0u) {
            f->x[i] = IGI_R(0.0);
        }
    }
    f->nav = nav;
    f->nav_x = nav_x;
    /* the cycle's altitude change (Q of B, C) is the INS's, not the reset's */
    f->cyc_h0_ft -= c.dalt_ft;
    *fb = c;
    return IGI_OK;
}
