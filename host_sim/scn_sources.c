/*
 * scn_sources.c -- the scenario's error_sources: section (one entry per state of
 * Table 2-1: model, parameters, initial value) and the initial state of
 * Section 2.5.
 */
#include "scn_internal.h"

#include "truth_model.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The error for a key prefix_<unit> whose unit does not fit the state. */
static int fail_unit(pctx *p, int key_line, const char *field, const state_meta *sm,
                     const char *prefix)
{
    char units[MSG_MAX];
    scn_unit_list(sm->d, prefix, units, sizeof units);
    return scn_fail(p, key_line, field, "unknown key: %s is %s; use one of: %s", sm->name,
                    scn_dim_names[sm->d], units);
}

/* A prefix_<unit> key that may be given once: its unit must fit, *have is set. */
static int unit_once(pctx *p, int key_line, const char *field, const state_meta *sm,
                     const char *prefix, const unit_def *u, int *have)
{
    if (u == NULL) {
        return fail_unit(p, key_line, field, sm, prefix);
    }
    if (*have) {
        return scn_fail(p, key_line, field, "%s given twice", prefix);
    }
    *have = 1;
    return SCN_OK;
}

static int parse_table(pctx *p, yaml_node_t *n, const char *field, const unit_def *u,
                       double duration_s, sim_source *src)
{
    yaml_node_item_t *it;
    size_t i = 0;
    if (n->type != YAML_SEQUENCE_NODE) {
        return scn_fail(p, scn_node_line(n), field, "expected a list of [t_s, value] pairs");
    }
    for (it = n->data.sequence.items.start; it < n->data.sequence.items.top; ++it, ++i) {
        yaml_node_t *pn = yaml_document_get_node(p->doc, *it);
        char f[FIELD_MAX];
        yaml_node_t *vn;
        double t, v;
        char idx[24];
        (void)snprintf(idx, sizeof idx, "[%lu]", (unsigned long)i);
        f[0] = '\0';
        scn_append(f, sizeof f, field);
        scn_append(f, sizeof f, idx);
        if (i >= SIM_MAX_TABLE) {
            return scn_fail(p, scn_node_line(pn), field, "more than %d points", SIM_MAX_TABLE);
        }
        if (pn->type != YAML_SEQUENCE_NODE ||
            pn->data.sequence.items.top - pn->data.sequence.items.start != 2) {
            return scn_fail(p, scn_node_line(pn), f, "expected a pair [t_s, value]");
        }
        TRY(scn_node_number(p, yaml_document_get_node(p->doc, pn->data.sequence.items.start[0]), f,
                            &t));
        vn = yaml_document_get_node(p->doc, pn->data.sequence.items.start[1]);
        TRY(scn_node_number(p, vn, f, &v));
        if (i == 0 && t != 0.0) {
            return scn_fail(p, scn_node_line(pn), f, "the table must start at t = 0 s (got %g)", t);
        }
        if (i > 0 && !(t > src->table_t_s[i - 1])) {
            return scn_fail(p, scn_node_line(pn), f, "times must increase (%g after %g)", t,
                            src->table_t_s[i - 1]);
        }
        src->table_t_s[i] = t;
        TRY(scn_convert(p, scn_node_line(vn), f, v, u->scale, scn_unit_name(u),
                        scn_stored_units[u->d], &src->table_val[i]));
        if (i > 0) {
            /* the interpolation (truth_table_value) takes this step */
            double step;
            TRY(scn_derived(p, scn_node_line(vn), f, src->table_val[i] - src->table_val[i - 1], 0,
                            &step,
                            "the step %g - %g from the previous table value", src->table_val[i],
                            src->table_val[i - 1]));
        }
    }
    if (i == 0) {
        return scn_fail(p, scn_node_line(n), field, "empty table");
    }
    if (src->table_t_s[i - 1] < duration_s) {
        return scn_fail(p, scn_node_line(n), field,
                        "the table ends at %g s, before the end of the mission (%g s)",
                        src->table_t_s[i - 1], duration_s);
    }
    src->table_len = i;
    return SCN_OK;
}

/* One entry of error_sources: while its keys are read, what each gave and
 * where (the checks after the loop report at those lines). */
typedef struct src_entry {
    pctx *p;
    const state_meta *sm;
    int st;
    double duration_s;
    sim_source *src;
    sim_x0_rule *rule;
    mapview mv;
    char field[FIELD_MAX];
    int model, draw, have_x0, have_sigma0, have_sigma, have_table, have_rw, have_corr;
    int line_x0, line_draw, line_table, line_model, line_corr, line_rw, line_sigma;
    double corr_val;
    int corr_kind;              /* 1 dist nmi, 2 dist ft, 3 time s, 4 beta */
    /* where sigma0, sigma and the correlation were given: the values derived
     * from them (draw bound, densities, beta, d) are reported there */
    char f_sigma0[FIELD_MAX], f_sigma[FIELD_MAX], f_corr[FIELD_MAX];
    int line_sigma0, line_corr_val;
} src_entry;

/* One key of an entry: k its name, v its value, kl its line, f its field. */
typedef struct src_key {
    const char *k;
    yaml_node_t *v;
    int kl;
    const char *f;
    const unit_def *u;          /* the unit its suffix names (unit keys) */
    int per_s;                  /* rw keys: density per sqrt(s), not per sqrt(hr) */
} src_key;

static int key_model(src_entry *e, const src_key *k)
{
    TRY(scn_node_word(e->p, k->v, k->f, scn_model_names, SCN_N_MODELS, &e->model));
    e->line_model = scn_node_line(k->v);
    return SCN_OK;
}

static int key_draw(src_entry *e, const src_key *k)
{
    TRY(scn_node_bool(e->p, k->v, k->f, &e->draw));
    e->line_draw = scn_node_line(k->v);
    return SCN_OK;
}

/* x0_<unit>: a number, or (plain x0) the state's equation of Section 2.5. */
static int key_x0(src_entry *e, const src_key *k)
{
    /* the rules after SIM_X0_GIVEN are the file's words eq_2_15 .. eq_2_18 */
    const char *const *eqs = &scn_x0_rule_names[SIM_X0_EQ_2_15];
    pctx *p = e->p;
    yaml_node_t *v = k->v;
    double x;
    int is_eq = strcmp(k->k, "x0") == 0 && v->type == YAML_SCALAR_NODE &&
                v->data.scalar.style == YAML_PLAIN_SCALAR_STYLE &&
                strncmp(scn_scalar_text(v), "eq_2_", 5) == 0;
    if (k->u == NULL && !is_eq) {
        return fail_unit(p, k->kl, k->f, e->sm, "x0");
    }
    if (e->have_x0) {
        return scn_fail(p, k->kl, k->f, "initial value given twice (line %d)", e->line_x0);
    }
    e->have_x0 = 1;
    e->line_x0 = scn_node_line(v);
    p->x0_line[e->st] = e->line_x0;
    if (is_eq) {
        int q = 0;
        TRY(scn_node_word(p, v, k->f, eqs, (size_t)(SCN_N_X0_RULES - SIM_X0_EQ_2_15), &q));
        if ((sim_x0_rule)(q + SIM_X0_EQ_2_15) != e->sm->rule) {
            return scn_fail(p, scn_node_line(v), k->f, "%s does not apply to %s", eqs[q],
                            e->sm->name);
        }
        *e->rule = e->sm->rule;
        return SCN_OK;
    }
    TRY(scn_node_number(p, v, k->f, &x));
    return scn_convert(p, scn_node_line(v), k->f, x, k->u->scale, scn_unit_name(k->u),
                       scn_stored_units[e->sm->d], &e->src->x0);
}

static int key_sigma0(src_entry *e, const src_key *k)
{
    pctx *p = e->p;
    double x;
    TRY(unit_once(p, k->kl, k->f, e->sm, "sigma0", k->u, &e->have_sigma0));
    TRY(scn_node_number(p, k->v, k->f, &x));
    if (x < 0.0) {
        return scn_fail(p, scn_node_line(k->v), k->f, "must be >= 0 (got %g)", x);
    }
    TRY(scn_convert(p, scn_node_line(k->v), k->f, x, k->u->scale, scn_unit_name(k->u),
                    scn_stored_units[e->sm->d], &e->src->sigma0));
    (void)snprintf(e->f_sigma0, sizeof e->f_sigma0, "%s", k->f);
    e->line_sigma0 = scn_node_line(k->v);
    return SCN_OK;
}

static int key_sigma(src_entry *e, const src_key *k)
{
    pctx *p = e->p;
    double x;
    TRY(unit_once(p, k->kl, k->f, e->sm, "sigma", k->u, &e->have_sigma));
    e->line_sigma = scn_node_line(k->v);
    TRY(scn_node_number(p, k->v, k->f, &x));
    if (!(x > 0.0)) {
        return scn_fail(p, scn_node_line(k->v), k->f, "must be > 0 (got %g)", x);
    }
    TRY(scn_convert(p, scn_node_line(k->v), k->f, x, k->u->scale, scn_unit_name(k->u),
                    scn_stored_units[e->sm->d], &e->src->sigma));
    (void)snprintf(e->f_sigma, sizeof e->f_sigma, "%s", k->f);
    return SCN_OK;
}

static int key_table(src_entry *e, const src_key *k)
{
    TRY(unit_once(e->p, k->kl, k->f, e->sm, "table", k->u, &e->have_table));
    e->line_table = k->kl;
    return parse_table(e->p, k->v, k->f, k->u, e->duration_s, e->src);
}

/* rw_<unit>_per_sqrt_hr | rw_<unit>_per_sqrt_s: a random-walk density. */
static int key_rw(src_entry *e, const src_key *k)
{
    pctx *p = e->p;
    const state_meta *sm = e->sm;
    double x;
    if (k->u == NULL) {
        char units[MSG_MAX];
        scn_unit_list(sm->d, "rw", units, sizeof units);
        return scn_fail(p, k->kl, k->f,
                        "unknown key: %s is %s; use rw_<unit>_per_sqrt_hr or "
                        "rw_<unit>_per_sqrt_s with <unit> from: %s",
                        sm->name, scn_dim_names[sm->d], units);
    }
    if (e->have_rw) {
        return scn_fail(p, k->kl, k->f, "random-walk density given twice");
    }
    e->have_rw = 1;
    e->line_rw = k->kl;
    TRY(scn_node_number(p, k->v, k->f, &x));
    if (x < 0.0) {
        return scn_fail(p, scn_node_line(k->v), k->f, "must be >= 0 (got %g)", x);
    }
    TRY(scn_convert(p, scn_node_line(k->v), k->f, x, k->u->scale, scn_unit_name(k->u),
                    scn_stored_units[sm->d], &x));
    return scn_derived(p, scn_node_line(k->v), k->f, k->per_s ? x * x : x * x / 3600.0,
                       x != 0.0, &e->src->q_density, "the random-walk density in (%s)^2/s",
                       scn_stored_units[sm->d]);
}

/* corr_dist_nmi | corr_dist_ft | corr_time_s | beta_per_s. */
static int key_corr(src_entry *e, const src_key *k)
{
    pctx *p = e->p;
    if (e->have_corr) {
        return scn_fail(p, k->kl, k->f, "correlation given twice (line %d)", e->line_corr);
    }
    e->have_corr = 1;
    e->line_corr = k->kl;
    e->corr_kind = (k->k[5] == 'd') ? (strcmp(k->k, "corr_dist_nmi") == 0 ? 1 : 2)
                                    : (k->k[0] == 'c' ? 3 : 4);
    TRY(scn_node_number(p, k->v, k->f, &e->corr_val));
    if (!(e->corr_val > 0.0)) {
        return scn_fail(p, scn_node_line(k->v), k->f, "must be > 0 (got %g)", e->corr_val);
    }
    (void)snprintf(e->f_corr, sizeof e->f_corr, "%s", k->f);
    e->line_corr_val = scn_node_line(k->v);
    return SCN_OK;
}

static int is_corr_key(const char *k)
{
    return strcmp(k, "corr_dist_nmi") == 0 || strcmp(k, "corr_dist_ft") == 0 ||
           strcmp(k, "corr_time_s") == 0 || strcmp(k, "beta_per_s") == 0;
}

/* The key's parser, in the order the key forms are tried. */
static int source_key(src_entry *e, src_key *k)
{
    dim d = e->sm->d;
    char units[MSG_MAX];
    if (strcmp(k->k, "model") == 0) {
        return key_model(e, k);
    }
    if (strcmp(k->k, "draw") == 0) {
        return key_draw(e, k);
    }
    if (scn_unit_key(k->k, "x0", d, &k->u)) {
        return key_x0(e, k);
    }
    if (scn_unit_key(k->k, "sigma0", d, &k->u)) {
        return key_sigma0(e, k);
    }
    if (scn_unit_key(k->k, "sigma", d, &k->u)) {
        return key_sigma(e, k);
    }
    if (scn_unit_key(k->k, "table", d, &k->u)) {
        return key_table(e, k);
    }
    if (scn_rw_key(k->k, d, &k->u, &k->per_s)) {
        return key_rw(e, k);
    }
    if (is_corr_key(k->k)) {
        return key_corr(e, k);
    }
    scn_unit_list(d, "x0", units, sizeof units);
    return scn_fail(e->p, k->kl, k->f,
                    "unknown key (expected model, %s, draw, sigma0_<unit>, sigma_<unit>, "
                    "corr_dist_nmi|corr_dist_ft|corr_time_s|beta_per_s, "
                    "rw_<unit>_per_sqrt_hr|_s, table_<unit>)",
                    units);
}

/* "model" given, and one the state may take. */
static int check_model(src_entry *e)
{
    const state_meta *sm = e->sm;
    char f[FIELD_MAX];
    scn_join(f, sizeof f, e->field, "model");
    if (e->model < 0) {
        return scn_fail(e->p, e->mv.line, f, "required field missing");
    }
    if (((1u << (unsigned)e->model) & sm->models) == 0u) {
        char list[MSG_MAX];
        const char *names[SCN_N_MODELS];
        size_t nn = 0;
        int m;
        for (m = 0; m < SCN_N_MODELS; ++m) {
            if ((1u << (unsigned)m) & sm->models) {
                names[nn++] = scn_model_names[m];
            }
        }
        scn_word_list(list, sizeof list, names, nn);
        return scn_fail(e->p, e->line_model, f, "%s cannot be '%s' (allowed: %s)", sm->name,
                        scn_model_names[e->model], list);
    }
    e->src->model = (sim_source_model)e->model;
    return SCN_OK;
}

/* A Markov process: sigma and the right kind of correlation; beta or d and
 * the density 2 beta sigma^2 (Table 2-4: per unit speed for markov_dist). */
static int check_markov(src_entry *e)
{
    pctx *p = e->p;
    sim_source *src = e->src;
    char f[FIELD_MAX];
    int is_time = src->model == SRC_MARKOV_TIME;
    if (!e->have_sigma) {
        scn_join(f, sizeof f, e->field, "sigma");
        return scn_fail(p, e->mv.line, f, "required field missing (a Markov process)");
    }
    if (!e->have_corr) {
        scn_join(f, sizeof f, e->field, is_time ? "corr_time_s" : "corr_dist_nmi");
        return scn_fail(p, e->mv.line, f, "required field missing (a Markov process)");
    }
    if (is_time && e->corr_kind <= 2) {
        scn_join(f, sizeof f, e->field, "corr_dist");
        return scn_fail(p, e->line_corr, f, "markov_time takes corr_time_s or beta_per_s");
    }
    if (!is_time && e->corr_kind >= 3) {
        scn_join(f, sizeof f, e->field, "corr_time");
        return scn_fail(p, e->line_corr, f, "markov_dist takes corr_dist_nmi or corr_dist_ft");
    }
    if (is_time) {
        TRY(scn_derived(p, e->line_corr_val, e->f_corr,
                        (e->corr_kind == 3) ? 1.0 / e->corr_val : e->corr_val, 1, &src->beta_ps,
                        "beta = 1 / corr_time_s"));
        TRY(scn_derived(p, e->line_sigma, e->f_sigma,
                        scn_twice_product(src->beta_ps, src->sigma, src->sigma, 0), 1,
                        &src->q_density, "the Markov density 2 beta sigma^2"));
    } else {
        TRY(scn_convert(p, e->line_corr_val, e->f_corr, e->corr_val,
                        (e->corr_kind == 1) ? SIM_FT_PER_NMI : 1.0,
                        (e->corr_kind == 1) ? "nmi" : "ft", "ft", &src->corr_dist_ft));
        /* density per unit speed: N = q_density * v (Table 2-4) */
        TRY(scn_derived(p, e->line_sigma, e->f_sigma,
                        scn_twice_product(src->sigma, src->sigma, src->corr_dist_ft, 1), 1,
                        &src->q_density, "the Markov density 2 sigma^2 / d"));
    }
    if (e->have_rw) {
        scn_join(f, sizeof f, e->field, "rw");
        return scn_fail(p, e->line_rw, f, "a Markov process takes sigma and its correlation, "
                                          "not a random-walk density");
    }
    return SCN_OK;
}

/* The parameters that belong to the model, and only those. */
static int check_model_parameters(src_entry *e)
{
    pctx *p = e->p;
    sim_source_model model = e->src->model;
    char f[FIELD_MAX];
    if (model == SRC_MARKOV_TIME || model == SRC_MARKOV_DIST) {
        TRY(check_markov(e));
    } else if (e->have_sigma) {
        scn_join(f, sizeof f, e->field, "sigma");
        return scn_fail(p, e->line_sigma, f, "only Markov processes have sigma "
                                             "(use sigma0_<unit> for the spread of a drawn x0)");
    } else if (e->have_corr) {
        scn_join(f, sizeof f, e->field, "corr");
        return scn_fail(p, e->line_corr, f, "only Markov processes have a correlation");
    }
    if (model == SRC_RANDOM_WALK && !e->have_rw) {
        char list[MSG_MAX];
        scn_unit_list(e->sm->d, "rw", list, sizeof list);
        scn_join(f, sizeof f, e->field, "rw");
        return scn_fail(p, e->mv.line, f,
                        "required field missing (a random walk's density, e.g. %s_per_sqrt_hr)",
                        list);
    }
    if (model != SRC_RANDOM_WALK && e->have_rw) {
        scn_join(f, sizeof f, e->field, "rw");
        return scn_fail(p, e->line_rw, f, "only a random walk has a random-walk density");
    }
    if (model == SRC_DYNAMIC && e->have_table) {
        scn_join(f, sizeof f, e->field, "table");
        return scn_fail(p, e->line_table, f, "a navigation state cannot be prescribed");
    }
    return SCN_OK;
}

/* Initial value: exactly one of x0, draw: true, table; a draw's spread. */
static int check_initial_value(src_entry *e)
{
    pctx *p = e->p;
    sim_source *src = e->src;
    char f[FIELD_MAX], units[MSG_MAX];
    int ways = e->have_x0 + (e->draw ? 1 : 0) + e->have_table;
    double x;
    if (ways == 0) {
        scn_unit_list(e->sm->d, "x0", units, sizeof units);
        scn_join(f, sizeof f, e->field, "x0");
        return scn_fail(p, e->mv.line, f,
                        "required field missing (give %s%s, draw: true, or a table)", units,
                        e->sm->rule != SIM_X0_GIVEN ? " or the equation" : "");
    }
    if (ways > 1) {
        scn_join(f, sizeof f, e->field, e->draw ? "draw" : "table");
        return scn_fail(p, e->draw ? e->line_draw : e->line_table, f,
                        "give only one of x0, draw: true and a table");
    }
    if (e->draw) {
        if (!e->have_sigma0) {
            if (!e->have_sigma) {
                scn_join(f, sizeof f, e->field, "sigma0");
                return scn_fail(p, e->mv.line, f, "required field missing (draw: true needs "
                                                  "the spread sigma0_<unit>)");
            }
            src->sigma0 = src->sigma;
        }
        src->draw_x0 = 1;
        /* the driver draws sigma0 * N(0,1): bounded by SIM_DRAW_Z_MAX sigma0 */
        TRY(scn_derived(p, e->have_sigma0 ? e->line_sigma0 : e->line_sigma,
                        e->have_sigma0 ? e->f_sigma0 : e->f_sigma, SIM_DRAW_Z_MAX * src->sigma0,
                        0, &x, "a draw (at most %g sigma0)", SIM_DRAW_Z_MAX));
    } else if (e->have_sigma0) {
        scn_join(f, sizeof f, e->field, "sigma0");
        return scn_fail(p, e->mv.line, f, "sigma0 is only used with draw: true");
    }
    if (e->have_table) {
        src->x0 = src->table_val[0];
    }
    return SCN_OK;
}

static int parse_source(pctx *p, yaml_node_t *node, int key_line, int st, double duration_s,
                        sim_source *src, sim_x0_rule *rule)
{
    src_entry e;
    size_t i;
    memset(&e, 0, sizeof e);
    e.p = p;
    e.sm = &scn_states[st];
    e.st = st;
    e.duration_s = duration_s;
    e.src = src;
    e.rule = rule;
    e.model = -1;
    (void)snprintf(e.field, sizeof e.field, "error_sources.%s", e.sm->name);
    memset(src, 0, sizeof *src);
    *rule = SIM_X0_GIVEN;
    TRY(scn_map_open(p, node, e.field, NULL, &e.mv));
    e.mv.line = key_line;
    for (i = 0; i < e.mv.n; ++i) {
        char f[FIELD_MAX];
        src_key k;
        memset(&k, 0, sizeof k);
        k.k = e.mv.key[i];
        k.v = e.mv.val[i];
        k.kl = e.mv.key_line[i];
        k.f = f;
        scn_join(f, sizeof f, e.field, k.k);
        TRY(source_key(&e, &k));
    }
    TRY(check_model(&e));
    TRY(check_model_parameters(&e));
    return check_initial_value(&e);
}

/* The start Section 2.5 derives at: the scenario's, in level flight (the
 * trajectory's first sample has v_z = 0). */
static void scenario_start(const sim_scenario *sc, truth_start *st)
{
    st->lat_rad = sc->lat0_rad;
    st->alt_ft = sc->alt0_ft;
    st->speed_fps = sc->speed0_fps;
    st->vz_fps = 0.0;
}

/* The equations the scenario's x0 rules ask for, as truth_section_2_5 bits. */
static unsigned section_2_5_eqs(const sim_scenario *sc)
{
    unsigned eqs = 0u;
    eqs |= sc->x0_rule[TS_DLAT] == SIM_X0_EQ_2_15 ? TRUTH_EQ_2_15 : 0u;
    eqs |= sc->x0_rule[TS_DLON] == SIM_X0_EQ_2_16 ? TRUTH_EQ_2_16 : 0u;
    eqs |= sc->x0_rule[TS_DH] == SIM_X0_EQ_2_17 ? TRUTH_EQ_2_17 : 0u;
    eqs |= sc->x0_rule[TS_DAHAT] == SIM_X0_EQ_2_18 ? TRUTH_EQ_2_18 : 0u;
    return eqs;
}

/* Largest magnitude the initial value of s can take: a drawn one
 * SIM_DRAW_Z_MAX sigma0, a given or prescribed one its value. */
static double x0_bound(const sim_source *s)
{
    return s->draw_x0 ? SIM_DRAW_Z_MAX * s->sigma0 : fabs(s->x0);
}

/* The Section 2.5 derivations scenario_initial_state() makes, at their
 * worst case (truth_section_2_5_bound: each term at its largest magnitude,
 * summed), must stay finite: refused at the line of the derived state's
 * "x0: eq_2_1x".  Eq. 2-15 is a negation and cannot overflow; the start is
 * level (v_z = 0), so Eq. 2-17's tau_b v_z term adds nothing. */
static int check_section_2_5(pctx *p, const sim_scenario *sc)
{
    double b[TS_COUNT], d;
    truth_start st;
    int i;
    for (i = 0; i < (int)TS_COUNT; ++i) {
        b[i] = x0_bound(&sc->sources[i]);
    }
    scenario_start(sc, &st);
    (void)truth_section_2_5_bound(b, &st, SIM_G_FPS2, SIM_R_SPHERE_FT, section_2_5_eqs(sc));
    if (sc->x0_rule[TS_DLON] == SIM_X0_EQ_2_16) {
        TRY(scn_derived(p, p->x0_line[TS_DLON], "error_sources.dlon.x0", b[TS_DLON], 0, &d,
                        "the worst case of Eq. 2-16, eps_n / cos L,"));
    }
    if (sc->x0_rule[TS_DH] == SIM_X0_EQ_2_17) {
        TRY(scn_derived(p, p->x0_line[TS_DH], "error_sources.dh.x0", b[TS_DH], 0, &d,
                        "the worst case of Eq. 2-17, e_po + e_hsf h + c_sp v^2,"));
    }
    if (sc->x0_rule[TS_DAHAT] == SIM_X0_EQ_2_18) {
        TRY(scn_derived(p, p->x0_line[TS_DAHAT], "error_sources.da_hat.x0", b[TS_DAHAT], 0, &d,
                        "the worst case of Eq. 2-18, ABz + ASFz g + dgz + (2g/R) dh,"));
    }
    return SCN_OK;
}

int scn_parse_sources(pctx *p, const mapview *top, sim_scenario *sc)
{
    yaml_node_t *n;
    mapview mv;
    size_t i;
    int st;
    TRY(scn_get_sub(p, top, "error_sources", 1, &n));
    TRY(scn_map_open(p, n, "error_sources", NULL, &mv));
    /* In the file's order (so the first bad entry is the one reported). */
    for (i = 0; i < mv.n; ++i) {
        for (st = 0; st < (int)TS_COUNT; ++st) {
            if (strcmp(mv.key[i], scn_states[st].name) == 0) {
                break;
            }
        }
        if (st == (int)TS_COUNT) {
            char f[FIELD_MAX];
            scn_join(f, sizeof f, "error_sources", mv.key[i]);
            return scn_fail(p, mv.key_line[i], f,
                            "unknown key (not a state of Table 2-1; names as in docs/scenario.md)");
        }
        sc->source_line[st] = scn_node_line(mv.val[i]);
        TRY(parse_source(p, mv.val[i], mv.key_line[i], st, sc->duration_s, &sc->sources[st],
                         &sc->x0_rule[st]));
    }
    for (st = 0; st < (int)TS_COUNT; ++st) {
        if (scn_map_find(&mv, scn_states[st].name) == NULL) {
            char f[FIELD_MAX];
            scn_join(f, sizeof f, "error_sources", scn_states[st].name);
            return scn_fail(p, scn_map_key_line(top, "error_sources"), f,
                            "required field missing (all 54 states of "
                                                "Table 2-1 are listed)");
        }
    }
    return check_section_2_5(p, sc);
}


/* ------------------------------------------------------------------------ */

int scenario_initial_state(const sim_scenario *sc, const double *drawn, double x0[TS_COUNT])
{
    int i;
    if (sc == NULL || x0 == NULL) {
        return SCN_ERR_ARG;
    }
    for (i = 0; i < (int)TS_COUNT; ++i) {
        if (sc->sources[i].draw_x0 && drawn == NULL) {
            return SCN_ERR_ARG;
        }
    }
    for (i = 0; i < (int)TS_COUNT; ++i) {
        const sim_source *s = &sc->sources[i];
        if (s->draw_x0) {
            x0[i] = drawn[i];
        } else if (s->table_len > 0) {
            x0[i] = s->table_val[0];
        } else {
            x0[i] = s->x0;
        }
    }
    /* Section 2.5, in dependency order (truth_model.c). */
    {
        truth_start st;
        scenario_start(sc, &st);
        (void)truth_section_2_5(x0, &st, SIM_G_FPS2, SIM_R_SPHERE_FT, section_2_5_eqs(sc));
    }
    return SCN_OK;
}
