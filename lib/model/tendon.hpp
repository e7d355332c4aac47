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

// The same, with the routing points' translational Jacobians (3 x dofs) from
// point_jac(link, world_point, end), end 0 for a segment's first point and 1
// for its second (a caller without a cache keeps one buffer per end; both
// references must stay valid through the segment). tendon_jacobian is this
// with point_jacobian (lib/model/kinematics.hpp); a caller that caches
// points gets the same bits.
template <class PointJacobian>
bool tendon_jacobian_from(const HandModel& m, const ResolvedActuation& act, const std::vector<Eigen::Isometry3d>& poses,
                          PointJacobian&& point_jac, Eigen::MatrixXd& Jd) {
  Jd.setZero(act.actuators, m.dofs());
  bool ok = true;
  for (const auto& r : act.routes) {
    // Pulleys: dL/dq_j = -radius, so J_d gains +ratio * radius.
    for (const auto& p : r.pulleys) Jd(r.actuator, p.dof) += r.ratio * p.radius;
    for (std::size_t k = 0; k + 1 < r.points.size(); ++k) {
      if (r.links[k] == r.links[k + 1]) continue;  // both ends on one link: constant length
      const Eigen::Vector3d a = poses[static_cast<std::size_t>(r.links[k])] * r.points[k];
      const Eigen::Vector3d b = poses[static_cast<std::size_t>(r.links[k + 1])] * r.points[k + 1];
      const double len = (b - a).norm();
      if (!(len > 1e-12)) {
        ok = false;
        continue;
      }
      const Eigen::Vector3d u = (b - a) / len;
      const Eigen::MatrixXd& Ja = point_jac(r.links[k], a, 0);
      const Eigen::MatrixXd& Jb = point_jac(r.links[k + 1], b, 1);
      // dL/dq of this segment = u' (Jb - Ja); J_d = -ratio * dL/dq.
      Jd.row(r.actuator) -= r.ratio * (u.transpose() * (Jb - Ja));
    }
  }
  return ok;
}

}  // namespace eigenhand::model
