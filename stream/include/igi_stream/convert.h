/*
 * convert.h -- the one conversion between stream records (double) and the
 * filter's API (igi/filter.h, igi_real): init -> igi_nav_state, ins ->
 * igi_ins_sample, pr/prr -> the arguments of igi_filter_pseudorange /
 * igi_filter_range_rate, baro -> those of igi_filter_baro_altitude, and
 * back for the writer.  Each value is converted
 * by a plain cast, so a double build gets the stream's bits and a float
 * build the nearest float; igi_real -> double is exact.  Time is the one
 * exception: the stream's double seconds t_s become the API's integer
 * microseconds t_us here and nowhere else (stream_time_to_us), exact on
 * every build.
 *
 * No allocation and no I/O: the target replay links it.
 */
#ifndef IGI_STREAM_CONVERT_H
#define IGI_STREAM_CONVERT_H

#include "igi/filter.h"
#include "igi_stream/record.h"

/* The call arguments of one scalar GPS measurement (pr or prr record). */
typedef struct stream_meas {
    int is_prr;                    /* 0: pseudo-range (ft), 1: range rate (ft/s) */
    int sat_id;
    int64_t t_us;                  /* the record's time tag, us */
    igi_real sat_ecef_ft[3];
    igi_real sat_vel_ecef_fps[3];  /* prr only (pr: 0) */
    igi_real z;                    /* measured minus computed */
} stream_meas;

/* The call arguments of one baro measurement (baro record):
 * igi_filter_baro_altitude(f, t_us, z_ft, ...). */
typedef struct stream_baro {
    int64_t t_us;                  /* the record's time tag, us */
    igi_real z_ft;                 /* baro-indicated minus INS-indicated altitude */
} stream_baro;

/* Largest |t_s| * 1e6 a time converts from: 2^63 (int64's range). */
#define STREAM_MAX_ABS_TIME_US 9.2233720368547758e18

/* *t_us = the nearest integer of t_s * 1e6 (ties away from zero).
 * STREAM_OK, STREAM_ERR_NULL, STREAM_ERR_VALUE (t_s not finite, or |t_s
 * 1e6| not below STREAM_MAX_ABS_TIME_US; *t_us untouched). */
stream_status stream_time_to_us(double t_s, int64_t *t_us);

/* init record -> *out.  STREAM_OK, STREAM_ERR_NULL, STREAM_ERR_KIND (not
 * init), STREAM_ERR_VALUE (its time, as stream_time_to_us). */
stream_status stream_record_to_nav_state(const stream_record *rec, igi_nav_state *out);

/* ins record -> *out.  STREAM_OK, STREAM_ERR_NULL, STREAM_ERR_KIND (not
 * ins), STREAM_ERR_VALUE (its time, as stream_time_to_us). */
stream_status stream_record_to_ins_sample(const stream_record *rec, igi_ins_sample *out);

/* pr or prr record -> *out (t_us its time tag).  STREAM_OK,
 * STREAM_ERR_NULL, STREAM_ERR_KIND (neither pr nor prr), STREAM_ERR_VALUE
 * (its time, as stream_time_to_us). */
stream_status stream_record_to_meas(const stream_record *rec, stream_meas *out);

/* baro record -> *out.  STREAM_OK, STREAM_ERR_NULL, STREAM_ERR_KIND (not
 * baro), STREAM_ERR_VALUE (its time, as stream_time_to_us). */
stream_status stream_record_to_baro(const stream_record *rec, stream_baro *out);

/* igi_filter_baro_altitude of b on f, tagged b->t_us; returns that call's
 * status (IGI_ERR_NULL when b is NULL). */
igi_status stream_baro_apply(igi_filter *f, const stream_baro *b, igi_meas_result *res);

/* igi_filter_pseudorange (pr) or igi_filter_range_rate (prr) of m on f,
 * tagged m->t_us; returns that call's status (IGI_ERR_NULL when m is NULL). */
igi_status stream_meas_apply(igi_filter *f, const stream_meas *m, igi_meas_result *res);

/* The reverse, for writers: an init record from *nav, an ins record from
 * *s, a pr/prr record from *m, a baro record from *b, each at the stream time t_s (seconds, the
 * writer's own clock, so that the text keeps its digits), which must be
 * the value's tag: stream_time_to_us(t_s) == its t_us.  STREAM_OK,
 * STREAM_ERR_NULL, STREAM_ERR_VALUE (t_s not convertible or not the tag;
 * out untouched). */
stream_status stream_record_from_nav_state(double t_s, const igi_nav_state *nav,
                                           stream_record *out);
stream_status stream_record_from_ins_sample(double t_s, const igi_ins_sample *s,
                                            stream_record *out);
stream_status stream_record_from_meas(double t_s, const stream_meas *m, stream_record *out);
stream_status stream_record_from_baro(double t_s, const stream_baro *b, stream_record *out);

#endif /* IGI_STREAM_CONVERT_H */
