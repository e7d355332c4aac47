// The annealing's shortcut: a neighbour rejected on a lower bound of its
// energy, without the energy. The bound of (4.5) from the object's box and
// slabs against hand-derived values and below (4.5) with the exact nearest
// point on the shipped objects; and runs with the shortcut against runs without it
// (a synthetic energy, and the planner on gripper2f and human20): the same
// states, energies, best lists and counters.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "lib/geometry/mesh.hpp"
#include "lib/geometry/mesh_query.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/model/link_shapes.hpp"
#include "lib/planner/annealing.hpp"
#include "lib/planner/contact_energy.hpp"
#include "lib/planner/grasp_planner.hpp"
#include "tests/support/fixtures.hpp"

using namespace eigenhand;

namespace shortcut_test {

using planner::AnnealResult;

// Two runs of the same seed agree in everything the run produces.
void expect_same_run(const shortcut_test::AnnealResult& a, const shortcut_test::AnnealResult& b) {
  ASSERT_EQ(a.status, b.status);
  ASSERT_EQ(a.best.size(), b.best.size());
  for (std::size_t i = 0; i < a.best.size(); ++i) {
    EXPECT_EQ(a.best[i].x, b.best[i].x) << "best " << i;
    EXPECT_EQ(a.best[i].energy, b.best[i].energy) << "best " << i;
    EXPECT_EQ(a.best[i].iteration, b.best[i].iteration) << "best " << i;
  }
  EXPECT_EQ(a.current, b.current);
  EXPECT_EQ(a.current_energy, b.current_energy);
  EXPECT_EQ(a.counters.iterations, b.counters.iterations);
  EXPECT_EQ(a.counters.evaluations, b.counters.evaluations);
  EXPECT_EQ(a.counters.illegal, b.counters.illegal);
  EXPECT_EQ(a.counters.accepted, b.counters.accepted);
  EXPECT_EQ(a.counters.stuck, b.counters.stuck);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t i = 0; i < a.trace.size(); ++i) {
    EXPECT_EQ(a.trace[i].best_energy, b.trace[i].best_energy);
    EXPECT_EQ(a.trace[i].current_energy, b.trace[i].current_energy);
  }
}

}  // namespace shortcut_test

TEST(ContactDeltaLowerBound, HandDerivedBoxCases) {
  const Eigen::Vector3d lo(0, 0, 0), hi(1, 1, 1);
  const double gamma = 0.5;
  // p = (3, 0.5, 0.5), 2 from the face x = 1. Facing the box (n = -x): the
  // direction can be n itself, only the distance counts: 2 / gamma = 4.
  EXPECT_NEAR(planner::contact_delta_lower_bound({3, 0.5, 0.5}, {-1, 0, 0}, lo, hi, gamma), 4.0, 1e-8);
  // Facing away (n = +x): n . o <= max over the box of (x - 3) = -2, and
  // |o| <= the farthest corner's distance sqrt(3^2 + 0.5^2 + 0.5^2) = sqrt(9.5):
  // cos <= -2 / sqrt(9.5), Delta >= 4 + 1 + 2 / sqrt(9.5).
  EXPECT_NEAR(planner::contact_delta_lower_bound({3, 0.5, 0.5}, {1, 0, 0}, lo, hi, gamma), 5.0 + 2.0 / std::sqrt(9.5),
              1e-8);
  // Sideways (n = +y): m = max (y - 0.5) = 0.5 > 0, cos <= 0.5 / 2: 4 + 0.75.
  EXPECT_NEAR(planner::contact_delta_lower_bound({3, 0.5, 0.5}, {0, 1, 0}, lo, hi, gamma), 4.75, 1e-8);
  // Inside the box (or on it): nothing better than Delta >= 0.
  EXPECT_EQ(planner::contact_delta_lower_bound({0.5, 0.5, 0.5}, {1, 0, 0}, lo, hi, gamma), 0.0);
  EXPECT_EQ(planner::contact_delta_lower_bound({1, 0.5, 0.5}, {1, 0, 0}, lo, hi, gamma), 0.0);
  // Below the exact value on the unit cube's surface itself: p beyond the
  // face, n away, nearest point (1, 0.5, 0.5): Delta = 2 / gamma + 2.
  EXPECT_LT(planner::contact_delta_lower_bound({3, 0.5, 0.5}, {1, 0, 0}, lo, hi, gamma),
            planner::contact_delta(Eigen::Vector3d(-2, 0, 0), Eigen::Vector3d(1, 0, 0), gamma));
}

TEST(ContactDeltaLowerBound, SlabsOfATriangle) {
  // The triangle (0,0,0), (1,0,0), (0,1,0): from p = (1, 1, 0), inside its
  // box, the nearest point is the hypotenuse's midpoint at sqrt(1/2), which
  // the diagonal planes x + y = 1 give exactly; the box gives 0.
  Eigen::MatrixX3d v(3, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  const planner::SlabBound slabs(v);
  EXPECT_NEAR(slabs.distance({1, 1, 0}), std::sqrt(0.5), 1e-15);
  // Beyond the corner (1, 0, 0) along x (true distance 2, the box's): the
  // best diagonal planes through that corner, e.g. (x + y) / sqrt(2) = 1 /
  // sqrt(2), leave (3 - 1) / sqrt(2).
  EXPECT_NEAR(slabs.distance({3, 0, 0}), std::sqrt(2.0), 1e-15);
  // Above the centroid (true distance 2): the planes (z - x) / sqrt(2) = 0
  // through (0, 0, 0) and (0, 1, 0) leave (2 - 1/3) / sqrt(2).
  EXPECT_NEAR(slabs.distance({1.0 / 3, 1.0 / 3, 2}), (5.0 / 3) / std::sqrt(2.0), 1e-15);
  EXPECT_EQ(slabs.distance({0.2, 0.2, 0}), 0.0);  // on it
  // With it the bound of (4.5) for a contact at (1, 1, 0) facing the
  // triangle, n = -(1, 1, 0)/sqrt(2): the distance term sqrt(1/2)/gamma (the
  // box alone: 0, p lies in it).
  const double gamma = 0.05;
  const Eigen::Vector3d n = -Eigen::Vector3d(1, 1, 0).normalized();
  EXPECT_NEAR(planner::contact_delta_lower_bound({1, 1, 0}, n, {0, 0, 0}, {1, 1, 0}, gamma, slabs.distance({1, 1, 0})),
              std::sqrt(0.5) / gamma, 1e-7);
  EXPECT_EQ(planner::contact_delta_lower_bound({1, 1, 0}, n, {0, 0, 0}, {1, 1, 0}, gamma), 0.0);
}

TEST(ContactDeltaLowerBound, BelowTheDeltaOfTheNearestPointOnTheShippedObjects) {
  for (const char* name : {"glass", "mug", "airplane", "phone"}) {
    const geometry::Mesh m = geometry::load_mesh(test::data(std::string("pools/objects/") + name + ".obj"));
    const geometry::MeshQuery q(m);
    const planner::SlabBound slabs(m.vertices);
    const Eigen::Vector3d lo = q.lower(), hi = q.upper(), mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int positive = 0, tighter = 0;
    for (int i = 0; i < 3000; ++i) {
      // Up to three box sizes out, a tenth of the points just outside a face.
      const double out = i % 10 == 0 ? 1.05 : 4.0;
      const Eigen::Vector3d p = mid + out * half.cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
      const Eigen::Vector3d n = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
      Eigen::Vector3d nearest;
      q.nearest(p, &nearest);
      const double exact = planner::contact_delta(nearest - p, n);
      const double box = planner::contact_delta_lower_bound(p, n, lo, hi);
      const double bound = planner::contact_delta_lower_bound(p, n, lo, hi, planner::kContactGamma, slabs.distance(p));
      EXPECT_LE(slabs.distance(p), (nearest - p).norm()) << name << " point " << i;
      EXPECT_LE(bound, exact) << name << " point " << i;
      EXPECT_GE(bound, box) << name << " point " << i;
      positive += bound > 0;
      tighter += bound > box + 1e-6;
    }
    EXPECT_GT(positive, 1000) << name;  // the bound is not trivially 0
    EXPECT_GT(tighter, 100) << name;    // and the slabs add to the box
  }
}

namespace shortcut_test {

// A bumpy energy with a known lower bound (the bumps' amplitude taken off),
// illegal inside a ball: the synthetic problem of the shortcut.
planner::AnnealProblem bumpy_with_bound(int n, bool with_bound, long* exact_calls) {
  planner::AnnealProblem p;
  p.lower = Eigen::VectorXd::Constant(n, -2.0);
  p.upper = Eigen::VectorXd::Constant(n, 2.0);
  auto value = [](const Eigen::VectorXd& x) -> std::optional<double> {
    if ((x.array() - 1.0).matrix().norm() < 0.3) return std::nullopt;
    return x.squaredNorm() + 0.5 * (5.0 * x.array()).sin().sum();
  };
  p.energy = value;
  if (with_bound)
    p.bounded_energy = [value, n, exact_calls](const Eigen::VectorXd& x, const std::function<bool(double)>& needed)
        -> std::optional<planner::EnergyValue> {
      if ((x.array() - 1.0).matrix().norm() < 0.3) return std::nullopt;
      const double lower = x.squaredNorm() - 0.5 * n;
      if (!needed(lower)) return planner::EnergyValue{lower, false};
      ++*exact_calls;
      return planner::EnergyValue{*value(x), true};
    };
  return p;
}

}  // namespace shortcut_test

TEST(AnnealingShortcut, SameRunAsWithoutTheBound) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    planner::AnnealSettings s;
    s.iterations = 4000;
    s.seed = seed;
    s.best_count = 5;
    s.trace_every = 100;
    long exact_calls = 0;
    const shortcut_test::AnnealResult plain = planner::Annealer(shortcut_test::bumpy_with_bound(3, false, nullptr), s).run();
    const shortcut_test::AnnealResult bounded = planner::Annealer(shortcut_test::bumpy_with_bound(3, true, &exact_calls), s).run();
    shortcut_test::expect_same_run(plain, bounded);
    EXPECT_EQ(plain.counters.bound_rejections, 0);
    // The shortcut was taken, and only where no exact energy was computed.
    EXPECT_GT(bounded.counters.bound_rejections, 100) << "seed " << seed;
    EXPECT_EQ(exact_calls + bounded.counters.bound_rejections,
              bounded.counters.evaluations - bounded.counters.illegal - 1);  // the start uses `energy`
  }
}

namespace shortcut_test {

struct Hand {
  const model::HandModel& m;
  planner::EigengraspFile eg;
  sim::HandGeometry hand;
  explicit Hand(const model::HandModel& model, const std::string& design)
      : m(model), eg(planner::load_eigengrasps(test::data(design), m)), hand(sim::make_hand_geometry(m, model::load_link_meshes(m))) {}
};

const model::HandModel& human20() {
  static const model::HandModel m = model::load_design(test::data("designs/human20"));
  return m;
}

}  // namespace shortcut_test

TEST(AnnealingShortcut, PlannerRunsAreTheSameWithAndWithoutTheBound) {
  const shortcut_test::Hand gripper(test::gripper2f(), "designs/gripper2f"), human(shortcut_test::human20(), "designs/human20");
  const geometry::Mesh glass = geometry::load_mesh(test::data("pools/objects/glass.obj"));
  const geometry::Mesh mug = geometry::load_mesh(test::data("pools/objects/mug.obj"));
  for (const shortcut_test::Hand* h : {&gripper, &human}) {
    for (const geometry::Mesh* object : {&glass, &mug}) {
      planner::PlannerSettings s;
      s.annealing.iterations = 1000;
      s.annealing.seed = 5;
      s.annealing.trace_every = 100;
      const planner::EigengraspProblem problem(h->m, h->eg, h->hand, *object, s);
      planner::AnnealProblem plain = problem.annealing_problem();
      plain.bounded_energy = nullptr;
      const shortcut_test::AnnealResult a = planner::Annealer(plain, s.annealing).run();
      const shortcut_test::AnnealResult b = planner::Annealer(problem.annealing_problem(), s.annealing).run();
      shortcut_test::expect_same_run(a, b);
      EXPECT_GT(b.counters.bound_rejections, 200);
      // The bound is above Q on every listed state (and the final one).
      for (const planner::BestState& st : b.best) EXPECT_GE(*problem.quality_bound(st.x), -st.energy);
      EXPECT_GE(*problem.quality_bound(b.current), -b.current_energy);
    }
  }
}

TEST(AnnealingShortcut, PlannerBoundIsAboveTheQualityOfRandomLegalStates) {
  const shortcut_test::Hand human(shortcut_test::human20(), "designs/human20");
  const geometry::Mesh glass = geometry::load_mesh(test::data("pools/objects/glass.obj"));
  const planner::EigengraspProblem problem(human.m, human.eg, human.hand, glass, planner::PlannerSettings{});
  std::mt19937_64 rng(11);
  int legal = 0;
  for (int i = 0; i < 4000; ++i) {
    Eigen::VectorXd x(problem.variables());
    for (int k = 0; k < x.size(); ++k)
      x[k] = std::uniform_real_distribution<double>(problem.lower()[k], problem.upper()[k])(rng);
    const std::optional<double> q = problem.quality(x), bound = problem.quality_bound(x);
    ASSERT_EQ(q.has_value(), bound.has_value());  // the same legality
    if (!q) continue;
    ++legal;
    EXPECT_GE(*bound, *q) << "state " << i;
  }
  EXPECT_GT(legal, 500);
}
