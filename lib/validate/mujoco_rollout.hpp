// Dynamic validation of a grasp in MuJoCo (Debian's libmujoco 2.2.2), after
// the thesis' dynamic test behind its Table 6.1: the hand closes on the object
// in the exported model (mjcf_export.hpp), then gravity pulls the object along
// each of the six axis directions of the hand's frame in turn, and the grasp
// is held if the object stays within a tolerance of where the closing left it.
//
// Phases (fixed timestep, one thread, no randomness: the same model gives the
// same result bit for bit):
//  1. close: every motor's control ramps linearly from 0 to its actuator's
//     force over `close_time`, then stays there for `settle_time`. As in the
//     quasistatic closing (thesis Algorithm 2), the object does not move while
//     the hand closes (`hold_object_while_closing`: its pose and velocity are
//     put back after every step, so it is immovable, and it never flies off
//     at a first touch). Gravity is off.
//  2. release: the object is free, still without gravity, for `release_time`;
//     an unbalanced grasp pushes it away. Moving more than the tolerances from
//     the closing pose is the outcome `ejected`.
//  3. load: from the state after release, for each direction d (+x, -x, +y,
//     -y, +z, -z): gravity g d, ramped over `gravity_ramp`, then held for
//     `hold_time`. That direction holds if the object's centre of mass never
//     moves more than `position_tolerance` nor turns more than
//     `angle_tolerance` from its pose after release, and if at the end it has
//     come to rest: its drift over the last half of the hold is below
//     `max_drift_velocity`. Each direction starts again from the saved state
//     after release.
//
// Tolerances: the hand is compliant, so a held object shifts under load until
// the springs balance it (the centred cylinder rolls 0.2 rad, 7 mm, on the
// palm under a sideways 1 g, and then stays put to 0.03 um/s): the position
// and angle bounds say "still in the hand" (2 cm, 0.5 rad), not "did not
// move". Creep against slip (MuJoCo issue 3328): MuJoCo's friction is
// regularized and never truly sticks; an object held well inside its friction
// cones still drifts at a steady velocity that scales with 1/impratio. The
// export's defaults (elliptic cones, impratio 10, noslip_iterations 20, stiff
// contacts: solref 4 ms, solimp 0.99, 1 ms steps) bring that drift to about
// 0.1-1 um/s (measured: README, "Dynamic validation"); an object whose
// friction cannot carry its weight accelerates away (2 cm in 64 ms of free
// fall) or, friction-limited, slides on at mm/s or more. The drift bound
// (1 mm/s) sits three orders of magnitude above the creep and below any
// slide that the 2 cm bound would not catch within the hold; each direction
// reports its largest displacement and its final drift, so the margins can
// be checked.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "lib/validate/mjcf_export.hpp"

namespace eigenhand::validate {

// A loaded MuJoCo model and its data (RAII). Loading goes through MuJoCo's
// virtual file system (2.2.2 has no load-from-string), with the export's mesh
// files beside the MJCF; MuJoCo's warnings are silenced (they are counted in
// mjData::warning). Throws std::runtime_error with MuJoCo's message.
class MujocoSim {
 public:
  explicit MujocoSim(const MjcfExport& e);
  static MujocoSim from_file(const std::string& path);  // mj_loadXML from disk
  MujocoSim(MujocoSim&&) noexcept;
  MujocoSim& operator=(MujocoSim&&) = delete;
  MujocoSim(const MujocoSim&) = delete;
  ~MujocoSim();

  mjModel* model() const { return m_; }
  mjData* data() const { return d_; }
  // The keyframe "start" (hand at rest, object at its pose), or qpos0 if none.
  void reset();
  int id(mjtObj type, const std::string& name) const;  // -1 if absent

 private:
  MujocoSim() = default;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
};

struct RolloutSettings {
  double close_time = 0.4;   // s, control ramp from 0 to the actuator forces
  double settle_time = 0.3;  // s at full force, object still held
  bool hold_object_while_closing = true;
  // Mass (kg) the held object has while the hand closes on it, its own
  // restored at the release; 0 keeps its own. MuJoCo's contact is a spring
  // per unit of the contact's effective mass, so a light object put back at
  // its pose every step lets the fingers sink in deeper the lighter it is
  // (a 4 g phone was ejected at the release by grasps that lift it at 39 g);
  // holding every object as a 1 kg one makes the closing independent of the
  // object's mass, as the quasistatic closing's fixed object is.
  double hold_mass = 1.0;
  double release_time = 0.2;  // s, object free, no gravity
  double gravity = 9.81;      // m/s^2
  double gravity_ramp = 0.1;  // s
  double hold_time = 1.0;     // s per direction, after the ramp
  double position_tolerance = 0.02;   // m, object centre of mass, from its pose after release
  double angle_tolerance = 0.5;       // rad
  double max_drift_velocity = 1e-3;   // m/s over the last half of the hold: at rest (creep), not sliding
  std::vector<Eigen::Vector3d> directions = {Eigen::Vector3d::UnitX(),  -Eigen::Vector3d::UnitX(),
                                             Eigen::Vector3d::UnitY(),  -Eigen::Vector3d::UnitY(),
                                             Eigen::Vector3d::UnitZ(),  -Eigen::Vector3d::UnitZ()};
  bool stop_at_first_failure = false;  // skip the remaining directions once one fails
  double trace_interval = 0;           // s; > 0 records the object's motion (RolloutResult::trace)
  bool IsValid(std::string* why) const;
};

struct DirectionResult {
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  bool held = false;
  double max_displacement = 0, max_rotation = 0;  // m, rad, from the pose after release
  double drift_velocity = 0;  // m/s over the last half of the hold, when the hold ran to its end
  double seconds_held = 0;    // simulated time until the tolerance was exceeded (or the whole phase)
};

struct TraceSample {
  std::string phase;  // close, release, or the gravity direction (+x, ..., -z)
  double time = 0;    // s since the start of the phase
  double displacement = 0, rotation = 0;  // m, rad: from the closing pose (close, release) or the released pose
  double actuation = 0;                   // fraction of the actuator forces
  int contacts = 0;                       // hand-object contacts
};

struct RolloutResult {
  // held: every direction held. Otherwise the first reason: no_contact (the
  // closing touched nothing), ejected (moved beyond the tolerance on release),
  // slipped (some direction failed), unstable (MuJoCo reported a bad
  // acceleration). Release uses the same position and angle tolerances.
  std::string outcome;
  bool held = false;
  int contacts = 0;              // hand-object contacts at the end of the closing
  double contact_normal_force = 0;  // N, their sum
  double release_displacement = 0, release_rotation = 0;  // m, rad
  std::vector<DirectionResult> directions;
  int directions_held = 0;
  Eigen::VectorXd q_closed;  // hand posture at the end of the closing, per model dof
  std::vector<TraceSample> trace;
  int steps = 0;
  double simulated = 0;  // s
  double seconds = 0;    // wall clock
};

// The whole test on an exported model with an object. Throws
// std::runtime_error if the model does not load or has no object.
RolloutResult run_rollout(const MjcfExport& e, const RolloutSettings& s);

// The hand alone: controls at `fraction` of the actuator forces from the
// keyframe, for `seconds`; returns the posture per model dof (tests: the rest
// posture against the quasistatic closed form).
Eigen::VectorXd settle_hand(const MjcfExport& e, double fraction, double seconds);

}  // namespace eigenhand::validate
