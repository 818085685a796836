"""python/coning_build.py -- the cffi builder of coning's extension module
(API, out-of-line mode): the declarations below are compiled against the
library's public headers, so a field or signature that changes in C is a
compile error here, not a silent misreading at run time (issue 13).

Only opaque handles and functions cross the boundary; the one struct is the
caller-owned error record, declared with `...` so that the compiler, not
this file, fixes its layout.

Used by CMake (target `python`, in-tree: build/python/coning/) and by
setup.py (pip install --no-build-isolation ./python). Environment:
CONING_INCLUDE_DIR (default ../include), CONING_LIBRARY_DIR (default
../build), CONING_RPATH (run-time path of libconing; default the library
dir).
"""
import os
import sys

from cffi import FFI

HERE = os.path.dirname(os.path.abspath(__file__))
INC = os.environ.get("CONING_INCLUDE_DIR", os.path.join(HERE, "..", "include"))
LIB = os.environ.get("CONING_LIBRARY_DIR", os.path.join(HERE, "..", "build"))
RPATH = os.environ.get("CONING_RPATH", os.path.abspath(LIB))

CDEF = r"""
enum {
  CONING_OK = 0, CONING_EINPUT = 1025, CONING_ENUMERIC = 1026,
  CONING_EIO = 1027, CONING_ENOMEM = 1028, CONING_EINTERNAL = 1029,
  CONING_EINTR = 1030
};
typedef struct {
  int code;
  char msg[...];
  char file[...];
  int line, col;
  char key[...];
  char expected[...];
  ...;
} coning_err;

void coning_init(void);
const char *coning_version(void);
void coning_err_clear(coning_err *err);
const char *coning_err_name(int code);
void coning_free(void *p);

typedef struct coning_units coning_units;
coning_units *coning_units_alloc(coning_err *err);
void coning_units_free(coning_units *u);
int coning_units_parse(const coning_units *u, const char *text,
                       const char *si_unit, double *value, coning_err *err);

typedef struct coning_deck coning_deck;
int coning_deck_load(coning_deck **out, const char *path, coning_err *err);
int coning_deck_parse(coning_deck **out, const char *name, const char *text,
                      size_t len, coning_err *err);
void coning_deck_free(coning_deck *d);
int coning_deck_set(coning_deck *d, const char *assignment, coning_err *err);
int coning_deck_set_path(coning_deck *d, const char *path, const char *value,
                         coning_err *err);
const char *coning_deck_file(const coning_deck *d);
int coning_deck_set_base(coning_deck *d, const char *dir, coning_err *err);
const char *coning_deck_base(const coning_deck *d, char *buf, size_t len);

char *coning_models_json(void);
char *coning_analyses_json(void);

typedef struct coning_timeseries coning_timeseries;
coning_timeseries *coning_timeseries_alloc(void);
void coning_timeseries_free(coning_timeseries *ts);
size_t coning_timeseries_ncols(const coning_timeseries *ts);
size_t coning_timeseries_nrows(const coning_timeseries *ts);
const char *coning_timeseries_name(const coning_timeseries *ts, size_t j);
const char *coning_timeseries_unit(const coning_timeseries *ts, size_t j);
const char *coning_timeseries_doc(const coning_timeseries *ts, size_t j);
const char *coning_timeseries_display_unit(const coning_timeseries *ts,
                                           size_t j);
double coning_timeseries_display_scale(const coning_timeseries *ts, size_t j);
const double *coning_timeseries_data(const coning_timeseries *ts);

typedef void (*coning_progress_fn)(void *ctx, double frac, const char *what);
typedef struct coning_runner coning_runner;
int coning_runner_alloc(coning_runner **out, const coning_deck *d,
                        const coning_units *u, coning_err *err);
void coning_runner_free(coning_runner *r);
const char *coning_runner_model(const coning_runner *r);
const char *coning_runner_analysis(const coning_runner *r);
void coning_runner_set_threads(coning_runner *r, int nthreads);
void coning_runner_set_progress(coning_runner *r, coning_progress_fn fn,
                                void *ctx);
void coning_runner_set_limit(coning_runner *r, unsigned long long bytes);
int coning_runner_keep_series(coning_runner *r, int keep, coning_err *err);
int coning_runner_run(coning_runner *r, const char *outdir, coning_err *err);
const char *coning_runner_summary(const coning_runner *r);
const coning_timeseries *coning_runner_series(const coning_runner *r);

typedef struct coning_sweep_plan coning_sweep_plan;
int coning_sweep_plan_parse(coning_sweep_plan **out, const coning_deck *d,
                            const coning_units *u, coning_err *err);
void coning_sweep_plan_free(coning_sweep_plan *p);
size_t coning_sweep_plan_ncases(const coning_sweep_plan *p);
size_t coning_sweep_plan_shape(const coning_sweep_plan *p, size_t *dims,
                               size_t max);
size_t coning_sweep_plan_npaths(const coning_sweep_plan *p);
const char *coning_sweep_plan_path(const coning_sweep_plan *p, size_t i);
const char *coning_sweep_plan_unit(const coning_sweep_plan *p, size_t i);
int coning_sweep_plan_numeric(const coning_sweep_plan *p, size_t i);
const char *coning_sweep_plan_analysis(const coning_sweep_plan *p);
const char *const *coning_sweep_plan_results(const coning_sweep_plan *p);
const char *coning_sweep_plan_value(const coning_sweep_plan *p, size_t k,
                                    size_t i, char *buf, size_t len,
                                    double *num);
int coning_sweep_template(const coning_sweep_plan *p, const coning_deck *d,
                          const char *name, coning_deck **out, char **text,
                          coning_err *err);
int coning_sweep_case_record(const coning_sweep_plan *p,
                             const coning_deck *tmpl, const coning_units *u,
                             size_t k, coning_timeseries *series,
                             int *status, char **record, coning_err *err);
int coning_sweep_results_csv(const coning_sweep_plan *p,
                             const char *const *records, size_t n, char **csv,
                             coning_err *err);

extern "Python" void coning_py_progress(void *ctx, double frac,
                                        const char *what);
"""

ffibuilder = FFI()
ffibuilder.cdef(CDEF)
ffibuilder.set_source(
    "coning._coning",
    '#include "coning/coning.h"\n',
    include_dirs=[INC],
    library_dirs=[LIB],
    libraries=["coning"],
    extra_compile_args=["-Wall", "-Wextra", "-Wno-unused-parameter"],
    extra_link_args=["-Wl,-rpath," + RPATH],
)

if __name__ == "__main__":
    # python3 coning_build.py OUTDIR: compile the module into OUTDIR/coning/
    out = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else HERE)
    tmp = os.path.join(out, "cffi-tmp")
    os.makedirs(tmp, exist_ok=True)
    so = ffibuilder.compile(tmpdir=tmp, verbose=False)
    dest = os.path.join(out, "coning", os.path.basename(so))
    os.makedirs(os.path.dirname(dest), exist_ok=True)
    os.replace(so, dest)
    print(dest)
