/*
 * stream_pack.c -- igi-stream-pack: convert a text filter input stream
 * (docs/filter_inputs.md) into the packed binary form the replay harness
 * reads (replay_format.h).  Host only.
 *
 *   igi-stream-pack IN.txt OUT.bin
 *
 * Parsing is done by tests/common/stream_reader (strtod, double), the reader
 * the host tests use; the packed file holds the resulting doubles bit for
 * bit, so the host and the target replays are fed identical numbers and no
 * decimal conversion (glibc's or newlib's strtod) runs on the target.
 */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "replay_format.h"
#include "stream_reader.h"

static void put_u32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v & 0xFFu);
    p[1] = (unsigned char)((v >> 8) & 0xFFu);
    p[2] = (unsigned char)((v >> 16) & 0xFFu);
    p[3] = (unsigned char)((v >> 24) & 0xFFu);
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

/* Fill a packed record from a stream record; returns 0, or -1 for a record
 * kind that is not packed (version, design: they go to the header). */
static int pack_record(const stream_record *r, unsigned char *out)
{
    double f[RP_PACK_FIELDS];
    uint32_t kind, j;
    memset(f, 0, sizeof f);
    switch (r->kind) {
    case STREAM_REC_INIT:
        kind = RP_REC_INIT;
        f[0] = r->t_s;
        f[1] = r->lat_rad;
        f[2] = r->lon_rad;
        f[3] = r->alt_ft;
        f[4] = r->v_enu_fps[0];
        f[5] = r->v_enu_fps[1];
        f[6] = r->v_enu_fps[2];
        f[7] = r->wander_rad;
        break;
    case STREAM_REC_INS:
        kind = RP_REC_INS;
        f[0] = r->t_s;
        f[1] = r->dt_s;
        f[2] = r->lat_rad;
        f[3] = r->lon_rad;
        f[4] = r->alt_ft;
        f[5] = r->v_enu_fps[0];
        f[6] = r->v_enu_fps[1];
        f[7] = r->v_enu_fps[2];
        f[8] = r->dv_enu_fps[0];
        f[9] = r->dv_enu_fps[1];
        f[10] = r->dv_enu_fps[2];
        f[11] = r->wander_rad;
        break;
    case STREAM_REC_TU:
        kind = RP_REC_TU;
        f[0] = r->t_s;
        break;
    case STREAM_REC_PR:
        kind = RP_REC_PR;
        f[0] = r->t_s;
        f[1] = r->sat_ecef_ft[0];
        f[2] = r->sat_ecef_ft[1];
        f[3] = r->sat_ecef_ft[2];
        f[4] = r->z;
        break;
    case STREAM_REC_PRR:
        kind = RP_REC_PRR;
        f[0] = r->t_s;
        f[1] = r->sat_ecef_ft[0];
        f[2] = r->sat_ecef_ft[1];
        f[3] = r->sat_ecef_ft[2];
        f[4] = r->sat_vel_ecef_fps[0];
        f[5] = r->sat_vel_ecef_fps[1];
        f[6] = r->sat_vel_ecef_fps[2];
        f[7] = r->z;
        break;
    case STREAM_REC_VERSION:
    case STREAM_REC_DESIGN:
    default:
        return -1;
    }
    memset(out, 0, RP_PACK_RECORD_BYTES);
    put_u32(out, kind);
    put_u32(out + 4, (uint32_t)(r->kind == STREAM_REC_PR || r->kind == STREAM_REC_PRR
                                    ? r->sat_id : 0));
    for (j = 0u; j < RP_PACK_FIELDS; j++) {
        put_f64(out + 8u + 8u * j, f[j]);
    }
    return 0;
}

int main(int argc, char **argv)
{
    stream_reader rd;
    stream_record rec;
    unsigned char head[RP_PACK_HEADER_BYTES];
    unsigned char rb[RP_PACK_RECORD_BYTES];
    uint32_t n = 0u;
    FILE *out;
    int st;

    if (argc != 3) {
        fprintf(stderr, "usage: igi-stream-pack IN.txt OUT.bin\n");
        return 1;
    }
    if (stream_reader_open_file(&rd, argv[1]) != 0) {
        fprintf(stderr, "igi-stream-pack: %s\n", rd.msg);
        return 1;
    }
    out = fopen(argv[2], "wb");
    if (out == NULL) {
        fprintf(stderr, "igi-stream-pack: cannot write %s\n", argv[2]);
        stream_reader_close(&rd);
        return 1;
    }
    memset(head, 0, sizeof head);
    if (fwrite(head, 1u, sizeof head, out) != sizeof head) { /* placeholder */
        fprintf(stderr, "igi-stream-pack: write error\n");
        return 1;
    }
    memcpy(head, RP_PACK_MAGIC, sizeof RP_PACK_MAGIC);
    put_u32(head + 8, RP_FORMAT_VERSION);
    put_u32(head + 12, RP_PACK_RECORD_BYTES);
    put_f64(head + 16, 1.5);

    while ((st = stream_reader_next(&rd, &rec)) == STREAM_RECORD) {
        if (rec.kind == STREAM_REC_DESIGN) {
            head[28] = (unsigned char)rec.design;
            head[29] = (unsigned char)rec.linearization;
            continue;
        }
        if (pack_record(&rec, rb) != 0) {
            continue;
        }
        if (fwrite(rb, 1u, sizeof rb, out) != sizeof rb) {
            fprintf(stderr, "igi-stream-pack: write error\n");
            return 1;
        }
        n++;
    }
    if (st == STREAM_ERROR) {
        fprintf(stderr, "igi-stream-pack: %s\n", rd.msg);
        stream_reader_close(&rd);
        fclose(out);
        return 1;
    }
    stream_reader_close(&rd);
    put_u32(head + 24, n);
    if (fseek(out, 0L, SEEK_SET) != 0 || fwrite(head, 1u, sizeof head, out) != sizeof head ||
        fclose(out) != 0) {
        fprintf(stderr, "igi-stream-pack: write error\n");
        return 1;
    }
    printf("igi-stream-pack: %s -> %s: %lu records\n", argv[1], argv[2], (unsigned long)n);
    return 0;
}
