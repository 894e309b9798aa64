/*
 * replay_main.c -- the regression replay of a harness without libFuzzer:
 * every file named on the command line, and every regular file of every
 * directory named (in name order), goes once through
 * LLVMFuzzerTestOneInput.  A broken property aborts (FUZZ_CHECK); an
 * unreadable argument is an error (exit 1); an empty corpus too, so that a
 * moved directory cannot pass unseen.
 */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <string.h>
#include <sys/stat.h>

#include "fuzz.h"

#define REPLAY_MAX_FILES 4096
#define REPLAY_PATH_MAX 4096

static int replay_file(const char *path)
{
    FILE *fp = fopen(path, "rb");
    uint8_t *buf;
    long len;
    size_t got;
    if (fp == NULL) {
        (void)fprintf(stderr, "replay: %s: cannot open\n", path);
        return -1;
    }
    if (fseek(fp, 0L, SEEK_END) != 0 || (len = ftell(fp)) < 0 || fseek(fp, 0L, SEEK_SET) != 0) {
        (void)fprintf(stderr, "replay: %s: cannot read\n", path);
        (void)fclose(fp);
        return -1;
    }
    buf = malloc((size_t)len + 1u);   /* +1: a valid pointer for an empty file */
    if (buf == NULL) {
        (void)fprintf(stderr, "replay: %s: out of memory\n", path);
        (void)fclose(fp);
        return -1;
    }
    got = fread(buf, 1u, (size_t)len, fp);
    (void)fclose(fp);   /* read only: nothing to lose */
    if (got != (size_t)len) {
        (void)fprintf(stderr, "replay: %s: short read\n", path);
        free(buf);
        return -1;
    }
    (void)LLVMFuzzerTestOneInput(buf, got);
    free(buf);
    return 0;
}

static int cmp_names(const void *a, const void *b)
{
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

/* Replay every regular file of dir; the count replayed, or -1. */
static long replay_dir(const char *dir)
{
    static char *names[REPLAY_MAX_FILES];
    char path[REPLAY_PATH_MAX];
    size_t n = 0, i;
    long done = 0;
    struct dirent *e;
    DIR *d = opendir(dir);
    if (d == NULL) {
        (void)fprintf(stderr, "replay: %s: cannot open the directory\n", dir);
        return -1;
    }
    while ((e = readdir(d)) != NULL && n < REPLAY_MAX_FILES) {
        if (e->d_name[0] != '.') {
            names[n] = malloc(strlen(e->d_name) + 1u);
            if (names[n] == NULL) {
                break;
            }
            memcpy(names[n], e->d_name, strlen(e->d_name) + 1u);
            n++;
        }
    }
    (void)closedir(d);
    qsort(names, n, sizeof names[0], cmp_names);
    for (i = 0; i < n; ++i) {
        struct stat st;
        int w = snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        if (done >= 0 && w > 0 && (size_t)w < sizeof path && stat(path, &st) == 0 &&
            S_ISREG(st.st_mode)) {
            done = (replay_file(path) == 0) ? done + 1 : -1;
        }
        free(names[i]);
    }
    return done;
}

int main(int argc, char **argv)
{
    long total = 0;
    int i;
    for (i = 1; i < argc; ++i) {
        struct stat st;
        long n;
        if (stat(argv[i], &st) != 0) {
            (void)fprintf(stderr, "replay: %s: no such file or directory\n", argv[i]);
            return 1;
        }
        n = S_ISDIR(st.st_mode) ? replay_dir(argv[i]) : (replay_file(argv[i]) == 0 ? 1 : -1);
        if (n < 0) {
            return 1;
        }
        total += n;
    }
    if (total == 0) {
        (void)fprintf(stderr, "replay: no input replayed\n");
        return 1;
    }
    (void)printf("replay: %ld input(s), every property held\n", total);
    return 0;
}
