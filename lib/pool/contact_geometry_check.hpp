// The pool loader's geometry check (on by default, PoolLoadOptions): every
// contact lies on its link's collision geometry and its normal points out of
// the link. A contact in mid-air, beyond the end of a link, or with a normal
// into the link describes no grasp the hand can make, yet analysis and
// design would accept it.
//
// Surfaces: each link's collision mesh in its link frame
// (model::load_link_meshes: boxes, cylinders, spheres and mesh files, the
// design's `links: {length:}` stretch applied). For a box and a mesh file the
// mesh is the surface exactly; a cylinder or a sphere is its inscribed
// tessellation (32 sides; an icosahedron subdivided twice), so its link's
// tolerance grows by the tessellation's largest gap to the true surface:
// r (1 - cos(pi / 32)) = 0.0048 r for a cylinder, 0.0178 r for the sphere
// (times the link's stretch when it lengthens the link).
//
// Position: the distance from the contact to the nearest point of the mesh's
// triangles must be at most kContactPositionTolerance (0.1 mm: far above the
// rounding of a pool's numbers and of a writer's root finding, far below a
// link's size) plus that allowance. Normal: it must make an angle below 90
// degrees with the outward normal at the nearest point, i.e. a positive dot
// product with the outward normal of one of the triangles nearest to the
// contact (within 1e-9 m of the least distance: at an edge or a corner any
// face meeting there counts, the normal cone). Tilted normals (a contact
// model's choice) pass; a normal into the link or along its surface does not.
//
// Errors, at the contact's line of the pool file:
//   FILE:LINE: contact N of grasp G is X mm from link L's surface (...)
//   FILE:LINE: contact N of grasp G: its normal points into link L (...)
//   FILE:LINE: contact N of grasp G: link L has no collision geometry (...)
// N counts the grasp's contacts from 1; X has 3 significant digits.
#pragma once

#include <string>
#include <vector>

#include "lib/geometry/mesh.hpp"
#include "lib/model/hand_model.hpp"
#include "lib/pool/pool.hpp"

namespace eigenhand::pool {

inline constexpr double kContactPositionTolerance = 1e-4;  // m

// The check for one pool load: the link meshes are read from the URDF on the
// first contact checked and kept for the rest of the pool.
class ContactGeometryCheck {
 public:
  ContactGeometryCheck(const model::HandModel& m, bool enabled) : model_(m), enabled_(enabled) {}

  // Throws io::InputError(file, contact line, ...) on the first bad contact.
  void check(const std::string& file, const Grasp& g);

 private:
  void load();
  const model::HandModel& model_;
  bool enabled_;
  bool loaded_ = false;
  std::vector<geometry::Mesh> meshes_;
  std::vector<std::vector<Eigen::Vector3d>> triangle_normals_;  // per link, per triangle: unit, outward
  std::vector<double> allowance_;                               // per link: the tessellation's gap, m
  std::vector<double> distances_;                               // per triangle of the link at hand (reused)
};

// Distance from p to the nearest point of triangle (a, b, c).
double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c);

}  // namespace eigenhand::pool
