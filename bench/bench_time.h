/*
 * bench/bench_time.h -- clock and median helpers shared by the host
 * benchmarks (never linked into the firmware).  Include after <time.h> with
 * _POSIX_C_SOURCE >= 199309L defined (clock_gettime).
 */
#ifndef IGI_BENCH_TIME_H
#define IGI_BENCH_TIME_H

#include <stdlib.h>
#include <time.h>

/* Reading of clock `id` (CLOCK_MONOTONIC, CLOCK_THREAD_CPUTIME_ID, ...), ns. */
static inline double bench_clock_ns(clockid_t id)
{
    struct timespec ts;
    (void)clock_gettime(id, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

/* Monotonic wall clock, ns and ms. */
static inline double bench_now_ns(void) { return bench_clock_ns(CLOCK_MONOTONIC); }
static inline double bench_now_ms(void) { return bench_now_ns() * 1e-6; }

/* qsort comparator for doubles, ascending. */
static inline int bench_cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a;
    const double y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Median of v[0..n-1], which it sorts in place (mean of the two middle
 * values for even n); 0 for n = 0. */
static inline double bench_median(double *v, size_t n)
{
    if (n == 0u) {
        return 0.0;
    }
    qsort(v, n, sizeof v[0], bench_cmp_double);
    return (n % 2u) ? v[n / 2u] : 0.5 * (v[n / 2u - 1u] + v[n / 2u]);
}

#endif /* IGI_BENCH_TIME_H */
