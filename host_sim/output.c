/*
 * output.c -- all-or-nothing output files (temporary + journal + rename),
 * directory locks, crash recovery, CSV and JSON writers.  See output.h.
 */
#define _XOPEN_SOURCE 700 /* openat, renameat, fdopendir, fsync */

#include "output.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h> /* flock: not POSIX, on Linux and the BSDs (output.h) */
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#define JOURNAL ".igi-sim-commit"          /* a complete journal: decides the commit */
#define JOURNAL_TMP ".igi-sim-commit.tmp"  /* one being written (debris once its writer died) */
#define JOURNAL_HEAD "igi-sim commit journal 2\n"
#define TMP_TAG ".igi-sim-tmp"             /* ".<name>" TMP_TAG: the temporary of <name> */
#define NAME_LEN_MAX 255                   /* a file name (NAME_MAX of Linux, ext4, ...) */
#define JOURNAL_CAP (sizeof JOURNAL_HEAD + (size_t)OUT_MAX_FILES * (NAME_LEN_MAX + 12) + 8)

/* msg gets "what 'path'[: strerror(err)]" unless it holds an error already. */
static void put_msg(char *msg, size_t len, const char *what, const char *path, int err)
{
    if (msg[0] != '\0') {
        return; /* keep the first error */
    }
    if (err != 0) {
        (void)snprintf(msg, len, "%s '%s': %s", what, path, strerror(err));
    } else {
        (void)snprintf(msg, len, "%s '%s'", what, path);
    }
}

static void set_msg(out_set *s, const char *what, const char *path, int err)
{
    put_msg(s->msg, sizeof s->msg, what, path, err);
}

/* s->msg = the formatted text (replacing any earlier one; cut to fit). */
static void set_fmt(out_set *s, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    (void)vsnprintf(s->msg, sizeof s->msg, fmt, ap);
    va_end(ap);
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

/* ------------------------------------------------------------- names */

/* ".<name>.igi-sim-tmp" into buf (NAME_LEN_MAX + 1 bytes); -1 when too long. */
static int tmp_name(const char *name, char *buf)
{
    int k = snprintf(buf, NAME_LEN_MAX + 1, ".%s%s", name, TMP_TAG);
    return (k < 0 || k > NAME_LEN_MAX) ? -1 : 0;
}

/* A temporary of igi-sim: "." + a non-empty name + TMP_TAG. */
static int is_tmp_name(const char *name)
{
    size_t n = strlen(name), t = strlen(TMP_TAG);
    return name[0] == '.' && n > t + 1 && strcmp(name + n - t, TMP_TAG) == 0;
}

/* A name igi-sim keeps for itself (a journal or a temporary): no output. */
static int is_reserved(const char *name)
{
    return strncmp(name, JOURNAL, strlen(JOURNAL)) == 0 || is_tmp_name(name);
}

/* A final name a journal may list: one file of the journal's own directory
 * (no '/', not "." or "..", not reserved) whose temporary name fits. */
static int is_journal_name(const char *name)
{
    char t[NAME_LEN_MAX + 1];
    return name[0] != '\0' && strchr(name, '/') == NULL && strcmp(name, ".") != 0 &&
           strcmp(name, "..") != 0 && !is_reserved(name) && tmp_name(name, t) == 0;
}

/* ------------------------------------------------------- directories */

/* fsync a directory by descriptor or path (its entries: renames, removals). */
static int sync_fd(int fd)
{
    return fsync(fd);
}

static int sync_path(const char *dir)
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

/* Open directory dir and take its lock (flock, exclusive, not waiting).
 * Returns the descriptor (>= 0), or -1 with msg set and *rc the code. */
static int lock_dir(const char *dir, char *msg, size_t msglen, int *rc)
{
    int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) {
        int err = errno;
        put_msg(msg, msglen, "cannot open the output directory", dir, err);
        *rc = path_errno(err) ? OUT_ERR_PATH : OUT_ERR_IO;
        return -1;
    }
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
        int err = errno;
        if (err == EWOULDBLOCK || err == EAGAIN) {
            if (msg[0] == '\0') {
                (void)snprintf(msg, msglen, "another igi-sim run is writing in '%s' (the "
                                            "directory is locked): wait for it to end or "
                                            "choose another path",
                               dir);
            }
            *rc = OUT_ERR_BUSY;
        } else {
            put_msg(msg, msglen, "cannot lock the output directory", dir, err);
            *rc = OUT_ERR_IO;
        }
        (void)close(fd);
        return -1;
    }
    return fd;
}

/* "dir/name" for messages (cut when too long: only shown). */
static const char *shown(const char *dir, const char *name, char *buf, size_t len)
{
    if (out_path_join(buf, len, dir, name) != OUT_OK) {
        (void)snprintf(buf, len, "%s", name);
    }
    return buf;
}

/* The journal of a dead writer (we hold the directory's lock), parsed. */
typedef struct journal {
    char names[OUT_MAX_FILES][NAME_LEN_MAX + 1];
    size_t n;
} journal;

/* Read "<len> <bytes>\n" at *p (bounded by end) into out (NUL-terminated). */
static int take_name(const char **p, const char *end, char *out)
{
    size_t len = 0;
    const char *q = *p;
    int digits = 0;
    while (q < end && *q >= '0' && *q <= '9' && digits < 4) {
        len = len * 10 + (size_t)(*q - '0');
        ++q;
        ++digits;
    }
    if (digits == 0 || q >= end || *q != ' ' || len == 0 || len > NAME_LEN_MAX ||
        (size_t)(end - q - 1) < len + 1 || q[1 + len] != '\n') {
        return -1;
    }
    memcpy(out, q + 1, len);
    out[len] = '\0';
    *p = q + 2 + len;
    return strlen(out) == len ? 0 : -1; /* no NUL inside */
}

/* Parse text[0..n) into j: the head, "R <len> <name>\n" per output of
 * this directory (is_journal_name), "end\n". */
static int parse_journal(const char *text, size_t n, journal *j)
{
    const char *p = text, *end = text + n;
    size_t h = strlen(JOURNAL_HEAD);
    j->n = 0;
    if (n < h + 4 || memcmp(p, JOURNAL_HEAD, h) != 0 || memcmp(end - 4, "end\n", 4) != 0) {
        return -1;
    }
    p += h;
    end -= 4;
    while (p < end) {
        if (j->n >= OUT_MAX_FILES || end - p < 2 || p[0] != 'R' || p[1] != ' ') {
            return -1;
        }
        p += 2;
        if (take_name(&p, end, j->names[j->n]) != 0 || !is_journal_name(j->names[j->n])) {
            return -1;
        }
        j->n++;
    }
    return p == end && j->n > 0 ? 0 : -1;
}

/* Finish the journal found in the locked directory dfd (shown as dir): it
 * is complete, so the commit was decided: every temporary still there goes
 * to its final name; then the directory is synced and the journal removed.
 * Anything unexpected is refused and the journal kept. */
static int finish_journal(int dfd, const char *dir, char *msg, size_t msglen)
{
    static journal j;
    static char text[JOURNAL_CAP + 1];
    char where[OUT_PATH_MAX + NAME_LEN_MAX + 2];
    struct stat st;
    size_t n = 0, i;
    ssize_t k;
    int fd;
    const char *jp = shown(dir, JOURNAL, where, sizeof where);
    if (fstatat(dfd, JOURNAL, &st, AT_SYMLINK_NOFOLLOW) != 0) {
        put_msg(msg, msglen, "cannot read the commit journal", jp, errno);
        return OUT_ERR_IO;
    }
    if (!S_ISREG(st.st_mode) || st.st_uid != geteuid()) {
        put_msg(msg, msglen, "a commit journal that is not a file of this user (not recovered, "
                             "nothing written; remove it by hand)", jp, 0);
        return OUT_ERR_IO;
    }
    fd = openat(dfd, JOURNAL, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) {
        put_msg(msg, msglen, "cannot read the commit journal", jp, errno);
        return OUT_ERR_IO;
    }
    while (n < sizeof text && (k = read(fd, text + n, sizeof text - n)) > 0) {
        n += (size_t)k;
    }
    (void)close(fd);
    if (n >= sizeof text || parse_journal(text, n, &j) != 0) {
        put_msg(msg, msglen, "not a complete igi-sim commit journal (not recovered, nothing "
                             "written; remove it by hand)", jp, 0);
        return OUT_ERR_IO;
    }
    for (i = 0; i < j.n; ++i) {
        char t[NAME_LEN_MAX + 1];
        (void)tmp_name(j.names[i], t); /* fits: is_journal_name */
        if (fstatat(dfd, t, &st, AT_SYMLINK_NOFOLLOW) != 0) {
            if (errno == ENOENT) {
                continue; /* renamed already */
            }
            put_msg(msg, msglen, "recovery: cannot check", shown(dir, t, where, sizeof where),
                    errno);
            return OUT_ERR_IO;
        }
        if (!S_ISREG(st.st_mode) || st.st_uid != geteuid()) {
            put_msg(msg, msglen, "recovery: not a temporary of this user (kept, with the "
                                 "journal)", shown(dir, t, where, sizeof where), 0);
            return OUT_ERR_IO;
        }
        if (renameat(dfd, t, dfd, j.names[i]) != 0) {
            put_msg(msg, msglen, "recovery: cannot rename", shown(dir, t, where, sizeof where),
                    errno);
            return OUT_ERR_IO;
        }
    }
    /* the renames on disk before the journal goes */
    if (sync_fd(dfd) != 0 || unlinkat(dfd, JOURNAL, 0) != 0 || sync_fd(dfd) != 0) {
        put_msg(msg, msglen, "recovery: cannot sync or remove the journal", jp, errno);
        return OUT_ERR_IO;
    }
    return OUT_OK;
}

/* Pass 0 of recover_locked on entry nm: note the journal; refuse a foreign
 * journal name. */
static int note_journal(const char *nm, const char *dir, int *journal_seen, char *msg,
                        size_t msglen)
{
    char where[OUT_PATH_MAX + NAME_LEN_MAX + 2];
    if (strcmp(nm, JOURNAL) == 0) {
        *journal_seen = 1;
    } else if (strncmp(nm, JOURNAL, strlen(JOURNAL)) == 0 && strcmp(nm, JOURNAL_TMP) != 0) {
        put_msg(msg, msglen, "an unknown igi-sim commit journal (not recovered, "
                             "nothing written; remove it by hand)",
                shown(dir, nm, where, sizeof where), 0);
        return OUT_ERR_IO;
    }
    return OUT_OK;
}

/* Pass 1 of recover_locked on entry nm: remove it when it is one of our own
 * regular temporaries. */
static int remove_debris(int dfd, const char *nm, const char *dir, int *removed, char *msg,
                         size_t msglen)
{
    char where[OUT_PATH_MAX + NAME_LEN_MAX + 2];
    struct stat st;
    int rc = OUT_OK;
    if ((is_tmp_name(nm) || strcmp(nm, JOURNAL_TMP) == 0) &&
        fstatat(dfd, nm, &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISREG(st.st_mode) &&
        st.st_uid == geteuid()) {
        if (unlinkat(dfd, nm, 0) != 0 && errno != ENOENT) {
            put_msg(msg, msglen, "cannot remove stale temporary",
                    shown(dir, nm, where, sizeof where), errno);
            rc = OUT_ERR_IO;
        }
        *removed = 1;
    }
    return rc;
}

/* Recover the locked directory dfd (shown as dir): finish its journal,
 * then remove igi-sim's own temporaries (files of this user named
 * ".<name>.igi-sim-tmp" or JOURNAL_TMP), which no live writer can hold
 * while we hold the lock.  Any other ".igi-sim-commit..." name is not ours
 * to guess at: refused. */
static int recover_locked(int dfd, const char *dir, char *msg, size_t msglen)
{
    int pass, journal_seen = 0, removed = 0, rc = OUT_OK;
    /* pass 0: the journal (and foreign journal names); pass 1: debris */
    for (pass = 0; pass < 2 && rc == OUT_OK; ++pass) {
        struct dirent *e;
        DIR *d;
        int sfd = openat(dfd, ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        d = (sfd >= 0) ? fdopendir(sfd) : NULL;
        if (d == NULL) {
            put_msg(msg, msglen, "cannot read directory", dir, errno);
            if (sfd >= 0) {
                (void)close(sfd);
            }
            return OUT_ERR_IO;
        }
        while (rc == OUT_OK && (e = readdir(d)) != NULL) {
            const char *nm = e->d_name;
            if (pass == 0) {
                rc = note_journal(nm, dir, &journal_seen, msg, msglen);
            } else {
                rc = remove_debris(dfd, nm, dir, &removed, msg, msglen);
            }
        }
        (void)closedir(d);
        if (pass == 0 && rc == OUT_OK && journal_seen) {
            rc = finish_journal(dfd, dir, msg, msglen);
        }
    }
    if (rc == OUT_OK && removed && sync_fd(dfd) != 0) {
        put_msg(msg, msglen, "cannot sync directory", dir, errno);
        rc = OUT_ERR_IO;
    }
    return rc;
}

int out_recover(const char *dir, char *msg, size_t msglen)
{
    int fd, rc = OUT_OK;
    if (dir == NULL || msg == NULL || msglen == 0) {
        return OUT_ERR_ARG;
    }
    msg[0] = '\0';
    if (strlen(dir) >= OUT_PATH_MAX) {
        put_msg(msg, msglen, "path too long", dir, 0);
        return OUT_ERR_ARG;
    }
    if (!is_dir(dir)) {
        return OUT_OK; /* nothing there yet */
    }
    fd = lock_dir(dir, msg, msglen, &rc);
    if (fd < 0) {
        return rc;
    }
    rc = recover_locked(fd, dir, msg, msglen);
    (void)close(fd); /* releases the lock */
    return rc;
}

/* ------------------------------------------------------------ the set */

/* The set's slot of the directory part of final_path (dlen bytes, "." when
 * 0): found by identity, else opened, locked and recovered.  -1 on error. */
static int dir_slot(out_set *s, const char *final_path, size_t dlen, int *rc)
{
    char dir[OUT_PATH_MAX];
    struct stat st;
    size_t i;
    int fd;
    if (dlen == 0) {
        dir[0] = '.';
        dir[1] = '\0';
    } else {
        memcpy(dir, final_path, dlen);
        dir[dlen] = '\0';
    }
    /* A directory the set holds already (also spelled otherwise): a second
     * lock of it would be refused, by our own. */
    for (i = 0; i < s->n_dirs && stat(dir, &st) == 0; ++i) {
        if ((unsigned long long)st.st_dev == s->dirs[i].dev &&
            (unsigned long long)st.st_ino == s->dirs[i].ino) {
            return (int)i;
        }
    }
    fd = lock_dir(dir, s->msg, sizeof s->msg, rc);
    if (fd < 0) {
        return -1;
    }
    if (fstat(fd, &st) != 0) {
        set_msg(s, "cannot stat directory", dir, errno);
        (void)close(fd);
        *rc = OUT_ERR_IO;
        return -1;
    }
    for (i = 0; i < s->n_dirs; ++i) {
        if ((unsigned long long)st.st_dev == s->dirs[i].dev &&
            (unsigned long long)st.st_ino == s->dirs[i].ino) {
            (void)close(fd);
            return (int)i;
        }
    }
    if (s->n_dirs >= OUT_MAX_FILES) {
        (void)close(fd);
        *rc = OUT_ERR_ARG;
        return -1;
    }
    *rc = recover_locked(fd, dir, s->msg, sizeof s->msg);
    if (*rc != OUT_OK) {
        (void)close(fd);
        return -1;
    }
    s->dirs[s->n_dirs].fd = fd;
    s->dirs[s->n_dirs].dev = (unsigned long long)st.st_dev;
    s->dirs[s->n_dirs].ino = (unsigned long long)st.st_ino;
    memcpy(s->dirs[s->n_dirs].path, dir, strlen(dir) + 1);
    return (int)s->n_dirs++;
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
        if (f->dir == g->dir && strcmp(f->final_path + f->base_off,
                                       g->final_path + g->base_off) == 0) {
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

/* The temporary's name and path beside final_path (same directory, so that
 * rename() is atomic) and f's directory slot (f->dir < 0 when it failed, with
 * the code returned); *name_out is the file name. */
static int prepare_paths(out_set *s, out_file *f, const char *final_path, const char **name_out)
{
    const char *slash, *name;
    size_t dlen;
    int k, rc = OUT_OK;
    slash = strrchr(final_path, '/');
    dlen = (slash != NULL) ? (size_t)(slash - final_path) + 1 : 0;
    f->base_off = dlen;
    name = final_path + dlen;
    *name_out = name;
    if (name[0] == '\0') {
        set_msg(s, "not a file name (ends in '/')", final_path, 0);
        return OUT_ERR_PATH;
    }
    if (strcmp(name, ".") == 0 || strcmp(name, "..") == 0) {
        set_msg(s, "output is a directory:", final_path, 0);
        return OUT_ERR_PATH;
    }
    if (is_reserved(name)) {
        set_msg(s, "a name igi-sim keeps for its journal and temporaries (choose another):",
                final_path, 0);
        return OUT_ERR_PATH;
    }
    if (tmp_name(name, f->tmp_name) != 0 ||
        dlen + strlen(f->tmp_name) >= sizeof f->tmp_path) {
        set_msg(s, "file name too long for its temporary", final_path, 0);
        return OUT_ERR_PATH;
    }
    memcpy(f->tmp_path, final_path, dlen);
    memcpy(f->tmp_path + dlen, f->tmp_name, strlen(f->tmp_name) + 1);
    /* "d/" names the directory d; "/x" the root */
    k = slash == final_path ? 1 : (int)(dlen > 0 ? dlen - 1 : 0);
    f->dir = dir_slot(s, final_path, (size_t)k, &rc);
    return rc;
}

/* What is at f's final name now: not a directory, not an input, not
 * another output. */
static int check_target(out_set *s, out_file *f, const char *final_path, const char *name,
                        int fd)
{
    const out_file *same;
    const char *input;
    struct stat st;
    if (fstatat(fd, name, &st, 0) == 0) {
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
    return OUT_OK;
}

int out_set_open(out_set *s, const char *final_path, FILE **fp)
{
    out_file *f;
    const char *name;
    int fd, rc;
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
    rc = prepare_paths(s, f, final_path, &name);
    if (rc != OUT_OK || f->dir < 0) {
        return rc;
    }
    fd = s->dirs[f->dir].fd;
    rc = check_target(s, f, final_path, name, fd);
    if (rc != OUT_OK) {
        return rc;
    }
    /* Never an existing file: the recovery removed igi-sim's own. */
    fd = openat(fd, f->tmp_name, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    f->fp = (fd >= 0) ? fdopen(fd, "w") : NULL;
    if (f->fp == NULL) {
        int err = errno;
        if (fd >= 0) {
            (void)close(fd);
            (void)unlinkat(s->dirs[f->dir].fd, f->tmp_name, 0);
        }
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

/* Remove the temporaries of files [from, n_files) that are not renamed. */
static void remove_temps(out_set *s, size_t from)
{
    size_t i;
    for (i = from; i < s->n_files; ++i) {
        if (!s->files[i].renamed) {
            (void)unlinkat(s->dirs[s->files[i].dir].fd, s->files[i].tmp_name, 0);
        }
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

/* The entries of the directories this set created, on disk (fsync of each
 * one's parent), before a journal can make files in them visible. */
static int sync_new_dirs(out_set *s)
{
    size_t c, i;
    for (c = 0; c < s->n_chains; ++c) {
        out_dir_chain *ch = &s->chains[c];
        for (i = 1; i <= ch->len; ++i) {
            if (ch->made[i]) {
                size_t j = i;
                char saved;
                int bad;
                while (j > 0 && ch->path[j - 1] != '/') {
                    --j;
                }
                /* parent: path[0..j-1) ("/" for j == 1, "." for j == 0) */
                if (j == 0) {
                    bad = sync_path(".") != 0;
                } else {
                    size_t cut = (j == 1) ? 1 : j - 1;
                    saved = ch->path[cut];
                    ch->path[cut] = '\0';
                    bad = sync_path(ch->path) != 0;
                    ch->path[cut] = saved;
                }
                if (bad) {
                    set_msg(s, "cannot sync the parent of new directory", ch->path, errno);
                    return -1;
                }
            }
        }
    }
    return 0;
}

/* Close the directory descriptors: the locks go. */
static void unlock_all(out_set *s)
{
    size_t i;
    for (i = 0; i < s->n_dirs; ++i) {
        (void)close(s->dirs[i].fd);
    }
    s->n_dirs = 0;
}

/* The end of a set: nothing left to undo. */
static void finished(out_set *s)
{
    unlock_all(s);
    s->n_files = 0;
    s->n_chains = 0;
}

/* "igi-sim commit journal 2", "R <len> <name>" for each output of the
 * primary directory (slot 0), "end". */
static void write_journal(const out_set *s, FILE *fp)
{
    size_t i;
    (void)fputs(JOURNAL_HEAD, fp);
    for (i = 0; i < s->n_files; ++i) {
        const char *name = s->files[i].final_path + s->files[i].base_off;
        if (s->files[i].dir == 0) {
            (void)fprintf(fp, "R %zu %s\n", strlen(name), name);
        }
    }
    (void)fputs("end\n", fp);
}

/* Write JOURNAL_TMP in the primary directory and rename it to JOURNAL:
 * that rename, synced, decides the commit.  0 when decided. */
static int place_journal(out_set *s)
{
    int dfd = s->dirs[0].fd, fd, bad;
    char where[OUT_PATH_MAX + NAME_LEN_MAX + 2];
    FILE *fp;
    fd = openat(dfd, JOURNAL_TMP, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    fp = (fd >= 0) ? fdopen(fd, "w") : NULL;
    if (fp == NULL) {
        set_msg(s, "cannot create", shown(s->dirs[0].path, JOURNAL_TMP, where, sizeof where),
                errno);
        if (fd >= 0) {
            (void)close(fd);
            (void)unlinkat(dfd, JOURNAL_TMP, 0);
        }
        return -1;
    }
    write_journal(s, fp);
    bad = fflush(fp) != 0 || ferror(fp) || fsync(fileno(fp)) != 0;
    if (bad) {
        set_msg(s, "cannot write", shown(s->dirs[0].path, JOURNAL_TMP, where, sizeof where),
                errno);
    }
    if (fclose(fp) != 0 && !bad) {
        bad = 1;
        set_msg(s, "cannot close", shown(s->dirs[0].path, JOURNAL_TMP, where, sizeof where),
                errno);
    }
    if (bad) {
        (void)unlinkat(dfd, JOURNAL_TMP, 0);
        return -1;
    }
    step(s);
    if (renameat(dfd, JOURNAL_TMP, dfd, JOURNAL) != 0 || sync_fd(dfd) != 0) {
        set_msg(s, "cannot place the commit journal",
                shown(s->dirs[0].path, JOURNAL, where, sizeof where), errno);
        (void)unlinkat(dfd, JOURNAL_TMP, 0);
        (void)unlinkat(dfd, JOURNAL, 0);
        return -1;
    }
    step(s); /* decided */
    return 0;
}

/* A directory that appeared at a final name would make its rename fail
 * after the commit is decided: refuse now, while undecided. */
static void refuse_dirs(out_set *s)
{
    size_t i;
    struct stat st;
    for (i = 0; i < s->n_files && !s->failed; ++i) {
        const out_file *f = &s->files[i];
        if (fstatat(s->dirs[f->dir].fd, f->final_path + f->base_off, &st, 0) == 0 &&
            S_ISDIR(st.st_mode)) {
            s->failed = 1;
            set_msg(s, "output is a directory:", f->final_path, 0);
        }
    }
}

/* Decided: the primary directory's temporaries to their final names. */
static int rename_primary(out_set *s)
{
    size_t i;
    for (i = 0; i < s->n_files; ++i) {
        out_file *f = &s->files[i];
        if (f->dir != 0) {
            continue;
        }
        if (renameat(s->dirs[0].fd, f->tmp_name, s->dirs[0].fd, f->final_path + f->base_off) !=
            0) {
            int err = errno;
            set_fmt(s, "cannot rename to '%s': %s; the commit is incomplete: the next "
                       "igi-sim run on '%s' finishes it",
                    f->final_path, strerror(err), s->dirs[0].path);
            for (i = 0; i < s->n_files; ++i) {
                s->files[i].renamed |= (s->files[i].dir == 0); /* the journal's to finish */
            }
            remove_temps(s, 0);
            finished(s);
            return OUT_ERR_IO;
        }
        f->renamed = 1;
        step(s);
    }
    return OUT_OK;
}

/* Files in other directories: each replaced by one rename of its own. */
static int rename_others(out_set *s)
{
    size_t i;
    for (i = 0; i < s->n_files; ++i) {
        out_file *f = &s->files[i];
        int dfd = s->dirs[f->dir].fd;
        if (f->dir == 0) {
            continue;
        }
        if (renameat(dfd, f->tmp_name, dfd, f->final_path + f->base_off) != 0 ||
            sync_fd(dfd) != 0) {
            int err = errno;
            set_fmt(s, "the outputs in '%s' are committed, but '%s' is not: %s",
                    s->dirs[0].path, f->final_path, strerror(err));
            remove_temps(s, 0);
            finished(s);
            return OUT_ERR_IO;
        }
        f->renamed = 1;
        step(s);
    }
    return OUT_OK;
}

int out_set_commit(out_set *s)
{
    size_t i, n_primary = 0;
    char where[OUT_PATH_MAX + NAME_LEN_MAX + 2];
    if (s == NULL) {
        return OUT_ERR_ARG;
    }
    s->step = 0;
    close_all(s, 1);
    refuse_dirs(s);
    if (!s->failed && sync_new_dirs(s) != 0) {
        s->failed = 1;
    }
    for (i = 0; i < s->n_files; ++i) {
        n_primary += (s->files[i].dir == 0);
    }
    if (s->failed || (n_primary > 0 && place_journal(s) != 0)) {
        remove_temps(s, 0);
        remove_dirs(s);
        finished(s);
        return OUT_ERR_IO;
    }
    if (rename_primary(s) != OUT_OK) {
        return OUT_ERR_IO;
    }
    if (n_primary > 0 && (sync_fd(s->dirs[0].fd) != 0 ||
                          unlinkat(s->dirs[0].fd, JOURNAL, 0) != 0 ||
                          sync_fd(s->dirs[0].fd) != 0)) {
        set_msg(s, "cannot sync or remove the commit journal (the next igi-sim run finishes "
                   "the commit)", shown(s->dirs[0].path, JOURNAL, where, sizeof where), errno);
        remove_temps(s, 0);
        finished(s);
        return OUT_ERR_IO;
    }
    if (n_primary > 0) {
        step(s);
    }
    if (rename_others(s) != OUT_OK) {
        return OUT_ERR_IO;
    }
    finished(s);
    return OUT_OK;
}

void out_set_abort(out_set *s)
{
    if (s == NULL) {
        return;
    }
    close_all(s, 0);
    remove_temps(s, 0);
    remove_dirs(s);
    finished(s);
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

void json_number_exact(json_writer *w, const char *key, double v)
{
    member(w, key);
    if (isfinite(v)) {
        (void)fprintf(w->fp, "%.17g", v);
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
