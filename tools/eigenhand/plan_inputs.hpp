// What `eigenhand plan` and `plan --interactive` share: their options, the
// loaded design, eigengrasps, hand geometry and object, and formatting.
#pragma once

#include <string>
#include <vector>

#include "lib/geometry/mesh.hpp"
#include "lib/model/hand_model.hpp"
#include "lib/planner/eigengrasps.hpp"
#include "lib/pool/pool.hpp"
#include "lib/sim/closing.hpp"
#include "lib/io/output_plan.hpp"
#include "tools/eigenhand/closing_options.hpp"

namespace eigenhand::cli {

struct PlanOptions {
  ClosingOptions common;
  std::string object, output, eigengrasps, csv, trace, energy = "contact-distance";
  long trace_every = 1000;
  long iterations = 70000;
  std::uint64_t seed = 1;
  int runs = 1;
  int best = 20;
  int threads = 1;
  int dimensions = 0;  // the first K eigengrasps of the file; 0: all
  bool quiet = false;
  // --interactive (thesis ch. 5)
  bool interactive = false;
  std::string input;                 // operator stream CSV
  double iterations_per_second = 5000;
  double duration = -1;
  int candidates_per_run = 3;
  long restart_every = 2000;
  std::vector<double> approach = {0, 0, 1};
  double cone_distance = 0.15, cone_angle_deg = 30;
};

struct Loaded {
  model::HandModel model;
  planner::EigengraspFile eigengrasps;
  sim::HandGeometry hand;
  geometry::Mesh object;
  std::string object_name;
};

// The design (with --set overrides), its eigengrasps (default: beside the
// design; the first `dimensions` of them when > 0), its link geometry and the
// object (an open or inside-out one only with allow_open_mesh: load_object;
// its coordinates times mesh_scale give metres). package:// mesh paths of the
// design resolve through package_path (--package-path).
Loaded load_inputs(const std::string& design, const std::vector<std::string>& set, const std::string& eigengrasps,
                   const std::string& object, int dimensions = 0, bool allow_open_mesh = false,
                   const std::vector<std::string>& package_path = {}, double mesh_scale = 1.0);

// The links that touch, each once, in the model's link order, space-separated
// (one CSV cell: link names hold no spaces or commas, the design loader's rule).
std::string contact_links(const model::HandModel& model, const std::vector<pool::Contact>& contacts);

std::string fixed(double v, int digits = 3);  // %.*f
std::string general(double v);               // %.6g

// `plan --interactive --input STREAM.csv` (plan_interactive.cpp).
int run_plan_interactive(const PlanOptions& o);

// Declares the run's inputs (design, eigengrasps, object, the operator
// stream of --interactive) and its outputs (--csv, --output, and --trace
// without --interactive) to `plan`, before any work.
void declare_plan_files(io::OutputPlan& plan, const PlanOptions& o, const Loaded& in);

}  // namespace eigenhand::cli
