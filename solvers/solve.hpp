// The front door of solvers/: one call per problem kind that chooses the
// backend and owns what happens when it fails (fallbacks, tolerance
// retries), so that callers ask for a backend and read in the result which
// one answered and what was retried (QpResult::fallback,
// BlockQpResult::fallback; empty when the first run stood).
//
// Backends, and the problems each serves:
//   active_set  the per-grasp QP (LsqProblem; active_set_lsq.hpp): small,
//               dense, solved by the million in sweeps and closings
//   ipm         the design QP (BlockQp; block_qp_ipm.hpp): linear in the
//               number of blocks
//   ipopt       both (ipopt_qp.hpp, block_qp_ipopt.hpp): the reference
#pragma once

#include <Eigen/Core>
#include <string>

#include "solvers/active_set_lsq.hpp"
#include "solvers/block_qp.hpp"
#include "solvers/block_qp_ipm.hpp"
#include "solvers/qp_types.hpp"

namespace eigenhand::solvers {

enum class Backend { active_set, ipm, ipopt };
const char* to_string(Backend b);  // "active_set", "ipm", "ipopt"
// The words of the CLI's --backend flags and of an optimize spec's
// `backend:` (to_string's); false for any other word.
bool backend_from_string(const std::string& word, Backend* out);
bool serves_lsq(Backend b);       // active_set, ipopt
bool serves_block_qp(Backend b);  // ipm, ipopt

struct LsqSolveSettings {
  Backend backend = Backend::active_set;
  // active_set only: a run that ends in iteration_limit or numerical_error is
  // solved again by Ipopt. The active set then gets at most 20 n + 1000
  // iterations (n unknowns): on the candidates of `bench candidates` every
  // solve that converged took at most 9.3 n, and the few that reached the
  // default cap (cycling among degenerate contact patches, ~300 unknowns)
  // cost more than the rest of their closing. Ipopt's answer is checked as
  // solve_lsq says; "infeasible" after an active-set iterate that met the
  // equalities is numerical_error (that iterate proves the problem feasible).
  bool fallback_to_ipopt = true;
  ActiveSetSettings active_set;
};

// The per-grasp QP. `warm_start` is read by the active set only
// (solve_lsq_active_set). Ipopt sees the objective scaled to the size of the
// unknowns squared, with tight tolerances (its stopping test is absolute in
// the objective's units, and contact forces are ~0.01 N: unscaled, its own
// stopping error would decide verdicts near a stable tolerance); `objective`
// and `lambda` come back in the problem's own units. Its unknowns are boxed
// (y <= 100 |b|/|E|, which keeps an interior point finite); an answer that
// rests on the box (an optimum held there by a negative reduced cost, or an
// infeasible one's least-violation point) is solved again with the box 100
// times larger, up to 1e8 |b|/|E| (QpResult::fallback says so), and an
// optimum must meet the problem's own reduced-cost conditions, or the status
// is numerical_error. A backend that does not serve this problem gives
// invalid_problem. `reuse` (active set only): see ActiveSetReuse.
QpResult solve_lsq(const LsqProblem& problem, const LsqSolveSettings& settings = {},
                   const Eigen::VectorXd* warm_start = nullptr, ActiveSetReuse* reuse = nullptr);

struct BlockQpSolveSettings {
  Backend backend = Backend::ipm;
  IpmSettings ipm;  // ipm only
};

// The design QP. ipopt: tolerance 1e-12 (acceptable 1e-10) without
// Mehrotra's method, the accurate setting on these small degenerate
// problems; Ipopt's restoration phase fails on some of them, so a failed run
// is repeated once at 1e-10 with Mehrotra's method. ipm: one run. A backend
// that does not serve this problem gives invalid_problem.
BlockQpResult solve_block_qp(const BlockQp& qp, const BlockQpSolveSettings& settings = {});

}  // namespace eigenhand::solvers
