/* src/models/registry.c -- the only list of models. A new model is one file
 * (its stem the name it registers), one extern and one line here, and one
 * test (docs/dev/adding-a-model.md). */
#include <string.h>
#include "coning/model.h"

/* foundation: the exact reference (Euler, Hughes ch. 9) */
extern const coning_model coning_model_gyrostat;
/* a symmetric top with a sampled damper: docs/dev/adding-a-model.md */
extern const coning_model coning_model_symmetric_top;
/* seed 000: Eqs. 5-12, 22; Eqs. 4a-4b */
extern const coning_model coning_model_aec_bearing;
extern const coning_model coning_model_aec_spinning;
/* seed 001: Eqs. 1-17; 1-5; 18-21; 26; 32-33 */
extern const coning_model coning_model_despin_exact;
extern const coning_model coning_model_despin_body;
extern const coning_model coning_model_despin_first_order;
extern const coning_model coning_model_despin_normal;
extern const coning_model coning_model_despin_averaged;
/* seed 002: Eqs. 15-22; Eqs. 5, 7 (fixed base); Eqs. 6-14 */
extern const coning_model coning_model_flex_appendage_simplified;
extern const coning_model coning_model_flex_appendage;
extern const coning_model coning_model_flexible_dualspin;
/* seed 003: Eqs. 32-48; 49-50; the nonlinear check; 9-21; 22; 23-29;
 * 30-31 */
extern const coning_model coning_model_missile_linear;
extern const coning_model coning_model_missile_roll;
extern const coning_model coning_model_missile_6dof;
extern const coning_model coning_model_coning_moments;
extern const coning_model coning_model_precession_damper;
extern const coning_model coning_model_jet_damping;
extern const coning_model coning_model_pam_slag;
/* projectiles: McCoy, Modern Exterior Ballistics ch. 10 (linear with
 * drag); ch. 9 (vector 6-DOF, non-rolling) */
extern const coning_model coning_model_projectile_linear;
extern const coning_model coning_model_projectile_6dof;
/* any vehicle: Kane's equations (docs/spinner.md) */
extern const coning_model coning_model_spinner;

static const coning_model *const models[] = {
    &coning_model_gyrostat,           &coning_model_symmetric_top,
    &coning_model_aec_bearing,        &coning_model_aec_spinning,
    &coning_model_despin_exact,       &coning_model_despin_body,
    &coning_model_despin_first_order, &coning_model_despin_normal,
    &coning_model_despin_averaged,    &coning_model_flex_appendage_simplified,
    &coning_model_flex_appendage,     &coning_model_flexible_dualspin,
    &coning_model_missile_linear,     &coning_model_missile_roll,
    &coning_model_missile_6dof,       &coning_model_coning_moments,
    &coning_model_precession_damper,  &coning_model_jet_damping,
    &coning_model_pam_slag,           &coning_model_projectile_linear,
    &coning_model_projectile_6dof,    &coning_model_spinner,
    NULL};

const coning_model *const *coning_models(void)
{
  return models;
}

const coning_model *coning_model_find(const char *name)
{
  for (size_t i = 0; models[i]; i++)
    if (strcmp(models[i]->name, name) == 0) return models[i];
  return NULL;
}
