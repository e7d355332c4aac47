// CGAL::Monge_via_jet_fitting (Cazals & Pouget, "Estimating differential
// quantities using polynomial fitting of osculating jets", CAGD 22, 2005) as
// the cgal method of principal_curvatures. The only file that includes CGAL:
// it is heavy to compile (about 15 s and 1 GB) and GPL-3+.
#include "lib/geometry/curvature_cgal.hpp"

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <vector>

namespace eigenhand::geometry {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Fitting = CGAL::Monge_via_jet_fitting<Kernel>;

// CGAL fits the jet in the PCA frame of the points with the first point as
// origin and evaluates the Monge form above that point. Two passes put that
// point where the result belongs:
//   1. the patch, nearest vertex first, with a Monge form of the jet's own
//      degree; the foot point's height on that surface gives a point `lifted`
//      on the fitted surface above the foot;
//   2. `lifted`, then the patch, with a Monge form of degree 2.
// Evaluated at the nearest vertex instead, a degree-4 jet on an ellipsoid was
// off by up to 1.5 % (the curvature changes over that distance); with the foot
// point itself first (it lies on a flat facet, under the smooth surface by
// about h^2 / (8 R) for edges h), a degree-4 jet on a cylinder was off by 1.3 %.
//
// CGAL's Monge form is z = (k1 x^2 + k2 y^2)/2 + (b0 x^3 + 3 b1 x^2 y + 3 b2 x y^2 + b3 y^3)/6
// + (c0 x^4 + 4 c1 x^3 y + 6 c2 x^2 y^2 + 4 c3 x y^3 + c4 y^4)/24 in the frame
// (d1, d2, n), k1 >= k2, curvature toward +n. Oriented along the outward
// reference normal (comply_wrt_given_normal), a convex point has k < 0 there,
// so the convexity curvatures are -k2 >= -k1, along d2 and d1 respectively.
Eigen::Vector3d eig(const Kernel::Vector_3& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d eig(const Kernel::Point_3& p) { return {p.x(), p.y(), p.z()}; }

double monge_height(const std::vector<double>& c, double x, double y) {
  double z = 0.5 * (c[0] * x * x + c[1] * y * y);
  if (c.size() >= 6) z += (c[2] * x * x * x + 3 * c[3] * x * x * y + 3 * c[4] * x * y * y + c[5] * y * y * y) / 6;
  if (c.size() >= 11)
    z += (c[6] * x * x * x * x + 4 * c[7] * x * x * x * y + 6 * c[8] * x * x * y * y + 4 * c[9] * x * y * y * y +
          c[10] * y * y * y * y) / 24;
  return z;
}

// A sanity bound on CGAL's condition number (of its preconditioned least
// squares, which grows with the degree: good degree-2 patches stay below 30,
// degree-4 patches of 15-17 vertices reached 4e4 and were still within 0.4 %
// on an ellipsoid). Whether the patch determines a surface at all is checked
// before, for both methods alike (principal_curvatures).
constexpr double kMaxCondition = 1e6;

void fit_cgal(const Mesh& mesh, const SurfacePoint& at, const CurvatureSettings& s, CurvatureResult& r) {
  const std::size_t d = static_cast<std::size_t>(s.jet_degree);
  const std::size_t needed = (d + 1) * (d + 2) / 2;
  if (r.patch.size() < needed) {
    r.status = CurvatureStatus::too_few_vertices;
    r.message = "the patch holds " + std::to_string(r.patch.size()) + " vertices; a jet of degree " + std::to_string(d) +
                " needs at least " + std::to_string(needed);
    return;
  }
  std::vector<Kernel::Point_3> points;
  points.reserve(r.patch.size() + 1);
  points.emplace_back(0, 0, 0);  // replaced by the lifted foot point in pass 2
  for (const int v : r.patch) points.emplace_back(mesh.vertices(v, 0), mesh.vertices(v, 1), mesh.vertices(v, 2));
  const Eigen::Vector3d n0 = reference_normal(mesh, at);
  const Kernel::Vector_3 outward(n0.x(), n0.y(), n0.z());

  Fitting first;
  Fitting::Monge_form m1 = first(points.begin() + 1, points.end(), d, d);
  m1.comply_wrt_given_normal(outward);
  const Eigen::Vector3d o1 = eig(m1.origin()), e1 = eig(m1.maximal_principal_direction()),
                        e2 = eig(m1.minimal_principal_direction()), en = eig(m1.normal_direction());
  const double x = (at.point - o1).dot(e1), y = (at.point - o1).dot(e2);
  const Eigen::Vector3d lifted = o1 + x * e1 + y * e2 + monge_height(m1.coefficients(), x, y) * en;
  points[0] = Kernel::Point_3(lifted.x(), lifted.y(), lifted.z());

  Fitting second;
  Fitting::Monge_form monge = second(points.begin(), points.end(), d, 2);
  const double cond = std::max(first.condition_number(), second.condition_number());
  if (!(cond < kMaxCondition) || !lifted.allFinite()) {
    r.status = CurvatureStatus::ill_conditioned;
    r.message = "the patch's " + std::to_string(r.patch.size()) + " vertices do not determine a jet of degree " +
                std::to_string(d) + " (condition number " + std::to_string(cond) + "); use a larger patch";
    return;
  }
  monge.comply_wrt_given_normal(outward);
  r.k1 = -monge.principal_curvatures(1);
  r.k2 = -monge.principal_curvatures(0);
  r.normal = eig(monge.normal_direction()).normalized();
  r.d1 = eig(monge.minimal_principal_direction()).normalized();
  r.d2 = r.normal.cross(r.d1);
  r.origin = eig(monge.origin());
  r.status = CurvatureStatus::ok;
}

}  // namespace

void register_cgal_curvature() { register_curvature_backend(CurvatureMethod::cgal, &fit_cgal); }

CurvatureResult principal_curvatures_cgal(const Mesh& mesh, const Eigen::Vector3d& point, CurvatureSettings s) {
  register_cgal_curvature();
  s.method = CurvatureMethod::cgal;
  return principal_curvatures(mesh, point, s);
}

}  // namespace eigenhand::geometry
