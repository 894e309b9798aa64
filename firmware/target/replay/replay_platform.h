/*
 * replay_platform.h -- the few services the replay main (replay_main.c)
 * needs from where it runs.  Two implementations:
 *   platform_semihost.c  bare-metal target under qemu: files through ARM
 *                        semihosting, command line through SYS_GET_CMDLINE,
 *                        instruction counts (insn_counter.h), stack painting;
 *   platform_host.c      host: stdio files, argv; no counts, no painting.
 * replay_main.c itself is the same file, compiled unchanged, on both.
 */
#ifndef IGI_REPLAY_PLATFORM_H
#define IGI_REPLAY_PLATFORM_H

#include <stddef.h>
#include <stdint.h>

#include "igi/status.h"

/* Entry point of the replay proper (replay_main.c); the platform's main()
 * calls it with the command line. */
int replay_main(int argc, char **argv);

/* Short name of the platform ("x86_64", "cortex-m4f", "cortex-m7"). */
const char *rp_platform_name(void);

/* Console text (no newline added). */
void rp_print(const char *s);

/* Files: open returns a handle >= 0 or -1; read returns the bytes read
 * (0 at end of file, -1 on error); write returns 0 when all bytes were
 * written, else -1; close returns 0 or -1. */
int rp_open_read(const char *path);
int rp_open_write(const char *path);
long rp_read(int handle, void *buf, size_t len);
int rp_write(int handle, const void *buf, size_t len);
int rp_close(int handle);

/* Instruction counting and stack measurement of one call.  A thunk returns
 * igi_status (not int) so that it compiles to a plain tail call of the API
 * function and adds no stack frame of its own (igi_status is a 1-byte enum
 * on arm-none-eabi, -fshort-enums, so an int return would need a frame). */
typedef igi_status (*rp_thunk)(void *ctx);

typedef struct rp_measurement {
    uint32_t instructions;   /* of the thunk's call (0 when unavailable)    */
    uint32_t stack_bytes;    /* deepest stack use below the caller's SP,
                                measured by painting (0 when unavailable)   */
    int stack_overflowed;    /* 1: the painted area was used up entirely   */
} rp_measurement;

/* Calibrate the counter (target: ic_calibrate + ic_validate).  Returns 1
 * when instruction counts are available.  Writes "key=value\n" lines that
 * describe the method's validation into buf (NUL-terminated, at most len). */
int rp_measure_init(char *buf, size_t len);

/* Run thunk(ctx) and measure it; returns the thunk's return value.  The
 * counts exclude the cost of calling an empty thunk. */
igi_status rp_measure(rp_thunk thunk, void *ctx, rp_measurement *m);

#endif /* IGI_REPLAY_PLATFORM_H */
