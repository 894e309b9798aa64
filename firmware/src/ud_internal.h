/*
 * ud_internal.h -- private helpers shared by the U-D kernels (ud_*.c), and
 * the kernels' internal entry points for a caller inside the library that
 * owns its factors (filter_init.c, filter_meas.c).  Not a public header.
 */
#ifndef IGI_UD_INTERNAL_H
#define IGI_UD_INTERNAL_H

#include "igi/ud.h"

/*
 * Threshold below which a new D element (or factor pivot) counts as zero,
 * relative to the variance it was computed from.  One rounding unit of that
 * variance: a pivot smaller than this is indistinguishable from rounding
 * error of the diagonal it came from (modified Cholesky).
 */
#define IGI_UD_PIVOT_REL IGI_REAL_EPS

/*
 * Same, for the Thornton time update, where D is a weighted squared norm
 * (Gram-Schmidt computes the square root's worth of precision, so the test
 * is on eps^2 of the row's squared weighted norm).
 */
#define IGI_UD_MWGS_REL (IGI_REAL_EPS * IGI_REAL_EPS)

/* IGI_OK if 1 <= n <= IGI_MAX_STATES, else IGI_ERR_DIMENSION. */
igi_status igi_ud_check_dim(size_t n);

/* IGI_OK if all len values x[0..len) are finite, else IGI_ERR_NONFINITE. */
igi_status igi_ud_check_finite_vec(const igi_real *x, size_t len);

/*
 * IGI_OK if the rows x cols block of row-major a (leading dimension ld) is
 * finite, else IGI_ERR_NONFINITE.
 */
igi_status igi_ud_check_finite_mat(const igi_real *a, size_t rows, size_t cols,
                                   size_t ld);

/*
 * Check packed factors of dimension n (already range-checked): every element
 * finite (IGI_ERR_NONFINITE), every D element > 0 (IGI_ERR_NOT_POSDEF).
 * Non-finite takes precedence so that a NaN D reports as non-finite.
 */
igi_status igi_ud_check_factors(size_t n, const igi_real *ud);

/* Copy len values src -> dst (len <= IGI_UD_MAX_LEN or a vector length;
 * the two must not overlap).  Returns IGI_OK (it cannot fail: a tail call
 * for the kernels' commit step). */
igi_status igi_ud_copy(igi_real *dst, const igi_real *src, size_t len);

/*
 * The Bierman update in two steps, for a caller that keeps the factors
 * itself, never writes them except through these kernels, and gates the
 * measurement in between.  The filter itself uses igi_ud_meas_sweep (below)
 * and igi_ud_meas_apply; prepare, commit and stage stay as the general
 * form the sweep is tested against (tests/ud) and the U-D benchmark
 * measures.  Together they compute exactly what
 * igi_ud_innovation followed by igi_ud_bierman computes, with one
 * validation and one projection instead of two.
 *
 * igi_ud_meas_prepare -- s = h^T P h + r into *innov_var, and f = U^T h,
 * v = D f into work for igi_ud_meas_commit.  Checks what igi_ud_innovation
 * checks except the finiteness of each U element: a non-finite U_ij enters
 * f_j (times h_i; 0 * inf is NaN) and so makes s non-finite, which is
 * reported.  ud and h must not overlap work.  Returns IGI_OK; IGI_ERR_NULL;
 * IGI_ERR_DIMENSION (n == 0, n > IGI_MAX_STATES); IGI_ERR_NONFINITE (h, r
 * or a D element); IGI_ERR_NOT_POSITIVE (r <= 0); IGI_ERR_NOT_POSDEF (a D
 * element <= 0); IGI_ERR_NUMERIC (s not finite: an overflow, or a
 * non-finite U element).  Nothing but work and *innov_var is written, and
 * *innov_var only on success.
 */
igi_status igi_ud_meas_prepare(size_t n, const igi_real *ud, const igi_real *h,
                               igi_real r, igi_ud_work *work, igi_real *innov_var);

/*
 * igi_ud_meas_commit -- the Bierman update of ud by that measurement and dx
 * = K * residual, as igi_ud_bierman.  Pre: the last kernel call on work was
 * a successful igi_ud_meas_prepare with this n, ud and r, and ud is
 * unchanged since; residual is finite; dx does not overlap ud or work.
 * Returns IGI_OK; IGI_ERR_NULL (ud, work or dx); IGI_ERR_DIMENSION (n == 0,
 * n > IGI_MAX_STATES); IGI_ERR_NUMERIC (as igi_ud_bierman: an updated D
 * element would underflow, or an updated U element or dx would not be
 * finite).  On error ud and dx are left as they were.
 */
igi_status igi_ud_meas_commit(size_t n, igi_real *ud, igi_real residual,
                              igi_real r, igi_ud_work *work, igi_real *dx);

/*
 * igi_ud_meas_stage / igi_ud_meas_apply -- igi_ud_meas_commit in two steps,
 * for a caller that checks the correction before anything is written (as
 * the filter checks its state envelope).  stage computes the update from
 * the last successful igi_ud_meas_prepare (same pre-conditions as
 * igi_ud_meas_commit) into work only and points *dx at the correction
 * K * residual (n values inside work, valid until work is used again);
 * apply then copies the staged factors into ud.  stage followed by apply
 * writes exactly what igi_ud_meas_commit writes.
 * stage returns IGI_OK; IGI_ERR_NULL (ud, work or dx); IGI_ERR_DIMENSION
 * (n == 0, n > IGI_MAX_STATES); IGI_ERR_NUMERIC (as igi_ud_meas_commit);
 * nothing but work and *dx (on success) is written.
 * apply returns IGI_OK; IGI_ERR_NULL (ud or work); IGI_ERR_DIMENSION.
 */
igi_status igi_ud_meas_stage(size_t n, const igi_real *ud, igi_real residual,
                             igi_real r, igi_ud_work *work, const igi_real **dx);
igi_status igi_ud_meas_apply(size_t n, igi_real *ud, const igi_ud_work *work);

/*
 * igi_ud_meas_sweep / igi_ud_meas_gain -- the same update for a gradient
 * whose nonzeros are listed: h_i is read only for i in nz[0..n_nz)
 * (strictly increasing, each < n) and every other h_i is taken as +0.  One
 * sweep gives what igi_ud_meas_prepare then igi_ud_meas_stage give, bit
 * for bit: f = U^T h over the listed entries only (a zero f_j is summed
 * again in full, for the sign of zero), the new factors in work->ud and
 * the unscaled gain in work; its status is that of igi_ud_meas_prepare
 * (the checks of h and D, s finite, every old U element finite), and
 * *stage_st that of the update itself (IGI_OK, or IGI_ERR_NUMERIC: a new D
 * element would underflow or a new U element would not be finite), for
 * the caller to report after its gate.  gain then scales the gain by
 * residual / s into the correction, *dx pointing at it (as
 * igi_ud_meas_stage; IGI_ERR_NUMERIC if not finite); igi_ud_meas_apply
 * commits the factors.
 * sweep returns IGI_OK; IGI_ERR_NULL; IGI_ERR_DIMENSION (n == 0, n >
 * IGI_MAX_STATES, n_nz > n, or nz not increasing below n);
 * IGI_ERR_NONFINITE (a listed h_i, r or a D element); IGI_ERR_NOT_POSITIVE
 * (r <= 0); IGI_ERR_NOT_POSDEF (a D element <= 0); IGI_ERR_NUMERIC (s not
 * finite, or a non-finite U element).  It writes only work, and
 * *innov_var, *stage_st on success.
 * gain returns IGI_OK; IGI_ERR_NULL; IGI_ERR_DIMENSION; IGI_ERR_NUMERIC.
 * Pre (gain): the last call on work was a successful sweep with this n
 * whose *stage_st was IGI_OK, innov_var its s, residual finite.
 */
igi_status igi_ud_meas_sweep(size_t n, const igi_real *ud, const igi_real *h,
                             const unsigned char *nz, size_t n_nz, igi_real r,
                             igi_ud_work *work, igi_real *innov_var, igi_status *stage_st);
igi_status igi_ud_meas_gain(size_t n, igi_real residual, igi_real innov_var,
                            igi_ud_work *work, const igi_real **dx);

/*
 * igi_ud_to_cov_scaled -- igi_ud_to_cov with every element divided by
 * scale_i scale_j (P in a caller's units: the filter's report units, each
 * scale_i > 0, finite), staged as igi_ud_to_cov: p untouched on error.
 * Returns what igi_ud_to_cov returns, plus IGI_ERR_NULL (scale) and
 * IGI_ERR_NUMERIC also for a scaled diagonal element below IGI_REAL_MIN
 * (zero or subnormal: no usable variance) or above IGI_REAL_MAX.
 */
igi_status igi_ud_to_cov_scaled(size_t n, const igi_real *ud, const igi_real *scale,
                                igi_real *p, size_t ld);

/*
 * igi_ud_thornton_sel_stage -- igi_ud_thornton_sel without its commit: the
 * predicted factors are left in work->ud (packed, n) and ud is not
 * written, so that the caller can check them first and then copy them in
 * (igi_ud_copy; filter_tu.c).  Same arguments and codes as
 * igi_ud_thornton_sel.
 */
igi_status igi_ud_thornton_sel_stage(size_t n, const igi_real *ud,
                                     const igi_real *phi, size_t ld_phi,
                                     size_t p, const size_t *sel, const igi_real *q,
                                     igi_ud_work *work);

/*
 * igi__ud_thornton_nav -- igi_ud_thornton_sel_stage for the navigation
 * filter's transition matrix in its structured storage (igi/filter.h:
 * phi_core, IGI_FILTER_PHI_CORE_ROWS rows of IGI_FILTER_MAX_STATES, the
 * core states' rows; phi_diag, the other states' diagonal; phi_tu_tru;
 * every other entry an exact zero), filter_thornton.c.  n is the filter's
 * state count (15..IGI_FILTER_MAX_STATES); sel (p strictly increasing
 * indices < n) and q (p values > 0, finite) as igi_ud_thornton_sel.  The
 * predicted factors are left in work->ud, equal bit for bit to what
 * igi_ud_thornton_sel_stage computes from the dense Phi; ud is not
 * written.  Returns IGI_OK; IGI_ERR_DIMENSION (n outside 15..20, p > n);
 * IGI_ERR_NONFINITE (an entry of Phi or of ud); IGI_ERR_NOT_POSDEF (a D
 * element <= 0); IGI_ERR_NUMERIC (as igi_ud_thornton: overflow, underflow
 * or a numerically singular predicted P).  The first three are found in
 * the order, and with the codes, of igi_ud_thornton_sel_stage.
 */
igi_status igi__ud_thornton_nav(size_t n, const igi_real *ud,
                                const igi_real *phi_core, const igi_real *phi_diag,
                                igi_real phi_tu_tru, size_t p, const size_t *sel,
                                const igi_real *q, igi_ud_work *work);

#endif /* IGI_UD_INTERNAL_H */
