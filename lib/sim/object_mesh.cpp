#include "lib/sim/object_mesh.hpp"

#include "lib/geometry/mesh_closure.hpp"
#include "lib/io/input_error.hpp"

namespace eigenhand::sim {

geometry::Mesh load_object_mesh(const std::string& path, const ObjectMeshOptions& o) {
  geometry::Mesh m = geometry::load_mesh(path);
  geometry::scale_mesh(m, o.scale);
  const Eigen::Vector3d size = m.vertices.colwise().maxCoeff() - m.vertices.colwise().minCoeff();
  if (!(size.minCoeff() > 0)) throw io::InputError(path, 0, "the object mesh is flat (its bounding box has no volume)");
  const geometry::MeshClosure closure = geometry::mesh_closure(m);
  const std::string problem = geometry::closure_problem(closure);
  if (problem.empty()) return m;
  if (!o.allow_open)
    throw io::InputError(path, 0, "object mesh: " + problem +
                                      ": it does not bound a solid the right way round (close and orient it, or pass "
                                      "--allow-open-mesh to use it as it is)");
  // The closing's distance queries need only triangles; what needs a solid does not hold.
  if (o.warn)
    o.warn(path + ": object mesh: " + problem + "; used as it is (--allow-open-mesh): " +
         (closure.closed() ? "contact normals taken from it point into the object"
                           : "the closing still runs on its triangles, but its volume, and what depends on it "
                             "(the object's mass and centre in validation), is not defined"));
  return m;
}

}  // namespace eigenhand::sim
