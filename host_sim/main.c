/*
 * main.c -- igi-sim, the command line of the truth simulator and mission
 * runner (docs/results.md).
 *
 * Exit status: 0 success; 1 the run failed (I/O, a module error, an
 * interrupted earlier commit that cannot be finished); 2 usage error
 * (unknown or repeated option, missing or bad value, an output path that
 * cannot be written, is an input or another output) or a scenario that
 * cannot be flown (message "FILE:LINE: field 'x': ...", also for a flight
 * the navigation filter would refuse).  Every output path is checked
 * before the mission is flown.  On any failure nothing is written under
 * --out (mission.c writes to temporaries, output.c commits them); before
 * anything else each output directory is recovered (output.h: an
 * interrupted commit of an earlier run finished, igi-sim's own stale
 * temporaries removed), and a directory another igi-sim run is writing in
 * (locked) is refused (exit 2).
 */
#include <float.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mission.h"
#include "output.h"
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
    "  --gate X              innovation gate in sigmas: a decimal number from\n"
    "                        FLT_MIN (1.18e-38) to FLT_MAX (3.40e38), or 0 / off\n"
    "                        to disable it (default: the file's)\n"
    "  --dump-inputs FILE    write the filter input stream as fed to the filters\n"
    "                        (docs/filter_inputs.md)\n"
    "  --dump-truth FILE     write the 54-state truth history (one row per\n"
    "                        trajectory sample)\n"
    "  --quiet               no progress messages on stderr\n"
    "  --help                this text\n"
    "\n"
    "outputs in DIR: nav_none.csv, run_<design>.csv, summary.json\n"
    "(columns and keys: docs/results.md).\n"
    "each option at most once.\n"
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

/* --gate: the scenario file's number syntax (scenario_parse_number), then
 * 0 (off) or a normal float: the filter may be a float build (and the
 * dumped stream is replayed on the float target), where a smaller value
 * would underflow to 0 = off and a larger one overflow. */
static int parse_gate(const char *s, double *out)
{
    char why[160];
    double v = 0.0;
    if (s == NULL) {
        return -1;
    }
    if (strcmp(s, "off") == 0) {
        *out = 0.0;
        return 0;
    }
    if (scenario_parse_number(s, &v, why, sizeof why) != SCN_OK || v < 0.0 ||
        (v != 0.0 && (v < (double)FLT_MIN || v > (double)FLT_MAX))) {
        return -1;
    }
    *out = v;
    return 0;
}

/* A dump FILE naming a directory ("x/") is refused before anything runs. */
static int check_file_arg(const char *opt, const char *v)
{
    size_t n = strlen(v);
    if (n > 0 && v[n - 1] == '/') {
        (void)fprintf(stderr, "igi-sim: %s '%s' ends in '/': a FILE, not a directory, "
                              "is needed\n\n",
                      opt, v);
        usage(stderr);
        return EXIT_USAGE;
    }
    return 0;
}

/* Finish an interrupted commit and remove debris in the directory of an
 * output (--out DIR itself, or the directory part of a dump FILE). */
static int recover(const char *path, int is_dir_path)
{
    char dir[OUT_PATH_MAX];
    char msg[OUT_MSG_MAX];
    const char *slash = strrchr(path, '/');
    size_t len;
    int rc;
    if (is_dir_path) {
        len = strlen(path);
    } else if (slash == NULL) {
        len = 1;
        path = ".";
    } else {
        len = (slash == path) ? 1 : (size_t)(slash - path);
    }
    if (len >= sizeof dir) {
        return 0; /* refused later, with the output's own message */
    }
    memcpy(dir, path, len);
    dir[len] = '\0';
    rc = out_recover(dir, msg, sizeof msg);
    if (rc != OUT_OK) {
        (void)fprintf(stderr, "igi-sim: %s\n", msg);
        return rc == OUT_ERR_BUSY ? EXIT_USAGE : EXIT_RUN_FAILED;
    }
    return 0;
}

/* Each option at most once: the later one would silently win. */
static int once(int *seen, const char *name)
{
    if (*seen) {
        return usage_error("option %s given twice", name);
    }
    *seen = 1;
    return 0;
}

/* Is argv[*i] the option name (as "--name VALUE" or "--name=VALUE")?  On a
 * match *value gets the value (NULL when missing) and *i advances.  A
 * separate VALUE starting with "--" is the next option, not a value (as
 * in "--out --quiet"): refused here, --name=--x takes it. */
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
    if (*i + 1 < argc && strncmp(argv[*i + 1], "--", 2) == 0) {
        (void)fprintf(stderr, "igi-sim: option %s needs a value, and '%s' is an option (a "
                              "value starting with '--' is given as %s=VALUE)\n\n",
                      name, argv[*i + 1], name);
        usage(stderr);
        exit(EXIT_USAGE);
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
    int seen_quiet = 0, seen_scenario = 0, seen_out = 0, seen_design = 0, seen_seed = 0;
    int seen_lin = 0, seen_gate = 0, seen_inputs = 0, seen_truth = 0;
    int i, rc;

    mission_default_opts(&o);
    for (i = 1; i < argc; ++i) {
        const char *v = NULL;
        const char *a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            return 0;
        } else if (strcmp(a, "--quiet") == 0) {
            if ((rc = once(&seen_quiet, "--quiet")) != 0) {
                return rc;
            }
            o.quiet = 1;
        } else if (match_opt(argc, argv, &i, "--scenario", &v)) {
            if ((rc = once(&seen_scenario, "--scenario")) != 0) {
                return rc;
            }
            if (v == NULL || *v == '\0') {
                return usage_error("option %s needs a FILE", a);
            }
            scenario_path = v;
        } else if (match_opt(argc, argv, &i, "--out", &v)) {
            if ((rc = once(&seen_out, "--out")) != 0) {
                return rc;
            }
            if (v == NULL || *v == '\0') {
                return usage_error("option %s needs a DIR", a);
            }
            o.out_dir = v;
        } else if (match_opt(argc, argv, &i, "--design", &v)) {
            if ((rc = once(&seen_design, "--design")) != 0) {
                return rc;
            }
            if (v == NULL) {
                return usage_error("option %s needs none|A|B|C|all", a);
            }
            design = v;
        } else if (match_opt(argc, argv, &i, "--seed", &v)) {
            if ((rc = once(&seen_seed, "--seed")) != 0) {
                return rc;
            }
            if (parse_u64(v, &o.seed) != 0) {
                return usage_error("--seed needs a decimal unsigned 64-bit integer, got '%s'",
                                   v != NULL ? v : "");
            }
            o.has_seed = 1;
        } else if (match_opt(argc, argv, &i, "--linearization", &v)) {
            if ((rc = once(&seen_lin, "--linearization")) != 0) {
                return rc;
            }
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
            if ((rc = once(&seen_gate, "--gate")) != 0) {
                return rc;
            }
            if (parse_gate(v, &g) != 0) {
                return usage_error("--gate needs 0, 'off' or a decimal number from FLT_MIN "
                                   "(1.18e-38) to FLT_MAX (3.40e38), got '%s'",
                                   v != NULL ? v : "");
            }
            o.has_gate = 1;
            o.gate_sigma = g;
        } else if (match_opt(argc, argv, &i, "--dump-inputs", &v)) {
            if ((rc = once(&seen_inputs, "--dump-inputs")) != 0) {
                return rc;
            }
            if (v == NULL || *v == '\0') {
                return usage_error("option %s needs a FILE", a);
            }
            if ((rc = check_file_arg("--dump-inputs", v)) != 0) {
                return rc;
            }
            o.dump_inputs_path = v;
        } else if (match_opt(argc, argv, &i, "--dump-truth", &v)) {
            if ((rc = once(&seen_truth, "--dump-truth")) != 0) {
                return rc;
            }
            if (v == NULL || *v == '\0') {
                return usage_error("option %s needs a FILE", a);
            }
            if ((rc = check_file_arg("--dump-truth", v)) != 0) {
                return rc;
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

    /* Before anything else: an earlier run's interrupted commit, its debris. */
    if ((rc = recover(o.out_dir, 1)) != 0 ||
        (o.dump_inputs_path != NULL && (rc = recover(o.dump_inputs_path, 0)) != 0) ||
        (o.dump_truth_path != NULL && (rc = recover(o.dump_truth_path, 0)) != 0)) {
        return rc;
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
        return usage_error("%s", err); /* an output path refused before flying */
    }
    if (rc != MIS_OK) {
        (void)fprintf(stderr, "igi-sim: %s\n", err);
        return EXIT_RUN_FAILED;
    }
    return 0;
}
