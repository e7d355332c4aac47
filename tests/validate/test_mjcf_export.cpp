// MJCF export (lib/validate/mjcf_export): the exported hands load in MuJoCo
// 2.2.2, their tendons give the joint torques of the quasistatic model
// (J_d' delta, sign and size), and at rest under full actuation they settle
// where the quasistatic model puts a free hand; convex pieces of the objects.
#include <gtest/gtest.h>

#include <map>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "lib/geometry/mesh.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/model/tendon.hpp"
#include "lib/sim/closing.hpp"
#include "lib/validate/convex_decomposition.hpp"
#include "lib/validate/mjcf_export.hpp"
#include "lib/validate/mujoco_rollout.hpp"
#include "support/temp_files.hpp"

namespace eigenhand::validate {
namespace {

const std::string kData = EIGENHAND_DATA_DIR;

model::HandModel sdm() { return model::load_design(kData + "/designs/sdm4f"); }
model::HandModel gripper() { return model::load_design(kData + "/designs/gripper2f/gripper2f.yaml"); }

// gripper2f with distinct stiffnesses and offsets per joint (the values of
// tests/sim/test_closing.cpp), so that no joint rests on a limit.
std::vector<double> gripper_values(const model::HandModel& m) {
  std::vector<double> v = m.parameter_values();
  const double k[3] = {0.010, 0.014, 0.020}, l[3] = {0.005, 0.003, -0.002};
  for (int i = 0; i < 3; ++i)
    for (const char* side : {"left", "right"}) {
      v[static_cast<std::size_t>(m.parameter_index.at(std::string("k_") + side + "_" + std::to_string(i + 1)))] = k[i];
      v[static_cast<std::size_t>(m.parameter_index.at(std::string("l_") + side + "_" + std::to_string(i + 1)))] = l[i];
    }
  return v;
}

TEST(MjcfExport, Sdm4fLoadsWithTheModelsStructure) {
  const model::HandModel m = sdm();
  const MjcfExport e = export_mjcf(m, m.parameter_values(), nullptr, {});
  const MujocoSim sim(e);
  const mjModel* mm = sim.model();
  EXPECT_EQ(mm->nbody, 1 + static_cast<int>(m.links.size()));
  EXPECT_EQ(mm->njnt, m.dofs());
  EXPECT_EQ(mm->ntendon, 4);
  EXPECT_EQ(mm->nu, 4);
  EXPECT_EQ(mm->ngeom, static_cast<int>(m.links.size()));  // one box per link
  EXPECT_EQ(mm->opt.cone, mjCONE_ELLIPTIC);
  EXPECT_EQ(mm->opt.gravity[2], 0.0);
  // Joints: stiffness, springref, limits as in the model.
  const model::ResolvedActuation act = model::resolve_actuation(m, m.parameter_values());
  for (int i = 0; i < m.dofs(); ++i) {
    const model::Joint& J = m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(i)])];
    const int j = sim.id(mjOBJ_JOINT, J.name);
    ASSERT_GE(j, 0) << J.name;
    EXPECT_DOUBLE_EQ(mm->jnt_stiffness[j], act.stiffness[i]) << J.name;
    EXPECT_DOUBLE_EQ(mm->qpos_spring[mm->jnt_qposadr[j]], act.rest[i]) << J.name;
    EXPECT_TRUE(mm->jnt_limited[j]);
    EXPECT_DOUBLE_EQ(mm->jnt_range[2 * j], J.lower);
    EXPECT_DOUBLE_EQ(mm->jnt_range[2 * j + 1], J.upper);
  }
  // Geometry: link frames at q = 0 as forward kinematics puts them.
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(m, Eigen::VectorXd::Zero(m.dofs()), poses);
  mjData* d = sim.data();
  for (int i = 0; i < mm->nq; ++i) d->qpos[i] = 0;
  mj_forward(mm, d);
  for (std::size_t l = 0; l < m.links.size(); ++l) {
    const int b = sim.id(mjOBJ_BODY, m.links[l].name);
    ASSERT_GE(b, 0);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(d->xpos[3 * b + k], poses[l].translation()[k], 1e-12) << m.links[l].name;
  }
}

// Cartesian geometry of every shipped hand: at random postures inside the
// joint limits (every joint away from 0), MuJoCo's body frames (xpos, and
// the rotation of xquat) are our forward kinematics' link frames. Joint-space
// checks (stiffness, springs, tendon torques) cannot see an axis flipped or
// a joint origin misplaced in the export; these do.
TEST(MjcfExport, BodyFramesAtRandomPosturesAreTheForwardKinematics) {
  for (const char* design : {"designs/gripper2f/gripper2f.yaml", "designs/sdm4f", "designs/human20", "designs/barrett3f"}) {
    SCOPED_TRACE(design);
    const model::HandModel m = model::load_design(kData + "/" + design);
    const MjcfExport e = export_mjcf(m, m.parameter_values(), nullptr, {});
    const MujocoSim sim(e);
    const mjModel* mm = sim.model();
    mjData* d = sim.data();
    ASSERT_EQ(mm->nq, m.dofs());
    std::mt19937 rng(44);
    double worst_p = 0, worst_r = 0;
    for (int trial = 0; trial < 8; ++trial) {
      Eigen::VectorXd q(m.dofs());
      for (int i = 0; i < m.dofs(); ++i) {
        const model::Joint& J = m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(i)])];
        const double lo = std::isfinite(J.lower) ? J.lower : -1.0, hi = std::isfinite(J.upper) ? J.upper : 1.0;
        // Uniform in the range, kept at least a tenth of it away from 0.
        std::uniform_real_distribution<double> u(lo, hi);
        do q[i] = u(rng);
        while (std::abs(q[i]) < 0.1 * (hi - lo));
        const int j = sim.id(mjOBJ_JOINT, J.name);
        ASSERT_GE(j, 0) << J.name;
        d->qpos[mm->jnt_qposadr[j]] = q[i];
      }
      mj_kinematics(mm, d);
      std::vector<Eigen::Isometry3d> poses;
      model::forward_kinematics(m, q, poses);
      for (std::size_t l = 0; l < m.links.size(); ++l) {
        const int b = sim.id(mjOBJ_BODY, m.links[l].name);
        ASSERT_GE(b, 0) << m.links[l].name;
        const Eigen::Vector3d x(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
        const Eigen::Quaterniond xq(d->xquat[4 * b], d->xquat[4 * b + 1], d->xquat[4 * b + 2], d->xquat[4 * b + 3]);
        const double dp = (x - poses[l].translation()).norm();
        const double dr = (xq.toRotationMatrix() - poses[l].linear()).cwiseAbs().maxCoeff();
        EXPECT_LT(dp, 1e-12) << m.links[l].name << " trial " << trial;
        EXPECT_LT(dr, 1e-12) << m.links[l].name << " trial " << trial;
        worst_p = std::max(worst_p, dp), worst_r = std::max(worst_r, dr);
      }
    }
    std::printf("[ measured ] %s: %zu bodies, position within %.1e m, rotation within %.1e\n", design, m.links.size(), worst_p,
                worst_r);
  }
}

TEST(MjcfExport, FileWithMeshFilesLoadsFromDisk) {
  const model::HandModel m = sdm();
  test::TempDir dir;
  MjcfSettings s;
  s.mesh_file_prefix = "hand.meshes/";
  MjcfObject object;
  object.mesh = geometry::load_mesh(kData + "/pools/objects/mug.obj");
  object.pose.translation() << 0, 0, 0.2;
  const MjcfExport e = export_mjcf(m, m.parameter_values(), &object, s);
  ASSERT_FALSE(e.files.empty());
  write_mjcf(e, dir.file("hand.xml"));
  for (const auto& f : e.files) EXPECT_TRUE(std::filesystem::exists(dir.path() / f.first)) << f.first;
  const MujocoSim sim = MujocoSim::from_file(dir.file("hand.xml"));
  EXPECT_EQ(sim.model()->nmesh, e.object_pieces);
  EXPECT_GE(e.object_pieces, 3);  // the mug's body and handle, each concave
  const int b = sim.id(mjOBJ_BODY, "object");
  ASSERT_GE(b, 0);
  EXPECT_NEAR(sim.model()->body_mass[b], e.object_mass, 1e-12);
  // The keyframe puts the object where it was exported.
  EXPECT_NEAR(sim.data()->xpos[3 * b + 2], 0.2, 1e-12);
}

// MuJoCo's joint torque from the motors at full control equals J_d' F
// (lib/model/tendon.hpp: tau = -(dL/dq)' delta), at several postures, for
// pulleys (sdm4f, fixed tendons) and routing points (gripper2f, spatial).
void expect_tendon_torques(const model::HandModel& m, const std::vector<double>& values,
                           const std::vector<Eigen::VectorXd>& postures) {
  const MjcfExport e = export_mjcf(m, values, nullptr, {});
  const MujocoSim sim(e);
  mjModel* mm = sim.model();
  mjData* d = sim.data();
  const model::ResolvedActuation act = model::resolve_actuation(m, values);
  Eigen::VectorXd F(static_cast<Eigen::Index>(m.actuators.size()));
  for (std::size_t a = 0; a < m.actuators.size(); ++a) F[static_cast<Eigen::Index>(a)] = m.actuators[a].force;
  for (const Eigen::VectorXd& q : postures) {
    for (std::size_t a = 0; a < e.actuator_motors.size(); ++a)
      for (const auto& n : e.actuator_motors[a]) d->ctrl[sim.id(mjOBJ_ACTUATOR, n)] = F[static_cast<Eigen::Index>(a)];
    for (int i = 0; i < m.dofs(); ++i) d->qpos[mm->jnt_qposadr[sim.id(mjOBJ_JOINT, e.dof_joints[i])]] = q[i];
    mj_forward(mm, d);
    std::vector<Eigen::Isometry3d> poses;
    model::forward_kinematics(m, q, poses);
    Eigen::MatrixXd Jd;
    ASSERT_TRUE(model::tendon_jacobian(m, act, poses, Jd));
    const Eigen::VectorXd tau = Jd.transpose() * F;
    for (int i = 0; i < m.dofs(); ++i) {
      const double mj = d->qfrc_actuator[mm->jnt_dofadr[sim.id(mjOBJ_JOINT, e.dof_joints[i])]];
      EXPECT_NEAR(mj, tau[i], 1e-12 + 1e-9 * std::abs(tau[i])) << e.dof_joints[i];
    }
    EXPECT_GT(tau.maxCoeff(), 0);  // flexion
  }
}

TEST(MjcfExport, PulleyTendonTorquesAreJdTransposeDelta) {
  const model::HandModel m = sdm();
  std::vector<Eigen::VectorXd> qs{Eigen::VectorXd::Zero(m.dofs()), Eigen::VectorXd::Constant(m.dofs(), 0.7)};
  expect_tendon_torques(m, m.parameter_values(), qs);
  // The closed form: proximal a_prox delta, distal a_prox torque_ratio delta.
  const MjcfExport e = export_mjcf(m, m.parameter_values(), nullptr, {});
  const MujocoSim sim(e);
  for (const auto& n : e.actuator_motors[0]) sim.data()->ctrl[sim.id(mjOBJ_ACTUATOR, n)] = 5.0;
  mj_forward(sim.model(), sim.data());
  const int p = sim.model()->jnt_dofadr[sim.id(mjOBJ_JOINT, "f3_1")];
  const int q = sim.model()->jnt_dofadr[sim.id(mjOBJ_JOINT, "f3_2")];
  EXPECT_NEAR(sim.data()->qfrc_actuator[p], 5.0 * 0.008, 1e-15);
  EXPECT_NEAR(sim.data()->qfrc_actuator[q], 5.0 * 0.008 * 0.6, 1e-15);
}

TEST(MjcfExport, SpatialTendonTorquesAreJdTransposeDelta) {
  const model::HandModel m = gripper();
  Eigen::VectorXd bent(m.dofs());
  bent << 0.3, 0.6, -0.2, 0.9, 0.1, 0.5;
  expect_tendon_torques(m, gripper_values(m), {Eigen::VectorXd::Zero(m.dofs()), bent});
}

// At rest under the design's full force, a free sdm4f finger sits at the
// README's closed form theta = theta0 + delta a / k, clamped at its limits
// (proximal -25 deg + 1.6 rad; the distal joint on its 1.6 rad limit): the
// shipped hand, and the optimized one of Table 6.1 (the sweep search's
// ratios, twice the tendon force on twice as stiff springs; its MuJoCo
// model has other stiffnesses, pulley radii and motor range).
TEST(MjcfExport, Sdm4fSettlesAtTheQuasistaticRestPosture) {
  const std::map<std::string, double> optimized = {
      {"torque_ratio", 0.748}, {"stiffness_ratio", 0.65}, {"tendon_force", 10.0}, {"k_prox", 0.05}};
  for (const auto& overrides : {std::map<std::string, double>{}, optimized}) {
    const model::HandModel m = model::load_design(kData + "/designs/sdm4f", overrides);
    const std::vector<double> values = m.parameter_values();
    const MjcfExport e = export_mjcf(m, values, nullptr, {});
    const model::ResolvedActuation act = model::resolve_actuation(m, values);
    const Eigen::VectorXd q = settle_hand(e, 1.0, 6.0);
    const double force = m.actuators.at(0).force, ratio = values[static_cast<std::size_t>(m.parameter_index.at("torque_ratio"))];
    double worst = 0;
    for (int i = 0; i < m.dofs(); ++i) {
      const model::Joint& J = m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(i)])];
      const double radius = J.name.back() == '1' ? 0.008 : 0.008 * ratio;
      const double theta = std::clamp(act.rest[i] + force * radius / act.stiffness[i], J.lower, J.upper);
      EXPECT_NEAR(q[i], theta, 1e-4) << J.name << " " << m.actuators.at(0).force << " N";
      worst = std::max(worst, std::abs(q[i] - theta));
    }
    EXPECT_NEAR(q[m.joints[static_cast<std::size_t>(m.joint_index("f1_1"))].dof], -0.436332 + 1.6, 1e-4);
    std::printf("sdm4f (%g N) rest posture: worst |q_mujoco - q_closed_form| = %.3g rad\n", force, worst);
  }
}

// gripper2f (routing points: spatial tendons) with per-joint stiffnesses and
// offsets, as an optimized design has them: MuJoCo's rest posture under the
// full force is the quasistatic model's free equilibrium (lib/sim).
TEST(MjcfExport, Gripper2fSettlesAtTheQuasistaticFreeEquilibrium) {
  const model::HandModel m = gripper();
  const std::vector<double> values = gripper_values(m);
  const MjcfExport e = export_mjcf(m, values, nullptr, {});
  const model::ResolvedActuation act = model::resolve_actuation(m, values);
  Eigen::VectorXd expected = e.start_q;
  std::vector<int> at_limit;
  ASSERT_TRUE(sim::free_equilibrium(m, act, 1.0, std::vector<char>(static_cast<std::size_t>(m.dofs()), 0), expected, 100,
                                    &at_limit));
  const Eigen::VectorXd q = settle_hand(e, 1.0, 8.0);
  for (int i = 0; i < m.dofs(); ++i) EXPECT_NEAR(q[i], expected[i], 1e-4) << e.dof_joints[i];
  EXPECT_GT(expected.cwiseAbs().minCoeff(), 0.1);  // every joint moved
  std::printf("gripper2f rest posture: worst |q_mujoco - q_quasistatic| = %.3g rad\n",
              (q - expected).cwiseAbs().maxCoeff());
}

TEST(ConvexDecomposition, ConvexObjectsStayWhole) {
  for (const char* name : {"cylinder", "box", "sphere", "phone"}) {
    const geometry::Mesh mesh = geometry::load_mesh(kData + "/pools/objects/" + name + ".obj");
    const Decomposition d = decompose(mesh);
    EXPECT_EQ(d.shells, 1) << name;
    EXPECT_EQ(d.pieces.size(), 1u) << name;
    // Exact mass properties for one shell; its hull is the mesh itself.
    const MassProperties exact = mesh_mass_properties(mesh);
    EXPECT_DOUBLE_EQ(d.mass.volume, exact.volume) << name;
    EXPECT_NEAR(d.pieces[0].hull_volume, exact.volume, 1e-7 * exact.volume) << name;  // float32 vertices
    // The ray quadrature agrees with the exact volume.
    EXPECT_NEAR(d.shell_volumes[0], exact.volume, 0.01 * exact.volume) << name;
  }
  // The cylinder (r 0.035, h 0.12, inscribed 64-gon): volume and inertia.
  const geometry::Mesh cyl = geometry::load_mesh(kData + "/pools/objects/cylinder.obj");
  const MassProperties p = mesh_mass_properties(cyl);
  const double v = 0.998394 * M_PI * 0.035 * 0.035 * 0.12;
  EXPECT_NEAR(p.volume, v, 1e-6 * v);
  EXPECT_NEAR(p.inertia(2, 2), v * 0.035 * 0.035 / 2, 0.005 * v * 0.035 * 0.035 / 2);
  EXPECT_NEAR(p.inertia(0, 0), v * (3 * 0.035 * 0.035 + 0.12 * 0.12) / 12, 0.005 * p.inertia(0, 0));
  EXPECT_NEAR(p.centroid.norm(), 0.0, 1e-7);
}

TEST(ConvexDecomposition, ConcaveShellsAreCutAndPiecesStayInside) {
  for (const char* name : {"mug", "flask", "glass", "airplane"}) {
    const geometry::Mesh mesh = geometry::load_mesh(kData + "/pools/objects/" + name + ".obj");
    const Decomposition d = decompose(mesh);
    const Eigen::Vector3d lo = mesh.vertices.colwise().minCoeff().transpose();
    const Eigen::Vector3d hi = mesh.vertices.colwise().maxCoeff().transpose();
    double hull = 0, solid = 0;
    for (const auto& p : d.pieces) {
      for (Eigen::Index i = 0; i < p.vertices.rows(); ++i)
        for (int k = 0; k < 3; ++k) {
          EXPECT_GE(p.vertices(i, k), lo[k] - 1e-12) << name;
          EXPECT_LE(p.vertices(i, k), hi[k] + 1e-12) << name;
        }
      EXPECT_EQ(p.triangles.rows(), 2 * p.vertices.rows() - 4) << name;  // a closed triangulated hull
      hull += p.hull_volume;
      solid += p.solid_volume;
    }
    double shells = 0;
    for (double v : d.shell_volumes) shells += v;
    EXPECT_NEAR(solid, shells, 1e-9 * shells) << name;  // the pieces partition each shell
    EXPECT_GE(hull, solid * (1 - 1e-3)) << name;
    std::printf("%-8s shells %d, pieces %zu, hull excess %.1f%% of the volume\n", name, d.shells, d.pieces.size(),
                100 * d.excess);
  }
  const geometry::Mesh mug = geometry::load_mesh(kData + "/pools/objects/mug.obj");
  const Decomposition d = decompose(mug);
  EXPECT_EQ(d.shells, 2);
  int handle = 0;
  for (const auto& p : d.pieces) handle += p.shell == 1;
  EXPECT_GE(handle, 3);  // the handle's loop is open: no piece spans its hole
  // Union volume (rays) below the sum of the two shells: the handle's capped
  // ends are buried in the wall.
  EXPECT_LT(d.mass.volume, d.shell_volumes[0] + d.shell_volumes[1]);
  const geometry::Mesh plane = geometry::load_mesh(kData + "/pools/objects/airplane.obj");
  EXPECT_EQ(decompose(plane).shells, 4);
}

TEST(ConvexDecomposition, IsDeterministic) {
  const geometry::Mesh mesh = geometry::load_mesh(kData + "/pools/objects/mug.obj");
  const Decomposition a = decompose(mesh), b = decompose(mesh);
  ASSERT_EQ(a.pieces.size(), b.pieces.size());
  for (std::size_t k = 0; k < a.pieces.size(); ++k) EXPECT_EQ(a.pieces[k].vertices, b.pieces[k].vertices);
  MjcfObject object;
  object.mesh = mesh;
  const model::HandModel m = sdm();
  EXPECT_EQ(export_mjcf(m, m.parameter_values(), &object, {}).xml, export_mjcf(m, m.parameter_values(), &object, {}).xml);
}

}  // namespace
}  // namespace eigenhand::validate
