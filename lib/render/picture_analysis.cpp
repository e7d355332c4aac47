#include "lib/render/picture_analysis.hpp"

#include <algorithm>

#include "lib/quality/gws.hpp"

namespace eigenhand::render {

PictureAnalysis analyze_for_picture(const model::HandModel& model, const pool::Grasp& g, int friction_edges,
                                    const analysis::EquilibriumSettings& settings) {
  PictureAnalysis a;
  blocks::build_grasp_blocks(model, model::resolve_actuation(model, model.parameter_values()), g, friction_edges, a.blocks);
  analysis::EquilibriumSettings s = settings;
  s.stops = g.stops;
  a.equilibrium = analysis::analyze_equilibrium(model, a.blocks, s);
  if (!g.contacts.empty()) a.epsilon = quality::grasp_epsilon(model, g, a.blocks).epsilon;
  return a;
}

SceneGrasp analysed_scene_grasp(const model::HandModel& model, const pool::Grasp& g, int friction_edges,
                                const analysis::EquilibriumSettings& settings) {
  const PictureAnalysis a = analyze_for_picture(model, g, friction_edges, settings);
  GraspFindings f;
  f.equilibrium = &a.equilibrium;
  f.epsilon = a.epsilon;
  return scene_grasp(model, g, friction_edges, a.blocks, f);
}

pool::Grasp rest_grasp(const model::HandModel& model) {
  pool::Grasp g;
  g.id = model.name + " at rest";
  g.q = Eigen::VectorXd::Zero(model.dofs());
  for (int d = 0; d < model.dofs(); ++d) {
    const model::Joint& j = model.joints[static_cast<std::size_t>(model.dof_joints[static_cast<std::size_t>(d)])];
    if (j.lower <= j.upper) g.q[d] = std::clamp(0.0, j.lower, j.upper);
  }
  return g;
}

SceneGrasp rest_scene_grasp(const model::HandModel& model) {
  blocks::GraspBlocks none;
  GraspFindings f;
  f.status = "rest";
  return scene_grasp(model, rest_grasp(model), 8, none, f);
}

}  // namespace eigenhand::render
