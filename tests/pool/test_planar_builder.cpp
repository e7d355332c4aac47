// Planar pool construction: the objects file and the closing of the fingers
// on exact 2-D geometry.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <tuple>

#include "lib/analysis/form_closure.hpp"
#include "lib/blocks/grasp_blocks.hpp"
#include "lib/io/input_error.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/pool/planar_builder.hpp"
#include "lib/pool/pool_writer.hpp"
#include "lib/pool/transpose.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;
#include "tests/pool/planar_fixtures.hpp"

using namespace eigenhand::test::planar;

// ---------------------------------------------------------------------------
// Closing

// A circle of radius R centred at (0, yc) high between the open fingers.
// The left finger turns rigidly about its base b = (-0.03, 0) by theta (about
// -z): its axis is u = (sin t, cos t), the inner normal n = (cos t, -sin t),
// and the inner faces of its links lie on the line b + h n + s u (h = 0.006,
// s along the finger; link 3 covers s in [0.084, 0.116]). The circle touches
// that line when the centre's distance to it is R:
//     (c - b).n - h = R  <=>  0.03 cos t - yc sin t = R + h
//                        <=>  rho cos(t + psi) = R + h,
// rho = |c - b|, psi = atan2(yc, 0.03), so t* = acos((R + h) / rho) - psi
// (the first root as t grows from 0, where the gap is 0.014 - R > 0), at
// s* = (c - b).u = 0.03 sin t* + yc cos t*, i.e. y = s* - 0.08 in link 3's
// frame. Link 3 touching first is a fingertip pinch: every joint stops, so
// theta_2 = theta_3 = 0. The right finger is the mirror image.
TEST(PlanarBuilder, FreeClosingOnACircleHitsTheClosedFormAngle) {
  const double R = 0.01, yc = 0.1, h = 0.006;
  const double rho = std::hypot(0.03, yc), psi = std::atan2(yc, 0.03);
  const double t = std::acos((R + h) / rho) - psi;
  const double s = 0.03 * std::sin(t) + yc * std::cos(t);
  ASSERT_GT(t, 0.1);
  ASSERT_GT(s, 0.084);
  ASSERT_LT(s, 0.116);

  const auto o = circle(R);
  const auto g = close_on(o, at(0.0, yc));
  ASSERT_TRUE(g.closed) << g.reason;
  EXPECT_TRUE(g.pinch);
  EXPECT_FALSE(g.palm);
  EXPECT_NEAR(g.grasp.q[dof("left_1")], t, 1e-10);
  EXPECT_NEAR(g.grasp.q[dof("right_1")], t, 1e-10);
  for (const char* j : {"left_2", "left_3", "right_2", "right_3"}) EXPECT_EQ(g.grasp.q[dof(j)], 0.0) << j;
  ASSERT_EQ(g.grasp.contacts.size(), 2u);
  EXPECT_EQ(g.grasp.contacts[0].link, link("left_3"));
  EXPECT_EQ(g.grasp.contacts[1].link, link("right_3"));
  EXPECT_NEAR(g.grasp.contacts[0].position.y(), s - 0.08, 1e-9);
  EXPECT_NEAR(g.grasp.contacts[1].position.y(), s - 0.08, 1e-9);
  EXPECT_EQ(g.grasp.id, "disc-01");
  EXPECT_EQ(g.grasp.object_origin, Eigen::Vector3d(0.0, yc, 0.0));
  EXPECT_DOUBLE_EQ(g.grasp.contacts[0].friction, 0.8);
  EXPECT_EQ(g.grasp.contacts[0].model, model::ContactModel::soft);
  EXPECT_DOUBLE_EQ(g.grasp.contacts[0].torsion, 0.002);
  expect_contacts_on_face_and_boundary(o, at(0.0, yc), g);
  EXPECT_TRUE(equilibrium_feasible(g.grasp));
}

TEST(PlanarBuilder, EnvelopeWrapsLinkByLink) {
  // A 60 mm apple held above the palm, fingers opened to -0.4 rad: the middle
  // link touches while the proximal joint turns (so theta_2 keeps its start
  // value), then the distal joint closes until the distal link touches too.
  const auto o = circle(0.03, "apple");
  const auto p = [] {
    auto q = at(0.0, 0.065);
    q.start[""] = {-0.4, 0.0, 0.0};
    return q;
  }();
  const auto g = close_on(o, p);
  ASSERT_TRUE(g.closed) << g.reason;
  EXPECT_FALSE(g.pinch);
  EXPECT_FALSE(g.palm);
  EXPECT_GT(g.grasp.q[dof("left_1")], -0.4);
  EXPECT_LT(g.grasp.q[dof("left_1")], 0.0);
  EXPECT_EQ(g.grasp.q[dof("left_2")], 0.0);
  EXPECT_GT(g.grasp.q[dof("left_3")], 0.3);
  EXPECT_LT(g.grasp.q[dof("left_3")], 1.3);
  std::vector<std::string> links;
  for (const auto& c : g.grasp.contacts) links.push_back(M().links[static_cast<std::size_t>(c.link)].name);
  EXPECT_EQ(links, (std::vector<std::string>{"left_2", "left_3", "right_2", "right_3"}));
  expect_contacts_on_face_and_boundary(o, p, g);
  EXPECT_TRUE(equilibrium_feasible(g.grasp));
}

TEST(PlanarBuilder, ContactsLieOnTheBoundaryAndTheFaceForEveryShape) {
  struct Case {
    pool::PlanarObject o;
    pool::PlanarPlacement p;
  };
  std::vector<Case> cases;
  auto start = [](pool::PlanarPlacement p, double s) {
    p.start[""] = {s, 0.0, 0.0};
    return p;
  };
  cases.push_back({circle(0.04, "mug"), start(on_palm(0.003), -0.9)});
  cases.push_back({circle(0.0115, "cork"), at(0.004, 0.1)});
  pool::PlanarObject egg;
  egg.name = "egg";
  egg.shape.kind = pool::PlanarShapeKind::ellipse;
  egg.shape.width = 0.043;
  egg.shape.height = 0.057;
  cases.push_back({egg, at(0.0, 0.07)});
  cases.push_back({egg, at(0.0, 0.07, 0.3)});
  pool::PlanarObject remote;
  remote.name = "remote";
  remote.shape.kind = pool::PlanarShapeKind::rounded_rectangle;
  remote.shape.width = 0.046;
  remote.shape.height = 0.02;
  remote.shape.corner_radius = 0.006;
  cases.push_back({remote, at(0.0, 0.09, 0.03)});
  pool::PlanarObject book;
  book.name = "book";
  book.shape.kind = pool::PlanarShapeKind::rectangle;
  book.shape.width = 0.025;
  book.shape.height = 0.11;
  cases.push_back({book, on_palm(0.004)});
  pool::PlanarObject pencil;
  pencil.name = "pencil";
  pencil.shape.kind = pool::PlanarShapeKind::polygon;
  for (int k = 0; k < 6; ++k) pencil.shape.vertices.emplace_back(0.00404 * std::cos(k * M_PI / 3), 0.00404 * std::sin(k * M_PI / 3));
  cases.push_back({pencil, at(0.004, 0.1, 0.4)});
  for (const Case& c : cases) {
    const auto g = close_on(c.o, c.p);
    ASSERT_TRUE(g.closed) << c.o.name << ": " << g.reason;
    expect_contacts_on_face_and_boundary(c.o, c.p, g);
    double residual = 0;
    EXPECT_TRUE(equilibrium_feasible(g.grasp, &residual)) << c.o.name << " residual " << residual;
    for (int d = 0; d < M().dofs(); ++d) {
      EXPECT_GE(g.grasp.q[d], -1.0);
      EXPECT_LE(g.grasp.q[d], 1.3);
    }
  }
  // The book stands on the palm: its flat bottom gives two palm contacts at
  // its corners, and the fingertips pinch its top corners.
  const auto g = close_on(book, on_palm(0.0));
  ASSERT_TRUE(g.closed) << g.reason;
  EXPECT_TRUE(g.palm);
  EXPECT_TRUE(g.pinch);
  ASSERT_EQ(g.grasp.contacts.size(), 4u);
  EXPECT_EQ(g.grasp.contacts[0].link, 0);
  EXPECT_NEAR(g.grasp.contacts[0].position.x(), -0.0125, 1e-15);
  EXPECT_NEAR(g.grasp.contacts[1].position.x(), 0.0125, 1e-15);
  EXPECT_NEAR(g.grasp.object_origin.y(), 0.055, 1e-15);
}

TEST(PlanarBuilder, FlatEdgeFlushOnAFaceGivesTwoContactsAtTheOverlapEnds) {
  // A wedge whose slanted sides lie on the distal faces' lines of the fingers
  // turned to t0 = 0.1, between s = 0.09 and 0.11 along the finger: as the
  // finger turns toward t0 both ends of each side approach the face at rates
  // proportional to their s, so they touch together, flush, at t0.
  const double t0 = 0.1, h = 0.006;
  const Eigen::Vector2d b(-0.03, 0.0), n(std::cos(t0), -std::sin(t0)), u(std::sin(t0), std::cos(t0));
  const Eigen::Vector2d lb = b + h * n + 0.09 * u, lt = b + h * n + 0.11 * u;
  const Eigen::Vector2d c(0.0, 0.5 * (lb.y() + lt.y()));
  pool::PlanarObject wedge;
  wedge.name = "wedge";
  wedge.shape.kind = pool::PlanarShapeKind::polygon;
  wedge.shape.vertices = {lb - c, Eigen::Vector2d(-lb.x(), lb.y()) - c, Eigen::Vector2d(-lt.x(), lt.y()) - c, lt - c};
  const auto p = at(c.x(), c.y());
  const auto g = close_on(wedge, p);
  ASSERT_TRUE(g.closed) << g.reason;
  EXPECT_NEAR(g.grasp.q[dof("left_1")], t0, 1e-10);
  ASSERT_EQ(g.grasp.contacts.size(), 4u);
  EXPECT_EQ(g.grasp.contacts[0].link, link("left_3"));
  EXPECT_EQ(g.grasp.contacts[1].link, link("left_3"));
  EXPECT_NEAR(g.grasp.contacts[0].position.y(), 0.01, 1e-9);
  EXPECT_NEAR(g.grasp.contacts[1].position.y(), 0.03, 1e-9);
  EXPECT_EQ(g.grasp.contacts[2].link, link("right_3"));
  expect_contacts_on_face_and_boundary(wedge, p, g);
  EXPECT_TRUE(equilibrium_feasible(g.grasp));  // friction 0.8 > tan(0.1) holds the wedge up
}

TEST(PlanarBuilder, BadClosingsAreRejectedWithTheReason) {
  // A small ball on the palm: the proximal links touch it, the distal joints
  // close to their limits and the fingers run into each other.
  auto g = close_on(circle(0.01, "ball"), on_palm(0.0));
  EXPECT_FALSE(g.closed);
  EXPECT_NE(g.reason.find("fingers collide"), std::string::npos) << g.reason;
  // A golf ball level with the gap between the middle and distal links: the
  // middle link's tip corner meets it first.
  auto golf = circle(0.02135, "golf");
  auto p = at(0.0, 0.076);
  p.start[""] = {-0.1, 0.0, 0.0};
  g = close_on(golf, p);
  EXPECT_FALSE(g.closed);
  EXPECT_NE(g.reason.find("tip corner"), std::string::npos) << g.reason;
  // An object beside the hand: neither finger touches it.
  g = close_on(circle(0.01, "far"), at(0.0, 0.3));
  EXPECT_FALSE(g.closed);
  EXPECT_NE(g.reason.find("without touching"), std::string::npos) << g.reason;
}

TEST(PlanarBuilder, ImpossiblePlacementsAreInputErrorsAtThePlacementLine) {
  auto expect_error = [](const pool::PlanarObject& o, const pool::PlanarPlacement& p, const std::string& needle) {
    try {
      close_on(o, p);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const io::InputError& e) {
      EXPECT_EQ(e.file(), "objects.yaml");
      EXPECT_EQ(e.line(), 7);
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error(circle(0.01), at(0.0, 0.005), "below the palm");
  expect_error(circle(0.03), at(0.0, 0.06), "already touches or overlaps");
  auto p = at(0.0, 0.1);
  p.start[""] = {-1.2, 0.0, 0.0};
  expect_error(circle(0.01), p, "outside its limits");
  p.start[""] = {0.0, 0.0};
  expect_error(circle(0.01), p, "has 2 values");
  p.start.clear();
  p.start["middle"] = {0.0, 0.0, 0.0};
  expect_error(circle(0.01), p, "finger 'middle'");
}

// ---------------------------------------------------------------------------
// Objects file

namespace {



void expect_objects_error(const std::string& text, const std::string& needle_line, const std::string& reason) {
  test::TempDir dir;
  const std::string path = dir.write("objects.yaml", text);
  const int line = test::line_of(text, needle_line);
  try {
    pool::load_planar_objects(path);
    ADD_FAILURE() << "accepted: " << reason;
  } catch (const io::InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ":" + std::to_string(line) + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(reason), std::string::npos) << what;
  }
}

}  // namespace

TEST(PlanarObjects, ReadsEveryShapeAndTheContactDefaults) {
  test::TempDir dir;
  const auto objs = pool::load_planar_objects(dir.write("objects.yaml", kObjects));
  ASSERT_EQ(objs.objects.size(), 5u);
  EXPECT_EQ(*objs.design, "gripper2f");
  const auto& cork = objs.objects[0];
  EXPECT_EQ(cork.shape.kind, pool::PlanarShapeKind::circle);
  EXPECT_DOUBLE_EQ(cork.shape.radius, 0.0115);
  EXPECT_DOUBLE_EQ(cork.friction, 0.7);
  EXPECT_DOUBLE_EQ(cork.torsion, 0.003);
  ASSERT_EQ(cork.placements.size(), 2u);
  EXPECT_EQ(cork.placements[1].line, 10);
  EXPECT_DOUBLE_EQ(objs.objects[1].friction, 0.5);
  EXPECT_EQ(objs.objects[2].model, model::ContactModel::pcwf);
  EXPECT_EQ(objs.objects[2].placements[0].start.at("left").size(), 3u);
  EXPECT_EQ(objs.objects[3].shape.vertices.size(), 6u);
  EXPECT_TRUE(objs.objects[4].placements[0].on_palm);

  const auto built = pool::build_planar_grasps(M(), objs);
  ASSERT_EQ(built.size(), 6u);
  for (const auto& g : built) {
    ASSERT_TRUE(g.closed) << g.grasp.id << ": " << g.reason;
    EXPECT_TRUE(equilibrium_feasible(g.grasp)) << g.grasp.id;
  }
  EXPECT_EQ(built[1].grasp.id, "cork-02");
  EXPECT_EQ(built[3].grasp.contacts[0].model, model::ContactModel::pcwf);
  EXPECT_EQ(built[3].grasp.contacts[0].torsion, 0.0);
  EXPECT_TRUE(built[5].palm);
}

TEST(PlanarObjects, MalformedFilesGiveFileLineErrors) {
  const std::string t = kObjects;
  expect_objects_error(test::replace_once(t, "    shape: circle\n", "    shape: circle\n    colour: red\n"), "colour: red",
                       "unknown key 'colour'");
  expect_objects_error(test::replace_once(t, "shape: ellipse", "shape: torus"), "shape: torus", "unknown shape 'torus'");
  expect_objects_error(test::replace_once(t, "{radius: 0.0115}", "{radius: -0.0115}"), "radius: -0.0115", "must be positive");
  expect_objects_error(test::replace_once(t, "width: 0.043", "width: -0.043"), "width: -0.043", "must be positive");
  expect_objects_error(test::replace_once(t, "corner_radius: 0.006", "corner_radius: 0.03"), "corner_radius: 0.03",
                       "exceeds half the smaller side");
  expect_objects_error(test::replace_once(t, "{radius: 0.0115}", "{diameter: 0.023}"), "{diameter: 0.023}", "unknown key 'diameter'");
  expect_objects_error(test::replace_once(t, "{x: 0.004, y: 0.1}", "{x: 0.004, y: 0.1, z: 0}"), "{x: 0.004, y: 0.1, z: 0}",
                       "unknown key 'z'");
  expect_objects_error(test::replace_once(t, "{x: 0.004, y: 0.1}", "{x: 0.004}"), "{x: 0.004}", "needs 'y'");
  expect_objects_error(test::replace_once(t, "- {x: 0, on_palm: true}", "- {x: 0, y: 0.1, on_palm: true}"), "on_palm: true}",
                       "not both");
  expect_objects_error(test::replace_once(t, "friction: 0.5", "friction: -0.5"), "friction: -0.5", "negative friction");
  expect_objects_error(test::replace_once(t, "name: egg", "name: cork"), "name: cork\n    shape: ellipse", "duplicate object name");
  expect_objects_error(test::replace_once(t, "[-0.004, 0]", "[-0.001, 0]"), "size: {vertices", "not strictly convex");
  expect_objects_error(test::replace_once(t, "    model: pcwf\n", "    model: pcwf\n    torsion: 0.002\n"), "torsion: 0.002",
                       "soft contacts only");
  expect_objects_error(test::replace_once(t, "format: eigenhand-objects/1", "format: eigenhand-objects/2"), "format:",
                       "unsupported format");
  expect_objects_error(test::replace_once(t, "{x: 0, y: 0.1}", "{x: zero, y: 0.1}"), "x: zero", "expected a number");
}

