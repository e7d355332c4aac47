// Structure-exploiting primal-dual interior-point backend for BlockQp
// (block_qp.hpp), in time and memory linear in the number of blocks.
//
// Formulation (the same one Ipopt sees in solve_block_qp_ipopt): residual
// variables r_j = M_j x_j - B_j p - a_j, objective sum_j r_j' r_j (Hessian 2 I
// on r, 0 on x and p), equalities Aeq_j x_j = beq_j, M_j x_j - B_j p - r_j = a_j,
// C p = d, bounds x_j >= 0 and, for every finite bound on p, a slack:
// p - s_l = p_lower, p + s_u = p_upper, s >= 0 (so p may start outside a
// zero-width box).
//
// Method: Mehrotra's predictor-corrector and starting point (Nocedal & Wright, Numerical
// Optimization, 2nd ed., 16.6 and 14.2; S. Wright, Primal-Dual Interior-Point
// Methods, ch. 10) with one step length for primal and dual variables (N&W
// 16.6: separate lengths break dual feasibility of a QP). Each Newton system is
// an arrowhead; per block, x_j (barrier diagonal D = Z/X) and r_j are
// eliminated, leaving a (e_j + r_j)-square SPD matrix
//   K_j = G_j (D + delta_x I)^-1 G_j' + diag(delta_d I, I/2),  G_j = [Aeq_j; M_j],
// whose Cholesky factor gives a P x P Schur contribution B_j' (K_j^-1)_ww B_j.
// The shared system (Schur sum + bound barrier terms, bordered by C) is solved
// by two small Choleskys; the blocks are back-substituted independently.
//
// Rank-deficient Aeq_j: a presolve drops the rows a rank-revealing QR finds
// dependent (relative 1e-10) after checking that they agree with the rest
// (else infeasible). Regularization (as in regularized IPMs, Friedlander &
// Orban 2012; Altman & Gondzio 1999), for near-dependence and rounding:
// dual delta_d = 1e-13 (1 + max diag Aeq D^-1 Aeq' at the first iteration) on
// the block equality multipliers, raised x100 (up to 4 times, then for that
// iteration to 1e-12 .. 1e-6 of the current diagonal) for a Cholesky that
// fails (degenerate vertices); primal delta_x = 1e-12 (mean z / mean x at the start) on x,
// which caps (D + delta_x)^-1 so K stays factorizable as mu -> 0; primal
// delta_p = 1e-12 (1 + max diag S) on p; dual 1e-13 (relative) on the C
// multipliers. The scales are fixed, not tied to the current D: a delta
// growing like 1/mu would perturb the step by delta * step and stall
// feasibility. Residuals are always those of the unregularized problem, so the
// regularization only perturbs Newton directions, never the accepted point.
// One step of iterative refinement of the whole Newton system per iteration
// removes the ~1e-10 rounding that D^-1 ~ 1e12 leaves in the primal rows.
//
// Stopping (all relative, each <= tolerance): primal max-residual /
// (1 + largest |beq|, |a|, |d|, finite bound); dual max-residual / (1 +
// largest multiplier); complementarity max(sum x_i z_i / (1 + objective),
// max x_i z_i / (1 + objective / blocks)), slack pairs of p included.
// Infeasibility is only claimed with a Farkas certificate built from the
// diverging multipliers once the primal residual stalls (a block whose
// {Aeq x = beq, x >= 0} is empty, or an empty {bounds, C p = d}): the problem
// decouples so that these are the only ways to be infeasible.
// The problem is not rescaled: data of very different magnitudes (forces in
// kN next to lengths in m) should be scaled by the caller.
//
// Threads: blocks are processed in fixed chunks of 16 whose partial sums are
// reduced in chunk order, so the result is bitwise identical for any
// `threads`. Never throws; statuses as in qp_types.hpp; the KKT measures in
// the result come from evaluate_block_solution, as for Ipopt.
#pragma once

#include <string>

#include "solvers/block_qp.hpp"

namespace eigenhand::solvers {

struct IpmSettings {
  int max_iterations = 200;  // Newton steps (>= 1)
  double tolerance = 1e-10;  // relative KKT tolerance (see above), in (0, 1)
  double max_seconds = 600;  // wall clock; exceeded -> iteration_limit
  int threads = 1;           // std::thread workers over blocks, 1..256
  bool IsValid(std::string* why) const;
};

BlockQpResult solve_block_qp_ipm(const BlockQp& qp, const IpmSettings& settings = {});

}  // namespace eigenhand::solvers
