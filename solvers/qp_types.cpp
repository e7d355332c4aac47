#include "qp_types.hpp"

#include <cmath>

namespace eigenhand::solvers {

const char* to_string(QpStatus status) {
  switch (status) {
    case QpStatus::optimal: return "optimal";
    case QpStatus::infeasible: return "infeasible";
    case QpStatus::iteration_limit: return "iteration_limit";
    case QpStatus::numerical_error: return "numerical_error";
    case QpStatus::invalid_problem: return "invalid_problem";
    case QpStatus::not_run: return "not_run";
  }
  return "unknown";
}

bool QpSettings::IsValid(std::string* why) const {
  auto fail = [why](const char* msg) {
    if (why) *why = msg;
    return false;
  };
  if (max_iterations < 1) return fail("max_iterations must be at least 1");
  if (!(feasibility_abs >= 0) || !std::isfinite(feasibility_abs)) return fail("feasibility_abs must be finite and >= 0");
  if (!(feasibility_rel >= 0) || !std::isfinite(feasibility_rel)) return fail("feasibility_rel must be finite and >= 0");
  if (!(optimality_rel > 0) || !std::isfinite(optimality_rel)) return fail("optimality_rel must be finite and > 0");
  return true;
}

}  // namespace eigenhand::solvers
