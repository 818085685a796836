/* table_test.c -- CSV tables and their interpolation (src/core/
 * table.c): the reader's messages name file:line:col, Steffen is monotone
 * where a natural spline overshoots, each method reproduces what it must
 * exactly (linear data, constants, the knots), and the fall-backs for short
 * tables. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_spline.h>
#include "check.h"
#include "coning/err.h"
#include "coning/table.h"

static coning_table *T;

static int parse(const char *text, coning_err *err)
{
  return coning_table_parse(T, "t.csv", text, err);
}

static void test_reader(void)
{
  coning_err err;
  CHECK_OK(parse("# a comment\n\n  # indented comment\nmach, CD0 ,CLa\n"
                 "0.5,0.1,2\n 0.8 , 0.12, 2.1\r\n1.2,0.4,2.385\n",
                 &err),
           &err);
  CHECK(T->ncols == 3 && T->nrows == 3, "shape %zu x %zu", T->nrows, T->ncols);
  CHECK(!strcmp(T->name[1], "CD0") && coning_table_find(T, "CLa") == 2 &&
            coning_table_find(T, "cla") == -1,
        "names trimmed, case kept");
  CHECK(T->line[0] == 5 && T->line[2] == 7 && T->header_line == 4,
        "source lines %d %d", T->line[0], T->line[2]);
  CHECK(T->v[2][2] == 2.385 && T->v[0][1] == 0.8, "values");

  static const struct {
    const char *text, *want;
  } bad[] = {
      {"mach,CD0\n0.5,0.1\n0.9,x\n", "t.csv:3:5: CD0: expected a finite "
                                     "number, got \"x\""},
      {"mach,CD0\n0.5,0.1\n0.9\n", "t.csv:3:1: 1 fields, expected 2"},
      {"mach,CD0\n0.5,0.1,3\n", "t.csv:2:9: more than 2 fields"},
      {"mach,CD0\n0.8,0.1\n0.9,0.2\n0.9,0.3\n1.0,0.4\n",
       "t.csv:4:1: mach: 0.9 after 0.9 (line 3): the first column must be "
       "strictly increasing"},
      {"mach,CD0\n", "expected a header line and at least one row"},
      {"mach,CD0,CD0\n1,2,3\n", "t.csv:1:10: column \"CD0\" named twice"},
      {"mach,,CD0\n1,2,3\n", "t.csv:1:6: column 2: expected a name"},
      {"mach,CD0\n0.5,nan\n", "CD0: expected a finite number, got \"nan\""},
      {"mach,CD0\n0.5,1e999\n", "expected a finite number"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
    int rc = parse(bad[i].text, &err);
    CHECK(rc == CONING_EINPUT && strstr(err.msg, bad[i].want),
          "bad table %zu: got \"%s\", want \"%s\"", i, err.msg, bad[i].want);
  }
  /* more rows than the capacity: the message names the first extra line */
  size_t cap = 32 * (CONING_TABLE_MAX_ROWS + 2);
  char *big = malloc(cap), *w = big;
  w += sprintf(w, "x,y\n");
  for (int i = 0; i <= CONING_TABLE_MAX_ROWS; i++)
    w += sprintf(w, "%d,1\n", i);
  CHECK(parse(big, &err) == CONING_EINPUT &&
            strstr(err.msg, "more than 512 rows"),
        "capacity: %s", err.msg);
  free(big);
  CHECK(coning_table_read(T, "/nonexistent/t.csv", &err) == CONING_EINPUT &&
            strstr(err.msg, "/nonexistent/t.csv: cannot open"),
        "missing file: %s", err.msg);
}

static void test_interp(void)
{
  coning_err err;
  /* a sharp knee like a transonic drag rise */
  const double x[] = {0.8, 0.9, 0.95, 1.0, 1.05, 1.2, 1.5, 2.0};
  const double y[] = {0.146, 0.167, 0.221, 0.327, 0.383, 0.370, 0.338, 0.294};
  const double lin[] = {2.0, 2.2, 2.3, 2.4, 2.5, 2.8, 3.4, 4.4}; /* 2x + 0.4 */
  const double cst[] = {3.0, 3.0, 3.0, 3.0, 3.0, 3.0, 3.0, 3.0};
  const double *cols[] = {y, lin, cst};
  const size_t n = 8;
  for (int kind = 0; kind < 3; kind++) {
    coning_interp *w = coning_interp_alloc(n, x, 3, cols, kind, &err);
    CHECK(w != NULL, "alloc %d: %s", kind, err.msg);
    if (!w) continue;
    double out[3];
    /* at the knots every method returns the data (to rounding) */
    for (size_t i = 0; i < n; i++) {
      coning_interp_eval(w, x[i], out);
      CHECK_ABS(out[0], y[i], 1e-15);
    }
    /* linear data and constants are reproduced by every method: Steffen
     * and Akima are exact for a straight line (all slopes equal) */
    for (double t = 0.8; t <= 2.0; t += 0.0173) {
      coning_interp_eval(w, t, out);
      CHECK_ABS(out[1], 2.0 * t + 0.4, 1e-14);
      CHECK(out[2] == 3.0, "constant %s at %g: %.17g", coning_interp_used(w), t,
            out[2]);
    }
    coning_interp_eval(w, 0.79, out);
    CHECK(isnan(out[0]) && isnan(out[1]), "outside is NAN");
    coning_interp_eval(w, 2.0 + 1e-12, out);
    CHECK(isnan(out[0]), "outside is NAN above");
    coning_interp_free(w);
  }
  /* Steffen: monotone between knots; a natural cubic spline overshoots the
   * peak at 1.05 (the independent counter-example, GSL's own spline) */
  coning_interp *st = coning_interp_alloc(n, x, 1, cols, 0, &err);
  gsl_interp_accel *acc = gsl_interp_accel_alloc();
  gsl_spline *sp = gsl_spline_alloc(gsl_interp_cspline, n);
  gsl_spline_init(sp, x, y, n);
  double smax = -1, cmax = -1;
  int mono = 1;
  for (size_t i = 0; i + 1 < n; i++) {
    const double lo = fmin(y[i], y[i + 1]), hi = fmax(y[i], y[i + 1]);
    for (int k = 1; k < 200; k++) {
      const double t = x[i] + (x[i + 1] - x[i]) * k / 200.0;
      double v;
      coning_interp_eval(st, t, &v);
      mono &= v >= lo - 1e-15 && v <= hi + 1e-15;
      smax = fmax(smax, v);
      cmax = fmax(cmax, gsl_spline_eval(sp, t, acc));
    }
  }
  CHECK(mono, "Steffen stays between neighbouring knots");
  CHECK(smax <= 0.383 + 1e-15 && cmax > 0.383 + 1e-3,
        "Steffen max %.6f, cubic spline max %.6f (overshoot expected)", smax,
        cmax);
  CHECK(!strcmp(coning_interp_used(st), "steffen"), "type %s",
        coning_interp_used(st));
  gsl_spline_free(sp);
  gsl_interp_accel_free(acc);
  coning_interp_free(st);

  /* short tables: linear for 2 rows, the constant for 1, Akima needs 5 */
  coning_interp *w2 = coning_interp_alloc(2, x, 1, cols, 0, &err);
  double v;
  coning_interp_eval(w2, 0.85, &v);
  CHECK_ABS(v, 0.5 * (0.146 + 0.167), 1e-15);
  CHECK(!strcmp(coning_interp_used(w2), "linear"), "2 rows: %s",
        coning_interp_used(w2));
  coning_interp_free(w2);
  coning_interp *w4 = coning_interp_alloc(4, x, 1, cols, 1, &err);
  CHECK(!strcmp(coning_interp_used(w4), "linear"), "akima 4 rows: %s",
        coning_interp_used(w4));
  coning_interp_free(w4);
  coning_interp *w1 = coning_interp_alloc(1, x, 1, cols, 0, &err);
  coning_interp_eval(w1, 0.8, &v);
  CHECK(v == 0.146 && !strcmp(coning_interp_used(w1), "constant"), "1 row");
  coning_interp_free(w1);
  const double xb[] = {1.0, 1.0};
  CHECK(coning_interp_alloc(2, xb, 1, cols, 0, &err) == NULL &&
            strstr(err.msg, "not strictly increasing"),
        "bad abscissa: %s", err.msg);
  coning_interp_free(NULL);
}

int main(void)
{
  gsl_set_error_handler_off();
  T = malloc(sizeof *T);
  test_reader();
  test_interp();
  free(T);
  return check_report("table_test");
}
