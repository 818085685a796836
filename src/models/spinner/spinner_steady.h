/* spinner_steady.h -- private to src/models/spinner/: the steady motion for
 * linear_stability (spinner_steady.c, spinner_steady_gg.c). */
#ifndef CONING_SPINNER_STEADY_H
#define CONING_SPINNER_STEADY_H

#include "spinner_impl.h"

/* The model's steady hook (coning_model.steady). */
int coning_spinner_steady(const void *p, void *ws, coning_steady *s,
                          coning_err *err);
/* Under the gravity gradient: the orbiting-frame chart. */
int coning_spinner_steady_gg(const coning_spinner_params *p,
                             coning_spinner_ws *w, coning_steady *s,
                             coning_err *err);
/* Rotor i's steady relative rate and its speed loop's two states (z may be
 * NULL); an input error naming the rotor when it has none. */
int coning_spinner_rotor_rate(const coning_spinner_params *p, size_t i,
                              double *Om, double z[2], coning_err *err);

#endif
