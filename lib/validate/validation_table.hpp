// The thesis' Table 6.1 as a pipeline (`eigenhand validate --table`): every
// candidate grasp of each object is closed quasistatically (sim::
// run_candidates, with the object's weight as extra loads of the final QP)
// and the touched ones are rolled out in MuJoCo (run_rollout). The result
// holds every row and the per-object times; ranking and the tables are the
// reporter's (tools/eigenhand/validate_table.cpp).
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "lib/geometry/mesh.hpp"
#include "lib/model/hand_model.hpp"
#include "lib/sim/candidates.hpp"
#include "lib/validate/mjcf_export.hpp"
#include "lib/validate/mujoco_rollout.hpp"

namespace eigenhand::validate {

struct TableObject {
  std::string name;     // the label of its rows
  geometry::Mesh mesh;  // metres, the object's frame
};

struct TableSettings {
  sim::CandidateSettings candidates;  // count, threads, closing (the weight loads are added per object)
  MjcfSettings mjcf;
  RolloutSettings rollout;
  double density = 500.0;  // kg/m^3
  // Called from the calling thread: phase ("quasistatic NAME", "mujoco NAME"),
  // work done and total; each phase ends with done == total.
  std::function<void(const std::string&, std::size_t, std::size_t)> progress;
};

struct TableRow {
  std::string object;
  sim::CandidateResult q;  // q.seconds: closing and analysis from the approach's end
  double approach_seconds = 0;
  bool touched = false;
  RolloutResult r;  // touched rows only
  // The stiffness quality of the final QP (sim::candidate_stiffness: the
  // smallest eigenvalue of K in the scaled metric, N/m); NaN unless stable.
  double stiffness = std::numeric_limits<double>::quiet_NaN();
  // Set by the reporter's rankings: among the best by analysis, and by the
  // loaded analysis along all six directions and along +z.
  bool top = false;
  bool top_loaded_six = false, top_loaded_lift = false;
};

struct TableObjectResult {
  std::string name;
  double weight = 0;  // N
  int pieces = 0;     // convex pieces of its MuJoCo model
  double approach_seconds = 0, quasistatic_seconds = 0, mujoco_seconds = 0;  // wall time
};

struct ValidationTable {
  std::vector<TableRow> rows;                // objects in order, candidates in pose order
  std::vector<TableObjectResult> objects;    // in order
};

// Throws std::invalid_argument on bad settings and std::runtime_error when a
// rollout fails (naming the candidate).
ValidationTable run_table(const model::HandModel& m, const std::vector<TableObject>& objects, const TableSettings& s);

}  // namespace eigenhand::validate
