/*
 * scn_maneuvers.c -- the scenario's maneuvers: list (docs/trajectory.md).
 */
#include "scn_internal.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* bank_deg or load_factor (level-turn equivalent bank = acos(1/n)). */
static int get_bank(pctx *p, const mapview *mv, sim_maneuver *m)
{
    char f[FIELD_MAX];
    int hb = 0, hn = 0;
    double b = 0.0, n = 0.0;
    TRY(scn_get_num(p, mv, "bank_deg", 0, &b, &hb));
    TRY(scn_get_num(p, mv, "load_factor", 0, &n, &hn));
    if (hb && hn) {
        scn_join(f, sizeof f, mv->field, "load_factor");
        return scn_fail(p, scn_map_value_line(mv, "load_factor"), f,
                        "give bank_deg or load_factor, not both");
    }
    if (!hb && !hn) {
        scn_join(f, sizeof f, mv->field, "bank_deg");
        return scn_fail(p, mv->line, f, "required field missing (or load_factor)");
    }
    if (hb) {
        scn_join(f, sizeof f, mv->field, "bank_deg");
        if (fabs(b) >= 90.0) {
            return scn_fail(p, scn_map_value_line(mv, "bank_deg"), f,
                            "bank of %g deg: must be less than 90 deg", b);
        }
        if (!(b > 0.0)) {
            return scn_fail(p, scn_map_value_line(mv, "bank_deg"), f,
                            "must be > 0 (the direction comes from the heading change)");
        }
        TRY(scn_convert_key(p, mv, "bank_deg", b, SIM_DEG, "deg", "rad", &m->bank_rad));
    } else {
        scn_join(f, sizeof f, mv->field, "load_factor");
        if (!(n > 1.0) || n > LOAD_MAX_G) {
            return scn_fail(p, scn_map_value_line(mv, "load_factor"), f,
                            "a level turn needs a load factor in (1, %g] g (got %g)", LOAD_MAX_G,
                            n);
        }
        TRY(scn_derived(p, scn_map_value_line(mv, "load_factor"), f, acos(1.0 / n), 1, &m->bank_rad,
                        "the bank acos(1 / load_factor)"));
    }
    return SCN_OK;
}

static int get_direction(pctx *p, const mapview *mv, const char *key, int allow_shortest,
                         int *dir)
{
    static const char *const words[] = {"right", "left", "shortest"};
    char f[FIELD_MAX];
    yaml_node_t *n = scn_map_find(mv, key);
    int w = 0;
    if (n == NULL) {
        return SCN_OK;
    }
    scn_join(f, sizeof f, mv->field, key);
    TRY(scn_node_word(p, n, f, words, allow_shortest ? 3u : 2u, &w));
    *dir = (w == 0) ? 1 : (w == 1 ? -1 : 0);
    return SCN_OK;
}

/* One maneuver being read: its keys (checked against its type) and field. */
typedef struct man_entry {
    pctx *p;
    mapview mv;
    yaml_node_t *node;
    char field[FIELD_MAX];
    int hd, hu;                 /* duration_s, until_t_s given */
} man_entry;

/* The keys every maneuver type takes. */
static int man_common(man_entry *e, sim_maneuver *m)
{
    pctx *p = e->p;
    const mapview *mv = &e->mv;
    char f[FIELD_MAX];
    double v = 0.0;
    int hmin = 0, hmax = 0;
    TRY(scn_get_range(p, mv, "duration_s", 0, 0.0, 1, 86400.0, 0, &m->duration_s, &e->hd));
    TRY(scn_get_range(p, mv, "until_t_s", 0, 0.0, 1, 86400.0, 0, &m->until_t_s, &e->hu));
    if (e->hd && e->hu) {
        scn_join(f, sizeof f, e->field, "until_t_s");
        return scn_fail(p, scn_map_value_line(mv, "until_t_s"), f,
                        "give duration_s or until_t_s, not both");
    }
    TRY(scn_get_num(p, mv, "altitude_ft", 0, &v, &m->has_alt));
    if (m->has_alt) {
        scn_join(f, sizeof f, e->field, "altitude_ft");
        if (v < ALT_MIN_FT) {
            return scn_fail(p, scn_map_value_line(mv, "altitude_ft"), f,
                            "altitude %g ft is below -1000 ft", v);
        }
        if (v > ALT_MAX_FT) {
            return scn_fail(p, scn_map_value_line(mv, "altitude_ft"), f,
                            "must be <= %g (got %g)", ALT_MAX_FT, v);
        }
        m->alt_ft = v;
    }
    TRY(scn_get_range(p, mv, "max_fpa_deg", 0, 0.0, 1, FPA_MAX_DEG, 0, &v, &m->has_max_fpa));
    if (m->has_max_fpa) {
        TRY(scn_convert_key(p, mv, "max_fpa_deg", v, SIM_DEG, "deg", "rad", &m->max_fpa_rad));
    }
    TRY(scn_get_range(p, mv, "speed_fps", 0, SPEED_MIN_FPS, 0, SPEED_MAX_FPS, 0, &m->speed_fps,
                      &m->has_speed));
    TRY(scn_get_range(p, mv, "accel_fps2", 0, 0.0, 1, 200.0, 0, &m->accel_fps2,
                      &m->has_accel));
    m->n_min = 0.0;
    m->n_max = 0.0;
    TRY(scn_get_range(p, mv, "n_min", 0, LOAD_MIN_G, 0, 1.0, 1, &m->n_min, &hmin));
    TRY(scn_get_range(p, mv, "n_max", 0, 1.0, 1, LOAD_MAX_G, 0, &m->n_max, &hmax));
    m->has_n_limits = (hmin ? 1 : 0) | (hmax ? 2 : 0);
    return SCN_OK;
}

static int man_straight(man_entry *e, sim_maneuver *m)
{
    char f[FIELD_MAX];
    (void)m;
    if (!e->hd && !e->hu) {
        scn_join(f, sizeof f, e->field, "duration_s");
        return scn_fail(e->p, scn_node_line(e->node), f,
                        "required field missing (a straight leg needs duration_s or until_t_s)");
    }
    return SCN_OK;
}

static int man_speed_change(man_entry *e, sim_maneuver *m)
{
    char f[FIELD_MAX];
    if (!m->has_speed) {
        scn_join(f, sizeof f, e->field, "speed_fps");
        return scn_fail(e->p, scn_node_line(e->node), f, "required field missing");
    }
    return SCN_OK;
}

static int man_turn(man_entry *e, sim_maneuver *m)
{
    pctx *p = e->p;
    const mapview *mv = &e->mv;
    char f[FIELD_MAX];
    double v = 0.0;
    TRY(scn_get_range(p, mv, "heading_change_deg", 0, -3600.0, 0, 3600.0, 0, &v,
                      &m->has_heading_change));
    if (m->has_heading_change) {
        if (v == 0.0) {
            scn_join(f, sizeof f, e->field, "heading_change_deg");
            return scn_fail(p, scn_map_value_line(mv, "heading_change_deg"), f,
                            "must not be 0");
        }
        TRY(scn_convert_key(p, mv, "heading_change_deg", v, SIM_DEG, "deg", "rad",
                            &m->heading_change_rad));
    }
    TRY(scn_get_range(p, mv, "heading_deg", 0, 0.0, 0, 360.0, 1, &v, &m->has_heading));
    if (m->has_heading) {
        TRY(scn_convert_key(p, mv, "heading_deg", v, SIM_DEG, "deg", "rad", &m->heading_rad));
    }
    if (m->has_heading && m->has_heading_change) {
        scn_join(f, sizeof f, e->field, "heading_deg");
        return scn_fail(p, scn_map_value_line(mv, "heading_deg"), f,
                        "give heading_change_deg or heading_deg, not both");
    }
    if (!m->has_heading && !m->has_heading_change) {
        scn_join(f, sizeof f, e->field, "heading_change_deg");
        return scn_fail(p, scn_node_line(e->node), f, "required field missing (or heading_deg)");
    }
    if (scn_map_find(mv, "direction") != NULL && !m->has_heading) {
        scn_join(f, sizeof f, e->field, "direction");
        return scn_fail(p, scn_map_value_line(mv, "direction"), f,
                        "only with heading_deg (heading_change_deg carries its sign)");
    }
    m->direction = 0;
    TRY(get_direction(p, mv, "direction", 1, &m->direction));
    return get_bank(p, mv, m);
}

static int man_pull(man_entry *e, sim_maneuver *m)
{
    pctx *p = e->p;
    const mapview *mv = &e->mv;
    char f[FIELD_MAX];
    double v = 0.0;
    TRY(scn_get_range(p, mv, "load_factor", 1, LOAD_MIN_G, 0, LOAD_MAX_G, 0, &m->load_factor,
                      NULL));
    if (m->load_factor == 1.0) {
        scn_join(f, sizeof f, e->field, "load_factor");
        return scn_fail(p, scn_map_value_line(mv, "load_factor"), f,
                        "must differ from 1 g (> 1 pull-up, < 1 push-over)");
    }
    TRY(scn_get_range(p, mv, "fpa_deg", 1, -FPA_MAX_DEG, 0, FPA_MAX_DEG, 0, &v, NULL));
    return scn_convert_key(p, mv, "fpa_deg", v, SIM_DEG, "deg", "rad", &m->fpa_rad);
}

static int man_climb_dive(man_entry *e, sim_maneuver *m)
{
    pctx *p = e->p;
    const mapview *mv = &e->mv;
    char f[FIELD_MAX];
    double v = 0.0;
    TRY(scn_get_range(p, mv, "fpa_deg", 1, -FPA_MAX_DEG, 0, FPA_MAX_DEG, 0, &v, NULL));
    scn_join(f, sizeof f, e->field, "fpa_deg");
    if (m->kind == MAN_CLIMB && !(v > 0.0)) {
        return scn_fail(p, scn_map_value_line(mv, "fpa_deg"), f,
                        "a climb needs fpa_deg > 0 (got %g)", v);
    }
    if (m->kind == MAN_DIVE && !(v < 0.0)) {
        return scn_fail(p, scn_map_value_line(mv, "fpa_deg"), f,
                        "a dive needs fpa_deg < 0 (got %g)", v);
    }
    TRY(scn_convert_key(p, mv, "fpa_deg", v, SIM_DEG, "deg", "rad", &m->fpa_rad));
    if (!m->has_alt) {
        scn_join(f, sizeof f, e->field, "altitude_ft");
        return scn_fail(p, scn_node_line(e->node), f, "required field missing");
    }
    if (m->has_max_fpa) {
        scn_join(f, sizeof f, e->field, "max_fpa_deg");
        return scn_fail(p, scn_map_value_line(mv, "max_fpa_deg"), f,
                        "not with climb/dive (fpa_deg is the limit)");
    }
    return SCN_OK;
}

static int man_zigzag(man_entry *e, sim_maneuver *m)
{
    pctx *p = e->p;
    const mapview *mv = &e->mv;
    double v = 0.0;
    TRY(scn_get_range(p, mv, "amplitude_deg", 1, 0.0, 1, 180.0, 1, &v, NULL));
    TRY(scn_convert_key(p, mv, "amplitude_deg", v, SIM_DEG, "deg", "rad", &m->amplitude_rad));
    TRY(scn_get_int(p, mv, "swings", 1, 1, 1000, &m->swings));
    m->direction = 1;
    TRY(get_direction(p, mv, "first", 0, &m->direction));
    return get_bank(p, mv, m);
}

static int man_figure_eight(man_entry *e, sim_maneuver *m)
{
    m->direction = 1;
    TRY(get_direction(e->p, &e->mv, "first", 0, &m->direction));
    return get_bank(e->p, &e->mv, m);
}

#define COMMON "type", "duration_s", "until_t_s", "altitude_ft", "max_fpa_deg", "speed_fps", \
               "accel_fps2", "n_min", "n_max"
static const char *const k_straight[] = {COMMON, NULL};
static const char *const k_speed[] = {COMMON, NULL};
static const char *const k_turn[] = {COMMON, "heading_change_deg", "heading_deg", "direction",
                                     "bank_deg", "load_factor", NULL};
static const char *const k_pull[] = {COMMON, "load_factor", "fpa_deg", NULL};
static const char *const k_climb[] = {COMMON, "fpa_deg", NULL};
static const char *const k_zig[] = {COMMON, "amplitude_deg", "swings", "bank_deg",
                                    "load_factor", "first", NULL};
static const char *const k_fig8[] = {COMMON, "bank_deg", "load_factor", "first", NULL};
#undef COMMON

/* The maneuver types in sim_maneuver_kind order: name, keys, parser. */
static const struct man_type {
    const char *name;
    const char *const *keys;
    int (*parse)(man_entry *e, sim_maneuver *m);
} MAN_TYPES[] = {
    {"straight", k_straight, man_straight},     {"speed_change", k_speed, man_speed_change},
    {"turn", k_turn, man_turn},                 {"pull", k_pull, man_pull},
    {"climb", k_climb, man_climb_dive},         {"dive", k_climb, man_climb_dive},
    {"zigzag", k_zig, man_zigzag},              {"figure_eight", k_fig8, man_figure_eight},
};
#define N_MAN_TYPES (sizeof MAN_TYPES / sizeof MAN_TYPES[0])
/* one entry per sim_maneuver_kind (a negative size fails the build) */
typedef char scn_man_types_cover_the_enum[N_MAN_TYPES == (size_t)MAN_FIGURE_EIGHT + 1u ? 1 : -1];

const char *scenario_maneuver_name(sim_maneuver_kind kind)
{
    return ((int)kind >= 0 && (size_t)kind < N_MAN_TYPES) ? MAN_TYPES[kind].name : NULL;
}

static int parse_maneuver(pctx *p, yaml_node_t *node, size_t idx, sim_maneuver *m)
{
    const char *kinds[N_MAN_TYPES];
    char f[FIELD_MAX];
    man_entry e;
    yaml_node_t *tn;
    size_t i;
    int kind = 0;
    memset(&e, 0, sizeof e);
    e.p = p;
    e.node = node;
    (void)snprintf(e.field, sizeof e.field, "maneuvers[%lu]", (unsigned long)idx);
    memset(m, 0, sizeof *m);
    m->line = scn_node_line(node);
    if (node->type != YAML_MAPPING_NODE) {
        return scn_fail(p, scn_node_line(node), e.field, "expected a mapping with a 'type'");
    }
    /* Read the type first, then check the keys against it. */
    TRY(scn_map_open(p, node, e.field, NULL, &e.mv));
    tn = scn_map_find(&e.mv, "type");
    scn_join(f, sizeof f, e.field, "type");
    if (tn == NULL) {
        return scn_fail(p, scn_node_line(node), f, "required field missing");
    }
    for (i = 0; i < N_MAN_TYPES; ++i) {
        kinds[i] = MAN_TYPES[i].name;
    }
    TRY(scn_node_word(p, tn, f, kinds, N_MAN_TYPES, &kind));
    m->kind = (sim_maneuver_kind)kind;
    TRY(scn_map_open(p, node, e.field, MAN_TYPES[kind].keys, &e.mv));
    TRY(man_common(&e, m));
    return MAN_TYPES[kind].parse(&e, m);
}

int scn_parse_maneuvers(pctx *p, const mapview *top, sim_scenario *sc)
{
    yaml_node_t *n;
    yaml_node_item_t *it;
    size_t i = 0;
    TRY(scn_get_sub(p, top, "maneuvers", 1, &n));
    sc->line_maneuvers = scn_node_line(n);
    if (n->type != YAML_SEQUENCE_NODE) {
        return scn_fail(p, scn_node_line(n), "maneuvers", "expected a list of maneuvers");
    }
    for (it = n->data.sequence.items.start; it < n->data.sequence.items.top; ++it, ++i) {
        yaml_node_t *mn = yaml_document_get_node(p->doc, *it);
        if (i >= SIM_MAX_MANEUVERS) {
            return scn_fail(p, scn_node_line(mn), "maneuvers", "more than %d maneuvers",
                            SIM_MAX_MANEUVERS);
        }
        TRY(parse_maneuver(p, mn, i, &sc->maneuvers[i]));
    }
    sc->n_maneuvers = i;
    return SCN_OK;
}
