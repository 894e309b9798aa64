/*
 * alt_d.c -- design D (igi's, not the report's; docs/filter.md,
 * docs/design_d.md): A's two altimeter states and the static-pressure
 * coefficient c_sp, then the horizontal accelerometer errors ab_x, ab_y
 * along platform x and y.
 *   delta h_b = e_po + h e_hsf + c_sp v^2                    (Eq. 2-6)
 *   e_po and e_hsf as A                                     (Eqs. 3-8..3-13)
 *   c_sp' = 0: a random constant (Table 2-5), no noise; v the INS's 3-D
 *     speed (the Eq. 2-6 term c_sp v^2; its tau_b v_z term is left out)
 *   ab_x' = w, ab_y' = w: random walks whose noise per cycle is
 *     n_abh dt + (sigma_mis_v dfz)^2 + (sigma_mis_h |dfh|)^2
 *   with dfz, |dfh| the change of the cycle's mean specific force (up; the
 *   norm of east, north) from the previous cycle's: the platform-fixed
 *   horizontal accelerometer error of Eq. 2-5 (bias ABx, ABy; misalignments
 *   XAy, YAx times f_z; XAz, YAz and ASF times f_h, Table 2-5) as a random
 *   walk that moves when the specific force does.
 * They couple into dve, dvn through the platform-to-ENU rotation
 * (filter_model.c).  Internal units: e_po ft, e_hsf milli-units, c_sp
 * micro-units, ab_x and ab_y micro-g.
 */
#include "igi_internal.h"

igi_status igi_alt_d_info(size_t *n_alt, igi_real scale[IGI_MAX_ALT_STATES],
                          const char *name[IGI_MAX_ALT_STATES])
{
    (void)igi_alt_a_info(n_alt, scale, name);
    *n_alt = 5u;
    scale[IGI_ALT_IDX(IGI_ST_D_CSP)] = IGI_SCALE_MICRO;
    scale[IGI_ALT_IDX(IGI_ST_D_ABX)] = IGI_SCALE_ACC_UG_PER_FPS2;
    scale[IGI_ALT_IDX(IGI_ST_D_ABY)] = IGI_SCALE_ACC_UG_PER_FPS2;
    name[IGI_ALT_IDX(IGI_ST_D_CSP)] = "c_sp";
    name[IGI_ALT_IDX(IGI_ST_D_ABX)] = "ab_x";
    name[IGI_ALT_IDX(IGI_ST_D_ABY)] = "ab_y";
    return IGI_OK;
}

igi_status igi_alt_d_terms(const igi_filter_config *cfg, igi_real alt_ft,
                           igi_real speed_fps, igi_alt_terms *t)
{
    (void)igi_alt_a_terms(cfg, alt_ft, speed_fps, t);
    t->n_alt = 5u;
    /* Eq. 2-6: d(delta h_b)/d(c_sp) = v^2; a random constant */
    t->dhb[IGI_ALT_IDX(IGI_ST_D_CSP)] = speed_fps * speed_fps;
    t->self_ps[IGI_ALT_IDX(IGI_ST_D_CSP)] = IGI_R(0.0);
    /* the accelerometer errors are no part of delta h_b, random walks */
    t->dhb[IGI_ALT_IDX(IGI_ST_D_ABX)] = IGI_R(0.0);
    t->dhb[IGI_ALT_IDX(IGI_ST_D_ABY)] = IGI_R(0.0);
    t->self_ps[IGI_ALT_IDX(IGI_ST_D_ABX)] = IGI_R(0.0);
    t->self_ps[IGI_ALT_IDX(IGI_ST_D_ABY)] = IGI_R(0.0);
    return IGI_OK;
}

igi_status igi_alt_d_q(const igi_filter_config *cfg, const igi_cycle *c,
                       igi_real q[IGI_MAX_ALT_STATES])
{
    const igi_real mv = cfg->sigma_mis_v_rad * c->dfz_fps2;
    const igi_real mh = cfg->sigma_mis_h_rad * c->dfh_fps2;
    const igi_real q_ab = ((cfg->n_abh_fps2sq_ps * c->dt_s) + (mv * mv)) + (mh * mh);
    (void)igi_alt_a_q(cfg, c, q);
    q[IGI_ALT_IDX(IGI_ST_D_CSP)] = IGI_R(0.0);   /* random constant */
    q[IGI_ALT_IDX(IGI_ST_D_ABX)] = q_ab;
    q[IGI_ALT_IDX(IGI_ST_D_ABY)] = q_ab;
    return IGI_OK;
}
