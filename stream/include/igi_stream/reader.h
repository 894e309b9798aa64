/*
 * reader.h -- reader of the filter input stream (docs/filter_inputs.md).
 *
 * Not flight code: it uses strtod and snprintf and always computes in double
 * (whatever igi_real is).  A stream is read from a file (reader_file.c) or
 * from a text buffer in memory (a target that links the stream in as data);
 * each call returns the next record.
 *
 * Checks: the first record is `stream 1`; `design` at most once, before
 * `init`; `init` exactly once, before any other record; every field present,
 * no extra field, every number finite; `dt_s > 0` in `ins`.  An error gives
 * a message naming the line, and the reader stays in the error state.
 */
#ifndef IGI_STREAM_READER_H
#define IGI_STREAM_READER_H

#include <stddef.h>
#include <stdio.h>

#include "igi_stream/record.h"

/* Longest line accepted, characters (a line of 12 %.17g fields is ~300). */
#define STREAM_MAX_LINE 1024
#define STREAM_MSG_LEN  192

/* Result of stream_reader_next(). */
enum stream_result {
    STREAM_ERROR  = -1, /* malformed input or I/O failure: see reader->msg */
    STREAM_END    = 0,  /* no more records                                 */
    STREAM_RECORD = 1   /* *rec holds the next record                      */
};

typedef struct stream_reader stream_reader;
struct stream_reader {
    /* Line source: a file (reader_file.c) or memory (buf). */
    int (*read_line)(stream_reader *r, char out[STREAM_MAX_LINE + 2]);
    void (*close_source)(stream_reader *r);
    FILE *fp;                       /* file source, or NULL                 */
    int io_error;                   /* set by a file source on read error   */
    const char *buf;                /* memory source, or NULL               */
    size_t len, pos;
    long line;                      /* lines consumed so far                */
    int seen_version, seen_design, seen_init, failed;
    char name[64];                  /* source name for messages             */
    char msg[STREAM_MSG_LEN];       /* last error, "" if none               */
};

/* Open a stream file (reader_file.c: needs file I/O, which the
 * bare-metal runtime may not have).  Returns 0, or -1 with r->msg set and
 * the reader failed. */
int stream_reader_open_file(stream_reader *r, const char *path);

/* Read from `len` bytes of text at `text` (not copied; must outlive r). */
void stream_reader_open_mem(stream_reader *r, const char *text, size_t len, const char *name);

/* Next record: STREAM_RECORD, STREAM_END or STREAM_ERROR (message in r->msg). */
int stream_reader_next(stream_reader *r, stream_record *rec);

/* Clear r and name its source (for line-source implementations). */
void stream_reader_reset(stream_reader *r, const char *name);

/* Close a file source (no-op for memory); safe to call twice. */
void stream_reader_close(stream_reader *r);

/*
 * Parse one line's content without order checks.  Returns 1 and fills *rec
 * for a record, 0 for a blank or comment-only line, -1 on error with a
 * message in msg (msg_len bytes).  rec->line is left to the caller.
 */
int stream_parse_line(const char *line, stream_record *rec, char *msg, size_t msg_len);

#endif /* IGI_STREAM_READER_H */
