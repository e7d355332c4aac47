#include "lib/geometry/nearest_point_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "lib/geometry/contact_patch.hpp"

namespace eigenhand::geometry {

namespace {

using Float4 = NearestPointTree::Float4;
using Int4 = int __attribute__((vector_size(16)));

constexpr int kLeafSize = 4;  // one triangle per lane
constexpr double kMarginFraction = 1e-5;
// Barycentric slack of the screen's inside test: far above its float error
// (at most about 1e-4 for the triangles screened, see make_leaf), so that a
// projection counted outside is outside and the edges give its distance; one
// counted inside within the slack gets the plane's, which is less.
constexpr float kInsideSlack = 1e-3f;
constexpr float kInf = std::numeric_limits<float>::infinity();
// The bound before any triangle is measured: every real box passes it, an
// unused lane's empty box (squared distance +inf) does not.
constexpr float kNoBound = std::numeric_limits<float>::max();

Float4 splat(float x) { return Float4{x, x, x, x}; }
Float4 vmin(Float4 a, Float4 b) { return a < b ? a : b; }
Float4 vmax(Float4 a, Float4 b) { return a > b ? a : b; }

// The largest float <= x and the smallest float >= x: boxes rounded outward
// hold the exact ones.
float round_down(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, -kInf);
  return f;
}
float round_up(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) < x) f = std::nextafter(f, kInf);
  return f;
}

}  // namespace

// The search's state: the best exact answer so far and the screen's bound,
// the float square of (its distance + the margin), rounded up.
struct NearestPointTree::Search {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_point = Eigen::Vector3d::Zero();
  int best_t = std::numeric_limits<int>::max();
  double margin = 0.0;
  float bound2 = kNoBound;
  void take(double d2, const Eigen::Vector3d& q, int t) {
    best = d2;
    best_point = q;
    best_t = t;
    const double b = std::sqrt(best) + margin;
    bound2 = b * b < kNoBound ? round_up(b * b) : kNoBound;
  }
};

NearestPointTree::NearestPointTree(const Mesh& mesh) {
  const int n = mesh.triangle_count();
  if (n < 1) throw std::invalid_argument("NearestPointTree: the mesh has no triangles");
  std::vector<Eigen::Vector3d> a(static_cast<std::size_t>(n)), b(a), c(a);
  for (int t = 0; t < n; ++t) {
    const auto i = static_cast<std::size_t>(t);
    a[i] = mesh.vertices.row(mesh.triangles(t, 0)).transpose();
    b[i] = mesh.vertices.row(mesh.triangles(t, 1)).transpose();
    c[i] = mesh.vertices.row(mesh.triangles(t, 2)).transpose();
  }
  a_ = a;
  b_ = b;
  c_ = c;
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::vector<std::array<int, 4>> binary;  // left, right (-1: leaf), first, count
  std::vector<Eigen::Vector3d> lo, hi;
  build_binary(order, 0, n, binary, lo, hi);
  id_ = order;
  tree_index_.assign(static_cast<std::size_t>(n), 0);
  for (int t = 0; t < n; ++t) {
    const auto i = static_cast<std::size_t>(t), o = static_cast<std::size_t>(order[i]);
    a_[i] = a[o];
    b_[i] = b[o];
    c_[i] = c[o];
    tree_index_[o] = t;
  }
  centre_ = 0.5 * (lo[0] + hi[0]);
  diagonal_ = (hi[0] - lo[0]).norm();
  root_ = fold(0, binary, lo, hi);
}

// Median split along the widest spread of centroids, leaves of at most four
// triangles; `order` ends in tree order.
int NearestPointTree::build_binary(std::vector<int>& order, int first, int count,
                                   std::vector<std::array<int, 4>>& binary, std::vector<Eigen::Vector3d>& lo,
                                   std::vector<Eigen::Vector3d>& hi) const {
  const int index = static_cast<int>(binary.size());
  binary.push_back({-1, -1, first, count});
  Eigen::Vector3d blo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), bhi = -blo;
  Eigen::Vector3d clo = blo, chi = bhi;
  auto centroid = [&](int t) {
    const auto i = static_cast<std::size_t>(t);
    return Eigen::Vector3d((a_[i] + b_[i] + c_[i]) / 3.0);
  };
  for (int k = first; k < first + count; ++k) {
    const auto i = static_cast<std::size_t>(order[static_cast<std::size_t>(k)]);
    blo = blo.cwiseMin(a_[i]).cwiseMin(b_[i]).cwiseMin(c_[i]);
    bhi = bhi.cwiseMax(a_[i]).cwiseMax(b_[i]).cwiseMax(c_[i]);
    const Eigen::Vector3d m = centroid(order[static_cast<std::size_t>(k)]);
    clo = clo.cwiseMin(m);
    chi = chi.cwiseMax(m);
  }
  lo.push_back(blo);
  hi.push_back(bhi);
  if (count <= kLeafSize) return index;
  Eigen::Index axis = 0;
  (chi - clo).maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(order.begin() + first, order.begin() + first + half, order.begin() + first + count,
                   [&](int x, int y) {
                     const double cx = centroid(x)[axis], cy = centroid(y)[axis];
                     return cx < cy || (cx == cy && x < y);
                   });
  const int left = build_binary(order, first, half, binary, lo, hi);
  const int right = build_binary(order, first + half, count - half, binary, lo, hi);
  binary[static_cast<std::size_t>(index)][0] = left;
  binary[static_cast<std::size_t>(index)][1] = right;
  return index;
}

// A binary node as a four-child node: its children's children (a child that
// is a leaf stays one child).
int NearestPointTree::fold(int b, const std::vector<std::array<int, 4>>& binary,
                           const std::vector<Eigen::Vector3d>& lo, const std::vector<Eigen::Vector3d>& hi) {
  const std::array<int, 4>& nb = binary[static_cast<std::size_t>(b)];
  if (nb[0] < 0) return make_leaf(nb[2], nb[3]);
  std::vector<int> kids;
  for (const int c : {nb[0], nb[1]}) {
    const std::array<int, 4>& nc = binary[static_cast<std::size_t>(c)];
    if (nc[0] < 0) {
      kids.push_back(c);
    } else {
      kids.push_back(nc[0]);
      kids.push_back(nc[1]);
    }
  }
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(Node{});
  int refs[4] = {0, 0, 0, 0};
  for (std::size_t k = 0; k < kids.size(); ++k) refs[k] = fold(kids[k], binary, lo, hi);
  Node& nd = nodes_[static_cast<std::size_t>(index)];
  for (int k = 0; k < 4; ++k) {
    const bool used = k < static_cast<int>(kids.size());
    for (int d = 0; d < 3; ++d) {  // an unused lane: an empty box, never entered
      nd.lo[d][k] = used ? round_down(lo[static_cast<std::size_t>(kids[static_cast<std::size_t>(k)])][d] - centre_[d]) : kInf;
      nd.hi[d][k] = used ? round_up(hi[static_cast<std::size_t>(kids[static_cast<std::size_t>(k)])][d] - centre_[d]) : -kInf;
    }
    nd.child[k] = refs[k];
  }
  return index;
}

int NearestPointTree::make_leaf(int first, int count) {
  Leaf leaf;
  leaf.first = first;
  leaf.count = count;
  for (int k = 0; k < 4; ++k) {
    const auto i = static_cast<std::size_t>(first + std::min(k, count - 1));
    const Eigen::Vector3d a = a_[i] - centre_, e0 = b_[i] - a_[i], e1 = c_[i] - a_[i], e2 = c_[i] - b_[i];
    const Eigen::Vector3d cross = e0.cross(e1);
    const double area2 = cross.norm();
    const Eigen::Vector3d n = area2 > 0 ? Eigen::Vector3d(cross / area2) : Eigen::Vector3d::Zero();
    for (int d = 0; d < 3; ++d) {
      leaf.a[d][k] = static_cast<float>(a[d]);
      leaf.e0[d][k] = static_cast<float>(e0[d]);
      leaf.e1[d][k] = static_cast<float>(e1[d]);
      leaf.n[d][k] = static_cast<float>(n[d]);
    }
    const double d00 = e0.squaredNorm(), d01 = e0.dot(e1), d11 = e1.squaredNorm(), d22 = e2.squaredNorm();
    const double det = d00 * d11 - d01 * d01;
    // A triangle far from a sliver (det against the longest edge^4: the
    // conditioning of v and w, errors below 1e3 float roundings) gets the
    // screen; any other is always measured exactly.
    const bool screened = det > 1e-6 * std::max({d00, d11, d22}) * std::max({d00, d11, d22});
    leaf.d00[k] = static_cast<float>(d00);
    leaf.d01[k] = static_cast<float>(d01);
    leaf.d11[k] = static_cast<float>(d11);
    leaf.inv_det[k] = screened ? static_cast<float>(1.0 / det) : 0.0f;
    leaf.inv00[k] = screened ? static_cast<float>(1.0 / d00) : 0.0f;
    leaf.inv11[k] = screened ? static_cast<float>(1.0 / d11) : 0.0f;
    leaf.inv22[k] = screened ? static_cast<float>(1.0 / d22) : 0.0f;
    leaf.exact[k] = screened ? 0.0f : 1.0f;
  }
  leaves_.push_back(leaf);
  return ~static_cast<int>(leaves_.size() - 1);
}

void NearestPointTree::search_leaf(const Leaf& l, const Eigen::Vector3d& p, const Float4 pf[3], Search& s) const {
  const Float4 zero = splat(0.0f), one = splat(1.0f);
  // Squared distance from p to each lane's triangle: the plane's when the
  // projection of p lies inside (barycentric v, w >= 0, v + w <= 1), else
  // the least of the three edges' (each a clamped projection).
  const Float4 ax = pf[0] - l.a[0], ay = pf[1] - l.a[1], az = pf[2] - l.a[2];
  const Float4 d20 = ax * l.e0[0] + ay * l.e0[1] + az * l.e0[2];
  const Float4 d21 = ax * l.e1[0] + ay * l.e1[1] + az * l.e1[2];
  const Float4 v = (l.d11 * d20 - l.d01 * d21) * l.inv_det;
  const Float4 w = (l.d00 * d21 - l.d01 * d20) * l.inv_det;
  const Float4 h = ax * l.n[0] + ay * l.n[1] + az * l.n[2];
  const Float4 t0 = vmin(vmax(d20 * l.inv00, zero), one);
  const Float4 r0x = ax - t0 * l.e0[0], r0y = ay - t0 * l.e0[1], r0z = az - t0 * l.e0[2];
  const Float4 t1 = vmin(vmax(d21 * l.inv11, zero), one);
  const Float4 r1x = ax - t1 * l.e1[0], r1y = ay - t1 * l.e1[1], r1z = az - t1 * l.e1[2];
  const Float4 e2x = l.e1[0] - l.e0[0], e2y = l.e1[1] - l.e0[1], e2z = l.e1[2] - l.e0[2];
  const Float4 bx = ax - l.e0[0], by = ay - l.e0[1], bz = az - l.e0[2];
  const Float4 t2 = vmin(vmax((bx * e2x + by * e2y + bz * e2z) * l.inv22, zero), one);
  const Float4 r2x = bx - t2 * e2x, r2y = by - t2 * e2y, r2z = bz - t2 * e2z;
  const Float4 edges = vmin(vmin(r0x * r0x + r0y * r0y + r0z * r0z, r1x * r1x + r1y * r1y + r1z * r1z),
                            r2x * r2x + r2y * r2y + r2z * r2z);
  const Float4 slack = splat(kInsideSlack);
  const Int4 inside = (v >= -slack) & (w >= -slack) & (v + w <= one + slack);
  const Float4 screened = inside ? h * h : edges;
  const Float4 d2 = l.exact > zero ? zero : screened;
  for (int k = 0; k < l.count; ++k) {
    if (!(d2[k] <= s.bound2)) continue;
    const auto i = static_cast<std::size_t>(l.first + k);
    const Eigen::Vector3d q = geometry::closest_point_on_triangle(p, a_[i], b_[i], c_[i]);
    const double e = (q - p).squaredNorm();
    if (e < s.best || (e == s.best && id_[i] < s.best_t)) s.take(e, q, id_[i]);
  }
}

double NearestPointTree::nearest(const Eigen::Vector3d& p, Eigen::Vector3d* point, int* triangle, int hint) const {
  Search s;
  const Eigen::Vector3d rel = p - centre_;
  s.margin = kMarginFraction * (diagonal_ + rel.norm());
  if (hint >= 0 && hint < triangle_count()) {
    const auto i = static_cast<std::size_t>(tree_index_[static_cast<std::size_t>(hint)]);
    const Eigen::Vector3d q = geometry::closest_point_on_triangle(p, a_[i], b_[i], c_[i]);
    s.take((q - p).squaredNorm(), q, hint);
  }
  const Float4 pf[3] = {splat(static_cast<float>(rel[0])), splat(static_cast<float>(rel[1])),
                        splat(static_cast<float>(rel[2]))};
  const Float4 zero = splat(0.0f);
  // Stack of (node or ~leaf, its box's screened squared distance). Depth:
  // three entries per level of at most log4(triangles) + 1 levels.
  int stack[192];
  float stack_d2[192];
  int top = 0;
  stack[top] = root_;
  stack_d2[top++] = 0.0f;
  while (top > 0) {
    --top;
    if (!(stack_d2[top] <= s.bound2)) continue;
    const int at = stack[top];
    if (at < 0) {
      search_leaf(leaves_[static_cast<std::size_t>(~at)], p, pf, s);
      continue;
    }
    const Node& nd = nodes_[static_cast<std::size_t>(at)];
    const Float4 dx = vmax(vmax(nd.lo[0] - pf[0], pf[0] - nd.hi[0]), zero);
    const Float4 dy = vmax(vmax(nd.lo[1] - pf[1], pf[1] - nd.hi[1]), zero);
    const Float4 dz = vmax(vmax(nd.lo[2] - pf[2], pf[2] - nd.hi[2]), zero);
    const Float4 d2 = dx * dx + dy * dy + dz * dz;
    // The children within the bound, nearest on top (visited first).
    int kids[4];
    int n = 0;
    for (int k = 0; k < 4; ++k)
      if (d2[k] <= s.bound2) kids[n++] = k;
    for (int i = 1; i < n; ++i)
      for (int j = i; j > 0 && d2[kids[j]] > d2[kids[j - 1]]; --j) std::swap(kids[j], kids[j - 1]);
    for (int k = 0; k < n; ++k) {
      stack[top] = nd.child[kids[k]];
      stack_d2[top++] = d2[kids[k]];
    }
  }
  if (point) *point = s.best_point;
  if (triangle) *triangle = s.best_t;
  return std::sqrt(s.best);
}

}  // namespace eigenhand::geometry
