// Linearized contact models (docs/conventions.md, thesis §6.2.1 and
// ch. 7): tangent basis, frictional wrench samples, and the same friction
// set written as nonnegative generators of unit normal force.
#pragma once

#include <Eigen/Core>
#include <utility>

#include "lib/model/hand_model.hpp"

namespace eigenhand::contact {

// t1 = normalize(n x e), t2 = n x t1, with e = z unless |n_z| >= 0.9, then e = x.
std::pair<Eigen::Vector3d, Eigen::Vector3d> tangent_basis(const Eigen::Vector3d& n);

// Friction coefficients above this behave as this one. No material pair
// grips harder (rubber on dry surfaces reaches 2-4), its cone's half-angle,
// atan(10) = 84.3 degrees, already holds all but the forces within 5.7 degrees
// of the tangent plane, and above it the cone's long edges (of length mu
// against a unit normal) cost the equilibrium QPs their accuracy: on the
// shipped gripper pool, wraps stable at mu <= 10 came out unbalanced (residual
// 1.3e-8 N against a tolerance of 1.1e-9 N) at mu = 20 and a stable pinch came
// out as slip with NaN forces at mu = 1e6. More friction can only help, so a
// larger coefficient's verdict is at least the cap's.
constexpr double kMaxFriction = 10.0;

// Number of frictional samples: k (pcwf) or 3k + 2 (soft).
int sample_count(model::ContactModel m, int k);

// The conventions' frictional samples w_j (6 x sample_count): force rows, then
// torque about the contact point (for soft: torsion along n only). mu is
// capped at kMaxFriction.
Eigen::MatrixXd wrench_samples(model::ContactModel m, const Eigen::Vector3d& n, double mu, double torsion, int k);

// Edge form of the same friction set. With c = nu [n;0] + sum_j beta_j w_j,
// nu >= 0, beta >= 0, sum beta <= nu, write s = nu - sum beta: then
//   c = s [n;0] + sum_j beta_j ([n;0] + w_j),   s, beta >= 0,
// so every column is a wrench of unit normal force, the weights are plain
// nonnegative unknowns and nu is their sum. Rows: force (3), and for soft a
// fourth row holding the torsion along n. Columns: 1 + sample_count.
Eigen::MatrixXd unit_normal_generators(model::ContactModel m, const Eigen::Vector3d& n, double mu, double torsion, int k);

}  // namespace eigenhand::contact
