// An updated QR factorization of E_F' for the active-set solver's phase 2
// (active_set_lsq.cpp): E_F' = Q [R; 0] with Q explicit (k x k), R upper
// triangular (p x p), and A_F Q kept beside it, where F is the passive set.
//
// Why: a passive-set step changes F by one column, and a new column-pivoted
// QR of E_F' per step (with Q' applied to A_F') was the largest part of a
// solve. Here a column that enters adds a row to E_F', removed by p Givens
// rotations against R; a column that leaves is deleted by rotations that
// turn its row of Q into a unit vector (Golub and Van Loan, Matrix
// Computations, 4th ed., 6.5.2, the row deletion of a QR factorization).
// The same rotations act on Q and on A_F Q, so the null-space block of the
// step's least-squares problem comes without a product.
// Written here because neither Eigen (whose QR classes factor anew; only its
// JacobiRotation is a building block) nor SuiteSparse (CHOLMOD updates a
// Cholesky factor, SPQR factors anew) updates a dense QR by a row; the
// updated steps are tested against an SVD route through Eigen
// (tests/solvers/test_passive_qr_update.cpp).
//
// The step and the multipliers computed from it are unique when E_F' has
// full column rank p and the null-space block N = (A_F Q)_{p+1..k} full
// column rank: then they equal the pivoted path's up to rounding. Where
// either rank is not clear-cut (the smallest singular value's lower bound
// within a wide margin of the rank threshold of the pivoted QR) the step
// reports so and the caller takes the pivoted path, whose rank decisions
// are then exactly those of that path.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace eigenhand::solvers {

class PassiveQr {
 public:
  // p equality rows, m objective rows, n columns; no storage when p = 0.
  PassiveQr(int p, int m, int n);
  // Forget the factorization (a new descent, possibly of other matrices).
  void reset() {
    rows_.clear();
    anorm2_.clear();
    updates_ = 0;
  }
  // Bring the factorization to the passive set F (increasing column indices
  // of E and A): the columns F lacks are deleted and the new ones added, or,
  // when many changed, after a bounded number of updates, or when F is larger
  // than the storage, it is formed anew. Returns false when F is too large.
  bool sync(const Eigen::MatrixXd& E, const Eigen::MatrixXd& A, const std::vector<int>& F);
  // The step d from y (k entries in F's order) that minimizes
  // ||A_F (y + d) - f|| with E_F (y + d) = b, of least norm: false (and
  // `step` untouched) when a rank is not clear-cut.
  bool step(const Eigen::MatrixXd& A, const Eigen::VectorXd& f, const Eigen::MatrixXd& E, const Eigen::VectorXd& b,
            const double* y, double* step);
  // The least-squares lambda of E_F' lambda = g (k entries in F's order),
  // after a step that returned true on the same F.
  void multipliers(const double* g, Eigen::VectorXd& lambda);
  int size() const { return static_cast<int>(rows_.size()); }

 private:
  void insert(const Eigen::MatrixXd& E, const Eigen::MatrixXd& A, int column);
  void remove(int position);
  template <int P, int M>
  void insert_sized(const Eigen::MatrixXd& E, const Eigen::MatrixXd& A, int column);
  template <int P, int M>
  void remove_sized(int position);
  template <int P, int M>
  bool step_sized(const Eigen::MatrixXd& A, const Eigen::VectorXd& f, const Eigen::MatrixXd& E,
                  const Eigen::VectorXd& b, const double* y, double* step);
  bool full_rank_clear(const double* t, int ld, int size, double scale);
  double& q(int i, int j) { return Q_[static_cast<std::size_t>(i + j * cap_)]; }
  double& aq(int i, int j) { return AQ_[static_cast<std::size_t>(i + j * m_)]; }
  double& r(int i, int j) { return R_[static_cast<std::size_t>(i + j * (p_ + 1))]; }

  int p_, m_, cap_, span_;  // span_: max(cap_, p_, m_), the length of work_'s vectors
  int updates_ = 0;
  std::vector<int> rows_;  // F as factored
  std::vector<double> anorm2_;  // the squared norms of F's columns of A
  std::vector<double> Q_, AQ_, R_, work_;
};

}  // namespace eigenhand::solvers
