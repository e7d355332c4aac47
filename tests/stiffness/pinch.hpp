// A gripper2f pinch whose stiffness is derived by hand (docs/stiffness.md,
// "The pinch"): both fingers straight (q = 0), one contact on the inner face
// of each proximal link, 20 mm along it (base frame (-+0.024, 0.02, 0),
// normals +-x), object origin midway at (0, 0.02, 0). Tendon offsets l1 = 5
// mm at the proximal joints and 0 at the others, tension delta = 1 N, springs
// k = 0.001 N m/rad at rest: the proximal joint balances delta l1 = 0.02 nu,
// so nu = 0.25 N, and the other joints carry nothing.
#pragma once

#include "lib/blocks/grasp_blocks.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/stiffness/grasp_stiffness.hpp"
#include "tests/support/fixtures.hpp"

namespace eigenhand::test {

constexpr double kPinchNu = 0.25;  // N, per contact

inline model::HandModel stiffness_pinch_model() {
  return model::load_design(data("designs/gripper2f"), {{"l_left_1", 0.005}, {"l_left_2", 0.0}, {"l_left_3", 0.0},
                                                        {"l_right_1", 0.005}, {"l_right_2", 0.0}, {"l_right_3", 0.0}});
}

inline pool::Grasp stiffness_pinch_grasp(const model::HandModel& m, model::ContactModel cm = model::ContactModel::pcwf,
                                         double torsion = 0.0) {
  pool::Grasp g;
  g.id = "pinch";
  g.object = "block";
  g.q = Eigen::VectorXd::Zero(m.dofs());
  g.object_origin = Eigen::Vector3d(0.0, 0.02, 0.0);
  for (int side = 0; side < 2; ++side) {
    pool::Contact c;
    c.link = m.link_index(side == 0 ? "left_1" : "right_1");
    c.position = Eigen::Vector3d(side == 0 ? 0.006 : -0.006, 0.02, 0.0);
    c.normal = Eigen::Vector3d(side == 0 ? 1.0 : -1.0, 0.0, 0.0);
    c.friction = 0.5;
    c.model = cm;
    c.torsion = torsion;
    g.contacts.push_back(c);
  }
  return g;
}

// The equilibrium's loads, by hand.
inline stiffness::GraspLoad stiffness_pinch_load(const model::HandModel& m) {
  stiffness::GraspLoad load;
  load.forces = {Eigen::Vector3d(kPinchNu, 0, 0), Eigen::Vector3d(-kPinchNu, 0, 0)};
  load.torsions = {0.0, 0.0};
  load.tendon = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(m.actuators.size()), 1.0);
  return load;
}

}  // namespace eigenhand::test
