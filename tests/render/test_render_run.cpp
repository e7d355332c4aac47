// The render pipeline as a library call (lib/render/render_run): what each
// source gives, against the pieces it is made of, and its refusals.
#include <gtest/gtest.h>

#include <regex>
#include <stdexcept>

#include "lib/io/input_error.hpp"
#include "lib/model/link_shapes.hpp"
#include "lib/render/pool_scene.hpp"
#include "lib/render/render_run.hpp"
#include "lib/render/svg_sheet.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

namespace {

std::size_t cells(const std::string& svg) {
  const std::regex cell("<g class=\"cell\" data-id=\"");
  return static_cast<std::size_t>(std::distance(std::sregex_iterator(svg.begin(), svg.end(), cell), std::sregex_iterator()));
}

}  // namespace

// A pool without a grasp id: one contact sheet, the same bytes as the sheet
// built from the pool's scene directly, one cell per grasp.
TEST(RenderRun, APoolWithoutGraspIsTheContactSheetOfItsScene) {
  const auto& m = test::gripper2f();
  render::RenderRequest r;
  r.pool = test::data("pools/gripper2f-basics.yaml");
  r.output = "sheet.svg";
  r.threads = 2;
  const render::RenderOutcome out = render::run_render(m, r);
  ASSERT_EQ(out.svgs.size(), 1u);
  EXPECT_EQ(out.svgs[0].first, "sheet.svg");
  EXPECT_TRUE(out.frame_files.empty());

  const pool::Pool p = pool::load_pool(r.pool, m);
  std::vector<std::size_t> all;
  for (std::size_t k = 0; k < p.grasps.size(); ++k) all.push_back(k);
  render::PoolSceneSettings s;
  s.object_name = "object";
  const render::Scene scene = render::pool_scene(m, model::load_link_meshes(m), p, all, s);
  EXPECT_EQ(out.svgs[0].second, render::contact_sheet_svg(scene, "gripper2f-basics.yaml", render::SheetStyle{}));
  EXPECT_EQ(cells(out.svgs[0].second), p.grasps.size());
  EXPECT_EQ(out.scene.grasps.size(), p.grasps.size());
}

// One grasp by id: one picture, whose scene holds that grasp alone.
TEST(RenderRun, OneGraspById) {
  const auto& m = test::gripper2f();
  const pool::Pool p = pool::load_pool(test::data("pools/gripper2f-basics.yaml"), m);
  render::RenderRequest r;
  r.pool = test::data("pools/gripper2f-basics.yaml");
  r.grasp = p.grasps[3].id;
  r.output = "g.svg";
  const render::RenderOutcome out = render::run_render(m, r);
  ASSERT_EQ(out.svgs.size(), 1u);
  ASSERT_EQ(out.scene.grasps.size(), 1u);
  EXPECT_EQ(out.scene.grasps[0].id, p.grasps[3].id);
  EXPECT_EQ(cells(out.svgs[0].second), 0u);
}

TEST(RenderRun, FrameNamesFollowTheOutput) {
  EXPECT_EQ(render::render_stem("a/b/c.svg"), "a/b/c");
  EXPECT_EQ(render::render_frame_name("a/c.svg", 0), "a/c-0000.svg");
  EXPECT_EQ(render::render_frame_name("a/c.svg", 12), "a/c-0012.svg");
  EXPECT_EQ(render::render_frame_name("c.svg", 12345), "c-12345.svg");
}

TEST(RenderRun, RefusesNoSourceOrTwo) {
  const auto& m = test::gripper2f();
  render::RenderRequest none;
  none.output = "x.svg";
  EXPECT_THROW(render::run_render(m, none), std::invalid_argument);
  render::RenderRequest two = none;
  two.rest = true;
  two.pool = test::data("pools/gripper2f-basics.yaml");
  EXPECT_THROW(render::run_render(m, two), std::invalid_argument);
}

// A misspelt pool key: io::InputError naming the file and its line.
TEST(RenderRun, ABadPoolNamesFileAndLine) {
  const auto& m = test::gripper2f();
  test::TempDir dir;
  const std::string pool = dir.write("bad.yaml", "format: eigenhand-pool/1\ndesign: gripper2f\ngrasp:\n  - id: a\n");
  render::RenderRequest r;
  r.pool = pool;
  r.output = dir.file("x.svg");
  try {
    render::run_render(m, r);
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(pool + ":3"), std::string::npos) << e.what();
  }
}
