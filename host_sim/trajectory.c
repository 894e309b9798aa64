/*
 * trajectory.c -- point-mass coordinated flight from the maneuver list
 * (see trajectory.h for the equations, docs/trajectory.md for the autopilot).
 */
#include "trajectory.h"

#include "geodesy.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define GAMMA_MAX_RAD (80.0 * SIM_DEG)
#define SPEED_FLOOR_FPS 100.0
#define ALT_FLOOR_FT (-1000.0)
#define PULL_DONE_FPA_TOL_RAD (0.5 * SIM_DEG)   /* a captured climb/dive is level within this */
#define TIME_EPS_S 1.0e-9

/* Quantities derived from a state (shared by the derivative and the output). */
typedef struct traj_aux {
    double v_enu[3];
    double f_enu[3];
    double f_plat[3];
    double w_plat[3];
    double g_fps2;
} traj_aux;

static double wrap_2pi(double a)
{
    double w = fmod(a, 2.0 * SIM_PI);
    if (w < 0.0) {
        w += 2.0 * SIM_PI;
    }
    return w;
}

static double wrap_pi(double a)
{
    double w = wrap_2pi(a + SIM_PI) - SIM_PI;
    return w;
}

static double clampd(double x, double lo, double hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}

/* Autopilot: the roll, load-factor and acceleration rates into dy; returns
 * dv/dt (the lagged acceleration). */
static double autopilot_rates(const traj_state *ts, const double y[TV_COUNT], double g,
                              double cg, double cphi, double sphi, double dy[TV_COUNT])
{
    const sim_autopilot *ap = &ts->sc->autopilot;
    double h = y[TV_H], v = y[TV_V], gam = y[TV_GAMMA];
    double psi = y[TV_PSI], phi = y[TV_PHI], n = y[TV_N];
    double phi_cmd, n_cmd, dv, jmax, pmax;

    /* Lateral: heading toward psi_ref within the bank limit; the gain puts the
     * linearized heading loop at critical damping with the roll lag. */
    {
        double k_psi = v / (4.0 * g * ap->roll_tau_s);
        double lim = ts->bank_lim_rad;
        phi_cmd = lim * tanh(k_psi * (ts->psi_ref_rad - psi) / lim);
        /* Coordinated flight needs n ~ 1/cos(phi): roll no faster than the
         * g-onset limit can follow, d(1/cos phi)/dt = sin phi / cos^2 phi phi'. */
        double p_onset = 0.8 * ap->g_onset_max_gps * cphi * cphi / fmax(fabs(sphi), 1.0e-3);
        pmax = fmin(ap->roll_rate_max_rps, p_onset);
        dy[TV_PHI] = pmax * tanh((phi_cmd - phi) / (pmax * ap->roll_tau_s));
    }

    /* Vertical: altitude capture within the flight-path limit, or a fixed
     * load factor (pull-up / push-over). */
    if (ts->vmode == TRAJ_VM_LOAD) {
        n_cmd = ts->n_pull;
    } else {
        double k_h = 1.0 / (4.0 * v * ap->fpa_tau_s);   /* critical damping, linearized */
        double lim = ts->fpa_lim_rad;
        double gam_cmd = lim * tanh(k_h * (ts->h_ref_ft - h) / lim);
        double dgam_cmd = (gam_cmd - gam) / ap->fpa_tau_s;
        /* 1/cos(bank) feed-forward, one load-factor lag ahead of the roll */
        double phi_lead = clampd(phi + ap->load_tau_s * dy[TV_PHI], -1.5, 1.5);
        n_cmd = (cg + v * dgam_cmd / g) / cos(phi_lead);
        n_cmd = clampd(n_cmd, ts->n_min, ts->n_max);
    }
    jmax = ap->g_onset_max_gps;
    dy[TV_N] = jmax * tanh((n_cmd - n) / (jmax * ap->load_tau_s));

    /* Speed: the acceleration command saturates at the rate limit; the
     * acceleration itself lags it (no step in the specific force). */
    {
        double a_cmd = ts->accel_lim_fps2 *
                       tanh((ts->v_ref_fps - v) / (ts->accel_lim_fps2 * ap->speed_tau_s));
        dv = y[TV_ACC];
        dy[TV_ACC] = (a_cmd - dv) / ap->accel_tau_s;
    }
    return dv;
}

/* Autopilot commands and the state derivative at y. */
static void deriv(const traj_state *ts, const double y[TV_COUNT], double dy[TV_COUNT],
                  traj_aux *aux)
{
    double lat = y[TV_LAT], h = y[TV_H], v = y[TV_V], gam = y[TV_GAMMA];
    double psi = y[TV_PSI], phi = y[TV_PHI], n = y[TV_N], alpha = y[TV_ALPHA];
    double rm, rn, g, cg, sg, cp, sp, cphi, sphi, cl, sl, tl;
    double dv, dgam, dpsi;
    double ve, vn, vu, ae, an, au, we, wn, wu, rho_e, rho_n, rho_z;
    double ca, sa;

    geo_radii(lat, &rm, &rn);
    g = geo_gravity_fps2(lat, h);
    cg = cos(gam);
    sg = sin(gam);
    cp = cos(psi);
    sp = sin(psi);
    cphi = cos(phi);
    sphi = sin(phi);
    cl = cos(lat);
    sl = sin(lat);
    tl = sl / cl;

    dv = autopilot_rates(ts, y, g, cg, cphi, sphi, dy);

    /* Point-mass coordinated flight. */
    dgam = (g / v) * (n * cphi - cg);
    dpsi = (g / v) * n * sphi / cg;

    ve = v * cg * sp;
    vn = v * cg * cp;
    vu = v * sg;

    dy[TV_LAT] = vn / (rm + h);
    dy[TV_LON] = ve / ((rn + h) * cl);
    dy[TV_H] = vu;
    dy[TV_V] = dv;
    dy[TV_GAMMA] = dgam;
    dy[TV_PSI] = dpsi;

    /* Transport rate (ellipsoid radii) and the wander angle. */
    rho_e = -vn / (rm + h);
    rho_n = ve / (rn + h);
    rho_z = ve * tl / (rn + h);
    dy[TV_ALPHA] = -rho_z;

    /* dv/dt in ENU components. */
    ae = dv * cg * sp - v * sg * dgam * sp + v * cg * cp * dpsi;
    an = dv * cg * cp - v * sg * dgam * cp - v * cg * sp * dpsi;
    au = dv * sg + v * cg * dgam;

    /* f = dv/dt - g_vec + (2 Omega_ie + omega_en) x v */
    we = rho_e;
    wn = 2.0 * SIM_OMEGA_E * cl + rho_n;
    wu = 2.0 * SIM_OMEGA_E * sl + rho_z;
    aux->v_enu[0] = ve;
    aux->v_enu[1] = vn;
    aux->v_enu[2] = vu;
    aux->f_enu[0] = ae + (wn * vu - wu * vn);
    aux->f_enu[1] = an + (wu * ve - we * vu);
    aux->f_enu[2] = au + g + (we * vn - wn * ve);
    aux->g_fps2 = g;

    /* Platform axes: x is alpha counter-clockwise from east. */
    ca = cos(alpha);
    sa = sin(alpha);
    aux->f_plat[0] = ca * aux->f_enu[0] + sa * aux->f_enu[1];
    aux->f_plat[1] = -sa * aux->f_enu[0] + ca * aux->f_enu[1];
    aux->f_plat[2] = aux->f_enu[2];
    {
        double oe = rho_e, on = rho_n + SIM_OMEGA_E * cl;
        aux->w_plat[0] = ca * oe + sa * on;
        aux->w_plat[1] = -sa * oe + ca * on;
        aux->w_plat[2] = SIM_OMEGA_E * sl;
    }
    dy[TV_DVX] = aux->f_plat[0];
    dy[TV_DVY] = aux->f_plat[1];
    dy[TV_DVZ] = aux->f_plat[2];
}

static void rk4(const traj_state *ts, double y[TV_COUNT], double h)
{
    double k1[TV_COUNT], k2[TV_COUNT], k3[TV_COUNT], k4[TV_COUNT], yt[TV_COUNT];
    traj_aux aux;
    int i;
    deriv(ts, y, k1, &aux);
    for (i = 0; i < TV_COUNT; ++i) {
        yt[i] = y[i] + 0.5 * h * k1[i];
    }
    deriv(ts, yt, k2, &aux);
    for (i = 0; i < TV_COUNT; ++i) {
        yt[i] = y[i] + 0.5 * h * k2[i];
    }
    deriv(ts, yt, k3, &aux);
    for (i = 0; i < TV_COUNT; ++i) {
        yt[i] = y[i] + h * k3[i];
    }
    deriv(ts, yt, k4, &aux);
    for (i = 0; i < TV_COUNT; ++i) {
        y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}

/* ------------------------------------------------------------------------ */
/* Maneuver sequencing.                                                     */

static const sim_maneuver *cur_man(const traj_state *ts)
{
    return ts->man < ts->sc->n_maneuvers ? &ts->sc->maneuvers[ts->man] : NULL;
}

static void set_hold(traj_state *ts)
{
    const sim_autopilot *ap = &ts->sc->autopilot;
    ts->bank_lim_rad = ap->hold_bank_max_rad;
    ts->fpa_lim_rad = ap->max_fpa_rad;
    ts->n_min = ap->n_min;
    ts->n_max = ap->n_max;
    ts->accel_lim_fps2 = ap->accel_max_fps2;
    ts->vmode = TRAJ_VM_ALT;
}

/* Enter maneuver ts->man at time t (references and limits). */
static void begin_maneuver(traj_state *ts, double t)
{
    const sim_maneuver *m = cur_man(ts);
    ts->man_t0_s = t;
    ts->sub = 0;
    set_hold(ts);
    if (m == NULL) {
        return;                    /* past the last maneuver: hold */
    }
    if (m->has_speed) {
        ts->v_ref_fps = m->speed_fps;
    }
    if (m->has_accel) {
        ts->accel_lim_fps2 = m->accel_fps2;
    }
    if (m->has_alt) {
        ts->h_ref_ft = m->alt_ft;
    }
    if (m->has_max_fpa) {
        ts->fpa_lim_rad = m->max_fpa_rad;
    }
    if (m->has_n_limits & 1) {
        ts->n_min = m->n_min;
    }
    if (m->has_n_limits & 2) {
        ts->n_max = m->n_max;
    }
    switch (m->kind) {
    case MAN_TURN:
        ts->bank_lim_rad = m->bank_rad;
        if (m->has_heading_change) {
            ts->psi_ref_rad += m->heading_change_rad;
        } else {
            double d = m->heading_rad - wrap_2pi(ts->psi_ref_rad);
            if (m->direction > 0) {
                d = wrap_2pi(d);
            } else if (m->direction < 0) {
                d = wrap_2pi(d);
                if (d > 0.0) {
                    d -= 2.0 * SIM_PI;
                }
            } else {
                d = wrap_pi(d);
            }
            ts->psi_ref_rad += d;
        }
        break;
    case MAN_PULL:
        ts->vmode = TRAJ_VM_LOAD;
        ts->n_pull = m->load_factor;
        break;
    case MAN_CLIMB:
    case MAN_DIVE:
        ts->fpa_lim_rad = fabs(m->fpa_rad);
        break;
    case MAN_ZIGZAG:
        ts->bank_lim_rad = m->bank_rad;
        ts->psi_base_rad = ts->psi_ref_rad;
        ts->psi_ref_rad = ts->psi_base_rad + (double)m->direction * m->amplitude_rad;
        break;
    case MAN_FIGURE_EIGHT:
        ts->bank_lim_rad = m->bank_rad;
        ts->psi_base_rad = ts->psi_ref_rad;
        ts->psi_ref_rad = ts->psi_base_rad + (double)m->direction * 2.0 * SIM_PI;
        break;
    default:
        break;
    }
}

static int heading_captured(const traj_state *ts)
{
    return fabs(ts->psi_ref_rad - ts->y[TV_PSI]) < ts->sc->autopilot.heading_tol_rad;
}

/* Advance the sub-goals of zigzag / figure eight; 1 when all are flown. */
static int subgoals_done(traj_state *ts, const sim_maneuver *m)
{
    if (!heading_captured(ts)) {
        return 0;
    }
    if (m->kind == MAN_ZIGZAG) {
        if (ts->sub < m->swings) {
            ts->sub++;
            if (ts->sub < m->swings) {
                double side = (ts->sub % 2 == 0) ? 1.0 : -1.0;
                ts->psi_ref_rad = ts->psi_base_rad + side * (double)m->direction * m->amplitude_rad;
            } else {
                ts->psi_ref_rad = ts->psi_base_rad;
            }
            return 0;
        }
        return 1;
    }
    /* figure eight */
    if (ts->sub == 0) {
        ts->sub = 1;
        ts->psi_ref_rad = ts->psi_base_rad;
        return 0;
    }
    return 1;
}

/* Goal of the current maneuver reached (maneuvers without a time). */
static int goal_reached(traj_state *ts, const sim_maneuver *m)
{
    const sim_autopilot *ap = &ts->sc->autopilot;
    const double *y = ts->y;
    switch (m->kind) {
    case MAN_SPEED_CHANGE:
        return fabs(ts->v_ref_fps - y[TV_V]) < ap->speed_tol_fps;
    case MAN_TURN:
        return heading_captured(ts);
    case MAN_PULL: {
        /* Hand over early by the flight-path change still to come while the
         * load factor relaxes to ~1 g at the onset limit. */
        double g = geo_gravity_fps2(y[TV_LAT], y[TV_H]);
        double dn = fabs(y[TV_N] - 1.0);
        double ant = (g / y[TV_V]) * dn * (dn / (2.0 * ap->g_onset_max_gps) + ap->load_tau_s);
        if (m->load_factor > 1.0) {
            return y[TV_GAMMA] >= m->fpa_rad - ant;
        }
        return y[TV_GAMMA] <= m->fpa_rad + ant;
    }
    case MAN_CLIMB:
    case MAN_DIVE:
        return fabs(ts->h_ref_ft - y[TV_H]) < ap->alt_tol_ft &&
               fabs(y[TV_GAMMA]) < PULL_DONE_FPA_TOL_RAD;
    case MAN_ZIGZAG:
    case MAN_FIGURE_EIGHT:
        return subgoals_done(ts, m);
    case MAN_STRAIGHT:
    default:
        return 0;
    }
}

static int man_fail(traj_state *ts, int code, const char *what, char *err, size_t errlen)
{
    char field[48], msg[200];
    const sim_maneuver *m = cur_man(ts);
    if (m != NULL) {
        (void)snprintf(field, sizeof field, "maneuvers[%lu]", (unsigned long)ts->man);
        (void)snprintf(msg, sizeof msg, "%s", what);
    } else {
        (void)snprintf(field, sizeof field, "maneuvers");
        (void)snprintf(msg, sizeof msg, "after the last maneuver: %s", what);
    }
    (void)scenario_format_error(ts->sc, m != NULL ? m->line : ts->sc->line_maneuvers, field,
                                msg, err, errlen);
    ts->error = code;
    return code;
}

/* After a step ending at t: finish maneuvers whose time or goal is reached. */
static int sequence(traj_state *ts, double t, char *err, size_t errlen)
{
    int guard;
    for (guard = 0; guard < SIM_MAX_MANEUVERS + 1; ++guard) {
        const sim_maneuver *m = cur_man(ts);
        int done;
        if (m == NULL) {
            return TRAJ_OK;
        }
        if (m->duration_s > 0.0 || m->until_t_s > 0.0) {
            double t_end = m->duration_s > 0.0 ? ts->man_t0_s + m->duration_s : m->until_t_s;
            if (m->kind == MAN_ZIGZAG || m->kind == MAN_FIGURE_EIGHT) {
                (void)subgoals_done(ts, m);
            }
            done = t >= t_end - TIME_EPS_S;
        } else {
            done = goal_reached(ts, m);
            if (!done && t - ts->man_t0_s > ts->sc->autopilot.goal_timeout_s) {
                char what[160];
                (void)snprintf(what, sizeof what, "goal not reached within %g s (t = %.1f s)",
                               ts->sc->autopilot.goal_timeout_s, t);
                return man_fail(ts, TRAJ_ERR_GOAL, what, err, errlen);
            }
        }
        if (!done) {
            return TRAJ_OK;
        }
        ts->man++;
        begin_maneuver(ts, t);
    }
    return TRAJ_OK;
}

static int envelope(traj_state *ts, double t, char *err, size_t errlen)
{
    char what[160];
    const double *y = ts->y;
    if (!(y[TV_H] >= ALT_FLOOR_FT)) {
        (void)snprintf(what, sizeof what, "altitude %.0f ft below -1000 ft at t = %.2f s",
                       y[TV_H], t);
        return man_fail(ts, TRAJ_ERR_ENVELOPE, what, err, errlen);
    }
    if (!(fabs(y[TV_GAMMA]) <= GAMMA_MAX_RAD)) {
        (void)snprintf(what, sizeof what, "flight-path angle %.1f deg beyond 80 deg at t = %.2f s",
                       y[TV_GAMMA] / SIM_DEG, t);
        return man_fail(ts, TRAJ_ERR_ENVELOPE, what, err, errlen);
    }
    if (!(y[TV_V] >= SPEED_FLOOR_FPS)) {
        (void)snprintf(what, sizeof what, "speed %.1f ft/s below 100 ft/s at t = %.2f s",
                       y[TV_V], t);
        return man_fail(ts, TRAJ_ERR_ENVELOPE, what, err, errlen);
    }
    return TRAJ_OK;
}

/* ------------------------------------------------------------------------ */

size_t traj_sample_count(const sim_scenario *sc)
{
    double n;
    if (sc == NULL || !(sc->traj_rate_hz > 0.0) || !(sc->duration_s > 0.0) ||
        !isfinite(sc->traj_rate_hz * sc->duration_s)) {
        return 0;
    }
    n = floor(sc->duration_s * sc->traj_rate_hz + 1.0e-9);
    return (size_t)n + 1u;
}

/* sample count and rate-duration product in range */
static int rate_in_range(const sim_scenario *sc)
{
    return !(traj_sample_count(sc) == 0 || sc->duration_s * sc->traj_rate_hz > 1.0e8);
}

/* every autopilot constant in its range */
static int autopilot_in_range(const sim_autopilot *ap)
{
    return !(ap->substeps < 1 || ap->substeps > 1000 || !(ap->roll_tau_s > 0.0) ||
             !(ap->roll_rate_max_rps > 0.0) || !(ap->load_tau_s > 0.0) ||
             !(ap->g_onset_max_gps > 0.0) || !(ap->fpa_tau_s > 0.0) ||
             !(ap->speed_tau_s > 0.0) || !(ap->accel_tau_s > 0.0) ||
             !(ap->accel_max_fps2 > 0.0) || !(ap->max_fpa_rad > 0.0) || !(ap->n_min < 1.0) ||
             !(ap->n_max > 1.0) || !(ap->hold_bank_max_rad > 0.0) ||
             !(ap->hold_bank_max_rad < 0.5 * SIM_PI) || !(ap->heading_tol_rad > 0.0) ||
             !(ap->alt_tol_ft > 0.0) || !(ap->speed_tol_fps > 0.0) ||
             !(ap->goal_timeout_s > 0.0));
}

/* start point, speed and heading, and the maneuver count in range */
static int start_in_range(const sim_scenario *sc)
{
    return !(!(fabs(sc->lat0_rad) < 0.5 * SIM_PI) || !isfinite(sc->lon0_rad) ||
             !(sc->alt0_ft >= ALT_FLOOR_FT) || !(sc->speed0_fps >= SPEED_FLOOR_FPS) ||
             !isfinite(sc->heading0_rad) || sc->n_maneuvers > SIM_MAX_MANEUVERS);
}

/* every banked maneuver's bank in (0, 90) deg; the message names the first that is not */
static int maneuvers_in_range(const sim_scenario *sc, char *err, size_t errlen)
{
    size_t i;
    for (i = 0; i < sc->n_maneuvers; ++i) {
        const sim_maneuver *m = &sc->maneuvers[i];
        if ((m->kind == MAN_TURN || m->kind == MAN_ZIGZAG || m->kind == MAN_FIGURE_EIGHT) &&
            !(m->bank_rad > 0.0 && m->bank_rad < 0.5 * SIM_PI)) {
            (void)snprintf(err, errlen, "traj_init: maneuver %lu: bank out of (0, 90) deg",
                           (unsigned long)i);
            return 0;
        }
    }
    return 1;
}

int traj_init(traj_state *ts, const sim_scenario *sc, char *err, size_t errlen)
{
    const sim_autopilot *ap;
    if (ts == NULL || sc == NULL || err == NULL || errlen == 0) {
        if (err != NULL && errlen > 0) {
            (void)snprintf(err, errlen, "traj_init: NULL argument");
        }
        return TRAJ_ERR_ARG;
    }
    ap = &sc->autopilot;
    if (!(rate_in_range(sc) && autopilot_in_range(ap) && start_in_range(sc))) {
        (void)snprintf(err, errlen, "traj_init: scenario out of range (rate, duration, "
                                    "autopilot or start)");
        return TRAJ_ERR_ARG;
    }
    if (!maneuvers_in_range(sc, err, errlen)) {
        return TRAJ_ERR_ARG;
    }
    memset(ts, 0, sizeof *ts);
    ts->sc = sc;
    ts->substeps = ap->substeps;
    ts->dt_s = 1.0 / (sc->traj_rate_hz * (double)ap->substeps);
    ts->n_samples = traj_sample_count(sc);
    ts->y[TV_LAT] = sc->lat0_rad;
    ts->y[TV_LON] = sc->lon0_rad;
    ts->y[TV_H] = sc->alt0_ft;
    ts->y[TV_V] = sc->speed0_fps;
    ts->y[TV_PSI] = sc->heading0_rad;
    ts->y[TV_N] = 1.0;     /* level unaccelerated flight */
    ts->psi_ref_rad = sc->heading0_rad;
    ts->h_ref_ft = sc->alt0_ft;
    ts->v_ref_fps = sc->speed0_fps;
    ts->man = 0;
    begin_maneuver(ts, 0.0);
    err[0] = '\0';
    return TRAJ_OK;
}

static void fill_sample(const traj_state *ts, double t, sim_traj_sample *out)
{
    double dy[TV_COUNT];
    traj_aux aux;
    int i;
    deriv(ts, ts->y, dy, &aux);
    out->t_s = t;
    out->lat_rad = ts->y[TV_LAT];
    out->lon_rad = ts->y[TV_LON];
    out->alt_ft = ts->y[TV_H];
    for (i = 0; i < 3; ++i) {
        out->v_enu_fps[i] = aux.v_enu[i];
        out->fsp_enu_fps2[i] = aux.f_enu[i];
        out->fsp_plat_fps2[i] = aux.f_plat[i];
        out->w_plat_rps[i] = aux.w_plat[i];
        out->dv_plat_fps[i] = ts->y[TV_DVX + i];
    }
    out->speed_fps = ts->y[TV_V];
    out->heading_rad = wrap_2pi(ts->y[TV_PSI]);
    out->pitch_rad = ts->y[TV_GAMMA];
    out->bank_rad = ts->y[TV_PHI];
    out->wander_rad = ts->y[TV_ALPHA];
}

int traj_next(traj_state *ts, sim_traj_sample *out, char *err, size_t errlen)
{
    double t;
    int s, rc;
    if (ts == NULL || out == NULL || err == NULL || errlen == 0 || ts->sc == NULL) {
        if (err != NULL && errlen > 0) {
            (void)snprintf(err, errlen, "traj_next: NULL argument or uninitialized state");
        }
        return TRAJ_ERR_ARG;
    }
    if (ts->error != 0) {
        return ts->error;
    }
    if (ts->k >= ts->n_samples) {
        return TRAJ_END;
    }
    if (ts->k > 0) {
        ts->y[TV_DVX] = ts->y[TV_DVY] = ts->y[TV_DVZ] = 0.0;
        for (s = 0; s < ts->substeps; ++s) {
            rk4(ts, ts->y, ts->dt_s);
            ts->step++;
            t = (double)ts->step * ts->dt_s;
            rc = envelope(ts, t, err, errlen);
            if (rc != TRAJ_OK) {
                return rc;
            }
            rc = sequence(ts, t, err, errlen);
            if (rc != TRAJ_OK) {
                return rc;
            }
        }
    }
    t = (double)ts->k / ts->sc->traj_rate_hz;
    fill_sample(ts, t, out);
    ts->k++;
    return TRAJ_OK;
}

int traj_generate(const sim_scenario *sc, sim_traj_sample *out, size_t max, size_t *count,
                  char *err, size_t errlen)
{
    traj_state ts;
    size_t n;
    int rc;
    if (sc == NULL || out == NULL || count == NULL || err == NULL || errlen == 0) {
        if (err != NULL && errlen > 0) {
            (void)snprintf(err, errlen, "traj_generate: NULL argument");
        }
        return TRAJ_ERR_ARG;
    }
    n = traj_sample_count(sc);
    if (n > max) {
        (void)snprintf(err, errlen, "traj_generate: %lu samples do not fit in %lu",
                       (unsigned long)n, (unsigned long)max);
        return TRAJ_ERR_SPACE;
    }
    rc = traj_init(&ts, sc, err, errlen);
    if (rc != TRAJ_OK) {
        return rc;
    }
    *count = 0;
    while ((rc = traj_next(&ts, &out[*count], err, errlen)) == TRAJ_OK) {
        (*count)++;
    }
    return rc == TRAJ_END ? TRAJ_OK : rc;
}

double traj_load_factor_g(const sim_traj_sample *s)
{
    double f2;
    if (s == NULL) {
        return -1.0;
    }
    f2 = s->fsp_enu_fps2[0] * s->fsp_enu_fps2[0] + s->fsp_enu_fps2[1] * s->fsp_enu_fps2[1] +
         s->fsp_enu_fps2[2] * s->fsp_enu_fps2[2];
    return sqrt(f2) / geo_gravity_fps2(s->lat_rad, s->alt_ft);
}
