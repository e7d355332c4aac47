#include "lib/model/tendon.hpp"

#include "lib/model/kinematics.hpp"

namespace eigenhand::model {

Eigen::VectorXd tendon_lengths(const ResolvedActuation& act, const std::vector<Eigen::Isometry3d>& poses,
                               const Eigen::VectorXd& q) {
  Eigen::VectorXd L = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(act.routes.size()));
  for (std::size_t t = 0; t < act.routes.size(); ++t) {
    const auto& r = act.routes[t];
    for (std::size_t k = 0; k + 1 < r.points.size(); ++k) {
      const Eigen::Vector3d a = poses[static_cast<std::size_t>(r.links[k])] * r.points[k];
      const Eigen::Vector3d b = poses[static_cast<std::size_t>(r.links[k + 1])] * r.points[k + 1];
      L[static_cast<Eigen::Index>(t)] += (b - a).norm();
    }
    for (const auto& p : r.pulleys) L[static_cast<Eigen::Index>(t)] += p.constant - p.radius * q[p.dof];
  }
  return L;
}

bool tendon_jacobian(const HandModel& m, const ResolvedActuation& act, const std::vector<Eigen::Isometry3d>& poses,
                     Eigen::MatrixXd& Jd) {
  const int n = m.dofs();
  Jd.setZero(act.actuators, n);
  Eigen::MatrixXd Ja(3, n), Jb(3, n), Jw(3, n);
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
      point_jacobian(m, poses, r.links[k], a, Ja, Jw);
      point_jacobian(m, poses, r.links[k + 1], b, Jb, Jw);
      // dL/dq of this segment = u' (Jb - Ja); J_d = -ratio * dL/dq.
      Jd.row(r.actuator) -= r.ratio * (u.transpose() * (Jb - Ja));
    }
  }
  return ok;
}

}  // namespace eigenhand::model
