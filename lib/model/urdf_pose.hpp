// A URDF pose (urdfdom's urdf::Pose) as an Eigen isometry, its quaternion
// normalized. Header-only: the files that include it already read URDF
// through urdfdom.
#pragma once

#include <Eigen/Geometry>
#include <urdf_model/pose.h>

namespace eigenhand::model {

inline Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << p.position.x, p.position.y, p.position.z;
  T.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return T;
}

}  // namespace eigenhand::model
