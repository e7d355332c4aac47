// The active-set solver's two shortcuts for the closing's contact-event QPs
// (solvers/active_set_lsq.hpp), against the plain path on recorded QPs
// (tests/solvers/data: two contact events of the SDM hand, each with the
// start the closing gave it, and two per-grasp QPs of closings):
// - skip_outside_span: the same status and least residual as the plain
//   path (an optimum that is not unique may differ in y), a point that
//   meets the optimality conditions on its own, in fewer steps;
// - reuse_unchanged_pricing: the same numbers, bit for bit, as pricing
//   again.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "solvers/active_set_lsq.hpp"
#include "tests/solvers/recorded_qp.hpp"
#include "tests/support/kkt.hpp"

namespace {

using eigenhand::solvers::ActiveSetSettings;
using eigenhand::solvers::LsqProblem;
using eigenhand::solvers::QpResult;
using eigenhand::solvers::QpStatus;

struct Recorded {
  LsqProblem qp;
  Eigen::VectorXd start;  // empty when the file has none
};

Recorded read_recorded(const std::string& name) {
  Recorded r;
  r.qp = eigenhand::test::read_recorded_qp(std::string(EIGENHAND_DATA_DIR) + "/tests/solvers/data/" + name, &r.start);
  return r;
}

QpResult solve(const Recorded& r, bool warm, bool skip, bool reuse) {
  ActiveSetSettings s;
  s.skip_outside_span = skip;
  s.reuse_unchanged_pricing = reuse;
  return eigenhand::solvers::solve_lsq_active_set(r.qp, s, warm && r.start.size() ? &r.start : nullptr);
}

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() != b.size()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0) return false;
  return true;
}

}  // namespace

TEST(EventQpShortcuts, SkippingBoundsOutsideTheSpanKeepsThePlainLeastResidual) {
  for (const char* name : {"event_qp_324.txt", "event_qp_216.txt"}) {
    const Recorded r = read_recorded(name);
    ASSERT_GT(r.start.size(), 0) << name;
    for (const bool warm : {true, false}) {
      SCOPED_TRACE(std::string(name) + (warm ? " from the closing's start" : " cold"));
      const QpResult plain = solve(r, warm, false, true), skip = solve(r, warm, true, true);
      ASSERT_EQ(plain.status, QpStatus::optimal) << plain.message;
      ASSERT_EQ(skip.status, QpStatus::optimal) << skip.message;
      // Unbalanced events: a least residual well above rounding, the same to rounding.
      const double plain_residual = std::sqrt(plain.objective), skip_residual = std::sqrt(skip.objective);
      EXPECT_GT(plain_residual, 1e-3);
      EXPECT_NEAR(skip_residual, plain_residual, 1e-13 * plain_residual);
      EXPECT_NEAR(std::sqrt((r.qp.A * skip.y - r.qp.f).squaredNorm()), plain_residual, 1e-13 * plain_residual);
      // Optimal on its own: feasible, nonnegative, no reduced cost below the tolerance.
      const auto kkt = eigenhand::test::lsq_kkt(r.qp, skip.y, skip.lambda);
      EXPECT_LE(kkt.primal, 1e-12 * (1 + r.qp.b.cwiseAbs().maxCoeff()));
      EXPECT_GE(kkt.min_y, 0.0);
      EXPECT_GT(kkt.min_mu, -1e-8 * kkt.grad_scale);
      EXPECT_LT(kkt.complementarity, 1e-8 * kkt.grad_scale * (1 + skip.y.cwiseAbs().maxCoeff()));
      // The plain path spends most of its steps on the skipped bounds.
      EXPECT_GT(plain.iterations, 200);
      EXPECT_LT(5 * skip.iterations, plain.iterations);
    }
  }
}

TEST(EventQpShortcuts, SkippingBoundsOutsideTheSpanOnClosingQps) {
  // Per-grasp QPs of closings with few joint rows (a degenerate vertex in
  // one): the same status and least residual either way.
  for (const char* name : {"closing_qp_243.txt", "closing_qp_297.txt"}) {
    SCOPED_TRACE(name);
    const Recorded r = read_recorded(name);
    ActiveSetSettings s;
    s.max_iterations = 20 * static_cast<int>(r.qp.A.cols()) + 1000;
    const QpResult plain = eigenhand::solvers::solve_lsq_active_set(r.qp, s);
    s.skip_outside_span = true;
    const QpResult skip = eigenhand::solvers::solve_lsq_active_set(r.qp, s);
    ASSERT_EQ(plain.status, QpStatus::optimal) << plain.message;
    ASSERT_EQ(skip.status, QpStatus::optimal) << skip.message;
    EXPECT_NEAR(std::sqrt(skip.objective), std::sqrt(plain.objective), 1e-12 * std::sqrt(plain.objective));
    EXPECT_LE(skip.iterations, plain.iterations);
  }
}

TEST(EventQpShortcuts, ReusedPricingGivesThePlainNumbersBitForBit) {
  for (const char* name : {"event_qp_324.txt", "event_qp_216.txt", "closing_qp_243.txt"})
    for (const bool warm : {true, false})
      for (const bool skip : {false, true}) {
        SCOPED_TRACE(std::string(name) + (warm ? " warm" : " cold") + (skip ? " skipping" : ""));
        const Recorded r = read_recorded(name);
        const QpResult again = solve(r, warm, skip, false), reused = solve(r, warm, skip, true);
        ASSERT_EQ(again.status, QpStatus::optimal) << again.message;
        EXPECT_EQ(reused.status, again.status);
        EXPECT_EQ(reused.iterations, again.iterations);
        EXPECT_TRUE(same_bits(reused.y, again.y));
        EXPECT_TRUE(same_bits(reused.lambda, again.lambda));
        EXPECT_EQ(std::memcmp(&reused.objective, &again.objective, sizeof(double)), 0);
      }
}
