#include "lib/planner/contact_energy.hpp"

#include <stdexcept>

namespace eigenhand::planner {

double contact_delta(const Eigen::Vector3d& o, const Eigen::Vector3d& n, double gamma) {
  const double d = o.norm();
  if (!(d > 0)) return 0.0;
  return d / gamma + (1.0 - n.dot(o) / d);
}

ContactQuality contact_quality(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& normals,
                               const geometry::MeshQuery& object, double gamma) {
  if (points.size() != normals.size()) throw std::invalid_argument("contact_quality: one normal per point");
  if (!(gamma > 0)) throw std::invalid_argument("contact_quality: gamma must be positive");
  ContactQuality out;
  out.deltas.reserve(points.size());
  out.distances.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    Eigen::Vector3d nearest;
    const double d = object.nearest(points[i], &nearest);
    const double delta = contact_delta(nearest - points[i], normals[i], gamma);
    out.deltas.push_back(delta);
    out.distances.push_back(d);
    out.q += 1.0 - delta;
  }
  return out;
}

}  // namespace eigenhand::planner
