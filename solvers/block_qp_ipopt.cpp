#include "solvers/block_qp_ipopt.hpp"

#include <chrono>
#include <limits>
#include <vector>

namespace eigenhand::solvers {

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
