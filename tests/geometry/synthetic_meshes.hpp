// Synthetic meshes with known curvature for the geometry tests and the
// benchmark: every vertex lies exactly on the smooth surface, triangles wound
// counter-clockwise seen from outside.
#pragma once

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "lib/geometry/mesh.hpp"

namespace eigenhand::test {

using TriangleList = std::vector<std::array<int, 3>>;

inline geometry::Mesh mesh_of(const std::vector<Eigen::Vector3d>& v, const TriangleList& t) {
  Eigen::MatrixX3d V(static_cast<Eigen::Index>(v.size()), 3);
  Eigen::MatrixX3i T(static_cast<Eigen::Index>(t.size()), 3);
  for (std::size_t i = 0; i < v.size(); ++i) V.row(static_cast<Eigen::Index>(i)) = v[i].transpose();
  for (std::size_t i = 0; i < t.size(); ++i) T.row(static_cast<Eigen::Index>(i)) << t[i][0], t[i][1], t[i][2];
  return geometry::make_mesh(std::move(V), std::move(T));
}

// Unit icosphere: the icosahedron with each triangle split in four `level`
// times, new vertices pushed onto the sphere. 10 * 4^level + 2 vertices,
// 20 * 4^level triangles (level 5: 10242 and 20480).
inline std::pair<std::vector<Eigen::Vector3d>, TriangleList> unit_icosphere(int level) {
  const double p = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> v = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0}, {0, -1, p}, {0, 1, p},
                                    {0, -1, -p}, {0, 1, -p}, {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
  for (auto& x : v) x.normalize();
  TriangleList t = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                    {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[static_cast<std::size_t>(a)] + v[static_cast<std::size_t>(b)]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    TriangleList next;
    for (const auto& [a, b, c] : t) {
      const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.insert(next.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    t = std::move(next);
  }
  return {v, t};
}

// Ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 as a scaled icosphere (a sphere of radius r: a = b = c = r).
inline geometry::Mesh ellipsoid_mesh(double a, double b, double c, int level) {
  auto [v, t] = unit_icosphere(level);
  for (auto& x : v) x = Eigen::Vector3d(a * x.x(), b * x.y(), c * x.z());
  return mesh_of(v, t);
}

// Latitude-longitude sphere: `rings` rings between the poles, `segments` around.
inline geometry::Mesh latlong_sphere(double r, int rings, int segments) {
  std::vector<Eigen::Vector3d> v = {{0, 0, r}};
  for (int i = 1; i < rings + 1; ++i) {
    const double th = std::numbers::pi * i / (rings + 1);
    for (int j = 0; j < segments; ++j) {
      const double ph = 2 * std::numbers::pi * j / segments;
      v.emplace_back(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th));
    }
  }
  v.emplace_back(0, 0, -r);
  const int south = static_cast<int>(v.size()) - 1;
  auto at = [&](int ring, int j) { return 1 + ring * segments + (j % segments); };
  TriangleList t;
  for (int j = 0; j < segments; ++j) {
    t.push_back({0, at(0, j), at(0, j + 1)});
    t.push_back({south, at(rings - 1, j + 1), at(rings - 1, j)});
  }
  for (int i = 0; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      t.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      t.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return mesh_of(v, t);
}

// Open cylinder of radius r about the z axis, z in [0, height].
inline geometry::Mesh cylinder_mesh(double r, double height, int segments, int layers) {
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i <= layers; ++i)
    for (int j = 0; j < segments; ++j) {
      const double ph = 2 * std::numbers::pi * j / segments;
      v.emplace_back(r * std::cos(ph), r * std::sin(ph), height * i / layers);
    }
  auto at = [&](int i, int j) { return i * segments + (j % segments); };
  TriangleList t;
  for (int i = 0; i < layers; ++i)
    for (int j = 0; j < segments; ++j) {
      t.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      t.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  return mesh_of(v, t);
}

// Adds independent N(0, sigma^2) noise to every vertex coordinate and recomputes the normals.
inline void add_noise(geometry::Mesh& m, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (int i = 0; i < m.vertex_count(); ++i)
    for (int j = 0; j < 3; ++j) m.vertices(i, j) += noise(rng);
  geometry::compute_vertex_normals(m);
}

// Exact principal curvatures (convex positive, k1 >= k2) and directions of the
// ellipsoid at a point p on it: the shape operator P Hess(F) P / |grad F| of
// F = x^2/a^2 + y^2/b^2 + z^2/c^2 restricted to the tangent plane.
struct ExactCurvature {
  double k1, k2;
  Eigen::Vector3d d1, d2, normal;
};
inline ExactCurvature ellipsoid_curvature(double a, double b, double c, const Eigen::Vector3d& p) {
  const Eigen::Vector3d inv(1 / (a * a), 1 / (b * b), 1 / (c * c));
  const Eigen::Vector3d g = 2 * p.cwiseProduct(inv);
  const Eigen::Vector3d n = g.normalized();
  const Eigen::Matrix3d proj = Eigen::Matrix3d::Identity() - n * n.transpose();
  const Eigen::Matrix3d s = proj * Eigen::Matrix3d(2 * inv.asDiagonal()) * proj / g.norm();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(s);
  // One eigenvector is n (eigenvalue 0); the other two are tangent.
  std::vector<int> tangent;
  for (int i = 0; i < 3; ++i)
    if (std::abs(es.eigenvectors().col(i).dot(n)) < 0.5) tangent.push_back(i);
  const int i1 = es.eigenvalues()[tangent[0]] >= es.eigenvalues()[tangent[1]] ? tangent[0] : tangent[1];
  const int i2 = i1 == tangent[0] ? tangent[1] : tangent[0];
  return {es.eigenvalues()[i1], es.eigenvalues()[i2], es.eigenvectors().col(i1), es.eigenvectors().col(i2), n};
}

// A point of the ellipsoid from a direction u: (a ux, b uy, c uz) / |u|.
inline Eigen::Vector3d ellipsoid_point(double a, double b, double c, Eigen::Vector3d u) {
  u.normalize();
  return {a * u.x(), b * u.y(), c * u.z()};
}

}  // namespace eigenhand::test
