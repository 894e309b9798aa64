/*
 * truth_linear.h -- the truth model of igi-sim as a linear system, for the
 * covariance analysis (docs/covariance.md, docs/truth_model.md "Linear form
 * for the covariance analysis").
 *
 * Along the scenario's trajectory, igi-sim's truth state (54 states, Table
 * 2-1, enum sim_truth_state) moves from sample k to k+1 as
 *     x_{k+1} = Phi_k x_k + Gamma_k xi_k + u_k
 * with xi_k the step's N(0,1) draws (random-walk sources, the clock phase,
 * Markov sources: the draws truth_step makes, in its order) and u_k the
 * deterministic input of the prescribed (table) sources.  The initial state
 * of a run is x_0 = m0 + M d, d ~ N(0, I) the run's standard-normal draws of
 * the drawn initial values (state order), m0 the values that are not drawn.
 * The model is set up exactly as igi-sim's run (mission.c): the scenario's
 * sources and loop gains, noise on, x0 under the scenario's rules
 * (scenario_initial_state, Eqs. 2-15..2-18), prescribed sources at their
 * table value at t0.
 *
 * Phi_k, Gamma_k, u_k come from truth_step_linear (truth_model.h): the
 * step's own functions applied to one input column at a time, so that
 * Phi_k x + Gamma_k xi + u_k equals truth_step's result to rounding.
 *
 * Sparsity: only the "dynamic" rows (tl_dynamic_rows: the navigation block,
 * states 1-9 and 11, and the clock's tu and bu unless prescribed) have
 * off-diagonal entries in Phi or more than one entry in Gamma.  Every other
 * row i is Phi[i][j] = 0 for j != i (Phi[i][i]: 1 for constants and random
 * walks, the Markov factor, 0 for a table), and its Gamma row is 0 but in the
 * column of its own draw (if any).
 *
 * Status codes: TL_OK 0; TL_ERR_ARG -1 (NULL argument, fewer than two
 * samples, a scenario or a sample the truth model refuses); TL_ERR_RANGE -2
 * (k outside 0..n_samples-2, j outside 0..n_noise-1).
 *
 * tl_ctx is large (~90 kB, a truth_model and M): keep it static or on the
 * heap.
 */
#ifndef IGI_SIM_TRUTH_LINEAR_H
#define IGI_SIM_TRUTH_LINEAR_H

#include <stddef.h>

#include "scenario.h"
#include "sim_types.h"
#include "truth_model.h"

#define TL_OK 0
#define TL_ERR_ARG (-1)
#define TL_ERR_RANGE (-2)

/* Room for the N(0,1) draws of a step (truth_step takes one per random walk
 * and one per Markov source: at most TS_COUNT - 10 = 44). */
#define TL_MAX_NOISE 64

/* One trajectory step k -> k+1. */
typedef struct tl_step {
    double phi[TS_COUNT][TS_COUNT];         /* dx_{k+1,i} / dx_{k,j} */
    double gamma[TS_COUNT][TL_MAX_NOISE];   /* columns: the step's N(0,1) draws in
                                               truth_step order; columns n_noise.. are 0 */
    double u[TS_COUNT];                     /* deterministic input (prescribed tables) */
    int n_noise;
} tl_step;

/* The context: the model set up as igi-sim sets it up, the flight path
 * (the caller's, not copied: it must outlive the context), the initial
 * decomposition and the structure of the steps. */
typedef struct tl_ctx {
    truth_model tm;                 /* sources and parameters as mission.c's setup */
    const sim_scenario *sc;
    const sim_traj_sample *traj;
    size_t n_samples;
    double m0[TS_COUNT];            /* x0 with every drawn value 0 */
    double M[TS_COUNT][TS_COUNT];   /* columns 0..n_drawn-1: dx0 / dd_j */
    int n_drawn;
    int drawn_state[TS_COUNT];      /* the state of each drawn value, state order */
    int n_noise;
    int noise_state[TL_MAX_NOISE];  /* the source state of each draw of a step */
    int n_dyn;
    int dyn_rows[TS_COUNT];         /* the dynamic rows, increasing */
} tl_ctx;

/* Set c up for scenario sc flown along traj[0..n_samples-1] (the scenario's
 * trajectory, e.g. mission_path_make's): sources and loop gains as igi-sim
 * takes them from sc, m0 and M from scenario_initial_state.  sc and traj must
 * outlive c.  On error err holds a one-line message (errlen > 0) and c holds
 * nothing to free.  Returns TL_OK or TL_ERR_ARG (NULL, n_samples < 2, the
 * truth model refusing the scenario's sources or traj[0]). */
int tl_init(tl_ctx *c, const sim_scenario *sc, const sim_traj_sample *traj, size_t n_samples,
            char *err, size_t errlen);

/* Phi, Gamma, u of the step from traj[k] to traj[k+1] into *out.
 * Returns TL_OK, TL_ERR_ARG (NULL; a sample the truth model refuses: not
 * finite, or traj[k+1] not later than traj[k]) or TL_ERR_RANGE
 * (k + 1 >= n_samples). */
int tl_step_at(tl_ctx *c, size_t k, tl_step *out);

/* The initial state as x0 = m0 + M d: m0 (TS_COUNT), M (columns
 * 0..*n_drawn-1 of the drawn values, in state order; the other columns 0),
 * *n_drawn and drawn_state[0..*n_drawn-1] (the state each column draws).
 * d_j is the run's j-th standard-normal draw of the initial values (mission.c
 * draws sigma0 * N(0,1) for each drawn state in state order); M's column j is
 * sigma0 of that state pushed through Eqs. 2-15..2-18 as the scenario's
 * rules apply them; prescribed states are their table value at t0 (rows of M
 * 0).  Any output but c may be NULL.  Returns TL_OK or TL_ERR_ARG (c NULL). */
int tl_initial(const tl_ctx *c, double m0[TS_COUNT], double M[TS_COUNT][TS_COUNT],
               int *n_drawn, int drawn_state[TS_COUNT]);

/* The source state whose draw is noise column j of a step, or TL_ERR_RANGE
 * (j outside 0..n_noise-1), TL_ERR_ARG (c NULL). */
int tl_noise_state(const tl_ctx *c, int j);

/* The dynamic rows (see the top of this file) into rows[0..n-1], increasing;
 * returns n (12 for the report's sources), or TL_ERR_ARG (NULL). */
int tl_dynamic_rows(const tl_ctx *c, int rows[TS_COUNT]);

/* Release c (c may be NULL); it holds no allocation after tl_init, so this
 * only clears it. */
void tl_free(tl_ctx *c);

#endif /* IGI_SIM_TRUTH_LINEAR_H */
