/*
 * mission_limits.c -- the flight against the ranges the navigation filter
 * accepts (mission_limits.h).
 */
#include "mission_limits.h"

#include <math.h>
#include <stdio.h>

#include "igi/filter.h"

static igi_real R(double v)
{
    return (igi_real)v;
}

/* Report "FILE:LINE: field 'maneuvers[i]': what" for the maneuver flown at
 * trajectory sample k (as trajectory.c words its own envelope errors). */
static int maneuver_error(const mis_flight *f, size_t k, const char *what, char *err,
                          size_t errlen)
{
    const sim_scenario *sc = f->sc;
    size_t man = f->traj_man[k];
    char field[48], msg[400];
    if (man < sc->n_maneuvers) {
        (void)snprintf(field, sizeof field, "maneuvers[%lu]", (unsigned long)man);
        (void)snprintf(msg, sizeof msg, "%s", what);
        (void)scenario_format_error(sc, sc->maneuvers[man].line, field, msg, err, errlen);
    } else {
        (void)snprintf(msg, sizeof msg, "after the last maneuver: %s", what);
        (void)scenario_format_error(sc, sc->line_maneuvers, "maneuvers", msg, err,
                                    errlen);
    }
    return MIS_ERR_SCENARIO;
}

/* Is the navigation state (as the filter would receive it, in igi_real)
 * inside the ranges igi_filter accepts (igi/filter.h)?  On no, what says
 * which limit and how. */
static int in_filter_limits(double t_s, const char *whose, double lat, double lon, double alt,
                            double wander, char *what, size_t whatlen)
{
    double lat_r = (double)R(lat), lon_r = (double)R(lon), alt_r = (double)R(alt);
    double wan_r = (double)R(wander);
    if (fabs(lat_r) > (double)IGI_FILTER_MAX_ABS_LAT_RAD) {
        (void)snprintf(what, whatlen,
                       "the %s latitude reaches %.4f deg at t = %.1f s, beyond the navigation "
                       "filter's limit of +-%.1f deg (IGI_FILTER_MAX_ABS_LAT_RAD, "
                       "igi/filter.h): keep the flight further from the pole",
                       whose, lat_r / SIM_DEG, t_s, (double)IGI_FILTER_MAX_ABS_LAT_RAD / SIM_DEG);
        return 0;
    }
    if (fabs(lon_r) > (double)IGI_FILTER_MAX_ABS_ANGLE_RAD) {
        (void)snprintf(what, whatlen,
                       "the %s longitude reaches %.4f deg at t = %.1f s, beyond the navigation "
                       "filter's limit of +-%.0f deg (IGI_FILTER_MAX_ABS_ANGLE_RAD, "
                       "igi/filter.h): start at a longitude that keeps the flight inside it",
                       whose, lon_r / SIM_DEG, t_s, (double)IGI_FILTER_MAX_ABS_ANGLE_RAD / SIM_DEG);
        return 0;
    }
    if (fabs(wan_r) > (double)IGI_FILTER_MAX_ABS_ANGLE_RAD) {
        (void)snprintf(what, whatlen,
                       "the wander angle reaches %.4f deg at t = %.1f s, beyond the navigation "
                       "filter's limit of +-%.0f deg (IGI_FILTER_MAX_ABS_ANGLE_RAD, "
                       "igi/filter.h)",
                       wan_r / SIM_DEG, t_s, (double)IGI_FILTER_MAX_ABS_ANGLE_RAD / SIM_DEG);
        return 0;
    }
    if (alt_r < (double)IGI_FILTER_MIN_ALT_FT || alt_r > (double)IGI_FILTER_MAX_ALT_FT) {
        (void)snprintf(what, whatlen,
                       "the %s altitude reaches %.0f ft at t = %.1f s, outside the navigation "
                       "filter's accepted [%.0f, %.0f] ft (IGI_FILTER_MIN_ALT_FT, "
                       "IGI_FILTER_MAX_ALT_FT, igi/filter.h)",
                       whose, alt_r, t_s, (double)IGI_FILTER_MIN_ALT_FT,
                       (double)IGI_FILTER_MAX_ALT_FT);
        return 0;
    }
    return 1;
}

int mis_check_flight(const mis_flight *f, double max_dt_s, char *err, size_t errlen)
{
    char what[400];
    size_t k;
    for (k = 0; k < f->n_samples; ++k) {
        const sim_traj_sample *s = &f->traj[k];
        if (k > 0 && (double)R(s->t_s - f->traj[k - 1].t_s) > max_dt_s) {
            (void)snprintf(what, sizeof what,
                           "a trajectory step of %g s is longer than the navigation filter's "
                           "INS step limit of %g s (igi_filter_config.max_dt_s): rate_hz must "
                           "be at least %g",
                           s->t_s - f->traj[k - 1].t_s, max_dt_s, 1.0 / max_dt_s);
            (void)scenario_format_error(f->sc, f->sc->line_rate_hz, "trajectory.rate_hz", what,
                                        err, errlen);
            return MIS_ERR_SCENARIO;
        }
        if (!in_filter_limits(s->t_s, "true", s->lat_rad, s->lon_rad, s->alt_ft, s->wander_rad,
                              what, sizeof what)) {
            return maneuver_error(f, k, what, err, errlen);
        }
    }
    return MIS_OK;
}

int mis_check_ins(const mis_flight *f, size_t k, double lat, double lon, double alt,
                  char *err, size_t errlen)
{
    char what[400];
    const sim_traj_sample *s = &f->traj[k];
    if (in_filter_limits(s->t_s, "INS-indicated", lat, lon, alt, s->wander_rad, what,
                         sizeof what)) {
        return MIS_OK;
    }
    return maneuver_error(f, k, what, err, errlen);
}
