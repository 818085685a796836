/* src/analysis/case_limits.c -- the size checks that read a case (issue
 * 16; coning/analysis.h): sample counts named by their deck keys, the
 * shared run settings checked at case setup, the output estimate. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "coning/analysis.h"

static const char *where(const coning_case *c, const char *key, char *buf,
                         size_t len)
{
  if (c && c->deck) return coning_deck_where_path(c->deck, key, buf, len);
  snprintf(buf, len, "%s", "(no deck)");
  return buf;
}

int coning_sample_count(const coning_case *c, const char *key,
                        const char *span_key, double span, double dt,
                        size_t extra, size_t *n, coning_err *err)
{
  char at[600];
  *n = 0;
  if (!(dt > 0) || !isfinite(dt) || !(span >= 0) || !isfinite(span))
    return coning_errf(err, CONING_EINPUT,
                       "%s: %s: expected a positive finite interval over a "
                       "finite %s (got %g s over %g s)",
                       where(c, key, at, sizeof at), key, span_key, dt, span);
  const double q = span / dt;
  if (!(q <= CONING_SAMPLES_MAX))
    return coning_errf(err, CONING_EINPUT,
                       "%s: %s: %.3g s over %s = %.6g s is %.3g samples, "
                       "more than %.0e (raise %s or shorten %s)",
                       where(c, key, at, sizeof at), key, dt, span_key, span, q,
                       CONING_SAMPLES_MAX, key, span_key);
  *n = (size_t)q + extra; /* q <= 1e8: exact in size_t */
  return CONING_OK;
}

/* The REAL settings value of key, or NAN. */
static double setting(const coning_case *c, const char *key, int *found)
{
  const coning_param *q = coning_param_find(
      c->analysis->settings, c->analysis->nsettings, CONING_SEC_SETTINGS, key);
  *found = q && q->type == CONING_REAL;
  return *found ? *(const double *)((const char *)c->s + q->offset) : NAN;
}

int coning_case_check_run(const coning_case *c, coning_err *err)
{
  int ht, hd, hh;
  const double t_end = setting(c, "t_end", &ht);
  const double dt_out = setting(c, "dt_out", &hd);
  const double h_max = setting(c, "h_max", &hh);
  char at[600];
  size_t n;
  if (ht && hd && dt_out > 0 &&
      coning_sample_count(c, "run.dt_out", "run.t_end", t_end, dt_out, 0, &n,
                          err))
    return err->code;
  if (ht && hh && h_max > 0) {
    const double tm = fabs(t_end);
    if (tm + h_max == tm)
      return coning_errf(err, CONING_EINPUT,
                         "%s: run.h_max: %g s does not advance the clock at "
                         "run.t_end = %g s (t + h_max == t in double "
                         "precision; the run would never end)",
                         where(c, "run.h_max", at, sizeof at), h_max, t_end);
    if (t_end / h_max > CONING_INTEG_MAX_STEPS)
      return coning_errf(err, CONING_EINPUT,
                         "%s: run.h_max: %g s over run.t_end = %g s is "
                         "%.3g steps, more than %.0e",
                         where(c, "run.h_max", at, sizeof at), h_max, t_end,
                         t_end / h_max, CONING_INTEG_MAX_STEPS);
  }
  return CONING_OK;
}

double coning_case_output_estimate(const coning_case *c, char *how, size_t len)
{
  int ht, hd, hh;
  const double t_end = setting(c, "t_end", &ht);
  const double dt_out = setting(c, "dt_out", &hd);
  const double h_max = setting(c, "h_max", &hh);
  if (how && len) how[0] = '\0';
  if (!ht || !hd) return 0;
  double rows;
  const char *per;
  if (dt_out > 0)
    rows = t_end / dt_out + 2, per = "run.t_end / run.dt_out";
  else if (hh && h_max > 0)
    rows = t_end / h_max + 2, per = "run.t_end / run.h_max (every step)";
  else
    return 0; /* every step, none bounded: counted as it is written */
  /* "%.10g" of a negative number with exponent, "-1.234567891e-05", and
   * its comma */
  const double cols = 1.0 + (double)c->model->noutputs,
               bytes = rows * cols * 17;
  if (how)
    snprintf(how, len, "%.3g rows (%s) of %.0f columns", rows, per, cols);
  return bytes;
}
