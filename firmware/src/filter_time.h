/*
 * filter_time.h -- the measurements' time-tag check, shared by the raw
 * entries (filter_raw.c).  Not public.
 */
#ifndef IGI_FILTER_TIME_H
#define IGI_FILTER_TIME_H

#include <stdint.h>

#include "igi/filter.h"

/*
 * igi__meas_time_check -- a measurement tagged t_us (microseconds) may be
 * processed now: no INS step pending and t_us is f's current time.  f
 * initialized (checked by the caller).
 * Returns IGI_OK; IGI_ERR_ORDER (a step pending); IGI_ERR_TIME (t_us not
 * f's time).
 */
igi_status igi__meas_time_check(const igi_filter *f, int64_t t_us);

#endif /* IGI_FILTER_TIME_H */
