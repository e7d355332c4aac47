// Numerical robustness: each degenerate input gives a clear
// error or a reported status, never a crash, a hang or a silent zero. One
// test per case; where another suite already covers a case it is named here.
//
//   zero friction ............. ZeroFriction (+ GwsDegenerate.Frictionless... in tests/quality,
//                               SoftFinger zero friction in tests/contact)
//   duplicate / coincident .... DuplicateAndCoincidentContacts (+ GwsDegenerate ...Coincident...)
//   collinear contacts ........ CollinearContacts
//   unreachable link .......... ContactOnALinkNoJointMoves
//   zero-length tendon ........ ZeroLengthTendonSegment (+ Tendon.ZeroLengthSegmentIsReported)
//   joints at / past limits ... JointsAtAndPastTheirLimits (+ BadInput.JointOutsideLimits)
//   NaN / inf in inputs ....... NonFinite* (pool, design spec, URDF joints and collisions,
//                               optimize spec, planar objects, meshes; the command line in
//                               tests/cli/test_bad_input.cpp)
//   iteration limits .......... IterationLimits (+ IpoptQp.IterationLimit, BlockQpIpm.IterationLimit;
//                               the closing's step limit in ClosingStepLimit)
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "lib/analysis/equilibrium.hpp"
#include "lib/analysis/pool_analysis.hpp"
#include "lib/blocks/linear_actuation.hpp"
#include "lib/design/optimize_spec.hpp"
#include "lib/geometry/mesh.hpp"
#include "lib/model/link_shapes.hpp"
#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/pool/planar_objects.hpp"
#include "lib/pool/pool.hpp"
#include "lib/quality/gws.hpp"
#include "lib/quality/quality_report.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;
using analysis::GraspStatus;
using quality::GwsStatus;
namespace fs = std::filesystem;

namespace {

const std::string data = EIGENHAND_DATA_DIR;

// What the io::InputError `f` throws: "FILE:LINE: reason" ("" if nothing).
std::string input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

const model::HandModel& gripper() {
  static const model::HandModel m = model::load_design(data + "/designs/gripper2f");
  return m;
}

// pinch-cyl-r040 of pools/gripper2f-basics.yaml (stable, pcwf, friction 0.7):
// the posture and its two fingertip contacts, one line each, {F} the friction.
const std::string kJoints =
    "left_1: -0.3, left_2: 0.1, left_3: 0.48333168145324795, right_1: -0.3, right_2: 0.1, right_3: 0.48333168145324795";
const std::string kLeft =
    "      - {link: left_3, position: [0.006, 0.020037593041846515, 0.0], normal: [1.0, 0.0, 0.0], friction: {F}, model: pcwf}\n";
const std::string kRight =
    "      - {link: right_3, position: [-0.006, 0.020037593041846515, 0.0], normal: [-1.0, 0.0, 0.0], friction: {F}, model: pcwf}\n";

std::string with_friction(std::string contact, const std::string& f) { return test::replace_once(contact, "{F}", f); }

std::string grasp_text(const std::string& id, const std::string& contacts, const std::string& joints = kJoints) {
  return "  - id: " + id + "\n    object: cyl-r040\n    joints: {" + joints +
         "}\n    object_origin: [0.0, 0.0837952265910663, 0.0]\n    contacts:\n" + contacts;
}

std::string pool_text(const std::string& grasps) {
  return "format: eigenhand-pool/1\ndesign: gripper2f\nfriction_edges: 8\ngrasps:\n" + grasps;
}

struct Analyzed {
  pool::Pool pool;
  std::vector<analysis::EquilibriumResult> equilibrium;
  std::vector<quality::GwsQuality> quality;
};

Analyzed analyze(const test::TempDir& dir, const std::string& text, const model::HandModel& m = gripper(),
                 const analysis::EquilibriumSettings& s = {}) {
  Analyzed a;
  a.pool = pool::load_pool(dir.write("pool.yaml", text), m);
  analysis::PoolAnalysisSettings ps;
  ps.equilibrium = s;
  a.equilibrium = analysis::analyze_pool(m, a.pool, ps);
  a.quality = quality::pool_quality(m, a.pool);
  return a;
}

}  // namespace

TEST(Degenerate, ZeroFriction) {
  // The pinch needs friction: without it the fingers cannot be balanced
  // (slip, with the least joint residual), and its wrench space collapses to
  // the line of the two opposed normal forces.
  const test::TempDir dir;
  const auto a = analyze(dir, pool_text(grasp_text("pinch", with_friction(kLeft, "0.7") + with_friction(kRight, "0.7")) +
                                        grasp_text("frictionless", with_friction(kLeft, "0") + with_friction(kRight, "0"))));
  EXPECT_EQ(a.equilibrium[0].status, GraspStatus::stable);
  EXPECT_EQ(a.equilibrium[1].status, GraspStatus::slip) << a.equilibrium[1].message;
  EXPECT_GT(a.equilibrium[1].joint_residual, 1e-7);
  EXPECT_TRUE(std::isfinite(a.equilibrium[1].joint_residual));
  EXPECT_EQ(a.quality[1].status, GwsStatus::degenerate);
  EXPECT_EQ(a.quality[1].epsilon, 0.0);
  EXPECT_NE(a.quality[1].message.find("span only 1 of 6 dimensions"), std::string::npos) << a.quality[1].message;
}

TEST(Degenerate, DuplicateAndCoincidentContacts) {
  // The same contact twice: the verdict and the total normal force are the
  // single contact's (the two share its force); the wrench space gains no dimension.
  const test::TempDir dir;
  const std::string l = with_friction(kLeft, "0.7"), r = with_friction(kRight, "0.7");
  const auto a = analyze(dir, pool_text(grasp_text("pinch", l + r) + grasp_text("duplicate", l + l + r) +
                                        grasp_text("triplicate", l + r + r + r)));
  for (int g : {1, 2}) {
    EXPECT_EQ(a.equilibrium[g].status, GraspStatus::stable) << a.pool.grasps[g].id << ": " << a.equilibrium[g].message;
    EXPECT_NEAR(a.equilibrium[g].total_normal_force, a.equilibrium[0].total_normal_force, 1e-9 * a.equilibrium[0].total_normal_force);
    EXPECT_EQ(a.quality[g].status, a.quality[0].status);
    EXPECT_EQ(a.quality[g].rank, a.quality[0].rank);
  }
  // Two pcwf contacts: the hull spans 5 of 6 dimensions (no torque about the line through them).
  EXPECT_EQ(a.quality[0].status, GwsStatus::degenerate);
  EXPECT_EQ(a.quality[0].rank, 5);
}

TEST(Degenerate, CollinearContacts) {
  // Point contacts with friction on one line can exert no torque about it:
  // the wrench space is flat (degenerate, epsilon 0, 5 of 6 dimensions), never a Qhull failure.
  std::vector<quality::GwsContact> line;
  for (const double x : {-0.02, -0.005, 0.01, 0.02})
    line.push_back({Eigen::Vector3d(x, 0, 0), Eigen::Vector3d(0, 1, 1).normalized() * (x < 0 ? 1 : -1), 0.6, model::ContactModel::pcwf, 0.0});
  const quality::GwsQuality q = quality::gws_quality(quality::gws_wrenches(line, Eigen::Vector3d::Zero(), 8, 0.05));
  EXPECT_EQ(q.status, GwsStatus::degenerate) << q.message;
  EXPECT_EQ(q.epsilon, 0.0);
  EXPECT_NE(q.message.find("span only 5 of 6 dimensions"), std::string::npos) << q.message;
  // Three contacts along the distal link's axis and the opposed fingertip: the analysis decides.
  const test::TempDir dir;
  std::string contacts = with_friction(kRight, "0.7");
  for (const char* y : {"0.01", "0.02", "0.03"})
    contacts += "      - {link: left_3, position: [0.006, " + std::string(y) + ", 0.0], normal: [1.0, 0.0, 0.0], friction: 0.7, model: pcwf}\n";
  // Forces and joint torques are linear in the contact point along the
  // link, so the contacts at y = 0.02 and 0.03 together can act exactly as
  // one at the stable pinch's point (y = 0.020038): the grasp is stable too.
  // The opposed contact is off the line, so the wrench space is 6-D again.
  const auto a = analyze(dir, pool_text(grasp_text("collinear", contacts)));
  EXPECT_EQ(a.equilibrium[0].status, GraspStatus::stable) << a.equilibrium[0].message;
  EXPECT_TRUE(std::isfinite(a.equilibrium[0].total_normal_force));
  EXPECT_NE(a.quality[0].status, GwsStatus::error) << a.quality[0].message;
  EXPECT_EQ(a.quality[0].rank, 6) << a.quality[0].message;
}

TEST(Degenerate, ContactOnALinkNoJointMoves) {
  // A contact on the palm's top face, which no joint moves (its contact Jacobian is
  // zero: the posture cannot press it onto the object): it may carry a
  // reaction, never an actuated force. Alongside the pinch it changes
  // nothing; alone, the fingers stay unbalanced (slip) and the hull is flat.
  const test::TempDir dir;
  const std::string palm = "      - {link: palm, position: [0.0, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.5, model: pcwf}\n";
  const std::string l = with_friction(kLeft, "0.7"), r = with_friction(kRight, "0.7");
  const auto a = analyze(dir, pool_text(grasp_text("pinch", l + r) + grasp_text("pinch-and-palm", l + r + palm) + grasp_text("palm-only", palm)));
  EXPECT_EQ(a.equilibrium[1].status, GraspStatus::stable) << a.equilibrium[1].message;
  EXPECT_NEAR(a.equilibrium[1].total_normal_force, a.equilibrium[0].total_normal_force, 1e-9 * a.equilibrium[0].total_normal_force);
  EXPECT_EQ(a.equilibrium[2].status, GraspStatus::slip) << a.equilibrium[2].message;
  EXPECT_GT(a.equilibrium[2].joint_residual, 1e-6);
  EXPECT_EQ(a.quality[2].status, GwsStatus::degenerate);
  EXPECT_NE(a.quality[2].message.find("span only 2 of 6 dimensions"), std::string::npos) << a.quality[2].message;
}

TEST(Degenerate, ZeroLengthTendonSegment) {
  // The palm's routing point moved onto the first point on left_1 at the
  // open posture (both at (l_left_1 - w/2, r) in the palm frame): the tendon
  // direction there is undefined. The analysis says so (solver_failure with
  // the reason), the design torques refuse it; any other posture is fine.
  const test::TempDir dir;
  fs::copy_file(data + "/designs/gripper2f/gripper2f.urdf", dir.file("gripper2f.urdf"));
  const std::string yaml = test::read_text(data + "/designs/gripper2f/gripper2f.yaml");
  dir.write("gripper2f.yaml", test::replace_once(yaml, "position: [\"-0.5*w + l_left_1\", \"-r\", 0]", "position: [\"-0.5*w + l_left_1\", \"r\", 0]"));
  const model::HandModel m = model::load_design(dir.file("gripper2f.yaml"));
  const std::string zeros = "left_1: 0, left_2: 0, left_3: 0, right_1: 0, right_2: 0, right_3: 0";
  const std::string l = with_friction(kLeft, "0.7"), r = with_friction(kRight, "0.7");
  const auto a = analyze(dir, pool_text(grasp_text("open", l + r, zeros) + grasp_text("pinch", l + r)), m);
  EXPECT_EQ(a.equilibrium[0].status, GraspStatus::solver_failure);
  EXPECT_EQ(a.equilibrium[0].message, "a tendon segment has zero length in this posture: tendon torques are undefined");
  EXPECT_NE(a.equilibrium[1].status, GraspStatus::solver_failure) << a.equilibrium[1].message;
  try {
    blocks::actuation_torque(m, m.parameter_values(), Eigen::VectorXd::Zero(6), 1.0);
    ADD_FAILURE() << "actuation_torque accepted a zero-length segment";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "a tendon segment has zero length: tendon torques are undefined");
  }
}

TEST(Degenerate, JointsAtAndPastTheirLimits) {
  // Exactly at the limits (-1.0 and 1.3 rad in the URDF) loads and is
  // analyzed; past them by more than the 1e-9 rad tolerance is an input error.
  const test::TempDir dir;
  const std::string limits = "left_1: 1.3, left_2: 1.3, left_3: 1.3, right_1: -1.0, right_2: -1.0, right_3: -1.0";
  const std::string l = with_friction(kLeft, "0.7"), r = with_friction(kRight, "0.7");
  const auto a = analyze(dir, pool_text(grasp_text("at-limits", l + r, limits)));
  // Loaded as written (not nudged inside), and analyzed.
  const auto& m = gripper();
  for (int i = 1; i <= 3; ++i) {
    EXPECT_EQ(a.pool.grasps[0].q[m.joints[static_cast<std::size_t>(m.joint_index("left_" + std::to_string(i)))].dof], 1.3);
    EXPECT_EQ(a.pool.grasps[0].q[m.joints[static_cast<std::size_t>(m.joint_index("right_" + std::to_string(i)))].dof], -1.0);
  }
  EXPECT_NE(a.equilibrium[0].status, GraspStatus::solver_failure) << a.equilibrium[0].message;
  EXPECT_TRUE(std::isfinite(a.equilibrium[0].joint_residual));
  const std::string past = test::replace_once(pool_text(grasp_text("past", l + r, limits)), "left_2: 1.3", "left_2: 1.300001");
  const std::string file = dir.write("past.yaml", past);
  EXPECT_EQ(input_error([&] { pool::load_pool(file, gripper()); }),
            file + ":" + std::to_string(test::line_of(past, "left_2: 1.300001")) +
                ": grasps[0].joints.left_2: joint 'left_2' value 1.300001 is outside its limits [-1.000000, 1.300000]");
  const std::string below = test::replace_once(pool_text(grasp_text("below", l + r, limits)), "right_3: -1.0", "right_3: -1.0000001");
  const std::string file2 = dir.write("below.yaml", below);
  EXPECT_NE(input_error([&] { pool::load_pool(file2, gripper()); }).find("joint 'right_3' value -1.000000 is outside its limits"), std::string::npos);
}

TEST(Degenerate, NonFiniteNumbersInAPool) {
  const test::TempDir dir;
  const std::string good = pool_text(grasp_text("pinch", with_friction(kLeft, "0.7") + with_friction(kRight, "0.7")));
  struct Case {
    std::string from, to, value;
  };
  for (const Case& c : std::vector<Case>{{"left_2: 0.1", "left_2: .nan", ".nan"},
                                         {"left_2: 0.1", "left_2: .inf", ".inf"},
                                         {"left_3: 0.48333168145324795", "left_3: nan", "nan"},
                                         {"object_origin: [0.0, 0.0837952265910663", "object_origin: [0.0, -.inf", "-.inf"},
                                         {"position: [0.006,", "position: [.nan,", ".nan"},
                                         {"position: [0.006,", "position: [1e400,", "1e400"},
                                         {"normal: [1.0, 0.0, 0.0]", "normal: [1.0, .nan, 0.0]", ".nan"},
                                         {"friction: 0.7", "friction: .inf", ".inf"},
                                         {"friction: 0.7", "friction: .NaN", ".NaN"},
                                         {"friction_edges: 8", "friction_edges: .nan", ".nan"}}) {
    const std::string text = test::replace_once(good, c.from, c.to);
    const std::string file = dir.write("p.yaml", text);
    const std::string e = input_error([&] { pool::load_pool(file, gripper()); });
    EXPECT_EQ(e.rfind(file + ":" + std::to_string(test::line_of(text, c.to)) + ": ", 0), 0u) << c.to << ": " << e;
    EXPECT_NE(e.find("expected a"), std::string::npos) << c.to << ": " << e;
    EXPECT_NE(e.find("got '" + c.value + "'"), std::string::npos) << c.to << ": " << e;
  }
}

TEST(Degenerate, NonFiniteNumbersInADesignSpec) {
  const test::TempDir dir;
  fs::copy_file(data + "/designs/gripper2f/gripper2f.urdf", dir.file("gripper2f.urdf"));
  const std::string yaml = test::read_text(data + "/designs/gripper2f/gripper2f.yaml");
  struct Case {
    std::string from, to, message;
  };
  const std::string point = "position: [\"-0.5*w + l_left_1\", \"-r\", 0]";
  for (const Case& c : std::vector<Case>{
           {"length_scale: 0.05", "length_scale: .inf", "length_scale: expected a number, got '.inf'"},
           {"grasp_force: 0.1 ", "grasp_force: .nan ", "grasp_force: expected a number, got '.nan'"},
           {"r: {value: 0.004}", "r: {value: .nan}", "parameters.r.value: expected a number, got '.nan'"},
           {"min: -0.005, max: 0.005}", "min: -.inf, max: 0.005}", "parameters.l_left_1.min: expected a number, got '-.inf'"},
           {"flexor: {force: 1.0}", "flexor: {force: .inf}", "actuators.flexor.force: bad number in '.inf'"},
           {"ratio: 1.0", "ratio: .nan", "tendons.left_flexor.ratio: expected a number, got '.nan'"},
           {point, "position: [\"-0.5*w + l_left_1\", \"nan\", 0]", "'nan' in 'nan' is not a finite number"},
           {point, "position: [\"-0.5*w + l_left_1\", \"-Inf*r\", 0]", "'Inf' in '-Inf*r' is not a finite number"},
           {point, "position: [\"-0.5*w + l_left_1\", \"1e400\", 0]", "number '1e400' in '1e400' is not finite (beyond double precision)"},
           {point, "position: [\"-0.5*w + l_left_1\", \"-r*1e200*1e200\", 0]", "'-r*1e200*1e200' overflows (a coefficient is not finite)"},
           {"left_1: {stiffness: k_left_1, rest: 0}", "left_1: {stiffness: k_left_1, rest: 1e999}", "is not finite (beyond double precision)"},
       }) {
    const std::string text = test::replace_once(yaml, c.from, c.to);
    const std::string file = dir.write("gripper2f.yaml", text);
    const std::string e = input_error([&] { model::load_design(file); });
    EXPECT_EQ(e.rfind(file + ":" + std::to_string(test::line_of(text, c.to)) + ": ", 0), 0u) << c.to << ": " << e;
    EXPECT_NE(e.find(c.message), std::string::npos) << c.to << ": " << e;
  }
  // An override is a number too (eigenhand --set NAME=VALUE checks its text first).
  EXPECT_NE(input_error([&] { model::load_design(data + "/designs/gripper2f", {{"l_left_1", std::nan("")}}); }).find("override of 'l_left_1' is not finite"),
            std::string::npos);
}

TEST(Degenerate, NonFiniteNumbersInAUrdf) {
  // Joints: urdfdom refuses the file. Collisions: urdfdom would drop the
  // <collision> and go on; the link meshes (lib/geometry/shapes.cpp) refuse it, naming the element.
  const test::TempDir dir;
  const std::string urdf = test::read_text(data + "/designs/gripper2f/gripper2f.urdf");
  fs::copy_file(data + "/designs/gripper2f/gripper2f.yaml", dir.file("gripper2f.yaml"));
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"<origin xyz=\"-0.030 0 0\" rpy=\"0 0 0\"/>", "<origin xyz=\"nan 0 0\" rpy=\"0 0 0\"/>"},
           {"<origin xyz=\"-0.030 0 0\" rpy=\"0 0 0\"/>", "<origin xyz=\"-0.030 0 0\" rpy=\"0 inf 0\"/>"},
           {"<axis xyz=\"0 0 -1\"/>", "<axis xyz=\"0 0 -inf\"/>"},
           {"<limit lower=\"-1.0\" upper=\"1.3\"", "<limit lower=\"nan\" upper=\"1.3\""},
           {"<limit lower=\"-1.0\" upper=\"1.3\"", "<limit lower=\"-1.0\" upper=\"1e400\""}}) {
    dir.write("gripper2f.urdf", test::replace_once(urdf, from, to));
    EXPECT_EQ(input_error([&] { model::load_design(dir.file("gripper2f.yaml")); }),
              dir.file("gripper2f.yaml") + ":" + std::to_string(test::line_of(test::read_text(dir.file("gripper2f.yaml")), "urdf: gripper2f.urdf")) +
                  ": urdf: " + dir.file("gripper2f.urdf") + ": not a valid URDF (urdfdom could not parse it)")
        << to;
  }
  struct Case {
    std::string from, to, message;
  };
  for (const Case& c : std::vector<Case>{
           {"<origin xyz=\"0 -0.01 0\" rpy=\"0 0 0\"/>", "<origin xyz=\"0 nan 0\" rpy=\"0 0 0\"/>",
            "link 'palm' <collision> <origin xyz>: 'nan' is not a finite number"},
           {"<origin xyz=\"0 -0.01 0\" rpy=\"0 0 0\"/>", "<origin xyz=\"0 -0.01 0\" rpy=\"0 -inf 0\"/>",
            "link 'palm' <collision> <origin rpy>: '-inf' is not a finite number"},
           {"<origin xyz=\"0 -0.01 0\" rpy=\"0 0 0\"/>", "<origin xyz=\"0 -0.01 1e400\" rpy=\"0 0 0\"/>",
            "link 'palm' <collision> <origin xyz>: '1e400' is not a finite number"},
           {"<origin xyz=\"0 -0.01 0\" rpy=\"0 0 0\"/>", "<origin xyz=\"0 -0.01\" rpy=\"0 0 0\"/>",
            "link 'palm' <collision> <origin xyz>: expected 3 numbers, got 2"},
           {"<box size=\"0.072 0.02 0.02\"/>", "<box size=\"0.072 NaN 0.02\"/>", "link 'palm' <collision> <box size>: 'NaN' is not a finite number"},
       }) {
    const std::string text = test::replace_once(urdf, c.from, c.to);
    dir.write("gripper2f.urdf", text);
    const model::HandModel m = model::load_design(dir.file("gripper2f.yaml"));  // the kinematics do not use collisions
    EXPECT_EQ(input_error([&] { model::load_link_meshes(m); }),
              dir.file("gripper2f.urdf") + ":" + std::to_string(test::line_of(text, c.to)) + ": " + c.message);
  }
  // Whatever else urdfdom drops is caught by counting: here a <collision> without <geometry>.
  const std::string text = test::replace_once(urdf, "<geometry><box size=\"0.072 0.02 0.02\"/></geometry>", "");
  dir.write("gripper2f.urdf", text);
  const model::HandModel m = model::load_design(dir.file("gripper2f.yaml"));
  EXPECT_EQ(input_error([&] { model::load_link_meshes(m); }),
            dir.file("gripper2f.urdf") + ": link 'palm': urdfdom could read only 0 of its 1 <collision> elements (see its message above)");
}

TEST(Degenerate, NonFiniteNumbersInAnOptimizeSpecAndPlanarObjects) {
  const test::TempDir dir;
  const std::string spec = "format: eigenhand-optimize/1\ndesign: " + data + "/designs/gripper2f\npool: " + data +
                           "/pools/gripper2f-basics.yaml\noutput: out\ntendon_force: 1.0\n";
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{{"tendon_force: 1.0", "tendon_force: .nan"},
                                                                                {"tendon_force: 1.0", "tendon_force: .inf"}}) {
    const std::string text = test::replace_once(spec, from, to);
    const std::string file = dir.write("spec.yaml", text);
    const std::string e = input_error([&] { design::load_optimize_spec(file); });
    EXPECT_EQ(e.rfind(file + ":" + std::to_string(test::line_of(text, to)) + ": tendon_force: expected a", 0), 0u) << to << ": " << e;
  }
  const std::string objects = test::read_text(data + "/pools/objects/household-2f.yaml");
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{{"size: {radius: 0.005}", "size: {radius: .nan}"},
                                                                                {"- {x: 0, y: 0.092}", "- {x: .inf, y: 0.092}"},
                                                                                {"friction: 0.8,", "friction: .nan,"}}) {
    const std::string text = test::replace_once(objects, from, to);
    const std::string file = dir.write("objects.yaml", text);
    const std::string e = input_error([&] { pool::load_planar_objects(file); });
    EXPECT_EQ(e.rfind(file + ":" + std::to_string(test::line_of(text, to)) + ": ", 0), 0u) << to << ": " << e;
    EXPECT_NE(e.find("expected a"), std::string::npos) << to << ": " << e;
  }
}

TEST(Degenerate, NonFiniteNumbersInMeshes) {
  const test::TempDir dir;
  EXPECT_EQ(input_error([&] { geometry::load_mesh(dir.write("nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n")); }),
            dir.file("nan.off") + ": mesh has a vertex with non-finite coordinates");
  EXPECT_EQ(input_error([&] { geometry::load_mesh(dir.write("inf.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                                                       "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                                                       "end_header\n0 0 0\n1 0 0\n0 inf 0\n3 0 1 2\n")); }),
            dir.file("inf.ply") + ":12: vertex 2: y 'inf' is not a finite number");
  EXPECT_EQ(input_error([&] { geometry::load_mesh(dir.write("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 1 -nan\nf 1 2 3\n")); }),
            dir.file("nan.obj") + ":3: v: z '-nan' is not a finite number");
}

TEST(Degenerate, IterationLimits) {
  // The per-grasp QP stopped after one iteration: without the Ipopt retry it
  // is a solver failure that says so; with it (the default) the retry decides.
  const test::TempDir dir;
  const std::string text = test::read_text(data + "/pools/gripper2f-basics.yaml");
  analysis::EquilibriumSettings s;
  s.active_set.max_iterations = 1;
  s.fallback_to_ipopt = false;
  const auto a = analyze(dir, text, gripper(), s);
  int limited = 0;
  for (const auto& r : a.equilibrium) {
    if (r.solver_status != solvers::QpStatus::iteration_limit) continue;
    ++limited;
    EXPECT_EQ(r.status, GraspStatus::solver_failure);
    EXPECT_FALSE(r.message.empty());
  }
  EXPECT_GT(limited, 0);
  s.fallback_to_ipopt = true;
  const auto b = analyze(dir, text, gripper(), s);
  for (std::size_t g = 0; g < b.equilibrium.size(); ++g) {
    if (a.equilibrium[g].solver_status != solvers::QpStatus::iteration_limit) continue;
    EXPECT_EQ(b.equilibrium[g].backend, "active_set>ipopt") << b.pool.grasps[g].id;
    EXPECT_NE(b.equilibrium[g].status, GraspStatus::solver_failure) << b.pool.grasps[g].id << ": " << b.equilibrium[g].message;
    EXPECT_NE(b.equilibrium[g].message.find("active set: "), std::string::npos);
  }
}

TEST(Degenerate, ClosingStepLimitAndZeroFriction) {
  // The quasistatic closing (eigenhand simulate) gives up after --max-steps
  // and says so; with zero friction it reports the slip. Both are outcomes, exit 0.
  const test::TempDir dir;
  const std::string json = dir.file("s.json");
  auto outcome = [&](const std::string& flags) {
    const test::CommandRun r = test::run("simulate -q --candidate 0 -n 8 --json " + json + " " + flags);
    EXPECT_EQ(r.code, 0) << flags << ": " << r.output;
    return test::read_text(json);
  };
  const std::string limited = outcome("--max-steps 1");
  EXPECT_NE(limited.find("\"outcome\": \"step_limit\""), std::string::npos) << limited;
  EXPECT_NE(limited.find("\"message\": \"closing took more than max_steps advancement steps\""), std::string::npos) << limited;
  EXPECT_NE(outcome("--friction 0").find("\"outcome\": \"slip\""), std::string::npos);
  EXPECT_NE(outcome("").find("\"outcome\": \"stable\""), std::string::npos);
}
