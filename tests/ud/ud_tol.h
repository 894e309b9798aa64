/*
 * ud_tol.h -- the error bounds of the U-D suites, one place, with why.
 *
 * Error measure (ud_test_util.h): e = max_ij |P_ij - R_ij| / sqrt(R_ii R_jj),
 * the element error in units of the standard deviations.  It is invariant
 * under a diagonal scaling of the states, so one bound serves unit-scale
 * problems and problems whose variances span 20 decades.
 *
 * The golden inputs are short dyadic numbers, exact in float as in double:
 * both builds start from the same data, and only the arithmetic's rounding
 * (unit eps = IGI_REAL_EPS) separates them from the 50-digit references.
 *
 * Factorization, Thornton (modified weighted Gram-Schmidt) and Bierman are
 * backward stable: the computed U D U^T is the exact result for inputs
 * perturbed by a few n eps relative.  For correlation matrices whose
 * condition number is modest (<= 20 for every golden P_time; the updates'
 * perturbations act in the scaled, well-conditioned coordinates) the forward
 * error is then K n eps with K of order one.  K = 2: above every ratio
 * e / (n eps) observed over the golden cases in both builds (host double,
 * host float; the target float build computes the same operations,
 * -ffp-contract=off), by 3.5x for the U-D kernels and 1.7x for the
 * conventional forms, yet tight enough that a slip of 1e-7 relative in one
 * term of Bierman or of 1e-6 in Thornton's U fails the double build.
 */
#ifndef IGI_TEST_UD_TOL_H
#define IGI_TEST_UD_TOL_H

#include <math.h>

#include "igi/config.h"

/* Observed worst e / (n eps) over the cases bound by UT_TOL, both builds:
 * U-D kernels 0.56 (Bierman, double; Thornton 0.46, float), conventional
 * forms 1.16 (simple Kalman, float, n = 1). */
#define UT_K_BACKWARD 2.0

/* Bound for well-conditioned data, and for the scaled ill-conditioned cases
 * (power-of-two scaling is exact in floating point, so a scaled problem is
 * computed exactly like its unit-scale twin). */
#define UT_TOL(n) (UT_K_BACKWARD * (double)(n) * (double)IGI_REAL_EPS)

/*
 * A very precise measurement of one state x0 (h = e_0, r = 2^-40 s): in
 * Bierman's update the new row 0 of U is U'_0k = U_0k + lambda_k b_0, a
 * cancellation between terms larger than their result by about sqrt(s / r)
 * (x0's standard deviation falls from sqrt(s) to sqrt(r)).  The absolute
 * error eps |U_0k| D'_k, over sqrt(P'_00 P'_kk) ~ sqrt(r D'_k), is then
 * eps sqrt(s / r) times a correlation (< 1) in the scaled measure.  So the
 * bound is UT_TOL(n) + 2 eps sqrt(s / r).  Observed: 0.07 eps sqrt(s / r)
 * (double and float); the conventional forms lose eps s / r instead (see
 * test_ud_robust.c), 10^6 times more here.
 */
#define UT_TOL_DIRECT(n, s_over_r) \
    (UT_TOL(n) + 2.0 * (double)IGI_REAL_EPS * sqrt(s_over_r))

#endif /* IGI_TEST_UD_TOL_H */
