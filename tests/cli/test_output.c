/*
 * test_output.c -- host_sim/output.c, the all-or-nothing output set behind
 * igi-sim's "nothing written on failure, --out stays as it was":
 *   - a commit that fails half way (a final path is a non-empty directory,
 *     so its rename fails after earlier files were renamed) restores every
 *     pre-existing file byte for byte, removes the new ones and the
 *     directories the set created, and leaves no temporary or backup;
 *   - a successful commit replaces pre-existing files and leaves no backup;
 *   - out_set_open refuses a second output naming the same file (also when
 *     spelled "d//x" or "d/./x"), creating nothing.
 * Each test works in its own fresh directory under OUTPUT_TEST_DIR (the
 * build tree).  Comparisons are exact (bytes, names): no tolerance.
 */
#define _POSIX_C_SOURCE 200809L

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include "output.h"
#include "unity.h"

#ifndef OUTPUT_TEST_DIR
#error "OUTPUT_TEST_DIR must name a scratch directory in the build tree"
#endif

static char dir[OUT_PATH_MAX];
static out_set set;

/* rm -r of a scratch tree (depth-bounded: the tests nest at most 3 levels). */
static void remove_tree(const char *path, int depth)
{
    DIR *d;
    struct dirent *e;
    struct stat st;
    if (lstat(path, &st) != 0) {
        return;
    }
    if (!S_ISDIR(st.st_mode) || depth > 4) {
        (void)remove(path);
        return;
    }
    d = opendir(path);
    if (d != NULL) {
        while ((e = readdir(d)) != NULL) {
            char sub[OUT_PATH_MAX];
            if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) {
                continue;
            }
            (void)snprintf(sub, sizeof sub, "%s/%s", path, e->d_name);
            remove_tree(sub, depth + 1);
        }
        (void)closedir(d);
    }
    (void)rmdir(path);
}

static void path_in(char *buf, const char *name)
{
    TEST_ASSERT_EQUAL_INT(OUT_OK, out_path_join(buf, OUT_PATH_MAX, dir, name));
}

static void write_text(const char *name, const char *text)
{
    char p[OUT_PATH_MAX];
    FILE *fp;
    path_in(p, name);
    fp = fopen(p, "w");
    TEST_ASSERT_NOT_NULL(fp);
    (void)fputs(text, fp);
    TEST_ASSERT_EQUAL_INT(0, fclose(fp));
}

/* The whole content of DIR/name into buf (empty string when absent). */
static int read_text(const char *name, char *buf, size_t len)
{
    char p[OUT_PATH_MAX];
    FILE *fp;
    size_t n;
    path_in(p, name);
    buf[0] = '\0';
    fp = fopen(p, "r");
    if (fp == NULL) {
        return 0;
    }
    n = fread(buf, 1, len - 1, fp);
    buf[n] = '\0';
    (void)fclose(fp);
    return 1;
}

static int exists(const char *name)
{
    char p[OUT_PATH_MAX];
    struct stat st;
    path_in(p, name);
    return lstat(p, &st) == 0;
}

/* Number of entries of DIR/sub; *leftovers counts temporaries and backups. */
static int count_entries(const char *sub, int *leftovers)
{
    char p[OUT_PATH_MAX];
    DIR *d;
    struct dirent *e;
    int n = 0;
    path_in(p, sub);
    *leftovers = 0;
    d = opendir(p);
    TEST_ASSERT_NOT_NULL(d);
    while ((e = readdir(d)) != NULL) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) {
            continue;
        }
        n++;
        if (strstr(e->d_name, ".tmp-") != NULL || strstr(e->d_name, ".bak-") != NULL) {
            (*leftovers)++;
        }
    }
    (void)closedir(d);
    return n;
}

void setUp(void)
{
    static int serial = 0;
    (void)mkdir(OUTPUT_TEST_DIR, 0777);
    (void)snprintf(dir, sizeof dir, "%s/case%d", OUTPUT_TEST_DIR, ++serial);
    remove_tree(dir, 0);
    TEST_ASSERT_EQUAL_INT(0, mkdir(dir, 0777));
    out_set_init(&set);
}

void tearDown(void)
{
    out_set_abort(&set);
    remove_tree(dir, 0);
}

static FILE *open_out(const char *name)
{
    char p[OUT_PATH_MAX];
    FILE *fp = NULL;
    path_in(p, name);
    TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_OK, out_set_open(&set, p, &fp), set.msg);
    TEST_ASSERT_NOT_NULL(fp);
    return fp;
}

static void test_failed_commit_restores_every_preexisting_file_and_removes_new_ones(void)
{
    char buf[256], p[OUT_PATH_MAX];
    int left = 0;
    FILE *a, *b, *c, *e;
    write_text("a.csv", "old a\n");
    write_text("keep.txt", "keep\n");
    /* c.json is a non-empty directory: renaming a file over it fails (EISDIR)
     * after a.csv and b.csv were already renamed into place. */
    path_in(p, "c.json");
    TEST_ASSERT_EQUAL_INT(0, mkdir(p, 0777));
    write_text("c.json/inside.txt", "in the way\n");
    path_in(p, "newdir/deeper");
    TEST_ASSERT_EQUAL_INT(OUT_OK, out_set_mkdir(&set, p));
    a = open_out("a.csv");        /* pre-existing: backed up, renamed, must come back */
    b = open_out("b.csv");        /* new: renamed, must be removed again */
    c = open_out("c.json");       /* the rename that fails */
    e = open_out("newdir/deeper/e.txt");  /* not reached: its temporary must go */
    (void)fputs("new a\n", a);
    (void)fputs("new b\n", b);
    (void)fputs("new c\n", c);
    (void)fputs("new e\n", e);

    TEST_ASSERT_EQUAL_INT(OUT_ERR_IO, out_set_commit(&set));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(set.msg, "c.json"), set.msg);

    TEST_ASSERT_TRUE(read_text("a.csv", buf, sizeof buf));
    TEST_ASSERT_EQUAL_STRING("old a\n", buf);
    TEST_ASSERT_TRUE(read_text("keep.txt", buf, sizeof buf));
    TEST_ASSERT_EQUAL_STRING("keep\n", buf);
    TEST_ASSERT_TRUE(read_text("c.json/inside.txt", buf, sizeof buf));
    TEST_ASSERT_EQUAL_STRING("in the way\n", buf);
    TEST_ASSERT_FALSE(exists("b.csv"));
    TEST_ASSERT_FALSE(exists("newdir"));   /* created by the set, removed */
    /* a.csv, keep.txt, c.json and nothing else (no temporary, no backup) */
    TEST_ASSERT_EQUAL_INT(3, count_entries(".", &left));
    TEST_ASSERT_EQUAL_INT(0, left);
    TEST_ASSERT_EQUAL_INT(1, count_entries("c.json", &left));
}

static void test_successful_commit_replaces_files_and_leaves_no_backup(void)
{
    char buf[256];
    int left = 0;
    FILE *a, *b;
    write_text("a.csv", "old a\n");
    a = open_out("a.csv");
    b = open_out("b.csv");
    (void)fputs("new a\n", a);
    (void)fputs("new b\n", b);
    TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_OK, out_set_commit(&set), set.msg);
    TEST_ASSERT_TRUE(read_text("a.csv", buf, sizeof buf));
    TEST_ASSERT_EQUAL_STRING("new a\n", buf);
    TEST_ASSERT_TRUE(read_text("b.csv", buf, sizeof buf));
    TEST_ASSERT_EQUAL_STRING("new b\n", buf);
    TEST_ASSERT_EQUAL_INT(2, count_entries(".", &left));
    TEST_ASSERT_EQUAL_INT(0, left);
}

static void test_open_refuses_a_second_output_at_the_same_file(void)
{
    static const char *const spellings[] = {"/x.txt", "//x.txt", "/./x.txt"};
    char p[OUT_PATH_MAX];
    size_t i;
    int left = 0;
    FILE *fp = NULL;
    (void)open_out("x.txt");
    for (i = 0; i < sizeof spellings / sizeof spellings[0]; ++i) {
        FILE *dup = NULL;
        int k = snprintf(p, sizeof p, "%s%s", dir, spellings[i]);
        TEST_ASSERT_TRUE(k > 0 && (size_t)k < sizeof p);
        set.msg[0] = '\0';
        TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_ERR_DUP, out_set_open(&set, p, &dup), p);
        TEST_ASSERT_NULL(dup);
        TEST_ASSERT_NOT_NULL_MESSAGE(strstr(set.msg, "is the same file as"), set.msg);
    }
    TEST_ASSERT_EQUAL_INT(1, (int)set.n_files);
    /* only the first output's temporary exists */
    TEST_ASSERT_EQUAL_INT(1, count_entries(".", &left));
    TEST_ASSERT_EQUAL_INT(1, left);
    /* another name in the same directory is fine */
    path_in(p, "y.txt");
    TEST_ASSERT_EQUAL_INT(OUT_OK, out_set_open(&set, p, &fp));
}

static void test_open_refuses_a_path_without_a_file_name(void)
{
    char p[OUT_PATH_MAX];
    FILE *fp = NULL;
    int k = snprintf(p, sizeof p, "%s/", dir);
    TEST_ASSERT_TRUE(k > 0 && (size_t)k < sizeof p);
    TEST_ASSERT_EQUAL_INT(OUT_ERR_ARG, out_set_open(&set, p, &fp));
    TEST_ASSERT_NULL(fp);
    TEST_ASSERT_EQUAL_INT(0, (int)set.n_files);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_failed_commit_restores_every_preexisting_file_and_removes_new_ones);
    RUN_TEST(test_successful_commit_replaces_files_and_leaves_no_backup);
    RUN_TEST(test_open_refuses_a_second_output_at_the_same_file);
    RUN_TEST(test_open_refuses_a_path_without_a_file_name);
    return UNITY_END();
}
