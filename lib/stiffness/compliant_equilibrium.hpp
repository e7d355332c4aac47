// The nonlinear compliant equilibrium that grasp_stiffness linearizes
// (lib/stiffness/grasp_stiffness.hpp, docs/stiffness.md), solved by Newton's
// method: the hand's free dofs q and the object's displacement u = (x, theta)
// (origin's translation, rotation vector: R = exp(theta)) under an external
// wrench w (base frame, about the displaced origin), with the exact
// kinematics, the contact springs between the points fixed to the links and
// to the object, the joint springs and the tendon (constant tension, or
// locked: tension delta0 + K_d (L(q) - L(q_ref))). It exists to check K
// independently of the linearization: u(w) - u(0) = K^-1 w + O(|w|^2).
#pragma once

#include "lib/stiffness/grasp_stiffness.hpp"

namespace eigenhand::stiffness {

struct CompliantSystem {
  const model::HandModel* model = nullptr;
  const model::ResolvedActuation* actuation = nullptr;
  const pool::Grasp* grasp = nullptr;
  const blocks::GraspBlocks* blocks = nullptr;  // built at the grasp's posture (the reference)
  GraspLoad load;
  std::vector<ContactStiffness> contacts;
  StiffnessSettings settings;  // tendon model and stiffness
};

struct CompliantSolution {
  Eigen::VectorXd q;  // full posture
  Vector6d u = Vector6d::Zero();
  int iterations = 0;
  double residual = 0.0;  // ||residual||_inf at the end
  bool converged = false;
};

// The balance residual (free dofs' joint torques, then the object wrench)
// at free-dof posture qf and object displacement u.
Eigen::VectorXd compliant_residual(const CompliantSystem& sys, const Eigen::VectorXd& qf, const Vector6d& u,
                                   const Vector6d& w);

CompliantSolution solve_compliant_equilibrium(const CompliantSystem& sys, const Vector6d& w, double tolerance = 1e-13,
                                              int max_iterations = 50);

}  // namespace eigenhand::stiffness
