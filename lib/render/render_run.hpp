// `eigenhand render` as a library call: from one source (a pool grasp or a
// whole pool, the JSON `simulate --json` wrote, a row of `plan --csv`, or the
// hand at rest) to the scene and its SVG pictures: one grasp in four views, a
// contact sheet of a pool, or the frames of a closing trace. Rasters (PNG,
// GIF) are the caller's: lib/render/external_tools runs the programs.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lib/model/hand_model.hpp"
#include "lib/render/scene.hpp"
#include "lib/sim/object_mesh.hpp"

namespace eigenhand::render {

struct RenderRequest {
  // Exactly one source: pool (with grasp, or without for a contact sheet),
  // simulate_json, plan_csv (with row), or rest.
  std::string pool, grasp, simulate_json, plan_csv;
  int row = 0;
  bool rest = false;
  std::string trace;        // `simulate --trace` CSV: frames of the closing, then the final grasp
  int frames = 40;          // at most this many trace frames, evenly spaced, first and last kept
  std::string object_file;  // the object mesh to draw (a simulate JSON names its own)
  sim::ObjectMeshOptions object;
  bool check_geometry = true;               // the pool loader's contact geometry check
  std::optional<double> tendon_force;       // N; unset: tensions free (simulate: the design's actuator force)
  double friction = 0.5;                    // of a simulate outcome's contacts (it records none)
  int columns = 0;                          // contact sheet cells per row; 0: about the square root
  std::string view = "iso";                 // contact sheet cells: front, side, top or iso
  int threads = 1;                          // contact sheet analyses
  std::string output;                       // the SVG's path: frames are named after it
};

struct RenderOutcome {
  Scene scene;
  // Every SVG to write, path and text; the picture at `output` is the last.
  std::vector<std::pair<std::string, std::string>> svgs;
  std::vector<std::string> frame_files;  // the trace's frames (svgs but the last)
  std::string object_file;               // the mesh drawn, if any
  std::vector<std::string> warnings;     // the pool loader's, FILE:LINE: text
};

// Throws std::invalid_argument for a request that names no source or two,
// io::InputError for bad input files (FILE:LINE: reason).
RenderOutcome run_render(const model::HandModel& m, const RenderRequest& r);

// OUT.svg -> OUT (where PNG and GIF files go: OUT.png, OUT.gif), and the
// name of trace frame k: OUT-0000.svg, OUT-0001.svg, ...
std::string render_stem(const std::string& svg_path);
std::string render_frame_name(const std::string& svg_path, std::size_t k);

}  // namespace eigenhand::render
