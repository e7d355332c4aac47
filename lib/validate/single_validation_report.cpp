#include "lib/validate/single_validation_report.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lib/io/json_numbers.hpp"
#include "lib/io/json_values.hpp"
#include "lib/io/number_format.hpp"
#include "lib/sim/simulate_report.hpp"
#include "lib/validate/validation_report.hpp"

namespace eigenhand::validate {
namespace {

// Four significant digits, for the summary on stdout.
std::string g4(double v) { return io::format_significant(v, 4); }

nlohmann::ordered_json rollout_json(const RolloutResult& r, bool timings) {
  nlohmann::ordered_json j;
  j["outcome"] = r.outcome;
  j["held"] = r.held;
  j["contacts"] = r.contacts;
  j["contact_normal_force"] = io::json_number(r.contact_normal_force);
  j["release_displacement"] = io::json_number(r.release_displacement);
  j["release_rotation"] = io::json_number(r.release_rotation);
  j["directions_held"] = r.directions_held;
  j["directions"] = nlohmann::json::array();
  for (const auto& d : r.directions)
    j["directions"].push_back({{"gravity_direction", {d.direction.x(), d.direction.y(), d.direction.z()}},
                               {"held", d.held},
                               {"max_displacement", io::json_number(d.max_displacement)},
                               {"max_rotation", io::json_number(d.max_rotation)},
                               {"drift_velocity", io::json_number(d.drift_velocity)},
                               {"seconds_held", d.seconds_held}});
  j["steps"] = r.steps;
  j["simulated_seconds"] = r.simulated;
  if (timings) j["seconds"] = r.seconds;
  return j;
}

}  // namespace

std::string single_validation_json(const model::HandModel& m, const std::string& object_file, const SingleValidation& v,
                                   bool timings) {
  const sim::CandidateResult& q = v.quasistatic;
  nlohmann::ordered_json j;
  j["design"] = m.name;
  j["object"] = object_file;
  j["object_pose"] = io::pose_json(q.object_pose);
  j["object_mass"] = v.exported.object_mass;
  j["object_pieces"] = v.exported.object_pieces;
  j["quasistatic"] = {{"outcome", sim::outcome_text(q)},
                      {"final_unbalance", io::json_number(q.closing.final_unbalance)},
                      {"epsilon", io::json_number(q.closing.epsilon)}};
  if (timings) j["quasistatic"]["seconds"] = q.seconds;
  j["mujoco"] = rollout_json(v.rollout, timings);
  return io::shortest_json_numbers(j.dump(2)) + "\n";
}

std::string rollout_trace_csv(const RolloutResult& r) {
  std::ostringstream t;
  t << "phase,time,displacement,rotation,actuation,contacts\n";
  for (const auto& x : r.trace)
    t << x.phase << "," << io::format_round_trip(x.time) << "," << io::format_round_trip(x.displacement) << ","
      << io::format_round_trip(x.rotation) << "," << io::format_round_trip(x.actuation) << "," << x.contacts << "\n";
  return t.str();
}

std::string single_validation_summary(const model::HandModel& m, const std::string& object_file,
                                      const SingleValidation& v) {
  const sim::CandidateResult& q = v.quasistatic;
  const RolloutResult& r = v.rollout;
  std::ostringstream out;
  out << "design " << m.name << ", object " << object_file << " (" << v.exported.object_pieces << " convex pieces, "
      << g4(v.exported.object_mass) << " kg)\n";
  out << "quasistatic: " << sim::outcome_text(q) << ", final unbalance " << g4(q.closing.final_unbalance)
      << " N, epsilon " << g4(q.closing.epsilon) << ", " << g4(1e3 * q.seconds) << " ms\n";
  out << "mujoco: " << r.outcome << " (" << r.contacts << " contacts, " << g4(r.contact_normal_force)
      << " N normal after closing; release moved " << g4(1e3 * r.release_displacement) << " mm)\n";
  for (const auto& d : r.directions)
    out << "  gravity " << axis_label(d.direction) << ": " << (d.held ? "held" : "lost") << ", max "
        << g4(1e3 * d.max_displacement) << " mm, " << g4(d.max_rotation) << " rad"
        << (d.held ? ", drift " + g4(1e6 * d.drift_velocity) + " um/s" : "") << "\n";
  out << "  " << r.steps << " steps (" << g4(r.simulated) << " s simulated), " << g4(1e3 * r.seconds) << " ms\n";
  return out.str();
}

}  // namespace eigenhand::validate
