// The CGAL jet-fitting method of principal_curvatures (curvature.hpp), in the
// optional target eigenhand_curvature_cgal. That target links CGAL's
// Monge_via_jet_fitting, which is GPL-3+: whatever links it is distributed
// under the GPL. No CGAL type appears here.
#pragma once

#include "lib/geometry/curvature.hpp"

namespace eigenhand::geometry {

// Makes CurvatureMethod::cgal reachable through principal_curvatures. Called
// explicitly (not from a static initializer, which a static library drops
// when nothing else of its object file is referenced). Idempotent, thread-safe.
void register_cgal_curvature();

// The method itself, for callers that want it without the registry: same
// input, same result as principal_curvatures with method = cgal.
CurvatureResult principal_curvatures_cgal(const Mesh& mesh, const Eigen::Vector3d& point, CurvatureSettings s);

}  // namespace eigenhand::geometry
