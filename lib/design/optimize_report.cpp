#include "lib/io/number_format.hpp"
#include "lib/design/optimize_report.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace eigenhand::design {
namespace {

std::string num(double v) { return io::format_significant(v, 10); }

nlohmann::ordered_json jnum(double v) {
  if (!std::isfinite(v)) return nullptr;
  return std::stod(num(v));
}

const char* active_name(int a) { return a < 0 ? "lower" : a > 0 ? "upper" : "none"; }

}  // namespace

double sum_of_squares(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return s;
}

std::string render_params_yaml(const OptimizeOutcome& o) {
  const auto& m = *o.model;
  const auto& s = *o.solution;
  std::ostringstream y;
  y << "# eigenhand optimize: global design QP (thesis 6.4.2) over the pool\n";
  y << "format: eigenhand-params/1\n";
  y << "design: " << m.name << "\n";
  y << "grasp_force: " << num(o.spec->grasp_force) << "   # N, total normal force per grasp\n";
  y << "tendon_force: " << num(o.spec->tendon_force) << "  # N\n";
  y << "status: " << solvers::to_string(s.solver.status) << "\n";
  y << "objective: " << num(s.objective) << "          # sum over grasps of squared torque residuals, (N m)^2\n";
  y << "baseline_objective: " << num(sum_of_squares(o.baseline_residual)) << "\n";
  y << "grasps_used: " << o.problem->qp.blocks.size() << "\n";
  y << "grasps_left_out: " << o.problem->excluded.size() << "\n";
  y << "parameters:\n";
  for (std::size_t k = 0; k < o.spec->free.size(); ++k) {
    const auto& par = m.parameters[static_cast<std::size_t>(o.spec->free[k])];
    y << "  " << par.name << ": {value: " << num(s.p[static_cast<Eigen::Index>(k)])
      << ", baseline: " << num(o.baseline_p[static_cast<Eigen::Index>(k)]) << ", min: " << num(o.spec->lower[static_cast<Eigen::Index>(k)])
      << ", max: " << num(o.spec->upper[static_cast<Eigen::Index>(k)]) << ", active: " << active_name(s.active[k]) << "}\n";
  }
  y << "solver: {backend: " << o.backend << ", iterations: " << s.solver.iterations
    << ", primal_residual: " << num(s.solver.primal_residual) << ", dual_residual: " << num(s.solver.dual_residual)
    << ", complementarity: " << num(s.solver.complementarity) << "}\n";
  return y.str();
}

std::string render_params_json(const OptimizeOutcome& o) {
  const auto& m = *o.model;
  const auto& s = *o.solution;
  nlohmann::ordered_json j;
  j["format"] = "eigenhand-params/1";
  j["design"] = m.name;
  j["grasp_force"] = jnum(o.spec->grasp_force);
  j["tendon_force"] = jnum(o.spec->tendon_force);
  j["status"] = solvers::to_string(s.solver.status);
  j["objective"] = jnum(s.objective);
  j["baseline_objective"] = jnum(sum_of_squares(o.baseline_residual));
  auto params = nlohmann::ordered_json::object();
  for (std::size_t k = 0; k < o.spec->free.size(); ++k) {
    const auto kk = static_cast<Eigen::Index>(k);
    const auto& par = m.parameters[static_cast<std::size_t>(o.spec->free[k])];
    params[par.name] = {{"value", jnum(s.p[kk])},          {"baseline", jnum(o.baseline_p[kk])},
                        {"min", jnum(o.spec->lower[kk])},  {"max", jnum(o.spec->upper[kk])},
                        {"active", active_name(s.active[k])}};
  }
  j["parameters"] = params;
  auto left = nlohmann::ordered_json::array();
  for (const auto& e : o.problem->excluded) left.push_back({{"id", o.pool->grasps[static_cast<std::size_t>(e.grasp)].id}, {"reason", e.reason}});
  j["grasps_used"] = o.problem->qp.blocks.size();
  j["grasps_left_out"] = left;
  j["solver"] = {{"backend", o.backend},
                 {"status", solvers::to_string(s.solver.status)},
                 {"message", s.solver.message},
                 {"iterations", s.solver.iterations},
                 {"primal_residual", jnum(s.solver.primal_residual)},
                 {"dual_residual", jnum(s.solver.dual_residual)},
                 {"complementarity", jnum(s.solver.complementarity)}};
  return j.dump(2) + "\n";
}

std::string render_per_grasp_csv(const OptimizeOutcome& o) {
  std::ostringstream c;
  c << "id,object,used,optimized_residual,baseline_residual,note\n";
  for (std::size_t b = 0; b < o.problem->grasp_of_block.size(); ++b) {
    const auto& g = o.pool->grasps[static_cast<std::size_t>(o.problem->grasp_of_block[b])];
    c << g.id << "," << g.object << ",yes," << num(o.optimized_residual[b]) << "," << num(o.baseline_residual[b]) << ",\n";
  }
  for (const auto& e : o.problem->excluded) {
    const auto& g = o.pool->grasps[static_cast<std::size_t>(e.grasp)];
    c << g.id << "," << g.object << ",no,,," << "\"" << e.reason << "\"\n";
  }
  return c.str();
}

}  // namespace eigenhand::design
