// Every malformed input reaches the user as `FILE:LINE: reason`, exit code 2,
// and no output file. Runs the real eigenhand binary.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/run_command.hpp"
#include "tests/support/temp_files.hpp"

namespace {

using eigenhand::test::CommandRun;
using eigenhand::test::run;

const char* kValidPool = R"(format: eigenhand-pool/1
design: gripper2f
friction_edges: 8
grasps:
  - id: pinch-a
    object: cylinder
    joints: {left_1: 0.3, left_2: 0.2, left_3: 0.1, right_1: 0.3, right_2: 0.2, right_3: 0.1}
    object_origin: [0.0, 0.09, 0.0]
    contacts:
      - link: left_3
        position: [0.006, 0.02, 0.0]
        normal: [1.0, 0.0, 0.0]
        friction: 0.8
        model: soft
        torsion: 0.002
      - link: right_3
        position: [-0.006, 0.02, 0.0]
        normal: [-1.0, 0.0, 0.0]
        friction: 0.8
        model: pcwf
  - id: pinch-b
    object: cylinder
    joints: {left_1: 0.2, left_2: 0.2, left_3: 0.2, right_1: 0.2, right_2: 0.2, right_3: 0.2}
    object_origin: [0.0, 0.09, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.01, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.5, model: pcwf}
)";

class BadInput : public ::testing::Test {
 protected:
  eigenhand::test::TempDir dir;
  std::string design = std::string(EIGENHAND_DATA_DIR) + "/designs/gripper2f";

  // Analyzes `pool_text` asking for JSON and CSV; checks exit 2, the message
  // `FILE:LINE: ...needle...` and that neither output file exists.
  void expect_rejected(const std::string& pool_text, int line, const std::string& needle) {
    const std::string pool = dir.write("pool.yaml", pool_text);
    const std::string json = dir.file("out.json"), csv = dir.file("out.csv");
    const CommandRun r = run("analyze --design " + design + " --pool " + pool + " --json " + json + " --csv " + csv + " -q");
    EXPECT_EQ(r.code, 2) << r.output;
    const std::string prefix = pool + ":" + std::to_string(line) + ": ";
    EXPECT_NE(r.output.find(prefix), std::string::npos) << "expected '" << prefix << "' in: " << r.output;
    EXPECT_NE(r.output.find(needle), std::string::npos) << "expected '" << needle << "' in: " << r.output;
    EXPECT_FALSE(std::filesystem::exists(json));
    EXPECT_FALSE(std::filesystem::exists(csv));
    for (const auto& e : std::filesystem::directory_iterator(dir.path()))
      EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left behind: " << e.path();
  }
  static std::string edit(const std::string& from, const std::string& to) {
    return eigenhand::test::replace_once(kValidPool, from, to);
  }
  static int line(const std::string& text, const std::string& needle) { return eigenhand::test::line_of(text, needle); }
};

}  // namespace

TEST_F(BadInput, ValidPoolIsAcceptedAndWritesBothFiles) {
  const std::string pool = dir.write("pool.yaml", kValidPool);
  const CommandRun r = run("analyze --design " + design + " --pool " + pool + " --json " + dir.file("o.json") + " --csv " +
                    dir.file("o.csv") + " -q");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir.file("o.json")));
  const std::string csv = eigenhand::test::read_text(dir.file("o.csv"));
  EXPECT_EQ(csv.rfind("id,object,status,", 0), 0u);
  EXPECT_NE(csv.find("\npinch-a,cylinder,"), std::string::npos);
}

TEST_F(BadInput, UnknownKey) {
  const auto t = edit("        friction: 0.8\n        model: soft", "        friction: 0.8\n        modle: soft");
  expect_rejected(t, line(t, "modle"), "unknown key 'modle'");
}

TEST_F(BadInput, UnknownJoint) {
  const auto t = edit("left_3: 0.1,", "left_4: 0.1,");
  expect_rejected(t, line(t, "left_4"), "no joint 'left_4'");
}

TEST_F(BadInput, MissingJoint) {
  const auto t = edit("left_3: 0.1, ", "");
  expect_rejected(t, line(t, "joints: {left_1: 0.3"), "missing joint 'left_3'");
}

TEST_F(BadInput, UnknownLink) {
  const auto t = edit("link: right_3", "link: right_4");
  expect_rejected(t, line(t, "right_4"), "no link 'right_4'");
}

TEST_F(BadInput, NonUnitNormal) {
  const auto t = edit("normal: [1.0, 0.0, 0.0]", "normal: [1.0, 0.1, 0.0]");
  expect_rejected(t, line(t, "[1.0, 0.1, 0.0]"), "not a unit vector");
}

TEST_F(BadInput, NegativeFriction) {
  const auto t = edit("friction: 0.5", "friction: -0.5");
  expect_rejected(t, line(t, "-0.5"), "negative friction");
}

TEST_F(BadInput, DuplicateId) {
  const auto t = edit("id: pinch-b", "id: pinch-a");
  expect_rejected(t, line(t, "- id: pinch-a\n    object: cylinder\n    joints: {left_1: 0.2") + 0, "duplicate grasp id 'pinch-a'");
}

TEST_F(BadInput, WrongType) {
  const auto t = edit("friction: 0.8", "friction: [0.8]");
  expect_rejected(t, line(t, "[0.8]"), "expected a number");
  const auto t2 = edit("friction_edges: 8", "friction_edges: eight");
  expect_rejected(t2, line(t2, "eight"), "expected an integer");
  const auto t3 = edit("position: [0.006, 0.02, 0.0]", "position: [0.006, 0.02]");
  expect_rejected(t3, line(t3, "[0.006, 0.02]"), "expected a list of 3 numbers");
}

TEST_F(BadInput, SoftContactWithoutTorsion) {
  const auto t = edit("        torsion: 0.002\n", "");
  expect_rejected(t, line(t, "- link: left_3"), "needs 'torsion'");
}

TEST_F(BadInput, JointOutsideLimits) {
  const auto t = edit("left_3: 0.1,", "left_3: 1.5,");
  expect_rejected(t, line(t, "left_3: 1.5"), "outside its limits");
}

TEST_F(BadInput, PoolForAnotherDesign) {
  const auto t = edit("design: gripper2f", "design: sdm4f");
  expect_rejected(t, 2, "pool is for design 'sdm4f'");
}

TEST_F(BadInput, TruncatedFile) {
  const std::string text = kValidPool;
  const auto t = text.substr(0, text.find("normal: [-1.0") + 11);  // cut inside a flow sequence
  expect_rejected(t, line(t, "normal: [-1"), "YAML syntax error");
}

TEST_F(BadInput, MissingFile) {
  const std::string missing = dir.file("nope.yaml");
  const CommandRun r = run("analyze --design " + design + " --pool " + missing + " --json " + dir.file("o.json") + " -q");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find(missing + ": cannot open file"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("o.json")));
}

TEST_F(BadInput, BadFlagsExitTwo) {
  EXPECT_EQ(run("analyze --tendon-force -3").code, 2);
  // Not a finite number in [0, 1e4] N: NaN (CLI::NonNegativeNumber let it through, and analyze went on with free tensions) and inf.
  for (const char* f : {"nan", "inf", "-0.5", "1e400"}) {
    const CommandRun r = run(std::string("analyze -q --tendon-force ") + f + " --json " + dir.file("o.json"));
    EXPECT_EQ(r.code, 2) << f << ": " << r.output;
    EXPECT_NE(r.output.find(std::string(f) == "nan" ? "--tendon-force 'nan': NaN is not a number any option accepts"
                                                    : "must be a finite number in [0, 10000] N, got '" + std::string(f) + "'"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("o.json")));
  }
  EXPECT_EQ(run("analyze --backend mosek").code, 2);
  EXPECT_EQ(run("frobnicate").code, 2);
  const CommandRun help = run("analyze --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.output.find("--tendon-force"), std::string::npos);
}

TEST_F(BadInput, OutputIsByteIdenticalForOneOrTwoThreadsAndAcrossRuns) {
  const std::string pool = std::string(EIGENHAND_DATA_DIR) + "/pools/gripper2f-basics.yaml";
  std::string first_json, first_csv;
  for (const char* threads : {"1", "2", "2"}) {
    const CommandRun r = run("analyze --pool " + pool + " --threads " + threads + " --json " + dir.file("o.json") + " --csv " +
                      dir.file("o.csv") + " -q");
    ASSERT_EQ(r.code, 0) << r.output;
    const std::string json = eigenhand::test::read_text(dir.file("o.json"));
    const std::string csv = eigenhand::test::read_text(dir.file("o.csv"));
    if (first_json.empty()) {
      first_json = json;
      first_csv = csv;
      EXPECT_GT(json.size(), 1000u);
    } else {
      EXPECT_EQ(json, first_json) << "threads " << threads;
      EXPECT_EQ(csv, first_csv) << "threads " << threads;
    }
  }
}

namespace {

// simulate and candidates: exit 2, `message` in the output, and nothing
// written (the folder holds only what the test put there).
class BadClosingInput : public ::testing::Test {
 protected:
  eigenhand::test::TempDir dir;
  std::string objects = std::string(EIGENHAND_DATA_DIR) + "/pools/objects/";
  std::string simulate_outputs() const { return " --json " + dir.file("s.json") + " --trace " + dir.file("s.csv"); }
  std::string candidates_outputs() const { return " -o " + dir.file("c.yaml") + " --csv " + dir.file("c.csv"); }
  void expect_refused(const std::string& args, const std::string& message, const std::vector<std::string>& inputs = {}) {
    const CommandRun r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << ": expected '" << message << "' in: " << r.output;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir.path())) {
      const std::string name = e.path().filename().string();
      EXPECT_TRUE(std::find(inputs.begin(), inputs.end(), name) != inputs.end()) << args << ": left behind " << e.path();
    }
  }
};

}  // namespace

TEST_F(BadClosingInput, Simulate) {
  const std::string o = simulate_outputs();
  const std::string missing = dir.file("nope.obj");
  expect_refused("simulate --object " + missing + o, missing + ": cannot read mesh: no such file");
  const std::string bad = dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  expect_refused("simulate --object " + bad + o, bad + ":4: f: vertex index 4 is out of range (the file has 3 vertices)", {"bad.obj"});
  const std::string flat = dir.write("flat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  expect_refused("simulate --object " + flat + o, flat + ": the object mesh is flat (its bounding box has no volume)", {"bad.obj", "flat.obj"});
  expect_refused("simulate --set torque_ratio" + o, "--set needs NAME=VALUE, got 'torque_ratio'", {"bad.obj", "flat.obj"});
  expect_refused("simulate --set torque_ratio=abc" + o, "--set torque_ratio=abc: the value is not a finite number", {"bad.obj", "flat.obj"});
  expect_refused("simulate --set torque_ratio=nan" + o, "--set torque_ratio=nan: the value is not a finite number", {"bad.obj", "flat.obj"});
  expect_refused("simulate --set nosuch=1" + o, "sdm4f.yaml:", {"bad.obj", "flat.obj"});
  expect_refused("simulate --set nosuch=1" + o, "override of unknown parameter 'nosuch' (design 'sdm4f' has no such parameter)", {"bad.obj", "flat.obj"});
  expect_refused("simulate --set torque_ratio=9" + o, "override torque_ratio = 9.000000 lies outside [", {"bad.obj", "flat.obj"});
  expect_refused("simulate --friction -1" + o, "--friction: must be a finite number in [0, 10], got '-1'", {"bad.obj", "flat.obj"});
  // NaN on the command line is refused before any option reads it (CLI11 would let it through range checks).
  expect_refused("simulate --friction nan" + o, "error: --friction 'nan': NaN is not a number any option accepts", {"bad.obj", "flat.obj"});
  expect_refused("simulate --position 0 -nan 0.1" + o, "error: --position '-nan': NaN is not a number any option accepts", {"bad.obj", "flat.obj"});
  expect_refused("simulate --rpy=0,NaN,0" + o, "error: --rpy '0,NaN,0': NaN is not a number any option accepts", {"bad.obj", "flat.obj"});
  expect_refused("simulate --max-joint-step 0" + o, "--max-joint-step: must be a finite number in (0, 3.2] rad, got '0'", {"bad.obj", "flat.obj"});
  expect_refused("simulate --contact-tolerance inf" + o, "--contact-tolerance: must be a finite number in (0, 0.1] m, got 'inf'", {"bad.obj", "flat.obj"});
  expect_refused("simulate --position 0 0 x" + o, "--position: must be a finite number in [-10, 10] m, got 'x'", {"bad.obj", "flat.obj"});
  expect_refused("simulate --position 0 0" + o, "--position: At least 3 required but received 2", {"bad.obj", "flat.obj"});
  expect_refused("simulate --candidate 9 -n 4" + o, "--candidate must be < -n", {"bad.obj", "flat.obj"});
  expect_refused("simulate --design " + dir.file("nodesign") + o, dir.file("nodesign") + ": cannot open file", {"bad.obj", "flat.obj"});
}

TEST_F(BadClosingInput, Candidates) {
  const std::string o = candidates_outputs(), cylinder = " --object " + objects + "cylinder.obj";
  const std::string missing = dir.file("nope.obj");
  expect_refused("candidates --object " + missing + o, missing + ": cannot read mesh: no such file");
  // One bad object among good ones: nothing written for any.
  const std::string bad = dir.write("bad.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
  expect_refused("candidates" + cylinder + " --object " + bad + " -n 2 -o " + dir.file("pools"), bad + ":2: v: y 'nan' is not a finite number",
                 {"bad.obj"});
  expect_refused("candidates" + o, "--object is required", {"bad.obj"});
  expect_refused("candidates" + cylinder + " -n 0" + o, "--count: must be a finite number in [1, 100000], got '0'", {"bad.obj"});
  expect_refused("candidates" + cylinder + " -n -3" + o, "--count: must be a finite number in [1, 100000], got '-3'", {"bad.obj"});
  expect_refused("candidates" + cylinder + " -n 2.5" + o, "Could not convert: --count = 2.5", {"bad.obj"});
  expect_refused("candidates" + cylinder + " --threads 0" + o, "--threads: must be a finite number in [1, 1024], got '0'", {"bad.obj"});
  expect_refused("candidates" + cylinder + " --margin nan" + o, "error: --margin 'nan': NaN is not a number any option accepts", {"bad.obj"});
  expect_refused("candidates" + cylinder + " --margin -1" + o, "--margin: must be a finite number in (0, 1] m, got '-1'", {"bad.obj"});
  expect_refused("candidates" + cylinder + " --approach 0 0 0" + o, "approach must be a nonzero vector", {"bad.obj"});
  expect_refused("candidates" + cylinder + " --approach nan 0 1" + o, "error: --approach 'nan': NaN is not a number any option accepts", {"bad.obj"});
  expect_refused("candidates" + cylinder + " --friction-edges 2" + o, "--friction-edges: must be a finite number in [3, 64], got '2'", {"bad.obj"});
  expect_refused("candidates" + cylinder + " --gws-friction-edges 65" + o, "--gws-friction-edges: must be a finite number in [3, 64], got '65'", {"bad.obj"});
  expect_refused("candidates" + cylinder + " --min-epsilon -1" + o, "--min-epsilon: must be a finite number in [0, 1000], got '-1'", {"bad.obj"});
  expect_refused("candidates" + cylinder + " --set k=1" + o, "override of unknown parameter 'k'", {"bad.obj"});
  expect_refused("candidates" + cylinder + " --set torque_ratio=inf" + o, "--set torque_ratio=inf: the value is not a finite number", {"bad.obj"});
  expect_refused("candidates" + cylinder + " --object " + objects + "box.obj" + o, "with several --object, -o names a folder (one pool per object)",
                 {"bad.obj"});
  expect_refused("candidates" + cylinder + " --rank-by volume" + o, "--rank-by: volume not in {epsilon,stiffness}", {"bad.obj"});
  expect_refused("candidates" + cylinder + " --top 0" + o, "--top: must be a finite number in [1, 1e+06], got '0'", {"bad.obj"});
  expect_refused("validate --rank-by stiffness -n 4 --candidate 0 --json " + dir.file("v.json"), "--rank-by applies to --table only",
                 {"bad.obj"});
  expect_refused("validate --table --rank-by eps --csv " + dir.file("v.csv"), "--rank-by: eps not in {epsilon,stiffness}", {"bad.obj"});
}
