// Actuation torques linear in the free design parameters (thesis §6.4.2, App. B):
//     tau(q; p) = J_d(q; p)' delta + tau_spring(q; p) = B(q) p + a(q)
// over the free parameters p. For gripper2f this is the closed form
// tau_i = delta (l_i cos(q_i/2) + r sin(q_i/2)) - k_i q_i. Rather than a
// derivation per design, B and a are read off the routing-point model by
// central differences (exact for a linear map up to rounding), and linearity
// is then verified at the corners of the parameter box: a design whose torques
// are not linear over its bounds is refused with the parameter named.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lib/model/hand_model.hpp"

namespace eigenhand::design {

struct LinearActuation {
  Eigen::MatrixXd B;  // dofs x free parameters
  Eigen::VectorXd a;  // dofs
};

// The joint torque of tendons (each actuator at `tendon_force`) and springs at
// posture q for full parameter vector `values`.
Eigen::VectorXd actuation_torque(const model::HandModel& m, const std::vector<double>& values, const Eigen::VectorXd& q,
                                 double tendon_force);

// B, a at posture q around the parameter values `values` for the parameters
// `free` (indices into m.parameters). Throws std::invalid_argument naming the
// parameter if the torque is not linear over [lower, upper] (relative 1e-9),
// and if a parameter folded into a product at load (Parameter::folded) is
// free or given a value other than its load-time one.
LinearActuation linear_actuation(const model::HandModel& m, const std::vector<double>& values,
                                 const std::vector<int>& free, const Eigen::VectorXd& lower,
                                 const Eigen::VectorXd& upper, const Eigen::VectorXd& q, double tendon_force);

}  // namespace eigenhand::design
