#include "lib/analysis/equilibrium.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "solvers/solve.hpp"

namespace eigenhand::analysis {

const char *to_string(GraspStatus s) {
  switch (s) {
    case GraspStatus::stable:
      return "stable";
    case GraspStatus::unbalanced:
      return "unbalanced";
    case GraspStatus::slip:
      return "slip";
    case GraspStatus::solver_failure:
      return "solver_failure";
  }
  return "unknown";
}

bool EquilibriumSettings::IsValid(std::string *why) const {
  if (tendon_force && !(std::isfinite(*tendon_force) && *tendon_force >= 0)) {
    if (why) *why = "tendon force must be finite and >= 0";
    return false;
  }
  for (const auto &[dof, side] : stops)
    if (dof < 0 || (side != 1 && side != -1)) {
      if (why) *why = "a joint stop needs a dof >= 0 and a side of +1 or -1";
      return false;
    }
  if (balanced_dofs)
    for (const int dof : *balanced_dofs)
      if (dof < 0) {
        if (why) *why = "balanced dofs must be >= 0";
        return false;
      }
  if (!external_wrench.allFinite()) {
    if (why) *why = "the external wrench must be finite";
    return false;
  }
  if (!solvers::serves_lsq(backend)) {
    if (why) *why = std::string("backend ") + solvers::to_string(backend) + " does not solve the per-grasp QP (active_set or ipopt do)";
    return false;
  }
  return active_set.IsValid(why);
}

void set_external_wrench(const model::HandModel &m, const Eigen::Matrix<double, 6, 1> &w, solvers::LsqProblem &p) {
  p.f = -w;  // G y should cancel it
  p.f.tail<3>() /= m.length_scale;
}

solvers::LsqProblem equilibrium_problem(const model::HandModel &m, const blocks::GraspBlocks &b,
                                        const EquilibriumSettings &s) {
  const int ng = b.generators();
  const int na = s.tendon_force ? 0 : b.actuators;
  const int ns = static_cast<int>(s.stops.size());
  std::vector<int> rows;
  if (s.balanced_dofs)
    rows = *s.balanced_dofs;
  else
    for (int i = 0; i < b.dofs; ++i) rows.push_back(i);
  Eigen::MatrixXd E(b.dofs, ng + na + ns);
  E.leftCols(ng) = b.JcT_D;
  if (na > 0) E.middleCols(ng, na) = -b.Jd.transpose();
  E.rightCols(ns).setZero();
  // J_c' c = tau_tendon + tau_spring + tau_stop, tau_stop = -side * t, t >= 0.
  for (int k = 0; k < ns; ++k)
    E(s.stops[static_cast<std::size_t>(k)].first, ng + na + k) = s.stops[static_cast<std::size_t>(k)].second;
  Eigen::VectorXd rhs = b.tau_spring;
  if (s.tendon_force) rhs += b.Jd.transpose() * Eigen::VectorXd::Constant(b.actuators, *s.tendon_force);
  solvers::LsqProblem p;
  p.A.setZero(6, ng + na + ns);
  p.A.leftCols(ng) = b.G;
  if (ng > 0) p.A.block(3, 0, 3, ng) /= m.length_scale;  // (a block of an empty matrix offsets a null pointer: UB)
  set_external_wrench(m, s.external_wrench, p);
  p.E.resize(static_cast<Eigen::Index>(rows.size()), ng + na + ns);
  p.b.resize(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (E.cols() > 0) p.E.row(static_cast<Eigen::Index>(r)) = E.row(rows[r]);  // (no unknowns: rows of a null pointer)
    p.b[static_cast<Eigen::Index>(r)] = rhs[rows[r]];
  }
  return p;
}

namespace {
// The settings' checks before any QP; false (with the message set) when they fail.
bool usable(const blocks::GraspBlocks &b, const EquilibriumSettings &s, EquilibriumResult &r) {
  std::string why;
  if (!s.IsValid(&why)) {
    r.message = "settings: " + why;
    return false;
  }
  if (s.balanced_dofs)
    for (const int dof : *s.balanced_dofs)
      if (dof >= b.dofs) r.message = "settings: balanced dof " + std::to_string(dof) + " out of range";
  for (const auto &st : s.stops)
    if (st.first >= b.dofs) r.message = "settings: stop dof " + std::to_string(st.first) + " out of range";
  if (!r.message.empty()) return false;
  if (!b.tendons_defined) {
    r.message =
        "a tendon segment has zero length in this posture: tendon "
        "torques are undefined";
    return false;
  }
  return true;
}

// The QP p solved, and its verdict.
EquilibriumResult solve_equilibrium(const model::HandModel &m, const blocks::GraspBlocks &b,
                                    const EquilibriumSettings &s, const solvers::LsqProblem &p,
                                    solvers::ActiveSetReuse *reuse = nullptr) {
  EquilibriumResult r;
  solvers::LsqSolveSettings ss;
  ss.backend = s.backend;
  ss.fallback_to_ipopt = s.fallback_to_ipopt;
  ss.active_set = s.active_set;
  const solvers::QpResult q = solvers::solve_lsq(p, ss, s.start.size() ? &s.start : nullptr, reuse);
  r.solver_status = q.status;
  r.backend = q.backend;
  r.fallback = q.fallback;
  r.iterations = q.iterations;
  r.seconds = q.seconds;
  r.message = q.message;
  r.y = q.y;
  r.lambda = q.lambda;
  r.joint_residual = q.equality_residual;
  if (q.status == solvers::QpStatus::infeasible) {
    // The forces of the least-residual point mean nothing physical: only the
    // residual is reported.
    r.status = GraspStatus::slip;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    r.unbalanced = r.total_normal_force = nan;
    r.normal_forces = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(b.contacts.size()), nan);
    r.tendon_forces = Eigen::VectorXd::Constant(b.actuators, nan);
    r.object_wrench.setConstant(nan);
    return r;
  } else if (q.status != solvers::QpStatus::optimal) {
    r.status = GraspStatus::solver_failure;
    return r;
  }
  const int ng = b.generators();
  const Eigen::VectorXd yg = q.y.head(ng).cwiseMax(0.0);
  r.normal_forces.setZero(static_cast<Eigen::Index>(b.contacts.size()));
  for (std::size_t i = 0; i < b.contacts.size(); ++i)
    r.normal_forces[static_cast<Eigen::Index>(i)] = yg.segment(b.contacts[i].col0, b.contacts[i].cols).sum();
  r.total_normal_force = r.normal_forces.sum();
  r.tendon_forces = s.tendon_force ? Eigen::VectorXd::Constant(b.actuators, *s.tendon_force)
                                   : Eigen::VectorXd(q.y.segment(ng, b.actuators).cwiseMax(0.0));
  r.object_wrench = b.G * yg;
  Eigen::Matrix<double, 6, 1> w = r.object_wrench + s.external_wrench;
  w.tail<3>() /= m.length_scale;
  r.unbalanced = w.norm();
  if (!std::isfinite(r.unbalanced) || !std::isfinite(r.total_normal_force) || !r.tendon_forces.allFinite()) {
    // An "optimal" point with non-finite forces is no verdict.
    r.status = GraspStatus::solver_failure;
    r.message = "the solver's forces are not finite";
    return r;
  }
  r.status = r.unbalanced <= m.stable_tolerance * r.total_normal_force ? GraspStatus::stable : GraspStatus::unbalanced;
  return r;
}
}  // namespace

EquilibriumResult analyze_equilibrium(const model::HandModel &m, const blocks::GraspBlocks &b,
                                      const EquilibriumSettings &s) {
  EquilibriumResult r;
  if (!usable(b, s, r)) return r;
  return solve_equilibrium(m, b, s, equilibrium_problem(m, b, s));
}

EquilibriumResult analyze_equilibrium(const model::HandModel &m, const blocks::GraspBlocks &b,
                                      const EquilibriumSettings &s, const solvers::LsqProblem &p,
                                      solvers::ActiveSetReuse *reuse) {
  EquilibriumResult r;
  if (!usable(b, s, r)) return r;
  return solve_equilibrium(m, b, s, p, reuse);
}

LoadCapacity load_capacity(const model::HandModel &m, const blocks::GraspBlocks &b, const EquilibriumSettings &s,
                           const Eigen::Matrix<double, 6, 1> &load, double max_multiple, double rel_tol,
                           const EquilibriumResult *at_one, solvers::ActiveSetReuse *reuse) {
  LoadCapacity c;
  if (!(max_multiple > 0) || !(rel_tol > 0) || !load.allFinite()) return c;
  EquilibriumSettings loaded = s;
  // One QP for every multiple (only its objective's right-hand side moves),
  // once the settings pass the checks (else each solve reports why).
  EquilibriumResult check;
  const bool checked = usable(b, s, check);
  solvers::LsqProblem p = checked ? equilibrium_problem(m, b, s) : solvers::LsqProblem{};
  solvers::ActiveSetReuse own;
  solvers::ActiveSetReuse *shared = reuse ? reuse : &own;
  auto balances = [&](double t) {
    loaded.external_wrench = s.external_wrench + t * load;
    if (checked) set_external_wrench(m, loaded.external_wrench, p);
    const EquilibriumResult e = t == 1.0 && c.solves == 0 && at_one ? *at_one
                                : checked                       ? analyze_equilibrium(m, b, loaded, p, shared)
                                                                : analyze_equilibrium(m, b, loaded);
    ++c.solves;
    if (e.status == GraspStatus::solver_failure) ++c.failures;
    // Every solve shares E and b: the last solution starts the next one.
    else if (e.status != GraspStatus::slip) loaded.start = e.y;
    return e.status == GraspStatus::stable;
  };
  double lo = 0.0, hi = std::min(1.0, max_multiple);
  // Bracket: double while balanced.
  while (balances(hi)) {
    lo = hi;
    if (hi >= max_multiple) {
      c.multiple = max_multiple;
      return c;
    }
    hi = std::min(2 * hi, max_multiple);
  }
  // Bisect [lo balanced, hi not]; at most 60 halvings (a capacity far below
  // 1 stops at 2^-60 of the start).
  for (int k = 0; k < 60 && hi - lo > rel_tol * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (balances(mid) ? lo : hi) = mid;
  }
  c.multiple = lo;
  return c;
}

}  // namespace eigenhand::analysis
