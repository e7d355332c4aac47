// Contact regions between two meshes that touch. A distance query gives one
// pair of nearest points, but a flat link face on a flat or cylindrical
// object touches along a segment or a polygon, and one point in place of it
// puts a moment into the grasp that is not there (a cylinder lying on the
// palm would tip about its single contact point). The region is sampled on
// the features of both meshes (vertices and points along edges) that lie
// within `band` of the other mesh, among those inside the first mesh's bounds
// grown by the band; the samples are reduced to the corners of their convex
// hull in the tangent plane, which span the same contact wrenches as the
// whole region for a common normal, and of those to the few that shape it
// (at most max_points; a corner closer than `merge` to the polygon of the
// others is dropped).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "lib/geometry/collision.hpp"

namespace eigenhand::geometry {

struct PatchSettings {
  double band = 1e-4;    // m: a sample this close to the other mesh touches it
  int edge_samples = 4;  // points per mesh edge (besides its ends)
  int max_points = 8;    // corners kept at most
  double merge = 1e-3;   // m: a region smaller than this stays one point; a corner this close to the others' polygon is dropped
  // Samples on a's edges are tested only against b's triangles near each
  // edge, up to the first within the band, and every sample skips the
  // triangles whose planes lie beyond the band (or, for the nearest point
  // on a of a sample on b, beyond the nearest so far): the same samples and
  // points (off: every sample against every triangle, the plain scan).
  bool pruned = true;
  // b's triangles near a found through b's tree (MeshQuery::triangles_near)
  // instead of screening every one: the same triangles, in the same order
  // (off: every triangle screened, the plain scan).
  bool tree = true;
};

// Points on mesh a (common frame) where a touches b, seeded by the nearest
// points of proximity(). Always holds at least the seed's point_a.
std::vector<Eigen::Vector3d> contact_patch(const CollisionMesh& a, const Eigen::Isometry3d& pose_a,
                                           const CollisionMesh& b, const Eigen::Isometry3d& pose_b,
                                           const Proximity& seed, const Eigen::Vector3d& normal,
                                           const PatchSettings& s);

// Squared distance from p to the axis-aligned box [lo, hi] (0 inside);
// branch-free, inline: the hot loop of the mesh queries' tree descents.
inline double box_distance2(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
}

// The point of triangle abc nearest to p.
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c);

// Distance from point p (common frame) to mesh m at pose (FCL).
double point_distance(const CollisionMesh& m, const Eigen::Isometry3d& pose, const Eigen::Vector3d& p,
                      Eigen::Vector3d* nearest = nullptr);

}  // namespace eigenhand::geometry
