// The active-set LSQ solver against hand-solved problems and its own KKT
// conditions on random families (its agreement with Ipopt is in
// tests/grasp/test_equilibrium_agreement.cpp).
#include <gtest/gtest.h>

#include <random>

#include "solvers/active_set_lsq.hpp"
#include "tests/support/kkt.hpp"

using eigenhand::solvers::LsqProblem;
using eigenhand::solvers::QpStatus;
using eigenhand::solvers::solve_lsq_active_set;

TEST(ActiveSetLsq, HandSolvedProjectionOntoSimplexEdge) {
  // min (y1-1)^2 + (y2-2)^2 s.t. y1 + y2 = 1, y >= 0: unconstrained optimum on
  // the line is (0, 1) after clipping, objective 1 + 1 = 2.
  LsqProblem p;
  p.A = Eigen::Matrix2d::Identity();
  p.f = Eigen::Vector2d(1, 2);
  p.E = Eigen::RowVector2d(1, 1);
  p.b = Eigen::VectorXd::Constant(1, 1.0);
  const auto r = solve_lsq_active_set(p);
  ASSERT_EQ(r.status, QpStatus::optimal) << r.message;
  EXPECT_NEAR(r.y[0], 0.0, 1e-12);
  EXPECT_NEAR(r.y[1], 1.0, 1e-12);
  EXPECT_NEAR(r.objective, 2.0, 1e-12);
  // grad = 2(y - f) = (-2, -2) = lambda * (1,1) + mu with mu_2 = 0 -> lambda = -2, mu_1 = 0.
  EXPECT_NEAR(r.lambda[0], -2.0, 1e-10);
}

TEST(ActiveSetLsq, InteriorOptimumOfEqualityConstrainedLeastSquares) {
  // min (y1-1)^2 + (y2-2)^2 s.t. y1 + y2 = 4: y = (1.5, 2.5), objective 0.5.
  LsqProblem p;
  p.A = Eigen::Matrix2d::Identity();
  p.f = Eigen::Vector2d(1, 2);
  p.E = Eigen::RowVector2d(1, 1);
  p.b = Eigen::VectorXd::Constant(1, 4.0);
  const auto r = solve_lsq_active_set(p);
  ASSERT_EQ(r.status, QpStatus::optimal);
  EXPECT_NEAR(r.y[0], 1.5, 1e-12);
  EXPECT_NEAR(r.y[1], 2.5, 1e-12);
  EXPECT_NEAR(r.objective, 0.5, 1e-12);
}

TEST(ActiveSetLsq, InfeasibleReportsLeastResidual) {
  // y1 + y2 = -1 with y >= 0: the least residual is 1, at y = 0.
  LsqProblem p;
  p.A = Eigen::Matrix2d::Identity();
  p.f = Eigen::Vector2d(1, 2);
  p.E = Eigen::RowVector2d(1, 1);
  p.b = Eigen::VectorXd::Constant(1, -1.0);
  const auto r = solve_lsq_active_set(p);
  EXPECT_EQ(r.status, QpStatus::infeasible);
  EXPECT_NEAR(r.equality_residual, 1.0, 1e-12);
}

TEST(ActiveSetLsq, PlainNnlsWithoutEqualities) {
  // min ||A y - f|| with A = I, f = (1, -1, 2): y = (1, 0, 2), objective 1.
  LsqProblem p;
  p.A = Eigen::Matrix3d::Identity();
  p.f = Eigen::Vector3d(1, -1, 2);
  p.E.resize(0, 3);
  p.b.resize(0);
  const auto r = solve_lsq_active_set(p);
  ASSERT_EQ(r.status, QpStatus::optimal);
  EXPECT_NEAR(r.y[0], 1.0, 1e-14);
  EXPECT_NEAR(r.y[1], 0.0, 1e-14);
  EXPECT_NEAR(r.y[2], 2.0, 1e-14);
  EXPECT_NEAR(r.objective, 1.0, 1e-14);
}

TEST(ActiveSetLsq, RejectsBadSizesAndNaN) {
  LsqProblem p;
  p.A = Eigen::Matrix2d::Identity();
  p.f = Eigen::Vector3d(1, 2, 3);
  p.E = Eigen::RowVector2d(1, 1);
  p.b = Eigen::VectorXd::Constant(1, 1.0);
  EXPECT_EQ(solve_lsq_active_set(p).status, QpStatus::invalid_problem);
  p.f = Eigen::Vector2d(1, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(solve_lsq_active_set(p).status, QpStatus::invalid_problem);
}

TEST(ActiveSetLsq, RandomRankDeficientFamilyMeetsKkt) {
  // The per-grasp shape: objective of rank 6 over many more unknowns, six
  // equalities, feasible by construction (b = E y0 with y0 >= 0); half the
  // trials have a zero optimum, half a positive one.
  std::mt19937 rng(12345);
  std::normal_distribution<double> nd;
  int optimal = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 20 + trial % 80;
    LsqProblem p;
    p.A = Eigen::MatrixXd::NullaryExpr(6, n, [&] { return nd(rng); });
    p.f = Eigen::VectorXd::Zero(6);
    if (trial % 2) {  // a cone that cannot reach f: the optimum is strictly positive
      p.A = p.A.cwiseAbs();
      p.f = -Eigen::VectorXd::NullaryExpr(6, [&] { return std::abs(nd(rng)); });
    }
    p.E = Eigen::MatrixXd::NullaryExpr(6, n, [&] { return nd(rng); });
    Eigen::VectorXd y0 = Eigen::VectorXd::NullaryExpr(n, [&] { return std::abs(nd(rng)); });
    for (int j = 0; j < n; ++j)
      if (j % 3) y0[j] = 0;
    p.b = p.E * y0;
    const auto r = solve_lsq_active_set(p);
    ASSERT_EQ(r.status, QpStatus::optimal) << "trial " << trial << ": " << r.message;
    ++optimal;
    const auto kkt = eigenhand::test::lsq_kkt(p, r.y, r.lambda);
    EXPECT_LT(kkt.primal, 1e-9 * (1 + p.b.cwiseAbs().maxCoeff())) << trial;
    EXPECT_GT(kkt.min_mu, -1e-8 * kkt.grad_scale) << trial;
    EXPECT_LT(kkt.complementarity, 1e-8 * kkt.grad_scale * (1 + r.y.cwiseAbs().maxCoeff())) << trial;
    // The reported objective is the one of the reported y.
    EXPECT_NEAR(r.objective, (p.A * r.y - p.f).squaredNorm(), 1e-12 * (1 + r.objective)) << trial;
    EXPECT_LE(r.objective, (p.A * y0 - p.f).squaredNorm() + 1e-12) << trial;
  }
  EXPECT_EQ(optimal, 300);
}

// A warm start is not the minimum over its own support for the new target:
// pricing alone would stop at once. By hand: minimize |y - (2, 0, 0)|^2 with
// y1 + y2 = 2, y >= 0, from (1, 1, 0) (the optimum for target (1, 1, 0)).
// There g = 2 (y - f) = (-2, 2, 0); the passive multiplier fitting (-2, 2)
// is 0, so the one bound, y3, has reduced cost 0 and nothing enters. The
// optimum is (2, 0, 0), objective 0 (the start's is 2).
TEST(ActiveSetLsq, HandSolvedWarmStartSettlesOnItsSupportFirst) {
  LsqProblem p;
  p.A = Eigen::Matrix3d::Identity();
  p.f = Eigen::Vector3d(2, 0, 0);
  p.E = Eigen::RowVector3d(1, 1, 0);
  p.b = Eigen::VectorXd::Constant(1, 2.0);
  const Eigen::VectorXd start = Eigen::Vector3d(1, 1, 0);
  const auto r = solve_lsq_active_set(p, {}, &start);
  ASSERT_EQ(r.status, QpStatus::optimal) << r.message;
  EXPECT_NEAR(r.y[0], 2.0, 1e-12);
  EXPECT_NEAR(r.y[1], 0.0, 1e-12);
  EXPECT_NEAR(r.y[2], 0.0, 1e-12);
  EXPECT_LT(r.objective, 1e-20);
}

// A warm start from the optimum of the same constraints with another target
// (the closing's loaded QPs) reaches the cold start's optimum, mostly in
// fewer steps.
TEST(ActiveSetLsq, WarmStartFromAnotherTargetReachesTheColdOptimum) {
  std::mt19937 rng(777);
  std::normal_distribution<double> nd;
  int fewer = 0;
  const int trials = 200;
  for (int trial = 0; trial < trials; ++trial) {
    const int n = 20 + trial % 60;
    LsqProblem p;
    p.A = Eigen::MatrixXd::NullaryExpr(6, n, [&] { return nd(rng); });
    p.f = Eigen::VectorXd::NullaryExpr(6, [&] { return nd(rng); });
    p.E = Eigen::MatrixXd::NullaryExpr(4, n, [&] { return nd(rng); });
    Eigen::VectorXd y0 = Eigen::VectorXd::NullaryExpr(n, [&] { return std::abs(nd(rng)); });
    for (int j = 0; j < n; ++j)
      if (j % 4) y0[j] = 0;
    p.b = p.E * y0;
    const auto first = solve_lsq_active_set(p);
    ASSERT_EQ(first.status, QpStatus::optimal) << trial;
    LsqProblem loaded = p;  // same E, b; another target
    loaded.f += 3.0 * Eigen::VectorXd::NullaryExpr(6, [&] { return nd(rng); });
    const auto cold = solve_lsq_active_set(loaded);
    const auto warm = solve_lsq_active_set(loaded, {}, &first.y);
    ASSERT_EQ(cold.status, QpStatus::optimal) << trial;
    ASSERT_EQ(warm.status, QpStatus::optimal) << trial << ": " << warm.message;
    // The optimum's objective is unique (y need not be).
    EXPECT_NEAR(warm.objective, cold.objective, 1e-9 * (1 + cold.objective)) << trial;
    const auto kkt = eigenhand::test::lsq_kkt(loaded, warm.y, warm.lambda);
    EXPECT_LT(kkt.primal, 1e-9 * (1 + p.b.cwiseAbs().maxCoeff())) << trial;
    EXPECT_GT(kkt.min_mu, -1e-8 * kkt.grad_scale) << trial;
    EXPECT_LT(kkt.complementarity, 1e-8 * kkt.grad_scale * (1 + warm.y.cwiseAbs().maxCoeff())) << trial;
    fewer += warm.iterations < cold.iterations;
  }
  // What the warm start is for: a shorter path, on most problems.
  EXPECT_GT(fewer, trials / 2);
}

// A start that is negative or has the wrong size is ignored: the answer is
// the cold one, bit for bit. One that misses the equalities starts phase 1
// (the closing's next contact event from the last one's forces): the same
// optimum, here unique. By hand: minimize (y1 + y3 - 1)^2 + (y2 + y3 - 2)^2
// on y1 + y2 + y3 = 1, y >= 0; y2 = 1 - y1 - y3 leaves (y1 + y3 - 1)^2 +
// (y1 + 1)^2, least at y1 = 0, y3 = 1: y = (0, 0, 1), objective 1.
TEST(ActiveSetLsq, InvalidWarmStartIsIgnoredAndAnInfeasibleOneStartsPhaseOne) {
  LsqProblem p;
  p.A = (Eigen::MatrixXd(2, 3) << 1, 0, 1, 0, 1, 1).finished();
  p.f = Eigen::Vector2d(1, 2);
  p.E = Eigen::RowVector3d(1, 1, 1);
  p.b = Eigen::VectorXd::Constant(1, 1.0);
  const auto cold = solve_lsq_active_set(p);
  ASSERT_EQ(cold.status, QpStatus::optimal);
  EXPECT_NEAR(cold.objective, 1.0, 1e-12);
  EXPECT_LT((cold.y - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12);
  for (const Eigen::VectorXd& start : {Eigen::VectorXd(Eigen::Vector3d(2, -1, 0)), Eigen::VectorXd(Eigen::Vector2d(0.5, 0.5))}) {
    const auto r = solve_lsq_active_set(p, {}, &start);
    ASSERT_EQ(r.status, QpStatus::optimal);
    EXPECT_EQ(r.y, cold.y);
    EXPECT_EQ(r.iterations, cold.iterations);
  }
  for (const Eigen::VectorXd& start : {Eigen::VectorXd(Eigen::Vector3d(1, 1, 1)), Eigen::VectorXd(Eigen::Vector3d(0, 3, 0)),
                                       Eigen::VectorXd(Eigen::Vector3d(0, 0, 0))}) {
    const auto r = solve_lsq_active_set(p, {}, &start);
    ASSERT_EQ(r.status, QpStatus::optimal) << start.transpose();
    EXPECT_NEAR(r.objective, 1.0, 1e-12) << start.transpose();
    EXPECT_LT((r.y - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12) << start.transpose();
  }
  // Infeasible from any start: the least residual is the same.
  LsqProblem q = p;
  q.b[0] = -1.0;
  const Eigen::VectorXd start = Eigen::Vector3d(1, 2, 3);
  const auto a = solve_lsq_active_set(q), b = solve_lsq_active_set(q, {}, &start);
  EXPECT_EQ(a.status, QpStatus::infeasible);
  EXPECT_EQ(b.status, QpStatus::infeasible);
  EXPECT_NEAR(a.equality_residual, 1.0, 1e-12);
  EXPECT_NEAR(b.equality_residual, 1.0, 1e-12);
}

// Random problems from random infeasible starts: the cold optimum.
TEST(ActiveSetLsq, InfeasibleWarmStartsReachTheColdOptimum) {
  std::mt19937 rng(4242);
  std::normal_distribution<double> nd;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 20 + trial % 60;
    LsqProblem p;
    p.A = Eigen::MatrixXd::NullaryExpr(6, n, [&] { return nd(rng); });
    p.f = Eigen::VectorXd::NullaryExpr(6, [&] { return nd(rng); });
    p.E = Eigen::MatrixXd::NullaryExpr(2 + trial % 5, n, [&] { return nd(rng); });
    Eigen::VectorXd y0 = Eigen::VectorXd::NullaryExpr(n, [&] { return std::abs(nd(rng)); });
    for (int j = 0; j < n; ++j)
      if (j % 4) y0[j] = 0;
    p.b = p.E * y0;
    Eigen::VectorXd start = Eigen::VectorXd::NullaryExpr(n, [&] { return std::abs(nd(rng)); });
    for (int j = 0; j < n; ++j)
      if (j % 3) start[j] = 0;
    const auto cold = solve_lsq_active_set(p);
    const auto warm = solve_lsq_active_set(p, {}, &start);
    ASSERT_EQ(cold.status, QpStatus::optimal) << trial;
    ASSERT_EQ(warm.status, QpStatus::optimal) << trial << ": " << warm.message;
    EXPECT_NEAR(warm.objective, cold.objective, 1e-9 * (1 + cold.objective)) << trial;
    const auto kkt = eigenhand::test::lsq_kkt(p, warm.y, warm.lambda);
    EXPECT_LT(kkt.primal, 1e-9 * (1 + p.b.cwiseAbs().maxCoeff())) << trial;
    EXPECT_GT(kkt.min_mu, -1e-8 * kkt.grad_scale) << trial;
    EXPECT_LT(kkt.complementarity, 1e-8 * kkt.grad_scale * (1 + warm.y.cwiseAbs().maxCoeff())) << trial;
  }
}
