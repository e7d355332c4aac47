// Seeded random grasps for benchmarks and solver-agreement tests: random
// postures within the joint limits and contacts on chosen links, with the
// normal tilted at random about a nominal direction. Deterministic for a seed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lib/pool/pool.hpp"

namespace eigenhand::testdata {
using pool::Grasp;


struct RandomContactSite {
  std::string link;
  Eigen::Vector3d point_min, point_max;  // box in the link frame from which points are drawn
  Eigen::Vector3d normal;                // nominal unit normal in the link frame
};

struct RandomGraspSpec {
  std::vector<RandomContactSite> sites;  // one contact is drawn per site
  model::ContactModel contact_model = model::ContactModel::soft;
  double friction_min = 0.3, friction_max = 1.0;
  double torsion = 0.002;
  double max_tilt = 0.3;               // rad, tilt of the normal about its nominal direction
  double q_min = -0.2, q_max = 1.0;    // posture range, intersected with the joint limits
  Eigen::Vector3d origin_min = Eigen::Vector3d(-0.01, 0.06, -0.005), origin_max = Eigen::Vector3d(0.01, 0.1, 0.005);
};

std::vector<Grasp> random_grasps(const model::HandModel& m, const RandomGraspSpec& spec, int count, std::uint64_t seed);

// Sites for gripper2f: inner faces of links `first` and `second` (1..3) of
// both fingers (4 contacts), normals toward the object.
RandomGraspSpec gripper2f_four_contact_spec(model::ContactModel contact_model, int first = 1, int second = 2);

}  // namespace eigenhand::testdata
