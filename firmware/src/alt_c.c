/*
 * alt_c.c -- design C: one random-walk effective scale factor e_seff
 * (Section 3.4).
 *   delta h_b = h e_seff                                           (Eq. 3-17)
 *   e_seff' = w                                                    (Eq. 3-19)
 *   Q = 2 beta_hsf sigma_hsf^2 dt + 2 (v/d_alt) sigma_alt^2 dt / h^2
 *       + sigma_alt^2 2 |dh| / h^3                    per cycle    (Eq. 3-27)
 * with h replaced by max(|h|, min_alt_c_ft) in the 1/h terms [choice: the
 * equation is singular at h = 0].  Internal unit: milli-units.
 * cfg.alt_c_model = IGI_ALT_C_RANDOM_CONSTANT: e_seff' = 0 and Q = 0, the
 * random constant of Myers and Butler (Sections I, 3.4 and V).
 */
#include "igi_internal.h"

igi_status igi_alt_c_info(size_t *n_alt, igi_real scale[IGI_MAX_ALT_STATES],
                          const char *name[IGI_MAX_ALT_STATES])
{
    *n_alt = 1u;
    scale[IGI_ALT_IDX(IGI_ST_C_ESEFF)] = IGI_SCALE_MILLI;
    scale[IGI_ALT_IDX(IGI_ST_ALT1)] = IGI_SCALE_ONE;
    name[IGI_ALT_IDX(IGI_ST_C_ESEFF)] = "e_seff";
    name[IGI_ALT_IDX(IGI_ST_ALT1)] = "";
    return IGI_OK;
}

igi_status igi_alt_c_defaults(igi_filter_config *cfg)
{
    /* [choice] sigma of e_hsf + e_po / h0 (Eq. 3-18), independent terms */
    igi_real po = cfg->sigma_alt_ft / IGI_FILTER_REF_ALT_FT;
    cfg->sigma0_eseff = IGI_SQRT((cfg->sigma_hsf * cfg->sigma_hsf) + (po * po));
    return IGI_OK;
}

igi_status igi_alt_c_terms(const igi_filter_config *cfg, igi_real alt_ft,
                           igi_real speed_fps, igi_alt_terms *t)
{
    (void)cfg;
    (void)speed_fps;
    t->n_alt = 1u;
    t->dhb[IGI_ALT_IDX(IGI_ST_C_ESEFF)] = alt_ft;       /* Eq. 3-17 */
    t->dhb[IGI_ALT_IDX(IGI_ST_ALT1)] = IGI_R(0.0);
    t->self_ps[IGI_ALT_IDX(IGI_ST_C_ESEFF)] = IGI_R(0.0);  /* Eq. 3-19: random walk */
    t->self_ps[IGI_ALT_IDX(IGI_ST_ALT1)] = IGI_R(0.0);
    return IGI_OK;
}

igi_status igi_alt_c_q(const igi_filter_config *cfg, const igi_cycle *c,
                       igi_real q[IGI_MAX_ALT_STATES])
{
    igi_real h = IGI_FABS(c->alt_ft);
    igi_real s2 = cfg->sigma_alt_ft * cfg->sigma_alt_ft;

    q[IGI_ALT_IDX(IGI_ST_ALT1)] = IGI_R(0.0);
    if (cfg->alt_c_model == IGI_ALT_C_RANDOM_CONSTANT) {
        q[IGI_ALT_IDX(IGI_ST_C_ESEFF)] = IGI_R(0.0);   /* no driving noise */
        return IGI_OK;
    }
    if (h < cfg->min_alt_c_ft) {
        h = cfg->min_alt_c_ft;
    }
    q[IGI_ALT_IDX(IGI_ST_C_ESEFF)] = (IGI_R(2.0) * cfg->beta_hsf_ps * cfg->sigma_hsf * cfg->sigma_hsf
           * c->dt_s)                                             /* Eq. 3-22 */
         + (IGI_R(2.0) * (c->speed_fps / cfg->d_alt_ft) * s2 * c->dt_s
           / (h * h))                                             /* Eq. 3-23 / h^2 */
         + ((s2 * IGI_R(2.0) * IGI_FABS(c->dalt_ft)) / (h * h * h)); /* Eq. 3-26 */
    return IGI_OK;
}
