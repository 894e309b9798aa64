/*
 * writer.c -- writer of the filter input stream (writer.h).
 */
#include "igi_stream/writer.h"

#include <math.h>
#include <string.h>

#define G17 " %.17g"

/* snprintf's result -> status, with buf emptied when it did not fit. */
static stream_status fitted(int w, char *buf, size_t buf_len, size_t *len)
{
    if (w < 0 || (size_t)w >= buf_len) {
        buf[0] = '\0';
        return STREAM_ERR_SPACE;
    }
    if (len != NULL) {
        *len = (size_t)w;
    }
    return STREAM_OK;
}

static int finite_all(const double *v, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(v[i])) {
            return 0;
        }
    }
    return 1;
}

static int nav_readable(const stream_record *r)
{
    return isfinite(r->lat_rad) && isfinite(r->lon_rad) && isfinite(r->alt_ft) &&
           finite_all(r->v_enu_fps, 3u) && isfinite(r->wander_rad);
}

static int pr_readable(const stream_record *r)
{
    return r->sat_id >= 0 && r->sat_id <= STREAM_SAT_ID_MAX && finite_all(r->sat_ecef_ft, 3u) &&
           isfinite(r->z);
}

/* 1 when every field the kind (init..baro) writes is one the reader accepts. */
static int values_readable(const stream_record *r)
{
    if (!isfinite(r->t_s)) {
        return 0;
    }
    switch (r->kind) {
    case STREAM_REC_INIT:
        return nav_readable(r);
    case STREAM_REC_INS:
        return nav_readable(r) && isfinite(r->dt_s) && r->dt_s > 0.0 &&
               finite_all(r->dv_enu_fps, 3u);
    case STREAM_REC_PR:
        return pr_readable(r);
    case STREAM_REC_PRR:
        return pr_readable(r) && finite_all(r->sat_vel_ecef_fps, 3u);
    case STREAM_REC_BARO:
        return isfinite(r->z);
    default:
        return 1; /* tu: t_s alone */
    }
}

static int format_nav(const stream_record *r, char *buf, size_t n)
{
    if (r->kind == STREAM_REC_INIT) {
        return snprintf(buf, n, "init" G17 G17 G17 G17 G17 G17 G17 G17 "\n", r->t_s,
                        r->lat_rad, r->lon_rad, r->alt_ft, r->v_enu_fps[0], r->v_enu_fps[1],
                        r->v_enu_fps[2], r->wander_rad);
    }
    return snprintf(buf, n, "ins" G17 G17 G17 G17 G17 G17 G17 G17 G17 G17 G17 G17 "\n",
                    r->t_s, r->dt_s, r->lat_rad, r->lon_rad, r->alt_ft, r->v_enu_fps[0],
                    r->v_enu_fps[1], r->v_enu_fps[2], r->dv_enu_fps[0], r->dv_enu_fps[1],
                    r->dv_enu_fps[2], r->wander_rad);
}

static int format_meas(const stream_record *r, char *buf, size_t n)
{
    if (r->kind == STREAM_REC_PR) {
        return snprintf(buf, n, "pr" G17 " %d" G17 G17 G17 G17 "\n", r->t_s, r->sat_id,
                        r->sat_ecef_ft[0], r->sat_ecef_ft[1], r->sat_ecef_ft[2], r->z);
    }
    return snprintf(buf, n, "prr" G17 " %d" G17 G17 G17 G17 G17 G17 G17 "\n", r->t_s,
                    r->sat_id, r->sat_ecef_ft[0], r->sat_ecef_ft[1], r->sat_ecef_ft[2],
                    r->sat_vel_ecef_fps[0], r->sat_vel_ecef_fps[1], r->sat_vel_ecef_fps[2],
                    r->z);
}

stream_status stream_format_record(const stream_record *rec, char *buf, size_t buf_len,
                                   size_t *len)
{
    const char *word;
    int w;
    if (rec == NULL || buf == NULL || buf_len == 0u) {
        return STREAM_ERR_NULL;
    }
    buf[0] = '\0';
    if (rec->kind >= STREAM_REC_INIT && rec->kind <= STREAM_REC_BARO && !values_readable(rec)) {
        return STREAM_ERR_VALUE;
    }
    switch (rec->kind) {
    case STREAM_REC_VERSION:
        w = snprintf(buf, buf_len, "stream %d\n", STREAM_FORMAT_VERSION);
        break;
    case STREAM_REC_DESIGN:
        word = stream_linearization_name(rec->linearization);
        if (word == NULL || rec->design < 'A' || rec->design > STREAM_DESIGN_LAST) {
            return STREAM_ERR_KIND;
        }
        w = snprintf(buf, buf_len, "design %c linearization %s\n", rec->design, word);
        break;
    case STREAM_REC_INIT:
    case STREAM_REC_INS:
        w = format_nav(rec, buf, buf_len);
        break;
    case STREAM_REC_TU:
        w = snprintf(buf, buf_len, "tu" G17 "\n", rec->t_s);
        break;
    case STREAM_REC_PR:
    case STREAM_REC_PRR:
        w = format_meas(rec, buf, buf_len);
        break;
    case STREAM_REC_BARO:
        w = snprintf(buf, buf_len, "baro" G17 G17 "\n", rec->t_s, rec->z);
        break;
    default:
        return STREAM_ERR_KIND;
    }
    return fitted(w, buf, buf_len, len);
}

stream_status stream_write_record(FILE *fp, const stream_record *rec)
{
    char line[STREAM_LINE_BYTES];
    size_t len = 0u;
    stream_status st;
    if (fp == NULL) {
        return STREAM_ERR_NULL;
    }
    st = stream_format_record(rec, line, sizeof line, &len);
    if (st != STREAM_OK) {
        return st;
    }
    return fwrite(line, 1u, len, fp) == len ? STREAM_OK : STREAM_ERR_IO;
}

stream_status stream_write_comment(FILE *fp, const char *text)
{
    if (fp == NULL || text == NULL) {
        return STREAM_ERR_NULL;
    }
    if (strchr(text, '\n') != NULL) {
        return STREAM_ERR_VALUE; /* the rest would be read as a record */
    }
    return fprintf(fp, "# %s\n", text) < 0 ? STREAM_ERR_IO : STREAM_OK;
}

stream_status stream_write_version(FILE *fp)
{
    stream_record r;
    memset(&r, 0, sizeof r);
    r.kind = STREAM_REC_VERSION;
    r.version = STREAM_FORMAT_VERSION;
    return stream_write_record(fp, &r);
}

stream_status stream_write_design(FILE *fp, char design, igi_linearization lin)
{
    stream_record r;
    memset(&r, 0, sizeof r);
    r.kind = STREAM_REC_DESIGN;
    r.design = design;
    r.linearization = lin;
    return stream_write_record(fp, &r);
}

stream_status stream_write_init(FILE *fp, double t_s, const igi_nav_state *nav0)
{
    stream_record r;
    stream_status st = stream_record_from_nav_state(t_s, nav0, &r);
    return st != STREAM_OK ? st : stream_write_record(fp, &r);
}

stream_status stream_write_ins(FILE *fp, double t_s, const igi_ins_sample *s)
{
    stream_record r;
    stream_status st = stream_record_from_ins_sample(t_s, s, &r);
    return st != STREAM_OK ? st : stream_write_record(fp, &r);
}

stream_status stream_write_tu(FILE *fp, double t_s)
{
    stream_record r;
    memset(&r, 0, sizeof r);
    r.kind = STREAM_REC_TU;
    r.t_s = t_s;
    return stream_write_record(fp, &r);
}

stream_status stream_write_meas(FILE *fp, double t_s, const stream_meas *m)
{
    stream_record r;
    stream_status st = stream_record_from_meas(t_s, m, &r);
    return st != STREAM_OK ? st : stream_write_record(fp, &r);
}

stream_status stream_write_baro(FILE *fp, double t_s, const stream_baro *b)
{
    stream_record r;
    stream_status st = stream_record_from_baro(t_s, b, &r);
    return st != STREAM_OK ? st : stream_write_record(fp, &r);
}
