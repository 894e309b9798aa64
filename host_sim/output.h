/*
 * output.h -- the simulator's output files, written all-or-nothing.
 *
 * A run writes several files (DIR/nav_none.csv, DIR/run_<design>.csv,
 * DIR/summary.json, the --dump-inputs and --dump-truth files).  Each is
 * written to a temporary file next to its final name (".<name>.tmp-<pid>")
 * and renamed over the final name only by out_set_commit(), once the whole
 * run has succeeded.  out_set_abort() removes the temporary files and any
 * directory this run created, so a failed run leaves --out exactly as it
 * was (pre-existing files untouched).  The commit itself is all-or-nothing
 * too: pre-existing final files are first moved aside to backups in their
 * own directory (".<name>.bak-<pid>"), then every temporary is renamed; if
 * any step fails, what was renamed is removed and the backups are put back,
 * so either every output is replaced or none is.  Backups are deleted only
 * after the last rename succeeded.  Two outputs naming the same file (by
 * directory identity and name, so "d/x" and "d//x" or "./d/x" collide) are
 * refused by out_set_open().
 *
 * Writers: CSV (a header line, then rows of numbers printed with %.10g;
 * non-finite values as "nan") and a small pretty-printing JSON emitter
 * (non-finite numbers become null).  Write errors are sticky in the set
 * and make out_set_commit() fail.
 *
 * Return codes: OUT_OK 0; OUT_ERR_ARG -1 (NULL, too many files, path too
 * long); OUT_ERR_IO -2 (cannot create a directory or file, a write or
 * rename failed; errno-based text in the set's message); OUT_ERR_DUP -3
 * (out_set_open: the path is already an output of the set).
 */
#ifndef IGI_SIM_OUTPUT_H
#define IGI_SIM_OUTPUT_H

#include <stddef.h>
#include <stdio.h>

#define OUT_OK 0
#define OUT_ERR_ARG (-1)
#define OUT_ERR_IO (-2)
#define OUT_ERR_DUP (-3)

#define OUT_MAX_FILES 16
#define OUT_MAX_DIRS 16
#define OUT_PATH_MAX 1024
#define OUT_MSG_MAX 1200

typedef struct out_file {
    FILE *fp;
    char final_path[OUT_PATH_MAX];
    char tmp_path[OUT_PATH_MAX];
    char bak_path[OUT_PATH_MAX];  /* where a pre-existing final file waits during commit */
    int has_bak;                  /* commit: the pre-existing file is at bak_path */
    int renamed;                  /* commit: tmp_path is now at final_path */
    int have_dir_id;              /* the directory's identity below is known */
    unsigned long long dir_dev, dir_ino;  /* identity of the final file's directory */
    size_t base_off;              /* offset of the file name in final_path */
} out_file;

typedef struct out_set {
    out_file files[OUT_MAX_FILES];
    size_t n_files;
    char created_dirs[OUT_MAX_DIRS][OUT_PATH_MAX]; /* made by this run, in order */
    size_t n_dirs;
    int failed;                 /* a write error happened */
    char msg[OUT_MSG_MAX];      /* the first error, for the user */
} out_set;

/* Empty set (nothing created). */
void out_set_init(out_set *s);

/* Make directory dir and its missing parents (mkdir -p), remembering the
 * ones this run created so that out_set_abort() can remove them.
 * Returns OUT_OK, OUT_ERR_ARG or OUT_ERR_IO. */
int out_set_mkdir(out_set *s, const char *dir);

/* Open a temporary file that becomes final_path at commit.  The directory
 * of final_path must exist (out_set_mkdir).  *fp receives the stream.
 * A final_path naming the same file as an earlier output of the set (same
 * directory, same name) is refused with nothing created.
 * Returns OUT_OK, OUT_ERR_ARG, OUT_ERR_IO or OUT_ERR_DUP. */
int out_set_open(out_set *s, const char *final_path, FILE **fp);

/* Record a write failure on one of the set's streams (checked at commit). */
void out_set_fail(out_set *s, const char *what);

/* Close every stream, check for write errors, then replace the final files
 * all-or-nothing: move pre-existing final files aside to backups, rename
 * every temporary to its final name, delete the backups.  On any failure
 * the renamed files are removed, the backups restored, the temporaries and
 * the directories this run created removed: the final paths are as before.
 * Returns OUT_OK or OUT_ERR_IO (message in s->msg). */
int out_set_commit(out_set *s);

/* Close and remove every temporary file, then remove the directories this
 * run created (deepest first, only if empty). */
void out_set_abort(out_set *s);

/* Join dir and name into buf ("dir/name").  Returns OUT_OK or OUT_ERR_ARG
 * (NULL or result longer than buflen - 1). */
int out_path_join(char *buf, size_t buflen, const char *dir, const char *name);

/* --- CSV -------------------------------------------------------------- */

/* Header line: the n column names separated by commas. */
void csv_header(FILE *fp, const char *const *names, size_t n);

/* One row of n numbers (%.10g; non-finite as "nan"). */
void csv_row(FILE *fp, const double *values, size_t n);

/* --- JSON ------------------------------------------------------------- */

#define JSON_MAX_DEPTH 16

typedef struct json_writer {
    FILE *fp;
    int depth;
    int count[JSON_MAX_DEPTH];  /* members written at each level */
    int overflow;               /* nesting beyond JSON_MAX_DEPTH (ignored) */
} json_writer;

/* Start a document on fp (writes nothing yet). */
void json_init(json_writer *w, FILE *fp);

/* Open an object / array: as a member named key of the enclosing object,
 * or (key NULL) as an array element or the top-level value. */
void json_begin_object(json_writer *w, const char *key);
void json_end_object(json_writer *w);
void json_begin_array(json_writer *w, const char *key);
void json_end_array(json_writer *w);

/* Members (key non-NULL) or array elements (key NULL).  Numbers print with
 * %.10g; non-finite as null. */
void json_number(json_writer *w, const char *key, double v);
void json_int(json_writer *w, const char *key, long v);
void json_u64(json_writer *w, const char *key, unsigned long long v);
void json_string(json_writer *w, const char *key, const char *v);
void json_null(json_writer *w, const char *key);

#endif /* IGI_SIM_OUTPUT_H */
