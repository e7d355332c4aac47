#include "qp_types.hpp"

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

}  // namespace eigenhand::solvers
