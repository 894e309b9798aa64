/*
 * insn_counter.c -- instruction counting under qemu -icount shift=0 with a
 * vernier on the MPS2 FPGA counter (method in insn_counter.h).
 *
 * The probes are assembly so that their instruction counts do not depend on
 * the compiler.  A measured region is everything executed after ic_begin
 * returns up to (not including) the `bl ic_end`; ic_end subtracts the fixed
 * probe overhead ic_overhead, which ic_calibrate() finds by measuring the
 * assembly routines ic_measure_loop2 / ic_measure_loop2_nop, whose regions
 * have exactly 2n + 5 and 2n + 6 instructions.
 */
#include "insn_counter.h"

uint32_t ic_overhead;     /* read by ic_end (assembly) */
static int ic_ok;

uint32_t ic_measure_loop2(uint32_t n);
uint32_t ic_measure_loop2_nop(uint32_t n);

/* FPGAIO COUNTER: 0x40028000 + 0x18 on mps2-an385/an386/an500/an511. */
__asm__(
    "    .syntax unified\n"
    "    .thumb\n"
    "    .text\n"
    "    .balign 4\n"

    /* ic_mark ic_begin(void): spin until COUNTER changes; return new value.
     * Spin loop: ldr, cmp, beq = 3 instructions per sample. */
    "    .global ic_begin\n"
    "    .type ic_begin, %function\n"
    "    .thumb_func\n"
    "ic_begin:\n"
    "    ldr r2, =0x40028018\n"
    "    ldr r1, [r2]\n"
    "1:  ldr r0, [r2]\n"
    "    cmp r0, r1\n"
    "    beq 1b\n"
    "    bx lr\n"
    "    .size ic_begin, .-ic_begin\n"
    "    .ltorg\n"

    /* uint32_t ic_end(ic_mark start): read COUNTER (v1), spin k times
     * (adds, ldr, cmp, beq = 4 instructions) until it changes to v2; return
     * 40 * (v2 - start) - 4 k - ic_overhead. */
    "    .global ic_end\n"
    "    .type ic_end, %function\n"
    "    .thumb_func\n"
    "ic_end:\n"
    "    ldr r2, =0x40028018\n"
    "    ldr r1, [r2]\n"
    "    movs r3, #0\n"
    "2:  adds r3, r3, #1\n"
    "    ldr ip, [r2]\n"
    "    cmp ip, r1\n"
    "    beq 2b\n"
    "    sub ip, ip, r0\n"
    "    movs r0, #40\n"
    "    mul r0, r0, ip\n"
    "    sub r0, r0, r3, lsl #2\n"
    "    ldr r2, =ic_overhead\n"
    "    ldr r2, [r2]\n"
    "    subs r0, r0, r2\n"
    "    bx lr\n"
    "    .size ic_end, .-ic_end\n"
    "    .ltorg\n"

    /* void ic_loop2(uint32_t n): 2n + 1 instructions (n >= 1). */
    "    .global ic_loop2\n"
    "    .type ic_loop2, %function\n"
    "    .thumb_func\n"
    "ic_loop2:\n"
    "3:  subs r0, r0, #1\n"
    "    bne 3b\n"
    "    bx lr\n"
    "    .size ic_loop2, .-ic_loop2\n"

    /* void ic_loop_fp(uint32_t n): 10n + 1 instructions, 5 of them FPU
     * operations per iteration (s0-s15 are caller-saved). */
    "    .global ic_loop_fp\n"
    "    .type ic_loop_fp, %function\n"
    "    .thumb_func\n"
    "ic_loop_fp:\n"
    "4:  vadd.f32 s0, s0, s1\n"
    "    vmul.f32 s2, s2, s3\n"
    "    vsub.f32 s4, s4, s5\n"
    "    vdiv.f32 s6, s6, s7\n"
    "    vsqrt.f32 s8, s9\n"
    "    nop\n"
    "    nop\n"
    "    nop\n"
    "    subs r0, r0, #1\n"
    "    bne 4b\n"
    "    bx lr\n"
    "    .size ic_loop_fp, .-ic_loop_fp\n"

    /* uint32_t ic_measure_loop2(uint32_t n): the region between the probes
     * is  mov r5,r0 ; mov r0,r4 ; bl ic_loop2 ; (2n+1) ; mov r0,r5
     * = 2n + 5 instructions. */
    "    .global ic_measure_loop2\n"
    "    .type ic_measure_loop2, %function\n"
    "    .thumb_func\n"
    "ic_measure_loop2:\n"
    "    push {r4, r5, r6, lr}\n"
    "    mov r4, r0\n"
    "    bl ic_begin\n"
    "    mov r5, r0\n"
    "    mov r0, r4\n"
    "    bl ic_loop2\n"
    "    mov r0, r5\n"
    "    bl ic_end\n"
    "    pop {r4, r5, r6, pc}\n"
    "    .size ic_measure_loop2, .-ic_measure_loop2\n"

    /* As ic_measure_loop2 with one nop more: 2n + 6 instructions. */
    "    .global ic_measure_loop2_nop\n"
    "    .type ic_measure_loop2_nop, %function\n"
    "    .thumb_func\n"
    "ic_measure_loop2_nop:\n"
    "    push {r4, r5, r6, lr}\n"
    "    mov r4, r0\n"
    "    bl ic_begin\n"
    "    mov r5, r0\n"
    "    mov r0, r4\n"
    "    bl ic_loop2\n"
    "    nop\n"
    "    mov r0, r5\n"
    "    bl ic_end\n"
    "    pop {r4, r5, r6, pc}\n"
    "    .size ic_measure_loop2_nop, .-ic_measure_loop2_nop\n");

#define IC_CAL_N 40u

int ic_calibrate(void)
{
    uint32_t n;
    int32_t sum = 0;
    uint32_t raw;

    ic_overhead = 0u;
    ic_ok = 0;
    /* -icount shift=0 check: a 20001-instruction loop spans ~500 ticks. */
    raw = ic_measure_loop2(9998u);
    if (raw < 19900u || raw > 20300u) {
        return -1;
    }
    /* Mean of (raw - exact) over 80 regions whose lengths cover every
     * residue modulo the 40-instruction tick (so the vernier phase errors
     * average out), rounded to the nearest integer. */
    for (n = 1u; n <= IC_CAL_N; n++) {
        sum += (int32_t)ic_measure_loop2(n) - (int32_t)(2u * n + 5u);
        sum += (int32_t)ic_measure_loop2_nop(n) - (int32_t)(2u * n + 6u);
    }
    ic_overhead = (uint32_t)((sum + (int32_t)IC_CAL_N) / (int32_t)(2u * IC_CAL_N));
    ic_ok = 1;
    return 0;
}

int ic_valid(void)
{
    return ic_ok;
}

static uint32_t abs_diff(uint32_t a, uint32_t b)
{
    return a > b ? a - b : b - a;
}

void ic_validate(ic_validation *v)
{
    /* Region lengths not used by the calibration: n = 41..240 (every
     * residue modulo 40 several times, both variants) and long loops. */
    static const uint32_t long_n[] = {1000u, 10000u, 100000u, 1000000u};
    uint32_t n, i, e, m, r1, r2;

    v->n_regions = 0u;
    v->max_abs_err = 0u;
    v->sum_abs_err = 0u;
    for (n = 41u; n <= 240u; n++) {
        e = abs_diff(ic_measure_loop2(n), 2u * n + 5u);
        v->max_abs_err = e > v->max_abs_err ? e : v->max_abs_err;
        v->sum_abs_err += e;
        e = abs_diff(ic_measure_loop2_nop(n), 2u * n + 6u);
        v->max_abs_err = e > v->max_abs_err ? e : v->max_abs_err;
        v->sum_abs_err += e;
        v->n_regions += 2u;
    }
    for (i = 0u; i < sizeof long_n / sizeof long_n[0]; i++) {
        e = abs_diff(ic_measure_loop2(long_n[i]), 2u * long_n[i] + 5u);
        v->max_abs_err = e > v->max_abs_err ? e : v->max_abs_err;
        v->sum_abs_err += e;
        v->n_regions += 1u;
    }
    /* Floating-point loop measured from C call sites: the difference of two
     * lengths cancels the call-site instructions; expected 10 * 900. */
    m = ic_begin();
    ic_loop_fp(100u);
    r1 = ic_end(m);
    m = ic_begin();
    ic_loop_fp(1000u);
    r2 = ic_end(m);
    v->fp_diff = r2 - r1;
    v->fp_expected = 9000u;
    v->overhead = ic_overhead;
}
