// Loads a design: a YAML spec (format eigenhand-design/1) that names a URDF
// for the kinematics. `path` is the YAML file or a folder holding exactly one
// design YAML (a .yaml or .yml file whose top level says format:
// eigenhand-design/1), whatever its name. Every error is an io::InputError
// naming the file and line.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "lib/model/hand_model.hpp"

namespace eigenhand::model {

// `overrides` (parameter name -> value) replace the values the file gives
// before any expression is folded (a product's fixed factors take the
// overridden value), e.g. to sweep the SDM hand's torque_ratio and
// stiffness_ratio by reloading. An unknown name, or a value outside the
// parameter's [min, max], is an InputError naming the design file. The
// Parameter's value_offset still points at the file's text.
// How a design's files are found: `package_path` (--package-path, in
// order) and then ROS_PACKAGE_PATH, read when the design loads, resolve
// the URDF's package://NAME/... mesh paths.
struct DesignSettings {
  std::vector<std::string> package_path;
  bool use_ros_package_path = true;
};

HandModel load_design(const std::string& path, const std::map<std::string, double>& overrides = {},
                      const DesignSettings& settings = {});

// The YAML file that load_design(path) would read.
std::string resolve_design_file(const std::string& path);

}  // namespace eigenhand::model
