/*
 * scn_yaml.c -- typed access to the scenario's libyaml document tree: mapping
 * views, numbers (the file's number rule), integers, booleans, words, and
 * every message worded "FILE:LINE: field 'a.b': what is wrong".
 */
#include "scn_internal.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int scn_node_line(const yaml_node_t *n)
{
    return (int)n->start_mark.line + 1;
}

const char *scn_scalar_text(const yaml_node_t *n)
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

/* The message; a fault at a node an override wrote ends in "(set by --set
 * KEY=VALUE)" (scn_set_of). */
static int failv(pctx *p, int line, const char *field, const char *fmt, va_list ap)
{
    char msg[MSG_MAX];
    const scn_set *s = scn_set_of(p, line, field);
    (void)vsnprintf(msg, sizeof msg, fmt, ap);
    if (s != NULL) {
        (void)snprintf(p->err, p->errlen, "%s:%d: field '%s': %s (set by --set %s)", p->path,
                       line, field, msg, s->text);
    } else {
        (void)snprintf(p->err, p->errlen, "%s:%d: field '%s': %s", p->path, line, field, msg);
    }
    return SCN_ERR_INVALID;
}

int scn_fail(pctx *p, int line, const char *field, const char *fmt, ...)
{
    int rc;
    va_list ap;
    va_start(ap, fmt);
    rc = failv(p, line, field, fmt, ap);
    va_end(ap);
    return rc;
}

/* Append src to dst (capacity n), truncating. */
void scn_append(char *dst, size_t n, const char *src)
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
void scn_join(char *dst, size_t n, const char *prefix, const char *key)
{
    dst[0] = '\0';
    scn_append(dst, n, prefix);
    if (prefix[0] != '\0') {
        scn_append(dst, n, ".");
    }
    scn_append(dst, n, key);
}

/* list = words[0], words[1], ... (the first nwords), truncated to n. */
void scn_word_list(char *list, size_t n, const char *const *words, size_t nwords)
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

int scn_is_null_scalar(const yaml_node_t *n)
{
    const char *s = scn_scalar_text(n);
    return n->data.scalar.style == YAML_PLAIN_SCALAR_STYLE &&
           (s[0] == '\0' || strcmp(s, "~") == 0 || strcmp(s, "null") == 0 ||
            strcmp(s, "Null") == 0 || strcmp(s, "NULL") == 0);
}

/* Open a mapping node.  allowed: NULL-terminated key list, or NULL to accept
 * any key (the caller checks). */
int scn_map_open(pctx *p, yaml_node_t *node, const char *field,
                    const char *const *allowed, mapview *mv)
{
    yaml_node_pair_t *pair;
    const char *shown = field[0] != '\0' ? field : "(document)";
    memset(mv, 0, sizeof *mv);
    (void)snprintf(mv->field, sizeof mv->field, "%s", field);
    mv->node = node;
    mv->line = scn_node_line(node);
    if (node->type != YAML_MAPPING_NODE) {
        return scn_fail(p, scn_node_line(node), shown, "expected a mapping of keys to values");
    }
    for (pair = node->data.mapping.pairs.start; pair < node->data.mapping.pairs.top; ++pair) {
        yaml_node_t *k = yaml_document_get_node(p->doc, pair->key);
        yaml_node_t *v = yaml_document_get_node(p->doc, pair->value);
        const char *ks;
        char kf[FIELD_MAX];
        size_t i;
        if (k == NULL || v == NULL) {
            return scn_fail(p, scn_node_line(node), shown, "malformed mapping");
        }
        if (k->type != YAML_SCALAR_NODE || k->data.scalar.style != YAML_PLAIN_SCALAR_STYLE) {
            return scn_fail(p, scn_node_line(k), shown, "keys must be plain names");
        }
        ks = scn_scalar_text(k);
        scn_join(kf, sizeof kf, field, ks);
        for (i = 0; i < mv->n; ++i) {
            if (strcmp(mv->key[i], ks) == 0) {
                return scn_fail(p, scn_node_line(k), kf, "duplicate key (first given at line %d)",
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
                scn_word_list(list, sizeof list, allowed, a);   /* a: the count, the loop ran out */
                return scn_fail(p, scn_node_line(k), kf, "unknown key (expected one of: %s)", list);
            }
        }
        if (mv->n >= MAP_MAX_KEYS) {
            return scn_fail(p, scn_node_line(k), kf, "too many keys in one mapping (max %d)",
                            MAP_MAX_KEYS);
        }
        mv->key[mv->n] = ks;
        mv->val[mv->n] = v;
        mv->key_line[mv->n] = scn_node_line(k);
        mv->n++;
    }
    return SCN_OK;
}

yaml_node_t *scn_map_find(const mapview *mv, const char *key)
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
int scn_map_key_line(const mapview *mv, const char *key)
{
    size_t i;
    for (i = 0; i < mv->n; ++i) {
        if (strcmp(mv->key[i], key) == 0) {
            return mv->key_line[i];
        }
    }
    return mv->line;
}

int scn_map_value_line(const mapview *mv, const char *key)
{
    yaml_node_t *v = scn_map_find(mv, key);
    return v != NULL ? scn_node_line(v) : scn_node_line(mv->node);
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
        return scn_fail(p, scn_node_line(n), field, "expected %s, got a %s", kind,
                        n->type == YAML_MAPPING_NODE ? "mapping" : "sequence");
    }
    if (scn_is_null_scalar(n)) {
        return scn_fail(p, scn_node_line(n), field, "no value given (expected %s)", kind);
    }
    if (n->data.scalar.style != YAML_PLAIN_SCALAR_STYLE) {
        return scn_fail(p, scn_node_line(n), field, "expected %s, got the quoted string '%s'", kind,
                        scn_scalar_text(n));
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

int scn_node_number(pctx *p, yaml_node_t *n, const char *field, double *out)
{
    char why[MSG_MAX];
    int rc = scalar_check(p, n, field, "a number");
    if (rc != SCN_OK) {
        return rc;
    }
    if (scenario_parse_number(scn_scalar_text(n), out, why, sizeof why) != SCN_OK) {
        return scn_fail(p, scn_node_line(n), field, "%s", why);
    }
    return SCN_OK;
}

/* Every value the reader computes from the file's numbers (unit
 * conversions, densities, correlation parameters, the worst case of the
 * Section 2.5 equations) passes here before it is stored: a result beyond
 * the largest double, or one below the smallest normal double when the
 * exact result is not 0 (nonzero), is refused at the line and field it
 * comes from; fmt names the value ("1e+305 nmi converted to ft"). */
int scn_derived(pctx *p, int line, const char *field, double v, int nonzero, double *out,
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
        return scn_fail(p, line, field, "%s is beyond the largest double (%g)", what, DBL_MAX);
    }
    return scn_fail(p, line, field, "%s is below the smallest normal double (%g)", what, DBL_MIN);
}

/* 2 a b c (div 0) or 2 a b / c (div 1), evaluated in that order on the
 * mantissas (frexp) with the exponents summed apart and applied once
 * (ldexp): no intermediate overflow or underflow refuses a result that is a
 * normal double, and since scaling by 2^k is exact such a result is the
 * plain left-to-right expression's, bit for bit (both readers alike). */
double scn_twice_product(double a, double b, double c, int div)
{
    int ea = 0, eb = 0, ec = 0;
    double ma = frexp(a, &ea), mb = frexp(b, &eb), mc = frexp(c, &ec);
    if (div) {
        return ldexp(2.0 * ma * mb / mc, ea + eb - ec);
    }
    return ldexp(2.0 * ma * mb * mc, ea + eb + ec);
}

/* *out = x * scale (file unit from -> report unit to), checked. */
int scn_convert(pctx *p, int line, const char *field, double x, double scale,
                   const char *from, const char *to, double *out)
{
    return scn_derived(p, line, field, x * scale, x != 0.0, out, "%g %s converted to %s", x, from,
                       to);
}

/* The same for the number under key of mv (its value's line and field). */
int scn_convert_key(pctx *p, const mapview *mv, const char *key, double x, double scale,
                       const char *from, const char *to, double *out)
{
    char f[FIELD_MAX];
    scn_join(f, sizeof f, mv->field, key);
    return scn_convert(p, scn_map_value_line(mv, key), f, x, scale, from, to, out);
}

int scn_node_uint64(pctx *p, yaml_node_t *n, const char *field, uint64_t *out)
{
    int rc = scalar_check(p, n, field, "an integer");
    char shown[LITERAL_BUF];
    const char *s;
    uint64_t v = 0;
    if (rc != SCN_OK) {
        return rc;
    }
    s = scn_scalar_text(n);
    if (!is_integer_text(s)) {
        return scn_fail(p, scn_node_line(n), field, "expected an integer, got '%s'",
                        literal(s, shown));
    }
    if (*s == '-') {
        return scn_fail(p, scn_node_line(n), field, "must not be negative (got %s)",
                        literal(s, shown));
    }
    if (*s == '+') {
        ++s;
    }
    for (; *s != '\0'; ++s) {
        uint64_t d = (uint64_t)(*s - '0');
        if (v > (UINT64_MAX - d) / 10u) {
            return scn_fail(p, scn_node_line(n), field, "integer '%s' is out of range",
                            literal(scn_scalar_text(n), shown));
        }
        v = v * 10u + d;
    }
    *out = v;
    return SCN_OK;
}

int scn_node_int(pctx *p, yaml_node_t *n, const char *field, int lo, int hi, int *out)
{
    int rc = scalar_check(p, n, field, "an integer");
    char shown[LITERAL_BUF];
    long v;
    if (rc != SCN_OK) {
        return rc;
    }
    if (!is_integer_text(scn_scalar_text(n))) {
        return scn_fail(p, scn_node_line(n), field, "expected an integer, got '%s'",
                        literal(scn_scalar_text(n), shown));
    }
    errno = 0;
    v = strtol(scn_scalar_text(n), NULL, 10);
    if (errno == ERANGE || v < (long)lo || v > (long)hi) {
        return scn_fail(p, scn_node_line(n), field, "must be an integer in [%d, %d] (got %s)", lo,
                        hi, literal(scn_scalar_text(n), shown));
    }
    *out = (int)v;
    return SCN_OK;
}

int scn_node_bool(pctx *p, yaml_node_t *n, const char *field, int *out)
{
    int rc = scalar_check(p, n, field, "true or false");
    if (rc != SCN_OK) {
        return rc;
    }
    if (strcmp(scn_scalar_text(n), "true") == 0) {
        *out = 1;
    } else if (strcmp(scn_scalar_text(n), "false") == 0) {
        *out = 0;
    } else {
        return scn_fail(p, scn_node_line(n), field, "expected true or false, got '%s'",
                        scn_scalar_text(n));
    }
    return SCN_OK;
}

/* A word from a fixed list; returns its index in *out. */
int scn_node_word(pctx *p, yaml_node_t *n, const char *field, const char *const *words,
                     size_t nwords, int *out)
{
    int rc = scalar_check(p, n, field, "a name");
    size_t i;
    char list[MSG_MAX];
    if (rc != SCN_OK) {
        return rc;
    }
    for (i = 0; i < nwords; ++i) {
        if (strcmp(scn_scalar_text(n), words[i]) == 0) {
            *out = (int)i;
            return SCN_OK;
        }
    }
    scn_word_list(list, sizeof list, words, nwords);
    return scn_fail(p, scn_node_line(n), field, "'%s' is not one of: %s", scn_scalar_text(n), list);
}

/* Number under key; *present tells whether it was there.  required: error
 * at the mapping's line when missing. */
int scn_get_num(pctx *p, const mapview *mv, const char *key, int required, double *out,
                   int *present)
{
    char f[FIELD_MAX];
    yaml_node_t *v = scn_map_find(mv, key);
    scn_join(f, sizeof f, mv->field, key);
    if (present != NULL) {
        *present = 0;
    }
    if (v == NULL) {
        if (required) {
            return scn_fail(p, mv->line, f, "required field missing");
        }
        return SCN_OK;
    }
    if (present != NULL) {
        *present = 1;
    }
    return scn_node_number(p, v, f, out);
}

/* Required number with an open/closed range check.  lo/hi may be +-HUGE_VAL. */
int scn_get_range(pctx *p, const mapview *mv, const char *key, int required, double lo,
                     int lo_open, double hi, int hi_open, double *out, int *present)
{
    char f[FIELD_MAX];
    double v = 0.0;
    int have = 0;
    int rc = scn_get_num(p, mv, key, required, &v, &have);
    if (present != NULL) {
        *present = have;
    }
    if (rc != SCN_OK || !have) {
        return rc;
    }
    scn_join(f, sizeof f, mv->field, key);
    if ((lo_open ? !(v > lo) : !(v >= lo)) || (hi_open ? !(v < hi) : !(v <= hi))) {
        if (isinf(hi)) {
            return scn_fail(p, scn_map_value_line(mv, key), f, "must be %s %g (got %g)",
                            lo_open ? ">" : ">=", lo, v);
        }
        if (isinf(lo)) {
            return scn_fail(p, scn_map_value_line(mv, key), f, "must be %s %g (got %g)",
                            hi_open ? "<" : "<=", hi, v);
        }
        return scn_fail(p, scn_map_value_line(mv, key), f, "must be in %s%g, %g%s (got %g)",
                        lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]", v);
    }
    *out = v;
    return SCN_OK;
}

/* Integer in [lo, hi] under key; left untouched when absent and not required. */
int scn_get_int(pctx *p, const mapview *mv, const char *key, int required, int lo, int hi,
                   int *out)
{
    char f[FIELD_MAX];
    yaml_node_t *v = scn_map_find(mv, key);
    scn_join(f, sizeof f, mv->field, key);
    if (v == NULL) {
        return required ? scn_fail(p, mv->line, f, "required field missing") : SCN_OK;
    }
    return scn_node_int(p, v, f, lo, hi, out);
}

int scn_get_sub(pctx *p, const mapview *mv, const char *key, int required, yaml_node_t **out)
{
    char f[FIELD_MAX];
    *out = scn_map_find(mv, key);
    if (*out == NULL && required) {
        scn_join(f, sizeof f, mv->field, key);
        return scn_fail(p, mv->line, f, "required field missing");
    }
    return SCN_OK;
}
