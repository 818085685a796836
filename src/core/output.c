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
  /* the description (columns.c) and the netCDF mirror (ncout.c) */
  coning_outdir *o;
  char *name;
  size_t ntext;
  char **label, **cname, **unit, **doc; /* ncols + ntext each */
  unsigned long long nrows;
  coning__nc *nc;
  char line[]; /* one row: ncols numbers, commas, newline */
};

/* columns.c: DIR/name.columns.json for these columns */
int coning__columns_write(coning_outdir *o, const char *csvname, size_t ncols,
                          size_t ntext, char *const label[], char *const name[],
                          char *const unit[], char *const doc[],
                          unsigned long long nrows, coning_err *err);

static void csv_free(coning_csv *c)
{
  const size_t n = c->ncols + c->ntext;
  for (size_t i = 0; i < n; i++) {
    if (c->label) free(c->label[i]);
    if (c->cname) free(c->cname[i]);
    if (c->unit) free(c->unit[i]);
    if (c->doc) free(c->doc[i]);
  }
  free(c->label), free(c->cname), free(c->unit), free(c->doc);
  free(c->name);
  free(c);
}

static char *dup0(const char *s)
{
  return strdup(s ? s : "");
}

/* Keep the columns for the description and open the netCDF mirror. */
static int csv_keep(coning_csv *c, const char *name, const char *const names[],
                    const char *const units[], const char *const text_names[],
                    coning_err *err)
{
  const size_t n = c->ncols + c->ntext;
  c->name = strdup(name);
  c->label = calloc(n ? n : 1, sizeof *c->label);
  c->cname = calloc(n ? n : 1, sizeof *c->cname);
  c->unit = calloc(n ? n : 1, sizeof *c->unit);
  c->doc = calloc(n ? n : 1, sizeof *c->doc);
  if (!c->name || !c->label || !c->cname || !c->unit || !c->doc)
    return coning_errf(err, CONING_ENOMEM, "out of memory");
  for (size_t i = 0; i < n; i++) {
    char lab[160];
    const int text = i >= c->ncols;
    const char *nm = text ? text_names[i - c->ncols] : names[i];
    const char *u = text ? "" : units ? units[i] : "";
    if (!text && (!u || !*u)) u = "1";
    c->label[i] = dup0(text ? nm : coning_csv_label(nm, u, lab, sizeof lab));
    c->cname[i] = dup0(nm);
    c->unit[i] = dup0(u);
    c->doc[i] = dup0("");
    if (!c->label[i] || !c->cname[i] || !c->unit[i] || !c->doc[i])
      return coning_errf(err, CONING_ENOMEM, "out of memory");
  }
  return CONING_OK;
}

int coning_csv_describe(coning_csv *c, const char *const docs[],
                        coning_err *err)
{
  for (size_t i = 0; i < c->ncols + c->ntext; i++) {
    if (!docs[i]) continue;
    char *d = strdup(docs[i]);
    if (!d) return coning_errf(err, CONING_ENOMEM, "out of memory");
    free(c->doc[i]);
    c->doc[i] = d;
  }
  return CONING_OK;
}

/* The netCDF mirror starts with the first row, once the meanings are
 * known (coning_csv_describe comes after open). */
static int csv_nc(coning_csv *c, coning_err *err)
{
  if (c->nc || c->nrows || !(c->o->formats & CONING_OUT_NETCDF))
    return CONING_OK;
  return coning__nc_open(c->o, c->name, c->ncols, c->ntext, c->cname, c->unit,
                         c->doc, &c->nc, err);
}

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
  return coning_csv_open_texts(o, name, ncols, names, units, 0, NULL, out, err);
}

int coning_csv_open_text(coning_outdir *o, const char *name, size_t ncols,
                         const char *const names[], const char *const units[],
                         const char *text_name, coning_csv **out,
                         coning_err *err)
{
  const char *const tn[1] = {text_name};
  return coning_csv_open_texts(o, name, ncols, names, units, text_name ? 1 : 0,
                               tn, out, err);
}

int coning_csv_open_texts(coning_outdir *o, const char *name, size_t ncols,
                          const char *const names[], const char *const units[],
                          size_t ntext, const char *const text_names[],
                          coning_csv **out, coning_err *err)
{
  *out = NULL;
  coning_csv *c = calloc(1, sizeof *c + ncols * (CONING_FMT_G_MAX + 1) + 2);
  if (!c) return coning_errf(err, CONING_ENOMEM, "out of memory");
  c->o = o;
  c->ncols = ncols;
  c->ntext = ntext;
  if (csv_keep(c, name, names, units, text_names, err)) {
    csv_free(c);
    return err->code;
  }
  if (coning_outfile_open(o, name, &c->file, err)) {
    csv_free(c);
    return err->code;
  }
  c->f = coning_outfile_stream(c->file);
  /* rows of ~100-300 bytes: a 64 KiB buffer writes in fewer system calls
   * than stdio's default (measured: see bench/run_speed.sh) */
  setvbuf(c->f, NULL, _IOFBF, (size_t)1 << 16);
  for (size_t i = 0; i < ncols; i++) {
    char lab[160];
    fprintf(
        c->f, "%s%s", i ? "," : "",
        coning_csv_label(names[i], units ? units[i] : NULL, lab, sizeof lab));
  }
  for (size_t j = 0; j < ntext; j++)
    fprintf(c->f, ",%s", text_names[j]);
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
  if (c->ntext) return coning_csv_row_texts(c, v, NULL, err);
  if ((c->o->formats & CONING_OUT_NETCDF) &&
      (csv_nc(c, err) || (c->nc && coning__nc_row(c->nc, v, NULL, err))))
    return err->code;
  c->nrows++;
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
  const char *const t[1] = {text};
  return coning_csv_row_texts(c, v, t, err);
}

int coning_csv_row_texts(coning_csv *c, const double v[],
                         const char *const text[], coning_err *err)
{
  if ((c->o->formats & CONING_OUT_NETCDF) &&
      (csv_nc(c, err) || (c->nc && coning__nc_row(c->nc, v, text, err))))
    return err->code;
  c->nrows++;
  const size_t n = format_row(c, v);
  fwrite(c->line, 1, n, c->f);
  csv_count(c, (int)n + 1, NULL);
  for (size_t j = 0; j < c->ntext; j++) {
    if (c->ncols || j) fputc(',', c->f);
    fputc('"', c->f);
    for (const char *s = text && text[j] ? text[j] : ""; *s; s++) {
      if (*s == '"') fputc('"', c->f);
      fputc(*s == '\n' ? ' ' : *s, c->f);
    }
    fputc('"', c->f);
  }
  if (fputc('\n', c->f) == EOF)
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
  int rc = CONING_OK;
  /* a CSV without rows still gets its netCDF file (empty dimension) */
  if (c->o->formats & CONING_OUT_NETCDF) rc = csv_nc(c, err);
  if (!rc)
    rc = coning_outfile_commit(c->file, err);
  else
    coning_outfile_discard(c->file);
  c->file = NULL;
  if (c->nc) {
    if (!rc)
      rc = coning__nc_commit(c->nc, err);
    else
      coning__nc_discard(c->nc);
    c->nc = NULL;
  }
  if (!rc && (c->o->formats & CONING_OUT_COLUMNS))
    rc = coning__columns_write(c->o, c->name, c->ncols, c->ntext, c->label,
                               c->cname, c->unit, c->doc, c->nrows, err);
  csv_free(c);
  return rc;
}

void coning_csv_discard(coning_csv *c)
{
  if (!c) return;
  coning_outfile_discard(c->file);
  coning__nc_discard(c->nc);
  csv_free(c);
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

/* Non-finite values are kept here and encoded as strings when printed
 * (coning_json_print). */
static cJSON *num(double v)
{
  return cJSON_CreateNumber(v);
}

cJSON *coning_json_number(double v)
{
  return cJSON_CreateNumber(v);
}

static int encode_nonfinite(cJSON *it)
{
  for (; it; it = it->next) {
    if (cJSON_IsNumber(it) && !isfinite(it->valuedouble)) {
      const double v = it->valuedouble;
      char *t = strdup(isnan(v) ? "NaN" : v > 0 ? "Infinity" : "-Infinity");
      if (!t) return -1;
      it->type = cJSON_String; /* freed by cJSON_Delete */
      it->valuestring = t;
    } else if (it->child && encode_nonfinite(it->child)) {
      return -1;
    }
  }
  return 0;
}

char *coning_json_print(const cJSON *j, int pretty)
{
  cJSON *d = cJSON_Duplicate(j, 1);
  if (!d) return NULL;
  char *t = NULL;
  if (!encode_nonfinite(d))
    t = pretty ? cJSON_Print(d) : cJSON_PrintUnformatted(d);
  cJSON_Delete(d);
  return t;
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

char *coning_summary_text(const coning_summary *s)
{
  /* NaN and infinities as "NaN", "Infinity", "-Infinity" (issue 14) */
  char *text = coning_json_print(s->root, 1);
  if (!text) return NULL;
  const size_t n = strlen(text);
  char *t = malloc(n + 2);
  if (t) {
    memcpy(t, text, n);
    t[n] = '\n';
    t[n + 1] = '\0';
  }
  cJSON_free(text);
  return t;
}

void coning_free(void *p)
{
  free(p);
}

int coning_summary_write(coning_summary *s, coning_outdir *o, const char *name,
                         coning_err *err)
{
  char *text = coning_summary_text(s);
  if (!text) return coning_errf(err, CONING_ENOMEM, "summary: out of memory");
  coning_outfile *f;
  int rc = coning_outfile_open(o, name, &f, err);
  if (!rc) {
    fputs(text, coning_outfile_stream(f));
    rc = coning_outfile_commit(f, err);
  }
  free(text);
  return rc;
}
