#include "solvers/ipopt_qp.hpp"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <numeric>
#include <vector>

namespace eigenhand::solvers {
namespace {

using Ipopt::Index, Ipopt::Number;
using SpMat = Eigen::SparseMatrix<double>;

// Ipopt treats any bound beyond +-1e19 (nlp_*_bound_inf) as absent.
constexpr double kIpoptInf = 2e19, kInf = INFINITY;
double to_ipopt_bound(double v) { return std::isinf(v) ? std::copysign(kIpoptInf, v) : v; }

// Structure and values of a sparse matrix in Ipopt's triplet form, copied once
// because Ipopt asks for them in separate calls and Eigen may be uncompressed.
struct Triplets {
  std::vector<Index> rows, cols;
  std::vector<double> vals;
  void add(const SpMat& M, Index row0, bool lower_only) {
    for (Index j = 0; j < M.outerSize(); ++j)
      for (SpMat::InnerIterator it(M, j); it; ++it)
        if (!lower_only || it.row() >= j)
          rows.push_back(row0 + Index(it.row())), cols.push_back(j), vals.push_back(it.value());
  }
  bool fill(Index nele, Index* iRow, Index* jCol, Number* values, double factor) const {
    if (values != nullptr) std::transform(vals.begin(), vals.end(), values, [=](double v) { return factor * v; });
    else std::copy(rows.begin(), rows.end(), iRow), std::copy(cols.begin(), cols.end(), jCol);
    return nele == Index(vals.size());
  }
};

// Ipopt's view of a SparseQp: constraints are the Aeq rows, then the Ain rows.
class QpTnlp : public Ipopt::TNLP {
 public:
  QpTnlp(const SparseQp& qp, bool stall_check, double stall_feas)
      : qp_(qp), stall_check_(stall_check), stall_feas_(stall_feas) {
    jac_.add(qp.Aeq, 0, false);
    jac_.add(qp.Ain, Index(qp.beq.size()), false);
    hess_.add(qp.H, 0, true);
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = Index(qp_.c.size()), m = Index(qp_.beq.size() + qp_.bin.size());
    nnz_jac = Index(jac_.vals.size()), nnz_h = Index(hess_.vals.size());
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) x_l[i] = to_ipopt_bound(qp_.lb[i]), x_u[i] = to_ipopt_bound(qp_.ub[i]);
    const Index p = Index(qp_.beq.size());
    for (Index i = 0; i < p; ++i) g_l[i] = g_u[i] = qp_.beq[i];
    for (Index i = p; i < m; ++i) g_l[i] = -kIpoptInf, g_u[i] = to_ipopt_bound(qp_.bin[i - p]);
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (init_z || init_lambda) return false;  // only asked for in warm-start mode, which we never set
    // Ipopt pushes the start into the interior itself; 0 clamped to the box is a neutral guess.
    for (Index i = 0; i < n; ++i) x[i] = std::clamp(0.0, qp_.lb[i], qp_.ub[i]);
    return init_x;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    Eigen::Map<const Eigen::VectorXd> y(x, n);
    f = 0.5 * y.dot(qp_.H * y) + qp_.c.dot(y);
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    Eigen::Map<Eigen::VectorXd>(g, n) = qp_.H * Eigen::Map<const Eigen::VectorXd>(x, n) + qp_.c;
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    Eigen::Map<const Eigen::VectorXd> y(x, n);
    Eigen::Map<Eigen::VectorXd> out(g, m);
    const Index p = Index(qp_.beq.size());
    if (p > 0) out.head(p) = qp_.Aeq * y;
    if (m > p) out.tail(m - p) = qp_.Ain * y;
    return true;
  }
  bool eval_jac_g(Index, const Number*, bool, Index, Index nele, Index* iRow, Index* jCol,
                  Number* values) override {
    return jac_.fill(nele, iRow, jCol, values, 1.0);
  }
  bool eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index nele,
              Index* iRow, Index* jCol, Number* values) override {
    return hess_.fill(nele, iRow, jCol, values, obj_factor);
  }
  // Mehrotra mode has no line search, hence no restoration phase: on an infeasible QP it
  // crawls with steps of 1e-20 at a constant constraint violation until max_iter (3000
  // iterations, 1.5 s on 2 variables), or diverges. Stop it so the caller can retry.
  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number inf_pr, Number, Number, Number,
                             Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    inf_pr_.push_back(inf_pr);  // linear constraints: a healthy run halves it in far fewer than 10 steps
    const std::size_t k = inf_pr_.size();
    stalled = stall_check_ && k > 10 && inf_pr > stall_feas_ && inf_pr > 0.5 * inf_pr_[k - 11];
    return !stalled;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*,
                         Index, const Number*, const Number* lambda, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    y = Eigen::Map<const Eigen::VectorXd>(x, n);
    // Ipopt's Lagrangian is f + g'lambda, so grad f = -J'lambda + ...; ours is grad = E'lambda + mu.
    lambda_eq = -Eigen::Map<const Eigen::VectorXd>(lambda, qp_.beq.size());
  }
  Eigen::VectorXd y, lambda_eq;
  bool stalled = false;

 private:
  const SparseQp& qp_;
  const bool stall_check_;
  const double stall_feas_;  // a violation above this that stops shrinking cannot end in success
  std::vector<double> inf_pr_;
  Triplets jac_, hess_;
};

const char* status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
#define EH_CASE(x) case Ipopt::x: return #x;
    EH_CASE(Solve_Succeeded) EH_CASE(Solved_To_Acceptable_Level) EH_CASE(Infeasible_Problem_Detected)
    EH_CASE(Search_Direction_Becomes_Too_Small) EH_CASE(Diverging_Iterates) EH_CASE(User_Requested_Stop)
    EH_CASE(Feasible_Point_Found) EH_CASE(Maximum_Iterations_Exceeded) EH_CASE(Restoration_Failed)
    EH_CASE(Error_In_Step_Computation) EH_CASE(Maximum_CpuTime_Exceeded)
    EH_CASE(Not_Enough_Degrees_Of_Freedom) EH_CASE(Invalid_Problem_Definition) EH_CASE(Invalid_Option)
    EH_CASE(Invalid_Number_Detected) EH_CASE(Unrecoverable_Exception) EH_CASE(NonIpopt_Exception_Thrown)
    EH_CASE(Insufficient_Memory) EH_CASE(Internal_Error)
#undef EH_CASE
  }
  return "unknown Ipopt status";
}

QpStatus map_status(Ipopt::ApplicationReturnStatus s) {
  if (s == Ipopt::Solve_Succeeded || s == Ipopt::Solved_To_Acceptable_Level) return QpStatus::optimal;
  if (s == Ipopt::Infeasible_Problem_Detected) return QpStatus::infeasible;
  if (s == Ipopt::Maximum_Iterations_Exceeded || s == Ipopt::Maximum_CpuTime_Exceeded)
    return QpStatus::iteration_limit;
  return QpStatus::numerical_error;
}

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
  QpResult r;
  r.backend = "ipopt", r.status = QpStatus::numerical_error;  // until Ipopt says otherwise
  try {
    auto run = [&](bool mehrotra, double max_seconds) {
      // Without a console journal nothing can reach stdout, whatever Ipopt decides to print.
      Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(settings.print_level > 0);
      auto o = app->Options();
      const char* cd = settings.constant_derivatives ? "yes" : "no";
      const bool ok =  // Initialize("") below skips ipopt.opt too; option_file_name "" says so twice
          o->SetStringValue("option_file_name", "") && o->SetStringValue("sb", "yes") &&
          o->SetIntegerValue("print_level", settings.print_level) &&
          o->SetStringValue("linear_solver", "mumps") &&
          o->SetIntegerValue("mumps_pivot_order", 0) &&  // AMD: the default ordering is catastrophic here
          o->SetNumericValue("tol", settings.tolerance) &&
          o->SetNumericValue("acceptable_tol", settings.acceptable_tolerance) &&
          o->SetIntegerValue("acceptable_iter", settings.acceptable_iterations) &&
          o->SetIntegerValue("max_iter", settings.max_iterations) &&
          // Ipopt relaxes bounds by this factor and projects y back at the end, which breaks
          // Aeq y = beq by as much; the default 1e-8 is far above our tolerance.
          o->SetNumericValue("bound_relax_factor", std::min(1e-8, settings.tolerance)) &&
          o->SetNumericValue("max_cpu_time", max_seconds) && o->SetStringValue("hessian_constant", cd) &&
          o->SetStringValue("jac_c_constant", cd) && o->SetStringValue("jac_d_constant", cd) &&
          o->SetStringValue("mehrotra_algorithm", mehrotra ? "yes" : "no");
      Ipopt::ApplicationReturnStatus st = ok ? app->Initialize("") : Ipopt::Invalid_Option;
      if (st != Ipopt::Solve_Succeeded) return std::pair{st, false};
      Ipopt::SmartPtr<QpTnlp> nlp = new QpTnlp(qp, mehrotra, std::max(1e-8, settings.tolerance));
      st = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(nlp)));
      r.y = nlp->y, r.lambda = nlp->lambda_eq;
      if (Ipopt::IsValid(app->Statistics())) r.iterations += app->Statistics()->IterationCount();
      return std::pair{st, nlp->stalled};
    };
    auto [st, stalled] = run(settings.mehrotra, settings.max_seconds);
    if (settings.mehrotra && (stalled || map_status(st) == QpStatus::numerical_error)) {
      r.message = std::string(" (retried without mehrotra_algorithm, which ") + (stalled ? "stalled" : status_name(st)) +
                  " after " + std::to_string(r.iterations) + " iterations)";
      st = run(false, std::max(1e-3, settings.max_seconds - seconds_since(t0))).first;
    }
    r.status = map_status(st);
    r.message = status_name(st) + r.message;
    if (st == Ipopt::Solved_To_Acceptable_Level) r.message += " (met only Ipopt's acceptable_tol)";
  } catch (const Ipopt::IpoptException& e) {
    r.message = "Ipopt exception: " + e.Message();
  } catch (const std::exception& e) {
    r.message = std::string("exception: ") + e.what();
  } catch (...) {
    r.message = "unknown exception";
  }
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
