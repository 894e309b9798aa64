/*
 * pack.c -- the packed form of the filter input stream (pack.h).
 */
#include "igi_stream/pack.h"

#include <string.h>

static void put_u32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v & 0xFFu);
    p[1] = (unsigned char)((v >> 8) & 0xFFu);
    p[2] = (unsigned char)((v >> 16) & 0xFFu);
    p[3] = (unsigned char)((v >> 24) & 0xFFu);
}

static uint32_t get_u32(const unsigned char *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) |
           ((uint32_t)p[3] << 24);
}

static void put_f64(unsigned char *p, double d)
{
    uint64_t bits;
    int i;
    memcpy(&bits, &d, sizeof bits);
    for (i = 0; i < 8; i++) {
        p[i] = (unsigned char)((bits >> (8 * i)) & 0xFFu);
    }
}

static double get_f64(const unsigned char *p)
{
    uint64_t bits = 0u;
    double d;
    int i;
    for (i = 7; i >= 0; i--) {
        bits = (bits << 8) | (uint64_t)p[i];
    }
    memcpy(&d, &bits, sizeof d);
    return d;
}

stream_status stream_pack_header_write(const stream_pack_header *h,
                                       unsigned char out[STREAM_PACK_HEADER_BYTES])
{
    if (h == NULL || out == NULL) {
        return STREAM_ERR_NULL;
    }
    memset(out, 0, STREAM_PACK_HEADER_BYTES);
    memcpy(out, STREAM_PACK_MAGIC, sizeof STREAM_PACK_MAGIC);
    put_u32(out + 8, STREAM_PACK_VERSION);
    put_u32(out + 12, STREAM_PACK_RECORD_BYTES);
    put_f64(out + 16, 1.5);
    put_u32(out + 24, h->n_records);
    out[28] = (unsigned char)h->design;
    out[29] = (unsigned char)h->linearization;
    return STREAM_OK;
}

stream_status stream_pack_header_read(const unsigned char in[STREAM_PACK_HEADER_BYTES],
                                      stream_pack_header *h)
{
    if (in == NULL || h == NULL) {
        return STREAM_ERR_NULL;
    }
    if (memcmp(in, STREAM_PACK_MAGIC, sizeof STREAM_PACK_MAGIC) != 0 ||
        get_u32(in + 8) != STREAM_PACK_VERSION ||
        get_u32(in + 12) != STREAM_PACK_RECORD_BYTES || get_f64(in + 16) != 1.5) {
        return STREAM_ERR_FORMAT;
    }
    h->n_records = get_u32(in + 24);
    h->design = (char)in[28];
    h->linearization = (igi_linearization)in[29];
    return STREAM_OK;
}

/* The fields of rec in the packed order; the kind's pack code, 0 if none. */
static uint32_t fields_of(const stream_record *r, double f[STREAM_PACK_FIELDS])
{
    memset(f, 0, STREAM_PACK_FIELDS * sizeof f[0]);
    f[0] = r->t_s;
    switch (r->kind) {
    case STREAM_REC_INIT:
        f[1] = r->lat_rad;
        f[2] = r->lon_rad;
        f[3] = r->alt_ft;
        memcpy(&f[4], r->v_enu_fps, sizeof r->v_enu_fps);
        f[7] = r->wander_rad;
        return STREAM_PACK_INIT;
    case STREAM_REC_INS:
        f[1] = r->dt_s;
        f[2] = r->lat_rad;
        f[3] = r->lon_rad;
        f[4] = r->alt_ft;
        memcpy(&f[5], r->v_enu_fps, sizeof r->v_enu_fps);
        memcpy(&f[8], r->dv_enu_fps, sizeof r->dv_enu_fps);
        f[11] = r->wander_rad;
        return STREAM_PACK_INS;
    case STREAM_REC_TU:
        return STREAM_PACK_TU;
    case STREAM_REC_PR:
        memcpy(&f[1], r->sat_ecef_ft, sizeof r->sat_ecef_ft);
        f[4] = r->z;
        return STREAM_PACK_PR;
    case STREAM_REC_PRR:
        memcpy(&f[1], r->sat_ecef_ft, sizeof r->sat_ecef_ft);
        memcpy(&f[4], r->sat_vel_ecef_fps, sizeof r->sat_vel_ecef_fps);
        f[7] = r->z;
        return STREAM_PACK_PRR;
    case STREAM_REC_BARO:
        f[1] = r->z;
        return STREAM_PACK_BARO;
    case STREAM_REC_VERSION:
    case STREAM_REC_DESIGN:
    default:
        return 0u;
    }
}

stream_status stream_pack_record(const stream_record *rec,
                                 unsigned char out[STREAM_PACK_RECORD_BYTES])
{
    double f[STREAM_PACK_FIELDS];
    uint32_t kind, j;
    int is_meas;
    if (rec == NULL || out == NULL) {
        return STREAM_ERR_NULL;
    }
    kind = fields_of(rec, f);
    if (kind == 0u) {
        return STREAM_ERR_KIND;
    }
    is_meas = (kind == STREAM_PACK_PR || kind == STREAM_PACK_PRR);
    memset(out, 0, STREAM_PACK_RECORD_BYTES);
    put_u32(out, kind);
    put_u32(out + 4, (uint32_t)(is_meas ? rec->sat_id : 0));
    for (j = 0u; j < STREAM_PACK_FIELDS; j++) {
        put_f64(out + 8u + (size_t)8u * j, f[j]);
    }
    return STREAM_OK;
}

/* The record of kind from the packed fields f. */
static void record_of(uint32_t kind, const double f[STREAM_PACK_FIELDS], stream_record *r)
{
    r->t_s = f[0];
    if (kind == STREAM_PACK_INIT) {
        r->kind = STREAM_REC_INIT;
        r->lat_rad = f[1];
        r->lon_rad = f[2];
        r->alt_ft = f[3];
        memcpy(r->v_enu_fps, &f[4], sizeof r->v_enu_fps);
        r->wander_rad = f[7];
    } else if (kind == STREAM_PACK_INS) {
        r->kind = STREAM_REC_INS;
        r->dt_s = f[1];
        r->lat_rad = f[2];
        r->lon_rad = f[3];
        r->alt_ft = f[4];
        memcpy(r->v_enu_fps, &f[5], sizeof r->v_enu_fps);
        memcpy(r->dv_enu_fps, &f[8], sizeof r->dv_enu_fps);
        r->wander_rad = f[11];
    } else if (kind == STREAM_PACK_TU) {
        r->kind = STREAM_REC_TU;
    } else if (kind == STREAM_PACK_BARO) {
        r->kind = STREAM_REC_BARO;
        r->z = f[1];
    } else if (kind == STREAM_PACK_PR) {
        r->kind = STREAM_REC_PR;
        memcpy(r->sat_ecef_ft, &f[1], sizeof r->sat_ecef_ft);
        r->z = f[4];
    } else {
        r->kind = STREAM_REC_PRR;
        memcpy(r->sat_ecef_ft, &f[1], sizeof r->sat_ecef_ft);
        memcpy(r->sat_vel_ecef_fps, &f[4], sizeof r->sat_vel_ecef_fps);
        r->z = f[7];
    }
}

stream_status stream_unpack_record(const unsigned char in[STREAM_PACK_RECORD_BYTES],
                                   stream_record *rec)
{
    double f[STREAM_PACK_FIELDS];
    uint32_t kind, j;
    if (in == NULL || rec == NULL) {
        return STREAM_ERR_NULL;
    }
    kind = get_u32(in);
    if (kind < STREAM_PACK_INIT || kind > STREAM_PACK_BARO) {
        return STREAM_ERR_FORMAT;
    }
    for (j = 0u; j < STREAM_PACK_FIELDS; j++) {
        f[j] = get_f64(in + 8u + (size_t)8u * j);
    }
    memset(rec, 0, sizeof *rec);
    record_of(kind, f, rec);
    if (kind == STREAM_PACK_PR || kind == STREAM_PACK_PRR) {
        rec->sat_id = (int)(int32_t)get_u32(in + 4);
    }
    return STREAM_OK;
}
