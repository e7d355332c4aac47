#include "lib/planner/contact_energy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace eigenhand::planner {

double contact_delta(const Eigen::Vector3d& o, const Eigen::Vector3d& n, double gamma) {
  const double d = o.norm();
  if (!(d > 0)) return 0.0;
  return d / gamma + (1.0 - n.dot(o) / d);
}

double contact_delta_lower_bound(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const Eigen::Vector3d& lo,
                                 const Eigen::Vector3d& hi, double gamma, double distance_at_least) {
  const Eigen::Vector3d c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
  const double b = std::max((p - p.cwiseMax(lo).cwiseMin(hi)).norm(), distance_at_least);
  if (!(b > 0)) return 0.0;
  const double m = n.dot(c - p) + n.cwiseAbs().dot(h);
  const double r = ((p - c).cwiseAbs() + h).norm();
  const double cos_max = m <= 0 ? m / r : std::min(1.0, m / b);
  const double bound = b / gamma + (1.0 - cos_max);
  return bound - 1e-9 * (1.0 + std::abs(bound));
}

SlabBound::SlabBound(const Eigen::MatrixX3d& vertices) {
  const double f = 1.0 / std::sqrt(2.0), b = 1.0 / std::sqrt(3.0);
  u_ << f, f, 0, f, -f, 0, f, 0, f, f, 0, -f, 0, f, f, 0, f, -f,  //
      b, b, b, b, b, -b, b, -b, b, -b, b, b;
  if (vertices.rows() == 0) return;
  const Eigen::MatrixXd s = vertices * u_.transpose();  // rows: vertices, columns: u.v
  lo_ = s.colwise().minCoeff().transpose();
  hi_ = s.colwise().maxCoeff().transpose();
}

double SlabBound::distance(const Eigen::Vector3d& p) const {
  const Eigen::Matrix<double, kDirections, 1> s = u_ * p;
  return std::max({0.0, (s - hi_).maxCoeff(), (lo_ - s).maxCoeff()});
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
