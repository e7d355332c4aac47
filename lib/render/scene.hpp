// A world-space scene of one or more grasps: link and object geometry in
// their own frames, and per grasp the poses that place them in the hand's
// base frame, the contacts with their friction cones and forces, the net
// wrench on the object and optionally the closing that led there. Plain data,
// written as JSON by scene_json.hpp and drawn by svg_grasp.hpp; every length
// in metres, every force in newtons.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lib/analysis/equilibrium.hpp"
#include "lib/geometry/mesh.hpp"
#include "lib/blocks/grasp_blocks.hpp"
#include "lib/model/hand_model.hpp"
#include "lib/pool/pool.hpp"

namespace eigenhand::render {

struct SceneMesh {
  std::string name;
  Eigen::MatrixX3d vertices;  // in the mesh's own frame (a link's, an object's)
  Eigen::MatrixX3i faces;     // counter-clockwise seen from outside
};

struct SceneContact {
  int link = -1;                 // index into Scene::links
  Eigen::Vector3d point, normal;  // base frame; the normal points out of the link, into the object
  double friction = 0.0;
  std::vector<Eigen::Vector3d> cone;     // unit edge directions of the linearized friction cone, base frame
  std::optional<Eigen::Vector3d> force;  // N, applied by the link on the object; unset if not solved
};

struct SceneWrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // N m, about the origin of the grasp's object_pose
};

struct SceneFrame {  // one posture of a closing
  double t = 0.0;    // the actuation fraction s of the ramp (0 open, 1 full force)
  std::vector<Eigen::Isometry3d> link_poses;
};

struct SceneGrasp {
  std::string id, status;
  int object = -1;  // index into Scene::objects, -1 if the grasp has no object geometry
  Eigen::Isometry3d object_pose = Eigen::Isometry3d::Identity();  // base frame
  std::vector<Eigen::Isometry3d> link_poses;                      // one per Scene::links entry, base frame
  std::vector<std::pair<std::string, double>> numbers;            // in this order; the key carries the unit
  std::vector<SceneContact> contacts;
  std::optional<SceneWrench> wrench;  // the net wrench on the object (contacts plus external); unset if not solved
  std::vector<SceneFrame> trace;
};

struct Scene {
  double force_scale = 0.01;  // m of arrow per N of force
  std::vector<SceneMesh> links, objects;
  std::vector<SceneGrasp> grasps;
};

// The link meshes of `model` (model::load_link_meshes), named after the links.
std::vector<SceneMesh> scene_links(const model::HandModel& model, const std::vector<geometry::Mesh>& link_meshes);
SceneMesh scene_mesh(const std::string& name, const geometry::Mesh& mesh);

// What an analysis of the grasp found (all optional: a grasp at rest has none).
struct GraspFindings {
  const analysis::EquilibriumResult* equilibrium = nullptr;  // forces and status
  std::optional<double> epsilon;                             // GWS epsilon (lib/quality)
  std::string status;  // overrides the equilibrium's status when set (a closing's outcome, "rest")
};

// A pool grasp placed in the base frame: link poses from the posture,
// contacts moved to the base frame with cones of `friction_edges` edges,
// and, from the equilibrium's generator weights, each contact's force and
// the net wrench (needs `blocks` built from `g`, as the analysis used).
// object_pose is the translation to g.object_origin.
SceneGrasp scene_grasp(const model::HandModel& model, const pool::Grasp& g, int friction_edges,
                       const blocks::GraspBlocks& blocks, const GraspFindings& findings);

// The unit edge directions n + mu d_j (normalized) of the conventions'
// linearized cone (friction capped as the analysis caps it).
std::vector<Eigen::Vector3d> cone_edges(const Eigen::Vector3d& normal, double friction, int edges);

// A force scale (m per N) of 1, 2 or 5 times a power of ten that draws the
// largest contact force of the scene at most `fraction` of the hand's size
// (the largest extent of its links at their poses); 0.01 m/N without forces.
double choose_force_scale(const Scene& scene, double fraction = 0.4);

}  // namespace eigenhand::render
