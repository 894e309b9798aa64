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

#endif /* IGI_TEST_UD_UTIL_H */
