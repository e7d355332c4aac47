#include "lib/sim/simulate_report.hpp"

#include <nlohmann/json.hpp>
#include <sstream>

#include "lib/io/json_numbers.hpp"
#include "lib/io/json_values.hpp"
#include "lib/io/number_format.hpp"

namespace eigenhand::sim {
namespace {

const std::string& dof_name(const model::HandModel& m, int dof) {
  return m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(dof)])].name;
}

std::string num(double v) { return io::format_round_trip(v); }

nlohmann::ordered_json contacts_json(const model::HandModel& m, const ClosingResult& c) {
  nlohmann::ordered_json out = nlohmann::json::array();
  for (std::size_t k = 0; k < c.contacts.size(); ++k) {
    const auto& ct = c.contacts[k];
    nlohmann::ordered_json e;
    e["link"] = m.links[static_cast<std::size_t>(ct.link)].name;
    e["position"] = {ct.position.x(), ct.position.y(), ct.position.z()};
    e["normal"] = {ct.normal.x(), ct.normal.y(), ct.normal.z()};
    if (c.final_qp.normal_forces.size() == static_cast<Eigen::Index>(c.contacts.size()))
      e["normal_force"] = io::json_number(c.final_qp.normal_forces[static_cast<Eigen::Index>(k)]);
    out.push_back(e);
  }
  return out;
}

nlohmann::ordered_json events_json(const model::HandModel& m, const ClosingResult& c) {
  nlohmann::ordered_json out = nlohmann::json::array();
  for (const auto& ev : c.events)
    out.push_back({{"actuation", ev.actuation},
                   {"link", m.links[static_cast<std::size_t>(ev.link)].name},
                   {"point", {ev.point.x(), ev.point.y(), ev.point.z()}},
                   {"normal", {ev.normal.x(), ev.normal.y(), ev.normal.z()}},
                   {"qp", analysis::to_string(ev.qp)},
                   {"unbalance", io::json_number(ev.unbalance)}});
  return out;
}

}  // namespace

std::string outcome_text(const CandidateResult& r) { return r.miss ? "miss" : to_string(r.closing.status); }

std::string simulate_json(const model::HandModel& m, const std::string& object_file, const CandidateResult& r) {
  const ClosingResult& c = r.closing;
  nlohmann::ordered_json j;
  j["design"] = m.name;
  j["object"] = object_file;
  j["outcome"] = outcome_text(r);
  j["message"] = c.message;
  j["object_pose"] = io::pose_json(r.object_pose);
  j["max_unbalance"] = io::json_number(c.max_unbalance);
  j["final_unbalance"] = io::json_number(c.final_unbalance);
  j["epsilon"] = io::json_number(c.epsilon);
  j["actuation"] = c.actuation;
  j["min_distance"] = io::json_number(c.min_distance);
  nlohmann::ordered_json q;
  for (int i = 0; i < m.dofs() && i < c.q.size(); ++i) q[dof_name(m, i)] = c.q[i];
  j["joints"] = q;
  nlohmann::ordered_json stops = nlohmann::ordered_json::object();
  for (const auto& [dof, side] : c.stops) stops[dof_name(m, dof)] = side > 0 ? "upper" : "lower";
  j["stops"] = stops;
  j["contacts"] = contacts_json(m, c);
  j["events"] = events_json(m, c);
  return io::shortest_json_numbers(j.dump(2)) + "\n";
}

std::string simulate_trace_csv(const model::HandModel& m, const ClosingResult& c) {
  std::ostringstream t;
  t << "step,actuation,tension,contacts";
  for (int i = 0; i < m.dofs(); ++i) t << "," << dof_name(m, i);
  t << "\n";
  const double force = m.actuators.empty() ? 0.0 : m.actuators[0].force;
  for (std::size_t k = 0; k < c.trace.size(); ++k) {
    t << k << "," << num(c.trace[k].actuation) << "," << num(c.trace[k].actuation * force) << "," << c.trace[k].contacts;
    for (int i = 0; i < c.trace[k].q.size(); ++i) t << "," << num(c.trace[k].q[i]);
    t << "\n";
  }
  return t.str();
}

std::string simulate_summary(const model::HandModel& m, const std::string& object_file, const CandidateResult& r) {
  const ClosingResult& c = r.closing;
  std::ostringstream out;
  out << "design " << m.name << ", object " << object_file << "\n";
  out << "outcome " << outcome_text(r) << (c.message.empty() ? "" : " (" + c.message + ")") << "\n";
  if (r.miss) return out.str();
  out << "contacts " << c.contacts.size() << ", actuation reached " << num(c.actuation) << ", max unbalance "
      << num(c.max_unbalance) << " N, final unbalance " << num(c.final_unbalance) << " N, epsilon " << num(c.epsilon)
      << "\n";
  for (const auto& ev : c.events)
    out << "  contact at s = " << num(ev.actuation) << " on " << m.links[static_cast<std::size_t>(ev.link)].name
        << ": QP " << analysis::to_string(ev.qp) << ", unbalance " << num(ev.unbalance) << " N\n";
  out << "steps " << c.steps << ", distance queries " << c.distance_queries << ", " << c.seconds * 1e3 << " ms\n";
  return out.str();
}

}  // namespace eigenhand::sim
