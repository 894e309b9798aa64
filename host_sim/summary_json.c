/*
 * summary_json.c -- summary.json (summary_json.h); key order and number
 * formatting are part of the format (tools/ and the tests read it).
 */
#define _XOPEN_SOURCE 700 /* realpath */

#include "summary_json.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>

#include "igi_stream/record.h"
#include "output.h"

#define NAN_D ((double)NAN)

static double if_n(size_t n, double v)
{
    return n ? v : NAN_D;
}

static double if_held(const mis_design_stats *st, double v)
{
    return st->have_held ? v : NAN_D;
}

static void write_table_4_1(json_writer *w, const mis_stats *ms, const mis_design_stats *st)
{
    size_t k, n = ms->win.n_report_times;
    if (n > SIM_MAX_REPORT_TIMES) {
        n = SIM_MAX_REPORT_TIMES;
    }
    json_begin_array(w, "table_4_1");
    for (k = 0; k < n; ++k) {
        int have = st->t41_have[k];
        json_begin_object(w, NULL);
        json_number(w, "t_s", ms->win.report_times_s[k]);
        json_number(w, "true_e_po_ft", have ? st->t41_true[k] : NAN_D);
        json_number(w, "est_e_po_ft", have ? st->t41_est[k] : NAN_D);
        json_number(w, "err_ft", have ? st->t41_true[k] - st->t41_est[k] : NAN_D);
        json_end_object(w);
    }
    json_end_array(w);
}

static void write_prejam(json_writer *w, const mis_design_stats *st)
{
    size_t n = st->pre_n;
    json_number(w, "prejam_rms_east_ft", sqrt(mis_safe_div(st->pre_sum_e2, n)));
    json_number(w, "prejam_rms_north_ft", sqrt(mis_safe_div(st->pre_sum_n2, n)));
    json_number(w, "prejam_mean_east_ft", mis_safe_div(st->pre_sum_e, n));
    json_number(w, "prejam_mean_north_ft", mis_safe_div(st->pre_sum_n, n));
    json_number(w, "prejam_sigma_east_ft", mis_safe_div(st->pre_sum_sig_e, n));
    json_number(w, "prejam_sigma_north_ft", mis_safe_div(st->pre_sum_sig_n, n));
    json_number(w, "prejam_rms_dh_ft", sqrt(mis_safe_div(st->pre_sum_h2, n)));
    json_number(w, "prejam_sigma_dh_ft", mis_safe_div(st->pre_sum_sig_h, n));
    json_number(w, "prejam_mean_err_eps_e_arcsec", mis_safe_div(st->pre_sum_eps_e, n));
    json_number(w, "prejam_mean_err_eps_n_arcsec", mis_safe_div(st->pre_sum_eps_n, n));
    json_number(w, "early_rms_dve_fps", sqrt(mis_safe_div(st->early_sum_ve2, st->early_n)));
    json_number(w, "early_rms_dvn_fps", sqrt(mis_safe_div(st->early_sum_vn2, st->early_n)));
}

static void write_design(json_writer *w, const mis_stats *ms, const mis_run_info *info, int d)
{
    static const char *const group_name[MIS_N_GROUPS] = {
        "position", "velocity", "attitude", "clock", "altimeter", "gyro", "vertical_accel",
        "accelerometer"};
    const mis_design_stats *st = &ms->d[d];
    /* the accelerometer group is D's alone: A, B, C's keys stay the report's */
    const int n_groups = d == MIS_DESIGN_D ? MIS_N_GROUPS : MIS_G_ACC;
    int g;
    json_begin_object(w, mis_design_letter(d));
    json_int(w, "n_states", (long)info->n_states[d]);
    json_number(w, "jam_peak_abs_dh_ft", if_n(st->jam_n, st->jam_peak_abs_dh));
    json_number(w, "jam_min_dh_ft", if_n(st->jam_n, st->jam_min_dh));
    json_number(w, "jam_max_dh_ft", if_n(st->jam_n, st->jam_max_dh));
    json_number(w, "jam_peak_abs_dvz_fps", if_n(st->jam_n, st->jam_peak_abs_dvz));
    write_prejam(w, st);
    json_begin_object(w, "frac_within_1sigma");
    for (g = 0; g < n_groups; ++g) {
        json_number(w, group_name[g],
                    st->total[g] > 0 ? (double)st->within[g] / (double)st->total[g] : NAN_D);
    }
    json_end_object(w);
    json_int(w, "rejected_measurements", st->n_rejected);
    json_int(w, "accepted_measurements", st->n_accepted);
    json_number(w, "jam_peak_abs_err_alt_state", if_n(st->jam_n, st->jam_peak_abs_alt_err));
    if (mis_design_takes_baro(d)) {
        json_int(w, "baro_accepted", st->baro_accepted);
        json_int(w, "baro_rejected", st->baro_rejected);
        json_number(w, "baro_mean_nis", mis_safe_div(st->baro_sum_nis,
                                                     (size_t)st->baro_accepted));
    }
    if (d == MIS_DESIGN_A || d == MIS_DESIGN_D) {
        json_number(w, "held_e_po_ft", if_held(st, st->held_alt0));
        json_number(w, "held_e_hsf", if_held(st, st->held_alt1));
        json_number(w, "jam_end_sigma_e_hsf", if_held(st, st->end_jam_sigma_alt1));
        if (d == MIS_DESIGN_A) {
            write_table_4_1(w, ms, st);
        }
    } else if (d == MIS_DESIGN_B) {
        json_number(w, "held_e_bh_ft", if_held(st, st->held_alt0));
        json_number(w, "jam_end_sigma_e_bh_ft", if_held(st, st->end_jam_sigma_alt0));
    } else {
        json_number(w, "held_e_seff", if_held(st, st->held_alt0));
        json_number(w, "jam_end_sigma_e_seff", if_held(st, st->end_jam_sigma_alt0));
    }
    json_end_object(w);
}

static void write_header(json_writer *w, const mis_run_info *info)
{
    const sim_scenario *sc = info->sc;
#ifdef PATH_MAX
    char abs_path[PATH_MAX];
#else
    char abs_path[4096];
#endif
    int d;
    json_string(w, "generator", "igi-sim");
    json_string(w, "scenario", sc->path);
    json_string(w, "scenario_abs", realpath(sc->path, abs_path) != NULL ? abs_path : sc->path);
    json_string(w, "name", sc->name);
    json_u64(w, "seed", info->seed);
    json_string(w, "linearization", stream_linearization_name(info->lin));
    json_number(w, "gate_sigma", info->gate_sigma);
    json_begin_array(w, "designs");
    json_string(w, NULL, "none");
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (info->design_on[d]) {
            json_string(w, NULL, mis_design_letter(d));
        }
    }
    json_end_array(w);
}

static void write_mission(json_writer *w, const mis_stats *ms, const mis_run_info *info)
{
    size_t i;
    int k;
    json_begin_object(w, "mission");
    json_number(w, "duration_s", info->traj[info->n_samples - 1].t_s);
    json_int(w, "n_samples", (long)info->n_samples);
    json_int(w, "n_cycles", (long)info->n_cycles);
    json_number(w, "jam_start_s", info->jam_start_s);
    json_number(w, "jam_end_s", info->jam_end_s);
    json_number(w, "alt_start_ft", info->traj[0].alt_ft);
    json_number(w, "alt_max_ft", ms->alt_max);
    json_number(w, "alt_min_after_400s_ft", ms->alt_min_after);
    json_number(w, "alt_at_jam_start_ft", ms->alt_at_j0);
    json_number(w, "alt_min_in_jam_ft", ms->alt_min_jam);
    json_number(w, "alt_at_jam_end_ft", ms->alt_at_j1);
    json_begin_array(w, "satellite_sets");
    for (i = 0; i < ms->n_sel; ++i) {
        json_begin_object(w, NULL);
        json_number(w, "t_s", ms->sel[i].t_s);
        json_begin_array(w, "ids");
        for (k = 0; k < MIS_N_SATS; ++k) {
            json_int(w, NULL, ms->sel[i].ids[k]);
        }
        json_end_array(w);
        json_number(w, "gdop", ms->sel[i].gdop);
        json_end_object(w);
    }
    json_end_array(w);
    json_end_object(w);
}

static void write_none(json_writer *w, const mis_stats *ms, const mis_run_info *info)
{
    size_t n = ms->none_jam_n;
    json_begin_object(w, "none");
    json_number(w, "dh0_ft", info->x0[TS_DH]);
    json_number(w, "da0_fps2", info->x0[TS_DAHAT]);
    json_number(w, "jam_peak_abs_dh_ft", if_n(n, ms->none_jam_peak_abs_dh));
    json_number(w, "jam_min_dh_ft", if_n(n, ms->none_jam_min_dh));
    json_number(w, "jam_max_dh_ft", if_n(n, ms->none_jam_max_dh));
    json_number(w, "jam_peak_abs_dvz_fps", if_n(n, ms->none_jam_peak_abs_dvz));
    json_number(w, "peak_abs_east_ft", ms->none_peak_abs_east);
    json_number(w, "peak_abs_north_ft", ms->none_peak_abs_north);
    json_number(w, "peak_abs_dve_fps", ms->none_peak_abs_dve);
    json_number(w, "peak_abs_dvn_fps", ms->none_peak_abs_dvn);
    json_end_object(w);
}

static int summary_end(void *ctx, const mis_run_info *info, char *err, size_t errlen)
{
    summary_json_out *out = ctx;
    json_writer w;
    int d;
    (void)err;
    (void)errlen;
    json_init(&w, out->fp);
    json_begin_object(&w, NULL);
    write_header(&w, info);
    write_mission(&w, out->stats, info);
    write_none(&w, out->stats, info);
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (info->design_on[d]) {
            write_design(&w, out->stats, info, d);
        }
    }
    json_end_object(&w);
    return MIS_OK;
}

void summary_json_consumer(summary_json_out *w, FILE *fp, const mis_stats *stats,
                           mis_consumer *c)
{
    w->fp = fp;
    w->stats = stats;
    *c = (mis_consumer){.ctx = w, .end = summary_end};
}
