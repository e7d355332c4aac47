#include "solvers/block_qp_ipm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>

namespace eigenhand::solvers {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Two blocks, one shared parameter p in [-1, 3]:
//   block 1: (x1 - p - 2)^2 + (x2 - 0.5)^2,      x1 + x2 = 1,       x >= 0
//   block 2: (x1 - 1)^2 + (x2 - 1)^2 + (x3 + 1)^2, x1 + x2 + x3 = 1, x >= 0 (no p)
// Block 1 with x2 = t, x1 = 1 - t: (t + p + 1)^2 + (t - 0.5)^2, minimized at
// t = -(p + 0.5)/2 with value (p + 1.5)^2 / 2: increasing for p >= -1.5, so the
// lower bound is active: p = -1, x = (0.75, 0.25), value 0.125, and
// df/dp = -2 (x1 - p - 2) = 0.5 > 0 is the bound multiplier.
// Block 2 projects (1, 1, -1) onto the simplex: x = (0.5, 0.5, 0), value 1.5,
// gradient 2 (x - a) = (-1, -1, 2), lambda = -1, multiplier of x3 = 3 > 0.
// Optimum: 1.625.
BlockQp hand_problem() {
  BlockQp qp;
  QpBlock b1;
  b1.M = MatrixXd::Identity(2, 2);
  b1.B = MatrixXd{{1.0}, {0.0}};
  b1.a = VectorXd{{2.0, 0.5}};
  b1.Aeq = MatrixXd{{1.0, 1.0}};
  b1.beq = VectorXd{{1.0}};
  QpBlock b2;
  b2.M = MatrixXd::Identity(3, 3);
  b2.B = MatrixXd::Zero(3, 1);
  b2.a = VectorXd{{1.0, 1.0, -1.0}};
  b2.Aeq = MatrixXd{{1.0, 1.0, 1.0}};
  b2.beq = VectorXd{{1.0}};
  qp.blocks = {b1, b2};
  qp.p_lower = VectorXd{{-1.0}};
  qp.p_upper = VectorXd{{3.0}};
  qp.C.resize(0, 1);
  qp.d.resize(0);
  return qp;
}

void expect_hand_optimum(const BlockQpResult& r) {
  ASSERT_EQ(r.status, QpStatus::optimal) << r.message;
  EXPECT_EQ(r.backend, "ipm");
  ASSERT_EQ(r.x.size(), 2u);
  ASSERT_EQ(r.p.size(), 1);
  EXPECT_NEAR(r.objective, 1.625, 1e-9);
  EXPECT_NEAR(r.p[0], -1.0, 1e-9);
  EXPECT_NEAR(r.x[0][0], 0.75, 1e-8);
  EXPECT_NEAR(r.x[0][1], 0.25, 1e-8);
  EXPECT_NEAR(r.x[1][0], 0.5, 1e-8);
  EXPECT_NEAR(r.x[1][1], 0.5, 1e-8);
  EXPECT_NEAR(r.x[1][2], 0.0, 1e-8);
  EXPECT_NEAR(r.block_residual[0], std::sqrt(0.125), 1e-8);
  EXPECT_LE(r.primal_residual, 1e-9);
  EXPECT_LE(r.dual_residual, 1e-8);
  EXPECT_LE(r.complementarity, 1e-8);
  EXPECT_GT(r.iterations, 0);
  EXPECT_GT(r.seconds, 0.0);
}

TEST(BlockQpIpm, HandSolvedActiveParameterBound) { expect_hand_optimum(solve_block_qp_ipm(hand_problem())); }

TEST(BlockQpIpm, HandSolvedWithFixedParameter) {
  BlockQp qp = hand_problem();
  qp.p_upper[0] = -1.0;  // zero-width box: the slacks start away from it, p must still land on -1
  expect_hand_optimum(solve_block_qp_ipm(qp));
}

TEST(BlockQpIpm, HandSolvedWithDependentEqualityRows) {
  // Block 1's row duplicated and block 2's row doubled: rank-deficient Aeq, same feasible set.
  BlockQp qp = hand_problem();
  qp.blocks[0].Aeq = MatrixXd{{1.0, 1.0}, {1.0, 1.0}};
  qp.blocks[0].beq = VectorXd{{1.0, 1.0}};
  qp.blocks[1].Aeq = MatrixXd{{1.0, 1.0, 1.0}, {2.0, 2.0, 2.0}};
  qp.blocks[1].beq = VectorXd{{1.0, 2.0}};
  expect_hand_optimum(solve_block_qp_ipm(qp));
}

// Feasible by construction: x0 > 0 uniform, beq = Aeq x0; the last Aeq row is
// the normalization sum(x) = F. (x0 with zeros would make degenerate vertices,
// where evaluate_block_solution's minimum-norm lambda is not a valid multiplier
// and its dual measure is meaningless.) M, B, a are divided by sqrt(blocks)
// so that objectives are O(1) whatever the block count. With r - (n - e) >= 2
// per block the parameter Hessian sum B'(I - Pi_j)B has full rank, so p is
// unique. a_scale > 1 moves a out of reach of M x + B p; M, B, a are then also
// divided by a_scale sqrt(r).
BlockQp random_problem(std::uint32_t seed, int blocks, int n, int e, int r, int P, int c, double a_scale = 1.0) {
  std::mt19937 g(seed);
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  auto randn = [&](int rows, int cols) { return MatrixXd(MatrixXd::NullaryExpr(rows, cols, [&] { return N(g); })); };
  const double shrink = std::sqrt(double(blocks)) * (a_scale > 1 ? a_scale * std::sqrt(double(r)) : 1.0);
  BlockQp qp;
  for (int j = 0; j < blocks; ++j) {
    QpBlock b;
    b.Aeq = randn(e, n);
    b.Aeq.row(e - 1).setOnes();
    VectorXd x0(n);
    for (int i = 0; i < n; ++i) x0[i] = U(g);
    b.beq = b.Aeq * x0;
    b.M = randn(r, n) / (std::sqrt(double(n)) * shrink);
    b.B = randn(r, P) / (std::sqrt(double(P)) * shrink);
    b.a = randn(r, 1) * (a_scale / shrink);
    qp.blocks.push_back(b);
  }
  qp.p_lower.resize(P), qp.p_upper.resize(P);
  for (int i = 0; i < P; ++i) {
    const double lo[4] = {-kInf, -0.2, -0.2, -kInf}, hi[4] = {kInf, 0.2, kInf, 0.1};
    qp.p_lower[i] = lo[i % 4], qp.p_upper[i] = hi[i % 4];
  }
  qp.C = randn(c, P);
  const VectorXd pf = VectorXd::NullaryExpr(P, [&] { return 0.05 * (2 * U(g) - 1); });  // inside the box
  qp.d = qp.C * pf;
  return qp;
}

BlockQpResult ipopt_reference(const BlockQp& qp) {
  IpoptSettings s;
  s.tolerance = 1e-12;
  return solve_block_qp_ipopt(qp, s);
}

// evaluate_block_solution's dual measure is only checked where it is meaningful:
// with C rows it fits nu on the parameters strictly inside their bounds, and it
// treats a parameter with an infinite bound as on both bounds (span = inf), so
// such parameters neither enter the fit nor get checked.
void expect_agreement(const BlockQp& qp, const BlockQpResult& ipm, const BlockQpResult& ref, bool p_unique,
                      double dual_tol = 1e-7) {
  ASSERT_EQ(ref.status, QpStatus::optimal) << ref.message;
  ASSERT_EQ(ipm.status, QpStatus::optimal) << ipm.message;
  ASSERT_EQ(ipm.x.size(), qp.blocks.size());
  EXPECT_GT(ref.objective, 1e-2);  // a nonzero optimum, so the relative comparison means something
  EXPECT_LT(ref.objective, 1e2);   // and O(1), so Ipopt's absolute accuracy is relative too
  EXPECT_NEAR(ipm.objective, ref.objective, 1e-6 * ref.objective);
  if (p_unique) {
    for (int i = 0; i < qp.shared(); ++i) EXPECT_NEAR(ipm.p[i], ref.p[i], 1e-5) << "p[" << i << "]";
  }
  EXPECT_LE(ipm.primal_residual, 1e-9);
  EXPECT_LE(ipm.complementarity, 1e-8);
  const bool infinite_bound = !qp.p_lower.allFinite() || !qp.p_upper.allFinite();
  if (qp.C.rows() == 0 || !infinite_bound) {
    EXPECT_LE(ipm.dual_residual, dual_tol);
  }
}

struct Case {
  int blocks, n, e, r, P, c;
};

TEST(BlockQpIpm, RandomProblemsAgreeWithIpopt) {
  // The last case has square Aeq (x pinned to a vertex; the least-squares start has z ~ 0).
  const Case cases[] = {{1, 4, 2, 6, 4, 0},  {1, 4, 2, 6, 4, 2},   {5, 7, 3, 6, 8, 0},  {5, 7, 3, 6, 8, 3},
                        {50, 8, 4, 6, 12, 0}, {50, 8, 4, 6, 12, 4}, {2, 3, 3, 6, 2, 0}};
  std::uint32_t seed = 11;
  for (const Case& k : cases) {
    SCOPED_TRACE(std::to_string(k.blocks) + " blocks, P = " + std::to_string(k.P) + ", C rows " + std::to_string(k.c));
    const BlockQp qp = random_problem(seed++, k.blocks, k.n, k.e, k.r, k.P, k.c);
    expect_agreement(qp, solve_block_qp_ipm(qp), ipopt_reference(qp), true);
  }
}

TEST(BlockQpIpm, GraspShapedBlocksAgreeWithIpopt) {
  // n = 30, 7 rows (6 + normalization), no C rows so that the dual measure counts. With 23 free
  // directions per block a small a is fitted exactly (objective 0, where a relative comparison is
  // void); a 20 times larger a lies outside what M x + B p can reach. Only the objective and KKT
  // measures are compared: p is not guaranteed unique here. The dual measure divides by the largest
  // gradient entry while the IPM's complementarity test is in objective units, so a small basic
  // x_i with x_i z_i ~ 1e-11 reads as ~1e-7..1e-6 (measured 5.9e-7; Ipopt at 1e-12: 3.5e-8).
  const BlockQp qp = random_problem(3, 20, 30, 7, 6, 12, 0, 20.0);
  expect_agreement(qp, solve_block_qp_ipm(qp), ipopt_reference(qp), false, 1e-5);
}

TEST(BlockQpIpm, RandomDependentRowsGiveTheSameOptimum) {
  const BlockQp qp = random_problem(5, 5, 7, 3, 6, 8, 2);
  BlockQp dep = qp;
  for (QpBlock& b : dep.blocks) {  // append row0 + row1: rank stays 3
    b.Aeq.conservativeResize(4, Eigen::NoChange);
    b.Aeq.row(3) = b.Aeq.row(0) + b.Aeq.row(1);
    b.beq.conservativeResize(4);
    b.beq[3] = b.beq[0] + b.beq[1];
  }
  const BlockQpResult r = solve_block_qp_ipm(dep);
  expect_agreement(dep, r, ipopt_reference(qp), true);
}

bool same_bits(const VectorXd& a, const VectorXd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * std::size_t(a.size())) == 0;
}

TEST(BlockQpIpm, BitwiseIdenticalForAnyThreadCount) {
  const BlockQp qp = random_problem(7, 203, 12, 4, 6, 12, 3);  // 13 chunks of 16, the last one partial
  IpmSettings s;
  const BlockQpResult one = solve_block_qp_ipm(qp, s);
  ASSERT_EQ(one.status, QpStatus::optimal) << one.message;
  for (int threads : {2, 3}) {
    s.threads = threads;
    const BlockQpResult many = solve_block_qp_ipm(qp, s);
    ASSERT_EQ(many.status, QpStatus::optimal) << many.message;
    EXPECT_EQ(many.iterations, one.iterations);
    EXPECT_TRUE(same_bits(many.p, one.p)) << threads << " threads";
    ASSERT_EQ(many.x.size(), one.x.size());
    for (std::size_t j = 0; j < one.x.size(); ++j) ASSERT_TRUE(same_bits(many.x[j], one.x[j])) << "block " << j;
    EXPECT_EQ(std::memcmp(&many.objective, &one.objective, sizeof(double)), 0);
  }
}

TEST(BlockQpIpm, InvalidInputIsReported) {
  BlockQp qp = hand_problem();
  qp.p_upper = VectorXd{{1.0, 2.0}};  // size disagrees with p_lower
  BlockQpResult r = solve_block_qp_ipm(qp);
  EXPECT_EQ(r.status, QpStatus::invalid_problem);
  EXPECT_FALSE(r.message.empty());
  EXPECT_TRUE(r.x.empty());
  qp = hand_problem();
  qp.blocks[1].M(0, 0) = std::nan("");
  EXPECT_EQ(solve_block_qp_ipm(qp).status, QpStatus::invalid_problem);
  IpmSettings s;
  s.threads = 0;
  EXPECT_EQ(solve_block_qp_ipm(hand_problem(), s).status, QpStatus::invalid_problem);
  s = IpmSettings{};
  s.tolerance = 0;
  EXPECT_EQ(solve_block_qp_ipm(hand_problem(), s).status, QpStatus::invalid_problem);
}

TEST(BlockQpIpm, IterationLimit) {
  IpmSettings s;
  s.max_iterations = 2;
  const BlockQp qp = random_problem(13, 5, 7, 3, 6, 8, 2);
  const BlockQpResult r = solve_block_qp_ipm(qp, s);
  EXPECT_EQ(r.status, QpStatus::iteration_limit) << r.message;
  EXPECT_EQ(r.iterations, 2);
  EXPECT_EQ(r.x.size(), qp.blocks.size());  // the last iterate is returned
  EXPECT_EQ(r.p.size(), qp.shared());
}

TEST(BlockQpIpm, InfeasibleBlockIsDetected) {
  BlockQp qp = hand_problem();
  qp.blocks[1].beq[0] = -1.0;  // x1 + x2 + x3 = -1 with x >= 0
  const BlockQpResult r = solve_block_qp_ipm(qp);
  EXPECT_EQ(r.status, QpStatus::infeasible) << r.message;
  EXPECT_NE(r.message.find("block 1"), std::string::npos) << r.message;
}

TEST(BlockQpIpm, InfeasibleSharedConstraintsAreDetected) {
  BlockQp qp = hand_problem();
  qp.C = MatrixXd{{1.0}};
  qp.d = VectorXd{{5.0}};  // p = 5 outside [-1, 3]
  const BlockQpResult r = solve_block_qp_ipm(qp);
  EXPECT_EQ(r.status, QpStatus::infeasible) << r.message;
}

}  // namespace
}  // namespace eigenhand::solvers
