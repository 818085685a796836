/* coning/table.h -- columns of numbers against one strictly increasing
 * abscissa (aerodynamic coefficients against Mach number, air density and
 * speed of sound against altitude): read from CSV, interpolated with GSL.
 *
 * A table file is plain CSV. Lines whose first non-blank character is '#'
 * are comments (sources, conventions); blank lines are skipped; the first
 * other line names the columns; every further line is one row of numbers,
 * as many as there are names. Column 0 is the abscissa and must increase
 * strictly. Every message names file:line:col.
 *
 * Interpolation (GSL gsl_interp): Steffen (1990), the default, is monotone
 * between knots (no overshoot at a transonic drag rise), has a continuous
 * first derivative and is local; Akima is local too but may overshoot a
 * sharp knee slightly; linear reproduces codes that interpolate linearly.
 * Fewer rows than a method needs (Steffen 3, Akima 5) fall back to linear
 * for 2 rows and to the constant for 1. The interpolant is read-only after
 * coning_interp_alloc (no accelerator: a bisection over at most
 * CONING_TABLE_MAX_ROWS knots), so one object may serve several threads.
 *
 * Thread safety: a table is read-only after it is built and may serve any
 * number of threads. */
#ifndef CONING_TABLE_H
#define CONING_TABLE_H

#include <stddef.h>
#include "coning/err.h"

#ifdef __cplusplus
extern "C" {
#endif

enum {
  CONING_TABLE_MAX_ROWS = 512,
  CONING_TABLE_MAX_COLS = 16,
  CONING_TABLE_NAME = 32 /* column-name capacity, with the NUL */
};

/* A table as read: plain data (no owned memory), about 70 kB; allocate it
 * rather than putting it on a thread's stack. */
typedef struct {
  char file[512]; /* where it was read from, for messages */
  size_t nrows, ncols;
  char name[CONING_TABLE_MAX_COLS][CONING_TABLE_NAME];
  int name_col[CONING_TABLE_MAX_COLS]; /* column (1-based) of each name */
  int header_line;
  int line[CONING_TABLE_MAX_ROWS]; /* source line of each row */
  double v[CONING_TABLE_MAX_COLS][CONING_TABLE_MAX_ROWS]; /* v[col][row] */
} coning_table;

/* Read a CSV file. CONING_EINPUT with file:line:col for malformed input
 * (non-number, wrong number of fields, abscissa not strictly increasing,
 * too many rows or columns, duplicate column name, no rows). */
int coning_table_read(coning_table *t, const char *path, coning_err *err);
/* The same from text in memory; `name` stands for the file in messages. */
int coning_table_parse(coning_table *t, const char *name, const char *text,
                       coning_err *err);
/* Index of the column called `name`, or -1. */
int coning_table_find(const coning_table *t, const char *name);

/* ---- interpolation ------------------------------------------------------ */
enum { CONING_INTERP_STEFFEN = 0, CONING_INTERP_AKIMA, CONING_INTERP_LINEAR };
#define CONING_INTERP_CHOICES "steffen|akima|linear"

typedef struct coning_interp coning_interp;

/* ncols columns y[j][0..n-1] against x[0..n-1] (strictly increasing, n >=
 * 1). The data are copied. NULL with err set on bad input or no memory. */
coning_interp *coning_interp_alloc(size_t n, const double x[], size_t ncols,
                                   const double *const y[], int kind,
                                   coning_err *err);
void coning_interp_free(coning_interp *w); /* accepts NULL */
/* Every column at x into out[0..ncols-1]. x must lie in [x[0], x[n-1]]:
 * the caller decides what lies outside (refuse or hold); outside, out is
 * NAN. Pure: no state changes. */
void coning_interp_eval(const coning_interp *w, double x, double out[]);
/* The GSL type actually used ("steffen", "linear", "constant"). */
const char *coning_interp_used(const coning_interp *w);
size_t coning_interp_ncols(const coning_interp *w);

#ifdef __cplusplus
}
#endif
#endif
