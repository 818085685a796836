/* coning/deck.h -- YAML input decks (libyaml), kept as a tree that remembers
 * where each value came from, so every message can say file:line:col.
 *
 * A deck:
 *   model: aec_bearing          # a name from `coning models`
 *   parameters: { key: value }  # the model's parameters, SI or "value unit"
 *   initial:    { key: value }  # initial conditions
 *   analysis: simulate          # a name from `coning analyses`
 *   run:        { key: value }  # the analysis's settings
 *   (analysis-specific sections, e.g. sweep:)
 * --set a.b.c=value overrides or adds any value; a value written in
 * brackets is a list (--set 'parameters.cone_axis=[1, 0, 0]').
 *
 * Thread safety: a deck that is not being changed may be read from any
 * number of threads (the getters and coning_deck_bind are const);
 * coning_deck_set*, _set_base and _free need exclusive access. Distinct
 * decks are independent (sweeps clone one per case). */
#ifndef CONING_DECK_H
#define CONING_DECK_H

#include <stddef.h>
#include "coning/err.h"
#include "coning/model.h"
#include "coning/units.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct coning_deck coning_deck;
typedef struct coning_node coning_node;

typedef enum {
  CONING_NODE_SCALAR,
  CONING_NODE_MAP,
  CONING_NODE_SEQ
} coning_node_kind;

int coning_deck_load(coning_deck **out, const char *path, coning_err *err);
int coning_deck_parse(coning_deck **out, const char *name, const char *text,
                      size_t len, coning_err *err);
/* Deep copy (for sweep cases). */
int coning_deck_clone(coning_deck **out, const coning_deck *d, coning_err *err);
void coning_deck_free(coning_deck *d);

/* "a.b.c=value" (value may be a unit string, or a list "[v1, v2, ...]"
 * whose items may carry units). Creates missing maps. A key that holds
 * dots (a sweep axis named by a parameter path) is written in double
 * quotes: sweep.grid."parameters.c".n=9 (quote the whole argument for the
 * shell: --set 'sweep.grid."parameters.c".n=9'); the path ends at the
 * first '=' outside quotes. */
int coning_deck_set(coning_deck *d, const char *assignment, coning_err *err);
/* Set path to a scalar text (no parsing of '='; keys quoted as above). */
int coning_deck_set_path(coning_deck *d, const char *path, const char *value,
                         coning_err *err);

const char *coning_deck_file(const coning_deck *d);
/* The directory relative file names in the deck are resolved against: by
 * default the deck file's (NULL if its name has none: the working
 * directory). A deck made from another's text (a sweep's case template)
 * keeps the original's. coning_deck_base writes into buf if needed. */
int coning_deck_set_base(coning_deck *d, const char *dir, coning_err *err);
const char *coning_deck_base(const coning_deck *d, char *buf, size_t len);
const coning_node *coning_deck_root(const coning_deck *d);
/* Node at a dotted path from the root ("initial.w[1]": item 1 of a list),
 * or NULL. */
const coning_node *coning_deck_get(const coning_deck *d, const char *path);

coning_node_kind coning_node_kind_of(const coning_node *n);
const char *coning_node_text(const coning_node *n); /* scalar, else NULL */
int coning_node_quoted(const coning_node *n);       /* scalar was quoted */
int coning_node_line(const coning_node *n);         /* 1-based; 0 for --set */
int coning_node_col(const coning_node *n);
size_t coning_node_size(const coning_node *n); /* map entries / seq items */
const coning_node *coning_node_item(const coning_node *seq, size_t i);
const char *coning_node_key(const coning_node *map, size_t i);
const coning_node *coning_node_keynode(const coning_node *map, size_t i);
const coning_node *coning_node_value(const coning_node *map, size_t i);
const coning_node *coning_node_get(const coning_node *map, const char *key);

/* "file:line:col" of a node into buf (line 0: "file:--set"). */
const char *coning_node_where(const coning_deck *d, const coning_node *n,
                              char *buf, size_t len);

/* Read a scalar node as a real in si_unit; errors carry where and key. */
int coning_node_real(const coning_deck *d, const coning_node *n,
                     const char *key, const coning_units *u,
                     const char *si_unit, double *v, coning_err *err);

/* Bind the entries of `map` (a section) to the table's parameters of that
 * section, writing into dst. Unknown keys (with the nearest valid name),
 * wrong types, bad units and out-of-range values are errors; required
 * parameters that are missing are errors. map may be NULL (all defaults).
 * `path` names the section in messages ("parameters"). */
int coning_deck_bind(const coning_deck *d, const coning_node *map,
                     const char *path, const coning_param *tab, size_t n,
                     int section, const coning_units *u, void *dst,
                     coning_err *err);

/* "file:line:col" of the value at a dotted path, else of its section, else
 * the file name: where a check across several settings points. */
const char *coning_deck_where_path(const coning_deck *d, const char *path,
                                   char *buf, size_t len);

/* The parameter row a dotted path names, through records: for
 * "parameters.dampers[1].c" the field `c` of the kind that the deck's
 * parameters.dampers[1] has (its tag), for "parameters.J11" the row J11
 * of tab in `section`. NULL if the path names no row. */
const coning_param *coning_deck_param_at(const coning_deck *d, const char *path,
                                         const coning_param *tab, size_t n,
                                         int section);

/* Edit distance, for "did you mean" (exposed for tests). */
size_t coning_edit_distance(const char *a, const char *b);
/* The valid name nearest to key among names (NULL-terminated), or NULL if
 * none is close. */
const char *coning_nearest(const char *key, const char *const *names);

#ifdef __cplusplus
}
#endif
#endif
