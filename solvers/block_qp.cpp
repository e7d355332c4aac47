#include "solvers/block_qp.hpp"

#include <chrono>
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

BlockQpResult solve_block_qp_ipopt(const BlockQp& qp, const IpoptSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  BlockQpResult res;
  res.backend = "ipopt";
  const std::string bad = qp.validate();
  if (!bad.empty()) {
    res.status = QpStatus::invalid_problem;
    res.message = bad;
    return res;
  }
  // Unknowns: [x_1 .. x_g | r_1 .. r_g | p].
  const Eigen::Index P = qp.shared();
  Eigen::Index nx = 0, nr = 0, ne = 0;
  std::vector<Eigen::Index> x0, r0;
  for (const auto& b : qp.blocks) {
    x0.push_back(nx);
    r0.push_back(nr);
    nx += b.M.cols();
    nr += b.M.rows();
    ne += b.Aeq.rows() + b.M.rows();
  }
  const Eigen::Index n = nx + nr + P, pe = ne + qp.C.rows();
  using T = Eigen::Triplet<double>;
  std::vector<T> aeq, h;
  Eigen::VectorXd beq(pe);
  Eigen::Index row = 0;
  auto dense = [&](const Eigen::MatrixXd& m, Eigen::Index r, Eigen::Index c, double sign) {
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i)
        if (m(i, j) != 0.0) aeq.emplace_back(r + i, c + j, sign * m(i, j));
  };
  for (std::size_t j = 0; j < qp.blocks.size(); ++j) {
    const QpBlock& b = qp.blocks[j];
    dense(b.Aeq, row, x0[j], 1.0);
    beq.segment(row, b.Aeq.rows()) = b.beq;
    row += b.Aeq.rows();
    // M x - B p - r = a
    dense(b.M, row, x0[j], 1.0);
    dense(b.B, row, nx + nr, -1.0);
    for (Eigen::Index i = 0; i < b.M.rows(); ++i) aeq.emplace_back(row + i, nx + r0[j] + i, -1.0);
    beq.segment(row, b.M.rows()) = b.a;
    row += b.M.rows();
  }
  dense(qp.C, row, nx + nr, 1.0);
  beq.segment(row, qp.C.rows()) = qp.d;
  for (Eigen::Index i = 0; i < nr; ++i) h.emplace_back(nx + i, nx + i, 2.0);
  SparseQp sq;
  sq.H.resize(n, n);
  sq.H.setFromTriplets(h.begin(), h.end());
  sq.c = Eigen::VectorXd::Zero(n);
  sq.Aeq.resize(pe, n);
  sq.Aeq.setFromTriplets(aeq.begin(), aeq.end());
  sq.beq = beq;
  sq.Ain.resize(0, n);
  sq.bin.resize(0);
  const double inf = std::numeric_limits<double>::infinity();
  sq.lb = Eigen::VectorXd::Constant(n, -inf);
  sq.ub = Eigen::VectorXd::Constant(n, inf);
  sq.lb.head(nx).setZero();
  sq.lb.tail(P) = qp.p_lower;
  sq.ub.tail(P) = qp.p_upper;
  const QpResult q = solve_qp_ipopt(sq, settings);
  res.status = q.status;
  res.iterations = q.iterations;
  res.message = q.message;
  if (q.y.size() == n) {
    for (std::size_t j = 0; j < qp.blocks.size(); ++j) res.x.push_back(q.y.segment(x0[j], qp.blocks[j].M.cols()));
    res.p = q.y.tail(P);
    evaluate_block_solution(qp, res);
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace eigenhand::solvers
