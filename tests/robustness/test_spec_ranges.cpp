// Specs whose values reach outside the design's declared ranges or outside
// physics are refused at load, FILE:LINE: field: reason (the fix), exit 2,
// nothing written; in-range specs still run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_command.hpp"
#include "support/temp_files.hpp"

namespace {

using eigenhand::test::CommandRun;
using eigenhand::test::read_text;
using eigenhand::test::replace_once;
using eigenhand::test::run;
namespace fs = std::filesystem;

class OptimizeSpecRanges : public ::testing::Test {
 protected:
  eigenhand::test::TempDir dir;
  const std::string data = EIGENHAND_DATA_DIR;

  // A spec over `design` (default: the shipped gripper) with `extra` lines from line 6 on.
  std::string spec(const std::string& extra, const std::string& design = "") {
    return dir.write("spec.yaml", "format: eigenhand-optimize/1\ndesign: " +
                                      (design.empty() ? data + "/designs/gripper2f" : design) + "\npool: " + data +
                                      "/pools/gripper2f-basics.yaml\ntranspose: true\noutput: out\n" + extra);
  }
  // A copy of the gripper with one parameter line replaced.
  std::string gripper_with(const std::string& from, const std::string& to) {
    const std::string folder = dir.file("gripper2f");
    fs::create_directories(folder);
    fs::copy_file(data + "/designs/gripper2f/gripper2f.urdf", folder + "/gripper2f.urdf", fs::copy_options::overwrite_existing);
    std::ofstream(folder + "/gripper2f.yaml") << replace_once(read_text(data + "/designs/gripper2f/gripper2f.yaml"), from, to);
    return folder;
  }
  void expect_refused(const std::string& spec_file, const std::string& message) {
    const CommandRun r = run("optimize " + spec_file + " -q --no-plot");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << "expected '" << message << "' in: " << r.output;
    EXPECT_FALSE(fs::exists(dir.file("out"))) << "written despite the refusal";
  }
};

TEST_F(OptimizeSpecRanges, BoundsOutsideTheDesignsRange) {
  // The design declares k in [0.001, 0.002] N m/rad and l in [-5, 5] mm: an
  // optimum outside those would export a design that does not load.
  expect_refused(spec("bounds: {k_left_1: [-1, 0.002]}\n"),
                 "spec.yaml:6: bounds: k_left_1: [-1, 0.002] reaches outside the design's range [0.001, 0.002] for it "
                 "(narrow the bounds to that range, or widen min/max in ");
  expect_refused(spec("bounds: {l_left_1: [-0.005, 0.006]}\n"),
                 "spec.yaml:6: bounds: l_left_1: [-0.005, 0.006] reaches outside the design's range [-0.005, 0.005]");
}

TEST_F(OptimizeSpecRanges, NegativeStiffnessWithinTheBounds) {
  // A design that allows k_left_1 down to -0.001: a spec reaching below zero
  // is refused at its bounds line, a design reaching there at the design.
  const std::string hand = gripper_with("k_left_1: {value: 0.001, free: true, min: 0.001, max: 0.002}",
                                        "k_left_1: {value: 0.001, free: true, min: -0.001, max: 0.002}");
  expect_refused(spec("bounds: {k_left_1: [-0.0005, 0.002]}\n", hand),
                 "spec.yaml:6: bounds: the stiffness of joint 'left_1' (k_left_1) reaches -0.0005 N m/rad within the "
                 "bounds; a stiffness must be >= 0 (raise the lower bound)");
  expect_refused(spec("", hand), "gripper2f.yaml: parameters: the stiffness of joint 'left_1' (k_left_1) reaches -0.001");
  // Within [0, 0.002] the same design optimizes.
  EXPECT_EQ(run("optimize " + spec("bounds: {k_left_1: [0, 0.002]}\n", hand) + " -q --no-plot").code, 0);
}

TEST_F(OptimizeSpecRanges, EqualBoundsFixTheParameter) {
  // min == max left a zero finite-difference step and a misleading "not linear".
  expect_refused(spec("bounds: {k_left_1: [0.0015, 0.0015]}\n"),
                 "spec.yaml:6: bounds: k_left_1: min == max == 0.0015 fixes it (drop it from free, and set its value "
                 "under baseline, or give min < max)");
}

TEST_F(OptimizeSpecRanges, InfeasibleEqualitiesNameTheirLine) {
  // l_left_1 + l_left_2 = 0.02 cannot hold with both in [-0.005, 0.005] (at most 0.01).
  expect_refused(spec("bounds: {l_left_3: [-0.004, 0.004]}\nequalities:\n  - {terms: {l_left_1: 1, l_left_2: 1}, value: 0.02}\n"),
                 "spec.yaml:8: equalities: the parameter equalities cannot hold within the parameters' bounds");
  // 0.01 is reachable (both at their upper bound): it runs.
  EXPECT_EQ(run("optimize " + spec("equalities:\n  - {terms: {l_left_1: 1, l_left_2: 1}, value: 0.01}\n") + " -q --no-plot").code, 0);
}

}  // namespace
