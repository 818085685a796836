/* tests/plot_test.c -- plots are written (PNG and SVG, renamed into place),
 * and PLplot can neither end the process nor print: its fatal error
 * (plexit, which calls exit() whatever its handler returns) and its
 * warnings (plabort) come back as errors from the guarded draw, after
 * which plotting still works. Before the guard, the fatal case ended this
 * process with PLplot's "Program aborted". */
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <plplot.h>
#include "check.h"
#include "util.h"
#include "core/plot_impl.h"

/* PLplot's own fatal-error and warning entry points (plplotP.h, exported
 * by libplplot) */
void plexit(const char *msg);
void plabort(const char *msg);

static void fatal(void *ctx)
{
  (void)ctx;
  plexit("coning plot_test: a fatal PLplot error");
}

static void warn(void *ctx)
{
  (void)ctx;
  plabort("coning plot_test: a PLplot warning");
}

static size_t file_size(const char *path)
{
  struct stat st;
  return stat(path, &st) == 0 ? (size_t)st.st_size : 0;
}

static void write_figure(const char *dir, const char *base)
{
  coning_err err = {0};
  coning_outdir *o = coning_outdir_alloc(dir, &err);
  CHECK(o != NULL, "outdir: %s", err.msg);
  if (!o) return;
  double x[50], y[50];
  for (int i = 0; i < 50; i++)
    x[i] = 0.1 * i, y[i] = sin(2.385 * x[i]);
  coning_figure fig;
  memset(&fig, 0, sizeof fig);
  fig.title = "plot_test";
  fig.npanels = 1;
  fig.panel[0] = (coning_panel){.title = "sine", .xlabel = "x", .ylabel = "y"};
  fig.panel[0].series[0] = (coning_series){x, y, 50, NULL, 0};
  fig.panel[0].nseries = 1;
  CHECK_OK(coning_plot_write(&fig, o, base, &err), &err);
  coning_outdir_free(o);
  char png[512], svg[512];
  snprintf(png, sizeof png, "%s/%s.png", dir, base);
  snprintf(svg, sizeof svg, "%s/%s.svg", dir, base);
  CHECK(file_size(png) > 1000 && file_size(svg) > 1000, "%s: %zu, %zu bytes",
        base, file_size(png), file_size(svg));
  FILE *f = fopen(png, "rb");
  unsigned char sig[8] = {0};
  if (f) {
    CHECK(fread(sig, 1, 8, f) == 8, "png read");
    fclose(f);
  }
  CHECK(!memcmp(sig, "\x89PNG\r\n\x1a\n", 8), "%s is not a PNG", png);
}

int main(void)
{
  coning_init();
  const char *dir = CONING_BINARY_DIR "/plot_test_out";
  write_figure(dir, "before");
  coning_err err = {0};
  int rc = coning_plot_guarded(fatal, NULL, &err);
  CHECK(rc == CONING_EINTERNAL && strstr(err.msg, "a fatal PLplot error"),
        "fatal: rc %d \"%s\"", rc, err.msg);
  rc = coning_plot_guarded(warn, NULL, &err);
  CHECK(rc == CONING_EINTERNAL && strstr(err.msg, "a PLplot warning"),
        "warning: rc %d \"%s\"", rc, err.msg);
  /* PLplot is usable after both */
  write_figure(dir, "after");
  return check_report("plot_test");
}
