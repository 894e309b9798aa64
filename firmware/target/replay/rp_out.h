/*
 * rp_out.h -- buffered output files of the replay harness, through the
 * platform's file calls (replay_platform.h), and the little-endian u32
 * encoding of its binary outputs (replay_format.h).
 */
#ifndef IGI_RP_OUT_H
#define IGI_RP_OUT_H

#include <stddef.h>
#include <stdint.h>

#define RP_OUT_BUF_BYTES 8192u

typedef struct rp_out {
    int handle;                    /* -1: not open */
    size_t used;
    int failed;                    /* a write failed: the file is incomplete */
    unsigned char buf[RP_OUT_BUF_BYTES];
} rp_out;

/* Open DIR/<stem><tag><ext> for writing; 0, or -1 with a message printed. */
int rp_out_open(rp_out *o, const char *dir, const char *stem, const char *tag,
                const char *ext);
void rp_out_put(rp_out *o, const void *data, size_t len);
void rp_out_text(rp_out *o, const char *s);
/* Flush and close (no-op when not open); 0, or -1 when a write failed. */
int rp_out_close(rp_out *o);

void rp_put_u32(unsigned char *p, uint32_t v);

#endif /* IGI_RP_OUT_H */
