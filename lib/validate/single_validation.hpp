// `eigenhand validate` of one grasp as a library call: the quasistatic
// closing of the object (at a given pose, or candidate K of N), then the
// design exported to MJCF with the object where the closing starts and the
// dynamic test in MuJoCo (lib/validate/mujoco_rollout.hpp).
#pragma once

#include <string>
#include <vector>

#include "lib/model/hand_model.hpp"
#include "lib/sim/candidates.hpp"
#include "lib/sim/object_mesh.hpp"
#include "lib/validate/mjcf_export.hpp"
#include "lib/validate/mujoco_rollout.hpp"

namespace eigenhand::validate {

struct SingleValidationRequest {
  std::string object_file;
  sim::ObjectMeshOptions object;
  double density = 500.0;  // kg/m^3
  int candidate = -1;      // candidate K of `count`; -1: the object at position/rpy
  int count = 400;
  std::vector<double> position, rpy;  // x y z (m), roll pitch yaw (rad); empty: zero
  sim::ClosingSettings closing;
  MjcfSettings mjcf;          // its contacts are set from `closing`
  RolloutSettings rollout;
  bool trace = false;  // the object's displacement every 5 ms (RolloutResult::trace)
};

struct SingleValidation {
  sim::CandidateResult quasistatic;  // seconds: the closing's (the approach's too for a candidate)
  MjcfObject object;                 // mesh, density, and the pose where the closing starts
  MjcfSettings mjcf;                 // as exported
  MjcfExport exported;
  RolloutResult rollout;
};

// Throws io::InputError for a mesh that cannot be read or is refused,
// std::invalid_argument for settings that contradict each other (a
// candidate and a pose, a candidate out of range, invalid MJCF, rollout or
// closing settings).
SingleValidation run_single_validation(const model::HandModel& m, const SingleValidationRequest& r);

}  // namespace eigenhand::validate
