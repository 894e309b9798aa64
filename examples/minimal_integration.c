/*
 * minimal_integration.c -- the igi filter in a navigation computer, in one
 * file: what an integrator writes around igi/filter.h (docs/integration.md).
 *
 * A simulated flight stands in for the aircraft: 600 s of level flight at
 * 25,000 ft, 800 ft/s, heading 045 from 42.5 N 71 W.  Everything on the
 * "aircraft" side is the example's own model and computes in double:
 *   - truth: the flight path on the WGS-84 ellipsoid, a receiver clock
 *     (phase and frequency error) and a baro altimeter with a bias;
 *   - the INS: truth plus an error state integrated at 50 Hz, driven by a
 *     horizontal accelerometer bias and gyro drift through the main
 *     couplings of the filter's F (Table 2-2: tilt, Schuler, earth and
 *     transport rate; the velocity Coriolis terms left out), and a
 *     vertical channel damped by the altimeter through the third-order
 *     baro loop the filter assumes (Table 2-2b, Eqs. 2-2, 2-3, 3-6);
 *   - GPS: 24 satellites on circular 55-degree orbits; those above 10
 *     degrees give a raw pseudo-range and range rate each second, with
 *     white noise from a small integer generator (the same on every
 *     machine).
 * The filter (design A, defaults of Table 3-1) takes every INS step, a
 * time update each second, then that second's raw measurements, and
 * closed loop: after the measurements every estimate the filter hands out
 * (igi_filter_feedback) is taken out of the INS, the receiver clock and
 * the altimeter, so the INS errors stay at the size of the estimation
 * error.  The program
 * prints the navigation errors every minute and at the end, and exits 1
 * if a final error exceeds its bound (EX_BOUND_* below), 2 if a filter call
 * fails.  Compiled with EX_AIDED=0 the GPS is never given to the filter:
 * the INS drifts and the bounds are exceeded (the test's negative control).
 *
 * Build: examples/CMakeLists.txt (host, and qemu Cortex-M4F / M7 in the
 * cross presets).
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include "igi/filter.h"
#include "igi/gps.h"
#include "igi/status.h"
#include "igi/version.h"

int main(void);

/* ---- Flight and sensor parameters ------------------------------------ */

#define EX_PI 3.14159265358979323846
#define EX_DEG (EX_PI / 180.0)
#define EX_ARCSEC (EX_DEG / 3600.0)
#define EX_DEG_PER_HR (EX_DEG / 3600.0)     /* rad/s */
#define EX_UG (32.174e-6)                    /* ft/s^2 */

#define EX_INS_HZ 50                         /* INS steps per second */
#define EX_STEP_US (1000000 / EX_INS_HZ)     /* INS step, integer microseconds */
#define EX_FLIGHT_S 600                      /* flight length */
#define EX_PRINT_EVERY_S 60

#define EX_WGS84_A_FT 20925646.325459316     /* 6378137 m */
#define EX_WGS84_E2 6.69437999014e-3
#define EX_EARTH_RATE_RPS 7.2921151467e-5
#define EX_G_FPS2 32.174

/* Baro loop gains (Table 2-3): the INS must use the filter's cfg values. */
#define EX_K1_PS 3.0e-2
#define EX_K2_PS2 3.0e-4
#define EX_K3_PS3 1.0e-6

#define EX_GPS_RADIUS_FT 87139107.6           /* 26,560 km */
#define EX_GPS_PERIOD_S 43082.0               /* half a sidereal day */
#define EX_GPS_INCL_RAD (55.0 * EX_DEG)
#define EX_N_PLANES 6
#define EX_SATS_PER_PLANE 4
#define EX_N_SATS (EX_N_PLANES * EX_SATS_PER_PLANE)
#define EX_ELEV_MASK_RAD (10.0 * EX_DEG)

/* 0: the GPS is never given to the filter (the test's negative control). */
#ifndef EX_AIDED
#define EX_AIDED 1
#endif

#define EX_SIGMA_PR_FT 20.0                  /* receiver noise, as the filter's default */
#define EX_SIGMA_PRR_FPS 0.45

/* Bounds on the final errors, 4.5-5x the filter's own 1-sigma at the end
 * of this flight (horizontal 2.8 ft, altitude 9.0 ft, velocity 0.09 ft/s in
 * both precisions): exceeded when the integration is wrong, not by an
 * unlucky draw (the draws are fixed anyway). */
#define EX_BOUND_HPOS_FT 15.0
#define EX_BOUND_ALT_FT 40.0
#define EX_BOUND_VEL_FPS 0.5

/* ---- Deterministic noise ---------------------------------------------- */

/* xorshift32; a normal draw as the sum of 12 uniforms minus 6 (variance 1):
 * integer state, no libm, the same sequence on host and target. */
static uint32_t ex_rng_state = 2463534242u;

static double ex_uniform(void)
{
    uint32_t x = ex_rng_state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    ex_rng_state = x;
    return (double)x / 4294967296.0;
}

static double ex_normal(void)
{
    double s = 0.0;
    int i;
    for (i = 0; i < 12; i++) {
        s += ex_uniform();
    }
    return s - 6.0;
}

/* ---- WGS-84 geometry (double) ----------------------------------------- */

static void ex_radii(double lat, double *rm_ft, double *rn_ft)
{
    double s = sin(lat);
    double w = 1.0 - EX_WGS84_E2 * s * s;
    *rn_ft = EX_WGS84_A_FT / sqrt(w);
    *rm_ft = EX_WGS84_A_FT * (1.0 - EX_WGS84_E2) / (w * sqrt(w));
}

static void ex_ecef(double lat, double lon, double h_ft, double r[3])
{
    double rm, rn;
    ex_radii(lat, &rm, &rn);
    r[0] = (rn + h_ft) * cos(lat) * cos(lon);
    r[1] = (rn + h_ft) * cos(lat) * sin(lon);
    r[2] = (rn * (1.0 - EX_WGS84_E2) + h_ft) * sin(lat);
}

/* East, north, up unit vectors at (lat, lon), in ECEF axes. */
static void ex_enu_axes(double lat, double lon, double e[3], double n[3], double u[3])
{
    double sl = sin(lat), cl = cos(lat), so = sin(lon), co = cos(lon);
    e[0] = -so;
    e[1] = co;
    e[2] = 0.0;
    n[0] = -sl * co;
    n[1] = -sl * so;
    n[2] = cl;
    u[0] = cl * co;
    u[1] = cl * so;
    u[2] = sl;
}

static double ex_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* ---- GPS constellation ------------------------------------------------- */

/* Satellite k at time t: circular orbit in inertial axes, rotated into
 * ECEF; the velocity is the ECEF-frame one, d/dt of the ECEF position. */
static void ex_sat(int k, double t_s, double pos_ft[3], double vel_fps[3])
{
    int plane = k / EX_SATS_PER_PLANE;
    int slot = k % EX_SATS_PER_PLANE;
    double raan = (double)plane * (2.0 * EX_PI / EX_N_PLANES);
    double n = 2.0 * EX_PI / EX_GPS_PERIOD_S;
    double u = (double)slot * (2.0 * EX_PI / EX_SATS_PER_PLANE)
               + (double)plane * (EX_PI / 12.0) + n * t_s;
    double ci = cos(EX_GPS_INCL_RAD), si = sin(EX_GPS_INCL_RAD);
    double cu = cos(u), su = sin(u);
    double x = cu, y = su * ci, z = su * si;           /* orbit -> inertial */
    double xd = -su * n, yd = cu * n * ci, zd = cu * n * si;
    double th = raan - EX_EARTH_RATE_RPS * t_s;         /* node in ECEF */
    double ct = cos(th), st = sin(th);
    double pi[3], vi[3];
    pi[0] = EX_GPS_RADIUS_FT * (ct * x - st * y);
    pi[1] = EX_GPS_RADIUS_FT * (st * x + ct * y);
    pi[2] = EX_GPS_RADIUS_FT * z;
    vi[0] = EX_GPS_RADIUS_FT * (ct * xd - st * yd);
    vi[1] = EX_GPS_RADIUS_FT * (st * xd + ct * yd);
    vi[2] = EX_GPS_RADIUS_FT * zd;
    /* d/dt of the node's rotation: -Omega x r */
    vel_fps[0] = vi[0] + EX_EARTH_RATE_RPS * pi[1];
    vel_fps[1] = vi[1] - EX_EARTH_RATE_RPS * pi[0];
    vel_fps[2] = vi[2];
    pos_ft[0] = pi[0];
    pos_ft[1] = pi[1];
    pos_ft[2] = pi[2];
}

/* ---- The aircraft: truth, clock, altimeter ----------------------------- */

typedef struct ex_truth {
    int64_t t_us;               /* the navigation computer's clock */
    double t_s;
    double lat, lon, h_ft;
    double v_enu_fps[3];
    double clk_ft, clk_fps;     /* receiver clock phase and frequency error */
    double baro_bias_ft;        /* altimeter error (constant here) */
} ex_truth;

static void ex_truth_init(ex_truth *w)
{
    double spd = 800.0, hdg = 45.0 * EX_DEG;
    w->t_us = 0;
    w->t_s = 0.0;
    w->lat = 42.5 * EX_DEG;
    w->lon = -71.0 * EX_DEG;
    w->h_ft = 25000.0;
    w->v_enu_fps[0] = spd * sin(hdg);
    w->v_enu_fps[1] = spd * cos(hdg);
    w->v_enu_fps[2] = 0.0;
    w->clk_ft = 800.0;
    w->clk_fps = 3.0;
    w->baro_bias_ft = 300.0;
}

static void ex_truth_step(ex_truth *w, double dt)
{
    double rm, rn;
    ex_radii(w->lat, &rm, &rn);
    w->lat += w->v_enu_fps[1] / (rm + w->h_ft) * dt;
    w->lon += w->v_enu_fps[0] / ((rn + w->h_ft) * cos(w->lat)) * dt;
    w->clk_ft += w->clk_fps * dt;
    w->t_us += EX_STEP_US;
    w->t_s = (double)w->t_us * 1.0e-6;
}

/* ---- The INS: truth plus an integrated error state ---------------------- */

/* Errors are INS-indicated minus true, the filter's convention (Section
 * 3.1); attitude errors about east, north, up; wander angle 0, so the
 * platform's x and y gyros are east and north. */
typedef struct ex_ins {
    double dlat, dlon, dh_ft;
    double dv_fps[3];
    double daz_fps2;            /* the baro loop's integrator (Eq. 3-6) */
    double eps_rad[3];
    double acc_bias_fps2[2];    /* horizontal accelerometer bias (E, N) */
    double drift_rps[3];        /* gyro drift (E, N, U) */
    double baro_corr_ft;        /* correction the INS applies to the altimeter */
} ex_ins;

/* The receiver's clock model: what it takes out of its raw measurements. */
typedef struct ex_receiver {
    double clk_corr_ft, clk_corr_fps;
} ex_receiver;

static void ex_ins_init(ex_ins *e, const ex_truth *w)
{
    double rm, rn;
    ex_radii(w->lat, &rm, &rn);
    e->dlat = 2000.0 / (rm + w->h_ft);
    e->dlon = -3000.0 / ((rn + w->h_ft) * cos(w->lat));
    /* The baro loop settled on the altimeter: dh on the baro error, no
     * vertical velocity error, the integrator balancing the 2g/R term. */
    e->dh_ft = w->baro_bias_ft;
    e->dv_fps[0] = 2.0;
    e->dv_fps[1] = -1.5;
    e->dv_fps[2] = 0.0;
    e->daz_fps2 = 2.0 * EX_G_FPS2 / EX_WGS84_A_FT * e->dh_ft;
    e->eps_rad[0] = 30.0 * EX_ARCSEC;
    e->eps_rad[1] = -20.0 * EX_ARCSEC;
    e->eps_rad[2] = 100.0 * EX_ARCSEC;
    e->acc_bias_fps2[0] = 30.0 * EX_UG;
    e->acc_bias_fps2[1] = -20.0 * EX_UG;
    e->drift_rps[0] = 0.003 * EX_DEG_PER_HR;
    e->drift_rps[1] = -0.002 * EX_DEG_PER_HR;
    e->drift_rps[2] = 0.004 * EX_DEG_PER_HR;
    e->baro_corr_ft = 0.0;
}

/* One step of the error dynamics (Table 2-2 with specific force (0, 0, g)):
 * tilt couples g into the velocity error, the velocity error rotates the
 * level frame (Schuler), earth rate and transport rate couple the tilts;
 * vertically the baro loop pulls dh to the altimeter's error. */
static void ex_ins_error_step(ex_ins *e, const ex_truth *w, double dt)
{
    double rm, rn;
    double r, tl, we, wn, wz;
    double dve, dvn, de, dn, dz;
    double dhb = e->dh_ft - (w->baro_bias_ft - e->baro_corr_ft); /* INS minus baro altitude */
    double dh_rate, dvz_rate, daz_rate;
    ex_radii(w->lat, &rm, &rn);
    r = rn + w->h_ft;
    tl = tan(w->lat);
    we = -w->v_enu_fps[1] / r;
    wn = EX_EARTH_RATE_RPS * cos(w->lat) + w->v_enu_fps[0] / r;
    wz = EX_EARTH_RATE_RPS * sin(w->lat) + w->v_enu_fps[0] * tl / r;
    dve = -EX_G_FPS2 * e->eps_rad[1] + e->acc_bias_fps2[0];
    dvn = EX_G_FPS2 * e->eps_rad[0] + e->acc_bias_fps2[1];
    de = -e->dv_fps[1] / r + wz * e->eps_rad[1] - wn * e->eps_rad[2] + e->drift_rps[0];
    dn = e->dv_fps[0] / r - wz * e->eps_rad[0] + we * e->eps_rad[2] + e->drift_rps[1];
    dz = e->dv_fps[0] * tl / r + wn * e->eps_rad[0] - we * e->eps_rad[1] + e->drift_rps[2];
    dh_rate = e->dv_fps[2] - EX_K1_PS * dhb;
    dvz_rate = 2.0 * EX_G_FPS2 / EX_WGS84_A_FT * e->dh_ft - EX_K2_PS2 * dhb - e->daz_fps2;
    daz_rate = EX_K3_PS3 * dhb;
    e->dlat += e->dv_fps[1] / (rm + w->h_ft) * dt;
    e->dlon += e->dv_fps[0] / ((rn + w->h_ft) * cos(w->lat)) * dt;
    e->dv_fps[0] += dve * dt;
    e->dv_fps[1] += dvn * dt;
    e->eps_rad[0] += de * dt;
    e->eps_rad[1] += dn * dt;
    e->eps_rad[2] += dz * dt;
    e->dh_ft += dh_rate * dt;
    e->dv_fps[2] += dvz_rate * dt;
    e->daz_fps2 += daz_rate * dt;
}

/* The INS output for the filter: what the navigation computer's INS task
 * hands over at the end of each step. */
static void ex_ins_sample(const ex_ins *e, const ex_truth *w, double dt, igi_ins_sample *s)
{
    int i;
    s->t_us = w->t_us;
    s->dt_s = (igi_real)dt;
    s->lat_rad = (igi_real)(w->lat + e->dlat);
    s->lon_rad = (igi_real)(w->lon + e->dlon);
    s->alt_ft = (igi_real)(w->h_ft + e->dh_ft);
    for (i = 0; i < 3; i++) {
        s->v_enu_fps[i] = (igi_real)(w->v_enu_fps[i] + e->dv_fps[i]);
    }
    /* Level flight: the specific force is g up (the horizontal terms of a
     * few 0.1 ft/s^2 change nothing the filter uses here). */
    s->dv_enu_fps[0] = (igi_real)0.0;
    s->dv_enu_fps[1] = (igi_real)0.0;
    s->dv_enu_fps[2] = (igi_real)(EX_G_FPS2 * dt);
    s->wander_rad = (igi_real)0.0;
}

/* ---- GPS measurements ---------------------------------------------------- */

/* Raw pseudo-range and range rate of satellite k as the receiver measures
 * them; returns 0 when the satellite is below the mask. */
static int ex_gps_raw(int k, const ex_truth *w, const ex_receiver *rx, igi_wide sat_ft[3],
                      igi_wide sat_fps[3], igi_wide *pr_ft, igi_wide *prr_fps)
{
    double r[3], e[3], n[3], u[3], los[3], v[3], rho;
    int i;
    ex_sat(k, w->t_s, sat_ft, sat_fps);
    ex_ecef(w->lat, w->lon, w->h_ft, r);
    ex_enu_axes(w->lat, w->lon, e, n, u);
    for (i = 0; i < 3; i++) {
        los[i] = sat_ft[i] - r[i];
    }
    rho = sqrt(ex_dot(los, los));
    if (ex_dot(los, u) / rho < sin(EX_ELEV_MASK_RAD)) {
        return 0;
    }
    for (i = 0; i < 3; i++) {
        v[i] = sat_fps[i]
               - (e[i] * w->v_enu_fps[0] + n[i] * w->v_enu_fps[1] + u[i] * w->v_enu_fps[2]);
    }
    *pr_ft = rho + (w->clk_ft - rx->clk_corr_ft) + EX_SIGMA_PR_FT * ex_normal();
    *prr_fps = ex_dot(los, v) / rho + (w->clk_fps - rx->clk_corr_fps)
               + EX_SIGMA_PRR_FPS * ex_normal();
    return 1;
}

/* ---- Filter calls ------------------------------------------------------ */

static igi_filter ex_filter;
static igi_filter_scratch ex_scratch;   /* one per filter or thread (docs) */

static int ex_fail(const char *call, igi_status st)
{
    printf("minimal_integration: %s failed: %s (%d)\n", call, igi_status_name(st), (int)st);
    return 2;
}

static igi_status ex_filter_start(const ex_truth *w, const ex_ins *e)
{
    igi_filter_config cfg;
    igi_config_fault fault;
    igi_nav_state nav0;
    igi_ins_sample s;
    /* default_config fills a struct of this program's layout: the build
     * signature first (igi/version.h); init checks it again. */
    igi_status st = igi_abi_check(IGI_ABI_SIGNATURE);
    if (st == IGI_OK) {
        st = igi_filter_default_config(&cfg);
    }
    if (st != IGI_OK) {
        return st;
    }
    cfg.design = IGI_DESIGN_A;   /* the one place the design is given */
    st = igi_filter_config_check(&cfg, &fault);
    if (st != IGI_OK) {
        printf("minimal_integration: configuration: %s = %g: %s (limit %g)\n", fault.field,
               (double)fault.value, fault.reason, (double)fault.limit);
        return st;
    }
    ex_ins_sample(e, w, 0.0, &s);
    nav0.t_us = s.t_us;
    nav0.lat_rad = s.lat_rad;
    nav0.lon_rad = s.lon_rad;
    nav0.alt_ft = s.alt_ft;
    nav0.v_enu_fps[0] = s.v_enu_fps[0];
    nav0.v_enu_fps[1] = s.v_enu_fps[1];
    nav0.v_enu_fps[2] = s.v_enu_fps[2];
    nav0.wander_rad = s.wander_rad;
    return igi_filter_init(&ex_filter, &cfg, &nav0, &ex_scratch);
}

/* This second's measurements, at the time of the time update just done. */
static igi_status ex_gps_update(const ex_truth *w, const ex_receiver *rx, int *n_used)
{
    igi_meas_result res;
    igi_wide sat[3], vel[3], pr, prr;
    int k;
    igi_status st;
    *n_used = 0;
    for (k = 0; k < EX_N_SATS; k++) {
        if (!ex_gps_raw(k, w, rx, sat, vel, &pr, &prr)) {
            continue;
        }
        /* Tagged with the time of the INS step just ended: the filter's. */
        st = igi_filter_pseudorange_raw(&ex_filter, w->t_us, sat, pr, &res);
        if (st == IGI_OK) {
            st = igi_filter_range_rate_raw(&ex_filter, w->t_us, sat, vel, prr, &res);
        }
        if (st == IGI_ERR_ENVELOPE) {
            continue;   /* this measurement cannot be true of this state: drop it */
        }
        if (st != IGI_OK) {
            return st;
        }
        (*n_used)++;
    }
    return IGI_OK;
}

/* Closed loop: take the filter's estimates out of the INS, the receiver
 * clock and the altimeter (docs/feedback.md); the filter has zeroed them. */
static igi_status ex_feedback(ex_ins *e, ex_receiver *rx, const ex_truth *w)
{
    igi_feedback fb;
    igi_status st = igi_filter_feedback(&ex_filter, IGI_FB_ALL, &fb);
    if (st != IGI_OK) {
        return st;
    }
    e->dlat -= (double)fb.dlat_rad;
    e->dlon -= (double)fb.dlon_rad;
    e->dh_ft -= (double)fb.dalt_ft;
    e->dv_fps[0] -= (double)fb.dve_fps;
    e->dv_fps[1] -= (double)fb.dvn_fps;
    e->dv_fps[2] -= (double)fb.dvz_fps;
    e->eps_rad[0] -= (double)fb.eps_e_rad;   /* small-angle rotation back */
    e->eps_rad[1] -= (double)fb.eps_n_rad;
    e->eps_rad[2] -= (double)fb.eps_z_rad;
    rx->clk_corr_ft += (double)fb.dtu_ft;
    rx->clk_corr_fps += (double)fb.dtru_fps;
    e->baro_corr_ft += (double)fb.e_po_ft + (w->h_ft + e->dh_ft) * (double)fb.e_hsf;
    return IGI_OK;
}

/* ---- Navigation errors ----------------------------------------------------- */

typedef struct ex_errors {
    double north_ft, east_ft, up_ft, hpos_ft;
    double vel_fps;             /* magnitude of the E, N, U velocity error */
    double sigma_n_ft, sigma_e_ft, sigma_h_ft, sigma_v_fps;
} ex_errors;

/* The navigation solution (INS minus estimate) against the truth. */
static void ex_nav_errors(const igi_filter_estimate *est, const ex_truth *w, ex_errors *x)
{
    double rm, rn, dv[3];
    int i;
    ex_radii(w->lat, &rm, &rn);
    x->north_ft = ((double)est->corrected.lat_rad - w->lat) * (rm + w->h_ft);
    x->east_ft = ((double)est->corrected.lon_rad - w->lon) * (rn + w->h_ft) * cos(w->lat);
    x->up_ft = (double)est->corrected.alt_ft - w->h_ft;
    x->hpos_ft = sqrt(x->north_ft * x->north_ft + x->east_ft * x->east_ft);
    for (i = 0; i < 3; i++) {
        dv[i] = (double)est->corrected.v_enu_fps[i] - w->v_enu_fps[i];
    }
    x->vel_fps = sqrt(ex_dot(dv, dv));
    x->sigma_n_ft = (double)est->sigma[IGI_ST_DLAT] * (rm + w->h_ft);
    x->sigma_e_ft = (double)est->sigma[IGI_ST_DLON] * (rn + w->h_ft) * cos(w->lat);
    x->sigma_h_ft = (double)est->sigma[IGI_ST_DH];
    x->sigma_v_fps = 0.0;
    for (i = 0; i < 3; i++) {
        double sv = (double)est->sigma[IGI_ST_DVE + i];
        x->sigma_v_fps += sv * sv;
    }
    x->sigma_v_fps = sqrt(x->sigma_v_fps);
}

static void ex_print(double t_s, const ex_errors *x, int n_sats)
{
    printf("t %4.0f s  sats %d  error N %7.1f E %7.1f U %7.1f ft (1-sigma %5.1f %5.1f %5.1f)"
           "  |dv| %6.3f ft/s (%5.3f)\n",
           t_s, n_sats, x->north_ft, x->east_ft, x->up_ft, x->sigma_n_ft, x->sigma_e_ft,
           x->sigma_h_ft, x->vel_fps, x->sigma_v_fps);
}

/* ---- The navigation computer's loop ----------------------------------------- */

int main(void)
{
    static ex_truth w;
    static ex_ins e;
    static ex_receiver rx;
    igi_filter_estimate est;
    ex_errors err;
    igi_ins_sample s;
    const double dt = 1.0 / (double)EX_INS_HZ;
    int sec, k, n_sats = 0, fail = 0;
    igi_status st;

    ex_truth_init(&w);
    ex_ins_init(&e, &w);
    st = ex_filter_start(&w, &e);
    if (st != IGI_OK) {
        return ex_fail("filter start (igi_abi_check, default_config, config_check, init)", st);
    }
    printf("minimal_integration: design A, %d Hz INS, 1 Hz GPS, %d s, igi_real %s\n",
           EX_INS_HZ, EX_FLIGHT_S, IGI_REAL_IS_FLOAT ? "float" : "double");
    for (sec = 1; sec <= EX_FLIGHT_S; sec++) {
        for (k = 0; k < EX_INS_HZ; k++) {
            /* INS task, 50 Hz: one step of the aircraft and of its INS. */
            ex_ins_error_step(&e, &w, dt);
            ex_truth_step(&w, dt);
            rx.clk_corr_ft += rx.clk_corr_fps * dt;
            ex_ins_sample(&e, &w, dt, &s);
            st = igi_filter_ins_sample(&ex_filter, &s);
            if (st != IGI_OK) {
                return ex_fail("igi_filter_ins_sample", st);
            }
        }
        /* Filter task, 1 Hz: time update, then this second's GPS. */
        st = igi_filter_time_update(&ex_filter);
        if (st != IGI_OK) {
            return ex_fail("igi_filter_time_update", st);
        }
        if (EX_AIDED) {
            st = ex_gps_update(&w, &rx, &n_sats);
        }
        if (st != IGI_OK) {
            return ex_fail("igi_filter_pseudorange_raw/range_rate_raw", st);
        }
        st = ex_feedback(&e, &rx, &w);
        if (st != IGI_OK) {
            return ex_fail("igi_filter_feedback", st);
        }
        st = igi_filter_get_estimate(&ex_filter, &est);
        if (st != IGI_OK) {
            return ex_fail("igi_filter_get_estimate", st);
        }
        ex_nav_errors(&est, &w, &err);
        if (sec % EX_PRINT_EVERY_S == 0) {
            ex_print(w.t_s, &err, n_sats);
        }
    }
    printf("final horizontal position error: %.1f ft (bound %.0f ft)\n", err.hpos_ft,
           EX_BOUND_HPOS_FT);
    printf("final altitude error: %.1f ft (bound %.0f ft)\n", fabs(err.up_ft), EX_BOUND_ALT_FT);
    printf("final velocity error: %.3f ft/s (bound %.1f ft/s)\n", err.vel_fps, EX_BOUND_VEL_FPS);
    if (!(err.hpos_ft <= EX_BOUND_HPOS_FT)) {
        fail = 1;
    }
    if (!(fabs(err.up_ft) <= EX_BOUND_ALT_FT)) {
        fail = 1;
    }
    if (!(err.vel_fps <= EX_BOUND_VEL_FPS)) {
        fail = 1;
    }
    printf("minimal_integration: %s\n", fail ? "FAIL (an error above its bound)" : "PASS");
    return fail;
}
