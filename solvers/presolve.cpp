#include "solvers/presolve.hpp"

#include <algorithm>
#include <utility>

namespace eigenhand::solvers {

std::vector<Eigen::Index> independent_rows(const Eigen::MatrixXd& A, double threshold) {
  if (A.rows() == 0 || A.cols() == 0) return {};
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A.cols(), A.rows());
  const Eigen::Index rank = qr.setThreshold(threshold).compute(A.transpose()).rank();
  const int* piv = qr.colsPermutation().indices().data();
  std::vector<Eigen::Index> keep(piv, piv + rank);
  std::sort(keep.begin(), keep.end());
  return keep;
}

Eigen::Index drop_dependent_rows(Eigen::MatrixXd& A, Eigen::VectorXd& b, double threshold) {
  const std::vector<Eigen::Index> keep = independent_rows(A, threshold);
  const auto kept = static_cast<Eigen::Index>(keep.size());
  if (kept == A.rows()) return 0;
  const Eigen::Index dropped = A.rows() - kept;
  Eigen::MatrixXd A2 = A(keep, Eigen::all);
  Eigen::VectorXd b2 = b(keep);
  A = std::move(A2);
  b = std::move(b2);
  return dropped;
}

}  // namespace eigenhand::solvers
