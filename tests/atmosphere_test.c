/* atmosphere_test.c -- the ISA (src/models/projectile/atmosphere.c) against the
 * printed standard tables (ISO 2533:1975 / U.S. Standard Atmosphere 1976,
 * values as printed to their last digit), its continuity at the layer
 * boundaries, the geopotential conversion, the refusal outside -5..32 km,
 * and a tabulated atmosphere against the ISA it was sampled from. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "check.h"
#include "coning/atmosphere.h"

static void test_isa(void)
{
  /* geopotential H (m) -> T (K), p (Pa), rho (kg/m^3), a (m/s) as printed
   * in the US 1976 tables (= ISO 2533); docs/projectile.md sec. 11
   * R2. Bar: half a unit of the last printed digit, relative, for T, rho
   * and a; for p 1e-5, because the US 1976 tables are computed with R* =
   * 8.31432 J/(mol K) and M0 = 28.9644 kg/kmol (R = 287.0531) against
   * ISO 2533's R = 287.05287, which moves p by 9e-7 at 11 km and 4e-6 at
   * 32 km (below the 6 digits ISO prints). */
  static const struct {
    double H, T, p, rho, a, tp, tr;
  } pr[] = {
      {0, 288.15, 101325.0, 1.2250, 340.294, 1e-12, 4e-5},
      {1000, 281.65, 89874.6, 1.111643, 336.434, 1e-5, 5e-7},
      {5000, 255.65, 54019.9, 0.736116, 320.529, 1e-5, 7e-7},
      {11000, 216.65, 22632.06, 0.363918, 295.069, 1e-5, 2e-6},
      {20000, 216.65, 5474.89, 0.0880349, 295.069, 1e-5, 6e-6},
      {32000, 228.65, 868.019, 0.0132250, 303.131, 1e-5, 4e-5},
  };
  for (size_t i = 0; i < sizeof pr / sizeof *pr; i++) {
    coning_air a;
    CHECK_OK(coning_isa_geopot(pr[i].H, &a), &(coning_err){0});
    CHECK_REL(a.T, pr[i].T, 1e-12);
    CHECK_REL(a.p, pr[i].p, pr[i].tp);
    CHECK_REL(a.rho, pr[i].rho, pr[i].tr);
    CHECK_REL(a.a, pr[i].a, 2e-6);
  }
  /* continuity at 11 and 20 km: the layers meet (bar: rounding, 1e-12) */
  for (double Hb = 11000; Hb <= 20000; Hb += 9000) {
    coning_air lo, hi;
    coning_isa_geopot(Hb * (1 - 1e-15), &lo);
    coning_isa_geopot(Hb * (1 + 1e-15), &hi);
    CHECK_REL(lo.p, hi.p, 1e-12);
    CHECK_REL(lo.T, hi.T, 1e-12);
  }
  /* hydrostatic check, independent of the layer formulas: dp/dH = -rho g0
   * by central differences away from the layer boundaries (bar: the O(h^2)
   * difference error, 1e-8) */
  for (double H = -3877; H <= 31000; H += 2500) {
    coning_air a, b, c;
    const double h = 1.0;
    coning_isa_geopot(H - h, &a);
    coning_isa_geopot(H, &b);
    coning_isa_geopot(H + h, &c);
    CHECK_REL((c.p - a.p) / (2 * h), -b.rho * CONING_ISA_G0, 1e-8);
  }
  /* geometric 6000 m is geopotential 5994.34 m */
  CHECK_ABS(coning_isa_geopotential(6000.0),
            6356766.0 * 6000.0 / (6356766.0 + 6000.0), 1e-9);
  CHECK_ABS(coning_isa_geopotential(6000.0), 5994.34, 0.005);
  coning_air a;
  CHECK(coning_isa_geopot(32000.001, &a) == CONING_EINPUT && isnan(a.rho),
        "above 32 km refused");
  CHECK(coning_isa_geopot(-5000.001, &a) == CONING_EINPUT, "below -5 km");
  CHECK(coning_isa_geopot(-5000.0, &a) == CONING_OK && a.T > 288.15,
        "-5 km inside (troposphere extended downwards)");
  CHECK(coning_isa(NAN, &a) == CONING_EINPUT, "NAN altitude refused");
  coning_atmos at;
  coning_atmos_isa(&at);
  CHECK_REL(coning_isa_geopotential(at.z_max), 32000.0, 1e-14);
  CHECK(coning_atmos_eval(&at, NULL, at.z_max, &a) == CONING_OK &&
            coning_atmos_eval(&at, NULL, at.z_max + 1.0, &a) == CONING_EINPUT,
        "ISA range in geometric altitude");
}

static void test_table(void)
{
  coning_err err;
  coning_table *t = malloc(sizeof *t);
  /* an ISA table every 500 m, a given as T in one copy */
  char text[20000], *w = text, textT[20000], *wT = textT;
  w += sprintf(w, "# sampled ISA\naltitude,rho,a\n");
  wT += sprintf(wT, "z,rho,T\n");
  for (int i = 0; i <= 30; i++) {
    coning_air a;
    coning_isa(500.0 * i, &a);
    w += sprintf(w, "%.1f,%.17g,%.17g\n", 500.0 * i, a.rho, a.a);
    wT += sprintf(wT, "%.1f,%.17g,%.17g\n", 500.0 * i, a.rho, a.T);
  }
  CHECK_OK(coning_table_parse(t, "atm.csv", text, &err), &err);
  coning_atmos at;
  CHECK_OK(coning_atmos_from_table(&at, t, &err), &err);
  coning_interp *ip =
      coning_atmos_interp_alloc(&at, CONING_INTERP_STEFFEN, &err);
  CHECK(ip != NULL, "interp: %s", err.msg);
  /* between knots Steffen follows the smooth ISA of the troposphere: its
   * interior slopes are those of the parabola through three knots, so the
   * error is third order, ~ (500/9000)^3/20 ~ 1e-5 at most; measured
   * 1.5e-6 (bar 5e-6). The end interval uses Steffen's one-sided slope,
   * first order: measured 1.3e-4, a third of linear interpolation's
   * h^2 rho''/(8 rho) ~ 3.9e-4 (bar 2e-4). Near the tropopause, where T has
   * a kink, no smooth interpolant does well: a denser table is the remedy. */
  double emax = 0, eend = 0, elin = 0;
  coning_interp *il =
      coning_atmos_interp_alloc(&at, CONING_INTERP_LINEAR, &err);
  for (double z = 0; z <= 10000; z += 13.7) {
    coning_air x, y, l;
    CHECK_OK(coning_atmos_eval(&at, ip, z, &x), &err);
    coning_atmos_eval(&at, il, z, &l);
    coning_isa(z, &y);
    const double e = fabs(x.rho / y.rho - 1);
    if (z < 500) {
      eend = fmax(eend, e);
    } else {
      emax = fmax(emax, e);
      CHECK_REL(x.a, y.a, 1e-7);
    }
    elin = fmax(elin, fabs(l.rho / y.rho - 1));
  }
  CHECK(emax < 5e-6 && emax > 0, "table rho error %.3g", emax);
  CHECK(eend < 2e-4, "end-interval rho error %.3g", eend);
  CHECK(elin > 3e-4 && elin < 4.5e-4, "linear rho error %.3g (h^2/8 rule)",
        elin);
  coning_interp_free(il);
  coning_air x;
  CHECK(coning_atmos_eval(&at, ip, 15000.1, &x) == CONING_EINPUT &&
            isnan(x.rho),
        "above the table refused");
  coning_interp_free(ip);
  /* T instead of a: a = (gamma R T)^1/2 */
  CHECK_OK(coning_table_parse(t, "atmT.csv", textT, &err), &err);
  coning_atmos at2;
  CHECK_OK(coning_atmos_from_table(&at2, t, &err), &err);
  for (size_t i = 0; i < at.n; i++)
    CHECK_REL(at2.a[i], at.a[i], 1e-15);
  static const struct {
    const char *text, *want;
  } bad[] = {
      {"rho,altitude,a\n1,0,340\n", "b.csv:1:1: expected the first column to "
                                    "be the geometric altitude"},
      {"z,rho\n0,1.2\n", "expected columns rho (kg/m^3) and either a"},
      {"z,rho,a,T\n0,1.2,340,288\n", "not both a and T"},
      {"z,rho,a,wind\n0,1.2,340,3\n", "b.csv:1:9: unknown column \"wind\""},
      {"z,rho,a\n0,1.2,340\n100,-1.1,339\n",
       "b.csv:3:1: rho: expected a positive value, got -1.1"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
    coning_atmos ab;
    int rc = coning_table_parse(t, "b.csv", bad[i].text, &err);
    if (!rc) rc = coning_atmos_from_table(&ab, t, &err);
    CHECK(rc == CONING_EINPUT && strstr(err.msg, bad[i].want),
          "bad atmosphere %zu: \"%s\"", i, err.msg);
  }
  free(t);
}

int main(void)
{
  gsl_set_error_handler_off();
  test_isa();
  test_table();
  return check_report("atmosphere_test");
}
