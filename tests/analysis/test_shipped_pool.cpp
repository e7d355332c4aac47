// The shipped hand-made pool against numbers computed independently of the
// C++ code (tools/pools/make_gripper2f_basics.py: its own kinematics in
// numpy and an LP/QP check in scipy), and both solvers' verdicts.
#include <gtest/gtest.h>

#include <map>

#include "lib/analysis/pool_analysis.hpp"
#include "tests/support/fixtures.hpp"

using namespace eigenhand;
using analysis::GraspStatus;

namespace {

const pool::Pool& basics() {
  static const pool::Pool p = pool::load_pool(test::data("pools/gripper2f-basics.yaml"), test::gripper2f());
  return p;
}

std::map<std::string, analysis::EquilibriumResult> analyze(const pool::Pool& p, solvers::Backend backend) {
  analysis::PoolAnalysisSettings s;
  s.equilibrium.backend = backend;
  s.threads = 2;
  const auto r = analysis::analyze_pool(test::gripper2f(), p, s);
  std::map<std::string, analysis::EquilibriumResult> out;
  for (std::size_t i = 0; i < r.size(); ++i) out[p.grasps[i].id] = r[i];
  return out;
}

GraspStatus expected_status(const std::string& id) {
  if (id.rfind("slip", 0) == 0) return GraspStatus::slip;
  if (id.rfind("unbalanced", 0) == 0) return GraspStatus::unbalanced;
  return GraspStatus::stable;
}

}  // namespace

TEST(ShippedPool, HoldsWhatTheBriefAsks) {
  int pinches = 0, cyl_wraps = 0, box_wraps = 0;
  for (const auto& g : basics().grasps) {
    pinches += g.id.rfind("pinch-", 0) == 0;
    cyl_wraps += g.id.rfind("envelop-cyl", 0) == 0;
    box_wraps += g.id.rfind("envelop-box", 0) == 0;
  }
  EXPECT_GE(basics().grasps.size(), 12u);
  EXPECT_GE(pinches, 4);
  EXPECT_GE(cyl_wraps, 2);
  EXPECT_GE(box_wraps, 2);
}

TEST(ShippedPool, VerdictsOfBothSolversAreTheIntendedOnes) {
  const auto as = analyze(basics(), solvers::Backend::active_set);
  const auto ip = analyze(basics(), solvers::Backend::ipopt);
  for (const auto& g : basics().grasps) {
    const auto& a = as.at(g.id);
    const auto& i = ip.at(g.id);
    EXPECT_EQ(a.status, expected_status(g.id)) << g.id;
    EXPECT_EQ(a.backend, "active_set") << g.id << ": " << a.message;  // no fallback needed on the shipped pool
    ASSERT_NE(i.status, GraspStatus::solver_failure) << g.id << ": " << i.message;
    switch (expected_status(g.id)) {
      case GraspStatus::slip: EXPECT_EQ(i.status, GraspStatus::slip) << g.id; break;
      case GraspStatus::unbalanced:
        EXPECT_EQ(i.status, GraspStatus::unbalanced) << g.id;
        EXPECT_NEAR(i.unbalanced, a.unbalanced, 1e-6 * a.unbalanced) << g.id;
        break;
      default:
        // An interior-point method reaches a zero optimum only to its own
        // stopping accuracy: Ipopt's least wrench is at most 1e-5 of the
        // normal force where the active-set method balances to 1e-8 (exactly
        // but for the 1e-9 perturbation it applies at degenerate vertices).
        EXPECT_LE(a.unbalanced, 1e-8 * a.total_normal_force) << g.id;
        EXPECT_LE(i.unbalanced, 1e-5 * i.total_normal_force) << g.id;
    }
  }
}

TEST(ShippedPool, SymmetricPinchMatchesIndependentNumbers) {
  const auto r = analyze(basics(), solvers::Backend::active_set);
  const auto& p = r.at("pinch-cyl-r025");
  ASSERT_EQ(p.status, GraspStatus::stable);
  // numpy: delta = 0.0635549296 N, nu = 0.00419418865 N per contact.
  EXPECT_NEAR(p.tendon_forces[0], 0.0635549296, 1e-9);
  ASSERT_EQ(p.normal_forces.size(), 2);
  EXPECT_NEAR(p.normal_forces[0], 0.00419418865, 1e-10);
  EXPECT_NEAR(p.normal_forces[1], 0.00419418865, 1e-10);
  EXPECT_LT(p.unbalanced, 1e-12);
  // numpy: least ||W G x|| = 0.0146249 at delta = 0.130422552 N.
  const auto& u = r.at("unbalanced-offset");
  EXPECT_NEAR(u.unbalanced, 0.0146249, 1e-6);
  EXPECT_NEAR(u.tendon_forces[0], 0.130422552, 1e-8);
  EXPECT_NEAR(r.at("unbalanced-box-hook").unbalanced, 0.0609414, 1e-6);
}

TEST(ShippedPool, StablePinchSlipsWithLowFrictionAndTiltedNormals) {
  // The stable pinch needs a tangential force; with mu = 0.05 and its normals
  // tilted by 0.2 rad about z, no contact force inside the cone balances it.
  pool::Pool p = basics();
  pool::Grasp* pinch = nullptr;
  for (auto& g : p.grasps)
    if (g.id == "pinch-cyl-r030") pinch = &g;
  ASSERT_NE(pinch, nullptr);
  p.grasps = {*pinch};
  EXPECT_EQ(analyze(p, solvers::Backend::active_set).begin()->second.status, GraspStatus::stable);
  for (auto& c : p.grasps[0].contacts) {
    c.friction = 0.05;
    const double s = c.normal.x() > 0 ? 1.0 : -1.0;  // tilt toward the fingertip on both fingers
    c.normal = Eigen::Vector3d(s * std::cos(0.2), std::sin(0.2), 0.0);
  }
  for (const auto backend : {solvers::Backend::active_set, solvers::Backend::ipopt})
    EXPECT_EQ(analyze(p, backend).begin()->second.status, GraspStatus::slip) << solvers::to_string(backend);
}
