// Every call into FCL (see fcl_backend.hpp). Compiled twice: into the
// library eigenhand_fcl_linked, and into the module the CLI loads
// (cmake/backends.cmake); the table is found under the C name
// eigenhand_fcl_backend in both.
#include "lib/geometry/fcl_backend.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <vector>

namespace eigenhand::geometry {
namespace {
using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

std::shared_ptr<const void> build_tree(const Mesh& mesh) {
  std::vector<fcl::Vector3d> v(static_cast<std::size_t>(mesh.vertex_count()));
  for (int i = 0; i < mesh.vertex_count(); ++i) v[static_cast<std::size_t>(i)] = mesh.vertices.row(i).transpose();
  std::vector<fcl::Triangle> t(static_cast<std::size_t>(mesh.triangle_count()));
  for (int i = 0; i < mesh.triangle_count(); ++i)
    t[static_cast<std::size_t>(i)] = fcl::Triangle(mesh.triangles(i, 0), mesh.triangles(i, 1), mesh.triangles(i, 2));
  auto model = std::make_shared<Bvh>();
  model->beginModel(static_cast<int>(t.size()), static_cast<int>(v.size()));
  model->addSubModel(v, t);
  model->endModel();
  model->computeLocalAABB();
  return model;
}

double distance(const void* a, const Eigen::Isometry3d& pose_a, const void* b, const Eigen::Isometry3d& pose_b,
                Eigen::Vector3d* point_a, Eigen::Vector3d* point_b, int* triangle_a, int* triangle_b) {
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  fcl::DistanceResultd result;
  const fcl::Transform3d ta(pose_a.matrix()), tb(pose_b.matrix());
  const double d = fcl::distance(static_cast<const Bvh*>(a), ta, static_cast<const Bvh*>(b), tb, request, result);
  // Since FCL 0.6 both nearest points are in the common (world) frame for mesh
  // pairs.
  *point_a = result.nearest_points[0];
  *point_b = result.nearest_points[1];
  *triangle_a = static_cast<int>(result.b1);
  *triangle_b = static_cast<int>(result.b2);
  return d;
}

bool collide(const void* a, const Eigen::Isometry3d& pose_a, const void* b, const Eigen::Isometry3d& pose_b) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  const fcl::Transform3d ta(pose_a.matrix()), tb(pose_b.matrix());
  fcl::collide(static_cast<const Bvh*>(a), ta, static_cast<const Bvh*>(b), tb, request, result);
  return result.isCollision();
}

const FclBackend kTable{build_tree, distance, collide};
}  // namespace

#ifndef EIGENHAND_BACKEND_MODULE
// Linked in: the table itself. (The CLI defines fcl_backend() as the loaded
// module's table instead, tools/eigenhand/backend_modules.cpp.)
const FclBackend& fcl_backend() { return kTable; }
#endif

}  // namespace eigenhand::geometry

extern "C" __attribute__((visibility("default"))) const eigenhand::geometry::FclBackend* eigenhand_fcl_backend() { return &eigenhand::geometry::kTable; }
