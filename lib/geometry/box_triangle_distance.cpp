#include "lib/geometry/box_triangle_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lib/geometry/contact_patch.hpp"

namespace eigenhand::geometry {

// The classic clamped solution (as in Ericson, Real-Time Collision
// Detection, 5.1.9): the unconstrained minimum of the quadratic in (s, t),
// s clamped, then t from s and clamped, then s again from the clamped t.
double segment_segment_closest(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                               const Eigen::Vector3d& q1, double* s_out, double* t_out) {
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kTiny = 1e-300;
  double s = 0, t = 0;
  if (a <= kTiny && e <= kTiny) {
    // two points
  } else if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;  // >= 0; 0 when parallel (then any s will do: take 0)
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  if (s_out) *s_out = s;
  if (t_out) *t_out = t;
  return (p0 + s * d1 - (q0 + t * d2)).squaredNorm();
}

BoxTriangleDistance box_triangle_distance(const OrientedBox& box, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c) {
  BoxTriangleDistance out;
  // In the box's frame the box is [-h, h].
  const Eigen::Matrix3d rt = box.axes.transpose();
  const Eigen::Vector3d& h = box.half;
  const Eigen::Vector3d v[3] = {rt * (a - box.centre), rt * (b - box.centre), rt * (c - box.centre)};
  // The common case first (a small triangle of a tessellated surface off a
  // face of the link): all three corners in the region beyond one face,
  // |x_j| <= h_j for the other axes and s x_k > h_k. That region is convex,
  // so the triangle lies in it, and there the distance to the box is
  // s x_k - h_k, linear: least at a corner.
  auto face_region = [&](const Eigen::Vector3d& p) {
    int region = -1;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(p[k]) <= h[k]) continue;
      if (region >= 0) return -1;  // beyond two faces: an edge or corner region
      region = 2 * k + (p[k] > 0 ? 1 : 0);
    }
    return region;
  };
  const int region = face_region(v[0]);
  if (region >= 0 && face_region(v[1]) == region && face_region(v[2]) == region) {
    const int k = region / 2;
    const double sign = (region & 1) ? 1.0 : -1.0;
    int pick = 0;
    for (int i = 1; i < 3; ++i)
      if (sign * v[i][k] < sign * v[pick][k]) pick = i;
    Eigen::Vector3d on_box = v[pick];
    on_box[k] = sign * h[k];
    out.distance = sign * v[pick][k] - h[k];
    out.on_box = box.centre + box.axes * on_box;
    out.on_triangle = box.centre + box.axes * v[pick];
    return out;
  }
  if (overlaps(box, a, b, c)) {
    out.overlapping = true;
    return out;
  }
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d on_box = Eigen::Vector3d::Zero(), on_tri = Eigen::Vector3d::Zero();
  auto offer = [&](double d2, const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
    if (d2 < best) best = d2, on_box = x, on_tri = y;
  };
  // Triangle vertices to the box.
  for (const Eigen::Vector3d& p : v) {
    const Eigen::Vector3d q = p.cwiseMax(-h).cwiseMin(h);
    offer((p - q).squaredNorm(), q, p);
  }
  // Box corners to the triangle.
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p((k & 1) ? h.x() : -h.x(), (k & 2) ? h.y() : -h.y(), (k & 4) ? h.z() : -h.z());
    const Eigen::Vector3d q = closest_point_on_triangle(p, v[0], v[1], v[2]);
    offer((p - q).squaredNorm(), p, q);
  }
  // Box edges (along axis i, the other two coordinates at their signs) to
  // triangle edges.
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    for (int sgn = 0; sgn < 4; ++sgn) {
      Eigen::Vector3d p0;
      p0[i] = -h[i];
      p0[j] = (sgn & 1) ? h[j] : -h[j];
      p0[k] = (sgn & 2) ? h[k] : -h[k];
      Eigen::Vector3d p1 = p0;
      p1[i] = h[i];
      for (int e = 0; e < 3; ++e) {
        const Eigen::Vector3d& q0 = v[e];
        const Eigen::Vector3d& q1 = v[(e + 1) % 3];
        double s = 0, t = 0;
        const double d2 = segment_segment_closest(p0, p1, q0, q1, &s, &t);
        if (d2 < best) offer(d2, p0 + s * (p1 - p0), q0 + t * (q1 - q0));
      }
    }
  }
  out.distance = std::sqrt(best);
  out.on_box = box.centre + box.axes * on_box;
  out.on_triangle = box.centre + box.axes * on_tri;
  return out;
}

}  // namespace eigenhand::geometry
