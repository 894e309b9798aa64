/*
 * mission_limits.h -- the flight against the ranges the navigation filter
 * accepts, checked by the filter's igi_filter_nav_check and
 * igi_filter_ins_check (position, wander, each velocity component, the INS
 * step against max_dt_s, each component of the step's specific force), so that
 * a scenario the filter would refuse mid-run is reported as the scenario's
 * fault, "FILE:LINE: field 'maneuvers[i]'" (the maneuver being flown) or
 * 'trajectory.rate_hz', before anything is written.
 */
#ifndef IGI_SIM_MISSION_LIMITS_H
#define IGI_SIM_MISSION_LIMITS_H

#include <stddef.h>

#include "mission.h"
#include "scenario.h"
#include "sim_types.h"

/* The flown path: n_samples samples and the maneuver in force at each. */
typedef struct mis_flight {
    const sim_scenario *sc;
    const sim_traj_sample *traj;
    const size_t *traj_man;
    size_t n_samples;
} mis_flight;

/* Before the run: every true sample as the filter would be fed it
 * (igi_filter_ins_check with max_dt_s, the designs'
 * igi_filter_config.max_dt_s; the first sample by igi_filter_nav_check).  Returns MIS_OK or
 * MIS_ERR_SCENARIO (message in err). */
int mis_check_flight(const mis_flight *f, double max_dt_s, char *err, size_t errlen);

/* While flying: the INS-indicated state (truth + INS errors: position,
 * velocity v, east-north-up) about to be fed at sample k
 * (igi_filter_nav_check); the pre-run check saw only the truth, and the
 * step's length and specific force are the truth's.  Returns MIS_OK or
 * MIS_ERR_SCENARIO (message in err). */
int mis_check_ins(const mis_flight *f, size_t k, double lat, double lon, double alt,
                  const double v[3], char *err, size_t errlen);

/* The filter inputs igi-sim forms, one definition for the run and its
 * checks.  nav_d: lat, lon, alt, v east, north, up (double).  The time tag
 * is the stream's conversion (igi_stream/convert.h), the one the replay
 * uses; both return 0 when t has none (t_us then 0, the rest filled). */
int mis_nav_state_of(double t_s, const double nav_d[6], double wander_rad, igi_nav_state *nav);
/* The INS step to sample s from prev: length s - prev, the specific-force
 * increment rotated from platform x-y-z to east-north-up, nav_d at s. */
int mis_ins_sample_of(const sim_traj_sample *prev, const sim_traj_sample *s,
                      const double nav_d[6], igi_ins_sample *in);

#endif /* IGI_SIM_MISSION_LIMITS_H */
