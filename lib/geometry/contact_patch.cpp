#include "lib/geometry/contact_patch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace eigenhand::geometry {
namespace {

// Distance from p to the nearest of triangles `tris` (vertices `v`, all in one
// frame); `nearest` gets the point. Brute force: the sets here are the few
// triangles near a contact.
double distance_to(const Eigen::Vector3d& p, const std::vector<int>& tris, const Eigen::MatrixX3i& t,
                   const std::vector<Eigen::Vector3d>& v, Eigen::Vector3d* nearest) {
  double best = std::numeric_limits<double>::infinity();
  for (const int k : tris) {
    const Eigen::Vector3d q = closest_point_on_triangle(p, v[static_cast<std::size_t>(t(k, 0))],
                                                        v[static_cast<std::size_t>(t(k, 1))],
                                                        v[static_cast<std::size_t>(t(k, 2))]);
    const double d = (q - p).squaredNorm();
    if (d < best) {
      best = d;
      if (nearest) *nearest = q;
    }
  }
  return std::sqrt(best);
}

// Unit normals of triangles `tris` (zero for a degenerate one): their planes
// bound the distance to them from below.
std::vector<Eigen::Vector3d> normals_of(const std::vector<int>& tris, const Eigen::MatrixX3i& t,
                                        const std::vector<Eigen::Vector3d>& v) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(tris.size());
  for (const int k : tris) {
    const Eigen::Vector3d& a = v[static_cast<std::size_t>(t(k, 0))];
    const Eigen::Vector3d n =
        (v[static_cast<std::size_t>(t(k, 1))] - a).cross(v[static_cast<std::size_t>(t(k, 2))] - a);
    out.push_back(n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero());
  }
  return out;
}

// A triangle's distance from p is at least the distance from its plane; a
// plane farther than `limit` by more than the rounding of both (1e-12 m)
// means a computed distance above `limit`.
bool plane_beyond(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& n, double limit) {
  return std::abs(n.dot(p - a)) > limit + 1e-12;
}

// Whether p lies within `band` of one of the triangles near[i], i in `which`
// (normals nrm[i]): distance_to() over them <= band, stopping at the first
// triangle that is; a triangle whose plane lies beyond the band cannot be
// and is not measured.
bool within_near(const Eigen::Vector3d& p, const std::vector<int>& which, const std::vector<int>& near,
                 const std::vector<Eigen::Vector3d>& nrm, const Eigen::MatrixX3i& t,
                 const std::vector<Eigen::Vector3d>& v, double band) {
  for (const int i : which) {
    const int k = near[static_cast<std::size_t>(i)];
    const Eigen::Vector3d& a = v[static_cast<std::size_t>(t(k, 0))];
    if (plane_beyond(p, a, nrm[static_cast<std::size_t>(i)], band)) continue;
    const Eigen::Vector3d q =
        closest_point_on_triangle(p, a, v[static_cast<std::size_t>(t(k, 1))], v[static_cast<std::size_t>(t(k, 2))]);
    if (std::sqrt((q - p).squaredNorm()) <= band) return true;
  }
  return false;
}

// Whether p lies within `band` of triangles `tris` (normals nrm), and if so
// the nearest point, as distance_to() gives it (the first triangle of least
// distance): a triangle whose plane lies beyond the band or beyond the best
// so far cannot be that triangle and is not measured.
bool nearest_within(const Eigen::Vector3d& p, const std::vector<int>& tris, const std::vector<Eigen::Vector3d>& nrm,
                    const Eigen::MatrixX3i& t, const std::vector<Eigen::Vector3d>& v, double band,
                    Eigen::Vector3d* nearest) {
  double best = std::numeric_limits<double>::infinity(), limit = band;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const int k = tris[i];
    const Eigen::Vector3d& a = v[static_cast<std::size_t>(t(k, 0))];
    if (plane_beyond(p, a, nrm[i], limit)) continue;
    const Eigen::Vector3d q =
        closest_point_on_triangle(p, a, v[static_cast<std::size_t>(t(k, 1))], v[static_cast<std::size_t>(t(k, 2))]);
    const double d = (q - p).squaredNorm();
    if (d < best) {
      best = d;
      *nearest = q;
      limit = std::min(band, std::sqrt(best));
    }
  }
  return std::sqrt(best) <= band;
}

// Distance from the point x to the convex polygon `poly` (2-D, in order;
// 1 or 2 points: a point or a segment); 0 inside.
double polygon_distance(const Eigen::Vector2d& x, const std::vector<Eigen::Vector2d>& poly) {
  auto seg = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    return (a + t * ab - x).norm();
  };
  if (poly.size() == 1) return (poly[0] - x).norm();
  if (poly.size() == 2) return seg(poly[0], poly[1]);
  double d = std::numeric_limits<double>::infinity();
  bool inside = true;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    const double c = (b - a).x() * (x - a).y() - (b - a).y() * (x - a).x();
    inside = inside && c >= 0;  // counter-clockwise polygon
    d = std::min(d, seg(a, b));
  }
  return inside ? 0.0 : d;
}

}  // namespace

// Written out (Ericson, Real-Time Collision Detection, §5.1.5) because FCL
// has no public point-triangle query and a BVH query per sample through
// point_distance() cost more than the rest of a closing together; tested
// against point_distance() in tests/sim/test_collision.cpp.
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double den = va + vb + vc;
  if (!(std::abs(den) > 0)) return a;  // degenerate triangle: a is as good as any of its points
  return a + ab * (vb / den) + ac * (vc / den);
}

double point_distance(const CollisionMesh& m, const Eigen::Isometry3d& pose, const Eigen::Vector3d& p,
                      Eigen::Vector3d* nearest) {
  if (m.empty()) return std::numeric_limits<double>::infinity();
  // A nanometre triangle at p, through the same mesh-mesh query as every
  // other distance here (FCL's shape-mesh path reported nearest points in
  // inconsistent frames in our tests).
  static const CollisionMesh dot = [] {
    Eigen::MatrixX3d v(3, 3);
    v << 0, 0, 0, 1e-9, 0, 0, 0, 1e-9, 0;
    Eigen::MatrixX3i t(1, 3);
    t << 0, 1, 2;
    return CollisionMesh(make_mesh(v, t));
  }();
  Eigen::Isometry3d tp = Eigen::Isometry3d::Identity();
  tp.translation() = p;
  const Proximity q = proximity(dot, tp, m, pose);
  if (q.colliding) {
    if (nearest) *nearest = p;
    return 0.0;
  }
  if (nearest) *nearest = q.point_b;
  return q.distance;
}

std::vector<Eigen::Vector3d> contact_patch(const CollisionMesh& a, const Eigen::Isometry3d& pose_a,
                                           const CollisionMesh& b, const Eigen::Isometry3d& pose_b,
                                           const Proximity& seed, const Eigen::Vector3d& n, const PatchSettings& s) {
  if (a.empty() || b.empty()) return {seed.point_a};
  // Everything in a's frame. The region lies within a's bounds grown by the
  // band, so only b's triangles that reach into that box matter.
  const Eigen::Vector3d lo = a.lower() - Eigen::Vector3d::Constant(s.band),
                        hi = a.upper() + Eigen::Vector3d::Constant(s.band);
  const Eigen::Isometry3d b_in_a = pose_a.inverse() * pose_b;
  const Mesh& ma = a.mesh();
  const Mesh& mb = b.mesh();
  std::vector<Eigen::Vector3d> va(static_cast<std::size_t>(ma.vertex_count())),
      vb(static_cast<std::size_t>(mb.vertex_count()));
  for (int i = 0; i < ma.vertex_count(); ++i) va[static_cast<std::size_t>(i)] = ma.vertices.row(i).transpose();
  // b's vertices in a's frame, each placed when first needed (the same
  // numbers as placing them all).
  std::vector<char> placed(vb.size(), 0);
  auto place = [&](int i) {
    const auto u = static_cast<std::size_t>(i);
    if (!placed[u]) vb[u] = b_in_a * Eigen::Vector3d(mb.vertices.row(i).transpose()), placed[u] = 1;
  };
  std::vector<int> near_b, all_a(static_cast<std::size_t>(ma.triangle_count()));
  for (int k = 0; k < ma.triangle_count(); ++k) all_a[static_cast<std::size_t>(k)] = k;
  std::vector<char> vertex_near(vb.size(), 0);
  std::vector<Eigen::Vector3d> near_lo, near_hi;  // bounds of each of near_b (a's frame)
  // The triangles to screen: with b's tree, those of the leaves whose placed
  // bounds reach into the box (grown by a nanometre, the placement's
  // rounding), in index order; else all of them.
  std::vector<int> screen;
  if (s.tree && b.query()) {
    b.query()->triangles_near(b_in_a, lo, hi, 1e-9, screen);
    std::sort(screen.begin(), screen.end());
  } else {
    screen.resize(static_cast<std::size_t>(mb.triangle_count()));
    for (int k = 0; k < mb.triangle_count(); ++k) screen[static_cast<std::size_t>(k)] = k;
  }
  for (const int k : screen) {
    for (int j = 0; j < 3; ++j) place(mb.triangles(k, j));
    Eigen::Vector3d tlo = vb[static_cast<std::size_t>(mb.triangles(k, 0))], thi = tlo;
    for (int j = 1; j < 3; ++j) {
      tlo = tlo.cwiseMin(vb[static_cast<std::size_t>(mb.triangles(k, j))]);
      thi = thi.cwiseMax(vb[static_cast<std::size_t>(mb.triangles(k, j))]);
    }
    if ((tlo.array() > hi.array()).any() || (thi.array() < lo.array()).any()) continue;
    near_b.push_back(k);
    near_lo.push_back(tlo);
    near_hi.push_back(thi);
    for (int j = 0; j < 3; ++j) vertex_near[static_cast<std::size_t>(mb.triangles(k, j))] = 1;
  }
  std::vector<Eigen::Vector3d> pa{pose_a.inverse() * seed.point_a};
  const int steps = s.edge_samples + 1;
  // Samples on a's edges within the band of b's nearby triangles...
  // (Pruned: only the triangles whose bounds come within the band of the
  // edge's bounds can hold a sample within the band, and the first triangle
  // within the band decides; the same samples as the distance to all of
  // near_b, whose least is within the band exactly when one of them is.
  // Pruned too, the samples on b's edges skip a's triangles whose planes
  // rule them out: the same nearest points.)
  std::vector<int> edge_near;  // pruned: positions in near_b
  const std::vector<Eigen::Vector3d> near_n = s.pruned ? normals_of(near_b, mb.triangles, vb) : std::vector<Eigen::Vector3d>{};
  if (!near_b.empty())
    for (const auto& [i, j] : a.edges()) {
      const Eigen::Vector3d& p0 = va[static_cast<std::size_t>(i)];
      const Eigen::Vector3d e = va[static_cast<std::size_t>(j)] - p0;
      if (s.pruned) {
        // (grown by a nanometre more than the band: the samples' rounding)
        const Eigen::Vector3d grow = Eigen::Vector3d::Constant(s.band + 1e-9);
        const Eigen::Vector3d elo = p0.cwiseMin(p0 + e) - grow, ehi = p0.cwiseMax(p0 + e) + grow;
        edge_near.clear();
        for (std::size_t n = 0; n < near_b.size(); ++n)
          if (!(near_lo[n].array() > ehi.array()).any() && !(near_hi[n].array() < elo.array()).any())
            edge_near.push_back(static_cast<int>(n));
      }
      for (int k = 0; k <= steps; ++k) {
        const Eigen::Vector3d p = p0 + (static_cast<double>(k) / steps) * e;
        if (s.pruned ? within_near(p, edge_near, near_b, near_n, mb.triangles, vb, s.band)
                     : distance_to(p, near_b, mb.triangles, vb, nullptr) <= s.band)
          pa.push_back(p);
      }
    }
  // ... and on b's edges near a within the band of a (their nearest points
  // on a): these find where a's faces meet b's edges and vertices.
  const std::vector<Eigen::Vector3d> all_a_n = s.pruned ? normals_of(all_a, ma.triangles, va) : std::vector<Eigen::Vector3d>{};
  for (const auto& [i, j] : b.edges()) {
    if (!vertex_near[static_cast<std::size_t>(i)] && !vertex_near[static_cast<std::size_t>(j)]) continue;
    place(i);
    place(j);
    const Eigen::Vector3d& p0 = vb[static_cast<std::size_t>(i)];
    const Eigen::Vector3d e = vb[static_cast<std::size_t>(j)] - p0;
    for (int k = 0; k <= steps; ++k) {
      const Eigen::Vector3d p = p0 + (static_cast<double>(k) / steps) * e;
      if (box_distance2(p, lo, hi) > 0) continue;
      Eigen::Vector3d q;
      if (s.pruned ? nearest_within(p, all_a, all_a_n, ma.triangles, va, s.band, &q)
                   : distance_to(p, all_a, ma.triangles, va, &q) <= s.band)
        pa.push_back(q);
    }
  }
  // Tangent-plane coordinates about the seed point (a's frame).
  const Eigen::Vector3d nl = pose_a.linear().transpose() * n;
  const Eigen::Vector3d ax = std::abs(nl.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d t1 = nl.cross(ax).normalized(), t2 = nl.cross(t1);
  std::vector<std::pair<Eigen::Vector2d, int>> pts;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    const Eigen::Vector3d d = pa[i] - pa[0];
    pts.push_back({{d.dot(t1), d.dot(t2)}, static_cast<int>(i)});
  }
  // Convex hull (Andrew's monotone chain, counter-clockwise) of the
  // tangent-plane points; a few dozen points, no library call needed.
  std::sort(pts.begin(), pts.end(), [](const auto& x, const auto& y) {
    return x.first.x() < y.first.x() || (x.first.x() == y.first.x() && x.first.y() < y.first.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return (p - o).x() * (q - o).y() - (p - o).y() * (q - o).x();
  };
  std::vector<std::pair<Eigen::Vector2d, int>> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2].first, hull[k - 1].first, pts[i].first) <= 1e-18) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2].first, hull[k - 1].first, pts[i - 1].first) <= 1e-18) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k > 1 ? k - 1 : k);
  double extent = 0;
  for (const auto& h : hull)
    for (const auto& g : hull) extent = std::max(extent, (h.first - g.first).norm());
  if (extent < s.merge || hull.empty()) return {seed.point_a};
  // Keep the corners that shape the region: the two farthest apart, then
  // repeatedly the corner farthest outside the polygon of those kept, while
  // it is more than `merge` outside (a segment keeps its two ends, a
  // rectangle its four corners, whatever noise the samples carry).
  std::vector<char> kept(hull.size(), 0);
  std::size_t i0 = 0, i1 = 0;
  for (std::size_t i = 0; i < hull.size(); ++i)
    for (std::size_t j = i + 1; j < hull.size(); ++j)
      if ((hull[i].first - hull[j].first).norm() > (hull[i0].first - hull[i1].first).norm()) i0 = i, i1 = j;
  kept[i0] = kept[i1] = 1;
  for (int count = 2; count < std::max(s.max_points, 2); ++count) {
    std::vector<Eigen::Vector2d> poly;
    for (std::size_t i = 0; i < hull.size(); ++i)
      if (kept[i]) poly.push_back(hull[i].first);
    double far = s.merge;
    std::size_t pick = hull.size();
    for (std::size_t i = 0; i < hull.size(); ++i) {
      if (kept[i]) continue;
      const double d = polygon_distance(hull[i].first, poly);
      if (d > far) far = d, pick = i;
    }
    if (pick == hull.size()) break;
    kept[pick] = 1;
  }
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < hull.size(); ++i)
    if (kept[i]) out.push_back(pose_a * pa[static_cast<std::size_t>(hull[i].second)]);
  return out;
}

}  // namespace eigenhand::geometry
