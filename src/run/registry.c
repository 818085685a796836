/* src/run/registry.c -- the only list of analyses (they live in
 * src/analysis/, a folder per family; the sweep is src/run/sweep.c). */
#include <string.h>
#include "coning/run.h"

/* the generic ones: any model, any deck */
extern const coning_analysis coning_analysis_simulate;
extern const coning_analysis coning_analysis_sweep;
extern const coning_analysis coning_analysis_linear_stability;
/* design and uncertainty on any analysis (issue 17, src/run/design*.c) */
extern const coning_analysis coning_analysis_derive;
extern const coning_analysis coning_analysis_solve;
extern const coning_analysis coning_analysis_sensitivity;
extern const coning_analysis coning_analysis_statistics;
/* seed 000: Fig. 7; Eqs. 13-21; Figs. 8-10 */
extern const coning_analysis coning_analysis_cone_sweep;
extern const coning_analysis coning_analysis_interface_theory;
extern const coning_analysis coning_analysis_cr_map;
/* seed 001: Eqs. 27-30; Sec. VI; Eqs. 35-44 */
extern const coning_analysis coning_analysis_resonance;
extern const coning_analysis coning_analysis_despin;
extern const coning_analysis coning_analysis_near_resonance;
/* seed 002: Eqs. 20-24; Eqs. 5-7; Eqs. 6-14; Figs. 3-5 and Table 4 */
extern const coning_analysis coning_analysis_flex_simplified;
extern const coning_analysis coning_analysis_appendage_modes;
extern const coning_analysis coning_analysis_flex_stability;
extern const coning_analysis coning_analysis_flex_response;
/* seed 003: Eqs. 17-21; Eqs. 30-31; Eqs. 32-48; Eqs. 49-50 */
extern const coning_analysis coning_analysis_coning_rates;
extern const coning_analysis coning_analysis_pam_slag;
extern const coning_analysis coning_analysis_missile_stability;
extern const coning_analysis coning_analysis_roll_resonance;
/* projectiles: McCoy, Modern Exterior Ballistics ch. 10; ch. 9-10 */
extern const coning_analysis coning_analysis_projectile_stability;
extern const coning_analysis coning_analysis_trajectory;

static const coning_analysis *const analyses[] = {
    &coning_analysis_simulate,
    &coning_analysis_sweep,
    &coning_analysis_linear_stability,
    &coning_analysis_derive,
    &coning_analysis_solve,
    &coning_analysis_sensitivity,
    &coning_analysis_statistics,
    &coning_analysis_cone_sweep,
    &coning_analysis_interface_theory,
    &coning_analysis_cr_map,
    &coning_analysis_resonance,
    &coning_analysis_despin,
    &coning_analysis_near_resonance,
    &coning_analysis_flex_simplified,
    &coning_analysis_flex_stability,
    &coning_analysis_flex_response,
    &coning_analysis_appendage_modes,
    &coning_analysis_coning_rates,
    &coning_analysis_pam_slag,
    &coning_analysis_missile_stability,
    &coning_analysis_roll_resonance,
    &coning_analysis_projectile_stability,
    &coning_analysis_trajectory,
    NULL, /* the comma keeps clang-format to one entry per line */
};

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
