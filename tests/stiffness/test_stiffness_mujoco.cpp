// K against MuJoCo (lib/validate: the MJCF export, MuJoCo 2.2): the sdm4f
// hand closes on the centred cylinder of tests/validate/test_mujoco_rollout.cpp
// (the object held still while the hand closes, then released, no gravity),
// and comes to rest. From that state we build the grasp (posture, contacts,
// their forces, the motors' tensions) and K, with each contact's normal
// stiffness MuJoCo's own: at rest a soft constraint's force is f = -k r / R
// (k from solref, R = (1 - d)/d * A_ii from solimp and the effective mass),
// so k_n = efc_KBIP[k] / efc_R of the contact's normal row. MuJoCo's friction
// rows have no position spring (noslip makes them stick), so the tangential
// stiffness is taken stiff (100 k_n). A small force on the object's centre
// of mass (xfrc_applied) then moves it, at rest, by an amount compared with
// C w, minus the same run without the force (MuJoCo's creep): along x (the
// fingers' closing direction, held by the joint springs through the
// contacts) and z (into the palm, held by the contacts' springs) the two
// agree within a factor 1.5 (measured: 475 um against 455, 0.092 um against
// 0.091: 4 % and 1 %); along y (the cylinder's axis) only friction holds and
// neither moves.
#include <gtest/gtest.h>

#include <cstdio>

#include "lib/model/link_shapes.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/sim/closing.hpp"
#include "lib/stiffness/grasp_stiffness.hpp"
#include "lib/validate/mjcf_export.hpp"
#include "lib/validate/mujoco_rollout.hpp"
#include "lib/validate/placement.hpp"

namespace eigenhand::stiffness {
namespace {

const std::string kDataDir = EIGENHAND_DATA_DIR;

struct Held {
  validate::MujocoSim sim;
  int ob = -1;
  std::vector<int> qpos;
};

Eigen::Vector3d com(const Held& h) {
  const mjData* d = h.sim.data();
  return Eigen::Vector3d(d->xipos[3 * h.ob], d->xipos[3 * h.ob + 1], d->xipos[3 * h.ob + 2]);
}

void run_steps(const Held& h, int n) {
  for (int k = 0; k < n; ++k) mj_step(h.sim.model(), h.sim.data());
}

TEST(StiffnessMujoco, ObjectDisplacementUnderASmallForceIsCw) {
  const model::HandModel m = model::load_design(kDataDir + "/designs/sdm4f");
  const std::vector<double> values = m.parameter_values();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  pose.pretranslate(Eigen::Vector3d(0, 0, 0.035 + 5e-5));
  validate::MjcfObject object;
  object.mesh = geometry::load_mesh(kDataDir + "/pools/objects/cylinder.obj");
  object.pose = pose;
  object.density = 50.0;
  validate::MjcfSettings ms;
  validate::apply_closing_contacts(sim::ClosingSettings{}, ms);
  ms.contact_model = "pcwf";
  const validate::MjcfExport e = validate::export_mjcf(m, values, &object, ms);

  Held h{validate::MujocoSim(e), -1, {}};
  mjModel* mm = h.sim.model();
  mjData* d = h.sim.data();
  h.sim.reset();
  h.ob = h.sim.id(mjOBJ_BODY, "object");
  const int oj = h.sim.id(mjOBJ_JOINT, "object");
  const int oq = mm->jnt_qposadr[oj], od = mm->jnt_dofadr[oj];
  for (const auto& n : e.dof_joints) h.qpos.push_back(mm->jnt_qposadr[h.sim.id(mjOBJ_JOINT, n)]);
  std::vector<mjtNum> object_q(d->qpos + oq, d->qpos + oq + 7);
  // Close with the object held still (0.4 s ramp, 0.3 s at full force), then release for 2 s.
  for (int k = 0; k < 700; ++k) {
    const double a = std::min(1.0, (k + 1) / 400.0);
    for (std::size_t i = 0; i < e.actuator_motors.size(); ++i)
      for (const auto& name : e.actuator_motors[i]) d->ctrl[h.sim.id(mjOBJ_ACTUATOR, name)] = a * e.actuator_forces[i];
    mj_step(mm, d);
    std::copy(object_q.begin(), object_q.end(), d->qpos + oq);
    for (int i = 0; i < 6; ++i) d->qvel[od + i] = 0;
  }
  run_steps(h, 2000);
  mj_forward(mm, d);

  // The grasp as MuJoCo holds it, in the palm's frame.
  const int palm = h.sim.id(mjOBJ_BODY, m.links[0].name);
  Eigen::Matrix3d Rp;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) Rp(a, b) = d->xmat[9 * palm + 3 * a + b];
  const Eigen::Vector3d tp(d->xpos[3 * palm], d->xpos[3 * palm + 1], d->xpos[3 * palm + 2]);
  auto to_base = [&](const Eigen::Vector3d& x) { return Eigen::Vector3d(Rp.transpose() * (x - tp)); };
  pool::Grasp g;
  g.id = "mujoco";
  g.q.resize(m.dofs());
  for (int i = 0; i < m.dofs(); ++i) g.q[i] = d->qpos[h.qpos[static_cast<std::size_t>(i)]];
  g.object_origin = to_base(com(h));
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(m, g.q, poses);
  GraspLoad load;
  std::vector<ContactStiffness> springs;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int b1 = mm->geom_bodyid[c.geom1], b2 = mm->geom_bodyid[c.geom2];
    if ((b1 == h.ob) == (b2 == h.ob)) continue;
    mjtNum f[6];
    mj_contactForce(mm, d, i, f);
    if (f[0] <= 0) continue;
    const double sign = b2 == h.ob ? 1.0 : -1.0;  // the frame's normal points from geom1 to geom2
    const int hand_body = b2 == h.ob ? b1 : b2;
    Eigen::Vector3d fw = Eigen::Vector3d::Zero(), nw;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) fw[k] += f[r] * c.frame[3 * r + k];
    nw << c.frame[0], c.frame[1], c.frame[2];
    pool::Contact pc;
    pc.link = m.link_index(mj_id2name(mm, mjOBJ_BODY, hand_body));
    ASSERT_GE(pc.link, 0);
    const Eigen::Vector3d p = to_base(Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]));
    pc.position = poses[static_cast<std::size_t>(pc.link)].inverse() * p;
    pc.normal = poses[static_cast<std::size_t>(pc.link)].linear().transpose() * (Rp.transpose() * (sign * nw));
    pc.friction = ms.friction;
    pc.model = model::ContactModel::pcwf;
    g.contacts.push_back(pc);
    load.forces.push_back(Rp.transpose() * (sign * fw));
    load.torsions.push_back(0.0);
    const int row = c.efc_address;
    const double kn = d->efc_KBIP[4 * row] / d->efc_R[row];
    springs.push_back(ContactStiffness{kn, 100 * kn, 0.0});
  }
  ASSERT_GE(g.contacts.size(), 5u);
  load.tendon = Eigen::Map<const Eigen::VectorXd>(e.actuator_forces.data(), static_cast<Eigen::Index>(e.actuator_forces.size()));
  for (int j = 0; j < m.dofs(); ++j) {
    const model::Joint& jt = m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(j)])];
    if (g.q[j] > jt.upper - 1e-3 || g.q[j] < jt.lower + 1e-3) load.locked_dofs.push_back(j);
  }
  const model::ResolvedActuation act = model::resolve_actuation(m, values);
  blocks::GraspBlocks b;
  blocks::build_grasp_blocks(m, act, g, 8, b);
  const GraspStiffness K = grasp_stiffness(m, act, g, b, load, springs, StiffnessSettings{});

  // A force of 1% of the contacts' normal force sum along each axis.
  double total = 0;
  for (const auto& f : load.forces) total += f.norm();
  mjData* rest = mj_makeData(mm);
  mj_copyData(rest, mm, d);
  run_steps(h, 1500);
  const Eigen::Vector3d drift = com(h);
  int compared = 0;
  double along_x = 0;
  for (int axis = 0; axis < 3; ++axis) {
    mj_copyData(d, mm, rest);
    Vector6d w = Vector6d::Zero();
    w[axis] = 0.01 * total;
    const Eigen::Vector3d fw = Rp * w.head<3>();
    for (int k = 0; k < 3; ++k) d->xfrc_applied[6 * h.ob + k] = fw[k];
    run_steps(h, 1500);
    for (int k = 0; k < 3; ++k) d->xfrc_applied[6 * h.ob + k] = 0;
    const Eigen::Vector3d moved = Rp.transpose() * (com(h) - drift);
    const Eigen::Vector3d predicted = (K.C * w).head<3>();
    std::printf("force %.3g N along %c: MuJoCo %.3g um (%.3g %.3g %.3g), predicted %.3g um (%.3g %.3g %.3g)\n", w[axis],
                "xyz"[axis], 1e6 * moved.norm(), 1e6 * moved.x(), 1e6 * moved.y(), 1e6 * moved.z(), 1e6 * predicted.norm(),
                1e6 * predicted.x(), 1e6 * predicted.y(), 1e6 * predicted.z());
    if (axis == 1) {
      // Along the cylinder's axis only friction holds it, and MuJoCo's
      // friction rows have no spring: both say it does not move (below
      // 1e-3 of the displacement along x; measured ~1e-9 um in MuJoCo, 3e-4 um predicted).
      EXPECT_LT(std::abs(moved[1]), 1e-3 * along_x);
      EXPECT_LT(std::abs(predicted[1]), 1e-3 * along_x);
      continue;
    }
    const double along_mj = moved[axis], along_pred = predicted[axis];
    if (axis == 0) along_x = along_mj;
    ASSERT_GT(along_pred, 0.0);  // a stable grasp yields along the push
    EXPECT_LT(along_mj / along_pred, 1.5) << "xyz"[axis];
    EXPECT_GT(along_mj / along_pred, 1.0 / 1.5) << "xyz"[axis];
    ++compared;
  }
  mj_deleteData(rest);
  EXPECT_EQ(compared, 2);
}

}  // namespace
}  // namespace eigenhand::stiffness
