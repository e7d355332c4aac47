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

// The value a changed parameter gets in the written design (12 significant
// digits, as the YAML holds it): what a design loaded from it has.
double written_value(double v);
// The full parameter vector a design loaded from design_yaml_with_values(m, values) has.
std::vector<double> written_values(const model::HandModel& m, const std::vector<double>& values);

// The design's URDF text, to be copied beside the new YAML.
std::string read_urdf_text(const model::HandModel& m);

}  // namespace eigenhand::design
