// The interior point's two shared systems (IpmSettings::kkt): the dense Schur
// complement and the sparse one factored by CHOLMOD give the same optimum, on
// a problem whose optimum is derived by hand and on seeded synthetic problems
// with many parameters (against each other and against Ipopt).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "solvers/block_qp_ipm.hpp"
#include "solvers/block_qp_ipopt.hpp"
#include "solvers/synthetic_block_qp.hpp"

namespace eigenhand::solvers {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

BlockQpResult solve(const BlockQp& qp, KktSolve kkt, int threads = 1) {
  IpmSettings s;
  s.kkt = kkt;
  s.threads = threads;
  return solve_block_qp_ipm(qp, s);
}

// P blocks, block j with one unknown fixed by Aeq: x_j = b_j, residual
// x_j - p_j - a_j, p in [-1, 1]; and C: p_0 + p_1 = d. Each p_j (j >= 2) is the
// target t_j = b_j - a_j clamped to the box; (p_0, p_1) is the projection of
// (t_0, t_1) on p_0 + p_1 = d, p_k = t_k + (d - t_0 - t_1) / 2 (inside the box
// for the data below). The objective is the sum of the squared distances.
struct HandProblem {
  BlockQp qp;
  VectorXd p;
  double objective = 0;
};

HandProblem hand_problem(int P) {
  HandProblem h;
  const double d = 0.3;
  h.qp.p_lower = VectorXd::Constant(P, -1.0);
  h.qp.p_upper = VectorXd::Constant(P, 1.0);
  h.qp.C = MatrixXd::Zero(1, P);
  h.qp.C(0, 0) = h.qp.C(0, 1) = 1.0;
  h.qp.d = VectorXd::Constant(1, d);
  VectorXd t(P);
  for (int j = 0; j < P; ++j) {
    QpBlock b;
    const double bj = 0.5 + 0.01 * j, aj = (j % 3 == 0 ? -1.0 : 1.0) * 0.013 * j;
    b.M = MatrixXd::Ones(1, 1);
    b.B = MatrixXd::Zero(1, P);
    b.B(0, j) = 1.0;
    b.a = VectorXd::Constant(1, aj);
    b.Aeq = MatrixXd::Ones(1, 1);
    b.beq = VectorXd::Constant(1, bj);
    h.qp.blocks.push_back(b);
    t[j] = bj - aj;
  }
  h.p = t.cwiseMax(-1.0).cwiseMin(1.0);
  const double shift = 0.5 * (d - t[0] - t[1]);
  h.p[0] = t[0] + shift, h.p[1] = t[1] + shift;
  h.objective = (t - h.p).squaredNorm();
  return h;
}

TEST(BlockQpSparseKkt, HandDerivedOptimumOnBothPaths) {
  const HandProblem h = hand_problem(120);
  // Some targets lie outside the box (active bounds), p_0 and p_1 inside it.
  ASSERT_GT((h.p.array().abs() == 1.0).count(), 10);
  ASSERT_LT(std::max(std::abs(h.p[0]), std::abs(h.p[1])), 1.0);
  for (const KktSolve kkt : {KktSolve::dense_schur, KktSolve::sparse_cholmod, KktSolve::automatic}) {
    const BlockQpResult r = solve(h.qp, kkt);
    ASSERT_EQ(r.status, QpStatus::optimal) << to_string(kkt) << ": " << r.message;
    EXPECT_EQ(r.kkt, kkt == KktSolve::dense_schur ? "dense_schur" : "sparse_cholmod") << to_string(kkt);
    EXPECT_NEAR(r.objective, h.objective, 1e-9 * h.objective) << to_string(kkt);
    EXPECT_LE((r.p - h.p).cwiseAbs().maxCoeff(), 1e-8) << to_string(kkt);
  }
}

// Small (12 parameters, with an equality among them) and mid-size (150
// parameters) synthetic problems: the two paths agree to 1e-8 in the
// objective and with Ipopt (the reference backend) to 1e-7.
void expect_paths_agree(const BlockQp& qp) {
  const BlockQpResult dense = solve(qp, KktSolve::dense_schur), sparse = solve(qp, KktSolve::sparse_cholmod);
  ASSERT_EQ(dense.status, QpStatus::optimal) << dense.message;
  ASSERT_EQ(sparse.status, QpStatus::optimal) << sparse.message;
  EXPECT_EQ(dense.kkt, "dense_schur");
  EXPECT_EQ(sparse.kkt, "sparse_cholmod");
  EXPECT_NEAR(sparse.objective, dense.objective, 1e-8 * dense.objective);
  EXPECT_LE((sparse.p - dense.p).cwiseAbs().maxCoeff(), 1e-6);
  const BlockQpResult ref = solve_block_qp_ipopt(qp);
  ASSERT_EQ(ref.status, QpStatus::optimal) << ref.message;
  EXPECT_NEAR(sparse.objective, ref.objective, 1e-7 * ref.objective);
}

TEST(BlockQpSparseKkt, SmallProblemWithEqualityAgrees) {
  BlockQp qp = synthetic_many_parameter_qp(40, 12, 7);
  qp.C = MatrixXd::Zero(1, 12);
  qp.C(0, 0) = 1, qp.C(0, 5) = 1;
  qp.d = VectorXd::Constant(1, 0.25);
  expect_paths_agree(qp);
}

TEST(BlockQpSparseKkt, MidSizeProblemAgrees) { expect_paths_agree(synthetic_many_parameter_qp(400, 150, 11)); }

// automatic: dense below kSparseMinParams parameters or when S is mostly
// nonzero (every block touching every parameter), sparse otherwise.
TEST(BlockQpSparseKkt, AutomaticChoiceFollowsSizeAndPattern) {
  IpmSettings s;
  s.max_iterations = 1;  // the choice is made before the first iteration
  EXPECT_EQ(solve_block_qp_ipm(synthetic_many_parameter_qp(30, 12), s).kkt, "dense_schur");
  EXPECT_EQ(solve_block_qp_ipm(synthetic_many_parameter_qp(300, 150), s).kkt, "sparse_cholmod");
  BlockQp full = synthetic_many_parameter_qp(300, 150);
  for (QpBlock& b : full.blocks) b.B.array() += 0.01;
  EXPECT_EQ(solve_block_qp_ipm(full, s).kkt, "dense_schur");
}

TEST(BlockQpSparseKkt, SparsePathBitwiseIdenticalForAnyThreadCount) {
  const BlockQp qp = synthetic_many_parameter_qp(200, 120, 3);
  const BlockQpResult one = solve(qp, KktSolve::sparse_cholmod, 1), two = solve(qp, KktSolve::sparse_cholmod, 3);
  ASSERT_EQ(one.status, QpStatus::optimal) << one.message;
  EXPECT_EQ(one.iterations, two.iterations);
  EXPECT_EQ(one.objective, two.objective);
  EXPECT_EQ(one.p, two.p);
}

}  // namespace
}  // namespace eigenhand::solvers
