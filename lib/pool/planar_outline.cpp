#include "lib/pool/planar_outline.hpp"

#include <algorithm>
#include <cmath>

namespace eigenhand::pool {

namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

Polygon2 convex_hull(Polygon2 p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return {};
  Polygon2 h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {  // lower hull
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {  // upper hull
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);  // the last point is the first
  if (h.size() < 3) return {};
  return h;
}

Polygon2 section_outline(const geometry::Mesh& mesh) {
  Polygon2 pts;
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i)
    if (mesh.vertices(i, 2) == 0.0) pts.emplace_back(mesh.vertices(i, 0), mesh.vertices(i, 1));
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    for (int e = 0; e < 3; ++e) {
      const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, e)).transpose();
      const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, (e + 1) % 3)).transpose();
      if (!((a.z() < 0 && b.z() > 0) || (a.z() > 0 && b.z() < 0))) continue;
      const double s = (0.0 - a.z()) / (b.z() - a.z());
      pts.emplace_back(a.x() + s * (b.x() - a.x()), a.y() + s * (b.y() - a.y()));
    }
  return convex_hull(std::move(pts));
}

}  // namespace eigenhand::pool
