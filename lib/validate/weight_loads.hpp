// The object's weight in the quasistatic analysis of `eigenhand validate`
// (the counterpart of its MuJoCo rollouts, thesis Table 6.1): the closing's
// final QP is solved again with the weight at the centre of mass along each
// of the rollout's six gravity directions, at 1, 2 and 4 times the weight,
// and the lift's load capacity (how many times its weight a stable grasp
// carries along +z) is found to 1%. Shared by `validate --table` and
// `bench validate`, so that the benchmark times exactly what the table does.
#pragma once

#include <Eigen/Core>
#include <array>

#include "lib/sim/closing.hpp"

namespace eigenhand::validate {

// The six gravity directions of the rollout (+x, -x, +y, -y, +z, -z of the
// hand's frame), in its order; +z (index kLiftDirection) is the lift.
Eigen::Vector3d gravity_direction(int k);
const char* gravity_direction_label(int k);  // "+x", "-x", ..., "-z"
constexpr int kLiftDirection = 4;

// Multiples of the weight in ClosingSettings::loads, factor-major (load k of
// factor f is loads[6 f + k]).
constexpr std::array<double, 3> kLoadFactors = {1.0, 2.0, 4.0};
// Largest lift capacity looked for, in weights.
constexpr double kCapacityLimit = 1024.0;

// Sets closing.loads, capacity_loads, capacity_limit and capacity_tolerance
// for an object of this weight (N) with its centre of mass at `centroid`
// (object frame).
void set_weight_loads(double weight, const Eigen::Vector3d& centroid, sim::ClosingSettings& closing);

}  // namespace eigenhand::validate
