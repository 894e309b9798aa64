/*
 * cov_run.c -- the covariance analysis of a scenario (cov_engine.h,
 * docs/covariance.md): the nominal firmware filters and the truth's linear
 * steps drive one core per design, cycle by cycle as igi-sim flies.
 */
#include "cov_engine.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "campaign_stats.h"
#include "measurements.h"
#include "mission_designs.h"
#include "mission_limits.h"
#include "mission_record.h"

#define NX TS_COUNT
#define NF_MAX IGI_FILTER_MAX_STATES
#define MAX_SOURCES (2 * TS_COUNT + 3)

/* The states of NEES group g of design d (as the campaign block's "groups",
 * camp_groups); 0 past the design's groups. */
static size_t group_states(int d, size_t g, size_t idx[CAMP_MAX_GROUP_DIM])
{
    size_t first[CAMP_MAX_GROUPS], dim[CAMP_MAX_GROUPS], i;
    const size_t ng = camp_groups(mis_design_id(d), NULL, first, dim);
    if (g >= ng) {
        return 0;
    }
    for (i = 0; i < dim[g]; ++i) {
        idx[i] = first[g] + i;
    }
    return dim[g];
}


/* E[e_g^T P_g^-1 e_g] = tr(P_g^-1 (C_g + m_g m_g^T)), P_g scaled to unit
 * diagonal and Cholesky-factored.  COV_OK or COV_ERR_NUMERIC. */
static int nees_group(const double *P, size_t ldp, const double *ce, size_t n, const double *m,
                      const size_t *idx, size_t ng, double *out)
{
    double L[CAMP_MAX_GROUP_DIM][CAMP_MAX_GROUP_DIM], S[CAMP_MAX_GROUP_DIM][CAMP_MAX_GROUP_DIM];
    double sc[CAMP_MAX_GROUP_DIM], tr = 0.0;
    size_t i, j, k;
    for (i = 0; i < ng; ++i) {
        const double v = P[idx[i] * ldp + idx[i]];
        if (!(v > 0.0)) {
            return COV_ERR_NUMERIC;
        }
        sc[i] = 1.0 / sqrt(v);
    }
    for (i = 0; i < ng; ++i) {
        for (j = 0; j <= i; ++j) {
            double acc = P[idx[i] * ldp + idx[j]] * sc[i] * sc[j];
            for (k = 0; k < j; ++k) {
                acc -= L[i][k] * L[j][k];
            }
            if (i == j) {
                if (!(acc > 0.0)) {
                    return COV_ERR_NUMERIC;
                }
                L[i][i] = sqrt(acc);
            } else {
                L[i][j] = acc / L[j][j];
            }
        }
        for (j = 0; j < ng; ++j) {
            S[i][j] = (ce[idx[i] * n + idx[j]] + m[idx[i]] * m[idx[j]]) * sc[i] * sc[j];
        }
    }
    /* tr(P^-1 S) = sum_j (P^-1 s_j)_j */
    for (j = 0; j < ng; ++j) {
        double y[CAMP_MAX_GROUP_DIM];
        for (i = 0; i < ng; ++i) {   /* L y = s_j */
            double acc = S[i][j];
            for (k = 0; k < i; ++k) {
                acc -= L[i][k] * y[k];
            }
            y[i] = acc / L[i][i];
        }
        for (i = ng; i-- > 0;) {     /* L^T y = y */
            double acc = y[i];
            for (k = i + 1; k < ng; ++k) {
                acc -= L[k][i] * y[k];
            }
            y[i] = acc / L[i][i];
        }
        tr += y[j];
    }
    *out = tr;
    return COV_OK;
}

void cov_result_free(cov_result *res)
{
    int d;
    if (res == NULL) {
        return;
    }
    free(res->src);
    free(res->t_s);
    free(res->jammed);
    free(res->fe);
    free(res->fn);
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        cov_design_out *o = &res->d[d];
        free(o->mean_err);
        free(o->var_src);
        free(o->var_total);
        free(o->filter_var);
        free(o->nees_pred);
        free(o->mean_err_before);
        free(o->var_total_before);
        free(o->filter_var_before);
        free(o->nees_pred_before);
        free(o->real_err);
    }
    free(res->none_mean);
    free(res->none_var_src);
    free(res->none_var_total);
    memset(res, 0, sizeof *res);
}

static int alloc_result(cov_result *res, size_t k_max, size_t n_src, int draw)
{
    int d, ok;
    res->k_max = k_max;
    res->t_s = calloc(k_max, sizeof(double));
    res->jammed = calloc(k_max, sizeof(double));
    res->fe = calloc(k_max, sizeof(double));
    res->fn = calloc(k_max, sizeof(double));
    res->none_mean = calloc(k_max * COV_N_NONE, sizeof(double));
    res->none_var_src = calloc(k_max * n_src * COV_N_NONE, sizeof(double));
    res->none_var_total = calloc(k_max * COV_N_NONE, sizeof(double));
    ok = res->t_s && res->jammed && res->fe && res->fn && res->none_mean && res->none_var_src &&
         res->none_var_total;
    for (d = 0; d < MIS_N_DESIGNS && ok; ++d) {
        cov_design_out *o = &res->d[d];
        const size_t n = o->n;
        if (!o->on) {
            continue;
        }
        o->mean_err = calloc(k_max * n, sizeof(double));
        o->var_src = calloc(k_max * n_src * n, sizeof(double));
        o->var_total = calloc(k_max * n, sizeof(double));
        o->filter_var = calloc(k_max * n, sizeof(double));
        o->nees_pred = calloc(k_max * o->n_groups, sizeof(double));
        o->mean_err_before = calloc(k_max * n, sizeof(double));
        o->var_total_before = calloc(k_max * n, sizeof(double));
        o->filter_var_before = calloc(k_max * n, sizeof(double));
        o->nees_pred_before = calloc(k_max * o->n_groups, sizeof(double));
        ok = o->mean_err && o->var_src && o->var_total && o->filter_var && o->nees_pred &&
             o->mean_err_before && o->var_total_before && o->filter_var_before &&
             o->nees_pred_before;
        if (ok && draw) {
            o->real_err = calloc(k_max * n, sizeof(double));
            ok = o->real_err != NULL;
        }
    }
    return ok ? COV_OK : COV_ERR_NOMEM;
}

/* The state of one run. */
typedef struct cov_ctx {
    const cov_run_cfg *cfg;
    cov_result *res;
    mission_path path;
    int have_path;
    tl_ctx *tl;
    tl_step step;
    mis_designs ds;
    cov_core core[MIS_N_DESIGNS];
    cov_acc acc;                     /* the cycle's truth steps, for every core */
    int noise_mat[TL_MAX_NOISE];     /* matrix source of each noise column */
    int col_of_src[MAX_SOURCES];     /* column index, or -1 */
    int mat_of_src[MAX_SOURCES];     /* matrix index, or -1 */
    int mat_pr, mat_rr, mat_baro;    /* the measurement noises' matrices */
    size_t n_col, n_mat;
    meas_cfg mcfg;
    int sat_ids[MIS_N_SATS];
    char *err;
    size_t errlen;
} cov_ctx;

static int fail(cov_ctx *x, const char *what, int code)
{
    (void)snprintf(x->err, x->errlen, "%s (code %d)", what, code);
    return MIS_ERR_RUN;
}

/* The budget's sources into columns and matrices. */
static int map_sources(cov_ctx *x, const int drawn_state[TS_COUNT], int n_drawn)
{
    cov_result *res = x->res;
    size_t s;
    int j;
    x->mat_pr = x->mat_rr = x->mat_baro = -1;
    for (s = 0; s < res->n_src; ++s) {
        const budget_source *b = &res->src[s];
        x->col_of_src[s] = x->mat_of_src[s] = -1;
        if (b->kind == SRC_K_INITIAL) {
            for (j = 0; j < n_drawn && drawn_state[j] != b->state; ++j) {
            }
            if (j == n_drawn) {
                return fail(x, "an initial-value source of no drawn state", b->state);
            }
            x->col_of_src[s] = (int)x->n_col++;
        } else {
            x->mat_of_src[s] = (int)x->n_mat++;
            if (b->kind == SRC_K_MEAS) {
                if (strcmp(b->name, "pr noise") == 0) {
                    x->mat_pr = x->mat_of_src[s];
                } else if (strcmp(b->name, "baro noise") == 0) {
                    x->mat_baro = x->mat_of_src[s];
                } else {
                    x->mat_rr = x->mat_of_src[s];
                }
            }
        }
    }
    if (x->mat_pr < 0 || x->mat_rr < 0 || x->mat_baro < 0) {
        return fail(x, "the budget has no pr, rr or baro noise source", 0);
    }
    for (j = 0; j < x->tl->n_noise; ++j) {
        const int st = tl_noise_state(x->tl, j);
        x->noise_mat[j] = -1;
        for (s = 0; s < res->n_src; ++s) {
            if (res->src[s].kind == SRC_K_NOISE && res->src[s].state == st) {
                x->noise_mat[j] = x->mat_of_src[s];
            }
        }
        if (x->noise_mat[j] < 0) {
            return fail(x, "a noise column of no budget source", j);
        }
    }
    return MIS_OK;
}

/* Start the cores: x_0 = m0 + M d, the filters' P_0. */
static int start_cores(cov_ctx *x)
{
    static double M[TS_COUNT][TS_COUNT], Mb[TS_COUNT][TS_COUNT];
    double m0[TS_COUNT], p0[NF_MAX * NF_MAX];
    int drawn_state[TS_COUNT], n_drawn = 0, d, rc;
    size_t s, i;
    if (tl_initial(x->tl, m0, M, &n_drawn, drawn_state) != 0) {
        return fail(x, "tl_initial failed", 0);
    }
    rc = map_sources(x, drawn_state, n_drawn);
    if (rc != MIS_OK) {
        return rc;
    }
    /* M's columns in the budget's order */
    for (s = 0; s < x->res->n_src; ++s) {
        int j;
        if (x->col_of_src[s] < 0) {
            continue;
        }
        for (j = 0; drawn_state[j] != x->res->src[s].state; ++j) {
        }
        for (i = 0; i < TS_COUNT; ++i) {
            Mb[i][x->col_of_src[s]] = M[i][j];
        }
    }
    if (cov_acc_init(&x->acc, NX, x->n_mat) != COV_OK) {
        return fail(x, "out of memory", 0);
    }
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        const size_t n = x->res->d[d].n;
        size_t a, b;
        if (!x->res->d[d].on) {
            continue;
        }
        {
            igi_real p[NF_MAX * NF_MAX];
            igi_status st = igi_filter_get_covariance(&x->ds.d[d].f, p, NF_MAX);
            if (st != IGI_OK) {
                return fail(x, "igi_filter_get_covariance failed", (int)st);
            }
            for (a = 0; a < n; ++a) {
                for (b = 0; b < n; ++b) {
                    p0[a * n + b] = (double)p[a * NF_MAX + b];
                }
            }
        }
        rc = cov_core_init(&x->core[d], NX, n, x->n_col, x->n_mat);
        if (rc == COV_OK) {
            rc = cov_core_start(&x->core[d], m0, &Mb[0][0], TS_COUNT, p0);
        }
        if (rc != COV_OK) {
            return fail(x, "the covariance core cannot start", rc);
        }
    }
    return MIS_OK;
}

/* The least-GDOP satellites at s (constellation_select, as igi-sim). */
static int select_sats(cov_ctx *x, const sim_traj_sample *s)
{
    const sim_scenario *sc = x->cfg->sc;
    double gdop;
    int rc = constellation_select(&x->path.cons, s->t_s, s->lat_rad, s->lon_rad, s->alt_ft,
                                  x->sat_ids, &gdop);
    if (rc == CONST_ERR_FEW) {
        char what[160];
        (void)snprintf(what, sizeof what,
                       "fewer than %d satellites above the %g-deg elevation mask at mission "
                       "t = %g s: choose another epoch (or a lower mask)",
                       MIS_N_SATS, sc->elev_mask_rad / SIM_DEG, s->t_s);
        (void)scenario_format_error(sc, sc->line_gps_epoch, "start.gps_epoch_s", what, x->err,
                                    x->errlen);
        return MIS_ERR_SCENARIO;
    }
    return rc != 0 ? fail(x, "constellation_select failed", rc) : MIS_OK;
}

/* The nominal INS at sample s: the true path. */
static void true_nav(const sim_traj_sample *s, double nav_d[6])
{
    nav_d[0] = s->lat_rad;
    nav_d[1] = s->lon_rad;
    nav_d[2] = s->alt_ft;
    nav_d[3] = s->v_enu_fps[0];
    nav_d[4] = s->v_enu_fps[1];
    nav_d[5] = s->v_enu_fps[2];
}

/* Set up: path, designs (configured as igi-sim's), nominal filters,
 * the truth's linearization, the sources, the cores. */
static int setup(cov_ctx *x)
{
    const sim_scenario *sc = x->cfg->sc;
    cov_result *res = x->res;
    budget_source src[MAX_SOURCES];
    igi_nav_state nav0;
    double max_dt_s, nav_d[6];
    size_t n_src, k_max;
    int d, rc;
    rc = mission_path_make(&x->path, sc, x->err, x->errlen);
    if (rc != MIS_OK) {
        return rc;
    }
    x->have_path = 1;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        x->ds.d[d].on = x->cfg->design_on[d] != 0;
    }
    /* no gate: the nominal's residuals are 0, a gate never fires */
    rc = mis_designs_configure(&x->ds, sc, x->cfg->lin, 0.0, &max_dt_s, x->err, x->errlen);
    if (rc != MIS_OK) {
        return rc;
    }
    {
        mis_flight fl;
        fl.sc = sc;
        fl.traj = x->path.traj;
        fl.traj_man = x->path.traj_man;
        fl.n_samples = x->path.n_samples;
        rc = mis_check_flight(&fl, max_dt_s, x->err, x->errlen);
        if (rc != MIS_OK) {
            return rc;
        }
    }
    true_nav(&x->path.traj[0], nav_d);
    if (!mis_nav_state_of(x->path.traj[0].t_s, nav_d, x->path.traj[0].wander_rad, &nav0)) {
        return fail(x, "start time has no microsecond time tag", 0);
    }
    rc = mis_designs_start(&x->ds, &nav0, x->err, x->errlen);
    if (rc != MIS_OK) {
        return rc;
    }
    x->tl = malloc(sizeof *x->tl);
    if (x->tl == NULL) {
        return fail(x, "out of memory", 0);
    }
    if (tl_init(x->tl, sc, x->path.traj, x->path.n_samples, x->err, x->errlen) != 0) {
        return MIS_ERR_RUN;
    }
    n_src = budget_sources(x->tl, src, MAX_SOURCES);
    if (n_src > MAX_SOURCES) {
        return fail(x, "more budget sources than the engine holds", (int)n_src);
    }
    res->n_src = n_src;
    res->src = malloc(n_src * sizeof *res->src);
    if (res->src == NULL) {
        return fail(x, "out of memory", 0);
    }
    memcpy(res->src, src, n_src * sizeof *res->src);
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        res->d[d].on = x->ds.d[d].on;
        res->d[d].n = x->ds.d[d].on ? x->ds.d[d].n : 0;
        res->d[d].n_groups = x->ds.d[d].on ? camp_groups(mis_design_id(d), NULL, NULL, NULL) : 0;
    }
    k_max = (size_t)(x->path.traj[x->path.n_samples - 1].t_s / sc->meas_interval_s) + 2;
    if (alloc_result(res, k_max, n_src, x->cfg->draw != NULL) != COV_OK) {
        return fail(x, "out of memory", 0);
    }
    meas_default_cfg(&x->mcfg);
    x->mcfg.sigma_pr_ft = sc->sigma_pr_ft;
    x->mcfg.sigma_rr_fps = sc->sigma_prr_fps;
    x->mcfg.noise_on = 0;
    return start_cores(x);
}

/* The error statistics of every design (and of the unaided INS) at the
 * cycle row k: after (1) or before (0) the measurements (the cores in the
 * cycle's coordinates, cov_core_set_T). */
static int record(cov_ctx *x, size_t k, int after)
{
    static double G[NF_MAX * (NX + NF_MAX)];
    static double var_src[MAX_SOURCES * NF_MAX];
    /* zeroed here: the analyzers cannot see that the loops below fill n entries */
    double mean[NF_MAX] = {0}, var_tot[NF_MAX] = {0}, ce[NF_MAX * NF_MAX] = {0};
    double P[NF_MAX * NF_MAX] = {0};
    cov_result *res = x->res;
    const size_t S = res->n_src;
    int d, first = 1, rc;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        cov_design_out *o = &res->d[d];
        const size_t n = o->n, nn = NX + n;
        igi_real p[NF_MAX * NF_MAX];
        size_t i, src, g;
        igi_status st;
        if (!o->on) {
            continue;
        }
        memset(G, 0, sizeof G);
        for (i = 0; i < n; ++i) {   /* e = y (the core's T is the cycle's) */
            G[i * nn + NX + i] = 1.0;
        }
        rc = cov_core_stats(&x->core[d], G, nn, n, mean, after ? var_src : NULL, var_tot, ce);
        if (rc != COV_OK) {
            return fail(x, "cov_core_stats failed", rc);
        }
        st = igi_filter_get_covariance(&x->ds.d[d].f, p, NF_MAX);
        if (st != IGI_OK) {
            return fail(x, "igi_filter_get_covariance failed", (int)st);
        }
        for (i = 0; i < n * n; ++i) {
            P[i] = (double)p[(i / n) * NF_MAX + i % n];
        }
        for (i = 0; i < n; ++i) {
            (after ? o->mean_err : o->mean_err_before)[k * n + i] = mean[i];
            (after ? o->var_total : o->var_total_before)[k * n + i] = var_tot[i];
            (after ? o->filter_var : o->filter_var_before)[k * n + i] = P[i * n + i];
        }
        if (after && o->real_err != NULL) {
            /* the realization's error: the mean plus d_s times each column */
            for (i = 0; i < n; ++i) {
                double acc = mean[i];
                for (src = 0; src < S; ++src) {
                    if (x->col_of_src[src] >= 0) {
                        const double *v = cov_core_column(&x->core[d],
                                                          (size_t)x->col_of_src[src]);
                        acc += x->cfg->draw[src] * v[NX + i];
                    }
                }
                o->real_err[k * n + i] = acc;
            }
        }
        if (after) {
            /* var_src [K][S][n]: the core's order is columns then matrices */
            for (src = 0; src < S; ++src) {
                const size_t cs = x->col_of_src[src] >= 0
                                      ? (size_t)x->col_of_src[src]
                                      : x->n_col + (size_t)x->mat_of_src[src];
                for (i = 0; i < n; ++i) {
                    o->var_src[(k * S + src) * n + i] = var_src[cs * n + i];
                }
            }
        }
        for (g = 0; g < o->n_groups; ++g) {
            size_t idx[CAMP_MAX_GROUP_DIM], ng = group_states(d, g, idx);
            double v = 0.0;
            rc = nees_group(P, n, ce, n, mean, idx, ng, &v);
            if (rc != COV_OK) {
                return fail(x, "a filter group's covariance is not positive definite", (int)g);
            }
            (after ? o->nees_pred : o->nees_pred_before)[k * o->n_groups + g] = v;
        }
        if (after && first) {
            /* the unaided INS: truth dlon, dlat, dh, dve, dvn, dvz */
            memset(G, 0, sizeof G);
            for (i = 0; i < COV_N_NONE; ++i) {
                G[i * nn + i] = 1.0;
            }
            rc = cov_core_stats(&x->core[d], G, nn, COV_N_NONE, mean, var_src, var_tot, NULL);
            if (rc != COV_OK) {
                return fail(x, "cov_core_stats failed", rc);
            }
            for (i = 0; i < COV_N_NONE; ++i) {
                res->none_mean[k * COV_N_NONE + i] = mean[i];
                res->none_var_total[k * COV_N_NONE + i] = var_tot[i];
            }
            for (src = 0; src < S; ++src) {
                const size_t cs = x->col_of_src[src] >= 0
                                      ? (size_t)x->col_of_src[src]
                                      : x->n_col + (size_t)x->mat_of_src[src];
                for (i = 0; i < COV_N_NONE; ++i) {
                    res->none_var_src[(k * S + src) * COV_N_NONE + i] =
                        var_src[cs * COV_N_NONE + i];
                }
            }
            first = 0;
        }
    }
    return MIS_OK;
}

/* The time update of every design: Phi_f before it, Q_f after. */
static int time_update(cov_ctx *x, const sim_traj_sample *s)
{
    static igi_real phi[NF_MAX * NF_MAX];
    static double T[IGI_FILTER_MAX_STATES][TS_COUNT];
    static double phi_st[MIS_N_DESIGNS][NF_MAX * NF_MAX];
    double phid[NF_MAX * NF_MAX], qd[NF_MAX];
    const double t_s = s->t_s;
    int d, rc;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (x->ds.d[d].on) {
            /* the coordinates of this cycle: y = x_hat - T(s) x = e */
            if (ml_filter_truth_matrix(d, s, T) != 0) {
                return fail(x, "ml_filter_truth_matrix failed", d);
            }
            rc = cov_core_set_T(&x->core[d], &T[0][0], TS_COUNT);
            if (rc != COV_OK) {
                return fail(x, "cov_core_set_T failed", rc);
            }
        }
    }
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (x->ds.d[d].on) {
            size_t i, n = x->ds.d[d].n;
            igi_status st = igi_filter_get_transition(&x->ds.d[d].f, phi, NF_MAX);
            if (st != IGI_OK) {
                return fail(x, "igi_filter_get_transition failed", (int)st);
            }
            for (i = 0; i < n * n; ++i) {
                phid[i] = (double)phi[(i / n) * NF_MAX + i % n];
            }
            /* the core's time update needs Q_f, known after the update */
            memcpy(phi_st[d], phid, n * n * sizeof(double));
        }
    }
    rc = mis_designs_time_update(&x->ds, t_s, x->err, x->errlen);
    if (rc != MIS_OK) {
        return rc;
    }
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (x->ds.d[d].on) {
            igi_real q[NF_MAX];
            size_t i, n = x->ds.d[d].n;
            igi_status st = igi_filter_get_process_noise(&x->ds.d[d].f, q);
            if (st != IGI_OK) {
                return fail(x, "igi_filter_get_process_noise failed", (int)st);
            }
            for (i = 0; i < n; ++i) {
                qd[i] = (double)q[i];
            }
            rc = cov_core_time_update(&x->core[d], phi_st[d], n, qd);
            if (rc != COV_OK) {
                return fail(x, "cov_core_time_update failed", rc);
            }
        }
    }
    return MIS_OK;
}

/* A scalar measurement's row and gain in double from the filter's h and
 * P^- (n states, P^- with leading dimension NF_MAX) and its variance rf:
 * hd = h, kd = K = P^- h^T / (h P^- h^T + R). */
static void scalar_gain(const igi_real *h, const igi_real *p, size_t n, double rf,
                        double hd[NF_MAX], double kd[NF_MAX])
{
    double sv = rf;
    size_t i, l;
    for (i = 0; i < n; ++i) {
        double acc = 0.0;
        hd[i] = (double)h[i];
        for (l = 0; l < n; ++l) {
            acc += (double)p[i * NF_MAX + l] * (double)h[l];
        }
        kd[i] = acc;   /* P h */
    }
    for (i = 0; i < n; ++i) {
        sv += hd[i] * kd[i];
    }
    for (i = 0; i < n; ++i) {
        kd[i] /= sv;   /* K = P^- h^T / (h P^- h^T + R) */
    }
}

/* The cycle's measurements: for each, every design's h, P^- and gain into
 * its core, then the nominal filters' update (z = their prediction, 0). */
static int measurements(cov_ctx *x, const sim_traj_sample *s)
{
    sim_meas meas[MEAS_PER_EPOCH];
    double zero[TS_COUNT], hpr[TS_COUNT], hrr[TS_COUNT];
    size_t n_meas = 0, j;
    sim_rng rng;
    int rc, d;
    memset(zero, 0, sizeof zero);
    rng_seed(&rng, 1u);
    rc = meas_generate(&x->path.cons, &x->mcfg, s, zero, x->sat_ids, MIS_N_SATS, 0, &rng, meas,
                       MEAS_PER_EPOCH, &n_meas);
    if (rc != MEAS_OK) {
        return fail(x, "meas_generate failed", rc);
    }
    for (j = 0; j < n_meas; ++j) {
        const sim_meas *mz = &meas[j];
        const int is_pr = mz->type == MEAS_PR;
        const double r_truth = is_pr ? x->cfg->sc->sigma_pr_ft * x->cfg->sc->sigma_pr_ft
                                     : x->cfg->sc->sigma_prr_fps * x->cfg->sc->sigma_prr_fps;
        sim_meas z0 = *mz;
        if (is_pr && ml_rows(&x->path.cons, s, mz->sat_id, hpr, hrr) != 0) {
            return fail(x, "ml_rows failed", mz->sat_id);
        }
        for (d = 0; d < MIS_N_DESIGNS; ++d) {
            const mis_design_run *r = &x->ds.d[d];
            igi_real sat[3], satv[3], h[NF_MAX], zhat, p[NF_MAX * NF_MAX];
            double hd[NF_MAX], kd[NF_MAX], rf;
            size_t i, n = r->n;
            igi_status st;
            if (!r->on) {
                continue;
            }
            for (i = 0; i < 3; ++i) {
                sat[i] = (igi_real)mz->sat_pos_ft[i];
                satv[i] = (igi_real)mz->sat_vel_fps[i];
            }
            st = is_pr ? igi_filter_predict_pr(&r->f, sat, h, &zhat)
                       : igi_filter_predict_prr(&r->f, sat, satv, h, &zhat);
            if (st == IGI_OK) {
                st = igi_filter_get_covariance(&r->f, p, NF_MAX);
            }
            if (st != IGI_OK) {
                return fail(x, "the nominal filter's prediction or covariance failed", (int)st);
            }
            x->res->max_abs_estimate = fmax(x->res->max_abs_estimate, fabs((double)zhat));
            rf = is_pr ? (double)r->cfg.sigma_pr_ft * (double)r->cfg.sigma_pr_ft
                       : (double)r->cfg.sigma_prr_fps * (double)r->cfg.sigma_prr_fps;
            scalar_gain(h, p, n, rf, hd, kd);
            rc = cov_core_measure(&x->core[d], is_pr ? hpr : hrr, hd, kd, rf, r_truth,
                                  is_pr ? x->mat_pr : x->mat_rr);
            if (rc != COV_OK) {
                return fail(x, "cov_core_measure failed", rc);
            }
        }
        z0.value = 0.0;   /* the nominal: every filter's prediction is 0 */
        rc = mis_designs_measurement(&x->ds, &z0, s->t_s, x->err, x->errlen);
        if (rc != MIS_OK) {
            return rc;
        }
    }
    return MIS_OK;
}

/* The cycle's baro altitude measurement (after the GPS ones, in jamming
 * too) of every design that takes it: the truth row of z = dhb_true - dh +
 * n (ml_baro_row), the filter's gradient (igi_filter_predict_baro: the row
 * h = [-1 at dh, the design's dhb coefficients]), P^- and the gain into the
 * core, then the nominal filter's update with z its prediction (0). */
static int baro_measurement(cov_ctx *x, const sim_traj_sample *s)
{
    const double sb = x->cfg->sc->sigma_baro_ft;
    double ht[TS_COUNT];
    int d, rc;
    if (ml_baro_row(s, ht) != ML_OK) {
        return fail(x, "ml_baro_row failed", 0);
    }
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        mis_design_run *r = &x->ds.d[d];
        igi_real h[NF_MAX], zhat, p[NF_MAX * NF_MAX];
        double hd[NF_MAX], kd[NF_MAX], rf;
        igi_meas_result out;
        size_t n = r->n;
        igi_status st;
        if (!r->on || !mis_design_takes_baro(d)) {
            continue;
        }
        st = igi_filter_predict_baro(&r->f, h, &zhat);
        if (st == IGI_OK) {
            st = igi_filter_get_covariance(&r->f, p, NF_MAX);
        }
        if (st != IGI_OK) {
            return fail(x, "the nominal filter's baro prediction or covariance failed", (int)st);
        }
        x->res->max_abs_estimate = fmax(x->res->max_abs_estimate, fabs((double)zhat));
        rf = (double)r->cfg.sigma_baro_ft * (double)r->cfg.sigma_baro_ft;
        scalar_gain(h, p, n, rf, hd, kd);
        rc = cov_core_measure(&x->core[d], ht, hd, kd, rf, sb * sb, x->mat_baro);
        if (rc != COV_OK) {
            return fail(x, "cov_core_measure failed", rc);
        }
        /* the nominal: z equal to the prediction (0) at the filter's time */
        st = igi_filter_baro_altitude(&r->f, r->f.nav.t_us, zhat, &out);
        if (st != IGI_OK) {
            return fail(x, "the nominal filter refused the baro measurement", (int)st);
        }
    }
    return MIS_OK;
}

static int fly(cov_ctx *x)
{
    const sim_scenario *sc = x->cfg->sc;
    const sim_traj_sample *traj = x->path.traj;
    const size_t n = x->path.n_samples;
    double next_cycle_t = sc->meas_interval_s, next_select_t;
    double jam_s[SIM_MAX_JAM], jam_e[SIM_MAX_JAM];
    double duration = traj[n - 1].t_s, next_progress = 0.1 * duration;
    size_t k, i;
    int rc, d;
    for (i = 0; i < sc->n_jam; ++i) {
        jam_s[i] = sc->jam[i].start_s;
        jam_e[i] = sc->jam[i].end_s;
    }
    rc = select_sats(x, &traj[0]);
    if (rc != MIS_OK) {
        return rc;
    }
    next_select_t = sc->reselect_interval_s;
    for (k = 1; k < n; ++k) {
        const sim_traj_sample *prev = &traj[k - 1], *s = &traj[k];
        double nav_d[6];
        igi_ins_sample in;
        int jammed, cycle_due;
        if (tl_step_at(x->tl, k - 1, &x->step) != 0) {
            return fail(x, "tl_step_at failed", (int)k);
        }
        rc = cov_acc_step(&x->acc, &x->step.phi[0][0], TS_COUNT, &x->step.gamma[0][0],
                          TL_MAX_NOISE, (size_t)x->step.n_noise, x->noise_mat, x->step.u);
        if (rc != COV_OK) {
            return fail(x, "cov_acc_step failed", rc);
        }
        true_nav(s, nav_d);
        if (!mis_ins_sample_of(prev, s, nav_d, &in)) {
            return fail(x, "sample time has no microsecond time tag", (int)k);
        }
        rc = mis_designs_ins(&x->ds, &in, nav_d, s->t_s, x->err, x->errlen);
        if (rc != MIS_OK) {
            return rc;
        }
        jammed = meas_is_jammed(s->t_s, jam_s, jam_e, sc->n_jam);
        cycle_due = s->t_s + MIS_TIME_TOL_S >= next_cycle_t;
        if (cycle_due && s->t_s + MIS_TIME_TOL_S >= next_select_t) {
            rc = select_sats(x, s);
            if (rc != MIS_OK) {
                return rc;
            }
            next_select_t += sc->reselect_interval_s;
        }
        if (cycle_due) {
            const size_t row = x->res->k;
            double fe, fn;
            if (row >= x->res->k_max) {
                return fail(x, "more cycles than rows", (int)row);
            }
            for (d = 0; d < MIS_N_DESIGNS; ++d) {   /* the cycle's truth steps */
                if (x->ds.d[d].on && cov_core_apply(&x->core[d], &x->acc) != COV_OK) {
                    return fail(x, "cov_core_apply failed", d);
                }
            }
            cov_acc_reset(&x->acc);
            rc = time_update(x, s);
            if (rc == MIS_OK) {
                rc = record(x, row, 0);
            }
            if (rc == MIS_OK && !jammed) {
                rc = measurements(x, s);
            }
            if (rc == MIS_OK) {
                rc = baro_measurement(x, s);
            }
            if (rc == MIS_OK) {
                rc = record(x, row, 1);
            }
            if (rc != MIS_OK) {
                return rc;
            }
            mis_pos_ft_factors(s, &fe, &fn);
            x->res->t_s[row] = s->t_s;
            x->res->jammed[row] = jammed ? 1.0 : 0.0;
            x->res->fe[row] = fe;
            x->res->fn[row] = fn;
            x->res->k++;
            next_cycle_t += sc->meas_interval_s;
        }
        if (!x->cfg->quiet && s->t_s + MIS_TIME_TOL_S >= next_progress) {
            (void)fprintf(stderr, "igi-covariance: t = %6.0f s of %.0f s (%3.0f%%)\n", s->t_s,
                          duration, 100.0 * s->t_s / duration);
            next_progress += 0.1 * duration;
        }
    }
    /* the nominal estimates stayed 0 */
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (x->ds.d[d].on) {
            for (i = 0; i < x->ds.d[d].n; ++i) {
                x->res->max_abs_estimate =
                    fmax(x->res->max_abs_estimate, fabs((double)x->ds.d[d].f.x[i]));
            }
        }
    }
    return MIS_OK;
}

int cov_run(const cov_run_cfg *cfg, cov_result *res, char *err, size_t errlen)
{
    static char dummy_err[8];
    cov_ctx *x;
    int rc, d, any = 0;
    if (err == NULL || errlen == 0) {
        err = dummy_err;
        errlen = sizeof dummy_err;
    }
    err[0] = '\0';
    if (res != NULL) {
        memset(res, 0, sizeof *res);
    }
    if (cfg == NULL || cfg->sc == NULL || res == NULL) {
        (void)snprintf(err, errlen, "cov_run: NULL argument");
        return MIS_ERR_RUN;
    }
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        any |= cfg->design_on[d] != 0;
    }
    if (!any) {
        (void)snprintf(err, errlen, "cov_run: no design");
        return MIS_ERR_RUN;
    }
    x = calloc(1, sizeof *x);
    if (x == NULL) {
        (void)snprintf(err, errlen, "out of memory");
        return MIS_ERR_RUN;
    }
    x->cfg = cfg;
    x->res = res;
    x->err = err;
    x->errlen = errlen;
    rc = setup(x);
    if (rc == MIS_OK) {
        rc = fly(x);
    }
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        cov_core_free(&x->core[d]);
    }
    cov_acc_free(&x->acc);
    if (x->tl != NULL) {
        tl_free(x->tl);
        free(x->tl);
    }
    if (x->have_path) {
        mission_path_free(&x->path);
    }
    free(x);
    return rc;
}
