/* tests/spinner_linstab_test.c -- linear_stability on the configurable
 * spinner (issue 11) against the published criteria of the field, each
 * computed here from its closed form (references and tolerances:
 * /work/notes/spinner/references.md R1, R2, R4, R5; docs/linear-stability.md):
 *
 *  - the major-axis rule for every damper kind (Thomson & Reiter; Likins;
 *    Hughes): oblate stable, prolate unstable, and the energy-sink rate
 *    the limit of the eigenvalue as the damper shrinks; Explorer 1;
 *  - the Iorillo/Likins dual-spin criterion over 360 combinations with
 *    slugs on the platform, the rotor or both (R4.1-R4.2, R9.1);
 *  - Hughes'/Wie's critical wheel momentum of an intermediate-axis spin
 *    (R2.2) and its roots (R2.1);
 *  - Thomson's gravity-gradient chart (R5.1-R5.2) at sampled points and as
 *    a map's counts;
 *  - a rotor carrying a damper off its axis: periodic, Floquet;
 *  - the steady motions refused. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cjson/cJSON.h>
#include "check.h"
#include "util.h"
#include "coning/linstab.h"
#include "coning/spinner.h"

static coning_summary *run_case(tcase *t)
{
  if (!t->c.model) return NULL;
  coning_summary *s = coning_summary_alloc();
  coning_job job;
  memset(&job, 0, sizeof job);
  job.c = &t->c;
  job.summary = s;
  job.nthreads = 2;
  if (coning_job_run(&job, &t->err)) {
    coning_summary_free(s);
    return NULL;
  }
  return s;
}

static double res_num(coning_summary *s, const char *name)
{
  const cJSON *r =
      cJSON_GetObjectItemCaseSensitive(coning_summary_results(s), name);
  const cJSON *v =
      cJSON_IsObject(r) ? cJSON_GetObjectItemCaseSensitive(r, "value") : r;
  return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

static const char *res_text(coning_summary *s, const char *name)
{
  const cJSON *r =
      cJSON_GetObjectItemCaseSensitive(coning_summary_results(s), name);
  const cJSON *v =
      cJSON_IsObject(r) ? cJSON_GetObjectItemCaseSensitive(r, "text") : r;
  return cJSON_IsString(v) ? v->valuestring : "";
}

/* One deck: its summary (NULL on failure, with the message printed). */
static coning_summary *run_text(tcase *t, const char *text)
{
  if (tcase_open(t, text)) {
    printf("deck: %s\n", t->err.msg);
    return NULL;
  }
  coning_summary *s = run_case(t);
  if (!s) printf("run: %s\n", t->err.msg);
  return s;
}

/* ---- R1: the major-axis rule -------------------------------------------- */

/* references.md R1's five dampers, of size eps (masses, inertias and
 * damping scale with it), on a body of system inertias I_t = 100 and I_s
 * (150 oblate, 60 prolate), spinning at 0.6 pi rad/s. */
static void major_axis_deck(char *buf, size_t len, int kind, double Is,
                            double eps)
{
  const double m = 100 * eps;
  char d[400];
  switch (kind) {
  case 0:
    snprintf(d, sizeof d,
             "{type: spring_mass, at: [1, 0, 0], axis: [0, 0, 1], mass: %.17g, "
             "k: %.17g, c: %.17g}",
             m, 0.5 * m, 0.1 * m);
    break;
  case 1:
    snprintf(d, sizeof d,
             "{type: pendulum, hinge: [0.8, 0, 0.5], axis: [0, 0, 1], arm: [1, "
             "0, 0], length: 0.2, mass: %.17g, c: %.17g}",
             m, 0.4 * eps);
    break;
  case 2:
    snprintf(d, sizeof d,
             "{type: ball_in_tube, center: [0, 0, 0.6], axis: [0, 0, 1], "
             "radius: 0.8, mass: %.17g, c: %.17g}",
             m, 19.2 * eps / 0.64);
    break;
  case 3:
    snprintf(d, sizeof d,
             "{type: ring, at: [0.5, 0, 0], axis: [1, 0, 0], beta: %.17g, A: "
             "%.17g, gamma: %.17g}",
             100 * eps, 50 * eps, 50 * eps);
    break;
  default:
    snprintf(d, sizeof d,
             "{type: slug, at: [0, 0, 0.5], mass: %.17g, J: %.17g, nu: %.17g}",
             m, 100 * eps, 50 * eps);
  }
  snprintf(buf, len,
           "model: spinner\nparameters:\n  mass: %.17g\n  J11: 100\n  J22: "
           "100\n  J33: %g\n  dampers:\n    - %s\ninitial:\n  w: [0, 0, "
           "1.8849555921538759]\nanalysis: linear_stability\n",
           100 + (kind == 3 ? 0 : m), Is, d);
}

/* Oblate: every root decays, prolate: the nutation grows -- for every
 * damper kind at every size (the sign is the theorem, no tolerance). The
 * energy sink (the damper driven by the rigid nutation) is the limit of
 * the eigenvalue as the damper shrinks, to first order in its size:
 * |ratio - 1| < 1e-2 at eps = 1e-4 (R1: largest 5.7e-3, the oblate
 * spring-mass) and the error at 1e-3 more than 5 times that at 1e-4 (R1:
 * 9.6-12.5). The prolate spring-mass sits 6 % from resonance (sqrt(k/m) =
 * 0.707 against |lambda| = 0.754 rad/s): flagged unreliable, and at eps =
 * 1e-6 within 2e-3 (R1: 5e-4). */
static void test_major_axis(void)
{
  static const char *const kn[] = {"spring_mass", "pendulum", "ball_in_tube",
                                   "ring", "slug"};
  char deck[1400];
  for (int kind = 0; kind < 5; kind++)
    for (int ob = 0; ob < 2; ob++) {
      const double Is = ob ? 150 : 60;
      double err[2] = {NAN, NAN};
      for (int e = 0; e < 2; e++) {
        const double eps = e ? 1e-4 : 1e-3;
        tcase t;
        major_axis_deck(deck, sizeof deck, kind, Is, eps);
        coning_summary *s = run_text(&t, deck);
        CHECK(s != NULL, "%s %s eps %g", kn[kind], ob ? "oblate" : "prolate",
              eps);
        if (s) {
          const char *v = res_text(s, "verdict");
          CHECK(!strcmp(v, ob ? "stable" : "unstable"),
                "major-axis rule: %s %s eps %g: %s", kn[kind],
                ob ? "oblate" : "prolate", eps, v);
          CHECK(res_num(s, "sink_sign_agrees") == 1, "sink sign %s", kn[kind]);
          err[e] = res_num(s, "sink_ratio") - 1;
          if (kind == 0 && !ob && e == 1)
            CHECK(strstr(res_text(s, "sink_flag"), "resonance") != NULL,
                  "prolate spring-mass flagged: %s", res_text(s, "sink_flag"));
          coning_summary_free(s);
        }
        tcase_close(&t);
      }
      printf("major axis %-12s %s: |ratio - 1| = %.3g (eps 1e-3), %.3g "
             "(1e-4)\n",
             kn[kind], ob ? "oblate " : "prolate", fabs(err[0]), fabs(err[1]));
      if (kind == 0 && !ob) continue; /* near resonance: below */
      CHECK(fabs(err[1]) < 1e-2, "%s: ratio - 1 = %g at 1e-4", kn[kind],
            err[1]);
      CHECK(fabs(err[0]) > 5 * fabs(err[1]), "%s: first order (%g, %g)",
            kn[kind], err[0], err[1]);
    }
  tcase t;
  major_axis_deck(deck, sizeof deck, 0, 60, 1e-6);
  coning_summary *s = run_text(&t, deck);
  CHECK(s != NULL, "prolate spring-mass at 1e-6");
  if (s) {
    const double r = res_num(s, "sink_ratio");
    printf("prolate spring-mass eps 1e-6: |ratio - 1| = %.3g\n", fabs(r - 1));
    CHECK(fabs(r - 1) < 2e-3, "ratio %g", r);
    coning_summary_free(s);
  }
  tcase_close(&t);
}

/* Explorer 1 (examples/spinner/explorer1.yaml; R1's representative data:
 * a minor-axis spinner, I_s/I_t = 0.009, with four hinged whips, damping
 * ratio 0.05): unstable, the growth time constants of the eigenvalue and
 * of the energy sink 10.69 and 10.60 min (R1 table, the prototype's
 * eigenvalue and formula; to their printed digits, 5e-4); with the whips'
 * mass and damping x 0.01 the two agree to 1e-3 (R1: 1e-4). */
#define EXPLORER_DECK                                                          \
  "model: spinner\nparameters:\n  mass: 13.99\n  J11: 4.8191013\n  J22: "      \
  "4.8191013\n  J33: 0.0433739\n  dampers:\n"                                  \
  "    - {type: pendulum, hinge: [0.076, 0, 0], axis: [0, 1, 0], arm: [1, "    \
  "0, 0], length: 0.56, mass: %.17g, rod: true, c: %.17g}\n"                   \
  "    - {type: pendulum, hinge: [0, 0.076, 0], axis: [-1, 0, 0], arm: [0, "   \
  "1, 0], length: 0.56, mass: %.17g, rod: true, c: %.17g}\n"                   \
  "    - {type: pendulum, hinge: [-0.076, 0, 0], axis: [0, -1, 0], arm: "      \
  "[-1, 0, 0], length: 0.56, mass: %.17g, rod: true, c: %.17g}\n"              \
  "    - {type: pendulum, hinge: [0, -0.076, 0], axis: [1, 0, 0], arm: [0, "   \
  "-1, 0], length: 0.56, mass: %.17g, rod: true, c: %.17g}\n"                  \
  "initial:\n  w: [0, 0, 78.53981633974483]\nanalysis: linear_stability\n"
static void test_explorer(void)
{
  for (int sz = 0; sz < 2; sz++) {
    const double f = sz ? 0.01 : 1.0, m = 0.005 * f, c = 0.0045035 * f;
    char deck[1600];
    snprintf(deck, sizeof deck, EXPLORER_DECK, m, c, m, c, m, c, m, c);
    tcase t;
    coning_summary *s = run_text(&t, deck);
    CHECK(s != NULL, "explorer x %g", f);
    if (s) {
      CHECK(!strcmp(res_text(s, "verdict"), "unstable"), "minor axis: %s",
            res_text(s, "verdict"));
      const double te = 1 / res_num(s, "nutation_re") / 60;
      const double ts = -1 / res_num(s, "sink_sigma") / 60;
      printf("Explorer 1, whips x %g: growth time constant %.5g min "
             "(eigenvalue), %.5g min (energy sink)\n",
             f, te, ts);
      if (sz == 0) {
        CHECK_REL(te, 10.69, 5e-4);
        CHECK_REL(ts, 10.60, 5e-4);
      } else {
        CHECK(fabs(res_num(s, "sink_ratio") - 1) < 1e-3, "ratio %g",
              res_num(s, "sink_ratio"));
      }
      coning_summary_free(s);
    }
    tcase_close(&t);
  }
}

/* ---- R4: the Iorillo/Likins criterion ----------------------------------- */

/* R9.1: a slug's dissipation at unit transverse rate, carrier at nu. */
static double slug_D(double J, double v, double lam, double nu)
{
  return v * J * J * lam * lam / (v * v + J * J * (lam + nu) * (lam + nu));
}

/* A dual spinner with slugs (isotropic: the linearisation is constant in
 * platform coordinates) on the platform, the rotor or both, I_t = 100 kg
 * m^2 with the dampers frozen (a rotor of transverse inertia 60), axial
 * inertias I_p (platform side) and I_r (rotor), inertial axial rates w_p,
 * w_r. The criterion, from R4.1-R4.2 and R9.1 here: lambda_j = h_a/I_t -
 * w_j, h_a = (I_p + J_p) w_p + (I_r + J_r) w_r, stable iff sum D_j/lambda_j
 * > 0. A case is decided when that sum exceeds a tenth of the sum of the
 * terms' magnitudes (R4's rule; the dampers are at most 1 % of I_t and
 * slugs have no resonance): there the eigenvalues must agree, every one
 * of them; the undecided are counted and printed (R4 found one
 * disagreement among them, an O(J/I_t) back-reaction). Then the
 * small-damper limit (J, nu x 1e-3) on the decided cases of one slice:
 * the nutation rate against the criterion's rate sum D_j H/(lambda_j
 * I_t^2) to 1e-3 (R4: 0.99990-1.00032). */
static int likins_case(double Ip, double Ir, double wp, double wr, double Jp,
                       double Jr, double vp, double vr, double *eig,
                       double *crit, double *terms, char *verdict, size_t vl)
{
  const double It = 100, ha = (Ip + Jp) * wp + (Ir + Jr) * wr;
  const double lp = ha / It - wp, lr = ha / It - wr;
  const double tp = Jp > 0 ? slug_D(Jp, vp, lp, wp) / lp : 0;
  const double tr = Jr > 0 ? slug_D(Jr, vr, lr, wr) / lr : 0;
  /* the rate sum D_j H/(lambda_j I_t^2) (R4.2 with D per unit transverse
   * rate: theta = I_t w_t/H) */
  const double H = fabs(ha), k = H / (It * It);
  *crit = (tp + tr) * k;
  *terms = (fabs(tp) + fabs(tr)) * k;
  char deck[1600], dp[200] = "", dr[200] = "";
  if (Jp > 0)
    snprintf(dp, sizeof dp, "    - {type: slug, J: %.17g, nu: %.17g}\n", Jp,
             vp);
  if (Jr > 0)
    snprintf(dr, sizeof dr,
             "    - {type: slug, on: rotor, J: %.17g, nu: %.17g}\n", Jr, vr);
  snprintf(deck, sizeof deck,
           "model: spinner\nparameters:\n  J11: 100\n  J22: 100\n  J33: "
           "%.17g\n  rotors:\n    - {name: rotor, axis: [0, 0, 1], C: %.17g, "
           "A: 60, spin: %.17g}\n  dampers:\n%s%sinitial:\n  w: [0, 0, "
           "%.17g]\nanalysis: linear_stability\n",
           Ip + Ir + Jp + Jr, Ir, wr - wp, dp, dr, wp);
  tcase t;
  coning_summary *s = run_text(&t, deck);
  int ok = s != NULL;
  if (s) {
    *eig = res_num(s, "nutation_re");
    if (!isfinite(*eig)) *eig = res_num(s, "max_re");
    snprintf(verdict, vl, "%s", res_text(s, "verdict"));
    coning_summary_free(s);
  }
  tcase_close(&t);
  return ok;
}

static void test_likins(void)
{
  static const double rr[] = {0.5, 0.9, 1.3}, Ip_[] = {4, 16},
                      wp_[] = {0, 0.3, -0.3, 1.2};
  static const double JJ[5][2] = {{1, 0}, {0, 1}, {1, 0.3}, {0.3, 1}, {1, 1}};
  static const double VV[3][2] = {{0.5, 0.5}, {5, 0.5}, {0.5, 5}};
  const double wr = 6;
  int n = 0, decided = 0, agree = 0, undecided_agree = 0, where[3] = {0};
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 2; b++)
      for (int c = 0; c < 4; c++)
        for (int j = 0; j < 5; j++)
          for (int v = 0; v < 3; v++) {
            const double Ir = rr[a] * 60, Ip = Ip_[b], wp = wp_[c];
            double eig = NAN, crit, terms;
            char verdict[32] = "";
            const int ok = likins_case(Ip, Ir, wp, wr, JJ[j][0], JJ[j][1],
                                       VV[v][0], VV[v][1], &eig, &crit, &terms,
                                       verdict, sizeof verdict);
            CHECK(ok, "Likins case %d", n);
            n++;
            if (!ok) continue;
            where[JJ[j][0] == 0 ? 1 : (JJ[j][1] == 0 ? 0 : 2)]++;
            const int stable_eig = !strcmp(verdict, "stable");
            const int stable_crit = crit > 0;
            if (fabs(crit) > 0.1 * terms) {
              decided++;
              agree += stable_eig == stable_crit;
              CHECK(stable_eig == stable_crit,
                    "Likins: I_r %g I_p %g w_p %g J (%g, %g) nu (%g, %g): "
                    "eigenvalue %s (%.3g), criterion %.3g",
                    Ir, Ip, wp, JJ[j][0], JJ[j][1], VV[v][0], VV[v][1], verdict,
                    eig, crit);
            } else {
              undecided_agree += stable_eig == stable_crit;
              printf("Likins undecided: I_r %g I_p %g w_p %g J (%g, %g) nu "
                     "(%g, %g): criterion %.3g of terms %.3g; eigenvalue %s "
                     "(nutation Re %.3g)%s\n",
                     Ir, Ip, wp, JJ[j][0], JJ[j][1], VV[v][0], VV[v][1], crit,
                     terms, verdict, eig,
                     stable_eig == stable_crit ? "" : " -- disagrees");
            }
          }
  printf("Likins/Iorillo: %d cases (platform %d, rotor %d, both %d); %d "
         "decided, %d agree; %d undecided, %d of them agree\n",
         n, where[0], where[1], where[2], decided, agree, n - decided,
         undecided_agree);
  CHECK(n >= 100 && decided >= 100, "grid %d, decided %d", n, decided);
  /* the small-damper limit: J, nu x 1e-3 */
  int lim = 0;
  double worst = 0;
  for (int c = 0; c < 4; c++)
    for (int j = 0; j < 5; j++) {
      const double k = 1e-3;
      double eig = NAN, crit, terms;
      char verdict[32];
      if (!likins_case(16, 54, wp_[c], wr, k * JJ[j][0], k * JJ[j][1], k * 0.5,
                       k * 5, &eig, &crit, &terms, verdict, sizeof verdict))
        continue;
      if (!(fabs(crit) > 0.1 * terms)) continue;
      lim++;
      worst = fmax(worst, fabs(-eig / crit - 1));
    }
  printf("Likins small-damper limit: %d cases, |rate ratio - 1| <= %.3g\n", lim,
         worst);
  CHECK(lim >= 10 && worst < 1e-3, "limit: %d cases, worst %g", lim, worst);
}

/* ---- R2: the wheel ------------------------------------------------------ */

/* I1, I2, I3 = 120, 100, 70 kg m^2 (frozen), spin w0 = 0.5 rad/s about
 * b2, a wheel C = 0.5 kg m^2 on b2: (H - I1 w0)(H - I3 w0) > 0 with H =
 * I2 w0 + C Omega, so Omega_c = (I1 - I2) w0/C = 20 rad/s and -(I2 - I3)
 * w0/C = -30 rad/s (R2.2): each by a scan bisected on the verdict to 1e-9
 * (issue 11; the rigid spinner's right-hand side is quadratic in the
 * speeds, so central differences are exact to rounding). The roots at h =
 * 9 and 11 N m s from (R2.1) to 1e-9. With a slug on the platform the
 * branch h > h_c+ is asymptotically stable and h < h_c- is destabilised
 * (Hughes: the gyrostat form of the major-axis rule). */
#define WHEEL_DECK                                                             \
  "model: spinner\nparameters:\n  J11: 120\n  J22: 100\n  J33: 70\n"           \
  "  rotors:\n    - {name: wheel, axis: [0, 1, 0], C: 0.5, spin: %.17g}\n"     \
  "%s  cone_axis: [0, 1, 0]\ninitial:\n  w: [0, 0.5, 0]\n"                     \
  "analysis: linear_stability\n%s"
static void test_wheel(void)
{
  const double I1 = 120, I2 = 100, I3 = 70, w0 = 0.5, C = 0.5;
  const double want[2] = {(I1 - I2) * w0 / C, -(I2 - I3) * w0 / C};
  const char *scans[2] = {"run: {scan: \"parameters.rotors[0].spin\", "
                          "scan_from: 0, scan_to: 40, scan_n: 9}\n",
                          "run: {scan: \"parameters.rotors[0].spin\", "
                          "scan_from: -40, scan_to: -20, scan_n: 9}\n"};
  char deck[1000];
  for (int b = 0; b < 2; b++) {
    snprintf(deck, sizeof deck, WHEEL_DECK, 30.0, "", scans[b]);
    tcase t;
    coning_summary *s = run_text(&t, deck);
    CHECK(s != NULL, "wheel scan %d", b);
    if (s) {
      const double got = res_num(s, "scan_boundary");
      printf("wheel: critical spin %.15g rad/s (Hughes/Wie %.15g): rel %.2g\n",
             got, want[b], fabs(got / want[b] - 1));
      CHECK_REL(got, want[b], 1e-9);
      coning_summary_free(s);
    }
    tcase_close(&t);
  }
  static const double hs[] = {9, 11};
  for (int k = 0; k < 2; k++) {
    const double h = hs[k], H = I2 * w0 + h;
    const double q = (H - I1 * w0) * (H - I3 * w0) / (I1 * I3);
    snprintf(deck, sizeof deck, WHEEL_DECK, h / C, "", "");
    tcase t;
    coning_summary *s = run_text(&t, deck);
    CHECK(s != NULL, "wheel h %g", h);
    if (s) {
      /* q < 0: a real pair +-sqrt(-q) (max Re); q > 0: the nutation */
      const double got =
          q < 0 ? res_num(s, "max_re") : res_num(s, "nutation_freq");
      CHECK_REL(got, sqrt(fabs(q)), 1e-9);
      CHECK(!strcmp(res_text(s, "verdict"), q < 0 ? "unstable" : "marginal"),
            "h %g: %s", h, res_text(s, "verdict"));
      coning_summary_free(s);
    }
    tcase_close(&t);
  }
  static const double hd[] = {15, -22.5};
  for (int k = 0; k < 2; k++) {
    snprintf(deck, sizeof deck, WHEEL_DECK, hd[k] / C,
             "  dampers:\n    - {type: slug, J: 0.5, nu: 0.3}\n", "");
    tcase t;
    coning_summary *s = run_text(&t, deck);
    CHECK(s != NULL, "wheel with slug h %g", hd[k]);
    if (s) {
      printf("wheel with a platform slug, h = %g N m s: %s, max Re %.3g\n",
             hd[k], res_text(s, "verdict"), res_num(s, "max_re"));
      CHECK(!strcmp(res_text(s, "verdict"), k == 0 ? "stable" : "unstable"),
            "h %g: %s", hd[k], res_text(s, "verdict"));
      coning_summary_free(s);
    }
    tcase_close(&t);
  }
}

/* ---- R5: Thomson's chart ------------------------------------------------ */

/* (R5.1): p^4 + b p^2 + c = 0 (p in units of w_o), sigma = I_a/I_t, s =
 * w3/w_o; its largest real part. */
static double thomson_max_re(double sg, double s, double *b_, double *c_)
{
  const double x = sg * s;
  const double b = x * x - 2 * x + 3 * sg - 1, c = (x - 1) * (x + 3 * sg - 4);
  *b_ = b, *c_ = c;
  const double complex d = csqrt((double complex)(b * b - 4 * c));
  const double complex q[2] = {(-b + d) / 2, (-b - d) / 2};
  double m = 0;
  for (int k = 0; k < 2; k++)
    m = fmax(m, fabs(creal(csqrt(q[k]))));
  return m;
}

#define GG_DECK                                                                \
  "model: spinner\nparameters:\n  J11: 100\n  J22: 100\n  J33: %.17g\n"        \
  "  torques:\n    - {type: gravity_gradient, orbit_rate: 0.001, normal: [0, " \
  "0, 1], radial: [1, 0, 0]}\n  cone_axis: [0, 0, 1]\n"                        \
  "initial:\n  w: [0, 0, %.17g]\nanalysis: linear_stability\n%s"

/* Sampled points of the chart (sigma 0.25..2, s -4..6, R5's grid), those
 * farther than 1e-3 from every boundary in b, c and b^2 - 4c: the verdict
 * (marginal -- undamped -- where R5.2 holds, else unstable) exactly, max
 * Re / w_o to 1e-8 (R5: a difference Jacobian). Then a 60 x 60 map over
 * sigma 0.2..2 (R5's 2.5 is beyond the rigid body's I_a <= 2 I_t), s
 * -6..6 through the sweep engine: its counts of marginal
 * and unstable cells equal those of (R5.2) at the same cell centres (none
 * lies on a boundary). */
static void test_thomson(void)
{
  static const double sgs[] = {0.25, 0.5, 0.75, 1.25, 1.5, 2};
  static const double ss[] = {-4, -2, -1, -0.5, 0, 0.5, 1, 1.5, 2, 3, 4, 6};
  const double wo = 1e-3;
  int n = 0, nst = 0;
  double worst = 0;
  for (size_t i = 0; i < sizeof sgs / sizeof *sgs; i++)
    for (size_t j = 0; j < sizeof ss / sizeof *ss; j++) {
      double b, c;
      const double want = thomson_max_re(sgs[i], ss[j], &b, &c);
      if (fabs(b) < 1e-3 || fabs(c) < 1e-3 || fabs(b * b - 4 * c) < 1e-3)
        continue;
      const int stable = b > 0 && c > 0 && b * b - 4 * c > 0;
      char deck[800];
      snprintf(deck, sizeof deck, GG_DECK, 100 * sgs[i], ss[j] * wo, "");
      tcase t;
      coning_summary *s = run_text(&t, deck);
      CHECK(s != NULL, "Thomson sigma %g s %g", sgs[i], ss[j]);
      if (s) {
        n++, nst += stable;
        const char *v = res_text(s, "verdict");
        CHECK(!strcmp(v, stable ? "marginal" : "unstable"),
              "Thomson sigma %g s %g: %s, R5.2 %s", sgs[i], ss[j], v,
              stable ? "stable" : "unstable");
        const double got = stable ? 0.0 : res_num(s, "max_re") / wo;
        if (!stable) {
          CHECK_ABS(got, want, 1e-8);
          worst = fmax(worst, fabs(got - want));
        }
        coning_summary_free(s);
      }
      tcase_close(&t);
    }
  printf("Thomson chart: %d points (%d stable), max Re / w_o within %.2g of "
         "the quartic\n",
         n, nst, worst);
  CHECK(n >= 50, "%d points", n);
  /* the map */
  const size_t nx = 60, ny = 60;
  const double s0 = 0.2, s1 = 2.0, q0 = -6, q1 = 6; /* sigma <= 2: rigid */
  size_t fst = 0, fun = 0;
  for (size_t iy = 0; iy < ny; iy++)
    for (size_t ix = 0; ix < nx; ix++) {
      const double sg = s0 + (s1 - s0) * (double)ix / (double)(nx - 1);
      const double sp = q0 + (q1 - q0) * (double)iy / (double)(ny - 1);
      double b, c;
      thomson_max_re(sg, sp, &b, &c);
      if (b > 0 && c > 0 && b * b - 4 * c > 0)
        fst++;
      else
        fun++;
    }
  char run[300], deck[900];
  snprintf(run, sizeof run,
           "run: {map_x: J33, map_x_from: %g, map_x_to: %g, map_x_n: %zu, "
           "map_y: \"initial.w[2]\", map_y_from: %g, map_y_to: %g, map_y_n: "
           "%zu}\n",
           100 * s0, 100 * s1, nx, q0 * wo, q1 * wo, ny);
  snprintf(deck, sizeof deck, GG_DECK, 150.0, 0.5 * wo, run);
  tcase t;
  coning_summary *s = run_text(&t, deck);
  CHECK(s != NULL, "Thomson map");
  if (s) {
    printf("Thomson map %zu x %zu: %g marginal, %g unstable, %g failed "
           "(R5.2: %zu stable, %zu unstable)\n",
           nx, ny, res_num(s, "map_marginal"), res_num(s, "map_unstable"),
           res_num(s, "map_failed"), fst, fun);
    CHECK(res_num(s, "map_marginal") == (double)fst, "stable cells");
    CHECK(res_num(s, "map_unstable") == (double)fun, "unstable cells");
    coning_summary_free(s);
  }
  tcase_close(&t);
}

/* ---- periodic: a damper on a rotor, off its axis ------------------------ */

/* examples/spinner/dual_spin_dampers.yaml (seed 002's vehicle: a despun
 * platform with a spring-mass, a ring across the rotor's axis): the ring
 * turns with the rotor, so the platform-coordinate linearisation is
 * periodic (1 s, 60 rpm) and linear_stability takes the Floquet path. The
 * platform damper's term outweighs the prolate rotor's (R4.2): stable,
 * the sign of the criterion; zero multipliers |H|, the rotor's momentum
 * and the phase (3). The energy sink is the limit as both dampers shrink
 * (x 1e-2): |ratio - 1| < 1e-2 (first order in their size). */
#define DUAL_DECK                                                              \
  "model: spinner\nparameters:\n  mass: \"53.7 slug\"\n  J11: \"1800 slug "    \
  "ft^2\"\n  J22: \"1800 slug ft^2\"\n  J33: \"760 slug ft^2\"\n  rotors:\n"   \
  "    - {name: rotor, axis: [0, 0, 1], C: \"360 slug ft^2\", spin: \"60 "     \
  "rpm\"}\n  dampers:\n    - {type: spring_mass, on: platform, at: [0, 0, "    \
  "\"13.5 ft\"], axis: [1, 0, 0], mass: \"%.17g slug\", k: \"%.17g N/m\", c: " \
  "\"%.17g N s/m\"}\n    - {type: ring, on: rotor, at: [0, 0, \"-2 ft\"], "    \
  "axis: [1, 0, 0], beta: \"%.17g kg m^2\", gamma: \"%.17g N m s/rad\"}\n"     \
  "initial:\n  w: [0, 0, 0]\nanalysis: linear_stability\n"
static void test_floquet(void)
{
  double ratio[2] = {NAN, NAN};
  for (int sz = 0; sz < 2; sz++) {
    const double f = sz ? 1e-2 : 1;
    char deck[1200];
    snprintf(deck, sizeof deck, DUAL_DECK, 0.1 * f, 13.13 * f, 0.876 * f,
             0.2 * f, 0.3 * f);
    tcase t;
    coning_summary *s = run_text(&t, deck);
    CHECK(s != NULL, "dual spin x %g", f);
    if (s) {
      CHECK_REL(res_num(s, "period"), 1.0, 1e-12);
      CHECK(!strcmp(res_text(s, "verdict"), "stable"), "dual spin: %s",
            res_text(s, "verdict"));
      CHECK(res_num(s, "zero_roots") == 3, "zero roots %g",
            res_num(s, "zero_roots"));
      CHECK(res_num(s, "sink_sign_agrees") == 1, "sign");
      ratio[sz] = res_num(s, "sink_ratio");
      printf("dual spin x %g (Floquet): nutation Re %.6g, energy sink %.6g, "
             "ratio %.6g, orbit closure %.2g\n",
             f, res_num(s, "nutation_re"), res_num(s, "sink_sigma"), ratio[sz],
             res_num(s, "residual"));
      coning_summary_free(s);
    }
    tcase_close(&t);
  }
  CHECK(fabs(ratio[1] - 1) < 1e-2, "small dampers: ratio %g", ratio[1]);
}

/* ---- refused ------------------------------------------------------------ */

static void test_refused(void)
{
  static const char *const cases[][2] = {
      {"  torques:\n    - {type: constant, value: [0, 0, 1]}\n",
       "parameters.torques[0]"},
      {"  rotors:\n    - {name: r, axis: [0, 0, 1], C: 1, spin: 10, "
       "friction: 0.1}\n",
       "parameters.rotors[0]"},
  };
  for (size_t k = 0; k < 2; k++) {
    char deck[600];
    snprintf(deck, sizeof deck,
             "model: spinner\nparameters:\n  J11: 100\n  J22: 100\n  J33: "
             "150\n%sinitial:\n  w: [0, 0, 1]\nanalysis: linear_stability\n",
             cases[k][0]);
    tcase t;
    CHECK(tcase_open(&t, deck) == 0, "deck %zu: %s", k, t.err.msg);
    coning_summary *s = run_case(&t);
    CHECK(s == NULL && t.err.code == CONING_EINPUT, "refused %zu", k);
    CHECK(strstr(t.err.msg, cases[k][1]) != NULL, "key %s in: %s", cases[k][1],
          t.err.msg);
    if (s) coning_summary_free(s);
    tcase_close(&t);
  }
}

/* Motor laws' steady states: a constant torque against friction (Omega =
 * g0/c), a speed loop with an integrator (Omega = the command, the
 * integrator holding c Omega), one with proportional and lag branches only
 * (Omega = (g0 + (kp + k) cmd)/(c + kp + k)): each exact, so the model's
 * own equations give zero rates there (residual below 1e-12 of the
 * coordinates' sizes per characteristic time). */
static void test_motors(void)
{
  static const char *const motor[] = {
      "motor: {law: constant, torque: 0.3}",
      "motor: {law: speed, kp: 2, ki: 0.2}",
      "motor: {law: speed, kp: 2, k_lag: 1, tau_lag: 0.5}"};
  for (int k = 0; k < 3; k++) {
    char deck[800];
    snprintf(deck, sizeof deck,
             "model: spinner\nparameters:\n  J11: 120\n  J22: 100\n  J33: "
             "70\n  rotors:\n    - {name: wheel, axis: [0, 1, 0], C: 0.5, "
             "spin: 30, friction: 0.01, %s}\n  dampers:\n    - {type: slug, "
             "J: 0.5, nu: 0.3}\n  cone_axis: [0, 1, 0]\ninitial:\n  w: [0, "
             "0.5, 0]\nanalysis: linear_stability\n",
             motor[k]);
    tcase t;
    coning_summary *s = run_text(&t, deck);
    CHECK(s != NULL, "motor %d", k);
    if (s) {
      CHECK(res_num(s, "residual") < 1e-12, "motor %d: residual %g", k,
            res_num(s, "residual"));
      CHECK(!strcmp(res_text(s, "verdict"), "stable"), "motor %d: %s", k,
            res_text(s, "verdict"));
      coning_summary_free(s);
    }
    tcase_close(&t);
  }
}

int main(void)
{
  coning_init();
  test_major_axis();
  test_explorer();
  test_likins();
  test_wheel();
  test_thomson();
  test_floquet();
  test_motors();
  test_refused();
  return check_report("spinner_linstab_test");
}
