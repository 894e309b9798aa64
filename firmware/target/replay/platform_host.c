/*
 * platform_host.c -- replay platform for the host: stdio files and the
 * process's argv.  No instruction counts and no stack painting (the host
 * replay exists to produce the reference outputs the target is compared to).
 */
#include "replay_platform.h"

#include <stdio.h>

#define RP_MAX_FILES 20 /* the pack, and per filter (8) its out and counts files */

static FILE *files[RP_MAX_FILES];

const char *rp_platform_name(void)
{
#if defined(__x86_64__)
    return "x86_64";
#elif defined(__aarch64__)
    return "aarch64";
#else
    return "host";
#endif
}

void rp_print(const char *s)
{
    /* the console: a failed write has no one to be reported to */
    (void)fputs(s, stdout);
    (void)fflush(stdout);
}

static int open_mode(const char *path, const char *mode)
{
    int h;
    for (h = 0; h < RP_MAX_FILES; h++) {
        if (files[h] == NULL) {
            files[h] = fopen(path, mode);
            return files[h] != NULL ? h : -1;
        }
    }
    return -1;
}

int rp_open_read(const char *path)
{
    return open_mode(path, "rb");
}

int rp_open_write(const char *path)
{
    return open_mode(path, "wb");
}

static FILE *file_of(int h)
{
    return (h >= 0 && h < RP_MAX_FILES) ? files[h] : NULL;
}

long rp_read(int handle, void *buf, size_t len)
{
    FILE *fp = file_of(handle);
    size_t got;
    if (fp == NULL) {
        return -1;
    }
    got = fread(buf, 1u, len, fp);
    if (got < len && ferror(fp)) {
        return -1;
    }
    return (long)got;
}

int rp_write(int handle, const void *buf, size_t len)
{
    FILE *fp = file_of(handle);
    if (fp == NULL) {
        return -1;
    }
    return fwrite(buf, 1u, len, fp) == len ? 0 : -1;
}

int rp_close(int handle)
{
    FILE *fp = file_of(handle);
    int rc;
    if (fp == NULL) {
        return -1;
    }
    rc = fclose(fp);
    files[handle] = NULL;
    return rc == 0 ? 0 : -1;
}

int rp_measure_init(char *buf, size_t len)
{
    if (len > 0u) {
        buf[0] = '\0';
    }
    return 0;
}

igi_status rp_measure(rp_thunk thunk, void *ctx, rp_measurement *m)
{
    m->instructions = 0u;
    m->stack_bytes = 0u;
    m->stack_overflowed = 0;
    return thunk(ctx);
}

int main(int argc, char **argv)
{
    return replay_main(argc, argv);
}
