#include "tests/support/random_grasps.hpp"

#include <Eigen/Geometry>
#include <random>
#include <stdexcept>

namespace eigenhand::testdata {
using pool::Contact;


std::vector<Grasp> random_grasps(const model::HandModel& m, const RandomGraspSpec& spec, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto lerp = [&](double a, double b) { return a + (b - a) * u(rng); };
  std::vector<int> links;
  for (const auto& s : spec.sites) {
    const int l = m.link_index(s.link);
    if (l < 0) throw std::invalid_argument("random_grasps: design '" + m.name + "' has no link '" + s.link + "'");
    links.push_back(l);
  }
  std::vector<Grasp> out;
  for (int g = 0; g < count; ++g) {
    Grasp grasp;
    grasp.id = "random-" + std::to_string(g);
    grasp.object = "random";
    grasp.q.resize(m.dofs());
    for (int d = 0; d < m.dofs(); ++d) {
      const auto& j = m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(d)])];
      grasp.q[d] = lerp(std::max(spec.q_min, j.lower), std::min(spec.q_max, j.upper));
    }
    for (int k = 0; k < 3; ++k) grasp.object_origin[k] = lerp(spec.origin_min[k], spec.origin_max[k]);
    for (std::size_t s = 0; s < spec.sites.size(); ++s) {
      const auto& site = spec.sites[s];
      Contact c;
      c.link = links[s];
      for (int k = 0; k < 3; ++k) c.position[k] = lerp(site.point_min[k], site.point_max[k]);
      // Tilt the nominal normal by a random angle about a random perpendicular axis.
      const Eigen::Vector3d n0 = site.normal.normalized();
      Eigen::Vector3d perp = n0.unitOrthogonal();
      perp = Eigen::AngleAxisd(lerp(0, 2 * M_PI), n0) * perp;
      c.normal = (Eigen::AngleAxisd(lerp(0, spec.max_tilt), perp) * n0).normalized();
      c.friction = lerp(spec.friction_min, spec.friction_max);
      c.model = spec.contact_model;
      c.torsion = spec.contact_model == model::ContactModel::soft ? spec.torsion : 0.0;
      grasp.contacts.push_back(c);
    }
    out.push_back(std::move(grasp));
  }
  return out;
}

RandomGraspSpec gripper2f_four_contact_spec(model::ContactModel contact_model, int first, int second) {
  RandomGraspSpec s;
  s.contact_model = contact_model;
  const Eigen::Vector3d lo(0.006, 0.006, -0.002), hi(0.006, 0.034, 0.002);
  for (const char* side : {"left", "right"}) {
    const double sx = std::string(side) == "left" ? 1.0 : -1.0;
    for (int i : {first, second}) {
      RandomContactSite site;
      site.link = std::string(side) + "_" + std::to_string(i);
      site.point_min = Eigen::Vector3d(sx * lo.x(), lo.y(), lo.z());
      site.point_max = Eigen::Vector3d(sx * hi.x(), hi.y(), hi.z());
      site.normal = Eigen::Vector3d(sx, 0, 0);
      s.sites.push_back(site);
    }
  }
  return s;
}

}  // namespace eigenhand::testdata
