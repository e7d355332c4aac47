// The nearest surface point of a triangle mesh, for the planner's contact
// energy (planner/grasp_planner.hpp), which asks it for 15-18 points per
// annealing state. The answer is MeshQuery::nearest's, bit for bit (the
// distance and the nearest point; tested on the shipped objects), found with
// less work. The triangle is MeshQuery's too, except where several lie at
// exactly the same distance: this search always reports the lowest index,
// where MeshQuery's plane test can skip a tie when p lies on the surface.
// How:
//   - a tree of four children per node (a binary median-split tree with
//     every other level folded in), the four child boxes measured at once;
//   - at the leaves (four triangles each) the distance to all four
//     triangles at once in single precision (the projection onto the plane
//     when it falls inside, else the nearest of the three edges), a screen:
//     only triangles the screen places within a margin of the best distance
//     so far get MeshQuery's exact double-precision closest point
//     (geometry::closest_point_on_triangle), which alone decides.
// Why this keeps the answer: single-precision coordinates are taken relative
// to the mesh's box centre, boxes are rounded outward, and the margin,
// 1e-5 of (the mesh's box diagonal + the point's distance from its centre),
// is some 100 times what float rounding (relative 6e-8) can make of
// distances of that size; a triangle or box is skipped only when its
// screened distance exceeds the best exact one by more than the margin, so
// every triangle that could hold the least (distance, index) is measured
// exactly, as MeshQuery measures it. (The planner uses the triangle only as
// the next search's hint, which changes no answer.) Built once, then read-only
// (thread-safe queries). Points must be finite.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "lib/geometry/mesh.hpp"

namespace eigenhand::geometry {

class NearestPointTree {
 public:
  NearestPointTree() = default;
  explicit NearestPointTree(const Mesh& mesh);  // std::invalid_argument if the mesh has no triangles

  // As MeshQuery::nearest: distance from p to the surface, the nearest point
  // and its triangle (original index; of several at the same distance, the
  // lowest). `hint`, a triangle index, only gives the search a first bound.
  double nearest(const Eigen::Vector3d& p, Eigen::Vector3d* point = nullptr, int* triangle = nullptr,
                 int hint = -1) const;

  int triangle_count() const { return static_cast<int>(a_.size()); }

  using Float4 = float __attribute__((vector_size(16)));

 private:
  struct Node {  // four children: boxes (lanes), each a node index (>= 0) or ~leaf index
    Float4 lo[3], hi[3];
    int child[4];
  };
  struct Leaf {  // up to four triangles (lanes; unused lanes repeat the last)
    Float4 a[3], e0[3], e1[3], n[3];  // corner a (relative to centre_), b - a, c - a, unit normal
    Float4 d00, d01, d11, inv_det;    // e0.e0, e0.e1, e1.e1, 1 / (d00 d11 - d01^2) (0: degenerate)
    Float4 inv00, inv11, inv22;       // 1 / |e0|^2, 1 / |e1|^2, 1 / |c - b|^2 (0 for a zero edge)
    Float4 exact;                     // lanes always measured exactly (degenerate triangles): 1, else 0
    int first = 0, count = 0;         // triangles first .. first + count, in tree order
  };
  struct Search;

  int build_binary(std::vector<int>& order, int first, int count, std::vector<std::array<int, 4>>& binary,
                   std::vector<Eigen::Vector3d>& lo, std::vector<Eigen::Vector3d>& hi) const;
  int fold(int b, const std::vector<std::array<int, 4>>& binary, const std::vector<Eigen::Vector3d>& lo,
           const std::vector<Eigen::Vector3d>& hi);
  int make_leaf(int first, int count);
  void search_leaf(const Leaf& leaf, const Eigen::Vector3d& p, const Float4 pf[3], Search& s) const;

  std::vector<Eigen::Vector3d> a_, b_, c_;  // triangle corners, in tree order
  std::vector<int> id_;                      // original triangle index, in tree order
  std::vector<int> tree_index_;              // original triangle index -> tree order
  std::vector<Node> nodes_;
  std::vector<Leaf> leaves_;
  int root_ = 0;  // node index, or ~leaf index for a mesh of one leaf
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  double diagonal_ = 0.0;
};

}  // namespace eigenhand::geometry
