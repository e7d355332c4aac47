// `eigenhand optimize` as a library call: load the spec's pools (weighted,
// with transposes), build the global design problem, solve it with the
// spec's objective, and judge every grasp of the pool with the baseline and
// with the optimum by the same per-grasp analysis as `eigenhand analyze`
// (both tension modes), so that a designer sees how many grasps each holds.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "lib/design/design_objectives.hpp"
#include "lib/design/design_problem.hpp"
#include "lib/design/optimize_spec.hpp"
#include "lib/design/pool_verdicts.hpp"
#include "lib/model/hand_model.hpp"
#include "lib/pool/pool.hpp"

namespace eigenhand::design {

struct OptimizeSettings {
  int threads = 1;                                // per-grasp verdicts in parallel
  std::function<void(const std::string&)> log;   // one line per stage (may be empty)
};

// Which of the two designs, and which tension mode, a verdict is of.
enum VerdictDesign { kBaseline = 0, kOptimized = 1 };
enum VerdictMode { kTensionFree = 0, kAtActuatorForce = 1 };

struct OptimizeOutcome {
  std::string spec_file;
  model::HandModel model;
  pool::Pool pool;                    // every pool of the spec, then the transposes
  std::vector<double> weight;         // per pool grasp: pool weight x object weight
  DesignSpec spec;
  DesignProblem problem;              // unweighted by the objective's rounds
  DesignObjective objective = DesignObjective::squares;
  std::vector<ObjectiveRound> rounds; // squares: one; norms: one; reweighted: each round
  int chosen_round = 0;               // the round whose solution is `solution`
  DesignSolution solution;
  std::string backend;
  Eigen::VectorXd baseline_p;              // free parameters of the baseline
  std::vector<double> baseline_values;     // full parameter vectors, as the exported design writes them
  std::vector<double> optimized_values;
  std::vector<double> baseline_residual;   // per block, N m
  std::vector<double> optimized_residual;  // per block, N m (re-solved per grasp at the optimum)
  PoolVerdicts verdicts[2][2];             // [VerdictDesign][VerdictMode]
  std::vector<std::vector<StatusCounts>> round_counts;  // per round: [mode] totals of that round's design
  std::vector<std::string> warnings;
  // The pools' loader warnings (pool::Pool::warnings, FILE:LINE: text);
  // also the first entries of `warnings`, which the result files list.
  std::vector<std::string> pool_warnings;
  double grasp_force_per_weight = 0.0;  // K of grasp_force: {per_weight: K}; 0: unused
  bool solved() const { return solution.solver.status == solvers::QpStatus::optimal; }
};

// Throws io::InputError on bad input (FILE:LINE). A solver that does not
// reach an optimum is a status (outcome.solved() false), with no verdicts.
OptimizeOutcome optimize(const OptimizeSpec& spec, const model::HandModel& model, const OptimizeSettings& settings = {});

// The stable count that ranks designs: at the actuator force where the
// design has one, else with the tension free.
int primary_stable(const OptimizeOutcome& o, VerdictDesign d);

}  // namespace eigenhand::design
