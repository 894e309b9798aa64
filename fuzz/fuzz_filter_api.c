/*
 * fuzz_filter_api.c -- the filter's public API (igi/filter.h) driven by a
 * byte stream, in the precision of the build (igi_real double, or float
 * with IGI_USE_FLOAT).  Each operation byte picks a call -- init, a
 * configuration or input check, INS sample, time update, pseudo-range,
 * range rate, their raw forms, the baro altitude, feedback, the readouts
 * (the baro prediction among them) -- for any of the designs A..D, with
 * any field of the configuration edited (D's and the tilt floor's
 * included) -- and the bytes
 * after it its arguments: each value is either the nominal one the flight
 * would give (the filter's own INS state moved a little, a satellite about
 * 20 000 km away, a residual of a few feet), that value moved or scaled by
 * the input, or any bit pattern of the type (NaN, infinities, subnormals),
 * so that the decoder reaches the deep states and every edge as well.
 *
 * Checked after every call (the header's contracts):
 * - the status is one the function documents;
 * - after an error the filter is byte for byte as before (memcmp of a
 *   copy), and so is every output the function says it leaves alone;
 * - the call gives the same status, filter and outputs from two scratch
 *   areas pre-filled with different garbage (0x7F.. and 0xFF..: a huge
 *   finite value and NaN), so nothing depends on the scratch's previous
 *   contents;
 * - after a call that returned IGI_OK on an initialized filter: the
 *   estimate, every sigma and the covariance read back IGI_OK and finite,
 *   every D of the U-D factors > 0, the raw state finite.
 */
#include <math.h>
#include <string.h>

#include "fuzz.h"
#include "igi/filter.h"
#include "igi/gps.h"

#define ST(s) (1u << (unsigned)(-(int)(s)))   /* status -> bit */
#define S_OK ST(IGI_OK)
#define S_NULL ST(IGI_ERR_NULL)
#define S_DIM ST(IGI_ERR_DIMENSION)
#define S_NONF ST(IGI_ERR_NONFINITE)
#define S_NPOS ST(IGI_ERR_NOT_POSITIVE)
#define S_NPD ST(IGI_ERR_NOT_POSDEF)
#define S_RANGE ST(IGI_ERR_RANGE)
#define S_ORDER ST(IGI_ERR_ORDER)
#define S_DESIGN ST(IGI_ERR_DESIGN)
#define S_GEOM ST(IGI_ERR_GEOMETRY)
#define S_NUM ST(IGI_ERR_NUMERIC)
#define S_ENV ST(IGI_ERR_ENVELOPE)
#define S_ABI ST(IGI_ERR_ABI)
#define S_TIME ST(IGI_ERR_TIME)

/* The documented codes of each call (igi/filter.h). */
#define DOC_INIT (S_OK | S_ABI | S_NULL | S_DESIGN | S_NONF | S_NPOS | S_RANGE)
#define DOC_INS (S_OK | S_NULL | S_ORDER | S_TIME | S_NONF | S_NPOS | S_RANGE | S_NUM)
#define DOC_TU (S_OK | S_NULL | S_ORDER | S_NONF | S_ENV | S_NPD | S_NUM)
#define DOC_MEAS (S_OK | S_NULL | S_ORDER | S_TIME | S_NONF | S_GEOM | S_RANGE | S_ENV | S_NPD | \
                  S_NUM)
#define DOC_PREDICT (S_OK | S_NULL | S_ORDER | S_NONF | S_GEOM | S_RANGE)
#define DOC_BARO (S_OK | S_NULL | S_ORDER | S_TIME | S_NONF | S_ENV | S_NPD | S_NUM)
#define DOC_PREDICT_BARO (S_OK | S_NULL | S_ORDER | S_NONF)
#define DOC_EST (S_OK | S_NULL | S_ORDER | S_NONF | S_NPD | S_NUM)
#define DOC_COV (DOC_EST | S_DIM)
#define DOC_RAW (S_OK | S_NULL | S_ORDER)
#define DOC_FB (S_OK | S_NULL | S_ORDER | S_RANGE)
#define DOC_CFG (S_OK | S_ABI | S_NULL | S_DESIGN | S_NONF | S_NPOS | S_RANGE)
#define DOC_NAV (S_OK | S_ABI | S_NULL | S_NONF | S_RANGE)
#define DOC_INSCHK (S_OK | S_ABI | S_NULL | S_NONF | S_NPOS | S_RANGE)

static int documented(igi_status st, unsigned doc)
{
    return (int)st <= 0 && (int)st >= -31 && (ST(st) & doc) != 0u;
}

/* ---- The input ----------------------------------------------------------- */

typedef struct input {
    const uint8_t *p;
    size_t n, i;
} input;

static unsigned get_u8(input *in)
{
    return (in->i < in->n) ? in->p[in->i++] : 0u;
}

static int get_s8(input *in)
{
    return (int)get_u8(in) - 128;
}

/* Any bit pattern of T from the input (zeros past its end). */
#define GET_RAW(in, T, out)                                           \
    do {                                                              \
        unsigned char b_[sizeof(T)];                                  \
        size_t k_;                                                    \
        for (k_ = 0; k_ < sizeof(T); ++k_) {                          \
            b_[k_] = (unsigned char)get_u8(in);                       \
        }                                                             \
        memcpy(&(out), b_, sizeof(T));                                \
    } while (0)

/* A value near nominal, by the tag's two low bits: nominal itself,
 * nominal + step * s8, nominal scaled by 2^(s8 / 8); 3 (any bit pattern)
 * is the caller's, in its own type. */
static double near_nominal(input *in, unsigned tag, double nominal, double step)
{
    switch (tag & 3u) {
    case 0u:
        return nominal;
    case 1u:
        return nominal + step * (double)get_s8(in);
    default:
        return nominal * pow(2.0, (double)get_s8(in) / 8.0);
    }
}

static igi_real get_real(input *in, double nominal, double step)
{
    unsigned tag = get_u8(in);
    igi_real r;
    if ((tag & 3u) == 3u) {
        GET_RAW(in, igi_real, r);
        return r;
    }
    return (igi_real)near_nominal(in, tag, nominal, step);
}

static igi_wide get_wide(input *in, double nominal, double step)
{
    unsigned tag = get_u8(in);
    igi_wide w;
    if ((tag & 3u) == 3u) {
        GET_RAW(in, igi_wide, w);
        return w;
    }
    return (igi_wide)near_nominal(in, tag, nominal, step);
}

/* ---- The harness's state --------------------------------------------------- */

static igi_filter f;
static igi_filter fa, fb, before;
static igi_filter_scratch scr, sa, sb;
static igi_filter_config cfg;

/* Two runs of the same call from copies of f with scratch areas filled with
 * different garbage; the filter and outputs must agree.  Then f becomes
 * the result, and on an error it must equal the filter before. */
static void start_pair(void)
{
    memcpy(&before, &f, sizeof f);
    memcpy(&fa, &f, sizeof f);
    memcpy(&fb, &f, sizeof f);
    memset(&sa, 0x7F, sizeof sa);
    memset(&sb, 0xFF, sizeof sb);
    if (f.scratch != NULL) {
        fa.scratch = &sa;
        fb.scratch = &sb;
    }
}

static void end_pair(igi_status sta, igi_status stb, unsigned doc, const void *oa,
                     const void *ob, const void *o_before, size_t o_len, const char *what)
{
    FUZZ_CHECK(documented(sta, doc), what);
    FUZZ_CHECK(sta == stb, "the status does not depend on the scratch");
    if (fa.scratch == &sa || fa.scratch == &sb) {
        fa.scratch = &scr;
    }
    if (fb.scratch == &sa || fb.scratch == &sb) {
        fb.scratch = &scr;
    }
    FUZZ_CHECK(memcmp(&fa, &fb, sizeof fa) == 0, "the filter does not depend on the scratch");
    if (o_len > 0u) {
        FUZZ_CHECK(memcmp(oa, ob, o_len) == 0, "the outputs do not depend on the scratch");
    }
    if (sta != IGI_OK) {
        FUZZ_CHECK(memcmp(&fa, &before, sizeof fa) == 0, "nothing changed after an error");
        if (o_before != NULL) {
            FUZZ_CHECK(memcmp(oa, o_before, o_len) == 0, "the output untouched on an error");
        }
    }
    memcpy(&f, &fa, sizeof f);
}

/* The readouts of an initialized filter after an IGI_OK: all finite, D > 0. */
static void check_healthy(void)
{
    static igi_filter_estimate est;
    static igi_filter_raw raw;
    static igi_real p[IGI_FILTER_MAX_STATES * IGI_FILTER_MAX_STATES];
    igi_status st;
    size_t i, j;
    if (f.magic == 0u || f.scratch == NULL) {
        return;
    }
    st = igi_filter_get_estimate(&f, &est);
    if (st == IGI_ERR_ORDER) {
        return;   /* not initialized (an init refused) */
    }
    FUZZ_CHECK(st == IGI_OK, "the estimate reads back after IGI_OK");
    for (i = 0; i < est.n_states; ++i) {
        FUZZ_CHECK(isfinite(est.x[i]) && isfinite(est.sigma[i]) && est.sigma[i] > 0,
                   "a finite estimate and sigma after IGI_OK");
    }
    FUZZ_CHECK(igi_filter_get_covariance(&f, p, est.n_states) == IGI_OK,
               "the covariance reads back after IGI_OK");
    for (i = 0; i < est.n_states * est.n_states; ++i) {
        FUZZ_CHECK(isfinite(p[i]), "a finite covariance after IGI_OK");
    }
    FUZZ_CHECK(igi_filter_get_raw(&f, &raw) == IGI_OK, "the raw state reads back");
    for (j = 0; j < raw.n_states; ++j) {
        FUZZ_CHECK(raw.ud[j * (j + 1u) / 2u + j] > 0, "every D > 0 after IGI_OK");
        FUZZ_CHECK(isfinite(raw.x[j]), "a finite state after IGI_OK");
    }
}

/* ---- The operations ------------------------------------------------------- */

static void nav_from_input(input *in, igi_nav_state *nav, const igi_nav_state *ref)
{
    nav->t_us = ref->t_us;
    nav->lat_rad = get_real(in, (double)ref->lat_rad, 1e-6);
    nav->lon_rad = get_real(in, (double)ref->lon_rad, 1e-6);
    nav->alt_ft = get_real(in, (double)ref->alt_ft, 10.0);
    nav->v_enu_fps[0] = get_real(in, (double)ref->v_enu_fps[0], 5.0);
    nav->v_enu_fps[1] = get_real(in, (double)ref->v_enu_fps[1], 5.0);
    nav->v_enu_fps[2] = get_real(in, (double)ref->v_enu_fps[2], 1.0);
    nav->wander_rad = get_real(in, (double)ref->wander_rad, 1e-3);
}

static const igi_nav_state nominal_nav = {
    0, IGI_R(0.6), IGI_R(-1.4), IGI_R(20000.0), {IGI_R(500.0), IGI_R(300.0), IGI_R(0.0)},
    IGI_R(0.0)};

static void op_config(input *in)
{
    igi_config_fault fault;
    igi_status st;
    unsigned k, n_edits = get_u8(in) & 7u;
    if (get_u8(in) & 1u) {
        FUZZ_CHECK(igi_filter_default_config(&cfg) == IGI_OK, "default_config");
        cfg.design = (igi_design)(1 + (int)(get_u8(in) % 4u));   /* A..D */
        cfg.linearization = (get_u8(in) & 1u) ? IGI_LIN_LEGACY : IGI_LIN_BEST_ESTIMATE;
    }
    for (k = 0; k < n_edits; ++k) {
        /* an igi_real-aligned field of the configuration, any value near it */
        size_t slots = sizeof cfg / sizeof(igi_real);
        size_t at = (get_u8(in) * 256u + get_u8(in)) % slots;
        igi_real v;
        memcpy(&v, (unsigned char *)&cfg + at * sizeof(igi_real), sizeof v);
        v = get_real(in, (double)v, (double)v * 0.01 + 1e-3);
        memcpy((unsigned char *)&cfg + at * sizeof(igi_real), &v, sizeof v);
    }
    st = igi_filter_config_check(&cfg, &fault);
    FUZZ_CHECK(documented(st, DOC_CFG), "config_check: a documented status");
    FUZZ_CHECK((st == IGI_OK) == (fault.field == NULL), "config_check: a fault names a field");
}

static void op_init(input *in)
{
    igi_nav_state nav;
    igi_status sta, stb;
    nav_from_input(in, &nav, &nominal_nav);
    nav.t_us = (int64_t)get_u8(in) * 1000000;
    {
        igi_config_fault fault;
        igi_status stn = igi_filter_nav_check(&nav, &fault);
        FUZZ_CHECK(documented(stn, DOC_NAV), "nav_check: a documented status");
    }
    start_pair();
    sta = igi_filter_init(&fa, &cfg, &nav, &sa);
    stb = igi_filter_init(&fb, &cfg, &nav, &sb);
    end_pair(sta, stb, DOC_INIT, NULL, NULL, NULL, 0u, "init: a documented status");
}

static void op_ins(input *in)
{
    igi_ins_sample s;
    igi_nav_state nav;
    igi_config_fault fault;
    igi_status sta, stb;
    unsigned b = get_u8(in);
    int64_t dt_us = (b & 0x80u) ? (int64_t)(get_u8(in) * 256u + get_u8(in))
                                : (int64_t)(1u + (b & 0x7Fu)) * 10000;
    double dt = (double)dt_us * 1e-6;
    nav_from_input(in, &nav, &f.nav);
    s.t_us = f.nav.t_us + dt_us;
    s.dt_s = get_real(in, dt, 1e-6);
    s.lat_rad = nav.lat_rad;
    s.lon_rad = nav.lon_rad;
    s.alt_ft = nav.alt_ft;
    memcpy(s.v_enu_fps, nav.v_enu_fps, sizeof s.v_enu_fps);
    s.dv_enu_fps[0] = get_real(in, 0.0, 0.1 * dt);
    s.dv_enu_fps[1] = get_real(in, 0.0, 0.1 * dt);
    s.dv_enu_fps[2] = get_real(in, 32.174 * dt, 0.1 * dt);
    s.wander_rad = nav.wander_rad;
    FUZZ_CHECK(documented(igi_filter_ins_check(&cfg, &s, &fault), DOC_INSCHK),
               "ins_check: a documented status");
    start_pair();
    sta = igi_filter_ins_sample(&fa, &s);
    stb = igi_filter_ins_sample(&fb, &s);
    end_pair(sta, stb, DOC_INS, NULL, NULL, NULL, 0u, "ins_sample: a documented status");
}

static void op_tu(void)
{
    igi_status sta, stb;
    start_pair();
    sta = igi_filter_time_update(&fa);
    stb = igi_filter_time_update(&fb);
    end_pair(sta, stb, DOC_TU, NULL, NULL, NULL, 0u, "time_update: a documented status");
}

/* A satellite about 20 000 km above the INS position, moved by the input;
 * its velocity about 3 km/s. */
static void sat_from_input(input *in, igi_wide sat[3], igi_wide vel[3])
{
    igi_wide r[3] = {IGI_W(1.5e7), IGI_W(-1.0e7), IGI_W(1.2e7)};
    size_t k;
    if (igi_gps_ecef_from_geodetic(f.nav.lat_rad, f.nav.lon_rad, f.nav.alt_ft, r) != IGI_OK) {
        r[0] = IGI_W(1.5e7);
    }
    for (k = 0; k < 3u; ++k) {
        sat[k] = get_wide(in, (double)r[k] * 4.2, 2.0e6);
        vel[k] = get_wide(in, k == 2u ? 0.0 : 1.0e4, 500.0);
    }
}

static void op_meas(input *in, unsigned kind)
{
    static igi_meas_result oa, ob, o0;
    igi_wide sat_w[3], vel_w[3];
    igi_real sat[3], vel[3];
    igi_status sta = IGI_OK, stb = IGI_OK;
    unsigned tb = get_u8(in);
    int64_t t_us = f.nav.t_us + ((tb & 0xF0u) == 0xF0u ? (int64_t)(tb & 0x0Fu) - 8 : 0);
    size_t k;
    sat_from_input(in, sat_w, vel_w);
    for (k = 0; k < 3u; ++k) {
        sat[k] = (igi_real)sat_w[k];
        vel[k] = (igi_real)vel_w[k];
    }
    memset(&o0, 0x3C, sizeof o0);
    memcpy(&oa, &o0, sizeof oa);
    memcpy(&ob, &o0, sizeof ob);
    start_pair();
    switch (kind) {
    case 0u: {
        igi_real z = get_real(in, 0.0, 5.0);
        sta = igi_filter_pseudorange(&fa, t_us, sat, z, &oa);
        stb = igi_filter_pseudorange(&fb, t_us, sat, z, &ob);
        break;
    }
    case 1u: {
        igi_real z = get_real(in, 0.0, 0.5);
        sta = igi_filter_range_rate(&fa, t_us, sat, vel, z, &oa);
        stb = igi_filter_range_rate(&fb, t_us, sat, vel, z, &ob);
        break;
    }
    case 2u: {
        igi_wide rho = IGI_W(6.6e7), pr;
        (void)igi_gps_predict_range(&f.nav, sat_w, &rho);
        pr = get_wide(in, (double)rho, 5.0);
        sta = igi_filter_pseudorange_raw(&fa, t_us, sat_w, pr, &oa);
        stb = igi_filter_pseudorange_raw(&fb, t_us, sat_w, pr, &ob);
        break;
    }
    default: {
        igi_wide rr = IGI_W(0.0), prr;
        (void)igi_gps_predict_range_rate(&f.nav, sat_w, vel_w, &rr);
        prr = get_wide(in, (double)rr, 0.5);
        sta = igi_filter_range_rate_raw(&fa, t_us, sat_w, vel_w, prr, &oa);
        stb = igi_filter_range_rate_raw(&fb, t_us, sat_w, vel_w, prr, &ob);
        break;
    }
    }
    end_pair(sta, stb, DOC_MEAS, &oa, &ob, &o0, sizeof oa, "measurement: a documented status");
    if (sta == IGI_OK) {
        FUZZ_CHECK(isfinite(oa.predicted) && isfinite(oa.residual) && oa.innov_var > 0 &&
                   isfinite(oa.norm_innov) && (oa.accepted == 0 || oa.accepted == 1),
                   "measurement: a finite result");
    }
}

/* The baro-altitude difference, a few feet around 0, at the filter's time
 * or moved (as op_meas). */
static void op_baro(input *in)
{
    static igi_meas_result oa, ob, o0;
    igi_status sta, stb;
    unsigned tb = get_u8(in);
    int64_t t_us = f.nav.t_us + ((tb & 0xF0u) == 0xF0u ? (int64_t)(tb & 0x0Fu) - 8 : 0);
    igi_real z = get_real(in, 0.0, 5.0);
    memset(&o0, 0x3C, sizeof o0);
    memcpy(&oa, &o0, sizeof oa);
    memcpy(&ob, &o0, sizeof ob);
    start_pair();
    sta = igi_filter_baro_altitude(&fa, t_us, z, &oa);
    stb = igi_filter_baro_altitude(&fb, t_us, z, &ob);
    end_pair(sta, stb, DOC_BARO, &oa, &ob, &o0, sizeof oa, "baro_altitude: a documented status");
    if (sta == IGI_OK) {
        FUZZ_CHECK(isfinite(oa.predicted) && isfinite(oa.residual) && oa.innov_var > 0 &&
                   isfinite(oa.norm_innov) && (oa.accepted == 0 || oa.accepted == 1),
                   "baro_altitude: a finite result");
    }
}

static void op_feedback(input *in)
{
    static igi_feedback oa, ob, o0;
    uint32_t groups = (uint32_t)get_u8(in) & 0x3Fu;
    igi_status sta, stb;
    memset(&o0, 0x3C, sizeof o0);
    memcpy(&oa, &o0, sizeof oa);
    memcpy(&ob, &o0, sizeof ob);
    start_pair();
    sta = igi_filter_feedback(&fa, groups, &oa);
    stb = igi_filter_feedback(&fb, groups, &ob);
    end_pair(sta, stb, DOC_FB, &oa, &ob, &o0, sizeof oa, "feedback: a documented status");
}

/* The const calls: documented status, outputs untouched on an error. */
static void op_readout(input *in)
{
    static igi_filter_estimate est, est0;
    static igi_filter_raw raw, raw0;
    static igi_real p[(IGI_FILTER_MAX_STATES + 2) * (IGI_FILTER_MAX_STATES + 2)];
    static igi_real p0[sizeof p / sizeof p[0]];
    igi_real h[IGI_FILTER_MAX_STATES], h0[IGI_FILTER_MAX_STATES], zhat = IGI_R(0.0), zhat0;
    igi_wide sat_w[3], vel_w[3];
    igi_real sat[3], vel[3];
    size_t ld = (size_t)(get_u8(in) % (IGI_FILTER_MAX_STATES + 3u));
    igi_status st;
    size_t k;

    memcpy(&before, &f, sizeof f);
    memset(&est, 0x3C, sizeof est);
    memcpy(&est0, &est, sizeof est);
    st = igi_filter_get_estimate(&f, &est);
    FUZZ_CHECK(documented(st, DOC_EST), "get_estimate: a documented status");
    FUZZ_CHECK(st == IGI_OK || memcmp(&est, &est0, sizeof est) == 0,
               "get_estimate: est untouched on an error");
    memset(p, 0x3C, sizeof p);
    memcpy(p0, p, sizeof p);
    st = igi_filter_get_covariance(&f, p, ld);
    FUZZ_CHECK(documented(st, DOC_COV), "get_covariance: a documented status");
    FUZZ_CHECK(st == IGI_OK || memcmp(p, p0, sizeof p) == 0, "get_covariance: p untouched");
    FUZZ_CHECK(st != IGI_OK || ld >= f.n, "get_covariance: ld >= n");
    {
        /* the readouts from two scratch areas of different garbage agree */
        static igi_filter_estimate ea, eb;
        igi_status sta, stb;
        start_pair();
        memset(&ea, 0x3C, sizeof ea);
        memcpy(&eb, &ea, sizeof eb);
        sta = igi_filter_get_estimate(&fa, &ea);
        stb = igi_filter_get_estimate(&fb, &eb);
        FUZZ_CHECK(sta == stb && memcmp(&ea, &eb, sizeof ea) == 0,
                   "get_estimate does not depend on the scratch");
        memset(p, 0x3C, sizeof p);
        memcpy(p0, p, sizeof p);
        sta = igi_filter_get_covariance(&fa, p, ld);
        stb = igi_filter_get_covariance(&fb, p0, ld);
        FUZZ_CHECK(sta == stb && memcmp(p, p0, sizeof p) == 0,
                   "get_covariance does not depend on the scratch");
    }
    memset(&raw, 0x3C, sizeof raw);
    memcpy(&raw0, &raw, sizeof raw);
    st = igi_filter_get_raw(&f, &raw);
    FUZZ_CHECK(documented(st, DOC_RAW), "get_raw: a documented status");
    FUZZ_CHECK(st == IGI_OK || memcmp(&raw, &raw0, sizeof raw) == 0, "get_raw: untouched");
    sat_from_input(in, sat_w, vel_w);
    for (k = 0; k < 3u; ++k) {
        sat[k] = (igi_real)sat_w[k];
        vel[k] = (igi_real)vel_w[k];
    }
    memset(h, 0x3C, sizeof h);
    memcpy(h0, h, sizeof h);
    zhat0 = zhat;
    st = igi_filter_predict_pr(&f, sat, h, &zhat);
    FUZZ_CHECK(documented(st, DOC_PREDICT), "predict_pr: a documented status");
    FUZZ_CHECK(st == IGI_OK ||
               (memcmp(h, h0, sizeof h) == 0 && memcmp(&zhat, &zhat0, sizeof zhat) == 0),
               "predict_pr: outputs untouched on an error");
    st = igi_filter_predict_prr(&f, sat, vel, h, &zhat);
    FUZZ_CHECK(documented(st, DOC_PREDICT), "predict_prr: a documented status");
    memset(h, 0x3C, sizeof h);
    zhat = zhat0;
    st = igi_filter_predict_baro(&f, h, &zhat);
    FUZZ_CHECK(documented(st, DOC_PREDICT_BARO), "predict_baro: a documented status");
    FUZZ_CHECK(st == IGI_OK ||
               (memcmp(h, h0, sizeof h) == 0 && memcmp(&zhat, &zhat0, sizeof zhat) == 0),
               "predict_baro: outputs untouched on an error");
    FUZZ_CHECK(memcmp(&f, &before, sizeof f) == 0, "a readout changes nothing");
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    input in;
    unsigned steps = 0;
    in.p = data;
    in.n = size;
    in.i = 0;
    memset(&f, 0, sizeof f);
    memset(&scr, 0, sizeof scr);
    (void)igi_filter_default_config(&cfg);
    while (in.i < in.n && steps < 4096u) {
        unsigned op = get_u8(&in);
        steps++;
        switch (op % 11u) {
        case 0u:
            op_init(&in);
            break;
        case 1u:
            op_config(&in);
            break;
        case 2u:
            op_ins(&in);
            break;
        case 3u:
            op_tu();
            break;
        case 4u:
        case 5u:
        case 6u:
        case 7u:
            op_meas(&in, op % 11u - 4u);
            break;
        case 8u:
            op_feedback(&in);
            break;
        case 9u:
            op_readout(&in);
            break;
        default:
            op_baro(&in);
            break;
        }
        check_healthy();
    }
    return 0;
}
