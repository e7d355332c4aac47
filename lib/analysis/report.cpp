#include "lib/io/number_format.hpp"
#include "lib/analysis/report.hpp"
#include "lib/io/json_numbers.hpp"

#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace eigenhand::analysis {
namespace {

// %.9g keeps files short and stable across runs and thread counts.
std::string num(double v) { return io::format_significant(v, 9); }

std::string joined(const Eigen::VectorXd& v) {
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ";" : "") + num(v[i]);
  return s;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

nlohmann::ordered_json vec(const Eigen::VectorXd& v) {
  auto a = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(std::stod(num(v[i])));
  return a;
}

}  // namespace

std::string render_table(const ReportContext& c, const pool::Pool& p, const std::vector<EquilibriumResult>& r) {
  std::ostringstream o;
  o << "design " << c.design_name << " (" << c.design_file << "), pool " << c.pool_file << ", " << p.grasps.size()
    << " grasps, friction edges " << p.friction_edges << ", tendon force "
    << (c.settings && c.settings->tendon_force ? num(*c.settings->tendon_force) + " N" : std::string("free")) << "\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-24s %-12s %-11s %12s %11s %11s %12s %5s\n", "grasp", "object", "status",
                "unbalanced[N]", "sum_nu[N]", "tendon[N]", "joint_res[Nm]", "iters");
  o << line;
  std::map<std::string, int> counts;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const auto& g = p.grasps[i];
    const auto& e = r[i];
    counts[to_string(e.status)]++;
    std::snprintf(line, sizeof line, "%-24s %-12s %-11s %12.4e %11.4e %11s %12.3e %5d\n", g.id.c_str(), g.object.c_str(),
                  to_string(e.status), e.unbalanced, e.total_normal_force, joined(e.tendon_forces).c_str(),
                  e.joint_residual, e.iterations);
    o << line;
  }
  o << "summary:";
  for (const char* s : {"stable", "unbalanced", "slip", "solver_failure"}) o << " " << s << " " << counts[s];
  o << "\n";
  return o.str();
}

std::string render_json(const ReportContext& c, const pool::Pool& p, const std::vector<EquilibriumResult>& r) {
  nlohmann::ordered_json j;
  j["format"] = "eigenhand-analysis/1";
  j["design"] = c.design_name;
  j["pool"] = c.pool_file;
  j["friction_edges"] = p.friction_edges;
  if (c.settings && c.settings->tendon_force) j["tendon_force"] = *c.settings->tendon_force;
  else j["tendon_force"] = nullptr;
  std::map<std::string, int> counts;
  auto grasps = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.size(); ++i) {
    const auto& e = r[i];
    counts[to_string(e.status)]++;
    nlohmann::ordered_json g;
    g["id"] = p.grasps[i].id;
    g["object"] = p.grasps[i].object;
    g["status"] = to_string(e.status);
    g["unbalanced"] = std::stod(num(e.unbalanced));
    g["total_normal_force"] = std::stod(num(e.total_normal_force));
    g["normal_forces"] = vec(e.normal_forces);
    g["tendon_forces"] = vec(e.tendon_forces);
    g["joint_residual"] = std::stod(num(e.joint_residual));
    auto w = nlohmann::ordered_json::array();
    for (int k = 0; k < 6; ++k) w.push_back(std::stod(num(e.object_wrench[k])));
    g["object_wrench"] = w;
    g["solver"] = {{"backend", e.backend}, {"status", solvers::to_string(e.solver_status)}, {"iterations", e.iterations},
                   {"message", e.message}};
    grasps.push_back(g);
  }
  j["warnings"] = p.warnings;  // the loader's (a joint at a limit with no stop stated)
  j["summary"] = {{"stable", counts["stable"]}, {"unbalanced", counts["unbalanced"]}, {"slip", counts["slip"]},
                  {"solver_failure", counts["solver_failure"]}};
  j["grasps"] = grasps;
  return io::shortest_json_numbers(j.dump(2)) + "\n";
}

std::string render_csv(const pool::Pool& p, const std::vector<EquilibriumResult>& r) {
  std::ostringstream o;
  o << "id,object,status,unbalanced,total_normal_force,normal_forces,tendon_forces,joint_residual,solver_backend,"
       "solver_status,iterations\n";
  for (std::size_t i = 0; i < r.size(); ++i) {
    const auto& e = r[i];
    o << csv_field(p.grasps[i].id) << "," << csv_field(p.grasps[i].object) << "," << to_string(e.status) << ","
      << num(e.unbalanced) << "," << num(e.total_normal_force) << "," << joined(e.normal_forces) << ","
      << joined(e.tendon_forces) << "," << num(e.joint_residual) << "," << e.backend << ","
      << solvers::to_string(e.solver_status) << "," << e.iterations << "\n";
  }
  return o.str();
}

}  // namespace eigenhand::analysis
