/*
 * fuzz_scenario.c -- the scenario loader (host_sim/scenario.c) on arbitrary
 * bytes.  The input goes to a temporary file, then scenario_load (built
 * without FUZZ_SCENARIO_SETS) or scenario_load_with (built with it: the
 * input's first line, split at ';', is the list of --set strings, up to
 * SCN_MAX_SETS + 1 of them so that the limit is exercised too; the rest is
 * the file).  Properties (scenario.h): the return code is one documented;
 * on an error *out is byte for byte as before and err is a NUL-terminated,
 * non-empty message naming the file ("FILE:LINE: ...") or the set ("--set
 * '...'"); on success, loading the same file again gives the same bytes.
 */
#define _POSIX_C_SOURCE 200809L
#include <string.h>
#include <unistd.h>

#include "fuzz.h"
#include "scenario.h"

#define FUZZ_ERR_LEN 512

static char tmp_path[64];

/* The file the input is written to: one per process, removed at exit. */
static void remove_tmp(void)
{
    (void)remove(tmp_path);
}

static const char *tmp_file(void)
{
    if (tmp_path[0] == '\0') {
        int fd;
        memcpy(tmp_path, "/tmp/igi-fuzz-scenario-XXXXXX", sizeof "/tmp/igi-fuzz-scenario-XXXXXX");
        fd = mkstemp(tmp_path);
        FUZZ_CHECK(fd >= 0, "a temporary file");
        (void)close(fd);
        (void)atexit(remove_tmp);
    }
    return tmp_path;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static sim_scenario out, before, again;
    static const char *sets[SCN_MAX_SETS + 1];
    char err[FUZZ_ERR_LEN];
    const uint8_t *body = data;
    size_t body_len = size, n_sets = 0;
    const char *path = tmp_file();
    FILE *fp;
    int rc;

#ifdef FUZZ_SCENARIO_SETS
    {
        static char set_text[4096];
        size_t i, k = 0, start = 0;
        const uint8_t *nl = memchr(data, '\n', size);
        size_t line_len = (nl != NULL) ? (size_t)(nl - data) : size;
        if (line_len >= sizeof set_text) {
            line_len = sizeof set_text - 1u;
        }
        for (i = 0; i <= line_len && n_sets <= SCN_MAX_SETS; ++i) {
            if (i == line_len || data[i] == ';') {
                set_text[k++] = '\0';
                sets[n_sets++] = &set_text[start];
                start = k;
            } else {
                set_text[k++] = (data[i] == '\0') ? ' ' : (char)data[i];
            }
        }
        body = (nl != NULL) ? nl + 1 : data + size;
        body_len = size - (size_t)(body - data);
    }
#endif
    fp = fopen(path, "wb");
    FUZZ_CHECK(fp != NULL, "the temporary file opens");
    FUZZ_CHECK(fwrite(body, 1u, body_len, fp) == body_len, "the temporary file is written");
    FUZZ_CHECK(fclose(fp) == 0, "the temporary file is closed");

    memset(&out, 0x5A, sizeof out);
    memcpy(&before, &out, sizeof out);
    memset(err, 0x5A, sizeof err);
    rc = scenario_load_with(path, n_sets > 0 ? sets : NULL, n_sets, &out, err, sizeof err);
    FUZZ_CHECK(rc == SCN_OK || rc == SCN_ERR_IO || rc == SCN_ERR_SYNTAX ||
               rc == SCN_ERR_INVALID || (rc == SCN_ERR_ARG && n_sets > SCN_MAX_SETS),
               "a documented return code");
    if (rc != SCN_OK) {
        FUZZ_CHECK(memcmp(&out, &before, sizeof out) == 0, "*out untouched on an error");
        FUZZ_CHECK(memchr(err, '\0', sizeof err) != NULL && err[0] != '\0',
                   "a NUL-terminated message");
        FUZZ_CHECK(rc == SCN_ERR_ARG || strncmp(err, path, strlen(path)) == 0 ||
                   strncmp(err, "--set '", 7u) == 0, "the message names the file or the set");
        return 0;
    }
    memset(&again, 0x5A, sizeof again);
    rc = scenario_load_with(path, n_sets > 0 ? sets : NULL, n_sets, &again, err, sizeof err);
    FUZZ_CHECK(rc == SCN_OK && memcmp(&out, &again, sizeof out) == 0,
               "the same file loads to the same bytes");
    return 0;
}
