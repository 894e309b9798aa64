/*
 * mission.h -- one run of the simulator: the true flight path drives the
 * 54-state truth model; the INS-indicated navigation state (truth + INS
 * errors) and the GPS measurement differences feed zero or more filter
 * designs (A, B, C) on the same truth realization; the outputs of
 * docs/results.md are written all-or-nothing under the output directory
 * by the consumers of the run's records (mission_record.h).
 *
 * Return codes: MIS_OK 0; MIS_ERR_SCENARIO -1 (the scenario cannot be flown:
 * e.g. fewer than four satellites visible at the start; message formatted
 * by scenario_format_error, exit status 2); MIS_ERR_RUN -2 (a module failed
 * during the run, or an output could not be written; exit status 1);
 * MIS_ERR_USAGE -3 (more than MIS_MAX_EXTRA_CONSUMERS consumers, or
 * n_consumers > 0 with consumers NULL; a path made of another scenario; feedback_groups outside IGI_FB_ALL,
 * or with dump_inputs_path (each closed-loop design has its own inputs,
 * the stream holds one set); an output path is unusable, found before the run: two
 * outputs name the same file, e.g. --dump-inputs DIR/summary.json with
 * --out DIR; an output is the scenario file; a directory, or a directory
 * that cannot be made or written; exit status 2).
 * Scenario errors include a flight that leaves the navigation filter's
 * accepted ranges (IGI_FILTER_MAX_ABS_LAT_RAD, IGI_FILTER_MAX_ABS_ANGLE_RAD,
 * IGI_FILTER_MIN/MAX_ALT_FT, the INS step max_dt_s of igi/filter.h) while a
 * filter design runs: checked on the whole trajectory before the run and on
 * the INS-indicated state as it is fed, reported "FILE:LINE: field
 * 'maneuvers[i]'" (the maneuver being flown) or 'trajectory.rate_hz'.
 * A consumer's callback failing (any code but MIS_OK, its message in err,
 * or one naming the callback when it left none) fails the run with
 * MIS_ERR_RUN.
 * On any error nothing is written under out_dir (nor to the dump files).
 */
#ifndef IGI_SIM_MISSION_H
#define IGI_SIM_MISSION_H

#include <stddef.h>
#include <stdint.h>

#include "constellation.h"
#include "scenario.h"
#include "sim_types.h"

#define MIS_OK 0
#define MIS_ERR_SCENARIO (-1)
#define MIS_ERR_RUN (-2)
#define MIS_ERR_USAGE (-3)

/* A consumer of the mission's records (mission_record.h). */
struct mis_consumer;

/* Consumers a caller may add to igi-sim's own (campaigns, analyses, tests). */
#define MIS_MAX_EXTRA_CONSUMERS 8

/* What a run needs of the scenario that does not depend on the seed: the
 * flight path (every trajectory sample, and the maneuver in force at each
 * sample's step, for messages), the GPS constellation, and whether the path
 * passed the pre-run check against the filter's accepted ranges for a given
 * INS step limit.  Made once by mission_path_make and given to many runs
 * (mission_opts.path) that fly the same scenario with different seeds:
 * their results are those of runs that make it themselves, bit for bit. */
typedef struct mission_path {
    const sim_scenario *sc;     /* the scenario it was made of */
    sim_traj_sample *traj;
    size_t *traj_man;
    size_t n_samples;
    constellation cons;
    int flight_checked;         /* 1: mis_check_flight passed with checked_max_dt_s */
    double checked_max_dt_s;
} mission_path;

/* Designs a run may drive; MIS_DESIGN_NONE is the INS alone (always run). */
enum mission_design {
    MIS_DESIGN_A = 0, MIS_DESIGN_B, MIS_DESIGN_C,
    MIS_DESIGN_D,     /* igi's design (docs/design_d.md), not the report's */
    MIS_N_DESIGNS
};

typedef struct mission_opts {
    int run_design[MIS_N_DESIGNS];  /* 1: run this filter design */
    int has_seed;                   /* 1: seed overrides the scenario's */
    uint64_t seed;
    int has_linearization;          /* 1: overrides the scenario's */
    igi_linearization linearization;
    int has_gate;                   /* 1: overrides the scenario's gate */
    double gate_sigma;              /* 0 = off */
    const char *out_dir;            /* NULL: compute only, write nothing (bench) */
    const char *dump_inputs_path;   /* NULL: no filter input stream */
    const char *dump_truth_path;    /* NULL: no 54-state history */
    int quiet;                      /* 0: progress on stderr */
    uint32_t feedback_groups;       /* IGI_FB_* bits fed back after each cycle's
                                       measurements (docs/feedback.md); 0: open loop.
                                       The cycle records' meas stay the open loop's. */
    int feedback_fault;             /* MIS_FB_FAULT_* (mission_feedback.h): tests only */
    const struct mis_consumer *consumers; /* more consumers, called after igi-sim's */
    size_t n_consumers;             /* own (statistics, outputs); <= MIS_MAX_EXTRA_CONSUMERS */
    mission_path *path;             /* NULL: the run makes its own; else made by
                                       mission_path_make of the run's scenario
                                       (the run records its flight check in it) */
} mission_opts;

/* Figures of one run (also written to summary.json), for the bench and
 * tests that call mission_run directly. */
typedef struct mission_result {
    double dh0_ft, da0_fps2;                 /* truth at t = 0 (Eqs. 2-17, 2-18) */
    double none_jam_peak_abs_dh_ft, none_jam_peak_abs_dvz_fps;
    double jam_peak_abs_dh_ft[MIS_N_DESIGNS];
    double jam_peak_abs_dvz_fps[MIS_N_DESIGNS];
    double prejam_mean_north_ft[MIS_N_DESIGNS];
    long rejected[MIS_N_DESIGNS];
    size_t n_cycles;                         /* 5-s filter cycles flown */
    size_t n_samples;                        /* trajectory samples */
} mission_result;

/* Make p of sc (sc must outlive p): the trajectory and the constellation,
 * with the errors a run would report for them (MIS_ERR_SCENARIO: the
 * scenario's "FILE:LINE" message; MIS_ERR_RUN: out of memory, a module
 * refusing).  On error p holds nothing to free.  Returns MIS_OK,
 * MIS_ERR_SCENARIO or MIS_ERR_RUN. */
int mission_path_make(mission_path *p, const sim_scenario *sc, char *err, size_t errlen);

/* Release what mission_path_make allocated (p may be NULL). */
void mission_path_free(mission_path *p);

/* Options with every design off, nothing overridden, no outputs. */
void mission_default_opts(mission_opts *o);

/* Fly the scenario.  result may be NULL.  err receives a one-line message
 * on failure.  Returns MIS_OK, MIS_ERR_SCENARIO, MIS_ERR_RUN or
 * MIS_ERR_USAGE. */
int mission_run(const sim_scenario *sc, const mission_opts *o, mission_result *result,
                char *err, size_t errlen);

#endif /* IGI_SIM_MISSION_H */
