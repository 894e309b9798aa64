/*
 * igi_stream_pack.c -- igi-stream-pack: convert a text filter input stream
 * (docs/filter_inputs.md) into the packed binary form the replay harness
 * reads (igi_stream/pack.h).  Host only.
 *
 *   igi-stream-pack IN.txt OUT.bin
 *
 * Parsing is the stream library's reader (strtod, double); the packed file
 * holds the resulting doubles bit for bit, so the host and the target
 * replays are fed identical numbers and no decimal conversion runs on the
 * target.  OUT.bin is written as OUT.bin.tmp and renamed when complete: a
 * malformed stream (message with its line, exit 1) leaves OUT.bin as it was.
 */
#include <stdio.h>
#include <string.h>

#define PACK_PATH_BYTES 4096

#include "igi_stream/pack.h"
#include "igi_stream/reader.h"

/* Pack every record of rd after a placeholder header into out; *h gets the
 * count and the design hint.  0, or 1 with a message printed. */
static int pack_all(stream_reader *rd, FILE *out, stream_pack_header *h)
{
    unsigned char head[STREAM_PACK_HEADER_BYTES];
    unsigned char rb[STREAM_PACK_RECORD_BYTES];
    stream_record rec;
    int st;

    memset(head, 0, sizeof head);
    if (fwrite(head, 1u, sizeof head, out) != sizeof head) { /* placeholder */
        (void)fprintf(stderr, "igi-stream-pack: write error\n");
        return 1;
    }
    while ((st = stream_reader_next(rd, &rec)) == STREAM_RECORD) {
        if (rec.kind == STREAM_REC_DESIGN) {
            h->design = rec.design;
            h->linearization = rec.linearization;
            continue;
        }
        if (stream_pack_record(&rec, rb) != STREAM_OK) {
            continue;                      /* the version record */
        }
        if (fwrite(rb, 1u, sizeof rb, out) != sizeof rb) {
            (void)fprintf(stderr, "igi-stream-pack: write error\n");
            return 1;
        }
        h->n_records++;
    }
    if (st == STREAM_ERROR) {
        (void)fprintf(stderr, "igi-stream-pack: %s\n", rd->msg);
        return 1;
    }
    return 0;
}

/* Write the pack of rd to tmp; 0, or 1 with a message printed. */
static int write_pack(stream_reader *rd, const char *tmp, const char *out_path,
                      stream_pack_header *h)
{
    unsigned char head[STREAM_PACK_HEADER_BYTES];
    FILE *out = fopen(tmp, "wb");
    int rc;
    if (out == NULL) {
        (void)fprintf(stderr, "igi-stream-pack: cannot write %s\n", out_path);
        return 1;
    }
    memset(h, 0, sizeof *h);
    rc = pack_all(rd, out, h);
    if (rc != 0) {
        (void)fclose(out);
        return rc;
    }
    (void)stream_pack_header_write(h, head);
    if (fseek(out, 0L, SEEK_SET) != 0 || fwrite(head, 1u, sizeof head, out) != sizeof head) {
        (void)fclose(out);
        (void)fprintf(stderr, "igi-stream-pack: write error\n");
        return 1;
    }
    if (fclose(out) != 0) {
        (void)fprintf(stderr, "igi-stream-pack: write error\n");
        return 1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    static char tmp[PACK_PATH_BYTES];
    stream_reader rd;
    stream_pack_header h;
    int rc, w;

    if (argc != 3) {
        (void)fprintf(stderr, "usage: igi-stream-pack IN.txt OUT.bin\n");
        return 1;
    }
    w = snprintf(tmp, sizeof tmp, "%s.tmp", argv[2]);
    if (w < 0 || (size_t)w >= sizeof tmp) {
        (void)fprintf(stderr, "igi-stream-pack: output path too long\n");
        return 1;
    }
    if (stream_reader_open_file(&rd, argv[1]) != 0) {
        (void)fprintf(stderr, "igi-stream-pack: %s\n", rd.msg);
        return 1;
    }
    rc = write_pack(&rd, tmp, argv[2], &h);
    stream_reader_close(&rd);
    if (rc == 0 && rename(tmp, argv[2]) != 0) {
        (void)fprintf(stderr, "igi-stream-pack: cannot write %s\n", argv[2]);
        rc = 1;
    }
    if (rc != 0) {
        (void)remove(tmp);
        return rc;
    }
    printf("igi-stream-pack: %s -> %s: %lu records\n", argv[1], argv[2],
           (unsigned long)h.n_records);
    return 0;
}
