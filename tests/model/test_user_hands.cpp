// What a hand written by its user brings: URDF <mimic> joints (against the
// same hand with the coupled joint free, and finite differences),
// package:// mesh paths, <mesh scale>, and the design's rules (every dof
// names its spring, every free parameter is used, a folder's one design).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "lib/model/link_shapes.hpp"
#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/model/package_path.hpp"
#include "lib/model/tendon.hpp"
#include "lib/sweep/sweep_spec.hpp"
#include "lib/validate/mjcf_export.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;
namespace fs = std::filesystem;

namespace {

constexpr double kMultiplier = 0.7, kOffset = 0.1;

// Three revolute joints in a chain, axes not parallel; j2 mimics j1
// (q2 = 0.7 q1 + 0.1) unless `mimic` is false, when it is a dof of its own.
std::string chain_urdf(bool mimic, const std::string& l3_geometry = "<box size=\"0.02 0.01 0.01\"/>") {
  auto limit = [](double lo, double hi) {
    return "<limit lower=\"" + std::to_string(lo) + "\" upper=\"" + std::to_string(hi) + "\" effort=\"1\" velocity=\"1\"/>";
  };
  const std::string box = "<collision><geometry><box size=\"0.02 0.01 0.01\"/></geometry></collision>";
  return "<robot name=\"chain\">\n"
         "<link name=\"base\">" + box + "</link>\n<link name=\"l1\">" + box + "</link>\n<link name=\"l2\">" + box +
         "</link>\n<link name=\"l3\"><collision><geometry>" + l3_geometry + "</geometry></collision></link>\n"
         "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"l1\"/><origin xyz=\"0 0 0.01\"/>"
         "<axis xyz=\"0 0 1\"/>" + limit(-1, 1.2) + "</joint>\n"
         "<joint name=\"j2\" type=\"revolute\"><parent link=\"l1\"/><child link=\"l2\"/><origin xyz=\"0.04 0 0\" rpy=\"0.1 0 0\"/>"
         "<axis xyz=\"0 0.2 1\"/>" + limit(-0.5, 0.8) +
         (mimic ? "<mimic joint=\"j1\" multiplier=\"0.7\" offset=\"0.1\"/>" : "") + "</joint>\n"
         "<joint name=\"j3\" type=\"revolute\"><parent link=\"l2\"/><child link=\"l3\"/><origin xyz=\"0.03 0 0\"/>"
         "<axis xyz=\"0 1 0\"/>" + limit(-1, 1) + "</joint>\n</robot>\n";
}

// A tendon through all four links with a pulley on j2 (the mimic joint).
std::string chain_yaml(bool mimic, const std::string& extra_springs = "") {
  return std::string("format: eigenhand-design/1\nname: chain\nurdf: chain.urdf\n") +
         "parameters:\n  r: {value: 0.004}\n"
         "springs:\n  j1: {stiffness: 0.01, rest: 0}\n  j3: {stiffness: 0.02, rest: 0.1}\n" +
         (mimic ? "" : "  j2: {stiffness: 0, rest: 0}\n") + extra_springs +
         "actuators:\n  a: {force: 1}\n"
         "tendons:\n  t:\n    actuator: a\n    points:\n"
         "      - {link: base, position: [0.0, 0.005, 0]}\n"
         "      - {link: l1, position: [0.02, 0.005, 0]}\n"
         "      - {link: l2, position: [0.02, 0.005, 0.001]}\n"
         "      - {link: l3, position: [0.01, 0.004, 0.002]}\n"
         "    pulleys:\n      - {joint: j2, radius: r}\n";
}

struct ChainHand {
  test::TempDir dir;
  model::HandModel m;
  explicit ChainHand(bool mimic) {
    dir.write("chain.urdf", chain_urdf(mimic));
    m = model::load_design(dir.write("chain.yaml", chain_yaml(mimic)));
  }
};

// The uncoupled hand's posture (q1, 0.7 q1 + 0.1, q3) for the mimic hand's (q1, q3).
Eigen::VectorXd uncoupled(const Eigen::VectorXd& q) {
  Eigen::VectorXd u(3);
  u << q[0], kMultiplier * q[0] + kOffset, q[1];
  return u;
}

std::string load_error(const std::string& path) {
  try {
    model::load_design(path);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(MimicJoint, HasNoDofAndMovesLikeTheUncoupledHandAtTheCoupledPosture) {
  const ChainHand mimic(true), plain(false);
  ASSERT_EQ(mimic.m.dofs(), 2);
  ASSERT_EQ(plain.m.dofs(), 3);
  const model::Joint& j2 = mimic.m.joints[static_cast<std::size_t>(mimic.m.joint_index("j2"))];
  EXPECT_EQ(j2.dof, -1);
  EXPECT_EQ(j2.mimic, mimic.m.joint_index("j1"));
  EXPECT_DOUBLE_EQ(j2.multiplier, kMultiplier);
  EXPECT_DOUBLE_EQ(j2.offset, kOffset);
  std::vector<Eigen::Isometry3d> a, b;
  for (const auto& [q1, q3] : {std::pair{0.0, 0.0}, {0.4, -0.3}, {-0.8, 0.9}}) {
    Eigen::VectorXd q(2);
    q << q1, q3;
    model::forward_kinematics(mimic.m, q, a);
    model::forward_kinematics(plain.m, uncoupled(q), b);
    for (std::size_t l = 0; l < a.size(); ++l) EXPECT_LT((a[l].matrix() - b[l].matrix()).norm(), 1e-15) << "link " << l;
  }
}

TEST(MimicJoint, PointJacobianMatchesFiniteDifferencesOfForwardKinematics) {
  const ChainHand h(true);
  const model::HandModel& m = h.m;
  const int tip = m.link_index("l3");
  const Eigen::Vector3d local(0.012, -0.003, 0.004);
  Eigen::VectorXd q(2);
  q << 0.35, -0.6;
  std::vector<Eigen::Isometry3d> poses, pp, pm;
  model::forward_kinematics(m, q, poses);
  Eigen::MatrixXd Jv(3, 2), Jw(3, 2);
  model::point_jacobian(m, poses, tip, poses[static_cast<std::size_t>(tip)] * local, Jv, Jw);
  const double h_step = 1e-6;
  for (int d = 0; d < 2; ++d) {
    Eigen::VectorXd qp = q, qm = q;
    qp[d] += h_step;
    qm[d] -= h_step;
    model::forward_kinematics(m, qp, pp);
    model::forward_kinematics(m, qm, pm);
    const Eigen::Vector3d fd = (pp[static_cast<std::size_t>(tip)] * local - pm[static_cast<std::size_t>(tip)] * local) / (2 * h_step);
    EXPECT_LT((Jv.col(d) - fd).norm(), 1e-9) << "dof " << d;
    // Angular velocity: the skew part of dR R'.
    const Eigen::Matrix3d dR = (pp[static_cast<std::size_t>(tip)].linear() - pm[static_cast<std::size_t>(tip)].linear()) / (2 * h_step);
    const Eigen::Matrix3d W = dR * poses[static_cast<std::size_t>(tip)].linear().transpose();
    EXPECT_LT((Jw.col(d) - Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0))).norm(), 1e-8) << "dof " << d;
  }
  // j1's column holds j2's motion too: it differs from the plain j1 axis alone.
  EXPECT_GT((Jw.col(0) - Eigen::Vector3d::UnitZ()).norm(), 0.1);
}

TEST(MimicJoint, TendonLengthAndItsJacobianMatchFiniteDifferences) {
  const ChainHand mimic(true), plain(false);
  const auto act = model::resolve_actuation(mimic.m, mimic.m.parameter_values());
  const auto act_plain = model::resolve_actuation(plain.m, plain.m.parameter_values());
  // The pulley on j2 acts on j1 with radius r * multiplier.
  ASSERT_EQ(act.routes[0].pulleys.size(), 1u);
  EXPECT_EQ(act.routes[0].pulleys[0].dof, 0);
  EXPECT_DOUBLE_EQ(act.routes[0].pulleys[0].radius, 0.004 * kMultiplier);
  Eigen::VectorXd q(2);
  q << -0.25, 0.45;
  std::vector<Eigen::Isometry3d> poses, pp, pm, pu;
  model::forward_kinematics(mimic.m, q, poses);
  model::forward_kinematics(plain.m, uncoupled(q), pu);
  // The same length as the uncoupled hand at the coupled posture (the pulley's offset included).
  EXPECT_NEAR(model::tendon_lengths(act, poses, q)[0], model::tendon_lengths(act_plain, pu, uncoupled(q))[0], 1e-15);
  Eigen::MatrixXd Jd;
  ASSERT_TRUE(model::tendon_jacobian(mimic.m, act, poses, Jd));
  const double h = 1e-6;
  for (int d = 0; d < 2; ++d) {
    Eigen::VectorXd qp = q, qm = q;
    qp[d] += h;
    qm[d] -= h;
    model::forward_kinematics(mimic.m, qp, pp);
    model::forward_kinematics(mimic.m, qm, pm);
    const double dL = (model::tendon_lengths(act, pp, qp)[0] - model::tendon_lengths(act, pm, qm)[0]) / (2 * h);
    EXPECT_NEAR(Jd(0, d), -dL, 1e-9) << "dof " << d;  // J_d = -dL/dq
  }
}

TEST(MimicJoint, ItsLimitsNarrowTheMastersRange) {
  const ChainHand h(true);
  const model::Joint& j1 = h.m.joints[static_cast<std::size_t>(h.m.joint_index("j1"))];
  // j2 in [-0.5, 0.8] with q2 = 0.7 q1 + 0.1: q1 in [-6/7, 1]; j1's own [-1, 1.2].
  EXPECT_NEAR(j1.lower, -0.6 / 0.7, 1e-15);
  EXPECT_NEAR(j1.upper, 1.0, 1e-15);
}

TEST(MimicJoint, SpringOnTheMimicJointIsRefusedNamingItsMaster) {
  test::TempDir dir;
  dir.write("chain.urdf", chain_urdf(true));
  const std::string text = chain_yaml(true, "  j2: {stiffness: 0.01, rest: 0}\n");
  const std::string yaml = dir.write("chain.yaml", text);
  EXPECT_EQ(load_error(yaml), yaml + ":" + std::to_string(test::line_of(text, "  j2:")) +
                                  ": springs.j2: joint 'j2' mimics 'j1' and has no dof of its own: give the spring to 'j1' (a spring k, "
                                  "rest r on the mimic joint acts on its master as stiffness multiplier^2 k, rest (r - "
                                  "offset) / multiplier)");
}

TEST(MimicJoint, MjcfExportCouplesTheJointsThroughAnEquality) {
  const ChainHand h(true);
  const validate::MjcfExport e = validate::export_mjcf(h.m, h.m.parameter_values(), nullptr, validate::MjcfSettings{});
  EXPECT_NE(e.xml.find("<equality>\n    <joint joint1=\"j2\" joint2=\"j1\" polycoef=\"0.1 0.7 0 0 0\"/>\n  </equality>"),
            std::string::npos)
      << e.xml;
  EXPECT_EQ(e.dof_joints, (std::vector<std::string>{"j1", "j3"}));
}

TEST(MimicJoint, AMimicOfAMimicIsRefused) {
  test::TempDir dir;
  std::string urdf = test::replace_once(chain_urdf(true), "<axis xyz=\"0 1 0\"/>",
                                        "<axis xyz=\"0 1 0\"/><mimic joint=\"j2\" multiplier=\"2\"/>");
  dir.write("chain.urdf", urdf);
  const std::string yaml = dir.write("chain.yaml", test::replace_once(chain_yaml(true), "  j3: {stiffness: 0.02, rest: 0.1}\n", ""));
  EXPECT_NE(load_error(yaml).find("joint 'j3': mimics 'j2', itself a mimic joint (name its master 'j1' instead"),
            std::string::npos)
      << load_error(yaml);
}

TEST(DesignRules, AJointWithoutASpringIsAnErrorAtTheSpringsSection) {
  test::TempDir dir;
  dir.write("chain.urdf", chain_urdf(true));
  const std::string text = test::replace_once(chain_yaml(true), "  j3: {stiffness: 0.02, rest: 0.1}\n", "");
  const std::string yaml = dir.write("chain.yaml", text);
  // At the springs section (its first entry's line).
  EXPECT_EQ(load_error(yaml), yaml + ":" + std::to_string(test::line_of(text, "  j1:")) +
                                  ": springs: joint 'j3' has no spring (give one; for none, say so: springs: j3: "
                                  "{stiffness: 0, rest: 0})");
  // No springs section at all: line 1.
  std::string none = text;
  none = test::replace_once(none, "springs:\n  j1: {stiffness: 0.01, rest: 0}\n", "");
  const std::string yaml2 = dir.write("chain.yaml", none);
  EXPECT_EQ(load_error(yaml2), yaml2 + ":1: springs: joint 'j1' has no spring (give one; for none, say so: springs: j1: "
                                       "{stiffness: 0, rest: 0})");
}

TEST(DesignRules, AFreeParameterNothingUsesIsAnErrorAFixedOneAWarning) {
  test::TempDir dir;
  dir.write("chain.urdf", chain_urdf(true));
  const std::string text = test::replace_once(chain_yaml(true), "  r: {value: 0.004}\n",
                                              "  r: {value: 0.004}\n  k: {value: 0.1, free: true, min: 0, max: 1}\n");
  const std::string yaml = dir.write("chain.yaml", text);
  EXPECT_EQ(load_error(yaml), yaml + ":" + std::to_string(test::line_of(text, "  k:")) +
                                  ": parameters.k: free parameter 'k' is used by no spring, tendon, link length or actuator (drop it, "
                                  "or make it fixed: free: false)");
  const std::string fixed = test::replace_once(text, "free: true", "free: false");
  const std::string yaml2 = dir.write("chain.yaml", fixed);
  const model::HandModel m = model::load_design(yaml2);
  EXPECT_EQ(m.warnings, (std::vector<std::string>{yaml2 + ":" + std::to_string(test::line_of(fixed, "  k:")) +
                                                  ": parameters: fixed parameter 'k' is used by nothing (drop it)"}));
}

TEST(DesignRules, AFolderLoadsItsOneDesignYamlWhateverItsName) {
  test::TempDir dir;
  dir.write("chain.urdf", chain_urdf(true));
  const std::string yaml = dir.write("my-hand.yaml", chain_yaml(true));
  dir.write("notes.yaml", "format: eigenhand-pool/1\n");  // not a design: not counted
  EXPECT_EQ(model::resolve_design_file(dir.path().string()), yaml);
  EXPECT_EQ(model::load_design(dir.path().string()).design_file, yaml);
  dir.write("other.yaml", chain_yaml(true));
  EXPECT_EQ(load_error(dir.path().string()),
            dir.path().string() + ": folder holds 2 design YAMLs (my-hand.yaml, other.yaml): name one (--design " +
                (dir.path() / "my-hand.yaml").string() + ")");
}

TEST(PackagePath, ResolvesAPackageFolderItsParentOrAPackageXmlName) {
  test::TempDir dir;
  fs::create_directories(dir.path() / "ws" / "hand_pkg" / "meshes");
  fs::create_directories(dir.path() / "ws2" / "src_folder");
  std::ofstream(dir.path() / "ws2" / "src_folder" / "package.xml") << "<package>\n  <name>other_pkg</name>\n</package>\n";
  const std::string ws = (dir.path() / "ws").string(), ws2 = (dir.path() / "ws2").string();
  // A folder holding the package, and the package folder itself.
  EXPECT_EQ(model::resolve_package_uri("package://hand_pkg/meshes/a.stl", {ws}), ws + "/hand_pkg/meshes/a.stl");
  EXPECT_EQ(model::resolve_package_uri("package://hand_pkg/meshes/a.stl", {ws + "/hand_pkg"}), ws + "/hand_pkg/meshes/a.stl");
  // A subfolder whose package.xml names the package.
  EXPECT_EQ(model::resolve_package_uri("package://other_pkg/m.obj", {ws, ws2}), ws2 + "/src_folder/m.obj");
  // The flags first, then ROS_PACKAGE_PATH's entries.
  EXPECT_EQ(model::package_search_path({"a"}, "b::c"), (std::vector<std::string>{"a", "b", "c"}));
  try {
    model::resolve_package_uri("package://missing/m.obj", {ws, ws2});
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "mesh 'package://missing/m.obj': package 'missing' not found (searched: " + ws + ", " +
                                         ws2 + "); give --package-path DIR, DIR holding the package folder 'missing' (or "
                                         "being it), or set ROS_PACKAGE_PATH");
  }
}

TEST(LinkMeshes, PackageUriAndMeshScale) {
  test::TempDir dir;
  fs::create_directories(dir.path() / "pkgs" / "chain_meshes");
  // The same box, 20 x 10 x 10 mm, written in millimetres and in metres.
  auto box_obj = [](double s) {
    std::string t;
    for (int i = 0; i < 8; ++i)
      t += "v " + std::to_string(s * (i & 1 ? 0.01 : -0.01)) + " " + std::to_string(s * (i & 2 ? 0.005 : -0.005)) + " " +
           std::to_string(s * (i & 4 ? 0.005 : -0.005)) + "\n";
    return t + "f 1 3 2\nf 2 3 4\nf 5 6 7\nf 6 8 7\nf 1 2 5\nf 2 6 5\nf 3 7 4\nf 4 7 8\nf 1 5 3\nf 3 5 7\nf 2 4 6\nf 4 8 6\n";
  };
  dir.write("pkgs/chain_meshes/box_mm.obj", box_obj(1000));
  dir.write("box_m.obj", box_obj(1));
  dir.write("chain.urdf", chain_urdf(true, "<mesh filename=\"package://chain_meshes/box_mm.obj\" scale=\"0.001 0.001 0.001\"/>"));
  const std::string yaml = dir.write("chain.yaml", chain_yaml(true));
  model::DesignSettings s;
  s.package_path = {(dir.path() / "pkgs").string()};
  s.use_ros_package_path = false;
  const model::HandModel mm = model::load_design(yaml, {}, s);
  const auto mm_meshes = model::load_link_meshes(mm);
  dir.write("chain.urdf", chain_urdf(true, "<mesh filename=\"box_m.obj\"/>"));
  const auto m_meshes = model::load_link_meshes(model::load_design(yaml, {}, s));
  const auto l3 = static_cast<std::size_t>(mm.link_index("l3"));
  ASSERT_EQ(mm_meshes[l3].vertices.rows(), 8);
  ASSERT_EQ(m_meshes[l3].vertices.rows(), 8);
  // Single-precision coordinates either way: equal to a float's resolution.
  EXPECT_LT((mm_meshes[l3].vertices - m_meshes[l3].vertices).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(mm_meshes[l3].vertices.col(0).maxCoeff(), 0.01, 1e-9);
  // Unresolved: the URDF's file and the URI.
  dir.write("chain.urdf", chain_urdf(true, "<mesh filename=\"package://chain_meshes/box_mm.obj\" scale=\"0.001 0.001 0.001\"/>"));
  s.package_path = {dir.path().string()};
  try {
    model::load_link_meshes(model::load_design(yaml, {}, s));
    FAIL() << "expected an error";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("chain.urdf: link 'l3' <collision>: mesh 'package://chain_meshes/box_mm.obj': "
                                         "package 'chain_meshes' not found (searched: " + dir.path().string() + ")"),
              std::string::npos)
        << e.what();
  }
}

TEST(SweepSpecUnits, TopLevelAndPerObjectUnitsScaleTheMeshes) {
  test::TempDir dir;
  const std::string head = "format: eigenhand-sweep/1\ndesign: d\ngrid: {k: [1]}\n";
  const std::string spec = dir.write("s.yaml", head + "units: mm\nobjects:\n  - a.obj\n  - {mesh: b.obj, units: in}\n  - {mesh: c.obj, units: m}\n");
  const sweep::SweepSpec s = sweep::load_sweep_spec(spec);
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_DOUBLE_EQ(s.objects[0].scale, 0.001);
  EXPECT_DOUBLE_EQ(s.objects[1].scale, 0.0254);
  EXPECT_DOUBLE_EQ(s.objects[2].scale, 1.0);
  const std::string text = head + "objects:\n  - {mesh: a.obj, units: feet}\n";
  const std::string bad = dir.write("s.yaml", text);
  try {
    sweep::load_sweep_spec(bad);
    FAIL() << "expected an error";
  } catch (const io::InputError& e) {
    EXPECT_EQ(std::string(e.what()), bad + ":" + std::to_string(test::line_of(text, "{mesh")) +
                                         ": objects[0].units: units: 'feet' is not m, mm, cm or in");
  }
}
