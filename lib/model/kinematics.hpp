// Forward kinematics and point Jacobians of the hand model's tree.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "lib/model/hand_model.hpp"

namespace eigenhand::model {

// poses[l] = pose of link l in the base frame for posture q (size dofs()).
void forward_kinematics(const HandModel& m, const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& poses);

// Jacobians of a point fixed to `link`, given at p (base frame):
// Jv (3 x dofs) maps joint velocities to its linear velocity, Jw (3 x dofs)
// to the link's angular velocity. Both are overwritten.
void point_jacobian(const HandModel& m, const std::vector<Eigen::Isometry3d>& poses, int link, const Eigen::Vector3d& p,
                    Eigen::Ref<Eigen::MatrixXd> Jv, Eigen::Ref<Eigen::MatrixXd> Jw);

}  // namespace eigenhand::model
