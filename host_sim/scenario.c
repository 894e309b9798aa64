/*
 * scenario.c -- the scenario file: YAML (libyaml document API) -> sim_scenario.
 *
 * The tree is walked in a fixed order of sections (start, duration_s,
 * trajectory, maneuvers, jamming, statistics, vertical_channel, gps, filter,
 * random, error_sources) and the first fault found is reported with the line of the
 * offending node.  Everything is parsed into a heap copy and copied to the
 * caller's struct only when the whole file is good.  The schema, the YAML
 * access, the maneuvers and the error sources have their own files
 * (scn_internal.h lists them).  The format: docs/scenario.md.
 */
#include "scn_internal.h"

#include "constellation.h"
#include "igi_stream/record.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ------------------------------------------------------------------------ */
/* Sections.                                                                */

static int parse_start(pctx *p, yaml_node_t *root_map_node, sim_scenario *sc, const mapview *top)
{
    static const char *const keys[] = {"lat_deg", "lon_deg", "alt_ft", "speed_fps",
                                       "heading_deg", "gps_epoch_s", NULL};
    yaml_node_t *n;
    mapview mv;
    double v;
    (void)root_map_node;
    TRY(scn_get_sub(p, top, "start", 1, &n));
    sc->line_start = scn_node_line(n);
    TRY(scn_map_open(p, n, "start", keys, &mv));
    mv.line = scn_map_key_line(top, "start");
    TRY(scn_get_range(p, &mv, "lat_deg", 1, -85.0, 0, 85.0, 0, &v, NULL));
    TRY(scn_convert_key(p, &mv, "lat_deg", v, SIM_DEG, "deg", "rad", &sc->lat0_rad));
    TRY(scn_get_range(p, &mv, "lon_deg", 1, -180.0, 0, 360.0, 1, &v, NULL));
    TRY(scn_convert_key(p, &mv, "lon_deg", v, SIM_DEG, "deg", "rad", &sc->lon0_rad));
    TRY(scn_get_num(p, &mv, "alt_ft", 1, &v, NULL));
    if (v < ALT_MIN_FT) {
        return scn_fail(p, scn_map_value_line(&mv, "alt_ft"), "start.alt_ft",
                        "altitude %g ft is below -1000 ft", v);
    }
    TRY(scn_get_range(p, &mv, "alt_ft", 1, ALT_MIN_FT, 0, ALT_MAX_FT, 0, &sc->alt0_ft, NULL));
    TRY(scn_get_range(p, &mv, "speed_fps", 1, SPEED_MIN_FPS, 0, SPEED_MAX_FPS, 0, &sc->speed0_fps,
                      NULL));
    TRY(scn_get_range(p, &mv, "heading_deg", 1, 0.0, 0, 360.0, 1, &v, NULL));
    TRY(scn_convert_key(p, &mv, "heading_deg", v, SIM_DEG, "deg", "rad", &sc->heading0_rad));
    TRY(scn_get_num(p, &mv, "gps_epoch_s", 1, &sc->gps_epoch_s, NULL));
    sc->line_gps_epoch = scn_map_value_line(&mv, "gps_epoch_s");
    return SCN_OK;
}

static void autopilot_defaults(sim_autopilot *ap)
{
    ap->roll_tau_s = 0.5;
    ap->roll_rate_max_rps = 90.0 * SIM_DEG;
    ap->load_tau_s = 0.25;
    ap->g_onset_max_gps = 4.0;
    ap->fpa_tau_s = 1.5;
    ap->speed_tau_s = 5.0;
    ap->accel_tau_s = 1.0;
    ap->accel_max_fps2 = 10.0;
    ap->max_fpa_rad = 10.0 * SIM_DEG;
    ap->n_min = 0.0;
    ap->n_max = 4.0;
    ap->hold_bank_max_rad = 30.0 * SIM_DEG;
    ap->heading_tol_rad = 1.0 * SIM_DEG;
    ap->alt_tol_ft = 20.0;
    ap->speed_tol_fps = 0.5;
    ap->goal_timeout_s = 600.0;
    ap->substeps = 10;
}

static int parse_trajectory(pctx *p, const mapview *top, sim_scenario *sc)
{
    static const char *const keys[] = {"rate_hz", "autopilot", NULL};
    static const char *const apkeys[] = {
        "roll_tau_s", "roll_rate_max_deg_s", "load_tau_s", "g_onset_max_g_s", "fpa_tau_s",
        "speed_tau_s", "accel_tau_s", "accel_max_fps2", "max_fpa_deg", "n_min", "n_max",
        "hold_bank_max_deg", "heading_tol_deg", "alt_tol_ft", "speed_tol_fps",
        "goal_timeout_s", "substeps", NULL};
    yaml_node_t *n, *apn;
    mapview mv, ap;
    double v;
    int have;
    sim_autopilot *a = &sc->autopilot;
    sc->traj_rate_hz = 10.0;
    sc->line_rate_hz = top->line;   /* the default rate (10 Hz) has no line of its own */
    autopilot_defaults(a);
    TRY(scn_get_sub(p, top, "trajectory", 0, &n));
    if (n == NULL) {
        return SCN_OK;
    }
    TRY(scn_map_open(p, n, "trajectory", keys, &mv));
    mv.line = scn_map_key_line(top, "trajectory");
    TRY(scn_get_range(p, &mv, "rate_hz", 0, 0.0, 1, 1000.0, 0, &sc->traj_rate_hz, NULL));
    sc->line_rate_hz = scn_map_find(&mv, "rate_hz") != NULL ? scn_map_value_line(&mv, "rate_hz")
                                                        : mv.line;
    TRY(scn_get_sub(p, &mv, "autopilot", 0, &apn));
    if (apn == NULL) {
        return SCN_OK;
    }
    TRY(scn_map_open(p, apn, "trajectory.autopilot", apkeys, &ap));
    ap.line = scn_map_key_line(&mv, "autopilot");
    TRY(scn_get_range(p, &ap, "roll_tau_s", 0, 0.0, 1, 10.0, 0, &a->roll_tau_s, NULL));
    TRY(scn_get_range(p, &ap, "roll_rate_max_deg_s", 0, 0.0, 1, 720.0, 0, &v, &have));
    if (have) {
        TRY(scn_convert_key(p, &ap, "roll_rate_max_deg_s", v, SIM_DEG, "deg/s", "rad/s",
                            &a->roll_rate_max_rps));
    }
    TRY(scn_get_range(p, &ap, "load_tau_s", 0, 0.0, 1, 10.0, 0, &a->load_tau_s, NULL));
    TRY(scn_get_range(p, &ap, "g_onset_max_g_s", 0, 0.0, 1, 50.0, 0, &a->g_onset_max_gps, NULL));
    TRY(scn_get_range(p, &ap, "fpa_tau_s", 0, 0.0, 1, 60.0, 0, &a->fpa_tau_s, NULL));
    TRY(scn_get_range(p, &ap, "speed_tau_s", 0, 0.0, 1, 600.0, 0, &a->speed_tau_s, NULL));
    TRY(scn_get_range(p, &ap, "accel_tau_s", 0, 0.0, 1, 60.0, 0, &a->accel_tau_s, NULL));
    TRY(scn_get_range(p, &ap, "accel_max_fps2", 0, 0.0, 1, 200.0, 0, &a->accel_max_fps2, NULL));
    TRY(scn_get_range(p, &ap, "max_fpa_deg", 0, 0.0, 1, FPA_MAX_DEG, 0, &v, &have));
    if (have) {
        TRY(scn_convert_key(p, &ap, "max_fpa_deg", v, SIM_DEG, "deg", "rad", &a->max_fpa_rad));
    }
    TRY(scn_get_range(p, &ap, "n_min", 0, LOAD_MIN_G, 0, 1.0, 1, &a->n_min, NULL));
    TRY(scn_get_range(p, &ap, "n_max", 0, 1.0, 1, LOAD_MAX_G, 0, &a->n_max, NULL));
    TRY(scn_get_range(p, &ap, "hold_bank_max_deg", 0, 0.0, 1, 90.0, 1, &v, &have));
    if (have) {
        TRY(scn_convert_key(p, &ap, "hold_bank_max_deg", v, SIM_DEG, "deg", "rad",
                            &a->hold_bank_max_rad));
    }
    TRY(scn_get_range(p, &ap, "heading_tol_deg", 0, 0.0, 1, 45.0, 0, &v, &have));
    if (have) {
        TRY(scn_convert_key(p, &ap, "heading_tol_deg", v, SIM_DEG, "deg", "rad",
                            &a->heading_tol_rad));
    }
    TRY(scn_get_range(p, &ap, "alt_tol_ft", 0, 0.0, 1, 10000.0, 0, &a->alt_tol_ft, NULL));
    TRY(scn_get_range(p, &ap, "speed_tol_fps", 0, 0.0, 1, 100.0, 0, &a->speed_tol_fps, NULL));
    TRY(scn_get_range(p, &ap, "goal_timeout_s", 0, 0.0, 1, 86400.0, 0, &a->goal_timeout_s, NULL));
    return scn_get_int(p, &ap, "substeps", 0, 1, 1000, &a->substeps);
}

static int parse_jamming(pctx *p, const mapview *top, sim_scenario *sc)
{
    static const char *const keys[] = {"start_s", "end_s", NULL};
    yaml_node_t *n;
    yaml_node_item_t *it;
    size_t i = 0;
    sc->n_jam = 0;
    TRY(scn_get_sub(p, top, "jamming", 0, &n));
    if (n == NULL || (n->type == YAML_SCALAR_NODE && scn_is_null_scalar(n))) {
        return SCN_OK;
    }
    if (n->type != YAML_SEQUENCE_NODE) {
        return scn_fail(p, scn_node_line(n), "jamming",
                        "expected a list of {start_s, end_s} windows");
    }
    for (it = n->data.sequence.items.start; it < n->data.sequence.items.top; ++it, ++i) {
        yaml_node_t *wn = yaml_document_get_node(p->doc, *it);
        char field[FIELD_MAX];
        mapview mv;
        sim_jam_window *w;
        (void)snprintf(field, sizeof field, "jamming[%lu]", (unsigned long)i);
        if (i >= SIM_MAX_JAM) {
            return scn_fail(p, scn_node_line(wn), "jamming", "more than %d windows", SIM_MAX_JAM);
        }
        w = &sc->jam[i];
        TRY(scn_map_open(p, wn, field, keys, &mv));
        TRY(scn_get_num(p, &mv, "start_s", 1, &w->start_s, NULL));
        TRY(scn_get_num(p, &mv, "end_s", 1, &w->end_s, NULL));
        w->line = scn_node_line(wn);
        if (w->start_s < 0.0 || w->start_s >= sc->duration_s) {
            char f[FIELD_MAX];
            scn_join(f, sizeof f, field, "start_s");
            return scn_fail(p, scn_map_value_line(&mv, "start_s"), f,
                            "window [%g, %g] s lies outside the mission [0, %g] s", w->start_s,
                            w->end_s, sc->duration_s);
        }
        if (w->end_s > sc->duration_s) {
            char f[FIELD_MAX];
            scn_join(f, sizeof f, field, "end_s");
            return scn_fail(p, scn_map_value_line(&mv, "end_s"), f,
                            "window [%g, %g] s lies outside the mission [0, %g] s", w->start_s,
                            w->end_s, sc->duration_s);
        }
        if (!(w->end_s > w->start_s)) {
            char f[FIELD_MAX];
            scn_join(f, sizeof f, field, "end_s");
            return scn_fail(p, scn_map_value_line(&mv, "end_s"), f,
                            "must be after start_s (got [%g, %g] s)", w->start_s, w->end_s);
        }
    }
    sc->n_jam = i;
    return SCN_OK;
}

/* The report's statistics windows (docs/spec/results.md section 1): pre-jamming statistics
 * from 100 s, the altitude minimum after the figure eight (400 s), the
 * e_po estimates of Table 4-1 at 700, 800, ..., 1100 s. */
#define STATS_PRE_JAM_START_S 100.0
#define STATS_ALT_MIN_AFTER_S 400.0
#define STATS_N_TABLE_4_1 5
#define STATS_TABLE_4_1_FIRST_S 700.0
#define STATS_TABLE_4_1_STEP_S 100.0

static void stats_defaults(sim_stats_windows *w)
{
    size_t k;
    memset(w, 0, sizeof *w);
    w->pre_jam_start_s = STATS_PRE_JAM_START_S;
    w->alt_min_after_s = STATS_ALT_MIN_AFTER_S;
    w->n_report_times = STATS_N_TABLE_4_1;
    for (k = 0; k < STATS_N_TABLE_4_1; ++k) {
        w->report_times_s[k] = STATS_TABLE_4_1_FIRST_S + STATS_TABLE_4_1_STEP_S * (double)k;
    }
}

/* statistics.report_times_s: 1..SIM_MAX_REPORT_TIMES increasing times
 * within the mission. */
static int parse_report_times(pctx *p, const mapview *mv, sim_scenario *sc)
{
    static const char field[] = "statistics.report_times_s";
    sim_stats_windows *w = &sc->stats;
    yaml_node_t *n = scn_map_find(mv, "report_times_s");
    yaml_node_item_t *it;
    size_t i = 0;
    if (n == NULL) {
        return SCN_OK;
    }
    if (n->type != YAML_SEQUENCE_NODE) {
        return scn_fail(p, scn_node_line(n), field, "expected a list of times in s");
    }
    for (it = n->data.sequence.items.start; it < n->data.sequence.items.top; ++it, ++i) {
        yaml_node_t *tn = yaml_document_get_node(p->doc, *it);
        char f[FIELD_MAX];
        double t;
        (void)snprintf(f, sizeof f, "%s[%lu]", field, (unsigned long)i);
        if (i >= SIM_MAX_REPORT_TIMES) {
            return scn_fail(p, scn_node_line(tn), field, "more than %d times",
                            SIM_MAX_REPORT_TIMES);
        }
        TRY(scn_node_number(p, tn, f, &t));
        if (t < 0.0 || t > sc->duration_s) {
            return scn_fail(p, scn_node_line(tn), f,
                            "time %g s lies outside the mission [0, %g] s", t, sc->duration_s);
        }
        if (i > 0 && !(t > w->report_times_s[i - 1])) {
            return scn_fail(p, scn_node_line(tn), f, "times must increase (%g after %g)", t,
                            w->report_times_s[i - 1]);
        }
        w->report_times_s[i] = t;
    }
    if (i == 0) {
        return scn_fail(p, scn_node_line(n), field,
                        "empty list (give at least one time, or leave the key out)");
    }
    w->n_report_times = i;
    for (; i < SIM_MAX_REPORT_TIMES; ++i) {
        w->report_times_s[i] = 0.0;   /* no trace of the defaults beyond the list */
    }
    return SCN_OK;
}

/* statistics: optional; each key absent keeps the report's value. */
static int parse_statistics(pctx *p, const mapview *top, sim_scenario *sc)
{
    static const char *const keys[] = {"pre_jamming_start_s", "altitude_minimum_after_s",
                                       "report_times_s", NULL};
    sim_stats_windows *w = &sc->stats;
    yaml_node_t *n;
    mapview mv;
    int given = 0;
    stats_defaults(w);
    TRY(scn_get_sub(p, top, "statistics", 0, &n));
    if (n == NULL || (n->type == YAML_SCALAR_NODE && scn_is_null_scalar(n))) {
        return SCN_OK;
    }
    TRY(scn_map_open(p, n, "statistics", keys, &mv));
    TRY(scn_get_range(p, &mv, "pre_jamming_start_s", 0, 0.0, 0, sc->duration_s, 0,
                      &w->pre_jam_start_s, &given));
    if (given && sc->n_jam > 0 && w->pre_jam_start_s >= sc->jam[0].start_s) {
        /* the window ends where the first jamming window starts (mission_stats.c) */
        return scn_fail(p, scn_map_value_line(&mv, "pre_jamming_start_s"),
                        "statistics.pre_jamming_start_s",
                        "%g s is not before the first jamming start_s %g s (line %d): the "
                        "pre-jamming window would be empty",
                        w->pre_jam_start_s, sc->jam[0].start_s, sc->jam[0].line);
    }
    TRY(scn_get_range(p, &mv, "altitude_minimum_after_s", 0, 0.0, 0, sc->duration_s, 0,
                      &w->alt_min_after_s, NULL));
    return parse_report_times(p, &mv, sc);
}

static int parse_vertical(pctx *p, const mapview *top, sim_scenario *sc)
{
    static const char *const keys[] = {"k1_per_s", "k2_per_s2", "k3_per_s3", NULL};
    yaml_node_t *n;
    mapview mv;
    TRY(scn_get_sub(p, top, "vertical_channel", 1, &n));
    TRY(scn_map_open(p, n, "vertical_channel", keys, &mv));
    mv.line = scn_map_key_line(top, "vertical_channel");
    TRY(scn_get_range(p, &mv, "k1_per_s", 1, 0.0, 0, HUGE_VAL, 0, &sc->k1_ps, NULL));
    TRY(scn_get_range(p, &mv, "k2_per_s2", 1, 0.0, 0, HUGE_VAL, 0, &sc->k2_ps2, NULL));
    TRY(scn_get_range(p, &mv, "k3_per_s3", 1, 0.0, 0, HUGE_VAL, 0, &sc->k3_ps3, NULL));
    sc->line_k1 = scn_map_key_line(&mv, "k1_per_s");
    sc->line_k2 = scn_map_key_line(&mv, "k2_per_s2");
    sc->line_k3 = scn_map_key_line(&mv, "k3_per_s3");
    return SCN_OK;
}

static int parse_gps(pctx *p, const mapview *top, sim_scenario *sc)
{
    static const char *const keys[] = {"sigma_pr_ft", "sigma_prr_fps", "measurement_interval_s",
                                       "reselection_interval_s", "elevation_mask_deg",
                                       "constellation", NULL};
    static const char *const ckeys[] = {"planes", "sats_per_plane", "inclination_deg",
                                        "period_s", "plane_spacing_deg", "phase_step_deg",
                                        "raan0_deg", "u0_deg", NULL};
    yaml_node_t *n, *cn;
    mapview mv, cv;
    double v;
    sim_constellation_cfg *c = &sc->constellation;
    TRY(scn_get_sub(p, top, "gps", 1, &n));
    TRY(scn_map_open(p, n, "gps", keys, &mv));
    mv.line = scn_map_key_line(top, "gps");
    TRY(scn_get_range(p, &mv, "sigma_pr_ft", 1, 0.0, 1, HUGE_VAL, 0, &sc->sigma_pr_ft, NULL));
    TRY(scn_get_range(p, &mv, "sigma_prr_fps", 1, 0.0, 1, HUGE_VAL, 0, &sc->sigma_prr_fps, NULL));
    sc->line_sigma_pr = scn_map_key_line(&mv, "sigma_pr_ft");
    sc->line_sigma_prr = scn_map_key_line(&mv, "sigma_prr_fps");
    TRY(scn_get_range(p, &mv, "measurement_interval_s", 1, 0.0, 1, HUGE_VAL, 0,
                      &sc->meas_interval_s, NULL));
    TRY(scn_get_range(p, &mv, "reselection_interval_s", 1, 0.0, 1, HUGE_VAL, 0,
                      &sc->reselect_interval_s, NULL));
    TRY(scn_get_range(p, &mv, "elevation_mask_deg", 1, 0.0, 0, 90.0, 1, &v, NULL));
    TRY(scn_convert_key(p, &mv, "elevation_mask_deg", v, SIM_DEG, "deg", "rad",
                        &sc->elev_mask_rad));
    sc->line_elev_mask = scn_map_value_line(&mv, "elevation_mask_deg");
    TRY(scn_get_sub(p, &mv, "constellation", 1, &cn));
    sc->line_constellation = scn_node_line(cn);
    TRY(scn_map_open(p, cn, "gps.constellation", ckeys, &cv));
    cv.line = scn_map_key_line(&mv, "constellation");
    TRY(scn_get_int(p, &cv, "planes", 1, 1, 64, &c->planes));
    if (c->planes != CONST_NPLANE) {
        /* host_sim/constellation.h builds exactly this shape; accepting
         * another number would fly a constellation the file does not describe */
        return scn_fail(p, scn_map_value_line(&cv, "planes"), "gps.constellation.planes",
                        "the simulator's constellation has %d planes (host_sim/constellation.h), "
                        "got %d",
                        CONST_NPLANE, c->planes);
    }
    TRY(scn_get_int(p, &cv, "sats_per_plane", 1, 1, 64, &c->sats_per_plane));
    if (c->sats_per_plane != CONST_PER_PLANE) {
        return scn_fail(p, scn_map_value_line(&cv, "sats_per_plane"),
                        "gps.constellation.sats_per_plane",
                        "the simulator's constellation has %d satellites per plane "
                        "(host_sim/constellation.h), got %d",
                        CONST_PER_PLANE, c->sats_per_plane);
    }
    TRY(scn_get_range(p, &cv, "inclination_deg", 1, 0.0, 0, 180.0, 0, &v, NULL));
    TRY(scn_convert_key(p, &cv, "inclination_deg", v, SIM_DEG, "deg", "rad", &c->inclination_rad));
    TRY(scn_get_range(p, &cv, "period_s", 1, 0.0, 1, HUGE_VAL, 0, &c->period_s, NULL));
    {
        /* A circular orbit of this period has radius cbrt(GM (T / 2 pi)^2)
         * (Kepler's third law, as constellation_init): it must clear the
         * earth, or no satellite is ever in view. */
        double min_period_s = 2.0 * SIM_PI * sqrt(SIM_WGS84_A_FT * SIM_WGS84_A_FT *
                                                  SIM_WGS84_A_FT / SIM_WGS84_GM_FT3S2);
        if (!(c->period_s > min_period_s)) {
            return scn_fail(p, scn_map_value_line(&cv, "period_s"), "gps.constellation.period_s",
                            "an orbit of period %g s lies inside the earth (circular orbits need "
                            "a period > %.0f s)",
                            c->period_s, min_period_s);
        }
    }
    TRY(scn_get_num(p, &cv, "plane_spacing_deg", 1, &v, NULL));
    TRY(scn_convert_key(p, &cv, "plane_spacing_deg", v, SIM_DEG, "deg", "rad",
                        &c->plane_spacing_rad));
    TRY(scn_get_num(p, &cv, "phase_step_deg", 1, &v, NULL));
    TRY(scn_convert_key(p, &cv, "phase_step_deg", v, SIM_DEG, "deg", "rad", &c->phase_step_rad));
    TRY(scn_get_num(p, &cv, "raan0_deg", 1, &v, NULL));
    TRY(scn_convert_key(p, &cv, "raan0_deg", v, SIM_DEG, "deg", "rad", &c->raan0_rad));
    TRY(scn_get_num(p, &cv, "u0_deg", 1, &v, NULL));
    TRY(scn_convert_key(p, &cv, "u0_deg", v, SIM_DEG, "deg", "rad", &c->u0_rad));
    return SCN_OK;
}

/* The file's words for design C's e_seff model (igi_alt_c_model order,
 * from IGI_ALT_C_RANDOM_WALK = 1). */
static const char *const alt_c_model_words[] = {"random_walk", "random_constant"};

/* filter.design_c: optional; scale_factor random_walk (the report's filter C,
 * Eq. 3-19 with the noise of Eq. 3-27) or random_constant (Myers and Butler's
 * design, Q = 0; Sections I, 3.4, V). */
static int parse_design_c(pctx *p, const mapview *mv, sim_scenario *sc)
{
    static const char *const keys[] = {"scale_factor", NULL};
    yaml_node_t *n, *s;
    mapview cv;
    int w = 0;
    TRY(scn_get_sub(p, mv, "design_c", 0, &n));
    if (n == NULL) {
        return SCN_OK;
    }
    TRY(scn_map_open(p, n, "filter.design_c", keys, &cv));
    cv.line = scn_map_key_line(mv, "design_c");
    s = scn_map_find(&cv, "scale_factor");
    if (s != NULL) {
        TRY(scn_node_word(p, s, "filter.design_c.scale_factor", alt_c_model_words, 2u, &w));
        sc->alt_c_model = (w == 0) ? IGI_ALT_C_RANDOM_WALK : IGI_ALT_C_RANDOM_CONSTANT;
    }
    return SCN_OK;
}

const char *scenario_alt_c_model_name(igi_alt_c_model model)
{
    if (model == IGI_ALT_C_RANDOM_WALK) {
        return alt_c_model_words[0];
    }
    return model == IGI_ALT_C_RANDOM_CONSTANT ? alt_c_model_words[1] : NULL;
}

/* The keys of enum sim_filter_key: the mapping they sit in, the key, and
 * whether 0 is refused (a correlation distance divides). */
static const struct {
    const char *dotted;
    const char *key;
    int zero_refused;
} filter_keys[SIM_N_FILTER_KEYS] = {
    {"filter.sigma_baro_ft", "sigma_baro_ft", 0},
    {"filter.tilt_q_floor_rad2ps", "tilt_q_floor_rad2ps", 0},
    {"filter.design_d.sigma0_abh_fps2", "sigma0_abh_fps2", 0},
    {"filter.design_d.n_abh_fps2sq_ps", "n_abh_fps2sq_ps", 0},
    {"filter.design_d.sigma_mis_v_rad", "sigma_mis_v_rad", 0},
    {"filter.design_d.sigma_mis_h_rad", "sigma_mis_h_rad", 0},
    {"filter.design_d.sigma_gz_fps2", "sigma_gz_fps2", 0},
    {"filter.design_d.d_gz_ft", "d_gz_ft", 1},
    {"filter.design_d.sigma0_csp", "sigma0_csp", 0},
    {"filter.design_d.sigma_ge_fps2", "sigma_ge_fps2", 0},
    {"filter.design_d.sigma_gn_fps2", "sigma_gn_fps2", 0},
    {"filter.design_d.d_gh_ft", "d_gh_ft", 1},
};

const char *scenario_filter_key_name(int k)
{
    return (k >= 0 && k < (int)SIM_N_FILTER_KEYS) ? filter_keys[k].dotted : NULL;
}

/* Filter key k of mapping mv when present: a number >= 0 (> 0 where 0 is
 * refused); the filter's igi_filter_config_check applies its own bounds
 * later, reported at this key (mission_designs.h). */
static int get_filter_key(pctx *p, const mapview *mv, int k, sim_scenario *sc)
{
    sim_filter_value *fv = &sc->filter_values[k];
    double v = 0.0;
    int have = 0;
    TRY(scn_get_range(p, mv, filter_keys[k].key, 0, 0.0, filter_keys[k].zero_refused, HUGE_VAL,
                      0, &v, &have));
    if (have) {
        fv->set = 1;
        fv->value = v;
        fv->line = scn_map_key_line(mv, filter_keys[k].key);
    }
    return SCN_OK;
}

/* filter.design_d: optional; design D's model constants (igi/filter.h). */
static int parse_design_d(pctx *p, const mapview *mv, sim_scenario *sc)
{
    static const char *const keys[] = {"sigma0_abh_fps2", "n_abh_fps2sq_ps", "sigma_mis_v_rad",
                                       "sigma_mis_h_rad", "sigma_gz_fps2", "d_gz_ft",
                                       "sigma0_csp", "sigma_ge_fps2", "sigma_gn_fps2",
                                       "d_gh_ft", NULL};
    yaml_node_t *n;
    mapview dv;
    int k;
    TRY(scn_get_sub(p, mv, "design_d", 0, &n));
    if (n == NULL) {
        return SCN_OK;
    }
    TRY(scn_map_open(p, n, "filter.design_d", keys, &dv));
    dv.line = scn_map_key_line(mv, "design_d");
    for (k = (int)SIM_FK_D_SIGMA0_ABH; k < (int)SIM_N_FILTER_KEYS; ++k) {
        TRY(get_filter_key(p, &dv, k, sc));
    }
    return SCN_OK;
}

static int parse_filter(pctx *p, const mapview *top, sim_scenario *sc)
{
    static const char *const keys[] = {"innovation_gate", "linearization", "design_c",
                                       "sigma_baro_ft", "tilt_q_floor_rad2ps", "design_d", NULL};
    static const char *const gkeys[] = {"enabled", "sigma", NULL};
    yaml_node_t *n, *g, *l;
    mapview mv, gv;
    /* the words are the stream library's (one table for every reader) */
    const char *const lin[] = {stream_linearization_name(IGI_LIN_LEGACY),
                               stream_linearization_name(IGI_LIN_BEST_ESTIMATE)};
    int w = 0;
    sc->gate_enabled = 0;
    sc->gate_sigma = 5.0;
    sc->linearization = IGI_LIN_LEGACY;
    sc->alt_c_model = IGI_ALT_C_RANDOM_WALK;
    TRY(scn_get_sub(p, top, "filter", 0, &n));
    if (n == NULL) {
        return SCN_OK;
    }
    TRY(scn_map_open(p, n, "filter", keys, &mv));
    mv.line = scn_map_key_line(top, "filter");
    TRY(scn_get_sub(p, &mv, "innovation_gate", 0, &g));
    if (g != NULL) {
        yaml_node_t *en;
        TRY(scn_map_open(p, g, "filter.innovation_gate", gkeys, &gv));
        gv.line = scn_map_key_line(&mv, "innovation_gate");
        en = scn_map_find(&gv, "enabled");
        if (en == NULL) {
            return scn_fail(p, gv.line, "filter.innovation_gate.enabled",
                            "required field missing");
        }
        TRY(scn_node_bool(p, en, "filter.innovation_gate.enabled", &sc->gate_enabled));
        TRY(scn_get_range(p, &gv, "sigma", sc->gate_enabled, 0.0, 1, HUGE_VAL, 0, &sc->gate_sigma,
                          NULL));
    }
    l = scn_map_find(&mv, "linearization");
    if (l != NULL) {
        TRY(scn_node_word(p, l, "filter.linearization", lin, 2u, &w));
        (void)stream_linearization_parse(lin[w], &sc->linearization);
    }
    TRY(get_filter_key(p, &mv, (int)SIM_FK_SIGMA_BARO, sc));
    TRY(get_filter_key(p, &mv, (int)SIM_FK_TILT_Q_FLOOR, sc));
    TRY(parse_design_c(p, &mv, sc));
    return parse_design_d(p, &mv, sc);
}

/* measurements: optional; the baro altimeter reading's white noise
 * (sigma_baro_ft, default 10 ft, >= 0; 0: a noiseless reading). */
static int parse_measurements(pctx *p, const mapview *top, sim_scenario *sc)
{
    static const char *const keys[] = {"sigma_baro_ft", NULL};
    yaml_node_t *n;
    mapview mv;
    int have = 0;
    sc->sigma_baro_ft = SIM_DEFAULT_SIGMA_BARO_FT;
    sc->line_sigma_baro = 1;
    TRY(scn_get_sub(p, top, "measurements", 0, &n));
    if (n == NULL) {
        return SCN_OK;
    }
    TRY(scn_map_open(p, n, "measurements", keys, &mv));
    mv.line = scn_map_key_line(top, "measurements");
    TRY(scn_get_range(p, &mv, "sigma_baro_ft", 0, 0.0, 0, HUGE_VAL, 0, &sc->sigma_baro_ft,
                      &have));
    if (have) {
        sc->line_sigma_baro = scn_map_value_line(&mv, "sigma_baro_ft");
    }
    return SCN_OK;
}

static int parse_random(pctx *p, const mapview *top, sim_scenario *sc)
{
    static const char *const keys[] = {"seed", NULL};
    yaml_node_t *n, *s;
    mapview mv;
    TRY(scn_get_sub(p, top, "random", 1, &n));
    TRY(scn_map_open(p, n, "random", keys, &mv));
    mv.line = scn_map_key_line(top, "random");
    s = scn_map_find(&mv, "seed");
    if (s == NULL) {
        return scn_fail(p, mv.line, "random.seed", "required field missing");
    }
    return scn_node_uint64(p, s, "random.seed", &sc->seed);
}

/* ------------------------------------------------------------------------ */

static int parse_document(pctx *p, sim_scenario *sc)
{
    static const char *const keys[] = {"name", "start", "duration_s", "trajectory",
                                       "maneuvers", "jamming", "statistics",
                                       "vertical_channel", "gps", "measurements", "filter",
                                       "random", "error_sources", NULL};
    yaml_node_t *root = yaml_document_get_root_node(p->doc);
    yaml_node_t *nn;
    mapview top;
    if (root == NULL) {
        return scn_fail(p, 1, "(document)", "empty scenario file");
    }
    TRY(scn_map_open(p, root, "", keys, &top));
    nn = scn_map_find(&top, "name");
    if (nn != NULL) {
        if (nn->type != YAML_SCALAR_NODE || scn_is_null_scalar(nn)) {
            return scn_fail(p, scn_node_line(nn), "name", "expected a text");
        }
        (void)snprintf(sc->name, sizeof sc->name, "%s", scn_scalar_text(nn));
    }
    TRY(parse_start(p, root, sc, &top));
    TRY(scn_get_num(p, &top, "duration_s", 1, &sc->duration_s, NULL));
    sc->line_duration = scn_map_value_line(&top, "duration_s");
    if (!(sc->duration_s > 0.0)) {
        return scn_fail(p, scn_map_value_line(&top, "duration_s"), "duration_s",
                        "must be > 0 (got %g)", sc->duration_s);
    }
    if (sc->duration_s > 86400.0) {
        return scn_fail(p, scn_map_value_line(&top, "duration_s"), "duration_s",
                        "must be <= 86400 s (got %g)", sc->duration_s);
    }
    TRY(parse_trajectory(p, &top, sc));
    TRY(scn_parse_maneuvers(p, &top, sc));
    TRY(parse_jamming(p, &top, sc));
    TRY(parse_statistics(p, &top, sc));
    TRY(parse_vertical(p, &top, sc));
    TRY(parse_gps(p, &top, sc));
    TRY(parse_measurements(p, &top, sc));
    TRY(parse_filter(p, &top, sc));
    TRY(parse_random(p, &top, sc));
    TRY(scn_parse_sources(p, &top, sc));
    return SCN_OK;
}

int scenario_load(const char *path, sim_scenario *out, char *err, size_t errlen)
{
    return scenario_load_with(path, NULL, 0, out, err, errlen);
}

/* The arguments of scenario_load_with but the file: SCN_OK or SCN_ERR_ARG. */
static int check_args(const char *path, const char *const *sets, size_t n_sets,
                      const sim_scenario *out, char *err, size_t errlen)
{
    size_t i;
    if (path == NULL || out == NULL || (sets == NULL && n_sets > 0)) {
        (void)snprintf(err, errlen, "scenario_load: NULL argument");
        return SCN_ERR_ARG;
    }
    if (n_sets > SCN_MAX_SETS) {
        (void)snprintf(err, errlen, "scenario_load: %lu overrides (--set), at most %d",
                       (unsigned long)n_sets, SCN_MAX_SETS);
        return SCN_ERR_ARG;
    }
    for (i = 0; i < n_sets; ++i) {
        if (sets[i] == NULL) {
            (void)snprintf(err, errlen, "scenario_load: override %lu is NULL", (unsigned long)i);
            return SCN_ERR_ARG;
        }
    }
    return SCN_OK;
}

int scenario_load_with(const char *path, const char *const *sets, size_t n_sets,
                       sim_scenario *out, char *err, size_t errlen)
{
    FILE *fp;
    yaml_parser_t parser;
    yaml_document_t doc;
    sim_scenario *tmp;
    scn_set set_info[SCN_MAX_SETS];
    pctx p;
    int rc;

    if (err == NULL || errlen == 0) {
        return SCN_ERR_ARG;
    }
    err[0] = '\0';
    rc = check_args(path, sets, n_sets, out, err, errlen);
    if (rc != SCN_OK) {
        return rc;
    }
    if (strlen(path) >= SIM_PATH_MAX) {
        /* sc->path names the file in every later message and in the outputs:
         * refuse rather than keep a truncated name */
        (void)snprintf(err, errlen,
                       "scenario file path too long (%lu characters, at most %d): %s",
                       (unsigned long)strlen(path), SIM_PATH_MAX - 1, path);
        return SCN_ERR_ARG;
    }
    /* a malformed override is refused whatever the file */
    rc = scn_sets_check(sets, n_sets, set_info, err, errlen);
    if (rc != SCN_OK) {
        return rc;
    }
    fp = fopen(path, "rb");
    if (fp == NULL) {
        (void)snprintf(err, errlen, "%s:0: field '(file)': cannot open: %s", path,
                       strerror(errno));
        return SCN_ERR_IO;
    }
    tmp = (sim_scenario *)calloc(1, sizeof *tmp);
    if (tmp == NULL) {
        (void)fclose(fp);   /* read only: nothing to lose */
        (void)snprintf(err, errlen, "%s:0: field '(file)': out of memory", path);
        return SCN_ERR_IO;
    }
    if (!yaml_parser_initialize(&parser)) {
        free(tmp);
        (void)fclose(fp);   /* read only: nothing to lose */
        (void)snprintf(err, errlen, "%s:0: field '(file)': cannot initialize libyaml", path);
        return SCN_ERR_IO;
    }
    yaml_parser_set_input_file(&parser, fp);
    if (!yaml_parser_load(&parser, &doc)) {
        const char *ctx = parser.context;
        (void)snprintf(err, errlen, "%s:%d: field '(document)': YAML syntax error: %s%s%s%s",
                       path, (int)parser.problem_mark.line + 1,
                       parser.problem != NULL ? parser.problem : "unknown problem",
                       ctx != NULL ? " (" : "", ctx != NULL ? ctx : "", ctx != NULL ? ")" : "");
        rc = SCN_ERR_SYNTAX;   /* an encoding error (reader) is a malformed file too */
        yaml_parser_delete(&parser);
        free(tmp);
        (void)fclose(fp);   /* read only: nothing to lose */
        return rc;
    }
    memcpy(tmp->path, path, strlen(path) + 1);   /* fits: checked above */
    memset(&p, 0, sizeof p);
    p.doc = &doc;
    p.path = path;
    p.err = err;
    p.errlen = errlen;
    p.sets = set_info;
    p.n_sets = n_sets;
    rc = scn_sets_apply(&doc, path, set_info, n_sets, err, errlen);
    if (rc == SCN_OK) {
        rc = parse_document(&p, tmp);
    }
    if (rc == SCN_OK) {
        /* A second document in the stream is a mistake, not an extension. */
        yaml_document_t doc2;
        if (!yaml_parser_load(&parser, &doc2)) {
            (void)snprintf(err, errlen, "%s:%d: field '(document)': YAML syntax error: %s",
                           path, (int)parser.problem_mark.line + 1,
                           parser.problem != NULL ? parser.problem : "unknown problem");
            rc = SCN_ERR_SYNTAX;
        } else {
            yaml_node_t *r2 = yaml_document_get_root_node(&doc2);
            if (r2 != NULL) {
                rc = scn_fail(&p, scn_node_line(r2), "(document)",
                              "a second YAML document: one scenario per file");
            }
            yaml_document_delete(&doc2);
        }
    }
    yaml_document_delete(&doc);
    yaml_parser_delete(&parser);
    (void)fclose(fp);   /* read only: nothing to lose */
    if (rc == SCN_OK) {
        memcpy(out, tmp, sizeof *out);
    }
    free(tmp);
    return rc;
}
