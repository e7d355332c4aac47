// What the active-set solver (solvers/active_set_lsq.cpp) derives from a
// problem's A and E alone: the pricing's rows and scale, the finiteness
// test, and the data an ActiveSetReuse keeps of them from one solve to the
// next (solvers/active_set_reuse.cpp). Internal to the solver; not part of
// its interface.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <memory>
#include <vector>

#include "solvers/active_set_lsq.hpp"
#include "solvers/active_set_workspace.hpp"

namespace eigenhand::solvers {
namespace active_set_internal {

// Whether every entry is finite: x * 0 is 0 for finite x and NaN for NaN or
// Inf, so the sum is 0 exactly when all are (one vectorized pass, where
// allFinite tests entry by entry).
inline bool all_finite(const MatrixXd& m) { return (m.array() * 0.0).sum() == 0.0; }

// The largest |entry| of an objective's matrix (at least 1e-300): the
// scale of its columns in the rounding noise of a descent.
inline double largest_entry(const MatrixXd& A) {
  return A.size() ? std::max(A.cwiseAbs().maxCoeff(), 1e-300) : 1e-300;
}

// What a descent prices with, derived from its A and E alone: their rows
// (row-major copies, for the pricing) and the objective's largest entry.
// Derived once for every solve of a problem (ActiveSetReuse), or by the
// descent itself into its workspace (null).
struct DescentRows {
  const double* at = nullptr;
  const double* et = nullptr;
  double col_scale = 1e-300;
};

}  // namespace active_set_internal

// A problem's A and E, and what the solves derive from them alone.
struct ActiveSetReuse::Derived {
  Eigen::MatrixXd A, E;  // the matrices derived from (compared bit for bit)
  bool finite = false;
  std::vector<double> at, et;  // their rows
  active_set_internal::DescentRows phase1, phase2;  // phase 1's objective is E, phase 2's A
  std::unique_ptr<active_set_internal::Workspace> ws;  // sized at the first solve that needs it
  int derivations = 0;
  bool matches(const LsqProblem& pr) const;
  void derive(const LsqProblem& pr);
};

}  // namespace eigenhand::solvers
