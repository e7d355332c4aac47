#include "solvers/sparse_cholesky.hpp"

#include <Eigen/CholmodSupport>

namespace eigenhand::solvers {

struct SparseCholesky::Impl {
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> llt;
};

SparseCholesky::SparseCholesky() : impl_(std::make_unique<Impl>()) {}
SparseCholesky::~SparseCholesky() = default;

bool SparseCholesky::analyze(const Eigen::SparseMatrix<double>& lower) {
  impl_->llt.analyzePattern(lower);
  return impl_->llt.info() == Eigen::Success;
}

bool SparseCholesky::factor(const Eigen::SparseMatrix<double>& lower) {
  impl_->llt.factorize(lower);
  return impl_->llt.info() == Eigen::Success;
}

Eigen::MatrixXd SparseCholesky::solve(const Eigen::MatrixXd& b) const { return impl_->llt.solve(b); }
Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const { return impl_->llt.solve(b); }

}  // namespace eigenhand::solvers
