// Grasp pools (format eigenhand-pool/1, docs/conventions.md): the
// purely geometric description of grasps that analysis and design consume.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lib/contact/mesh_soft_contacts.hpp"
#include "lib/contact/soft_finger.hpp"
#include "lib/io/input_limits.hpp"
#include "lib/model/hand_model.hpp"

namespace eigenhand::pool {

struct Contact {
  int link = -1;             // index into HandModel::links
  Eigen::Vector3d position;  // in the link frame, m
  Eigen::Vector3d normal;    // in the link frame, unit, from the link into the object
  double friction = 0.0;
  model::ContactModel model = model::ContactModel::soft;
  double torsion = 0.0;      // soft: max torsional moment / normal force, m
  std::optional<contact::SoftFingerInput> soft_model;  // soft: the geometry and materials `torsion` was derived from
  // soft_model with `object_mesh`: the fit that gives the object's radii
  // (resolve_mesh_soft_contacts below fills them and `torsion`).
  std::shared_ptr<const contact::ObjectMeshFit> object_mesh;
  int line = 0;              // where it stands in the pool file
};

struct Grasp {
  std::string id, object;
  Eigen::VectorXd q;  // posture in the model's dof order
  Eigen::Vector3d object_origin = Eigen::Vector3d::Zero();
  std::optional<double> object_radius;
  std::optional<double> object_mass;  // kg (pool key object_mass): the object's mass, when the pool knows it
  std::vector<Contact> contacts;
  // Joints resting on a mechanical limit (pool key `stops`): (dof, +1) at the
  // joint's upper limit, (dof, -1) at its lower, in the model's dof order.
  // Each adds a one-sided stop torque to the grasp's balance (as
  // analysis::EquilibriumSettings::stops).
  std::vector<std::pair<int, int>> stops;
  int line = 0;
};

struct Pool {
  std::string file;
  std::string design;
  int friction_edges = 8;
  std::vector<Grasp> grasps;
  // What the loader noticed but accepted (a joint exactly at a limit with no
  // stop stated, say): FILE:LINE: text, in file order. Commands print them.
  std::vector<std::string> warnings;
};

// How load_pool reads a pool: the caps it enforces (the defaults are the
// documented ones, lib/io/input_limits.hpp; tests lower them to reach them
// with small files) and whether it checks every contact against its link's
// collision geometry (lib/pool/contact_geometry_check.hpp; on by default,
// `--no-geometry-check` in the commands turns it off).
struct PoolLoadOptions {
  std::uint64_t grasps = io::limits::kMaxGraspsPerPool;
  std::uint64_t contacts_per_grasp = io::limits::kMaxContactsPerGrasp;
  bool check_geometry = true;
};
using PoolCaps = PoolLoadOptions;

// Reads and checks a pool against `model`, grasp by grasp (only one grasp's
// YAML is held at a time), then resolves its mesh-derived soft contacts:
// read_pool followed by resolve_mesh_soft_contacts. Throws io::InputError (FILE:LINE).
Pool load_pool(const std::string& path, const model::HandModel& model, const PoolLoadOptions& options = {});

// The reading alone: no mesh is opened. A soft contact whose object geometry
// is a mesh (`object_mesh`) keeps its fit in Contact::object_mesh, with
// soft_model's object radii unset and torsion 0 until resolved.
Pool read_pool(const std::string& path, const model::HandModel& model, const PoolLoadOptions& options = {});

// Fits every contact's object_mesh (contact::resolve_mesh_soft_contact), each
// mesh loaded once through `meshes`, in file order. Throws io::InputError at
// the pool line of what fails.
void resolve_mesh_soft_contacts(Pool& pool, contact::ObjectMeshes& meshes);

}  // namespace eigenhand::pool
