#include "lib/quality/strict_closure.hpp"

#include <cmath>
#include <vector>

#include "lib/quality/gws.hpp"
#include "solvers/ipopt_qp.hpp"

namespace eigenhand::quality {

StrictClosure strict_form_closure_lp(const Eigen::MatrixXd& w) {
  StrictClosure r;
  if (w.rows() != 6 || !w.allFinite()) {
    r.solver = solvers::QpStatus::invalid_problem;
    r.message = "wrench points must be a finite 6 x N matrix";
    return r;
  }
  r.rank = affine_rank(w);
  if (r.rank < 6) {
    r.message = "the wrench points span only " + std::to_string(r.rank) + " of 6 dimensions: no interior";
    return r;
  }
  const Eigen::Index n = w.cols(), nv = n + 1;  // unknowns y_0..y_{n-1}, then t
  using Triplet = Eigen::Triplet<double>;
  solvers::SparseQp qp;
  qp.H.resize(nv, nv);  // H = 0: an LP
  qp.c = Eigen::VectorXd::Zero(nv);
  qp.c[n] = -1.0;  // maximize t
  std::vector<Triplet> eq, in;
  for (Eigen::Index j = 0; j < n; ++j) {
    for (int i = 0; i < 6; ++i)
      if (w(i, j) != 0.0) eq.emplace_back(i, j, w(i, j));
    eq.emplace_back(6, j, 1.0);
    in.emplace_back(j, j, -1.0);  // t - y_j <= 0
    in.emplace_back(j, n, 1.0);
  }
  qp.Aeq.resize(7, nv);
  qp.Aeq.setFromTriplets(eq.begin(), eq.end());
  qp.beq = Eigen::VectorXd::Zero(7);
  qp.beq[6] = 1.0;
  qp.Ain.resize(n, nv);
  qp.Ain.setFromTriplets(in.begin(), in.end());
  qp.bin = Eigen::VectorXd::Zero(n);
  qp.lb = Eigen::VectorXd::Constant(nv, -INFINITY);
  qp.ub = Eigen::VectorXd::Constant(nv, INFINITY);

  solvers::IpoptSettings s;
  s.tolerance = 1e-12;
  // Never stop at Ipopt's "acceptable" level (1e-6 by default): t* near 0 is
  // exactly where the verdict is decided.
  s.acceptable_tolerance = 1e-12;
  s.acceptable_iterations = 0;
  const solvers::QpResult res = solvers::solve_qp_ipopt(qp, s);
  r.solver = res.status;
  r.message = res.message;
  if (res.y.size() != nv) return r;
  const Eigen::VectorXd y = res.y.head(n);
  // Judge Ipopt's point itself, not its t variable: the smallest weight is
  // what the claim is about.
  r.t = y.minCoeff();
  r.residual = (w * y).norm() + std::abs(y.sum() - 1.0);
  r.strictly_inside = r.solved() && r.t > kStrictWeightTolerance && r.residual < 1e-8;
  return r;
}

}  // namespace eigenhand::quality
