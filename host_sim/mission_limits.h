/*
 * mission_limits.h -- the flight against the ranges the navigation filter
 * accepts (IGI_FILTER_MAX_ABS_LAT_RAD, IGI_FILTER_MAX_ABS_ANGLE_RAD,
 * IGI_FILTER_MIN/MAX_ALT_FT, the INS step max_dt_s of igi/filter.h), so that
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

/* Before the run: every true sample, and every step against max_dt_s (the
 * designs' igi_filter_config.max_dt_s).  Returns MIS_OK or
 * MIS_ERR_SCENARIO (message in err). */
int mis_check_flight(const mis_flight *f, double max_dt_s, char *err, size_t errlen);

/* While flying: the INS-indicated state (truth + INS errors) about to be fed
 * at sample k; the pre-run check saw only the truth.  Returns MIS_OK or
 * MIS_ERR_SCENARIO (message in err). */
int mis_check_ins(const mis_flight *f, size_t k, double lat, double lon, double alt,
                  char *err, size_t errlen);

#endif /* IGI_SIM_MISSION_LIMITS_H */
