/*
 * filter_test_util.h -- helpers shared by the filter suites: a default
 * navigation state, filter set-up, straight-flight INS samples, and the
 * WGS-84 geometry in double of the host's one geodesy module
 * (host_sim/geodesy.c, constants host_sim/sim_types.h), compiled here for
 * the target too: independent of the firmware's own trig and radii.
 */
#ifndef IGI_TEST_FILTER_UTIL_H
#define IGI_TEST_FILTER_UTIL_H

#include "igi/filter.h"
#include "sim_types.h"

#define FT_PI      SIM_PI
#define FT_DEG     SIM_DEG
#define FT_A_FT    SIM_WGS84_A_FT
#define FT_F       SIM_WGS84_F
#define FT_E2      (FT_F * (2.0 - FT_F))
#define FT_G       SIM_G_FPS2
#define FT_OMEGA   SIM_OMEGA_E
#define FT_NMI     6076.115
#define FT_DEG_HR  SIM_DEG_PER_HR             /* 1 deg/hr in rad/s */
#define FT_UG      SIM_UG_FPS2                /* 1 micro-g in ft/s^2 */

/* Tolerance factor: 1 in double, larger in float (relative rounding). */
#if IGI_REAL_IS_FLOAT
#define FT_REL 1.0e-5
#else
#define FT_REL 1.0e-12
#endif

/* Working storage shared by every filter of a suite (one call at a time). */
extern igi_filter_scratch ft_scratch;

/* The report's cruise: 42.5 N, 71 W, 23335 ft, 819 ft/s east, alpha 0. */
void ft_nav_default(igi_nav_state *nav);

/* Default config of design with linearization lin; init at nav. */
igi_status ft_init(igi_filter *f, igi_design design, igi_linearization lin,
                   const igi_nav_state *nav);

/* Straight and level INS step of dt_s from nav (updated in place). */
void ft_step_straight(igi_nav_state *nav, double dt_s, igi_ins_sample *s);

/* Feed n straight steps of dt_s and time-update once. */
igi_status ft_cycle_straight(igi_filter *f, igi_nav_state *nav, int n, double dt_s);

/* WGS-84 geodetic -> ECEF (ft), ENU axes in ECEF, radii, in double. */
void ft_ecef(double lat, double lon, double h, double r[3]);
void ft_enu_axes(double lat, double lon, double e[3], double n[3], double u[3]);
void ft_radii(double lat, double *rm, double *rn);

/* Satellite at azimuth az (from north, cw), elevation el and range rho_ft
 * from the point (lat, lon, h). */
void ft_sat_at(double lat, double lon, double h, double az, double el,
               double rho_ft, igi_real sat[3]);

/* Range |s - r(lat,lon,h)| and range rate u.(vs - C v_enu), double. */
double ft_range(const double s[3], double lat, double lon, double h);
double ft_range_rate(const double s[3], const double vs[3], double lat, double lon,
                     double h, const double v_enu[3]);

/* Deterministic N(0,1) samples (xorshift + sum of 12 uniforms). */
double ft_gauss(unsigned long *state);

/* "Untouched" checks of the error paths: outputs are pre-filled with a value
 * no call writes, and must still hold it after a refused call. */
/* The named initial-sigma field of state idx of c's design (the
 * igi_filter_config member sigma0_*), for tests that walk the states by
 * index; NULL beyond the design.  FT_SIGMA0(c, i) is that field. */
igi_real *ft_sigma0(const igi_filter_config *c, size_t idx);
#define FT_SIGMA0(c, i) (*ft_sigma0((c), (size_t)(i)))

/* The time tag a measurement on f must carry now: the filter's time. */
#define FT_NOW(f) ((f)->nav.t_us)

/* The filter's accumulated Phi as a dense matrix (its structured storage,
 * igi_filter.phi_core / phi_diag / phi_tu_tru, expanded). */
void ft_phi_dense(const igi_filter *f, igi_real phi[IGI_FILTER_MAX_STATES][IGI_FILTER_MAX_STATES]);
/* Phi's storage equal byte for byte in two filters. */
#define FT_ASSERT_PHI_EQUAL(a, b) do { \
        TEST_ASSERT_EQUAL_MEMORY((a).phi_core, (b).phi_core, sizeof (a).phi_core); \
        TEST_ASSERT_EQUAL_MEMORY((a).phi_diag, (b).phi_diag, sizeof (a).phi_diag); \
        TEST_ASSERT_EQUAL_MEMORY(&(a).phi_tu_tru, &(b).phi_tu_tru, sizeof (a).phi_tu_tru); \
    } while (0)

/* A NaN and an infinity in the build's precision, made at run time. */
igi_real ft_nan(void);
igi_real ft_inf(void);

#define FT_SENT IGI_R(-7.25e7)
void ft_fill_result(igi_meas_result *r);
void ft_assert_result_untouched(const igi_meas_result *r);
void ft_fill_reals(igi_real *v, size_t n);
void ft_assert_reals_untouched(const igi_real *v, size_t n);

#endif
