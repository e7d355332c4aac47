#include "lib/geometry/collision.hpp"

#include "lib/geometry/fcl_backend.hpp"

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace eigenhand::geometry {

CollisionMesh::CollisionMesh(const Mesh &mesh) : mesh_(mesh) {
  if (mesh.triangle_count() == 0) return;
  for (int i = 0; i < mesh.vertex_count(); ++i) radius_ = std::max(radius_, Eigen::Vector3d(mesh.vertices.row(i).transpose()).norm());
  lower_ = mesh.vertices.colwise().minCoeff().transpose();
  upper_ = mesh.vertices.colwise().maxCoeff().transpose();
  edges_.reserve(static_cast<std::size_t>(3 * mesh.triangle_count()));
  for (int t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) edges_.push_back(std::minmax(mesh.triangles(t, k), mesh.triangles(t, (k + 1) % 3)));
  std::sort(edges_.begin(), edges_.end());
  edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
  box_ = box_of(mesh);
  query_ = std::make_shared<const MeshQuery>(mesh);
  fcl_ = std::make_shared<FclTree>();
}

const void *CollisionMesh::fcl_geometry() const {
  if (!fcl_) return nullptr;
  std::call_once(fcl_->built, [&] { fcl_->tree = fcl_backend().build_tree(mesh_); });
  return fcl_->tree.get();
}

namespace {
// b's triangles against the box a (b's side through its tree).
Proximity box_proximity(const OrientedBox &box_a, const Eigen::Isometry3d &pose_a, const CollisionMesh &b,
                        const Eigen::Isometry3d &pose_b, int hint) {
  const MeshQuery::BoxNearest n = b.query()->nearest_to_box(transformed(box_a, pose_b.inverse() * pose_a), hint);
  Proximity p;
  p.colliding = n.colliding;
  if (n.colliding) return p;
  p.distance = n.distance;
  p.point_a = pose_b * n.on_box;
  p.point_b = pose_b * n.on_surface;
  p.triangle_b = n.triangle;
  return p;
}
}  // namespace

Proximity proximity(const CollisionMesh &a, const Eigen::Isometry3d &pose_a, const CollisionMesh &b,
                    const Eigen::Isometry3d &pose_b, int hint) {
  if (!a.empty() && !b.empty()) {
    if (a.box()) return box_proximity(*a.box(), pose_a, b, pose_b, hint);
    if (b.box()) {
      Proximity p = box_proximity(*b.box(), pose_b, a, pose_a, hint);
      std::swap(p.point_a, p.point_b);
      std::swap(p.triangle_a, p.triangle_b);
      return p;
    }
  }
  return proximity_fcl(a, pose_a, b, pose_b);
}

bool farther_than(const CollisionMesh &a, const Eigen::Isometry3d &pose_a, const CollisionMesh &b,
                  const Eigen::Isometry3d &pose_b, double limit) {
  if (a.empty() || b.empty()) return false;
  if (a.box()) return b.query()->box_beyond(transformed(*a.box(), pose_b.inverse() * pose_a), limit);
  if (b.box()) return a.query()->box_beyond(transformed(*b.box(), pose_a.inverse() * pose_b), limit);
  return false;
}

Proximity proximity_fcl(const CollisionMesh &a, const Eigen::Isometry3d &pose_a, const CollisionMesh &b,
                        const Eigen::Isometry3d &pose_b) {
  Proximity p;
  if (a.empty() || b.empty()) {
    p.distance = std::numeric_limits<double>::infinity();
    return p;
  }
  Eigen::Vector3d point_a, point_b;
  int triangle_a = -1, triangle_b = -1;
  const double d = fcl_backend().distance(a.fcl_geometry(), pose_a, b.fcl_geometry(), pose_b, &point_a, &point_b, &triangle_a, &triangle_b);
  if (d <= 0) {
    // FCL reports an intersection of meshes as distance 0 (or -1); confirm it
    // with the collision test, which is exact for triangles.
    p.colliding = collides(a, pose_a, b, pose_b);
    if (p.colliding) return p;
  }
  p.distance = std::max(d, 0.0);
  p.point_a = point_a;
  p.point_b = point_b;
  p.triangle_a = triangle_a;
  p.triangle_b = triangle_b;
  return p;
}

bool collides(const CollisionMesh &a, const Eigen::Isometry3d &pose_a, const CollisionMesh &b,
              const Eigen::Isometry3d &pose_b) {
  if (a.empty() || b.empty()) return false;
  return fcl_backend().collide(a.fcl_geometry(), pose_a, b.fcl_geometry(), pose_b);
}

}  // namespace eigenhand::geometry
