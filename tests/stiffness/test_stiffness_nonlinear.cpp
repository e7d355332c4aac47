// K against the nonlinear compliant equilibrium (lib/stiffness/
// compliant_equilibrium.hpp: exact kinematics, contact springs between the
// points fixed to links and object, joint springs, tendon) solved by Newton
// under a small external wrench w: the object's displacement u(w) - u(0)
// matches C w to first order, so the relative error falls linearly with |w|
// (checked at two magnitudes a factor 10 apart: the error ratio lies in
// [5, 20], and at the smaller one it is below 1e-3).
#include <gtest/gtest.h>

#include <cstdio>

#include "lib/analysis/equilibrium.hpp"
#include "lib/stiffness/compliant_equilibrium.hpp"
#include "lib/stiffness/pool_stiffness.hpp"
#include "tests/stiffness/pinch.hpp"

namespace eigenhand::stiffness {
namespace {

struct Case {
  model::HandModel m;
  model::ResolvedActuation act;
  pool::Grasp g;
  blocks::GraspBlocks b;
  GraspLoad load;
  std::vector<ContactStiffness> k;
  StiffnessSettings s;
};

// Relative first-order errors at |w| = eps and 10 eps along a fixed mixed direction.
std::pair<double, double> first_order_errors(const Case& c, double eps) {
  const GraspStiffness K = grasp_stiffness(c.m, c.act, c.g, c.b, c.load, c.k, c.s);
  EXPECT_EQ(K.rank, 6);
  CompliantSystem sys{&c.m, &c.act, &c.g, &c.b, c.load, c.k, c.s};
  const CompliantSolution u0 = solve_compliant_equilibrium(sys, Vector6d::Zero());
  EXPECT_TRUE(u0.converged);
  Vector6d dir;
  dir << 0.6, -0.3, 0.5, 0.004, -0.006, 0.005;  // N and N m
  double e[2];
  for (int i = 0; i < 2; ++i) {
    const Vector6d w = (i == 0 ? eps : 10 * eps) * dir;
    const CompliantSolution u = solve_compliant_equilibrium(sys, w);
    EXPECT_TRUE(u.converged) << "residual " << u.residual;
    const Vector6d du = u.u - u0.u, lin = K.C * w;
    e[i] = (du - lin).norm() / lin.norm();
  }
  return {e[0], e[1]};
}

void expect_first_order(const Case& c, double eps) {
  const auto [e1, e2] = first_order_errors(c, eps);
  std::printf("relative error %.3g at |w| = eps, %.3g at 10 eps\n", e1, e2);
  EXPECT_LT(e1, 1e-3);
  EXPECT_GT(e2 / e1, 5.0) << e1 << " " << e2;
  EXPECT_LT(e2 / e1, 20.0) << e1 << " " << e2;
}

Case pinch_case(TendonModel t) {
  Case c{test::stiffness_pinch_model(), {}, {}, {}, {}, {}, {}};
  c.act = model::resolve_actuation(c.m, c.m.parameter_values());
  c.g = test::stiffness_pinch_grasp(c.m, model::ContactModel::soft, 0.002);
  blocks::build_grasp_blocks(c.m, c.act, c.g, 8, c.b);
  c.load = test::stiffness_pinch_load(c.m);
  c.k.assign(2, ContactStiffness{1000.0, 500.0, 500.0 * 0.002 * 0.002});
  c.s.tendon = t;
  c.s.tendon_stiffness = t == TendonModel::locked ? 2000.0 : 0.0;
  return c;
}

TEST(StiffnessNonlinear, PinchConstantTension) { expect_first_order(pinch_case(TendonModel::constant_force), 1e-4); }
TEST(StiffnessNonlinear, PinchLockedTendon) { expect_first_order(pinch_case(TendonModel::locked), 1e-4); }

TEST(StiffnessNonlinear, WithoutTheGeometricTermsTheFirstOrderIsLost) {
  // The same comparison with K built without H_J, H_G, T_q: the error no
  // longer falls with |w| (it stays at the geometric terms' share of K).
  Case c = pinch_case(TendonModel::constant_force);
  c.s.geometric_terms = false;
  const GraspStiffness K = grasp_stiffness(c.m, c.act, c.g, c.b, c.load, c.k, c.s);
  Case full = pinch_case(TendonModel::constant_force);
  CompliantSystem sys{&full.m, &full.act, &full.g, &full.b, full.load, full.k, full.s};
  const CompliantSolution u0 = solve_compliant_equilibrium(sys, Vector6d::Zero());
  Vector6d w;
  w << 0, 0, 0, 0, 0, 1e-6;  // a small torque about z: where nu's geometric term acts
  const CompliantSolution u = solve_compliant_equilibrium(sys, w);
  const Vector6d du = u.u - u0.u, lin = K.C * w;
  EXPECT_GT((du - lin).norm() / du.norm(), 1e-3);
}

// Shipped stable grasps of pools/gripper2f-basics.yaml (soft contacts), with the equilibrium's own forces.
Case shipped_case(const std::string& id, TendonModel t) {
  Case c{model::load_design(test::data("designs/gripper2f")), {}, {}, {}, {}, {}, {}};
  c.act = model::resolve_actuation(c.m, c.m.parameter_values());
  const pool::Pool p = pool::load_pool(test::data("pools/gripper2f-basics.yaml"), c.m);
  for (const auto& g : p.grasps)
    if (g.id == id) c.g = g;
  blocks::build_grasp_blocks(c.m, c.act, c.g, p.friction_edges, c.b);
  analysis::EquilibriumSettings es;
  es.stops = c.g.stops;
  const analysis::EquilibriumResult r = analysis::analyze_equilibrium(c.m, c.b, es);
  EXPECT_EQ(r.status, analysis::GraspStatus::stable) << id;
  c.load = load_from_equilibrium(c.g, c.b, p.friction_edges, r);
  ContactStiffnessSettings cs;
  c.k = contact_stiffnesses(p.file, c.g, r.normal_forces, cs);
  c.s.tendon = t;
  c.s.tendon_stiffness = t == TendonModel::locked ? 2000.0 : 0.0;
  c.s.rho = c.g.object_radius.value_or(c.m.length_scale);
  return c;
}

TEST(StiffnessNonlinear, ShippedPinch) { expect_first_order(shipped_case("pinch-cyl-r025", TendonModel::constant_force), 1e-5); }
TEST(StiffnessNonlinear, ShippedPinchLocked) { expect_first_order(shipped_case("pinch-box-w144", TendonModel::locked), 1e-5); }
TEST(StiffnessNonlinear, ShippedWrap) { expect_first_order(shipped_case("envelop-box-w078-h025", TendonModel::constant_force), 1e-4); }

}  // namespace
}  // namespace eigenhand::stiffness
