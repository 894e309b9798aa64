/*
 * replay_main.c -- the replay harness: feeds a packed filter input stream
 * (replay_format.h) to the UNCHANGED firmware filter, for designs A, B and
 * C side by side, and writes every cycle's estimate and 1-sigmas.
 *
 * The same file is compiled for the host (platform_host.c) and for the
 * bare-metal target (platform_semihost.c); only the platform layer differs.
 * No stdio, no heap: all storage is static.
 *
 *   igi-replay --in PACK --out DIR [--designs ABC]
 *              [--linearization both|legacy|best_estimate|hint] [--no-counts]
 *
 * Every design of --designs runs with each linearization asked for (default
 * both: 6 filters side by side; hint: the stream's design record, else the
 * filter's default).  For each, tagged <D>-<linearization> (e.g. A-legacy),
 * it writes DIR/out_<tag>.bin (replay_format.h) and DIR/target_<tag>.txt
 * (key=value: sizes; on the target also the counter's validation and the
 * measured stack depth of each call), and on the target DIR/counts_<tag>.csv
 * (instructions of every call, per cycle).
 * Exit status 0, 1 on a usage or I/O error, 2 when a filter call returned
 * an error status (the outputs are complete nevertheless).
 */
#include <stdint.h>
#include <string.h>

#include "igi/filter.h"
#include "replay_format.h"
#include "replay_platform.h"

#define RP_MAX_DESIGNS 6 /* A, B, C x two linearizations */
#define RP_TAG_BYTES 24
#define RP_PATH_BYTES 512
#define RP_IN_BATCH 64u
#define RP_OUT_BUF_BYTES 8192u
#define RP_TEXT_BYTES 2048u

/* API calls whose stack depth and instructions are tracked. */
enum rp_api {
    RP_API_INIT = 0,
    RP_API_INS,
    RP_API_TU,
    RP_API_PR,
    RP_API_PRR,
    RP_API_ESTIMATE,
    RP_API_COUNT
};
static const char *const rp_api_name[RP_API_COUNT] = {
    "igi_filter_init", "igi_filter_ins_sample", "igi_filter_time_update",
    "igi_filter_pseudorange", "igi_filter_range_rate", "igi_filter_get_estimate"};

/* Buffered output file. */
typedef struct rp_out {
    int handle;
    size_t used;
    int failed;
    unsigned char buf[RP_OUT_BUF_BYTES];
} rp_out;

/* One design's replay state. */
typedef struct rp_design {
    igi_design design;
    char letter;
    char tag[RP_TAG_BYTES];     /* "<design>-<linearization>", in file names */
    size_t n;
    igi_filter filter;
    igi_filter_config cfg;
    igi_filter_estimate est;
    rp_out out;
    rp_out counts;
    int initialized;
    /* the open cycle */
    int cycle_open;
    uint32_t cycle_no;
    int32_t status_tu, status_other;
    uint32_t n_ins_cycle, n_meas;
    uint32_t accepted_bits, prr_bits;
    igi_real values[RP_OUT_REALS];
    /* instructions */
    uint32_t ins_insns_sum, ins_insns_max, tu_insns, est_insns;
    uint32_t meas_insns[RP_MAX_MEAS];
    /* stack (max over the mission) and error counts */
    uint32_t stack_max[RP_API_COUNT];
    int stack_overflow[RP_API_COUNT];
    uint32_t insns_max[RP_API_COUNT];
    uint32_t n_errors;
} rp_design;

static rp_design designs[RP_MAX_DESIGNS];
static size_t n_designs;
static unsigned char in_buf[RP_IN_BATCH * RP_PACK_RECORD_BYTES];
static char text[RP_TEXT_BYTES];
static char path[RP_PATH_BYTES];
static int want_counts;

/* ---- small helpers (no stdio) -------------------------------------------- */

static void cat(char *dst, size_t cap, const char *s)
{
    size_t used = strlen(dst), l = strlen(s);
    if (used + l + 1u > cap) {
        l = cap - used - 1u;
    }
    memcpy(dst + used, s, l);
    dst[used + l] = '\0';
}

static void cat_u32(char *dst, size_t cap, uint32_t v)
{
    char num[12];
    size_t i = sizeof num - 1u;
    num[i] = '\0';
    do {
        num[--i] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v != 0u);
    cat(dst, cap, num + i);
}

static void cat_i32(char *dst, size_t cap, int32_t v)
{
    if (v < 0) {
        cat(dst, cap, "-");
        cat_u32(dst, cap, (uint32_t)(-(v + 1)) + 1u);
    } else {
        cat_u32(dst, cap, (uint32_t)v);
    }
}

static void kv(char *dst, size_t cap, const char *key, uint32_t v)
{
    cat(dst, cap, key);
    cat(dst, cap, "=");
    cat_u32(dst, cap, v);
    cat(dst, cap, "\n");
}

static void put_u32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v & 0xFFu);
    p[1] = (unsigned char)((v >> 8) & 0xFFu);
    p[2] = (unsigned char)((v >> 16) & 0xFFu);
    p[3] = (unsigned char)((v >> 24) & 0xFFu);
}

static uint32_t get_u32(const unsigned char *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) |
           ((uint32_t)p[3] << 24);
}

static double get_f64(const unsigned char *p)
{
    double d;
    memcpy(&d, p, sizeof d); /* little-endian IEEE-754, checked by the probe */
    return d;
}

static void out_flush(rp_out *o)
{
    if (o->handle >= 0 && o->used > 0u && !o->failed) {
        if (rp_write(o->handle, o->buf, o->used) != 0) {
            o->failed = 1;
        }
    }
    o->used = 0u;
}

static void out_put(rp_out *o, const void *data, size_t len)
{
    const unsigned char *p = (const unsigned char *)data;
    while (len > 0u) {
        size_t room = sizeof o->buf - o->used;
        size_t k = len < room ? len : room;
        memcpy(o->buf + o->used, p, k);
        o->used += k;
        p += k;
        len -= k;
        if (o->used == sizeof o->buf) {
            out_flush(o);
        }
    }
}

static void out_text(rp_out *o, const char *s)
{
    out_put(o, s, strlen(s));
}

static int out_open(rp_out *o, const char *dir, const char *stem, const char *tag,
                    const char *ext)
{
    path[0] = '\0';
    cat(path, sizeof path, dir);
    cat(path, sizeof path, "/");
    cat(path, sizeof path, stem);
    cat(path, sizeof path, tag);
    cat(path, sizeof path, ext);
    o->used = 0u;
    o->failed = 0;
    o->handle = rp_open_write(path);
    if (o->handle < 0) {
        rp_print("igi-replay: cannot write ");
        rp_print(path);
        rp_print("\n");
        return -1;
    }
    return 0;
}

static int out_close(rp_out *o)
{
    int failed;
    if (o->handle < 0) {
        return 0;
    }
    out_flush(o);
    failed = o->failed;
    if (rp_close(o->handle) != 0) {
        failed = 1;
    }
    o->handle = -1;
    return failed ? -1 : 0;
}

/* ---- measured calls ------------------------------------------------------ */

typedef struct rp_call {
    igi_filter *f;
    const igi_filter_config *cfg;
    const igi_nav_state *nav;
    const igi_ins_sample *ins;
    const igi_real *sat;
    const igi_real *sat_vel;
    igi_real z;
    igi_meas_result *res;
    igi_filter_estimate *est;
} rp_call;

/* One working storage for every design's filter: the replay runs one
 * filter call at a time (igi_filter_init, filter.h). */
static igi_filter_scratch rp_scratch;

static igi_status th_init(void *c)
{
    const rp_call *k = (const rp_call *)c;
    return igi_filter_init(k->f, k->cfg, k->nav, &rp_scratch);
}
static igi_status th_ins(void *c)
{
    const rp_call *k = (const rp_call *)c;
    return igi_filter_ins_sample(k->f, k->ins);
}
static igi_status th_tu(void *c)
{
    const rp_call *k = (const rp_call *)c;
    return igi_filter_time_update(k->f);
}
static igi_status th_pr(void *c)
{
    const rp_call *k = (const rp_call *)c;
    return igi_filter_pseudorange(k->f, k->sat, k->z, k->res);
}
static igi_status th_prr(void *c)
{
    const rp_call *k = (const rp_call *)c;
    return igi_filter_range_rate(k->f, k->sat, k->sat_vel, k->z, k->res);
}
static igi_status th_est(void *c)
{
    const rp_call *k = (const rp_call *)c;
    return igi_filter_get_estimate(k->f, k->est);
}

static const rp_thunk rp_thunks[RP_API_COUNT] = {th_init, th_ins, th_tu,
                                                 th_pr, th_prr, th_est};

/* Call api through the platform's measurement; returns the status and the
 * instructions (0 when unavailable) in *insns. */
static int32_t call(rp_design *d, enum rp_api api, rp_call *c, uint32_t *insns)
{
    rp_measurement m;
    int32_t st = (int32_t)rp_measure(rp_thunks[api], c, &m);
    if (m.stack_bytes > d->stack_max[api]) {
        d->stack_max[api] = m.stack_bytes;
    }
    if (m.stack_overflowed) {
        d->stack_overflow[api] = 1;
    }
    if (m.instructions > d->insns_max[api]) {
        d->insns_max[api] = m.instructions;
    }
    if (st != (int32_t)IGI_OK) {
        d->n_errors++;
    }
    *insns = m.instructions;
    return st;
}

/* ---- cycles -------------------------------------------------------------- */

static void take_estimate(rp_design *d, size_t x_off, size_t sig_off)
{
    rp_call c;
    uint32_t insns;
    int32_t st;
    size_t i;
    memset(&c, 0, sizeof c);
    c.f = &d->filter;
    c.est = &d->est;
    st = call(d, RP_API_ESTIMATE, &c, &insns);
    d->est_insns = insns;
    if (st != (int32_t)IGI_OK) {
        if (d->status_other == 0) {
            d->status_other = st;
        }
        return;
    }
    for (i = 0u; i < d->n; i++) {
        d->values[x_off + i] = d->est.x[i];
        d->values[sig_off + i] = d->est.sigma[i];
    }
}

static void close_cycle(rp_design *d)
{
    unsigned char head[32];
    size_t i;

    if (!d->cycle_open) {
        return;
    }
    take_estimate(d, RP_V_X_POST, RP_V_SIG_POST);
    d->values[RP_V_NAV + 0u] = d->est.corrected.lat_rad;
    d->values[RP_V_NAV + 1u] = d->est.corrected.lon_rad;
    d->values[RP_V_NAV + 2u] = d->est.corrected.alt_ft;
    d->values[RP_V_NAV + 3u] = d->est.corrected.v_enu_fps[0];
    d->values[RP_V_NAV + 4u] = d->est.corrected.v_enu_fps[1];
    d->values[RP_V_NAV + 5u] = d->est.corrected.v_enu_fps[2];

    memset(head, 0, sizeof head);
    put_u32(head + 0, d->cycle_no);
    put_u32(head + 4, (uint32_t)d->status_tu);
    put_u32(head + 8, (uint32_t)d->status_other);
    put_u32(head + 12, d->n_ins_cycle);
    put_u32(head + 16, d->n_meas);
    put_u32(head + 20, d->accepted_bits);
    put_u32(head + 24, d->prr_bits);
    out_put(&d->out, head, sizeof head);
    out_put(&d->out, d->values, sizeof d->values);

    if (d->counts.handle >= 0) {
        text[0] = '\0';
        cat_u32(text, sizeof text, d->cycle_no);
        cat(text, sizeof text, ",");
        cat_u32(text, sizeof text, d->n_ins_cycle);
        cat(text, sizeof text, ",");
        cat_u32(text, sizeof text, d->ins_insns_sum);
        cat(text, sizeof text, ",");
        cat_u32(text, sizeof text, d->ins_insns_max);
        cat(text, sizeof text, ",");
        cat_u32(text, sizeof text, d->tu_insns);
        cat(text, sizeof text, ",");
        cat_u32(text, sizeof text, d->n_meas);
        for (i = 0u; i < RP_MAX_MEAS; i++) {
            cat(text, sizeof text, ",");
            cat_u32(text, sizeof text, d->meas_insns[i]);
        }
        cat(text, sizeof text, ",");
        cat_u32(text, sizeof text, d->prr_bits);
        cat(text, sizeof text, ",");
        cat_u32(text, sizeof text, d->est_insns);
        cat(text, sizeof text, ",");
        cat_i32(text, sizeof text, d->status_tu);
        cat(text, sizeof text, ",");
        cat_i32(text, sizeof text, d->status_other);
        cat(text, sizeof text, "\n");
        out_text(&d->counts, text);
    }
    d->cycle_open = 0;
    d->status_other = 0;
    d->ins_insns_sum = 0u;
    d->ins_insns_max = 0u;
    d->n_ins_cycle = 0u;
}

/* ---- records ------------------------------------------------------------- */

static void on_init(rp_design *d, const double *f)
{
    igi_nav_state nav;
    rp_call c;
    uint32_t insns;
    int32_t st;
    nav.t_s = (igi_real)f[0];
    nav.lat_rad = (igi_real)f[1];
    nav.lon_rad = (igi_real)f[2];
    nav.alt_ft = (igi_real)f[3];
    nav.v_enu_fps[0] = (igi_real)f[4];
    nav.v_enu_fps[1] = (igi_real)f[5];
    nav.v_enu_fps[2] = (igi_real)f[6];
    nav.wander_rad = (igi_real)f[7];
    memset(&c, 0, sizeof c);
    c.f = &d->filter;
    c.cfg = &d->cfg;
    c.nav = &nav;
    st = call(d, RP_API_INIT, &c, &insns);
    d->initialized = (st == (int32_t)IGI_OK);
    if (!d->initialized) {
        rp_print("igi-replay: igi_filter_init failed\n");
    }
}

static void on_ins(rp_design *d, const double *f)
{
    igi_ins_sample s;
    rp_call c;
    uint32_t insns;
    int32_t st;
    close_cycle(d);
    s.t_s = (igi_real)f[0];
    s.dt_s = (igi_real)f[1];
    s.lat_rad = (igi_real)f[2];
    s.lon_rad = (igi_real)f[3];
    s.alt_ft = (igi_real)f[4];
    s.v_enu_fps[0] = (igi_real)f[5];
    s.v_enu_fps[1] = (igi_real)f[6];
    s.v_enu_fps[2] = (igi_real)f[7];
    s.dv_enu_fps[0] = (igi_real)f[8];
    s.dv_enu_fps[1] = (igi_real)f[9];
    s.dv_enu_fps[2] = (igi_real)f[10];
    s.wander_rad = (igi_real)f[11];
    memset(&c, 0, sizeof c);
    c.f = &d->filter;
    c.ins = &s;
    st = call(d, RP_API_INS, &c, &insns);
    if (st != (int32_t)IGI_OK && d->status_other == 0) {
        d->status_other = st; /* carried into the next cycle's record */
    }
    d->n_ins_cycle++;
    d->ins_insns_sum += insns;
    if (insns > d->ins_insns_max) {
        d->ins_insns_max = insns;
    }
}

static void on_tu(rp_design *d, const double *f)
{
    rp_call c;
    uint32_t insns;
    close_cycle(d);
    memset(&c, 0, sizeof c);
    c.f = &d->filter;
    memset(d->values, 0, sizeof d->values);
    memset(d->meas_insns, 0, sizeof d->meas_insns);
    d->cycle_no++;
    d->cycle_open = 1;
    d->n_meas = 0u;
    d->accepted_bits = 0u;
    d->prr_bits = 0u;
    d->status_tu = call(d, RP_API_TU, &c, &insns);
    d->tu_insns = insns;
    d->values[RP_V_T] = (igi_real)f[0];
    take_estimate(d, RP_V_X_PRE, RP_V_SIG_PRE);
}

static void on_meas(rp_design *d, int is_prr, const double *f)
{
    igi_real sat[3], vel[3];
    igi_meas_result res;
    rp_call c;
    uint32_t insns, i;
    int32_t st;
    if (!d->cycle_open || d->n_meas >= RP_MAX_MEAS) {
        if (d->status_other == 0) {
            d->status_other = (int32_t)IGI_ERR_ORDER; /* harness: stream shape */
        }
        return;
    }
    memset(&res, 0, sizeof res);
    memset(&c, 0, sizeof c);
    sat[0] = (igi_real)f[1];
    sat[1] = (igi_real)f[2];
    sat[2] = (igi_real)f[3];
    c.f = &d->filter;
    c.sat = sat;
    c.res = &res;
    if (is_prr) {
        vel[0] = (igi_real)f[4];
        vel[1] = (igi_real)f[5];
        vel[2] = (igi_real)f[6];
        c.sat_vel = vel;
        c.z = (igi_real)f[7];
        st = call(d, RP_API_PRR, &c, &insns);
    } else {
        c.z = (igi_real)f[4];
        st = call(d, RP_API_PR, &c, &insns);
    }
    i = d->n_meas++;
    d->meas_insns[i] = insns;
    if (is_prr) {
        d->prr_bits |= 1u << i;
    }
    if (st != (int32_t)IGI_OK) {
        if (d->status_other == 0) {
            d->status_other = st;
        }
        return;
    }
    if (res.accepted) {
        d->accepted_bits |= 1u << i;
    }
    d->values[RP_V_MEAS + 4u * i + 0u] = res.predicted;
    d->values[RP_V_MEAS + 4u * i + 1u] = res.residual;
    d->values[RP_V_MEAS + 4u * i + 2u] = res.innov_var;
    d->values[RP_V_MEAS + 4u * i + 3u] = res.norm_innov;
}

/* ---- headers and summary -------------------------------------------------- */

static void write_out_header(rp_design *d)
{
    unsigned char h[RP_OUT_HEADER_BYTES];
    const char *plat = rp_platform_name();
    const char *name;
    size_t i, l;
    memset(h, 0, sizeof h);
    memcpy(h, RP_OUT_MAGIC, sizeof RP_OUT_MAGIC);
    put_u32(h + 8, RP_FORMAT_VERSION);
    put_u32(h + 12, (uint32_t)sizeof(igi_real));
    put_u32(h + 16, (uint32_t)d->design);
    put_u32(h + 20, (uint32_t)d->n);
    put_u32(h + 24, (uint32_t)d->cfg.linearization);
    put_u32(h + 28, (uint32_t)RP_OUT_RECORD_BYTES(sizeof(igi_real)));
    put_u32(h + 32, (uint32_t)sizeof(igi_filter));
    put_u32(h + 36, (uint32_t)sizeof(igi_ud_work));
    put_u32(h + 40, (uint32_t)sizeof(igi_filter_config));
    put_u32(h + 44, (uint32_t)sizeof(igi_filter_estimate));
    l = strlen(plat);
    memcpy(h + 48, plat, l < 15u ? l : 15u);
    for (i = 0u; i < d->n && i < RP_OUT_STATES; i++) {
        if (igi_filter_state_name(d->design, i, &name) == IGI_OK) {
            l = strlen(name);
            memcpy(h + 64u + RP_NAME_BYTES * i, name, l < 15u ? l : 15u);
        }
    }
    out_put(&d->out, h, sizeof h);
}

static void write_summary(rp_design *d, const char *dir, const char *method,
                          uint32_t n_records)
{
    rp_out *o = &d->counts; /* reuse the buffer: counts are closed by now */
    size_t a;
    if (out_open(o, dir, "target_", d->tag, ".txt") != 0) {
        return;
    }
    text[0] = '\0';
    cat(text, sizeof text, "platform=");
    cat(text, sizeof text, rp_platform_name());
    cat(text, sizeof text, "\n");
    kv(text, sizeof text, "real_bytes", (uint32_t)sizeof(igi_real));
    kv(text, sizeof text, "design", (uint32_t)d->design);
    kv(text, sizeof text, "linearization", (uint32_t)d->cfg.linearization);
    kv(text, sizeof text, "n_states", (uint32_t)d->n);
    kv(text, sizeof text, "sizeof_igi_filter", (uint32_t)sizeof(igi_filter));
    kv(text, sizeof text, "sizeof_igi_ud_work", (uint32_t)sizeof(igi_ud_work));
    kv(text, sizeof text, "sizeof_igi_filter_scratch", (uint32_t)sizeof(igi_filter_scratch));
    kv(text, sizeof text, "sizeof_igi_filter_config", (uint32_t)sizeof(igi_filter_config));
    kv(text, sizeof text, "sizeof_igi_filter_estimate", (uint32_t)sizeof(igi_filter_estimate));
    kv(text, sizeof text, "records", n_records);
    kv(text, sizeof text, "cycles", d->cycle_no);
    kv(text, sizeof text, "call_errors", d->n_errors);
    out_text(o, text);
    out_text(o, method);
    for (a = 0u; a < RP_API_COUNT; a++) {
        text[0] = '\0';
        cat(text, sizeof text, "stack_measured.");
        cat(text, sizeof text, rp_api_name[a]);
        cat(text, sizeof text, "=");
        cat_u32(text, sizeof text, d->stack_max[a]);
        cat(text, sizeof text, d->stack_overflow[a] ? "+\n" : "\n");
        cat(text, sizeof text, "insns_max.");
        cat(text, sizeof text, rp_api_name[a]);
        cat(text, sizeof text, "=");
        cat_u32(text, sizeof text, d->insns_max[a]);
        cat(text, sizeof text, "\n");
        out_text(o, text);
    }
    (void)out_close(o);
}

/* ---- main ---------------------------------------------------------------- */

static void usage(void)
{
    rp_print("usage: igi-replay --in PACK --out DIR [--designs ABC]\n"
             "       [--linearization both|legacy|best_estimate|hint] [--no-counts]\n");
}

int replay_main(int argc, char **argv)
{
    static char method[RP_TEXT_BYTES];
    const char *in_path = NULL, *out_dir = NULL, *design_list = "ABC";
    const char *lin = "both";
    char one[2];
    unsigned char head[RP_PACK_HEADER_BYTES];
    uint32_t n_records, got_records = 0u, k;
    int in, i, rc = 0, counts_available;
    size_t di;
    long got;

    want_counts = 1;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--in") == 0 && i + 1 < argc) {
            in_path = argv[++i];
        } else if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
            out_dir = argv[++i];
        } else if (strcmp(argv[i], "--designs") == 0 && i + 1 < argc) {
            design_list = argv[++i];
        } else if (strcmp(argv[i], "--linearization") == 0 && i + 1 < argc) {
            lin = argv[++i];
        } else if (strcmp(argv[i], "--no-counts") == 0) {
            want_counts = 0;
        } else {
            usage();
            return 1;
        }
    }
    if (in_path == NULL || out_dir == NULL || strlen(design_list) > 3u) {
        usage();
        return 1;
    }

    counts_available = want_counts ? rp_measure_init(method, sizeof method) : 0;
    if (!counts_available) {
        method[0] = '\0';
    }

    in = rp_open_read(in_path);
    if (in < 0 || rp_read(in, head, sizeof head) != (long)sizeof head ||
        memcmp(head, RP_PACK_MAGIC, sizeof RP_PACK_MAGIC) != 0 ||
        get_u32(head + 8) != RP_FORMAT_VERSION ||
        get_u32(head + 12) != RP_PACK_RECORD_BYTES || get_f64(head + 16) != 1.5) {
        rp_print("igi-replay: cannot read a packed stream from ");
        rp_print(in_path);
        rp_print("\n");
        return 1;
    }
    n_records = get_u32(head + 24);

    n_designs = 0u;
    for (di = 0u; design_list[di] != '\0'; di++) {
        static const igi_linearization lins[2] = {IGI_LIN_LEGACY, IGI_LIN_BEST_ESTIMATE};
        static const char *const lin_names[3] = {"", "legacy", "best_estimate"};
        size_t li;
        for (li = 0u; li < 2u; li++) {
            rp_design *d = &designs[n_designs];
            char letter = design_list[di];
            igi_linearization want;
            if (strcmp(lin, "both") == 0) {
                want = lins[li];
            } else if (li > 0u) {
                break;
            } else if (strcmp(lin, "legacy") == 0) {
                want = IGI_LIN_LEGACY;
            } else if (strcmp(lin, "best_estimate") == 0) {
                want = IGI_LIN_BEST_ESTIMATE;
            } else if (strcmp(lin, "hint") == 0 && (head[29] == 1u || head[29] == 2u)) {
                want = head[29] == 1u ? IGI_LIN_LEGACY : IGI_LIN_BEST_ESTIMATE;
            } else if (strcmp(lin, "hint") == 0) {
                want = (igi_linearization)0; /* the filter's default */
            } else {
                usage();
                return 1;
            }
            if (n_designs >= RP_MAX_DESIGNS) {
                usage();
                return 1;
            }
            memset(d, 0, sizeof *d);
            d->out.handle = -1;
            d->counts.handle = -1;
            d->letter = letter;
            d->design = letter == 'A' ? IGI_DESIGN_A
                      : letter == 'B' ? IGI_DESIGN_B
                      : letter == 'C' ? IGI_DESIGN_C : (igi_design)0;
            if (igi_filter_default_config(d->design, &d->cfg) != IGI_OK ||
                igi_filter_design_states(d->design, &d->n) != IGI_OK) {
                usage();
                return 1;
            }
            if (want != (igi_linearization)0) {
                d->cfg.linearization = want;
            }
            one[0] = letter;
            one[1] = '\0';
            d->tag[0] = '\0';
            cat(d->tag, sizeof d->tag, one);
            cat(d->tag, sizeof d->tag, "-");
            cat(d->tag, sizeof d->tag,
                lin_names[d->cfg.linearization == IGI_LIN_LEGACY ? 1 : 2]);
            if (out_open(&d->out, out_dir, "out_", d->tag, ".bin") != 0) {
                return 1;
            }
            if (counts_available) {
                if (out_open(&d->counts, out_dir, "counts_", d->tag, ".csv") != 0) {
                    return 1;
                }
                out_text(&d->counts, "cycle,n_ins,ins_insns,ins_insns_max,tu_insns,n_meas,"
                                     "m1,m2,m3,m4,m5,m6,m7,m8,prr_bits,estimate_insns,"
                                     "status_tu,status_other\n");
            }
            write_out_header(d);
            n_designs++;
        }
    }

    text[0] = '\0';
    cat(text, sizeof text, "igi-replay on ");
    cat(text, sizeof text, rp_platform_name());
    cat(text, sizeof text, ": sizeof(igi_filter)=");
    cat_u32(text, sizeof text, (uint32_t)sizeof(igi_filter));
    cat(text, sizeof text, " sizeof(igi_filter_scratch)=");
    cat_u32(text, sizeof text, (uint32_t)sizeof(igi_filter_scratch));
    cat(text, sizeof text, " sizeof(igi_ud_work)=");
    cat_u32(text, sizeof text, (uint32_t)sizeof(igi_ud_work));
    cat(text, sizeof text, " sizeof(igi_real)=");
    cat_u32(text, sizeof text, (uint32_t)sizeof(igi_real));
    cat(text, sizeof text, counts_available ? " (instruction counts on)\n" : "\n");
    rp_print(text);

    for (;;) {
        uint32_t want = n_records - got_records;
        if (want == 0u) {
            break;
        }
        if (want > RP_IN_BATCH) {
            want = RP_IN_BATCH;
        }
        got = rp_read(in, in_buf, (size_t)want * RP_PACK_RECORD_BYTES);
        if (got != (long)((size_t)want * RP_PACK_RECORD_BYTES)) {
            rp_print("igi-replay: short read of the packed stream\n");
            rc = 1;
            break;
        }
        for (k = 0u; k < want; k++) {
            const unsigned char *r = in_buf + (size_t)k * RP_PACK_RECORD_BYTES;
            double f[RP_PACK_FIELDS];
            uint32_t kind = get_u32(r), j;
            for (j = 0u; j < RP_PACK_FIELDS; j++) {
                f[j] = get_f64(r + 8u + 8u * j);
            }
            for (di = 0u; di < n_designs; di++) {
                rp_design *d = &designs[di];
                if (kind == (uint32_t)RP_REC_INIT) {
                    on_init(d, f);
                } else if (!d->initialized) {
                    continue;
                } else if (kind == (uint32_t)RP_REC_INS) {
                    on_ins(d, f);
                } else if (kind == (uint32_t)RP_REC_TU) {
                    on_tu(d, f);
                } else if (kind == (uint32_t)RP_REC_PR) {
                    on_meas(d, 0, f);
                } else if (kind == (uint32_t)RP_REC_PRR) {
                    on_meas(d, 1, f);
                }
            }
        }
        got_records += want;
    }
    (void)rp_close(in);

    for (di = 0u; di < n_designs; di++) {
        rp_design *d = &designs[di];
        close_cycle(d);
        if (out_close(&d->out) != 0 || out_close(&d->counts) != 0) {
            rp_print("igi-replay: write error\n");
            rc = 1;
        }
        write_summary(d, out_dir, method, got_records);
        text[0] = '\0';
        cat(text, sizeof text, "design ");
        cat(text, sizeof text, d->tag);
        cat(text, sizeof text, ": cycles=");
        cat_u32(text, sizeof text, d->cycle_no);
        cat(text, sizeof text, " call_errors=");
        cat_u32(text, sizeof text, d->n_errors);
        cat(text, sizeof text, "\n");
        rp_print(text);
        if (rc == 0 && (d->n_errors > 0u || !d->initialized)) {
            rc = 2;
        }
    }
    return rc;
}
