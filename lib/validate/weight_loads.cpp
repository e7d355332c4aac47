#include "lib/validate/weight_loads.hpp"

namespace eigenhand::validate {

Eigen::Vector3d gravity_direction(int k) {
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  e[k / 2] = k % 2 ? -1 : 1;
  return e;
}

const char* gravity_direction_label(int k) {
  static const char* names[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  return k >= 0 && k < 6 ? names[k] : "?";
}

void set_weight_loads(double weight, const Eigen::Vector3d& centroid, sim::ClosingSettings& closing) {
  closing.loads.clear();
  for (const double f : kLoadFactors)
    for (int k = 0; k < 6; ++k) closing.loads.push_back(sim::ObjectLoad{f * weight * gravity_direction(k), centroid});
  // The lift's capacity to 1% (its ranking: the discrete margins above
  // saturate at 4 for light objects, where the grasps that carry most are
  // not told apart).
  closing.capacity_loads = {sim::ObjectLoad{weight * gravity_direction(kLiftDirection), centroid}};
  closing.capacity_limit = kCapacityLimit;
  closing.capacity_tolerance = 1e-2;
}

}  // namespace eigenhand::validate
