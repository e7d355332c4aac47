// Ipopt (interior point, MUMPS) backend of the QP interface in qp_types.hpp.
// Meant for the large sparse global QP and as a reference in tests; every solve
// pays ~4 ms of fixed Ipopt set-up, so the many small per-grasp QPs belong to
// active_set_lsq.
#pragma once

#include <limits>
#include <string>

#include "solvers/qp_types.hpp"

namespace eigenhand::solvers {

struct IpoptSettings {
  int max_iterations = 3000;
  double tolerance = 1e-10;          // Ipopt "tol"
  double acceptable_tolerance = 1e-6;  // Ipopt "acceptable_tol": accepted after acceptable_iterations there
  int acceptable_iterations = 15;      // Ipopt "acceptable_iter" (0: never stop at the acceptable level)
  // solve_lsq_ipopt only: y <= this. An interior-point method drifts along an
  // unbounded set of optima (e.g. a grasp balanced for any tendon force above
  // some value); a finite box keeps its iterates and its answer finite.
  double variable_upper_bound = std::numeric_limits<double>::infinity();
  int print_level = 0;               // Ipopt print_level (0 = silent)
  bool constant_derivatives = true;  // hessian_constant, jac_c_constant, jac_d_constant = yes
  bool mehrotra = true;              // mehrotra_algorithm yes (only valid for convex QPs)
  double max_seconds = 600;          // max_cpu_time (Ipopt measures CPU, not wall, time)
  bool IsValid(std::string* why) const;
};

// Sparse convex QP (see SparseQp). Ain may have zero rows. H must be symmetric
// (checked to a relative 1e-10) and positive semidefinite (not checked).
// Invalid settings, sizes that disagree or NaN/Inf data give invalid_problem
// without calling Ipopt. `lambda` holds the multipliers of the Aeq rows with
// H y + c = Aeq' lambda - Ain' nu + z, nu >= 0, z the bound multipliers.
// `y` is empty when Ipopt returned no point. Never throws, except
// std::runtime_error where Ipopt is a module that cannot be loaded (the
// CLI's, cmake/backends.cmake).
//
// Mehrotra mode cannot detect infeasibility (it stalls or diverges); such a run
// is stopped after 10 iterations without progress in the constraint violation
// and repeated once without Mehrotra, which the message then says. At a
// degenerate optimum (bound active with zero multiplier) y is only accurate to
// about sqrt(tolerance); the objective stays accurate to ~tolerance.
// More equality rows than variables: Ipopt refuses (numerical_error,
// "Not_Enough_Degrees_Of_Freedom"); solve_lsq_ipopt works around it.
QpResult solve_qp_ipopt(const SparseQp& qp, const IpoptSettings& settings = {});

// min ||A y - f||^2, E y = b, y >= 0, solved as the SparseQp over (y, r)
// minimizing r'r with E y = b, A y - r = f (r free; a sparse Hessian where
// the direct H = 2 A'A is dense). `objective` is ||A y - f||^2 and `lambda` satisfies
// 2 A'(A y - f) = E' lambda + mu, mu >= 0. When E has more rows than columns,
// Ipopt sees a maximal independent subset of them (the others get lambda 0) and
// a violated dropped row makes the result infeasible.
QpResult solve_lsq_ipopt(const LsqProblem& problem, const IpoptSettings& settings = {});

}  // namespace eigenhand::solvers
