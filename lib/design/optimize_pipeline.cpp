#include "lib/design/optimize_pipeline.hpp"

#include <algorithm>
#include <future>
#include <map>
#include <set>
#include <stdexcept>

#include "lib/design/design_writer.hpp"
#include "lib/io/input_error.hpp"
#include "lib/io/number_format.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/pool/transpose.hpp"

namespace eigenhand::design {
namespace {

void say(const OptimizeSettings& s, const std::string& line) {
  if (s.log) s.log(line);
}

// The spec's pools as one, each grasp with its weight (pool x object).
void load_pools(const OptimizeSpec& spec, const model::HandModel& m, OptimizeOutcome& o) {
  std::map<std::string, std::string> first_file;  // grasp id -> pool file
  std::set<std::string> objects;
  for (const WeightedPool& wp : spec.pools) {
    pool::PoolLoadOptions load;
    load.check_geometry = spec.geometry_check;
    pool::Pool p = pool::load_pool(wp.path, m, load);
    o.pool_warnings.insert(o.pool_warnings.end(), p.warnings.begin(), p.warnings.end());
    if (o.pool.grasps.empty() && o.pool.file.empty()) {
      o.pool.file = p.file;
      o.pool.design = p.design;
      o.pool.friction_edges = p.friction_edges;
    } else if (p.friction_edges != o.pool.friction_edges) {
      throw io::InputError(wp.path, 0, "friction_edges " + std::to_string(p.friction_edges) + " differs from " + o.pool.file + "'s " +
                                           std::to_string(o.pool.friction_edges) + "; pools optimized together must agree");
    }
    for (auto& g : p.grasps) {
      if (const auto [it, fresh] = first_file.emplace(g.id, wp.path); !fresh)
        throw io::InputError(wp.path, g.line, "grasp id '" + g.id + "' is also in " + it->second + "; ids must be unique across pools");
      objects.insert(g.object);
      const auto ow = spec.object_weights.find(g.object);
      o.weight.push_back(wp.weight * (ow == spec.object_weights.end() ? 1.0 : ow->second));
      o.pool.grasps.push_back(std::move(g));
    }
  }
  for (const auto& [name, w] : spec.object_weights)
    if (!objects.count(name)) throw io::InputError(spec.file, 0, "object_weights: no grasp of the pools is of object '" + name + "'");
  if (spec.transpose) {  // the thesis's pool went from 70 to 140 grasps this way
    pool::TransposeMap map;
    try {
      map = pool::transpose_map(m);
    } catch (const std::invalid_argument& e) {
      throw io::InputError(spec.file.empty() ? spec.design : spec.file, 0,
                           std::string(e.what()) + "; transposes need mirrored left_*/right_* links and joints (drop --transpose, or set transpose: false)");
    }
    const std::size_t n = o.pool.grasps.size();
    for (std::size_t i = 0; i < n; ++i) {
      o.pool.grasps.push_back(pool::transpose_grasp(map, o.pool.grasps[i]));
      o.weight.push_back(o.weight[i]);
    }
  }
}

// The design with the free parameters at `values` (full vector), as
// `eigenhand analyze --design EXPORTED` loads it.
model::HandModel design_at(const OptimizeSpec& spec, const model::HandModel& m, const DesignSpec& ds, const std::vector<double>& values) {
  std::map<std::string, double> overrides;
  for (int k : ds.free) {
    const auto& par = m.parameters[static_cast<std::size_t>(k)];
    if (values[static_cast<std::size_t>(k)] != par.value) overrides[par.name] = values[static_cast<std::size_t>(k)];
  }
  model::DesignSettings settings;  // the same package search path as `m` was loaded with
  settings.package_path = m.package_path;
  settings.use_ros_package_path = false;  // already in m.package_path, if it was used
  return model::load_design(spec.design, overrides, settings);
}

std::vector<double> values_of(const model::HandModel& m, const DesignSpec& ds, const Eigen::VectorXd& p) {
  std::vector<double> v = m.parameter_values();
  for (std::size_t k = 0; k < ds.free.size(); ++k) v[static_cast<std::size_t>(ds.free[k])] = p[static_cast<Eigen::Index>(k)];
  return written_values(m, v);
}

// Both tension modes of one design.
void judge(const OptimizeSpec& spec, const model::HandModel& m, const DesignSpec& ds, const std::vector<double>& values,
           const pool::Pool& pool, int threads, PoolVerdicts out[2]) {
  const model::HandModel at = design_at(spec, m, ds, values);
  out[kTensionFree] = judge_pool(at, pool, std::nullopt, threads);
  std::string why;
  if (const auto f = common_actuator_force(at, &why)) {
    out[kAtActuatorForce] = judge_pool(at, pool, *f, threads);
  } else {
    out[kAtActuatorForce].ran = false;
    out[kAtActuatorForce].note = "not judged at the actuator force: " + why;
  }
}

std::string counts_text(const StatusCounts& c) {
  return std::to_string(c.stable) + " stable, " + std::to_string(c.unbalanced) + " unbalanced, " + std::to_string(c.slip) + " slip" +
         (c.failed ? ", " + std::to_string(c.failed) + " solver failures" : "");
}

// grasp_force: {per_weight: K}: F_j = K m_j g for the grasps whose pool
// gives the object's mass, the design's F for the others (said in a warning).
void set_forces_from_weight(double k, OptimizeOutcome& o) {
  constexpr double kGravity = 9.80665;  // m/s^2, standard gravity
  int without = 0;
  o.spec.grasp_forces.clear();
  for (const pool::Grasp& g : o.pool.grasps) {
    if (!g.object_mass) ++without;
    o.spec.grasp_forces.push_back(g.object_mass ? k * *g.object_mass * kGravity : o.spec.grasp_force);
  }
  if (without > 0)
    o.pool_warnings.push_back(std::to_string(without) + " of " + std::to_string(o.pool.grasps.size()) +
                              " grasps give no object_mass: their total normal force is the design's grasp_force, " +
                              io::format_significant(o.spec.grasp_force) + " N");
}

// Work beside the solve: on its own thread when more than one is allowed,
// else where its result is asked for. Its results do not depend on which.
std::launch beside(const OptimizeSettings& s) { return s.threads > 1 ? std::launch::async : std::launch::deferred; }

void add_warnings(OptimizeOutcome& o) {
  const char* names[2] = {"with the tension free", "at the actuator force"};
  for (int mode = 0; mode < 2; ++mode) {
    const PoolVerdicts& b = o.verdicts[kBaseline][mode];
    const PoolVerdicts& x = o.verdicts[kOptimized][mode];
    if (!b.ran || !x.ran) continue;
    if (x.total.stable < b.total.stable)
      o.warnings.push_back("the optimum holds fewer grasps than the baseline " + std::string(names[mode]) + ": " +
                           std::to_string(x.total.stable) + " stable against " + std::to_string(b.total.stable) + " of " +
                           std::to_string(b.total.total()) + " (the objective lowers residuals, not the count; try objective: reweighted)");
  }
  bool all_at_bounds = !o.solution.active.empty();
  for (int a : o.solution.active) all_at_bounds &= a != 0;
  if (all_at_bounds) {
    std::string list;
    for (std::size_t k = 0; k < o.solution.active.size(); ++k)
      list += (k ? ", " : "") + o.model.parameters[static_cast<std::size_t>(o.spec.free[k])].name + " at its " +
              (o.solution.active[k] < 0 ? "lower" : "upper") + " bound";
    o.warnings.push_back("every free parameter ended at a bound (" + list + "): the bounds, not the pool, chose this design");
  }
}

}  // namespace

int primary_stable(const OptimizeOutcome& o, VerdictDesign d) {
  const PoolVerdicts& fixed = o.verdicts[d][kAtActuatorForce];
  return fixed.ran ? fixed.total.stable : o.verdicts[d][kTensionFree].total.stable;
}

OptimizeOutcome optimize(const OptimizeSpec& spec, const model::HandModel& m, const OptimizeSettings& settings) {
  OptimizeOutcome o;
  o.spec_file = spec.file;
  o.model = m;
  o.objective = spec.objective;
  o.backend = to_string(spec.backend);
  load_pools(spec, m, o);
  o.spec = resolve_design_spec(spec, m);
  o.spec.grasp_weight = o.weight;
  if (spec.grasp_force_per_weight) {
    o.grasp_force_per_weight = *spec.grasp_force_per_weight;
    set_forces_from_weight(*spec.grasp_force_per_weight, o);
  }
  const std::vector<double> base = baseline_values(spec, m);
  o.baseline_values = written_values(m, base);
  // The baseline's verdicts need the design and the pool only: they run
  // beside the problem's build and its solve (they write only
  // o.verdicts[kBaseline], which nothing else touches until get()), on one
  // thread fewer, so that the build and the solve keep a core.
  std::future<void> baseline_verdicts = std::async(beside(settings), [&] {
    judge(spec, m, o.spec, o.baseline_values, o.pool, std::max(1, settings.threads - 1), o.verdicts[kBaseline]);
  });
  try {
    o.problem = build_design_problem(m, o.pool, o.spec);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(spec.file, 0, e.what());
  }
  say(settings, std::to_string(o.problem.qp.blocks.size()) + " grasps (" + std::to_string(o.problem.excluded.size()) + " left out), " +
                    std::to_string(o.spec.free.size()) + " free parameters, objective " + to_string(spec.objective) + ", backend " +
                    o.backend);
  o.baseline_p.resize(static_cast<Eigen::Index>(o.spec.free.size()));
  for (std::size_t k = 0; k < o.spec.free.size(); ++k) o.baseline_p[static_cast<Eigen::Index>(k)] = base[static_cast<std::size_t>(o.spec.free[k])];
  // The baseline's residuals, too, run beside the solve.
  std::future<std::vector<double>> baseline_residual =
      std::async(beside(settings), [&] { return fixed_design_residuals(o.problem, o.baseline_p); });

  // Solve; for reweighted, judge every round and keep the one that holds the most.
  // The interior point takes every thread (its results are the same for any
  // number): the baseline's work beside it ends well before it does (the
  // main job: its solve 30-38 -> 27-32 ms on two cores).
  if (spec.objective == DesignObjective::squares) {
    ObjectiveRound r;
    r.solution = solve_design(o.problem, spec.backend, settings.threads);
    r.steps = 1;
    for (double x : r.solution.grasp_residual) r.sum_of_squares += x * x, r.sum_of_norms += x;
    r.seconds = r.solution.solver.seconds;
    o.rounds.push_back(r);
  } else if (spec.objective == DesignObjective::norms) {
    o.rounds.push_back(solve_norms(o.problem, spec.backend, spec.objective_settings));
  } else {
    o.rounds = solve_reweighted(o.problem, spec.backend, spec.objective_settings, [&](const ObjectiveRound& r) {
      say(settings, "round " + std::to_string(r.round) + ": sum of residuals " + io::format_significant(r.sum_of_norms, 6) + " N m, " +
                        std::to_string(r.steps) + " solves, " + io::format_significant(r.seconds, 3) + " s");
    });
  }
  // One round: its solution is the answer if it reached the optimum, so its
  // residuals run beside its verdicts (o.rounds is not changed from here on).
  std::future<std::vector<double>> optimum_residual;
  if (o.rounds.size() == 1 && o.rounds[0].solution.solver.status == solvers::QpStatus::optimal)
    optimum_residual = std::async(beside(settings), [&] { return fixed_design_residuals(o.problem, o.rounds[0].solution.p); });
  int best = -1, best_stable = -1;
  for (std::size_t k = 0; k < o.rounds.size(); ++k) {
    const DesignSolution& s = o.rounds[k].solution;
    if (s.solver.status != solvers::QpStatus::optimal) {
      o.round_counts.push_back({});
      continue;
    }
    PoolVerdicts v[2];
    judge(spec, m, o.spec, values_of(m, o.spec, s.p), o.pool, settings.threads, v);
    o.round_counts.push_back({v[kTensionFree].total, v[kAtActuatorForce].total});
    const int stable = v[kAtActuatorForce].ran ? v[kAtActuatorForce].total.stable : v[kTensionFree].total.stable;
    if (stable > best_stable) {  // the first round on ties
      best = static_cast<int>(k);
      best_stable = stable;
      o.verdicts[kOptimized][kTensionFree] = std::move(v[kTensionFree]);
      o.verdicts[kOptimized][kAtActuatorForce] = std::move(v[kAtActuatorForce]);
    }
  }
  baseline_verdicts.get();
  if (best < 0) {  // no round reached an optimum: report the last status
    o.solution = o.rounds.back().solution;
    return o;
  }
  o.chosen_round = best;
  o.solution = o.rounds[static_cast<std::size_t>(best)].solution;
  o.optimized_values = values_of(m, o.spec, o.solution.p);
  o.baseline_residual = baseline_residual.get();
  o.optimized_residual = optimum_residual.valid() ? optimum_residual.get() : fixed_design_residuals(o.problem, o.solution.p);
  for (int d = 0; d < 2; ++d)
    say(settings, std::string(d == kBaseline ? "baseline" : "optimum") + ": " + counts_text(o.verdicts[d][kTensionFree].total) +
                      " with the tension free" +
                      (o.verdicts[d][kAtActuatorForce].ran ? "; " + counts_text(o.verdicts[d][kAtActuatorForce].total) + " at the actuator force" : ""));
  o.warnings = o.pool_warnings;
  add_warnings(o);
  return o;
}

}  // namespace eigenhand::design
