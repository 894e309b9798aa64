/*
 * truth_model.c -- 54-state truth error model (see truth_model.h and
 * docs/truth_model.md).  Table and equation numbers refer to
 * AFAL-TR-77-208; docs/spec/truth_model.md says how igi reads them.
 */
#include "truth_model.h"

#include <math.h>
#include <string.h>

/* ---- helpers ----------------------------------------------------------- */

static int finite_d(double x)
{
    return x == x && x - x == 0.0;
}

/* Navigation block: states 1-9 and 11 (the vertical-channel variable). */
static int is_nav_state(int i)
{
    return i <= TS_EPS_Z || i == TS_DAHAT;
}

/* Position of navigation state i in the compact navigation vector
 * (states 1-9, then 11): NV(TS_DAHAT) = 9, NV(i) = i otherwise. */
#define NAV_N 10
#define NV(i) ((i) == TS_DAHAT ? 9 : (i))

static const int nav_idx[NAV_N] = {TS_DLON, TS_DLAT, TS_DH, TS_DVE, TS_DVN, TS_DVZ,
                                TS_EPS_E, TS_EPS_N, TS_EPS_Z, TS_DAHAT};

/* x - x is 0 for a finite x and NaN otherwise, so one sum tests all the
 * fields a step reads at once. */
static int sample_finite(const sim_traj_sample *s)
{
    const double z = (s->t_s - s->t_s) + (s->lat_rad - s->lat_rad) +
                     (s->lon_rad - s->lon_rad) + (s->alt_ft - s->alt_ft) +
                     (s->v_enu_fps[0] - s->v_enu_fps[0]) + (s->v_enu_fps[1] - s->v_enu_fps[1]) +
                     (s->v_enu_fps[2] - s->v_enu_fps[2]) + (s->speed_fps - s->speed_fps) +
                     (s->fsp_enu_fps2[0] - s->fsp_enu_fps2[0]) +
                     (s->fsp_enu_fps2[1] - s->fsp_enu_fps2[1]) +
                     (s->fsp_enu_fps2[2] - s->fsp_enu_fps2[2]) +
                     (s->wander_rad - s->wander_rad);
    return z == 0.0 && fabs(s->lat_rad) < 0.5 * SIM_PI - 1.0e-6 && s->speed_fps >= 0.0;
}

/* ---- the navigation rows of F ----------------------------------------- *
 * Two lists, (row, column, value), give every nonzero of the navigation
 * rows in a fixed order: NN_LIST the navigation columns, SRC_LIST the
 * source columns.  coef_fill() evaluates the values for one sample, the
 * pattern arrays and the unrolled products follow from the same lists.
 * Table 2-3 notation. */

/* The navigation-column entries of F (row, column, value), in the order
 * coef_fill stores them: Table 2-2a as docs/spec/truth_model.md section 2 reads it (row 1,
 * column 2 is rho_z / cos L, the OCR's rho_e corrected), plus Table 2-2b's
 * -k1, -k2 (in the DVZ-DH entry with F63), -1 and +k3.  The value
 * expressions use coef_fill's locals (Table 2-3 notation). */
#define NN_LIST(X) \
    X(TS_DLON, TS_DLAT, rho_z / cl)             /* OCR: rho_e / cos L */ \
    X(TS_DLON, TS_DH, -rho_n / (R * cl)) \
    X(TS_DLON, TS_DVE, 1.0 / (R * cl)) \
    X(TS_DLAT, TS_DH, rho_e / R) \
    X(TS_DLAT, TS_DVN, 1.0 / R) \
    X(TS_DH, TS_DH, -k1)                        /* Table 2-2b, Eq. 2-2 */ \
    X(TS_DH, TS_DVZ, 1.0) \
    X(TS_DVE, TS_DLAT, F42) \
    X(TS_DVE, TS_DH, F43) \
    X(TS_DVE, TS_DVE, F44) \
    X(TS_DVE, TS_DVN, w_z + Om_z) \
    X(TS_DVE, TS_DVZ, -(w_n + Om_n)) \
    X(TS_DVE, TS_EPS_N, -fz) \
    X(TS_DVE, TS_EPS_Z, fn) \
    X(TS_DVN, TS_DLAT, F52) \
    X(TS_DVN, TS_DH, F53) \
    X(TS_DVN, TS_DVE, -2.0 * w_z) \
    X(TS_DVN, TS_DVN, -kz) \
    X(TS_DVN, TS_DVZ, rho_e) \
    X(TS_DVN, TS_EPS_E, fz) \
    X(TS_DVN, TS_EPS_Z, -fe) \
    X(TS_DVZ, TS_DLAT, -2.0 * Om_z * ve) \
    X(TS_DVZ, TS_DH, F63 - k2)                  /* Tables 2-2a + 2-2b */ \
    X(TS_DVZ, TS_DVE, 2.0 * w_n) \
    X(TS_DVZ, TS_DVN, -2.0 * rho_e) \
    X(TS_DVZ, TS_EPS_E, -fn) \
    X(TS_DVZ, TS_EPS_N, fe) \
    X(TS_DVZ, TS_DAHAT, -1.0)                   /* Eq. 2-3 */ \
    X(TS_EPS_E, TS_DH, -rho_e / R) \
    X(TS_EPS_E, TS_DVN, -1.0 / R) \
    X(TS_EPS_E, TS_EPS_N, w_z) \
    X(TS_EPS_E, TS_EPS_Z, -w_n) \
    X(TS_EPS_N, TS_DLAT, -Om_z) \
    X(TS_EPS_N, TS_DH, -rho_n / R) \
    X(TS_EPS_N, TS_DVE, 1.0 / R) \
    X(TS_EPS_N, TS_EPS_E, -w_z) \
    X(TS_EPS_N, TS_EPS_Z, w_e) \
    X(TS_EPS_Z, TS_DLAT, F92) \
    X(TS_EPS_Z, TS_DH, -rho_z / R) \
    X(TS_EPS_Z, TS_DVE, tl / R) \
    X(TS_EPS_Z, TS_EPS_E, w_n) \
    X(TS_EPS_Z, TS_EPS_N, -w_e) \
    X(TS_DAHAT, TS_DH, k3)                      /* Eq. 2-4 */

/* The source-column entries of F (row, column, value), in the order
 * coef_fill stores them, each row's entries contiguous.  Values use
 * coef_fill's locals: ca, sa = cos, sin of the wander angle; fx, fy, fz
 * and wx, wy the platform-axis specific force and rate.
 *  - baro loop: dhb = e_po + h e_hsf + c_sp v^2 - tau_b vz (Eq. 2-6) fed
 *    through +k1, +k2, -k3 (Eqs. 2-2..2-4, docs/spec/truth_model.md section 3);
 *  - vertical accelerometer and gravity anomaly (row 6, Eq. 2-5);
 *  - horizontal accelerometers, platform-axis errors (Eq. 2-5, Table
 *    2-2d) dfx = ABx + ASFx fx - XAy fz + XAz fy, dfy = ABy + ASFy fy +
 *    YAx fz - YAz fx, rotated: df_e = c dfx - s dfy, df_n = s dfx + c dfy;
 *  - level gyros (Table 2-2c, docs/spec/truth_model.md section 4): dx = DXf + DXx fx + DXy fy + DXxy
 *    fx fy + GSFx wx + XGy Omega_z - XGz wy, dy = DYf + DYx fx + DYy fy +
 *    DYxy fx fy + GSFy wy - YGx Omega_z + YGz wx, rotated: eps_e' += c dx -
 *    s dy, eps_n' += s dx + c dy;
 *  - azimuth gyro. */
#define SRC_LIST(X) \
    X(TS_DH, TS_EHSF, k1 * h) \
    X(TS_DH, TS_EPO, k1) \
    X(TS_DH, TS_CSP, k1 * v2) \
    X(TS_DH, TS_TAUB, -k1 * vz) \
    X(TS_DVZ, TS_EHSF, k2 * h) \
    X(TS_DVZ, TS_EPO, k2) \
    X(TS_DVZ, TS_CSP, k2 * v2) \
    X(TS_DVZ, TS_TAUB, -k2 * vz) \
    X(TS_DVZ, TS_ABZ, 1.0) \
    X(TS_DVZ, TS_ASFZ, fz) \
    X(TS_DVZ, TS_ZAX, -fy) \
    X(TS_DVZ, TS_ZAY, fx) \
    X(TS_DVZ, TS_DGZ, 1.0) \
    X(TS_DAHAT, TS_EHSF, -k3 * h) \
    X(TS_DAHAT, TS_EPO, -k3) \
    X(TS_DAHAT, TS_CSP, -k3 * v2) \
    X(TS_DAHAT, TS_TAUB, k3 * vz) \
    X(TS_DVE, TS_ABX, ca) \
    X(TS_DVE, TS_ABY, -sa) \
    X(TS_DVE, TS_ASFX, ca * fx) \
    X(TS_DVE, TS_ASFY, -sa * fy) \
    X(TS_DVE, TS_XAY, ca * -fz) \
    X(TS_DVE, TS_YAX, -sa * fz) \
    X(TS_DVE, TS_XAZ, ca * fy) \
    X(TS_DVE, TS_YAZ, -sa * -fx) \
    X(TS_DVE, TS_DGE, 1.0) \
    X(TS_DVN, TS_ABX, sa) \
    X(TS_DVN, TS_ABY, ca) \
    X(TS_DVN, TS_ASFX, sa * fx) \
    X(TS_DVN, TS_ASFY, ca * fy) \
    X(TS_DVN, TS_XAY, sa * -fz) \
    X(TS_DVN, TS_YAX, ca * fz) \
    X(TS_DVN, TS_XAZ, sa * fy) \
    X(TS_DVN, TS_YAZ, ca * -fx) \
    X(TS_DVN, TS_DGN, 1.0) \
    X(TS_EPS_E, TS_DXF, ca) \
    X(TS_EPS_E, TS_DYF, -sa) \
    X(TS_EPS_E, TS_DXX, ca * fx) \
    X(TS_EPS_E, TS_DYX, -sa * fx) \
    X(TS_EPS_E, TS_DXY, ca * fy) \
    X(TS_EPS_E, TS_DYY, -sa * fy) \
    X(TS_EPS_E, TS_DXXY, ca * fxy) \
    X(TS_EPS_E, TS_DYXY, -sa * fxy) \
    X(TS_EPS_E, TS_GSFX, ca * wx) \
    X(TS_EPS_E, TS_GSFY, -sa * wy) \
    X(TS_EPS_E, TS_XGY, ca * Om_z) \
    X(TS_EPS_E, TS_YGX, -sa * -Om_z) \
    X(TS_EPS_E, TS_XGZ, ca * -wy) \
    X(TS_EPS_E, TS_YGZ, -sa * wx) \
    X(TS_EPS_N, TS_DXF, sa) \
    X(TS_EPS_N, TS_DYF, ca) \
    X(TS_EPS_N, TS_DXX, sa * fx) \
    X(TS_EPS_N, TS_DYX, ca * fx) \
    X(TS_EPS_N, TS_DXY, sa * fy) \
    X(TS_EPS_N, TS_DYY, ca * fy) \
    X(TS_EPS_N, TS_DXXY, sa * fxy) \
    X(TS_EPS_N, TS_DYXY, ca * fxy) \
    X(TS_EPS_N, TS_GSFX, sa * wx) \
    X(TS_EPS_N, TS_GSFY, ca * wy) \
    X(TS_EPS_N, TS_XGY, sa * Om_z) \
    X(TS_EPS_N, TS_YGX, ca * -Om_z) \
    X(TS_EPS_N, TS_XGZ, sa * -wy) \
    X(TS_EPS_N, TS_YGZ, ca * wx) \
    X(TS_EPS_Z, TS_DZF, 1.0) \
    X(TS_EPS_Z, TS_DZY, fy) \
    X(TS_EPS_Z, TS_DZZ, fz) \
    X(TS_EPS_Z, TS_DZYZ, fy * fz) \
    X(TS_EPS_Z, TS_GSFZ, Om_z) \
    X(TS_EPS_Z, TS_ZGX, wy) \
    X(TS_EPS_Z, TS_ZGY, -wx)

/* The pattern (row, column) of all entries, navigation columns first, and
 * the entry counts the header promises (checked at compile time). */
#define PAT_ROW(r, c, val) (unsigned char)(r),
#define PAT_COL(r, c, val) (unsigned char)(c),
#define PAT_ONE(r, c, val) +1
static const unsigned char pat_row[] = {NN_LIST(PAT_ROW) SRC_LIST(PAT_ROW)};
static const unsigned char pat_col[] = {NN_LIST(PAT_COL) SRC_LIST(PAT_COL)};
enum { N_NN_ENTRIES = 0 NN_LIST(PAT_ONE), N_SRC_ENTRIES = 0 SRC_LIST(PAT_ONE) };
typedef char pattern_size_check[(N_NN_ENTRIES == TRUTH_NNZ_NN &&
                                 N_NN_ENTRIES + N_SRC_ENTRIES == TRUTH_NNZ_NAV &&
                                 sizeof(pat_row) == TRUTH_NNZ_NAV) ? 1 : -1];
#undef PAT_ROW
#undef PAT_COL
#undef PAT_ONE

/* Every navigation-row nonzero of F at sample s, in pattern order (once
 * per sample: truth_step keeps the last sample's values). */
static void coef_fill(const truth_params *p, const sim_traj_sample *s, double v[TRUTH_NNZ_NAV])
{
    const double R = p->r_ft;
    const double W = p->omega_rps;
    const double sl = sin(s->lat_rad), cl = cos(s->lat_rad);
    const double tl = sl / cl;
    const double ve = s->v_enu_fps[0], vn = s->v_enu_fps[1], vz = s->v_enu_fps[2];
    const double fe = s->fsp_enu_fps2[0], fn = s->fsp_enu_fps2[1], fz = s->fsp_enu_fps2[2];
    const double h = s->alt_ft, spd = s->speed_fps;
    const double ca = s->wander_rad == 0.0 ? 1.0 : cos(s->wander_rad);
    const double sa = s->wander_rad == 0.0 ? 0.0 : sin(s->wander_rad);
    const double k1 = p->loop_gains_on ? p->k1_ps : 0.0;
    const double k2 = p->loop_gains_on ? p->k2_ps2 : 0.0;
    const double k3 = p->loop_gains_on ? p->k3_ps3 : 0.0;
    /* Table 2-3 */
    const double rho_e = -vn / R, rho_n = ve / R, rho_z = ve * tl / R;
    const double Om_n = W * cl, Om_z = W * sl;
    const double w_e = rho_e, w_n = rho_n + Om_n, w_z = rho_z + Om_z;
    const double kz = vz / R;
    const double F42 = 2.0 * (Om_n * vn + Om_z * vz) + rho_n * vn / (cl * cl);
    const double F43 = rho_z * rho_e + rho_n * kz;
    const double F44 = -rho_e * tl - kz;
    const double F52 = -2.0 * Om_n * ve - rho_n * ve / (cl * cl);
    const double F53 = rho_n * rho_z - rho_e * kz;
    const double F63 = 2.0 * p->g_fps2 / R - (rho_n * rho_n + rho_e * rho_e);
    const double F92 = w_n + rho_z * tl;
    /* platform axes (wander angle alpha, x from east ccw) */
    const double fx = ca * fe + sa * fn, fy = -sa * fe + ca * fn;
    const double wx = ca * w_e + sa * w_n, wy = -sa * w_e + ca * w_n;
    const double fxy = fx * fy;
    const double v2 = spd * spd;
    int n = 0;
#define PUT(r, c, val) v[n++] = (val);
    NN_LIST(PUT)
    SRC_LIST(PUT)
#undef PUT
}

/* ---- error sources ------------------------------------------------------ */

/* Inverse correlation time of a Markov source at speed v (1/s); 0 otherwise. */
static double source_beta(const sim_source *s, double speed_fps)
{
    if (s->model == SRC_MARKOV_TIME) {
        return s->beta_ps;
    }
    if (s->model == SRC_MARKOV_DIST) {
        return speed_fps / s->corr_dist_ft;
    }
    return 0.0;
}

/* Table lookup with a cursor: *lo is the interval [t_lo, t_lo+1) of the
 * previous lookup, tried (with the next one) before bisecting, since the
 * step's times only move forward.  The interval is unique (the times
 * increase strictly), so the value does not depend on the cursor. */
static double table_lookup(const sim_source *src, double t_s, size_t *lo_hint)
{
    size_t n = src->table_len, lo = 0, hi;
    const double *tt = src->table_t_s;
    if (t_s <= tt[0]) {
        return src->table_val[0];
    }
    if (t_s >= tt[n - 1]) {
        return src->table_val[n - 1];
    }
    lo = *lo_hint;
    if (lo + 1 < n && tt[lo] <= t_s && t_s < tt[lo + 1]) {
        hi = lo + 1;
    } else if (lo + 2 < n && tt[lo + 1] <= t_s && t_s < tt[lo + 2]) {
        lo = lo + 1;
        hi = lo + 1;
    } else {
        lo = 0;
        hi = n - 1;
        while (hi - lo > 1) {            /* bisection: table times increase */
            size_t mid = (lo + hi) / 2;
            if (tt[mid] <= t_s) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
    }
    *lo_hint = lo;
    {
        double t0 = tt[lo], t1 = tt[hi];
        double w = (t_s - t0) / (t1 - t0);
        return src->table_val[lo] + w * (src->table_val[hi] - src->table_val[lo]);
    }
}

double truth_table_value(const sim_source *src, double t_s)
{
    size_t lo = 0;
    return table_lookup(src, t_s, &lo);
}

/* a table of source i (table_len > 0): error sources only, finite, times increasing */
static int table_valid(const sim_source *s, int i)
{
    size_t j;
    if (is_nav_state(i) || s->table_len > SIM_MAX_TABLE) {
        return 0;
    }
    for (j = 0; j < s->table_len; ++j) {
        if (!finite_d(s->table_t_s[j]) || !finite_d(s->table_val[j])) {
            return 0;
        }
        if (j > 0 && !(s->table_t_s[j] > s->table_t_s[j - 1])) {
            return 0;
        }
    }
    return 1;
}

static int source_valid(const sim_source *s, int i)
{
    if (!finite_d(s->x0) || !finite_d(s->sigma) || !finite_d(s->beta_ps) ||
        !finite_d(s->corr_dist_ft) || !finite_d(s->q_density) || !finite_d(s->sigma0)) {
        return 0;
    }
    if (s->sigma < 0.0 || s->beta_ps < 0.0 || s->q_density < 0.0 || s->sigma0 < 0.0) {
        return 0;
    }
    switch (s->model) {
    case SRC_CONSTANT:
    case SRC_RANDOM_WALK:
    case SRC_MARKOV_TIME:
    case SRC_DYNAMIC:
        break;
    case SRC_MARKOV_DIST:
        if (!(s->corr_dist_ft > 0.0)) {
            return 0;
        }
        break;
    default:
        return 0;
    }
    return s->table_len == 0 || table_valid(s, i);
}

static int params_valid(const truth_params *p)
{
    return finite_d(p->k1_ps) && finite_d(p->k2_ps2) && finite_d(p->k3_ps3) &&
           finite_d(p->g_fps2) && finite_d(p->r_ft) && p->r_ft > 0.0 &&
           finite_d(p->omega_rps);
}

/* ---- public ------------------------------------------------------------- */

void truth_default_params(truth_params *p)
{
    p->k1_ps = 3.0e-2;          /* Section 2.2 */
    p->k2_ps2 = 3.0e-4;
    p->k3_ps3 = 1.0e-6;
    p->g_fps2 = SIM_G_FPS2;
    p->r_ft = SIM_R_SPHERE_FT;
    p->omega_rps = SIM_OMEGA_E;
    p->loop_gains_on = 1;
    p->derive_nav_x0 = 1;
    p->noise_on = 1;
}

static void set_const(sim_source *s, double x0)
{
    s->model = SRC_CONSTANT;
    s->x0 = x0;
    s->sigma0 = fabs(x0);
}

static void set_rw(sim_source *s, double x0, double q)
{
    s->model = SRC_RANDOM_WALK;
    s->x0 = x0;
    s->q_density = q;
    s->sigma0 = fabs(x0);
}

static void set_markov_dist(sim_source *s, double sigma, double d_ft)
{
    s->model = SRC_MARKOV_DIST;
    s->x0 = sigma;              /* started at +1 sigma (Section 2.1) */
    s->sigma = sigma;
    s->sigma0 = sigma;
    s->corr_dist_ft = d_ft;
}

void truth_default_sources(sim_source src[TS_COUNT])
{
    const double dph = SIM_DEG_PER_HR;
    const double g = SIM_G_FPS2;
    const double per_hr = 1.0 / 3600.0;
    int i;
    memset(src, 0, sizeof(sim_source) * (size_t)TS_COUNT);
    for (i = 0; i < TS_COUNT; ++i) {
        src[i].model = SRC_DYNAMIC;
    }
    /* Section 2.5 navigation errors (dlat, dlon, dh, dahat derived at init) */
    src[TS_DVE].x0 = 5.0;
    src[TS_DVN].x0 = 5.0;
    src[TS_DVZ].x0 = 0.1;
    src[TS_EPS_E].x0 = -1.0 * SIM_ARCMIN;
    src[TS_EPS_N].x0 = 1.0 * SIM_ARCMIN;
    src[TS_EPS_Z].x0 = 5.0e-4;                  /* choice, docs/spec/truth_model.md section 7 */
    /* Table 2-5, random walks */
    set_rw(&src[TS_DXF], 0.003 * dph, (0.003 * dph) * (0.003 * dph) * per_hr);
    set_rw(&src[TS_DYF], 0.003 * dph, (0.003 * dph) * (0.003 * dph) * per_hr);
    set_rw(&src[TS_DZF], -0.295 * dph, (0.005 * dph) * (0.005 * dph) * per_hr);
    set_rw(&src[TS_TU], 1000.0, 1.0);           /* clock phase; F adds 13 + 52 */
    set_rw(&src[TS_ABX], 50.0 * SIM_UG_FPS2, (10.0 * SIM_UG_FPS2) * (10.0 * SIM_UG_FPS2) * per_hr);
    set_rw(&src[TS_ABY], 50.0 * SIM_UG_FPS2, (10.0 * SIM_UG_FPS2) * (10.0 * SIM_UG_FPS2) * per_hr);
    set_rw(&src[TS_ABZ], 100.0 * SIM_UG_FPS2, (10.0 * SIM_UG_FPS2) * (10.0 * SIM_UG_FPS2) * per_hr);
    /* first-order Markov */
    set_markov_dist(&src[TS_EPO], 500.0, 250.0 * SIM_FT_PER_NMI);
    set_markov_dist(&src[TS_DGE], 26.0 * SIM_UG_FPS2, 10.0 * SIM_FT_PER_NMI);
    set_markov_dist(&src[TS_DGN], 17.0 * SIM_UG_FPS2, 10.0 * SIM_FT_PER_NMI);
    set_markov_dist(&src[TS_DGZ], 35.0 * SIM_UG_FPS2, 60.0 * SIM_FT_PER_NMI);
    src[TS_TRU].model = SRC_MARKOV_TIME;
    src[TS_TRU].x0 = 10.0;
    src[TS_TRU].sigma = 10.0;
    src[TS_TRU].sigma0 = 10.0;
    src[TS_TRU].beta_ps = 1.0 / 7200.0;
    /* random constants */
    for (i = TS_DXX; i <= TS_DZZ; ++i) {
        set_const(&src[i], 0.3 * dph / g);
    }
    for (i = TS_DXXY; i <= TS_DZYZ; ++i) {
        set_const(&src[i], 0.04 * dph / (g * g));
    }
    set_const(&src[TS_GSFX], 300.0e-6);
    set_const(&src[TS_GSFY], 300.0e-6);
    set_const(&src[TS_GSFZ], 1000.0e-6);
    set_const(&src[TS_XGY], 40.0 * SIM_ARCSEC);     /* signs: choice (docs) */
    set_const(&src[TS_XGZ], -40.0 * SIM_ARCSEC);
    set_const(&src[TS_YGX], -40.0 * SIM_ARCSEC);
    set_const(&src[TS_YGZ], 40.0 * SIM_ARCSEC);
    set_const(&src[TS_ZGX], 40.0 * SIM_ARCSEC);
    set_const(&src[TS_ZGY], -40.0 * SIM_ARCSEC);
    set_const(&src[TS_ASFX], 150.0e-6);
    set_const(&src[TS_ASFY], 150.0e-6);
    set_const(&src[TS_ASFZ], 150.0e-6);
    set_const(&src[TS_XAY], -30.0 * SIM_ARCSEC);    /* docs/spec/truth_model.md section 5, Eqs. 4-5, 4-6 */
    set_const(&src[TS_XAZ], 180.0 * SIM_ARCSEC);    /* choice (Fig. 2-9 remark) */
    set_const(&src[TS_YAX], 30.0 * SIM_ARCSEC);     /* docs/spec/truth_model.md section 5 */
    set_const(&src[TS_YAZ], -180.0 * SIM_ARCSEC);   /* choice (Fig. 2-9 remark) */
    set_const(&src[TS_ZAX], 30.0 * SIM_ARCSEC);     /* choice */
    set_const(&src[TS_ZAY], -30.0 * SIM_ARCSEC);    /* choice */
    set_const(&src[TS_EHSF], 0.03);
    set_const(&src[TS_AGING], 2.0e-7);
    set_const(&src[TS_BU], 1.0);
    set_const(&src[TS_CSP], 1.54e-4);
    set_const(&src[TS_TAUB], 0.25);
}

double truth_baro_error(const truth_model *tm, const sim_traj_sample *s,
                        truth_baro_parts *parts)
{
    const double *x = tm->x;
    truth_baro_parts b;
    b.e_po_ft = x[TS_EPO];
    b.temp_ft = s->alt_ft * x[TS_EHSF];
    b.sp_ft = x[TS_CSP] * s->speed_fps * s->speed_fps;
    b.lag_ft = -x[TS_TAUB] * s->v_enu_fps[2];
    b.total_ft = b.e_po_ft + b.temp_ft + b.sp_ft + b.lag_ft;     /* Eq. 2-6 */
    if (parts != NULL) {
        *parts = b;
    }
    return b.total_ft;
}

int truth_fill_F(const truth_params *p, const sim_source src[TS_COUNT],
                 const sim_traj_sample *s, double F[TS_COUNT * TS_COUNT])
{
    double v[TRUTH_NNZ_NAV];
    int e, i;
    if (p == NULL || src == NULL || s == NULL || F == NULL || !params_valid(p) ||
        !sample_finite(s)) {
        return TRUTH_ERR_ARG;
    }
    for (i = 0; i < TS_COUNT; ++i) {
        if (!source_valid(&src[i], i)) {
            return TRUTH_ERR_ARG;
        }
    }
    memset(F, 0, sizeof(double) * (size_t)(TS_COUNT * TS_COUNT));
    coef_fill(p, s, v);
    for (e = 0; e < TRUTH_NNZ_NAV; ++e) {
        F[pat_row[e] * TS_COUNT + pat_col[e]] += v[e];
    }
    /* Table 2-2e: clock couplings */
    F[TS_TU * TS_COUNT + TS_BU] = 1.0;
    F[TS_TU * TS_COUNT + TS_TRU] = 1.0;
    F[TS_BU * TS_COUNT + TS_AGING] = 1.0;
    /* the sources' own dynamics (Markov rows 47-50, 52) */
    for (i = 0; i < TS_COUNT; ++i) {
        if (!is_nav_state(i)) {
            F[i * TS_COUNT + i] += -source_beta(&src[i], s->speed_fps);
        }
    }
    return TRUTH_OK;
}

/* 1 when source i changes within a step on its own (table, Markov, random
 * walk); its columns then need the mid-step correction of truth_step. */
static int source_moves(const sim_source *s)
{
    return s->table_len > 0 || s->model == SRC_MARKOV_TIME || s->model == SRC_MARKOV_DIST ||
           ((s->model == SRC_RANDOM_WALK || s->model == SRC_DYNAMIC) && s->q_density > 0.0);
}

/* The sources that move on their own, by kind, for the step loop, and
 * the number of N(0,1) draws a step takes (random walks, then Markov
 * sources with sigma > 0). */
static void classify_sources(truth_model *tm, const sim_source src[TS_COUNT],
                             const truth_params *p)
{
    int i;
    for (i = 0; i < TS_COUNT; ++i) {
        const sim_source *s = &src[i];
        if (is_nav_state(i)) {
            continue;
        }
        if (s->table_len > 0) {
            tm->tab_idx[tm->n_tab++] = (unsigned char)i;
        } else if (s->model == SRC_MARKOV_TIME || s->model == SRC_MARKOV_DIST) {
            tm->mk_idx[tm->n_mk++] = (unsigned char)i;
            tm->n_noise += (p->noise_on && s->sigma > 0.0) ? 1 : 0;
        } else if ((s->model == SRC_RANDOM_WALK || s->model == SRC_DYNAMIC) &&
                   s->q_density > 0.0) {
            tm->rw_idx[tm->n_rw++] = (unsigned char)i;
            tm->n_noise += p->noise_on ? 1 : 0;
        }
    }
}

/* Entries of the source columns whose source moves within a step, and
 * the distinct sources among them. */
static void index_moving(truth_model *tm, const sim_source src[TS_COUNT])
{
    int i, e, used;
    for (e = TRUTH_NNZ_NN; e < TRUTH_NNZ_NAV; ++e) {
        if (source_moves(&src[pat_col[e]])) {
            tm->mv_entry[tm->n_mv] = (unsigned char)e;
            tm->mv_nrow[tm->n_mv] = (unsigned char)NV(pat_row[e]);
            tm->n_mv++;
        }
    }
    for (i = 0; i < TS_COUNT; ++i) {
        used = 0;
        for (e = 0; e < tm->n_mv; ++e) {
            used |= pat_col[tm->mv_entry[e]] == i;
        }
        if (used) {
            tm->mv_src[tm->n_mv_src++] = (unsigned char)i;
        }
    }
}

/* Shared tail of the two initializers: x holds x(t0), rng is seeded. */
static int init_common(truth_model *tm, const sim_source src[TS_COUNT], const truth_params *p,
                       const sim_traj_sample *s0, const sim_rng *rng, const double x[TS_COUNT])
{
    int i;
    for (i = 0; i < TS_COUNT; ++i) {
        if (!finite_d(x[i])) {
            return TRUTH_ERR_ARG;
        }
    }
    memset(tm, 0, sizeof(*tm));
    tm->p = *p;
    memcpy(tm->src, src, sizeof(sim_source) * (size_t)TS_COUNT);
    memcpy(tm->x, x, sizeof(double) * (size_t)TS_COUNT);
    for (i = 0; i < TS_COUNT; ++i) {
        if (src[i].table_len > 0) {
            tm->x[i] = truth_table_value(&src[i], s0->t_s);
        }
    }
    tm->t_s = s0->t_s;
    tm->rng = *rng;
    memcpy(tm->pat_row, pat_row, sizeof(pat_row));
    memcpy(tm->pat_col, pat_col, sizeof(pat_col));
    tm->n_nn = TRUTH_NNZ_NN;
    classify_sources(tm, src, p);
    index_moving(tm, src);
    tm->cache_valid = 0;
    return TRUTH_OK;
}

static int init_args_valid(const sim_source src[TS_COUNT], const truth_params *p,
                           const sim_traj_sample *s0)
{
    int i;
    if (src == NULL || p == NULL || s0 == NULL || !params_valid(p) || !sample_finite(s0)) {
        return 0;
    }
    for (i = 0; i < TS_COUNT; ++i) {
        if (!source_valid(&src[i], i)) {
            return 0;
        }
    }
    return 1;
}

/* Section 2.5.  Eq. 2-17 as dh(0) = dhb(0) (Eq. 2-6): the report derives it
 * from "closed loop altitude error equal to the baro-altimeter error" at a
 * level start, so the printed form is Eq. 2-6 at v_z = 0; keeping -tau_b v_z
 * makes the premise hold for a start that is not level. */
int truth_section_2_5(double x[TS_COUNT], const truth_start *s0, double g_fps2, double r_ft,
                      unsigned eqs)
{
    if (x == NULL || s0 == NULL || (eqs & ~TRUTH_EQ_ALL) != 0u) {
        return TRUTH_ERR_ARG;
    }
    if (eqs & TRUTH_EQ_2_15) {
        x[TS_DLAT] = -x[TS_EPS_E];                                          /* Eq. 2-15 */
    }
    if (eqs & TRUTH_EQ_2_16) {
        x[TS_DLON] = x[TS_EPS_N] / cos(s0->lat_rad);                        /* Eq. 2-16 */
    }
    if (eqs & TRUTH_EQ_2_17) {
        x[TS_DH] = x[TS_EPO] + x[TS_EHSF] * s0->alt_ft +
                   x[TS_CSP] * (s0->speed_fps * s0->speed_fps) -
                   x[TS_TAUB] * s0->vz_fps;                                 /* Eq. 2-17 (2-6) */
    }
    if (eqs & TRUTH_EQ_2_18) {
        x[TS_DAHAT] = x[TS_ABZ] + x[TS_ASFZ] * g_fps2 + x[TS_DGZ] +
                      (2.0 * g_fps2 / r_ft) * x[TS_DH];                     /* Eq. 2-18 */
    }
    return TRUTH_OK;
}

/* The same sums with every term at its largest magnitude. */
int truth_section_2_5_bound(double b[TS_COUNT], const truth_start *s0, double g_fps2,
                            double r_ft, unsigned eqs)
{
    if (b == NULL || s0 == NULL || (eqs & ~TRUTH_EQ_ALL) != 0u) {
        return TRUTH_ERR_ARG;
    }
    if (eqs & TRUTH_EQ_2_15) {
        b[TS_DLAT] = b[TS_EPS_E];
    }
    if (eqs & TRUTH_EQ_2_16) {
        b[TS_DLON] = b[TS_EPS_N] / fabs(cos(s0->lat_rad));
    }
    if (eqs & TRUTH_EQ_2_17) {
        b[TS_DH] = b[TS_EPO] + b[TS_EHSF] * fabs(s0->alt_ft) +
                   b[TS_CSP] * (s0->speed_fps * s0->speed_fps) + b[TS_TAUB] * fabs(s0->vz_fps);
    }
    if (eqs & TRUTH_EQ_2_18) {
        b[TS_DAHAT] = b[TS_ABZ] + b[TS_ASFZ] * fabs(g_fps2) + b[TS_DGZ] +
                      fabs(2.0 * g_fps2 / r_ft) * b[TS_DH];
    }
    return TRUTH_OK;
}

int truth_init(truth_model *tm, const sim_source src[TS_COUNT], const truth_params *p,
               const sim_traj_sample *s0, uint64_t seed)
{
    int i;
    double x[TS_COUNT];
    sim_rng rng;
    if (tm == NULL || !init_args_valid(src, p, s0)) {
        return TRUTH_ERR_ARG;
    }
    rng_seed(&rng, seed);
    for (i = 0; i < TS_COUNT; ++i) {
        const sim_source *s = &src[i];
        if (s->table_len > 0) {
            x[i] = truth_table_value(s, s0->t_s);
        } else if (s->draw_x0) {
            x[i] = s->sigma0 * rng_gauss(&rng);
        } else {
            x[i] = s->x0;
        }
    }
    if (p->derive_nav_x0) {
        truth_start st;
        st.lat_rad = s0->lat_rad;
        st.alt_ft = s0->alt_ft;
        st.speed_fps = s0->speed_fps;
        st.vz_fps = s0->v_enu_fps[2];
        (void)truth_section_2_5(x, &st, p->g_fps2, p->r_ft, TRUTH_EQ_ALL);
    }
    return init_common(tm, src, p, s0, &rng, x);
}

int truth_init_state(truth_model *tm, const sim_source src[TS_COUNT], const truth_params *p,
                     const sim_traj_sample *s0, uint64_t seed, const double x0[TS_COUNT])
{
    sim_rng rng;
    if (tm == NULL || x0 == NULL || !init_args_valid(src, p, s0)) {
        return TRUTH_ERR_ARG;
    }
    rng_seed(&rng, seed);
    return init_common(tm, src, p, s0, &rng, x0);
}

const double *truth_state(const truth_model *tm)
{
    return tm->x;
}

double truth_time(const truth_model *tm)
{
    return tm->t_s;
}

/* u = B s: the source columns' contribution to the navigation rows, in
 * NV order (SRC_LIST unrolled; coef holds the whole pattern). */
static void source_forcing(const double *coef, const double *x, double u[NAV_N])
{
    double acc[NAV_N] = {0.0};
    const double *c = coef + TRUTH_NNZ_NN;
    int n = 0, e;
#define SRC_ACC(r, col, val) acc[NV(r)] += c[n++] * x[col];
    SRC_LIST(SRC_ACC)
#undef SRC_ACC
    for (e = 0; e < NAV_N; ++e) {
        u[e] = acc[e];
    }
}

/* gcc 12's -fanalyzer does not see the callers' loops fill all of xn and
 * u (it reports xn[1..9] unset); every element is written before the call. */
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wanalyzer-use-of-uninitialized-value"
/* y = A xn + u on the compact navigation vectors (NV order), A the
 * navigation columns: the entries of NN_LIST unrolled. */
static void nav_deriv(const double *coef, const double xn[NAV_N], const double u[NAV_N],
                      double y[NAV_N])
{
    double acc[NAV_N];
    int n = 0, e;
    for (e = 0; e < NAV_N; ++e) {
        acc[e] = u[e];
    }
#define NN_ACC(r, c, val) acc[NV(r)] += coef[n++] * xn[NV(c)];
    NN_LIST(NN_ACC)
#undef NN_ACC
    for (e = 0; e < NAV_N; ++e) {
        y[e] = acc[e];
    }
}
#pragma GCC diagnostic pop

/* Length of the mid-step navigation-column coefficients: TRUTH_NNZ_NN
 * rounded up to even, so that the compiler can pair the averages in SIMD
 * registers without a remainder loop (the extra one is a source entry). */
#define CM_N (TRUTH_NNZ_NN + TRUTH_NNZ_NN % 2)

/* Markov sources over one step: exact first-order discretization, noise
 * from w[*iw...], and the conditional mean at mid-step in xmid. */
static void step_markov(const truth_model *tm, const double x[TS_COUNT],
                        const sim_traj_sample *from, const sim_traj_sample *to, double dt,
                        const double *w, int *iw, double xs_new[TS_COUNT],
                        double xmid[TS_COUNT])
{
    double arg1, arg2, arg1_prev = 0.0, arg2_prev = 0.0, m1 = 0.0, m2 = 0.0;
    int i, e;
    for (e = 0; e < tm->n_mk; ++e) {
        /* beta is linear in time over the step (speed linear): a1, a2 =
         * integral of beta over each half step; with m = expm1(-a):
         * phi = 1 + m and 1 - phi^2 = -m (2 + m), without cancellation.
         * expm1 only for new arguments: a2 = a1 at constant speed, and
         * sources of the same correlation distance share them. */
        const sim_source *s;
        double b0, b1, m12, phi1, phi2, var1, var2, var12;
        i = tm->mk_idx[e];
        s = &tm->src[i];
        b0 = source_beta(s, from->speed_fps);
        b1 = source_beta(s, to->speed_fps);
        arg1 = -0.125 * dt * (3.0 * b0 + b1);            /* -a1 */
        arg2 = -0.125 * dt * (b0 + 3.0 * b1);            /* -a2 */
        if (e == 0 || arg1 != arg1_prev || arg2 != arg2_prev) {
            m1 = expm1(arg1);
            m2 = (arg2 == arg1) ? m1 : expm1(arg2);
            arg1_prev = arg1;
            arg2_prev = arg2;
        }
        m12 = m1 + m2 + m1 * m2;                        /* expm1(-(a1 + a2)) */
        phi1 = 1.0 + m1;
        phi2 = 1.0 + m2;
        var1 = -m1 * (2.0 + m1);
        var2 = -m2 * (2.0 + m2);
        var12 = -m12 * (2.0 + m12);
        xs_new[i] = (1.0 + m12) * x[i];
        if (tm->p.noise_on && s->sigma > 0.0) {
            xs_new[i] += s->sigma * sqrt(var12) * w[(*iw)++];
        }
        if (var12 > 0.0) {
            xmid[i] = (phi1 * var2 * x[i] + phi2 * var1 * xs_new[i]) / var12;
        } else {
            xmid[i] = 0.5 * (x[i] + xs_new[i]);         /* beta = 0: constant */
        }
    }
}

/* 1. error sources: exact scalar discretization with noise, and the
 * value at mid-step that the navigation block's RK4 needs: the
 * conditional mean given both ends (exact without noise).  xmid is
 * read only for the moving sources (set below) and the clock's BU and
 * TRU (which may not move).  x is the state at the start (the model's
 * own, or a column of the linear form); tables 0 sets the prescribed
 * sources to 0 instead of their table values (truth_step_linear). */
static void step_sources(truth_model *tm, const double x[TS_COUNT], int tables,
                         const sim_traj_sample *from, const sim_traj_sample *to, double dt,
                         const double *w, double xs_new[TS_COUNT], double xmid[TS_COUNT])
{
    int i, e, iw = 0;
    memcpy(xs_new, x, sizeof(double) * TS_COUNT);
    xmid[TS_BU] = x[TS_BU];
    xmid[TS_TRU] = x[TS_TRU];
    for (e = 0; e < tm->n_tab; ++e) {
        i = tm->tab_idx[e];
        if (tables) {
            xmid[i] = table_lookup(&tm->src[i], from->t_s + 0.5 * dt, &tm->tab_lo[i]);
            xs_new[i] = table_lookup(&tm->src[i], to->t_s, &tm->tab_lo[i]);
        } else {
            xmid[i] = 0.0;
            xs_new[i] = 0.0;
        }
    }
    for (e = 0; e < tm->n_rw; ++e) {
        i = tm->rw_idx[e];
        if (tm->p.noise_on) {
            xs_new[i] += sqrt(tm->src[i].q_density * dt) * w[iw++];
        }
        xmid[i] = 0.5 * (x[i] + xs_new[i]);             /* Brownian bridge mean */
    }
    step_markov(tm, x, from, to, dt, w, &iw, xs_new, xmid);
    /* clock couplings (Table 2-2e): Simpson's rule, exact for the constant
     * aging (linear frequency bias) */
    if (tm->src[TS_BU].table_len == 0) {
        xs_new[TS_BU] += 0.5 * dt * (x[TS_AGING] + xs_new[TS_AGING]);
        xmid[TS_BU] = 0.5 * (x[TS_BU] + xs_new[TS_BU]);
    }
    if (tm->src[TS_TU].table_len == 0) {
        xs_new[TS_TU] += dt / 6.0 * (x[TS_BU] + x[TS_TRU] + 4.0 * (xmid[TS_BU] + xmid[TS_TRU]) +
                                     xs_new[TS_BU] + xs_new[TS_TRU]);
    }

}

/* 2. navigation block: RK4 with F linear in time over the step (c0, c1
 * the ends, cm the mid-step; u0 the forcing at the start).
 * Forcing at mid-step, B_mid s_mid with B_mid = (B0 + B1)/2, from the
 * ends: B_mid s_mid = (u0 + u1)/2 - (B1 - B0)(s1 - s0)/4
 *                     + B_mid (s_mid - (s0 + s1)/2),
 * where only the moving sources' columns contribute to the last two.
 * u1 receives the forcing at the end. */
static void step_navigation(const truth_model *tm, const double x[TS_COUNT], const double *c0,
                            const double *c1, const double *cm, const double u0[NAV_N],
                            double dt, const double xmid[TS_COUNT], double xs_new[TS_COUNT],
                            double u1[NAV_N])
{
    /* zeroed: cppcheck cannot see that only the moving sources' entries,
     * the ones set below, are read */
    double um[NAV_N], xn[NAV_N], ds[TS_COUNT] = {0.0}, dmid[TS_COUNT] = {0.0};
    double k1[NAV_N], k2[NAV_N], k3[NAV_N], k4[NAV_N], xt[NAV_N];
    int i, e;
    source_forcing(c1, xs_new, u1);
    for (e = 0; e < NAV_N; ++e) {
        um[e] = 0.5 * (u0[e] + u1[e]);
        xn[e] = x[nav_idx[e]];
    }
    for (e = 0; e < tm->n_mv_src; ++e) {
        i = tm->mv_src[e];
        ds[i] = xs_new[i] - x[i];
        dmid[i] = xmid[i] - (x[i] + 0.5 * ds[i]);
    }
    for (e = 0; e < tm->n_mv; ++e) {
        int q = tm->mv_entry[e], col = pat_col[q];
        um[tm->mv_nrow[e]] += 0.5 * (c0[q] + c1[q]) * dmid[col] - 0.25 * (c1[q] - c0[q]) * ds[col];
    }
    nav_deriv(c0, xn, u0, k1);
    for (e = 0; e < NAV_N; ++e) {
        xt[e] = xn[e] + 0.5 * dt * k1[e];
    }
    nav_deriv(cm, xt, um, k2);
    for (e = 0; e < NAV_N; ++e) {
        xt[e] = xn[e] + 0.5 * dt * k2[e];
    }
    nav_deriv(cm, xt, um, k3);
    for (e = 0; e < NAV_N; ++e) {
        xt[e] = xn[e] + dt * k3[e];
    }
    nav_deriv(c1, xt, u1, k4);
    for (e = 0; e < NAV_N; ++e) {
        xs_new[nav_idx[e]] = xn[e] + dt / 6.0 * (k1[e] + 2.0 * (k2[e] + k3[e]) + k4[e]);
    }
}

int truth_step(truth_model *tm, const sim_traj_sample *from, const sim_traj_sample *to)
{
    double dt, cm[CM_N], *c0, *c1;
    double u0[NAV_N], u1[NAV_N];
    double xs_new[TS_COUNT], xmid[TS_COUNT];
    double w[TS_COUNT];             /* the step's N(0,1) draws */
    int e, from_cached;

    if (tm == NULL || from == NULL || to == NULL || !sample_finite(to)) {
        return TRUTH_ERR_ARG;
    }
    from_cached = tm->cache_valid && memcmp(&tm->cache_sample, from, sizeof(*from)) == 0;
    if (!from_cached && !sample_finite(from)) {
        return TRUTH_ERR_ARG;
    }
    dt = to->t_s - from->t_s;
    if (!(dt > 0.0) || fabs(from->t_s - tm->t_s) > 1.0e-9 * (1.0 + fabs(tm->t_s))) {
        return TRUTH_ERR_TIME;
    }
    /* F coefficients at both ends (the start from the cache when it is the
     * previous end sample); F is linear in time in between */
    c0 = tm->coef[tm->cur];
    c1 = tm->coef[1 - tm->cur];
    if (!from_cached) {
        coef_fill(&tm->p, from, c0);
        source_forcing(c0, tm->x, tm->ucache[tm->cur]);
    }
    memcpy(u0, tm->ucache[tm->cur], sizeof(u0));
    coef_fill(&tm->p, to, c1);
    for (e = 0; e < CM_N; ++e) {
        cm[e] = 0.5 * (c0[e] + c1[e]);              /* navigation columns at mid-step */
    }
    rng_gauss_fill(&tm->rng, w, (size_t)tm->n_noise);

    step_sources(tm, tm->x, 1, from, to, dt, w, xs_new, xmid);
    step_navigation(tm, tm->x, c0, c1, cm, u0, dt, xmid, xs_new, u1);

    /* commit */
    memcpy(tm->x, xs_new, sizeof(xs_new));
    tm->t_s = to->t_s;
    tm->cache_sample = *to;
    memcpy(tm->ucache[1 - tm->cur], u1, sizeof(u1));
    tm->cur = 1 - tm->cur;
    tm->cache_valid = 1;
    return TRUTH_OK;
}

/* One input column of the linear step: the state at the start xin, the
 * draws w, the tables on or at 0 (step_sources), the result into xs_new. */
static void linear_column(truth_model *tm, const sim_traj_sample *from, const sim_traj_sample *to,
                          double dt, const double *c0, const double *c1, const double *cm,
                          const double xin[TS_COUNT], const double *w, int tables,
                          double xs_new[TS_COUNT])
{
    double u0[NAV_N], u1[NAV_N], xmid[TS_COUNT];
    step_sources(tm, xin, tables, from, to, dt, w, xs_new, xmid);
    source_forcing(c0, xin, u0);
    step_navigation(tm, xin, c0, c1, cm, u0, dt, xmid, xs_new, u1);
}

/* The step as a linear map, by the step's own functions applied to one
 * input at a time: the coefficients (both ends, mid-step) are evaluated
 * once, then each column -- the tables alone (u), each state's unit
 * vector with the tables at 0 (Phi), each draw's unit vector (Gamma) --
 * goes through step_sources and step_navigation as truth_step's state
 * does.  The step is linear in (x, w, table values), so
 * Phi x + Gamma w + u is truth_step's result up to the rounding of the
 * different order of the sums. */
int truth_step_linear(truth_model *tm, const sim_traj_sample *from, const sim_traj_sample *to,
                      double *phi, double *gamma, size_t ld_gamma, double u[TS_COUNT])
{
    double dt, c0[TRUTH_NNZ_NAV], c1[TRUTH_NNZ_NAV], cm[CM_N];
    double xin[TS_COUNT] = {0.0}, w[TS_COUNT] = {0.0}, xs_new[TS_COUNT];
    int e, i, j;

    if (tm == NULL || from == NULL || to == NULL || phi == NULL || u == NULL ||
        (tm->n_noise > 0 && (gamma == NULL || ld_gamma < (size_t)tm->n_noise)) ||
        !sample_finite(from) || !sample_finite(to)) {
        return TRUTH_ERR_ARG;
    }
    dt = to->t_s - from->t_s;
    if (!(dt > 0.0)) {
        return TRUTH_ERR_TIME;
    }
    coef_fill(&tm->p, from, c0);
    coef_fill(&tm->p, to, c1);
    for (e = 0; e < CM_N; ++e) {
        cm[e] = 0.5 * (c0[e] + c1[e]);
    }
    /* u: the tables alone */
    linear_column(tm, from, to, dt, c0, c1, cm, xin, w, 1, u);
    /* Phi: each state's unit vector, tables at 0 */
    for (j = 0; j < TS_COUNT; ++j) {
        xin[j] = 1.0;
        linear_column(tm, from, to, dt, c0, c1, cm, xin, w, 0, xs_new);
        xin[j] = 0.0;
        for (i = 0; i < TS_COUNT; ++i) {
            phi[i * TS_COUNT + j] = xs_new[i];
        }
    }
    /* Gamma: each draw's unit vector */
    for (j = 0; j < tm->n_noise; ++j) {
        if (j > 0) {
            w[j - 1] = 0.0;
        }
        w[j] = 1.0;
        linear_column(tm, from, to, dt, c0, c1, cm, xin, w, 0, xs_new);
        for (i = 0; i < TS_COUNT; ++i) {
            gamma[(size_t)i * ld_gamma + (size_t)j] = xs_new[i];
        }
    }
    return TRUTH_OK;
}
