/* src/analysis/registry.c -- the only list of analyses. */
#include <string.h>
#include "coning/analysis.h"

extern const coning_analysis coning_analysis_simulate;
/* seed 000 stability (issue 3): interface_theory, cone_sweep, cr_map, sweep */
extern const coning_analysis coning_analysis_sweep;      /* 3b, generic */
extern const coning_analysis coning_analysis_cone_sweep; /* 3b, 000 Fig. 7 */
extern const coning_analysis coning_analysis_interface_theory; /* 3 */
extern const coning_analysis coning_analysis_cr_map; /* 3, Figs. 8-10 */
/* seed 001 (issue 4) analyses: add externs here */
extern const coning_analysis coning_analysis_resonance; /* 001 Eqs. 27-30 */
extern const coning_analysis coning_analysis_despin;    /* 001 Sec. VI */
extern const coning_analysis
    coning_analysis_near_resonance; /* 001 Eqs. 35-44 (4b) */
/* seed 002 (issue 5) analyses: add externs here */
extern const coning_analysis
    coning_analysis_flex_simplified; /* 002 Eqs. 20-24 */
extern const coning_analysis
    coning_analysis_appendage_modes; /* 002 appendage data */
extern const coning_analysis coning_analysis_flex_stability; /* 5 */
extern const coning_analysis coning_analysis_flex_response;  /* 5 */
/* seed 003 (issue 6) analyses: add externs here */
extern const coning_analysis coning_analysis_coning_rates;      /* 6a */
extern const coning_analysis coning_analysis_pam_slag;          /* 6a */
extern const coning_analysis coning_analysis_missile_stability; /* 6b */
extern const coning_analysis coning_analysis_roll_resonance;    /* 6b */
/* spinning projectiles (McCoy, Modern Exterior Ballistics ch. 9-10) */
extern const coning_analysis coning_analysis_trajectory;
extern const coning_analysis coning_analysis_projectile_stability;

static const coning_analysis *const analyses[] = {
    &coning_analysis_simulate,
    /* issue 3 */
    &coning_analysis_sweep,            /* 3b */
    &coning_analysis_cone_sweep,       /* 3b */
    &coning_analysis_interface_theory, /* 3 */
    &coning_analysis_cr_map,           /* 3 */
    /* issue 4 */
    &coning_analysis_resonance, &coning_analysis_despin,
    &coning_analysis_near_resonance, /* 4b */
    /* issue 5 */
    &coning_analysis_flex_simplified, &coning_analysis_flex_stability, /* 5 */
    &coning_analysis_flex_response,                                    /* 5 */
    &coning_analysis_appendage_modes, /* 002 appendage data */
    /* issue 6 */
    &coning_analysis_coning_rates,      /* 6a */
    &coning_analysis_pam_slag,          /* 6a */
    &coning_analysis_missile_stability, /* 6b */
    &coning_analysis_roll_resonance,    /* 6b */
    /* projectiles */
    &coning_analysis_projectile_stability, &coning_analysis_trajectory, NULL};

const coning_analysis *const *coning_analyses(void)
{
  return analyses;
}

const coning_analysis *coning_analysis_find(const char *name)
{
  for (size_t i = 0; analyses[i]; i++)
    if (strcmp(analyses[i]->name, name) == 0) return analyses[i];
  return NULL;
}
