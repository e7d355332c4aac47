#include "lib/sim/simulate_run.hpp"

#include <stdexcept>

#include "lib/model/link_shapes.hpp"

namespace eigenhand::sim {

Eigen::Isometry3d pose_from_xyz_rpy(const std::vector<double>& xyz, const std::vector<double>& rpy) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (xyz.size() == 3) T.translation() << xyz[0], xyz[1], xyz[2];
  if (rpy.size() == 3)
    T.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
  return T;
}

CandidateResult run_simulate(const model::HandModel& m, const SimulateRequest& r) {
  const std::vector<double> values = m.parameter_values();
  const HandGeometry hand = make_hand_geometry(m, model::load_link_meshes(m));
  const geometry::CollisionMesh object(load_object_mesh(r.object_file, r.object));
  CandidateSettings s;
  s.count = std::max(r.count, r.candidate + 1);
  s.closing = r.closing;
  s.closing.trace = r.trace;
  std::string why;
  if (!s.IsValid(&why)) throw std::invalid_argument(why);
  if (r.candidate >= 0 && !r.position.empty()) throw std::invalid_argument("give --candidate or --position, not both");

  if (r.candidate >= 0) {
    if (r.candidate >= r.count) throw std::invalid_argument("--candidate must be < -n");
    const HandAxes axes = infer_hand_axes(m, values, hand, s);
    const auto starts = candidate_poses(object.mesh(), axes, s);
    return run_candidate(m, values, hand, object, axes, starts[static_cast<std::size_t>(r.candidate)], s);
  }
  CandidateResult out;
  const Eigen::Isometry3d T = pose_from_xyz_rpy(r.position, r.rpy);
  const geometry::Mesh& om = object.mesh();
  out.object_pose = T;
  out.object_origin = T * (0.5 * (om.vertices.colwise().minCoeff() + om.vertices.colwise().maxCoeff()).transpose());
  out.closing = simulate_closing(m, values, hand, object, T, out.object_origin, s.closing);
  return out;
}

}  // namespace eigenhand::sim
