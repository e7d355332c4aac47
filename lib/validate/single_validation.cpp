#include "lib/validate/single_validation.hpp"

#include <chrono>
#include <stdexcept>

#include "lib/model/link_shapes.hpp"
#include "lib/io/elapsed.hpp"
#include "lib/validate/placement.hpp"

namespace eigenhand::validate {
namespace {

MjcfSettings checked_mjcf(const SingleValidationRequest& r) {
  MjcfSettings ms = r.mjcf;
  apply_closing_contacts(r.closing, ms);
  std::string why;
  if (!ms.IsValid(&why)) throw std::invalid_argument(why);
  if (!r.rollout.IsValid(&why)) throw std::invalid_argument(why);
  return ms;
}

// The closing at the given pose, timed.
sim::CandidateResult close_at_pose(const model::HandModel& m, const std::vector<double>& values,
                                   const sim::HandGeometry& hand, const geometry::CollisionMesh& cm,
                                   const SingleValidationRequest& r, const sim::ClosingSettings& closing) {
  sim::CandidateResult q;
  q.object_pose = pose_from_xyz_rpy(r.position, r.rpy);
  const geometry::Mesh& om = cm.mesh();
  q.object_origin = q.object_pose * (0.5 * (om.vertices.colwise().minCoeff() + om.vertices.colwise().maxCoeff()).transpose());
  const auto t0 = std::chrono::steady_clock::now();
  q.closing = sim::simulate_closing(m, values, hand, cm, q.object_pose, q.object_origin, closing);
  q.seconds = io::seconds_since(t0);
  return q;
}

}  // namespace

SingleValidation run_single_validation(const model::HandModel& m, const SingleValidationRequest& r) {
  if (r.candidate >= 0 && (!r.position.empty() || !r.rpy.empty()))
    throw std::invalid_argument("give --candidate or --position/--rpy, not both");
  const std::vector<double> values = m.parameter_values();
  SingleValidation v;
  v.mjcf = checked_mjcf(r);
  const sim::HandGeometry hand = sim::make_hand_geometry(m, model::load_link_meshes(m));
  v.object.mesh = sim::load_object_mesh(r.object_file, r.object);
  v.object.density = r.density;
  const geometry::CollisionMesh cm(v.object.mesh);
  sim::CandidateSettings s;
  s.count = r.count;
  s.closing = r.closing;
  std::string why;
  if (!s.IsValid(&why)) throw std::invalid_argument(why);
  v.quasistatic = r.candidate >= 0 ? quasistatic_candidate(m, values, hand, cm, s, r.candidate)
                                   : close_at_pose(m, values, hand, cm, r, s.closing);
  v.object.pose = v.quasistatic.object_pose;
  v.exported = export_mjcf(m, values, &v.object, v.mjcf);
  RolloutSettings rs = r.rollout;
  if (r.trace) rs.trace_interval = 0.005;
  v.rollout = run_rollout(v.exported, rs);
  return v;
}

}  // namespace eigenhand::validate
