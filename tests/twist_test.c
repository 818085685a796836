/* twist_test.c -- spin from the rifling twist and spin decay
 * (src/models/projectile/twist.c): the M107 and seed-deck spins
 * (docs/projectile.md sec. 11, docs/projectile.md) and the spin-decay rate against the
 * per-calibre group k_a^-2 C_lp* of the linear theory. */
#include <math.h>
#include <gsl/gsl_errno.h>
#include "check.h"
#include "coning/ballistics.h"

static void test_twist(void)
{
  /* 684 m/s, 1/20 of 155 mm: 1386.4 rad/s (220.6 rev/s); 560 m/s: 1135.03 */
  CHECK_ABS(coning_twist_spin_cal(684.0, 20.0, 0.155), 1386.4, 0.05);
  CHECK_ABS(coning_twist_spin_cal(560.0, 20.0, 0.155), 1135.03, 0.005);
  CHECK_REL(coning_twist_spin_len(684.0, 3.1),
            coning_twist_spin_cal(684.0, 20.0, 0.155), 1e-15);
  CHECK(coning_twist_spin_cal(684.0, -20.0, 0.155) < 0, "left-hand twist");
}

static void test_decay(void)
{
  /* p-dot/p = rho S d^2 V C_lp/(2 I_x) is V/d times p'/p = k_a^-2 C_lp*
   * (bar: rounding); M107 at sea level, C_lp = -0.0105: -3.14e-6 per
   * calibre (docs/projectile.md sec. 11) */
  const double d = 0.155, S = M_PI * d * d / 4, rho = 1.225, V = 684.0;
  const coning_bal_body b = {43.0, d, S, 0.144, 1.216};
  const double per_cal =
      b.m * d * d / b.I_x * (rho * S * d / (2 * b.m)) * -0.0105;
  CHECK_REL(coning_spin_decay_rate(&b, rho, V, -0.0105) * d / V, per_cal,
            1e-14);
  CHECK_ABS(per_cal, -3.14e-6, 0.005e-6);
}

int main(void)
{
  gsl_set_error_handler_off();
  test_twist();
  test_decay();
  return check_report("twist_test");
}
