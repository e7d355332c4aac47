// Every malformed input reaches the user as `FILE:LINE: reason`, exit code 2,
// and no output file. Runs the real eigenhand binary.
#include <gtest/gtest.h>
#include <filesystem>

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
