// The calls into FCL, reached through one table of functions: in a program
// linked with eigenhand's libraries the table is FCL's own code
// (lib/geometry/fcl_backend.cpp, linked in); the eigenhand CLI loads that
// code as a module the first time it needs it instead (cmake/backends.cmake), so
// that a command that never asks FCL does not pay for loading FCL (about
// 6 ms of each start on the 2-core reference machine: docs/benchmarks.md).
#pragma once

#include <Eigen/Geometry>
#include <memory>

#include "lib/geometry/mesh.hpp"

namespace eigenhand::geometry {

struct FclBackend {
  // FCL's bounding-volume tree (BVHModel<OBBRSS>) of a mesh with triangles;
  // opaque to its users.
  std::shared_ptr<const void> (*build_tree)(const Mesh& mesh);
  // FCL's mesh-mesh distance between the trees a and b at their poses, with
  // the nearest points (common frame) and the triangles they lie on. FCL
  // reports intersecting meshes as a distance <= 0.
  double (*distance)(const void* a, const Eigen::Isometry3d& pose_a, const void* b, const Eigen::Isometry3d& pose_b,
                     Eigen::Vector3d* point_a, Eigen::Vector3d* point_b, int* triangle_a, int* triangle_b);
  // Whether the meshes intersect (FCL's exact triangle test).
  bool (*collide)(const void* a, const Eigen::Isometry3d& pose_a, const void* b, const Eigen::Isometry3d& pose_b);
};

// The table (linked in, or loaded on the first call: see above). Throws
// std::runtime_error when it is to be loaded and cannot be.
const FclBackend& fcl_backend();

}  // namespace eigenhand::geometry
