// Point queries on a fixed triangle mesh for the planner's energies, which
// ask for the nearest surface point of many points per annealing step: an
// axis-aligned bounding-box tree over the triangles, with
// geometry::closest_point_on_triangle at the leaves (checked against FCL's
// geometry::point_distance in tests/planner), and an inside test by the
// signed crossings of a ray (a winding number, so shells that overlap, as in
// the mug and the airplane, count as one solid). Built once, then read-only
// (thread-safe queries).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "lib/geometry/mesh.hpp"
#include "lib/geometry/oriented_box.hpp"

namespace eigenhand::geometry {

class MeshQuery {
 public:
  MeshQuery() = default;
  explicit MeshQuery(const Mesh& mesh);  // std::invalid_argument if the mesh has no triangles

  // Distance from p to the surface (mesh frame); the nearest point and its
  // triangle if asked (of several at the same distance, the lowest index).
  // `hint`, a triangle index (e.g. the answer for a nearby point), only
  // speeds the search up: the answer is the same with any hint or none.
  double nearest(const Eigen::Vector3d& p, Eigen::Vector3d* point = nullptr, int* triangle = nullptr,
                 int hint = -1) const;
  // Whether p lies inside the solid the (closed, outward-wound) mesh bounds:
  // the signed crossings of a ray from p, each +1 leaving a shell and -1
  // entering one, sum to a positive number.
  bool inside(const Eigen::Vector3d& p) const;
  // Whether the solid box (mesh frame) meets a triangle of the surface: the
  // planner's collision test for box links (geometry/oriented_box.hpp says
  // why it is not FCL's). A box wholly inside the solid meets none.
  bool touches_box(const OrientedBox& box) const;
  // Distance from the solid box (mesh frame) to the surface, with the
  // nearest points (box, surface) and the surface triangle (original index;
  // of several at the same distance, the lowest): the closing's link-object
  // distance for box links (geometry/box_triangle_distance.hpp says why it
  // is not FCL's). `colliding` when a triangle meets the box; a box wholly
  // inside the solid is at the distance of the nearest (inner) surface, as
  // FCL's surface-surface distance has it.
  struct BoxNearest {
    bool colliding = false;
    double distance = 0.0;
    Eigen::Vector3d on_box = Eigen::Vector3d::Zero(), on_surface = Eigen::Vector3d::Zero();
    int triangle = -1;
  };
  // `hint`: a triangle (original index) likely near the box, e.g. the answer
  // of the previous query along a path; its distance is the search's first
  // bound (without one, the first leaf the search reaches gives it). The
  // answer does not depend on it: every triangle within rounding of the
  // least distance is measured, whatever the order.
  BoxNearest nearest_to_box(const OrientedBox& box, int hint = -1) const;
  // Whether the solid box (mesh frame) is provably farther than `limit` from
  // every triangle: each triangle's lower bound (or, where the bounds do not
  // decide, its distance) exceeds the limit by more than a margin of 1e-9
  // relative plus 1e-12 m, so that nearest_to_box(box).distance > limit.
  // False as soon as one triangle is within that (or meets the box). A
  // yes/no question, cheaper than the distance: the search stops at the
  // first triangle that decides it and measures no ties.
  bool box_beyond(const OrientedBox& box, double limit) const;

  // Appends the triangles (original indices, in no particular order) of
  // every leaf whose bounds, placed by `pose` (this mesh's frame into
  // another) and grown by `grow`, meet the axis-aligned box [lo, hi] of that
  // frame: every triangle whose own bounds, placed the same way, meet the
  // box is among them (for `grow` above the rounding of the placement).
  void triangles_near(const Eigen::Isometry3d& pose, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                      double grow, std::vector<int>& out) const;

  const Eigen::Vector3d& lower() const { return lower_; }
  const Eigen::Vector3d& upper() const { return upper_; }
  int triangle_count() const { return static_cast<int>(a_.size()); }

 private:
  struct Node {
    Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
    int left = -1, right = -1;  // children (inner node), or -1
    int first = 0, count = 0;   // leaf: triangles order_[first .. first+count)
  };
  int build(int first, int count);

  std::vector<Eigen::Vector3d> a_, b_, c_;  // triangle corners, in tree order
  std::vector<Eigen::Vector3d> centroid_;
  std::vector<Eigen::Vector3d> normal_;  // unit normal of each triangle (zero if degenerate)
  std::vector<Eigen::Vector3d> tri_lo_, tri_hi_;  // each triangle's axis-aligned bounds
  std::vector<int> id_;  // original triangle index, in tree order
  std::vector<int> tree_index_;  // original triangle index -> tree order
  std::vector<Node> nodes_;
  Eigen::Vector3d lower_ = Eigen::Vector3d::Zero(), upper_ = Eigen::Vector3d::Zero();
};

}  // namespace eigenhand::geometry
