/*
 * igi/config.h -- the one place that chooses the scalar type of the library.
 *
 * Everything that links the firmware (host simulator, tests, target harness)
 * includes this header and so computes in the same type.  Define IGI_USE_FLOAT
 * (the CMake option IGI_FLOAT=ON does) for a single-precision build; the
 * default is double.
 *
 * Thresholds are derived from the type's epsilon so that one source serves
 * both precisions; no precision-blind constant such as 1e-8 appears in the
 * library.
 */
#ifndef IGI_CONFIG_H
#define IGI_CONFIG_H

#include <float.h>
#include <math.h>
#include <stddef.h>

#if defined(IGI_USE_FLOAT)
typedef float igi_real;
#define IGI_REAL_IS_FLOAT 1
#define IGI_REAL_EPS   FLT_EPSILON
#define IGI_REAL_MAX   FLT_MAX
#define IGI_REAL_MIN   FLT_MIN          /* smallest normal */
#define IGI_R(x)       ((float)(x))     /* literal of the library type */
#define IGI_SQRT(x)    sqrtf(x)
#define IGI_FABS(x)    fabsf(x)
#define IGI_REAL_FMT   "%.9g"
#else
typedef double igi_real;
#define IGI_REAL_IS_FLOAT 0
#define IGI_REAL_EPS   DBL_EPSILON
#define IGI_REAL_MAX   DBL_MAX
#define IGI_REAL_MIN   DBL_MIN
#define IGI_R(x)       ((double)(x))
#define IGI_SQRT(x)    sqrt(x)
#define IGI_FABS(x)    fabs(x)
#define IGI_REAL_FMT   "%.17g"
#endif

/* igi_wide: double on every build, for the quantities whose magnitude needs
 * more than float's 24 bits -- raw pseudo-ranges (~7e7 ft: a float ulp is
 * 8 ft there) and ECEF positions (igi/gps.h, the raw measurement entries).
 * Only those paths compute in it; the filter itself stays in igi_real. */
typedef double igi_wide;
#define IGI_WIDE_EPS   DBL_EPSILON
#define IGI_WIDE_MIN   DBL_MIN
#define IGI_W(x)       ((double)(x))    /* literal of the wide type */
#define IGI_WFABS(x)   fabs(x)
/* No IGI_WSQRT: on a single-precision FPU libm's double sqrt is a call
 * whose wrapper sets errno, which would link newlib's reentrancy data;
 * gps_raw.c has its own. */

/* isfinite() is a C99 type-generic macro: no float/double variants needed. */
#define IGI_ISFINITE(x) (isfinite(x))

/* The designs compiled in: bit d-1 of IGI_DESIGNS for design d (1 A,
 * 2 B, 4 C, 8 D; igi/filter.h).  The default, 15, is every design; a
 * flight build that flies one design may leave the others out for flash
 * (docs/target.md: the M4F's 24 KiB).  init and igi_filter_config_check
 * refuse a design left out with IGI_ERR_DESIGN, as an unknown one; the
 * layout of the structs is the same whatever the selection.  The CMake
 * cache variable IGI_DESIGNS (letters, e.g. "D" or "ABC") sets it. */
#ifndef IGI_DESIGNS
#define IGI_DESIGNS 15
#endif
#if (IGI_DESIGNS) < 1 || (IGI_DESIGNS) > 15
#error "IGI_DESIGNS must select at least one of the designs A..D (bits 1, 2, 4, 8)"
#endif
#define IGI_HAS_DESIGN_A (((IGI_DESIGNS) & 1) != 0)
#define IGI_HAS_DESIGN_B (((IGI_DESIGNS) & 2) != 0)
#define IGI_HAS_DESIGN_C (((IGI_DESIGNS) & 4) != 0)
#define IGI_HAS_DESIGN_D (((IGI_DESIGNS) & 8) != 0)

/* Largest state dimension the kernels accept (filter D has 20 states). */
#ifndef IGI_MAX_STATES
#define IGI_MAX_STATES 20
#endif
#if IGI_MAX_STATES < 20
#error "IGI_MAX_STATES must be at least 20 (filter design D)"
#endif
#if IGI_MAX_STATES > 64
#error "IGI_MAX_STATES above 64 is outside the tested range"
#endif

/* Largest number of process-noise inputs (columns of G). */
#ifndef IGI_MAX_NOISE
#define IGI_MAX_NOISE IGI_MAX_STATES
#endif
#if IGI_MAX_NOISE < 1 || IGI_MAX_NOISE > 64
#error "IGI_MAX_NOISE must lie in 1..64"
#endif

/* Packed U-D storage: upper triangle, column by column, D on the diagonal. */
#define IGI_UD_LEN(n) (((size_t)(n) * ((size_t)(n) + 1U)) / 2U)
#define IGI_UD_MAX_LEN IGI_UD_LEN(IGI_MAX_STATES)

#endif /* IGI_CONFIG_H */
