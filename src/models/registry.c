/* src/models/registry.c -- the only list of models. A new model is one file,
 * one line here and one test. */
#include <string.h>
#include "coning/model.h"

extern const coning_model coning_model_gyrostat;     /* foundation */
extern const coning_model coning_model_aec_bearing;  /* 000 Eqs. 11-12 */
extern const coning_model coning_model_aec_spinning; /* 000 Eqs. 4a-4b */
/* seed 001 (despin) models: add externs here */
extern const coning_model coning_model_despin_exact;       /* 001 Eqs. 1-17 */
extern const coning_model coning_model_despin_body;        /* 001 Eqs. 1-5 */
extern const coning_model coning_model_despin_first_order; /* 001 Eqs. 20-21 */
extern const coning_model coning_model_despin_normal;      /* 001 Eq. 26 */
extern const coning_model coning_model_despin_averaged;    /* 001 Eq. 32 (4b) */
/* seed 002 (flexible) models: add externs here */
extern const coning_model
    coning_model_flex_appendage_simplified; /* 002 Eqs. 15-22 */
extern const coning_model
    coning_model_flex_appendage; /* 002 Eq. 7, fixed base */
extern const coning_model
    coning_model_flexible_dualspin; /* 002 Eqs. 6-14 (5) */
/* seed 003 (coning) models: add externs here */
extern const coning_model coning_model_missile_linear; /* 003 Eqs. 32-48 (6b) */
extern const coning_model coning_model_missile_roll;   /* 003 Eqs. 49-50 (6b) */
extern const coning_model
    coning_model_missile_6dof; /* 003 nonlinear check (6b) */
extern const coning_model coning_model_coning_moments; /* 003 Eqs. 9-21 (6a) */
extern const coning_model coning_model_precession_damper; /* 003 Eq. 22 (6a) */
extern const coning_model coning_model_jet_damping; /* 003 Eqs. 23-29 (6a) */
extern const coning_model coning_model_pam_slag;    /* 003 Eqs. 30-31 (6a) */
/* spinning projectiles (McCoy, Modern Exterior Ballistics ch. 9-10) */
extern const coning_model coning_model_projectile_linear; /* ch. 10 */
extern const coning_model coning_model_projectile_6dof;   /* ch. 9 */

static const coning_model *const models[] = {
    &coning_model_gyrostat, &coning_model_aec_bearing,
    &coning_model_aec_spinning,
    /* seed 001 */
    &coning_model_despin_exact, &coning_model_despin_body,
    &coning_model_despin_first_order, &coning_model_despin_normal,
    &coning_model_despin_averaged, /* 4b */
    /* seed 002 */
    &coning_model_flex_appendage_simplified, &coning_model_flex_appendage,
    &coning_model_flexible_dualspin, /* 5 */
    /* seed 003 */
    &coning_model_missile_linear,    /* 6b */
    &coning_model_missile_roll,      /* 6b */
    &coning_model_missile_6dof,      /* 6b */
    &coning_model_coning_moments,    /* 6a */
    &coning_model_precession_damper, /* 6a */
    &coning_model_jet_damping,       /* 6a */
    &coning_model_pam_slag,          /* 6a */
    /* projectiles */
    &coning_model_projectile_linear, &coning_model_projectile_6dof, NULL};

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
