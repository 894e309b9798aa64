/*
 * footprint_main.c -- a minimal bare-metal application that links the
 * firmware filter library the way a navigation computer would, so that the
 * linked image can be measured (tools/target_report.py) and checked for
 * allocation and stdio symbols (check_symbols.cmake).
 *
 * FP_SET selects what is referenced:
 *   0  nothing (baseline: startup and semihosting exit only)
 *   1  the flight calls for design FP_DESIGN: default_config, init,
 *      ins_sample, time_update, pseudorange, range_rate, get_estimate, and
 *      with FP_BARO (design D) baro_altitude
 *   2  every public function of igi/filter.h, igi/gps.h, igi/ud.h and
 *      igi/status.h
 * FP_BAD (negative control for the symbol check): also calls malloc and
 * printf.
 *
 * Inputs come from volatile storage so that nothing is folded away; the
 * program is linked, not run (its results are meaningless).
 */
#include <stddef.h>

#include "igi/filter.h"
#include "igi/gps.h"
#include "igi/status.h"
#include "igi/ud.h"

#if defined(FP_BAD)
#include <stdio.h>
#include <stdlib.h>
#endif

#ifndef FP_SET
#define FP_SET 1
#endif
#ifndef FP_DESIGN
#define FP_DESIGN IGI_DESIGN_A
#endif

int main(void);

static volatile igi_real in_real[8];
static volatile int64_t in_time[2];
static volatile int sink;

#if FP_SET >= 1
static igi_filter filter;
static igi_filter_scratch scratch;
static igi_filter_config cfg;
static igi_filter_estimate est;
#endif
#if FP_SET >= 2
static igi_filter_raw raw;
static igi_real cov[IGI_FILTER_MAX_STATES * IGI_FILTER_MAX_STATES];
static igi_real ud[IGI_UD_MAX_LEN];
static igi_real vec[IGI_MAX_STATES];
static igi_real h[IGI_FILTER_MAX_STATES];
static igi_ud_work work;
#endif

int main(void)
{
    int acc = 0;
#if FP_SET >= 1
    igi_nav_state nav;
    igi_ins_sample s;
    igi_meas_result res;
    igi_real sat[3], vel[3];
    size_t i;

    nav.t_us = in_time[0];
    nav.lat_rad = in_real[1];
    nav.lon_rad = in_real[2];
    nav.alt_ft = in_real[3];
    for (i = 0; i < 3u; i++) {
        nav.v_enu_fps[i] = in_real[4];
        s.v_enu_fps[i] = in_real[5];
        s.dv_enu_fps[i] = in_real[6];
        sat[i] = in_real[7];
        vel[i] = in_real[6];
    }
    nav.wander_rad = in_real[5];
    s.t_us = in_time[1];
    s.dt_s = in_real[2];
    s.lat_rad = in_real[3];
    s.lon_rad = in_real[4];
    s.alt_ft = in_real[5];
    s.wander_rad = in_real[6];

    acc += (int)igi_filter_default_config(&cfg);
    cfg.design = (igi_design)FP_DESIGN;
    acc += (int)igi_filter_config_check(&cfg, NULL);
    acc += (int)igi_filter_init(&filter, &cfg, &nav, &scratch);
    acc += (int)igi_filter_ins_sample(&filter, &s);
    acc += (int)igi_filter_time_update(&filter);
#if defined(FP_RAW)
    {
        /* The raw entries instead of the difference ones (the integrator's
         * choice with a receiver's raw data): their flash, software double
         * included on the M4F. */
        igi_wide wsat[3], wvel[3];
        for (i = 0; i < 3u; i++) {
            wsat[i] = (igi_wide)sat[i];
            wvel[i] = (igi_wide)vel[i];
        }
        acc += (int)igi_filter_pseudorange_raw(&filter, s.t_us, wsat, (igi_wide)in_real[0], &res);
        acc += (int)igi_filter_range_rate_raw(&filter, s.t_us, wsat, wvel, (igi_wide)in_real[1],
                                              &res);
    }
#else
    acc += (int)igi_filter_pseudorange(&filter, s.t_us, sat, in_real[0], &res);
    acc += (int)igi_filter_range_rate(&filter, s.t_us, sat, vel, in_real[1], &res);
#endif
#if defined(FP_BARO) || FP_SET >= 2
    acc += (int)igi_filter_baro_altitude(&filter, s.t_us, in_real[2], &res);
#endif
    acc += (int)igi_filter_get_estimate(&filter, &est);
#endif
#if FP_SET >= 2
    {
        size_t n = 0;
        const char *name = NULL;
        igi_real z = 0, sv = 0, ni = 0;
        acc += (int)igi_filter_design_states((igi_design)FP_DESIGN, &n);
        acc += (int)igi_filter_state_name((igi_design)FP_DESIGN, 0, &name);
        acc += (int)igi_filter_predict_pr(&filter, sat, h, &z);
        acc += (int)igi_filter_predict_prr(&filter, sat, vel, h, &z);
        acc += (int)igi_filter_predict_baro(&filter, h, &z);
        acc += (int)igi_filter_get_covariance(&filter, cov, IGI_FILTER_MAX_STATES);
        acc += (int)igi_filter_get_raw(&filter, &raw);
        acc += (int)igi_ud_factor(n, cov, IGI_FILTER_MAX_STATES, ud);
        acc += (int)igi_ud_to_cov(n, ud, cov, IGI_FILTER_MAX_STATES);
        acc += (int)igi_ud_variances(n, ud, vec);
        acc += (int)igi_ud_innovation(n, ud, h, in_real[0], &work, &sv);
        acc += (int)igi_ud_bierman(n, ud, h, in_real[1], in_real[2], &work, vec, &sv, &ni);
        acc += (int)igi_ud_thornton(n, ud, cov, IGI_FILTER_MAX_STATES, n, cov,
                                    IGI_FILTER_MAX_STATES, vec, &work);
        {
            igi_wide w[3], wv[3], r = 0.0;
            igi_feedback fb;
            igi_config_fault fl;
            for (i = 0; i < 3u; i++) {
                w[i] = (igi_wide)in_real[7];
                wv[i] = (igi_wide)in_real[6];
            }
            acc += (int)igi_filter_nav_check(&nav, &fl);
            acc += (int)igi_filter_ins_check(&cfg, &s, &fl);
            acc += (int)igi_gps_ecef_from_geodetic(nav.lat_rad, nav.lon_rad, nav.alt_ft, w);
            acc += (int)igi_gps_predict_range(&nav, w, &r);
            acc += (int)igi_gps_predict_range_rate(&nav, w, wv, &r);
            acc += (int)igi_filter_pseudorange_raw(&filter, s.t_us, w, r, &res);
            acc += (int)igi_filter_range_rate_raw(&filter, s.t_us, w, wv, r, &res);
            acc += (int)igi_filter_feedback(&filter, IGI_FB_ALL, &fb);
        }
        acc += (int)(name != NULL) + (int)igi_status_name((igi_status)acc)[0];
    }
#endif
#if defined(FP_BAD)
    {
        char *p = (char *)malloc(16u);
        printf("%p\n", (void *)p);
        free(p);
    }
#endif
    sink = acc;
    return 0;
}
