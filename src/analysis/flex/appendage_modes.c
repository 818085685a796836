/* appendage_modes.c: the analysis `appendage_modes` -- a report on the
 * modal data of one flexible appendage of seed 002 (Gale & Likins), as the
 * hybrid-coordinate equations (6), (7), (9) will use it: fixed-base
 * frequencies sigma_k and damping delta_k (Eq. 7), the modal integrals
 * P = Sigma_EO^T M Phi and H = (Sigma_EO^T r~ + Sigma_OE^T) M Phi
 * (include/coning/appendage.h), the rigid properties, and how much of the
 * appendage's mass and inertia about Q the retained modes carry. With
 * Phi^T M Phi = E, Bessel's inequality bounds sum_k P_ak^2 by the mass and
 * sum_k H_ak^2 by the inertia about Q (the equality is reached only with
 * all 6n modes): these fractions decide how far the truncated appendage
 * falls short of the simplified model's mu r3^2 in the gyroscopic shift of
 * Table 2 (docs/flexible-simplified.md). Runs on the model `flex_appendage`
 * (src/models/flex/flex_appendage.c), so that data read from a file
 * (docs/appendage-format.md) or generated for a cantilever can be checked
 * from the CLI before they enter `flexible_dualspin`. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "coning/analysis.h"
#include "coning/appendage.h"
#include "coning/output.h"
#include "coning/plot.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

typedef struct {
  int write_data; /* write appendage_modal.yaml */
  int nplot;      /* mode shapes plotted */
} am_settings;

static const coning_param settings[] = {
    CONING_PARAM_BOOL(
        CONING_SEC_SETTINGS, am_settings, write_data, "write_data", 1,
        "write the data in the explicit modal-data form (appendage_modal.yaml; "
        "docs/appendage-format.md), e.g. to keep a generated cantilever"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, am_settings, nplot, "plot_modes", 6,
                     0, CONING_PLOT_MAX_PANELS,
                     "mode shapes plotted (first N, at most 6)"),
};

/* Bessel fractions: sum_k P_ak^2 / mass, sum_k H_ak^2 / inertia_Q_aa. */
static void fractions(const coning_appendage *a, double mf[3], double jf[3],
                      double hsum[3])
{
  const size_t N = a->nmodes;
  for (int d = 0; d < 3; d++) {
    double pm = 0, hm = 0;
    for (size_t k = 0; k < N; k++) {
      pm += a->P[d * N + k] * a->P[d * N + k];
      hm += a->H[d * N + k] * a->H[d * N + k];
    }
    const double J = a->inertia_Q[4 * d];
    mf[d] = a->mass_total > 0 ? pm / a->mass_total : NAN;
    jf[d] = J > 0 ? hm / J : NAN;
    hsum[d] = hm;
  }
}

static int write_modes_csv(coning_outdir *o, const coning_appendage *a,
                           coning_err *err)
{
  static const char *const nm[] = {"mode",
                                   "sigma",
                                   "f",
                                   "delta",
                                   "P1",
                                   "P2",
                                   "P3",
                                   "H1",
                                   "H2",
                                   "H3",
                                   "mass_frac1",
                                   "mass_frac2",
                                   "mass_frac3",
                                   "inertia_frac1",
                                   "inertia_frac2",
                                   "inertia_frac3"};
  static const char *const un[] = {"1",        "rad/s",    "Hz",     "1",
                                   "kg^0.5",   "kg^0.5",   "kg^0.5", "kg^0.5 m",
                                   "kg^0.5 m", "kg^0.5 m", "1",      "1",
                                   "1",        "1",        "1",      "1"};
  coning_csv *csv;
  int rc = coning_csv_open_text(o, "modes.csv", 16, nm, un, "label", &csv, err);
  if (rc) return rc;
  const size_t N = a->nmodes;
  for (size_t k = 0; k < N && !rc; k++) {
    double row[16] = {(double)(k + 1), a->sigma[k], a->sigma[k] / (2 * M_PI),
                      a->delta[k]};
    for (int d = 0; d < 3; d++) {
      const double P = a->P[d * N + k], H = a->H[d * N + k],
                   J = a->inertia_Q[4 * d];
      row[4 + d] = P;
      row[7 + d] = H;
      row[10 + d] = a->mass_total > 0 ? P * P / a->mass_total : NAN;
      row[13 + d] = J > 0 ? H * H / J : NAN;
    }
    rc = coning_csv_row_text(csv, row, coning_appendage_label(a, k), err);
  }
  rc = coning_csv_end(csv, rc, err);
  return rc;
}

/* shapes.csv: per sub-body its position and the six rows of Phi of every
 * mode; shapes.png: each mode's non-zero components against the distance
 * from Q, translations over max|u| and rotations over max|beta|. */
static int write_shapes(coning_outdir *o, const coning_appendage *a, int nplot,
                        coning_err *err)
{
  const size_t n = a->n, N = a->nmodes, nc = 4 + 6 * N;
  static const char *const comp[6] = {"u1",    "u2",    "u3",
                                      "beta1", "beta2", "beta3"};
  char *names = malloc(nc * 40);
  const char **nm = malloc(nc * sizeof *nm), **un = malloc(nc * sizeof *un);
  double *row = malloc(nc * sizeof *row);
  double *buf =
      malloc((n * (1 + 6 * (size_t)(nplot > 0 ? nplot : 1))) * sizeof *buf);
  int rc = CONING_OK;
  coning_csv *csv = NULL;
  if (!names || !nm || !un || !row || !buf) {
    rc = coning_errf(err, CONING_ENOMEM, "appendage_modes: out of memory");
    goto done;
  }
  static const char *const fix[4] = {"r1", "r2", "r3", "distance"};
  for (size_t c = 0; c < 4; c++)
    nm[c] = fix[c], un[c] = "m";
  for (size_t k = 0; k < N; k++)
    for (int d = 0; d < 6; d++) {
      char *s = names + (4 + 6 * k + (size_t)d) * 40; /* room for any k */
      snprintf(s, 40, "%s_mode%zu", comp[d], k + 1);
      nm[4 + 6 * k + (size_t)d] = s;
      un[4 + 6 * k + (size_t)d] = d < 3 ? "kg^-0.5" : "kg^-0.5 m^-1";
    }
  if ((rc = coning_csv_open(o, "shapes.csv", nc, nm, un, &csv, err))) goto done;
  double *dist = buf;
  for (size_t i = 0; i < n && !rc; i++) {
    const double *r = a->r + 3 * i;
    row[0] = r[0], row[1] = r[1], row[2] = r[2];
    row[3] = dist[i] = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    for (size_t k = 0; k < N; k++)
      for (int d = 0; d < 6; d++)
        row[4 + 6 * k + (size_t)d] = a->phi[(6 * i + (size_t)d) * N + k];
    rc = coning_csv_row(csv, row, err);
  }
  rc = coning_csv_end(csv, rc, err);
  csv = NULL;
  if (rc) goto done;
  if (nplot <= 0 || n < 2) goto done;
  {
    coning_figure fig;
    memset(&fig, 0, sizeof fig);
    fig.title = "appendage mode shapes";
    const size_t np = (size_t)nplot < N ? (size_t)nplot : N;
    fig.npanels = np;
    /* 340 px per row (a 2-column grid above 3 panels): the default 300
     * lets an x label touch the next row's title */
    fig.height = (int)(340 * (np > 3 ? (np + 1) / 2 : np) + 40);
    char titles[CONING_PLOT_MAX_PANELS][96];
    static const char *const lab[6] = {"u1/max|u|",       "u2/max|u|",
                                       "u3/max|u|",       "beta1/max|beta|",
                                       "beta2/max|beta|", "beta3/max|beta|"};
    for (size_t k = 0; k < np; k++) {
      coning_panel *pa = &fig.panel[k];
      snprintf(titles[k], sizeof titles[k], "mode %zu: %s, %.4g Hz", k + 1,
               coning_appendage_label(a, k), a->sigma[k] / (2 * M_PI));
      pa->title = titles[k];
      pa->xlabel = "distance of sub-body from Q, m";
      pa->ylabel = "normalised shape";
      double mu = 0, mb = 0;
      for (size_t i = 0; i < n; i++)
        for (int d = 0; d < 3; d++) {
          mu = fmax(mu, fabs(a->phi[(6 * i + (size_t)d) * N + k]));
          mb = fmax(mb, fabs(a->phi[(6 * i + 3 + (size_t)d) * N + k]));
        }
      for (int d = 0; d < 6; d++) {
        double *y = buf + n * (1 + 6 * k + (size_t)d), m = 0;
        const double sc = d < 3 ? mu : mb;
        for (size_t i = 0; i < n; i++) {
          y[i] = sc > 0 ? a->phi[(6 * i + (size_t)d) * N + k] / sc : 0;
          m = fmax(m, fabs(y[i]));
        }
        /* components below 1e-6 of the mode's largest are numerical
         * noise of the eigen-solution: not drawn */
        if (m > 1e-6 && pa->nseries < CONING_PLOT_MAX_SERIES)
          pa->series[pa->nseries++] = (coning_series){dist, y, n, lab[d], 0};
      }
      /* the plot layer draws no legend for a single series */
      if (pa->nseries == 1) pa->ylabel = pa->series[0].label;
      /* room for the legend (top right, 7 % of the height per line) */
      pa->ymin = -1.05;
      pa->ymax = 1.05 + 2.05 * (0.07 * (double)(pa->nseries + 1) + 0.03) /
                            (1 - (0.07 * (double)(pa->nseries + 1) + 0.03));
    }
    rc = coning_plot_write(&fig, o, "shapes", err);
  }
done:
  if (csv) coning_csv_discard(csv);
  free(names);
  free(nm);
  free(un);
  free(row);
  free(buf);
  return rc;
}

static int run(coning_job *job, coning_err *err)
{
  const coning_appendage_fixed_params *p = job->c->p;
  const am_settings *s = job->c->s;
  const coning_appendage *a = p->app;
  coning_summary *sum = job->summary;
  const size_t N = a->nmodes;
  const double slug = 14.593902937206364, sf2 = CONING_SLUG_FT2;
  int rc = CONING_OK;

  coning_summary_result_text(sum, "source", a->source);
  coning_summary_result_text(sum, "name", a->name);
  coning_summary_result(sum, "n", (double)a->n, "1",
                        "sub-bodies (0: modal integrals only)");
  coning_summary_result(sum, "nmodes", (double)N, "1", "retained modes N");
  coning_summary_result(sum, "mass", a->mass_total, "kg", "appendage mass");
  coning_summary_result(sum, "mass_slug", a->mass_total / slug, "slug", NULL);
  double rc3[3];
  for (int d = 0; d < 3; d++)
    rc3[d] = a->mass_total > 0 ? a->first_moment[d] / a->mass_total : NAN;
  coning_summary_result_array(sum, "mass_centre", rc3, 3, "m");
  const double JQ[3] = {a->inertia_Q[0], a->inertia_Q[4], a->inertia_Q[8]};
  const double JQs[3] = {JQ[0] / sf2, JQ[1] / sf2, JQ[2] / sf2};
  coning_summary_result_array(sum, "inertia_Q", JQ, 3, "kg m^2");
  coning_summary_result_array(sum, "inertia_Q_slug_ft2", JQs, 3, "slug ft^2");
  coning_summary_result(sum, "ortho_err", a->ortho_err, "1",
                        "max |Phi^T M Phi - E| (0 for integrals-only data)");
  double *v = malloc(3 * (N ? N : 1) * sizeof *v);
  if (!v) return coning_errf(err, CONING_ENOMEM, "appendage_modes: no memory");
  for (size_t k = 0; k < N; k++) {
    v[k] = a->sigma[k] / (2 * M_PI);
    v[N + k] = a->delta[k];
    v[2 * N + k] = a->sigma[k];
  }
  coning_summary_result_array(sum, "f_Hz", v, N, "Hz");
  coning_summary_result_array(sum, "sigma", v + 2 * N, N, "rad/s");
  coning_summary_result_array(sum, "delta", v + N, N, "1");
  free(v);
  {
    char lab[CONING_APPENDAGE_MAX_MODES * (CONING_APPENDAGE_LABEL + 2)];
    size_t len = 0;
    lab[0] = 0;
    for (size_t k = 0; k < N; k++)
      len += (size_t)snprintf(lab + len, sizeof lab - len, "%s%s",
                              k ? ", " : "", coning_appendage_label(a, k));
    coning_summary_result_text(sum, "labels", lab);
  }
  double mf[3], jf[3], hs[3];
  fractions(a, mf, jf, hs);
  coning_summary_result_array(sum, "modal_mass_fraction", mf, 3, "1");
  coning_summary_result_array(sum, "modal_inertia_fraction", jf, 3, "1");
  coning_summary_result(sum, "modal_inertia_transverse",
                        0.5 * (hs[0] + hs[1]) / sf2, "slug ft^2",
                        "sum_k (H_1k^2 + H_2k^2)/2: the transverse inertia "
                        "the modes carry (compare mu r3^2 of Eq. 21)");
  if (!job->out) return CONING_OK;

  if ((rc = write_modes_csv(job->out, a, err))) return rc;
  if (a->n && (rc = write_shapes(job->out, a, s->nplot, err))) return rc;
  if (s->write_data) {
    coning_outfile *f;
    if ((rc = coning_outfile_open(job->out, "appendage_modal.yaml", &f, err)))
      return rc;
    rc = coning_appendage_write(a, coning_outfile_stream(f), err);
    if (rc) {
      coning_outfile_discard(f);
      return rc;
    }
    if ((rc = coning_outfile_commit(f, err))) return rc;
  }
  return CONING_OK;
}

const coning_analysis coning_analysis_appendage_modes = {
    .name = "appendage_modes",
    .cite = "002 Eqs. (5)-(7); docs/appendage-format.md",
    .doc = "report on an appendage's modal data: frequencies, modal integrals "
           "P and H, mass/inertia carried by the modes, mode-shape plots",
    .settings = settings,
    .nsettings = CONING_COUNT(settings),
    .settings_size = sizeof(am_settings),
    .models = "flex_appendage",
    .check = NULL,
    .run = run,
};
