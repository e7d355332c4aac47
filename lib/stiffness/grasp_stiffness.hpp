// Grasp stiffness of an underactuated compliant hand (docs/stiffness.md),
// after Malvezzi & Prattichizzo (ICRA 2014) and Prattichizzo et al. (IEEE
// T-RO 2013): the linearization, about a grasp's equilibrium, of
//   contacts:  lambda_i = lambda0_i + K_i (p_i^hand(q) - p_i^object(u))  (and
//              the torsion m_i = m0_i + k_r n_i . (rotation of the link - of the object)),
//   hand:      J(q)' lambda = tau_tendon(q) + tau_spring(q),
//   object:    sum_i [lambda_i ; (R(u) r_i) x lambda_i + m_i n_i] + w_ext = 0,
// where u = (object origin's displacement, small rotation vector) and the
// contact forces' directions and stiffness axes stay fixed in the base frame.
// With
//   A = J' K_c J + H_J - T_q + K_q          (dofs x dofs; stop-locked dofs removed)
//   B = J' K_c G'                            (dofs x 6)
//   K = G K_c G' - H_G - B' A^-1 B           (6 x 6, object twist -> wrench the world must apply)
// H_J = d(J' lambda0)/dq (the Jacobians' variation under the contact forces),
// H_G = d(G lambda0)/du (the grasp map's), T_q = d tau_tendon/dq (the tendon's
// torque variation at constant tension, minus K_d J_d' J_d when the tendon is
// locked with stiffness K_d). All SI, base frame, wrench about the grasp's
// object_origin; G here maps contact-row forces (force, torsion) to the object.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "lib/blocks/grasp_blocks.hpp"
#include "lib/stiffness/contact_stiffness.hpp"

namespace eigenhand::analysis {
struct EquilibriumResult;
}

namespace eigenhand::stiffness {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

enum class TendonModel {
  constant_force,  // the actuator holds the tension: the input is a tension change (N)
  locked,          // the actuator holds its position: the tendon stretches (stiffness N/m); the input is a motor displacement (m)
};
const char* to_string(TendonModel t);

// The loads of the grasp's equilibrium, base frame.
struct GraspLoad {
  std::vector<Eigen::Vector3d> forces;  // per contact, applied by the hand on the object, N
  std::vector<double> torsions;         // per contact, moment along its normal, N m (0 for pcwf)
  Eigen::VectorXd tendon;               // per actuator, N
  std::vector<int> locked_dofs;         // dofs that rest on a stop (they do not move)
};

// The forces of an equilibrium solve (analysis::analyze_equilibrium of the
// same blocks, with the grasp's stops): generator weights -> forces.
GraspLoad load_from_equilibrium(const pool::Grasp& g, const blocks::GraspBlocks& b, int friction_edges,
                                const analysis::EquilibriumResult& r);

struct StiffnessSettings {
  TendonModel tendon = TendonModel::constant_force;
  double tendon_stiffness = 0.0;  // N/m per actuator, with TendonModel::locked
  bool geometric_terms = true;    // H_J, H_G and the tendon's T_q (off: the structural terms only)
  double rank_tolerance = 1e-9;   // singular values below this times the largest count as zero
  double rho = 0.05;              // m, the torque scale of the wrench metric (f, tau/rho) and the twist metric (v, rho w)
};

// Principal axes of a linear map from actuation to the object: columns of
// `axes` (unit, in the scaled coordinates: twists (v, rho w), wrenches
// (f, tau/rho)) with semi-axis lengths `lengths` (per unit actuation input).
struct Ellipsoid {
  Eigen::MatrixXd axes;
  Eigen::VectorXd lengths;
};

struct GraspStiffness {
  Matrix6d K = Matrix6d::Zero();  // N/m, N, N m/rad blocks: [force; torque] per [translation; rotation]
  Matrix6d C = Matrix6d::Zero();  // K^-1, or its pseudo-inverse in the scaled metric when rank < 6
  int rank = 0;                   // of K in the scaled metric
  double asymmetry = 0.0;         // ||K_s - K_s'|| / ||K_s||, K_s = S K S, S = diag(1,1,1,1/rho,1/rho,1/rho)
  Vector6d eigenvalues = Vector6d::Zero();  // of the symmetric part of K_s, ascending, N/m
  Matrix6d eigenvectors = Matrix6d::Zero();  // columns, scaled twist coordinates
  int hand_rank = 0;                         // of A (below its size: the hand has free motions)
  // Actuation (columns: actuators): the object's motion with no external
  // wrench (m or rad per unit input), the wrench on a held object, the
  // contact-row force change.
  Eigen::MatrixXd motion_per_input, wrench_per_input, force_per_input;
  Eigen::MatrixXd force_per_wrench;  // contact rows x 6: contact-row force change per external wrench
  Eigen::MatrixXd internal_forces;   // contact rows x k: orthonormal basis of the internal forces the actuation controls
  Eigen::MatrixXd rigid_motions;     // 6 x r: orthonormal basis (scaled) of object motions the actuation imposes without loading the contacts
  int internal_dimension = 0;        // dim null(G): every internal force of the contacts, controllable or not
  Ellipsoid kinematic, force;        // manipulability: object motion / wrench per unit input
  std::vector<ContactStiffness> contacts;
  // The pieces (for checks and reports).
  Eigen::MatrixXd A, B, Kc, J, Gc, HJ, Tq;
  Matrix6d HG = Matrix6d::Zero();
  std::vector<int> free_dofs;
};

GraspStiffness grasp_stiffness(const model::HandModel& m, const model::ResolvedActuation& act, const pool::Grasp& g,
                               const blocks::GraspBlocks& b, const GraspLoad& load,
                               const std::vector<ContactStiffness>& contacts, const StiffnessSettings& s);

}  // namespace eigenhand::stiffness
