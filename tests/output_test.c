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
  CHECK(cJSON_IsNull(
            cJSON_GetObjectItem(cJSON_GetObjectItem(r, "none"), "value")),
        "NaN not null");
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

int main(void)
{
  test_atomic();
  test_csv_end();
  test_fit_legends();
  return check_report("output_test");
}
