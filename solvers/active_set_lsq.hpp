// Dense active-set solver for the nonnegative least-squares QP with equalities
//
//   minimize ||A y - f||^2   subject to   E y = b,   y >= 0.
//
// Why hand-written: the per-grasp equilibrium QP has tens to about a hundred
// unknowns and is solved by the million in sweeps. Ipopt (our reference, see
// ipopt_qp.hpp) costs milliseconds of fixed overhead per solve, and Debian 12
// packages no small dense QP library (qpOASES, OSQP, ProxSuite, quadprog are
// absent; see docs/building.md). Eigen 3.4 as packaged has no
// NNLS module either. The tests check this solver against Ipopt.
//
// Method: the passive-set method of Lawson and Hanson (Solving Least Squares
// Problems, 1974, ch. 23, algorithm NNLS), generalized to carry equality
// constraints:
//   phase 1  Lawson-Hanson NNLS on ||E y - b||: a feasible y, or the least
//            equality residual when none exists (status infeasible);
//   phase 2  from that feasible y, the same passive-set iteration on
//            ||A y - f||, where every subproblem keeps E y = b by working in
//            the null space of the passive columns of E (QR), and takes the
//            minimum-norm step, so rank-deficient subproblems (the objective
//            here has rank 6 while y has ~100 entries) stay well defined.
// Reduced costs mu = grad - E' lambda decide which bound to release (the
// most negative; of those within the pricing tolerance of it, the lowest
// index, so that rounding does not break exact ties); between
// two decreases of the objective each bound may enter once (one that cannot
// enter, or enters without a decrease, is skipped until the next one), so
// the method never cycles on degenerate ties and stops with a status.
#pragma once

#include <memory>
#include <string>

#include "solvers/qp_types.hpp"

namespace eigenhand::solvers {

struct ActiveSetSettings {
  // Passive-set steps over both phases. The closing's largest per-grasp QPs
  // (500-730 generator columns: many soft contacts, 8-edge cones) need 1,100-
  // 3,100 steps at about 10 us each; at the old limit of 1,000 they fell back
  // to Ipopt, which took 0.15-3.2 s apiece (measured on the sweep's cells at
  // torque ratio 0.8). 20,000 steps cost at most ~0.2 s.
  int max_iterations = 20000;
  // Equality residual accepted as feasible: abs + rel * ||b||_inf
  // (feasibility_tolerance).
  double feasibility_abs = 1e-12;
  double feasibility_rel = 1e-9;
  double feasibility_tolerance(const Eigen::VectorXd& b) const {
    return feasibility_abs + feasibility_rel * (b.size() ? b.cwiseAbs().maxCoeff() : 0.0);
  }
  // Dual (reduced-cost) tolerance, relative to the gradient scale.
  double optimality_rel = 1e-10;
  // Phase 2 releases no bound whose column of E lies clearly outside the
  // span of the passive columns' (its part outside that span above 1e-8 of
  // its norm, the span's rank certified): E y = b then holds the bound at
  // zero, so its step is zero in exact arithmetic and the plain method tries
  // it only to take it out again (with a step of rounding noise). Set, the
  // descent follows the plain method's path in exact arithmetic without
  // those trials; the optimum's objective is the same, its y and the
  // residual within rounding of the plain method's (the closing's
  // contact-event QPs, where most trials are of such bounds).
  bool skip_outside_span = false;
  // A pricing whose step changed nothing (y and the passive set the same,
  // bit for bit) is reused by the next one: the same numbers as computing
  // it again (false: computed again, the plain path the tests compare with).
  bool reuse_unchanged_pricing = true;
  bool IsValid(std::string* why) const;
};


// `warm_start`: a start point (size n, finite, >= 0; otherwise ignored).
// Feasible (E y = b within the settings' tolerance, e.g. the solution of a
// problem with the same E and b and another f: the closing's loaded QPs), it
// replaces phase 1 and phase 2 starts there. Infeasible (the forces of the
// previous contact event, padded for the new contacts), phase 1 starts
// there. The optimum's objective is the same from any start; y, when not
// unique, may differ.
//
// What a solve derives from A and E alone (that they are finite, their rows
// laid out for the pricing, the objective's largest entry, the solver's
// storage) can be kept for the next solve: a grasp analysed under several
// external wrenches solves QPs that differ only in f (the closing's loaded
// QPs and load capacities). Pass the same ActiveSetReuse to each; it checks
// A and E against the ones it derived from, bit for bit, at every solve and
// derives anew when they differ. The results are those of solves without it,
// bit for bit. One per thread: a solve writes into it.
class ActiveSetReuse {
 public:
  ActiveSetReuse();
  ~ActiveSetReuse();
  ActiveSetReuse(const ActiveSetReuse&) = delete;
  ActiveSetReuse& operator=(const ActiveSetReuse&) = delete;
  struct Derived;
  Derived& derived(const LsqProblem& problem);  // the solver's use: matched or derived anew
  int derivations() const;                      // how many times it derived (tests)

 private:
  std::unique_ptr<Derived> d_;
};

QpResult solve_lsq_active_set(const LsqProblem& problem, const ActiveSetSettings& settings = {},
                              const Eigen::VectorXd* warm_start = nullptr, ActiveSetReuse* reuse = nullptr);

}  // namespace eigenhand::solvers
