// designs/barrett3f (tools/hands/make_barrett3f.py): three fingers, the
// documented link lengths in the forward kinematics, the spread that turns
// fingers 1 and 2 toward each other, and the breakaway: a free finger closes
// with its distal joint at a third of the proximal angle, and a finger whose
// proximal link is stopped keeps closing its distal joint.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/model/design_loader.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/planner/eigengrasps.hpp"
#include "lib/sim/closing.hpp"
#include "tests/support/fixtures.hpp"

using namespace eigenhand;

namespace {

model::HandModel barrett() { return model::load_design(test::data("designs/barrett3f")); }

int dof_of(const model::HandModel& m, const char* joint) {
  return m.joints[static_cast<std::size_t>(m.joint_index(joint))].dof;
}

const Eigen::Isometry3d& pose_of(const model::HandModel& m, const std::vector<Eigen::Isometry3d>& poses, const char* link) {
  return poses[static_cast<std::size_t>(m.link_index(link))];
}

}  // namespace

TEST(Barrett3f, EightJointsFourActuationInputs) {
  const model::HandModel m = barrett();
  ASSERT_EQ(m.dofs(), 8);  // 2 spread + 3 x (proximal, distal)
  EXPECT_EQ(m.actuators.size(), 3u);
  EXPECT_EQ(m.tendons.size(), 3u);
  const planner::EigengraspFile f = planner::load_eigengrasps(test::data("designs/barrett3f"), m);
  ASSERT_EQ(f.space.size(), 2);  // Table 3.1: spread opening, finger flexion
  EXPECT_EQ(f.space.names()[0], "spread_opening");
  EXPECT_EQ(f.space.names()[1], "finger_flexion");
  EXPECT_EQ(f.desired_contacts.size(), 9u);
  for (const double a : {f.space.amplitude_min()[0], f.space.amplitude_max()[0]})
    for (const double b : {f.space.amplitude_min()[1], f.space.amplitude_max()[1]})
      EXPECT_TRUE(f.space.within_joint_limits(f.space.posture(Eigen::Vector2d(a, b)))) << a << " " << b;
}

TEST(Barrett3f, LinkLengthsLeanAndSpread) {
  // The URDF holds its angles to 1e-6 rad (make_barrett3f.py writes six
  // decimals): positions agree to 1e-7 m, directions to 1e-6.
  const double tol = 1e-6;
  const model::HandModel m = barrett();
  std::vector<Eigen::Isometry3d> poses;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(8);
  model::forward_kinematics(m, q, poses);
  // Finger 3 at (0, -0.025), its proximal joint 12 mm above the palm; at 0 it
  // leans 0.5 rad outward (-y): the distal joint 70 mm along that line.
  const Eigen::Vector3d base(0, -0.025, 0.012), out(0, -std::sin(0.5), std::cos(0.5));
  EXPECT_TRUE(pose_of(m, poses, "f3_1").translation().isApprox(base, 1e-12));
  EXPECT_LT((pose_of(m, poses, "f3_2").translation() - (base + 0.070 * out)).norm(), 1e-7)
      << pose_of(m, poses, "f3_2").translation().transpose();
  // Its pad (link +z) faces where it closes, +y, tilted by the lean.
  EXPECT_NEAR(pose_of(m, poses, "f3_2").linear().col(2).y(), std::cos(0.5), tol);
  // Fingers 1 and 2 close toward -y at spread 0, toward each other at pi/2.
  EXPECT_NEAR(pose_of(m, poses, "f1_2").linear().col(2).y(), -std::cos(0.5), tol);
  q[dof_of(m, "f1_spread")] = q[dof_of(m, "f2_spread")] = M_PI / 2;
  model::forward_kinematics(m, q, poses);
  EXPECT_NEAR(pose_of(m, poses, "f1_2").linear().col(2).x(), std::cos(0.5), tol);
  EXPECT_NEAR(pose_of(m, poses, "f2_2").linear().col(2).x(), -std::cos(0.5), tol);
}

TEST(Barrett3f, DistalClosesAtAThirdThenBreaksAway) {
  const model::HandModel m = barrett();
  const model::ResolvedActuation act = model::resolve_actuation(m, m.parameter_values());
  // Free fingers at a third of the force: q = r F / k, distal = proximal / 3
  // (make_barrett3f.py: k_dist = 3 k_prox r_dist / r_prox), inside the limits.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(8);
  std::vector<char> fixed(8, 0);
  ASSERT_TRUE(sim::free_equilibrium(m, act, 1.0 / 3.0, fixed, q, 100, nullptr));
  for (const char* f : {"f1", "f2", "f3"}) {
    const double prox = q[dof_of(m, (std::string(f) + "_prox").c_str())];
    const double dist = q[dof_of(m, (std::string(f) + "_dist").c_str())];
    EXPECT_NEAR(prox, 0.010 * 10.0 / 3.0 / 0.04, 1e-9) << f;
    EXPECT_NEAR(dist, prox / 3.0, 1e-9) << f;
  }
  // The proximal joints stopped there (contact): at full force the distal
  // joints go on to r F / k_dist (0.833 rad, inside the 0.84 limit), three
  // times as far as while coupled.
  const Eigen::VectorXd stopped = q;
  for (const char* f : {"f1", "f2", "f3"}) fixed[static_cast<std::size_t>(dof_of(m, (std::string(f) + "_prox").c_str()))] = 1;
  ASSERT_TRUE(sim::free_equilibrium(m, act, 1.0, fixed, q, 100, nullptr));
  for (const char* f : {"f1", "f2", "f3"}) {
    const int p = dof_of(m, (std::string(f) + "_prox").c_str()), d = dof_of(m, (std::string(f) + "_dist").c_str());
    EXPECT_EQ(q[p], stopped[p]) << f;
    EXPECT_NEAR(q[d], 0.008 * 10.0 / (3 * 0.04 * 0.8), 1e-9) << f;
  }
  // The spread joints carry no tendon: they stay where they were.
  EXPECT_EQ(q[dof_of(m, "f1_spread")], 0.0);
}
