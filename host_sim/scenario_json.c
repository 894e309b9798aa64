/*
 * scenario_json.c -- a loaded scenario written as JSON (scenario_json.h),
 * with the JSON writer of output.h.
 */
#include "scenario_json.h"

#include "igi_stream/record.h"
#include "output.h"
#include "sim_types.h"

/* An enum's word (scenario.h's tables); null for a value outside the enum. */
static void enum_word(json_writer *w, const char *key, const char *word)
{
    if (word != NULL) {
        json_string(w, key, word);
    } else {
        json_null(w, key);
    }
}

/* A value that the file may leave out: null when it did. */
static void opt_number(json_writer *w, const char *key, int have, double v)
{
    if (have) {
        json_number_exact(w, key, v);
    } else {
        json_null(w, key);
    }
}

static void write_start(json_writer *w, const sim_scenario *sc)
{
    json_begin_object(w, "start");
    json_number_exact(w, "lat_rad", sc->lat0_rad);
    json_number_exact(w, "lon_rad", sc->lon0_rad);
    json_number_exact(w, "alt_ft", sc->alt0_ft);
    json_number_exact(w, "speed_fps", sc->speed0_fps);
    json_number_exact(w, "heading_rad", sc->heading0_rad);
    json_number_exact(w, "gps_epoch_s", sc->gps_epoch_s);
    json_int(w, "line", sc->line_start);
    json_int(w, "line_gps_epoch", sc->line_gps_epoch);
    json_end_object(w);
    json_number_exact(w, "duration_s", sc->duration_s);
    json_int(w, "line_duration", sc->line_duration);
}

static void write_autopilot(json_writer *w, const sim_autopilot *ap)
{
    json_begin_object(w, "autopilot");
    json_number_exact(w, "roll_tau_s", ap->roll_tau_s);
    json_number_exact(w, "roll_rate_max_rps", ap->roll_rate_max_rps);
    json_number_exact(w, "load_tau_s", ap->load_tau_s);
    json_number_exact(w, "g_onset_max_g_per_s", ap->g_onset_max_gps);
    json_number_exact(w, "fpa_tau_s", ap->fpa_tau_s);
    json_number_exact(w, "speed_tau_s", ap->speed_tau_s);
    json_number_exact(w, "accel_tau_s", ap->accel_tau_s);
    json_number_exact(w, "accel_max_fps2", ap->accel_max_fps2);
    json_number_exact(w, "max_fpa_rad", ap->max_fpa_rad);
    json_number_exact(w, "n_min_g", ap->n_min);
    json_number_exact(w, "n_max_g", ap->n_max);
    json_number_exact(w, "hold_bank_max_rad", ap->hold_bank_max_rad);
    json_number_exact(w, "heading_tol_rad", ap->heading_tol_rad);
    json_number_exact(w, "alt_tol_ft", ap->alt_tol_ft);
    json_number_exact(w, "speed_tol_fps", ap->speed_tol_fps);
    json_number_exact(w, "goal_timeout_s", ap->goal_timeout_s);
    json_int(w, "substeps", ap->substeps);
    json_end_object(w);
}

static void write_maneuver(json_writer *w, const sim_maneuver *m)
{
    json_begin_object(w, NULL);
    enum_word(w, "type", scenario_maneuver_name(m->kind));
    json_int(w, "line", m->line);
    json_number_exact(w, "duration_s", m->duration_s);
    json_number_exact(w, "until_t_s", m->until_t_s);
    json_number_exact(w, "bank_rad", m->bank_rad);
    opt_number(w, "heading_change_rad", m->has_heading_change, m->heading_change_rad);
    opt_number(w, "heading_rad", m->has_heading, m->heading_rad);
    json_int(w, "direction", m->direction);
    json_number_exact(w, "amplitude_rad", m->amplitude_rad);
    json_int(w, "swings", m->swings);
    opt_number(w, "alt_ft", m->has_alt, m->alt_ft);
    opt_number(w, "max_fpa_rad", m->has_max_fpa, m->max_fpa_rad);
    json_number_exact(w, "fpa_rad", m->fpa_rad);
    json_number_exact(w, "load_factor_g", m->load_factor);
    opt_number(w, "n_min_g", m->has_n_limits, m->n_min);
    opt_number(w, "n_max_g", m->has_n_limits, m->n_max);
    opt_number(w, "speed_fps", m->has_speed, m->speed_fps);
    opt_number(w, "accel_fps2", m->has_accel, m->accel_fps2);
    json_end_object(w);
}

static void write_trajectory(json_writer *w, const sim_scenario *sc)
{
    size_t i;
    json_begin_object(w, "trajectory");
    json_number_exact(w, "rate_hz", sc->traj_rate_hz);
    json_int(w, "line_rate_hz", sc->line_rate_hz);
    write_autopilot(w, &sc->autopilot);
    json_int(w, "line_maneuvers", sc->line_maneuvers);
    json_begin_array(w, "maneuvers");
    for (i = 0; i < sc->n_maneuvers && i < SIM_MAX_MANEUVERS; ++i) {
        write_maneuver(w, &sc->maneuvers[i]);
    }
    json_end_array(w);
    json_end_object(w);
}

/* One error source: its model and values in its state's unit (the table
 * of docs/scenario.md); rates and densities per second. */
static void write_source(json_writer *w, const sim_scenario *sc, int k)
{
    const sim_source *s = &sc->sources[k];
    size_t i;
    json_begin_object(w, scenario_state_name(k));
    json_int(w, "line", sc->source_line[k]);
    enum_word(w, "model", scenario_model_name(s->model));
    enum_word(w, "x0_rule", scenario_x0_rule_name(sc->x0_rule[k]));
    json_number_exact(w, "x0", s->x0);
    json_number_exact(w, "sigma", s->sigma);
    json_number_exact(w, "beta_per_s", s->beta_ps);
    json_number_exact(w, "corr_dist_ft", s->corr_dist_ft);
    json_number_exact(w, "q_density_per_s", s->q_density);
    json_int(w, "draw_x0", s->draw_x0);
    json_number_exact(w, "sigma0", s->sigma0);
    json_begin_array(w, "table_t_s_value");
    for (i = 0; i < s->table_len && i < SIM_MAX_TABLE; ++i) {
        json_begin_array(w, NULL);
        json_number_exact(w, NULL, s->table_t_s[i]);
        json_number_exact(w, NULL, s->table_val[i]);
        json_end_array(w);
    }
    json_end_array(w);
    json_end_object(w);
}

static void write_sources(json_writer *w, const sim_scenario *sc)
{
    double x0[TS_COUNT];
    int k;
    json_begin_object(w, "error_sources");
    for (k = 0; k < TS_COUNT; ++k) {
        write_source(w, sc, k);
    }
    json_end_object(w);
    /* The 54 initial values under the file's rules (Eqs. 2-15 to 2-18);
     * null when a source is drawn with the seed (the mission draws it). */
    if (scenario_initial_state(sc, NULL, x0) == SCN_OK) {
        json_begin_object(w, "initial_state");
        for (k = 0; k < TS_COUNT; ++k) {
            json_number_exact(w, scenario_state_name(k), x0[k]);
        }
        json_end_object(w);
    } else {
        json_null(w, "initial_state");
    }
}

static void write_gps(json_writer *w, const sim_scenario *sc)
{
    const sim_constellation_cfg *c = &sc->constellation;
    size_t i;
    json_begin_object(w, "gps");
    json_number_exact(w, "sigma_pr_ft", sc->sigma_pr_ft);
    json_number_exact(w, "sigma_prr_fps", sc->sigma_prr_fps);
    json_number_exact(w, "measurement_interval_s", sc->meas_interval_s);
    json_number_exact(w, "reselect_interval_s", sc->reselect_interval_s);
    json_number_exact(w, "elevation_mask_rad", sc->elev_mask_rad);
    json_int(w, "line_elevation_mask", sc->line_elev_mask);
    json_begin_object(w, "constellation");
    json_int(w, "planes", c->planes);
    json_int(w, "sats_per_plane", c->sats_per_plane);
    json_number_exact(w, "inclination_rad", c->inclination_rad);
    json_number_exact(w, "period_s", c->period_s);
    json_number_exact(w, "plane_spacing_rad", c->plane_spacing_rad);
    json_number_exact(w, "phase_step_rad", c->phase_step_rad);
    json_number_exact(w, "raan0_rad", c->raan0_rad);
    json_number_exact(w, "u0_rad", c->u0_rad);
    json_int(w, "line", sc->line_constellation);
    json_end_object(w);
    json_begin_array(w, "jamming");
    for (i = 0; i < sc->n_jam && i < SIM_MAX_JAM; ++i) {
        json_begin_object(w, NULL);
        json_number_exact(w, "start_s", sc->jam[i].start_s);
        json_number_exact(w, "end_s", sc->jam[i].end_s);
        json_int(w, "line", sc->jam[i].line);
        json_end_object(w);
    }
    json_end_array(w);
    json_end_object(w);
}

static void write_statistics(json_writer *w, const sim_stats_windows *st)
{
    size_t k;
    json_begin_object(w, "statistics");
    json_number_exact(w, "pre_jamming_start_s", st->pre_jam_start_s);
    json_number_exact(w, "altitude_minimum_after_s", st->alt_min_after_s);
    json_begin_array(w, "report_times_s");
    for (k = 0; k < st->n_report_times && k < SIM_MAX_REPORT_TIMES; ++k) {
        json_number_exact(w, NULL, st->report_times_s[k]);
    }
    json_end_array(w);
    json_end_object(w);
}

static void write_filter(json_writer *w, const sim_scenario *sc)
{
    json_begin_object(w, "baro_loop");
    json_number_exact(w, "k1_per_s", sc->k1_ps);
    json_number_exact(w, "k2_per_s2", sc->k2_ps2);
    json_number_exact(w, "k3_per_s3", sc->k3_ps3);
    json_end_object(w);
    json_begin_object(w, "filter");
    json_int(w, "gate_enabled", sc->gate_enabled);
    json_number_exact(w, "gate_sigma", sc->gate_sigma);
    json_string(w, "linearization",
                stream_linearization_name(sc->linearization));
    enum_word(w, "design_c_scale_factor", scenario_alt_c_model_name(sc->alt_c_model));
    {
        /* the configuration keys the file set (null: the filter's default) */
        int k;
        json_begin_object(w, "config");
        for (k = 0; k < (int)SIM_N_FILTER_KEYS; ++k) {
            const sim_filter_value *fv = &sc->filter_values[k];
            opt_number(w, scenario_filter_key_name(k) + 7, fv->set, fv->value);
        }
        json_end_object(w);
    }
    json_end_object(w);
    json_begin_object(w, "measurements");
    json_number_exact(w, "sigma_baro_ft", sc->sigma_baro_ft);
    json_end_object(w);
    json_u64(w, "seed", (unsigned long long)sc->seed);
    /* The constants the initial-value rules use (scenario_initial_state). */
    json_begin_object(w, "constants");
    json_number_exact(w, "g_fps2", SIM_G_FPS2);
    json_number_exact(w, "r_sphere_ft", SIM_R_SPHERE_FT);
    json_number_exact(w, "ug_fps2", SIM_UG_FPS2);
    json_end_object(w);
}

int scenario_json_write(const sim_scenario *sc, FILE *fp)
{
    json_writer w;
    if (sc == NULL || fp == NULL) {
        return SCN_ERR_ARG;
    }
    json_init(&w, fp);
    json_begin_object(&w, NULL);
    json_string(&w, "format", "igi scenario 1");
    json_string(&w, "path", sc->path);
    json_string(&w, "name", sc->name);
    write_start(&w, sc);
    write_trajectory(&w, sc);
    write_sources(&w, sc);
    write_gps(&w, sc);
    write_statistics(&w, &sc->stats);
    write_filter(&w, sc);
    json_end_object(&w);
    (void)fputc('\n', fp);
    return ferror(fp) ? SCN_ERR_IO : SCN_OK;
}
