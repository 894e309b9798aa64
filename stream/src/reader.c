/*
 * reader.c -- reader of the filter input stream (reader.h,
 * docs/filter_inputs.md): the line parser, the memory source and the order
 * rules.  Always double.
 */
#include "igi_stream/reader.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MAX_TOKENS 16

/* Number of numeric fields after the keyword, per record kind. */
#define N_INIT 8
#define N_INS 12
#define N_TU 1
#define N_PR 6
#define N_PRR 9
#define N_BARO 2

static void set_msg(char *msg, size_t msg_len, const char *text, const char *tok)
{
    if (msg == NULL || msg_len == 0) {
        return;
    }
    if (tok != NULL) {
        (void)snprintf(msg, msg_len, "%s '%.40s'", text, tok);
    } else {
        (void)snprintf(msg, msg_len, "%s", text);
    }
}

/* Split s in place on blanks; stops at '#'.  Returns the token count, or
 * MAX_TOKENS + 1 when there are too many. */
static size_t tokenize(char *s, char *tok[MAX_TOKENS])
{
    size_t n = 0;
    char *p = s;
    char *hash = strchr(s, '#');
    if (hash != NULL) {
        *hash = '\0';
    }
    for (;;) {
        while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n' || *p == '\f' ||
               *p == '\v') {
            p++;
        }
        if (*p == '\0') {
            break;
        }
        if (n == MAX_TOKENS) {
            return MAX_TOKENS + 1;
        }
        tok[n++] = p;
        while (*p != '\0' && *p != ' ' && *p != '\t' && *p != '\r' && *p != '\n' &&
               *p != '\f' && *p != '\v') {
            p++;
        }
        if (*p != '\0') {
            *p++ = '\0';
        }
    }
    return n;
}

/* Parse a finite double occupying the whole token.  Underflow (ERANGE with
 * a subnormal or zero result) is the correctly rounded value and is kept:
 * the writer prints subnormals too; only overflow (HUGE_VAL) is refused. */
static int parse_num(const char *tok, double *out)
{
    char *end = NULL;
    double v;
    errno = 0;
    v = strtod(tok, &end);
    if (end == tok || *end != '\0' || (errno == ERANGE && fabs(v) == HUGE_VAL) ||
        !isfinite(v)) {
        return -1;
    }
    *out = v;
    return 0;
}

static int parse_nums(char *tok[], size_t count, double *vals, char *msg, size_t msg_len)
{
    size_t i;
    for (i = 0; i < count; i++) {
        if (parse_num(tok[i], &vals[i]) != 0) {
            set_msg(msg, msg_len, "not a finite number:", tok[i]);
            return -1;
        }
    }
    return 0;
}

static int parse_sat_id(const char *tok, int *id)
{
    char *end = NULL;
    long v;
    errno = 0;
    v = strtol(tok, &end, 10);
    if (end == tok || *end != '\0' || errno == ERANGE || v < 0 || v > STREAM_SAT_ID_MAX) {
        return -1;
    }
    *id = (int)v;
    return 0;
}

/* The record after the keyword: tok[0..nargs-1] are its fields.  Each
 * returns 1, or -1 with a message. */
typedef int (*parse_fn)(char *tok[], size_t nargs, stream_record *rec, char *msg,
                        size_t msg_len);

static int parse_version(char *tok[], size_t nargs, stream_record *rec, char *msg,
                         size_t msg_len)
{
    if (nargs != 1 || strcmp(tok[0], "1") != 0) {
        set_msg(msg, msg_len, "unsupported stream version (want 'stream 1')", NULL);
        return -1;
    }
    rec->kind = STREAM_REC_VERSION;
    rec->version = 1;
    return 1;
}

static int parse_design(char *tok[], size_t nargs, stream_record *rec, char *msg,
                        size_t msg_len)
{
    if (nargs != 3 || strlen(tok[0]) != 1 || tok[0][0] < 'A' || tok[0][0] > STREAM_DESIGN_LAST ||
        strcmp(tok[1], "linearization") != 0) {
        set_msg(msg, msg_len, "bad design record", NULL);
        return -1;
    }
    if (stream_linearization_parse(tok[2], &rec->linearization) != 0) {
        set_msg(msg, msg_len, "unknown linearization:", tok[2]);
        return -1;
    }
    rec->kind = STREAM_REC_DESIGN;
    rec->design = tok[0][0];
    return 1;
}

static int parse_init(char *tok[], size_t nargs, stream_record *rec, char *msg,
                      size_t msg_len)
{
    double v[N_INIT];
    if (nargs != N_INIT) {
        set_msg(msg, msg_len, "init needs 8 fields", NULL);
        return -1;
    }
    if (parse_nums(tok, nargs, v, msg, msg_len) != 0) {
        return -1;
    }
    rec->kind = STREAM_REC_INIT;
    rec->t_s = v[0];
    rec->lat_rad = v[1];
    rec->lon_rad = v[2];
    rec->alt_ft = v[3];
    rec->v_enu_fps[0] = v[4];
    rec->v_enu_fps[1] = v[5];
    rec->v_enu_fps[2] = v[6];
    rec->wander_rad = v[7];
    return 1;
}

static int parse_ins(char *tok[], size_t nargs, stream_record *rec, char *msg,
                     size_t msg_len)
{
    double v[N_INS];
    if (nargs != N_INS) {
        set_msg(msg, msg_len, "ins needs 12 fields", NULL);
        return -1;
    }
    if (parse_nums(tok, nargs, v, msg, msg_len) != 0) {
        return -1;
    }
    if (!(v[1] > 0.0)) {
        set_msg(msg, msg_len, "ins dt_s must be > 0:", tok[1]);
        return -1;
    }
    rec->kind = STREAM_REC_INS;
    rec->t_s = v[0];
    rec->dt_s = v[1];
    rec->lat_rad = v[2];
    rec->lon_rad = v[3];
    rec->alt_ft = v[4];
    rec->v_enu_fps[0] = v[5];
    rec->v_enu_fps[1] = v[6];
    rec->v_enu_fps[2] = v[7];
    rec->dv_enu_fps[0] = v[8];
    rec->dv_enu_fps[1] = v[9];
    rec->dv_enu_fps[2] = v[10];
    rec->wander_rad = v[11];
    return 1;
}

static int parse_tu(char *tok[], size_t nargs, stream_record *rec, char *msg,
                    size_t msg_len)
{
    double v[N_TU];
    if (nargs != N_TU) {
        set_msg(msg, msg_len, "tu needs 1 field", NULL);
        return -1;
    }
    if (parse_nums(tok, nargs, v, msg, msg_len) != 0) {
        return -1;
    }
    rec->kind = STREAM_REC_TU;
    rec->t_s = v[0];
    return 1;
}

static int parse_meas(int is_prr, char *tok[], size_t nargs, stream_record *rec, char *msg,
                      size_t msg_len)
{
    double v[N_PRR];
    size_t want = is_prr ? (size_t)N_PRR : (size_t)N_PR;
    if (nargs != want) {
        set_msg(msg, msg_len, is_prr ? "prr needs 9 fields" : "pr needs 6 fields", NULL);
        return -1;
    }
    if (parse_sat_id(tok[1], &rec->sat_id) != 0) {
        set_msg(msg, msg_len, "bad sat_id:", tok[1]);
        return -1;
    }
    /* tok[1] (sat_id) is parsed as a number too, harmlessly. */
    if (parse_nums(tok, nargs, v, msg, msg_len) != 0) {
        return -1;
    }
    rec->kind = is_prr ? STREAM_REC_PRR : STREAM_REC_PR;
    rec->t_s = v[0];
    rec->sat_ecef_ft[0] = v[2];
    rec->sat_ecef_ft[1] = v[3];
    rec->sat_ecef_ft[2] = v[4];
    if (is_prr) {
        rec->sat_vel_ecef_fps[0] = v[5];
        rec->sat_vel_ecef_fps[1] = v[6];
        rec->sat_vel_ecef_fps[2] = v[7];
        rec->z = v[8];
    } else {
        rec->z = v[5];
    }
    return 1;
}

static int parse_pr(char *tok[], size_t nargs, stream_record *rec, char *msg, size_t msg_len)
{
    return parse_meas(0, tok, nargs, rec, msg, msg_len);
}

static int parse_prr(char *tok[], size_t nargs, stream_record *rec, char *msg, size_t msg_len)
{
    return parse_meas(1, tok, nargs, rec, msg, msg_len);
}

/* baro <t_s> <z_ft> */
static int parse_baro(char *tok[], size_t nargs, stream_record *rec, char *msg,
                      size_t msg_len)
{
    double v[N_BARO];
    if (nargs != N_BARO) {
        set_msg(msg, msg_len, "baro needs 2 fields", NULL);
        return -1;
    }
    if (parse_nums(tok, nargs, v, msg, msg_len) != 0) {
        return -1;
    }
    rec->kind = STREAM_REC_BARO;
    rec->t_s = v[0];
    rec->z = v[1];
    return 1;
}

static const struct {
    const char *key;
    parse_fn parse;
} parsers[] = {
    {"stream", parse_version}, {"design", parse_design}, {"init", parse_init},
    {"ins", parse_ins},        {"tu", parse_tu},         {"pr", parse_pr},
    {"prr", parse_prr},        {"baro", parse_baro},
};

int stream_parse_line(const char *line, stream_record *rec, char *msg, size_t msg_len)
{
    char buf[STREAM_MAX_LINE + 1];
    char *tok[MAX_TOKENS];
    size_t n, len, i;

    if (line == NULL || rec == NULL) {
        set_msg(msg, msg_len, "internal: NULL argument", NULL);
        return -1;
    }
    len = strlen(line);
    if (len > STREAM_MAX_LINE) {
        set_msg(msg, msg_len, "line too long", NULL);
        return -1;
    }
    memcpy(buf, line, len + 1);
    n = tokenize(buf, tok);
    if (n == 0) {
        return 0;
    }
    if (n > MAX_TOKENS) {
        set_msg(msg, msg_len, "too many fields", NULL);
        return -1;
    }
    memset(rec, 0, sizeof *rec);
    for (i = 0; i < sizeof parsers / sizeof parsers[0]; i++) {
        if (strcmp(tok[0], parsers[i].key) == 0) {
            return parsers[i].parse(&tok[1], n - 1, rec, msg, msg_len);
        }
    }
    set_msg(msg, msg_len, "unknown record", tok[0]);
    return -1;
}

void stream_reader_reset(stream_reader *r, const char *name)
{
    memset(r, 0, sizeof *r);
    (void)snprintf(r->name, sizeof r->name, "%s", name != NULL ? name : "(stream)");
}

void stream_reader_open_mem(stream_reader *r, const char *text, size_t len, const char *name)
{
    if (r == NULL) {
        return;
    }
    stream_reader_reset(r, name);
    r->buf = text;
    r->len = (text != NULL) ? len : 0;
}

/* Read one physical line of the memory source into out (NUL-terminated,
 * without the newline).  Returns 1 for a line, 0 at the end, -1 when the line
 * is too long. */
static int mem_read_line(stream_reader *r, char out[STREAM_MAX_LINE + 2])
{
    size_t n = 0;
    int got = 0;
    while (r->pos < r->len) {
        char c = r->buf[r->pos++];
        got = 1;
        if (c == '\n') {
            break;
        }
        if (c == '\0') {                 /* a NUL ends the text */
            r->pos = r->len;
            break;
        }
        if (n > STREAM_MAX_LINE) {
            return -1;
        }
        out[n++] = c;
    }
    out[n] = '\0';
    return got;
}

/* The order rules of docs/filter_inputs.md for the next record rec:
 * STREAM_RECORD, or STREAM_ERROR with r failed and its message set. */
static int check_order(stream_reader *r, const stream_record *rec)
{
    char msg[STREAM_MSG_LEN - 72];
    msg[0] = '\0';
    if (!r->seen_version && rec->kind != STREAM_REC_VERSION) {
        (void)snprintf(msg, sizeof msg, "the first record must be 'stream 1'");
    } else if (r->seen_version && rec->kind == STREAM_REC_VERSION) {
        (void)snprintf(msg, sizeof msg, "repeated stream record");
    } else if (rec->kind == STREAM_REC_DESIGN && (r->seen_design || r->seen_init)) {
        (void)snprintf(msg, sizeof msg, "design record repeated or after init");
    } else if (rec->kind == STREAM_REC_INIT && r->seen_init) {
        (void)snprintf(msg, sizeof msg, "repeated init record");
    } else if (rec->kind >= STREAM_REC_INS && !r->seen_init) {
        (void)snprintf(msg, sizeof msg, "record before init");
    }
    if (msg[0] != '\0') {
        r->failed = 1;
        (void)snprintf(r->msg, sizeof r->msg, "%s:%ld: %s", r->name, r->line, msg);
        return STREAM_ERROR;
    }
    if (rec->kind == STREAM_REC_VERSION) {
        r->seen_version = 1;
    } else if (rec->kind == STREAM_REC_DESIGN) {
        r->seen_design = 1;
    } else if (rec->kind == STREAM_REC_INIT) {
        r->seen_init = 1;
    }
    return STREAM_RECORD;
}

int stream_reader_next(stream_reader *r, stream_record *rec)
{
    char line[STREAM_MAX_LINE + 2];
    char msg[STREAM_MSG_LEN - 72];
    if (r == NULL || rec == NULL) {
        return STREAM_ERROR;
    }
    if (r->failed) {
        return STREAM_ERROR;
    }
    if (r->read_line == NULL && r->buf == NULL) {
        r->failed = 1;
        set_msg(r->msg, sizeof r->msg, "reader not open", NULL);
        return STREAM_ERROR;
    }
    for (;;) {
        int got = (r->read_line != NULL) ? r->read_line(r, line) : mem_read_line(r, line);
        int res;
        if (got == 0) {
            if (r->io_error) {
                r->failed = 1;
                (void)snprintf(r->msg, sizeof r->msg, "%s: read error", r->name);
                return STREAM_ERROR;
            }
            if (!r->seen_version) {
                r->failed = 1;
                (void)snprintf(r->msg, sizeof r->msg, "%s: empty stream", r->name);
                return STREAM_ERROR;
            }
            return STREAM_END;
        }
        r->line++;
        if (got < 0) {
            r->failed = 1;
            (void)snprintf(r->msg, sizeof r->msg, "%s:%ld: line too long", r->name, r->line);
            return STREAM_ERROR;
        }
        msg[0] = '\0';
        res = stream_parse_line(line, rec, msg, sizeof msg);
        if (res == 0) {
            continue;
        }
        if (res < 0) {
            r->failed = 1;
            (void)snprintf(r->msg, sizeof r->msg, "%s:%ld: %s", r->name, r->line, msg);
            return STREAM_ERROR;
        }
        rec->line = r->line;
        return check_order(r, rec);
    }
}

void stream_reader_close(stream_reader *r)
{
    if (r == NULL) {
        return;
    }
    if (r->close_source != NULL) {
        r->close_source(r);
        r->close_source = NULL;
    }
    r->read_line = NULL;
    r->buf = NULL;
}
