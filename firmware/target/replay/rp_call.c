/*
 * rp_call.c -- the filter API calls of the replay, each run through the
 * platform's measurement (rp_design.h, replay_platform.h).
 */
#include "rp_design.h"
#include "replay_platform.h"

const char *const rp_api_name[RP_API_COUNT] = {
    "igi_filter_init", "igi_filter_ins_sample", "igi_filter_time_update",
    "igi_filter_pseudorange", "igi_filter_range_rate", "igi_filter_get_estimate",
    "igi_filter_baro_altitude"};

/* One working storage for every design's filter: the replay runs one
 * filter call at a time (igi_filter_init, filter.h). */
static igi_filter_scratch rp_scratch;

static igi_status th_init(void *c)
{
    const rp_call *k = (const rp_call *)c;
    return igi_filter_init(k->f, k->cfg, k->nav, &rp_scratch);
}
static igi_status th_ins(void *c)
{
    const rp_call *k = (const rp_call *)c;
    return igi_filter_ins_sample(k->f, k->ins);
}
static igi_status th_tu(void *c)
{
    const rp_call *k = (const rp_call *)c;
    return igi_filter_time_update(k->f);
}
static igi_status th_pr(void *c)
{
    const rp_call *k = (const rp_call *)c;
    return igi_filter_pseudorange(k->f, k->t_us, k->sat, k->z, k->res);
}
static igi_status th_prr(void *c)
{
    const rp_call *k = (const rp_call *)c;
    return igi_filter_range_rate(k->f, k->t_us, k->sat, k->sat_vel, k->z, k->res);
}
static igi_status th_est(void *c)
{
    const rp_call *k = (const rp_call *)c;
    return igi_filter_get_estimate(k->f, k->est);
}

static igi_status th_baro(void *c)
{
    const rp_call *k = (const rp_call *)c;
    return igi_filter_baro_altitude(k->f, k->t_us, k->z, k->res);
}

static const rp_thunk rp_thunks[RP_API_COUNT] = {th_init, th_ins, th_tu,
                                                 th_pr, th_prr, th_est, th_baro};

int32_t rp_call_api(rp_design *d, enum rp_api api, rp_call *c, uint32_t *insns)
{
    rp_measurement m;
    int32_t st = (int32_t)rp_measure(rp_thunks[api], c, &m);
    if (m.stack_bytes > d->stack_max[api]) {
        d->stack_max[api] = m.stack_bytes;
    }
    if (m.stack_overflowed) {
        d->stack_overflow[api] = 1;
    }
    if (m.instructions > d->insns_max[api]) {
        d->insns_max[api] = m.instructions;
    }
    if (st != (int32_t)IGI_OK) {
        d->n_errors++;
    }
    *insns = m.instructions;
    return st;
}
