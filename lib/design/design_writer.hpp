// Writes a design with new parameter values as a design folder that
// `load_design` reads as it is: the original YAML with only the changed
// values rewritten in place (comments and layout kept), and the URDF copied.
#pragma once

#include <string>
#include <vector>

#include "lib/model/hand_model.hpp"

namespace eigenhand::design {

// Returns the design YAML text for `values` (full parameter vector), with
// `header` (comment lines, each starting with '#') put first.
std::string design_yaml_with_values(const model::HandModel& m, const std::vector<double>& values, const std::string& header);

// Writes folder/<name>.yaml and folder/<urdf file name>; the folder must exist.
void write_design_folder(const model::HandModel& m, const std::vector<double>& values, const std::string& header,
                         const std::string& folder);

}  // namespace eigenhand::design
