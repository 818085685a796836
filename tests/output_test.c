/* tests/output_test.c -- files appear whole or not at all; CSV, JSON. */
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <cjson/cJSON.h>
#include "check.h"
#include "coning/model.h"
#include "coning/output.h"
#include "coning/plot.h"
#include "coning/units.h"
#include <netcdf.h>

static int count_tmp(const char *dir)
{
  DIR *d = opendir(dir);
  int n = 0;
  struct dirent *e;
  while (d && (e = readdir(d)))
    if (strstr(e->d_name, ".tmp.")) n++;
  if (d) closedir(d);
  return n;
}

static void test_atomic(void)
{
  const char *dir = CONING_BINARY_DIR "/output_test.d/a/b";
  coning_err err;
  coning_outdir *o = coning_outdir_alloc(dir, &err);
  static const char *const names[] = {"t", "cone", "rate"};
  static const char *const units[] = {"s", "deg", "1/s"};
  coning_csv *c;
  char path[512];
  coning_outdir_file(o, "x.csv", path, sizeof path);
  remove(path); /* from an earlier run */
  CHECK_OK(coning_csv_open(o, "x.csv", 3, names, units, &c, &err), &err);
  double v[3] = {1.5, 0.25, NAN};
  CHECK_OK(coning_csv_row(c, v, &err), &err);
  CHECK(fopen(path, "r") == NULL, "file visible before commit");
  CHECK(count_tmp(dir) == 1, "temporary");
  CHECK_OK(coning_csv_commit(c, &err), &err);
  FILE *f = fopen(path, "r");
  char line[256] = "";
  CHECK(f && fgets(line, sizeof line, f), "read");
  CHECK(!strcmp(line, "t_s,cone_deg,rate_1_per_s\n"), "header %s", line);
  CHECK(f && fgets(line, sizeof line, f) && !strcmp(line, "1.5,0.25,nan\n"),
        "row %s", line);
  if (f) fclose(f);
  /* a discarded rewrite leaves the good file as it was */
  CHECK_OK(coning_csv_open(o, "x.csv", 3, names, units, &c, &err), &err);
  coning_csv_discard(c);
  f = fopen(path, "r");
  CHECK(f && fgets(line, sizeof line, f) &&
            !strcmp(line, "t_s,cone_deg,rate_1_per_s\n"),
        "discard clobbered");
  if (f) fclose(f);
  CHECK(count_tmp(dir) == 0, "temporary left");
  /* JSON: NaN becomes null; results carry value and unit */
  coning_summary *s = coning_summary_alloc();
  coning_summary_result(s, "tau", 750.4, "s", NULL);
  coning_summary_result(s, "none", NAN, NULL, NULL);
  CHECK_OK(coning_summary_write(s, o, "s.json", &err), &err);
  coning_summary_free(s);
  coning_outdir_file(o, "s.json", path, sizeof path);
  f = fopen(path, "r");
  char buf[4096];
  size_t n = f ? fread(buf, 1, sizeof buf - 1, f) : 0;
  buf[n] = 0;
  if (f) fclose(f);
  cJSON *j = cJSON_Parse(buf);
  CHECK(j != NULL, "json parse");
  cJSON *r = cJSON_GetObjectItem(j, "results");
  CHECK(cJSON_GetObjectItem(cJSON_GetObjectItem(r, "tau"), "value")
                ->valuedouble == 750.4,
        "tau");
  /* NaN is the string "NaN" now, null meaning "not given" (issue 14) */
  const cJSON *nv =
      cJSON_GetObjectItem(cJSON_GetObjectItem(r, "none"), "value");
  CHECK(cJSON_IsString(nv) && !strcmp(nv->valuestring, "NaN"),
        "NaN not \"NaN\"");
  cJSON_Delete(j);
  coning_outdir_free(o);
  char lab[64];
  CHECK(!strcmp(coning_csv_label("I", "kg m^2", lab, sizeof lab), "I_kg_m2"),
        "label %s", lab);
  /* a negative power keeps its sign as "per" (mode shapes in kg^-0.5) */
  CHECK(!strcmp(coning_csv_label("u", "kg^-0.5 m^-1", lab, sizeof lab),
                "u_per_kg0_5_per_m"),
        "label %s", lab);
  CHECK(!strcmp(coning_csv_label("a", "rad/s^2", lab, sizeof lab),
                "a_rad_per_s2"),
        "label %s", lab);
  CHECK(!strcmp(coning_csv_label("n", "1", lab, sizeof lab), "n"), "label %s",
        lab);
}

static int file_exists(const char *path)
{
  FILE *f = fopen(path, "r");
  if (f) fclose(f);
  return f != NULL;
}

/* coning_csv_end commits on success, discards on an error, and reports a
 * commit that fails (its temporary removed under it) without touching the
 * freed writer; the model CSV helpers label the columns t and the outputs
 * in display units and scale the values. */
static void test_csv_end(void)
{
  const char *dir = CONING_BINARY_DIR "/output_test.d/end";
  coning_err err;
  coning_outdir *o = coning_outdir_alloc(dir, &err);
  static const char *const names[] = {"t"};
  coning_csv *c;
  char path[512];
  coning_outdir_file(o, "ok.csv", path, sizeof path);
  remove(path);
  CHECK_OK(coning_csv_open(o, "ok.csv", 1, names, NULL, &c, &err), &err);
  CHECK(coning_csv_end(c, CONING_OK, &err) == CONING_OK && file_exists(path),
        "rc 0: committed");
  coning_outdir_file(o, "bad.csv", path, sizeof path);
  remove(path);
  CHECK_OK(coning_csv_open(o, "bad.csv", 1, names, NULL, &c, &err), &err);
  CHECK(coning_csv_end(c, CONING_ENUMERIC, &err) == CONING_ENUMERIC &&
            !file_exists(path) && count_tmp(dir) == 0,
        "rc != 0: discarded, status kept");
  CHECK(coning_csv_end(NULL, CONING_EIO, &err) == CONING_EIO, "NULL discard");
  CHECK_OK(coning_csv_open(o, "gone.csv", 1, names, NULL, &c, &err), &err);
  DIR *d = opendir(dir);
  struct dirent *e;
  while (d && (e = readdir(d)))
    if (strstr(e->d_name, "gone.csv.tmp.")) {
      char t2[1200];
      snprintf(t2, sizeof t2, "%s/%s", dir, e->d_name);
      remove(t2);
    }
  if (d) closedir(d);
  coning_err_clear(&err);
  CHECK(coning_csv_end(c, CONING_OK, &err) != CONING_OK && err.msg[0],
        "a failed commit is reported");

  const coning_model *m = coning_model_find("aec_bearing");
  CHECK(m && m->noutputs >= 2, "aec_bearing outputs");
  if (m) {
    coning_outdir_file(o, "model.csv", path, sizeof path);
    CHECK_OK(coning_model_csv_open(o, "model.csv", m, 2, &c, &err), &err);
    double out[2] = {0.01, 0.02}, row[3];
    CHECK_OK(coning_model_csv_row(c, m, 2, 1.5, out, row, &err), &err);
    CHECK(row[0] == 1.5 && row[1] == 0.01 * m->outputs[0].scale &&
              row[2] == 0.02 * m->outputs[1].scale,
          "scaled row");
    CHECK_OK(coning_csv_end(c, CONING_OK, &err), &err);
    char want[256], l1[160], l2[160];
    snprintf(
        want, sizeof want, "t_s,%s,%s\n",
        coning_csv_label(m->outputs[0].name,
                         coning_quantity_unit(&m->outputs[0]), l1, sizeof l1),
        coning_csv_label(m->outputs[1].name,
                         coning_quantity_unit(&m->outputs[1]), l2, sizeof l2));
    FILE *f = fopen(path, "r");
    char line[256] = "";
    CHECK(f && fgets(line, sizeof line, f) && !strcmp(line, want),
          "model CSV header %s (want %s)", line, want);
    if (f) fclose(f);
    CHECK(coning_model_csv_open(o, "x.csv", m, m->noutputs + 1, &c, &err) ==
              CONING_EINPUT,
          "more columns than outputs refused");
  }
  const double fin[2] = {1, 2}, bad[2] = {1, NAN};
  CHECK(coning_rhs_status(fin, 2) == 0 && coning_rhs_status(bad, 2) != 0,
        "coning_rhs_status");
  coning_outdir_free(o);
}

/* The legend (one row per series, 7 % of the panel height each, plus a
 * margin) is kept clear of the data: with three labelled series rising to
 * the right, the top-left corner is chosen and the data below the legend's
 * rows stay under 1 - 0.27 of the widened range; a single series draws no
 * legend and keeps the limits from the data. */
static void test_fit_legends(void)
{
  static const double x[3] = {0, 1, 2}, y[3] = {0, 0.5, 1};
  coning_figure f;
  memset(&f, 0, sizeof f);
  f.npanels = 1;
  coning_panel *q = &f.panel[0];
  for (int s = 0; s < 3; s++)
    q->series[q->nseries++] = (coning_series){x, y, 3, "a label", 0};
  coning_plot_fit_legends(&f);
  CHECK(q->legend == CONING_LEGEND_TOP_LEFT, "corner %d", q->legend);
  /* at the left edge the data are at y = 0: no widening needed there */
  CHECK(q->ymax == 0 || (q->ymax - 0.0) / (q->ymax - q->ymin) >= 0.27,
        "left legend over data: [%g, %g]", q->ymin, q->ymax);
  /* data high at both edges: the range must be widened */
  static const double yb[3] = {1, 0, 1};
  memset(&f, 0, sizeof f);
  f.npanels = 1;
  q = &f.panel[0];
  for (int s = 0; s < 3; s++)
    q->series[q->nseries++] = (coning_series){x, yb, 3, "a label", 0};
  coning_plot_fit_legends(&f);
  const double R = q->ymax - q->ymin;
  CHECK(R > 0 && (q->ymax - 1.0) / R >= 0.27 - 1e-9, "widened: [%g, %g]",
        q->ymin, q->ymax);
  q->nseries = 1;
  q->ymin = q->ymax = 0;
  coning_plot_fit_legends(&f);
  CHECK(q->ymin == 0 && q->ymax == 0, "single series changed limits");
}

static char *slurp(const char *path)
{
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  static char buf[1 << 16];
  size_t n = fread(buf, 1, sizeof buf - 1, f);
  fclose(f);
  buf[n] = 0;
  return buf;
}

/* JSON numbers: finite as numbers; NaN, +inf, -inf as the strings Python's
 * float() reads back; null untouched (issue 14, docs/outputs.md). */
static void test_json_nonfinite(void)
{
  cJSON *o = cJSON_CreateObject();
  cJSON_AddItemToObject(o, "a", coning_json_number(NAN));
  cJSON_AddItemToObject(o, "b", coning_json_number(INFINITY));
  cJSON_AddItemToObject(o, "c", coning_json_number(-INFINITY));
  cJSON_AddItemToObject(o, "d", coning_json_number(0.5));
  cJSON_AddNullToObject(o, "e");
  cJSON *arr = cJSON_AddArrayToObject(o, "f");
  cJSON_AddItemToArray(arr, coning_json_number(NAN));
  char *t = coning_json_print(o, 0);
  CHECK(t && !strcmp(t, "{\"a\":\"NaN\",\"b\":\"Infinity\",\"c\":"
                        "\"-Infinity\",\"d\":0.5,\"e\":null,\"f\":[\"NaN\"]}"),
        "encoded %s", t ? t : "(null)");
  /* the tree itself is not changed: a second print is the same */
  char *t2 = coning_json_print(o, 0);
  CHECK(t && t2 && !strcmp(t, t2), "print changed the tree");
  cJSON_free(t);
  cJSON_free(t2);
  cJSON_Delete(o);
}

/* columns.json: labels as in the header, units, meanings, and SI factors
 * that udunits2 computes (checked against the definitions: 1 deg = pi/180
 * rad, 1 min = 60 s, 1 ft lbf = 0.3048 m * 4.4482216152605 N); text
 * columns; the netCDF mirror read back through the C API equals what was
 * written, bit for bit (it stores the doubles, not the CSV text). */
static void test_columns_netcdf(void)
{
  const char *dir = CONING_BINARY_DIR "/output_test.d/cols";
  coning_err err;
  coning_units *u = coning_units_alloc(&err);
  CHECK(u != NULL, "units");
  coning_outdir *o = coning_outdir_alloc(dir, &err);
  coning_outdir_set_units(o, u);
  coning_outdir_set_formats(o, CONING_OUT_COLUMNS | CONING_OUT_NETCDF);
  static const char *const names[] = {"t", "cone", "tau", "E"};
  static const char *const units[] = {"s", "deg", "min", "ft lbf"};
  static const char *const tn[] = {"kind", "label"};
  static const char *const docs[] = {"time",   "cone angle", NULL,
                                     "energy", "what kind",  "a label"};
  coning_csv *c;
  CHECK_OK(coning_csv_open_texts(o, "d.csv", 4, names, units, 2, tn, &c, &err),
           &err);
  CHECK_OK(coning_csv_describe(c, docs, &err), &err);
  /* 5000 rows: more than one 4096-row chunk of the netCDF writer */
  enum { N = 5000 };
  for (int i = 0; i < N; i++) {
    const double v[4] = {0.1 * i, i == 7 ? NAN : 1.0 / (i + 1), -INFINITY,
                         i * 1e-300};
    const char *t[2] = {i % 2 ? "odd" : "even", i == 3 ? "a \"quoted\"" : ""};
    CHECK_OK(coning_csv_row_texts(c, v, t, &err), &err);
  }
  CHECK_OK(coning_csv_commit(c, &err), &err);
  char path[512];
  coning_outdir_file(o, "d.csv", path, sizeof path);
  FILE *f = fopen(path, "r");
  char line[256] = "";
  CHECK(f && fgets(line, sizeof line, f), "read");
  CHECK(!strcmp(line, "t_s,cone_deg,tau_min,E_ft_lbf,kind,label\n"), "%s",
        line);
  CHECK(f && fgets(line, sizeof line, f) &&
            !strcmp(line, "0,1,-inf,0,\"even\",\"\"\n"),
        "row %s", line);
  if (f) fclose(f);
  coning_outdir_file(o, "d.csv.columns.json", path, sizeof path);
  cJSON *j = cJSON_Parse(slurp(path));
  CHECK(j != NULL, "columns.json parses");
  const cJSON *cols = cJSON_GetObjectItem(j, "columns");
  CHECK(cJSON_GetArraySize(cols) == 6, "6 columns");
  CHECK(cJSON_GetObjectItem(j, "rows")->valuedouble == N, "rows");
  static const char *const lab[] = {"t_s",      "cone_deg", "tau_min",
                                    "E_ft_lbf", "kind",     "label"};
  static const char *const si[] = {"s", "rad", "s", "m N"};
  const double fac[] = {1, M_PI / 180, 60, 0.3048 * 4.4482216152605};
  for (int k = 0; k < 6; k++) {
    const cJSON *col = cJSON_GetArrayItem(cols, k);
    CHECK(!strcmp(cJSON_GetObjectItem(col, "label")->valuestring, lab[k]),
          "label %d", k);
    CHECK(!strcmp(cJSON_GetObjectItem(col, "meaning")->valuestring,
                  docs[k] ? docs[k] : ""),
          "meaning %d", k);
    const cJSON *ts = cJSON_GetObjectItem(col, "to_si");
    if (k < 4) {
      CHECK(!strcmp(cJSON_GetObjectItem(col, "si_unit")->valuestring, si[k]),
            "si_unit %d", k);
      /* cJSON prints 15 digits when they read back within DBL_EPSILON */
      CHECK(ts && fabs(ts->valuedouble - fac[k]) <= 1e-14 * fac[k],
            "to_si %d: %.17g, expected %.17g", k, ts ? ts->valuedouble : NAN,
            fac[k]);
    } else {
      CHECK(!ts &&
                !strcmp(cJSON_GetObjectItem(col, "type")->valuestring, "text"),
            "text column %d", k);
    }
  }
  cJSON_Delete(j);
  /* netCDF: read back through the C API */
  coning_outdir_file(o, "d.nc", path, sizeof path);
  int id, dim, var;
  size_t len = 0;
  CHECK(nc_open(path, NC_NOWRITE, &id) == NC_NOERR, "nc_open %s", path);
  CHECK(nc_inq_dimid(id, "t", &dim) == NC_NOERR, "dimension t");
  nc_inq_dimlen(id, dim, &len);
  CHECK(len == N, "t has %zu rows", len);
  static double v[N];
  const char *vn[4] = {"t", "cone", "tau", "E"};
  for (int k = 0; k < 4; k++) {
    CHECK(nc_inq_varid(id, vn[k], &var) == NC_NOERR, "var %s", vn[k]);
    CHECK(nc_get_var_double(id, var, v) == NC_NOERR, "get %s", vn[k]);
    char ub[64] = "";
    size_t ul = 0;
    nc_inq_attlen(id, var, "units", &ul);
    if (ul < sizeof ub) nc_get_att_text(id, var, "units", ub);
    CHECK(!strcmp(ub, units[k]), "units of %s: %s", vn[k], ub);
    int bad = 0;
    for (int i = 0; i < N; i++) {
      const double w[4] = {0.1 * i, i == 7 ? NAN : 1.0 / (i + 1), -INFINITY,
                           i * 1e-300};
      if (!(v[i] == w[k] || (isnan(v[i]) && isnan(w[k])))) bad++;
    }
    CHECK(bad == 0, "%s: %d values differ", vn[k], bad);
  }
  char *s[N];
  CHECK(nc_inq_varid(id, "label", &var) == NC_NOERR &&
            nc_get_var_string(id, var, s) == NC_NOERR,
        "label strings");
  CHECK(!strcmp(s[3], "a \"quoted\"") && !strcmp(s[4], ""), "label texts");
  nc_free_string(N, s);
  char ln[64] = "";
  size_t ll = 0;
  nc_inq_varid(id, "cone", &var);
  nc_inq_attlen(id, var, "long_name", &ll);
  if (ll < sizeof ln) nc_get_att_text(id, var, "long_name", ln);
  CHECK(!strcmp(ln, "cone angle"), "long_name %s", ln);
  nc_close(id);
  coning_outdir_free(o);
  coning_units_free(u);
}

int main(void)
{
  test_atomic();
  test_json_nonfinite();
  test_columns_netcdf();
  test_csv_end();
  test_fit_legends();
  return check_report("output_test");
}
