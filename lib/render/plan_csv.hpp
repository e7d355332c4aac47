// Reads one row of the CSV `eigenhand plan --csv` writes (run, seed, rank,
// quality, the palm pose x, y, z, rx, ry, rz in the object's frame with a
// rotation vector in rad, the amplitudes, status, contacts, epsilon,
// form_closed, q_JOINT per dof, contact_links): the posture where the
// closing ended and the object placed in the hand's base frame (the palm
// pose inverted). The CSV records no contact points: the grasp has none.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "lib/model/hand_model.hpp"
#include "lib/pool/pool.hpp"

namespace eigenhand::render {

struct PlannedGrasp {
  pool::Grasp grasp;  // id "run R rank K", no contacts
  Eigen::Isometry3d object_pose = Eigen::Isometry3d::Identity();  // the object in the base frame
  std::string status;
  std::optional<double> epsilon, quality;
};

// Data row `row` (0 = the first after the header). Throws io::InputError(path, line, "field: reason").
PlannedGrasp read_plan_csv(const std::string& path, const model::HandModel& model, int row);

}  // namespace eigenhand::render
