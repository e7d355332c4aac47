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

// The lines a sweep prints as it goes. Start: "sweep SPEC: N cells x M
// candidates (K objects), T thread(s)[ x R ranks]" (ranks 0: one process).
std::string sweep_start_text(const SweepSpec& spec, const std::string& spec_file, int threads, int ranks);
// "rank 0: C cells computed, R resumed from DIR in S s".
std::string sweep_share_text(const SweepRun& run, const std::string& cells_dir, double seconds);
// The cell count, the failures, the best cell overall and per object (and,
// for the thesis' torque x stiffness grid, the thesis' own best).
std::string sweep_summary_text(const SweepSpec& spec, const std::vector<CellResult>& cells, const SweepSummary& s);
// One search evaluation: stage, index, point, objective and average.
std::string search_evaluation_text(const SearchEvaluation& e);
// The search's best average beside the grid's best ("" if none).
std::string search_summary_text(const SearchResult& r, const SweepSummary& s);

}  // namespace eigenhand::sweep
