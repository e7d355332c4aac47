// Every call into CHOLMOD (see cholmod_backend.hpp), through Eigen's
// CholmodDecomposition. Compiled twice: into the library
// eigenhand_cholmod_linked, and into the module the CLI loads
// (cmake/backends.cmake); the table is found under the C name
// eigenhand_cholmod_backend in both.
#include "solvers/cholmod_backend.hpp"

#include <Eigen/CholmodSupport>

namespace eigenhand::solvers {
namespace {

using Llt = Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower>;

void* create() { return new Llt(); }
void destroy(void* f) { delete static_cast<Llt*>(f); }

bool analyze(void* f, const Eigen::SparseMatrix<double>& lower) {
  static_cast<Llt*>(f)->analyzePattern(lower);
  return static_cast<Llt*>(f)->info() == Eigen::Success;
}

bool factor(void* f, const Eigen::SparseMatrix<double>& lower) {
  static_cast<Llt*>(f)->factorize(lower);
  return static_cast<Llt*>(f)->info() == Eigen::Success;
}

Eigen::MatrixXd solve_matrix(const void* f, const Eigen::MatrixXd& b) { return static_cast<const Llt*>(f)->solve(b); }
Eigen::VectorXd solve_vector(const void* f, const Eigen::VectorXd& b) { return static_cast<const Llt*>(f)->solve(b); }

const CholmodBackend kTable{create, destroy, analyze, factor, solve_matrix, solve_vector};
}  // namespace

#ifndef EIGENHAND_BACKEND_MODULE
// Linked in: the table itself. (The CLI defines cholmod_backend() as the
// loaded module's table instead, tools/eigenhand/backend_modules.cpp.)
const CholmodBackend& cholmod_backend() { return kTable; }
#endif

}  // namespace eigenhand::solvers

extern "C" __attribute__((visibility("default"))) const eigenhand::solvers::CholmodBackend* eigenhand_cholmod_backend() {
  return &eigenhand::solvers::kTable;
}
