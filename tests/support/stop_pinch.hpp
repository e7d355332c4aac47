// A gripper2f pinch that balances only through the stops of its distal
// joints, with every number known by hand (tests of joint-limit stops).
//
// Both fingers straight (q = 0), the distal joints' upper limit lowered to 0
// so that they rest on it; tendon offsets l1 = 5 mm, l2 = 3 mm, l3 = 4 mm
// (both fingers), tension delta = 1 N, springs at rest (no torque at q = 0).
// One point contact with friction on each distal link's inner face, 20 mm
// beyond the distal joint centre (base frame: x = -+0.024, y = 0.10; joint
// centres at y = 0, 0.04, 0.08), normal across the gap. Per finger, with nu
// the normal force and f the tangential one along the finger, the contact
// needs the joint torques (lever arms 0.10, 0.06, 0.02 m along the finger,
// 0.006 m across it)
//     tau1 = 0.10 nu - 0.006 f,  tau2 = 0.06 nu - 0.006 f,  tau3 = 0.02 nu - 0.006 f,
// and the tendon gives delta l_i at q = 0. Rows 1 and 2: 0.04 nu = delta
// (l1 - l2) -> nu = 0.05 N, f = 0 (the object balance asks f = 0 too: the two
// tangential forces must cancel and their torque about z as well). Row 3
// then needs 0.001 N m where the tendon gives 0.004: the joint presses into
// its upper limit, and the stop takes t = delta l3 - 0.02 nu = 0.003 N m
// (toward decreasing q). Without the stop the third rows cannot hold (slip);
// in the design QP (sum nu = F = 0.1 N, the same nu) they leave a residual of
// 0.003 N m each, an objective of 2 * 0.003^2 = 1.8e-5 (N m)^2.
#pragma once

#include <string>

#include "lib/model/design_loader.hpp"
#include "tests/support/fixtures.hpp"

namespace eigenhand::test {

constexpr double kPinchNormalForce = 0.05;  // N, per contact
constexpr double kPinchStopTorque = 0.003;  // N m, per distal joint

// gripper2f with the offsets above and the distal joints' upper limit at 0.
inline model::HandModel stop_pinch_model() {
  model::HandModel m = model::load_design(data("designs/gripper2f"),
                                          {{"l_left_1", 0.005}, {"l_left_2", 0.003}, {"l_left_3", 0.004},
                                           {"l_right_1", 0.005}, {"l_right_2", 0.003}, {"l_right_3", 0.004}});
  for (const char* name : {"left_3", "right_3"}) m.joints[static_cast<std::size_t>(m.joint_index(name))].upper = 0.0;
  return m;
}

// The pool text; `stops` is the grasp's stops line (empty: none).
inline std::string stop_pinch_pool(const std::string& stops = "    stops: {left_3: upper, right_3: upper}\n") {
  return "format: eigenhand-pool/1\n"
         "design: gripper2f\n"
         "grasps:\n"
         "  - id: pinch\n"
         "    object: block\n"
         "    joints: {left_1: 0.0, left_2: 0.0, left_3: 0.0, right_1: 0.0, right_2: 0.0, right_3: 0.0}\n" +
         stops +
         "    object_origin: [0.0, 0.1, 0.0]\n"
         "    contacts:\n"
         "      - {link: left_3, position: [0.006, 0.02, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.5, model: pcwf}\n"
         "      - {link: right_3, position: [-0.006, 0.02, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.5, model: pcwf}\n";
}

}  // namespace eigenhand::test
