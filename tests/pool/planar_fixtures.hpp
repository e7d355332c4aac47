// Helpers shared by the planar pool tests (gripper2f fixtures, closings,
// form closure of a pool grasp).
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <tuple>

#include "lib/analysis/form_closure.hpp"
#include "lib/blocks/grasp_blocks.hpp"
#include "lib/io/input_error.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/pool/planar_builder.hpp"
#include "lib/pool/pool_writer.hpp"
#include "lib/pool/transpose.hpp"
#include "lib/quality/gws.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/temp_files.hpp"

// Internal linkage: each test file gets its own copy (test helpers only).
namespace eigenhand::test::planar {
namespace {
using namespace eigenhand;


const model::HandModel& M() { return test::gripper2f(); }

int link(const char* name) { return M().link_index(name); }
int dof(const char* joint) { return M().joints[static_cast<std::size_t>(M().joint_index(joint))].dof; }

[[maybe_unused]] pool::PlanarObject circle(double r, const std::string& name = "disc") {
  pool::PlanarObject o;
  o.name = name;
  o.shape.kind = pool::PlanarShapeKind::circle;
  o.shape.radius = r;
  return o;
}

[[maybe_unused]] pool::PlanarPlacement at(double x, double y, double rotation = 0.0) {
  pool::PlanarPlacement p;
  p.x = x;
  p.y = y;
  p.rotation = rotation;
  p.line = 7;
  return p;
}

[[maybe_unused]] pool::PlanarPlacement on_palm(double x, double rotation = 0.0) {
  pool::PlanarPlacement p;
  p.x = x;
  p.on_palm = true;
  p.rotation = rotation;
  p.line = 7;
  return p;
}

[[maybe_unused]] pool::PlanarGrasp close_on(const pool::PlanarObject& o, const pool::PlanarPlacement& p) {
  return pool::close_planar(M(), o, p, 1, "objects.yaml");
}

// Equilibrium feasibility (the pool's test, lib/analysis/form_closure.hpp):
// the contacts can hold the object with zero net wrench and a nonzero total
// normal force. Weaker than form closure: a frictionless antipodal pinch
// balances, yet resists no sideways push.
[[maybe_unused]] bool equilibrium_feasible(const pool::Grasp& g, double* residual = nullptr) {
  const auto act = model::resolve_actuation(M(), M().parameter_values());
  blocks::GraspBlocks b;
  blocks::build_grasp_blocks(M(), act, g, 8, b);
  return analysis::equilibrium_feasible(M(), b, residual);
}

// Form closure in the GWS sense (lib/quality/gws.hpp): the origin lies
// strictly inside the hull of the contacts' wrenches, so any wrench on the
// object can be resisted; `epsilon` (optional) receives the hull's epsilon.
[[maybe_unused]] bool gws_form_closed(const pool::Grasp& g, double* epsilon = nullptr) {
  const auto act = model::resolve_actuation(M(), M().parameter_values());
  blocks::GraspBlocks b;
  blocks::build_grasp_blocks(M(), act, g, 8, b);
  const quality::GwsQuality q = quality::grasp_epsilon(M(), g, b);
  if (epsilon) *epsilon = q.epsilon;
  return q.form_closed();
}

// Every contact on its link's inner face (or the palm's top face) and on the
// object's boundary; no link inside the object.
[[maybe_unused]] void expect_contacts_on_face_and_boundary(const pool::PlanarObject& o, const pool::PlanarPlacement& p,
                                          const pool::PlanarGrasp& g) {
  const pool::PlanarGeometry geo = pool::planar_geometry(M());
  const pool::PlacedShape shape = pool::place_object(o, p, geo);
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(M(), g.grasp.q, poses);
  ASSERT_FALSE(g.grasp.contacts.empty());
  for (const pool::Contact& c : g.grasp.contacts) {
    const std::string& name = M().links[static_cast<std::size_t>(c.link)].name;
    EXPECT_NEAR(c.normal.norm(), 1.0, 1e-15);
    EXPECT_EQ(c.position.z(), 0.0);
    if (c.link == 0) {
      EXPECT_EQ(c.position.y(), 0.0);
      EXPECT_EQ(c.normal, Eigen::Vector3d(0, 1, 0));
      EXPECT_GE(c.position.x(), geo.palm_x0);
      EXPECT_LE(c.position.x(), geo.palm_x1);
    } else {
      const double inner = name.rfind("left_", 0) == 0 ? 1.0 : -1.0;
      EXPECT_EQ(c.position.x(), inner * 0.006) << name;  // on the inner face plane, exactly
      EXPECT_GE(c.position.y(), 0.004 - 1e-12) << name;
      EXPECT_LE(c.position.y(), 0.036 + 1e-12) << name;
      EXPECT_EQ(c.normal, Eigen::Vector3d(inner, 0, 0)) << name;
    }
    const Eigen::Vector3d pb = poses[static_cast<std::size_t>(c.link)] * c.position;
    EXPECT_LE(std::abs(shape.signed_distance(pb.head<2>())), 1e-9) << g.grasp.id << " " << name;
    // The normal supports the object there: the whole object lies on its
    // far side of the face (the contact is the object's extreme point along -n).
    const Eigen::Vector2d nb = (poses[static_cast<std::size_t>(c.link)].linear() * c.normal).head<2>();
    EXPECT_NEAR(nb.dot(pb.head<2>()), -shape.support_value(-nb), 1e-9) << name;
  }
  for (std::size_t l = 1; l < M().links.size(); ++l)
    EXPECT_GE(shape.separation(pool::link_outline(poses, static_cast<int>(l), geo)), -1e-9) << M().links[l].name;
}


// A small objects file used by several tests.
[[maybe_unused]] const char* kObjects = R"(format: eigenhand-objects/1
design: gripper2f
defaults: {friction: 0.7, model: soft, torsion: 0.003}
objects:
  - name: cork
    shape: circle
    size: {radius: 0.0115}
    placements:
      - {x: 0, y: 0.1}
      - {x: 0.004, y: 0.1}
  - name: egg
    shape: ellipse
    size: {width: 0.043, height: 0.057}
    friction: 0.5
    placements:
      - {x: 0, y: 0.07, start: [0, 0, 0]}
  - name: box
    shape: rounded_rectangle
    size: {width: 0.046, height: 0.02, corner_radius: 0.006}
    model: pcwf
    placements:
      - {x: 0, y: 0.09, rotation: 0.03, start: {left: [0, 0, 0], right: [0, 0, 0]}}
  - name: hex
    shape: polygon
    size: {vertices: [[0.004, 0], [0.002, 0.0035], [-0.002, 0.0035], [-0.004, 0], [-0.002, -0.0035], [0.002, -0.0035]]}
    placements:
      - {x: 0, y: 0.1}
  - name: book
    shape: rectangle
    size: {width: 0.025, height: 0.11}
    placements:
      - {x: 0, on_palm: true}
)";

}  // namespace
}  // namespace eigenhand::test::planar
