// The sweep spec (eigenhand-sweep/1, YAML): which design, which objects and
// how many candidate grasps of each, the grid of design parameters, and the
// closing settings. Paths are relative to the spec file. See
// examples/sweep-sdm4f.yaml for a commented example.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lib/sim/candidates.hpp"

namespace eigenhand::sweep {

struct SweepObject {
  std::string name;  // default: the mesh file's stem
  std::string mesh;
  int count = 400;   // candidates
  double scale = 1.0;  // metres per mesh unit (units: m, mm, cm or in)
};

struct GridAxis {
  std::string parameter;      // a design parameter
  std::vector<double> values; // in order
  int line = 0;               // the spec line of its entry under grid:
  std::vector<int> value_lines = {};  // a list's values: the line of each; a range's: empty
};

// The continuous search after the grid (lib/sweep/design_search.hpp).
struct SearchSettings {
  std::vector<std::string> parameters;             // empty: the grid's axes
  std::vector<std::pair<double, double>> bounds;   // empty: each parameter's min/max in the design
  std::string global = "direct_l";                 // direct_l, crs2 or none
  int global_evaluations = 30;
  std::string local = "bobyqa";                    // bobyqa, cobyla or none
  int local_evaluations = 15;
  std::string objective = "count";  // count (the grid's measure) or surrogate (smooth; see design_search.hpp)
  unsigned seed = 1;                               // CRS2's random seed (nlopt_srand)
  int threads = 1;
  // Where each evaluation is saved as it ends (empty: nowhere). A search run
  // again with the same checkpoint replays the saved evaluations (NLopt asks
  // for the same points when it gets the same answers) and goes on from there.
  std::string checkpoint_dir;
  bool IsValid(std::string* why) const;
};

struct SweepSpec {
  std::string file;  // the spec itself
  std::string design;
  std::vector<std::string> package_path;  // for the design's package:// meshes: set by the caller (--package-path)
  std::vector<SweepObject> objects;
  std::vector<GridAxis> axes;  // 1 or 2; cell k: axis 0 index k / n1, axis 1 index k % n1
  sim::CandidateSettings candidates;  // count unused (per object), threads set by the caller
  std::string output;                 // folder ("" if the spec names none)
  std::optional<SearchSettings> search;  // the spec's search: section, if any
  int cells() const;
  std::vector<double> cell_values(int cell) const;  // one per axis
};

// Checks the grid against the design (at the spec's lines): every axis names
// one of its parameters, and every value lies within that parameter's
// declared [min, max] (a value outside would fail its cell only, the error
// left in the CSV rows). Throws io::InputError.
void check_grid_against_design(const SweepSpec& spec, const model::HandModel& design);

// Throws io::InputError (file, line, reason) on any malformed or unknown entry.
SweepSpec load_sweep_spec(const std::string& path);

// Values from `from` to `to` (inclusive, within 1e-9 of a step) by `step`,
// each computed as from + i * step (no drift), rounded to 12 significant
// digits so that 0.1 + 2 * 0.1 prints as 0.3, and clamped into [from, to].
std::vector<double> grid_values(double from, double to, double step);

}  // namespace eigenhand::sweep
