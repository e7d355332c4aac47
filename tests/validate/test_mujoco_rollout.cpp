// Dynamic validation (lib/validate/mujoco_rollout): a grasp the quasistatic
// closing calls stable (the centred cylinder of tests/sim/test_closing.cpp)
// holds in MuJoCo under gravity along all six axis directions; a grasp that
// touches nothing does not; rollouts are deterministic.
#include <gtest/gtest.h>

#include "lib/model/link_shapes.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/sim/closing.hpp"
#include "lib/validate/mjcf_export.hpp"
#include "lib/validate/mujoco_rollout.hpp"
#include "lib/validate/placement.hpp"

namespace eigenhand::validate {
namespace {

const std::string kDataDir = EIGENHAND_DATA_DIR;

struct Sdm {
  model::HandModel m = model::load_design(kDataDir + "/designs/sdm4f");
  std::vector<double> values = m.parameter_values();
  sim::HandGeometry hand = sim::make_hand_geometry(m, model::load_link_meshes(m));
};

// The cylinder (r 0.035, h 0.12) lying on the palm, its axis along y, centred
// between the two finger pairs (ClosingSdm4f.CentredCylinderIsEnvelopedAndStable).
Eigen::Isometry3d centred_cylinder_pose() {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  pose.pretranslate(Eigen::Vector3d(0, 0, 0.035 + 5e-5));
  return pose;
}

MjcfExport export_cylinder(const Sdm& h, const Eigen::Isometry3d& pose, double density) {
  MjcfObject object;
  object.mesh = geometry::load_mesh(kDataDir + "/pools/objects/cylinder.obj");
  object.pose = pose;
  object.density = density;
  MjcfSettings s;
  apply_closing_contacts(sim::ClosingSettings{}, s);  // the closing's friction 0.5, soft, e_z 1 mm
  return export_mjcf(h.m, h.values, &object, s);
}

// The closing is stable with GWS epsilon 0.33 and a total normal force of
// 2.4 N at the design's 5 N (quasistatic final QP), so it resists any
// disturbance of size up to about 0.33 x 2.4 = 0.8 N. A light cylinder (a
// cardboard tube: 50 kg/m^3, 23 g, 0.23 N) is well inside that and must hold
// whichever way gravity pulls.
TEST(MujocoRollout, CentredCylinderIsHeldInAllSixDirections) {
  Sdm h;
  const Eigen::Isometry3d pose = centred_cylinder_pose();
  // The quasistatic verdict first: stable.
  const geometry::CollisionMesh cyl(geometry::load_mesh(kDataDir + "/pools/objects/cylinder.obj"));
  const sim::ClosingResult qs =
      sim::simulate_closing(h.m, h.values, h.hand, cyl, pose, pose.translation(), sim::ClosingSettings{});
  ASSERT_EQ(qs.status, sim::ClosingStatus::stable) << qs.message;
  const MjcfExport e = export_cylinder(h, pose, 50.0);
  EXPECT_EQ(e.object_pieces, 1);
  const double weight = 9.81 * e.object_mass;
  EXPECT_NEAR(e.object_mass, 50 * 0.998394 * M_PI * 0.035 * 0.035 * 0.12, 1e-6);
  EXPECT_LT(weight, 0.5 * qs.epsilon * qs.final_qp.normal_forces.sum());
  const RolloutSettings s;
  const RolloutResult r = run_rollout(e, s);
  EXPECT_EQ(r.outcome, "held");
  EXPECT_TRUE(r.held);
  ASSERT_EQ(r.directions.size(), 6u);
  EXPECT_EQ(r.directions_held, 6);
  EXPECT_GE(r.contacts, 5);  // four fingers and the palm at least
  EXPECT_LT(r.release_displacement, 1e-3);
  for (const DirectionResult& d : r.directions) {
    EXPECT_TRUE(d.held) << d.direction.transpose();
    EXPECT_LT(d.max_displacement, 0.5 * s.position_tolerance) << d.direction.transpose();
    // Creep, not slip: at rest at the end of every hold, to well under 1 mm/s
    // (measured 0.02-0.7 um/s).
    EXPECT_LT(d.drift_velocity, 0.01 * s.max_drift_velocity) << d.direction.transpose();
    std::printf("gravity %+.0f %+.0f %+.0f: max %.3g mm, %.3g rad, drift %.3g um/s\n", d.direction.x(), d.direction.y(),
                d.direction.z(), 1e3 * d.max_displacement, d.max_rotation, 1e6 * d.drift_velocity);
  }
  // MuJoCo's closing need not end where the quasistatic one does: there a
  // link that touches stops with every joint up to the palm (Algorithm 2);
  // here a distal link on the object still yields to the proximal joint.
  std::printf("closing: max |q_mujoco - q_quasistatic| = %.3g rad; %d steps, %.3g s\n",
              (r.q_closed - qs.q).cwiseAbs().maxCoeff(), r.steps, r.seconds);
}

// The same grasp with a solid cylinder (500 kg/m^3, 0.23 kg, 2.3 N): along
// its axis only friction holds it, mu x (total normal force) = 0.5 x 1.8 N,
// less than its weight: it slides out. Pressed into the palm it holds.
TEST(MujocoRollout, HeavyCylinderSlipsAlongItsAxisButRestsOnThePalm) {
  Sdm h;
  const MjcfExport e = export_cylinder(h, centred_cylinder_pose(), 500.0);
  const RolloutSettings s;
  const RolloutResult r = run_rollout(e, s);
  ASSERT_EQ(r.directions.size(), 6u);
  EXPECT_EQ(r.outcome, "slipped");
  EXPECT_FALSE(r.held);
  EXPECT_LT(0.5 * r.contact_normal_force, 9.81 * e.object_mass);
  for (const DirectionResult& d : r.directions) {
    const bool into_palm = d.direction.z() < -0.5, axial = std::abs(d.direction.y()) > 0.5;
    if (into_palm) {
      EXPECT_TRUE(d.held);
      EXPECT_LT(d.drift_velocity, 0.01 * s.max_drift_velocity);
    }
    if (axial) {
      EXPECT_FALSE(d.held);
      EXPECT_GT(d.max_displacement, s.position_tolerance);  // gone within the hold
      EXPECT_LT(d.seconds_held, 0.5);
    }
  }
}

// While held, every object closes as a 1 kg one (RolloutSettings::hold_mass):
// the closed posture and grip are then the same for a tube of 50 kg/m^3 and
// a solid of 500, where with its own mass the lighter one lets the fingers
// sink deeper (MuJoCo's contact spring is per unit of effective mass).
TEST(MujocoRollout, TheHeldClosingDoesNotDependOnTheObjectsMass) {
  Sdm h;
  RolloutSettings s;
  s.directions.clear();  // closing and release only
  s.directions.push_back(-Eigen::Vector3d::UnitZ());
  auto closed = [&](double density, double hold_mass) {
    RolloutSettings t = s;
    t.hold_mass = hold_mass;
    return run_rollout(export_cylinder(h, centred_cylinder_pose(), density), t);
  };
  const RolloutResult light = closed(50.0, 1.0), solid = closed(500.0, 1.0);
  ASSERT_EQ(light.q_closed.size(), solid.q_closed.size());
  EXPECT_LT((light.q_closed - solid.q_closed).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(light.contact_normal_force, solid.contact_normal_force, 1e-6 * solid.contact_normal_force);
  const RolloutResult own_light = closed(50.0, 0.0), own_solid = closed(500.0, 0.0);
  EXPECT_GT((own_light.q_closed - own_solid.q_closed).cwiseAbs().maxCoeff(), 1e-6);
  RolloutSettings bad = s;
  bad.hold_mass = -1;
  EXPECT_FALSE(bad.IsValid(nullptr));
}

TEST(MujocoRollout, AGraspWithNoContactIsNotHeld) {
  Sdm h;
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 0.0, 0.0, 0.5;  // half a metre above the palm: the fingers close on nothing
  const MjcfExport e = export_cylinder(h, far, 500.0);
  const RolloutResult r = run_rollout(e, {});
  EXPECT_EQ(r.outcome, "no_contact");
  EXPECT_FALSE(r.held);
  EXPECT_EQ(r.contacts, 0);
}

// The cylinder off to one side, so that only one finger pair touches it: the
// released object is pushed away (ejected) or falls under gravity (slipped).
TEST(MujocoRollout, AOneSidedGraspIsNotHeld) {
  Sdm h;
  Eigen::Isometry3d pose = centred_cylinder_pose();
  pose.translation().x() += 0.06;
  pose.translation().z() += 0.05;
  const RolloutResult r = run_rollout(export_cylinder(h, pose, 50.0), {});
  EXPECT_FALSE(r.held) << r.outcome;
  // The fingers do reach it (a closing on nothing would also be "not held").
  EXPECT_GT(r.contacts, 0);
  EXPECT_TRUE(r.outcome == "ejected" || r.outcome == "slipped") << r.outcome;
}

TEST(MujocoRollout, IsDeterministic) {
  Sdm h;
  const MjcfExport e = export_cylinder(h, centred_cylinder_pose(), 50.0);
  RolloutSettings s;
  s.directions = {Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ()};
  const RolloutResult a = run_rollout(e, s), b = run_rollout(e, s);
  ASSERT_EQ(a.directions.size(), b.directions.size());
  EXPECT_EQ(a.q_closed, b.q_closed);
  EXPECT_EQ(a.contact_normal_force, b.contact_normal_force);
  for (std::size_t k = 0; k < a.directions.size(); ++k) {
    EXPECT_EQ(a.directions[k].max_displacement, b.directions[k].max_displacement);
    EXPECT_EQ(a.directions[k].drift_velocity, b.directions[k].drift_velocity);
  }
}

}  // namespace
}  // namespace eigenhand::validate
