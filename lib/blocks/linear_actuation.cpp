#include "lib/blocks/linear_actuation.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "lib/model/kinematics.hpp"
#include "lib/model/tendon.hpp"

namespace eigenhand::blocks {

Eigen::VectorXd actuation_torque(const model::HandModel& m, const model::ResolvedActuation& act, const Eigen::VectorXd& q,
                                 const std::vector<Eigen::Isometry3d>& poses, double tendon_force) {
  Eigen::MatrixXd Jd;
  if (!model::tendon_jacobian(m, act, poses, Jd))
    throw std::invalid_argument("a tendon segment has zero length: tendon torques are undefined");
  return Jd.transpose() * Eigen::VectorXd::Constant(act.actuators, tendon_force) -
         act.stiffness.cwiseProduct(q - act.rest);
}

Eigen::VectorXd actuation_torque(const model::HandModel& m, const std::vector<double>& values, const Eigen::VectorXd& q,
                                 double tendon_force) {
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(m, q, poses);
  return actuation_torque(m, model::resolve_actuation(m, values), q, poses, tendon_force);
}

namespace {

// A fixed factor of a product was folded into coefficients at load: it can
// neither be freed nor take another value here.
void check_folded(const model::HandModel& m, const std::vector<double>& values, const std::vector<int>& free) {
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
}

}  // namespace

ActuationLinearization::ActuationLinearization(const model::HandModel& m, const std::vector<double>& values,
                                               const std::vector<int>& free, const Eigen::VectorXd& lower,
                                               const Eigen::VectorXd& upper, double tendon_force)
    : tendon_force_(tendon_force) {
  check_folded(m, values, free);
  const auto P = static_cast<Eigen::Index>(free.size());
  base_ = model::resolve_actuation(m, values);
  p0_.resize(P);
  h_.resize(P);
  std::vector<double> v = values;
  for (Eigen::Index k = 0; k < P; ++k) {
    const auto i = static_cast<std::size_t>(free[static_cast<std::size_t>(k)]);
    p0_[k] = values[i];
    h_[k] = std::max(1e-3 * (upper[k] - lower[k]), 1e-9);
    v[i] = values[i] + h_[k];
    plus_.push_back(model::resolve_actuation(m, v));
    v[i] = values[i] - h_[k];
    minus_.push_back(model::resolve_actuation(m, v));
    v[i] = values[i];
  }
  // Linearity probes: each parameter alone at its bounds, and all at their lower/upper corner.
  auto probe = [&](const Eigen::VectorXd& p, const std::string& where) {
    for (Eigen::Index k = 0; k < P; ++k) v[static_cast<std::size_t>(free[static_cast<std::size_t>(k)])] = p[k];
    probes_.push_back({p, model::resolve_actuation(m, v), where});
  };
  for (Eigen::Index k = 0; k < P; ++k) {
    const std::string name = m.parameters[static_cast<std::size_t>(free[static_cast<std::size_t>(k)])].name;
    for (double bound : {lower[k], upper[k]}) {
      Eigen::VectorXd p = p0_;
      p[k] = bound;
      probe(p, "(parameter '" + name + "' at " + std::to_string(bound) + ")");
    }
  }
  probe(lower, "(all at their lower bounds)");
  probe(upper, "(all at their upper bounds)");
  base_id_ = route_set(base_);
  for (std::size_t k = 0; k < plus_.size(); ++k) plus_id_.push_back(route_set(plus_[k])), minus_id_.push_back(route_set(minus_[k]));
  for (const Probe& pr : probes_) probe_id_.push_back(route_set(pr.act));
}

namespace {

bool same_routes(const model::ResolvedActuation& a, const model::ResolvedActuation& b) {
  if (a.actuators != b.actuators || a.routes.size() != b.routes.size()) return false;
  for (std::size_t i = 0; i < a.routes.size(); ++i) {
    const auto &r = a.routes[i], &s = b.routes[i];
    if (r.actuator != s.actuator || r.ratio != s.ratio || r.links != s.links || r.points != s.points ||
        r.pulleys.size() != s.pulleys.size())
      return false;
    for (std::size_t k = 0; k < r.pulleys.size(); ++k)
      if (r.pulleys[k].dof != s.pulleys[k].dof || r.pulleys[k].radius != s.pulleys[k].radius ||
          r.pulleys[k].constant != s.pulleys[k].constant)
        return false;
  }
  return true;
}

}  // namespace

int ActuationLinearization::route_set(const model::ResolvedActuation& act) {
  for (std::size_t i = 0; i < route_sets_.size(); ++i)
    if (same_routes(route_sets_[i], act)) return static_cast<int>(i);
  route_sets_.push_back(act);
  return static_cast<int>(route_sets_.size()) - 1;
}

const Eigen::MatrixXd& PointJacobians::get(const model::HandModel& m, const std::vector<Eigen::Isometry3d>& poses,
                                           int link, const Eigen::Vector3d& p) {
  for (const Entry& e : entries_)  // bits compared: the cached Jacobian is the one point_jacobian gives for p
    if (e.link == link && std::memcmp(e.p.data(), p.data(), sizeof(double) * 3) == 0) return e.J;
  Entry& e = entries_.emplace_back();
  e.link = link, e.p = p, e.J.resize(3, m.dofs());
  Jw_.resize(3, m.dofs());
  model::point_jacobian(m, poses, link, p, e.J, Jw_);
  return e.J;
}

// model::tendon_jacobian with the routing points' Jacobians taken from `points` (the same
// operations, so the same bits).
bool ActuationLinearization::tendon_jacobian(const model::HandModel& m, const model::ResolvedActuation& act,
                                             const std::vector<Eigen::Isometry3d>& poses, PointJacobians& points,
                                             Eigen::MatrixXd& Jd) {
  return model::tendon_jacobian_from(
      m, act, poses,
      [&](int link, const Eigen::Vector3d& p, int) -> const Eigen::MatrixXd& { return points.get(m, poses, link, p); },
      Jd);
}

// The same arithmetic as actuation_torque (so the same bits), with the tendon part shared.
Eigen::VectorXd ActuationLinearization::torque(const model::HandModel& m, const model::ResolvedActuation& act, int id,
                                               const Eigen::VectorXd& q, const std::vector<Eigen::Isometry3d>& poses,
                                               std::vector<Eigen::VectorXd>& tendon, PointJacobians& points) const {
  Eigen::VectorXd& t = tendon[static_cast<std::size_t>(id)];
  if (t.size() == 0) {
    Eigen::MatrixXd Jd;
    if (!tendon_jacobian(m, act, poses, points, Jd))
      throw std::invalid_argument("a tendon segment has zero length: tendon torques are undefined");
    t = Jd.transpose() * Eigen::VectorXd::Constant(act.actuators, tendon_force_);
  }
  return t - act.stiffness.cwiseProduct(q - act.rest);
}

LinearActuation ActuationLinearization::at(const model::HandModel& m, const Eigen::VectorXd& q,
                                           const std::vector<Eigen::Isometry3d>& poses) const {
  const Eigen::Index P = p0_.size();
  LinearActuation out;
  out.B.resize(m.dofs(), P);
  std::vector<Eigen::VectorXd> tendon(route_sets_.size());  // per route set, at this posture
  PointJacobians points;                                     // per routing point, at this posture
  const Eigen::VectorXd t0 = torque(m, base_, base_id_, q, poses, tendon, points);
  for (Eigen::Index k = 0; k < P; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const Eigen::VectorXd tp = torque(m, plus_[kk], plus_id_[kk], q, poses, tendon, points);
    const Eigen::VectorXd tm = torque(m, minus_[kk], minus_id_[kk], q, poses, tendon, points);
    out.B.col(k) = (tp - tm) / (2 * h_[k]);
  }
  out.a = t0 - out.B * p0_;
  for (std::size_t i = 0; i < probes_.size(); ++i) {
    const Probe& pr = probes_[i];
    const Eigen::VectorXd t = torque(m, pr.act, probe_id_[i], q, poses, tendon, points);
    const Eigen::VectorXd lin = out.B * pr.p + out.a;
    const double scale = std::max({t.cwiseAbs().maxCoeff(), t0.cwiseAbs().maxCoeff(), 1e-12});
    if ((t - lin).cwiseAbs().maxCoeff() > 1e-9 * scale)
      throw std::invalid_argument("actuation torques are not linear in the free parameters " + pr.where +
                                  " (the linear design QP needs them linear over their bounds)");
  }
  return out;
}

LinearActuation linear_actuation(const model::HandModel& m, const std::vector<double>& values,
                                 const std::vector<int>& free, const Eigen::VectorXd& lower,
                                 const Eigen::VectorXd& upper, const Eigen::VectorXd& q, double tendon_force) {
  const ActuationLinearization lin(m, values, free, lower, upper, tendon_force);
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(m, q, poses);
  return lin.at(m, q, poses);
}

}  // namespace eigenhand::blocks
