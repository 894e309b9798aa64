/*
 * cov_main.c -- igi-covariance, the covariance analysis and error budget
 * of a scenario (docs/covariance.md): designs A, B, C, D of one scenario (with
 * its --set overrides) and one linearization, flown once by the engine
 * (cov_engine.h), into one file of the campaign block's framing:
 *     line 1 "IGICOV 1\n";
 *     line 2 one JSON object, the header (version 2: the groups per design,
 *     as the campaign block's), on one line, then "\n";
 *     then the arrays, little-endian IEEE-754 binary64, concatenated in the
 *     header's "arrays" order, each row-major; an array's "offset" is in
 *     bytes from the first byte after line 2.
 *
 * Exit status: 0 the file is written; 1 a run or I/O error (nothing left
 * at --out FILE); 2 a usage error (unknown, repeated or missing option, a
 * bad value) or a scenario (or set) that cannot be read or flown
 * ("FILE:LINE: ..."): message on stderr, nothing written.
 */
#define _POSIX_C_SOURCE 200809L /* stat, unlink */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "campaign_block.h"
#include "cli_args.h"
#include "cov_engine.h"
#include "igi_stream/record.h"
#include "mission.h"
#include "mission_record.h"
#include "scenario.h"

#define EXIT_RUN 1
#define EXIT_USAGE 2

#define COV_FILE_MAGIC "IGICOV 1\n"
#define TMP_SUFFIX ".tmp"

static const char usage_text[] =
    "usage: igi-covariance --scenario FILE [--set KEY=VALUE]...\n"
    "                      --linearization legacy|best_estimate --designs LIST\n"
    "                      --out FILE|- [--quiet]\n"
    "\n"
    "Covariance analysis of a scenario: the truth model's 54 states and each\n"
    "design's filter propagated together as one linear system, the mean and\n"
    "variance of every filter state's true estimation error per 5-s cycle,\n"
    "split by error source (the error budget), beside the filter's own\n"
    "variance (docs/covariance.md).\n"
    "\n"
    "  --scenario FILE       mission scenario (YAML, docs/scenario.md)\n"
    "  --set KEY=VALUE       scenario override (repeatable, in order; docs/scenario.md)\n"
    "  --linearization L     legacy | best_estimate\n"
    "  --designs LIST        A, B, C, D or a comma list of them in that order\n"
    "                        (A,B,C,D; D is igi's design, not the report's)\n"
    "  --out FILE|-          the output file (written to FILE.tmp, then renamed),\n"
    "                        or - for stdout\n"
    "  --quiet               no progress on stderr\n"
    "  --help                this text\n"
    "each option at most once, but --set.\n"
    "exit status: 0 written, 1 run or I/O error, 2 usage or scenario error.\n";

static void usage(FILE *fp)
{
    (void)fputs(usage_text, fp);
}

enum { OPT_SCENARIO, OPT_SET, OPT_LIN, OPT_DESIGNS, OPT_OUT, OPT_COUNT };

static const char *const opt_name[OPT_COUNT] = {"--scenario", "--set", "--linearization",
                                                "--designs", "--out"};

/* The options fit cli_args (cli_args.h). */
typedef char opt_count_fits[(OPT_COUNT <= CLI_MAX_OPTS) ? 1 : -1];

static const cli_spec spec = {"igi-covariance", opt_name, OPT_COUNT, usage, NULL};

static int usage_error(const char *fmt, const char *arg)
{
    return cli_usage_error(&spec, fmt, arg);
}

/* Check c's values into cfg.  0 or EXIT_USAGE. */
static int apply_args(const cli_args *c, cov_run_cfg *cfg)
{
    static const char *const required[] = {"--scenario FILE", NULL, "--linearization L",
                                           "--designs LIST", "--out FILE|-"};
    int k, rc;
    for (k = 0; k < OPT_COUNT; ++k) {
        if (required[k] != NULL && c->val[k] == NULL) {
            return usage_error("%s is required", required[k]);
        }
    }
    if (stream_linearization_parse(c->val[OPT_LIN], &cfg->lin) != 0) {
        return usage_error("--linearization needs legacy|best_estimate, got '%s'",
                           c->val[OPT_LIN]);
    }
    if ((rc = cli_parse_designs(&spec, c->val[OPT_DESIGNS], cfg->design_on)) != 0) {
        return rc;
    }
    {
        const char *out = c->val[OPT_OUT];
        size_t n = strlen(out);
        struct stat st;
        if (out[n - 1] == '/') {
            return usage_error("--out '%s' ends in '/': a FILE (or -) is needed", out);
        }
        if (strcmp(out, "-") != 0 && stat(out, &st) == 0 && S_ISDIR(st.st_mode)) {
            return usage_error("--out '%s' is a directory: a FILE (or -) is needed", out);
        }
        if (strcmp(out, "-") != 0 && cli_same_file(out, c->val[OPT_SCENARIO])) {
            return usage_error("--out '%s' is the scenario file", out);
        }
    }
    cfg->quiet = c->quiet;
    return 0;
}

/* ---- The output ---------------------------------------------------------- */

typedef struct arr_desc {
    char name[40];
    size_t shape[3];
    int dims;
    const double *data;
} arr_desc;

#define MAX_ARRAYS (4 + 9 * MIS_N_DESIGNS + 3)

static void add_arr(arr_desc *a, size_t *n, const char *prefix, const char *name,
                    const double *data, size_t d0, size_t d1, size_t d2)
{
    arr_desc *q = &a[(*n)++];
    (void)snprintf(q->name, sizeof q->name, "%s%s", prefix, name);
    q->data = data;
    q->shape[0] = d0;
    q->shape[1] = d1;
    q->shape[2] = d2;
    q->dims = d2 > 0 ? 3 : (d1 > 0 ? 2 : 1);
}

static size_t arr_count(const arr_desc *a)
{
    size_t n = a->shape[0];
    if (a->dims > 1) {
        n *= a->shape[1];
    }
    if (a->dims > 2) {
        n *= a->shape[2];
    }
    return n;
}

static size_t list_arrays(const cov_result *r, arr_desc *a)
{
    const size_t k = r->k, S = r->n_src;
    size_t n = 0;
    int d;
    add_arr(a, &n, "", "cycle_t_s", r->t_s, k, 0, 0);
    add_arr(a, &n, "", "cycle_jammed", r->jammed, k, 0, 0);
    add_arr(a, &n, "", "cycle_ft_per_rad_e", r->fe, k, 0, 0);
    add_arr(a, &n, "", "cycle_ft_per_rad_n", r->fn, k, 0, 0);
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        const cov_design_out *o = &r->d[d];
        char pre[4];
        if (!o->on) {
            continue;
        }
        (void)snprintf(pre, sizeof pre, "%s.", mis_design_letter(d));
        add_arr(a, &n, pre, "mean_err", o->mean_err, k, o->n, 0);
        add_arr(a, &n, pre, "var_src", o->var_src, k, S, o->n);
        add_arr(a, &n, pre, "var_total", o->var_total, k, o->n, 0);
        add_arr(a, &n, pre, "filter_var", o->filter_var, k, o->n, 0);
        add_arr(a, &n, pre, "nees_pred", o->nees_pred, k, o->n_groups, 0);
        add_arr(a, &n, pre, "mean_err_before", o->mean_err_before, k, o->n, 0);
        add_arr(a, &n, pre, "var_total_before", o->var_total_before, k, o->n, 0);
        add_arr(a, &n, pre, "filter_var_before", o->filter_var_before, k, o->n, 0);
        add_arr(a, &n, pre, "nees_pred_before", o->nees_pred_before, k, o->n_groups, 0);
    }
    add_arr(a, &n, "", "none.mean_err", r->none_mean, k, COV_N_NONE, 0);
    add_arr(a, &n, "", "none.var_src", r->none_var_src, k, S, COV_N_NONE);
    add_arr(a, &n, "", "none.var_total", r->none_var_total, k, COV_N_NONE, 0);
    return n;
}

static const char *kind_name(src_kind k)
{
    return k == SRC_K_INITIAL ? "initial" : (k == SRC_K_NOISE ? "noise" : "measurement");
}

static void write_header(FILE *fp, const cov_result *r, const cli_args *c, const cov_run_cfg *cfg,
                         const arr_desc *a, size_t n_arr)
{
    const sim_scenario *sc = cfg->sc;
    size_t i, offset = 0, n_states[MIS_N_DESIGNS];
    int d, on[MIS_N_DESIGNS];
    for (d = 0; d < MIS_N_DESIGNS; ++d) {
        on[d] = r->d[d].on;
        n_states[d] = r->d[d].n;
    }
    camp_block_json_head(fp, "igi-covariance", c->val[OPT_SCENARIO], c->sets, c->n_sets,
                         cfg->lin, on);
    (void)fprintf(fp, ",\"n_cycles\":%lu,", (unsigned long)r->k);
    camp_block_json_windows(fp, sc->stats.pre_jam_start_s, sc->jam, sc->n_jam);
    (void)fputc(',', fp);
    camp_block_json_states(fp, on, n_states);
    (void)fputs(",\"none_states\":[\"dlon\",\"dlat\",\"dh\",\"dve\",\"dvn\",\"dvz\"],"
                "\"sources\":[", fp);
    for (i = 0; i < r->n_src; ++i) {
        (void)fputs(i ? ",{\"name\":" : "{\"name\":", fp);
        camp_block_json_str(fp, r->src[i].name);
        (void)fputs(",\"group\":", fp);
        camp_block_json_str(fp, r->src[i].group);
        (void)fprintf(fp, ",\"kind\":\"%s\"}", kind_name(r->src[i].kind));
    }
    (void)fputs("],\"arrays\":[", fp);
    for (i = 0; i < n_arr; ++i) {
        (void)fputs(i ? ",{\"name\":" : "{\"name\":", fp);
        camp_block_json_str(fp, a[i].name);
        if (a[i].dims == 3) {
            (void)fprintf(fp, ",\"shape\":[%lu,%lu,%lu]", (unsigned long)a[i].shape[0],
                          (unsigned long)a[i].shape[1], (unsigned long)a[i].shape[2]);
        } else if (a[i].dims == 2) {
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

/* Write the file to fp.  0 or -1 (a write failed). */
static int write_cov(FILE *fp, const cov_result *r, const cli_args *c, const cov_run_cfg *cfg)
{
    arr_desc a[MAX_ARRAYS];
    size_t n_arr = list_arrays(r, a), i;
    (void)fputs(COV_FILE_MAGIC, fp);
    write_header(fp, r, c, cfg, a, n_arr);
    for (i = 0; i < n_arr; ++i) {
        size_t cnt = arr_count(&a[i]);
        if (cnt > 0 && fwrite(a[i].data, sizeof(double), cnt, fp) != cnt) {
            return -1;
        }
    }
    return (ferror(fp) || fflush(fp) != 0) ? -1 : 0;
}

/* "-": stdout; else FILE.tmp, renamed to FILE (removed on failure).
 * 0 or EXIT_RUN (message on stderr). */
static int write_out(const char *path, const cov_result *r, const cli_args *c,
                     const cov_run_cfg *cfg)
{
    char *tmp;
    FILE *fp;
    size_t len;
    int rc;
    if (strcmp(path, "-") == 0) {
        if (write_cov(stdout, r, c, cfg) != 0) {
            (void)fprintf(stderr, "igi-covariance: --out -: writing to stdout failed\n");
            return EXIT_RUN;
        }
        return 0;
    }
    len = strlen(path);
    tmp = malloc(len + sizeof TMP_SUFFIX);
    if (tmp == NULL) {
        (void)fprintf(stderr, "igi-covariance: out of memory\n");
        return EXIT_RUN;
    }
    memcpy(tmp, path, len);
    memcpy(tmp + len, TMP_SUFFIX, sizeof TMP_SUFFIX);
    fp = fopen(tmp, "wb");
    if (fp == NULL) {
        (void)fprintf(stderr, "igi-covariance: --out %s: cannot create %s\n", path, tmp);
        free(tmp);
        return EXIT_RUN;
    }
    rc = write_cov(fp, r, c, cfg);
    if (fclose(fp) != 0) {
        rc = -1;
    }
    if (rc != 0) {
        (void)fprintf(stderr, "igi-covariance: --out %s: writing %s failed\n", path, tmp);
    } else if (rename(tmp, path) != 0) {
        (void)fprintf(stderr, "igi-covariance: --out %s: cannot rename %s to it\n", path, tmp);
        rc = -1;
    }
    if (rc != 0) {
        (void)unlink(tmp);
    }
    free(tmp);
    return rc != 0 ? EXIT_RUN : 0;
}

int main(int argc, char **argv)
{
    static sim_scenario sc; /* ~100 kB: not on the stack */
    static cli_args c;
    static cov_result res;
    cov_run_cfg cfg;
    char err[1024];
    struct timespec t0, t1;
    int rc;

    memset(&cfg, 0, sizeof cfg);
    if ((rc = cli_read_args(&spec, argc, argv, &c)) >= 0 || (rc = apply_args(&c, &cfg)) != 0) {
        return rc < 0 ? 0 : rc;
    }
    if (!camp_block_host_ok()) {
        (void)fprintf(stderr, "igi-covariance: this host's doubles are not little-endian "
                              "IEEE-754 binary64, which the file format stores\n");
        return EXIT_RUN;
    }
    rc = scenario_load_with(c.val[OPT_SCENARIO], c.sets, c.n_sets, &sc, err, sizeof err);
    if (rc != SCN_OK) {
        (void)fprintf(stderr, "igi-covariance: %s\n", err);
        return EXIT_USAGE;
    }
    cfg.sc = &sc;
    (void)clock_gettime(CLOCK_MONOTONIC, &t0);
    rc = cov_run(&cfg, &res, err, sizeof err);
    if (rc != MIS_OK) {
        (void)fprintf(stderr, "igi-covariance: %s\n", err);
        cov_result_free(&res);
        return rc == MIS_ERR_SCENARIO ? EXIT_USAGE : EXIT_RUN;
    }
    (void)clock_gettime(CLOCK_MONOTONIC, &t1);
    rc = write_out(c.val[OPT_OUT], &res, &c, &cfg);
    if (rc == 0 && !c.quiet) {
        (void)fprintf(stderr, "igi-covariance: %lu cycles, %lu sources, analysis %.2f s\n",
                      (unsigned long)res.k, (unsigned long)res.n_src,
                      (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));
    }
    cov_result_free(&res);
    return rc;
}
