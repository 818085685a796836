/* tests/flex_deck.h -- the seed 002 Table 1 vehicle as deck text, and a case
 * built from it, shared by the flexible_dualspin tests. */
#ifndef CONING_TEST_FLEX_DECK_H
#define CONING_TEST_FLEX_DECK_H
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include "coning/analysis.h"
#include "coning/run.h"
#include "coning/flex.h"

/* Table 1: the rigid vehicle and the despin control, without the damper */
#define FLEX_T1_HEAD                                                           \
  "model: flexible_dualspin\n"                                                 \
  "parameters:\n"                                                              \
  "  Mtot: \"53.7 slug\"\n"                                                    \
  "  I11: \"1800 slug ft^2\"\n"                                                \
  "  I22: \"1800 slug ft^2\"\n"                                                \
  "  I33: \"760 slug ft^2\"\n"                                                 \
  "  Gr: \"360 slug ft^2\"\n"                                                  \
  "  Omega: \"6.283185307179586 rad/s\"\n"                                     \
  "  K_c: \"1.5 ft lbf\"\n"                                                    \
  "  omega_p: \"2.5 rad/s\"\n"                                                 \
  "  delta_p: 0.35\n"                                                          \
  "  omega_z: \"0.14 rad/s\"\n"                                                \
  "  delta_z: 1.06\n"
/* Table 1's nutation damper */
#define FLEX_T1_DAMPER                                                         \
  "  m_d: \"0.1 slug\"\n  omega_d: \"1.26 rad/s\"\n"                           \
  "  zeta_d: 0.1\n  b_d: \"13.5 ft\"\n"

/* A case from FLEX_T1_HEAD followed by the printf-formatted rest (more
 * parameters, analysis, run). The deck is kept in c->deck: free it with
 * flex_case_close(). */
__attribute__((unused, format(printf, 5, 6))) static int
flex_case(coning_case *c, const coning_units *u, const char *name,
          coning_err *err, const char *fmt, ...)
{
  char text[4096];
  int n = snprintf(text, sizeof text, "%s", FLEX_T1_HEAD);
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(text + n, sizeof text - (size_t)n, fmt, ap);
  va_end(ap);
  coning_deck *d = NULL;
  int rc = coning_deck_parse(&d, name, text, strlen(text), err);
  if (rc) return rc;
  rc = coning_case_setup(c, d, u, err);
  if (rc) coning_deck_free(d);
  return rc;
}

__attribute__((unused)) static void flex_case_close(coning_case *c)
{
  coning_deck *d = (coning_deck *)c->deck;
  coning_case_release(c);
  coning_deck_free(d);
}
/* The analyses' entry points on derived p alone: the system (the model's
 * workspace) is assembled for each call. */
__attribute__((unused)) static int tflex_modes(const coning_flex_params *p,
                                               coning_flex_mode *m, size_t *nm,
                                               size_t *nz, double *mr,
                                               coning_err *err)
{
  coning_flex_sys *sy = coning_flex_sys_alloc(p, err);
  if (!sy) return err->code;
  int rc = coning_flex_modes(p, sy, m, nm, nz, mr, err);
  coning_flex_sys_free(sy);
  return rc;
}

__attribute__((unused)) static int tflex_unbalance(const coning_flex_params *p,
                                                   double *yre, double *yim,
                                                   coning_err *err)
{
  coning_flex_sys *sy = coning_flex_sys_alloc(p, err);
  if (!sy) return err->code;
  int rc = coning_flex_unbalance_response(p, sy, yre, yim, err);
  coning_flex_sys_free(sy);
  return rc;
}

__attribute__((unused)) static int tflex_sampled(const coning_flex_params *p,
                                                 double dt, double *max_re,
                                                 size_t *nunit, coning_err *err)
{
  coning_flex_sys *sy = coning_flex_sys_alloc(p, err);
  if (!sy) return err->code;
  int rc = coning_flex_sampled_stability(p, sy, dt, max_re, nunit, err);
  coning_flex_sys_free(sy);
  return rc;
}
#endif
