/*
 * mission_stats.h -- the mission consumer that gathers the figures of
 * summary.json (docs/results.md): per design the jamming-window extremes,
 * the pre-jamming means and RMS, the consistency |error| <= sigma per state
 * group and (design A) Table 4-1; the baro measurements (D); for the INS alone its extremes; the
 * trajectory's key altitudes and the satellite sets used.
 *
 * Windows: jamming from the scenario's first window (the before-update row
 * at its end included); pre-jamming from windows.pre_jam_start_s to the
 * jamming start (after-update rows); the altitude minimum from
 * windows.alt_min_after_s; Table 4-1 at windows.report_times_s (the first
 * after-update row at or past each time).
 */
#ifndef IGI_SIM_MISSION_STATS_H
#define IGI_SIM_MISSION_STATS_H

#include "mission_record.h"

/* State groups of frac_within_1sigma (MIS_G_ALT: the altimeter states, D's
 * c_sp too; MIS_G_ACC: D's ab_x, ab_y). */
enum { MIS_G_POS = 0, MIS_G_VEL, MIS_G_ATT, MIS_G_CLK, MIS_G_ALT, MIS_G_GYRO, MIS_G_DAZ,
       MIS_G_ACC, MIS_N_GROUPS };

#define MIS_MAX_SELECTIONS 64

typedef struct mis_design_stats {
    /* jamming window */
    size_t jam_n;
    double jam_peak_abs_dh, jam_min_dh, jam_max_dh, jam_peak_abs_dvz;
    double jam_peak_abs_alt_err;
    int have_held;
    double held_alt0, held_alt1, held_sigma_alt0_start;
    double end_jam_sigma_alt0, end_jam_sigma_alt1;
    double end_jam_true_held;   /* truth of the held altimeter state (A e_hsf,
                                   B e_bh, C e_seff) at the last jamming row */
    /* pre-jamming, after-update rows */
    size_t pre_n;
    double pre_sum_e, pre_sum_e2, pre_sum_n, pre_sum_n2, pre_sum_h2;
    double pre_sum_sig_e, pre_sum_sig_n, pre_sum_sig_h;
    double pre_sum_eps_e, pre_sum_eps_n;
    /* pre-jamming start .. MIS_EARLY_END_S, after-update rows */
    size_t early_n;
    double early_sum_ve2, early_sum_vn2;
    /* consistency: |error| <= sigma, all rows */
    long within[MIS_N_GROUPS], total[MIS_N_GROUPS];
    /* Table 4-1 (design A): true e_po and its estimate */
    int t41_have[SIM_MAX_REPORT_TIMES];
    double t41_true[SIM_MAX_REPORT_TIMES], t41_est[SIM_MAX_REPORT_TIMES];
    /* the last estimate's measurement counts */
    long n_accepted, n_rejected;
    /* the baro measurements (designs that take them): accepted, refused by
     * the gate, and the sum of the accepted ones' NIS (residual^2 / var) */
    long baro_accepted, baro_rejected;
    double baro_sum_nis;
} mis_design_stats;

typedef struct mis_sat_selection {
    double t_s;
    int ids[MIS_N_SATS];
    double gdop;
} mis_sat_selection;

typedef struct mis_stats {
    sim_stats_windows win;
    double j0, j1;            /* jamming window (NaN: none) */
    mis_design_stats d[MIS_N_DESIGNS];
    /* INS alone (every trajectory sample) */
    size_t none_jam_n;
    double none_jam_peak_abs_dh, none_jam_min_dh, none_jam_max_dh, none_jam_peak_abs_dvz;
    double none_peak_abs_east, none_peak_abs_north, none_peak_abs_dve, none_peak_abs_dvn;
    /* trajectory key points */
    double alt_at_j0, alt_min_jam, alt_at_j1, alt_max, alt_min_after;
    mis_sat_selection sel[MIS_MAX_SELECTIONS];
    size_t n_sel;
} mis_stats;

/* Bind c to st, gathering over the windows win (copied). */
void mis_stats_consumer(mis_stats *st, const sim_stats_windows *win, mis_consumer *c);

/* mission_result of a finished run (see mission.h). */
void mis_stats_result(const mis_stats *st, const mis_run_info *info, mission_result *res);

/* sum / n, NaN when n is 0. */
double mis_safe_div(double sum, size_t n);

#endif /* IGI_SIM_MISSION_STATS_H */
