// The scene of one closing of `eigenhand simulate`, read back by simulate_json.hpp and
// trace_csv.hpp: the hand at its final posture with the object mesh at its pose, the final
// contacts solved again as simulate's final QP solves them (forces, cones), the closing's
// outcome as the status, and the closing's steps as the scene's trace.
#pragma once

#include <vector>

#include "lib/analysis/equilibrium.hpp"
#include "lib/geometry/mesh.hpp"
#include "lib/render/scene.hpp"
#include "lib/render/simulate_json.hpp"
#include "lib/render/trace_csv.hpp"

namespace eigenhand::render {

// `object_mesh` in the object's own frame (m), named `object_name`; `settings` those of the
// equilibrium (simulate's final QP: the tendons at the design's actuator force).
Scene closing_scene(const model::HandModel& m, const std::vector<geometry::Mesh>& link_meshes,
                    const geometry::Mesh& object_mesh, const std::string& object_name, const SimulatedGrasp& closing,
                    const std::vector<TraceRow>& trace, const analysis::EquilibriumSettings& settings);

}  // namespace eigenhand::render
