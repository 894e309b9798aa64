/*
 * consumer.c -- a program outside the igi tree that uses the library the way
 * an integrator does: it includes <igi/...>, links igi::firmware (or the
 * pkg-config flags), and checks that it was compiled like the library (the
 * usage requirements travelled) and that the library works: the version,
 * the build signature, a design's state count, a U-D round trip, and a
 * flight of one second through the whole filter API (check_filter_smoke).
 * Exit status 0 when all holds.
 */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "igi/filter.h"
#include "igi/gps.h"
#include "igi/ud.h"
#include "igi/version.h"

#ifndef IGI_CONSUMER_EXPECT_REAL_BYTES
#error "the consumer build names the precision it asked for (IGI_CONSUMER_EXPECT_REAL_BYTES)"
#endif

static int fails = 0;

static void check(int ok, const char *what)
{
    if (!ok) {
        (void)printf("igi consumer: FAILED: %s\n", what);
        ++fails;
    }
}

/* P = U D U^T of a 3x3 SPD matrix and back; the round trip is a few
 * rounding errors of the type (tolerance 64 eps relative to max |P|). */
static void check_ud_round_trip(void)
{
    static const igi_real p[9] = {
        IGI_R(4.0), IGI_R(1.0), IGI_R(0.5),
        IGI_R(1.0), IGI_R(3.0), IGI_R(0.25),
        IGI_R(0.5), IGI_R(0.25), IGI_R(2.0)
    };
    igi_real ud[IGI_UD_LEN(3)];
    igi_real back[9];
    size_t i;
    int close = 1;
    check(igi_ud_factor(3u, p, 3u, ud) == IGI_OK, "igi_ud_factor");
    check(igi_ud_to_cov(3u, ud, back, 3u) == IGI_OK, "igi_ud_to_cov");
    for (i = 0u; i < 9u; ++i) {
        if (IGI_FABS(back[i] - p[i]) > IGI_R(64.0) * IGI_REAL_EPS * IGI_R(4.0)) {
            close = 0;
        }
    }
    check(close, "U-D round trip within 64 eps");
}

/* ---- One second of flight through the filter API ---------------------- */

#define SM_STEP_US 10000                  /* 100-Hz INS, integer microseconds */
#define SM_STEPS 100
#define SM_SAT_RANGE_FT 6.6e7             /* the satellite straight up, GPS-like */
#define SM_SAT_RATE_FPS 1000.0            /* receding along the line of sight */
#define SM_DPR_FT 10.0                    /* raw minus predicted, as measured */
#define SM_DPRR_FPS 0.5

static igi_filter sm_filter;
static igi_filter_scratch sm_scratch;
static igi_filter_estimate sm_est, sm_est2;

/* |a - b| <= tol; tol 0 is an exact comparison. */
static int near(double a, double b, double tol)
{
    double d = a - b;
    return (d <= tol) && (-d <= tol);
}

/* The geodetic up at the INS position, from the library's WGS-84 (no libm
 * here): d r / d h is the ellipsoid normal, exactly, for a 1000-ft step
 * (error of the difference ~1e-11 of the unit vector). */
static igi_status sm_up(const igi_nav_state *ins, igi_wide r[3], igi_wide up[3])
{
    igi_wide r2[3];
    int i;
    igi_status st = igi_gps_ecef_from_geodetic(ins->lat_rad, ins->lon_rad, ins->alt_ft, r);
    if (st == IGI_OK) {
        st = igi_gps_ecef_from_geodetic(ins->lat_rad, ins->lon_rad,
                                        ins->alt_ft + IGI_R(1000.0), r2);
    }
    for (i = 0; i < 3; ++i) {
        up[i] = (r2[i] - r[i]) / 1000.0;
    }
    return st;
}

static void sm_sample(igi_ins_sample *s, int k, igi_real dt_s)
{
    /* Level flight NE at 800 ft/s from 42.5 N 71 W; the position advances
     * with a spherical earth (R 20.9e6 ft, cos 42.5 deg = 0.7373): the
     * filter only needs a plausible INS, not an exact one. */
    const double v_ne_fps = 565.685424949238;
    double t_s = (double)k * (double)SM_STEP_US * 1.0e-6;
    s->t_us = (int64_t)k * SM_STEP_US;
    s->dt_s = dt_s;
    s->lat_rad = (igi_real)(0.741764932 + v_ne_fps * t_s / 20.9e6);
    s->lon_rad = (igi_real)(-1.239183769 + v_ne_fps * t_s / (20.9e6 * 0.7373));
    s->alt_ft = IGI_R(25000.0);
    s->v_enu_fps[0] = (igi_real)v_ne_fps;
    s->v_enu_fps[1] = (igi_real)v_ne_fps;
    s->v_enu_fps[2] = IGI_R(0.0);
    s->dv_enu_fps[0] = IGI_R(0.0);
    s->dv_enu_fps[1] = IGI_R(0.0);
    s->dv_enu_fps[2] = (igi_real)(32.174 * (double)dt_s);
    s->wander_rad = IGI_R(0.0);
}

static void check_filter_smoke(void)
{
    igi_filter_config cfg;
    igi_config_fault fault;
    igi_nav_state nav0;
    igi_ins_sample s;
    igi_meas_result res;
    igi_feedback fb;
    igi_wide r[3], up[3], sat[3], sat_v[3], rho = 0.0, rhodot = 0.0;
    const igi_real dt_s = IGI_R(0.01);
    /* x and fb in report units, equal up to the rounding of one scaling */
    const double rel = 4.0 * (double)IGI_REAL_EPS;
    uint32_t n_acc;
    size_t i;
    int k, ok;

    /* Configuration: defaults, then the check that names a bad field. */
    check(igi_filter_default_config(&cfg) == IGI_OK, "igi_filter_default_config");
    check(cfg.design == IGI_DESIGN_A, "default design A");
    check(igi_filter_config_check(&cfg, &fault) == IGI_OK && fault.field == NULL,
          "igi_filter_config_check: defaults OK, no field named");
    cfg.sigma_pr_ft = IGI_R(0.0);
    check(igi_filter_config_check(&cfg, &fault) == IGI_ERR_NOT_POSITIVE
              && fault.field != NULL && strcmp(fault.field, "sigma_pr_ft") == 0,
          "igi_filter_config_check: sigma_pr_ft = 0 is IGI_ERR_NOT_POSITIVE, field named");
    cfg.sigma_pr_ft = IGI_R(20.0);

    /* Init: a wrong build signature writes nothing; then the real init. */
    sm_sample(&s, 0, dt_s);
    nav0.t_us = s.t_us;
    nav0.lat_rad = s.lat_rad;
    nav0.lon_rad = s.lon_rad;
    nav0.alt_ft = s.alt_ft;
    for (i = 0u; i < 3u; ++i) {
        nav0.v_enu_fps[i] = s.v_enu_fps[i];
    }
    nav0.wander_rad = s.wander_rad;
    check(igi_filter_init_abi(&sm_filter, &cfg, &nav0, &sm_scratch, IGI_ABI_SIGNATURE ^ 1u)
              == IGI_ERR_ABI, "igi_filter_init_abi: another signature is IGI_ERR_ABI");
    check(igi_filter_get_estimate(&sm_filter, &sm_est) == IGI_ERR_ORDER,
          "after the refused init the filter is still not initialized (IGI_ERR_ORDER)");
    if (igi_filter_init(&sm_filter, &cfg, &nav0, &sm_scratch) != IGI_OK) {
        check(0, "igi_filter_init");
        return;
    }

    /* 1 s of INS steps at 100 Hz, integer-time tags; a step whose dt_s
     * disagrees with its tags by 1 ms is refused and changes nothing. */
    for (k = 1; k <= SM_STEPS; ++k) {
        if (k == 50) {
            sm_sample(&s, k, IGI_R(0.011));
            check(igi_filter_ins_sample(&sm_filter, &s) == IGI_ERR_TIME,
                  "igi_filter_ins_sample: dt_s 1 ms off its tags is IGI_ERR_TIME");
        }
        sm_sample(&s, k, dt_s);
        if (igi_filter_ins_sample(&sm_filter, &s) != IGI_OK) {
            check(0, "igi_filter_ins_sample");
            return;
        }
    }
    check(igi_filter_time_update(&sm_filter) == IGI_OK, "igi_filter_time_update");
    check(igi_filter_get_estimate(&sm_filter, &sm_est) == IGI_OK
              && sm_est.t_us == (int64_t)SM_STEPS * SM_STEP_US && sm_est.n_cycles == 1u,
          "igi_filter_get_estimate after the time update: t_us 1 s, 1 cycle");

    /* A satellite straight up (geodetic normal) at 6.6e7 ft, receding at
     * 1000 ft/s: the library's predictions are those numbers (the aircraft
     * moves level, perpendicular to the line of sight).  Tolerances: 0.01
     * ft on the range (the normal's difference error times 6.6e7 ft is
     * ~1e-3 ft), 1e-6 ft/s on the rate. */
    check(sm_up(&sm_est.ins, r, up) == IGI_OK, "igi_gps_ecef_from_geodetic");
    for (i = 0u; i < 3u; ++i) {
        sat[i] = r[i] + SM_SAT_RANGE_FT * up[i];
        sat_v[i] = SM_SAT_RATE_FPS * up[i];
    }
    check(igi_gps_predict_range(&sm_est.ins, sat, &rho) == IGI_OK
              && near(rho, SM_SAT_RANGE_FT, 0.01), "igi_gps_predict_range: 6.6e7 ft +- 0.01");
    check(igi_gps_predict_range_rate(&sm_est.ins, sat, sat_v, &rhodot) == IGI_OK
              && near(rhodot, SM_SAT_RATE_FPS, 1.0e-6),
          "igi_gps_predict_range_rate: 1000 ft/s +- 1e-6");

    /* Raw measurements: a tag other than the filter's time is refused;
     * tagged right, z = raw - prediction (formed in double) is the
     * filter's z: residual + its prediction h x (0 for the first, x being 0
     * after the first time update).  Tolerance: z and h x rounded to
     * igi_real, 1e-5. */
    check(igi_filter_pseudorange_raw(&sm_filter, sm_est.t_us - 1, sat, rho + SM_DPR_FT, &res)
              == IGI_ERR_TIME, "igi_filter_pseudorange_raw: a tag 1 us early is IGI_ERR_TIME");
    check(igi_filter_pseudorange_raw(&sm_filter, sm_est.t_us, sat, rho + SM_DPR_FT, &res)
              == IGI_OK && res.accepted == 1 && near((double)res.residual + (double)res.predicted, SM_DPR_FT, 1.0e-5)
              && (double)res.innov_var >= 400.0,
          "igi_filter_pseudorange_raw: accepted, z 10 ft, s >= sigma_pr^2");
    check(igi_filter_range_rate_raw(&sm_filter, sm_est.t_us, sat, sat_v, rhodot + SM_DPRR_FPS,
                                    &res) == IGI_OK && res.accepted == 1
              && near((double)res.residual + (double)res.predicted, SM_DPRR_FPS, 1.0e-5),
          "igi_filter_range_rate_raw: accepted, z 0.5 ft/s");
    n_acc = 0u;
    check(igi_filter_get_estimate(&sm_filter, &sm_est) == IGI_OK
              && (n_acc = sm_est.n_accepted) == 2u,
          "two measurements accepted");
    /* The range measured 10 ft longer than predicted, straight up: the
     * INS too high (it reads a shorter range) or the clock phase ahead;
     * the update puts almost all of the 10 ft (sigma0 1500 and 1000 ft
     * against sigma_pr 20 ft) into their sum. */
    check((double)sm_est.x[IGI_ST_TU] + (double)sm_est.x[IGI_ST_DH] > 9.0
              && (double)sm_est.x[IGI_ST_TU] + (double)sm_est.x[IGI_ST_DH] <= SM_DPR_FT,
          "clock phase plus altitude error estimate in (9, 10] ft");

    /* Closed loop: the estimates of every group handed out, those states
     * zeroed, the filter's INS moved by them, the 1-sigma unchanged. */
    check(igi_filter_feedback(&sm_filter, IGI_FB_ALL, &fb) == IGI_OK && fb.groups == IGI_FB_ALL,
          "igi_filter_feedback(IGI_FB_ALL)");
    check(igi_filter_get_estimate(&sm_filter, &sm_est2) == IGI_OK, "igi_filter_get_estimate");
    ok = near((double)fb.dlat_rad, (double)sm_est.x[IGI_ST_DLAT],
              rel * (double)IGI_FABS(sm_est.x[IGI_ST_DLAT]))
         && near((double)fb.dalt_ft, (double)sm_est.x[IGI_ST_DH],
                 rel * (double)IGI_FABS(sm_est.x[IGI_ST_DH]))
         && near((double)fb.dve_fps, (double)sm_est.x[IGI_ST_DVE],
                 rel * (double)IGI_FABS(sm_est.x[IGI_ST_DVE]))
         && near((double)fb.dtu_ft, (double)sm_est.x[IGI_ST_TU],
                 rel * (double)IGI_FABS(sm_est.x[IGI_ST_TU]))
         && near((double)fb.e_po_ft, (double)sm_est.x[IGI_ST_A_EPO],
                 rel * (double)IGI_FABS(sm_est.x[IGI_ST_A_EPO]));
    check(ok, "feedback hands out the estimates (4 eps relative)");
    ok = 1;
    for (i = 0u; i < (size_t)IGI_ST_DXF; ++i) {   /* position .. clock */
        if (!near((double)sm_est2.x[i], 0.0, 0.0)) {
            ok = 0;
        }
    }
    check(ok && near((double)sm_est2.x[IGI_ST_A_EPO], 0.0, 0.0)
              && near((double)sm_est2.x[IGI_ST_A_EHSF], 0.0, 0.0),
          "feedback zeroes the fed-back states");
    check(near((double)sm_est2.ins.alt_ft, (double)sm_est.ins.alt_ft - (double)fb.dalt_ft,
               2.0 * (double)IGI_REAL_EPS * 25000.0),
          "feedback moves the filter's INS altitude by dalt_ft (2 eps of 25,000 ft)");
    ok = 1;
    for (i = 0u; i < sm_est.n_states; ++i) {
        if (!near((double)sm_est2.sigma[i], (double)sm_est.sigma[i], 0.0)) {
            ok = 0;
        }
    }
    check(ok, "feedback leaves every 1-sigma as it was");
    check(sm_est2.n_accepted == n_acc && sm_est2.t_us == sm_est.t_us,
          "feedback keeps the counters and the time");
}

int main(void)
{
    igi_version_info v;
    size_t n = 0u;

    memset(&v, 0, sizeof v);
    v.string = "(unknown)";
    check(igi_version_get(&v) == IGI_OK, "igi_version_get");
    check(v.major == (uint32_t)IGI_VERSION_MAJOR && v.minor == (uint32_t)IGI_VERSION_MINOR
          && v.patch == (uint32_t)IGI_VERSION_PATCH, "library version = header version");
    if (igi_abi_check(IGI_ABI_SIGNATURE) != IGI_OK) {
        /* Built otherwise than the library: no other call is safe. */
        (void)printf("igi consumer: FAILED: igi_abi_check: igi %s was built with igi_real "
                     "%u bytes, IGI_MAX_STATES %u, IGI_MAX_NOISE %u; this program with "
                     "%u, %u, %u\n", v.string, (unsigned)v.real_bytes,
                     (unsigned)v.max_states, (unsigned)v.max_noise,
                     (unsigned)sizeof(igi_real), (unsigned)IGI_MAX_STATES,
                     (unsigned)IGI_MAX_NOISE);
        return 1;
    }
    check(sizeof(igi_real) == (size_t)IGI_CONSUMER_EXPECT_REAL_BYTES,
          "igi_real of the precision the build asked for");
    check(v.real_bytes == (uint32_t)sizeof(igi_real), "library's igi_real = the consumer's");
    check(igi_filter_design_states(IGI_DESIGN_A, &n) == IGI_OK && n == 17u,
          "design A has 17 states");
    check_ud_round_trip();
    check_filter_smoke();
    (void)printf("igi consumer: igi %s, igi_real %u bytes, IGI_MAX_STATES %u, "
                 "IGI_MAX_NOISE %u, signature 0x%08lx: %s\n",
                 v.string, (unsigned)v.real_bytes, (unsigned)v.max_states,
                 (unsigned)v.max_noise, (unsigned long)v.abi_signature,
                 (fails == 0) ? "OK" : "FAILED");
    return (fails == 0) ? 0 : 1;
}
