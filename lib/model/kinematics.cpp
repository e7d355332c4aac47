#include "lib/model/kinematics.hpp"

namespace eigenhand::model {

void forward_kinematics(const HandModel& m, const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& poses) {
  poses.resize(m.links.size());
  poses[0] = Eigen::Isometry3d::Identity();
  // Joints are stored parents first, so one pass suffices.
  for (const Joint& j : m.joints) {
    Eigen::Isometry3d t = poses[static_cast<std::size_t>(j.parent_link)] * j.origin;
    if (j.type == JointType::revolute) t.rotate(Eigen::AngleAxisd(j.position(q), j.axis));
    else if (j.type == JointType::prismatic) t.translate(j.position(q) * j.axis);
    poses[static_cast<std::size_t>(j.child_link)] = t;
  }
}

void point_jacobian(const HandModel& m, const std::vector<Eigen::Isometry3d>& poses, int link, const Eigen::Vector3d& p,
                    Eigen::Ref<Eigen::MatrixXd> Jv, Eigen::Ref<Eigen::MatrixXd> Jw) {
  Jv.setZero();
  Jw.setZero();
  for (int l = link; l > 0;) {
    const Joint& j = m.joints[static_cast<std::size_t>(m.links[static_cast<std::size_t>(l)].parent_joint)];
    // A mimic joint has no column of its own: its motion is multiplier
    // times the master's velocity, so it adds multiplier times its column
    // to the master's (a master and its mimic may share a chain).
    if (const int d = j.driving_dof(); d >= 0) {
      const Eigen::Isometry3d& t = poses[static_cast<std::size_t>(j.child_link)];
      const Eigen::Vector3d a = j.dof_factor() * (t.linear() * j.axis);
      if (j.type == JointType::revolute) {
        Jv.col(d) += a.cross(p - t.translation());
        Jw.col(d) += a;
      } else {
        Jv.col(d) += a;
      }
    }
    l = j.parent_link;
  }
}

}  // namespace eigenhand::model
