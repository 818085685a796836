/* tests/rhs_alloc_test.c -- every registered model's right-hand side is
 * allocation-free and lock-free (house style; issue 15), on the
 * parameters of its example deck.
 *
 * The test executable interposes malloc & co. and pthread_mutex_lock (an
 * executable's definitions come first in the dynamic symbol lookup of
 * every shared library: libconing, GSL, OpenBLAS, libm) and counts calls
 * made while a right-hand side runs. Under AddressSanitizer, which owns
 * malloc, allocations are counted through its allocator hooks instead (and
 * the shared libraries' mutex calls are not seen: the plain build is the
 * one that checks locks).
 * After one uncounted call (a library may set itself up on first use),
 * each model's rhs is called at its initial state, at a later time and at
 * a perturbed state; then a short integration with the default method
 * and no sample callback is counted whole (the integrator's loop must not
 * allocate either).
 *
 * `known` lists the models whose rhs is known to fail, with the reason; the
 * test fails if one of them passes (remove it then), or if any other
 * model allocates or locks. */
#define _GNU_SOURCE /* RTLD_NEXT */
#include <dlfcn.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "check.h"
#include "coning/coning.h"
#include "coning/run.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HAVE_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define HAVE_ASAN 1
#endif

static volatile int counting;
static volatile unsigned long nalloc, nlock;

#ifdef HAVE_ASAN
/* the sanitizer runtime's hook (sanitizer/allocator_interface.h, which GCC
 * does not install) */
int __sanitizer_install_malloc_and_free_hooks(
    void (*malloc_hook)(const volatile void *, size_t),
    void (*free_hook)(const volatile void *));
static void on_malloc(const volatile void *p, size_t n)
{
  (void)p, (void)n;
  if (counting) nalloc++;
}
static void on_free(const volatile void *p)
{
  (void)p;
  if (counting) nalloc++;
}
#else
/* glibc's own entry points, which its malloc & co. are aliases of */
extern void *__libc_malloc(size_t);
extern void *__libc_calloc(size_t, size_t);
extern void *__libc_realloc(void *, size_t);
extern void *__libc_memalign(size_t, size_t);
extern void __libc_free(void *);

void *malloc(size_t n)
{
  if (counting) nalloc++;
  return __libc_malloc(n);
}
void *calloc(size_t a, size_t b)
{
  if (counting) nalloc++;
  return __libc_calloc(a, b);
}
void *realloc(void *p, size_t n)
{
  if (counting) nalloc++;
  return __libc_realloc(p, n);
}
void free(void *p)
{
  if (counting && p) nalloc++;
  __libc_free(p);
}
void *memalign(size_t al, size_t n)
{
  if (counting) nalloc++;
  return __libc_memalign(al, n);
}
void *aligned_alloc(size_t al, size_t n)
{
  if (counting) nalloc++;
  return __libc_memalign(al, n);
}
int posix_memalign(void **p, size_t al, size_t n)
{
  if (counting) nalloc++;
  *p = __libc_memalign(al, n);
  return *p ? 0 : 12; /* ENOMEM */
}
#endif

/* The next definitions (glibc's), looked up on first use: libraries'
 * constructors lock before main runs. */
static int (*real_lock)(pthread_mutex_t *), (*real_trylock)(pthread_mutex_t *);

int pthread_mutex_lock(pthread_mutex_t *m)
{
  if (!real_lock)
    real_lock =
        (int (*)(pthread_mutex_t *))dlsym(RTLD_NEXT, "pthread_mutex_lock");
  if (counting) nlock++;
  return real_lock(m);
}
int pthread_mutex_trylock(pthread_mutex_t *m)
{
  if (!real_trylock)
    real_trylock =
        (int (*)(pthread_mutex_t *))dlsym(RTLD_NEXT, "pthread_mutex_trylock");
  if (counting) nlock++;
  return real_trylock(m);
}

/* Each model with a right-hand side and the deck its parameters come
 * from (model: the deck's model replaced by this one). */
static const struct {
  const char *model, *deck, *as;
} decks[] = {
    {"gyrostat", "examples/aec/gyrostat_rigid.yaml", NULL},
    {"aec_bearing", "examples/aec/aec_table1.yaml", NULL},
    {"aec_spinning", "examples/aec/aec_table1.yaml", "aec_spinning"},
    {"despin_exact", "examples/despin/exact_simulate.yaml", NULL},
    {"despin_body", "examples/despin/exact_simulate.yaml", "despin_body"},
    {"despin_first_order", "examples/despin/exact_simulate.yaml",
     "despin_first_order"},
    {"despin_normal", "examples/despin/exact_simulate.yaml", "despin_normal"},
    {"despin_averaged", "examples/despin/averaged.yaml", NULL},
    {"flex_appendage_simplified", "examples/flexible/simplified_simulate.yaml",
     NULL},
    {"flex_appendage", "examples/flexible/appendage_ring.yaml", NULL},
    {"flexible_dualspin", "examples/flexible/jets.yaml", NULL},
    {"missile_linear", "examples/coning/missile_finned.yaml", NULL},
    {"missile_roll", "examples/coning/missile_lockin_sub.yaml", NULL},
    {"missile_6dof", "examples/coning/missile_6dof_lockin.yaml", NULL},
    {"coning_moments", "examples/coning/spacecraft_moments_sim.yaml", NULL},
    {"precession_damper", "examples/coning/damper_oblate.yaml", NULL},
    {"jet_damping", "examples/coning/jet_damping_sim.yaml", NULL},
    {"pam_slag", "examples/coning/pam_fig4.yaml", NULL},
    {"projectile_linear", "examples/projectile/m107_muzzle.yaml", NULL},
    {"projectile_6dof", "examples/projectile/m107_charge8.yaml", NULL},
    /* the benchmark deck: a damper on each body (bench/spinner_bench.c) */
    {"spinner", "examples/spinner/dual_spin_dampers.yaml", NULL},
    /* no example deck: the one of docs/dev/adding-a-model.md, damper on */
    {"symmetric_top", NULL, NULL},
};

static const char symmetric_top_deck[] =
    "model: symmetric_top\n"
    "parameters: {A: 100, C: 150, w3: 2, k: 5, T_s: 0.1}\n"
    "initial: {cone: \"2 deg\"}\n"
    "analysis: simulate\n";

/* Known to fail, and why (none at present: despin_exact's 3x3 and
 * despin_body's 4x4 solves, which went through GSL's Cholesky and so
 * OpenBLAS's dtrsv with its buffer lock, are written out for their fixed
 * sizes). A NULL model ends the list. */
static const struct {
  const char *model, *why;
} known[] = {
    {NULL, NULL},
};

static const char *known_why(const char *name)
{
  for (size_t i = 0; known[i].model; i++)
    if (!strcmp(known[i].model, name)) return known[i].why;
  return NULL;
}

static int deck_of(const char *name, const char **rel, const char **as)
{
  for (size_t i = 0; i < sizeof decks / sizeof decks[0]; i++)
    if (!strcmp(decks[i].model, name))
      return *rel = decks[i].deck, *as = decks[i].as, 1;
  return 0;
}

/* The deck of table entry rel (NULL: the inline one). */
static int deck_open(coning_deck **d, const char *rel, coning_err *err)
{
  if (!rel)
    return coning_deck_parse(d, "symmetric_top.yaml", symmetric_top_deck,
                             strlen(symmetric_top_deck), err);
  char path[1024];
  snprintf(path, sizeof path, "%s/%s", CONING_SOURCE_DIR, rel);
  return coning_deck_load(d, path, err);
}

/* Counted calls of m's rhs; returns allocations + locks, into *na, *nl. */
static int check_model(const coning_model *m, unsigned long *na,
                       unsigned long *nl, coning_err *err)
{
  const char *as = NULL, *rel = NULL;
  deck_of(m->name, &rel, &as);
  coning_units *u = coning_units_alloc(err);
  coning_deck *d = NULL;
  coning_case c;
  memset(&c, 0, sizeof c);
  void *ws = NULL;
  int rc = !u || deck_open(&d, rel, err);
  char set[128];
  snprintf(set, sizeof set, "model=%s", as ? as : m->name);
  if (!rc && as) rc = coning_deck_set(d, set, err);
  if (!rc) rc = coning_case_setup(&c, d, u, err);
  if (!rc && c.model != m)
    rc = coning_errf(err, CONING_EINPUT, "%s is a %s deck",
                     rel ? rel : "the inline deck", c.model->name);
  const size_t n = rc ? 0 : coning_model_dim(m, c.p);
  if (!rc) rc = coning_model_ws_alloc(m, c.p, &ws, err);
  double *y = calloc(3 * (n ? n : 1), sizeof *y), *yp = y + n, *f = yp + n;
  if (!rc) rc = m->init(c.p, y, err);
  if (!rc) {
    for (size_t i = 0; i < n; i++) /* a nearby state, all components moved */
      yp[i] = y[i] * (1 + 1.7e-3 * (double)((i % 5) + 1)) + 1e-6;
    int s = m->rhs(0.0, y, f, c.p, ws); /* first use: not counted */
    nalloc = nlock = 0;
    counting = 1;
    s |= m->rhs(0.0, y, f, c.p, ws);
    s |= m->rhs(0.37, y, f, c.p, ws);
    for (int k = 0; k < 8; k++)
      s |= m->rhs(0.1 * k, yp, f, c.p, ws);
    counting = 0;
    *na = nalloc, *nl = nlock;
    if (s) rc = coning_errf(err, CONING_ENUMERIC, "rhs returned %d", s);
  }
  free(y);
  coning_model_ws_free(m, ws);
  coning_case_release(&c);
  coning_deck_free(d);
  coning_units_free(u);
  return rc;
}

/* A short run with the default method, counted whole. */
static int check_integrator(unsigned long *na, unsigned long *nl,
                            coning_err *err)
{
  const coning_model *m = coning_model_find("gyrostat");
  const char *as, *rel;
  deck_of("gyrostat", &rel, &as);
  coning_units *u = coning_units_alloc(err);
  coning_deck *d = NULL;
  coning_case c;
  memset(&c, 0, sizeof c);
  int rc = !u || deck_open(&d, rel, err) || coning_case_setup(&c, d, u, err);
  coning_integ *w = NULL;
  double y0[64];
  if (!rc) rc = m->init(c.p, y0, err);
  if (!rc) {
    coning_integ_opts o;
    coning_integ_opts_default(&o);
    o.t_end = 5.0, o.dt_out = 0.05;
    if (!(w = coning_integ_alloc(m, c.p, &o, err))) rc = err->code;
  }
  if (!rc) {
    nalloc = nlock = 0;
    counting = 1;
    rc = coning_integ_run(w, y0, NULL, NULL, NULL, NULL, err);
    counting = 0;
    *na = nalloc, *nl = nlock;
  }
  coning_integ_free(w);
  coning_case_release(&c);
  coning_deck_free(d);
  coning_units_free(u);
  return rc;
}

int main(void)
{
#ifdef HAVE_ASAN
  __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);
#endif
  coning_init();
  /* the interposer itself: a counted malloc and lock are seen */
  counting = 1;
  nalloc = nlock = 0;
  void *volatile probe = malloc(24);
  pthread_mutex_t mx = PTHREAD_MUTEX_INITIALIZER;
  pthread_mutex_lock(&mx);
  pthread_mutex_unlock(&mx);
  counting = 0;
  free(probe);
  CHECK(nalloc >= 1 && nlock == 1, "interposer blind: %lu allocs, %lu locks",
        nalloc, nlock);

  size_t nmodels = 0;
  for (const coning_model *const *mp = coning_models(); *mp; mp++) {
    const coning_model *m = *mp;
    if (!m->rhs) continue;
    nmodels++;
    const char *as, *rel;
    if (!deck_of(m->name, &rel, &as)) {
      CHECK(0, "model %s has a rhs but no deck in this test's table", m->name);
      continue;
    }
    unsigned long na = 0, nl = 0;
    coning_err err;
    coning_err_clear(&err);
    int rc = check_model(m, &na, &nl, &err);
    CHECK(rc == 0, "%s: %s", m->name, err.msg);
    if (rc) continue;
    const char *why = known_why(m->name);
    printf("%-26s rhs: %lu allocations, %lu locks in 10 calls%s%s\n", m->name,
           na, nl, why ? "  (known: " : "", why ? why : "");
    if (!why) {
      CHECK(na == 0 && nl == 0, "%s: rhs allocates (%lu) or locks (%lu)",
            m->name, na, nl);
    } else {
#ifndef HAVE_ASAN
      /* (under ASan the libraries' locks bypass the interposer -- measured:
       * a known locker shows none there -- so the plain build checks this) */
      CHECK(na + nl > 0,
            "%s: now allocation- and lock-free: remove it from known", m->name);
#endif
    }
  }
  CHECK(nmodels >= 21, "only %zu models with a rhs", nmodels);
  unsigned long na = 0, nl = 0;
  coning_err err;
  coning_err_clear(&err);
  CHECK_OK(check_integrator(&na, &nl, &err), &err);
  printf("integrator (default method, gyrostat, 5 s): %lu allocations, %lu "
         "locks\n",
         na, nl);
  CHECK(na == 0 && nl == 0, "coning_integ_run allocates (%lu) or locks (%lu)",
        na, nl);
  return check_report("rhs_alloc");
}
