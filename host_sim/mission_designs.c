/*
 * mission_designs.c -- the filter designs of a mission (mission_designs.h).
 */
#include "mission_designs.h"

#include "igi_stream/convert.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static igi_real R(double v)
{
    return (igi_real)v;
}

static int fail_call(const char *what, int code, char *err, size_t errlen)
{
    (void)snprintf(err, errlen, "%s (code %d)", what, code);
    return MIS_ERR_RUN;
}

/* "filter D: what at t = T s: status" */
static int fail_at(int d, const char *what, double t_s, igi_status st, char *err,
                   size_t errlen)
{
    (void)snprintf(err, errlen, "filter %s: %s at t = %g s: %s", mis_design_letter(d), what,
                   t_s, igi_status_name(st));
    return MIS_ERR_RUN;
}

/* The scenario key that set a filter configuration field. */
typedef struct cfg_key {
    const char *field;   /* igi_filter_config member */
    const char *key;     /* scenario key */
    int line;
    double value;        /* as the scenario gave it */
} cfg_key;

/* The igi_filter_config field a filter key sets: the key's last part
 * ("filter.design_d.d_gz_ft" -> "d_gz_ft"). */
static const char *filter_key_field(int k)
{
    const char *name = scenario_filter_key_name(k);
    const char *dot = name != NULL ? strrchr(name, '.') : NULL;
    return dot != NULL ? dot + 1 : "?";
}

/* The configuration member filter key k sets. */
static igi_real *filter_key_member(igi_filter_config *c, int k)
{
    switch (k) {
    case SIM_FK_SIGMA_BARO:
        return &c->sigma_baro_ft;
    case SIM_FK_TILT_Q_FLOOR:
        return &c->tilt_q_floor_rad2ps;
    case SIM_FK_D_SIGMA0_ABH:
        return &c->sigma0_abh_fps2;
    case SIM_FK_D_N_ABH:
        return &c->n_abh_fps2sq_ps;
    case SIM_FK_D_SIGMA_MIS_V:
        return &c->sigma_mis_v_rad;
    case SIM_FK_D_SIGMA_MIS_H:
        return &c->sigma_mis_h_rad;
    case SIM_FK_D_SIGMA_GZ:
        return &c->sigma_gz_fps2;
    case SIM_FK_D_SIGMA0_CSP:
        return &c->sigma0_csp;
    case SIM_FK_D_SIGMA_GE:
        return &c->sigma_ge_fps2;
    case SIM_FK_D_SIGMA_GN:
        return &c->sigma_gn_fps2;
    case SIM_FK_D_D_GH:
        return &c->d_gh_ft;
    default:
        return &c->d_gz_ft;
    }
}

/* igi_filter_config_check's fault worded at the scenario key that set the
 * field: "FILE:LINE: KEY = VALUE: REASON (filter field FIELD)"; a field no
 * scenario key sets (the filter's defaults) is named as the filter's. */
static int config_error(const sim_scenario *sc, int d, igi_status st,
                        const igi_config_fault *fl, char *err, size_t errlen)
{
    const cfg_key keys[] = {
        {"k1_ps", "vertical_channel.k1_per_s", sc->line_k1, sc->k1_ps},
        {"k2_ps2", "vertical_channel.k2_per_s2", sc->line_k2, sc->k2_ps2},
        {"k3_ps3", "vertical_channel.k3_per_s3", sc->line_k3, sc->k3_ps3},
        {"sigma_pr_ft", "gps.sigma_pr_ft", sc->line_sigma_pr, sc->sigma_pr_ft},
        {"sigma_prr_fps", "gps.sigma_prr_fps", sc->line_sigma_prr, sc->sigma_prr_fps},
    };
    const char *field = fl->field != NULL ? fl->field : "?";
    const char *reason0 = fl->reason != NULL ? fl->reason : igi_status_name(st);
    char reason[160];
    size_t k;
    /* the filter's reasons are generic: a bound broken follows them
     * ("above its upper bound 0.03"); any other limit is named as such */
    if (isfinite((double)fl->limit) && (strstr(reason0, "bound") != NULL
                                        || strstr(reason0, "envelope") != NULL)) {
        (void)snprintf(reason, sizeof reason, "%s %g", reason0, (double)fl->limit);
    } else if (isfinite((double)fl->limit)) {
        (void)snprintf(reason, sizeof reason, "%s (limit %g)", reason0, (double)fl->limit);
    } else {
        (void)snprintf(reason, sizeof reason, "%s", reason0);
    }
    for (k = 0; k < sizeof keys / sizeof keys[0]; ++k) {
        if (strcmp(keys[k].field, field) == 0) {
            (void)snprintf(err, errlen, "%s:%d: %s = %g: %s (filter field %s)", sc->path,
                           keys[k].line, keys[k].key, keys[k].value, reason, field);
            return MIS_ERR_SCENARIO;
        }
    }
    for (k = 0; k < (size_t)SIM_N_FILTER_KEYS; ++k) {
        const sim_filter_value *fv = &sc->filter_values[k];
        if (fv->set && strcmp(filter_key_field((int)k), field) == 0) {
            (void)snprintf(err, errlen, "%s:%d: %s = %g: %s (filter field %s)", sc->path,
                           fv->line, scenario_filter_key_name((int)k), fv->value, reason,
                           field);
            return MIS_ERR_SCENARIO;
        }
    }
    (void)snprintf(err, errlen, "filter %s: configuration field %s = %g: %s (%s)",
                   mis_design_letter(d), field, (double)fl->value, reason,
                   igi_status_name(st));
    return MIS_ERR_RUN;
}

int mis_designs_any(const mis_designs *ds)
{
    int d;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (ds->d[d].on) {
            return 1;
        }
    }
    return 0;
}

int mis_designs_configure(mis_designs *ds, const sim_scenario *sc, igi_linearization lin,
                          double gate_sigma, double *max_dt_s, char *err, size_t errlen)
{
    int d;
    igi_status st;
    *max_dt_s = (double)INFINITY;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        mis_design_run *r = &ds->d[d];
        if (!r->on) {
            continue;
        }
        st = igi_filter_default_config(&r->cfg);
        if (st != IGI_OK) {
            return fail_call("igi_filter_default_config failed", (int)st, err, errlen);
        }
        r->cfg.design = mis_design_id(d);
        r->cfg.linearization = lin;
        r->cfg.k1_ps = R(sc->k1_ps);
        r->cfg.k2_ps2 = R(sc->k2_ps2);
        r->cfg.k3_ps3 = R(sc->k3_ps3);
        r->cfg.sigma_pr_ft = R(sc->sigma_pr_ft);   /* R = the truth noise (Section 3.5) */
        r->cfg.sigma_prr_fps = R(sc->sigma_prr_fps);
        r->cfg.gate_sigma = R(gate_sigma);
        r->cfg.alt_c_model = sc->alt_c_model;   /* filter.design_c.scale_factor; A, B ignore it */
        {
            int k;
            for (k = 0; k < (int)SIM_N_FILTER_KEYS; ++k) {
                if (sc->filter_values[k].set) {   /* design_d.*: A, B, C ignore them */
                    *filter_key_member(&r->cfg, k) = R(sc->filter_values[k].value);
                }
            }
        }
        {
            igi_config_fault fl;
            st = igi_filter_config_check(&r->cfg, &fl);
            if (st != IGI_OK) {
                return config_error(sc, d, st, &fl, err, errlen);
            }
        }
        st = igi_filter_design_states(mis_design_id(d), &r->n);
        if (st != IGI_OK) {
            return fail_call("igi_filter_design_states failed", (int)st, err, errlen);
        }
        *max_dt_s = fmin(*max_dt_s, (double)r->cfg.max_dt_s);
    }
    return MIS_OK;
}

int mis_designs_start(mis_designs *ds, const igi_nav_state *nav0, char *err, size_t errlen)
{
    int d;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        mis_design_run *r = &ds->d[d];
        igi_status st;
        if (!r->on) {
            continue;
        }
        st = igi_filter_init(&r->f, &r->cfg, nav0, &ds->scratch);
        if (st != IGI_OK) {
            (void)snprintf(err, errlen, "filter %s: igi_filter_init: %s", mis_design_letter(d),
                           igi_status_name(st));
            return MIS_ERR_RUN;
        }
    }
    return MIS_OK;
}

void mis_designs_own_nav(const mis_designs *ds, int d, const double nav_d[6], double own[6])
{
    static const int state[6] = {TS_DLAT, TS_DLON, TS_DH, TS_DVE, TS_DVN, TS_DVZ};
    int k;
    for (k = 0; k < 6; ++k) {
        own[k] = ds->fb_on ? nav_d[k] - ds->c[d][state[k]] : nav_d[k];
    }
}

int mis_designs_ins(mis_designs *ds, const igi_ins_sample *in, const double nav_d[6],
                    double t_s, char *err, size_t errlen)
{
    int d;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (ds->d[d].on) {
            igi_ins_sample own = *in;
            igi_status st;
            if (ds->fb_on) {
                double n[6];
                mis_designs_own_nav(ds, d, nav_d, n);
                own.lat_rad = R(n[0]);
                own.lon_rad = R(n[1]);
                own.alt_ft = R(n[2]);
                own.v_enu_fps[0] = R(n[3]);
                own.v_enu_fps[1] = R(n[4]);
                own.v_enu_fps[2] = R(n[5]);
            }
            st = igi_filter_ins_sample(&ds->d[d].f, &own);
            if (st != IGI_OK) {
                return fail_at(d, "igi_filter_ins_sample", t_s, st, err, errlen);
            }
        }
    }
    return MIS_OK;
}

int mis_designs_fb_step(mis_designs *ds, const truth_model *tm, const sim_traj_sample *from,
                        const sim_traj_sample *to, char *err, size_t errlen)
{
    int rc;
    if (!ds->fb_on) {
        return MIS_OK;
    }
    rc = mis_fb_propagate(&ds->prop, tm, from, to, ds->c, MIS_N_DESIGNS);
    if (rc != TRUTH_OK) {
        return fail_call("closed loop: truth_fill_F failed", rc, err, errlen);
    }
    return MIS_OK;
}

int mis_designs_time_update(mis_designs *ds, double t_s, char *err, size_t errlen)
{
    int d;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (ds->d[d].on) {
            igi_status st = igi_filter_time_update(&ds->d[d].f);
            ds->d[d].n_mres = 0;
            ds->d[d].has_baro = 0;
            if (st != IGI_OK) {
                return fail_at(d, "time update", t_s, st, err, errlen);
            }
        }
    }
    return MIS_OK;
}

/* One measurement to design d, in the filter's precision. */
static int design_measurement(mis_designs *ds, int d, const sim_meas *mz, int64_t t_us,
                              double t_s, char *err, size_t errlen)
{
    igi_real pos[3], vel[3];
    igi_meas_result res;
    igi_status st;
    int a;
    for (a = 0; a < 3; ++a) {
        pos[a] = R(mz->sat_pos_ft[a]);
        vel[a] = R(mz->sat_vel_fps[a]);
    }
    if (mz->type == MEAS_PR) {
        st = igi_filter_pseudorange(&ds->d[d].f, t_us, pos, R(mz->value), &res);
    } else {
        st = igi_filter_range_rate(&ds->d[d].f, t_us, pos, vel, R(mz->value), &res);
    }
    if (st != IGI_OK) {
        return fail_at(d, "measurement update", t_s, st, err, errlen);
    }
    if (ds->d[d].n_mres < MEAS_PER_EPOCH) {   /* at most MEAS_PER_EPOCH a cycle */
        mis_meas_res *q = &ds->d[d].mres[ds->d[d].n_mres++];
        q->type = mz->type;
        q->res = res;
    }
    return MIS_OK;
}

int mis_designs_measurement(mis_designs *ds, const sim_meas *mz, double t_s, char *err,
                            size_t errlen)
{
    int64_t t_us = 0;
    int d, rc;
    if (stream_time_to_us(t_s, &t_us) != STREAM_OK) {
        return fail_call("measurement time has no microsecond time tag", 0, err, errlen);
    }
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (ds->d[d].on && (rc = design_measurement(ds, d, mz, t_us, t_s, err, errlen)) != MIS_OK) {
            return rc;
        }
    }
    return MIS_OK;
}

/* The baro measurement z_ft to design d, in the filter's precision. */
static int design_baro(mis_designs *ds, int d, double z_ft, int64_t t_us, double t_s,
                       char *err, size_t errlen)
{
    mis_design_run *r = &ds->d[d];
    igi_status st = igi_filter_baro_altitude(&r->f, t_us, R(z_ft), &r->baro_res);
    if (st != IGI_OK) {
        return fail_at(d, "baro measurement update", t_s, st, err, errlen);
    }
    r->has_baro = 1;
    return MIS_OK;
}

int mis_designs_baro(mis_designs *ds, double z_ft, double t_s, char *err, size_t errlen)
{
    int64_t t_us = 0;
    int d, rc;
    if (stream_time_to_us(t_s, &t_us) != STREAM_OK) {
        return fail_call("measurement time has no microsecond time tag", 0, err, errlen);
    }
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (ds->d[d].on && mis_design_takes_baro(d) &&
            (rc = design_baro(ds, d, z_ft, t_us, t_s, err, errlen)) != MIS_OK) {
            return rc;
        }
    }
    return MIS_OK;
}

/* x - c of design d: its INS, clock and altimeter errors. */
static void design_errors(const mis_designs *ds, int d, const double *x, double xd[TS_COUNT])
{
    int i;
    for (i = 0; i < TS_COUNT; ++i) {
        xd[i] = x[i] - ds->c[d][i];
    }
}

int mis_designs_closed_cycle(mis_designs *ds, const constellation *cons, const meas_cfg *mcfg,
                             const sim_traj_sample *s, const double *x, const int ids[],
                             int jammed, const sim_rng *rng0, double baro_z_ft, char *err,
                             size_t errlen)
{
    int64_t t_us = 0;
    int d, rc;
    if (stream_time_to_us(s->t_s, &t_us) != STREAM_OK) {
        return fail_call("measurement time has no microsecond time tag", 0, err, errlen);
    }
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        sim_meas meas[MEAS_PER_EPOCH];
        double xd[TS_COUNT];
        sim_rng rng = *rng0;   /* the open loop's noise, draw for draw */
        size_t n = 0, j;
        igi_feedback fb;
        igi_status st;
        if (!ds->d[d].on) {
            continue;
        }
        design_errors(ds, d, x, xd);
        rc = meas_generate(cons, mcfg, s, xd, ids, MIS_N_SATS, jammed, &rng, meas,
                           MEAS_PER_EPOCH, &n);
        if (rc != MEAS_OK) {
            return fail_call("meas_generate failed", rc, err, errlen);
        }
        for (j = 0; j < n; ++j) {
            rc = design_measurement(ds, d, &meas[j], t_us, s->t_s, err, errlen);
            if (rc != MIS_OK) {
                return rc;
            }
        }
        if (mis_design_takes_baro(d)) {
            /* its corrected altimeter reading less its corrected INS altitude */
            const double *c = ds->c[d];
            double z = baro_z_ft - (c[TS_EPO] + s->alt_ft * c[TS_EHSF]) + c[TS_DH];
            rc = design_baro(ds, d, z, t_us, s->t_s, err, errlen);
            if (rc != MIS_OK) {
                return rc;
            }
        }
        st = igi_filter_feedback(&ds->d[d].f, ds->fb_groups, &fb);
        if (st != IGI_OK) {
            return fail_at(d, "igi_filter_feedback", s->t_s, st, err, errlen);
        }
        mis_fb_add(ds->c[d], d, &fb, ds->fb_fault);
    }
    return MIS_OK;
}

int mis_designs_estimates(mis_designs *ds, mis_cycle_rec *r, char *err, size_t errlen)
{
    int d;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        mis_design_rec *dr = &r->d[d];
        mis_design_run *run = &ds->d[d];
        dr->est = NULL;
        dr->filter = NULL;
        dr->baro = NULL;
        if (run->on) {
            igi_status st = igi_filter_get_estimate(&run->f, &run->est);
            if (st != IGI_OK) {
                return fail_call("igi_filter_get_estimate failed", (int)st, err, errlen);
            }
            dr->est = &run->est;
            dr->filter = &run->f;
            dr->n = run->n;
            dr->mres = r->after ? run->mres : NULL;
            dr->n_mres = r->after ? run->n_mres : 0;
            dr->baro = (r->after && run->has_baro) ? &run->baro_res : NULL;
            if (ds->fb_on) {
                /* the design's own errors; its baro error less the corrections */
                double xd[TS_COUNT];
                const double *c = ds->c[d];
                design_errors(ds, d, r->x, xd);
                mis_filter_truth(d, r->s, xd, r->baro_ft - (c[TS_EPO] + r->s->alt_ft * c[TS_EHSF]),
                                 dr->tv, &dr->extra);
            } else {
                mis_filter_truth(d, r->s, r->x, r->baro_ft, dr->tv, &dr->extra);
            }
        }
    }
    return MIS_OK;
}
