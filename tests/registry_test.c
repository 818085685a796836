/* tests/registry_test.c -- the registries and their tables hold together:
 * every analysis's `models` list names registered models, every table row
 * is whole (a shared table declared with a size constant larger than its
 * rows leaves zeroed rows: no key), offsets lie inside their structs,
 * enums have choices, vectors a count, outputs and plots index outputs.
 * And every model honours the contract on every example deck: a copy of
 * the derived parameters (q = *p) derives again to the same bytes, and
 * with a workspace of its own gives the same right-hand side and outputs
 * as the original (no hidden state, nothing owned by the parameters).
 * `registry_test --dump` prints every row of every table, for comparing a
 * mechanical rewrite of the tables before and after. */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "coning/coning.h"

static void dump_params(const char *owner, const coning_param *t, size_t n)
{
  for (size_t i = 0; i < n; i++) {
    const coning_param *q = &t[i];
    printf("%s param %s unit=%s type=%d sec=%d off=%zu def=%.17g min=%.17g "
           "max=%.17g flags=%u choices=%s maxlen=%zu count=%zu doc=%s\n",
           owner, q->key, q->unit, (int)q->type, q->section, q->offset, q->def,
           q->min, q->max, q->flags, q->choices ? q->choices : "(null)",
           q->maxlen, q->count_offset, q->doc);
    if (q->type != CONING_RECORD && q->type != CONING_RECORDS) continue;
    for (size_t k = 0; k < q->nkinds; k++) {
      char o[256];
      snprintf(o, sizeof o, "%s.%s:%s", owner, q->key, q->kinds[k].name);
      printf("%s kind size=%zu tag=%s kind_off=%zu doc=%s\n", o, q->rec_size,
             q->tag ? q->tag : "(null)", q->kind_offset, q->kinds[k].doc);
      dump_params(o, q->kinds[k].fields, q->kinds[k].nfields);
    }
  }
}

static void dump_quantities(const char *owner, const char *what,
                            const coning_quantity *t, size_t n)
{
  for (size_t i = 0; i < n; i++)
    printf("%s %s %s unit=%s disp=%s scale=%.17g off=%zu doc=%s\n", owner, what,
           t[i].name, t[i].unit, t[i].disp, t[i].scale, t[i].offset, t[i].doc);
}

static void dump(void)
{
  for (const coning_model *const *m = coning_models(); *m; m++) {
    const coning_model *p = *m;
    printf("model %s cite=%s size=%zu nout=%zu cone=%d phase=%d valid=%.17g\n",
           p->name, p->cite, p->params_size, p->noutputs, p->cone_output,
           p->phase_output, p->cone_valid_max);
    dump_params(p->name, p->params, p->nparams);
    dump_quantities(p->name, "derived", p->derived, p->nderived);
    dump_quantities(p->name, "output", p->outputs, p->noutputs);
    for (const int *k = p->plot_outputs; k && *k >= 0; k++)
      printf("%s plot %d\n", p->name, *k);
  }
  for (const coning_analysis *const *a = coning_analyses(); *a; a++) {
    printf("analysis %s models=%s size=%zu sections=%s\n", (*a)->name,
           (*a)->models ? (*a)->models : "(any)", (*a)->settings_size,
           (*a)->sections ? (*a)->sections : "");
    dump_params((*a)->name, (*a)->settings, (*a)->nsettings);
  }
}

/* Rows of a parameter table: whole, inside the struct of `size` bytes. */
static void check_params(const char *owner, const coning_param *t, size_t n,
                         size_t size, int settings);

/* A record parameter: its capacity inside the struct, each kind's fields
 * inside one record, the kind index field too; kinds named when tagged. */
static void check_records(const char *owner, const coning_param *q, size_t size)
{
  CHECK(q->kinds && q->nkinds > 0 && q->rec_size > 0,
        "%s.%s: a record parameter needs kinds and a record size", owner,
        q->key);
  CHECK(q->offset + q->maxlen * q->rec_size <= size &&
            q->count_offset + sizeof(size_t) <= size,
        "%s.%s: %zu records of %zu bytes at %zu beyond %zu bytes", owner,
        q->key, q->maxlen, q->rec_size, q->offset, size);
  CHECK(q->kind_offset + sizeof(int) <= q->rec_size,
        "%s.%s: kind index outside the record", owner, q->key);
  CHECK(q->nkinds == 1 || q->tag, "%s.%s: several kinds need a tag key", owner,
        q->key);
  for (size_t k = 0; k < q->nkinds; k++) {
    char o[256];
    snprintf(o, sizeof o, "%s.%s:%s", owner, q->key,
             q->kinds[k].name ? q->kinds[k].name : "?");
    CHECK(q->kinds[k].name && q->kinds[k].doc, "%s: kind name and doc", o);
    for (size_t j = 0; j < k; j++)
      CHECK(strcmp(q->kinds[j].name, q->kinds[k].name), "%s: kind twice", o);
    check_params(o, q->kinds[k].fields, q->kinds[k].nfields, q->rec_size, 2);
    for (size_t f = 0; f < q->kinds[k].nfields; f++)
      CHECK(!q->tag || strcmp(q->kinds[k].fields[f].key, q->tag),
            "%s: a field may not be named as the tag", o);
  }
}

/* settings: 0 model parameters, 1 analysis settings, 2 record fields */
static void check_params(const char *owner, const coning_param *t, size_t n,
                         size_t size, int settings)
{
  for (size_t i = 0; i < n; i++) {
    const coning_param *q = &t[i];
    CHECK(q->key && q->key[0],
          "%s: row %zu has no key (table shorter than "
          "its size constant?)",
          owner, i);
    if (!q->key) continue;
    CHECK(q->unit && q->doc && q->doc[0], "%s.%s: unit and doc", owner, q->key);
    CHECK(settings == 2   ? q->section == CONING_SEC_FIELD
          : settings == 1 ? q->section == CONING_SEC_SETTINGS
                          : q->section == CONING_SEC_PARAM ||
                                q->section == CONING_SEC_INITIAL,
          "%s.%s: section %d", owner, q->key, q->section);
    if (q->type == CONING_RECORD || q->type == CONING_RECORDS) {
      check_records(owner, q, size);
      continue;
    }
    size_t w = q->type == CONING_REAL  ? sizeof(double)
               : q->type == CONING_VEC ? q->maxlen * sizeof(double)
               : q->type == CONING_STR ? q->maxlen
                                       : sizeof(int);
    CHECK(q->offset + w <= size, "%s.%s: offset %zu + %zu beyond %zu bytes",
          owner, q->key, q->offset, w, size);
    if (q->type == CONING_ENUM)
      CHECK(q->choices && q->def >= 0, "%s.%s: enum without choices", owner,
            q->key);
    if (q->type == CONING_VEC)
      CHECK(q->maxlen > 0 && q->count_offset + sizeof(size_t) <= size,
            "%s.%s: vector capacity %zu, count at %zu", owner, q->key,
            q->maxlen, q->count_offset);
    if (q->type == CONING_STR)
      CHECK(q->maxlen > 1, "%s.%s: string capacity", owner, q->key);
    if (q->type == CONING_REAL && !isnan(q->def))
      CHECK(q->def >= q->min && q->def <= q->max,
            "%s.%s: default %g outside "
            "[%g, %g]",
            owner, q->key, q->def, q->min, q->max);
    for (size_t j = 0; j < i; j++)
      CHECK(!t[j].key || t[j].section != q->section || strcmp(t[j].key, q->key),
            "%s.%s: key twice", owner, q->key);
  }
}

static void check_registries(void)
{
  size_t nm = 0;
  for (const coning_model *const *m = coning_models(); *m; m++, nm++) {
    const coning_model *p = *m;
    CHECK(coning_model_find(p->name) == p, "%s: found by name", p->name);
    check_params(p->name, p->params, p->nparams, p->params_size, 0);
    for (size_t i = 0; i < p->nderived; i++)
      CHECK(p->derived[i].name &&
                p->derived[i].offset + sizeof(double) <= p->params_size,
            "%s: derived row %zu", p->name, i);
    for (size_t i = 0; i < p->noutputs; i++)
      CHECK(p->outputs[i].name && p->outputs[i].unit && p->outputs[i].disp &&
                p->outputs[i].scale != 0,
            "%s: output row %zu", p->name, i);
    CHECK(p->cone_output < (int)p->noutputs &&
              p->phase_output < (int)p->noutputs,
          "%s: cone/phase output", p->name);
    for (const int *k = p->plot_outputs; k && *k >= 0; k++)
      CHECK(*k < (int)p->noutputs, "%s: plot output %d", p->name, *k);
    CHECK((p->nstate > 0) != (p->dim != NULL) && p->derive,
          "%s: a fixed nstate or a dim hook (not both), and derive", p->name);
    CHECK((p->ws_alloc == NULL) == (p->ws_free == NULL) &&
              (!p->reset || p->ws_alloc),
          "%s: ws_alloc and ws_free go together (reset needs them)", p->name);
  }
  CHECK(nm >= 18, "only %zu models", nm);
  for (const coning_analysis *const *a = coning_analyses(); *a; a++) {
    const coning_analysis *p = *a;
    CHECK(coning_analysis_find(p->name) == p, "%s: found by name", p->name);
    CHECK(p->run != NULL, "%s: run", p->name);
    check_params(p->name, p->settings, p->nsettings,
                 p->settings_size ? p->settings_size : 1, 1);
    /* every name in `models` is a registered model */
    for (const char *c = p->models; c && *c;) {
      char name[64];
      const size_t n = strcspn(c, "|");
      snprintf(name, sizeof name, "%.*s", (int)n, c);
      CHECK(coning_model_find(name) != NULL,
            "analysis %s: models names \"%s\", which is not registered",
            p->name, name);
      c += n + (c[n] == '|');
    }
  }
}

/* The contract on one case: copy, re-derive, compare; evaluate both. */
static void contract_case(const coning_case *c, const char *file)
{
  const coning_model *m = c->model;
  coning_err err = {0};
  void *q = malloc(m->params_size);
  if (!q) return;
  memcpy(q, c->p, m->params_size);
  CHECK_OK(coning_model_derive(m, q, &err), &err);
  CHECK(memcmp(q, c->p, m->params_size) == 0,
        "%s (%s): a copy of the parameters derives to different values", file,
        m->name);
  if (m->rhs && m->init && m->output) {
    const size_t n = coning_model_dim(m, c->p), no = m->noutputs;
    double *v = calloc(3 * n + 2 * no + 2, sizeof *v);
    double *y = v, *f1 = y + n, *f2 = f1 + n, *o1 = f2 + n, *o2 = o1 + no + 1;
    void *w1 = NULL, *w2 = NULL;
    CHECK_OK(coning_model_ws_alloc(m, c->p, &w1, &err), &err);
    CHECK_OK(coning_model_ws_alloc(m, q, &w2, &err), &err);
    CHECK_OK(m->init(c->p, y, &err), &err);
    const int r1 = m->rhs(0.0, y, f1, c->p, w1);
    const int r2 = m->rhs(0.0, y, f2, q, w2);
    CHECK(r1 == r2 && !memcmp(f1, f2, n * sizeof *f1),
          "%s (%s): the copy's right-hand side differs", file, m->name);
    m->output(0.0, y, c->p, w1, o1);
    m->output(0.0, y, q, w2, o2);
    CHECK(!memcmp(o1, o2, no * sizeof *o1),
          "%s (%s): the copy's outputs differ", file, m->name);
    coning_model_ws_free(m, w1);
    coning_model_ws_free(m, w2);
    free(v);
  }
  free(q);
}

/* Every run deck (top-level model:) below dir. */
static size_t contract_dir(const char *dir, const coning_units *u)
{
  DIR *dp = opendir(dir);
  size_t n = 0;
  if (!dp) return 0;
  for (struct dirent *e; (e = readdir(dp));) {
    if (e->d_name[0] == '.') continue;
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    const size_t l = strlen(e->d_name);
    if (l < 5 || strcmp(e->d_name + l - 5, ".yaml")) {
      n += contract_dir(path, u); /* a folder (a file: opendir fails) */
      continue;
    }
    coning_err err = {0};
    coning_deck *d = NULL;
    if (coning_deck_load(&d, path, &err)) continue;
    if (coning_node_get(coning_deck_root(d), "model")) {
      coning_case c;
      CHECK_OK(coning_case_setup(&c, d, u, &err), &err);
      if (!err.code) {
        contract_case(&c, path);
        coning_case_release(&c);
        n++;
      }
    }
    coning_deck_free(d);
  }
  closedir(dp);
  return n;
}

static void check_contract(void)
{
  coning_err err = {0};
  coning_units *u = coning_units_alloc(&err);
  CHECK(u != NULL, "units: %s", err.msg);
  if (!u) return;
  const size_t n = contract_dir(CONING_SOURCE_DIR "/examples", u);
  CHECK(n >= 60, "only %zu example decks", n);
  coning_units_free(u);
}

int main(int argc, char **argv)
{
  coning_init();
  if (argc > 1 && !strcmp(argv[1], "--dump")) {
    dump();
    return 0;
  }
  check_registries();
  check_contract();
  return check_report("registry_test");
}
