#include "solvers/active_set_lsq.hpp"

#include "solvers/active_set_pricing.hpp"
#include "solvers/active_set_reuse_data.hpp"
#include "solvers/active_set_span.hpp"
#include "solvers/active_set_workspace.hpp"
#include "solvers/householder_kernels.hpp"
#include "solvers/passive_qr_update.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace eigenhand::solvers {

bool ActiveSetSettings::IsValid(std::string* why) const {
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

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
namespace hh = householder;
using active_set_internal::Buf;
using active_set_internal::sz;
using active_set_internal::Workspace;
using active_set_internal::KeptPricing;
using active_set_internal::rows_of;
using active_set_internal::squared_column_norms;
using active_set_internal::transposed_product;
using active_set_internal::certified_null_basis;
using active_set_internal::reject_outside_span;
using active_set_internal::all_finite;
using active_set_internal::DescentRows;
using active_set_internal::largest_entry;



// The passive columns of A (m x k) into ws.AF.
void gather_a(const MatrixXd& A, const std::vector<int>& F, Workspace& ws) {
  const Eigen::Index m = A.rows();
  for (std::size_t i = 0; i < F.size(); ++i) {
    const double* a = A.data() + F[i] * m;
    std::copy(a, a + m, ws.AF.data() + sz(static_cast<Eigen::Index>(i) * m));
  }
}

// The passive columns of E, transposed (k x p), into ws.EFt.
void gather_et(const MatrixXd& E, const std::vector<int>& F, Workspace& ws) {
  const Eigen::Index p = E.rows();
  const std::size_t k = F.size();
  for (std::size_t i = 0; i < k; ++i) {
    const double* e = E.data() + F[i] * p;
    for (Eigen::Index c = 0; c < p; ++c) ws.EFt[i + sz(c) * k] = e[c];
  }
}

// out = A_F y - f (m entries) from the gathered A_F.
void passive_residual(const Workspace& ws, int m, int k, const double* y, const VectorXd& f, double* out) {
  for (int r = 0; r < m; ++r) out[r] = -f[r];
  for (int i = 0; i < k; ++i) {
    const double* a = ws.AF.data() + sz(i) * sz(m);
    for (int r = 0; r < m; ++r) out[r] += a[r] * y[i];
  }
}

// x = R11^{-1} t (upper triangular, r x r) of a pivoted QR.
void back_substitute(const hh::PivotedQr& qr, int r, const double* t, double* x) {
  for (int i = r - 1; i >= 0; --i) {
    double v = t[i];
    for (int j = i + 1; j < r; ++j) v -= qr.qr(i, j) * x[j];
    x[i] = v / qr.qr(i, i);
  }
}

// lambda = P x, x (rank entries) padded with zeros: the basic least-squares
// solution of E_F' lambda = t from the QR of E_F', where x solves R11 x = (Q' t)_1..r.
void basic_multipliers(const hh::PivotedQr& qr, int p, const double* x, VectorXd& lambda) {
  for (int i = 0; i < p; ++i) lambda[qr.perm[i]] = i < qr.rank ? x[i] : 0.0;
}

// Minimum of ||A_F (yF + d) - f|| over steps d with E_F (yF + d) = b, from one
// column-pivoted QR of E_F' = Q R P': with d = Q [v; u], the equalities fix v
// (R11' v = (P' (b - E_F yF))_1..r, which also removes drift) and u, the
// null-space part, is the minimum-norm least-squares solution.
// Reads ws.yF and writes ws.step (k entries each); returns the QR of E_F'
// (in ws.EFt, ws.tau, ws.perm), which step_multipliers reads.
hh::PivotedQr subproblem_step(const MatrixXd& A, const VectorXd& f, const MatrixXd& E, const VectorXd& b,
                              const std::vector<int>& F, Workspace& ws) {
  const int k = static_cast<int>(F.size()), p = static_cast<int>(E.rows()), m = static_cast<int>(A.rows());
  gather_a(A, F, ws);
  const double* y = ws.yF.data();
  double* step = ws.step.data();
  // Phase 2: from the updated factorization where its ranks are clear (the
  // same step up to rounding), otherwise from a new pivoted QR below.
  ws.step_updated = p > 0 && ws.updated.sync(E, A, F) && ws.updated.step(A, f, E, b, y, step);
  if (ws.step_updated) return {};
  if (p == 0) {
    double* rhs = ws.vm.data();
    passive_residual(ws, m, k, y, f, rhs);
    for (int r = 0; r < m; ++r) rhs[r] = -rhs[r];
    hh::min_norm_lsq(hh::Block{ws.AF.data(), m, k, m}, rhs, step, ws.lsq.data(), ws.iperm.data());
    return {};
  }
  gather_et(E, F, ws);
  double* rhs = ws.vp.data();  // b - E_F yF
  for (int c = 0; c < p; ++c) {
    double t = b[c];
    for (int i = 0; i < k; ++i) t -= ws.EFt[sz(i) + sz(c) * sz(k)] * y[i];
    rhs[c] = t;
  }
  const hh::PivotedQr qr = hh::pivoted_qr(hh::Block{ws.EFt.data(), k, p, k}, ws.tau.data(), ws.perm.data(), ws.norms.data());
  const int r = qr.rank;
  double* c = ws.c.data();
  for (int i = 0; i < r; ++i) {  // R11' v = P' rhs
    double t = rhs[qr.perm[i]];
    for (int j = 0; j < i; ++j) t -= qr.qr(j, i) * c[j];
    c[i] = t / qr.qr(i, i);
  }
  for (int i = r; i < k; ++i) c[i] = 0.0;
  if (r < k) {
    double* AQt = ws.AQt.data();  // (A_F Q)' = Q' A_F', k x m
    for (int i = 0; i < k; ++i)
      for (int row = 0; row < m; ++row) AQt[i + row * k] = ws.AF[sz(row) + sz(i) * sz(m)];
    hh::apply_qt(qr, AQt, m, k);
    // The null-space part u minimizes ||N u + r0||, N = (A_F Q)_{r+1..k},
    // r0 = A_F y - f + (A_F Q)_{1..r} v.
    double* target = ws.vm.data();
    passive_residual(ws, m, k, y, f, target);
    for (int row = 0; row < m; ++row) {
      double t = target[row];
      for (int i = 0; i < r; ++i) t += AQt[i + row * k] * c[i];
      target[row] = -t;
    }
    const int nk = k - r;
    double* N = ws.N.data();
    for (int j = 0; j < nk; ++j)
      for (int row = 0; row < m; ++row) N[row + j * m] = AQt[(r + j) + row * k];
    hh::min_norm_lsq(hh::Block{N, m, nk, m}, target, c + r, ws.lsq.data(), ws.iperm.data());
  }
  std::copy(c, c + k, step);
  hh::apply_q(qr, step, 1, k);
  return qr;
}

// The multipliers that fit the gradient at the full step z = yF + step,
// 2 A_F'(A_F z - f) = E_F' lambda (basic least-squares solution), from the
// step's factorization `qr` (ws.AF, ws.yF and ws.step as the step left them):
// the next pricing needs them when the full step is taken, so they are formed
// only then.
void step_multipliers(const VectorXd& f, int m, int p, int k, const hh::PivotedQr& qr, Workspace& ws,
                      VectorXd& lambda) {
  const int r = qr.rank;
  const double* y = ws.yF.data();
  const double* step = ws.step.data();
  double* z = ws.c.data();
  for (int i = 0; i < k; ++i) z[i] = y[i] + step[i];
  double* res = ws.vm2.data();
  passive_residual(ws, m, k, z, f, res);
  double* gz = ws.gz.data();
  for (int i = 0; i < k; ++i) {
    const double* a = ws.AF.data() + sz(i) * sz(m);
    double t = 0.0;
    for (int row = 0; row < m; ++row) t += a[row] * res[row];
    gz[i] = 2.0 * t;
  }
  if (ws.step_updated) {
    ws.updated.multipliers(gz, lambda);
    return;
  }
  hh::apply_qt(qr, gz, 1, k);
  back_substitute(qr, r, gz, ws.vp2.data());
  basic_multipliers(qr, p, ws.vp2.data(), lambda);
}

// Equality multipliers fitting the passive gradient, E_F' lambda = g_F, as the
// basic least-squares solution from a column-pivoted QR of E_F'.
void passive_multipliers(const MatrixXd& E, const double* g, const std::vector<int>& F, Workspace& ws,
                         VectorXd& lambda) {
  const int k = static_cast<int>(F.size()), p = static_cast<int>(E.rows());
  gather_et(E, F, ws);
  double* qg = ws.gz.data();
  for (int i = 0; i < k; ++i) qg[i] = g[F[sz(i)]];
  const hh::PivotedQr qr = hh::pivoted_qr(hh::Block{ws.EFt.data(), k, p, k}, ws.tau.data(), ws.perm.data(), ws.norms.data());
  hh::apply_qt(qr, qg, 1, k);
  back_substitute(qr, qr.rank, qg, ws.vp2.data());
  basic_multipliers(qr, p, ws.vp2.data(), lambda);
}

enum class Outcome { converged, iteration_limit, stalled };

void correct_multipliers(const MatrixXd& E, Workspace& ws, double tol, VectorXd& lambda, Eigen::Ref<VectorXd> mu);

struct Descent {
  Outcome outcome = Outcome::converged;
  int iterations = 0;
  VectorXd lambda;
};

// r = A y - f (m entries), over the columns of F (increasing) where y is
// nonzero: y vanishes off the passive set, so this is the sum over all
// nonzero y_j in the same order.
void residual(const MatrixXd& A, const VectorXd& f, const VectorXd& y, const std::vector<int>& F, double* r) {
  const Eigen::Index m = A.rows();
  for (Eigen::Index i = 0; i < m; ++i) r[i] = -f[i];
  for (const int j : F) {
    if (y[j] == 0.0) continue;
    const double* a = A.data() + j * m;
    for (Eigen::Index i = 0; i < m; ++i) r[i] += a[i] * y[j];
  }
}

// What a descent carries from one step to the next (the passive set and the
// multipliers live in the workspace).
struct DescentState {
  const MatrixXd& A;
  const VectorXd& f;
  const MatrixXd& E;
  const VectorXd& b;
  VectorXd& y;
  int max_iterations;
  Workspace& ws;
  bool have_step_lambda = false;  // ws.step_lambda fits the gradient at y (from the last full step)
  Descent out;
  // The objective, leaving its residual A y - f in ws.r.
  double objective() {
    double* r = ws.r.data();
    residual(A, f, y, ws.free_set, r);
    double sum = 0.0;
    for (Eigen::Index i = 0; i < A.rows(); ++i) sum += r[i] * r[i];
    return sum;
  }
  // Release bound j: it joins the passive set (kept in increasing order).
  void release(int j) {
    ws.passive[sz(j)] = 1;
    ws.free_set.insert(std::lower_bound(ws.free_set.begin(), ws.free_set.end(), j), j);
  }
};

// Inner loop: minimize over the passive set, stepping back to the first
// bound that the unconstrained subproblem solution would cross. `enter`
// (or -1 when settling) is the bound just released: when it is set back
// to zero the loop ends there (left).
enum class Inner { done, left, limit, nonfinite };
Inner minimize_passive(DescentState& s, int enter) {
  std::vector<int>& F = s.ws.free_set;
  for (;;) {
    ++s.out.iterations;
    const int k = static_cast<int>(F.size());
    if (k == 0) return Inner::done;
    double* yF = s.ws.yF.data();
    for (int i = 0; i < k; ++i) yF[i] = s.y[F[sz(i)]];
    const hh::PivotedQr qr = subproblem_step(s.A, s.f, s.E, s.b, F, s.ws);
    const double* step = s.ws.step.data();
    double alpha = 1.0, y_max = 0.0;
    for (int i = 0; i < k; ++i) {
      const double z = yF[i] + step[i];
      if (!std::isfinite(z)) return Inner::nonfinite;
      if (z <= 0.0) alpha = std::min(alpha, yF[i] / (yF[i] - z));
      y_max = std::max(y_max, std::abs(z));
    }
    y_max = std::max(y_max, 1e-300);
    int kept = 0;
    for (int i = 0; i < k; ++i) {
      const int j = F[sz(i)];
      const double z = yF[i] + step[i];
      const double v = alpha >= 1.0 ? z : yF[i] + alpha * (z - yF[i]);
      if (v <= 1e-15 * y_max) {
        s.y[j] = 0.0;
        s.ws.passive[sz(j)] = 0;
      } else {
        s.y[j] = v;
        F[sz(kept++)] = j;
      }
    }
    const bool removed = kept < k;
    F.resize(sz(kept));
    if (alpha >= 1.0 && !removed) {
      s.have_step_lambda = s.E.rows() > 0;
      if (s.have_step_lambda)
        step_multipliers(s.f, static_cast<int>(s.A.rows()), static_cast<int>(s.E.rows()), k, qr, s.ws, s.ws.step_lambda);
      return Inner::done;
    }
    if (enter >= 0 && !s.ws.passive[sz(enter)]) return Inner::left;  // the candidate left again at once
    if (s.out.iterations >= s.max_iterations) return Inner::limit;
  }
}

// The bound to release: the most negative reduced cost below -tol among the
// bounds not rejected since the last progress (-1: none); reduced costs
// within tol of that one count as equal to it, and the lowest index wins.
// Such ties are common (a regular friction cone's edges come in pairs of
// equal reduced cost about the direction of the contact's force), and their
// rounding must not choose the path. any_negative: some bound, rejected or
// not, has a reduced cost below -tol.
int pick_entering(const Buf<char>& passive, const Buf<char>& rejected, const Eigen::Ref<const VectorXd>& mu, double tol,
                  bool* any_negative, const Buf<int>& candidates) {
  // One pass over the columns lists the candidates (in increasing index)
  // and their least reduced cost; the second runs over that list only.
  double most_negative = -tol;
  bool negative = false;
  std::size_t count = 0;
  const double* m = mu.data();
  for (Eigen::Index j = 0; j < mu.size(); ++j) {
    if (m[j] >= -tol || passive[sz(j)]) continue;  // (a NaN counts as negative, never picked)
    negative = true;
    if (!rejected[sz(j)]) {
      most_negative = std::min(most_negative, m[j]);
      candidates[count++] = static_cast<int>(j);
    }
  }
  *any_negative = negative;
  for (std::size_t i = 0; i < count; ++i)
    if (m[candidates[i]] <= most_negative + tol) return candidates[i];
  return -1;
}

// Passive-set descent on ||A y - f||^2 keeping E y = b (E may have no rows),
// starting from a y >= 0 that satisfies the equalities. y is updated in place.
// `stop_objective`: the descent ends as soon as the objective is at most this.
// `settle`: first minimize over the start's own support. Pricing assumes y
// is the minimum over its passive set; a start from phase 1 (a basic
// solution of the equalities, unique on its support) is, but a warm start
// from another problem's optimum is not. `ws` is sized for the problem
// (Workspace(max(A.rows(), ...), A.cols(), E.rows()) or larger).
Descent passive_set_descent(const MatrixXd& A, const VectorXd& f, const MatrixXd& E, const VectorXd& b,
                            VectorXd& y, int max_iterations, double optimality_rel, double stop_objective,
                            Workspace& ws, bool settle = false, bool skip_outside_span = false,
                            bool reuse_pricing = true, const DescentRows* rows = nullptr) {
  const Eigen::Index n = A.cols();
  const Eigen::Index p = E.rows();
  DescentState s{A, f, E, b, y, max_iterations, ws, false, {}};
  s.out.lambda = VectorXd::Zero(p);
  ws.lambda.resize(p);
  ws.step_lambda.resize(p);
  const Buf<char>& passive = ws.passive;
  const Buf<char>& rejected = ws.rejected;
  ws.free_set.clear();
  ws.updated.reset();
  for (Eigen::Index j = 0; j < n; ++j) {
    passive[sz(j)] = y[j] > 0 ? 1 : 0;
    rejected[sz(j)] = 0;
    if (passive[sz(j)]) ws.free_set.push_back(static_cast<int>(j));
  }
  bool corrected = false;
  // Progress is a lower objective. Between two such decreases each bound
  // enters at most once (rejected marks it, whether it stayed or not):
  // at a degenerate vertex, steps of length zero could otherwise trade the
  // same few bounds in and out forever (seen on contact patches with ~300
  // columns and 4 equality rows, stuck at one objective until the cap). With
  // every candidate used up the descent stalls, which the caller resolves by
  // perturbing b.
  DescentRows own;
  if (!rows) {
    own.col_scale = largest_entry(A);
    rows_of(A, ws.At.data());
    rows_of(E, ws.Et.data());
    own.at = ws.At.data();
    own.et = ws.Et.data();
    rows = &own;
  }
  ws.at_rows = rows->at;
  ws.et_rows = rows->et;
  const double col_scale = rows->col_scale;
  const double f_sum = f.cwiseAbs().sum();
  auto stopped = [&](Inner e) {
    s.out.outcome = e == Inner::limit ? Outcome::iteration_limit : Outcome::stalled;
    return s.out;
  };
  if (settle)
    if (const Inner e = minimize_passive(s, -1); e == Inner::limit || e == Inner::nonfinite) return stopped(e);
  double progress_objective = s.objective();

  auto r = ws.r.head(A.rows());  // the workspace holds the most rows of both phases
  // The workspace may be sized for more columns (the least-distance problems' one).
  auto g = ws.g.head(n);
  auto mu = ws.mu.head(n);
  VectorXd& lambda = ws.lambda;
  KeptPricing kept;
  auto correct = [&](double t, VectorXd& l, Eigen::Ref<VectorXd> m) { correct_multipliers(E, ws, t, l, m); };
  const VectorXd e_norm2 = squared_column_norms(ws.et_rows, skip_outside_span ? p : 0, n);
  for (;;) {
    // r = A y - f is in ws.r: s.objective() left it there at this y.
    // Rounding noise of r: below it neither the objective nor mu means anything.
    const double r_noise = 64.0 * std::numeric_limits<double>::epsilon() * (f_sum + col_scale * y.cwiseAbs().sum());
    if (r.squaredNorm() <= stop_objective || r.norm() <= r_noise) {
      s.out.lambda.setZero();  // a zero gradient is balanced by zero multipliers
      return s.out;
    }
    double tol;
    if (kept.valid) {  // the same y and passive set as the kept pricing's: the same g, lambda, mu and tol
      lambda = kept.lambda;
      mu = kept.mu;
      tol = kept.tol;
    } else {
      transposed_product(ws.at_rows, A.rows(), n, r.data(), g.data());
      for (Eigen::Index j = 0; j < n; ++j) g[j] *= 2.0;  // g = 2 A' r
      // Equality multipliers from the passive columns (minimum-norm least squares).
      const bool from_step = s.have_step_lambda;
      if (s.have_step_lambda) lambda = ws.step_lambda;  // from the factorization of the step just taken
      else if (p > 0 && !ws.free_set.empty()) passive_multipliers(E, g.data(), ws.free_set, ws, lambda);
      else lambda.setZero();
      s.have_step_lambda = false;
      // Reduced costs mu = g - E' lambda, and the scale of both terms.
      double* etl = ws.etl.data();
      transposed_product(ws.et_rows, p, n, lambda.data(), etl);
      double scale = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        scale = std::max(scale, std::max(std::abs(g[j]), std::abs(etl[j])));
        mu[j] = g[j] - etl[j];
      }
      tol = optimality_rel * scale + 2.0 * col_scale * r_noise;
      kept.keep(from_step, lambda, mu, tol);
    }
    // Every bound that looked releasable failed to enter: the minimum-norm
    // multipliers may be the wrong ones (see correct_multipliers). From then
    // until the next progress, candidates are judged on corrected ones.
    if (corrected && p > 0) kept.corrected_multipliers(correct, tol, lambda, mu);
    if (skip_outside_span) reject_outside_span(E, ws, mu, tol, e_norm2);
    bool any_negative = false;
    int enter = pick_entering(passive, rejected, mu, tol, &any_negative, ws.entering);
    if (enter < 0 && any_negative && p > 0 && !corrected) {
      corrected = true;
      kept.corrected_multipliers(correct, tol, lambda, mu);
      std::fill(rejected.begin(), rejected.end(), 0);
      if (skip_outside_span) reject_outside_span(E, ws, mu, tol, e_norm2);
      enter = pick_entering(passive, rejected, mu, tol, &any_negative, ws.entering);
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

    kept.before_release(y, ws.free_set);
    s.release(enter);
    const Inner e = minimize_passive(s, enter);
    if (e == Inner::limit || e == Inner::nonfinite) return stopped(e);
    kept.after_step(reuse_pricing && e == Inner::left, y, ws.free_set);
    const double objective = s.objective();
    if (passive[sz(enter)] && objective < progress_objective * (1.0 - 1e-12)) {
      std::fill(rejected.begin(), rejected.end(), 0);
      corrected = false;
      progress_objective = objective;
    } else {
      rejected[sz(enter)] = 1;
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
void correct_multipliers(const MatrixXd& E, Workspace& ws, double tol, VectorXd& lambda, Eigen::Ref<VectorXd> mu) {
  const Eigen::Index p = E.rows(), n = E.cols();
  const std::vector<int>& free_set = ws.free_set;
  MatrixXd& N = ws.null_basis;
  if (free_set.empty()) {
    N.setIdentity(p, p);
  } else if (const int qr_rank = certified_null_basis(E, ws); qr_rank >= 0) {
    if (qr_rank == p) return;
  } else {
    // E_F' (k x p); the SVD object keeps its storage while the sizes repeat.
    MatrixXd& eft = ws.eft;
    eft.resize(static_cast<Eigen::Index>(free_set.size()), p);
    for (std::size_t k = 0; k < free_set.size(); ++k) eft.row(static_cast<Eigen::Index>(k)) = E.col(free_set[k]).transpose();
    ws.svd.setThreshold(1e-12);
    ws.svd.compute(eft, Eigen::ComputeFullV);
    const Eigen::Index rank = ws.svd.rank();
    if (rank == p) return;
    N = ws.svd.matrixV().rightCols(p - rank);
  }
  std::vector<int>& bounded = ws.bounded;
  bounded.clear();
  for (Eigen::Index j = 0; j < n; ++j)
    if (!ws.passive[sz(j)]) bounded.push_back(static_cast<int>(j));
  // mu_j(w) = mu_j - (E_j' N) w >= -tol/2  <=>  G w >= h, G = -(E_j' N), h = -mu_j - tol/2.
  const Eigen::Index d = N.cols(), m = static_cast<Eigen::Index>(bounded.size());
  // Row c of N'E (all n columns) from E's rows, which the pricing reads too.
  MatrixXd& nte = ws.nte;
  nte.resize(n, d);
  for (Eigen::Index c = 0; c < d; ++c) transposed_product(ws.et_rows, p, n, N.col(c).data(), nte.col(c).data());
  MatrixXd& ldp = ws.ldp;
  ldp.resize(d + 1, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const int j = bounded[sz(i)];
    for (Eigen::Index c = 0; c < d; ++c) ldp(c, i) = -nte(j, c);
    ldp(d, i) = -mu[j] - 0.5 * tol;  // half the slack, so rounding in w keeps mu >= -tol
  }
  VectorXd& target = ws.ldp_target;
  target.setZero(d + 1);
  target[d] = 1.0;
  VectorXd& u = ws.ldp_u;
  u.setZero(m);
  // Sized for the largest least-distance problem of this solve: p + 1 rows, n columns.
  if (!ws.ldp_ws) ws.ldp_ws = std::make_unique<Workspace>(p + 1, n, 0);
  passive_set_descent(ldp, target, MatrixXd(0, m), VectorXd(0), u, 10 * static_cast<int>(m + d + 1), 1e-12, 0.0,
                      *ws.ldp_ws);
  // r = ldp u - target; only its last entry and the first d are needed.
  VectorXd& w = ws.ldp_w;
  w.setZero(d + 1);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double ui = u[i];
    if (ui == 0.0) continue;
    for (Eigen::Index c = 0; c <= d; ++c) w[c] += ldp(c, i) * ui;
  }
  const double rd = w[d] - 1.0;
  if (!(rd < -1e-12)) return;  // no such w: the negative reduced cost is real
  for (Eigen::Index c = 0; c < d; ++c) w[c] = -w[c] / rd;
  VectorXd& nw = ws.ldp_nw;  // N w
  nw.setZero(p);
  for (Eigen::Index c = 0; c < d; ++c)
    for (Eigen::Index r = 0; r < p; ++r) nw[r] += N(r, c) * w[c];
  lambda += nw;
  double* etw = ws.etl.data();  // E' N w
  transposed_product(ws.et_rows, p, n, nw.data(), etw);
  for (Eigen::Index j = 0; j < n; ++j) mu[j] -= etw[j];
}

}  // namespace

QpResult solve_lsq_active_set(const LsqProblem& pr, const ActiveSetSettings& settings, const Eigen::VectorXd* warm_start,
                              ActiveSetReuse* reuse) {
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
  ActiveSetReuse::Derived* dv = reuse ? &reuse->derived(pr) : nullptr;
  if (!(dv ? dv->finite : all_finite(pr.A) && all_finite(pr.E)) || !pr.f.allFinite() || !pr.b.allFinite())
    return finish(QpStatus::invalid_problem, "problem data holds NaN or Inf");
  const DescentRows* rows1 = dv ? &dv->phase1 : nullptr;
  const DescentRows* rows2 = dv ? &dv->phase2 : nullptr;

  res.y = VectorXd::Zero(n);
  res.lambda = VectorXd::Zero(pr.E.rows());
  const double feas_tol = settings.feasibility_tolerance(pr.b);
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

  // One workspace for both phases (phase 1's objective is E, phase 2's A),
  // or the one kept with the problem's derived data.
  std::unique_ptr<Workspace> own_ws;
  std::unique_ptr<Workspace>& ws_ptr = dv ? dv->ws : own_ws;
  if (!ws_ptr) ws_ptr = std::make_unique<Workspace>(std::max(pr.A.rows(), pr.E.rows()), n, pr.E.rows());
  Workspace& ws = *ws_ptr;

  // Phase 1: least equality residual over y >= 0.
  if (pr.E.rows() > 0 && !feasible_start) {
    const Descent p1 = passive_set_descent(pr.E, pr.b, MatrixXd(0, n), VectorXd(0), res.y, settings.max_iterations,
                                           settings.optimality_rel, 0.01 * feas_tol * feas_tol, ws, /*settle=*/warm,
                                           false, settings.reuse_unchanged_pricing, rows1);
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
                                         settings.optimality_rel, 0.0, ws, /*settle=*/warm, settings.skip_outside_span,
                                         settings.reuse_unchanged_pricing, rows2);
  res.iterations += p2.iterations;
  res.lambda = p2.lambda;
  res.objective = (pr.A * res.y - pr.f).squaredNorm();
  res.equality_residual = pr.E.rows() ? (pr.E * res.y - pr.b).cwiseAbs().maxCoeff() : 0.0;
  if (p2.outcome == Outcome::iteration_limit) return finish(QpStatus::iteration_limit, "phase 2 reached the iteration limit");
  if (p2.outcome == Outcome::stalled) {
    // A degenerate vertex: b lies on a lower-dimensional face of the cone of
    // E's columns, so the passive columns span too few rows and improving
    // needs two bounds released at once. A tiny deterministic perturbation of
    // b removes the degeneracy. Phase 1 of the perturbed problem runs to its
    // exact least residual (stop objective 0): the perturbation is below
    // feas_tol, whose absolute 1e-12 dominates when |b| < 1e-3 (spring
    // torques of 1e-4 N m), and stopping at feas_tol can end on the same
    // degenerate support. From the perturbed optimum, phase 2 with the true b
    // first settles on its support (its steps restore E y = b) and then
    // prices as usual, so the answer is the original problem's optimum (a
    // projection of the perturbed optimum where that does not converge).
    VectorXd bp = pr.b;
    const double scale = std::max(pr.b.cwiseAbs().maxCoeff(), 1e-300);
    for (Eigen::Index i = 0; i < bp.size(); ++i) bp[i] += 1e-9 * scale * (1.0 + 0.37 * static_cast<double>(i)) * (i % 2 ? -1.0 : 1.0);
    VectorXd y = VectorXd::Zero(n);
    const Descent q1 = passive_set_descent(pr.E, bp, MatrixXd(0, n), VectorXd(0), y, settings.max_iterations,
                                           settings.optimality_rel, 0.0, ws, false, false, true, rows1);
    const Descent q2 = passive_set_descent(pr.A, pr.f, pr.E, bp, y, settings.max_iterations, settings.optimality_rel, 0.0,
                                           ws, false, false, true, rows2);
    res.iterations += q1.iterations + q2.iterations;
    if (q2.outcome == Outcome::converged) {
      VectorXd ys = y;
      const Descent q3 = passive_set_descent(pr.A, pr.f, pr.E, pr.b, ys, settings.max_iterations, settings.optimality_rel,
                                             0.0, ws, /*settle=*/true, false, true, rows2);
      res.iterations += q3.iterations;
      double resid = (pr.E * ys - pr.b).cwiseAbs().maxCoeff();
      if (q3.outcome == Outcome::converged && resid <= feas_tol) {
        res.y = ys;
        res.lambda = q3.lambda;
        res.objective = (pr.A * res.y - pr.f).squaredNorm();
        res.equality_residual = resid;
        return finish(QpStatus::optimal, "optimal (degenerate vertex: solved with b perturbed by 1e-9 relative, then from there with b)");
      }
      // Otherwise the perturbed optimum projected back onto E y = b on its
      // support (changing the objective by about the perturbation's size).
      std::vector<int> support;
      for (Eigen::Index j = 0; j < n; ++j)
        if (y[j] > 0) support.push_back(static_cast<int>(j));
      MatrixXd EF(pr.E.rows(), static_cast<Eigen::Index>(support.size()));
      VectorXd yF(static_cast<Eigen::Index>(support.size()));
      for (std::size_t k = 0; k < support.size(); ++k) {
        EF.col(static_cast<Eigen::Index>(k)) = pr.E.col(support[k]);
        yF[static_cast<Eigen::Index>(k)] = y[support[k]];
      }
      if (!support.empty()) yF += EF.completeOrthogonalDecomposition().solve(VectorXd(pr.b - EF * yF));
      for (std::size_t k = 0; k < support.size(); ++k) y[support[k]] = std::max(0.0, yF[static_cast<Eigen::Index>(k)]);
      resid = (pr.E * y - pr.b).cwiseAbs().maxCoeff();
      if (!support.empty() && resid <= feas_tol) {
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

}  // namespace eigenhand::solvers
