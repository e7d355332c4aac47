// What a picture of a grasp shows besides its geometry: the per-grasp
// equilibrium (thesis §6.3; forces and status) and the GWS epsilon (thesis
// §2.1.3), computed as `eigenhand analyze` and `eigenhand quality` do, and
// the grasp placed in a scene with them.
#pragma once

#include <optional>

#include "lib/analysis/equilibrium.hpp"
#include "lib/blocks/grasp_blocks.hpp"
#include "lib/render/scene.hpp"

namespace eigenhand::render {

struct PictureAnalysis {
  blocks::GraspBlocks blocks;
  analysis::EquilibriumResult equilibrium;
  std::optional<double> epsilon;  // unset when the grasp has no contacts
};

// The grasp's stops are passed to the equilibrium (as analyze does).
PictureAnalysis analyze_for_picture(const model::HandModel& model, const pool::Grasp& g, int friction_edges,
                                    const analysis::EquilibriumSettings& settings);

// analyze_for_picture, then scene_grasp with its findings.
SceneGrasp analysed_scene_grasp(const model::HandModel& model, const pool::Grasp& g, int friction_edges,
                                const analysis::EquilibriumSettings& settings);

// The hand at rest: every joint at 0 (clamped into its limits), no contacts, status "rest".
pool::Grasp rest_grasp(const model::HandModel& model);
SceneGrasp rest_scene_grasp(const model::HandModel& model);

}  // namespace eigenhand::render
