/*
 * main.c -- igi-sim, the command line of the truth simulator and mission
 * runner (issues 3 and 4; docs/results.md).
 *
 * Exit status: 0 success; 1 the run failed (I/O, a module error);
 * 2 usage error (unknown option, missing or bad value, two outputs at one
 * path) or a scenario that cannot be flown (message "FILE:LINE: field 'x':
 * ...", also for a flight the navigation filter would refuse).  On any failure
 * nothing is written under --out (mission.c writes to temporaries).
 */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mission.h"
#include "scenario.h"

#define EXIT_RUN_FAILED 1
#define EXIT_USAGE 2

static const char usage_text[] =
    "usage: igi-sim --scenario FILE --out DIR [options]\n"
    "\n"
    "Fly the mission of a scenario file through the 54-state truth model of\n"
    "AFAL-TR-77-208 and, optionally, the navigation filter designs A, B, C.\n"
    "\n"
    "required:\n"
    "  --scenario FILE       mission scenario (YAML, docs/scenario.md)\n"
    "  --out DIR             output directory (created if missing); files are\n"
    "                        written only when the whole run succeeds\n"
    "options:\n"
    "  --design D            none | A | B | C | all (default all).  The INS\n"
    "                        alone (nav_none.csv) is always written; A, B, C\n"
    "                        add run_<D>.csv; all runs A, B and C on the same\n"
    "                        truth realization\n"
    "  --seed N              random seed, a decimal unsigned 64-bit integer\n"
    "                        (overrides the file's)\n"
    "  --linearization L     legacy | best_estimate: measurement linearization of\n"
    "                        the filters (default: the file's)\n"
    "  --gate X              innovation gate in sigmas (X > 0), or 0 / off to\n"
    "                        disable it (default: the file's)\n"
    "  --dump-inputs FILE    write the filter input stream as fed to the filters\n"
    "                        (docs/filter_inputs.md)\n"
    "  --dump-truth FILE     write the 54-state truth history (one row per\n"
    "                        trajectory sample)\n"
    "  --quiet               no progress messages on stderr\n"
    "  --help                this text\n"
    "\n"
    "outputs in DIR: nav_none.csv, run_<design>.csv, summary.json\n"
    "(columns and keys: docs/results.md).\n"
    "exit status: 0 ok, 1 run failed, 2 usage or scenario error.\n";

static void usage(FILE *fp)
{
    (void)fputs(usage_text, fp);
}

static int usage_error(const char *fmt, const char *arg)
{
    (void)fputs("igi-sim: ", stderr);
    (void)fprintf(stderr, fmt, arg);
    (void)fputs("\n\n", stderr);
    usage(stderr);
    return EXIT_USAGE;
}

/* Decimal digits only (no sign, no space, no 0x / leading-zero octal: "010"
 * is ten), at most UINT64_MAX. */
static int parse_u64(const char *s, uint64_t *out)
{
    uint64_t v = 0;
    if (s == NULL || *s == '\0') {
        return -1;
    }
    for (; *s != '\0'; ++s) {
        uint64_t digit;
        if (*s < '0' || *s > '9') {
            return -1;
        }
        digit = (uint64_t)(*s - '0');
        if (v > (UINT64_MAX - digit) / 10u) {
            return -1; /* overflow */
        }
        v = v * 10u + digit;
    }
    *out = v;
    return 0;
}

static int parse_double(const char *s, double *out)
{
    char *end = NULL;
    double v;
    if (s == NULL || *s == '\0') {
        return -1;
    }
    errno = 0;
    v = strtod(s, &end);
    if (errno != 0 || end == s || *end != '\0' || !isfinite(v)) {
        return -1;
    }
    *out = v;
    return 0;
}

/* Is argv[*i] the option name (as "--name VALUE" or "--name=VALUE")?  On a
 * match *value gets the value (NULL when missing) and *i advances. */
static int match_opt(int argc, char **argv, int *i, const char *name, const char **value)
{
    const char *a = argv[*i];
    size_t n = strlen(name);
    if (strncmp(a, name, n) != 0) {
        return 0;
    }
    if (a[n] == '=') {
        *value = a + n + 1;
        return 1;
    }
    if (a[n] != '\0') {
        return 0;
    }
    if (*i + 1 < argc) {
        *i += 1;
        *value = argv[*i];
    } else {
        *value = NULL;
    }
    return 1;
}

int main(int argc, char **argv)
{
    static sim_scenario sc; /* ~100 kB: not on the stack */
    mission_opts o;
    const char *scenario_path = NULL;
    const char *design = "all";
    char err[1024];
    int i, rc;

    mission_default_opts(&o);
    for (i = 1; i < argc; ++i) {
        const char *v = NULL;
        const char *a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            return 0;
        } else if (strcmp(a, "--quiet") == 0) {
            o.quiet = 1;
        } else if (match_opt(argc, argv, &i, "--scenario", &v)) {
            if (v == NULL || *v == '\0') {
                return usage_error("option %s needs a FILE", a);
            }
            scenario_path = v;
        } else if (match_opt(argc, argv, &i, "--out", &v)) {
            if (v == NULL || *v == '\0') {
                return usage_error("option %s needs a DIR", a);
            }
            o.out_dir = v;
        } else if (match_opt(argc, argv, &i, "--design", &v)) {
            if (v == NULL) {
                return usage_error("option %s needs none|A|B|C|all", a);
            }
            design = v;
        } else if (match_opt(argc, argv, &i, "--seed", &v)) {
            if (parse_u64(v, &o.seed) != 0) {
                return usage_error("--seed needs a decimal unsigned 64-bit integer, got '%s'",
                                   v != NULL ? v : "");
            }
            o.has_seed = 1;
        } else if (match_opt(argc, argv, &i, "--linearization", &v)) {
            if (v != NULL && strcmp(v, "legacy") == 0) {
                o.linearization = SIM_LIN_LEGACY;
            } else if (v != NULL && strcmp(v, "best_estimate") == 0) {
                o.linearization = SIM_LIN_BEST_ESTIMATE;
            } else {
                return usage_error("--linearization needs legacy|best_estimate, got '%s'",
                                   v != NULL ? v : "");
            }
            o.has_linearization = 1;
        } else if (match_opt(argc, argv, &i, "--gate", &v)) {
            double g = 0.0;
            if (v != NULL && strcmp(v, "off") == 0) {
                g = 0.0;
            } else if (parse_double(v, &g) != 0 || g < 0.0) {
                return usage_error("--gate needs a number >= 0 or 'off', got '%s'",
                                   v != NULL ? v : "");
            }
            o.has_gate = 1;
            o.gate_sigma = g;
        } else if (match_opt(argc, argv, &i, "--dump-inputs", &v)) {
            if (v == NULL || *v == '\0') {
                return usage_error("option %s needs a FILE", a);
            }
            o.dump_inputs_path = v;
        } else if (match_opt(argc, argv, &i, "--dump-truth", &v)) {
            if (v == NULL || *v == '\0') {
                return usage_error("option %s needs a FILE", a);
            }
            o.dump_truth_path = v;
        } else {
            return usage_error("unknown option '%s'", a);
        }
    }
    if (scenario_path == NULL) {
        return usage_error("%s", "--scenario FILE is required");
    }
    if (o.out_dir == NULL) {
        return usage_error("%s", "--out DIR is required");
    }
    if (strcmp(design, "all") == 0) {
        o.run_design[MIS_DESIGN_A] = o.run_design[MIS_DESIGN_B] = o.run_design[MIS_DESIGN_C] = 1;
    } else if (strcmp(design, "A") == 0) {
        o.run_design[MIS_DESIGN_A] = 1;
    } else if (strcmp(design, "B") == 0) {
        o.run_design[MIS_DESIGN_B] = 1;
    } else if (strcmp(design, "C") == 0) {
        o.run_design[MIS_DESIGN_C] = 1;
    } else if (strcmp(design, "none") != 0) {
        return usage_error("--design needs none|A|B|C|all, got '%s'", design);
    }

    rc = scenario_load(scenario_path, &sc, err, sizeof err);
    if (rc != SCN_OK) {
        (void)fprintf(stderr, "igi-sim: %s\n", err);
        return EXIT_USAGE; /* unreadable or malformed scenario: bad input */
    }
    rc = mission_run(&sc, &o, NULL, err, sizeof err);
    if (rc == MIS_ERR_SCENARIO) {
        (void)fprintf(stderr, "igi-sim: %s\n", err);
        return EXIT_USAGE;
    }
    if (rc == MIS_ERR_USAGE) {
        return usage_error("%s", err); /* e.g. two outputs at one path */
    }
    if (rc != MIS_OK) {
        (void)fprintf(stderr, "igi-sim: %s\n", err);
        return EXIT_RUN_FAILED;
    }
    return 0;
}
