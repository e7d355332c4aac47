#include "lib/render/pool_scene.hpp"

#include <stdexcept>

#include "lib/geometry/shapes.hpp"
#include "lib/grasp/grasp_blocks.hpp"

namespace eigenhand::render {

Scene pool_scene(const model::HandModel& m, const pool::Pool& p, const std::vector<analysis::EquilibriumResult>& results,
                 const std::vector<std::size_t>& chosen) {
  if (results.size() != p.grasps.size()) throw std::logic_error("pool_scene: one analysis result per grasp expected");
  Scene scene;
  scene.links = scene_links(m, geometry::load_link_meshes(m));
  const model::ResolvedActuation act = model::resolve_actuation(m, m.parameter_values());
  grasp::GraspBlocks blocks;
  for (const std::size_t i : chosen) {
    // The blocks are rebuilt as analyze_pool built them, so the generator weights y map to forces.
    grasp::build_grasp_blocks(m, act, p.grasps.at(i), p.friction_edges, blocks);
    GraspFindings f;
    f.equilibrium = &results[i];
    scene.grasps.push_back(scene_grasp(m, p.grasps[i], p.friction_edges, blocks, f));
  }
  scene.force_scale = choose_force_scale(scene);
  return scene;
}

}  // namespace eigenhand::render
