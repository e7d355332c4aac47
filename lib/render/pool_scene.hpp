// Scenes of pool grasps, each analysed (picture_analysis.hpp) and placed
// with the object mesh, when there is one, at the grasp's object_origin (the
// mesh's axes along the base frame's). The force scale is chosen for the
// whole scene (choose_force_scale).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lib/analysis/equilibrium.hpp"
#include "lib/geometry/mesh.hpp"
#include "lib/render/scene.hpp"
#include "lib/render/trace_csv.hpp"

namespace eigenhand::render {

struct PoolSceneSettings {
  analysis::EquilibriumSettings equilibrium;
  const geometry::Mesh* object = nullptr;  // drawn in every grasp when set
  std::string object_name;
  std::optional<double> force_scale;  // m per N; unset: chosen
  int threads = 1;  // grasps analysed in parallel (the result does not depend on it)
};

// The grasps of `pool` at `which` (indices, in that order).
Scene pool_scene(const model::HandModel& model, const std::vector<geometry::Mesh>& link_meshes, const pool::Pool& pool,
                 const std::vector<std::size_t>& which, const PoolSceneSettings& settings);

// The index of the grasp `id` in `pool`; throws io::InputError(pool file, 0,
// "--grasp: ...") naming a few ids when there is none.
std::size_t grasp_index(const pool::Pool& pool, const std::string& id);

// The closing frames of `final` (one per trace row, the links at the row's
// posture, no contacts, status "closing"), and `final` itself last.
std::vector<SceneGrasp> closing_frames(const model::HandModel& model, const SceneGrasp& final,
                                       const std::vector<TraceRow>& rows);

}  // namespace eigenhand::render
