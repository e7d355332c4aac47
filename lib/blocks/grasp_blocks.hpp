// Per-grasp blocks (thesis §6.2, §6.4.2): everything the per-grasp QP and the
// design QP read of one grasp, built in one place from one evaluation of the
// posture's kinematics. Contact frames in the base frame, the contact
// Jacobian J_c, J_c' D (D, the block-diagonal generator matrix in edge form,
// lib/contact/wrench_samples.hpp, is never formed), the grasp map G, the
// tendon Jacobian J_d (tendon torque J_d' delta; the per-grasp QP with free
// tensions reads J_d itself), the spring torques, the stop columns and, when
// asked, the actuation torque linear in the free design parameters,
// tau(q; p) = B p + a (linear_actuation.hpp). The link poses of the posture
// are computed once and every block reads them. GraspBlocks doubles as the
// per-thread workspace: rebuilding into the same object reuses its storage.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "lib/model/hand_model.hpp"
#include "lib/pool/pool.hpp"

namespace eigenhand::blocks {

class ActuationLinearization;

struct ContactFrame {
  int link = -1;
  model::ContactModel model = model::ContactModel::pcwf;
  Eigen::Vector3d point, normal;  // base frame
  int row0 = 0, rows = 0;         // rows of this contact in J_c and D (3, or 4 for soft)
  int col0 = 0, cols = 0;         // its generator columns in D and G
};

struct GraspBlocks {
  int dofs = 0, actuators = 0;
  std::vector<Eigen::Isometry3d> poses;  // link poses, base frame: the posture's kinematics, computed once
  std::vector<ContactFrame> contacts;
  Eigen::MatrixXd Jc;          // sum(rows) x dofs: linear rows, plus n' J_w for soft
  Eigen::MatrixXd G;           // 6 x generators: object wrench about object_origin (torque unscaled)
  Eigen::MatrixXd JcT_D;       // dofs x generators = J_c' D
  Eigen::MatrixXd Jd;          // actuators x dofs, J_d = -dL/dq
  Eigen::VectorXd tau_spring;  // -k (q - q0)
  // One column per stop of the grasp (pool::Grasp::stops, in its order): the
  // stop's side (+1 upper, -1 lower) in its joint's row. stops_valid is false
  // (and `stops` empty) if a stop names a dof the hand does not have or a
  // side other than +-1.
  Eigen::MatrixXd stops;
  bool stops_valid = true;
  // The actuation torque at this posture, linear in the free parameters
  // (tau = B p + a): filled by add_linear_actuation, else empty.
  Eigen::MatrixXd B;  // dofs x free parameters
  Eigen::VectorXd a;  // dofs
  Eigen::Vector3d object_origin = Eigen::Vector3d::Zero();
  bool tendons_defined = true;  // false if some tendon segment has zero length
  int generators() const { return static_cast<int>(G.cols()); }
  // J_d' delta with every actuator at `force`: the tendon torque.
  Eigen::VectorXd tendon_torque(double force) const;
};

// Every block but B and a (which need the free parameters).
void build_grasp_blocks(const model::HandModel& m, const model::ResolvedActuation& act, const pool::Grasp& g,
                        int friction_edges, GraspBlocks& out);

// B and a at the posture `out` was built for (build_grasp_blocks first),
// from its link poses: the central differences perturb parameters, not the
// posture. Throws std::invalid_argument as linear_actuation does.
void add_linear_actuation(const model::HandModel& m, const ActuationLinearization& lin, const pool::Grasp& g,
                          GraspBlocks& out);

// Object wrench about `origin` of a contact-local wrench (force f, torsion tn
// along n) applied at `point`: [f ; (point - origin) x f + tn n].
Eigen::Matrix<double, 6, 1> object_wrench(const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                                          const Eigen::Vector3d& origin, const Eigen::Vector3d& f, double tn);

}  // namespace eigenhand::blocks
