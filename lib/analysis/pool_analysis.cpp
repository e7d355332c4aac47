#include "lib/analysis/pool_analysis.hpp"

#include "lib/parallel/parallel_for.hpp"

namespace eigenhand::analysis {

std::vector<EquilibriumResult> analyze_pool(const model::HandModel& m, const pool::Pool& p,
                                            const PoolAnalysisSettings& s) {
  const model::ResolvedActuation act = model::resolve_actuation(m, m.parameter_values());
  std::vector<EquilibriumResult> out(p.grasps.size());
  const int workers = parallel::worker_count(p.grasps.size(), s.threads);
  std::vector<blocks::GraspBlocks> blocks(static_cast<std::size_t>(workers));  // per-thread workspaces
  std::vector<EquilibriumSettings> settings(static_cast<std::size_t>(workers), s.equilibrium);
  parallel::parallel_for(
      p.grasps.size(), s.threads,
      [&](std::size_t i, int w) {
        blocks::GraspBlocks& ws = blocks[static_cast<std::size_t>(w)];
        EquilibriumSettings& es = settings[static_cast<std::size_t>(w)];
        blocks::build_grasp_blocks(m, act, p.grasps[i], p.friction_edges, ws);
        // The grasp's own stops (pool key `stops`) join any the settings give.
        es.stops = s.equilibrium.stops;
        es.stops.insert(es.stops.end(), p.grasps[i].stops.begin(), p.grasps[i].stops.end());
        out[i] = analyze_equilibrium(m, ws, es);
      },
      s.progress);
  return out;
}

}  // namespace eigenhand::analysis
