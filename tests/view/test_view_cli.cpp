// `eigenhand view` from the command line: the page holds exactly the grasps asked for, a
// closing of `simulate` opens as one grasp with its steps, and bad input exits 2 with the
// file and field named and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/fixtures.hpp"
#include "support/run_command.hpp"
#include "support/temp_files.hpp"

namespace eigenhand {
namespace {

using test::run;

// The scene embedded in a page (its '<' written as \u003c, which JSON reads back).
nlohmann::json scene_of(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"eigenhand-scene\">";
  const std::size_t a = page.find(open), b = page.find("</script>", a);
  if (a == std::string::npos || b == std::string::npos) return nullptr;
  return nlohmann::json::parse(page.substr(a + open.size(), b - a - open.size()));
}

TEST(ViewCli, PoolPageHoldsTheGraspsAskedForInTheirOrder) {
  test::TempDir t;
  const auto r = run("view --design " + test::data("designs/gripper2f") + " --pool " +
                     test::data("pools/gripper2f-basics.yaml") +
                     " --grasp unbalanced-offset --grasp pinch-cyl-r030 -o " + t.file("v.html"));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto scene = scene_of(test::read_text(t.file("v.html")));
  ASSERT_TRUE(scene.is_object());
  ASSERT_EQ(scene["grasps"].size(), 2u);
  EXPECT_EQ(scene["grasps"][0]["id"], "unbalanced-offset");
  EXPECT_EQ(scene["grasps"][0]["status"], "unbalanced");
  EXPECT_EQ(scene["grasps"][1]["id"], "pinch-cyl-r030");
  EXPECT_EQ(scene["grasps"][1]["status"], "stable");
  EXPECT_EQ(scene["links"].size(), 7u);  // gripper2f: palm and three links per finger
}

// simulate's candidate 0 of the cylinder on sdm4f closes with contacts: the page shows one grasp
// with the JSON's outcome and contacts, the cylinder, and one step per trace row.
TEST(ViewCli, ClosingPageHasTheOutcomeContactsAndSteps) {
  test::TempDir t;
  const auto sim = run("simulate -q --design " + test::data("designs/sdm4f") + " --object " +
                       test::data("pools/objects/cylinder.obj") + " --candidate 0 -n 8 --json " + t.file("c.json") +
                       " --trace " + t.file("c.csv"));
  ASSERT_EQ(sim.code, 0) << sim.output;
  const auto closing = nlohmann::json::parse(test::read_text(t.file("c.json")));
  const std::string trace = test::read_text(t.file("c.csv"));
  const long rows = std::count(trace.begin(), trace.end(), '\n') - 1;
  const auto r = run("view -q --design " + test::data("designs/sdm4f") + " --simulate-json " + t.file("c.json") +
                     " --trace " + t.file("c.csv") + " -o " + t.file("v.html"));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto scene = scene_of(test::read_text(t.file("v.html")));
  ASSERT_TRUE(scene.is_object());
  ASSERT_EQ(scene["grasps"].size(), 1u);
  const auto& g = scene["grasps"][0];
  EXPECT_EQ(g["status"], closing["outcome"]);
  ASSERT_FALSE(closing["contacts"].empty());
  EXPECT_EQ(g["contacts"].size(), closing["contacts"].size());
  EXPECT_EQ(g["trace"].size(), static_cast<std::size_t>(rows));
  EXPECT_EQ(g["object"], 0);
  EXPECT_EQ(scene["objects"][0]["name"], "cylinder");
}

struct BadRun {
  const char* what;
  std::string args, message;
};

TEST(ViewCli, BadInputExitsTwoNamesTheFieldAndWritesNothing) {
  test::TempDir t;
  const std::string pool = test::data("pools/gripper2f-basics.yaml");
  const std::string scene = test::read_text(test::data("tests/view/fixtures/two_grasps.json"));
  const std::string bad_scene = t.write("bad.json", test::replace_once(scene, "\"object\": 0", "\"object\": 3"));
  const std::vector<BadRun> runs = {
      {"unknown grasp", "--pool " + pool + " --grasp no-such-grasp", "--grasp: no grasp 'no-such-grasp' in the pool"},
      {"two sources", "--pool " + pool + " --scene " + bad_scene, "give one of --pool"},
      {"bad scene", "--scene " + bad_scene, "bad.json: grasps[0].object: must be -1 or the index of one of the 1 objects"},
      {"no source", "", "give one of --pool"},
      {"trace without closing", "--pool " + pool + " --trace x.csv", "--trace and --object go with --simulate-json"},
      {"missing scene", "--scene " + t.file("none.json"), "none.json: --scene: cannot read the file"},
  };
  for (const auto& b : runs) {
    const auto r = run("view " + b.args + " -o " + t.file("out.html"));
    EXPECT_EQ(r.code, 2) << b.what << ": " << r.output;
    EXPECT_NE(r.output.find(b.message), std::string::npos) << b.what << ": " << r.output;
    EXPECT_FALSE(std::filesystem::exists(t.file("out.html"))) << b.what;
  }
}

}  // namespace
}  // namespace eigenhand
