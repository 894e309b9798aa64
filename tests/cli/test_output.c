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
#include <fcntl.h>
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
        if (strstr(e->d_name, ".igi-sim-tmp") != NULL ||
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
    /* the reason itself, not a guess */
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(set.msg, "No such file or directory"), set.msg);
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

/* The set of the crash tests: old a.csv, b.csv (the primary directory: one
 * journal) and sub/c.csv (another directory: a rename of its own), replaced
 * by "new ..." contents. */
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
static FILE *child_open(const char *name);

static int crash_fixture_commit(long crash_at, int remove_tmp_of_b)
{
    FILE *a = child_open("a.csv"), *b = child_open("b.csv"), *c = child_open("sub/c.csv");
    (void)fputs("new a\n", a);
    (void)fputs("new b\n", b);
    (void)fputs("new c\n", c);
    set.crash_at = crash_at;
    if (remove_tmp_of_b) {
        TEST_ASSERT_EQUAL_INT(0, remove(set.files[1].tmp_path));
    }
    return out_set_commit(&set);
}

/* The state of n names of DIR: 'o' all old, 'n' all new, 'm' mixed or
 * missing (contents "old X\n" / "new X\n", X the first letter). */
static char state_of(const char *const *names, size_t n)
{
    char buf[64], want[16];
    int n_old = 0, n_new = 0;
    size_t i;
    for (i = 0; i < n; ++i) {
        if (read_text(names[i], buf, sizeof buf)) {
            const char *base = strrchr(names[i], '/');
            char x = base != NULL ? base[1] : names[i][0];
            (void)snprintf(want, sizeof want, "old %c\n", x);
            n_old += strcmp(buf, want) == 0;
            (void)snprintf(want, sizeof want, "new %c\n", x);
            n_new += strcmp(buf, want) == 0;
        }
    }
    return n_old == (int)n ? 'o' : (n_new == (int)n ? 'n' : 'm');
}

static char crash_state(void)
{
    static const char *const names[] = {"a.csv", "b.csv"};
    return state_of(names, 2);
}

static char c_state(void)
{
    static const char *const names[] = {"sub/c.csv"};
    return state_of(names, 1);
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
        n += strcmp(e->d_name, ".igi-sim-commit") == 0;
    }
    (void)closedir(d);
    return n;
}

static void recover_in(const char *sub)
{
    char p[OUT_PATH_MAX], msg[OUT_MSG_MAX];
    path_in(p, sub);
    TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_OK, out_recover(p, msg, sizeof msg), msg);
}

/* In a forked child: open DIR/name into the global set, _exit(3) on failure
 * (no assertion: it would jump back into the test runner of the child). */
static FILE *child_open(const char *name)
{
    char p[OUT_PATH_MAX];
    FILE *fp = NULL;
    if (out_path_join(p, sizeof p, dir, name) != OUT_OK || out_set_open(&set, p, &fp) != OUT_OK) {
        _exit(3);
    }
    return fp;
}

/* Run crash_fixture_commit(k) in a child; 1 when it was killed, 0 when it
 * exited 0 (committed). */
static int crash_child(long k)
{
    int status = 0;
    pid_t pid;
    (void)fflush(NULL);
    pid = fork();
    TEST_ASSERT_TRUE(pid >= 0);
    if (pid == 0) {
        _exit(crash_fixture_commit(k, 0) == OUT_OK ? 0 : 1);
    }
    TEST_ASSERT_EQUAL_INT((int)pid, (int)waitpid(pid, &status, 0));
    if (WIFEXITED(status)) {
        TEST_ASSERT_EQUAL_INT(0, WEXITSTATUS(status));
        return 0;
    }
    TEST_ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    return 1;
}

static void fresh_dir(void)
{
    remove_tree(dir, 0);
    TEST_ASSERT_EQUAL_INT(0, mkdir(dir, 0777));
    out_set_init(&set);
}

/* Kill a child at every commit step k (3 syncs, journal written, journal
 * placed, 2 renames, journal removed, the rename in sub = 9), recover from
 * either directory first: a.csv and b.csv are all-old or all-new (all-new
 * once the journal was placed), sub/c.csv old or new on its own and new
 * only after the others; no debris. */
static void test_kill_at_every_commit_step_is_all_old_or_all_new_after_recovery(void)
{
    long k;
    int kills = 0, left = 0;
    for (k = 1; k <= 40; ++k) {
        char st;
        fresh_dir();
        crash_fixture_old();
        if (!crash_child(k)) {
            TEST_ASSERT_EQUAL_INT('n', crash_state());
            TEST_ASSERT_EQUAL_INT('n', c_state());
            break;
        }
        kills++;
        st = crash_state();
        TEST_ASSERT_TRUE_MESSAGE(st != 'm' || journal_count(".") == 1,
                                 "mixed outputs and no journal");
        TEST_ASSERT_TRUE_MESSAGE(c_state() == 'o' || st == 'n', "sub/c.csv before the others");
        if (k % 2 == 0) {
            recover_in(".");
            recover_in("sub");
        } else {
            recover_in("sub");
            recover_in(".");
        }
        TEST_ASSERT_TRUE_MESSAGE(crash_state() != 'm', "mixed after recovery");
        if (st != 'o' || k >= 5) { /* the journal was placed at step 5 */
            TEST_ASSERT_EQUAL_INT('n', crash_state());
        }
        TEST_ASSERT_TRUE(c_state() == 'o' || c_state() == 'n');
        TEST_ASSERT_EQUAL_INT(3, count_entries(".", &left)); /* a, b, sub */
        TEST_ASSERT_EQUAL_INT(0, left);
        TEST_ASSERT_EQUAL_INT(1, count_entries("sub", &left));
        TEST_ASSERT_EQUAL_INT(0, left);
    }
    TEST_ASSERT_EQUAL_INT(9, kills);
    out_set_init(&set);
}

static void test_rename_failing_after_the_decision_keeps_the_journal_for_recovery(void)
{
    char buf[64];
    int left = 0;
    crash_fixture_old();
    /* b's temporary vanishes: its rename fails after the journal decided. */
    TEST_ASSERT_EQUAL_INT(OUT_ERR_IO, crash_fixture_commit(0, 1));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(set.msg, "commit is incomplete"), set.msg);
    TEST_ASSERT_EQUAL_INT(1, journal_count("."));
    TEST_ASSERT_TRUE(read_text("a.csv", buf, sizeof buf));
    TEST_ASSERT_EQUAL_STRING("new a\n", buf);
    TEST_ASSERT_TRUE(read_text("sub/c.csv", buf, sizeof buf));
    TEST_ASSERT_EQUAL_STRING("old c\n", buf); /* not committed after the failure */
    /* The set ended (its lock is released): the next recovery finishes. */
    recover_in(".");
    recover_in("sub");
    TEST_ASSERT_EQUAL_INT(0, journal_count("."));
    TEST_ASSERT_EQUAL_INT(3, count_entries(".", &left));
    TEST_ASSERT_EQUAL_INT(0, left);
    TEST_ASSERT_EQUAL_INT(1, count_entries("sub", &left));
    TEST_ASSERT_EQUAL_INT(0, left);
}

/* DIR/sub/name with the given text, raw. */
static void write_raw(const char *name, const char *text, size_t len)
{
    char p[OUT_PATH_MAX];
    FILE *fp;
    path_in(p, name);
    fp = fopen(p, "wb");
    TEST_ASSERT_NOT_NULL(fp);
    TEST_ASSERT_EQUAL_INT((int)len, (int)fwrite(text, 1, len, fp));
    TEST_ASSERT_EQUAL_INT(0, fclose(fp));
}

/* A journal of format 2 in DIR/sub listing final names (complete or not). */
static void write_journal_by_hand(const char *sub, const char *const *names, size_t n,
                                  int complete)
{
    char text[2048], p[OUT_PATH_MAX];
    size_t len = 0, i;
    len += (size_t)snprintf(text + len, sizeof text - len, "igi-sim commit journal 2\n");
    for (i = 0; i < n; ++i) {
        len += (size_t)snprintf(text + len, sizeof text - len, "R %zu %s\n", strlen(names[i]),
                                names[i]);
    }
    if (complete) {
        len += (size_t)snprintf(text + len, sizeof text - len, "end\n");
    }
    TEST_ASSERT_TRUE(len < sizeof text);
    (void)snprintf(p, sizeof p, "%s/.igi-sim-commit", sub);
    write_raw(p, text, len);
}

static void test_recover_rolls_forward_a_journal_left_by_a_dead_writer(void)
{
    static const char *const names[] = {"x.csv"};
    char buf[64];
    int left = 0;
    write_text("x.csv", "old x\n");
    write_text(".x.csv.igi-sim-tmp", "new x\n");
    write_journal_by_hand(".", names, 1, 1);
    recover_in(".");
    TEST_ASSERT_TRUE(read_text("x.csv", buf, sizeof buf));
    TEST_ASSERT_EQUAL_STRING("new x\n", buf);
    TEST_ASSERT_EQUAL_INT(1, count_entries(".", &left));
    TEST_ASSERT_EQUAL_INT(0, left);
}

static void test_recover_drops_temporaries_without_a_journal(void)
{
    char buf[64];
    int left = 0;
    write_text("y.csv", "old y\n");
    write_text(".y.csv.igi-sim-tmp", "new y\n"); /* undecided: no journal */
    recover_in(".");
    TEST_ASSERT_TRUE(read_text("y.csv", buf, sizeof buf));
    TEST_ASSERT_EQUAL_STRING("old y\n", buf);
    TEST_ASSERT_EQUAL_INT(1, count_entries(".", &left));
    TEST_ASSERT_EQUAL_INT(0, left);
}

static void test_recover_refuses_and_keeps_a_malformed_journal(void)
{
    static const char *const names[] = {"x.csv"};
    char msg[OUT_MSG_MAX];
    int left = 0;
    write_text(".x.csv.igi-sim-tmp", "new x\n");
    write_journal_by_hand(".", names, 1, 0); /* no "end" line */
    TEST_ASSERT_EQUAL_INT(OUT_ERR_IO, out_recover(dir, msg, sizeof msg));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(msg, "not a complete igi-sim commit journal"), msg);
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(msg, ".igi-sim-commit'"), msg);
    TEST_ASSERT_EQUAL_INT(1, journal_count("."));
    TEST_ASSERT_EQUAL_INT(2, count_entries(".", &left)); /* the journal, the temporary */
}

/* Journals naming anything but a file of their own directory, or not a file
 * of this user, are refused and kept, and touch nothing: not a victim file
 * next door or elsewhere, not the directory's temporaries (which they might
 * still need).  The out_set refuses to write there too. */
static void test_recover_refuses_a_hostile_or_foreign_journal_and_touches_nothing(void)
{
    static const char *const bad[] = {"../victim.txt", "/victim.txt", "sub/victim.txt", "..",
                                      ".", ".v.igi-sim-tmp", ".igi-sim-commit"};
    char p[OUT_PATH_MAX], q[OUT_PATH_MAX], msg[OUT_MSG_MAX], buf[64];
    size_t i;
    int left = 0;
    FILE *fp = NULL;
    path_in(p, "shared");
    TEST_ASSERT_EQUAL_INT(0, mkdir(p, 0777));
    write_text("victim.txt", "precious\n");
    write_text("shared/.victim.txt.igi-sim-tmp", "bait\n");
    for (i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        write_journal_by_hand("shared", &bad[i], 1, 1);
        TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_ERR_IO, out_recover(p, msg, sizeof msg), bad[i]);
        TEST_ASSERT_NOT_NULL_MESSAGE(strstr(msg, "not a complete igi-sim commit journal"), msg);
    }
    /* The journal of the former design, by its name (it held absolute paths):
     * a missing primary copy and a victim elsewhere. */
    path_in(q, "victim.txt");
    {
        char text[OUT_PATH_MAX * 2 + 128];
        int n = snprintf(text, sizeof text,
                         "igi-sim commit journal 1\nJ 28 /nonexistent/.igi-sim-commit\n"
                         "R %zu %s %zu %s\nend\n", strlen(q), q, strlen(q), q);
        write_raw("shared/.igi-sim-commit-999999", text, (size_t)n);
    }
    path_in(q, "shared/.igi-sim-commit");
    TEST_ASSERT_EQUAL_INT(0, remove(q));
    TEST_ASSERT_EQUAL_INT(OUT_ERR_IO, out_recover(p, msg, sizeof msg));
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(msg, "unknown igi-sim commit journal"), msg);
    TEST_ASSERT_NOT_NULL_MESSAGE(strstr(msg, ".igi-sim-commit-999999"), msg);
    /* and a run writing there is refused before creating anything */
    path_in(q, "shared/out.csv");
    TEST_ASSERT_EQUAL_INT(OUT_ERR_IO, out_set_open(&set, q, &fp));
    TEST_ASSERT_NULL(fp);
    TEST_ASSERT_TRUE(read_text("victim.txt", buf, sizeof buf));
    TEST_ASSERT_EQUAL_STRING("precious\n", buf);
    TEST_ASSERT_TRUE(exists("shared/.victim.txt.igi-sim-tmp"));
    TEST_ASSERT_TRUE(exists("shared/.igi-sim-commit-999999"));
    TEST_ASSERT_FALSE(exists("shared/out.csv"));
    TEST_ASSERT_EQUAL_INT(2, count_entries("shared", &left));
    path_in(q, "shared/.igi-sim-commit-999999");
    TEST_ASSERT_EQUAL_INT(0, remove(q));
    /* A journal that is a symbolic link, or a file of another user. */
    {
        static const char *const ok[] = {"victim.txt"};
        char target[OUT_PATH_MAX];
        write_journal_by_hand(".", ok, 1, 1); /* DIR/.igi-sim-commit, outside shared */
        path_in(target, ".igi-sim-commit");
        path_in(q, "shared/.igi-sim-commit");
        TEST_ASSERT_EQUAL_INT(0, symlink(target, q));
        TEST_ASSERT_EQUAL_INT(OUT_ERR_IO, out_recover(p, msg, sizeof msg));
        TEST_ASSERT_NOT_NULL_MESSAGE(strstr(msg, "not a file of this user"), msg);
        TEST_ASSERT_EQUAL_INT(0, remove(q));
        TEST_ASSERT_EQUAL_INT(0, remove(target));
        write_journal_by_hand("shared", ok, 1, 1);
        if (geteuid() == 0) { /* only root can give a file away */
            TEST_ASSERT_EQUAL_INT(0, chown(q, 65534, 65534));
            TEST_ASSERT_EQUAL_INT(OUT_ERR_IO, out_recover(p, msg, sizeof msg));
            TEST_ASSERT_NOT_NULL_MESSAGE(strstr(msg, "not a file of this user"), msg);
        }
    }
    TEST_ASSERT_TRUE(read_text("victim.txt", buf, sizeof buf));
    TEST_ASSERT_EQUAL_STRING("precious\n", buf);
}

/* Only igi-sim's own names are debris: files of this user named
 * ".<name>.igi-sim-tmp" or ".igi-sim-commit.tmp".  A user's backups and
 * notes that look like the former ".tmp-<pid>" / ".bak-<pid>" debris stay,
 * and so do links, directories and other users' files with the tag. */
static void test_recover_removes_only_igi_sims_own_stale_temporaries(void)
{
    static const char *const keep[] = {"keep.txt", ".bashrc.bak-2024", ".notes.tmp-20240101",
                                       ".x.tmp-1", ".igi-sim-tmp", "x.igi-sim-tmp",
                                       ".x.igi-sim-tmp-1"};
    char msg[OUT_MSG_MAX], p[OUT_PATH_MAX], q[OUT_PATH_MAX];
    size_t i;
    int left = 0, n_keep = (int)(sizeof keep / sizeof keep[0]);
    write_text(".a.csv.igi-sim-tmp", "x\n");
    write_text(".igi-sim-commit.tmp", "x\n");
    for (i = 0; i < sizeof keep / sizeof keep[0]; ++i) {
        write_text(keep[i], "x\n");
    }
    path_in(p, ".d.igi-sim-tmp");
    TEST_ASSERT_EQUAL_INT(0, mkdir(p, 0777));
    path_in(q, ".l.igi-sim-tmp");
    TEST_ASSERT_EQUAL_INT(0, symlink("keep.txt", q));
    n_keep += 2;
    if (geteuid() == 0) {
        write_text(".f.igi-sim-tmp", "x\n");
        path_in(q, ".f.igi-sim-tmp");
        TEST_ASSERT_EQUAL_INT(0, chown(q, 65534, 65534));
        n_keep++;
    }
    TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_OK, out_recover(dir, msg, sizeof msg), msg);
    TEST_ASSERT_FALSE(exists(".a.csv.igi-sim-tmp"));
    TEST_ASSERT_FALSE(exists(".igi-sim-commit.tmp"));
    for (i = 0; i < sizeof keep / sizeof keep[0]; ++i) {
        TEST_ASSERT_TRUE_MESSAGE(exists(keep[i]), keep[i]);
    }
    TEST_ASSERT_EQUAL_INT(n_keep, count_entries(".", &left));
    path_in(p, "missing");
    TEST_ASSERT_EQUAL_INT(OUT_OK, out_recover(p, msg, sizeof msg));
    TEST_ASSERT_EQUAL_INT(OUT_ERR_ARG, out_recover(NULL, msg, sizeof msg));
    TEST_ASSERT_EQUAL_INT(OUT_ERR_ARG, out_recover(dir, msg, 0));
}

/* An interrupted, decided commit whose writer's PID is still taken (here a
 * zombie: kill(pid, 0) succeeds) is recovered before a newer commit writes
 * there, and never replayed over the newer outputs later. */
static void test_journal_of_a_pid_still_taken_is_never_replayed_over_newer_outputs(void)
{
    static const char *const names[] = {"a.csv", "b.csv"};
    char msg[OUT_MSG_MAX];
    int status = 0, left = 0;
    FILE *a, *b;
    pid_t pid;
    write_text("a.csv", "old a\n");
    write_text("b.csv", "old b\n");
    (void)fflush(NULL);
    pid = fork();
    TEST_ASSERT_TRUE(pid >= 0);
    if (pid == 0) {
        a = child_open("a.csv");
        b = child_open("b.csv");
        (void)fputs("new a\n", a);
        (void)fputs("new b\n", b);
        set.crash_at = 4; /* 2 syncs, journal written, journal placed: decided */
        _exit(out_set_commit(&set) == OUT_OK ? 0 : 1);
    }
    {
        /* dead, but not reaped: the PID stays taken */
        siginfo_t info;
        memset(&info, 0, sizeof info);
        TEST_ASSERT_EQUAL_INT(0, waitid(P_PID, (id_t)pid, &info, WEXITED | WNOWAIT));
    }
    TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_OK, out_recover(dir, msg, sizeof msg), msg);
    a = open_out("a.csv");
    b = open_out("b.csv");
    (void)fputs("newer a\n", a);
    (void)fputs("newer b\n", b);
    TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_OK, out_set_commit(&set), set.msg);
    TEST_ASSERT_EQUAL_INT((int)pid, (int)waitpid(pid, &status, 0));
    TEST_ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_OK, out_recover(dir, msg, sizeof msg), msg);
    {
        char buf[64];
        TEST_ASSERT_TRUE(read_text(names[0], buf, sizeof buf));
        TEST_ASSERT_EQUAL_STRING("newer a\n", buf);
        TEST_ASSERT_TRUE(read_text(names[1], buf, sizeof buf));
        TEST_ASSERT_EQUAL_STRING("newer b\n", buf);
    }
    TEST_ASSERT_EQUAL_INT(2, count_entries(".", &left));
    TEST_ASSERT_EQUAL_INT(0, left);
}

/* Flat copy of DIR/from into DIR/to (every file, hidden ones too). */
static void copy_flat(const char *from, const char *to)
{
    char p[OUT_PATH_MAX], q[OUT_PATH_MAX], buf[256];
    DIR *d;
    struct dirent *e;
    path_in(p, to);
    TEST_ASSERT_EQUAL_INT(0, mkdir(p, 0777));
    path_in(p, from);
    d = opendir(p);
    TEST_ASSERT_NOT_NULL(d);
    while ((e = readdir(d)) != NULL) {
        if (e->d_name[0] == '.' && (e->d_name[1] == '\0' || strcmp(e->d_name, "..") == 0)) {
            continue;
        }
        (void)snprintf(p, sizeof p, "%s/%s", from, e->d_name);
        (void)snprintf(q, sizeof q, "%s/%s", to, e->d_name);
        TEST_ASSERT_TRUE(read_text(p, buf, sizeof buf));
        write_text(q, buf);
    }
    (void)closedir(d);
}

/* Commit in DIR/res killed after its first rename (a new, b old: mixed). */
static void mixed_res(void)
{
    int status = 0;
    pid_t pid;
    char p[OUT_PATH_MAX];
    path_in(p, "res");
    TEST_ASSERT_EQUAL_INT(0, mkdir(p, 0777));
    write_text("res/a.csv", "old a\n");
    write_text("res/b.csv", "old b\n");
    (void)fflush(NULL);
    pid = fork();
    TEST_ASSERT_TRUE(pid >= 0);
    if (pid == 0) {
        FILE *a = child_open("res/a.csv"), *b = child_open("res/b.csv");
        (void)fputs("new a\n", a);
        (void)fputs("new b\n", b);
        set.crash_at = 5; /* decided, a renamed */
        _exit(out_set_commit(&set) == OUT_OK ? 0 : 1);
    }
    TEST_ASSERT_EQUAL_INT((int)pid, (int)waitpid(pid, &status, 0));
    TEST_ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
}

static char res_state(const char *sub)
{
    char a[OUT_PATH_MAX], b[OUT_PATH_MAX];
    const char *names[2];
    (void)snprintf(a, sizeof a, "%s/a.csv", sub);
    (void)snprintf(b, sizeof b, "%s/b.csv", sub);
    names[0] = a;
    names[1] = b;
    return state_of(names, 2);
}

static void test_moved_output_directory_is_recovered_where_it_is_now(void)
{
    char p[OUT_PATH_MAX], q[OUT_PATH_MAX];
    int left = 0;
    mixed_res();
    TEST_ASSERT_EQUAL_INT('m', res_state("res"));
    path_in(p, "res");
    path_in(q, "moved");
    TEST_ASSERT_EQUAL_INT(0, rename(p, q));
    recover_in("moved");
    TEST_ASSERT_EQUAL_INT('n', res_state("moved"));
    TEST_ASSERT_EQUAL_INT(2, count_entries("moved", &left));
    TEST_ASSERT_EQUAL_INT(0, left);
}

static void test_copied_output_directory_is_recovered_without_touching_the_original(void)
{
    int left = 0;
    mixed_res();
    copy_flat("res", "backup");
    TEST_ASSERT_EQUAL_INT(4, count_entries("res", &left)); /* a, b, b's temporary, journal */
    recover_in("backup");
    TEST_ASSERT_EQUAL_INT('n', res_state("backup"));
    TEST_ASSERT_EQUAL_INT(2, count_entries("backup", &left));
    TEST_ASSERT_EQUAL_INT(0, left);
    /* the original is as the crash left it, then recovered on its own */
    TEST_ASSERT_EQUAL_INT('m', res_state("res"));
    TEST_ASSERT_EQUAL_INT(4, count_entries("res", &left));
    recover_in("res");
    TEST_ASSERT_EQUAL_INT('n', res_state("res"));
}

/* While a set writes in a directory (it holds the lock), another process
 * can neither recover it nor open an output there: OUT_ERR_BUSY. */
static void test_a_directory_being_written_is_refused_to_another_process(void)
{
    int status = 0;
    pid_t pid;
    (void)open_out("a.csv");
    (void)fflush(NULL);
    pid = fork();
    TEST_ASSERT_TRUE(pid >= 0);
    if (pid == 0) {
        char msg[OUT_MSG_MAX], p[OUT_PATH_MAX];
        out_set other;
        FILE *fp = NULL;
        int code = 0;
        /* the inherited descriptors share the parent's lock: drop them */
        size_t i;
        for (i = 0; i < set.n_dirs; ++i) {
            (void)close(set.dirs[i].fd);
        }
        out_set_init(&other);
        code |= out_recover(dir, msg, sizeof msg) != OUT_ERR_BUSY;
        code |= (strstr(msg, "another igi-sim run is writing in") == NULL) << 1;
        code |= (out_path_join(p, sizeof p, dir, "b.csv") != OUT_OK) << 4;
        code |= (out_set_open(&other, p, &fp) != OUT_ERR_BUSY) << 2;
        code |= (fp != NULL) << 3;
        _exit(code);
    }
    TEST_ASSERT_EQUAL_INT((int)pid, (int)waitpid(pid, &status, 0));
    TEST_ASSERT_TRUE(WIFEXITED(status));
    TEST_ASSERT_EQUAL_INT(0, WEXITSTATUS(status));
    TEST_ASSERT_FALSE(exists(".b.csv.igi-sim-tmp"));
    TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_OK, out_set_commit(&set), set.msg);
    TEST_ASSERT_TRUE(exists("a.csv"));
}

/* A directory whose absolute path is longer than PATH_MAX (4096), reached
 * by relative paths: outputs open, and a commit killed once decided is
 * finished by the recovery (the journal holds names, not paths). */
static void test_commit_in_a_directory_deeper_than_path_max_is_recovered(void)
{
    static char level[201];
    char msg[OUT_MSG_MAX], buf[64];
    int cwd = open(".", O_RDONLY | O_DIRECTORY), i, depth = 0, status = 0;
    size_t abs_len = 0;
    pid_t pid;
    char real[4096];
    TEST_ASSERT_TRUE(cwd >= 0);
    TEST_ASSERT_NOT_NULL(realpath(dir, real));
    abs_len = strlen(real);
    memset(level, 'L', 200);
    TEST_ASSERT_EQUAL_INT(0, chdir(dir));
    while (abs_len <= 4200) {
        TEST_ASSERT_EQUAL_INT(0, mkdir(level, 0777));
        TEST_ASSERT_EQUAL_INT(0, chdir(level));
        abs_len += 201;
        depth++;
    }
    for (i = 0; i < 2; ++i) {
        FILE *fp = fopen(i == 0 ? "a.csv" : "b.csv", "w");
        TEST_ASSERT_NOT_NULL(fp);
        (void)fputs(i == 0 ? "old a\n" : "old b\n", fp);
        TEST_ASSERT_EQUAL_INT(0, fclose(fp));
    }
    (void)fflush(NULL);
    pid = fork();
    TEST_ASSERT_TRUE(pid >= 0);
    if (pid == 0) {
        FILE *a = NULL, *b = NULL;
        if (out_set_open(&set, "a.csv", &a) != OUT_OK || out_set_open(&set, "b.csv", &b) != OUT_OK) {
            _exit(3);
        }
        (void)fputs("new a\n", a);
        (void)fputs("new b\n", b);
        set.crash_at = 4; /* decided, nothing renamed */
        _exit(out_set_commit(&set) == OUT_OK ? 0 : 1);
    }
    TEST_ASSERT_EQUAL_INT((int)pid, (int)waitpid(pid, &status, 0));
    TEST_ASSERT_TRUE_MESSAGE(WIFSIGNALED(status), "the outputs could not be opened");
    TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_OK, out_recover(".", msg, sizeof msg), msg);
    for (i = 0; i < 2; ++i) {
        FILE *fp = fopen(i == 0 ? "a.csv" : "b.csv", "r");
        size_t n;
        TEST_ASSERT_NOT_NULL(fp);
        n = fread(buf, 1, sizeof buf - 1, fp);
        buf[n] = '\0';
        (void)fclose(fp);
        TEST_ASSERT_EQUAL_STRING(i == 0 ? "new a\n" : "new b\n", buf);
        TEST_ASSERT_EQUAL_INT(0, remove(i == 0 ? "a.csv" : "b.csv"));
    }
    for (; depth > 0; --depth) {
        TEST_ASSERT_EQUAL_INT(0, chdir(".."));
        TEST_ASSERT_EQUAL_INT(0, rmdir(level));
    }
    TEST_ASSERT_EQUAL_INT(0, fchdir(cwd));
    (void)close(cwd);
}

/* Names igi-sim keeps for itself are no output names. */
static void test_open_refuses_a_reserved_name(void)
{
    static const char *const names[] = {".igi-sim-commit", ".igi-sim-commit.tmp",
                                        ".x.igi-sim-tmp", ".."};
    char p[OUT_PATH_MAX];
    size_t i;
    for (i = 0; i < sizeof names / sizeof names[0]; ++i) {
        FILE *fp = NULL;
        path_in(p, names[i]);
        TEST_ASSERT_EQUAL_INT_MESSAGE(OUT_ERR_PATH, out_set_open(&set, p, &fp), names[i]);
        TEST_ASSERT_NULL(fp);
        set.msg[0] = '\0';
    }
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
    RUN_TEST(test_recover_rolls_forward_a_journal_left_by_a_dead_writer);
    RUN_TEST(test_recover_drops_temporaries_without_a_journal);
    RUN_TEST(test_recover_refuses_and_keeps_a_malformed_journal);
    RUN_TEST(test_recover_refuses_a_hostile_or_foreign_journal_and_touches_nothing);
    RUN_TEST(test_recover_removes_only_igi_sims_own_stale_temporaries);
    RUN_TEST(test_journal_of_a_pid_still_taken_is_never_replayed_over_newer_outputs);
    RUN_TEST(test_moved_output_directory_is_recovered_where_it_is_now);
    RUN_TEST(test_copied_output_directory_is_recovered_without_touching_the_original);
    RUN_TEST(test_a_directory_being_written_is_refused_to_another_process);
    RUN_TEST(test_commit_in_a_directory_deeper_than_path_max_is_recovered);
    RUN_TEST(test_open_refuses_a_reserved_name);
    return UNITY_END();
}
