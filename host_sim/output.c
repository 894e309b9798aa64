/*
 * output.c -- all-or-nothing output files (temporary + rename), CSV and
 * JSON writers.  See output.h.
 */
#define _POSIX_C_SOURCE 200809L

#include "output.h"

#include <errno.h>
#include <math.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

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

/* Add a later error (a failed rollback step) after the first one. */
static void add_msg(out_set *s, const char *what, const char *path, int err)
{
    size_t used = strlen(s->msg);
    if (used + 2 >= sizeof s->msg) {
        return;
    }
    (void)snprintf(s->msg + used, sizeof s->msg - used, "%s%s '%s': %s", used > 0 ? "; " : "",
                   what, path, strerror(err));
}

void out_set_init(out_set *s)
{
    if (s == NULL) {
        return;
    }
    memset(s, 0, sizeof *s);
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

int out_set_mkdir(out_set *s, const char *dir)
{
    char buf[OUT_PATH_MAX];
    size_t len, i;
    if (s == NULL || dir == NULL || dir[0] == '\0') {
        return OUT_ERR_ARG;
    }
    len = strlen(dir);
    if (len >= sizeof buf) {
        set_msg(s, "path too long", dir, 0);
        return OUT_ERR_ARG;
    }
    memcpy(buf, dir, len + 1);
    /* Walk the prefixes "a", "a/b", ... and create the missing ones. */
    for (i = 1; i <= len; ++i) {
        if (buf[i] == '/' || buf[i] == '\0') {
            char saved = buf[i];
            buf[i] = '\0';
            if (!is_dir(buf)) {
                if (mkdir(buf, 0777) != 0 && errno != EEXIST) {
                    set_msg(s, "cannot create directory", buf, errno);
                    return OUT_ERR_IO;
                }
                if (!is_dir(buf)) {
                    set_msg(s, "not a directory", buf, 0);
                    return OUT_ERR_IO;
                }
                if (s->n_dirs < OUT_MAX_DIRS) {
                    memcpy(s->created_dirs[s->n_dirs], buf, i + 1);
                    s->n_dirs++;
                }
            }
            buf[i] = saved;
        }
    }
    return OUT_OK;
}

/* Identity of the directory part of path (".": no slash) for duplicate
 * detection.  Returns 1 when known (the directory can be stat()ed). */
static int dir_identity(const char *path, size_t dlen, unsigned long long *dev,
                        unsigned long long *ino)
{
    char dir[OUT_PATH_MAX];
    struct stat st;
    if (dlen == 0) {
        dir[0] = '.';
        dir[1] = '\0';
    } else {
        memcpy(dir, path, dlen);
        dir[dlen] = '\0';
    }
    if (stat(dir, &st) != 0) {
        return 0;
    }
    *dev = (unsigned long long)st.st_dev;
    *ino = (unsigned long long)st.st_ino;
    return 1;
}

/* Does f name the same file as an earlier output of the set? */
static const out_file *find_same(const out_set *s, const out_file *f)
{
    size_t i;
    for (i = 0; i < s->n_files; ++i) {
        const out_file *g = &s->files[i];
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

int out_set_open(out_set *s, const char *final_path, FILE **fp)
{
    out_file *f;
    const out_file *same;
    const char *slash;
    size_t dlen;
    int k;
    long pid;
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
    /* Temporary and backup in the same directory, so that rename() is atomic. */
    slash = strrchr(final_path, '/');
    dlen = (slash != NULL) ? (size_t)(slash - final_path) + 1 : 0;
    f->base_off = dlen;
    if (final_path[dlen] == '\0') {
        set_msg(s, "not a file name", final_path, 0);
        return OUT_ERR_ARG;
    }
    f->have_dir_id = dir_identity(final_path, dlen, &f->dir_dev, &f->dir_ino);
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
    pid = (long)getpid();
    k = snprintf(f->tmp_path, sizeof f->tmp_path, "%.*s.%s.tmp-%ld", (int)dlen, final_path,
                 final_path + dlen, pid);
    if (k < 0 || (size_t)k >= sizeof f->tmp_path) {
        set_msg(s, "path too long", final_path, 0);
        return OUT_ERR_ARG;
    }
    k = snprintf(f->bak_path, sizeof f->bak_path, "%.*s.%s.bak-%ld", (int)dlen, final_path,
                 final_path + dlen, pid);
    if (k < 0 || (size_t)k >= sizeof f->bak_path) {
        set_msg(s, "path too long", final_path, 0);
        return OUT_ERR_ARG;
    }
    f->fp = fopen(f->tmp_path, "w");
    if (f->fp == NULL) {
        set_msg(s, "cannot create", f->tmp_path, errno);
        return OUT_ERR_IO;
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

static void close_all(out_set *s)
{
    size_t i;
    for (i = 0; i < s->n_files; ++i) {
        out_file *f = &s->files[i];
        if (f->fp != NULL) {
            if (ferror(f->fp)) {
                s->failed = 1;
                set_msg(s, "write error on", f->final_path, 0);
            }
            if (fclose(f->fp) != 0) {
                s->failed = 1;
                set_msg(s, "cannot close", f->tmp_path, errno);
            }
            f->fp = NULL;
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
    size_t i = s->n_dirs;
    while (i > 0) {
        --i;
        (void)rmdir(s->created_dirs[i]); /* fails harmlessly when not empty */
    }
    s->n_dirs = 0;
}

/* Undo a partial commit: remove the final files that were renamed into
 * place, put the backups back, remove the temporaries not yet renamed. */
static void rollback(out_set *s)
{
    size_t i;
    for (i = 0; i < s->n_files; ++i) {
        out_file *f = &s->files[i];
        if (f->renamed) {
            if (remove(f->final_path) != 0) {
                add_msg(s, "rollback: cannot remove", f->final_path, errno);
            }
            f->renamed = 0;
        } else {
            (void)remove(f->tmp_path);
        }
        if (f->has_bak) {
            if (rename(f->bak_path, f->final_path) != 0) {
                add_msg(s, "rollback: cannot restore", f->final_path, errno);
            } else {
                f->has_bak = 0;
            }
        }
    }
}

int out_set_commit(out_set *s)
{
    size_t i;
    struct stat st;
    if (s == NULL) {
        return OUT_ERR_ARG;
    }
    close_all(s);
    if (s->failed) {
        remove_temps(s);
        remove_dirs(s);
        s->n_files = 0;
        return OUT_ERR_IO;
    }
    /* 1. Move pre-existing final files aside (a directory stays: its rename
     * below fails and everything is rolled back). */
    for (i = 0; i < s->n_files; ++i) {
        out_file *f = &s->files[i];
        f->has_bak = 0;
        f->renamed = 0;
        if (lstat(f->final_path, &st) == 0 && !S_ISDIR(st.st_mode)) {
            if (rename(f->final_path, f->bak_path) != 0) {
                set_msg(s, "cannot move aside", f->final_path, errno);
                goto fail;
            }
            f->has_bak = 1;
        }
    }
    /* 2. Every temporary to its final name. */
    for (i = 0; i < s->n_files; ++i) {
        out_file *f = &s->files[i];
        if (rename(f->tmp_path, f->final_path) != 0) {
            set_msg(s, "cannot rename to", f->final_path, errno);
            goto fail;
        }
        f->renamed = 1;
    }
    /* 3. Success: the backups go. */
    for (i = 0; i < s->n_files; ++i) {
        if (s->files[i].has_bak) {
            (void)remove(s->files[i].bak_path);
        }
    }
    s->n_files = 0;
    s->n_dirs = 0;
    return OUT_OK;
fail:
    rollback(s);
    remove_dirs(s);
    s->n_files = 0;
    return OUT_ERR_IO;
}

void out_set_abort(out_set *s)
{
    if (s == NULL) {
        return;
    }
    close_all(s);
    remove_temps(s);
    s->n_files = 0;
    remove_dirs(s);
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
