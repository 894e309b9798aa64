/*
 * cov_engine.h -- the covariance (sensitivity) analysis of a suboptimal
 * filter against the truth model (docs/covariance.md): the mean and the
 * covariance of the augmented state z = [x; x_hat] (x the truth error
 * state, x_hat the filter's estimate) propagated exactly, as a linear
 * system, with each error source's contribution carried on its own.
 *
 * The core knows no scenario: it takes matrices.
 *   truth step      x <- Phi x + Gamma xi + u,  x_hat held
 *   time update     x_hat <- Phi_f x_hat        (the filter's own P_f <-
 *                   Phi_f P_f Phi_f^T + Q_f: Q_f is the filter's model and
 *                   enters only P_f, never z)
 *   measurement     x_hat <- x_hat + K (H_t x + v - h x_hat), v ~ N(0, r),
 *                   K given (the firmware's) or the core's own P_f h^T /
 *                   (h P_f h^T + R)
 * The core holds the filter part as y = x_hat - T x, T the coordinate
 * matrix the caller sets (cov_core_set_T; 0 at the start, so y = x_hat):
 * with T the filter states' truth, y is the estimation error e itself,
 * propagated without the cancellation of var(x_hat) - ... + var(T x).
 * Sources: rank-one "column" sources (an initial value: z_0 = m_0 + sum_j
 * v_j d_j, d_j ~ N(0, 1), each v_j propagated as a vector) and "matrix"
 * sources (a driving noise, a measurement noise: C_s propagated as a
 * matrix, fed by its own noise columns).  The total covariance
 * C = sum_j v_j v_j^T + sum_s C_s is also propagated directly, so that the
 * sum can be checked.  A matrix source's truth rows that can be non-zero
 * (its noise's reach through Phi) are tracked, and the truth step works on
 * those rows only: a gyro's noise never reaches the clock.
 *
 * The driver (cov_run) flies a scenario: the trajectory and constellation
 * of mission_path_make, the satellites of igi-sim's selection, the nominal
 * firmware filter of each design on the noise-free nominal (INS = the true
 * path, every measurement equal to its prediction, so the estimate stays
 * 0) for Phi_f, Q_f, h, P^- and K, the truth's linear steps, H_t and T
 * (truth_linear.h, meas_linear.h, sources.h), the jamming windows, and for
 * design D the baro altitude measurement of every cycle (in jamming too:
 * the altimeter is not jammed) after the GPS ones, its truth row
 * ml_baro_row, its noise the budget's "baro noise"; per 5-s cycle it
 * reads the statistics of e = x_hat - T x.
 *
 * Return codes: COV_OK 0; COV_ERR_ARG -1 (NULL, a dimension 0 or too
 * large, an index out of range); COV_ERR_NOMEM -2; COV_ERR_NUMERIC -3 (the
 * core's innovation variance not positive, a filter group's covariance not
 * positive definite).  cov_run returns MIS_OK, MIS_ERR_SCENARIO (the
 * scenario cannot be flown, "FILE:LINE" message) or MIS_ERR_RUN.
 */
#ifndef IGI_SIM_COV_ENGINE_H
#define IGI_SIM_COV_ENGINE_H

#include <stddef.h>

#include "meas_linear.h"
#include "mission.h"
#include "scenario.h"
#include "sources.h"
#include "truth_linear.h"

#define COV_OK 0
#define COV_ERR_ARG (-1)
#define COV_ERR_NOMEM (-2)
#define COV_ERR_NUMERIC (-3)

/* The largest dimensions the core takes. */
#define COV_MAX_NX 64
#define COV_MAX_NF 32
#define COV_MAX_SOURCES 4096
#define COV_MAX_ROWS (COV_MAX_NF + COV_MAX_NX)

/* NEES groups of the filter states (as the campaign block's, camp_groups:
 * five for A, B, C, six for D). */
#define COV_MAX_GROUPS 6
/* The unaided INS's outputs: truth dlon, dlat, dh, dve, dvn, dvz. */
#define COV_N_NONE 6

/* The truth steps of one cycle, composed (design-independent): Dc = Phi_c
 * - I, uc, and each matrix source's noise covariance Qc_s (the last the
 * total) with its reached rows. */
typedef struct cov_acc {
    size_t nx, n_mat;
    size_t n_steps;         /* steps accumulated since the reset */
    double *dc;             /* [nx][nx] */
    double *uc;             /* [nx] */
    double *qc;             /* [n_mat + 1][nx][nx] */
    unsigned char *qact;    /* [n_mat + 1][nx] */
    double *tmp;            /* scratch [nx][nx] */
    double rowbuf_u[COV_MAX_NX];
    int *csr_start, *csr_col;   /* the step's Phi - I by rows */
    double *csr_val;
} cov_acc;

typedef struct cov_core {
    size_t nx, nf, nn;      /* truth states, filter states, nn = nx + nf */
    size_t n_col, n_mat;    /* column (rank-one) and matrix sources */
    double *mean;           /* [nn] */
    double *col;            /* [n_col][nn] */
    double *cmat;           /* [n_mat + 1][nn][nn]; the last is the total */
    unsigned char *active;  /* [n_mat + 1][nx]: truth rows that may be non-zero */
    double *pf;             /* [nf][nf]: the filter covariance the core propagates */
    double *w;              /* scratch [nx][nn] */
    double *rowbuf;         /* scratch [nn] */
    int *csr_start;         /* the step's Phi by rows: [nx + 1] */
    int *csr_col;           /* [nx * nx] */
    double *csr_val;        /* [nx * nx] */
    double *t;              /* [nf][nx]: the coordinate matrix T, y = x_hat - T x */
    double *b;              /* scratch [nf][nx]: the step's -T (Phi - I) */
    double *q;              /* scratch [nn][nf] */
    cov_acc own;            /* cov_core_truth_step's accumulation */
} cov_core;

/* Allocate a core.  COV_OK, COV_ERR_ARG (nx 1..COV_MAX_NX, nf
 * 1..COV_MAX_NF), COV_ERR_NOMEM (nothing to free then). */
int cov_core_init(cov_core *c, size_t nx, size_t nf, size_t n_col, size_t n_mat);
void cov_core_free(cov_core *c);

/* The start: x mean m0 [nx], x_hat = 0, column j = (M[:, j], 0) with M
 * [nx][ldm] (columns 0 .. n_col - 1), every matrix source 0, the total
 * M M^T, P_f = pf0 [nf][nf].  COV_OK or COV_ERR_ARG. */
int cov_core_start(cov_core *c, const double *m0, const double *M, size_t ldm,
                   const double *pf0);

/* Change the coordinates to T' [nf][ldt] (nf <= nx): y <- y + (T - T') x.
 * COV_OK or COV_ERR_ARG. */
int cov_core_set_T(cov_core *c, const double *T, size_t ldt);

/* The core's own filter covariance P_f [nf][nf]; the mean [nn]; column
 * source s [nn] (NULL beyond n_col). */
const double *cov_core_filter_cov(const cov_core *c);
const double *cov_core_mean(const cov_core *c);
const double *cov_core_column(const cov_core *c, size_t s);

/* A cycle's accumulation: cov_acc_init (COV_OK, COV_ERR_ARG, COV_ERR_NOMEM),
 * cov_acc_step (one truth step, arguments as cov_core_truth_step; COV_OK
 * or COV_ERR_ARG), cov_core_apply (the accumulated steps to a core of the
 * same nx and n_mat, before its next time update, measurement, change of T
 * or statistics; COV_OK or COV_ERR_ARG), cov_acc_reset (for the next cycle,
 * after every core took it), cov_acc_free.  One accumulation serves the
 * cores of several designs. */
int cov_acc_init(cov_acc *a, size_t nx, size_t n_mat);
int cov_acc_step(cov_acc *a, const double *phi, size_t ldp, const double *gamma, size_t ldg,
                 size_t n_noise, const int *noise_mat, const double *u);
int cov_core_apply(cov_core *c, const cov_acc *a);
void cov_acc_reset(cov_acc *a);
void cov_acc_free(cov_acc *a);

/* One truth step applied at once (an accumulation of one step): phi [nx][ldp], gamma [nx][ldg] with n_noise columns,
 * noise column j feeding matrix source noise_mat[j] (0 .. n_mat - 1),
 * u [nx].  COV_OK or COV_ERR_ARG. */
int cov_core_truth_step(cov_core *c, const double *phi, size_t ldp, const double *gamma,
                        size_t ldg, size_t n_noise, const int *noise_mat, const double *u);

/* The filter's time update: phi_f [nf][ldp], q_f [nf] (the filter's own
 * P_f only).  COV_OK or COV_ERR_ARG (also nf > nx). */
int cov_core_time_update(cov_core *c, const double *phi_f, size_t ldp, const double *q_f);

/* One scalar measurement: true z = h_t . x + v, v ~ N(0, r_truth) of
 * matrix source noise_mat; the filter's gradient h [nf], gain k [nf] (NULL:
 * the core's own from P_f and r_filter).  P_f takes the Joseph form with
 * the gain used.  COV_OK, COV_ERR_ARG, COV_ERR_NUMERIC (k NULL and
 * h P_f h^T + r_filter <= 0). */
int cov_core_measure(cov_core *c, const double *h_t, const double *h, const double *k,
                     double r_filter, double r_truth, int noise_mat);

/* Statistics of G z, z = [x; y], for G [m][ldg] (m <= COV_MAX_ROWS rows,
 * nn columns used): mean [m], var_src [(n_col + n_mat)][m] (columns first, then the
 * matrices; NULL: not computed), var_tot [m] from the total, cov_tot
 * [m][m] (NULL: not computed).  COV_OK or COV_ERR_ARG. */
int cov_core_stats(const cov_core *c, const double *G, size_t ldg, size_t m, double *mean,
                   double *var_src, double *var_tot, double *cov_tot);

/* ---- The driver -------------------------------------------------------- */

typedef struct cov_run_cfg {
    const sim_scenario *sc;
    igi_linearization lin;
    int design_on[MIS_N_DESIGNS];
    int quiet;              /* 0: progress on stderr */
    const double *draw;     /* NULL, or one value d_s per budget source: the
                               realization x_0 = m_0 + sum d_s M_s (initial-value
                               sources only; the others are read as 0) whose
                               error cov_design_out.real_err reports */
} cov_run_cfg;

/* One design's rows: after the cycle's measurements, and before them
 * (after the time update). */
typedef struct cov_design_out {
    int on;
    size_t n;                 /* filter states */
    size_t n_groups;          /* NEES groups (camp_groups) */
    double *mean_err;         /* [K][n] mean of e = x_hat - T x */
    double *var_src;          /* [K][S][n] each source's share of var e_i */
    double *var_total;        /* [K][n] from the total covariance */
    double *filter_var;       /* [K][n] the filter's own P_ii */
    double *nees_pred;        /* [K][n_groups] E[e_g^T P_g^-1 e_g], mean included */
    double *mean_err_before, *var_total_before, *filter_var_before, *nees_pred_before;
    double *real_err;         /* [K][n] with cfg.draw: the error of that noise-free
                                 realization (mean + sum d_s of the columns); else NULL */
} cov_design_out;

typedef struct cov_result {
    size_t k;                 /* 5-s cycles */
    size_t k_max;             /* rows allocated */
    size_t n_src;             /* S */
    budget_source *src;       /* [S], budget_sources order */
    double *t_s, *jammed, *fe, *fn;   /* [K]: time, 0/1, ft per rad east, north */
    cov_design_out d[MIS_N_DESIGNS];
    double *none_mean;        /* [K][COV_N_NONE] */
    double *none_var_src;     /* [K][S][COV_N_NONE] */
    double *none_var_total;   /* [K][COV_N_NONE] */
    double max_abs_estimate;  /* largest |x_hat| of the nominal filters (0) */
} cov_result;

/* Fly cfg's scenario (res zeroed first; free with cov_result_free, also
 * after an error).  err gets a one-line message.  Returns MIS_OK,
 * MIS_ERR_SCENARIO or MIS_ERR_RUN. */
int cov_run(const cov_run_cfg *cfg, cov_result *res, char *err, size_t errlen);
void cov_result_free(cov_result *res);

#endif /* IGI_SIM_COV_ENGINE_H */
