/*
 * csv_out.c -- nav_none.csv, run_<D>.csv and the truth history (csv_out.h).
 */
#include "csv_out.h"

#include <math.h>
#include <string.h>

#include "geodesy.h"
#include "output.h"

static double sqr(double x)
{
    return x * x;
}

/* --------------------------------------------------------------------- */
/* nav_none.csv                                                           */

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

static int nav_begin(void *ctx, const mis_run_info *info, char *err, size_t errlen)
{
    nav_csv_out *w = ctx;
    (void)err;
    (void)errlen;
    w->s0 = &info->traj[0];
    (void)fputs("# igi-sim nav_none.csv: true trajectory and the INS's own errors "
                "(INS minus true), one row per trajectory sample (docs/results.md)\n",
                w->fp);
    csv_header(w->fp, nav_cols, NAV_COLS);
    return MIS_OK;
}

/* Columns t_s .. wander_deg: the true trajectory. */
static size_t nav_trajectory_cols(const sim_traj_sample *s0, const sim_traj_sample *s,
                                  double *row)
{
    double rm0, rn0, f2;
    size_t c = 0;
    geo_radii(s0->lat_rad, &rm0, &rn0);
    f2 = sqr(s->fsp_enu_fps2[0]) + sqr(s->fsp_enu_fps2[1]) + sqr(s->fsp_enu_fps2[2]);
    row[c++] = s->t_s;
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
    return c;
}

static int nav_sample(void *ctx, const mis_sample_rec *r, char *err, size_t errlen)
{
    nav_csv_out *w = ctx;
    const sim_traj_sample *s = r->s;
    const double *x = r->x;
    const truth_baro_parts *bp = &r->baro;
    double row[NAV_COLS], fe, fn;
    size_t c;
    (void)err;
    (void)errlen;
    mis_pos_ft_factors(s, &fe, &fn);
    c = nav_trajectory_cols(w->s0, s, row);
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
    row[c++] = bp->total_ft;
    row[c++] = bp->e_po_ft;
    row[c++] = bp->temp_ft;
    row[c++] = bp->sp_ft;
    row[c++] = bp->lag_ft;
    row[c++] = x[TS_EHSF];
    /* Effective misalignment of the x (y) accelerometer input axis from
     * east (north), positive counter-clockwise about up: the platform
     * azimuth error plus the accelerometer's own misalignment about z
     * (Figure 2-9; zero wander: x = east). */
    row[c++] = (x[TS_EPS_Z] + x[TS_XAZ]) / SIM_ARCSEC;
    row[c++] = (x[TS_EPS_Z] + x[TS_YAZ]) / SIM_ARCSEC;
    row[c++] = x[TS_TU];
    row[c++] = x[TS_BU] + x[TS_TRU];
    row[c++] = r->jammed ? 1.0 : 0.0;
    row[c++] = r->gdop;
    row[c++] = x[TS_XAZ] / SIM_ARCSEC;
    row[c++] = x[TS_YAZ] / SIM_ARCSEC;
    csv_row(w->fp, row, c);
    return MIS_OK;
}

void nav_csv_consumer(nav_csv_out *w, FILE *fp, mis_consumer *c)
{
    w->fp = fp;
    w->s0 = NULL;
    *c = (mis_consumer){.ctx = w, .begin = nav_begin, .sample = nav_sample};
}

/* --------------------------------------------------------------------- */
/* run_<D>.csv                                                            */

/* Column names: fixed part, then per state true/est/err/sig, then the extras. */
#define RUN_FIXED 4
#define RUN_PER_STATE 4
#define RUN_EXTRA 12
#define RUN_MAX_COLS (RUN_FIXED + RUN_PER_STATE * IGI_FILTER_MAX_STATES + RUN_EXTRA)
#define RUN_NAME_LEN 48

/* Factor from the API unit to the CSV unit of state i at s, and the unit
 * (NULL for the altimeter states, D's c_sp too: decided by the design,
 * alt_unit; D's accelerometer states in ug). */
static double csv_factor(size_t i, const sim_traj_sample *s, const char **unit)
{
    double fe, fn;
    switch (i) {
    case IGI_ST_DLON:
        mis_pos_ft_factors(s, &fe, &fn);
        *unit = "ft";
        return fe;
    case IGI_ST_DLAT:
        mis_pos_ft_factors(s, &fe, &fn);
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
    case IGI_ST_D_ABX:   /* D's ab_x, ab_y (no other design has states 18, 19) */
    case IGI_ST_D_ABY:
        *unit = "ug";
        return 1.0 / SIM_UG_FPS2;
    default:
        *unit = NULL;
        return 1.0;
    }
}

static const char *alt_unit(int d, size_t i)
{
    if (d == MIS_DESIGN_D && i == IGI_ST_D_CSP) {
        return "s2_ft";   /* c_sp in the report's ft/(ft/s)^2 (Eq. 2-6) = s^2/ft */
    }
    if (d == MIS_DESIGN_A || d == MIS_DESIGN_D) {
        return i == IGI_ST_A_EPO ? "ft" : "1";
    }
    return d == MIS_DESIGN_B ? "ft" : "1";
}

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
        (void)igi_filter_state_name(mis_design_id(d), i, &nm);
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
                  mis_design_letter(d));
    csv_header(fp, ptr, c);
}

static int run_begin(void *ctx, const mis_run_info *info, char *err, size_t errlen)
{
    run_csv_out *w = ctx;
    int d;
    (void)err;
    (void)errlen;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (w->fp[d] != NULL) {
            write_run_header(w->fp[d], d, info->n_states[d]);
        }
    }
    return MIS_OK;
}

static void run_row(FILE *fp, int d, const mis_cycle_rec *r)
{
    const mis_design_rec *dr = &r->d[d];
    const igi_filter_estimate *e = dr->est;
    const sim_traj_sample *s = r->s;
    const double *x = r->x;
    double row[RUN_MAX_COLS], fe, fn;
    size_t i, c = 0;
    mis_pos_ft_factors(s, &fe, &fn);
    row[c++] = s->t_s;
    row[c++] = r->after ? 1.0 : 0.0;
    row[c++] = (double)e->n_accepted;
    row[c++] = (double)e->n_rejected;
    for (i = 0; i < dr->n; ++i) {
        const char *unit;
        double k = csv_factor(i, s, &unit);
        double est = (double)e->x[i];
        row[c++] = dr->tv[i] * k;
        row[c++] = est * k;
        row[c++] = (dr->tv[i] - est) * k;
        row[c++] = (double)e->sigma[i] * k;
    }
    if (d == MIS_DESIGN_B || d == MIS_DESIGN_C) {
        row[c++] = dr->extra;
        row[c++] = dr->extra - (double)e->x[IGI_ST_ALT0];
    }
    row[c++] = x[TS_DLON] * fe;
    row[c++] = x[TS_DLAT] * fn;
    row[c++] = x[TS_DH];
    row[c++] = x[TS_DVE];
    row[c++] = x[TS_DVN];
    row[c++] = x[TS_DVZ];
    row[c++] = s->alt_ft;
    row[c++] = r->baro_ft;
    row[c++] = r->gdop;
    row[c++] = r->jammed ? 1.0 : 0.0;
    csv_row(fp, row, c);
}

static int run_cycle(void *ctx, const mis_cycle_rec *r, char *err, size_t errlen)
{
    run_csv_out *w = ctx;
    int d;
    (void)err;
    (void)errlen;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (w->fp[d] != NULL && r->d[d].est != NULL) {
            run_row(w->fp[d], d, r);
        }
    }
    return MIS_OK;
}

void run_csv_consumer(run_csv_out *w, FILE *const fp[MIS_N_DESIGNS], mis_consumer *c)
{
    int d;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        w->fp[d] = fp[d];
    }
    *c = (mis_consumer){.ctx = w, .begin = run_begin, .cycle = run_cycle};
}

/* --------------------------------------------------------------------- */
/* Truth history                                                          */

static int truth_begin(void *ctx, const mis_run_info *info, char *err, size_t errlen)
{
    FILE *fp = ((truth_csv_out *)ctx)->fp;
    int i;
    (void)info;
    (void)err;
    (void)errlen;
    (void)fprintf(fp, "# igi-sim truth history: the 54 states of Table 2-1 (units: rad, ft, "
                      "ft/s, rad/s, ft/s^2, -), one row per trajectory sample\n");
    (void)fputs("t_s", fp);
    for (i = 0; i < TS_COUNT; ++i) {
        const char *nm = scenario_state_name(i);
        (void)fprintf(fp, ",%s", nm != NULL ? nm : "?");
    }
    (void)fputc('\n', fp);
    return MIS_OK;
}

static int truth_sample(void *ctx, const mis_sample_rec *r, char *err, size_t errlen)
{
    double row[TS_COUNT + 1];
    int i;
    (void)err;
    (void)errlen;
    row[0] = r->s->t_s;
    for (i = 0; i < TS_COUNT; ++i) {
        row[i + 1] = r->x[i];
    }
    csv_row(((truth_csv_out *)ctx)->fp, row, (size_t)TS_COUNT + 1);
    return MIS_OK;
}

void truth_csv_consumer(truth_csv_out *w, FILE *fp, mis_consumer *c)
{
    w->fp = fp;
    *c = (mis_consumer){.ctx = w, .begin = truth_begin, .sample = truth_sample};
}
