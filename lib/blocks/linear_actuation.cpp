#include "lib/design/linear_actuation.hpp"

#include <stdexcept>
#include <vector>

#include "lib/model/kinematics.hpp"
#include "lib/model/tendon.hpp"

namespace eigenhand::design {

Eigen::VectorXd actuation_torque(const model::HandModel& m, const std::vector<double>& values, const Eigen::VectorXd& q,
                                 double tendon_force) {
  const auto act = model::resolve_actuation(m, values);
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(m, q, poses);
  Eigen::MatrixXd Jd;
  if (!model::tendon_jacobian(m, act, poses, Jd))
    throw std::invalid_argument("a tendon segment has zero length: tendon torques are undefined");
  return Jd.transpose() * Eigen::VectorXd::Constant(act.actuators, tendon_force) -
         act.stiffness.cwiseProduct(q - act.rest);
}

LinearActuation linear_actuation(const model::HandModel& m, const std::vector<double>& values,
                                 const std::vector<int>& free, const Eigen::VectorXd& lower,
                                 const Eigen::VectorXd& upper, const Eigen::VectorXd& q, double tendon_force) {
  const auto P = static_cast<Eigen::Index>(free.size());
  // A fixed factor of a product was folded into coefficients at load: it can
  // neither be freed nor take another value here.
  for (const int i : free)
    if (m.parameters[static_cast<std::size_t>(i)].folded)
      throw std::invalid_argument("parameter '" + m.parameters[static_cast<std::size_t>(i)].name +
                                  "' is a fixed factor of a product in the design (its value was folded in at load): "
                                  "mark it free in the design, or reload the design with an override, to vary it");
  for (std::size_t i = 0; i < m.parameters.size(); ++i)
    if (m.parameters[i].folded && values[i] != m.parameters[i].value)
      throw std::invalid_argument("parameter '" + m.parameters[i].name + "' is a fixed factor of a product in the design " +
                                  "(folded at its load-time value " + std::to_string(m.parameters[i].value) +
                                  "): reload the design with an override to change it");
  LinearActuation out;
  out.B.resize(m.dofs(), P);
  std::vector<double> v = values;
  const Eigen::VectorXd t0 = actuation_torque(m, v, q, tendon_force);
  for (Eigen::Index k = 0; k < P; ++k) {
    const auto i = static_cast<std::size_t>(free[static_cast<std::size_t>(k)]);
    const double h = std::max(1e-3 * (upper[k] - lower[k]), 1e-9);
    v[i] = values[i] + h;
    const Eigen::VectorXd tp = actuation_torque(m, v, q, tendon_force);
    v[i] = values[i] - h;
    const Eigen::VectorXd tm = actuation_torque(m, v, q, tendon_force);
    v[i] = values[i];
    out.B.col(k) = (tp - tm) / (2 * h);
  }
  Eigen::VectorXd p0(P);
  for (Eigen::Index k = 0; k < P; ++k) p0[k] = values[static_cast<std::size_t>(free[static_cast<std::size_t>(k)])];
  out.a = t0 - out.B * p0;
  // Linearity check: each parameter alone at its bounds, and all at their lower/upper corner.
  auto check = [&](const Eigen::VectorXd& p, const std::string& where) {
    for (Eigen::Index k = 0; k < P; ++k) v[static_cast<std::size_t>(free[static_cast<std::size_t>(k)])] = p[k];
    const Eigen::VectorXd t = actuation_torque(m, v, q, tendon_force);
    const Eigen::VectorXd lin = out.B * p + out.a;
    const double scale = std::max({t.cwiseAbs().maxCoeff(), t0.cwiseAbs().maxCoeff(), 1e-12});
    if ((t - lin).cwiseAbs().maxCoeff() > 1e-9 * scale)
      throw std::invalid_argument("actuation torques are not linear in the free parameters " + where +
                                  " (the linear design QP needs them linear over their bounds)");
  };
  for (Eigen::Index k = 0; k < P; ++k) {
    const std::string name = m.parameters[static_cast<std::size_t>(free[static_cast<std::size_t>(k)])].name;
    for (double bound : {lower[k], upper[k]}) {
      Eigen::VectorXd p = p0;
      p[k] = bound;
      check(p, "(parameter '" + name + "' at " + std::to_string(bound) + ")");
    }
  }
  check(lower, "(all at their lower bounds)");
  check(upper, "(all at their upper bounds)");
  return out;
}

}  // namespace eigenhand::design
