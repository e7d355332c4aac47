#include "solvers/sparse_cholesky.hpp"

#include "solvers/cholmod_backend.hpp"

namespace eigenhand::solvers {

// CHOLMOD's factorization object, made by the first analyze() (so that an
// interior point that never takes the sparse path never reaches CHOLMOD).
struct SparseCholesky::Impl {
  void* factor = nullptr;
  ~Impl() {
    if (factor) cholmod_backend().destroy(factor);
  }
};

SparseCholesky::SparseCholesky() : impl_(std::make_unique<Impl>()) {}
SparseCholesky::~SparseCholesky() = default;

bool SparseCholesky::analyze(const Eigen::SparseMatrix<double>& lower) {
  if (!impl_->factor) impl_->factor = cholmod_backend().create();
  return cholmod_backend().analyze(impl_->factor, lower);
}

bool SparseCholesky::factor(const Eigen::SparseMatrix<double>& lower) { return cholmod_backend().factor(impl_->factor, lower); }

Eigen::MatrixXd SparseCholesky::solve(const Eigen::MatrixXd& b) const { return cholmod_backend().solve_matrix(impl_->factor, b); }
Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const { return cholmod_backend().solve_vector(impl_->factor, b); }

}  // namespace eigenhand::solvers
