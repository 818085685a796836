/* tests/spinner_app_test.c -- flexible appendages on the spinner
 * (src/models/spinner/spinner_app.c, equations.md 5.7): the particle
 * clusters reproduce the sub-bodies' mass properties (the platform
 * remainder and the frozen inertia equal those of the modal data), E and
 * |H| are conserved with appendages on the platform and on a spinning
 * rotor (the kinematics are consistent), the power balance with modal
 * damping; a rotating cantilever's flap and lag frequencies against Wright
 * et al. (1982) (the foreshortening's centrifugal stiffening, R12); seed
 * 002's simplified model (Eqs. 15-22) from a one-particle appendage;
 * appendage data without a chain refused on a rotor. */
#include <gsl/gsl_poly.h>
#include <unistd.h>
#include "check.h"
#include "spinner_util.h"

/* A uniform cantilever of n segments, L = 1 m, 1 kg, EI = 1 N m^2 along
 * b1 from Q, 4 modes, written to a temporary file (path: 256 bytes). */
static int beam_file(char *path, int n)
{
  snprintf(path, 256, "%s/spinner_beam%d_%ld.yaml", CONING_BINARY_DIR, n,
           (long)getpid());
  FILE *f = fopen(path, "w");
  if (!f) return -1;
  fprintf(f,
          "format: coning-appendage-1\nname: beam\ncantilever:\n  n: %d\n"
          "  modes: 4\n  axis: 1\n  length: 1.0\n  mass: 1.0\n  EI_y: 1.0\n"
          "  EI_z: 1.0\n  GJ: 1.0\n  rho_a: 0.01\n  delta: 0.02\n",
          n);
  fclose(f);
  return 0;
}

/* Appendages on the platform and on a rotor with a spring-mass: without
 * modal damping E and |H| are constant (20 s at rtol 1e-12: measured
 * 1e-14; bar 1e-10), with it the power balance closes (1e-10 E0). */
static void test_conservation(const char *beam)
{
  for (int dmp = 0; dmp < 2; dmp++) {
    char deck[2048];
    snprintf(deck, sizeof deck,
             "model: spinner\nparameters:\n  mass: 60\n  J11: 30.0\n  J22: "
             "34.0\n  J33: 40.0\n  rotors:\n    - {name: r1, axis: [0, 0, "
             "1], C: 0.8, mass: 5.0, spin: 6.0}\n  appendages:\n    - {file: "
             "%s, at: [0.2, 0, 0.3], delta: %g, eta0: [0.05, 0.02, -0.03, "
             "0.01], deta0: [0.1, -0.2, 0.1, 0]}\n    - {file: %s, on: r1, "
             "at: [0.05, 0.05, 0.1], frame: [0, -1, 0, 1, 0, 0, 0, 0, 1], "
             "delta: %g, eta0: [0.01, 0.0, 0.02, 0.0]}\n  dampers:\n    - "
             "{type: spring_mass, at: [0.5, 0.1, 0.3], axis: [0, 0.3, 1], "
             "mass: 0.3, k: 40.0, c: 0, x0: 0.02, v0: 0.1}\ninitial: {w: "
             "[0.3, -0.2, 2.0]}\n",
             beam, dmp ? 0.02 : 0.0, beam, dmp ? 0.02 : 0.0);
    tcase t;
    if (tcase_open(&t, deck)) {
      CHECK(0, "deck: %s", t.err.msg);
      tcase_close(&t);
      continue;
    }
    /* the clusters have the data's mass properties: the vehicle inertia
     * about the mass centre with everything frozen is J (O is the mass
     * centre): to rounding */
    const coning_spinner_params *p = t.c.p;
    double Jf[9];
    coning_spinner_frozen_inertia(p, Jf);
    CHECK(fabs(Jf[0] - 30) < 1e-12 && fabs(Jf[4] - 34) < 1e-12 &&
              fabs(Jf[8] - 40) < 1e-12 && fabs(Jf[1]) < 1e-12,
          "frozen inertia %.15g %.15g %.15g", Jf[0], Jf[4], Jf[8]);
    coning_integ_opts o;
    coning_integ_opts_default(&o);
    o.rtol = 1e-12, o.atol = 1e-14, o.t_end = 20, o.dt_out = 0.1;
    tseries s;
    CHECK_OK(tcase_integrate(&t, &o, &s, NULL, NULL), &t.err);
    const coning_model *m = t.c.model;
    const size_t cE = tcol(m, "E"), cH = tcol(m, "H"), cB = tcol(m, "balance");
    const double E0 = SP_AT(s, 0, cE), H0 = SP_AT(s, 0, cH);
    double dE = 0, dH = 0, bal = 0;
    for (size_t i = 0; i < s.n; i++) {
      dE = fmax(dE, fabs(SP_AT(s, i, cE) / E0 - 1));
      dH = fmax(dH, fabs(SP_AT(s, i, cH) / H0 - 1));
      bal = fmax(bal, fabs(SP_AT(s, i, cB)) / E0);
    }
    CHECK(dH < 1e-10, "appendages: |H| drift %.3g", dH);
    CHECK(bal < 1e-10, "appendages: power balance %.3g E0", bal);
    if (!dmp) CHECK(dE < 1e-10, "appendages: energy drift %.3g", dE);
    if (dmp) CHECK(SP_AT(s, s.n - 1, cE) < E0, "modal damping dissipates");
    free(s.v);
    tcase_close(&t);
  }
}

/* A uniform cantilever radial on a spinning hub held at spin Omega (R = 0;
 * Omega-bar = Omega sqrt(m L^4/EI) = Omega here): first flapwise
 * frequency 3.5160, 3.6816, 4.1373, 5.5850 at Omega-bar = 0, 1, 2, 4
 * (Wright, Smith, Thresher & Wang 1982; Hodges & Rutkowski 1981), lead-lag
 * sqrt(flap^2 - Omega^2) (R12's Ritz values 3.54324, 3.62180, 3.89774).
 * Bar 2e-3 (R12: the lumping of 40 sub-bodies and the midpoint
 * foreshortening, falling as 1/n^2, not the print's digits). Without the
 * foreshortening the flap would stay at 3.516 and the lag soften to
 * sqrt(3.516^2 - Omega^2): 3.57 at Omega-bar = 4 against 5.585, caught. */
static void test_rotating_beam(const char *beam)
{
  static const double Ob[3] = {1, 2, 4}, flap[3] = {3.6816, 4.1373, 5.5850},
                      lag[3] = {3.54324, 3.62180, 3.89774};
  for (int k = 0; k < 3; k++) {
    char deck[1024];
    snprintf(deck, sizeof deck,
             "model: spinner\nparameters:\n  mass: 1e12\n  J11: 1e9\n  J22: "
             "1e9\n  J33: 1e9\n  appendages: [{file: %s, delta: 0}]\n"
             "initial: {w: [0, 0, %g]}\n",
             beam, Ob[k]);
    tcase t;
    if (tcase_open(&t, deck)) {
      CHECK(0, "deck: %s", t.err.msg);
      tcase_close(&t);
      continue;
    }
    double *y = sp_y0(&t), re[64], im[64];
    const size_t n = sp_eigs(t.c.model, t.c.p, y, re, im);
    double f[64];
    size_t nf = 0;
    for (size_t i = 0; i < n; i++)
      if (im[i] > 1.0 && im[i] < 10.0) f[nf++] = im[i];
    /* the two lowest beam frequencies: lag below flap */
    double lo = INFINITY, hi = INFINITY;
    for (size_t i = 0; i < nf; i++)
      if (f[i] < lo) lo = f[i];
    for (size_t i = 0; i < nf; i++)
      if (f[i] > lo * (1 + 1e-9) && f[i] < hi) hi = f[i];
    CHECK(fabs(hi - flap[k]) < 2e-3 * flap[k],
          "Omega-bar %g: flap %.5f, published %.5f", Ob[k], hi, flap[k]);
    CHECK(fabs(lo - lag[k]) < 2e-3 * lag[k],
          "Omega-bar %g: lag %.5f, Ritz %.5f", Ob[k], lo, lag[k]);
    if (getenv("CONING_TEST_VERBOSE"))
      printf("rotating beam Omega-bar %g: flap %.5f (%.5f), lag %.5f (%.5f)\n",
             Ob[k], hi, flap[k], lo, lag[k]);
    free(y);
    tcase_close(&t);
  }
}

/* Seed 002's simplified model (Eqs. 15-22): one particle mu at [0 0 r3]
 * (mu r3^2 = 1197.2 slug ft^2) on a cantilever, modes u1, u2 at sigma0 =
 * 4 pi rad/s, on a despun platform with a rotor g = 360 slug ft^2 at
 * Omega = 2 pi, I = 1800 slug ft^2 transverse (the particle included), the
 * rest of the mass infinite: the frequencies V = w/sigma0 are the roots of
 *   V^3 - p j V^2 - j V + p j = 0,  p = g Omega/(I sigma0),
 *   j = I/(I - mu r3^2)                                       (Eq. 22)
 * |V| = 0.09934144, 1.6369696, 1.83623466 (R12; Table 2's V2 = 1.637).
 * The one-particle cluster is exact: bar 1e-8 (the differences). */
static void test_seed002_simplified(void)
{
  const double slug = 14.59390293720636, ft = 0.3048, sft2 = slug * ft * ft;
  const double It = 1800 * sft2, g = 360 * sft2, Om = 2 * M_PI, s0 = 4 * M_PI;
  const double mur2 = 1197.2 * sft2, mu = 26.9 * slug, r3 = sqrt(mur2 / mu);
  char deck[1024];
  snprintf(deck, sizeof deck,
           "model: spinner\nparameters:\n  mass: 1e15\n  J11: %.17g\n  J22: "
           "%.17g\n  J33: %.17g\n  rotors: [{axis: [0, 0, 1], C: %.17g, spin: "
           "%.17g}]\n  appendages: [{file: \"builtin:particle:%.17g:%.17g:%."
           "17g\"}]\ninitial: {w: [0, 0, 0]}\n",
           It, It, 760 * sft2, g, Om, mu, r3, s0);
  tcase t;
  if (tcase_open(&t, deck)) {
    CHECK(0, "deck: %s", t.err.msg);
    tcase_close(&t);
    return;
  }
  const double p = g * Om / (It * s0), j = It / (It - mur2);
  const double c[4] = {p * j, -j, -p * j, 1};
  double z[6];
  gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(4);
  gsl_poly_complex_solve(c, 4, w, z);
  gsl_poly_complex_workspace_free(w);
  double *y = sp_y0(&t), re[32], im[32];
  const size_t n = sp_eigs(t.c.model, t.c.p, y, re, im);
  for (int k = 0; k < 3; k++) {
    const double V = fabs(z[2 * k]);
    double best = INFINITY;
    for (size_t i = 0; i < n; i++)
      if (im[i] > 0) best = fmin(best, fabs(im[i] / s0 - V) / V);
    CHECK(best < 1e-8,
          "simplified model root |V| = %.9f: nearest model "
          "frequency off by %.3g",
          V, best);
  }
  CHECK(fabs(fabs(z[0]) - 0.09934144) < 1e-8 ||
            fabs(fabs(z[2]) - 0.09934144) < 1e-8 ||
            fabs(fabs(z[4]) - 0.09934144) < 1e-8,
        "cubic root 0.09934144 (R12)");
  free(y);
  tcase_close(&t);
}

/* Two sub-bodies not on one ray from Q: no foreshortening can be formed;
 * accepted on the platform, refused on a rotor with the key named. */
static void test_not_chain(void)
{
  char path[256];
  snprintf(path, sizeof path, "%s/spinner_panel_%ld.yaml", CONING_BINARY_DIR,
           (long)getpid());
  FILE *f = fopen(path, "w");
  if (!f) return;
  fprintf(f, "format: coning-appendage-1\nname: two\nbodies:\n"
             "  - {mass: 1.0, r: [1, 0, 0]}\n  - {mass: 1.0, r: [1, 1, 0]}\n"
             "modes:\n  - sigma: 5.0\n    shape: [[0, 0, 1, 0, 0, 0], [0, 0, "
             "1, 0, 0, 0]]\n");
  fclose(f);
  for (int rot = 0; rot < 2; rot++) {
    char deck[1024];
    snprintf(deck, sizeof deck,
             "model: spinner\nparameters:\n  mass: 100\n  J11: 30\n  J22: 30\n"
             "  J33: 40\n  rotors: [{name: w, axis: [0, 0, 1], C: 0.5}]\n"
             "  appendages: [{file: %s, on: %s}]\ninitial: {w: [0, 0, 1]}\n",
             path, rot ? "w" : "platform");
    tcase t;
    const int rc = tcase_open(&t, deck);
    if (!rot)
      CHECK(rc == 0, "not a chain, on the platform: %s", t.err.msg);
    else
      CHECK(rc != 0 && t.err.code == CONING_EINPUT &&
                strstr(t.err.msg, "parameters.appendages[0].file") &&
                strstr(t.err.msg, "is not a chain"),
            "not a chain on a rotor: %s", t.err.msg);
    tcase_close(&t);
  }
  remove(path);
}

int main(void)
{
  coning_init();
  char b10[256], b40[256];
  if (!beam_file(b10, 10) && !beam_file(b40, 40)) {
    test_conservation(b10);  /* every mode, fewer particles */
    test_rotating_beam(b40); /* R12's lumping */
  } else {
    CHECK(0, "temporary beam files");
  }
  remove(b10), remove(b40);
  test_seed002_simplified();
  test_not_chain();
  return check_report("spinner_app_test");
}
