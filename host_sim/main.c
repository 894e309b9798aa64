/*
 * main.c -- igi-sim, the command line of the truth simulator and mission
 * runner (docs/results.md).
 *
 * Exit status: 0 success; 1 the run failed (I/O, a module error, an
 * interrupted earlier commit that cannot be finished); 2 usage error
 * (unknown or repeated option, missing or bad value, an output path that
 * cannot be written, is an input or another output, an output directory
 * another igi-sim run is writing in) or a scenario that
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

#include "igi/filter.h"
#include "igi_stream/record.h"
#include "mission.h"
#include "output.h"
#include "scenario.h"
#include "scenario_json.h"

#define EXIT_RUN_FAILED 1
#define EXIT_USAGE 2

static const char usage_text[] =
    "usage: igi-sim --scenario FILE --out DIR [options]\n"
    "\n"
    "Fly the mission of a scenario file through the 54-state truth model of\n"
    "AFAL-TR-77-208 and, optionally, the navigation filter designs A, B, C\n"
    "(the report's) and D (igi's, docs/design_d.md).\n"
    "\n"
    "required:\n"
    "  --scenario FILE       mission scenario (YAML, docs/scenario.md)\n"
    "  --out DIR             output directory (created if missing); files are\n"
    "                        written only when the whole run succeeds\n"
    "options:\n"
    "  --design D            none | A | B | C | D | report | all, or a comma\n"
    "                        list of letters in order (A,D); default all.\n"
    "                        report: the report's designs A, B, C; all: A, B,\n"
    "                        C and igi's design D.  The INS alone\n"
    "                        (nav_none.csv) is always written; each design\n"
    "                        adds run_<D>.csv; all designs fly the same truth\n"
    "                        realization\n"
    "  --seed N              random seed, a decimal unsigned 64-bit integer\n"
    "                        (overrides the file's)\n"
    "  --set KEY=VALUE       override one scalar field of the scenario, as if\n"
    "                        the file said so: KEY as docs/scenario.md spells\n"
    "                        it (jamming[0].start_s, error_sources.e_po.sigma_ft),\n"
    "                        VALUE a plain YAML scalar; repeatable (at most 64),\n"
    "                        applied in order, the last wins for the same KEY\n"
    "  --linearization L     legacy | best_estimate: measurement linearization of\n"
    "                        the filters (default: the file's)\n"
    "  --gate X              innovation gate in sigmas: a decimal number from\n"
    "                        FLT_MIN (1.18e-38) to FLT_MAX (3.40e38), or 0 / off\n"
    "                        to disable it (default: the file's)\n"
    "  --feedback G          none | all | a comma list of position, velocity,\n"
    "                        attitude, clock, altimeter: closed loop, each\n"
    "                        design's estimate of those groups taken out of\n"
    "                        its own INS, receiver clock and altimeter after\n"
    "                        every cycle (docs/feedback.md; default none: the\n"
    "                        report's open loop); not with --dump-inputs\n"
    "  --dump-inputs FILE    write the filter input stream as fed to the filters\n"
    "                        (docs/filter_inputs.md)\n"
    "  --dump-truth FILE     write the 54-state truth history (one row per\n"
    "                        trajectory sample)\n"
    "  --dump-scenario-json FILE  instead of flying: write what was read from\n"
    "                        the scenario as JSON to FILE ('-': stdout) and\n"
    "                        exit; only --scenario, --set and --design (checked,\n"
    "                        not used) go with it\n"
    "  --quiet               no progress messages on stderr\n"
    "  --help                this text\n"
    "\n"
    "outputs in DIR: nav_none.csv, run_<design>.csv, summary.json\n"
    "(columns and keys: docs/results.md).\n"
    "each option but --set at most once.\n"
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

/* The options with a value, in a table: each at most once (the later one
 * would silently win), the value as "--name VALUE" or "--name=VALUE". */
enum { OPT_SCENARIO, OPT_OUT, OPT_DESIGN, OPT_SEED, OPT_LIN, OPT_GATE, OPT_INPUTS, OPT_TRUTH,
       OPT_SCN_JSON, OPT_FEEDBACK, OPT_COUNT };

static const char *const opt_name[OPT_COUNT] = {
    "--scenario", "--out", "--design", "--seed", "--linearization", "--gate", "--dump-inputs",
    "--dump-truth", "--dump-scenario-json", "--feedback"};

/* The option of argument a ("--name" or "--name=..."), or -1. */
static int find_opt(const char *a, const char **joined)
{
    int k;
    for (k = 0; k < OPT_COUNT; ++k) {
        size_t n = strlen(opt_name[k]);
        if (strncmp(a, opt_name[k], n) == 0 && (a[n] == '\0' || a[n] == '=')) {
            *joined = (a[n] == '=') ? a + n + 1 : NULL;
            return k;
        }
    }
    return -1;
}

/* The scenario overrides (--set KEY=VALUE, repeatable), in order. */
typedef struct cli_sets {
    const char *set[SCN_MAX_SETS];
    size_t n;
} cli_sets;

/* --set KEY=VALUE or --set=KEY=VALUE at argv[*i] (the value may be the next
 * argument: *i then moves past it).  -1 to go on, else EXIT_USAGE. */
static int read_set(int argc, char **argv, int *i, cli_sets *sets)
{
    const char *a = argv[*i];
    const char *v = (a[5] == '=') ? a + 6 : NULL;
    if (v == NULL) {
        if (*i + 1 >= argc) {
            return usage_error("%s", "option --set needs KEY=VALUE");
        }
        if (strncmp(argv[*i + 1], "--", 2) == 0) {
            (void)fprintf(stderr, "igi-sim: option --set needs KEY=VALUE, and '%s' is an option "
                                  "(a value starting with '--' is given as --set=VALUE)\n\n",
                          argv[*i + 1]);
            usage(stderr);
            return EXIT_USAGE;
        }
        v = argv[++*i];
    }
    if (sets->n >= SCN_MAX_SETS) {
        (void)fprintf(stderr, "igi-sim: option --set given more than %d times\n\n",
                      SCN_MAX_SETS);
        usage(stderr);
        return EXIT_USAGE;
    }
    sets->set[sets->n++] = v;
    return -1;
}

/* Read argv into val[] (NULL: not given), *sets and *quiet.  Returns -1 to
 * go on, else the exit status (0 after --help). */
static int read_args(int argc, char **argv, const char *val[OPT_COUNT], cli_sets *sets,
                     int *quiet)
{
    int i, seen[OPT_COUNT] = {0};
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i], *v = NULL;
        int k;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            return 0;
        }
        if (strcmp(a, "--quiet") == 0) {
            if (*quiet) {
                return usage_error("option %s given twice", a);
            }
            *quiet = 1;
            continue;
        }
        if (strncmp(a, "--set", 5) == 0 && (a[5] == '\0' || a[5] == '=')) {
            int rc = read_set(argc, argv, &i, sets);
            if (rc >= 0) {
                return rc;
            }
            continue;
        }
        k = find_opt(a, &v);
        if (k < 0) {
            return usage_error("unknown option '%s'", a);
        }
        if (seen[k]) {
            return usage_error("option %s given twice", opt_name[k]);
        }
        seen[k] = 1;
        if (v == NULL && i + 1 < argc && strncmp(argv[i + 1], "--", 2) == 0) {
            /* "--out --quiet": the next option, not a value */
            (void)fprintf(stderr, "igi-sim: option %s needs a value, and '%s' is an option (a "
                                  "value starting with '--' is given as %s=VALUE)\n\n",
                          opt_name[k], argv[i + 1], opt_name[k]);
            usage(stderr);
            return EXIT_USAGE;
        }
        if (v == NULL && i + 1 < argc) {
            v = argv[++i];
        }
        val[k] = (v != NULL) ? v : "";
    }
    return -1;
}

/* --design none | A | B | C | D | report (A, B, C) | all (A, B, C, D) | a
 * comma list of letters, each at most once, in order (A,D) into
 * o->run_design.  0 or EXIT_USAGE. */
static int apply_design(const char *design, mission_opts *o)
{
    static const char why[] = "--design needs none, A, B, C, D, report (A,B,C), all (A,B,C,D) "
                              "or a comma list of letters in order (A,D), got '%s'";
    const char *p = design;
    int d, last = -1;
    if (strcmp(design, "all") == 0 || strcmp(design, "report") == 0) {
        const int n = strcmp(design, "all") == 0 ? MIS_N_DESIGNS : MIS_DESIGN_D;
        for (d = 0; d < n; ++d) {
            o->run_design[d] = 1;
        }
        return 0;
    }
    if (strcmp(design, "none") == 0) {
        return 0;
    }
    for (;;) {
        d = (p[0] >= 'A' && p[0] < 'A' + MIS_N_DESIGNS) ? p[0] - 'A' : -1;
        if (d <= last || (p[1] != ',' && p[1] != '\0')) {
            for (d = 0; d < MIS_N_DESIGNS; ++d) {
                o->run_design[d] = 0;
            }
            return usage_error(why, design);
        }
        o->run_design[d] = 1;
        last = d;
        if (p[1] == '\0') {
            return 0;
        }
        p += 2;
    }
}

/* --feedback none|all|GROUP[,GROUP...] into o->feedback_groups.  0 or
 * EXIT_USAGE. */
static int apply_feedback(const char *arg, mission_opts *o)
{
    static const char *const name[] = {"position", "velocity", "attitude", "clock",
                                       "altimeter"};
    static const uint32_t bit[] = {IGI_FB_POSITION, IGI_FB_VELOCITY, IGI_FB_ATTITUDE,
                                   IGI_FB_CLOCK, IGI_FB_ALTIMETER};
    const char *p = arg;
    uint32_t groups = 0u;
    if (strcmp(arg, "none") == 0 || strcmp(arg, "all") == 0) {
        o->feedback_groups = arg[0] == 'a' ? IGI_FB_ALL : 0u;
        return 0;
    }
    for (;;) {
        size_t n = strcspn(p, ","), k, hit = sizeof name / sizeof name[0];
        for (k = 0; k < sizeof name / sizeof name[0]; ++k) {
            if (strlen(name[k]) == n && strncmp(p, name[k], n) == 0) {
                hit = k;
            }
        }
        if (hit == sizeof name / sizeof name[0] || (groups & bit[hit]) != 0u) {
            return usage_error("--feedback needs none, all or a comma list of distinct "
                               "position, velocity, attitude, clock, altimeter; got '%s'",
                               arg);
        }
        groups |= bit[hit];
        if (p[n] == '\0') {
            break;
        }
        p += n + 1;
    }
    o->feedback_groups = groups;
    return 0;
}

/* Check the values and fill o (design flags, seed, ...).  0 or EXIT_USAGE. */
static int apply_args(const char *val[OPT_COUNT], mission_opts *o)
{
    static const char *const needs_path[OPT_COUNT] = {"a FILE", "a DIR", NULL, NULL, NULL, NULL,
                                                      "a FILE", "a FILE", "a FILE", NULL};
    const char *design = val[OPT_DESIGN] != NULL ? val[OPT_DESIGN] : "all";
    int k, rc;
    double g = 0.0;
    for (k = 0; k < OPT_COUNT; ++k) {
        if (needs_path[k] != NULL && val[k] != NULL && val[k][0] == '\0') {
            char what[64];
            (void)snprintf(what, sizeof what, "option %%s needs %s", needs_path[k]);
            return usage_error(what, opt_name[k]);
        }
    }
    if (val[OPT_SCENARIO] == NULL) {
        return usage_error("%s", "--scenario FILE is required");
    }
    if (val[OPT_OUT] == NULL) {
        return usage_error("%s", "--out DIR is required");
    }
    o->out_dir = val[OPT_OUT];
    rc = apply_design(design, o);
    if (rc != 0) {
        return rc;
    }
    if (val[OPT_SEED] != NULL) {
        if (parse_u64(val[OPT_SEED], &o->seed) != 0) {
            return usage_error("--seed needs a decimal unsigned 64-bit integer, got '%s'",
                               val[OPT_SEED]);
        }
        o->has_seed = 1;
    }
    if (val[OPT_LIN] != NULL) {
        if (stream_linearization_parse(val[OPT_LIN], &o->linearization) != 0) {
            return usage_error("--linearization needs legacy|best_estimate, got '%s'",
                               val[OPT_LIN]);
        }
        o->has_linearization = 1;
    }
    if (val[OPT_GATE] != NULL) {
        if (parse_gate(val[OPT_GATE], &g) != 0) {
            return usage_error("--gate needs 0, 'off' or a decimal number from FLT_MIN "
                               "(1.18e-38) to FLT_MAX (3.40e38), got '%s'",
                               val[OPT_GATE]);
        }
        o->has_gate = 1;
        o->gate_sigma = g;
    }
    if ((val[OPT_INPUTS] != NULL && (rc = check_file_arg("--dump-inputs", val[OPT_INPUTS])) != 0) ||
        (val[OPT_TRUTH] != NULL && (rc = check_file_arg("--dump-truth", val[OPT_TRUTH])) != 0)) {
        return rc;
    }
    o->dump_inputs_path = val[OPT_INPUTS];
    o->dump_truth_path = val[OPT_TRUTH];
    if (val[OPT_FEEDBACK] != NULL && (rc = apply_feedback(val[OPT_FEEDBACK], o)) != 0) {
        return rc;
    }
    if (o->feedback_groups != 0u && o->dump_inputs_path != NULL) {
        return usage_error("%s", "--dump-inputs does not go with --feedback (each closed-loop "
                                 "design has its own filter inputs)");
    }
    return 0;
}

/* --dump-scenario-json FILE|-: what scenario_load read, as JSON
 * (scenario_json.h), instead of a flight; FILE is written all-or-nothing
 * (output.h).  Exit status as for a flight. */
static int dump_scenario_json(const char *val[OPT_COUNT], const cli_sets *sets,
                              sim_scenario *sc)
{
    const char *path = val[OPT_SCN_JSON];
    char err[1024];
    out_set set;
    FILE *fp = NULL;
    int k, rc;
    for (k = 0; k < OPT_COUNT; ++k) {
        if (val[k] != NULL && k != OPT_SCENARIO && k != OPT_SCN_JSON && k != OPT_DESIGN) {
            return usage_error("option %s does not go with --dump-scenario-json", opt_name[k]);
        }
    }
    if (val[OPT_DESIGN] != NULL) {
        /* checked, so that a caller can ask whether a design list is known;
         * the scenario's JSON does not depend on it */
        mission_opts o;
        mission_default_opts(&o);
        if ((rc = apply_design(val[OPT_DESIGN], &o)) != 0) {
            return rc;
        }
    }
    if (val[OPT_SCENARIO] == NULL || val[OPT_SCENARIO][0] == '\0') {
        return usage_error("%s", "--scenario FILE is required");
    }
    if (path[0] == '\0') {
        return usage_error("option %s needs a FILE or -", opt_name[OPT_SCN_JSON]);
    }
    if (strcmp(path, "-") != 0 &&
        ((rc = check_file_arg(opt_name[OPT_SCN_JSON], path)) != 0 || (rc = recover(path, 0)) != 0)) {
        return rc;
    }
    if (scenario_load_with(val[OPT_SCENARIO], sets->set, sets->n, sc, err, sizeof err) !=
        SCN_OK) {
        (void)fprintf(stderr, "igi-sim: %s\n", err);
        return EXIT_USAGE;
    }
    if (strcmp(path, "-") == 0) {
        rc = scenario_json_write(sc, stdout);
        if (rc != SCN_OK || fflush(stdout) != 0) {
            (void)fprintf(stderr, "igi-sim: %s: writing to stdout failed\n", opt_name[OPT_SCN_JSON]);
            return EXIT_RUN_FAILED;
        }
        return 0;
    }
    out_set_init(&set);
    if ((rc = out_set_add_input(&set, val[OPT_SCENARIO])) != OUT_OK ||
        (rc = out_set_open(&set, path, &fp)) != OUT_OK) {
        (void)fprintf(stderr, "igi-sim: %s: %s\n", opt_name[OPT_SCN_JSON],
                      set.msg[0] != '\0' ? set.msg : "output path refused");
        out_set_abort(&set);
        return rc == OUT_ERR_IO ? EXIT_RUN_FAILED : EXIT_USAGE;
    }
    if (scenario_json_write(sc, fp) != SCN_OK) {
        out_set_fail(&set, path);
    }
    if (out_set_commit(&set) != OUT_OK) {
        (void)fprintf(stderr, "igi-sim: %s\n", set.msg);
        return EXIT_RUN_FAILED;
    }
    return 0;
}

int main(int argc, char **argv)
{
    static sim_scenario sc; /* ~100 kB: not on the stack */
    static cli_sets sets;
    mission_opts o;
    const char *val[OPT_COUNT] = {NULL};
    char err[1024];
    int rc;

    mission_default_opts(&o);
    if ((rc = read_args(argc, argv, val, &sets, &o.quiet)) >= 0) {
        return rc;
    }
    if (val[OPT_SCN_JSON] != NULL) {
        return dump_scenario_json(val, &sets, &sc);
    }
    if ((rc = apply_args(val, &o)) != 0) {
        return rc;
    }
    /* Before anything else: an earlier run's interrupted commit, its debris;
     * a directory another run is writing in is refused here. */
    if ((rc = recover(o.out_dir, 1)) != 0 ||
        (o.dump_inputs_path != NULL && (rc = recover(o.dump_inputs_path, 0)) != 0) ||
        (o.dump_truth_path != NULL && (rc = recover(o.dump_truth_path, 0)) != 0)) {
        return rc;
    }
    rc = scenario_load_with(val[OPT_SCENARIO], sets.set, sets.n, &sc, err, sizeof err);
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
