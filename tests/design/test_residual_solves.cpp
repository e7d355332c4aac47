// The per-grasp solves of fixed_design_residuals (a design held fixed, each
// grasp's least torque residual) against the second, Eigen-based
// implementation of the active-set solver. These solves end with passive
// equality columns that span few of the equality rows, where the solver
// corrects the non-unique multipliers through a least-distance problem; it
// takes the null space of E_F' from a pivoted QR when the QR's bounds
// certify the rank, the reference always from an SVD.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

#include "lib/design/design_problem.hpp"
#include "solvers/active_set_lsq.hpp"
#include "tests/solvers/reference_active_set_lsq.hpp"
#include "tests/support/fixtures.hpp"

using namespace eigenhand;

namespace {

double max_abs(const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

}  // namespace

// Same statuses and steps, y and the multipliers within 1e-9 of their
// scale, the same objective, at the shipped design and at designs spread
// over the parameter box, on the main job's pool (household-2f, where
// nearly every solve ends in the correction).
TEST(FixedDesignResidualSolves, SameStepsPointAndMultipliersAsTheReference) {
  const auto& m = test::gripper2f();
  const auto spec = design::default_design_spec(m);
  const pool::Pool pool = pool::load_pool(test::data("pools/household-2f.yaml"), m);
  const auto pr = design::build_design_problem(m, pool, spec);
  const Eigen::Index P = pr.qp.shared();
  std::mt19937 rng(2512);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int solves = 0, positive = 0;
  for (int design = 0; design < 6; ++design) {
    Eigen::VectorXd p(P);
    for (Eigen::Index k = 0; k < P; ++k) {
      const double lo = pr.qp.p_lower[k] * pr.p_scale[k], hi = pr.qp.p_upper[k] * pr.p_scale[k];
      p[k] = design == 0 ? spec.values[static_cast<std::size_t>(spec.free[static_cast<std::size_t>(k)])]
                         : lo + (hi - lo) * u01(rng);
    }
    const Eigen::VectorXd ps = p.cwiseQuotient(pr.p_scale);
    const auto residuals = design::fixed_design_residuals(pr, p);
    ASSERT_EQ(residuals.size(), pr.qp.blocks.size());
    for (std::size_t j = 0; j < pr.qp.blocks.size(); ++j) {
      const solvers::LsqProblem lp = design::fixed_design_block(pr, ps, j);
      const auto fast = solvers::solve_lsq_active_set(lp);
      const auto ref = test::reference_active_set(lp, /*lowest_index_ties=*/true);
      ASSERT_EQ(fast.status, ref.status) << design << "/" << j << ": " << fast.message << " / " << ref.message;
      EXPECT_EQ(fast.iterations, ref.iterations) << design << "/" << j;
      EXPECT_EQ(fast.message, ref.message) << design << "/" << j;
      EXPECT_LE(max_abs(fast.y - ref.y), 1e-9 * max_abs(ref.y)) << design << "/" << j;
      EXPECT_LE(max_abs(fast.lambda - ref.lambda), 1e-9 * max_abs(ref.lambda)) << design << "/" << j;
      EXPECT_LE(std::abs(fast.objective - ref.objective), 1e-9 * ref.objective + 1e-24) << design << "/" << j;
      if (fast.status == solvers::QpStatus::optimal)
        EXPECT_DOUBLE_EQ(residuals[j], std::sqrt(fast.objective) * pr.torque_scale / std::sqrt(pr.block_weight[j]));
      ++solves;
      positive += fast.objective > 1e-24;
    }
  }
  EXPECT_GT(solves, 0);
  EXPECT_GT(2 * positive, solves);  // mostly real residuals: the solves that end in the correction
}
