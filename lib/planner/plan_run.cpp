#include "lib/planner/plan_run.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "lib/model/link_shapes.hpp"

namespace eigenhand::planner {

PlanInputs load_plan_inputs(const model::HandModel& model, const std::string& eigengrasps, const std::string& object,
                            int dimensions, const sim::ObjectMeshOptions& mesh) {
  PlanInputs in;
  const std::string eg = eigengrasps.empty()
                             ? (std::filesystem::path(model.design_file).parent_path() / "eigengrasps.yaml").string()
                             : eigengrasps;
  in.eigengrasps = load_eigengrasps(eg, model);
  if (dimensions > 0) {  // the subspace of the first K eigengrasps (the thesis' Figure 4.4 varies K)
    const EigengraspSpace& s = in.eigengrasps.space;
    if (dimensions > s.size())
      throw std::invalid_argument("--dimensions " + std::to_string(dimensions) + ": " + eg + " defines " +
                                  std::to_string(s.size()) + " eigengrasps");
    const std::vector<std::string> names(
        s.names().begin(),
        s.names().begin() + std::min<std::ptrdiff_t>(dimensions, static_cast<std::ptrdiff_t>(s.names().size())));
    in.eigengrasps.space = EigengraspSpace(s.origin(), s.basis().leftCols(dimensions), s.amplitude_min().head(dimensions),
                                           s.amplitude_max().head(dimensions), s.joint_lower(), s.joint_upper(), names);
    if (!in.eigengrasps.variance.empty()) in.eigengrasps.variance.resize(static_cast<std::size_t>(dimensions));
  }
  in.hand = sim::make_hand_geometry(model, model::load_link_meshes(model));
  in.object = sim::load_object_mesh(object, mesh);
  in.object_name = std::filesystem::path(object).stem().string();
  return in;
}

void use_potential_quality(PlannerSettings& s, const sim::ClosingSettings& closing, double length_scale) {
  s.energy = PlannerEnergy::potential_quality;
  s.potential.friction = closing.friction;
  s.potential.friction_edges = closing.gws_friction_edges;
  s.potential.rho = length_scale;
  s.annealing.acceptance_t0 = 0.1;
  s.annealing.acceptance_final = 1e-4;
}

PlanOutcome run_plan(const model::HandModel& model, const EigengraspFile& eigengrasps, const sim::HandGeometry& hand,
                     const geometry::Mesh& object, const std::string& object_name, const PlanRequest& r) {
  if (r.runs < 1) throw std::invalid_argument("--runs must be >= 1");
  if (r.threads < 1) throw std::invalid_argument("--threads must be >= 1");
  std::string why;
  if (!r.closing.IsValid(&why)) throw std::invalid_argument(why);
  if (!r.settings.annealing.IsValid(&why)) throw std::invalid_argument(why);
  PlanOutcome out;
  out.pool.design = model.name;
  out.pool.friction_edges = r.closing.friction_edges;  // the cones the closing's QPs used
  PlannerSettings ps = r.settings;
  std::vector<int> counts;
  for (int run = 0; run < r.runs; ++run) {
    ps.annealing.seed = r.seed + static_cast<std::uint64_t>(run);
    PlanRun pr{ps.annealing.seed, plan_grasps(model, eigengrasps, hand, object, object_name, ps, r.closing, r.threads)};
    out.anneal_seconds += pr.result.anneal_seconds;
    out.closing_seconds += pr.result.closing_seconds;
    for (const PlannedGrasp& g : pr.result.grasps)
      if (g.form_closed) out.pool.grasps.push_back(g.grasp);
    counts.push_back(pr.result.form_closed);
    out.runs.push_back(std::move(pr));
  }
  double var = 0;
  for (int c : counts) out.mean += c;
  out.mean /= static_cast<double>(counts.size());
  for (int c : counts) var += (c - out.mean) * (c - out.mean);
  out.sd = counts.size() > 1 ? std::sqrt(var / static_cast<double>(counts.size() - 1)) : 0.0;
  return out;
}

}  // namespace eigenhand::planner
