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
//   K_j = G_j (D + delta_x I)^-1 G_j' + diag(0, I/2),  G_j = [Aeq_j; M_j],
// whose Cholesky factor gives a P x P Schur contribution B_j' (K_j^-1)_ww B_j.
// The shared system (Schur sum + bound barrier terms, bordered by C) is solved
// by two small Choleskys; the blocks are back-substituted independently.
//
// Presolve, per block (rank tests relative, 1e-10; the planar design blocks
// have exact dependencies at ~1e-16 and genuine ones above 1e-5):
// 1. Aeq rows that a rank-revealing QR finds dependent (solvers/presolve.hpp)
//    are dropped after checking that they agree with the rest (else
//    infeasible); a block marked QpBlock::independent_rows is not tested again.
// 2. The residual rows are reduced against Aeq: on {Aeq x = beq} every x has
//    Q Q' x = x_ln (Q an orthonormal basis of the row space of Aeq, x_ln the
//    least-norm solution), so M x = M x_ln + M (I - Q Q') x. Where M (I - Q Q')
//    has short rank, the block's rows become U' (M (I - Q Q') x - B p -
//    (a - M x_ln)), U orthogonal from a rank-revealing QR, rows below the rank
//    exactly zero: the same objective on the feasible set, and [Aeq; M] of
//    full row rank. Without it, a joint torque row that is a combination of
//    the in-plane wrench rows (or a joint with no contact beyond it) leaves a
//    pivot of K exactly 1/2 under a diagonal ~1/mu, lost to rounding as
//    mu -> 0: the Cholesky of K fails ("a block matrix failed to factor").
//
// Factorizations never fail on a merely singular K (numerical_error only on
// NaN/Inf): the Cholesky of K_j raises a residual-row pivot below 1/2 to 1/2
// (in exact arithmetic it is >= 1/2, a Schur complement of G D^-1 G' +
// diag(0, I/2)) and an equality-row pivot below 1e-8 of its diagonal entry to
// that (dynamic regularization of the pivots that are too small only, as in
// Altman & Gondzio 1999: degenerate vertices, where the positive x do not span
// the rows of Aeq, and the Aeq rows that are dependent on the support, e.g.
// out-of-plane force and torque rows of a planar grasp). The shared H and T
// pivots are floored at their barrier/regularization terms, which they exceed
// in exact arithmetic. There is no other dual regularization: a fixed one
// scaled by the first K grows with a poor start (z ~ 0 gives K ~ 1e14) and its
// error in Aeq dx = -residual stalls primal feasibility. Primal delta_x =
// 1e-12 (mean z / mean x at the start) on x caps (D + delta_x)^-1 so K stays
// factorizable as mu -> 0; delta_p = 1e-12 (1 + max diag S) on p; 1e-13
// (relative) on the C multipliers. Residuals are always those of the
// unregularized problem, so regularization only perturbs Newton directions,
// never the accepted point. One step of iterative refinement of the whole
// Newton system per iteration removes the ~1e-10 rounding that D^-1 ~ 1e12
// leaves in the primal rows; it is skipped where that error is below 1e-6 of the residual the
// step is to remove (the early iterations, where it is ~1e-15 against ~1e-3).
// The shared bound multipliers start at mu0 / slack plus 1% of the largest entry of the
// objective's gradient in p, as the blocks' z are shifted by 1% of their gradient M'w.
//
// Stopping (all relative, each <= tolerance): primal max-residual /
// (1 + largest |beq|, |a|, |d|, finite bound); dual max-residual / (1 +
// largest multiplier); gap = (sum of the complementarity products x_i z_i and
// of the bound slack pairs + sum |multiplier| |primal residual| + sum
// |iterate| |dual residual|), a bound on the objective error, divided by
// max(objective, 1e-6 starting objective): the objective is accurate to the
// tolerance relative to itself (the design objectives are ~1e-6..1 in scaled
// units: an absolute gap would leave 1e-4 relative errors), and an optimum
// below 1e-6 of the starting objective counts as zero. If that cannot be
// reached (rounding; e.g. tolerance 1e-14), the best iterate whose three
// measures are <= 100 tolerance is returned as optimal once 5 further
// iterations bring nothing better, with "acceptable" in the message; with no
// such iterate, 30 iterations without halving the largest measure end in
// numerical_error.
// Infeasibility is only claimed with a Farkas certificate built from the
// diverging multipliers once the primal residual stalls (a block whose
// {Aeq x = beq, x >= 0} is empty, or an empty {bounds, C p = d}): the problem
// decouples so that these are the only ways to be infeasible.
// The problem is not rescaled: data of very different magnitudes (forces in
// kN next to lengths in m) should be scaled by the caller. The message ends
// with how many blocks the presolve reduced and how many pivots were raised.
//
// Threads: blocks are processed in fixed chunks of 16 (for P > 64, enough blocks per chunk for at
// most 32 chunks, so that the dense per-chunk Schur sums stay within 32 P x P matrices) whose partial sums are
// reduced in chunk order, so the result is bitwise identical for any
// `threads`. Never throws; statuses as in qp_types.hpp; the KKT measures in
// the result come from evaluate_block_solution, as for Ipopt.
#pragma once

#include <string>

#include "solvers/block_qp.hpp"

namespace eigenhand::solvers {

// How the shared Newton system in the parameters is solved. dense_schur: the
// Schur complement S = sum_j W_j' W_j as a dense P x P matrix, one dense
// Cholesky (cost per iteration ~ blocks * k_j P^2 + P^3 / 3). sparse_cholmod:
// S assembled on its sparsity pattern (block j touches only the parameters
// its B_j has nonzero columns for: per-grasp design variables, local
// parameters) and factored by CHOLMOD (solvers/sparse_cholesky.hpp), pattern
// analysed once (cost ~ blocks * k_j c_j^2, c_j the block's parameters, plus
// the sparse factor). automatic: sparse_cholmod when P >= kSparseMinParams and
// at most kSparseMaxFill of S's entries are structurally nonzero, else
// dense_schur. The result's `kkt` says which ran; the two agree to rounding.
enum class KktSolve { automatic, dense_schur, sparse_cholmod };
const char* to_string(KktSolve k);  // "automatic", "dense_schur", "sparse_cholmod"
constexpr int kSparseMinParams = 100;
constexpr double kSparseMaxFill = 0.1;

struct IpmSettings {
  KktSolve kkt = KktSolve::automatic;
  int max_iterations = 200;  // Newton steps (>= 1)
  double tolerance = 1e-10;  // relative KKT tolerance (see above), in (0, 1)
  double max_seconds = 600;  // wall clock; exceeded -> iteration_limit
  int threads = 1;           // std::thread workers over blocks, 1..256
  // One refinement pass in every iteration; by default only where the direction's error in the
  // linearized rows exceeds 1e-6 of the residual it is to remove (the plain path, for tests).
  bool refine_every_step = false;
  bool IsValid(std::string* why) const;
};

BlockQpResult solve_block_qp_ipm(const BlockQp& qp, const IpmSettings& settings = {});

}  // namespace eigenhand::solvers
