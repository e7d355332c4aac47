#include "solvers/solve.hpp"

#include <algorithm>

#include "solvers/block_qp_ipopt.hpp"
#include "solvers/ipopt_qp.hpp"

namespace eigenhand::solvers {

const char* to_string(Backend b) {
  switch (b) {
    case Backend::active_set: return "active_set";
    case Backend::ipm: return "ipm";
    case Backend::ipopt: return "ipopt";
  }
  return "unknown";
}

bool backend_from_string(const std::string& word, Backend* out) {
  for (const Backend b : {Backend::active_set, Backend::ipm, Backend::ipopt})
    if (word == to_string(b)) {
      if (out) *out = b;
      return true;
    }
  return false;
}

bool serves_lsq(Backend b) { return b == Backend::active_set || b == Backend::ipopt; }
bool serves_block_qp(Backend b) { return b == Backend::ipm || b == Backend::ipopt; }

namespace {

// Ipopt on the per-grasp QP, scaled so that the objective is of the size of
// the unknowns squared (unknowns ~ |b| / |E|), its answer in the problem's units.
QpResult lsq_ipopt(const LsqProblem& p) {
  const double lever = std::max(p.E.size() ? p.E.cwiseAbs().maxCoeff() : 0.0, 1e-12);
  const double force = std::max(p.b.size() ? p.b.cwiseAbs().maxCoeff() / lever : 0.0, 1e-9);
  LsqProblem scaled = p;
  scaled.A /= force;
  scaled.f /= force;
  IpoptSettings is;
  is.tolerance = 1e-11;
  is.acceptable_tolerance = 1e-10;  // Ipopt's default 1e-6 would decide verdicts near a stable tolerance
  is.variable_upper_bound = 100 * force;
  is.mehrotra = false;
  QpResult r = solve_lsq_ipopt(scaled, is);
  if (r.y.size() == p.A.cols()) r.objective = (p.A * r.y - p.f).squaredNorm();
  r.lambda *= force * force;
  return r;
}

// The active set, then Ipopt when it reports trouble (and the settings allow).
QpResult lsq_active_set(const LsqProblem& p, const LsqSolveSettings& s, const Eigen::VectorXd* warm_start) {
  ActiveSetSettings as = s.active_set;
  if (s.fallback_to_ipopt)
    as.max_iterations =
        static_cast<int>(std::min<long long>(as.max_iterations, 20LL * static_cast<long long>(p.A.cols()) + 1000));
  QpResult q = solve_lsq_active_set(p, as, warm_start);
  if (!s.fallback_to_ipopt || (q.status != QpStatus::numerical_error && q.status != QpStatus::iteration_limit)) return q;
  const std::string first = q.message;
  const QpStatus first_status = q.status;
  const int first_iterations = q.iterations;
  q = lsq_ipopt(p);
  q.backend = "active_set>ipopt";
  q.message = "active set: " + first + "; ipopt: " + q.message;
  q.iterations += first_iterations;
  q.fallback = std::string("ipopt, after the active set ended with ") + to_string(first_status);
  return q;
}

// Ipopt on the design QP: tight first, then once more at 1e-10 with Mehrotra's method.
BlockQpResult block_qp_ipopt(const BlockQp& qp) {
  IpoptSettings is;
  is.tolerance = 1e-12;
  is.acceptable_tolerance = 1e-10;
  is.mehrotra = false;
  BlockQpResult r = solve_block_qp_ipopt(qp, is);
  if (r.status == QpStatus::optimal) return r;
  const std::string first = r.message;
  const QpStatus first_status = r.status;
  is.tolerance = 1e-10;
  is.mehrotra = true;
  r = solve_block_qp_ipopt(qp, is);
  r.message = "first run: " + first + "; retry with Mehrotra at 1e-10: " + r.message;
  r.fallback = std::string("ipopt again with Mehrotra's method at 1e-10, after the first run ended with ") +
               to_string(first_status);
  return r;
}

}  // namespace

QpResult solve_lsq(const LsqProblem& problem, const LsqSolveSettings& settings, const Eigen::VectorXd* warm_start) {
  if (!serves_lsq(settings.backend)) {
    QpResult r;
    r.status = QpStatus::invalid_problem;
    r.backend = to_string(settings.backend);
    r.message = std::string("backend ") + to_string(settings.backend) + " does not solve the per-grasp QP (active_set or ipopt do)";
    return r;
  }
  return settings.backend == Backend::active_set ? lsq_active_set(problem, settings, warm_start) : lsq_ipopt(problem);
}

BlockQpResult solve_block_qp(const BlockQp& qp, const BlockQpSolveSettings& settings) {
  if (!serves_block_qp(settings.backend)) {
    BlockQpResult r;
    r.status = QpStatus::invalid_problem;
    r.backend = to_string(settings.backend);
    r.message = std::string("backend ") + to_string(settings.backend) + " does not solve the design QP (ipm or ipopt do)";
    return r;
  }
  return settings.backend == Backend::ipopt ? block_qp_ipopt(qp) : solve_block_qp_ipm(qp, settings.ipm);
}

}  // namespace eigenhand::solvers
