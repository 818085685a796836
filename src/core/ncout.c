/* src/core/ncout.c -- the netCDF-4 mirror of a CSV (issue 14): DIR/stem.nc
 * holds every column of DIR/stem.csv as a variable along one unlimited
 * dimension, with the CF attributes units and long_name (the column's
 * meaning). A time series (first column t in s) is along dimension t, whose
 * coordinate variable t has standard_name time and axis T; any other table
 * is along dimension row. Text columns are NC_STRING variables.
 *
 * Rows are buffered, CHUNK at a time, and written with one nc_put_vara
 * per column, so the writer streams like the CSV one (nothing grows with
 * the run) and costs a few per cent of a run (bench/ncout_bench.sh). The
 * file goes through the outdir's temporaries like every other: netCDF
 * writes the temporary by name, commit renames it. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <netcdf.h>
#include "coning/output.h"
#include "coning/err.h"
#include "output_impl.h"

enum { CHUNK = 4096 };

struct coning__nc {
  coning_outfile *file;
  int ncid, dim;
  size_t ncols, ntext, nbuf, nrows;
  int *var;       /* ncols + ntext */
  double *buf;    /* ncols * CHUNK, column-major */
  char **tbuf;    /* ntext * CHUNK */
  char path[512]; /* for messages: the file name */
};

static int nc_fail(coning_err *err, const char *what, int st, const char *name)
{
  return coning_errf(err, CONING_EIO, "netCDF %s for %s: %s", what, name,
                     nc_strerror(st));
}

/* A netCDF name from a column name: netCDF-4 takes almost anything but '/'
 * and a leading character that is not a letter, digit or '_'. */
static void nc_name(const char *in, char *out, size_t len)
{
  snprintf(out, len, "%s%s",
           (in[0] == '_' || isalnum((unsigned char)in[0])) ? "" : "_", in);
  for (char *p = out; *p; p++)
    if (*p == '/') *p = '_';
}

int coning__nc_open(coning_outdir *o, const char *csvname, size_t ncols,
                    size_t ntext, char *const name[], char *const unit[],
                    char *const doc[], coning__nc **out, coning_err *err)
{
  *out = NULL;
  char fn[512];
  const char *dot = strrchr(csvname, '.');
  snprintf(fn, sizeof fn, "%.*s.nc",
           (int)(dot ? (size_t)(dot - csvname) : strlen(csvname)), csvname);
  coning__nc *nc = calloc(1, sizeof *nc);
  if (!nc) return coning_errf(err, CONING_ENOMEM, "out of memory");
  snprintf(nc->path, sizeof nc->path, "%s", fn);
  nc->ncols = ncols, nc->ntext = ntext, nc->ncid = -1;
  nc->var = calloc(ncols + ntext + 1, sizeof *nc->var);
  nc->buf = malloc((ncols ? ncols : 1) * CHUNK * sizeof *nc->buf);
  nc->tbuf = calloc((ntext ? ntext : 1) * CHUNK, sizeof *nc->tbuf);
  if (!nc->var || !nc->buf || !nc->tbuf) {
    coning__nc_discard(nc);
    return coning_errf(err, CONING_ENOMEM, "out of memory");
  }
  int rc = coning_outfile_open(o, fn, &nc->file, err);
  if (rc) {
    coning__nc_discard(nc);
    return rc;
  }
  coning_outfile_close_stream(nc->file); /* netCDF writes it by name */
  int st = nc_create(coning_outfile_tmpname(nc->file), NC_NETCDF4 | NC_CLOBBER,
                     &nc->ncid);
  if (st) {
    nc->ncid = -1;
    rc = nc_fail(err, "create", st, fn);
    coning__nc_discard(nc);
    return rc;
  }
  nc_set_fill(nc->ncid, NC_NOFILL, NULL);
  const int timeseries =
      ncols > 0 && !strcmp(name[0], "t") && !strcmp(unit[0], "s");
  const char *dname = timeseries ? "t" : "row";
  st = nc_def_dim(nc->ncid, dname, NC_UNLIMITED, &nc->dim);
  const char *conv = "CF-1.8";
  char src[96];
  snprintf(src, sizeof src, "coning %s", coning_version());
  if (!st)
    st =
        nc_put_att_text(nc->ncid, NC_GLOBAL, "Conventions", strlen(conv), conv);
  if (!st)
    st = nc_put_att_text(nc->ncid, NC_GLOBAL, "source", strlen(src), src);
  if (!st)
    st = nc_put_att_text(nc->ncid, NC_GLOBAL, "coning_csv", strlen(csvname),
                         csvname);
  const size_t chunk = CHUNK;
  for (size_t i = 0; !st && i < ncols + ntext; i++) {
    char vn[256];
    const int text = i >= ncols;
    nc_name(name[i], vn, sizeof vn);
    /* a name twice (never in our tables, but a column name is data):
     * the later one gets its column number */
    int dummy;
    if (nc_inq_varid(nc->ncid, vn, &dummy) == NC_NOERR ||
        (!(timeseries && i == 0) && !strcmp(vn, dname)))
      snprintf(vn + strlen(vn), sizeof vn - strlen(vn), "_%zu", i);
    st = nc_def_var(nc->ncid, vn, text ? NC_STRING : NC_DOUBLE, 1, &nc->dim,
                    &nc->var[i]);
    if (!st) st = nc_def_var_chunking(nc->ncid, nc->var[i], NC_CHUNKED, &chunk);
    const char *ln = doc[i] && doc[i][0] ? doc[i] : name[i];
    if (!st)
      st = nc_put_att_text(nc->ncid, nc->var[i], "long_name", strlen(ln), ln);
    if (!st && !text) {
      /* CF: "1" for a dimensionless number */
      st = nc_put_att_text(nc->ncid, nc->var[i], "units", strlen(unit[i]),
                           unit[i]);
      const double fill = NAN;
      if (!st)
        st = nc_put_att_double(nc->ncid, nc->var[i], "_FillValue", NC_DOUBLE, 1,
                               &fill);
    }
    if (!st && timeseries && i == 0) {
      st = nc_put_att_text(nc->ncid, nc->var[i], "standard_name", 4, "time");
      if (!st) st = nc_put_att_text(nc->ncid, nc->var[i], "axis", 1, "T");
    }
  }
  if (!st) st = nc_enddef(nc->ncid);
  if (st) {
    rc = nc_fail(err, "define", st, fn);
    coning__nc_discard(nc);
    return rc;
  }
  *out = nc;
  return CONING_OK;
}

static int flush_rows(coning__nc *nc, coning_err *err)
{
  if (!nc->nbuf) return CONING_OK;
  const size_t start = nc->nrows, count = nc->nbuf;
  int st = NC_NOERR;
  for (size_t i = 0; !st && i < nc->ncols; i++)
    st = nc_put_vara_double(nc->ncid, nc->var[i], &start, &count,
                            nc->buf + i * CHUNK);
  for (size_t j = 0; !st && j < nc->ntext; j++)
    st = nc_put_vara_string(nc->ncid, nc->var[nc->ncols + j], &start, &count,
                            (const char **)(nc->tbuf + j * CHUNK));
  for (size_t j = 0; j < nc->ntext * CHUNK; j++) {
    free(nc->tbuf[j]);
    nc->tbuf[j] = NULL;
  }
  nc->nrows += nc->nbuf;
  nc->nbuf = 0;
  return st ? nc_fail(err, "write", st, nc->path) : CONING_OK;
}

int coning__nc_row(coning__nc *nc, const double v[], const char *const text[],
                   coning_err *err)
{
  for (size_t i = 0; i < nc->ncols; i++)
    nc->buf[i * CHUNK + nc->nbuf] = v[i];
  for (size_t j = 0; j < nc->ntext; j++) {
    char *t = strdup(text && text[j] ? text[j] : "");
    if (!t) return coning_errf(err, CONING_ENOMEM, "out of memory");
    nc->tbuf[j * CHUNK + nc->nbuf] = t;
  }
  if (++nc->nbuf == CHUNK) return flush_rows(nc, err);
  return CONING_OK;
}

int coning__nc_commit(coning__nc *nc, coning_err *err)
{
  int rc = flush_rows(nc, err);
  int st = nc_close(nc->ncid);
  nc->ncid = -1;
  if (!rc && st) rc = nc_fail(err, "close", st, nc->path);
  if (!rc) {
    rc = coning_outfile_commit(nc->file, err);
    nc->file = NULL;
  }
  coning__nc_discard(nc);
  return rc;
}

void coning__nc_discard(coning__nc *nc)
{
  if (!nc) return;
  if (nc->ncid >= 0) nc_abort(nc->ncid);
  if (nc->file) coning_outfile_discard(nc->file);
  if (nc->tbuf)
    for (size_t j = 0; j < (nc->ntext ? nc->ntext : 1) * CHUNK; j++)
      free(nc->tbuf[j]);
  free(nc->tbuf);
  free(nc->buf);
  free(nc->var);
  free(nc);
}
