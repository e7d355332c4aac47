// The active-set solver as it was written first (solvers/active_set_lsq.cpp
// before its steps moved to solvers/householder_kernels): the same passive-set
// method, every step through Eigen's ColPivHouseholderQR and
// CompleteOrthogonalDecomposition. Kept as a second implementation for
// tests/solvers/test_active_set_reference.cpp only.
#include "tests/solvers/reference_active_set_lsq.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

namespace eigenhand::test {

using solvers::ActiveSetSettings;
using solvers::LsqProblem;
using solvers::QpResult;
using solvers::QpStatus;

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

bool all_finite(const MatrixXd& m) { return m.allFinite(); }

MatrixXd gather_cols(const MatrixXd& m, const std::vector<int>& cols) {
  MatrixXd out(m.rows(), static_cast<Eigen::Index>(cols.size()));
  for (size_t k = 0; k < cols.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = m.col(cols[k]);
  return out;
}


// Small dense blocks live on the stack up to these sizes (free set x rows);
// larger subproblems take the same code path on the heap. The per-grasp QPs
// (tens of passive columns, a handful of joint rows) stay on the stack, which
// removes the allocations that otherwise dominate their cost.
constexpr int kStackFree = 48, kStackRows = 24;

bool fits_stack(Eigen::Index k, Eigen::Index p, Eigen::Index m) {
  return k <= kStackFree && p <= kStackRows && m <= kStackRows;
}

// Minimum of ||A_F (yF + d) - f|| over steps d with E_F (yF + d) = b, from one
// column-pivoted QR of E_F' = Q R P': with d = Q [v; u], the equalities fix v
// (R11' v = (P' (b - E_F yF))_1..r, which also removes drift) and u, the
// null-space part, is the minimum-norm least-squares solution.
// Also returns in `lambda` the multipliers that fit the gradient at the full
// step, 2 A_F'(A_F z - f) = E_F' lambda (basic least-squares solution), from
// the same factorization: the next pricing needs them if the step is taken.
template <int MK, int MP, int MM>
void subproblem_step_impl(const MatrixXd& A, const VectorXd& f, const MatrixXd& E, const VectorXd& b,
                          const std::vector<int>& F, const VectorXd& yF, VectorXd& step, VectorXd& lambda) {
  using MatMK = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MM, MK>;
  using MatKM = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MK, MM>;
  using MatKP = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MK, MP>;
  using VecK = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MK, 1>;
  using VecP = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MP, 1>;
  using VecM = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MM, 1>;
  const auto k = static_cast<Eigen::Index>(F.size());
  const Eigen::Index p = E.rows(), m = A.rows();
  MatMK AF(m, k);
  for (Eigen::Index i = 0; i < k; ++i) AF.col(i) = A.col(F[static_cast<size_t>(i)]);
  const VecK y = yF;
  if (p == 0) {
    const VecM rhs = f - AF * y;
    Eigen::CompleteOrthogonalDecomposition<MatMK> cod(AF);
    step = cod.solve(rhs);
    lambda.resize(0);
    return;
  }
  MatKP EFt(k, p);
  for (Eigen::Index i = 0; i < k; ++i) EFt.row(i) = E.col(F[static_cast<size_t>(i)]).transpose();
  const VecP rhs = b - EFt.transpose() * y;
  Eigen::ColPivHouseholderQR<MatKP> qr(EFt);
  const Eigen::Index r = qr.rank();
  const VecP prhs = qr.colsPermutation().transpose() * rhs;
  VecK c = VecK::Zero(k);
  if (r > 0)
    c.head(r) = qr.matrixQR().topLeftCorner(r, r).template triangularView<Eigen::Upper>().transpose().solve(prhs.head(r));
  if (r < k) {
    MatKM AQt = AF.transpose();
    AQt.applyOnTheLeft(qr.householderQ().adjoint());  // (A_F Q)'
    const MatMK AQ = AQt.transpose();
    const VecM r0 = AF * y - f + AQ.leftCols(r) * c.head(r);
    const MatMK N = AQ.rightCols(k - r);
    Eigen::CompleteOrthogonalDecomposition<MatMK> cod(N);
    c.tail(k - r) = cod.solve(VecM(-r0));
  }
  step = qr.householderQ() * c;
  VecK gz = 2.0 * AF.transpose() * (AF * (y + step) - f);
  gz.applyOnTheLeft(qr.householderQ().adjoint());
  VecP x = VecP::Zero(p);
  if (r > 0) x.head(r) = qr.matrixQR().topLeftCorner(r, r).template triangularView<Eigen::Upper>().solve(gz.head(r));
  lambda = qr.colsPermutation() * x;
}

void subproblem_step(const MatrixXd& A, const VectorXd& f, const MatrixXd& E, const VectorXd& b,
                     const std::vector<int>& F, const VectorXd& yF, VectorXd& step, VectorXd& lambda) {
  if (fits_stack(static_cast<Eigen::Index>(F.size()), E.rows(), A.rows()))
    subproblem_step_impl<kStackFree, kStackRows, kStackRows>(A, f, E, b, F, yF, step, lambda);
  else
    subproblem_step_impl<Eigen::Dynamic, Eigen::Dynamic, Eigen::Dynamic>(A, f, E, b, F, yF, step, lambda);
}

// Equality multipliers fitting the passive gradient, E_F' lambda = g_F, as the
// basic least-squares solution from a column-pivoted QR of E_F'.
template <int MK, int MP>
void passive_multipliers_impl(const MatrixXd& E, const VectorXd& g, const std::vector<int>& F, VectorXd& lambda) {
  using MatKP = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MK, MP>;
  using VecK = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MK, 1>;
  using VecP = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MP, 1>;
  const auto k = static_cast<Eigen::Index>(F.size());
  const Eigen::Index p = E.rows();
  MatKP EFt(k, p);
  VecK gF(k);
  for (Eigen::Index i = 0; i < k; ++i) {
    EFt.row(i) = E.col(F[static_cast<size_t>(i)]).transpose();
    gF[i] = g[F[static_cast<size_t>(i)]];
  }
  Eigen::ColPivHouseholderQR<MatKP> qr(EFt);
  const Eigen::Index r = qr.rank();
  VecK qg = gF;
  qg.applyOnTheLeft(qr.householderQ().adjoint());
  VecP x = VecP::Zero(p);
  if (r > 0) x.head(r) = qr.matrixQR().topLeftCorner(r, r).template triangularView<Eigen::Upper>().solve(qg.head(r));
  lambda = qr.colsPermutation() * x;
}

void passive_multipliers(const MatrixXd& E, const VectorXd& g, const std::vector<int>& F, VectorXd& lambda) {
  if (fits_stack(static_cast<Eigen::Index>(F.size()), E.rows(), 0))
    passive_multipliers_impl<kStackFree, kStackRows>(E, g, F, lambda);
  else
    passive_multipliers_impl<Eigen::Dynamic, Eigen::Dynamic>(E, g, F, lambda);
}

enum class Outcome { converged, iteration_limit, stalled };

void correct_multipliers(const MatrixXd& E, const std::vector<int>& free_set, const std::vector<char>& passive,
                         double tol, VectorXd& lambda, VectorXd& mu, bool lowest_index_ties);

struct Descent {
  Outcome outcome = Outcome::converged;
  int iterations = 0;
  VectorXd lambda;
};

// The passive columns: free_set = {j : passive[j]}, in increasing order.
void collect_free_set(const std::vector<char>& passive, std::vector<int>& free_set) {
  free_set.clear();
  for (std::size_t j = 0; j < passive.size(); ++j)
    if (passive[j]) free_set.push_back(static_cast<int>(j));
}

// What a descent carries from one step to the next.
struct DescentState {
  const MatrixXd& A;
  const VectorXd& f;
  const MatrixXd& E;
  const VectorXd& b;
  VectorXd& y;
  int max_iterations;
  std::vector<char> passive;
  std::vector<int> free_set;
  bool have_step_lambda = false;  // step_lambda fits the gradient at y (from the last full step)
  VectorXd step_lambda;
  Descent out;
};

// Inner loop: minimize over the passive set, stepping back to the first
// bound that the unconstrained subproblem solution would cross. `enter`
// (or -1 when settling) is the bound just released: when it is set back
// to zero the loop ends there (left).
enum class Inner { done, left, limit, nonfinite };
Inner minimize_passive(DescentState& s, int enter) {
  for (;;) {
    ++s.out.iterations;
    collect_free_set(s.passive, s.free_set);
    const auto k = static_cast<Eigen::Index>(s.free_set.size());
    if (k == 0) return Inner::done;
    VectorXd yF(k);
    for (Eigen::Index i = 0; i < k; ++i) yF[i] = s.y[s.free_set[static_cast<size_t>(i)]];
    VectorXd step(k);
    subproblem_step(s.A, s.f, s.E, s.b, s.free_set, yF, step, s.step_lambda);
    const VectorXd z = yF + step;
    if (!z.allFinite()) return Inner::nonfinite;
    double alpha = 1.0;
    for (Eigen::Index i = 0; i < k; ++i)
      if (z[i] <= 0.0) alpha = std::min(alpha, yF[i] / (yF[i] - z[i]));
    const double y_max = std::max(z.cwiseAbs().maxCoeff(), 1e-300);
    bool removed = false;
    for (Eigen::Index i = 0; i < k; ++i) {
      const int j = s.free_set[static_cast<size_t>(i)];
      const double v = alpha >= 1.0 ? z[i] : yF[i] + alpha * (z[i] - yF[i]);
      if (v <= 1e-15 * y_max) {
        s.y[j] = 0.0;
        s.passive[static_cast<size_t>(j)] = 0;
        removed = true;
      } else {
        s.y[j] = v;
      }
    }
    if (alpha >= 1.0 && !removed) {
      s.have_step_lambda = s.E.rows() > 0;
      return Inner::done;
    }
    if (enter >= 0 && !s.passive[static_cast<size_t>(enter)]) return Inner::left;  // the candidate left again at once
    if (s.out.iterations >= s.max_iterations) return Inner::limit;
  }
}

// The bound to release: the most negative reduced cost below -tol among the
// bounds not rejected since the last progress (-1: none). any_negative: some
// bound, rejected or not, has a reduced cost below -tol. With lowest_index_ties,
// reduced costs within tol of the most negative one count as equal to it and
// the lowest index wins (the solver's rule); without, the first index of the
// computed minimum wins (the rule before it, which leaves exact ties to rounding).
int pick_entering(const std::vector<char>& passive, const std::vector<char>& rejected, const VectorXd& mu, double tol,
                  bool* any_negative, bool lowest_index_ties) {
  int best = -1;
  double most_negative = -tol;
  *any_negative = false;
  for (Eigen::Index j = 0; j < mu.size(); ++j) {
    if (passive[static_cast<size_t>(j)] || mu[j] >= -tol) continue;
    *any_negative = true;
    if (!rejected[static_cast<size_t>(j)] && mu[j] < most_negative) {
      most_negative = mu[j];
      best = static_cast<int>(j);
    }
  }
  if (best < 0 || !lowest_index_ties) return best;
  for (Eigen::Index j = 0; j < mu.size(); ++j)
    if (!passive[static_cast<size_t>(j)] && !rejected[static_cast<size_t>(j)] && mu[j] < -tol && mu[j] <= most_negative + tol)
      return static_cast<int>(j);
  return best;
}

// Passive-set descent on ||A y - f||^2 keeping E y = b (E may have no rows),
// starting from a y >= 0 that satisfies the equalities. y is updated in place.
// `stop_objective`: the descent ends as soon as the objective is at most this.
// `settle`: first minimize over the start's own support. Pricing assumes y
// is the minimum over its passive set; a start from phase 1 (a basic
// solution of the equalities, unique on its support) is, but a warm start
// from another problem's optimum is not.
Descent passive_set_descent(const MatrixXd& A, const VectorXd& f, const MatrixXd& E, const VectorXd& b,
                            VectorXd& y, int max_iterations, double optimality_rel, double stop_objective,
                            bool lowest_index_ties, bool settle = false) {
  const Eigen::Index n = A.cols();
  const Eigen::Index p = E.rows();
  DescentState s{A, f, E, b, y, max_iterations, std::vector<char>(static_cast<size_t>(n), 0), {}, false, {}, {}};
  s.out.lambda = VectorXd::Zero(p);
  for (Eigen::Index j = 0; j < n; ++j) s.passive[static_cast<size_t>(j)] = y[j] > 0 ? 1 : 0;
  std::vector<char> rejected(static_cast<size_t>(n), 0);
  bool corrected = false;
  // Progress is a lower objective. Between two such decreases each bound
  // enters at most once (rejected marks it, whether it stayed or not):
  // at a degenerate vertex, steps of length zero could otherwise trade the
  // same few bounds in and out forever (seen on contact patches with ~300
  // columns and 4 equality rows, stuck at one objective until the cap). With
  // every candidate used up the descent stalls, which the caller resolves by
  // perturbing b.
  const double col_scale = A.size() ? std::max(A.cwiseAbs().maxCoeff(), 1e-300) : 1e-300;
  auto stopped = [&](Inner e) {
    s.out.outcome = e == Inner::limit ? Outcome::iteration_limit : Outcome::stalled;
    return s.out;
  };
  if (settle)
    if (const Inner e = minimize_passive(s, -1); e == Inner::limit || e == Inner::nonfinite) return stopped(e);
  double progress_objective = (A * y - f).squaredNorm();

  for (;;) {
    const VectorXd r = A * y - f;
    // Rounding noise of r: below it neither the objective nor mu means anything.
    const double r_noise = 64.0 * std::numeric_limits<double>::epsilon() *
                           (f.cwiseAbs().sum() + col_scale * y.cwiseAbs().sum());
    if (r.squaredNorm() <= stop_objective || r.norm() <= r_noise) {
      s.out.lambda.setZero();  // a zero gradient is balanced by zero multipliers
      return s.out;
    }
    const VectorXd g = 2.0 * A.transpose() * r;
    collect_free_set(s.passive, s.free_set);

    // Equality multipliers from the passive columns (minimum-norm least squares).
    VectorXd lambda = VectorXd::Zero(p);
    if (s.have_step_lambda) lambda = s.step_lambda;  // from the factorization of the step just taken
    else if (p > 0 && !s.free_set.empty()) passive_multipliers(E, g, s.free_set, lambda);
    s.have_step_lambda = false;
    const VectorXd Etl = p > 0 ? VectorXd(E.transpose() * lambda) : VectorXd();
    VectorXd mu = p > 0 ? VectorXd(g - Etl) : g;
    const double scale = std::max(g.cwiseAbs().maxCoeff(), p > 0 ? Etl.cwiseAbs().maxCoeff() : 0.0);
    const double tol = optimality_rel * scale + 2.0 * col_scale * r_noise;
    // Every bound that looked releasable failed to enter: the minimum-norm
    // multipliers may be the wrong ones (see correct_multipliers). From then
    // until the next progress, candidates are judged on corrected ones.
    if (corrected && p > 0) correct_multipliers(E, s.free_set, s.passive, tol, lambda, mu, lowest_index_ties);
    bool any_negative = false;
    int enter = pick_entering(s.passive, rejected, mu, tol, &any_negative, lowest_index_ties);
    if (enter < 0 && any_negative && p > 0 && !corrected) {
      corrected = true;
      correct_multipliers(E, s.free_set, s.passive, tol, lambda, mu, lowest_index_ties);
      std::fill(rejected.begin(), rejected.end(), 0);
      enter = pick_entering(s.passive, rejected, mu, tol, &any_negative, lowest_index_ties);
    }
    s.out.lambda = lambda;
    if (enter < 0) {
      s.out.outcome = any_negative ? Outcome::stalled : Outcome::converged;
      return s.out;
    }
    if (s.out.iterations >= max_iterations) {
      s.out.outcome = Outcome::iteration_limit;
      return s.out;
    }

    s.passive[static_cast<size_t>(enter)] = 1;
    if (const Inner e = minimize_passive(s, enter); e == Inner::limit || e == Inner::nonfinite) return stopped(e);
    const double objective = (A * y - f).squaredNorm();
    if (s.passive[static_cast<size_t>(enter)] && objective < progress_objective * (1.0 - 1e-12)) {
      std::fill(rejected.begin(), rejected.end(), 0);
      corrected = false;
      progress_objective = objective;
    } else {
      rejected[static_cast<size_t>(enter)] = 1;
    }
  }
}

// When the passive columns of E do not span all its rows, the multipliers are
// not unique: lambda + N w fits the passive gradient for any w, N a basis of
// null(E_F'). A bound may then look releasable under the minimum-norm lambda
// yet not under another, and releasing it makes no progress. Before trusting
// a negative reduced cost, look for the smallest w that makes every reduced
// cost >= -tol: a least-distance problem, solved as Lawson and Hanson's LDP
// (ch. 23) through the same NNLS iteration. Updates lambda and mu if found.
void correct_multipliers(const MatrixXd& E, const std::vector<int>& free_set, const std::vector<char>& passive,
                         double tol, VectorXd& lambda, VectorXd& mu, bool lowest_index_ties) {
  const Eigen::Index p = E.rows();
  MatrixXd N;
  if (free_set.empty()) {
    N = MatrixXd::Identity(p, p);
  } else {
    Eigen::JacobiSVD<MatrixXd> svd(gather_cols(E, free_set).transpose(), Eigen::ComputeFullV);
    svd.setThreshold(1e-12);
    const Eigen::Index rank = svd.rank();
    if (rank == p) return;
    N = svd.matrixV().rightCols(p - rank);
  }
  std::vector<int> bounded;
  for (Eigen::Index j = 0; j < E.cols(); ++j)
    if (!passive[static_cast<size_t>(j)]) bounded.push_back(static_cast<int>(j));
  // mu_j(w) = mu_j - (E_j' N) w >= -tol/2  <=>  G w >= h, G = -(E_j' N), h = -mu_j - tol/2.
  const Eigen::Index d = N.cols(), m = static_cast<Eigen::Index>(bounded.size());
  MatrixXd ldp(d + 1, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const int j = bounded[static_cast<size_t>(i)];
    ldp.col(i).head(d) = -(N.transpose() * E.col(j));
    ldp(d, i) = -mu[j] - 0.5 * tol;  // half the slack, so rounding in w keeps mu >= -tol
  }
  VectorXd target = VectorXd::Zero(d + 1);
  target[d] = 1.0;
  VectorXd u = VectorXd::Zero(m);
  passive_set_descent(ldp, target, MatrixXd(0, m), VectorXd(0), u, 10 * static_cast<int>(m + d + 1), 1e-12, 0.0,
                      lowest_index_ties);
  const VectorXd r = ldp * u - target;
  if (!(r[d] < -1e-12)) return;  // no such w: the negative reduced cost is real
  const VectorXd w = -r.head(d) / r[d];
  lambda += N * w;
  mu -= E.transpose() * (N * w);
}

}  // namespace

QpResult reference_active_set(const LsqProblem& pr, bool lowest_index_ties, const ActiveSetSettings& settings,
                             const Eigen::VectorXd* warm_start) {
  const auto start = std::chrono::steady_clock::now();
  QpResult res;
  res.backend = "active_set";
  const Eigen::Index n = pr.A.cols();
  auto finish = [&](QpStatus st, std::string msg) {
    res.status = st;
    res.message = std::move(msg);
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return res;
  };
  std::string why;
  if (!settings.IsValid(&why)) return finish(QpStatus::invalid_problem, "settings: " + why);
  if (pr.f.size() != pr.A.rows() || pr.E.cols() != n || pr.b.size() != pr.E.rows() || (pr.E.rows() > 0 && pr.E.cols() != n))
    return finish(QpStatus::invalid_problem, "sizes of A, f, E, b disagree");
  if (!all_finite(pr.A) || !pr.f.allFinite() || !all_finite(pr.E) || !pr.b.allFinite())
    return finish(QpStatus::invalid_problem, "problem data holds NaN or Inf");

  res.y = VectorXd::Zero(n);
  res.lambda = VectorXd::Zero(pr.E.rows());
  const double feas_tol = settings.feasibility_abs + settings.feasibility_rel * (pr.b.size() ? pr.b.cwiseAbs().maxCoeff() : 0.0);
  if (n == 0) {  // nothing to choose: feasible exactly when b vanishes
    res.equality_residual = pr.b.size() ? pr.b.cwiseAbs().maxCoeff() : 0.0;
    res.objective = pr.f.squaredNorm();
    return res.equality_residual > feas_tol ? finish(QpStatus::infeasible, "no unknowns, and E y = b fails at y = 0")
                                            : finish(QpStatus::optimal, "no unknowns");
  }

  // A warm start: feasible, it replaces phase 1; otherwise phase 1 starts
  // there (then its answer is a feasible point near the start, not a basic
  // one, and phase 2 settles on its support first too).
  bool warm = false, feasible_start = false;
  if (warm_start && warm_start->size() == n && warm_start->allFinite() && warm_start->minCoeff() >= 0.0) {
    const double resid = pr.E.rows() ? (pr.E * *warm_start - pr.b).cwiseAbs().maxCoeff() : 0.0;
    res.y = *warm_start;
    warm = true;
    feasible_start = resid <= feas_tol;
  }

  // Phase 1: least equality residual over y >= 0.
  if (pr.E.rows() > 0 && !feasible_start) {
    const Descent p1 = passive_set_descent(pr.E, pr.b, MatrixXd(0, n), VectorXd(0), res.y, settings.max_iterations,
                                           settings.optimality_rel, 0.01 * feas_tol * feas_tol, lowest_index_ties, /*settle=*/warm);
    res.iterations = p1.iterations;
    res.equality_residual = (pr.E * res.y - pr.b).cwiseAbs().maxCoeff();
    if (res.equality_residual > feas_tol) {
      res.objective = (pr.A * res.y - pr.f).squaredNorm();
      if (p1.outcome == Outcome::iteration_limit)
        return finish(QpStatus::iteration_limit, "phase 1 (feasibility) reached the iteration limit");
      return finish(QpStatus::infeasible, "no y >= 0 meets the equalities; least residual reported");
    }
  }

  // Phase 2: optimality, keeping the equalities.
  const Descent p2 = passive_set_descent(pr.A, pr.f, pr.E, pr.b, res.y, settings.max_iterations - res.iterations,
                                         settings.optimality_rel, 0.0, lowest_index_ties, /*settle=*/warm);
  res.iterations += p2.iterations;
  res.lambda = p2.lambda;
  res.objective = (pr.A * res.y - pr.f).squaredNorm();
  res.equality_residual = pr.E.rows() ? (pr.E * res.y - pr.b).cwiseAbs().maxCoeff() : 0.0;
  if (p2.outcome == Outcome::iteration_limit) return finish(QpStatus::iteration_limit, "phase 2 reached the iteration limit");
  if (p2.outcome == Outcome::stalled) {
    // A degenerate vertex: b lies on a lower-dimensional face of the cone of
    // E's columns, so the passive columns span too few rows and improving
    // needs two bounds released at once. A tiny deterministic perturbation of
    // b removes the degeneracy; phase 1 of the perturbed problem runs to its
    // exact least residual, and from the perturbed optimum phase 2 with the
    // true b settles on its support and prices as usual (where that does not
    // converge, the perturbed optimum is projected back onto E y = b).
    VectorXd bp = pr.b;
    const double scale = std::max(pr.b.cwiseAbs().maxCoeff(), 1e-300);
    for (Eigen::Index i = 0; i < bp.size(); ++i) bp[i] += 1e-9 * scale * (1.0 + 0.37 * static_cast<double>(i)) * (i % 2 ? -1.0 : 1.0);
    VectorXd y = VectorXd::Zero(n);
    const Descent q1 = passive_set_descent(pr.E, bp, MatrixXd(0, n), VectorXd(0), y, settings.max_iterations,
                                           settings.optimality_rel, 0.0, lowest_index_ties);
    const Descent q2 = passive_set_descent(pr.A, pr.f, pr.E, bp, y, settings.max_iterations, settings.optimality_rel, 0.0,
                                           lowest_index_ties);
    res.iterations += q1.iterations + q2.iterations;
    if (q2.outcome == Outcome::converged) {
      VectorXd ys = y;
      const Descent q3 = passive_set_descent(pr.A, pr.f, pr.E, pr.b, ys, settings.max_iterations, settings.optimality_rel,
                                             0.0, lowest_index_ties, /*settle=*/true);
      res.iterations += q3.iterations;
      const double settled = (pr.E * ys - pr.b).cwiseAbs().maxCoeff();
      if (q3.outcome == Outcome::converged && settled <= feas_tol) {
        res.y = ys;
        res.lambda = q3.lambda;
        res.objective = (pr.A * res.y - pr.f).squaredNorm();
        res.equality_residual = settled;
        return finish(QpStatus::optimal, "optimal (degenerate vertex: solved with b perturbed by 1e-9 relative, then from there with b)");
      }
    }
    std::vector<int> support;
    for (Eigen::Index j = 0; j < n; ++j)
      if (y[j] > 0) support.push_back(static_cast<int>(j));
    if (q2.outcome == Outcome::converged && !support.empty()) {
      const MatrixXd EF = gather_cols(pr.E, support);
      VectorXd yF(static_cast<Eigen::Index>(support.size()));
      for (std::size_t k = 0; k < support.size(); ++k) yF[static_cast<Eigen::Index>(k)] = y[support[k]];
      yF += EF.completeOrthogonalDecomposition().solve(VectorXd(pr.b - EF * yF));
      for (std::size_t k = 0; k < support.size(); ++k) y[support[k]] = std::max(0.0, yF[static_cast<Eigen::Index>(k)]);
      const double resid = (pr.E * y - pr.b).cwiseAbs().maxCoeff();
      if (resid <= feas_tol) {
        res.y = y;
        res.lambda = q2.lambda;
        res.objective = (pr.A * res.y - pr.f).squaredNorm();
        res.equality_residual = resid;
        return finish(QpStatus::optimal, "optimal (degenerate vertex: solved with b perturbed by 1e-9 relative, projected back)");
      }
    }
    return finish(QpStatus::numerical_error, "stalled: negative reduced costs remain but no bound can be released");
  }
  if (res.equality_residual > feas_tol) return finish(QpStatus::numerical_error, "equality residual grew past tolerance");
  return finish(QpStatus::optimal, "optimal");
}

}  // namespace eigenhand::test
