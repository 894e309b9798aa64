/*
 * truth_linear.c -- the truth model as a linear system (truth_linear.h).
 */
#include "truth_linear.h"

#include <stdio.h>
#include <string.h>

/* a step's draws are at most one per source state */
typedef char tl_noise_bound_check[(TL_MAX_NOISE >= TS_COUNT) ? 1 : -1];

/* Navigation block: states 1-9 and 11 (truth_model.c's is_nav_state). */
static int is_nav(int i)
{
    return i <= TS_EPS_Z || i == TS_DAHAT;
}

static int fail(char *err, size_t errlen, int code, const char *what)
{
    if (err != NULL && errlen > 0) {
        (void)snprintf(err, errlen, "truth linear form: %s (code %d)", what, code);
    }
    return code;
}

/* The truth model's parameters as mission.c's setup_truth takes them. */
static void run_params(const sim_scenario *sc, truth_params *p)
{
    truth_default_params(p);
    p->k1_ps = sc->k1_ps;
    p->k2_ps2 = sc->k2_ps2;
    p->k3_ps3 = sc->k3_ps3;
    p->derive_nav_x0 = 0;
}

/* m0 and M: x0 under the scenario's rules (scenario_initial_state: the
 * drawn values, then Eqs. 2-15..2-18, which overwrite rows with linear
 * combinations of the others) is affine in the drawn values, so m0 is
 * x0 with every draw 0 and column j of M is x0 with the j-th drawn state
 * at its sigma0, less m0 (exact but in the rows the rules derive, where the
 * difference rounds to 1e-16 of m0).  Prescribed states take their table
 * value at t0, as truth_init_state sets them (their rows of M are 0). */
static void initial_decomposition(tl_ctx *c)
{
    const sim_scenario *sc = c->sc;
    double v[TS_COUNT], col[TS_COUNT];
    int i, j;
    memset(v, 0, sizeof v);
    (void)scenario_initial_state(sc, v, c->m0);   /* SCN_OK: sc and x0 non-NULL, drawn given */
    c->n_drawn = 0;
    for (i = 0; i < TS_COUNT; ++i) {
        if (!sc->sources[i].draw_x0) {
            continue;
        }
        v[i] = sc->sources[i].sigma0;
        (void)scenario_initial_state(sc, v, col);
        v[i] = 0.0;
        for (j = 0; j < TS_COUNT; ++j) {
            c->M[j][c->n_drawn] = col[j] - c->m0[j];
        }
        c->drawn_state[c->n_drawn++] = i;
    }
    for (i = 0; i < TS_COUNT; ++i) {
        if (sc->sources[i].table_len > 0) {
            c->m0[i] = truth_table_value(&sc->sources[i], c->traj[0].t_s);
            for (j = 0; j < TS_COUNT; ++j) {
                c->M[i][j] = 0.0;
            }
        }
    }
}

/* The source state of each draw of a step, in truth_step's order: the
 * random walks (the model's rw_idx), then the Markov sources with sigma > 0
 * (mk_idx); the dynamic rows. */
static void step_structure(tl_ctx *c)
{
    const truth_model *tm = &c->tm;
    int e, n = 0, i;
    for (e = 0; e < tm->n_rw; ++e) {
        c->noise_state[n++] = tm->rw_idx[e];
    }
    for (e = 0; e < tm->n_mk; ++e) {
        if (tm->src[tm->mk_idx[e]].sigma > 0.0) {
            c->noise_state[n++] = tm->mk_idx[e];
        }
    }
    c->n_noise = n;                 /* = tm->n_noise: the model counts them the same way */
    c->n_dyn = 0;
    for (i = 0; i < TS_COUNT; ++i) {
        if (is_nav(i) || ((i == TS_TU || i == TS_BU) && tm->src[i].table_len == 0)) {
            c->dyn_rows[c->n_dyn++] = i;
        }
    }
}

int tl_init(tl_ctx *c, const sim_scenario *sc, const sim_traj_sample *traj, size_t n_samples,
            char *err, size_t errlen)
{
    truth_params p;
    int rc;
    if (c == NULL || sc == NULL || traj == NULL) {
        return fail(err, errlen, TL_ERR_ARG, "NULL argument");
    }
    if (n_samples < 2) {
        return fail(err, errlen, TL_ERR_ARG, "fewer than two trajectory samples");
    }
    memset(c, 0, sizeof *c);
    c->sc = sc;
    c->traj = traj;
    c->n_samples = n_samples;
    initial_decomposition(c);
    run_params(sc, &p);
    rc = truth_init_state(&c->tm, sc->sources, &p, &traj[0], sc->seed, c->m0);
    if (rc != TRUTH_OK) {
        memset(c, 0, sizeof *c);
        return fail(err, errlen, TL_ERR_ARG, "truth_init_state refused the scenario");
    }
    step_structure(c);
    return TL_OK;
}

int tl_step_at(tl_ctx *c, size_t k, tl_step *out)
{
    int rc, i, j;
    if (c == NULL || out == NULL || c->traj == NULL) {
        return TL_ERR_ARG;
    }
    if (k + 1 >= c->n_samples) {
        return TL_ERR_RANGE;
    }
    rc = truth_step_linear(&c->tm, &c->traj[k], &c->traj[k + 1], &out->phi[0][0],
                           &out->gamma[0][0], TL_MAX_NOISE, out->u);
    if (rc != TRUTH_OK) {
        return TL_ERR_ARG;
    }
    for (i = 0; i < TS_COUNT; ++i) {
        for (j = c->n_noise; j < TL_MAX_NOISE; ++j) {
            out->gamma[i][j] = 0.0;
        }
    }
    out->n_noise = c->n_noise;
    return TL_OK;
}

int tl_initial(const tl_ctx *c, double m0[TS_COUNT], double M[TS_COUNT][TS_COUNT],
               int *n_drawn, int drawn_state[TS_COUNT])
{
    if (c == NULL) {
        return TL_ERR_ARG;
    }
    if (m0 != NULL) {
        memcpy(m0, c->m0, sizeof c->m0);
    }
    if (M != NULL) {
        memcpy(M, c->M, sizeof c->M);
    }
    if (n_drawn != NULL) {
        *n_drawn = c->n_drawn;
    }
    if (drawn_state != NULL) {
        memcpy(drawn_state, c->drawn_state, sizeof c->drawn_state);
    }
    return TL_OK;
}

int tl_noise_state(const tl_ctx *c, int j)
{
    if (c == NULL) {
        return TL_ERR_ARG;
    }
    if (j < 0 || j >= c->n_noise) {
        return TL_ERR_RANGE;
    }
    return c->noise_state[j];
}

int tl_dynamic_rows(const tl_ctx *c, int rows[TS_COUNT])
{
    if (c == NULL || rows == NULL) {
        return TL_ERR_ARG;
    }
    memcpy(rows, c->dyn_rows, sizeof c->dyn_rows);
    return c->n_dyn;
}

void tl_free(tl_ctx *c)
{
    if (c != NULL) {
        memset(c, 0, sizeof *c);
    }
}
