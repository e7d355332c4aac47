#include "lib/pool/transpose.hpp"

#include <algorithm>
#include <stdexcept>

#include "lib/model/kinematics.hpp"

namespace eigenhand::pool {

namespace {

// "left_X" <-> "right_X"; "" if the name is neither.
std::string mirror_name(const std::string& n) {
  if (n.rfind("left_", 0) == 0) return "right_" + n.substr(5);
  if (n.rfind("right_", 0) == 0) return "left_" + n.substr(6);
  return "";
}

Eigen::Vector3d flip(const Eigen::Vector3d& v) { return Eigen::Vector3d(-v.x(), v.y(), -v.z()); }

}  // namespace

std::string transposed_id(const std::string& id) {
  if (id.size() >= 2 && id.compare(id.size() - 2, 2, "-T") == 0) return id.substr(0, id.size() - 2);
  return id + "-T";
}

TransposeMap transpose_map(const model::HandModel& m) {
  const std::string who = "design '" + m.name + "' cannot be transposed: ";
  TransposeMap t;
  t.link.assign(m.links.size(), -1);
  t.link[0] = 0;
  for (std::size_t l = 1; l < m.links.size(); ++l) {
    const std::string other = mirror_name(m.links[l].name);
    if (other.empty()) throw std::invalid_argument(who + "link '" + m.links[l].name + "' is not named left_* or right_*");
    const int o = m.link_index(other);
    if (o < 0) throw std::invalid_argument(who + "link '" + m.links[l].name + "' has no mirror '" + other + "'");
    t.link[l] = o;
  }
  t.dof.assign(static_cast<std::size_t>(m.dofs()), -1);
  for (int d = 0; d < m.dofs(); ++d) {
    const model::Joint& j = m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(d)])];
    const std::string other = mirror_name(j.name);
    if (other.empty()) throw std::invalid_argument(who + "joint '" + j.name + "' is not named left_* or right_*");
    const int oj = m.joint_index(other);
    if (oj < 0 || m.joints[static_cast<std::size_t>(oj)].dof < 0)
      throw std::invalid_argument(who + "joint '" + j.name + "' has no movable mirror '" + other + "'");
    const model::Joint& jo = m.joints[static_cast<std::size_t>(oj)];
    if (jo.lower != j.lower || jo.upper != j.upper)
      throw std::invalid_argument(who + "joints '" + j.name + "' and '" + other + "' have different limits");
    t.dof[static_cast<std::size_t>(d)] = jo.dof;
  }
  // Kinematic check: T_mirror(l)(q^T) = F T_l(q) F with F = diag(-1, 1, -1).
  Eigen::Isometry3d F = Eigen::Isometry3d::Identity();
  F.linear() = Eigen::Vector3d(-1, 1, -1).asDiagonal();
  std::vector<Eigen::Isometry3d> p, pt;
  for (int trial = 0; trial < 2; ++trial) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(m.dofs()), qt(m.dofs());
    if (trial == 1)
      for (int d = 0; d < m.dofs(); ++d) {
        const model::Joint& j = m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(d)])];
        q[d] = j.lower + (j.upper - j.lower) * (0.2 + 0.6 * ((d * 7) % 11) / 10.0);
      }
    for (int d = 0; d < m.dofs(); ++d) qt[t.dof[static_cast<std::size_t>(d)]] = q[d];
    model::forward_kinematics(m, q, p);
    model::forward_kinematics(m, qt, pt);
    for (std::size_t l = 0; l < m.links.size(); ++l) {
      const Eigen::Isometry3d want = F * p[l] * F;
      const Eigen::Isometry3d& got = pt[static_cast<std::size_t>(t.link[l])];
      if ((want.matrix() - got.matrix()).cwiseAbs().maxCoeff() > 1e-9)
        throw std::invalid_argument(who + "its kinematics is not mirror-symmetric about the base y axis (link '" + m.links[l].name +
                                    "' and its mirror disagree)");
    }
  }
  return t;
}

Grasp transpose_grasp(const TransposeMap& map, const Grasp& g) {
  Grasp t = g;
  t.id = transposed_id(g.id);
  for (Eigen::Index d = 0; d < g.q.size(); ++d) t.q[map.dof[static_cast<std::size_t>(d)]] = g.q[d];
  t.object_origin = flip(g.object_origin);
  // A mirror joint has the same limits and the same angle: the same side.
  for (auto& st : t.stops) st.first = map.dof[static_cast<std::size_t>(st.first)];
  std::sort(t.stops.begin(), t.stops.end());
  for (Contact& c : t.contacts) {
    c.link = map.link[static_cast<std::size_t>(c.link)];
    c.position = flip(c.position);
    c.normal = flip(c.normal);
  }
  return t;
}

Grasp transpose_grasp(const model::HandModel& m, const Grasp& g) { return transpose_grasp(transpose_map(m), g); }

}  // namespace eigenhand::pool
