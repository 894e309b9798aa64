/*
 * filter_check.c -- input checks shared by the filter's entry points:
 * finiteness, the position/velocity range limits of igi/filter.h and the
 * "initialized" test.  Every entry point checks all of its inputs before it
 * writes anything; the U-D kernels stage their results, so a kernel failure
 * also leaves the filter as it was.
 */
#include "igi_internal.h"

int igi__all_finite(const igi_real *v, size_t n)
{
    size_t i;
    for (i = 0u; i < n; ++i) {
        if (!IGI_ISFINITE(v[i])) {
            return 0;
        }
    }
    return 1;
}

/* |v[k]| <= lim for k < 3 (v finite). */
int igi__within3(const igi_real v[3], igi_real lim)
{
    return IGI_FABS(v[0]) <= lim && IGI_FABS(v[1]) <= lim && IGI_FABS(v[2]) <= lim;
}

igi_status igi__check_position(igi_real lat, igi_real lon, igi_real alt, igi_real wander,
                               const igi_real v_enu_fps[3])
{
    if (IGI_FABS(lat) > IGI_FILTER_MAX_ABS_LAT_RAD
        || IGI_FABS(lon) > IGI_FILTER_MAX_ABS_ANGLE_RAD
        || IGI_FABS(wander) > IGI_FILTER_MAX_ABS_ANGLE_RAD
        || alt < IGI_FILTER_MIN_ALT_FT || alt > IGI_FILTER_MAX_ALT_FT
        || !igi__within3(v_enu_fps, IGI_FILTER_MAX_ABS_VEL_FPS)) {
        return IGI_ERR_RANGE;
    }
    return IGI_OK;
}

/* The filter was set up by init: magic, a state count the storage holds and
 * a scratch pointer (else IGI_ERR_ORDER: never initialized, or overwritten). */
igi_status igi__filter_valid(const igi_filter *f)
{
    if (f->magic != IGI_FILTER_MAGIC || f->n < IGI_FILTER_COMMON_STATES
        || f->n > IGI_FILTER_MAX_STATES || f->scratch == NULL) {
        return IGI_ERR_ORDER;
    }
    return IGI_OK;
}

/* D_j >= IGI_REAL_MIN scale_j^2 for every j < f->n.  IGI_REAL_MIN is a
 * power of 2 and every scale >= 1, so the product is exact, and as P_jj >=
 * D_j the readouts' P_jj / scale_j^2 is then at least IGI_REAL_MIN.  The
 * diagonal of the packed factors is walked directly (IGI_UD_IDX(j + 1,
 * j + 1) = IGI_UD_IDX(j, j) + j + 2). */
int igi__variances_readable(const igi_filter *f, const igi_real *ud)
{
    size_t j, k = 0u;
    int ok = 1;
    for (j = 0u; j < f->n; ++j) {
        ok &= (ud[k] >= IGI_REAL_MIN * (f->scale[j] * f->scale[j]));
        k += j + 2u;
    }
    return ok;
}
