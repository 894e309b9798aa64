/*
 * cli_args.c -- the strict command line of igi-campaign-block and
 * igi-covariance (see cli_args.h).
 */
#define _POSIX_C_SOURCE 200809L /* stat */

#include "cli_args.h"

#include <string.h>
#include <sys/stat.h>

int cli_usage_error(const cli_spec *s, const char *fmt, const char *arg)
{
    (void)fprintf(stderr, "%s: ", s->prog);
    (void)fprintf(stderr, fmt, arg);
    (void)fputs("\n\n", stderr);
    s->usage(stderr);
    return CLI_EXIT_USAGE;
}

/* The option of argument a ("--name" or "--name=..."), or -1. */
static int find_opt(const cli_spec *s, const char *a, const char **joined)
{
    int k;
    for (k = 0; k < s->n_names; ++k) {
        size_t n = strlen(s->names[k]);
        if (strncmp(a, s->names[k], n) == 0 && (a[n] == '\0' || a[n] == '=')) {
            *joined = (a[n] == '=') ? a + n + 1 : NULL;
            return k;
        }
    }
    return -1;
}

/* --set's value into c.  -1 to go on, else CLI_EXIT_USAGE. */
static int add_set(const cli_spec *s, const char *v, cli_args *c)
{
    const char *eq = strchr(v, '=');
    if (eq == NULL || eq == v) {
        return cli_usage_error(s, "--set needs KEY=VALUE, got '%s'", v);
    }
    if (c->n_sets >= SCN_MAX_SETS) {
        char what[64];
        (void)snprintf(what, sizeof what, "--set: at most %d sets, got more at '%%s'",
                       (int)SCN_MAX_SETS);
        return cli_usage_error(s, what, v);
    }
    c->sets[c->n_sets++] = v;
    return -1;
}

int cli_read_args(const cli_spec *s, int argc, char **argv, cli_args *c)
{
    int i, seen[CLI_MAX_OPTS] = {0};
    memset(c, 0, sizeof *c);
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i], *v = NULL;
        int k, rc;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            s->usage(stdout);
            return 0;
        }
        if (s->own_flag != NULL && (rc = s->own_flag(a)) >= 0) {
            return rc;
        }
        if (strcmp(a, "--quiet") == 0) {
            if (c->quiet) {
                return cli_usage_error(s, "option %s given twice", a);
            }
            c->quiet = 1;
            continue;
        }
        k = find_opt(s, a, &v);
        if (k < 0) {
            return cli_usage_error(s, "unknown option '%s'", a);
        }
        if (seen[k] && strcmp(s->names[k], "--set") != 0) {
            return cli_usage_error(s, "option %s given twice", s->names[k]);
        }
        seen[k] = 1;
        if (v == NULL && i + 1 < argc && strncmp(argv[i + 1], "--", 2) == 0) {
            (void)fprintf(stderr, "%s: option %s needs a value, and '%s' is an option (a value "
                                  "starting with '--' is given as %s=VALUE)\n\n",
                          s->prog, s->names[k], argv[i + 1], s->names[k]);
            s->usage(stderr);
            return CLI_EXIT_USAGE;
        }
        if (v == NULL && i + 1 < argc) {
            v = argv[++i];
        }
        if (v == NULL || v[0] == '\0') {
            return cli_usage_error(s, "option %s needs a value", s->names[k]);
        }
        if (strcmp(s->names[k], "--set") == 0) {
            if ((rc = add_set(s, v, c)) >= 0) {
                return rc;
            }
        } else {
            c->val[k] = v;
        }
    }
    return -1;
}

int cli_parse_designs(const cli_spec *s, const char *list, int on[MIS_N_DESIGNS])
{
    const char *p = list;
    int last = -1;
    for (;;) {
        int d = (p[0] >= 'A' && p[0] < 'A' + MIS_N_DESIGNS) ? p[0] - 'A' : -1;
        if (d < 0 || d <= last || (p[1] != ',' && p[1] != '\0')) {
            return cli_usage_error(s, "--designs needs A, B, C, D or a comma list of them in "
                                      "that order (A,B,C,D), got '%s'", list);
        }
        on[d] = 1;
        last = d;
        if (p[1] == '\0') {
            return 0;
        }
        p += 2;
    }
}

int cli_same_file(const char *a, const char *b)
{
    struct stat sa, sb;
    return stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev &&
           sa.st_ino == sb.st_ino;
}
