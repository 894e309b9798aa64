/*
 * scenario.c -- the scenario file: YAML (libyaml document API) -> sim_scenario.
 *
 * The tree is walked in a fixed order of sections (start, duration_s,
 * trajectory, maneuvers, jamming, vertical_channel, gps, filter, random,
 * error_sources) and the first fault found is reported with the line of the
 * offending node.  Everything is parsed into a heap copy and copied to the
 * caller's struct only when the whole file is good.
 * The format: docs/scenario.md.  The Python twin: tools/scenario.py.
 */
#include "scenario.h"

#include <yaml.h>

#include "constellation.h"
#include "truth_model.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAP_MAX_KEYS 96
#define FIELD_MAX 160
#define MSG_MAX 400

/* ------------------------------------------------------------------------ */
/* The 54 states: file name, physical dimension, allowed models, x0 rule.   */

typedef enum dim {
    DIM_ANGLE = 0, DIM_RATE, DIM_GSENS, DIM_G2SENS, DIM_ACCEL, DIM_LENGTH,
    DIM_VEL, DIM_NONE, DIM_CSP, DIM_TIME, DIM_COUNT
} dim;

#define M_CONST (1u << SRC_CONSTANT)
#define M_RW    (1u << SRC_RANDOM_WALK)
#define M_MT    (1u << SRC_MARKOV_TIME)
#define M_MD    (1u << SRC_MARKOV_DIST)
#define M_DYN   (1u << SRC_DYNAMIC)
#define M_SRC   (M_CONST | M_RW | M_MT | M_MD)

typedef struct state_meta {
    const char *name;
    dim d;
    unsigned models;
    sim_x0_rule rule;        /* the derivation this state may use (GIVEN: none) */
} state_meta;

static const state_meta STATES[TS_COUNT] = {
    {"dlon", DIM_ANGLE, M_DYN, SIM_X0_EQ_2_16},
    {"dlat", DIM_ANGLE, M_DYN, SIM_X0_EQ_2_15},
    {"dh", DIM_LENGTH, M_DYN, SIM_X0_EQ_2_17},
    {"dve", DIM_VEL, M_DYN, SIM_X0_GIVEN},
    {"dvn", DIM_VEL, M_DYN, SIM_X0_GIVEN},
    {"dvz", DIM_VEL, M_DYN, SIM_X0_GIVEN},
    {"eps_e", DIM_ANGLE, M_DYN, SIM_X0_GIVEN},
    {"eps_n", DIM_ANGLE, M_DYN, SIM_X0_GIVEN},
    {"eps_z", DIM_ANGLE, M_DYN, SIM_X0_GIVEN},
    {"e_hsf", DIM_NONE, M_SRC, SIM_X0_GIVEN},
    {"da_hat", DIM_ACCEL, M_DYN, SIM_X0_EQ_2_18},
    {"tu", DIM_LENGTH, M_RW, SIM_X0_GIVEN},
    {"bu", DIM_VEL, M_DYN, SIM_X0_GIVEN},
    {"DXf", DIM_RATE, M_SRC, SIM_X0_GIVEN},
    {"DYf", DIM_RATE, M_SRC, SIM_X0_GIVEN},
    {"DZf", DIM_RATE, M_SRC, SIM_X0_GIVEN},
    {"DXx", DIM_GSENS, M_SRC, SIM_X0_GIVEN},
    {"DXy", DIM_GSENS, M_SRC, SIM_X0_GIVEN},
    {"DYx", DIM_GSENS, M_SRC, SIM_X0_GIVEN},
    {"DYy", DIM_GSENS, M_SRC, SIM_X0_GIVEN},
    {"DZy", DIM_GSENS, M_SRC, SIM_X0_GIVEN},
    {"DZz", DIM_GSENS, M_SRC, SIM_X0_GIVEN},
    {"DXxy", DIM_G2SENS, M_SRC, SIM_X0_GIVEN},
    {"DYxy", DIM_G2SENS, M_SRC, SIM_X0_GIVEN},
    {"DZyz", DIM_G2SENS, M_SRC, SIM_X0_GIVEN},
    {"GSFx", DIM_NONE, M_SRC, SIM_X0_GIVEN},
    {"GSFy", DIM_NONE, M_SRC, SIM_X0_GIVEN},
    {"GSFz", DIM_NONE, M_SRC, SIM_X0_GIVEN},
    {"XGy", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"XGz", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"YGx", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"YGz", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"ZGx", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"ZGy", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"ABx", DIM_ACCEL, M_SRC, SIM_X0_GIVEN},
    {"ABy", DIM_ACCEL, M_SRC, SIM_X0_GIVEN},
    {"ABz", DIM_ACCEL, M_SRC, SIM_X0_GIVEN},
    {"ASFx", DIM_NONE, M_SRC, SIM_X0_GIVEN},
    {"ASFy", DIM_NONE, M_SRC, SIM_X0_GIVEN},
    {"ASFz", DIM_NONE, M_SRC, SIM_X0_GIVEN},
    {"XAy", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"XAz", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"YAx", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"YAz", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"ZAx", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"ZAy", DIM_ANGLE, M_SRC, SIM_X0_GIVEN},
    {"e_po", DIM_LENGTH, M_SRC, SIM_X0_GIVEN},
    {"dge", DIM_ACCEL, M_SRC, SIM_X0_GIVEN},
    {"dgn", DIM_ACCEL, M_SRC, SIM_X0_GIVEN},
    {"dgz", DIM_ACCEL, M_SRC, SIM_X0_GIVEN},
    {"aging", DIM_ACCEL, M_SRC, SIM_X0_GIVEN},
    {"tru", DIM_VEL, M_SRC, SIM_X0_GIVEN},
    {"c_sp", DIM_CSP, M_SRC, SIM_X0_GIVEN},
    {"tau_b", DIM_TIME, M_SRC, SIM_X0_GIVEN},
};

typedef struct unit_def {
    dim d;
    const char *suffix;      /* "" = no suffix (dimensionless only) */
    double scale;            /* file value * scale = report units */
} unit_def;

static const unit_def UNITS[] = {
    {DIM_ANGLE, "rad", 1.0},
    {DIM_ANGLE, "deg", SIM_DEG},
    {DIM_ANGLE, "arcmin", SIM_ARCMIN},
    {DIM_ANGLE, "arcsec", SIM_ARCSEC},
    {DIM_RATE, "rad_s", 1.0},
    {DIM_RATE, "deg_hr", SIM_DEG_PER_HR},
    {DIM_GSENS, "rad_s_per_fps2", 1.0},
    {DIM_GSENS, "deg_hr_g", SIM_DEG_PER_HR / SIM_G_FPS2},
    {DIM_G2SENS, "rad_s_per_fps2_sq", 1.0},
    {DIM_G2SENS, "deg_hr_g2", SIM_DEG_PER_HR / (SIM_G_FPS2 * SIM_G_FPS2)},
    {DIM_ACCEL, "fps2", 1.0},
    {DIM_ACCEL, "ug", SIM_UG_FPS2},
    {DIM_LENGTH, "ft", 1.0},
    {DIM_LENGTH, "nmi", SIM_FT_PER_NMI},
    {DIM_VEL, "fps", 1.0},
    {DIM_NONE, "", 1.0},
    {DIM_NONE, "ppm", 1.0e-6},
    {DIM_CSP, "ft_per_fps_sq", 1.0},
    {DIM_TIME, "s", 1.0},
};
#define N_UNITS (sizeof UNITS / sizeof UNITS[0])

static const char *const DIM_NAMES[DIM_COUNT] = {
    "an angle", "an angular rate", "a g-sensitive drift", "a g^2-sensitive drift",
    "an acceleration", "a length", "a velocity", "a dimensionless value",
    "a static-pressure coefficient", "a time"
};

/* The report's unit each dimension is stored in (for messages). */
static const char *const STORED_UNITS[DIM_COUNT] = {
    "rad", "rad/s", "(rad/s)/(ft/s^2)", "(rad/s)/(ft/s^2)^2", "ft/s^2", "ft", "ft/s",
    "a ratio", "ft/(ft/s)^2", "s"
};

static const char *const MODEL_NAMES[] = {
    "constant", "random_walk", "markov_time", "markov_dist", "dynamic"
};

const char *scenario_state_name(int state)
{
    if (state < 0 || state >= (int)TS_COUNT) {
        return NULL;
    }
    return STATES[state].name;
}

/* ------------------------------------------------------------------------ */
/* Parse context, messages, mapping views.                                  */

typedef struct pctx {
    yaml_document_t *doc;
    const char *path;
    char *err;
    size_t errlen;
    int x0_line[TS_COUNT];   /* line of each source's initial value (Section 2.5 checks) */
} pctx;

typedef struct mapview {
    yaml_node_t *node;
    size_t n;
    const char *key[MAP_MAX_KEYS];
    yaml_node_t *val[MAP_MAX_KEYS];
    int key_line[MAP_MAX_KEYS];
    char field[FIELD_MAX];
    int line;          /* reported for a missing key: the line of the key owning the mapping */
} mapview;

static int node_line(const yaml_node_t *n)
{
    return (int)n->start_mark.line + 1;
}

static const char *scalar_text(const yaml_node_t *n)
{
    return (const char *)n->data.scalar.value;
}

int scenario_format_error(const sim_scenario *sc, int line, const char *field,
                          const char *what, char *err, size_t errlen)
{
    const char *path = (sc != NULL) ? sc->path : "?";
    if (err == NULL || errlen == 0) {
        return 0;
    }
    return snprintf(err, errlen, "%s:%d: field '%s': %s", path, line,
                    field != NULL ? field : "", what != NULL ? what : "");
}

static int failv(pctx *p, int line, const char *field, const char *fmt, va_list ap)
{
    char msg[MSG_MAX];
    (void)vsnprintf(msg, sizeof msg, fmt, ap);
    (void)snprintf(p->err, p->errlen, "%s:%d: field '%s': %s", p->path, line, field, msg);
    return SCN_ERR_INVALID;
}

static int fail(pctx *p, int line, const char *field, const char *fmt, ...)
{
    int rc;
    va_list ap;
    va_start(ap, fmt);
    rc = failv(p, line, field, fmt, ap);
    va_end(ap);
    return rc;
}

/* Append src to dst (capacity n), truncating. */
static void append(char *dst, size_t n, const char *src)
{
    size_t used = strlen(dst);
    size_t len = strlen(src);
    if (used + 1 >= n) {
        return;
    }
    if (len > n - 1 - used) {
        len = n - 1 - used;
    }
    memcpy(dst + used, src, len);
    dst[used + len] = '\0';
}

/* dst = prefix.key (or key when prefix is empty), truncated to n. */
static void join(char *dst, size_t n, const char *prefix, const char *key)
{
    dst[0] = '\0';
    append(dst, n, prefix);
    if (prefix[0] != '\0') {
        append(dst, n, ".");
    }
    append(dst, n, key);
}

/* list = words[0], words[1], ... (the first nwords), truncated to n. */
static void word_list(char *list, size_t n, const char *const *words, size_t nwords)
{
    size_t i, used = 0;
    list[0] = '\0';
    for (i = 0; i < nwords && used + 2 < n; ++i) {
        int w = snprintf(list + used, n - used, "%s%s", i > 0 ? ", " : "", words[i]);
        if (w < 0) {
            break;
        }
        used += (size_t)w;
    }
}

static int is_null_scalar(const yaml_node_t *n)
{
    const char *s = scalar_text(n);
    return n->data.scalar.style == YAML_PLAIN_SCALAR_STYLE &&
           (s[0] == '\0' || strcmp(s, "~") == 0 || strcmp(s, "null") == 0 ||
            strcmp(s, "Null") == 0 || strcmp(s, "NULL") == 0);
}

/* Open a mapping node.  allowed: NULL-terminated key list, or NULL to accept
 * any key (the caller checks). */
static int map_open(pctx *p, yaml_node_t *node, const char *field,
                    const char *const *allowed, mapview *mv)
{
    yaml_node_pair_t *pair;
    const char *shown = field[0] != '\0' ? field : "(document)";
    memset(mv, 0, sizeof *mv);
    (void)snprintf(mv->field, sizeof mv->field, "%s", field);
    mv->node = node;
    mv->line = node_line(node);
    if (node->type != YAML_MAPPING_NODE) {
        return fail(p, node_line(node), shown, "expected a mapping of keys to values");
    }
    for (pair = node->data.mapping.pairs.start; pair < node->data.mapping.pairs.top; ++pair) {
        yaml_node_t *k = yaml_document_get_node(p->doc, pair->key);
        yaml_node_t *v = yaml_document_get_node(p->doc, pair->value);
        const char *ks;
        char kf[FIELD_MAX];
        size_t i;
        if (k == NULL || v == NULL) {
            return fail(p, node_line(node), shown, "malformed mapping");
        }
        if (k->type != YAML_SCALAR_NODE || k->data.scalar.style != YAML_PLAIN_SCALAR_STYLE) {
            return fail(p, node_line(k), shown, "keys must be plain names");
        }
        ks = scalar_text(k);
        join(kf, sizeof kf, field, ks);
        for (i = 0; i < mv->n; ++i) {
            if (strcmp(mv->key[i], ks) == 0) {
                return fail(p, node_line(k), kf, "duplicate key (first given at line %d)",
                            mv->key_line[i]);
            }
        }
        if (allowed != NULL) {
            size_t a;
            int found = 0;
            for (a = 0; allowed[a] != NULL; ++a) {
                if (strcmp(allowed[a], ks) == 0) {
                    found = 1;
                    break;
                }
            }
            if (!found) {
                char list[MSG_MAX];
                word_list(list, sizeof list, allowed, a);   /* a: the count, the loop ran out */
                return fail(p, node_line(k), kf, "unknown key (expected one of: %s)", list);
            }
        }
        if (mv->n >= MAP_MAX_KEYS) {
            return fail(p, node_line(k), kf, "too many keys in one mapping (max %d)",
                        MAP_MAX_KEYS);
        }
        mv->key[mv->n] = ks;
        mv->val[mv->n] = v;
        mv->key_line[mv->n] = node_line(k);
        mv->n++;
    }
    return SCN_OK;
}

static yaml_node_t *map_find(const mapview *mv, const char *key)
{
    size_t i;
    for (i = 0; i < mv->n; ++i) {
        if (strcmp(mv->key[i], key) == 0) {
            return mv->val[i];
        }
    }
    return NULL;
}

/* Line of key in the mapping (the mapping's own line when absent). */
static int map_key_line(const mapview *mv, const char *key)
{
    size_t i;
    for (i = 0; i < mv->n; ++i) {
        if (strcmp(mv->key[i], key) == 0) {
            return mv->key_line[i];
        }
    }
    return mv->line;
}

static int map_value_line(const mapview *mv, const char *key)
{
    yaml_node_t *v = map_find(mv, key);
    return v != NULL ? node_line(v) : node_line(mv->node);
}

/* ------------------------------------------------------------------------ */
/* Scalars.                                                                 */

static const char *skip_sign(const char *s)
{
    return (*s == '+' || *s == '-') ? s + 1 : s;
}

/* Past the decimal digits at s, adding their count to *digits. */
static const char *skip_digits(const char *s, int *digits)
{
    while (*s >= '0' && *s <= '9') {
        ++s;
        ++*digits;
    }
    return s;
}

static int is_decimal(const char *s)
{
    int digits = 0;
    s = skip_digits(skip_sign(s), &digits);
    if (*s == '.') {
        s = skip_digits(s + 1, &digits);
    }
    if (digits == 0) {
        return 0;
    }
    if (*s == 'e' || *s == 'E') {
        int ed = 0;
        s = skip_digits(skip_sign(s + 1), &ed);
        if (ed == 0) {
            return 0;
        }
    }
    return *s == '\0';
}

static int is_integer_text(const char *s)
{
    int digits = 0;
    s = skip_digits(skip_sign(s), &digits);
    return digits > 0 && *s == '\0';
}

/* Common checks of a scalar value; kind names what was expected. */
static int scalar_check(pctx *p, yaml_node_t *n, const char *field, const char *kind)
{
    if (n->type != YAML_SCALAR_NODE) {
        return fail(p, node_line(n), field, "expected %s, got a %s", kind,
                    n->type == YAML_MAPPING_NODE ? "mapping" : "sequence");
    }
    if (is_null_scalar(n)) {
        return fail(p, node_line(n), field, "no value given (expected %s)", kind);
    }
    if (n->data.scalar.style != YAML_PLAIN_SCALAR_STYLE) {
        return fail(p, node_line(n), field, "expected %s, got the quoted string '%s'", kind,
                    scalar_text(n));
    }
    return SCN_OK;
}

/* The text of a literal in a message: whole up to LITERAL_SHOWN characters,
 * else its first LITERAL_SHOWN - 3 characters and "..." (both readers alike,
 * whatever the buffer sizes).  Characters, not bytes: libyaml hands over
 * valid UTF-8, cut only before a lead byte (not 10xxxxxx), as Python's str. */
#define LITERAL_SHOWN 64
#define UTF8_MAX_BYTES 4
#define LITERAL_BUF ((LITERAL_SHOWN - 3) * UTF8_MAX_BYTES + 4)

static const char *literal(const char *s, char buf[LITERAL_BUF])
{
    size_t chars = 0, cut = 0, i;
    for (i = 0; s[i] != '\0'; ++i) {
        if (((unsigned char)s[i] & 0xC0u) != 0x80u) {
            if (chars == LITERAL_SHOWN - 3) {
                cut = i; /* where character LITERAL_SHOWN - 2 starts */
            }
            ++chars;
        }
    }
    if (chars <= LITERAL_SHOWN) {
        return s;
    }
    memcpy(buf, s, cut);
    memcpy(buf + cut, "...", 4);
    return buf;
}

/* 1 when a digit of the mantissa (before any exponent) is not 0. */
static int mantissa_nonzero(const char *s)
{
    for (; *s != '\0' && *s != 'e' && *s != 'E'; ++s) {
        if (*s >= '1' && *s <= '9') {
            return 1;
        }
    }
    return 0;
}

/* The rule of both readers (docs/scenario.md): decimal notation only, and
 * the correctly rounded value must be finite and, unless every digit of the
 * mantissa is 0, at least the smallest normal double in magnitude.  A
 * physical quantity written below 2.2e-308 or beyond 1.8e308 is a typo; a
 * subnormal would also carry fewer significant digits than written. */
int scenario_parse_number(const char *text, double *value, char *why, size_t whylen)
{
    char shown[LITERAL_BUF];
    double v;
    if (text == NULL || value == NULL || why == NULL || whylen == 0) {
        return SCN_ERR_ARG;
    }
    why[0] = '\0';
    if (!is_decimal(text)) {
        (void)snprintf(why, whylen, "expected a number, got '%s'", literal(text, shown));
        return SCN_ERR_INVALID;
    }
    v = strtod(text, NULL);   /* errno is not consulted: the value decides */
    if (!isfinite(v)) {
        (void)snprintf(why, whylen, "number '%s' is beyond the largest double (%g)",
                       literal(text, shown), DBL_MAX);
        return SCN_ERR_INVALID;
    }
    if (fabs(v) < DBL_MIN && mantissa_nonzero(text)) {
        (void)snprintf(why, whylen,
                       "number '%s' is below the smallest normal double (%g) but not 0: "
                       "write 0 for zero",
                       literal(text, shown), DBL_MIN);
        return SCN_ERR_INVALID;
    }
    *value = v;
    return SCN_OK;
}

static int node_number(pctx *p, yaml_node_t *n, const char *field, double *out)
{
    char why[MSG_MAX];
    int rc = scalar_check(p, n, field, "a number");
    if (rc != SCN_OK) {
        return rc;
    }
    if (scenario_parse_number(scalar_text(n), out, why, sizeof why) != SCN_OK) {
        return fail(p, node_line(n), field, "%s", why);
    }
    return SCN_OK;
}

/* Every value the reader computes from the file's numbers (unit
 * conversions, densities, correlation parameters, the worst case of the
 * Section 2.5 equations) passes here before it is stored: a result beyond
 * the largest double, or one below the smallest normal double when the
 * exact result is not 0 (nonzero), is refused at the line and field it
 * comes from; fmt names the value ("1e+305 nmi converted to ft"). */
static int derived(pctx *p, int line, const char *field, double v, int nonzero, double *out,
                   const char *fmt, ...)
{
    char what[MSG_MAX];
    va_list ap;
    int over = !isfinite(v);
    if (!over && !(nonzero && fabs(v) < DBL_MIN)) {
        *out = v;
        return SCN_OK;
    }
    va_start(ap, fmt);
    (void)vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    if (over) {
        return fail(p, line, field, "%s is beyond the largest double (%g)", what, DBL_MAX);
    }
    return fail(p, line, field, "%s is below the smallest normal double (%g)", what, DBL_MIN);
}

/* 2 a b c (div 0) or 2 a b / c (div 1), evaluated in that order on the
 * mantissas (frexp) with the exponents summed apart and applied once
 * (ldexp): no intermediate overflow or underflow refuses a result that is a
 * normal double, and since scaling by 2^k is exact such a result is the
 * plain left-to-right expression's, bit for bit (both readers alike). */
static double twice_product(double a, double b, double c, int div)
{
    int ea = 0, eb = 0, ec = 0;
    double ma = frexp(a, &ea), mb = frexp(b, &eb), mc = frexp(c, &ec);
    if (div) {
        return ldexp(2.0 * ma * mb / mc, ea + eb - ec);
    }
    return ldexp(2.0 * ma * mb * mc, ea + eb + ec);
}

/* *out = x * scale (file unit from -> report unit to), checked. */
static int convert(pctx *p, int line, const char *field, double x, double scale,
                   const char *from, const char *to, double *out)
{
    return derived(p, line, field, x * scale, x != 0.0, out, "%g %s converted to %s", x, from,
                   to);
}

/* The same for the number under key of mv (its value's line and field). */
static int convert_key(pctx *p, const mapview *mv, const char *key, double x, double scale,
                       const char *from, const char *to, double *out)
{
    char f[FIELD_MAX];
    join(f, sizeof f, mv->field, key);
    return convert(p, map_value_line(mv, key), f, x, scale, from, to, out);
}

static int node_uint64(pctx *p, yaml_node_t *n, const char *field, uint64_t *out)
{
    int rc = scalar_check(p, n, field, "an integer");
    char shown[LITERAL_BUF];
    const char *s;
    uint64_t v = 0;
    if (rc != SCN_OK) {
        return rc;
    }
    s = scalar_text(n);
    if (!is_integer_text(s)) {
        return fail(p, node_line(n), field, "expected an integer, got '%s'", literal(s, shown));
    }
    if (*s == '-') {
        return fail(p, node_line(n), field, "must not be negative (got %s)", literal(s, shown));
    }
    if (*s == '+') {
        ++s;
    }
    for (; *s != '\0'; ++s) {
        uint64_t d = (uint64_t)(*s - '0');
        if (v > (UINT64_MAX - d) / 10u) {
            return fail(p, node_line(n), field, "integer '%s' is out of range",
                        literal(scalar_text(n), shown));
        }
        v = v * 10u + d;
    }
    *out = v;
    return SCN_OK;
}

static int node_int(pctx *p, yaml_node_t *n, const char *field, int lo, int hi, int *out)
{
    int rc = scalar_check(p, n, field, "an integer");
    char shown[LITERAL_BUF];
    long v;
    if (rc != SCN_OK) {
        return rc;
    }
    if (!is_integer_text(scalar_text(n))) {
        return fail(p, node_line(n), field, "expected an integer, got '%s'",
                    literal(scalar_text(n), shown));
    }
    errno = 0;
    v = strtol(scalar_text(n), NULL, 10);
    if (errno == ERANGE || v < (long)lo || v > (long)hi) {
        return fail(p, node_line(n), field, "must be an integer in [%d, %d] (got %s)", lo, hi,
                    literal(scalar_text(n), shown));
    }
    *out = (int)v;
    return SCN_OK;
}

static int node_bool(pctx *p, yaml_node_t *n, const char *field, int *out)
{
    int rc = scalar_check(p, n, field, "true or false");
    if (rc != SCN_OK) {
        return rc;
    }
    if (strcmp(scalar_text(n), "true") == 0) {
        *out = 1;
    } else if (strcmp(scalar_text(n), "false") == 0) {
        *out = 0;
    } else {
        return fail(p, node_line(n), field, "expected true or false, got '%s'", scalar_text(n));
    }
    return SCN_OK;
}

/* A word from a fixed list; returns its index in *out. */
static int node_word(pctx *p, yaml_node_t *n, const char *field, const char *const *words,
                     size_t nwords, int *out)
{
    int rc = scalar_check(p, n, field, "a name");
    size_t i;
    char list[MSG_MAX];
    if (rc != SCN_OK) {
        return rc;
    }
    for (i = 0; i < nwords; ++i) {
        if (strcmp(scalar_text(n), words[i]) == 0) {
            *out = (int)i;
            return SCN_OK;
        }
    }
    word_list(list, sizeof list, words, nwords);
    return fail(p, node_line(n), field, "'%s' is not one of: %s", scalar_text(n), list);
}

/* Number under key; *present tells whether it was there.  required: error
 * at the mapping's line when missing. */
static int get_num(pctx *p, const mapview *mv, const char *key, int required, double *out,
                   int *present)
{
    char f[FIELD_MAX];
    yaml_node_t *v = map_find(mv, key);
    join(f, sizeof f, mv->field, key);
    if (present != NULL) {
        *present = 0;
    }
    if (v == NULL) {
        if (required) {
            return fail(p, mv->line, f, "required field missing");
        }
        return SCN_OK;
    }
    if (present != NULL) {
        *present = 1;
    }
    return node_number(p, v, f, out);
}

/* Required number with an open/closed range check.  lo/hi may be +-HUGE_VAL. */
static int get_range(pctx *p, const mapview *mv, const char *key, int required, double lo,
                     int lo_open, double hi, int hi_open, double *out, int *present)
{
    char f[FIELD_MAX];
    double v = 0.0;
    int have = 0;
    int rc = get_num(p, mv, key, required, &v, &have);
    if (present != NULL) {
        *present = have;
    }
    if (rc != SCN_OK || !have) {
        return rc;
    }
    join(f, sizeof f, mv->field, key);
    if ((lo_open ? !(v > lo) : !(v >= lo)) || (hi_open ? !(v < hi) : !(v <= hi))) {
        if (isinf(hi)) {
            return fail(p, map_value_line(mv, key), f, "must be %s %g (got %g)",
                        lo_open ? ">" : ">=", lo, v);
        }
        if (isinf(lo)) {
            return fail(p, map_value_line(mv, key), f, "must be %s %g (got %g)",
                        hi_open ? "<" : "<=", hi, v);
        }
        return fail(p, map_value_line(mv, key), f, "must be in %s%g, %g%s (got %g)",
                    lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]", v);
    }
    *out = v;
    return SCN_OK;
}

/* Integer in [lo, hi] under key; left untouched when absent and not required. */
static int get_int(pctx *p, const mapview *mv, const char *key, int required, int lo, int hi,
                   int *out)
{
    char f[FIELD_MAX];
    yaml_node_t *v = map_find(mv, key);
    join(f, sizeof f, mv->field, key);
    if (v == NULL) {
        return required ? fail(p, mv->line, f, "required field missing") : SCN_OK;
    }
    return node_int(p, v, f, lo, hi, out);
}

static int get_sub(pctx *p, const mapview *mv, const char *key, int required, yaml_node_t **out)
{
    char f[FIELD_MAX];
    *out = map_find(mv, key);
    if (*out == NULL && required) {
        join(f, sizeof f, mv->field, key);
        return fail(p, mv->line, f, "required field missing");
    }
    return SCN_OK;
}

#define TRY(expr)              \
    do {                       \
        int rc_ = (expr);      \
        if (rc_ != SCN_OK) {   \
            return rc_;        \
        }                      \
    } while (0)

/* ------------------------------------------------------------------------ */
/* Sections.                                                                */

#define ALT_MIN_FT (-1000.0)
#define ALT_MAX_FT 100000.0   /* choice: well above an F-4's ceiling */
#define SPEED_MIN_FPS 100.0   /* choice: the point-mass model needs v well above 0 */
#define SPEED_MAX_FPS 3000.0
#define FPA_MAX_DEG 60.0      /* choice: keeps cos(gamma) away from 0 */
#define LOAD_MAX_G 9.0        /* choice: structural limit of the airframe */
#define LOAD_MIN_G (-3.0)

static int parse_start(pctx *p, yaml_node_t *root_map_node, sim_scenario *sc, const mapview *top)
{
    static const char *const keys[] = {"lat_deg", "lon_deg", "alt_ft", "speed_fps",
                                       "heading_deg", "gps_epoch_s", NULL};
    yaml_node_t *n;
    mapview mv;
    double v;
    (void)root_map_node;
    TRY(get_sub(p, top, "start", 1, &n));
    sc->line_start = node_line(n);
    TRY(map_open(p, n, "start", keys, &mv));
    mv.line = map_key_line(top, "start");
    TRY(get_range(p, &mv, "lat_deg", 1, -85.0, 0, 85.0, 0, &v, NULL));
    TRY(convert_key(p, &mv, "lat_deg", v, SIM_DEG, "deg", "rad", &sc->lat0_rad));
    TRY(get_range(p, &mv, "lon_deg", 1, -180.0, 0, 360.0, 1, &v, NULL));
    TRY(convert_key(p, &mv, "lon_deg", v, SIM_DEG, "deg", "rad", &sc->lon0_rad));
    TRY(get_num(p, &mv, "alt_ft", 1, &v, NULL));
    if (v < ALT_MIN_FT) {
        return fail(p, map_value_line(&mv, "alt_ft"), "start.alt_ft",
                    "altitude %g ft is below -1000 ft", v);
    }
    TRY(get_range(p, &mv, "alt_ft", 1, ALT_MIN_FT, 0, ALT_MAX_FT, 0, &sc->alt0_ft, NULL));
    TRY(get_range(p, &mv, "speed_fps", 1, SPEED_MIN_FPS, 0, SPEED_MAX_FPS, 0, &sc->speed0_fps,
                  NULL));
    TRY(get_range(p, &mv, "heading_deg", 1, 0.0, 0, 360.0, 1, &v, NULL));
    TRY(convert_key(p, &mv, "heading_deg", v, SIM_DEG, "deg", "rad", &sc->heading0_rad));
    TRY(get_num(p, &mv, "gps_epoch_s", 1, &sc->gps_epoch_s, NULL));
    sc->line_gps_epoch = map_value_line(&mv, "gps_epoch_s");
    return SCN_OK;
}

static void autopilot_defaults(sim_autopilot *ap)
{
    ap->roll_tau_s = 0.5;
    ap->roll_rate_max_rps = 90.0 * SIM_DEG;
    ap->load_tau_s = 0.25;
    ap->g_onset_max_gps = 4.0;
    ap->fpa_tau_s = 1.5;
    ap->speed_tau_s = 5.0;
    ap->accel_tau_s = 1.0;
    ap->accel_max_fps2 = 10.0;
    ap->max_fpa_rad = 10.0 * SIM_DEG;
    ap->n_min = 0.0;
    ap->n_max = 4.0;
    ap->hold_bank_max_rad = 30.0 * SIM_DEG;
    ap->heading_tol_rad = 1.0 * SIM_DEG;
    ap->alt_tol_ft = 20.0;
    ap->speed_tol_fps = 0.5;
    ap->goal_timeout_s = 600.0;
    ap->substeps = 10;
}

static int parse_trajectory(pctx *p, const mapview *top, sim_scenario *sc)
{
    static const char *const keys[] = {"rate_hz", "autopilot", NULL};
    static const char *const apkeys[] = {
        "roll_tau_s", "roll_rate_max_deg_s", "load_tau_s", "g_onset_max_g_s", "fpa_tau_s",
        "speed_tau_s", "accel_tau_s", "accel_max_fps2", "max_fpa_deg", "n_min", "n_max",
        "hold_bank_max_deg", "heading_tol_deg", "alt_tol_ft", "speed_tol_fps",
        "goal_timeout_s", "substeps", NULL};
    yaml_node_t *n, *apn;
    mapview mv, ap;
    double v;
    int have;
    sim_autopilot *a = &sc->autopilot;
    sc->traj_rate_hz = 10.0;
    sc->line_rate_hz = top->line;   /* the default rate (10 Hz) has no line of its own */
    autopilot_defaults(a);
    TRY(get_sub(p, top, "trajectory", 0, &n));
    if (n == NULL) {
        return SCN_OK;
    }
    TRY(map_open(p, n, "trajectory", keys, &mv));
    mv.line = map_key_line(top, "trajectory");
    TRY(get_range(p, &mv, "rate_hz", 0, 0.0, 1, 1000.0, 0, &sc->traj_rate_hz, NULL));
    sc->line_rate_hz = map_find(&mv, "rate_hz") != NULL ? map_value_line(&mv, "rate_hz")
                                                        : mv.line;
    TRY(get_sub(p, &mv, "autopilot", 0, &apn));
    if (apn == NULL) {
        return SCN_OK;
    }
    TRY(map_open(p, apn, "trajectory.autopilot", apkeys, &ap));
    ap.line = map_key_line(&mv, "autopilot");
    TRY(get_range(p, &ap, "roll_tau_s", 0, 0.0, 1, 10.0, 0, &a->roll_tau_s, NULL));
    TRY(get_range(p, &ap, "roll_rate_max_deg_s", 0, 0.0, 1, 720.0, 0, &v, &have));
    if (have) {
        TRY(convert_key(p, &ap, "roll_rate_max_deg_s", v, SIM_DEG, "deg/s", "rad/s",
                        &a->roll_rate_max_rps));
    }
    TRY(get_range(p, &ap, "load_tau_s", 0, 0.0, 1, 10.0, 0, &a->load_tau_s, NULL));
    TRY(get_range(p, &ap, "g_onset_max_g_s", 0, 0.0, 1, 50.0, 0, &a->g_onset_max_gps, NULL));
    TRY(get_range(p, &ap, "fpa_tau_s", 0, 0.0, 1, 60.0, 0, &a->fpa_tau_s, NULL));
    TRY(get_range(p, &ap, "speed_tau_s", 0, 0.0, 1, 600.0, 0, &a->speed_tau_s, NULL));
    TRY(get_range(p, &ap, "accel_tau_s", 0, 0.0, 1, 60.0, 0, &a->accel_tau_s, NULL));
    TRY(get_range(p, &ap, "accel_max_fps2", 0, 0.0, 1, 200.0, 0, &a->accel_max_fps2, NULL));
    TRY(get_range(p, &ap, "max_fpa_deg", 0, 0.0, 1, FPA_MAX_DEG, 0, &v, &have));
    if (have) {
        TRY(convert_key(p, &ap, "max_fpa_deg", v, SIM_DEG, "deg", "rad", &a->max_fpa_rad));
    }
    TRY(get_range(p, &ap, "n_min", 0, LOAD_MIN_G, 0, 1.0, 1, &a->n_min, NULL));
    TRY(get_range(p, &ap, "n_max", 0, 1.0, 1, LOAD_MAX_G, 0, &a->n_max, NULL));
    TRY(get_range(p, &ap, "hold_bank_max_deg", 0, 0.0, 1, 90.0, 1, &v, &have));
    if (have) {
        TRY(convert_key(p, &ap, "hold_bank_max_deg", v, SIM_DEG, "deg", "rad",
                        &a->hold_bank_max_rad));
    }
    TRY(get_range(p, &ap, "heading_tol_deg", 0, 0.0, 1, 45.0, 0, &v, &have));
    if (have) {
        TRY(convert_key(p, &ap, "heading_tol_deg", v, SIM_DEG, "deg", "rad",
                        &a->heading_tol_rad));
    }
    TRY(get_range(p, &ap, "alt_tol_ft", 0, 0.0, 1, 10000.0, 0, &a->alt_tol_ft, NULL));
    TRY(get_range(p, &ap, "speed_tol_fps", 0, 0.0, 1, 100.0, 0, &a->speed_tol_fps, NULL));
    TRY(get_range(p, &ap, "goal_timeout_s", 0, 0.0, 1, 86400.0, 0, &a->goal_timeout_s, NULL));
    return get_int(p, &ap, "substeps", 0, 1, 1000, &a->substeps);
}

/* bank_deg or load_factor (level-turn equivalent bank = acos(1/n)). */
static int get_bank(pctx *p, const mapview *mv, sim_maneuver *m)
{
    char f[FIELD_MAX];
    int hb = 0, hn = 0;
    double b = 0.0, n = 0.0;
    TRY(get_num(p, mv, "bank_deg", 0, &b, &hb));
    TRY(get_num(p, mv, "load_factor", 0, &n, &hn));
    if (hb && hn) {
        join(f, sizeof f, mv->field, "load_factor");
        return fail(p, map_value_line(mv, "load_factor"), f,
                    "give bank_deg or load_factor, not both");
    }
    if (!hb && !hn) {
        join(f, sizeof f, mv->field, "bank_deg");
        return fail(p, mv->line, f, "required field missing (or load_factor)");
    }
    if (hb) {
        join(f, sizeof f, mv->field, "bank_deg");
        if (fabs(b) >= 90.0) {
            return fail(p, map_value_line(mv, "bank_deg"), f,
                        "bank of %g deg: must be less than 90 deg", b);
        }
        if (!(b > 0.0)) {
            return fail(p, map_value_line(mv, "bank_deg"), f,
                        "must be > 0 (the direction comes from the heading change)");
        }
        TRY(convert_key(p, mv, "bank_deg", b, SIM_DEG, "deg", "rad", &m->bank_rad));
    } else {
        join(f, sizeof f, mv->field, "load_factor");
        if (!(n > 1.0) || n > LOAD_MAX_G) {
            return fail(p, map_value_line(mv, "load_factor"), f,
                        "a level turn needs a load factor in (1, %g] g (got %g)", LOAD_MAX_G, n);
        }
        TRY(derived(p, map_value_line(mv, "load_factor"), f, acos(1.0 / n), 1, &m->bank_rad,
                    "the bank acos(1 / load_factor)"));
    }
    return SCN_OK;
}

static int get_direction(pctx *p, const mapview *mv, const char *key, int allow_shortest,
                         int *dir)
{
    static const char *const words[] = {"right", "left", "shortest"};
    char f[FIELD_MAX];
    yaml_node_t *n = map_find(mv, key);
    int w = 0;
    if (n == NULL) {
        return SCN_OK;
    }
    join(f, sizeof f, mv->field, key);
    TRY(node_word(p, n, f, words, allow_shortest ? 3u : 2u, &w));
    *dir = (w == 0) ? 1 : (w == 1 ? -1 : 0);
    return SCN_OK;
}

static int parse_maneuver(pctx *p, yaml_node_t *node, size_t idx, sim_maneuver *m)
{
    static const char *const kinds[] = {"straight", "speed_change", "turn", "pull",
                                        "climb", "dive", "zigzag", "figure_eight"};
#define COMMON "type", "duration_s", "until_t_s", "altitude_ft", "max_fpa_deg", "speed_fps", \
               "accel_fps2", "n_min", "n_max"
    static const char *const k_straight[] = {COMMON, NULL};
    static const char *const k_speed[] = {COMMON, NULL};
    static const char *const k_turn[] = {COMMON, "heading_change_deg", "heading_deg",
                                         "direction", "bank_deg", "load_factor", NULL};
    static const char *const k_pull[] = {COMMON, "load_factor", "fpa_deg", NULL};
    static const char *const k_climb[] = {COMMON, "fpa_deg", NULL};
    static const char *const k_zig[] = {COMMON, "amplitude_deg", "swings", "bank_deg",
                                        "load_factor", "first", NULL};
    static const char *const k_fig8[] = {COMMON, "bank_deg", "load_factor", "first", NULL};
#undef COMMON
    static const char *const *const allowed[] = {k_straight, k_speed, k_turn, k_pull,
                                                 k_climb, k_climb, k_zig, k_fig8};
    char field[FIELD_MAX], f[FIELD_MAX];
    mapview mv;
    yaml_node_t *tn;
    int kind = 0, have = 0, hd = 0, hu = 0;
    double v = 0.0;
    (void)snprintf(field, sizeof field, "maneuvers[%lu]", (unsigned long)idx);
    memset(m, 0, sizeof *m);
    m->line = node_line(node);
    if (node->type != YAML_MAPPING_NODE) {
        return fail(p, node_line(node), field, "expected a mapping with a 'type'");
    }
    /* Read the type first, then check the keys against it. */
    TRY(map_open(p, node, field, NULL, &mv));
    tn = map_find(&mv, "type");
    join(f, sizeof f, field, "type");
    if (tn == NULL) {
        return fail(p, node_line(node), f, "required field missing");
    }
    TRY(node_word(p, tn, f, kinds, sizeof kinds / sizeof kinds[0], &kind));
    m->kind = (sim_maneuver_kind)kind;
    TRY(map_open(p, node, field, allowed[kind], &mv));

    TRY(get_range(p, &mv, "duration_s", 0, 0.0, 1, 86400.0, 0, &m->duration_s, &hd));
    TRY(get_range(p, &mv, "until_t_s", 0, 0.0, 1, 86400.0, 0, &m->until_t_s, &hu));
    if (hd && hu) {
        join(f, sizeof f, field, "until_t_s");
        return fail(p, map_value_line(&mv, "until_t_s"), f,
                    "give duration_s or until_t_s, not both");
    }
    TRY(get_num(p, &mv, "altitude_ft", 0, &v, &m->has_alt));
    if (m->has_alt) {
        join(f, sizeof f, field, "altitude_ft");
        if (v < ALT_MIN_FT) {
            return fail(p, map_value_line(&mv, "altitude_ft"), f,
                        "altitude %g ft is below -1000 ft", v);
        }
        if (v > ALT_MAX_FT) {
            return fail(p, map_value_line(&mv, "altitude_ft"), f, "must be <= %g (got %g)",
                        ALT_MAX_FT, v);
        }
        m->alt_ft = v;
    }
    TRY(get_range(p, &mv, "max_fpa_deg", 0, 0.0, 1, FPA_MAX_DEG, 0, &v, &m->has_max_fpa));
    if (m->has_max_fpa) {
        TRY(convert_key(p, &mv, "max_fpa_deg", v, SIM_DEG, "deg", "rad", &m->max_fpa_rad));
    }
    TRY(get_range(p, &mv, "speed_fps", 0, SPEED_MIN_FPS, 0, SPEED_MAX_FPS, 0, &m->speed_fps,
                  &m->has_speed));
    TRY(get_range(p, &mv, "accel_fps2", 0, 0.0, 1, 200.0, 0, &m->accel_fps2, &m->has_accel));
    {
        int hmin = 0, hmax = 0;
        m->n_min = 0.0;
        m->n_max = 0.0;
        TRY(get_range(p, &mv, "n_min", 0, LOAD_MIN_G, 0, 1.0, 1, &m->n_min, &hmin));
        TRY(get_range(p, &mv, "n_max", 0, 1.0, 1, LOAD_MAX_G, 0, &m->n_max, &hmax));
        m->has_n_limits = (hmin ? 1 : 0) | (hmax ? 2 : 0);
    }

    switch (m->kind) {
    case MAN_STRAIGHT:
        if (!hd && !hu) {
            join(f, sizeof f, field, "duration_s");
            return fail(p, node_line(node), f,
                        "required field missing (a straight leg needs duration_s or until_t_s)");
        }
        break;
    case MAN_SPEED_CHANGE:
        if (!m->has_speed) {
            join(f, sizeof f, field, "speed_fps");
            return fail(p, node_line(node), f, "required field missing");
        }
        break;
    case MAN_TURN:
        TRY(get_range(p, &mv, "heading_change_deg", 0, -3600.0, 0, 3600.0, 0, &v,
                      &m->has_heading_change));
        if (m->has_heading_change) {
            if (v == 0.0) {
                join(f, sizeof f, field, "heading_change_deg");
                return fail(p, map_value_line(&mv, "heading_change_deg"), f, "must not be 0");
            }
            TRY(convert_key(p, &mv, "heading_change_deg", v, SIM_DEG, "deg", "rad",
                            &m->heading_change_rad));
        }
        TRY(get_range(p, &mv, "heading_deg", 0, 0.0, 0, 360.0, 1, &v, &m->has_heading));
        if (m->has_heading) {
            TRY(convert_key(p, &mv, "heading_deg", v, SIM_DEG, "deg", "rad", &m->heading_rad));
        }
        if (m->has_heading && m->has_heading_change) {
            join(f, sizeof f, field, "heading_deg");
            return fail(p, map_value_line(&mv, "heading_deg"), f,
                        "give heading_change_deg or heading_deg, not both");
        }
        if (!m->has_heading && !m->has_heading_change) {
            join(f, sizeof f, field, "heading_change_deg");
            return fail(p, node_line(node), f, "required field missing (or heading_deg)");
        }
        if (map_find(&mv, "direction") != NULL && !m->has_heading) {
            join(f, sizeof f, field, "direction");
            return fail(p, map_value_line(&mv, "direction"), f,
                        "only with heading_deg (heading_change_deg carries its sign)");
        }
        m->direction = 0;
        TRY(get_direction(p, &mv, "direction", 1, &m->direction));
        TRY(get_bank(p, &mv, m));
        break;
    case MAN_PULL:
        TRY(get_range(p, &mv, "load_factor", 1, LOAD_MIN_G, 0, LOAD_MAX_G, 0, &m->load_factor,
                      NULL));
        if (m->load_factor == 1.0) {
            join(f, sizeof f, field, "load_factor");
            return fail(p, map_value_line(&mv, "load_factor"), f,
                        "must differ from 1 g (> 1 pull-up, < 1 push-over)");
        }
        TRY(get_range(p, &mv, "fpa_deg", 1, -FPA_MAX_DEG, 0, FPA_MAX_DEG, 0, &v, NULL));
        TRY(convert_key(p, &mv, "fpa_deg", v, SIM_DEG, "deg", "rad", &m->fpa_rad));
        break;
    case MAN_CLIMB:
    case MAN_DIVE:
        TRY(get_range(p, &mv, "fpa_deg", 1, -FPA_MAX_DEG, 0, FPA_MAX_DEG, 0, &v, NULL));
        join(f, sizeof f, field, "fpa_deg");
        if (m->kind == MAN_CLIMB && !(v > 0.0)) {
            return fail(p, map_value_line(&mv, "fpa_deg"), f, "a climb needs fpa_deg > 0 (got %g)",
                        v);
        }
        if (m->kind == MAN_DIVE && !(v < 0.0)) {
            return fail(p, map_value_line(&mv, "fpa_deg"), f, "a dive needs fpa_deg < 0 (got %g)",
                        v);
        }
        TRY(convert_key(p, &mv, "fpa_deg", v, SIM_DEG, "deg", "rad", &m->fpa_rad));
        if (!m->has_alt) {
            join(f, sizeof f, field, "altitude_ft");
            return fail(p, node_line(node), f, "required field missing");
        }
        if (m->has_max_fpa) {
            join(f, sizeof f, field, "max_fpa_deg");
            return fail(p, map_value_line(&mv, "max_fpa_deg"), f,
                        "not with climb/dive (fpa_deg is the limit)");
        }
        break;
    case MAN_ZIGZAG:
        TRY(get_range(p, &mv, "amplitude_deg", 1, 0.0, 1, 180.0, 1, &v, NULL));
        TRY(convert_key(p, &mv, "amplitude_deg", v, SIM_DEG, "deg", "rad", &m->amplitude_rad));
        TRY(get_int(p, &mv, "swings", 1, 1, 1000, &m->swings));
        m->direction = 1;
        TRY(get_direction(p, &mv, "first", 0, &m->direction));
        TRY(get_bank(p, &mv, m));
        break;
    case MAN_FIGURE_EIGHT:
        m->direction = 1;
        TRY(get_direction(p, &mv, "first", 0, &m->direction));
        TRY(get_bank(p, &mv, m));
        break;
    default:
        break;
    }
    (void)have;
    return SCN_OK;
}

static int parse_maneuvers(pctx *p, const mapview *top, sim_scenario *sc)
{
    yaml_node_t *n;
    yaml_node_item_t *it;
    size_t i = 0;
    TRY(get_sub(p, top, "maneuvers", 1, &n));
    sc->line_maneuvers = node_line(n);
    if (n->type != YAML_SEQUENCE_NODE) {
        return fail(p, node_line(n), "maneuvers", "expected a list of maneuvers");
    }
    for (it = n->data.sequence.items.start; it < n->data.sequence.items.top; ++it, ++i) {
        yaml_node_t *mn = yaml_document_get_node(p->doc, *it);
        if (i >= SIM_MAX_MANEUVERS) {
            return fail(p, node_line(mn), "maneuvers", "more than %d maneuvers",
                        SIM_MAX_MANEUVERS);
        }
        TRY(parse_maneuver(p, mn, i, &sc->maneuvers[i]));
    }
    sc->n_maneuvers = i;
    return SCN_OK;
}

static int parse_jamming(pctx *p, const mapview *top, sim_scenario *sc)
{
    static const char *const keys[] = {"start_s", "end_s", NULL};
    yaml_node_t *n;
    yaml_node_item_t *it;
    size_t i = 0;
    sc->n_jam = 0;
    TRY(get_sub(p, top, "jamming", 0, &n));
    if (n == NULL || (n->type == YAML_SCALAR_NODE && is_null_scalar(n))) {
        return SCN_OK;
    }
    if (n->type != YAML_SEQUENCE_NODE) {
        return fail(p, node_line(n), "jamming", "expected a list of {start_s, end_s} windows");
    }
    for (it = n->data.sequence.items.start; it < n->data.sequence.items.top; ++it, ++i) {
        yaml_node_t *wn = yaml_document_get_node(p->doc, *it);
        char field[FIELD_MAX];
        mapview mv;
        sim_jam_window *w;
        (void)snprintf(field, sizeof field, "jamming[%lu]", (unsigned long)i);
        if (i >= SIM_MAX_JAM) {
            return fail(p, node_line(wn), "jamming", "more than %d windows", SIM_MAX_JAM);
        }
        w = &sc->jam[i];
        TRY(map_open(p, wn, field, keys, &mv));
        TRY(get_num(p, &mv, "start_s", 1, &w->start_s, NULL));
        TRY(get_num(p, &mv, "end_s", 1, &w->end_s, NULL));
        w->line = node_line(wn);
        if (w->start_s < 0.0 || w->start_s >= sc->duration_s) {
            char f[FIELD_MAX];
            join(f, sizeof f, field, "start_s");
            return fail(p, map_value_line(&mv, "start_s"), f,
                        "window [%g, %g] s lies outside the mission [0, %g] s", w->start_s,
                        w->end_s, sc->duration_s);
        }
        if (w->end_s > sc->duration_s) {
            char f[FIELD_MAX];
            join(f, sizeof f, field, "end_s");
            return fail(p, map_value_line(&mv, "end_s"), f,
                        "window [%g, %g] s lies outside the mission [0, %g] s", w->start_s,
                        w->end_s, sc->duration_s);
        }
        if (!(w->end_s > w->start_s)) {
            char f[FIELD_MAX];
            join(f, sizeof f, field, "end_s");
            return fail(p, map_value_line(&mv, "end_s"), f,
                        "must be after start_s (got [%g, %g] s)", w->start_s, w->end_s);
        }
    }
    sc->n_jam = i;
    return SCN_OK;
}

static int parse_vertical(pctx *p, const mapview *top, sim_scenario *sc)
{
    static const char *const keys[] = {"k1_per_s", "k2_per_s2", "k3_per_s3", NULL};
    yaml_node_t *n;
    mapview mv;
    TRY(get_sub(p, top, "vertical_channel", 1, &n));
    TRY(map_open(p, n, "vertical_channel", keys, &mv));
    mv.line = map_key_line(top, "vertical_channel");
    TRY(get_range(p, &mv, "k1_per_s", 1, 0.0, 0, HUGE_VAL, 0, &sc->k1_ps, NULL));
    TRY(get_range(p, &mv, "k2_per_s2", 1, 0.0, 0, HUGE_VAL, 0, &sc->k2_ps2, NULL));
    TRY(get_range(p, &mv, "k3_per_s3", 1, 0.0, 0, HUGE_VAL, 0, &sc->k3_ps3, NULL));
    return SCN_OK;
}

static int parse_gps(pctx *p, const mapview *top, sim_scenario *sc)
{
    static const char *const keys[] = {"sigma_pr_ft", "sigma_prr_fps", "measurement_interval_s",
                                       "reselection_interval_s", "elevation_mask_deg",
                                       "constellation", NULL};
    static const char *const ckeys[] = {"planes", "sats_per_plane", "inclination_deg",
                                        "period_s", "plane_spacing_deg", "phase_step_deg",
                                        "raan0_deg", "u0_deg", NULL};
    yaml_node_t *n, *cn;
    mapview mv, cv;
    double v;
    sim_constellation_cfg *c = &sc->constellation;
    TRY(get_sub(p, top, "gps", 1, &n));
    TRY(map_open(p, n, "gps", keys, &mv));
    mv.line = map_key_line(top, "gps");
    TRY(get_range(p, &mv, "sigma_pr_ft", 1, 0.0, 1, HUGE_VAL, 0, &sc->sigma_pr_ft, NULL));
    TRY(get_range(p, &mv, "sigma_prr_fps", 1, 0.0, 1, HUGE_VAL, 0, &sc->sigma_prr_fps, NULL));
    TRY(get_range(p, &mv, "measurement_interval_s", 1, 0.0, 1, HUGE_VAL, 0,
                  &sc->meas_interval_s, NULL));
    TRY(get_range(p, &mv, "reselection_interval_s", 1, 0.0, 1, HUGE_VAL, 0,
                  &sc->reselect_interval_s, NULL));
    TRY(get_range(p, &mv, "elevation_mask_deg", 1, 0.0, 0, 90.0, 1, &v, NULL));
    TRY(convert_key(p, &mv, "elevation_mask_deg", v, SIM_DEG, "deg", "rad", &sc->elev_mask_rad));
    sc->line_elev_mask = map_value_line(&mv, "elevation_mask_deg");
    TRY(get_sub(p, &mv, "constellation", 1, &cn));
    sc->line_constellation = node_line(cn);
    TRY(map_open(p, cn, "gps.constellation", ckeys, &cv));
    cv.line = map_key_line(&mv, "constellation");
    TRY(get_int(p, &cv, "planes", 1, 1, 64, &c->planes));
    if (c->planes != CONST_NPLANE) {
        /* host_sim/constellation.h builds exactly this shape; accepting
         * another number would fly a constellation the file does not describe */
        return fail(p, map_value_line(&cv, "planes"), "gps.constellation.planes",
                    "the simulator's constellation has %d planes (host_sim/constellation.h), "
                    "got %d",
                    CONST_NPLANE, c->planes);
    }
    TRY(get_int(p, &cv, "sats_per_plane", 1, 1, 64, &c->sats_per_plane));
    if (c->sats_per_plane != CONST_PER_PLANE) {
        return fail(p, map_value_line(&cv, "sats_per_plane"),
                    "gps.constellation.sats_per_plane",
                    "the simulator's constellation has %d satellites per plane "
                    "(host_sim/constellation.h), got %d",
                    CONST_PER_PLANE, c->sats_per_plane);
    }
    TRY(get_range(p, &cv, "inclination_deg", 1, 0.0, 0, 180.0, 0, &v, NULL));
    TRY(convert_key(p, &cv, "inclination_deg", v, SIM_DEG, "deg", "rad", &c->inclination_rad));
    TRY(get_range(p, &cv, "period_s", 1, 0.0, 1, HUGE_VAL, 0, &c->period_s, NULL));
    {
        /* A circular orbit of this period has radius cbrt(GM (T / 2 pi)^2)
         * (Kepler's third law, as constellation_init): it must clear the
         * earth, or no satellite is ever in view. */
        double min_period_s = 2.0 * SIM_PI * sqrt(SIM_WGS84_A_FT * SIM_WGS84_A_FT *
                                                  SIM_WGS84_A_FT / SIM_WGS84_GM_FT3S2);
        if (!(c->period_s > min_period_s)) {
            return fail(p, map_value_line(&cv, "period_s"), "gps.constellation.period_s",
                        "an orbit of period %g s lies inside the earth (circular orbits need "
                        "a period > %.0f s)",
                        c->period_s, min_period_s);
        }
    }
    TRY(get_num(p, &cv, "plane_spacing_deg", 1, &v, NULL));
    TRY(convert_key(p, &cv, "plane_spacing_deg", v, SIM_DEG, "deg", "rad",
                    &c->plane_spacing_rad));
    TRY(get_num(p, &cv, "phase_step_deg", 1, &v, NULL));
    TRY(convert_key(p, &cv, "phase_step_deg", v, SIM_DEG, "deg", "rad", &c->phase_step_rad));
    TRY(get_num(p, &cv, "raan0_deg", 1, &v, NULL));
    TRY(convert_key(p, &cv, "raan0_deg", v, SIM_DEG, "deg", "rad", &c->raan0_rad));
    TRY(get_num(p, &cv, "u0_deg", 1, &v, NULL));
    TRY(convert_key(p, &cv, "u0_deg", v, SIM_DEG, "deg", "rad", &c->u0_rad));
    return SCN_OK;
}

static int parse_filter(pctx *p, const mapview *top, sim_scenario *sc)
{
    static const char *const keys[] = {"innovation_gate", "linearization", NULL};
    static const char *const gkeys[] = {"enabled", "sigma", NULL};
    static const char *const lin[] = {"legacy", "best_estimate"};
    yaml_node_t *n, *g, *l;
    mapview mv, gv;
    int w = 0;
    sc->gate_enabled = 0;
    sc->gate_sigma = 5.0;
    sc->linearization = SIM_LIN_LEGACY;
    TRY(get_sub(p, top, "filter", 0, &n));
    if (n == NULL) {
        return SCN_OK;
    }
    TRY(map_open(p, n, "filter", keys, &mv));
    mv.line = map_key_line(top, "filter");
    TRY(get_sub(p, &mv, "innovation_gate", 0, &g));
    if (g != NULL) {
        yaml_node_t *en;
        TRY(map_open(p, g, "filter.innovation_gate", gkeys, &gv));
        gv.line = map_key_line(&mv, "innovation_gate");
        en = map_find(&gv, "enabled");
        if (en == NULL) {
            return fail(p, gv.line, "filter.innovation_gate.enabled",
                        "required field missing");
        }
        TRY(node_bool(p, en, "filter.innovation_gate.enabled", &sc->gate_enabled));
        TRY(get_range(p, &gv, "sigma", sc->gate_enabled, 0.0, 1, HUGE_VAL, 0, &sc->gate_sigma,
                      NULL));
    }
    l = map_find(&mv, "linearization");
    if (l != NULL) {
        TRY(node_word(p, l, "filter.linearization", lin, 2u, &w));
        sc->linearization = (sim_linearization)w;
    }
    return SCN_OK;
}

static int parse_random(pctx *p, const mapview *top, sim_scenario *sc)
{
    static const char *const keys[] = {"seed", NULL};
    yaml_node_t *n, *s;
    mapview mv;
    TRY(get_sub(p, top, "random", 1, &n));
    TRY(map_open(p, n, "random", keys, &mv));
    mv.line = map_key_line(top, "random");
    s = map_find(&mv, "seed");
    if (s == NULL) {
        return fail(p, mv.line, "random.seed", "required field missing");
    }
    return node_uint64(p, s, "random.seed", &sc->seed);
}

/* ------------------------------------------------------------------------ */
/* Error sources.                                                           */

static const unit_def *find_unit(dim d, const char *suffix)
{
    size_t i;
    for (i = 0; i < N_UNITS; ++i) {
        if (UNITS[i].d == d && strcmp(UNITS[i].suffix, suffix) == 0) {
            return &UNITS[i];
        }
    }
    return NULL;
}

/* The file's spelling of a unit, for messages. */
static const char *unit_name(const unit_def *u)
{
    return u->suffix[0] != '\0' ? u->suffix : "(no unit)";
}

/* "x0_arcsec" with prefix "x0" -> unit of "arcsec"; "x0" -> unit "". */
static int unit_key(const char *key, const char *prefix, dim d, const unit_def **u)
{
    size_t lp = strlen(prefix);
    if (strncmp(key, prefix, lp) != 0) {
        return 0;
    }
    if (key[lp] == '\0') {
        *u = find_unit(d, "");
        return 1;
    }
    if (key[lp] != '_') {
        return 0;
    }
    *u = find_unit(d, key + lp + 1);
    return 1;
}

/* "rw_deg_hr_per_sqrt_hr" -> unit "deg_hr", per hour (per_s = 0). */
static int rw_key(const char *key, dim d, const unit_def **u, int *per_s)
{
    static const char hr[] = "_per_sqrt_hr", sec[] = "_per_sqrt_s";
    char mid[64];
    size_t lk = strlen(key), ls;
    const char *suf;
    if (strncmp(key, "rw", 2) != 0) {
        return 0;
    }
    if (lk >= sizeof hr - 1 && strcmp(key + lk - (sizeof hr - 1), hr) == 0) {
        suf = hr;
        *per_s = 0;
    } else if (lk >= sizeof sec - 1 && strcmp(key + lk - (sizeof sec - 1), sec) == 0) {
        suf = sec;
        *per_s = 1;
    } else {
        return 0;
    }
    ls = strlen(suf);
    if (lk - ls < 2 || lk - ls - 2 >= sizeof mid) {
        return 0;
    }
    memcpy(mid, key + 2, lk - ls - 2);
    mid[lk - ls - 2] = '\0';
    if (mid[0] == '\0') {
        *u = find_unit(d, "");
    } else if (mid[0] == '_') {
        *u = find_unit(d, mid + 1);
    } else {
        return 0;
    }
    return 1;
}

static void unit_list(dim d, const char *prefix, char *buf, size_t n)
{
    size_t i, used = 0;
    buf[0] = '\0';
    for (i = 0; i < N_UNITS; ++i) {
        int w;
        if (UNITS[i].d != d) {
            continue;
        }
        w = snprintf(buf + used, n - used, "%s%s%s%s", used > 0 ? ", " : "", prefix,
                     UNITS[i].suffix[0] != '\0' ? "_" : "", UNITS[i].suffix);
        if (w < 0 || (size_t)w >= n - used) {
            break;
        }
        used += (size_t)w;
    }
}

/* The error for a key prefix_<unit> whose unit does not fit the state. */
static int fail_unit(pctx *p, int key_line, const char *field, const state_meta *sm,
                     const char *prefix)
{
    char units[MSG_MAX];
    unit_list(sm->d, prefix, units, sizeof units);
    return fail(p, key_line, field, "unknown key: %s is %s; use one of: %s", sm->name,
                DIM_NAMES[sm->d], units);
}

/* A prefix_<unit> key that may be given once: its unit must fit, *have is set. */
static int unit_once(pctx *p, int key_line, const char *field, const state_meta *sm,
                     const char *prefix, const unit_def *u, int *have)
{
    if (u == NULL) {
        return fail_unit(p, key_line, field, sm, prefix);
    }
    if (*have) {
        return fail(p, key_line, field, "%s given twice", prefix);
    }
    *have = 1;
    return SCN_OK;
}

static int parse_table(pctx *p, yaml_node_t *n, const char *field, const unit_def *u,
                       double duration_s, sim_source *src)
{
    yaml_node_item_t *it;
    size_t i = 0;
    if (n->type != YAML_SEQUENCE_NODE) {
        return fail(p, node_line(n), field, "expected a list of [t_s, value] pairs");
    }
    for (it = n->data.sequence.items.start; it < n->data.sequence.items.top; ++it, ++i) {
        yaml_node_t *pn = yaml_document_get_node(p->doc, *it);
        char f[FIELD_MAX];
        yaml_node_t *vn;
        double t, v;
        char idx[24];
        (void)snprintf(idx, sizeof idx, "[%lu]", (unsigned long)i);
        f[0] = '\0';
        append(f, sizeof f, field);
        append(f, sizeof f, idx);
        if (i >= SIM_MAX_TABLE) {
            return fail(p, node_line(pn), field, "more than %d points", SIM_MAX_TABLE);
        }
        if (pn->type != YAML_SEQUENCE_NODE ||
            pn->data.sequence.items.top - pn->data.sequence.items.start != 2) {
            return fail(p, node_line(pn), f, "expected a pair [t_s, value]");
        }
        TRY(node_number(p, yaml_document_get_node(p->doc, pn->data.sequence.items.start[0]), f,
                        &t));
        vn = yaml_document_get_node(p->doc, pn->data.sequence.items.start[1]);
        TRY(node_number(p, vn, f, &v));
        if (i == 0 && t != 0.0) {
            return fail(p, node_line(pn), f, "the table must start at t = 0 s (got %g)", t);
        }
        if (i > 0 && !(t > src->table_t_s[i - 1])) {
            return fail(p, node_line(pn), f, "times must increase (%g after %g)", t,
                        src->table_t_s[i - 1]);
        }
        src->table_t_s[i] = t;
        TRY(convert(p, node_line(vn), f, v, u->scale, unit_name(u), STORED_UNITS[u->d],
                    &src->table_val[i]));
        if (i > 0) {
            /* the interpolation (truth_table_value) takes this step */
            double step;
            TRY(derived(p, node_line(vn), f, src->table_val[i] - src->table_val[i - 1], 0, &step,
                        "the step %g - %g from the previous table value", src->table_val[i],
                        src->table_val[i - 1]));
        }
    }
    if (i == 0) {
        return fail(p, node_line(n), field, "empty table");
    }
    if (src->table_t_s[i - 1] < duration_s) {
        return fail(p, node_line(n), field,
                    "the table ends at %g s, before the end of the mission (%g s)",
                    src->table_t_s[i - 1], duration_s);
    }
    src->table_len = i;
    return SCN_OK;
}

static int parse_source(pctx *p, yaml_node_t *node, int key_line, int st, double duration_s,
                        sim_source *src, sim_x0_rule *rule)
{
    const state_meta *sm = &STATES[st];
    char field[FIELD_MAX], f[FIELD_MAX], units[MSG_MAX];
    mapview mv;
    size_t i;
    int model = -1, draw = 0, have_x0 = 0, have_sigma0 = 0, have_sigma = 0;
    int have_table = 0, have_rw = 0, have_corr = 0;
    int line_x0 = 0, line_draw = 0, line_table = 0, line_model = 0;
    double corr_val = 0.0;
    int corr_kind = 0; /* 1 dist nmi, 2 dist ft, 3 time s, 4 beta */
    int line_corr = 0, line_rw = 0, line_sigma = 0;
    /* where sigma0, sigma and the correlation were given: the values derived
     * from them (draw bound, densities, beta, d) are reported there */
    char f_sigma0[FIELD_MAX] = "", f_sigma[FIELD_MAX] = "", f_corr[FIELD_MAX] = "";
    int line_sigma0 = 0, line_corr_val = 0;
    double x;
    (void)snprintf(field, sizeof field, "error_sources.%s", sm->name);
    memset(src, 0, sizeof *src);
    *rule = SIM_X0_GIVEN;
    TRY(map_open(p, node, field, NULL, &mv));
    mv.line = key_line;

    for (i = 0; i < mv.n; ++i) {
        const char *k = mv.key[i];
        yaml_node_t *v = mv.val[i];
        const unit_def *u = NULL;
        int per_s = 0;
        join(f, sizeof f, field, k);
        if (strcmp(k, "model") == 0) {
            TRY(node_word(p, v, f, MODEL_NAMES, 5u, &model));
            line_model = node_line(v);
        } else if (strcmp(k, "draw") == 0) {
            TRY(node_bool(p, v, f, &draw));
            line_draw = node_line(v);
        } else if (unit_key(k, "x0", sm->d, &u)) {
            int is_eq = strcmp(k, "x0") == 0 && v->type == YAML_SCALAR_NODE &&
                        v->data.scalar.style == YAML_PLAIN_SCALAR_STYLE &&
                        strncmp(scalar_text(v), "eq_2_", 5) == 0;
            if (u == NULL && !is_eq) {
                return fail_unit(p, mv.key_line[i], f, sm, "x0");
            }
            if (have_x0) {
                return fail(p, mv.key_line[i], f, "initial value given twice (line %d)",
                            line_x0);
            }
            have_x0 = 1;
            line_x0 = node_line(v);
            p->x0_line[st] = line_x0;
            if (is_eq) {
                static const char *const eqs[] = {"eq_2_15", "eq_2_16", "eq_2_17", "eq_2_18"};
                int e = 0;
                TRY(node_word(p, v, f, eqs, 4u, &e));
                if ((sim_x0_rule)(e + 1) != sm->rule) {
                    return fail(p, node_line(v), f, "%s does not apply to %s", eqs[e],
                                sm->name);
                }
                *rule = sm->rule;
            } else {
                TRY(node_number(p, v, f, &x));
                TRY(convert(p, node_line(v), f, x, u->scale, unit_name(u), STORED_UNITS[sm->d],
                            &src->x0));
            }
        } else if (unit_key(k, "sigma0", sm->d, &u)) {
            TRY(unit_once(p, mv.key_line[i], f, sm, "sigma0", u, &have_sigma0));
            TRY(node_number(p, v, f, &x));
            if (x < 0.0) {
                return fail(p, node_line(v), f, "must be >= 0 (got %g)", x);
            }
            TRY(convert(p, node_line(v), f, x, u->scale, unit_name(u), STORED_UNITS[sm->d],
                        &src->sigma0));
            memcpy(f_sigma0, f, sizeof f_sigma0);
            line_sigma0 = node_line(v);
        } else if (unit_key(k, "sigma", sm->d, &u)) {
            TRY(unit_once(p, mv.key_line[i], f, sm, "sigma", u, &have_sigma));
            line_sigma = node_line(v);
            TRY(node_number(p, v, f, &x));
            if (!(x > 0.0)) {
                return fail(p, node_line(v), f, "must be > 0 (got %g)", x);
            }
            TRY(convert(p, node_line(v), f, x, u->scale, unit_name(u), STORED_UNITS[sm->d],
                        &src->sigma));
            memcpy(f_sigma, f, sizeof f_sigma);
        } else if (unit_key(k, "table", sm->d, &u)) {
            TRY(unit_once(p, mv.key_line[i], f, sm, "table", u, &have_table));
            line_table = mv.key_line[i];
            TRY(parse_table(p, v, f, u, duration_s, src));
        } else if (rw_key(k, sm->d, &u, &per_s)) {
            if (u == NULL) {
                unit_list(sm->d, "rw", units, sizeof units);
                return fail(p, mv.key_line[i], f,
                            "unknown key: %s is %s; use rw_<unit>_per_sqrt_hr or "
                            "rw_<unit>_per_sqrt_s with <unit> from: %s",
                            sm->name, DIM_NAMES[sm->d], units);
            }
            if (have_rw) {
                return fail(p, mv.key_line[i], f, "random-walk density given twice");
            }
            have_rw = 1;
            line_rw = mv.key_line[i];
            TRY(node_number(p, v, f, &x));
            if (x < 0.0) {
                return fail(p, node_line(v), f, "must be >= 0 (got %g)", x);
            }
            TRY(convert(p, node_line(v), f, x, u->scale, unit_name(u), STORED_UNITS[sm->d], &x));
            TRY(derived(p, node_line(v), f, per_s ? x * x : x * x / 3600.0, x != 0.0,
                        &src->q_density, "the random-walk density in (%s)^2/s",
                        STORED_UNITS[sm->d]));
        } else if (strcmp(k, "corr_dist_nmi") == 0 || strcmp(k, "corr_dist_ft") == 0 ||
                   strcmp(k, "corr_time_s") == 0 || strcmp(k, "beta_per_s") == 0) {
            if (have_corr) {
                return fail(p, mv.key_line[i], f, "correlation given twice (line %d)",
                            line_corr);
            }
            have_corr = 1;
            line_corr = mv.key_line[i];
            corr_kind = (k[5] == 'd') ? (strcmp(k, "corr_dist_nmi") == 0 ? 1 : 2)
                                      : (k[0] == 'c' ? 3 : 4);
            TRY(node_number(p, v, f, &corr_val));
            if (!(corr_val > 0.0)) {
                return fail(p, node_line(v), f, "must be > 0 (got %g)", corr_val);
            }
            memcpy(f_corr, f, sizeof f_corr);
            line_corr_val = node_line(v);
        } else {
            unit_list(sm->d, "x0", units, sizeof units);
            return fail(p, mv.key_line[i], f,
                        "unknown key (expected model, %s, draw, sigma0_<unit>, sigma_<unit>, "
                        "corr_dist_nmi|corr_dist_ft|corr_time_s|beta_per_s, "
                        "rw_<unit>_per_sqrt_hr|_s, table_<unit>)",
                        units);
        }
    }

    join(f, sizeof f, field, "model");
    if (model < 0) {
        return fail(p, mv.line, f, "required field missing");
    }
    if (((1u << (unsigned)model) & sm->models) == 0u) {
        char list[MSG_MAX];
        const char *names[5];
        size_t nn = 0;
        int m;
        for (m = 0; m < 5; ++m) {
            if ((1u << (unsigned)m) & sm->models) {
                names[nn++] = MODEL_NAMES[m];
            }
        }
        word_list(list, sizeof list, names, nn);
        return fail(p, line_model, f, "%s cannot be '%s' (allowed: %s)", sm->name,
                    MODEL_NAMES[model], list);
    }
    src->model = (sim_source_model)model;

    /* Parameters that belong to the model, and only those. */
    if (src->model == SRC_MARKOV_TIME || src->model == SRC_MARKOV_DIST) {
        if (!have_sigma) {
            join(f, sizeof f, field, "sigma");
            return fail(p, mv.line, f, "required field missing (a Markov process)");
        }
        if (!have_corr) {
            join(f, sizeof f, field, src->model == SRC_MARKOV_TIME ? "corr_time_s"
                                                                   : "corr_dist_nmi");
            return fail(p, mv.line, f, "required field missing (a Markov process)");
        }
        if (src->model == SRC_MARKOV_TIME && corr_kind <= 2) {
            join(f, sizeof f, field, "corr_dist");
            return fail(p, line_corr, f, "markov_time takes corr_time_s or beta_per_s");
        }
        if (src->model == SRC_MARKOV_DIST && corr_kind >= 3) {
            join(f, sizeof f, field, "corr_time");
            return fail(p, line_corr, f, "markov_dist takes corr_dist_nmi or corr_dist_ft");
        }
        if (src->model == SRC_MARKOV_TIME) {
            TRY(derived(p, line_corr_val, f_corr, (corr_kind == 3) ? 1.0 / corr_val : corr_val, 1,
                        &src->beta_ps, "beta = 1 / corr_time_s"));
            TRY(derived(p, line_sigma, f_sigma, twice_product(src->beta_ps, src->sigma,
                                                              src->sigma, 0),
                        1, &src->q_density, "the Markov density 2 beta sigma^2"));
        } else {
            TRY(convert(p, line_corr_val, f_corr, corr_val,
                        (corr_kind == 1) ? SIM_FT_PER_NMI : 1.0, (corr_kind == 1) ? "nmi" : "ft",
                        "ft", &src->corr_dist_ft));
            /* density per unit speed: N = q_density * v (Table 2-4) */
            TRY(derived(p, line_sigma, f_sigma, twice_product(src->sigma, src->sigma,
                                                              src->corr_dist_ft, 1),
                        1, &src->q_density, "the Markov density 2 sigma^2 / d"));
        }
        if (have_rw) {
            join(f, sizeof f, field, "rw");
            return fail(p, line_rw, f, "a Markov process takes sigma and its correlation, "
                                       "not a random-walk density");
        }
    } else {
        if (have_sigma) {
            join(f, sizeof f, field, "sigma");
            return fail(p, line_sigma, f, "only Markov processes have sigma "
                                          "(use sigma0_<unit> for the spread of a drawn x0)");
        }
        if (have_corr) {
            join(f, sizeof f, field, "corr");
            return fail(p, line_corr, f, "only Markov processes have a correlation");
        }
    }
    if (src->model == SRC_RANDOM_WALK && !have_rw) {
        char list[MSG_MAX];
        unit_list(sm->d, "rw", list, sizeof list);
        join(f, sizeof f, field, "rw");
        return fail(p, mv.line, f,
                    "required field missing (a random walk's density, e.g. %s_per_sqrt_hr)", list);
    }
    if (src->model != SRC_RANDOM_WALK && have_rw) {
        join(f, sizeof f, field, "rw");
        return fail(p, line_rw, f, "only a random walk has a random-walk density");
    }
    if (src->model == SRC_DYNAMIC && have_table) {
        join(f, sizeof f, field, "table");
        return fail(p, line_table, f, "a navigation state cannot be prescribed");
    }

    /* Initial value: exactly one of x0, draw: true, table. */
    {
        int ways = have_x0 + (draw ? 1 : 0) + have_table;
        if (ways == 0) {
            unit_list(sm->d, "x0", units, sizeof units);
            join(f, sizeof f, field, "x0");
            return fail(p, mv.line, f,
                        "required field missing (give %s%s, draw: true, or a table)", units,
                        sm->rule != SIM_X0_GIVEN ? " or the equation" : "");
        }
        if (ways > 1) {
            join(f, sizeof f, field, draw ? "draw" : "table");
            return fail(p, draw ? line_draw : line_table, f,
                        "give only one of x0, draw: true and a table");
        }
    }
    if (draw) {
        if (!have_sigma0) {
            if (have_sigma) {
                src->sigma0 = src->sigma;
            } else {
                join(f, sizeof f, field, "sigma0");
                return fail(p, mv.line, f, "required field missing (draw: true needs "
                                                   "the spread sigma0_<unit>)");
            }
        }
        src->draw_x0 = 1;
        /* the driver draws sigma0 * N(0,1): bounded by SIM_DRAW_Z_MAX sigma0 */
        TRY(derived(p, have_sigma0 ? line_sigma0 : line_sigma, have_sigma0 ? f_sigma0 : f_sigma,
                    SIM_DRAW_Z_MAX * src->sigma0, 0, &x, "a draw (at most %g sigma0)",
                    SIM_DRAW_Z_MAX));
    } else if (have_sigma0) {
        join(f, sizeof f, field, "sigma0");
        return fail(p, mv.line, f, "sigma0 is only used with draw: true");
    }
    if (have_table) {
        src->x0 = src->table_val[0];
    }
    return SCN_OK;
}

/* The start Section 2.5 derives at: the scenario's, in level flight (the
 * trajectory's first sample has v_z = 0). */
static void scenario_start(const sim_scenario *sc, truth_start *st)
{
    st->lat_rad = sc->lat0_rad;
    st->alt_ft = sc->alt0_ft;
    st->speed_fps = sc->speed0_fps;
    st->vz_fps = 0.0;
}

/* The equations the scenario's x0 rules ask for, as truth_section_2_5 bits. */
static unsigned section_2_5_eqs(const sim_scenario *sc)
{
    unsigned eqs = 0u;
    eqs |= sc->x0_rule[TS_DLAT] == SIM_X0_EQ_2_15 ? TRUTH_EQ_2_15 : 0u;
    eqs |= sc->x0_rule[TS_DLON] == SIM_X0_EQ_2_16 ? TRUTH_EQ_2_16 : 0u;
    eqs |= sc->x0_rule[TS_DH] == SIM_X0_EQ_2_17 ? TRUTH_EQ_2_17 : 0u;
    eqs |= sc->x0_rule[TS_DAHAT] == SIM_X0_EQ_2_18 ? TRUTH_EQ_2_18 : 0u;
    return eqs;
}

/* Largest magnitude the initial value of s can take: a drawn one
 * SIM_DRAW_Z_MAX sigma0, a given or prescribed one its value. */
static double x0_bound(const sim_source *s)
{
    return s->draw_x0 ? SIM_DRAW_Z_MAX * s->sigma0 : fabs(s->x0);
}

/* The Section 2.5 derivations scenario_initial_state() makes, at their
 * worst case (truth_section_2_5_bound: each term at its largest magnitude,
 * summed), must stay finite: refused at the line of the derived state's
 * "x0: eq_2_1x".  Eq. 2-15 is a negation and cannot overflow; the start is
 * level (v_z = 0), so Eq. 2-17's tau_b v_z term adds nothing. */
static int check_section_2_5(pctx *p, const sim_scenario *sc)
{
    double b[TS_COUNT], d;
    truth_start st;
    int i;
    for (i = 0; i < (int)TS_COUNT; ++i) {
        b[i] = x0_bound(&sc->sources[i]);
    }
    scenario_start(sc, &st);
    (void)truth_section_2_5_bound(b, &st, SIM_G_FPS2, SIM_R_SPHERE_FT, section_2_5_eqs(sc));
    if (sc->x0_rule[TS_DLON] == SIM_X0_EQ_2_16) {
        TRY(derived(p, p->x0_line[TS_DLON], "error_sources.dlon.x0", b[TS_DLON], 0, &d,
                    "the worst case of Eq. 2-16, eps_n / cos L,"));
    }
    if (sc->x0_rule[TS_DH] == SIM_X0_EQ_2_17) {
        TRY(derived(p, p->x0_line[TS_DH], "error_sources.dh.x0", b[TS_DH], 0, &d,
                    "the worst case of Eq. 2-17, e_po + e_hsf h + c_sp v^2,"));
    }
    if (sc->x0_rule[TS_DAHAT] == SIM_X0_EQ_2_18) {
        TRY(derived(p, p->x0_line[TS_DAHAT], "error_sources.da_hat.x0", b[TS_DAHAT], 0, &d,
                    "the worst case of Eq. 2-18, ABz + ASFz g + dgz + (2g/R) dh,"));
    }
    return SCN_OK;
}

static int parse_sources(pctx *p, const mapview *top, sim_scenario *sc)
{
    yaml_node_t *n;
    mapview mv;
    size_t i;
    int st;
    TRY(get_sub(p, top, "error_sources", 1, &n));
    TRY(map_open(p, n, "error_sources", NULL, &mv));
    /* In the file's order (so the first bad entry is the one reported). */
    for (i = 0; i < mv.n; ++i) {
        for (st = 0; st < (int)TS_COUNT; ++st) {
            if (strcmp(mv.key[i], STATES[st].name) == 0) {
                break;
            }
        }
        if (st == (int)TS_COUNT) {
            char f[FIELD_MAX];
            join(f, sizeof f, "error_sources", mv.key[i]);
            return fail(p, mv.key_line[i], f,
                        "unknown key (not a state of Table 2-1; names as in docs/scenario.md)");
        }
        sc->source_line[st] = node_line(mv.val[i]);
        TRY(parse_source(p, mv.val[i], mv.key_line[i], st, sc->duration_s, &sc->sources[st],
                         &sc->x0_rule[st]));
    }
    for (st = 0; st < (int)TS_COUNT; ++st) {
        if (map_find(&mv, STATES[st].name) == NULL) {
            char f[FIELD_MAX];
            join(f, sizeof f, "error_sources", STATES[st].name);
            return fail(p, map_key_line(top, "error_sources"), f,
                        "required field missing (all 54 states of "
                                            "Table 2-1 are listed)");
        }
    }
    return check_section_2_5(p, sc);
}

/* ------------------------------------------------------------------------ */

static int parse_document(pctx *p, sim_scenario *sc)
{
    static const char *const keys[] = {"name", "start", "duration_s", "trajectory",
                                       "maneuvers", "jamming", "vertical_channel", "gps",
                                       "filter", "random", "error_sources", NULL};
    yaml_node_t *root = yaml_document_get_root_node(p->doc);
    yaml_node_t *nn;
    mapview top;
    if (root == NULL) {
        return fail(p, 1, "(document)", "empty scenario file");
    }
    TRY(map_open(p, root, "", keys, &top));
    nn = map_find(&top, "name");
    if (nn != NULL) {
        if (nn->type != YAML_SCALAR_NODE || is_null_scalar(nn)) {
            return fail(p, node_line(nn), "name", "expected a text");
        }
        (void)snprintf(sc->name, sizeof sc->name, "%s", scalar_text(nn));
    }
    TRY(parse_start(p, root, sc, &top));
    TRY(get_num(p, &top, "duration_s", 1, &sc->duration_s, NULL));
    sc->line_duration = map_value_line(&top, "duration_s");
    if (!(sc->duration_s > 0.0)) {
        return fail(p, map_value_line(&top, "duration_s"), "duration_s",
                    "must be > 0 (got %g)", sc->duration_s);
    }
    if (sc->duration_s > 86400.0) {
        return fail(p, map_value_line(&top, "duration_s"), "duration_s",
                    "must be <= 86400 s (got %g)", sc->duration_s);
    }
    TRY(parse_trajectory(p, &top, sc));
    TRY(parse_maneuvers(p, &top, sc));
    TRY(parse_jamming(p, &top, sc));
    TRY(parse_vertical(p, &top, sc));
    TRY(parse_gps(p, &top, sc));
    TRY(parse_filter(p, &top, sc));
    TRY(parse_random(p, &top, sc));
    TRY(parse_sources(p, &top, sc));
    return SCN_OK;
}

int scenario_load(const char *path, sim_scenario *out, char *err, size_t errlen)
{
    FILE *fp;
    yaml_parser_t parser;
    yaml_document_t doc;
    sim_scenario *tmp;
    pctx p;
    int rc;

    if (err == NULL || errlen == 0) {
        return SCN_ERR_ARG;
    }
    err[0] = '\0';
    if (path == NULL || out == NULL) {
        (void)snprintf(err, errlen, "scenario_load: NULL argument");
        return SCN_ERR_ARG;
    }
    if (strlen(path) >= SIM_PATH_MAX) {
        /* sc->path names the file in every later message and in the outputs:
         * refuse rather than keep a truncated name */
        (void)snprintf(err, errlen,
                       "scenario file path too long (%lu characters, at most %d): %s",
                       (unsigned long)strlen(path), SIM_PATH_MAX - 1, path);
        return SCN_ERR_ARG;
    }
    fp = fopen(path, "rb");
    if (fp == NULL) {
        (void)snprintf(err, errlen, "%s:0: field '(file)': cannot open: %s", path,
                       strerror(errno));
        return SCN_ERR_IO;
    }
    tmp = (sim_scenario *)calloc(1, sizeof *tmp);
    if (tmp == NULL) {
        fclose(fp);
        (void)snprintf(err, errlen, "%s:0: field '(file)': out of memory", path);
        return SCN_ERR_IO;
    }
    if (!yaml_parser_initialize(&parser)) {
        free(tmp);
        fclose(fp);
        (void)snprintf(err, errlen, "%s:0: field '(file)': cannot initialize libyaml", path);
        return SCN_ERR_IO;
    }
    yaml_parser_set_input_file(&parser, fp);
    if (!yaml_parser_load(&parser, &doc)) {
        const char *ctx = parser.context;
        (void)snprintf(err, errlen, "%s:%d: field '(document)': YAML syntax error: %s%s%s%s",
                       path, (int)parser.problem_mark.line + 1,
                       parser.problem != NULL ? parser.problem : "unknown problem",
                       ctx != NULL ? " (" : "", ctx != NULL ? ctx : "", ctx != NULL ? ")" : "");
        rc = SCN_ERR_SYNTAX;   /* an encoding error (reader) is a malformed file too */
        yaml_parser_delete(&parser);
        free(tmp);
        fclose(fp);
        return rc;
    }
    memcpy(tmp->path, path, strlen(path) + 1);   /* fits: checked above */
    memset(&p, 0, sizeof p);
    p.doc = &doc;
    p.path = path;
    p.err = err;
    p.errlen = errlen;
    rc = parse_document(&p, tmp);
    if (rc == SCN_OK) {
        /* A second document in the stream is a mistake, not an extension. */
        yaml_document_t doc2;
        if (!yaml_parser_load(&parser, &doc2)) {
            (void)snprintf(err, errlen, "%s:%d: field '(document)': YAML syntax error: %s",
                           path, (int)parser.problem_mark.line + 1,
                           parser.problem != NULL ? parser.problem : "unknown problem");
            rc = SCN_ERR_SYNTAX;
        } else {
            yaml_node_t *r2 = yaml_document_get_root_node(&doc2);
            if (r2 != NULL) {
                rc = fail(&p, node_line(r2), "(document)",
                          "a second YAML document: one scenario per file");
            }
            yaml_document_delete(&doc2);
        }
    }
    yaml_document_delete(&doc);
    yaml_parser_delete(&parser);
    fclose(fp);
    if (rc == SCN_OK) {
        memcpy(out, tmp, sizeof *out);
    }
    free(tmp);
    return rc;
}

/* ------------------------------------------------------------------------ */

int scenario_initial_state(const sim_scenario *sc, const double *drawn, double x0[TS_COUNT])
{
    int i;
    if (sc == NULL || x0 == NULL) {
        return SCN_ERR_ARG;
    }
    for (i = 0; i < (int)TS_COUNT; ++i) {
        if (sc->sources[i].draw_x0 && drawn == NULL) {
            return SCN_ERR_ARG;
        }
    }
    for (i = 0; i < (int)TS_COUNT; ++i) {
        const sim_source *s = &sc->sources[i];
        if (s->draw_x0) {
            x0[i] = drawn[i];
        } else if (s->table_len > 0) {
            x0[i] = s->table_val[0];
        } else {
            x0[i] = s->x0;
        }
    }
    /* Section 2.5, in dependency order (truth_model.c). */
    {
        truth_start st;
        scenario_start(sc, &st);
        (void)truth_section_2_5(x0, &st, SIM_G_FPS2, SIM_R_SPHERE_FT, section_2_5_eqs(sc));
    }
    return SCN_OK;
}
