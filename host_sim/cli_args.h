/*
 * cli_args.h -- the strict command line shared by igi-campaign-block and
 * igi-covariance (igi-sim keeps its own, older reader with the same rules):
 *   - an option with a value is "--name VALUE" or "--name=VALUE"; a value
 *     that starts with "--" must be joined ("--out=--x"), so a forgotten
 *     value is not silently the next option;
 *   - each option at most once, except --set KEY=VALUE (repeatable, applied
 *     in order, at most SCN_MAX_SETS, KEY not empty);
 *   - --quiet once; --help or -h prints the usage on stdout.
 * Every refusal prints "PROG: what", a blank line and the usage on stderr
 * and gives the exit status CLI_EXIT_USAGE.
 */
#ifndef IGI_SIM_CLI_ARGS_H
#define IGI_SIM_CLI_ARGS_H

#include <stddef.h>
#include <stdio.h>

#include "mission.h"
#include "scenario.h"

#define CLI_EXIT_USAGE 2
#define CLI_MAX_OPTS 16   /* options with a value a tool may have */

/* A tool's command line. */
typedef struct cli_spec {
    const char *prog;                 /* message prefix: "igi-covariance" */
    const char *const *names;         /* options with a value ("--set" among them) */
    int n_names;                      /* <= CLI_MAX_OPTS */
    void (*usage)(FILE *fp);          /* the usage text */
    /* A flag of the tool's own (e.g. --version), or NULL: returns -1 when a
     * is not its flag, else the exit status to end with. */
    int (*own_flag)(const char *a);
} cli_spec;

/* What was read: val[k] the value of names[k] (NULL: not given). */
typedef struct cli_args {
    const char *val[CLI_MAX_OPTS];
    const char *sets[SCN_MAX_SETS];
    size_t n_sets;
    int quiet;
} cli_args;

/* Print "PROG: " fmt (with arg), a blank line, the usage; CLI_EXIT_USAGE. */
int cli_usage_error(const cli_spec *s, const char *fmt, const char *arg);

/* Read argv into *c (zeroed first).  Returns -1 to go on, else the exit
 * status: 0 after --help (or a flag own_flag ended with), CLI_EXIT_USAGE
 * after a refusal. */
int cli_read_args(const cli_spec *s, int argc, char **argv, cli_args *c);

/* --designs LIST: A, B, C, D in that order, each at most once, comma
 * separated, into on[] (entries of the designs named set to 1).  0, or
 * CLI_EXIT_USAGE after the message. */
int cli_parse_designs(const cli_spec *s, const char *list, int on[MIS_N_DESIGNS]);

/* 1 when paths a and b name the same existing file (links too), else 0. */
int cli_same_file(const char *a, const char *b);

#endif /* IGI_SIM_CLI_ARGS_H */
