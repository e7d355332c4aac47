#include "lib/render/closing_scene.hpp"

#include <cmath>

#include "lib/geometry/shapes.hpp"
#include "lib/grasp/grasp_blocks.hpp"
#include "lib/model/kinematics.hpp"

namespace eigenhand::render {

Scene closing_scene(const model::HandModel& m, const geometry::Mesh& object_mesh, const std::string& object_name,
                    const ClosingRecord& closing, int friction_edges) {
  Scene scene;
  scene.links = scene_links(m, geometry::load_link_meshes(m));
  scene.objects.push_back(scene_mesh(object_name, object_mesh));
  pool::Grasp g;
  g.id = "closing";
  g.object = object_name;
  g.q = closing.q;
  g.object_origin = closing.object_pose.translation();
  g.contacts = closing.contacts;
  GraspFindings findings;
  findings.status = closing.outcome;  // no equilibrium: scene_grasp leaves forces and wrench unset
  SceneGrasp s = scene_grasp(m, g, friction_edges, grasp::GraspBlocks{}, findings);
  s.object = 0;
  s.object_pose = closing.object_pose;
  s.numbers = closing.numbers;
  for (std::size_t k = 0; k < s.contacts.size() && k < closing.normal_forces.size(); ++k)
    if (std::isfinite(closing.normal_forces[k])) s.contacts[k].force = closing.normal_forces[k] * s.contacts[k].normal;
  for (const ClosingStep& step : closing.trace) {
    SceneFrame f;
    f.t = step.actuation;
    model::forward_kinematics(m, step.q, f.link_poses);
    s.trace.push_back(std::move(f));
  }
  scene.grasps.push_back(std::move(s));
  scene.force_scale = choose_force_scale(scene);
  return scene;
}

}  // namespace eigenhand::render
