#include "lib/blocks/grasp_blocks.hpp"

#include "lib/blocks/linear_actuation.hpp"
#include "lib/contact/wrench_samples.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/model/tendon.hpp"

#include <utility>

namespace eigenhand::blocks {

Eigen::Matrix<double, 6, 1> object_wrench(const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                                          const Eigen::Vector3d& origin, const Eigen::Vector3d& f, double tn) {
  Eigen::Matrix<double, 6, 1> w;
  w.head<3>() = f;
  w.tail<3>() = (point - origin).cross(f) + tn * normal;
  return w;
}

void build_grasp_blocks(const model::HandModel& m, const model::ResolvedActuation& act, const pool::Grasp& g,
                        int friction_edges, GraspBlocks& out) {
  const int n = m.dofs();
  out.dofs = n;
  out.actuators = act.actuators;
  out.object_origin = g.object_origin;
  model::forward_kinematics(m, g.q, out.poses);

  out.contacts.resize(g.contacts.size());
  int rows = 0, cols = 0;
  for (std::size_t i = 0; i < g.contacts.size(); ++i) {
    const pool::Contact& c = g.contacts[i];
    ContactFrame& f = out.contacts[i];
    const Eigen::Isometry3d& t = out.poses[static_cast<std::size_t>(c.link)];
    f.link = c.link;
    f.model = c.model;
    f.point = t * c.position;
    f.normal = (t.linear() * c.normal).normalized();
    f.row0 = rows;
    f.rows = c.model == model::ContactModel::soft ? 4 : 3;
    f.col0 = cols;
    f.cols = 1 + contact::sample_count(c.model, friction_edges);
    rows += f.rows;
    cols += f.cols;
  }

  out.Jc.setZero(rows, n);
  out.G.setZero(6, cols);
  out.JcT_D.resize(n, cols);
  Eigen::MatrixXd Jv(3, n), Jw(3, n);
  for (std::size_t i = 0; i < g.contacts.size(); ++i) {
    const pool::Contact& c = g.contacts[i];
    const ContactFrame& f = out.contacts[i];
    model::point_jacobian(m, out.poses, f.link, f.point, Jv, Jw);
    out.Jc.middleRows(f.row0, 3) = Jv;
    if (f.rows == 4) out.Jc.row(f.row0 + 3) = f.normal.transpose() * Jw;
    const Eigen::MatrixXd gen = contact::unit_normal_generators(c.model, f.normal, c.friction, c.torsion, friction_edges);
    // J_c' D one contact at a time: D is block diagonal, and a dense D would
    // take memory quadratic in the contacts (1,000 soft contacts: 864 MB).
    out.JcT_D.middleCols(f.col0, f.cols).noalias() = out.Jc.middleRows(f.row0, f.rows).transpose() * gen;
    for (int j = 0; j < f.cols; ++j)
      out.G.col(f.col0 + j) = object_wrench(f.point, f.normal, g.object_origin, gen.col(j).head<3>(), f.rows == 4 ? gen(3, j) : 0.0);
  }
  out.tendons_defined = model::tendon_jacobian(m, act, out.poses, out.Jd);
  out.tau_spring = -act.stiffness.cwiseProduct(g.q - act.rest);
  // Stop columns (pool key `stops`): the side in the stopped joint's row.
  const auto ns = static_cast<Eigen::Index>(g.stops.size());
  out.stops_valid = true;
  for (const auto& [dof, side] : g.stops) out.stops_valid = out.stops_valid && dof >= 0 && dof < n && (side == 1 || side == -1);
  out.stops.setZero(n, out.stops_valid ? ns : 0);
  if (out.stops_valid)
    for (Eigen::Index k = 0; k < ns; ++k) out.stops(g.stops[static_cast<std::size_t>(k)].first, k) = g.stops[static_cast<std::size_t>(k)].second;
  out.B.resize(0, 0);  // until add_linear_actuation: never a previous grasp's
  out.a.resize(0);
}

void add_linear_actuation(const model::HandModel& m, const ActuationLinearization& lin, const pool::Grasp& g,
                          GraspBlocks& out) {
  LinearActuation la = lin.at(m, g.q, out.poses);
  out.B = std::move(la.B);
  out.a = std::move(la.a);
}

Eigen::VectorXd GraspBlocks::tendon_torque(double force) const {
  return Jd.transpose() * Eigen::VectorXd::Constant(actuators, force);
}

}  // namespace eigenhand::blocks
