// What `eigenhand optimize` writes: params.yaml / params.json (values,
// bounds, active bounds, objectives, the stable / unbalanced / slip counts of
// the baseline and the optimum per object and in total, warnings, F and
// delta, solver report, grasps left out), per_grasp.csv (each grasp's
// residuals and statuses, baseline and optimized) and rounds.csv (each
// round of the objective: residual sums, counts, time).
// Pure functions of their inputs: equal inputs give byte-identical files
// (rounds.csv holds times only when asked).
#pragma once

#include <string>
#include <vector>

#include "lib/design/optimize_pipeline.hpp"

namespace eigenhand::design {

double sum_of_squares(const std::vector<double>& v);
std::string render_params_yaml(const OptimizeOutcome& o);
std::string render_params_json(const OptimizeOutcome& o);
std::string render_per_grasp_csv(const OptimizeOutcome& o);
std::string render_rounds_csv(const OptimizeOutcome& o, bool with_times);
// The counts table printed after a run (text, one line per object).
std::string render_counts_table(const OptimizeOutcome& o);

}  // namespace eigenhand::design
