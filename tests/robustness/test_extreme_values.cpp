// Extreme but finite values: each quantity either gives its limit's answer
// (friction above the cap acts as the cap) or is refused with its range
// (stiffness, grasp force, an overflowing soft-finger load); never a NaN shown
// as a verdict.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "lib/analysis/pool_analysis.hpp"
#include "lib/io/input_error.hpp"
#include "lib/contact/soft_finger.hpp"
#include "lib/contact/wrench_samples.hpp"
#include "support/fixtures.hpp"
#include "support/run_command.hpp"
#include "support/temp_files.hpp"

using namespace eigenhand;
using analysis::GraspStatus;
namespace fs = std::filesystem;

namespace {

pool::Pool with_friction(pool::Pool p, double mu) {
  for (pool::Grasp& g : p.grasps)
    for (pool::Contact& c : g.contacts) c.friction = mu;
  return p;
}

std::vector<analysis::EquilibriumResult> analyze(const pool::Pool& p) {
  analysis::PoolAnalysisSettings s;
  s.threads = 1;
  return analysis::analyze_pool(test::gripper2f(), p, s);
}

}  // namespace

TEST(ExtremeFriction, AboveTheCapTheConeIsTheCapsCone) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, -0.5, 0.7).normalized();
  for (const auto model : {model::ContactModel::pcwf, model::ContactModel::soft}) {
    const Eigen::MatrixXd cap = contact::unit_normal_generators(model, n, contact::kMaxFriction, 0.002, 8);
    EXPECT_EQ(contact::unit_normal_generators(model, n, 1e6, 0.002, 8), cap);
    EXPECT_EQ(contact::unit_normal_generators(model, n, 1e300, 0.002, 8), cap);
    // Below the cap the coefficient is used as given: an edge's tangential part has length mu.
    const Eigen::MatrixXd w = contact::wrench_samples(model, n, 5.0, 0.002, 8);
    EXPECT_NEAR(w.col(0).head<3>().norm(), 5.0, 1e-14);
  }
}

TEST(ExtremeFriction, MoreFrictionNeverTurnsAStableGraspIntoSlip) {
  // The shipped pool at its own coefficients (0.2-1.0) and at 1e6: every grasp
  // stable at its own friction stays stable, with finite forces (at 1e6 a
  // stable pinch came out as slip with NaN forces). The pinches press along
  // the contact normals, so their normal forces do not depend on friction.
  const pool::Pool shipped = pool::load_pool(test::data("pools/gripper2f-basics.yaml"), test::gripper2f());
  const auto base = analyze(shipped);
  const auto high = analyze(with_friction(shipped, 1e6));
  const auto cap = analyze(with_friction(shipped, contact::kMaxFriction));
  int stable = 0;
  for (std::size_t i = 0; i < shipped.grasps.size(); ++i) {
    const std::string& id = shipped.grasps[i].id;
    EXPECT_EQ(high[i].status, cap[i].status) << id;
    EXPECT_EQ(high[i].total_normal_force, cap[i].total_normal_force) << id;
    if (base[i].status != GraspStatus::stable) continue;
    ++stable;
    EXPECT_EQ(high[i].status, GraspStatus::stable) << id << ": " << high[i].message;
    EXPECT_TRUE(std::isfinite(high[i].total_normal_force)) << id;
    if (id.rfind("pinch-", 0) == 0)
      EXPECT_NEAR(high[i].total_normal_force, base[i].total_normal_force, 1e-9 * base[i].total_normal_force) << id;
  }
  EXPECT_GE(stable, 12);
}

TEST(ExtremeSoftFinger, AnOverflowingLoadIsAStatusNotANaN) {
  contact::SoftFingerInput in;
  in.model = contact::SoftModel::hertz;
  in.friction = 0.8;
  in.finger_radii = {0.01, 0.015};
  in.object_radii = {0.04, 0.04};
  in.finger_modulus = 2e6;
  in.finger_poisson = 0.49;
  in.object_modulus = std::numeric_limits<double>::infinity();
  in.object_poisson = 0.3;
  in.load = 1.0;
  ASSERT_TRUE(contact::soft_finger_model(in).ok());
  in.load = 1e308;  // a = cbrt(3 P R ...) is finite, p0 = 3P / (2 pi a b) overflows
  const contact::SoftFingerResult r = contact::soft_finger_model(in);
  EXPECT_EQ(r.status, contact::SoftFingerStatus::out_of_range);
  EXPECT_NE(r.message.find("overflows"), std::string::npos) << r.message;
}

namespace {

// A copy of the shipped gripper with one text replaced; returns the design file.
std::string gripper_with(const test::TempDir& dir, const std::string& from, const std::string& to) {
  const std::string folder = dir.file("gripper2f");
  fs::create_directories(folder);
  fs::copy_file(test::data("designs/gripper2f/gripper2f.urdf"), folder + "/gripper2f.urdf", fs::copy_options::overwrite_existing);
  const std::string text = test::replace_once(test::read_text(test::data("designs/gripper2f/gripper2f.yaml")), from, to);
  std::ofstream(folder + "/gripper2f.yaml") << text;
  return folder + "/gripper2f.yaml";
}

void expect_refused(const std::string& args, const std::string& message, const test::TempDir& dir) {
  const test::CommandRun r = test::run(args + " --json " + dir.file("out.json"));
  EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << "expected '" << message << "' in: " << r.output;
  EXPECT_FALSE(fs::exists(dir.file("out.json")));
}

}  // namespace

TEST(ExtremeDesignValues, StiffnessAndForcesOutsideTheirRangesAreRefusedAtTheirLine) {
  const test::TempDir dir;
  std::string text;
  std::string file = gripper_with(dir, "left_1: {stiffness: k_left_1, rest: 0}", "left_1: {stiffness: 1e300, rest: 0}");
  text = test::read_text(file);
  expect_refused("analyze -q --design " + file,
                 file + ":" + std::to_string(test::line_of(text, "left_1: {stiffness: 1e300")) +
                     ": springs.left_1: stiffness 1e+300 is outside [0, 1000000] N m/rad",
                 dir);
  file = gripper_with(dir, "grasp_force: 0.1 ", "grasp_force: 1e300 ");
  text = test::read_text(file);
  expect_refused("analyze -q --design " + file,
                 file + ":" + std::to_string(test::line_of(text, "grasp_force: 1e300")) +
                     ": grasp_force: must be in (0, 10000] N, got 1e+300",
                 dir);
  file = gripper_with(dir, "flexor: {force: 1.0}", "flexor: {force: 2e4}");
  text = test::read_text(file);
  expect_refused("analyze -q --design " + file,
                 file + ":" + std::to_string(test::line_of(text, "flexor: {force: 2e4}")) +
                     ": actuators.flexor: actuator force 20000 N is outside [0, 10000] N",
                 dir);
  // At the top of the range the design loads and analyzes.
  file = gripper_with(dir, "left_1: {stiffness: k_left_1, rest: 0}", "left_1: {stiffness: 1e6, rest: 0}");
  // k_left_1, now used by nothing, cannot stay free (a free parameter nothing uses is refused).
  const std::string fixed_k =
      test::replace_once(test::read_text(file), "k_left_1: {value: 0.001, free: true", "k_left_1: {value: 0.001, free: false");
  std::ofstream(file) << fixed_k;
  EXPECT_EQ(test::run("analyze -q --design " + file).code, 0);
}

TEST(ExtremeSpecValues, GraspForceOutsideItsRangeIsRefused) {
  const test::TempDir dir;
  const std::string spec = dir.write("spec.yaml", "format: eigenhand-optimize/1\ndesign: " + test::data("designs/gripper2f") +
                                                      "\npool: " + test::data("pools/gripper2f-basics.yaml") +
                                                      "\noutput: out\ngrasp_force: 1e300\n");
  const test::CommandRun r = test::run("optimize " + spec + " -q --no-plot");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(spec + ":5: grasp_force: must be in (0, 10000] N, got 1e+300"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.file("out")));
}

TEST(ExtremeSoftFinger, APoolSoftModelThatOverflowsIsRefusedAtItsLine) {
  // The shipped pool's first grasp with its first contact's torsion derived
  // from a Hertz model: at a load of 0.5 N it loads, at 1e308 N it is refused
  // (before, the NaN torsion was accepted).
  const test::TempDir dir;
  std::string text = test::read_text(test::data("pools/gripper2f-basics.yaml"));
  text = text.substr(0, text.find("  # pinch-cyl-r030"));
  const std::string soft = "soft_model: {model: hertz, load: LOAD, finger_radii: [0.01, 0.015], object_radii: [0.04, 0.04], "
                           "finger_modulus: 2e6, finger_poisson: 0.49, object_modulus: .inf, object_poisson: 0.3}}";
  text = test::replace_once(text, "model: soft, torsion: 0.002}", "model: soft, " + soft);
  const std::string ok = dir.write("ok.yaml", test::replace_once(text, "LOAD", "0.5"));
  const pool::Pool p = pool::load_pool(ok, test::gripper2f());
  EXPECT_TRUE(std::isfinite(p.grasps.at(0).contacts.at(0).torsion));
  EXPECT_GT(p.grasps.at(0).contacts.at(0).torsion, 0);
  const std::string bad = dir.write("bad.yaml", test::replace_once(text, "LOAD", "1e308"));
  try {
    pool::load_pool(bad, test::gripper2f());
    ADD_FAILURE() << "a soft_model that overflows was accepted";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.line(), test::line_of(text, "soft_model:"));
    EXPECT_NE(std::string(e.what()).find("soft_model: cannot derive the torsion (out_of_range): the contact's size overflows"),
              std::string::npos)
        << e.what();
  }
}
