/* src/models/projectile/twist.c -- spin from the rifling twist and its decay
 * (McCoy, Modern Exterior Ballistics ch. 10; STANAG 4355 writes the spin
 * equation p-dot = pi rho d^4 p v C_spin/(8 I_x), i.e. C_spin = C_lp per
 * p d/V). docs/projectile.md section 9. */
#include <math.h>
#include "coning/ballistics.h"

double coning_twist_spin_cal(double V, double n_cal, double d_bore)
{
  /* the shell advances n d_bore per turn: p = 2 pi (V / (n d_bore)) */
  return 2.0 * M_PI * V / (n_cal * d_bore);
}

double coning_twist_spin_len(double V, double L)
{
  return 2.0 * M_PI * V / L;
}

double coning_spin_decay_rate(const coning_bal_body *b, double rho, double V,
                              double C_lp)
{
  /* I_x p-dot = q S d (p d/V) C_lp with q = rho V^2/2 */
  return rho * b->S * b->d * b->d * V * C_lp / (2.0 * b->I_x);
}
