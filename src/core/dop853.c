/* src/core/dop853.c -- Dormand-Prince 8(5,3) with 7th-order dense output.
 *
 * The method: the explicit 12-stage pair of order 8 of Dormand & Prince
 * (Prince & Dormand 1981, J. Comp. Appl. Math. 7, revised as "DOP853") with
 * the 5th- and 3rd-order embedded estimators combined as in Hairer,
 * Norsett & Wanner, Solving ODEs I (2nd ed. 1993), Sect. II.10 (DOP853):
 *   err = |h| E5^2 / sqrt(E5^2 + 0.01 E3^2)
 * (E5, E3 the weighted norms of the two estimates), and the continuous
 * extension of Sect. II.6 of order 7 from 3 extra stages (c = 0.1, 0.2,
 * 7/9), in Hairer's nested form
 *   y(t0 + s h) = r1 + s (r2 + (1-s) (r3 + s (r4 + (1-s) (r5 + s (r6 +
 *                 (1-s) (r7 + s r8))))))
 * (multiplied out per stage vector in coning_dop853_dense). The
 * coefficients are the published ones (the book's DOP853 tables, as
 * distributed with Hairer's dop853.f), compared digit by digit with the
 * independent transcription in scipy (integrate/_ivp/dop853_coefficients.py);
 * tests/dop853_test.c measures the orders of the step (8) and of the
 * extension (7, local error h^8) on Kepler's problem.
 *
 * Why this and not the alternatives (issue 15, measured):
 * - GSL's rk8pd has no continuous extension: integrate.c filled every sample
 *   inside a step by a fresh step from the step's start, 13 evaluations a
 *   sample; on the despin deck (dt_out 0.02 s) 84 % of the evaluations
 *   served samples. Here a step with samples costs 12 + 3 evaluations.
 * - SUNDIALS ARKODE (Debian libsundials-dev 6.4) interpolates with Hermite
 *   or Lagrange polynomials of degree at most 5 (ARK_INTERP_MAX_DEGREE)
 *   from stored values and derivatives: for an 8th-order step that is an
 *   O(h^6) interpolation error against the step's O(h^9), not bounded by
 *   the tolerance unless the steps are cut to the sample grid (today's
 *   cost). Its Debian package also pulls the PETSc, hypre and MPI
 *   development packages into the build.
 * - rk8pd's RK8(7)13M with a continuous extension from the literature
 *   (Bogacki & Shampine 1990) would need its extra stages transcribed from
 *   a paper at hand; DOP853's are in the book, and scipy uses the same.
 *
 * Interpolation error, measured with bench/integ_bench --dense-check (every
 * sample against one step of the method from the same step start to the
 * sample time, in units of the deck's atol + rtol |y|, the stepper at the
 * deck's tolerance / 16 as integrate.c runs it): gyrostat worst 0.05,
 * missile_6dof 0.50, flexible jets 0.51, Kepler (the test) 0.56; despin
 * 1.85 at 8 of 15000 samples, the flexible unbalance deck 6.7 at 4 of
 * 3000 (components near zero, where atol rules). At Hairer's tolerance
 * itself (no factor) it is 0.9-14 x tol: the factor integrate.c applies
 * for accuracy (see there) is what brings it below.
 *
 * Step-size control: Hairer's controller, h_new = h / fac with
 *   fac = clamp(err^(1/8 - 0.2 beta) / err_prev^beta / safe, 1/6, 3),
 * for beta > 0 the PI controller of Gustafsson in Hairer's form (Solving
 * ODEs II, Sect. IV.2; "Lund stabilisation" in dop853.f); no growth
 * directly after a rejection. beta = 0.04 (measured on the despin,
 * missile_6dof, gyrostat and AE-C decks: rejected steps 18 -> 10 % on
 * despin, 7 -> 2 % on missile_6dof, for 1 % more rhs evaluations in all
 * than beta = 0; rk8pd under GSL's standard control rejected 24 and 11 %).
 * The weighted error norm is the largest component by default, as GSL's
 * standard control, so that tolerances stay per component (Hairer's RMS
 * norm is available). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "coning/dop853.h"

/* nodes c_i */
static const double c2 = 0.526001519587677318785587544488e-01,
                    c3 = 0.789002279381515978178381316732e-01,
                    c4 = 0.118350341907227396726757197510e+00,
                    c5 = 0.281649658092772603273242802490e+00,
                    c6 = 0.333333333333333333333333333333e+00, c7 = 0.25,
                    c8 = 0.307692307692307692307692307692e+00,
                    c9 = 0.651282051282051282051282051282e+00, c10 = 0.6,
                    c11 = 0.857142857142857142857142857142e+00, c14 = 0.1,
                    c15 = 0.2, c16 = 0.777777777777777777777777777778e+00;

/* 8th-order weights b_i (b2..b5 = 0) */
static const double b1 = 5.42937341165687622380535766363e-2,
                    b6 = 4.45031289275240888144113950566e0,
                    b7 = 1.89151789931450038304281599044e0,
                    b8 = -5.8012039600105847814672114227e0,
                    b9 = 3.1116436695781989440891606237e-1,
                    b10 = -1.52160949662516078556178806805e-1,
                    b11 = 2.01365400804030348374776537501e-1,
                    b12 = 4.47106157277725905176885569043e-2;

/* 3rd-order estimator: b - bhh on stages 1, 9, 12 */
static const double bhh1 = 0.244094488188976377952755905512e+00,
                    bhh2 = 0.733846688281611857341361741547e+00,
                    bhh3 = 0.220588235294117647058823529412e-01;

/* 5th-order estimator e_i */
static const double er1 = 0.1312004499419488073250102996e-01,
                    er6 = -0.1225156446376204440720569753e+01,
                    er7 = -0.4957589496572501915214079952e+00,
                    er8 = 0.1664377182454986536961530415e+01,
                    er9 = -0.3503288487499736816886487290e+00,
                    er10 = 0.3341791187130174790297318841e+00,
                    er11 = 0.8192320648511571246570742613e-01,
                    er12 = -0.2235530786388629525884427845e-01;

/* the coupling coefficients a_ij of stages 2..12 */
static const double a21 = 5.26001519587677318785587544488e-2,
                    a31 = 1.97250569845378994544595329183e-2,
                    a32 = 5.91751709536136983633785987549e-2,
                    a41 = 2.95875854768068491816892993775e-2,
                    a43 = 8.87627564304205475450678981324e-2,
                    a51 = 2.41365134159266685502369798665e-1,
                    a53 = -8.84549479328286085344864962717e-1,
                    a54 = 9.24834003261792003115737966543e-1,
                    a61 = 3.7037037037037037037037037037e-2,
                    a64 = 1.70828608729473871279604482173e-1,
                    a65 = 1.25467687566822425016691814123e-1,
                    a71 = 3.7109375e-2,
                    a74 = 1.70252211019544039314978060272e-1,
                    a75 = 6.02165389804559606850219397283e-2,
                    a76 = -1.7578125e-2,
                    a81 = 3.70920001185047927108779319836e-2,
                    a84 = 1.70383925712239993810214054705e-1,
                    a85 = 1.07262030446373284651809199168e-1,
                    a86 = -1.53194377486244017527936158236e-2,
                    a87 = 8.27378916381402288758473766002e-3,
                    a91 = 6.24110958716075717114429577812e-1,
                    a94 = -3.36089262944694129406857109825e0,
                    a95 = -8.68219346841726006818189891453e-1,
                    a96 = 2.75920996994467083049415600797e1,
                    a97 = 2.01540675504778934086186788979e1,
                    a98 = -4.34898841810699588477366255144e1,
                    a101 = 4.77662536438264365890433908527e-1,
                    a104 = -2.48811461997166764192642586468e0,
                    a105 = -5.90290826836842996371446475743e-1,
                    a106 = 2.12300514481811942347288949897e1,
                    a107 = 1.52792336328824235832596922938e1,
                    a108 = -3.32882109689848629194453265587e1,
                    a109 = -2.03312017085086261358222928593e-2,
                    a111 = -9.3714243008598732571704021658e-1,
                    a114 = 5.18637242884406370830023853209e0,
                    a115 = 1.09143734899672957818500254654e0,
                    a116 = -8.14978701074692612513997267357e0,
                    a117 = -1.85200656599969598641566180701e1,
                    a118 = 2.27394870993505042818970056734e1,
                    a119 = 2.49360555267965238987089396762e0,
                    a1110 = -3.0467644718982195003823669022e0,
                    a121 = 2.27331014751653820792359768449e0,
                    a124 = -1.05344954667372501984066689879e1,
                    a125 = -2.00087205822486249909675718444e0,
                    a126 = -1.79589318631187989172765950534e1,
                    a127 = 2.79488845294199600508499808837e1,
                    a128 = -2.85899827713502369474065508674e0,
                    a129 = -8.87285693353062954433549289258e0,
                    a1210 = 1.23605671757943030647266201528e1,
                    a1211 = 6.43392746015763530355970484046e-1;

/* the 3 stages of the continuous extension (stage 13 is f(t0 + h, y1)) */
static const double a141 = 5.61675022830479523392909219681e-2,
                    a147 = 2.53500210216624811088794765333e-1,
                    a148 = -2.46239037470802489917441475441e-1,
                    a149 = -1.24191423263816360469010140626e-1,
                    a1410 = 1.5329179827876569731206322685e-1,
                    a1411 = 8.20105229563468988491666602057e-3,
                    a1412 = 7.56789766054569976138603589584e-3,
                    a1413 = -8.298e-3,
                    a151 = 3.18346481635021405060768473261e-2,
                    a156 = 2.83009096723667755288322961402e-2,
                    a157 = 5.35419883074385676223797384372e-2,
                    a158 = -5.49237485713909884646569340306e-2,
                    a1511 = -1.08347328697249322858509316994e-4,
                    a1512 = 3.82571090835658412954920192323e-4,
                    a1513 = -3.40465008687404560802977114492e-4,
                    a1514 = 1.41312443674632500278074618366e-1,
                    a161 = -4.28896301583791923408573538692e-1,
                    a166 = -4.69762141536116384314449447206e0,
                    a167 = 7.68342119606259904184240953878e0,
                    a168 = 4.06898981839711007970213554331e0,
                    a169 = 3.56727187455281109270669543021e-1,
                    a1613 = -1.39902416515901462129418009734e-3,
                    a1614 = 2.9475147891527723389556272149e0,
                    a1615 = -9.15095847217987001081870187138e0;

/* dense-output coefficients d_mj of r5..r8 (m = 4..7; stages 1, 6..16) */
static const double d41 = -0.84289382761090128651353491142e+01,
                    d46 = 0.56671495351937776962531783590e+00,
                    d47 = -0.30689499459498916912797304727e+01,
                    d48 = 0.23846676565120698287728149680e+01,
                    d49 = 0.21170345824450282767155149946e+01,
                    d410 = -0.87139158377797299206789907490e+00,
                    d411 = 0.22404374302607882758541771650e+01,
                    d412 = 0.63157877876946881815570249290e+00,
                    d413 = -0.88990336451333310820698117400e-01,
                    d414 = 0.18148505520854727256656404962e+02,
                    d415 = -0.91946323924783554000451984436e+01,
                    d416 = -0.44360363875948939664310572000e+01,
                    d51 = 0.10427508642579134603413151009e+02,
                    d56 = 0.24228349177525818288430175319e+03,
                    d57 = 0.16520045171727028198505394887e+03,
                    d58 = -0.37454675472269020279518312152e+03,
                    d59 = -0.22113666853125306036270938578e+02,
                    d510 = 0.77334326684722638389603898808e+01,
                    d511 = -0.30674084731089398182061213626e+02,
                    d512 = -0.93321305264302278729567221706e+01,
                    d513 = 0.15697238121770843886131091075e+02,
                    d514 = -0.31139403219565177677282850411e+02,
                    d515 = -0.93529243588444783865713862664e+01,
                    d516 = 0.35816841486394083752465898540e+02,
                    d61 = 0.19985053242002433820987653617e+02,
                    d66 = -0.38703730874935176555105901742e+03,
                    d67 = -0.18917813819516756882830838328e+03,
                    d68 = 0.52780815920542364900561016686e+03,
                    d69 = -0.11573902539959630126141871134e+02,
                    d610 = 0.68812326946963000169666922661e+01,
                    d611 = -0.10006050966910838403183860980e+01,
                    d612 = 0.77771377980534432092869265740e+00,
                    d613 = -0.27782057523535084065932004339e+01,
                    d614 = -0.60196695231264120758267380846e+02,
                    d615 = 0.84320405506677161018159903784e+02,
                    d616 = 0.11992291136182789328035130030e+02,
                    d71 = -0.25693933462703749003312586129e+02,
                    d76 = -0.15418974869023643374053993627e+03,
                    d77 = -0.23152937917604549567536039109e+03,
                    d78 = 0.35763911791061412378285349910e+03,
                    d79 = 0.93405324183624310003907691704e+02,
                    d710 = -0.37458323136451633156875139351e+02,
                    d711 = 0.10409964950896230045147246184e+03,
                    d712 = 0.29840293426660503123344363579e+02,
                    d713 = -0.43533456590011143754432175058e+02,
                    d714 = 0.96324553959188282948394950600e+02,
                    d715 = -0.39177261675615439165231486172e+02,
                    d716 = -0.14972683625798562581422125276e+03;

/* The loops over the state vector read the stage vectors and write another
 * (never one they read): tell the compiler so, that it vectorises them
 * without run-time alias checks. */
#if defined(__clang__)
#define IVDEP _Pragma("clang loop vectorize(assume_safety)")
#elif defined(__GNUC__)
#define IVDEP _Pragma("GCC ivdep")
#else
#define IVDEP
#endif

struct coning_dop853 {
  size_t n;
  coning_dop853_opts o;
  double expo1;  /* 1/8 - 0.2 beta */
  double facold; /* err of the last accepted step (>= 1e-4) */
  int have_f;    /* k[0] holds f(t, y) at the current point */
  int fsal;      /* k[12] holds f at the end of the last step: swap in */
  int reject;    /* the last trial was rejected */
  int dense;     /* k[13..15] hold the extension's stages of the last step */
  int stepped;   /* a step has been accepted since the reset */
  double t_old, t_new, h_old;
  unsigned long nfev, nacc, nrej;
  double *k[16]; /* stages 1..16 as k[0..15]; k[12] = f(t_new, y_new) */
  double *y0, *y1, *yt, *bk; /* step start, end, stage argument, sum b k */
  double *mem;
};

void coning_dop853_opts_default(coning_dop853_opts *o)
{
  memset(o, 0, sizeof *o);
  o->rtol = 1e-10;
  o->atol = 1e-12;
  o->safe = 0.9;
  o->fac_min = 1.0 / 3.0;
  o->fac_max = 6.0;
  o->beta = CONING_DOP853_BETA_DEFAULT;
  o->norm = CONING_DOP853_NORM_MAX;
}

void coning_dop853_free(coning_dop853 *s)
{
  if (!s) return;
  free(s->mem);
  free(s);
}

coning_dop853 *coning_dop853_alloc(size_t dim, const coning_dop853_opts *o,
                                   coning_err *err)
{
  if (!(o->rtol > 0) || !(o->atol >= 0) || !(o->hmax >= 0) ||
      !(o->safe >= 0 && o->safe <= 1) ||
      !(o->fac_min >= 0 && o->fac_min <= 1) ||
      !(o->fac_max == 0 || o->fac_max >= 1) ||
      !(o->beta >= 0 && o->beta < 0.2) ||
      (o->norm != CONING_DOP853_NORM_MAX &&
       o->norm != CONING_DOP853_NORM_RMS)) {
    coning_errf(err, CONING_EINPUT,
                "dop853: need rtol > 0, atol >= 0, hmax >= 0, 0 <= safe <= 1, "
                "0 <= fac_min <= 1, fac_max 0 or >= 1, 0 <= beta < 0.2 and a "
                "known norm (got rtol %g, atol %g, hmax %g, safe %g, fac_min "
                "%g, fac_max %g, beta %g, norm %d)",
                o->rtol, o->atol, o->hmax, o->safe, o->fac_min, o->fac_max,
                o->beta, o->norm);
    return NULL;
  }
  coning_dop853 *s = calloc(1, sizeof *s);
  if (!s) goto nomem;
  const size_t n = dim ? dim : 1;
  s->n = dim;
  s->o = *o;
  if (s->o.safe == 0) s->o.safe = 0.9;
  if (s->o.fac_min == 0) s->o.fac_min = 1.0 / 3.0;
  if (s->o.fac_max == 0) s->o.fac_max = 6.0;
  s->expo1 = 1.0 / 8.0 - 0.2 * s->o.beta;
  if (!(s->mem = calloc(20 * n, sizeof(double)))) goto nomem;
  double *m = s->mem;
  for (int i = 0; i < 16; i++, m += n)
    s->k[i] = m;
  s->y0 = m, m += n;
  s->y1 = m, m += n;
  s->yt = m, m += n;
  s->bk = m;
  coning_dop853_reset(s);
  return s;
nomem:
  coning_dop853_free(s);
  coning_errf(err, CONING_ENOMEM, "dop853: out of memory");
  return NULL;
}

void coning_dop853_reset(coning_dop853 *s)
{
  s->have_f = s->fsal = s->reject = s->dense = s->stepped = 0;
  s->facold = 1e-4;
}

void coning_dop853_counts(const coning_dop853 *s, unsigned long *nfev,
                          unsigned long *accepted, unsigned long *rejected)
{
  if (nfev) *nfev = s->nfev;
  if (accepted) *accepted = s->nacc;
  if (rejected) *rejected = s->nrej;
}

void coning_dop853_last_step(const coning_dop853 *s, double *t_old,
                             double *t_new)
{
  if (t_old) *t_old = s->t_old;
  if (t_new) *t_new = s->t_new;
}

static double weight(const coning_dop853 *s, double y0, double y1)
{
  return s->o.atol + s->o.rtol * fmax(fabs(y0), fabs(y1));
}

/* Hairer's starting step (Solving ODEs I, Sect. II.4): h from |y|/|f|,
 * then from an estimate of the second derivative by one Euler step, so that
 * h^8 max(|f'|, |f|) ~ 0.01. One evaluation. */
static int hinit(coning_dop853 *s, coning_ode_fn f, void *ctx, double t,
                 const double y[], double *h_out)
{
  const size_t n = s->n;
  const double *f0 = s->k[0];
  double *y1 = s->k[1], *f1 = s->k[2];
  double dnf = 0, dny = 0;
  for (size_t i = 0; i < n; i++) {
    const double sk = s->o.atol + s->o.rtol * fabs(y[i]);
    dnf += (f0[i] / sk) * (f0[i] / sk);
    dny += (y[i] / sk) * (y[i] / sk);
  }
  double h = (dnf <= 1e-10 || dny <= 1e-10) ? 1e-6 : 0.01 * sqrt(dny / dnf);
  if (s->o.hmax > 0) h = fmin(h, s->o.hmax);
  for (size_t i = 0; i < n; i++)
    y1[i] = y[i] + h * f0[i];
  int st = f(t + h, y1, f1, ctx);
  s->nfev++;
  if (st) return st;
  double der2 = 0;
  for (size_t i = 0; i < n; i++) {
    const double sk = s->o.atol + s->o.rtol * fabs(y[i]);
    const double d = (f1[i] - f0[i]) / sk;
    der2 += d * d;
  }
  der2 = sqrt(der2) / h;
  const double der12 = fmax(fabs(der2), sqrt(dnf));
  const double h1 =
      der12 <= 1e-15 ? fmax(1e-6, 1e-3 * h) : pow(0.01 / der12, 1.0 / 8.0);
  h = fmin(100 * h, h1);
  if (s->o.hmax > 0) h = fmin(h, s->o.hmax);
  *h_out = h;
  return GSL_SUCCESS;
}

/* Stages 2..12 of a trial step of size h from (t, y), k[0] = f(t, y);
 * bk = sum b_i k_i and y1 = y + h bk. */
static int stages(coning_dop853 *s, coning_ode_fn f, void *ctx, double t,
                  double h, const double *y)
{
  const size_t n = s->n;
  double *const *k = s->k, *yt = s->yt;
  const double *k1 = k[0];
  double *k2 = k[1], *k3 = k[2], *k4 = k[3], *k5 = k[4], *k6 = k[5], *k7 = k[6],
         *k8 = k[7], *k9 = k[8], *k10 = k[9], *k11 = k[10], *k12 = k[11];
  int st;
  size_t i;
#define STAGE(c, kout, expr)                                                   \
  do {                                                                         \
    IVDEP                                                                      \
    for (i = 0; i < n; i++)                                                    \
      yt[i] = y[i] + h * (expr);                                               \
    st = f(t + (c)*h, yt, kout, ctx);                                          \
    s->nfev++;                                                                 \
    if (st) return st;                                                         \
  } while (0)
  STAGE(c2, k2, a21 * k1[i]);
  STAGE(c3, k3, a31 * k1[i] + a32 * k2[i]);
  STAGE(c4, k4, a41 * k1[i] + a43 * k3[i]);
  STAGE(c5, k5, a51 * k1[i] + a53 * k3[i] + a54 * k4[i]);
  STAGE(c6, k6, a61 * k1[i] + a64 * k4[i] + a65 * k5[i]);
  STAGE(c7, k7, a71 * k1[i] + a74 * k4[i] + a75 * k5[i] + a76 * k6[i]);
  STAGE(c8, k8,
        a81 * k1[i] + a84 * k4[i] + a85 * k5[i] + a86 * k6[i] + a87 * k7[i]);
  STAGE(c9, k9,
        a91 * k1[i] + a94 * k4[i] + a95 * k5[i] + a96 * k6[i] + a97 * k7[i] +
            a98 * k8[i]);
  STAGE(c10, k10,
        a101 * k1[i] + a104 * k4[i] + a105 * k5[i] + a106 * k6[i] +
            a107 * k7[i] + a108 * k8[i] + a109 * k9[i]);
  STAGE(c11, k11,
        a111 * k1[i] + a114 * k4[i] + a115 * k5[i] + a116 * k6[i] +
            a117 * k7[i] + a118 * k8[i] + a119 * k9[i] + a1110 * k10[i]);
  STAGE(1.0, k12,
        a121 * k1[i] + a124 * k4[i] + a125 * k5[i] + a126 * k6[i] +
            a127 * k7[i] + a128 * k8[i] + a129 * k9[i] + a1210 * k10[i] +
            a1211 * k11[i]);
#undef STAGE
  for (i = 0; i < n; i++) {
    s->bk[i] = b1 * k1[i] + b6 * k6[i] + b7 * k7[i] + b8 * k8[i] + b9 * k9[i] +
               b10 * k10[i] + b11 * k11[i] + b12 * k12[i];
    s->y1[i] = y[i] + h * s->bk[i];
  }
  return GSL_SUCCESS;
}

/* The combined error estimate of the trial step (<= 1: accept). */
static double error_norm(const coning_dop853 *s, double h, const double *y)
{
  const size_t n = s->n;
  double *const *k = s->k;
  const double *k1 = k[0], *k6 = k[5], *k7 = k[6], *k8 = k[7], *k9 = k[8],
               *k10 = k[9], *k11 = k[10], *k12 = k[11];
  double e5 = 0, e3 = 0;
  const int rms = s->o.norm == CONING_DOP853_NORM_RMS;
  for (size_t i = 0; i < n; i++) {
    const double sk = weight(s, y[i], s->y1[i]);
    const double x3 =
        (s->bk[i] - bhh1 * k1[i] - bhh2 * k9[i] - bhh3 * k12[i]) / sk;
    const double x5 =
        (er1 * k1[i] + er6 * k6[i] + er7 * k7[i] + er8 * k8[i] + er9 * k9[i] +
         er10 * k10[i] + er11 * k11[i] + er12 * k12[i]) /
        sk;
    if (rms) {
      e3 += x3 * x3, e5 += x5 * x5;
    } else {
      e3 = fmax(e3, x3 * x3), e5 = fmax(e5, x5 * x5);
    }
  }
  /* squares throughout: err = |h| E5^2 / sqrt(E5^2 + 0.01 E3^2) */
  double den = e5 + 0.01 * e3;
  if (den <= 0.0) den = 1.0;
  if (rms) den *= (double)(n ? n : 1);
  return fabs(h) * e5 / sqrt(den);
}

int coning_dop853_apply(coning_dop853 *s, coning_ode_fn f, void *ctx, double *t,
                        double t1, double *h, double y[])
{
  const size_t n = s->n;
  const coning_dop853_opts *o = &s->o;
  int st;
  if (s->fsal) { /* f at the end of the last step starts this one */
    double *tmp = s->k[0];
    s->k[0] = s->k[12], s->k[12] = tmp;
    s->fsal = 0;
    s->stepped = 0; /* the last step's stages are being overwritten */
  }
  if (!s->have_f) {
    if ((st = f(*t, y, s->k[0], ctx))) {
      s->nfev++;
      return st;
    }
    s->nfev++;
    s->have_f = 1;
  }
  if (!(*h > 0) && (st = hinit(s, f, ctx, *t, y, h))) return st;
  const double facc1 = 1.0 / o->fac_min, facc2 = 1.0 / o->fac_max;
  for (;;) {
    double hh = *h;
    if (o->hmax > 0 && hh > o->hmax) hh = o->hmax;
    if (0.1 * hh <= fabs(*t) * DBL_EPSILON || !(hh > 0)) return GSL_FAILURE;
    const double h_prop = hh;
    int last = 0;
    if (*t + 1.01 * hh >= t1) hh = t1 - *t, last = 1;
    st = stages(s, f, ctx, *t, hh, y);
    double err = st ? NAN : error_norm(s, hh, y);
    if (st == GSL_EBADFUNC) return st;
    if (!st && err <= 1.0) {
      const double tn = last ? t1 : *t + hh;
      /* f at the step's end: the next step's first stage (FSAL) */
      st = f(tn, s->y1, s->k[12], ctx);
      s->nfev++;
      if (st == GSL_EBADFUNC) return st;
    }
    if (st || !(err <= 1.0)) {
      /* rejected: by the estimate, or a failed / non-finite evaluation */
      s->nrej++;
      s->reject = 1;
      if (st || !isfinite(err))
        *h = 0.5 * hh;
      else
        *h = hh / fmin(facc1, pow(err, s->expo1) / o->safe);
      continue;
    }
    /* accepted */
    double fac = pow(err, s->expo1) / pow(s->facold, o->beta) / o->safe;
    fac = fmax(facc2, fmin(facc1, fac));
    double hnew = hh / fac;
    if (s->reject) hnew = fmin(hnew, hh);
    if (last && hh < h_prop) hnew = fmax(hnew, h_prop); /* cut to land */
    if (o->hmax > 0) hnew = fmin(hnew, o->hmax);
    s->facold = fmax(err, 1e-4);
    s->reject = 0;
    s->t_old = *t;
    s->t_new = last ? t1 : *t + hh;
    s->h_old = hh;
    memcpy(s->y0, y, n * sizeof *y);
    memcpy(y, s->y1, n * sizeof *y);
    *t = s->t_new;
    *h = hnew;
    s->fsal = 1;
    s->dense = 0;
    s->stepped = 1;
    s->nacc++;
    return GSL_SUCCESS;
  }
}

/* The 3 extra stages of the continuous extension of the last step. */
static int prepare_dense(coning_dop853 *s, coning_ode_fn f, void *ctx)
{
  const size_t n = s->n;
  const double h = s->h_old, t = s->t_old, *y = s->y0;
  double *const *k = s->k, *yt = s->yt;
  const double *k1 = k[0], *k6 = k[5], *k7 = k[6], *k8 = k[7], *k9 = k[8],
               *k10 = k[9], *k11 = k[10], *k12 = k[11], *k13 = k[12];
  double *k14 = k[13], *k15 = k[14], *k16 = k[15];
  int st;
  size_t i;
#define STAGE(c, kout, expr)                                                   \
  do {                                                                         \
    IVDEP                                                                      \
    for (i = 0; i < n; i++)                                                    \
      yt[i] = y[i] + h * (expr);                                               \
    st = f(t + (c)*h, yt, kout, ctx);                                          \
    s->nfev++;                                                                 \
    if (st) return st;                                                         \
  } while (0)
  STAGE(c14, k14,
        a141 * k1[i] + a147 * k7[i] + a148 * k8[i] + a149 * k9[i] +
            a1410 * k10[i] + a1411 * k11[i] + a1412 * k12[i] + a1413 * k13[i]);
  STAGE(c15, k15,
        a151 * k1[i] + a156 * k6[i] + a157 * k7[i] + a158 * k8[i] +
            a1511 * k11[i] + a1512 * k12[i] + a1513 * k13[i] + a1514 * k14[i]);
  STAGE(c16, k16,
        a161 * k1[i] + a166 * k6[i] + a167 * k7[i] + a168 * k8[i] +
            a169 * k9[i] + a1613 * k13[i] + a1614 * k14[i] + a1615 * k15[i]);
#undef STAGE
  s->dense = 1;
  return GSL_SUCCESS;
}

/* Hairer's nested form, multiplied out (e_m the products of s = theta and
 * s1 = 1 - s):
 *   y(s) = y0 + e0 dy + e1 r3 + e2 r4 + e3 r5 + e4 r6 + e5 r7 + e6 r8,
 *   e0..e6 = s, s s1, s^2 s1, s^2 s1^2, s^3 s1^2, s^3 s1^3, s^4 s1^3,
 * with dy = y1 - y0, r3 = h k1 - dy, r4 = 2 dy - h (k1 + k13) and
 * r5..r8 = h sum_j d_mj k_j. Collected per stage vector, a sample costs
 * 13 multiply-adds per component and nothing is formed per step: cheaper
 * than forming r5..r8 (48 per component) unless a step holds more than 8
 * samples. */
int coning_dop853_dense(coning_dop853 *s, coning_ode_fn f, void *ctx, double t,
                        double y[])
{
  const size_t n = s->n;
  if (!s->stepped) return GSL_EINVAL; /* no step to interpolate */
  /* the ends exactly: the stepped-to values, not the polynomial's round-off */
  if (t == s->t_new) {
    memcpy(y, s->y1, n * sizeof *y);
    return GSL_SUCCESS;
  }
  if (t == s->t_old) {
    memcpy(y, s->y0, n * sizeof *y);
    return GSL_SUCCESS;
  }
  int st;
  if (!s->dense && (st = prepare_dense(s, f, ctx))) return st;
  const double h = s->h_old, th = (t - s->t_old) / h, th1 = 1.0 - th;
  const double e1 = th * th1, e2 = th * e1, e3 = e2 * th1, e4 = e3 * th,
               e5 = e4 * th1, e6 = e5 * th;
  /* weights of the stage vectors k1, k6..k16, times h */
  static const double D[4][12] = {
      {d41, d46, d47, d48, d49, d410, d411, d412, d413, d414, d415, d416},
      {d51, d56, d57, d58, d59, d510, d511, d512, d513, d514, d515, d516},
      {d61, d66, d67, d68, d69, d610, d611, d612, d613, d614, d615, d616},
      {d71, d76, d77, d78, d79, d710, d711, d712, d713, d714, d715, d716}};
  double w[12];
  for (int j = 0; j < 12; j++)
    w[j] = h * (e3 * D[0][j] + e4 * D[1][j] + e5 * D[2][j] + e6 * D[3][j]);
  w[0] += h * (e1 - e2); /* k1: from r3 and r4 */
  w[8] -= h * e2;        /* k13: from r4 */
  const double cd = th - e1 + 2 * e2;
  double *const *k = s->k;
  const double *y0 = s->y0, *y1 = s->y1, *k1 = k[0], *k6 = k[5], *k7 = k[6],
               *k8 = k[7], *k9 = k[8], *k10 = k[9], *k11 = k[10], *k12 = k[11],
               *k13 = k[12], *k14 = k[13], *k15 = k[14], *k16 = k[15];
  IVDEP
  for (size_t i = 0; i < n; i++)
    y[i] = y0[i] + cd * (y1[i] - y0[i]) + w[0] * k1[i] + w[1] * k6[i] +
           w[2] * k7[i] + w[3] * k8[i] + w[4] * k9[i] + w[5] * k10[i] +
           w[6] * k11[i] + w[7] * k12[i] + w[8] * k13[i] + w[9] * k14[i] +
           w[10] * k15[i] + w[11] * k16[i];
  return GSL_SUCCESS;
}
