// The calls into SuiteSparse CHOLMOD, reached through one table of
// functions: in a program linked with eigenhand's libraries the table is
// CHOLMOD's own code (solvers/cholmod_backend.cpp, linked in); the eigenhand
// CLI loads that code as a module the first time a design QP takes the
// sparse shared system instead (cmake/backends.cmake), so that a command
// that never does so does not pay for loading CHOLMOD and the LAPACK, BLAS,
// METIS and OpenMP libraries it pulls in (about 2 ms of each start on the
// 2-core reference machine: docs/speed-targets.md). SparseCholesky
// (sparse_cholesky.hpp) is the interface.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace eigenhand::solvers {

struct CholmodBackend {
  // A factorization object (opaque), and its end.
  void* (*create)();
  void (*destroy)(void* factor);
  // The ordering and symbolic factor of the pattern of `lower` (the lower
  // triangle, diagonal included, compressed); the numeric factor for values
  // on that pattern. False if CHOLMOD fails.
  bool (*analyze)(void* factor, const Eigen::SparseMatrix<double>& lower);
  bool (*factor)(void* factor, const Eigen::SparseMatrix<double>& lower);
  // K^-1 b for the last factored K.
  Eigen::MatrixXd (*solve_matrix)(const void* factor, const Eigen::MatrixXd& b);
  Eigen::VectorXd (*solve_vector)(const void* factor, const Eigen::VectorXd& b);
};

// The table (linked in, or loaded on the first call: see above). Throws
// std::runtime_error when it is to be loaded and cannot be.
const CholmodBackend& cholmod_backend();

}  // namespace eigenhand::solvers
