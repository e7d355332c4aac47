// designs/human20 (tools/hands/make_human20.py): twenty dofs, the documented
// segment lengths in the forward kinematics, the eigengrasps of Table 3.1.
#include <gtest/gtest.h>

#include "lib/model/design_loader.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/planner/eigengrasps.hpp"
#include "tests/support/fixtures.hpp"

using namespace eigenhand;

TEST(Human20, TwentyDofsAndTheFingerLengths) {
  const model::HandModel m = model::load_design(test::data("designs/human20"));
  ASSERT_EQ(m.dofs(), 20);
  EXPECT_EQ(m.actuators.size(), 5u);
  EXPECT_EQ(m.tendons.size(), 5u);
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(m, Eigen::VectorXd::Zero(20), poses);
  // Flat hand: each distal frame sits at its MCP joint plus the proximal and
  // middle lengths along +y (make_human20.py's table).
  struct Finger { const char* name; double x, y, l1, l2; };
  for (const Finger f : {Finger{"index", 0.029, 0.093, 0.040, 0.024}, Finger{"middle", 0.009, 0.096, 0.045, 0.028},
                         Finger{"ring", -0.011, 0.093, 0.042, 0.027}, Finger{"little", -0.030, 0.085, 0.033, 0.019}}) {
    const int l = m.link_index(std::string(f.name) + "_3");
    ASSERT_GE(l, 0) << f.name;
    EXPECT_TRUE(poses[static_cast<std::size_t>(l)].translation().isApprox(Eigen::Vector3d(f.x, f.y + f.l1 + f.l2, -0.009), 1e-12))
        << f.name << ": " << poses[static_cast<std::size_t>(l)].translation().transpose();
  }
  // Flexing an MCP joint by 90 degrees turns the finger from +y to +z (toward the palm's front).
  Eigen::VectorXd q = Eigen::VectorXd::Zero(20);
  q[m.joints[static_cast<std::size_t>(m.joint_index("index_mcp"))].dof] = M_PI / 2;
  model::forward_kinematics(m, q, poses);
  const Eigen::Vector3d tip = poses[static_cast<std::size_t>(m.link_index("index_3"))].translation();
  EXPECT_TRUE(tip.isApprox(Eigen::Vector3d(0.029, 0.093, -0.009 + 0.064), 1e-12)) << tip.transpose();
}

TEST(Human20, EigengraspSignsAfterTable31AndAmplitudeBoxWithinLimits) {
  const model::HandModel m = model::load_design(test::data("designs/human20"));
  const planner::EigengraspFile f = planner::load_eigengrasps(test::data("designs/human20"), m);
  ASSERT_EQ(f.space.size(), 6);
  EXPECT_EQ(f.space.names()[0], "thumb_rotation_mcp_flexion");
  EXPECT_EQ(f.space.names()[1], "mcp_extension_pip_flexion");
  // Eigengrasp 1 flexes every MCP joint and rotates the thumb; 2 extends the
  // MCP joints while it flexes the PIP joints.
  auto component = [&](int e, const char* joint) {
    return f.space.basis()(m.joints[static_cast<std::size_t>(m.joint_index(joint))].dof, e);
  };
  for (const char* finger : {"index", "middle", "ring", "little"}) {
    EXPECT_GT(component(0, (std::string(finger) + "_mcp").c_str()), 0) << finger;
    EXPECT_LT(component(1, (std::string(finger) + "_mcp").c_str()), 0) << finger;
    EXPECT_GT(component(1, (std::string(finger) + "_pip").c_str()), 0) << finger;
  }
  EXPECT_GT(component(0, "thumb_rot"), 0);
  EXPECT_GT(component(0, "index_ab"), 0);
  EXPECT_EQ(f.desired_contacts.size(), 18u);
  // The amplitude box's corners of the first two stay inside the joint limits.
  for (const double a : {f.space.amplitude_min()[0], f.space.amplitude_max()[0]})
    for (const double b : {f.space.amplitude_min()[1], f.space.amplitude_max()[1]}) {
      Eigen::VectorXd amp = Eigen::VectorXd::Zero(6);
      amp[0] = a, amp[1] = b;
      EXPECT_TRUE(f.space.within_joint_limits(f.space.posture(amp))) << a << " " << b;
    }
}

// The thumb opposes the fingers (the fix after the first model, whose thumb
// lay in the palm plane and flexed away from them): at rest its pad (the
// distal link's +z face) faces the fingers (+y) and stands in front of the
// palm; flexing curls it toward them; and somewhere inside the joint limits
// its pad meets the index's pad, facing it, while the index is flexed no more
// than a tip pinch needs (MCP 1.2, PIP 0.2, DIP 0.14). Searched on a grid of
// the thumb's four joints; tolerances: pads within 12 mm, normals within
// 45 degrees of opposite.
TEST(Human20, ThumbOpposesTheFingers) {
  const model::HandModel m = model::load_design(test::data("designs/human20"));
  const auto dof = [&](const char* joint) { return m.joints[static_cast<std::size_t>(m.joint_index(joint))].dof; };
  const auto pad = [&](const std::vector<Eigen::Isometry3d>& poses, const char* link, double length, double width) {
    const Eigen::Isometry3d& t = poses[static_cast<std::size_t>(m.link_index(link))];
    return std::make_pair(Eigen::Vector3d(t * Eigen::Vector3d(0, length / 2, width / 2)), Eigen::Vector3d(t.linear().col(2)));
  };
  std::vector<Eigen::Isometry3d> poses;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(20);
  model::forward_kinematics(m, q, poses);
  const auto [rest_point, rest_normal] = pad(poses, "thumb_3", 0.030, 0.020);
  EXPECT_GT(rest_normal.y(), 0.9) << rest_normal.transpose();
  EXPECT_GT(rest_point.z(), 0.08) << rest_point.transpose();
  q[dof("thumb_cmc")] = 0.8;
  model::forward_kinematics(m, q, poses);
  const auto [flexed_point, flexed_normal] = pad(poses, "thumb_3", 0.030, 0.020);
  EXPECT_GT(flexed_point.y(), rest_point.y() + 0.05) << flexed_point.transpose();

  q.setZero();
  q[dof("index_mcp")] = 1.2, q[dof("index_pip")] = 0.2, q[dof("index_dip")] = 0.14;
  model::forward_kinematics(m, q, poses);
  const auto [index_point, index_normal] = pad(poses, "index_3", 0.019, 0.018);
  double best = 1e9;
  for (double rot = -0.8; rot <= 0.8 + 1e-9; rot += 0.2)
    for (double cmc = -0.6; cmc <= 1.2 + 1e-9; cmc += 0.1)
      for (double mcp = -0.1; mcp <= 1.0 + 1e-9; mcp += 0.1)
        for (double ip = -0.2; ip <= 1.3 + 1e-9; ip += 0.1) {
          q[dof("thumb_rot")] = rot, q[dof("thumb_cmc")] = cmc, q[dof("thumb_mcp")] = mcp, q[dof("thumb_ip")] = ip;
          model::forward_kinematics(m, q, poses);
          const auto [p, n] = pad(poses, "thumb_3", 0.030, 0.020);
          if (n.dot(index_normal) < -std::cos(M_PI / 4)) best = std::min(best, (p - index_point).norm());
        }
  EXPECT_LT(best, 0.012) << "nearest opposed thumb pad to the index pad, m";
}
