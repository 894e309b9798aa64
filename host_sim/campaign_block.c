/*
 * campaign_block.c -- the block file of igi-campaign-block
 * (campaign_block.h).
 */
#define _POSIX_C_SOURCE 200809L /* unlink */

#include "campaign_block.h"

#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "igi/config.h"
#include "igi/filter.h"
#include "igi/version.h"
#include "igi_stream/record.h"

#if defined(__BYTE_ORDER__) && defined(__ORDER_LITTLE_ENDIAN__)
#if __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "the campaign block format stores little-endian doubles: this host is not little-endian"
#endif
#endif

#define TMP_SUFFIX ".tmp"

int camp_block_host_ok(void)
{
    const double one = 1.0;
    unsigned char bytes[sizeof(double)];
    static const unsigned char le_one[8] = {0, 0, 0, 0, 0, 0, 0xf0, 0x3f};
    if (sizeof(double) != 8) {
        return 0;
    }
    memcpy(bytes, &one, sizeof bytes);
    return memcmp(bytes, le_one, sizeof le_one) == 0;
}

void camp_block_build(const char **version, const char **precision)
{
    igi_version_info vi;
    if (igi_version_get(&vi) != IGI_OK || vi.string == NULL) {
        vi.string = "unknown";
    }
    *version = vi.string;
    *precision = IGI_REAL_IS_FLOAT ? "float" : "double";
}

/* The length of the valid UTF-8 sequence at p (1-4), or 0 when the bytes at
 * p are not one (a stray continuation byte, an overlong form, a surrogate, a
 * code point above U+10FFFF, or a sequence cut short, e.g. by snprintf). */
static size_t utf8_len(const unsigned char *p)
{
    unsigned char c = p[0];
    unsigned char lo = 0x80u, hi = 0xbfu;
    size_t n, i;
    if (c < 0x80u) {
        return 1;
    }
    if (c >= 0xc2u && c <= 0xdfu) {
        n = 2;
    } else if (c >= 0xe0u && c <= 0xefu) {
        n = 3;
        lo = c == 0xe0u ? 0xa0u : 0x80u;   /* no overlong forms */
        hi = c == 0xedu ? 0x9fu : 0xbfu;   /* no surrogates */
    } else if (c >= 0xf0u && c <= 0xf4u) {
        n = 4;
        lo = c == 0xf0u ? 0x90u : 0x80u;
        hi = c == 0xf4u ? 0x8fu : 0xbfu;   /* nothing above U+10FFFF */
    } else {
        return 0;
    }
    if (p[1] < lo || p[1] > hi) {
        return 0;
    }
    for (i = 2; i < n; ++i) {
        if (p[i] < 0x80u || p[i] > 0xbfu) {   /* also stops at the terminating NUL */
            return 0;
        }
    }
    return n;
}

void camp_block_json_str(FILE *fp, const char *s)
{
    const unsigned char *p = (const unsigned char *)(s != NULL ? s : "");
    (void)fputc('"', fp);
    while (*p != '\0') {
        size_t n = utf8_len(p);
        if (n == 0) {
            (void)fputs("\\ufffd", fp);   /* a byte that is not UTF-8 */
            ++p;
        } else if (n > 1u) {
            (void)fwrite(p, 1, n, fp);
            p += n;
        } else {
            if (*p == '"' || *p == '\\') {
                (void)fputc('\\', fp);
                (void)fputc(*p, fp);
            } else if (*p == '\n') {
                (void)fputs("\\n", fp);
            } else if (*p == '\t') {
                (void)fputs("\\t", fp);
            } else if (*p == '\r') {
                (void)fputs("\\r", fp);
            } else if (*p < 0x20u || *p == 0x7fu) {
                (void)fprintf(fp, "\\u%04x", (unsigned)*p);
            } else {
                (void)fputc(*p, fp);
            }
            ++p;
        }
    }
    (void)fputc('"', fp);
}

/* A JSON number: shortest round trip (%.17g), null when not finite. */
static void json_num(FILE *fp, double v)
{
    if (isfinite(v)) {
        (void)fprintf(fp, "%.17g", v);
    } else {
        (void)fputs("null", fp);
    }
}

void camp_block_json_num(FILE *fp, double v)
{
    json_num(fp, v);
}

/* One array of the block: its name, shape, first double in the buffer. */
typedef struct arr_desc {
    char name[32];
    size_t shape[2];
    int dims;
    const double *data;
} arr_desc;

#define MAX_ARRAYS (4 + 11 * MIS_N_DESIGNS + 2 + 1)

static void add_arr(arr_desc *a, size_t *n, const char *prefix, const char *name,
                    const double *data, size_t rows, size_t cols)
{
    arr_desc *q = &a[(*n)++];
    (void)snprintf(q->name, sizeof q->name, "%s%s", prefix, name);
    q->data = data;
    q->shape[0] = rows;
    q->shape[1] = cols;
    q->dims = cols > 0 ? 2 : 1;
}

/* The arrays of b in the format's order. */
static size_t list_arrays(const camp_block *b, arr_desc *a)
{
    const camp_layout *l = &b->lay;
    const double *s = b->sum;
    const size_t k = b->k;
    size_t n = 0;
    int d;
    add_arr(a, &n, "", "cycle_t_s", s + l->t, k, 0);
    add_arr(a, &n, "", "cycle_jammed", s + l->jammed, k, 0);
    add_arr(a, &n, "", "cycle_ft_per_rad_e", s + l->fe, k, 0);
    add_arr(a, &n, "", "cycle_ft_per_rad_n", s + l->fn, k, 0);
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        const camp_design_layout *dl = &l->d[d];
        char pre[4];
        if (!b->design_on[d]) {
            continue;
        }
        (void)snprintf(pre, sizeof pre, "%s.", mis_design_letter(d));
        add_arr(a, &n, pre, "sum_err", s + dl->err, k, dl->n);
        add_arr(a, &n, pre, "sum_err2", s + dl->err2, k, dl->n);
        add_arr(a, &n, pre, "sum_var", s + dl->var, k, dl->n);
        add_arr(a, &n, pre, "sum_nees1", s + dl->nees1, k, dl->n);
        add_arr(a, &n, pre, "sum_nees_group", s + dl->nees_group, k, dl->n_groups);
        add_arr(a, &n, pre, "sum_nis_pr", s + dl->nis_pr, k, 0);
        add_arr(a, &n, pre, "n_pr", s + dl->n_pr, k, 0);
        add_arr(a, &n, pre, "sum_nis_prr", s + dl->nis_prr, k, 0);
        add_arr(a, &n, pre, "n_prr", s + dl->n_prr, k, 0);
        add_arr(a, &n, pre, "sum_nis_baro", s + dl->nis_baro, k, 0);
        add_arr(a, &n, pre, "n_baro", s + dl->n_baro, k, 0);
    }
    add_arr(a, &n, "", "none.sum_err", s + l->none_err, k, CAMP_N_NONE);
    add_arr(a, &n, "", "none.sum_err2", s + l->none_err2, k, CAMP_N_NONE);
    add_arr(a, &n, "", "runs", b->rows, b->n_runs, b->n_fields);
    return n;
}

static size_t arr_count(const arr_desc *a)
{
    return a->dims == 2 ? a->shape[0] * a->shape[1] : a->shape[0];
}

void camp_block_json_head(FILE *fp, const char *format, const char *scenario,
                          const char *const *sets, size_t n_sets, igi_linearization lin,
                          const int design_on[MIS_N_DESIGNS])
{
    const char *lin_name = stream_linearization_name(lin);
    const char *version, *precision;
    size_t i;
    int d, first = 1;
    camp_block_build(&version, &precision);
    (void)fputs("{\"format\":", fp);
    camp_block_json_str(fp, format);
    (void)fprintf(fp, ",\"version\":%d,\"software_version\":", CAMP_BLOCK_VERSION);
    camp_block_json_str(fp, version);
    (void)fprintf(fp, ",\"precision\":\"%s\",\"scenario\":", precision);
    camp_block_json_str(fp, scenario);
    (void)fputs(",\"sets\":[", fp);
    for (i = 0; i < n_sets; ++i) {
        (void)fputs(i > 0 ? "," : "", fp);
        camp_block_json_str(fp, sets[i]);
    }
    (void)fputs("],\"linearization\":", fp);
    camp_block_json_str(fp, lin_name != NULL ? lin_name : "?");
    (void)fputs(",\"designs\":[", fp);
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        if (design_on[d]) {
            (void)fprintf(fp, "%s\"%s\"", first ? "" : ",", mis_design_letter(d));
            first = 0;
        }
    }
    (void)fputc(']', fp);
}

void camp_block_json_windows(FILE *fp, double pre_jam_start_s, const sim_jam_window *jam,
                             size_t n_jam)
{
    size_t i;
    (void)fputs("\"windows\":{\"pre_jam_start_s\":", fp);
    camp_block_json_num(fp, pre_jam_start_s);
    (void)fputs(",\"jam\":[", fp);
    for (i = 0; i < n_jam; ++i) {
        (void)fputs(i ? ",[" : "[", fp);
        camp_block_json_num(fp, jam[i].start_s);
        (void)fputc(',', fp);
        camp_block_json_num(fp, jam[i].end_s);
        (void)fputc(']', fp);
    }
    (void)fputs("]}", fp);
}

void camp_block_json_states(FILE *fp, const int design_on[MIS_N_DESIGNS],
                            const size_t n_states[MIS_N_DESIGNS])
{
    int d, first = 1;
    (void)fputs("\"states\":{", fp);
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        size_t i;
        if (!design_on[d]) {
            continue;
        }
        (void)fprintf(fp, "%s\"%s\":[", first ? "" : ",", mis_design_letter(d));
        first = 0;
        for (i = 0; i < n_states[d]; ++i) {
            const char *name = NULL;
            if (igi_filter_state_name(mis_design_id(d), i, &name) != IGI_OK) {
                name = "?";
            }
            (void)fputs(i > 0 ? "," : "", fp);
            camp_block_json_str(fp, name);
        }
        (void)fputc(']', fp);
    }
    (void)fputs("},\"groups\":{", fp);
    first = 1;
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        const char *name[CAMP_MAX_GROUPS];
        size_t gfirst[CAMP_MAX_GROUPS], dim[CAMP_MAX_GROUPS], ng, g, i;
        if (!design_on[d]) {
            continue;
        }
        ng = camp_groups(mis_design_id(d), name, gfirst, dim);
        (void)fprintf(fp, "%s\"%s\":{", first ? "" : ",", mis_design_letter(d));
        first = 0;
        for (g = 0; g < ng; ++g) {
            (void)fprintf(fp, "%s\"%s\":[", g ? "," : "", name[g]);
            for (i = 0; i < dim[g]; ++i) {
                (void)fprintf(fp, "%s%lu", i ? "," : "", (unsigned long)(gfirst[g] + i));
            }
            (void)fputc(']', fp);
        }
        (void)fputc('}', fp);
    }
    (void)fputs("}", fp);
}

static void write_header(FILE *fp, const camp_block *b, const camp_block_meta *m,
                         const arr_desc *a, size_t n_arr)
{
    size_t i, offset = 0;
    size_t n_states[MIS_N_DESIGNS];
    int d;
    camp_block_json_head(fp, "igi-campaign-block", m->scenario, m->sets, m->n_sets, m->lin,
                         b->design_on);
    (void)fprintf(fp, ",\"seed_first\":%" PRIu64 ",\"seed_count\":%lu,\"n_ok\":%lu,\"runs\":[",
                  m->seed_first, (unsigned long)m->seed_count, (unsigned long)b->n_ok);
    for (i = 0; i < b->n_runs; ++i) {
        const camp_run_status *r = &b->runs[i];
        (void)fprintf(fp, "%s{\"seed\":%" PRIu64 ",\"status\":\"%s\",\"error\":", i ? "," : "",
                      r->seed, r->ok ? "ok" : "failed");
        if (r->ok) {
            (void)fputs("null", fp);
        } else {
            camp_block_json_str(fp, r->error);
        }
        (void)fputc('}', fp);
    }
    (void)fprintf(fp, "],\"n_cycles\":%lu,", (unsigned long)b->k);
    camp_block_json_windows(fp, m->pre_jam_start_s, m->jam, m->n_jam);
    (void)fputc(',', fp);
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        n_states[d] = b->lay.d[d].n;
    }
    camp_block_json_states(fp, b->design_on, n_states);
    (void)fputc(',', fp);
    (void)fputs("\"run_fields\":[", fp);
    for (i = 0; i < b->n_fields; ++i) {
        (void)fputs(i ? "," : "", fp);
        camp_block_json_str(fp, b->field[i]);
    }
    (void)fputs("],\"arrays\":[", fp);
    for (i = 0; i < n_arr; ++i) {
        (void)fputs(i ? ",{\"name\":" : "{\"name\":", fp);
        camp_block_json_str(fp, a[i].name);
        if (a[i].dims == 2) {
            (void)fprintf(fp, ",\"shape\":[%lu,%lu]", (unsigned long)a[i].shape[0],
                          (unsigned long)a[i].shape[1]);
        } else {
            (void)fprintf(fp, ",\"shape\":[%lu]", (unsigned long)a[i].shape[0]);
        }
        (void)fprintf(fp, ",\"offset\":%lu}", (unsigned long)offset);
        offset += arr_count(&a[i]) * sizeof(double);
    }
    (void)fputs("]}\n", fp);
}

int camp_block_write(FILE *fp, const camp_block *b, const camp_block_meta *meta, char *err,
                     size_t errlen)
{
    arr_desc a[MAX_ARRAYS];
    size_t n_arr, i;
    if (fp == NULL || b == NULL || meta == NULL || b->sum == NULL ||
        b->n_runs != meta->seed_count || (meta->n_sets > 0 && meta->sets == NULL)) {
        (void)snprintf(err, errlen, "campaign block: nothing to write (bad arguments)");
        return CAMP_ERR_ARG;
    }
    if (!camp_block_host_ok()) {
        (void)snprintf(err, errlen, "campaign block: this host's doubles are not little-endian "
                       "IEEE-754 binary64, which the block format stores");
        return CAMP_ERR_HOST;
    }
    n_arr = list_arrays(b, a);
    (void)fputs(CAMP_BLOCK_MAGIC, fp);
    write_header(fp, b, meta, a, n_arr);
    for (i = 0; i < n_arr; ++i) {
        size_t cnt = arr_count(&a[i]);
        if (cnt > 0 && fwrite(a[i].data, sizeof(double), cnt, fp) != cnt) {
            break;
        }
    }
    if (i < n_arr || ferror(fp) || fflush(fp) != 0) {
        (void)snprintf(err, errlen, "campaign block: write failed");
        return CAMP_ERR_IO;
    }
    return MIS_OK;
}

int camp_block_write_path(const char *path, const camp_block *b, const camp_block_meta *meta,
                          char *err, size_t errlen)
{
    char *tmp;
    FILE *fp;
    size_t len;
    int rc;
    if (path == NULL || path[0] == '\0') {
        (void)snprintf(err, errlen, "campaign block: no output path");
        return CAMP_ERR_ARG;
    }
    if (strcmp(path, "-") == 0) {
        rc = camp_block_write(stdout, b, meta, err, errlen);
        if (rc == CAMP_ERR_IO) {
            (void)snprintf(err, errlen, "--out -: writing the block to stdout failed");
        }
        return rc;
    }
    len = strlen(path);
    tmp = malloc(len + sizeof TMP_SUFFIX);
    if (tmp == NULL) {
        (void)snprintf(err, errlen, "out of memory");
        return CAMP_ERR_NOMEM;
    }
    memcpy(tmp, path, len);
    memcpy(tmp + len, TMP_SUFFIX, sizeof TMP_SUFFIX);
    fp = fopen(tmp, "wb");
    if (fp == NULL) {
        (void)snprintf(err, errlen, "--out %s: cannot create %s", path, tmp);
        free(tmp);
        return CAMP_ERR_IO;
    }
    rc = camp_block_write(fp, b, meta, err, errlen);
    if (fclose(fp) != 0 && rc == MIS_OK) {
        (void)snprintf(err, errlen, "--out %s: closing %s failed", path, tmp);
        rc = CAMP_ERR_IO;
    }
    if (rc == CAMP_ERR_IO) {
        (void)snprintf(err, errlen, "--out %s: writing %s failed", path, tmp);
    }
    if (rc == MIS_OK && rename(tmp, path) != 0) {
        (void)snprintf(err, errlen, "--out %s: cannot rename %s to it", path, tmp);
        rc = CAMP_ERR_IO;
    }
    if (rc != MIS_OK) {
        (void)unlink(tmp);
    }
    free(tmp);
    return rc;
}
