/*
 * igi_internal.h -- declarations shared by the filter's source files
 * (filter_*.c, alt_*.c, gps_meas.c, nav_trig.c).  Not public.
 */
#ifndef IGI_INTERNAL_H
#define IGI_INTERNAL_H

#include <stdbool.h>

#include "igi/filter.h"

#define IGI_FILTER_MAGIC 0x49474946u /* "IGIF" */
#define IGI_NS IGI_FILTER_MAX_STATES  /* leading dimension of the matrices */
/* The design block after the common states: A 2, B 1, C 1, D 5. */
#define IGI_MAX_ALT_STATES 5
/* The state counts as size_t: index arithmetic and comparisons in one
 * essential type (MISRA C:2012 Rule 10.4, docs/misra.md). */
#define IGI_N_MAX ((size_t)IGI_FILTER_MAX_STATES)
#define IGI_N_COMMON ((size_t)IGI_FILTER_COMMON_STATES)
#define IGI_N_ALT ((size_t)IGI_MAX_ALT_STATES)

/* Size relations the storage relies on. */
#if IGI_FILTER_MAX_STATES > IGI_MAX_STATES
#error "IGI_FILTER_MAX_STATES exceeds the U-D kernels' IGI_MAX_STATES"
#endif
#if IGI_MAX_NOISE < IGI_FILTER_MAX_STATES
#error "IGI_MAX_NOISE < IGI_FILTER_MAX_STATES: Thornton cannot take one noise per state"
#endif
#if IGI_FILTER_COMMON_STATES + IGI_MAX_ALT_STATES != IGI_FILTER_MAX_STATES
#error "IGI_FILTER_COMMON_STATES + IGI_MAX_ALT_STATES != IGI_FILTER_MAX_STATES"
#endif
#if IGI_FILTER_MAX_STATES > 255
#error "row spans are held in unsigned char"
#endif
/* Compile-time checks on enum values (#if cannot see enumerators): the
 * array size is -1, an error, when the condition fails. */
#define IGI_STATIC_ASSERT(name, cond) typedef char igi_static_assert_##name[(cond) ? 1 : -1]
/* IGI_ST_DVE + k, k = 0..2, is the velocity state of axis k (E, N, U). */
IGI_STATIC_ASSERT(vel_states_contiguous,
                  IGI_ST_DVN == IGI_ST_DVE + 1 && IGI_ST_DVZ == IGI_ST_DVE + 2);
IGI_STATIC_ASSERT(alt_states_follow_common,
                  IGI_ST_ALT0 == IGI_FILTER_COMMON_STATES && IGI_ST_ALT1 == IGI_ST_ALT0 + 1);
IGI_STATIC_ASSERT(design_states_contiguous,
                  IGI_ST_ALT2 == IGI_ST_ALT1 + 1 && IGI_ST_ALT3 == IGI_ST_ALT2 + 1
                  && IGI_ST_ALT4 == IGI_ST_ALT3 + 1
                  && IGI_ST_ALT4 + 1 == IGI_FILTER_MAX_STATES);
/* D's altimeter block is A's two states then c_sp (e_po, e_hsf, c_sp: the
 * feedback, the baro gradient and the readouts rely on it), its
 * accelerometer states the last two (n > IGI_ST_D_ABY only for D). */
IGI_STATIC_ASSERT(design_d_layout,
                  IGI_ST_D_EPO == IGI_ST_A_EPO && IGI_ST_D_EHSF == IGI_ST_A_EHSF
                  && IGI_ST_D_CSP == IGI_ST_ALT2
                  && IGI_ST_D_ABX == IGI_ST_ALT3 && IGI_ST_D_ABY == IGI_ST_ALT4
                  && IGI_ST_D_ABY + 1 == IGI_FILTER_MAX_STATES);
/* Position of an altimeter state within the igi_alt_* arrays. */
#define IGI_ALT_IDX(state) ((size_t)(state) - (size_t)IGI_ST_ALT0)

/* ---- nav_trig.c: polynomial trig, identical on host and target -------- */

/* Largest |x| igi_trig_sincos accepts (covers latitude, longitude, wander). */
#define IGI_TRIG_MAX_ARG IGI_R(8.0)

/*
 * igi_trig_sincos -- sin and cos of x (rad) from IEEE +,-,*,/ only (Cody-Waite
 * reduction by pi/2, Taylor polynomials on [-pi/4, pi/4]).
 * Returns IGI_OK; IGI_ERR_NULL; IGI_ERR_NONFINITE; IGI_ERR_RANGE (|x| > 8).
 */
igi_status igi_trig_sincos(igi_real x_rad, igi_real *sin_x, igi_real *cos_x);

/* ---- design-specific states (alt_a.c, alt_b.c, alt_c.c, alt_d.c) ------- */

/* One filter cycle's CIRIS inputs (accumulated by filter_accum.c). */
typedef struct igi_cycle {
    igi_real dt_s;        /* cycle length                                   */
    igi_real speed_fps;   /* |v| of the INS at the end of the cycle         */
    igi_real dvh_fps;     /* |(sum dv_e, sum dv_n)| over the cycle          */
    igi_real alt_ft;      /* INS altitude at the end of the cycle           */
    igi_real dalt_ft;     /* INS altitude change over the cycle             */
    igi_real dfz_fps2;    /* change of the cycle's mean specific force (up)
                             from the previous cycle's; 0 at the first     */
    igi_real dfh_fps2;    /* norm of that change's east, north part; 0 at
                             the first                                      */
} igi_cycle;

/* The altimeter states' entries of F, at one nav state (report units). */
typedef struct igi_alt_terms {
    size_t n_alt;                       /* 2 (A), 1 (B, C), 5 (D)            */
    igi_real dhb[IGI_MAX_ALT_STATES];   /* d(delta h_b)/d(state), ft per unit */
    igi_real self_ps[IGI_MAX_ALT_STATES]; /* d(state')/d(state), 1/s        */
} igi_alt_terms;

/* Per design: altimeter state count, scales and names, default initial
 * sigmas, F terms at altitude alt_ft and speed speed_fps, cycle Q (report
 * units).  All return IGI_OK (inputs validated by the caller). */
igi_status igi_alt_a_info(size_t *n_alt, igi_real scale[IGI_MAX_ALT_STATES],
                          const char *name[IGI_MAX_ALT_STATES]);
igi_status igi_alt_a_defaults(igi_filter_config *cfg);
igi_status igi_alt_a_terms(const igi_filter_config *cfg, igi_real alt_ft,
                           igi_real speed_fps, igi_alt_terms *t);
igi_status igi_alt_a_q(const igi_filter_config *cfg, const igi_cycle *c,
                       igi_real q[IGI_MAX_ALT_STATES]);

igi_status igi_alt_b_info(size_t *n_alt, igi_real scale[IGI_MAX_ALT_STATES],
                          const char *name[IGI_MAX_ALT_STATES]);
igi_status igi_alt_b_defaults(igi_filter_config *cfg);
igi_status igi_alt_b_terms(const igi_filter_config *cfg, igi_real alt_ft,
                           igi_real speed_fps, igi_alt_terms *t);
igi_status igi_alt_b_q(const igi_filter_config *cfg, const igi_cycle *c,
                       igi_real q[IGI_MAX_ALT_STATES]);

igi_status igi_alt_c_info(size_t *n_alt, igi_real scale[IGI_MAX_ALT_STATES],
                          const char *name[IGI_MAX_ALT_STATES]);
igi_status igi_alt_c_defaults(igi_filter_config *cfg);
igi_status igi_alt_c_terms(const igi_filter_config *cfg, igi_real alt_ft,
                           igi_real speed_fps, igi_alt_terms *t);
igi_status igi_alt_c_q(const igi_filter_config *cfg, const igi_cycle *c,
                       igi_real q[IGI_MAX_ALT_STATES]);

igi_status igi_alt_d_info(size_t *n_alt, igi_real scale[IGI_MAX_ALT_STATES],
                          const char *name[IGI_MAX_ALT_STATES]);
igi_status igi_alt_d_terms(const igi_filter_config *cfg, igi_real alt_ft,
                           igi_real speed_fps, igi_alt_terms *t);
igi_status igi_alt_d_q(const igi_filter_config *cfg, const igi_cycle *c,
                       igi_real q[IGI_MAX_ALT_STATES]);

/* ---- filter_model.c: common model, dispatch to the design -------------- */

/* Altimeter info/terms/Q of cfg->design (IGI_ERR_DESIGN if unknown). */
igi_status igi_model_alt_info(igi_design design, size_t *n_alt,
                              igi_real scale[IGI_MAX_ALT_STATES],
                              const char *name[IGI_MAX_ALT_STATES]);
igi_status igi_model_alt_terms(const igi_filter_config *cfg, igi_real alt_ft,
                               igi_real speed_fps, igi_alt_terms *t);

/* State envelope of a design in internal units (igi/filter.h's bounds
 * times the scales; 0 beyond the design).  Returns IGI_OK; IGI_ERR_DESIGN. */
igi_status igi_model_envelope(igi_design design, igi_real env[IGI_FILTER_MAX_STATES]);

/* 1 if |x[i]| <= the envelope for every state i < f->n (x internal units;
 * NaN and inf fail), else 0. */
int igi__in_envelope(const igi_filter *f, const igi_real x[IGI_FILTER_MAX_STATES]);

/* Internal scale of every state of a design (x_internal = scale x_report). */
igi_status igi_model_scales(igi_design design, size_t *n,
                            igi_real scale[IGI_FILTER_MAX_STATES]);

/*
 * igi_model_f_spans -- per row i < n of F, the columns [lo[i], hi[i]) that
 * can be nonzero (lo = hi = 0 for an always-zero row).  External although
 * only filter_model.c calls it: out of line it costs fewer instructions per
 * INS step on the M4F than inlined (docs/misra.md, Rule 8.7).
 * Returns IGI_OK; IGI_ERR_DIMENSION (n not 15..20).
 */
igi_status igi_model_f_spans(size_t n, unsigned char lo[IGI_NS], unsigned char hi[IGI_NS]);

/*
 * igi_model_build_fdt -- F dt in internal units (S F S^-1 dt, each entry
 * rounded as (v s_i / s_j) dt) by the structure of Phi (igi_filter): in
 * core[r] the core rows (r < 9 the navigation states, IGI_PHI_ROW_DAZ daz),
 * diag[i] = F_ii dt of TRU and the altimeter states, *tu_tru = F(tu, tru)
 * dt.  Only F's pattern is written: per core row the columns of
 * Tables 2-2a..c and Eq. 3-6 (the altimeter columns of a state the design
 * lacks as zeros), diag at TRU, IGI_ST_ALT0, IGI_ST_ALT1 (zero when the
 * design lacks it); the rest of core is left as it was (the scratch is
 * shared).  The common states' scales are igi_model_scales's (their
 * ratios are folded at compile time), scale[] gives the altimeter states'.
 * Returns IGI_OK; IGI_ERR_DIMENSION (n not 15..20); igi_trig_sincos's
 * codes (lat, wander); IGI_ERR_DESIGN.
 */
igi_status igi_model_build_fdt(const igi_filter_config *cfg, size_t n,
                               const igi_real scale[IGI_FILTER_MAX_STATES],
                               igi_real dt_s, igi_real lat_rad, igi_real alt_ft,
                               const igi_real v_enu_fps[3],
                               const igi_real fsp_enu_fps2[3],
                               igi_real wander_rad,
                               igi_real core[IGI_FILTER_PHI_CORE_ROWS][IGI_FILTER_MAX_STATES],
                               igi_real diag[IGI_FILTER_MAX_STATES], igi_real *tu_tru);

/*
 * igi_model_build_f -- F in internal units (S F S^-1) in f_s (leading
 * dimension IGI_NS), from the INS state (lat, alt, v_enu, wander) and the
 * mean specific force fsp_enu (ft/s^2) of the step: igi_model_build_fdt
 * with dt = 1, laid out densely (for tests and tools).  Only row i's span
 * [lo[i], hi[i]) (igi_model_f_spans, returned in lo, hi) is written: every
 * other entry of F is zero and f_s there is left as it was.
 * Returns igi_model_f_spans's and igi_model_build_fdt's codes.
 */
igi_status igi_model_build_f(const igi_filter_config *cfg, size_t n,
                             const igi_real scale[IGI_FILTER_MAX_STATES],
                             igi_real lat_rad, igi_real alt_ft,
                             const igi_real v_enu_fps[3],
                             const igi_real fsp_enu_fps2[3],
                             igi_real wander_rad,
                             igi_real f_s[IGI_NS][IGI_NS],
                             unsigned char lo[IGI_NS], unsigned char hi[IGI_NS]);

/*
 * igi_model_q -- diagonal process noise of one cycle (Eqs. 3-1, 3-2, 3-3,
 * 3-7, gyro random walks, the design's altimeter Q), internal units.
 */
igi_status igi_model_q(const igi_filter_config *cfg, size_t n,
                       const igi_real scale[IGI_FILTER_MAX_STATES],
                       const igi_cycle *c, igi_real q_s[IGI_FILTER_MAX_STATES]);

/* ---- gps_meas.c: measurement gradients and predictions ----------------- */
/* Declared in gps_internal.h (igi__meas_geo, igi__meas_pr_at, igi__meas_prr_at). */

/* ---- filter_*.c: helpers shared by the public entry points ------------- */

/* filter_check.c: 1 if v[0..n) are all finite, else 0. */
int igi__all_finite(const igi_real *v, size_t n);
/* filter_check.c: 1 if |v[k]| <= lim for k < 3 (v finite), else 0. */
int igi__within3(const igi_real v[3], igi_real lim);
/* filter_check.c: position, wander and velocity within igi/filter.h's
 * limits (the ranges of igi_filter_nav_check; values finite).
 * Returns IGI_OK; IGI_ERR_RANGE. */
igi_status igi__check_position(igi_real lat, igi_real lon, igi_real alt, igi_real wander,
                               const igi_real v_enu_fps[3]);
/* filter_check.c: write the fault (if asked for) and return st. */
igi_status igi__fault(igi_config_fault *fault, igi_status st, const char *field,
                      const char *reason, igi_real value, igi_real limit);
/* filter_check.c: a quiet NaN (a fault's value or limit when there is none). */
/* The three field-by-field checks without the signature test, for the
 * library's own calls (igi/filter.h documents them). */
igi_status igi__config_check(const igi_filter_config *cfg, igi_config_fault *fault);
igi_status igi__nav_check(const igi_nav_state *nav, igi_config_fault *fault);
/* igi__ins_check: fsp_out takes the quotients dv_enu_fps[k] / dt_s the
 * check computes, the step's mean specific force, complete when it returns
 * IGI_OK (the INS step divides only once; no NULL test: two instructions a
 * quotient on the M4F). */
igi_status igi__ins_check(const igi_filter_config *cfg, const igi_ins_sample *s,
                          igi_config_fault *fault, igi_real fsp_out[3]);

igi_real igi__not_a_number(void);

/* The reasons igi_config_fault gives (igi_filter_config_check,
 * igi_filter_nav_check, igi_filter_ins_check): a few generic texts, the
 * bound in fault->limit, so that the tables hold no text but the field
 * names (flash, docs/target.md).  Literals: the linker keeps one copy. */
#define IGI_WHY_NULL       "NULL pointer"
#define IGI_WHY_NONFINITE  "not finite"
#define IGI_WHY_NOTPOS     "not positive"
#define IGI_WHY_NEGATIVE   "negative"
#define IGI_WHY_BELOW      "below its lower bound"
#define IGI_WHY_ABOVE      "above its upper bound"
#define IGI_WHY_ENUM       "not one of its type's values"
#define IGI_WHY_RATE       "rate rule: too fast for max_dt_s"
#define IGI_WHY_LOOP       "vertical loop unstable (Routh-Hurwitz)"
#define IGI_WHY_ENV_HI     "above its state's envelope"
#define IGI_WHY_ENV_LO     "below its state's envelope floor"
#define IGI_WHY_VARIANCE   "variance not representable"
#define IGI_WHY_ABOVE_CYCLE "above max_cycle_s"
#define IGI_WHY_FSP        "dv/dt_s beyond IGI_FILTER_MAX_ABS_FSP_FPS2"
/* filter_check.c: f was set up by init.  Returns IGI_OK; IGI_ERR_ORDER. */
igi_status igi__filter_valid(const igi_filter *f);
/* filter_check.c: 1 if every D element of the packed factors ud (f->n
 * states, internal units) is at least IGI_REAL_MIN in the report's units,
 * so that both readouts can return its variance; else 0. */
int igi__variances_readable(const igi_filter *f, const igi_real *ud);

/* filter_config.c: the initial sigmas of c's design by state index (0
 * beyond the design).  Returns IGI_OK; IGI_ERR_DESIGN (sigma0 all 0). */
igi_status igi__sigma0(const igi_filter_config *c, igi_real sigma0[IGI_FILTER_MAX_STATES]);

/* filter_meas.c: a measurement's time tag may be used now: no INS step
 * pending and t_us the filter's time (f->nav.t_us).  f must be valid
 * (igi__filter_valid).  Returns IGI_OK; IGI_ERR_ORDER (a step pending);
 * IGI_ERR_TIME (t_us not the filter's time). */
igi_status igi__meas_time_check(const igi_filter *f, int64_t t_us);
/* filter_meas.c: f valid and no INS step pending.  Returns IGI_OK;
 * IGI_ERR_NULL (f); IGI_ERR_ORDER. */
igi_status igi__meas_ready(const igi_filter *f);
/* filter_meas.c: one scalar measurement with gradient h_s (internal units,
 * nonzero only at the listed nz[0..n_nz), strictly increasing, each < f->n)
 * and prediction z_hat: residual bound max_resid, gate, Bierman, envelope,
 * counters, out; nothing changed on error (igi_filter_pseudorange's
 * statuses from IGI_ERR_NONFINITE on). */
igi_status igi__meas_process(igi_filter *f, const igi_real h_s[IGI_FILTER_MAX_STATES],
                             const unsigned char *nz, size_t n_nz,
                             igi_real z_hat, igi_real z, igi_real sigma_meas,
                             igi_real max_resid, igi_meas_result *out);
/* filter_meas.c: h in report units (0 past f->n) and z_hat, written only
 * when all are finite.  Returns IGI_OK; IGI_ERR_NONFINITE. */
igi_status igi__predict_out(const igi_filter *f, const igi_real h_s[IGI_FILTER_MAX_STATES],
                            igi_real z_hat, igi_real h_report[IGI_FILTER_MAX_STATES],
                            igi_real *z_hat_out);

/* Core row of Phi (igi_filter.phi_core) of IGI_ST_DAZ; core rows
 * 0 .. IGI_PHI_ROW_DAZ - 1 are the states of the same index. */
#define IGI_PHI_ROW_DAZ ((size_t)IGI_FILTER_PHI_CORE_ROWS - 1u)
IGI_STATIC_ASSERT(phi_core_rows_are_nav_states_and_daz,
                  IGI_FILTER_PHI_CORE_ROWS == IGI_ST_EPS_Z + 2);
/* The kernels on the structured Phi (filter_accum.c, filter_thornton.c,
 * filter_tu.c) take core row r < 9 as state r, from IGI_ST_DLON = 0 to
 * IGI_ST_EPS_Z = 8, and IGI_ST_DAZ as the row after them. */
IGI_STATIC_ASSERT(phi_core_rows_start_at_dlon_and_end_at_eps_z,
                  IGI_ST_DLON == 0 && IGI_ST_EPS_Z == 8);

/* filter_phi.c: 1 if state i < IGI_NS has a core row of Phi (its row in
 * *row), else 0. */
int igi__phi_core_row(size_t i, size_t *row);
/* filter_phi.c: Phi = I in the filter's structured storage. */
void igi__phi_identity(igi_filter *f);
/* filter_phi.c: the filter's structured Phi as a dense n x n matrix
 * (entries past n zero).  Not called by the library: the tests' view of
 * Phi (tests/filter/filter_test_util.h ft_phi_dense). */
void igi__phi_expand(const igi_filter *f, igi_real phi[IGI_NS][IGI_NS]);

/* filter_accum.c: starts a new cycle (Phi = I, sums zero, h0 = INS alt). */
void igi__cycle_reset(igi_filter *f);

#endif /* IGI_INTERNAL_H */
