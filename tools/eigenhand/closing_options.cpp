#include "tools/eigenhand/closing_options.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <stdexcept>

#include "lib/geometry/mesh_closure.hpp"
#include "lib/io/input_error.hpp"
#include "lib/io/json_values.hpp"
#include "lib/pool/pool_writer.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/option_checks.hpp"

namespace eigenhand::cli {

std::string ClosingOptions::data_path_sdm4f() { return data_path("designs/sdm4f"); }

double ObjectUnits::metres() const {
  if (scale > 0) return scale;
  double f = 1.0;
  if (!units.empty() && !geometry::length_unit_metres(units, &f))
    throw std::invalid_argument("--mesh-units: '" + units + "' is not m, mm, cm or in");
  return f;
}

void add_object_units_flags(CLI::App& app, ObjectUnits& u) {
  auto* units = app.add_option("--mesh-units", u.units, "unit of the object mesh's coordinates: m (default), mm, cm or in")
                    ->check(CLI::IsMember({"m", "mm", "cm", "in"}));
  auto* scale = app.add_option("--mesh-scale", u.scale, "multiply the object mesh's coordinates by S to give metres (instead of --mesh-units)")
                    ->check(finite_above(0, 1e6, ""));
  units->excludes(scale);
}

void add_closing_flags(CLI::App& app, ClosingOptions& o) {
  app.add_option("--design", o.design, "design folder or YAML file")->capture_default_str();
  add_package_path_flag(app, o.package_path);
  add_object_units_flags(app, o.units);
  app.add_option("--set", o.set, "override a design parameter, NAME=VALUE (repeatable), e.g. --set torque_ratio=0.4");
  sim::ClosingSettings& c = o.closing;
  app.add_option("--contact-tolerance", c.contact_tolerance, "m: a link this close to the object touches it")
      ->check(finite_above(0, 0.1, "m"))
      ->capture_default_str();
  app.add_option("--max-joint-step", c.max_joint_step, "rad between equilibrium samples")->check(finite_above(0, 3.2, "rad"))->capture_default_str();
  app.add_option("--unbalance-limit", c.unbalance_limit,
                 "largest unbalanced wrench at a contact event during closing, fraction of the actuator force")
      ->check(finite_in(0, 1e6, ""))
      ->capture_default_str();
  app.add_option("--min-epsilon", c.min_epsilon, "GWS epsilon below which a balanced grasp is pruned (the thesis: 0.05)")
      ->check(finite_in(0, 1e3, ""))
      ->capture_default_str();
  app.add_option("--friction", c.friction, "friction coefficient of the contacts the closing makes")
      ->check(finite_in(0, 10, ""))
      ->capture_default_str();
  app.add_option("--contact-model", c.contact_model, "pcwf or soft (default: the design's)");
  app.add_option("--torsion", c.torsion, "m, soft contacts' e_z")->check(finite_in(0, 0.1, "m"))->capture_default_str();
  app.add_option("--friction-edges", c.friction_edges, "edges of the linearized friction cones")->check(finite_in(3, 64, ""))->capture_default_str();
  app.add_option("--gws-friction-edges", c.gws_friction_edges,
                 "edges of the cones in the GWS epsilon that prunes final grasps (fewer: faster, a lower bound)")
      ->check(finite_in(3, 64, ""))
      ->capture_default_str();
  add_allow_open_mesh_flag(app, o.allow_open_mesh);
  app.add_option("--max-steps", c.max_steps, "advancement steps before giving up")->check(finite_in(1, 1e7, ""))->capture_default_str();
  app.add_flag("--hold-object", c.hold_object,
               "hold the object in place while closing (the thesis' closing of dexterous hands): a contact event with "
               "infeasible or unbalanced forces stops only the touching link's joints");
}

std::map<std::string, double> parse_overrides(const std::vector<std::string>& items) {
  std::map<std::string, double> out;
  for (const std::string& s : items) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--set needs NAME=VALUE, got '" + s + "'");
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(s.substr(eq + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != s.size() - eq - 1 || !std::isfinite(v))
      throw std::invalid_argument("--set " + s + ": the value is not a finite number");
    out[s.substr(0, eq)] = v;
  }
  return out;
}

sim::ObjectMeshOptions object_mesh_options(bool allow_open, double scale) {
  sim::ObjectMeshOptions o;
  o.allow_open = allow_open;
  o.scale = scale;
  o.warn = [](const std::string& w) { std::cerr << "warning: " << w << "\n"; };
  return o;
}

geometry::Mesh load_object(const std::string& path, bool allow_open, double scale) {
  return sim::load_object_mesh(path, object_mesh_options(allow_open, scale));
}

void add_allow_open_mesh_flag(CLI::App& app, bool& allow_open) {
  app.add_flag("--allow-open-mesh", allow_open,
               "accept an object mesh that is open (boundary edges) or wound inside out, with a warning, instead of "
               "refusing it");
}


nlohmann::ordered_json pose_json(const Eigen::Isometry3d& T) { return io::pose_json(T); }

}  // namespace eigenhand::cli
