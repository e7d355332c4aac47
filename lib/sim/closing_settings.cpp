// The closing's vocabulary, apart from the closing itself (lib/sim/closing.cpp):
// the names of its outcomes, the validation of its settings, and its final
// posture and contacts as a pool grasp.
#include "lib/sim/closing.hpp"

#include <cmath>
#include <string>

namespace eigenhand::sim {

const char *to_string(ClosingStatus s) {
  switch (s) {
    case ClosingStatus::stable:
      return "stable";
    case ClosingStatus::unbalanced:
      return "unbalanced";
    case ClosingStatus::slip:
      return "slip";
    case ClosingStatus::closing_slip:
      return "closing_slip";
    case ClosingStatus::closing_unbalanced:
      return "closing_unbalanced";
    case ClosingStatus::low_epsilon:
      return "low_epsilon";
    case ClosingStatus::no_contact:
      return "no_contact";
    case ClosingStatus::initial_collision:
      return "initial_collision";
    case ClosingStatus::step_limit:
      return "step_limit";
    case ClosingStatus::solver_failure:
      return "solver_failure";
  }
  return "unknown";
}

bool is_stable(ClosingStatus s) { return s == ClosingStatus::stable; }

pool::Grasp closing_grasp(const ClosingResult &c, const Eigen::Vector3d &object_origin, std::string id, std::string object) {
  pool::Grasp g;
  g.id = std::move(id);
  g.object = std::move(object);
  g.q = c.q;
  g.object_origin = object_origin;
  g.contacts = c.contacts;
  g.stops = c.stops;
  return g;
}

bool ClosingSettings::IsValid(std::string *why) const {
  auto bad = [&](const char *w) {
    if (why) *why = w;
    return false;
  };
  if (!(contact_tolerance > 0 && std::isfinite(contact_tolerance))) return bad("contact_tolerance must be > 0");
  if (!(max_joint_step > 0 && std::isfinite(max_joint_step))) return bad("max_joint_step must be > 0");
  if (!(unbalance_limit >= 0)) return bad("unbalance_limit must be >= 0");
  if (!(min_epsilon >= 0 && std::isfinite(min_epsilon))) return bad("min_epsilon must be finite and >= 0");
  if (!(friction >= 0 && std::isfinite(friction))) return bad("friction must be finite and >= 0");
  if (!(torsion >= 0 && std::isfinite(torsion))) return bad("torsion must be finite and >= 0");
  // 64 as in pools (pool_loader.cpp): finer cones change nothing measurable and the GWS hull grows with them.
  if (friction_edges < 3 || gws_friction_edges < 3 || friction_edges > 64 || gws_friction_edges > 64)
    return bad("friction_edges and gws_friction_edges must be between 3 and 64");
  if (max_steps < 1 || max_newton_iterations < 1) return bad("max_steps and max_newton_iterations must be >= 1");
  model::ContactModel cm;
  if (!contact_model.empty() && !model::contact_model_from_string(contact_model, &cm))
    return bad("contact_model must be pcwf or soft");
  for (const auto *set : {&loads, &capacity_loads})
    for (const ObjectLoad &l : *set)
      if (!l.force.allFinite() || !l.point.allFinite()) return bad("every load's force and point must be finite");
  if (!(capacity_limit > 0 && std::isfinite(capacity_limit)) || !(capacity_tolerance > 0 && capacity_tolerance < 1))
    return bad("capacity_limit must be finite and > 0, capacity_tolerance in (0, 1)");
  return qp.IsValid(why);
}

}  // namespace eigenhand::sim
