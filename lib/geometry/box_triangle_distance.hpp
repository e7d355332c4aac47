// Exact distance between a solid oriented box and a triangle, with the
// nearest points: the leaf test of MeshQuery::nearest_to_box, which answers
// the closing's link-object distance for box links (every shipped hand's).
//
// Why not FCL: FCL answers the same question as mesh against mesh (the box's
// 12 triangles against the object's tree, OBBRSS node pairs, then
// triangle-triangle distances), which took two thirds of a candidate closing
// (`eigenhand bench candidates`). tests/geometry/test_box_distance.cpp checks
// this against FCL's mesh-mesh distance on seeded random cases and against
// hand-derived ones.
//
// Method: two disjoint convex polytopes are nearest at a pair of features
// whose closest points can be taken at a vertex of one of them or on an edge
// of each (a face-face or edge-face minimum is also attained at a vertex or
// an edge pair of its boundary). So the distance is the least of: each
// triangle vertex to the box (a clamp in the box's frame), each box corner to
// the triangle, and each of the 12 box edges to each of the 3 triangle
// edges (segment-segment). Overlap is decided first, by the separating axis
// test (geometry::overlaps). Before all that, a triangle that lies wholly in
// one outer region of the box (beyond one face, one edge or one corner: the
// usual case for a small triangle of a tessellated object) is measured in
// closed form for that region.
#pragma once

#include <Eigen/Core>
#include <limits>

#include "lib/geometry/oriented_box.hpp"

namespace eigenhand::geometry {

struct BoxTriangleDistance {
  bool overlapping = false;  // the solid box and the triangle share a point (distance 0, points unset)
  bool beyond = false;       // farther than the caller's `beyond` bound: distance is then only a lower bound, points unset
  double distance = 0.0;     // >= 0
  Eigen::Vector3d on_box = Eigen::Vector3d::Zero(), on_triangle = Eigen::Vector3d::Zero();  // box's frame's parent
};

// `beyond`: a triangle that a separating axis (a box axis crossed with a
// triangle edge), or the bounds of its feature pairs, show to be farther
// than this is not measured exactly (a nearest-triangle search passes its
// best distance so far). Within it the answer is exact, the same bit for bit
// as box_triangle_distance_unpruned's.
BoxTriangleDistance box_triangle_distance(const OrientedBox& box, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c,
                                          double beyond = std::numeric_limits<double>::infinity());

// The same with the corners also given in the box's frame (v[k] =
// box.axes^T (corner k - box.centre), as the caller may already have them).
BoxTriangleDistance box_triangle_distance(const OrientedBox& box, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c, const Eigen::Vector3d (&v)[3], double beyond);

// The same comparing every feature pair (no pair left out on the gap
// between its bounds): the reference the faster path is held to, bit for
// bit, within `beyond` (tests/geometry/test_box_distance_pruned.cpp).
BoxTriangleDistance box_triangle_distance_unpruned(const OrientedBox& box, const Eigen::Vector3d& a,
                                                   const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                                   double beyond = std::numeric_limits<double>::infinity());

// Closest points of the segments p0-p1 and q0-q1 (either may be a point):
// squared distance; s, t the parameters along them in [0, 1].
double segment_segment_closest(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                               const Eigen::Vector3d& q1, double* s, double* t);

}  // namespace eigenhand::geometry
