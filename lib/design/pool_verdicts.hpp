// How many grasps of a pool a design holds: every grasp through the same
// per-grasp equilibrium QP as `eigenhand analyze` (analysis::analyze_pool),
// counted by status per object and in total. Two tension modes, as analyze
// has them: tensions free (unknowns of the QP), or fixed at the design's
// actuator force (`analyze --tendon-force F`).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lib/analysis/equilibrium.hpp"
#include "lib/model/hand_model.hpp"
#include "lib/pool/pool.hpp"

namespace eigenhand::design {

struct StatusCounts {
  int stable = 0, unbalanced = 0, slip = 0, failed = 0;  // failed: solver_failure
  int total() const { return stable + unbalanced + slip + failed; }
  void add(analysis::GraspStatus s);
};

struct PoolVerdicts {
  bool ran = false;   // false: this mode does not apply (note says why)
  std::string note;
  std::optional<double> tendon_force;                             // unset: tensions free
  std::vector<analysis::GraspStatus> status;                      // per grasp, pool order
  std::vector<std::pair<std::string, StatusCounts>> per_object;  // objects in order of first appearance
  StatusCounts total;
};

// The force every actuator of `m` applies, when they all apply the same one
// (else unset, with the reason in *why).
std::optional<double> common_actuator_force(const model::HandModel& m, std::string* why);

// Judges every grasp of `p` with design `m` (its parameter values as loaded).
PoolVerdicts judge_pool(const model::HandModel& m, const pool::Pool& p, std::optional<double> tendon_force, int threads);

}  // namespace eigenhand::design
