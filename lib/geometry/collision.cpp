#include "lib/geometry/collision.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace eigenhand::geometry {
namespace {
using Bvh = fcl::BVHModel<fcl::OBBRSSd>;
const Bvh *bvh(const CollisionMesh &m) { return static_cast<const Bvh *>(m.fcl_geometry()); }
}  // namespace

CollisionMesh::CollisionMesh(const Mesh &mesh) : mesh_(mesh) {
  if (mesh.triangle_count() == 0) return;
  std::vector<fcl::Vector3d> v(static_cast<std::size_t>(mesh.vertex_count()));
  for (int i = 0; i < mesh.vertex_count(); ++i) {
    v[static_cast<std::size_t>(i)] = mesh.vertices.row(i).transpose();
    radius_ = std::max(radius_, v[static_cast<std::size_t>(i)].norm());
  }
  lower_ = mesh.vertices.colwise().minCoeff().transpose();
  upper_ = mesh.vertices.colwise().maxCoeff().transpose();
  edges_.reserve(static_cast<std::size_t>(3 * mesh.triangle_count()));
  for (int t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) edges_.push_back(std::minmax(mesh.triangles(t, k), mesh.triangles(t, (k + 1) % 3)));
  std::sort(edges_.begin(), edges_.end());
  edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
  std::vector<fcl::Triangle> t(static_cast<std::size_t>(mesh.triangle_count()));
  for (int i = 0; i < mesh.triangle_count(); ++i)
    t[static_cast<std::size_t>(i)] = fcl::Triangle(mesh.triangles(i, 0), mesh.triangles(i, 1), mesh.triangles(i, 2));
  auto model = std::make_shared<Bvh>();
  model->beginModel(static_cast<int>(t.size()), static_cast<int>(v.size()));
  model->addSubModel(v, t);
  model->endModel();
  model->computeLocalAABB();
  bvh_ = model;
  box_ = box_of(mesh);
  query_ = std::make_shared<const MeshQuery>(mesh);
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

Proximity proximity_fcl(const CollisionMesh &a, const Eigen::Isometry3d &pose_a, const CollisionMesh &b,
                        const Eigen::Isometry3d &pose_b) {
  Proximity p;
  if (a.empty() || b.empty()) {
    p.distance = std::numeric_limits<double>::infinity();
    return p;
  }
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  fcl::DistanceResultd result;
  const fcl::Transform3d ta(pose_a.matrix()), tb(pose_b.matrix());
  const double d = fcl::distance(bvh(a), ta, bvh(b), tb, request, result);
  if (d <= 0) {
    // FCL reports an intersection of meshes as distance 0 (or -1); confirm it
    // with the collision test, which is exact for triangles.
    p.colliding = collides(a, pose_a, b, pose_b);
    if (p.colliding) return p;
  }
  p.distance = std::max(d, 0.0);
  // Since FCL 0.6 both nearest points are in the common (world) frame for mesh
  // pairs.
  p.point_a = result.nearest_points[0];
  p.point_b = result.nearest_points[1];
  p.triangle_a = static_cast<int>(result.b1);
  p.triangle_b = static_cast<int>(result.b2);
  return p;
}

bool collides(const CollisionMesh &a, const Eigen::Isometry3d &pose_a, const CollisionMesh &b,
              const Eigen::Isometry3d &pose_b) {
  if (a.empty() || b.empty()) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  const fcl::Transform3d ta(pose_a.matrix()), tb(pose_b.matrix());
  fcl::collide(bvh(a), ta, bvh(b), tb, request, result);
  return result.isCollision();
}

}  // namespace eigenhand::geometry
