// What `eigenhand plan` reports of its runs: a table per run (status,
// counters, time, each closed pre-grasp), the form-closed counts' mean and
// SD (the thesis' Table 4.1), a CSV row per closed pre-grasp, the
// annealing's trace (the thesis' Figure 4.4) and the pool of form-closed
// grasps with a comment each.
#pragma once

#include <string>
#include <vector>

#include "lib/planner/plan_run.hpp"

namespace eigenhand::planner {

// What the reports name besides the outcome.
struct PlanReportContext {
  std::string object_file;  // as given
  std::string object_name;
  std::string design_arg;   // the design as given (the pool's header)
  std::string output;       // the pool file ("" for none)
};

// The links that touch, each once, in the model's link order, space-separated
// (one CSV cell: link names hold no spaces or commas, the design loader's rule).
std::string contact_links(const model::HandModel& model, const std::vector<pool::Contact>& contacts);

std::string plan_table(const model::HandModel& m, const EigengraspFile& eg, const PlanRequest& r, const PlanOutcome& o,
                       const PlanReportContext& c);
std::string plan_csv(const model::HandModel& m, const EigengraspFile& eg, const PlanOutcome& o);
std::string plan_trace_csv(const PlanOutcome& o);
// The pool file ("" when no grasp was form-closed).
std::string plan_pool_text(const model::HandModel& m, const PlanRequest& r, const PlanOutcome& o,
                           const PlanReportContext& c);

}  // namespace eigenhand::planner
