#include "solvers/ipopt_qp.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <numeric>
#include <vector>

#include "solvers/ipopt_backend.hpp"

namespace eigenhand::solvers {
namespace {

using SpMat = Eigen::SparseMatrix<double>;
constexpr double kInf = INFINITY;

// Largest |entry| (NaN if any entry is NaN); iterates because coeffs() is unsafe on uncompressed matrices.
double max_abs(const SpMat& M) {
  double m = 0;
  for (Eigen::Index j = 0; j < M.outerSize(); ++j)
    for (SpMat::InnerIterator it(M, j); it; ++it)
      m = std::isnan(it.value()) ? NAN : std::max(m, std::abs(it.value()));
  return m;
}

// Empty string when the QP is well-formed, else what is wrong with it.
std::string check_qp(const SparseQp& qp) {
  const Eigen::Index n = qp.c.size(), p = qp.beq.size(), q = qp.bin.size();
  if (n == 0) return "no variables";
  if (qp.H.rows() != n || qp.H.cols() != n) return "H is not n x n";
  if (qp.Aeq.rows() != p || (p > 0 && qp.Aeq.cols() != n)) return "Aeq is not beq.size() x n";
  if (qp.Ain.rows() != q || (q > 0 && qp.Ain.cols() != n)) return "Ain is not bin.size() x n";
  if (qp.lb.size() != n || qp.ub.size() != n) return "lb/ub are not of size n";
  if (!std::isfinite(max_abs(qp.H) + max_abs(qp.Aeq) + max_abs(qp.Ain))) return "matrix holds NaN/Inf";
  if (!qp.c.allFinite() || !qp.beq.allFinite()) return "c or beq holds NaN/Inf";
  if ((qp.bin.array().isNaN() || qp.bin.array() == -kInf).any()) return "bin holds NaN or -inf";
  const auto lb = qp.lb.array(), ub = qp.ub.array();
  if ((lb.isNaN() || ub.isNaN() || lb == kInf || ub == -kInf).any()) return "lb/ub hold NaN or misplaced inf";
  // Ipopt only sees the lower triangle, so an asymmetric H would be solved as a different QP.
  if (max_abs(SpMat(qp.H - SpMat(qp.H.transpose()))) > 1e-10 * std::max(1.0, max_abs(qp.H)))
    return "H is not symmetric";
  return {};
}

QpResult invalid(std::string why) {
  QpResult r;
  r.status = QpStatus::invalid_problem, r.backend = "ipopt", r.message = std::move(why);
  return r;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

bool IpoptSettings::IsValid(std::string* why) const {
  auto fail = [why](const char* msg) { if (why) *why = msg; return false; };
  if (max_iterations < 0) return fail("max_iterations must be >= 0");
  if (!(tolerance > 0) || !std::isfinite(tolerance)) return fail("tolerance must be finite and > 0");
  if (!(acceptable_tolerance > 0) || !std::isfinite(acceptable_tolerance)) return fail("acceptable_tolerance must be finite and > 0");
  if (acceptable_iterations < 0) return fail("acceptable_iterations must be >= 0");
  if (!(variable_upper_bound > 0)) return fail("variable_upper_bound must be > 0");
  if (print_level < 0 || print_level > 12) return fail("print_level must be in [0, 12]");
  if (!(max_seconds > 0) || !std::isfinite(max_seconds)) return fail("max_seconds must be finite and > 0");
  return true;
}

// The MUMPS build inside Debian's Ipopt 3.11 is not reentrant: two solves at
// once in one process crash it (segfaults, "PB allocation in
// DMUMPS_LOAD_INIT"). Solves are therefore serialized process-wide; this lock
// is the one piece of shared state the solvers keep, and it guards a library.
std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

QpResult solve_qp_ipopt(const SparseQp& qp, const IpoptSettings& settings) {
  const std::lock_guard<std::mutex> lock(ipopt_mutex());
  const auto t0 = std::chrono::steady_clock::now();
  std::string why;
  if (!settings.IsValid(&why) || !(why = check_qp(qp)).empty()) return invalid(why);
  QpResult r = ipopt_backend().solve(qp, settings, t0);
  if (r.y.size() == qp.c.size()) {
    r.objective = 0.5 * r.y.dot(qp.H * r.y) + qp.c.dot(r.y);
    r.equality_residual = qp.beq.size() ? (qp.Aeq * r.y - qp.beq).lpNorm<Eigen::Infinity>() : 0.0;
  }
  r.seconds = seconds_since(t0);
  return r;
}

QpResult solve_lsq_ipopt(const LsqProblem& pr, const IpoptSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  const Eigen::Index n = pr.A.cols(), p = pr.E.rows();
  if (pr.f.size() != pr.A.rows()) return invalid("f.size() != A.rows()");
  if (pr.b.size() != p || (p > 0 && pr.E.cols() != n)) return invalid("E is not b.size() x n");
  if (!pr.A.allFinite() || !pr.f.allFinite() || !pr.E.allFinite() || !pr.b.allFinite())
    return invalid("data holds NaN/Inf");
  // Ipopt refuses more equalities than variables (Not_Enough_Degrees_Of_Freedom) even
  // when they are consistent, as in a 6-row wrench balance on a single contact's few
  // generators: solve with a maximal independent row subset, check the rest afterwards.
  std::vector<Eigen::Index> rows(p);
  std::iota(rows.begin(), rows.end(), 0);
  if (p > n) {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(pr.E.transpose());
    rows.resize(qr.rank());
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = qr.colsPermutation().indices()[i];
  }
  // Lifted: the residual r = A y - f is a free variable of its own, and the
  // QP minimizes r'r subject to E y = b, A y - r = f. Its Hessian is 2 I on
  // the m residuals alone; the direct form's 2 A'A is a dense n x n block
  // (A has few rows, n is up to several hundred generator columns), which
  // MUMPS factorized densely at every Ipopt iteration: 0.1 s per solve on
  // the closing's largest grasps (n = 324) against milliseconds lifted.
  const Eigen::Index m = pr.A.rows();
  const auto kept = static_cast<Eigen::Index>(rows.size());
  SparseQp qp;
  qp.H.resize(n + m, n + m);
  std::vector<Eigen::Triplet<double>> h, a;
  for (Eigen::Index i = 0; i < m; ++i) h.emplace_back(n + i, n + i, 2.0);
  qp.H.setFromTriplets(h.begin(), h.end());
  qp.c = Eigen::VectorXd::Zero(n + m);
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < kept; ++i)
      if (pr.E(rows[static_cast<std::size_t>(i)], j) != 0.0) a.emplace_back(i, j, pr.E(rows[static_cast<std::size_t>(i)], j));
    for (Eigen::Index i = 0; i < m; ++i)
      if (pr.A(i, j) != 0.0) a.emplace_back(kept + i, j, pr.A(i, j));
  }
  for (Eigen::Index i = 0; i < m; ++i) a.emplace_back(kept + i, n + i, -1.0);
  qp.Aeq.resize(kept + m, n + m);
  qp.Aeq.setFromTriplets(a.begin(), a.end());
  qp.beq.resize(kept + m);
  qp.beq << pr.b(rows), pr.f;
  qp.lb.resize(n + m);
  qp.ub.resize(n + m);
  qp.lb << Eigen::VectorXd::Zero(n), Eigen::VectorXd::Constant(m, -kInf);
  qp.ub << Eigen::VectorXd::Constant(n, settings.variable_upper_bound), Eigen::VectorXd::Constant(m, kInf);
  QpResult r = solve_qp_ipopt(qp, settings);
  if (r.y.size() == n + m) r.y.conservativeResize(n);
  if (r.lambda.size() == kept + m) r.lambda.conservativeResize(kept);
  if (r.y.size() == n) {
    r.objective = (pr.A * r.y - pr.f).squaredNorm();
    r.equality_residual = p > 0 ? (pr.E * r.y - pr.b).lpNorm<Eigen::Infinity>() : 0.0;
    const double feas =
        std::max(1e-9, 10 * settings.tolerance) * std::max(1.0, pr.b.lpNorm<Eigen::Infinity>());
    if (r.status == QpStatus::optimal && Eigen::Index(rows.size()) < p && r.equality_residual > feas) {
      r.status = QpStatus::infeasible;  // a dropped dependent row disagrees with the kept ones
      r.message += " (but a dropped dependent equality row is violated)";
    }
  }
  if (r.lambda.size() == Eigen::Index(rows.size())) {  // any multiplier split is valid: dropped rows get 0
    Eigen::VectorXd full = Eigen::VectorXd::Zero(p);
    full(rows) = r.lambda;
    r.lambda = full;
  }
  r.seconds = seconds_since(t0);
  return r;
}

}  // namespace eigenhand::solvers
