/*
 * mission_stats.c -- the figures of summary.json, gathered from the
 * mission's records (mission_stats.h).
 */
#include "mission_stats.h"

#include <math.h>
#include <string.h>

/* End of the "early" velocity window: the report's "velocity errors about
 * 0.2 ft/s before 300 s" (Section 4.2), a figure of the report's own
 * mission rather than a window of the scenario. */
#define MIS_EARLY_END_S 300.0

static double sqr(double x)
{
    return x * x;
}

double mis_safe_div(double sum, size_t n)
{
    return n > 0 ? sum / (double)n : (double)NAN;
}

static int has_jam(const mis_stats *st)
{
    return st->j0 == st->j0;
}

/* Does a design row at t (after: after-update) belong to the jamming window? */
static int in_jam(const mis_stats *st, double t, int after)
{
    if (!has_jam(st) || t + MIS_TIME_TOL_S < st->j0) {
        return 0;
    }
    if (t < st->j1 - MIS_TIME_TOL_S) {
        return 1;
    }
    /* the cycle at j1: its before-update row still belongs to the outage */
    return (t <= st->j1 + MIS_TIME_TOL_S) && !after;
}

static int state_group(size_t i)
{
    if (i <= IGI_ST_DH) {
        return MIS_G_POS;
    }
    if (i <= IGI_ST_DVZ) {
        return MIS_G_VEL;
    }
    if (i <= IGI_ST_EPS_Z) {
        return MIS_G_ATT;
    }
    if (i <= IGI_ST_TRU) {
        return MIS_G_CLK;
    }
    if (i <= IGI_ST_DZF) {
        return MIS_G_GYRO;
    }
    if (i == IGI_ST_DAZ) {
        return MIS_G_DAZ;
    }
    return (i == IGI_ST_D_ABX || i == IGI_ST_D_ABY) ? MIS_G_ACC : MIS_G_ALT;
}

static void jam_row(mis_design_stats *st, const mis_design_rec *dr, const double *err,
                    const double *sig)
{
    const igi_filter_estimate *e = dr->est;
    size_t n = dr->n;
    double dh = err[IGI_ST_DH], dvz = err[IGI_ST_DVZ];
    if (st->jam_n == 0) {
        st->jam_min_dh = st->jam_max_dh = dh;
    }
    st->jam_n++;
    st->jam_peak_abs_dh = fmax(st->jam_peak_abs_dh, fabs(dh));
    st->jam_min_dh = fmin(st->jam_min_dh, dh);
    st->jam_max_dh = fmax(st->jam_max_dh, dh);
    st->jam_peak_abs_dvz = fmax(st->jam_peak_abs_dvz, fabs(dvz));
    st->jam_peak_abs_alt_err = fmax(st->jam_peak_abs_alt_err, fabs(err[IGI_ST_ALT0]));
    if (!st->have_held) {
        st->have_held = 1;
        st->held_alt0 = (double)e->x[IGI_ST_ALT0];
        st->held_sigma_alt0_start = sig[IGI_ST_ALT0];
        st->held_alt1 = (n > IGI_ST_ALT1) ? (double)e->x[IGI_ST_ALT1] : (double)NAN;
    }
    st->end_jam_sigma_alt0 = sig[IGI_ST_ALT0];
    st->end_jam_sigma_alt1 = (n > IGI_ST_ALT1) ? sig[IGI_ST_ALT1] : (double)NAN;
    /* the held state: design A's scale factor, B's bias, C's scale factor */
    st->end_jam_true_held = ((e->design == IGI_DESIGN_A || e->design == IGI_DESIGN_D) &&
                             n > IGI_ST_ALT1)
                                ? dr->tv[IGI_ST_ALT1] : dr->tv[IGI_ST_ALT0];
}

static void prejam_row(mis_design_stats *st, const sim_traj_sample *s, const double *err,
                       const double *sig)
{
    double fe, fn, ee, en, t = s->t_s;
    mis_pos_ft_factors(s, &fe, &fn);
    ee = err[IGI_ST_DLON] * fe;
    en = err[IGI_ST_DLAT] * fn;
    st->pre_n++;
    st->pre_sum_e += ee;
    st->pre_sum_e2 += ee * ee;
    st->pre_sum_n += en;
    st->pre_sum_n2 += en * en;
    st->pre_sum_h2 += sqr(err[IGI_ST_DH]);
    st->pre_sum_sig_e += sig[IGI_ST_DLON] * fe;
    st->pre_sum_sig_n += sig[IGI_ST_DLAT] * fn;
    st->pre_sum_sig_h += sig[IGI_ST_DH];
    st->pre_sum_eps_e += err[IGI_ST_EPS_E] / SIM_ARCSEC;
    st->pre_sum_eps_n += err[IGI_ST_EPS_N] / SIM_ARCSEC;
    if (t < MIS_EARLY_END_S - MIS_TIME_TOL_S) {
        st->early_n++;
        st->early_sum_ve2 += sqr(err[IGI_ST_DVE]);
        st->early_sum_vn2 += sqr(err[IGI_ST_DVN]);
    }
}

/* Table 4-1: the first after-update row at or past each report time. */
static void report_times_row(const mis_stats *ms, mis_design_stats *st, double t,
                             const mis_design_rec *dr)
{
    size_t k, n = ms->win.n_report_times;
    if (n > SIM_MAX_REPORT_TIMES) {
        n = SIM_MAX_REPORT_TIMES;
    }
    for (k = 0; k < n; ++k) {
        if (!st->t41_have[k] && t + MIS_TIME_TOL_S >= ms->win.report_times_s[k]) {
            st->t41_have[k] = 1;
            st->t41_true[k] = dr->tv[IGI_ST_A_EPO];
            st->t41_est[k] = (double)dr->est->x[IGI_ST_A_EPO];
        }
    }
}

static void design_row(mis_stats *ms, int d, const mis_cycle_rec *r)
{
    const mis_design_rec *dr = &r->d[d];
    const igi_filter_estimate *e = dr->est;
    mis_design_stats *st = &ms->d[d];
    /* zeroed here: the rows below read fixed states, which the loop fills
     * for every design (n >= 16), visibly to the analyzers */
    double err[IGI_FILTER_MAX_STATES] = {0.0}, sig[IGI_FILTER_MAX_STATES] = {0.0};
    double t = r->s->t_s;
    size_t i;
    for (i = 0; i < dr->n; ++i) {
        err[i] = dr->tv[i] - (double)e->x[i];
        sig[i] = (double)e->sigma[i];
        st->total[state_group(i)]++;
        if (fabs(err[i]) <= sig[i]) {
            st->within[state_group(i)]++;
        }
    }
    st->n_accepted = (long)e->n_accepted;
    st->n_rejected = (long)e->n_rejected;
    if (dr->baro != NULL && dr->baro->accepted) {
        st->baro_accepted++;
        st->baro_sum_nis += sqr((double)dr->baro->residual) / (double)dr->baro->innov_var;
    } else if (dr->baro != NULL) {
        st->baro_rejected++;
    }
    if (in_jam(ms, t, r->after)) {
        jam_row(st, dr, err, sig);
    }
    if (r->after && t + MIS_TIME_TOL_S >= ms->win.pre_jam_start_s &&
        (!has_jam(ms) || t < ms->j0 - MIS_TIME_TOL_S)) {
        prejam_row(st, r->s, err, sig);
    }
    if (d == MIS_DESIGN_A && r->after) {
        report_times_row(ms, st, t, dr);
    }
}

static int stats_cycle(void *ctx, const mis_cycle_rec *r, char *err, size_t errlen)
{
    mis_stats *ms = ctx;
    int d;
    (void)err;
    (void)errlen;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (r->d[d].est != NULL) {
            design_row(ms, d, r);
        }
    }
    return MIS_OK;
}

/* INS alone over the jamming window (every sample, both ends inclusive). */
static void none_jam_sample(mis_stats *ms, const sim_traj_sample *s, const double *x)
{
    if (ms->none_jam_n == 0) {
        ms->none_jam_min_dh = ms->none_jam_max_dh = x[TS_DH];
        ms->alt_at_j0 = s->alt_ft;
        ms->alt_min_jam = s->alt_ft;
    }
    ms->none_jam_n++;
    ms->none_jam_peak_abs_dh = fmax(ms->none_jam_peak_abs_dh, fabs(x[TS_DH]));
    ms->none_jam_min_dh = fmin(ms->none_jam_min_dh, x[TS_DH]);
    ms->none_jam_max_dh = fmax(ms->none_jam_max_dh, x[TS_DH]);
    ms->none_jam_peak_abs_dvz = fmax(ms->none_jam_peak_abs_dvz, fabs(x[TS_DVZ]));
    ms->alt_min_jam = fmin(ms->alt_min_jam, s->alt_ft);
    ms->alt_at_j1 = s->alt_ft;
}

static void record_selection(mis_stats *ms, const mis_sample_rec *r)
{
    mis_sat_selection *q;
    if (ms->n_sel >= MIS_MAX_SELECTIONS) {
        return; /* summary.json lists the first MIS_MAX_SELECTIONS sets */
    }
    q = &ms->sel[ms->n_sel++];
    q->t_s = r->s->t_s;
    memcpy(q->ids, r->sat_ids, sizeof q->ids);
    q->gdop = r->gdop;
}

static int stats_sample(void *ctx, const mis_sample_rec *r, char *err, size_t errlen)
{
    mis_stats *ms = ctx;
    const sim_traj_sample *s = r->s;
    const double *x = r->x;
    double fe, fn, t = s->t_s;
    (void)err;
    (void)errlen;
    if (r->reselected) {
        record_selection(ms, r);
    }
    mis_pos_ft_factors(s, &fe, &fn);
    if (has_jam(ms) && t + MIS_TIME_TOL_S >= ms->j0 && t <= ms->j1 + MIS_TIME_TOL_S) {
        none_jam_sample(ms, s, x);
    }
    ms->none_peak_abs_east = fmax(ms->none_peak_abs_east, fabs(x[TS_DLON] * fe));
    ms->none_peak_abs_north = fmax(ms->none_peak_abs_north, fabs(x[TS_DLAT] * fn));
    ms->none_peak_abs_dve = fmax(ms->none_peak_abs_dve, fabs(x[TS_DVE]));
    ms->none_peak_abs_dvn = fmax(ms->none_peak_abs_dvn, fabs(x[TS_DVN]));
    ms->alt_max = fmax(ms->alt_max, s->alt_ft);
    if (t >= ms->win.alt_min_after_s - MIS_TIME_TOL_S) {
        ms->alt_min_after = fmin(ms->alt_min_after, s->alt_ft);
    }
    return MIS_OK;
}

static int stats_begin(void *ctx, const mis_run_info *info, char *err, size_t errlen)
{
    mis_stats *ms = ctx;
    (void)err;
    (void)errlen;
    ms->j0 = info->jam_start_s;
    ms->j1 = info->jam_end_s;
    return MIS_OK;
}

void mis_stats_consumer(mis_stats *st, const sim_stats_windows *win, mis_consumer *c)
{
    memset(st, 0, sizeof *st);
    st->win = *win;
    st->j0 = st->j1 = (double)NAN;
    st->alt_min_after = (double)INFINITY;
    st->alt_at_j0 = st->alt_min_jam = st->alt_at_j1 = (double)NAN;
    *c = (mis_consumer){.ctx = st, .begin = stats_begin,
                        .sample = stats_sample, .cycle = stats_cycle};
}

void mis_stats_result(const mis_stats *st, const mis_run_info *info, mission_result *res)
{
    double nan = (double)NAN;
    int d;
    memset(res, 0, sizeof *res);
    res->dh0_ft = info->x0[TS_DH];
    res->da0_fps2 = info->x0[TS_DAHAT];
    res->none_jam_peak_abs_dh_ft = st->none_jam_n ? st->none_jam_peak_abs_dh : nan;
    res->none_jam_peak_abs_dvz_fps = st->none_jam_n ? st->none_jam_peak_abs_dvz : nan;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        const mis_design_stats *ds = &st->d[d];
        int on = info->design_on[d];
        res->jam_peak_abs_dh_ft[d] = (on && ds->jam_n) ? ds->jam_peak_abs_dh : nan;
        res->jam_peak_abs_dvz_fps[d] = (on && ds->jam_n) ? ds->jam_peak_abs_dvz : nan;
        res->prejam_mean_north_ft[d] =
            (on && ds->pre_n) ? ds->pre_sum_n / (double)ds->pre_n : nan;
        res->rejected[d] = on ? ds->n_rejected : 0;
    }
    res->n_cycles = info->n_cycles;
    res->n_samples = info->n_samples;
}
