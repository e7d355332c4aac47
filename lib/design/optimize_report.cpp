#include "lib/io/number_format.hpp"
#include "lib/design/optimize_report.hpp"
#include "lib/io/json_numbers.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <yaml-cpp/yaml.h>

namespace eigenhand::design {
namespace {

std::string num(double v) { return io::format_significant(v, 10); }

// A string as one double-quoted YAML scalar (quotes, backslashes and control
// characters escaped by yaml-cpp's emitter).
std::string yaml_quoted(const std::string& text) {
  YAML::Emitter e;
  e << YAML::DoubleQuoted << text;
  return e.c_str();
}

nlohmann::ordered_json jnum(double v) {
  if (!std::isfinite(v)) return nullptr;
  return std::stod(num(v));
}

const char* active_name(int a) { return a < 0 ? "lower" : a > 0 ? "upper" : "none"; }

std::string counts_flow(const StatusCounts& c) {
  return "{stable: " + std::to_string(c.stable) + ", unbalanced: " + std::to_string(c.unbalanced) + ", slip: " + std::to_string(c.slip) +
         ", failed: " + std::to_string(c.failed) + "}";
}

nlohmann::ordered_json counts_json(const StatusCounts& c) {
  return {{"stable", c.stable}, {"unbalanced", c.unbalanced}, {"slip", c.slip}, {"failed", c.failed}};
}

double weighted_norms(const OptimizeOutcome& o) {
  double f = 0;
  for (std::size_t b = 0; b < o.optimized_residual.size(); ++b)
    f += o.weight[static_cast<std::size_t>(o.problem.grasp_of_block[b])] * o.optimized_residual[b];
  return f;
}

const char* kModeKey[2] = {"tension_free", "at_actuator_force"};

const StatusCounts* object_counts(const PoolVerdicts& v, const std::string& object) {
  for (const auto& [name, c] : v.per_object)
    if (name == object) return &c;
  return nullptr;
}

const char* status_of(const PoolVerdicts& v, std::size_t grasp) {
  return v.ran && grasp < v.status.size() ? analysis::to_string(v.status[grasp]) : "";
}

}  // namespace

double sum_of_squares(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return s;
}

std::string render_params_yaml(const OptimizeOutcome& o) {
  const auto& m = o.model;
  const auto& s = o.solution;
  std::ostringstream y;
  y << "# eigenhand optimize: global design QP (thesis 6.4.2) over the pool\n";
  y << "format: eigenhand-params/1\n";
  y << "design: " << m.name << "\n";
  y << "grasp_force: " << num(o.spec.grasp_force) << "   # N, total normal force per grasp\n";
  if (!o.spec.grasp_forces.empty())
    y << "grasp_force_per_weight: " << num(o.grasp_force_per_weight) << "   # each grasp with an object_mass: this times its weight\n";
  y << "tendon_force: " << num(o.spec.tendon_force) << "  # N\n";
  y << "status: " << solvers::to_string(s.solver.status) << "\n";
  y << "objective_kind: " << to_string(o.objective) << (o.objective == DesignObjective::reweighted ? "   # round " + std::to_string(o.chosen_round) + " kept" : "") << "\n";
  if (o.objective == DesignObjective::squares)
    y << "objective: " << num(s.objective) << "          # sum over grasps of squared torque residuals, (N m)^2\n";
  else
    y << "objective: " << num(sum_of_squares(o.optimized_residual)) << "          # sum over grasps of squared torque residuals, (N m)^2\n"
      << "sum_of_residuals: " << num(weighted_norms(o)) << "   # sum over grasps of weight x residual, N m (what " << to_string(o.objective)
      << " lowers)\n";
  y << "baseline_objective: " << num(sum_of_squares(o.baseline_residual)) << "\n";
  y << "grasps_used: " << o.problem.qp.blocks.size() << "\n";
  y << "grasps_left_out: " << o.problem.excluded.size() << "\n";
  y << "parameters:\n";
  for (std::size_t k = 0; k < o.spec.free.size(); ++k) {
    const auto& par = m.parameters[static_cast<std::size_t>(o.spec.free[k])];
    y << "  " << par.name << ": {value: " << num(s.p[static_cast<Eigen::Index>(k)])
      << ", baseline: " << num(o.baseline_p[static_cast<Eigen::Index>(k)]) << ", min: " << num(o.spec.lower[static_cast<Eigen::Index>(k)])
      << ", max: " << num(o.spec.upper[static_cast<Eigen::Index>(k)]) << ", active: " << active_name(s.active[k]) << "}\n";
  }
  y << "counts:   # grasps of the pool by the per-grasp analysis of `eigenhand analyze`\n";
  for (int mode = 0; mode < 2; ++mode) {
    const PoolVerdicts& b = o.verdicts[kBaseline][mode];
    const PoolVerdicts& x = o.verdicts[kOptimized][mode];
    if (!b.ran) {
      y << "  " << kModeKey[mode] << ": null   # " << b.note << "\n";
      continue;
    }
    y << "  " << kModeKey[mode] << ":" << (b.tendon_force ? "   # tendon force " + num(*b.tendon_force) + " N" : "") << "\n";
    y << "    baseline: " << counts_flow(b.total) << "\n    optimized: " << counts_flow(x.total) << "\n";
    y << "    per_object:\n";
    for (const auto& [name, c] : b.per_object) {
      const StatusCounts* xc = object_counts(x, name);
      y << "      " << name << ": {baseline: " << counts_flow(c) << ", optimized: " << (xc ? counts_flow(*xc) : "null") << "}\n";
    }
  }
  y << "warnings:" << (o.warnings.empty() ? " []" : "") << "\n";
  for (const auto& w : o.warnings) y << "  - " << yaml_quoted(w) << "\n";
  y << "solver: {backend: " << o.backend << ", iterations: " << s.solver.iterations
    << ", primal_residual: " << num(s.solver.primal_residual) << ", dual_residual: " << num(s.solver.dual_residual)
    << ", complementarity: " << num(s.solver.complementarity) << "}\n";
  return y.str();
}

std::string render_params_json(const OptimizeOutcome& o) {
  const auto& m = o.model;
  const auto& s = o.solution;
  nlohmann::ordered_json j;
  j["format"] = "eigenhand-params/1";
  j["design"] = m.name;
  j["grasp_force"] = jnum(o.spec.grasp_force);
  if (!o.spec.grasp_forces.empty()) j["grasp_force_per_weight"] = jnum(o.grasp_force_per_weight);
  j["tendon_force"] = jnum(o.spec.tendon_force);
  j["status"] = solvers::to_string(s.solver.status);
  j["objective_kind"] = to_string(o.objective);
  j["chosen_round"] = o.chosen_round;
  j["objective"] = jnum(o.objective == DesignObjective::squares ? s.objective : sum_of_squares(o.optimized_residual));
  if (o.objective != DesignObjective::squares) j["sum_of_residuals"] = jnum(weighted_norms(o));
  j["baseline_objective"] = jnum(sum_of_squares(o.baseline_residual));
  auto params = nlohmann::ordered_json::object();
  for (std::size_t k = 0; k < o.spec.free.size(); ++k) {
    const auto kk = static_cast<Eigen::Index>(k);
    const auto& par = m.parameters[static_cast<std::size_t>(o.spec.free[k])];
    params[par.name] = {{"value", jnum(s.p[kk])},          {"baseline", jnum(o.baseline_p[kk])},
                        {"min", jnum(o.spec.lower[kk])},  {"max", jnum(o.spec.upper[kk])},
                        {"active", active_name(s.active[k])}};
  }
  j["parameters"] = params;
  auto counts = nlohmann::ordered_json::object();
  for (int mode = 0; mode < 2; ++mode) {
    const PoolVerdicts& b = o.verdicts[kBaseline][mode];
    const PoolVerdicts& x = o.verdicts[kOptimized][mode];
    if (!b.ran) {
      counts[kModeKey[mode]] = {{"note", b.note}};
      continue;
    }
    nlohmann::ordered_json c;
    c["tendon_force"] = b.tendon_force ? jnum(*b.tendon_force) : nlohmann::ordered_json(nullptr);
    c["baseline"] = counts_json(b.total);
    c["optimized"] = counts_json(x.total);
    auto per = nlohmann::ordered_json::object();
    for (const auto& [name, bc] : b.per_object) {
      const StatusCounts* xc = object_counts(x, name);
      per[name] = {{"baseline", counts_json(bc)}, {"optimized", xc ? counts_json(*xc) : nlohmann::ordered_json(nullptr)}};
    }
    c["per_object"] = per;
    counts[kModeKey[mode]] = c;
  }
  j["counts"] = counts;
  j["warnings"] = o.warnings;
  auto left = nlohmann::ordered_json::array();
  for (const auto& e : o.problem.excluded) left.push_back({{"id", o.pool.grasps[static_cast<std::size_t>(e.grasp)].id}, {"reason", e.reason}});
  j["grasps_used"] = o.problem.qp.blocks.size();
  j["grasps_left_out"] = left;
  j["solver"] = {{"backend", o.backend},
                 {"status", solvers::to_string(s.solver.status)},
                 {"message", s.solver.message},
                 {"iterations", s.solver.iterations},
                 {"primal_residual", jnum(s.solver.primal_residual)},
                 {"dual_residual", jnum(s.solver.dual_residual)},
                 {"complementarity", jnum(s.solver.complementarity)}};
  return io::shortest_json_numbers(j.dump(2)) + "\n";
}

std::string render_per_grasp_csv(const OptimizeOutcome& o) {
  std::ostringstream c;
  c << "id,object,weight,used,optimized_residual,baseline_residual,baseline_status_free,optimized_status_free,"
       "baseline_status_fixed,optimized_status_fixed,note\n";
  const auto statuses = [&](std::size_t gi) {
    return std::string(status_of(o.verdicts[kBaseline][kTensionFree], gi)) + "," + status_of(o.verdicts[kOptimized][kTensionFree], gi) + "," +
           status_of(o.verdicts[kBaseline][kAtActuatorForce], gi) + "," + status_of(o.verdicts[kOptimized][kAtActuatorForce], gi);
  };
  for (std::size_t b = 0; b < o.problem.grasp_of_block.size(); ++b) {
    const auto gi = static_cast<std::size_t>(o.problem.grasp_of_block[b]);
    const auto& g = o.pool.grasps[gi];
    c << g.id << "," << g.object << "," << num(o.weight[gi]) << ",yes," << num(o.optimized_residual[b]) << "," << num(o.baseline_residual[b])
      << "," << statuses(gi) << ",\n";
  }
  for (const auto& e : o.problem.excluded) {
    const auto gi = static_cast<std::size_t>(e.grasp);
    const auto& g = o.pool.grasps[gi];
    c << g.id << "," << g.object << "," << num(o.weight[gi]) << ",no,,," << statuses(gi) << ",\"" << e.reason << "\"\n";
  }
  return c.str();
}

std::string render_rounds_csv(const OptimizeOutcome& o, bool with_times) {
  std::ostringstream c;
  c << "round,objective,solves,sum_of_squares_Nm2,sum_of_residuals_Nm,stable_free,stable_fixed,kept" << (with_times ? ",seconds" : "") << "\n";
  for (std::size_t k = 0; k < o.rounds.size(); ++k) {
    const ObjectiveRound& r = o.rounds[k];
    const auto& counts = o.round_counts[k];
    c << k << "," << to_string(o.objective) << "," << r.steps << "," << num(r.sum_of_squares) << "," << num(r.sum_of_norms) << ","
      << (counts.empty() ? "" : std::to_string(counts[kTensionFree].stable)) << ","
      << (counts.empty() || !o.verdicts[kBaseline][kAtActuatorForce].ran ? "" : std::to_string(counts[kAtActuatorForce].stable)) << ","
      << (static_cast<int>(k) == o.chosen_round ? "yes" : "no");
    if (with_times) c << "," << num(r.seconds);
    c << "\n";
  }
  return c.str();
}

std::string render_counts_table(const OptimizeOutcome& o) {
  std::ostringstream t;
  for (int mode = 0; mode < 2; ++mode) {
    const PoolVerdicts& b = o.verdicts[kBaseline][mode];
    const PoolVerdicts& x = o.verdicts[kOptimized][mode];
    if (!b.ran) {
      t << b.note << "\n";
      continue;
    }
    t << "stable grasps " << (mode == kTensionFree ? "with the tension free" : "at the actuator force (" + num(*b.tendon_force) + " N)")
      << ":\n  object            baseline  optimized  of\n";
    char line[160];
    for (const auto& [name, bc] : b.per_object) {
      const StatusCounts* xc = object_counts(x, name);
      std::snprintf(line, sizeof line, "  %-16s %9d %10d %4d\n", name.c_str(), bc.stable, xc ? xc->stable : 0, bc.total());
      t << line;
    }
    std::snprintf(line, sizeof line, "  %-16s %9d %10d %4d\n", "all", b.total.stable, x.total.stable, b.total.total());
    t << line;
  }
  return t.str();
}

}  // namespace eigenhand::design
