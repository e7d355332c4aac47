// The contact-distance quality of pre-grasps (thesis §4.1, (4.5)-(4.6)). For
// each desired contact i (a point on the hand with its outward surface
// normal n_i, thesis Figure 4.1) let o_i be the vector from the point to the
// nearest point of the object's surface. Then
//     Delta_i = |o_i| / gamma + (1 - n_i . o_i / |o_i|)          (4.5)
//     Q       = sum_i (1 - Delta_i)                              (4.6)
// with gamma = 0.05 m (the thesis' 50 mm): Q is largest when every desired
// contact sits on the object with its normal facing it. A desired contact on
// the surface (|o_i| = 0) has no direction: its angular term is taken as 0.
// The planner minimizes the energy -Q.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "lib/geometry/mesh_query.hpp"

namespace eigenhand::planner {

constexpr double kContactGamma = 0.05;  // m (the thesis: gamma = 50 with distances in mm)

// (4.5) for one desired contact: o from the point to the object, n unit.
double contact_delta(const Eigen::Vector3d& o, const Eigen::Vector3d& n, double gamma = kContactGamma);

// A lower bound of (4.5) for a desired contact at p with unit normal n when
// the object lies in the box [lo, hi], from the box alone (no search): the
// nearest point x is in the box, so |o| >= b, the box's distance from p (or
// `distance_at_least` if more: a lower bound of |o| known otherwise), and
// n . o <= m = max over the box of n . (x - p); with r the distance from p to
// the box's farthest corner, n . o / |o| <= m / r for m <= 0 and <= m / b
// for m > 0 (capped at 1). 0 when p lies in the box (Delta >= 0 always).
// Less a relative 1e-9: below (4.5) as contact_delta computes it. The
// planner's annealing uses it to reject a neighbour without the search.
double contact_delta_lower_bound(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const Eigen::Vector3d& lo,
                                 const Eigen::Vector3d& hi, double gamma = kContactGamma,
                                 double distance_at_least = 0.0);

// The mesh between pairs of parallel planes across the box's face and body
// diagonals (six and four directions): a lower bound of a point's distance
// to it, tighter than the box's off its edges and corners (a cylinder's box
// corner lies 0.41 radii off the cylinder, its diagonal planes touch it).
class SlabBound {
 public:
  SlabBound() = default;
  explicit SlabBound(const Eigen::MatrixX3d& vertices);
  // max over the directions u of (u.p - max u.v, min u.v - u.p), >= 0: below
  // the distance from p to any point of the vertices' convex hull.
  double distance(const Eigen::Vector3d& p) const;

 private:
  static constexpr int kDirections = 10;
  Eigen::Matrix<double, kDirections, 3> u_ = Eigen::Matrix<double, kDirections, 3>::Zero();  // unit rows
  Eigen::Matrix<double, kDirections, 1> lo_ = Eigen::Matrix<double, kDirections, 1>::Zero(),
                                        hi_ = Eigen::Matrix<double, kDirections, 1>::Zero();
};

struct ContactQuality {
  double q = 0.0;              // (4.6)
  std::vector<double> deltas;  // (4.5) per contact
  std::vector<double> distances;
};

// Q of desired contacts given in the object's frame (points and unit normals).
ContactQuality contact_quality(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& normals,
                               const geometry::MeshQuery& object, double gamma = kContactGamma);

}  // namespace eigenhand::planner
