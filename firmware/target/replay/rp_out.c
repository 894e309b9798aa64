/*
 * rp_out.c -- buffered output files of the replay harness (rp_out.h).
 */
#include "rp_out.h"

#include <string.h>

#include "replay_platform.h"
#include "rp_text.h"

#define RP_PATH_BYTES 512

static char path[RP_PATH_BYTES];

void rp_put_u32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v & 0xFFu);
    p[1] = (unsigned char)((v >> 8) & 0xFFu);
    p[2] = (unsigned char)((v >> 16) & 0xFFu);
    p[3] = (unsigned char)((v >> 24) & 0xFFu);
}

static void out_flush(rp_out *o)
{
    if (o->handle >= 0 && o->used > 0u && !o->failed) {
        if (rp_write(o->handle, o->buf, o->used) != 0) {
            o->failed = 1;
        }
    }
    o->used = 0u;
}

void rp_out_put(rp_out *o, const void *data, size_t len)
{
    const unsigned char *p = (const unsigned char *)data;
    while (len > 0u) {
        size_t room = sizeof o->buf - o->used;
        size_t k = len < room ? len : room;
        memcpy(o->buf + o->used, p, k);
        o->used += k;
        p += k;
        len -= k;
        if (o->used == sizeof o->buf) {
            out_flush(o);
        }
    }
}

void rp_out_text(rp_out *o, const char *s)
{
    rp_out_put(o, s, strlen(s));
}

int rp_out_open(rp_out *o, const char *dir, const char *stem, const char *tag,
                const char *ext)
{
    path[0] = '\0';
    rp_cat(path, sizeof path, dir);
    rp_cat(path, sizeof path, "/");
    rp_cat(path, sizeof path, stem);
    rp_cat(path, sizeof path, tag);
    rp_cat(path, sizeof path, ext);
    o->used = 0u;
    o->failed = 0;
    o->handle = rp_open_write(path);
    if (o->handle < 0) {
        rp_print("igi-replay: cannot write ");
        rp_print(path);
        rp_print("\n");
        return -1;
    }
    return 0;
}

int rp_out_close(rp_out *o)
{
    int failed;
    if (o->handle < 0) {
        return 0;
    }
    out_flush(o);
    failed = o->failed;
    if (rp_close(o->handle) != 0) {
        failed = 1;
    }
    o->handle = -1;
    return failed ? -1 : 0;
}
