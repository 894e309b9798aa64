/*
 * test_scenario_sets.c -- scenario_load_with (host_sim/scenario.h): overrides
 * "KEY=VALUE" give the struct the file edited by hand to that value gives
 * (a mapping's scalar, a list item's field, a flow mapping's key, a table
 * entry, a key the file does not have, a mapping it does not have); later
 * sets of the same key win; every malformed set and every path that does not
 * resolve is refused with "--set 'KEY=VALUE': why" and the output untouched;
 * a schema fault at a set node carries " (set by --set KEY=VALUE)"; a set
 * through a node YAML aliases share is refused naming the anchor; a root
 * that is not a mapping is named "the document root"; the argument checks.  Edited copies of the default scenarios are written under
 * SCN_WORK_DIR (the build tree).
 */
#define _POSIX_C_SOURCE 200809L

#include "unity.h"

#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

#include "scenario.h"
#include "sim_types.h"

#define MISSION IGI_SOURCE_DIR "/tools/scenarios/f4_mission.yaml"
#define MISSION_RANDOM IGI_SOURCE_DIR "/tools/scenarios/f4_mission_random.yaml"
#define NON_NUMERIC IGI_SOURCE_DIR "/tests/scenario/data/non_numeric.yaml"

static sim_scenario sc_a, sc_b, sc_pattern;
static char err[1024];

void setUp(void)
{
    err[0] = '\0';
}

void tearDown(void)
{
}

/* Load path with the sets, expecting success. */
static void load_with_ok(const char *path, const char *const *sets, size_t n, sim_scenario *sc)
{
    int rc = scenario_load_with(path, sets, n, sc, err, sizeof err);
    TEST_ASSERT_EQUAL_INT_MESSAGE(SCN_OK, rc, err);
}

/* Load path with the sets expecting rc and exactly the message want; the
 * output must be untouched. */
static void expect_refused(const char *path, const char *const *sets, size_t n, int rc_want,
                           const char *want)
{
    int rc;
    memset(&sc_a, 0xA5, sizeof sc_a);
    memcpy(&sc_pattern, &sc_a, sizeof sc_a);
    rc = scenario_load_with(path, sets, n, &sc_a, err, sizeof err);
    TEST_ASSERT_EQUAL_INT_MESSAGE(rc_want, rc, err);
    TEST_ASSERT_EQUAL_STRING(want, err);
    TEST_ASSERT_EQUAL_MEMORY_MESSAGE(&sc_pattern, &sc_a, sizeof sc_a,
                                     "output struct modified on error");
}

/* The same for one set on the report's scenario, message "--set 'SET': why". */
static void expect_set_refused(const char *set, const char *why)
{
    char want[700];
    (void)snprintf(want, sizeof want, "--set '%s': %s", set, why);
    expect_refused(MISSION, &set, 1, SCN_ERR_INVALID, want);
}

#define TEXT_MAX 65536

/* Write SCN_WORK_DIR/name: the file src with its one line that starts with
 * old_start replaced by new_line (the path in path).  Returns that line. */
static int write_edited(const char *src, const char *name, const char *old_start,
                        const char *new_line, char *path, size_t pathlen)
{
    static char text[TEXT_MAX];
    FILE *fp;
    size_t n;
    char *p, *hit = NULL, *eol;
    int line = 1, hit_line = 0;
    fp = fopen(src, "r");
    TEST_ASSERT_NOT_NULL(fp);
    n = fread(text, 1, sizeof text - 1, fp);
    (void)fclose(fp);
    TEST_ASSERT_TRUE_MESSAGE(n < sizeof text - 1, "scenario larger than the buffer");
    text[n] = '\0';
    for (p = text; *p != '\0'; ++line) {
        eol = strchr(p, '\n');
        if (strncmp(p, old_start, strlen(old_start)) == 0) {
            TEST_ASSERT_NULL_MESSAGE(hit, "the edited line is not unique");
            hit = p;
            hit_line = line;
        }
        if (eol == NULL) {
            break;
        }
        p = eol + 1;
    }
    TEST_ASSERT_NOT_NULL_MESSAGE(hit, old_start);
    (void)mkdir(SCN_WORK_DIR, 0777);
    TEST_ASSERT_TRUE(snprintf(path, pathlen, "%s/%s", SCN_WORK_DIR, name) < (int)pathlen);
    fp = fopen(path, "w");
    TEST_ASSERT_NOT_NULL_MESSAGE(fp, path);
    eol = strchr(hit, '\n');
    (void)fwrite(text, 1, (size_t)(hit - text), fp);
    (void)fprintf(fp, "%s\n", new_line);
    if (eol != NULL) {
        (void)fputs(eol + 1, fp);
    }
    TEST_ASSERT_EQUAL_INT(0, fclose(fp));
    return hit_line;
}

/* The 1-based line of src that starts with start (unique). */
static int line_of(const char *src, const char *start)
{
    char path[600];
    return write_edited(src, "line_of.yaml", start, start, path, sizeof path);
}

/* sc_a (from the sets) and the edited file's struct sc_b are the same but
 * for the path they came from. */
static void expect_same_as_edited(const char *edited_path)
{
    load_with_ok(edited_path, NULL, 0, &sc_b);
    memcpy(sc_b.path, sc_a.path, sizeof sc_b.path);
    TEST_ASSERT_EQUAL_MEMORY_MESSAGE(&sc_b, &sc_a, sizeof sc_a,
                                     "the set and the edited file differ");
}

/* ---- What a set does ----------------------------------------------------- */

static void test_no_sets_is_scenario_load(void)
{
    const char *const none[1] = {NULL};
    TEST_ASSERT_EQUAL_INT(SCN_OK, scenario_load(MISSION, &sc_b, err, sizeof err));
    load_with_ok(MISSION, NULL, 0, &sc_a);
    TEST_ASSERT_EQUAL_MEMORY(&sc_b, &sc_a, sizeof sc_a);
    load_with_ok(MISSION, none, 0, &sc_a);   /* n_sets 0: the array is not read */
    TEST_ASSERT_EQUAL_MEMORY(&sc_b, &sc_a, sizeof sc_a);
}

static void test_set_replaces_a_mapping_scalar_as_the_edited_file(void)
{
    const char *const set[] = {"gps.sigma_pr_ft=31.5"};
    char path[600];
    load_with_ok(MISSION, set, 1, &sc_a);
    TEST_ASSERT_EQUAL_DOUBLE(31.5, sc_a.sigma_pr_ft);
    (void)write_edited(MISSION, "sigma_pr.yaml", "  sigma_pr_ft:", "  sigma_pr_ft: 31.5", path,
                       sizeof path);
    expect_same_as_edited(path);
}

static void test_set_indexes_a_list_item(void)
{
    const char *const set[] = {"jamming[0].start_s=600", "maneuvers[1].bank_deg=60"};
    char path[600];
    load_with_ok(MISSION, set, 2, &sc_a);
    TEST_ASSERT_EQUAL_DOUBLE(600.0, sc_a.jam[0].start_s);
    TEST_ASSERT_EQUAL_DOUBLE(1110.0, sc_a.jam[0].end_s);
    TEST_ASSERT_EQUAL_INT(MAN_FIGURE_EIGHT, sc_a.maneuvers[1].kind);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 60.0 * SIM_DEG, sc_a.maneuvers[1].bank_rad);
    (void)write_edited(MISSION, "jam600.yaml", "  - {start_s: 685,",
                       "  - {start_s: 600, end_s: 1110}", path, sizeof path);
    TEST_ASSERT_EQUAL_INT(SCN_OK, scenario_load(path, &sc_b, err, sizeof err));
    TEST_ASSERT_EQUAL_DOUBLE(600.0, sc_b.jam[0].start_s);
    TEST_ASSERT_EQUAL_INT(sc_b.jam[0].line, sc_a.jam[0].line);
}

/* A key of a flow mapping ({model: ..., sigma_ft: 500, ...}), and keys the
 * entry does not have: the recipe that fixes the random scenario's e_po. */
static void test_set_changes_and_adds_keys_of_a_flow_mapping(void)
{
    const char *const set[] = {"error_sources.e_po.sigma_ft=250",
                               "error_sources.e_po.draw=false",
                               "error_sources.e_po.x0_ft=300"};
    char path[600];
    load_with_ok(MISSION_RANDOM, set, 3, &sc_a);
    TEST_ASSERT_EQUAL_DOUBLE(250.0, sc_a.sources[TS_EPO].sigma);
    TEST_ASSERT_EQUAL_INT(0, sc_a.sources[TS_EPO].draw_x0);
    TEST_ASSERT_EQUAL_DOUBLE(300.0, sc_a.sources[TS_EPO].x0);
    (void)write_edited(MISSION_RANDOM, "epo_fixed.yaml", "  e_po:",
                       "  e_po:   {model: markov_dist, draw: false, sigma_ft: 250, "
                       "corr_dist_nmi: 250, x0_ft: 300}",
                       path, sizeof path);
    expect_same_as_edited(path);
}

/* An item of a list inside a flow mapping: e_po's prescribed table. */
static void test_set_reaches_a_table_entry(void)
{
    const char *const set[] = {"error_sources.e_po.table_ft[0][1]=123.5"};
    TEST_ASSERT_EQUAL_INT(SCN_OK, scenario_load(MISSION, &sc_b, err, sizeof err));
    load_with_ok(MISSION, set, 1, &sc_a);
    TEST_ASSERT_EQUAL_DOUBLE(123.5, sc_a.sources[TS_EPO].table_val[0]);
    TEST_ASSERT_EQUAL_DOUBLE(sc_b.sources[TS_EPO].table_val[1], sc_a.sources[TS_EPO].table_val[1]);
    TEST_ASSERT_EQUAL_DOUBLE(sc_b.sources[TS_EPO].table_t_s[0], sc_a.sources[TS_EPO].table_t_s[0]);
}

/* A mapping the file does not have is added on the way to the key. */
static void test_set_adds_missing_mappings(void)
{
    const char *const set[] = {"filter.design_c.scale_factor=random_constant",
                               "statistics.pre_jamming_start_s=50"};
    TEST_ASSERT_EQUAL_INT(SCN_OK, scenario_load(MISSION, &sc_b, err, sizeof err));
    TEST_ASSERT_EQUAL_INT(IGI_ALT_C_RANDOM_WALK, sc_b.alt_c_model);
    TEST_ASSERT_EQUAL_DOUBLE(100.0, sc_b.stats.pre_jam_start_s);
    load_with_ok(MISSION, set, 2, &sc_a);
    TEST_ASSERT_EQUAL_INT(IGI_ALT_C_RANDOM_CONSTANT, sc_a.alt_c_model);
    TEST_ASSERT_EQUAL_DOUBLE(50.0, sc_a.stats.pre_jam_start_s);
    TEST_ASSERT_EQUAL_DOUBLE(400.0, sc_a.stats.alt_min_after_s);
}

static void test_later_set_of_the_same_key_wins(void)
{
    const char *const set[] = {"gps.sigma_pr_ft=30", "random.seed=5", "gps.sigma_pr_ft=40",
                               "error_sources.e_po.x0_ft=1", "error_sources.e_po.x0_ft=2"};
    const char *const rnd[] = {"error_sources.e_po.draw=false", "error_sources.e_po.x0_ft=1",
                               "error_sources.e_po.x0_ft=2"};
    load_with_ok(MISSION, set, 2, &sc_a);
    TEST_ASSERT_EQUAL_DOUBLE(30.0, sc_a.sigma_pr_ft);
    load_with_ok(MISSION, set, 3, &sc_a);
    TEST_ASSERT_EQUAL_DOUBLE(40.0, sc_a.sigma_pr_ft);
    TEST_ASSERT_TRUE(sc_a.seed == 5u);
    load_with_ok(MISSION_RANDOM, rnd, 3, &sc_a);   /* an added key set twice */
    TEST_ASSERT_EQUAL_DOUBLE(2.0, sc_a.sources[TS_EPO].x0);
}

/* An initial value, an x0 rule and a draw flag are scalars like any other;
 * the schema judges the result (a set cannot remove a key: undrawing a
 * source needs its x0 set too). */
static void test_set_changes_initial_values_rules_and_draws(void)
{
    const char *const hsf[] = {"error_sources.e_hsf.x0=0.05"};
    const char *const rule[] = {"error_sources.dh.x0=eq_2_15"};
    const char *const undraw[] = {"error_sources.e_hsf.draw=false"};
    double x0_a[TS_COUNT], x0_b[TS_COUNT];
    char want[900];
    int line = line_of(MISSION, "  dh:");
    TEST_ASSERT_EQUAL_INT(SCN_OK, scenario_load(MISSION, &sc_b, err, sizeof err));
    load_with_ok(MISSION, hsf, 1, &sc_a);
    TEST_ASSERT_EQUAL_DOUBLE(0.05, sc_a.sources[TS_EHSF].x0);
    TEST_ASSERT_EQUAL_INT(SCN_OK, scenario_initial_state(&sc_a, NULL, x0_a));
    TEST_ASSERT_EQUAL_INT(SCN_OK, scenario_initial_state(&sc_b, NULL, x0_b));
    /* Eq. 2-17: dh(0) grows by (0.05 - 0.03) h0 */
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 0.02 * sc_a.alt0_ft, x0_a[TS_DH] - x0_b[TS_DH]);
    (void)snprintf(want, sizeof want,
                   "%s:%d: field 'error_sources.dh.x0': eq_2_15 does not apply to dh (set by "
                   "--set error_sources.dh.x0=eq_2_15)",
                   MISSION, line);
    expect_refused(MISSION, rule, 1, SCN_ERR_INVALID, want);
    memset(&sc_a, 0, sizeof sc_a);
    TEST_ASSERT_EQUAL_INT(SCN_ERR_INVALID,
                          scenario_load_with(MISSION_RANDOM, undraw, 1, &sc_a, err, sizeof err));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, "field 'error_sources.e_hsf.x0': required field "
                                             "missing (give x0, x0_ppm, draw: true"),
                                 err);
}

/* ---- Refused sets ----------------------------------------------------------- */

static void test_malformed_sets_are_refused(void)
{
    expect_set_refused("gps.sigma_pr_ft", "no '=' (expected KEY=VALUE)");
    expect_set_refused("=5", "empty key");
    expect_set_refused("gps..sigma_pr_ft=5", "empty name in the key");
    expect_set_refused("gps.=5", "empty name in the key");
    expect_set_refused(".gps=5", "empty name in the key");
    expect_set_refused("gps.[0]=5", "empty name in the key");
    expect_set_refused("gps.sigma pr=5",
                       "character ' ' in the key (names are letters, digits and '_', joined "
                       "by '.', with [i] for list items)");
    expect_set_refused("gps-x=5",
                       "character '-' in the key (names are letters, digits and '_', joined "
                       "by '.', with [i] for list items)");
    expect_set_refused("gps\tx=5",
                       "byte 0x09 in the key (names are letters, digits and '_', joined "
                       "by '.', with [i] for list items)");
    expect_set_refused("jamming[0]x=5",
                       "character 'x' in the key (names are letters, digits and '_', joined "
                       "by '.', with [i] for list items)");
    expect_set_refused("[0].start_s=5", "the key starts with an index ('[0].start_s')");
}

static void test_bad_indexes_are_refused(void)
{
    static const char *const bad[][2] = {
        {"jamming[x].start_s=5", "[x].start_s"}, {"jamming[].start_s=5", "[].start_s"},
        {"jamming[-1].start_s=5", "[-1].start_s"}, {"jamming[0=5", "[0"},
        {"jamming[1000000].start_s=5", "[1000000].start_s"}};
    size_t i;
    for (i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        char why[300];
        (void)snprintf(why, sizeof why,
                       "bad index at '%s' (expected [0], [1], ... up to [999999], after a name)",
                       bad[i][1]);
        expect_set_refused(bad[i][0], why);
    }
}

static void test_key_too_long_or_too_deep_is_refused(void)
{
    char set[400], want[600];
    const char *p = set;
    memset(set, 'a', 200);
    memcpy(set + 200, "=1", 3);
    (void)snprintf(want, sizeof want, "--set '%s': the key is longer than 159 characters", set);
    expect_refused(MISSION, &p, 1, SCN_ERR_INVALID, want);
    expect_set_refused("a.b.c.d.e.f.g.h.i.j.k.l.m.n.o.p.q=1",
                       "more than 16 names and indexes in the key");
}

static void test_value_that_is_not_a_plain_scalar_is_refused(void)
{
    static const char *const bad[] = {
        "gps.sigma_pr_ft='20'", "gps.sigma_pr_ft=\"20\"", "gps.sigma_pr_ft=20 # twenty",
        "gps.sigma_pr_ft=[20]", "gps.sigma_pr_ft={a: 1}", "gps.sigma_pr_ft=a: 1",
        "gps.sigma_pr_ft=20\n30", "gps.sigma_pr_ft= 20", "gps.sigma_pr_ft=&x 20",
        "gps.sigma_pr_ft=!!float 20", "gps.sigma_pr_ft=*x", "gps.sigma_pr_ft=- 20",
        "gps.sigma_pr_ft=---", "gps.sigma_pr_ft=|"};
    size_t i;
    for (i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        int rc;
        memset(&sc_a, 0xA5, sizeof sc_a);
        memcpy(&sc_pattern, &sc_a, sizeof sc_a);
        rc = scenario_load_with(MISSION, &bad[i], 1, &sc_a, err, sizeof err);
        TEST_ASSERT_EQUAL_INT_MESSAGE(SCN_ERR_INVALID, rc, bad[i]);
        TEST_ASSERT_EQUAL_INT_MESSAGE(0, strncmp(err, "--set '", 7), err);
        TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, "': VALUE is not a plain YAML scalar"), err);
        TEST_ASSERT_EQUAL_MEMORY(&sc_pattern, &sc_a, sizeof sc_a);
    }
}

static void test_paths_that_do_not_resolve_are_refused(void)
{
    expect_set_refused("start.alt_ft.x=1", "'start.alt_ft' is a scalar: no path leads through it");
    expect_set_refused("jamming.start_s=1", "'jamming' is a list: give an index, e.g. 'jamming[0]'");
    expect_set_refused("gps[0]=1", "'gps' is a mapping, not a list: no item [0]");
    expect_set_refused("jamming[1].start_s=1",
                       "'jamming[1]': index out of range ('jamming' has 1 item)");
    expect_set_refused("maneuvers[40].type=turn",
                       "'maneuvers[40]': index out of range ('maneuvers' has 17 items)");
    expect_set_refused("gps.extra[0]=1",
                       "'gps.extra' is not in the file (--set adds keys and mappings, not lists)");
}

static void test_a_mapping_or_list_as_target_is_refused(void)
{
    expect_set_refused("gps=1", "'gps' is a mapping, not a scalar (set its fields one by one)");
    expect_set_refused("jamming=", "'jamming' is a list, not a scalar (set its fields one by one)");
    expect_set_refused("error_sources.e_po.table_ft[0]=1",
                       "'error_sources.e_po.table_ft[0]' is a list, not a scalar (set its "
                       "fields one by one)");
}

/* Every set's form is checked before the file is opened. */
static void test_malformed_set_is_refused_before_the_file_is_read(void)
{
    const char *const set[] = {"gps.sigma_pr_ft=20", "nokey"};
    expect_refused(IGI_SOURCE_DIR "/no/such/file.yaml", set, 2, SCN_ERR_INVALID,
                   "--set 'nokey': no '=' (expected KEY=VALUE)");
}

/* ---- The schema's messages at a set node ---------------------------------- */

static void test_bad_value_gets_the_schema_message_and_the_set(void)
{
    const char *const set[] = {"gps.sigma_pr_ft=-5"};
    const char *const empty[] = {"gps.sigma_pr_ft="};
    const char *const seq[] = {"jamming[0].end_s=2000"};
    char want[900];
    int line = line_of(MISSION, "  sigma_pr_ft:");
    int jam = line_of(MISSION, "  - {start_s: 685,");
    (void)snprintf(want, sizeof want,
                   "%s:%d: field 'gps.sigma_pr_ft': must be > 0 (got -5) (set by --set "
                   "gps.sigma_pr_ft=-5)",
                   MISSION, line);
    expect_refused(MISSION, set, 1, SCN_ERR_INVALID, want);
    (void)snprintf(want, sizeof want,
                   "%s:%d: field 'gps.sigma_pr_ft': no value given (expected a number) (set by "
                   "--set gps.sigma_pr_ft=)",
                   MISSION, line);
    expect_refused(MISSION, empty, 1, SCN_ERR_INVALID, want);
    (void)snprintf(want, sizeof want,
                   "%s:%d: field 'jamming[0].end_s': window [685, 2000] s lies outside the "
                   "mission [0, 1500] s (set by --set jamming[0].end_s=2000)",
                   MISSION, jam);
    expect_refused(MISSION, seq, 1, SCN_ERR_INVALID, want);
}

/* An added key the schema does not know is reported at its mapping's line
 * (a block mapping starts at its first key). */
static void test_unknown_added_key_is_reported_at_its_mapping(void)
{
    const char *const set[] = {"gps.sigma_pr=5"};
    const char *const top[] = {"gsp.sigma_pr_ft=5"};
    int line = line_of(MISSION, "  sigma_pr_ft:");
    char want[900];
    (void)snprintf(want, sizeof want,
                   "%s:%d: field 'gps.sigma_pr': unknown key (expected one of: sigma_pr_ft, "
                   "sigma_prr_fps, measurement_interval_s, reselection_interval_s, "
                   "elevation_mask_deg, constellation) (set by --set gps.sigma_pr=5)",
                   MISSION, line);
    expect_refused(MISSION, set, 1, SCN_ERR_INVALID, want);
    memset(&sc_a, 0, sizeof sc_a);
    TEST_ASSERT_EQUAL_INT(SCN_ERR_INVALID,
                          scenario_load_with(MISSION, top, 1, &sc_a, err, sizeof err));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, ": field 'gsp': unknown key (expected one of: "), err);
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, ") (set by --set gsp.sigma_pr_ft=5)"), err);
}

/* A fault the sets did not write has no "(set by": the file's own. */
static void test_fault_elsewhere_names_no_set(void)
{
    const char *const set[] = {"gps.sigma_pr_ft=30"};
    memset(&sc_a, 0, sizeof sc_a);
    TEST_ASSERT_EQUAL_INT(SCN_ERR_INVALID,
                          scenario_load_with(NON_NUMERIC, set, 1, &sc_a, err, sizeof err));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, "field 'start.alt_ft': expected a number"), err);
    TEST_ASSERT_NULL_MESSAGE(strstr(err, "set by"), err);
}

/* A set of the design-C model word the schema refuses. */
static void test_bad_scale_factor_word_is_refused(void)
{
    const char *const set[] = {"filter.design_c.scale_factor=constant"};
    memset(&sc_a, 0, sizeof sc_a);
    TEST_ASSERT_EQUAL_INT(SCN_ERR_INVALID,
                          scenario_load_with(MISSION, set, 1, &sc_a, err, sizeof err));
    TEST_ASSERT_NOT_NULL_MESSAGE(
        strstr(err, ": field 'filter.design_c.scale_factor': 'constant' is not one of: "
                    "random_walk, random_constant (set by --set "
                    "filter.design_c.scale_factor=constant)"),
        err);
}

/* ---- Arguments ------------------------------------------------------------- */

/* One set on the file at path, expecting "--set 'SET': why". */
static void expect_set_refused_in(const char *path, const char *set, const char *why)
{
    char want[700];
    (void)snprintf(want, sizeof want, "--set '%s': %s", set, why);
    expect_refused(path, &set, 1, SCN_ERR_INVALID, want);
}

/* libyaml gives an anchor and its aliases one node: a set through it would
 * change every place that shares it, so it is refused. */
static void test_set_through_a_yaml_alias_is_refused(void)
{
    const char *const other[] = {"gps.sigma_pr_ft=20"};
    char path[600];
    (void)write_edited(MISSION, "alias_map.yaml", "  - {start_s: 685",
                       "  - &win {start_s: 685, end_s: 1110}\n  - *win", path, sizeof path);
    expect_set_refused_in(path, "jamming[0].start_s=700",
                          "'jamming[0].start_s' goes through a YAML alias (anchor &win shared "
                          "by 2 places); write the value out in the file");
    expect_set_refused_in(path, "jamming[1].end_s=1200",
                          "'jamming[1].end_s' goes through a YAML alias (anchor &win shared by "
                          "2 places); write the value out in the file");
    /* adding a key to the shared mapping would add it to both */
    expect_set_refused_in(path, "jamming[1].note=1",
                          "'jamming[1].note' goes through a YAML alias (anchor &win shared by 2 "
                          "places); write the value out in the file");
    /* a set elsewhere in the same file is applied */
    load_with_ok(path, other, 1, &sc_a);
    TEST_ASSERT_EQUAL_DOUBLE(20.0, sc_a.sigma_pr_ft);
    /* a shared scalar as the target, three places */
    (void)write_edited(MISSION, "alias_scalar.yaml", "  - {start_s: 685",
                       "  - {start_s: &t0 685, end_s: 1110}\n  - {start_s: 1200, end_s: *t0}\n"
                       "  - {start_s: 1300, end_s: *t0}",
                       path, sizeof path);
    expect_set_refused_in(path, "jamming[2].end_s=1400",
                          "'jamming[2].end_s' goes through a YAML alias (anchor &t0 shared by "
                          "3 places); write the value out in the file");
    expect_set_refused_in(path, "jamming[0].start_s=600",
                          "'jamming[0].start_s' goes through a YAML alias (anchor &t0 shared "
                          "by 3 places); write the value out in the file");
}

/* A file whose root is not a mapping: the message names the document root. */
static void test_root_that_is_not_a_mapping_is_named(void)
{
    char path[600];
    FILE *fp;
    (void)mkdir(SCN_WORK_DIR, 0777);
    TEST_ASSERT_TRUE(snprintf(path, sizeof path, "%s/root_scalar.yaml", SCN_WORK_DIR) <
                     (int)sizeof path);
    fp = fopen(path, "w");
    TEST_ASSERT_NOT_NULL(fp);
    (void)fputs("42\n", fp);
    TEST_ASSERT_EQUAL_INT(0, fclose(fp));
    expect_set_refused_in(path, "gps.sigma_pr_ft=20",
                          "the document root is a scalar: no path leads through it");
    fp = fopen(path, "w");
    TEST_ASSERT_NOT_NULL(fp);
    (void)fputs("- 1\n- 2\n", fp);
    TEST_ASSERT_EQUAL_INT(0, fclose(fp));
    expect_set_refused_in(path, "gps.sigma_pr_ft=20",
                          "the document root is a list, not a mapping of fields");
}

static void test_argument_errors(void)
{
    static const char *sets[SCN_MAX_SETS + 1];
    const char *const with_null[] = {"gps.sigma_pr_ft=30", NULL};
    size_t i;
    for (i = 0; i <= SCN_MAX_SETS; ++i) {
        sets[i] = "gps.sigma_pr_ft=30";
    }
    expect_refused(MISSION, NULL, 1, SCN_ERR_ARG, "scenario_load: NULL argument");
    expect_refused(MISSION, with_null, 2, SCN_ERR_ARG, "scenario_load: override 1 is NULL");
    expect_refused(MISSION, sets, SCN_MAX_SETS + 1, SCN_ERR_ARG,
                   "scenario_load: 65 overrides (--set), at most 64");
    expect_refused(NULL, sets, 1, SCN_ERR_ARG, "scenario_load: NULL argument");
    TEST_ASSERT_EQUAL_INT(SCN_ERR_ARG, scenario_load_with(MISSION, sets, 1, NULL, err, sizeof err));
    TEST_ASSERT_EQUAL_INT(SCN_ERR_ARG, scenario_load_with(MISSION, sets, 1, &sc_a, NULL, 10));
    TEST_ASSERT_EQUAL_INT(SCN_ERR_ARG, scenario_load_with(MISSION, sets, 1, &sc_a, err, 0));
    load_with_ok(MISSION, sets, SCN_MAX_SETS, &sc_a);   /* 64: accepted */
    TEST_ASSERT_EQUAL_DOUBLE(30.0, sc_a.sigma_pr_ft);
}

static void test_truncated_set_message_stays_terminated(void)
{
    const char *const set[] = {"gps.sigma_pr_ft"};
    char small[12];
    memset(small, 'x', sizeof small);
    TEST_ASSERT_EQUAL_INT(SCN_ERR_INVALID,
                          scenario_load_with(MISSION, set, 1, &sc_a, small, sizeof small));
    TEST_ASSERT_EQUAL_STRING("--set 'gps.", small);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_no_sets_is_scenario_load);
    RUN_TEST(test_set_replaces_a_mapping_scalar_as_the_edited_file);
    RUN_TEST(test_set_indexes_a_list_item);
    RUN_TEST(test_set_changes_and_adds_keys_of_a_flow_mapping);
    RUN_TEST(test_set_reaches_a_table_entry);
    RUN_TEST(test_set_adds_missing_mappings);
    RUN_TEST(test_later_set_of_the_same_key_wins);
    RUN_TEST(test_set_changes_initial_values_rules_and_draws);
    RUN_TEST(test_malformed_sets_are_refused);
    RUN_TEST(test_bad_indexes_are_refused);
    RUN_TEST(test_key_too_long_or_too_deep_is_refused);
    RUN_TEST(test_value_that_is_not_a_plain_scalar_is_refused);
    RUN_TEST(test_paths_that_do_not_resolve_are_refused);
    RUN_TEST(test_a_mapping_or_list_as_target_is_refused);
    RUN_TEST(test_malformed_set_is_refused_before_the_file_is_read);
    RUN_TEST(test_bad_value_gets_the_schema_message_and_the_set);
    RUN_TEST(test_unknown_added_key_is_reported_at_its_mapping);
    RUN_TEST(test_fault_elsewhere_names_no_set);
    RUN_TEST(test_bad_scale_factor_word_is_refused);
    RUN_TEST(test_set_through_a_yaml_alias_is_refused);
    RUN_TEST(test_root_that_is_not_a_mapping_is_named);
    RUN_TEST(test_argument_errors);
    RUN_TEST(test_truncated_set_message_stays_terminated);
    return UNITY_END();
}
