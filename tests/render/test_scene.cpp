// The scene of a pool grasp against hand kinematics and the object it holds,
// and its JSON against the eigenhand-scene/1 schema.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "lib/analysis/equilibrium.hpp"
#include "lib/model/link_shapes.hpp"
#include "lib/render/scene.hpp"
#include "lib/render/scene_json.hpp"
#include "tests/support/fixtures.hpp"

using namespace eigenhand;

namespace {

const pool::Pool& household() {
  static const pool::Pool p = pool::load_pool(test::data("pools/household-2f.yaml"), test::gripper2f());
  return p;
}

const pool::Pool& basics() {
  static const pool::Pool p = pool::load_pool(test::data("pools/gripper2f-basics.yaml"), test::gripper2f());
  return p;
}

const pool::Grasp& grasp_named(const std::string& id) {
  for (const pool::Pool* p : {&household(), &basics()})
    for (const auto& g : p->grasps)
      if (g.id == id) return g;
  throw std::runtime_error("no grasp " + id);
}

struct Solved {
  blocks::GraspBlocks blocks;
  analysis::EquilibriumResult eq;
  render::SceneGrasp scene;
};

Solved solve(const pool::Grasp& g) {
  const auto& m = test::gripper2f();
  Solved s;
  blocks::build_grasp_blocks(m, model::resolve_actuation(m, m.parameter_values()), g, household().friction_edges, s.blocks);
  s.eq = analysis::analyze_equilibrium(m, s.blocks, {});
  render::GraspFindings f;
  f.equilibrium = &s.eq;
  s.scene = render::scene_grasp(m, g, household().friction_edges, s.blocks, f);
  return s;
}

}  // namespace

// pencil-01: only the proximal joints turn (by theta), so the left distal
// contact (0.006, c) in its link frame sits at (0.006, 2 (2r + d) + c) in
// the proximal frame, which is the base frame turned by -theta about z and
// moved to (-w/2, 0, 0) (conventions, gripper2f: r = 0.004, d = 0.032,
// w = 0.06). The pencil is a hexagon whose vertex at x = -0.00404 faces the
// left finger, centred at (0, 0.1): that vertex is where the contact is.
TEST(RenderScene, ContactPointIsWhereKinematicsAndTheObjectPutIt) {
  const pool::Grasp& g = grasp_named("pencil-01");
  const Solved s = solve(g);
  const auto& m = test::gripper2f();
  const double theta = g.q[m.joints[static_cast<std::size_t>(m.joint_index("left_1"))].dof];
  ASSERT_EQ(s.scene.contacts.size(), 2u);
  const render::SceneContact& left = s.scene.contacts[0];
  ASSERT_EQ(m.links[static_cast<std::size_t>(left.link)].name, "left_3");
  const double x = 0.006, y = 2 * (2 * 0.004 + 0.032) + g.contacts[0].position.y();
  const Eigen::Vector3d expected(-0.03 + x * std::cos(theta) + y * std::sin(theta), -x * std::sin(theta) + y * std::cos(theta), 0);
  EXPECT_NEAR((left.point - expected).norm(), 0.0, 1e-12);
  EXPECT_NEAR(left.point.x(), -0.00404, 1e-6);
  EXPECT_NEAR(left.point.y(), 0.1, 1e-6);
  // The normal points into the object: from the left finger towards +x, turned like the finger.
  EXPECT_NEAR((left.normal - Eigen::Vector3d(std::cos(theta), -std::sin(theta), 0)).norm(), 0.0, 1e-12);
}

// Each generator carries a unit normal force, so a contact's force has the
// normal component nu_i the analysis reports, stays inside the friction cone,
// and the forces of a stable grasp sum to (almost) zero.
TEST(RenderScene, ForcesAgreeWithTheAnalysis) {
  const Solved s = solve(grasp_named("pinch-cyl-r025"));
  ASSERT_EQ(s.eq.status, analysis::GraspStatus::stable);
  EXPECT_EQ(s.scene.status, "stable");
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < s.scene.contacts.size(); ++i) {
    const auto& c = s.scene.contacts[i];
    ASSERT_TRUE(c.force.has_value());
    const double nu = s.eq.normal_forces[static_cast<Eigen::Index>(i)];
    EXPECT_GT(nu, 0.0);
    EXPECT_NEAR(c.force->dot(c.normal), nu, 1e-9 * (1 + nu));
    EXPECT_LE((*c.force - c.force->dot(c.normal) * c.normal).norm(), c.friction * nu * (1 + 1e-9));
    sum += *c.force;
  }
  EXPECT_LT(sum.norm(), 1e-6 * s.eq.total_normal_force);
  ASSERT_TRUE(s.scene.wrench.has_value());
  EXPECT_NEAR((s.scene.wrench->force - sum).norm(), 0.0, 1e-12);
}

// Cone edges: unit, at the friction angle atan(mu) from the normal.
TEST(RenderScene, ConeEdgesMakeTheFrictionAngle) {
  const Eigen::Vector3d n = Eigen::Vector3d(1, 2, 2) / 3.0;
  const auto edges = render::cone_edges(n, 0.5, 8);
  ASSERT_EQ(edges.size(), 8u);
  for (const auto& e : edges) {
    EXPECT_NEAR(e.norm(), 1.0, 1e-15);
    EXPECT_NEAR(std::acos(std::min(1.0, e.dot(n))), std::atan(0.5), 1e-12);
  }
}

TEST(RenderScene, JsonFollowsTheSchema) {
  const auto& m = test::gripper2f();
  const Solved s = solve(grasp_named("pinch-cyl-r025"));
  render::Scene scene;
  scene.links = render::scene_links(m, model::load_link_meshes(m));
  scene.grasps.push_back(s.scene);
  scene.force_scale = render::choose_force_scale(scene);
  const auto j = nlohmann::json::parse(render::scene_json(scene));
  EXPECT_EQ(j["format"], "eigenhand-scene/1");
  EXPECT_EQ(j["units"], "m");
  EXPECT_EQ(j["force_scale_m_per_N"].get<double>(), scene.force_scale);
  ASSERT_EQ(j["links"].size(), m.links.size());
  // A box link: 8 corners, 12 triangles.
  EXPECT_EQ(j["links"][1]["vertices"].size(), 24u);
  EXPECT_EQ(j["links"][1]["faces"].size(), 36u);
  const auto& g = j["grasps"][0];
  EXPECT_EQ(g["id"], "pinch-cyl-r025");
  EXPECT_EQ(g["status"], "stable");
  EXPECT_EQ(g["object"], -1);
  ASSERT_EQ(g["object_pose"].size(), 16u);
  // Column-major: the translation is entries 12..14.
  EXPECT_EQ(g["object_pose"][12].get<double>(), s.scene.object_pose.translation().x());
  EXPECT_EQ(g["object_pose"][13].get<double>(), s.scene.object_pose.translation().y());
  EXPECT_GT(g["object_pose"][13].get<double>(), 0.05);
  EXPECT_EQ(g["object_pose"][15].get<double>(), 1.0);
  ASSERT_EQ(g["link_poses"].size(), m.links.size());
  EXPECT_TRUE(g["numbers"].contains("unbalanced_N"));
  ASSERT_EQ(g["contacts"].size(), 2u);
  EXPECT_EQ(g["contacts"][0]["cone"].size(), 8u);
  EXPECT_EQ(g["contacts"][0]["force"].size(), 3u);
  EXPECT_EQ(g["contacts"][0]["point"][0].get<double>(), s.scene.contacts[0].point.x());  // round trip
  EXPECT_TRUE(g["wrench"].is_object());
  EXPECT_FALSE(g.contains("trace"));
}

// A slipping grasp has no forces: null, and no wrench.
TEST(RenderScene, SlipHasNoForces) {
  const auto& m = test::gripper2f();
  for (const auto& g : basics().grasps) {
    if (g.id != "slip-low-friction") continue;
    blocks::GraspBlocks b;
    blocks::build_grasp_blocks(m, model::resolve_actuation(m, m.parameter_values()), g, basics().friction_edges, b);
    const auto eq = analysis::analyze_equilibrium(m, b, {});
    render::GraspFindings f;
    f.equilibrium = &eq;
    const auto sg = render::scene_grasp(m, g, basics().friction_edges, b, f);
    EXPECT_EQ(sg.status, "slip");
    for (const auto& c : sg.contacts) EXPECT_FALSE(c.force.has_value());
    EXPECT_FALSE(sg.wrench.has_value());
    render::Scene scene;
    scene.grasps.push_back(sg);
    const auto j = nlohmann::json::parse(render::scene_json(scene));
    EXPECT_TRUE(j["grasps"][0]["contacts"][0]["force"].is_null());
    EXPECT_TRUE(j["grasps"][0]["wrench"].is_null());
    return;
  }
  FAIL() << "no slip-low-friction grasp";
}
