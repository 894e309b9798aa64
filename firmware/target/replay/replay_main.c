/*
 * replay_main.c -- the replay harness: feeds a packed filter input stream
 * (replay_format.h) to the UNCHANGED firmware filter, for designs A, B, C
 * and D side by side, and writes every cycle's estimate and 1-sigmas.
 *
 * The same files are compiled for the host (platform_host.c) and for the
 * bare-metal target (platform_semihost.c); only the platform layer differs.
 * No stdio, no heap: all storage is static.  This file holds the command
 * line, the setup of the filters and the record loop; rp_design.h the
 * per-filter work; the stream library (igi_stream/) unpacks the records and
 * converts them to the filter's API.
 *
 *   igi-replay --in PACK --out DIR [--designs ABCD]
 *              [--linearization both|legacy|best_estimate|hint] [--no-counts]
 *              [--cycles N]
 *
 * Every design of --designs runs with each linearization asked for (default
 * both: 8 filters side by side; hint: the stream's design record, else the
 * filter's default).  For each, tagged <D>-<linearization> (e.g. A-legacy),
 * it writes DIR/out_<tag>.bin (replay_format.h) and DIR/target_<tag>.txt
 * (key=value: sizes; on the target also the counter's validation and the
 * measured stack depth of each call), and on the target DIR/counts_<tag>.csv
 * (instructions of every call, per cycle).  --cycles N stops the replay
 * before the stream's (N+1)-th time update, so that the outputs hold the
 * first N cycles complete (the execution trace of the cycle estimate runs
 * the replay so, tools/igi/target/trace.py).  A baro record goes to design
 * D's filters (igi_filter_baro_altitude); A, B and C ignore it, so that
 * their replay of a stream with baro records equals that of the stream
 * without.
 * Exit status 0, 1 on a usage or I/O error, 2 when a filter call returned
 * an error status (the outputs are complete nevertheless).
 */
#include <stdint.h>
#include <string.h>

#include "igi/filter.h"
#include "igi_stream/convert.h"
#include "igi_stream/pack.h"
#include "replay_format.h"
#include "replay_platform.h"
#include "rp_design.h"
#include "rp_text.h"

#define RP_MAX_DESIGNS 8 /* A, B, C, D x two linearizations */
#define RP_IN_BATCH 64u

typedef struct rp_args {
    const char *in_path, *out_dir, *design_list, *lin;
    int want_counts;
    uint32_t max_cycles; /* 0: the whole stream */
} rp_args;

static rp_design designs[RP_MAX_DESIGNS];
static size_t n_designs;
static unsigned char in_buf[RP_IN_BATCH * STREAM_PACK_RECORD_BYTES];

static void usage(void)
{
    rp_print("usage: igi-replay --in PACK --out DIR [--designs ABCD]\n"
             "       [--linearization both|legacy|best_estimate|hint] [--no-counts]\n"
             "       [--cycles N]\n");
}

/* The decimal number s (1..999999) into *n: 0, or 1 when s is not one. */
static int parse_count(const char *s, uint32_t *n)
{
    uint32_t v = 0u;
    size_t i;
    for (i = 0u; s[i] != '\0'; i++) {
        if (s[i] < '0' || s[i] > '9' || i >= 6u) {
            return 1;
        }
        v = 10u * v + (uint32_t)(s[i] - '0');
    }
    *n = v;
    return (i == 0u || v == 0u) ? 1 : 0;
}

/* 0, or 1 with the usage printed. */
static int parse_args(int argc, char **argv, rp_args *a)
{
    int i;
    a->in_path = NULL;
    a->out_dir = NULL;
    a->design_list = "ABCD";
    a->lin = "both";
    a->want_counts = 1;
    a->max_cycles = 0u;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--in") == 0 && i + 1 < argc) {
            a->in_path = argv[++i];
        } else if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
            a->out_dir = argv[++i];
        } else if (strcmp(argv[i], "--designs") == 0 && i + 1 < argc) {
            a->design_list = argv[++i];
        } else if (strcmp(argv[i], "--linearization") == 0 && i + 1 < argc) {
            a->lin = argv[++i];
        } else if (strcmp(argv[i], "--no-counts") == 0) {
            a->want_counts = 0;
        } else if (strcmp(argv[i], "--cycles") == 0 && i + 1 < argc &&
                   parse_count(argv[i + 1], &a->max_cycles) == 0) {
            i++;
        } else {
            usage();
            return 1;
        }
    }
    if (a->in_path == NULL || a->out_dir == NULL || strlen(a->design_list) > 4u) {
        usage();
        return 1;
    }
    return 0;
}

/* Open the pack and read its header; 0, or 1 with a message printed. */
static int open_pack(const char *in_path, int *in, stream_pack_header *h)
{
    unsigned char head[STREAM_PACK_HEADER_BYTES];
    *in = rp_open_read(in_path);
    if (*in < 0 || rp_read(*in, head, sizeof head) != (long)sizeof head ||
        stream_pack_header_read(head, h) != STREAM_OK) {
        rp_print("igi-replay: cannot read a packed stream from ");
        rp_print(in_path);
        rp_print("\n");
        return 1;
    }
    return 0;
}

/* The linearization of a design's li-th filter (li 0 or 1) for --linearization
 * lin: 1 with *want set (0: the filter's default), 0 when there is no li-th
 * filter, -1 for an unknown word. */
static int choose_lin(const char *lin, size_t li, const stream_pack_header *h,
                      igi_linearization *want)
{
    if (strcmp(lin, "both") == 0) {
        *want = (li == 0u) ? IGI_LIN_LEGACY : IGI_LIN_BEST_ESTIMATE;
        return 1;
    }
    if (li > 0u) {
        return 0;
    }
    if (stream_linearization_parse(lin, want) == 0) {
        return 1;
    }
    if (strcmp(lin, "hint") == 0) {
        *want = (h->linearization == IGI_LIN_LEGACY ||
                 h->linearization == IGI_LIN_BEST_ESTIMATE)
                    ? h->linearization
                    : (igi_linearization)0; /* the filter's default */
        return 1;
    }
    return -1;
}

/* Set up designs[n_designs] and open its outputs; 0, or 1 (message printed). */
static int add_design(char letter, igi_linearization want, const char *out_dir,
                      int counts_available)
{
    rp_design *d = &designs[n_designs];
    const char *word;
    char one[2];
    memset(d, 0, sizeof *d);
    d->out.handle = -1;
    d->counts.handle = -1;
    d->letter = letter;
    d->design = letter == 'A' ? IGI_DESIGN_A
              : letter == 'B' ? IGI_DESIGN_B
              : letter == 'C' ? IGI_DESIGN_C
              : letter == 'D' ? IGI_DESIGN_D : (igi_design)0;
    if (igi_filter_default_config(&d->cfg) != IGI_OK ||
        igi_filter_design_states(d->design, &d->n) != IGI_OK) {
        usage();
        return 1;
    }
    d->cfg.design = d->design;
    if (want != (igi_linearization)0) {
        d->cfg.linearization = want;
    }
    word = stream_linearization_name(d->cfg.linearization);
    one[0] = letter;
    one[1] = '\0';
    d->tag[0] = '\0';
    rp_cat(d->tag, sizeof d->tag, one);
    rp_cat(d->tag, sizeof d->tag, "-");
    rp_cat(d->tag, sizeof d->tag, word != NULL ? word : "?");
    if (rp_out_open(&d->out, out_dir, "out_", d->tag, ".bin") != 0) {
        return 1;
    }
    if (counts_available) {
        if (rp_out_open(&d->counts, out_dir, "counts_", d->tag, ".csv") != 0) {
            return 1;
        }
        rp_out_text(&d->counts, "cycle,n_ins,ins_insns,ins_insns_max,tu_insns,n_meas,"
                                "m1,m2,m3,m4,m5,m6,m7,m8,prr_bits,estimate_insns,"
                                "status_tu,status_other,baro_insns\n");
    }
    rp_write_out_header(d);
    n_designs++;
    return 0;
}

/* Every design of the list with each linearization asked for; 0 or 1. */
static int setup_designs(const rp_args *a, const stream_pack_header *h, int counts_available)
{
    size_t di, li;
    n_designs = 0u;
    for (di = 0u; a->design_list[di] != '\0'; di++) {
        for (li = 0u; li < 2u; li++) {
            igi_linearization want = (igi_linearization)0;
            int got = choose_lin(a->lin, li, h, &want);
            if (got == 0) {
                break;
            }
            if (got < 0 || n_designs >= RP_MAX_DESIGNS) {
                usage();
                return 1;
            }
            if (add_design(a->design_list[di], want, a->out_dir, counts_available) != 0) {
                return 1;
            }
        }
    }
    return 0;
}

static void print_banner(int counts_available)
{
    rp_text[0] = '\0';
    rp_cat(rp_text, sizeof rp_text, "igi-replay on ");
    rp_cat(rp_text, sizeof rp_text, rp_platform_name());
    rp_cat(rp_text, sizeof rp_text, ": sizeof(igi_filter)=");
    rp_cat_u32(rp_text, sizeof rp_text, (uint32_t)sizeof(igi_filter));
    rp_cat(rp_text, sizeof rp_text, " sizeof(igi_filter_scratch)=");
    rp_cat_u32(rp_text, sizeof rp_text, (uint32_t)sizeof(igi_filter_scratch));
    rp_cat(rp_text, sizeof rp_text, " sizeof(igi_ud_work)=");
    rp_cat_u32(rp_text, sizeof rp_text, (uint32_t)sizeof(igi_ud_work));
    rp_cat(rp_text, sizeof rp_text, " sizeof(igi_real)=");
    rp_cat_u32(rp_text, sizeof rp_text, (uint32_t)sizeof(igi_real));
    rp_cat(rp_text, sizeof rp_text, counts_available ? " (instruction counts on)\n" : "\n");
    rp_print(rp_text);
}

/* One record to every filter: init (re)initializes each; the others go to
 * the initialized ones, converted once by the stream library. */
static void feed(const stream_record *rec)
{
    igi_nav_state nav0;
    igi_ins_sample s;
    stream_meas m;
    stream_baro b;
    size_t di;
    if (rec->kind == STREAM_REC_INIT) {
        (void)stream_record_to_nav_state(rec, &nav0);
        for (di = 0u; di < n_designs; di++) {
            rp_on_init(&designs[di], &nav0);
        }
        return;
    }
    if (rec->kind == STREAM_REC_INS) {
        (void)stream_record_to_ins_sample(rec, &s);
    } else if (rec->kind == STREAM_REC_BARO) {
        if (stream_record_to_baro(rec, &b) != STREAM_OK) {
            memset(&b, 0, sizeof b);
        }
    } else if (stream_record_to_meas(rec, &m) != STREAM_OK) {
        memset(&m, 0, sizeof m);
    }
    for (di = 0u; di < n_designs; di++) {
        rp_design *d = &designs[di];
        if (!d->initialized) {
            continue;
        } else if (rec->kind == STREAM_REC_INS) {
            rp_on_ins(d, &s);
        } else if (rec->kind == STREAM_REC_TU) {
            rp_on_tu(d, (igi_real)rec->t_s);
        } else if (rec->kind == STREAM_REC_BARO) {
            rp_on_baro(d, &b);
        } else {
            rp_on_meas(d, &m);
        }
    }
}

/* Read and feed n_records packed records, or those before the
 * (max_cycles+1)-th time update when max_cycles > 0; *got counts those read.
 * 0, or 1 on a short read (message printed). */
static int replay_records(int in, uint32_t n_records, uint32_t max_cycles, uint32_t *got)
{
    uint32_t n_tu = 0u;
    *got = 0u;
    for (;;) {
        uint32_t want = n_records - *got, k;
        if (want == 0u) {
            return 0;
        }
        if (want > RP_IN_BATCH) {
            want = RP_IN_BATCH;
        }
        if (rp_read(in, in_buf, (size_t)want * STREAM_PACK_RECORD_BYTES) !=
            (long)((size_t)want * STREAM_PACK_RECORD_BYTES)) {
            rp_print("igi-replay: short read of the packed stream\n");
            return 1;
        }
        for (k = 0u; k < want; k++) {
            stream_record rec;
            if (stream_unpack_record(in_buf + (size_t)k * STREAM_PACK_RECORD_BYTES, &rec) !=
                STREAM_OK) {
                continue;
            }
            if (rec.kind == STREAM_REC_TU && max_cycles > 0u && ++n_tu > max_cycles) {
                *got += k;
                return 0;
            }
            feed(&rec);
        }
        *got += want;
    }
}

/* Close every filter's outputs, write its summary and print its line;
 * returns the exit status (rc, or 2 for a filter with call errors). */
static int finish(const char *out_dir, const char *method, uint32_t got_records, int rc)
{
    size_t di;
    for (di = 0u; di < n_designs; di++) {
        rp_design *d = &designs[di];
        rp_close_cycle(d);
        if (rp_out_close(&d->out) != 0 || rp_out_close(&d->counts) != 0) {
            rp_print("igi-replay: write error\n");
            rc = 1;
        }
        rp_write_summary(d, out_dir, method, got_records);
        rp_text[0] = '\0';
        rp_cat(rp_text, sizeof rp_text, "design ");
        rp_cat(rp_text, sizeof rp_text, d->tag);
        rp_cat(rp_text, sizeof rp_text, ": cycles=");
        rp_cat_u32(rp_text, sizeof rp_text, d->cycle_no);
        rp_cat(rp_text, sizeof rp_text, " call_errors=");
        rp_cat_u32(rp_text, sizeof rp_text, d->n_errors);
        rp_cat(rp_text, sizeof rp_text, "\n");
        rp_print(rp_text);
        if (rc == 0 && (d->n_errors > 0u || !d->initialized)) {
            rc = 2;
        }
    }
    return rc;
}

int replay_main(int argc, char **argv)
{
    static char method[RP_TEXT_BYTES];
    stream_pack_header h;
    rp_args a;
    uint32_t got_records = 0u;
    int in, rc, counts_available;

    if (parse_args(argc, argv, &a) != 0) {
        return 1;
    }
    counts_available = a.want_counts ? rp_measure_init(method, sizeof method) : 0;
    if (!counts_available) {
        method[0] = '\0';
    }
    if (open_pack(a.in_path, &in, &h) != 0 || setup_designs(&a, &h, counts_available) != 0) {
        return 1;
    }
    print_banner(counts_available);
    rc = replay_records(in, h.n_records, a.max_cycles, &got_records);
    (void)rp_close(in);
    return finish(a.out_dir, method, got_records, rc);
}
