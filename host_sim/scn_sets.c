/*
 * scn_sets.c -- overrides of a scenario ("KEY=VALUE", igi-sim --set), applied
 * to the parsed libyaml document before the schema reads it (docs/scenario.md,
 * "Overrides").
 *
 * KEY is a dotted path of mapping keys with [i] (0-based) for list items, as
 * docs/scenario.md spells the fields; VALUE a plain YAML scalar.  The set
 * puts a new scalar node where the path's scalar was (the old node stays in
 * the document, unreferenced, and is freed with it), or adds the key to its
 * mapping when the file does not have it; a mapping missing along the path
 * is added too (so `filter.design_c.scale_factor` works in a file without
 * `design_c:`).  New nodes carry the mark of the node they replace, or of
 * the mapping they are added to, so that the schema's messages name that
 * line.  Nodes are always looked up by id: adding a node may move the
 * document's node array.
 *
 * libyaml gives an anchor and its aliases one node: a set through such a
 * node would change every place that shares it, so a path that goes
 * through or ends at a node referred to from more than one place is
 * refused (the anchor's name is found by reading the file's events again).
 */
#include "scn_internal.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* One step of a KEY: a mapping key (name, len) or a list index. */
typedef struct set_step {
    const char *name;
    size_t len;
    int is_index;
    size_t index;
} set_step;

/* Largest index accepted in a KEY (no list of the schema comes near it). */
#define SET_INDEX_MAX 999999u

/* "--set 'KEY=VALUE': why" into err; returns SCN_ERR_INVALID. */
static int set_fail(char *err, size_t errlen, const char *set, const char *why)
{
    (void)snprintf(err, errlen, "--set '%s': %s", set, why);
    return SCN_ERR_INVALID;
}

static int name_char(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '_';
}

/* The reason for a character that cannot stand at s in a key. */
static int bad_char(char *err, size_t errlen, const char *set, const char *s)
{
    char why[MSG_MAX];
    unsigned char c = (unsigned char)*s;
    if (c >= 32u && c < 127u) {
        (void)snprintf(why, sizeof why, "character '%c' in the key (names are letters, "
                       "digits and '_', joined by '.', with [i] for list items)", (char)c);
    } else {
        (void)snprintf(why, sizeof why, "byte 0x%02x in the key (names are letters, "
                       "digits and '_', joined by '.', with [i] for list items)", (unsigned)c);
    }
    return set_fail(err, errlen, set, why);
}

/* Split key into steps.  SCN_OK or SCN_ERR_INVALID (message in err). */
static int split_key(const char *set, const char *key, set_step *steps, size_t *n_steps,
                     char *err, size_t errlen)
{
    const char *s = key;
    size_t n = 0;
    char why[MSG_MAX];
    if (*s == '\0') {
        return set_fail(err, errlen, set, "empty key");
    }
    while (*s != '\0') {
        set_step *st;
        if (n >= SCN_SET_MAX_STEPS) {
            (void)snprintf(why, sizeof why, "more than %d names and indexes in the key",
                           SCN_SET_MAX_STEPS);
            return set_fail(err, errlen, set, why);
        }
        st = &steps[n++];
        memset(st, 0, sizeof *st);
        if (*s == '[') {
            const char *d = s + 1;
            size_t v = 0, digits = 0;
            while (*d >= '0' && *d <= '9' && digits < 7u) {
                v = v * 10u + (size_t)(*d - '0');
                ++d;
                ++digits;
            }
            if (n == 1u || digits == 0 || *d != ']' || v > SET_INDEX_MAX) {
                (void)snprintf(why, sizeof why,
                               n == 1u ? "the key starts with an index ('%.40s')"
                                       : "bad index at '%.40s' (expected [0], [1], ... up to "
                                         "[999999], after a name)",
                               s);
                return set_fail(err, errlen, set, why);
            }
            st->is_index = 1;
            st->index = v;
            s = d + 1;
        } else {
            st->name = s;
            while (name_char(*s)) {
                ++s;
            }
            st->len = (size_t)(s - st->name);
            if (st->len == 0) {
                return (*s == '.' || *s == '[') ? set_fail(err, errlen, set,
                                                           "empty name in the key")
                                                : bad_char(err, errlen, set, s);
            }
        }
        if (*s == '.') {
            ++s;
            if (*s == '\0' || *s == '.' || *s == '[') {
                return set_fail(err, errlen, set, "empty name in the key");
            }
        } else if (*s != '[' && *s != '\0') {
            return bad_char(err, errlen, set, s);
        }
    }
    *n_steps = n;
    return SCN_OK;
}

/* VALUE must read back as itself as one plain YAML scalar (no quotes,
 * comment, anchor, tag, flow collection, "key: value" or line break). */
static int check_value(const char *set, const char *value, char *err, size_t errlen)
{
    yaml_parser_t parser;
    yaml_document_t doc;
    yaml_node_t *root;
    int ok;
    if (value[0] == '\0') {
        return SCN_OK;   /* the empty plain scalar: YAML's null, as "key:" in a file */
    }
    if (!yaml_parser_initialize(&parser)) {
        return set_fail(err, errlen, set, "cannot initialize libyaml");
    }
    yaml_parser_set_input_string(&parser, (const unsigned char *)value, strlen(value));
    ok = yaml_parser_load(&parser, &doc);
    yaml_parser_delete(&parser);
    if (!ok) {
        return set_fail(err, errlen, set, "VALUE is not a plain YAML scalar (a YAML syntax "
                                          "error)");
    }
    root = yaml_document_get_root_node(&doc);
    ok = root != NULL && root->type == YAML_SCALAR_NODE &&
         root->data.scalar.style == YAML_PLAIN_SCALAR_STYLE &&
         root->data.scalar.length == strlen(value) &&
         memcmp(root->data.scalar.value, value, root->data.scalar.length) == 0;
    yaml_document_delete(&doc);
    if (!ok) {
        return set_fail(err, errlen, set,
                        "VALUE is not a plain YAML scalar that reads as itself (no quotes, "
                        "comments, anchors, tags, lists, mappings or line breaks)");
    }
    return SCN_OK;
}

int scn_sets_check(const char *const *sets, size_t n_sets, scn_set *out, char *err,
                   size_t errlen)
{
    size_t i;
    for (i = 0; i < n_sets; ++i) {
        const char *set = sets[i];
        const char *eq = strchr(set, '=');
        set_step steps[SCN_SET_MAX_STEPS];
        size_t n_steps = 0, klen;
        scn_set *o = &out[i];
        memset(o, 0, sizeof *o);
        o->text = set;
        if (eq == NULL) {
            return set_fail(err, errlen, set, "no '=' (expected KEY=VALUE)");
        }
        klen = (size_t)(eq - set);
        if (klen >= sizeof o->key) {
            (void)snprintf(err, errlen, "--set '%s': the key is longer than %d characters", set,
                           (int)sizeof o->key - 1);
            return SCN_ERR_INVALID;
        }
        memcpy(o->key, set, klen);
        o->key[klen] = '\0';
        o->value = eq + 1;
        TRY(split_key(set, o->key, steps, &n_steps, err, errlen));
        TRY(check_value(set, o->value, err, errlen));
    }
    return SCN_OK;
}

/* The shown path of the first n steps ("jamming[0]"), for messages. */
static void path_text(const set_step *steps, size_t n, char *buf, size_t len)
{
    size_t i;
    buf[0] = '\0';
    for (i = 0; i < n; ++i) {
        char part[FIELD_MAX];
        if (steps[i].is_index) {
            (void)snprintf(part, sizeof part, "[%lu]", (unsigned long)steps[i].index);
        } else {
            (void)snprintf(part, sizeof part, "%s%.*s", i > 0 ? "." : "", (int)steps[i].len,
                           steps[i].name);
        }
        scn_append(buf, len, part);
    }
}

static const char *kind_name(const yaml_node_t *n)
{
    if (n->type == YAML_MAPPING_NODE) {
        return "a mapping";
    }
    return n->type == YAML_SEQUENCE_NODE ? "a list" : "a scalar";
}

/* The pair of mapping node m whose plain scalar key is the step's name
 * (index into its pairs), or -1. */
static long find_pair(yaml_document_t *doc, int m, const set_step *st)
{
    yaml_node_t *mn = yaml_document_get_node(doc, m);
    yaml_node_pair_t *pair;
    for (pair = mn->data.mapping.pairs.start; pair < mn->data.mapping.pairs.top; ++pair) {
        yaml_node_t *k = yaml_document_get_node(doc, pair->key);
        if (k != NULL && k->type == YAML_SCALAR_NODE &&
            k->data.scalar.style == YAML_PLAIN_SCALAR_STYLE && k->data.scalar.length == st->len &&
            memcmp(k->data.scalar.value, st->name, st->len) == 0) {
            return (long)(pair - mn->data.mapping.pairs.start);
        }
    }
    return -1;
}

/* A new node (scalar text, or an empty block mapping when text is NULL)
 * with the given mark; its id, or 0 when libyaml is out of memory. */
static int new_node(yaml_document_t *doc, const char *text, size_t len, yaml_mark_t mark)
{
    int id;
    yaml_node_t *n;
    if (text != NULL) {
        id = yaml_document_add_scalar(doc, NULL, (yaml_char_t *)(uintptr_t)text, (int)len,
                                      YAML_PLAIN_SCALAR_STYLE);
    } else {
        id = yaml_document_add_mapping(doc, NULL, YAML_BLOCK_MAPPING_STYLE);
    }
    if (id == 0) {
        return 0;
    }
    n = yaml_document_get_node(doc, id);
    n->start_mark = mark;
    n->end_mark = mark;
    return id;
}

/* Add key (the step's name) -> value node to mapping m, all with m's mark.
 * The value is the scalar text, or an empty mapping (text NULL).  Returns
 * the value's id, or 0 when out of memory. */
static int add_pair(yaml_document_t *doc, int m, const set_step *st, const char *text)
{
    yaml_mark_t mark = yaml_document_get_node(doc, m)->start_mark;
    int k = new_node(doc, st->name, st->len, mark);
    int v = k != 0 ? new_node(doc, text, text != NULL ? strlen(text) : 0u, mark) : 0;
    if (v == 0 || !yaml_document_append_mapping_pair(doc, m, k, v)) {
        return 0;
    }
    return v;
}

static int out_of_memory(const scn_set *s, char *err, size_t errlen)
{
    (void)snprintf(err, errlen, "--set '%s': out of memory", s->text);
    return SCN_ERR_IO;
}

/* The number of places in doc (mapping keys and values, list items) that
 * refer to node id; the root counts one more (the document holds it). */
static size_t node_refs(const yaml_document_t *doc, int id)
{
    const yaml_node_t *n;
    size_t refs = id == 1 ? 1u : 0u;
    for (n = doc->nodes.start; n < doc->nodes.top; ++n) {
        if (n->type == YAML_MAPPING_NODE) {
            const yaml_node_pair_t *q;
            for (q = n->data.mapping.pairs.start; q < n->data.mapping.pairs.top; ++q) {
                refs += (size_t)(q->key == id) + (size_t)(q->value == id);
            }
        } else if (n->type == YAML_SEQUENCE_NODE) {
            const yaml_node_item_t *it;
            for (it = n->data.sequence.items.start; it < n->data.sequence.items.top; ++it) {
                refs += (size_t)(*it == id);
            }
        }
    }
    return refs;
}

/* The anchor of the node that starts at mark in the file at path, read
 * from its events, into buf ("" when it cannot be found). */
static void anchor_name(const char *path, yaml_mark_t mark, char *buf, size_t len)
{
    FILE *fp;
    yaml_parser_t parser;
    yaml_event_t ev;
    int done = 0;
    buf[0] = '\0';
    fp = path != NULL ? fopen(path, "rb") : NULL;
    if (fp == NULL) {
        return;
    }
    if (!yaml_parser_initialize(&parser)) {
        (void)fclose(fp);
        return;
    }
    yaml_parser_set_input_file(&parser, fp);
    while (!done && yaml_parser_parse(&parser, &ev)) {   /* ends at the stream's end */
        const yaml_char_t *a = NULL;
        if (ev.type == YAML_SCALAR_EVENT) {
            a = ev.data.scalar.anchor;
        } else if (ev.type == YAML_SEQUENCE_START_EVENT) {
            a = ev.data.sequence_start.anchor;
        } else if (ev.type == YAML_MAPPING_START_EVENT) {
            a = ev.data.mapping_start.anchor;
        }
        if (a != NULL && ev.start_mark.index == mark.index) {
            (void)snprintf(buf, len, "%s", (const char *)a);
            done = 1;
        }
        done = done || ev.type == YAML_STREAM_END_EVENT;
        yaml_event_delete(&ev);
    }
    yaml_parser_delete(&parser);
    (void)fclose(fp);
}

/* SCN_OK when node id is referred to from one place only, else the refusal
 * of set s (SCN_ERR_INVALID). */
static int not_shared(yaml_document_t *doc, const char *path, const scn_set *s, int id,
                      char *err, size_t errlen)
{
    size_t refs = node_refs(doc, id);
    char name[64], why[MSG_MAX];
    if (refs <= 1u) {
        return SCN_OK;
    }
    anchor_name(path, yaml_document_get_node(doc, id)->start_mark, name, sizeof name);
    (void)snprintf(why, sizeof why, "'%s' goes through a YAML alias (anchor %s%s shared by %lu "
                   "places); write the value out in the file",
                   s->key, name[0] != '\0' ? "&" : "", name[0] != '\0' ? name : "(unnamed)",
                   (unsigned long)refs);
    return set_fail(err, errlen, s->text, why);
}

/* "'at'" for a path, "the document root" for the empty one (messages). */
static const char *quoted(const char *at, char *buf, size_t len)
{
    if (at[0] == '\0') {
        return "the document root";
    }
    (void)snprintf(buf, len, "'%s'", at);
    return buf;
}

/* Apply one set: walk its steps from the root, then write the scalar. */
static int apply_one(yaml_document_t *doc, const char *path, scn_set *s, char *err,
                     size_t errlen)
{
    set_step steps[SCN_SET_MAX_STEPS];
    size_t n = 0, i;
    char at[FIELD_MAX], q[FIELD_MAX + 2], why[MSG_MAX];
    int cur, parent = 0;
    long slot = -1;   /* where cur hangs: pair index in parent's mapping, or item index */
    yaml_node_t *cn;
    (void)split_key(s->text, s->key, steps, &n, err, errlen);   /* checked before */
    cur = yaml_document_get_root_node(doc) != NULL ? 1 : 0;      /* the root's id is 1 */
    if (cur == 0) {
        return set_fail(err, errlen, s->text, "the scenario file has no document");
    }
    TRY(not_shared(doc, path, s, cur, err, errlen));
    for (i = 0; i < n; ++i) {
        const set_step *st = &steps[i];
        cn = yaml_document_get_node(doc, cur);
        path_text(steps, i, at, sizeof at);
        if (cn->type == YAML_SCALAR_NODE) {
            (void)snprintf(why, sizeof why, "%s is a scalar: no path leads through it",
                           quoted(at, q, sizeof q));
            return set_fail(err, errlen, s->text, why);
        }
        if (st->is_index) {
            size_t items;
            if (cn->type != YAML_SEQUENCE_NODE) {
                (void)snprintf(why, sizeof why, "'%s' is a mapping, not a list: no item [%lu]",
                               at, (unsigned long)st->index);
                return set_fail(err, errlen, s->text, why);
            }
            items = (size_t)(cn->data.sequence.items.top - cn->data.sequence.items.start);
            if (st->index >= items) {
                (void)snprintf(why, sizeof why, "'%s[%lu]': index out of range ('%s' has %lu "
                               "item%s)", at, (unsigned long)st->index, at,
                               (unsigned long)items, items == 1u ? "" : "s");
                return set_fail(err, errlen, s->text, why);
            }
            parent = cur;
            slot = (long)st->index;
            cur = cn->data.sequence.items.start[st->index];
            TRY(not_shared(doc, path, s, cur, err, errlen));
            continue;
        }
        if (cn->type != YAML_MAPPING_NODE) {
            if (i == 0) {
                return set_fail(err, errlen, s->text, "the document root is a list, not a "
                                                      "mapping of fields");
            }
            (void)snprintf(why, sizeof why, "'%s' is a list: give an index, e.g. '%s[0]'", at,
                           at);
            return set_fail(err, errlen, s->text, why);
        }
        slot = find_pair(doc, cur, st);
        if (slot < 0) {
            /* not in the file: add it (a mapping for a name that follows,
             * the scalar at the end) */
            int last = i + 1 == n;
            int v;
            if (!last && steps[i + 1].is_index) {
                path_text(steps, i + 1, at, sizeof at);
                (void)snprintf(why, sizeof why, "'%s' is not in the file (--set adds keys and "
                               "mappings, not lists)", at);
                return set_fail(err, errlen, s->text, why);
            }
            v = add_pair(doc, cur, st, last ? s->value : NULL);
            if (v == 0) {
                return out_of_memory(s, err, errlen);
            }
            s->line = scn_node_line(yaml_document_get_node(doc, v));
            if (last) {
                return SCN_OK;
            }
            cur = v;
            slot = -1;
            continue;
        }
        parent = cur;
        cur = yaml_document_get_node(doc, cur)->data.mapping.pairs.start[slot].value;
        TRY(not_shared(doc, path, s, cur, err, errlen));
    }
    cn = yaml_document_get_node(doc, cur);
    if (cn->type != YAML_SCALAR_NODE) {
        path_text(steps, n, at, sizeof at);
        (void)snprintf(why, sizeof why, "'%s' is %s, not a scalar (set its fields one by one)",
                       at, kind_name(cn));
        return set_fail(err, errlen, s->text, why);
    }
    {
        yaml_mark_t mark = cn->start_mark;
        int v = new_node(doc, s->value, strlen(s->value), mark);
        yaml_node_t *pn;
        if (v == 0) {
            return out_of_memory(s, err, errlen);
        }
        pn = yaml_document_get_node(doc, parent);
        if (pn->type == YAML_MAPPING_NODE) {
            pn->data.mapping.pairs.start[slot].value = v;
        } else {
            pn->data.sequence.items.start[slot] = v;
        }
        s->line = (int)mark.line + 1;
    }
    return SCN_OK;
}

int scn_sets_apply(yaml_document_t *doc, const char *path, scn_set *sets, size_t n_sets,
                   char *err, size_t errlen)
{
    size_t i;
    for (i = 0; i < n_sets; ++i) {
        TRY(apply_one(doc, path, &sets[i], err, errlen));
    }
    return SCN_OK;
}

/* 1 when b is a longer path through a: a followed by '.' or '['. */
static int extends(const char *a, const char *b)
{
    size_t la = strlen(a);
    return strncmp(a, b, la) == 0 && (b[la] == '.' || b[la] == '[');
}

const scn_set *scn_set_of(const pctx *p, int line, const char *field)
{
    size_t i = p->n_sets;
    while (i > 0) {
        const scn_set *s = &p->sets[--i];
        if (strcmp(s->key, field) == 0 ||
            (line == s->line && (extends(s->key, field) || extends(field, s->key)))) {
            return s;
        }
    }
    return NULL;
}
