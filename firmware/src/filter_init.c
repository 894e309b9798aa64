/*
 * filter_init.c -- igi_filter_init (igi_filter_init_abi): checks the caller's
 * build signature, validates the configuration and the
 * initial navigation state, then sets x = 0, U = I, D = diag(sigma0^2)
 * (Table 3-1) and starts the first cycle.
 */
#include <string.h>

#include "igi_internal.h"
#include "ud_internal.h"

igi_status igi_filter_init_abi(igi_filter *f, const igi_filter_config *cfg,
                               const igi_nav_state *nav0, igi_filter_scratch *scratch,
                               uint32_t abi_signature)
{
    igi_real sigma0[IGI_FILTER_MAX_STATES];
    size_t n;
    size_t i;
    igi_status st;

    /* First: with another layout every pointer below is to storage of the
     * wrong size, so nothing may be read or written through it. */
    if (igi_abi_check(abi_signature) != IGI_OK) {
        return IGI_ERR_ABI;
    }
    if ((f == NULL) || (cfg == NULL) || (nav0 == NULL) || (scratch == NULL)) {
        return IGI_ERR_NULL;
    }
    st = igi__config_check(cfg, NULL);
    if (st == IGI_OK) {
        st = igi__nav_check(nav0, NULL);
    }
    if (st != IGI_OK) {
        return st;
    }
    f->cfg = *cfg;
    f->scratch = scratch;
    (void)igi_model_scales(cfg->design, &f->n, f->scale);
    (void)igi__sigma0(cfg, sigma0);
    n = f->n;
    for (i = 0u; i < (size_t)IGI_FILTER_MAX_STATES; ++i) {
        f->x[i] = IGI_R(0.0);
        f->q_last[i] = IGI_R(0.0);
    }
    for (i = 0u; i < IGI_UD_LEN(IGI_FILTER_MAX_STATES); ++i) {
        f->ud[i] = IGI_R(0.0);
    }
    for (i = 0u; i < n; ++i) {
        igi_real s = sigma0[i] * f->scale[i];
        f->ud[IGI_UD_IDX(i, i)] = s * s;   /* U = I, D = diag(sigma0^2) */
    }
    f->nav = *nav0;
    f->nav_x = *nav0;
    igi__cycle_reset(f);
    f->n_cycles = 0u;
    f->n_accepted = 0u;
    f->n_rejected = 0u;
    f->meas_geo_ok = 0u;   /* the measurements' geometry cache: empty */
    (void)memset(f->fcyc_prev_fps2, 0, sizeof f->fcyc_prev_fps2);
    f->fcyc_prev_ok = 0u;  /* no cycle ended yet: D's ab Q has no change */
    f->magic = IGI_FILTER_MAGIC;
    return IGI_OK;
}
