#include "solvers/ipopt_qp.hpp"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <vector>

namespace eigenhand::solvers {
namespace {

using Ipopt::Index;
using Ipopt::Number;
using SpMat = Eigen::SparseMatrix<double>;

// Ipopt treats any bound beyond +-1e19 (nlp_*_bound_inf) as absent.
constexpr double kIpoptInf = 2e19;
double to_ipopt_bound(double v) { return std::isinf(v) ? std::copysign(kIpoptInf, v) : v; }

// Structure and values of a sparse matrix in Ipopt's triplet form, copied once
// because Ipopt asks for them in separate calls and Eigen may be uncompressed.
struct Triplets {
  std::vector<Index> rows, cols;
  std::vector<double> vals;
  void add(const SpMat& M, Index row0, bool lower_only) {
    for (Index j = 0; j < M.outerSize(); ++j)
      for (SpMat::InnerIterator it(M, j); it; ++it)
        if (!lower_only || it.row() >= j) {
          rows.push_back(row0 + Index(it.row()));
          cols.push_back(j);
          vals.push_back(it.value());
        }
  }
  bool fill(Index nele, Index* iRow, Index* jCol, Number* values, double factor) const {
    if (values == nullptr) {
      std::copy(rows.begin(), rows.end(), iRow);
      std::copy(cols.begin(), cols.end(), jCol);
    } else {
      for (std::size_t k = 0; k < vals.size(); ++k) values[k] = factor * vals[k];
    }
    return nele == Index(vals.size());
  }
};

// Ipopt's view of a SparseQp: constraints are the Aeq rows, then the Ain rows.
class QpTnlp : public Ipopt::TNLP {
 public:
  QpTnlp(const SparseQp& qp, bool stop_on_stall) : qp_(qp), stop_on_stall_(stop_on_stall) {
    jac_.add(qp.Aeq, 0, false);
    jac_.add(qp.Ain, Index(qp.beq.size()), false);
    hess_.add(qp.H, 0, true);
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = Index(qp_.c.size());
    m = Index(qp_.beq.size() + qp_.bin.size());
    nnz_jac = Index(jac_.vals.size());
    nnz_h = Index(hess_.vals.size());
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = to_ipopt_bound(qp_.lb[i]);
      x_u[i] = to_ipopt_bound(qp_.ub[i]);
    }
    const Index p = Index(qp_.beq.size());
    for (Index i = 0; i < p; ++i) g_l[i] = g_u[i] = qp_.beq[i];
    for (Index i = p; i < m; ++i) {
      g_l[i] = -kIpoptInf;
      g_u[i] = to_ipopt_bound(qp_.bin[i - p]);
    }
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

  // Mehrotra mode has no filter line search and hence no restoration phase: on an
  // infeasible QP it takes steps of 1e-20 until max_iter (3000 iterations, ~1.5 s
  // on 2 variables). Stop it early so the caller can retry without Mehrotra.
  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number, Number,
                             Number, Number alpha_pr, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    tiny_steps_ = alpha_pr < 1e-8 ? tiny_steps_ + 1 : 0;
    stalled = stop_on_stall_ && tiny_steps_ >= 5;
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
  const bool stop_on_stall_;
  int tiny_steps_ = 0;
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
  switch (s) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level: return QpStatus::optimal;
    case Ipopt::Infeasible_Problem_Detected: return QpStatus::infeasible;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded: return QpStatus::iteration_limit;
    default: return QpStatus::numerical_error;
  }
}

bool all_finite(const SpMat& M) {
  for (Eigen::Index j = 0; j < M.outerSize(); ++j)
    for (SpMat::InnerIterator it(M, j); it; ++it)
      if (!std::isfinite(it.value())) return false;
  return true;
}

// Empty string when the QP is well-formed, else what is wrong with it.
std::string check_qp(const SparseQp& qp) {
  const Eigen::Index n = qp.c.size(), p = qp.beq.size(), q = qp.bin.size();
  if (n == 0) return "no variables";
  if (qp.H.rows() != n || qp.H.cols() != n) return "H is not n x n";
  if (qp.Aeq.rows() != p || (p > 0 && qp.Aeq.cols() != n)) return "Aeq is not beq.size() x n";
  if (qp.Ain.rows() != q || (q > 0 && qp.Ain.cols() != n)) return "Ain is not bin.size() x n";
  if (qp.lb.size() != n || qp.ub.size() != n) return "lb/ub are not of size n";
  if (!all_finite(qp.H) || !all_finite(qp.Aeq) || !all_finite(qp.Ain)) return "matrix holds NaN/Inf";
  if (!qp.c.allFinite() || !qp.beq.allFinite()) return "c or beq holds NaN/Inf";
  for (Eigen::Index i = 0; i < q; ++i)
    if (std::isnan(qp.bin[i]) || qp.bin[i] == -INFINITY) return "bin holds NaN or -inf";
  for (Eigen::Index i = 0; i < n; ++i)
    if (std::isnan(qp.lb[i]) || std::isnan(qp.ub[i]) || qp.lb[i] == INFINITY || qp.ub[i] == -INFINITY)
      return "lb/ub hold NaN or an infinity on the wrong side";
  // Ipopt only sees the lower triangle, so an asymmetric H would be solved as a different QP.
  const SpMat Ht = qp.H.transpose();
  const double scale = std::max(1.0, qp.H.coeffs().cwiseAbs().maxCoeff());
  if (qp.H.nonZeros() > 0 && SpMat(qp.H - Ht).coeffs().cwiseAbs().maxCoeff() > 1e-10 * scale)
    return "H is not symmetric";
  return {};
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

bool IpoptSettings::IsValid(std::string* why) const {
  auto fail = [why](const char* msg) {
    if (why) *why = msg;
    return false;
  };
  if (max_iterations < 0) return fail("max_iterations must be >= 0");
  if (!(tolerance > 0) || !std::isfinite(tolerance)) return fail("tolerance must be finite and > 0");
  if (print_level < 0 || print_level > 12) return fail("print_level must be in [0, 12]");
  if (!(max_seconds > 0) || !std::isfinite(max_seconds)) return fail("max_seconds must be finite and > 0");
  return true;
}

QpResult solve_qp_ipopt(const SparseQp& qp, const IpoptSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  QpResult r;
  r.backend = "ipopt";
  std::string why;
  if (!settings.IsValid(&why) || !(why = check_qp(qp)).empty()) {
    r.status = QpStatus::invalid_problem;
    r.message = why;
    return r;
  }
  try {
    auto run = [&](bool mehrotra, double max_seconds) {
      // Without a console journal nothing can reach stdout, whatever Ipopt decides to print.
      Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(settings.print_level > 0);
      auto opt = app->Options();
      const char* yn[2] = {"no", "yes"};
      const char* cd = yn[settings.constant_derivatives];
      const bool ok =
          opt->SetStringValue("option_file_name", "") && opt->SetStringValue("sb", "yes") &&
          opt->SetIntegerValue("print_level", settings.print_level) &&
          opt->SetStringValue("linear_solver", "mumps") &&
          opt->SetIntegerValue("mumps_pivot_order", 0) &&  // AMD: the default ordering is catastrophic here
          opt->SetNumericValue("tol", settings.tolerance) &&
          // Ipopt relaxes bounds by this factor and projects y back at the end, which breaks
          // Aeq y = beq by as much; the default 1e-8 is far above our tolerance.
          opt->SetNumericValue("bound_relax_factor", std::min(1e-8, settings.tolerance)) &&
          opt->SetIntegerValue("max_iter", settings.max_iterations) &&
          opt->SetNumericValue("max_cpu_time", max_seconds) && opt->SetStringValue("hessian_constant", cd) &&
          opt->SetStringValue("jac_c_constant", cd) && opt->SetStringValue("jac_d_constant", cd) &&
          opt->SetStringValue("mehrotra_algorithm", yn[mehrotra]);
      Ipopt::ApplicationReturnStatus st = ok ? app->Initialize("") : Ipopt::Invalid_Option;
      if (st != Ipopt::Solve_Succeeded) return std::pair{st, false};
      Ipopt::SmartPtr<QpTnlp> nlp = new QpTnlp(qp, mehrotra);
      st = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(nlp)));
      r.y = nlp->y;
      r.lambda = nlp->lambda_eq;
      if (Ipopt::IsValid(app->Statistics())) r.iterations += app->Statistics()->IterationCount();
      return std::pair{st, nlp->stalled};
    };
    auto [st, stalled] = run(settings.mehrotra, settings.max_seconds);
    if (stalled) {
      const int first = r.iterations;
      st = run(false, std::max(1e-3, settings.max_seconds - seconds_since(t0))).first;
      r.message = " (mehrotra_algorithm stalled after " + std::to_string(first) + " iterations; retried without)";
    }
    r.status = map_status(st);
    r.message = status_name(st) + r.message;
    if (st == Ipopt::Solved_To_Acceptable_Level) r.message += " (acceptable, not optimal, tolerance)";
  } catch (const Ipopt::IpoptException& e) {
    r.status = QpStatus::numerical_error;
    r.message = "Ipopt exception: " + e.Message();
  } catch (const std::exception& e) {
    r.status = QpStatus::numerical_error;
    r.message = std::string("exception: ") + e.what();
  } catch (...) {
    r.status = QpStatus::numerical_error;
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
  const Eigen::Index n = pr.A.cols();
  std::string why;
  if (pr.f.size() != pr.A.rows()) why = "f.size() != A.rows()";
  else if (pr.b.size() != pr.E.rows() || (pr.E.rows() > 0 && pr.E.cols() != n)) why = "E is not b.size() x n";
  else if (!pr.A.allFinite() || !pr.f.allFinite() || !pr.E.allFinite() || !pr.b.allFinite())
    why = "data holds NaN/Inf";
  if (!why.empty()) {
    QpResult r;
    r.status = QpStatus::invalid_problem;
    r.backend = "ipopt";
    r.message = why;
    r.seconds = seconds_since(t0);
    return r;
  }
  SparseQp qp;
  Eigen::MatrixXd AtA = pr.A.transpose() * pr.A;
  AtA = (AtA + AtA.transpose()).eval();  // = 2 A'A, exactly symmetric whatever the GEMM rounding
  qp.H = AtA.sparseView();
  qp.c = -2.0 * pr.A.transpose() * pr.f;
  qp.Aeq = pr.E.sparseView();
  qp.beq = pr.b;
  qp.Ain.resize(0, n);
  qp.lb = Eigen::VectorXd::Zero(n);
  qp.ub = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  QpResult r = solve_qp_ipopt(qp, settings);
  if (r.y.size() == n) r.objective = (pr.A * r.y - pr.f).squaredNorm();
  r.seconds = seconds_since(t0);
  return r;
}

}  // namespace eigenhand::solvers
