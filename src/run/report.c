/* report.c: DIR/report.html, one self-contained page per run (issue 14):
 * title and deck, parameters as the deck gives them and in SI, derived
 * quantities, results with units and meanings, warnings, every plot of the
 * run inline (its SVG, ids prefixed so that the plots' glyph and clip ids
 * do not collide), a sweep's table of cases, the files and their columns,
 * provenance. No script, no stylesheet or font from the network: the page
 * opens offline and in a mail attachment. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <cjson/cJSON.h>
#include "coning/report.h"

static void esc(FILE *f, const char *s)
{
  for (; s && *s; s++) {
    switch (*s) {
    case '<':
      fputs("&lt;", f);
      break;
    case '>':
      fputs("&gt;", f);
      break;
    case '&':
      fputs("&amp;", f);
      break;
    case '"':
      fputs("&quot;", f);
      break;
    default:
      fputc(*s, f);
    }
  }
}

static char *slurp(const char *path, size_t *len)
{
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  size_t cap = 1 << 16, n = 0;
  char *b = malloc(cap + 1);
  while (b) {
    n += fread(b + n, 1, cap - n, f);
    if (n < cap) break;
    char *nb = realloc(b, (cap *= 2) + 1);
    if (!nb) free(b);
    b = nb;
  }
  fclose(f);
  if (b) b[n] = '\0';
  if (len) *len = n;
  return b;
}

/* FNV-1a, 64 bits: a fingerprint of the deck's bytes (not a security
 * hash) -- two reports of one deck text show the same number. */
static unsigned long long fnv1a(const char *s, size_t n)
{
  unsigned long long h = 1469598103934665603ull;
  for (size_t i = 0; i < n; i++)
    h = (h ^ (unsigned char)s[i]) * 1099511628211ull;
  return h;
}

static void num(FILE *f, double v)
{
  if (isnan(v))
    fputs("NaN", f);
  else if (isinf(v))
    fputs(v > 0 ? "+inf" : "-inf", f);
  else
    fprintf(f, "%.10g", v);
}

/* A cJSON value as text: numbers, strings, "NaN"/"Infinity" strings,
 * arrays (their length and first values). */
static void value(FILE *f, const cJSON *v)
{
  if (cJSON_IsNumber(v))
    num(f, v->valuedouble);
  else if (cJSON_IsString(v))
    esc(f, v->valuestring);
  else if (cJSON_IsBool(v))
    fputs(cJSON_IsTrue(v) ? "true" : "false", f);
  else if (cJSON_IsNull(v))
    fputs("(not given)", f);
  else if (cJSON_IsArray(v)) {
    const int n = cJSON_GetArraySize(v);
    fputc('[', f);
    for (int i = 0; i < n && i < 8; i++) {
      if (i) fputs(", ", f);
      value(f, cJSON_GetArrayItem(v, i));
    }
    if (n > 8) fprintf(f, ", ... (%d values)", n);
    fputc(']', f);
  } else if (cJSON_IsObject(v)) {
    fputs("{", f);
    int i = 0;
    const cJSON *it;
    cJSON_ArrayForEach(it, v)
    {
      if (i++ >= 6) {
        fputs(", ...", f);
        break;
      }
      if (i > 1) fputs(", ", f);
      esc(f, it->string);
      fputs(": ", f);
      value(f, it);
    }
    fputs("}", f);
  }
}

static const char *const CSS =
    "body{font-family:sans-serif;max-width:1200px;margin:1em auto;"
    "padding:0 1em;color:#222}"
    "table{border-collapse:collapse;margin:0.5em 0 1.5em}"
    "td,th{border:1px solid #bbb;padding:2px 6px;text-align:left;"
    "vertical-align:top;font-size:90%}"
    "th{background:#eee}td.n{text-align:right;font-family:monospace}"
    "pre{background:#f6f6f6;padding:0.5em;overflow:auto;font-size:85%}"
    "figure{margin:1em 0}figure svg{max-width:100%;height:auto}"
    ".warn{background:#fff3cd;border:1px solid #e0c060;padding:0.5em}"
    ".ok{color:#060}.bad{color:#a00}";

/* The deck's own text for path (as written, with its unit), or NULL. */
static const char *deck_text(const coning_case *c, const char *sec,
                             const char *key)
{
  char p[256];
  snprintf(p, sizeof p, "%s.%s", sec, key);
  const coning_node *n = coning_deck_get(c->deck, p);
  return n ? coning_node_text(n) : NULL;
}

static void params_table(FILE *f, const coning_case *c, const cJSON *si,
                         const coning_param *tab, size_t n, int section,
                         const char *sec, const char *head)
{
  int any = 0;
  for (size_t i = 0; i < n; i++) {
    const coning_param *q = &tab[i];
    if (q->section != section) continue;
    if (!any++)
      fprintf(f,
              "<h3>%s</h3>\n<table class=\"params\"><tr><th>key</th><th>as "
              "in the deck</th><th>SI value</th><th>SI unit</th><th>meaning"
              "</th></tr>\n",
              head);
    const char *dt = deck_text(c, sec, q->key);
    fputs("<tr><td>", f);
    esc(f, q->key);
    fputs("</td><td>", f);
    if (dt)
      esc(f, dt);
    else
      fputs("(default)", f);
    fputs("</td><td class=\"n\">", f);
    value(f, cJSON_GetObjectItemCaseSensitive(si, q->key));
    fputs("</td><td>", f);
    esc(f, strcmp(q->unit, "1") ? q->unit : "");
    fputs("</td><td>", f);
    esc(f, q->doc);
    fputs("</td></tr>\n", f);
  }
  if (any) fputs("</table>\n", f);
}

/* An SVG inline, its ids prefixed with pfx so that several plots' glyph
 * and clip-path ids (cairo names them glyph0-1, clip1, ...) stay apart. */
static void svg_inline(FILE *f, const char *svg, const char *pfx)
{
  const char *s = strstr(svg, "<svg");
  if (!s) return;
  while (*s) {
    if (!strncmp(s, "id=\"", 4)) {
      fprintf(f, "id=\"%s", pfx);
      s += 4;
    } else if (!strncmp(s, "href=\"#", 7)) {
      fprintf(f, "href=\"#%s", pfx);
      s += 7;
    } else if (!strncmp(s, "url(#", 5)) {
      fprintf(f, "url(#%s", pfx);
      s += 5;
    } else {
      fputc(*s++, f);
    }
  }
}

/* A CSV as an HTML table (the sweep's cases), at most maxrows rows. */
static void csv_table(FILE *f, const char *text, size_t maxrows)
{
  fputs("<table id=\"cases\">\n", f);
  size_t row = 0;
  for (const char *p = text; *p && row <= maxrows; row++) {
    fputs("<tr>", f);
    while (*p && *p != '\n') {
      fputs(row ? "<td>" : "<th>", f);
      if (*p == '"') {
        for (p++; *p && !(*p == '"' && p[1] != '"'); p++) {
          if (*p == '"') p++;
          char ch[2] = {*p, 0};
          esc(f, ch);
        }
        if (*p == '"') p++;
      } else {
        for (; *p && *p != ',' && *p != '\n'; p++) {
          char ch[2] = {*p, 0};
          esc(f, ch);
        }
      }
      fputs(row ? "</td>" : "</th>", f);
      if (*p == ',') p++;
    }
    if (*p == '\n') p++;
    fputs("</tr>\n", f);
  }
  fputs("</table>\n", f);
  if (row > maxrows)
    fprintf(f, "<p>First %zu cases shown; all are in results.csv.</p>\n",
            maxrows);
}

static int has_suffix(const char *s, const char *suf)
{
  const size_t a = strlen(s), b = strlen(suf);
  return a >= b && !strcmp(s + a - b, suf);
}

int coning_report_write(coning_outdir *o, const coning_case *c,
                        const struct cJSON *summary, const char *cmdline,
                        double wall_s, coning_err *err)
{
  coning_outfile *of = NULL;
  int rc = coning_outfile_open(o, "report.html", &of, err);
  if (rc) return rc;
  FILE *f = coning_outfile_stream(of);
  const char *deck = coning_deck_file(c->deck);
  const char *base = strrchr(deck, '/') ? strrchr(deck, '/') + 1 : deck;
  size_t dlen = 0;
  char *dtext = slurp(deck, &dlen);
  const cJSON *res = cJSON_GetObjectItemCaseSensitive(summary, "results");
  const cJSON *st = cJSON_GetObjectItemCaseSensitive(summary, "status");
  const char *status = cJSON_IsString(st) ? st->valuestring : "ok";

  fputs("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
        "<title>",
        f);
  esc(f, c->model->name);
  fputs(" / ", f);
  esc(f, c->analysis->name);
  fputs(": ", f);
  esc(f, base);
  fprintf(f, "</title>\n<style>%s</style></head><body>\n", CSS);
  fputs("<h1>", f);
  esc(f, c->model->name);
  fputs(": ", f);
  esc(f, c->analysis->name);
  fputs(" &mdash; ", f);
  esc(f, base);
  fputs("</h1>\n<p>", f);
  esc(f, c->model->doc);
  fputs(" (seed ", f);
  esc(f, c->model->cite);
  fputs(")<br>analysis: ", f);
  esc(f, c->analysis->doc);
  fprintf(f, "<br>status: <b class=\"%s\">",
          strcmp(status, "ok") ? "bad" : "ok");
  esc(f, status);
  fputs("</b></p>\n", f);

  /* warnings: a failed run, results that are notes or limits, numbers not
   * computed */
  fputs("<h2 id=\"warnings\">Warnings</h2>\n", f);
  int nw = 0;
  const cJSON *e = cJSON_GetObjectItemCaseSensitive(summary, "error");
  if (cJSON_IsString(e)) {
    fputs("<p class=\"warn\">", f);
    esc(f, e->valuestring);
    fputs("</p>\n", f);
    nw++;
  }
  const cJSON *it;
  cJSON_ArrayForEach(it, res)
  {
    const cJSON *v =
        cJSON_IsObject(it) ? cJSON_GetObjectItemCaseSensitive(it, "value") : it;
    const int note = strstr(it->string, "note") || strstr(it->string, "warn") ||
                     strstr(it->string, "limit") || strstr(it->string, "valid");
    const int nonfinite = cJSON_IsNumber(v) && !isfinite(v->valuedouble);
    if (!note && !nonfinite) continue;
    fputs("<p class=\"warn\">", f);
    esc(f, it->string);
    fputs(": ", f);
    value(f, v);
    if (nonfinite)
      fputs(" (not a finite number: not computed or unbounded)", f);
    fputs("</p>\n", f);
    nw++;
  }
  if (!nw)
    fputs("<p>None: the run ended ok and every result is finite.</p>\n", f);

  fputs("<h2 id=\"results\">Results</h2>\n<table id=\"results-table\"><tr>"
        "<th>result</th><th>value</th><th>unit</th><th>meaning</th></tr>\n",
        f);
  cJSON_ArrayForEach(it, res)
  {
    const int obj = cJSON_IsObject(it);
    const cJSON *v = obj ? cJSON_GetObjectItemCaseSensitive(it, "value") : it;
    const cJSON *u = obj ? cJSON_GetObjectItemCaseSensitive(it, "unit") : NULL;
    const cJSON *d = obj ? cJSON_GetObjectItemCaseSensitive(it, "doc") : NULL;
    fputs("<tr><td>", f);
    esc(f, it->string);
    fputs("</td><td class=\"n\">", f);
    value(f, v ? v : it);
    fputs("</td><td>", f);
    if (cJSON_IsString(u)) esc(f, u->valuestring);
    fputs("</td><td>", f);
    if (cJSON_IsString(d)) esc(f, d->valuestring);
    fputs("</td></tr>\n", f);
  }
  fputs("</table>\n", f);

  /* plots: every SVG this run wrote, in the order written */
  fputs("<h2 id=\"plots\">Plots</h2>\n", f);
  char path[4096];
  int np = 0;
  for (size_t i = 0;; i++) {
    const char *nm = coning_outdir_staged(o, i);
    if (!nm) break;
    if (!has_suffix(nm, ".svg")) continue;
    char *svg = coning_outdir_committed(o, nm, path, sizeof path)
                    ? slurp(path, NULL)
                    : NULL;
    if (!svg) continue;
    char pfx[32];
    snprintf(pfx, sizeof pfx, "p%d-", np++);
    fputs("<figure class=\"plot\" data-file=\"", f);
    esc(f, nm);
    fputs("\">\n", f);
    svg_inline(f, svg, pfx);
    fputs("\n<figcaption>", f);
    esc(f, nm);
    fputs(" (also as PNG)</figcaption></figure>\n", f);
    free(svg);
  }
  if (!np) fputs("<p>This run draws no plots.</p>\n", f);

  /* a sweep: its cases */
  if (coning_outdir_committed(o, "results.csv", path, sizeof path)) {
    char *csv = slurp(path, NULL);
    if (csv) {
      fputs("<h2 id=\"sweep-cases\">Cases</h2>\n", f);
      csv_table(f, csv, 2000);
      free(csv);
    }
  }

  fputs("<h2 id=\"parameters\">Parameters</h2>\n", f);
  params_table(f, c, cJSON_GetObjectItemCaseSensitive(summary, "parameters_SI"),
               c->model->params, c->model->nparams, CONING_SEC_PARAM,
               "parameters", "parameters");
  params_table(f, c, cJSON_GetObjectItemCaseSensitive(summary, "initial_SI"),
               c->model->params, c->model->nparams, CONING_SEC_INITIAL,
               "initial", "initial");
  params_table(f, c, cJSON_GetObjectItemCaseSensitive(summary, "settings_SI"),
               c->analysis->settings, c->analysis->nsettings,
               CONING_SEC_SETTINGS, "run", "run (analysis settings)");
  if (c->model->nderived) {
    fputs("<h3>derived</h3>\n<table id=\"derived\"><tr><th>name</th><th>"
          "value</th><th>SI unit</th><th>meaning</th></tr>\n",
          f);
    for (size_t i = 0; i < c->model->nderived; i++) {
      const coning_quantity *q = &c->model->derived[i];
      fputs("<tr><td>", f);
      esc(f, q->name);
      fputs("</td><td class=\"n\">", f);
      num(f, *(const double *)((const char *)c->p + q->offset));
      fputs("</td><td>", f);
      esc(f, q->unit);
      fputs("</td><td>", f);
      esc(f, q->doc);
      fputs("</td></tr>\n", f);
    }
    fputs("</table>\n", f);
  }

  /* the files: every CSV with its columns.json */
  fputs("<h2 id=\"files\">Files and columns</h2>\n", f);
  for (size_t i = 0;; i++) {
    const char *nm = coning_outdir_staged(o, i);
    if (!nm) break;
    if (!has_suffix(nm, ".columns.json")) continue;
    char *t = coning_outdir_committed(o, nm, path, sizeof path)
                  ? slurp(path, NULL)
                  : NULL;
    cJSON *j = t ? cJSON_Parse(t) : NULL;
    free(t);
    if (!j) continue;
    fputs("<h3>", f);
    esc(f, cJSON_GetStringValue(cJSON_GetObjectItemCaseSensitive(j, "file")));
    fputs("</h3>\n<table class=\"columns\"><tr><th>column</th><th>unit</th>"
          "<th>to SI</th><th>meaning</th></tr>\n",
          f);
    const cJSON *col;
    cJSON_ArrayForEach(col, cJSON_GetObjectItemCaseSensitive(j, "columns"))
    {
      const cJSON *ts = cJSON_GetObjectItemCaseSensitive(col, "to_si");
      const cJSON *su = cJSON_GetObjectItemCaseSensitive(col, "si_unit");
      fputs("<tr><td>", f);
      esc(f,
          cJSON_GetStringValue(cJSON_GetObjectItemCaseSensitive(col, "label")));
      fputs("</td><td>", f);
      esc(f,
          cJSON_GetStringValue(cJSON_GetObjectItemCaseSensitive(col, "unit")));
      fputs("</td><td>", f);
      if (cJSON_IsNumber(ts) && cJSON_IsString(su)) {
        fputs("&times; ", f);
        num(f, ts->valuedouble);
        fputs(" &rarr; ", f);
        esc(f, su->valuestring);
      }
      fputs("</td><td>", f);
      esc(f, cJSON_GetStringValue(
                 cJSON_GetObjectItemCaseSensitive(col, "meaning")));
      fputs("</td></tr>\n", f);
    }
    fputs("</table>\n", f);
    cJSON_Delete(j);
  }

  fputs("<h2 id=\"deck\">Deck</h2>\n<pre>", f);
  if (dtext) esc(f, dtext);
  fputs("</pre>\n", f);

  char when[64];
  time_t now = time(NULL);
  struct tm tmv;
  strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S UTC", gmtime_r(&now, &tmv));
  fputs("<h2 id=\"provenance\">Provenance</h2>\n<table id=\"provenance-table\">"
        "<tr><th>coning version</th><td>",
        f);
  esc(f, coning_version());
  fputs("</td></tr>\n<tr><th>command line</th><td><code>", f);
  esc(f, cmdline ? cmdline : "(library call)");
  fputs("</code></td></tr>\n<tr><th>deck</th><td>", f);
  esc(f, deck);
  fprintf(f,
          "</td></tr>\n<tr><th>deck hash (FNV-1a 64 of its bytes)</th>"
          "<td><code>%016llx</code></td></tr>\n",
          dtext ? fnv1a(dtext, dlen) : 0ull);
  fprintf(f, "<tr><th>wall time</th><td>%.3f s</td></tr>\n", wall_s);
  fprintf(f, "<tr><th>written</th><td>%s</td></tr>\n</table>\n", when);
  fputs("</body></html>\n", f);
  free(dtext);
  if (ferror(f)) {
    coning_outfile_discard(of);
    return coning_errf(err, CONING_EIO, "report.html: write failed");
  }
  return coning_outfile_commit(of, err);
}
