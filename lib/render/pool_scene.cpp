#include "lib/render/pool_scene.hpp"

#include "lib/io/input_error.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/parallel/parallel_for.hpp"
#include "lib/render/picture_analysis.hpp"

namespace eigenhand::render {

Scene pool_scene(const model::HandModel& model, const std::vector<geometry::Mesh>& link_meshes, const pool::Pool& pool,
                 const std::vector<std::size_t>& which, const PoolSceneSettings& settings) {
  Scene scene;
  scene.links = scene_links(model, link_meshes);
  if (settings.object) scene.objects.push_back(scene_mesh(settings.object_name, *settings.object));
  for (const std::size_t k : which) (void)pool.grasps.at(k);  // out of range: throws before any work
  scene.grasps.resize(which.size());
  parallel::parallel_for(which.size(), settings.threads, [&](std::size_t i, int) {
    scene.grasps[i] = analysed_scene_grasp(model, pool.grasps[which[i]], pool.friction_edges, settings.equilibrium);
    if (settings.object) scene.grasps[i].object = 0;
  });
  scene.force_scale = settings.force_scale ? *settings.force_scale : choose_force_scale(scene);
  return scene;
}

std::size_t grasp_index(const pool::Pool& pool, const std::string& id) {
  for (std::size_t k = 0; k < pool.grasps.size(); ++k)
    if (pool.grasps[k].id == id) return k;
  std::string some;
  for (std::size_t k = 0; k < pool.grasps.size() && k < 5; ++k) some += (k ? ", " : "") + pool.grasps[k].id;
  if (pool.grasps.size() > 5) some += ", ...";
  throw io::InputError(pool.file, 0, "--grasp: no grasp '" + id + "' in the pool (its ids: " + some + ")");
}

std::vector<SceneGrasp> closing_frames(const model::HandModel& model, const SceneGrasp& final,
                                       const std::vector<TraceRow>& rows) {
  std::vector<SceneGrasp> frames;
  for (const TraceRow& r : rows) {
    SceneGrasp f;
    f.id = final.id;
    f.status = "closing";
    f.object = final.object;
    f.object_pose = final.object_pose;
    model::forward_kinematics(model, r.q, f.link_poses);
    frames.push_back(std::move(f));
  }
  frames.push_back(final);
  return frames;
}

}  // namespace eigenhand::render
