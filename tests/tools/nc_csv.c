/* tests/tools/nc_csv.c -- print a netCDF file's variables as CSV through
 * the netCDF C API, for the suite to compare with the CSV the run wrote
 * (tests/cli/lib/outputs_check.py). Every variable whose size is the
 * largest (the row, time or case count, or the grid's cases) is a column,
 * flattened in C order; numbers exact (%.17g, nan, inf, -inf), strings
 * quoted. A 1-D coordinate variable of a grid is printed after a blank
 * line as "name=v1;v2;...". Also prints each variable's units and
 * long_name as "#attr name units=... long_name=...". */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <netcdf.h>

#define CHECK(x)                                                               \
  do {                                                                         \
    int st_ = (x);                                                             \
    if (st_) {                                                                 \
      fprintf(stderr, "nc_csv: %s: %s\n", #x, nc_strerror(st_));               \
      return 1;                                                                \
    }                                                                          \
  } while (0)

static void num(double v)
{
  if (isnan(v))
    fputs("nan", stdout);
  else if (isinf(v))
    fputs(v > 0 ? "inf" : "-inf", stdout);
  else
    printf("%.17g", v);
}

static void text_att(int id, int v, const char *name)
{
  size_t n = 0;
  if (nc_inq_attlen(id, v, name, &n)) return;
  char *b = calloc(n + 1, 1);
  if (b && !nc_get_att_text(id, v, name, b)) printf(" %s=%s", name, b);
  free(b);
}

int main(int argc, char **argv)
{
  if (argc != 2) {
    fprintf(stderr, "usage: nc_csv FILE.nc\n");
    return 2;
  }
  int id, nv;
  CHECK(nc_open(argv[1], NC_NOWRITE, &id));
  CHECK(nc_inq_nvars(id, &nv));
  size_t *len = calloc((size_t)nv + 1, sizeof *len), maxlen = 0;
  nc_type *type = calloc((size_t)nv + 1, sizeof *type);
  int *ndims = calloc((size_t)nv + 1, sizeof *ndims);
  char(*name)[NC_MAX_NAME + 1] = calloc((size_t)nv + 1, sizeof *name);
  for (int v = 0; v < nv; v++) {
    int dims[NC_MAX_VAR_DIMS];
    CHECK(nc_inq_var(id, v, name[v], &type[v], &ndims[v], dims, NULL));
    len[v] = 1;
    for (int d = 0; d < ndims[v]; d++) {
      size_t n;
      CHECK(nc_inq_dimlen(id, dims[d], &n));
      len[v] *= n;
    }
    if (len[v] > maxlen) maxlen = len[v];
    printf("#attr %s", name[v]);
    text_att(id, v, "units");
    text_att(id, v, "long_name");
    putchar('\n');
  }
  /* the columns, read whole */
  double **dv = calloc((size_t)nv + 1, sizeof *dv);
  char ***sv = calloc((size_t)nv + 1, sizeof *sv);
  int first = 1;
  for (int v = 0; v < nv; v++) {
    if (len[v] != maxlen) continue;
    printf("%s%s", first ? "" : ",", name[v]);
    first = 0;
    if (type[v] == NC_STRING) {
      sv[v] = calloc(maxlen + 1, sizeof **sv);
      if (maxlen) CHECK(nc_get_var_string(id, v, sv[v]));
    } else {
      dv[v] = calloc(maxlen + 1, sizeof **dv);
      if (maxlen) CHECK(nc_get_var_double(id, v, dv[v]));
    }
  }
  putchar('\n');
  for (size_t k = 0; k < maxlen; k++) {
    first = 1;
    for (int v = 0; v < nv; v++) {
      if (len[v] != maxlen) continue;
      if (!first) putchar(',');
      first = 0;
      if (sv[v]) {
        putchar('"');
        for (const char *s = sv[v][k] ? sv[v][k] : ""; *s; s++) {
          if (*s == '"') putchar('"');
          putchar(*s);
        }
        putchar('"');
      } else {
        num(dv[v][k]);
      }
    }
    putchar('\n');
  }
  /* coordinates of a grid (shorter than the case count) */
  for (int v = 0; v < nv; v++) {
    if (len[v] == maxlen || ndims[v] != 1) continue;
    printf("\n%s=", name[v]);
    if (type[v] == NC_STRING) {
      char **s = calloc(len[v] + 1, sizeof *s);
      CHECK(nc_get_var_string(id, v, s));
      for (size_t k = 0; k < len[v]; k++)
        printf("%s%s", k ? ";" : "", s[k]);
      nc_free_string(len[v], s);
      free(s);
    } else {
      double *d = calloc(len[v] + 1, sizeof *d);
      CHECK(nc_get_var_double(id, v, d));
      for (size_t k = 0; k < len[v]; k++) {
        if (k) putchar(';');
        num(d[k]);
      }
      free(d);
    }
  }
  putchar('\n');
  for (int v = 0; v < nv; v++) {
    if (sv[v]) nc_free_string(maxlen, sv[v]);
    free(sv[v]);
    free(dv[v]);
  }
  free(sv), free(dv), free(len), free(type), free(ndims), free(name);
  CHECK(nc_close(id));
  return 0;
}
