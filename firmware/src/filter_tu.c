/*
 * filter_tu.c -- igi_filter_time_update: x <- Phi x and the Thornton U-D
 * time update (filter_thornton.c) over the cycle accumulated by
 * igi_filter_ins_sample, with the cycle's process noise (filter_model.c).
 */
#include <string.h>

#include "igi_internal.h"
#include "ud_internal.h"

/* The cycle's Q inputs (igi_cycle) from the sums accumulated by
 * igi_filter_ins_sample and f's INS state, and the cycle's mean specific
 * force into fcyc (sum dv / sum dt, E, N, U; design D only, else not
 * written). */
static void cycle_inputs(const igi_filter *f, igi_cycle *c, igi_real fcyc[3])
{
    const igi_real *const v = f->nav.v_enu_fps;
    c->dt_s = f->cyc_dt_s;
    c->speed_fps = IGI_SQRT((v[0] * v[0]) + (v[1] * v[1]) + (v[2] * v[2]));
    c->dvh_fps = IGI_SQRT((f->cyc_dv_e_fps * f->cyc_dv_e_fps)
                          + (f->cyc_dv_n_fps * f->cyc_dv_n_fps));
    c->alt_ft = f->nav.alt_ft;
    c->dalt_ft = f->nav.alt_ft - f->cyc_h0_ft;
#if IGI_HAS_DESIGN_D
    /* the cycle's mean specific force and its change from the previous
     * cycle's (design D's ab noise; 0 at the first cycle after init) */
    fcyc[0] = f->cyc_dv_e_fps / f->cyc_dt_s;
    fcyc[1] = f->cyc_dv_n_fps / f->cyc_dt_s;
    fcyc[2] = f->cyc_dv_u_fps / f->cyc_dt_s;
    if (f->fcyc_prev_ok != 0u) {
        const igi_real de = fcyc[0] - f->fcyc_prev_fps2[0];
        const igi_real dn = fcyc[1] - f->fcyc_prev_fps2[1];
        c->dfz_fps2 = fcyc[2] - f->fcyc_prev_fps2[2];
        c->dfh_fps2 = IGI_SQRT((de * de) + (dn * dn));
    } else {
        c->dfz_fps2 = IGI_R(0.0);
        c->dfh_fps2 = IGI_R(0.0);
    }
#else
    (void)fcyc;   /* design D only */
    c->dfz_fps2 = IGI_R(0.0);
    c->dfh_fps2 = IGI_R(0.0);
#endif
}

igi_status igi_filter_time_update(igi_filter *f)
{
    igi_real q_s[IGI_FILTER_MAX_STATES];
    igi_real qsel[IGI_FILTER_MAX_STATES];
    igi_real x_new[IGI_FILTER_MAX_STATES];
    size_t sel[IGI_FILTER_MAX_STATES];
    igi_cycle c;
    igi_real fcyc[3];
    size_t n;
    size_t i;
    size_t j;
    size_t r;
    size_t p;
    igi_status st;

    if (f == NULL) {
        return IGI_ERR_NULL;
    }
    st = igi__filter_valid(f);
    if (st != IGI_OK) {
        return st;
    }
    if (f->n_pending == 0u) {
        return IGI_ERR_ORDER;
    }
    n = f->n;
    cycle_inputs(f, &c, fcyc);
    st = igi_model_q(&f->cfg, n, f->scale, &c, q_s);
    if (st != IGI_OK) {
        return st;
    }
    /* a NaN would fail the q > 0 test below and silently drop the noise */
    if (!igi__all_finite(q_s, n)) {
        return IGI_ERR_NONFINITE;
    }

    /* x <- Phi x from the structured Phi (igi_filter.phi_core): a core row
     * over its columns but tu and tru (zero in it) and, past row 0,
     * longitude (ditto); a diagonal row, and Phi(tu, tru).  The terms left
     * out are zeros: the same sums as the dense loop. */
    for (r = 0u; r < (size_t)IGI_FILTER_PHI_CORE_ROWS; ++r) {
        const igi_real *row = f->phi_core[r];
        igi_real acc = IGI_R(0.0);
        if (r == 0u) {
            acc += row[0] * f->x[0];
        }
        for (j = 1u; j < (size_t)IGI_ST_TU; ++j) {
            acc += row[j] * f->x[j];
        }
        for (j = (size_t)IGI_ST_TRU + 1u; j < n; ++j) {
            acc += row[j] * f->x[j];
        }
        x_new[(r < IGI_PHI_ROW_DAZ) ? r : (size_t)IGI_ST_DAZ] = acc;
    }
    for (i = (size_t)IGI_ST_TU; i < n; ++i) {
        if (i != (size_t)IGI_ST_DAZ) {
            x_new[i] = IGI_R(0.0) + (f->phi_diag[i] * f->x[i]);
        }
    }
    x_new[IGI_ST_TU] += f->phi_tu_tru * f->x[IGI_ST_TRU];
    /* x = Phi x finite and inside the envelope before anything is written */
    if (!igi__in_envelope(f, x_new)) {
        return IGI_ERR_ENVELOPE;
    }
    /* G selects the states with non-zero noise (positions have none) */
    p = 0u;
    for (i = 0u; i < n; ++i) {
        if (q_s[i] > IGI_R(0.0)) {
            sel[p] = i;
            qsel[p] = q_s[i];
            ++p;
        }
    }
    st = igi__ud_thornton_nav(n, f->ud, &f->phi_core[0][0], f->phi_diag, f->phi_tu_tru,
                              p, sel, qsel, &f->scratch->u.ud);
    if (st != IGI_OK) {
        return st;
    }
    /* a variance the readouts could no longer return (report units) */
    if (!igi__variances_readable(f, f->scratch->u.ud.ud)) {
        return IGI_ERR_NUMERIC;
    }
    (void)memcpy(f->ud, f->scratch->u.ud.ud, IGI_UD_LEN(n) * sizeof f->ud[0]);
    for (i = 0u; i < IGI_N_MAX; ++i) {
        f->x[i] = (i < n) ? x_new[i] : IGI_R(0.0);
        f->q_last[i] = q_s[i];
    }
    f->nav_x = f->nav;
#if IGI_HAS_DESIGN_D
    for (i = 0u; i < 3u; ++i) {
        f->fcyc_prev_fps2[i] = fcyc[i];
    }
    f->fcyc_prev_ok = 1u;
#endif
    igi__cycle_reset(f);
    f->n_cycles += 1u;
    return IGI_OK;
}
