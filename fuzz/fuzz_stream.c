/*
 * fuzz_stream.c -- the filter input stream reader (stream/src/reader.c)
 * on arbitrary bytes, from memory, record by record to the end or the
 * first error.  Properties (igi_stream/reader.h, pack.h, writer.h): every
 * call returns STREAM_RECORD, STREAM_END or STREAM_ERROR; an error has a
 * NUL-terminated, non-empty message and the reader stays failed; the
 * number of records is bounded by the number of lines; every record read
 * is one the writer formats (stream_format_record: "a stream written is a
 * stream readable", and back), to a line that parses to the same record
 * (packed bytes equal: %.17g is exact), and a packed record unpacks to one
 * that packs to the same bytes.
 */
#include <string.h>

#include "fuzz.h"
#include "igi_stream/pack.h"
#include "igi_stream/reader.h"
#include "igi_stream/writer.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    stream_reader rd;
    stream_record rec, back;
    unsigned char pk[STREAM_PACK_RECORD_BYTES], pk2[STREAM_PACK_RECORD_BYTES];
    char line[STREAM_MAX_LINE + 2], msg[STREAM_MSG_LEN];
    size_t lines = 1u, i, n_rec = 0;
    int st;

    for (i = 0; i < size; ++i) {
        lines += (data[i] == '\n') ? 1u : 0u;
    }
    stream_reader_open_mem(&rd, (const char *)data, size, "fuzz");
    for (;;) {
        memset(&rec, 0, sizeof rec);
        st = stream_reader_next(&rd, &rec);
        FUZZ_CHECK(st == STREAM_RECORD || st == STREAM_END || st == STREAM_ERROR,
                   "a documented result");
        if (st != STREAM_RECORD) {
            break;
        }
        n_rec++;
        FUZZ_CHECK(n_rec <= lines, "at most one record per line");
        FUZZ_CHECK(stream_format_record(&rec, line, sizeof line, NULL) == STREAM_OK,
                   "a record read is a record the writer writes");
        memset(&back, 0, sizeof back);
        FUZZ_CHECK(stream_parse_line(line, &back, msg, sizeof msg) == 1 &&
                   back.kind == rec.kind && back.design == rec.design &&
                   back.linearization == rec.linearization, "a formatted record reads back");
        if (stream_pack_record(&rec, pk) == STREAM_OK) {
            FUZZ_CHECK(stream_pack_record(&back, pk2) == STREAM_OK &&
                       memcmp(pk, pk2, sizeof pk) == 0, "the text round trip is exact");
            memset(&back, 0, sizeof back);
            FUZZ_CHECK(stream_unpack_record(pk, &back) == STREAM_OK, "a packed record unpacks");
            FUZZ_CHECK(stream_pack_record(&back, pk2) == STREAM_OK &&
                       memcmp(pk, pk2, sizeof pk) == 0, "the pack round trip is exact");
        }
    }
    if (st == STREAM_ERROR) {
        FUZZ_CHECK(memchr(rd.msg, '\0', sizeof rd.msg) != NULL && rd.msg[0] != '\0',
                   "an error has a message");
        FUZZ_CHECK(stream_reader_next(&rd, &rec) == STREAM_ERROR, "the reader stays failed");
    }
    stream_reader_close(&rd);
    return 0;
}
