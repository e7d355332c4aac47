// The presolve of dependent equality rows on a system of known rank, and the
// solver front door: the backend asked for answers, a backend that does not
// serve the problem is refused, and a fallback shows in the result.
#include <gtest/gtest.h>

#include <random>

#include "solvers/presolve.hpp"
#include "solvers/solve.hpp"

using namespace eigenhand::solvers;

namespace {

// 6 x 9, rank 4: rows 0, 2, 3, 5 random; row 1 = row 0 + 2 row 3, row 4 = row 2 - row 5.
Eigen::MatrixXd rank4_system() {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd A(6, 9);
  for (int i : {0, 2, 3, 5})
    for (int j = 0; j < 9; ++j) A(i, j) = u(rng);
  A.row(1) = A.row(0) + 2 * A.row(3);
  A.row(4) = A.row(2) - A.row(5);
  return A;
}

// min ||y - (1, -1)||^2, y1 + y2 = 1, y >= 0: y = (1, 0), objective 1 (by hand:
// on the line the objective (y1 - 1)^2 + (2 - y1)^2 falls until y1 = 1.5, past
// the bound y2 >= 0 at y1 = 1).
LsqProblem hand_lsq() {
  LsqProblem p;
  p.A = Eigen::Matrix2d::Identity();
  p.f = Eigen::Vector2d(1, -1);
  p.E = Eigen::RowVector2d(1, 1);
  p.b = Eigen::VectorXd::Ones(1);
  return p;
}

// One block, one shared parameter: min (x - p - 1)^2 with x = 2 (Aeq), 0 <= p <= 0.5:
// p = 0.5 at its upper bound, objective 0.25.
BlockQp hand_block_qp() {
  BlockQp qp;
  QpBlock b;
  b.M = Eigen::MatrixXd::Ones(1, 1);
  b.B = Eigen::MatrixXd::Ones(1, 1);
  b.a = Eigen::VectorXd::Ones(1);
  b.Aeq = Eigen::MatrixXd::Ones(1, 1);
  b.beq = Eigen::VectorXd::Constant(1, 2.0);
  qp.blocks.push_back(b);
  qp.p_lower = Eigen::VectorXd::Zero(1);
  qp.p_upper = Eigen::VectorXd::Constant(1, 0.5);
  qp.C.resize(0, 1);
  qp.d.resize(0);
  return qp;
}

}  // namespace

TEST(Presolve, DropsExactlyTheDependentRowsAndKeepsTheSolutions) {
  const Eigen::MatrixXd A = rank4_system();
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  Eigen::VectorXd x0(9);
  for (int j = 0; j < 9; ++j) x0[j] = u(rng);
  const Eigen::VectorXd b = A * x0;
  const auto keep = independent_rows(A);
  ASSERT_EQ(keep.size(), 4u);  // the rank
  for (std::size_t i = 1; i < keep.size(); ++i) EXPECT_LT(keep[i - 1], keep[i]);  // increasing
  Eigen::MatrixXd Ak = A;
  Eigen::VectorXd bk = b;
  EXPECT_EQ(drop_dependent_rows(Ak, bk), 2);
  ASSERT_EQ(Ak.rows(), 4);
  for (std::size_t i = 0; i < keep.size(); ++i) {
    EXPECT_EQ(Ak.row(static_cast<Eigen::Index>(i)), A.row(keep[i]));
    EXPECT_EQ(bk[static_cast<Eigen::Index>(i)], b[keep[i]]);
  }
  EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(Ak).rank(), 4);  // what is kept is independent
  // Every solution of the kept rows solves all six: the least-norm one and
  // that plus a null-space step of the kept rows.
  const Eigen::VectorXd xl = Ak.completeOrthogonalDecomposition().solve(bk);
  EXPECT_LT((A * xl - b).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::MatrixXd N = Eigen::FullPivLU<Eigen::MatrixXd>(Ak).kernel();
  ASSERT_EQ(N.cols(), 5);
  const Eigen::VectorXd x2 = xl + N * Eigen::VectorXd::Constant(5, 0.7);
  EXPECT_LT((A * x2 - b).cwiseAbs().maxCoeff(), 1e-12);
  // A full-rank system loses nothing.
  Eigen::MatrixXd F = A(keep, Eigen::all);
  Eigen::VectorXd fb = b(keep);
  EXPECT_EQ(drop_dependent_rows(F, fb), 0);
  EXPECT_EQ(F.rows(), 4);
}

TEST(Presolve, TheIpmGivesTheSameOptimumWithTheRowsDroppedOnceOrByItself) {
  // The same block twice: all six rows (the IPM drops the dependent ones) and
  // presolved and marked (the IPM does not test it again).
  BlockQp qp;
  const Eigen::MatrixXd A = rank4_system();
  QpBlock b;
  b.Aeq = A;
  b.beq = A * Eigen::VectorXd::Constant(9, 0.3);  // feasible with x >= 0
  b.M = Eigen::MatrixXd::Identity(9, 9).topRows(3);
  b.B = Eigen::MatrixXd::Zero(3, 0);
  b.a = Eigen::Vector3d(1, 2, 3);
  qp.blocks.push_back(b);
  drop_dependent_rows(b.Aeq, b.beq);
  b.independent_rows = true;
  qp.blocks.push_back(b);
  qp.p_lower.resize(0);
  qp.p_upper.resize(0);
  qp.C.resize(0, 0);
  qp.d.resize(0);
  const BlockQpResult r = solve_block_qp(qp, {});
  ASSERT_EQ(r.status, QpStatus::optimal) << r.message;
  ASSERT_EQ(r.block_residual.size(), 2u);
  EXPECT_NEAR(r.block_residual[0], r.block_residual[1], 1e-7 * (1 + r.block_residual[0]));
}

TEST(FrontDoor, BackendWordsRoundTrip) {
  for (const Backend b : {Backend::active_set, Backend::ipm, Backend::ipopt}) {
    Backend parsed = b == Backend::ipm ? Backend::ipopt : Backend::ipm;
    ASSERT_TRUE(backend_from_string(to_string(b), &parsed));
    EXPECT_EQ(parsed, b);
  }
  Backend untouched = Backend::ipm;
  for (const char* word : {"", "IPM", "active-set", "osqp"}) EXPECT_FALSE(backend_from_string(word, &untouched)) << word;
  EXPECT_EQ(untouched, Backend::ipm);
  EXPECT_TRUE(serves_lsq(Backend::active_set) && serves_lsq(Backend::ipopt) && !serves_lsq(Backend::ipm));
  EXPECT_TRUE(serves_block_qp(Backend::ipm) && serves_block_qp(Backend::ipopt) && !serves_block_qp(Backend::active_set));
}

TEST(FrontDoor, ThePerGraspQpGoesToTheBackendAskedFor) {
  for (const Backend b : {Backend::active_set, Backend::ipopt}) {
    LsqSolveSettings s;
    s.backend = b;
    const QpResult r = solve_lsq(hand_lsq(), s);
    ASSERT_EQ(r.status, QpStatus::optimal) << to_string(b) << ": " << r.message;
    EXPECT_EQ(r.backend, to_string(b));
    EXPECT_TRUE(r.fallback.empty()) << r.fallback;
    EXPECT_NEAR(r.objective, 1.0, 1e-8) << to_string(b);
    EXPECT_NEAR(r.y[0], 1.0, 1e-6) << to_string(b);
    EXPECT_NEAR(r.y[1], 0.0, 1e-6) << to_string(b);
  }
  LsqSolveSettings s;
  s.backend = Backend::ipm;
  const QpResult r = solve_lsq(hand_lsq(), s);
  EXPECT_EQ(r.status, QpStatus::invalid_problem);
  EXPECT_NE(r.message.find("does not solve the per-grasp QP"), std::string::npos) << r.message;
}

TEST(FrontDoor, TheActiveSetFallsBackToIpoptAndSaysSo) {
  // 12 nonnegative weights summing to 1 against a random 6-row target: more
  // passive-set steps than the one allowed below.
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  LsqProblem p;
  p.A.resize(6, 12);
  for (Eigen::Index i = 0; i < p.A.size(); ++i) p.A.data()[i] = u(rng);
  p.f.resize(6);
  for (Eigen::Index i = 0; i < 6; ++i) p.f[i] = u(rng);
  p.E = Eigen::MatrixXd::Ones(1, 12);
  p.b = Eigen::VectorXd::Ones(1);
  const QpResult full = solve_lsq(p, {});
  ASSERT_EQ(full.status, QpStatus::optimal) << full.message;
  ASSERT_GT(full.iterations, 1);
  EXPECT_TRUE(full.fallback.empty());
  LsqSolveSettings s;
  s.active_set.max_iterations = 1;
  s.fallback_to_ipopt = false;
  const QpResult alone = solve_lsq(p, s);
  EXPECT_EQ(alone.status, QpStatus::iteration_limit);
  EXPECT_EQ(alone.backend, "active_set");
  EXPECT_TRUE(alone.fallback.empty());
  s.fallback_to_ipopt = true;
  const QpResult r = solve_lsq(p, s);
  ASSERT_EQ(r.status, QpStatus::optimal) << r.message;
  EXPECT_EQ(r.backend, "active_set>ipopt");
  EXPECT_NE(r.fallback.find("iteration_limit"), std::string::npos) << r.fallback;
  EXPECT_NEAR(r.objective, full.objective, 1e-8 * (1 + full.objective));
}

TEST(FrontDoor, TheDesignQpGoesToTheBackendAskedFor) {
  for (const Backend b : {Backend::ipm, Backend::ipopt}) {
    BlockQpSolveSettings s;
    s.backend = b;
    const BlockQpResult r = solve_block_qp(hand_block_qp(), s);
    ASSERT_EQ(r.status, QpStatus::optimal) << to_string(b) << ": " << r.message;
    EXPECT_EQ(r.backend, to_string(b));
    EXPECT_TRUE(r.fallback.empty()) << r.fallback;
    EXPECT_NEAR(r.objective, 0.25, 1e-8) << to_string(b);
    EXPECT_NEAR(r.p[0], 0.5, 1e-6) << to_string(b);
  }
  BlockQpSolveSettings s;
  s.backend = Backend::active_set;
  const BlockQpResult r = solve_block_qp(hand_block_qp(), s);
  EXPECT_EQ(r.status, QpStatus::invalid_problem);
  EXPECT_NE(r.message.find("does not solve the design QP"), std::string::npos) << r.message;
}
