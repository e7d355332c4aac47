// `eigenhand plan` as a library call: eigengrasp planning (thesis ch. 4)
// repeated over runs with seeds seed, seed+1, ...: each run anneals and
// closes its best distinct pre-grasps (plan_grasps); the form-closed grasps
// of every run make one pool, and the form-closed counts their mean and
// sample SD (the thesis' Table 4.1).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lib/planner/grasp_planner.hpp"
#include "lib/sim/object_mesh.hpp"

namespace eigenhand::planner {

// What planning reads besides the design: its eigengrasps, the links'
// geometry and the object.
struct PlanInputs {
  EigengraspFile eigengrasps;
  sim::HandGeometry hand;
  geometry::Mesh object;
  std::string object_name;  // the mesh file's name without its extension
};

// The eigengrasp file (default "": eigengrasps.yaml beside the design; the
// first `dimensions` eigengrasps when > 0), the hand's link geometry and the
// object mesh. Throws io::InputError (FILE:LINE) for a bad eigengrasp file
// or mesh, std::invalid_argument for more dimensions than the file has.
PlanInputs load_plan_inputs(const model::HandModel& model, const std::string& eigengrasps, const std::string& object,
                            int dimensions, const sim::ObjectMeshOptions& mesh);

struct PlanRequest {
  PlannerSettings settings;  // annealing iterations, best count, trace interval, energy
  sim::ClosingSettings closing;
  std::uint64_t seed = 1;  // of the first run
  int runs = 1;
  int threads = 1;  // closing pre-grasps
};

// The potential-quality energy (5.1) as `plan` runs it: the closing's
// friction and prune cones, the design's torque scale `length_scale`, and a
// cooler acceptance (epsilon spans about [-1, 0.5], not Q's [-n, n]).
void use_potential_quality(PlannerSettings& s, const sim::ClosingSettings& closing, double length_scale);

struct PlanRun {
  std::uint64_t seed = 0;
  PlanResult result;
};

struct PlanOutcome {
  std::vector<PlanRun> runs;
  pool::Pool pool;  // the form-closed grasps of every run, in run and rank order
  double mean = 0, sd = 0;  // of the form-closed count over the runs (SD 0 for one run)
  double anneal_seconds = 0, closing_seconds = 0;
};

// Throws std::invalid_argument for invalid settings, before any run.
PlanOutcome run_plan(const model::HandModel& model, const EigengraspFile& eigengrasps, const sim::HandGeometry& hand,
                     const geometry::Mesh& object, const std::string& object_name, const PlanRequest& r);

}  // namespace eigenhand::planner
