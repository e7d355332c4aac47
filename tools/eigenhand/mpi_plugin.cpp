// The MPI calls eigenhand makes, in a module of their own that the binary
// loads only when mpirun started it (mpi_session.cpp). Why not link libmpi
// into the binary: Debian's sequential MUMPS (under Ipopt) carries stub C
// MPI functions (MPI_Comm_rank, ...) and comes first in the binary's library
// order, so every rank saw itself as rank 0 (measured). Loaded with
// RTLD_DEEPBIND, this module binds its MPI calls to libmpi, and MUMPS keeps
// its stubs.
#include <mpi.h>

extern "C" {

int eigenhand_mpi_init(int* rank, int* size) {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) return 1;
  MPI_Comm_rank(MPI_COMM_WORLD, rank);
  MPI_Comm_size(MPI_COMM_WORLD, size);
  return 0;
}

void eigenhand_mpi_barrier() { MPI_Barrier(MPI_COMM_WORLD); }

int eigenhand_mpi_max(int v) {
  int out = v;
  MPI_Allreduce(&v, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

void eigenhand_mpi_finalize() { MPI_Finalize(); }
}
