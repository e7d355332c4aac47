// The planar builder on hands of the tests' own making (planar_hands.hpp):
// link lengths, widths and the palm come from the URDF's collision boxes and
// the design's link lengths, whatever the design's parameters are called, for
// any number of links per finger and fingers that are not mirror images.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/pool/planar_builder.hpp"
#include "tests/pool/planar_hands.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;
using namespace eigenhand::test::planar_hands;

namespace {

pool::PlanarObject round_object(double r) {
  pool::PlanarObject o;
  o.name = "disc";
  o.shape.kind = pool::PlanarShapeKind::circle;
  o.shape.radius = r;
  return o;
}

pool::PlanarPlacement place_at(double x, double y) {
  pool::PlanarPlacement p;
  p.x = x;
  p.y = y;
  p.line = 3;
  return p;
}

// The box of each finger link as the test wrote it, scaled along y by the
// link's stretch s: y in [s r, s (r + L)], the inner face at x = inner w/2.
struct Face {
  double inner = 1, y0 = 0, y1 = 0;
};

Face face_of(const model::HandModel& m, const std::vector<FingerSpec>& fingers, int link) {
  for (const FingerSpec& f : fingers)
    for (std::size_t i = 0; i < f.boxes.size(); ++i)
      if (m.links[static_cast<std::size_t>(link)].name == f.name + "_" + std::to_string(i + 1)) {
        const double s = m.links[static_cast<std::size_t>(link)].stretch;
        return {-f.axis_z, s * kJointRadius, s * (kJointRadius + f.boxes[i])};
      }
  ADD_FAILURE() << "no finger link " << link;
  return {};
}

// Every contact on its link's inner face, within the face's ends, normal
// along the face normal, and on the object's boundary (to 1e-9 m); every
// finger touches; no link inside the object.
void expect_on_faces(const model::HandModel& m, const std::vector<FingerSpec>& fingers, const pool::PlanarObject& o,
                     const pool::PlanarPlacement& p, const pool::PlanarGrasp& g) {
  ASSERT_TRUE(g.closed) << g.reason;
  const pool::PlacedShape shape(o.shape, Eigen::Vector2d(p.x, *p.y), p.rotation);
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(m, g.grasp.q, poses);
  std::vector<int> touches(fingers.size(), 0);
  for (const pool::Contact& c : g.grasp.contacts) {
    const std::string& name = m.links[static_cast<std::size_t>(c.link)].name;
    ASSERT_NE(c.link, 0) << "no palm contact expected";
    const Face f = face_of(m, fingers, c.link);
    EXPECT_NEAR(c.position.x(), f.inner * kHalfWidth, 1e-9) << name;
    EXPECT_GE(c.position.y(), f.y0 - 1e-9) << name << ": before the link's base";
    EXPECT_LE(c.position.y(), f.y1 + 1e-9) << name << ": beyond the link's end";
    EXPECT_EQ(c.position.z(), 0.0);
    EXPECT_NEAR((c.normal - Eigen::Vector3d(f.inner, 0, 0)).norm(), 0.0, 1e-15) << name;
    const Eigen::Vector3d pb = poses[static_cast<std::size_t>(c.link)] * c.position;
    EXPECT_NEAR(shape.signed_distance(pb.head<2>()), 0.0, 1e-9) << name;
    for (std::size_t k = 0; k < fingers.size(); ++k)
      if (name.rfind(fingers[k].name + "_", 0) == 0) ++touches[k];
  }
  for (std::size_t k = 0; k < fingers.size(); ++k) EXPECT_GT(touches[k], 0) << "finger " << fingers[k].name << " does not touch";
}

int dof(const model::HandModel& m, const std::string& joint) {
  return m.joints[static_cast<std::size_t>(m.joint_index(joint))].dof;
}

}  // namespace

// Links of 50 mm and 30 mm (joints at y = 0 and 0.058 of the finger), and
// no parameters at all. A disc of radius R centred at (0, yc) between the
// open fingers: the left finger turns rigidly about b = (-0.03, 0), its inner
// faces on the line b + h n + s u (u = (sin t, cos t), n = (cos t, -sin t),
// h = 6 mm); the disc touches it when 0.03 cos t - yc sin t = R + h, i.e.
// t* = acos((R + h) / rho) - psi (rho = |c - b|, psi = atan2(yc, 0.03)), at
// s* = 0.03 sin t* + yc cos t* along the finger: on the distal box (s* - 0.058
// in [0.004, 0.034]), a fingertip pinch. Were every link taken as gripper2f's
// 32 mm, the distal joint would sit at 0.040 and the contact 18 mm further
// along that link.
TEST(PlanarHands, UnequalLinksPinchAtTheClosedFormAngleOnTheRealDistalFace) {
  test::TempDir dir;
  const std::vector<FingerSpec> fingers = mirrored({0.05, 0.03});
  const model::HandModel m = model::load_design(write_hand(dir, "unequal", fingers, "parameters:\n  d1: {value: 0.05}\n"));
  const double R = 0.01, yc = 0.07, h = kHalfWidth;
  const double rho = std::hypot(0.03, yc), psi = std::atan2(yc, 0.03);
  const double t = std::acos((R + h) / rho) - psi;
  const double s = 0.03 * std::sin(t) + yc * std::cos(t);
  const double distal_joint = 2 * kJointRadius + 0.05;
  ASSERT_GT(s - distal_joint, kJointRadius);
  ASSERT_LT(s - distal_joint, kJointRadius + 0.03);

  const pool::PlanarGrasp g = pool::close_planar(m, round_object(R), place_at(0, yc), 1, "objects.yaml");
  ASSERT_TRUE(g.closed) << g.reason;
  EXPECT_TRUE(g.pinch);
  EXPECT_NEAR(g.grasp.q[dof(m, "left_1")], t, 1e-10);
  EXPECT_NEAR(g.grasp.q[dof(m, "right_1")], t, 1e-10);
  EXPECT_EQ(g.grasp.q[dof(m, "left_2")], 0.0);
  ASSERT_EQ(g.grasp.contacts.size(), 2u);
  EXPECT_EQ(g.grasp.contacts[0].link, m.link_index("left_2"));
  EXPECT_EQ(g.grasp.contacts[1].link, m.link_index("right_2"));
  for (const pool::Contact& c : g.grasp.contacts) EXPECT_NEAR(c.position.y(), s - distal_joint, 1e-9);
  expect_on_faces(m, fingers, round_object(R), place_at(0, yc), g);

  // The outlines are the URDF boxes, the palm's top face its box's.
  const pool::PlanarGeometry geo = pool::planar_geometry(m);
  const pool::Polygon2& prox = geo.outlines[static_cast<std::size_t>(m.link_index("left_1"))];
  ASSERT_EQ(prox.size(), 4u);
  EXPECT_NEAR((prox[0] - Eigen::Vector2d(-h, kJointRadius)).norm(), 0, 1e-15);
  EXPECT_NEAR((prox[2] - Eigen::Vector2d(h, kJointRadius + 0.05)).norm(), 0, 1e-15);
  EXPECT_NEAR(geo.palm_x0, -0.036, 1e-15);
  EXPECT_NEAR(geo.palm_x1, 0.036, 1e-15);
  EXPECT_EQ(geo.palm_y1, 0.0);
}

// An envelope on the same hand: the proximal link touches near its 54 mm
// end, the distal one near its base; none beyond a link's end.
TEST(PlanarHands, UnequalLinksEnvelopeStaysOnTheFaces) {
  test::TempDir dir;
  const std::vector<FingerSpec> fingers = mirrored({0.05, 0.03});
  const model::HandModel m = model::load_design(write_hand(dir, "unequal", fingers));
  pool::PlanarPlacement p = place_at(0, 0.05);
  p.start[""] = {-0.5, 0.0};
  const pool::PlanarGrasp g = pool::close_planar(m, round_object(0.02), p, 1, "objects.yaml");
  expect_on_faces(m, fingers, round_object(0.02), p, g);
  EXPECT_FALSE(g.pinch);
  EXPECT_EQ(g.grasp.contacts.size(), 4u);
}

// Three links (30, 25, 20 mm) and four links (25 mm each) per finger.
TEST(PlanarHands, ThreeAndFourLinkFingersTouchOnTheirFaces) {
  test::TempDir dir;
  {
    const std::vector<FingerSpec> fingers = mirrored({0.03, 0.025, 0.02});
    const model::HandModel m = model::load_design(write_hand(dir, "three", fingers));
    const pool::PlanarGrasp g = pool::close_planar(m, round_object(0.02), place_at(0, 0.06), 1, "objects.yaml");
    expect_on_faces(m, fingers, round_object(0.02), place_at(0, 0.06), g);
    ASSERT_EQ(g.grasp.contacts.size(), 4u);  // middle and distal links of both fingers
    EXPECT_EQ(g.grasp.contacts[0].link, m.link_index("left_2"));
    EXPECT_EQ(g.grasp.contacts[1].link, m.link_index("left_3"));
  }
  {
    const std::vector<FingerSpec> fingers = mirrored({0.025, 0.025, 0.025, 0.025});
    const model::HandModel m = model::load_design(write_hand(dir, "four", fingers));
    const pool::PlanarGrasp g = pool::close_planar(m, round_object(0.01), place_at(0, 0.1), 1, "objects.yaml");
    expect_on_faces(m, fingers, round_object(0.01), place_at(0, 0.1), g);
    ASSERT_EQ(g.grasp.contacts.size(), 2u);
    EXPECT_EQ(g.grasp.contacts[0].link, m.link_index("left_4"));
    EXPECT_TRUE(g.pinch);
  }
}

// `links: {length:}` stretches the proximal boxes with their joints: with
// left_1 and right_1 at 70 mm joint to joint (s = 0.07 / 0.058) the box spans
// y in [s r, s (r + 0.05)] and the pinch follows the closed form with the
// distal joint at 0.07.
TEST(PlanarHands, DesignLinkLengthsStretchTheOutlines) {
  test::TempDir dir;
  const std::vector<FingerSpec> fingers = mirrored({0.05, 0.03});
  const model::HandModel m =
      model::load_design(write_hand(dir, "stretched", fingers, "links:\n  left_1: {length: 0.07}\n  right_1: {length: 0.07}\n"));
  const double st = 0.07 / 0.058;
  const pool::PlanarGeometry geo = pool::planar_geometry(m);
  const pool::Polygon2& prox = geo.outlines[static_cast<std::size_t>(m.link_index("left_1"))];
  ASSERT_EQ(prox.size(), 4u);
  EXPECT_NEAR((prox[0] - Eigen::Vector2d(-kHalfWidth, st * kJointRadius)).norm(), 0, 1e-15);
  EXPECT_NEAR((prox[2] - Eigen::Vector2d(kHalfWidth, st * (kJointRadius + 0.05))).norm(), 0, 1e-15);

  const double R = 0.01, yc = 0.085;
  const double t = std::acos((R + kHalfWidth) / std::hypot(0.03, yc)) - std::atan2(yc, 0.03);
  const double s = 0.03 * std::sin(t) + yc * std::cos(t);
  const pool::PlanarGrasp g = pool::close_planar(m, round_object(R), place_at(0, yc), 1, "objects.yaml");
  expect_on_faces(m, fingers, round_object(R), place_at(0, yc), g);
  EXPECT_NEAR(g.grasp.q[dof(m, "left_1")], t, 1e-10);
  ASSERT_EQ(g.grasp.contacts.size(), 2u);
  EXPECT_NEAR(g.grasp.contacts[0].position.y(), s - 0.07, 1e-9);
}

// Three fingers that are not mirror images: one-link fingers of 50 and 60 mm
// from the palm at x = -+0.03, and a 90 mm one hanging from (-0.08, 0.085)
// along +x (yaw -pi/2), closing downward (axis -z: its inner face is the
// link's +x side, the world's -y). On a disc of radius 20 mm at (0, 0.05)
// the side fingers touch near their ends and the third on its underside at
// the closed-form angle: its line through b = (-0.08, 0.085) along
// u = (cos p, -sin p) passes R + h from the centre c when
// 0.035 cos p - 0.08 sin p = R + h (v = c - b = (0.08, -0.035)).
TEST(PlanarHands, ThreeFingersNotMirrored) {
  test::TempDir dir;
  const std::vector<FingerSpec> fingers = {
      {"a", -0.03, 0, 0, -1, {0.05}, {}},
      {"b", 0.03, 0, 0, 1, {0.06}, {}},
      {"c", -0.08, 0.085, -M_PI / 2, -1, {0.09}, {}},
  };
  const model::HandModel m = model::load_design(write_hand(dir, "three-fingers", fingers));
  const double R = 0.02, h = kHalfWidth;
  const pool::PlanarGrasp g = pool::close_planar(m, round_object(R), place_at(0, 0.05), 1, "objects.yaml");
  expect_on_faces(m, fingers, round_object(R), place_at(0, 0.05), g);
  ASSERT_EQ(g.grasp.contacts.size(), 3u);
  // 0.035 cos p - 0.08 sin p = rho cos(p + psi), rho = |v|, psi = atan2(0.08, 0.035).
  const double phi = std::acos((R + h) / std::hypot(0.035, 0.08)) - std::atan2(0.08, 0.035);
  EXPECT_NEAR(g.grasp.q[dof(m, "c_1")], phi, 1e-10);
  const double s = 0.08 * std::cos(phi) + 0.035 * std::sin(phi);  // v . u, along the finger
  EXPECT_EQ(g.grasp.contacts[2].link, m.link_index("c_1"));
  EXPECT_NEAR(g.grasp.contacts[2].position.y(), s, 1e-9);
}

// A finger link or palm without collision geometry is an error at the link's
// line, naming the fix.
TEST(PlanarHands, ALinkWithoutCollisionGeometryIsAnInputError) {
  test::TempDir dir;
  std::vector<FingerSpec> fingers = mirrored({0.05, 0.03});
  fingers[0].collision = {true, false};
  const model::HandModel m = model::load_design(write_hand(dir, "bare", fingers));
  const std::string text = test::read_text(m.urdf_file);
  try {
    pool::planar_geometry(m);
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.file(), m.urdf_file);
    EXPECT_EQ(e.line(), test::line_of(text, "<link name=\"left_2\">"));
    EXPECT_EQ(e.reason(),
              "link 'left_2' (a finger link) has no collision geometry: the planar builder closes the hand on its collision shapes "
              "(add a <collision> with a box, cylinder, sphere or mesh to the link)");
  }
  const model::HandModel bare_palm = model::load_design(write_hand(dir, "palmless", mirrored({0.05, 0.03}), "", 0.072, false));
  try {
    pool::planar_geometry(bare_palm);
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.line(), test::line_of(test::read_text(bare_palm.urdf_file), "<link name=\"palm\">"));
    EXPECT_NE(e.reason().find("link 'palm' (the palm, the root link) has no collision geometry"), std::string::npos) << e.reason();
  }
}
