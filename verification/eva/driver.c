/*
 * driver.c -- the Frama-C Eva driver of the firmware (docs/verification.md,
 * "Proof of absence of run-time errors (Frama-C Eva)").
 *
 * Not a program that runs: Eva analyses it from eva_main with every input
 * an interval of Frama-C's nondeterministic built-ins (__fc_builtin.h), so
 * a run-time error the analysis does not report cannot happen for ANY
 * value in the intervals.  The intervals are the documented input envelope
 * of igi/filter.h and igi/gps.h:
 *
 *   - configuration: igi_filter_default_config, then design (one flight per
 *     design A, B, C, D), the linearization (either: EVA_LIN below), the
 *     gate off or on (0 .. 10 sigma), and igi_filter_config_check;
 *   - the initial navigation state: latitude within IGI_FILTER_MAX_ABS_LAT_RAD,
 *     longitude and wander within IGI_FILTER_MAX_ABS_ANGLE_RAD, altitude
 *     IGI_FILTER_MIN_ALT_FT .. IGI_FILTER_MAX_ALT_FT, each velocity
 *     component within IGI_FILTER_MAX_ABS_VEL_FPS (igi_filter_nav_check);
 *   - EVA_STEPS INS steps per cycle: each a step of 10 ms .. the default
 *     max_dt_s (1 s) in whole microseconds, dt_s from the same count, the
 *     navigation fields anywhere in the ranges above, each mean
 *     specific-force component within IGI_FILTER_MAX_ABS_FSP_FPS2 (less a
 *     margin for dv / dt's rounding) (igi_filter_ins_check);
 *   - a time update per cycle, EVA_CYCLES cycles;
 *   - per cycle: a pseudo-range and a range rate with their residual
 *     within IGI_FILTER_MAX_ABS_PR_RESID_FT / _PRR_RESID_FPS, the satellite
 *     anywhere in the cube of half-side EVA_SAT_FT (the GPS orbit's radius,
 *     8.7e7 ft, and more) moving at up to EVA_SAT_VEL_FPS per axis; their raw
 *     forms with the raw inputs within IGI_GPS_MAX_ABS_PR_FT / _PRR_FPS; a
 *     baro altitude difference within IGI_FILTER_MAX_ABS_BARO_RESID_FT;
 *   - the predictions, feedback of any subset of IGI_FB_ALL, and the
 *     readouts (estimate, covariance with any leading dimension n .. 19,
 *     transition, process noise, raw).
 *
 * Every status is looked at only to follow the documented order of calls
 * (a measurement after a successful time update, ...); the analysis covers
 * every path the intervals reach, error returns included.
 *
 * EVA_DESIGN (1..4) restricts the run to one design; 0 (the default) flies
 * them all, one after the other.
 */
#include <stdint.h>
#include <stddef.h>

#include "__fc_builtin.h"
#include "igi/filter.h"
#include "igi/gps.h"
#include "igi/status.h"
#include "igi/ud.h"
#include "igi/version.h"

#ifndef EVA_DESIGN
#define EVA_DESIGN 0
#endif
#ifndef EVA_CYCLES
#define EVA_CYCLES 1
#endif
#ifndef EVA_LIN
#define EVA_LIN 1
#endif
#ifndef EVA_STEPS
#define EVA_STEPS 2
#endif

#define EVA_SAT_FT 1.0e8           /* satellite position, each axis        */
#define EVA_SAT_VEL_FPS 5.0e4      /* satellite ECEF velocity, each axis   */
#define EVA_FSP_FPS2 1600.0        /* mean specific force, each axis       */
#define EVA_DT_MIN_US 10000        /* INS step: 10 ms ..                   */
#define EVA_DT_MAX_US 1000000      /* .. 1 s, the default max_dt_s         */

void eva_main(void);

/* ---- Nondeterministic inputs --------------------------------------------- */

static igi_real any_real(double lo, double hi)
{
#if IGI_REAL_IS_FLOAT
    return Frama_C_float_interval((float)lo, (float)hi);
#else
    return Frama_C_double_interval(lo, hi);
#endif
}

static igi_wide any_wide(double lo, double hi)
{
    return Frama_C_double_interval(lo, hi);
}

/* A navigation state anywhere in "Ranges accepted for navigation inputs". */
static void any_nav(igi_real *lat, igi_real *lon, igi_real *alt, igi_real v[3], igi_real *wander)
{
    *lat = any_real(-(double)IGI_FILTER_MAX_ABS_LAT_RAD, (double)IGI_FILTER_MAX_ABS_LAT_RAD);
    *lon = any_real(-(double)IGI_FILTER_MAX_ABS_ANGLE_RAD, (double)IGI_FILTER_MAX_ABS_ANGLE_RAD);
    *alt = any_real((double)IGI_FILTER_MIN_ALT_FT, (double)IGI_FILTER_MAX_ALT_FT);
    v[0] = any_real(-(double)IGI_FILTER_MAX_ABS_VEL_FPS, (double)IGI_FILTER_MAX_ABS_VEL_FPS);
    v[1] = any_real(-(double)IGI_FILTER_MAX_ABS_VEL_FPS, (double)IGI_FILTER_MAX_ABS_VEL_FPS);
    v[2] = any_real(-(double)IGI_FILTER_MAX_ABS_VEL_FPS, (double)IGI_FILTER_MAX_ABS_VEL_FPS);
    *wander = any_real(-(double)IGI_FILTER_MAX_ABS_ANGLE_RAD,
                       (double)IGI_FILTER_MAX_ABS_ANGLE_RAD);
}

static void any_sat(igi_real s[3], igi_real v[3])
{
    int k;
    /*@ loop unroll 3; */
    for (k = 0; k < 3; k++) {
        s[k] = any_real(-EVA_SAT_FT, EVA_SAT_FT);
        v[k] = any_real(-EVA_SAT_VEL_FPS, EVA_SAT_VEL_FPS);
    }
}

static void any_sat_wide(igi_wide s[3], igi_wide v[3])
{
    int k;
    /*@ loop unroll 3; */
    for (k = 0; k < 3; k++) {
        s[k] = any_wide(-EVA_SAT_FT, EVA_SAT_FT);
        v[k] = any_wide(-EVA_SAT_VEL_FPS, EVA_SAT_VEL_FPS);
    }
}

/* ---- The calls ----------------------------------------------------------- */

static igi_filter eva_filter;
static igi_filter_scratch eva_scratch;
static igi_filter_estimate eva_est;
static igi_filter_raw eva_raw;
static igi_real eva_p[IGI_FILTER_MAX_STATES * IGI_FILTER_MAX_STATES];
static igi_real eva_q[IGI_FILTER_MAX_STATES];
static igi_real eva_h[IGI_FILTER_MAX_STATES];

/* One INS step after the filter's time t_us; returns the step's status. */
static igi_status eva_ins_step(igi_filter *f, const igi_filter_config *cfg, int64_t *t_us)
{
    igi_ins_sample s;
    igi_config_fault fault;
    int dt_us = Frama_C_interval(EVA_DT_MIN_US, EVA_DT_MAX_US);
    igi_status st;
    int k;

    s.t_us = *t_us + (int64_t)dt_us;
    s.dt_s = (igi_real)((double)dt_us * 1.0e-6);
    any_nav(&s.lat_rad, &s.lon_rad, &s.alt_ft, s.v_enu_fps, &s.wander_rad);
    /*@ loop unroll 3; */
    for (k = 0; k < 3; k++) {
        s.dv_enu_fps[k] = any_real(-EVA_FSP_FPS2, EVA_FSP_FPS2) * s.dt_s;
    }
    (void)igi_filter_ins_check(cfg, &s, &fault);
    st = igi_filter_ins_sample(f, &s);
    if (st == IGI_OK) {
        *t_us = s.t_us;
    }
    return st;
}

/* The measurements of one cycle at the filter's time t_us. */
static void eva_measurements(igi_filter *f, int64_t t_us)
{
    igi_real sat[3], vel[3];
    igi_wide wsat[3], wvel[3];
    igi_meas_result out;
    igi_real z_hat;

    any_sat(sat, vel);
    (void)igi_filter_predict_pr(f, sat, eva_h, &z_hat);
    (void)igi_filter_pseudorange(f, t_us, sat,
                                 any_real(-(double)IGI_FILTER_MAX_ABS_PR_RESID_FT,
                                          (double)IGI_FILTER_MAX_ABS_PR_RESID_FT),
                                 &out);
    any_sat(sat, vel);
    (void)igi_filter_predict_prr(f, sat, vel, eva_h, &z_hat);
    (void)igi_filter_range_rate(f, t_us, sat, vel,
                                any_real(-(double)IGI_FILTER_MAX_ABS_PRR_RESID_FPS,
                                         (double)IGI_FILTER_MAX_ABS_PRR_RESID_FPS),
                                &out);
    (void)igi_filter_predict_baro(f, eva_h, &z_hat);
    (void)igi_filter_baro_altitude(f, t_us,
                                   any_real(-(double)IGI_FILTER_MAX_ABS_BARO_RESID_FT,
                                            (double)IGI_FILTER_MAX_ABS_BARO_RESID_FT),
                                   &out);
    any_sat_wide(wsat, wvel);
    (void)igi_filter_pseudorange_raw(f, t_us, wsat,
                                     any_wide(-IGI_GPS_MAX_ABS_PR_FT, IGI_GPS_MAX_ABS_PR_FT),
                                     &out);
    any_sat_wide(wsat, wvel);
    (void)igi_filter_range_rate_raw(f, t_us, wsat, wvel,
                                    any_wide(-IGI_GPS_MAX_ABS_PRR_FPS, IGI_GPS_MAX_ABS_PRR_FPS),
                                    &out);
}

/* Every readout. */
static void eva_readouts(const igi_filter *f)
{
    size_t ld = (size_t)Frama_C_interval((int)f->n, IGI_FILTER_MAX_STATES);

    (void)igi_filter_get_estimate(f, &eva_est);
    (void)igi_filter_get_covariance(f, eva_p, ld);
    (void)igi_filter_get_transition(f, eva_p, ld);
    (void)igi_filter_get_process_noise(f, eva_q);
    (void)igi_filter_get_raw(f, &eva_raw);
}

/* One flight: configure, init, EVA_CYCLES cycles, feedback, readouts. */
static void eva_flight(igi_design design, igi_linearization lin)
{
    igi_filter_config cfg;
    igi_config_fault fault;
    igi_nav_state nav0;
    igi_feedback fb;
    int64_t t_us;
    int cycle, step;
    igi_status st;

    if (igi_filter_default_config(&cfg) != IGI_OK) {
        return;
    }
    cfg.design = design;
    cfg.linearization = lin;
    cfg.gate_sigma = any_real(0.0, 10.0);
    if (igi_filter_config_check(&cfg, &fault) != IGI_OK) {
        return;
    }
    nav0.t_us = (int64_t)Frama_C_interval(0, 1000000000);
    any_nav(&nav0.lat_rad, &nav0.lon_rad, &nav0.alt_ft, nav0.v_enu_fps, &nav0.wander_rad);
    (void)igi_filter_nav_check(&nav0, &fault);
    if (igi_filter_init(&eva_filter, &cfg, &nav0, &eva_scratch) != IGI_OK) {
        return;
    }
    t_us = nav0.t_us;
    eva_readouts(&eva_filter);
    /*@ loop unroll EVA_CYCLES; */
    for (cycle = 0; cycle < EVA_CYCLES; cycle++) {
        /*@ loop unroll EVA_STEPS; */
        for (step = 0; step < EVA_STEPS; step++) {
            (void)eva_ins_step(&eva_filter, &cfg, &t_us);
        }
        (void)igi_filter_get_transition(&eva_filter, eva_p, IGI_FILTER_MAX_STATES);
        st = igi_filter_time_update(&eva_filter);
        if (st != IGI_OK) {
            return;
        }
        eva_measurements(&eva_filter, t_us);
        (void)igi_filter_feedback(&eva_filter, (uint32_t)Frama_C_interval(0, (int)IGI_FB_ALL),
                                  &fb);
    }
    eva_readouts(&eva_filter);
}

/* Both linearizations: one flight after the other (EVA_LIN 0), or one
 * flight whose configuration holds either (EVA_LIN 1: half the work, the
 * two merged where the analysis runs out of states). */
static void eva_design(igi_design design)
{
#if EVA_LIN == 0
    eva_flight(design, IGI_LIN_LEGACY);
    eva_flight(design, IGI_LIN_BEST_ESTIMATE);
#else
    eva_flight(design, (igi_linearization)Frama_C_nondet((int)IGI_LIN_LEGACY,
                                                         (int)IGI_LIN_BEST_ESTIMATE));
#endif
}

void eva_main(void)
{
#if EVA_DESIGN == 0
    eva_design(IGI_DESIGN_A);
    eva_design(IGI_DESIGN_B);
    eva_design(IGI_DESIGN_C);
    eva_design(IGI_DESIGN_D);
#else
    eva_design((igi_design)EVA_DESIGN);
#endif
}
