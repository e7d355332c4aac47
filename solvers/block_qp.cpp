#include "solvers/block_qp.hpp"

#include <cmath>
#include <limits>

namespace eigenhand::solvers {

std::string BlockQp::validate() const {
  const Eigen::Index P = p_lower.size();
  if (p_upper.size() != P) return "p_lower and p_upper differ in size";
  if (C.cols() != P && C.rows() > 0) return "C has the wrong number of columns";
  if (d.size() != C.rows()) return "d and C disagree";
  for (Eigen::Index i = 0; i < P; ++i)
    if (std::isnan(p_lower[i]) || std::isnan(p_upper[i]) || p_lower[i] > p_upper[i])
      return "shared bound " + std::to_string(i) + " is NaN or crossed";
  if (!C.allFinite() || !d.allFinite()) return "C or d holds NaN or Inf";
  for (std::size_t j = 0; j < blocks.size(); ++j) {
    const QpBlock& b = blocks[j];
    const std::string where = "block " + std::to_string(j) + ": ";
    if (b.B.rows() != b.M.rows() || b.B.cols() != P || b.a.size() != b.M.rows()) return where + "M, B, a disagree";
    if (b.Aeq.cols() != b.M.cols() || b.beq.size() != b.Aeq.rows()) return where + "Aeq, beq disagree with M";
    if (!b.M.allFinite() || !b.B.allFinite() || !b.a.allFinite() || !b.Aeq.allFinite() || !b.beq.allFinite())
      return where + "data hold NaN or Inf";
  }
  return "";
}

void evaluate_block_solution(const BlockQp& qp, BlockQpResult& res) {
  const Eigen::Index P = qp.shared();
  res.objective = 0;
  res.block_residual.assign(qp.blocks.size(), 0.0);
  double primal = 0, dual = 0, compl_ = 0, gscale = 1e-300;
  Eigen::VectorXd gp = Eigen::VectorXd::Zero(P);
  for (std::size_t j = 0; j < qp.blocks.size(); ++j) {
    const QpBlock& b = qp.blocks[j];
    const Eigen::VectorXd& x = res.x[j];
    const Eigen::VectorXd r = b.M * x - b.B * res.p - b.a;
    res.block_residual[j] = r.norm();
    res.objective += r.squaredNorm();
    if (b.Aeq.rows()) primal = std::max(primal, (b.Aeq * x - b.beq).cwiseAbs().maxCoeff());
    if (x.size()) primal = std::max(primal, std::max(0.0, -x.minCoeff()));
    gp -= 2.0 * b.B.transpose() * r;
    // Block stationarity: g = 2 M' r = Aeq' lambda + mu, mu >= 0, mu' x = 0.
    const Eigen::VectorXd g = 2.0 * b.M.transpose() * r;
    if (g.size()) gscale = std::max(gscale, g.cwiseAbs().maxCoeff());
    const double xmax = x.size() ? x.cwiseAbs().maxCoeff() : 0.0;
    // Interior-point answers hold their zero entries at about the tolerance,
    // not at 0: the support is what lies above 1e-5 of the block's largest.
    std::vector<int> support;
    for (Eigen::Index i = 0; i < x.size(); ++i)
      if (x[i] > 1e-5 * xmax) support.push_back(static_cast<int>(i));
    Eigen::VectorXd lambda = Eigen::VectorXd::Zero(b.Aeq.rows());
    if (!support.empty() && b.Aeq.rows()) {
      Eigen::MatrixXd At(support.size(), b.Aeq.rows());
      Eigen::VectorXd gs(support.size());
      for (std::size_t k = 0; k < support.size(); ++k) {
        At.row(static_cast<Eigen::Index>(k)) = b.Aeq.col(support[k]).transpose();
        gs[static_cast<Eigen::Index>(k)] = g[support[k]];
      }
      lambda = At.completeOrthogonalDecomposition().solve(gs);
    }
    const Eigen::VectorXd mu = g - b.Aeq.transpose() * lambda;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      dual = std::max(dual, std::max(0.0, -mu[i]));
      compl_ = std::max(compl_, std::abs(mu[i] * x[i]));
    }
  }
  if (qp.C.rows()) primal = std::max(primal, (qp.C * res.p - qp.d).cwiseAbs().maxCoeff());
  for (Eigen::Index i = 0; i < P; ++i)
    primal = std::max(primal, std::max({0.0, qp.p_lower[i] - res.p[i], res.p[i] - qp.p_upper[i]}));
  // Shared stationarity: gp = C' nu + z, z >= 0 at a lower bound, <= 0 at an upper, 0 inside.
  if (P > 0) gscale = std::max(gscale, gp.cwiseAbs().maxCoeff());
  std::vector<int> inside;
  // A parameter is at a bound when within 1e-7 of its span (or, for a
  // half-infinite span, of 1 + |bound|) of a finite bound.
  auto near = [&](Eigen::Index i, double bound) {
    if (!std::isfinite(bound)) return false;
    const double span = qp.p_upper[i] - qp.p_lower[i];
    const double tol = 1e-7 * (std::isfinite(span) ? std::max(span, 1e-300) : 1.0 + std::abs(bound));
    return std::abs(res.p[i] - bound) <= tol;
  };
  for (Eigen::Index i = 0; i < P; ++i)
    if (!near(i, qp.p_lower[i]) && !near(i, qp.p_upper[i])) inside.push_back(static_cast<int>(i));
  Eigen::VectorXd nu = Eigen::VectorXd::Zero(qp.C.rows());
  if (qp.C.rows() && !inside.empty()) {
    Eigen::MatrixXd Ct(inside.size(), qp.C.rows());
    Eigen::VectorXd gi(inside.size());
    for (std::size_t k = 0; k < inside.size(); ++k) {
      Ct.row(static_cast<Eigen::Index>(k)) = qp.C.col(inside[k]).transpose();
      gi[static_cast<Eigen::Index>(k)] = gp[inside[k]];
    }
    nu = Ct.completeOrthogonalDecomposition().solve(gi);
  }
  const Eigen::VectorXd z = qp.C.rows() ? Eigen::VectorXd(gp - qp.C.transpose() * nu) : gp;
  for (Eigen::Index i = 0; i < P; ++i) {
    const bool at_lo = near(i, qp.p_lower[i]), at_hi = near(i, qp.p_upper[i]);
    if (at_lo && !at_hi) dual = std::max(dual, std::max(0.0, -z[i]));
    else if (at_hi && !at_lo) dual = std::max(dual, std::max(0.0, z[i]));
    else if (!at_lo && !at_hi) dual = std::max(dual, std::abs(z[i]));
  }
  res.primal_residual = primal;
  res.dual_residual = dual / gscale;
  res.complementarity = compl_;
}

}  // namespace eigenhand::solvers
