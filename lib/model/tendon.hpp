// Tendons as routing points fixed in link frames (seed §6.2.2, Figure 6.1):
// length = sum of straight segments; tension delta gives joint torques
// tau = -(dL/dq)' delta, so the tendon Jacobian is J_d = -dL/dq.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "lib/model/hand_model.hpp"

namespace eigenhand::model {

// Length of each route (tendon) at the given link poses.
Eigen::VectorXd tendon_lengths(const ResolvedActuation& act, const std::vector<Eigen::Isometry3d>& poses);

// J_d (actuators x dofs): row a = -sum over tendons t of actuator a of
// ratio_t * dL_t/dq. Returns false if a segment has zero length (its
// direction, and so the torque, is undefined); Jd is then left unspecified.
bool tendon_jacobian(const HandModel& m, const ResolvedActuation& act, const std::vector<Eigen::Isometry3d>& poses,
                     Eigen::MatrixXd& Jd);

}  // namespace eigenhand::model
