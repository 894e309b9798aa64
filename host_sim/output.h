/*
 * output.h -- the simulator's output files, written all-or-nothing and
 * committed crash-safe.
 *
 * A run writes several files (DIR/nav_none.csv, DIR/run_<design>.csv,
 * DIR/summary.json, the --dump-inputs and --dump-truth files).  Each is
 * written to a temporary file next to its final name (".<name>.igi-sim-tmp")
 * and renamed over the final name only by out_set_commit(), once the whole
 * run has succeeded.  out_set_abort() removes the temporary files and every
 * directory this set created, so a failed run leaves its directories as
 * they were.
 *
 * Locks: every directory the set writes into is opened and locked (flock,
 * exclusive, not waiting) at its first out_set_open, then recovered (below),
 * and stays locked to the end of the commit or abort.  A directory another
 * process holds is refused (OUT_ERR_BUSY).  The lock ends with its process,
 * so under it every journal and temporary of igi-sim there is a dead
 * writer's: no PID is ever consulted.
 *
 * Commit (the primary directory is that of the first output opened, --out
 * for igi-sim):
 *   1. every temporary is flushed, fsync()ed and closed; the parents of the
 *      directories this set created are fsync()ed;
 *   2. a journal naming the outputs of the primary directory (file names in
 *      it, no paths) is written as ".igi-sim-commit.tmp", fsync()ed and
 *      renamed to ".igi-sim-commit", the directory fsync()ed: that decides;
 *   3. each of its temporaries is renamed over its final name, the
 *      directory fsync()ed, the journal removed (kept on any failure);
 *   4. each output in another directory is renamed on its own (atomic per
 *      file only: a journal spanning directories would need their paths,
 *      which a moved or copied directory makes wrong).
 * Recovery (out_recover, and out_set_open at a directory's first output),
 * under the lock: a journal is rolled forward (the temporaries it names
 * still there renamed; a missing one is renamed already), the directory
 * fsync()ed, the journal removed; then igi-sim's own temporaries (files of
 * this user named ".<name>.igi-sim-tmp" or ".igi-sim-commit.tmp") are
 * removed.  Nothing else is touched.  A journal that igi-sim would not
 * write -- incomplete, naming anything but a plain name of its own
 * directory, a link, another user's, or any other ".igi-sim-commit..."
 * name -- is refused (OUT_ERR_IO, named) and kept, and so is the directory
 * for writing.  So at every instant the primary directory's final names
 * are all-old or all-new, or are made so by the next recovery there.
 *
 * Checks before anything is written (out_set_open): a final path without a
 * file name, naming a directory, or whose directory cannot take a file is
 * refused (OUT_ERR_PATH); so is an output that is the same file as an
 * earlier output (same directory and name, or the same existing file, e.g.
 * through a link: OUT_ERR_DUP) or as an input recorded by
 * out_set_add_input (device and inode of the existing file, links
 * resolved: OUT_ERR_INPUT); a name igi-sim keeps for itself
 * (".igi-sim-commit...", ".<name>.igi-sim-tmp") is refused (OUT_ERR_PATH).
 *
 * Test hook (tests only, compiled in always): with the environment
 * variable IGI_SIM_TEST_CRASH_AT=k (k >= 1) the process kills itself with
 * SIGKILL at the k-th step of out_set_commit (after each temporary is
 * synced, the journal written, the journal placed, each output of the
 * primary directory renamed, the journal removed, each other output
 * renamed).
 *
 * Writers: CSV (a header line, then rows of numbers printed with %.10g;
 * non-finite values as "nan") and a small pretty-printing JSON emitter
 * (non-finite numbers become null).  Write errors are sticky in the set
 * and make out_set_commit() fail.
 *
 * Return codes: OUT_OK 0; OUT_ERR_ARG -1 (NULL, too many files, inputs or
 * directories, path too long); OUT_ERR_IO -2 (a write, sync or rename
 * failed; errno-based text in the message); OUT_ERR_DUP -3 (out_set_open:
 * the path is already an output of the set); OUT_ERR_INPUT -4
 * (out_set_open: the path is an input); OUT_ERR_PATH -5 (the path cannot
 * be an output: no file name, a directory, a directory that cannot be
 * made or written, a reserved name); OUT_ERR_BUSY -6 (another process holds
 * the directory's lock).
 */
#ifndef IGI_SIM_OUTPUT_H
#define IGI_SIM_OUTPUT_H

#include <stddef.h>
#include <stdio.h>

#define OUT_OK 0
#define OUT_ERR_ARG (-1)
#define OUT_ERR_IO (-2)
#define OUT_ERR_DUP (-3)
#define OUT_ERR_INPUT (-4)
#define OUT_ERR_PATH (-5)
#define OUT_ERR_BUSY (-6)

#define OUT_MAX_FILES 16
#define OUT_MAX_INPUTS 4
#define OUT_MAX_MKDIR (OUT_MAX_FILES + 1) /* out_set_mkdir calls: --out and each output's parent */
#define OUT_PATH_MAX 1024
#define OUT_MSG_MAX 1200

typedef struct out_file {
    FILE *fp;
    char final_path[OUT_PATH_MAX];
    char tmp_path[OUT_PATH_MAX];  /* the temporary as given (messages) */
    char tmp_name[256];           /* ".<name>.igi-sim-tmp" in its directory */
    int dir;                      /* the set's directory slot */
    int renamed;                  /* commit: the temporary is now at its final name */
    int have_file_id;             /* the final file existed at open: its identity */
    unsigned long long file_dev, file_ino;
    size_t base_off;              /* offset of the file name in final_path */
} out_file;

/* A directory the set writes into, open and locked (flock) until the end
 * of the commit or abort; slot 0 is the primary one. */
typedef struct out_dir {
    int fd;
    unsigned long long dev, ino;
    char path[OUT_PATH_MAX];      /* as given (messages) */
} out_dir;

/* The directories one out_set_mkdir call created: made[i] != 0 when the
 * prefix of path of length i was made by this set (any depth). */
typedef struct out_dir_chain {
    char path[OUT_PATH_MAX];
    unsigned char made[OUT_PATH_MAX];
    size_t len;
} out_dir_chain;

typedef struct out_set {
    out_file files[OUT_MAX_FILES];
    size_t n_files;
    out_dir_chain chains[OUT_MAX_MKDIR];
    size_t n_chains;
    out_dir dirs[OUT_MAX_FILES];
    size_t n_dirs;
    unsigned long long in_dev[OUT_MAX_INPUTS], in_ino[OUT_MAX_INPUTS];
    char in_path[OUT_MAX_INPUTS][OUT_PATH_MAX];
    size_t n_inputs;
    int failed;                 /* a write error happened */
    long crash_at;              /* test hook: kill at this commit step (0: never) */
    long step;                  /* commit steps done */
    char msg[OUT_MSG_MAX];      /* the first error, for the user */
} out_set;

/* Empty set (nothing created); reads the test hook IGI_SIM_TEST_CRASH_AT. */
void out_set_init(out_set *s);

/* Record an input file (e.g. the scenario), which no output may be.
 * Returns OUT_OK, OUT_ERR_ARG (NULL, more than OUT_MAX_INPUTS, path too
 * long) or OUT_ERR_IO (the file cannot be stat()ed). */
int out_set_add_input(out_set *s, const char *path);

/* Make directory dir and its missing parents (mkdir -p), remembering the
 * ones this set created so that out_set_abort() can remove them.  A call
 * beyond OUT_MAX_MKDIR is refused before anything is created.
 * Returns OUT_OK, OUT_ERR_ARG (NULL, empty, too long, too many calls),
 * OUT_ERR_PATH (a component is not a directory or cannot be made) or
 * OUT_ERR_IO (another mkdir failure). */
int out_set_mkdir(out_set *s, const char *dir);

/* Open a temporary file that becomes final_path at commit.  The directory
 * of final_path must exist (out_set_mkdir); at the first output in it, it
 * is locked and recovered (above).  *fp receives the stream.  Nothing is
 * created when the path is refused.
 * Returns OUT_OK, OUT_ERR_ARG (NULL, too many files, too long),
 * OUT_ERR_PATH (no file name, a directory, a reserved name, the directory
 * cannot be opened or the temporary created there), OUT_ERR_BUSY,
 * OUT_ERR_DUP, OUT_ERR_INPUT or OUT_ERR_IO (the recovery refused a
 * journal or failed, another failure creating the temporary). */
int out_set_open(out_set *s, const char *final_path, FILE **fp);

/* Record a write failure on one of the set's streams (checked at commit). */
void out_set_fail(out_set *s, const char *what);

/* Close and sync every stream, check for write errors and that no final
 * name has become a directory, then commit through the journal (above)
 * and release the locks.  A failure before the journal decides the commit
 * is an abort: the final names are as before.  A rename or sync failing
 * after it leaves the journal in place, for out_recover() to finish.
 * Returns OUT_OK, OUT_ERR_ARG (NULL) or OUT_ERR_IO (message in s->msg). */
int out_set_commit(out_set *s);

/* Close and remove every temporary file, remove the directories this set
 * created (deepest first, only if empty), release the locks. */
void out_set_abort(out_set *s);

/* Lock directory dir, finish the commit journal found there and remove
 * igi-sim's own stale temporaries (above), unlock.  A missing dir is
 * nothing to do.  msg (msglen > 0) gets the reason of a failure.
 * Returns OUT_OK, OUT_ERR_ARG (NULL, msglen 0, path too long),
 * OUT_ERR_PATH (dir cannot be opened), OUT_ERR_BUSY (another process holds
 * its lock) or OUT_ERR_IO (a journal refused, a lock, rename, sync or
 * removal failed). */
int out_recover(const char *dir, char *msg, size_t msglen);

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
/* The same with %.17g: every double reads back exactly (scenario_json.c). */
void json_number_exact(json_writer *w, const char *key, double v);
void json_int(json_writer *w, const char *key, long v);
void json_u64(json_writer *w, const char *key, unsigned long long v);
void json_string(json_writer *w, const char *key, const char *v);
void json_null(json_writer *w, const char *key);

#endif /* IGI_SIM_OUTPUT_H */
