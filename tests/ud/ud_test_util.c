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

double ut_scaled_err(size_t n, const igi_real *p, size_t ld, const double *ref)
{
    double worst = 0.0;
    size_t i, j;
    for (j = 0U; j < n; ++j) {
        for (i = 0U; i < n; ++i) {
            const size_t a = (i < j) ? i : j;
            const size_t b = (i < j) ? j : i;
            const double r = ref[IGI_UD_IDX(a, b)];
            const double scale = sqrt(ref[IGI_UD_IDX(i, i)] * ref[IGI_UD_IDX(j, j)]);
            const double e = fabs((double)p[i * ld + j] - r) / scale;
            if (!(e <= worst)) {
                worst = e;         /* NaN propagates as "worst" */
            }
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
            const double e = fabs((double)p[i * ld + j] - (double)ref[i * ld + j]) / scale;
            if (!(e <= worst)) {
                worst = e;
            }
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
            const size_t a = (i < j) ? i : j;
            const size_t b = (i < j) ? j : i;
            const double r = ref[IGI_UD_IDX(a, b)];
            const double e = fabs((double)p[i * ld + j] - r);
            if (fabs(r) > big) {
                big = fabs(r);
            }
            if (!(e <= worst)) {
                worst = e;
            }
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
            const double e = fabs((double)p[i * ld + j] - (double)p[j * ld + i]) / scale;
            if (!(e <= worst)) {
                worst = e;
            }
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
