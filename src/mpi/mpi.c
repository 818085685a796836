/* src/mpi/mpi.c -- libconing_mpi: the MPI ranks of a sweep (coning_ranks,
 * coning/analysis.h) over MPI_COMM_WORLD, for the CLI under mpirun.
 *
 * A library of its own, opened by the CLI only when it was started by
 * mpirun (OMPI_COMM_WORLD_SIZE or PMI_SIZE set), so that libconing links
 * no MPI and a plain `coning check` or `import coning` maps no libmpi
 * (issues 13 and 15). Thread safety: MPI is initialised with
 * MPI_THREAD_FUNNELED; call every operation from the thread that called
 * coning_mpi_start(). */
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <mpi.h>
#include "coning/analysis.h"
#include "core/mpi_impl.h"

static int op_max(void *ctx, int v)
{
  (void)ctx;
  int all = v;
  MPI_Allreduce(&v, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return all;
}

static int op_bcast(void *ctx, int v)
{
  (void)ctx;
  MPI_Bcast(&v, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return v;
}

static int op_gather(void *ctx, const char *text, size_t len, char **all,
                     size_t *alllen)
{
  (void)ctx;
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  *all = NULL;
  *alllen = 0;
  /* every rank takes part in every collective, even one that will fail */
  int mylen = len > INT_MAX ? -1 : (int)len, *lens = NULL, *displs = NULL;
  if (rank == 0) {
    lens = calloc((size_t)size, sizeof *lens);
    displs = calloc((size_t)size, sizeof *displs);
    if (!lens || !displs) mylen = -2;
  }
  int bad = op_max(NULL, mylen < 0 ? 1 : 0);
  if (bad) {
    free(lens);
    free(displs);
    return CONING_EINTERNAL;
  }
  MPI_Gather(&mylen, 1, MPI_INT, lens, 1, MPI_INT, 0, MPI_COMM_WORLD);
  long total = 0;
  char *buf = NULL;
  if (rank == 0) {
    for (int r = 0; r < size; r++) {
      displs[r] = (int)total;
      total += lens[r];
    }
    buf = total < INT_MAX ? malloc((size_t)total + 1) : NULL;
  }
  bad = op_bcast(NULL, rank == 0 && !buf ? 1 : 0);
  if (bad) {
    free(lens);
    free(displs);
    return CONING_ENOMEM;
  }
  MPI_Gatherv(text, mylen, MPI_CHAR, buf, lens, displs, MPI_CHAR, 0,
              MPI_COMM_WORLD);
  free(lens);
  free(displs);
  if (rank == 0) {
    buf[total] = '\0';
    *all = buf;
    *alllen = (size_t)total;
  }
  return CONING_OK;
}

int coning_mpi_start(int *argc, char ***argv, coning_ranks *r)
{
  int provided = 0;
  if (MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided) !=
      MPI_SUCCESS)
    return CONING_EINTERNAL;
  memset(r, 0, sizeof *r);
  MPI_Comm_rank(MPI_COMM_WORLD, &r->rank);
  MPI_Comm_size(MPI_COMM_WORLD, &r->size);
  r->max = op_max;
  r->bcast = op_bcast;
  r->gather = op_gather;
  return CONING_OK;
}

void coning_mpi_stop(void)
{
  MPI_Finalize();
}
