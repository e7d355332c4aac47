// `eigenhand simulate` as a library call: one grasp execution (thesis
// Algorithm 2) of a design on an object, from a given object pose or from
// one of the candidate starts (lib/sim/candidates.hpp numbers them).
#pragma once

#include <Eigen/Geometry>
#include <vector>
#include <string>

#include "lib/geometry/mesh.hpp"
#include "lib/model/hand_model.hpp"
#include "lib/sim/candidates.hpp"
#include "lib/sim/object_mesh.hpp"

namespace eigenhand::sim {

struct SimulateRequest {
  std::string object_file;  // the object mesh
  ObjectMeshOptions object;
  ClosingSettings closing;
  // Candidate start K (0-based) of `count` starts; -1: the object at `pose`.
  int candidate = -1;
  int count = 400;
  // The object's pose in the hand's base frame without a candidate: x y z
  // (m) and roll pitch yaw (rad, about the fixed x, y, z axes); each empty
  // for zero. A position with a candidate is refused.
  std::vector<double> position, rpy;
  bool trace = false;  // keep every accepted posture (ClosingResult::trace)
};

// The object pose of x y z and roll pitch yaw about the fixed x, y, z axes
// (R = Rz Ry Rx; either may be empty: zero translation, no rotation).
Eigen::Isometry3d pose_from_xyz_rpy(const std::vector<double>& xyz, const std::vector<double>& rpy);

// Loads the object and closes the design (at its parameter values) on it.
// Throws io::InputError for an object mesh that cannot be read or is
// refused (load_object_mesh), std::invalid_argument for settings that contradict each other (a
// candidate and a pose, a candidate past the count, invalid closing
// settings); physics outcomes are statuses of the returned closing.
CandidateResult run_simulate(const model::HandModel& m, const SimulateRequest& r);

}  // namespace eigenhand::sim
