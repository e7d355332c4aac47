// Reads the outcome `eigenhand simulate --json` writes: the final posture,
// contacts (link frames) and stops become a pool grasp that the analysis can
// solve again, with the object's pose and mesh file. The file records no
// friction or contact model: they are given (the closing's defaults are
// friction 0.5, torsion 0.001 m, the design's model).
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "lib/model/hand_model.hpp"
#include "lib/pool/pool.hpp"

namespace eigenhand::render {

struct SimulatedGrasp {
  pool::Grasp grasp;  // id "simulate", object_origin = the object pose's origin
  Eigen::Isometry3d object_pose = Eigen::Isometry3d::Identity();
  std::string object_mesh;  // as the file names it (relative to where simulate ran)
  std::string outcome;      // the closing's status
  std::optional<double> epsilon;
};

struct SimulatedContactDefaults {
  double friction = 0.5;
  std::optional<model::ContactModel> model;  // unset: the design's
  double torsion = 0.001;
};

// Throws io::InputError(path, line, "field: reason") for a file that is not
// such an outcome or names joints or links `model` does not have.
SimulatedGrasp read_simulate_json(const std::string& path, const model::HandModel& model,
                                  const SimulatedContactDefaults& defaults = {});

}  // namespace eigenhand::render
