/*
 * test_output.c -- host_sim/output.c, the all-or-nothing, crash-safe output
 * set behind igi-sim's "nothing written on failure, --out stays as it was":
 *   - a commit refused before it is decided (a final name became a
 *     non-empty directory) leaves every pre-existing file byte for byte,
 *     removes the temporaries and the directories the set created, and
 *     leaves no temporary or journal;
 *   - a successful commit replaces pre-existing files and leaves nothing;
 *   - a process killed at every commit step (fork, the IGI_SIM_TEST_CRASH_AT
 *     hook) leaves all-old or all-new final names, or a journal with which
 *     out_recover makes them all-new, and out_recover leaves no debris;
 *   - a rename failing after the commit is decided keeps the journal, and
 *     out_recover finishes; a journal whose primary copy is missing is
 *     undone; a malformed journal is refused and kept;
 *   - out_recover removes the stale temporaries of dead writers only;
 *   - out_set_open refuses a second output naming the same file (spelled
 *     "d//x" or "d/./x", or a hard link), an input (also through a link),
 *     a directory, a path without a file name, creating nothing;
 *   - out_set_mkdir of any depth is undone by out_set_abort.
 * Each test works in its own fresh directory under OUTPUT_TEST_DIR (the
 * build tree).  Comparisons are exact (bytes, names): no tolerance.
 */
#define _XOPEN_SOURCE 700

#include <dirent.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "output.h"
#include "unity.h"

#ifndef OUTPUT_TEST_DIR
#error "OUTPUT_TEST_DIR must name a scratch directory in the build tree"
#endif

static char dir[OUT_PATH_MAX];
static out_set set;

/* rm -r of a scratch tree (depth-bounded: the deepest test nests 40 levels). */
static void remove_tree(const char *path, int depth)
{
    DIR *d;
    struct dirent *e;
    struct stat st;
    if (lstat(path, &st) != 0) {
        return;
    }
    if (!S_ISDIR(st.st_mode) || depth > 48) {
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
        if (strstr(e->d_name, ".tmp-") != NULL || strstr(e->d_name, ".bak-") != NULL ||
            strncmp(e->d_name, ".igi-sim-commit", 15) == 0) {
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

static void test_commit_refused_before_deciding_leaves_every_preexisting_file(void)
{
    char buf[256], p[OUT_PATH_MAX];
    int left = 0;
    FILE *a, *b, *c, *e;
    write_text("a.csv", "old a\n");
    write_text("keep.txt", "keep\n");
    path_in(p, "newdir/deeper");
    TEST_ASSERT_EQUAL_INT(OUT_OK, out_set_mkdir(&set, p));
    a = open_out("a.csv");        /* pre-existing: must stay */
    b = open_out("b.csv");        /* new: must not appear */
    c = open_out("c.json");       /* becomes a directory during the run */
    e = open_out("newdir/deeper/e.txt");  /* its temporary and directories must go */
    /* c.json turns into a non-empty directory after it was opened: renaming a
     * file over it would fail after the commit is decided, so the commit is
     * refused before. */
    path_in(p, "c.json");
    TEST_ASSERT_EQUAL_INT(0, mkdir(p, 0777));
    write_text("c.json/inside.txt", "in the way\n");
    (void)fputs("new a\n", a);
    (void)fputs("new b\n", b);
    (void)fputs("new c\n", c);
    (void)fputs("new e\n", e);

    TEST_ASSERT_EQUAL_INT(OUT_ERR_IO, out_set_commit(&set));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(set.msg, "c.json"), set.msg);
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(set.msg, "is a directory"), set.msg);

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
    TEST_ASSERT_EQUAL_INT(OUT_ERR_PATH, out_set_open(&set, p, &fp));
    TEST_ASSERT_NULL(fp);
    TEST_ASSERT_EQUAL_INT(0, (int)set.n_files);
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(set.msg, "ends in '/'"), set.msg);
}

/* 1 when a file of that name exists in dir (the path given). */
static int exists_at(const char *path)
{
    struct stat st;
    return lstat(path, &st) == 0;
}

static void test_open_refuses_a_directory_and_a_missing_directory(void)
{
    char p[OUT_PATH_MAX];
    int left = 0;
    FILE *fp = NULL;
    path_in(p, "sub");
    TEST_ASSERT_EQUAL_INT(0, mkdir(p, 0777));
    TEST_ASSERT_EQUAL_INT(OUT_ERR_PATH, out_set_open(&set, p, &fp));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(set.msg, "is a directory"), set.msg);
    set.msg[0] = '\0';
    path_in(p, "missing/x.txt");
    TEST_ASSERT_EQUAL_INT(OUT_ERR_PATH, out_set_open(&set, p, &fp));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(set.msg, "no such directory"), set.msg);
    TEST_ASSERT_NULL(fp);
    TEST_ASSERT_EQUAL_INT(0, (int)set.n_files);
    TEST_ASSERT_EQUAL_INT(1, count_entries(".", &left)); /* sub only */
    TEST_ASSERT_EQUAL_INT(0, left);
}

static void test_open_refuses_an_input_also_through_links(void)
{
    static const char *const names[] = {"scn.yaml", "./scn.yaml", "sym.yaml", "hard.yaml"};
    char scn[OUT_PATH_MAX], p[OUT_PATH_MAX], buf[64];
    size_t i;
    int left = 0;
    write_text("scn.yaml", "input\n");
    path_in(scn, "scn.yaml");
    path_in(p, "sym.yaml");
    TEST_ASSERT_EQUAL_INT(0, symlink(scn, p));
    path_in(p, "hard.yaml");
    TEST_ASSERT_EQUAL_INT(0, link(scn, p));
    TEST_ASSERT_EQUAL_INT(OUT_OK, out_set_add_input(&set, scn));
    for (i = 0; i < sizeof names / sizeof names[0]; ++i) {
        FILE *fp = NULL;
        path_in(p, names[i]);
        set.msg[0] = '\0';
        TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_ERR_INPUT, out_set_open(&set, p, &fp), p);
        TEST_ASSERT_NULL(fp);
        TEST_ASSERT_NOT_NULL_MESSAGE(strstr(set.msg, "is the scenario file"), set.msg);
    }
    TEST_ASSERT_TRUE(read_text("scn.yaml", buf, sizeof buf));
    TEST_ASSERT_EQUAL_STRING("input\n", buf);
    TEST_ASSERT_EQUAL_INT(3, count_entries(".", &left)); /* scn, sym, hard */
    TEST_ASSERT_EQUAL_INT(0, left);
}

static void test_add_input_refuses_a_missing_file_and_too_many(void)
{
    char p[OUT_PATH_MAX];
    int i;
    path_in(p, "absent.yaml");
    TEST_ASSERT_EQUAL_INT(OUT_ERR_IO, out_set_add_input(&set, p));
    TEST_ASSERT_EQUAL_INT(OUT_ERR_ARG, out_set_add_input(&set, NULL));
    write_text("in.yaml", "x\n");
    path_in(p, "in.yaml");
    for (i = 0; i < OUT_MAX_INPUTS; ++i) {
        TEST_ASSERT_EQUAL_INT(OUT_OK, out_set_add_input(&set, p));
    }
    TEST_ASSERT_EQUAL_INT(OUT_ERR_ARG, out_set_add_input(&set, p));
}

static void test_open_refuses_a_hard_link_of_an_earlier_output(void)
{
    char p[OUT_PATH_MAX], q[OUT_PATH_MAX];
    FILE *fp = NULL;
    write_text("x.txt", "old\n");
    path_in(p, "x.txt");
    path_in(q, "y.txt");
    TEST_ASSERT_EQUAL_INT(0, link(p, q));
    (void)open_out("x.txt");
    TEST_ASSERT_EQUAL_INT(OUT_ERR_DUP, out_set_open(&set, q, &fp));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(set.msg, "is the same file as output"), set.msg);
    TEST_ASSERT_NULL(fp);
}

/* 40 new levels (more than any fixed small table) are all removed. */
static void test_abort_removes_every_new_directory_of_any_depth(void)
{
    char p[OUT_PATH_MAX];
    size_t len;
    int i, left = 0;
    FILE *fp;
    path_in(p, "d0");
    len = strlen(p);
    for (i = 1; i < 40; ++i) {
        int k = snprintf(p + len, sizeof p - len, "/d%d", i);
        TEST_ASSERT_TRUE(k > 0 && (size_t)k < sizeof p - len);
        len += (size_t)k;
    }
    TEST_ASSERT_EQUAL_INT(OUT_OK, out_set_mkdir(&set, p));
    TEST_ASSERT_TRUE(exists_at(p));
    TEST_ASSERT_EQUAL_INT(OUT_OK, out_path_join(p + len, sizeof p - len, "", "f.txt"));
    TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_OK, out_set_open(&set, p, &fp), set.msg);
    out_set_abort(&set);
    TEST_ASSERT_FALSE(exists("d0"));
    TEST_ASSERT_EQUAL_INT(0, count_entries(".", &left));
}

static void test_mkdir_beyond_its_table_is_refused_before_creating(void)
{
    char p[OUT_PATH_MAX];
    int i;
    for (i = 0; i < OUT_MAX_MKDIR; ++i) {
        char name[16];
        (void)snprintf(name, sizeof name, "m%d", i);
        path_in(p, name);
        TEST_ASSERT_EQUAL_INT(OUT_OK, out_set_mkdir(&set, p));
    }
    path_in(p, "one_too_many");
    TEST_ASSERT_EQUAL_INT(OUT_ERR_ARG, out_set_mkdir(&set, p));
    TEST_ASSERT_FALSE(exists("one_too_many"));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(set.msg, "too many output directories"), set.msg);
    out_set_abort(&set);
    TEST_ASSERT_FALSE(exists("m0"));
}

static void test_mkdir_refuses_a_file_in_the_way(void)
{
    char p[OUT_PATH_MAX];
    write_text("afile", "x\n");
    path_in(p, "afile/sub");
    TEST_ASSERT_EQUAL_INT(OUT_ERR_PATH, out_set_mkdir(&set, p));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(set.msg, "afile"), set.msg);
    TEST_ASSERT_EQUAL_INT(OUT_ERR_ARG, out_set_mkdir(&set, ""));
}

/* The set of the crash tests: old a.csv, b.csv, sub/c.csv (two directories:
 * two journal copies), replaced by "new ..." contents. */
static void crash_fixture_old(void)
{
    char p[OUT_PATH_MAX];
    path_in(p, "sub");
    (void)mkdir(p, 0777);
    write_text("a.csv", "old a\n");
    write_text("b.csv", "old b\n");
    write_text("sub/c.csv", "old c\n");
}

/* Open, write and commit the crash set; returns the commit's status. */
static int crash_fixture_commit(long crash_at, int remove_tmp_of_b)
{
    FILE *a = open_out("a.csv"), *b = open_out("b.csv"), *c = open_out("sub/c.csv");
    (void)fputs("new a\n", a);
    (void)fputs("new b\n", b);
    (void)fputs("new c\n", c);
    set.crash_at = crash_at;
    if (remove_tmp_of_b) {
        TEST_ASSERT_EQUAL_INT(0, remove(set.files[1].tmp_path));
    }
    return out_set_commit(&set);
}

/* 'o' all old, 'n' all new, 'm' mixed or missing. */
static char crash_state(void)
{
    static const char *const names[] = {"a.csv", "b.csv", "sub/c.csv"};
    static const char *const olds[] = {"old a\n", "old b\n", "old c\n"};
    static const char *const news[] = {"new a\n", "new b\n", "new c\n"};
    char buf[64];
    int n_old = 0, n_new = 0;
    size_t i;
    for (i = 0; i < 3; ++i) {
        if (read_text(names[i], buf, sizeof buf)) {
            n_old += strcmp(buf, olds[i]) == 0;
            n_new += strcmp(buf, news[i]) == 0;
        }
    }
    return n_old == 3 ? 'o' : (n_new == 3 ? 'n' : 'm');
}

static int journal_count(const char *sub)
{
    char p[OUT_PATH_MAX];
    DIR *d;
    struct dirent *e;
    int n = 0;
    path_in(p, sub);
    d = opendir(p);
    TEST_ASSERT_NOT_NULL(d);
    while ((e = readdir(d)) != NULL) {
        n += strncmp(e->d_name, ".igi-sim-commit-", 16) == 0;
    }
    (void)closedir(d);
    return n;
}

static void recover_both(void)
{
    char p[OUT_PATH_MAX], msg[OUT_MSG_MAX];
    TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_OK, out_recover(dir, msg, sizeof msg), msg);
    path_in(p, "sub");
    TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_OK, out_recover(p, msg, sizeof msg), msg);
}

/* Kill a child at every commit step k (3 syncs, 2 journal writes, 2 journal
 * renames, 3 renames, 2 journal removals = 12), recover from either
 * directory first, and check all-old / all-new and no debris. */
static void test_kill_at_every_commit_step_is_all_old_or_all_new_after_recovery(void)
{
    long k;
    int kills = 0, left = 0;
    for (k = 1; k <= 40; ++k) {
        int status = 0;
        char st;
        pid_t pid;
        remove_tree(dir, 0);
        TEST_ASSERT_EQUAL_INT(0, mkdir(dir, 0777));
        crash_fixture_old();
        out_set_init(&set);
        (void)fflush(NULL);
        pid = fork();
        TEST_ASSERT_TRUE(pid >= 0);
        if (pid == 0) {
            _exit(crash_fixture_commit(k, 0) == OUT_OK ? 0 : 1);
        }
        TEST_ASSERT_EQUAL_INT((int)pid, (int)waitpid(pid, &status, 0));
        if (WIFEXITED(status)) {
            TEST_ASSERT_EQUAL_INT(0, WEXITSTATUS(status));
            TEST_ASSERT_EQUAL_INT('n', crash_state());
            break;
        }
        TEST_ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
        kills++;
        st = crash_state();
        TEST_ASSERT_TRUE_MESSAGE(st != 'm' || journal_count(".") + journal_count("sub") > 0,
                                 "mixed outputs and no journal");
        if (k % 2 == 0) {
            recover_both();
        } else {
            char p[OUT_PATH_MAX], msg[OUT_MSG_MAX];
            path_in(p, "sub"); /* the secondary directory first */
            TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_OK, out_recover(p, msg, sizeof msg), msg);
            TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_OK, out_recover(dir, msg, sizeof msg), msg);
        }
        TEST_ASSERT_TRUE_MESSAGE(crash_state() != 'm', "mixed after recovery");
        if (st != 'o') { /* new or mixed: the commit was decided */
            TEST_ASSERT_EQUAL_INT('n', crash_state());
        }
        TEST_ASSERT_EQUAL_INT(3, count_entries(".", &left)); /* a, b, sub */
        TEST_ASSERT_EQUAL_INT(0, left);
        TEST_ASSERT_EQUAL_INT(1, count_entries("sub", &left));
        TEST_ASSERT_EQUAL_INT(0, left);
    }
    TEST_ASSERT_EQUAL_INT(12, kills);
    out_set_init(&set);
}

static void test_rename_failing_after_the_decision_keeps_the_journal_for_recovery(void)
{
    char buf[64];
    crash_fixture_old();
    /* b's temporary vanishes: its rename fails after the journal decided. */
    TEST_ASSERT_EQUAL_INT(OUT_ERR_IO, crash_fixture_commit(0, 1));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(set.msg, "commit is incomplete"), set.msg);
    TEST_ASSERT_EQUAL_INT(1, journal_count("."));
    TEST_ASSERT_EQUAL_INT(1, journal_count("sub"));
    TEST_ASSERT_TRUE(read_text("a.csv", buf, sizeof buf));
    TEST_ASSERT_EQUAL_STRING("new a\n", buf);
    /* The journal's writer (this process) is alive: recovery leaves it. */
    recover_both();
    TEST_ASSERT_EQUAL_INT(1, journal_count("."));
}

/* A journal of a dead writer, written by hand: its PID is a reaped child. */
static long dead_pid(void)
{
    int status = 0;
    pid_t pid;
    (void)fflush(NULL);
    pid = fork();
    TEST_ASSERT_TRUE(pid >= 0);
    if (pid == 0) {
        _exit(0);
    }
    TEST_ASSERT_EQUAL_INT((int)pid, (int)waitpid(pid, &status, 0));
    return (long)pid;
}

static void write_journal_by_hand(const char *sub, long pid, const char *primary_dir,
                                  const char *tmp_name, const char *final_name, int complete)
{
    char p[OUT_PATH_MAX], name[64], abs_dir[4096], abs_primary[4096];
    FILE *fp;
    path_in(p, sub);
    TEST_ASSERT_NOT_NULL(realpath(p, abs_dir));
    TEST_ASSERT_NOT_NULL(realpath(primary_dir, abs_primary));
    (void)snprintf(name, sizeof name, "%s/.igi-sim-commit-%ld", sub, pid);
    path_in(p, name);
    fp = fopen(p, "w");
    TEST_ASSERT_NOT_NULL(fp);
    (void)fprintf(fp, "igi-sim commit journal 1\n");
    (void)fprintf(fp, "J %zu %s/.igi-sim-commit-%ld\n",
                  strlen(abs_primary) + 17 + (size_t)snprintf(NULL, 0, "%ld", pid),
                  abs_primary, pid);
    (void)fprintf(fp, "R %zu %s/%s %zu %s/%s\n", strlen(abs_dir) + 1 + strlen(tmp_name),
                  abs_dir, tmp_name, strlen(abs_dir) + 1 + strlen(final_name), abs_dir,
                  final_name);
    if (complete) {
        (void)fputs("end\n", fp);
    }
    TEST_ASSERT_EQUAL_INT(0, fclose(fp));
}

static void test_recover_rolls_forward_a_decided_journal_of_a_dead_writer(void)
{
    char tmp[64], buf[64];
    int left = 0;
    long pid = dead_pid();
    write_text("x.csv", "old x\n");
    (void)snprintf(tmp, sizeof tmp, ".x.csv.tmp-%ld", pid);
    write_text(tmp, "new x\n");
    write_journal_by_hand(".", pid, dir, tmp, "x.csv", 1);
    {
        char msg[OUT_MSG_MAX];
        TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_OK, out_recover(dir, msg, sizeof msg), msg);
    }
    TEST_ASSERT_TRUE(read_text("x.csv", buf, sizeof buf));
    TEST_ASSERT_EQUAL_STRING("new x\n", buf);
    TEST_ASSERT_EQUAL_INT(1, count_entries(".", &left));
    TEST_ASSERT_EQUAL_INT(0, left);
}

static void test_recover_undoes_a_journal_whose_primary_copy_is_missing(void)
{
    char tmp[64], buf[64], primary[OUT_PATH_MAX], msg[OUT_MSG_MAX], p[OUT_PATH_MAX];
    int left = 0;
    long pid = dead_pid();
    path_in(p, "sub");
    TEST_ASSERT_EQUAL_INT(0, mkdir(p, 0777));
    path_in(primary, "primary");
    TEST_ASSERT_EQUAL_INT(0, mkdir(primary, 0777)); /* no journal copy in it */
    write_text("sub/y.csv", "old y\n");
    (void)snprintf(tmp, sizeof tmp, "sub/.y.csv.tmp-%ld", pid);
    write_text(tmp, "new y\n");
    write_journal_by_hand("sub", pid, primary, tmp + 4, "y.csv", 1);
    TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_OK, out_recover(p, msg, sizeof msg), msg);
    TEST_ASSERT_TRUE(read_text("sub/y.csv", buf, sizeof buf));
    TEST_ASSERT_EQUAL_STRING("old y\n", buf);
    TEST_ASSERT_EQUAL_INT(1, count_entries("sub", &left));
    TEST_ASSERT_EQUAL_INT(0, left);
}

static void test_recover_refuses_and_keeps_a_malformed_journal(void)
{
    char tmp[64], msg[OUT_MSG_MAX];
    int left = 0;
    long pid = dead_pid();
    (void)snprintf(tmp, sizeof tmp, ".x.csv.tmp-%ld", pid);
    write_text(tmp, "new x\n");
    write_journal_by_hand(".", pid, dir, tmp, "x.csv", 0); /* no "end" line */
    TEST_ASSERT_EQUAL_INT(OUT_ERR_IO, out_recover(dir, msg, sizeof msg));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(msg, "not a complete igi-sim commit journal"), msg);
    TEST_ASSERT_EQUAL_INT(1, journal_count("."));
    TEST_ASSERT_EQUAL_INT(2, count_entries(".", &left)); /* the journal, the temporary */
}

static void test_recover_removes_only_stale_debris_of_dead_writers(void)
{
    static const char *const keep[] = {"keep.txt", "notes.tmp-1", ".x.tmp-", ".tmp-5",
                                       ".x.tmp-12a"};
    char name[64], msg[OUT_MSG_MAX], p[OUT_PATH_MAX];
    long dead = dead_pid();
    size_t i;
    int left = 0;
    (void)snprintf(name, sizeof name, ".a.csv.tmp-%ld", dead);
    write_text(name, "x\n");
    (void)snprintf(name, sizeof name, ".b.csv.bak-%ld", dead);
    write_text(name, "x\n");
    (void)snprintf(name, sizeof name, ".igi-sim-commit.tmp-%ld", dead);
    write_text(name, "x\n");
    (void)snprintf(name, sizeof name, ".c.csv.tmp-%ld", (long)getpid()); /* alive */
    write_text(name, "x\n");
    for (i = 0; i < sizeof keep / sizeof keep[0]; ++i) {
        write_text(keep[i], "x\n");
    }
    TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_OK, out_recover(dir, msg, sizeof msg), msg);
    TEST_ASSERT_EQUAL_INT(6, count_entries(".", &left));
    TEST_ASSERT_TRUE(exists(name));
    for (i = 0; i < sizeof keep / sizeof keep[0]; ++i) {
        TEST_ASSERT_TRUE_MESSAGE(exists(keep[i]), keep[i]);
    }
    path_in(p, "missing");
    TEST_ASSERT_EQUAL_INT(OUT_OK, out_recover(p, msg, sizeof msg));
    TEST_ASSERT_EQUAL_INT(OUT_ERR_ARG, out_recover(NULL, msg, sizeof msg));
    TEST_ASSERT_EQUAL_INT(OUT_ERR_ARG, out_recover(dir, msg, 0));
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_commit_refused_before_deciding_leaves_every_preexisting_file);
    RUN_TEST(test_successful_commit_replaces_files_and_leaves_no_backup);
    RUN_TEST(test_open_refuses_a_second_output_at_the_same_file);
    RUN_TEST(test_open_refuses_a_path_without_a_file_name);
    RUN_TEST(test_open_refuses_a_directory_and_a_missing_directory);
    RUN_TEST(test_open_refuses_an_input_also_through_links);
    RUN_TEST(test_add_input_refuses_a_missing_file_and_too_many);
    RUN_TEST(test_open_refuses_a_hard_link_of_an_earlier_output);
    RUN_TEST(test_abort_removes_every_new_directory_of_any_depth);
    RUN_TEST(test_mkdir_beyond_its_table_is_refused_before_creating);
    RUN_TEST(test_mkdir_refuses_a_file_in_the_way);
    RUN_TEST(test_kill_at_every_commit_step_is_all_old_or_all_new_after_recovery);
    RUN_TEST(test_rename_failing_after_the_decision_keeps_the_journal_for_recovery);
    RUN_TEST(test_recover_rolls_forward_a_decided_journal_of_a_dead_writer);
    RUN_TEST(test_recover_undoes_a_journal_whose_primary_copy_is_missing);
    RUN_TEST(test_recover_refuses_and_keeps_a_malformed_journal);
    RUN_TEST(test_recover_removes_only_stale_debris_of_dead_writers);
    return UNITY_END();
}
