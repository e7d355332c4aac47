// Example: the library calls behind `eigenhand analyze`, for one grasp.
// Load a design and a pool, build the grasp's blocks in a workspace, solve
// its equilibrium QP, print the verdict. Built and run as a test.
//
//   build/examples/analyze_one_grasp [DESIGN] [POOL] [GRASP_ID]
#include <cstdio>
#include <string>

#include "lib/analysis/equilibrium.hpp"
#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"

int main(int argc, char** argv) {
  using namespace eigenhand;
  const std::string design = argc > 1 ? argv[1] : EIGENHAND_DATA_DIR "/designs/gripper2f";
  const std::string pool_file = argc > 2 ? argv[2] : EIGENHAND_DATA_DIR "/pools/gripper2f-basics.yaml";
  try {
    const model::HandModel hand = model::load_design(design);        // immutable model
    const pool::Pool pool = pool::load_pool(pool_file, hand);         // checked against the model
    const auto actuation = model::resolve_actuation(hand, hand.parameter_values());
    const pool::Grasp* grasp = &pool.grasps.front();
    if (argc > 3)
      for (const auto& g : pool.grasps)
        if (g.id == argv[3]) grasp = &g;
    blocks::GraspBlocks workspace;  // per-thread workspace, reusable across grasps
    blocks::build_grasp_blocks(hand, actuation, *grasp, pool.friction_edges, workspace);
    analysis::EquilibriumSettings settings;  // tendon tension free, active-set solver
    const auto r = analysis::analyze_equilibrium(hand, workspace, settings);
    std::printf("%s: %s, unbalanced %.3e, total normal force %.4f N, tendon %.4f N (%s, %d iterations)\n",
                grasp->id.c_str(), analysis::to_string(r.status), r.unbalanced, r.total_normal_force,
                r.tendon_forces.size() ? r.tendon_forces[0] : 0.0, r.backend.c_str(), r.iterations);
    return r.status == analysis::GraspStatus::solver_failure ? 1 : 0;
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
