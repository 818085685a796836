/* src/core/deck.c -- YAML decks (libyaml) as a tree of nodes that remember
 * file, line and column, so every message can say where. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <yaml.h>
#include "coning/deck.h"

struct coning_node {
  coning_node_kind kind;
  char *text; /* scalar */
  int quoted;
  int line, col;
  size_t n, cap;
  coning_node **keys; /* map: scalar key nodes */
  coning_node **vals; /* map values / seq items */
};

struct coning_deck {
  char *file;
  char *base; /* directory of relative file names (NULL: the file's) */
  coning_node *root;
};

static void node_free(coning_node *n)
{
  if (!n) return;
  free(n->text);
  for (size_t i = 0; i < n->n; i++) {
    if (n->keys) node_free(n->keys[i]);
    node_free(n->vals[i]);
  }
  free(n->keys);
  free(n->vals);
  free(n);
}

static coning_node *node_new(coning_node_kind k, int line, int col)
{
  coning_node *n = calloc(1, sizeof *n);
  if (n) {
    n->kind = k;
    n->line = line;
    n->col = col;
  }
  return n;
}

static int node_push(coning_node *n, coning_node *key, coning_node *val)
{
  if (n->n == n->cap) {
    size_t cap = n->cap ? 2 * n->cap : 8;
    coning_node **v = realloc(n->vals, cap * sizeof *v);
    if (!v) return -1;
    n->vals = v;
    if (n->kind == CONING_NODE_MAP) {
      coning_node **k = realloc(n->keys, cap * sizeof *k);
      if (!k) return -1;
      n->keys = k;
    }
    n->cap = cap;
  }
  if (n->kind == CONING_NODE_MAP) n->keys[n->n] = key;
  n->vals[n->n++] = val;
  return 0;
}

static coning_node *node_clone(const coning_node *s)
{
  coning_node *n = node_new(s->kind, s->line, s->col);
  if (!n) return NULL;
  n->quoted = s->quoted;
  if (s->text && !(n->text = strdup(s->text))) goto fail;
  for (size_t i = 0; i < s->n; i++) {
    coning_node *k = NULL, *v = node_clone(s->vals[i]);
    if (s->kind == CONING_NODE_MAP) k = node_clone(s->keys[i]);
    if (!v || (s->kind == CONING_NODE_MAP && !k) || node_push(n, k, v)) {
      node_free(k);
      node_free(v);
      goto fail;
    }
  }
  return n;
fail:
  node_free(n);
  return NULL;
}

/* ---- loading ------------------------------------------------------------ */

static coning_node *convert(yaml_document_t *doc, yaml_node_t *y,
                            const char *file, int depth, coning_err *err)
{
  int line = (int)y->start_mark.line + 1, col = (int)y->start_mark.column + 1;
  if (depth > 64) {
    coning_errf(err, CONING_EINPUT, "%s:%d:%d: deck nested too deeply", file,
                line, col);
    return NULL;
  }
  coning_node *n = NULL;
  switch (y->type) {
  case YAML_SCALAR_NODE:
    n = node_new(CONING_NODE_SCALAR, line, col);
    if (!n) break;
    n->text = malloc(y->data.scalar.length + 1);
    if (!n->text) break;
    memcpy(n->text, y->data.scalar.value, y->data.scalar.length);
    n->text[y->data.scalar.length] = '\0';
    if (strlen(n->text) != y->data.scalar.length) {
      coning_errf(err, CONING_EINPUT, "%s:%d:%d: NUL byte in a value", file,
                  line, col);
      node_free(n);
      return NULL;
    }
    n->quoted = y->data.scalar.style == YAML_SINGLE_QUOTED_SCALAR_STYLE ||
                y->data.scalar.style == YAML_DOUBLE_QUOTED_SCALAR_STYLE;
    return n;
  case YAML_SEQUENCE_NODE:
    n = node_new(CONING_NODE_SEQ, line, col);
    if (!n) break;
    for (yaml_node_item_t *it = y->data.sequence.items.start;
         it < y->data.sequence.items.top; it++) {
      coning_node *v =
          convert(doc, yaml_document_get_node(doc, *it), file, depth + 1, err);
      if (!v) {
        node_free(n);
        return NULL;
      }
      if (node_push(n, NULL, v)) {
        node_free(v);
        goto nomem;
      }
    }
    return n;
  case YAML_MAPPING_NODE:
    n = node_new(CONING_NODE_MAP, line, col);
    if (!n) break;
    for (yaml_node_pair_t *pr = y->data.mapping.pairs.start;
         pr < y->data.mapping.pairs.top; pr++) {
      yaml_node_t *ky = yaml_document_get_node(doc, pr->key);
      if (ky->type != YAML_SCALAR_NODE) {
        coning_errf(
            err, CONING_EINPUT, "%s:%d:%d: expected a plain key, got a %s",
            file, (int)ky->start_mark.line + 1, (int)ky->start_mark.column + 1,
            ky->type == YAML_MAPPING_NODE ? "mapping" : "sequence");
        node_free(n);
        return NULL;
      }
      coning_node *k = convert(doc, ky, file, depth + 1, err);
      if (!k) {
        node_free(n);
        return NULL;
      }
      for (size_t i = 0; i < n->n; i++)
        if (!strcmp(n->keys[i]->text, k->text)) {
          coning_errf(err, CONING_EINPUT,
                      "%s:%d:%d: %s: duplicate key (first at line %d)", file,
                      k->line, k->col, k->text, n->keys[i]->line);
          coning_err_set_where(err, file, k->line, k->col);
          coning_err_set_key(err, k->text);
          node_free(k);
          node_free(n);
          return NULL;
        }
      coning_node *v = convert(doc, yaml_document_get_node(doc, pr->value),
                               file, depth + 1, err);
      if (!v) {
        node_free(k);
        node_free(n);
        return NULL;
      }
      if (node_push(n, k, v)) {
        node_free(k);
        node_free(v);
        goto nomem;
      }
    }
    return n;
  default:
    coning_errf(err, CONING_EINPUT, "%s:%d:%d: empty node", file, line, col);
    coning_err_set_where(err, file, line, col);
    return NULL;
  }
nomem:
  node_free(n);
  coning_errf(err, CONING_ENOMEM, "%s: out of memory reading the deck", file);
  return NULL;
}

static int malformed(const yaml_parser_t *parser, const char *name,
                     coning_err *err)
{
  coning_errf(
      err, CONING_EINPUT, "%s:%d:%d: malformed YAML: %s%s%s", name,
      (int)parser->problem_mark.line + 1, (int)parser->problem_mark.column + 1,
      parser->problem ? parser->problem : "syntax error",
      parser->context ? " " : "", parser->context ? parser->context : "");
  coning_err_set_where(err, name, (int)parser->problem_mark.line + 1,
                       (int)parser->problem_mark.column + 1);
  return CONING_EINPUT;
}

/* The event pre-pass: what a deck may hold is checked on libyaml's event
 * stream, before yaml_parser_load builds a document and convert() expands
 * it. An alias is expanded by convert() into a copy of its anchor's whole
 * subtree, so a few hundred bytes of nested aliases ("billion laughs")
 * would become gigabytes; here each anchor's expanded size and height are
 * known when its node ends, and an alias adds them to its parent without
 * expanding anything. Flow nesting stops at DECK_MAX_DEPTH levels, after
 * that many events instead of after the whole 100 000-level document (whose
 * scan is quadratic in libyaml). One document only; no tags: a deck holds
 * plain values, and "!tag 20" or a second "---" document was silently
 * dropped. */
enum {
  DECK_MAX_DEPTH = 64,       /* sections, lists of cases, their values */
  DECK_MAX_ALIASED = 100000, /* nodes aliases may add, in all */
  DECK_MAX_ANCHORS = 4096
};

typedef struct {
  char *name;
  size_t count; /* nodes of the expanded subtree */
  int height;   /* levels of the subtree, 1 for a scalar */
} anchor_info;

typedef struct {
  size_t count;
  int height;
  char *anchor; /* borrowed from the event until its end */
} scan_frame;

static int scan_at(coning_err *err, const char *name, const yaml_mark_t *m,
                   const char *what)
{
  return coning_errf(err, CONING_EINPUT, "%s:%d:%d: %s", name, (int)m->line + 1,
                     (int)m->column + 1, what);
}

static int scan_events(const char *name, const char *text, size_t len,
                       coning_err *err)
{
  yaml_parser_t parser;
  if (!yaml_parser_initialize(&parser))
    return coning_errf(err, CONING_ENOMEM, "%s: cannot start the YAML parser",
                       name);
  yaml_parser_set_input_string(&parser, (const unsigned char *)text, len);
  scan_frame st[DECK_MAX_DEPTH + 2];
  anchor_info *anc = NULL;
  size_t nanc = 0, aliased = 0;
  int depth = 0, ndocs = 0, rc = CONING_OK, done = 0;
  st[0].count = 0, st[0].height = 0, st[0].anchor = NULL;
  char msg[200];
  while (!done && !rc) {
    yaml_event_t ev;
    if (!yaml_parser_parse(&parser, &ev)) {
      rc = malformed(&parser, name, err);
      break;
    }
    const unsigned char *tag = NULL, *anchor = NULL;
    size_t add = 0; /* a finished node: its size and height to the parent */
    int height = 0, leaf = 0;
    switch (ev.type) {
    case YAML_STREAM_END_EVENT:
      done = 1;
      break;
    case YAML_DOCUMENT_START_EVENT:
      if (++ndocs > 1)
        rc = scan_at(err, name, &ev.start_mark,
                     "a second YAML document (a deck is one document: "
                     "remove the \"---\" line and what follows, or merge it)");
      break;
    case YAML_SEQUENCE_START_EVENT:
    case YAML_MAPPING_START_EVENT:
      tag = ev.type == YAML_SEQUENCE_START_EVENT ? ev.data.sequence_start.tag
                                                 : ev.data.mapping_start.tag;
      anchor = ev.type == YAML_SEQUENCE_START_EVENT
                   ? ev.data.sequence_start.anchor
                   : ev.data.mapping_start.anchor;
      if (tag) break;
      if (depth + 1 > DECK_MAX_DEPTH) {
        snprintf(msg, sizeof msg,
                 "deck nested too deeply (more than %d levels)",
                 DECK_MAX_DEPTH);
        rc = scan_at(err, name, &ev.start_mark, msg);
        break;
      }
      depth++;
      st[depth].count = 1;
      st[depth].height = 1;
      st[depth].anchor = NULL;
      if (anchor && !(st[depth].anchor = strdup((const char *)anchor)))
        rc = coning_errf(err, CONING_ENOMEM, "%s: out of memory", name);
      break;
    case YAML_SEQUENCE_END_EVENT:
    case YAML_MAPPING_END_EVENT:
      add = st[depth].count;
      height = st[depth].height;
      anchor = (const unsigned char *)st[depth].anchor;
      leaf = 1;
      depth--;
      break;
    case YAML_SCALAR_EVENT:
      tag = ev.data.scalar.tag;
      anchor = ev.data.scalar.anchor;
      add = 1, height = 1, leaf = 1;
      break;
    case YAML_ALIAS_EVENT: {
      const char *a = (const char *)ev.data.alias.anchor;
      size_t i = nanc;
      while (i > 0 && strcmp(anc[i - 1].name, a)) /* the latest wins */
        i--;
      if (i == 0) {
        snprintf(msg, sizeof msg, "undefined alias *%.60s", a);
        rc = scan_at(err, name, &ev.start_mark, msg);
        break;
      }
      add = anc[i - 1].count, height = anc[i - 1].height, leaf = 1;
      aliased += add;
      if (aliased > DECK_MAX_ALIASED) {
        snprintf(msg, sizeof msg,
                 "aliases expand to more than %d values (nested aliases "
                 "multiply: is this a YAML alias bomb?)",
                 DECK_MAX_ALIASED);
        rc = scan_at(err, name, &ev.start_mark, msg);
      } else if (depth + height > DECK_MAX_DEPTH) {
        snprintf(msg, sizeof msg,
                 "deck nested too deeply through alias *%.60s (more than %d "
                 "levels)",
                 a, DECK_MAX_DEPTH);
        rc = scan_at(err, name, &ev.start_mark, msg);
      }
      anchor = NULL;
      break;
    }
    default:
      break;
    }
    if (!rc && tag) {
      snprintf(msg, sizeof msg,
               "YAML tag %.60s is not supported (a deck holds plain values: "
               "numbers, \"value unit\" strings, names, true/false)",
               (const char *)tag);
      rc = scan_at(err, name, &ev.start_mark, msg);
    }
    if (!rc && leaf) {
      if (st[depth].height < height + 1) st[depth].height = height + 1;
      st[depth].count += add;
      if (anchor) {
        anchor_info *na = nanc < DECK_MAX_ANCHORS
                              ? realloc(anc, (nanc + 1) * sizeof *anc)
                              : NULL;
        char *nm = na ? strdup((const char *)anchor) : NULL;
        if (!na || !nm) {
          free(nm);
          if (na) anc = na;
          rc = nanc >= DECK_MAX_ANCHORS
                   ? scan_at(err, name, &ev.start_mark, "too many anchors")
                   : coning_errf(err, CONING_ENOMEM, "%s: out of memory", name);
        } else {
          anc = na;
          anc[nanc].name = nm;
          anc[nanc].count = add;
          anc[nanc].height = height;
          nanc++;
        }
      }
    }
    if (ev.type == YAML_SEQUENCE_END_EVENT || ev.type == YAML_MAPPING_END_EVENT)
      free(st[depth + 1].anchor);
    yaml_event_delete(&ev);
  }
  while (depth > 0) /* stopped inside nodes */
    free(st[depth--].anchor);
  for (size_t i = 0; i < nanc; i++)
    free(anc[i].name);
  free(anc);
  yaml_parser_delete(&parser);
  return rc;
}

int coning_deck_parse(coning_deck **out, const char *name, const char *text,
                      size_t len, coning_err *err)
{
  *out = NULL;
  int src = scan_events(name, text, len, err);
  if (src) return src;
  yaml_parser_t parser;
  yaml_document_t doc;
  if (!yaml_parser_initialize(&parser))
    return coning_errf(err, CONING_ENOMEM, "%s: cannot start the YAML parser",
                       name);
  yaml_parser_set_input_string(&parser, (const unsigned char *)text, len);
  if (!yaml_parser_load(&parser, &doc)) {
    int rc = malformed(&parser, name, err);
    yaml_parser_delete(&parser);
    return rc;
  }
  int rc = CONING_OK;
  yaml_node_t *root = yaml_document_get_root_node(&doc);
  coning_deck *d = calloc(1, sizeof *d);
  if (!d || !(d->file = strdup(name))) {
    rc = coning_errf(err, CONING_ENOMEM, "%s: out of memory", name);
  } else if (!root) {
    rc = coning_errf(err, CONING_EINPUT,
                     "%s:1:1: empty deck (expected a mapping with model:, "
                     "parameters:, analysis: ...)",
                     name);
    coning_err_set_where(err, name, 1, 1);
  } else if (root->type != YAML_MAPPING_NODE) {
    rc = coning_errf(err, CONING_EINPUT,
                     "%s:%d:%d: expected a mapping of sections (model:, "
                     "parameters:, ...) at the top of the deck",
                     name, (int)root->start_mark.line + 1,
                     (int)root->start_mark.column + 1);
    coning_err_set_where(err, name, (int)root->start_mark.line + 1,
                         (int)root->start_mark.column + 1);
  } else if (!(d->root = convert(&doc, root, name, 0, err))) {
    rc = err ? err->code : CONING_EINPUT;
  }
  yaml_document_delete(&doc);
  yaml_parser_delete(&parser);
  if (rc) {
    coning_deck_free(d);
    return rc;
  }
  *out = d;
  return CONING_OK;
}

/* A deck is text for a person to write: 64 MiB is far beyond any (the
 * largest example is under 10 KiB) and bounds what a mistaken path (a
 * results file, a device) can make us read. */
#define DECK_MAX_BYTES ((size_t)64 << 20)

int coning_deck_load(coning_deck **out, const char *path, coning_err *err)
{
  *out = NULL;
  FILE *f = fopen(path, "rb");
  if (!f)
    return coning_errf(err, CONING_EINPUT, "%s: cannot open deck: %s", path,
                       strerror(errno));
  struct stat sb;
  if (fstat(fileno(f), &sb) == 0 && S_ISDIR(sb.st_mode)) {
    fclose(f);
    return coning_errf(err, CONING_EINPUT,
                       "%s: is a directory (expected a YAML deck file)", path);
  }
  size_t cap = 4096, len = 0;
  char *buf = malloc(cap);
  for (;;) {
    if (!buf) {
      fclose(f);
      return coning_errf(err, CONING_ENOMEM, "%s: out of memory", path);
    }
    len += fread(buf + len, 1, cap - len, f);
    if (len < cap) break;
    if (len > DECK_MAX_BYTES) {
      free(buf);
      fclose(f);
      return coning_errf(err, CONING_EINPUT,
                         "%s: deck larger than %zu MiB (is this a deck?)", path,
                         DECK_MAX_BYTES >> 20);
    }
    /* one byte past the limit tells a file of exactly the limit from a
     * longer one */
    const size_t ncap = cap * 2 > DECK_MAX_BYTES ? DECK_MAX_BYTES + 1 : cap * 2;
    char *nb = realloc(buf, ncap);
    if (!nb) free(buf);
    buf = nb;
    cap = ncap;
  }
  int bad = ferror(f), eno = errno;
  fclose(f);
  if (bad) {
    free(buf);
    return coning_errf(err, CONING_EIO, "%s: read error: %s", path,
                       strerror(eno));
  }
  int rc = coning_deck_parse(out, path, buf, len, err);
  free(buf);
  return rc;
}

int coning_deck_clone(coning_deck **out, const coning_deck *d, coning_err *err)
{
  *out = NULL;
  coning_deck *c = calloc(1, sizeof *c);
  if (!c || !(c->file = strdup(d->file)) ||
      (d->base && !(c->base = strdup(d->base))) ||
      (d->root && !(c->root = node_clone(d->root)))) {
    coning_deck_free(c);
    return coning_errf(err, CONING_ENOMEM, "deck: out of memory");
  }
  *out = c;
  return CONING_OK;
}

void coning_deck_free(coning_deck *d)
{
  if (!d) return;
  node_free(d->root);
  free(d->file);
  free(d->base);
  free(d);
}

int coning_deck_set_base(coning_deck *d, const char *dir, coning_err *err)
{
  char *b = dir ? strdup(dir) : NULL;
  if (dir && !b) return coning_errf(err, CONING_ENOMEM, "deck: out of memory");
  free(d->base);
  d->base = b;
  return CONING_OK;
}

const char *coning_deck_base(const coning_deck *d, char *buf, size_t len)
{
  if (d->base) return d->base;
  const char *slash = strrchr(d->file, '/');
  if (!slash) return NULL;
  snprintf(buf, len, "%.*s", (int)(slash - d->file), d->file);
  return buf;
}

/* ---- --set -------------------------------------------------------------- */

/* A --set value has no place in the file: line 0 ("file:--set"), which
 * also makes a file name in it relative to the working directory. */
static void unplace(coning_node *n)
{
  n->line = n->col = 0;
  for (size_t i = 0; i < n->n; i++) {
    if (n->keys) unplace(n->keys[i]);
    unplace(n->vals[i]);
  }
}

/* The node a --set value stands for: a list when written in brackets
 * ("[1, 0, 0]", items may carry units: ["2 deg", 0]), a mapping when
 * written in braces (a record: "{type: ring, beta: 0.2}"), else the text
 * as one quoted scalar. */
static coning_node *set_value(const char *path, const char *value,
                              coning_err *err)
{
  const char *v = value;
  while (isspace((unsigned char)*v))
    v++;
  const int map = *v == '{';
  if (*v != '[' && !map) {
    coning_node *n = node_new(CONING_NODE_SCALAR, 0, 0);
    if (!n || !(n->text = strdup(value))) {
      node_free(n);
      coning_errf(err, CONING_ENOMEM, "--set: out of memory");
      return NULL;
    }
    n->quoted = 1;
    return n;
  }
  yaml_parser_t parser;
  yaml_document_t doc;
  if (!yaml_parser_initialize(&parser)) {
    coning_errf(err, CONING_ENOMEM, "--set: cannot start the YAML parser");
    return NULL;
  }
  yaml_parser_set_input_string(&parser, (const unsigned char *)v, strlen(v));
  coning_node *n = NULL;
  const char *want = map ? "a mapping {key: value, ...}" : "a list [a, b, ...]";
  if (!yaml_parser_load(&parser, &doc)) {
    coning_errf(err, CONING_EINPUT, "--set %s: expected %s, got \"%s\" (%s)",
                path, want, value,
                parser.problem ? parser.problem : "malformed");
    yaml_parser_delete(&parser);
    return NULL;
  }
  yaml_node_t *root = yaml_document_get_root_node(&doc);
  if (!root || root->type != (map ? YAML_MAPPING_NODE : YAML_SEQUENCE_NODE))
    coning_errf(err, CONING_EINPUT, "--set %s: expected %s, got \"%s\"", path,
                want, value);
  else if ((n = convert(&doc, root, "--set", 0, err)))
    unplace(n);
  yaml_document_delete(&doc);
  yaml_parser_delete(&parser);
  return n;
}

/* Item k of the list in part "name[k]" (br points at its '['): *slot is
 * where the item is kept; for the leaf (an item may be added) *slot is
 * NULL when k is the list's length. */
static int set_index(const char *path, coning_node *seq, const char *br,
                     int leaf, coning_node ***slot, coning_err *err)
{
  char *end;
  const unsigned long k = strtoul(br + 1, &end, 10);
  if (end == br + 1 || *end != ']' || end[1])
    return coning_errf(err, CONING_EINPUT,
                       "--set %s: expected an index name[k] (k = 0, 1, ...)",
                       path);
  if (!seq || seq->kind != CONING_NODE_SEQ)
    return coning_errf(err, CONING_EINPUT,
                       "--set %s: an index [%lu] needs a list in the deck",
                       path, k);
  if (k < seq->n) {
    *slot = &seq->vals[k];
    return CONING_OK;
  }
  if (leaf && k == seq->n) { /* one more item at the end: *slot NULL */
    *slot = NULL;
    return CONING_OK;
  }
  return coning_errf(err, CONING_EINPUT,
                     "--set %s: index %lu beyond the list's %zu item(s)", path,
                     k, seq->n);
}

/* Split a --set path into its keys: parts separated by single dots; a
 * part in double quotes is one key whatever it holds, so that a sweep's
 * axis named by a parameter path is reachable:
 *   sweep.grid."parameters.c".n      -> sweep / grid / parameters.c / n
 * A part not quoted may end in an index, "dampers[1]" (an item of the list
 * dampers). Returns the number of parts (into part[], pointing into buf), or -1 with
 * *why set. */
enum { SET_MAXPARTS = 64 };

static int split_path(const char *path, char *buf, char *part[], int quoted[],
                      const char **why)
{
  int np = 0;
  const char *p = path;
  char *o = buf;
  for (;;) {
    if (np == SET_MAXPARTS) {
      *why = "more than 64 keys";
      return -1;
    }
    quoted[np] = *p == '"';
    part[np++] = o;
    if (*p == '"') {
      const char *q = strchr(p + 1, '"');
      if (!q) {
        *why = "a quoted key without its closing quote";
        return -1;
      }
      if (q == p + 1) {
        *why = "an empty quoted key";
        return -1;
      }
      memcpy(o, p + 1, (size_t)(q - p - 1));
      o += q - p - 1;
      p = q + 1;
      if (*p && *p != '.') {
        *why = "a quoted key followed by more than a dot";
        return -1;
      }
    } else {
      const size_t n = strcspn(p, ".\"");
      if (p[n] == '"') {
        *why = "a quote inside a key (quote the whole key: \"a.b\")";
        return -1;
      }
      if (n == 0) {
        *why = "an empty part";
        return -1;
      }
      memcpy(o, p, n);
      o += n;
      p += n;
    }
    *o++ = '\0';
    if (!*p) return np;
    p++; /* the dot */
    if (!*p) {
      *why = "an empty part";
      return -1;
    }
  }
}

int coning_deck_set_path(coning_deck *d, const char *path, const char *value,
                         coning_err *err)
{
  char buf[512], ex[96];
  char *parts[SET_MAXPARTS];
  int quoted[SET_MAXPARTS];
  const size_t lp = strlen(path);
  const char *why = "more than 511 characters";
  /* every part named: ".=5", "..=5", "run.=5" used to do nothing at all
   * (strtok_r skips empty parts) */
  const int np =
      lp < sizeof buf ? split_path(path, buf, parts, quoted, &why) : -1;
  if (np < 0)
    return coning_errf(err, CONING_EINPUT,
                       "--set \"%s\": expected a path of keys separated by "
                       "single dots (section.key, e.g. run.t_end; a key "
                       "holding dots in double quotes, e.g. "
                       "sweep.grid.\"parameters.c\".n): %s",
                       coning_err_excerpt(path, ex, sizeof ex), why);
  coning_node *n = d->root;
  for (int j = 0; j < np; j++) {
    char *part = parts[j];
    /* not NULL while there is a part after this one */
    const char *next = j + 1 < np ? parts[j + 1] : NULL;
    /* "dampers[1]": item 1 of the list dampers (which must exist, but
     * for the leaf, whose index may be one past the end: an item added) */
    char *br = quoted[j] ? NULL : strchr(part, '[');
    if (br) *br = '\0';
    if (n->kind != CONING_NODE_MAP)
      return coning_errf(err, CONING_EINPUT,
                         "--set %s: \"%s\" is inside a value that is not a "
                         "mapping",
                         path, part);
    coning_node *child = NULL;
    size_t i;
    for (i = 0; i < n->n; i++)
      if (!strcmp(n->keys[i]->text, part)) {
        child = n->vals[i];
        break;
      }
    if (br) {
      *br = '[';
      coning_node **slot = NULL;
      int rc = set_index(path, child, br, !next, &slot, err);
      if (rc) return rc;
      if (!next) {
        coning_node *v = set_value(path, value, err);
        if (!v) return err ? err->code : CONING_EINPUT;
        if (!slot) {
          if (node_push(child, NULL, v)) {
            node_free(v);
            return coning_errf(err, CONING_ENOMEM, "--set: out of memory");
          }
          return CONING_OK;
        }
        node_free(*slot);
        *slot = v;
        return CONING_OK;
      }
      n = *slot;
      continue;
    }
    if (!next) { /* the leaf: replace or add a value */
      coning_node *v = set_value(path, value, err);
      if (!v) return err ? err->code : CONING_EINPUT;
      if (child) {
        node_free(child);
        n->vals[i] = v;
      } else {
        coning_node *k = node_new(CONING_NODE_SCALAR, 0, 0);
        if (!k || !(k->text = strdup(part)) || node_push(n, k, v)) {
          node_free(k);
          node_free(v);
          return coning_errf(err, CONING_ENOMEM, "--set: out of memory");
        }
      }
      return CONING_OK;
    }
    if (!child) {
      coning_node *k = node_new(CONING_NODE_SCALAR, 0, 0);
      child = node_new(CONING_NODE_MAP, 0, 0);
      if (!k || !child || !(k->text = strdup(part)) || node_push(n, k, child)) {
        node_free(k);
        node_free(child);
        return coning_errf(err, CONING_ENOMEM, "--set: out of memory");
      }
    }
    n = child;
  }
  return CONING_OK;
}

int coning_deck_set(coning_deck *d, const char *assignment, coning_err *err)
{
  /* the first '=' outside a quoted key ends the path */
  const char *eq = assignment;
  for (int q = 0; *eq && (q || *eq != '='); eq++)
    if (*eq == '"') q = !q;
  char ex[96];
  if (!*eq || eq == assignment)
    return coning_errf(err, CONING_EINPUT,
                       "--set \"%s\": expected path.to.key=value%s",
                       coning_err_excerpt(assignment, ex, sizeof ex),
                       strchr(assignment, '"')
                           ? " (a quoted key needs its closing quote before "
                             "the =: sweep.grid.\"parameters.c\".n=9)"
                           : "");
  char path[512];
  size_t n = (size_t)(eq - assignment);
  if (n >= sizeof path)
    return coning_errf(err, CONING_EINPUT,
                       "--set \"%s\": path longer than 511 characters",
                       coning_err_excerpt(assignment, ex, sizeof ex));
  memcpy(path, assignment, n);
  path[n] = '\0';
  return coning_deck_set_path(d, path, eq + 1, err);
}

/* ---- access ------------------------------------------------------------- */

const char *coning_deck_file(const coning_deck *d)
{
  return d->file;
}
const coning_node *coning_deck_root(const coning_deck *d)
{
  return d->root;
}
coning_node_kind coning_node_kind_of(const coning_node *n)
{
  return n->kind;
}
const char *coning_node_text(const coning_node *n)
{
  return n && n->kind == CONING_NODE_SCALAR ? n->text : NULL;
}
int coning_node_quoted(const coning_node *n)
{
  return n->quoted;
}
int coning_node_line(const coning_node *n)
{
  return n->line;
}
int coning_node_col(const coning_node *n)
{
  return n->col;
}
size_t coning_node_size(const coning_node *n)
{
  return n && n->kind != CONING_NODE_SCALAR ? n->n : 0;
}
const coning_node *coning_node_item(const coning_node *seq, size_t i)
{
  return seq && seq->kind == CONING_NODE_SEQ && i < seq->n ? seq->vals[i]
                                                           : NULL;
}
const char *coning_node_key(const coning_node *map, size_t i)
{
  return map && map->kind == CONING_NODE_MAP && i < map->n ? map->keys[i]->text
                                                           : NULL;
}
const coning_node *coning_node_keynode(const coning_node *map, size_t i)
{
  return map && map->kind == CONING_NODE_MAP && i < map->n ? map->keys[i]
                                                           : NULL;
}
const coning_node *coning_node_value(const coning_node *map, size_t i)
{
  return map && map->kind == CONING_NODE_MAP && i < map->n ? map->vals[i]
                                                           : NULL;
}
const coning_node *coning_node_get(const coning_node *map, const char *key)
{
  if (!map || map->kind != CONING_NODE_MAP) return NULL;
  for (size_t i = 0; i < map->n; i++)
    if (!strcmp(map->keys[i]->text, key)) return map->vals[i];
  return NULL;
}

const coning_node *coning_deck_get(const coning_deck *d, const char *path)
{
  char buf[512];
  if (strlen(path) >= sizeof buf) return NULL;
  strcpy(buf, path);
  const coning_node *n = d->root;
  char *save = NULL;
  for (char *p = strtok_r(buf, ".", &save); p && n;
       p = strtok_r(NULL, ".", &save)) {
    char *br = strchr(p, '['); /* "w[1]": item 1 of the list w */
    if (br) *br = '\0';
    n = coning_node_get(n, p);
    while (br && n) {
      char *end;
      const unsigned long k = strtoul(br + 1, &end, 10);
      if (*end != ']') return NULL;
      n = coning_node_kind_of(n) == CONING_NODE_SEQ ? coning_node_item(n, k)
          : k == 0 ? n /* a scalar is a list of one */
                   : NULL;
      br = end[1] == '[' ? end + 1 : NULL;
    }
  }
  return n;
}

const char *coning_node_where(const coning_deck *d, const coning_node *n,
                              char *buf, size_t len)
{
  if (!n || n->line == 0)
    snprintf(buf, len, "%s:--set", d->file);
  else
    snprintf(buf, len, "%s:%d:%d", d->file, n->line, n->col);
  return buf;
}

const char *coning_deck_where_path(const coning_deck *d, const char *path,
                                   char *buf, size_t len)
{
  const coning_node *n = coning_deck_get(d, path);
  if (!n) { /* not in the deck: point at its section */
    char sec[64];
    const size_t l = strcspn(path, ".");
    if (l < sizeof sec) {
      memcpy(sec, path, l);
      sec[l] = '\0';
      n = coning_deck_get(d, sec);
    }
  }
  if (n) return coning_node_where(d, n, buf, len);
  snprintf(buf, len, "%s", d->file);
  return buf;
}

const coning_param *coning_deck_param_at(const coning_deck *d, const char *path,
                                         const coning_param *tab, size_t n,
                                         int section)
{
  char buf[512];
  if (strlen(path) >= sizeof buf) return NULL;
  strcpy(buf, path);
  char *p = strchr(buf, '.'); /* past the section's name */
  if (!p) return NULL;
  for (p++;;) {
    const size_t l = strcspn(p, ".[");
    char name[128];
    if (l == 0 || l >= sizeof name) return NULL;
    memcpy(name, p, l);
    name[l] = '\0';
    const coning_param *q = coning_param_find(tab, n, section, name);
    if (!q) return NULL;
    char *end = p + l;
    if (*end == '[') end = strchr(end, ']') ? strchr(end, ']') + 1 : end;
    if (!*end) return q;
    if (*end != '.' || (q->type != CONING_RECORD && q->type != CONING_RECORDS))
      return NULL;
    /* into the record: its kind from the deck's tag */
    *end = '\0';
    const coning_node *rec = coning_deck_get(d, buf);
    *end = '.';
    const coning_record_kind *k = q->nkinds ? &q->kinds[0] : NULL;
    if (q->tag) {
      const char *tv = coning_node_text(coning_node_get(rec, q->tag));
      k = tv ? coning_record_kind_find(q, tv) : NULL;
    }
    if (!k) return NULL;
    tab = k->fields, n = k->nfields, section = CONING_SEC_FIELD;
    p = end + 1;
  }
}

/* ---- did you mean ------------------------------------------------------- */

size_t coning_edit_distance(const char *a, const char *b)
{
  size_t la = strlen(a), lb = strlen(b);
  if (la > 63 || lb > 63) return la > lb ? la : lb;
  size_t row[64];
  for (size_t j = 0; j <= lb; j++)
    row[j] = j;
  for (size_t i = 1; i <= la; i++) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= lb; j++) {
      size_t up = row[j];
      size_t cost =
          tolower((unsigned char)a[i - 1]) != tolower((unsigned char)b[j - 1]);
      size_t best = diag + cost;
      if (up + 1 < best) best = up + 1;
      if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
      row[j] = best;
      diag = up;
    }
  }
  return row[lb];
}

const char *coning_nearest(const char *key, const char *const *names)
{
  const char *best = NULL;
  size_t bd = (size_t)-1;
  int best_case = 0;
  for (size_t i = 0; names[i]; i++) {
    size_t dd = coning_edit_distance(key, names[i]);
    /* among equally near names prefer one whose first letter has the
     * key's case ("cc" -> "c", not "C": c and C are different parameters) */
    const int same_case = key[0] == names[i][0];
    if (dd < bd || (dd == bd && same_case && !best_case)) {
      bd = dd;
      best = names[i];
      best_case = same_case;
    }
  }
  /* close: at most a third of the longer name wrong (and at least 1 edit) */
  if (best) {
    size_t l = strlen(key) > strlen(best) ? strlen(key) : strlen(best);
    if (bd > 1 && bd * 3 > l) best = NULL;
  }
  return best;
}

/* ---- binding ------------------------------------------------------------ */

/* The structured fields of an error just formatted about node n and key
 * (file, line and column of n, key, what was expected); returns rc. */
static int placed(int rc, coning_err *err, const coning_deck *d,
                  const coning_node *n, const char *key, const char *expected)
{
  coning_err_set_where(err, d->file, n ? n->line : 1, n ? n->col : 1);
  coning_err_set_key(err, key);
  if (expected) coning_err_set_expected(err, "%s", expected);
  return rc;
}

int coning_node_real(const coning_deck *d, const coning_node *n,
                     const char *key, const coning_units *u,
                     const char *si_unit, double *v, coning_err *err)
{
  char at[600];
  char want[300];
  snprintf(want, sizeof want, "a number with an optional unit of %s", si_unit);
  if (n->kind != CONING_NODE_SCALAR)
    return placed(
        coning_errf(err, CONING_EINPUT,
                    "%s: %s: expected a number or a \"value unit\" string "
                    "in %s, got a %s",
                    coning_node_where(d, n, at, sizeof at), key, si_unit,
                    n->kind == CONING_NODE_MAP ? "mapping" : "sequence"),
        err, d, n, key, want);
  if (coning_units_parse(u, n->text, si_unit, v, err) != CONING_OK)
    return placed(
        coning_err_prefix(
            err, "%s: %s: ", coning_node_where(d, n, at, sizeof at), key),
        err, d, n, key, err->expected[0] ? NULL : want);
  return CONING_OK;
}

/* true or false only: YAML 1.1's yes/no/on/off (and 1/0, True) made
 * `plots: 1` a boolean where a number or a typo was meant; YAML 1.2 dropped
 * them, and so do we */
static int parse_bool(const char *s, int *b)
{
  if (!strcmp(s, "true")) return *b = 1, 0;
  if (!strcmp(s, "false")) return *b = 0, 0;
  return -1;
}

static int choice_index(const char *choices, const char *s)
{
  size_t ls = strlen(s);
  int idx = 0;
  for (const char *c = choices; *c; idx++) {
    const char *bar = strchr(c, '|');
    size_t l = bar ? (size_t)(bar - c) : strlen(c);
    if (l == ls && !strncmp(c, s, l)) return idx;
    if (!bar) break;
    c = bar + 1;
  }
  return -1;
}

static int range_ok(const coning_param *q, double v)
{
  if (q->flags & CONING_F_NONZERO && v == 0.0) return 0;
  if (q->flags & CONING_F_GT_MIN ? !(v > q->min) : !(v >= q->min)) return 0;
  return v <= q->max;
}

static void range_text(const coning_param *q, char *buf, size_t len)
{
  const char *u = strcmp(q->unit, "1") ? q->unit : "";
  if (q->flags & CONING_F_NONZERO && isinf(q->min) && isinf(q->max))
    snprintf(buf, len, "a non-zero value%s%s", *u ? " in " : "", u);
  else if ((isinf(q->max) || q->max >= 1e300) && q->min == 0.0)
    snprintf(buf, len, "a %s value%s%s",
             q->flags & CONING_F_GT_MIN ? "positive" : "non-negative",
             *u ? " in " : "", u);
  else
    snprintf(buf, len, "a value in %c%g, %g]%s%s%s",
             q->flags & CONING_F_GT_MIN ? '(' : '[', q->min, q->max,
             *u ? " " : "", u, q->flags & CONING_F_NONZERO ? ", non-zero" : "");
}

/* "builtin:baseline": a name with a scheme, not a file path */
static int is_scheme(const char *s)
{
  const char *c = strchr(s, ':');
  return c && c > s && !memchr(s, '/', (size_t)(c - s));
}

static int bind_map(const coning_deck *d, const coning_node *map,
                    const char *path, const coning_param *tab, size_t n,
                    int section, const char *skip, const coning_units *u,
                    char *base, coning_err *err);
static int bind_records(const coning_deck *d, const coning_node *v,
                        const char *key, const coning_param *q,
                        const coning_units *u, char *base, coning_err *err);

static int bind_one(const coning_deck *d, const coning_node *v,
                    const char *path, const coning_param *q,
                    const coning_units *u, char *base, coning_err *err)
{
  char at[600], key[256], rng[200], ex[96];
  coning_node_where(d, v, at, sizeof at);
  snprintf(key, sizeof key, "%s.%s", path, q->key);
  switch (q->type) {
  case CONING_REAL: {
    double x;
    if (coning_node_real(d, v, key, u, q->unit, &x, err)) return err->code;
    if (!range_ok(q, x)) {
      range_text(q, rng, sizeof rng);
      return placed(coning_errf(err, CONING_EINPUT,
                                "%s: %s: expected %s, got %g%s%s", at, key, rng,
                                x, strcmp(q->unit, "1") ? " " : "",
                                strcmp(q->unit, "1") ? q->unit : ""),
                    err, d, v, key, rng);
    }
    *(double *)(base + q->offset) = x;
    return CONING_OK;
  }
  case CONING_INT: {
    const char *s = coning_node_text(v);
    char *end;
    errno = 0;
    long x = s ? strtol(s, &end, 10) : 0;
    if (!s || !*s || *end || errno || x < -2147483647L || x > 2147483647L)
      return placed(coning_errf(err, CONING_EINPUT,
                                "%s: %s: expected an integer, got %s", at, key,
                                s ? coning_err_excerpt(s, ex, sizeof ex)
                                  : "a mapping or sequence"),
                    err, d, v, key, "an integer");
    if (!range_ok(q, (double)x)) {
      range_text(q, rng, sizeof rng);
      return placed(coning_errf(err, CONING_EINPUT,
                                "%s: %s: expected %s, got %ld", at, key, rng,
                                x),
                    err, d, v, key, rng);
    }
    *(int *)(base + q->offset) = (int)x;
    return CONING_OK;
  }
  case CONING_BOOL: {
    const char *s = coning_node_text(v);
    int b;
    if (!s || parse_bool(s, &b))
      return placed(coning_errf(err, CONING_EINPUT,
                                "%s: %s: expected true or false, got %s", at,
                                key,
                                s ? coning_err_excerpt(s, ex, sizeof ex)
                                  : "a mapping or sequence"),
                    err, d, v, key, "true or false");
    *(int *)(base + q->offset) = b;
    return CONING_OK;
  }
  case CONING_ENUM: {
    const char *s = coning_node_text(v);
    int k = s ? choice_index(q->choices, s) : -1;
    if (k < 0)
      return placed(coning_errf(err, CONING_EINPUT,
                                "%s: %s: expected one of %s, got %s", at, key,
                                q->choices,
                                s ? coning_err_excerpt(s, ex, sizeof ex)
                                  : "a mapping or sequence"),
                    err, d, v, key, q->choices);
    *(int *)(base + q->offset) = k;
    return CONING_OK;
  }
  case CONING_STR: {
    const char *s = coning_node_text(v);
    if (!s)
      return placed(
          coning_errf(err, CONING_EINPUT, "%s: %s: expected a string", at, key),
          err, d, v, key, "a string");
    if (strlen(s) >= q->maxlen)
      return placed(coning_errf(err, CONING_EINPUT,
                                "%s: %s: expected at most %zu characters", at,
                                key, q->maxlen - 1),
                    err, d, v, key, "a shorter string");
    /* "" is no value: `appendage: ""` read as the built-in default */
    if (!s[0])
      return placed(coning_errf(err, CONING_EINPUT,
                                "%s: %s: expected a non-empty string (leave "
                                "the key out for the default)",
                                at, key),
                    err, d, v, key, "a non-empty string");
    /* a file named in a deck file is relative to that deck's directory
     * (so a deck runs from any working directory); one given by --set
     * (line 0) is relative to the working directory, as on a command
     * line; "scheme:..." names (builtin:baseline) and the words the table
     * lists in choices ("none") are not paths */
    char dirbuf[4096];
    const char *dir = d ? coning_deck_base(d, dirbuf, sizeof dirbuf) : NULL;
    if ((q->flags & CONING_F_PATH) && v->line > 0 && s[0] != '/' && dir &&
        !is_scheme(s) && !(q->choices && choice_index(q->choices, s) >= 0)) {
      if ((size_t)snprintf(base + q->offset, q->maxlen, "%s/%s", dir, s) >=
          q->maxlen)
        return placed(coning_errf(err, CONING_EINPUT,
                                  "%s: %s: file name too long with the deck's "
                                  "directory (at most %zu characters)",
                                  at, key, q->maxlen - 1),
                      err, d, v, key, "a shorter file name");
      return CONING_OK;
    }
    strcpy(base + q->offset, s);
    return CONING_OK;
  }
  case CONING_VEC: {
    double *dst = (double *)(base + q->offset);
    size_t n = v->kind == CONING_NODE_SEQ ? v->n : 1;
    if (v->kind == CONING_NODE_MAP)
      return placed(coning_errf(err, CONING_EINPUT,
                                "%s: %s: expected a list of values in %s, got "
                                "a mapping",
                                at, key, q->unit),
                    err, d, v, key, "a list of values");
    if (n > q->maxlen)
      return placed(coning_errf(err, CONING_EINPUT,
                                "%s: %s: expected at most %zu values, got %zu",
                                at, key, q->maxlen, n),
                    err, d, v, key, "fewer values");
    for (size_t i = 0; i < n; i++) {
      const coning_node *it = v->kind == CONING_NODE_SEQ ? v->vals[i] : v;
      char ki[340];
      snprintf(ki, sizeof ki, "%s[%zu]", key, i);
      if (coning_node_real(d, it, ki, u, q->unit, &dst[i], err))
        return err->code;
      if (!range_ok(q, dst[i])) {
        range_text(q, rng, sizeof rng);
        return placed(coning_errf(err, CONING_EINPUT,
                                  "%s: %s: expected %s, got %g%s%s",
                                  coning_node_where(d, it, at, sizeof at), ki,
                                  rng, dst[i], strcmp(q->unit, "1") ? " " : "",
                                  strcmp(q->unit, "1") ? q->unit : ""),
                      err, d, it, ki, rng);
      }
    }
    *(size_t *)(base + q->count_offset) = n;
    return CONING_OK;
  }
  case CONING_RECORD:
  case CONING_RECORDS:
    return bind_records(d, v, key, q, u, base, err);
  }
  return coning_errf(err, CONING_EINTERNAL, "%s: bad parameter type", key);
}

/* "a|b|c": the names of q's kinds of record. */
static void kinds_text(const coning_param *q, char *buf, size_t len)
{
  size_t o = 0;
  buf[0] = '\0';
  for (size_t k = 0; k < q->nkinds && o < len; k++)
    o += (size_t)snprintf(buf + o, len - o, "%s%s", k ? "|" : "",
                          q->kinds[k].name ? q->kinds[k].name : "?");
}

/* One record: the mapping v, bound by the fields of its kind into rec.
 * key names it ("parameters.dampers[1]"). */
static int bind_record(const coning_deck *d, const coning_node *v,
                       const char *key, const coning_param *q,
                       const coning_units *u, char *rec, coning_err *err)
{
  char at[600], kinds[300], what[400];
  coning_node_where(d, v, at, sizeof at);
  kinds_text(q, kinds, sizeof kinds);
  if (v->kind != CONING_NODE_MAP) {
    snprintf(what, sizeof what, "a mapping of field: value%s%s%s",
             q->tag ? " with " : "", q->tag ? q->tag : "",
             q->tag ? ": one of " : "");
    if (q->tag) strncat(what, kinds, sizeof what - strlen(what) - 1);
    return placed(
        coning_errf(err, CONING_EINPUT, "%s: %s: expected %s, got %s", at, key,
                    what,
                    v->kind == CONING_NODE_SEQ ? "a sequence" : "a scalar"),
        err, d, v, key, what);
  }
  int k = 0;
  if (q->tag) {
    const coning_node *t = coning_node_get(v, q->tag);
    char tkey[300];
    snprintf(tkey, sizeof tkey, "%s.%s", key, q->tag);
    if (!t)
      return placed(coning_errf(err, CONING_EINPUT,
                                "%s: %s: missing %s (expected one of %s)", at,
                                key, q->tag, kinds),
                    err, d, v, tkey, kinds);
    const char *name = coning_node_text(t);
    const coning_record_kind *rk = name ? coning_record_kind_find(q, name) : 0;
    if (!rk) {
      const char *names[64];
      size_t m = 0;
      for (size_t j = 0; j < q->nkinds && m < 63; j++)
        if (q->kinds[j].name) names[m++] = q->kinds[j].name;
      names[m] = NULL;
      const char *near = name ? coning_nearest(name, names) : NULL;
      coning_node_where(d, t, at, sizeof at);
      return placed(coning_errf(err, CONING_EINPUT,
                                "%s: %s: expected one of %s, got %s%s%s%s", at,
                                tkey, kinds,
                                name ? name : "a mapping or sequence",
                                near ? " (did you mean \"" : "",
                                near ? near : "", near ? "\"?)" : ""),
                    err, d, t, tkey, kinds);
    }
    k = (int)(rk - q->kinds);
  }
  const coning_record_kind *rk = &q->kinds[k];
  memset(rec, 0, q->rec_size);
  coning_params_defaults(rk->fields, rk->nfields, rec);
  *(int *)(rec + q->kind_offset) = k;
  return bind_map(d, v, key, rk->fields, rk->nfields, CONING_SEC_FIELD, q->tag,
                  u, rec, err);
}

/* A RECORD (one mapping) or RECORDS (a list of them) parameter q at the
 * node v, into the parameters struct base. */
static int bind_records(const coning_deck *d, const coning_node *v,
                        const char *key, const coning_param *q,
                        const coning_units *u, char *base, coning_err *err)
{
  char at[600], ki[300];
  size_t *count = (size_t *)(base + q->count_offset);
  *count = 0;
  if (q->type == CONING_RECORD) {
    if (bind_record(d, v, key, q, u, base + q->offset, err)) return err->code;
    *count = 1;
    return CONING_OK;
  }
  coning_node_where(d, v, at, sizeof at);
  if (v->kind != CONING_NODE_SEQ)
    return placed(
        coning_errf(err, CONING_EINPUT,
                    "%s: %s: expected a list of mappings ([{...}, "
                    "{...}]), got a %s",
                    at, key, v->kind == CONING_NODE_MAP ? "mapping" : "scalar"),
        err, d, v, key, "a list of mappings");
  if (v->n > q->maxlen)
    return placed(coning_errf(err, CONING_EINPUT,
                              "%s: %s: expected at most %zu entries (the "
                              "model's capacity), got %zu",
                              at, key, q->maxlen, v->n),
                  err, d, v, key, "fewer entries");
  for (size_t i = 0; i < v->n; i++) {
    snprintf(ki, sizeof ki, "%s[%zu]", key, i);
    if (bind_record(d, v->vals[i], ki, q, u, base + q->offset + i * q->rec_size,
                    err))
      return err->code;
    *count = i + 1;
  }
  return CONING_OK;
}

/* Bind the entries of map to the rows of tab in `section` (skip: a key
 * that is not a field, a record's tag), then check the required ones. */
static int bind_map(const coning_deck *d, const coning_node *map,
                    const char *path, const coning_param *tab, size_t n,
                    int section, const char *skip, const coning_units *u,
                    char *base, coning_err *err)
{
  char at[600];
  const int field = section == CONING_SEC_FIELD;
  if (map && map->kind != CONING_NODE_MAP)
    return placed(coning_errf(err, CONING_EINPUT,
                              "%s: %s: expected a mapping of key: value",
                              coning_node_where(d, map, at, sizeof at), path),
                  err, d, map, path, "a mapping of key: value");
  for (size_t i = 0; map && i < map->n; i++) {
    const char *key = map->keys[i]->text;
    if (skip && !strcmp(key, skip)) continue;
    const coning_param *q = coning_param_find(tab, n, section, key);
    if (!q) {
      const char *names[256];
      size_t m = 0;
      for (size_t j = 0; j < n && m < 254; j++)
        if (tab[j].section == section) names[m++] = tab[j].key;
      if (skip) names[m++] = skip;
      names[m] = NULL;
      const char *near = coning_nearest(key, names);
      coning_node_where(d, map->keys[i], at, sizeof at);
      char full[300];
      snprintf(full, sizeof full, "%s.%s", path, key);
      if (near) {
        coning_errf(err, CONING_EINPUT,
                    "%s: %s: unknown key (did you mean \"%s\"?)", at, full,
                    near);
      } else if (field) { /* a record's few fields: list them */
        char list[400] = "";
        for (size_t j = 0; names[j] && strlen(list) + 40 < sizeof list; j++)
          snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s",
                   j ? ", " : "", names[j]);
        coning_errf(err, CONING_EINPUT, "%s: %s: unknown key (valid: %s)", at,
                    full, list[0] ? list : "none");
      } else {
        coning_errf(err, CONING_EINPUT,
                    "%s: %s: unknown key (valid keys: see `coning %s`)", at,
                    full,
                    section == CONING_SEC_SETTINGS ? "analyses" : "models");
      }
      return placed(err->code, err, d, map->keys[i], full,
                    "a key of the table");
    }
    if (bind_one(d, map->vals[i], path, q, u, base, err)) return err->code;
  }
  for (size_t j = 0; j < n; j++) {
    const coning_param *q = &tab[j];
    if (q->section != section || q->type != CONING_REAL) continue;
    if (isnan(*(double *)(base + q->offset)) &&
        !(q->flags & CONING_F_DERIVED_OK)) {
      if (map)
        coning_node_where(d, map, at, sizeof at);
      else
        snprintf(at, sizeof at, "%s:1:1", d->file);
      char full[300];
      snprintf(full, sizeof full, "%s.%s", path, q->key);
      coning_errf(err, CONING_EINPUT,
                  "%s: %s: missing required %s (expected %s in %s)", at, full,
                  field ? "field" : "parameter", q->doc,
                  strcmp(q->unit, "1") ? q->unit : "dimensionless");
      return placed(err->code, err, d, map, full, q->doc);
    }
  }
  return CONING_OK;
}

int coning_deck_bind(const coning_deck *d, const coning_node *map,
                     const char *path, const coning_param *tab, size_t n,
                     int section, const coning_units *u, void *dst,
                     coning_err *err)
{
  return bind_map(d, map, path, tab, n, section, NULL, u, dst, err);
}
