#include "lib/design/design_problem.hpp"

#include <algorithm>
#include <exception>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <stdexcept>

#include "lib/blocks/grasp_blocks.hpp"
#include "lib/blocks/linear_actuation.hpp"
#include "lib/parallel/parallel_for.hpp"
#include "solvers/active_set_lsq.hpp"
#include "solvers/presolve.hpp"
#include "solvers/solve.hpp"

namespace eigenhand::design {

void set_design_bounds(const model::HandModel& m, DesignSpec& s) {
  const auto P = static_cast<Eigen::Index>(s.free.size());
  s.lower.resize(P);
  s.upper.resize(P);
  for (Eigen::Index k = 0; k < P; ++k) {
    const auto& par = m.parameters[static_cast<std::size_t>(s.free[static_cast<std::size_t>(k)])];
    s.lower[k] = par.min;
    s.upper[k] = par.max;
  }
}

DesignSpec default_design_spec(const model::HandModel& m) {
  DesignSpec s;
  s.values = m.parameter_values();
  for (std::size_t i = 0; i < m.parameters.size(); ++i)
    if (m.parameters[i].free) s.free.push_back(static_cast<int>(i));
  set_design_bounds(m, s);
  s.C.resize(0, static_cast<Eigen::Index>(s.free.size()));
  s.d.resize(0);
  s.grasp_force = m.grasp_force;
  return s;
}

namespace {

// The solver sees parameters divided by their bound magnitude and torques by
// delta * length_scale: O(1) numbers for every backend.
void set_scales(const model::HandModel& m, const DesignSpec& spec, DesignProblem& out) {
  const auto P = static_cast<Eigen::Index>(spec.free.size());
  out.p_scale.resize(P);
  for (Eigen::Index k = 0; k < P; ++k) {
    const double s = std::max(std::abs(spec.lower[k]), std::abs(spec.upper[k]));
    out.p_scale[k] = std::isfinite(s) && s > 0 ? s : 1.0;
  }
  out.torque_scale = spec.tendon_force * m.length_scale;
  if (!(out.torque_scale > 0)) throw std::invalid_argument("tendon force must be positive for the design QP");
  out.qp.p_lower = spec.lower.cwiseQuotient(out.p_scale);
  out.qp.p_upper = spec.upper.cwiseQuotient(out.p_scale);
  out.qp.C = spec.C.rows() ? Eigen::MatrixXd(spec.C * out.p_scale.asDiagonal()) : Eigen::MatrixXd(0, P);
  out.qp.d = spec.d;
}

// The block's equalities, G x = 0 (torque rows over rho) and sum(nu) = F.
void set_equalities(const model::HandModel& m, const blocks::GraspBlocks& b, double force, solvers::QpBlock& blk) {
  const int n = b.generators();
  blk.Aeq.resize(7, n);
  blk.Aeq.topRows(3) = b.G.topRows(3);
  blk.Aeq.middleRows(3, 3) = b.G.bottomRows(3) / m.length_scale;
  blk.Aeq.row(6).setOnes();
  blk.beq = Eigen::VectorXd::Zero(7);
  blk.beq[6] = force;
}

// Form closure under the contact model: is {G x = 0, sum nu = F, x >= 0}
// non-empty? Empty: why not; else "".
std::string form_closure_failure(int generators, const solvers::QpBlock& blk) {
  if (generators == 0) return "no contacts";
  solvers::LsqProblem feas;
  feas.A.resize(0, generators);
  feas.f.resize(0);
  feas.E = blk.Aeq;
  feas.b = blk.beq;
  if (solvers::solve_lsq_active_set(feas).status == solvers::QpStatus::optimal) return "";
  return "not form-closed under its contact model (no x with G x = 0, sum(nu) = F inside the friction cones)";
}

// The block's objective rows. Joints resting on a stop (pool key `stops`):
// one more nonnegative unknown each, after the contact weights, the stop's
// torque t in units of torque_scale. It enters the joint's residual row as in
// the per-grasp QP (J_c' c = tau_tendon + tau_spring - side t, so
// M x + side t - (B p + a)) and no equality row (it acts on the hand, not on
// the object, and carries no normal force).
void set_residual_rows(const blocks::GraspBlocks& b, const DesignProblem& out, double w, solvers::QpBlock& blk) {
  const int n = b.generators();
  const Eigen::Index ns = b.stops.cols();
  blk.M.setZero(b.dofs, n + ns);
  blk.M.leftCols(n) = b.JcT_D / out.torque_scale;
  if (ns > 0) {
    blk.M.rightCols(ns) = b.stops;
    blk.Aeq.conservativeResize(Eigen::NoChange, n + ns);
    blk.Aeq.rightCols(ns).setZero();
  }
  blk.B = b.B * out.p_scale.asDiagonal() / out.torque_scale;
  blk.a = b.a / out.torque_scale;
  if (w != 1.0) {  // (no rounding at all for the unweighted problem)
    blk.M *= std::sqrt(w);
    blk.B *= std::sqrt(w);
    blk.a *= std::sqrt(w);
  }
}

// Where the block sits in the assembled problem, then the block itself.
void append_block(solvers::QpBlock&& blk, Eigen::Index stops, double w, int grasp, long& col, long& row,
                  DesignProblem& out) {
  const long n = blk.M.cols();
  out.block_weight.push_back(w);
  out.block_cols.emplace_back(col, n);
  out.block_stops.push_back(stops);
  col += n;
  out.block_rows.emplace_back(row, blk.Aeq.rows() + blk.M.rows());
  row += blk.Aeq.rows() + blk.M.rows();
  out.qp.blocks.push_back(std::move(blk));
  out.grasp_of_block.push_back(grasp);
}

// The equalities must admit a point inside the bounds: checked by the
// solver's feasibility phase on the shared block alone.
void check_parameter_equalities(const DesignProblem& out) {
  if (!out.qp.C.rows()) return;
  const Eigen::Index P = out.qp.shared();
  solvers::LsqProblem fe;
  fe.A.resize(0, 2 * P);
  fe.f.resize(0);
  // p = lower + s, s >= 0, s <= upper - lower  ->  [C 0; I I] [s; t] = [d - C lower; upper - lower]
  const Eigen::VectorXd lo = out.qp.p_lower, hi = out.qp.p_upper;
  if (!lo.allFinite() || !hi.allFinite()) throw std::invalid_argument("parameters with equalities need finite bounds");
  fe.E.setZero(out.qp.C.rows() + P, 2 * P);
  fe.E.topLeftCorner(out.qp.C.rows(), P) = out.qp.C;
  fe.E.bottomLeftCorner(P, P).setIdentity();
  fe.E.bottomRightCorner(P, P).setIdentity();
  fe.b.resize(out.qp.C.rows() + P);
  fe.b.head(out.qp.C.rows()) = out.qp.d - out.qp.C * lo;
  fe.b.tail(P) = hi - lo;
  if (solvers::solve_lsq_active_set(fe).status != solvers::QpStatus::optimal)
    throw std::invalid_argument("the parameter equalities cannot hold within the parameters' bounds");
}

}  // namespace

namespace {

// One grasp's share of the build, computed independently of the others (in
// parallel), then appended in pool order.
struct GraspPart {
  solvers::QpBlock blk;
  Eigen::Index stops = 0;
  double weight = 1.0;
  std::string excluded;        // non-empty: why the grasp is left out
  bool needs_linearization = false;  // stopped where the (failed) linearization was needed
  std::exception_ptr error;    // what the sequential build would have thrown at this grasp
};

void build_grasp_part(const model::HandModel& m, const model::ResolvedActuation& act, const pool::Pool& pool,
                      const DesignSpec& spec, const DesignProblem& out, const blocks::ActuationLinearization* lin,
                      std::size_t gi, blocks::GraspBlocks& b, GraspPart& part) {
  const pool::Grasp& g = pool.grasps[gi];
  blocks::build_grasp_blocks(m, act, g, pool.friction_edges, b);
  solvers::QpBlock& blk = part.blk;
  const double force = spec.grasp_forces.empty() ? spec.grasp_force : spec.grasp_forces.at(gi);
  set_equalities(m, b, force, blk);
  if (!(force > 0) || !std::isfinite(force))
    throw std::invalid_argument("grasp '" + g.id + "' has a grasp force that is not a positive number");
  part.excluded = form_closure_failure(b.generators(), blk);
  if (!part.excluded.empty()) return;
  // Planar grasps make some of these rows dependent; they are dropped here,
  // once (the others follow: feasibility was checked above on all of them).
  solvers::drop_dependent_rows(blk.Aeq, blk.beq);
  blk.independent_rows = true;
  if (!lin) return void(part.needs_linearization = true);
  blocks::add_linear_actuation(m, *lin, g, b);
  const double w = spec.grasp_weight.empty() ? 1.0 : spec.grasp_weight[gi];
  if (!(w > 0) || !std::isfinite(w)) throw std::invalid_argument("grasp '" + g.id + "' has a weight that is not a positive number");
  if (!b.stops_valid) throw std::invalid_argument("grasp '" + g.id + "' has a stop on an unknown dof or side");
  set_residual_rows(b, out, w, blk);
  part.stops = b.stops.cols(), part.weight = w;
}

}  // namespace

DesignProblem build_design_problem(const model::HandModel& m, const pool::Pool& pool, const DesignSpec& spec) {
  const auto P = static_cast<Eigen::Index>(spec.free.size());
  if (spec.lower.size() != P || spec.upper.size() != P) throw std::invalid_argument("bounds and free parameters disagree");
  if (spec.threads < 1) throw std::invalid_argument("the design build needs at least one thread");
  DesignProblem out;
  set_scales(m, spec, out);
  const auto act = model::resolve_actuation(m, spec.values);
  // Shared by all grasps. Its errors are raised at the first grasp that joins
  // the problem (so after that grasp's form-closure verdict, and not at all
  // for a pool without one), as a grasp-by-grasp build would.
  std::optional<blocks::ActuationLinearization> lin;
  std::exception_ptr lin_error;
  try {
    lin.emplace(m, spec.values, spec.free, spec.lower, spec.upper, spec.tendon_force);
  } catch (...) {
    lin_error = std::current_exception();
  }
  // The grasps are independent: built in parallel, each into its own part,
  // then appended in pool order, so the problem does not depend on `threads`.
  std::vector<GraspPart> parts(pool.grasps.size());
  std::vector<blocks::GraspBlocks> work(static_cast<std::size_t>(parallel::worker_count(parts.size(), spec.threads)));
  parallel::parallel_for(parts.size(), spec.threads, [&](std::size_t gi, int worker) {
    GraspPart& part = parts[gi];
    try {
      build_grasp_part(m, act, pool, spec, out, lin ? &*lin : nullptr, gi, work[static_cast<std::size_t>(worker)], part);
    } catch (...) {
      part.error = std::current_exception();
    }
  });
  long col = 0, row = 0;
  for (std::size_t gi = 0; gi < parts.size(); ++gi) {
    GraspPart& part = parts[gi];
    if (part.error) std::rethrow_exception(part.error);
    if (!part.excluded.empty()) {
      if (spec.strict) throw std::invalid_argument("grasp '" + pool.grasps[gi].id + "' is " + part.excluded);
      out.excluded.push_back({static_cast<int>(gi), part.excluded});
      continue;
    }
    if (part.needs_linearization) std::rethrow_exception(lin_error);
    append_block(std::move(part.blk), part.stops, part.weight, static_cast<int>(gi), col, row, out);
  }
  if (out.qp.blocks.empty()) throw std::invalid_argument("no grasp of the pool is form-closed: nothing to optimize");
  check_parameter_equalities(out);
  return out;
}

DesignSolution solve_design(const DesignProblem& pr, solvers::Backend backend, int threads) {
  DesignSolution s;
  solvers::BlockQpSolveSettings settings;
  settings.backend = backend;
  settings.ipm.threads = threads;
  s.solver = solvers::solve_block_qp(pr.qp, settings);
  if (s.solver.p.size() != pr.qp.shared()) return s;
  s.p = s.solver.p.cwiseProduct(pr.p_scale);
  s.objective = s.solver.objective * pr.torque_scale * pr.torque_scale;
  for (std::size_t j = 0; j < s.solver.block_residual.size(); ++j)
    s.grasp_residual.push_back(s.solver.block_residual[j] * pr.torque_scale / std::sqrt(pr.block_weight[j]));
  for (std::size_t j = 0; j < s.solver.x.size() && j < pr.block_stops.size(); ++j) {
    const Eigen::Index ns = pr.block_stops[j];
    s.stop_torque.push_back(ns > 0 && s.solver.x[j].size() >= ns ? Eigen::VectorXd(s.solver.x[j].tail(ns) * pr.torque_scale)
                                                                 : Eigen::VectorXd());
  }
  for (Eigen::Index k = 0; k < pr.qp.shared(); ++k) {
    const double span = pr.qp.p_upper[k] - pr.qp.p_lower[k];
    const double tol = 1e-6 * (std::isfinite(span) && span > 0 ? span : 1.0);
    s.active.push_back(s.solver.p[k] <= pr.qp.p_lower[k] + tol ? -1 : s.solver.p[k] >= pr.qp.p_upper[k] - tol ? 1 : 0);
  }
  return s;
}

solvers::LsqProblem fixed_design_block(const DesignProblem& pr, const Eigen::VectorXd& ps, std::size_t j) {
  const auto& blk = pr.qp.blocks[j];
  solvers::LsqProblem lp;
  lp.A = blk.M;
  lp.f = blk.B * ps + blk.a;
  lp.E = blk.Aeq;
  lp.b = blk.beq;
  return lp;
}

std::vector<double> fixed_design_residuals(const DesignProblem& pr, const Eigen::VectorXd& p) {
  const Eigen::VectorXd ps = p.cwiseQuotient(pr.p_scale);
  std::vector<double> out;
  for (std::size_t j = 0; j < pr.qp.blocks.size(); ++j) {
    const auto r = solvers::solve_lsq_active_set(fixed_design_block(pr, ps, j));
    out.push_back(r.status == solvers::QpStatus::optimal ? std::sqrt(r.objective) * pr.torque_scale / std::sqrt(pr.block_weight[j])
                                                         : std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

DesignProblem reweighted_problem(const DesignProblem& base, const std::vector<double>& w) {
  if (w.size() != base.qp.blocks.size()) throw std::invalid_argument("one weight per block is needed");
  DesignProblem out = base;
  for (std::size_t j = 0; j < w.size(); ++j) {
    if (!(w[j] > 0) || !std::isfinite(w[j])) throw std::invalid_argument("weights must be positive numbers");
    const double sw = std::sqrt(w[j]);
    auto& blk = out.qp.blocks[j];
    blk.M *= sw;
    blk.B *= sw;
    blk.a *= sw;
    out.block_weight[j] *= w[j];
  }
  return out;
}

}  // namespace eigenhand::design
