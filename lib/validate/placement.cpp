#include "lib/validate/placement.hpp"

#include <stdexcept>

namespace eigenhand::validate {

Eigen::Isometry3d pose_from_xyz_rpy(const std::vector<double>& xyz, const std::vector<double>& rpy) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (xyz.size() == 3) T.translation() << xyz[0], xyz[1], xyz[2];
  if (rpy.size() == 3)
    T.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
  return T;
}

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
