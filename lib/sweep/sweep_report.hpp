// What a sweep reports: per object, each cell's stable count normalized by
// that object's best cell (thesis §6.4.1: "normalized to a scale of 0 to 1
// through division by the maximum number of grasps found for that object"),
// their mean over objects, and the best cells; as a tidy CSV (one row per
// cell and object, then the cell's average; a failed cell is a row with
// status failed and its message, never dropped) and a JSON summary. Numbers
// in shortest round-trip form: identical inputs give identical files.
#pragma once

#include <string>
#include <vector>

#include "lib/sweep/design_search.hpp"
#include "lib/sweep/sweep.hpp"

namespace eigenhand::sweep {

struct SweepSummary {
  std::vector<std::vector<double>> normalized;  // [cell][object], NaN for failed cells
  std::vector<double> average;                  // [cell], NaN for failed cells
  int best = -1;                                // cell with the largest average (first on ties); -1 if none ok
  std::vector<int> best_per_object;             // [object]: cell with the most stable grasps (first on ties)
  int failed = 0;
};

// `cells` holds every cell of the spec, in cell order.
SweepSummary summarize(const SweepSpec& spec, const std::vector<CellResult>& cells);
std::string sweep_csv(const SweepSpec& spec, const std::vector<CellResult>& cells, const SweepSummary& s);
std::string sweep_json(const SweepSpec& spec, const std::vector<CellResult>& cells, const SweepSummary& s);

// The continuous search: one row per evaluation (stage, point, objective,
// normalized average, stable count per object), and a JSON with the best
// points beside the grid's best cell.
std::string search_csv(const SweepSpec& spec, const SearchResult& r);
std::string search_json(const SweepSpec& spec, const SearchResult& r, const SweepSummary& s);

}  // namespace eigenhand::sweep
