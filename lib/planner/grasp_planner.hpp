// Eigengrasp grasp planning (thesis ch. 4, Algorithm 1): simulated annealing
// over the wrist pose and the eigengrasp amplitudes with the contact-distance
// energy -Q of (4.5)-(4.6), then the best distinct pre-grasps closed by the
// quasistatic closing simulation (lib/sim/closing.hpp) and kept if the final
// contacts are form-closed (GWS epsilon > 0, friction cones of the closing's
// friction_edges), as the thesis judges its closed pre-grasps (§4.3). A closing
// that stops at an unstable contact event (closing_slip, closing_unbalanced:
// an underactuated finger whose tendon the contact cannot balance) keeps the
// contacts it had; its status goes with the grasp.
//
// State (8 variables for 2 eigengrasps, as in the thesis): the palm (base
// frame) in the object's frame, position p (3) inside the object's bounding
// box grown by the hand's reach, and orientation as a rotation vector r (3),
// each component in [-pi, pi] (every rotation has such a vector); then the
// amplitudes a, inside the subspace's amplitude limits.
// A state is illegal when the posture q_m + E a leaves the joint limits, a
// link intersects the object or lies inside it, or (optionally) two links of
// different branches of the kinematic tree intersect each other. Links that
// are boxes (every shipped hand's) are tested as solid boxes
// (geometry/oriented_box.hpp, MeshQuery::touches_box), any other link mesh
// by FCL.
// Two states are distinct (best list) when their palm positions are more
// than `distinct_position` times the object size (largest bounding-box
// extent) apart, or their palm orientations more than `distinct_angle`.
//
// Closing from a pre-grasp: the closing simulation starts at the springs'
// rest, so each pre-grasp is closed by a copy of the design whose spring rest
// angles are the pre-grasp posture (the hand holds its pre-shape at zero
// actuation and closes from it as the tendon tension rises). The pool written
// from the result holds only geometry (posture and contacts), which the
// original design then analyses.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "lib/geometry/collision.hpp"
#include "lib/planner/annealing.hpp"
#include "lib/planner/contact_energy.hpp"
#include "lib/planner/potential_quality.hpp"
#include "lib/planner/eigengrasps.hpp"
#include "lib/geometry/mesh_query.hpp"
#include "lib/geometry/nearest_point_tree.hpp"
#include "lib/pool/pool.hpp"
#include "lib/quality/gws.hpp"
#include "lib/sim/closing.hpp"

namespace eigenhand::planner {

// What the annealing maximizes: the contact-distance quality (4.6), or the
// potential quality (5.1) (potential_quality.hpp).
enum class PlannerEnergy { contact_distance, potential_quality };
const char* to_string(PlannerEnergy e);

// The interactive planner's palm pose (thesis §5.3.1, Figure 5.2): from the
// operator's wrist pose W (the palm frame in the object's frame), the palm
// moves |l| along a direction d inside a cone of half-angle max_angle around
// the approach direction l (palm frame), and turns with it: palm =
// W * Translation(|l| d) * R, where R turns l onto d, d = R l, R =
// AngleAxis(theta, cos(phi) e1 + sin(phi) e2) for e1, e2 perpendicular to l.
// The state is then [|l|, theta, phi, amplitudes]: 3 + K variables, not 6 + K.
struct ConeSearch {
  Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();  // l's direction in the palm frame (normalized on use)
  double max_distance = 0.15;                            // m: |l| in [0, max_distance]
  double max_angle = 30.0 * M_PI / 180.0;                // rad: theta in [0, max_angle]; phi in [-pi, pi]
};

struct PlannerSettings {
  AnnealSettings annealing;  // 70,000 iterations, 20 best by default
  std::optional<ConeSearch> cone;  // set: the interactive parameterization (set_wrist gives W)
  PlannerEnergy energy = PlannerEnergy::contact_distance;
  PotentialQualitySettings potential;  // for potential_quality (rho: the design's length_scale when planning)
  double gamma = kContactGamma;
  double distinct_position = 0.2;         // fraction of the object size
  double distinct_angle = 20.0 * M_PI / 180.0;  // rad
  double reach_margin = 0.0;              // m added to the hand's reach around the object's box
  bool self_collision = true;             // links of different branches may not intersect
  PlannerSettings() {
    // Q ranges over about [-n, n] for n desired contacts: a scale of 1 early,
    // 1e-3 late (only improvements accepted then).
    annealing.acceptance_t0 = 1.0;
    annealing.acceptance_final = 1e-3;
    annealing.generating_t0 = 1.0;
    annealing.generating_final = 1e-4;
  }
};

// The planner's problem for one hand and one object: the annealing state
// layout, its energy and its legality. Energy evaluation is thread-safe.
class EigengraspProblem {
 public:
  // `hand` from sim::make_hand_geometry(model, load_link_meshes(model));
  // desired contacts from the eigengrasp file (at least one).
  EigengraspProblem(const model::HandModel& model, const EigengraspFile& eigengrasps, const sim::HandGeometry& hand,
                    const geometry::Mesh& object, const PlannerSettings& settings);

  int variables() const { return pose_variables() + space_.size(); }
  int pose_variables() const { return settings_.cone ? 3 : 6; }
  // The operator's wrist pose W for the cone search (identity until set). Not
  // thread-safe against evaluations: set it between annealing steps.
  void set_wrist(const Eigen::Isometry3d& wrist) { wrist_ = wrist; }
  const Eigen::Isometry3d& wrist() const { return wrist_; }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  double object_size() const { return object_size_; }
  double reach() const { return reach_; }
  const geometry::MeshQuery& object_query() const { return *object_.query(); }  // the collision mesh's own tree
  const geometry::CollisionMesh& object_collision() const { return object_; }

  // Palm pose in the object frame, and the posture (unclamped), of a state.
  Eigen::Isometry3d hand_in_object(const Eigen::VectorXd& state) const;
  Eigen::VectorXd posture(const Eigen::VectorXd& state) const;
  // Q of (4.6) or (5.1) (settings.energy), or nothing for an illegal state.
  std::optional<double> quality(const Eigen::VectorXd& state) const;
  // An upper bound of (4.6) without the nearest-point searches (each desired
  // contact's contact_delta_lower_bound against the object's box and
  // slabs), or
  // nothing for an illegal state; (5.1) itself for the potential quality.
  std::optional<double> quality_bound(const Eigen::VectorXd& state) const;
  // -Q for the annealing's shortcut (AnnealProblem::bounded_energy): the
  // bound's -Q is offered to `needed` first, and Q computed only if needed.
  std::optional<EnergyValue> bounded_energy(const Eigen::VectorXd& state, const std::function<bool(double)>& needed) const;
  bool distinct(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
  AnnealProblem annealing_problem() const;  // energy = -quality, bounded_energy as above

 private:
  // The link poses in the object's frame if the state is legal.
  bool legal(const Eigen::VectorXd& state, std::vector<Eigen::Isometry3d>& in_object) const;
  double quality_of(const std::vector<Eigen::Isometry3d>& in_object) const;
  double quality_upper_bound(const std::vector<Eigen::Isometry3d>& in_object) const;

  const model::HandModel& model_;
  EigengraspSpace space_;
  std::vector<DesiredContact> contacts_;
  const sim::HandGeometry& hand_;
  geometry::CollisionMesh object_;
  geometry::NearestPointTree object_nearest_;  // the desired contacts' nearest points (MeshQuery::nearest's answers)
  SlabBound object_slabs_;                     // a lower bound of their distances, for the energy's bound
  PlannerSettings settings_;
  Eigen::VectorXd lower_, upper_;
  double object_size_ = 0, reach_ = 0;
  Eigen::Isometry3d wrist_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d cone_axis_ = Eigen::Vector3d::UnitZ(), cone_e1_ = Eigen::Vector3d::UnitX(), cone_e2_ = Eigen::Vector3d::UnitY();
  std::vector<Eigen::Vector3d> link_probe_;         // per link: a point of its mesh (inside test), link frame
  std::vector<Eigen::Vector3d> link_centre_;        // per link: centre of its mesh's box, link frame
  std::vector<double> link_radius_;                 // per link: largest vertex distance from that centre
  std::vector<std::optional<geometry::OrientedBox>> link_box_;  // per link: its mesh as a box, if it is one
  std::vector<std::pair<int, int>> collision_pairs_;  // link pairs checked for self-collision
};

struct PlannedGrasp {
  int rank = 0;                        // in the best list, 0 = best
  Eigen::VectorXd state;
  Eigen::Isometry3d hand_in_object = Eigen::Isometry3d::Identity();
  Eigen::VectorXd amplitudes, pregrasp;  // posture q_m + E a
  double quality = 0.0;                  // Q of the pre-grasp
  sim::ClosingResult closing;
  quality::GwsQuality gws;               // of the final contacts (8-edge cones)
  bool form_closed = false;
  pool::Grasp grasp;                     // final posture and contacts, base frame conventions of the pool
};

struct PlanResult {
  AnnealResult annealing;
  std::vector<PlannedGrasp> grasps;  // the best list, each closed
  int form_closed = 0;
  double anneal_seconds = 0, closing_seconds = 0;
};

// Runs the annealing and closes each of the best pre-grasps (on `threads`
// threads; results in rank order whatever the count). `object_name` labels
// the pool grasps (ids OBJECT-plan-SEED-RANK).
PlanResult plan_grasps(const model::HandModel& model, const EigengraspFile& eigengrasps, const sim::HandGeometry& hand,
                       const geometry::Mesh& object, const std::string& object_name, const PlannerSettings& settings,
                       const sim::ClosingSettings& closing, int threads = 1);

// The closing of one pre-grasp (posture q at palm pose hand_in_object) as
// plan_grasps does it.
PlannedGrasp close_pregrasp(const model::HandModel& model, const sim::HandGeometry& hand,
                            const geometry::CollisionMesh& object, const Eigen::Isometry3d& hand_in_object,
                            const Eigen::VectorXd& q, const sim::ClosingSettings& closing);

}  // namespace eigenhand::planner
