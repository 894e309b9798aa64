/*
 * mission_designs.h -- the filter designs a mission drives (igi/filter.h):
 * configured from the scenario, started at the INS-indicated state of t0,
 * fed every INS sample, the 5-s time updates and every measurement, and
 * read back as estimates into the cycle records.  All designs share one
 * scratch area: they are run one call at a time.
 *
 * Every function returns MIS_OK or MIS_ERR_RUN with a one-line message
 * naming the design, the call and (while flying) the time in err.
 */
#ifndef IGI_SIM_MISSION_DESIGNS_H
#define IGI_SIM_MISSION_DESIGNS_H

#include <stddef.h>
#include <stdint.h>

#include "constellation.h"
#include "igi/filter.h"
#include "measurements.h"
#include "mission_feedback.h"
#include "mission_record.h"
#include "rng.h"
#include "scenario.h"

typedef struct mis_design_run {
    int on;
    igi_filter f;
    igi_filter_config cfg;
    size_t n;                 /* filter states */
    igi_filter_estimate est;  /* the last one read */
    mis_meas_res mres[MEAS_PER_EPOCH];  /* the measurements of this cycle */
    size_t n_mres;            /* reset by the time update */
    igi_meas_result baro_res; /* the cycle's baro measurement (has_baro) */
    int has_baro;             /* reset by the time update */
} mis_design_run;

typedef struct mis_designs {
    mis_design_run d[MIS_N_DESIGNS];
    igi_filter_scratch scratch;
    /* closed loop (mission_feedback.h); fb_on = 0: the open loop, c unused */
    int fb_on;
    uint32_t fb_groups;                 /* igi_filter_feedback's groups */
    int fb_fault;                       /* MIS_FB_FAULT_* (tests only) */
    double c[MIS_N_DESIGNS][TS_COUNT];  /* each design's correction: its errors are x - c */
    mis_fb_prop prop;
} mis_designs;

/* 1 when at least one design runs. */
int mis_designs_any(const mis_designs *ds);

/* Configure every design that is on: its default configuration, then the
 * scenario's k1..k3 and sigma_pr, sigma_prr (R = the truth noise, Section
 * 3.5), gate_sigma and lin, and the filter keys it sets (filter.sigma_baro_ft,
 * filter.tilt_q_floor_rad2ps, filter.design_d.*: enum sim_filter_key).  *max_dt_s: the least INS step limit of them
 * (infinite when none runs).  The configuration is checked by the filter's
 * igi_filter_config_check: a field a scenario key set is reported at that
 * key ("FILE:LINE: KEY = VALUE: REASON (filter field FIELD)",
 * MIS_ERR_SCENARIO), any other as the filter's (MIS_ERR_RUN). */
int mis_designs_configure(mis_designs *ds, const sim_scenario *sc, igi_linearization lin,
                          double gate_sigma, double *max_dt_s, char *err, size_t errlen);

/* Initialize every design that is on at nav0. */
int mis_designs_start(mis_designs *ds, const igi_nav_state *nav0, char *err, size_t errlen);

/* One INS sample (at t_s, for messages) to every design.  In the closed
 * loop each design gets its own INS: nav_d (the open-loop INS in double:
 * lat, lon, alt, v east, north, up) minus its correction c; in->dv_enu_fps
 * (the true specific force increment) and the wander angle are shared. */
int mis_designs_ins(mis_designs *ds, const igi_ins_sample *in, const double nav_d[6],
                    double t_s, char *err, size_t errlen);

/* Design d's own INS in the closed loop: nav_d (as for mis_designs_ins)
 * minus its correction c (fb_on = 0: nav_d itself), into own. */
void mis_designs_own_nav(const mis_designs *ds, int d, const double nav_d[6], double own[6]);

/* Closed loop: move every design's c from sample `from` to `to` with the
 * truth model's F (mission_feedback.h); nothing when fb_on = 0. */
int mis_designs_fb_step(mis_designs *ds, const truth_model *tm, const sim_traj_sample *from,
                        const sim_traj_sample *to, char *err, size_t errlen);

/* Closed loop, after the time update: each design's measurements formed
 * from its own INS and receiver (truth x - c) by meas_generate, with the
 * same noise for every design (each from a copy of rng0, the generator as
 * it was before the cycle's open-loop measurements), processed; then
 * then, for a design that takes it (mis_design_takes_baro), the baro
 * measurement: baro_z_ft (the open loop's h_baro - h_INS) with the
 * design's corrections applied to both (its altimeter reading less
 * c_epo + h c_ehsf, its INS altitude less c_dh); then
 * igi_filter_feedback(fb_groups) and the corrections added to c. */
int mis_designs_closed_cycle(mis_designs *ds, const constellation *cons, const meas_cfg *mcfg,
                             const sim_traj_sample *s, const double *x, const int ids[],
                             int jammed, const sim_rng *rng0, double baro_z_ft, char *err,
                             size_t errlen);

/* The time update of every design (its cycle's measurement list emptied). */
int mis_designs_time_update(mis_designs *ds, double t_s, char *err, size_t errlen);

/* One measurement to every design, in the filters' precision; each
 * design's outcome is kept for the cycle's after record (mis_design_rec.mres). */
int mis_designs_measurement(mis_designs *ds, const sim_meas *mz, double t_s, char *err,
                            size_t errlen);

/* The baro measurement z_ft (h_baro - h_INS, ft) to every design that
 * takes it (mis_design_takes_baro), in the filters' precision, after the
 * cycle's GPS measurements (in jamming too); each outcome is kept for the
 * cycle's after record (mis_design_rec.baro). */
int mis_designs_baro(mis_designs *ds, double z_ft, double t_s, char *err, size_t errlen);

/* Every design's estimate into its part of r, with the truth of its states
 * (r->s, r->x, r->baro_ft set by the caller; in the closed loop of x - c,
 * the design's own INS, clock and altimeter errors); est NULL for designs
 * off. */
int mis_designs_estimates(mis_designs *ds, mis_cycle_rec *r, char *err, size_t errlen);

#endif /* IGI_SIM_MISSION_DESIGNS_H */
