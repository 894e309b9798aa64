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
        TRY(scn_convert(p, scn_node_line(vn), f, v, u->scale, scn_unit_name(u), scn_stored_units[u->d],
                    &src->table_val[i]));
        if (i > 0) {
            /* the interpolation (truth_table_value) takes this step */
            double step;
            TRY(scn_derived(p, scn_node_line(vn), f, src->table_val[i] - src->table_val[i - 1], 0, &step,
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

static int parse_source(pctx *p, yaml_node_t *node, int key_line, int st, double duration_s,
                        sim_source *src, sim_x0_rule *rule)
{
    const state_meta *sm = &scn_states[st];
    char field[FIELD_MAX], f[FIELD_MAX], units[MSG_MAX];
    mapview mv;
    size_t i;
    int model = -1, draw = 0, have_x0 = 0, have_sigma0 = 0, have_sigma = 0;
    int have_table = 0, have_rw = 0, have_corr = 0;
    int line_x0 = 0, line_draw = 0, line_table = 0, line_model = 0;
    double corr_val = 0.0;
    int corr_kind = 0; /* 1 dist nmi, 2 dist ft, 3 time s, 4 beta */
    int line_corr = 0, line_rw = 0, line_sigma = 0;
    /* where sigma0, sigma and the correlation were given: the values derived
     * from them (draw bound, densities, beta, d) are reported there */
    char f_sigma0[FIELD_MAX] = "", f_sigma[FIELD_MAX] = "", f_corr[FIELD_MAX] = "";
    int line_sigma0 = 0, line_corr_val = 0;
    double x;
    (void)snprintf(field, sizeof field, "error_sources.%s", sm->name);
    memset(src, 0, sizeof *src);
    *rule = SIM_X0_GIVEN;
    TRY(scn_map_open(p, node, field, NULL, &mv));
    mv.line = key_line;

    for (i = 0; i < mv.n; ++i) {
        const char *k = mv.key[i];
        yaml_node_t *v = mv.val[i];
        const unit_def *u = NULL;
        int per_s = 0;
        scn_join(f, sizeof f, field, k);
        if (strcmp(k, "model") == 0) {
            TRY(scn_node_word(p, v, f, scn_model_names, 5u, &model));
            line_model = scn_node_line(v);
        } else if (strcmp(k, "draw") == 0) {
            TRY(scn_node_bool(p, v, f, &draw));
            line_draw = scn_node_line(v);
        } else if (scn_unit_key(k, "x0", sm->d, &u)) {
            int is_eq = strcmp(k, "x0") == 0 && v->type == YAML_SCALAR_NODE &&
                        v->data.scalar.style == YAML_PLAIN_SCALAR_STYLE &&
                        strncmp(scn_scalar_text(v), "eq_2_", 5) == 0;
            if (u == NULL && !is_eq) {
                return fail_unit(p, mv.key_line[i], f, sm, "x0");
            }
            if (have_x0) {
                return scn_fail(p, mv.key_line[i], f, "initial value given twice (line %d)",
                            line_x0);
            }
            have_x0 = 1;
            line_x0 = scn_node_line(v);
            p->x0_line[st] = line_x0;
            if (is_eq) {
                static const char *const eqs[] = {"eq_2_15", "eq_2_16", "eq_2_17", "eq_2_18"};
                int e = 0;
                TRY(scn_node_word(p, v, f, eqs, 4u, &e));
                if ((sim_x0_rule)(e + 1) != sm->rule) {
                    return scn_fail(p, scn_node_line(v), f, "%s does not apply to %s", eqs[e],
                                sm->name);
                }
                *rule = sm->rule;
            } else {
                TRY(scn_node_number(p, v, f, &x));
                TRY(scn_convert(p, scn_node_line(v), f, x, u->scale, scn_unit_name(u), scn_stored_units[sm->d],
                            &src->x0));
            }
        } else if (scn_unit_key(k, "sigma0", sm->d, &u)) {
            TRY(unit_once(p, mv.key_line[i], f, sm, "sigma0", u, &have_sigma0));
            TRY(scn_node_number(p, v, f, &x));
            if (x < 0.0) {
                return scn_fail(p, scn_node_line(v), f, "must be >= 0 (got %g)", x);
            }
            TRY(scn_convert(p, scn_node_line(v), f, x, u->scale, scn_unit_name(u), scn_stored_units[sm->d],
                        &src->sigma0));
            memcpy(f_sigma0, f, sizeof f_sigma0);
            line_sigma0 = scn_node_line(v);
        } else if (scn_unit_key(k, "sigma", sm->d, &u)) {
            TRY(unit_once(p, mv.key_line[i], f, sm, "sigma", u, &have_sigma));
            line_sigma = scn_node_line(v);
            TRY(scn_node_number(p, v, f, &x));
            if (!(x > 0.0)) {
                return scn_fail(p, scn_node_line(v), f, "must be > 0 (got %g)", x);
            }
            TRY(scn_convert(p, scn_node_line(v), f, x, u->scale, scn_unit_name(u), scn_stored_units[sm->d],
                        &src->sigma));
            memcpy(f_sigma, f, sizeof f_sigma);
        } else if (scn_unit_key(k, "table", sm->d, &u)) {
            TRY(unit_once(p, mv.key_line[i], f, sm, "table", u, &have_table));
            line_table = mv.key_line[i];
            TRY(parse_table(p, v, f, u, duration_s, src));
        } else if (scn_rw_key(k, sm->d, &u, &per_s)) {
            if (u == NULL) {
                scn_unit_list(sm->d, "rw", units, sizeof units);
                return scn_fail(p, mv.key_line[i], f,
                            "unknown key: %s is %s; use rw_<unit>_per_sqrt_hr or "
                            "rw_<unit>_per_sqrt_s with <unit> from: %s",
                            sm->name, scn_dim_names[sm->d], units);
            }
            if (have_rw) {
                return scn_fail(p, mv.key_line[i], f, "random-walk density given twice");
            }
            have_rw = 1;
            line_rw = mv.key_line[i];
            TRY(scn_node_number(p, v, f, &x));
            if (x < 0.0) {
                return scn_fail(p, scn_node_line(v), f, "must be >= 0 (got %g)", x);
            }
            TRY(scn_convert(p, scn_node_line(v), f, x, u->scale, scn_unit_name(u), scn_stored_units[sm->d], &x));
            TRY(scn_derived(p, scn_node_line(v), f, per_s ? x * x : x * x / 3600.0, x != 0.0,
                        &src->q_density, "the random-walk density in (%s)^2/s",
                        scn_stored_units[sm->d]));
        } else if (strcmp(k, "corr_dist_nmi") == 0 || strcmp(k, "corr_dist_ft") == 0 ||
                   strcmp(k, "corr_time_s") == 0 || strcmp(k, "beta_per_s") == 0) {
            if (have_corr) {
                return scn_fail(p, mv.key_line[i], f, "correlation given twice (line %d)",
                            line_corr);
            }
            have_corr = 1;
            line_corr = mv.key_line[i];
            corr_kind = (k[5] == 'd') ? (strcmp(k, "corr_dist_nmi") == 0 ? 1 : 2)
                                      : (k[0] == 'c' ? 3 : 4);
            TRY(scn_node_number(p, v, f, &corr_val));
            if (!(corr_val > 0.0)) {
                return scn_fail(p, scn_node_line(v), f, "must be > 0 (got %g)", corr_val);
            }
            memcpy(f_corr, f, sizeof f_corr);
            line_corr_val = scn_node_line(v);
        } else {
            scn_unit_list(sm->d, "x0", units, sizeof units);
            return scn_fail(p, mv.key_line[i], f,
                        "unknown key (expected model, %s, draw, sigma0_<unit>, sigma_<unit>, "
                        "corr_dist_nmi|corr_dist_ft|corr_time_s|beta_per_s, "
                        "rw_<unit>_per_sqrt_hr|_s, table_<unit>)",
                        units);
        }
    }

    scn_join(f, sizeof f, field, "model");
    if (model < 0) {
        return scn_fail(p, mv.line, f, "required field missing");
    }
    if (((1u << (unsigned)model) & sm->models) == 0u) {
        char list[MSG_MAX];
        const char *names[5];
        size_t nn = 0;
        int m;
        for (m = 0; m < 5; ++m) {
            if ((1u << (unsigned)m) & sm->models) {
                names[nn++] = scn_model_names[m];
            }
        }
        scn_word_list(list, sizeof list, names, nn);
        return scn_fail(p, line_model, f, "%s cannot be '%s' (allowed: %s)", sm->name,
                    scn_model_names[model], list);
    }
    src->model = (sim_source_model)model;

    /* Parameters that belong to the model, and only those. */
    if (src->model == SRC_MARKOV_TIME || src->model == SRC_MARKOV_DIST) {
        if (!have_sigma) {
            scn_join(f, sizeof f, field, "sigma");
            return scn_fail(p, mv.line, f, "required field missing (a Markov process)");
        }
        if (!have_corr) {
            scn_join(f, sizeof f, field, src->model == SRC_MARKOV_TIME ? "corr_time_s"
                                                                   : "corr_dist_nmi");
            return scn_fail(p, mv.line, f, "required field missing (a Markov process)");
        }
        if (src->model == SRC_MARKOV_TIME && corr_kind <= 2) {
            scn_join(f, sizeof f, field, "corr_dist");
            return scn_fail(p, line_corr, f, "markov_time takes corr_time_s or beta_per_s");
        }
        if (src->model == SRC_MARKOV_DIST && corr_kind >= 3) {
            scn_join(f, sizeof f, field, "corr_time");
            return scn_fail(p, line_corr, f, "markov_dist takes corr_dist_nmi or corr_dist_ft");
        }
        if (src->model == SRC_MARKOV_TIME) {
            TRY(scn_derived(p, line_corr_val, f_corr, (corr_kind == 3) ? 1.0 / corr_val : corr_val, 1,
                        &src->beta_ps, "beta = 1 / corr_time_s"));
            TRY(scn_derived(p, line_sigma, f_sigma, scn_twice_product(src->beta_ps, src->sigma,
                                                              src->sigma, 0),
                        1, &src->q_density, "the Markov density 2 beta sigma^2"));
        } else {
            TRY(scn_convert(p, line_corr_val, f_corr, corr_val,
                        (corr_kind == 1) ? SIM_FT_PER_NMI : 1.0, (corr_kind == 1) ? "nmi" : "ft",
                        "ft", &src->corr_dist_ft));
            /* density per unit speed: N = q_density * v (Table 2-4) */
            TRY(scn_derived(p, line_sigma, f_sigma, scn_twice_product(src->sigma, src->sigma,
                                                              src->corr_dist_ft, 1),
                        1, &src->q_density, "the Markov density 2 sigma^2 / d"));
        }
        if (have_rw) {
            scn_join(f, sizeof f, field, "rw");
            return scn_fail(p, line_rw, f, "a Markov process takes sigma and its correlation, "
                                       "not a random-walk density");
        }
    } else {
        if (have_sigma) {
            scn_join(f, sizeof f, field, "sigma");
            return scn_fail(p, line_sigma, f, "only Markov processes have sigma "
                                          "(use sigma0_<unit> for the spread of a drawn x0)");
        }
        if (have_corr) {
            scn_join(f, sizeof f, field, "corr");
            return scn_fail(p, line_corr, f, "only Markov processes have a correlation");
        }
    }
    if (src->model == SRC_RANDOM_WALK && !have_rw) {
        char list[MSG_MAX];
        scn_unit_list(sm->d, "rw", list, sizeof list);
        scn_join(f, sizeof f, field, "rw");
        return scn_fail(p, mv.line, f,
                    "required field missing (a random walk's density, e.g. %s_per_sqrt_hr)", list);
    }
    if (src->model != SRC_RANDOM_WALK && have_rw) {
        scn_join(f, sizeof f, field, "rw");
        return scn_fail(p, line_rw, f, "only a random walk has a random-walk density");
    }
    if (src->model == SRC_DYNAMIC && have_table) {
        scn_join(f, sizeof f, field, "table");
        return scn_fail(p, line_table, f, "a navigation state cannot be prescribed");
    }

    /* Initial value: exactly one of x0, draw: true, table. */
    {
        int ways = have_x0 + (draw ? 1 : 0) + have_table;
        if (ways == 0) {
            scn_unit_list(sm->d, "x0", units, sizeof units);
            scn_join(f, sizeof f, field, "x0");
            return scn_fail(p, mv.line, f,
                        "required field missing (give %s%s, draw: true, or a table)", units,
                        sm->rule != SIM_X0_GIVEN ? " or the equation" : "");
        }
        if (ways > 1) {
            scn_join(f, sizeof f, field, draw ? "draw" : "table");
            return scn_fail(p, draw ? line_draw : line_table, f,
                        "give only one of x0, draw: true and a table");
        }
    }
    if (draw) {
        if (!have_sigma0) {
            if (have_sigma) {
                src->sigma0 = src->sigma;
            } else {
                scn_join(f, sizeof f, field, "sigma0");
                return scn_fail(p, mv.line, f, "required field missing (draw: true needs "
                                                   "the spread sigma0_<unit>)");
            }
        }
        src->draw_x0 = 1;
        /* the driver draws sigma0 * N(0,1): bounded by SIM_DRAW_Z_MAX sigma0 */
        TRY(scn_derived(p, have_sigma0 ? line_sigma0 : line_sigma, have_sigma0 ? f_sigma0 : f_sigma,
                    SIM_DRAW_Z_MAX * src->sigma0, 0, &x, "a draw (at most %g sigma0)",
                    SIM_DRAW_Z_MAX));
    } else if (have_sigma0) {
        scn_join(f, sizeof f, field, "sigma0");
        return scn_fail(p, mv.line, f, "sigma0 is only used with draw: true");
    }
    if (have_table) {
        src->x0 = src->table_val[0];
    }
    return SCN_OK;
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
