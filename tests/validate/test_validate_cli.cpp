// eigenhand export mjcf and eigenhand validate end to end: the files load in
// MuJoCo, identical runs write identical files, bad input exits 2 writing
// nothing.
#include <gtest/gtest.h>

#include <filesystem>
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

}  // namespace
}  // namespace eigenhand
