// A grasp's "transpose" (thesis §6.4.2): the same grasp with the hand turned
// 180 degrees about the wrist roll axis (the base y axis), so that the left
// and right fingers swap roles. For a design whose links and joints come in
// mirror pairs left_X / right_X (such as designs/gripper2f):
//   * joint values left_i <-> right_i;
//   * a contact on left_X becomes one on right_X (and vice versa), its
//     position and normal, in the link frame, mapped (x, y, z) -> (-x, y, -z);
//   * palm (root link) contacts and object_origin, in the base frame, mapped
//     the same way;
//   * the id gets the suffix "-T" (an id already ending in "-T" loses it, so
//     that the transpose of a transpose is the original, ids included).
// The map is exact in floating point. Contact order is kept.
#pragma once

#include <vector>

#include "lib/model/hand_model.hpp"
#include "lib/pool/pool.hpp"

namespace eigenhand::pool {

struct TransposeMap {
  std::vector<int> link;  // link index -> its mirror (the root maps to itself)
  std::vector<int> dof;   // dof index -> its mirror
};

// Checks that every non-root link and every joint is named left_X or right_X
// with its counterpart present, that paired joints have equal limits, and
// that the kinematics is mirror-symmetric (the mirrored posture puts every
// link where the 180-degree turn about base y puts its mirror, to 1e-9).
// Throws std::invalid_argument naming what is wrong.
TransposeMap transpose_map(const model::HandModel& m);

Grasp transpose_grasp(const TransposeMap& map, const Grasp& g);
Grasp transpose_grasp(const model::HandModel& m, const Grasp& g);

// The id a grasp's transpose gets.
std::string transposed_id(const std::string& id);

}  // namespace eigenhand::pool
