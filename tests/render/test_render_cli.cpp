// eigenhand render from the command line: what it writes, byte-identical
// reruns, and bad input refused with FILE:LINE, exit 2 and nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/fixtures.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string basics_pool() { return test::data("pools/gripper2f-basics.yaml"); }

}  // namespace

TEST(RenderCli, OneGraspTwiceGivesTheSameBytesAndItsScene) {
  test::TempDir dir;
  const std::string args = "render --design " + test::data("designs/gripper2f") + " --pool " + basics_pool() +
                           " --grasp unbalanced-offset";
  const auto a = test::run(args + " -o " + dir.file("a.svg") + " --scene-json " + dir.file("a.json"));
  ASSERT_EQ(a.code, 0) << a.output;
  const auto b = test::run(args + " -o " + dir.file("b.svg"));
  ASSERT_EQ(b.code, 0) << b.output;
  const std::string svg = slurp(dir.file("a.svg"));
  EXPECT_EQ(svg, slurp(dir.file("b.svg")));
  EXPECT_NE(svg.find(">grasp unbalanced-offset<"), std::string::npos);
  EXPECT_NE(svg.find(">status: unbalanced<"), std::string::npos);
  EXPECT_NE(svg.find(">net force on object<"), std::string::npos);  // the unbalanced wrench's key
  const auto j = nlohmann::json::parse(slurp(dir.file("a.json")));
  EXPECT_EQ(j["format"], "eigenhand-scene/1");
  ASSERT_EQ(j["grasps"].size(), 1u);
  EXPECT_EQ(j["grasps"][0]["status"], "unbalanced");
  EXPECT_TRUE(j["grasps"][0]["wrench"].is_object());
  EXPECT_GT(j["grasps"][0]["numbers"]["unbalanced_N"].get<double>(), 0.0);
}

TEST(RenderCli, ContactSheetOfAPool) {
  test::TempDir dir;
  const auto r = test::run("render --pool " + basics_pool() + " --threads 2 -o " + dir.file("sheet.svg"));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string svg = slurp(dir.file("sheet.svg"));
  std::size_t cells = 0;
  for (std::size_t at = 0; (at = svg.find("<g class=\"cell\"", at)) != std::string::npos; ++at) ++cells;
  EXPECT_EQ(cells, 15u);  // the pool's grasps (its header lists their verdicts)
  EXPECT_NE(svg.find("data-id=\"slip-low-friction\" data-status=\"slip\""), std::string::npos);
}

TEST(RenderCli, UnknownGraspIsRefusedAndNothingWritten) {
  test::TempDir dir;
  const auto r = test::run("render --pool " + basics_pool() + " --grasp no-such-grasp -o " + dir.file("g.svg"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(basics_pool() + ": --grasp: no grasp 'no-such-grasp'"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("g.svg")));
}

TEST(RenderCli, BadPoolLineIsNamed) {
  test::TempDir dir;
  std::string pool = slurp(basics_pool());
  const std::size_t at = pool.find("friction_edges: 8");
  ASSERT_NE(at, std::string::npos);
  pool.replace(at, 17, "friction_edgez: 8");
  const std::string path = dir.write("bad.yaml", pool);
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) line += pool[i] == '\n';
  const auto r = test::run("render --pool " + path + " -o " + dir.file("g.svg"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(path + ":" + std::to_string(line) + ":"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("g.svg")));
}

TEST(RenderCli, BadSimulateJsonIsNamed) {
  test::TempDir dir;
  const std::string path = dir.write("sim.json", "{\n  \"design\": \"gripper2f\",\n  \"object\": \"x.obj\",\n  \"outcome\": \"stable\",\n"
                                                 "  \"object_pose\": {\"position\": [0, 0.1], \"quaternion_wxyz\": [1, 0, 0, 0]}\n}\n");
  const auto r = test::run("render --simulate-json " + path + " -o " + dir.file("g.svg"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(path + ":5: position: expected 3 numbers"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("g.svg")));
  const auto bad_json = test::run("render --simulate-json " + dir.write("b.json", "{\n\"design\": ,\n}") + " -o " + dir.file("g.svg"));
  EXPECT_EQ(bad_json.code, 2) << bad_json.output;
  EXPECT_NE(bad_json.output.find(dir.file("b.json") + ":2: not valid JSON"), std::string::npos) << bad_json.output;
}

TEST(RenderCli, OutputMustBeSvg) {
  test::TempDir dir;
  const auto r = test::run("render --rest -o " + dir.file("g.png"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("must end in .svg"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("g.png")));
}

// A closing: simulate writes the outcome and the trace, render draws frames
// (one per trace row, then the final grasp) and the scene's trace.
TEST(RenderCli, ClosingFramesFromSimulate) {
  test::TempDir dir;
  const std::string design = test::data("designs/sdm4f");
  const auto sim = test::run("simulate --design " + design + " --object " + test::data("pools/objects/cylinder.obj") +
                             " --candidate 0 -n 20 -q --json " + dir.file("sim.json") + " --trace " + dir.file("trace.csv"));
  ASSERT_EQ(sim.code, 0) << sim.output;
  int rows = -1;  // the header
  {
    std::ifstream in(dir.file("trace.csv"));
    for (std::string l; std::getline(in, l);) ++rows;
  }
  ASSERT_GT(rows, 1);
  const auto r = test::run("render --design " + design + " --simulate-json " + dir.file("sim.json") + " --trace " +
                           dir.file("trace.csv") + " --frames 4 -o " + dir.file("c.svg") + " --scene-json " + dir.file("c.json") +
                           " --no-animation");
  ASSERT_EQ(r.code, 0) << r.output;
  for (int k = 0; k < 5; ++k) {
    char name[16];
    std::snprintf(name, sizeof name, "c-%04d.svg", k);
    EXPECT_TRUE(std::filesystem::exists(dir.file(name))) << name;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("c-0005.svg")));
  EXPECT_EQ(slurp(dir.file("c.svg")), slurp(dir.file("c-0004.svg")));  // the final grasp
  const auto j = nlohmann::json::parse(slurp(dir.file("c.json")));
  ASSERT_EQ(j["grasps"][0]["trace"].size(), 4u);
  EXPECT_EQ(j["grasps"][0]["trace"][0]["t"].get<double>(), 0.0);  // the ramp starts open
  EXPECT_GE(j["grasps"][0]["object"].get<int>(), 0);            // simulate's object mesh is drawn
}

// Without rsvg-convert on PATH, --png still draws a grasp picture (the built-in rasterizer, the same bytes as
// with it), and says so for a contact sheet (its clip paths need rsvg-convert), writing the SVG only.
TEST(RenderCli, PngWithoutRsvgConvertDrawsPicturesAndSaysSoForSheets) {
  test::TempDir dir;
  const std::string bin = "PATH=" + dir.path().string() + " " + std::string(eigenhand::test::eigenhand_binary());
  const auto r = test::run_shell(bin + " render --design " + test::data("designs/gripper2f") + " --rest --png -o " + dir.file("hand.svg") + " 2>&1");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output, "");
  EXPECT_TRUE(std::filesystem::exists(dir.file("hand.svg")));
  const auto with_path = test::run("render --design " + test::data("designs/gripper2f") + " --rest --png -o " + dir.file("hand2.svg"));
  ASSERT_EQ(with_path.code, 0) << with_path.output;
  EXPECT_EQ(slurp(dir.file("hand.png")), slurp(dir.file("hand2.png")));
  EXPECT_EQ(slurp(dir.file("hand.png")).substr(1, 3), "PNG");
  const auto sheet = test::run_shell(bin + " render --design " + test::data("designs/gripper2f") + " --pool " + basics_pool() +
                                     " --png -o " + dir.file("sheet.svg") + " 2>&1");
  EXPECT_EQ(sheet.code, 0) << sheet.output;
  EXPECT_NE(sheet.output.find("rsvg-convert not found on PATH: no PNG written"), std::string::npos) << sheet.output;
  EXPECT_TRUE(std::filesystem::exists(dir.file("sheet.svg")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("sheet.png")));
}

// A plan --csv row: the palm at (0.1, 0, 0) in the object's frame, turned by
// +90 degrees about z (rz = pi/2), puts the object at R^T (-t) = (0, 0.1, 0)
// in the palm's frame; the posture is the row's q_JOINT.
TEST(RenderCli, PlanCsvRowPlacesTheObjectAtTheInversePalmPose) {
  test::TempDir dir;
  const std::string csv = dir.write(
      "plan.csv",
      "run,seed,rank,quality,x,y,z,rx,ry,rz,status,contacts,epsilon,form_closed,q_left_1,q_left_2,q_left_3,q_right_1,"
      "q_right_2,q_right_3,contact_links\n"
      "0,1,0,0.5,0.1,0,0,0,0,1.5707963267948966,stable,2,0.12,1,0.3,0.2,0.1,0.3,0.2,0.1,left_3 right_3\n");
  const auto r = test::run("render --plan-csv " + csv + " --object " + test::data("pools/objects/sphere.obj") + " -o " +
                           dir.file("p.svg") + " --scene-json " + dir.file("p.json"));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(slurp(dir.file("p.json")));
  const auto& pose = j["grasps"][0]["object_pose"];
  EXPECT_NEAR(pose[12].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(pose[13].get<double>(), 0.1, 1e-12);
  EXPECT_NEAR(pose[14].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(pose[0].get<double>(), 0.0, 1e-12);   // R^T: x of the object along -y of the palm
  EXPECT_NEAR(pose[1].get<double>(), -1.0, 1e-12);
  EXPECT_EQ(j["grasps"][0]["status"], "stable");
  EXPECT_EQ(j["grasps"][0]["numbers"]["epsilon"].get<double>(), 0.12);
  EXPECT_EQ(j["grasps"][0]["object"].get<int>(), 0);
  const auto missing = test::run("render --plan-csv " + csv + " --row 3 -o " + dir.file("q.svg"));
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_NE(missing.output.find(csv + ":2: --row: the file has 1 rows, no row 3"), std::string::npos) << missing.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("q.svg")));
}
