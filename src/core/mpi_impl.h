/* src/core/mpi_impl.h -- the entry points of libconing_mpi (src/mpi/mpi.c),
 * which the CLI opens under mpirun (core/plugin.h). Not installed. */
#ifndef CONING_MPI_IMPL_H
#define CONING_MPI_IMPL_H
#include "coning/analysis.h"

#define CONING_MPI_LIBRARY "libconing_mpi.so.0"

/* MPI_Init, then r = this rank, the number of ranks and the operations
 * over MPI_COMM_WORLD. CONING_OK or CONING_EINTERNAL. */
int coning_mpi_start(int *argc, char ***argv, coning_ranks *r);
typedef int (*coning_mpi_start_fn)(int *argc, char ***argv, coning_ranks *r);
/* MPI_Finalize. */
void coning_mpi_stop(void);
typedef void (*coning_mpi_stop_fn)(void);

#endif
