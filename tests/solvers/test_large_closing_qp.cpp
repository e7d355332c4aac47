// Large per-grasp QPs recorded from closings (see the headers of the files in
// tests/solvers/data). closing_qp_243, from the design sweep (see the
// header of tests/solvers/data/closing_qp_243.txt): the active set must solve
// it within its default step limit (no Ipopt fallback, which costs 0.15-3 s
// on such problems) and agree with Ipopt on the optimum.
#include <gtest/gtest.h>

#include <string>

#include "solvers/active_set_lsq.hpp"
#include "solvers/ipopt_qp.hpp"
#include "tests/solvers/recorded_qp.hpp"
#include "tests/support/kkt.hpp"

using eigenhand::test::read_recorded_qp;

TEST(LargeClosingQp, ActiveSetSolvesItWithinTheDefaultLimitAndAgreesWithIpopt) {
  using namespace eigenhand::solvers;
  const LsqProblem pr = read_recorded_qp(std::string(EIGENHAND_DATA_DIR) + "/tests/solvers/data/closing_qp_243.txt");
  ASSERT_EQ(pr.A.cols(), 243);
  const QpResult as = solve_lsq_active_set(pr);
  ASSERT_EQ(as.status, QpStatus::optimal) << as.message;
  EXPECT_GT(as.iterations, 1000);  // why the old limit was too low
  EXPECT_LE(as.equality_residual, 1e-15);
  {  // first-order optimality from the data alone (tests/support/kkt.hpp)
    const auto kkt = eigenhand::test::lsq_kkt(pr, as.y, as.lambda);
    EXPECT_GT(kkt.min_mu, -1e-8 * kkt.grad_scale);
    EXPECT_LT(kkt.complementarity, 1e-8 * kkt.grad_scale * (1 + as.y.cwiseAbs().maxCoeff()));
  }
  // The old limit stops it short of the optimum, with a status.
  ActiveSetSettings old;
  old.max_iterations = 1000;
  const QpResult short_run = solve_lsq_active_set(pr, old);
  EXPECT_EQ(short_run.status, QpStatus::iteration_limit);
  EXPECT_GT(short_run.objective, as.objective * (1 + 1e-4));

  // Ipopt as in analyze_equilibrium: forces scaled to ~1, tight tolerances.
  const double force = pr.b.cwiseAbs().maxCoeff() / pr.E.cwiseAbs().maxCoeff();
  LsqProblem scaled = pr;
  scaled.A /= force;
  IpoptSettings is;
  is.tolerance = 1e-11;
  is.acceptable_tolerance = 1e-10;
  is.variable_upper_bound = 100 * force;
  is.mehrotra = false;
  const QpResult ip = solve_lsq_ipopt(scaled, is);
  ASSERT_EQ(ip.status, QpStatus::optimal) << ip.message;
  const double ip_objective = (pr.A * ip.y - pr.f).squaredNorm();
  // Measured: 2.544307837e-05 (active set) against 2.544307777e-05 (Ipopt),
  // 2.4e-8 apart relative: Ipopt meets the equalities only to its tolerance.
  EXPECT_NEAR(as.objective, ip_objective, 1e-6 * ip_objective);
}

TEST(LargeClosingQp, ADegenerateVertexDoesNotTrapTheActiveSet) {
  using namespace eigenhand::solvers;
  const LsqProblem pr = read_recorded_qp(std::string(EIGENHAND_DATA_DIR) + "/tests/solvers/data/closing_qp_297.txt");
  ASSERT_EQ(pr.A.cols(), 297);
  ASSERT_EQ(pr.E.rows(), 4);
  // analyze_equilibrium's limit for this size (20 n + 1000): the solve that
  // used to loop at one objective until it must now end well inside it.
  ActiveSetSettings s;
  s.max_iterations = 20 * 297 + 1000;
  const QpResult as = solve_lsq_active_set(pr, s);
  ASSERT_EQ(as.status, QpStatus::optimal) << as.message;
  EXPECT_LT(as.iterations, 2000);
  EXPECT_LE(as.equality_residual, 1e-15);
  {  // first-order optimality from the data alone (tests/support/kkt.hpp)
    const auto kkt = eigenhand::test::lsq_kkt(pr, as.y, as.lambda);
    EXPECT_GT(kkt.min_mu, -1e-8 * kkt.grad_scale);
    EXPECT_LT(kkt.complementarity, 1e-8 * kkt.grad_scale * (1 + as.y.cwiseAbs().maxCoeff()));
  }
  // Below the point it was stuck at (1.0934e-4), and at Ipopt's optimum
  // (8.58851e-5 both, with Ipopt set up as in analyze_equilibrium).
  EXPECT_LT(as.objective, 1.09e-4);
  const double force = pr.b.cwiseAbs().maxCoeff() / pr.E.cwiseAbs().maxCoeff();
  LsqProblem scaled = pr;
  scaled.A /= force;
  IpoptSettings is;
  is.tolerance = 1e-11;
  is.acceptable_tolerance = 1e-10;
  is.variable_upper_bound = 100 * force;
  is.mehrotra = false;
  const QpResult ip = solve_lsq_ipopt(scaled, is);
  ASSERT_EQ(ip.status, QpStatus::optimal) << ip.message;
  const double ip_objective = (pr.A * ip.y - pr.f).squaredNorm();
  EXPECT_NEAR(as.objective, ip_objective, 1e-6 * ip_objective);
}
