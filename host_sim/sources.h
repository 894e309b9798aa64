/*
 * sources.h -- the error sources of the covariance analysis's budget
 * (docs/covariance.md), in the order of its per-source columns, with the
 * report's grouping (Table 2-5):
 *   1. each drawn initial value (kind SRC_K_INITIAL), in the order of the
 *      columns of tl_initial's M (state order);
 *   2. each driving noise of a step (SRC_K_NOISE), in the order of the
 *      columns of tl_step's gamma (truth_step's draws);
 *   3. the pseudo-range noise, the range-rate noise and the baro altitude
 *      measurement's noise (SRC_K_MEAS; the last reaches design D alone, the
 *      only design the host feeds the baro measurement).
 * Names: the scenario's state names (docs/scenario.md), with " (initial)" or
 * " (noise)" appended when the state has both a drawn initial value and a
 * driving noise; "pr noise", "rr noise", "baro noise".
 * Groups: "initial navigation" (dlon .. eps_z, da_hat), "gyro" (DXf .. ZGy),
 * "accelerometer" (ABx .. ZAy), "gravity" (dge, dgn, dgz),
 * "altimeter e_po", "altimeter e_hsf", "altimeter c_sp", "altimeter tau_b",
 * "clock" (tu, bu, aging, tru), "measurement noise".
 */
#ifndef IGI_SIM_SOURCES_H
#define IGI_SIM_SOURCES_H

#include <stddef.h>

#include "truth_linear.h"

typedef enum src_kind { SRC_K_INITIAL = 0, SRC_K_NOISE = 1, SRC_K_MEAS = 2 } src_kind;

/* Group names, as budget_source.group spells them. */
#define SRC_N_GROUPS 10

typedef struct budget_source {
    char name[32];
    char group[32];
    src_kind kind;
    int state;          /* truth state (enum sim_truth_state); -1 for SRC_K_MEAS */
} budget_source;

/* The budget's sources of c into out[0 .. min(n, cap) - 1], n the number
 * returned (n_drawn + n_noise + 3); out may be NULL when cap is 0 (to ask
 * for n).  Returns 0 when c is NULL. */
size_t budget_sources(const tl_ctx *c, budget_source out[], size_t cap);

/* The group of truth state i ("gyro", ...), or NULL outside 0..TS_COUNT-1. */
const char *budget_state_group(int i);

/* The i-th of the SRC_N_GROUPS group names in the report's order (the
 * order above), NULL outside 0..SRC_N_GROUPS-1. */
const char *budget_group_name(int i);

#endif /* IGI_SIM_SOURCES_H */
