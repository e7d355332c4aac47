// The shipped SDM (Harvard) hand, designs/sdm4f: its structure, the named
// ratios driving the distal pulley radii and stiffnesses, the symmetry of its
// two opposing finger pairs, the free-finger closed form and its collision
// geometry.
#include <gtest/gtest.h>

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/model/tendon.hpp"
#include "tests/support/fixtures.hpp"

using namespace eigenhand;

namespace {

const model::HandModel& sdm4f() {
  static const model::HandModel m = model::load_design(test::data("designs/sdm4f"));
  return m;
}

int dof_of(const model::HandModel& m, const std::string& joint) {
  const int j = m.joint_index(joint);
  if (j < 0) throw std::runtime_error("no joint " + joint);
  return m.joints[static_cast<std::size_t>(j)].dof;
}

double param(const model::HandModel& m, const char* name) {
  return m.parameters[static_cast<std::size_t>(m.parameter_index.at(name))].value;
}

const char* const kFingers[] = {"f1", "f2", "f3", "f4"};

Eigen::VectorXd random_posture(const model::HandModel& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.6);
  Eigen::VectorXd q(m.dofs());
  for (int i = 0; i < m.dofs(); ++i) q[i] = u(rng);
  return q;
}

}  // namespace

TEST(Sdm4f, Structure) {
  const auto& m = sdm4f();
  EXPECT_EQ(m.name, "sdm4f");
  EXPECT_EQ(m.links[0].name, "palm");
  EXPECT_EQ(m.dofs(), 8);
  ASSERT_EQ(m.actuators.size(), 1u);
  EXPECT_EQ(m.actuators[0].name, "flexor");
  ASSERT_EQ(m.tendons.size(), 4u);
  for (const auto& t : m.tendons) {
    EXPECT_EQ(t.actuator, 0);
    EXPECT_DOUBLE_EQ(t.ratio, 1.0);  // the differential: every finger sees the same tension
    EXPECT_TRUE(t.points.empty());
    EXPECT_EQ(t.pulleys.size(), 2u);
  }
  EXPECT_DOUBLE_EQ(m.length_scale, 0.05);
  EXPECT_EQ(m.contact_model, model::ContactModel::soft);
  for (const char* f : kFingers)
    for (const char* k : {"_1", "_2"}) {
      const auto& j = m.joints[static_cast<std::size_t>(m.joint_index(std::string(f) + k))];
      EXPECT_EQ(j.type, model::JointType::revolute);
      // README: the proximal joint reaches below 0 for its splayed rest.
      EXPECT_DOUBLE_EQ(j.lower, std::string(k) == "_1" ? -0.6 : 0.0);
      EXPECT_DOUBLE_EQ(j.upper, 1.6);
    }
  const auto& tr = m.parameters[static_cast<std::size_t>(m.parameter_index.at("torque_ratio"))];
  const auto& sr = m.parameters[static_cast<std::size_t>(m.parameter_index.at("stiffness_ratio"))];
  EXPECT_TRUE(tr.free);
  EXPECT_DOUBLE_EQ(tr.value, 0.6);
  EXPECT_DOUBLE_EQ(tr.min, 0.2);
  EXPECT_DOUBLE_EQ(tr.max, 1.0);
  EXPECT_TRUE(sr.free);
  EXPECT_DOUBLE_EQ(sr.value, 0.3);
  EXPECT_DOUBLE_EQ(sr.min, 0.1);
  EXPECT_DOUBLE_EQ(sr.max, 1.0);
}

namespace {

// J_d entries are the pulley radii at any posture, so distal / proximal
// torque = torque_ratio; and k_distal / k_proximal = stiffness_ratio.
void expect_ratios(const model::HandModel& m, double torque_ratio, double stiffness_ratio) {
  const auto act = model::resolve_actuation(m, m.parameter_values());
  const double a = param(m, "a_prox"), k = param(m, "k_prox");
  std::mt19937 rng(17);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = random_posture(m, rng);
    std::vector<Eigen::Isometry3d> poses;
    model::forward_kinematics(m, q, poses);
    Eigen::MatrixXd Jd;
    ASSERT_TRUE(model::tendon_jacobian(m, act, poses, Jd));
    for (const char* f : kFingers) {
      const int p = dof_of(m, std::string(f) + "_1"), d = dof_of(m, std::string(f) + "_2");
      EXPECT_NEAR(Jd(0, p), a, 1e-15) << f;
      EXPECT_NEAR(Jd(0, d), a * torque_ratio, 1e-15) << f;
      EXPECT_NEAR(Jd(0, d) / Jd(0, p), torque_ratio, 1e-12) << f;
    }
  }
  for (const char* f : kFingers) {
    const int p = dof_of(m, std::string(f) + "_1"), d = dof_of(m, std::string(f) + "_2");
    EXPECT_NEAR(act.stiffness[p], k, 1e-15);
    EXPECT_NEAR(act.stiffness[d] / act.stiffness[p], stiffness_ratio, 1e-12) << f;
    EXPECT_NEAR(act.rest[p], -25 * M_PI / 180, 1e-6);  // README: proximal splayed 25 deg outward at rest
    EXPECT_NEAR(act.rest[d], 45 * M_PI / 180, 1e-6);
  }
}

}  // namespace

TEST(Sdm4f, TendonAndSpringRatios) {
  expect_ratios(sdm4f(), 0.6, 0.3);
  // Reloading with overrides moves both ratios (the design sweep).
  const auto m = model::load_design(test::data("designs/sdm4f"), {{"torque_ratio", 0.4}, {"stiffness_ratio", 0.7}});
  expect_ratios(m, 0.4, 0.7);
  const auto m2 = model::load_design(test::data("designs/sdm4f"), {{"torque_ratio", 1.0}, {"stiffness_ratio", 0.1}});
  expect_ratios(m2, 1.0, 0.1);
  EXPECT_THROW(model::load_design(test::data("designs/sdm4f"), {{"torque_ratio", 1.2}}), io::InputError);
  EXPECT_THROW(model::load_design(test::data("designs/sdm4f"), {{"stiffnes_ratio", 0.5}}), io::InputError);
}

TEST(Sdm4f, OpposingPairsMirrorEachOther) {
  // f3 is f1 mirrored in the plane x = 0, f2 is f1 mirrored in y = 0, f4 both.
  const auto& m = sdm4f();
  const Eigen::Matrix3d Mx = Eigen::Vector3d(-1, 1, 1).asDiagonal(), My = Eigen::Vector3d(1, -1, 1).asDiagonal();
  const std::pair<const char*, Eigen::Matrix3d> images[] = {{"f2", My}, {"f3", Mx}, {"f4", Mx * My}};
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.6);
  for (int trial = 0; trial < 50; ++trial) {
    const double q1 = u(rng), q2 = u(rng);
    Eigen::VectorXd q(m.dofs());
    for (const char* f : kFingers) {
      q[dof_of(m, std::string(f) + "_1")] = q1;
      q[dof_of(m, std::string(f) + "_2")] = q2;
    }
    std::vector<Eigen::Isometry3d> poses;
    model::forward_kinematics(m, q, poses);
    for (const char* k : {"_1", "_2"}) {
      const auto& p1 = poses[static_cast<std::size_t>(m.link_index(std::string("f1") + k))];
      for (const auto& [f, M] : images) {
        const auto& pf = poses[static_cast<std::size_t>(m.link_index(std::string(f) + k))];
        EXPECT_NEAR((pf.translation() - M * p1.translation()).norm(), 0, 1e-12) << f << k;
        EXPECT_NEAR((pf.linear() - M * p1.linear() * M).norm(), 0, 1e-12) << f << k;
      }
    }
    // Flexion turns every fingertip toward the centre axis: |x| shrinks.
    const Eigen::Vector3d tip = poses[static_cast<std::size_t>(m.link_index("f1_2"))] * Eigen::Vector3d(0, 0, 0.0755);
    EXPECT_GT(tip.x(), -0.06 - 1e-12);
  }
}

TEST(Sdm4f, FreeFingerClosedForm) {
  // A free finger under tension delta sits at theta = theta0 + delta a / k on
  // each joint, where spring and tendon torques balance: J_d' delta = k (theta - theta0).
  const auto& m = sdm4f();
  const auto act = model::resolve_actuation(m, m.parameter_values());
  const double a = param(m, "a_prox"), k = param(m, "k_prox");
  const double tr = param(m, "torque_ratio"), sr = param(m, "stiffness_ratio");
  for (double delta = 0.0; delta <= 1.25; delta += 0.125) {
    Eigen::VectorXd q(m.dofs());
    for (const char* f : kFingers) {
      q[dof_of(m, std::string(f) + "_1")] = act.rest[dof_of(m, std::string(f) + "_1")] + delta * a / k;
      q[dof_of(m, std::string(f) + "_2")] = act.rest[dof_of(m, std::string(f) + "_2")] + delta * a * tr / (k * sr);
    }
    for (int i = 0; i < m.dofs(); ++i) ASSERT_LE(q[i], 1.6) << "delta " << delta << " is past the joint limit";
    std::vector<Eigen::Isometry3d> poses;
    model::forward_kinematics(m, q, poses);
    Eigen::MatrixXd Jd;
    ASSERT_TRUE(model::tendon_jacobian(m, act, poses, Jd));
    const Eigen::VectorXd residual = Jd.transpose() * delta - act.stiffness.cwiseProduct(q - act.rest);
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-15) << "delta " << delta;
  }
  // At 1 N (README): proximal -25 deg + 0.32 rad, distal 45 deg + 0.64 rad.
  EXPECT_NEAR(1.0 * a / k, 0.32, 1e-12);
  EXPECT_NEAR(1.0 * a * tr / (k * sr), 0.64, 1e-12);
}

TEST(Sdm4f, EveryLinkHasACollisionBox) {
  const auto& m = sdm4f();
  const urdf::ModelInterfaceSharedPtr u = urdf::parseURDFFile(m.urdf_file);
  ASSERT_TRUE(u);
  for (const auto& link : m.links) {
    const auto l = u->getLink(link.name);
    ASSERT_TRUE(l) << link.name;
    ASSERT_FALSE(l->collision_array.empty()) << link.name;
    for (const auto& c : l->collision_array) {
      ASSERT_TRUE(c->geometry) << link.name;
      ASSERT_EQ(c->geometry->type, urdf::Geometry::BOX) << link.name;
      const auto& box = static_cast<const urdf::Box&>(*c->geometry);
      EXPECT_GT(box.dim.x, 0.01) << link.name;
      EXPECT_GT(box.dim.y, 0.01) << link.name;
      EXPECT_GT(box.dim.z, 0.02) << link.name;
      EXPECT_LT(std::max({box.dim.x, box.dim.y, box.dim.z}), 0.35) << link.name;
    }
  }
  // Finger links: 16 mm thick, 16.5 mm wide, along +z from their joint.
  const auto f = u->getLink("f3_2");
  const auto& box = static_cast<const urdf::Box&>(*f->collision_array[0]->geometry);
  EXPECT_NEAR(box.dim.x, 0.016, 1e-12);
  EXPECT_NEAR(box.dim.y, 0.0165, 1e-12);
  EXPECT_GT(f->collision_array[0]->origin.position.z, 0.0);
}
