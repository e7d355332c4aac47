#include "lib/analysis/pool_analysis.hpp"

#include <atomic>
#include <thread>

namespace eigenhand::analysis {

std::vector<EquilibriumResult> analyze_pool(const model::HandModel& m, const pool::Pool& p,
                                            const PoolAnalysisSettings& s) {
  const model::ResolvedActuation act = model::resolve_actuation(m, m.parameter_values());
  std::vector<EquilibriumResult> out(p.grasps.size());
  std::atomic<std::size_t> next{0}, done{0};
  auto worker = [&] {
    grasp::GraspBlocks ws;  // per-thread workspace
    EquilibriumSettings es = s.equilibrium;
    for (std::size_t i = next++; i < p.grasps.size(); i = next++) {
      grasp::build_grasp_blocks(m, act, p.grasps[i], p.friction_edges, ws);
      // The grasp's own stops (pool key `stops`) join any the settings give.
      es.stops = s.equilibrium.stops;
      es.stops.insert(es.stops.end(), p.grasps[i].stops.begin(), p.grasps[i].stops.end());
      out[i] = analyze_equilibrium(m, ws, es);
      const std::size_t d = ++done;
      if (s.progress) s.progress(d, p.grasps.size());
    }
  };
  const int threads = std::max(1, std::min<int>(s.threads, static_cast<int>(p.grasps.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return out;
}

}  // namespace eigenhand::analysis
