/*
 * filter_time_stub.c -- igi__meas_time_check on the seconds-valued time of
 * today's igi_nav_state: f's time in microseconds is the nearest integer
 * of nav.t_s * 1e6.  Temporary: the integer-time API replaces it.
 */
#include "igi_internal.h"
#include "filter_time.h"

/* |t| * 1e6 below this converts to int64_t without overflow (2^62). */
#define TIME_MAX_US IGI_W(4.611686018427387904e18)

igi_status igi__meas_time_check(const igi_filter *f, int64_t t_us)
{
    igi_wide us;
    int64_t now_us;

    if (f->n_pending != 0u) {
        return IGI_ERR_ORDER;
    }
    us = (igi_wide)f->nav.t_s * IGI_W(1.0e6);
    if (!(IGI_WFABS(us) < TIME_MAX_US)) {
        return IGI_ERR_TIME;
    }
    now_us = (us >= IGI_W(0.0)) ? (int64_t)(us + IGI_W(0.5)) : -(int64_t)(IGI_W(0.5) - us);
    return (t_us == now_us) ? IGI_OK : IGI_ERR_TIME;
}
