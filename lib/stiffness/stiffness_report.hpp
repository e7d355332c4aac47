// Renderings of a pool's stiffness analysis: a table for people, one CSV row
// per grasp, JSON with every matrix. Pure functions of their inputs.
#pragma once

#include <string>
#include <vector>

#include "lib/stiffness/pool_stiffness.hpp"

namespace eigenhand::stiffness {

struct StiffnessReportContext {
  std::string design_name, design_file, pool_file;
  std::string contact_stiffness;  // how the contacts' stiffness was chosen, in words
  std::string tendon;             // the tendon model, in words
};

std::string render_stiffness_table(const StiffnessReportContext& c, const pool::Pool& p,
                                   const std::vector<GraspStiffnessResult>& r);
std::string render_stiffness_csv(const pool::Pool& p, const std::vector<GraspStiffnessResult>& r);
std::string render_stiffness_json(const StiffnessReportContext& c, const pool::Pool& p,
                                  const std::vector<GraspStiffnessResult>& r);

}  // namespace eigenhand::stiffness
