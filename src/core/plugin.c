/* src/core/plugin.c -- libraries opened when first used (core/plugin.h).
 *
 * Why dlopen and not a link: linking libconing against PLplot made every
 * program that loads libconing map PLplot, cairo, pango and their
 * dependencies (36 libraries, 63 MB, and most of `coning check`'s start-up
 * time) whether it plots or not. The library is looked for beside
 * libconing (the build tree, or the installed libdir) so that the pair
 * always match. */
#define _GNU_SOURCE /* dladdr */
#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>
#include "core/plugin.h"

enum { MAX_PLUGINS = 4 };

/* The opened libraries: handles are process-wide by nature (the loader's),
 * so this table is the library's one piece of shared state, written under
 * the lock and never freed. */
static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static struct {
  const char *soname;
  void *handle;
} opened[MAX_PLUGINS];

static void *open_beside(const char *soname, char *why, size_t len)
{
  Dl_info info;
  char path[4096];
  if (dladdr((void *)&coning_plugin_symbol, &info) && info.dli_fname) {
    const char *slash = strrchr(info.dli_fname, '/');
    if (slash) {
      snprintf(path, sizeof path, "%.*s/%s", (int)(slash - info.dli_fname),
               info.dli_fname, soname);
      void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
      if (h) return h;
    }
  }
  void *h = dlopen(soname, RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    const char *e = dlerror();
    snprintf(why, len, "%s", e ? e : "not found");
  }
  return h;
}

int coning_plugin_symbol(const char *soname, const char *symbol, void **fn,
                         coning_err *err)
{
  char why[1024] = "";
  void *h = NULL;
  pthread_mutex_lock(&lock);
  size_t i = 0;
  for (; i < MAX_PLUGINS && opened[i].soname; i++)
    if (!strcmp(opened[i].soname, soname)) break;
  if (i < MAX_PLUGINS && opened[i].soname)
    h = opened[i].handle;
  else if ((h = open_beside(soname, why, sizeof why)) && i < MAX_PLUGINS)
    opened[i].soname = soname, opened[i].handle = h;
  pthread_mutex_unlock(&lock);
  if (!h)
    return coning_errf(err, CONING_EINTERNAL, "cannot load %s: %s", soname,
                       why);
  dlerror();
  *fn = dlsym(h, symbol);
  if (!*fn)
    return coning_errf(err, CONING_EINTERNAL, "%s: no symbol %s", soname,
                       symbol);
  return CONING_OK;
}
