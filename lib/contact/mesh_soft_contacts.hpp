// Soft contacts whose object geometry comes from a mesh (pool keys
// object_mesh, object_point, ...; pools/README.md): the object's principal
// radii are fitted to the mesh at the contact point (thesis §7.3;
// lib/geometry/curvature.hpp) and e_z then follows from the soft-finger model
// (lib/contact/soft_finger.hpp). A reader records what to fit (ObjectMeshFit)
// without touching any mesh; this step, run after it, loads each mesh once and
// fits.
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>

#include "lib/contact/soft_finger.hpp"
#include "lib/geometry/curvature.hpp"
#include "lib/geometry/mesh.hpp"
#include "lib/io/source_spot.hpp"

namespace eigenhand::contact {

// What to fit for one contact, and where each part stood for error messages.
struct ObjectMeshFit {
  std::string mesh;         // file name, already resolved against the reader's folder
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // the contact point, in the mesh file's own coordinates
  geometry::CurvatureSettings settings;              // the Eigen quadric with offset and tilt; the patch as read
  // The finger's first principal direction in the mesh's coordinates; without
  // it the angle is the one already in the SoftFingerInput.
  std::optional<Eigen::Vector3d> finger_direction;
  io::SourceSpot mesh_at, point_at, direction_at, soft_model_at;
};

// The meshes the fits run on: loaded from their files on first use, one load
// per file name, or given beforehand (a mesh already in memory).
class ObjectMeshes {
 public:
  void add(const std::string& name, geometry::Mesh mesh) { meshes_[name] = std::move(mesh); }
  // The mesh of fit.mesh; a file that cannot be read is an InputError at fit.mesh_at.
  const geometry::Mesh& mesh_for(const ObjectMeshFit& fit);
  std::size_t size() const { return meshes_.size(); }

 private:
  std::map<std::string, geometry::Mesh> meshes_;
};

// Fits the object's radii (and, with a finger direction, the angle) into `in`
// and returns e_z from soft_finger_model(in). Curvatures below 1e-3 of the
// larger one (or 1e-3 1/m) count as flat (geometry::principal_radii). Throws
// io::InputError at the spot of what fails: the point (no fit there), the
// finger direction (along the normal), the soft_model (no torsion model for
// the contact, e.g. a line contact).
double resolve_mesh_soft_contact(const ObjectMeshFit& fit, ObjectMeshes& meshes, SoftFingerInput& in);

// e_z of `in` by soft_finger_model; a contact the model cannot describe is an
// InputError at `soft_model_at` ("cannot derive the torsion (status): why").
double derive_torsion(const SoftFingerInput& in, const io::SourceSpot& soft_model_at);

}  // namespace eigenhand::contact
