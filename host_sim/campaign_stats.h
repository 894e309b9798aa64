/*
 * campaign_stats.h -- the sums of a campaign block (docs/campaign.md, the
 * block format of igi-campaign-block): a mission consumer that gathers one
 * run's per-cycle figures into a run buffer, and the block that adds a run's
 * buffer to its sums only when the caller says the run finished ok, in the
 * order the runs are given (seed order), so that a block of seeds 1..3 holds
 * bit for bit the sums of the blocks of 1, 2 and 3 added in that order.
 *
 * Per after-update row of each 5-s filter cycle (the cycle axis, K rows)
 * and design D (n_D filter states; err = estimate - truth in the filter's
 * API units, mis_design_rec.tv; var = sigma^2 of the estimate):
 *   D.sum_err, D.sum_err2, D.sum_var, D.sum_nees1 = err^2 / var  [K][n_D];
 *   D.sum_nees_group [K][n_groups(D)]: e_g^T P_gg^-1 e_g of each state
 *     group g of the design (camp_groups: position, velocity, attitude,
 *     clock, altimeter, and for design D accelerometer) from the
 *     covariance block of igi_filter_get_covariance (Cholesky of the block
 *     scaled to unit diagonal; a block that is not positive definite fails
 *     the run);
 *   D.sum_nis_pr, D.n_pr, D.sum_nis_prr, D.n_prr, D.sum_nis_baro, D.n_baro
 *     [K]: residual^2 / innov_var of every accepted pseudo-range /
 *     range-rate / baro altitude of the cycle, and their count (baro: 0
 *     for a design the host feeds none);
 *   none.sum_err, none.sum_err2 [K][CAMP_N_NONE]: the unaided INS's dlon,
 *     dlat, dh, dve, dvn, dvz (truth states 1-6).
 * Not summed, from the first ok run (they do not depend on the seed):
 *   cycle_t_s, cycle_jammed (0/1), cycle_ft_per_rad_e / _n [K]
 *   (mis_pos_ft_factors on the true path).
 * Per run, one row of camp_block.n_fields figures (camp_block_field_name):
 * the ones summary.json reports for that seed (mission_stats.h), plus the
 * altimeter state's truth at the end of jamming and the truth at the first
 * jamming cycle; NaN where the run has no jamming window, and in the row
 * of a failed run.
 */
#ifndef IGI_SIM_CAMPAIGN_STATS_H
#define IGI_SIM_CAMPAIGN_STATS_H

#include <stddef.h>
#include <stdint.h>

#include "mission.h"
#include "mission_record.h"
#include "mission_stats.h"

/* Return codes (besides MIS_OK). */
#define CAMP_ERR_ARG (-10)    /* a bad configuration (NULL, no design, count 0) */
#define CAMP_ERR_NOMEM (-11)  /* out of memory */

/* NEES groups: position, velocity, attitude, clock, altimeter (D's: e_po,
 * e_hsf, c_sp); design D also accelerometer (ab_x, ab_y). */
#define CAMP_MAX_GROUPS 6
#define CAMP_MAX_GROUP_DIM 3
#define CAMP_N_NONE 6         /* dlon, dlat, dh, dve, dvn, dvz */

/* Per-design figures of a run's row, in this order after "seed". */
#define CAMP_N_DESIGN_FIELDS 11
/* none.jam_peak_abs_dh_ft, none.jam_peak_abs_dvz_fps, onset.alt_ft,
 * onset.e_po_ft, onset.e_hsf */
#define CAMP_N_TAIL_FIELDS 5
#define CAMP_MAX_FIELDS (1 + MIS_N_DESIGNS * CAMP_N_DESIGN_FIELDS + CAMP_N_TAIL_FIELDS)

/* One design's arrays inside a buffer (offsets in doubles; sums). */
typedef struct camp_design_layout {
    size_t n;                             /* filter states */
    size_t err, err2, var, nees1;         /* [K_max][n] */
    size_t n_groups;                      /* camp_groups of the design */
    size_t nees_group;                    /* [K_max][n_groups] */
    size_t nis_pr, n_pr, nis_prr, n_prr;  /* [K_max] */
    size_t nis_baro, n_baro;              /* [K_max] */
} camp_design_layout;

/* The layout of a buffer: the cycle arrays, then the sums. */
typedef struct camp_layout {
    size_t k_max;                         /* rows allocated */
    size_t t, jammed, fe, fn;             /* [K_max], not summed */
    size_t sums;                          /* first summed double */
    camp_design_layout d[MIS_N_DESIGNS];
    size_t none_err, none_err2;           /* [K_max][CAMP_N_NONE] */
    size_t total;                         /* doubles in a buffer */
} camp_layout;

/* One run of a block (status; the error message is owned, NULL when ok). */
typedef struct camp_run_status {
    uint64_t seed;
    int ok;
    char *error;
} camp_run_status;

typedef struct camp_block {
    int design_on[MIS_N_DESIGNS];
    camp_layout lay;
    size_t k;                             /* cycles of the ok runs (0 until one) */
    double *sum;                          /* the block's buffer (lay.total) */
    double *run;                          /* the current run's buffer */
    size_t run_k;                         /* cycles of the current run so far */
    int run_have_onset;
    int run_have_end_true[MIS_N_DESIGNS];
    double run_end_true[MIS_N_DESIGNS];   /* altimeter state truth, last jam row */
    mis_stats stats;                      /* the current run's summary figures */
    mis_consumer stats_c;
    double onset[3];                      /* alt_ft, e_po_ft, e_hsf */
    double j0, j1;                        /* jamming window (NaN: none) */
    size_t n_fields;
    const char *field[CAMP_MAX_FIELDS];   /* names (static, or in field_buf) */
    char field_buf[MIS_N_DESIGNS][CAMP_N_DESIGN_FIELDS][32];
    size_t n_runs_max, n_runs, n_ok;
    camp_run_status *runs;                /* [n_runs_max] */
    double *rows;                         /* [n_runs_max][n_fields] */
} camp_block;

/* The NEES groups of design id (the block header's "groups"; also the
 * covariance analysis's): their number (0 for an unknown design), and for
 * each group g below it its name, first filter state and dimension (the
 * states first .. first + dim - 1; every dim <= CAMP_MAX_GROUP_DIM).
 * Any of name, first, dim may be NULL. */
size_t camp_groups(igi_design id, const char *name[CAMP_MAX_GROUPS],
                   size_t first[CAMP_MAX_GROUPS], size_t dim[CAMP_MAX_GROUPS]);

/* Set b up for up to n_runs runs of the designs on (at least one), with
 * k_max cycle rows at most (camp_cycles_max).  Returns MIS_OK,
 * CAMP_ERR_ARG or CAMP_ERR_NOMEM (b then holds nothing to free). */
int camp_block_init(camp_block *b, const int design_on[MIS_N_DESIGNS], size_t k_max,
                    size_t n_runs);

/* Release b's memory (b may be NULL; a freed block can be freed again). */
void camp_block_free(camp_block *b);

/* Upper bound of the 5-s cycles a run of path can fly (0: no path). */
size_t camp_cycles_max(const mission_path *p, double meas_interval_s);

/* Bind c to b: it fills the current run's buffer and row, from begin to
 * end (the callbacks return MIS_OK, or MIS_ERR_RUN with a message when a
 * group's covariance block is not positive definite, the filter refuses
 * igi_filter_get_covariance, or the run has more cycles than k_max). */
void camp_block_consumer(camp_block *b, mis_consumer *c);

/* Close the current run of seed: ok (1) adds its buffer to the sums and
 * keeps its row (the first ok run sets the cycle arrays and K; a later one
 * with another K is recorded failed); otherwise it is recorded failed with
 * message msg (copied; NULL: "failed") and adds nothing.  Returns MIS_OK,
 * CAMP_ERR_ARG (more runs than n_runs) or CAMP_ERR_NOMEM. */
int camp_block_end_run(camp_block *b, uint64_t seed, int ok, const char *msg);

/* Run figure f of the current layout, NULL past n_fields. */
const char *camp_block_field_name(const camp_block *b, size_t f);

#endif /* IGI_SIM_CAMPAIGN_STATS_H */
