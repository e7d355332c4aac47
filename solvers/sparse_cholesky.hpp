// Sparse Cholesky of a symmetric positive definite matrix through SuiteSparse
// CHOLMOD (supernodal or simplicial as CHOLMOD chooses, fill-reducing ordering
// chosen once from the pattern): the interior point's shared system when the
// Schur complement in the parameters is sparse (block_qp_ipm.hpp, kkt =
// sparse_cholmod). The pattern is analysed once; each factor() reuses it;
// factor() and solve() need analyze() first.
// CHOLMOD's calls are in cholmod_backend.cpp: callers see Eigen types only.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>

namespace eigenhand::solvers {

class SparseCholesky {
 public:
  SparseCholesky();
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  // `lower`: the lower triangle (diagonal included) of the matrix, compressed.
  // analyze: the ordering and symbolic factor of its pattern; factor: the
  // numeric factor for values on that pattern. False if CHOLMOD fails (the
  // matrix is not positive definite to working precision, or NaN).
  bool analyze(const Eigen::SparseMatrix<double>& lower);
  bool factor(const Eigen::SparseMatrix<double>& lower);
  // K^-1 b for the last factored K.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace eigenhand::solvers
