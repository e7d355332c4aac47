#include "lib/design/pool_verdicts.hpp"

#include <algorithm>
#include <cmath>

#include "lib/analysis/pool_analysis.hpp"
#include "lib/io/number_format.hpp"

namespace eigenhand::design {

void StatusCounts::add(analysis::GraspStatus s) {
  switch (s) {
    case analysis::GraspStatus::stable: ++stable; break;
    case analysis::GraspStatus::unbalanced: ++unbalanced; break;
    case analysis::GraspStatus::slip: ++slip; break;
    case analysis::GraspStatus::solver_failure: ++failed; break;
  }
}

std::optional<double> common_actuator_force(const model::HandModel& m, std::string* why) {
  if (m.actuators.empty()) {
    if (why) *why = "the design has no actuator";
    return std::nullopt;
  }
  const double f = m.actuators[0].force;
  for (const auto& a : m.actuators)
    if (a.force != f) {
      if (why) *why = "its actuators apply different forces (" + m.actuators[0].name + " " + io::format_significant(f) + " N, " + a.name + " " +
                      io::format_significant(a.force) + " N)";
      return std::nullopt;
    }
  return f;
}

PoolVerdicts judge_pool(const model::HandModel& m, const pool::Pool& p, std::optional<double> tendon_force, int threads) {
  analysis::PoolAnalysisSettings s;
  s.threads = threads;
  s.equilibrium.tendon_force = tendon_force;
  PoolVerdicts v;
  v.ran = true;
  v.tendon_force = tendon_force;
  const auto results = analysis::analyze_pool(m, p, s);
  for (std::size_t i = 0; i < results.size(); ++i) {
    const analysis::GraspStatus st = results[i].status;
    v.status.push_back(st);
    v.total.add(st);
    const std::string& object = p.grasps[i].object;
    auto it = std::find_if(v.per_object.begin(), v.per_object.end(), [&](const auto& e) { return e.first == object; });
    if (it == v.per_object.end()) it = v.per_object.insert(v.per_object.end(), {object, StatusCounts{}});
    it->second.add(st);
  }
  return v;
}

}  // namespace eigenhand::design
