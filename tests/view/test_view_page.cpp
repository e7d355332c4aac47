// The viewer page's writer (lib/render/view_page) and the scene check (lib/render/scene_check):
// exact pages from small assets, refusals with the field named; and the pool scene the page is
// made of (lib/render/pool_scene), whose grasps follow --grasp's order and analyze's verdicts.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "lib/model/link_shapes.hpp"
#include "lib/io/input_error.hpp"
#include "lib/render/pool_scene.hpp"
#include "lib/render/scene_check.hpp"
#include "lib/render/scene_json.hpp"
#include "lib/render/view_page.hpp"
#include "support/fixtures.hpp"
#include "support/temp_files.hpp"

namespace eigenhand {
namespace {

render::ViewAssets small_assets() {
  return {"<t>@@TITLE@@</t>|@@SCENE_JSON@@|@@THREE_JS@@|@@ORBIT_CONTROLS_JS@@|@@VIEWER_JS@@|end", "viewer();",
          "three(); // holds @@VIEWER_JS@@ literally", "orbit();"};
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

// Every marker replaced once, in place; the title HTML-escaped; every '<' of the scene as \u003c
// (the same JSON, which no "</script>" inside a string can end); inlined texts never searched.
TEST(ViewPage, FillsEveryMarkerOnceAndEscapes) {
  const std::string page = render::view_page(R"({"id":"</script><b>"})", "a<b & \"c\"", small_assets());
  EXPECT_EQ(page,
            "<t>a&lt;b &amp; &quot;c&quot;</t>|{\"id\":\"\\u003c/script>\\u003cb>\"}|"
            "three(); // holds @@VIEWER_JS@@ literally|orbit();|viewer();|end");
  const std::string json = page.substr(page.find('|') + 1, page.find("|three") - page.find('|') - 1);
  EXPECT_EQ(nlohmann::json::parse(json)["id"], "</script><b>");
}

TEST(ViewPage, RefusesATemplateWithoutAMarkerOrWithOneTwice) {
  auto a = small_assets();
  a.page_template = "@@TITLE@@ @@SCENE_JSON@@ @@THREE_JS@@ @@ORBIT_CONTROLS_JS@@";
  EXPECT_NE(message_of([&] { render::view_page("{}", "", a); }).find("no @@VIEWER_JS@@ marker"), std::string::npos);
  a.page_template += " @@VIEWER_JS@@ @@THREE_JS@@";
  EXPECT_NE(message_of([&] { render::view_page("{}", "", a); }).find("@@THREE_JS@@ appears twice"), std::string::npos);
}

TEST(ViewPage, RefusesAScriptThatWouldEndItsScriptElement) {
  auto a = small_assets();
  a.viewer_js = "x = '</SCRIPT>';";
  EXPECT_NE(message_of([&] { render::view_page("{}", "", a); }).find("viewer.js: contains \"</script\""),
            std::string::npos);
  a = small_assets();
  a.orbit_controls_js = "<!-- old comment";
  EXPECT_NE(message_of([&] { render::view_page("{}", "", a); }).find("OrbitControls.js"), std::string::npos);
}

TEST(ViewPage, FindsThreeJsInTheFirstFolderThatHoldsBothFiles) {
  test::TempDir t;
  const auto empty = t.path() / "empty", full = t.path() / "full";
  std::filesystem::create_directories(empty);
  std::filesystem::create_directories(full / "build");
  std::filesystem::create_directories(full / "examples/js/controls");
  t.write("full/build/three.min.js", "three");
  EXPECT_NE(message_of([&] { render::find_three_dir({empty, full}); }).find("apt-get install libjs-three"),
            std::string::npos);  // OrbitControls.js still missing
  t.write("full/examples/js/controls/OrbitControls.js", "orbit");
  EXPECT_EQ(render::find_three_dir({empty, full}), full);
  const auto assets = render::load_view_assets(test::data("tools/view"), full);
  EXPECT_EQ(assets.three_js, "three");
  EXPECT_EQ(assets.orbit_controls_js, "orbit");
  EXPECT_NE(assets.viewer_js.find("window.eigenhandViewer"), std::string::npos);
}

// The shipped template and script with Debian's three.js: one page that opens with the
// licence comment and holds the scene and three.js' revision.
TEST(ViewPage, ShippedTemplateMakesOnePage) {
  std::filesystem::path three;
  try {
    three = render::find_three_dir(render::default_three_dirs());
  } catch (const std::runtime_error& e) {
    // tools/setup.sh installs libjs-three, so CI must have it; elsewhere a missing package is a skip.
    if (std::getenv("CI")) FAIL() << e.what();
    GTEST_SKIP() << "libjs-three is not installed";
  }
  const std::string scene = test::read_text(test::data("tests/view/fixtures/two_grasps.json"));
  const std::string page = render::view_page(scene, "fixture", render::load_view_assets(test::data("tools/view"), three));
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.substr(0, 1000).find("MIT licence"), std::string::npos);
  EXPECT_NE(page.find("\"id\": \"pinch\""), std::string::npos);
  EXPECT_NE(page.find("REVISION=\"111\""), std::string::npos);
  EXPECT_EQ(page.find("@@"), std::string::npos);
}

std::string scene_error(const std::string& text) {
  try {
    render::check_scene(text, "s.json");
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SceneCheck, AcceptsTheFixtureAndNamesTheFieldOfEachFault) {
  const std::string good = test::read_text(test::data("tests/view/fixtures/two_grasps.json"));
  EXPECT_EQ(scene_error(good), "(accepted)");
  const auto edited = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = nlohmann::json::parse(good);
    edit(j);
    return scene_error(j.dump());
  };
  EXPECT_EQ(edited([](auto& j) { j["format"] = "eigenhand-scene/2"; }),
            "s.json: format: \"eigenhand-scene/2\", expected \"eigenhand-scene/1\"");
  EXPECT_EQ(edited([](auto& j) { j["grasps"][1]["object"] = 1; }),
            "s.json: grasps[1].object: must be -1 or the index of one of the 1 objects");
  EXPECT_EQ(edited([](auto& j) { j["grasps"][0]["trace"][2]["link_poses"].erase(1); }),
            "s.json: grasps[0].trace[2].link_poses: 1 poses for 2 links");
  EXPECT_EQ(edited([](auto& j) { j["links"][1]["faces"][4] = 8; }),
            "s.json: links[1].faces[4]: must be the index of one of the 8 vertices");
  EXPECT_EQ(edited([](auto& j) { j["grasps"][1]["contacts"][2]["cone"][0] = {1, 0}; }),
            "s.json: grasps[1].contacts[2].cone[0]: must be an array of 3 numbers");
  EXPECT_EQ(edited([](auto& j) { j["grasps"][0]["contacts"][0].erase("normal"); }),
            "s.json: grasps[0].contacts[0].normal: missing (see docs/viewer.md for the scene format)");
  EXPECT_EQ(edited([](auto& j) { j["force_scale_m_per_N"] = 0; }),
            "s.json: force_scale_m_per_N: must be positive (metres of arrow per newton)");
  // A syntax error on line 3 is reported there.
  EXPECT_EQ(scene_error("{\n \"format\": \"eigenhand-scene/1\",\n \"units\": m\n}").rfind("s.json:3: not JSON", 0), 0u);
}

// The scene of gripper2f-basics: --grasp's order, analyze's verdicts, no forces on the grasp that
// slips (its QP is infeasible), and a JSON the check accepts.
TEST(PoolScene, FollowsTheChosenOrderAndTheAnalysis) {
  const auto& m = test::gripper2f();
  const pool::Pool p = pool::load_pool(test::data("pools/gripper2f-basics.yaml"), m);
  const std::vector<std::size_t> chosen = {12, 0, 13};  // slip-low-friction, pinch-cyl-r025, unbalanced-offset
  const auto meshes = model::load_link_meshes(m);
  const render::Scene scene = render::pool_scene(m, meshes, p, chosen, {});
  ASSERT_EQ(scene.grasps.size(), 3u);
  EXPECT_EQ(scene.links.size(), m.links.size());
  const std::vector<std::string> ids = {"slip-low-friction", "pinch-cyl-r025", "unbalanced-offset"};
  const std::vector<std::string> statuses = {"slip", "stable", "unbalanced"};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(scene.grasps[k].id, ids[k]);
    EXPECT_EQ(scene.grasps[k].status, statuses[k]);
    EXPECT_EQ(scene.grasps[k].contacts.size(), p.grasps[chosen[k]].contacts.size());
    EXPECT_EQ(scene.grasps[k].object, -1);
  }
  for (const auto& c : scene.grasps[0].contacts) EXPECT_FALSE(c.force.has_value());
  EXPECT_FALSE(scene.grasps[0].wrench.has_value());
  for (const auto& c : scene.grasps[1].contacts) EXPECT_TRUE(c.force.has_value());
  EXPECT_NO_THROW(render::check_scene(render::scene_json(scene), "scene"));
  EXPECT_THROW(render::pool_scene(m, meshes, p, {99}, {}), std::out_of_range);
}

}  // namespace
}  // namespace eigenhand
