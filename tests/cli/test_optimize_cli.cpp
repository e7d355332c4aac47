// eigenhand optimize end to end: what it writes, that an optimized design
// loads as it is, and that bad specs are refused with nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>
#include <nlohmann/json.hpp>

#include "tests/support/run_command.hpp"
#include "tests/support/temp_files.hpp"

using eigenhand::test::run;
namespace fs = std::filesystem;

namespace {

class OptimizeCli : public ::testing::Test {
 protected:
  eigenhand::test::TempDir dir;
  std::string data = EIGENHAND_DATA_DIR;
  std::string spec(const std::string& extra = "", const std::string& pool = "pools/gripper2f-basics.yaml") {
    return dir.write("spec.yaml", "format: eigenhand-optimize/1\ndesign: " + data + "/designs/gripper2f\npool: " + data + "/" +
                                      pool + "\ntranspose: true\noutput: out\n" + extra);
  }
  void expect_rejected(const std::string& spec_file, const std::string& needle) {
    const auto r = run("optimize " + spec_file + " -q");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(needle), std::string::npos) << "expected '" << needle << "' in: " << r.output;
    EXPECT_FALSE(fs::exists(dir.file("out")));
    for (const auto& e : fs::directory_iterator(dir.path()))
      EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left behind: " << e.path();
  }
};

}  // namespace

TEST_F(OptimizeCli, WritesEverythingAndTheDesignLoads) {
  const auto r = run("optimize " + spec() + " -q --no-plot");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"params.yaml", "params.json", "per_grasp.csv", "gripper2f/gripper2f.yaml", "gripper2f/gripper2f.urdf"})
    EXPECT_TRUE(fs::exists(dir.file(std::string("out/") + f))) << f;
  const std::string params = eigenhand::test::read_text(dir.file("out/params.yaml"));
  EXPECT_NE(params.find("status: optimal"), std::string::npos);
  // The optimized design folder is a design: analyze loads it.
  const auto a = run("analyze --design " + dir.file("out/gripper2f") + " --pool " + data + "/pools/gripper2f-basics.yaml -q");
  EXPECT_EQ(a.code, 0) << a.output;
  const std::string yaml = eigenhand::test::read_text(dir.file("out/gripper2f/gripper2f.yaml"));
  EXPECT_EQ(yaml.find("l_left_3: {value: 0.005,"), std::string::npos) << "l_left_3 should have moved off the baseline";
  // A second run gives identical files.
  const std::string csv = eigenhand::test::read_text(dir.file("out/per_grasp.csv"));
  const std::string json = eigenhand::test::read_text(dir.file("out/params.json"));
  ASSERT_EQ(run("optimize " + spec() + " -q --no-plot").code, 0);
  EXPECT_EQ(eigenhand::test::read_text(dir.file("out/per_grasp.csv")), csv);
  EXPECT_EQ(eigenhand::test::read_text(dir.file("out/params.json")), json);
}

// The counts optimize reports are those of `eigenhand analyze` on the design
// it exports (and on the baseline design), with the tension free and at the
// design's actuator force; per_grasp.csv's statuses are analyze's too.
TEST_F(OptimizeCli, CountsAreThoseOfAnalyzeOnTheExportedDesign) {
  const std::string pool = data + "/pools/household-2f.yaml";
  const std::string s = dir.write("spec.yaml", "format: eigenhand-optimize/1\ndesign: " + data + "/designs/gripper2f\npool: " + pool +
                                                   "\nbackend: ipm\noutput: out\n");
  const auto r = run("optimize " + s + " -q --no-plot");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto params = nlohmann::json::parse(eigenhand::test::read_text(dir.file("out/params.json")));
  const double force = params["counts"]["at_actuator_force"]["tendon_force"].get<double>();
  const std::string csv = eigenhand::test::read_text(dir.file("out/per_grasp.csv"));
  int checked = 0;
  for (const char* design : {"baseline", "optimized"})
    for (const char* mode : {"tension_free", "at_actuator_force"}) {
      const std::string folder = std::string(design) == "baseline" ? data + "/designs/gripper2f" : dir.file("out/gripper2f");
      const std::string json = dir.file(std::string(design) + "-" + mode + ".json");
      const std::string flags = std::string(mode) == "tension_free" ? "" : " --tendon-force " + std::to_string(force);
      const auto a = run("analyze --design " + folder + " --pool " + pool + flags + " --json " + json + " -q");
      ASSERT_EQ(a.code, 0) << a.output;
      std::map<std::string, int> counts;
      std::map<std::string, std::string> status;
      const auto result = nlohmann::json::parse(eigenhand::test::read_text(json));
      for (const auto& g : result["grasps"]) {
        ++counts[g["status"].get<std::string>()];
        status[g["id"].get<std::string>()] = g["status"].get<std::string>();
      }
      const auto& c = params["counts"][mode][design];
      EXPECT_EQ(c["stable"].get<int>(), counts["stable"]) << design << " " << mode;
      EXPECT_EQ(c["unbalanced"].get<int>(), counts["unbalanced"]) << design << " " << mode;
      EXPECT_EQ(c["slip"].get<int>(), counts["slip"]) << design << " " << mode;
      // Each grasp's row names the same status (columns: ..., baseline/optimized x free/fixed, note).
      const int column = (std::string(design) == "baseline" ? 6 : 7) + (std::string(mode) == "tension_free" ? 0 : 2);
      std::istringstream rows(csv);
      std::string row;
      std::getline(rows, row);
      while (std::getline(rows, row)) {
        std::vector<std::string> cells;
        std::istringstream cs(row);
        for (std::string cell; std::getline(cs, cell, ',');) cells.push_back(cell);
        ASSERT_GT(cells.size(), static_cast<std::size_t>(column)) << row;
        EXPECT_EQ(cells[static_cast<std::size_t>(column)], status[cells[0]]) << cells[0] << " " << design << " " << mode;
        ++checked;
      }
    }
  EXPECT_EQ(checked, 4 * 70);
  EXPECT_GT(params["counts"]["tension_free"]["optimized"]["stable"].get<int>(), params["counts"]["tension_free"]["baseline"]["stable"].get<int>());
}

// Without a spec, --design/--pool use no spec: the design's own parameters,
// no transposes, output optimize-<design> in the working folder (the main
// job's folder untouched); the export's header names the command.
TEST_F(OptimizeCli, DesignAndPoolFlagsUseNoSpec) {
  const std::string pool = data + "/pools/gripper2f-basics.yaml";
  const auto r = run("optimize --pool " + pool + " --no-plot -q -o " + dir.file("o"));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto params = nlohmann::json::parse(eigenhand::test::read_text(dir.file("o/params.json")));
  // The basics pool's 15 grasps, no transposes (with them, 30).
  EXPECT_EQ(params["grasps_used"].get<int>() + static_cast<int>(params["grasps_left_out"].size()), 15);
  const std::string yaml = eigenhand::test::read_text(dir.file("o/gripper2f/gripper2f.yaml"));
  EXPECT_EQ(yaml.rfind("# gripper2f with parameters from eigenhand optimize --design ", 0), 0u) << yaml.substr(0, 200);
  // In the working folder by default.
  EXPECT_EQ(eigenhand::test::run_in(dir.path().string(), "optimize --pool " + pool + " --no-plot -q").code, 0);
  EXPECT_TRUE(fs::is_regular_file(dir.file("optimize-gripper2f/params.yaml")));
  // --transpose on a design whose links are not mirrored (sdm4f) says what to do.
  const std::string sdm = dir.file("sdm.yaml");
  ASSERT_EQ(run("candidates -q -n 12 --object " + data + "/pools/objects/cylinder.obj -o " + sdm).code, 0);
  const auto t = run("optimize --design " + data + "/designs/sdm4f --pool " + sdm + " --transpose --no-plot -q -o " + dir.file("t"));
  EXPECT_EQ(t.code, 2) << t.output;
  EXPECT_NE(t.output.find("cannot be transposed"), std::string::npos) << t.output;
  EXPECT_NE(t.output.find("drop --transpose"), std::string::npos) << t.output;
  EXPECT_FALSE(fs::exists(dir.file("t")));
}

TEST_F(OptimizeCli, CrossedBounds) {
  expect_rejected(spec("bounds: {l_left_1: [0.004, -0.004]}\n"), "crossed bounds for 'l_left_1'");
  EXPECT_NE(run("optimize " + spec("bounds: {l_left_1: [0.004, -0.004]}\n") + " -q").output.find("spec.yaml:6: "),
            std::string::npos);
}

TEST_F(OptimizeCli, UnknownParameter) { expect_rejected(spec("free: [l_left_1, l_left_9]\n"), "no parameter 'l_left_9'"); }

TEST_F(OptimizeCli, PoolForAnotherDesign) {
  const std::string pool = eigenhand::test::replace_once(eigenhand::test::read_text(data + "/pools/gripper2f-basics.yaml"),
                                                         "design: gripper2f", "design: sdm4f");
  dir.write("other.yaml", pool);
  const std::string s = dir.write("spec.yaml", "format: eigenhand-optimize/1\ndesign: " + data +
                                                   "/designs/gripper2f\npool: other.yaml\noutput: out\n");
  expect_rejected(s, "pool is for design 'sdm4f'");
}

TEST_F(OptimizeCli, InfeasibleEqualities) {
  // l_left_1 + l_left_2 = 0.02 cannot hold with both in [-0.005, 0.005].
  expect_rejected(spec("equalities:\n  - {terms: {l_left_1: 1, l_left_2: 1}, value: 0.02}\n"),
                  "equalities cannot hold within the parameters' bounds");
}

TEST_F(OptimizeCli, UnknownKeyInSpec) { expect_rejected(spec("tranpose: true\n"), "unknown key 'tranpose'"); }
