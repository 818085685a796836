/* src/plot/plot.c -- libconing_plot: line plots through PLplot's cairo
 * drivers, kept out of the core library (issue 13) so that a program that
 * never plots -- `import coning`, `coning check` -- maps no PLplot, cairo
 * or pango. libconing's coning_plot_write() (src/core/plot.c) opens this
 * library on the first plot and calls coning_plot_backend_write(); the
 * decimation and legend geometry stay in the core (no PLplot in them).
 *
 * One figure is drawn twice, with pngcairo and svgcairo, each into a
 * temporary that is renamed into place (coning_outfile). PLplot's stream
 * state is process-wide: call from one thread only.
 *
 * The library never exits or prints: PLplot's fatal errors (plexit) end in
 * exit() after calling the handler plsexit installs, whatever it returns,
 * so the handler jumps back out of PLplot to the guarded draw, which
 * reports the message as an error; its warnings (plabort) are kept for the
 * error message instead of printed. PLplot writes to a stream we opened
 * (plsfile), not to a name it would open itself (and, failing, prompt for
 * another on stdin). */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <plplot.h>
#include "coning/plot.h"
#include "core/plot_impl.h"

/* The guard of the draw in progress on this thread. The handlers PLplot
 * calls take no context argument, so the way back to the guard is the one
 * piece of thread state here; PLplot itself is process-wide, and plots are
 * drawn from one thread (see plot.h). */
typedef struct {
  jmp_buf back;
  char msg[256];
  PLINT code;      /* plabort sets it ... */
  char text[1024]; /* ... and writes here instead of stderr (plsError) */
} guard;
static _Thread_local guard *active;

static int exit_handler(PLCHAR_VECTOR msg)
{
  if (active) {
    snprintf(active->msg, sizeof active->msg, "%s", msg ? msg : "");
    longjmp(active->back, 1);
  }
  return 1; /* no guard: PLplot exits, as it would have anyway */
}

static void abort_handler(PLCHAR_VECTOR msg)
{
  if (active && !active->msg[0])
    snprintf(active->msg, sizeof active->msg, "%s", msg ? msg : "");
}

int coning_plot_guarded(void (*draw)(void *), void *ctx, coning_err *err)
{
  guard g;
  g.msg[0] = g.text[0] = '\0';
  g.code = 0;
  guard *const outer = active;
  active = &g;
  plsexit(exit_handler);
  plsabort(abort_handler);
  plsError(&g.code, g.text);
  if (setjmp(g.back) == 0) {
    draw(ctx);
    plsError(NULL, NULL);
    active = outer;
    if (g.msg[0] || g.code) /* a warning: the plot may be incomplete */
      return coning_errf(err, CONING_EINTERNAL, "plot: PLplot: %s",
                         g.msg[0] ? g.msg : "error");
    return CONING_OK;
  }
  /* back from a fatal error: end the half-drawn stream, once */
  if (setjmp(g.back) == 0) plend1();
  plsError(NULL, NULL);
  active = outer;
  return coning_errf(err, CONING_EINTERNAL, "plot: PLplot failed: %s",
                     g.msg[0] ? g.msg : "unknown error");
}

/* Colour map 0: white background, black axes, then a palette that stays
 * distinguishable in print; 11-14 the fills (CONING_PLOT_FILL, _WARN) and
 * their darker legend text; 15 the light grey of map cells without a value. */
static const int palette[][3] = {
    {255, 255, 255}, {0, 0, 0},       {31, 119, 180},  {214, 39, 40},
    {44, 160, 44},   {255, 127, 14},  {148, 103, 189}, {140, 86, 75},
    {227, 119, 194}, {127, 127, 127}, {188, 189, 34},  {204, 235, 197},
    {0, 109, 44},    {253, 208, 162}, {166, 54, 3},    {205, 205, 205}};
enum { GREY_LIGHT = 15 }; /* map cells without a value */

static double tr(double v, int log)
{
  if (!log) return v;
  return v > 0 ? log10(v) : NAN;
}

static void panel_limits(const coning_panel *p, double *x0, double *x1,
                         double *y0, double *y1)
{
  double xa = DBL_MAX, xb = -DBL_MAX, ya = DBL_MAX, yb = -DBL_MAX;
  for (size_t s = 0; s < p->nseries; s++)
    for (size_t i = 0; i < p->series[s].n; i++) {
      double x = tr(p->series[s].x[i], p->logx),
             y = tr(p->series[s].y[i], p->logy);
      if (!isfinite(x) || !isfinite(y)) continue;
      if (x < xa) xa = x;
      if (x > xb) xb = x;
      if (y < ya) ya = y;
      if (y > yb) yb = y;
    }
  if (xa > xb) xa = 0, xb = 1;
  if (ya > yb) ya = 0, yb = 1;
  if (p->xmin != 0 || p->xmax != 0)
    xa = tr(p->xmin, p->logx), xb = tr(p->xmax, p->logx);
  if (p->ymin != 0 || p->ymax != 0)
    ya = tr(p->ymin, p->logy), yb = tr(p->ymax, p->logy);
  if (xb - xa <= 0) xb = xa + 1;
  if (yb - ya <= fabs(yb) * 1e-12 || yb - ya <= 0) {
    double m = fabs(ya) > 0 ? 0.05 * fabs(ya) : 1.0;
    ya -= m;
    yb += m;
  } else if (!(p->ymin != 0 || p->ymax != 0)) {
    double m = 0.04 * (yb - ya);
    ya -= m;
    yb += m;
  }
  *x0 = xa, *x1 = xb, *y0 = ya, *y1 = yb;
}

/* Colour map 1: blue (z = -zmax) through white (0) to red (+zmax). */
static void diverging(void)
{
  PLFLT pos[3] = {0.0, 0.5, 1.0};
  PLFLT r[3] = {0.13, 1.0, 0.80}, g[3] = {0.40, 1.0, 0.10},
        b[3] = {0.75, 1.0, 0.12};
  plscmap1n(256);
  plscmap1l(1, 3, pos, r, g, b, NULL);
}

/* The map cells in the current window, then its colour bar in a strip to
 * the right of the panel (0.87-0.90 of the cell width). */
static void draw_image(const coning_image *im, int logx, int logy, double c0,
                       double cw, double r0, double ch, int grid, double cs)
{
  if (!im->z || im->nx == 0 || im->ny == 0) return;
  double zmax = im->zmax;
  if (!(zmax > 0)) {
    zmax = 0;
    for (size_t i = 0; i < im->nx * im->ny; i++)
      if (isfinite(im->z[i])) zmax = fmax(zmax, fabs(im->z[i]));
    if (!(zmax > 0)) zmax = 1;
  }
  diverging();
  /* PLplot wants z[ix][iy] */
  PLFLT **zz = NULL;
  plAlloc2dGrid(&zz, (PLINT)im->nx, (PLINT)im->ny);
  if (!zz) return;
  for (size_t ix = 0; ix < im->nx; ix++)
    for (size_t iy = 0; iy < im->ny; iy++) {
      const double v = im->z[iy * im->nx + ix];
      /* blank cells: PLplot skips values outside [valuemin, valuemax] */
      zz[ix][iy] = isfinite(v) ? fmax(-zmax, fmin(zmax, v)) : 2.0 * zmax;
    }
  const double ax0 = tr(im->x0, logx), ax1 = tr(im->x1, logx);
  const double ay0 = tr(im->y0, logy), ay1 = tr(im->y1, logy);
  const double hx = im->nx > 1 ? 0.5 * (ax1 - ax0) / (double)(im->nx - 1) : 0.5;
  const double hy = im->ny > 1 ? 0.5 * (ay1 - ay0) / (double)(im->ny - 1) : 0.5;
  /* cells without a value (NAN) show the light grey beneath */
  {
    PLFLT bx[4] = {ax0 - hx, ax1 + hx, ax1 + hx, ax0 - hx};
    PLFLT by[4] = {ay0 - hy, ay0 - hy, ay1 + hy, ay1 + hy};
    plcol0(GREY_LIGHT);
    plfill(4, bx, by);
  }
  plimagefr((PLFLT_MATRIX)zz, (PLINT)im->nx, (PLINT)im->ny, ax0 - hx, ax1 + hx,
            ay0 - hy, ay1 + hy, -zmax, zmax, -zmax, zmax, NULL, NULL);
  plFree2dGrid(zz, (PLINT)im->nx, (PLINT)im->ny);
  /* colour bar: a 2 x 101 strip from -zmax to zmax (PLplot draws an
   * image of one column as nothing) */
  PLFLT **bar = NULL;
  plAlloc2dGrid(&bar, 2, 101);
  if (!bar) return;
  for (int k = 0; k < 101; k++)
    bar[0][k] = bar[1][k] = -zmax + 2.0 * zmax * k / 100.0;
  PLFLT vx0, vx1, vy0, vy1, wx0, wx1, wy0, wy1;
  plgvpd(&vx0, &vx1, &vy0, &vy1);
  plgvpw(&wx0, &wx1, &wy0, &wy1);
  (void)grid, (void)r0, (void)ch;
  plvpor(c0 + 0.875 * cw, c0 + 0.895 * cw, vy0, vy1);
  plwind(0, 1, -zmax, zmax);
  plimagefr((PLFLT_MATRIX)bar, 2, 101, 0, 1, -zmax, zmax, -zmax, zmax, -zmax,
            zmax, NULL, NULL);
  plFree2dGrid(bar, 2, 101);
  plcol0(1);
  plschr(0, 0.8 * cs);
  plbox("bc", 0, 0, "bcmstv", 0, 0);
  if (im->zlabel) plmtex("r", 5.0, 0.5, 0.5, im->zlabel);
  /* back to the panel */
  plvpor(vx0, vx1, vy0, vy1);
  plwind(wx0, wx1, wy0, wy1);
}

/* How far left of the axis (in character heights) the y label goes:
 * pllab's 5.0 unless the tick numbers are wider -- a linear axis over a
 * narrow range far from zero ("-137.75") would write them under the label,
 * hiding the sign. The widest number is estimated from the range and the
 * decimals a sixth of it needs; PLplot writes small or large numbers with
 * a common factor (short labels), so those keep 5.0. */
static double ylabel_disp(double y0, double y1, int logy)
{
  const double amax = fmax(fabs(y0), fabs(y1)), step = (y1 - y0) / 6;
  if (logy || !(step > 0) || amax < 0.1 || amax >= 1e5) return 5.0;
  const int dec = step >= 1 ? 0 : (int)ceil(-log10(step));
  char buf[64];
  const int w = snprintf(buf, sizeof buf, "%.*f", dec > 6 ? 6 : dec, amax) +
                (y0 < 0 ? 1 : 0);
  return fmax(5.0, 0.9 * w + 1.5);
}

/* Panels are laid out by hand on one page (not plssub) so that a page
 * title can span the whole width. (c0, r0)-(c1, r1): the panel's cell in
 * normalised page coordinates. */
static void draw_panel(const coning_panel *pin, double c0, double c1, double r0,
                       double r1, int grid, double cs, double W, double H,
                       double *bx, double *by)
{
  coning_panel copy = *pin;
  const coning_panel *p = &copy;
  if (copy.logx && !coning_plot_span_decades(pin, 0)) copy.logx = 0;
  if (copy.logy && !coning_plot_span_decades(pin, 1)) copy.logy = 0;
  double x0, x1, y0, y1;
  /* a grid panel is narrower: its y label needs a wider left margin */
  const double cw = c1 - c0, ch = r1 - r0;
  plvpor(c0 + (grid ? 0.14 : 0.1) * cw, c0 + 0.95 * cw, r0 + 0.17 * ch,
         r0 + 0.85 * ch);
  if (p->image) { /* room for the colour bar on the right */
    plvpor(c0 + (grid ? 0.14 : 0.1) * cw, c0 + 0.85 * cw, r0 + 0.17 * ch,
           r0 + 0.85 * ch);
  }
  panel_limits(p, &x0, &x1, &y0, &y1);
  if (p->image && !(p->xmin != 0 || p->xmax != 0)) {
    /* the map sets the window: cell edges half a cell beyond the centres */
    const coning_image *im = p->image;
    const double ax0 = tr(im->x0, p->logx), ax1 = tr(im->x1, p->logx);
    const double ay0 = tr(im->y0, p->logy), ay1 = tr(im->y1, p->logy);
    const double hx =
        im->nx > 1 ? 0.5 * (ax1 - ax0) / (double)(im->nx - 1) : 0.5;
    const double hy =
        im->ny > 1 ? 0.5 * (ay1 - ay0) / (double)(im->ny - 1) : 0.5;
    x0 = ax0 - hx, x1 = ax1 + hx, y0 = ay0 - hy, y1 = ay1 + hy;
  } else if (p->equal && !p->logx && !p->logy) {
    /* widen one range about its middle so that a unit is as long on both
     * axes (pixels of the viewport set above) */
    const double pw = (0.95 - (grid ? 0.14 : 0.1)) * cw * W, ph = 0.68 * ch * H;
    const double sx = pw / (x1 - x0), sy = ph / (y1 - y0);
    if (sx > sy) {
      const double m = 0.5 * (x0 + x1), hw = 0.5 * pw / sy;
      x0 = m - hw, x1 = m + hw;
    } else {
      const double m = 0.5 * (y0 + y1), hh = 0.5 * ph / sx;
      y0 = m - hh, y1 = m + hh;
    }
  }
  plwind(x0, x1, y0, y1);
  if (p->image)
    draw_image(p->image, p->logx, p->logy, c0, cw, r0, ch, grid, cs);
  plcol0(1);
  plschr(0, 0.9 * cs);
  plsmaj(0, cs);
  plsmin(0, cs);
  plssym(0, 1.3 * cs);
  /* a narrow range far from zero (a cone 1.0000 ... 1.0017 deg) needs more
   * digits than PLplot's default, which would print repeated numbers */
  const double yamax = fmax(fabs(y0), fabs(y1)), yspan = y1 - y0;
  PLINT digmax, digits;
  plgyax(&digmax, &digits);
  const int narrow = !p->logy && yamax >= 0.1 && yamax < 1e5 && yspan > 0 &&
                     yspan < 0.02 * yamax;
  if (narrow) plsyax((PLINT)ceil(log10(6 * yamax / yspan)) + 2, 0);
  plbox(p->logx ? "bcnstl" : "bcnst", 0, 0, p->logy ? "bcnstvl" : "bcnstv", 0,
        0);
  if (narrow) plsyax(digmax, digits);
  pllab(p->xlabel ? p->xlabel : "", "", p->title ? p->title : "");
  if (p->ylabel) plmtex("l", ylabel_disp(y0, y1, p->logy), 0.5, 0.5, p->ylabel);
  for (size_t s = 0; s < p->nseries; s++) {
    const coning_series *se = &p->series[s];
    const int style = se->style & 15, color = se->style >> 4;
    const int fill =
        style == CONING_PLOT_FILL || style == CONING_PLOT_FILL_WARN;
    const int warn = style == CONING_PLOT_FILL_WARN;
    /* lines (not points, not filled polygons) are decimated to the plot's
     * resolution */
    size_t m = p->logx || style == 1 || fill
                   ? 0
                   : coning_plot_decimate_series(se, p->logy, bx, by);
    if (m == 0)
      for (size_t i = 0; i < se->n; i++) {
        double x = tr(se->x[i], p->logx), y = tr(se->y[i], p->logy);
        if (!isfinite(x) || !isfinite(y)) continue;
        bx[m] = x;
        by[m] = y;
        m++;
      }
    /* over a map, curves in black unless a colour is asked for: the
     * palette's colours are the map's */
    plcol0(fill        ? (warn ? 13 : 11)
           : color > 0 ? (PLINT)color
           : p->image  ? 1
                       : (PLINT)(2 + s % 9));
    pllsty(style == 2 ? 2 : 1);
    plwidth(1.5);
    if (style == 1) {
      /* over a map, small dots: a boundary of many cells */
      if (p->image) plssym(0, 0.45 * cs);
      plpoin((PLINT)m, bx, by, 17);
      if (p->image) plssym(0, 1.3 * cs);
    } else if (fill && m > 2)
      plfill((PLINT)m, bx, by);
    else if (m > 1)
      plline((PLINT)m, bx, by);
    pllsty(1);
    if (fill) plcol0(warn ? 14 : 12); /* legend text darker than the fill */
    if (se->label && p->nseries > 1) {
      /* legend: a short text list in a corner, in the series colour */
      const int left = p->legend == CONING_LEGEND_TOP_LEFT ||
                       p->legend == CONING_LEGEND_BOTTOM_LEFT;
      const int bottom = p->legend == CONING_LEGEND_BOTTOM_LEFT ||
                         p->legend == CONING_LEGEND_BOTTOM_RIGHT;
      const double row =
          0.07 + 0.07 * (double)(bottom ? p->nseries - 1 - s : s);
      plptex(left ? x0 + 0.02 * (x1 - x0) : x1 - 0.02 * (x1 - x0),
             bottom ? y0 + row * (y1 - y0) : y1 - row * (y1 - y0), 1, 0,
             left ? 0.0 : 1.0, se->label);
    }
  }
}

static int draw(const coning_figure *fig, const char *dev, FILE *out,
                double *bx, double *by)
{
  size_t np = fig->npanels ? fig->npanels : 1;
  size_t ncol = np > 3 ? 2 : 1, nrow = (np + ncol - 1) / ncol;
  int w = fig->width ? fig->width : (ncol == 1 ? 1000 : 1400);
  int h = fig->height ? fig->height : (int)(300 * nrow + 40);
  plsstrm(0);
  plsdev(dev);
  plsfile(out); /* PLplot closes it at plend1 */
  plscmap0n(16);
  for (int i = 0; i < (int)(sizeof palette / sizeof *palette); i++)
    plscol0(i, palette[i][0], palette[i][1], palette[i][2]);
  plspage(0, 0, w, h, 0, 0);
  plssub(1, 1);
  plinit();
  pladv(0);
  /* PLplot scales text by 1/sqrt(rows) under plssub; panels placed by hand
   * on one page need that scale explicitly */
  const double cs = 1.0 / sqrt((double)nrow);
  /* a page title takes a strip of about 40 px at the top */
  const double top = fig->title ? 1.0 - 40.0 / (double)h : 1.0;
  for (size_t i = 0; i < np; i++) {
    const size_t r = i / ncol, c = i % ncol;
    const double rh = top / (double)nrow;
    draw_panel(&fig->panel[i], (double)c / (double)ncol,
               (double)(c + 1) / (double)ncol, top - (double)(r + 1) * rh,
               top - (double)r * rh, ncol > 1, cs, (double)w, (double)h, bx,
               by);
  }
  if (fig->title) {
    plvpor(0.0, 1.0, 0.0, 1.0);
    plcol0(1);
    plschr(0, 1.1 * cs);
    plmtex("t", -1.6, 0.5, 0.5, fig->title);
  }
  plend1();
  return 0;
}

typedef struct {
  const coning_figure *fig;
  const char *dev;
  FILE *out;
  double *bx, *by;
} draw_args;

static void draw_guarded(void *vp)
{
  draw_args *a = vp;
  draw(a->fig, a->dev, a->out, a->bx, a->by);
}

int coning_plot_backend_write(const coning_figure *fig, coning_outdir *o,
                              const char *base, coning_err *err)
{
  size_t nmax = 2;
  for (size_t p = 0; p < fig->npanels; p++)
    for (size_t s = 0; s < fig->panel[p].nseries; s++)
      if (fig->panel[p].series[s].n > nmax) nmax = fig->panel[p].series[s].n;
  double *bx = malloc(2 * nmax * sizeof *bx);
  if (!bx) return coning_errf(err, CONING_ENOMEM, "plot: out of memory");
  static const char *const devs[] = {"pngcairo", "svgcairo"};
  static const char *const ext[] = {"png", "svg"};
  int rc = CONING_OK;
  for (int k = 0; k < 2 && !rc; k++) {
    char name[512];
    snprintf(name, sizeof name, "%s.%s", base, ext[k]);
    coning_outfile *f;
    if ((rc = coning_outfile_open(o, name, &f, err))) break;
    /* PLplot writes and closes a stream of its own on the temporary */
    const int fd = dup(fileno(coning_outfile_stream(f)));
    FILE *pf = fd >= 0 ? fdopen(fd, "wb") : NULL;
    if (!pf) {
      if (fd >= 0) close(fd);
      coning_outfile_discard(f);
      rc = coning_errf(err, CONING_EIO, "plot: %s: cannot open a stream", name);
      break;
    }
    draw_args a = {fig, devs[k], pf, bx, bx + nmax};
    if ((rc = coning_plot_guarded(draw_guarded, &a, err))) {
      coning_outfile_discard(f);
      break;
    }
    rc = coning_outfile_commit(f, err);
  }
  free(bx);
  return rc;
}
