/*
 * insn_counter.h -- count the instructions a piece of code executes on the
 * emulated target (qemu-system-arm, machine mps2-an386 / mps2-an500).
 *
 * Method.  Run qemu with `-icount shift=0`: virtual time then advances
 * exactly 1 ns per guest instruction.  The MPS2 FPGA I/O block's COUNTER
 * (0x40028018) counts the 25 MHz system clock in virtual time, i.e. one tick
 * per IC_NS_PER_TICK = 40 instructions.  A plain before/after read of it is
 * exact to +-40 instructions; a vernier removes most of that:
 *   begin: spin (3 instructions per loop) until the counter has just changed,
 *          so the region starts a fixed, known distance after a tick edge;
 *   end:   read the counter, then spin (4 instructions per loop), counting
 *          loops k, until it changes again; the region ends 4k instructions
 *          (plus a constant) before that edge.
 * So instructions = 40 * (ticks between the two edges) - 4k - C, with C the
 * fixed instructions of the two probes, measured at start-up on an empty
 * region (ic_calibrate); the remaining uncertainty is the spin loops' sampling
 * phase, below 4 instructions.  ic_validate() checks the whole method against
 * loops of known instruction count (insn_validate.c reports it).
 *
 * Target harness code only (firmware/target/): MMIO, inline assembly.
 */
#ifndef IGI_INSN_COUNTER_H
#define IGI_INSN_COUNTER_H

#include <stdint.h>

/* 25 MHz counter, 1 ns per instruction under -icount shift=0. */
#define IC_NS_PER_TICK 40u

/* Opaque start mark returned by ic_begin(). */
typedef uint32_t ic_mark;

/* Measure the probe overhead C; returns 0 when the counter behaves as
 * -icount shift=0 makes it (a 20000-instruction loop reads 500 ticks), -1
 * otherwise (qemu run without -icount: counts are then not instructions). */
int ic_calibrate(void);

/* 1 after a successful ic_calibrate(). */
int ic_valid(void);

/* Start a measured region (synchronizes to a counter edge first). */
ic_mark ic_begin(void);

/* End a region started by ic_begin(): instructions executed in between,
 * probe overhead removed (0 when not calibrated). */
uint32_t ic_end(ic_mark start);

/* Result of ic_validate(): regions of exactly known length measured with
 * the calibrated counter. */
typedef struct ic_validation {
    uint32_t n_regions;     /* regions measured (assembly, exact lengths)   */
    uint32_t max_abs_err;   /* largest |measured - exact|, instructions     */
    uint32_t sum_abs_err;   /* sum of |measured - exact| (mean = sum / n)   */
    uint32_t fp_diff;       /* ic_loop_fp(1000) - ic_loop_fp(100), measured */
    uint32_t fp_expected;   /* 9000                                          */
    uint32_t overhead;      /* calibrated probe overhead C                   */
} ic_validation;

/* Measure loops of known length (n = 41..240 in two variants, 1e3..1e6, and
 * the FPU loop); call after ic_calibrate() succeeded. */
void ic_validate(ic_validation *v);

/* Loops of exactly known instruction count, for validation (assembly):
 * ic_loop2(n) runs 2n + 1 instructions after its call (n >= 1), ic_loop_fp(n)
 * 10n + 1, with 5 floating-point instructions per iteration. */
void ic_loop2(uint32_t n);
void ic_loop_fp(uint32_t n);

#endif /* IGI_INSN_COUNTER_H */
