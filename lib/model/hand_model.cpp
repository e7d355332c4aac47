#include "lib/model/hand_model.hpp"

namespace eigenhand::model {

const char* to_string(ContactModel m) { return m == ContactModel::pcwf ? "pcwf" : "soft"; }

bool contact_model_from_string(const std::string& s, ContactModel* out) {
  if (s == "pcwf") *out = ContactModel::pcwf;
  else if (s == "soft") *out = ContactModel::soft;
  else return false;
  return true;
}

int HandModel::link_index(const std::string& n) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == n) return static_cast<int>(i);
  return -1;
}

int HandModel::joint_index(const std::string& n) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == n) return static_cast<int>(i);
  return -1;
}

std::vector<double> HandModel::parameter_values() const {
  std::vector<double> v;
  v.reserve(parameters.size());
  for (const auto& p : parameters) v.push_back(p.value);
  return v;
}

ResolvedActuation resolve_actuation(const HandModel& m, const std::vector<double>& pv) {
  ResolvedActuation r;
  const int n = m.dofs();
  r.stiffness.resize(n);
  r.rest.resize(n);
  for (int i = 0; i < n; ++i) {
    r.stiffness[i] = m.springs[static_cast<std::size_t>(i)].stiffness.evaluate(pv);
    r.rest[i] = m.springs[static_cast<std::size_t>(i)].rest.evaluate(pv);
  }
  r.actuators = static_cast<int>(m.actuators.size());
  for (const auto& t : m.tendons) {
    ResolvedActuation::Route route{t.actuator, t.ratio, {}, {}, {}};
    for (const auto& p : t.points) {
      route.links.push_back(p.link);
      route.points.emplace_back(p.x.evaluate(pv), p.y.evaluate(pv), p.z.evaluate(pv));
    }
    for (const auto& p : t.pulleys) {
      // On a mimic joint, -r q_joint = -(r multiplier) q_master - r offset.
      const Joint& j = m.joints[static_cast<std::size_t>(p.joint)];
      const double r = p.radius.evaluate(pv);
      route.pulleys.push_back({p.dof, r * j.dof_factor(), -r * (j.dof >= 0 ? 0.0 : j.offset)});
    }
    r.routes.push_back(std::move(route));
  }
  return r;
}

}  // namespace eigenhand::model
