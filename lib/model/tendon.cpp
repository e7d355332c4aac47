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
  Eigen::MatrixXd J[2] = {Eigen::MatrixXd(3, n), Eigen::MatrixXd(3, n)}, Jw(3, n);
  return tendon_jacobian_from(
      m, act, poses,
      [&](int link, const Eigen::Vector3d& p, int end) -> const Eigen::MatrixXd& {
        point_jacobian(m, poses, link, p, J[end], Jw);
        return J[end];
      },
      Jd);
}

}  // namespace eigenhand::model
