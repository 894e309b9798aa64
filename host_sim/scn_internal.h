/*
 * scn_internal.h -- what the scenario reader's files share (private to
 * host_sim/scenario.c and host_sim/scn_*.c; not an API).
 *
 *   scn_schema.c   the 54 states of Table 2-1: names, dimensions, units, models
 *   scn_yaml.c     typed access to the libyaml tree, messages "FILE:LINE: field"
 *   scn_maneuvers.c  the maneuver list
 *   scn_sources.c  the error sources and their initial values (Section 2.5)
 *   scn_sets.c     the overrides ("KEY=VALUE", igi-sim --set) applied to the tree
 *   scenario.c     the other sections and loading
 *
 * Every scn_* function that can fail returns SCN_OK or SCN_ERR_INVALID
 * (the message is then in the parse context's err).
 */
#ifndef IGI_SIM_SCN_INTERNAL_H
#define IGI_SIM_SCN_INTERNAL_H

#include <stddef.h>
#include <stdint.h>

#include <yaml.h>

#include "scenario.h"

#define MAP_MAX_KEYS 96
#define FIELD_MAX 160
#define MSG_MAX 400

#define TRY(expr)              \
    do {                       \
        int rc_ = (expr);      \
        if (rc_ != SCN_OK) {   \
            return rc_;        \
        }                      \
    } while (0)

/* Limits of the start and of the maneuvers. */
#define ALT_MIN_FT (-1000.0)
#define ALT_MAX_FT 100000.0   /* choice: well above an F-4's ceiling */
#define SPEED_MIN_FPS 100.0   /* choice: the point-mass model needs v well above 0 */
#define SPEED_MAX_FPS 3000.0
#define FPA_MAX_DEG 60.0      /* choice: keeps cos(gamma) away from 0 */
#define LOAD_MAX_G 9.0        /* choice: structural limit of the airframe */
#define LOAD_MIN_G (-3.0)

/* ---- schema (scn_schema.c) --------------------------------------------- */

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

typedef struct unit_def {
    dim d;
    const char *suffix;      /* "" = no suffix (dimensionless only) */
    double scale;            /* file value * scale = report units */
} unit_def;

#define SCN_N_MODELS 5
#define SCN_N_X0_RULES 5

extern const state_meta scn_states[TS_COUNT];
extern const unit_def scn_units[];
extern const size_t scn_n_units;
extern const char *const scn_dim_names[DIM_COUNT];
extern const char *const scn_stored_units[DIM_COUNT];   /* the report's unit of each dim */
extern const char *const scn_model_names[SCN_N_MODELS];       /* sim_source_model order */
extern const char *const scn_x0_rule_names[SCN_N_X0_RULES];   /* sim_x0_rule order */

/* The file's spelling of a unit, for messages. */
const char *scn_unit_name(const unit_def *u);
/* "x0_arcsec" with prefix "x0" -> unit of "arcsec"; "x0" -> unit "".
 * 1 when key has the prefix (then *u is the unit, NULL if it does not fit d). */
int scn_unit_key(const char *key, const char *prefix, dim d, const unit_def **u);
/* "rw_deg_hr_per_sqrt_hr" -> unit "deg_hr", per hour (per_s = 0). */
int scn_rw_key(const char *key, dim d, const unit_def **u, int *per_s);
/* "prefix_unit, ..." of every unit of dimension d, truncated to n. */
void scn_unit_list(dim d, const char *prefix, char *buf, size_t n);

/* ---- overrides (scn_sets.c) -------------------------------------------- */

/* Most names and indexes in one KEY ("a.b[0].c" has four). */
#define SCN_SET_MAX_STEPS 16

/* One "KEY=VALUE" override as the reader keeps it. */
typedef struct scn_set {
    const char *text;        /* "KEY=VALUE" as given (the caller's string) */
    char key[FIELD_MAX];     /* KEY */
    const char *value;       /* VALUE (inside text) */
    int line;                /* line the set's node carries: the replaced node's, or
                                that of the mapping the key was added to (0 until applied) */
} scn_set;

/* ---- parse context and YAML access (scn_yaml.c) ------------------------ */

typedef struct pctx {
    yaml_document_t *doc;
    const char *path;
    char *err;
    size_t errlen;
    int x0_line[TS_COUNT];   /* line of each source's initial value (Section 2.5 checks) */
    const scn_set *sets;     /* the overrides applied to doc (n_sets of them), for messages */
    size_t n_sets;
} pctx;

/* Check the form of every set (KEY=VALUE, the key's names and indexes,
 * VALUE a plain scalar) into out[0..n_sets-1], before the file is read.
 * SCN_OK or SCN_ERR_INVALID ("--set 'KEY=VALUE': why" in err). */
int scn_sets_check(const char *const *sets, size_t n_sets, scn_set *out, char *err,
                   size_t errlen);
/* Apply the checked sets to doc (read from path) in order (each set's line
 * is then known).  SCN_OK, SCN_ERR_INVALID (a path that does not resolve, a
 * non-scalar target, a path through a node that YAML aliases share:
 * "--set 'KEY=VALUE': why") or SCN_ERR_IO (out of memory). */
int scn_sets_apply(yaml_document_t *doc, const char *path, scn_set *sets, size_t n_sets,
                   char *err, size_t errlen);
/* The set a message at line about field comes from, or NULL: the last set
 * whose key is field, or, at the set's line, whose key lies on field's
 * path or field on the key's. */
const scn_set *scn_set_of(const pctx *p, int line, const char *field);

typedef struct mapview {
    yaml_node_t *node;
    size_t n;
    const char *key[MAP_MAX_KEYS];
    yaml_node_t *val[MAP_MAX_KEYS];
    int key_line[MAP_MAX_KEYS];
    char field[FIELD_MAX];
    int line;          /* reported for a missing key: the line of the key owning the mapping */
} mapview;

int scn_node_line(const yaml_node_t *n);
const char *scn_scalar_text(const yaml_node_t *n);
/* "FILE:LINE: field 'field': <fmt ...>" into p->err; returns SCN_ERR_INVALID. */
int scn_fail(pctx *p, int line, const char *field, const char *fmt, ...);
void scn_append(char *dst, size_t n, const char *src);
void scn_join(char *dst, size_t n, const char *prefix, const char *key);
void scn_word_list(char *list, size_t n, const char *const *words, size_t nwords);
int scn_is_null_scalar(const yaml_node_t *n);
int scn_map_open(pctx *p, yaml_node_t *node, const char *field, const char *const *allowed,
                 mapview *mv);
yaml_node_t *scn_map_find(const mapview *mv, const char *key);
int scn_map_key_line(const mapview *mv, const char *key);
int scn_map_value_line(const mapview *mv, const char *key);
int scn_node_number(pctx *p, yaml_node_t *n, const char *field, double *out);
int scn_derived(pctx *p, int line, const char *field, double v, int nonzero, double *out,
                const char *fmt, ...);
double scn_twice_product(double a, double b, double c, int div);
int scn_convert(pctx *p, int line, const char *field, double x, double scale, const char *from,
                const char *to, double *out);
int scn_convert_key(pctx *p, const mapview *mv, const char *key, double x, double scale,
                    const char *from, const char *to, double *out);
int scn_node_uint64(pctx *p, yaml_node_t *n, const char *field, uint64_t *out);
int scn_node_int(pctx *p, yaml_node_t *n, const char *field, int lo, int hi, int *out);
int scn_node_bool(pctx *p, yaml_node_t *n, const char *field, int *out);
int scn_node_word(pctx *p, yaml_node_t *n, const char *field, const char *const *words,
                  size_t nwords, int *out);
int scn_get_num(pctx *p, const mapview *mv, const char *key, int required, double *out,
                int *present);
int scn_get_range(pctx *p, const mapview *mv, const char *key, int required, double lo,
                  int lo_open, double hi, int hi_open, double *out, int *present);
int scn_get_int(pctx *p, const mapview *mv, const char *key, int required, int lo, int hi,
                int *out);
int scn_get_sub(pctx *p, const mapview *mv, const char *key, int required, yaml_node_t **out);

/* ---- sections in their own files --------------------------------------- */

/* maneuvers: (scn_maneuvers.c) */
int scn_parse_maneuvers(pctx *p, const mapview *top, sim_scenario *sc);
/* error_sources: and the Section 2.5 worst-case check (scn_sources.c) */
int scn_parse_sources(pctx *p, const mapview *top, sim_scenario *sc);

#endif /* IGI_SIM_SCN_INTERNAL_H */
