/*
 * test_scenario.c -- host_sim/scenario.c: the two default scenario files load
 * with the report's values in the report's units; every kind of malformed
 * file is refused with "FILE:LINE: field 'x.y': ..." and leaves the output
 * struct untouched; the Section 2.5 derivations and the table interpolation.
 * Malformed files live in tests/scenario/data; variants of the report's file
 * with one line edited are written under SCN_WORK_DIR (the build tree).
 */
#define _POSIX_C_SOURCE 200809L

#include "unity.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

#include "scenario.h"
#include "sim_types.h"
#include "truth_model.h"

#define DATA IGI_SOURCE_DIR "/tests/scenario/data/"
#define MISSION IGI_SOURCE_DIR "/tools/scenarios/f4_mission.yaml"
#define MISSION_RANDOM IGI_SOURCE_DIR "/tools/scenarios/f4_mission_random.yaml"

static sim_scenario sc_a, sc_b, sc_pattern;
static char err[1024];

void setUp(void)
{
    err[0] = '\0';
}

void tearDown(void)
{
}

/* Load path expecting failure rc at line, naming field, with fragment in
 * the message; the output must be untouched. */
static void expect_error_at(const char *path, int rc_expected, int line, const char *field,
                            const char *fragment)
{
    char prefix[700], head[700];
    size_t lp;
    int rc;
    memset(&sc_a, 0xA5, sizeof sc_a);
    memcpy(&sc_pattern, &sc_a, sizeof sc_a);
    rc = scenario_load(path, &sc_a, err, sizeof err);
    TEST_ASSERT_EQUAL_INT_MESSAGE(rc_expected, rc, err);
    (void)snprintf(prefix, sizeof prefix, "%s:%d: field '%s': ", path, line, field);
    lp = strlen(prefix);
    (void)snprintf(head, sizeof head, "%.*s", (int)lp, err);
    TEST_ASSERT_EQUAL_STRING_MESSAGE(prefix, head, err);
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err + lp, fragment), err);
    TEST_ASSERT_EQUAL_MEMORY_MESSAGE(&sc_pattern, &sc_a, sizeof sc_a,
                                     "output struct modified on error");
}

/* The same for a file under tests/scenario/data. */
static void expect_error(const char *file, int rc_expected, int line, const char *field,
                         const char *fragment)
{
    char path[512];
    (void)snprintf(path, sizeof path, "%s%s", DATA, file);
    expect_error_at(path, rc_expected, line, field, fragment);
}

#define VARIANT_MAX_BYTES 65536

/* Write SCN_WORK_DIR/name: the report's scenario with its one line that
 * starts with old_start replaced by new_line.  Returns that line (1-based). */
static int write_variant(const char *name, const char *old_start, const char *new_line,
                         char *path, size_t pathlen)
{
    static char text[VARIANT_MAX_BYTES];
    FILE *fp;
    size_t n;
    char *p, *hit = NULL, *eol;
    int line = 1, hit_line = 0;
    fp = fopen(MISSION, "r");
    TEST_ASSERT_NOT_NULL(fp);
    n = fread(text, 1, sizeof text - 1, fp);
    (void)fclose(fp);
    TEST_ASSERT_TRUE_MESSAGE(n < sizeof text - 1, "f4_mission.yaml larger than the buffer");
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

/* ---- Bad input: one test per kind of fault ------------------------------ */

static void test_unknown_key_is_refused_with_file_line_field(void)
{
    expect_error("unknown_key.yaml", SCN_ERR_INVALID, 5, "start.altitude_ft",
                 "unknown key (expected one of: lat_deg, lon_deg, alt_ft");
}

static void test_unknown_maneuver_key_is_refused(void)
{
    expect_error("unknown_maneuver_key.yaml", SCN_ERR_INVALID, 14, "maneuvers[0].fpa_deg",
                 "unknown key");
}

static void test_unknown_error_source_is_refused(void)
{
    expect_error("source_unknown.yaml", SCN_ERR_INVALID, 11, "error_sources.XAq",
                 "not a state of Table 2-1");
}

static void test_missing_required_field_is_reported_at_its_mapping(void)
{
    expect_error("missing_field.yaml", SCN_ERR_INVALID, 2, "start.speed_fps",
                 "required field missing");
}

static void test_missing_error_source_is_refused(void)
{
    expect_error("source_missing.yaml", SCN_ERR_INVALID, 10, "error_sources.dlat",
                 "required field missing");
}

static void test_non_numeric_value_is_refused(void)
{
    expect_error("non_numeric.yaml", SCN_ERR_INVALID, 5, "start.alt_ft",
                 "expected a number, got 'high'");
}

static void test_quoted_number_is_refused_as_a_string(void)
{
    expect_error("quoted_number.yaml", SCN_ERR_INVALID, 6, "start.speed_fps",
                 "quoted string '819'");
}

static void test_non_numeric_source_value_is_refused(void)
{
    expect_error("source_non_numeric.yaml", SCN_ERR_INVALID, 11, "error_sources.e_po.x0_ft",
                 "expected a number, got '5oo'");
}

static void test_negative_duration_is_refused(void)
{
    expect_error("negative_duration.yaml", SCN_ERR_INVALID, 10, "duration_s",
                 "must be > 0 (got -5)");
}

static void test_bank_of_90_deg_is_refused(void)
{
    expect_error("bank_90.yaml", SCN_ERR_INVALID, 13, "maneuvers[1].bank_deg",
                 "must be less than 90 deg");
}

static void test_start_altitude_below_minus_1000_ft_is_refused(void)
{
    expect_error("altitude_low_start.yaml", SCN_ERR_INVALID, 5, "start.alt_ft",
                 "below -1000 ft");
}

static void test_maneuver_altitude_below_minus_1000_ft_is_refused(void)
{
    expect_error("altitude_low_maneuver.yaml", SCN_ERR_INVALID, 13, "maneuvers[1].altitude_ft",
                 "below -1000 ft");
}

/* ---- statistics: windows of the mission's statistics -------------------- */

static void load_ok(const char *path, sim_scenario *sc);

/* The report's scenario with "statistics:" + body inserted before its
 * jamming section; returns the line of "statistics:". */
static int stats_variant(const char *name, const char *body, char *path, size_t pathlen)
{
    static char text[1024];
    TEST_ASSERT_TRUE(snprintf(text, sizeof text, "statistics:%s\njamming:", body) <
                     (int)sizeof text);
    return write_variant(name, "jamming:", text, path, pathlen);
}

static void test_statistics_windows_default_to_the_reports(void)
{
    size_t k;
    load_ok(MISSION, &sc_a);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 100.0, sc_a.stats.pre_jam_start_s);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 400.0, sc_a.stats.alt_min_after_s);
    TEST_ASSERT_EQUAL_UINT(5u, (unsigned)sc_a.stats.n_report_times);
    for (k = 0; k < 5u; ++k) {
        /* Table 4-1: 700, 800, ..., 1100 s, exactly */
        TEST_ASSERT_DOUBLE_WITHIN(0.0, 700.0 + 100.0 * (double)k, sc_a.stats.report_times_s[k]);
    }
}

static void test_statistics_section_sets_the_windows(void)
{
    char path[600];
    (void)stats_variant("stats_full.yaml",
                        "\n  pre_jamming_start_s: 150\n  altitude_minimum_after_s: 450.5"
                        "\n  report_times_s: [600, 750.25, 1500]",
                        path, sizeof path);
    load_ok(path, &sc_a);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 150.0, sc_a.stats.pre_jam_start_s);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 450.5, sc_a.stats.alt_min_after_s);
    TEST_ASSERT_EQUAL_UINT(3u, (unsigned)sc_a.stats.n_report_times);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 600.0, sc_a.stats.report_times_s[0]);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 750.25, sc_a.stats.report_times_s[1]);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 1500.0, sc_a.stats.report_times_s[2]);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 0.0, sc_a.stats.report_times_s[3]);
    /* a key left out keeps the report's value; an empty section keeps all */
    (void)stats_variant("stats_times_only.yaml", "\n  report_times_s: [100]", path,
                        sizeof path);
    load_ok(path, &sc_a);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 100.0, sc_a.stats.pre_jam_start_s);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 400.0, sc_a.stats.alt_min_after_s);
    TEST_ASSERT_EQUAL_UINT(1u, (unsigned)sc_a.stats.n_report_times);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 0.0, sc_a.stats.report_times_s[1]);
    (void)stats_variant("stats_empty.yaml", "", path, sizeof path);
    load_ok(path, &sc_a);
    TEST_ASSERT_EQUAL_UINT(5u, (unsigned)sc_a.stats.n_report_times);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 1100.0, sc_a.stats.report_times_s[4]);
    /* sixteen times are the limit */
    (void)stats_variant("stats_16.yaml",
                        "\n  report_times_s: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, "
                        "15, 16]",
                        path, sizeof path);
    load_ok(path, &sc_a);
    TEST_ASSERT_EQUAL_UINT(16u, (unsigned)sc_a.stats.n_report_times);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 16.0, sc_a.stats.report_times_s[15]);
}

/* ---- measurements and the filter keys of D and the tilt floor ---------- */

static void test_baro_noise_and_filter_keys_default_to_the_firmwares(void)
{
    int k;
    load_ok(MISSION, &sc_a);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 10.0, sc_a.sigma_baro_ft);    /* SIM_DEFAULT_SIGMA_BARO_FT */
    for (k = 0; k < (int)SIM_N_FILTER_KEYS; ++k) {
        TEST_ASSERT_EQUAL_INT_MESSAGE(0, sc_a.filter_values[k].set, scenario_filter_key_name(k));
    }
    TEST_ASSERT_EQUAL_STRING("filter.sigma_baro_ft", scenario_filter_key_name(SIM_FK_SIGMA_BARO));
    TEST_ASSERT_EQUAL_STRING("filter.design_d.d_gz_ft", scenario_filter_key_name(SIM_FK_D_D_GZ));
    TEST_ASSERT_EQUAL_STRING("filter.design_d.sigma0_csp",
                             scenario_filter_key_name(SIM_FK_D_SIGMA0_CSP));
    TEST_ASSERT_EQUAL_STRING("filter.design_d.d_gh_ft", scenario_filter_key_name(SIM_FK_D_D_GH));
    TEST_ASSERT_NULL(scenario_filter_key_name(-1));
    TEST_ASSERT_NULL(scenario_filter_key_name((int)SIM_N_FILTER_KEYS));
}

static void test_baro_noise_and_filter_keys_are_read_with_their_lines(void)
{
    static const char *const sets[] = {
        "measurements.sigma_baro_ft=2.5", "filter.sigma_baro_ft=12",
        "filter.tilt_q_floor_rad2ps=4.65e-12", "filter.design_d.sigma0_abh_fps2=4.948e-3",
        "filter.design_d.n_abh_fps2sq_ps=2.876e-11", "filter.design_d.sigma_mis_v_rad=1.4544e-4",
        "filter.design_d.sigma_mis_h_rad=8.855e-4", "filter.design_d.sigma_gz_fps2=1.1261e-3",
        "filter.design_d.d_gz_ft=364560", "filter.design_d.sigma0_csp=2e-4",
        "filter.design_d.sigma_ge_fps2=8.4e-4", "filter.design_d.sigma_gn_fps2=5.5e-4",
        "filter.design_d.d_gh_ft=60761"};
    static const double want[SIM_N_FILTER_KEYS] = {12.0,      4.65e-12, 4.948e-3, 2.876e-11,
                                                   1.4544e-4, 8.855e-4, 1.1261e-3, 364560.0,
                                                   2e-4,      8.4e-4,   5.5e-4,   60761.0};
    char msg[512];
    int k, rc;
    rc = scenario_load_with(MISSION, sets, sizeof sets / sizeof sets[0], &sc_a, msg, sizeof msg);
    TEST_ASSERT_EQUAL_INT_MESSAGE(SCN_OK, rc, msg);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 2.5, sc_a.sigma_baro_ft);
    for (k = 0; k < (int)SIM_N_FILTER_KEYS; ++k) {
        TEST_ASSERT_EQUAL_INT_MESSAGE(1, sc_a.filter_values[k].set, scenario_filter_key_name(k));
        TEST_ASSERT_DOUBLE_WITHIN(0.0, want[k], sc_a.filter_values[k].value);
        TEST_ASSERT_TRUE(sc_a.filter_values[k].line > 1);   /* the filter mapping's */
    }
}

static void test_baro_noise_and_filter_key_errors_name_line_and_field(void)
{
    char path[600];
    int l;
    l = write_variant("baro_neg.yaml", "jamming:", "measurements: {sigma_baro_ft: -1}\njamming:",
                      path, sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l, "measurements.sigma_baro_ft", "must be >= 0");
    l = write_variant("baro_unknown.yaml", "jamming:", "measurements: {sigma_pr_ft: 1}\njamming:",
                      path, sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l, "measurements.sigma_pr_ft", "unknown key");
    l = write_variant("baro_not_map.yaml", "jamming:", "measurements: 5\njamming:", path,
                      sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l, "measurements", "expected a mapping");
    l = write_variant("tilt_neg.yaml", "  linearization:", "  tilt_q_floor_rad2ps: -1e-12", path,
                      sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l, "filter.tilt_q_floor_rad2ps", "must be >= 0");
    l = write_variant("dgz_zero.yaml", "  linearization:", "  design_d: {d_gz_ft: 0}", path,
                      sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l, "filter.design_d.d_gz_ft", "must be > 0");
    l = write_variant("dgh_zero.yaml", "  linearization:", "  design_d: {d_gh_ft: 0}", path,
                      sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l, "filter.design_d.d_gh_ft", "must be > 0");
    l = write_variant("csp_neg.yaml", "  linearization:", "  design_d: {sigma0_csp: -1e-4}", path,
                      sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l, "filter.design_d.sigma0_csp", "must be >= 0");
    l = write_variant("d_text.yaml", "  linearization:", "  design_d: {sigma_gz_fps2: big}", path,
                      sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l, "filter.design_d.sigma_gz_fps2",
                    "expected a number");
    l = write_variant("d_unknown.yaml", "  linearization:", "  design_d: {sigma_gz: 1}", path,
                      sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l, "filter.design_d.sigma_gz", "unknown key");
}

static void test_statistics_section_errors_name_line_and_field(void)
{
    char path[600];
    int l;
    l = stats_variant("stats_not_map.yaml", " 5", path, sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l, "statistics", "expected a mapping");
    l = stats_variant("stats_unknown.yaml", "\n  pre_jam_s: 100", path, sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l + 1, "statistics.pre_jam_s",
                    "unknown key (expected one of: pre_jamming_start_s, "
                    "altitude_minimum_after_s, report_times_s)");
    l = stats_variant("stats_pre_late.yaml", "\n  pre_jamming_start_s: 1600", path,
                      sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l + 1, "statistics.pre_jamming_start_s",
                    "must be in [0, 1500] (got 1600)");
    /* the report's jamming starts at 685 s (line 89 once the section is in) */
    l = stats_variant("stats_pre_at_jam.yaml", "\n  pre_jamming_start_s: 685", path,
                      sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l + 1, "statistics.pre_jamming_start_s",
                    "685 s is not before the first jamming start_s 685 s (line 91): the "
                    "pre-jamming window would be empty");
    l = stats_variant("stats_pre_in_jam.yaml", "\n  pre_jamming_start_s: 900.5", path,
                      sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l + 1, "statistics.pre_jamming_start_s",
                    "900.5 s is not before the first jamming start_s 685 s");
    (void)stats_variant("stats_pre_before_jam.yaml", "\n  pre_jamming_start_s: 684.5", path,
                        sizeof path);
    load_ok(path, &sc_a);
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 684.5, sc_a.stats.pre_jam_start_s);
    l = stats_variant("stats_pre_text.yaml", "\n  pre_jamming_start_s: early", path,
                      sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l + 1, "statistics.pre_jamming_start_s",
                    "expected a number, got 'early'");
    l = stats_variant("stats_alt_negative.yaml", "\n  altitude_minimum_after_s: -1", path,
                      sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l + 1, "statistics.altitude_minimum_after_s",
                    "must be in [0, 1500] (got -1)");
    l = stats_variant("stats_times_scalar.yaml", "\n  report_times_s: 700", path, sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l + 1, "statistics.report_times_s",
                    "expected a list of times in s");
    l = stats_variant("stats_times_empty.yaml", "\n  report_times_s: []", path, sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l + 1, "statistics.report_times_s", "empty list");
    l = stats_variant("stats_times_text.yaml", "\n  report_times_s: [700, late]", path,
                      sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l + 1, "statistics.report_times_s[1]",
                    "expected a number, got 'late'");
    l = stats_variant("stats_times_repeat.yaml", "\n  report_times_s:\n    - 700\n    - 700",
                      path, sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l + 3, "statistics.report_times_s[1]",
                    "times must increase (700 after 700)");
    l = stats_variant("stats_times_late.yaml", "\n  report_times_s: [700, 1600]", path,
                      sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l + 1, "statistics.report_times_s[1]",
                    "time 1600 s lies outside the mission [0, 1500] s");
    l = stats_variant("stats_times_negative.yaml", "\n  report_times_s: [-5]", path,
                      sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l + 1, "statistics.report_times_s[0]",
                    "time -5 s lies outside the mission [0, 1500] s");
    l = stats_variant("stats_times_17.yaml",
                      "\n  report_times_s: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, "
                      "16, 17]",
                      path, sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, l + 1, "statistics.report_times_s",
                    "more than 16 times");
}

static void test_jamming_window_outside_mission_is_refused(void)
{
    expect_error("jam_outside.yaml", SCN_ERR_INVALID, 14, "jamming[0].end_s",
                 "lies outside the mission [0, 1500] s");
}

static void test_yaml_syntax_error_is_refused_with_its_line(void)
{
    expect_error("syntax_error.yaml", SCN_ERR_SYNTAX, 6, "(document)", "YAML syntax error");
}

static void test_duplicate_key_is_refused(void)
{
    expect_error("duplicate_key.yaml", SCN_ERR_INVALID, 4, "start.lat_deg",
                 "duplicate key (first given at line 3)");
}

static void test_unit_not_fitting_the_state_is_refused(void)
{
    expect_error("source_unit.yaml", SCN_ERR_INVALID, 12, "error_sources.dlat.x0_ft",
                 "dlat is an angle; use one of: x0_rad, x0_deg, x0_arcmin, x0_arcsec");
}

static void test_model_not_allowed_for_the_state_is_refused(void)
{
    expect_error("source_model.yaml", SCN_ERR_INVALID, 11, "error_sources.dh.model",
                 "dh cannot be 'constant' (allowed: dynamic)");
}

static void test_equation_for_another_state_is_refused(void)
{
    expect_error("source_eq.yaml", SCN_ERR_INVALID, 11, "error_sources.dh.x0",
                 "eq_2_18 does not apply to dh");
}

static void test_draw_without_spread_is_refused(void)
{
    expect_error("source_draw.yaml", SCN_ERR_INVALID, 11, "error_sources.XAy.sigma0",
                 "required field missing");
}

static void test_table_with_decreasing_time_is_refused(void)
{
    expect_error("source_table.yaml", SCN_ERR_INVALID, 13, "error_sources.e_po.table_ft[2]",
                 "times must increase (40 after 50)");
}

static void test_missing_file_is_an_io_error_naming_the_file(void)
{
    const char *path = DATA "no_such_file.yaml";
    memset(&sc_a, 0x5A, sizeof sc_a);
    memcpy(&sc_pattern, &sc_a, sizeof sc_a);
    TEST_ASSERT_EQUAL_INT(SCN_ERR_IO, scenario_load(path, &sc_a, err, sizeof err));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, path), err);
    TEST_ASSERT_EQUAL_MEMORY(&sc_pattern, &sc_a, sizeof sc_a);
}

static void test_null_arguments_are_refused(void)
{
    memset(&sc_a, 0x5A, sizeof sc_a);
    memcpy(&sc_pattern, &sc_a, sizeof sc_a);
    TEST_ASSERT_EQUAL_INT(SCN_ERR_ARG, scenario_load(NULL, &sc_a, err, sizeof err));
    TEST_ASSERT_EQUAL_INT(SCN_ERR_ARG, scenario_load(MISSION, NULL, err, sizeof err));
    TEST_ASSERT_EQUAL_INT(SCN_ERR_ARG, scenario_load(MISSION, &sc_a, NULL, sizeof err));
    TEST_ASSERT_EQUAL_INT(SCN_ERR_ARG, scenario_load(MISSION, &sc_a, err, 0));
    TEST_ASSERT_EQUAL_MEMORY(&sc_pattern, &sc_a, sizeof sc_a);
}

static void test_truncated_message_stays_terminated(void)
{
    char small[16];
    memset(small, 'x', sizeof small);
    TEST_ASSERT_EQUAL_INT(SCN_ERR_INVALID,
                          scenario_load(DATA "bank_90.yaml", &sc_a, small, sizeof small));
    TEST_ASSERT_EQUAL_INT(15, (int)strlen(small));
}

/* ---- Numbers: the rule both readers apply (docs/scenario.md) ------------ */

/* A literal refused by scenario_parse_number with exactly this reason; the
 * value is left untouched. */
static void expect_number_refused(const char *text, const char *why_expected)
{
    char why[256];
    double v = 7.0;
    TEST_ASSERT_EQUAL_INT_MESSAGE(SCN_ERR_INVALID,
                                  scenario_parse_number(text, &v, why, sizeof why), text);
    TEST_ASSERT_EQUAL_STRING_MESSAGE(why_expected, why, text);
    TEST_ASSERT_EQUAL_DOUBLE_MESSAGE(7.0, v, text);
}

/* A literal accepted with exactly this value (compared bit for bit). */
static void expect_number(const char *text, double expected)
{
    char why[256];
    double v = 7.0;
    TEST_ASSERT_EQUAL_INT_MESSAGE(SCN_OK, scenario_parse_number(text, &v, why, sizeof why), why);
    TEST_ASSERT_EQUAL_MEMORY_MESSAGE(&expected, &v, sizeof v, text);
}

#define BELOW(lit) \
    "number '" lit "' is below the smallest normal double (2.22507e-308) but not 0: " \
    "write 0 for zero"
#define BEYOND(lit) "number '" lit "' is beyond the largest double (1.79769e+308)"

static void test_number_nonzero_below_the_smallest_normal_double_is_refused(void)
{
    /* subnormal results, and literals that round to 0: a typo, not a quantity */
    expect_number_refused("1e-310", BELOW("1e-310"));
    expect_number_refused("-4.9e-324", BELOW("-4.9e-324"));
    expect_number_refused("2e-324", BELOW("2e-324"));
    expect_number_refused("1e-400", BELOW("1e-400"));
    expect_number_refused("1e-99999999999999999999", BELOW("1e-99999999999999999999"));
    /* just under DBL_MIN: rounds to the largest subnormal */
    expect_number_refused("2.2250738585072011e-308", BELOW("2.2250738585072011e-308"));
}

static void test_number_at_the_normal_limits_and_zero_is_accepted(void)
{
    double neg_zero = -0.0;
    expect_number("2.2250738585072014e-308", DBL_MIN);
    expect_number("-2.2250738585072014e-308", -DBL_MIN);
    expect_number("2.2250738585072012e-308", DBL_MIN);   /* rounds up to DBL_MIN */
    expect_number("1.7976931348623157e308", DBL_MAX);
    expect_number("1.7976931348623158e308", DBL_MAX);    /* below half an ulp above */
    expect_number("0e-400", 0.0);
    expect_number("0e99999999999999999999", 0.0);
    expect_number("-0.0e999", neg_zero);
    expect_number("0.000", 0.0);
    expect_number("-2.5e3", -2500.0);
    expect_number(".5", 0.5);
}

static void test_number_beyond_the_largest_double_is_refused(void)
{
    expect_number_refused("1.7976931348623159e308", BEYOND("1.7976931348623159e308"));
    expect_number_refused("-1e309", BEYOND("-1e309"));
    expect_number_refused("1e400", BEYOND("1e400"));
}

static void test_number_not_in_decimal_notation_is_refused(void)
{
    static const char *const bad[] = {"0x10", "0X1p3", "0o17", ".inf", "-.inf", ".nan", "inf",
                                      "nan", "Infinity", "1_000", "1e", ".", "+", "", " 1",
                                      "1.5e-3x"};
    char expected[128];
    size_t i;
    for (i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        (void)snprintf(expected, sizeof expected, "expected a number, got '%s'", bad[i]);
        expect_number_refused(bad[i], expected);
    }
}

static void test_number_message_quotes_a_long_literal_cut_to_64_characters(void)
{
    char text[451], expected[160];
    memset(text, '1', sizeof text - 1);
    text[30] = 'x';
    text[sizeof text - 1] = '\0';
    (void)snprintf(expected, sizeof expected, "expected a number, got '%.61s...'", text);
    expect_number_refused(text, expected);
    /* 64 characters are quoted whole */
    text[64] = '\0';
    (void)snprintf(expected, sizeof expected, "expected a number, got '%.64s'", text);
    expect_number_refused(text, expected);
}

static void test_number_parser_null_arguments_are_refused(void)
{
    char why[32] = "unchanged";
    double v = 7.0;
    TEST_ASSERT_EQUAL_INT(SCN_ERR_ARG, scenario_parse_number(NULL, &v, why, sizeof why));
    TEST_ASSERT_EQUAL_INT(SCN_ERR_ARG, scenario_parse_number("1", NULL, why, sizeof why));
    TEST_ASSERT_EQUAL_INT(SCN_ERR_ARG, scenario_parse_number("1", &v, NULL, sizeof why));
    TEST_ASSERT_EQUAL_INT(SCN_ERR_ARG, scenario_parse_number("1", &v, why, 0));
    TEST_ASSERT_EQUAL_DOUBLE(7.0, v);
    TEST_ASSERT_EQUAL_STRING("unchanged", why);
}

static void test_number_classes_in_a_file_are_refused_at_their_field(void)
{
    expect_error("number_subnormal.yaml", SCN_ERR_INVALID, 2, "start.gps_epoch_s",
                 BELOW("1e-310"));
    expect_error("number_subnormal_negative.yaml", SCN_ERR_INVALID, 2, "start.gps_epoch_s",
                 BELOW("-4.9e-324"));
    expect_error("number_underflow_to_zero.yaml", SCN_ERR_INVALID, 2, "start.gps_epoch_s",
                 BELOW("1e-400"));
    expect_error("number_overflow.yaml", SCN_ERR_INVALID, 2, "start.gps_epoch_s",
                 BEYOND("1e400"));
    expect_error("number_overflow_rounding.yaml", SCN_ERR_INVALID, 2, "start.gps_epoch_s",
                 BEYOND("1.7976931348623159e308"));
    expect_error("number_hex.yaml", SCN_ERR_INVALID, 2, "start.gps_epoch_s",
                 "expected a number, got '0x10'");
    expect_error("number_inf.yaml", SCN_ERR_INVALID, 2, "start.gps_epoch_s",
                 "expected a number, got '.inf'");
    expect_error("number_nan.yaml", SCN_ERR_INVALID, 2, "start.gps_epoch_s",
                 "expected a number, got '.nan'");
    expect_error("number_long.yaml", SCN_ERR_INVALID, 2, "start.gps_epoch_s",
                 "expected a number, got '111111111111111111111111111111x"
                 "222222222222222222222222222222...'");
    expect_error("number_long_integer.yaml", SCN_ERR_INVALID, 9, "random.seed",
                 "integer '9999999999999999999999999999999999999999999999999999999999999...' "
                 "is out of range");
    /* 0e-400, -0.0, DBL_MAX and DBL_MIN pass: the file fails only at its end */
    expect_error("number_limits_accepted.yaml", SCN_ERR_INVALID, 10, "error_sources.dlon",
                 "required field missing");
}

/* ---- Derived values: every value computed from the file is checked ------ */

#define OVER "is beyond the largest double (1.79769e+308)"
#define UNDER "is below the smallest normal double (2.22507e-308)"

static void test_unit_conversion_beyond_the_double_range_is_refused(void)
{
    expect_error("derived_x0_unit_overflow.yaml", SCN_ERR_INVALID, 11,
                 "error_sources.e_po.x0_nmi", "1e+305 nmi converted to ft " OVER);
    expect_error("derived_sigma0_unit_overflow.yaml", SCN_ERR_INVALID, 11,
                 "error_sources.e_po.sigma0_nmi", "1e+305 nmi converted to ft " OVER);
    expect_error("derived_sigma_unit_overflow.yaml", SCN_ERR_INVALID, 11,
                 "error_sources.e_po.sigma_nmi", "1e+305 nmi converted to ft " OVER);
    expect_error("derived_table_unit_overflow.yaml", SCN_ERR_INVALID, 11,
                 "error_sources.e_po.table_nmi[1]", "1e+305 nmi converted to ft " OVER);
    expect_error("derived_corr_dist_unit_overflow.yaml", SCN_ERR_INVALID, 11,
                 "error_sources.e_po.corr_dist_nmi", "1e+305 nmi converted to ft " OVER);
}

static void test_unit_conversion_below_the_normal_range_is_refused(void)
{
    expect_error("derived_x0_unit_underflow.yaml", SCN_ERR_INVALID, 11,
                 "error_sources.XAy.x0_arcsec", "1e-303 arcsec converted to rad " UNDER);
    expect_error("derived_rw_unit_underflow.yaml", SCN_ERR_INVALID, 11,
                 "error_sources.DXf.rw_deg_hr_per_sqrt_hr",
                 "1e-303 deg_hr converted to rad/s " UNDER);
    expect_error("derived_angle_underflow.yaml", SCN_ERR_INVALID, 2, "start.lat_deg",
                 "1e-307 deg converted to rad " UNDER);
}

static void test_densities_and_correlations_out_of_the_double_range_are_refused(void)
{
    expect_error("derived_rw_density_overflow.yaml", SCN_ERR_INVALID, 11,
                 "error_sources.tu.rw_ft_per_sqrt_s", "the random-walk density in (ft)^2/s " OVER);
    expect_error("derived_rw_density_underflow.yaml", SCN_ERR_INVALID, 11,
                 "error_sources.tu.rw_ft_per_sqrt_hr",
                 "the random-walk density in (ft)^2/s " UNDER);
    expect_error("derived_markov_time_density.yaml", SCN_ERR_INVALID, 11,
                 "error_sources.tru.sigma_fps", "the Markov density 2 beta sigma^2 " OVER);
    expect_error("derived_markov_beta_underflow.yaml", SCN_ERR_INVALID, 11,
                 "error_sources.tru.corr_time_s", "beta = 1 / corr_time_s " UNDER);
    expect_error("derived_markov_dist_density.yaml", SCN_ERR_INVALID, 11,
                 "error_sources.e_po.sigma_ft", "the Markov density 2 sigma^2 / d " OVER);
}

/* A product that leaves the double range only midway is no reason to refuse:
 * 2 (1e160)^2 / 1e100 = 2e220 and 2 (1e308) (1e-10)^2 = 2e288 are doubles (the
 * file then fails at its first missing state, after both densities). */
static void test_markov_density_overflowing_only_midway_is_accepted(void)
{
    expect_error("derived_markov_product_in_range.yaml", SCN_ERR_INVALID, 10,
                 "error_sources.dlon", "required field missing");
}

/* The interpolation between two table values takes their difference:
 * -1.5e308 - 1.5e308 overflows, refused at the second value. */
static void test_table_step_beyond_the_double_range_is_refused(void)
{
    expect_error("derived_table_step_overflow.yaml", SCN_ERR_INVALID, 11,
                 "error_sources.e_po.table_ft[1]",
                 "the step -1.5e+308 - 1.5e+308 from the previous table value " OVER);
}

/* Integers of any length: 5000 digits are out of range; 5000 leading zeros
 * are the value (Python's reader must not fail on either, parity test). */
static void test_integer_of_any_length_is_read_or_refused_by_its_value(void)
{
    expect_error("number_huge_integer.yaml", SCN_ERR_INVALID, 9, "random.seed",
                 "integer '7777777777777777777777777777777777777777777777777777777777777...' "
                 "is out of range");
    expect_error("number_leading_zeros_integer.yaml", SCN_ERR_INVALID, 10,
                 "error_sources.dlon", "required field missing");
}

/* A quoted literal is cut after 61 characters, not bytes: 61 two-byte
 * characters (122 bytes) and "...", never half a character. */
static void test_long_literal_is_cut_on_a_character_boundary(void)
{
    char want[200];
    size_t i;
    want[0] = '\0';
    (void)strcat(want, "expected a number, got '");
    for (i = 0; i < 61; ++i) {
        (void)strcat(want, "\xc3\xa9"); /* U+00E9 */
    }
    (void)strcat(want, "...'");
    expect_error("number_utf8_literal.yaml", SCN_ERR_INVALID, 2, "start.gps_epoch_s", want);
}

static void test_draw_that_could_overflow_is_refused(void)
{
    expect_error("derived_draw_bound.yaml", SCN_ERR_INVALID, 11, "error_sources.e_po.sigma0_ft",
                 "a draw (at most 64 sigma0) " OVER);
}

static void test_section_2_5_equation_that_could_overflow_is_refused(void)
{
    /* complete scenarios: before these checks they loaded, and the run
     * failed on a non-finite initial state */
    expect_error("derived_eq_2_16.yaml", SCN_ERR_INVALID, 11, "error_sources.dlon.x0",
                 "the worst case of Eq. 2-16, eps_n / cos L, " OVER);
    expect_error("derived_eq_2_17.yaml", SCN_ERR_INVALID, 13, "error_sources.dh.x0",
                 "the worst case of Eq. 2-17, e_po + e_hsf h + c_sp v^2, " OVER);
    expect_error("derived_eq_2_17_drawn.yaml", SCN_ERR_INVALID, 13, "error_sources.dh.x0",
                 "the worst case of Eq. 2-17, e_po + e_hsf h + c_sp v^2, " OVER);
    expect_error("derived_eq_2_18.yaml", SCN_ERR_INVALID, 20, "error_sources.da_hat.x0",
                 "the worst case of Eq. 2-18, ABz + ASFz g + dgz + (2g/R) dh, " OVER);
}

static void test_report_scenario_with_an_overflowing_density_is_refused(void)
{
    /* the report's file with one edited line: it loaded with q_density = +inf */
    char path[512];
    int line = write_variant("tu_rw_1e160.yaml", "  tu:",
                             "  tu:     {model: random_walk, x0_ft: 1000, rw_ft_per_sqrt_s: 1e160}",
                             path, sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, line, "error_sources.tu.rw_ft_per_sqrt_s",
                    "the random-walk density in (ft)^2/s " OVER);
    line = write_variant("xay_subnormal.yaml", "  XAy:",
                         "  XAy:    {model: constant, x0_arcsec: 1e-310}", path, sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, line, "error_sources.XAy.x0_arcsec",
                    BELOW("1e-310"));
}

/* ---- The report's scenario --------------------------------------------- */

static void load_ok(const char *path, sim_scenario *sc)
{
    int rc = scenario_load(path, sc, err, sizeof err);
    TEST_ASSERT_EQUAL_INT_MESSAGE(SCN_OK, rc, err);
}

/* Relative closeness for values converted by the parser (a few ulps). */
#define REL 1.0e-12
#define CLOSE(expected, actual) \
    TEST_ASSERT_DOUBLE_WITHIN(fabs(expected) * REL + 1e-300, (expected), (actual))

static void test_report_scenario_has_the_report_start_and_mission(void)
{
    load_ok(MISSION, &sc_a);
    CLOSE(42.5 * SIM_DEG, sc_a.lat0_rad);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 23335.0, sc_a.alt0_ft);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 819.0, sc_a.speed0_fps);
    CLOSE(90.0 * SIM_DEG, sc_a.heading0_rad);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 1500.0, sc_a.duration_s);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 10.0, sc_a.traj_rate_hz);
    /* jamming 685-1110 s (Section 2.4) */
    TEST_ASSERT_EQUAL_UINT(1u, (unsigned)sc_a.n_jam);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 685.0, sc_a.jam[0].start_s);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 1110.0, sc_a.jam[0].end_s);
    /* vertical channel gains, Eq. 2-4 */
    CLOSE(3.0e-2, sc_a.k1_ps);
    CLOSE(3.0e-4, sc_a.k2_ps2);
    CLOSE(1.0e-6, sc_a.k3_ps3);
    /* GPS, Section 2.3 */
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 20.0, sc_a.sigma_pr_ft);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 0.45, sc_a.sigma_prr_fps);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 5.0, sc_a.meas_interval_s);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 300.0, sc_a.reselect_interval_s);
    CLOSE(5.0 * SIM_DEG, sc_a.elev_mask_rad);
    TEST_ASSERT_EQUAL_INT(3, sc_a.constellation.planes);
    TEST_ASSERT_EQUAL_INT(8, sc_a.constellation.sats_per_plane);
    CLOSE(63.0 * SIM_DEG, sc_a.constellation.inclination_rad);
    /* the report had no innovation gate; legacy linearization */
    TEST_ASSERT_EQUAL_INT(0, sc_a.gate_enabled);
    TEST_ASSERT_EQUAL_INT(IGI_LIN_LEGACY, (int)sc_a.linearization);
    TEST_ASSERT_TRUE(sc_a.n_maneuvers >= 10u);
    TEST_ASSERT_EQUAL_INT(MAN_STRAIGHT, (int)sc_a.maneuvers[0].kind);
    TEST_ASSERT_EQUAL_INT(MAN_FIGURE_EIGHT, (int)sc_a.maneuvers[1].kind);
}

/* Models of Table 2-5 (dynamic: navigation states driven by F only). */
static const sim_source_model EXPECTED_MODEL[TS_COUNT] = {
    SRC_DYNAMIC, SRC_DYNAMIC, SRC_DYNAMIC, SRC_DYNAMIC, SRC_DYNAMIC, SRC_DYNAMIC,
    SRC_DYNAMIC, SRC_DYNAMIC, SRC_DYNAMIC,                      /* 1-9 */
    SRC_CONSTANT, SRC_DYNAMIC, SRC_RANDOM_WALK, SRC_DYNAMIC,    /* 10-13 */
    SRC_RANDOM_WALK, SRC_RANDOM_WALK, SRC_RANDOM_WALK,          /* 14-16 */
    SRC_CONSTANT, SRC_CONSTANT, SRC_CONSTANT, SRC_CONSTANT, SRC_CONSTANT, SRC_CONSTANT,
    SRC_CONSTANT, SRC_CONSTANT, SRC_CONSTANT,                   /* 23-25 */
    SRC_CONSTANT, SRC_CONSTANT, SRC_CONSTANT,                   /* 26-28 */
    SRC_CONSTANT, SRC_CONSTANT, SRC_CONSTANT, SRC_CONSTANT, SRC_CONSTANT, SRC_CONSTANT,
    SRC_RANDOM_WALK, SRC_RANDOM_WALK, SRC_RANDOM_WALK,          /* 35-37 */
    SRC_CONSTANT, SRC_CONSTANT, SRC_CONSTANT,                   /* 38-40 */
    SRC_CONSTANT, SRC_CONSTANT, SRC_CONSTANT, SRC_CONSTANT, SRC_CONSTANT, SRC_CONSTANT,
    SRC_MARKOV_DIST, SRC_MARKOV_DIST, SRC_MARKOV_DIST, SRC_MARKOV_DIST,   /* 47-50 */
    SRC_CONSTANT, SRC_MARKOV_TIME, SRC_CONSTANT, SRC_CONSTANT   /* 51-54 */
};

static void test_report_scenario_lists_all_54_states_with_table_2_5_models(void)
{
    int i;
    load_ok(MISSION, &sc_a);
    for (i = 0; i < (int)TS_COUNT; ++i) {
        TEST_ASSERT_EQUAL_INT_MESSAGE((int)EXPECTED_MODEL[i], (int)sc_a.sources[i].model,
                                      scenario_state_name(i));
        TEST_ASSERT_TRUE_MESSAGE(sc_a.source_line[i] > 0, scenario_state_name(i));
    }
    TEST_ASSERT_EQUAL_STRING("dlon", scenario_state_name(TS_DLON));
    TEST_ASSERT_EQUAL_STRING("e_po", scenario_state_name(TS_EPO));
    TEST_ASSERT_EQUAL_STRING("tau_b", scenario_state_name(TS_TAUB));
    TEST_ASSERT_NULL(scenario_state_name(-1));
    TEST_ASSERT_NULL(scenario_state_name((int)TS_COUNT));
}

/* The enums' words (scenario_json.c writes them) come from the tables the
 * reader parses with: each value has its word, a value outside has none. */
static void test_enum_words_are_the_files_words_and_none_outside_the_enum(void)
{
    static const char *const kinds[] = {"straight", "speed_change", "turn", "pull",
                                        "climb", "dive", "zigzag", "figure_eight"};
    static const char *const models[] = {"constant", "random_walk", "markov_time",
                                         "markov_dist", "dynamic"};
    static const char *const rules[] = {"given", "eq_2_15", "eq_2_16", "eq_2_17", "eq_2_18"};
    int i;
    for (i = 0; i < 8; ++i) {
        TEST_ASSERT_EQUAL_STRING(kinds[i], scenario_maneuver_name((sim_maneuver_kind)i));
    }
    TEST_ASSERT_EQUAL_INT(7, (int)MAN_FIGURE_EIGHT);
    TEST_ASSERT_NULL(scenario_maneuver_name((sim_maneuver_kind)8));
    TEST_ASSERT_NULL(scenario_maneuver_name((sim_maneuver_kind)-1));
    for (i = 0; i < 5; ++i) {
        TEST_ASSERT_EQUAL_STRING(models[i], scenario_model_name((sim_source_model)i));
        TEST_ASSERT_EQUAL_STRING(rules[i], scenario_x0_rule_name((sim_x0_rule)i));
    }
    TEST_ASSERT_EQUAL_STRING("markov_dist", scenario_model_name(SRC_MARKOV_DIST));
    TEST_ASSERT_EQUAL_STRING("eq_2_17", scenario_x0_rule_name(SIM_X0_EQ_2_17));
    TEST_ASSERT_NULL(scenario_model_name((sim_source_model)5));
    TEST_ASSERT_NULL(scenario_model_name((sim_source_model)-1));
    TEST_ASSERT_NULL(scenario_x0_rule_name((sim_x0_rule)5));
    TEST_ASSERT_NULL(scenario_x0_rule_name((sim_x0_rule)-1));
    /* the report's file: dh follows Eq. 2-17, the flight opens straight and level */
    load_ok(MISSION, &sc_a);
    TEST_ASSERT_EQUAL_STRING("eq_2_17", scenario_x0_rule_name(sc_a.x0_rule[TS_DH]));
    TEST_ASSERT_EQUAL_STRING("straight", scenario_maneuver_name(sc_a.maneuvers[0].kind));
}

static void test_report_scenario_converts_table_2_5_units(void)
{
    double dps_hr = SIM_DEG / 3600.0;                 /* 1 deg/hr in rad/s */
    load_ok(MISSION, &sc_a);
    /* docs/spec/truth_model.md section 5: XAy = -30", YAx = +30" (fixed by Eqs. 4-5, 4-6) */
    CLOSE(-30.0 * SIM_DEG / 3600.0, sc_a.sources[TS_XAY].x0);
    CLOSE(30.0 * SIM_DEG / 3600.0, sc_a.sources[TS_YAX].x0);
    CLOSE(180.0 * SIM_DEG / 3600.0, fabs(sc_a.sources[TS_XAZ].x0));
    CLOSE(0.003 * dps_hr, sc_a.sources[TS_DXF].x0);
    CLOSE(-0.295 * dps_hr, sc_a.sources[TS_DZF].x0);
    /* g-sensitive: per ft/s^2 of specific force; net 1-g z drift +0.005 deg/hr */
    CLOSE(0.3 * dps_hr / SIM_G_FPS2, sc_a.sources[TS_DXX].x0);
    TEST_ASSERT_DOUBLE_WITHIN(1e-6 * 0.005 * dps_hr, 0.005 * dps_hr,
                              sc_a.sources[TS_DZF].x0 + sc_a.sources[TS_DZZ].x0 * SIM_G_FPS2);
    CLOSE(0.04 * dps_hr / (SIM_G_FPS2 * SIM_G_FPS2), sc_a.sources[TS_DXXY].x0);
    CLOSE(1000.0e-6, sc_a.sources[TS_GSFZ].x0);
    CLOSE(50.0 * SIM_UG_FPS2, sc_a.sources[TS_ABX].x0);
    CLOSE(100.0 * SIM_UG_FPS2, sc_a.sources[TS_ABZ].x0);
    CLOSE(150.0e-6, sc_a.sources[TS_ASFZ].x0);
    CLOSE(0.03, sc_a.sources[TS_EHSF].x0);
    CLOSE(1.54e-4, sc_a.sources[TS_CSP].x0);
    CLOSE(0.25, sc_a.sources[TS_TAUB].x0);
    CLOSE(2.0e-7, sc_a.sources[TS_AGING].x0);
    CLOSE(-1.0 * SIM_DEG / 60.0, sc_a.sources[TS_EPS_E].x0);
    CLOSE(5.0e-4, sc_a.sources[TS_EPS_Z].x0);
    /* Random-walk densities: N = (.003 deg/hr)^2/hr; the report writes it
     * (2.42e-10 rad/s)^2/s (Section 3.3): its 3 digits hold to 0.2 %. */
    CLOSE(pow(0.003 * dps_hr, 2.0) / 3600.0, sc_a.sources[TS_DXF].q_density);
    TEST_ASSERT_DOUBLE_WITHIN(0.002 * 2.42e-10, 2.42e-10, sqrt(sc_a.sources[TS_DXF].q_density));
    CLOSE(1.0, sc_a.sources[TS_TU].q_density);
    CLOSE(pow(10.0 * SIM_UG_FPS2, 2.0) / 3600.0, sc_a.sources[TS_ABZ].q_density);
    /* Markov: e_po correlation 250 n.mi., N = 2 sigma^2 v/d -> q_density per unit speed */
    CLOSE(250.0 * SIM_FT_PER_NMI, sc_a.sources[TS_EPO].corr_dist_ft);
    CLOSE(500.0, sc_a.sources[TS_EPO].sigma);
    CLOSE(2.0 * 500.0 * 500.0 / (250.0 * SIM_FT_PER_NMI), sc_a.sources[TS_EPO].q_density);
    CLOSE(26.0 * SIM_UG_FPS2, sc_a.sources[TS_DGE].x0);
    CLOSE(10.0 * SIM_FT_PER_NMI, sc_a.sources[TS_DGE].corr_dist_ft);
    CLOSE(1.0 / 7200.0, sc_a.sources[TS_TRU].beta_ps);
    CLOSE(2.0 * 100.0 / 7200.0, sc_a.sources[TS_TRU].q_density);
}

static void test_report_scenario_prescribes_the_report_e_po_realization(void)
{
    const sim_source *e;
    double v = 0.0, peak = 0.0, t_peak = 0.0, t;
    load_ok(MISSION, &sc_a);
    e = &sc_a.sources[TS_EPO];
    TEST_ASSERT_TRUE(e->table_len > 10u && e->table_len <= SIM_MAX_TABLE);
    TEST_ASSERT_EQUAL_INT(0, e->draw_x0);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 500.0, e->x0);
    /* docs/spec/results.md section 2: ~770 at 685 s, Table 4-1 at 700..1100 s (exact), peak ~1150 near 950 s */
    v = truth_table_value(e, 685.0);
    TEST_ASSERT_DOUBLE_WITHIN(10.0, 770.0, v);
    v = truth_table_value(e, 700.0);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 785.0, v);
    v = truth_table_value(e, 800.0);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 914.0, v);
    v = truth_table_value(e, 900.0);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 1084.0, v);
    v = truth_table_value(e, 1000.0);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 1067.0, v);
    v = truth_table_value(e, 1100.0);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 989.0, v);
    for (t = 0.0; t <= 1500.0; t += 1.0) {
        v = truth_table_value(e, t);
        if (v > peak) {
            peak = v;
            t_peak = t;
        }
    }
    TEST_ASSERT_DOUBLE_WITHIN(20.0, 1150.0, peak);
    TEST_ASSERT_DOUBLE_WITHIN(25.0, 950.0, t_peak);
    /* C worse than B needs e_po > e_hsf h at jamming onset (docs/spec/results.md section 2): 770 > 0.03 * 19000 */
    v = truth_table_value(e, 685.0);
    TEST_ASSERT_TRUE(v > 0.03 * 19000.0);
}

static void test_initial_state_follows_section_2_5(void)
{
    double x0[TS_COUNT];
    double expected_dh = 500.0 + 0.03 * 23335.0 + 1.54e-4 * 819.0 * 819.0;   /* Eq. 2-17 */
    load_ok(MISSION, &sc_a);
    TEST_ASSERT_EQUAL_INT(SCN_OK, scenario_initial_state(&sc_a, NULL, x0));
    /* Eq. 2-17: 1303.35 ft ("~1300 ft") */
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, expected_dh, x0[TS_DH]);
    TEST_ASSERT_DOUBLE_WITHIN(0.01, 1303.35, x0[TS_DH]);
    /* Eq. 2-18 by hand: 285 ug + (2 g / R) 1303.35 ft = 1.3178e-2 ft/s^2
     * (the report prints 1.38e-2; docs/spec/truth_model.md section 7) */
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, 1.3178e-2, x0[TS_DAHAT]);
    /* Eqs. 2-15, 2-16: one n.mi. of position error */
    CLOSE(1.0 * SIM_DEG / 60.0, x0[TS_DLAT]);
    CLOSE(1.0 * SIM_DEG / 60.0 / cos(42.5 * SIM_DEG), x0[TS_DLON]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 5.0, x0[TS_DVE]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 500.0, x0[TS_EPO]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 1000.0, x0[TS_TU]);
}

static void test_initial_state_derives_from_drawn_values(void)
{
    double drawn[TS_COUNT], x0[TS_COUNT];
    int i;
    load_ok(MISSION_RANDOM, &sc_b);
    for (i = 0; i < (int)TS_COUNT; ++i) {
        drawn[i] = sc_b.sources[i].sigma0 * 0.5;   /* a stand-in draw: +0.5 sigma */
    }
    TEST_ASSERT_EQUAL_INT(SCN_ERR_ARG, scenario_initial_state(&sc_b, NULL, x0));
    TEST_ASSERT_EQUAL_INT(SCN_OK, scenario_initial_state(&sc_b, drawn, x0));
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 250.0, x0[TS_EPO]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 250.0 + 0.015 * 23335.0 + 0.77e-4 * 819.0 * 819.0, x0[TS_DH]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, -x0[TS_EPS_E], x0[TS_DLAT]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, x0[TS_EPS_N] / cos(sc_b.lat0_rad), x0[TS_DLON]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15,
                              x0[TS_ABZ] + x0[TS_ASFZ] * SIM_G_FPS2 + x0[TS_DGZ] +
                                  2.0 * SIM_G_FPS2 / SIM_R_SPHERE_FT * x0[TS_DH],
                              x0[TS_DAHAT]);
    /* DZf and DZz are the report's pair even in the random scenario (not drawn) */
    CLOSE(-0.295 * SIM_DEG / 3600.0, x0[TS_DZF]);
}

/* The loader's initial state and the truth model's own derivation are one
 * implementation of Section 2.5: at the scenario's start (level, v_z = 0)
 * they give the same bits, over speeds where (c_sp v) v and c_sp (v v) round
 * differently. */
static void test_initial_state_is_the_truth_models_section_2_5(void)
{
    static truth_model tm;
    static const double speeds_fps[] = {819.0, 422.0, 468.5, 556.0};
    truth_params prm;
    sim_traj_sample s0;
    double x0[TS_COUNT];
    size_t k;
    int i;
    load_ok(MISSION, &sc_a);
    truth_default_params(&prm);
    prm.derive_nav_x0 = 1;
    for (k = 0; k < sizeof speeds_fps / sizeof speeds_fps[0]; ++k) {
        sc_a.speed0_fps = speeds_fps[k];
        TEST_ASSERT_EQUAL_INT(SCN_OK, scenario_initial_state(&sc_a, NULL, x0));
        memset(&s0, 0, sizeof s0);
        s0.lat_rad = sc_a.lat0_rad;
        s0.lon_rad = sc_a.lon0_rad;
        s0.alt_ft = sc_a.alt0_ft;
        s0.speed_fps = sc_a.speed0_fps;
        s0.fsp_enu_fps2[2] = SIM_G_FPS2;
        TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_init(&tm, sc_a.sources, &prm, &s0, 1U));
        for (i = 0; i < (int)TS_COUNT; ++i) {
            /* bit for bit (0 tolerance), every state */
            TEST_ASSERT_EQUAL_MEMORY_MESSAGE(&x0[i], &truth_state(&tm)[i], sizeof(double),
                                             scenario_state_name(i));
        }
    }
}

/* Eq. 2-17 is dh(0) = dhb(0) of Eq. 2-6: a climbing start adds -tau_b v_z. */
static void test_section_2_5_keeps_the_lag_term_of_eq_2_6(void)
{
    double x[TS_COUNT], b[TS_COUNT];
    truth_start st = {0.5, 20000.0, 800.0, 100.0};
    int i;
    for (i = 0; i < (int)TS_COUNT; ++i) {
        x[i] = 0.0;
        b[i] = 0.0;
    }
    x[TS_EPO] = 500.0;
    x[TS_EHSF] = 0.03;
    x[TS_CSP] = 1.5e-4;
    x[TS_TAUB] = 0.25;
    x[TS_EPS_E] = -3.0e-4;
    x[TS_EPS_N] = 2.0e-4;
    x[TS_ABZ] = 1.0e-3;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_section_2_5(x, &st, 32.0, 2.0e7, TRUTH_EQ_ALL));
    /* 500 + 600 + 96 - 25 = 1171 ft */
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 1171.0, x[TS_DH]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 3.0e-4, x[TS_DLAT]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 2.0e-4 / cos(0.5), x[TS_DLON]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 1.0e-3 + 64.0 / 2.0e7 * 1171.0, x[TS_DAHAT]);
    /* only the equations asked for */
    x[TS_DH] = 7.0;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_section_2_5(x, &st, 32.0, 2.0e7, TRUTH_EQ_2_18));
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 7.0, x[TS_DH]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 1.0e-3 + 64.0 / 2.0e7 * 7.0, x[TS_DAHAT]);
    /* the worst case adds the magnitudes: 500 + 600 + 96 + 25 */
    b[TS_EPO] = 500.0;
    b[TS_EHSF] = 0.03;
    b[TS_CSP] = 1.5e-4;
    b[TS_TAUB] = 0.25;
    b[TS_ABZ] = 1.0e-3;
    st.vz_fps = -100.0;
    TEST_ASSERT_EQUAL_INT(TRUTH_OK, truth_section_2_5_bound(b, &st, 32.0, 2.0e7, TRUTH_EQ_ALL));
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 1221.0, b[TS_DH]);
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 1.0e-3 + 64.0 / 2.0e7 * 1221.0, b[TS_DAHAT]);
    /* bad arguments: refused, x untouched */
    x[TS_DH] = 7.0;
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_section_2_5(NULL, &st, 32.0, 2.0e7, 1u));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_section_2_5(x, NULL, 32.0, 2.0e7, 1u));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_section_2_5(x, &st, 32.0, 2.0e7, 16u));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_section_2_5_bound(NULL, &st, 32.0, 2.0e7, 1u));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_section_2_5_bound(b, NULL, 32.0, 2.0e7, 1u));
    TEST_ASSERT_EQUAL_INT(TRUTH_ERR_ARG, truth_section_2_5_bound(b, &st, 32.0, 2.0e7, 32u));
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 7.0, x[TS_DH]);
}

static void test_random_scenario_is_the_same_mission_with_every_source_drawn(void)
{
    int i;
    load_ok(MISSION, &sc_a);
    load_ok(MISSION_RANDOM, &sc_b);
    TEST_ASSERT_EQUAL_MEMORY(&sc_a.lat0_rad, &sc_b.lat0_rad, sizeof sc_a.lat0_rad);
    TEST_ASSERT_EQUAL_MEMORY(&sc_a.gps_epoch_s, &sc_b.gps_epoch_s, sizeof(double));
    TEST_ASSERT_EQUAL_MEMORY(&sc_a.duration_s, &sc_b.duration_s, sizeof(double));
    TEST_ASSERT_EQUAL_MEMORY(&sc_a.autopilot, &sc_b.autopilot, sizeof sc_a.autopilot);
    TEST_ASSERT_EQUAL_UINT((unsigned)sc_a.n_maneuvers, (unsigned)sc_b.n_maneuvers);
    for (i = 0; i < (int)sc_a.n_maneuvers; ++i) {
        sim_maneuver ma = sc_a.maneuvers[i], mb = sc_b.maneuvers[i];
        ma.line = mb.line = 0;   /* the headers differ in length */
        TEST_ASSERT_EQUAL_MEMORY(&ma, &mb, sizeof ma);
    }
    TEST_ASSERT_EQUAL_UINT((unsigned)sc_a.n_jam, (unsigned)sc_b.n_jam);
    for (i = 0; i < (int)sc_a.n_jam; ++i) {
        TEST_ASSERT_EQUAL_MEMORY(&sc_a.jam[i].start_s, &sc_b.jam[i].start_s, sizeof(double));
        TEST_ASSERT_EQUAL_MEMORY(&sc_a.jam[i].end_s, &sc_b.jam[i].end_s, sizeof(double));
    }
    TEST_ASSERT_EQUAL_INT(sc_a.gate_enabled, sc_b.gate_enabled);
    TEST_ASSERT_EQUAL_INT((int)sc_a.linearization, (int)sc_b.linearization);
    TEST_ASSERT_EQUAL_MEMORY(&sc_a.sigma_pr_ft, &sc_b.sigma_pr_ft, 5 * sizeof(double));
    TEST_ASSERT_EQUAL_MEMORY(&sc_a.constellation, &sc_b.constellation,
                             sizeof sc_a.constellation);
    TEST_ASSERT_EQUAL_MEMORY(&sc_a.k1_ps, &sc_b.k1_ps, 3 * sizeof(double));
    for (i = 0; i < (int)TS_COUNT; ++i) {
        const sim_source *s = &sc_b.sources[i];
        int derived = sc_b.x0_rule[i] != SIM_X0_GIVEN;
        int pair = (i == TS_DZF || i == TS_DZZ);
        TEST_ASSERT_EQUAL_INT_MESSAGE((int)sc_a.sources[i].model, (int)s->model,
                                      scenario_state_name(i));
        TEST_ASSERT_EQUAL_INT_MESSAGE((derived || pair) ? 0 : 1, s->draw_x0,
                                      scenario_state_name(i));
        TEST_ASSERT_EQUAL_UINT_MESSAGE(0u, (unsigned)s->table_len, scenario_state_name(i));
        if (s->draw_x0) {
            TEST_ASSERT_TRUE_MESSAGE(s->sigma0 > 0.0, scenario_state_name(i));
        }
    }
    /* Markov states are drawn from their own sigma */
    CLOSE(500.0, sc_b.sources[TS_EPO].sigma0);
    CLOSE(10.0, sc_b.sources[TS_TRU].sigma0);
    /* random constants from their Table 2-5 value */
    CLOSE(180.0 * SIM_DEG / 3600.0, sc_b.sources[TS_YAZ].sigma0);
}

static void test_table_value_interpolates_linearly_and_holds_outside(void)
{
    sim_source s;
    memset(&s, 0, sizeof s);
    s.table_len = 3;
    s.table_t_s[0] = 0.0;
    s.table_val[0] = 10.0;
    s.table_t_s[1] = 10.0;
    s.table_val[1] = 30.0;
    s.table_t_s[2] = 20.0;
    s.table_val[2] = 0.0;
    /* the scenario's tables are read by the truth model's interpolation */
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 15.0, truth_table_value(&s, 2.5));
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 15.0, truth_table_value(&s, 15.0));
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 30.0, truth_table_value(&s, 10.0));
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 0.0, truth_table_value(&s, 99.0));
    TEST_ASSERT_DOUBLE_WITHIN(0.0, 10.0, truth_table_value(&s, -5.0));
}

static void test_format_error_words_late_checks_like_the_parser(void)
{
    char buf[256];
    load_ok(MISSION, &sc_a);
    (void)scenario_format_error(&sc_a, sc_a.line_gps_epoch, "start.gps_epoch_s",
                                "only 3 satellites above the mask at t = 120 s", buf,
                                sizeof buf);
    {
        char expected[256];
        (void)snprintf(expected, sizeof expected,
                       "%s:%d: field 'start.gps_epoch_s': only 3 satellites above the mask at "
                       "t = 120 s",
                       MISSION, sc_a.line_gps_epoch);
        TEST_ASSERT_EQUAL_STRING(expected, buf);
    }
    TEST_ASSERT_TRUE(sc_a.line_gps_epoch > sc_a.line_start);
}

static void test_full_file_reads_overrides_and_other_unit_spellings(void)
{
    const sim_autopilot *ap;
    load_ok(DATA "valid_full.yaml", &sc_a);
    ap = &sc_a.autopilot;
    TEST_ASSERT_EQUAL_STRING("parser coverage", sc_a.name);
    CLOSE(-33.25 * SIM_DEG, sc_a.lat0_rad);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 1234.5, sc_a.gps_epoch_s);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 20.0, sc_a.traj_rate_hz);
    CLOSE(120.0 * SIM_DEG, ap->roll_rate_max_rps);
    CLOSE(0.5, ap->accel_tau_s);
    CLOSE(15.0 * SIM_DEG, ap->max_fpa_rad);
    CLOSE(-1.0, ap->n_min);
    CLOSE(0.5 * SIM_DEG, ap->heading_tol_rad);
    TEST_ASSERT_EQUAL_INT(8, ap->substeps);
    TEST_ASSERT_EQUAL_UINT(12u, (unsigned)sc_a.n_maneuvers);
    /* turn by heading change (signed) at a load factor: bank acos(1/n) */
    TEST_ASSERT_EQUAL_INT(MAN_TURN, (int)sc_a.maneuvers[2].kind);
    TEST_ASSERT_EQUAL_INT(1, sc_a.maneuvers[2].has_heading_change);
    CLOSE(-120.0 * SIM_DEG, sc_a.maneuvers[2].heading_change_rad);
    CLOSE(acos(1.0 / 2.5), sc_a.maneuvers[2].bank_rad);
    TEST_ASSERT_EQUAL_INT(1, sc_a.maneuvers[2].has_alt);
    CLOSE(8.0 * SIM_DEG, sc_a.maneuvers[2].max_fpa_rad);
    /* absolute heading, turning left */
    TEST_ASSERT_EQUAL_INT(-1, sc_a.maneuvers[3].direction);
    CLOSE(45.0 * SIM_DEG, sc_a.maneuvers[3].heading_rad);
    TEST_ASSERT_EQUAL_INT(0, sc_a.maneuvers[4].direction);     /* the shorter way */
    TEST_ASSERT_EQUAL_INT(3, sc_a.maneuvers[4].has_n_limits);
    TEST_ASSERT_EQUAL_INT(MAN_PULL, (int)sc_a.maneuvers[7].kind);
    CLOSE(0.2, sc_a.maneuvers[7].load_factor);                  /* a push-over */
    TEST_ASSERT_EQUAL_INT(MAN_ZIGZAG, (int)sc_a.maneuvers[9].kind);
    TEST_ASSERT_EQUAL_INT(3, sc_a.maneuvers[9].swings);
    TEST_ASSERT_EQUAL_INT(-1, sc_a.maneuvers[10].direction);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 400.0, sc_a.maneuvers[6].until_t_s);
    /* two jamming windows, gate on, best-estimate linearization, the largest seed */
    TEST_ASSERT_EQUAL_UINT(2u, (unsigned)sc_a.n_jam);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 500.5, sc_a.jam[1].start_s);
    TEST_ASSERT_EQUAL_INT(1, sc_a.gate_enabled);
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 4.5, sc_a.gate_sigma);
    TEST_ASSERT_EQUAL_INT(IGI_LIN_BEST_ESTIMATE, (int)sc_a.linearization);
    TEST_ASSERT_TRUE(sc_a.seed == UINT64_MAX);
    /* other unit spellings of the same quantities */
    CLOSE(0.1 * SIM_FT_PER_NMI, sc_a.sources[TS_TU].x0);
    CLOSE(1.0, sc_a.sources[TS_TU].q_density);                  /* (60 ft/sqrt(hr))^2 = 1 ft^2/s */
    CLOSE(1.388888888888889e-4, sc_a.sources[TS_TRU].beta_ps);
    CLOSE(60761.15, sc_a.sources[TS_DGE].corr_dist_ft);
    CLOSE(pow(2.42e-10, 2.0), sc_a.sources[TS_DXF].q_density);
    CLOSE(0.0111 * SIM_DEG, sc_a.sources[TS_XGY].x0);
    CLOSE(3.0e-4, sc_a.sources[TS_GSFX].x0);
    /* a drawn Markov scale factor takes its sigma as the spread */
    TEST_ASSERT_EQUAL_INT(SRC_MARKOV_TIME, (int)sc_a.sources[TS_EHSF].model);
    TEST_ASSERT_EQUAL_INT(1, sc_a.sources[TS_EHSF].draw_x0);
    CLOSE(0.03, sc_a.sources[TS_EHSF].sigma0);
    CLOSE(0.03 * SIM_DEG, sc_a.sources[TS_EPS_Z].sigma0);
    TEST_ASSERT_EQUAL_UINT(3u, (unsigned)sc_a.sources[TS_EPO].table_len);
}

/* ---- The constellation, each field at its own line ---------------------- */

static void test_constellation_other_than_3_planes_is_refused_at_its_line(void)
{
    char path[512];
    int line = write_variant("planes_4.yaml", "    planes: 3", "    planes: 4", path,
                             sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, line, "gps.constellation.planes",
                    "constellation has 3 planes");
}

static void test_constellation_other_than_8_satellites_per_plane_is_refused(void)
{
    char path[512];
    int line = write_variant("sats_6.yaml", "    sats_per_plane: 8", "    sats_per_plane: 6",
                             path, sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, line, "gps.constellation.sats_per_plane",
                    "8 satellites per plane");
}

static void test_constellation_period_of_an_orbit_inside_the_earth_is_refused(void)
{
    /* a = cbrt(GM (T/2pi)^2) equals the equatorial radius at T = 5069 s (WGS-84
     * GM, a): 5000 s is inside the earth, 5100 s just outside */
    char path[512];
    int line = write_variant("period_5000.yaml", "    period_s:", "    period_s: 5000", path,
                             sizeof path);
    expect_error_at(path, SCN_ERR_INVALID, line, "gps.constellation.period_s",
                    "lies inside the earth");
    (void)write_variant("period_5100.yaml", "    period_s:", "    period_s: 5100", path,
                        sizeof path);
    load_ok(path, &sc_a);
    TEST_ASSERT_DOUBLE_WITHIN(1e-9, 5100.0, sc_a.constellation.period_s);
}

/* ---- Lines kept for the driver's checks --------------------------------- */

/* Line (1-based) of the one line of the report's file starting with start. */
static int line_of(const char *start)
{
    char buf[1024];
    int line = 0, found = 0;
    FILE *fp = fopen(MISSION, "r");
    TEST_ASSERT_NOT_NULL(fp);
    while (fgets(buf, sizeof buf, fp) != NULL) {
        ++line;
        if (strncmp(buf, start, strlen(start)) == 0) {
            TEST_ASSERT_EQUAL_INT_MESSAGE(0, found, start);
            found = line;
        }
    }
    (void)fclose(fp);
    TEST_ASSERT_TRUE_MESSAGE(found > 0, start);
    return found;
}

static void test_duration_and_rate_lines_are_their_values_lines(void)
{
    load_ok(MISSION, &sc_a);
    TEST_ASSERT_EQUAL_INT(line_of("duration_s:"), sc_a.line_duration);
    TEST_ASSERT_EQUAL_INT(line_of("  rate_hz:"), sc_a.line_rate_hz);
    TEST_ASSERT_TRUE(sc_a.line_duration != sc_a.line_start);
}

/* ---- A path longer than the struct keeps is refused, not truncated ------ */

/* MISSION spelled with exactly len characters ("./" before the directory
 * "tools", one doubled '/' for an odd difference): the same file. */
static void padded_mission_path(char *buf, size_t buflen, size_t len)
{
    const char *rel = "tools/scenarios/f4_mission.yaml";
    size_t base = strlen(IGI_SOURCE_DIR) + 1 + strlen(rel), extra, used, i;
    TEST_ASSERT_TRUE(len >= base && len < buflen);
    extra = len - base;
    used = (size_t)snprintf(buf, buflen, "%s/", IGI_SOURCE_DIR);
    if (extra % 2 == 1) {
        buf[used++] = '/';
    }
    for (i = 0; i < extra / 2; ++i) {
        buf[used++] = '.';
        buf[used++] = '/';
    }
    (void)snprintf(buf + used, buflen - used, "%s", rel);
    TEST_ASSERT_EQUAL_INT((int)len, (int)strlen(buf));
}

static void test_scenario_path_too_long_is_refused_not_truncated(void)
{
    static char path[2 * SIM_PATH_MAX];
    padded_mission_path(path, sizeof path, SIM_PATH_MAX);
    memset(&sc_a, 0x3C, sizeof sc_a);
    memcpy(&sc_pattern, &sc_a, sizeof sc_a);
    TEST_ASSERT_EQUAL_INT(SCN_ERR_ARG, scenario_load(path, &sc_a, err, sizeof err));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(err, "path too long (512 characters, at most 511)"),
                                 err);
    TEST_ASSERT_EQUAL_MEMORY(&sc_pattern, &sc_a, sizeof sc_a);
    /* one character less fits, and is kept whole */
    padded_mission_path(path, sizeof path, SIM_PATH_MAX - 1);
    load_ok(path, &sc_a);
    TEST_ASSERT_EQUAL_STRING(path, sc_a.path);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_unknown_key_is_refused_with_file_line_field);
    RUN_TEST(test_unknown_maneuver_key_is_refused);
    RUN_TEST(test_unknown_error_source_is_refused);
    RUN_TEST(test_missing_required_field_is_reported_at_its_mapping);
    RUN_TEST(test_missing_error_source_is_refused);
    RUN_TEST(test_non_numeric_value_is_refused);
    RUN_TEST(test_quoted_number_is_refused_as_a_string);
    RUN_TEST(test_non_numeric_source_value_is_refused);
    RUN_TEST(test_negative_duration_is_refused);
    RUN_TEST(test_bank_of_90_deg_is_refused);
    RUN_TEST(test_start_altitude_below_minus_1000_ft_is_refused);
    RUN_TEST(test_maneuver_altitude_below_minus_1000_ft_is_refused);
    RUN_TEST(test_jamming_window_outside_mission_is_refused);
    RUN_TEST(test_statistics_windows_default_to_the_reports);
    RUN_TEST(test_statistics_section_sets_the_windows);
    RUN_TEST(test_baro_noise_and_filter_keys_default_to_the_firmwares);
    RUN_TEST(test_baro_noise_and_filter_keys_are_read_with_their_lines);
    RUN_TEST(test_baro_noise_and_filter_key_errors_name_line_and_field);
    RUN_TEST(test_statistics_section_errors_name_line_and_field);
    RUN_TEST(test_yaml_syntax_error_is_refused_with_its_line);
    RUN_TEST(test_duplicate_key_is_refused);
    RUN_TEST(test_unit_not_fitting_the_state_is_refused);
    RUN_TEST(test_model_not_allowed_for_the_state_is_refused);
    RUN_TEST(test_equation_for_another_state_is_refused);
    RUN_TEST(test_draw_without_spread_is_refused);
    RUN_TEST(test_table_with_decreasing_time_is_refused);
    RUN_TEST(test_missing_file_is_an_io_error_naming_the_file);
    RUN_TEST(test_null_arguments_are_refused);
    RUN_TEST(test_truncated_message_stays_terminated);
    RUN_TEST(test_number_nonzero_below_the_smallest_normal_double_is_refused);
    RUN_TEST(test_number_at_the_normal_limits_and_zero_is_accepted);
    RUN_TEST(test_number_beyond_the_largest_double_is_refused);
    RUN_TEST(test_number_not_in_decimal_notation_is_refused);
    RUN_TEST(test_number_message_quotes_a_long_literal_cut_to_64_characters);
    RUN_TEST(test_number_parser_null_arguments_are_refused);
    RUN_TEST(test_number_classes_in_a_file_are_refused_at_their_field);
    RUN_TEST(test_unit_conversion_beyond_the_double_range_is_refused);
    RUN_TEST(test_unit_conversion_below_the_normal_range_is_refused);
    RUN_TEST(test_densities_and_correlations_out_of_the_double_range_are_refused);
    RUN_TEST(test_markov_density_overflowing_only_midway_is_accepted);
    RUN_TEST(test_table_step_beyond_the_double_range_is_refused);
    RUN_TEST(test_integer_of_any_length_is_read_or_refused_by_its_value);
    RUN_TEST(test_long_literal_is_cut_on_a_character_boundary);
    RUN_TEST(test_draw_that_could_overflow_is_refused);
    RUN_TEST(test_section_2_5_equation_that_could_overflow_is_refused);
    RUN_TEST(test_report_scenario_with_an_overflowing_density_is_refused);
    RUN_TEST(test_report_scenario_has_the_report_start_and_mission);
    RUN_TEST(test_report_scenario_lists_all_54_states_with_table_2_5_models);
    RUN_TEST(test_enum_words_are_the_files_words_and_none_outside_the_enum);
    RUN_TEST(test_report_scenario_converts_table_2_5_units);
    RUN_TEST(test_report_scenario_prescribes_the_report_e_po_realization);
    RUN_TEST(test_initial_state_follows_section_2_5);
    RUN_TEST(test_initial_state_derives_from_drawn_values);
    RUN_TEST(test_initial_state_is_the_truth_models_section_2_5);
    RUN_TEST(test_section_2_5_keeps_the_lag_term_of_eq_2_6);
    RUN_TEST(test_random_scenario_is_the_same_mission_with_every_source_drawn);
    RUN_TEST(test_table_value_interpolates_linearly_and_holds_outside);
    RUN_TEST(test_format_error_words_late_checks_like_the_parser);
    RUN_TEST(test_full_file_reads_overrides_and_other_unit_spellings);
    RUN_TEST(test_constellation_other_than_3_planes_is_refused_at_its_line);
    RUN_TEST(test_constellation_other_than_8_satellites_per_plane_is_refused);
    RUN_TEST(test_constellation_period_of_an_orbit_inside_the_earth_is_refused);
    RUN_TEST(test_duration_and_rate_lines_are_their_values_lines);
    RUN_TEST(test_scenario_path_too_long_is_refused_not_truncated);
    return UNITY_END();
}
