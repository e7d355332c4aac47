// Every call into Ipopt (see ipopt_backend.hpp): Ipopt's view of a SparseQp
// and the runs of its application. Compiled twice: into the library
// eigenhand_ipopt_linked, and into the module the CLI loads
// (cmake/backends.cmake); the table is found under the C name
// eigenhand_ipopt_backend in both.
#include "solvers/ipopt_backend.hpp"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace eigenhand::solvers {
namespace {

using Ipopt::Index, Ipopt::Number;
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

QpResult solve(const SparseQp& qp, const IpoptSettings& settings, std::chrono::steady_clock::time_point t0) {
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
      st = run(false, std::max(1e-3, settings.max_seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count())).first;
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
  return r;
}

const IpoptBackend kTable{solve};
}  // namespace

#ifndef EIGENHAND_BACKEND_MODULE
// Linked in: the table itself. (The CLI defines ipopt_backend() as the loaded
// module's table instead, tools/eigenhand/backend_modules.cpp.)
const IpoptBackend& ipopt_backend() { return kTable; }
#endif

}  // namespace eigenhand::solvers

extern "C" __attribute__((visibility("default"))) const eigenhand::solvers::IpoptBackend* eigenhand_ipopt_backend() { return &eigenhand::solvers::kTable; }
