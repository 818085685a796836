/* analysis.c: what every analysis shares beyond the contract of
 * coning/analysis.h: the integrator options from the common run settings. */
#include "coning/analysis.h"

void coning_run_settings_opts(const coning_run_settings *s,
                              coning_integ_opts *o)
{
  coning_integ_opts_default(o);
  const char *name = coning_integ_method_name(s->method);
  if (name) o->method = name;
  o->rtol = s->rtol;
  o->atol = s->atol;
  o->h0 = s->h0;
  o->hmax = s->hmax;
  o->hmin = s->hmin;
  o->t0 = 0.0;
  o->t_end = s->t_end;
  o->dt_out = s->dt_out;
}
