// The active-set solver's lean steps (solvers/householder_kernels) against
// Eigen's decompositions, and the whole solver against its first
// implementation (tests/solvers/reference_active_set_lsq.cpp, every step
// through Eigen) on random per-grasp QPs that are feasible by construction.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "lib/analysis/equilibrium.hpp"
#include "solvers/active_set_lsq.hpp"
#include "solvers/householder_kernels.hpp"
#include "tests/solvers/reference_active_set_lsq.hpp"
#include "tests/support/feasible_grasps.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/test_scale.hpp"

using namespace eigenhand;
namespace hh = solvers::householder;

namespace {

Eigen::VectorXd kernel_min_norm(Eigen::MatrixXd m, Eigen::VectorXd rhs) {
  Eigen::VectorXd u(m.cols());
  std::vector<double> scratch(static_cast<std::size_t>(hh::min_norm_lsq_scratch(static_cast<int>(m.rows()), static_cast<int>(m.cols()))));
  std::vector<int> iscratch(static_cast<std::size_t>(m.cols()));
  hh::min_norm_lsq(hh::Block{m.data(), static_cast<int>(m.rows()), static_cast<int>(m.cols()), static_cast<int>(m.rows())},
                   rhs.data(), u.data(), scratch.data(), iscratch.data());
  return u;
}

double max_abs(const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

}  // namespace

TEST(HouseholderKernels, HandSolvedMinimumNormSolutions) {
  // x1 + x2 = 2: the minimum-norm solution is (1, 1).
  Eigen::MatrixXd row(1, 2);
  row << 1, 1;
  const Eigen::VectorXd u = kernel_min_norm(row, Eigen::VectorXd::Constant(1, 2.0));
  EXPECT_NEAR(u[0], 1.0, 1e-15);
  EXPECT_NEAR(u[1], 1.0, 1e-15);
  // diag(1, 0) u ~ (1, 1): the least-squares fit takes u1 = 1, the minimum norm u2 = 0.
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(2, 2);
  d(0, 0) = 1;
  const Eigen::VectorXd v = kernel_min_norm(d, Eigen::VectorXd::Ones(2));
  EXPECT_NEAR(v[0], 1.0, 1e-15);
  EXPECT_EQ(v[1], 0.0);
  // Two equal columns and a third: u = (t, t, s) fits [1 1 0; 0 0 1] u = (4, 3) with t = 2.
  Eigen::MatrixXd m(2, 3);
  m << 1, 1, 0, 0, 0, 1;
  const Eigen::VectorXd w = kernel_min_norm(m, Eigen::Vector2d(4, 3));
  EXPECT_NEAR(w[0], 2.0, 1e-15);
  EXPECT_NEAR(w[1], 2.0, 1e-15);
  EXPECT_NEAR(w[2], 3.0, 1e-15);
}

TEST(HouseholderKernels, PivotedQrAndMinimumNormAgreeWithEigenOnRankDeficientBlocks) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> size(1, 14);
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  for (int trial = 0; trial < 400; ++trial) {
    const int rows = size(rng), cols = size(rng);
    const int rank = 1 + static_cast<int>(rng() % static_cast<unsigned>(std::min(rows, cols)));
    Eigen::MatrixXd left(rows, rank), right(rank, cols);
    for (Eigen::Index i = 0; i < left.size(); ++i) left.data()[i] = entry(rng);
    for (Eigen::Index i = 0; i < right.size(); ++i) right.data()[i] = entry(rng);
    const Eigen::MatrixXd m = left * right;
    Eigen::VectorXd rhs(rows);
    for (Eigen::Index i = 0; i < rows; ++i) rhs[i] = entry(rng);

    // A P = Q R, with the rank Eigen's ColPivHouseholderQR finds.
    Eigen::MatrixXd qr = m;
    std::vector<double> tau(static_cast<std::size_t>(std::min(rows, cols))), norms(2 * static_cast<std::size_t>(cols));
    std::vector<int> perm(static_cast<std::size_t>(cols));
    const hh::PivotedQr f = hh::pivoted_qr(hh::Block{qr.data(), rows, cols, rows}, tau.data(), perm.data(), norms.data());
    EXPECT_EQ(f.rank, m.colPivHouseholderQr().rank()) << rows << " x " << cols << " of rank " << rank;
    Eigen::MatrixXd back = qr.triangularView<Eigen::Upper>();
    hh::apply_q(f, back.data(), cols, rows);
    for (int j = 0; j < cols; ++j)
      EXPECT_LT((back.col(j) - m.col(perm[static_cast<std::size_t>(j)])).cwiseAbs().maxCoeff(), 1e-13 * (1 + m.cwiseAbs().maxCoeff()));

    // The minimum-norm least-squares solution is unique: Eigen's complete
    // orthogonal decomposition must give the same one.
    const Eigen::VectorXd expected = m.completeOrthogonalDecomposition().solve(rhs);
    const Eigen::VectorXd u = kernel_min_norm(m, rhs);
    EXPECT_LT((u - expected).norm(), 1e-9 * std::max(1.0, expected.norm())) << rows << " x " << cols << " of rank " << rank;
  }
}

namespace {

struct Family {
  model::ContactModel contact_model;
  std::optional<double> tendon_force;
  int grasps;
  double y_tolerance;  // relative to max |y|
};
// How gtest shows a family (instead of the struct's bytes).
void PrintTo(const Family& f, std::ostream* os) {
  *os << model::to_string(f.contact_model) << (f.tendon_force ? ", fixed tension, " : ", free tension, ") << f.grasps << " grasps";
}

class ActiveSetReference : public ::testing::TestWithParam<Family> {};

}  // namespace

// Both implementations make the same decisions (statuses, step counts) and
// reach the same point: the optimum's y is not unique (its objective has rank
// 6 against tens of unknowns), so this checks that each step is the same
// step. Against the previous tie rule only what is unique can agree: the
// status and the optimal objective.
TEST_P(ActiveSetReference, SameStepsAndPointAsTheEigenImplementation) {
  const Family fam = GetParam();
  const auto& m = test::gripper2f();
  const auto act = model::resolve_actuation(m, m.parameter_values());
  testdata::FeasibleGraspSpec spec;
  spec.contacts = testdata::gripper2f_four_contact_spec(fam.contact_model, 2, 3);
  spec.tendon_force = fam.tendon_force;
  const int count = test::scaled(fam.grasps, 50);
  const auto grasps = testdata::feasible_random_grasps(m, spec, count, 90210);
  analysis::EquilibriumSettings s;
  s.tendon_force = fam.tendon_force;
  blocks::GraspBlocks b;
  int optimal = 0, positive = 0;
  for (const auto& g : grasps) {
    blocks::build_grasp_blocks(m, act, g, 8, b);
    const auto p = analysis::equilibrium_problem(m, b, s);
    const auto fast = solvers::solve_lsq_active_set(p);
    const auto ref = test::reference_active_set(p, /*lowest_index_ties=*/true);
    ASSERT_EQ(fast.status, ref.status) << g.id << ": " << fast.message << " / " << ref.message;
    EXPECT_EQ(fast.iterations, ref.iterations) << g.id;
    EXPECT_EQ(fast.message, ref.message) << g.id;
    const double ys = max_abs(ref.y), ls = max_abs(ref.lambda);
    EXPECT_LE(max_abs(fast.y - ref.y), fam.y_tolerance * ys) << g.id;
    EXPECT_LE(max_abs(fast.lambda - ref.lambda), 1e-9 * ls) << g.id;
    // Per-contact normal forces, the analysis' values.
    for (const auto& c : b.contacts)
      EXPECT_NEAR(fast.y.segment(c.col0, c.cols).sum(), ref.y.segment(c.col0, c.cols).sum(), 1e-9 * ys) << g.id;
    const double floor = 1e-24;  // objectives of balanced grasps are rounding noise, ~1e-33 N^2
    EXPECT_LE(std::abs(fast.objective - ref.objective), 1e-9 * ref.objective + floor) << g.id;
    const auto before = test::reference_active_set(p, /*lowest_index_ties=*/false);
    ASSERT_EQ(fast.status, before.status) << g.id;
    EXPECT_LE(std::abs(fast.objective - before.objective), 1e-9 * before.objective + floor) << g.id;
    optimal += fast.status == solvers::QpStatus::optimal;
    positive += fast.objective > floor;
  }
  EXPECT_EQ(optimal, count);
  EXPECT_GT(2 * positive, count);  // mostly unbalanced grasps, whose optimum is a real minimum
}

INSTANTIATE_TEST_SUITE_P(RandomFourContactGrasps, ActiveSetReference,
                         ::testing::Values(Family{model::ContactModel::pcwf, std::nullopt, 2000, 1e-9},
                                           Family{model::ContactModel::soft, std::nullopt, 2000, 1e-9},
                                           Family{model::ContactModel::pcwf, 0.05, 500, 1e-7},
                                           Family{model::ContactModel::soft, 0.05, 500, 1e-7}),
                         [](const ::testing::TestParamInfo<Family>& i) {  // a stable name, not the struct's bytes
                           return std::string(model::to_string(i.param.contact_model)) +
                                  (i.param.tendon_force ? "_fixed_tension_" : "_free_tension_") + std::to_string(i.param.grasps);
                         });

// Warm starts from the optimum of the same grasp under another load (the
// closing's loaded QPs and the capacity bisection): the start is feasible, so
// phase 1 is skipped and phase 2 first settles on the start's support, the
// path that starts pricing from a point that is not a basic solution. Same
// steps and point as the Eigen implementation from the same start, and the
// same optimal objective as a cold start (unique even where y is not).
TEST(ActiveSetReference, WarmStartsFromAnotherLoadTakeTheReferenceSteps) {
  const auto& m = test::gripper2f();
  const auto act = model::resolve_actuation(m, m.parameter_values());
  std::mt19937 rng(4242);
  std::normal_distribution<double> nd;
  for (const auto cm : {model::ContactModel::pcwf, model::ContactModel::soft}) {
    testdata::FeasibleGraspSpec spec;
    spec.contacts = testdata::gripper2f_four_contact_spec(cm, 2, 3);
    const int count = test::scaled(2000, 50);
    const auto grasps = testdata::feasible_random_grasps(m, spec, count, 777);
    analysis::EquilibriumSettings s;
    blocks::GraspBlocks b;
    int warm_optimal = 0, settled_steps = 0;
    for (const auto& g : grasps) {
      blocks::build_grasp_blocks(m, act, g, 8, b);
      const auto p = analysis::equilibrium_problem(m, b, s);
      const auto cold = solvers::solve_lsq_active_set(p);
      ASSERT_EQ(cold.status, solvers::QpStatus::optimal) << g.id;
      solvers::LsqProblem loaded = p;
      // A load of the size of the grasp's own force and moment scales.
      const double scale = std::max(1e-3, max_abs(p.A * cold.y));
      for (Eigen::Index i = 0; i < loaded.f.size(); ++i) loaded.f[i] += 0.3 * scale * nd(rng);
      const auto fast = solvers::solve_lsq_active_set(loaded, {}, &cold.y);
      const auto ref = test::reference_active_set(loaded, /*lowest_index_ties=*/true, {}, &cold.y);
      ASSERT_EQ(fast.status, ref.status) << g.id << ": " << fast.message << " / " << ref.message;
      EXPECT_EQ(fast.iterations, ref.iterations) << g.id;
      const double ys = max_abs(ref.y);
      EXPECT_LE(max_abs(fast.y - ref.y), 1e-9 * ys) << g.id;
      EXPECT_LE(max_abs(fast.lambda - ref.lambda), 1e-9 * max_abs(ref.lambda)) << g.id;
      EXPECT_LE(max_abs(loaded.E * fast.y - loaded.b), 1e-9 * std::max(1.0, max_abs(loaded.b))) << g.id;
      const auto fresh = solvers::solve_lsq_active_set(loaded);
      ASSERT_EQ(fresh.status, fast.status) << g.id;
      // Both stop once every reduced cost is within 1e-10 of the gradient's
      // scale, so from two starts the optimal objectives agree to about 1e-9
      // (one of these 4,000 differs by 1.6e-9): 1e-8 relative; below the
      // residual's rounding noise (the solver's own stopping level,
      // 64 eps (|f|_1 + max|A| |y|_1)) they are not compared.
      const double noise = 64 * std::numeric_limits<double>::epsilon() *
                           (loaded.f.cwiseAbs().sum() + loaded.A.cwiseAbs().maxCoeff() * fast.y.cwiseAbs().sum());
      EXPECT_LE(std::abs(fast.objective - fresh.objective), 1e-8 * fresh.objective + 4 * noise * noise) << g.id;
      warm_optimal += fast.status == solvers::QpStatus::optimal;
      settled_steps += fast.iterations;
    }
    EXPECT_EQ(warm_optimal, count) << model::to_string(cm);
    EXPECT_GT(settled_steps, count);  // the warm starts do take steps: the load moved the optimum
  }
}

// Shapes the grasps do not have: 1..8 equality rows, 1..8 objective rows
// (phase 1 and 2 on blocks of different heights), rank-deficient A, feasible
// and infeasible b, cold and infeasible warm starts. Same point, and nearly
// always the same steps.
TEST(ActiveSetReference, SameStepsAndPointOnRandomShapes) {
  std::mt19937 rng(31337);
  std::normal_distribution<double> nd;
  int infeasible = 0, other_paths = 0;
  const int trials = test::scaled(400, 100);
  for (int trial = 0; trial < trials; ++trial) {
    const int n = 5 + trial % 50, p = 1 + trial % 8, m = 1 + (trial / 8) % 8, rank = 1 + trial % m;
    solvers::LsqProblem q;
    q.A = Eigen::MatrixXd::NullaryExpr(m, rank, [&] { return nd(rng); }) *
          Eigen::MatrixXd::NullaryExpr(rank, n, [&] { return nd(rng); });
    q.f = Eigen::VectorXd::NullaryExpr(m, [&] { return nd(rng); });
    q.E = Eigen::MatrixXd::NullaryExpr(p, n, [&] { return nd(rng); });
    Eigen::VectorXd y0 = Eigen::VectorXd::NullaryExpr(n, [&] { return std::abs(nd(rng)); });
    for (int j = 0; j < n; ++j)
      if (j % 3) y0[j] = 0;
    q.b = trial % 5 == 4 ? Eigen::VectorXd(Eigen::VectorXd::NullaryExpr(p, [&] { return nd(rng); })) : Eigen::VectorXd(q.E * y0);
    Eigen::VectorXd start = Eigen::VectorXd::NullaryExpr(n, [&] { return std::abs(nd(rng)); });
    const Eigen::VectorXd* warm = trial % 2 ? &start : nullptr;
    const auto fast = solvers::solve_lsq_active_set(q, {}, warm);
    const auto ref = test::reference_active_set(q, /*lowest_index_ties=*/true, {}, warm);
    ASSERT_EQ(fast.status, ref.status) << trial << ": " << fast.message << " / " << ref.message;
    // Gaussian data has near-degenerate steps where rounding may add a step
    // or two (1 of these 400 trials); the point reached must still agree.
    other_paths += fast.iterations != ref.iterations;
    EXPECT_LE(max_abs(fast.y - ref.y), 1e-9 * std::max(1.0, max_abs(ref.y))) << trial;
    EXPECT_NEAR(fast.objective, ref.objective, 1e-9 * (1 + ref.objective)) << trial;
    EXPECT_NEAR(fast.equality_residual, ref.equality_residual, 1e-9 * (1 + q.b.cwiseAbs().maxCoeff())) << trial;
    infeasible += fast.status == solvers::QpStatus::infeasible;
  }
  EXPECT_LE(other_paths, trials / 100);
  EXPECT_GT(infeasible, 0);  // both kinds of b occur
  EXPECT_LT(infeasible, trials);
}
