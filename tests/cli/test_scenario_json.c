/*
 * test_scenario_json.c -- host_sim/scenario_json.c, the JSON form of a
 * loaded scenario (igi-sim --dump-scenario-json):
 *   - NULL arguments are refused (SCN_ERR_ARG) and write nothing;
 *   - a stream that cannot be written (opened for reading) is reported
 *     (SCN_ERR_IO);
 *   - on the report's case, the written text holds the values loaded,
 *     printed with %.17g (exact comparisons: the text is what printf makes
 *     of the loaded double).
 * The values against the YAML file, every number's round trip and the
 * command line are tests/cli/test_cli.py's cli_scenario_json_* cases.
 */
#include <stdio.h>
#include <string.h>

#include "scenario.h"
#include "scenario_json.h"
#include "unity.h"

#ifndef SCENARIO_JSON_FILE
#error "SCENARIO_JSON_FILE must name tools/scenarios/f4_mission.yaml"
#endif

static sim_scenario sc; /* ~100 kB: not on the stack */
static char text[1 << 20];

void setUp(void) {}
void tearDown(void) {}

static void load_case(void)
{
    char err[1024];
    TEST_ASSERT_EQUAL_INT_MESSAGE(SCN_OK, scenario_load(SCENARIO_JSON_FILE, &sc, err, sizeof err),
                                  err);
}

/* The text scenario_json_write puts on a temporary stream. */
static size_t write_to_text(void)
{
    FILE *fp = tmpfile();
    size_t n;
    TEST_ASSERT_NOT_NULL(fp);
    TEST_ASSERT_EQUAL_INT(SCN_OK, scenario_json_write(&sc, fp));
    rewind(fp);
    n = fread(text, 1, sizeof text - 1, fp);
    text[n] = '\0';
    (void)fclose(fp);
    return n;
}

static void test_null_arguments_are_refused_and_write_nothing(void)
{
    FILE *fp = tmpfile();
    TEST_ASSERT_NOT_NULL(fp);
    load_case();
    TEST_ASSERT_EQUAL_INT(SCN_ERR_ARG, scenario_json_write(NULL, fp));
    TEST_ASSERT_EQUAL_INT(SCN_ERR_ARG, scenario_json_write(&sc, NULL));
    TEST_ASSERT_EQUAL_INT(0L, ftell(fp));
    (void)fclose(fp);
}

static void test_a_stream_that_cannot_be_written_is_an_io_error(void)
{
    FILE *fp = fopen(SCENARIO_JSON_FILE, "r"); /* read-only: every write fails */
    TEST_ASSERT_NOT_NULL(fp);
    load_case();
    TEST_ASSERT_EQUAL_INT(SCN_ERR_IO, scenario_json_write(&sc, fp));
    (void)fclose(fp);
}

static void test_the_text_holds_the_loaded_values_with_17_digits(void)
{
    char want[128];
    size_t n;
    load_case();
    n = write_to_text();
    TEST_ASSERT_TRUE(n > 1000 && n < sizeof text - 1);
    TEST_ASSERT_EQUAL_INT('{', text[0]);
    TEST_ASSERT_EQUAL_INT('\n', text[n - 1]);
    (void)snprintf(want, sizeof want, "\"lat_rad\": %.17g,", sc.lat0_rad);
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(text, want), want);
    (void)snprintf(want, sizeof want, "\"XAy\": {");
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(text, want), want);
    (void)snprintf(want, sizeof want, "\"x0\": %.17g,", sc.sources[TS_XAY].x0);
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(strstr(text, "\"XAy\": {"), want), want);
    TEST_ASSERT_NOT_NULL(strstr(text, "\"linearization\": \"legacy\""));
    TEST_ASSERT_NOT_NULL(strstr(text, "\"type\": \"figure_eight\""));
    TEST_ASSERT_NOT_NULL(strstr(text, "\"seed\": 1977"));
    /* the statistics windows: the report's, as the file leaves them out */
    TEST_ASSERT_NOT_NULL(strstr(text, "\"pre_jamming_start_s\": 100,"));
    TEST_ASSERT_NOT_NULL(strstr(text, "\"report_times_s\": [\n      700,\n      800,"));
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_null_arguments_are_refused_and_write_nothing);
    RUN_TEST(test_a_stream_that_cannot_be_written_is_an_io_error);
    RUN_TEST(test_the_text_holds_the_loaded_values_with_17_digits);
    return UNITY_END();
}
