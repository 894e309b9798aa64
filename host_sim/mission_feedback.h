/*
 * mission_feedback.h -- igi-sim's closed loop (--feedback, docs/feedback.md):
 * the corrections a design's filter handed out by igi_filter_feedback, kept
 * as a vector c in the 54-state truth model's state space, so that the
 * design's INS, receiver clock and altimeter errors are x - c (x the truth
 * model's state: the free INS of the open loop).
 *
 * Between samples c moves with the truth model's own F (truth_fill_F: the
 * same Tables 2-2a..e the truth integrates, evaluated on the true
 * trajectory, no noise) in the rows that are the INS's and the clock's
 * dynamics (navigation states 1-9, dahat, the clock phase); a correction of
 * an error source (clock frequency, altimeter bias and scale factor) is a
 * constant the caller holds, so those entries of c do not move.
 *
 * Mapping (filter state -> truth state, docs/feedback.md "igi-sim"):
 *   dlat, dlon, dh, dve, dvn, dvz, eps_e, eps_n, eps_z -> states 2, 1, 3..9
 *   (the same definitions: INS-indicated minus true, platform tilt E-N-U);
 *   dtu -> 12 (phase); dtru -> 13 (the frequency bias: constant, whereas
 *   state 52 is a Markov process); A, D e_po -> 47, A, D e_hsf -> 10;
 *   B e_bh (a bias) -> 47; C e_seff (a scale factor) -> 10; D's c_sp, ab_x,
 *   ab_y are never fed back (the INS takes no airspeed correction of its
 *   altimeter and no accelerometer compensation).
 */
#ifndef IGI_SIM_MISSION_FEEDBACK_H
#define IGI_SIM_MISSION_FEEDBACK_H

#include "igi/filter.h"
#include "sim_types.h"
#include "truth_model.h"

/* Test hook of the negative control (mis_fb_add): never set by igi-sim. */
#define MIS_FB_FAULT_NONE 0
#define MIS_FB_FAULT_SIGN 1       /* the correction added to c with the wrong sign */
#define MIS_FB_FAULT_SWAP_EPS 2   /* eps_e and eps_n exchanged in the mapping */
#define MIS_FB_FAULT_SEFF_BIAS 3  /* C's e_seff taken as a bias (ft) into state 47 */

/* Propagation scratch: F at the step's two samples. */
typedef struct mis_fb_prop {
    double f0[TS_COUNT * TS_COUNT];
    double f1[TS_COUNT * TS_COUNT];
    int f0_valid;                 /* f0 is F at the last step's end sample */
} mis_fb_prop;

/* Add igi_filter_feedback's corrections fb of design d (MIS_DESIGN_A..D)
 * to c (truth state order), with the mapping above. */
void mis_fb_add(double c[TS_COUNT], int d, const igi_feedback *fb, int fault);

/* Propagate the n vectors c[i] (each TS_COUNT) from sample `from` to `to`
 * by classical RK4 with F linear in time between the two (as the truth
 * model's navigation block).  Returns TRUTH_OK or truth_fill_F's
 * TRUTH_ERR_ARG. */
int mis_fb_propagate(mis_fb_prop *pr, const truth_model *tm, const sim_traj_sample *from,
                     const sim_traj_sample *to, double (*c)[TS_COUNT], int n);

#endif /* IGI_SIM_MISSION_FEEDBACK_H */
