// Loads a design: a YAML spec (format eigenhand-design/1) that names a URDF
// for the kinematics. `path` is the YAML file or a folder holding exactly one
// design YAML (named after the folder, or design.yaml). Every error is an
// io::InputError naming the file and line.
#pragma once

#include <string>

#include "lib/model/hand_model.hpp"

namespace eigenhand::model {

HandModel load_design(const std::string& path);

// The YAML file that load_design(path) would read.
std::string resolve_design_file(const std::string& path);

}  // namespace eigenhand::model
