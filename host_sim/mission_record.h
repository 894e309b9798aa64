/*
 * mission_record.h -- what the mission loop (mission.c) hands to its
 * consumers: one record per trajectory sample, two per filter cycle (before
 * and after the measurement update), and the run's fixed facts at the
 * beginning and the end.  A consumer (statistics, a CSV or JSON writer, the
 * filter input stream, later campaigns or covariance analysis) is a context
 * and up to four callbacks; the loop calls every registered consumer in
 * order and knows nothing of what they do with the records.
 *
 * Order of calls: begin; then for each trajectory sample k: sample (after
 * the INS-indicated state was fed to the filters and the satellites were
 * reselected, if due), and, when a filter cycle falls on that sample,
 * cycle (before), cycle (after); then end.  Records point into the loop's
 * own data: valid only during the call.
 *
 * Callbacks return MIS_OK, or MIS_ERR_RUN with a message in err (the run
 * then fails and nothing is written); a NULL callback is skipped.
 */
#ifndef IGI_SIM_MISSION_RECORD_H
#define IGI_SIM_MISSION_RECORD_H

#include <stddef.h>
#include <stdint.h>

#include "igi/filter.h"
#include "measurements.h"
#include "mission.h"
#include "scenario.h"
#include "sim_types.h"
#include "truth_model.h"

/* Tolerance of a sample time compared with a schedule or window time (the
 * filter cycles, the reselections, the statistics' windows): the loop's and
 * the consumers' one value. */
#define MIS_TIME_TOL_S 1.0e-6

/* Satellites in a selection: constellation_select picks the set of four
 * (its ids_out[4]), the fewest that fix position and clock. */
#define MIS_N_SATS 4

/* Facts of the run (begin: all but n_cycles; end: all). */
typedef struct mis_run_info {
    const sim_scenario *sc;
    uint64_t seed;
    igi_linearization lin;
    double gate_sigma;
    int design_on[MIS_N_DESIGNS];
    size_t n_states[MIS_N_DESIGNS];      /* filter states of each design run */
    const sim_traj_sample *traj;         /* the whole flight path */
    size_t n_samples;
    size_t n_cycles;                     /* 5-s filter cycles flown (end only) */
    const double *x0;                    /* truth at t0 [TS_COUNT] */
    const igi_nav_state *nav0;           /* INS-indicated state at t0 (init record) */
    double t0_s;                         /* t0, the stream's seconds (nav0->t_us its tag) */
    double jam_start_s, jam_end_s;       /* the statistics' jamming window (NaN: none) */
} mis_run_info;

/* One trajectory sample. */
typedef struct mis_sample_rec {
    size_t k;                            /* sample index */
    const sim_traj_sample *s;
    const double *x;                     /* truth state [TS_COUNT] */
    const igi_ins_sample *ins;           /* as fed to the filters; NULL at k = 0 */
    truth_baro_parts baro;               /* the baro altimeter error (Eq. 2-6) */
    int jammed;
    double gdop;                         /* of the satellites in use */
    int reselected;                      /* 1: sat_ids were chosen at this sample */
    const int *sat_ids;                  /* [MIS_N_SATS] in use */
} mis_sample_rec;

/* One measurement as a design processed it (after records). */
typedef struct mis_meas_res {
    meas_type type;                      /* MEAS_PR or MEAS_RR */
    igi_meas_result res;                 /* the filter's outcome (accepted, residual,
                                            innov_var, ...) */
} mis_meas_res;

/* One design's part of a cycle record. */
typedef struct mis_design_rec {
    const igi_filter_estimate *est;      /* NULL: design not run */
    const igi_filter *filter;            /* the design's filter, to read more of it
                                            (igi_filter_get_covariance); not to change */
    size_t n;                            /* filter states */
    double tv[IGI_FILTER_MAX_STATES];    /* truth of each filter state (API units) */
    double extra;                        /* altimeter truth with every baro term (B, C) */
    const mis_meas_res *mres;            /* after: the cycle's measurements as this
                                            design processed them, in order */
    size_t n_mres;                       /* 0 before, and when jammed */
    const igi_meas_result *baro;         /* after: the cycle's baro measurement as this
                                            design processed it (igi_filter_baro_altitude,
                                            after the GPS ones, in jamming too); NULL
                                            before, and for designs that take none */
} mis_design_rec;

/* One filter cycle, before (after = 0: time update done) or after (1) the
 * measurement update. */
typedef struct mis_cycle_rec {
    int after;
    const sim_traj_sample *s;
    const double *x;                     /* truth state [TS_COUNT] */
    double baro_ft;                      /* total baro altimeter error */
    int jammed;
    double gdop;
    mis_design_rec d[MIS_N_DESIGNS];
    const sim_meas *meas;                /* after: the measurements processed */
    size_t n_meas;                       /* 0 before, and when jammed */
    int has_baro;                        /* after: 1 when a design took the baro
                                            measurement baro_z_ft this cycle */
    double baro_z_ft;                    /* h_baro - h_INS (open loop), ft */
} mis_cycle_rec;

typedef struct mis_consumer {
    void *ctx;
    int (*begin)(void *ctx, const mis_run_info *info, char *err, size_t errlen);
    int (*sample)(void *ctx, const mis_sample_rec *r, char *err, size_t errlen);
    int (*cycle)(void *ctx, const mis_cycle_rec *r, char *err, size_t errlen);
    int (*end)(void *ctx, const mis_run_info *info, char *err, size_t errlen);
} mis_consumer;

/* "A", "B", "C", "D"; the firmware's design id of d. */
const char *mis_design_letter(int d);
igi_design mis_design_id(int d);

/* 1 when design d takes the baro measurement (igi_filter_baro_altitude):
 * D only; A, B, C fly as the report's, on GPS alone. */
int mis_design_takes_baro(int d);

/* 1 when a design that is on (on[MIS_N_DESIGNS]) takes it. */
int mis_designs_take_baro(const int on[MIS_N_DESIGNS]);

/* East/north feet per radian of longitude/latitude error at sample s. */
void mis_pos_ft_factors(const sim_traj_sample *s, double *east_per_rad,
                        double *north_per_rad);

/* Truth of every filter state of design d at sample s (docs/results.md),
 * in the filter's API units; *extra is the altimeter state's truth with the
 * remaining baro terms (B: + c_sp v^2 - tau_b vz, Eq. 4-3 "better
 * definition"; C: the total dhb / h), NaN for A and D.  D's c_sp: the
 * truth's c_sp (Eq. 2-6, state TS_CSP); its ab_x, ab_y:
 * ABx + ASFx fx - XAy fz + XAz fy and ABy + ASFy fy + YAx fz - YAz fx
 * (Eq. 2-5), f the sample's platform-frame specific force. */
void mis_filter_truth(int d, const sim_traj_sample *s, const double *x, double baro_ft,
                      double tv[IGI_FILTER_MAX_STATES], double *extra);

#endif /* IGI_SIM_MISSION_RECORD_H */
