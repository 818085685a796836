/* design_impl.h -- what the three design analyses (design_solve.c,
 * design_sens.c, design_stats.c) share (design.c): their section's keys,
 * the unknowns (deck paths with their value in the deck) and the results
 * they read, and the evaluator that runs deck cases on the sweep engine's
 * case runner (coning_case_template, coning_sweep_run_deck, in parallel on
 * coning_sweep_map). */
#ifndef CONING_DESIGN_IMPL_H
#define CONING_DESIGN_IMPL_H

#include <stddef.h>
#include "coning/analysis.h"
#include "coning/deck.h"
#include "coning/design.h"
#include "coning/model.h"
#include "coning/sweep.h"

typedef struct {
  char path[200]; /* parameters.c, initial.cone, run.T */
  const coning_param *q;
  const coning_node *at; /* its key in the design section (messages) */
  double x0;             /* its value in the deck, SI */
  double lo, hi;         /* solve: bounds, SI */
  int log;               /* solve: search in ln x */
  int field;             /* a field of a record (rotors[0].C) */
} dvar;

typedef struct {
  char name[128];
  const coning_node *at; /* where the design section names it */
  char unit[64];         /* as the case's summary reports it */
  int known;             /* unit read (after the first good case) */
} dres;

typedef struct {
  const coning_job *job; /* NULL in check() */
  const coning_deck *deck;
  const coning_units *units;
  const char *section; /* "solve", "sensitivity", "statistics" */
  char analysis[64];   /* per-case analysis */
  int threads;
  coning_deck *tmpl;
  dvar *v;
  size_t nv;
  dres *r;
  size_t nr;
  size_t nruns; /* model runs so far */
} design;

/* An error about key at node n: "file:line:col: key: message" with the
 * fields set (n NULL: the section). Returns code. */
int design_err(const design *D, coning_err *err, const coning_node *n, int code,
               const char *key, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 6, 7)))
#endif
    ;

/* Check the section's keys (keys: NULL-terminated), read `analysis:`,
 * `run:` and `threads:`, build the case template. */
int design_open(design *D, const coning_case *c, const coning_job *job,
                const char *section, const char *const *keys, coning_err *err);
void design_close(design *D);

/* Add unknown `path` (node at: its key or item) and read its value in the
 * deck (x0, SI): a real-valued parameter, initial condition or run
 * setting of the per-case analysis. */
int design_add_var(design *D, const char *path, const coning_node *at,
                   coning_err *err);
int design_add_result(design *D, const char *name, const coning_node *at,
                      coning_err *err);
/* Read a number with unit (unit: SI unit it converts to). */
int design_number(const design *D, const coning_node *n, const char *key,
                  const char *unit, double *v, coning_err *err);

/* Run npts cases: case j sets every unknown i to x[j * nv + i] (SI) and
 * gives results y[j * nr + m] (the results' own units). status[j] is each
 * case's code (err_j[j] its error, may be NULL). A result a case does not
 * report, or reports as text, is an input error naming it (returned). */
int design_eval(design *D, size_t npts, const double *x, double *y, int *status,
                coning_err *err_j, coning_err *err);

/* Its results' names, for messages ("a, b, c"). */
const char *design_result_names(const coning_summary *s, char *buf, size_t len);

#endif
