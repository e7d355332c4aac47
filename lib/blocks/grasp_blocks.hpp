// Per-grasp model blocks (thesis §6.2): contact frames in the base frame, the
// contact Jacobian J_c, the block-diagonal generator matrix D (edge form, see
// lib/contact/wrench_samples.hpp), the grasp map G, the tendon Jacobian J_d
// and the spring torques. GraspBlocks doubles as the per-thread workspace:
// rebuilding into the same object reuses its storage.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "lib/model/hand_model.hpp"
#include "lib/pool/pool.hpp"

namespace eigenhand::grasp {

struct ContactFrame {
  int link = -1;
  model::ContactModel model = model::ContactModel::pcwf;
  Eigen::Vector3d point, normal;  // base frame
  int row0 = 0, rows = 0;         // rows of this contact in J_c and D (3, or 4 for soft)
  int col0 = 0, cols = 0;         // its generator columns in D and G
};

struct GraspBlocks {
  int dofs = 0, actuators = 0;
  std::vector<Eigen::Isometry3d> poses;  // link poses, base frame
  std::vector<ContactFrame> contacts;
  Eigen::MatrixXd Jc;          // sum(rows) x dofs: linear rows, plus n' J_w for soft
  Eigen::MatrixXd G;           // 6 x generators: object wrench about object_origin (torque unscaled)
  Eigen::MatrixXd JcT_D;       // dofs x generators = J_c' D (D, block diagonal, is never formed)
  Eigen::MatrixXd Jd;          // actuators x dofs, J_d = -dL/dq
  Eigen::VectorXd tau_spring;  // -k (q - q0)
  Eigen::Vector3d object_origin = Eigen::Vector3d::Zero();
  bool tendons_defined = true;  // false if some tendon segment has zero length
  int generators() const { return static_cast<int>(G.cols()); }
};

void build_grasp_blocks(const model::HandModel& m, const model::ResolvedActuation& act, const pool::Grasp& g,
                        int friction_edges, GraspBlocks& out);

// Object wrench about `origin` of a contact-local wrench (force f, torsion tn
// along n) applied at `point`: [f ; (point - origin) x f + tn n].
Eigen::Matrix<double, 6, 1> object_wrench(const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                                          const Eigen::Vector3d& origin, const Eigen::Vector3d& f, double tn);

}  // namespace eigenhand::grasp
