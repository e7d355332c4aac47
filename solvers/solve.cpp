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

// Reduced costs of y for min ||A y - f||^2, E y = b, y >= 0:
// mu = 2 A'(A y - f) - E' lambda, which an optimum has >= 0. `scale` is what
// they are measured against: the larger of |grad|, |E' lambda| and 1e-6 of
// the gradient a residual the size of the data would give (at a zero optimum
// the gradient is pure rounding).
struct ReducedCosts {
  Eigen::VectorXd mu;
  double scale = 0.0;
};
ReducedCosts reduced_costs(const LsqProblem& p, const Eigen::VectorXd& y, const Eigen::VectorXd& lambda) {
  ReducedCosts rc;
  const Eigen::VectorXd g = 2.0 * p.A.transpose() * (p.A * y - p.f);
  const Eigen::VectorXd etl = p.E.rows() ? Eigen::VectorXd(p.E.transpose() * lambda) : Eigen::VectorXd::Zero(y.size());
  rc.mu = g - etl;
  const double a = p.A.size() ? p.A.cwiseAbs().maxCoeff() : 0.0;
  const double natural = 2.0 * a * (p.f.cwiseAbs().sum() + a * y.cwiseAbs().sum());
  rc.scale = std::max({y.size() ? g.cwiseAbs().maxCoeff() : 0.0, y.size() ? etl.cwiseAbs().maxCoeff() : 0.0,
                       1e-6 * natural, 1e-300});
  return rc;
}

// Ipopt on the per-grasp QP, scaled so that the objective is of the size of
// the unknowns squared (unknowns ~ |b| / |E|), its answer in the problem's
// units. The box y <= B (IpoptSettings::variable_upper_bound, from 100 |b|/|E|)
// keeps an interior point finite on an unbounded set of optima, but |b|/|E|
// bounds nothing: a tendon pulling against the contacts balances at a tension
// that the spring torques b do not set (a pinch of duo2f: 1.23 N against a
// box of 0.21 N, where the box's optimum left 6.5e-3 N unbalanced). An
// unknown on the box with a negative reduced cost means the box, not the
// problem, stopped it, and so does an infeasible answer whose least-violation
// point rests on the box: solved again with B 100 times larger, up to
// 1e8 |b|/|E|, beyond which the status is numerical_error. An optimum must
// meet the problem's own optimality conditions (no reduced cost below -1e-4
// of their scale; Ipopt's own are within 1e-6 on the shipped and generated
// pools), or it is a numerical_error.
QpResult lsq_ipopt(const LsqProblem& p) {
  const double lever = std::max(p.E.size() ? p.E.cwiseAbs().maxCoeff() : 0.0, 1e-12);
  const double force = std::max(p.b.size() ? p.b.cwiseAbs().maxCoeff() / lever : 0.0, 1e-9);
  LsqProblem scaled = p;
  scaled.A /= force;
  scaled.f /= force;
  IpoptSettings is;
  is.tolerance = 1e-11;
  is.acceptable_tolerance = 1e-10;  // Ipopt's default 1e-6 would decide verdicts near a stable tolerance
  is.mehrotra = false;
  QpResult r;
  std::string retried;
  int iterations = 0;
  for (double box = 100.0;; box *= 100.0) {
    is.variable_upper_bound = box * force;
    r = solve_lsq_ipopt(scaled, is);
    r.lambda *= force * force;
    iterations += r.iterations;
    const bool answered = r.status == QpStatus::optimal || r.status == QpStatus::infeasible;
    if (!answered || r.y.size() != p.A.cols()) break;
    // On the box: an optimum held there by a negative reduced cost, or a
    // least-violation point (infeasible) resting on it.
    ReducedCosts rc;
    if (r.status == QpStatus::optimal) rc = reduced_costs(p, r.y, r.lambda);
    bool on_box = false;
    for (Eigen::Index j = 0; j < r.y.size(); ++j)
      on_box = on_box || (r.y[j] >= (1.0 - 1e-4) * is.variable_upper_bound &&
                          (r.status == QpStatus::infeasible || rc.mu[j] < -1e-6 * rc.scale));
    if (on_box && box < 1e8) {
      retried += std::string(retried.empty() ? "" : ", ") + to_string(r.status) + " on y <= " +
                 std::to_string(static_cast<long long>(box)) + " |b|/|E|";
      continue;
    }
    if (on_box) {  // neither an optimum nor a proof of infeasibility, only the box's
      r.message += std::string(" (but ended ") + to_string(r.status) + " on the bound y <= 1e8 |b|/|E|)";
      r.status = QpStatus::numerical_error;
    } else if (r.status == QpStatus::optimal && rc.mu.minCoeff() < -1e-4 * rc.scale) {
      r.status = QpStatus::numerical_error;
      r.message += " (but a reduced cost is below -1e-4 of the gradient: not an optimum)";
    }
    break;
  }
  if (r.y.size() == p.A.cols()) r.objective = (p.A * r.y - p.f).squaredNorm();
  r.iterations = iterations;
  if (!retried.empty()) {
    r.message = "solved again with a larger bound after ending " + retried + "; " + r.message;
    r.fallback = "ipopt again with a larger bound on the unknowns";
  }
  return r;
}

// The active set, then Ipopt when it reports trouble (and the settings allow).
QpResult lsq_active_set(const LsqProblem& p, const LsqSolveSettings& s, const Eigen::VectorXd* warm_start,
                        ActiveSetReuse* reuse) {
  ActiveSetSettings as = s.active_set;
  if (s.fallback_to_ipopt)
    as.max_iterations =
        static_cast<int>(std::min<long long>(as.max_iterations, 20LL * static_cast<long long>(p.A.cols()) + 1000));
  QpResult q = solve_lsq_active_set(p, as, warm_start, reuse);
  if (!s.fallback_to_ipopt || (q.status != QpStatus::numerical_error && q.status != QpStatus::iteration_limit)) return q;
  const std::string first = q.message;
  const QpStatus first_status = q.status;
  const int first_iterations = q.iterations;
  // A last iterate that meets the equalities (the active set stopped in its
  // phase 2) proves the problem feasible, whatever Ipopt then says.
  const double feas_tol = as.feasibility_tolerance(p.b);
  const bool feasible = q.y.size() == p.A.cols() && q.equality_residual <= feas_tol;
  q = lsq_ipopt(p);
  if (q.status == QpStatus::infeasible && feasible) {
    q.status = QpStatus::numerical_error;
    q.message += " (but the active set's last iterate meets the equalities)";
  }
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

QpResult solve_lsq(const LsqProblem& problem, const LsqSolveSettings& settings, const Eigen::VectorXd* warm_start,
                   ActiveSetReuse* reuse) {
  if (!serves_lsq(settings.backend)) {
    QpResult r;
    r.status = QpStatus::invalid_problem;
    r.backend = to_string(settings.backend);
    r.message = std::string("backend ") + to_string(settings.backend) + " does not solve the per-grasp QP (active_set or ipopt do)";
    return r;
  }
  return settings.backend == Backend::active_set ? lsq_active_set(problem, settings, warm_start, reuse) : lsq_ipopt(problem);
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
