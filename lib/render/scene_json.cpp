#include "lib/render/scene_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "lib/io/json_numbers.hpp"

namespace eigenhand::render {
namespace {

using Json = nlohmann::ordered_json;

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json vec3(const Eigen::Vector3d& v) { return Json::array({number(v.x()), number(v.y()), number(v.z())}); }

Json pose(const Eigen::Isometry3d& T) {
  Json a = Json::array();
  const Eigen::Matrix4d M = T.matrix();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) a.push_back(number(M(r, c)));
  return a;
}

Json poses(const std::vector<Eigen::Isometry3d>& Ts) {
  Json a = Json::array();
  for (const auto& T : Ts) a.push_back(pose(T));
  return a;
}

Json mesh(const SceneMesh& m) {
  Json v = Json::array(), f = Json::array();
  for (Eigen::Index i = 0; i < m.vertices.rows(); ++i)
    for (int k = 0; k < 3; ++k) v.push_back(number(m.vertices(i, k)));
  for (Eigen::Index i = 0; i < m.faces.rows(); ++i)
    for (int k = 0; k < 3; ++k) f.push_back(m.faces(i, k));
  Json j;
  j["name"] = m.name;
  j["vertices"] = std::move(v);
  j["faces"] = std::move(f);
  return j;
}

Json grasp(const SceneGrasp& g) {
  Json j;
  j["id"] = g.id;
  j["status"] = g.status;
  j["object"] = g.object;
  j["object_pose"] = pose(g.object_pose);
  j["link_poses"] = poses(g.link_poses);
  Json numbers = Json::object();
  for (const auto& [key, value] : g.numbers) numbers[key] = number(value);
  j["numbers"] = std::move(numbers);
  Json contacts = Json::array();
  for (const SceneContact& c : g.contacts) {
    Json e;
    e["link"] = c.link;
    e["point"] = vec3(c.point);
    e["normal"] = vec3(c.normal);
    e["friction"] = number(c.friction);
    Json cone = Json::array();
    for (const auto& d : c.cone) cone.push_back(vec3(d));
    e["cone"] = std::move(cone);
    e["force"] = c.force ? vec3(*c.force) : Json(nullptr);
    contacts.push_back(std::move(e));
  }
  j["contacts"] = std::move(contacts);
  j["wrench"] = g.wrench ? Json{{"force", vec3(g.wrench->force)}, {"torque", vec3(g.wrench->torque)}} : Json(nullptr);
  if (!g.trace.empty()) {
    Json trace = Json::array();
    for (const SceneFrame& f : g.trace) trace.push_back(Json{{"t", number(f.t)}, {"link_poses", poses(f.link_poses)}});
    j["trace"] = std::move(trace);
  }
  return j;
}

}  // namespace

std::string scene_json(const Scene& scene) {
  Json j;
  j["format"] = "eigenhand-scene/1";
  j["units"] = "m";
  j["force_scale_m_per_N"] = number(scene.force_scale);
  Json links = Json::array(), objects = Json::array(), grasps = Json::array();
  for (const auto& l : scene.links) links.push_back(mesh(l));
  for (const auto& o : scene.objects) objects.push_back(mesh(o));
  for (const auto& g : scene.grasps) grasps.push_back(grasp(g));
  j["links"] = std::move(links);
  j["objects"] = std::move(objects);
  j["grasps"] = std::move(grasps);
  return io::shortest_json_numbers(j.dump()) + "\n";
}

}  // namespace eigenhand::render
