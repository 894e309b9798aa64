/*
 * campaign_main.c -- igi-campaign-block, the worker of Monte Carlo
 * campaigns (docs/campaign.md): seeds FIRST .. FIRST + COUNT - 1 of one
 * scenario (with its --set overrides), one linearization, the designs
 * asked for, flown on one trajectory made once, into one block file
 * (campaign_block.h) of per-cycle sums and per-run figures.
 *
 * Exit status: 0 the block is written (runs that failed, including every
 * run of a scenario that cannot be flown, are recorded in it with their
 * message); 1 an I/O error (the block or a --run-dir output cannot be
 * written; nothing is left at --out FILE); 2 a usage error (unknown,
 * repeated or missing option, a bad value) or a scenario (or set) that
 * cannot be read: message on stderr, nothing written.
 */
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "campaign_block.h"
#include "campaign_run.h"
#include "cli_args.h"
#include "igi_stream/record.h"
#include "mission.h"
#include "scenario.h"

#define EXIT_IO 1
#define EXIT_USAGE 2

#define MAX_SEED_COUNT 100000u
#define MAX_SEED_LAST 9007199254740992ULL /* 2^53: seeds stay exact as doubles */

static const char usage_text[] =
    "usage: igi-campaign-block --scenario FILE [--set KEY=VALUE]...\n"
    "                          --linearization legacy|best_estimate --designs LIST\n"
    "                          --seeds FIRST:COUNT --out FILE|- [--run-dir DIR] [--quiet]\n"
    "\n"
    "Fly seeds FIRST .. FIRST+COUNT-1 of a scenario, each run exactly\n"
    "`igi-sim --scenario FILE [--set ...] --seed k --linearization L --design ...`,\n"
    "and write one campaign block: per-cycle sums of the filters' errors,\n"
    "variances, NEES and NIS, and each run's figures (docs/campaign.md).\n"
    "\n"
    "  --scenario FILE       mission scenario (YAML, docs/scenario.md)\n"
    "  --set KEY=VALUE       scenario override (repeatable, in order; docs/scenario.md)\n"
    "  --linearization L     legacy | best_estimate\n"
    "  --designs LIST        A, B, C, D or a comma list of them in that order\n"
    "                        (A,B,C,D; D is igi's design, not the report's)\n"
    "  --seeds FIRST:COUNT   decimal seeds, COUNT 1..100000, FIRST+COUNT-1 <= 2^53\n"
    "  --out FILE|-          the block file (written to FILE.tmp, then renamed),\n"
    "                        or - for stdout\n"
    "  --run-dir DIR         also igi-sim's outputs of each run in DIR/seed_<k>/\n"
    "  --quiet               no progress on stderr\n"
    "  --version             print \"igi-campaign-block VERSION PRECISION\" (what the\n"
    "                        block headers say: software_version, precision)\n"
    "  --help                this text\n"
    "each option at most once, but --set.\n"
    "exit status: 0 block written, 1 I/O error, 2 usage or scenario error.\n";

static void usage(FILE *fp)
{
    (void)fputs(usage_text, fp);
}

enum { OPT_SCENARIO, OPT_SET, OPT_LIN, OPT_DESIGNS, OPT_SEEDS, OPT_OUT, OPT_RUN_DIR,
       OPT_COUNT };

static const char *const opt_name[OPT_COUNT] = {"--scenario", "--set", "--linearization",
                                                "--designs", "--seeds", "--out", "--run-dir"};

/* --version: what the block headers say (software_version, precision). */
static int version_flag(const char *a)
{
    const char *version, *precision;
    if (strcmp(a, "--version") != 0) {
        return -1;
    }
    camp_block_build(&version, &precision);
    (void)printf("igi-campaign-block %s %s\n", version, precision);
    return 0;
}

/* The options fit cli_args (cli_args.h). */
typedef char opt_count_fits[(OPT_COUNT <= CLI_MAX_OPTS) ? 1 : -1];

static const cli_spec spec = {"igi-campaign-block", opt_name, OPT_COUNT, usage, version_flag};

static int usage_error(const char *fmt, const char *arg)
{
    return cli_usage_error(&spec, fmt, arg);
}

/* Decimal digits only, at most UINT64_MAX.  0 or -1. */
static int parse_u64(const char *s, size_t len, uint64_t *out)
{
    uint64_t v = 0;
    size_t i;
    if (len == 0) {
        return -1;
    }
    for (i = 0; i < len; ++i) {
        uint64_t digit;
        if (s[i] < '0' || s[i] > '9') {
            return -1;
        }
        digit = (uint64_t)(s[i] - '0');
        if (v > (UINT64_MAX - digit) / 10u) {
            return -1;
        }
        v = v * 10u + digit;
    }
    *out = v;
    return 0;
}

/* --seeds FIRST:COUNT.  0 or EXIT_USAGE. */
static int parse_seeds(const char *s, uint64_t *first, size_t *count)
{
    const char *colon = strchr(s, ':');
    uint64_t f = 0, n = 0;
    if (colon == NULL || parse_u64(s, (size_t)(colon - s), &f) != 0 ||
        parse_u64(colon + 1, strlen(colon + 1), &n) != 0) {
        return usage_error("--seeds needs FIRST:COUNT (decimal), got '%s'", s);
    }
    if (n < 1 || n > MAX_SEED_COUNT) {
        return usage_error("--seeds: COUNT must be 1..100000, got '%s'", s);
    }
    if (f > MAX_SEED_LAST - (n - 1u)) {
        return usage_error("--seeds: FIRST + COUNT - 1 must be at most 2^53 "
                           "(9007199254740992), got '%s'", s);
    }
    *first = f;
    *count = (size_t)n;
    return 0;
}

/* Check c's values into cfg.  0 or EXIT_USAGE. */
static int apply_args(const cli_args *c, camp_run_cfg *cfg)
{
    static const char *const required[] = {"--scenario FILE", NULL, "--linearization L",
                                           "--designs LIST", "--seeds FIRST:COUNT",
                                           "--out FILE|-", NULL};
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
    if ((rc = cli_parse_designs(&spec, c->val[OPT_DESIGNS], cfg->design_on)) != 0 ||
        (rc = parse_seeds(c->val[OPT_SEEDS], &cfg->seed_first, &cfg->seed_count)) != 0) {
        return rc;
    }
    {
        const char *out = c->val[OPT_OUT];
        size_t n = strlen(out);
        if (out[n - 1] == '/') {
            return usage_error("--out '%s' ends in '/': a FILE (or -) is needed", out);
        }
        if (strcmp(out, "-") != 0 && cli_same_file(out, c->val[OPT_SCENARIO])) {
            return usage_error("--out '%s' is the scenario file", out);
        }
    }
    cfg->scenario_path = c->val[OPT_SCENARIO];
    cfg->sets = c->sets;
    cfg->n_sets = c->n_sets;
    cfg->run_dir = c->val[OPT_RUN_DIR];
    cfg->quiet = c->quiet;
    return 0;
}

int main(int argc, char **argv)
{
    static sim_scenario sc; /* ~100 kB: not on the stack */
    static cli_args c;
    static camp_block b;
    camp_run_cfg cfg;
    camp_block_meta meta;
    char err[1024];
    int rc;

    memset(&cfg, 0, sizeof cfg);
    if ((rc = cli_read_args(&spec, argc, argv, &c)) >= 0 || (rc = apply_args(&c, &cfg)) != 0) {
        return rc < 0 ? 0 : rc;
    }
    if (!camp_block_host_ok()) {
        (void)fprintf(stderr, "igi-campaign-block: this host's doubles are not little-endian "
                              "IEEE-754 binary64, which the block format stores\n");
        return EXIT_IO;
    }
    rc = scenario_load_with(cfg.scenario_path, c.sets, c.n_sets, &sc, err, sizeof err);
    if (rc != SCN_OK) {
        (void)fprintf(stderr, "igi-campaign-block: %s\n", err);
        return EXIT_USAGE;
    }
    cfg.sc = &sc;
    rc = camp_run_block(&b, &cfg, err, sizeof err);
    if (rc == MIS_OK) {
        camp_run_meta(&cfg, &meta);
        rc = camp_block_write_path(c.val[OPT_OUT], &b, &meta, err, sizeof err);
    }
    camp_block_free(&b);
    if (rc != MIS_OK) {
        (void)fprintf(stderr, "igi-campaign-block: %s\n", err);
        return EXIT_IO;
    }
    return 0;
}
