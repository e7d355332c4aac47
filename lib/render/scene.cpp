#include "lib/render/scene.hpp"

#include <algorithm>
#include <cmath>

#include "lib/contact/wrench_samples.hpp"
#include "lib/model/kinematics.hpp"

namespace eigenhand::render {

SceneMesh scene_mesh(const std::string& name, const geometry::Mesh& mesh) {
  SceneMesh s;
  s.name = name;
  s.vertices = mesh.vertices;
  s.faces = mesh.triangles;
  return s;
}

std::vector<SceneMesh> scene_links(const model::HandModel& model, const std::vector<geometry::Mesh>& link_meshes) {
  std::vector<SceneMesh> out;
  out.reserve(model.links.size());
  for (std::size_t l = 0; l < model.links.size(); ++l)
    out.push_back(l < link_meshes.size() ? scene_mesh(model.links[l].name, link_meshes[l])
                                         : SceneMesh{model.links[l].name, {}, {}});
  return out;
}

std::vector<Eigen::Vector3d> cone_edges(const Eigen::Vector3d& normal, double friction, int edges) {
  const auto [t1, t2] = contact::tangent_basis(normal);
  const double mu = std::min(std::max(friction, 0.0), contact::kMaxFriction);
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<std::size_t>(std::max(edges, 0)));
  for (int j = 0; j < edges; ++j) {
    const double a = 2.0 * M_PI * j / edges;
    out.push_back((normal + mu * (std::cos(a) * t1 + std::sin(a) * t2)).normalized());
  }
  return out;
}

SceneGrasp scene_grasp(const model::HandModel& model, const pool::Grasp& g, int friction_edges,
                       const blocks::GraspBlocks& blocks, const GraspFindings& findings) {
  SceneGrasp s;
  s.id = g.id;
  s.object_pose.translation() = g.object_origin;
  model::forward_kinematics(model, g.q, s.link_poses);

  const analysis::EquilibriumResult* eq = findings.equilibrium;
  const bool solved = eq && (eq->status == analysis::GraspStatus::stable ||
                             eq->status == analysis::GraspStatus::unbalanced) &&
                      eq->y.size() >= blocks.generators() && blocks.contacts.size() == g.contacts.size();
  for (std::size_t i = 0; i < g.contacts.size(); ++i) {
    const pool::Contact& c = g.contacts[i];
    const Eigen::Isometry3d& T = s.link_poses[static_cast<std::size_t>(c.link)];
    SceneContact sc;
    sc.link = c.link;
    sc.point = T * c.position;
    sc.normal = (T.linear() * c.normal).normalized();
    sc.friction = c.friction;
    sc.cone = cone_edges(sc.normal, c.friction, friction_edges);
    if (solved) {
      // The force is the generators' force rows weighted by the solver's y (edge form, wrench_samples.hpp).
      const blocks::ContactFrame& f = blocks.contacts[i];
      const Eigen::MatrixXd gen = contact::unit_normal_generators(c.model, f.normal, c.friction, c.torsion, friction_edges);
      const Eigen::VectorXd y = eq->y.segment(f.col0, f.cols).cwiseMax(0.0);
      if (gen.cols() == y.size()) sc.force = gen.topRows<3>() * y;
    }
    s.contacts.push_back(std::move(sc));
  }

  if (solved && eq->object_wrench.allFinite()) {
    // G's torque is about the grasp's object_origin, which is object_pose's origin here.
    SceneWrench w;
    w.force = eq->object_wrench.head<3>();
    w.torque = eq->object_wrench.tail<3>();
    s.wrench = w;
  }
  s.status = !findings.status.empty() ? findings.status : eq ? analysis::to_string(eq->status) : "rest";
  if (findings.epsilon) s.numbers.emplace_back("epsilon", *findings.epsilon);
  if (eq) {
    s.numbers.emplace_back("unbalanced_N", eq->unbalanced);
    s.numbers.emplace_back("total_normal_force_N", eq->total_normal_force);
    for (Eigen::Index a = 0; a < eq->tendon_forces.size(); ++a)
      s.numbers.emplace_back("tension_" + (static_cast<std::size_t>(a) < model.actuators.size()
                                               ? model.actuators[static_cast<std::size_t>(a)].name
                                               : std::to_string(a)) + "_N",
                             eq->tendon_forces[a]);
    s.numbers.emplace_back("joint_residual_Nm", eq->joint_residual);
  }
  return s;
}

double choose_force_scale(const Scene& scene, double fraction) {
  double largest_force = 0.0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  for (const SceneGrasp& g : scene.grasps) {
    for (const SceneContact& c : g.contacts)
      if (c.force && c.force->allFinite()) largest_force = std::max(largest_force, c.force->norm());
    for (std::size_t l = 0; l < g.link_poses.size() && l < scene.links.size(); ++l)
      for (Eigen::Index v = 0; v < scene.links[l].vertices.rows(); ++v) {
        const Eigen::Vector3d p = g.link_poses[l] * scene.links[l].vertices.row(v).transpose();
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
  }
  const double size = (hi - lo).allFinite() ? (hi - lo).maxCoeff() : 0.0;
  if (!(largest_force > 0) || !(size > 0)) return 0.01;
  const double target = fraction * size / largest_force;  // m per N, at most
  const double decade = std::pow(10.0, std::floor(std::log10(target)));
  for (const double m : {5.0, 2.0, 1.0})
    if (m * decade <= target) return m * decade;
  return decade;
}

}  // namespace eigenhand::render
