/* src/core/plugin.h -- the libraries libconing opens only when they are
 * used (issue 13): libconing_plot (PLplot and cairo) on the first plot,
 * and, for the CLI, libconing_mpi (OpenMPI) under mpirun. A process that
 * does neither -- `import coning`, `coning check` -- maps none of them.
 * Not installed.
 *
 * Thread safety: coning_plugin_symbol() may be called from any thread; a
 * library is opened once per process and never closed. */
#ifndef CONING_PLUGIN_H
#define CONING_PLUGIN_H
#include "coning/err.h"

/* Open the library `soname` (looked for first in the directory libconing
 * itself was loaded from, then on the loader's path), once, and find
 * `symbol` in it. CONING_EINTERNAL with dlerror()'s text if either is
 * missing. */
int coning_plugin_symbol(const char *soname, const char *symbol, void **fn,
                         coning_err *err);

#endif
