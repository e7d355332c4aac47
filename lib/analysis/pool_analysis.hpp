// Equilibrium analysis of every grasp of a pool, in parallel over grasps
// with one workspace per thread; results come back in pool order, so the
// output does not depend on the thread count.
#pragma once

#include <functional>
#include <vector>

#include "lib/analysis/equilibrium.hpp"
#include "lib/pool/pool.hpp"

namespace eigenhand::analysis {

struct PoolAnalysisSettings {
  EquilibriumSettings equilibrium;
  int threads = 1;
  std::function<void(std::size_t done, std::size_t total)> progress;  // from the calling thread (parallel_for), may be empty
};

std::vector<EquilibriumResult> analyze_pool(const model::HandModel& m, const pool::Pool& p,
                                            const PoolAnalysisSettings& s);

}  // namespace eigenhand::analysis
