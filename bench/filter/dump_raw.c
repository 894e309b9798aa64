/*
 * dump_raw.c -- replay a filter input stream through the filter (filter.h)
 * and write the internal (scaled) quantities, for the fixed-point
 * dynamic-range report (tools/dynamic_range.py).  Host tool.
 *
 *   dump_raw (--stream FILE | --synthetic N) --out OUT.csv
 *            [--design A|B|C|D|all] [--linearization legacy|best_estimate]
 *            [--gate SIGMA]
 *
 * One CSV per design (with --design all, the default, OUT.csv becomes
 * OUT_A.csv .. OUT_D.csv).  A row after init, after each time
 * update, and after each scalar measurement update, from igi_filter_get_raw:
 *   design,phase,cycle,meas,kind,sat,t_s       phase init|tu|meas; meas is
 *                                              1..8 within the cycle, kind
 *                                              pr|prr (empty otherwise)
 *   x_<state>      the state, internal units (x_internal = scale * x_report)
 *   d_<state>      D of the U-D factors
 *   u_<row>_<col>  U above the unit diagonal (row < col), packed order
 *   q_<state>      diagonal Q of the last time update, internal units
 * Comment lines (#) first: the design, precision, source, and the scale of
 * every state.  Numbers are %.17g of the value (exact in either precision).
 * Configuration: the design's defaults (igi_filter_default_config; gate off
 * as in the report) with the options above; the linearization is the
 * stream's design-record hint when it has one, else the default
 * (best_estimate), unless --linearization is given.  Exit status 0, or 1 on a bad
 * input or filter error (message on stderr), 2 on bad arguments.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "filter_input.h"
#include "igi/filter.h"
#include "igi_stream/record.h"
#include "mission_record.h"

#if IGI_REAL_IS_FLOAT
#define PREC "float"
#else
#define PREC "double"
#endif

static igi_filter g_f;
static igi_filter_scratch g_scratch;
static igi_filter_raw g_raw;

typedef struct dump_opts {
    igi_linearization lin;
    int lin_set;
    igi_real gate_sigma;
    int gate_set;
} dump_opts;

static int fail(const char *what, size_t cyc, igi_status st)
{
    fprintf(stderr, "dump_raw: %s failed in cycle %lu: %s (%d)\n", what, (unsigned long)cyc,
            igi_status_name(st), (int)st);
    return -1;
}

static void header(FILE *f, const fi_mission *m, int k, const dump_opts *o,
                   const igi_filter_config *cfg)
{
    const char *nm[IGI_FILTER_MAX_STATES];
    const igi_design d = mis_design_id(k);
    size_t n = 0u, i, j;
    (void)igi_filter_design_states(d, &n);
    for (i = 0u; i < n; ++i) {
        (void)igi_filter_state_name(d, i, &nm[i]);
    }
    fprintf(f, "# dump_raw (bench/filter): internal (scaled) state, U-D factors and Q of "
               "the igi filter\n");
    fprintf(f, "# design %c n %lu linearization %s gate_sigma %g precision %s\n",
            mis_design_letter(k)[0], (unsigned long)n, stream_linearization_name(o->lin),
            (double)cfg->gate_sigma, PREC);
    fprintf(f, "# source %s cycles %lu\n", m->source, (unsigned long)m->n_cyc);
    fprintf(f, "# note %s\n", m->note);
    fprintf(f, "# scale");
    for (i = 0u; i < n; ++i) {
        fprintf(f, " %s=%.17g", nm[i], (double)g_raw.scale[i]);
    }
    fprintf(f, "\n");
    fprintf(f, "design,phase,cycle,meas,kind,sat,t_s");
    for (i = 0u; i < n; ++i) {
        fprintf(f, ",x_%s", nm[i]);
    }
    for (i = 0u; i < n; ++i) {
        fprintf(f, ",d_%s", nm[i]);
    }
    for (j = 1u; j < n; ++j) {           /* packed order: column by column */
        for (i = 0u; i < j; ++i) {
            fprintf(f, ",u_%s_%s", nm[i], nm[j]);
        }
    }
    for (i = 0u; i < n; ++i) {
        fprintf(f, ",q_%s", nm[i]);
    }
    fprintf(f, "\n");
}

static int row(FILE *f, char letter, const char *phase, size_t cyc, size_t meas,
               const fi_meas *z, double t_s)
{
    size_t n, i, j;
    igi_status st = igi_filter_get_raw(&g_f, &g_raw);
    if (st != IGI_OK) {
        return fail("igi_filter_get_raw", cyc, st);
    }
    n = g_raw.n_states;
    fprintf(f, "%c,%s,%lu,", letter, phase, (unsigned long)cyc);
    if (z != NULL) {
        fprintf(f, "%lu,%s,%d,", (unsigned long)meas, z->is_prr ? "prr" : "pr", z->sat_id);
    } else {
        fprintf(f, ",,,");
    }
    fprintf(f, "%.17g", t_s);
    for (i = 0u; i < n; ++i) {
        fprintf(f, ",%.17g", (double)g_raw.x[i]);
    }
    for (i = 0u; i < n; ++i) {
        fprintf(f, ",%.17g", (double)g_raw.ud[IGI_UD_IDX(i, i)]);
    }
    for (j = 1u; j < n; ++j) {
        for (i = 0u; i < j; ++i) {
            fprintf(f, ",%.17g", (double)g_raw.ud[IGI_UD_IDX(i, j)]);
        }
    }
    for (i = 0u; i < n; ++i) {
        fprintf(f, ",%.17g", (double)g_raw.q_last[i]);
    }
    fprintf(f, "\n");
    return 0;
}

/* Design k (0, 1, 2: A, B, C, host_sim/mission_record.h) to path. */
static int dump_design(const fi_mission *m, int k, const dump_opts *o, const char *path)
{
    const igi_design d = mis_design_id(k);
    const char letter = mis_design_letter(k)[0];
    igi_filter_config cfg;
    size_t c, i;
    FILE *f;
    int rc = 0;
    igi_status st = igi_filter_default_config(&cfg);

    if (st != IGI_OK) {
        return fail("igi_filter_default_config", 0u, st);
    }
    cfg.design = d;
    cfg.linearization = o->lin;
    if (o->gate_set) {
        cfg.gate_sigma = o->gate_sigma;
    }
    st = igi_filter_init(&g_f, &cfg, &m->nav0, &g_scratch);
    if (st != IGI_OK) {
        return fail("igi_filter_init", 0u, st);
    }
    st = igi_filter_get_raw(&g_f, &g_raw);          /* the scales, for the header */
    if (st != IGI_OK) {
        return fail("igi_filter_get_raw", 0u, st);
    }
    f = fopen(path, "w");
    if (f == NULL) {
        fprintf(stderr, "dump_raw: cannot write %s\n", path);
        return -1;
    }
    header(f, m, k, o, &cfg);
    rc = row(f, letter, "init", 0u, 0u, NULL, (double)m->nav0.t_us * 1.0e-6);
    for (c = 0u; c < m->n_cyc && rc == 0; ++c) {
        const fi_cycle *cy = &m->cyc[c];
        for (i = 0u; i < cy->n_ins && rc == 0; ++i) {
            st = igi_filter_ins_sample(&g_f, &m->ins[cy->ins_first + i]);
            if (st != IGI_OK) {
                rc = fail("igi_filter_ins_sample", c + 1u, st);
            }
        }
        if (rc == 0) {
            st = igi_filter_time_update(&g_f);
            rc = (st != IGI_OK) ? fail("igi_filter_time_update", c + 1u, st)
                                : row(f, letter, "tu", c + 1u, 0u, NULL, cy->t_s);
        }
        for (i = 0u; i < cy->n_meas && rc == 0; ++i) {
            const fi_meas *z = &m->meas[cy->meas_first + i];
            igi_meas_result mr;
            st = stream_meas_apply(&g_f, z, &mr);
            rc = (st != IGI_OK) ? fail("igi_filter_pseudorange/range_rate", c + 1u, st)
                                : row(f, letter, "meas", c + 1u, i + 1u, z, cy->t_s);
        }
    }
    if (fclose(f) != 0 && rc == 0) {
        fprintf(stderr, "dump_raw: error writing %s\n", path);
        rc = -1;
    }
    if (rc == 0) {
        printf("dump_raw: design %c, %lu cycles -> %s\n", letter,
               (unsigned long)m->n_cyc, path);
    }
    return rc;
}

/* OUT.csv -> OUT_<d>.csv (or OUT_<d> when there is no extension). */
static int design_path(const char *out, char d, char *buf, size_t len)
{
    const char *dot = strrchr(out, '.');
    const char *slash = strrchr(out, '/');
    int k;
    if (dot == NULL || (slash != NULL && dot < slash)) {
        k = snprintf(buf, len, "%s_%c", out, d);
    } else {
        k = snprintf(buf, len, "%.*s_%c%s", (int)(dot - out), out, d, dot);
    }
    return (k < 0 || (size_t)k >= len) ? -1 : 0;
}

/* "A" .. "D" -> 0 .. 3 (host_sim/mission_record.h's letters); -1 otherwise. */
static int design_index(const char *s)
{
    int k;
    for (k = 0; k < MIS_N_DESIGNS; ++k) {
        if (strcmp(s, mis_design_letter(k)) == 0) {
            return k;
        }
    }
    return -1;
}

static void usage(void)
{
    fprintf(stderr,
            "usage: dump_raw (--stream FILE | --synthetic N) --out OUT.csv\n"
            "                [--design A|B|C|D|all] [--linearization legacy|best_estimate]\n"
            "                [--gate SIGMA]\n");
}

/* --synthetic N: 1 to 100000 cycles; 0 or -1 */
static int parse_syn(const char *arg, long *syn)
{
    char *end = NULL;
    *syn = strtol(arg, &end, 10);
    if (end == arg || *end != '\0' || *syn < 1 || *syn > 100000) {
        return -1;
    }
    return 0;
}

/* --gate SIGMA: a number >= 0 into o; 0 or -1 */
static int parse_gate(const char *arg, dump_opts *o)
{
    char *end = NULL;
    double g = strtod(arg, &end);
    if (end == arg || *end != '\0' || !(g >= 0.0)) {
        return -1;
    }
    o->gate_sigma = (igi_real)g;
    o->gate_set = 1;
    return 0;
}

/* The command line into the caller's settings; 0, or 2 after the usage text.
 * Complexity 21: one flat branch per option, clearer as one list. */
static int parse_args(int argc, char **argv, const char **stream, const char **out,
                      const char **design, long *syn, dump_opts *o)
{
    int i;
    for (i = 1; i < argc; ++i) {
        const int more = (i + 1 < argc);
        if (strcmp(argv[i], "--stream") == 0 && more) {
            *stream = argv[++i];
        } else if (strcmp(argv[i], "--synthetic") == 0 && more) {
            if (parse_syn(argv[++i], syn) != 0) {
                usage();
                return 2;
            }
        } else if (strcmp(argv[i], "--out") == 0 && more) {
            *out = argv[++i];
        } else if (strcmp(argv[i], "--design") == 0 && more) {
            *design = argv[++i];
        } else if (strcmp(argv[i], "--linearization") == 0 && more) {
            if (stream_linearization_parse(argv[++i], &o->lin) != 0) {
                usage();
                return 2;
            }
            o->lin_set = 1;
        } else if (strcmp(argv[i], "--gate") == 0 && more) {
            if (parse_gate(argv[++i], o) != 0) {
                usage();
                return 2;
            }
        } else {
            usage();
            return 2;
        }
    }
    if (*out == NULL || (*stream == NULL) == (*syn == 0)) {
        usage();
        return 2;
    }
    if (strcmp(*design, "all") != 0 && design_index(*design) < 0) {
        usage();
        return 2;
    }
    return 0;
}

/* The raw dump of design (a letter or "all": one file per design beside out). */
static int dump_designs(const fi_mission *m, const char *design, const dump_opts *o,
                        const char *out)
{
    char path[1024];
    int rc = 0;
    if (strcmp(design, "all") == 0) {
        int k;
        for (k = 0; k < MIS_N_DESIGNS && rc == 0; ++k) {
            if (design_path(out, mis_design_letter(k)[0], path, sizeof path) != 0) {
                fprintf(stderr, "dump_raw: output path too long\n");
                rc = -1;
            } else {
                rc = dump_design(m, k, o, path);
            }
        }
    } else {
        rc = dump_design(m, design_index(design), o, out);
    }
    return rc;
}

int main(int argc, char **argv)
{
    const char *stream = NULL, *out = NULL, *design = "all";
    long syn = 0;
    dump_opts o;
    fi_mission m;
    char msg[320];
    int rc;

    o.lin = IGI_LIN_BEST_ESTIMATE;
    o.lin_set = 0;
    o.gate_sigma = IGI_R(0.0);
    o.gate_set = 0;
    rc = parse_args(argc, argv, &stream, &out, &design, &syn, &o);
    if (rc != 0) {
        return rc;
    }
    if (stream != NULL) {
        if (fi_load_stream(stream, &m, msg, sizeof msg) != 0) {
            fprintf(stderr, "dump_raw: %s\n", msg);
            return 1;
        }
    } else if (fi_synthetic(&m, (size_t)syn) != 0) {
        fprintf(stderr, "dump_raw: cannot build the synthetic mission\n");
        return 1;
    }

    if (!o.lin_set && m.have_hint) {
        o.lin = m.hint_lin;            /* the stream's hint, unless overridden */
    }
    rc = dump_designs(&m, design, &o, out);
    fi_free(&m);
    return rc == 0 ? 0 : 1;
}
