/* src/analysis/derive.c -- the case's derived quantities as its results,
 * with no integration: what derive() computed from the deck (the roots of
 * seed 002's cubic Eq. 22, seed 003's Eq. 19 exponents, ...). The cheapest
 * case a sweep or a design analysis (coning/design.h) can run when the
 * quantity it studies is a closed form of the parameters. */
#include <math.h>
#include "coning/analysis.h"

static int run(coning_job *job, coning_err *err)
{
  (void)err;
  const coning_case *c = job->c;
  for (size_t i = 0; i < c->model->nderived; i++) {
    const coning_quantity *q = &c->model->derived[i];
    const double v = *(const double *)((const char *)c->p + q->offset);
    /* SI, as the summary's derived_SI section has them */
    coning_summary_result(job->summary, q->name, v, q->unit, q->doc);
  }
  return CONING_OK;
}

const coning_analysis coning_analysis_derive = {
    .name = "derive",
    .cite = "generic (issue 17)",
    .doc = "the model's derived quantities as results (no integration): "
           "for sweeps and design studies of closed forms",
    .settings = NULL,
    .nsettings = 0,
    .settings_size = 0,
    .models = NULL,
    .check = NULL,
    .run = run,
};
