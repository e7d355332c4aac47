// The planner's problem (thesis ch. 4): state layout, legality (joint limits,
// collision, a hand inside the object), the energy against the contact
// quality computed by hand from the kinematics, distinctness, and a short
// seeded plan on gripper2f that closes its best pre-grasps reproducibly.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <random>

#include "lib/geometry/mesh.hpp"
#include "lib/model/link_shapes.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/planner/contact_energy.hpp"
#include "lib/planner/grasp_planner.hpp"
#include "tests/support/fixtures.hpp"

using namespace eigenhand;

namespace {

struct Gripper {
  const model::HandModel& m = test::gripper2f();
  planner::EigengraspFile eg = planner::load_eigengrasps(test::data("designs/gripper2f"), m);
  sim::HandGeometry hand = sim::make_hand_geometry(m, model::load_link_meshes(m));
};

const Gripper& gripper() {
  static const Gripper g;
  return g;
}

// State: palm at p with rotation vector r, amplitudes a.
Eigen::VectorXd state(const Eigen::Vector3d& p, const Eigen::Vector3d& r, double a1, double a2) {
  Eigen::VectorXd x(8);
  x << p, r, a1, a2;
  return x;
}

}  // namespace

TEST(GraspPlanner, StateLayoutAndBounds) {
  const Gripper& g = gripper();
  const geometry::Mesh cyl = geometry::load_mesh(test::data("pools/objects/cylinder.obj"));  // r 0.035, h 0.12
  const planner::EigengraspProblem p(g.m, g.eg, g.hand, cyl, planner::PlannerSettings{});
  ASSERT_EQ(p.variables(), 8);
  EXPECT_NEAR(p.object_size(), 0.12, 1e-6);
  // Reach: the fingertip corner (0.036, 0.116, 0.01) at the straight origin
  // posture (distal joint at y = 0.08, link end d + r = 0.036 beyond it).
  EXPECT_NEAR(p.reach(), std::sqrt(0.036 * 0.036 + 0.116 * 0.116 + 0.01 * 0.01), 1e-9);
  EXPECT_NEAR(p.lower()[2], -0.06 - p.reach(), 1e-6);
  EXPECT_DOUBLE_EQ(p.upper()[4], M_PI);
  EXPECT_DOUBLE_EQ(p.lower()[6], -0.6);
  EXPECT_DOUBLE_EQ(p.upper()[7], 0.5);
  const Eigen::VectorXd x = state(Eigen::Vector3d(0.01, -0.2, 0.03), Eigen::Vector3d(0, 0, M_PI / 2), 0.3, 0.1);
  const Eigen::Isometry3d t = p.hand_in_object(x);
  EXPECT_LE((t.translation() - Eigen::Vector3d(0.01, -0.2, 0.03)).norm(), 1e-15);
  EXPECT_LE((t.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  const Eigen::VectorXd q = p.posture(x);
  EXPECT_DOUBLE_EQ(q[0], 0.3 - 0.1);  // left_1 = flexion - curl
  EXPECT_DOUBLE_EQ(q[1], 0.3 + 0.1);
}

TEST(GraspPlanner, EnergyIsTheContactQualityOfTheDesiredContacts) {
  const Gripper& g = gripper();
  const geometry::Mesh cyl = geometry::load_mesh(test::data("pools/objects/cylinder.obj"));
  const planner::EigengraspProblem p(g.m, g.eg, g.hand, cyl, planner::PlannerSettings{});
  // Palm below the cylinder's side (axis z in the object frame), fingers
  // pointing +y toward it and opened outward (every joint at -0.5 rad), the
  // hand's z along the object's z.
  const Eigen::VectorXd x = state(Eigen::Vector3d(0, -0.06, 0), Eigen::Vector3d::Zero(), -0.5, 0.0);
  const auto qual = p.quality(x);
  ASSERT_TRUE(qual.has_value());
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(g.m, p.posture(x), poses);
  std::vector<Eigen::Vector3d> pts, nrm;
  for (const auto& c : g.eg.desired_contacts) {
    pts.push_back(p.hand_in_object(x) * poses[c.link] * c.position);
    nrm.push_back(p.hand_in_object(x).linear() * poses[c.link].linear() * c.normal);
  }
  const planner::ContactQuality ref = planner::contact_quality(pts, nrm, geometry::MeshQuery(cyl));
  EXPECT_NEAR(*qual, ref.q, 1e-12);
  // The palm's middle desired contact faces the cylinder 0.025 m away (a
  // vertex of its 64-gon at y = -0.035, float32): Delta = 0.025/0.05 + 0 = 0.5.
  EXPECT_NEAR(ref.deltas[1], 0.5, 1e-6);
  auto energy = p.annealing_problem().energy;
  EXPECT_NEAR(*energy(x), -ref.q, 1e-12);
}

TEST(GraspPlanner, IllegalStates) {
  const Gripper& g = gripper();
  const geometry::Mesh cyl = geometry::load_mesh(test::data("pools/objects/cylinder.obj"));
  const planner::EigengraspProblem p(g.m, g.eg, g.hand, cyl, planner::PlannerSettings{});
  // Joint limits: flexion -0.6 with curl 0.5 puts left_1 at -1.1 < -1.0;
  // -0.5 with 0.5 puts it on the limit (straight fingers turned 1 rad outward).
  EXPECT_FALSE(p.quality(state(Eigen::Vector3d(0, -0.3, 0), Eigen::Vector3d::Zero(), -0.6, 0.5)).has_value());
  EXPECT_TRUE(p.quality(state(Eigen::Vector3d(0, -0.3, 0), Eigen::Vector3d::Zero(), -0.5, 0.5)).has_value());
  // The palm through the cylinder.
  EXPECT_FALSE(p.quality(state(Eigen::Vector3d(0, -0.03, 0), Eigen::Vector3d::Zero(), 0, 0)).has_value());
  // The whole hand inside a large box: no surface crosses it, still illegal.
  const geometry::Mesh big = geometry::box_mesh(Eigen::Vector3d::Constant(0.6));
  const planner::EigengraspProblem pb(g.m, g.eg, g.hand, big, planner::PlannerSettings{});
  EXPECT_FALSE(pb.quality(state(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0, 0)).has_value());
  // Outside it, fingers pointing away (turned pi about z).
  EXPECT_TRUE(pb.quality(state(Eigen::Vector3d(0, -0.35, 0), Eigen::Vector3d(0, 0, M_PI), 0, 0)).has_value());
  // Fingers curled into each other: flexion 1.0 with curl 0.3 (0.7, 1.3,
  // 1.3 rad) folds both middle links across the palm's front, where they cross.
  EXPECT_FALSE(p.quality(state(Eigen::Vector3d(0, -0.4, 0), Eigen::Vector3d::Zero(), 1.0, 0.3)).has_value());
  planner::PlannerSettings no_self;
  no_self.self_collision = false;
  const planner::EigengraspProblem ps(g.m, g.eg, g.hand, cyl, no_self);
  EXPECT_TRUE(ps.quality(state(Eigen::Vector3d(0, -0.4, 0), Eigen::Vector3d::Zero(), 1.0, 0.3)).has_value());
}

TEST(GraspPlanner, DistinctByPositionOrOrientation) {
  const Gripper& g = gripper();
  const geometry::Mesh cyl = geometry::load_mesh(test::data("pools/objects/cylinder.obj"));  // size 0.12: 20% = 0.024 m
  const planner::EigengraspProblem p(g.m, g.eg, g.hand, cyl, planner::PlannerSettings{});
  const Eigen::VectorXd a = state(Eigen::Vector3d(0, -0.1, 0), Eigen::Vector3d(0.1, 0.2, 0.3), 0, 0);
  Eigen::VectorXd b = a;
  b[0] += 0.023;
  b[7] = 0.4;  // amplitudes do not count
  EXPECT_FALSE(p.distinct(a, b));
  b[0] = 0.025;
  EXPECT_TRUE(p.distinct(a, b));
  // 19 and 21 degrees about a fixed axis composed with a's rotation.
  for (const double deg : {19.0, 21.0}) {
    const Eigen::Matrix3d r = p.hand_in_object(a).linear() * Eigen::AngleAxisd(deg * M_PI / 180, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
    const Eigen::AngleAxisd aa(r);
    Eigen::VectorXd c = a;
    c.segment<3>(3) = aa.angle() * aa.axis();
    EXPECT_EQ(p.distinct(a, c), deg > 20) << deg;
  }
}

TEST(GraspPlanner, ShortPlanIsReproducibleAndClosesItsBest) {
  const Gripper& g = gripper();
  const geometry::Mesh cyl = geometry::load_mesh(test::data("pools/objects/cylinder.obj"));
  planner::PlannerSettings s;
  s.annealing.iterations = 4000;
  s.annealing.best_count = 4;
  s.annealing.seed = 9;
  const sim::ClosingSettings closing;
  const planner::PlanResult a = planner::plan_grasps(g.m, g.eg, g.hand, cyl, "cylinder", s, closing, 2);
  const planner::PlanResult b = planner::plan_grasps(g.m, g.eg, g.hand, cyl, "cylinder", s, closing, 1);
  ASSERT_EQ(a.annealing.status, planner::AnnealStatus::finished);
  ASSERT_EQ(a.grasps.size(), 4u);
  ASSERT_EQ(b.grasps.size(), 4u);
  const planner::EigengraspProblem p(g.m, g.eg, g.hand, cyl, s);
  for (std::size_t i = 0; i < a.grasps.size(); ++i) {
    const auto& ga = a.grasps[i];
    EXPECT_EQ(ga.state, b.grasps[i].state);
    EXPECT_EQ(ga.closing.status, b.grasps[i].closing.status);
    EXPECT_EQ(ga.closing.q, b.grasps[i].closing.q);
    EXPECT_EQ(ga.form_closed, b.grasps[i].form_closed);
    EXPECT_EQ(ga.grasp.id, "cylinder-plan-s9-" + std::to_string(i));
    EXPECT_NEAR(ga.quality, *p.quality(ga.state), 1e-12);
    if (i > 0) {
      EXPECT_GE(a.grasps[i - 1].quality, ga.quality);
    }
    for (std::size_t j = 0; j < i; ++j) EXPECT_TRUE(p.distinct(a.grasps[j].state, ga.state));
    if (ga.form_closed) {
      EXPECT_GT(ga.gws.epsilon, 0);
      EXPECT_FALSE(ga.grasp.contacts.empty());
    }
    // The closing starts from the pre-grasp: a contact-free pre-grasp touches nothing before closing.
    EXPECT_NE(ga.closing.status, sim::ClosingStatus::initial_collision);
  }
  EXPECT_EQ(a.form_closed, b.form_closed);
  // Annealing improves on blind search: its best pre-grasp beats the best of
  // 100 legal states drawn uniformly in the same bounds (seeded), each
  // scored by the same quality.
  std::mt19937 rng(167);
  double blind = -std::numeric_limits<double>::infinity();
  int legal = 0;
  for (int t = 0; t < 1000 && legal < 100; ++t) {
    Eigen::VectorXd x(p.variables());
    for (int i = 0; i < p.variables(); ++i) x[i] = std::uniform_real_distribution<double>(p.lower()[i], p.upper()[i])(rng);
    if (const auto q = p.quality(x)) blind = std::max(blind, *q), ++legal;
  }
  ASSERT_EQ(legal, 100);
  std::printf("[ measured ] best annealed quality %.4f, best of 100 uniform legal states %.4f\n", a.grasps[0].quality, blind);
  EXPECT_GT(a.grasps[0].quality, blind);
  EXPECT_GT(a.grasps[0].quality, 0.0);
}
