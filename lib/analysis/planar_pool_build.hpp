// `eigenhand pool build-planar` as a library call: the grasps of a planar
// hand on planar objects (lib/pool/planar_builder.hpp), each closing kept
// when it is form-closed (lib/analysis/form_closure.hpp: a null object
// wrench with unit total normal force inside the friction cones), optionally
// with each kept grasp's transpose (lib/pool/transpose.hpp), rendered as an
// eigenhand-pool/1 pool with a comment per grasp, and checked to read back.
#pragma once

#include <functional>
#include <string>

#include "lib/model/hand_model.hpp"
#include "lib/pool/pool.hpp"

namespace eigenhand::analysis {

struct BuildPlanarRequest {
  std::string objects_file;  // eigenhand-objects/1
  std::string output;        // the pool file it is meant for (its header names it; read back beside it)
  std::string design_arg;    // the design as given, for the header
  bool transpose = false;    // also each kept grasp's transpose
  bool keep_all = false;     // keep grasps that are not form-closed too
  bool check_geometry = true;  // the read-back's contact-on-the-link check
  int friction_edges = 8;
  // Called with the report before a run that keeps no grasp is refused.
  std::function<void(const std::string&)> refused;
};

struct BuildPlanarOutcome {
  pool::Pool pool;        // the grasps kept, then their transposes
  std::string text;       // the pool file
  std::string report;     // placements, rejected closings, open grasps, kept counts
  int placements = 0, rejected = 0, open = 0, pinches = 0, envelopes = 0, palm = 0;
  int kept = 0, transposed_open = 0;
};

// Throws io::InputError (FILE:LINE) for a bad objects file, a placement the
// builder refuses, a transpose that would reuse an id, and when no grasp is
// left (nothing written); std::runtime_error if the text would not read back.
BuildPlanarOutcome run_build_planar(const model::HandModel& m, const BuildPlanarRequest& r);

// The least ||W G y|| as the report prints it ("< 1e-12" below rounding noise, else %.3g).
std::string residual_text(double r);

}  // namespace eigenhand::analysis
