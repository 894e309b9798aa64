/*
 * bench_ud.c -- U-D kernels against the conventional covariance forms, n = 17,
 * in the build's precision (igi_real).
 *
 *   bench_ud [--out] PATH [--samples N]
 *
 * Times one Bierman scalar update, one Thornton time update (dense Phi,
 * p = 17 and p = 6), and in conventional form (tests/ud/conv_cov.c) the
 * time update Phi P Phi^T + G Q G^T (same p) and the simple and Joseph
 * measurement updates.  Then the navigation filter's case: a Phi shaped
 * like its transition matrix (about half zeros, a never-fed first state,
 * a closed 2-state block, identity rows) with 14 of the 17 states driven,
 * through igi_ud_thornton with that selection G written out (the filter's
 * former call) and through igi_ud_thornton_sel (its call now); and one
 * scalar update as the filter makes it, gate's innovation variance then
 * update: igi_ud_innovation + igi_ud_bierman (former) against the internal
 * igi_ud_meas_prepare + igi_ud_meas_commit (now).  Each sample runs a batch of calls, each on a fresh
 * copy of the same input (the kernels work in place); the same batch of
 * copies alone is timed alongside and subtracted.  The median over the
 * samples is reported in ns per call, with the flop count of the code as
 * written (a multiply, add, divide or square root is one flop).  PATH gets
 * the figures as a JSON object whose keys carry the precision suffix
 * (bierman_ns_double, ...); `make bench` runs the double and float builds
 * and merges both into build/out/bench_ud.json.  Timings are reported,
 * never judged: the exit status is 0 unless an argument or a kernel fails.
 */
#define _POSIX_C_SOURCE 199309L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../bench_time.h"
#include "conv_cov.h"
#include "igi/ud.h"
#include "ud_internal.h"

#define BN 17U              /* states */
#define BP_FULL 17U         /* noise inputs, first Thornton case */
#define BP_SMALL 6U         /* second case */
#define BP_NAV 14U          /* the filter: every state but the 3 positions */
#define LD IGI_MAX_STATES
#define TARGET_SAMPLE_NS 40000.0
#define DEFAULT_SAMPLES 301
#define MAX_SAMPLES 5001

#if IGI_REAL_IS_FLOAT
#define PREC "float"
#else
#define PREC "double"
#endif

/* ---- inputs -------------------------------------------------------------- */
static igi_real g_p0[IGI_MAX_STATES][LD];
static igi_real g_ud0[IGI_UD_MAX_LEN];
static igi_real g_phi[IGI_MAX_STATES][LD];
static igi_real g_g[IGI_MAX_STATES][IGI_MAX_NOISE];
static igi_real g_q[IGI_MAX_NOISE];
static igi_real g_h[IGI_MAX_STATES];
static igi_real g_phi_nav[IGI_MAX_STATES][LD];
static igi_real g_g_nav[IGI_MAX_STATES][IGI_MAX_NOISE];
static size_t g_sel_nav[IGI_MAX_NOISE];
static const igi_real g_r = IGI_R(0.25);
static const igi_real g_res = IGI_R(1.5);

/* ---- working copies ------------------------------------------------------ */
static igi_real g_ud[IGI_UD_MAX_LEN];
static igi_real g_p[IGI_MAX_STATES][LD];
static igi_real g_dx[IGI_MAX_STATES];
static igi_ud_work g_work;
static conv_work g_cwork;
static size_t g_np;         /* p of the current time-update case */

/* Deterministic uniform numbers in [-1, 1). */
static unsigned long g_lcg = 77208UL;
static igi_real uniform(void)
{
    g_lcg = (g_lcg * 1103515245UL + 12345UL) & 0x7fffffffUL;
    return (igi_real)((double)g_lcg / 1073741824.0 - 1.0);
}

/* B, Phi = I + 0.1 dense, G dense, h dense, q > 0 (in the generator's order). */
static void make_dense(igi_real b[IGI_MAX_STATES][IGI_MAX_STATES])
{
    size_t i, j, k;
    for (i = 0U; i < BN; ++i) {
        for (j = 0U; j < BN; ++j) {
            b[i][j] = uniform();
            g_phi[i][j] = ((i == j) ? IGI_R(1.0) : IGI_R(0.0)) + IGI_R(0.1) * uniform();
        }
        for (k = 0U; k < IGI_MAX_NOISE; ++k) {
            g_g[i][k] = uniform();
        }
        g_h[i] = uniform();
    }
    for (k = 0U; k < IGI_MAX_NOISE; ++k) {
        g_q[k] = IGI_R(0.5) + IGI_R(0.25) * uniform();
    }
}

/* The filter's shape: state 0 feeds nothing, 9-10 a closed block, rows
 * 11-13 identity, about half of the rest zero; states 3.. driven. */
static void make_nav_shape(void)
{
    size_t i, j, k;
    for (i = 0U; i < BN; ++i) {
        for (j = 0U; j < BN; ++j) {
            const int block = (i == 9U || i == 10U) != (j == 9U || j == 10U);
            const int feeds = (j != 0U) && !block && ((i * 7U + j * 3U) % 5U != 0U)
                              && !(i >= 11U && i <= 13U);
            g_phi_nav[i][j] = (i == j) ? IGI_R(1.0) + IGI_R(0.01) * uniform()
                                       : (feeds ? IGI_R(0.1) * uniform() : IGI_R(0.0));
        }
        for (k = 0U; k < IGI_MAX_NOISE; ++k) {
            g_g_nav[i][k] = (k < BP_NAV && i == k + 3U) ? IGI_R(1.0) : IGI_R(0.0);
        }
    }
    for (k = 0U; k < BP_NAV; ++k) {
        g_sel_nav[k] = k + 3U;
    }
}

/* P0 = B B^T / n + I */
static void make_p0(igi_real b[IGI_MAX_STATES][IGI_MAX_STATES])
{
    size_t i, j, k;
    for (i = 0U; i < BN; ++i) {
        for (j = 0U; j < BN; ++j) {
            igi_real s = (i == j) ? IGI_R(1.0) : IGI_R(0.0);
            for (k = 0U; k < BN; ++k) {
                s += b[i][k] * b[j][k] / (igi_real)BN;
            }
            g_p0[i][j] = s;
        }
    }
}

/* P0 = B B^T / n + I, Phi = I + 0.1 dense, G dense, q > 0, h dense. */
static void make_inputs(void)
{
    igi_real b[IGI_MAX_STATES][IGI_MAX_STATES];
    make_dense(b);
    make_nav_shape();
    make_p0(b);
}

/* ---- the timed operations (restore + call) -------------------------------- */
static int g_fail;

static void restore_ud(void) { memcpy(g_ud, g_ud0, sizeof g_ud); }
static void restore_p(void) { memcpy(g_p, g_p0, sizeof g_p); }

static void op_bierman(void)
{
    restore_ud();
    g_fail |= igi_ud_bierman(BN, g_ud, g_h, g_res, g_r, &g_work, g_dx, NULL, NULL) != IGI_OK;
}
static void op_thornton(void)
{
    restore_ud();
    g_fail |= igi_ud_thornton(BN, g_ud, &g_phi[0][0], LD, g_np, &g_g[0][0],
                              IGI_MAX_NOISE, g_q, &g_work) != IGI_OK;
}
static void op_thornton_nav_g(void)
{
    restore_ud();
    g_fail |= igi_ud_thornton(BN, g_ud, &g_phi_nav[0][0], LD, BP_NAV, &g_g_nav[0][0],
                              IGI_MAX_NOISE, g_q, &g_work) != IGI_OK;
}
static void op_thornton_nav_sel(void)
{
    restore_ud();
    g_fail |= igi_ud_thornton_sel(BN, g_ud, &g_phi_nav[0][0], LD, BP_NAV, g_sel_nav, g_q,
                                  &g_work) != IGI_OK;
}
static void op_innov_bierman(void)
{
    igi_real s = IGI_R(0.0);
    restore_ud();
    g_fail |= igi_ud_innovation(BN, g_ud, g_h, g_r, &g_work, &s) != IGI_OK;
    g_fail |= igi_ud_bierman(BN, g_ud, g_h, g_res, g_r, &g_work, g_dx, NULL, NULL) != IGI_OK;
}
static void op_meas_split(void)
{
    igi_real s = IGI_R(0.0);
    restore_ud();
    g_fail |= igi_ud_meas_prepare(BN, g_ud, g_h, g_r, &g_work, &s) != IGI_OK;
    g_fail |= igi_ud_meas_commit(BN, g_ud, g_res, g_r, &g_work, g_dx) != IGI_OK;
}
static void op_conv_time(void)
{
    restore_p();
    conv_time_update(BN, &g_p[0][0], LD, &g_phi[0][0], LD, g_np, &g_g[0][0],
                     IGI_MAX_NOISE, g_q, &g_cwork);
}
static void op_kalman(void)
{
    restore_p();
    (void)conv_kalman_update(BN, &g_p[0][0], LD, g_h, g_res, g_r, &g_cwork, g_dx);
}
static void op_joseph(void)
{
    restore_p();
    (void)conv_joseph_update(BN, &g_p[0][0], LD, g_h, g_res, g_r, &g_cwork, g_dx);
}

/* ---- timing --------------------------------------------------------------- */

static double batch_ns(void (*fn)(void), long reps)
{
    const double t0 = bench_now_ns();
    long k;
    for (k = 0; k < reps; ++k) {
        fn();
    }
    return bench_now_ns() - t0;
}


static double g_samples[MAX_SAMPLES];
static int g_nsamples = DEFAULT_SAMPLES;

/* Median over samples of (batch of op - batch of its restore alone) / reps. */
static double median_ns(void (*op)(void), void (*restore)(void))
{
    long reps = 1;
    double t;
    int s;
    /* batch size: about TARGET_SAMPLE_NS per sample */
    (void)batch_ns(op, 100);
    t = batch_ns(op, 100) / 100.0;
    if (t > 0.0) {
        reps = (long)(TARGET_SAMPLE_NS / t) + 1;
    }
    for (s = 0; s < g_nsamples; ++s) {
        const double full = batch_ns(op, reps);
        const double copy = batch_ns(restore, reps);
        g_samples[s] = (full - copy) / (double)reps;
    }
    qsort(g_samples, (size_t)g_nsamples, sizeof g_samples[0], bench_cmp_double);
    return g_samples[g_nsamples / 2];
}

/* ---- flop counts of the code as written ----------------------------------- */
static long flops_bierman(long n) { return 3 * n * (n - 1) + 9 * n + 3; }
static long flops_thornton(long n, long p)
{
    const long m = n + p;
    return n * n * (n - 1) + 6 * m * n + n * (n - 1) * (4 * m + 1) / 2;
}
static long flops_project(long n) { return n * (n - 1) + 3 * n; }
static long flops_conv_time(long n, long p) { return 2 * n * n * n + n * (n + 1) * (n + p) + n * p; }
static long flops_kalman(long n) { return 4 * n * n + 4 * n; }
static long flops_joseph(long n) { return 10 * n * n + 5 * n; }

static void row(const char *name, long flops, double ns)
{
    printf("  %-38s %7ld %10.1f %8.2f\n", name, flops, ns, (double)flops / ns);
}

static void usage(void)
{
    fprintf(stderr, "usage: bench_ud [--out] PATH.json [--samples N]\n");
}

/* the medians of one bench_ud run, ns per call */
typedef struct {
    double bierman, th17, th6, ct17, ct6, kal, jos, nav_g, nav_sel, ib, split;
} ud_times;

/* The medians and flop counts as JSON to out; 0 or 1. */
static int write_json(const char *out, const ud_times *t)
{
    FILE *f;
    f = fopen(out, "w");
    if (f == NULL) {
        fprintf(stderr, "bench_ud: cannot write %s\n", out);
        return 1;
    }
    fprintf(f, "{\n  \"n\": %u,\n  \"samples_%s\": %d,\n", BN, PREC, g_nsamples);
    fprintf(f, "  \"bierman_ns_%s\": %.1f,\n", PREC, t->bierman);
    fprintf(f, "  \"kalman_ns_%s\": %.1f,\n", PREC, t->kal);
    fprintf(f, "  \"joseph_ns_%s\": %.1f,\n", PREC, t->jos);
    fprintf(f, "  \"thornton_p17_ns_%s\": %.1f,\n", PREC, t->th17);
    fprintf(f, "  \"conv_time_ns_%s\": %.1f,\n", PREC, t->ct17);
    fprintf(f, "  \"thornton_p6_ns_%s\": %.1f,\n", PREC, t->th6);
    fprintf(f, "  \"conv_time_p6_ns_%s\": %.1f,\n", PREC, t->ct6);
    fprintf(f, "  \"thornton_nav_dense_g_ns_%s\": %.1f,\n", PREC, t->nav_g);
    fprintf(f, "  \"thornton_nav_sel_ns_%s\": %.1f,\n", PREC, t->nav_sel);
    fprintf(f, "  \"innovation_bierman_ns_%s\": %.1f,\n", PREC, t->ib);
    fprintf(f, "  \"meas_prepare_commit_ns_%s\": %.1f,\n", PREC, t->split);
    fprintf(f, "  \"ratio_bierman_kalman_%s\": %.3f,\n", PREC, t->bierman / t->kal);
    fprintf(f, "  \"ratio_bierman_joseph_%s\": %.3f,\n", PREC, t->bierman / t->jos);
    fprintf(f, "  \"ratio_thornton_conv_p17_%s\": %.3f,\n", PREC, t->th17 / t->ct17);
    fprintf(f, "  \"ratio_thornton_conv_p6_%s\": %.3f,\n", PREC, t->th6 / t->ct6);
    fprintf(f, "  \"flops_bierman\": %ld,\n  \"flops_kalman\": %ld,\n  \"flops_joseph\": %ld,\n",
            flops_bierman(BN), flops_kalman(BN), flops_joseph(BN));
    fprintf(f, "  \"flops_thornton_p17\": %ld,\n  \"flops_conv_time_p17\": %ld,\n",
            flops_thornton(BN, BP_FULL), flops_conv_time(BN, BP_FULL));
    fprintf(f, "  \"flops_thornton_p6\": %ld,\n  \"flops_conv_time_p6\": %ld\n}\n",
            flops_thornton(BN, BP_SMALL), flops_conv_time(BN, BP_SMALL));
    if (fclose(f) != 0) {
        fprintf(stderr, "bench_ud: error writing %s\n", out);
        return 1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    const char *out = NULL;
    double t_bierman, t_th17, t_th6, t_ct17, t_ct6, t_kal, t_jos;
    double t_nav_g, t_nav_sel, t_ib, t_split;
    ud_times tm;
    int i;

    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
            out = argv[++i];
        } else if (strcmp(argv[i], "--samples") == 0 && i + 1 < argc) {
            g_nsamples = atoi(argv[++i]);
            if (g_nsamples < 1 || g_nsamples > MAX_SAMPLES) {
                usage();
                return 2;
            }
        } else if (argv[i][0] != '-' && out == NULL) {
            out = argv[i];
        } else {
            usage();
            return 2;
        }
    }

    make_inputs();
    if (igi_ud_factor(BN, &g_p0[0][0], LD, g_ud0) != IGI_OK) {
        fprintf(stderr, "bench_ud: P0 does not factor\n");
        return 1;
    }

    t_bierman = median_ns(op_bierman, restore_ud);
    t_kal = median_ns(op_kalman, restore_p);
    t_jos = median_ns(op_joseph, restore_p);
    g_np = BP_FULL;
    t_th17 = median_ns(op_thornton, restore_ud);
    t_ct17 = median_ns(op_conv_time, restore_p);
    g_np = BP_SMALL;
    t_th6 = median_ns(op_thornton, restore_ud);
    t_ct6 = median_ns(op_conv_time, restore_p);
    t_nav_g = median_ns(op_thornton_nav_g, restore_ud);
    t_nav_sel = median_ns(op_thornton_nav_sel, restore_ud);
    t_ib = median_ns(op_innov_bierman, restore_ud);
    t_split = median_ns(op_meas_split, restore_ud);
    if (g_fail) {
        fprintf(stderr, "bench_ud: a kernel returned an error\n");
        return 1;
    }

    printf("igi bench_ud: %s, n = %u, median of %d samples (ns per call, "
           "input-copy time subtracted)\n", PREC, BN, g_nsamples);
    printf("  %-38s %7s %10s %8s\n", "operation", "flops", "ns", "flop/ns");
    row("Bierman scalar update (U-D)", flops_bierman(BN), t_bierman);
    row("conventional simple Kalman update", flops_kalman(BN), t_kal);
    row("conventional Joseph update", flops_joseph(BN), t_jos);
    row("Thornton time update p=17 (U-D)", flops_thornton(BN, BP_FULL), t_th17);
    row("conventional Phi P Phi^T + G Q G^T p=17", flops_conv_time(BN, BP_FULL), t_ct17);
    row("Thornton time update p=6 (U-D)", flops_thornton(BN, BP_SMALL), t_th6);
    row("conventional Phi P Phi^T + G Q G^T p=6", flops_conv_time(BN, BP_SMALL), t_ct6);
    row("filter Thornton: nav Phi, selection G", flops_thornton(BN, BP_NAV), t_nav_g);
    row("filter Thornton: nav Phi, thornton_sel", flops_thornton(BN, BP_NAV), t_nav_sel);
    row("filter scalar: innovation + bierman", flops_bierman(BN) + flops_project(BN), t_ib);
    row("filter scalar: meas_prepare + commit", flops_bierman(BN), t_split);
    printf("  U-D / conventional time: Bierman/Kalman %.2f, Bierman/Joseph %.2f, "
           "Thornton/conventional p=17 %.2f, p=6 %.2f\n",
           t_bierman / t_kal, t_bierman / t_jos, t_th17 / t_ct17, t_th6 / t_ct6);

    if (out == NULL) {
        return 0;
    }
    tm.bierman = t_bierman;
    tm.th17 = t_th17;
    tm.th6 = t_th6;
    tm.ct17 = t_ct17;
    tm.ct6 = t_ct6;
    tm.kal = t_kal;
    tm.jos = t_jos;
    tm.nav_g = t_nav_g;
    tm.nav_sel = t_nav_sel;
    tm.ib = t_ib;
    tm.split = t_split;
    if (write_json(out, &tm) != 0) {
        return 1;
    }
    printf("  wrote %s\n", out);
    return 0;
}
