#include "lib/render/closing_scene.hpp"

#include "lib/model/kinematics.hpp"
#include "lib/render/picture_analysis.hpp"

namespace eigenhand::render {

Scene closing_scene(const model::HandModel& m, const std::vector<geometry::Mesh>& link_meshes,
                    const geometry::Mesh& object_mesh, const std::string& object_name, const SimulatedGrasp& closing,
                    const std::vector<TraceRow>& trace, const analysis::EquilibriumSettings& settings) {
  Scene scene;
  scene.links = scene_links(m, link_meshes);
  scene.objects.push_back(scene_mesh(object_name, object_mesh));
  SceneGrasp g = analysed_scene_grasp(m, closing.grasp, 8, settings);
  g.id = "closing";
  g.status = closing.outcome;  // what the closing found; the forces are its final QP's, solved again
  g.object = 0;
  g.object_pose = closing.object_pose;  // with its rotation (the torque stays about its origin)
  if (closing.epsilon) g.numbers.emplace_back("closing_epsilon", *closing.epsilon);
  for (const TraceRow& row : trace) {
    SceneFrame f;
    f.t = row.actuation;
    model::forward_kinematics(m, row.q, f.link_poses);
    g.trace.push_back(std::move(f));
  }
  scene.grasps.push_back(std::move(g));
  scene.force_scale = choose_force_scale(scene);
  return scene;
}

}  // namespace eigenhand::render
