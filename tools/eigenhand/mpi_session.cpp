#include "tools/eigenhand/mpi_session.hpp"

#include "tools/eigenhand/module_loader.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace eigenhand::cli {
namespace {

// The MPI module (mpi_plugin.cpp) and its functions, loaded on first use.
struct MpiModule {
  int (*init)(int*, int*) = nullptr;
  void (*barrier)() = nullptr;
  int (*max)(int) = nullptr;
  void (*finalize)() = nullptr;
};

const MpiModule& module() {
  static const MpiModule m = [] {
#ifndef EIGENHAND_MPI_MODULE
    throw std::runtime_error("launched by mpirun, but this eigenhand was built without MPI (install libopenmpi-dev)");
    return MpiModule{};
#else
    const LoadedModule h = load_module(EIGENHAND_MPI_MODULE, "MPI", RTLD_NOW | RTLD_LOCAL | RTLD_DEEPBIND);
    MpiModule mm;
    mm.init = reinterpret_cast<int (*)(int*, int*)>(module_symbol(h, "MPI", "eigenhand_mpi_init"));
    mm.barrier = reinterpret_cast<void (*)()>(module_symbol(h, "MPI", "eigenhand_mpi_barrier"));
    mm.max = reinterpret_cast<int (*)(int)>(module_symbol(h, "MPI", "eigenhand_mpi_max"));
    mm.finalize = reinterpret_cast<void (*)()>(module_symbol(h, "MPI", "eigenhand_mpi_finalize"));
    return mm;
#endif
  }();
  return m;
}

}  // namespace

bool launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

MpiSession::MpiSession() {
  if (!launched_by_mpirun()) return;
  if (module().init(&rank_, &size_) != 0) throw std::runtime_error("MPI_Init_thread failed");
  active_ = true;
}

MpiSession::~MpiSession() {
  if (active_) module().finalize();
}

void MpiSession::barrier() const {
  if (active_) module().barrier();
}

int MpiSession::max_over_ranks(int v) const { return active_ ? module().max(v) : v; }

}  // namespace eigenhand::cli
