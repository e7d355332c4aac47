#include "lib/stiffness/pool_stiffness.hpp"

#include <limits>

#include "lib/parallel/parallel_for.hpp"
#include "lib/quality/gws.hpp"

namespace eigenhand::stiffness {

GraspStiffnessResult grasp_stiffness_at(const model::HandModel& m, const model::ResolvedActuation& act,
                                        const std::string& pool_file, const pool::Grasp& g, int friction_edges,
                                        const analysis::EquilibriumResult& eq, const ContactStiffnessSettings& cs,
                                        const StiffnessSettings& ss) {
  GraspStiffnessResult r;
  r.equilibrium = eq;
  r.rho = quality::gws_length_scale(m, g);
  if (eq.status != analysis::GraspStatus::stable) return r;
  blocks::GraspBlocks b;
  blocks::build_grasp_blocks(m, act, g, friction_edges, b);
  r.load = load_from_equilibrium(g, b, friction_edges, eq);
  const std::vector<ContactStiffness> k = contact_stiffnesses(pool_file, g, eq.normal_forces, cs);
  StiffnessSettings s = ss;
  s.rho = r.rho;
  r.stiffness = grasp_stiffness(m, act, g, b, r.load, k, s);
  r.quality = stiffness_quality(g, b, r.load, r.stiffness);
  r.analysed = true;
  return r;
}

std::vector<GraspStiffnessResult> pool_stiffness(const model::HandModel& m, const pool::Pool& p,
                                                 const PoolStiffnessSettings& s) {
  const model::ResolvedActuation act = model::resolve_actuation(m, m.parameter_values());
  std::vector<GraspStiffnessResult> out(p.grasps.size());
  // An input error in one grasp (its soft_model) is rethrown after the loop,
  // the first in pool order, so that the message does not depend on threads.
  std::vector<std::exception_ptr> errors(p.grasps.size());
  parallel::parallel_for(p.grasps.size(), s.threads, [&](std::size_t i, int) {
    try {
      blocks::GraspBlocks b;
      blocks::build_grasp_blocks(m, act, p.grasps[i], p.friction_edges, b);
      analysis::EquilibriumSettings es = s.equilibrium;
      es.stops.insert(es.stops.end(), p.grasps[i].stops.begin(), p.grasps[i].stops.end());
      const analysis::EquilibriumResult eq = analysis::analyze_equilibrium(m, b, es);
      out[i] = grasp_stiffness_at(m, act, p.file, p.grasps[i], p.friction_edges, eq, s.contact, s.stiffness);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  });
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return out;
}

double candidate_stiffness_quality(const model::HandModel& m, const pool::Grasp& g, int friction_edges,
                                   const analysis::EquilibriumResult& final_qp, const ContactStiffnessSettings& cs,
                                   const StiffnessSettings& ss) {
  const model::ResolvedActuation act = model::resolve_actuation(m, m.parameter_values());
  const GraspStiffnessResult r = grasp_stiffness_at(m, act, "", g, friction_edges, final_qp, cs, ss);
  return r.analysed ? r.quality.min_eigenvalue : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace eigenhand::stiffness
