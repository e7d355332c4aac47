// A symmetric pinch whose per-grasp QP has a degenerate vertex and whose
// balance needs a tendon tension far above |b|/|E| (tests/solvers/data/
// pinch_qp_55.txt; the balancing forces there come from an LP over the same
// data: tendon 1.22766030968 N, each normal force 0.061841070778 N). Each
// backend, and the active set's fallback to Ipopt, must reach that balance;
// and an answer that only a bound on the unknowns made is a failure status,
// not a verdict.
#include <gtest/gtest.h>

#include <string>

#include "solvers/active_set_lsq.hpp"
#include "solvers/solve.hpp"
#include "tests/solvers/recorded_qp.hpp"
#include "tests/support/kkt.hpp"

using namespace eigenhand::solvers;

namespace {

const LsqProblem& pinch() {
  static const LsqProblem p =
      eigenhand::test::read_recorded_qp(std::string(EIGENHAND_DATA_DIR) + "/tests/solvers/data/pinch_qp_55.txt");
  return p;
}

constexpr double kTendon = 1.22766030968;     // N, the LP's (its minimum and maximum agree)
constexpr double kNormal = 0.061841070778;    // N per contact, the LP's (idem)
constexpr double kStableTolerance = 1e-6;     // duo2f's stable_tolerance, relative to the total normal force

// The balance the LP found, to the tolerances the verdict needs: the
// residual far below stable_tolerance * total normal force (1.2e-7 N).
void expect_balanced(const QpResult& r, double residual_bound) {
  ASSERT_EQ(r.y.size(), 55);
  EXPECT_LE(std::sqrt(r.objective), residual_bound);
  EXPECT_LE(std::sqrt(r.objective), 1e-3 * kStableTolerance * 2 * kNormal);
  EXPECT_NEAR(r.y[54], kTendon, 1e-6 * kTendon);
  EXPECT_NEAR(r.y.head(27).sum(), kNormal, 1e-6 * kNormal);
  EXPECT_NEAR(r.y.segment(27, 27).sum(), kNormal, 1e-6 * kNormal);
}

}  // namespace

TEST(DegeneratePinchQp, ActiveSetSolvesItWithoutFallingBack) {
  ASSERT_EQ(pinch().A.cols(), 55);
  ASSERT_EQ(pinch().E.rows(), 4);
  const QpResult as = solve_lsq_active_set(pinch());
  ASSERT_EQ(as.status, QpStatus::optimal) << as.message;
  expect_balanced(as, 1e-14);
  EXPECT_LE(as.equality_residual, 1e-15);
  const auto kkt = eigenhand::test::lsq_kkt(pinch(), as.y, as.lambda);
  EXPECT_GT(kkt.min_mu, -1e-8 * kkt.grad_scale);
  EXPECT_LT(kkt.complementarity, 1e-8 * kkt.grad_scale * (1 + as.y.cwiseAbs().maxCoeff()));
  const QpResult front = solve_lsq(pinch());
  EXPECT_EQ(front.backend, "active_set");
  EXPECT_TRUE(front.fallback.empty()) << front.fallback;
}

TEST(DegeneratePinchQp, IpoptReachesTheBalanceBeyondItsFirstBound) {
  // The first box, 100 |b|/|E| = 0.212 N, is below the tendon's 1.228 N:
  // Ipopt's optimum there left 6.5e-3 N unbalanced.
  LsqSolveSettings s;
  s.backend = Backend::ipopt;
  const QpResult ip = solve_lsq(pinch(), s);
  ASSERT_EQ(ip.status, QpStatus::optimal) << ip.message;
  expect_balanced(ip, 1e-12);
  EXPECT_FALSE(ip.fallback.empty());
}

TEST(DegeneratePinchQp, TheFallbackAnswerIsTheBalance) {
  LsqSolveSettings s;
  s.active_set.max_iterations = 5;  // the active set stops short: Ipopt answers
  const QpResult r = solve_lsq(pinch(), s);
  EXPECT_EQ(r.backend, "active_set>ipopt");
  ASSERT_EQ(r.status, QpStatus::optimal) << r.message;
  expect_balanced(r, 1e-12);
}

TEST(IpoptBound, AnAnswerOnlyTheBoundMadeIsAFailure) {
  // min (y1 - 1)^2 with y1 - 1e-4 y2 = 1e-6, y >= 0: by hand y1 = 1,
  // y2 = (1 - 1e-6) / 1e-4 = 9999.99, objective 0; |b|/|E| = 1e-6, so the
  // largest box Ipopt is given (1e8 |b|/|E| = 100) holds no balance.
  LsqProblem p;
  p.A = Eigen::MatrixXd{{1.0, 0.0}};
  p.f = Eigen::VectorXd::Constant(1, 1.0);
  p.E = Eigen::MatrixXd{{1.0, -1e-4}};
  p.b = Eigen::VectorXd::Constant(1, 1e-6);
  const QpResult as = solve_lsq_active_set(p);
  ASSERT_EQ(as.status, QpStatus::optimal) << as.message;
  EXPECT_NEAR(as.y[0], 1.0, 1e-12);
  EXPECT_NEAR(as.y[1], 9999.99, 1e-8);
  EXPECT_LE(as.objective, 1e-24);

  LsqSolveSettings s;
  s.backend = Backend::ipopt;
  const QpResult ip = solve_lsq(p, s);
  EXPECT_EQ(ip.status, QpStatus::numerical_error) << ip.message;  // not "infeasible" (a slip) nor a wrong optimum

  LsqSolveSettings fb;
  fb.active_set.max_iterations = 1;
  const QpResult r = solve_lsq(p, fb);
  EXPECT_EQ(r.backend, "active_set>ipopt");
  EXPECT_EQ(r.status, QpStatus::numerical_error) << r.message;
}
