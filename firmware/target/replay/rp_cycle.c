/*
 * rp_cycle.c -- stream records in, one output record per filter cycle out
 * (rp_design.h, replay_format.h).
 */
#include <string.h>

#include "replay_platform.h"
#include "rp_design.h"
#include "rp_text.h"

static void take_estimate(rp_design *d, size_t x_off, size_t sig_off)
{
    rp_call c;
    uint32_t insns;
    int32_t st;
    size_t i;
    memset(&c, 0, sizeof c);
    c.f = &d->filter;
    c.est = &d->est;
    st = rp_call_api(d, RP_API_ESTIMATE, &c, &insns);
    d->est_insns = insns;
    if (st != (int32_t)IGI_OK) {
        if (d->status_other == 0) {
            d->status_other = st;
        }
        return;
    }
    for (i = 0u; i < d->n; i++) {
        d->values[x_off + i] = d->est.x[i];
        d->values[sig_off + i] = d->est.sigma[i];
    }
}

/* The cycle's line of counts_<tag>.csv (header in replay_main.c). */
static void write_counts_line(rp_design *d)
{
    size_t i;
    rp_text[0] = '\0';
    rp_cat_u32(rp_text, sizeof rp_text, d->cycle_no);
    rp_cat_csv_u32(rp_text, sizeof rp_text, d->n_ins_cycle);
    rp_cat_csv_u32(rp_text, sizeof rp_text, d->ins_insns_sum);
    rp_cat_csv_u32(rp_text, sizeof rp_text, d->ins_insns_max);
    rp_cat_csv_u32(rp_text, sizeof rp_text, d->tu_insns);
    rp_cat_csv_u32(rp_text, sizeof rp_text, d->n_meas);
    for (i = 0u; i < RP_MAX_MEAS; i++) {
        rp_cat_csv_u32(rp_text, sizeof rp_text, d->meas_insns[i]);
    }
    rp_cat_csv_u32(rp_text, sizeof rp_text, d->prr_bits);
    rp_cat_csv_u32(rp_text, sizeof rp_text, d->est_insns);
    rp_cat_csv_i32(rp_text, sizeof rp_text, d->status_tu);
    rp_cat_csv_i32(rp_text, sizeof rp_text, d->status_other);
    rp_cat_csv_u32(rp_text, sizeof rp_text, d->baro_insns);
    rp_cat(rp_text, sizeof rp_text, "\n");
    rp_out_text(&d->counts, rp_text);
}

void rp_close_cycle(rp_design *d)
{
    unsigned char head[32];

    if (!d->cycle_open) {
        return;
    }
    take_estimate(d, RP_V_X_POST, RP_V_SIG_POST);
    d->values[RP_V_NAV + 0u] = d->est.corrected.lat_rad;
    d->values[RP_V_NAV + 1u] = d->est.corrected.lon_rad;
    d->values[RP_V_NAV + 2u] = d->est.corrected.alt_ft;
    d->values[RP_V_NAV + 3u] = d->est.corrected.v_enu_fps[0];
    d->values[RP_V_NAV + 4u] = d->est.corrected.v_enu_fps[1];
    d->values[RP_V_NAV + 5u] = d->est.corrected.v_enu_fps[2];

    memset(head, 0, sizeof head);
    rp_put_u32(head + 0, d->cycle_no);
    rp_put_u32(head + 4, (uint32_t)d->status_tu);
    rp_put_u32(head + 8, (uint32_t)d->status_other);
    rp_put_u32(head + 12, d->n_ins_cycle);
    rp_put_u32(head + 16, d->n_meas);
    rp_put_u32(head + 20, d->accepted_bits);
    rp_put_u32(head + 24, d->prr_bits);
    rp_put_u32(head + 28, d->baro_bits);
    rp_out_put(&d->out, head, sizeof head);
    rp_out_put(&d->out, d->values, sizeof d->values);

    if (d->counts.handle >= 0) {
        write_counts_line(d);
    }
    d->cycle_open = 0;
    d->status_other = 0;
    d->ins_insns_sum = 0u;
    d->ins_insns_max = 0u;
    d->n_ins_cycle = 0u;
}

void rp_on_init(rp_design *d, const igi_nav_state *nav0)
{
    rp_call c;
    uint32_t insns;
    int32_t st;
    memset(&c, 0, sizeof c);
    c.f = &d->filter;
    c.cfg = &d->cfg;
    c.nav = nav0;
    st = rp_call_api(d, RP_API_INIT, &c, &insns);
    d->initialized = (st == (int32_t)IGI_OK);
    if (!d->initialized) {
        rp_print("igi-replay: igi_filter_init failed\n");
    }
}

void rp_on_ins(rp_design *d, const igi_ins_sample *s)
{
    rp_call c;
    uint32_t insns;
    int32_t st;
    rp_close_cycle(d);
    memset(&c, 0, sizeof c);
    c.f = &d->filter;
    c.ins = s;
    st = rp_call_api(d, RP_API_INS, &c, &insns);
    if (st != (int32_t)IGI_OK && d->status_other == 0) {
        d->status_other = st; /* carried into the next cycle's record */
    }
    d->n_ins_cycle++;
    d->ins_insns_sum += insns;
    if (insns > d->ins_insns_max) {
        d->ins_insns_max = insns;
    }
}

void rp_on_tu(rp_design *d, igi_real t_s)
{
    rp_call c;
    uint32_t insns;
    rp_close_cycle(d);
    memset(&c, 0, sizeof c);
    c.f = &d->filter;
    memset(d->values, 0, sizeof d->values);
    memset(d->meas_insns, 0, sizeof d->meas_insns);
    d->cycle_no++;
    d->cycle_open = 1;
    d->n_meas = 0u;
    d->accepted_bits = 0u;
    d->prr_bits = 0u;
    d->baro_bits = 0u;
    d->baro_insns = 0u;
    d->status_tu = rp_call_api(d, RP_API_TU, &c, &insns);
    d->tu_insns = insns;
    d->values[RP_V_T] = t_s;
    take_estimate(d, RP_V_X_PRE, RP_V_SIG_PRE);
}

void rp_on_meas(rp_design *d, const stream_meas *m)
{
    igi_meas_result res;
    rp_call c;
    uint32_t insns, i;
    int32_t st;
    if (!d->cycle_open || d->n_meas >= RP_MAX_MEAS) {
        if (d->status_other == 0) {
            d->status_other = (int32_t)IGI_ERR_ORDER; /* harness: stream shape */
        }
        return;
    }
    memset(&res, 0, sizeof res);
    memset(&c, 0, sizeof c);
    c.f = &d->filter;
    c.t_us = m->t_us;
    c.sat = m->sat_ecef_ft;
    c.sat_vel = m->sat_vel_ecef_fps;
    c.z = m->z;
    c.res = &res;
    st = rp_call_api(d, m->is_prr ? RP_API_PRR : RP_API_PR, &c, &insns);
    i = d->n_meas++;
    d->meas_insns[i] = insns;
    if (m->is_prr) {
        d->prr_bits |= 1u << i;
    }
    if (st != (int32_t)IGI_OK) {
        if (d->status_other == 0) {
            d->status_other = st;
        }
        return;
    }
    if (res.accepted) {
        d->accepted_bits |= 1u << i;
    }
    d->values[RP_V_MEAS + 4u * i + 0u] = res.predicted;
    d->values[RP_V_MEAS + 4u * i + 1u] = res.residual;
    d->values[RP_V_MEAS + 4u * i + 2u] = res.innov_var;
    d->values[RP_V_MEAS + 4u * i + 3u] = res.norm_innov;
}

void rp_on_baro(rp_design *d, const stream_baro *b)
{
    igi_meas_result res;
    rp_call c;
    uint32_t insns;
    int32_t st;
    if (d->design != IGI_DESIGN_D) {
        return; /* A, B, C take no baro measurement */
    }
    if (!d->cycle_open || (d->baro_bits & RP_BARO_PROCESSED) != 0u) {
        if (d->status_other == 0) {
            d->status_other = (int32_t)IGI_ERR_ORDER; /* harness: stream shape */
        }
        return;
    }
    memset(&res, 0, sizeof res);
    memset(&c, 0, sizeof c);
    c.f = &d->filter;
    c.t_us = b->t_us;
    c.z = b->z_ft;
    c.res = &res;
    st = rp_call_api(d, RP_API_BARO, &c, &insns);
    d->baro_insns = insns;
    d->baro_bits |= RP_BARO_PROCESSED;
    if (st != (int32_t)IGI_OK) {
        if (d->status_other == 0) {
            d->status_other = st;
        }
        return;
    }
    if (res.accepted) {
        d->baro_bits |= RP_BARO_ACCEPTED;
    }
    d->values[RP_V_BARO + 0u] = res.predicted;
    d->values[RP_V_BARO + 1u] = res.residual;
    d->values[RP_V_BARO + 2u] = res.innov_var;
    d->values[RP_V_BARO + 3u] = res.norm_innov;
}
