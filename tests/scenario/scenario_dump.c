/*
 * scenario_dump.c -- print what host_sim/scenario.c read from a scenario file,
 * one "key value" line per field (%.17g), or "ERROR <rc> <message>".
 * With --numbers LITERAL...: one line per literal, "OK <value %.17g>" or
 * "ERROR <reason>", as scenario_parse_number() reads it.
 * tools/scenario.py --compare-c runs it and compares with its own reading.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scenario.h"

static sim_scenario sc;

static void num(const char *key, double v)
{
    printf("%s %.17g\n", key, v);
}

static void numi(const char *prefix, size_t i, const char *key, double v)
{
    printf("%s[%lu].%s %.17g\n", prefix, (unsigned long)i, key, v);
}

static void src(const char *name, const char *key, double v)
{
    printf("sources.%s.%s %.17g\n", name, key, v);
}

int main(int argc, char **argv)
{
    char err[1024];
    size_t i, k;
    int rc;
    if (argc >= 2 && strcmp(argv[1], "--numbers") == 0) {
        int a;
        for (a = 2; a < argc; ++a) {
            double v = 0.0;
            if (scenario_parse_number(argv[a], &v, err, sizeof err) == SCN_OK) {
                printf("OK %.17g\n", v);
            } else {
                printf("ERROR %s\n", err);
            }
        }
        return 0;
    }
    if (argc != 2) {
        fprintf(stderr, "usage: scenario_dump FILE | --numbers LITERAL...\n");
        return 2;
    }
    rc = scenario_load(argv[1], &sc, err, sizeof err);
    if (rc != SCN_OK) {
        printf("ERROR %d %s\n", rc, err);
        return 0;
    }
    num("lat0_rad", sc.lat0_rad);
    num("lon0_rad", sc.lon0_rad);
    num("alt0_ft", sc.alt0_ft);
    num("speed0_fps", sc.speed0_fps);
    num("heading0_rad", sc.heading0_rad);
    num("gps_epoch_s", sc.gps_epoch_s);
    num("duration_s", sc.duration_s);
    num("traj_rate_hz", sc.traj_rate_hz);
    num("autopilot.roll_tau_s", sc.autopilot.roll_tau_s);
    num("autopilot.roll_rate_max_rps", sc.autopilot.roll_rate_max_rps);
    num("autopilot.load_tau_s", sc.autopilot.load_tau_s);
    num("autopilot.g_onset_max_gps", sc.autopilot.g_onset_max_gps);
    num("autopilot.fpa_tau_s", sc.autopilot.fpa_tau_s);
    num("autopilot.speed_tau_s", sc.autopilot.speed_tau_s);
    num("autopilot.accel_tau_s", sc.autopilot.accel_tau_s);
    num("autopilot.accel_max_fps2", sc.autopilot.accel_max_fps2);
    num("autopilot.max_fpa_rad", sc.autopilot.max_fpa_rad);
    num("autopilot.n_min", sc.autopilot.n_min);
    num("autopilot.n_max", sc.autopilot.n_max);
    num("autopilot.hold_bank_max_rad", sc.autopilot.hold_bank_max_rad);
    num("autopilot.heading_tol_rad", sc.autopilot.heading_tol_rad);
    num("autopilot.alt_tol_ft", sc.autopilot.alt_tol_ft);
    num("autopilot.speed_tol_fps", sc.autopilot.speed_tol_fps);
    num("autopilot.goal_timeout_s", sc.autopilot.goal_timeout_s);
    num("autopilot.substeps", (double)sc.autopilot.substeps);
    num("n_maneuvers", (double)sc.n_maneuvers);
    for (i = 0; i < sc.n_maneuvers; ++i) {
        const sim_maneuver *m = &sc.maneuvers[i];
        numi("maneuvers", i, "kind", (double)m->kind);
        numi("maneuvers", i, "line", (double)m->line);
        numi("maneuvers", i, "duration_s", m->duration_s);
        numi("maneuvers", i, "until_t_s", m->until_t_s);
        numi("maneuvers", i, "bank_rad", m->bank_rad);
        numi("maneuvers", i, "has_heading_change", (double)m->has_heading_change);
        numi("maneuvers", i, "heading_change_rad", m->heading_change_rad);
        numi("maneuvers", i, "has_heading", (double)m->has_heading);
        numi("maneuvers", i, "heading_rad", m->heading_rad);
        numi("maneuvers", i, "direction", (double)m->direction);
        numi("maneuvers", i, "amplitude_rad", m->amplitude_rad);
        numi("maneuvers", i, "swings", (double)m->swings);
        numi("maneuvers", i, "has_alt", (double)m->has_alt);
        numi("maneuvers", i, "alt_ft", m->alt_ft);
        numi("maneuvers", i, "has_max_fpa", (double)m->has_max_fpa);
        numi("maneuvers", i, "max_fpa_rad", m->max_fpa_rad);
        numi("maneuvers", i, "fpa_rad", m->fpa_rad);
        numi("maneuvers", i, "load_factor", m->load_factor);
        numi("maneuvers", i, "has_n_limits", (double)m->has_n_limits);
        numi("maneuvers", i, "n_min", m->n_min);
        numi("maneuvers", i, "n_max", m->n_max);
        numi("maneuvers", i, "has_speed", (double)m->has_speed);
        numi("maneuvers", i, "speed_fps", m->speed_fps);
        numi("maneuvers", i, "has_accel", (double)m->has_accel);
        numi("maneuvers", i, "accel_fps2", m->accel_fps2);
    }
    for (i = 0; i < (size_t)TS_COUNT; ++i) {
        const sim_source *s = &sc.sources[i];
        const char *nm = scenario_state_name((int)i);
        src(nm, "x0", s->x0);
        src(nm, "model", (double)s->model);
        src(nm, "sigma", s->sigma);
        src(nm, "beta_ps", s->beta_ps);
        src(nm, "corr_dist_ft", s->corr_dist_ft);
        src(nm, "q_density", s->q_density);
        src(nm, "draw_x0", (double)s->draw_x0);
        src(nm, "sigma0", s->sigma0);
        src(nm, "x0_rule", (double)sc.x0_rule[i]);
        src(nm, "line", (double)sc.source_line[i]);
        src(nm, "table_len", (double)s->table_len);
        for (k = 0; k < s->table_len; ++k) {
            printf("sources.%s.table[%lu] %.17g %.17g\n", nm, (unsigned long)k, s->table_t_s[k],
                   s->table_val[k]);
        }
    }
    num("k1_ps", sc.k1_ps);
    num("k2_ps2", sc.k2_ps2);
    num("k3_ps3", sc.k3_ps3);
    num("sigma_pr_ft", sc.sigma_pr_ft);
    num("sigma_prr_fps", sc.sigma_prr_fps);
    num("meas_interval_s", sc.meas_interval_s);
    num("reselect_interval_s", sc.reselect_interval_s);
    num("elev_mask_rad", sc.elev_mask_rad);
    num("constellation.planes", (double)sc.constellation.planes);
    num("constellation.sats_per_plane", (double)sc.constellation.sats_per_plane);
    num("constellation.inclination_rad", sc.constellation.inclination_rad);
    num("constellation.period_s", sc.constellation.period_s);
    num("constellation.plane_spacing_rad", sc.constellation.plane_spacing_rad);
    num("constellation.phase_step_rad", sc.constellation.phase_step_rad);
    num("constellation.raan0_rad", sc.constellation.raan0_rad);
    num("constellation.u0_rad", sc.constellation.u0_rad);
    num("n_jam", (double)sc.n_jam);
    for (i = 0; i < sc.n_jam; ++i) {
        numi("jam", i, "start_s", sc.jam[i].start_s);
        numi("jam", i, "end_s", sc.jam[i].end_s);
        numi("jam", i, "line", (double)sc.jam[i].line);
    }
    num("gate_enabled", (double)sc.gate_enabled);
    num("gate_sigma", sc.gate_sigma);
    num("linearization", (double)sc.linearization);
    printf("seed %llu\n", (unsigned long long)sc.seed);
    num("line_start", (double)sc.line_start);
    num("line_gps_epoch", (double)sc.line_gps_epoch);
    num("line_constellation", (double)sc.line_constellation);
    num("line_elev_mask", (double)sc.line_elev_mask);
    num("line_maneuvers", (double)sc.line_maneuvers);
    printf("name %s\n", sc.name);
    return 0;
}
