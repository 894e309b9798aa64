/*
 * trajectory.h -- the true flight path, flown from the scenario's maneuvers.
 *
 * A point-mass aircraft in coordinated flight (no sideslip, no wind, pitch =
 * flight-path angle) over the WGS-84 ellipsoid.  States: latitude,
 * longitude, altitude, speed V, flight-path angle gamma, heading psi, bank
 * phi, load factor n, wander angle alpha, and the platform specific-force
 * integral.  Equations (g = geo_gravity_fps2 at the aircraft):
 *     V'     = a, the along-track acceleration, which follows its command
 *              (rate limited toward the speed target) through a lag
 *     gamma' = (g/V) (n cos phi - cos gamma)
 *     psi'   = (g/V) n sin phi / cos gamma
 *     lat'   = v_n/(R_M + h),  lon' = v_e/((R_N + h) cos lat),  h' = v_u
 *     alpha' = -rho_z = -v_e tan(lat)/(R_N + h)  (wander azimuth: the platform
 *              is torqued about its vertical by the earth rate only)
 * bank, load factor and a follow their commands through rate-limited
 * first-order lags, so the specific force is continuous; the bank rate is
 * further limited so that holding the flight path never needs more than 80 %
 * of the g-onset limit (|phi'| <= 0.8 j cos^2 phi / |sin phi|).  The specific force is derived
 * from the path itself:  f = dv/dt|ENU - g_vec + (2 Omega_ie + omega_en) x v,
 * with g_vec = (0, 0, -g).  The platform rate is rho + Omega with Omega_z as
 * its only vertical part, in platform axes.  Integration: classical RK4 with
 * autopilot.substeps steps per output sample; maneuver switches happen
 * between steps.  Details, gains and the default mission: docs/trajectory.md.
 *
 * Streaming use:
 *     traj_state ts;  sim_traj_sample s;
 *     if (traj_init(&ts, sc, err, sizeof err) != TRAJ_OK) ...
 *     while ((rc = traj_next(&ts, &s, err, sizeof err)) == TRAJ_OK) { use s; }
 *     if (rc != TRAJ_END) ... error in err ...
 * The first sample is t = 0, then every 1/rate_hz s up to duration_s.
 *
 * Return codes: TRAJ_OK 0; TRAJ_END 1 (no more samples, *out untouched);
 * TRAJ_ERR_ARG -1 (NULL, errlen 0, or a scenario whose rate, substeps,
 * duration, start or maneuvers are out of range); TRAJ_ERR_GOAL -2 (a
 * maneuver without a time did not reach its goal within
 * autopilot.goal_timeout_s); TRAJ_ERR_ENVELOPE -3 (altitude below -1000 ft,
 * |flight-path angle| above 80 deg or speed below 100 ft/s);
 * TRAJ_ERR_SPACE -4 (traj_generate: more samples than max).
 * Error messages are "FILE:LINE: field 'maneuvers[i]': ..." naming the
 * maneuver being flown.  After an error traj_next keeps returning it.
 */
#ifndef IGI_SIM_TRAJECTORY_H
#define IGI_SIM_TRAJECTORY_H

#include <stddef.h>

#include "scenario.h"
#include "sim_types.h"

#define TRAJ_OK 0
#define TRAJ_END 1
#define TRAJ_ERR_ARG (-1)
#define TRAJ_ERR_GOAL (-2)
#define TRAJ_ERR_ENVELOPE (-3)
#define TRAJ_ERR_SPACE (-4)

/* Integration state vector (indices). */
enum traj_var {
    TV_LAT = 0, TV_LON, TV_H, TV_V, TV_GAMMA, TV_PSI, TV_PHI, TV_N, TV_ACC, TV_ALPHA,
    TV_DVX, TV_DVY, TV_DVZ, TV_COUNT
};

typedef enum traj_vmode { TRAJ_VM_ALT = 0, TRAJ_VM_LOAD } traj_vmode;

/* Generator state: caller-owned, filled by traj_init.  Read-only for the
 * caller (fields are public for diagnostics: maneuver index, load factor). */
typedef struct traj_state {
    const sim_scenario *sc;
    double y[TV_COUNT];
    long step;              /* integration steps taken */
    double dt_s;            /* integration step */
    size_t n_samples, k;    /* samples in the mission, next sample index */
    int substeps;
    int error;              /* sticky error code, 0 if none */
    /* maneuver sequencing */
    size_t man;             /* index of the maneuver being flown (n_maneuvers: none left) */
    int sub;                /* sub-goal within zigzag / figure eight */
    double man_t0_s;        /* when it began */
    double psi_base_rad;    /* zigzag / figure eight: heading at entry */
    /* autopilot references and limits in force */
    double psi_ref_rad, bank_lim_rad;
    double h_ref_ft, fpa_lim_rad, n_min, n_max;
    double v_ref_fps, accel_lim_fps2;
    traj_vmode vmode;
    double n_pull;
} traj_state;

/* Set up the generator for scenario sc (which must outlive ts).  Nothing is
 * integrated yet.  Returns TRAJ_OK or TRAJ_ERR_ARG (ts unchanged). */
int traj_init(traj_state *ts, const sim_scenario *sc, char *err, size_t errlen);

/* Produce the next sample into *out (unchanged unless TRAJ_OK).
 * Returns TRAJ_OK, TRAJ_END, TRAJ_ERR_ARG, TRAJ_ERR_GOAL or TRAJ_ERR_ENVELOPE. */
int traj_next(traj_state *ts, sim_traj_sample *out, char *err, size_t errlen);

/* Number of samples of the mission: floor(duration_s * rate_hz) + 1,
 * or 0 for NULL / a non-positive rate or duration. */
size_t traj_sample_count(const sim_scenario *sc);

/* Whole mission into out[0..max).  *count receives the number written.
 * Returns TRAJ_OK, TRAJ_ERR_SPACE (max < traj_sample_count, nothing
 * written), or an error of traj_init/traj_next. */
int traj_generate(const sim_scenario *sc, sim_traj_sample *out, size_t max, size_t *count,
                  char *err, size_t errlen);

/* Load factor of a sample: |specific force| / local gravity (g).
 * Returns -1 for NULL. */
double traj_load_factor_g(const sim_traj_sample *s);

#endif /* IGI_SIM_TRAJECTORY_H */
