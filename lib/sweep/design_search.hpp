// Continuous design search with NLopt: past the grid, over
// the same ratios or any free design parameters within the design's bounds.
// Each evaluation re-closes every candidate of every object at the point
// (like one sweep cell). The default objective is the grid's own measure,
// the normalized stable count (piecewise constant, which DIRECT-L does not
// mind). The other is a smooth surrogate of it: each candidate scores the
// sigmoid of its final unbalanced wrench, 1/(1 + exp((u - u0)/w)), with
// u0 = 5% and w = 2% of the actuator force (a stable grasp, u = 0, scores
// ~0.92; a slip, a pruned grasp, or an unbalanced one whose GWS epsilon is
// below the closing's min_epsilon scores 0), per object normalized by the
// grid's best stable count, averaged over objects. A global derivative-free
// method (DIRECT-L, or CRS2 seeded) finds the basin, a local one (BOBYQA or
// COBYLA) refines from the global best; every evaluation is kept. Measured
// on the SDM hand and the five objects (README, "Design sweeps"): the
// surrogate's optimum had a normalized count of 0.66, the count's 0.90:
// near misses of an object with few stable grasps outweigh the rest.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "lib/sweep/sweep.hpp"

namespace eigenhand::sweep {


struct SearchEvaluation {
  std::string stage;  // global or local
  std::vector<double> x;
  double objective = 0;  // the one optimized (higher is better)
  double average = 0;    // stable counts normalized as the sweep's average
  CellResult cell;       // counts per object (cell = evaluation index)
};

struct SearchResult {
  std::vector<std::string> parameters;
  std::vector<SearchEvaluation> evaluations;
  int best = -1;          // evaluation with the largest objective (first on ties)
  int best_average = -1;  // evaluation with the largest normalized stable count
  std::string message;    // NLopt's return codes per stage
};

// `reference[o]`: object o's normalization (the grid's best stable count; 0
// or less: its candidate count). Throws io::InputError for unknown
// parameters or settings.
SearchResult search_design(const SweepSpec& spec, const std::vector<geometry::Mesh>& meshes,
                           const std::vector<int>& reference, const SearchSettings& s,
                           const std::function<void(const SearchEvaluation&)>& on_evaluation = {});

}  // namespace eigenhand::sweep
