/* ud_test_util.c -- see ud_test_util.h. */
#include "ud_test_util.h"

#include <math.h>

void ut_from_double(igi_real *dst, const double *src, size_t len)
{
    size_t i;
    for (i = 0U; i < len; ++i) {
        dst[i] = (igi_real)src[i];
    }
}

void ut_unpack(size_t n, const double *packed, igi_real *full)
{
    size_t i, j;
    for (j = 0U; j < n; ++j) {
        for (i = 0U; i <= j; ++i) {
            const igi_real v = (igi_real)packed[IGI_UD_IDX(i, j)];
            full[i * UT_LD + j] = v;
            full[j * UT_LD + i] = v;
        }
    }
}

void ut_mat_from_double(size_t rows, size_t cols, const double *src,
                        igi_real *dst, size_t ld)
{
    size_t i, j;
    for (i = 0U; i < rows; ++i) {
        for (j = 0U; j < cols; ++j) {
            dst[i * ld + j] = (igi_real)src[i * cols + j];
        }
    }
}

void ut_guard_set(igi_real *buf, size_t len)
{
    size_t i;
    for (i = 0U; i < UT_GUARD; ++i) {
        buf[len + i] = UT_SENTINEL;
    }
}

int ut_guard_ok(const igi_real *buf, size_t len)
{
    size_t i;
    for (i = 0U; i < UT_GUARD; ++i) {
        if (!(buf[len + i] == UT_SENTINEL)) {
            return 0;
        }
    }
    return 1;
}

/* Element (i, j) of a symmetric matrix stored packed upper (either order of i, j). */
static double packed_at(const double *packed, size_t i, size_t j)
{
    return (i < j) ? packed[IGI_UD_IDX(i, j)] : packed[IGI_UD_IDX(j, i)];
}

/* The larger of worst and e; a NaN e becomes the worst. */
static double keep_worst(double worst, double e)
{
    return (e <= worst) ? worst : e;
}

double ut_scaled_err(size_t n, const igi_real *p, size_t ld, const double *ref)
{
    double worst = 0.0;
    size_t i, j;
    for (j = 0U; j < n; ++j) {
        for (i = 0U; i < n; ++i) {
            const double r = packed_at(ref, i, j);
            const double scale = sqrt(ref[IGI_UD_IDX(i, i)] * ref[IGI_UD_IDX(j, j)]);
            worst = keep_worst(worst, fabs((double)p[i * ld + j] - r) / scale);
        }
    }
    return worst;
}

double ut_scaled_err_full(size_t n, const igi_real *p, const igi_real *ref,
                          size_t ld)
{
    double worst = 0.0;
    size_t i, j;
    for (i = 0U; i < n; ++i) {
        for (j = 0U; j < n; ++j) {
            const double scale = sqrt((double)ref[i * ld + i] * (double)ref[j * ld + j]);
            worst = keep_worst(worst,
                               fabs((double)p[i * ld + j] - (double)ref[i * ld + j]) / scale);
        }
    }
    return worst;
}

double ut_norm_err(size_t n, const igi_real *p, size_t ld, const double *ref)
{
    double worst = 0.0;
    double big = 0.0;
    size_t i, j;
    for (j = 0U; j < n; ++j) {
        for (i = 0U; i < n; ++i) {
            const double r = packed_at(ref, i, j);
            if (fabs(r) > big) {
                big = fabs(r);
            }
            worst = keep_worst(worst, fabs((double)p[i * ld + j] - r));
        }
    }
    return worst / big;
}

double ut_asym(size_t n, const igi_real *p, size_t ld)
{
    double worst = 0.0;
    size_t i, j;
    for (i = 0U; i < n; ++i) {
        for (j = i + 1U; j < n; ++j) {
            const double scale = sqrt(fabs((double)p[i * ld + i] * (double)p[j * ld + j]));
            worst = keep_worst(worst,
                               fabs((double)p[i * ld + j] - (double)p[j * ld + i]) / scale);
        }
    }
    return worst;
}

double ut_min_d(size_t n, const igi_real *ud)
{
    double m = (double)ud[0];
    size_t j;
    for (j = 1U; j < n; ++j) {
        const double d = (double)ud[IGI_UD_IDX(j, j)];
        if (!(d >= m)) {
            m = d;
        }
    }
    return m;
}

igi_real ut_pow2(int e)
{
    igi_real x = IGI_R(1.0);
    for (; e > 0; --e) {
        x *= IGI_R(2.0);
    }
    for (; e < 0; ++e) {
        x *= IGI_R(0.5);
    }
    return x;
}

void ut_u_overflow_case(int overflow, igi_real ud[3], igi_real h[2], igi_real *r)
{
    const int m = UT_EMAX;
    const igi_real u01 = (overflow ? IGI_R(1.75) : IGI_R(1.5)) * ut_pow2(m);
    ud[IGI_UD_IDX(0, 0)] = ut_pow2(m);
    ud[IGI_UD_IDX(0, 1)] = u01;
    ud[IGI_UD_IDX(1, 1)] = ut_pow2(3 - m);
    h[0] = ut_pow2(-(m + 1) / 2);
    /* f_1 = h_1 + U_01 h_0 = -2^((M-3)/2) */
    h[1] = -ut_pow2((m - 3) / 2) - u01 * h[0];
    *r = IGI_R(0.5);
}
