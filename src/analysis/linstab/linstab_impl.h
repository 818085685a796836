/* src/analysis/linstab/linstab_impl.h -- the parameter studies of
 * linear_stability (linstab_study.c): a swept deck value, the case's
 * parameters as bound from the deck before derive(), and one evaluation at
 * changed values. Not installed. */
#ifndef CONING_LINSTAB_IMPL_H
#define CONING_LINSTAB_IMPL_H

#include <stddef.h>
#include "coning/analysis.h"
#include "coning/linstab.h"

/* A swept value: a real parameter or initial condition, or one element of
 * a vector one ("initial.rotor_spin[0]"). */
typedef struct {
  const coning_param *par;
  size_t elem; /* vector element (0 for a real) */
  /* inside records ("parameters.rotors[0].spin"): the record rows from the
   * outermost and the record index at each level; par is the field */
  const coning_param *rec[3];
  size_t rec_i[3], nrec;
  char path[96];  /* as written in the deck */
  char label[96]; /* "rotor_spin[0] (rad/s)" */
} coning_linstab_ref;

/* Resolve "parameters.KEY", "initial.KEY", "KEY" (parameters, then
 * initial), with "[i]" for a vector element, and fields of records
 * ("parameters.dampers[1].c", "parameters.rotors[0].motor.kp": the kind
 * the deck's record has). CONING_EINPUT with the key run.<what> (the
 * setting) when it is not a real value of the model. */
int coning_linstab_ref_find(const coning_model *m, const coning_deck *d,
                            const char *path, const char *what,
                            coning_linstab_ref *r, coning_err *err);

/* The case's parameters as the deck binds them, before derive() (so that
 * a copy with a value changed derives as a deck with that value would). */
void *coning_linstab_bound(const coning_case *c, coning_err *err);

/* Evaluate w at the bound parameters with nv swept values set (refs[k] =
 * vals[k], SI): a copy of bound, range-checked, derived (files through a
 * store of its own), then coning_linstab_eval. *res as there; q (params
 * size) is the caller's scratch for the copy. */
int coning_linstab_at(coning_linstab *w, const coning_case *c,
                      const void *bound, void *q,
                      const coning_linstab_ref *refs, const double *vals,
                      size_t nv, const coning_linstab_result **res,
                      coning_err *err);

#endif
