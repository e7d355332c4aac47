#include "lib/io/pose_text.hpp"

#include "lib/io/number_format.hpp"

namespace eigenhand::io {

std::string pose_text(const Eigen::Isometry3d& pose) {
  Eigen::Quaterniond q(pose.linear());
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d p = pose.translation();
  std::string s;
  for (const double v : {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()}) s += (s.empty() ? "" : ",") + format_round_trip(v);
  return s;
}

}  // namespace eigenhand::io
