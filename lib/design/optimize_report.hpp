// What `eigenhand optimize` writes: params.yaml / params.json (values,
// bounds, active bounds, objectives, F and delta, solver report, grasps left
// out) and per_grasp.csv (each grasp's residual, optimized and baseline).
// Pure functions of their inputs: equal inputs give byte-identical files.
#pragma once

#include <string>
#include <vector>

#include "lib/design/design_problem.hpp"
#include "lib/design/optimize_spec.hpp"

namespace eigenhand::design {

struct OptimizeOutcome {
  const model::HandModel* model = nullptr;
  const pool::Pool* pool = nullptr;
  const DesignSpec* spec = nullptr;
  const DesignProblem* problem = nullptr;
  const DesignSolution* solution = nullptr;
  Eigen::VectorXd baseline_p;              // free parameters of the baseline
  std::vector<double> baseline_residual;   // per block, N m
  std::vector<double> optimized_residual;  // per block, N m (re-solved per grasp at the optimum)
  std::string backend;
};

double sum_of_squares(const std::vector<double>& v);
std::string render_params_yaml(const OptimizeOutcome& o);
std::string render_params_json(const OptimizeOutcome& o);
std::string render_per_grasp_csv(const OptimizeOutcome& o);

}  // namespace eigenhand::design
