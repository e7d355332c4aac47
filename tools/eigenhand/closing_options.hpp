// Flags shared by the commands that close the hand on an object mesh
// (simulate, candidates): design with parameter overrides, object, closing
// settings; and the text forms of closing results.
#pragma once

#include "lib/io/number_format.hpp"
#include "lib/io/pose_text.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <map>
#include <string>
#include <vector>

#include "lib/geometry/mesh.hpp"
#include "lib/model/hand_model.hpp"
#include "lib/sim/candidates.hpp"
#include "lib/sim/object_mesh.hpp"

namespace eigenhand::cli {

// --mesh-units m|mm|cm|in or --mesh-scale S (one of them): what an object
// mesh's coordinates are multiplied by to give metres.
struct ObjectUnits {
  std::string units;   // empty: not given
  double scale = 0.0;  // 0: not given
  double metres() const;  // metres per mesh unit: 1 when neither is given
};
void add_object_units_flags(CLI::App& app, ObjectUnits& u);

struct ClosingOptions {
  std::string design = data_path_sdm4f();
  std::vector<std::string> package_path;  // --package-path, repeatable
  ObjectUnits units;
  std::vector<std::string> set;  // NAME=VALUE parameter overrides
  sim::ClosingSettings closing;
  bool allow_open_mesh = false;  // an open or inside-out object mesh: a warning, not an error
  static std::string data_path_sdm4f();
};

void add_closing_flags(CLI::App& app, ClosingOptions& o);

// Parses --set NAME=VALUE items (std::invalid_argument on a malformed one).
std::map<std::string, double> parse_overrides(const std::vector<std::string>& items);

// How commands load object meshes (sim::load_object_mesh): `scale` is
// ObjectUnits::metres; warnings go to stderr as "warning: ...".
sim::ObjectMeshOptions object_mesh_options(bool allow_open, double scale);
geometry::Mesh load_object(const std::string& path, bool allow_open = false, double scale = 1.0);

// The --allow-open-mesh flag, for commands that read object meshes.
void add_allow_open_mesh_flag(CLI::App& app, bool& allow_open);

// A number in the shortest form that reads back exactly (io::format_round_trip).
inline std::string num(double v) { return io::format_round_trip(v); }

// "x,y,z,qw,qx,qy,qz" poses for reports (lib/io/pose_text.hpp).
using io::pose_text;
// The same pose for JSON: {"position": [x, y, z] (m), "quaternion_wxyz": [w, x, y, z]}.
nlohmann::ordered_json pose_json(const Eigen::Isometry3d& T);

}  // namespace eigenhand::cli
