#include "lib/design/design_objectives.hpp"

#include "lib/io/elapsed.hpp"

#include <chrono>
#include <cmath>

namespace eigenhand::design {
namespace {

using io::seconds_since;

void measure(ObjectiveRound& r) {
  r.sum_of_squares = r.sum_of_norms = 0;
  for (double x : r.solution.grasp_residual) {
    r.sum_of_squares += x * x;
    r.sum_of_norms += x;
  }
}

// The weighted-norms problem sum_j v_j ||r_j|| with fixed v (relative to the
// base problem's weights), by majorization steps from `start`'s residuals.
ObjectiveRound norms_from(const DesignProblem& base, const std::vector<double>& v, const DesignSolution& start,
                          solvers::Backend backend, const ObjectiveSettings& s, int max_steps) {
  const double eps = s.epsilon * base.torque_scale;
  const std::size_t n = base.qp.blocks.size();
  ObjectiveRound out;
  out.solution = start;
  auto smoothed = [&](const std::vector<double>& r) {
    double f = 0;
    for (std::size_t j = 0; j < n; ++j) f += base.block_weight[j] * v[j] * std::sqrt(r[j] * r[j] + eps * eps);
    return f;
  };
  double f = smoothed(start.grasp_residual);
  for (int step = 0; step < max_steps; ++step) {
    std::vector<double> w(n);
    for (std::size_t j = 0; j < n; ++j) {
      const double r = out.solution.grasp_residual[j];
      // Relative to the base problem's block weights, scaled to a mean of 1
      // (the optimum does not change; the solver sees O(1) numbers).
      w[j] = v[j] * base.torque_scale / std::sqrt(r * r + eps * eps);
    }
    double mean = 0;
    for (double x : w) mean += x;
    mean /= static_cast<double>(n);
    for (double& x : w) x /= mean;
    DesignSolution next = solve_design(reweighted_problem(base, w), backend);
    ++out.steps;
    if (next.solver.status != solvers::QpStatus::optimal) {
      out.solution = next;
      break;
    }
    const double fn = smoothed(next.grasp_residual);
    const bool settled = fn >= f * (1 - s.tolerance);
    if (fn <= f) out.solution = next;  // monotone up to the solver's accuracy: keep the better
    f = std::min(f, fn);
    if (settled) break;
  }
  out.smoothed = f;
  return out;
}

}  // namespace

const char* to_string(DesignObjective o) {
  switch (o) {
    case DesignObjective::squares: return "squares";
    case DesignObjective::norms: return "norms";
    case DesignObjective::reweighted: return "reweighted";
  }
  return "?";
}

std::optional<DesignObjective> objective_from_string(const std::string& s) {
  if (s == "squares") return DesignObjective::squares;
  if (s == "norms") return DesignObjective::norms;
  if (s == "reweighted") return DesignObjective::reweighted;
  return std::nullopt;
}

ObjectiveRound solve_norms(const DesignProblem& problem, solvers::Backend backend, const ObjectiveSettings& s) {
  const auto t0 = std::chrono::steady_clock::now();
  const DesignSolution start = solve_design(problem, backend);
  ObjectiveRound r;
  if (start.solver.status != solvers::QpStatus::optimal) {
    r.solution = start;
    r.steps = 1;
  } else {
    r = norms_from(problem, std::vector<double>(problem.qp.blocks.size(), 1.0), start, backend, s, s.max_steps);
    ++r.steps;
  }
  measure(r);
  r.seconds = seconds_since(t0);
  return r;
}

std::vector<ObjectiveRound> solve_reweighted(const DesignProblem& problem, solvers::Backend backend, const ObjectiveSettings& s,
                                             const std::function<void(const ObjectiveRound&)>& on_round) {
  std::vector<ObjectiveRound> rounds;
  const double eps = s.epsilon * problem.torque_scale;
  auto t0 = std::chrono::steady_clock::now();
  ObjectiveRound r0;
  r0.solution = solve_design(problem, backend);
  r0.steps = 1;
  measure(r0);
  r0.seconds = seconds_since(t0);
  rounds.push_back(r0);
  if (on_round) on_round(rounds.back());
  for (int k = 1; k < s.rounds && rounds.back().solution.solver.status == solvers::QpStatus::optimal; ++k) {
    t0 = std::chrono::steady_clock::now();
    const DesignSolution& prev = rounds.back().solution;
    std::vector<double> v(prev.grasp_residual.size());
    for (std::size_t j = 0; j < v.size(); ++j) v[j] = problem.torque_scale / (prev.grasp_residual[j] + eps);
    ObjectiveRound r = norms_from(problem, v, prev, backend, s, s.round_steps);
    r.round = k;
    measure(r);
    r.seconds = seconds_since(t0);
    rounds.push_back(r);
    if (on_round) on_round(rounds.back());
  }
  return rounds;
}

}  // namespace eigenhand::design
