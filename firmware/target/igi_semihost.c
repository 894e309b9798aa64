/*
 * igi_semihost.c -- ARM semihosting calls (ARM "Semihosting for AArch32 and
 * AArch64", v2.0): operation number in r0, parameter block address in r1,
 * BKPT 0xAB on M-profile; the result comes back in r0.
 */
#include "igi_semihost.h"

#include <string.h>

enum {
    SYS_OPEN = 0x01,
    SYS_CLOSE = 0x02,
    SYS_WRITE0 = 0x04,
    SYS_WRITE = 0x05,
    SYS_READ = 0x06,
    SYS_FLEN = 0x0C,
    SYS_EXIT = 0x18,
    SYS_EXIT_EXTENDED = 0x20
};

#define ADP_STOPPED_APPLICATION_EXIT 0x20026u

static int semihost_call(int op, const void *arg)
{
    register int r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

void igi_semihost_write0(const char *s)
{
    (void)semihost_call(SYS_WRITE0, s);
}

/* ---- Line-buffered console for Unity ----------------------------------- */

static char line_buf[256];
static size_t line_len;

void igi_target_flush(void)
{
    if (line_len > 0u) {
        line_buf[line_len] = '\0';
        igi_semihost_write0(line_buf);
        line_len = 0;
    }
}

void igi_target_putchar(int c)
{
    line_buf[line_len++] = (char)c;
    if (c == '\n' || line_len >= sizeof line_buf - 1u) {
        igi_target_flush();
    }
}

/* ---- Exit ----------------------------------------------------------------- */

void igi_semihost_exit(int code)
{
    /* SYS_EXIT_EXTENDED lets an AArch32 guest pass its exit status; qemu
     * returns `code` as its own exit status. */
    unsigned int block[2];
    igi_target_flush();
    block[0] = ADP_STOPPED_APPLICATION_EXIT;
    block[1] = (unsigned int)code;
    (void)semihost_call(SYS_EXIT_EXTENDED, block);
    /* Not reached under qemu; a debugger without the extension sees this. */
    (void)semihost_call(SYS_EXIT, (const void *)ADP_STOPPED_APPLICATION_EXIT);
    for (;;) {
    }
}

/* ---- Files ---------------------------------------------------------------- */

int igi_semihost_open(const char *path, const char *mode)
{
    /* ISO C fopen modes mapped to semihosting mode numbers. */
    static const char *const modes[] = {"r", "rb", "r+", "r+b", "w", "wb",
                                        "w+", "w+b", "a", "ab", "a+", "a+b"};
    unsigned int block[3];
    unsigned int m;
    for (m = 0; m < sizeof modes / sizeof modes[0]; m++) {
        if (strcmp(mode, modes[m]) == 0) {
            break;
        }
    }
    if (m == sizeof modes / sizeof modes[0]) {
        return -1;
    }
    block[0] = (unsigned int)(size_t)path;
    block[1] = m;
    block[2] = (unsigned int)strlen(path);
    return semihost_call(SYS_OPEN, block);
}

long igi_semihost_read(int handle, void *buf, size_t len)
{
    unsigned int block[3];
    int not_read;
    block[0] = (unsigned int)handle;
    block[1] = (unsigned int)(size_t)buf;
    block[2] = (unsigned int)len;
    not_read = semihost_call(SYS_READ, block);
    if (not_read < 0 || (size_t)not_read > len) {
        return -1;
    }
    return (long)(len - (size_t)not_read);
}

int igi_semihost_write(int handle, const void *buf, size_t len)
{
    unsigned int block[3];
    block[0] = (unsigned int)handle;
    block[1] = (unsigned int)(size_t)buf;
    block[2] = (unsigned int)len;
    return semihost_call(SYS_WRITE, block) == 0 ? 0 : -1;
}

int igi_semihost_close(int handle)
{
    unsigned int block[1];
    block[0] = (unsigned int)handle;
    return semihost_call(SYS_CLOSE, block);
}

long igi_semihost_flen(int handle)
{
    unsigned int block[1];
    block[0] = (unsigned int)handle;
    return (long)semihost_call(SYS_FLEN, block);
}
