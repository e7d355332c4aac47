// eigenhand export mjcf and eigenhand validate end to end: the files load in
// MuJoCo, identical runs write identical files, bad input exits 2 writing
// nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <nlohmann/json.hpp>

#include "lib/validate/mujoco_rollout.hpp"
#include "support/run_command.hpp"
#include "support/temp_files.hpp"

namespace eigenhand {
namespace {

const std::string kData = EIGENHAND_DATA_DIR;

TEST(ExportCli, WritesAModelMuJoCoLoads) {
  test::TempDir dir;
  const std::string out = dir.file("mug.xml");
  const auto r = test::run("export mjcf --object " + kData + "/pools/objects/mug.obj --candidate 7 -n 48 -o " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::is_directory(dir.file("mug.meshes")));
  const validate::MujocoSim sim = validate::MujocoSim::from_file(out);
  EXPECT_EQ(sim.model()->nu, 4);
  EXPECT_GE(sim.id(mjOBJ_BODY, "object"), 0);
  // The same command writes the same bytes.
  const std::string first = test::read_text(out);
  ASSERT_EQ(test::run("export mjcf --object " + kData + "/pools/objects/mug.obj --candidate 7 -n 48 -o " + out).code, 0);
  EXPECT_EQ(test::read_text(out), first);
  // The hand alone, one self-contained file.
  ASSERT_EQ(test::run("export mjcf --design " + kData + "/designs/gripper2f --inline-meshes -o " + dir.file("g.xml")).code,
            0);
  EXPECT_EQ(validate::MujocoSim::from_file(dir.file("g.xml")).model()->ntendon, 2);
}

TEST(ExportCli, BadInputExitsTwoAndWritesNothing) {
  test::TempDir dir;
  const std::string out = dir.file("x.xml");
  EXPECT_EQ(test::run("export mjcf --position 0 0 1 -o " + out).code, 2);  // --position without --object
  EXPECT_EQ(test::run("export mjcf --object " + dir.file("missing.obj") + " -o " + out).code, 2);
  EXPECT_EQ(test::run("export mjcf --set no_such_parameter=1 -o " + out).code, 2);
  EXPECT_EQ(test::run("export mjcf --friction -1 -o " + out).code, 2);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(ValidateCli, OneGraspAsJson) {
  test::TempDir dir;
  const std::string json = dir.file("v.json");
  // The centred light cylinder (tests/validate/test_mujoco_rollout.cpp): held.
  const auto r = test::run("validate --position 0 0 0.03505 --rpy 1.5707963267948966 0 0 --density 50 -q --json " + json);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(test::read_text(json));
  EXPECT_EQ(j["quasistatic"]["outcome"], "stable");
  EXPECT_EQ(j["mujoco"]["outcome"], "held");
  EXPECT_EQ(j["mujoco"]["directions_held"], 6);
  // Far above the palm: nothing to hold.
  ASSERT_EQ(test::run("validate --position 0 0 0.5 -q --json " + json).code, 0);
  EXPECT_EQ(nlohmann::json::parse(test::read_text(json))["mujoco"]["outcome"], "no_contact");
  EXPECT_EQ(test::run("validate --position-tolerance 0 -q --json " + dir.file("bad.json")).code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad.json")));
}

TEST(ValidateCli, TableWithTheWeightInTheAnalysis) {
  test::TempDir dir;
  const std::string csv = dir.file("t.csv"), json = dir.file("t.json");
  const auto r = test::run("validate --table -n 4 --object " + kData + "/pools/objects/cylinder.obj --hold-time 0.2 --threads 2 -q --csv " +
                           csv + " --json " + json);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(test::read_text(json));
  // The weight: the mesh's volume at 500 kg/m^3 and 9.81 m/s^2; the shipped
  // cylinder (r 0.035 m, h 0.12 m, a prism over the inscribed 64-gon) holds 0.16% less than the round one.
  const double round = M_PI * 0.035 * 0.035 * 0.12 * 500 * 9.81;
  EXPECT_NEAR(j["objects"]["cylinder"]["weight"].get<double>(), round * 64 / (2 * M_PI) * std::sin(2 * M_PI / 64), 1e-4 * round);
  const auto& c = j["objects"]["cylinder"];
  EXPECT_GE(c["touched"].get<int>(), c["stable"].get<int>());
  EXPECT_EQ(c["top"].get<int>(), std::min(c["stable"].get<int>(), 10));  // #GA: the stable ones, at most --top
  EXPECT_LE(c["loaded"]["balanced_lift"].get<int>(), c["stable"].get<int>());
  EXPECT_LE(c["loaded"]["top_lift_held"].get<int>(), c["loaded"]["top_lift"].get<int>());
  EXPECT_FALSE(j.contains("table"));  // the text holds times: only with --timings
  int by_margin = 0;  // every stable grasp in one margin class
  for (const auto& m : j["lift_by_margin"]) by_margin += m["stable"].get<int>();
  EXPECT_EQ(by_margin, c["stable"].get<int>());
  EXPECT_FALSE(c.contains("mujoco_seconds"));
  // One CSV row per candidate; the loaded analysis runs on stable grasps only.
  std::istringstream in(test::read_text(csv));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  const auto col = [&](const char* name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  ASSERT_LT(col("loaded_directions"), header.size());
  int rows = 0, stable = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    for (std::stringstream c(line); std::getline(c, line, ',');) f.push_back(line);
    ASSERT_GT(f.size(), col("top_loaded_lift"));
    if (f[col("quasistatic")] != "stable") {
      EXPECT_EQ(f[col("loaded_directions")], "") << rows;
      EXPECT_EQ(f[col("top_loaded_six")], "0");
    } else {
      // These candidates rest on the palm: a push into it (gravity along -z)
      // is always balanced, by the palm's normal force.
      EXPECT_NE(f[col("loaded_directions")].find("-z"), std::string::npos) << rows;
      ++stable;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 4);
  EXPECT_GE(stable, 1);
}

}  // namespace
}  // namespace eigenhand
