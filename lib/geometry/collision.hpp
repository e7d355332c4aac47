// Distance and collision queries between triangle meshes through FCL
// (BVHModel<OBBRSS>, exact triangle-triangle distance; fcl_backend.hpp), and, when one mesh
// is a box (every shipped hand's links are), through the other's own
// bounding-box tree (MeshQuery::nearest_to_box: the same exact distance at a
// fraction of the cost). A CollisionMesh is built once and shared read-only
// between threads; a query takes the two bodies' poses in one common frame
// (here: the hand's base frame). FCL's tree of a mesh is built the first
// time a query needs it (never, for a box against a mesh).
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "lib/geometry/mesh.hpp"
#include "lib/geometry/mesh_query.hpp"
#include "lib/geometry/oriented_box.hpp"

namespace eigenhand::geometry {

class CollisionMesh {
 public:
  CollisionMesh() = default;
  explicit CollisionMesh(const Mesh& mesh);  // an empty mesh gives an empty body (never touches anything)

  bool empty() const { return mesh_.triangle_count() == 0; }
  const Mesh& mesh() const { return mesh_; }
  // Largest distance of a vertex from the mesh frame's origin (0 if empty).
  double radius() const { return radius_; }
  // Axis-aligned bounds of the vertices in the mesh frame (zero if empty).
  const Eigen::Vector3d& lower() const { return lower_; }
  const Eigen::Vector3d& upper() const { return upper_; }
  // The mesh's unique edges (vertex index pairs, smaller first, sorted).
  const std::vector<std::pair<int, int>>& edges() const { return edges_; }
  // FCL's tree of the mesh (fcl_backend.hpp), built on the first call
  // (thread-safe; copies share it); null if empty.
  const void* fcl_geometry() const;
  // The box the mesh is (geometry::box_of), if it is one; its tree for point
  // and box queries (null if empty).
  const OrientedBox* box() const { return box_ ? &*box_ : nullptr; }
  const MeshQuery* query() const { return query_.get(); }

 private:
  Mesh mesh_;
  Eigen::Vector3d lower_ = Eigen::Vector3d::Zero(), upper_ = Eigen::Vector3d::Zero();
  std::vector<std::pair<int, int>> edges_;
  std::optional<OrientedBox> box_;
  std::shared_ptr<const MeshQuery> query_;
  struct FclTree {
    std::once_flag built;
    std::shared_ptr<const void> tree;  // fcl::BVHModel<fcl::OBBRSSd>, opaque: FCL's headers stay in fcl_backend.cpp
  };
  std::shared_ptr<FclTree> fcl_;  // null if empty
  double radius_ = 0.0;
};

struct Proximity {
  bool colliding = false;  // the meshes intersect (then distance is 0 and the points mean nothing)
  double distance = 0.0;   // m, >= 0
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero(), point_b = Eigen::Vector3d::Zero();  // nearest points, common frame
  int triangle_a = -1, triangle_b = -1;  // the triangles they lie on (-1 on a box's side of a box query)
};

// Distance (with nearest points) between a at pose_a and b at pose_b. Either
// empty: distance +infinity. A box against a mesh goes through the mesh's
// tree (there `colliding` means the solid box meets a triangle; tied nearest
// points, as between parallel faces, may be another pair of the same
// distance than FCL's); anything else through FCL, as proximity_fcl.
// `hint`: for a box against a mesh, a triangle of the mesh likely nearest
// (the previous answer's triangle along a path): a faster search, the same
// answer (MeshQuery::nearest_to_box); ignored otherwise.
Proximity proximity(const CollisionMesh& a, const Eigen::Isometry3d& pose_a, const CollisionMesh& b,
                    const Eigen::Isometry3d& pose_b, int hint = -1);
// Whether a box against a mesh is provably farther apart than `limit`
// (MeshQuery::box_beyond: then proximity(...).distance > limit); false when
// it is not, when neither is a box, or when either is empty. A yes/no
// question, cheaper than the distance.
bool farther_than(const CollisionMesh& a, const Eigen::Isometry3d& pose_a, const CollisionMesh& b,
                  const Eigen::Isometry3d& pose_b, double limit);
// Always through FCL's mesh-mesh distance (the reference in tests).
Proximity proximity_fcl(const CollisionMesh& a, const Eigen::Isometry3d& pose_a, const CollisionMesh& b,
                        const Eigen::Isometry3d& pose_b);

// Whether the two meshes intersect (faster than proximity()).
bool collides(const CollisionMesh& a, const Eigen::Isometry3d& pose_a, const CollisionMesh& b,
              const Eigen::Isometry3d& pose_b);

}  // namespace eigenhand::geometry
