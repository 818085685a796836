/* src/core/output.c -- files that appear whole or not at all, CSV, JSON. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cjson/cJSON.h>
#include "coning/output.h"
#include "core/numfmt.h"
#include "output_impl.h"

/* A name in DIR: no path separators, no hidden files (the lock, the stage
 * and the temporaries are dot files), not the run's manifest. */
static int bad_name(const char *name)
{
  return !name[0] || name[0] == '.' || strchr(name, '/') ||
         !strcmp(name, "manifest.json");
}

int coning_outfile_open(coning_outdir *o, const char *name,
                        coning_outfile **out, coning_err *err)
{
  *out = NULL;
  if (bad_name(name))
    return coning_errf(err, CONING_EINTERNAL, "output file name \"%s\"", name);
  pthread_mutex_lock(&o->mu);
  const int state = o->state;
  pthread_mutex_unlock(&o->mu);
  if (state == OUTDIR_CLOSED)
    return coning_errf(err, CONING_EIO, "%s: the run has ended", o->dir);
  if (state == OUTDIR_PLAIN && coning_outdir_ensure(o, err)) return err->code;
  coning_outfile *f = calloc(1, sizeof *f);
  const char *base = state == OUTDIR_BEGUN ? o->stage : o->dir;
  size_t lt = strlen(o->dir) + strlen(base) + strlen(name) + 48;
  if (!f || !(f->tmp = malloc(lt)) || !(f->final = malloc(lt)) ||
      !(f->name = strdup(name))) {
    if (f) free(f->tmp), free(f->final);
    free(f);
    return coning_errf(err, CONING_ENOMEM, "out of memory");
  }
  f->o = o;
  snprintf(f->final, lt, "%s/%s", o->dir, name);
  if (state == OUTDIR_BEGUN) {
    /* an input of this run (a deck or appendage file kept in --out) would
     * be replaced when the run ends: refuse now, while nothing is lost */
    pthread_mutex_lock(&o->mu);
    const int p = coning__outdir_protected(o, f->final);
    pthread_mutex_unlock(&o->mu);
    if (p >= 0) {
      int rc = coning_errf(err, CONING_EINPUT,
                           "%s: this run would overwrite its input %s: "
                           "choose another --out (or move the input)",
                           f->final, o->prot[p].path);
      free(f->tmp), free(f->final), free(f->name), free(f);
      return rc;
    }
    snprintf(f->final, lt, "%s/%s", o->stage, name);
    snprintf(f->tmp, lt, "%s/.%s.tmp", o->stage, name);
  } else {
    /* keep the extension last: PLplot picks nothing from it, but a reader
     * listing the directory sees what the temporary will become */
    snprintf(f->tmp, lt, "%s/.%s.tmp.%ld", o->dir, name, (long)getpid());
  }
  f->f = fopen(f->tmp, "wb");
  if (!f->f) {
    int rc = coning_errf(err, CONING_EIO, "%s: cannot write: %s", f->tmp,
                         strerror(errno));
    free(f->tmp), free(f->final), free(f->name), free(f);
    return rc;
  }
  pthread_mutex_lock(&o->mu);
  int rc = CONING_OK;
  if (o->nopen == o->capopen) {
    size_t cap = o->capopen ? 2 * o->capopen : 8;
    coning_outfile **v = realloc(o->open, cap * sizeof *v);
    if (v)
      o->open = v, o->capopen = cap;
    else
      rc = CONING_ENOMEM;
  }
  if (!rc) o->open[o->nopen++] = f;
  pthread_mutex_unlock(&o->mu);
  if (rc) {
    fclose(f->f);
    remove(f->tmp);
    free(f->tmp), free(f->final), free(f->name), free(f);
    return coning_errf(err, CONING_ENOMEM, "out of memory");
  }
  *out = f;
  return CONING_OK;
}

/* with o->mu held */
static void unregister(coning_outfile *f)
{
  coning_outdir *o = f->o;
  for (size_t i = 0; i < o->nopen; i++)
    if (o->open[i] == f) {
      o->open[i] = o->open[--o->nopen];
      break;
    }
}

FILE *coning_outfile_stream(coning_outfile *f)
{
  return f->f;
}

const char *coning_outfile_tmpname(const coning_outfile *f)
{
  return f->tmp;
}

void coning_outfile_close_stream(coning_outfile *f)
{
  if (f->f) fclose(f->f);
  f->f = NULL;
}

static void outfile_destroy(coning_outfile *f)
{
  free(f->tmp);
  free(f->final);
  free(f->name);
  free(f);
}

int coning_outfile_commit(coning_outfile *f, coning_err *err)
{
  int rc = CONING_OK;
  if (f->f) {
    if (fflush(f->f) || fsync(fileno(f->f)) || ferror(f->f))
      rc = coning_errf(err, CONING_EIO, "%s: write failed: %s", f->final,
                       strerror(errno));
    if (fclose(f->f) && !rc)
      rc = coning_errf(err, CONING_EIO, "%s: close failed: %s", f->final,
                       strerror(errno));
    f->f = NULL;
  }
  /* what the CSV writer did not count as it went (plots, summaries) */
  struct stat sb;
  if (!rc && stat(f->tmp, &sb) == 0 &&
      (unsigned long long)sb.st_size > f->counted)
    rc = coning__outdir_account(
        f->o, (unsigned long long)sb.st_size - f->counted, err);
  coning_outdir *o = f->o;
  pthread_mutex_lock(&o->mu);
  unregister(f);
  if (!rc && o->state == OUTDIR_CLOSED)
    rc = coning_errf(err, CONING_EIO, "%s: the run has ended", f->final);
  if (!rc && rename(f->tmp, f->final))
    rc = coning_errf(err, CONING_EIO, "%s: cannot rename into place: %s",
                     f->final, strerror(errno));
  if (!rc && o->state == OUTDIR_BEGUN &&
      coning__strlist_add(&o->staged, f->name))
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
  if (rc) remove(f->tmp);
  pthread_mutex_unlock(&o->mu);
  outfile_destroy(f);
  return rc;
}

void coning_outfile_discard(coning_outfile *f)
{
  if (!f) return;
  if (f->f) fclose(f->f);
  pthread_mutex_lock(&f->o->mu);
  unregister(f);
  remove(f->tmp);
  pthread_mutex_unlock(&f->o->mu);
  outfile_destroy(f);
}

/* ---- CSV ---------------------------------------------------------------- */

struct coning_csv {
  coning_outfile *file;
  FILE *f;
  size_t ncols;
  unsigned long long pending; /* bytes written, not yet counted */
  char line[];                /* one row: ncols numbers, commas, newline */
};

/* Count what was written against the run's output limit, a megabyte at a
 * time (the limit is checked as the file grows, not after 4 GB). */
static int csv_count(coning_csv *c, int n, coning_err *err)
{
  if (n > 0) c->pending += (unsigned long long)n;
  if (c->pending < (1u << 20)) return CONING_OK;
  const unsigned long long p = c->pending;
  c->pending = 0;
  c->file->counted += p;
  return coning__outdir_account(c->file->o, p, err);
}

const char *coning_csv_label(const char *name, const char *unit, char *buf,
                             size_t len)
{
  size_t o = (size_t)snprintf(buf, len, "%s", name);
  if (!unit || !*unit || !strcmp(unit, "1") || o + 2 >= len) return buf;
  /* token by token: "kg m^2/s" -> kg_m2_per_s; a negative power is "per"
   * too, "kg^-0.5 m^-1" -> per_kg0_5_per_m (the sign must not be lost) */
  int per = 0;
  for (const char *u = unit; *u && o + 12 < len;) {
    if (*u == ' ' || *u == '*') {
      u++;
      continue;
    }
    if (*u == '/') {
      per = 1, u++;
      continue;
    }
    const size_t b = strcspn(u, " */^");
    const char *e = u + b;
    int neg = 0;
    size_t el = 0;
    if (*e == '^') {
      e++;
      if (*e == '-') neg = 1, e++;
      el = strcspn(e, " */");
    }
    buf[o++] = '_';
    if (per != neg) {
      memcpy(buf + o, "per_", 4);
      o += 4;
    }
    for (size_t i = 0; i < b && o + 2 < len; i++)
      buf[o++] = (u[i] == '-' || u[i] == '.') ? '_' : u[i];
    if (!(el == 1 && e[0] == '1')) /* "^1" adds nothing */
      for (size_t i = 0; i < el && o + 2 < len; i++)
        buf[o++] = e[i] == '.' ? '_' : e[i];
    per = 0;
    u = e + el;
  }
  buf[o] = '\0';
  return buf;
}

int coning_csv_open(coning_outdir *o, const char *name, size_t ncols,
                    const char *const names[], const char *const units[],
                    coning_csv **out, coning_err *err)
{
  return coning_csv_open_text(o, name, ncols, names, units, NULL, out, err);
}

int coning_csv_open_text(coning_outdir *o, const char *name, size_t ncols,
                         const char *const names[], const char *const units[],
                         const char *text_name, coning_csv **out,
                         coning_err *err)
{
  *out = NULL;
  coning_csv *c = calloc(1, sizeof *c + ncols * (CONING_FMT_G_MAX + 1) + 2);
  if (!c) return coning_errf(err, CONING_ENOMEM, "out of memory");
  if (coning_outfile_open(o, name, &c->file, err)) {
    free(c);
    return err->code;
  }
  c->f = coning_outfile_stream(c->file);
  /* rows of ~100-300 bytes: a 64 KiB buffer writes in fewer system calls
   * than stdio's default (measured: see bench/run_speed.sh) */
  setvbuf(c->f, NULL, _IOFBF, (size_t)1 << 16);
  c->ncols = ncols;
  for (size_t i = 0; i < ncols; i++) {
    char lab[160];
    fprintf(
        c->f, "%s%s", i ? "," : "",
        coning_csv_label(names[i], units ? units[i] : NULL, lab, sizeof lab));
  }
  if (text_name) fprintf(c->f, ",%s", text_name);
  fputc('\n', c->f);
  *out = c;
  return CONING_OK;
}

const char *coning_format_exact(double v, char *buf, size_t len)
{
  if (!isfinite(v)) {
    snprintf(buf, len, "%s", isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
    return buf;
  }
  for (int p = 15; p <= 17; p++) {
    snprintf(buf, len, "%.*g", p, v);
    if (p == 17 || strtod(buf, NULL) == v) break;
  }
  return buf;
}

/* The row formatted into c->line ("%.10g" by coning_fmt_g, printf's own
 * characters at a seventh of the cost); its length. */
static size_t format_row(coning_csv *c, const double v[])
{
  char *p = c->line;
  for (size_t i = 0; i < c->ncols; i++) {
    if (i) *p++ = ',';
    if (isfinite(v[i])) {
      p += coning_fmt_g(p, v[i], 10);
    } else {
      const char *s = isnan(v[i]) ? "nan" : (v[i] > 0 ? "inf" : "-inf");
      const size_t n = strlen(s);
      memcpy(p, s, n), p += n;
    }
  }
  return (size_t)(p - c->line);
}

int coning_csv_row(coning_csv *c, const double v[], coning_err *err)
{
  size_t n = format_row(c, v);
  c->line[n++] = '\n';
  if (fwrite(c->line, 1, n, c->f) != n)
    return coning_errf(err, CONING_EIO, "CSV write failed: %s",
                       strerror(errno));
  return csv_count(c, (int)n, err);
}

int coning_csv_row_text(coning_csv *c, const double v[], const char *text,
                        coning_err *err)
{
  const size_t n = format_row(c, v);
  fwrite(c->line, 1, n, c->f);
  csv_count(c, (int)n + 1, NULL);
  fputc(',', c->f);
  fputc('"', c->f);
  for (const char *s = text ? text : ""; *s; s++) {
    if (*s == '"') fputc('"', c->f);
    fputc(*s == '\n' ? ' ' : *s, c->f);
  }
  if (fputs("\"\n", c->f) == EOF)
    return coning_errf(err, CONING_EIO, "CSV write failed: %s",
                       strerror(errno));
  return CONING_OK;
}

int coning_csv_flush(coning_csv *c, coning_err *err)
{
  if (fflush(c->f))
    return coning_errf(err, CONING_EIO, "CSV flush failed: %s",
                       strerror(errno));
  return CONING_OK;
}

int coning_csv_commit(coning_csv *c, coning_err *err)
{
  int rc = coning_outfile_commit(c->file, err);
  free(c);
  return rc;
}

void coning_csv_discard(coning_csv *c)
{
  if (!c) return;
  coning_outfile_discard(c->file);
  free(c);
}

int coning_csv_end(coning_csv *c, int rc, coning_err *err)
{
  if (rc) {
    coning_csv_discard(c);
    return rc;
  }
  return coning_csv_commit(c, err);
}

/* ---- JSON summary ------------------------------------------------------- */

struct coning_summary {
  cJSON *root;
};

coning_summary *coning_summary_alloc(void)
{
  coning_summary *s = calloc(1, sizeof *s);
  if (s && !(s->root = cJSON_CreateObject())) {
    free(s);
    return NULL;
  }
  return s;
}

void coning_summary_free(coning_summary *s)
{
  if (!s) return;
  cJSON_Delete(s->root);
  free(s);
}

cJSON *coning_summary_json(coning_summary *s)
{
  return s->root;
}

cJSON *coning_summary_results(coning_summary *s)
{
  cJSON *r = cJSON_GetObjectItemCaseSensitive(s->root, "results");
  if (!r) r = cJSON_AddObjectToObject(s->root, "results");
  return r;
}

/* JSON has no NaN or infinity; they become null. */
static cJSON *num(double v)
{
  return isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull();
}

void coning_summary_result(coning_summary *s, const char *name, double value,
                           const char *unit, const char *doc)
{
  cJSON *r = coning_summary_results(s);
  cJSON_DeleteItemFromObjectCaseSensitive(r, name);
  cJSON *o = cJSON_CreateObject();
  cJSON_AddItemToObject(o, "value", num(value));
  if (unit) cJSON_AddStringToObject(o, "unit", unit);
  if (doc) cJSON_AddStringToObject(o, "doc", doc);
  cJSON_AddItemToObject(r, name, o);
}

void coning_summary_result_text(coning_summary *s, const char *name,
                                const char *text)
{
  cJSON *r = coning_summary_results(s);
  cJSON_DeleteItemFromObjectCaseSensitive(r, name);
  cJSON_AddStringToObject(r, name, text);
}

void coning_summary_result_array(coning_summary *s, const char *name,
                                 const double *v, size_t n, const char *unit)
{
  cJSON *r = coning_summary_results(s);
  cJSON_DeleteItemFromObjectCaseSensitive(r, name);
  cJSON *o = cJSON_CreateObject();
  cJSON *a = cJSON_AddArrayToObject(o, "value");
  for (size_t i = 0; i < n; i++)
    cJSON_AddItemToArray(a, num(v[i]));
  if (unit) cJSON_AddStringToObject(o, "unit", unit);
  cJSON_AddItemToObject(r, name, o);
}

int coning_summary_write(coning_summary *s, coning_outdir *o, const char *name,
                         coning_err *err)
{
  char *text = cJSON_Print(s->root);
  if (!text) return coning_errf(err, CONING_ENOMEM, "summary: out of memory");
  coning_outfile *f;
  int rc = coning_outfile_open(o, name, &f, err);
  if (!rc) {
    fputs(text, coning_outfile_stream(f));
    fputc('\n', coning_outfile_stream(f));
    rc = coning_outfile_commit(f, err);
  }
  cJSON_free(text);
  return rc;
}
