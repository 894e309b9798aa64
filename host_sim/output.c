/*
 * output.c -- all-or-nothing output files (temporary + journal + rename),
 * crash recovery, CSV and JSON writers.  See output.h.
 */
#define _XOPEN_SOURCE 700 /* realpath, fsync */

#include "output.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#define JOURNAL_NAME ".igi-sim-commit-"      /* + writer's PID: a complete journal */
#define JOURNAL_TMP ".igi-sim-commit.tmp-"   /* + PID: one being written (debris) */
#define JOURNAL_HEAD "igi-sim commit journal 1\n"
#define PID_DIGITS_MAX 10                    /* a decimal pid_t */
#define RECOVER_MAX_JOURNALS 1000            /* per directory and call: bounds the scan */

static void set_msg(out_set *s, const char *what, const char *path, int err)
{
    if (s->msg[0] != '\0') {
        return; /* keep the first error */
    }
    if (err != 0) {
        (void)snprintf(s->msg, sizeof s->msg, "%s '%s': %s", what, path, strerror(err));
    } else {
        (void)snprintf(s->msg, sizeof s->msg, "%s '%s'", what, path);
    }
}

/* A path refused as an output (the user's choice, not an I/O fault)? */
static int path_errno(int err)
{
    return err == EACCES || err == EPERM || err == EROFS || err == ENOTDIR || err == ENOENT ||
           err == EISDIR || err == EEXIST || err == ENAMETOOLONG || err == ELOOP;
}

/* Test hook: the k-th commit step kills the process (output.h). */
static void step(out_set *s)
{
    s->step++;
    if (s->crash_at > 0 && s->step == s->crash_at) {
        (void)raise(SIGKILL);
    }
}

void out_set_init(out_set *s)
{
    const char *hook;
    if (s == NULL) {
        return;
    }
    memset(s, 0, sizeof *s);
    hook = getenv("IGI_SIM_TEST_CRASH_AT");
    if (hook != NULL) {
        char *end = NULL;
        long k = strtol(hook, &end, 10);
        s->crash_at = (end != hook && *end == '\0' && k > 0) ? k : 0;
    }
}

int out_path_join(char *buf, size_t buflen, const char *dir, const char *name)
{
    int k;
    size_t dl;
    if (buf == NULL || buflen == 0 || dir == NULL || name == NULL) {
        return OUT_ERR_ARG;
    }
    dl = strlen(dir);
    if (dl > 0 && dir[dl - 1] == '/') {
        k = snprintf(buf, buflen, "%s%s", dir, name);
    } else {
        k = snprintf(buf, buflen, "%s/%s", dir, name);
    }
    if (k < 0 || (size_t)k >= buflen) {
        return OUT_ERR_ARG;
    }
    return OUT_OK;
}

static int is_dir(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

int out_set_add_input(out_set *s, const char *path)
{
    struct stat st;
    size_t len;
    if (s == NULL || path == NULL || s->n_inputs >= OUT_MAX_INPUTS) {
        return OUT_ERR_ARG;
    }
    len = strlen(path);
    if (len >= OUT_PATH_MAX) {
        return OUT_ERR_ARG;
    }
    if (stat(path, &st) != 0) {
        set_msg(s, "cannot stat input", path, errno);
        return OUT_ERR_IO;
    }
    s->in_dev[s->n_inputs] = (unsigned long long)st.st_dev;
    s->in_ino[s->n_inputs] = (unsigned long long)st.st_ino;
    memcpy(s->in_path[s->n_inputs], path, len + 1);
    s->n_inputs++;
    return OUT_OK;
}

int out_set_mkdir(out_set *s, const char *dir)
{
    out_dir_chain *c;
    size_t len, i;
    int made_any = 0;
    if (s == NULL || dir == NULL || dir[0] == '\0') {
        return OUT_ERR_ARG;
    }
    len = strlen(dir);
    if (len >= OUT_PATH_MAX) {
        set_msg(s, "path too long", dir, 0);
        return OUT_ERR_ARG;
    }
    if (s->n_chains >= OUT_MAX_MKDIR) {
        set_msg(s, "too many output directories at", dir, 0);
        return OUT_ERR_ARG; /* before creating anything */
    }
    c = &s->chains[s->n_chains];
    memset(c->made, 0, sizeof c->made);
    memcpy(c->path, dir, len + 1);
    c->len = len;
    /* Walk the prefixes "a", "a/b", ... and create the missing ones. */
    for (i = 1; i <= len; ++i) {
        if (c->path[i] == '/' || c->path[i] == '\0') {
            char saved = c->path[i];
            c->path[i] = '\0';
            if (!is_dir(c->path)) {
                int rc = OUT_OK;
                if (mkdir(c->path, 0777) != 0 && errno != EEXIST) {
                    int err = errno;
                    set_msg(s, "cannot create directory", c->path, err);
                    rc = path_errno(err) ? OUT_ERR_PATH : OUT_ERR_IO;
                } else if (!is_dir(c->path)) {
                    set_msg(s, "not a directory", c->path, 0);
                    rc = OUT_ERR_PATH;
                } else {
                    c->made[i] = 1;
                    made_any = 1;
                }
                if (rc != OUT_OK) {
                    c->path[i] = saved;
                    s->n_chains += (size_t)made_any; /* what was made goes at abort */
                    return rc;
                }
            }
            c->path[i] = saved;
        }
    }
    s->n_chains += (size_t)made_any;
    return OUT_OK;
}

/* Identity of the directory part of path (".": no slash) and its resolved
 * absolute path.  Returns 1 when known (the directory can be stat()ed). */
static int dir_identity(const char *path, size_t dlen, out_file *f)
{
    char dir[OUT_PATH_MAX];
    char abs_path[PATH_MAX];
    struct stat st;
    if (dlen == 0) {
        dir[0] = '.';
        dir[1] = '\0';
    } else {
        memcpy(dir, path, dlen);
        dir[dlen] = '\0';
    }
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
        return 0;
    }
    if (realpath(dir, abs_path) == NULL || strlen(abs_path) >= sizeof f->abs_dir) {
        return 0;
    }
    memcpy(f->abs_dir, abs_path, strlen(abs_path) + 1);
    f->dir_dev = (unsigned long long)st.st_dev;
    f->dir_ino = (unsigned long long)st.st_ino;
    return 1;
}

/* Does f name the same file as an earlier output of the set? */
static const out_file *find_same(const out_set *s, const out_file *f)
{
    size_t i;
    for (i = 0; i < s->n_files; ++i) {
        const out_file *g = &s->files[i];
        if (f->have_file_id && g->have_file_id && f->file_dev == g->file_dev &&
            f->file_ino == g->file_ino) {
            return g;
        }
        if (f->have_dir_id && g->have_dir_id) {
            if (f->dir_dev == g->dir_dev && f->dir_ino == g->dir_ino &&
                strcmp(f->final_path + f->base_off, g->final_path + g->base_off) == 0) {
                return g;
            }
        } else if (strcmp(f->final_path, g->final_path) == 0) {
            return g;
        }
    }
    return NULL;
}

/* The input f's existing final file is (links resolved), or NULL. */
static const char *find_input(const out_set *s, const out_file *f)
{
    size_t i;
    for (i = 0; f->have_file_id && i < s->n_inputs; ++i) {
        if (f->file_dev == s->in_dev[i] && f->file_ino == s->in_ino[i]) {
            return s->in_path[i];
        }
    }
    return NULL;
}

int out_set_open(out_set *s, const char *final_path, FILE **fp)
{
    out_file *f;
    const out_file *same;
    const char *input;
    const char *slash;
    struct stat st;
    size_t dlen;
    int k;
    if (s == NULL || final_path == NULL || fp == NULL || final_path[0] == '\0') {
        return OUT_ERR_ARG;
    }
    if (s->n_files >= OUT_MAX_FILES) {
        set_msg(s, "too many output files at", final_path, 0);
        return OUT_ERR_ARG;
    }
    if (strlen(final_path) >= OUT_PATH_MAX) {
        set_msg(s, "path too long", final_path, 0);
        return OUT_ERR_ARG;
    }
    f = &s->files[s->n_files];
    memset(f, 0, sizeof *f);
    memcpy(f->final_path, final_path, strlen(final_path) + 1);
    /* Temporary in the same directory, so that rename() is atomic. */
    slash = strrchr(final_path, '/');
    dlen = (slash != NULL) ? (size_t)(slash - final_path) + 1 : 0;
    f->base_off = dlen;
    if (final_path[dlen] == '\0') {
        set_msg(s, "not a file name (ends in '/')", final_path, 0);
        return OUT_ERR_PATH;
    }
    f->have_dir_id = dir_identity(final_path, dlen, f);
    if (!f->have_dir_id) {
        set_msg(s, "no such directory for", final_path, 0);
        return OUT_ERR_PATH;
    }
    if (stat(final_path, &st) == 0) {
        if (S_ISDIR(st.st_mode)) {
            set_msg(s, "output is a directory:", final_path, 0);
            return OUT_ERR_PATH;
        }
        f->have_file_id = 1;
        f->file_dev = (unsigned long long)st.st_dev;
        f->file_ino = (unsigned long long)st.st_ino;
    }
    input = find_input(s, f);
    if (input != NULL) {
        if (s->msg[0] == '\0') {
            (void)snprintf(s->msg, sizeof s->msg,
                           "output '%s' is the scenario file '%s' (an input): give the output "
                           "another path",
                           final_path, input);
        }
        return OUT_ERR_INPUT;
    }
    same = find_same(s, f);
    if (same != NULL) {
        if (s->msg[0] != '\0') {
            /* keep the first error */
        } else if (strcmp(final_path, same->final_path) == 0) {
            (void)snprintf(s->msg, sizeof s->msg,
                           "output '%s' is the same file as an earlier output (given twice): "
                           "give each output its own path",
                           final_path);
        } else {
            (void)snprintf(s->msg, sizeof s->msg,
                           "output '%s' is the same file as output '%s': give each output "
                           "its own path",
                           final_path, same->final_path);
        }
        return OUT_ERR_DUP;
    }
    k = snprintf(f->tmp_path, sizeof f->tmp_path, "%.*s.%s.tmp-%ld", (int)dlen, final_path,
                 final_path + dlen, (long)getpid());
    if (k < 0 || (size_t)k >= sizeof f->tmp_path ||
        strlen(f->abs_dir) + 1 + strlen(f->tmp_path + dlen) >= OUT_ABS_MAX) {
        set_msg(s, "path too long", final_path, 0);
        return OUT_ERR_ARG;
    }
    f->fp = fopen(f->tmp_path, "w");
    if (f->fp == NULL) {
        int err = errno;
        set_msg(s, "cannot create", f->tmp_path, err);
        return path_errno(err) ? OUT_ERR_PATH : OUT_ERR_IO;
    }
    s->n_files++;
    *fp = f->fp;
    return OUT_OK;
}

void out_set_fail(out_set *s, const char *what)
{
    if (s == NULL) {
        return;
    }
    s->failed = 1;
    if (s->msg[0] == '\0' && what != NULL) {
        (void)snprintf(s->msg, sizeof s->msg, "%s", what);
    }
}

/* Flush, sync and close every stream (sync: the data is on disk before a
 * journal can make it visible). */
static void close_all(out_set *s, int sync)
{
    size_t i;
    for (i = 0; i < s->n_files; ++i) {
        out_file *f = &s->files[i];
        if (f->fp != NULL) {
            if (fflush(f->fp) != 0 || ferror(f->fp)) {
                s->failed = 1;
                set_msg(s, "write error on", f->final_path, errno);
            } else if (sync && fsync(fileno(f->fp)) != 0) {
                s->failed = 1;
                set_msg(s, "cannot sync", f->tmp_path, errno);
            }
            if (fclose(f->fp) != 0) {
                s->failed = 1;
                set_msg(s, "cannot close", f->tmp_path, errno);
            }
            f->fp = NULL;
            if (sync && !s->failed) {
                step(s);
            }
        }
    }
}

static void remove_temps(out_set *s)
{
    size_t i;
    for (i = 0; i < s->n_files; ++i) {
        (void)remove(s->files[i].tmp_path);
    }
}

static void remove_dirs(out_set *s)
{
    size_t c = s->n_chains;
    while (c > 0) {
        out_dir_chain *ch = &s->chains[--c];
        size_t i = ch->len + 1;
        while (i > 1) {
            --i;
            if (ch->made[i]) {
                char saved = ch->path[i];
                ch->path[i] = '\0';
                (void)rmdir(ch->path); /* fails harmlessly when not empty */
                ch->path[i] = saved;
            }
        }
    }
    s->n_chains = 0;
}

/* fsync a directory (its entries: renames, removals). */
static int sync_dir(const char *dir)
{
    int fd = open(dir, O_RDONLY);
    int rc;
    if (fd < 0) {
        return -1;
    }
    rc = fsync(fd);
    (void)close(fd);
    return rc;
}

/* The journal copies: one per distinct output directory, the primary (the
 * first output's) last.  jdir[j] indexes the file whose directory it is. */
static size_t journal_dirs(const out_set *s, size_t *jdir)
{
    size_t i, j, n = 0;
    for (i = 0; i < s->n_files; ++i) {
        const out_file *f = &s->files[i];
        int seen = 0;
        for (j = 0; j < n; ++j) {
            const out_file *g = &s->files[jdir[j]];
            seen |= (f->dir_dev == g->dir_dev && f->dir_ino == g->dir_ino);
        }
        if (!seen) {
            jdir[n++] = i;
        }
    }
    /* primary (index 0, the first file's) goes last */
    if (n > 1) {
        size_t first = jdir[0];
        for (j = 0; j + 1 < n; ++j) {
            jdir[j] = jdir[j + 1];
        }
        jdir[n - 1] = first;
    }
    return n;
}

/* "<given dir of file i><name><pid>" (in-process path of a journal file). */
static int journal_path(const out_set *s, size_t i, const char *name, char *buf, size_t len)
{
    const out_file *f = &s->files[i];
    int k = snprintf(buf, len, "%.*s%s%ld", (int)f->base_off, f->final_path, name,
                     (long)getpid());
    return (k < 0 || (size_t)k >= len) ? -1 : 0;
}

static void put_rec(FILE *fp, const char *a, const char *b, const char *c)
{
    size_t la = strlen(a), lb = strlen(b), lc = c != NULL ? strlen(c) : 0;
    (void)fprintf(fp, "%zu %s/%s", la + 1 + lb, a, b);
    if (c != NULL) {
        (void)fprintf(fp, " %zu %s/%s", la + 1 + lc, a, c);
    }
}

/* The journal: "J <len> <abs path>" for each copy (primary first), then
 * "R <len> <abs tmp> <len> <abs final>" for each output, then "end". */
static void write_journal(const out_set *s, FILE *fp, const size_t *jdir, size_t nj)
{
    size_t j, i;
    char name[64];
    (void)fputs(JOURNAL_HEAD, fp);
    (void)snprintf(name, sizeof name, "%s%ld", JOURNAL_NAME, (long)getpid());
    for (j = nj; j > 0; --j) {
        (void)fputs("J ", fp);
        put_rec(fp, s->files[jdir[j - 1]].abs_dir, name, NULL);
        (void)fputc('\n', fp);
    }
    for (i = 0; i < s->n_files; ++i) {
        const out_file *f = &s->files[i];
        (void)fputs("R ", fp);
        put_rec(fp, f->abs_dir, f->tmp_path + f->base_off, f->final_path + f->base_off);
        (void)fputc('\n', fp);
    }
    (void)fputs("end\n", fp);
}

/* Remove the journal copies jdir[0..n) (in-process paths), primary last. */
static void remove_journals(out_set *s, const size_t *jdir, size_t n, int count_steps)
{
    size_t j;
    char path[OUT_PATH_MAX + 64];
    for (j = 0; j < n; ++j) {
        if (journal_path(s, jdir[j], JOURNAL_NAME, path, sizeof path) == 0) {
            (void)remove(path);
            (void)sync_dir(s->files[jdir[j]].abs_dir);
        }
        if (count_steps) {
            step(s);
        }
    }
}

/* Write and place every journal copy; 0 when all are in place. */
static int place_journals(out_set *s, const size_t *jdir, size_t nj)
{
    size_t j;
    char tmp[OUT_PATH_MAX + 64], fin[OUT_PATH_MAX + 64];
    for (j = 0; j < nj; ++j) {
        FILE *fp;
        int bad;
        if (journal_path(s, jdir[j], JOURNAL_TMP, tmp, sizeof tmp) != 0 ||
            journal_path(s, jdir[j], JOURNAL_NAME, fin, sizeof fin) != 0) {
            set_msg(s, "path too long", s->files[jdir[j]].final_path, 0);
            remove_journals(s, jdir, j, 0);
            return -1;
        }
        fp = fopen(tmp, "w");
        if (fp == NULL) {
            set_msg(s, "cannot create", tmp, errno);
            remove_journals(s, jdir, j, 0);
            return -1;
        }
        write_journal(s, fp, jdir, nj);
        bad = fflush(fp) != 0 || ferror(fp) || fsync(fileno(fp)) != 0;
        if (bad) {
            set_msg(s, "cannot write", tmp, errno);
        }
        if (fclose(fp) != 0 && !bad) {
            bad = 1;
            set_msg(s, "cannot close", tmp, errno);
        }
        if (bad) {
            (void)remove(tmp);
            remove_journals(s, jdir, j, 0);
            return -1;
        }
        step(s);
        if (rename(tmp, fin) != 0 || sync_dir(s->files[jdir[j]].abs_dir) != 0) {
            set_msg(s, "cannot place the commit journal", fin, errno);
            (void)remove(tmp);
            remove_journals(s, jdir, j + 1, 0);
            return -1;
        }
        step(s); /* the last one (the primary) decides the commit */
    }
    return 0;
}

int out_set_commit(out_set *s)
{
    size_t i, nj;
    size_t jdir[OUT_MAX_FILES];
    struct stat st;
    if (s == NULL) {
        return OUT_ERR_ARG;
    }
    s->step = 0;
    close_all(s, 1);
    for (i = 0; i < s->n_files && !s->failed; ++i) {
        /* A directory that appeared at a final name would make its rename
         * fail after the commit is decided: refuse now, while undecided. */
        if (stat(s->files[i].final_path, &st) == 0 && S_ISDIR(st.st_mode)) {
            s->failed = 1;
            set_msg(s, "output is a directory:", s->files[i].final_path, 0);
        }
    }
    nj = journal_dirs(s, jdir);
    if (s->failed || (s->n_files > 0 && place_journals(s, jdir, nj) != 0)) {
        remove_temps(s);
        remove_dirs(s);
        s->n_files = 0;
        return OUT_ERR_IO;
    }
    /* Decided: every temporary to its final name. */
    for (i = 0; i < s->n_files; ++i) {
        out_file *f = &s->files[i];
        if (rename(f->tmp_path, f->final_path) != 0) {
            int err = errno;
            (void)snprintf(s->msg, sizeof s->msg,
                           "cannot rename to '%s': %s; the commit is incomplete: the next "
                           "igi-sim run on '%.*s' finishes it",
                           f->final_path, strerror(err), (int)s->files[0].base_off,
                           s->files[0].final_path);
            s->n_files = 0;
            s->n_chains = 0;
            return OUT_ERR_IO;
        }
        f->renamed = 1;
        step(s);
    }
    for (i = 0; i < nj; ++i) {
        (void)sync_dir(s->files[jdir[i]].abs_dir);
    }
    remove_journals(s, jdir, nj, 1);
    s->n_files = 0;
    s->n_chains = 0;
    return OUT_OK;
}

void out_set_abort(out_set *s)
{
    if (s == NULL) {
        return;
    }
    close_all(s, 0);
    remove_temps(s);
    s->n_files = 0;
    remove_dirs(s);
}

/* ----------------------------------------------------------- recovery */

/* The PID at the end of name after prefix-free tail tag (e.g. ".tmp-"),
 * or -1 when name does not end in "<tag><decimal PID>". */
static long tail_pid(const char *name, const char *tag, size_t min_head)
{
    size_t n = strlen(name), t = strlen(tag), d = 0;
    long pid = 0;
    while (d < n && name[n - 1 - d] >= '0' && name[n - 1 - d] <= '9') {
        ++d;
    }
    if (d == 0 || d > PID_DIGITS_MAX || n < d + t + min_head ||
        strncmp(name + n - d - t, tag, t) != 0) {
        return -1;
    }
    for (; d > 0; --d) {
        pid = pid * 10 + (name[n - d] - '0');
    }
    return pid;
}

/* A writer that is still running (or whose state cannot be known)? */
static int pid_alive(long pid)
{
    if (pid <= 0 || pid == (long)getpid()) {
        return 1;
    }
    return kill((pid_t)pid, 0) == 0 || errno != ESRCH;
}

/* Debris: ".<name>.tmp-<pid>" / ".<name>.bak-<pid>" (name non-empty). */
static long debris_pid(const char *name)
{
    long pid;
    if (name[0] != '.') {
        return -1;
    }
    pid = tail_pid(name, ".tmp-", 2);
    return pid >= 0 ? pid : tail_pid(name, ".bak-", 2);
}

static void rec_msg(char *msg, size_t len, const char *what, const char *path, int err)
{
    if (err != 0) {
        (void)snprintf(msg, len, "%s '%s': %s", what, path, strerror(err));
    } else {
        (void)snprintf(msg, len, "%s '%s'", what, path);
    }
}

/* Read "<len> <bytes>" at *p (bounded by end) into out (NUL-terminated). */
static int take_path(const char **p, const char *end, char *out, size_t outlen)
{
    size_t len = 0;
    const char *q = *p;
    int digits = 0;
    while (q < end && *q >= '0' && *q <= '9' && digits < 6) {
        len = len * 10 + (size_t)(*q - '0');
        ++q;
        ++digits;
    }
    if (digits == 0 || q >= end || *q != ' ' || len == 0 || len >= outlen ||
        (size_t)(end - q - 1) < len) {
        return -1;
    }
    memcpy(out, q + 1, len);
    out[len] = '\0';
    *p = q + 1 + len;
    return 0;
}

/* Finish one journal (path jpath): forward when its primary copy exists,
 * else backward; then remove its copies, primary last. */
static int finish_journal(const char *jpath, char *msg, size_t msglen)
{
    enum { MAX_J = OUT_MAX_FILES };
    static char jcopy[MAX_J][OUT_ABS_MAX];
    static char tmp[OUT_ABS_MAX], fin[OUT_ABS_MAX];
    size_t cap = sizeof JOURNAL_HEAD + (MAX_J + OUT_MAX_FILES) * (2 * OUT_ABS_MAX + 32) + 8;
    char *buf;
    const char *p, *end;
    size_t n, nj = 0, j;
    int decided = 0, rc = OUT_OK, pass;
    struct stat st;
    FILE *fp = fopen(jpath, "rb");
    if (fp == NULL) {
        rec_msg(msg, msglen, "cannot read the commit journal", jpath, errno);
        return OUT_ERR_IO;
    }
    buf = malloc(cap);
    if (buf == NULL) {
        (void)fclose(fp);
        rec_msg(msg, msglen, "out of memory reading", jpath, 0);
        return OUT_ERR_IO;
    }
    n = fread(buf, 1, cap, fp);
    (void)fclose(fp);
    end = buf + n;
    if (n == cap || n < strlen(JOURNAL_HEAD) + 4 ||
        memcmp(buf, JOURNAL_HEAD, strlen(JOURNAL_HEAD)) != 0 ||
        memcmp(end - 4, "end\n", 4) != 0) {
        free(buf);
        rec_msg(msg, msglen, "not a complete igi-sim commit journal (remove it by hand)",
                jpath, 0);
        return OUT_ERR_IO;
    }
    /* Pass 0 checks the syntax and reads the copies; pass 1 acts. */
    for (pass = 0; pass < 2 && rc == OUT_OK; ++pass) {
        p = buf + strlen(JOURNAL_HEAD);
        while (rc == OUT_OK && p < end - 4) {
            if (p + 2 <= end && p[0] == 'J' && p[1] == ' ') {
                p += 2;
                if (take_path(&p, end, pass == 0 && nj < MAX_J ? jcopy[nj] : tmp,
                              OUT_ABS_MAX) != 0 || (pass == 0 && nj >= MAX_J)) {
                    rc = OUT_ERR_IO;
                } else if (pass == 0) {
                    nj++;
                }
            } else if (p + 2 <= end && p[0] == 'R' && p[1] == ' ') {
                p += 2;
                if (take_path(&p, end, tmp, sizeof tmp) != 0 || p >= end || *p++ != ' ' ||
                    take_path(&p, end, fin, sizeof fin) != 0) {
                    rc = OUT_ERR_IO;
                } else if (pass == 1 && lstat(tmp, &st) == 0) {
                    if (decided ? rename(tmp, fin) != 0 : remove(tmp) != 0) {
                        rec_msg(msg, msglen, decided ? "recovery: cannot rename"
                                                     : "recovery: cannot remove",
                                tmp, errno);
                        free(buf);
                        return OUT_ERR_IO;
                    }
                }
            } else {
                rc = OUT_ERR_IO;
            }
            if (rc == OUT_OK && (p >= end || *p++ != '\n')) {
                rc = OUT_ERR_IO;
            }
        }
        if (rc == OUT_OK && p != end - 4) {
            rc = OUT_ERR_IO;
        }
        if (pass == 0 && rc == OUT_OK) {
            decided = nj > 0 && lstat(jcopy[0], &st) == 0;
        }
    }
    free(buf);
    if (rc != OUT_OK || nj == 0) {
        rec_msg(msg, msglen, "not a complete igi-sim commit journal (remove it by hand)",
                jpath, 0);
        return OUT_ERR_IO;
    }
    /* Copies: the secondary ones, then the primary (jcopy[0]). */
    for (j = nj; j > 0; --j) {
        char *slash = strrchr(jcopy[j - 1], '/');
        if (remove(jcopy[j - 1]) != 0 && errno != ENOENT) {
            rec_msg(msg, msglen, "recovery: cannot remove", jcopy[j - 1], errno);
            return OUT_ERR_IO;
        }
        if (slash != NULL && slash != jcopy[j - 1]) {
            *slash = '\0';
            (void)sync_dir(jcopy[j - 1]);
        }
    }
    /* The copy found, also when it does not list itself. */
    if (remove(jpath) != 0 && errno != ENOENT) {
        rec_msg(msg, msglen, "recovery: cannot remove", jpath, errno);
        return OUT_ERR_IO;
    }
    return OUT_OK;
}

int out_recover(const char *dir, char *msg, size_t msglen)
{
    char path[OUT_PATH_MAX + 300];
    DIR *d;
    struct dirent *e;
    int round, found = 1;
    if (dir == NULL || msg == NULL || msglen == 0) {
        return OUT_ERR_ARG;
    }
    msg[0] = '\0';
    if (strlen(dir) >= OUT_PATH_MAX) {
        rec_msg(msg, msglen, "path too long", dir, 0);
        return OUT_ERR_ARG;
    }
    if (!is_dir(dir)) {
        return OUT_OK; /* nothing there yet */
    }
    /* 1. Journals of dead writers, one per scan (a scan restarts after the
     * directory changed). */
    for (round = 0; found && round < RECOVER_MAX_JOURNALS; ++round) {
        found = 0;
        d = opendir(dir);
        if (d == NULL) {
            rec_msg(msg, msglen, "cannot read directory", dir, errno);
            return OUT_ERR_IO;
        }
        while ((e = readdir(d)) != NULL) {
            long pid;
            if (strncmp(e->d_name, JOURNAL_NAME, strlen(JOURNAL_NAME)) != 0) {
                continue;
            }
            pid = tail_pid(e->d_name, "-", strlen(JOURNAL_NAME) - 1);
            if (pid < 0 || strlen(e->d_name) != strlen(JOURNAL_NAME) +
                                                    (size_t)snprintf(NULL, 0, "%ld", pid) ||
                pid_alive(pid)) {
                continue;
            }
            if (out_path_join(path, sizeof path, dir, e->d_name) != OUT_OK) {
                continue;
            }
            found = 1;
            break;
        }
        (void)closedir(d);
        if (found) {
            int rc = finish_journal(path, msg, msglen);
            if (rc != OUT_OK) {
                return rc;
            }
        }
    }
    /* 2. Stale temporaries and backups (journal temporaries included). */
    d = opendir(dir);
    if (d == NULL) {
        rec_msg(msg, msglen, "cannot read directory", dir, errno);
        return OUT_ERR_IO;
    }
    while ((e = readdir(d)) != NULL) {
        long pid = debris_pid(e->d_name);
        struct stat st;
        if (pid < 0 || pid_alive(pid) ||
            out_path_join(path, sizeof path, dir, e->d_name) != OUT_OK ||
            lstat(path, &st) != 0 || S_ISDIR(st.st_mode)) {
            continue;
        }
        if (remove(path) != 0) {
            rec_msg(msg, msglen, "cannot remove stale temporary", path, errno);
            (void)closedir(d);
            return OUT_ERR_IO;
        }
    }
    (void)closedir(d);
    (void)sync_dir(dir);
    return OUT_OK;
}

/* ---------------------------------------------------------------- CSV */

void csv_header(FILE *fp, const char *const *names, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        (void)fputs(names[i], fp);
        (void)fputc(i + 1 < n ? ',' : '\n', fp);
    }
}

void csv_row(FILE *fp, const double *values, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (isfinite(values[i])) {
            (void)fprintf(fp, "%.10g", values[i]);
        } else {
            (void)fputs("nan", fp);
        }
        (void)fputc(i + 1 < n ? ',' : '\n', fp);
    }
}

/* --------------------------------------------------------------- JSON */

void json_init(json_writer *w, FILE *fp)
{
    memset(w, 0, sizeof *w);
    w->fp = fp;
}

static void indent(json_writer *w)
{
    int i;
    for (i = 0; i < w->depth; ++i) {
        (void)fputs("  ", w->fp);
    }
}

static void put_string(FILE *fp, const char *v)
{
    const unsigned char *p = (const unsigned char *)v;
    (void)fputc('"', fp);
    for (; *p != '\0'; ++p) {
        if (*p == '"' || *p == '\\') {
            (void)fputc('\\', fp);
            (void)fputc(*p, fp);
        } else if (*p < 0x20u) {
            (void)fprintf(fp, "\\u%04x", (unsigned)*p);
        } else {
            (void)fputc(*p, fp);
        }
    }
    (void)fputc('"', fp);
}

/* Separator, newline, indentation and "key": before a value. */
static void member(json_writer *w, const char *key)
{
    if (w->depth > 0) {
        if (w->count[w->depth] > 0) {
            (void)fputc(',', w->fp);
        }
        (void)fputc('\n', w->fp);
        w->count[w->depth]++;
        indent(w);
    }
    if (key != NULL) {
        put_string(w->fp, key);
        (void)fputs(": ", w->fp);
    }
}

static void open_level(json_writer *w, const char *key, char c)
{
    member(w, key);
    (void)fputc(c, w->fp);
    if (w->depth + 1 < JSON_MAX_DEPTH) {
        w->depth++;
        w->count[w->depth] = 0;
    } else {
        w->overflow++;
    }
}

static void close_level(json_writer *w, char c)
{
    if (w->overflow > 0) {
        w->overflow--;
        (void)fputc(c, w->fp);
        return;
    }
    if (w->depth > 0) {
        int had = w->count[w->depth];
        w->depth--;
        if (had > 0) {
            (void)fputc('\n', w->fp);
            indent(w);
        }
    }
    (void)fputc(c, w->fp);
    if (w->depth == 0) {
        (void)fputc('\n', w->fp);
    }
}

void json_begin_object(json_writer *w, const char *key) { open_level(w, key, '{'); }
void json_end_object(json_writer *w) { close_level(w, '}'); }
void json_begin_array(json_writer *w, const char *key) { open_level(w, key, '['); }
void json_end_array(json_writer *w) { close_level(w, ']'); }

void json_number(json_writer *w, const char *key, double v)
{
    member(w, key);
    if (isfinite(v)) {
        (void)fprintf(w->fp, "%.10g", v);
    } else {
        (void)fputs("null", w->fp);
    }
}

void json_int(json_writer *w, const char *key, long v)
{
    member(w, key);
    (void)fprintf(w->fp, "%ld", v);
}

void json_u64(json_writer *w, const char *key, unsigned long long v)
{
    member(w, key);
    (void)fprintf(w->fp, "%llu", v);
}

void json_string(json_writer *w, const char *key, const char *v)
{
    member(w, key);
    put_string(w->fp, v != NULL ? v : "");
}

void json_null(json_writer *w, const char *key)
{
    member(w, key);
    (void)fputs("null", w->fp);
}
