// The per-grasp equilibrium QP on hand-derived cases.
#include <gtest/gtest.h>

#include "lib/analysis/equilibrium.hpp"
#include "lib/blocks/grasp_blocks.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/pool/pool.hpp"
#include "tests/support/random_grasps.hpp"
#include "tests/support/fixtures.hpp"

using namespace eigenhand;
using analysis::GraspStatus;

namespace {

analysis::EquilibriumResult analyze(const pool::Grasp& g, std::optional<double> tendon = std::nullopt) {
  const auto& m = test::gripper2f();
  const auto act = model::resolve_actuation(m, m.parameter_values());
  blocks::GraspBlocks b;
  blocks::build_grasp_blocks(m, act, g, 8, b);
  analysis::EquilibriumSettings s;
  s.tendon_force = tendon;
  return analysis::analyze_equilibrium(m, b, s);
}

// Solves k theta = delta (l cos(theta/2) + r sin(theta/2)) by fixed-point
// iteration (a contraction for these values): a free finger's rest posture.
double free_angle(double delta, double k = 0.001, double l = 0.005, double r = 0.004) {
  double th = 0;
  for (int i = 0; i < 200; ++i) th = delta / k * (l * std::cos(th / 2) + r * std::sin(th / 2));
  return th;
}

pool::Grasp no_contact_grasp(const Eigen::VectorXd& q) {
  pool::Grasp g;
  g.id = "free";
  g.object = "none";
  g.q = q;
  return g;
}

}  // namespace

TEST(Equilibrium, FreeFingerBalancedExactlyWhenSpringMatchesTendon) {
  const double delta = 0.07;
  const double th = free_angle(delta);
  ASSERT_GT(th, 0.3);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(6, th);
  // Tension fixed at delta: balanced, zero residual.
  auto r = analyze(no_contact_grasp(q), delta);
  EXPECT_EQ(r.status, GraspStatus::stable);
  EXPECT_LT(r.joint_residual, 1e-15);
  // Tension free: the solver finds delta itself.
  r = analyze(no_contact_grasp(q));
  EXPECT_EQ(r.status, GraspStatus::stable);
  ASSERT_EQ(r.tendon_forces.size(), 1);
  EXPECT_NEAR(r.tendon_forces[0], delta, 1e-9);
  // Any other posture of one joint is out of balance by k * dtheta (to first order).
  q[2] += 0.01;
  r = analyze(no_contact_grasp(q), delta);
  EXPECT_EQ(r.status, GraspStatus::slip);
  const double tau = delta * (0.005 * std::cos(q[2] / 2) + 0.004 * std::sin(q[2] / 2));
  EXPECT_NEAR(r.joint_residual, std::abs(0.001 * q[2] - tau), 1e-15);
  r = analyze(no_contact_grasp(q));
  EXPECT_EQ(r.status, GraspStatus::slip);
  EXPECT_GT(r.joint_residual, 1e-6);
}

TEST(Equilibrium, GraspMapAboutTwoOriginsDiffersByMomentTransfer) {
  const auto& m = test::gripper2f();
  const auto act = model::resolve_actuation(m, m.parameter_values());
  auto grasps = testdata::random_grasps(m, testdata::gripper2f_four_contact_spec(model::ContactModel::soft, 2, 3), 20, 4);
  for (auto& g : grasps) {
    blocks::GraspBlocks a, b;
    blocks::build_grasp_blocks(m, act, g, 8, a);
    const Eigen::Vector3d o1 = g.object_origin, o2 = o1 + Eigen::Vector3d(0.013, -0.021, 0.007);
    g.object_origin = o2;
    blocks::build_grasp_blocks(m, act, g, 8, b);
    // Same forces; torque about o2 = torque about o1 + (o1 - o2) x force.
    EXPECT_NEAR((b.G.topRows(3) - a.G.topRows(3)).norm(), 0, 1e-15);
    for (int j = 0; j < a.G.cols(); ++j) {
      const Eigen::Vector3d f = a.G.col(j).head<3>();
      const Eigen::Vector3d expected = a.G.col(j).tail<3>() + (o1 - o2).cross(f);
      EXPECT_NEAR((b.G.col(j).tail<3>() - expected).norm(), 0, 1e-15);
    }
  }
}

TEST(Equilibrium, AnExternalLoadIsHeldUpToTheFrictionTheTendonBuys) {
  // The shipped symmetric pinch (pools/gripper2f-basics.yaml, pinch-cyl-r025:
  // soft contacts, mu = 0.8) at its balancing tension 0.0635549296 N, which
  // the numpy check gives with nu = 0.00419418865 N per contact. In the base
  // frame the normals are (+-n_x, n_y, 0): each contact's friction along its
  // in-plane tangent t1 = (n_y, -n_x, 0) (wrench_samples.hpp) cancels the
  // normal force's y part, c1 = nu n_y / n_x. A load along z, through the
  // contacts' midpoint, is parallel to every joint axis: it changes no joint
  // torque, so nu and c1 stay, and friction along t2 = -z carries the load,
  // each contact at most mu nu v, where (u, v) = (|c1| / (mu nu), v) lies on
  // the 8-edge friction polygon (vertices at multiples of 45 degrees):
  // v = s + (1 - s)(1 - u / s), s = sqrt(1/2), for u <= s.
  const auto& m = test::gripper2f();
  const pool::Pool p = pool::load_pool(test::data("pools/gripper2f-basics.yaml"), m);
  const pool::Grasp* g = nullptr;
  for (const auto& x : p.grasps)
    if (x.id == "pinch-cyl-r025") g = &x;
  ASSERT_NE(g, nullptr);
  const auto act = model::resolve_actuation(m, m.parameter_values());
  blocks::GraspBlocks b;
  blocks::build_grasp_blocks(m, act, *g, 8, b);
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(m, g->q, poses);
  Eigen::Vector3d mid = Eigen::Vector3d::Zero();
  for (const auto& c : g->contacts) mid += 0.5 * (poses[static_cast<std::size_t>(c.link)] * c.position);
  const Eigen::Vector3d n = poses[static_cast<std::size_t>(g->contacts[0].link)].linear() * g->contacts[0].normal;
  ASSERT_NEAR(n.z(), 0.0, 1e-12);
  const double nu = 0.00419418865, mu = 0.8, s = std::sqrt(0.5);
  const double u = std::abs(n.y() / n.x()) / mu;
  ASSERT_LT(u, s);
  const double capacity = 2 * mu * nu * (s + (1 - s) * (1 - u / s));
  EXPECT_LT(capacity, 2 * nu * std::sqrt(mu * mu - mu * mu * u * u));  // inside the exact cone
  auto loaded = [&](double fz) {
    analysis::EquilibriumSettings es;
    es.tendon_force = 0.0635549296;
    const Eigen::Vector3d f(0, 0, fz);
    es.external_wrench << f, (mid - g->object_origin).cross(f);
    return analysis::analyze_equilibrium(m, b, es);
  };
  const auto none = loaded(0.0);
  ASSERT_EQ(none.status, GraspStatus::stable);
  EXPECT_NEAR(none.normal_forces[0], nu, 1e-10);
  for (const double sign : {1.0, -1.0}) {
    const auto held = loaded(sign * 0.99 * capacity);
    EXPECT_EQ(held.status, GraspStatus::stable) << sign << ": " << held.unbalanced;
    EXPECT_NEAR(held.total_normal_force, 2 * nu, 1e-9);
    EXPECT_NEAR(held.object_wrench[2], -sign * 0.99 * capacity, 1e-9);  // friction carries it all
    const auto lost = loaded(sign * 1.01 * capacity);
    EXPECT_EQ(lost.status, GraspStatus::unbalanced) << sign;
    EXPECT_NEAR(lost.object_wrench[2], -sign * capacity, 1e-9);  // all friction can give
    // What is left: the excess force at the midpoint, (f, (mid - o) x f / rho).
    const Eigen::Vector3d excess(0, 0, sign * 0.01 * capacity);
    EXPECT_NEAR(lost.unbalanced,
                std::hypot(excess.norm(), ((mid - g->object_origin).cross(excess) / m.length_scale).norm()), 1e-10);  // nu to 9 digits
  }
  // The capacity found by load_capacity: a 1 N load along z (either sign)
  // through the midpoint is carried `capacity` times, to the bisection's
  // tolerance (below, never above: the multiple returned is balanced).
  for (const double sign : {1.0, -1.0}) {
    analysis::EquilibriumSettings es;
    es.tendon_force = 0.0635549296;
    const Eigen::Vector3d f(0, 0, sign);
    Eigen::Matrix<double, 6, 1> unit;
    unit << f, (mid - g->object_origin).cross(f);
    const analysis::LoadCapacity c = analysis::load_capacity(m, b, es, unit, 1024.0, 1e-4);
    EXPECT_LE(c.multiple, capacity * (1 + 1e-9)) << sign;
    EXPECT_GT(c.multiple, capacity * (1 - 2e-4)) << sign;
    EXPECT_EQ(c.failures, 0);
    EXPECT_LT(c.solves, 40);
    // Given its first solve (t = 1, the same start), the same capacity and count.
    analysis::EquilibriumSettings once = es;
    once.external_wrench = es.external_wrench + 1.0 * unit;
    const analysis::EquilibriumResult first = analysis::analyze_equilibrium(m, b, once);
    const analysis::LoadCapacity given = analysis::load_capacity(m, b, es, unit, 1024.0, 1e-4, &first);
    EXPECT_EQ(given.multiple, c.multiple) << sign;
    EXPECT_EQ(given.solves, c.solves) << sign;
    // In units of 1/1000 of it: doubling to 1024 and never lost.
    const analysis::LoadCapacity small = analysis::load_capacity(m, b, es, 1e-3 * capacity * unit, 1024.0, 1e-2);
    EXPECT_NEAR(small.multiple, 1000.0, 10.0) << sign;
    EXPECT_EQ(analysis::load_capacity(m, b, es, 1e-6 * capacity * unit, 64.0).multiple, 64.0);
  }
  // Bad input is refused, not solved.
  analysis::EquilibriumSettings bad;
  bad.external_wrench[1] = std::nan("");
  EXPECT_EQ(analysis::analyze_equilibrium(m, b, bad).status, GraspStatus::solver_failure);
}

// One QP for several external wrenches (analyze_equilibrium with the QP
// given, set_external_wrench per wrench, as the closing's loads and
// load_capacity use it) against building it per wrench: the same verdict,
// forces and multipliers bit for bit, on every grasp of the shipped pool
// under loads along each axis and about it, warm-started or not, with the
// solver's derivations kept across the wrenches or not; and a QP for the
// wrong settings is never built: bad settings are refused first.
TEST(Equilibrium, OneQpForManyWrenchesGivesTheSameVerdicts) {
  const auto& m = test::gripper2f();
  const pool::Pool p = pool::load_pool(test::data("pools/gripper2f-basics.yaml"), m);
  const auto act = model::resolve_actuation(m, m.parameter_values());
  int compared = 0, stable = 0, other = 0;
  for (const auto& g : p.grasps) {
    blocks::GraspBlocks b;
    blocks::build_grasp_blocks(m, act, g, 8, b);
    analysis::EquilibriumSettings s;
    s.stops = g.stops;
    const analysis::EquilibriumResult base = analysis::analyze_equilibrium(m, b, s);
    if (base.status == GraspStatus::solver_failure) continue;
    solvers::LsqProblem qp = analysis::equilibrium_problem(m, b, s);
    solvers::ActiveSetReuse reuse;  // what the solver derives from the QP's matrices, kept across the wrenches
    for (int k = 0; k < 12; ++k) {
      analysis::EquilibriumSettings loaded = s;
      loaded.external_wrench[k % 6] = (k < 6 ? 0.05 : -0.02) * (1 + k);
      if (k % 2 && base.y.size()) loaded.start = base.y;
      analysis::set_external_wrench(m, loaded.external_wrench, qp);
      EXPECT_EQ(qp.f, analysis::equilibrium_problem(m, b, loaded).f);
      const analysis::EquilibriumResult a = analysis::analyze_equilibrium(m, b, loaded);
      const analysis::EquilibriumResult c = analysis::analyze_equilibrium(m, b, loaded, qp);
      ASSERT_EQ(a.status, c.status) << g.id << " " << k;
      EXPECT_EQ(a.y, c.y) << g.id << " " << k;
      EXPECT_EQ(a.lambda, c.lambda) << g.id << " " << k;
      if (a.status != GraspStatus::slip) EXPECT_EQ(a.unbalanced, c.unbalanced) << g.id << " " << k;
      const analysis::EquilibriumResult r = analysis::analyze_equilibrium(m, b, loaded, qp, &reuse);
      ASSERT_EQ(a.status, r.status) << g.id << " " << k;
      EXPECT_EQ(a.y, r.y) << g.id << " " << k;
      EXPECT_EQ(a.lambda, r.lambda) << g.id << " " << k;
      EXPECT_EQ(a.iterations, r.iterations) << g.id << " " << k;
      ++compared;
      (a.status == GraspStatus::stable ? stable : other) += 1;
    }
  }
  EXPECT_GT(compared, 100);
  EXPECT_GT(stable, 10);
  EXPECT_GT(other, 10);
  // A balanced dof out of range is refused before any QP is formed.
  blocks::GraspBlocks b;
  blocks::build_grasp_blocks(m, act, p.grasps.front(), 8, b);
  analysis::EquilibriumSettings bad;
  bad.balanced_dofs = std::vector<int>{b.dofs + 3};
  const analysis::LoadCapacity refused =
      analysis::load_capacity(m, b, bad, Eigen::Matrix<double, 6, 1>::Unit(2), 4.0);
  EXPECT_EQ(refused.multiple, 0.0);
  EXPECT_EQ(refused.failures, refused.solves);
}
