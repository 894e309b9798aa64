/*
 * measurements.h -- GPS pseudo-range and range-rate difference
 * measurements of the truth simulator (Section 2.3, docs/spec/gps.md section 1, docs/spec/filters.md section 3).
 *
 * For each selected satellite, formed nonlinearly as measured minus
 * computed:
 *   measured pseudo-range  = |r_sat - r_true| + dtu + v_pr
 *   computed range         = |r_sat - r_ins|
 *   measured range rate    = u_true . (v_sat - v_true) + (dbu + dtru) + v_rr
 *   computed range rate    = u_ins . (v_sat - v_ins)
 * with r_true on the WGS-84 ellipsoid at the true (lat, lon, h), r_ins at
 * (lat + dlat, lon + dlon, h + dh), v_true and v_ins the ECEF-frame
 * velocities from v_enu and v_enu + (dve, dvn, dvz) rotated with the true
 * and the INS-indicated positions respectively, u the unit line of sight
 * user -> satellite, dtu the clock phase (state 12, ft) and dbu + dtru the
 * clock frequency (states 13 + 52, ft/s).  To first order
 *   z_pr = u . dr + dtu + v,   z_rr = u . dv + dbu + dtru + v
 * with dr, dv = INS minus true (docs/spec/filters.md section 3); z_rr also carries the
 * first-order line-of-sight term +((I - u u^T) dr / range) . (v_sat - v)
 * (the change of u from the true to the INS position), which the report's
 * filter model omits: about 1e-4 ft/s per ft of position error.  No Sagnac or light-time terms.
 *
 * Status codes: MEAS_OK 0; MEAS_ERR_ARG -1 (NULL, non-finite input, bad
 * satellite id, negative sigma, capacity too small).
 */
#ifndef IGI_SIM_MEASUREMENTS_H
#define IGI_SIM_MEASUREMENTS_H

#include <stddef.h>

#include "constellation.h"
#include "rng.h"
#include "sim_types.h"

#define MEAS_OK 0
#define MEAS_ERR_ARG (-1)

/* Measurements per epoch: two per satellite for four satellites. */
#define MEAS_PER_EPOCH 8

typedef enum meas_type {
    MEAS_PR = 0,      /* pseudo-range difference, ft */
    MEAS_RR = 1       /* pseudo-range-rate difference, ft/s */
} meas_type;

typedef struct sim_meas {
    double t_s;
    int sat_id;                 /* 0..23 */
    meas_type type;
    double value;               /* measured minus computed (ft or ft/s) */
    double noise_free;          /* the same without the additive noise */
    double sat_pos_ft[3];       /* satellite ECEF position (the filter's ephemeris) */
    double sat_vel_fps[3];      /* satellite ECEF-frame velocity */
} sim_meas;

typedef struct meas_cfg {
    double sigma_pr_ft;         /* 20 ft (Section 2.3) */
    double sigma_rr_fps;        /* 0.45 ft/s = 1/sqrt(5) */
    int noise_on;               /* 0: value = noise_free (tests) */
} meas_cfg;

/* Section 2.3 values, noise on. */
void meas_default_cfg(meas_cfg *cfg);

/* 1 when t_s lies in one of the n windows [start, end) (seconds). */
int meas_is_jammed(double t_s, const double start_s[], const double end_s[], size_t n);

/* Form the measurements of one epoch at sample s (the true trajectory) with
 * the truth state x (TS_COUNT values) for the n_sat satellites ids[]: for
 * each satellite in order, a pseudo-range then a range-rate difference.
 * jammed != 0 produces none.  out has room for cap records; *n_out gets the
 * number written (2 n_sat, or 0 when jammed).  Noise: two N(0,1) draws per
 * satellite from rng (pseudo-range first) when cfg->noise_on.
 * Returns MEAS_OK or MEAS_ERR_ARG (nothing written, rng untouched). */
int meas_generate(const constellation *c, const meas_cfg *cfg, const sim_traj_sample *s,
                  const double x[TS_COUNT], const int ids[], int n_sat, int jammed,
                  sim_rng *rng, sim_meas out[], size_t cap, size_t *n_out);

#endif /* IGI_SIM_MEASUREMENTS_H */
