#include "lib/geometry/mesh_query.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "lib/geometry/box_triangle_distance.hpp"
#include "lib/geometry/contact_patch.hpp"

namespace eigenhand::geometry {

namespace {

constexpr int kLeafSize = 4;

// Squared distance from p to the box's centre: the tie-break between children
// whose boxes both hold p.
double centre_distance2(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (p - 0.5 * (lo + hi)).squaredNorm();
}

// Whether the ray p + t dir, t >= 0, meets the box (slab test).
bool ray_hits_box(const Eigen::Vector3d& p, const Eigen::Vector3d& inv_dir, const Eigen::Vector3d& lo,
                  const Eigen::Vector3d& hi) {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    double ta = (lo[a] - p[a]) * inv_dir[a], tb = (hi[a] - p[a]) * inv_dir[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// A direction along no axis, edge or simple diagonal of the shipped meshes.
const Eigen::Vector3d kRay = Eigen::Vector3d(0.3841, 0.5929, 0.7077).normalized();

}  // namespace

MeshQuery::MeshQuery(const geometry::Mesh& mesh) {
  const int n = mesh.triangle_count();
  if (n < 1) throw std::invalid_argument("MeshQuery: the mesh has no triangles");
  a_.resize(static_cast<std::size_t>(n));
  b_.resize(static_cast<std::size_t>(n));
  c_.resize(static_cast<std::size_t>(n));
  centroid_.resize(static_cast<std::size_t>(n));
  normal_.resize(static_cast<std::size_t>(n));
  id_.resize(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) {
    const auto i = static_cast<std::size_t>(t);
    a_[i] = mesh.vertices.row(mesh.triangles(t, 0)).transpose();
    b_[i] = mesh.vertices.row(mesh.triangles(t, 1)).transpose();
    c_[i] = mesh.vertices.row(mesh.triangles(t, 2)).transpose();
    centroid_[i] = (a_[i] + b_[i] + c_[i]) / 3.0;
    const Eigen::Vector3d n = (b_[i] - a_[i]).cross(c_[i] - a_[i]);
    normal_[i] = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();  // degenerate: no bound
    id_[i] = t;
  }
  nodes_.reserve(static_cast<std::size_t>(2 * n / kLeafSize + 2));
  build(0, n);
  tri_lo_.resize(static_cast<std::size_t>(n));
  tri_hi_.resize(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
    tri_lo_[i] = a_[i].cwiseMin(b_[i]).cwiseMin(c_[i]);
    tri_hi_[i] = a_[i].cwiseMax(b_[i]).cwiseMax(c_[i]);
  }
  tree_index_.assign(static_cast<std::size_t>(n), 0);
  for (int t = 0; t < n; ++t) tree_index_[static_cast<std::size_t>(id_[static_cast<std::size_t>(t)])] = t;
  lower_ = nodes_[0].lo;
  upper_ = nodes_[0].hi;
}

int MeshQuery::build(int first, int count) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(Node{});
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  Eigen::Vector3d clo = lo, chi = hi;
  for (int t = first; t < first + count; ++t) {
    const auto i = static_cast<std::size_t>(t);
    lo = lo.cwiseMin(a_[i]).cwiseMin(b_[i]).cwiseMin(c_[i]);
    hi = hi.cwiseMax(a_[i]).cwiseMax(b_[i]).cwiseMax(c_[i]);
    clo = clo.cwiseMin(centroid_[i]);
    chi = chi.cwiseMax(centroid_[i]);
  }
  nodes_[static_cast<std::size_t>(index)].lo = lo;
  nodes_[static_cast<std::size_t>(index)].hi = hi;
  if (count <= kLeafSize) {
    nodes_[static_cast<std::size_t>(index)].first = first;
    nodes_[static_cast<std::size_t>(index)].count = count;
    return index;
  }
  Eigen::Index axis = 0;
  (chi - clo).maxCoeff(&axis);
  // Median split along the widest spread of centroids (the permutation moves
  // all four arrays together).
  std::vector<int> order(static_cast<std::size_t>(count));
  std::iota(order.begin(), order.end(), first);
  const int half = count / 2;
  std::nth_element(order.begin(), order.begin() + half, order.end(), [&](int x, int y) {
    const double cx = centroid_[static_cast<std::size_t>(x)][axis], cy = centroid_[static_cast<std::size_t>(y)][axis];
    return cx < cy || (cx == cy && x < y);
  });
  auto permute = [&](auto& v) {
    std::vector<typename std::decay_t<decltype(v)>::value_type> tmp;
    tmp.reserve(order.size());
    for (int o : order) tmp.push_back(v[static_cast<std::size_t>(o)]);
    std::copy(tmp.begin(), tmp.end(), v.begin() + first);
  };
  permute(a_);
  permute(b_);
  permute(c_);
  permute(centroid_);
  permute(normal_);
  permute(id_);
  const int left = build(first, half);
  const int right = build(first + half, count - half);
  nodes_[static_cast<std::size_t>(index)].left = left;
  nodes_[static_cast<std::size_t>(index)].right = right;
  return index;
}

double MeshQuery::nearest(const Eigen::Vector3d& p, Eigen::Vector3d* point, int* triangle, int hint) const {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_point = Eigen::Vector3d::Zero();
  int best_t = std::numeric_limits<int>::max();
  // The answer is the triangle of least (squared distance, index), so a hint
  // (any triangle: its distance bounds the answer from above and prunes from
  // the start) never changes it: boxes and triangles are skipped only when
  // strictly farther than the best so far.
  if (hint >= 0 && hint < triangle_count()) {
    const auto i = static_cast<std::size_t>(tree_index_[static_cast<std::size_t>(hint)]);
    best_point = geometry::closest_point_on_triangle(p, a_[i], b_[i], c_[i]);
    best = (best_point - p).squaredNorm();
    best_t = hint;
  }
  // Stack of (node, squared distance to its box), so that each box is
  // measured once.
  int stack[128];
  double stack_d2[128];
  int top = 0;
  stack[top] = 0;
  stack_d2[top++] = box_distance2(p, nodes_[0].lo, nodes_[0].hi);
  while (top > 0) {
    --top;
    if (stack_d2[top] > best) continue;
    const Node& nd = nodes_[static_cast<std::size_t>(stack[top])];
    if (nd.left < 0) {
      for (int t = nd.first; t < nd.first + nd.count; ++t) {
        const auto i = static_cast<std::size_t>(t);
        // The distance to the triangle's plane bounds the distance to it from
        // below (with a margin for rounding, so that a tie is never skipped).
        const double h = normal_[i].dot(p - a_[i]);
        if (h * h > best * (1 + 1e-12)) continue;
        const Eigen::Vector3d q = geometry::closest_point_on_triangle(p, a_[i], b_[i], c_[i]);
        const double d2 = (q - p).squaredNorm();
        if (d2 < best || (d2 == best && id_[i] < best_t)) {
          best = d2;
          best_point = q;
          best_t = id_[i];
        }
      }
      continue;
    }
    const Node& l = nodes_[static_cast<std::size_t>(nd.left)];
    const Node& r = nodes_[static_cast<std::size_t>(nd.right)];
    const double dl = box_distance2(p, l.lo, l.hi), dr = box_distance2(p, r.lo, r.hi);
    // Nearer child on top of the stack (visited first); between two boxes
    // that both hold p, the one with the nearer centre. Depth is at most
    // log2(triangles) + 1, far below the stack's size.
    const bool left_first =
        dl < dr || (dl == dr && centre_distance2(p, l.lo, l.hi) <= centre_distance2(p, r.lo, r.hi));
    const int first = left_first ? nd.left : nd.right, second = left_first ? nd.right : nd.left;
    const double d_first = left_first ? dl : dr, d_second = left_first ? dr : dl;
    if (d_second <= best) {
      stack[top] = second;
      stack_d2[top++] = d_second;
    }
    if (d_first <= best) {
      stack[top] = first;
      stack_d2[top++] = d_first;
    }
  }
  if (point) *point = best_point;
  if (triangle) *triangle = best_t;
  return std::sqrt(best);
}

bool MeshQuery::touches_box(const geometry::OrientedBox& box) const {
  // The box's own axis-aligned bounds reject most nodes at the cost of six
  // comparisons; the box's axes (may_overlap) the rest that are far.
  // (geometry::may_overlap's two halves, unrolled here with what they share
  // computed once per query: the hot loop of the planner's legality test.)
  const Eigen::Matrix3d abs_axes = box.axes.cwiseAbs();
  const Eigen::Matrix3d axes_t = box.axes.transpose();
  const Eigen::Vector3d reach = abs_axes * box.half;
  const Eigen::Vector3d blo = box.centre - reach, bhi = box.centre + reach;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& nd = nodes_[static_cast<std::size_t>(stack[--top])];
    if ((nd.lo.array() > bhi.array()).any() || (nd.hi.array() < blo.array()).any()) continue;
    // The box's own axes: the node's extent along them is |axes|^T e.
    const Eigen::Vector3d t = axes_t * (0.5 * (nd.lo + nd.hi) - box.centre);
    if (((t.cwiseAbs() - box.half - abs_axes.transpose() * (0.5 * (nd.hi - nd.lo))).array() > 0).any()) continue;
    if (nd.left >= 0) {
      stack[top++] = nd.left;
      stack[top++] = nd.right;
      continue;
    }
    for (int t = nd.first; t < nd.first + nd.count; ++t) {
      const auto i = static_cast<std::size_t>(t);
      if (geometry::overlaps(box, a_[i], b_[i], c_[i])) return true;
    }
  }
  return false;
}

void MeshQuery::triangles_near(const Eigen::Isometry3d& pose, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                               double grow, std::vector<int>& out) const {
  const Eigen::Matrix3d abs_r = pose.linear().cwiseAbs();
  const Eigen::Vector3d glo = lo - Eigen::Vector3d::Constant(grow), ghi = hi + Eigen::Vector3d::Constant(grow);
  // A node's placed bounds: its box turned by the pose, within the
  // axis-aligned box of half extents |R| h about its placed centre.
  auto meets = [&](const Node& nd) {
    const Eigen::Vector3d c = pose * (0.5 * (nd.lo + nd.hi)), h = abs_r * (0.5 * (nd.hi - nd.lo));
    return !((c - h).array() > ghi.array()).any() && !((c + h).array() < glo.array()).any();
  };
  int stack[128];
  int top = 0;
  if (nodes_.empty() || !meets(nodes_[0])) return;
  stack[top++] = 0;
  while (top > 0) {
    const Node& nd = nodes_[static_cast<std::size_t>(stack[--top])];
    if (nd.left < 0) {
      for (int t = nd.first; t < nd.first + nd.count; ++t) out.push_back(id_[static_cast<std::size_t>(t)]);
      continue;
    }
    if (meets(nodes_[static_cast<std::size_t>(nd.left)])) stack[top++] = nd.left;
    if (meets(nodes_[static_cast<std::size_t>(nd.right)])) stack[top++] = nd.right;
  }
}

namespace {

// The lower bounds of a box's distance searches (nearest_to_box, box_beyond).
struct BoxBounds {
  const OrientedBox& box;
  Eigen::Matrix3d abs_axes, axes_t;
  Eigen::Vector3d blo, bhi;  // the box's axis-aligned bounds
  explicit BoxBounds(const OrientedBox& b) : box(b), abs_axes(b.axes.cwiseAbs()), axes_t(b.axes.transpose()) {
    const Eigen::Vector3d reach = abs_axes * b.half;
    blo = b.centre - reach;
    bhi = b.centre + reach;
  }
  // A lower bound on the distance from the box to anything in [lo, hi]: the
  // larger of the gap between the two axis-aligned boxes and the gaps along
  // the box's own axes (each a separating-axis projection, so a bound).
  // (Squared: nodes are compared with the band squared.)
  double node2(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const {
    const double aabb = (lo - bhi).cwiseMax(blo - hi).cwiseMax(0.0).squaredNorm();
    const Eigen::Vector3d t = axes_t * (0.5 * (lo + hi) - box.centre);
    // (the node lies in the box-frame bounds of its own box: the distance to
    // those bounds, the norm of the per-axis gaps, is a bound too)
    const double own =
        (t.cwiseAbs() - box.half - abs_axes.transpose() * (0.5 * (hi - lo))).cwiseMax(0.0).squaredNorm();
    return std::max(aabb, own);
  }
  // Whether triangle abc (axis-aligned bounds [tlo, thi], unit normal n)
  // lies beyond `limit` by one of three lower bounds, cheapest first: the
  // gap between its bounds and the box's (a third of the triangles near
  // the box are ruled out here, at the cost of a few comparisons), the
  // distance of the box from its plane, the gap between the box and its
  // bounds in the box's frame. Otherwise false, with its corners in the
  // box's frame in v, as box_triangle_distance forms them.
  bool triangle_beyond(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                       const Eigen::Vector3d& tlo, const Eigen::Vector3d& thi, const Eigen::Vector3d& n, double limit,
                       Eigen::Vector3d (&v)[3]) const {
    if ((tlo - bhi).cwiseMax(blo - thi).cwiseMax(0.0).norm() > limit) return true;
    // (The box reaches half . |axes^T n| along the unit normal n.)
    const double plane = std::abs(n.dot(box.centre - a)) - (axes_t * n).cwiseAbs().dot(box.half);
    if (plane > limit) return true;
    v[0] = axes_t * (a - box.centre);
    v[1] = axes_t * (b - box.centre);
    v[2] = axes_t * (c - box.centre);
    const Eigen::Vector3d lo = v[0].cwiseMin(v[1]).cwiseMin(v[2]), hi = v[0].cwiseMax(v[1]).cwiseMax(v[2]);
    return (lo - box.half).cwiseMax(-box.half - hi).cwiseMax(0.0).norm() > limit;
  }
};

}  // namespace

MeshQuery::BoxNearest MeshQuery::nearest_to_box(const OrientedBox& box, int hint) const {
  BoxNearest out;
  const BoxBounds bounds(box);
  auto node_bound2 = [&](const Node& nd) { return bounds.node2(nd.lo, nd.hi); };
  double best = std::numeric_limits<double>::infinity();
  int best_t = std::numeric_limits<int>::max();
  // What may still tie with the best: bounds above this prune. The band
  // (relative, plus an absolute 1e-15 m for distances near zero) is wider
  // than the rounding of any bound, so every triangle whose computed
  // distance equals the least is measured, and the answer (least distance,
  // then least original index) does not depend on the order of the search.
  auto band = [&] { return best * (1 + 1e-12) + 1e-15; };
  auto band2 = [&] {
    const double b = band();
    return b * b;
  };
  // Returns true when the box meets the triangle.
  auto test = [&](std::size_t i) {
    // Lower bounds first, then the distance itself.
    Eigen::Vector3d v[3];
    if (bounds.triangle_beyond(a_[i], b_[i], c_[i], tri_lo_[i], tri_hi_[i], normal_[i], band(), v)) return false;
    const BoxTriangleDistance d = box_triangle_distance(box, a_[i], b_[i], c_[i], v, band());
    if (d.beyond) return false;  // farther than the best: not a tie either
    if (d.overlapping) {
      out.colliding = true;
      out.distance = 0.0;
      out.triangle = id_[i];
      return true;
    }
    if (d.distance < best || (d.distance == best && id_[i] < best_t)) {
      best = d.distance;
      best_t = id_[i];
      out.on_box = d.on_box;
      out.on_surface = d.on_triangle;
    }
    return false;
  };
  // A first bound from the hint (without one, the search's first leaf, the
  // nearest by its bound, gives it); its leaf then skips it, measured.
  const int measured = hint >= 0 && hint < static_cast<int>(tree_index_.size())
                           ? tree_index_[static_cast<std::size_t>(hint)]
                           : -1;
  if (measured >= 0 && test(static_cast<std::size_t>(measured))) return out;
  int stack[128];
  double stack_d2[128];
  int top = 0;
  stack[top] = 0;
  stack_d2[top++] = node_bound2(nodes_[0]);
  while (top > 0) {
    --top;
    if (stack_d2[top] > band2()) continue;
    const Node& nd = nodes_[static_cast<std::size_t>(stack[top])];
    if (nd.left < 0) {
      for (int t = nd.first; t < nd.first + nd.count; ++t)
        if (t != measured && test(static_cast<std::size_t>(t))) return out;
      continue;
    }
    const double limit2 = band2();
    const double dl = node_bound2(nodes_[static_cast<std::size_t>(nd.left)]);
    const double dr = node_bound2(nodes_[static_cast<std::size_t>(nd.right)]);
    const bool left_first = dl <= dr;
    const int first = left_first ? nd.left : nd.right, second = left_first ? nd.right : nd.left;
    const double d_first = left_first ? dl : dr, d_second = left_first ? dr : dl;
    if (d_second <= limit2) {
      stack[top] = second;
      stack_d2[top++] = d_second;
    }
    if (d_first <= limit2) {
      stack[top] = first;
      stack_d2[top++] = d_first;
    }
  }
  out.distance = best;
  out.triangle = best_t;
  return out;
}

bool MeshQuery::box_beyond(const OrientedBox& box, double limit) const {
  const BoxBounds bounds(box);
  // Everything at most this far is "within": the margin is far above the
  // rounding of the bounds and of a measured distance.
  const double within = limit + std::abs(limit) * 1e-9 + 1e-12;
  if (within < 0) return true;  // no distance is negative
  const double within2 = within * within;
  auto node_bound2 = [&](const Node& nd) { return bounds.node2(nd.lo, nd.hi); };
  // Triangle i is beyond when one of nearest_to_box's lower bounds is, or
  // else its distance.
  auto beyond = [&](std::size_t i) {
    Eigen::Vector3d v[3];
    if (bounds.triangle_beyond(a_[i], b_[i], c_[i], tri_lo_[i], tri_hi_[i], normal_[i], within, v)) return true;
    const BoxTriangleDistance d = box_triangle_distance(box, a_[i], b_[i], c_[i], v, within);
    return d.beyond || (!d.overlapping && d.distance > within);
  };
  // Nearest node first, so that a triangle within is met early.
  int stack[128];
  int top = 0;
  if (node_bound2(nodes_[0]) > within2) return true;
  stack[top++] = 0;
  while (top > 0) {
    const Node& nd = nodes_[static_cast<std::size_t>(stack[--top])];
    if (nd.left < 0) {
      for (int t = nd.first; t < nd.first + nd.count; ++t)
        if (!beyond(static_cast<std::size_t>(t))) return false;
      continue;
    }
    const double dl = node_bound2(nodes_[static_cast<std::size_t>(nd.left)]);
    const double dr = node_bound2(nodes_[static_cast<std::size_t>(nd.right)]);
    const bool left_first = dl <= dr;
    const int first = left_first ? nd.left : nd.right, second = left_first ? nd.right : nd.left;
    if ((left_first ? dr : dl) <= within2) stack[top++] = second;
    if ((left_first ? dl : dr) <= within2) stack[top++] = first;
  }
  return true;
}

bool MeshQuery::inside(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d inv(1.0 / kRay[0], 1.0 / kRay[1], 1.0 / kRay[2]);
  int winding = 0;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& nd = nodes_[static_cast<std::size_t>(stack[--top])];
    if (!ray_hits_box(p, inv, nd.lo, nd.hi)) continue;
    if (nd.left >= 0) {
      stack[top++] = nd.left;
      stack[top++] = nd.right;
      continue;
    }
    for (int t = nd.first; t < nd.first + nd.count; ++t) {
      const auto i = static_cast<std::size_t>(t);
      // Moller-Trumbore: p + s kRay = a + u (b - a) + v (c - a), s > 0.
      const Eigen::Vector3d e1 = b_[i] - a_[i], e2 = c_[i] - a_[i];
      const Eigen::Vector3d h = kRay.cross(e2);
      const double det = e1.dot(h);
      if (det == 0.0) continue;  // ray parallel to the triangle
      const double f = 1.0 / det;
      const Eigen::Vector3d s = p - a_[i];
      const double u = f * s.dot(h);
      if (u < 0.0 || u > 1.0) continue;
      const Eigen::Vector3d qv = s.cross(e1);
      const double v = f * kRay.dot(qv);
      if (v < 0.0 || u + v > 1.0) continue;
      if (f * e2.dot(qv) <= 0.0) continue;  // behind p
      // det = (b-a).(kRay x (c-a)) = kRay . ((c-a) x (b-a)) = -kRay . n:
      // det < 0 means the ray leaves through an outward face.
      winding += det < 0 ? 1 : -1;
    }
  }
  return winding > 0;
}

}  // namespace eigenhand::geometry
