// The per-grasp equilibrium QP on hand-derived cases.
#include <gtest/gtest.h>

#include "lib/analysis/equilibrium.hpp"
#include "lib/grasp/grasp_blocks.hpp"
#include "lib/pool/random_grasps.hpp"
#include "tests/support/fixtures.hpp"

using namespace eigenhand;
using analysis::GraspStatus;

namespace {

analysis::EquilibriumResult analyze(const pool::Grasp& g, std::optional<double> tendon = std::nullopt) {
  const auto& m = test::gripper2f();
  const auto act = model::resolve_actuation(m, m.parameter_values());
  grasp::GraspBlocks b;
  grasp::build_grasp_blocks(m, act, g, 8, b);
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
  auto grasps = pool::random_grasps(m, pool::gripper2f_four_contact_spec(model::ContactModel::soft, 2, 3), 20, 4);
  for (auto& g : grasps) {
    grasp::GraspBlocks a, b;
    grasp::build_grasp_blocks(m, act, g, 8, a);
    const Eigen::Vector3d o1 = g.object_origin, o2 = o1 + Eigen::Vector3d(0.013, -0.021, 0.007);
    g.object_origin = o2;
    grasp::build_grasp_blocks(m, act, g, 8, b);
    // Same forces; torque about o2 = torque about o1 + (o1 - o2) x force.
    EXPECT_NEAR((b.G.topRows(3) - a.G.topRows(3)).norm(), 0, 1e-15);
    for (int j = 0; j < a.G.cols(); ++j) {
      const Eigen::Vector3d f = a.G.col(j).head<3>();
      const Eigen::Vector3d expected = a.G.col(j).tail<3>() + (o1 - o2).cross(f);
      EXPECT_NEAR((b.G.col(j).tail<3>() - expected).norm(), 0, 1e-15);
    }
  }
}
