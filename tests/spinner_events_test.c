/* tests/spinner_events_test.c -- the spinner's events against closed forms:
 * yo-yo despin with tangential and radial release (references.md R3:
 * Fedor's law and the hinged-cord law from momentum and energy), the
 * complete-despin cord lengths as derived quantities, the release time, the
 * invariants within each phase, a cord longer than complete despin
 * (accepted: the spin reverses); a burn with jet damping (R13: the tan
 * theta law, exact for I proportional to M). */
#include "check.h"
#include "spinner_util.h"

/* R3's worked case: body I = 80 kg m^2 axial, 120 transverse (yo-yo masses
 * excluded), R = 0.6 m, m = 3 kg, w0 = 2 pi rad/s. The deck's vehicle
 * inertia has the two held masses on b1 at +-R: J = (120, 120 + m R^2,
 * 80 + m R^2). */
static const double I_ax = 80, R = 0.6, m = 3, w0 = 2 * M_PI;

static void yoyo_deck(char *deck, size_t len, double l, int radial, double wt)
{
  snprintf(deck, len,
           "model: spinner\nparameters:\n  mass: 503\n  J11: 120\n  J22: "
           "%.17g\n  J33: %.17g\n  yoyo: {mass: %g, radius: %g, length: %.17g, "
           "t_release: 0.5, release: %s, max_wrap: 10}\ninitial: {w: [%.17g, "
           "0, %.17g]}\n",
           120 + m * R * R, I_ax + m * R * R, m, R, l,
           radial ? "radial" : "tangential", wt, w0);
}

static void test_yoyo(void)
{
  const double J = I_ax + m * R * R, c = J / (m * R * R);
  const double l_t = sqrt(J / m), l_r = l_t - R;
  /* the theory note's digits (R3) */
  CHECK_REL(l_t, 5.198717791, 1e-9);
  CHECK_REL(l_r, 4.598717791, 1e-9);
  const double lens[5] = {2.0, 4.0, l_r, l_t, 5.5};
  for (int radial = 0; radial < 2; radial++)
    for (int k = 0; k < 5; k++) {
      const double l = lens[k], ph2 = (l / R) * (l / R), rho = R + l;
      /* R3.1 and R3.2 */
      const double want =
          radial ? w0 *
                       (I_ax * J -
                        m * rho * sqrt(I_ax * J * (rho * rho - R * R))) /
                       (I_ax * (I_ax + m * rho * rho))
                 : w0 * (c - ph2) / (c + ph2);
      char deck[1024];
      yoyo_deck(deck, sizeof deck, l, radial, 0.0);
      tcase t;
      if (tcase_open(&t, deck)) {
        CHECK(0, "deck: %s", t.err.msg);
        tcase_close(&t);
        continue;
      }
      const coning_spinner_params *p = t.c.p;
      /* the derived complete-despin cords: the same closed form, 1e-12 */
      CHECK_REL(p->yoyo.l_tangential, l_t, 1e-12);
      CHECK_REL(p->yoyo.l_radial, l_r, 1e-12);
      CHECK_REL(radial ? p->yoyo.w_final_radial : p->yoyo.w_final_tangential,
                want, 1e-12);
      coning_integ_opts o;
      coning_integ_opts_default(&o);
      o.rtol = 1e-12, o.atol = 1e-13, o.t_end = 3.0, o.dt_out = 1e-3;
      tseries s;
      CHECK_OK(tcase_integrate(&t, &o, &s, NULL, NULL), &t.err);
      const coning_model *md = t.c.model;
      const size_t cw = tcol(md, "w3"), cp = tcol(md, "yoyo_phase"),
                   cH = tcol(md, "H"), cE = tcol(md, "E");
      /* the planar model holds the closed form to rounding (12 digits
       * measured, as the prototype's); the bar is the integrator's 1e-9 */
      CHECK(fabs(SP_AT(s, s.n - 1, cw) - want) < 1e-9 * w0,
            "%s, l = %.6f: final spin %.12f, closed form %.12f",
            radial ? "radial" : "tangential", l, SP_AT(s, s.n - 1, cw), want);
      /* the unwinding phase lasts (l/R - phi0)/w0 (phi' = w0; it starts
       * at phi0 = 1e-4 rad, where its state is the exact one: docs/
       * spinner.md); within a phase |H| and E of the whole system stay */
      double t_rel = NAN, dH = 0, dE = 0;
      const double H0 = SP_AT(s, 0, cH), E0 = SP_AT(s, 0, cE);
      for (size_t i = 1; i < s.n; i++) {
        const int ph = (int)SP_AT(s, i, cp);
        if (ph == CONING_SPINNER_YOYO_RELEASED) {
          if (isnan(t_rel)) t_rel = SP_AT(s, i, 0);
          continue;
        }
        dH = fmax(dH, fabs(SP_AT(s, i, cH) / H0 - 1));
        dE = fmax(dE, fabs(SP_AT(s, i, cE) / E0 - 1));
      }
      CHECK(dH < 1e-10 && dE < 1e-10,
            "l = %.3f: held and unwinding phases: |H| %.3g, E %.3g", l, dH, dE);
      const double t_cf = 0.5 + (l / R - 1e-4) / w0;
      if (!radial)
        CHECK(t_rel > t_cf && t_rel <= t_cf + 1e-3,
              "tangential release at %.6f s, closed form %.6f s", t_rel, t_cf);
      free(s.v);
      tcase_close(&t);
    }
}

/* With coning at release (transverse rate 5 % of the spin) the cord of
 * complete despin still removes nearly all the axial spin (the prototype:
 * -1.25e-3 rad/s): |H| and E of the system are kept through the unwinding,
 * the axial rate ends below 1 % of w0. */
static void test_yoyo_coning(void)
{
  const double J = I_ax + m * R * R;
  char deck[1024];
  yoyo_deck(deck, sizeof deck, sqrt(J / m), 0, 0.05 * w0);
  tcase t;
  if (tcase_open(&t, deck)) {
    CHECK(0, "deck: %s", t.err.msg);
    tcase_close(&t);
    return;
  }
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-12, o.atol = 1e-13, o.t_end = 3.0, o.dt_out = 1e-3;
  tseries s;
  CHECK_OK(tcase_integrate(&t, &o, &s, NULL, NULL), &t.err);
  const coning_model *md = t.c.model;
  const size_t cw = tcol(md, "w3"), cp = tcol(md, "yoyo_phase"),
               cH = tcol(md, "H");
  double dH = 0;
  for (size_t i = 0; i < s.n; i++)
    if ((int)SP_AT(s, i, cp) != CONING_SPINNER_YOYO_RELEASED)
      dH = fmax(dH, fabs(SP_AT(s, i, cH) / SP_AT(s, 0, cH) - 1));
  CHECK(dH < 1e-10, "coning yo-yo: |H| drift %.3g before release", dH);
  CHECK(fabs(SP_AT(s, s.n - 1, cw)) < 0.01 * w0,
        "coning yo-yo: final axial rate %.4g rad/s", SP_AT(s, s.n - 1, cw));
  free(s.v);
  tcase_close(&t);
}

/* A burn with I = M k^2 diag(1, 1, mu), nozzle on the axis at l from the
 * mass centre, spin jet damping R_n, F (seed 003 Eqs. 23-24): |H_t| obeys
 * d|H_t|/dt = Mdot l^2 |w_t| exactly and H_a, Mdot R_n^2 F nu, so
 *   tan theta = tan theta0 (M/M0)^(l^2/k^2 - a),  a = R_n^2 F/(mu k^2)
 * (R13; seed 003 Eq. 29 is a = 1). M0 = 2000, M1 = 1000 kg over 60 s,
 * k = 0.8 m, l = 1.2 m, mu = 1.3, theta0 = 5 deg: 0.2102241038 (F = 0),
 * 0.2247127433 (F = 1/2, R_n = 0.4 m). Exact: bar 1e-9. */
static void test_burn(void)
{
  const double M0 = 2000, M1 = 1000, k = 0.8, l = 1.2, mu = 1.3, p0 = 3.0;
  const double th0 = 5 * M_PI / 180;
  for (int sw = 0; sw < 2; sw++) {
    const double Rn = sw ? 0.4 : 0.0, F = 0.5;
    const double Ha = mu * M0 * k * k * p0;
    char deck[1024];
    snprintf(deck, sizeof deck,
             "model: spinner\nparameters:\n  mass: %g\n  J11: %.17g\n  J22: "
             "%.17g\n  J33: %.17g\n  burn: {t_start: 0, t_end: 60, mass_end: "
             "%g, J_end: [%.17g, %.17g, %.17g, 0, 0, 0], nozzle: [0, 0, %g], "
             "exit_radius: %g, swirl: %g}\ninitial: {w: [%.17g, 0, %.17g]}\n",
             M0, M0 * k * k, M0 * k * k, mu * M0 * k * k, M1, M1 * k * k,
             M1 * k * k, mu * M1 * k * k, -l, Rn, F,
             Ha * tan(th0) / (M0 * k * k), p0);
    tcase t;
    if (tcase_open(&t, deck)) {
      CHECK(0, "deck: %s", t.err.msg);
      tcase_close(&t);
      continue;
    }
    coning_integ_opts o;
    coning_integ_opts_default(&o);
    o.rtol = 1e-12, o.atol = 1e-13, o.t_end = 60.0, o.dt_out = 1.0;
    tseries s;
    CHECK_OK(tcase_integrate(&t, &o, &s, NULL, NULL), &t.err);
    const size_t h1 = tcol(t.c.model, "Hb1"), cm = tcol(t.c.model, "mass");
    const double *a = s.v, *b = s.v + (s.n - 1) * s.w;
    const double ratio = (hypot(b[h1], b[h1 + 1]) / b[h1 + 2]) /
                         (hypot(a[h1], a[h1 + 1]) / a[h1 + 2]);
    const double want =
        pow(M1 / M0, l * l / (k * k) - Rn * Rn * F / (mu * k * k));
    CHECK_REL(want, sw ? 0.2247127433 : 0.2102241038, 1e-9);
    CHECK_REL(ratio, want, 1e-9);
    CHECK_REL(b[cm], M1, 1e-14);
    free(s.v);
    tcase_close(&t);
  }
}

int main(void)
{
  coning_init();
  test_yoyo();
  test_yoyo_coning();
  test_burn();
  return check_report("spinner_events_test");
}
