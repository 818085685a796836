/* sweep_nc.c: DIR/results.nc, a sweep's results.csv as netCDF-4 with the
 * sweep's own shape (issue 14). A plan of grid and list axes only, without
 * Monte Carlo, is a grid: one dimension per axis (named by its path, e.g.
 * parameters.c), whose coordinate variable holds the axis values, and
 * every result a variable over all of them in case order (row-major, the
 * first axis slowest, = C order), so xarray's ds.sel(...) and MATLAB's
 * ncread see the grid. Explicit cases and Monte Carlo draws have no grid:
 * one dimension `case`, the swept paths as variables along it. CF
 * attributes: units, long_name. Failed cases are NaN (numbers) and ""
 * (texts); `status` and `error` say why. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <netcdf.h>
#include <cjson/cJSON.h>
#include "coning/sweep.h"

static int fail(coning_err *err, int st, const char *what)
{
  return coning_errf(err, CONING_EIO, "results.nc: %s: %s", what,
                     nc_strerror(st));
}

static const cJSON *find(const cJSON *rec, const char *arr, const char *name)
{
  const cJSON *row;
  cJSON_ArrayForEach(row, cJSON_GetObjectItemCaseSensitive(rec, arr))
  {
    const cJSON *nm = cJSON_GetArrayItem(row, 0);
    if (cJSON_IsString(nm) && strcmp(nm->valuestring, name) == 0) return row;
  }
  return NULL;
}

static int put_text_attr(int id, int var, const char *name, const char *v)
{
  return nc_put_att_text(id, var, name, strlen(v), v);
}

static int def_var(int id, const char *name, nc_type t, int nd, const int *dims,
                   const char *unit, const char *ln, int *var)
{
  char vn[300];
  snprintf(vn, sizeof vn, "%s", name);
  for (char *c = vn; *c; c++)
    if (*c == '/') *c = '_';
  int dummy, st;
  if (nc_inq_varid(id, vn, &dummy) == NC_NOERR) /* a name used twice */
    snprintf(vn + strlen(vn), sizeof vn - strlen(vn), "_result");
  if ((st = nc_def_var(id, vn, t, nd, dims, var))) return st;
  if ((st = put_text_attr(id, *var, "long_name", ln))) return st;
  if (t == NC_DOUBLE) {
    const double fill = NAN;
    if ((st = put_text_attr(id, *var, "units", unit && *unit ? unit : "1")))
      return st;
    if ((st = nc_put_att_double(id, *var, "_FillValue", NC_DOUBLE, 1, &fill)))
      return st;
  }
  return NC_NOERR;
}

int coning_sweep_nc_write(coning_outdir *o, const coning_sweep_plan *p,
                          size_t n, cJSON *const *rec, size_t ncols,
                          const char *const names[], const char *const units[],
                          const int text[], coning_err *err)
{
  const size_t nax = coning_sweep_plan_naxes(p);
  int grid =
      nax > 0 && nax <= NC_MAX_VAR_DIMS && coning_sweep_plan_samples(p) == 1;
  /* path a is axis a's only path (no Monte Carlo paths) */
  if (coning_sweep_plan_npaths(p) != nax) grid = 0;
  for (size_t a = 0; grid && a < nax; a++) {
    size_t p0 = 0;
    if (coning_sweep_plan_axis_is_cases(p, a) ||
        coning_sweep_plan_axis_npaths(p, a, &p0) != 1 || p0 != a)
      grid = 0;
  }
  coning_outfile *f = NULL;
  int rc = coning_outfile_open(o, "results.nc", &f, err);
  if (rc) return rc;
  coning_outfile_close_stream(f);
  int id,
      st = nc_create(coning_outfile_tmpname(f), NC_NETCDF4 | NC_CLOBBER, &id);
  if (st) {
    coning_outfile_discard(f);
    return fail(err, st, "create");
  }
  const size_t np = coning_sweep_plan_npaths(p);
  const size_t nd = grid ? nax : 1;
  int dims[NC_MAX_VAR_DIMS], *pv = calloc(np + 1, sizeof *pv),
                             *rv = calloc(ncols + 1, sizeof *rv), sv, ev;
  double *v = malloc((n ? n : 1) * sizeof *v);
  char **t = calloc(n ? n : 1, sizeof *t), buf[512];
  if (!pv || !rv || !v || !t) {
    st = NC_ENOMEM;
    goto out;
  }
  nc_set_fill(id, NC_NOFILL, NULL);
  st = put_text_attr(id, NC_GLOBAL, "Conventions", "CF-1.8");
  snprintf(buf, sizeof buf, "coning %s", coning_version());
  if (!st) st = put_text_attr(id, NC_GLOBAL, "source", buf);
  if (!st)
    st = put_text_attr(id, NC_GLOBAL, "coning_sweep_shape",
                       grid ? "grid: one dimension per axis"
                            : "cases: one dimension case");
  /* dimensions, and the swept paths: coordinate variables of a grid,
   * variables along case otherwise */
  for (size_t a = 0; !st && a < nd; a++) {
    size_t p0 = 0;
    if (grid) coning_sweep_plan_axis_npaths(p, a, &p0);
    st = nc_def_dim(id, grid ? coning_sweep_plan_path(p, p0) : "case",
                    grid ? coning_sweep_plan_axis_size(p, a) : n, &dims[a]);
  }
  for (size_t i = 0; !st && i < np; i++) {
    snprintf(buf, sizeof buf, "swept deck value %s",
             coning_sweep_plan_path(p, i));
    const int num = coning_sweep_plan_numeric(p, i);
    st = def_var(id, coning_sweep_plan_path(p, i), num ? NC_DOUBLE : NC_STRING,
                 1, grid ? &dims[i] : dims, coning_sweep_plan_unit(p, i), buf,
                 &pv[i]);
  }
  if (!st)
    st = def_var(id, "status", NC_STRING, (int)nd, dims, NULL,
                 "ok or failed (its error in variable error)", &sv);
  for (size_t j = 0; !st && j < ncols; j++) {
    snprintf(buf, sizeof buf, "result %s of each case's analysis", names[j]);
    st = def_var(id, names[j], text[j] ? NC_STRING : NC_DOUBLE, (int)nd, dims,
                 units[j], buf, &rv[j]);
  }
  if (!st)
    st = def_var(id, "error", NC_STRING, (int)nd, dims, NULL,
                 "a failed case's error (code: message)", &ev);
  if (!st) st = nc_enddef(id);

  /* the swept values: along their axis (grid) or per case */
  for (size_t i = 0; !st && i < np; i++) {
    const size_t m = grid ? coning_sweep_plan_axis_size(p, i) : n;
    size_t stride = 1;
    for (size_t a = i + 1; grid && a < nax; a++)
      stride *= coning_sweep_plan_axis_size(p, a);
    for (size_t k = 0; k < m; k++) {
      double x;
      const char *s = coning_sweep_plan_value(p, grid ? k * stride : k, i, buf,
                                              sizeof buf, &x);
      v[k] = x;
      t[k] = strdup(s ? s : "");
    }
    size_t start = 0, count = m;
    if (coning_sweep_plan_numeric(p, i))
      st = nc_put_vara_double(id, pv[i], &start, &count, v);
    else
      st = nc_put_vara_string(id, pv[i], &start, &count, (const char **)t);
    for (size_t k = 0; k < m; k++)
      free(t[k]), t[k] = NULL;
  }
  /* per-case variables, in case order = C order of the grid */
  for (int w = -2; !st && w < (int)ncols; w++) {
    const int is_text = w < 0 || text[w];
    for (size_t k = 0; k < n; k++) {
      const cJSON *r = rec[k];
      const int good =
          r && cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(r, "ok"));
      if (w == -2) { /* status */
        t[k] = strdup(!r ? "missing" : good ? "ok" : "failed");
      } else if (w == -1) { /* error */
        const cJSON *c = r ? cJSON_GetObjectItemCaseSensitive(r, "code") : NULL;
        const cJSON *e =
            r ? cJSON_GetObjectItemCaseSensitive(r, "error") : NULL;
        if (r && !good)
          snprintf(buf, sizeof buf, "%s: %s",
                   cJSON_IsString(c) ? c->valuestring : "error",
                   cJSON_IsString(e) ? e->valuestring : "");
        else
          buf[0] = '\0';
        t[k] = strdup(buf);
      } else if (is_text) {
        const cJSON *row = good ? find(r, "t", names[w]) : NULL;
        const cJSON *x = row ? cJSON_GetArrayItem(row, 1) : NULL;
        t[k] = strdup(cJSON_IsString(x) ? x->valuestring : "");
      } else {
        const cJSON *row = good ? find(r, "r", names[w]) : NULL;
        const cJSON *x = row ? cJSON_GetArrayItem(row, 2) : NULL;
        v[k] = cJSON_IsNumber(x) ? x->valuedouble : NAN;
      }
    }
    const int var = w == -2 ? sv : w == -1 ? ev : rv[w];
    if (is_text)
      st = nc_put_var_string(id, var, (const char **)t);
    else
      st = nc_put_var_double(id, var, v);
    for (size_t k = 0; k < n; k++)
      free(t[k]), t[k] = NULL;
  }
out:
  free(pv);
  free(rv);
  free(v);
  free(t);
  if (st) {
    nc_abort(id);
    coning_outfile_discard(f);
    return st == NC_ENOMEM ? coning_errf(err, CONING_ENOMEM, "out of memory")
                           : fail(err, st, "write");
  }
  if ((st = nc_close(id))) {
    coning_outfile_discard(f);
    return fail(err, st, "close");
  }
  return coning_outfile_commit(f, err);
}
