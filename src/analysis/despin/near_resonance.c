/* near_resonance.c: analysis `near_resonance` -- the near-resonant
 * motion of the despin spacecraft for zero motor torque (seed 001 Sec. VI,
 * "Some Quantitative Results for the T = 0 Case"), from the averaged
 * initial state of a despin_averaged deck:
 *  - theory (order-1 averaging, Eqs. 35-44): C*, K, d_j, the quartic and
 *    its roots, the class of motion (Fig. 7), k, K(k), lambda, the period
 *    T = 2K/(lambda H/A), theta-bar ranges of both modes, the high-frequency
 *    mode frequency;
 *  - second methods: direct integration of the averaged system (Eq. 32 and
 *    Eq. 32 + second-order terms), of the normal form (despin_normal, Eq.
 *    26) and of the exact equations (despin_exact, Eqs. 7-16), each mapped
 *    to averaged variables through the transformation (33); the period and
 *    the L1 range of each; the mean rate of phi + alpha of the exact motion
 *    (the high-frequency mode);
 *  - files: history.csv, phase_plane.csv (Fig. 8), surfaces.csv (Figs. 6-7,
 *    L1-L3 projections), and plots of each. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "coning/analysis.h"
#include "coning/despin.h"
#include "coning/despin_avg.h"
#include "coning/plot.h"
#include "coning/limits.h"

typedef struct {
  coning_run_settings run;
  int compare_normal, compare_exact, plots;
  double root_tol;
} nr_settings;

static const coning_param settings[] = {
    CONING_RUN_PARAMS(nr_settings, run),
    CONING_PARAM_BOOL(
        CONING_SEC_SETTINGS, nr_settings, compare_normal, "compare_normal", 1,
        "integrate the normal form (001 Eq. 26) from the same state"),
    CONING_PARAM_BOOL(
        CONING_SEC_SETTINGS, nr_settings, compare_exact, "compare_exact", 1,
        "integrate the exact equations (001 Eqs. 7-16) from the same state"),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, nr_settings, plots, "plots", 1,
                      "write PNG and SVG plots"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, nr_settings, root_tol, "root_tol",
                      "1", 1e-5, 0, 1e-2, CONING_F_GT_MIN,
                      "roots of Eq. (42) closer than this are double"),
};

enum { NSER = 6 }; /* elliptic, avg paper, avg second, normal, exact, theta */

typedef struct {
  const coning_despin_avg_params *pa; /* for the transformation */
  const coning_despin_params *pd;     /* exact/normal params */
  int kind;                           /* 0 averaged, 1 normal, 2 exact */
  double *t, *L1, *th, *y2;
  size_t n, cap;
  double y2prev, y2acc;
  size_t nfail; /* samples where Eq. (33) could not be inverted */
} hist;

static int sample(double t, const double y[], size_t dim, void *vc)
{
  hist *h = vc;
  double yb[4] = {y[0], 0, 0, 0}, yn[4];
  coning_err e;
  (void)dim;
  if (h->n >= h->cap) return CONING_STOP;
  if (h->kind == 0) {
    yb[0] = y[CONING_DESPIN_AVG_L1];
    h->th[h->n] = acos(yb[0]);
  } else {
    if (h->kind == 2)
      coning_despin_to_normal(h->pd, y, yn);
    else
      memcpy(yn, y, sizeof yn);
    h->th[h->n] = asin(fmin(1.0, yn[CONING_DESPIN_N_A]));
    if (coning_despin_avg_from_normal(h->pa, yn, yb, &e)) {
      /* no inverse here (eps too large): hold the last averaged value
       * (cos(theta) at the first sample), count it */
      yb[0] = h->n > 0
                  ? h->L1[h->n - 1]
                  : sqrt(1.0 - yn[CONING_DESPIN_N_A] * yn[CONING_DESPIN_N_A]);
      h->nfail++;
    }
    /* phi + alpha, unwrapped: its mean rate is the high-frequency mode */
    const double y2 = yn[CONING_DESPIN_N_PHI] + yn[CONING_DESPIN_N_ALPHA];
    if (h->n > 0) h->y2acc += remainder(y2 - h->y2prev, 2.0 * M_PI);
    h->y2prev = y2;
    h->y2[h->n] = h->y2acc;
  }
  h->t[h->n] = t;
  h->L1[h->n] = yb[0];
  h->n++;
  return 0;
}

static int integrate(const coning_model *m, void *p, const double *y0,
                     const nr_settings *s, hist *h, coning_err *err)
{
  coning_integ_opts o;
  coning_run_settings_opts(&s->run, &o);
  coning_integ *w = coning_integ_alloc(m, p, &o, err);
  if (!w) return err->code ? err->code : CONING_ENOMEM;
  coning_integ_stats st;
  int rc = coning_integ_run(w, y0, sample, h, NULL, &st, err);
  coning_integ_free(w);
  return rc == CONING_STOP ? CONING_OK : rc;
}

/* fixed points of the order-1 averaged flow on y1 = 0 and y1 = pi at
 * fixed C*: zeros of dy1/dtau (Eq. 32c) in L1, returned with their y1 */
static size_t fixed_points(const coning_despin_avg_params *p, double Cs,
                           double Lmin, double Lmax, double *Lf, double *yf,
                           size_t max)
{
  size_t nl = 0;
  for (int j = 0; j < 2; j++) {
    const double y1 = j ? M_PI : 0.0;
    double fprev = NAN, Lprev = NAN;
    for (int i = 0; i <= 4000 && nl < max; i++) {
      const double L = Lmin + (Lmax - Lmin) * i / 4000.0;
      double yb[4] = {L, Cs - L, y1, 0}, r[4];
      coning_despin_avg_rates(p, yb, r);
      if (i > 0 && (r[2] > 0) != (fprev > 0) && isfinite(fprev)) {
        double a = Lprev, b = L, fa = fprev;
        for (int it = 0; it < 80; it++) {
          const double c = 0.5 * (a + b);
          double yc[4] = {c, Cs - c, y1, 0}, rc[4];
          coning_despin_avg_rates(p, yc, rc);
          if ((rc[2] > 0) == (fa > 0))
            a = c, fa = rc[2];
          else
            b = c;
        }
        Lf[nl] = 0.5 * (a + b);
        yf[nl++] = y1;
      }
      fprev = r[2];
      Lprev = L;
    }
  }
  return nl;
}

/* Points of the phase-plane curve (40) of level K in the window: between
 * consecutive real roots of the level's quartic (42) where |cos y1| <= 1,
 * sampled as L = u + (v - u)(1 - cos(pi s))/2 so that the points are
 * evenly spread in y1 near the turning points (L - z ~ y1^2 there). */
static size_t phase_points(const coning_despin_avg_params *p, double Cs,
                           double K, double tol, double Lmin, double Lmax,
                           size_t nper, double *py1, double *pth)
{
  coning_despin_nr lv;
  coning_err e;
  double b[6];
  size_t nb = 0, n = 0;
  b[nb++] = Lmin;
  if (coning_despin_nr_from_integrals(p, Cs, K, 0.5 * (Lmin + Lmax), tol, &lv,
                                      &e) == CONING_OK)
    for (int i = 0; i < lv.nreal && i < 4; i++)
      if (lv.zr[i] > Lmin && lv.zr[i] < Lmax) b[nb++] = lv.zr[i];
  b[nb++] = Lmax;
  for (size_t i = 1; i < nb; i++) /* ascending */
    for (size_t j = i; j > 0 && b[j] < b[j - 1]; j--) {
      const double t = b[j];
      b[j] = b[j - 1];
      b[j - 1] = t;
    }
  for (size_t k = 0; k + 1 < nb; k++) {
    const double u = b[k], v = b[k + 1];
    if (!(v - u > 1e-12)) continue;
    const double cm = coning_despin_nr_cos_y1(p, Cs, K, 0.5 * (u + v));
    if (!(fabs(cm) <= 1.0)) continue;
    for (size_t i = 0; i < nper; i++) {
      const double L = u + (v - u) * 0.5 * (1.0 - cos(M_PI * i / (nper - 1.0)));
      const double cy = coning_despin_nr_cos_y1(p, Cs, K, L);
      const double y1 = acos(fmax(-1.0, fmin(1.0, cy))) * 180.0 / M_PI;
      for (int sg = -1; sg <= 1; sg += 2) {
        py1[n] = sg * y1;
        pth[n++] = acos(L) * 180.0 / M_PI;
      }
    }
  }
  return n;
}

static int write_curves(coning_job *job, const coning_despin_avg_params *p,
                        const coning_despin_nr *nr, const nr_settings *s,
                        coning_err *err)
{
  enum { NG = 1500, NLEV = 7, NFIX = 3, NPER = 400 };
  const double Cs = nr->Cstar;
  /* window: the theta-bar range of this level's real roots widened by its
   * own span on each side (0.2-20 deg without roots) */
  double Lmin = cos(20.0 * M_PI / 180.0), Lmax = cos(0.2 * M_PI / 180.0);
  if (nr->nreal >= 2) {
    const double th0 = acos(fmin(1.0, nr->zr[0]));
    const double th1 = acos(fmax(-1.0, nr->zr[nr->nreal - 1]));
    const double span = fmax(th1 - th0, 1e-3);
    Lmax = cos(fmax(0.2 * M_PI / 180.0, th0 - span));
    Lmin = cos(fmin(0.5 * M_PI, th1 + span));
  }
  double lev[NLEV], Lf[NFIX], yf[NFIX];
  char lab[NLEV][64];
  size_t nl = 0;
  lev[nl] = nr->Kc;
  snprintf(lab[nl++], sizeof lab[0], "this case: %s",
           nr->cls == CONING_NR_CIRC2 ? "two-mode circ."
                                      : coning_despin_nr_class_name(nr->cls));
  /* the fixed points: saddles give the separatrix level (Fig. 7d, Fig. 8),
   * centres the equilibria; the classification names which */
  const size_t nf = fixed_points(p, Cs, Lmin, Lmax, Lf, yf, NFIX);
  int cls[NFIX];
  double Kf[NFIX], Ksep = nr->Kc;
  for (size_t j = 0; j < nf; j++) {
    coning_despin_nr fx;
    coning_err e;
    Kf[j] = coning_despin_avg_hamiltonian(p, Lf[j], Cs - Lf[j], yf[j]);
    cls[j] = coning_despin_nr_solve(p, Lf[j], Cs - Lf[j], yf[j], s->root_tol,
                                    &fx, &e) == CONING_OK
                 ? fx.cls
                 : CONING_NR_IMAGINARY;
    if (cls[j] == CONING_NR_SEPARATRIX) Ksep = Kf[j];
  }
  for (size_t j = 0; j < nf; j++) {
    /* a centre's own level is a single point: draw the level halfway to
     * the separatrix's (libration or circulation close to the centre) */
    const int sep = cls[j] == CONING_NR_SEPARATRIX;
    lev[nl] = sep ? Kf[j] : Kf[j] + 0.5 * (Ksep - Kf[j]);
    snprintf(lab[nl++], sizeof lab[0], "%s %.2f deg, y1 %s",
             sep ? "separatrix, saddle" : "near centre",
             acos(Lf[j]) * 180.0 / M_PI, yf[j] == 0.0 ? "0" : "180");
  }
  /* fill with levels spread over the K range of the window */
  double kmin = INFINITY, kmax = -INFINITY;
  for (int i = 0; i <= 200; i++)
    for (int j = 0; j <= 16; j++) {
      const double L = Lmin + (Lmax - Lmin) * i / 200.0;
      const double K =
          coning_despin_avg_hamiltonian(p, L, Cs - L, M_PI * j / 16);
      kmin = fmin(kmin, K), kmax = fmax(kmax, K);
    }
  const size_t nfix = nl;
  for (size_t j = 1; nl < NLEV; j++, nl++) {
    lev[nl] = kmin + (kmax - kmin) * j / (double)(NLEV + 1 - nfix);
    snprintf(lab[nl], sizeof lab[0], "%s", j == 1 ? "other levels of K" : "");
  }
  /* phase plane (Fig. 8, Eq. 40) and L1-L3 projections (Figs. 6-7) */
  const size_t npp = 2 * 4 * NPER; /* up to 4 intervals, two signs */
  double *buf =
      malloc(sizeof(double) * ((size_t)NLEV * (2 * npp + 2 * NG) + 4 * NG));
  if (!buf) return coning_errf(err, CONING_ENOMEM, "near_resonance: memory");
  size_t np[NLEV], ns[NLEV];
  double *px[NLEV], *py[NLEV], *sx[NLEV], *sy[NLEV];
  static const char *const names[] = {"level",     "K",  "L1",
                                      "theta_bar", "y1", "L3"};
  static const char *const units[] = {"1", "1", "1", "deg", "deg", "1"};
  coning_csv *pc = NULL, *sc = NULL;
  double thlo = INFINITY, thhi = -INFINITY;
  int rc =
      coning_csv_open(job->out, "phase_plane.csv", 6, names, units, &pc, err);
  if (!rc)
    rc = coning_csv_open(job->out, "surfaces.csv", 6, names, units, &sc, err);
  for (size_t l = 0; l < nl && !rc; l++) {
    px[l] = buf + l * (2 * npp + 2 * NG), py[l] = px[l] + npp;
    sx[l] = py[l] + npp, sy[l] = sx[l] + NG;
    ns[l] = 0;
    for (int i = 0; i < NG && !rc; i++) {
      const double L = Lmin + (Lmax - Lmin) * i / (NG - 1.0);
      const double L3 = coning_despin_nr_L3(p, Cs, lev[l], L);
      if (fabs(L3) < 0.5) {
        sx[l][ns[l]] = L, sy[l][ns[l]++] = L3;
        double row[6] = {(double)l, lev[l], L, acos(L) * 180 / M_PI, NAN, L3};
        rc = coning_csv_row(sc, row, err);
      }
    }
    np[l] = phase_points(p, Cs, lev[l], s->root_tol, Lmin, Lmax, NPER, px[l],
                         py[l]);
    for (size_t i = 0; i < np[l] && !rc; i++) {
      const double L = cos(py[l][i] * M_PI / 180.0);
      thlo = fmin(thlo, py[l][i]), thhi = fmax(thhi, py[l][i]);
      double row[6] = {
          (double)l, lev[l],
          L,         py[l][i],
          px[l][i],  sqrt(1.0 - L * L) * cos(px[l][i] * M_PI / 180.0)};
      rc = coning_csv_row(pc, row, err);
    }
  }
  if (!rc) rc = coning_csv_commit(pc, err), pc = NULL;
  if (!rc) rc = coning_csv_commit(sc, err), sc = NULL;
  if (pc) coning_csv_discard(pc);
  if (sc) coning_csv_discard(sc);
  if (!rc && s->plots) {
    coning_figure f;
    memset(&f, 0, sizeof f);
    f.npanels = 1;
    f.height = 700;
    f.panel[0] = (coning_panel){
        .title = "phase plane (001 Eq. 40, Fig. 8): level curves of K (38d)",
        .xlabel = "y1-bar = phi-bar - alpha-bar (deg)",
        .ylabel = "theta-bar = acos(L1) (deg)"};
    for (size_t l = 0; l < nl; l++)
      f.panel[0].series[l] =
          (coning_series){px[l], py[l], np[l], lab[l][0] ? lab[l] : NULL, 1};
    f.panel[0].nseries = nl;
    f.panel[0].xmin = -180, f.panel[0].xmax = 180;
    if (thhi > thlo) { /* headroom above the curves for the legend */
      f.panel[0].ymin = fmax(0.0, thlo - 0.05 * (thhi - thlo));
      f.panel[0].ymax = thhi + 0.75 * (thhi - thlo);
    }
    rc = coning_plot_write(&f, job->out, "phase_plane", err);
    if (!rc) {
      /* the circle L1^2 + L3^2 = 1 as one closed dashed line (upper half
       * out to L1 = 1, lower half back), so that it takes one series */
      double *cx = buf + (size_t)NLEV * (2 * npp + 2 * NG), *cy = cx + 2 * NG;
      const double xmax = Lmax + 0.6 * (Lmax - Lmin), Lc = fmin(1.0, xmax);
      for (int i = 0; i < NG; i++) {
        const double L = Lmin + (Lc - Lmin) * i / (NG - 1.0);
        cx[i] = cx[2 * NG - 1 - i] = L;
        cy[i] = sqrt(fmax(0.0, 1.0 - L * L));
        cy[2 * NG - 1 - i] = -cy[i];
      }
      memset(&f, 0, sizeof f);
      f.npanels = 1;
      f.height = 700;
      f.panel[0] = (coning_panel){
          .title = "L1-L3 projections of the surfaces (37) and the sphere "
                   "(39) (001 Figs. 6-7)",
          .xlabel = "L1 = cos(theta-bar)  (the band on the right holds the "
                    "legend)",
          .ylabel = "L3"};
      for (size_t l = 0; l < nl; l++)
        f.panel[0].series[l] =
            (coning_series){sx[l], sy[l], ns[l], lab[l][0] ? lab[l] : NULL, 0};
      f.panel[0].series[nl] =
          (coning_series){cx, cy, 2 * NG, "unit sphere (39) at L2 = 0", 2};
      f.panel[0].nseries = nl + 1;
      f.panel[0].xmin = Lmin;
      f.panel[0].xmax = xmax;
      f.panel[0].ymin = -0.4, f.panel[0].ymax = 0.4;
      rc = coning_plot_write(&f, job->out, "surfaces", err);
    }
  }
  free(buf);
  return rc;
}

/* Centred moving average of x over w samples, applied twice (a triangular
 * window): removes the high-frequency mode (period ~ w samples) that the
 * first-order transformation (33) leaves in L1-bar at eps = 0.4. tmp holds
 * n values. */
static void smooth2(double *x, double *tmp, size_t n, size_t w)
{
  if (w < 2 || n < 2 * w) return;
  const size_t hw = w / 2;
  for (int pass = 0; pass < 2; pass++) {
    /* prefix sums in tmp[0..n]: tmp[i] = x[0] + ... + x[i-1] */
    double acc = 0.0;
    for (size_t i = 0; i < n; i++) {
      const double xi = x[i];
      tmp[i] = acc;
      acc += xi;
    }
    const double total = acc;
    for (size_t i = 0; i < n; i++) {
      const size_t lo = i >= hw ? i - hw : 0;
      const size_t hi = i + hw + 1 < n ? i + hw + 1 : n; /* exclusive */
      const double shi = hi < n ? tmp[hi] : total;
      x[i] = (shi - tmp[lo]) / (double)(hi - lo);
    }
    /* x now holds averages computed from tmp, which still held the
     * previous pass's sums: consistent because x[i] is written only after
     * tmp[lo], tmp[hi] are read, and tmp is not modified in the loop */
  }
}

static int nr_run(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  const nr_settings *s = c->s;
  const coning_despin_avg_params *p = c->p;
  coning_summary *S = job->summary;
  double yb[4];
  int rc = c->model->init(p, yb, err);
  if (rc) return rc;
  coning_despin_nr nr;
  rc = coning_despin_nr_solve(p, yb[0], yb[1], yb[2], s->root_tol, &nr, err);
  if (rc) return rc;
  /* ---- theory ---- */
  coning_summary_result(S, "Cstar", nr.Cstar, "1", "C* = L1 + x2 (Eq. 35)");
  coning_summary_result(S, "K", nr.Kc, "1", "script-K (Eq. 38d)");
  coning_summary_result(S, "d0", nr.d0 * p->A, "1", "A d0 (Eq. 38a, C*^2)");
  coning_summary_result(S, "d1", nr.d1 * p->A, "1", "A d1 (Eq. 38b)");
  coning_summary_result(S, "d2", nr.d2 * p->A, "1", "A d2 (Eq. 38c)");
  coning_summary_result_array(S, "quartic_a", nr.a, 5, "1");
  coning_summary_result_array(S, "roots_re", nr.zr, 4, "1");
  coning_summary_result_array(S, "roots_im", nr.zi, 4, "1");
  coning_summary_result_text(S, "motion", coning_despin_nr_class_name(nr.cls));
  coning_summary_result(S, "mode", nr.mode, "1",
                        "1: upper interval (nutation), 2: lower");
  coning_summary_result(S, "k", nr.k, "1", "elliptic modulus");
  coning_summary_result(S, "K_k", nr.K, "1", "K(k)");
  coning_summary_result(S, "lambda", nr.lambda, "1", "Eq. (43) lambda");
  coning_summary_result(S, "period_theory", nr.T_s, "s",
                        "T = 2K/(lambda H/A) (form 43) or 4K/(...) (44)");
  const double r2d = 180.0 / M_PI;
  coning_summary_result(S, "theta_min_upper", nr.theta_min[0] * r2d, "deg",
                        "nutation mode");
  coning_summary_result(S, "theta_max_upper", nr.theta_max[0] * r2d, "deg",
                        NULL);
  coning_summary_result(S, "theta_min_lower", nr.theta_min[1] * r2d, "deg",
                        "low-frequency mode");
  coning_summary_result(S, "theta_max_lower", nr.theta_max[1] * r2d, "deg",
                        NULL);
  coning_summary_result(S, "w_hf_paper_max_root", nr.w_hf_paper[0], "rad/s",
                        "2 H Lambda_phi/A at the largest root");
  coning_summary_result(S, "w_hf_paper_min_root", nr.w_hf_paper[1], "rad/s",
                        "2 H Lambda_phi/A at the smallest root");
  coning_summary_result(S, "w_hf_hi", nr.w_hf[0], "rad/s",
                        "H (Lambda_phi + Lambda_alpha)/A at L1 max");
  coning_summary_result(S, "w_hf_lo", nr.w_hf[1], "rad/s", "at L1 min");
  coning_summary_result(S, "T_avoid",
                        coning_despin_T_avoid(p->eps, p->mu, p->C,
                                              550.0 * CONING_SLUG_FT2,
                                              200.0 * CONING_SLUG_FT2) /
                            CONING_FT_LBF,
                        "ft lbf",
                        "Eq. (45) with H x1max = 550, P_alpha max = 200 "
                        "ft-lb-s");
  /* ---- integrations ---- */
  size_t cap; /* checked: t_end/dt_out overflowed size_t (issue 16) */
  if (coning_sample_count(c, "run.dt_out", "run.t_end", s->run.t_end,
                          s->run.dt_out > 0 ? s->run.dt_out : 0.1, 4, &cap,
                          err))
    return err->code;
  double *mem = malloc(sizeof(double) * cap * 4 * 5);
  if (!mem) return coning_errf(err, CONING_ENOMEM, "near_resonance: memory");
  hist h[5];
  for (int k = 0; k < 5; k++) {
    memset(&h[k], 0, sizeof h[k]);
    h[k].t = mem + cap * 4 * k;
    h[k].L1 = h[k].t + cap, h[k].th = h[k].L1 + cap, h[k].y2 = h[k].th + cap;
    h[k].cap = cap;
    h[k].pa = p;
  }
  static const char *const key[5] = {"avg_paper", "avg_second", "normal",
                                     "exact", ""};
  coning_despin_avg_params q[2] = {*p, *p};
  q[0].order = CONING_DESPIN_AVG_PAPER;
  q[1].order = CONING_DESPIN_AVG_SECOND;
  q[0].T_alpha = q[1].T_alpha = 0.0;
  for (int k = 0; k < 2 && !rc; k++)
    rc = integrate(c->model, &q[k], yb, s, &h[k], err);
  coning_despin_params dp;
  double yn[4], ye[CONING_DESPIN_NSTATE];
  coning_despin_avg_to_normal(p, yb, yn);
  const coning_model *mn = coning_model_find("despin_normal");
  const coning_model *me = coning_model_find("despin_exact");
  /* the first-order map (33) can put a start off the sphere (cos theta >=
   * 1, clamped to theta = 0, where the normal form is singular): say so
   * instead of failing in the first step */
  if (!rc && (s->compare_normal || s->compare_exact) &&
      !(yn[CONING_DESPIN_N_A] > 0.0)) {
    rc = coning_errk(err, CONING_EINPUT, "initial.y2",
                     "near_resonance: the transformation (001 Eq. "
                     "33) maps the averaged start L1 = %g, x2 = %g, y1 = %g, "
                     "y2 = %g rad off the sphere (cos theta >= 1) at eps = "
                     "%g, so the normal-form and exact comparisons cannot "
                     "start there; choose another initial.y2 (or y1, x2), or "
                     "set run.compare_normal and run.compare_exact to false",
                     yb[0], yb[1], yb[2], yb[3], p->eps);
    free(mem);
    return rc;
  }
  if (!rc && mn && me && (s->compare_normal || s->compare_exact)) {
    coning_params_defaults(mn->params, mn->nparams, &dp);
    dp.A = p->A, dp.B = p->B, dp.C = p->C, dp.B1 = p->B1, dp.P = p->P;
    dp.H = p->H;
    dp.torque = CONING_DESPIN_T_NONE;
    dp.theta0 = asin(yn[CONING_DESPIN_N_A]);
    rc = coning_model_derive(mn, &dp, err);
    h[1 + 1].pd = h[3].pd = &dp;
    h[2].kind = 1, h[3].kind = 2;
    if (!rc && s->compare_normal) rc = integrate(mn, &dp, yn, s, &h[2], err);
    coning_despin_from_normal(&dp, yn, ye);
    if (!rc && s->compare_exact) rc = integrate(me, &dp, ye, s, &h[3], err);
  }
  if (rc) {
    free(mem);
    return rc;
  }
  /* elliptic solution on the averaged run's time grid */
  h[4] = h[0];
  h[4].L1 = mem + cap * 4 * 4;
  h[4].n = h[0].n;
  char nm[64];
  /* low-pass the normal-form and exact L1-bar over one high-frequency
   * period before measuring the long period (the averaged runs are smooth) */
  for (int k = 2; k < 4; k++) {
    if (h[k].n < 2) continue;
    const double dt = h[k].t[1] - h[k].t[0];
    const double wrate =
        fabs(h[k].y2[h[k].n - 1] / (h[k].t[h[k].n - 1] - h[k].t[0]));
    /* samples per high-frequency period; a window past the series is no
     * smoothing (and a huge quotient must not reach a size_t cast) */
    const double wf = dt > 0 && wrate > 0 ? 2.0 * M_PI / wrate / dt : 0;
    if (wf >= 2)
      smooth2(h[k].L1, h[4].L1, h[k].n,
              wf < (double)h[k].n ? (size_t)wf : h[k].n);
  }
  for (int k = 0; k < 4; k++) {
    if (h[k].n == 0) continue;
    double T, lo, hi;
    const size_t np =
        coning_despin_nr_period(h[k].t, h[k].L1, h[k].n, &T, &lo, &hi);
    snprintf(nm, sizeof nm, "period_%s", key[k]);
    coning_summary_result(S, nm, T, "s", "mean period of L1-bar");
    snprintf(nm, sizeof nm, "periods_seen_%s", key[k]);
    coning_summary_result(S, nm, (double)np, "1", NULL);
    snprintf(nm, sizeof nm, "theta_bar_min_%s", key[k]);
    coning_summary_result(S, nm, acos(fmin(1.0, hi)) * r2d, "deg", NULL);
    snprintf(nm, sizeof nm, "theta_bar_max_%s", key[k]);
    coning_summary_result(S, nm, acos(lo) * r2d, "deg", NULL);
    if (k >= 2 && h[k].n > 1) {
      snprintf(nm, sizeof nm, "transform_failures_%s", key[k]);
      coning_summary_result(S, nm, (double)h[k].nfail, "1",
                            "samples where Eq. (33) did not invert");
      snprintf(nm, sizeof nm, "w_hf_%s", key[k]);
      coning_summary_result(
          S, nm, fabs(h[k].y2[h[k].n - 1] / (h[k].t[h[k].n - 1] - h[k].t[0])),
          "rad/s", "mean |d(phi + alpha)/dt|");
      double thmin = INFINITY, thmax = -INFINITY;
      for (size_t i = 0; i < h[k].n; i++)
        thmin = fmin(thmin, h[k].th[i]), thmax = fmax(thmax, h[k].th[i]);
      snprintf(nm, sizeof nm, "theta_min_%s", key[k]);
      coning_summary_result(S, nm, thmin * r2d, "deg", "instantaneous");
      snprintf(nm, sizeof nm, "theta_max_%s", key[k]);
      coning_summary_result(S, nm, thmax * r2d, "deg", "instantaneous");
    }
  }
  for (size_t i = 0; i < h[0].n; i++)
    h[4].L1[i] = coning_despin_nr_L1(&nr, p->tau_rate * h[0].t[i]);
  if (job->out) {
    static const char *const names[] = {
        "t",         "L1_elliptic", "L1_avg_paper", "L1_avg_second",
        "L1_normal", "L1_exact",    "theta_exact"};
    static const char *const units[] = {"s", "1", "1", "1", "1", "1", "deg"};
    coning_csv *csv;
    rc = coning_csv_open(job->out, "history.csv", 7, names, units, &csv, err);
    for (size_t i = 0; i < h[0].n && !rc; i++) {
      double row[7] = {h[0].t[i],
                       h[4].L1[i],
                       h[0].L1[i],
                       i < h[1].n ? h[1].L1[i] : NAN,
                       i < h[2].n ? h[2].L1[i] : NAN,
                       i < h[3].n ? h[3].L1[i] : NAN,
                       i < h[3].n ? h[3].th[i] * r2d : NAN};
      rc = coning_csv_row(csv, row, err);
    }
    rc = coning_csv_end(csv, rc, err);
    if (!rc) rc = write_curves(job, p, &nr, s, err);
    if (!rc && s->plots) {
      static const char *const lab[5] = {"averaged (32)", "averaged, 2nd order",
                                         "normal form (26)", "exact",
                                         "elliptic (43)/(44)"};
      for (int k = 0; k < 5; k++)
        for (size_t i = 0; i < h[k].n; i++)
          h[k].th[i] = acos(h[k].L1[i]) * r2d;
      coning_figure f;
      memset(&f, 0, sizeof f);
      f.npanels = 1;
      f.height = 600;
      f.panel[0] = (coning_panel){
          .title = "near-resonant motion: averaged coning angle theta-bar",
          .xlabel = "t (s)",
          .ylabel = "theta-bar (deg)"};
      size_t ns = 0;
      const int order[5] = {4, 0, 1, 2, 3};
      for (int j = 0; j < 5; j++) {
        const int k = order[j];
        if (h[k].n)
          f.panel[0].series[ns++] =
              (coning_series){h[k].t, h[k].th, h[k].n, lab[k], k == 4 ? 2 : 0};
      }
      f.panel[0].nseries = ns;
      /* headroom above the curves for the legend (five entries) */
      double lo = INFINITY, hi = -INFINITY;
      for (int k = 0; k < 5; k++)
        for (size_t i = 0; i < h[k].n; i++)
          if (isfinite(h[k].th[i]))
            lo = fmin(lo, h[k].th[i]), hi = fmax(hi, h[k].th[i]);
      if (hi > lo) {
        f.panel[0].ymin = lo - 0.05 * (hi - lo);
        f.panel[0].ymax = hi + 0.6 * (hi - lo);
      }
      rc = coning_plot_write(&f, job->out, "near_resonance", err);
    }
  }
  free(mem);
  return rc;
}

static int nr_check(const coning_case *c, coning_err *err)
{
  const coning_despin_avg_params *p = c->p;
  if (!(p->eps * p->mu != 0.0))
    return coning_errk(err, CONING_EINPUT, "parameters.P",
                       "near_resonance needs eps mu != 0 (P != 0 "
                       "and B != C): Eq. (32) has no resonant term otherwise");
  if (p->T_alpha != 0.0)
    return coning_errk(err, CONING_EINPUT, "parameters.T_alpha",
                       "near_resonance is the T = 0 theory "
                       "of 001 Sec. VI; got %g N m (use simulate for torque)",
                       p->T_alpha);
  return CONING_OK;
}

const coning_analysis coning_analysis_near_resonance = {
    .name = "near_resonance",
    .cite = "001 Eqs. (35)-(44), Figs. 6-8",
    .doc = "near-resonant despin motion for zero torque: integrals, quartic, "
           "elliptic solution, Fig. 7 class, vs averaged/normal/exact runs",
    .settings = settings,
    .nsettings = CONING_COUNT(settings),
    .settings_size = sizeof(nr_settings),
    .models = "despin_averaged",
    .check = nr_check,
    .run = nr_run,
};
