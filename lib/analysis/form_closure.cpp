#include "lib/analysis/form_closure.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "solvers/active_set_lsq.hpp"
#include "solvers/ipopt_qp.hpp"

namespace eigenhand::analysis {

bool equilibrium_feasible(const model::HandModel& m, const blocks::GraspBlocks& b, double* residual) {
  const int ng = b.generators();
  if (ng == 0) {
    if (residual) *residual = std::numeric_limits<double>::infinity();
    return false;
  }
  solvers::LsqProblem p;
  p.A = b.G;
  p.A.bottomRows(3) /= m.length_scale;
  p.f.setZero(6);
  p.E.setOnes(1, ng);
  p.b.setOnes(1);
  solvers::QpResult r = solvers::solve_lsq_active_set(p);
  if (r.status != solvers::QpStatus::optimal) {
    solvers::IpoptSettings is;
    is.tolerance = 1e-14;
    const solvers::QpResult ri = solvers::solve_lsq_ipopt(p, is);
    if (ri.status != solvers::QpStatus::optimal)
      throw std::runtime_error(std::string("form closure: the active-set solver ended with ") + solvers::to_string(r.status) +
                               " and Ipopt with " + solvers::to_string(ri.status));
    r = ri;
  }
  const double norm = (p.A * r.y - p.f).norm();
  if (residual) *residual = norm;
  return norm <= kEquilibriumFeasibilityTolerance;
}

}  // namespace eigenhand::analysis
