// The scene of a pool's grasps as `eigenhand analyze` judges them: the links of the
// design, every chosen grasp placed by its posture, its contacts with their cones and,
// from the equilibrium each grasp was analysed with, their forces and the status.
#pragma once

#include <cstddef>
#include <vector>

#include "lib/analysis/equilibrium.hpp"
#include "lib/model/hand_model.hpp"
#include "lib/pool/pool.hpp"
#include "lib/render/scene.hpp"

namespace eigenhand::render {

// `results[i]` is the analysis of p.grasps[i] (analysis::analyze_pool, same order);
// `chosen` the indices of the grasps to show, in the order shown. The pool's objects
// are names without geometry, so every grasp has object -1; the force scale is
// choose_force_scale's.
Scene pool_scene(const model::HandModel& m, const pool::Pool& p, const std::vector<analysis::EquilibriumResult>& results,
                 const std::vector<std::size_t>& chosen);

}  // namespace eigenhand::render
