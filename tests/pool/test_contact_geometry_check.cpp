// The pool loader's geometry check (lib/pool/contact_geometry_check.hpp):
// contacts on gripper2f's right_3 box, x in [-0.006, 0.006], y in [0.004,
// 0.036], z in [-0.01, 0.01] (its URDF), put on, off and inside the box by
// known distances; a cylinder link's tessellation allowance; the commands'
// --no-geometry-check.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "lib/io/input_error.hpp"
#include "lib/io/number_format.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/pool/contact_geometry_check.hpp"
#include "lib/pool/pool.hpp"
#include "tests/pool/planar_hands.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

namespace {

// A one-grasp gripper2f pool: a contact on left_2's inner face, then one on
// `link` at `position` with `normal` (YAML flow lists).
std::string pool_text(const std::string& position, const std::string& normal, const std::string& design = "gripper2f",
                      const std::string& link = "right_3") {
  return "format: eigenhand-pool/1\ndesign: " + design +
         "\ngrasps:\n"
         "  - id: pinch\n"
         "    object: thing\n"
         "    joints: {left_1: 0, left_2: 0, left_3: 0, right_1: 0, right_2: 0, right_3: 0}\n"
         "    object_origin: [0, 0.1, 0]\n"
         "    contacts:\n"
         "      - {link: left_2, position: [0.006, 0.02, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}\n"
         "      - {link: " + link + ", position: " + position + ", normal: " + normal +
         ", friction: 0.8, model: soft, torsion: 0.002}\n";
}

// The error load_pool throws, or "" if it loads.
std::string load_error(const std::string& file, const model::HandModel& m, bool check = true) {
  pool::PoolLoadOptions o;
  o.check_geometry = check;
  try {
    pool::load_pool(file, m, o);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

const char* kFix = "put the contact on the link's collision geometry, or pass --no-geometry-check)";

}  // namespace

TEST(PointTriangleDistance, EveryVoronoiRegionAgainstHandValues) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_NEAR(pool::point_triangle_distance({0.2, 0.3, 0.5}, a, b, c), 0.5, 1e-15);            // above the face
  EXPECT_NEAR(pool::point_triangle_distance({-1, -1, 0}, a, b, c), std::sqrt(2.0), 1e-15);      // vertex a
  EXPECT_NEAR(pool::point_triangle_distance({2, -1, 1}, a, b, c), std::sqrt(3.0), 1e-15);       // vertex b
  EXPECT_NEAR(pool::point_triangle_distance({0.5, -2, 0}, a, b, c), 2.0, 1e-15);                // edge ab
  EXPECT_NEAR(pool::point_triangle_distance({1, 1, 0}, a, b, c), std::sqrt(0.5), 1e-15);        // edge bc
  EXPECT_NEAR(pool::point_triangle_distance({-3, 0.5, 4}, a, b, c), 5.0, 1e-15);                // edge ca
  EXPECT_NEAR(pool::point_triangle_distance({-0.5, 2, 0}, a, b, c), std::sqrt(1.25), 1e-15);    // vertex c
}

TEST(ContactGeometryCheck, ContactsOnTheFaceWithinToleranceOrInsideItPass) {
  test::TempDir dir;
  const auto& m = test::gripper2f();
  for (const char* pos : {"[-0.006, 0.02, 0.0]", "[-0.00605, 0.02, 0.0]", "[-0.00595, 0.02, 0.0]", "[-0.006, 0.036, 0.0]",
                          "[-0.006, 0.004, 0.0]", "[-0.006, 0.02, 0.01]"})
    EXPECT_EQ(load_error(dir.write("p.yaml", pool_text(pos, "[-1.0, 0.0, 0.0]")), m), "") << pos;
  // A tilted normal (16 degrees off the face normal) and, at the tip corner, the tip face's normal.
  EXPECT_EQ(load_error(dir.write("p.yaml", pool_text("[-0.006, 0.02, 0.0]", "[-0.96, 0.28, 0.0]")), m), "");
  EXPECT_EQ(load_error(dir.write("p.yaml", pool_text("[-0.006, 0.036, 0.0]", "[0.0, 1.0, 0.0]")), m), "");
  // The shipped pools.
  EXPECT_EQ(load_error(test::data("pools/gripper2f-basics.yaml"), m), "");
  EXPECT_EQ(load_error(test::data("pools/household-2f.yaml"), m), "");
}

TEST(ContactGeometryCheck, AContactOffTheSurfaceIsAnErrorAtItsLineWithTheDistance) {
  test::TempDir dir;
  const auto& m = test::gripper2f();
  struct Case {
    const char* position;
    const char* mm;
  };
  // 2 mm outside the inner face; 4 mm beyond the link's end (from the edge
  // (-0.006, 0.036)); 0.15 mm outside; 2 mm above the box's top z = 0.01.
  for (const Case& c : {Case{"[-0.008, 0.02, 0.0]", "2"}, Case{"[-0.006, 0.040, 0.0]", "4"}, Case{"[-0.00615, 0.02, 0.0]", "0.15"},
                        Case{"[-0.006, 0.02, 0.012]", "2"}}) {
    const std::string text = pool_text(c.position, "[-1.0, 0.0, 0.0]");
    const std::string file = dir.write("p.yaml", text);
    EXPECT_EQ(load_error(file, m), file + ":" + std::to_string(test::line_of(text, "{link: right_3")) +
                                       ": contact 2 of grasp pinch is " + c.mm + " mm from link right_3's surface (at most 0.1 mm allowed: " +
                                       kFix);
    EXPECT_EQ(load_error(file, m, false), "") << "the check is off";
  }
}

TEST(ContactGeometryCheck, ANormalIntoTheLinkIsAnError) {
  test::TempDir dir;
  const auto& m = test::gripper2f();
  // Flipped on the face; along the face; at the tip corner pointing into both faces that meet there.
  for (const auto& [pos, normal] : {std::pair{"[-0.006, 0.02, 0.0]", "[1.0, 0.0, 0.0]"}, std::pair{"[-0.006, 0.02, 0.0]", "[0.0, 1.0, 0.0]"},
                                    std::pair{"[-0.006, 0.036, 0.0]", "[0.6, -0.8, 0.0]"}}) {
    const std::string text = pool_text(pos, normal);
    const std::string file = dir.write("p.yaml", text);
    EXPECT_EQ(load_error(file, m), file + ":" + std::to_string(test::line_of(text, "{link: right_3")) +
                                       ": contact 2 of grasp pinch: its normal points into link right_3 (it must point out of the link, "
                                       "into the object: flip it, or pass --no-geometry-check)")
        << pos << " " << normal;
  }
}

// A cylinder link (axis z, radius 10 mm, centred at (0, 0.02)): its mesh is
// the inscribed 32-gon, so the tolerance is 0.1 mm + r (1 - cos(pi/32)). A
// point on the true circle midway between two polygon vertices (angle pi/32)
// passes; 0.12 mm outside the circle there is 0.12 mm + the gap from the
// polygon.
TEST(ContactGeometryCheck, ACylinderLinkAllowsItsTessellationGap) {
  test::TempDir dir;
  std::string urdf = test::read_text(test::data("designs/gripper2f/gripper2f.urdf"));
  // left_3's box (the last link before joint left_1) becomes the cylinder.
  urdf = test::replace_once(urdf, "<geometry><box size=\"0.012 0.032 0.02\"/></geometry>\n    </collision>\n  </link>\n  <joint name=\"left_1\"",
                            "<geometry><cylinder radius=\"0.01\" length=\"0.02\"/></geometry>\n    </collision>\n  </link>\n  <joint name=\"left_1\"");
  dir.write("gripper2f.urdf", urdf);
  std::string design = test::read_text(test::data("designs/gripper2f/gripper2f.yaml"));
  const model::HandModel m = model::load_design(dir.write("gripper2f.yaml", design));
  const double r = 0.01, gap = r * (1 - std::cos(M_PI / 32));
  auto at = [&](double radius) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "[%.17g, %.17g, 0.0]", radius * std::cos(M_PI / 32), 0.02 + radius * std::sin(M_PI / 32));
    return std::string(buf);
  };
  const char* normal = "[0.99518472667219693, 0.098017140329560604, 0.0]";  // (cos, sin)(pi/32)
  EXPECT_EQ(load_error(dir.write("p.yaml", pool_text(at(r), normal, "gripper2f", "left_3")), m), "");
  const std::string text = pool_text(at(r + 0.00012), normal, "gripper2f", "left_3");
  const std::string file = dir.write("p.yaml", text);
  EXPECT_EQ(load_error(file, m), file + ":" + std::to_string(test::line_of(text, "{link: left_3")) +
                                     ": contact 2 of grasp pinch is " + io::format_significant(1e3 * (0.00012 + gap), 3) +
                                     " mm from link left_3's surface (at most " + io::format_significant(1e3 * (1e-4 + gap), 3) +
                                     " mm allowed: " + kFix);
}

TEST(ContactGeometryCheck, ALinkWithoutCollisionGeometryCannotBeChecked) {
  test::TempDir dir;
  std::vector<test::planar_hands::FingerSpec> fingers = test::planar_hands::mirrored({0.032, 0.032, 0.032});
  fingers[1].collision = {true, true, false};
  const model::HandModel m = model::load_design(test::planar_hands::write_hand(dir, "bare", fingers));
  const std::string text = pool_text("[-0.006, 0.02, 0.0]", "[-1.0, 0.0, 0.0]", "bare");
  const std::string file = dir.write("p.yaml", text);
  EXPECT_EQ(load_error(file, m), file + ":" + std::to_string(test::line_of(text, "{link: right_3")) +
                                     ": contact 2 of grasp pinch: link right_3 has no collision geometry, so the contact cannot be "
                                     "checked against its surface (add a <collision> to link 'right_3' in " + m.urdf_file +
                                     ", or pass --no-geometry-check)");
  EXPECT_EQ(load_error(file, m, false), "");
}

// The commands refuse the pool with exit 2 and the message, write nothing,
// and accept it with --no-geometry-check.
TEST(ContactGeometryCheck, CommandsRefuseTheBadPoolUnlessTold) {
  test::TempDir dir;
  const std::string text = pool_text("[-0.008, 0.02, 0.0]", "[-1.0, 0.0, 0.0]");
  const std::string pool = dir.write("bad.yaml", text);
  const std::string message = pool + ":" + std::to_string(test::line_of(text, "{link: right_3")) +
                              ": contact 2 of grasp pinch is 2 mm from link right_3's surface";
  const std::string json = dir.file("out.json");
  for (const std::string& cmd : {"analyze --pool " + pool + " --json " + json, "quality --pool " + pool + " --json " + json,
                                 "bench pool-load --pool " + pool}) {
    const test::CommandRun bad = test::run(cmd);
    EXPECT_EQ(bad.code, 2) << cmd << "\n" << bad.output;
    EXPECT_NE(bad.output.find(message), std::string::npos) << cmd << "\n" << bad.output;
    EXPECT_FALSE(std::filesystem::exists(json)) << cmd;
    const test::CommandRun ok = test::run(cmd + " --no-geometry-check");
    EXPECT_EQ(ok.code, 0) << cmd << "\n" << ok.output;
    std::filesystem::remove(json);
  }
  const test::CommandRun opt = test::run("optimize --design " + test::data("designs/gripper2f") + " --pool " + pool + " --no-plot -o " +
                                         dir.file("opt"));
  EXPECT_EQ(opt.code, 2) << opt.output;
  EXPECT_NE(opt.output.find(message), std::string::npos) << opt.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("opt")));
  const test::CommandRun opt_off = test::run("optimize --design " + test::data("designs/gripper2f") + " --pool " + pool +
                                             " --no-plot --no-geometry-check -o " + dir.file("opt"));
  EXPECT_EQ(opt_off.output.find("mm from link"), std::string::npos) << opt_off.output;
}
