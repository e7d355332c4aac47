#include "lib/io/number_format.hpp"
#include "lib/quality/quality_report.hpp"

#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lib/blocks/grasp_blocks.hpp"
#include "lib/io/json_numbers.hpp"

namespace eigenhand::quality {
namespace {

// %.9g, as the analysis reports: short, and stable across runs.
std::string num(double v) { return io::format_significant(v, 9); }

double rounded(double v) { return std::stod(num(v)); }

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::map<std::string, int> status_counts(const std::vector<GwsQuality>& q) {
  std::map<std::string, int> counts;
  for (const auto& e : q) counts[to_string(e.status)]++;
  return counts;
}

}  // namespace

std::vector<GwsQuality> pool_quality(const model::HandModel& m, const pool::Pool& p) {
  // Only G is used; the actuation is resolved because the blocks want it.
  const model::ResolvedActuation act = model::resolve_actuation(m, m.parameter_values());
  blocks::GraspBlocks ws;
  std::vector<GwsQuality> out;
  out.reserve(p.grasps.size());
  for (const pool::Grasp& g : p.grasps) {
    blocks::build_grasp_blocks(m, act, g, p.friction_edges, ws);
    out.push_back(grasp_quality(m, g, ws));
  }
  return out;
}

int count_at_least(const std::vector<GwsQuality>& q, double threshold) {
  int n = 0;
  for (const auto& e : q) n += e.epsilon >= threshold;
  return n;
}

std::string render_quality_table(const QualityReportContext& c, const model::HandModel& m, const pool::Pool& p,
                                 const std::vector<GwsQuality>& q) {
  std::ostringstream o;
  o << "design " << c.design_name << " (" << c.design_file << "), pool " << c.pool_file << ", " << p.grasps.size()
    << " grasps, friction edges " << p.friction_edges << "; norm-1 GWS, torques over rho\n";
  char line[512];
  std::snprintf(line, sizeof line, "%-24s %-12s %12s %12s %7s %8s  %s\n", "grasp", "object", "epsilon[-]", "volume[-]",
                "facets", "rho[m]", "status");
  o << line;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const auto& g = p.grasps[i];
    const auto& e = q[i];
    std::snprintf(line, sizeof line, "%-24s %-12s %12.5g %12.5g %7d %8.4g  %s%s%s\n", g.id.c_str(), g.object.c_str(),
                  e.epsilon, e.volume, e.facets, gws_length_scale(m, g), to_string(e.status),
                  e.message.empty() ? "" : ": ", e.message.c_str());
    o << line;
  }
  const auto counts = status_counts(q);
  o << "summary:";
  for (const char* s : {"ok", "not_form_closed", "degenerate", "error"}) o << " " << s << " " << (counts.count(s) ? counts.at(s) : 0);
  o << "; epsilon >= " << num(c.threshold) << ": " << count_at_least(q, c.threshold) << " of " << q.size() << "\n";
  return o.str();
}

std::string render_quality_csv(const model::HandModel& m, const pool::Pool& p, const std::vector<GwsQuality>& q) {
  std::ostringstream o;
  o << "id,object,epsilon,volume,facets,status,rho,message\n";
  for (std::size_t i = 0; i < q.size(); ++i) {
    const auto& e = q[i];
    o << csv_field(p.grasps[i].id) << "," << csv_field(p.grasps[i].object) << "," << num(e.epsilon) << ","
      << num(e.volume) << "," << e.facets << "," << to_string(e.status) << "," << num(gws_length_scale(m, p.grasps[i]))
      << "," << csv_field(e.message) << "\n";
  }
  return o.str();
}

std::string render_quality_json(const QualityReportContext& c, const model::HandModel& m, const pool::Pool& p,
                                const std::vector<GwsQuality>& q) {
  nlohmann::ordered_json j;
  j["format"] = "eigenhand-quality/1";
  j["design"] = c.design_name;
  j["pool"] = c.pool_file;
  j["friction_edges"] = p.friction_edges;
  j["metric"] = "norm-1 GWS epsilon (Ferrari & Canny 1992), wrenches (f, tau/rho) of unit normal force";
  const auto counts = status_counts(q);
  j["summary"] = {{"ok", counts.count("ok") ? counts.at("ok") : 0},
                  {"not_form_closed", counts.count("not_form_closed") ? counts.at("not_form_closed") : 0},
                  {"degenerate", counts.count("degenerate") ? counts.at("degenerate") : 0},
                  {"error", counts.count("error") ? counts.at("error") : 0},
                  {"threshold", c.threshold},
                  {"at_least_threshold", count_at_least(q, c.threshold)}};
  auto grasps = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < q.size(); ++i) {
    const auto& e = q[i];
    nlohmann::ordered_json g;
    g["id"] = p.grasps[i].id;
    g["object"] = p.grasps[i].object;
    g["epsilon"] = rounded(e.epsilon);
    g["volume"] = rounded(e.volume);
    g["facets"] = e.facets;
    g["points"] = e.points;
    g["rank"] = e.rank;
    g["rho"] = rounded(gws_length_scale(m, p.grasps[i]));
    g["status"] = to_string(e.status);
    g["message"] = e.message;
    grasps.push_back(g);
  }
  j["grasps"] = grasps;
  return io::shortest_json_numbers(j.dump(2)) + "\n";
}

}  // namespace eigenhand::quality
