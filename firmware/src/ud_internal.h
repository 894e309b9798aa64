/*
 * ud_internal.h -- private helpers shared by the U-D kernels (ud_*.c).
 * Not a public header: only firmware/src/ud_*.c include it.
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

/* Copy len values src -> dst (len <= IGI_UD_MAX_LEN or a vector length). */
igi_status igi_ud_copy(igi_real *dst, const igi_real *src, size_t len);

#endif /* IGI_UD_INTERNAL_H */
