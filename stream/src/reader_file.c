/*
 * reader_file.c -- the file line source of the stream reader.  Kept
 * apart from reader.c so that code reading a stream from memory (a
 * bare-metal target without file I/O) does not pull in fopen.
 */
#include <stdio.h>
#include <string.h>

#include "igi_stream/reader.h"

static int file_read_line(stream_reader *r, char out[STREAM_MAX_LINE + 2])
{
    size_t n = 0;
    int got = 0;
    int c;
    while ((c = fgetc(r->fp)) != EOF) {
        got = 1;
        if (c == '\n') {
            break;
        }
        if (n > STREAM_MAX_LINE) {
            return -1;
        }
        out[n++] = (char)c;
    }
    if (c == EOF && ferror(r->fp)) {
        r->io_error = 1;
    }
    out[n] = '\0';
    return got;
}

static void file_close(stream_reader *r)
{
    if (r->fp != NULL) {
        (void)fclose(r->fp);
        r->fp = NULL;
    }
}

int stream_reader_open_file(stream_reader *r, const char *path)
{
    const char *base;
    if (r == NULL) {
        return -1;
    }
    if (path == NULL) {
        stream_reader_reset(r, NULL);
        r->failed = 1;
        (void)snprintf(r->msg, sizeof r->msg, "NULL path");
        return -1;
    }
    base = strrchr(path, '/');
    stream_reader_reset(r, base != NULL ? base + 1 : path);
    r->fp = fopen(path, "r");
    if (r->fp == NULL) {
        r->failed = 1;
        (void)snprintf(r->msg, sizeof r->msg, "cannot open %.150s", path);
        return -1;
    }
    r->read_line = file_read_line;
    r->close_source = file_close;
    return 0;
}
