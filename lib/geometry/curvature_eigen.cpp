// The curvature entry point, the patch shared by both methods, and the plain
// Eigen quadric fit (the method that is always built).
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <queue>

#include "lib/geometry/curvature.hpp"

namespace eigenhand::geometry {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Below this ratio of the smallest to the largest singular value of the
// scaled design matrix, the patch does not determine the quadric: the errors
// of the vertex positions would be amplified more than a hundredfold. Patches
// that fit well sit above 0.1; a ring of six vertices at nearly one distance
// (1 and x^2 + y^2 almost proportional) sits below 2e-3 and gave curvatures
// off by a factor of several on a noise-free ellipsoid.
constexpr double kMinSingularRatio = 1e-2;

// Conventions' tangent basis (docs/conventions.md, contact model).
void tangent_basis(const Eigen::Vector3d& n, Eigen::Vector3d& t1, Eigen::Vector3d& t2) {
  const Eigen::Vector3d e = std::abs(n.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  t1 = n.cross(e).normalized();
  t2 = n.cross(t1);
}

// Ericson, Real-Time Collision Detection (2005), §5.1.5: Voronoi regions of
// the vertices, then of the edges, else the face. Returns barycentric weights.
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) return {1, 0, 0};  // a degenerate (zero-area) triangle: its first vertex will do
  return {va / sum, vb / sum, vc / sum};
}

// The least-squares system of the quadric fit: one row per patch vertex,
// columns x^2, y^2, xy (+ 1, x, y), coordinates in the frame (t1, t2, n0) at
// the foot point divided by the patch radius, so that the entries are of
// order 1 whatever the units.
struct QuadricSystem {
  Eigen::MatrixXd m;
  Eigen::VectorXd z;
  Eigen::Vector3d n0, t1, t2;
  double scale = 1;
};
QuadricSystem quadric_system(const Mesh& mesh, const SurfacePoint& at, const CurvatureResult& r, bool with_offset) {
  QuadricSystem q;
  q.n0 = reference_normal(mesh, at);
  tangent_basis(q.n0, q.t1, q.t2);
  q.scale = r.patch_radius > 0 ? r.patch_radius : 1.0;
  const int n = r.vertices_used;
  q.m.resize(n, with_offset ? 6 : 3);
  q.z.resize(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = (mesh.vertices.row(r.patch[static_cast<std::size_t>(i)]).transpose() - at.point) / q.scale;
    const double x = p.dot(q.t1), y = p.dot(q.t2);
    q.z[i] = p.dot(q.n0);
    q.m.row(i).head<3>() << x * x, y * y, x * y;
    if (with_offset) q.m.row(i).tail<3>() << 1.0, x, y;
  }
  return q;
}

double singular_ratio(const Eigen::JacobiSVD<Eigen::MatrixXd>& svd) {
  const auto& sv = svd.singularValues();
  return sv[sv.size() - 1] / sv[0];
}

std::string not_determined(int n) {
  return "the patch's " + std::to_string(n) +
         " vertices do not determine a quadric (nearly rank-deficient least squares: too few, collinear, or on one "
         "ring); use a larger patch";
}

// The quadric fit, thesis eq. 7.4 (+ c0 + c1 x + c2 y), in the frame (t1, t2, n0)
// at the foot point. The principal curvatures of the graph z = f(x, y) at
// (0, 0) are the eigenvalues of the shape operator I^-1 II, with
// I = [[1+fx^2, fx fy], [fx fy, 1+fy^2]] and II = Hessian / sqrt(1 + fx^2 + fy^2)
// (the Monge-patch formulas, e.g. do Carmo, Differential Geometry of Curves
// and Surfaces, §3.3): exact for any tilt, so the linear terms need no
// small-angle approximation.
void fit_eigen(const Mesh& mesh, const SurfacePoint& at, const CurvatureSettings& s, CurvatureResult& r) {
  const int unknowns = s.fit_offset_and_tilt ? 6 : 3;
  const int n = r.vertices_used;
  if (n < unknowns) {
    r.status = CurvatureStatus::too_few_vertices;
    r.message = "the patch holds " + std::to_string(n) + " vertices; the eigen fit needs at least " + std::to_string(unknowns);
    return;
  }
  const QuadricSystem q = quadric_system(mesh, at, r, s.fit_offset_and_tilt);
  const Eigen::Vector3d &n0 = q.n0, &t1 = q.t1, &t2 = q.t2;
  const double scale = q.scale;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(q.m, Eigen::ComputeThinU | Eigen::ComputeThinV);
  if (!(singular_ratio(svd) > kMinSingularRatio)) {
    r.status = CurvatureStatus::ill_conditioned;
    r.message = not_determined(n);
    return;
  }
  const Eigen::VectorXd c = svd.solve(q.z);
  // Back to metres: z = A x^2 + ... with x, z in m gives A = a / scale.
  const double A = c[0] / scale, B = c[1] / scale, C = c[2] / scale;
  const double c0 = s.fit_offset_and_tilt ? c[3] * scale : 0.0;
  const double fx = s.fit_offset_and_tilt ? c[4] : 0.0, fy = s.fit_offset_and_tilt ? c[5] : 0.0;

  const double w = std::sqrt(1 + fx * fx + fy * fy);
  Eigen::Matrix2d first, second;
  first << 1 + fx * fx, fx * fy, fx * fy, 1 + fy * fy;
  second << 2 * A, C, C, 2 * B;
  second /= w;
  // Convexity is curvature toward -n0 (the outward side), hence -II.
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(-second, first);
  if (es.info() != Eigen::Success) {
    r.status = CurvatureStatus::ill_conditioned;
    r.message = "the shape operator could not be diagonalized";
    return;
  }
  const Eigen::Vector2d k = es.eigenvalues();  // ascending
  auto lift = [&](const Eigen::Vector2d& v) -> Eigen::Vector3d {
    return (t1 * v[0] + t2 * v[1] + n0 * (fx * v[0] + fy * v[1])).normalized();
  };
  r.k1 = k[1];
  r.k2 = k[0];
  r.normal = ((n0 - fx * t1 - fy * t2) / w).normalized();
  r.d1 = lift(es.eigenvectors().col(1));
  r.d2 = r.normal.cross(r.d1);
  r.origin = at.point + c0 * n0;
  r.status = CurvatureStatus::ok;
}

std::array<std::atomic<CurvatureBackend>, 2>& backends() {
  static std::array<std::atomic<CurvatureBackend>, 2> b{&fit_eigen, nullptr};
  return b;
}

}  // namespace

const char* to_string(CurvatureMethod m) { return m == CurvatureMethod::eigen ? "eigen" : "cgal"; }

const char* to_string(CurvatureStatus s) {
  switch (s) {
    case CurvatureStatus::ok: return "ok";
    case CurvatureStatus::invalid_input: return "invalid_input";
    case CurvatureStatus::off_surface: return "off_surface";
    case CurvatureStatus::too_few_vertices: return "too_few_vertices";
    case CurvatureStatus::ill_conditioned: return "ill_conditioned";
    case CurvatureStatus::method_unavailable: return "method_unavailable";
  }
  return "?";
}

bool curvature_method_from_string(const std::string& s, CurvatureMethod* out) {
  if (s == "eigen") *out = CurvatureMethod::eigen;
  else if (s == "cgal") *out = CurvatureMethod::cgal;
  else return false;
  return true;
}

bool CurvatureSettings::is_valid(std::string* why) const {
  auto fail = [&](const std::string& w) {
    if (why) *why = w;
    return false;
  };
  if (!(std::isfinite(radius) && radius >= 0)) return fail("radius must be finite and >= 0 (0: use vertex_count)");
  if (radius == 0 && vertex_count < 3) return fail("vertex_count must be at least 3 when no radius is given");
  if (jet_degree < 2 || jet_degree > 4) return fail("jet_degree must be 2, 3 or 4 (the Monge form has degree 2)");
  return true;
}

SurfacePoint closest_point(const Mesh& mesh, const Eigen::Vector3d& p) {
  SurfacePoint best;
  best.distance = kInf;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(t, 2));
    const Eigen::Vector3d bc = closest_on_triangle(p, a, b, c);
    const Eigen::Vector3d q = bc[0] * a + bc[1] * b + bc[2] * c;
    const double d = (q - p).norm();
    if (d < best.distance) best = {q, t, bc, d};
  }
  return best;
}

Eigen::Vector3d reference_normal(const Mesh& mesh, const SurfacePoint& at) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (int j = 0; j < 3; ++j) n += at.barycentric[j] * mesh.normals.row(mesh.triangles(at.triangle, j)).transpose();
  if (n.norm() > 1e-12) return n.normalized();
  const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(at.triangle, 0));
  const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(at.triangle, 1));
  const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(at.triangle, 2));
  return (b - a).cross(c - a).normalized();
}

void gather_patch(const Mesh& mesh, const SurfacePoint& at, const Eigen::Vector3d& normal, const CurvatureSettings& s,
                  CurvatureResult& r) {
  const int nv = mesh.vertex_count(), nt = mesh.triangle_count();
  // Vertex -> triangles, compressed rows.
  std::vector<int> start(static_cast<std::size_t>(nv) + 1, 0), tris(static_cast<std::size_t>(3 * nt));
  for (int t = 0; t < nt; ++t)
    for (int j = 0; j < 3; ++j) ++start[static_cast<std::size_t>(mesh.triangles(t, j)) + 1];
  for (int v = 0; v < nv; ++v) start[static_cast<std::size_t>(v) + 1] += start[static_cast<std::size_t>(v)];
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int t = 0; t < nt; ++t)
    for (int j = 0; j < 3; ++j) tris[static_cast<std::size_t>(fill[static_cast<std::size_t>(mesh.triangles(t, j))]++)] = t;

  // Grow from the foot triangle's corners, always taking the nearest vertex
  // on the front next: a Euclidean ball (or k-nearest set) restricted to what
  // is connected to the foot through accepted vertices.
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> front;
  std::vector<char> seen(static_cast<std::size_t>(nv), 0), in_patch(static_cast<std::size_t>(nv), 0);
  auto push = [&](int v) {
    if (seen[static_cast<std::size_t>(v)]) return;
    seen[static_cast<std::size_t>(v)] = 1;
    front.emplace((mesh.vertices.row(v).transpose() - at.point).norm(), v);
  };
  for (int j = 0; j < 3; ++j) push(mesh.triangles(at.triangle, j));
  r.patch.clear();
  r.patch_radius = 0;
  while (!front.empty()) {
    const auto [d, v] = front.top();
    front.pop();
    if (s.radius > 0 ? d > s.radius : static_cast<int>(r.patch.size()) >= s.vertex_count) break;
    if (!(mesh.normals.row(v).dot(normal) > 0)) continue;  // faces away: the far side of an edge, not this surface
    r.patch.push_back(v);
    in_patch[static_cast<std::size_t>(v)] = 1;
    r.patch_radius = d;
    for (int i = start[static_cast<std::size_t>(v)]; i < start[static_cast<std::size_t>(v) + 1]; ++i)
      for (int j = 0; j < 3; ++j) push(mesh.triangles(tris[static_cast<std::size_t>(i)], j));
  }
  r.vertices_used = static_cast<int>(r.patch.size());
  r.patch_area = 0;
  for (int t = 0; t < nt; ++t)
    if (in_patch[static_cast<std::size_t>(mesh.triangles(t, 0))] && in_patch[static_cast<std::size_t>(mesh.triangles(t, 1))] &&
        in_patch[static_cast<std::size_t>(mesh.triangles(t, 2))])
      r.patch_area += triangle_area(mesh, t);
}

double osculating_residual(const Mesh& mesh, const CurvatureResult& r) {
  if (r.patch.empty()) return kNaN;
  double sum = 0;
  for (const int v : r.patch) {
    const Eigen::Vector3d q = mesh.vertices.row(v).transpose() - r.origin;
    const double x = q.dot(r.d1), y = q.dot(r.d2);
    const double e = q.dot(r.normal) + 0.5 * (r.k1 * x * x + r.k2 * y * y);
    sum += e * e;
  }
  return std::sqrt(sum / static_cast<double>(r.patch.size()));
}

void register_curvature_backend(CurvatureMethod m, CurvatureBackend backend) {
  backends()[static_cast<std::size_t>(m)].store(backend);
}

CurvatureResult principal_curvatures(const Mesh& mesh, const Eigen::Vector3d& point, const CurvatureSettings& s) {
  CurvatureResult r;
  r.k1 = r.k2 = r.residual_std = kNaN;
  r.d1 = r.d2 = r.normal = r.origin = r.foot = Eigen::Vector3d::Constant(kNaN);
  auto fail = [&](CurvatureStatus st, std::string why) {
    r.status = st;
    r.message = std::move(why);
    r.k1 = r.k2 = r.residual_std = kNaN;
    r.d1 = r.d2 = r.normal = r.origin = Eigen::Vector3d::Constant(kNaN);
    return r;
  };
  std::string why;
  if (!s.is_valid(&why)) return fail(CurvatureStatus::invalid_input, "invalid settings: " + why);
  if (!point.allFinite()) return fail(CurvatureStatus::invalid_input, "the point is not finite");
  if (mesh.triangle_count() == 0) return fail(CurvatureStatus::invalid_input, "the mesh has no triangles");
  if (mesh.normals.rows() != mesh.vertices.rows()) return fail(CurvatureStatus::invalid_input, "the mesh has no vertex normals");
  const CurvatureBackend backend = backends()[static_cast<std::size_t>(s.method)].load();
  if (!backend)
    return fail(CurvatureStatus::method_unavailable,
                std::string("method '") + to_string(s.method) +
                    "' is not available: build with EIGENHAND_WITH_CGAL=ON, link eigenhand_curvature_cgal and call "
                    "register_cgal_curvature()");

  const SurfacePoint at = closest_point(mesh, point);
  r.foot = at.point;
  r.distance = at.distance;
  gather_patch(mesh, at, reference_normal(mesh, at), s, r);
  if (r.distance > r.patch_radius)
    return fail(CurvatureStatus::off_surface, "the point lies " + std::to_string(r.distance) +
                                                  " m from the mesh, farther than the patch reaches (" +
                                                  std::to_string(r.patch_radius) + " m)");
  // Whatever the method, a patch must determine the quadric of eq. 7.4 (with
  // offset and tilt) before any fit is trusted; fewer than 6 vertices are left
  // to the method to refuse.
  if (r.vertices_used >= 6) {
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(quadric_system(mesh, at, r, true).m);
    if (!(singular_ratio(svd) > kMinSingularRatio)) return fail(CurvatureStatus::ill_conditioned, not_determined(r.vertices_used));
  }
  backend(mesh, at, s, r);
  if (!r.ok()) return fail(r.status, r.message);
  if (!(std::isfinite(r.k1) && std::isfinite(r.k2) && r.d1.allFinite() && r.normal.allFinite()))
    return fail(CurvatureStatus::ill_conditioned, "the fit produced non-finite curvatures");
  r.residual_std = osculating_residual(mesh, r);
  return r;
}

PrincipalRadii principal_radii(const CurvatureResult& r, double flat_ratio, double flat_curvature) {
  const double flat = std::max(flat_curvature, flat_ratio * std::max(std::abs(r.k1), std::abs(r.k2)));
  auto radius = [&](double k) { return std::isnan(k) ? kNaN : std::abs(k) <= flat ? kInf : 1.0 / k; };
  return {radius(r.k1), radius(r.k2)};
}

double angle_to_first_direction(const CurvatureResult& r, const Eigen::Vector3d& direction) {
  const Eigen::Vector3d p = direction - direction.dot(r.normal) * r.normal;
  if (!(p.norm() >= 1e-3 * direction.norm()) || !(p.norm() > 0)) return kNaN;
  return std::atan2(std::abs(p.dot(r.d2)), std::abs(p.dot(r.d1)));
}

}  // namespace eigenhand::geometry
