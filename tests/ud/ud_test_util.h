/*
 * ud_test_util.h -- helpers shared by the U-D kernel suites: golden data
 * into igi_real, packed <-> full, scale-free error measures (computed in
 * double whatever igi_real is), guard words after output buffers.
 */
#ifndef IGI_TEST_UD_UTIL_H
#define IGI_TEST_UD_UTIL_H

#include "igi/ud.h"

/* Row stride of the full test matrices. */
#define UT_LD IGI_MAX_STATES
/* Guard elements written after every output buffer. */
#define UT_GUARD 4
/* The guard value: a number no kernel would produce by accident. */
#define UT_SENTINEL IGI_R(-7.25e7)

typedef igi_real ut_mat[IGI_MAX_STATES][UT_LD];

/* Packed output buffer with room for the guard words. */
typedef struct ut_packed {
    igi_real v[IGI_UD_MAX_LEN + UT_GUARD];
} ut_packed;

/* Vector output buffer with room for the guard words. */
typedef struct ut_vec {
    igi_real v[IGI_MAX_STATES + UT_GUARD];
} ut_vec;

/* Full-matrix output buffer: n rows of UT_LD plus guard words. */
typedef struct ut_full {
    igi_real v[IGI_MAX_STATES * UT_LD + UT_GUARD];
} ut_full;

/* Convert len doubles to igi_real (exact for the dyadic golden inputs). */
void ut_from_double(igi_real *dst, const double *src, size_t len);
/* Packed double (golden) -> full symmetric igi_real with stride UT_LD. */
void ut_unpack(size_t n, const double *packed, igi_real *full);
/* Full row-major doubles (leading dim = cols) -> igi_real stride ld. */
void ut_mat_from_double(size_t rows, size_t cols, const double *src,
                        igi_real *dst, size_t ld);

/* Set guard words at buf[len .. len + UT_GUARD). */
void ut_guard_set(igi_real *buf, size_t len);
/* 1 if the guard words after buf[len) are intact. */
int ut_guard_ok(const igi_real *buf, size_t len);

/*
 * max_ij |P_ij - R_ij| / sqrt(R_ii R_jj) for full P (stride ld) and packed
 * reference R (double): an element error relative to the standard
 * deviations, invariant under a diagonal scaling of the states.
 */
double ut_scaled_err(size_t n, const igi_real *p, size_t ld, const double *ref);
/* Same with both in igi_real full form (stride ld). */
double ut_scaled_err_full(size_t n, const igi_real *p, const igi_real *ref,
                          size_t ld);
/* max_ij |P_ij - R_ij| / max_ij |R_ij| (norm-wise relative error). */
double ut_norm_err(size_t n, const igi_real *p, size_t ld, const double *ref);
/* max_ij |P_ij - P_ji| / sqrt(|P_ii P_jj|). */
double ut_asym(size_t n, const igi_real *p, size_t ld);
/* Smallest D of packed factors. */
double ut_min_d(size_t n, const igi_real *ud);

/* Exponent of the largest power of two of igi_real (1023 double, 127 float). */
#if IGI_REAL_IS_FLOAT
#define UT_EMAX (FLT_MAX_EXP - 1)
#else
#define UT_EMAX (DBL_MAX_EXP - 1)
#endif

/* 2^e in igi_real, exact for every e giving a normal number. */
igi_real ut_pow2(int e);

/*
 * A 2-state Bierman update whose only fault is that the new U_01 overflows
 * (overflow != 0) or lands exactly on 1.75 * 2^UT_EMAX (overflow == 0):
 * packed ud (3 values), h (2) and r.  With M = UT_EMAX (odd), b = -(M+1)/2:
 * D = (2^M, 2^(3-M)), h_0 = 2^b, r = 1/2, U_01 = 1.75 or 1.5 * 2^M and h_1
 * such that f = U^T h = (2^b, -2^((M-3)/2)).  Every step is exact: alpha_0
 * = 1, s = 2, D' = (2^(M-1), 2^(2-M)) (both normal), and U'_01 = U_01 +
 * 2^(M-2): 2^(M+1), beyond the largest finite value, or 1.75 * 2^M.
 */
void ut_u_overflow_case(int overflow, igi_real ud[3], igi_real h[2], igi_real *r);

#endif /* IGI_TEST_UD_UTIL_H */
