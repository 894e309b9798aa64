/*
 * cov_q1_stub.h -- the truth-side interfaces the covariance engine uses
 * (the linear truth step, the initial-value decomposition, the measurement
 * sensitivity, the filter-truth matrix and the budget's sources), declared
 * as the covariance work's shared contract states them.  Their real
 * implementations are host_sim/truth_linear.h, meas_linear.h and sources.h;
 * until those land this header and cov_q1_stub.c stand in for them
 * (cov_q1_stub.c computes the step by probing truth_step on a truth model).
 * At the merge this header becomes the three includes and the stub source
 * goes.
 *
 * Status codes: 0 ok, -1 a bad argument (NULL, index out of range) or a
 * module refusing (message in err where there is one).
 */
#ifndef IGI_SIM_COV_Q1_STUB_H
#define IGI_SIM_COV_Q1_STUB_H

#include <stddef.h>

#include "constellation.h"
#include "igi/filter.h"
#include "rng.h"
#include "scenario.h"
#include "sim_types.h"
#include "truth_model.h"

#define TL_MAX_NOISE 64

/* One trajectory step k -> k+1: x_{k+1} = phi x_k + gamma xi_k + u. */
typedef struct tl_step {
    double phi[TS_COUNT][TS_COUNT];
    double gamma[TS_COUNT][TL_MAX_NOISE];  /* columns: the step's N(0,1) draws in truth_step order */
    double u[TS_COUNT];                    /* deterministic input (prescribed tables) */
    int n_noise;
} tl_step;

/* The linearization context (stub: two truth models, noise off and on, and
 * the inverse of the fixed probe draws). */
typedef struct tl_ctx {
    const sim_scenario *sc;
    const sim_traj_sample *traj;
    size_t n_samples;
    truth_model tm_off;                  /* noise off: phi, u */
    truth_model tm_on;                   /* noise on: gamma */
    int n_noise;
    int noise_state[TL_MAX_NOISE];
    sim_rng probe_rng[TL_MAX_NOISE];     /* the probes' generators */
    double w_inv[TL_MAX_NOISE][TL_MAX_NOISE];  /* inverse of their draws */
    double m0[TS_COUNT];
    double M[TS_COUNT][TS_COUNT];
    int n_drawn;
    int drawn_state[TS_COUNT];
} tl_ctx;

/* Sources and parameters as mission.c sets them up.  0 or -1 (err). */
int tl_init(tl_ctx *c, const sim_scenario *sc, const sim_traj_sample *traj, size_t n_samples,
            char *err, size_t errlen);
/* The step k -> k + 1 (k + 1 < n_samples).  0 or -1. */
int tl_step_at(tl_ctx *c, size_t k, tl_step *out);
/* x_0 = m0 + M d, d ~ N(0, I): columns 0 .. n_drawn - 1 of M belong to
 * the drawn states drawn_state[0 .. n_drawn - 1].  0 or -1. */
int tl_initial(const tl_ctx *c, double m0[TS_COUNT], double M[TS_COUNT][TS_COUNT],
               int *n_drawn, int drawn_state[TS_COUNT]);
void tl_free(tl_ctx *c);
/* The source state of noise column j of every step (-1 out of range). */
int tl_noise_state(const tl_ctx *c, int j);

/* Rows of H_t (z = H_t x) of the pseudo-range and range-rate of satellite
 * sat_id at the true sample s.  0 or -1. */
int ml_rows(const constellation *c, const sim_traj_sample *s, int sat_id,
            double h_pr[TS_COUNT], double h_rr[TS_COUNT]);
/* tv = T x, the truth of design d's (MIS_DESIGN_*) filter states at s.
 * 0 or -1. */
int ml_filter_truth_matrix(int d, const sim_traj_sample *s,
                           double T[IGI_FILTER_MAX_STATES][TS_COUNT]);

/* The budget's sources (Table 2-5 groups). */
typedef enum src_kind { SRC_K_INITIAL = 0, SRC_K_NOISE = 1, SRC_K_MEAS = 2 } src_kind;
typedef struct budget_source {
    char name[32];
    char group[32];
    src_kind kind;
    int state;       /* truth state (-1: pr noise, -2: rr noise) */
} budget_source;
/* Every initial value drawn (state order), every noise source (noise
 * column order), then "pr noise", "rr noise".  Returns the count (at most
 * cap written). */
size_t budget_sources(const tl_ctx *c, budget_source out[], size_t cap);

#endif /* IGI_SIM_COV_Q1_STUB_H */
