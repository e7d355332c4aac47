// What `eigenhand simulate` wrote about one closing, read back: --json (the outcome, the
// object's pose, the final posture and contacts with their normal forces) and --trace (the
// posture at each step of the actuation ramp), in the terms of a design.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "lib/model/hand_model.hpp"
#include "lib/pool/pool.hpp"

namespace eigenhand::render {

struct ClosingStep {
  double actuation = 0.0;  // the ramp's fraction s (0 open, 1 full force)
  Eigen::VectorXd q;       // posture, the model's dof order
};

struct ClosingRecord {
  std::string object;   // the object mesh's path as simulate was given it
  std::string outcome;  // simulate's outcome (stable, unbalanced, slip, no_contact, miss, ...)
  Eigen::Isometry3d object_pose = Eigen::Isometry3d::Identity();  // base frame
  Eigen::VectorXd q;                                              // final posture, dof order
  std::vector<pool::Contact> contacts;  // link frames (pool convention); friction as given to the reader
  std::vector<double> normal_forces;    // N per contact, NaN where the JSON has none
  std::vector<std::pair<std::string, double>> numbers;  // epsilon, unbalances, actuation, ...: the key carries the unit
  std::vector<ClosingStep> trace;
};

// Reads simulate's --json for `model`: every joint of the model's dofs must be named, every
// contact's link must be one of the model's. `friction` is put on every contact (the JSON
// does not hold it). Throws io::InputError (FILE: FIELD: reason, FILE:LINE for a syntax error).
ClosingRecord read_closing_json(const std::string& path, const model::HandModel& model, double friction);

// Reads simulate's --trace CSV (step,actuation,tension,contacts,JOINT...) for `model`:
// its joint columns must be the model's dofs. Throws io::InputError (FILE:LINE: field: reason).
std::vector<ClosingStep> read_closing_trace(const std::string& path, const model::HandModel& model);

}  // namespace eigenhand::render
