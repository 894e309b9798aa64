/*
 * igi/filter.h -- the integrated GPS / baro-inertial navigation Kalman filter
 * of AFAL-TR-77-208 Section III (designs A, B, C), and igi's design D
 * (docs/filter.md, docs/design_d.md), in U-D factored form.
 *
 * Use (one 5-s filter cycle; the order the input stream gives):
 *   igi_filter_default_config(&cfg);  cfg.design = ...;  (override fields)
 *   igi_filter_config_check(&cfg, &fault);        (optional: names a bad field)
 *   igi_filter_init(&f, &cfg, &nav0, &scratch);   (scratch: see below)
 *   loop:  igi_filter_ins_sample(&f, &s)   for each INS step (10 Hz on the host)
 *          igi_filter_time_update(&f)      once per cycle (Thornton, CIRIS Q)
 *          igi_filter_pseudorange(&f, t_us, ...) / igi_filter_range_rate(&f, t_us, ...)
 *          [igi_filter_baro_altitude(&f, t_us, ...)]
 *                                          one scalar at a time (Bierman),
 *                                          tagged with the filter's time
 *          igi_filter_get_estimate(&f, &est)
 *
 * Time is integer microseconds (int64_t t_us) on every build, so the float
 * build keeps exact time over any flight (int64 holds 292000 years).
 *
 * Conventions.  Every error state is INS-indicated minus true (Section 3.1):
 * the best estimate of a navigation quantity is the INS value minus the
 * estimate.  The API takes and returns the report's units (rad, ft, ft/s,
 * ft/s^2, rad/s, dimensionless); internally each state is held in a scaled
 * unit (x_internal = scale * x_report, IGI_SCALE_* below, table in
 * docs/state_scaling.md) so that every initial sigma lies in 1e-2..1e4.
 * Local level frame: east, north, up; the platform is wander azimuth with
 * wander angle alpha (platform x from east, counter-clockwise).
 *
 * The filter is caller-owned storage, no allocation, no I/O.  Treat the
 * structs as opaque: read them through the functions below.  igi_filter
 * holds the persistent state only; the working storage of a call lives in a
 * separate caller-owned igi_filter_scratch, given to igi_filter_init and
 * kept by pointer in the filter (as a CMSIS instance keeps pState).  Its
 * contents mean nothing between calls, so one scratch can serve several
 * filters that are never inside a call at the same time (e.g. designs A, B
 * and C run side by side in one thread); filters that run in different
 * threads or interrupt levels need one scratch each (docs/filter.md).
 * On any error the filter (state, U-D factors, accumulators, counters) and
 * every output are left exactly as they were.  Recovery (docs/filter.md):
 * an input error is the input's (a time tag refused, IGI_ERR_TIME, too), fly on; a measurement refused
 * (IGI_ERR_ENVELOPE) is dropped, fly on; a time update refused
 * (IGI_ERR_ENVELOPE, IGI_ERR_NUMERIC) or an INS step whose Phi overflows
 * means the filter has diverged: re-initialize from the current INS state.  "Not initialized"
 * (IGI_ERR_ORDER) covers any struct init did not set up: wrong magic, a
 * state count outside 15..20, or no scratch.
 */
#ifndef IGI_FILTER_H
#define IGI_FILTER_H

#include <stdint.h>

#include "igi/config.h"
#include "igi/status.h"
#include "igi/ud.h"
#include "igi/version.h"

/* ---- Designs, states --------------------------------------------------- */

/* The three vertical-channel designs of Sections 3.2-3.4, and igi's D
 * (not the report's; docs/design_d.md). */
typedef enum igi_design {
    IGI_DESIGN_A = 1, /* 17 states: e_po and e_hsf, first-order Markov (Eqs. 3-8..3-13) */
    IGI_DESIGN_B = 2, /* 16 states: e_bh random walk (Eqs. 3-14..3-16)              */
    IGI_DESIGN_C = 3, /* 16 states: e_seff random walk (Eqs. 3-17..3-27)            */
    IGI_DESIGN_D = 4  /* 20 states: A's e_po, e_hsf, the static-pressure coefficient
                         c_sp (random constant; Eq. 2-6), and the horizontal
                         accelerometer errors ab_x, ab_y (random walks; Eq. 2-5),
                         with the baro measurement igi_filter_baro_altitude
                         (docs/filter.md) */
} igi_design;

#define IGI_FILTER_MAX_STATES 20
#define IGI_FILTER_COMMON_STATES 15
/* Rows of the cycle's transition matrix kept in full (igi_filter.phi_core):
 * the states whose row of F couples other states, Table 2-2a rows 1-9
 * (longitude .. azimuth error) and delta a_z (Eq. 3-6).  The other rows
 * of Phi are diagonal but for Phi(tu, tru) (Fig. 3-1). */
#define IGI_FILTER_PHI_CORE_ROWS 10
/* Values of the measurements' cached geometry (igi_filter.meas_geo), and
 * of the raw entries' wide one (igi_filter.meas_wgeo). */
#define IGI_FILTER_MEAS_GEO_LEN 9
#define IGI_FILTER_MEAS_WGEO_LEN 12

/* State indices, 0-based, in Table 3-1 order.  Report units in brackets. */
enum igi_filter_state {
    IGI_ST_DLON  = 0,  /* longitude error           [rad]      */
    IGI_ST_DLAT  = 1,  /* latitude error            [rad]      */
    IGI_ST_DH    = 2,  /* altitude error            [ft]       */
    IGI_ST_DVE   = 3,  /* east velocity error       [ft/s]     */
    IGI_ST_DVN   = 4,  /* north velocity error      [ft/s]     */
    IGI_ST_DVZ   = 5,  /* vertical velocity error   [ft/s]     */
    IGI_ST_EPS_E = 6,  /* east attitude error       [rad]      */
    IGI_ST_EPS_N = 7,  /* north attitude error      [rad]      */
    IGI_ST_EPS_Z = 8,  /* azimuth error             [rad]      */
    IGI_ST_TU    = 9,  /* clock phase error         [ft]       */
    IGI_ST_TRU   = 10, /* clock frequency error     [ft/s]     */
    IGI_ST_DXF   = 11, /* x gyro drift              [rad/s]    */
    IGI_ST_DYF   = 12, /* y gyro drift              [rad/s]    */
    IGI_ST_DZF   = 13, /* z gyro drift              [rad/s]    */
    IGI_ST_DAZ   = 14, /* vertical accel. error variable delta a_z [ft/s^2] */
    IGI_ST_ALT0  = 15, /* first design state (per design, below)     */
    IGI_ST_ALT1  = 16, /* second design state (designs A, D)         */
    IGI_ST_ALT2  = 17, /* third design state (design D only)         */
    IGI_ST_ALT3  = 18, /* fourth design state (design D only)        */
    IGI_ST_ALT4  = 19  /* fifth design state (design D only)         */
};
/* Design-specific states (the altimeter block; D's accelerometer states
 * follow its altimeter states e_po, e_hsf, c_sp). */
#define IGI_ST_A_EPO   IGI_ST_ALT0 /* A: altimeter bias e_po          [ft] */
#define IGI_ST_A_EHSF  IGI_ST_ALT1 /* A: altimeter scale factor e_hsf [-]  */
#define IGI_ST_B_EBH   IGI_ST_ALT0 /* B: altimeter bias e_bh          [ft] */
#define IGI_ST_C_ESEFF IGI_ST_ALT0 /* C: effective scale factor e_seff [-] */
#define IGI_ST_D_EPO   IGI_ST_ALT0 /* D: altimeter bias e_po, as A    [ft] */
#define IGI_ST_D_EHSF  IGI_ST_ALT1 /* D: altimeter scale factor e_hsf, as A [-] */
#define IGI_ST_D_CSP   IGI_ST_ALT2 /* D: static-pressure coefficient of Eq. 2-6,
                                      "c_sp"            [ft/(ft/s)^2] */
#define IGI_ST_D_ABX   IGI_ST_ALT3 /* D: horizontal accelerometer error along
                                      platform x, "ab_x"      [ft/s^2] */
#define IGI_ST_D_ABY   IGI_ST_ALT4 /* D: ... along platform y, "ab_y" [ft/s^2] */

/* ---- Internal scaling (x_internal = IGI_SCALE_x * x_report) ------------ */
/* WGS-84, once: in igi_wide for the raw measurements (igi/gps.h), and
 * rounded to igi_real for the filter. */
#define IGI_WGS84_A_FT_WIDE   IGI_W(20925646.325459316)   /* 6378137 m / 0.3048 */
#define IGI_WGS84_F_WIDE      IGI_W(3.3528106647474805e-3) /* 1/298.257223563 */
#define IGI_WGS84_A_FT        IGI_R(IGI_WGS84_A_FT_WIDE)
#define IGI_WGS84_F           IGI_R(IGI_WGS84_F_WIDE)
#define IGI_G_UNIT_FPS2       IGI_R(32.174)  /* the g of "micro-g" (fixed) */
#define IGI_SCALE_POS_FT_PER_RAD  IGI_WGS84_A_FT /* dlon, dlat: ft of equatorial arc */
#define IGI_SCALE_ATT_ARCSEC_PER_RAD IGI_R(206264.80624709636)
#define IGI_SCALE_DRIFT_MDPH_PER_RPS IGI_R(206264806.24709636) /* milli-deg/hr */
#define IGI_SCALE_ACC_UG_PER_FPS2 IGI_R(31080.997078386274)    /* 1e6 / 32.174; daz,
                                                                  D's ab_x, ab_y */
#define IGI_SCALE_MILLI       IGI_R(1000.0) /* e_hsf, e_seff in milli-units */
#define IGI_SCALE_MICRO       IGI_R(1.0e6)  /* D's c_sp in micro-units      */
#define IGI_SCALE_ONE         IGI_R(1.0)    /* ft, ft/s states */

/* The report's initial altitude (Section 2.5); used only to derive the
 * default initial sigmas of the B and C altimeter states [choice]. */
#define IGI_FILTER_REF_ALT_FT IGI_R(23335.0)

/* Ranges accepted for navigation inputs (IGI_ERR_RANGE outside). */
/* 89.5 deg: F has tan L and 1/cos L (Table 2-3), 1/cos L <= 115 here; the
 * wander-azimuth mechanization is meant to fly near, not over, the pole
 * [choice]. */
#define IGI_FILTER_MAX_ABS_LAT_RAD   IGI_R(1.5620696805349248)
/* lon, wander: one turn either way, inside the trig kernel's +-8 rad. */
#define IGI_FILTER_MAX_ABS_ANGLE_RAD IGI_R(6.2831853071795865)
/* -5000 ft: below the lowest land (Dead Sea, -1400 ft) with margin;
 * 300000 ft: far above any air-breathing flight, where a baro altimeter
 * means nothing [choice]. */
#define IGI_FILTER_MIN_ALT_FT        IGI_R(-5000.0)
#define IGI_FILTER_MAX_ALT_FT        IGI_R(300000.0)
/* Each E, N, U velocity component: |v| <= 10000 ft/s (about Mach 10) [choice].
 * With the specific-force and step limits below every entry of F and Phi
 * stays finite (no overflow in float or double). */
#define IGI_FILTER_MAX_ABS_VEL_FPS   IGI_R(10000.0)
/* Each component of the step's mean specific force dv/dt: 50 g [choice]. */
#define IGI_FILTER_MAX_ABS_FSP_FPS2  IGI_R(1608.7)
/* Ceilings on the configured step and cycle lengths (cfg.max_dt_s,
 * cfg.max_cycle_s): Phi is the second-order series I + F dt + (F dt)^2/2
 * per step, accurate only for short steps, and the CIRIS Q and the
 * linearization assume a cycle of seconds, not hours [choice]. */
#define IGI_FILTER_MAX_DT_CEIL_S     IGI_R(10.0)
#define IGI_FILTER_MAX_CYCLE_CEIL_S  IGI_R(600.0)
/* An INS step's dt_s may differ from the difference of its time tag and the
 * previous one by this much plus the rounding of dt_s * 1e6 in igi_real
 * (IGI_ERR_TIME beyond): 10 us is 1 % of a 1 kHz step, far below the one
 * step a dropped or repeated sample makes [choice]. */
#define IGI_FILTER_DT_TOL_US         IGI_R(10.0)

/* ---- State envelope (report units; docs/filter.md) ---------------------
 * Every state the filter commits satisfies |x_i| <= its bound below; a
 * measurement whose residual or resulting state, or a time update whose
 * x = Phi x, would leave it is refused with IGI_ERR_ENVELOPE, nothing
 * changed.  The bounds are far beyond any flight the model describes and
 * keep the best-estimate position inside the trig kernel's +-8 rad
 * (2 pi + 1.5), every corrected output and h.x finite, and every internal
 * state below 3.6e9 (dtu; the others below 1e8), so Phi x and every later
 * product is finite in float. */
/* dlat: 0.1 rad = 344 n.mi., 17x an unaided INS's 20 n.mi. after 10 h
 * [choice]. */
#define IGI_FILTER_ENV_POS_RAD        IGI_R(0.1)
/* dlon: 1.5 rad, so that the east distance dlon cos L may reach dlat's
 * 0.1 rad of arc up to 86 deg latitude (45 n.mi. at the 89.5-deg limit);
 * lon - dlon stays inside the trig kernel's +-8 rad (2 pi + 1.5). */
#define IGI_FILTER_ENV_LON_RAD        IGI_R(1.5)
/* dh, and the altimeter biases e_po (A), e_bh (B): 1e5 ft, a third of the
 * altitude range; baro-inertial errors are thousands of ft [choice]. */
#define IGI_FILTER_ENV_ALT_FT         IGI_R(1.0e5)
/* dve, dvn, dvz: the velocity input limit itself (a velocity error as
 * large as any velocity the filter accepts). */
#define IGI_FILTER_ENV_VEL_FPS        IGI_FILTER_MAX_ABS_VEL_FPS
/* eps_e, eps_n, eps_z: 0.1 rad; beyond it the small-angle error model
 * (Table 2-2) is off by more than 0.2 % (x^2/6). */
#define IGI_FILTER_ENV_ATT_RAD        IGI_R(0.1)
/* dtu: 3.6e9 ft (3.7 s of clock offset): what the dtru bound below
 * accumulates over a 10-h flight, so a free-running clock never leaves
 * the envelope by its phase alone. */
#define IGI_FILTER_ENV_CLOCK_FT       IGI_R(3.6e9)
/* dtru: 1e5 ft/s, a fractional frequency error of 1e-4 (a cheap crystal
 * is 1e-5). */
#define IGI_FILTER_ENV_CLOCK_FPS      IGI_R(1.0e5)
/* dxf, dyf, dzf: 1e-3 rad/s = 206 deg/hr, above any gyro's bias. */
#define IGI_FILTER_ENV_DRIFT_RPS      IGI_R(1.0e-3)
/* daz, and D's ab_x, ab_y: 1 g; an accelerometer error of 1 g means no
 * accelerometer. */
#define IGI_FILTER_ENV_ACC_FPS2       IGI_G_UNIT_FPS2
/* e_hsf (A): 1, a 100 % scale-factor error. */
#define IGI_FILTER_ENV_HSF            IGI_R(1.0)
/* c_sp (D): 1e-2 ft/(ft/s)^2, 65x the report's sigma 1.54e-4 (Table 2-5),
 * as the other envelopes far beyond any airframe; at the 17320-ft/s speed
 * limit c_sp v^2 is then 3e6 ft, so the baro residual bound below still
 * holds about 3x D's largest prediction and the internal state (micro-
 * units) stays at 1e4 [choice]. */
#define IGI_FILTER_ENV_CSP            IGI_R(1.0e-2)
/* e_seff (C): 10; it also carries e_po / h (Eq. 3-18), large at low h. */
#define IGI_FILTER_ENV_SEFF           IGI_R(10.0)
/* Residual z - z_hat: about 3x the largest prediction a state inside the
 * envelope can make (pr: |dtu| + |dr| = 3.64e9 ft; prr: |dtru| + |dv| +
 * position terms = 1.3e5 ft/s).  Larger is no GPS measurement of this
 * state, whatever the gate. */
#define IGI_FILTER_MAX_ABS_PR_RESID_FT   IGI_R(1.1e10)
#define IGI_FILTER_MAX_ABS_PRR_RESID_FPS IGI_R(3.0e5)
/* Baro residual z - z_hat (igi_filter_baro_altitude): about 3x the largest
 * prediction dhb - dh a state inside the envelope can make: C's h e_seff
 * 3e5 ft x 10 plus dh 1e5 ft = 3.1e6 ft (A: 1e5 + 3e5 x 1 + 1e5 ft; D adds
 * c_sp v^2, 1e-2 x 3e8 = 3e6 ft: 3.5e6 ft).  Larger is no altimeter reading
 * of this state. */
#define IGI_FILTER_MAX_ABS_BARO_RESID_FT IGI_R(1.0e7)

/* ---- Configuration bounds (report units; docs/filter.md) ----------------
 * init refuses (IGI_ERR_RANGE) any field outside its bound.  Physically:
 * each range holds the report's value with a margin of 10 or more.
 * Numerically (docs/filter.md): the vertical loop is stable
 * (Routh-Hurwitz, checked by init) and the rate rule holds (k1 dt, k3 dt^3,
 * the betas' dt, v_max dt / d_alt <= 1, k2 dt^2 <= 0.1, dt = max_dt_s), so
 * the step I + F dt + (F dt)^2/2 damps every real decaying mode and
 * amplifies the loop's oscillation by at most 1.45x per 600 s; the other
 * modes grow at most at sqrt(50 g / R) = 9.2e-3 /s.  Measured at the worst
 * corners: max |Phi| 1.2e6 over 600 s; P = Phi P Phi^T + Q after one cycle
 * then stays below n^2 |Phi|^2 max D ~ 7e33 < FLT_MAX with D inside the
 * envelope squared; Q over max_cycle_s is at most ~6e15 internal.  The
 * upper bounds of sigma0, sigma_tru, sigma_alt, sigma_hsf are the
 * envelope; their lower bounds keep every variance readable. */
/* Baro loop gains (Table 2-3, Eqs. 2-2, 2-3, 3-6): loop time constant
 * tau >= 10 s (the report's 100 s): k1 = 3/tau, k2 = 3/tau^2, k3 = 1/tau^3. */
#define IGI_FILTER_MAX_K1_PS          IGI_R(0.3)
#define IGI_FILTER_MAX_K2_PS2         IGI_R(0.03)
#define IGI_FILTER_MAX_K3_PS3         IGI_R(1.0e-3)
/* The rate rule's bound on k2 max_dt_s^2 (the others are 1): the loop's
 * oscillation, omega <= sqrt(k2) when it is stable, then has omega dt <=
 * 0.32, where the second-order step amplifies an undamped mode by at most
 * (1 + (omega dt)^4 / 4)^(1/2) per step: 1.45x over 600 s at the worst
 * accepted corner, against 1e5x with omega dt <= 1. */
#define IGI_FILTER_MAX_K2_DT2         IGI_R(0.1)
/* R: the earth's, within 10 % of WGS-84 a (the measurement geometry is
 * WGS-84 whatever R). */
#define IGI_FILTER_MIN_EARTH_RADIUS_FT (IGI_R(0.9) * IGI_WGS84_A_FT)
#define IGI_FILTER_MAX_EARTH_RADIUS_FT (IGI_R(1.1) * IGI_WGS84_A_FT)
/* Omega: 0 (no rotation) to 1e-3 rad/s, 14x the earth's. */
#define IGI_FILTER_MAX_EARTH_RATE_RPS IGI_R(1.0e-3)
/* g: half to twice the standard 32.174 ft/s^2. */
#define IGI_FILTER_MIN_G_FPS2         IGI_R(16.087)
#define IGI_FILTER_MAX_G_FPS2         IGI_R(64.348)
/* Measurement noise: above these a pseudo-range / range rate measures
 * nothing (the report's 20 ft, 0.45 ft/s); below 1e-3 ft, 1e-4 ft/s no
 * receiver measures (carrier phase is millimetres). */
#define IGI_FILTER_MIN_SIGMA_PR_FT    IGI_R(1.0e-3)
#define IGI_FILTER_MAX_SIGMA_PR_FT    IGI_R(1.0e5)
#define IGI_FILTER_MIN_SIGMA_PRR_FPS  IGI_R(1.0e-4)
#define IGI_FILTER_MAX_SIGMA_PRR_FPS  IGI_R(1.0e3)
/* Baro altimeter reading noise (sigma_baro_ft, the default 10 ft): below
 * 1e-3 ft no altimeter resolves; above 1e5 ft (the altitude envelope) it
 * measures nothing [choice]. */
#define IGI_FILTER_MIN_SIGMA_BARO_FT  IGI_R(1.0e-3)
#define IGI_FILTER_MAX_SIGMA_BARO_FT  IGI_R(1.0e5)
/* Steady-state sigmas of the Markov states (dtru, A's e_po and e_hsf)
 * above 0: with beta > 0 and no noise their variance decays without limit
 * and leaves the numbers the readouts can return.  Floors far below any
 * device: dtru 1e-4 ft/s (fractional frequency 1e-13, a caesium
 * standard), e_po 0.01 ft, e_hsf 1e-6 (1 ppm). */
#define IGI_FILTER_MIN_SIGMA_TRU_FPS  IGI_R(1.0e-4)
#define IGI_FILTER_MIN_SIGMA_ALT_FT   IGI_R(1.0e-2)
#define IGI_FILTER_MIN_SIGMA_HSF      IGI_R(1.0e-6)
/* Initial sigma: at least 1e-12 of its state's envelope (internal sigma
 * >= 1e-6, variance >= 1e-12 internal and >= 1e-30 in report units, far
 * above IGI_REAL_MIN in float): a smaller sigma0 is a state known exactly,
 * better modelled by leaving it out. */
#define IGI_FILTER_MIN_SIGMA0_REL     IGI_R(1.0e-12)
/* CIRIS (Eqs. 3-1, 3-2): sigma_max up to the attitude envelope; velocity
 * floor up to 10 ft/s per period of 1 ms .. 1000 s; sigma_ASD up to
 * 1e-4 (rad/s)/(ft/s^2) = 660 deg/hr/g. */
#define IGI_FILTER_MAX_SIGMA_MAX_RAD  IGI_FILTER_ENV_ATT_RAD
#define IGI_FILTER_MAX_VEL_FLOOR_FPS  IGI_R(10.0)
#define IGI_FILTER_MIN_VEL_FLOOR_PERIOD_S IGI_R(1.0e-3)
#define IGI_FILTER_MAX_VEL_FLOOR_PERIOD_S IGI_R(1.0e3)
#define IGI_FILTER_MAX_SIGMA_ASD      IGI_R(1.0e-4)
/* Noise densities: over max_cycle_s (600 s) each adds at most a variance
 * below its state's envelope squared: N_ABz 1e-3 (ft/s^2)^2/s (0.77 ft/s^2
 * after 600 s), N_tu 1e6 ft^2/s, N_gyro 1e-9 (rad/s)^2/s (7.7e-4 rad/s). */
#define IGI_FILTER_MAX_N_ABZ          IGI_R(1.0e-3)
#define IGI_FILTER_MAX_N_TU_FT2PS     IGI_R(1.0e6)
#define IGI_FILTER_MAX_N_GYRO         IGI_R(1.0e-9)
/* Tilt process-noise floor (tilt_q_floor_rad2ps, every design; default 0):
 * at most 1e-5 rad^2/s, 6e-3 rad^2 over 600 s, below the attitude
 * envelope squared (1e-2); the documented value is 4.65e-12. */
#define IGI_FILTER_MAX_TILT_Q_FLOOR   IGI_R(1.0e-5)
/* Design D.  n_abh (random walk of ab_x, ab_y) as N_ABz: at most 1e-3
 * (ft/s^2)^2/s (Table 2-5's (10 ug)^2/hr is 2.9e-11). */
#define IGI_FILTER_MAX_N_ABH          IGI_FILTER_MAX_N_ABZ
/* sigma_mis_v, sigma_mis_h: misalignment / scale-factor sigmas up to
 * 1e-2 rad (34 arc min, 11x Table 2-5's largest, XAz 180 arcsec): beyond
 * it the error is a mounting error, not an instrument's; with the 50-g
 * specific-force limit a cycle's ab Q stays below (1e-2 x 100 g)^2 =
 * 1e3 (ft/s^2)^2, 1e12 internal, finite in float [choice]. */
#define IGI_FILTER_MAX_SIGMA_MIS_RAD  IGI_R(1.0e-2)
/* sigma_gz (vertical gravity disturbance, Table 2-5's 35 ug): at most
 * 1e-2 g = 0.32174 ft/s^2 (285x); over 600 s at the fastest rate
 * IGI_FILTER_MAX_SPEED_FPS / IGI_FILTER_MIN_D_ALT_FT its daz Q stays below
 * 208 x 0.1 = 22 (ft/s^2)^2, under the 1-g envelope squared [choice]. */
#define IGI_FILTER_MAX_SIGMA_GZ_FPS2  (IGI_R(1.0e-2) * IGI_G_UNIT_FPS2)
/* d_gz (correlation distance of the gravity disturbance, Table 2-5's
 * 60 n.mi.): the bounds of d_alt (IGI_FILTER_MIN_D_ALT_FT,
 * IGI_FILTER_MAX_D_ALT_FT). */
/* sigma_ge, sigma_gn (horizontal gravity deflections, Table 2-5's 26 ug,
 * 17 ug): sigma_gz's bound, 1e-2 g; d_gh (their correlation distance,
 * Table 2-5's 10 n.mi. = 60761 ft): d_gz's upper bound, and a lower one of
 * 1e4 ft (1.6 n.mi., 6x below the report's; d_gz's 1e5 ft would refuse
 * the report's value; a shorter d_gh only shortens tau_h).  Their velocity
 * Q per cycle, 2 sigma^2
 * tau_h dt with tau_h <= 1/omega_s (806 s by default, 1196 s at the
 * largest R and smallest g), stays below 2 x 0.1035 x 1196 x 600 = 1.5e5
 * (ft/s)^2 over 600 s, under the velocity envelope squared [choice]. */
#define IGI_FILTER_MIN_D_GH_FT        IGI_R(1.0e4)
/* Correlation rates beta_tru, beta_hsf: correlation time >= 10 s (the
 * report's 2 hr). */
#define IGI_FILTER_MAX_BETA_PS        IGI_R(0.1)
/* d_alt: 1e5 ft (16 n.mi.; v/d_alt <= 0.17 /s) to 1e9 ft (e_po constant
 * in effect); the report's 250 n.mi. */
#define IGI_FILTER_MIN_D_ALT_FT       IGI_R(1.0e5)
#define IGI_FILTER_MAX_D_ALT_FT       IGI_R(1.0e9)
/* Design C floor on |h| (Eq. 3-27): 100 ft .. 1e5 ft; the 1/h^3 term grows
 * 1000x per decade below it (Q up to ~6e15 internal at 100 ft). */
#define IGI_FILTER_MIN_MIN_ALT_C_FT   IGI_R(100.0)
#define IGI_FILTER_MAX_MIN_ALT_C_FT   IGI_R(1.0e5)
/* Largest 3-D speed the velocity limit allows (sqrt(3) 1e4 ft/s): with
 * d_alt it gives A's fastest Markov rate v / d_alt. */
#define IGI_FILTER_MAX_SPEED_FPS      IGI_R(17320.508)

/* ---- Configuration ---------------------------------------------------- */

/* Measurement linearization (docs/filter.md). */
typedef enum igi_linearization {
    /* The report's: spherical-earth gradient with one radius (the sphere of
     * legacy_radius below) about the INS-indicated position; predicted
     * measurement h.x (Eq. 4-1).  Leaves the ~20 ft north bias of
     * Section 4.1. */
    IGI_LIN_LEGACY = 1,
    /* The report's proposed fix: gradient about the best-estimate position
     * (INS minus estimate) with the WGS-84 radii (RM+h, (RN+h) cos L); the
     * predicted measurement is the nonlinear rho(best) - rho(INS), computed
     * from the small position correction without differencing large numbers. */
    IGI_LIN_BEST_ESTIMATE = 2
} igi_linearization;

/* Radius of the legacy linearization's sphere (docs/filter.md, Section 4.1).
 * The sphere's radius R serves both position elements of the gradient:
 * h_dlon = u_e R cos L, h_dlat = u_n R. */
typedef enum igi_legacy_radius {
    /* R = RN(L) + h at the INS-indicated position (WGS-84 prime-vertical
     * radius plus altitude) [inferred from Section 4.1]: the longitude
     * element is the ellipsoid's exactly, the latitude element is off by
     * (RN - RM)/(RM + h) = +0.37 % at 42.5 deg -- the report's "about 0.3 %"
     * in latitude with longitude "more nearly correct".  The default. */
    IGI_LEGACY_R_PRIME_VERTICAL_PLUS_H = 1,
    /* R = earth_radius_ft, no altitude term (default WGS-84 a): latitude
     * element +0.10..0.17 %, longitude -0.20..-0.26 % at the mission's
     * altitudes. */
    IGI_LEGACY_R_FIXED = 2
} igi_legacy_radius;

/* Design C's model of its one altimeter state, the effective scale factor
 * e_seff (Section 3.4; docs/filter.md). */
typedef enum igi_alt_c_model {
    /* The report's filter C: a random walk (Eq. 3-19) driven by the noise of
     * Eq. 3-27, so that the gain on e_seff never goes to zero.  The default. */
    IGI_ALT_C_RANDOM_WALK = 1,
    /* The design of Myers and Butler the report discusses (Sections I, 3.4
     * and V): the scale factor a random constant, e_seff' = 0 with no
     * driving noise (Q = 0).  Its sigma collapses while GPS is received and
     * the report expects the filter to diverge; for studies of that claim,
     * not for flight. */
    IGI_ALT_C_RANDOM_CONSTANT = 2
} igi_alt_c_model;

/*
 * Filter configuration, report units.  igi_filter_default_config() fills it
 * from Table 3-1 and Section 3; every field may be overridden before init.
 */
typedef struct igi_filter_config {
    igi_design design;
    igi_linearization linearization;   /* default IGI_LIN_BEST_ESTIMATE */
    igi_legacy_radius legacy_radius;   /* IGI_LIN_LEGACY only: the sphere's radius;
                                          default IGI_LEGACY_R_PRIME_VERTICAL_PLUS_H.
                                          Any other value: every legacy measurement
                                          returns IGI_ERR_RANGE, nothing changed */
    int prr_position_terms;            /* 1 (default): range-rate gradient has the
                                          position terms (line-of-sight and frame
                                          rotation); 0: the report's gradient,
                                          velocity and clock frequency only */
    igi_alt_c_model alt_c_model;       /* design C's e_seff model (default
                                          IGI_ALT_C_RANDOM_WALK); ignored by A, B */
    /* Initial 1-sigma of each state, report units (Table 3-1).  The
     * altimeter fields of another design than cfg.design are ignored. */
    igi_real sigma0_dlon_rad;          /* 3.94e-4 (8000 ft)                       */
    igi_real sigma0_dlat_rad;          /* 2.905e-4 (6076 ft)                      */
    igi_real sigma0_dh_ft;             /* 1500                                    */
    igi_real sigma0_dve_fps;           /* 5                                       */
    igi_real sigma0_dvn_fps;           /* 5                                       */
    igi_real sigma0_dvz_fps;           /* 1                                       */
    igi_real sigma0_eps_e_rad;         /* 2.91e-4 (1 arc min)                     */
    igi_real sigma0_eps_n_rad;         /* 2.91e-4 (1 arc min)                     */
    igi_real sigma0_eps_z_rad;         /* 5e-4                                    */
    igi_real sigma0_tu_ft;             /* 1000                                    */
    igi_real sigma0_tru_fps;           /* 10                                      */
    igi_real sigma0_dxf_rps;           /* 1.4554e-8 (0.003 deg/hr)                */
    igi_real sigma0_dyf_rps;           /* 1.4554e-8 (0.003 deg/hr)                */
    igi_real sigma0_dzf_rps;           /* 2.42e-8 (0.005 deg/hr)                  */
    igi_real sigma0_daz_fps2;          /* 9.1793e-3 (285 ug)                      */
    igi_real sigma0_epo_ft;            /* design A: e_po, sigma_alt_ft (500)      */
    igi_real sigma0_ehsf;              /* design A: e_hsf, sigma_hsf (0.03)       */
    igi_real sigma0_ebh_ft;            /* design B: e_bh, sqrt(500^2 + (0.03 h0)^2) */
    igi_real sigma0_eseff;             /* design C: e_seff, sqrt(0.03^2 + (500/h0)^2) */
    /* Design D takes sigma0_epo_ft and sigma0_ehsf (as A) for its e_po, e_hsf. */
    igi_real sigma0_csp;               /* design D: c_sp, in ft/(ft/s)^2: 1.54e-4
                                          (Table 2-5, the static-pressure coefficient
                                          of Eq. 2-6)                              */
    igi_real sigma0_abh_fps2;          /* design D: ab_x and ab_y each,
                                          sqrt((50 ug)^2 + (30 arcsec g)^2) = 153.8 ug
                                          = 4.948e-3 (Table 2-5: ABx, ABy; XAy, YAx) */

    /* Vertical channel and earth (Tables 2-2, 2-3) */
    igi_real k1_ps;                    /* 3.0e-2 /s    */
    igi_real k2_ps2;                   /* 3.0e-4 /s^2  */
    igi_real k3_ps3;                   /* 1.0e-6 /s^3  */
    igi_real earth_radius_ft;          /* R of Table 2-3, and of the legacy gradient
                                          with IGI_LEGACY_R_FIXED (default WGS-84 a) */
    igi_real earth_rate_rps;           /* 7.2921151467e-5 */
    igi_real g_fps2;                   /* 32.174 (F63 = 2g/R - ...) */

    /* Measurements (Section 3.5) and gate */
    igi_real sigma_pr_ft;              /* 20    */
    igi_real sigma_prr_fps;            /* 0.45  */
    igi_real gate_sigma;               /* reject |residual|/sqrt(s) > gate; 0 = off
                                          (the report had no gate); default 0 */
    igi_real sigma_baro_ft;            /* 10: white noise of the baro altimeter reading
                                          (igi_filter_baro_altitude, every design)
                                          [choice; the truth's default the same] */

    /* CIRIS process noise (Eqs. 3-1, 3-2, 3-7) */
    igi_real sigma_max_rad;            /* 8.73e-4 (Eq. 3-1)                       */
    igi_real vel_floor_fps;            /* 5e-5: (vel_floor)^2 per ...             */
    igi_real vel_floor_period_s;       /* ... 0.2 s (Eq. 3-1, second term)        */
    igi_real sigma_asd_rps_per_fps2;   /* 0.3 deg/hr/g in (rad/s)/(ft/s^2) (Eq. 3-2) */
    igi_real n_abz_fps2sq_ps;          /* N_ABz (10 ug)^2/hr in (ft/s^2)^2/s (Eq. 3-7) */
    igi_real tilt_q_floor_rad2ps;      /* every design: added to Q of eps_e, eps_n as
                                          floor * dt; 0 = off (default: the report's
                                          case unchanged).  For honest tilt sigmas:
                                          (sigma_abh0 / g)^2 / T_s = 4.67e-12 rad^2/s,
                                          documented (rounded) as 4.65e-12,
                                          T_s = 5063.7 s (docs/filter.md) */

    /* Clock (Fig. 3-1, Eq. 3-3) and gyro random walks (Section 3.1) */
    igi_real n_tu_ft2ps;               /* 1.0 ft^2/s                              */
    igi_real sigma_tru_fps;            /* 10 ft/s                                 */
    igi_real beta_tru_ps;              /* 1/7200 /s                               */
    igi_real n_gyro_r2ps3[3];          /* x, y: (0.003 deg/hr)^2/hr, z: (0.005)^2/hr,
                                          in (rad/s)^2/s                          */

    /* Altimeter (Sections 3.2-3.4) */
    igi_real d_alt_ft;                 /* 250 n.mi.                               */
    igi_real sigma_alt_ft;             /* 500 ft                                  */
    igi_real sigma_hsf;                /* 0.03                                    */
    igi_real beta_hsf_ps;              /* 1/7200 /s                               */
    igi_real min_alt_c_ft;             /* design C: floor on |h| in the 1/h^2 and
                                          1/h^3 terms of Eq. 3-27 [choice] (1000 ft) */

    /* Design D (docs/filter.md; ignored by A, B, C) */
    igi_real n_abh_fps2sq_ps;          /* ab_x, ab_y random walk: (10 ug)^2/hr =
                                          2.876e-11 (ft/s^2)^2/s (Table 2-5)       */
    igi_real sigma_mis_v_rad;          /* 30 arcsec = 1.4544e-4: XAy, YAx (Table 2-5);
                                          ab Q += (sigma_mis_v dfz)^2 per cycle    */
    igi_real sigma_mis_h_rad;          /* 0 (default): XAz, YAz; ASF (Table 2-5),
                                          sqrt(180 arcsec^2 + 150 ppm^2) = 8.8546e-4
                                          for studies; ab Q += (sigma_mis_h |dfh|)^2
                                          per cycle.  D's velocity Q has Eq. 3-1's
                                          sigma_max term, which stands for the same
                                          error: nonzero counts it twice          */
    igi_real sigma_gz_fps2;            /* 35 ug = 1.1261e-3: vertical gravity
                                          disturbance (Table 2-5); daz Q +=
                                          2 (v / d_gz) sigma_gz^2 dt               */
    igi_real d_gz_ft;                  /* 60 n.mi. = 364566.9 ft: its correlation
                                          distance (Table 2-5)                     */
    igi_real sigma_ge_fps2;            /* 26 ug = 8.3652e-4: east gravity deflection
                                          (Table 2-5); dve Q += 2 sigma_ge^2 tau_h dt,
                                          tau_h = min(d_gh / v, 1 / omega_s),
                                          omega_s = sqrt(g / R)                    */
    igi_real sigma_gn_fps2;            /* 17 ug = 5.4696e-4: north (Table 2-5); dvn
                                          Q += 2 sigma_gn^2 tau_h dt               */
    igi_real d_gh_ft;                  /* 10 n.mi. = 60761.15 ft: their correlation
                                          distance (Table 2-5)                     */

    igi_real max_dt_s;                 /* longest INS step accepted (1.0 s);
                                          0 < max_dt_s <= IGI_FILTER_MAX_DT_CEIL_S
                                          and <= max_cycle_s                      */
    igi_real max_cycle_s;              /* longest accumulation between time updates
                                          (60 s; the stream's cycle is 5 s);
                                          0 < max_cycle_s <= IGI_FILTER_MAX_CYCLE_CEIL_S */
} igi_filter_config;

/* ---- Navigation inputs and outputs ----------------------------------- */

/* A navigation state (INS-indicated, or corrected). */
typedef struct igi_nav_state {
    int64_t t_us;              /* time tag, microseconds (any epoch) */
    igi_real lat_rad;          /* geodetic latitude (WGS-84)       */
    igi_real lon_rad;          /* east longitude                   */
    igi_real alt_ft;
    igi_real v_enu_fps[3];     /* east, north, up, w.r.t. earth    */
    igi_real wander_rad;       /* alpha: platform x from east, ccw */
} igi_nav_state;

/* One INS step: the `ins` record of the filter input stream. */
typedef struct igi_ins_sample {
    int64_t t_us;              /* time tag at the END of the step, us   */
    igi_real dt_s;             /* step length the IMU measured,
                                  0 < dt_s <= max_dt_s, agreeing with the
                                  tags' difference (IGI_FILTER_DT_TOL_US) */
    igi_real lat_rad;                   /* INS-indicated, end of step   */
    igi_real lon_rad;
    igi_real alt_ft;
    igi_real v_enu_fps[3];              /* INS-indicated, end of step   */
    igi_real dv_enu_fps[3];    /* specific force integrated over the step, E-N-U */
    igi_real wander_rad;                /* end of step                  */
} igi_ins_sample;

/* Outcome of one scalar measurement. */
typedef struct igi_meas_result {
    igi_real predicted;        /* z_hat, the filter's prediction of z (ft or ft/s) */
    igi_real residual;         /* z - z_hat                                        */
    igi_real innov_var;        /* s = h P h^T + r                                  */
    igi_real norm_innov;       /* residual / sqrt(s)                               */
    int accepted;              /* 1: processed; 0: rejected by the gate            */
} igi_meas_result;

/* Estimate readout, report units. */
typedef struct igi_filter_estimate {
    igi_design design;
    size_t n_states;
    int64_t t_us;                              /* time of the state, us       */
    igi_real x[IGI_FILTER_MAX_STATES];         /* error estimates (INS - true) */
    igi_real sigma[IGI_FILTER_MAX_STATES];     /* 1-sigma, from U-D           */
    igi_nav_state ins;                         /* INS-indicated               */
    igi_nav_state corrected;                   /* INS minus estimate (position,
                                                  velocity; wander copied)    */
    igi_real baro_error_ft;                    /* estimated delta h_b (A: e_po +
                                                  h e_hsf; D: e_po + h e_hsf +
                                                  c_sp v^2; B: e_bh; C: h e_seff) */
    uint32_t n_cycles;                         /* time updates done           */
    uint32_t n_accepted;                       /* measurements processed      */
    uint32_t n_rejected;                       /* measurements gated out      */
} igi_filter_estimate;

/* Raw internal (scaled) quantities, for diagnostics and dynamic-range tools. */
typedef struct igi_filter_raw {
    size_t n_states;
    igi_real scale[IGI_FILTER_MAX_STATES];     /* internal = scale * report   */
    igi_real x[IGI_FILTER_MAX_STATES];         /* state, internal units       */
    igi_real ud[IGI_UD_LEN(IGI_FILTER_MAX_STATES)]; /* packed U-D (igi/ud.h), internal */
    igi_real q_last[IGI_FILTER_MAX_STATES];    /* diagonal Q of the last time
                                                  update, internal units      */
} igi_filter_raw;

/* ---- The filter (caller-owned; opaque) --------------------------------- */

/*
 * Working storage of the filter's calls; contents meaningless between calls.
 * igi_filter_ins_sample uses acc (the core rows of F dt, then the new core
 * rows of Phi; those of A), the time and measurement updates use ud (the
 * U-D kernels' work): never both in one call, hence the union.
 */
typedef struct igi_filter_scratch {
    union {
        struct {
            /* core rows of F dt, then of the new Phi; of A */
            igi_real f_dt[IGI_FILTER_PHI_CORE_ROWS][IGI_FILTER_MAX_STATES];
            igi_real a[IGI_FILTER_PHI_CORE_ROWS][IGI_FILTER_MAX_STATES];
        } acc;
        igi_ud_work ud;
    } u;
} igi_filter_scratch;

typedef struct igi_filter {
    uint32_t magic;                            /* set by init                 */
    igi_filter_scratch *scratch;               /* caller's, set by init       */
    igi_filter_config cfg;
    size_t n;                                  /* state count of the design   */
    igi_real scale[IGI_FILTER_MAX_STATES];
    igi_real x[IGI_FILTER_MAX_STATES];         /* internal units              */
    igi_real ud[IGI_UD_LEN(IGI_FILTER_MAX_STATES)];
    /* The cycle's accumulated Phi by its structure: core row r < 9 is the
     * row of state r, row 9 that of IGI_ST_DAZ, all columns (those of tu
     * and tru, and past n, exactly 0); phi_diag[i] = Phi_ii of the other
     * states (0 for core states); phi_tu_tru = Phi(tu, tru).  Every other
     * entry of Phi is an exact zero. */
    igi_real phi_core[IGI_FILTER_PHI_CORE_ROWS][IGI_FILTER_MAX_STATES];
    igi_real phi_diag[IGI_FILTER_MAX_STATES];
    igi_real phi_tu_tru;
    igi_real q_last[IGI_FILTER_MAX_STATES];
    igi_nav_state nav;                         /* latest INS-indicated state;
                                                  nav.t_us is the filter's time */
    igi_nav_state nav_x;                       /* INS state at the time of x
                                                  (last time update or init) */
    igi_real cyc_dt_s;                         /* accumulated since last tu   */
    igi_real cyc_dv_e_fps;                     /* integrated horizontal sp. force */
    igi_real cyc_dv_n_fps;
    igi_real cyc_dv_u_fps;                     /* integrated vertical sp. force */
    igi_real cyc_h0_ft;                        /* INS altitude at cycle start */
    igi_real fcyc_prev_fps2[3];                /* previous cycle's mean specific
                                                  force (sum dv / sum dt), E, N, U */
    uint32_t fcyc_prev_ok;                     /* 1 once a cycle has ended since
                                                  init (fcyc_prev_fps2 valid)  */
    uint32_t n_pending;                        /* INS steps since last tu     */
    uint32_t n_cycles;
    uint32_t n_accepted;
    uint32_t n_rejected;
    /* The measurements' geometry at nav_x, the same for every measurement
     * of a cycle: meas_geo (sines and cosines of latitude and longitude,
     * the two radii, the ECEF point) valid when bit 0 of meas_geo_ok is
     * set, meas_wgeo (the raw entries' ECEF point and E, N, U axes in
     * igi_wide) when bit 1 is, and meas_geo_key holds nav_x's latitude,
     * longitude and altitude bit for bit. */
    igi_wide meas_wgeo[IGI_FILTER_MEAS_WGEO_LEN];
    igi_real meas_geo[IGI_FILTER_MEAS_GEO_LEN];
    igi_real meas_geo_key[3];
    uint32_t meas_geo_ok;
} igi_filter;

/* ---- Functions --------------------------------------------------------- */

/*
 * igi_filter_default_config -- fill cfg with the report's values (Table
 * 3-1, Section 3; docs/filter.md lists them), cfg->design = IGI_DESIGN_A.
 * Every design's fields are filled, so setting cfg->design afterwards is
 * all a change of design needs.  Altimeter initial sigmas [choice,
 * docs/spec/filters.md section 1]: A 500 ft and 0.03; B sqrt(500^2 +
 * (0.03 h0)^2) ft; C sqrt(0.03^2 + (500/h0)^2), h0 = IGI_FILTER_REF_ALT_FT.
 * Returns IGI_OK; IGI_ERR_ABI (checked first, as igi_filter_init_abi:
 * nothing written); IGI_ERR_NULL (cfg).
 */
igi_status igi_filter_default_config_abi(igi_filter_config *cfg, uint32_t abi_signature);
/* igi_filter_default_config passes the caller's build signature
 * (igi/version.h): cfg is caller-sized storage, written only when the
 * caller's igi_filter_config is the library's. */
#define igi_filter_default_config(cfg) \
    igi_filter_default_config_abi((cfg), IGI_ABI_SIGNATURE)

/* Which field of a configuration (igi_filter_config_check) or of a
 * navigation input (igi_filter_nav_check, igi_filter_ins_check) was
 * refused, and why. */
typedef struct igi_config_fault {
    const char *field;    /* the igi_filter_config member, e.g. "k2_ps2"
                             ("n_gyro_r2ps3[1]" for an array element); NULL when OK */
    const char *reason;   /* short static text, one of a few generic ones, e.g.
                             "above its upper bound" (the bound in limit);
                             NULL when OK */
    igi_real value;       /* the offending value (NaN when not an igi_real field) */
    igi_real limit;       /* the bound it broke (NaN when none) */
} igi_config_fault;

/*
 * igi_filter_config_check -- validate cfg field by field, as
 * igi_filter_init does (init calls it): every field finite; sigma0_* of
 * the design's states, R, g, sigma_pr, sigma_prr, sigma_baro,
 * vel_floor_period, d_alt, d_gz, d_gh, min_alt_c, max_dt, max_cycle > 0;
 * gains, noises, the tilt floor, D's n_abh, sigma_mis_v, sigma_mis_h,
 * sigma_gz, sigma_ge, sigma_gn, gate >= 0 (D's fields are checked whatever the design, as the altimeter
 * fields are); every field
 * inside its "Configuration bounds" above; max_cycle_s <=
 * IGI_FILTER_MAX_CYCLE_CEIL_S, max_dt_s <= IGI_FILTER_MAX_DT_CEIL_S and <=
 * max_cycle_s; each sigma0 inside its state's envelope and at least
 * IGI_FILTER_MIN_SIGMA0_REL of it, with sigma0^2 (report units), (sigma0
 * scale)^2 (internal), sigma_pr^2, sigma_prr^2, sigma_baro^2 finite and
 * >= IGI_REAL_MIN.
 * Combination rules name the field the caller most likely has to change
 * and say the rule in reason: the vertical loop stable (k1_ps > 0; k2_ps2 >
 * 2 g/R; k3_ps3 < k1 (k2 - 2 g/R)); the rate rule (k1_ps, k2_ps2, k3_ps3,
 * beta_tru_ps, beta_hsf_ps against max_dt_s; d_alt_ft against
 * IGI_FILTER_MAX_SPEED_FPS max_dt_s).  The enumerations (linearization,
 * legacy_radius, prr_position_terms 0/1, alt_c_model) must hold one of
 * their listed values (IGI_ERR_RANGE naming the field).  The first fault
 * found is reported, in the order: design, non-finite, not positive,
 * negative, enumerations, step/cycle ceilings, field bounds, rate rule,
 * loop, sigma0, variances.
 * fault may be NULL; when given it is always written (field NULL on OK,
 * "cfg" when cfg is NULL), except on IGI_ERR_ABI.
 * Returns IGI_OK; IGI_ERR_ABI (checked first: nothing read or written);
 * IGI_ERR_NULL (cfg); IGI_ERR_DESIGN; IGI_ERR_NONFINITE;
 * IGI_ERR_NOT_POSITIVE; IGI_ERR_RANGE.
 */
igi_status igi_filter_config_check_abi(const igi_filter_config *cfg, igi_config_fault *fault,
                                      uint32_t abi_signature);
/* The caller's build signature, as igi_filter_default_config: cfg and
 * fault are caller-sized storage. */
#define igi_filter_config_check(cfg, fault) \
    igi_filter_config_check_abi((cfg), (fault), IGI_ABI_SIGNATURE)

/* ---- Navigation inputs, field by field --------------------------------- */

/*
 * igi_filter_nav_check -- the check igi_filter_init makes of nav0 (init
 * calls it), naming the field: lat_rad, lon_rad, alt_ft, v_enu_fps[0..2],
 * wander_rad finite, in that order, then inside "Ranges accepted for
 * navigation inputs" above: |lat_rad| <= IGI_FILTER_MAX_ABS_LAT_RAD,
 * |lon_rad|, |wander_rad| <= IGI_FILTER_MAX_ABS_ANGLE_RAD, IGI_FILTER_MIN_ALT_FT
 * <= alt_ft <= IGI_FILTER_MAX_ALT_FT, each |v_enu_fps[k]| <=
 * IGI_FILTER_MAX_ABS_VEL_FPS (limit: the bound broken, signed).  t_us is
 * not looked at.  fault may be NULL; when given it is always written
 * (field NULL on OK), except on IGI_ERR_ABI.
 * Returns IGI_OK; IGI_ERR_ABI (checked first: nothing read or written);
 * IGI_ERR_NULL (nav); IGI_ERR_NONFINITE; IGI_ERR_RANGE.
 */
igi_status igi_filter_nav_check_abi(const igi_nav_state *nav, igi_config_fault *fault,
                                    uint32_t abi_signature);
#define igi_filter_nav_check(nav, fault) \
    igi_filter_nav_check_abi((nav), (fault), IGI_ABI_SIGNATURE)

/*
 * igi_filter_ins_check -- the checks igi_filter_ins_sample makes of s that
 * do not depend on the filter's state (ins_sample calls it), naming the
 * field: every igi_real member finite (fields as igi_filter_nav_check, then
 * dt_s, dv_enu_fps[0..2]); dt_s > 0 and <= cfg->max_dt_s; the navigation
 * fields as igi_filter_nav_check; each component of the mean specific
 * force dv_enu_fps[k] / dt_s within IGI_FILTER_MAX_ABS_FSP_FPS2 (field
 * dv_enu_fps[k], value the specific force in ft/s^2).  cfg is the one
 * given to igi_filter_init (not checked here).  Left to ins_sample: the
 * time tag and the cycle's length.  fault may be NULL; when given it is
 * always written (field NULL on OK), except on IGI_ERR_ABI.
 * Returns IGI_OK; IGI_ERR_ABI (checked first: nothing read or written);
 * IGI_ERR_NULL (cfg or s); IGI_ERR_NONFINITE; IGI_ERR_NOT_POSITIVE
 * (dt_s <= 0); IGI_ERR_RANGE.
 */
igi_status igi_filter_ins_check_abi(const igi_filter_config *cfg, const igi_ins_sample *s,
                                    igi_config_fault *fault, uint32_t abi_signature);
#define igi_filter_ins_check(cfg, s, fault) \
    igi_filter_ins_check_abi((cfg), (s), (fault), IGI_ABI_SIGNATURE)

/*
 * igi_filter_design_states -- number of states of a design (A 17, B 16,
 * C 16, D 20).
 * Returns IGI_OK; IGI_ERR_NULL; IGI_ERR_DESIGN.
 */
igi_status igi_filter_design_states(igi_design design, size_t *n_states);

/*
 * igi_filter_state_name -- short name of state idx of a design ("dlon",
 * "e_po", ..., D's "c_sp", "ab_x", "ab_y"), for logs and CSV headers.
 * Returns IGI_OK; IGI_ERR_NULL; IGI_ERR_DESIGN; IGI_ERR_RANGE (idx >= n).
 */
igi_status igi_filter_state_name(igi_design design, size_t idx, const char **name);

/*
 * igi_filter_init -- initialize f from cfg and the INS-indicated navigation
 * state at t0: x = 0, P = diag(sigma0^2), nothing accumulated.  f keeps the
 * pointer scratch and uses it in every later call that needs working
 * storage: scratch must outlive f and must not be in use by another call at
 * the same time (it may be shared by filters run one call at a time).
 * nav0->t_us is the filter's time until the first INS step.
 * Pre: igi_filter_config_check(cfg) is IGI_OK; nav0 in range.
 * Returns IGI_OK; IGI_ERR_ABI (checked first, below); IGI_ERR_NULL (f, cfg,
 * nav0 or scratch); IGI_ERR_DESIGN,
 * IGI_ERR_NONFINITE, IGI_ERR_NOT_POSITIVE, IGI_ERR_RANGE (cfg, as
 * igi_filter_config_check reports); IGI_ERR_NONFINITE, IGI_ERR_RANGE (nav0,
 * as igi_filter_nav_check reports).  f untouched on error.
 */
igi_status igi_filter_init_abi(igi_filter *f, const igi_filter_config *cfg,
                               const igi_nav_state *nav0, igi_filter_scratch *scratch,
                               uint32_t abi_signature);
/* igi_filter_init passes the caller's build signature (igi/version.h):
 * igi_filter_init_abi checks it first and returns IGI_ERR_ABI, nothing
 * written (f, scratch) or read (cfg, nav0), when the caller was compiled
 * with another scalar type, IGI_MAX_STATES, IGI_MAX_NOISE or version. */
#define igi_filter_init(f, cfg, nav0, scratch) \
    igi_filter_init_abi((f), (cfg), (nav0), (scratch), IGI_ABI_SIGNATURE)

/*
 * igi_filter_ins_sample -- one INS step: build F (Table 2-2a with the
 * docs/spec/truth_model.md section 2 fix, Table 2-2b with the design's altimeter states, gyro
 * columns of Table 2-2c, clock of Fig. 3-1, Eq. 3-6) from the INS state at
 * the end of the step and the step's mean specific force dv/dt, and
 * accumulate Phi <- (I + F dt + (F dt)^2/2) Phi, the horizontal specific-force
 * increment, and the nav state.  The host feeds 10 Hz steps; any dt up to
 * cfg.max_dt_s is accepted.
 * Pre: initialized; s->t_us > the filter's time (the previous step's tag,
 * or nav0's), and dt_s the tags' difference: |dt_s 1e6 - (t_us - t_prev)|
 * <= IGI_FILTER_DT_TOL_US + the rounding of dt_s 1e6 in igi_real.
 * Returns IGI_OK; IGI_ERR_NULL; IGI_ERR_ORDER (not initialized, t_us not
 * increasing); IGI_ERR_TIME (dt_s disagrees with the tags);
 * IGI_ERR_NONFINITE; IGI_ERR_NOT_POSITIVE (dt_s <= 0);
 * IGI_ERR_RANGE (dt_s > max_dt_s, the cycle would exceed max_cycle_s,
 * latitude, longitude, wander, altitude, a velocity component beyond
 * IGI_FILTER_MAX_ABS_VEL_FPS or a component of dv/dt beyond
 * IGI_FILTER_MAX_ABS_FSP_FPS2: igi_filter_ins_check names which, checked
 * before the cycle and the time tag); IGI_ERR_NUMERIC (an entry of the new Phi
 * not finite: the step is not taken, Phi as it was; with init's bounds
 * this does not happen, a struct overwritten since can).  Nothing changed
 * on any error.
 */
igi_status igi_filter_ins_sample(igi_filter *f, const igi_ins_sample *s);

/*
 * igi_filter_time_update -- propagate over everything accumulated since the
 * last time update: x <- Phi x, U-D by Thornton with the diagonal CIRIS
 * process noise of the cycle (docs/filter.md), then reset the accumulators.
 * Pre: initialized, at least one INS step accumulated.
 * Returns IGI_OK; IGI_ERR_NULL; IGI_ERR_ORDER (not initialized or nothing
 * accumulated); IGI_ERR_NONFINITE (a non-finite process noise, from a
 * configuration changed after init, or from the kernel: a non-finite
 * factor or Phi); IGI_ERR_ENVELOPE (x = Phi x not finite or outside the
 * state envelope: the filter has diverged); IGI_ERR_NOT_POSDEF,
 * IGI_ERR_NUMERIC (from the kernel: breakdown; or a predicted D element
 * below IGI_REAL_MIN in report units, D_j < IGI_REAL_MIN scale_j^2, which
 * the readouts could not return).  Nothing changed on any error.
 */
igi_status igi_filter_time_update(igi_filter *f);

/*
 * igi_filter_pseudorange -- process one pseudo-range difference z_ft
 * (measured minus computed from the INS-indicated position; z ~ u.dr + dtu)
 * for the satellite at sat_ecef_ft.  Gate first (igi_ud_innovation); a
 * rejection is IGI_OK with out->accepted = 0, counted, state and U-D
 * untouched.  Noise variance sigma_pr_ft^2.  Gate on or off, a residual
 * beyond IGI_FILTER_MAX_ABS_PR_RESID_FT (checked before the gate: not a
 * rejection, not counted), or an update that would take any state outside
 * the envelope (checked after the gate passed it), is refused
 * (IGI_ERR_ENVELOPE, nothing changed).  IGI_ERR_ENVELOPE rather than IGI_ERR_RANGE: z may
 * be any finite number; what is out is its combination with the state,
 * and the caller may drop the measurement and fly on.
 * t_us is the measurement's time tag: it must be the filter's time (the
 * tag of the last INS step, after its time update).
 * Pre: initialized; no INS step pending (call igi_filter_time_update first).
 * Returns IGI_OK; IGI_ERR_NULL; IGI_ERR_ORDER (not initialized, or an INS
 * step pending); IGI_ERR_TIME (t_us is not the filter's time);
 * IGI_ERR_NONFINITE (input, or
 * a non-finite prediction from a diverged state); IGI_ERR_GEOMETRY
 * (zero-length line of sight); IGI_ERR_RANGE (best-estimate position beyond
 * +-8 rad: a diverged estimate); IGI_ERR_ENVELOPE (residual or resulting
 * state outside the envelope); IGI_ERR_NOT_POSDEF, IGI_ERR_NUMERIC (kernel
 * breakdown, or a new D element below IGI_REAL_MIN in report units, as
 * igi_filter_time_update).  Nothing changed on any error (counters
 * included).
 */
igi_status igi_filter_pseudorange(igi_filter *f, int64_t t_us, const igi_real sat_ecef_ft[3],
                                  igi_real z_ft, igi_meas_result *out);

/*
 * igi_filter_range_rate -- process one pseudo-range-rate difference z_fps
 * (measured minus computed from the INS-indicated position and velocity;
 * z ~ u.dv + dtru [+ position terms]) for the satellite at sat_ecef_ft moving
 * at sat_vel_ecef_fps (ECEF-frame velocity).  As igi_filter_pseudorange,
 * noise variance sigma_prr_fps^2, residual bound
 * IGI_FILTER_MAX_ABS_PRR_RESID_FPS, the same time tag rule.
 * Returns as igi_filter_pseudorange.
 */
igi_status igi_filter_range_rate(igi_filter *f, int64_t t_us, const igi_real sat_ecef_ft[3],
                                 const igi_real sat_vel_ecef_fps[3], igi_real z_fps,
                                 igi_meas_result *out);

/*
 * igi_filter_baro_altitude -- process one baro-altitude difference z_ft:
 * the baro altimeter's indicated altitude minus the INS-indicated altitude
 * at the filter's time (the baro-inertial loop's difference, Eq. 2-6 with
 * the loop of Eqs. 2-2..2-4), ft.  z = delta h_b - delta h + noise: the
 * prediction is z_hat = dhb(x) - dh with the design's dhb (A: e_po +
 * h e_hsf; D: e_po + h e_hsf + c_sp v^2, Eq. 2-6; B: e_bh; C: h e_seff (no
 * floor: the floor min_alt_c_ft guards only the 1/h terms of C's Q); h, v
 * the INS altitude and 3-D speed at the time of x), i.e. the row h = [-1 at dh, the design's
 * dhb coefficients], noise variance sigma_baro_ft^2.  Any design takes it
 * (the host feeds it to D only).  Gate, envelope, counters (n_accepted,
 * n_rejected, as the GPS measurements), time tag, order and every status
 * exactly as igi_filter_pseudorange: gate first; a rejection is IGI_OK
 * with out->accepted = 0, counted, state and U-D untouched; a residual
 * beyond IGI_FILTER_MAX_ABS_BARO_RESID_FT (checked before the gate: not a
 * rejection, not counted) or an update that would take any state outside
 * the envelope is refused with IGI_ERR_ENVELOPE, nothing changed.
 * Pre: initialized; no INS step pending; t_us the filter's time.
 * Returns IGI_OK; IGI_ERR_NULL (f, out); IGI_ERR_ORDER (not initialized,
 * or an INS step pending); IGI_ERR_TIME (t_us is not the filter's time);
 * IGI_ERR_NONFINITE (z_ft, or a non-finite prediction from a diverged
 * state); IGI_ERR_ENVELOPE (residual or resulting state outside the
 * envelope); IGI_ERR_NOT_POSDEF, IGI_ERR_NUMERIC (kernel breakdown, or a
 * new D element below IGI_REAL_MIN in report units, as
 * igi_filter_time_update).  Nothing changed on any error (counters
 * included).
 */
igi_status igi_filter_baro_altitude(igi_filter *f, int64_t t_us, igi_real z_ft,
                                    igi_meas_result *out);

/*
 * igi_filter_predict_pr / igi_filter_predict_prr -- the gradient h (report
 * units: z change per unit of each state, n entries, h_report[i] = 0 beyond
 * the design) and predicted measurement z_hat the next pseudo-range /
 * range-rate update would use, without changing anything.  For tests and
 * reference comparisons.
 * Returns IGI_OK; IGI_ERR_NULL; IGI_ERR_ORDER (not initialized, or INS
 * steps pending); IGI_ERR_NONFINITE (input, or a non-finite h or z_hat from
 * a diverged state: h_report and z_hat untouched); IGI_ERR_GEOMETRY;
 * IGI_ERR_RANGE (as igi_filter_pseudorange).
 */
igi_status igi_filter_predict_pr(const igi_filter *f, const igi_real sat_ecef_ft[3],
                                 igi_real h_report[IGI_FILTER_MAX_STATES],
                                 igi_real *z_hat_ft);
igi_status igi_filter_predict_prr(const igi_filter *f, const igi_real sat_ecef_ft[3],
                                  const igi_real sat_vel_ecef_fps[3],
                                  igi_real h_report[IGI_FILTER_MAX_STATES],
                                  igi_real *z_hat_fps);

/*
 * igi_filter_predict_baro -- the gradient h (report units, n entries, 0
 * beyond the design) and prediction z_hat = dhb(x) - dh the next
 * igi_filter_baro_altitude would use, without changing anything.
 * Returns IGI_OK; IGI_ERR_NULL; IGI_ERR_ORDER (not initialized, or INS
 * steps pending); IGI_ERR_NONFINITE (a non-finite h or z_hat from a
 * diverged state: h_report and z_hat untouched).
 */
igi_status igi_filter_predict_baro(const igi_filter *f,
                                   igi_real h_report[IGI_FILTER_MAX_STATES],
                                   igi_real *z_hat_ft);

/*
 * igi_filter_get_estimate -- error estimates, 1-sigma of every state (from
 * the U-D factors by igi_ud_variances: P_ii = sum_j>=i U_ij^2 D_j), INS and
 * corrected navigation state, counters; report units.
 * Returns IGI_OK; IGI_ERR_NULL; IGI_ERR_ORDER (not initialized);
 * IGI_ERR_NONFINITE, IGI_ERR_NOT_POSDEF (from igi_ud_variances: a
 * non-finite factor or a D element <= 0, which the filter's own updates
 * never leave); IGI_ERR_NUMERIC (from igi_ud_variances: a variance
 * overflows; or an output not finite -- x, corrected, baro_error_ft -- or
 * a variance P_ii / scale_i^2 in report units that is not a normal
 * number, the test igi_filter_get_covariance makes).  After the filter's
 * own updates the outputs are finite (the envelope) and no variance is
 * below the floor (no update commits D_j < IGI_REAL_MIN scale_j^2, and
 * P_ii >= D_j); what is left is a struct overwritten since, or a P grown
 * beyond IGI_REAL_MAX.  est untouched on error.
 */
igi_status igi_filter_get_estimate(const igi_filter *f, igi_filter_estimate *est);

/*
 * igi_filter_get_covariance -- form P = U D U^T in report units (n x n,
 * row-major, leading dimension ld >= n).  The only place P is formed.
 * Returns IGI_OK; IGI_ERR_NULL; IGI_ERR_ORDER; IGI_ERR_DIMENSION (ld < n);
 * IGI_ERR_NONFINITE, IGI_ERR_NOT_POSDEF (a non-finite factor or a D
 * element <= 0); IGI_ERR_NUMERIC (an element of P overflows, or a
 * variance P_ii in report units is not a normal number: zero, subnormal
 * or above IGI_REAL_MAX; as for igi_filter_get_estimate, the floor never
 * fires after the filter's own updates).  p untouched on error.
 */
igi_status igi_filter_get_covariance(const igi_filter *f, igi_real *p, size_t ld);

/*
 * igi_filter_get_transition -- the transition matrix Phi accumulated since
 * the last time update (or init), in report units: n x n, row-major,
 * leading dimension ld >= n, Phi_report(i, j) = Phi(i, j) scale_j /
 * scale_i.  It is the Phi the next igi_filter_time_update applies (x <- Phi
 * x); read it before that call, since the time update resets it to the
 * identity.  For covariance (sensitivity) analyses and tests.
 * Returns IGI_OK; IGI_ERR_NULL; IGI_ERR_ORDER (not initialized);
 * IGI_ERR_DIMENSION (ld < n); IGI_ERR_NUMERIC (an entry in report units not
 * finite: a struct overwritten since, the filter's own steps keep Phi
 * finite).  phi untouched on error.
 */
igi_status igi_filter_get_transition(const igi_filter *f, igi_real *phi, size_t ld);

/*
 * igi_filter_get_process_noise -- the diagonal process noise Q of the last
 * time update (the CIRIS Q of docs/filter.md, q_last of igi_filter_raw) in
 * report units, Q_report(i) = Q(i) / scale_i^2; q[i] = 0 for i >= n and
 * for every state before the first time update.
 * Returns IGI_OK; IGI_ERR_NULL; IGI_ERR_ORDER (not initialized);
 * IGI_ERR_NUMERIC (an entry not finite: a struct overwritten since).
 * q untouched on error.
 */
igi_status igi_filter_get_process_noise(const igi_filter *f, igi_real q[IGI_FILTER_MAX_STATES]);

/*
 * igi_filter_get_raw -- copy the scaled state, U-D factors, scales and the
 * last cycle's Q (internal units).
 * Returns IGI_OK; IGI_ERR_NULL; IGI_ERR_ORDER.
 */
igi_status igi_filter_get_raw(const igi_filter *f, igi_filter_raw *raw);

/* ---- Raw measurements and closed-loop feedback (docs/feedback.md) ------- */

/*
 * igi_filter_pseudorange_raw -- process one raw pseudo-range pr_ft (range
 * plus receiver clock offset, ft) for the satellite at sat_ecef_ft at time
 * t_us.  z = pr_ft - igi_gps_predict_range(f's INS state) is formed in
 * igi_wide (no cancellation of the two ~7e7-ft numbers in float), then
 * processed as igi_filter_pseudorange (gate, envelope, update; out as
 * there).  Nothing changed on any error.
 * Pre: initialized; no INS step pending; t_us the filter's current time;
 * |pr_ft| <= IGI_GPS_MAX_ABS_PR_FT, |sat| <= IGI_GPS_MAX_SAT_RADIUS_FT.
 * Returns IGI_OK; IGI_ERR_NULL; IGI_ERR_ORDER (not initialized, or an INS
 * step pending); IGI_ERR_TIME (t_us not the filter's time);
 * IGI_ERR_NONFINITE; IGI_ERR_RANGE (pr_ft or the satellite beyond its
 * bound, or as igi_filter_pseudorange); IGI_ERR_GEOMETRY;
 * IGI_ERR_ENVELOPE; IGI_ERR_NOT_POSDEF; IGI_ERR_NUMERIC (as
 * igi_filter_pseudorange).
 */
igi_status igi_filter_pseudorange_raw(igi_filter *f, int64_t t_us,
                                      const igi_wide sat_ecef_ft[3], igi_wide pr_ft,
                                      igi_meas_result *out);

/*
 * igi_filter_range_rate_raw -- process one raw pseudo-range rate prr_fps
 * (range rate plus clock frequency offset, ft/s) for the satellite at
 * sat_ecef_ft moving at sat_vel_ecef_fps (ECEF frame) at time t_us:
 * z = prr_fps - igi_gps_predict_range_rate(f's INS state) in igi_wide, then
 * as igi_filter_range_rate.  Nothing changed on any error.
 * Pre: as igi_filter_pseudorange_raw; |prr_fps| <= IGI_GPS_MAX_ABS_PRR_FPS,
 * |sat_vel| <= IGI_GPS_MAX_SAT_SPEED_FPS.
 * Returns as igi_filter_pseudorange_raw.
 */
igi_status igi_filter_range_rate_raw(igi_filter *f, int64_t t_us,
                                     const igi_wide sat_ecef_ft[3],
                                     const igi_wide sat_vel_ecef_fps[3], igi_wide prr_fps,
                                     igi_meas_result *out);

/* Feedback groups (igi_filter_feedback). */
#define IGI_FB_POSITION  0x01u  /* lat, lon, alt */
#define IGI_FB_VELOCITY  0x02u  /* v east, north, up */
#define IGI_FB_ATTITUDE  0x04u  /* eps_e, eps_n, eps_z */
#define IGI_FB_CLOCK     0x08u  /* dtu, dtru */
#define IGI_FB_ALTIMETER 0x10u  /* the design's altimeter states (D: e_po, e_hsf;
                                   D's c_sp, ab_x, ab_y are never fed back) */
#define IGI_FB_ALL       0x1Fu

/* The corrections handed out by igi_filter_feedback: the estimates
 * (INS-indicated minus true, report units) of the groups fed back, 0 for
 * the others.  The caller SUBTRACTS each from its own quantity. */
typedef struct igi_feedback {
    uint32_t groups;       /* the groups fed back (the call's argument)       */
    igi_real dlat_rad;     /* POSITION: from the INS latitude                 */
    igi_real dlon_rad;     /*           from the INS longitude                */
    igi_real dalt_ft;      /*           from the INS altitude                 */
    igi_real dve_fps;      /* VELOCITY: from the INS east velocity            */
    igi_real dvn_fps;      /*           north                                 */
    igi_real dvz_fps;      /*           up                                    */
    igi_real eps_e_rad;    /* ATTITUDE: platform tilt about east, north, up:  */
    igi_real eps_n_rad;    /*   rotate the INS attitude back by these small   */
    igi_real eps_z_rad;    /*   angles (docs/feedback.md)                     */
    igi_real dtu_ft;       /* CLOCK: from the receiver clock phase (ft)       */
    igi_real dtru_fps;     /*        and frequency (ft/s)                     */
    igi_real e_po_ft;      /* ALTIMETER, designs A, D: baro bias              */
    igi_real e_hsf;        /*        A, D: baro scale factor (-)              */
    igi_real e_bh_ft;      /*        B: baro bias                             */
    igi_real e_seff;       /*        C: effective scale factor (-)            */
} igi_feedback;

/*
 * igi_filter_feedback -- closed-loop reset (docs/feedback.md): hand out in
 * *fb the estimates of the chosen groups, zero those states of x, and move
 * f's own INS state (the latest and the one at the time of x) by the same
 * position and velocity correction, so that later predictions and F use
 * the corrected INS.  The U-D factors are unchanged: shifting the INS and
 * the estimate by the same deterministic amount leaves the estimation
 * error, hence its covariance, as it was.  The gyro drifts and daz are not
 * fed back [choice], nor D's ab_x, ab_y (the INS takes no accelerometer
 * compensation) nor its c_sp (the host applies no airspeed correction to
 * the altimeter).  groups = 0 hands out zeros and changes nothing.
 * Pre: initialized; no INS step pending (call after the cycle's
 * measurements); groups within IGI_FB_ALL.
 * Returns IGI_OK; IGI_ERR_NULL (f, fb); IGI_ERR_ORDER (not initialized, or
 * an INS step pending); IGI_ERR_RANGE (a bit outside IGI_FB_ALL, or the
 * corrected INS state outside the navigation input ranges).  Nothing
 * changed on any error (fb included).
 */
igi_status igi_filter_feedback(igi_filter *f, uint32_t groups, igi_feedback *fb);

#endif /* IGI_FILTER_H */
