#include "lib/contact/mesh_soft_contacts.hpp"

#include <cmath>

#include "lib/io/input_error.hpp"

namespace eigenhand::contact {

const geometry::Mesh& ObjectMeshes::mesh_for(const ObjectMeshFit& fit) {
  const auto found = meshes_.find(fit.mesh);
  if (found != meshes_.end()) return found->second;
  geometry::Mesh mesh;
  try {
    mesh = geometry::load_mesh(fit.mesh);
  } catch (const io::InputError& e) {
    fit.mesh_at.fail(e.what());
  }
  return meshes_.emplace(fit.mesh, std::move(mesh)).first->second;
}

double derive_torsion(const SoftFingerInput& in, const io::SourceSpot& soft_model_at) {
  const SoftFingerResult r = soft_finger_model(in);
  if (!r.ok()) soft_model_at.fail(std::string("cannot derive the torsion (") + to_string(r.status) + "): " + r.message);
  return r.torsion;
}

double resolve_mesh_soft_contact(const ObjectMeshFit& fit, ObjectMeshes& meshes, SoftFingerInput& in) {
  const geometry::CurvatureResult r = geometry::principal_curvatures(meshes.mesh_for(fit), fit.point, fit.settings);
  if (!r.ok())
    fit.point_at.fail(std::string("cannot fit the curvature of '") + fit.mesh + "' here (" + geometry::to_string(r.status) +
                      "): " + r.message);
  in.object_radii = geometry::principal_radii(r);
  if (fit.finger_direction) {
    in.angle = geometry::angle_to_first_direction(r, *fit.finger_direction);
    if (std::isnan(in.angle)) fit.direction_at.fail("finger_direction is zero or along the object's surface normal");
  }
  return derive_torsion(in, fit.soft_model_at);
}

}  // namespace eigenhand::contact
