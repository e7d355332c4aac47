// Physical ranges of the quantities a design or a spec gives (docs/ranges.md
// lists them all). Beyond these no hand this toolkit models operates, and the
// per-grasp QPs lose their accuracy (a stiffness of 1e300 N m/rad overflowed
// the joint torques), so loaders refuse values outside them.
#pragma once

namespace eigenhand::model {

constexpr double kMaxForce = 1e4;          // N: tendon and actuator tensions, grasp force
constexpr double kMaxObjectMass = 1e3;     // kg: a grasped object's mass (pool key object_mass)
constexpr double kMaxStiffness = 1e6;      // N m/rad (N/m for a prismatic joint): joint springs
constexpr double kMaxLengthScale = 10.0;   // m: the torque scale rho
constexpr double kMaxStableTolerance = 1;  // relative to the total normal force

}  // namespace eigenhand::model
