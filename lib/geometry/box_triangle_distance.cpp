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

namespace {

// The outer region of the box a point lies in: a base 3 digit per axis, 0
// within [-h_k, h_k], 1 beyond +h_k, 2 beyond -h_k (0 overall: inside).
int region_of(const Eigen::Vector3d& p, const Eigen::Vector3d& h) {
  int code = 0;
  for (int k = 2; k >= 0; --k) code = 3 * code + (std::abs(p[k]) <= h[k] ? 0 : (p[k] > 0 ? 1 : 2));
  return code;
}

// The common cases first (a small triangle of a tessellated surface near
// the link): all three corners v (box frame) in the same outer region of the
// box, the region beyond one face, one edge or one corner (not all within).
// Each such region is convex, so it holds the whole triangle, and in it the
// distance to the box has a simple form: beyond face k it is s x_k - h_k
// (linear: least at a corner of the triangle); beyond the edge along axis i
// it is the distance to that edge's line in the (j, k) plane (least on the
// boundary of the triangle's projection, which misses the edge: on one of
// its edges); beyond a box corner it is the distance to that corner.
// False when the corners are not in one outer region.
bool one_region_distance(const OrientedBox& box, const Eigen::Vector3d (&v)[3], BoxTriangleDistance& out) {
  const Eigen::Vector3d& h = box.half;
  const int region = region_of(v[0], h);
  if (region == 0 || region_of(v[1], h) != region || region_of(v[2], h) != region) return false;
  Eigen::Vector3d sign = Eigen::Vector3d::Zero();  // per axis: 0 within, +-1 beyond
  for (int k = 0, r = region; k < 3; ++k, r /= 3) sign[k] = r % 3 == 0 ? 0.0 : (r % 3 == 1 ? 1.0 : -1.0);
  const int beyond = (sign.array() != 0).count();
  if (beyond == 1) {
    int k = 0;
    while (sign[k] == 0) ++k;
    int pick = 0;
    for (int i = 1; i < 3; ++i)
      if (sign[k] * v[i][k] < sign[k] * v[pick][k]) pick = i;
    Eigen::Vector3d on_box = v[pick];
    on_box[k] = sign[k] * h[k];
    out.distance = sign[k] * v[pick][k] - h[k];
    out.on_box = box.centre + box.axes * on_box;
    out.on_triangle = box.centre + box.axes * v[pick];
    return true;
  }
  const Eigen::Vector3d corner = sign.cwiseProduct(h);
  if (beyond == 3) {
    const Eigen::Vector3d q = closest_point_on_triangle(corner, v[0], v[1], v[2]);
    out.distance = (q - corner).norm();
    out.on_box = box.centre + box.axes * corner;
    out.on_triangle = box.centre + box.axes * q;
    return true;
  }
  int i = 0;  // the edge's axis
  while (sign[i] != 0) ++i;
  Eigen::Vector3d mask = Eigen::Vector3d::Ones();
  mask[i] = 0;
  double best2 = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_q = v[0];
  for (int e = 0; e < 3; ++e) {
    const Eigen::Vector3d& q0 = v[e];
    const Eigen::Vector3d d = v[(e + 1) % 3] - q0;
    const Eigen::Vector3d dp = d.cwiseProduct(mask), rp = (corner - q0).cwiseProduct(mask);
    const double dd = dp.squaredNorm();
    const double t = dd > 0 ? std::clamp(rp.dot(dp) / dd, 0.0, 1.0) : 0.0;
    const double d2 = (rp - t * dp).squaredNorm();
    if (d2 < best2) best2 = d2, best_q = q0 + t * d;
  }
  Eigen::Vector3d on_box = corner;
  on_box[i] = best_q[i];
  out.distance = std::sqrt(best2);
  out.on_box = box.centre + box.axes * on_box;
  out.on_triangle = box.centre + box.axes * best_q;
  return true;
}

// The gaps along the 9 axes box axis x triangle edge (unit), each a lower
// bound on the distance: the first past `beyond` marks the triangle as
// beyond (true), and the features need not be compared.
bool separated_beyond(const Eigen::Vector3d& h, const Eigen::Vector3d (&v)[3], double beyond, BoxTriangleDistance& out) {
  const Eigen::Vector3d e[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  const double beyond2 = beyond * beyond;
  for (int k = 0; k < 3; ++k) {
    // The axis unit(k) x f has no k component: (-f_l, f_j) on the other two.
    const int j = (k + 1) % 3, l = (k + 2) % 3;
    for (const Eigen::Vector3d& f : e) {
      const double aj = -f[l], al = f[j];
      const double len2 = aj * aj + al * al;
      if (!(len2 > 1e-300)) continue;
      const double p0 = aj * v[0][j] + al * v[0][l], p1 = aj * v[1][j] + al * v[1][l], p2 = aj * v[2][j] + al * v[2][l];
      const double r = h[j] * std::abs(aj) + h[l] * std::abs(al);
      // The gap along the axis times its length: the root and the division
      // only where its square comes within rounding of deciding.
      const double gap = std::max(std::min({p0, p1, p2}) - r, -r - std::max({p0, p1, p2}));
      if (!(gap > 0 && gap * gap > beyond2 * len2 * (1 - 1e-9))) continue;
      const double along = gap / std::sqrt(len2);
      if (along > beyond) {
        out.beyond = true;
        out.distance = along;
        return true;
      }
    }
  }
  return false;
}

// The face whose plane all three corners lie beyond (nine in ten of the
// closings' calls that get here), as its axis (-1: none) and coordinate
// (+-h). The box point nearest any point beyond that plane (its clamp) lies
// on the face, so only the face's 4 corners and 4 edges can be nearest (each
// other corner or edge is farther than its mirror on the face), and the two
// cannot meet.
int face_beyond(const Eigen::Vector3d& h, const Eigen::Vector3d (&v)[3], double* face_at) {
  for (int k = 0; k < 3; ++k) {
    if (v[0][k] > h[k] && v[1][k] > h[k] && v[2][k] > h[k]) {
      *face_at = h[k];
      return k;
    }
    if (v[0][k] < -h[k] && v[1][k] < -h[k] && v[2][k] < -h[k]) {
      *face_at = -h[k];
      return k;
    }
  }
  return -1;
}

// Squared distance between the axis-aligned boxes [alo, ahi] and [blo, bhi]
// (the norm of the per-axis gaps): a lower bound on the squared distance
// between anything in one and anything in the other.
double box_gap2(const Eigen::Vector3d& alo, const Eigen::Vector3d& ahi, const Eigen::Vector3d& blo,
                const Eigen::Vector3d& bhi) {
  return (blo - ahi).cwiseMax(alo - bhi).cwiseMax(0.0).squaredNorm();
}

// The least distance over the feature pairs (box frame): triangle vertices
// to the box, box corners to the triangle, box edges to triangle edges; with
// `face` >= 0 only that face's corners and edges.
//
// With `prune`, a box corner or edge is measured against the triangle only
// if the gap between its bounds and the triangle's does not rule it out: a
// feature whose gap exceeds the least distance so far, or `beyond`, by more
// than a margin (1e-10 relative plus 1e-12 of the coordinates' size, far
// above the rounding of a gap or of a measured distance, a few units in the
// last place of that size) measures strictly farther than the least
// distance, so leaving it out changes neither that distance nor which pair
// (the first in the order below) attains it. Only a result beyond `beyond`
// may differ: it is then marked beyond, with a lower bound for its distance.
void feature_distance(const OrientedBox& box, const Eigen::Vector3d (&v)[3], int face, double face_at, double beyond,
                      bool prune, BoxTriangleDistance& out) {
  const Eigen::Vector3d& h = box.half;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double best = kInf;
  Eigen::Vector3d on_box = Eigen::Vector3d::Zero(), on_tri = Eigen::Vector3d::Zero();
  auto offer = [&](double d2, const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
    if (d2 < best) best = d2, on_box = x, on_tri = y;
  };
  // Triangle vertices to the box.
  for (const Eigen::Vector3d& p : v) {
    const Eigen::Vector3d q = p.cwiseMax(-h).cwiseMin(h);
    offer((p - q).squaredNorm(), q, p);
  }
  if (!prune) {
    // Box corners to the triangle.
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d p((k & 1) ? h.x() : -h.x(), (k & 2) ? h.y() : -h.y(), (k & 4) ? h.z() : -h.z());
      if (face >= 0 && p[face] != face_at) continue;
      const Eigen::Vector3d q = closest_point_on_triangle(p, v[0], v[1], v[2]);
      offer((p - q).squaredNorm(), p, q);
    }
    // Box edges (along axis i, the other two coordinates at their signs) to
    // triangle edges.
    for (int i = 0; i < 3; ++i) {
      if (i == face) continue;
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      for (int sgn = 0; sgn < 4; ++sgn) {
        Eigen::Vector3d p0;
        p0[i] = -h[i];
        p0[j] = (sgn & 1) ? h[j] : -h[j];
        p0[k] = (sgn & 2) ? h[k] : -h[k];
        if (face >= 0 && p0[face] != face_at) continue;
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
  } else {
    const double scale = std::max({h.maxCoeff(), v[0].cwiseAbs().maxCoeff(), v[1].cwiseAbs().maxCoeff(),
                                   v[2].cwiseAbs().maxCoeff()});
    // The triangle's bounds (box frame).
    const Eigen::Vector3d lo = v[0].cwiseMin(v[1]).cwiseMin(v[2]), hi = v[0].cwiseMax(v[1]).cwiseMax(v[2]);
    // Bounds (squared) above `limit2` rule a pair out; `skipped2` is the
    // least of those ruled out (the lower bound of a result beyond).
    double limit2 = kInf, skipped2 = kInf, limit_of = -1;
    auto ruled_out = [&](double bound2) {
      if (best != limit_of) {
        const double d = std::min(std::sqrt(best), beyond);
        const double m = d * (1 + 1e-10) + 1e-12 * scale;
        limit2 = d < kInf ? m * m : kInf;
        limit_of = best;
      }
      if (!(bound2 > limit2)) return false;
      skipped2 = std::min(skipped2, bound2);
      return true;
    };
    // The same pairs in the same order as above (a face's corners and
    // edges told by their sign bit on its axis, as h > 0).
    const int face_bit = face >= 0 && face_at > 0 ? 1 : 0;
    for (int k = 0; k < 8; ++k) {
      if (face >= 0 && ((k >> face) & 1) != face_bit) continue;
      const Eigen::Vector3d p((k & 1) ? h.x() : -h.x(), (k & 2) ? h.y() : -h.y(), (k & 4) ? h.z() : -h.z());
      if (ruled_out(box_gap2(p, p, lo, hi))) continue;
      const Eigen::Vector3d q = closest_point_on_triangle(p, v[0], v[1], v[2]);
      offer((p - q).squaredNorm(), p, q);
    }
    for (int i = 0; i < 3; ++i) {
      if (i == face) continue;
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      for (int sgn = 0; sgn < 4; ++sgn) {
        if (face == j && (sgn & 1) != face_bit) continue;
        if (face == k && ((sgn >> 1) & 1) != face_bit) continue;
        Eigen::Vector3d p0;
        p0[i] = -h[i];
        p0[j] = (sgn & 1) ? h[j] : -h[j];
        p0[k] = (sgn & 2) ? h[k] : -h[k];
        Eigen::Vector3d p1 = p0;
        p1[i] = h[i];
        if (ruled_out(box_gap2(p0, p1, lo, hi))) continue;
        for (int e = 0; e < 3; ++e) {
          const Eigen::Vector3d& q0 = v[e];
          const Eigen::Vector3d& q1 = v[(e + 1) % 3];
          double s = 0, t = 0;
          const double d2 = segment_segment_closest(p0, p1, q0, q1, &s, &t);
          if (d2 < best) offer(d2, p0 + s * (p1 - p0), q0 + t * (q1 - q0));
        }
      }
    }
    if (skipped2 < kInf && std::sqrt(best) > beyond) {
      // A pair left out might be nearer than `best`, but none is within `beyond`.
      out.beyond = true;
      out.distance = std::sqrt(std::min(best, skipped2));
      return;
    }
  }
  out.distance = std::sqrt(best);
  out.on_box = box.centre + box.axes * on_box;
  out.on_triangle = box.centre + box.axes * on_tri;
}

}  // namespace

BoxTriangleDistance box_triangle_distance(const OrientedBox& box, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c, double beyond) {
  // In the box's frame the box is [-h, h].
  const Eigen::Matrix3d rt = box.axes.transpose();
  const Eigen::Vector3d v[3] = {rt * (a - box.centre), rt * (b - box.centre), rt * (c - box.centre)};
  return box_triangle_distance(box, a, b, c, v, beyond);
}

namespace {
BoxTriangleDistance distance_in_box_frame(const OrientedBox& box, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c, const Eigen::Vector3d (&v)[3], double beyond,
                                          bool prune) {
  BoxTriangleDistance out;
  if (one_region_distance(box, v, out)) return out;
  if (beyond < std::numeric_limits<double>::infinity()) {
    // A corner of the triangle within `beyond` of the box (the usual case
    // of the nearest triangles, which share their nearest corner): no axis
    // can show the triangle farther, so none is tried.
    const Eigen::Vector3d& h = box.half;
    double near2 = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& p : v) near2 = std::min(near2, (p - p.cwiseMax(-h).cwiseMin(h)).squaredNorm());
    if (!(near2 <= beyond * beyond) && separated_beyond(h, v, beyond, out)) return out;
  }
  double face_at = 0;
  const int face = face_beyond(box.half, v, &face_at);
  if (face < 0 && overlaps(box, a, b, c)) {
    out.overlapping = true;
    return out;
  }
  feature_distance(box, v, face, face_at, beyond, prune, out);
  return out;
}
}  // namespace

BoxTriangleDistance box_triangle_distance(const OrientedBox& box, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c, const Eigen::Vector3d (&v)[3], double beyond) {
  return distance_in_box_frame(box, a, b, c, v, beyond, true);
}

BoxTriangleDistance box_triangle_distance_unpruned(const OrientedBox& box, const Eigen::Vector3d& a,
                                                   const Eigen::Vector3d& b, const Eigen::Vector3d& c, double beyond) {
  const Eigen::Matrix3d rt = box.axes.transpose();
  const Eigen::Vector3d v[3] = {rt * (a - box.centre), rt * (b - box.centre), rt * (c - box.centre)};
  return distance_in_box_frame(box, a, b, c, v, beyond, false);
}

}  // namespace eigenhand::geometry
