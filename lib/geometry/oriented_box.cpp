#include "lib/geometry/oriented_box.hpp"

#include <array>
#include <cmath>

namespace eigenhand::geometry {

OrientedBox transformed(const OrientedBox& box, const Eigen::Isometry3d& t) {
  OrientedBox b = box;
  b.centre = t * box.centre;
  b.axes = t.linear() * box.axes;
  return b;
}

std::optional<OrientedBox> box_of(const Mesh& mesh) {
  if (mesh.vertex_count() != 8 || mesh.triangle_count() != 12) return std::nullopt;
  const Eigen::MatrixX3d& v = mesh.vertices;
  const Eigen::Vector3d o = v.row(0).transpose();
  double diagonal = 0;
  for (int i = 1; i < 8; ++i) diagonal = std::max(diagonal, (v.row(i).transpose() - o).norm());
  if (!(diagonal > 0) || !std::isfinite(diagonal)) return std::nullopt;
  const double tol = 1e-9 * diagonal;
  // Corner 0 and three of the others spanning mutually orthogonal edges u, w,
  // x such that every vertex is 0 + a subset of them.
  auto matches = [&](const Eigen::Vector3d& p) {
    for (int i = 0; i < 8; ++i)
      if ((v.row(i).transpose() - p).norm() <= tol) return true;
    return false;
  };
  for (int i = 1; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j)
      for (int k = j + 1; k < 8; ++k) {
        const Eigen::Vector3d u = v.row(i).transpose() - o, w = v.row(j).transpose() - o, x = v.row(k).transpose() - o;
        if (u.norm() <= tol || w.norm() <= tol || x.norm() <= tol) continue;
        if (std::abs(u.dot(w)) > tol * diagonal || std::abs(u.dot(x)) > tol * diagonal ||
            std::abs(w.dot(x)) > tol * diagonal)
          continue;
        if (!matches(o + u + w) || !matches(o + u + x) || !matches(o + w + x) || !matches(o + u + w + x)) continue;
        OrientedBox b;
        b.axes.col(0) = u.normalized();
        b.axes.col(1) = w.normalized();
        b.axes.col(2) = b.axes.col(0).cross(b.axes.col(1));
        b.half << 0.5 * u.norm(), 0.5 * w.norm(), 0.5 * x.norm();
        b.centre = o + 0.5 * (u + w + x);
        // The triangles must be the box's surface: each on one face, and each
        // face's area covered once (what FCL would see of the same mesh).
        std::array<double, 6> area{};
        for (int t = 0; t < 12; ++t) {
          std::array<Eigen::Vector3d, 3> p;
          for (int c = 0; c < 3; ++c) p[c] = b.axes.transpose() * (v.row(mesh.triangles(t, c)).transpose() - b.centre);
          int face = -1;
          for (int a = 0; a < 3 && face < 0; ++a)
            for (int s = 0; s < 2 && face < 0; ++s) {
              const double side = s ? b.half[a] : -b.half[a];
              if (std::abs(p[0][a] - side) <= tol && std::abs(p[1][a] - side) <= tol && std::abs(p[2][a] - side) <= tol)
                face = 2 * a + s;
            }
          if (face < 0) return std::nullopt;
          area[static_cast<std::size_t>(face)] += 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
        }
        for (int a = 0; a < 3; ++a) {
          const double face_area = 4.0 * b.half[(a + 1) % 3] * b.half[(a + 2) % 3];
          for (int s = 0; s < 2; ++s)
            if (std::abs(area[static_cast<std::size_t>(2 * a + s)] - face_area) > 1e-9 * diagonal * diagonal) return std::nullopt;
        }
        return b;
      }
  return std::nullopt;
}

bool overlaps(const OrientedBox& box, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  // In the box's frame: the box is [-h, h], the triangle v0 v1 v2.
  const Eigen::Matrix3d rt = box.axes.transpose();
  const Eigen::Vector3d v0 = rt * (a - box.centre), v1 = rt * (b - box.centre), v2 = rt * (c - box.centre);
  const Eigen::Vector3d& h = box.half;
  // The box's face normals.
  for (int k = 0; k < 3; ++k) {
    if (std::min({v0[k], v1[k], v2[k]}) > h[k] || std::max({v0[k], v1[k], v2[k]}) < -h[k]) return false;
  }
  const std::array<Eigen::Vector3d, 3> f = {v1 - v0, v2 - v1, v0 - v2};
  // The triangle's normal (none for a degenerate triangle: the other axes
  // then suffice, as for a segment or a point).
  const Eigen::Vector3d n = f[0].cross(f[1]);
  if (std::abs(n.dot(v0)) > h.dot(n.cwiseAbs())) return false;
  // Box axis x triangle edge.
  for (int k = 0; k < 3; ++k)
    for (const Eigen::Vector3d& e : f) {
      const Eigen::Vector3d axis = Eigen::Vector3d::Unit(k).cross(e);
      const double p0 = axis.dot(v0), p1 = axis.dot(v1), p2 = axis.dot(v2);
      const double r = h.dot(axis.cwiseAbs());
      if (std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r) return false;
    }
  return true;
}

bool overlaps(const OrientedBox& x, const OrientedBox& y) {
  // y's axes and centre in x's frame.
  const Eigen::Matrix3d r = x.axes.transpose() * y.axes;
  const Eigen::Vector3d t = x.axes.transpose() * (y.centre - x.centre);
  // A small term against parallel edges, whose cross products vanish.
  const Eigen::Matrix3d ar = r.cwiseAbs().array() + 1e-12;
  const Eigen::Vector3d& hx = x.half;
  const Eigen::Vector3d& hy = y.half;
  for (int i = 0; i < 3; ++i)
    if (std::abs(t[i]) > hx[i] + ar.row(i).dot(hy)) return false;
  for (int j = 0; j < 3; ++j)
    if (std::abs(t.dot(r.col(j))) > ar.col(j).dot(hx) + hy[j]) return false;
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double d = std::abs(t[i2] * r(i1, j) - t[i1] * r(i2, j));
      const double rx = hx[i1] * ar(i2, j) + hx[i2] * ar(i1, j);
      const double ry = hy[j1] * ar(i, j2) + hy[j2] * ar(i, j1);
      if (d > rx + ry) return false;
    }
  }
  return true;
}

bool may_overlap(const OrientedBox& box, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::Vector3d c = 0.5 * (lo + hi), e = 0.5 * (hi - lo);
  const Eigen::Vector3d d = c - box.centre;
  const Eigen::Matrix3d ar = box.axes.cwiseAbs();
  // The axis-aligned box's axes: the box's extent along them is |axes| h.
  if (((d.cwiseAbs() - e - ar * box.half).array() > 0).any()) return false;
  // The box's axes: the axis-aligned box's extent along them is |axes|^T e.
  const Eigen::Vector3d t = box.axes.transpose() * d;
  return !((t.cwiseAbs() - box.half - ar.transpose() * e).array() > 0).any();
}

}  // namespace eigenhand::geometry
