/*
 * bench_filter.c -- cost of one complete filter cycle of designs A, B and C,
 * in the build's precision (igi_real).
 *
 *   bench_filter [--out] PATH.json [--stream FILE] [--cycles N]
 *                [--min-cycles N] [--linearization legacy|best_estimate]
 *
 * Inputs: the filter input stream FILE (docs/filter_inputs.md; e.g. the F-4
 * mission from `igi-sim --dump-inputs FILE`), or without --stream a synthetic
 * mission of N 5-s cycles (default 40; filter_input.c: a 30-deg-bank turn at
 * 42.5 N with four satellites).  The mission is replayed through the filter
 * (filter.h; default configuration of each design, linearization the
 * stream's hint or best_estimate unless --linearization is given) again and
 * again, re-initialized each pass, until at least
 * --min-cycles (default 4000) complete cycles per design have been timed.
 *
 * Timed with clock_gettime(CLOCK_MONOTONIC) around each cycle's pieces:
 *   accumulation  the cycle's igi_filter_ins_sample calls (50 at the 10 Hz
 *                 INS rate of filter.h), scaled to 5 s of flight;
 *   cycle         igi_filter_time_update (Phi x, CIRIS Q, Thornton) plus the
 *                 cycle's 8 scalar updates (igi_filter_pseudorange /
 *                 igi_filter_range_rate: gradient, gate's innovation
 *                 variance, Bierman); only cycles with exactly 8 accepted
 *                 measurements count (jamming cycles have none);
 *   tu, meas      the two parts of the cycle separately (meas per update);
 *   geometry      igi_filter_predict_pr/prr per call: the gradient and the
 *                 predicted measurement alone, the part of a scalar update
 *                 outside the U-D kernel (timed outside the cycle).
 * The median over all timed cycles is reported (and the 90th percentile of
 * the cycle), with the clock's own overhead (a back-to-back pair of
 * clock_gettime calls, not subtracted).
 *
 * Flop counts (a multiply, add, divide or square root is one flop; the counts
 * follow the code as written in firmware/src/ud_thornton.c, ud_bierman.c,
 * filter.c, for n states and p process-noise inputs = states with q > 0):
 *   Phi x               2 n^2
 *   Thornton            n^2 (n-1)          W = [Phi U | G], Phi U dense
 *                                          (the code skips zero Phi entries:
 *                                          an upper bound)
 *                     + 3 m n              initial row norms, m = n + p
 *                     + 3 m n              D-weighted row, D'_j, per row
 *                     + n(n-1)/2 (4m + 1)  dot, divide, row update per pair
 *   per scalar update   n(n-1) + 3n + 3    innovation variance h'UDU'h + r of
 *                                          the gate (f = U'h, v = Df, s), the
 *                                          residual, nu = res / sqrt(s)
 *                     + 3n(n-1) + 9n + 1   Bierman (projection again, column
 *                                          updates, gain scaling)
 *                     + n                  x += dx
 * The measurement geometry (line of sight, trig of nav_trig.c, gradient),
 * the CIRIS Q and the accumulation are not in the count (the accumulation's
 * sparse products depend on the data).  PATH gets a JSON object whose
 * timing keys carry the precision suffix (cycle_ns_A_double, ...); `make
 * bench` merges the double and float fragments into
 * build/out/bench_filter.json.  Timings are reported, never judged: the exit
 * status is 0 unless an argument, the input or a filter call fails.
 */
#define _POSIX_C_SOURCE 199309L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../bench_time.h"
#include "filter_input.h"
#include "igi/filter.h"
#include "igi_stream/record.h"
#include "mission_record.h"

#if IGI_REAL_IS_FLOAT
#define PREC "float"
#else
#define PREC "double"
#endif

#define DEFAULT_SYN_CYCLES 40u
#define DEFAULT_MIN_CYCLES 4000u
#define MEAS_PER_CYCLE 8u
#define GOAL_CYCLE_NS 3000.0      /* <= 3 us per cycle, double, one core */
#define CLOCK_PAIRS 20001


static igi_filter g_f;
static igi_filter_scratch g_scratch;

/* ---- timing -------------------------------------------------------------- */

/* Quantile q in [0, 1] of v[0..n-1] (sorted in place); 0 for n = 0. */
static double quantile(double *v, size_t n, double q)
{
    size_t k;
    if (n == 0u) {
        return 0.0;
    }
    qsort(v, n, sizeof v[0], bench_cmp_double);
    k = (size_t)(q * (double)(n - 1u) + 0.5);
    return v[k];
}

static double clock_overhead_ns(void)
{
    static double d[CLOCK_PAIRS];
    size_t i;
    for (i = 0u; i < (size_t)CLOCK_PAIRS; ++i) {
        const double a = bench_now_ns();
        d[i] = bench_now_ns() - a;
    }
    return quantile(d, (size_t)CLOCK_PAIRS, 0.5);
}

/* ---- flop counts (see the header) --------------------------------------- */
static long flops_tu(long n, long p)
{
    const long m = n + p;
    return 2 * n * n + n * n * (n - 1) + 6 * m * n + n * (n - 1) * (4 * m + 1) / 2;
}
static long flops_meas(long n)
{
    return (n * (n - 1) + 3 * n + 3) + (3 * n * (n - 1) + 9 * n + 1) + n;
}

/* ---- one design ----------------------------------------------------------- */
typedef struct design_result {
    size_t n, p;
    double cycle_ns, cycle_p90_ns, tu_ns, meas_ns, geom_ns, accum_ns_per_5s, ins_ns;
    size_t cycles_timed, passes;
} design_result;

typedef struct samples {
    double *cycle, *tu, *meas, *geom, *accum5, *ins;
    size_t n_cycle, n_meas, n_accum, cap;
} samples;

static int fail(const char *what, size_t cyc, igi_status st)
{
    fprintf(stderr, "bench_filter: %s failed in cycle %lu: %s (%d)\n", what,
            (unsigned long)cyc, igi_status_name(st), (int)st);
    return -1;
}

/* The times of cycle c (0-based) into s: accumulation, whole cycle and time
 * update, measurement and geometry (timed here) per measurement. */
static int record_cycle(const fi_cycle *cy, const fi_meas *z, samples *s, double t0, double t1,
                        double t2, double t3, size_t accepted, size_t c)
{
    size_t i;
    if (s->n_accum < s->cap && cy->dt_s > 0.0 && cy->n_ins > 0u) {
        s->accum5[s->n_accum] = (t1 - t0) * 5.0 / cy->dt_s;
        s->ins[s->n_accum] = (t1 - t0) / (double)cy->n_ins;
        s->n_accum++;
    }
    if (cy->n_meas == MEAS_PER_CYCLE && accepted == MEAS_PER_CYCLE
        && s->n_cycle < s->cap) {
        s->cycle[s->n_cycle] = t3 - t1;
        s->tu[s->n_cycle] = t2 - t1;
        s->n_cycle++;
    }
    if (cy->n_meas > 0u && s->n_meas < s->cap) {
        igi_real h[IGI_FILTER_MAX_STATES], zh;
        igi_status st_g = IGI_OK;
        double g0, g1;
        s->meas[s->n_meas] = (t3 - t2) / (double)cy->n_meas;
        g0 = bench_now_ns();
        for (i = 0u; i < cy->n_meas && st_g == IGI_OK; ++i) {
            st_g = z[i].is_prr
                ? igi_filter_predict_prr(&g_f, z[i].sat_ecef_ft, z[i].sat_vel_ecef_fps, h, &zh)
                : igi_filter_predict_pr(&g_f, z[i].sat_ecef_ft, h, &zh);
        }
        g1 = bench_now_ns();
        if (st_g != IGI_OK) {
            return fail("igi_filter_predict_pr/prr", c + 1u, st_g);
        }
        s->geom[s->n_meas] = (g1 - g0) / (double)cy->n_meas;
        s->n_meas++;
    }
    return 0;
}

/* One pass over the mission; records into s when s != NULL.  Counts the
 * noise inputs (q > 0) of the last time update into *p. */
static int run_pass(const fi_mission *m, const igi_filter_config *cfg, samples *s, size_t *p)
{
    static igi_filter_raw raw;
    size_t c, i;
    igi_status st = igi_filter_init(&g_f, cfg, &m->nav0, &g_scratch);
    if (st != IGI_OK) {
        return fail("igi_filter_init", 0u, st);
    }
    for (c = 0u; c < m->n_cyc; ++c) {
        const fi_cycle *cy = &m->cyc[c];
        const igi_ins_sample *ins = &m->ins[cy->ins_first];
        const fi_meas *z = &m->meas[cy->meas_first];
        igi_meas_result mr;
        igi_status st_ins = IGI_OK, st_meas = IGI_OK;
        size_t accepted = 0u;
        double t0, t1, t2, t3;
        int rc;

        memset(&mr, 0, sizeof mr);
        t0 = bench_now_ns();
        for (i = 0u; i < cy->n_ins; ++i) {
            st_ins = igi_filter_ins_sample(&g_f, &ins[i]);
            if (st_ins != IGI_OK) {
                break;
            }
        }
        t1 = bench_now_ns();
        st = igi_filter_time_update(&g_f);
        t2 = bench_now_ns();
        for (i = 0u; i < cy->n_meas && st_meas == IGI_OK; ++i) {
            st_meas = z[i].is_prr
                ? igi_filter_range_rate(&g_f, z[i].t_us, z[i].sat_ecef_ft, z[i].sat_vel_ecef_fps,
                                        z[i].z, &mr)
                : igi_filter_pseudorange(&g_f, z[i].t_us, z[i].sat_ecef_ft, z[i].z, &mr);
            accepted += (size_t)(mr.accepted != 0);
        }
        t3 = bench_now_ns();
        if (st_ins != IGI_OK) {
            return fail("igi_filter_ins_sample", c + 1u, st_ins);
        }
        if (st != IGI_OK) {
            return fail("igi_filter_time_update", c + 1u, st);
        }
        if (st_meas != IGI_OK) {
            return fail("igi_filter_pseudorange/range_rate", c + 1u, st_meas);
        }
        if (s == NULL) {
            continue;
        }
        rc = record_cycle(cy, z, s, t0, t1, t2, t3, accepted, c);
        if (rc != 0) {
            return rc;
        }
    }
    st = igi_filter_get_raw(&g_f, &raw);
    if (st != IGI_OK) {
        return fail("igi_filter_get_raw", m->n_cyc, st);
    }
    *p = 0u;
    for (i = 0u; i < raw.n_states; ++i) {
        *p += (size_t)(raw.q_last[i] > IGI_R(0.0));
    }
    return 0;
}

static int bench_design(const fi_mission *m, igi_design d, igi_linearization lin,
                        size_t min_cycles, design_result *r)
{
    igi_filter_config cfg;
    samples s;
    size_t full = 0u, c, pass, passes;
    igi_status st = igi_filter_default_config(&cfg);
    int rc = 0;

    memset(r, 0, sizeof *r);
    if (st != IGI_OK) {
        return fail("igi_filter_default_config", 0u, st);
    }
    cfg.design = d;
    cfg.linearization = lin;
    (void)igi_filter_design_states(d, &r->n);
    for (c = 0u; c < m->n_cyc; ++c) {
        full += (size_t)(m->cyc[c].n_meas == MEAS_PER_CYCLE);
    }
    passes = (full == 0u) ? 1u : (min_cycles + full - 1u) / full;
    if (passes < 1u) {
        passes = 1u;
    }
    memset(&s, 0, sizeof s);
    s.cap = passes * m->n_cyc;
    s.cycle = malloc(s.cap * sizeof(double));
    s.tu = malloc(s.cap * sizeof(double));
    s.meas = malloc(s.cap * sizeof(double));
    s.geom = malloc(s.cap * sizeof(double));
    s.accum5 = malloc(s.cap * sizeof(double));
    s.ins = malloc(s.cap * sizeof(double));
    if (s.cycle == NULL || s.tu == NULL || s.meas == NULL || s.geom == NULL
        || s.accum5 == NULL || s.ins == NULL) {
        fprintf(stderr, "bench_filter: out of memory\n");
        rc = -1;
    }
    if (rc == 0) {
        rc = run_pass(m, &cfg, NULL, &r->p);       /* warm-up, untimed */
    }
    for (pass = 0u; rc == 0 && pass < passes; ++pass) {
        rc = run_pass(m, &cfg, &s, &r->p);
    }
    if (rc == 0) {
        r->passes = passes;
        r->cycles_timed = s.n_cycle;
        r->cycle_p90_ns = quantile(s.cycle, s.n_cycle, 0.9);
        r->cycle_ns = quantile(s.cycle, s.n_cycle, 0.5);
        r->tu_ns = quantile(s.tu, s.n_cycle, 0.5);
        r->meas_ns = quantile(s.meas, s.n_meas, 0.5);
        r->geom_ns = quantile(s.geom, s.n_meas, 0.5);
        r->accum_ns_per_5s = quantile(s.accum5, s.n_accum, 0.5);
        r->ins_ns = quantile(s.ins, s.n_accum, 0.5);
    }
    free(s.cycle);
    free(s.tu);
    free(s.meas);
    free(s.geom);
    free(s.accum5);
    free(s.ins);
    return rc;
}

/* ---- output --------------------------------------------------------------- */
static void json_str(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s != '\0'; ++s) {
        if (*s == '"' || *s == '\\') {
            fputc('\\', f);
        }
        fputc((unsigned char)*s < 0x20 ? '?' : *s, f);
    }
    fputc('"', f);
}

static int write_json(const char *path, const fi_mission *m, igi_linearization lin,
                      double clk, const design_result r[MIS_N_DESIGNS])
{
    FILE *f = fopen(path, "w");
    int i;
    if (f == NULL) {
        fprintf(stderr, "bench_filter: cannot write %s\n", path);
        return -1;
    }
    fprintf(f, "{\n  \"source_%s\": ", PREC);
    json_str(f, m->source);
    fprintf(f, ",\n  \"linearization_%s\": \"%s\",\n", PREC, stream_linearization_name(lin));
    fprintf(f, "  \"mission_cycles_%s\": %lu,\n", PREC, (unsigned long)m->n_cyc);
    fprintf(f, "  \"clock_overhead_ns_%s\": %.1f,\n", PREC, clk);
    fprintf(f, "  \"goal_cycle_ns\": %.0f,\n", GOAL_CYCLE_NS);
    for (i = 0; i < MIS_N_DESIGNS; ++i) {
        const char d = mis_design_letter(i)[0];
        const design_result *x = &r[i];
        fprintf(f, "  \"cycle_ns_%c_%s\": %.1f,\n", d, PREC, x->cycle_ns);
        fprintf(f, "  \"cycle_p90_ns_%c_%s\": %.1f,\n", d, PREC, x->cycle_p90_ns);
        fprintf(f, "  \"tu_ns_%c_%s\": %.1f,\n", d, PREC, x->tu_ns);
        fprintf(f, "  \"meas_ns_%c_%s\": %.1f,\n", d, PREC, x->meas_ns);
        fprintf(f, "  \"geom_ns_%c_%s\": %.1f,\n", d, PREC, x->geom_ns);
        fprintf(f, "  \"accum_ns_per_5s_%c_%s\": %.1f,\n", d, PREC, x->accum_ns_per_5s);
        fprintf(f, "  \"ins_sample_ns_%c_%s\": %.1f,\n", d, PREC, x->ins_ns);
        fprintf(f, "  \"cycles_timed_%c_%s\": %lu,\n", d, PREC, (unsigned long)x->cycles_timed);
        fprintf(f, "  \"flops_per_ns_%c_%s\": %.3f,\n", d, PREC,
                x->cycle_ns > 0.0 ? (double)(flops_tu((long)x->n, (long)x->p)
                                             + (long)MEAS_PER_CYCLE * flops_meas((long)x->n))
                                        / x->cycle_ns
                                  : 0.0);
        fprintf(f, "  \"n_states_%c\": %lu,\n  \"noise_inputs_%c\": %lu,\n", d,
                (unsigned long)x->n, d, (unsigned long)x->p);
        fprintf(f, "  \"flops_tu_%c\": %ld,\n  \"flops_meas_%c\": %ld,\n", d,
                flops_tu((long)x->n, (long)x->p), d, flops_meas((long)x->n));
        fprintf(f, "  \"flops_cycle_%c\": %ld%s\n", d,
                flops_tu((long)x->n, (long)x->p) + (long)MEAS_PER_CYCLE * flops_meas((long)x->n),
                (i + 1 < MIS_N_DESIGNS) ? "," : "");
    }
    fprintf(f, "}\n");
    if (fclose(f) != 0) {
        fprintf(stderr, "bench_filter: error writing %s\n", path);
        return -1;
    }
    return 0;
}

static void usage(void)
{
    fprintf(stderr, "usage: bench_filter [--out] PATH.json [--stream FILE] [--cycles N]\n"
                    "                    [--min-cycles N] [--linearization legacy|best_estimate]\n");
}

static int parse_size(const char *s, size_t lo, size_t hi, size_t *out)
{
    char *end = NULL;
    long v = strtol(s, &end, 10);
    if (end == s || *end != '\0' || v < (long)lo || v > (long)hi) {
        return -1;
    }
    *out = (size_t)v;
    return 0;
}

/* The command line into the caller's settings; 0, or 2 after the usage text. */
static int parse_args(int argc, char **argv, const char **out, const char **stream,
                      size_t *syn_cycles, size_t *min_cycles, igi_linearization *lin,
                      int *lin_set)
{
    int i;
    for (i = 1; i < argc; ++i) {
        const int more = (i + 1 < argc);
        if (strcmp(argv[i], "--out") == 0 && more) {
            *out = argv[++i];
        } else if (strcmp(argv[i], "--stream") == 0 && more) {
            *stream = argv[++i];
        } else if (strcmp(argv[i], "--cycles") == 0 && more) {
            if (parse_size(argv[++i], 1u, 100000u, syn_cycles) != 0) {
                usage();
                return 2;
            }
        } else if (strcmp(argv[i], "--min-cycles") == 0 && more) {
            if (parse_size(argv[++i], 1u, 10000000u, min_cycles) != 0) {
                usage();
                return 2;
            }
        } else if (strcmp(argv[i], "--linearization") == 0 && more) {
            if (stream_linearization_parse(argv[++i], lin) != 0) {
                usage();
                return 2;
            }
            *lin_set = 1;
        } else if (argv[i][0] != '-' && *out == NULL) {
            *out = argv[i];
        } else {
            usage();
            return 2;
        }
    }
    return 0;
}

/* The figures of the three designs, as a table on stdout. */
static void print_table(const fi_mission *m, igi_linearization lin, double clk,
                        const design_result r[MIS_N_DESIGNS])
{
    int i;
    printf("igi bench_filter: %s, %s (%lu cycles), linearization %s; medians, ns; "
           "clock pair %.0f ns (not subtracted)\n", PREC, m->source, (unsigned long)m->n_cyc,
           stream_linearization_name(lin), clk);
    printf("  %-6s %3s %3s %8s %9s %8s %8s %8s %8s %7s %12s %8s\n", "design", "n", "p",
           "flops", "cycle", "p90", "tu", "meas", "geom", "flop/ns", "accum/5s", "ins");
    for (i = 0; i < MIS_N_DESIGNS; ++i) {
        const design_result *x = &r[i];
        const long fl = flops_tu((long)x->n, (long)x->p)
                        + (long)MEAS_PER_CYCLE * flops_meas((long)x->n);
        printf("  %-6c %3lu %3lu %8ld %9.0f %8.0f %8.0f %8.0f %8.0f %7.2f %12.0f %8.0f\n",
               mis_design_letter(i)[0], (unsigned long)x->n, (unsigned long)x->p, fl,
               x->cycle_ns, x->cycle_p90_ns, x->tu_ns, x->meas_ns, x->geom_ns,
               x->cycle_ns > 0.0 ? (double)fl / x->cycle_ns : 0.0, x->accum_ns_per_5s,
               x->ins_ns);
    }
    printf("  cycle = time update + %u scalar updates (%lu cycles timed per design); goal "
           "<= %.0f ns per cycle in double (reported, not judged)\n",
           MEAS_PER_CYCLE, (unsigned long)r[0].cycles_timed, GOAL_CYCLE_NS);
    if (r[0].cycles_timed == 0u) {
        printf("  note: the mission has no cycle with %u measurements: cycle figures are 0\n",
               MEAS_PER_CYCLE);
    }
}

int main(int argc, char **argv)
{
    const char *out = NULL, *stream = NULL;
    size_t syn_cycles = DEFAULT_SYN_CYCLES, min_cycles = DEFAULT_MIN_CYCLES;
    igi_linearization lin = IGI_LIN_BEST_ESTIMATE;
    int lin_set = 0;
    design_result r[MIS_N_DESIGNS];
    fi_mission m;
    char msg[320];
    double clk;
    int i, rc = 0;

    rc = parse_args(argc, argv, &out, &stream, &syn_cycles, &min_cycles, &lin, &lin_set);
    if (rc != 0) {
        return rc;
    }
    if (stream != NULL) {
        if (fi_load_stream(stream, &m, msg, sizeof msg) != 0) {
            fprintf(stderr, "bench_filter: %s\n", msg);
            return 1;
        }
    } else if (fi_synthetic(&m, syn_cycles) != 0) {
        fprintf(stderr, "bench_filter: cannot build the synthetic mission\n");
        return 1;
    }

    if (!lin_set && m.have_hint) {
        lin = m.hint_lin;              /* the stream's hint, unless overridden */
    }
    clk = clock_overhead_ns();
    for (i = 0; i < MIS_N_DESIGNS && rc == 0; ++i) {
        rc = bench_design(&m, mis_design_id(i), lin, min_cycles, &r[i]);
    }
    if (rc != 0) {
        fi_free(&m);
        return 1;
    }

    print_table(&m, lin, clk, r);
    if (out != NULL) {
        if (write_json(out, &m, lin, clk, r) != 0) {
            rc = 1;
        } else {
            printf("  wrote %s\n", out);
        }
    }
    fi_free(&m);
    return rc;
}
