#include "lib/render/svg_view.hpp"

#include <Eigen/Geometry>

namespace eigenhand::render {

const char* to_string(View v) {
  switch (v) {
    case View::front: return "front";
    case View::side: return "side";
    case View::top: return "top";
    case View::iso: return "isometric";
  }
  return "?";
}

Eigen::Matrix3d view_rotation(View v) {
  Eigen::Vector3d right, up;
  switch (v) {
    case View::front: right = Eigen::Vector3d::UnitX(), up = Eigen::Vector3d::UnitY(); break;
    case View::side: right = -Eigen::Vector3d::UnitZ(), up = Eigen::Vector3d::UnitY(); break;
    case View::top: right = Eigen::Vector3d::UnitX(), up = -Eigen::Vector3d::UnitZ(); break;
    case View::iso: {
      const Eigen::Vector3d towards = Eigen::Vector3d::Ones().normalized();
      up = (Eigen::Vector3d::UnitY() - towards.y() * towards).normalized();
      right = up.cross(towards);
      break;
    }
  }
  Eigen::Matrix3d R;
  R.row(0) = right.transpose();
  R.row(1) = up.transpose();
  R.row(2) = right.cross(up).transpose();
  return R;
}

Projected project(View view, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = view_rotation(view) * p;
  return {q.x(), q.y(), q.z()};
}

}  // namespace eigenhand::render
