// The optimize spec (format eigenhand-optimize/1): which design and pool,
// which parameters are free and within which bounds, the baseline, the
// output folder. Paths are relative to the spec's own folder.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lib/design/design_objectives.hpp"
#include "lib/design/design_problem.hpp"

namespace eigenhand::design {

struct LinearEquality {
  std::map<std::string, double> terms;  // parameter -> coefficient
  double value = 0.0;
  int line = 0;
};

struct WeightedPool {
  std::string path;
  double weight = 1.0;  // every grasp of this pool counts `weight` times in the objective
};

struct OptimizeSpec {
  std::string file;
  std::string design, pool, output;   // pool: the first of `pools`
  std::vector<WeightedPool> pools;    // `pool:` is one pool of weight 1
  std::map<std::string, double> object_weights;  // per object name (grasp.object), multiplies the pool's weight
  DesignObjective objective = DesignObjective::squares;
  ObjectiveSettings objective_settings;
  bool transpose = false;
  std::vector<std::string> free;                               // empty: the design's free parameters
  std::map<std::string, std::pair<double, double>> bounds;     // overrides of the design's bounds
  std::vector<LinearEquality> equalities;
  std::map<std::string, double> baseline;                      // empty: the design's values
  std::optional<double> grasp_force;                           // default: the design's
  // grasp_force: {per_weight: K}: each grasp's total normal force is K times
  // its object's weight (pool key object_mass, g = 9.80665 m/s^2); grasps
  // without a mass keep the design's grasp_force.
  std::optional<double> grasp_force_per_weight;
  double tendon_force = 1.0;
  solvers::Backend backend = solvers::Backend::ipm;  // ipopt: the reference (same optimum to ~1e-11 relative on the shipped pools, 20-50x slower)
  bool strict = false;
  bool geometry_check = true;  // check every pool contact against its link's collision geometry (lib/pool/contact_geometry_check.hpp)
};

// Throws io::InputError (FILE:LINE).
OptimizeSpec load_optimize_spec(const std::string& path);

// No spec file: the design's own free parameters, bounds and baseline, one
// pool, no transposes, output `optimize-<design name>` in the working folder.
OptimizeSpec spec_from_flags(const std::string& design, const std::string& design_name, const std::string& pool);

// Resolves names against the model: free indices, bounds, equalities, the
// linearization point. Throws io::InputError at the spec line of the bad name
// or crossed bound.
DesignSpec resolve_design_spec(const OptimizeSpec& spec, const model::HandModel& m);

// The full parameter vector of the baseline design.
std::vector<double> baseline_values(const OptimizeSpec& spec, const model::HandModel& m);

}  // namespace eigenhand::design
