// Principal curvatures of a triangle mesh at a surface point: the local
// surface of thesis eq. 7.4, z = A x^2 + B y^2 + C x y in the tangent frame,
// fitted by least squares to the mesh vertices around the point (thesis §7.3),
// then diagonalized into k1 >= k2 and their directions. lib/contact/
// soft_finger takes the principal radii (principal_radii below).
//
// Two methods behind one call:
//   eigen  plain Eigen least squares in the tangent frame of the interpolated
//          vertex normal (curvature_eigen.cpp, always built);
//   cgal   CGAL::Monge_via_jet_fitting, a degree-2 or degree-4 jet in the
//          PCA frame, Monge form of degree 2 (curvature_cgal.cpp, target
//          eigenhand_curvature_cgal: GPL-3+, optional). It is reachable here
//          once register_cgal_curvature() (curvature_cgal.hpp) has run;
//          before that, or in a build without CGAL, the status is
//          method_unavailable.
// No CGAL type appears in this header.
//
// Accuracy (tests/geometry/test_curvature.cpp). A quadric, by either method,
// misses the surface's quartic terms: on a sphere it returns k (1 + (rho k)^2 / 4)
// for a patch of radius rho (0.6 % at rho = 0.15 R); keep rho k small, and
// smaller still where the curvature changes fast (ellipsoid: rho k1 = 0.08
// for 0.5 %). A degree-4 jet has no such bias (4e-5) but amplifies noise.
// Vertex noise sigma gives each curvature an RMS error of about
// 9.8 sigma / (sqrt(N) rho^2) with N patch vertices: the patch trades bias
// (grows as rho^2) against noise (falls as rho^-3 at fixed vertex density).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lib/geometry/mesh.hpp"
#include "lib/geometry/principal_radii.hpp"

namespace eigenhand::geometry {

enum class CurvatureMethod { eigen, cgal };
enum class CurvatureStatus {
  ok,
  invalid_input,       // CurvatureSettings::is_valid failed, a non-finite point, or a mesh without triangles
  off_surface,         // the point is farther from the mesh than the patch reaches: the fit would describe another place
  too_few_vertices,    // the patch holds fewer vertices than the fit has unknowns
  ill_conditioned,     // the patch's vertices do not determine a quadric (collinear, on two lines, on one ring)
  method_unavailable,  // cgal asked for, but not built or not registered
};
const char* to_string(CurvatureMethod m);
const char* to_string(CurvatureStatus s);
bool curvature_method_from_string(const std::string& s, CurvatureMethod* out);

struct CurvatureSettings {
  CurvatureMethod method = CurvatureMethod::eigen;
  // The patch: the vertices reached from the triangle under the point by
  // walking mesh edges, nearest first (Euclidean distance to that foot
  // point), skipping vertices whose normal faces away from the foot's. With
  // radius > 0, every such vertex within `radius` (m); otherwise the
  // `vertex_count` nearest. The walk keeps the far side of a thin wall out.
  double radius = 0.0;
  int vertex_count = 40;
  // eigen: also fit a constant and linear terms, z = c0 + c1 x + c2 y + eq. 7.4.
  // They absorb the offset of the foot point (on a flat facet, under the smooth
  // surface) and the error of the interpolated normal; without them the fit is
  // eq. 7.4 itself, through the foot point, and inherits both errors.
  bool fit_offset_and_tilt = true;
  // cgal: degree of the jet (2, 3 or 4). 4 removes the quartic bias of a quadric
  // on a large patch (see tests/geometry/test_curvature.cpp) at the price of
  // more variance under noise and a patch of at least 15 vertices.
  int jet_degree = 2;

  bool is_valid(std::string* why) const;
};

struct CurvatureResult {
  CurvatureStatus status = CurvatureStatus::invalid_input;
  std::string message;  // empty when ok
  // Convexity curvatures, 1/m, k1 >= k2: positive where the surface bends away
  // from its outward normal (a ball of radius R: k1 = k2 = 1/R), negative where
  // it is concave (the inside of a bowl). NaN unless ok.
  double k1 = 0, k2 = 0;
  // Unit vectors: d1, d2 the principal directions of k1, k2 (tangent), normal
  // the outward normal of the fitted surface, with (d1, d2, normal)
  // right-handed. The sign of d1 is arbitrary; at an umbilic (sphere) d1 is any
  // tangent direction.
  Eigen::Vector3d d1, d2, normal;
  Eigen::Vector3d origin;  // the point of the fitted surface above `foot`, where k1, k2 hold
  Eigen::Vector3d foot;    // the point of the mesh nearest to the query point
  double distance = 0;     // from the query point to `foot`, m
  // Fit quality as in thesis §7.3: RMS over the patch vertices of the distance
  // (along `normal`) to the osculating quadric z = -(k1 x^2 + k2 y^2)/2 in the
  // (d1, d2, normal) frame at `origin`, m. The same definition for both methods.
  double residual_std = 0;
  double patch_area = 0;     // total area of the triangles with all three vertices in the patch, m^2
  double patch_radius = 0;   // largest distance of a patch vertex from `foot`, m
  int vertices_used = 0;
  std::vector<int> patch;    // the patch's vertex indices, nearest first
  bool ok() const { return status == CurvatureStatus::ok; }
};

// The one entry point: validates the settings, finds the patch, runs the
// chosen method. Never throws for bad geometry or settings: the status says
// what went wrong.
CurvatureResult principal_curvatures(const Mesh& mesh, const Eigen::Vector3d& point, const CurvatureSettings& s);

// Principal radii for lib/contact/soft_finger, {1/k1, 1/k2} (so radii[0] <=
// radii[1] for a convex point, and radii[0] belongs to d1): +infinity where
// |k| <= max(flat_curvature, flat_ratio * max(|k1|, |k2|)). A fit does not
// resolve curvatures that small: on noise-free cylinders the axial k2 came out
// up to 1.6e-4 k1 either side of zero, and the wrong sign turns a line contact
// into an interpenetration or a huge finite ellipse. flat_curvature (1/m,
// radii beyond 1 km) covers planes, where k1 and k2 are both ~0.
PrincipalRadii principal_radii(const CurvatureResult& r, double flat_ratio = 1e-3, double flat_curvature = 1e-3);

// Angle (rad, in [0, pi/2], all soft_finger needs since it enters as cos 2a)
// between `direction` projected on the tangent plane and d1. NaN if the
// projection is shorter than 1e-3 |direction| (direction along the normal).
double angle_to_first_direction(const CurvatureResult& r, const Eigen::Vector3d& direction);

// ---- Building blocks shared by the two methods ----

// Nearest point of the mesh to p (brute force over all triangles, O(M)).
struct SurfacePoint {
  Eigen::Vector3d point;
  int triangle = -1;
  Eigen::Vector3d barycentric;  // weights of the triangle's three vertices
  double distance = 0;
};
SurfacePoint closest_point(const Mesh& mesh, const Eigen::Vector3d& p);

// The vertex normals of at.triangle interpolated with its barycentric
// weights, normalized (the triangle's own normal if they cancel): the outward
// side both methods orient their fit by.
Eigen::Vector3d reference_normal(const Mesh& mesh, const SurfacePoint& at);

// The patch of settings' radius or vertex_count around `at` (see
// CurvatureSettings), nearest first; `normal` is the reference normal for the
// facing test. Fills result.patch, vertices_used, patch_radius, patch_area.
void gather_patch(const Mesh& mesh, const SurfacePoint& at, const Eigen::Vector3d& normal, const CurvatureSettings& s,
                  CurvatureResult& result);

// residual_std of result (see above) from its patch, origin, frame and k1, k2.
double osculating_residual(const Mesh& mesh, const CurvatureResult& result);

// A method: fills k1, k2, d1, d2, normal, origin, residual_std and the status
// of a result whose foot, distance and patch are already set.
using CurvatureBackend = void (*)(const Mesh& mesh, const SurfacePoint& at, const CurvatureSettings& s,
                                  CurvatureResult& result);
void register_curvature_backend(CurvatureMethod m, CurvatureBackend backend);

}  // namespace eigenhand::geometry
