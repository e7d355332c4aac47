#include "lib/validate/placement.hpp"

#include <stdexcept>

namespace eigenhand::validate {

sim::CandidateResult quasistatic_candidate(const model::HandModel& m, const std::vector<double>& values,
                                           const sim::HandGeometry& hand, const geometry::CollisionMesh& object,
                                           const sim::CandidateSettings& s, int k) {
  if (k < 0 || k >= s.count) throw std::invalid_argument("--candidate must lie in [0, -n)");
  const sim::HandAxes axes = sim::infer_hand_axes(m, values, hand, s);
  const auto starts = sim::candidate_poses(object.mesh(), axes, s);
  return sim::run_candidate(m, values, hand, object, axes, starts[static_cast<std::size_t>(k)], s);
}

void apply_closing_contacts(const sim::ClosingSettings& c, MjcfSettings& s) {
  s.friction = c.friction;
  s.contact_model = c.contact_model;
  s.torsion = c.torsion;
}

}  // namespace eigenhand::validate
