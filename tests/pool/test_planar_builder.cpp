// Planar pool construction: the objects file, the closing of the fingers on
// exact 2-D geometry, transposes, the pool writer and the form-closure test.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <tuple>

#include "lib/analysis/form_closure.hpp"
#include "lib/grasp/grasp_blocks.hpp"
#include "lib/io/input_error.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/pool/planar_builder.hpp"
#include "lib/pool/pool_writer.hpp"
#include "lib/pool/transpose.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

namespace {

const model::HandModel& M() { return test::gripper2f(); }

int link(const char* name) { return M().link_index(name); }
int dof(const char* joint) { return M().joints[static_cast<std::size_t>(M().joint_index(joint))].dof; }

pool::PlanarObject circle(double r, const std::string& name = "disc") {
  pool::PlanarObject o;
  o.name = name;
  o.shape.kind = pool::PlanarShapeKind::circle;
  o.shape.radius = r;
  return o;
}

pool::PlanarPlacement at(double x, double y, double rotation = 0.0) {
  pool::PlanarPlacement p;
  p.x = x;
  p.y = y;
  p.rotation = rotation;
  p.line = 7;
  return p;
}

pool::PlanarPlacement on_palm(double x, double rotation = 0.0) {
  pool::PlanarPlacement p;
  p.x = x;
  p.on_palm = true;
  p.rotation = rotation;
  p.line = 7;
  return p;
}

pool::PlanarGrasp close_on(const pool::PlanarObject& o, const pool::PlanarPlacement& p) {
  return pool::close_planar(M(), o, p, 1, "objects.yaml");
}

bool form_closed(const pool::Grasp& g, double* residual = nullptr) {
  const auto act = model::resolve_actuation(M(), M().parameter_values());
  grasp::GraspBlocks b;
  grasp::build_grasp_blocks(M(), act, g, 8, b);
  return analysis::form_closed(M(), b, residual);
}

// Every contact on its link's inner face (or the palm's top face) and on the
// object's boundary; no link inside the object.
void expect_contacts_on_face_and_boundary(const pool::PlanarObject& o, const pool::PlanarPlacement& p,
                                          const pool::PlanarGrasp& g) {
  const pool::PlanarGeometry geo = pool::planar_geometry(M());
  const pool::PlacedShape shape = pool::place_object(o, p, geo);
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(M(), g.grasp.q, poses);
  ASSERT_FALSE(g.grasp.contacts.empty());
  for (const pool::Contact& c : g.grasp.contacts) {
    const std::string& name = M().links[static_cast<std::size_t>(c.link)].name;
    EXPECT_NEAR(c.normal.norm(), 1.0, 1e-15);
    EXPECT_EQ(c.position.z(), 0.0);
    if (c.link == 0) {
      EXPECT_EQ(c.position.y(), 0.0);
      EXPECT_EQ(c.normal, Eigen::Vector3d(0, 1, 0));
      EXPECT_GE(c.position.x(), geo.palm_x0);
      EXPECT_LE(c.position.x(), geo.palm_x1);
    } else {
      const double inner = name.rfind("left_", 0) == 0 ? 1.0 : -1.0;
      EXPECT_EQ(c.position.x(), inner * 0.006) << name;  // on the inner face plane, exactly
      EXPECT_GE(c.position.y(), 0.004 - 1e-12) << name;
      EXPECT_LE(c.position.y(), 0.036 + 1e-12) << name;
      EXPECT_EQ(c.normal, Eigen::Vector3d(inner, 0, 0)) << name;
    }
    const Eigen::Vector3d pb = poses[static_cast<std::size_t>(c.link)] * c.position;
    EXPECT_LE(std::abs(shape.signed_distance(pb.head<2>())), 1e-9) << g.grasp.id << " " << name;
    // The normal supports the object there: the whole object lies on its
    // far side of the face (the contact is the object's extreme point along -n).
    const Eigen::Vector2d nb = (poses[static_cast<std::size_t>(c.link)].linear() * c.normal).head<2>();
    EXPECT_NEAR(nb.dot(pb.head<2>()), -shape.support_value(-nb), 1e-9) << name;
  }
  for (std::size_t l = 1; l < M().links.size(); ++l)
    EXPECT_GE(shape.separation(pool::link_box(poses, static_cast<int>(l), geo)), -1e-9) << M().links[l].name;
}

}  // namespace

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
  EXPECT_TRUE(form_closed(g.grasp));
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
  EXPECT_TRUE(form_closed(g.grasp));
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
    EXPECT_TRUE(form_closed(g.grasp, &residual)) << c.o.name << " residual " << residual;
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
  EXPECT_TRUE(form_closed(g.grasp));  // friction 0.8 > tan(0.1) holds the wedge up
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

const char* kObjects = R"(format: eigenhand-objects/1
design: gripper2f
defaults: {friction: 0.7, model: soft, torsion: 0.003}
objects:
  - name: cork
    shape: circle
    size: {radius: 0.0115}
    placements:
      - {x: 0, y: 0.1}
      - {x: 0.004, y: 0.1}
  - name: egg
    shape: ellipse
    size: {width: 0.043, height: 0.057}
    friction: 0.5
    placements:
      - {x: 0, y: 0.07, start: [0, 0, 0]}
  - name: box
    shape: rounded_rectangle
    size: {width: 0.046, height: 0.02, corner_radius: 0.006}
    model: pcwf
    placements:
      - {x: 0, y: 0.09, rotation: 0.03, start: {left: [0, 0, 0], right: [0, 0, 0]}}
  - name: hex
    shape: polygon
    size: {vertices: [[0.004, 0], [0.002, 0.0035], [-0.002, 0.0035], [-0.004, 0], [-0.002, -0.0035], [0.002, -0.0035]]}
    placements:
      - {x: 0, y: 0.1}
  - name: book
    shape: rectangle
    size: {width: 0.025, height: 0.11}
    placements:
      - {x: 0, on_palm: true}
)";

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
    EXPECT_TRUE(form_closed(g.grasp)) << g.grasp.id;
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

// ---------------------------------------------------------------------------
// Transposes

namespace {

void expect_same_grasp(const pool::Grasp& a, const pool::Grasp& b, double tol, bool ids = true) {
  if (ids) {
    EXPECT_EQ(a.id, b.id);
  }
  EXPECT_EQ(a.object, b.object);
  ASSERT_EQ(a.q.size(), b.q.size());
  EXPECT_LE((a.q - b.q).cwiseAbs().maxCoeff(), tol);
  EXPECT_LE((a.object_origin - b.object_origin).cwiseAbs().maxCoeff(), tol);
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  // As sets: the transpose of a symmetric grasp lists the right finger first.
  std::vector<bool> used(b.contacts.size(), false);
  for (const auto& c : a.contacts) {
    bool found = false;
    for (std::size_t j = 0; j < b.contacts.size() && !found; ++j) {
      const auto& d = b.contacts[j];
      if (used[j] || d.link != c.link || (c.position - d.position).cwiseAbs().maxCoeff() > tol ||
          (c.normal - d.normal).cwiseAbs().maxCoeff() > tol || c.friction != d.friction || c.model != d.model ||
          c.torsion != d.torsion)
        continue;
      used[j] = found = true;
    }
    EXPECT_TRUE(found) << "contact on " << M().links[static_cast<std::size_t>(c.link)].name << " at " << c.position.transpose();
  }
}

}  // namespace

TEST(Transpose, TwiceIsTheOriginalAndASymmetricGraspIsItsOwnTranspose) {
  const auto map = pool::transpose_map(M());
  // Asymmetric: an egg off-centre and tilted.
  pool::PlanarObject egg;
  egg.name = "egg";
  egg.shape.kind = pool::PlanarShapeKind::ellipse;
  egg.shape.width = 0.043;
  egg.shape.height = 0.057;
  const auto g = close_on(egg, at(0.0, 0.07, 0.3));
  ASSERT_TRUE(g.closed) << g.reason;
  const pool::Grasp t = pool::transpose_grasp(map, g.grasp);
  EXPECT_EQ(t.id, "egg-01-T");
  EXPECT_EQ(t.q[dof("right_1")], g.grasp.q[dof("left_1")]);
  EXPECT_EQ(t.q[dof("left_3")], g.grasp.q[dof("right_3")]);
  EXPECT_NE(t.q[dof("left_1")], g.grasp.q[dof("left_1")]);  // really asymmetric
  const pool::Grasp tt = pool::transpose_grasp(map, t);
  EXPECT_EQ(tt.id, g.grasp.id);
  expect_same_grasp(tt, g.grasp, 1e-12);
  for (std::size_t i = 0; i < tt.contacts.size(); ++i) EXPECT_EQ(tt.contacts[i].link, g.grasp.contacts[i].link);

  // In the base frame the transpose is the original turned 180 degrees about y.
  std::vector<Eigen::Isometry3d> p, pt;
  model::forward_kinematics(M(), g.grasp.q, p);
  model::forward_kinematics(M(), t.q, pt);
  for (std::size_t i = 0; i < t.contacts.size(); ++i) {
    const auto& c = g.grasp.contacts[i];
    const auto& d = t.contacts[i];
    const Eigen::Vector3d a = p[static_cast<std::size_t>(c.link)] * c.position, b = pt[static_cast<std::size_t>(d.link)] * d.position;
    EXPECT_LE((b - Eigen::Vector3d(-a.x(), a.y(), -a.z())).norm(), 1e-15);
    const Eigen::Vector3d na = p[static_cast<std::size_t>(c.link)].linear() * c.normal;
    const Eigen::Vector3d nb = pt[static_cast<std::size_t>(d.link)].linear() * d.normal;
    EXPECT_LE((nb - Eigen::Vector3d(-na.x(), na.y(), -na.z())).norm(), 1e-15);
  }
  EXPECT_EQ(t.object_origin, Eigen::Vector3d(0.0, 0.07, 0.0));
  double r0 = 0, r1 = 0;
  EXPECT_TRUE(form_closed(g.grasp, &r0));
  EXPECT_TRUE(form_closed(t, &r1));

  // Symmetric: a cork centred between the fingers, with a palm contact too.
  for (const auto& [o, pl] : {std::pair{circle(0.0115, "cork"), at(0.0, 0.1)}, std::pair{circle(0.04, "mug"), [] {
                                auto q = on_palm(0.0);
                                q.start[""] = {-0.9, 0.0, 0.0};
                                return q;
                              }()}}) {
    const auto s = close_on(o, pl);
    ASSERT_TRUE(s.closed) << s.reason;
    const pool::Grasp st = pool::transpose_grasp(map, s.grasp);
    EXPECT_EQ(st.id, s.grasp.id + "-T");
    expect_same_grasp(st, s.grasp, 1e-10, /*ids=*/false);
  }
}

TEST(Transpose, DesignsWithoutLeftRightPairsAreRefused) {
  model::HandModel m = M();
  m.links[static_cast<std::size_t>(m.link_index("right_2"))].name = "thumb_2";
  EXPECT_THROW(pool::transpose_map(m), std::invalid_argument);
  model::HandModel m2 = M();
  m2.joints[static_cast<std::size_t>(m2.joint_index("left_3"))].upper = 1.2;
  EXPECT_THROW(pool::transpose_map(m2), std::invalid_argument);
  model::HandModel m3 = M();
  m3.joints[static_cast<std::size_t>(m3.joint_index("right_2"))].origin.translation().y() = 0.05;
  EXPECT_THROW(pool::transpose_map(m3), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// Writer

TEST(PoolWriter, RoundTripsExactlyAndDeterministically) {
  test::TempDir dir;
  pool::Pool p;
  p.design = "gripper2f";
  p.friction_edges = 6;
  const auto a = close_on(circle(0.0115, "cork"), at(0.004, 0.1));
  ASSERT_TRUE(a.closed);
  p.grasps.push_back(a.grasp);
  p.grasps.push_back(pool::transpose_grasp(M(), a.grasp));
  pool::Grasp odd;
  odd.id = "odd: id #1";  // needs quoting
  odd.object = "true";   // a YAML keyword
  odd.q = Eigen::VectorXd::Zero(6);
  odd.q << 1.0 / 3.0, -0.0, 1e-7, 1.3, -1.0, 0.1 + 0.2;
  odd.object_origin = Eigen::Vector3d(-1e-300, 0.07, 2.5e-17);
  odd.object_radius = 0.0123456789012345;
  pool::Contact c;
  c.link = 0;
  c.position = Eigen::Vector3d(std::nextafter(0.01, 1.0), 0.0, 0.0);
  c.normal = Eigen::Vector3d(0.6, 0.8, 0.0);
  c.friction = 0.3;
  c.model = model::ContactModel::pcwf;
  odd.contacts.push_back(c);
  p.grasps.push_back(odd);

  const std::string text = pool::render_pool(p, M(), {"a header\nwith two lines", {"first", "", "third"}});
  EXPECT_EQ(text, pool::render_pool(p, M(), {"a header\nwith two lines", {"first", "", "third"}}));
  EXPECT_EQ(text.rfind("# a header\n# with two lines\nformat: eigenhand-pool/1\n", 0), 0u) << text;
  EXPECT_NE(text.find("joints: {left_1: "), std::string::npos);
  for (const char* neg0 : {"-0.0,", "-0.0]", "-0.0}"}) EXPECT_EQ(text.find(neg0), std::string::npos) << "negative zero written";
  const std::string path = dir.file("pool.yaml");
  pool::write_pool(path, p, M(), {"a header\nwith two lines", {"first", "", "third"}});
  EXPECT_EQ(test::read_text(path), text);

  const pool::Pool back = pool::load_pool(path, M());
  EXPECT_EQ(back.design, p.design);
  EXPECT_EQ(back.friction_edges, 6);
  ASSERT_EQ(back.grasps.size(), p.grasps.size());
  for (std::size_t i = 0; i < p.grasps.size(); ++i) {
    const auto& x = p.grasps[i];
    const auto& y = back.grasps[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.object, y.object);
    EXPECT_EQ(x.q, y.q) << x.id;  // bit for bit
    EXPECT_EQ(x.object_origin, y.object_origin);
    EXPECT_EQ(x.object_radius, y.object_radius);
    ASSERT_EQ(x.contacts.size(), y.contacts.size());
    for (std::size_t j = 0; j < x.contacts.size(); ++j) {
      EXPECT_EQ(x.contacts[j].link, y.contacts[j].link);
      EXPECT_EQ(x.contacts[j].position, y.contacts[j].position);
      EXPECT_EQ(x.contacts[j].normal, y.contacts[j].normal);
      EXPECT_EQ(x.contacts[j].friction, y.contacts[j].friction);
      EXPECT_EQ(x.contacts[j].model, y.contacts[j].model);
      EXPECT_EQ(x.contacts[j].torsion, y.contacts[j].torsion);
    }
  }
  // Rendering what was read gives the same bytes again.
  EXPECT_EQ(pool::render_pool(back, M(), {"a header\nwith two lines", {"first", "", "third"}}), text);
  EXPECT_EQ(pool::format_number(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(pool::format_number(-0.0), "0.0");
  EXPECT_EQ(pool::format_number(2.0), "2.0");
}

// ---------------------------------------------------------------------------
// Form closure

namespace {

pool::Grasp two_tip_contacts(double y_left, double y_right, double mu, model::ContactModel cm) {
  pool::Grasp g;
  g.id = "pinch";
  g.object = "test";
  g.q = Eigen::VectorXd::Zero(6);  // straight fingers: normals along +-x in the base frame
  g.object_origin = Eigen::Vector3d(0.0, 0.08 + 0.5 * (y_left + y_right), 0.0);
  for (const auto& [name, y, sx] : {std::tuple{"left_3", y_left, 1.0}, std::tuple{"right_3", y_right, -1.0}}) {
    pool::Contact c;
    c.link = link(name);
    c.position = Eigen::Vector3d(0.006 * sx, y, 0.0);
    c.normal = Eigen::Vector3d(sx, 0.0, 0.0);
    c.friction = mu;
    c.model = cm;
    c.torsion = cm == model::ContactModel::soft ? 0.002 : 0.0;
    g.contacts.push_back(c);
  }
  return g;
}

}  // namespace

TEST(FormClosure, AntipodalPinchIsClosedAndAnOffsetFrictionlessOneIsNot) {
  double r = -1;
  // Symmetric pinch along the line between the contacts, friction 0.8: the
  // two normal forces cancel.
  EXPECT_TRUE(form_closed(two_tip_contacts(0.02, 0.02, 0.8, model::ContactModel::soft), &r));
  EXPECT_LE(r, analysis::kFormClosureTolerance);
  EXPECT_TRUE(form_closed(two_tip_contacts(0.02, 0.02, 0.0, model::ContactModel::pcwf), &r));
  EXPECT_LE(r, 1e-12);
  // Friction 0, contacts 10 mm apart in height: equal and opposite normal
  // forces leave a couple about z, unequal ones a net force: never zero.
  EXPECT_FALSE(form_closed(two_tip_contacts(0.02, 0.03, 0.0, model::ContactModel::soft), &r));
  EXPECT_GT(r, 1e-3);
  EXPECT_FALSE(form_closed(two_tip_contacts(0.02, 0.03, 0.0, model::ContactModel::pcwf), &r));
  EXPECT_GT(r, 1e-3);
  // With friction the same offset pinch closes again once the line between
  // the contacts (48 mm apart across, 10 mm in height: atan(10/48) = 11.8
  // degrees off the normals) lies inside the friction cones: mu >= 0.208.
  EXPECT_FALSE(form_closed(two_tip_contacts(0.02, 0.03, 0.15, model::ContactModel::pcwf), &r));
  EXPECT_GT(r, 1e-4);
  EXPECT_TRUE(form_closed(two_tip_contacts(0.02, 0.03, 0.25, model::ContactModel::pcwf), &r));
  EXPECT_LE(r, analysis::kFormClosureTolerance);
  EXPECT_TRUE(form_closed(two_tip_contacts(0.02, 0.03, 0.8, model::ContactModel::soft), &r));
  // No contacts at all: nothing to close.
  pool::Grasp none = two_tip_contacts(0.02, 0.02, 0.8, model::ContactModel::pcwf);
  none.contacts.clear();
  EXPECT_FALSE(form_closed(none, &r));
}

// ---------------------------------------------------------------------------
// The shipped pool and its objects

TEST(ShippedPool, HouseholdPoolIsUpToDateAndFormClosed) {
  const std::string objects_file = test::data("pools/objects/household-2f.yaml");
  const pool::Pool shipped = pool::load_pool(test::data("pools/household-2f.yaml"), M());
  const auto objects = pool::load_planar_objects(objects_file);
  EXPECT_GE(objects.objects.size(), 15u);
  const auto built = pool::build_planar_grasps(M(), objects);
  std::vector<pool::Grasp> kept;
  for (const auto& g : built)
    if (g.closed && form_closed(g.grasp)) kept.push_back(g.grasp);
  ASSERT_EQ(kept.size(), shipped.grasps.size()) << "regenerate pools/household-2f.yaml (see pools/README.md)";
  EXPECT_GE(shipped.grasps.size(), 70u);
  int pinch = 0, envelope = 0, palm = 0;
  std::set<std::string> names;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    expect_same_grasp(shipped.grasps[i], kept[i], 0.0);
    bool only_tips = true, on_palm = false;
    for (const auto& c : shipped.grasps[i].contacts) {
      const std::string& n = M().links[static_cast<std::size_t>(c.link)].name;
      on_palm = on_palm || c.link == 0;
      only_tips = only_tips && (c.link == 0 || n.back() == '3');
    }
    (only_tips ? pinch : envelope) += 1;
    palm += on_palm;
    names.insert(shipped.grasps[i].object);
  }
  EXPECT_GE(names.size(), 15u);
  EXPECT_GE(pinch, 20);
  EXPECT_GE(envelope, 20);
  EXPECT_GE(palm, 10);
  EXPECT_GE(static_cast<int>(kept.size()) - palm, 10);
}

// ---------------------------------------------------------------------------
// The command line (the real eigenhand binary, EIGENHAND_BINARY)

namespace {

int run(const std::string& args, std::string* output) {
  const auto r = eigenhand::test::run(args);
  *output = r.output;
  return r.code;
}

}  // namespace

TEST(PoolCommand, BuildsWritesAndRejectsBadInput) {
  test::TempDir dir;
  const std::string design = test::data("designs/gripper2f");
  std::string out;
  // Good input: every grasp of kObjects is form-closed; with transposes.
  const std::string objects = dir.write("objects.yaml", kObjects);
  const std::string pool_file = dir.file("pool.yaml");
  ASSERT_EQ(run("pool build-planar --design " + design + " --objects " + objects + " -o " + pool_file + " --transpose", &out), 0)
      << out;
  EXPECT_NE(out.find("not form-closed (dropped): 0"), std::string::npos) << out;
  const pool::Pool p = pool::load_pool(pool_file, M());
  ASSERT_EQ(p.grasps.size(), 12u);
  EXPECT_EQ(p.grasps[6].id, "cork-01-T");
  // A grasp that is not form-closed is dropped, and kept with --keep-all.
  const std::string slippery = dir.write(
      "slippery.yaml", test::replace_once(kObjects, "defaults: {friction: 0.7,", "defaults: {friction: 0.0,"));
  ASSERT_EQ(run("pool build-planar --design " + design + " --objects " + slippery + " -o " + dir.file("s.yaml"), &out), 0) << out;
  EXPECT_NE(out.find("not form-closed (dropped): "), std::string::npos) << out;
  const std::size_t kept = pool::load_pool(dir.file("s.yaml"), M()).grasps.size();
  EXPECT_GE(kept, 1u);
  EXPECT_LT(kept, 6u);
  ASSERT_EQ(run("pool build-planar --design " + design + " --objects " + slippery + " -o " + dir.file("s.yaml") + " --keep-all",
                &out),
            0)
      << out;
  EXPECT_EQ(pool::load_pool(dir.file("s.yaml"), M()).grasps.size(), 6u);
  // Bad input: FILE:LINE, exit 2, nothing written.
  const std::string bad_text = test::replace_once(kObjects, "shape: ellipse", "shape: torus");
  const std::string bad = dir.write("bad.yaml", bad_text);
  const std::string never = dir.file("never.yaml");
  EXPECT_EQ(run("pool build-planar --design " + design + " --objects " + bad + " -o " + never, &out), 2);
  EXPECT_NE(out.find(bad + ":" + std::to_string(test::line_of(bad_text, "torus")) + ": "), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(never));
  const std::string clash = dir.write("clash.yaml", test::replace_once(kObjects, "{x: 0, y: 0.1}", "{x: 0, y: 0.005}"));
  EXPECT_EQ(run("pool build-planar --design " + design + " --objects " + clash + " -o " + never, &out), 2);
  EXPECT_NE(out.find(clash + ":9: "), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(never));
  EXPECT_EQ(run("pool build-planar --design " + design + " -o " + never, &out), 2);  // --objects missing
  EXPECT_EQ(run("pool build-planar --help", &out), 0);
  EXPECT_NE(out.find("--keep-all"), std::string::npos);
  EXPECT_NE(out.find("form-closed"), std::string::npos);
}
