// Distance and collision queries between triangle meshes through FCL
// (BVHModel<OBBRSS>, exact triangle-triangle distance). A CollisionMesh is
// built once and shared read-only between threads; a query takes the two
// bodies' poses in one common frame (here: the hand's base frame).
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <utility>
#include <vector>

#include "lib/geometry/mesh.hpp"

namespace eigenhand::geometry {

class CollisionMesh {
 public:
  CollisionMesh() = default;
  explicit CollisionMesh(const Mesh& mesh);  // an empty mesh gives an empty body (never touches anything)

  bool empty() const { return !bvh_; }
  const Mesh& mesh() const { return mesh_; }
  // Largest distance of a vertex from the mesh frame's origin (0 if empty).
  double radius() const { return radius_; }
  // Axis-aligned bounds of the vertices in the mesh frame (zero if empty).
  const Eigen::Vector3d& lower() const { return lower_; }
  const Eigen::Vector3d& upper() const { return upper_; }
  // The mesh's unique edges (vertex index pairs, smaller first, sorted).
  const std::vector<std::pair<int, int>>& edges() const { return edges_; }
  const void* fcl_geometry() const { return bvh_.get(); }

 private:
  Mesh mesh_;
  Eigen::Vector3d lower_ = Eigen::Vector3d::Zero(), upper_ = Eigen::Vector3d::Zero();
  std::vector<std::pair<int, int>> edges_;
  std::shared_ptr<const void> bvh_;  // fcl::BVHModel<fcl::OBBRSSd>, kept opaque so FCL's headers stay in one file
  double radius_ = 0.0;
};

struct Proximity {
  bool colliding = false;  // the meshes intersect (then distance is 0 and the points mean nothing)
  double distance = 0.0;   // m, >= 0
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero(), point_b = Eigen::Vector3d::Zero();  // nearest points, common frame
  int triangle_a = -1, triangle_b = -1;  // the triangles they lie on
};

// Distance (with nearest points) between a at pose_a and b at pose_b. Either
// empty: distance +infinity.
Proximity proximity(const CollisionMesh& a, const Eigen::Isometry3d& pose_a, const CollisionMesh& b,
                    const Eigen::Isometry3d& pose_b);

// Whether the two meshes intersect (faster than proximity()).
bool collides(const CollisionMesh& a, const Eigen::Isometry3d& pose_a, const CollisionMesh& b,
              const Eigen::Isometry3d& pose_b);

}  // namespace eigenhand::geometry
