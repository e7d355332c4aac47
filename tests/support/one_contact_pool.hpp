// A gripper2f pool text with one pinch grasp: a left distal contact whose
// model keys the caller supplies (indented 8 spaces), and a fixed soft right
// one. Tests of pool contact syntax build their inputs from it.
#pragma once

#include <string>

namespace eigenhand::test {

inline std::string one_contact_pool(const std::string& left_contact_tail) {
  return "format: eigenhand-pool/1\n"
         "design: gripper2f\n"
         "grasps:\n"
         "  - id: pinch\n"
         "    object: ball\n"
         "    joints: {left_1: 0.3, left_2: 0.2, left_3: 0.1, right_1: 0.3, right_2: 0.2, right_3: 0.1}\n"
         "    object_origin: [0.0, 0.09, 0.0]\n"
         "    contacts:\n"
         "      - link: left_3\n"
         "        position: [0.006, 0.02, 0.0]\n"
         "        normal: [1.0, 0.0, 0.0]\n"
         "        friction: 0.8\n" +
         left_contact_tail +
         "      - {link: right_3, position: [-0.006, 0.02, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.5, model: soft, "
         "torsion: 0.002}\n";
}

}  // namespace eigenhand::test
