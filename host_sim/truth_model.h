/*
 * truth_model.h -- the 54-state INS / altimeter / clock error model of
 * AFAL-TR-77-208 Section 2.1 (Tables 2-1 to 2-5), propagated along the
 * true trajectory as a seeded sample path.
 *
 * Model (docs/truth_model.md has the full statement):
 *   x' = F(t) x + w, F from Tables 2-2a..e as docs/spec/truth_model.md reads them,
 *   evaluated on each trajectory sample; the error sources' own dynamics
 *   (constant, random walk, Markov in time or distance) and noise come
 *   from their sim_source; the couplings from Table 2-2.
 * Conventions:
 *   - navigation errors are INS-indicated minus true (dlon, dlat, dh,
 *     dve, dvn, dvz); eps is the platform attitude error (E, N, Up), with
 *     dv' = f x eps + df + dg (Table 2-2a rows 4-6);
 *   - gyro states enter eps' with a + sign; the misalignment columns are
 *     exactly Table 2-2c's (XGy: +Omega_z, XGz: -w_y, YGx: -Omega_z,
 *     YGz: +w_x, ZGx: +w_y, ZGy: -w_x), i.e. a misalignment angle theta
 *     rotates the gyro input axis by -theta about the named axis;
 *   - accelerometer misalignments follow the right-hand rule (Eq. 2-5,
 *     Table 2-2d): dfx = ABx + ASFx fx - XAy fz + XAz fy, etc.;
 *   - platform axes x, y are the E, N axes rotated by the wander angle
 *     alpha counter-clockwise (fx = c fe + s fn, fy = -s fe + c fn);
 *     platform-axis specific force and rate are derived here from
 *     fsp_enu_fps2, v_enu_fps, lat and wander (fsp_plat_fps2 and
 *     w_plat_rps of the sample are not read).
 * Discretization: one step per trajectory interval; the navigation block
 * (states 1-9, 11) by classical RK4 with F linear in time between the two
 * samples; the error sources by their exact scalar discretization (with
 * noise; the mid-step value RK4 needs is the conditional mean given both
 * ends, exact without noise); the clock couplings by Simpson's rule (exact
 * for the constant aging).  Error bound: docs/truth_model.md (6.6e-12 of
 * each state's range at 10 Hz on a maneuvering segment, noise-free).
 * Random draws: truth_init draws the drawn x0 in state order; each step
 * draws the random-walk sources (and the clock phase) in state order,
 * then the Markov sources in state order.  Same seed, same samples: the
 * same history bit for bit.
 *
 * Status codes: TRUTH_OK 0; TRUTH_ERR_ARG -1 (NULL, non-finite, invalid
 * source description); TRUTH_ERR_TIME -2 (step not starting at the
 * model's time, or non-positive step).  On error nothing is changed.
 */
#ifndef IGI_SIM_TRUTH_MODEL_H
#define IGI_SIM_TRUTH_MODEL_H

#include <stdint.h>

#include "rng.h"
#include "sim_types.h"

#define TRUTH_OK 0
#define TRUTH_ERR_ARG (-1)
#define TRUTH_ERR_TIME (-2)

/* Number of variable nonzero entries of F in the navigation rows, and of
 * those with a navigation-state column. */
#define TRUTH_NNZ_NAV 113
#define TRUTH_NNZ_NN 43

typedef struct truth_params {
    double k1_ps;        /* baro loop gains (Section 2.2): 3.0e-2 /s */
    double k2_ps2;       /* 3.0e-4 /s^2 */
    double k3_ps3;       /* 1.0e-6 /s^3 */
    double g_fps2;       /* g of F63 (2g/R) and of Eq. 2-18 */
    double r_ft;         /* R of Tables 2-2, 2-3 */
    double omega_rps;    /* earth rate Omega */
    int loop_gains_on;   /* 0: k1 = k2 = k3 = 0 (unaided vertical channel) */
    int derive_nav_x0;   /* 1: dlat, dlon, dh, dahat at t0 from Eqs. 2-15..2-18
                            (dh(0) = dhb(0) of Eq. 2-6, = Eq. 2-17 at vz = 0) */
    int noise_on;        /* 0: noise-free propagation (tests, golden vectors) */
} truth_params;

/* Components of the baro altimeter error, Eq. 2-6 (ft). */
typedef struct truth_baro_parts {
    double e_po_ft;      /* state 47 */
    double temp_ft;      /* h * e_hsf (Eq. 2-10) */
    double sp_ft;        /* c_sp * v^2 (Eq. 2-12) */
    double lag_ft;       /* -tau_b * vz */
    double total_ft;     /* dhb */
} truth_baro_parts;

typedef struct truth_model {
    truth_params p;
    sim_source src[TS_COUNT];
    double x[TS_COUNT];
    double t_s;
    sim_rng rng;
    /* cache: F coefficients and source forcing at the last sample */
    int cache_valid;
    sim_traj_sample cache_sample;
    double coef[2][TRUTH_NNZ_NAV];      /* double buffer: [cur] is the last sample's */
    double ucache[2][10];               /* source forcing, navigation rows (compact) */
    int cur;
    /* sparsity pattern of the navigation rows: entries [0, n_nn) have a
     * navigation-state column, [n_nn, TRUTH_NNZ_NAV) a source column */
    unsigned char pat_row[TRUTH_NNZ_NAV];
    unsigned char pat_col[TRUTH_NNZ_NAV];
    int n_nn;
    /* sources with their own motion: prescribed, Markov, random walk */
    unsigned char tab_idx[TS_COUNT], mk_idx[TS_COUNT], rw_idx[TS_COUNT];
    int n_tab, n_mk, n_rw;
    unsigned char mv_entry[TRUTH_NNZ_NAV];  /* source-column entries of moving sources */
    unsigned char mv_nrow[TRUTH_NNZ_NAV];   /* their rows in the compact navigation vector */
    int n_mv;
    unsigned char mv_src[TS_COUNT];         /* the distinct columns of those entries */
    int n_mv_src;
    int n_noise;                            /* N(0,1) draws per step (0 when noise is off) */
    size_t tab_lo[TS_COUNT];                /* per table source: interval of the last lookup */
} truth_model;

/* LN-15 gains, g = SIM_G_FPS2, R = SIM_R_SPHERE_FT, Omega = SIM_OMEGA_E,
 * loop gains on, derived initial navigation errors, noise on. */
void truth_default_params(truth_params *p);

/* Table 2-5 / Section 2.5 sources in the report's units, with the signs of
 * docs/spec/truth_model.md section 5 (XAy = -30", YAx = +30") and these choices (documented in
 * docs/truth_model.md): XAz = +180", YAz = -180" (Section 2.5's remark on
 * Figure 2-9 with eps_z(0) = +5e-4 rad), ZAx = +30", ZAy = -30",
 * gyro misalignments XGy +40", XGz -40", YGx -40", YGz +40", ZGx +40",
 * ZGy -40" (each pair of instruments non-orthogonal).  Navigation states:
 * eps_e = -1', eps_n = +1', eps_z = +5e-4 rad, dve = dvn = 5, dvz = 0.1;
 * dlat, dlon, dh, dahat are left at 0 (derived by truth_init). */
void truth_default_sources(sim_source src[TS_COUNT]);

/* Initialize: copy the sources and parameters, seed the generator, set
 * x(t0) from the sources (x0; drawn N(0, sigma0^2) in state order when
 * draw_x0; the table value at t0 when prescribed), then, if
 * p->derive_nav_x0, dlat = -eps_e, dlon = eps_n / cos L (Eqs. 2-15, 2-16),
 * dh = dhb(t0) (Eq. 2-6/2-17), dahat = ABz + ASFz g + dgz + (2g/R) dh
 * (Eq. 2-18).  s0 is the trajectory sample at t0.
 * Source rules: x' = 0 (SRC_CONSTANT), white noise of density q_density
 * (SRC_RANDOM_WALK; also SRC_DYNAMIC when q_density > 0, e.g. the clock
 * phase on top of its Table 2-2e couplings), -beta x + noise with N =
 * 2 beta sigma^2 (SRC_MARKOV_TIME; SRC_MARKOV_DIST with beta = speed / d);
 * a table (table_len > 0) replaces the rule.  Navigation states take only
 * x0 / draw_x0 from their entries.
 * Returns TRUTH_OK or TRUTH_ERR_ARG (NULL, non-finite, a table on a
 * navigation state or with non-increasing times or > SIM_MAX_TABLE points,
 * negative sigma/q/beta, non-positive correlation distance, unknown model). */
int truth_init(truth_model *tm, const sim_source src[TS_COUNT], const truth_params *p,
               const sim_traj_sample *s0, uint64_t seed);

/* Initialize with an explicit initial state x0[TS_COUNT] (e.g. from
 * scenario_initial_state()): no drawing, no Section 2.5 derivation; the
 * seed drives the process noise only.  Prescribed sources still take their
 * table value at t0.  Returns TRUTH_OK or TRUTH_ERR_ARG (as truth_init, or
 * a non-finite x0). */
int truth_init_state(truth_model *tm, const sim_source src[TS_COUNT], const truth_params *p,
                     const sim_traj_sample *s0, uint64_t seed, const double x0[TS_COUNT]);

/* Propagate from sample `from` (whose time must equal the model's time to
 * 1e-9 s relative) to sample `to` (later).  Returns TRUTH_OK,
 * TRUTH_ERR_ARG (NULL, non-finite sample) or TRUTH_ERR_TIME. */
int truth_step(truth_model *tm, const sim_traj_sample *from, const sim_traj_sample *to);

/* The step from sample `from` to sample `to` (later) as the linear map
 * truth_step applies (docs/truth_model.md, "Linear form for the covariance
 * analysis"): x_to = Phi x_from + Gamma w + u, w the step's tm->n_noise
 * N(0,1) draws in truth_step's order (random walks, then Markov sources,
 * each in state order), u the prescribed (table) sources' contribution.
 * phi (TS_COUNT x TS_COUNT) is row-major (phi[i * TS_COUNT + j] =
 * dx_to_i / dx_from_j); gamma (TS_COUNT rows) is row-major with leading
 * dimension ld_gamma >= tm->n_noise (columns
 * 0..n_noise-1 written; may be NULL when n_noise is 0).  Computed by the
 * step's own functions, one input column at a time; Phi x + Gamma w + u
 * equals truth_step's result to rounding (measured: 1.7e-15 of the sum of
 * the terms' magnitudes, docs/truth_model.md section 10).
 * Reads the model's sources and parameters only: its state, time,
 * generator and cache are not used or changed (only a table's lookup hint,
 * which no value depends on).  Returns TRUTH_OK, TRUTH_ERR_ARG (NULL,
 * ld_gamma too small, non-finite sample) or TRUTH_ERR_TIME (to not after
 * from). */
int truth_step_linear(truth_model *tm, const sim_traj_sample *from, const sim_traj_sample *to,
                      double *phi, double *gamma, size_t ld_gamma,
                      double u[TS_COUNT]);

/* The state vector (TS_COUNT values, enum sim_truth_state order) and time. */
const double *truth_state(const truth_model *tm);
double truth_time(const truth_model *tm);

/* Total baro error dhb (Eq. 2-6) for the current states at the true
 * sample s; parts may be NULL. */
double truth_baro_error(const truth_model *tm, const sim_traj_sample *s,
                        truth_baro_parts *parts);

/* Dense fundamental matrix F (row-major, F[i*TS_COUNT + j] = dx_i'/dx_j)
 * for sample s: Tables 2-2a..e plus the sources' own dynamics (Markov
 * diagonals).  Returns TRUTH_OK or TRUTH_ERR_ARG. */
int truth_fill_F(const truth_params *p, const sim_source src[TS_COUNT],
                 const sim_traj_sample *s, double F[TS_COUNT * TS_COUNT]);

/* The start condition of Section 2.5: latitude, altitude, speed and vertical
 * speed of the first trajectory sample. */
typedef struct truth_start {
    double lat_rad;
    double alt_ft;
    double speed_fps;
    double vz_fps;
} truth_start;

/* Which of Eqs. 2-15..2-18 truth_section_2_5() applies (bits, or-ed). */
#define TRUTH_EQ_2_15 1u   /* dlat(0)   = -eps_e(0) */
#define TRUTH_EQ_2_16 2u   /* dlon(0)   =  eps_n(0) / cos L */
#define TRUTH_EQ_2_17 4u   /* dh(0)     =  dhb(0) = e_po + e_hsf h + c_sp v^2 - tau_b v_z */
#define TRUTH_EQ_2_18 8u   /* da_hat(0) =  ABz + ASFz g + dgz + (2g/R) dh(0) */
#define TRUTH_EQ_ALL 15u

/* The one implementation of Section 2.5: overwrite the navigation states
 * the bits of eqs name, in dependency order (2-15, 2-16, 2-17, then 2-18
 * with the dh(0) in x), from the other states of x.  Eq. 2-17 is taken as
 * dh(0) = dhb(0) of Eq. 2-6, the report's premise ("the closed loop altitude
 * error is equal to the baro-altimeter error"): its -tau_b v_z term is 0 at
 * the report's level start, where the printed Eq. 2-17 omits it.
 * Returns TRUTH_OK or TRUTH_ERR_ARG (NULL x or s0, eqs outside TRUTH_EQ_ALL). */
int truth_section_2_5(double x[TS_COUNT], const truth_start *s0, double g_fps2, double r_ft,
                      unsigned eqs);

/* The largest magnitude each state truth_section_2_5() derives can take when
 * every other state is bounded by b[i] >= 0 (each term at its largest,
 * summed): b[TS_DLON], b[TS_DH], b[TS_DAHAT] (and b[TS_DLAT] = b[TS_EPS_E])
 * are overwritten as truth_section_2_5() would, Eq. 2-18 using b[TS_DH].
 * Returns TRUTH_OK or TRUTH_ERR_ARG (as truth_section_2_5). */
int truth_section_2_5_bound(double b[TS_COUNT], const truth_start *s0, double g_fps2,
                            double r_ft, unsigned eqs);

/* Value of source i at time t_s from its prescribed table (linear
 * interpolation, held constant outside the table).  table_len must be > 0. */
double truth_table_value(const sim_source *src, double t_s);

#endif /* IGI_SIM_TRUTH_MODEL_H */
