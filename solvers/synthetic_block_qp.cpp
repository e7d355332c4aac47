#include "solvers/synthetic_block_qp.hpp"

#include <algorithm>
#include <random>

namespace eigenhand::solvers {

BlockQp synthetic_many_parameter_qp(int blocks, int params, std::uint64_t seed) {
  constexpr int n = 12, m = 4;
  const int global = std::min(4, params), local = params - global;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.1, 1.0);
  auto random = [&](Eigen::Index r, Eigen::Index c) {
    Eigen::MatrixXd A(r, c);
    for (Eigen::Index j = 0; j < c; ++j)
      for (Eigen::Index i = 0; i < r; ++i) A(i, j) = u(rng);
    return A;
  };
  BlockQp qp;
  qp.p_lower = Eigen::VectorXd::Constant(params, -1.0);
  qp.p_upper = Eigen::VectorXd::Constant(params, 1.0);
  qp.C.resize(0, params);
  qp.d.resize(0);
  for (int j = 0; j < blocks; ++j) {
    QpBlock b;
    b.M = random(m, n);
    b.B = Eigen::MatrixXd::Zero(m, params);
    b.B.leftCols(global) = random(m, global);
    if (local > 0) {
      b.B.col(global + j % local) = random(m, 1);
      b.B.col(global + (7 * j + 3) % local) += random(m, 1);
    }
    b.a = random(m, 1);
    // Feasible with a strictly positive point x0: sum x = 1 and r' x = r' x0.
    Eigen::VectorXd x0(n);
    for (int i = 0; i < n; ++i) x0[i] = pos(rng);
    x0 /= x0.sum();
    b.Aeq.resize(2, n);
    b.Aeq.row(0).setOnes();
    b.Aeq.row(1) = random(1, n);
    b.beq = b.Aeq * x0;
    b.independent_rows = true;
    qp.blocks.push_back(std::move(b));
  }
  return qp;
}

}  // namespace eigenhand::solvers
