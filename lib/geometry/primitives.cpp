#include "lib/geometry/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace eigenhand::geometry {

Mesh box_mesh(const Eigen::Vector3d &size) {
  Eigen::MatrixX3d v(8, 3);
  for (int i = 0; i < 8; ++i)
    v.row(i) << ((i & 1) ? 0.5 : -0.5) * size.x(), ((i & 2) ? 0.5 : -0.5) * size.y(), ((i & 4) ? 0.5 : -0.5) * size.z();
  Eigen::MatrixX3i t(12, 3);
  // Two triangles per face, counter-clockwise seen from outside.
  t << 0, 2, 1, 1, 2, 3,  // z-
      4, 5, 6, 5, 7, 6,   // z+
      0, 1, 4, 1, 5, 4,   // y-
      2, 6, 3, 3, 6, 7,   // y+
      0, 4, 2, 2, 4, 6,   // x-
      1, 3, 5, 3, 7, 5;   // x+
  return make_mesh(std::move(v), std::move(t));
}

Mesh cylinder_mesh(double radius, double length, int sides) {
  const int n = std::max(sides, 3);
  Eigen::MatrixX3d v(2 * n + 2, 3);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    v.row(i) << radius * std::cos(a), radius * std::sin(a), -0.5 * length;
    v.row(n + i) << radius * std::cos(a), radius * std::sin(a), 0.5 * length;
  }
  v.row(2 * n) << 0, 0, -0.5 * length;
  v.row(2 * n + 1) << 0, 0, 0.5 * length;
  Eigen::MatrixX3i t(4 * n, 3);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    t.row(4 * i) << i, j, n + j;
    t.row(4 * i + 1) << i, n + j, n + i;
    t.row(4 * i + 2) << 2 * n, j, i;              // bottom cap, seen from below
    t.row(4 * i + 3) << 2 * n + 1, n + i, n + j;  // top cap
  }
  return make_mesh(std::move(v), std::move(t));
}

Mesh sphere_mesh(double radius, int subdivisions) {
  const double p = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> v = {{-1, p, 0},  {1, p, 0},  {-1, -p, 0}, {1, -p, 0}, {0, -1, p},  {0, 1, p},
                                    {0, -1, -p}, {0, 1, -p}, {p, 0, -1},  {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  std::vector<Eigen::Vector3i> f = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                                    {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (auto &x : v) x.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<Eigen::Vector3i> g;
    for (const auto &t : f) {
      const int a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
      g.insert(g.end(), {{t[0], a, c}, {t[1], b, a}, {t[2], c, b}, {a, b, c}});
    }
    f.swap(g);
  }
  Eigen::MatrixX3d V(static_cast<Eigen::Index>(v.size()), 3);
  for (std::size_t i = 0; i < v.size(); ++i) V.row(static_cast<Eigen::Index>(i)) = radius * v[i].transpose();
  Eigen::MatrixX3i T(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t i = 0; i < f.size(); ++i) T.row(static_cast<Eigen::Index>(i)) = f[i].transpose();
  return make_mesh(std::move(V), std::move(T));
}

void append_mesh(Mesh &into, const Mesh &part, const Eigen::Isometry3d &pose) {
  const Eigen::Index nv = into.vertices.rows(), nt = into.triangles.rows();
  Eigen::MatrixX3d v(nv + part.vertices.rows(), 3);
  Eigen::MatrixX3i t(nt + part.triangles.rows(), 3);
  v.topRows(nv) = into.vertices;
  t.topRows(nt) = into.triangles;
  for (Eigen::Index i = 0; i < part.vertices.rows(); ++i)
    v.row(nv + i) = (pose * Eigen::Vector3d(part.vertices.row(i).transpose())).transpose();
  t.bottomRows(part.triangles.rows()) = part.triangles.array() + static_cast<int>(nv);
  into.vertices = std::move(v);
  into.triangles = std::move(t);
  compute_vertex_normals(into);
}

}  // namespace eigenhand::geometry
