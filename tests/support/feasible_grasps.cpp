#include "tests/support/feasible_grasps.hpp"

#include <random>
#include <stdexcept>

#include "lib/blocks/grasp_blocks.hpp"

namespace eigenhand::testdata {
using blocks::build_grasp_blocks;
using blocks::GraspBlocks;


std::vector<pool::Grasp> feasible_random_grasps(const model::HandModel& m, const FeasibleGraspSpec& spec, int count,
                                                std::uint64_t seed) {
  const auto act = model::resolve_actuation(m, m.parameter_values());
  for (int d = 0; d < m.dofs(); ++d)
    if (!(act.stiffness[d] > 0)) throw std::invalid_argument("feasible_random_grasps: every joint needs a spring");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<pool::Grasp> out;
  blocks::GraspBlocks b;
  std::uint64_t draw = seed;
  for (int g = 0; g < count; ++g) {
    bool made = false;
    for (int attempt = 0; attempt < spec.max_attempts && !made; ++attempt) {
      pool::Grasp grasp = random_grasps(m, spec.contacts, 1, ++draw * 0x9E3779B97F4A7C15ull).front();
      build_grasp_blocks(m, act, grasp, spec.friction_edges, b);
      // Sparse random weights: a few generators per contact, scaled to the force.
      Eigen::VectorXd y = Eigen::VectorXd::Zero(b.generators());
      for (const auto& c : b.contacts)
        for (int k = 0; k < 3; ++k) y[c.col0 + static_cast<int>(u(rng) * c.cols) % c.cols] += u(rng);
      y *= spec.total_normal_force / std::max(y.sum(), 1e-300);
      Eigen::VectorXd delta(b.actuators);
      for (int a = 0; a < b.actuators; ++a)
        delta[a] = spec.tendon_force ? *spec.tendon_force : spec.tendon_min + (spec.tendon_max - spec.tendon_min) * u(rng);
      bool converged = false, inside = true;
      for (int it = 0; it < 200 && inside; ++it) {
        const Eigen::VectorXd tau = b.JcT_D * y - b.Jd.transpose() * delta;
        const Eigen::VectorXd q = act.rest - tau.cwiseQuotient(act.stiffness);
        for (int d = 0; d < m.dofs(); ++d) {
          const auto& j = m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(d)])];
          inside = inside && q[d] > j.lower && q[d] < j.upper && std::abs(q[d]) < 1.25;
        }
        const double change = (q - grasp.q).cwiseAbs().maxCoeff();
        grasp.q = q;
        blocks::build_grasp_blocks(m, act, grasp, spec.friction_edges, b);
        if (change < 1e-13) {
          converged = true;
          break;
        }
      }
      if (!converged || !inside || !b.tendons_defined) continue;
      grasp.id = "feasible-" + std::to_string(g);
      out.push_back(std::move(grasp));
      made = true;
    }
    if (!made) throw std::invalid_argument("feasible_random_grasps: no feasible posture found; lower the forces");
  }
  return out;
}

}  // namespace eigenhand::testdata
