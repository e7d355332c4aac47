// Jacobians and tendon torques against answers known independently of the
// code: central finite differences and the gripper's closed form (conventions).
#include <gtest/gtest.h>

#include <random>

#include "lib/blocks/grasp_blocks.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/model/tendon.hpp"
#include "tests/support/random_grasps.hpp"
#include "tests/support/fixtures.hpp"

using namespace eigenhand;

namespace {

Eigen::VectorXd random_posture(const model::HandModel& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.9, 1.25);
  Eigen::VectorXd q(m.dofs());
  for (int i = 0; i < m.dofs(); ++i) q[i] = u(rng);
  return q;
}

}  // namespace

TEST(Kinematics, ShippedGripperGeometryMatchesConventions) {
  const auto& m = test::gripper2f();
  ASSERT_EQ(m.dofs(), 6);
  EXPECT_EQ(m.links[0].name, "palm");
  std::vector<Eigen::Isometry3d> poses;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  model::forward_kinematics(m, q, poses);
  // Joint centres 2r + d = 0.04 m apart along +y from the finger bases at x = -+w/2.
  EXPECT_NEAR((poses[m.link_index("left_3")].translation() - Eigen::Vector3d(-0.03, 0.08, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((poses[m.link_index("right_2")].translation() - Eigen::Vector3d(0.03, 0.04, 0)).norm(), 0, 1e-15);
  // A positive angle turns both fingers toward the object: the left finger's
  // tip moves to +x, the right finger's to -x.
  q << 0.5, 0, 0, 0.5, 0, 0;
  model::forward_kinematics(m, q, poses);
  EXPECT_NEAR(poses[m.link_index("left_2")].translation().x(), -0.03 + 0.04 * std::sin(0.5), 1e-15);
  EXPECT_NEAR(poses[m.link_index("right_2")].translation().x(), 0.03 - 0.04 * std::sin(0.5), 1e-15);
}

TEST(Kinematics, ContactJacobianMatchesCentralDifferences) {
  const auto& m = test::gripper2f();
  const auto act = model::resolve_actuation(m, m.parameter_values());
  std::mt19937 rng(7);
  const auto grasps = testdata::random_grasps(m, testdata::gripper2f_four_contact_spec(model::ContactModel::soft, 2, 3), 50, 99);
  const double h = 1e-6;
  for (const auto& g : grasps) {
    blocks::GraspBlocks b;
    blocks::build_grasp_blocks(m, act, g, 8, b);
    for (std::size_t i = 0; i < g.contacts.size(); ++i) {
      const auto& c = g.contacts[i];
      const auto& f = b.contacts[i];
      for (int d = 0; d < m.dofs(); ++d) {
        std::vector<Eigen::Isometry3d> plus, minus;
        Eigen::VectorXd qp = g.q, qm = g.q;
        qp[d] += h;
        qm[d] -= h;
        model::forward_kinematics(m, qp, plus);
        model::forward_kinematics(m, qm, minus);
        const Eigen::Vector3d v = (plus[c.link] * c.position - minus[c.link] * c.position) / (2 * h);
        EXPECT_NEAR((b.Jc.block(f.row0, d, 3, 1) - v).norm(), 0.0, 1e-7) << g.id << " contact " << i << " dof " << d;
        // Torsion row: angular velocity about the normal, from the rotation's derivative.
        const Eigen::Matrix3d dR = (plus[c.link].linear() - minus[c.link].linear()) / (2 * h);
        const Eigen::Matrix3d W = dR * b.poses[c.link].linear().transpose();  // [w]x
        const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
        EXPECT_NEAR(b.Jc(f.row0 + 3, d), f.normal.dot(w), 1e-7);
      }
    }
  }
}

TEST(Tendon, JacobianIsMinusLengthGradient) {
  const auto& m = test::gripper2f();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ul(-0.005, 0.005);
  const double h = 1e-6;
  for (int trial = 0; trial < 100; ++trial) {
    auto pv = m.parameter_values();
    for (const char* side : {"left", "right"})
      for (int i = 1; i <= 3; ++i) pv[m.parameter_index.at("l_" + std::string(side) + "_" + std::to_string(i))] = ul(rng);
    const auto act = model::resolve_actuation(m, pv);
    const Eigen::VectorXd q = random_posture(m, rng);
    std::vector<Eigen::Isometry3d> poses;
    model::forward_kinematics(m, q, poses);
    Eigen::MatrixXd Jd;
    ASSERT_TRUE(model::tendon_jacobian(m, act, poses, Jd));
    for (int d = 0; d < m.dofs(); ++d) {
      Eigen::VectorXd qp = q, qm = q;
      qp[d] += h;
      qm[d] -= h;
      std::vector<Eigen::Isometry3d> pp, pm;
      model::forward_kinematics(m, qp, pp);
      model::forward_kinematics(m, qm, pm);
      const double dL = (model::tendon_lengths(act, pp, qp).sum() - model::tendon_lengths(act, pm, qm).sum()) / (2 * h);
      EXPECT_NEAR(Jd(0, d), -dL, 1e-7) << "trial " << trial << " dof " << d;
    }
  }
}

TEST(Tendon, RoutingPointsReproduceClosedFormTorque) {
  // tau_i = delta (l_i cos(theta_i/2) + r sin(theta_i/2)), delta = 1 (conventions).
  const auto& m = test::gripper2f();
  const double r = 0.004;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ul(-0.005, 0.005);
  for (int trial = 0; trial < 200; ++trial) {
    auto pv = m.parameter_values();
    Eigen::VectorXd l(6);
    int k = 0;
    for (const char* side : {"left", "right"})
      for (int i = 1; i <= 3; ++i) {
        l[k] = ul(rng);
        pv[m.parameter_index.at("l_" + std::string(side) + "_" + std::to_string(i))] = l[k++];
      }
    const auto act = model::resolve_actuation(m, pv);
    const Eigen::VectorXd q = random_posture(m, rng);
    std::vector<Eigen::Isometry3d> poses;
    model::forward_kinematics(m, q, poses);
    Eigen::MatrixXd Jd;
    ASSERT_TRUE(model::tendon_jacobian(m, act, poses, Jd));
    for (int d = 0; d < 6; ++d) {
      const double tau = l[d] * std::cos(q[d] / 2) + r * std::sin(q[d] / 2);
      EXPECT_NEAR(Jd(0, d), tau, 1e-12) << "trial " << trial << " dof " << d;
    }
  }
}

TEST(Tendon, ZeroLengthSegmentIsReported) {
  // Routing points that coincide leave the tendon direction undefined.
  auto m = test::gripper2f();
  auto act = model::resolve_actuation(m, m.parameter_values());
  act.routes[0].points[1] = Eigen::Vector3d(0, 0, 0);  // left_1 joint centre
  act.routes[0].points[0] = Eigen::Vector3d(-0.03, 0, 0);  // the same point, in the palm frame
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(m, Eigen::VectorXd::Zero(6), poses);
  Eigen::MatrixXd Jd;
  EXPECT_FALSE(model::tendon_jacobian(m, act, poses, Jd));
}
