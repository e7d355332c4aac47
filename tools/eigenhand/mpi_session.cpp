#include "tools/eigenhand/mpi_session.hpp"

#include <cstdlib>
#include <stdexcept>

#ifdef EIGENHAND_WITH_MPI
#include <mpi.h>
#endif

namespace eigenhand::cli {

bool launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

MpiSession::MpiSession() {
  if (!launched_by_mpirun()) return;
#ifdef EIGENHAND_WITH_MPI
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  active_ = true;
#else
  throw std::runtime_error("launched by mpirun, but this eigenhand was built without MPI (install libopenmpi-dev)");
#endif
}

MpiSession::~MpiSession() {
#ifdef EIGENHAND_WITH_MPI
  if (active_) MPI_Finalize();
#endif
}

void MpiSession::barrier() const {
#ifdef EIGENHAND_WITH_MPI
  if (active_) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

int MpiSession::max_over_ranks(int v) const {
#ifdef EIGENHAND_WITH_MPI
  if (active_) {
    int out = v;
    MPI_Allreduce(&v, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return out;
  }
#endif
  return v;
}

}  // namespace eigenhand::cli
