// The active-set solver's pricing helpers (solvers/active_set_lsq.cpp): the
// products of the reduced costs and the pricing kept between steps that
// change nothing. Internal to the solver; not part of its interface.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

namespace eigenhand::solvers::active_set_internal {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// m x n column-major into row-major (row i contiguous), for the pricing.
inline void rows_of(const MatrixXd& M, double* out) {
  const Eigen::Index m = M.rows(), n = M.cols();
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < m; ++i) out[i * n + j] = M(i, j);
}

// The squared norms of the columns of M (rows x n, row-major), each summed
// in increasing row order.
inline VectorXd squared_column_norms(const double* M, Eigen::Index rows, Eigen::Index n) {
  VectorXd out = VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < n; ++j) out[j] += M[i * n + j] * M[i * n + j];
  return out;
}

// out_j = sum_i M(i, j) v_i, the sum taken in increasing i from 0.0 (as a
// column's dot product would), over the rows of M (rows x n, row-major): the
// columns' sums run side by side, which vectorizes, four rows per pass over
// out (the same additions in the same order).
inline void transposed_product(const double* M, Eigen::Index rows, Eigen::Index n, const double* v, double* out) {
  for (Eigen::Index j = 0; j < n; ++j) out[j] = 0.0;
  Eigen::Index i = 0;
  for (; i + 4 <= rows; i += 4) {
    const double *r0 = M + i * n, *r1 = r0 + n, *r2 = r1 + n, *r3 = r2 + n;
    const double v0 = v[i], v1 = v[i + 1], v2 = v[i + 2], v3 = v[i + 3];
    for (Eigen::Index j = 0; j < n; ++j) out[j] = (((out[j] + r0[j] * v0) + r1[j] * v1) + r2[j] * v2) + r3[j] * v3;
  }
  for (; i + 2 <= rows; i += 2) {
    const double *r0 = M + i * n, *r1 = r0 + n;
    const double v0 = v[i], v1 = v[i + 1];
    for (Eigen::Index j = 0; j < n; ++j) out[j] = (out[j] + r0[j] * v0) + r1[j] * v1;
  }
  for (; i < rows; ++i) {
    const double* row = M + i * n;
    const double vi = v[i];
    for (Eigen::Index j = 0; j < n; ++j) out[j] += row[j] * vi;
  }
}

// A pricing kept for the next one when the step between them changed
// nothing. Most candidates of a degenerate descent leave again at once
// (their column of E is not in the span of the passive ones, so the step
// cannot raise them): the minimization then ends with the step length
// alpha = 0, and y and the passive set are the same, bit for bit, as at the
// pricing before. The next pricing would compute the same gradient, the same
// multipliers (from a new pivoted QR of the same E_F') and the same reduced
// costs; only the rejected bounds differ. Kept only when that pricing's
// multipliers came from the same route (not from a step's factorization,
// which rounds differently), and the corrected multipliers likewise: so the
// descent takes the same path as when it recomputes them.
struct KeptPricing {
  bool valid = false;          // the next pricing may reuse lambda, mu and tol
  bool candidate = false;      // the last pricing's multipliers came from the passive set (not a step)
  bool have_corrected = false;  // corrected_lambda, corrected_mu: correct_multipliers of the kept ones
  double tol = 0.0;
  VectorXd lambda, mu, corrected_lambda, corrected_mu, y;
  std::vector<int> free_set;
  void keep(bool from_step, const VectorXd& l, const Eigen::Ref<const VectorXd>& m, double t) {
    candidate = !from_step;
    have_corrected = false;
    if (!candidate) return;
    lambda = l;
    mu = m;
    tol = t;
  }
  // correct(t, l, m) (the solver's multiplier correction), or its kept
  // result for the same lambda and mu.
  template <typename Correct>
  void corrected_multipliers(const Correct& correct, double t, VectorXd& l, Eigen::Ref<VectorXd> m) {
    if (valid && have_corrected) {
      l = corrected_lambda;
      m = corrected_mu;
      return;
    }
    correct(t, l, m);
    if (!candidate) return;
    corrected_lambda = l;
    corrected_mu = m;
    have_corrected = true;
  }
  void before_release(const VectorXd& yy, const std::vector<int>& F) {
    valid = false;
    if (!candidate) return;
    y = yy;
    free_set = F;
  }
  // After the step: valid when the candidate left and nothing else changed.
  void after_step(bool left, const VectorXd& yy, const std::vector<int>& F) {
    valid = candidate && left && F == free_set &&
            std::equal(yy.data(), yy.data() + yy.size(), y.data(),
                       [](double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); });
    if (!valid) candidate = have_corrected = false;
  }
};

}  // namespace eigenhand::solvers::active_set_internal
