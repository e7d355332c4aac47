// Values as JSON reports write them: a number that may be NaN or infinite,
// and a rigid pose.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <nlohmann/json.hpp>

namespace eigenhand::io {

// Finite as is, NaN or infinity as null (JSON has neither, and a reader
// should see "no value", not a parse error).
inline nlohmann::json json_number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// {"position": [x, y, z] (m), "quaternion_wxyz": [w, x, y, z]}, w >= 0 so
// that one rotation always reads the same.
inline nlohmann::ordered_json pose_json(const Eigen::Isometry3d& T) {
  Eigen::Quaterniond q(T.linear());
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d p = T.translation();
  nlohmann::ordered_json j;
  j["position"] = {p.x(), p.y(), p.z()};
  j["quaternion_wxyz"] = {q.w(), q.x(), q.y(), q.z()};
  return j;
}

}  // namespace eigenhand::io
