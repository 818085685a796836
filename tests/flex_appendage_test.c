/* tests/flex_appendage_test.c -- appendage data for seed 002: the lumped-
 * mass cantilever generator against Euler-Bernoulli beam theory (analytic
 * frequencies, second-order convergence in n, exact static deflections),
 * Phi^T M Phi = E and Phi^T K Phi = sigma^2, the degenerate-pair alignment,
 * rigid properties, the representative baseline, the modal-data file
 * (round trip, the three forms, units, Hz) and its error messages. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <gsl/gsl_linalg.h>
#include "check.h"
#include "coning/appendage.h"
#include "coning/deck.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define SLUG 14.593902937206364
#define SF2  CONING_SLUG_FT2

/* Euler-Bernoulli clamped-free roots beta_k L (cos cosh = -1) */
static const double BL1 = 1.8751040687119611, BL2 = 4.6940911329741746;

static double freq_of(const coning_appendage *a, const char *label)
{
  for (size_t k = 0; k < a->nmodes; k++)
    if (!strcmp(coning_appendage_label(a, k), label)) return a->sigma[k];
  return NAN;
}

static void uniform(coning_cantilever *c, size_t n)
{
  coning_cantilever_defaults(c);
  c->n = n;
  c->nmodes = 8;
  c->length = 2.385;
  c->mass = 3.7;
  c->EI_z = 41.3;       /* deflection along y = b1 */
  c->EI_y = 41.3 * 1.7; /* along z = b2 */
  c->GJ = 1.79e-3;      /* torsion between the 2nd bending pair */
  c->EA = 1e6;
  c->rho_a = 1e-3; /* rotary inertia (rho/L)^2 ~ 1e-7: Euler-Bernoulli */
}

static void test_analytic(void)
{
  coning_err e = {0};
  const size_t ns[3] = {10, 20, 40};
  double ey[3], ey2[3], ez[3], et[3];
  for (int q = 0; q < 3; q++) {
    coning_cantilever c;
    uniform(&c, ns[q]);
    coning_appendage *a = NULL;
    CHECK_OK(coning_appendage_cantilever(&a, &c, &e), &e);
    if (!a) return;
    const double mL3 = c.mass * pow(c.length, 3);
    const double wy1 = BL1 * BL1 * sqrt(c.EI_z / mL3);
    const double wy2 = BL2 * BL2 * sqrt(c.EI_z / mL3);
    const double wz1 = BL1 * BL1 * sqrt(c.EI_y / mL3);
    /* uniform shaft, polar inertia per length m rho_a^2 / L */
    const double wt =
        M_PI / 2 * sqrt(c.GJ / (c.mass * c.rho_a * c.rho_a * c.length));
    ey[q] = freq_of(a, "bend_1") / wy1 - 1;
    ey2[q] = freq_of(a, "bend_1#2") / wy2 - 1;
    ez[q] = freq_of(a, "bend_2") / wz1 - 1;
    et[q] = freq_of(a, "torsion") / wt - 1;
    /* dsygv vectors are M-orthonormal to rounding; 1e-12 allows the
     * conditioning of the stiff axial modes */
    CHECK(a->ortho_err < 1e-12, "n %zu: Phi^T M Phi - E = %g", ns[q],
          a->ortho_err);
    /* Phi^T K Phi = diag(sigma^2): the frequencies belong to the shapes */
    const size_t dim = 6 * c.n, N = a->nmodes;
    double *K = malloc(dim * dim * sizeof *K),
           *M = malloc(dim * dim * sizeof *M);
    CHECK_OK(coning_cantilever_assemble(&c, K, M, &e), &e);
    double worst = 0;
    for (size_t k = 0; k < N; k++)
      for (size_t l = 0; l < N; l++) {
        double s = 0;
        for (size_t g = 0; g < dim; g++)
          for (size_t h = 0; h < dim; h++)
            s += a->phi[g * N + k] * K[g * dim + h] * a->phi[h * N + l];
        double want = k == l ? a->sigma[k] * a->sigma[k] : 0.0;
        worst = fmax(worst, fabs(s - want) / (a->sigma[k] * a->sigma[l]));
      }
    /* 1e-8: the axial stiffness EA/l is ~1e8 times the bending terms, so
     * a residual 1e-16 of it shows at 1e-8 of sigma^2 */
    CHECK(worst < 1e-8, "n %zu: Phi^T K Phi - sigma^2 = %g", ns[q], worst);
    free(K);
    free(M);
    coning_appendage_free(a);
  }
  /* Midpoint lumping converges at second order: error(n) ~ C/n^2 with
   * C = +0.036 (bend 1), -0.56 (bend 1, 2nd mode), -0.103 (torsion),
   * measured when the test was written (the same constants at n = 10, 20,
   * 40: the asymptotic regime). Bound each at n = 40 by 1.5 C/n^2, and the
   * observed order log2(err(n)/err(2n)) to [1.8, 2.2]. */
  CHECK(fabs(ey[2]) < 1.5 * 0.036 / 1600, "bend_1 n=40 rel err %g", ey[2]);
  CHECK(fabs(ez[2]) < 1.5 * 0.036 / 1600, "bend_2 n=40 rel err %g", ez[2]);
  CHECK(fabs(ey2[2]) < 1.5 * 0.56 / 1600, "bend_1#2 n=40 rel err %g", ey2[2]);
  CHECK(fabs(et[2]) < 1.5 * 0.103 / 1600, "torsion n=40 rel err %g", et[2]);
  for (int q = 0; q < 2; q++) {
    double oy = log2(ey[q] / ey[q + 1]), ot = log2(et[q] / et[q + 1]);
    CHECK(oy > 1.8 && oy < 2.2, "bend_1 convergence order %g (n=%zu)", oy,
          ns[q]);
    CHECK(ot > 1.8 && ot < 2.2, "torsion convergence order %g (n=%zu)", ot,
          ns[q]);
  }
}

/* Static deflections by K u = f: cubic Euler-Bernoulli elements are exact
 * for nodal loads, so a load at the last sub-body's centre x = L - l/2
 * gives F x^3/(3 EI), T x/GJ and F x/EA to the rounding of the Cholesky
 * solve (condition ~1e8 here: 1e-8). Beam along b2 (local y = b3, z =
 * b1), root offset, to exercise the axis permutation. */
static void test_static(void)
{
  coning_err e = {0};
  coning_cantilever c;
  coning_cantilever_defaults(&c);
  c.n = 9;
  c.axis = 2;
  c.r0[0] = 0.37, c.r0[1] = -1.2, c.r0[2] = 0.55;
  c.length = 3.1;
  c.mass = 5.3;
  c.EI_y = 123.0, c.EI_z = 47.0, c.GJ = 29.0, c.EA = 9.1e4;
  c.rho_a = 0.05;
  const size_t n = c.n, dim = 6 * n;
  double *K = malloc(dim * dim * sizeof *K), *M = malloc(dim * dim * sizeof *M);
  CHECK_OK(coning_cantilever_assemble(&c, K, M, &e), &e);
  gsl_matrix_view Kv = gsl_matrix_view_array(K, dim, dim);
  CHECK(gsl_linalg_cholesky_decomp1(&Kv.matrix) == 0, "K positive definite");
  const double x = c.length - 0.5 * c.length / (double)n;
  struct {
    int dof;
    double want;
  } load[4] = {{2, x * x * x / (3 * c.EI_z)}, /* local y = b3: EI_z */
               {0, x * x * x / (3 * c.EI_y)}, /* local z = b1: EI_y */
               {4, x / c.GJ},                 /* torque about the axis b2 */
               {1, x / c.EA}};                /* axial b2 */
  for (int q = 0; q < 4; q++) {
    gsl_vector *b = gsl_vector_calloc(dim), *u = gsl_vector_alloc(dim);
    gsl_vector_set(b, 6 * (n - 1) + (size_t)load[q].dof, 1.0);
    gsl_linalg_cholesky_solve(&Kv.matrix, b, u);
    CHECK_REL(gsl_vector_get(u, 6 * (n - 1) + (size_t)load[q].dof),
              load[q].want, 1e-8);
    gsl_vector_free(b);
    gsl_vector_free(u);
  }
  /* the mass matrix is diagonal: m/n thrice, then the inertias */
  CHECK_REL(M[0], c.mass / (double)n, 1e-15);
  free(K);
  free(M);
}

/* Rigid properties are exact for any n (midpoint lumping + segment
 * inertias): mass centre L/2, transverse inertia about the root m L^2/3 +
 * m rho_t^2, plus the tip body by parallel axes. */
static void test_rigid(void)
{
  coning_err e = {0};
  coning_cantilever c;
  coning_cantilever_defaults(&c);
  c.n = 7;
  c.nmodes = 5;
  c.length = 1.93;
  c.mass = 2.71;
  c.EI_y = c.EI_z = 88.0;
  c.GJ = 31.0;
  c.rho_a = 0.11;
  c.tip_mass = 1.37, c.tip_J_axial = 0.21, c.tip_J_trans = 0.13;
  c.tip_offset = 0.17;
  c.r0[2] = 0.4;
  coning_appendage *a = NULL;
  CHECK_OK(coning_appendage_cantilever(&a, &c, &e), &e);
  if (!a) return;
  const double L = c.length, mb = c.mass, mt = c.tip_mass;
  const double xt = c.r0[2] + L + c.tip_offset, xb = c.r0[2] + L / 2;
  CHECK_REL(a->mass_total, mb + mt, 1e-15);
  CHECK_REL(a->first_moment[2], mb * xb + mt * xt, 1e-14);
  const double rt2 = c.rho_a * c.rho_a / 2, z0 = c.r0[2];
  const double Ib = mb * (z0 * z0 + z0 * L + L * L / 3) + mb * rt2;
  CHECK_REL(a->inertia_Q[0], Ib + mt * xt * xt + c.tip_J_trans, 1e-13);
  CHECK_REL(a->inertia_Q[4], a->inertia_Q[0], 1e-15);
  CHECK_REL(a->inertia_Q[8], mb * c.rho_a * c.rho_a + c.tip_J_axial, 1e-13);
  /* equal stiffnesses: the degenerate pair aligned with b1 then b2 */
  CHECK(!strcmp(coning_appendage_label(a, 0), "bend_1") &&
            !strcmp(coning_appendage_label(a, 1), "bend_2"),
        "labels %s %s", coning_appendage_label(a, 0),
        coning_appendage_label(a, 1));
  const size_t N = a->nmodes;
  CHECK(fabs(a->P[1 * N + 0]) < 1e-8 * fabs(a->P[0 * N + 0]),
        "mode 1 P2/P1 = %g", a->P[1 * N + 0] / a->P[0]);
  CHECK(fabs(a->P[0 * N + 1]) < 1e-8 * fabs(a->P[1 * N + 1]),
        "mode 2 P1/P2 = %g", a->P[1] / a->P[N + 1]);
  CHECK(a->P[0] > 0 && a->P[N + 1] > 0, "sign: tip moves along +b1, +b2");
  CHECK_REL(a->sigma[0], a->sigma[1], 1e-12);
  /* Bessel: modal participations cannot exceed the rigid values */
  double h1 = 0, p1 = 0;
  for (size_t k = 0; k < N; k++)
    h1 += a->H[k] * a->H[k], p1 += a->P[k] * a->P[k];
  CHECK(h1 <= a->inertia_Q[0] * (1 + 1e-12) && p1 <= a->mass_total,
        "participation %g of %g, %g of %g", h1, a->inertia_Q[0], p1,
        a->mass_total);
  coning_appendage_free(a);
}

static void test_baseline(coning_appendage **keep)
{
  coning_err e = {0};
  coning_appendage *a = NULL;
  CHECK_OK(coning_appendage_baseline(&a, &e), &e);
  if (!a) return;
  CHECK(a->n == 26 && a->nmodes == 3, "n %zu N %zu", a->n, a->nmodes);
  CHECK_REL(a->mass_total, 26.9 * SLUG, 1e-14); /* Table 1 */
  /* tuned frequencies (Table 1) through one exact rescale of EI, GJ and
   * Rayleigh-quotient refinement: 1e-10 */
  CHECK_REL(a->sigma[0], 2 * M_PI * 2.0, 1e-10);
  CHECK_REL(a->sigma[1], 2 * M_PI * 2.0, 1e-10);
  CHECK_REL(a->sigma[2], 2 * M_PI * 2.1, 1e-10);
  CHECK(!strcmp(coning_appendage_label(a, 0), "bend_1") &&
            !strcmp(coning_appendage_label(a, 1), "bend_2") &&
            !strcmp(coning_appendage_label(a, 2), "torsion"),
        "baseline labels");
  for (int k = 0; k < 3; k++)
    CHECK_REL(a->delta[k], 0.01, 1e-15);
  /* transverse inertia about Q = mu r3^2 of the simplified model */
  CHECK_REL(a->inertia_Q[0], CONING_FLEX_MU_R3SQ_SLUGFT2 * SF2, 1e-12);
  CHECK_REL(a->inertia_Q[8], (380.0 + 6.9 * 0.25) * SF2, 1e-12);
  CHECK(a->ortho_err < 1e-12, "ortho %g", a->ortho_err);
  CHECK(a->point_body == 25, "pointing body %zu", a->point_body);
  *keep = a;
}

/* The units system data files are read with (one per process, as the CLI
 * has). */
static coning_units *U;

static coning_appendage *load_text(const char *text, coning_err *e)
{
  coning_deck *d = NULL;
  coning_appendage *a = NULL;
  if (coning_deck_parse(&d, "app.yaml", text, strlen(text), e)) return NULL;
  coning_appendage_from_node(&a, d, coning_deck_root(d), U, e);
  coning_deck_free(d);
  return a;
}

static void expect_error(const char *text, const char *msg)
{
  coning_err e = {0};
  coning_appendage *a = load_text(text, &e);
  CHECK(!a && e.code == CONING_EINPUT && strstr(e.msg, msg),
        "expected error containing \"%s\", got code %d \"%s\"", msg, e.code,
        e.msg);
  coning_appendage_free(a);
}

static void test_files(const coning_appendage *base)
{
  coning_err e = {0};
  /* round trip through the explicit form */
  char path[] = "/tmp/coning_app_XXXXXX";
  int fd = mkstemp(path);
  CHECK(fd >= 0, "mkstemp");
  FILE *f = fdopen(fd, "w");
  CHECK_OK(coning_appendage_write(base, f, &e), &e);
  fclose(f);
  coning_appendage *b = NULL;
  CHECK_OK(coning_appendage_load(&b, path, NULL, U, &e), &e);
  unlink(path);
  if (b) {
    const size_t n = b->n, N = b->nmodes;
    double dm = 0, dp = 0, dph = 0;
    for (size_t i = 0; i < n; i++)
      dm = fmax(dm, fabs(b->mass[i] - base->mass[i]));
    for (size_t q = 0; q < 3 * N; q++)
      dp = fmax(dp, fabs(b->H[q] - base->H[q]) + fabs(b->P[q] - base->P[q]));
    for (size_t q = 0; q < 6 * n * N; q++)
      dph = fmax(dph, fabs(b->phi[q] - base->phi[q]));
    CHECK(dm == 0, "masses survive %%.17g exactly (%g)", dm);
    /* the loader renormalises each column: a few ulps */
    CHECK(dp < 1e-13 && dph < 1e-15, "round trip P,H %g phi %g", dp, dph);
    CHECK(b->sigma[2] == base->sigma[2], "sigma exact");
    CHECK(!strcmp(coning_appendage_label(b, 2), "torsion"), "label kept");
  }
  coning_appendage_free(b);
  /* the example files: cantilever form (units, Hz) equals the builtin up
   * to udunits2's rounded slug (14.5939 kg, 2e-7 relative) */
  const char *ex[3] = {
      CONING_SOURCE_DIR "/examples/flexible/appendage_baseline.yaml",
      CONING_SOURCE_DIR "/examples/flexible/appendage_baseline_modal.yaml",
      CONING_SOURCE_DIR "/examples/flexible/appendage_baseline_integrals.yaml"};
  /* the written files hold the builtin as computed on one machine; the
   * shapes are reproducible across BLAS kernels and thread counts only to
   * eps lambda_max/gap of their block, ~1e-10 (P measured 4e-10 apart
   * between OPENBLAS_NUM_THREADS settings): 1e-8 */
  const double tol[3] = {1e-6, 1e-8, 1e-8};
  for (int q = 0; q < 3; q++) {
    coning_appendage *x = NULL;
    CHECK_OK(coning_appendage_load(&x, ex[q], NULL, U, &e), &e);
    if (!x) continue;
    double dP = 0, dH = 0, sP = 0, sH = 0;
    for (size_t k = 0; k < 9; k++) {
      dP = fmax(dP, fabs(x->P[k] - base->P[k])),
      sP = fmax(sP, fabs(base->P[k]));
      dH = fmax(dH, fabs(x->H[k] - base->H[k])),
      sH = fmax(sH, fabs(base->H[k]));
    }
    /* both tuned to ~1e-12 (Rayleigh quotients) from inputs 2e-7 apart */
    for (size_t k = 0; k < 3; k++)
      CHECK_REL(x->sigma[k], base->sigma[k], 1e-10);
    CHECK(dP <= tol[q] * sP && dH <= tol[q] * sH, "%s: P, H differ by %g, %g",
          ex[q], dP / sP, dH / sH);
    CHECK_REL(x->inertia_Q[0], base->inertia_Q[0], tol[q]);
    CHECK_REL(x->mass_total, base->mass_total, tol[q]);
    coning_appendage_free(x);
  }
  /* relative path against a deck */
  {
    coning_appendage *x = NULL;
    CHECK_OK(coning_appendage_load(
                 &x, "appendage_solar_panel.yaml",
                 CONING_SOURCE_DIR "/examples/flexible/some_deck.yaml", U, &e),
             &e);
    if (x) {
      /* tune_z = 0.3 Hz (the paper's 0.3-Hz panels), axis b1: z = b3 */
      CHECK_REL(freq_of(x, "bend_3"), 2 * M_PI * 0.3, 1e-10);
      CHECK_REL(freq_of(x, "torsion"), 2 * M_PI * 1.0, 1e-10);
      /* slug: udunits2 has 14.5939 kg, the exact value is 14.5939029...:
       * 2e-7 either way */
      CHECK_REL(x->mass_total, 2.35 * SLUG, 1e-6);
    }
    coning_appendage_free(x);
  }
  /* explicit form with units, Hz, defaults; one body, two modes */
  {
    const char *t =
        "format: coning-appendage-1\n"
        "units: {mass: slug, length: ft}\n"
        "delta: 0.02\n"
        "bodies:\n"
        "  - {mass: 2, r: [0, 0, 3], inertia: [\"0 kg m^2\", 0, 0]}\n"
        "modes:\n"
        "  - {sigma: \"2 Hz\", shape: [[5, 0, 0, 0, 0, 0]]}\n"
        "  - {sigma: \"13 rad/s\", delta: 0.03, label: side,\n"
        "     shape: [0, -7, 0, 0, 0, 0]}\n";
    coning_appendage *x = load_text(t, &e);
    CHECK(x != NULL, "explicit: %s", e.msg);
    if (x) {
      double mu = 0, r3 = 3 * 0.3048;
      coning_units *u = coning_units_alloc(&e); /* the slug the core uses */
      coning_units_convert(u, 2.0, "slug", "kg", &mu, &e);
      coning_units_free(u);
      CHECK_REL(mu, 2 * SLUG, 1e-6);
      CHECK_REL(x->sigma[0], 4 * M_PI, 1e-15); /* "2 Hz" is 2 cycles/s */
      CHECK_REL(x->sigma[1], 13.0, 1e-15);
      CHECK_REL(x->delta[0], 0.02, 1e-15);
      CHECK_REL(x->delta[1], 0.03, 1e-15);
      CHECK(!strcmp(coning_appendage_label(x, 1), "side"), "label");
      CHECK(!strcmp(coning_appendage_label(x, 0), "trans_1"),
            "default label %s", coning_appendage_label(x, 0));
      /* normalised: phi = 1/sqrt(mu), so P = sqrt(mu), H2 = sqrt(mu) r3;
       * the -7 column flips sign: P2 = -sqrt(mu), H1 = +sqrt(mu) r3 */
      CHECK_REL(x->P[0], sqrt(mu), 1e-14);
      CHECK_REL(x->H[1 * 2 + 0], sqrt(mu) * r3, 1e-14);
      CHECK_REL(x->P[1 * 2 + 1], -sqrt(mu), 1e-14);
      CHECK_REL(x->H[0 * 2 + 1], sqrt(mu) * r3, 1e-14);
      CHECK_REL(x->inertia_Q[0], mu * r3 * r3, 1e-14);
    }
    coning_appendage_free(x);
  }
  /* builtin particle equals that form */
  {
    coning_appendage *x = NULL;
    CHECK_OK(coning_appendage_load(&x, "builtin:particle:29.1878:0.9144:12.57",
                                   NULL, U, &e),
             &e);
    if (x) {
      CHECK_REL(x->H[1 * 2 + 0], sqrt(29.1878) * 0.9144, 1e-14);
      CHECK_REL(x->H[0 * 2 + 1], -sqrt(29.1878) * 0.9144, 1e-14);
      CHECK(x->sigma[0] == 12.57 && x->delta[1] == 0, "particle sigma, delta");
    }
    coning_appendage_free(x);
    e.code = 0;
    CHECK(coning_appendage_load(&x, "builtin:particle:1:2", NULL, U, &e) ==
                  CONING_EINPUT &&
              strstr(e.msg, "builtin:particle:MU:R3:SIGMA"),
          "bad particle spec: %s", e.msg);
  }
  /* error messages: file:line:col, key, what was expected */
  expect_error("cantilever: {lenght: 2}\n",
               "app.yaml:1:14: cantilever.lenght: unknown key (did you mean "
               "\"length\"?)");
  expect_error("cantilever:\n  length: 2\n  mass: 3\n  rho_a: 0.1\n",
               "EI_y: expected a flexural rigidity in N m^2 (or tune_z)");
  expect_error("cantilever:\n  length: \"2 kg\"\n",
               "app.yaml:2:11: cantilever.length:");
  expect_error("bodies:\n  - {r: [0, 0, 1]}\nmodes:\n  - {sigma: 1, shape: "
               "[[1,0,0,0,0,0]]}\n",
               "app.yaml:2:5: bodies[0]: expected mass (kg) and r");
  expect_error("bodies:\n  - {mass: -1, r: [0, 0, 1]}\nmodes:\n  - {sigma: 1, "
               "shape: [[1,0,0,0,0,0]]}\n",
               "app.yaml:2:12: bodies[0].mass: expected a positive mass in kg");
  expect_error(
      "bodies:\n  - {mass: 1, r: [0, 0]}\nmodes:\n  - {sigma: 1, shape: "
      "[[1,0,0,0,0,0]]}\n",
      "app.yaml:2:18: bodies[0].r: expected a list of 3 numbers in m");
  expect_error("bodies:\n  - {mass: 1, r: [0, 0, 1]}\nmodes:\n  - {sigma: 1, "
               "shape: [[1,0,0,0,0]]}\n",
               "modes[0].shape[0]: expected a list of 6 numbers");
  expect_error("bodies:\n  - {mass: 1, r: [0, 0, 1]}\nmodes:\n"
               "  - {sigma: 1, shape: [[1,0,0,0,0,0]]}\n"
               "  - {sigma: 2, shape: [[1,1,0,0,0,0]]}\n",
               "not mass-orthonormal: |Phi^T M Phi - E| = 0.707 > 1e-06 at "
               "modes (1, 2)");
  expect_error("bodies:\n  - {mass: 1, r: [0, 0, 1]}\nmodes:\n"
               "  - {sigma: 2, shape: [[1,0,0,0,0,0]]}\n"
               "  - {sigma: 1, shape: [[0,1,0,0,0,0]]}\n",
               "mode 2: expected frequencies in ascending order");
  expect_error("bodies:\n  - {mass: 1, r: [0, 0, 1]}\nmodes:\n"
               "  - {sigma: \"-2 Hz\", shape: [[1,0,0,0,0,0]]}\n",
               "app.yaml:4:13: modes[0].sigma: expected a positive frequency");
  expect_error("bodies:\n  - {mass: 1, r: [0, 0, 1]}\nmodes:\n"
               "  - {sigma: 2, shape: [[\"1 m\",0,0,0,0,0]]}\n",
               "modes[0].shape[0][0]: expected a plain finite number");
  expect_error("bodies:\n  - {mass: 1, r: [0, 0, 1], inertia: [1, 2]}\nmodes:\n"
               "  - {sigma: 2, shape: [[1,0,0,0,0,0]]}\n",
               "bodies[0].inertia: expected 3 (J11 J22 J33)");
  expect_error("bodies:\n  - {mass: 1, r: [0, 0, 1], inertia: [1, 1, 5]}\n"
               "modes:\n  - {sigma: 2, shape: [[1,0,0,0,0,0]]}\n",
               "sub-body 1: inertia violates the triangle inequality");
  expect_error("bodies:\n  - {mass: 1, r: [0, 0, 1], inertia: [1, 1, -1]}\n"
               "modes:\n  - {sigma: 2, shape: [[1,0,0,0,0,0]]}\n",
               "sub-body 1: inertia is not positive semi-definite");
  expect_error("units: {mass: ft}\nbodies: []\n",
               "app.yaml:1:15: units.mass: expected a unit of mass");
  expect_error("format: coning-appendage-2\n",
               "format: expected coning-appendage-1");
  expect_error("name: x\n", "expected exactly one of bodies (with modes), "
                            "integrals (with modes) or cantilever, got 0");
  expect_error("bodys: []\n", "app.yaml:1:1: bodys: unknown key (did you mean "
                              "\"bodies\"?)");
  expect_error("integrals: {mass: 1, inertia_Q: [1, 1, 1], P: [[1], [0]], "
               "H: [[0], [1], [0]]}\nmodes:\n  - {sigma: 1}\n",
               "integrals.P: expected 3 rows");
  expect_error("cantilever: {length: 1, mass: 1, rho_a: 0.1, EI_y: 1, EI_z: 1,"
               " GJ: 1, n: 2, modes: 13}\n",
               "modes: expected 1 to 12 modes for 2 sub-bodies, got 13");
  e.code = 0;
  coning_appendage *x = NULL;
  CHECK(coning_appendage_load(&x, "/nonexistent/app.yaml", NULL, U, &e) != 0 &&
            strstr(e.msg, "/nonexistent/app.yaml"),
        "missing file: %s", e.msg);
}

static void test_api_errors(void)
{
  coning_err e = {0};
  CHECK(coning_appendage_alloc(3, 0, &e) == NULL && e.code == CONING_EINPUT,
        "zero modes");
  coning_cantilever c;
  coning_cantilever_defaults(&c);
  coning_appendage *a = NULL;
  CHECK(coning_appendage_cantilever(&a, &c, &e) == CONING_EINPUT &&
            strstr(e.msg, "length: expected a positive length in m"),
        "defaults need length: %s", e.msg);
  uniform(&c, 3);
  c.tip_J_trans = 1.0;
  CHECK(coning_appendage_cantilever(&a, &c, &e) == CONING_EINPUT &&
            strstr(e.msg, "inertia given without a tip mass"),
        "tip: %s", e.msg);
  coning_appendage_free(NULL);
}

/* Elastic-axis offset e (ea_offset, local y): a force applied at a
 * sub-body's reference point (its mass centre) acts at an arm e from the
 * elastic axis. Exact for the lumped beam (the offset is a rigid link at
 * every node): a unit force along z twists the tip by -e x/GJ and deflects
 * it by x^3/(3 EI_y) + e^2 x/GJ; a unit force along y deflects it by
 * x^3/(3 EI_z) and moves it axially by e x^2/(2 EI_z) (the node's slope
 * times the arm). Then the iterated tune, and its refusal when the
 * coupling splits the pair further than the targets allow. */
static void test_ea_offset(void)
{
  coning_err e = {0};
  coning_cantilever c;
  coning_cantilever_defaults(&c);
  c.n = 8;
  c.length = 2.3;
  c.mass = 4.1;
  c.EI_y = 61.0, c.EI_z = 37.0, c.GJ = 23.0, c.EA = 5e5;
  c.rho_a = 0.07;
  c.ea_offset = 0.13;
  const size_t n = c.n, dim = 6 * n;
  double *K = malloc(dim * dim * sizeof *K), *M = malloc(dim * dim * sizeof *M);
  CHECK_OK(coning_cantilever_assemble(&c, K, M, &e), &e);
  gsl_matrix_view Kv = gsl_matrix_view_array(K, dim, dim);
  CHECK(gsl_linalg_cholesky_decomp1(&Kv.matrix) == 0, "K positive definite");
  const double x = c.length - 0.5 * c.length / (double)n, ey = c.ea_offset;
  /* axis 3: local (x, y, z) = (b3, b1, b2); B DOFs u1 u2 u3 beta1..3 */
  const size_t tip = 6 * (n - 1);
  struct {
    int load, dof;
    double want;
  } cs[5] = {{1, 5, -ey * x / c.GJ},
             {1, 1, x * x * x / (3 * c.EI_y) + ey * ey * x / c.GJ},
             {0, 0, x * x * x / (3 * c.EI_z)},
             {0, 2, ey * x * x / (2 * c.EI_z)},
             {5, 5, x / c.GJ}};
  for (int q = 0; q < 5; q++) {
    gsl_vector *b = gsl_vector_calloc(dim), *u = gsl_vector_alloc(dim);
    gsl_vector_set(b, tip + (size_t)cs[q].load, 1.0);
    gsl_linalg_cholesky_solve(&Kv.matrix, b, u);
    /* the 1e-8 of test_static: a Cholesky solve of a 48-DOF system */
    CHECK_REL(gsl_vector_get(u, tip + (size_t)cs[q].dof), cs[q].want, 1e-8);
    gsl_vector_free(b);
    gsl_vector_free(u);
  }
  free(K);
  free(M);
  /* tuned with the coupling: the pair lands on its targets */
  c.n = 20;
  c.nmodes = 4;
  c.EI_y = c.GJ = NAN;
  c.tune_z = 3.0, c.tune_torsion = 4.5;
  c.ea_offset = 0.005;
  coning_appendage *a = NULL;
  CHECK_OK(coning_appendage_cantilever(&a, &c, &e), &e);
  if (a) {
    int got = 0;
    for (size_t k = 0; k < a->nmodes; k++)
      got += fabs(a->sigma[k] / 3.0 - 1) < 1e-9 ||
             fabs(a->sigma[k] / 4.5 - 1) < 1e-9;
    CHECK(got == 2, "tuned pair: %d of 2 frequencies on target", got);
    coning_appendage_free(a);
  }
  /* 3.0/3.1 is closer than a 0.02-m offset lets the pair come (1.31 for
   * this slender section, radius of gyration 0.07 m) */
  c.tune_torsion = 3.1;
  c.ea_offset = 0.02;
  CHECK(coning_appendage_cantilever(&a, &c, &e) == CONING_EINPUT &&
            strstr(e.msg, "cannot be"),
        "strong coupling: %s", e.msg);
}

int main(void)
{
  coning_init();
  coning_err ue;
  U = coning_units_alloc(&ue);
  test_analytic();
  test_static();
  test_rigid();
  test_ea_offset();
  coning_appendage *base = NULL;
  test_baseline(&base);
  if (base) test_files(base);
  coning_appendage_free(base);
  test_api_errors();
  coning_units_free(U);
  return check_report("flex_appendage");
}
