/* src/core/table.c -- CSV tables against a strictly increasing
 * abscissa, and their interpolation through GSL gsl_interp (Steffen, Akima,
 * linear). Format and choice of method: coning/table.h. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>
#include "coning/table.h"

static const char *skip_blank(const char *s)
{
  while (*s == ' ' || *s == '\t' || *s == '\r')
    s++;
  return s;
}

/* One field of a CSV line, [b, e) trimmed; returns the start of the next
 * field or NULL at the end of the line. */
static const char *field(const char *s, const char **b, const char **e)
{
  s = skip_blank(s);
  *b = s;
  while (*s && *s != ',' && *s != '\n')
    s++;
  const char *end = s;
  while (end > *b && (end[-1] == ' ' || end[-1] == '\t' || end[-1] == '\r'))
    end--;
  *e = end;
  return *s == ',' ? s + 1 : NULL;
}

int coning_table_parse(coning_table *t, const char *name, const char *text,
                       coning_err *err)
{
  memset(t, 0, sizeof *t);
  snprintf(t->file, sizeof t->file, "%s", name);
  int line = 0;
  for (const char *s = text; *s;) {
    line++;
    const char *eol = strchr(s, '\n');
    const char *next = eol ? eol + 1 : s + strlen(s);
    const char *c = skip_blank(s);
    if (*c == '#' || *c == '\n' || *c == '\0') {
      s = next;
      continue;
    }
    const int header = t->ncols == 0;
    if (!header && t->nrows == CONING_TABLE_MAX_ROWS)
      return coning_errf(err, CONING_EINPUT,
                         "%s:%d:1: more than %d rows (the most a table holds)",
                         name, line, CONING_TABLE_MAX_ROWS);
    size_t k = 0;
    for (const char *f = s; f;) {
      const char *b, *e;
      const char *nf = field(f, &b, &e);
      const int col = (int)(b - s) + 1;
      if (k == CONING_TABLE_MAX_COLS || (!header && k == t->ncols))
        return coning_errf(
            err, CONING_EINPUT, "%s:%d:%d: more than %zu fields%s", name, line,
            col, header ? (size_t)CONING_TABLE_MAX_COLS : t->ncols,
            header ? " (the most a table holds)" : " (the header's count)");
      const size_t len = (size_t)(e - b);
      if (header) {
        if (len == 0 || len >= CONING_TABLE_NAME)
          return coning_errf(err, CONING_EINPUT,
                             "%s:%d:%d: column %zu: expected a name of 1 to %d "
                             "characters",
                             name, line, col, k + 1, CONING_TABLE_NAME - 1);
        memcpy(t->name[k], b, len);
        t->name[k][len] = '\0';
        t->name_col[k] = col;
        for (size_t j = 0; j < k; j++)
          if (!strcmp(t->name[j], t->name[k]))
            return coning_errf(err, CONING_EINPUT,
                               "%s:%d:%d: column \"%s\" named twice", name,
                               line, col, t->name[k]);
      } else {
        char buf[64];
        char *end = NULL;
        double v = NAN;
        if (len > 0 && len < sizeof buf) {
          memcpy(buf, b, len);
          buf[len] = '\0';
          errno = 0;
          v = strtod(buf, &end);
        }
        if (len == 0 || len >= sizeof buf || *end != '\0' || !isfinite(v))
          return coning_errf(err, CONING_EINPUT,
                             "%s:%d:%d: %s: expected a finite number, got "
                             "\"%.*s\"",
                             name, line, col, t->name[k], (int)(len % 60), b);
        t->v[k][t->nrows] = v;
      }
      k++;
      f = nf;
    }
    if (header) {
      t->ncols = k;
      t->header_line = line;
    } else {
      if (k != t->ncols)
        return coning_errf(err, CONING_EINPUT,
                           "%s:%d:1: %zu fields, expected %zu (the header's "
                           "columns %s..%s)",
                           name, line, k, t->ncols, t->name[0],
                           t->name[t->ncols - 1]);
      const size_t r = t->nrows;
      if (r > 0 && !(t->v[0][r] > t->v[0][r - 1]))
        return coning_errf(err, CONING_EINPUT,
                           "%s:%d:1: %s: %g after %g (line %d): the first "
                           "column must be strictly increasing",
                           name, line, t->name[0], t->v[0][r], t->v[0][r - 1],
                           t->line[r - 1]);
      t->line[r] = line;
      t->nrows++;
    }
    s = next;
  }
  if (t->ncols == 0 || t->nrows == 0)
    return coning_errf(err, CONING_EINPUT,
                       "%s:%d:1: expected a header line and at least one row "
                       "of numbers",
                       name, line ? line : 1);
  return CONING_OK;
}

int coning_table_read(coning_table *t, const char *path, coning_err *err)
{
  FILE *f = fopen(path, "rb");
  if (!f)
    return coning_errf(err, CONING_EINPUT, "%s: cannot open: %s", path,
                       strerror(errno));
  /* tables are small: a few kB (the capacity bounds a sensible file) */
  enum { CAP = 1 << 20 };
  char *buf = malloc(CAP + 1);
  if (!buf) {
    fclose(f);
    return coning_errf(err, CONING_ENOMEM, "out of memory");
  }
  size_t n = fread(buf, 1, CAP, f);
  int bad = ferror(f), more = !feof(f) && fgetc(f) != EOF;
  fclose(f);
  int rc;
  if (bad)
    rc = coning_errf(err, CONING_EINPUT, "%s: read error", path);
  else if (more)
    rc = coning_errf(err, CONING_EINPUT, "%s: larger than %d bytes", path, CAP);
  else if (memchr(buf, '\0', n))
    rc = coning_errf(err, CONING_EINPUT, "%s: not a text file", path);
  else {
    buf[n] = '\0';
    rc = coning_table_parse(t, path, buf, err);
  }
  free(buf);
  return rc;
}

int coning_table_find(const coning_table *t, const char *name)
{
  for (size_t k = 0; k < t->ncols; k++)
    if (!strcmp(t->name[k], name)) return (int)k;
  return -1;
}

/* ---- interpolation ------------------------------------------------------ */

struct coning_interp {
  size_t n, ncols;
  double *x, *y;    /* x[n]; y[ncols * n], column-major */
  gsl_interp **w;   /* one per column (NULL for 1 row) */
  const char *used; /* type name actually used */
};

void coning_interp_free(coning_interp *w)
{
  if (!w) return;
  if (w->w)
    for (size_t j = 0; j < w->ncols; j++)
      gsl_interp_free(w->w[j]);
  free(w->w);
  free(w->x);
  free(w);
}

coning_interp *coning_interp_alloc(size_t n, const double x[], size_t ncols,
                                   const double *const y[], int kind,
                                   coning_err *err)
{
  if (n == 0 || ncols == 0) {
    coning_errf(err, CONING_EINPUT, "interpolation: no data");
    return NULL;
  }
  for (size_t i = 1; i < n; i++)
    if (!(x[i] > x[i - 1])) {
      coning_errf(err, CONING_EINPUT,
                  "interpolation: abscissa not strictly increasing at knot "
                  "%zu (%g after %g)",
                  i, x[i], x[i - 1]);
      return NULL;
    }
  const gsl_interp_type *T = kind == CONING_INTERP_AKIMA ? gsl_interp_akima
                             : kind == CONING_INTERP_LINEAR
                                 ? gsl_interp_linear
                                 : gsl_interp_steffen;
  /* too few knots for the method: linear for 2, the constant for 1 */
  if (n < gsl_interp_type_min_size(T)) T = gsl_interp_linear;
  coning_interp *w = calloc(1, sizeof *w);
  if (!w) goto nomem;
  w->n = n, w->ncols = ncols;
  if (!(w->x = malloc((n + ncols * n) * sizeof *w->x))) goto nomem;
  w->y = w->x + n;
  memcpy(w->x, x, n * sizeof *x);
  for (size_t j = 0; j < ncols; j++)
    memcpy(w->y + j * n, y[j], n * sizeof *w->y);
  w->used = n == 1 ? "constant" : T->name; /* gsl_interp_type.name */
  if (n > 1) {
    if (!(w->w = calloc(ncols, sizeof *w->w))) goto nomem;
    for (size_t j = 0; j < ncols; j++) {
      if (!(w->w[j] = gsl_interp_alloc(T, n))) goto nomem;
      int st = gsl_interp_init(w->w[j], w->x, w->y + j * n, n);
      if (st) {
        coning_errf(err, CONING_EINPUT, "interpolation: %s: %s", w->used,
                    gsl_strerror(st));
        coning_interp_free(w);
        return NULL;
      }
    }
  }
  return w;
nomem:
  coning_interp_free(w);
  coning_errf(err, CONING_ENOMEM, "interpolation: out of memory");
  return NULL;
}

void coning_interp_eval(const coning_interp *w, double x, double out[])
{
  const size_t n = w->n;
  if (!(x >= w->x[0] && x <= w->x[n - 1])) {
    for (size_t j = 0; j < w->ncols; j++)
      out[j] = NAN;
    return;
  }
  if (n == 1) {
    for (size_t j = 0; j < w->ncols; j++)
      out[j] = w->y[j];
    return;
  }
  /* no accelerator: the object stays read-only (shared across threads);
   * gsl_interp_eval then bisects, a handful of comparisons */
  for (size_t j = 0; j < w->ncols; j++)
    out[j] = gsl_interp_eval(w->w[j], w->x, w->y + j * n, x, NULL);
}

const char *coning_interp_used(const coning_interp *w)
{
  return w->used;
}

size_t coning_interp_ncols(const coning_interp *w)
{
  return w->ncols;
}
