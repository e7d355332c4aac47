// The CLI's side of the backends (cmake/backends.cmake): the tables of
// FCL's, assimp's, Ipopt's and CHOLMOD's calls come from modules beside the binary (or
// in ../lib/eigenhand), each loaded the first time a command asks for it, so
// that a command that never does not load those libraries at its start.
#include <dlfcn.h>


#include "lib/geometry/assimp_backend.hpp"
#include "lib/geometry/fcl_backend.hpp"
#include "solvers/cholmod_backend.hpp"
#include "solvers/ipopt_backend.hpp"
#include "tools/eigenhand/module_loader.hpp"

namespace eigenhand {
namespace {

// The table `symbol` of the module `file`, loaded once (module_loader.hpp).
template <class Table>
const Table& load_table(const char* file, const char* symbol, const char* library) {
  const cli::LoadedModule m = cli::load_module(file, library, RTLD_NOW | RTLD_LOCAL);
  return *reinterpret_cast<const Table* (*)()>(cli::module_symbol(m, library, symbol))();
}

// A function-local static initialized by a throwing call is retried on the
// next call, so a missing module is reported every time it is asked for.
}  // namespace

const geometry::FclBackend& geometry::fcl_backend() {
  static const FclBackend& t = load_table<FclBackend>(EIGENHAND_FCL_MODULE, "eigenhand_fcl_backend", "FCL");
  return t;
}

const geometry::AssimpBackend& geometry::assimp_backend() {
  static const AssimpBackend& t = load_table<AssimpBackend>(EIGENHAND_ASSIMP_MODULE, "eigenhand_assimp_backend", "assimp");
  return t;
}

const solvers::IpoptBackend& solvers::ipopt_backend() {
  static const IpoptBackend& t = load_table<IpoptBackend>(EIGENHAND_IPOPT_MODULE, "eigenhand_ipopt_backend", "Ipopt");
  return t;
}

const solvers::CholmodBackend& solvers::cholmod_backend() {
  static const CholmodBackend& t = load_table<CholmodBackend>(EIGENHAND_CHOLMOD_MODULE, "eigenhand_cholmod_backend", "CHOLMOD");
  return t;
}

}  // namespace eigenhand
