// Oriented boxes: exact overlap tests of a solid box with a triangle, another
// box or (conservatively, for pruning a bounding-volume tree) an axis-aligned
// box, by the separating axis theorem.
//
// Why these are written here rather than left to FCL: every shipped hand's
// links are URDF <box> elements, and the planner asks "does this link meet
// the object?" some 10^5 times per second. FCL answers it as mesh against
// mesh, walking pairs of OBBRSS nodes of both trees; one box tested against
// the object's tree (geometry::MeshQuery::touches_box) does a fraction of the
// work. The tests (tests/geometry/test_oriented_box.cpp) check every answer
// against FCL's triangle-mesh collision.
//
// Semantics: the box is a solid. A triangle (or box) lying wholly inside it
// overlaps it, where FCL, which intersects surfaces, reports no collision.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "lib/geometry/mesh.hpp"

namespace eigenhand::geometry {

struct OrientedBox {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // columns: the box's unit axes (orthonormal)
  Eigen::Vector3d half = Eigen::Vector3d::Zero();      // half extents along them, >= 0
};

// The box moved by t (its frame to another).
OrientedBox transformed(const OrientedBox& box, const Eigen::Isometry3d& t);

// The box a mesh is, if it is one: 8 vertices at the corners of a box with
// edges longer than zero, whatever its orientation (a URDF <box> under any
// <origin>) and triangulation. Tolerance: 1e-9 of the box's diagonal.
std::optional<OrientedBox> box_of(const Mesh& mesh);

// Whether the solid box and the triangle abc share a point (13 axes).
bool overlaps(const OrientedBox& box, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);
// Whether the two solid boxes share a point (15 axes).
bool overlaps(const OrientedBox& x, const OrientedBox& y);
// False only if the box and the axis-aligned box [lo, hi] are disjoint (6 of
// the 15 axes: may say true for boxes that only nearly meet).
bool may_overlap(const OrientedBox& box, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

}  // namespace eigenhand::geometry
