// SVG pictures: projections against hand computation, contacts where the
// geometry puts them, determinism, the legend, and view boxes that hold
// everything for every shipped design and pool.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "lib/geometry/primitives.hpp"
#include "lib/model/link_shapes.hpp"
#include "lib/io/number_format.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/quality/gws.hpp"
#include "lib/render/picture_analysis.hpp"
#include "lib/render/pool_scene.hpp"
#include "lib/render/svg_grasp.hpp"
#include "lib/render/svg_sheet.hpp"
#include "tests/render/svg_reader.hpp"
#include "tests/support/fixtures.hpp"

using namespace eigenhand;

namespace {

// A unit cube (the library's box mesh) as the only link, at translation t.
render::Scene unit_box_scene(const Eigen::Vector3d& t) {
  render::Scene scene;
  scene.links.push_back(render::scene_mesh("box", geometry::box_mesh(Eigen::Vector3d::Ones())));
  render::SceneGrasp g;
  g.id = "box";
  g.status = "rest";
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = t;
  g.link_poses.push_back(T);
  scene.grasps.push_back(g);
  return scene;
}

render::PictureStyle exact_style() {
  render::PictureStyle st;
  st.pixels_per_metre = 100.0;
  st.decimals = 10;
  return st;
}

bool near_any(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& set, double tol) {
  for (const auto& q : set)
    if ((p - q).norm() <= tol) return true;
  return false;
}

// Every point of the picture inside its view box.
void expect_inside_view_box(const std::string& svg, const std::string& what) {
  const test::SvgPoints pts = test::read_svg_points(svg);
  ASSERT_GT(pts.width, 0) << what;
  ASSERT_FALSE(pts.all.empty()) << what;
  for (const auto& p : pts.all) {
    EXPECT_GE(p.x(), 0.0) << what;
    EXPECT_GE(p.y(), 0.0) << what;
    EXPECT_LE(p.x(), pts.width) << what;
    EXPECT_LE(p.y(), pts.height) << what;
  }
}

// The projected vertices of the grasp's geometry in view v, in the picture's
// absolute coordinates (group translate of that view + (s u, -s v)).
void expect_vertices_inside(const std::string& svg, const render::Scene& scene, const render::SceneGrasp& g,
                            const std::string& what) {
  const test::SvgPoints pts = test::read_svg_points(svg);
  const double s = std::stod(test::svg_attr(svg.substr(svg.find("<svg"), 400), "data-pixels-per-metre"));
  for (const render::View v : render::kAllViews) {
    const std::string key = std::string("data-view=\"") + render::to_string(v) + "\" transform=\"translate(";
    const std::size_t at = svg.find(key);
    ASSERT_NE(at, std::string::npos) << what;
    double tx = 0, ty = 0;
    ASSERT_EQ(std::sscanf(svg.c_str() + at + key.size(), "%lf %lf", &tx, &ty), 2);
    const render::Box2 b = render::geometry_extent(scene, g, v);
    if (b.empty()) continue;
    // The extreme projected vertices (in metres) moved to the picture: inside the view box.
    for (const Eigen::Vector2d& corner : {b.lo, b.hi}) {
      const Eigen::Vector2d p = Eigen::Vector2d(tx, ty) + s * corner;
      EXPECT_GE(p.x(), 0.0) << what << " " << render::to_string(v);
      EXPECT_GE(p.y(), 0.0) << what << " " << render::to_string(v);
      EXPECT_LE(p.x(), pts.width) << what << " " << render::to_string(v);
      EXPECT_LE(p.y(), pts.height) << what << " " << render::to_string(v);
    }
  }
}

}  // namespace

// The cube [-1/2, 1/2]^3 moved by t = (0.25, 0.5, -0.75), at 100 px/m. By
// hand: front (u, v) = (x, y); side (-z, y); top (x, -z); isometric
// u = (x - z)/sqrt(2), v = (2y - x - z)/sqrt(6). A point lands at
// translate + (100 u, -100 v). Faces turned away are not drawn, so front,
// side and top show 4 corners (one face) and the isometric view 7.
TEST(RenderSvg, UnitBoxCornersProjectAsComputedByHand) {
  const Eigen::Vector3d t(0.25, 0.5, -0.75);
  const render::Scene scene = unit_box_scene(t);
  const std::string svg = render::grasp_svg(scene, 0, exact_style());
  const test::SvgPoints pts = test::read_svg_points(svg);
  for (const render::View view : render::kAllViews) {
    const std::string name = render::to_string(view);
    const std::string key = "data-view=\"" + name + "\" transform=\"translate(";
    const std::size_t at = svg.find(key);
    ASSERT_NE(at, std::string::npos);
    double tx = 0, ty = 0;
    ASSERT_EQ(std::sscanf(svg.c_str() + at + key.size(), "%lf %lf", &tx, &ty), 2);
    std::vector<Eigen::Vector2d> expected;
    for (int i = 0; i < 8; ++i) {
      const double x = t.x() + ((i & 1) ? 0.5 : -0.5), y = t.y() + ((i & 2) ? 0.5 : -0.5), z = t.z() + ((i & 4) ? 0.5 : -0.5);
      double u = 0, v = 0;
      switch (view) {
        case render::View::front: u = x, v = y; break;
        case render::View::side: u = -z, v = y; break;
        case render::View::top: u = x, v = -z; break;
        case render::View::iso: u = (x - z) / std::sqrt(2.0), v = (2 * y - x - z) / std::sqrt(6.0); break;
      }
      expected.emplace_back(tx + 100.0 * u, ty - 100.0 * v);
    }
    const auto& drawn = pts.polygons.at(name);
    ASSERT_FALSE(drawn.empty()) << name;
    std::vector<Eigen::Vector2d> distinct;
    for (const auto& p : drawn) {
      EXPECT_TRUE(near_any(p, expected, 1e-9)) << name << ": (" << p.x() << ", " << p.y() << ") is no projected corner";
      if (!near_any(p, distinct, 1e-9)) distinct.push_back(p);
    }
    EXPECT_EQ(distinct.size(), view == render::View::iso ? 7u : 4u) << name;
  }
  expect_inside_view_box(svg, "unit box");
}

// A contact at the centre of the cube's +x face, normal +x: its dot is drawn
// at the projected point, on the right edge of the front view's square.
TEST(RenderSvg, ContactPointLandsOnTheFaceItTouches) {
  const Eigen::Vector3d t(0.25, 0.5, -0.75);
  render::Scene scene = unit_box_scene(t);
  render::SceneContact c;
  c.link = 0;
  c.point = t + Eigen::Vector3d(0.5, 0, 0);
  c.normal = Eigen::Vector3d::UnitX();
  c.friction = 0.5;
  c.cone = render::cone_edges(c.normal, c.friction, 8);
  scene.grasps[0].contacts.push_back(c);
  const std::string svg = render::grasp_svg(scene, 0, exact_style());
  const test::SvgPoints pts = test::read_svg_points(svg);
  const auto& front = pts.polygons.at("front");
  double right = -1e300, top = 1e300, bottom = -1e300;
  for (const auto& p : front) {
    right = std::max(right, p.x());
    top = std::min(top, p.y());
    bottom = std::max(bottom, p.y());
  }
  ASSERT_EQ(pts.circles.at("front").size(), 1u);
  const Eigen::Vector2d dot = pts.circles.at("front")[0];
  EXPECT_NEAR(dot.x(), right, 1e-9);                 // on the face x = t.x + 0.5
  EXPECT_NEAR(dot.y(), 0.5 * (top + bottom), 1e-9);  // half way up it
  EXPECT_NEAR(bottom - top, 100.0, 1e-9);            // the face is 1 m = 100 px high
}

namespace {
const pool::Pool& shipped_basics() {
  static const pool::Pool p = pool::load_pool(test::data("pools/gripper2f-basics.yaml"), test::gripper2f());
  return p;
}

render::Scene pinch_scene() {
  const auto& m = test::gripper2f();
  const std::size_t k = render::grasp_index(shipped_basics(), "pinch-cyl-r025");
  return render::pool_scene(m, model::load_link_meshes(m), shipped_basics(), {k}, {});
}
}  // namespace

TEST(RenderSvg, SameInputSameBytes) {
  const std::string a = render::grasp_svg(pinch_scene(), 0), b = render::grasp_svg(pinch_scene(), 0);
  EXPECT_EQ(a, b);
  render::Scene sheet = pinch_scene();
  EXPECT_EQ(render::contact_sheet_svg(sheet, "x"), render::contact_sheet_svg(pinch_scene(), "x"));
}

// The legend states the status and epsilon (4 significant digits of the GWS
// epsilon that lib/quality computes), and no text holds a long number or a path.
TEST(RenderSvg, LegendHoldsStatusAndEpsilon) {
  const auto& m = test::gripper2f();
  const pool::Grasp& g = shipped_basics().grasps[render::grasp_index(shipped_basics(), "pinch-cyl-r025")];
  blocks::GraspBlocks b;
  blocks::build_grasp_blocks(m, model::resolve_actuation(m, m.parameter_values()), g, shipped_basics().friction_edges, b);
  const double eps = quality::grasp_epsilon(m, g, b).epsilon;
  ASSERT_GT(eps, 0.0);
  const std::string svg = render::grasp_svg(pinch_scene(), 0);
  EXPECT_NE(svg.find(">status: stable<"), std::string::npos);
  EXPECT_NE(svg.find(">epsilon: " + io::format_significant(eps, 4) + "<"), std::string::npos);
  EXPECT_NE(svg.find(">unbalanced: "), std::string::npos);
  EXPECT_NE(svg.find(" m per N<"), std::string::npos);
  const std::regex text(">([^<]*)</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator(); ++it) {
    const std::string t = (*it)[1].str();
    // At most 4 significant digits in any number (leading zeros do not count).
    const std::regex number("[0-9][0-9.]*");
    for (auto n = std::sregex_iterator(t.begin(), t.end(), number); n != std::sregex_iterator(); ++n) {
      std::string digits;
      for (const char ch : (*n)[0].str())
        if (ch != '.' && !(digits.empty() && ch == '0')) digits += ch;
      EXPECT_LE(digits.size(), 4u) << t;
    }
    EXPECT_EQ(t.find('/'), std::string::npos) << t;
  }
}

// Every shipped design at rest, with its view box around every projected vertex.
TEST(RenderSvg, EveryShippedDesignAtRest) {
  int designs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::data("designs"))) {
    if (!entry.is_directory()) continue;
    const model::HandModel m = model::load_design(entry.path().string());
    render::Scene scene;
    scene.links = render::scene_links(m, model::load_link_meshes(m));
    scene.grasps.push_back(render::rest_scene_grasp(m));
    const std::string svg = render::grasp_svg(scene, 0);
    expect_inside_view_box(svg, m.name);
    expect_vertices_inside(svg, scene, scene.grasps[0], m.name);
    EXPECT_NE(svg.find(">status: rest<"), std::string::npos);
    ++designs;
  }
  EXPECT_GE(designs, 4);
}

// One grasp of every shipped pool, analysed.
TEST(RenderSvg, OneGraspOfEveryShippedPool) {
  int pools = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::data("pools"))) {
    if (entry.path().extension() != ".yaml") continue;
    const auto& m = test::gripper2f();  // every shipped pool is of gripper2f
    const pool::Pool p = pool::load_pool(entry.path().string(), m);
    ASSERT_EQ(p.design, "gripper2f");
    const render::Scene scene = render::pool_scene(m, model::load_link_meshes(m), p, {0}, {});
    const std::string svg = render::grasp_svg(scene, 0);
    expect_inside_view_box(svg, p.file);
    expect_vertices_inside(svg, scene, scene.grasps[0], p.file);
    EXPECT_NE(svg.find(">status: " + scene.grasps[0].status + "<"), std::string::npos);
    ++pools;
  }
  EXPECT_GE(pools, 2);
}

// household-2f's sheet: one cell per grasp, in pool order, every point inside the view box.
TEST(RenderSvg, ContactSheetHasOneCellPerGrasp) {
  const auto& m = test::gripper2f();
  const pool::Pool p = pool::load_pool(test::data("pools/household-2f.yaml"), m);
  std::vector<std::size_t> all;
  for (std::size_t k = 0; k < p.grasps.size(); ++k) all.push_back(k);
  render::PoolSceneSettings settings;
  settings.threads = 2;
  const render::Scene scene = render::pool_scene(m, model::load_link_meshes(m), p, all, settings);
  const std::string svg = render::contact_sheet_svg(scene, "household-2f");
  const std::regex cell("<g class=\"cell\" data-id=\"([^\"]*)\" data-status=\"([^\"]*)\"");
  std::vector<std::string> ids;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), cell); it != std::sregex_iterator(); ++it) {
    ids.push_back((*it)[1].str());
    EXPECT_EQ((*it)[2].str(), scene.grasps[ids.size() - 1].status);
  }
  ASSERT_EQ(ids.size(), p.grasps.size());
  for (std::size_t k = 0; k < ids.size(); ++k) EXPECT_EQ(ids[k], p.grasps[k].id);
  expect_inside_view_box(svg, "household-2f sheet");
}
