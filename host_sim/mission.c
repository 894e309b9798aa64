/*
 * mission.c -- the run loop of igi-sim (see mission.h, docs/results.md).
 *
 * One pass over the trajectory drives ONE truth realization; every filter
 * design asked for is fed from that same pass (same INS indications, same
 * measurement noise), so the designs are compared on identical data.
 *
 * Per trajectory step k-1 -> k (10 Hz by default):
 *   truth_step; INS-indicated state = true trajectory + INS errors
 *   (dlon, dlat, dh, dve, dvn, dvz: truth states 1-6); the step's specific
 *   force increment is the TRUE one (trajectory dv_plat rotated to E-N-U by
 *   the wander angle): the filter uses it only in F (f x eps terms) and in
 *   the CIRIS noise (|dv_h|), to which an INS error of ~1e-4 relative is
 *   immaterial.  Each filter gets igi_filter_ins_sample.
 * Every meas_interval_s (5 s): satellites reselected every
 * reselect_interval_s (least GDOP, from the true position); each filter's
 * time update; a "before" row; unless jammed, 4 pseudo-range and 4
 * range-rate differences (measurements.c) processed one at a time; an
 * "after" row.
 */
#define _XOPEN_SOURCE 700 /* realpath */

#include "mission.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "constellation.h"
#include "geodesy.h"
#include "igi/filter.h"
#include "measurements.h"
#include "output.h"
#include "rng.h"
#include "trajectory.h"
#include "truth_model.h"

/* Independent generator streams derived from the one seed. */
#define SEED_X0_XOR 0x6a09e667f3bcc908ULL   /* initial-value draws */
#define SEED_MEAS_XOR 0xbb67ae8584caa73bULL /* measurement noise */

/* NAN and INFINITY are float constants in C99 */
#define MIS_NAN ((double)NAN)
#define MIS_INF ((double)INFINITY)

#define TIME_TOL_S 1.0e-6
#define PREJAM_START_S 100.0   /* MODEL_NOTES 5: prejam statistics 100 s .. jam start */
#define EARLY_END_S 300.0      /* "velocity errors about 0.2 ft/s before 300 s" */
#define N_TABLE41 5            /* Table 4-1: 700, 800, ..., 1100 s */
#define MAX_SELECTIONS 64

static const char *const design_letter[MIS_N_DESIGNS] = {"A", "B", "C"};
static const igi_design design_id[MIS_N_DESIGNS] = {IGI_DESIGN_A, IGI_DESIGN_B,
                                                    IGI_DESIGN_C};

/* State groups of frac_within_1sigma. */
enum { G_POS = 0, G_VEL, G_ATT, G_CLK, G_ALT, G_GYRO, G_DAZ, N_GROUPS };
static const char *const group_name[N_GROUPS] = {"position", "velocity", "attitude", "clock",
                                                 "altimeter", "gyro", "vertical_accel"};

typedef struct run_stats {
    /* jamming window (t in [j0, j1], the before-update row at j1 included) */
    size_t jam_n;
    double jam_peak_abs_dh, jam_min_dh, jam_max_dh, jam_peak_abs_dvz;
    double jam_peak_abs_alt_err;
    int have_held;
    double held_alt0, held_alt1, held_sigma_alt0_start;
    double end_jam_sigma_alt0, end_jam_sigma_alt1;
    /* prejam (100 s .. j0), after-update rows */
    size_t pre_n;
    double pre_sum_e, pre_sum_e2, pre_sum_n, pre_sum_n2, pre_sum_h2;
    double pre_sum_sig_e, pre_sum_sig_n, pre_sum_sig_h;
    double pre_sum_eps_e, pre_sum_eps_n;
    /* 100 .. 300 s, after-update rows */
    size_t early_n;
    double early_sum_ve2, early_sum_vn2;
    /* consistency: |error| <= sigma, all rows */
    long within[N_GROUPS], total[N_GROUPS];
    /* Table 4-1 (design A): true e_po, estimate, error */
    int t41_have[N_TABLE41];
    double t41_true[N_TABLE41], t41_est[N_TABLE41];
} run_stats;

typedef struct design_run {
    int on;
    igi_filter f;
    igi_filter_config cfg;
    size_t n;                 /* filter states */
    FILE *csv;
    run_stats st;
    igi_filter_estimate est;
} design_run;

typedef struct sat_selection {
    double t_s;
    int ids[4];
    double gdop;
} sat_selection;

typedef struct mission {
    const sim_scenario *sc;
    const mission_opts *o;
    uint64_t seed;
    sim_linearization lin;
    double gate_sigma;
    double j0, j1;            /* the jamming window of the statistics (NaN: none) */
    sim_traj_sample *traj;
    size_t *traj_man;         /* maneuver index in force at each sample's step */
    size_t n_samples;
    constellation cons;
    meas_cfg mcfg;
    sim_rng meas_rng;
    truth_model tm;
    double x0[TS_COUNT];
    igi_nav_state nav0;       /* INS-indicated state at t0 (the init record) */
    design_run d[MIS_N_DESIGNS];
    igi_filter_scratch scratch; /* shared by the designs: run one call at a time */
    int sat_ids[4];
    sat_selection sel[MAX_SELECTIONS];
    size_t n_sel;
    /* outputs */
    out_set out;
    FILE *nav_csv, *inputs_fp, *truth_fp, *summary_fp;
    /* INS-alone statistics (every trajectory sample) */
    size_t none_jam_n;
    double none_jam_peak_abs_dh, none_jam_min_dh, none_jam_max_dh, none_jam_peak_abs_dvz;
    double none_peak_abs_east, none_peak_abs_north, none_peak_abs_dve, none_peak_abs_dvn;
    /* trajectory key points */
    double alt_at_j0, alt_min_jam, alt_at_j1, alt_max, alt_min_after_400;
    size_t n_cycles;
    char *err;
    size_t errlen;
} mission;

void mission_default_opts(mission_opts *o)
{
    memset(o, 0, sizeof *o);
}

static int any_design(const mission *m);
static int check_flight_in_filter_limits(mission *m, double max_dt_s);
static int check_ins_in_filter_limits(mission *m, size_t k, double lat, double lon, double alt);

static int fail_run(mission *m, const char *what, int code)
{
    (void)snprintf(m->err, m->errlen, "%s (code %d)", what, code);
    return MIS_ERR_RUN;
}

static double sqr(double x)
{
    return x * x;
}

/* East/north feet of a longitude/latitude error at sample s. */
static void pos_ft_factors(const sim_traj_sample *s, double *east_per_rad,
                           double *north_per_rad)
{
    double rm, rn;
    geo_radii(s->lat_rad, &rm, &rn);
    *east_per_rad = (rn + s->alt_ft) * cos(s->lat_rad);
    *north_per_rad = rm + s->alt_ft;
}

/* INS-indicated navigation state = truth + INS errors (states 1-6). */
static void ins_nav(const sim_traj_sample *s, const double *x, double *lat, double *lon,
                    double *alt, double v[3])
{
    *lat = s->lat_rad + x[TS_DLAT];
    *lon = s->lon_rad + x[TS_DLON];
    *alt = s->alt_ft + x[TS_DH];
    v[0] = s->v_enu_fps[0] + x[TS_DVE];
    v[1] = s->v_enu_fps[1] + x[TS_DVN];
    v[2] = s->v_enu_fps[2] + x[TS_DVZ];
}

/* --------------------------------------------------------------------- */
/* Truth value of every filter state (docs/results.md).                    */

/* tv[i] in the filter's API units (report units: rad, ft, ft/s, rad/s,
 * ft/s^2, dimensionless); extra[0] is the altimeter state's truth with the
 * remaining baro terms (B: + c_sp v^2 - tau_b vz, Eq. 4-3 "better
 * definition"; C: the total dhb / h). */
static void filter_truth(int d, const sim_traj_sample *s, const double *x, double baro_ft,
                         double tv[IGI_FILTER_MAX_STATES], double *extra)
{
    double h = s->alt_ft;
    memset(tv, 0, sizeof(double) * IGI_FILTER_MAX_STATES);
    tv[IGI_ST_DLON] = x[TS_DLON];
    tv[IGI_ST_DLAT] = x[TS_DLAT];
    tv[IGI_ST_DH] = x[TS_DH];
    tv[IGI_ST_DVE] = x[TS_DVE];
    tv[IGI_ST_DVN] = x[TS_DVN];
    tv[IGI_ST_DVZ] = x[TS_DVZ];
    tv[IGI_ST_EPS_E] = x[TS_EPS_E];
    tv[IGI_ST_EPS_N] = x[TS_EPS_N];
    tv[IGI_ST_EPS_Z] = x[TS_EPS_Z];
    tv[IGI_ST_TU] = x[TS_TU];                        /* truth 12 */
    tv[IGI_ST_TRU] = x[TS_BU] + x[TS_TRU];           /* truth 13 + 52 */
    tv[IGI_ST_DXF] = x[TS_DXF];                      /* truth 14, 15 */
    tv[IGI_ST_DYF] = x[TS_DYF];
    /* z: the net drift at 1 g (truth 16 + g * truth 22): the filter's
     * single z drift state sees the free-fall drift plus the g-sensitive
     * part of the always-present ~1 g vertical specific force. */
    tv[IGI_ST_DZF] = x[TS_DZF] + SIM_G_FPS2 * x[TS_DZZ];
    /* Eqs. 3-4, 3-5: delta a_z = delta a_hat - (AB_z + g ASF_z + delta g_z) */
    tv[IGI_ST_DAZ] = x[TS_DAHAT] - (x[TS_ABZ] + SIM_G_FPS2 * x[TS_ASFZ] + x[TS_DGZ]);
    *extra = MIS_NAN;
    if (d == MIS_DESIGN_A) {
        tv[IGI_ST_A_EPO] = x[TS_EPO];
        tv[IGI_ST_A_EHSF] = x[TS_EHSF];
    } else if (d == MIS_DESIGN_B) {
        tv[IGI_ST_B_EBH] = x[TS_EPO] + x[TS_EHSF] * h;   /* Eq. 4-3 */
        *extra = baro_ft;
    } else {
        tv[IGI_ST_C_ESEFF] = x[TS_EPO] / h + x[TS_EHSF]; /* Eq. 4-4 */
        *extra = baro_ft / h;
    }
}

/* Factor from the API unit to the CSV unit of state i, and the unit. */
static double csv_factor(size_t i, const sim_traj_sample *s, const char **unit)
{
    double fe, fn;
    switch (i) {
    case IGI_ST_DLON:
        pos_ft_factors(s, &fe, &fn);
        *unit = "ft";
        return fe;
    case IGI_ST_DLAT:
        pos_ft_factors(s, &fe, &fn);
        *unit = "ft";
        return fn;
    case IGI_ST_DH:
    case IGI_ST_TU:
        *unit = "ft";
        return 1.0;
    case IGI_ST_DVE:
    case IGI_ST_DVN:
    case IGI_ST_DVZ:
    case IGI_ST_TRU:
        *unit = "fps";
        return 1.0;
    case IGI_ST_EPS_E:
    case IGI_ST_EPS_N:
    case IGI_ST_EPS_Z:
        *unit = "arcsec";
        return 1.0 / SIM_ARCSEC;
    case IGI_ST_DXF:
    case IGI_ST_DYF:
    case IGI_ST_DZF:
        *unit = "deg_hr";
        return 1.0 / SIM_DEG_PER_HR;
    case IGI_ST_DAZ:
        *unit = "ug";
        return 1.0 / SIM_UG_FPS2;
    default:
        *unit = NULL; /* altimeter: decided by the design */
        return 1.0;
    }
}

static const char *alt_unit(int d, size_t i)
{
    if (d == MIS_DESIGN_A) {
        return i == IGI_ST_A_EPO ? "ft" : "1";
    }
    return d == MIS_DESIGN_B ? "ft" : "1";
}

static int state_group(int d, size_t i)
{
    (void)d;
    if (i <= IGI_ST_DH) {
        return G_POS;
    }
    if (i <= IGI_ST_DVZ) {
        return G_VEL;
    }
    if (i <= IGI_ST_EPS_Z) {
        return G_ATT;
    }
    if (i <= IGI_ST_TRU) {
        return G_CLK;
    }
    if (i <= IGI_ST_DZF) {
        return G_GYRO;
    }
    if (i == IGI_ST_DAZ) {
        return G_DAZ;
    }
    return G_ALT;
}

/* --------------------------------------------------------------------- */
/* CSV headers                                                            */

#define NAV_COLS 44
static const char *const nav_cols[NAV_COLS] = {
    "t_s", "lat_deg", "lon_deg", "alt_ft", "ve_fps", "vn_fps", "vu_fps", "speed_fps",
    "heading_deg", "pitch_deg", "bank_deg", "track_east_nmi", "track_north_nmi",
    "fe_fps2", "fn_fps2", "fu_fps2", "load_factor_g", "wander_deg",
    "dlon_rad", "dlat_rad", "dlon_ft", "dlat_ft", "dh_ft", "dve_fps", "dvn_fps", "dvz_fps",
    "eps_e_arcsec", "eps_n_arcsec", "eps_z_arcsec", "dahat_fps2",
    "baro_err_ft", "baro_epo_ft", "baro_temp_ft", "baro_sp_ft", "baro_lag_ft", "e_hsf",
    "mis_x_from_east_arcsec", "mis_y_from_north_arcsec", "clock_phase_ft",
    "clock_freq_fps", "jammed", "sat_gdop", "XAz_arcsec",
    "YAz_arcsec"};

static void write_nav_header(FILE *fp)
{
    (void)fputs("# igi-sim nav_none.csv: true trajectory and the INS's own errors "
                "(INS minus true), one row per trajectory sample (docs/results.md)\n",
                fp);
    csv_header(fp, nav_cols, NAV_COLS);
}

/* Column names of run_<design>.csv: fixed part, then per state true/est/err/sig,
 * then the extras. */
#define RUN_FIXED 4
#define RUN_PER_STATE 4
#define RUN_EXTRA 12
#define RUN_MAX_COLS (RUN_FIXED + RUN_PER_STATE * IGI_FILTER_MAX_STATES + RUN_EXTRA)
#define RUN_NAME_LEN 48

static size_t run_columns(int d, size_t n, char names[RUN_MAX_COLS][RUN_NAME_LEN])
{
    static const char *const fixed[RUN_FIXED] = {"t_s", "after_update", "n_accepted",
                                                 "n_rejected"};
    static const char *const kinds[RUN_PER_STATE] = {"true", "est", "err", "sig"};
    static const char *const ins_cols[] = {"ins_dlon_ft", "ins_dlat_ft", "ins_dh_ft",
                                           "ins_dve_fps", "ins_dvn_fps", "ins_dvz_fps",
                                           "alt_ft", "baro_err_ft", "gdop", "jammed"};
    size_t c = 0, i, k;
    sim_traj_sample dummy;
    memset(&dummy, 0, sizeof dummy);
    for (i = 0; i < RUN_FIXED; ++i) {
        (void)snprintf(names[c++], RUN_NAME_LEN, "%s", fixed[i]);
    }
    for (i = 0; i < n; ++i) {
        const char *nm = "?";
        const char *unit;
        (void)igi_filter_state_name(design_id[d], i, &nm);
        (void)csv_factor(i, &dummy, &unit);
        if (unit == NULL) {
            unit = alt_unit(d, i);
        }
        for (k = 0; k < RUN_PER_STATE; ++k) {
            (void)snprintf(names[c++], RUN_NAME_LEN, "%s_%s_%s", kinds[k], nm, unit);
        }
    }
    if (d == MIS_DESIGN_B) {
        (void)snprintf(names[c++], RUN_NAME_LEN, "%s", "true_e_bh_full_ft");
        (void)snprintf(names[c++], RUN_NAME_LEN, "%s", "err_e_bh_full_ft");
    } else if (d == MIS_DESIGN_C) {
        (void)snprintf(names[c++], RUN_NAME_LEN, "%s", "true_e_seff_full_1");
        (void)snprintf(names[c++], RUN_NAME_LEN, "%s", "err_e_seff_full_1");
    }
    for (i = 0; i < sizeof ins_cols / sizeof ins_cols[0]; ++i) {
        (void)snprintf(names[c++], RUN_NAME_LEN, "%s", ins_cols[i]);
    }
    return c;
}

static void write_run_header(FILE *fp, int d, size_t n)
{
    static char names[RUN_MAX_COLS][RUN_NAME_LEN];
    const char *ptr[RUN_MAX_COLS];
    size_t c = run_columns(d, n, names), i;
    for (i = 0; i < c; ++i) {
        ptr[i] = names[i];
    }
    (void)fprintf(fp,
                  "# igi-sim run_%s.csv: each filter cycle before (after_update 0) and "
                  "after (1) the measurement update; err = true - est (docs/results.md)\n",
                  design_letter[d]);
    csv_header(fp, ptr, c);
}

/* --------------------------------------------------------------------- */
/* Rows and statistics                                                    */

static int in_jam(const mission *m, double t, int after)
{
    if (!(m->j0 == m->j0)) {
        return 0;
    }
    if (t + TIME_TOL_S < m->j0) {
        return 0;
    }
    if (t < m->j1 - TIME_TOL_S) {
        return 1;
    }
    /* the cycle at j1: its before-update row still belongs to the outage */
    return (t <= m->j1 + TIME_TOL_S) && !after;
}

static void design_row(mission *m, int d, const sim_traj_sample *s, const double *x,
                       double baro_ft, int after, int jammed, double gdop)
{
    design_run *r = &m->d[d];
    run_stats *st = &r->st;
    igi_filter_estimate *e = &r->est;
    double tv[IGI_FILTER_MAX_STATES], extra, row[RUN_MAX_COLS];
    double err[IGI_FILTER_MAX_STATES], sig[IGI_FILTER_MAX_STATES];
    double fe, fn, t = s->t_s;
    size_t i, c = 0;

    filter_truth(d, s, x, baro_ft, tv, &extra);
    pos_ft_factors(s, &fe, &fn);
    row[c++] = t;
    row[c++] = after ? 1.0 : 0.0;
    row[c++] = (double)e->n_accepted;
    row[c++] = (double)e->n_rejected;
    for (i = 0; i < r->n; ++i) {
        const char *unit;
        double k = csv_factor(i, s, &unit);
        double est = (double)e->x[i];
        err[i] = tv[i] - est;
        sig[i] = (double)e->sigma[i];
        row[c++] = tv[i] * k;
        row[c++] = est * k;
        row[c++] = err[i] * k;
        row[c++] = sig[i] * k;
    }
    if (d == MIS_DESIGN_B || d == MIS_DESIGN_C) {
        row[c++] = extra;
        row[c++] = extra - (double)e->x[IGI_ST_ALT0];
    }
    row[c++] = x[TS_DLON] * fe;
    row[c++] = x[TS_DLAT] * fn;
    row[c++] = x[TS_DH];
    row[c++] = x[TS_DVE];
    row[c++] = x[TS_DVN];
    row[c++] = x[TS_DVZ];
    row[c++] = s->alt_ft;
    row[c++] = baro_ft;
    row[c++] = gdop;
    row[c++] = jammed ? 1.0 : 0.0;
    if (r->csv != NULL) {
        csv_row(r->csv, row, c);
    }

    /* consistency, every row */
    for (i = 0; i < r->n; ++i) {
        int g = state_group(d, i);
        st->total[g]++;
        if (fabs(err[i]) <= sig[i]) {
            st->within[g]++;
        }
    }
    /* jamming window */
    if (in_jam(m, t, after)) {
        double dh = err[IGI_ST_DH], dvz = err[IGI_ST_DVZ];
        if (st->jam_n == 0) {
            st->jam_min_dh = st->jam_max_dh = dh;
        }
        st->jam_n++;
        st->jam_peak_abs_dh = fmax(st->jam_peak_abs_dh, fabs(dh));
        st->jam_min_dh = fmin(st->jam_min_dh, dh);
        st->jam_max_dh = fmax(st->jam_max_dh, dh);
        st->jam_peak_abs_dvz = fmax(st->jam_peak_abs_dvz, fabs(dvz));
        st->jam_peak_abs_alt_err = fmax(st->jam_peak_abs_alt_err, fabs(err[IGI_ST_ALT0]));
        if (!st->have_held) {
            st->have_held = 1;
            st->held_alt0 = (double)e->x[IGI_ST_ALT0];
            st->held_sigma_alt0_start = sig[IGI_ST_ALT0];
            st->held_alt1 = (r->n > IGI_ST_ALT1) ? (double)e->x[IGI_ST_ALT1] : MIS_NAN;
        }
        st->end_jam_sigma_alt0 = sig[IGI_ST_ALT0];
        st->end_jam_sigma_alt1 = (r->n > IGI_ST_ALT1) ? sig[IGI_ST_ALT1] : MIS_NAN;
    }
    if (after && t + TIME_TOL_S >= PREJAM_START_S &&
        (!(m->j0 == m->j0) || t < m->j0 - TIME_TOL_S)) {
        double ee = err[IGI_ST_DLON] * fe, en = err[IGI_ST_DLAT] * fn;
        st->pre_n++;
        st->pre_sum_e += ee;
        st->pre_sum_e2 += ee * ee;
        st->pre_sum_n += en;
        st->pre_sum_n2 += en * en;
        st->pre_sum_h2 += sqr(err[IGI_ST_DH]);
        st->pre_sum_sig_e += sig[IGI_ST_DLON] * fe;
        st->pre_sum_sig_n += sig[IGI_ST_DLAT] * fn;
        st->pre_sum_sig_h += sig[IGI_ST_DH];
        st->pre_sum_eps_e += err[IGI_ST_EPS_E] / SIM_ARCSEC;
        st->pre_sum_eps_n += err[IGI_ST_EPS_N] / SIM_ARCSEC;
        if (t < EARLY_END_S - TIME_TOL_S) {
            st->early_n++;
            st->early_sum_ve2 += sqr(err[IGI_ST_DVE]);
            st->early_sum_vn2 += sqr(err[IGI_ST_DVN]);
        }
    }
    if (d == MIS_DESIGN_A && after) {
        int k;
        for (k = 0; k < N_TABLE41; ++k) {
            double tk = 700.0 + 100.0 * (double)k;
            if (!st->t41_have[k] && t + TIME_TOL_S >= tk) {
                st->t41_have[k] = 1;
                st->t41_true[k] = tv[IGI_ST_A_EPO];
                st->t41_est[k] = (double)e->x[IGI_ST_A_EPO];
            }
        }
    }
}

static void nav_row(mission *m, const sim_traj_sample *s, const double *x, int jammed,
                    double gdop)
{
    truth_baro_parts bp;
    double row[NAV_COLS], fe, fn, rm0, rn0, baro;
    const sim_traj_sample *s0 = &m->traj[0];
    double t = s->t_s, f2, mis_x, mis_y;
    size_t c = 0;
    baro = truth_baro_error(&m->tm, s, &bp);
    pos_ft_factors(s, &fe, &fn);
    geo_radii(s0->lat_rad, &rm0, &rn0);
    /* Effective misalignment of the x (y) accelerometer input axis from
     * east (north), positive counter-clockwise about up: the platform
     * azimuth error plus the accelerometer's own misalignment about z
     * (Figure 2-9; zero wander: x = east). */
    mis_x = (x[TS_EPS_Z] + x[TS_XAZ]) / SIM_ARCSEC;
    mis_y = (x[TS_EPS_Z] + x[TS_YAZ]) / SIM_ARCSEC;
    f2 = sqr(s->fsp_enu_fps2[0]) + sqr(s->fsp_enu_fps2[1]) + sqr(s->fsp_enu_fps2[2]);
    row[c++] = t;
    row[c++] = s->lat_rad / SIM_DEG;
    row[c++] = s->lon_rad / SIM_DEG;
    row[c++] = s->alt_ft;
    row[c++] = s->v_enu_fps[0];
    row[c++] = s->v_enu_fps[1];
    row[c++] = s->v_enu_fps[2];
    row[c++] = s->speed_fps;
    row[c++] = s->heading_rad / SIM_DEG;
    row[c++] = s->pitch_rad / SIM_DEG;
    row[c++] = s->bank_rad / SIM_DEG;
    row[c++] = (s->lon_rad - s0->lon_rad) * (rn0 + s0->alt_ft) * cos(s0->lat_rad) /
               SIM_FT_PER_NMI;
    row[c++] = (s->lat_rad - s0->lat_rad) * (rm0 + s0->alt_ft) / SIM_FT_PER_NMI;
    row[c++] = s->fsp_enu_fps2[0];
    row[c++] = s->fsp_enu_fps2[1];
    row[c++] = s->fsp_enu_fps2[2];
    row[c++] = sqrt(f2) / geo_gravity_fps2(s->lat_rad, s->alt_ft);
    row[c++] = s->wander_rad / SIM_DEG;
    row[c++] = x[TS_DLON];
    row[c++] = x[TS_DLAT];
    row[c++] = x[TS_DLON] * fe;
    row[c++] = x[TS_DLAT] * fn;
    row[c++] = x[TS_DH];
    row[c++] = x[TS_DVE];
    row[c++] = x[TS_DVN];
    row[c++] = x[TS_DVZ];
    row[c++] = x[TS_EPS_E] / SIM_ARCSEC;
    row[c++] = x[TS_EPS_N] / SIM_ARCSEC;
    row[c++] = x[TS_EPS_Z] / SIM_ARCSEC;
    row[c++] = x[TS_DAHAT];
    row[c++] = baro;
    row[c++] = bp.e_po_ft;
    row[c++] = bp.temp_ft;
    row[c++] = bp.sp_ft;
    row[c++] = bp.lag_ft;
    row[c++] = x[TS_EHSF];
    row[c++] = mis_x;
    row[c++] = mis_y;
    row[c++] = x[TS_TU];
    row[c++] = x[TS_BU] + x[TS_TRU];
    row[c++] = jammed ? 1.0 : 0.0;
    row[c++] = gdop;
    row[c++] = x[TS_XAZ] / SIM_ARCSEC;
    row[c++] = x[TS_YAZ] / SIM_ARCSEC;
    if (m->nav_csv != NULL) {
        csv_row(m->nav_csv, row, c);
    }

    /* INS-alone statistics (every sample, the jamming window inclusive) */
    if (m->j0 == m->j0 && t + TIME_TOL_S >= m->j0 && t <= m->j1 + TIME_TOL_S) {
        if (m->none_jam_n == 0) {
            m->none_jam_min_dh = m->none_jam_max_dh = x[TS_DH];
            m->alt_at_j0 = s->alt_ft;
            m->alt_min_jam = s->alt_ft;
        }
        m->none_jam_n++;
        m->none_jam_peak_abs_dh = fmax(m->none_jam_peak_abs_dh, fabs(x[TS_DH]));
        m->none_jam_min_dh = fmin(m->none_jam_min_dh, x[TS_DH]);
        m->none_jam_max_dh = fmax(m->none_jam_max_dh, x[TS_DH]);
        m->none_jam_peak_abs_dvz = fmax(m->none_jam_peak_abs_dvz, fabs(x[TS_DVZ]));
        m->alt_min_jam = fmin(m->alt_min_jam, s->alt_ft);
        m->alt_at_j1 = s->alt_ft;
    }
    m->none_peak_abs_east = fmax(m->none_peak_abs_east, fabs(x[TS_DLON] * fe));
    m->none_peak_abs_north = fmax(m->none_peak_abs_north, fabs(x[TS_DLAT] * fn));
    m->none_peak_abs_dve = fmax(m->none_peak_abs_dve, fabs(x[TS_DVE]));
    m->none_peak_abs_dvn = fmax(m->none_peak_abs_dvn, fabs(x[TS_DVN]));
    m->alt_max = fmax(m->alt_max, s->alt_ft);
    if (t >= 400.0 - TIME_TOL_S) {
        m->alt_min_after_400 = fmin(m->alt_min_after_400, s->alt_ft);
    }
}

static void truth_row(mission *m, double t, const double *x)
{
    double row[TS_COUNT + 1];
    int i;
    if (m->truth_fp == NULL) {
        return;
    }
    row[0] = t;
    for (i = 0; i < TS_COUNT; ++i) {
        row[i + 1] = x[i];
    }
    csv_row(m->truth_fp, row, (size_t)TS_COUNT + 1);
}

/* --------------------------------------------------------------------- */
/* Filters                                                                */

static igi_real R(double v)
{
    return (igi_real)v;
}

static void fill_nav(igi_nav_state *nav, double t, double lat, double lon, double alt,
                     const double v[3], double wander)
{
    nav->t_s = R(t);
    nav->lat_rad = R(lat);
    nav->lon_rad = R(lon);
    nav->alt_ft = R(alt);
    nav->v_enu_fps[0] = R(v[0]);
    nav->v_enu_fps[1] = R(v[1]);
    nav->v_enu_fps[2] = R(v[2]);
    nav->wander_rad = R(wander);
}

static int filters_init(mission *m)
{
    const sim_traj_sample *s0 = &m->traj[0];
    double lat, lon, alt, v[3];
    igi_nav_state nav0;
    int d;
    igi_status st;
    double max_dt_s = MIS_INF;
    int rc;
    ins_nav(s0, m->x0, &lat, &lon, &alt, v);
    fill_nav(&nav0, s0->t_s, lat, lon, alt, v, s0->wander_rad);
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        design_run *r = &m->d[d];
        if (!r->on) {
            continue;
        }
        st = igi_filter_default_config(design_id[d], &r->cfg);
        if (st != IGI_OK) {
            return fail_run(m, "igi_filter_default_config failed", (int)st);
        }
        r->cfg.linearization =
            (m->lin == SIM_LIN_LEGACY) ? IGI_LIN_LEGACY : IGI_LIN_BEST_ESTIMATE;
        r->cfg.k1_ps = R(m->sc->k1_ps);
        r->cfg.k2_ps2 = R(m->sc->k2_ps2);
        r->cfg.k3_ps3 = R(m->sc->k3_ps3);
        r->cfg.sigma_pr_ft = R(m->sc->sigma_pr_ft);   /* R = the truth noise (Section 3.5) */
        r->cfg.sigma_prr_fps = R(m->sc->sigma_prr_fps);
        r->cfg.gate_sigma = R(m->gate_sigma);
        st = igi_filter_design_states(design_id[d], &r->n);
        if (st != IGI_OK) {
            return fail_run(m, "igi_filter_design_states failed", (int)st);
        }
        max_dt_s = fmin(max_dt_s, (double)r->cfg.max_dt_s);
    }
    /* The scenario's flight against the ranges the filters accept, before
     * any of them sees it (scenario errors, exit 2). */
    if (any_design(m)) {
        rc = check_flight_in_filter_limits(m, max_dt_s);
        if (rc == MIS_OK) {
            rc = check_ins_in_filter_limits(m, 0, lat, lon, alt);
        }
        if (rc != MIS_OK) {
            return rc;
        }
    }
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        design_run *r = &m->d[d];
        if (!r->on) {
            continue;
        }
        st = igi_filter_init(&r->f, &r->cfg, &nav0, &m->scratch);
        if (st != IGI_OK) {
            (void)snprintf(m->err, m->errlen, "filter %s: igi_filter_init: %s",
                           design_letter[d], igi_status_name(st));
            return MIS_ERR_RUN;
        }
    }
    m->nav0 = nav0;
    return MIS_OK;
}

static void write_init_record(const mission *m)
{
    const igi_nav_state *n0 = &m->nav0;
    if (m->inputs_fp != NULL) {
        (void)fprintf(m->inputs_fp, "init %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
                      (double)n0->t_s, (double)n0->lat_rad, (double)n0->lon_rad,
                      (double)n0->alt_ft, (double)n0->v_enu_fps[0], (double)n0->v_enu_fps[1],
                      (double)n0->v_enu_fps[2], (double)n0->wander_rad);
    }
}

static int filters_ins(mission *m, const sim_traj_sample *prev, const sim_traj_sample *s,
                       const double *x)
{
    igi_ins_sample in;
    double lat, lon, alt, v[3], ca, sa, dv[3];
    int d, rc;
    ins_nav(s, x, &lat, &lon, &alt, v);
    rc = check_ins_in_filter_limits(m, (size_t)(s - m->traj), lat, lon, alt);
    if (rc != MIS_OK) {
        return rc;
    }
    /* platform x-y-z -> E-N-U: fe = c fx - s fy, fn = s fx + c fy (alpha ccw) */
    ca = cos(s->wander_rad);
    sa = sin(s->wander_rad);
    dv[0] = ca * s->dv_plat_fps[0] - sa * s->dv_plat_fps[1];
    dv[1] = sa * s->dv_plat_fps[0] + ca * s->dv_plat_fps[1];
    dv[2] = s->dv_plat_fps[2];
    in.t_s = R(s->t_s);
    in.dt_s = R(s->t_s - prev->t_s);
    in.lat_rad = R(lat);
    in.lon_rad = R(lon);
    in.alt_ft = R(alt);
    in.v_enu_fps[0] = R(v[0]);
    in.v_enu_fps[1] = R(v[1]);
    in.v_enu_fps[2] = R(v[2]);
    in.dv_enu_fps[0] = R(dv[0]);
    in.dv_enu_fps[1] = R(dv[1]);
    in.dv_enu_fps[2] = R(dv[2]);
    in.wander_rad = R(s->wander_rad);
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (m->d[d].on) {
            igi_status st = igi_filter_ins_sample(&m->d[d].f, &in);
            if (st != IGI_OK) {
                (void)snprintf(m->err, m->errlen, "filter %s: igi_filter_ins_sample at t = %g s: %s",
                               design_letter[d], s->t_s, igi_status_name(st));
                return MIS_ERR_RUN;
            }
        }
    }
    if (m->inputs_fp != NULL) {
        (void)fprintf(m->inputs_fp,
                      "ins %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g "
                      "%.17g\n",
                      (double)in.t_s, (double)in.dt_s, (double)in.lat_rad, (double)in.lon_rad,
                      (double)in.alt_ft, (double)in.v_enu_fps[0], (double)in.v_enu_fps[1],
                      (double)in.v_enu_fps[2], (double)in.dv_enu_fps[0],
                      (double)in.dv_enu_fps[1], (double)in.dv_enu_fps[2],
                      (double)in.wander_rad);
    }
    return MIS_OK;
}

static int refresh_estimates(mission *m)
{
    int d;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (m->d[d].on) {
            igi_status st = igi_filter_get_estimate(&m->d[d].f, &m->d[d].est);
            if (st != IGI_OK) {
                return fail_run(m, "igi_filter_get_estimate failed", (int)st);
            }
        }
    }
    return MIS_OK;
}

static int filters_cycle(mission *m, const sim_traj_sample *s, const double *x, int jammed,
                         double gdop)
{
    sim_meas meas[MEAS_PER_EPOCH];
    size_t n_meas = 0, j;
    double baro = truth_baro_error(&m->tm, s, NULL);
    int d, rc;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (m->d[d].on) {
            igi_status st = igi_filter_time_update(&m->d[d].f);
            if (st != IGI_OK) {
                (void)snprintf(m->err, m->errlen, "filter %s: time update at t = %g s: %s",
                               design_letter[d], s->t_s, igi_status_name(st));
                return MIS_ERR_RUN;
            }
        }
    }
    if (m->inputs_fp != NULL) {
        (void)fprintf(m->inputs_fp, "tu %.17g\n", (double)R(s->t_s));
    }
    rc = refresh_estimates(m);
    if (rc != MIS_OK) {
        return rc;
    }
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (m->d[d].on) {
            design_row(m, d, s, x, baro, 0, jammed, gdop);
        }
    }
    rc = meas_generate(&m->cons, &m->mcfg, s, x, m->sat_ids, 4, jammed, &m->meas_rng, meas,
                       MEAS_PER_EPOCH, &n_meas);
    if (rc != MEAS_OK) {
        return fail_run(m, "meas_generate failed", rc);
    }
    for (j = 0; j < n_meas; ++j) {
        const sim_meas *mz = &meas[j];
        igi_real pos[3], vel[3];
        int a;
        for (a = 0; a < 3; ++a) {
            pos[a] = R(mz->sat_pos_ft[a]);
            vel[a] = R(mz->sat_vel_fps[a]);
        }
        for (d = 0; d < MIS_N_DESIGNS; ++d) {
            igi_meas_result res;
            igi_status st;
            if (!m->d[d].on) {
                continue;
            }
            if (mz->type == MEAS_PR) {
                st = igi_filter_pseudorange(&m->d[d].f, pos, R(mz->value), &res);
            } else {
                st = igi_filter_range_rate(&m->d[d].f, pos, vel, R(mz->value), &res);
            }
            if (st != IGI_OK) {
                (void)snprintf(m->err, m->errlen, "filter %s: measurement update at t = %g s: %s",
                               design_letter[d], s->t_s, igi_status_name(st));
                return MIS_ERR_RUN;
            }
        }
        if (m->inputs_fp != NULL) {
            if (mz->type == MEAS_PR) {
                (void)fprintf(m->inputs_fp, "pr %.17g %d %.17g %.17g %.17g %.17g\n",
                              (double)R(s->t_s), mz->sat_id, (double)pos[0], (double)pos[1],
                              (double)pos[2], (double)R(mz->value));
            } else {
                (void)fprintf(m->inputs_fp,
                              "prr %.17g %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
                              (double)R(s->t_s), mz->sat_id, (double)pos[0], (double)pos[1],
                              (double)pos[2], (double)vel[0], (double)vel[1], (double)vel[2],
                              (double)R(mz->value));
            }
        }
    }
    rc = refresh_estimates(m);
    if (rc != MIS_OK) {
        return rc;
    }
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (m->d[d].on) {
            design_row(m, d, s, x, baro, 1, jammed, gdop);
        }
    }
    m->n_cycles++;
    return MIS_OK;
}

/* --------------------------------------------------------------------- */
/* Setup                                                                  */

static int select_sats(mission *m, const sim_traj_sample *s, double *gdop)
{
    int ids[4], rc, vis[CONST_NSAT], nvis;
    char what[160];
    rc = constellation_select(&m->cons, s->t_s, s->lat_rad, s->lon_rad, s->alt_ft, ids, gdop);
    if (rc == CONST_ERR_FEW) {
        nvis = constellation_visible(&m->cons, s->t_s, s->lat_rad, s->lon_rad, s->alt_ft, vis);
        (void)snprintf(what, sizeof what,
                       "%d satellite(s) above the %g-deg elevation mask at mission t = %g s, "
                       "4 needed: choose another epoch (or a lower mask)",
                       nvis < 0 ? 0 : nvis, m->sc->elev_mask_rad / SIM_DEG, s->t_s);
        (void)scenario_format_error(m->sc, m->sc->line_gps_epoch, "start.gps_epoch_s", what,
                                    m->err, m->errlen);
        return MIS_ERR_SCENARIO;
    }
    if (rc != 0) {
        return fail_run(m, "constellation_select failed", rc);
    }
    memcpy(m->sat_ids, ids, sizeof ids);
    if (m->n_sel < MAX_SELECTIONS) {
        sat_selection *q = &m->sel[m->n_sel++];
        q->t_s = s->t_s;
        memcpy(q->ids, ids, sizeof ids);
        q->gdop = *gdop;
    }
    return MIS_OK;
}

static int setup_truth(mission *m)
{
    const sim_scenario *sc = m->sc;
    double drawn[TS_COUNT];
    sim_source src[TS_COUNT];
    truth_params p;
    sim_rng r0;
    int i, rc;
    /* Initial values: drawn ones from their own stream, in state order,
     * then the scenario's rules (Eqs. 2-15..2-18). */
    rng_seed(&r0, m->seed ^ SEED_X0_XOR);
    for (i = 0; i < TS_COUNT; ++i) {
        drawn[i] = sc->sources[i].draw_x0 ? sc->sources[i].sigma0 * rng_gauss(&r0) : 0.0;
    }
    rc = scenario_initial_state(sc, drawn, m->x0);
    if (rc != SCN_OK) {
        return fail_run(m, "scenario_initial_state failed", rc);
    }
    memcpy(src, sc->sources, sizeof src);
    truth_default_params(&p);
    p.k1_ps = sc->k1_ps;
    p.k2_ps2 = sc->k2_ps2;
    p.k3_ps3 = sc->k3_ps3;
    p.derive_nav_x0 = 0;
    rc = truth_init_state(&m->tm, src, &p, &m->traj[0], m->seed, m->x0);
    if (rc != TRUTH_OK) {
        return fail_run(m, "truth_init_state failed", rc);
    }
    /* x0 as the model holds it (prescribed sources take their table value) */
    memcpy(m->x0, truth_state(&m->tm), sizeof m->x0);
    return MIS_OK;
}

/* Fly the whole trajectory into m->traj, recording for each sample the
 * maneuver in force when its step began (for messages on later checks).
 * Same samples as traj_generate. */
static int generate_trajectory(mission *m, size_t n_max)
{
    traj_state ts;
    size_t n = 0;
    int rc;
    m->traj = malloc(n_max * sizeof *m->traj);
    m->traj_man = malloc(n_max * sizeof *m->traj_man);
    if (m->traj == NULL || m->traj_man == NULL) {
        return fail_run(m, "out of memory for the trajectory", 0);
    }
    rc = traj_init(&ts, m->sc, m->err, m->errlen);
    if (rc != TRAJ_OK) {
        return MIS_ERR_SCENARIO;
    }
    for (;;) {
        sim_traj_sample smp;
        size_t man = ts.man;
        rc = traj_next(&ts, &smp, m->err, m->errlen);
        if (rc != TRAJ_OK) {
            break;
        }
        if (n >= n_max) {
            return fail_run(m, "trajectory: more samples than traj_sample_count", (int)n);
        }
        m->traj[n] = smp;
        m->traj_man[n] = man;
        ++n;
    }
    if (rc != TRAJ_END) {
        return MIS_ERR_SCENARIO;
    }
    m->n_samples = n;
    return MIS_OK;
}

/* Report "FILE:LINE: field 'maneuvers[i]': what" for the maneuver flown at
 * trajectory sample k (as trajectory.c words its own envelope errors). */
static int maneuver_error(mission *m, size_t k, const char *what)
{
    const sim_scenario *sc = m->sc;
    size_t man = m->traj_man[k];
    char field[48], msg[400];
    if (man < sc->n_maneuvers) {
        (void)snprintf(field, sizeof field, "maneuvers[%lu]", (unsigned long)man);
        (void)snprintf(msg, sizeof msg, "%s", what);
        (void)scenario_format_error(sc, sc->maneuvers[man].line, field, msg, m->err, m->errlen);
    } else {
        (void)snprintf(msg, sizeof msg, "after the last maneuver: %s", what);
        (void)scenario_format_error(sc, sc->line_maneuvers, "maneuvers", msg, m->err,
                                    m->errlen);
    }
    return MIS_ERR_SCENARIO;
}

static int any_design(const mission *m)
{
    int d;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (m->d[d].on) {
            return 1;
        }
    }
    return 0;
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

/* Before the run: the whole true flight path and its step against the
 * ranges the filter designs accept, so that a scenario the filter would
 * refuse mid-run is reported as the scenario's fault, at its line.
 * max_dt_s: the designs' INS step limit (igi_filter_config.max_dt_s). */
static int check_flight_in_filter_limits(mission *m, double max_dt_s)
{
    char what[400];
    size_t k;
    for (k = 0; k < m->n_samples; ++k) {
        const sim_traj_sample *s = &m->traj[k];
        if (k > 0 && (double)R(s->t_s - m->traj[k - 1].t_s) > max_dt_s) {
            (void)snprintf(what, sizeof what,
                           "a trajectory step of %g s is longer than the navigation filter's "
                           "INS step limit of %g s (igi_filter_config.max_dt_s): rate_hz must "
                           "be at least %g",
                           s->t_s - m->traj[k - 1].t_s, max_dt_s, 1.0 / max_dt_s);
            (void)scenario_format_error(m->sc, m->sc->line_rate_hz, "trajectory.rate_hz", what,
                                        m->err, m->errlen);
            return MIS_ERR_SCENARIO;
        }
        if (!in_filter_limits(s->t_s, "true", s->lat_rad, s->lon_rad, s->alt_ft, s->wander_rad,
                              what, sizeof what)) {
            return maneuver_error(m, k, what);
        }
    }
    return MIS_OK;
}

/* While flying: the INS-indicated state (truth + INS errors) that is about
 * to be fed at sample k; the pre-run check saw only the truth. */
static int check_ins_in_filter_limits(mission *m, size_t k, double lat, double lon, double alt)
{
    char what[400];
    const sim_traj_sample *s = &m->traj[k];
    if (!any_design(m) ||
        in_filter_limits(s->t_s, "INS-indicated", lat, lon, alt, s->wander_rad, what,
                         sizeof what)) {
        return MIS_OK;
    }
    return maneuver_error(m, k, what);
}

static int setup(mission *m)
{
    const sim_scenario *sc = m->sc;
    constellation_cfg cc;
    size_t n_max;
    int rc;

    m->seed = m->o->has_seed ? m->o->seed : sc->seed;
    m->lin = m->o->has_linearization ? m->o->linearization : sc->linearization;
    m->gate_sigma = m->o->has_gate ? m->o->gate_sigma
                                   : (sc->gate_enabled ? sc->gate_sigma : 0.0);
    m->j0 = m->j1 = MIS_NAN;
    if (sc->n_jam > 0) {
        m->j0 = sc->jam[0].start_s;
        m->j1 = sc->jam[0].end_s;
    }
    m->alt_min_after_400 = MIS_INF;
    m->alt_at_j0 = m->alt_min_jam = m->alt_at_j1 = MIS_NAN;

    /* The flight path (its errors are the scenario's: FILE:LINE messages). */
    n_max = traj_sample_count(sc);
    if (n_max < 2) {
        char what[200];
        (void)snprintf(what, sizeof what,
                       "the mission needs at least two trajectory samples: %g s is shorter "
                       "than one trajectory step (1 / trajectory.rate_hz = %g s)",
                       sc->duration_s, 1.0 / sc->traj_rate_hz);
        (void)scenario_format_error(sc, sc->line_duration, "duration_s", what, m->err,
                                    m->errlen);
        return MIS_ERR_SCENARIO;
    }
    rc = generate_trajectory(m, n_max);
    if (rc != MIS_OK) {
        return rc;
    }

    /* The constellation. */
    constellation_default_cfg(&cc);
    cc.epoch_s = sc->gps_epoch_s;
    cc.period_s = sc->constellation.period_s;
    cc.incl_rad = sc->constellation.inclination_rad;
    cc.raan0_rad = sc->constellation.raan0_rad;
    cc.u0_rad = sc->constellation.u0_rad;
    cc.plane_spacing_rad = sc->constellation.plane_spacing_rad;
    cc.phase_step_rad = sc->constellation.phase_step_rad;
    cc.mask_rad = sc->elev_mask_rad;
    rc = constellation_init(&m->cons, &cc);
    if (rc != 0) {
        /* scenario.c checks every gps.constellation field with its own line;
         * this is constellation_init refusing what passed those checks. */
        return fail_run(m, "constellation_init refused the checked gps.constellation", rc);
    }
    meas_default_cfg(&m->mcfg);
    m->mcfg.sigma_pr_ft = sc->sigma_pr_ft;
    m->mcfg.sigma_rr_fps = sc->sigma_prr_fps;
    rng_seed(&m->meas_rng, m->seed ^ SEED_MEAS_XOR);

    rc = setup_truth(m);
    if (rc != MIS_OK) {
        return rc;
    }
    return MIS_OK;
}

/* --------------------------------------------------------------------- */
/* Outputs                                                                */

/* Create the directory part of path (if any) inside the set. */
static int make_parent(mission *m, const char *path)
{
    char dir[OUT_PATH_MAX];
    const char *slash = strrchr(path, '/');
    size_t len;
    if (slash == NULL || slash == path) {
        return OUT_OK;
    }
    len = (size_t)(slash - path);
    if (len >= sizeof dir) {
        (void)snprintf(m->out.msg, sizeof m->out.msg, "path too long: '%s'", path);
        return OUT_ERR_ARG;
    }
    memcpy(dir, path, len);
    dir[len] = '\0';
    return out_set_mkdir(&m->out, dir);
}

static int open_outputs(mission *m)
{
    const mission_opts *o = m->o;
    char path[OUT_PATH_MAX];
    const char *opt = "--out";   /* the option whose output is being opened */
    int d, rc = OUT_OK;
    /* No output may be the scenario file (by device and inode: links too). */
    if ((o->out_dir != NULL || o->dump_inputs_path != NULL || o->dump_truth_path != NULL) &&
        (rc = out_set_add_input(&m->out, m->sc->path)) != OUT_OK) {
        opt = "--scenario";
        goto io_fail;
    }
    if (o->out_dir != NULL) {
        if ((rc = out_set_mkdir(&m->out, o->out_dir)) != OUT_OK) {
            goto io_fail;
        }
        if ((rc = out_path_join(path, sizeof path, o->out_dir, "nav_none.csv")) != OUT_OK ||
            (rc = out_set_open(&m->out, path, &m->nav_csv)) != OUT_OK) {
            goto io_fail;
        }
        write_nav_header(m->nav_csv);
        for (d = 0; d < MIS_N_DESIGNS; ++d) {
            char name[32];
            if (!m->d[d].on) {
                continue;
            }
            (void)snprintf(name, sizeof name, "run_%s.csv", design_letter[d]);
            if ((rc = out_path_join(path, sizeof path, o->out_dir, name)) != OUT_OK ||
                (rc = out_set_open(&m->out, path, &m->d[d].csv)) != OUT_OK) {
                goto io_fail;
            }
            write_run_header(m->d[d].csv, d, m->d[d].n);
        }
        /* summary.json is written last but opened now, so that an output path
         * colliding with it is refused before the run. */
        if ((rc = out_path_join(path, sizeof path, o->out_dir, "summary.json")) != OUT_OK ||
            (rc = out_set_open(&m->out, path, &m->summary_fp)) != OUT_OK) {
            goto io_fail;
        }
    }
    if (o->dump_inputs_path != NULL) {
        int n_on = 0, dd = 0;
        opt = "--dump-inputs";
        if ((rc = make_parent(m, o->dump_inputs_path)) != OUT_OK ||
            (rc = out_set_open(&m->out, o->dump_inputs_path, &m->inputs_fp)) != OUT_OK) {
            goto io_fail;
        }
        (void)fprintf(m->inputs_fp, "# filter input stream written by igi-sim "
                                    "(docs/filter_inputs.md)\n");
        (void)fprintf(m->inputs_fp, "# scenario %s seed %llu linearization %s\n",
                      m->sc->path, (unsigned long long)m->seed,
                      m->lin == SIM_LIN_LEGACY ? "legacy" : "best_estimate");
        (void)fprintf(m->inputs_fp, "stream 1\n");
        for (d = 0; d < MIS_N_DESIGNS; ++d) {
            if (m->d[d].on) {
                n_on++;
                dd = d;
            }
        }
        if (n_on == 1) {
            (void)fprintf(m->inputs_fp, "design %s linearization %s\n", design_letter[dd],
                          m->lin == SIM_LIN_LEGACY ? "legacy" : "best_estimate");
        }
    }
    if (o->dump_truth_path != NULL) {
        int i;
        opt = "--dump-truth";
        if ((rc = make_parent(m, o->dump_truth_path)) != OUT_OK ||
            (rc = out_set_open(&m->out, o->dump_truth_path, &m->truth_fp)) != OUT_OK) {
            goto io_fail;
        }
        (void)fprintf(m->truth_fp,
                      "# igi-sim truth history: the 54 states of Table 2-1 (units: rad, ft, "
                      "ft/s, rad/s, ft/s^2, -), one row per trajectory sample\n");
        (void)fputs("t_s", m->truth_fp);
        for (i = 0; i < TS_COUNT; ++i) {
            const char *nm = scenario_state_name(i);
            (void)fprintf(m->truth_fp, ",%s", nm != NULL ? nm : "?");
        }
        (void)fputc('\n', m->truth_fp);
    }
    return MIS_OK;
io_fail:
    if (rc != OUT_ERR_IO) {
        /* a path that cannot be an output (another output, an input, a
         * directory, not writable): the command line's fault */
        (void)snprintf(m->err, m->errlen, "%s: %s", opt,
                       m->out.msg[0] ? m->out.msg : "output path refused");
        return MIS_ERR_USAGE;
    }
    (void)snprintf(m->err, m->errlen, "%s", m->out.msg[0] ? m->out.msg : "cannot open outputs");
    return MIS_ERR_RUN;
}

static double safe_div(double a, size_t n)
{
    return n > 0 ? a / (double)n : MIS_NAN;
}

static void write_design_summary(json_writer *w, const mission *m, int d)
{
    const design_run *r = &m->d[d];
    const run_stats *st = &r->st;
    int g, k;
    json_begin_object(w, design_letter[d]);
    json_int(w, "n_states", (long)r->n);
    json_number(w, "jam_peak_abs_dh_ft", st->jam_n ? st->jam_peak_abs_dh : MIS_NAN);
    json_number(w, "jam_min_dh_ft", st->jam_n ? st->jam_min_dh : MIS_NAN);
    json_number(w, "jam_max_dh_ft", st->jam_n ? st->jam_max_dh : MIS_NAN);
    json_number(w, "jam_peak_abs_dvz_fps", st->jam_n ? st->jam_peak_abs_dvz : MIS_NAN);
    json_number(w, "prejam_rms_east_ft", sqrt(safe_div(st->pre_sum_e2, st->pre_n)));
    json_number(w, "prejam_rms_north_ft", sqrt(safe_div(st->pre_sum_n2, st->pre_n)));
    json_number(w, "prejam_mean_east_ft", safe_div(st->pre_sum_e, st->pre_n));
    json_number(w, "prejam_mean_north_ft", safe_div(st->pre_sum_n, st->pre_n));
    json_number(w, "prejam_sigma_east_ft", safe_div(st->pre_sum_sig_e, st->pre_n));
    json_number(w, "prejam_sigma_north_ft", safe_div(st->pre_sum_sig_n, st->pre_n));
    json_number(w, "prejam_rms_dh_ft", sqrt(safe_div(st->pre_sum_h2, st->pre_n)));
    json_number(w, "prejam_sigma_dh_ft", safe_div(st->pre_sum_sig_h, st->pre_n));
    json_number(w, "prejam_mean_err_eps_e_arcsec", safe_div(st->pre_sum_eps_e, st->pre_n));
    json_number(w, "prejam_mean_err_eps_n_arcsec", safe_div(st->pre_sum_eps_n, st->pre_n));
    json_number(w, "early_rms_dve_fps", sqrt(safe_div(st->early_sum_ve2, st->early_n)));
    json_number(w, "early_rms_dvn_fps", sqrt(safe_div(st->early_sum_vn2, st->early_n)));
    json_begin_object(w, "frac_within_1sigma");
    for (g = 0; g < N_GROUPS; ++g) {
        json_number(w, group_name[g],
                    st->total[g] > 0 ? (double)st->within[g] / (double)st->total[g] : MIS_NAN);
    }
    json_end_object(w);
    json_int(w, "rejected_measurements", (long)r->est.n_rejected);
    json_int(w, "accepted_measurements", (long)r->est.n_accepted);
    json_number(w, "jam_peak_abs_err_alt_state", st->jam_n ? st->jam_peak_abs_alt_err : MIS_NAN);
    if (d == MIS_DESIGN_A) {
        json_number(w, "held_e_po_ft", st->have_held ? st->held_alt0 : MIS_NAN);
        json_number(w, "held_e_hsf", st->have_held ? st->held_alt1 : MIS_NAN);
        json_number(w, "jam_end_sigma_e_hsf", st->have_held ? st->end_jam_sigma_alt1 : MIS_NAN);
        json_begin_array(w, "table_4_1");
        for (k = 0; k < N_TABLE41; ++k) {
            json_begin_object(w, NULL);
            json_number(w, "t_s", 700.0 + 100.0 * (double)k);
            json_number(w, "true_e_po_ft", st->t41_have[k] ? st->t41_true[k] : MIS_NAN);
            json_number(w, "est_e_po_ft", st->t41_have[k] ? st->t41_est[k] : MIS_NAN);
            json_number(w, "err_ft",
                        st->t41_have[k] ? st->t41_true[k] - st->t41_est[k] : MIS_NAN);
            json_end_object(w);
        }
        json_end_array(w);
    } else if (d == MIS_DESIGN_B) {
        json_number(w, "held_e_bh_ft", st->have_held ? st->held_alt0 : MIS_NAN);
        json_number(w, "jam_end_sigma_e_bh_ft", st->have_held ? st->end_jam_sigma_alt0 : MIS_NAN);
    } else {
        json_number(w, "held_e_seff", st->have_held ? st->held_alt0 : MIS_NAN);
        json_number(w, "jam_end_sigma_e_seff", st->have_held ? st->end_jam_sigma_alt0 : MIS_NAN);
    }
    json_end_object(w);
}

static int write_summary(mission *m)
{
    json_writer w;
    size_t i;
    int d, k;
    if (m->o->out_dir == NULL || m->summary_fp == NULL) {
        return MIS_OK;
    }
    json_init(&w, m->summary_fp);
    json_begin_object(&w, NULL);
    json_string(&w, "generator", "igi-sim");
    json_string(&w, "scenario", m->sc->path);
    {
#ifdef PATH_MAX
        char abs_path[PATH_MAX];
#else
        char abs_path[4096];
#endif
        json_string(&w, "scenario_abs",
                    realpath(m->sc->path, abs_path) != NULL ? abs_path : m->sc->path);
    }
    json_string(&w, "name", m->sc->name);
    json_u64(&w, "seed", m->seed);
    json_string(&w, "linearization", m->lin == SIM_LIN_LEGACY ? "legacy" : "best_estimate");
    json_number(&w, "gate_sigma", m->gate_sigma);
    json_begin_array(&w, "designs");
    json_string(&w, NULL, "none");
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (m->d[d].on) {
            json_string(&w, NULL, design_letter[d]);
        }
    }
    json_end_array(&w);

    json_begin_object(&w, "mission");
    json_number(&w, "duration_s", m->traj[m->n_samples - 1].t_s);
    json_int(&w, "n_samples", (long)m->n_samples);
    json_int(&w, "n_cycles", (long)m->n_cycles);
    json_number(&w, "jam_start_s", m->j0);
    json_number(&w, "jam_end_s", m->j1);
    json_number(&w, "alt_start_ft", m->traj[0].alt_ft);
    json_number(&w, "alt_max_ft", m->alt_max);
    json_number(&w, "alt_min_after_400s_ft", m->alt_min_after_400);
    json_number(&w, "alt_at_jam_start_ft", m->alt_at_j0);
    json_number(&w, "alt_min_in_jam_ft", m->alt_min_jam);
    json_number(&w, "alt_at_jam_end_ft", m->alt_at_j1);
    json_begin_array(&w, "satellite_sets");
    for (i = 0; i < m->n_sel; ++i) {
        json_begin_object(&w, NULL);
        json_number(&w, "t_s", m->sel[i].t_s);
        json_begin_array(&w, "ids");
        for (k = 0; k < 4; ++k) {
            json_int(&w, NULL, m->sel[i].ids[k]);
        }
        json_end_array(&w);
        json_number(&w, "gdop", m->sel[i].gdop);
        json_end_object(&w);
    }
    json_end_array(&w);
    json_end_object(&w);

    json_begin_object(&w, "none");
    json_number(&w, "dh0_ft", m->x0[TS_DH]);
    json_number(&w, "da0_fps2", m->x0[TS_DAHAT]);
    json_number(&w, "jam_peak_abs_dh_ft", m->none_jam_n ? m->none_jam_peak_abs_dh : MIS_NAN);
    json_number(&w, "jam_min_dh_ft", m->none_jam_n ? m->none_jam_min_dh : MIS_NAN);
    json_number(&w, "jam_max_dh_ft", m->none_jam_n ? m->none_jam_max_dh : MIS_NAN);
    json_number(&w, "jam_peak_abs_dvz_fps", m->none_jam_n ? m->none_jam_peak_abs_dvz : MIS_NAN);
    json_number(&w, "peak_abs_east_ft", m->none_peak_abs_east);
    json_number(&w, "peak_abs_north_ft", m->none_peak_abs_north);
    json_number(&w, "peak_abs_dve_fps", m->none_peak_abs_dve);
    json_number(&w, "peak_abs_dvn_fps", m->none_peak_abs_dvn);
    json_end_object(&w);
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (m->d[d].on) {
            write_design_summary(&w, m, d);
        }
    }
    json_end_object(&w);
    return MIS_OK;
}

static void fill_result(const mission *m, mission_result *res)
{
    int d;
    memset(res, 0, sizeof *res);
    res->dh0_ft = m->x0[TS_DH];
    res->da0_fps2 = m->x0[TS_DAHAT];
    res->none_jam_peak_abs_dh_ft = m->none_jam_n ? m->none_jam_peak_abs_dh : MIS_NAN;
    res->none_jam_peak_abs_dvz_fps = m->none_jam_n ? m->none_jam_peak_abs_dvz : MIS_NAN;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        const run_stats *st = &m->d[d].st;
        res->jam_peak_abs_dh_ft[d] = (m->d[d].on && st->jam_n) ? st->jam_peak_abs_dh : MIS_NAN;
        res->jam_peak_abs_dvz_fps[d] = (m->d[d].on && st->jam_n) ? st->jam_peak_abs_dvz : MIS_NAN;
        res->prejam_mean_north_ft[d] = (m->d[d].on && st->pre_n)
                                           ? st->pre_sum_n / (double)st->pre_n
                                           : MIS_NAN;
        res->rejected[d] = m->d[d].on ? (long)m->d[d].est.n_rejected : 0;
    }
    res->n_cycles = m->n_cycles;
    res->n_samples = m->n_samples;
}

/* --------------------------------------------------------------------- */
/* The run                                                                */

static int fly(mission *m)
{
    const sim_scenario *sc = m->sc;
    double next_cycle_t = sc->meas_interval_s;
    double next_select_t = 0.0, gdop = MIS_NAN;
    double duration = m->traj[m->n_samples - 1].t_s;
    double next_progress = 0.1 * duration;
    size_t k;
    int rc, jammed;
    double jam_s[SIM_MAX_JAM], jam_e[SIM_MAX_JAM];
    for (k = 0; k < sc->n_jam; ++k) {
        jam_s[k] = sc->jam[k].start_s;
        jam_e[k] = sc->jam[k].end_s;
    }

    rc = select_sats(m, &m->traj[0], &gdop);
    if (rc != MIS_OK) {
        return rc;
    }
    next_select_t = sc->reselect_interval_s;
    jammed = meas_is_jammed(0.0, jam_s, jam_e, sc->n_jam);
    nav_row(m, &m->traj[0], m->x0, jammed, gdop);
    truth_row(m, m->traj[0].t_s, m->x0);

    for (k = 1; k < m->n_samples; ++k) {
        const sim_traj_sample *prev = &m->traj[k - 1], *s = &m->traj[k];
        const double *x;
        rc = truth_step(&m->tm, prev, s);
        if (rc != TRUTH_OK) {
            return fail_run(m, "truth_step failed", rc);
        }
        x = truth_state(&m->tm);
        rc = filters_ins(m, prev, s, x);
        if (rc != MIS_OK) {
            return rc;
        }
        jammed = meas_is_jammed(s->t_s, jam_s, jam_e, sc->n_jam);
        if (s->t_s + TIME_TOL_S >= next_cycle_t) {
            if (s->t_s + TIME_TOL_S >= next_select_t) {
                rc = select_sats(m, s, &gdop);
                if (rc != MIS_OK) {
                    return rc;
                }
                next_select_t += sc->reselect_interval_s;
            }
            rc = filters_cycle(m, s, x, jammed, gdop);
            if (rc != MIS_OK) {
                return rc;
            }
            next_cycle_t += sc->meas_interval_s;
        }
        nav_row(m, s, x, jammed, gdop);
        truth_row(m, s->t_s, x);
        if (!m->o->quiet && s->t_s + TIME_TOL_S >= next_progress) {
            (void)fprintf(stderr, "igi-sim: t = %6.0f s of %.0f s (%3.0f%%)\n", s->t_s, duration,
                          100.0 * s->t_s / duration);
            next_progress += 0.1 * duration;
        }
    }
    return MIS_OK;
}

int mission_run(const sim_scenario *sc, const mission_opts *o, mission_result *result,
                char *err, size_t errlen)
{
    static char dummy_err[8];
    mission *m;
    int d, rc;
    if (err == NULL || errlen == 0) {
        err = dummy_err;
        errlen = sizeof dummy_err;
    }
    err[0] = '\0';
    if (sc == NULL || o == NULL) {
        (void)snprintf(err, errlen, "mission_run: NULL argument");
        return MIS_ERR_RUN;
    }
    m = calloc(1, sizeof *m);
    if (m == NULL) {
        (void)snprintf(err, errlen, "out of memory");
        return MIS_ERR_RUN;
    }
    m->sc = sc;
    m->o = o;
    m->err = err;
    m->errlen = errlen;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        m->d[d].on = o->run_design[d] != 0;
    }
    out_set_init(&m->out);

    /* Everything that can reject the scenario happens before any output. */
    rc = setup(m);
    if (rc == MIS_OK) {
        rc = filters_init(m);
    }
    if (rc == MIS_OK) {
        rc = open_outputs(m);
    }
    if (rc == MIS_OK) {
        write_init_record(m);
    }
    if (rc == MIS_OK) {
        rc = fly(m);
    }
    if (rc == MIS_OK) {
        rc = write_summary(m);
    }
    if (rc == MIS_OK) {
        if (out_set_commit(&m->out) != OUT_OK) {
            (void)snprintf(err, errlen, "%s", m->out.msg);
            rc = MIS_ERR_RUN;
        }
    } else {
        out_set_abort(&m->out);
    }
    if (rc == MIS_OK && result != NULL) {
        fill_result(m, result);
    }
    if (rc == MIS_OK && !o->quiet) {
        (void)fprintf(stderr, "igi-sim: %zu samples, %zu filter cycles%s%s\n", m->n_samples,
                      m->n_cycles, o->out_dir ? ", outputs in " : "",
                      o->out_dir ? o->out_dir : "");
    }
    free(m->traj);
    free(m->traj_man);
    free(m);
    return rc;
}
