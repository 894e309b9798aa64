/*
 * campaign_stats.c -- the sums of a campaign block (campaign_stats.h).
 */
#include "campaign_stats.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "igi/filter.h"

#define CAMP_NAN ((double)NAN)

/* The groups every design has (the block header's "groups", docs/campaign.md),
 * then the altimeter (per design) and D's accelerometer group. */
static const char *const group_name[CAMP_MAX_GROUPS] = {"position", "velocity", "attitude",
                                                        "clock", "altimeter",
                                                        "accelerometer"};
static const size_t group_first[CAMP_MAX_GROUPS] = {IGI_ST_DLON, IGI_ST_DVE, IGI_ST_EPS_E,
                                                    IGI_ST_TU, IGI_ST_ALT0, IGI_ST_D_ABX};

/* Truth states of the unaided INS's columns. */
static const int none_state[CAMP_N_NONE] = {TS_DLON, TS_DLAT, TS_DH, TS_DVE, TS_DVN, TS_DVZ};

/* Each design's run figures, after its letter and a dot. */
static const char *const design_field[CAMP_N_DESIGN_FIELDS] = {
    "jam_peak_abs_dh_ft",  "jam_min_dh_ft",      "jam_max_dh_ft",       "jam_peak_abs_dvz_fps",
    "held_est",            "held_true",          "prejam_rms_east_ft",  "prejam_rms_north_ft",
    "prejam_rms_dh_ft",    "prejam_mean_north_ft", "rejected"};

static const char *const tail_field[CAMP_N_TAIL_FIELDS] = {
    "none.jam_peak_abs_dh_ft", "none.jam_peak_abs_dvz_fps", "onset.alt_ft", "onset.e_po_ft",
    "onset.e_hsf"};

size_t camp_groups(igi_design id, const char *name[CAMP_MAX_GROUPS],
                   size_t first[CAMP_MAX_GROUPS], size_t dim[CAMP_MAX_GROUPS])
{
    /* position, velocity, attitude, clock; the altimeter (A: e_po, e_hsf;
     * B, C: one state; D: e_po, e_hsf, c_sp); D's ab_x, ab_y */
    size_t d[CAMP_MAX_GROUPS] = {3, 3, 3, 2, 1, 2};
    size_t n = CAMP_MAX_GROUPS - 1, g;
    switch (id) {
    case IGI_DESIGN_A:
        d[4] = 2;
        break;
    case IGI_DESIGN_B:
    case IGI_DESIGN_C:
        break;
    case IGI_DESIGN_D:
        d[4] = 3;
        n = CAMP_MAX_GROUPS;
        break;
    default:
        return 0;
    }
    for (g = 0; g < n; ++g) {
        if (name != NULL) {
            name[g] = group_name[g];
        }
        if (first != NULL) {
            first[g] = group_first[g];
        }
        if (dim != NULL) {
            dim[g] = d[g];
        }
    }
    return n;
}

static void make_layout(camp_layout *l, const int design_on[MIS_N_DESIGNS], size_t k_max)
{
    size_t at = 0;
    int d;
    memset(l, 0, sizeof *l);
    l->k_max = k_max;
    l->t = at;
    at += k_max;
    l->jammed = at;
    at += k_max;
    l->fe = at;
    at += k_max;
    l->fn = at;
    at += k_max;
    l->sums = at;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        camp_design_layout *dl = &l->d[d];
        size_t n = 0;
        if (!design_on[d] || igi_filter_design_states(mis_design_id(d), &n) != IGI_OK) {
            continue;
        }
        dl->n = n;
        dl->n_groups = camp_groups(mis_design_id(d), NULL, NULL, NULL);
        dl->err = at;
        at += k_max * n;
        dl->err2 = at;
        at += k_max * n;
        dl->var = at;
        at += k_max * n;
        dl->nees1 = at;
        at += k_max * n;
        dl->nees_group = at;
        at += k_max * dl->n_groups;
        dl->nis_pr = at;
        at += k_max;
        dl->n_pr = at;
        at += k_max;
        dl->nis_prr = at;
        at += k_max;
        dl->n_prr = at;
        at += k_max;
        dl->nis_baro = at;
        at += k_max;
        dl->n_baro = at;
        at += k_max;
    }
    l->none_err = at;
    at += k_max * CAMP_N_NONE;
    l->none_err2 = at;
    at += k_max * CAMP_N_NONE;
    l->total = at;
}

static void make_fields(camp_block *b)
{
    size_t f = 0, j;
    int d;
    b->field[f++] = "seed";
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        for (j = 0; b->design_on[d] && j < CAMP_N_DESIGN_FIELDS; ++j) {
            (void)snprintf(b->field_buf[d][j], sizeof b->field_buf[d][j], "%s.%s",
                           mis_design_letter(d), design_field[j]);
            b->field[f++] = b->field_buf[d][j];
        }
    }
    for (j = 0; j < CAMP_N_TAIL_FIELDS; ++j) {
        b->field[f++] = tail_field[j];
    }
    b->n_fields = f;
}

int camp_block_init(camp_block *b, const int design_on[MIS_N_DESIGNS], size_t k_max,
                    size_t n_runs)
{
    int d, any = 0;
    if (b == NULL || design_on == NULL) {
        return CAMP_ERR_ARG;
    }
    memset(b, 0, sizeof *b);
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        b->design_on[d] = design_on[d] != 0;
        any |= b->design_on[d];
    }
    if (!any || n_runs == 0) {
        return CAMP_ERR_ARG;
    }
    make_layout(&b->lay, b->design_on, k_max);
    make_fields(b);
    b->n_runs_max = n_runs;
    b->sum = calloc(b->lay.total + 1, sizeof *b->sum);
    b->run = calloc(b->lay.total + 1, sizeof *b->run);
    b->runs = calloc(n_runs, sizeof *b->runs);
    b->rows = calloc(n_runs * b->n_fields, sizeof *b->rows);
    if (b->sum == NULL || b->run == NULL || b->runs == NULL || b->rows == NULL) {
        camp_block_free(b);
        return CAMP_ERR_NOMEM;
    }
    b->j0 = b->j1 = CAMP_NAN;
    {
        /* a consumer bound before its first run's begin has statistics to call */
        sim_stats_windows none;
        memset(&none, 0, sizeof none);
        mis_stats_consumer(&b->stats, &none, &b->stats_c);
    }
    return MIS_OK;
}

void camp_block_free(camp_block *b)
{
    size_t i;
    if (b == NULL) {
        return;
    }
    for (i = 0; b->runs != NULL && i < b->n_runs; ++i) {
        free(b->runs[i].error);
    }
    free(b->sum);
    free(b->run);
    free(b->runs);
    free(b->rows);
    b->sum = b->run = b->rows = NULL;
    b->runs = NULL;
    b->n_runs = b->n_ok = 0;
}

size_t camp_cycles_max(const mission_path *p, double meas_interval_s)
{
    double duration;
    if (p == NULL || p->traj == NULL || p->n_samples == 0 || !(meas_interval_s > 0.0)) {
        return 0;
    }
    duration = p->traj[p->n_samples - 1].t_s - p->traj[0].t_s;
    if (!(duration >= 0.0) || duration / meas_interval_s > 1.0e9) {
        return 0;
    }
    /* one cycle per interval, each on a sample at or past its time: at
     * most floor(duration / interval) of them, two more for rounding */
    return (size_t)(duration / meas_interval_s) + 2u;
}

const char *camp_block_field_name(const camp_block *b, size_t f)
{
    return (b != NULL && f < b->n_fields) ? b->field[f] : NULL;
}

/* --------------------------------------------------------------------- */
/* Group NEES                                                             */

/* e^T P^-1 e of the dim x dim block of p (leading dimension ld) at the
 * states first.., by Cholesky of the block scaled to unit diagonal (the
 * groups mix radians and feet).  Returns 0, or -1 when the block is not
 * positive definite. */
static int block_nees(const double *p, size_t ld, const double *e, size_t first, size_t dim,
                      double *nees)
{
    double l[CAMP_MAX_GROUP_DIM][CAMP_MAX_GROUP_DIM];
    double z[CAMP_MAX_GROUP_DIM], s[CAMP_MAX_GROUP_DIM];
    size_t i, j, k;
    for (i = 0; i < dim; ++i) {
        double pii = p[(first + i) * ld + first + i];
        if (!(pii > 0.0) || !isfinite(pii)) {
            return -1;
        }
        s[i] = sqrt(pii);
    }
    for (i = 0; i < dim; ++i) {
        for (j = 0; j <= i; ++j) {
            double v = p[(first + i) * ld + first + j] / (s[i] * s[j]);
            for (k = 0; k < j; ++k) {
                v -= l[i][k] * l[j][k];
            }
            if (i == j) {
                if (!(v > 0.0) || !isfinite(v)) {
                    return -1;
                }
                l[i][i] = sqrt(v);
            } else {
                l[i][j] = v / l[j][j];
            }
        }
    }
    /* L z = e / s: nees = |z|^2 */
    *nees = 0.0;
    for (i = 0; i < dim; ++i) {
        double v = e[first + i] / s[i];
        for (k = 0; k < i; ++k) {
            v -= l[i][k] * z[k];
        }
        z[i] = v / l[i][i];
        *nees += z[i] * z[i];
    }
    return 0;
}

static int design_cycle(camp_block *b, int d, const mis_cycle_rec *r, size_t c, char *err,
                        size_t errlen)
{
    const char *gname[CAMP_MAX_GROUPS];
    size_t gfirst[CAMP_MAX_GROUPS], gdim[CAMP_MAX_GROUPS], ng;
    const camp_design_layout *dl = &b->lay.d[d];
    const mis_design_rec *dr = &r->d[d];
    const igi_filter_estimate *e = dr->est;
    igi_real pr[IGI_FILTER_MAX_STATES * IGI_FILTER_MAX_STATES];
    /* zeroed here: the group blocks read below lie inside the n x n filled
     * (n >= 16 for every design), visibly to the analyzers */
    double p[IGI_FILTER_MAX_STATES * IGI_FILTER_MAX_STATES] = {0.0};
    double ev[IGI_FILTER_MAX_STATES] = {0.0};
    const size_t n = dl->n;
    double *run = b->run;
    size_t i, j, g;
    igi_status st;
    ng = camp_groups(mis_design_id(d), gname, gfirst, gdim);
    if (dr->n != n || dr->filter == NULL || ng != dl->n_groups) {
        (void)snprintf(err, errlen, "filter %s: cycle record without its filter at t = %g s",
                       mis_design_letter(d), r->s->t_s);
        return MIS_ERR_RUN;
    }
    st = igi_filter_get_covariance(dr->filter, pr, n);
    if (st != IGI_OK) {
        (void)snprintf(err, errlen, "filter %s: igi_filter_get_covariance at t = %g s: %s",
                       mis_design_letter(d), r->s->t_s, igi_status_name(st));
        return MIS_ERR_RUN;
    }
    for (i = 0; i < n * n; ++i) {
        p[i] = (double)pr[i];
    }
    for (i = 0; i < n; ++i) {
        double x = (double)e->x[i] - dr->tv[i];
        double var = (double)e->sigma[i] * (double)e->sigma[i];
        ev[i] = x;
        run[dl->err + c * n + i] = x;
        run[dl->err2 + c * n + i] = x * x;
        run[dl->var + c * n + i] = var;
        run[dl->nees1 + c * n + i] = x * x / var;
    }
    for (g = 0; g < ng; ++g) {
        double v = 0.0;
        if (block_nees(p, n, ev, gfirst[g], gdim[g], &v) != 0) {
            (void)snprintf(err, errlen, "filter %s: the %s block of the covariance is not "
                           "positive definite at t = %g s", mis_design_letter(d), gname[g],
                           r->s->t_s);
            return MIS_ERR_RUN;
        }
        run[dl->nees_group + c * ng + g] = v;
    }
    for (j = 0; j < dr->n_mres; ++j) {
        const mis_meas_res *q = &dr->mres[j];
        double nis;
        if (!q->res.accepted) {
            continue;
        }
        nis = (double)q->res.residual * (double)q->res.residual / (double)q->res.innov_var;
        if (q->type == MEAS_PR) {
            run[dl->nis_pr + c] += nis;
            run[dl->n_pr + c] += 1.0;
        } else {
            run[dl->nis_prr + c] += nis;
            run[dl->n_prr + c] += 1.0;
        }
    }
    if (dr->baro != NULL && dr->baro->accepted) {
        const igi_meas_result *q = dr->baro;
        run[dl->nis_baro + c] += (double)q->residual * (double)q->residual / (double)q->innov_var;
        run[dl->n_baro + c] += 1.0;
    }
    return MIS_OK;
}

/* --------------------------------------------------------------------- */
/* The consumer                                                           */

static int camp_begin(void *ctx, const mis_run_info *info, char *err, size_t errlen)
{
    camp_block *b = ctx;
    int d;
    memset(b->run, 0, b->lay.total * sizeof *b->run);
    b->run_k = 0;
    b->run_have_onset = 0;
    b->onset[0] = b->onset[1] = b->onset[2] = CAMP_NAN;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (b->design_on[d] != info->design_on[d]) {
            (void)snprintf(err, errlen, "campaign block: the run's designs are not the block's");
            return MIS_ERR_RUN;
        }
    }
    b->j0 = info->jam_start_s;
    b->j1 = info->jam_end_s;
    mis_stats_consumer(&b->stats, &info->sc->stats, &b->stats_c);
    return b->stats_c.begin(b->stats_c.ctx, info, err, errlen);
}

static int camp_sample(void *ctx, const mis_sample_rec *r, char *err, size_t errlen)
{
    camp_block *b = ctx;
    return b->stats_c.sample(b->stats_c.ctx, r, err, errlen);
}

static int camp_cycle(void *ctx, const mis_cycle_rec *r, char *err, size_t errlen)
{
    camp_block *b = ctx;
    double *run = b->run;
    double t = r->s->t_s, fe, fn;
    size_t c = b->run_k, i;
    int d, rc = b->stats_c.cycle(b->stats_c.ctx, r, err, errlen);
    if (rc != MIS_OK) {
        return rc;
    }
    if (!b->run_have_onset && b->j0 == b->j0 && t + MIS_TIME_TOL_S >= b->j0 &&
        t <= b->j1 + MIS_TIME_TOL_S) {
        /* the truth at the first jamming cycle */
        b->run_have_onset = 1;
        b->onset[0] = r->s->alt_ft;
        b->onset[1] = r->x[TS_EPO];
        b->onset[2] = r->x[TS_EHSF];
    }
    if (!r->after) {
        return MIS_OK;
    }
    if (c >= b->lay.k_max) {
        (void)snprintf(err, errlen, "campaign block: more than %lu filter cycles at t = %g s",
                       (unsigned long)b->lay.k_max, t);
        return MIS_ERR_RUN;
    }
    mis_pos_ft_factors(r->s, &fe, &fn);
    run[b->lay.t + c] = t;
    run[b->lay.jammed + c] = r->jammed ? 1.0 : 0.0;
    run[b->lay.fe + c] = fe;
    run[b->lay.fn + c] = fn;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (b->design_on[d] && (rc = design_cycle(b, d, r, c, err, errlen)) != MIS_OK) {
            return rc;
        }
    }
    for (i = 0; i < CAMP_N_NONE; ++i) {
        double x = r->x[none_state[i]];
        run[b->lay.none_err + c * CAMP_N_NONE + i] = x;
        run[b->lay.none_err2 + c * CAMP_N_NONE + i] = x * x;
    }
    b->run_k = c + 1;
    return MIS_OK;
}

void camp_block_consumer(camp_block *b, mis_consumer *c)
{
    *c = (mis_consumer){.ctx = b, .begin = camp_begin, .sample = camp_sample,
                        .cycle = camp_cycle};
}

/* --------------------------------------------------------------------- */
/* Closing a run                                                          */

static double if_n(size_t n, double v)
{
    return n > 0 ? v : CAMP_NAN;
}

/* The current run's row (summary.json's definitions, summary_json.c). */
static void fill_row(const camp_block *b, uint64_t seed, double *row)
{
    const mis_stats *ms = &b->stats;
    size_t f = 0;
    int d;
    row[f++] = (double)seed;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        const mis_design_stats *st = &ms->d[d];
        size_t n = st->pre_n;
        if (!b->design_on[d]) {
            continue;
        }
        row[f++] = if_n(st->jam_n, st->jam_peak_abs_dh);
        row[f++] = if_n(st->jam_n, st->jam_min_dh);
        row[f++] = if_n(st->jam_n, st->jam_max_dh);
        row[f++] = if_n(st->jam_n, st->jam_peak_abs_dvz);
        /* the held altimeter state: A's and D's e_hsf, B's e_bh, C's e_seff */
        if (!st->have_held) {
            row[f++] = CAMP_NAN;
        } else if (mis_design_id(d) == IGI_DESIGN_A || mis_design_id(d) == IGI_DESIGN_D) {
            row[f++] = st->held_alt1;
        } else {
            row[f++] = st->held_alt0;
        }
        row[f++] = st->have_held ? st->end_jam_true_held : CAMP_NAN;
        row[f++] = sqrt(mis_safe_div(st->pre_sum_e2, n));
        row[f++] = sqrt(mis_safe_div(st->pre_sum_n2, n));
        row[f++] = sqrt(mis_safe_div(st->pre_sum_h2, n));
        row[f++] = mis_safe_div(st->pre_sum_n, n);
        row[f++] = (double)st->n_rejected;
    }
    row[f++] = if_n(ms->none_jam_n, ms->none_jam_peak_abs_dh);
    row[f++] = if_n(ms->none_jam_n, ms->none_jam_peak_abs_dvz);
    row[f++] = b->onset[0];
    row[f++] = b->onset[1];
    row[f] = b->onset[2];
}

int camp_block_end_run(camp_block *b, uint64_t seed, int ok, const char *msg)
{
    camp_run_status *rs;
    double *row;
    size_t i;
    char what[160];
    if (b == NULL || b->runs == NULL || b->n_runs >= b->n_runs_max) {
        return CAMP_ERR_ARG;
    }
    rs = &b->runs[b->n_runs];
    row = &b->rows[b->n_runs * b->n_fields];
    rs->seed = seed;
    if (ok && b->n_ok > 0 && b->run_k != b->k) {
        (void)snprintf(what, sizeof what, "the run flew %lu filter cycles, the block's first "
                       "ok run %lu", (unsigned long)b->run_k, (unsigned long)b->k);
        ok = 0;
        msg = what;
    }
    if (!ok) {
        const char *m = (msg != NULL && msg[0] != '\0') ? msg : "failed";
        rs->error = malloc(strlen(m) + 1);
        if (rs->error == NULL) {
            return CAMP_ERR_NOMEM;
        }
        memcpy(rs->error, m, strlen(m) + 1);
        rs->ok = 0;
        for (i = 0; i < b->n_fields; ++i) {
            row[i] = CAMP_NAN;
        }
        b->n_runs++;
        return MIS_OK;
    }
    if (b->n_ok == 0) {
        /* the seed-independent cycle arrays, from the first ok run */
        b->k = b->run_k;
        memcpy(b->sum, b->run, b->lay.sums * sizeof *b->sum);
    }
    for (i = b->lay.sums; i < b->lay.total; ++i) {
        b->sum[i] += b->run[i];
    }
    rs->ok = 1;
    rs->error = NULL;
    fill_row(b, seed, row);
    b->n_ok++;
    b->n_runs++;
    return MIS_OK;
}
