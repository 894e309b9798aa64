/*
 * writer.h -- writer of the filter input stream (docs/filter_inputs.md):
 * every number with %.17g, so that each double (and each float, widened
 * exactly) survives the round trip through the reader bit for bit.
 *
 * stream_format_record formats into memory (no FILE); the stream_write_*
 * functions write one line to a FILE.  The typed writers take the filter's
 * API values (convert.h) and write what a producer fed, or would feed, to
 * the filter.
 */
#ifndef IGI_STREAM_WRITER_H
#define IGI_STREAM_WRITER_H

#include <stddef.h>
#include <stdio.h>

#include "igi_stream/convert.h"
#include "igi_stream/record.h"

/* Longest formatted record, bytes with the newline (12 fields of at most 24
 * characters and the keyword). */
#define STREAM_LINE_BYTES 400

/* Format rec as one line with its newline into buf (NUL-terminated); *len
 * (when not NULL) gets the line's length.  rec->line is ignored.  Only what
 * the reader accepts is written, so a stream written is a stream readable.
 * STREAM_OK, STREAM_ERR_NULL, STREAM_ERR_KIND (an unknown kind, a design
 * letter outside A..D or a linearization outside the enum), STREAM_ERR_VALUE
 * (a field of the kind not finite, an ins dt_s not > 0, a sat_id outside
 * 0..STREAM_SAT_ID_MAX; buf holds "" then), STREAM_ERR_SPACE (buf_len too
 * small; buf holds "" then). */
stream_status stream_format_record(const stream_record *rec, char *buf, size_t buf_len,
                                   size_t *len);

/* Write rec as one line.  The codes of stream_format_record, and
 * STREAM_ERR_IO when fp refuses it. */
stream_status stream_write_record(FILE *fp, const stream_record *rec);

/* "# text\n".  STREAM_OK, STREAM_ERR_NULL, STREAM_ERR_VALUE (text holds a
 * newline, which would end the comment; nothing written), STREAM_ERR_IO. */
stream_status stream_write_comment(FILE *fp, const char *text);

/* "stream 1".  STREAM_OK, STREAM_ERR_NULL, STREAM_ERR_IO. */
stream_status stream_write_version(FILE *fp);

/* "design <design> linearization <word>".  The codes of stream_write_record. */
stream_status stream_write_design(FILE *fp, char design, igi_linearization lin);

/* init, ins, tu, pr/prr, baro records from the filter's API values at the
 * stream time t_s (seconds; for init, ins and pr/prr it must convert to the
 * value's t_us, convert.h; baro: its time tag).  The codes of stream_write_record, and those of
 * stream_record_from_*. */
stream_status stream_write_init(FILE *fp, double t_s, const igi_nav_state *nav0);
stream_status stream_write_ins(FILE *fp, double t_s, const igi_ins_sample *s);
stream_status stream_write_tu(FILE *fp, double t_s);
stream_status stream_write_meas(FILE *fp, double t_s, const stream_meas *m);
stream_status stream_write_baro(FILE *fp, double t_s, const stream_baro *b);

#endif /* IGI_STREAM_WRITER_H */
