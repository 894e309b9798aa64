/*
 * mission.c -- the run loop of igi-sim (see mission.h, docs/results.md).
 * The loop flies the scenario and hands one record per sample and two per
 * filter cycle to its consumers (mission_record.h): the statistics,
 * the CSV and JSON writers and the filter input stream own their outputs'
 * content; output.c opens and commits the files.
 *
 * One pass over the trajectory drives ONE truth realization; every filter
 * design asked for is fed from that same pass (same INS indications, same
 * measurement noise), so the designs are compared on identical data.
 *
 * Per trajectory step k-1 -> k (10 Hz by default):
 *   truth_step; INS-indicated state = true trajectory + INS errors
 *   (dlon, dlat, dh, dve, dvn, dvz: truth states 1-6); the step's specific
 *   force increment is the TRUE one (trajectory dv_plat rotated to E-N-U by
 *   the wander angle): the filter uses it only in F (f x eps terms) and in
 *   the CIRIS noise (|dv_h|), to which an INS error of ~1e-4 relative is
 *   immaterial.  Each filter gets igi_filter_ins_sample.
 * Every meas_interval_s (5 s): satellites reselected every
 * reselect_interval_s (least GDOP, from the true position); each filter's
 * time update; a "before" record; unless jammed, 4 pseudo-range and 4
 * range-rate differences (measurements.c) processed one at a time; an
 * "after" record.
 * Closed loop (feedback_groups != 0, mission_feedback.h): each design's INS,
 * clock and altimeter errors are x - c_d; its measurements are formed from
 * them with the open loop's noise draws, and igi_filter_feedback's
 * corrections go into c_d before the "after" record.
 */
#include "mission.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "constellation.h"
#include "csv_out.h"
#include "igi/filter.h"
#include "igi_stream/convert.h"
#include "measurements.h"
#include "mission_designs.h"
#include "mission_limits.h"
#include "mission_record.h"
#include "mission_stats.h"
#include "output.h"
#include "rng.h"
#include "stream_out.h"
#include "summary_json.h"
#include "trajectory.h"
#include "truth_model.h"

/* Independent generator streams derived from the one seed. */
#define SEED_X0_XOR 0x6a09e667f3bcc908ULL   /* initial-value draws */
#define SEED_MEAS_XOR 0xbb67ae8584caa73bULL /* measurement noise */
#define SEED_BARO_XOR 0x3c6ef372fe94f82bULL /* the baro reading's noise */

/* NAN is a float constant in C99 */
#define MIS_NAN ((double)NAN)

/* igi-sim's own (statistics, nav and run CSV, truth, stream, summary), then
 * the caller's */
#define MIS_OWN_CONSUMERS 6
#define MIS_MAX_CONSUMERS (MIS_OWN_CONSUMERS + MIS_MAX_EXTRA_CONSUMERS)

/* The files of one run, opened by open_outputs (NULL: not written). */
typedef struct mission_files {
    FILE *nav_csv, *run_csv[MIS_N_DESIGNS], *inputs, *truth, *summary;
} mission_files;

/* The consumers' own states (each touched only by its consumer). */
typedef struct mission_consumers {
    mis_stats stats;
    nav_csv_out nav;
    run_csv_out run;
    truth_csv_out truth;
    stream_out stream;
    summary_json_out summary;
    mis_consumer list[MIS_MAX_CONSUMERS];
    size_t n;
} mission_consumers;

typedef struct mission {
    const sim_scenario *sc;
    const mission_opts *o;
    uint64_t seed;
    igi_linearization lin;
    double gate_sigma;
    sim_stats_windows win;    /* statistics windows of the run */
    mission_path own_path;    /* made here when the caller gave none */
    const mission_path *path; /* the caller's or own_path */
    const sim_traj_sample *traj;
    const size_t *traj_man;   /* maneuver index in force at each sample's step */
    size_t n_samples;
    const constellation *cons;
    meas_cfg mcfg;
    sim_rng meas_rng;
    sim_rng baro_rng;         /* the baro reading's noise: one draw a cycle */
    truth_model tm;
    double x0[TS_COUNT];
    igi_nav_state nav0;       /* INS-indicated state at t0 (the init record) */
    mis_designs ds;           /* the filter designs driven */
    int sat_ids[MIS_N_SATS];
    double gdop;              /* of sat_ids */
    out_set out;
    mission_files files;
    mission_consumers c;
    mis_run_info info;
    size_t n_cycles;
    char *err;
    size_t errlen;
} mission;

void mission_default_opts(mission_opts *o)
{
    memset(o, 0, sizeof *o);
}

static int any_design(const mission *m);

/* The flight path as the range checks see it. */
static mis_flight flight_of(const mission *m)
{
    mis_flight f;
    f.sc = m->sc;
    f.traj = m->traj;
    f.traj_man = m->traj_man;
    f.n_samples = m->n_samples;
    return f;
}

static int fail_run(mission *m, const char *what, int code)
{
    (void)snprintf(m->err, m->errlen, "%s (code %d)", what, code);
    return MIS_ERR_RUN;
}

/* INS-indicated navigation state = truth + INS errors (states 1-6). */
static void ins_nav(const sim_traj_sample *s, const double *x, double *lat, double *lon,
                    double *alt, double v[3])
{
    *lat = s->lat_rad + x[TS_DLAT];
    *lon = s->lon_rad + x[TS_DLON];
    *alt = s->alt_ft + x[TS_DH];
    v[0] = s->v_enu_fps[0] + x[TS_DVE];
    v[1] = s->v_enu_fps[1] + x[TS_DVN];
    v[2] = s->v_enu_fps[2] + x[TS_DVZ];
}

/* --------------------------------------------------------------------- */
/* Consumers                                                              */

/* The list holds igi-sim's own and at most MIS_MAX_EXTRA_CONSUMERS more
 * (mission_run checks), so the bound is never reached. */
static void add_consumer(mission *m, const mis_consumer *c)
{
    if (m->c.n < MIS_MAX_CONSUMERS) {
        m->c.list[m->c.n++] = *c;
    }
}

/* Statistics first: the summary reads them at its end; the caller's last. */
static void register_consumers(mission *m)
{
    mis_consumer c;
    size_t i;
    mis_stats_consumer(&m->c.stats, &m->win, &c);
    add_consumer(m, &c);
    if (m->files.nav_csv != NULL) {
        nav_csv_consumer(&m->c.nav, m->files.nav_csv, &c);
        add_consumer(m, &c);
    }
    if (m->o->out_dir != NULL) {
        run_csv_consumer(&m->c.run, m->files.run_csv, &c);
        add_consumer(m, &c);
    }
    if (m->files.truth != NULL) {
        truth_csv_consumer(&m->c.truth, m->files.truth, &c);
        add_consumer(m, &c);
    }
    if (m->files.inputs != NULL) {
        stream_out_consumer(&m->c.stream, m->files.inputs, &c);
        add_consumer(m, &c);
    }
    if (m->files.summary != NULL) {
        summary_json_consumer(&m->c.summary, m->files.summary, &m->c.stats, &c);
        add_consumer(m, &c);
    }
    for (i = 0; i < m->o->n_consumers; ++i) {
        add_consumer(m, &m->o->consumers[i]);
    }
}

/* A consumer's failure fails the run as MIS_ERR_RUN whatever code it
 * returned (mission.h), with a message when it left none. */
static int consumer_failed(mission *m, const char *callback, int rc)
{
    if (m->err[0] == '\0') {
        (void)snprintf(m->err, m->errlen, "a consumer's %s callback returned %d without a message",
                       callback, rc);
    }
    return MIS_ERR_RUN;
}

static int emit_begin(mission *m)
{
    size_t i;
    int d, rc;
    mis_run_info *info = &m->info;
    info->sc = m->sc;
    info->seed = m->seed;
    info->lin = m->lin;
    info->gate_sigma = m->gate_sigma;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        info->design_on[d] = m->ds.d[d].on;
        info->n_states[d] = m->ds.d[d].on ? m->ds.d[d].n : 0;
    }
    info->traj = m->traj;
    info->n_samples = m->n_samples;
    info->n_cycles = 0;
    info->x0 = m->x0;
    info->nav0 = &m->nav0;
    info->t0_s = m->traj[0].t_s;
    info->jam_start_s = info->jam_end_s = MIS_NAN;
    if (m->sc->n_jam > 0) {
        info->jam_start_s = m->sc->jam[0].start_s;
        info->jam_end_s = m->sc->jam[0].end_s;
    }
    for (i = 0; i < m->c.n; ++i) {
        const mis_consumer *c = &m->c.list[i];
        if (c->begin != NULL && (rc = c->begin(c->ctx, info, m->err, m->errlen)) != MIS_OK) {
            return consumer_failed(m, "begin", rc);
        }
    }
    return MIS_OK;
}

static int emit_sample(mission *m, size_t k, const igi_ins_sample *ins, const double *x,
                       int jammed, int reselected)
{
    mis_sample_rec r;
    size_t i;
    int rc;
    r.k = k;
    r.s = &m->traj[k];
    r.x = x;
    r.ins = ins;
    (void)truth_baro_error(&m->tm, r.s, &r.baro);
    r.jammed = jammed;
    r.gdop = m->gdop;
    r.reselected = reselected;
    r.sat_ids = m->sat_ids;
    for (i = 0; i < m->c.n; ++i) {
        const mis_consumer *c = &m->c.list[i];
        if (c->sample != NULL && (rc = c->sample(c->ctx, &r, m->err, m->errlen)) != MIS_OK) {
            return consumer_failed(m, "sample", rc);
        }
    }
    return MIS_OK;
}

static int emit_cycle(mission *m, const mis_cycle_rec *r)
{
    size_t i;
    int rc;
    for (i = 0; i < m->c.n; ++i) {
        const mis_consumer *c = &m->c.list[i];
        if (c->cycle != NULL && (rc = c->cycle(c->ctx, r, m->err, m->errlen)) != MIS_OK) {
            return consumer_failed(m, "cycle", rc);
        }
    }
    return MIS_OK;
}

static int emit_end(mission *m)
{
    size_t i;
    int rc;
    m->info.n_cycles = m->n_cycles;
    for (i = 0; i < m->c.n; ++i) {
        const mis_consumer *c = &m->c.list[i];
        if (c->end != NULL && (rc = c->end(c->ctx, &m->info, m->err, m->errlen)) != MIS_OK) {
            return consumer_failed(m, "end", rc);
        }
    }
    return MIS_OK;
}

/* --------------------------------------------------------------------- */
/* Filters                                                                */


/* Configure and start the designs at the INS-indicated state of t0, after
 * the scenario's flight was checked against the ranges the filters accept
 * (scenario errors, exit 2) before any of them sees it. */
static int filters_init(mission *m)
{
    const sim_traj_sample *s0 = &m->traj[0];
    double lat, lon, alt, v[3], max_dt_s;
    int rc;
    ins_nav(s0, m->x0, &lat, &lon, &alt, v);
    {
        const double nav_d[6] = {lat, lon, alt, v[0], v[1], v[2]};
        rc = mis_nav_state_of(s0->t_s, nav_d, s0->wander_rad, &m->nav0);
    }
    if (!rc) {
        return fail_run(m, "start time has no microsecond time tag", 0);
    }
    rc = mis_designs_configure(&m->ds, m->sc, m->lin, m->gate_sigma, &max_dt_s, m->err,
                               m->errlen);
    if (rc != MIS_OK) {
        return rc;
    }
    if (any_design(m)) {
        mis_flight fl = flight_of(m);
        mission_path *p = m->o->path;
        if (p != NULL && p->flight_checked && p->checked_max_dt_s == max_dt_s) {
            rc = MIS_OK;   /* the same path passed the same check */
        } else {
            rc = mis_check_flight(&fl, max_dt_s, m->err, m->errlen);
            if (rc == MIS_OK && p != NULL) {
                p->flight_checked = 1;
                p->checked_max_dt_s = max_dt_s;
            }
        }
        if (rc == MIS_OK) {
            rc = mis_check_ins(&fl, 0, lat, lon, alt, v, m->err, m->errlen);
        }
        if (rc != MIS_OK) {
            return rc;
        }
    }
    return mis_designs_start(&m->ds, &m->nav0, m->err, m->errlen);
}

/* Feed sample s (from prev) to every design; *in receives what was fed. */
static int filters_ins(mission *m, const sim_traj_sample *prev, const sim_traj_sample *s,
                       const double *x, igi_ins_sample *in)
{
    double lat, lon, alt, v[3];
    int rc;
    ins_nav(s, x, &lat, &lon, &alt, v);
    if (any_design(m)) {
        /* the INS each filter is fed: the free one, or in the closed loop
         * each design's own, corrected one */
        mis_flight fl = flight_of(m);
        const size_t k = (size_t)(s - m->traj);
        int d;
        if (!m->ds.fb_on) {
            rc = mis_check_ins(&fl, k, lat, lon, alt, v, m->err, m->errlen);
            if (rc != MIS_OK) {
                return rc;
            }
        }
        for (d = 0; m->ds.fb_on && d < MIS_N_DESIGNS; ++d) {
            const double nav_d[6] = {lat, lon, alt, v[0], v[1], v[2]};
            double n[6];
            if (!m->ds.d[d].on) {
                continue;
            }
            mis_designs_own_nav(&m->ds, d, nav_d, n);
            rc = mis_check_ins(&fl, k, n[0], n[1], n[2], &n[3], m->err, m->errlen);
            if (rc != MIS_OK) {
                return rc;
            }
        }
    }
    {
        const double nav_d[6] = {lat, lon, alt, v[0], v[1], v[2]};
        if (!mis_ins_sample_of(prev, s, nav_d, in)) {
            return fail_run(m, "sample time has no microsecond time tag", (int)(s - m->traj));
        }
        return mis_designs_ins(&m->ds, in, nav_d, s->t_s, m->err, m->errlen);
    }
}

/* The baro altimeter's reading less the INS altitude at s: h_baro - h_INS,
 * h_baro = h_true + dhb_true + n (Eq. 2-6, n white N(0, sigma_baro^2) from
 * the run's own baro stream, drawn every cycle whatever the designs, so
 * that no other draw of the run changes), h_INS = h_true + dh. */
static double baro_z(mission *m, const sim_traj_sample *s, const double *x, double dhb_ft)
{
    const double n = m->sc->sigma_baro_ft * rng_gauss(&m->baro_rng);
    const double h_baro = s->alt_ft + dhb_ft + n;
    const double h_ins = s->alt_ft + x[TS_DH];
    return h_baro - h_ins;
}

/* One filter cycle at s: time update, "before" record, measurements (none
 * when jammed), the baro measurement (designs that take it, jammed or not),
 * "after" record. */
static int filters_cycle(mission *m, const sim_traj_sample *s, const double *x, int jammed)
{
    sim_meas meas[MEAS_PER_EPOCH];
    sim_rng rng0;
    mis_cycle_rec r;
    size_t n_meas = 0, j;
    double z_baro;
    int rc;
    memset(&r, 0, sizeof r);
    r.s = s;
    r.x = x;
    r.baro_ft = truth_baro_error(&m->tm, s, NULL);
    r.jammed = jammed;
    r.gdop = m->gdop;
    if ((rc = mis_designs_time_update(&m->ds, s->t_s, m->err, m->errlen)) != MIS_OK ||
        (rc = mis_designs_estimates(&m->ds, &r, m->err, m->errlen)) != MIS_OK ||
        (rc = emit_cycle(m, &r)) != MIS_OK) {
        return rc;
    }
    z_baro = baro_z(m, s, x, r.baro_ft);
    rng0 = m->meas_rng;
    rc = meas_generate(m->cons, &m->mcfg, s, x, m->sat_ids, MIS_N_SATS, jammed,
                       &m->meas_rng, meas, MEAS_PER_EPOCH, &n_meas);
    if (rc != MEAS_OK) {
        return fail_run(m, "meas_generate failed", rc);
    }
    if (m->ds.fb_on) {
        /* closed loop: each design's own measurements, then its feedback */
        rc = mis_designs_closed_cycle(&m->ds, m->cons, &m->mcfg, s, x, m->sat_ids, jammed,
                                      &rng0, z_baro, m->err, m->errlen);
        if (rc != MIS_OK) {
            return rc;
        }
    }
    for (j = 0; j < n_meas && !m->ds.fb_on; ++j) {
        rc = mis_designs_measurement(&m->ds, &meas[j], s->t_s, m->err, m->errlen);
        if (rc != MIS_OK) {
            return rc;
        }
    }
    if (!m->ds.fb_on) {
        rc = mis_designs_baro(&m->ds, z_baro, s->t_s, m->err, m->errlen);
        if (rc != MIS_OK) {
            return rc;
        }
    }
    r.after = 1;
    r.meas = meas;
    r.n_meas = n_meas;
    r.has_baro = mis_designs_take_baro(m->info.design_on);
    r.baro_z_ft = z_baro;
    if ((rc = mis_designs_estimates(&m->ds, &r, m->err, m->errlen)) != MIS_OK ||
        (rc = emit_cycle(m, &r)) != MIS_OK) {
        return rc;
    }
    m->n_cycles++;
    return MIS_OK;
}

/* --------------------------------------------------------------------- */
/* Setup                                                                  */

/* The least-GDOP satellites at s into m->sat_ids, m->gdop. */
static int select_sats(mission *m, const sim_traj_sample *s)
{
    int ids[MIS_N_SATS], rc, vis[CONST_NSAT], nvis;
    char what[160];
    rc = constellation_select(m->cons, s->t_s, s->lat_rad, s->lon_rad, s->alt_ft, ids,
                              &m->gdop);
    if (rc == CONST_ERR_FEW) {
        nvis = constellation_visible(m->cons, s->t_s, s->lat_rad, s->lon_rad, s->alt_ft, vis);
        (void)snprintf(what, sizeof what,
                       "%d satellite(s) above the %g-deg elevation mask at mission t = %g s, "
                       "%d needed: choose another epoch (or a lower mask)",
                       nvis < 0 ? 0 : nvis, m->sc->elev_mask_rad / SIM_DEG, s->t_s, MIS_N_SATS);
        (void)scenario_format_error(m->sc, m->sc->line_gps_epoch, "start.gps_epoch_s", what,
                                    m->err, m->errlen);
        return MIS_ERR_SCENARIO;
    }
    if (rc != 0) {
        return fail_run(m, "constellation_select failed", rc);
    }
    memcpy(m->sat_ids, ids, sizeof ids);
    return MIS_OK;
}

static int setup_truth(mission *m)
{
    const sim_scenario *sc = m->sc;
    double drawn[TS_COUNT];
    sim_source src[TS_COUNT];
    truth_params p;
    sim_rng r0;
    int i, rc;
    /* Initial values: drawn ones from their own stream, in state order,
     * then the scenario's rules (Eqs. 2-15..2-18). */
    rng_seed(&r0, m->seed ^ SEED_X0_XOR);
    for (i = 0; i < TS_COUNT; ++i) {
        drawn[i] = sc->sources[i].draw_x0 ? sc->sources[i].sigma0 * rng_gauss(&r0) : 0.0;
    }
    rc = scenario_initial_state(sc, drawn, m->x0);
    if (rc != SCN_OK) {
        return fail_run(m, "scenario_initial_state failed", rc);
    }
    memcpy(src, sc->sources, sizeof src);
    truth_default_params(&p);
    p.k1_ps = sc->k1_ps;
    p.k2_ps2 = sc->k2_ps2;
    p.k3_ps3 = sc->k3_ps3;
    p.derive_nav_x0 = 0;
    rc = truth_init_state(&m->tm, src, &p, &m->traj[0], m->seed, m->x0);
    if (rc != TRUTH_OK) {
        return fail_run(m, "truth_init_state failed", rc);
    }
    /* x0 as the model holds it (prescribed sources take their table value) */
    memcpy(m->x0, truth_state(&m->tm), sizeof m->x0);
    return MIS_OK;
}

/* Fly the whole trajectory into p->traj, recording for each sample the
 * maneuver in force when its step began (for messages on later checks).
 * Same samples as traj_generate. */
static int generate_trajectory(mission_path *p, size_t n_max, char *err, size_t errlen)
{
    traj_state ts;
    size_t n = 0;
    int rc;
    p->traj = malloc(n_max * sizeof *p->traj);
    p->traj_man = malloc(n_max * sizeof *p->traj_man);
    if (p->traj == NULL || p->traj_man == NULL) {
        (void)snprintf(err, errlen, "out of memory for the trajectory (code 0)");
        return MIS_ERR_RUN;
    }
    rc = traj_init(&ts, p->sc, err, errlen);
    if (rc != TRAJ_OK) {
        return MIS_ERR_SCENARIO;
    }
    for (;;) {
        sim_traj_sample smp;
        size_t man = ts.man;
        rc = traj_next(&ts, &smp, err, errlen);
        if (rc != TRAJ_OK) {
            break;
        }
        if (n >= n_max) {
            (void)snprintf(err, errlen, "trajectory: more samples than traj_sample_count "
                           "(code %d)", (int)n);
            return MIS_ERR_RUN;
        }
        p->traj[n] = smp;
        p->traj_man[n] = man;
        ++n;
    }
    if (rc != TRAJ_END) {
        return MIS_ERR_SCENARIO;
    }
    p->n_samples = n;
    return MIS_OK;
}

/* The flight path and the constellation of sc into p (p->sc set). */
static int make_path(mission_path *p, char *err, size_t errlen)
{
    const sim_scenario *sc = p->sc;
    constellation_cfg cc;
    size_t n_max;
    int rc;
    /* The flight path (its errors are the scenario's: FILE:LINE messages). */
    n_max = traj_sample_count(sc);
    if (n_max < 2) {
        char what[200];
        (void)snprintf(what, sizeof what,
                       "the mission needs at least two trajectory samples: %g s is shorter "
                       "than one trajectory step (1 / trajectory.rate_hz = %g s)",
                       sc->duration_s, 1.0 / sc->traj_rate_hz);
        (void)scenario_format_error(sc, sc->line_duration, "duration_s", what, err, errlen);
        return MIS_ERR_SCENARIO;
    }
    rc = generate_trajectory(p, n_max, err, errlen);
    if (rc != MIS_OK) {
        return rc;
    }

    /* The constellation. */
    constellation_default_cfg(&cc);
    cc.epoch_s = sc->gps_epoch_s;
    cc.period_s = sc->constellation.period_s;
    cc.incl_rad = sc->constellation.inclination_rad;
    cc.raan0_rad = sc->constellation.raan0_rad;
    cc.u0_rad = sc->constellation.u0_rad;
    cc.plane_spacing_rad = sc->constellation.plane_spacing_rad;
    cc.phase_step_rad = sc->constellation.phase_step_rad;
    cc.mask_rad = sc->elev_mask_rad;
    rc = constellation_init(&p->cons, &cc);
    if (rc != 0) {
        /* scenario.c checks every gps.constellation field with its own line;
         * this is constellation_init refusing what passed those checks. */
        (void)snprintf(err, errlen, "constellation_init refused the checked "
                       "gps.constellation (code %d)", rc);
        return MIS_ERR_RUN;
    }
    return MIS_OK;
}

int mission_path_make(mission_path *p, const sim_scenario *sc, char *err, size_t errlen)
{
    static char dummy_err[8];
    int rc;
    if (err == NULL || errlen == 0) {
        err = dummy_err;
        errlen = sizeof dummy_err;
    }
    err[0] = '\0';
    if (p == NULL || sc == NULL) {
        (void)snprintf(err, errlen, "mission_path_make: NULL argument");
        return MIS_ERR_RUN;
    }
    memset(p, 0, sizeof *p);
    p->sc = sc;
    rc = make_path(p, err, errlen);
    if (rc != MIS_OK) {
        mission_path_free(p);
    }
    return rc;
}

void mission_path_free(mission_path *p)
{
    if (p != NULL) {
        free(p->traj);
        free(p->traj_man);
        p->traj = NULL;
        p->traj_man = NULL;
        p->n_samples = 0;
    }
}

static int any_design(const mission *m)
{
    return mis_designs_any(&m->ds);
}

static int setup(mission *m)
{
    const sim_scenario *sc = m->sc;
    int rc;

    m->seed = m->o->has_seed ? m->o->seed : sc->seed;
    m->lin = m->o->has_linearization ? m->o->linearization : sc->linearization;
    m->gate_sigma = m->o->has_gate ? m->o->gate_sigma
                                   : (sc->gate_enabled ? sc->gate_sigma : 0.0);
    m->win = sc->stats;   /* the report's windows unless the scenario sets them */

    /* The flight path and the constellation: the caller's, or made here. */
    if (m->o->path != NULL) {
        m->path = m->o->path;
    } else {
        m->own_path.sc = sc;
        rc = make_path(&m->own_path, m->err, m->errlen);
        if (rc != MIS_OK) {
            return rc;
        }
        m->path = &m->own_path;
    }
    m->traj = m->path->traj;
    m->traj_man = m->path->traj_man;
    m->n_samples = m->path->n_samples;
    m->cons = &m->path->cons;
    meas_default_cfg(&m->mcfg);
    m->mcfg.sigma_pr_ft = sc->sigma_pr_ft;
    m->mcfg.sigma_rr_fps = sc->sigma_prr_fps;
    rng_seed(&m->meas_rng, m->seed ^ SEED_MEAS_XOR);
    rng_seed(&m->baro_rng, m->seed ^ SEED_BARO_XOR);

    rc = setup_truth(m);
    if (rc != MIS_OK) {
        return rc;
    }
    return MIS_OK;
}

/* --------------------------------------------------------------------- */
/* Outputs                                                                */

/* Create the directory part of path (if any) inside the set. */
static int make_parent(mission *m, const char *path)
{
    char dir[OUT_PATH_MAX];
    const char *slash = strrchr(path, '/');
    size_t len;
    if (slash == NULL || slash == path) {
        return OUT_OK;
    }
    len = (size_t)(slash - path);
    if (len >= sizeof dir) {
        (void)snprintf(m->out.msg, sizeof m->out.msg, "path too long: '%s'", path);
        return OUT_ERR_ARG;
    }
    memcpy(dir, path, len);
    dir[len] = '\0';
    return out_set_mkdir(&m->out, dir);
}

/* DIR/name into the set. */
static int open_in_dir(mission *m, const char *dir, const char *name, FILE **fp)
{
    char path[OUT_PATH_MAX];
    int rc = out_path_join(path, sizeof path, dir, name);
    return rc != OUT_OK ? rc : out_set_open(&m->out, path, fp);
}

/* --out DIR: nav_none.csv, run_<D>.csv of each design, summary.json. */
static int open_out_dir(mission *m, const char *dir)
{
    mission_files *f = &m->files;
    int d, rc = out_set_mkdir(&m->out, dir);
    if (rc == OUT_OK) {
        rc = open_in_dir(m, dir, "nav_none.csv", &f->nav_csv);
    }
    for (d = 0; d < MIS_N_DESIGNS && rc == OUT_OK; ++d) {
        char name[32];
        if (m->ds.d[d].on) {
            (void)snprintf(name, sizeof name, "run_%s.csv", mis_design_letter(d));
            rc = open_in_dir(m, dir, name, &f->run_csv[d]);
        }
    }
    /* summary.json is written last but opened now, so that an output path
     * colliding with it is refused before the run. */
    return rc != OUT_OK ? rc : open_in_dir(m, dir, "summary.json", &f->summary);
}

/* A --dump-* file, its directory made if missing. */
static int open_dump(mission *m, const char *path, FILE **fp)
{
    int rc = make_parent(m, path);
    return rc != OUT_OK ? rc : out_set_open(&m->out, path, fp);
}

/* The message of output error rc met while opening opt's output. */
static int outputs_error(mission *m, const char *opt, int rc)
{
    if (rc != OUT_ERR_IO) {
        /* a path that cannot be an output (another output, an input, a
         * directory, not writable): the command line's fault */
        (void)snprintf(m->err, m->errlen, "%s: %s", opt,
                       m->out.msg[0] ? m->out.msg : "output path refused");
        return MIS_ERR_USAGE;
    }
    (void)snprintf(m->err, m->errlen, "%s", m->out.msg[0] ? m->out.msg : "cannot open outputs");
    return MIS_ERR_RUN;
}

/* Open every output in the set (output.c), before the run, so that a path
 * that cannot be used is refused with nothing written; the consumers write
 * the content. */
static int open_outputs(mission *m)
{
    const mission_opts *o = m->o;
    int rc;
    /* No output may be the scenario file (by device and inode: links too). */
    if ((o->out_dir != NULL || o->dump_inputs_path != NULL || o->dump_truth_path != NULL) &&
        (rc = out_set_add_input(&m->out, m->sc->path)) != OUT_OK) {
        return outputs_error(m, "--scenario", rc);
    }
    if (o->out_dir != NULL && (rc = open_out_dir(m, o->out_dir)) != OUT_OK) {
        return outputs_error(m, "--out", rc);
    }
    if (o->dump_inputs_path != NULL &&
        (rc = open_dump(m, o->dump_inputs_path, &m->files.inputs)) != OUT_OK) {
        return outputs_error(m, "--dump-inputs", rc);
    }
    if (o->dump_truth_path != NULL &&
        (rc = open_dump(m, o->dump_truth_path, &m->files.truth)) != OUT_OK) {
        return outputs_error(m, "--dump-truth", rc);
    }
    return MIS_OK;
}

/* --------------------------------------------------------------------- */
/* The run                                                                */

static int fly(mission *m)
{
    const sim_scenario *sc = m->sc;
    double next_cycle_t = sc->meas_interval_s;
    double next_select_t = 0.0;
    double duration = m->traj[m->n_samples - 1].t_s;
    double next_progress = 0.1 * duration;
    size_t k;
    int rc, jammed;
    double jam_s[SIM_MAX_JAM], jam_e[SIM_MAX_JAM];
    for (k = 0; k < sc->n_jam; ++k) {
        jam_s[k] = sc->jam[k].start_s;
        jam_e[k] = sc->jam[k].end_s;
    }

    rc = select_sats(m, &m->traj[0]);
    if (rc != MIS_OK) {
        return rc;
    }
    next_select_t = sc->reselect_interval_s;
    jammed = meas_is_jammed(0.0, jam_s, jam_e, sc->n_jam);
    rc = emit_sample(m, 0, NULL, m->x0, jammed, 1);
    if (rc != MIS_OK) {
        return rc;
    }

    for (k = 1; k < m->n_samples; ++k) {
        const sim_traj_sample *prev = &m->traj[k - 1], *s = &m->traj[k];
        const double *x;
        igi_ins_sample in;
        int cycle_due, reselect = 0;
        rc = truth_step(&m->tm, prev, s);
        if (rc != TRUTH_OK) {
            return fail_run(m, "truth_step failed", rc);
        }
        x = truth_state(&m->tm);
        rc = mis_designs_fb_step(&m->ds, &m->tm, prev, s, m->err, m->errlen);
        if (rc != MIS_OK) {
            return rc;
        }
        rc = filters_ins(m, prev, s, x, &in);
        if (rc != MIS_OK) {
            return rc;
        }
        jammed = meas_is_jammed(s->t_s, jam_s, jam_e, sc->n_jam);
        cycle_due = s->t_s + MIS_TIME_TOL_S >= next_cycle_t;
        if (cycle_due && s->t_s + MIS_TIME_TOL_S >= next_select_t) {
            reselect = 1;
            rc = select_sats(m, s);
            if (rc != MIS_OK) {
                return rc;
            }
            next_select_t += sc->reselect_interval_s;
        }
        rc = emit_sample(m, k, &in, x, jammed, reselect);
        if (rc == MIS_OK && cycle_due) {
            rc = filters_cycle(m, s, x, jammed);
            next_cycle_t += sc->meas_interval_s;
        }
        if (rc != MIS_OK) {
            return rc;
        }
        if (!m->o->quiet && s->t_s + MIS_TIME_TOL_S >= next_progress) {
            (void)fprintf(stderr, "igi-sim: t = %6.0f s of %.0f s (%3.0f%%)\n", s->t_s, duration,
                          100.0 * s->t_s / duration);
            next_progress += 0.1 * duration;
        }
    }
    return MIS_OK;
}

/* Set up, open the outputs, fly, commit (or abort: nothing written). */
static int run(mission *m)
{
    /* Everything that can reject the scenario happens before any output. */
    int rc = setup(m);
    if (rc == MIS_OK) {
        rc = filters_init(m);
    }
    if (rc == MIS_OK) {
        rc = open_outputs(m);
    }
    if (rc == MIS_OK) {
        register_consumers(m);
        rc = emit_begin(m);
    }
    if (rc == MIS_OK) {
        rc = fly(m);
    }
    if (rc == MIS_OK) {
        rc = emit_end(m);
    }
    if (rc != MIS_OK) {
        out_set_abort(&m->out);
    } else if (out_set_commit(&m->out) != OUT_OK) {
        (void)snprintf(m->err, m->errlen, "%s", m->out.msg);
        rc = MIS_ERR_RUN;
    }
    return rc;
}

int mission_run(const sim_scenario *sc, const mission_opts *o, mission_result *result,
                char *err, size_t errlen)
{
    static char dummy_err[8];
    mission *m;
    int d, rc;
    if (err == NULL || errlen == 0) {
        err = dummy_err;
        errlen = sizeof dummy_err;
    }
    err[0] = '\0';
    if (sc == NULL || o == NULL) {
        (void)snprintf(err, errlen, "mission_run: NULL argument");
        return MIS_ERR_RUN;
    }
    if (o->n_consumers > MIS_MAX_EXTRA_CONSUMERS ||
        (o->n_consumers > 0 && o->consumers == NULL)) {
        (void)snprintf(err, errlen, "mission_run: %lu consumers given, at most %d (a list)",
                       (unsigned long)o->n_consumers, MIS_MAX_EXTRA_CONSUMERS);
        return MIS_ERR_USAGE;
    }
    if ((o->feedback_groups & ~IGI_FB_ALL) != 0u ||
        (o->feedback_groups != 0u && o->dump_inputs_path != NULL)) {
        (void)snprintf(err, errlen, "%s",
                       (o->feedback_groups & ~IGI_FB_ALL) != 0u
                           ? "mission_run: feedback groups outside IGI_FB_ALL"
                           : "--dump-inputs does not go with --feedback: each closed-loop "
                             "design has its own filter inputs");
        return MIS_ERR_USAGE;
    }
    if (o->path != NULL && (o->path->sc != sc || o->path->traj == NULL)) {
        (void)snprintf(err, errlen, "mission_run: the path was not made of this scenario");
        return MIS_ERR_USAGE;
    }
    m = calloc(1, sizeof *m);
    if (m == NULL) {
        (void)snprintf(err, errlen, "out of memory");
        return MIS_ERR_RUN;
    }
    m->sc = sc;
    m->o = o;
    m->err = err;
    m->errlen = errlen;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        m->ds.d[d].on = o->run_design[d] != 0;
    }
    m->ds.fb_on = o->feedback_groups != 0u;
    m->ds.fb_groups = o->feedback_groups;
    m->ds.fb_fault = o->feedback_fault;
    out_set_init(&m->out);
    rc = run(m);
    if (rc == MIS_OK && result != NULL) {
        mis_stats_result(&m->c.stats, &m->info, result);
    }
    if (rc == MIS_OK && !o->quiet) {
        (void)fprintf(stderr, "igi-sim: %zu samples, %zu filter cycles%s%s\n", m->n_samples,
                      m->n_cycles, o->out_dir ? ", outputs in " : "",
                      o->out_dir ? o->out_dir : "");
    }
    mission_path_free(&m->own_path);
    free(m);
    return rc;
}
