/*
 * convert.c -- stream records <-> the filter's API types (convert.h).
 */
#include "igi_stream/convert.h"

#include <string.h>

static void to_real3(const double in[3], igi_real out[3])
{
    out[0] = (igi_real)in[0];
    out[1] = (igi_real)in[1];
    out[2] = (igi_real)in[2];
}

static void to_double3(const igi_real in[3], double out[3])
{
    out[0] = (double)in[0];
    out[1] = (double)in[1];
    out[2] = (double)in[2];
}

stream_status stream_time_to_us(double t_s, int64_t *t_us)
{
    double x, frac;
    int64_t r;
    if (t_us == NULL) {
        return STREAM_ERR_NULL;
    }
    x = t_s * 1.0e6;
    /* NaN fails both comparisons; 2^63 itself does not fit */
    if (!(x > -STREAM_MAX_ABS_TIME_US && x < STREAM_MAX_ABS_TIME_US)) {
        return STREAM_ERR_VALUE;
    }
    r = (int64_t)x;             /* toward zero; exact beyond 2^52 */
    frac = x - (double)r;       /* exact: |frac| < 1 and x, r agree in sign */
    if (frac >= 0.5) {
        r += 1;
    } else if (frac <= -0.5) {
        r -= 1;
    }
    *t_us = r;
    return STREAM_OK;
}

/* t_s is the tag t_us (the writers' check). */
static int time_is(double t_s, int64_t t_us)
{
    int64_t t = 0;
    return stream_time_to_us(t_s, &t) == STREAM_OK && t == t_us;
}

stream_status stream_record_to_nav_state(const stream_record *rec, igi_nav_state *out)
{
    int64_t t_us = 0;
    if (rec == NULL || out == NULL) {
        return STREAM_ERR_NULL;
    }
    if (rec->kind != STREAM_REC_INIT) {
        return STREAM_ERR_KIND;
    }
    if (stream_time_to_us(rec->t_s, &t_us) != STREAM_OK) {
        return STREAM_ERR_VALUE;
    }
    out->t_us = t_us;
    out->lat_rad = (igi_real)rec->lat_rad;
    out->lon_rad = (igi_real)rec->lon_rad;
    out->alt_ft = (igi_real)rec->alt_ft;
    to_real3(rec->v_enu_fps, out->v_enu_fps);
    out->wander_rad = (igi_real)rec->wander_rad;
    return STREAM_OK;
}

stream_status stream_record_to_ins_sample(const stream_record *rec, igi_ins_sample *out)
{
    int64_t t_us = 0;
    if (rec == NULL || out == NULL) {
        return STREAM_ERR_NULL;
    }
    if (rec->kind != STREAM_REC_INS) {
        return STREAM_ERR_KIND;
    }
    if (stream_time_to_us(rec->t_s, &t_us) != STREAM_OK) {
        return STREAM_ERR_VALUE;
    }
    out->t_us = t_us;
    out->dt_s = (igi_real)rec->dt_s;
    out->lat_rad = (igi_real)rec->lat_rad;
    out->lon_rad = (igi_real)rec->lon_rad;
    out->alt_ft = (igi_real)rec->alt_ft;
    to_real3(rec->v_enu_fps, out->v_enu_fps);
    to_real3(rec->dv_enu_fps, out->dv_enu_fps);
    out->wander_rad = (igi_real)rec->wander_rad;
    return STREAM_OK;
}

stream_status stream_record_to_meas(const stream_record *rec, stream_meas *out)
{
    int64_t t_us = 0;
    if (rec == NULL || out == NULL) {
        return STREAM_ERR_NULL;
    }
    if (rec->kind != STREAM_REC_PR && rec->kind != STREAM_REC_PRR) {
        return STREAM_ERR_KIND;
    }
    if (stream_time_to_us(rec->t_s, &t_us) != STREAM_OK) {
        return STREAM_ERR_VALUE;
    }
    memset(out, 0, sizeof *out);
    out->t_us = t_us;
    out->is_prr = (rec->kind == STREAM_REC_PRR);
    out->sat_id = rec->sat_id;
    to_real3(rec->sat_ecef_ft, out->sat_ecef_ft);
    to_real3(rec->sat_vel_ecef_fps, out->sat_vel_ecef_fps);
    out->z = (igi_real)rec->z;
    return STREAM_OK;
}

igi_status stream_meas_apply(igi_filter *f, const stream_meas *m, igi_meas_result *res)
{
    if (m == NULL) {
        return IGI_ERR_NULL;
    }
    if (m->is_prr) {
        return igi_filter_range_rate(f, m->t_us, m->sat_ecef_ft, m->sat_vel_ecef_fps, m->z,
                                     res);
    }
    return igi_filter_pseudorange(f, m->t_us, m->sat_ecef_ft, m->z, res);
}

stream_status stream_record_from_nav_state(double t_s, const igi_nav_state *nav,
                                           stream_record *out)
{
    if (nav == NULL || out == NULL) {
        return STREAM_ERR_NULL;
    }
    if (!time_is(t_s, nav->t_us)) {
        return STREAM_ERR_VALUE;
    }
    memset(out, 0, sizeof *out);
    out->kind = STREAM_REC_INIT;
    out->t_s = t_s;
    out->lat_rad = (double)nav->lat_rad;
    out->lon_rad = (double)nav->lon_rad;
    out->alt_ft = (double)nav->alt_ft;
    to_double3(nav->v_enu_fps, out->v_enu_fps);
    out->wander_rad = (double)nav->wander_rad;
    return STREAM_OK;
}

stream_status stream_record_from_ins_sample(double t_s, const igi_ins_sample *s,
                                            stream_record *out)
{
    if (s == NULL || out == NULL) {
        return STREAM_ERR_NULL;
    }
    if (!time_is(t_s, s->t_us)) {
        return STREAM_ERR_VALUE;
    }
    memset(out, 0, sizeof *out);
    out->kind = STREAM_REC_INS;
    out->t_s = t_s;
    out->dt_s = (double)s->dt_s;
    out->lat_rad = (double)s->lat_rad;
    out->lon_rad = (double)s->lon_rad;
    out->alt_ft = (double)s->alt_ft;
    to_double3(s->v_enu_fps, out->v_enu_fps);
    to_double3(s->dv_enu_fps, out->dv_enu_fps);
    out->wander_rad = (double)s->wander_rad;
    return STREAM_OK;
}

stream_status stream_record_from_meas(double t_s, const stream_meas *m, stream_record *out)
{
    if (m == NULL || out == NULL) {
        return STREAM_ERR_NULL;
    }
    if (!time_is(t_s, m->t_us)) {
        return STREAM_ERR_VALUE;
    }
    memset(out, 0, sizeof *out);
    out->kind = m->is_prr ? STREAM_REC_PRR : STREAM_REC_PR;
    out->t_s = t_s;
    out->sat_id = m->sat_id;
    to_double3(m->sat_ecef_ft, out->sat_ecef_ft);
    if (m->is_prr) {
        to_double3(m->sat_vel_ecef_fps, out->sat_vel_ecef_fps);
    }
    out->z = (double)m->z;
    return STREAM_OK;
}

stream_status stream_record_to_baro(const stream_record *rec, stream_baro *out)
{
    int64_t t_us = 0;
    if (rec == NULL || out == NULL) {
        return STREAM_ERR_NULL;
    }
    if (rec->kind != STREAM_REC_BARO) {
        return STREAM_ERR_KIND;
    }
    if (stream_time_to_us(rec->t_s, &t_us) != STREAM_OK) {
        return STREAM_ERR_VALUE;
    }
    out->t_us = t_us;
    out->z_ft = (igi_real)rec->z;
    return STREAM_OK;
}

igi_status stream_baro_apply(igi_filter *f, const stream_baro *b, igi_meas_result *res)
{
    if (b == NULL) {
        return IGI_ERR_NULL;
    }
    return igi_filter_baro_altitude(f, b->t_us, b->z_ft, res);
}

stream_status stream_record_from_baro(double t_s, const stream_baro *b, stream_record *out)
{
    if (b == NULL || out == NULL) {
        return STREAM_ERR_NULL;
    }
    if (!time_is(t_s, b->t_us)) {
        return STREAM_ERR_VALUE;
    }
    memset(out, 0, sizeof *out);
    out->kind = STREAM_REC_BARO;
    out->t_s = t_s;
    out->z = (double)b->z_ft;
    return STREAM_OK;
}
