// A design (model::HandModel with its parameter values) and, optionally, an
// object at a pose in the hand's base frame, as a MuJoCo model (MJCF, MuJoCo
// 2.2): the dynamic counterpart of the quasistatic analysis, for validation
// (lib/validate/mujoco_rollout.hpp) and for use in other tools.
//
// What maps to what:
//  - links -> bodies, nested as the kinematic tree; the palm (root) is fixed
//    to the world at the origin, so the world frame is the hand's base frame.
//    Each body's frame is the link frame (pos/quat = the joint origin).
//  - joints -> hinge (revolute) or slide (prismatic) joints about the URDF
//    axis (child frame); fixed joints -> no joint. Spring: `stiffness` k and
//    `springref` rest angle (tau = -k (q - rest), the model's springs);
//    limits -> `range` with limited="true" (stiff limits: solreflimit,
//    solimplimit from the settings, so that a joint pressed on its limit by
//    the tendon stays within ~1e-5 rad of it). Damping and armature are
//    dynamic settings the quasistatic model does not have: they change how
//    the hand moves, not where it comes to rest.
//  - collision: a URDF box, cylinder or sphere -> the same MuJoCo primitive;
//    a link with a mesh -> its merged link mesh (model::load_link_meshes)
//    in convex pieces (convex_decomposition.hpp). The URDF gives no inertials:
//    link masses come from the geoms at `link_density`.
//  - tendons: pulleys (constant moment arms) -> a <fixed> tendon over their
//    joints with coef = radius. MuJoCo's tendon length is then
//    +sum radius q, minus the model's (which shortens by radius q), and a
//    motor with positive force f on it applies coef * f = radius * f at each
//    joint: flexion, the model's J_d' delta. Routing points -> a <spatial>
//    tendon through one <site> per point (length = the model's, the sum of the
//    straight segments); its motor has gear -ratio, because a positive MuJoCo
//    tendon force pushes (torque +(dL/dq)' f) while a tension pulls
//    (-(dL/dq)' delta). A tendon with both gets both, with one motor each.
//  - actuators: every tendon of a model actuator gets its own motor with
//    gear = its ratio (sign as above) and ctrlrange [0, the actuator's force];
//    the rollout gives all motors of an actuator the same control (the
//    actuator's tension). That is the differential exactly: each tendon
//    pulls with ratio x the tension whatever the other fingers do. (A tendon
//    equality constraint would couple the tendons' lengths instead, which is
//    a position-driven coupling, not a differential.)
//  - contacts: friction mu on every geom (MuJoCo takes the larger of two, so
//    all pairs see mu); soft contacts -> condim 4 with torsional friction
//    e_z (the torsion bound |tau_n| <= e_z f_n of conventions.md), pcwf ->
//    condim 3; cone="elliptic" (the soft-finger ellipsoid of the thesis is
//    exactly MuJoCo's elliptic condim-4 cone). Hand geoms never collide with
//    each other (contype/conaffinity), only with the object, as in the
//    quasistatic model.
//  - the object -> a free body ("object") at its pose, as convex pieces of
//    its mesh, with mass and inertia from the mesh's volume at `density`
//    (an explicit <inertial>: the union of overlapping shells counts once).
//  - gravity off unless the settings give it (validation turns it on).
//  - a keyframe "start": the hand at its spring rest clamped to the limits
//    (where the quasistatic closing starts), the object at its pose.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "lib/geometry/mesh.hpp"
#include "lib/model/hand_model.hpp"
#include "lib/validate/convex_decomposition.hpp"

namespace eigenhand::io {
class OutputPlan;
}

namespace eigenhand::validate {

struct MjcfObject {
  geometry::Mesh mesh;  // object frame, metres
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // object frame in the hand's base frame
  double density = 500.0;                                 // kg/m^3
  // Convex pieces and mass properties of `mesh` (decompose()); computed when
  // null. Share one between the exports of many poses of the same object.
  std::shared_ptr<const Decomposition> pieces;
};

struct MjcfSettings {
  // Contacts (the pool's or the closing's: ClosingSettings friction, model, torsion).
  double friction = 0.5;
  std::string contact_model;  // "", "soft" or "pcwf"; "" = the design's
  double torsion = 0.001;     // m, e_z of soft contacts
  double contact_timeconst = 0.004;  // s, solref of contacts (>= 2 timesteps)
  double contact_impedance = 0.99;   // solimp dmin = dmax of contacts
  // Joint limits.
  double limit_timeconst = 0.004;
  double limit_impedance = 0.999;
  // Joint dynamics (no effect on rest postures).
  double joint_damping = 0.002;    // N m s/rad
  double joint_armature = 2e-5;    // kg m^2
  double link_density = 1000.0;    // kg/m^3, links (the URDF gives no inertials)
  // Solver.
  double timestep = 0.001;  // s
  double impratio = 10.0;   // friction-to-normal impedance ratio (less creep, MuJoCo's grasping advice)
  int iterations = 100;
  double tolerance = 1e-10;
  int noslip_iterations = 20;  // friction post-pass that removes most creep (MuJoCo issue 3328)
  double noslip_tolerance = 1e-8;
  bool multiccd = true;  // several contact points per convex pair (a box on a face touches at its corners)
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  DecompositionSettings decomposition;
  // Meshes: "" writes each mesh inline (vertex="..."), one self-contained
  // file; otherwise each mesh becomes the OBJ file PREFIX<name>.obj (a path
  // relative to the MJCF's folder), listed in MjcfExport::files.
  std::string mesh_file_prefix;
  bool IsValid(std::string* why) const;
};

struct MjcfExport {
  std::string xml;
  std::vector<std::pair<std::string, std::string>> files;  // relative path, content (mesh OBJ files)
  // Names the rollout needs: MJCF joint per dof (the model's joint names), and
  // per model actuator the MJCF motors that carry its tension.
  std::vector<std::string> dof_joints;
  std::vector<std::vector<std::string>> actuator_motors;
  std::vector<double> actuator_forces;  // N, the design's
  Eigen::VectorXd start_q;              // hand posture of the keyframe "start"
  bool has_object = false;
  double object_mass = 0;        // kg
  int object_pieces = 0;         // convex pieces in the MJCF
  double object_excess = 0;      // hull excess of the pieces / the object's volume
  std::string contact_model;     // "soft" or "pcwf", as exported
};

// `object` may be null (the hand alone). Throws io::InputError for a URDF
// that cannot be read, std::invalid_argument for bad settings.
MjcfExport export_mjcf(const model::HandModel& model, const std::vector<double>& values, const MjcfObject* object,
                       const MjcfSettings& settings);

// Writes the mesh files (next to `path`) and then the MJCF, each atomically.
void write_mjcf(const MjcfExport& e, const std::string& path);

// Stages the MJCF (already declared to `plan` as an output file `path`) and its
// mesh files, which go to the folder `path`'s folder / `mesh_prefix` (declared
// here: the file names are known only now). publish() writes them together.
void stage_mjcf(io::OutputPlan& plan, const MjcfExport& e, const std::string& path, const std::string& mesh_prefix);

// An OBJ file's text for a mesh (vertices with round-trip precision).
std::string obj_text(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& triangles);

}  // namespace eigenhand::validate
