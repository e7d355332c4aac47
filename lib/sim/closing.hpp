// Quasistatic grasp execution for underactuated compliant hands (thesis §6.3,
// Algorithm 2). The hand's actuation rises from zero to the design's level,
// every actuator at the same fraction s of its force. At each level, the
// joints that still move freely sit at the equilibrium of tendon and springs,
// k_i (q_i - q0_i) = tau_i(q, s), found by Newton's method (a free finger
// thus follows its analytic posture); a joint past its limit rests on it. A
// link that comes within `contact_tolerance` of the object and whose motion
// presses into it touches it (a link within the tolerance that moves away,
// such as a fingertip curling off the face it met on approach, goes on): that
// link and every joint between it and the palm stop (the object is fixed and
// rigid), while the joints beyond keep closing (passive adaptation). Motion
// between levels is checked by conservative advancement: no point of a link
// moves farther than the link's last measured distance to the object minus
// half the tolerance, so a link never enters the object (motion bounds from
// each joint's distance to the link geometry, see closing.cpp).
//
// At every new contact the per-grasp QP is solved at the current tension for
// the joints that carry contact forces; as in Algorithm 2, slip or an
// unbalanced wrench above `unbalance_limit` ends the closing as unstable.
// Closing ends when every joint has stopped or the actuation reaches its
// level; the final QP is solved at the design's actuator force over every
// joint, those at a limit on their stops (as `eigenhand analyze` solves the
// written pool), and the GWS epsilon of the final contacts prunes grasps
// below `min_epsilon`.
#pragma once

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <limits>
#include <string>
#include <vector>

#include "lib/analysis/equilibrium.hpp"
#include "lib/geometry/collision.hpp"
#include "lib/blocks/grasp_blocks.hpp"
#include "lib/model/hand_model.hpp"
#include "lib/pool/pool.hpp"

namespace eigenhand::sim {

// The hand's links as collision bodies (indexed like model.links) plus the
// bounds that conservative advancement needs. Built once per design.
struct HandGeometry {
  std::vector<geometry::CollisionMesh> links;
  // reach(j, l): an upper bound on the distance from the axis of dof j to any
  // point of link l (0 unless dof j moves link l); for a prismatic dof, 1.
  Eigen::MatrixXd reach;
};
HandGeometry make_hand_geometry(const model::HandModel& model, std::vector<geometry::Mesh> link_meshes);

// A force on the object besides the contacts: `force` (N, base frame) at
// `point` (object frame, e.g. its centre of mass).
struct ObjectLoad {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

struct ClosingSettings {
  double contact_tolerance = 1e-4;  // m: a link this close to the object touches it
  double max_joint_step = 0.05;     // rad between equilibrium samples (path accuracy)
  // Largest unbalanced wrench ||(f, tau/rho)|| allowed at a contact event
  // during closing, as a fraction of the largest actuator force.
  double unbalance_limit = 0.2;
  double min_epsilon = 0.05;  // GWS epsilon below which a final grasp is pruned (thesis §6.3)
  // Contacts the closing creates: friction, model (empty: the design's), e_z.
  double friction = 0.5;
  std::string contact_model;  // "", "pcwf" or "soft"
  double torsion = 0.001;     // m, soft contacts
  int friction_edges = 8;
  // Edges of the cones in the GWS that prunes the final grasp (epsilon). The
  // 6-D hull is most of a closing's cost and grows fast with its points;
  // cones of fewer edges are inscribed in those of more, so this epsilon is
  // a lower bound of the finer one's and pruning with it never keeps a grasp
  // the finer cones would prune. Measured on 24 mug candidates (soft
  // contacts): 4 edges gave the same outcomes as 8 in 45% of the time.
  int gws_friction_edges = 4;
  // A touching link gets the corners of its contact region (lib/geometry/
  // contact_patch.hpp), all with the first contact's normal; off: one point.
  bool contact_patches = true;
  int max_steps = 20000;  // advancement steps before giving up (status step_limit)
  int max_newton_iterations = 50;
  bool trace = false;  // keep every accepted step in ClosingResult::trace
  // The object is held in place while the hand closes, as the thesis closes
  // its dexterous hands (GraspIt's "close all fingers"): a contact event
  // whose forces are infeasible or too unbalanced stops the touching link's
  // joints only, not the closing; the final grasp is judged as always. Off:
  // such an event ends the closing (closing_slip, closing_unbalanced), the
  // quasistatic verdict for an object that is free to move.
  bool hold_object = false;
  // Also take the GWS epsilon of a final grasp that did not balance (status
  // stays unbalanced): the design search's surrogate scores a near-balanced
  // grasp only if balancing would not leave it pruned. Off by default: the
  // hull is the larger part of a closing's cost.
  bool epsilon_when_unbalanced = false;
  analysis::EquilibriumSettings qp;
  // Loads to test the final grasp against, each alone: the final QP again
  // with the load as its external wrench (ClosingResult::load_qp), the
  // quasistatic counterpart of pulling the object with its weight in turn
  // along several directions (validate --table). Not run when the final QP
  // has no feasible forces (a load changes only its objective).
  std::vector<ObjectLoad> loads;
  // Loads whose capacity to find, each alone, when the final QP balances:
  // the largest multiple of the load the final grasp still balances
  // (analysis::load_capacity, up to capacity_limit, to capacity_tolerance;
  // ClosingResult::load_capacity). About a dozen QPs each.
  std::vector<ObjectLoad> capacity_loads;
  double capacity_limit = 1024.0, capacity_tolerance = 1e-2;
  bool IsValid(std::string* why) const;
};

enum class ClosingStatus {
  stable,              // final QP balanced, epsilon >= min_epsilon
  unbalanced,          // final QP feasible with a net wrench
  slip,                // final QP infeasible
  closing_slip,        // a contact event during closing had no feasible forces
  closing_unbalanced,  // a contact event during closing left more than unbalance_limit
  low_epsilon,         // balanced, but GWS epsilon < min_epsilon (pruned)
  no_contact,          // the hand closed without touching the object
  initial_collision,   // the hand intersects the object at the start
  step_limit,          // max_steps reached
  solver_failure,      // a QP or the posture solve failed (message says which)
};
const char* to_string(ClosingStatus s);
bool is_stable(ClosingStatus s);

struct ClosingStep {       // one accepted posture along the ramp
  double actuation = 0.0;  // s, fraction of the actuator forces
  Eigen::VectorXd q;
  int contacts = 0;
};

struct ContactEvent {
  double actuation = 0.0;
  int link = -1;
  Eigen::Vector3d point, normal;  // base frame
  analysis::GraspStatus qp = analysis::GraspStatus::stable;
  double unbalance = 0.0;  // N (||(f, tau/rho)||), NaN when slipping
};

struct ClosingResult {
  ClosingStatus status = ClosingStatus::solver_failure;
  std::string message;
  Eigen::VectorXd q;                    // final posture
  std::vector<pool::Contact> contacts;  // final contacts, link frames (pool convention)
  std::vector<int> stopped;             // per dof: 0 free, 1 stopped by contact, 2 at a limit
  // The joints resting on a limit at the end (dof, +1 upper / -1 lower, dof
  // order; pool::Grasp::stops): every joint whose posture is a limit, stopped
  // by a contact or not. The final QP is the pool analysis's QP of the final
  // posture, contacts and these stops, so a pool written with them
  // re-analyzes (at the design's actuator force) to the same verdict.
  std::vector<std::pair<int, int>> stops;
  double actuation = 0.0;               // s where closing ended
  double max_unbalance = 0.0;           // largest over the contact events, N
  double final_unbalance = 0.0;         // N; NaN if the final QP is infeasible
  double epsilon =
      std::numeric_limits<double>::quiet_NaN();  // GWS epsilon of the final contacts; NaN unless the final QP balanced
  double min_distance = 0.0;                     // smallest link-object distance at the end (>= 0 unless colliding)
  analysis::EquilibriumResult final_qp;
  // One per ClosingSettings::loads, in order, when the final QP was feasible
  // (stable, unbalanced, low_epsilon); empty otherwise.
  std::vector<analysis::EquilibriumResult> load_qp;
  // One per ClosingSettings::capacity_loads, in order, when the final QP
  // balanced (stable, low_epsilon); empty otherwise.
  std::vector<analysis::LoadCapacity> load_capacity;
  std::vector<ContactEvent> events;
  std::vector<ClosingStep> trace;
  int steps = 0, distance_queries = 0;
  double seconds = 0.0;
};

// The read-only part of a closing (as a rigid-body library's Model against
// its Data): the design with its parameter values and what follows from them,
// the link geometry and the settings. Built once per design and settings;
// any number of closings, on any thread, read it. It refers to `model`,
// `hand` and `settings`, which must outlive it.
struct ClosingModel {
  ClosingModel(const model::HandModel& model, const std::vector<double>& values, const HandGeometry& hand,
               const ClosingSettings& settings);
  const model::HandModel& hand_model;
  const HandGeometry& hand;
  const ClosingSettings& settings;
  // Why no closing can run with these (invalid settings, geometry of another
  // design, actuators at different forces); empty when one can. The rest
  // below is set only when it is empty.
  std::string invalid;
  model::ResolvedActuation act;
  std::vector<std::vector<int>> link_dofs;  // per link, the dofs that move it
  model::ContactModel contact_model = model::ContactModel::soft;  // of the contacts the closing creates
  double force = 0.0;  // the actuators' one force, N
};

// The object of one closing: its mesh placed at `pose` (object frame in the
// base frame); wrenches are taken about `origin`, base frame (usually the
// object's centre).
struct ClosingObject {
  const geometry::CollisionMesh& mesh;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
};

// The buffers of free_equilibrium (its residuals, Jacobians and index sets),
// kept from call to call so that the closing's many posture solves allocate
// nothing; every call starts from its own inputs only.
// With a constant tendon Jacobian (no segment between two links), the
// tendon torques J_d' f are formed once per solve and the Newton Jacobian is
// diagonal (each free joint's residual depends on its own angle only): its
// step is a division per joint, the numbers the LU solve gives (see
// free_equilibrium.cpp). `plain` turns both off (tests compare the paths).
struct FreeEquilibriumWork {
  Eigen::VectorXd forces, tendon, r, rp, rm, rf, step, qp, qm;
  Eigen::MatrixXd Jd, J;
  Eigen::FullPivLU<Eigen::MatrixXd> lu;
  bool diagonal = false;  // J is diagonal and of full rank: the step is rf / diag(J), no LU
  bool plain = false;
  std::vector<int> limit, free, jacobian_for;
  std::vector<Eigen::Isometry3d> poses;
};

// Everything one closing changes: the posture and joint states, the
// per-link distance bounds, the contacts so far with their QP workspace, the
// ramp, and the result being filled (events, counters). A run resets it
// first, so one ClosingData serves run after run (its buffers kept) with the
// results of fresh ones.
struct ClosingData {
  Eigen::VectorXd q;                      // posture
  std::vector<char> fixed;                // per dof: stopped by a contact
  std::vector<int> limit;                 // per dof: +1 / -1 resting on the upper / lower limit (free joints)
  std::vector<Eigen::Isometry3d> poses;   // link poses at q
  std::vector<double> gap;                // per link: lower bound on its distance to the object
  std::vector<char> exact;                // per link: gap is a measured distance
  std::vector<char> touching;             // per link: in contact
  std::vector<geometry::Proximity> last;  // per link: the last measured nearest points
  std::vector<int> hint;                  // per link: the last nearest object triangle (starts the next search)
  pool::Grasp grasp;                      // the contacts so far, link frames
  blocks::GraspBlocks blocks;
  // The last contact event's QP optimum (warm start of the next one).
  Eigen::VectorXd prev_y;
  Eigen::Index prev_ng = 0;
  std::vector<std::pair<int, int>> prev_stops;
  double s = 0.0, ds = 0.0;  // actuation level and step
  // One advancement step's trial: posture, limits, poses, and links leaving the tolerance.
  Eigen::VectorXd qn;
  std::vector<int> limit_n;
  std::vector<Eigen::Isometry3d> next_poses;
  std::vector<char> leaving;
  std::vector<geometry::Proximity> next_last;
  FreeEquilibriumWork newton;  // the posture solves' buffers
  ClosingResult result;
};

// Closes the hand of `closing` on `object`, in `data` (reset first); the
// starting posture is the springs' rest (clamped to limits). Never throws for
// physics: outcomes are statuses. The result is moved out of data.result.
ClosingResult simulate_closing(const ClosingModel& closing, const ClosingObject& object, ClosingData& data);

// Closes the hand on `object` placed at `object_pose` (object frame in the
// base frame); the starting posture is the springs' rest (clamped to limits).
// `values` are the design parameter values (HandModel::parameter_values()).
// `object_origin` is where wrenches are taken, base frame (usually the
// object's centre). Never throws for physics: outcomes are statuses. The
// same as the ClosingModel form with a fresh ClosingData.
ClosingResult simulate_closing(const model::HandModel& model, const std::vector<double>& values,
                               const HandGeometry& hand, const geometry::CollisionMesh& object,
                               const Eigen::Isometry3d& object_pose, const Eigen::Vector3d& object_origin,
                               const ClosingSettings& settings);

// The final grasp of a closing as a pool holds it: posture, contacts and
// stops as the closing ended, wrenches about `object_origin` (the one the
// closing was given). A pool of such grasps with friction_edges set to the
// closing's re-analyzes (pool analysis at the design's actuator force) to
// the closing's final QP verdict.
pool::Grasp closing_grasp(const ClosingResult& closing, const Eigen::Vector3d& object_origin, std::string id,
                          std::string object);

// The free-joint equilibrium alone: posture of the hand at actuation s with
// the dofs in `fixed` held at q_start's values (tests; the closing uses it).
// Returns false if Newton's method does not converge.
bool free_equilibrium(const model::HandModel& model, const model::ResolvedActuation& act, double s,
                      const std::vector<char>& fixed, Eigen::VectorXd& q, int max_iterations,
                      std::vector<int>* at_limit);
// The same in the buffers of `work` (the same answer whatever they hold).
bool free_equilibrium(const model::HandModel& model, const model::ResolvedActuation& act, double s,
                      const std::vector<char>& fixed, Eigen::VectorXd& q, int max_iterations,
                      std::vector<int>* at_limit, FreeEquilibriumWork& work);

}  // namespace eigenhand::sim
