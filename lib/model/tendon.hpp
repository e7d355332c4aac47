// Tendons as routing points fixed in link frames (thesis §6.2.2, Figure 6.1)
// and pulleys (constant moment arms, thesis §6.4.1): length = sum of straight
// segments - sum over pulleys of radius * q_joint; tension delta gives joint
// torques tau = -(dL/dq)' delta, so the tendon Jacobian is J_d = -dL/dq.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "lib/model/hand_model.hpp"

namespace eigenhand::model {

// Length of each route (tendon) at posture q, whose link poses are `poses`
// (forward_kinematics of q): pulleys need q itself.
Eigen::VectorXd tendon_lengths(const ResolvedActuation& act, const std::vector<Eigen::Isometry3d>& poses,
                               const Eigen::VectorXd& q);

// J_d (actuators x dofs): row a = -sum over tendons t of actuator a of
// ratio_t * dL_t/dq (a pulley adds ratio_t * radius at its dof, whatever
// the posture). Returns false if a segment has zero length (its
// direction, and so the torque, is undefined); Jd is then left unspecified.
bool tendon_jacobian(const HandModel& m, const ResolvedActuation& act, const std::vector<Eigen::Isometry3d>& poses,
                     Eigen::MatrixXd& Jd);

}  // namespace eigenhand::model
