/*
 * meas_linear.h -- first-order sensitivities of what the filter sees to the
 * truth state, for the covariance analysis (docs/covariance.md):
 *
 *  - ml_rows: the rows of H_t, z = H_t x + v, of the pseudo-range and
 *    range-rate differences measurements.c forms (measurements.h), linearized
 *    about the true trajectory: with u the unit line of sight user ->
 *    satellite, rho the range, g = v_sat - v_true, J = d r / d(lat, lon, h)
 *    of the WGS-84 geodetic position (columns (M + h) north, (N + h) cos L
 *    east, up), C the ENU -> ECEF rotation at the true position,
 *      z_pr = u . J (dlat, dlon, dh) + tu
 *      z_rr = q . J (dlat, dlon, dh) + u . (C dv + (dC/dlat dlat + dC/dlon dlon) v)
 *             + bu + tru,        q = (g - u (u . g)) / rho,
 *    the second term of z_rr the change of the line of sight (measurements.h),
 *    the third the rotation of the indicated velocity at the indicated
 *    position.  Satellite position and velocity from constellation_sat_ecef.
 *  - ml_baro_row: the row of the baro altitude measurement z = h_baro -
 *    h_INS = delta h_b - dh (+ noise), delta h_b the altimeter error of
 *    Eq. 2-6 (truth_baro_error: e_po + h e_hsf + c_sp v^2 - tau_b vz):
 *    TS_EPO 1, TS_EHSF h, TS_CSP v^2, TS_TAUB -vz, TS_DH -1, h, v (the
 *    speed) and vz of the true sample.
 *  - ml_filter_truth_matrix: the matrix T with tv = T x of mis_filter_truth
 *    (mission_record.h), the truth of each filter state in its API units.
 *
 * Status codes: ML_OK 0; ML_ERR_ARG -1 (NULL, non-finite sample, satellite id
 * outside 0..CONST_NSAT-1, design outside A..D, altitude 0 for the matrix:
 * design C's e_seff divides by h).
 */
#ifndef IGI_SIM_MEAS_LINEAR_H
#define IGI_SIM_MEAS_LINEAR_H

#include "constellation.h"
#include "igi/filter.h"
#include "sim_types.h"

#define ML_OK 0
#define ML_ERR_ARG (-1)

/* Rows of H_t (TS_COUNT each) of the pseudo-range (ft per state unit) and the
 * range-rate (ft/s per state unit) difference of satellite sat_id at the true
 * sample s of constellation c.  Returns ML_OK or ML_ERR_ARG. */
int ml_rows(const constellation *c, const sim_traj_sample *s, int sat_id,
            double h_pr[TS_COUNT], double h_rr[TS_COUNT]);

/* The row h_t (TS_COUNT, ft per state unit) of the baro altitude
 * measurement at the true sample s (above).  Returns ML_OK or ML_ERR_ARG
 * (NULL, a non-finite altitude, speed or vertical velocity). */
int ml_baro_row(const sim_traj_sample *s, double h_t[TS_COUNT]);

/* T (rows 0..IGI_FILTER_MAX_STATES-1; rows of states design d does not have
 * are 0) with tv = T x for design d (MIS_DESIGN_A..D) at sample s, tv as
 * mis_filter_truth gives it.  mis_filter_truth is linear in x, so T is found
 * exactly by applying it to each unit vector.  Returns ML_OK or ML_ERR_ARG. */
int ml_filter_truth_matrix(int d, const sim_traj_sample *s,
                           double T[IGI_FILTER_MAX_STATES][TS_COUNT]);

#endif /* IGI_SIM_MEAS_LINEAR_H */
