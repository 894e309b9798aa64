/*
 * mission_limits.c -- the flight against the ranges the navigation filter
 * accepts (mission_limits.h), checked by the filter's own functions
 * (igi_filter_nav_check, igi_filter_ins_check) on the values it would be fed.
 */
#include "mission_limits.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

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
    char field[48], msg[480];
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

/* The words and unit of a navigation input field of the filter. */
typedef struct nav_word {
    const char *field, *what, *unit;
    double per_unit;    /* value / per_unit is in unit */
} nav_word;

static const nav_word nav_words[] = {
    {"lat_rad", "latitude", "deg", SIM_DEG},
    {"lon_rad", "longitude", "deg", SIM_DEG},
    {"wander_rad", "wander angle", "deg", SIM_DEG},
    {"alt_ft", "altitude", "ft", 1.0},
    {"v_enu_fps[0]", "east velocity", "ft/s", 1.0},
    {"v_enu_fps[1]", "north velocity", "ft/s", 1.0},
    {"v_enu_fps[2]", "up velocity", "ft/s", 1.0},
    {"dv_enu_fps[0]", "east specific force", "ft/s^2", 1.0},
    {"dv_enu_fps[1]", "north specific force", "ft/s^2", 1.0},
    {"dv_enu_fps[2]", "up specific force", "ft/s^2", 1.0},
};

/* The filter's fault fl on the whose (true / INS-indicated) input at t_s,
 * worded: "the true east velocity reaches 10500.0 ft/s at t = 12.0 s: above
 * its upper bound 10000.0 ft/s (navigation filter input v_enu_fps[0],
 * igi_filter_ins_check)". */
static void word_fault(const igi_config_fault *fl, const char *check, const char *whose,
                       double t_s, char *what, size_t whatlen)
{
    const char *field = fl->field != NULL ? fl->field : "?";
    const char *reason = fl->reason != NULL ? fl->reason : "refused";
    size_t k;
    for (k = 0; k < sizeof nav_words / sizeof nav_words[0]; ++k) {
        const nav_word *w = &nav_words[k];
        if (strcmp(w->field, field) == 0 && !isfinite((double)fl->limit)) {
            (void)snprintf(what, whatlen, "the %s %s at t = %.1f s is %s (navigation filter "
                           "input %s, %s)", whose, w->what, t_s, reason, field, check);
            return;
        }
        if (strcmp(w->field, field) == 0) {
            (void)snprintf(what, whatlen,
                           "the %s %s reaches %.4f %s at t = %.1f s: %s %.4f %s (navigation "
                           "filter input %s, %s)",
                           whose, w->what, (double)fl->value / w->per_unit, w->unit, t_s,
                           reason, (double)fl->limit / w->per_unit, w->unit, field, check);
            return;
        }
    }
    (void)snprintf(what, whatlen, "the %s %s = %g at t = %.1f s: %s (navigation filter, %s)",
                   whose, field, (double)fl->value, t_s, reason, check);
}

/* What the filter is fed for the step to true sample k (k >= 1): its
 * length and the velocity change as mission.c forms them, the true state. */
static void true_step(const mis_flight *f, size_t k, igi_ins_sample *in)
{
    const sim_traj_sample *s = &f->traj[k];
    const double ca = cos(s->wander_rad), sa = sin(s->wander_rad);
    in->t_us = 0;
    in->dt_s = R(s->t_s - f->traj[k - 1].t_s);
    in->lat_rad = R(s->lat_rad);
    in->lon_rad = R(s->lon_rad);
    in->alt_ft = R(s->alt_ft);
    in->v_enu_fps[0] = R(s->v_enu_fps[0]);
    in->v_enu_fps[1] = R(s->v_enu_fps[1]);
    in->v_enu_fps[2] = R(s->v_enu_fps[2]);
    /* platform x-y-z -> E-N-U (alpha ccw), as mission.c */
    in->dv_enu_fps[0] = R(ca * s->dv_plat_fps[0] - sa * s->dv_plat_fps[1]);
    in->dv_enu_fps[1] = R(sa * s->dv_plat_fps[0] + ca * s->dv_plat_fps[1]);
    in->dv_enu_fps[2] = R(s->dv_plat_fps[2]);
    in->wander_rad = R(s->wander_rad);
}

static void nav_of(const sim_traj_sample *s, double lat, double lon, double alt,
                   const double v[3], igi_nav_state *nav)
{
    nav->t_us = 0;
    nav->lat_rad = R(lat);
    nav->lon_rad = R(lon);
    nav->alt_ft = R(alt);
    nav->v_enu_fps[0] = R(v[0]);
    nav->v_enu_fps[1] = R(v[1]);
    nav->v_enu_fps[2] = R(v[2]);
    nav->wander_rad = R(s->wander_rad);
}

int mis_check_flight(const mis_flight *f, double max_dt_s, char *err, size_t errlen)
{
    igi_filter_config cfg;
    igi_config_fault fl;
    char what[480];
    size_t k;
    if (igi_filter_default_config(&cfg) != IGI_OK) {
        (void)snprintf(err, errlen, "igi_filter_default_config failed");
        return MIS_ERR_RUN;
    }
    cfg.max_dt_s = R(max_dt_s);
    for (k = 0; k < f->n_samples; ++k) {
        const sim_traj_sample *s = &f->traj[k];
        igi_status st;
        if (k == 0) {
            igi_nav_state nav;
            nav_of(s, s->lat_rad, s->lon_rad, s->alt_ft, s->v_enu_fps, &nav);
            st = igi_filter_nav_check(&nav, &fl);
            if (st != IGI_OK) {
                word_fault(&fl, "igi_filter_nav_check", "true", s->t_s, what, sizeof what);
                return maneuver_error(f, k, what, err, errlen);
            }
            continue;
        }
        {
            igi_ins_sample in;
            true_step(f, k, &in);
            st = igi_filter_ins_check(&cfg, &in, &fl);
        }
        if (st == IGI_OK) {
            continue;
        }
        if (st == IGI_ERR_RANGE && fl.field != NULL && strcmp(fl.field, "dt_s") == 0) {
            (void)snprintf(what, sizeof what,
                           "a trajectory step of %g s is longer than the navigation filter's "
                           "INS step limit of %g s (igi_filter_config.max_dt_s; input dt_s, "
                           "igi_filter_ins_check): rate_hz must be at least %g",
                           s->t_s - f->traj[k - 1].t_s, max_dt_s, 1.0 / max_dt_s);
            (void)scenario_format_error(f->sc, f->sc->line_rate_hz, "trajectory.rate_hz", what,
                                        err, errlen);
            return MIS_ERR_SCENARIO;
        }
        word_fault(&fl, "igi_filter_ins_check", "true", s->t_s, what, sizeof what);
        return maneuver_error(f, k, what, err, errlen);
    }
    return MIS_OK;
}

int mis_check_ins(const mis_flight *f, size_t k, double lat, double lon, double alt,
                  const double v[3], char *err, size_t errlen)
{
    igi_nav_state nav;
    igi_config_fault fl;
    char what[480];
    const sim_traj_sample *s = &f->traj[k];
    nav_of(s, lat, lon, alt, v, &nav);
    if (igi_filter_nav_check(&nav, &fl) == IGI_OK) {
        return MIS_OK;
    }
    word_fault(&fl, "igi_filter_nav_check", "INS-indicated", s->t_s, what, sizeof what);
    return maneuver_error(f, k, what, err, errlen);
}
