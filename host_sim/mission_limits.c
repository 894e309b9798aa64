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
#include "igi_stream/convert.h"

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

int mis_nav_state_of(double t_s, const double nav_d[6], double wander_rad, igi_nav_state *nav)
{
    const int tagged = stream_time_to_us(t_s, &nav->t_us) == STREAM_OK;
    if (!tagged) {
        nav->t_us = 0;
    }
    nav->lat_rad = R(nav_d[0]);
    nav->lon_rad = R(nav_d[1]);
    nav->alt_ft = R(nav_d[2]);
    nav->v_enu_fps[0] = R(nav_d[3]);
    nav->v_enu_fps[1] = R(nav_d[4]);
    nav->v_enu_fps[2] = R(nav_d[5]);
    nav->wander_rad = R(wander_rad);
    return tagged;
}

int mis_ins_sample_of(const sim_traj_sample *prev, const sim_traj_sample *s,
                      const double nav_d[6], igi_ins_sample *in)
{
    /* platform x-y-z -> E-N-U: fe = c fx - s fy, fn = s fx + c fy (alpha ccw) */
    const double ca = cos(s->wander_rad), sa = sin(s->wander_rad);
    igi_nav_state nav;
    const int tagged = mis_nav_state_of(s->t_s, nav_d, s->wander_rad, &nav);
    in->t_us = nav.t_us;
    in->dt_s = R(s->t_s - prev->t_s);
    in->lat_rad = nav.lat_rad;
    in->lon_rad = nav.lon_rad;
    in->alt_ft = nav.alt_ft;
    in->v_enu_fps[0] = nav.v_enu_fps[0];
    in->v_enu_fps[1] = nav.v_enu_fps[1];
    in->v_enu_fps[2] = nav.v_enu_fps[2];
    in->dv_enu_fps[0] = R(ca * s->dv_plat_fps[0] - sa * s->dv_plat_fps[1]);
    in->dv_enu_fps[1] = R(sa * s->dv_plat_fps[0] + ca * s->dv_plat_fps[1]);
    in->dv_enu_fps[2] = R(s->dv_plat_fps[2]);
    in->wander_rad = nav.wander_rad;
    return tagged;
}

/* The true state of sample s as nav_d. */
static void true_nav(const sim_traj_sample *s, double nav_d[6])
{
    nav_d[0] = s->lat_rad;
    nav_d[1] = s->lon_rad;
    nav_d[2] = s->alt_ft;
    nav_d[3] = s->v_enu_fps[0];
    nav_d[4] = s->v_enu_fps[1];
    nav_d[5] = s->v_enu_fps[2];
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
            double nd[6];
            true_nav(s, nd);
            (void)mis_nav_state_of(s->t_s, nd, s->wander_rad, &nav);
            st = igi_filter_nav_check(&nav, &fl);
            if (st != IGI_OK) {
                word_fault(&fl, "igi_filter_nav_check", "true", s->t_s, what, sizeof what);
                return maneuver_error(f, k, what, err, errlen);
            }
            continue;
        }
        {
            igi_ins_sample in;
            double nd[6];
            true_nav(s, nd);
            (void)mis_ins_sample_of(&f->traj[k - 1], s, nd, &in);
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
    const double nd[6] = {lat, lon, alt, v[0], v[1], v[2]};
    (void)mis_nav_state_of(s->t_s, nd, s->wander_rad, &nav);
    if (igi_filter_nav_check(&nav, &fl) == IGI_OK) {
        return MIS_OK;
    }
    word_fault(&fl, "igi_filter_nav_check", "INS-indicated", s->t_s, what, sizeof what);
    return maneuver_error(f, k, what, err, errlen);
}
