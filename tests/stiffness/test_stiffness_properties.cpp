// Properties K must have whatever the grasp (docs/stiffness.md):
//  - positive semidefinite (symmetric part) on the shipped stable grasps;
//  - symmetric with point contacts at a balanced equilibrium: then every
//    term is a Hessian except H_G, whose skew part is -(1/2)[sum r x lambda]x,
//    zero when the contact torques balance. Soft contacts add torsion terms
//    n . (d omega / dq) that are not a Hessian (the angular velocity is not
//    a gradient): K need not be symmetric then, but it is on a planar hand
//    whose contact normals lie in the plane of motion (gripper2f);
//  - covariant under a change of base frame: rotating the whole grasp by R
//    gives K' = T K T', T = diag(R, R).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "lib/analysis/equilibrium.hpp"
#include "lib/stiffness/pool_stiffness.hpp"
#include "tests/stiffness/pinch.hpp"

namespace eigenhand::stiffness {
namespace {

const pool::Pool& basics() {
  static const pool::Pool p = pool::load_pool(test::data("pools/gripper2f-basics.yaml"), test::gripper2f());
  return p;
}

TEST(StiffnessProperties, PositiveSemidefiniteOnTheShippedStableGrasps) {
  for (TendonModel t : {TendonModel::constant_force, TendonModel::locked}) {
    PoolStiffnessSettings s;
    s.stiffness.tendon = t;
    s.stiffness.tendon_stiffness = t == TendonModel::locked ? 2000.0 : 0.0;
    const std::vector<GraspStiffnessResult> r = pool_stiffness(test::gripper2f(), basics(), s);
    int stable = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (!r[i].analysed) continue;
      ++stable;
      const Vector6d& ev = r[i].stiffness.eigenvalues;
      EXPECT_GE(ev[0], -1e-9 * ev[5]) << basics().grasps[i].id << " " << to_string(t);
      EXPECT_GE(r[i].stiffness.rank, 5) << basics().grasps[i].id;
    }
    EXPECT_EQ(stable, 12);  // the pool's 12 stable grasps (the analysis' verdicts)
  }
}

TEST(StiffnessProperties, SymmetricWithPointContactsAtABalancedEquilibrium) {
  const model::HandModel m = test::stiffness_pinch_model();
  const model::ResolvedActuation act = model::resolve_actuation(m, m.parameter_values());
  const pool::Grasp g = test::stiffness_pinch_grasp(m);
  blocks::GraspBlocks b;
  blocks::build_grasp_blocks(m, act, g, 8, b);
  const std::vector<ContactStiffness> k(2, ContactStiffness{1000.0, 300.0, 0.0});
  for (TendonModel t : {TendonModel::constant_force, TendonModel::locked}) {
    StiffnessSettings s;
    s.tendon = t;
    s.tendon_stiffness = 1500.0;
    const GraspStiffness K = grasp_stiffness(m, act, g, b, test::stiffness_pinch_load(m), k, s);
    EXPECT_LT(K.asymmetry, 1e-9);
  }
  // The shipped pinches with point contacts instead of soft ones, at their own equilibria.
  int checked = 0;
  for (pool::Grasp pg : basics().grasps) {
    if (pg.id.rfind("pinch", 0) != 0) continue;
    for (auto& c : pg.contacts) c.model = model::ContactModel::pcwf;
    blocks::GraspBlocks pb;
    const model::ResolvedActuation a0 = model::resolve_actuation(test::gripper2f(), test::gripper2f().parameter_values());
    blocks::build_grasp_blocks(test::gripper2f(), a0, pg, 8, pb);
    analysis::EquilibriumSettings es;
    es.stops = pg.stops;
    const analysis::EquilibriumResult r = analysis::analyze_equilibrium(test::gripper2f(), pb, es);
    if (r.status != analysis::GraspStatus::stable) continue;
    const GraspStiffnessResult s =
        grasp_stiffness_at(test::gripper2f(), a0, "", pg, 8, r, ContactStiffnessSettings{}, StiffnessSettings{});
    // Balanced to the analysis' tolerance (1e-6 of the normal force): K's skew part is of that order.
    EXPECT_LT(s.stiffness.asymmetry, 1e-5) << pg.id;
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST(StiffnessProperties, OnThePlanarGripperWithSoftContactsOnlyTheForcesMomentIsAsymmetric) {
  // gripper2f's joints turn about z and its contact normals lie in the x-y
  // plane: n . (d omega / dq) = 0, so the torsion terms of H_J that could make
  // K asymmetric vanish. What is left is H_G = sum [f_i]x [r_i]x, whose
  // antisymmetric part is sum [f_i x r_i]x: K - K' = [M]x in the rotation
  // block, M = sum r_i x f_i the moment of the contact forces about the
  // origin. At balance M = -(the contacts' torsions), so K is symmetric
  // exactly when the soft contacts carry no net torsion; the test asserts the
  // whole difference, to rounding, whatever force split the QP picked.
  PoolStiffnessSettings s;
  const std::vector<GraspStiffnessResult> r = pool_stiffness(test::gripper2f(), basics(), s);
  int checked = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!r[i].analysed) continue;
    const GraspStiffness& k = r[i].stiffness;
    // force columns of G have the identity on top; they come in contact order
    Eigen::Vector3d M = Eigen::Vector3d::Zero();
    std::size_t contact = 0;
    for (Eigen::Index c = 0; c + 2 < k.Gc.cols(); ++c) {
      if (k.Gc.block(0, c, 3, 3).isIdentity(0.0)) {
        M += k.Gc.block(3, c, 3, 3) * r[i].load.forces.at(contact++);
        c += 2;
      }
    }
    ASSERT_EQ(contact, r[i].load.forces.size()) << basics().grasps[i].id;
    Matrix6d expected = Matrix6d::Zero();
    expected.block<3, 3>(3, 3) << 0, -M.z(), M.y(), M.z(), 0, -M.x(), -M.y(), M.x(), 0;
    const Matrix6d diff = k.K - k.K.transpose();
    EXPECT_LT((diff - expected).norm(), 1e-9 * k.K.norm()) << basics().grasps[i].id << " |M| " << M.norm();
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

// The grasp and its model rotated by R about the base origin: the proximal
// joints' origins, the palm's routing points and contacts, the object origin
// and the loads.
struct Rotated {
  model::HandModel m;
  model::ResolvedActuation act;
  pool::Grasp g;
  GraspLoad load;
};

Rotated rotate(const model::HandModel& m0, const pool::Grasp& g0, const GraspLoad& l0, const Eigen::Matrix3d& R) {
  Rotated r{m0, model::resolve_actuation(m0, m0.parameter_values()), g0, l0};
  for (auto& j : r.m.joints)
    if (j.parent_link == 0) j.origin = Eigen::Isometry3d(R) * j.origin;
  for (auto& route : r.act.routes)
    for (std::size_t k = 0; k < route.points.size(); ++k)
      if (route.links[k] == 0) route.points[k] = R * route.points[k];
  for (auto& c : r.g.contacts)
    if (c.link == 0) {
      c.position = R * c.position;
      c.normal = R * c.normal;
    }
  r.g.object_origin = R * g0.object_origin;
  for (auto& f : r.load.forces) f = R * f;
  return r;
}

TEST(StiffnessProperties, CovariantUnderARotationOfTheBaseFrame) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  Matrix6d T = Matrix6d::Zero();
  T.topLeftCorner<3, 3>() = R;
  T.bottomRightCorner<3, 3>() = R;
  const model::HandModel& m = test::gripper2f();
  const model::ResolvedActuation act = model::resolve_actuation(m, m.parameter_values());
  int checked = 0;
  for (const pool::Grasp& g : basics().grasps) {
    blocks::GraspBlocks b;
    blocks::build_grasp_blocks(m, act, g, basics().friction_edges, b);
    analysis::EquilibriumSettings es;
    es.stops = g.stops;
    const analysis::EquilibriumResult eq = analysis::analyze_equilibrium(m, b, es);
    if (eq.status != analysis::GraspStatus::stable) continue;
    const GraspLoad load = load_from_equilibrium(g, b, basics().friction_edges, eq);
    const std::vector<ContactStiffness> k = contact_stiffnesses(basics().file, g, eq.normal_forces, {});
    for (TendonModel t : {TendonModel::constant_force, TendonModel::locked}) {
      StiffnessSettings s;
      s.tendon = t;
      s.tendon_stiffness = 2000.0;
      const GraspStiffness K = grasp_stiffness(m, act, g, b, load, k, s);
      const Rotated rg = rotate(m, g, load, R);
      blocks::GraspBlocks rb;
      blocks::build_grasp_blocks(rg.m, rg.act, rg.g, basics().friction_edges, rb);
      const GraspStiffness Kr = grasp_stiffness(rg.m, rg.act, rg.g, rb, rg.load, k, s);
      EXPECT_LT((Kr.K - T * K.K * T.transpose()).norm(), 1e-7 * K.K.norm()) << g.id;
      EXPECT_NEAR(Kr.eigenvalues[0], K.eigenvalues[0], 1e-7 * K.eigenvalues[5]) << g.id;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 12);
}

}  // namespace
}  // namespace eigenhand::stiffness
