// Objectives of the design optimization beyond the thesis's sum of squared
// residuals, each solved as a sequence of the same convex QP with per-grasp
// weights (design_problem.hpp, reweighted_problem):
//
// - norms: the sum over grasps of the residual norms, sum_j ||r_j||, which
//   drives many grasps to exactly zero residual rather than all to small
//   ones. Solved in its smoothed form f_eps = sum_j sqrt(||r_j||^2 + eps^2)
//   by majorization-minimization: sqrt(s^2 + eps^2) is concave in s^2, so
//   its tangent at the current residual s_k bounds it from above, and the
//   weighted squares problem with w_j = 1 / sqrt(s_k^2 + eps^2) is that
//   bound's minimizer. Every step therefore lowers f_eps (monotone), and
//   since ||r|| <= sqrt(||r||^2 + eps^2) <= ||r|| + eps, the smoothed
//   optimum is within n * eps of the norms optimum (n grasps): the stated
//   gap. Steps stop when f_eps falls by less than `tolerance` (relative).
// - reweighted: iteratively reweighted norms toward the most balanced
//   grasps: round 0 is the squares optimum; round k solves the weighted
//   norms problem with w_j = 1 / (r_j + eps) at round k-1's residuals, which
//   pushes grasps already near balance to exact balance and gives up on
//   the hopeless ones. The caller counts each round's stable grasps and
//   keeps the round with the most (never fewer than round 0's).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lib/design/design_problem.hpp"

namespace eigenhand::design {

enum class DesignObjective { squares, norms, reweighted };
const char* to_string(DesignObjective o);
std::optional<DesignObjective> objective_from_string(const std::string& s);

struct ObjectiveSettings {
  double epsilon = 1e-4;    // smoothing and reweighting eps, relative to the torque scale (delta * length_scale)
  double tolerance = 1e-7;  // norms: stop when f_eps decreases by less than this, relative
  int max_steps = 60;       // norms: majorization steps at most
  int rounds = 5;           // reweighted: rounds, round 0 (squares) included
  int round_steps = 1;      // reweighted: majorization steps per round at most (from the last round's optimum)
};

struct ObjectiveRound {
  int round = 0;
  int steps = 0;                // weighted squares solves in this round
  DesignSolution solution;      // grasp_residual: unweighted, N m
  double sum_of_squares = 0.0;  // (N m)^2
  double sum_of_norms = 0.0;    // N m
  double smoothed = 0.0;        // f_eps of the round's own weights (norms), N m
  double seconds = 0.0;
};

// Minimizes the weighted sum of residual norms sum_j v_j ||r_j|| (v = the
// problem's block weights) as above, from the squares optimum. The last
// solution is returned; status not optimal if a step's solve failed.
ObjectiveRound solve_norms(const DesignProblem& problem, solvers::Backend backend, const ObjectiveSettings& s);

// The reweighted rounds; `on_round` sees each as it ends.
std::vector<ObjectiveRound> solve_reweighted(const DesignProblem& problem, solvers::Backend backend, const ObjectiveSettings& s,
                                             const std::function<void(const ObjectiveRound&)>& on_round = {});

}  // namespace eigenhand::design
