/*
 * platform_semihost.c -- replay platform for the bare-metal target under
 * qemu-system-arm: files through ARM semihosting (firmware/target/
 * igi_semihost.c), the command line through SYS_GET_CMDLINE (qemu
 * -semihosting-config ...,arg=...), instruction counts through
 * insn_counter.c (run qemu with -icount shift=0) and the stack depth of each
 * measured call by painting the stack below the caller.
 */
#include "replay_platform.h"

#include <string.h>

#include "igi_semihost.h"
#include "insn_counter.h"

int main(void);

#ifndef RP_PLATFORM_NAME
#if defined(__ARM_FP) && (__ARM_FP & 0x8)
#define RP_PLATFORM_NAME "cortex-m-dp"
#else
#define RP_PLATFORM_NAME "cortex-m-sp"
#endif
#endif

#define SYS_GET_CMDLINE 0x15
#define RP_MAX_ARGS 24
#define RP_CMDLINE_BYTES 1024

/* Stack painting: RP_PAINT_BYTES below the SP of rp_measure. */
#define RP_PAINT_BYTES 4096u
#define RP_PAINT_WORD 0xC5A3E1F7u

static int semihost_call(int op, const void *arg)
{
    register int r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

const char *rp_platform_name(void)
{
    return RP_PLATFORM_NAME;
}

void rp_print(const char *s)
{
    igi_semihost_write0(s);
}

int rp_open_read(const char *path)
{
    return igi_semihost_open(path, "rb");
}

int rp_open_write(const char *path)
{
    return igi_semihost_open(path, "wb");
}

long rp_read(int handle, void *buf, size_t len)
{
    return igi_semihost_read(handle, buf, len);
}

int rp_write(int handle, const void *buf, size_t len)
{
    return igi_semihost_write(handle, buf, len);
}

int rp_close(int handle)
{
    return igi_semihost_close(handle) == 0 ? 0 : -1;
}

/* ---- measurement ------------------------------------------------------- */

static uint32_t empty_insns; /* cost of measuring an empty thunk */

static igi_status empty_thunk(void *ctx)
{
    (void)ctx;
    return IGI_OK;
}

static void put_kv(char *buf, size_t len, const char *key, uint32_t v)
{
    char num[12];
    size_t used = strlen(buf), kl = strlen(key), nl, i = sizeof num - 1u;
    num[i] = '\0';
    do {
        num[--i] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v != 0u);
    nl = strlen(num + i);
    if (used + kl + nl + 3u > len) {
        return;
    }
    memcpy(buf + used, key, kl);
    buf[used + kl] = '=';
    memcpy(buf + used + kl + 1u, num + i, nl);
    buf[used + kl + 1u + nl] = '\n';
    buf[used + kl + 2u + nl] = '\0';
}

int rp_measure_init(char *buf, size_t len)
{
    ic_validation v;
    rp_measurement m;

    if (len > 0u) {
        buf[0] = '\0';
    }
    empty_insns = 0u;
    if (ic_calibrate() != 0) {
        put_kv(buf, len, "icount", 0u);
        return 0;
    }
    ic_validate(&v);
    (void)rp_measure(empty_thunk, NULL, &m);
    empty_insns = m.instructions;
    put_kv(buf, len, "icount", 1u);
    put_kv(buf, len, "ns_per_tick", IC_NS_PER_TICK);
    put_kv(buf, len, "probe_overhead", v.overhead);
    put_kv(buf, len, "validation_regions", v.n_regions);
    put_kv(buf, len, "validation_max_abs_err", v.max_abs_err);
    put_kv(buf, len, "validation_sum_abs_err", v.sum_abs_err);
    put_kv(buf, len, "validation_fp_diff", v.fp_diff);
    put_kv(buf, len, "validation_fp_expected", v.fp_expected);
    put_kv(buf, len, "empty_thunk_insns", empty_insns);
    return 1;
}

igi_status rp_measure(rp_thunk thunk, void *ctx, rp_measurement *m)
{
    uint32_t sp, i, n_words = RP_PAINT_BYTES / 4u;
    volatile uint32_t *low;
    ic_mark mark;
    uint32_t insns = 0u;
    igi_status rc;

    __asm__ volatile("mov %0, sp" : "=r"(sp));
    low = (volatile uint32_t *)(sp - RP_PAINT_BYTES);
    for (i = 0u; i < n_words; i++) {
        low[i] = RP_PAINT_WORD;
    }
    if (ic_valid()) {
        mark = ic_begin();
        rc = thunk(ctx);
        insns = ic_end(mark);
    } else {
        rc = thunk(ctx);
    }
    for (i = 0u; i < n_words && low[i] == RP_PAINT_WORD; i++) {
    }
    m->stack_overflowed = (i == 0u);
    m->stack_bytes = RP_PAINT_BYTES - 4u * i;
    m->instructions = ic_valid() ? (insns > empty_insns ? insns - empty_insns : 0u) : 0u;
    return rc;
}

/* ---- entry --------------------------------------------------------------- */

static char cmdline[RP_CMDLINE_BYTES];
static char *argv_buf[RP_MAX_ARGS + 1];

int main(void)
{
    unsigned int block[2];
    int argc = 0;
    char *p;

    block[0] = (unsigned int)(size_t)cmdline;
    block[1] = (unsigned int)(sizeof cmdline - 1u);
    if (semihost_call(SYS_GET_CMDLINE, block) != 0) {
        cmdline[0] = '\0';
    } else {
        cmdline[block[1] < sizeof cmdline ? block[1] : sizeof cmdline - 1u] = '\0';
    }
    /* Split on spaces (paths with spaces are not supported). */
    p = cmdline;
    while (*p != '\0' && argc < RP_MAX_ARGS) {
        while (*p == ' ') {
            *p++ = '\0';
        }
        if (*p == '\0') {
            break;
        }
        argv_buf[argc++] = p;
        while (*p != '\0' && *p != ' ') {
            p++;
        }
    }
    argv_buf[argc] = NULL;
    return replay_main(argc, argv_buf);
}
