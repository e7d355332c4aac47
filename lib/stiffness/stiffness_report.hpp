// Renderings of a pool's stiffness analysis: a table for people, one CSV row
// per grasp, JSON with every matrix. Pure functions of their inputs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lib/stiffness/pool_stiffness.hpp"

namespace eigenhand::stiffness {

struct StiffnessReportContext {
  std::string design_name, design_file, pool_file;
  std::string contact_stiffness;  // how the contacts' stiffness was chosen, in words
  std::string tendon;             // the tendon model, in words
};

// The context's words for the settings a pool's stiffness was computed
// with (tendon_force: the equilibrium's fixed tension, N, if any).
StiffnessReportContext stiffness_report_context(const std::string& design_name, const std::string& design_file,
                                                const std::string& pool_file, const ContactStiffnessSettings& contact,
                                                const StiffnessSettings& stiffness,
                                                const std::optional<double>& tendon_force);

std::string render_stiffness_table(const StiffnessReportContext& c, const pool::Pool& p,
                                   const std::vector<GraspStiffnessResult>& r);
std::string render_stiffness_csv(const pool::Pool& p, const std::vector<GraspStiffnessResult>& r);
std::string render_stiffness_json(const StiffnessReportContext& c, const pool::Pool& p,
                                  const std::vector<GraspStiffnessResult>& r);

}  // namespace eigenhand::stiffness
