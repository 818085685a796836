/* src/core/output_impl.h -- what output.c (files) and outdir.c (the run that
 * owns the directory) share. Private to src/core. */
#ifndef CONING_OUTPUT_IMPL_H
#define CONING_OUTPUT_IMPL_H

#include <pthread.h>
#include <stdio.h>
#include <sys/types.h>
#include "coning/output.h"

typedef struct {
  char **v;
  size_t n, cap;
} strlist;

typedef struct {
  dev_t dev;
  ino_t ino;
  char *path; /* as given, for messages */
} file_id;

enum { OUTDIR_PLAIN, OUTDIR_BEGUN, OUTDIR_CLOSED };

struct coning_outdir {
  char *dir;
  pthread_mutex_t mu; /* every field below; files may be opened and
                         committed from several threads, and a signal
                         watcher may close the directory under them */
  int state;
  char *stage;     /* DIR/.coning-run.PID once begun */
  char *lock_path; /* DIR/.coning.lock */
  int lock_fd, lock_created;
  char *created;  /* the top-most directory begin() made, or NULL */
  strlist staged; /* names committed into the stage */
  strlist direct; /* names written in place (journals) */
  strlist moved;  /* names moved into stage/.aside (undo on abandon) */
  strlist old;    /* the previous run's manifest */
  file_id *prot;  /* this run's input files */
  size_t nprot;
  coning_outfile **open; /* files not yet committed or discarded */
  size_t nopen, capopen;
  unsigned long long limit, total; /* bytes; limit 0: none */
};

struct coning_outfile {
  coning_outdir *o;
  FILE *f;
  char *tmp, *final, *name;
  unsigned long long counted; /* bytes already added to o->total */
};

/* Called by output.c with o->mu held. */
int coning__outdir_protected(const coning_outdir *o, const char *path);
int coning__strlist_add(strlist *l, const char *s);
int coning__strlist_has(const strlist *l, const char *s);
/* Add n bytes to the run's total; CONING_EINPUT past the limit. Takes
 * o->mu. */
int coning__outdir_account(coning_outdir *o, unsigned long long n,
                           coning_err *err);

#endif
