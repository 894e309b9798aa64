/*
 * cov_q1_stub.c -- stand-ins for the truth-side interfaces of
 * cov_q1_stub.h, until their real implementations land: the linear truth
 * step by probing truth_step (a noise-free model for phi and u, a noisy one
 * with fixed probe generators for gamma), the initial values by probing
 * scenario_initial_state, H_t by central differences of meas_generate
 * noise-free, T by probing mis_filter_truth.
 */
#include "cov_q1_stub.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "measurements.h"
#include "mission_record.h"

/* The probe generators' seeds: any fixed ones (their draws are inverted). */
#define PROBE_SEED0 0x9e3779b97f4a7c15ULL

static void params_of(const sim_scenario *sc, truth_params *p, int noise_on)
{
    truth_default_params(p);
    p->k1_ps = sc->k1_ps;
    p->k2_ps2 = sc->k2_ps2;
    p->k3_ps3 = sc->k3_ps3;
    p->derive_nav_x0 = 0;
    p->noise_on = noise_on;
}

/* Invert a (n x n, ld TL_MAX_NOISE) by Gauss-Jordan with partial pivoting.
 * 0 or -1 (singular). */
static int invert(int n, double a[TL_MAX_NOISE][TL_MAX_NOISE],
                  double inv[TL_MAX_NOISE][TL_MAX_NOISE])
{
    int i, j, k;
    for (i = 0; i < n; ++i) {
        for (j = 0; j < n; ++j) {
            inv[i][j] = (i == j) ? 1.0 : 0.0;
        }
    }
    for (k = 0; k < n; ++k) {
        int p = k;
        double piv;
        for (i = k + 1; i < n; ++i) {
            if (fabs(a[i][k]) > fabs(a[p][k])) {
                p = i;
            }
        }
        if (a[p][k] == 0.0) {
            return -1;
        }
        for (j = 0; j < n; ++j) {
            double t = a[k][j];
            a[k][j] = a[p][j];
            a[p][j] = t;
            t = inv[k][j];
            inv[k][j] = inv[p][j];
            inv[p][j] = t;
        }
        piv = a[k][k];
        for (j = 0; j < n; ++j) {
            a[k][j] /= piv;
            inv[k][j] /= piv;
        }
        for (i = 0; i < n; ++i) {
            if (i != k && a[i][k] != 0.0) {
                const double fct = a[i][k];
                for (j = 0; j < n; ++j) {
                    a[i][j] -= fct * a[k][j];
                    inv[i][j] -= fct * inv[k][j];
                }
            }
        }
    }
    return 0;
}

int tl_init(tl_ctx *c, const sim_scenario *sc, const sim_traj_sample *traj, size_t n_samples,
            char *err, size_t errlen)
{
    static double w[TL_MAX_NOISE][TL_MAX_NOISE];
    double zero[TS_COUNT], x0[TS_COUNT], drawn[TS_COUNT], col[TS_COUNT];
    truth_params p;
    int i, j, e;
    if (c == NULL || sc == NULL || traj == NULL || n_samples < 2) {
        (void)snprintf(err, errlen, "tl_init: bad arguments");
        return -1;
    }
    memset(c, 0, sizeof *c);
    c->sc = sc;
    c->traj = traj;
    c->n_samples = n_samples;
    memset(zero, 0, sizeof zero);
    if (scenario_initial_state(sc, zero, x0) != SCN_OK) {
        (void)snprintf(err, errlen, "tl_init: scenario_initial_state failed");
        return -1;
    }
    params_of(sc, &p, 0);
    if (truth_init_state(&c->tm_off, sc->sources, &p, &traj[0], 1u, x0) != TRUTH_OK) {
        (void)snprintf(err, errlen, "tl_init: truth_init_state failed");
        return -1;
    }
    memcpy(c->m0, truth_state(&c->tm_off), sizeof c->m0);
    params_of(sc, &p, 1);
    if (truth_init_state(&c->tm_on, sc->sources, &p, &traj[0], 1u, x0) != TRUTH_OK) {
        (void)snprintf(err, errlen, "tl_init: truth_init_state failed");
        return -1;
    }
    /* noise columns: random walks in state order, then Markov sources with
     * sigma > 0 in state order (truth_model.h) */
    for (e = 0; e < c->tm_on.n_rw; ++e) {
        c->noise_state[c->n_noise++] = c->tm_on.rw_idx[e];
    }
    for (e = 0; e < c->tm_on.n_mk; ++e) {
        if (sc->sources[c->tm_on.mk_idx[e]].sigma > 0.0) {
            c->noise_state[c->n_noise++] = c->tm_on.mk_idx[e];
        }
    }
    if (c->n_noise != c->tm_on.n_noise || c->n_noise > TL_MAX_NOISE) {
        (void)snprintf(err, errlen, "tl_init: %d noise columns, the model draws %d",
                       c->n_noise, c->tm_on.n_noise);
        return -1;
    }
    for (j = 0; j < c->n_noise; ++j) {
        sim_rng r;
        double v[TL_MAX_NOISE];
        rng_seed(&c->probe_rng[j], PROBE_SEED0 + (uint64_t)(unsigned)j);
        r = c->probe_rng[j];
        rng_gauss_fill(&r, v, (size_t)c->n_noise);
        for (i = 0; i < c->n_noise; ++i) {
            w[i][j] = v[i];   /* column j: probe j's draws */
        }
    }
    if (c->n_noise > 0 && invert(c->n_noise, w, c->w_inv) != 0) {
        (void)snprintf(err, errlen, "tl_init: probe draws singular");
        return -1;
    }
    /* initial values: linear in the drawn values */
    for (i = 0; i < TS_COUNT; ++i) {
        if (!sc->sources[i].draw_x0 || !(sc->sources[i].sigma0 > 0.0)) {
            continue;
        }
        memset(drawn, 0, sizeof drawn);
        drawn[i] = sc->sources[i].sigma0;
        if (scenario_initial_state(sc, drawn, col) != SCN_OK) {
            (void)snprintf(err, errlen, "tl_init: scenario_initial_state failed");
            return -1;
        }
        for (j = 0; j < TS_COUNT; ++j) {
            c->M[j][c->n_drawn] = col[j] - x0[j];
        }
        c->drawn_state[c->n_drawn++] = i;
    }
    return 0;
}

/* One probe: the step from x at sample k, noise as tm's generator gives. */
static void probe(truth_model *tm, const sim_traj_sample *from, const sim_traj_sample *to,
                  const double x[TS_COUNT], double out[TS_COUNT])
{
    memcpy(tm->x, x, sizeof tm->x);
    tm->t_s = from->t_s;
    tm->cache_valid = 0;
    (void)truth_step(tm, from, to);
    memcpy(out, tm->x, sizeof tm->x);
}

int tl_step_at(tl_ctx *c, size_t k, tl_step *out)
{
    static double y[TL_MAX_NOISE][TS_COUNT];
    double x[TS_COUNT], r[TS_COUNT];
    const sim_traj_sample *from, *to;
    int i, j, p;
    if (c == NULL || out == NULL || k + 1 >= c->n_samples) {
        return -1;
    }
    from = &c->traj[k];
    to = &c->traj[k + 1];
    memset(x, 0, sizeof x);
    probe(&c->tm_off, from, to, x, out->u);
    for (j = 0; j < TS_COUNT; ++j) {
        x[j] = 1.0;
        probe(&c->tm_off, from, to, x, r);
        x[j] = 0.0;
        for (i = 0; i < TS_COUNT; ++i) {
            out->phi[i][j] = r[i] - out->u[i];
        }
    }
    for (p = 0; p < c->n_noise; ++p) {
        c->tm_on.rng = c->probe_rng[p];
        probe(&c->tm_on, from, to, x, r);
        for (i = 0; i < TS_COUNT; ++i) {
            y[p][i] = r[i] - out->u[i];   /* gamma w_p */
        }
    }
    memset(out->gamma, 0, sizeof out->gamma);
    for (i = 0; i < TS_COUNT; ++i) {
        double big = 0.0;
        for (j = 0; j < c->n_noise; ++j) {
            double acc = 0.0;
            for (p = 0; p < c->n_noise; ++p) {
                acc += y[p][i] * c->w_inv[p][j];
            }
            out->gamma[i][j] = acc;
            big = fmax(big, fabs(acc));
        }
        /* the solve leaves rounding residue (1e-16 of the row's largest)
         * where a draw does not reach: exact zeros there */
        for (j = 0; j < c->n_noise; ++j) {
            if (fabs(out->gamma[i][j]) <= 1e-11 * big) {
                out->gamma[i][j] = 0.0;
            }
        }
    }
    out->n_noise = c->n_noise;
    return 0;
}

int tl_initial(const tl_ctx *c, double m0[TS_COUNT], double M[TS_COUNT][TS_COUNT], int *n_drawn,
               int drawn_state[TS_COUNT])
{
    if (c == NULL || m0 == NULL || M == NULL || n_drawn == NULL || drawn_state == NULL) {
        return -1;
    }
    memcpy(m0, c->m0, sizeof c->m0);
    memcpy(M, c->M, sizeof c->M);
    *n_drawn = c->n_drawn;
    memcpy(drawn_state, c->drawn_state, sizeof c->drawn_state);
    return 0;
}

void tl_free(tl_ctx *c)
{
    (void)c;
}

int tl_noise_state(const tl_ctx *c, int j)
{
    return (c != NULL && j >= 0 && j < c->n_noise) ? c->noise_state[j] : -1;
}

int ml_rows(const constellation *c, const sim_traj_sample *s, int sat_id, double h_pr[TS_COUNT],
            double h_rr[TS_COUNT])
{
    static const int st[9] = {TS_DLON, TS_DLAT, TS_DH, TS_DVE, TS_DVN, TS_DVZ,
                              TS_TU, TS_BU, TS_TRU};
    static const double step[9] = {1e-6, 1e-6, 20.0, 0.1, 0.1, 0.1, 10.0, 0.1, 0.1};
    double x[TS_COUNT];
    meas_cfg cfg;
    int ids[1], k;
    if (c == NULL || s == NULL || h_pr == NULL || h_rr == NULL) {
        return -1;
    }
    meas_default_cfg(&cfg);
    cfg.noise_on = 0;
    ids[0] = sat_id;
    memset(x, 0, sizeof x);
    memset(h_pr, 0, sizeof(double) * TS_COUNT);
    memset(h_rr, 0, sizeof(double) * TS_COUNT);
    for (k = 0; k < 9; ++k) {
        sim_meas mp[2], mm[2];
        size_t n = 0;
        sim_rng rng;
        rng_seed(&rng, 1u);
        x[st[k]] = step[k];
        if (meas_generate(c, &cfg, s, x, ids, 1, 0, &rng, mp, 2, &n) != MEAS_OK || n != 2) {
            return -1;
        }
        x[st[k]] = -step[k];
        if (meas_generate(c, &cfg, s, x, ids, 1, 0, &rng, mm, 2, &n) != MEAS_OK || n != 2) {
            return -1;
        }
        x[st[k]] = 0.0;
        h_pr[st[k]] = (mp[0].value - mm[0].value) / (2.0 * step[k]);
        h_rr[st[k]] = (mp[1].value - mm[1].value) / (2.0 * step[k]);
    }
    return 0;
}

int ml_filter_truth_matrix(int d, const sim_traj_sample *s,
                           double T[IGI_FILTER_MAX_STATES][TS_COUNT])
{
    double x[TS_COUNT], tv[IGI_FILTER_MAX_STATES], extra;
    int i, j;
    if (s == NULL || T == NULL || d < 0 || d >= MIS_N_DESIGNS) {
        return -1;
    }
    for (j = 0; j < TS_COUNT; ++j) {
        memset(x, 0, sizeof x);
        x[j] = 1.0;
        mis_filter_truth(d, s, x, 0.0, tv, &extra);
        for (i = 0; i < IGI_FILTER_MAX_STATES; ++i) {
            T[i][j] = tv[i];
        }
    }
    return 0;
}

/* The report's group of truth state i (Table 2-5). */
static const char *group_of(int i)
{
    if (i <= TS_EPS_Z || i == TS_DAHAT) {
        return "initial navigation";
    }
    if (i >= TS_DXF && i <= TS_ZGY) {
        return "gyro";
    }
    if (i >= TS_ABX && i <= TS_ZAY) {
        return "accelerometer";
    }
    if (i >= TS_DGE && i <= TS_DGZ) {
        return "gravity";
    }
    switch (i) {
    case TS_EPO: return "altimeter e_po";
    case TS_EHSF: return "altimeter e_hsf";
    case TS_CSP: return "altimeter c_sp";
    case TS_TAUB: return "altimeter tau_b";
    default: return "clock";
    }
}

size_t budget_sources(const tl_ctx *c, budget_source out[], size_t cap)
{
    int has_noise[TS_COUNT] = {0}, has_init[TS_COUNT] = {0};
    size_t n = 0;
    int j;
    if (c == NULL) {
        return 0;
    }
    for (j = 0; j < c->n_noise; ++j) {
        has_noise[c->noise_state[j]] = 1;
    }
    for (j = 0; j < c->n_drawn; ++j) {
        has_init[c->drawn_state[j]] = 1;
    }
    for (j = 0; j < c->n_drawn; ++j, ++n) {
        int st = c->drawn_state[j];
        if (n < cap) {
            (void)snprintf(out[n].name, sizeof out[n].name, "%s%s", scenario_state_name(st),
                           has_noise[st] ? " (initial)" : "");
            (void)snprintf(out[n].group, sizeof out[n].group, "%s", group_of(st));
            out[n].kind = SRC_K_INITIAL;
            out[n].state = st;
        }
    }
    for (j = 0; j < c->n_noise; ++j, ++n) {
        int st = c->noise_state[j];
        if (n < cap) {
            (void)snprintf(out[n].name, sizeof out[n].name, "%s%s", scenario_state_name(st),
                           has_init[st] ? " (noise)" : "");
            (void)snprintf(out[n].group, sizeof out[n].group, "%s", group_of(st));
            out[n].kind = SRC_K_NOISE;
            out[n].state = st;
        }
    }
    for (j = 0; j < 2; ++j, ++n) {
        if (n < cap) {
            (void)snprintf(out[n].name, sizeof out[n].name, "%s", j == 0 ? "pr noise" : "rr noise");
            (void)snprintf(out[n].group, sizeof out[n].group, "measurement noise");
            out[n].kind = SRC_K_MEAS;
            out[n].state = -1 - j;
        }
    }
    return n;
}
