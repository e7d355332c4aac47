// Pool contacts whose object geometry comes from a mesh (soft_model keys
// object_mesh, object_point, ...; lib/pool/pool_loader.cpp): the same torsion
// as the same contact given the object's radii, and bad keys reported at their line.
//
// Tolerance: e_z goes as (R' R'')^(1/8) (Winkler, thesis App. C), so the fit's
// curvature error (0.4 % on the sphere with the default 40-vertex patch, a
// quadric's quartic bias) shows in the torsion at a quarter of that; 0.3 %
// leaves room for it and fails at anything else.
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <string>

#include "lib/geometry/mesh.hpp"
#include "lib/io/input_error.hpp"
#include "lib/pool/pool.hpp"
#include "tests/geometry/synthetic_meshes.hpp"
#include "tests/support/one_contact_pool.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

namespace {

std::string pool_text(const std::string& object_keys) {
  return test::one_contact_pool(
      "        model: soft\n"
      "        soft_model:\n"
      "          model: winkler\n"
      "          load: 0.1\n"
      "          finger_radii: [0.01, .inf]\n" +
      object_keys +
      "          depth: 0.002\n"
      "          modulus: 1.0e6\n");
}

class MeshPool : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(dir.path() / "meshes");
    geometry::write_off(test::ellipsoid_mesh(0.02, 0.02, 0.02, 5), dir.file("meshes/ball.off"));
    geometry::write_off(test::cylinder_mesh(0.03, 0.18, 128, 60), dir.file("meshes/can.off"));
  }
  double torsion(const std::string& object_keys) {
    const pool::Pool p = pool::load_pool(dir.write("pool.yaml", pool_text(object_keys)), test::gripper2f());
    return p.grasps.at(0).contacts.at(0).torsion;
  }
  void expect_rejected(const std::string& object_keys, const std::string& line_needle, const std::string& needle) {
    const std::string text = pool_text(object_keys);
    const std::string path = dir.write("bad.yaml", text);
    try {
      pool::load_pool(path, test::gripper2f());
      ADD_FAILURE() << "accepted:\n" << text;
    } catch (const io::InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), test::line_of(text, line_needle)) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }
  test::TempDir dir;
};

}  // namespace

TEST_F(MeshPool, SphereMeshGivesTheTorsionOfItsRadii) {
  const double given = torsion("          object_radii: [0.02, 0.02]\n");
  // The mesh path is relative to the pool file; the point is in the mesh's coordinates.
  const double fitted = torsion("          object_mesh: meshes/ball.off\n          object_point: [0.0, 0.0, 0.02]\n");
  EXPECT_NEAR(fitted, given, 3e-3 * given);
  const double elsewhere = torsion("          object_mesh: meshes/ball.off\n          object_point: [0.0116, -0.0116, 0.0116]\n"
                                   "          object_patch_radius: 0.003\n");
  EXPECT_NEAR(elsewhere, given, 3e-3 * given);
  // An absolute path works as well; the stored input carries the fitted radii.
  const std::string abs = dir.file("meshes/ball.off");
  const pool::Pool p = pool::load_pool(
      dir.write("abs.yaml", pool_text("          object_mesh: " + abs + "\n          object_point: [0.0, 0.02, 0.0]\n")),
      test::gripper2f());
  const auto& in = p.grasps[0].contacts[0].soft_model;
  ASSERT_TRUE(in.has_value());
  EXPECT_NEAR(in->object_radii[0], 0.02, 0.02 * 0.01);
  EXPECT_NEAR(in->object_radii[1], 0.02, 0.02 * 0.01);
}

TEST_F(MeshPool, FingerDirectionSetsTheAngle) {
  // Finger cylinder (radius 0.01 along its first direction) across the can
  // (radius 0.03 around, flat along z): finger_direction along the can's axis
  // is a right angle to the can's first direction d1, which runs around it.
  const std::string can = "          object_mesh: meshes/can.off\n          object_point: [0.03, 0.0, 0.09]\n";
  const double crossed = torsion("          object_radii: [0.03, .inf]\n          angle: " +
                                 std::to_string(std::numbers::pi / 2) + "\n");
  EXPECT_NEAR(torsion(can + "          finger_direction: [0.0, 0.0, 1.0]\n"), crossed, 3e-3 * crossed);
  EXPECT_NEAR(torsion(can + "          angle: " + std::to_string(std::numbers::pi / 2) + "\n"), crossed, 3e-3 * crossed);
  const double oblique = torsion("          object_radii: [0.03, .inf]\n          angle: " +
                                 std::to_string(std::numbers::pi / 4) + "\n");
  EXPECT_NEAR(torsion(can + "          finger_direction: [0.0, 1.0, 1.0]\n"), oblique, 3e-3 * oblique);
  // Parallel cylinders touch along a line: no torsion model. The fit's axial
  // k2 (a few 1e-3 1/m either side of zero) must count as flat for that.
  expect_rejected(can + "          angle: 0.0\n", "model: winkler", "line contact");
}

TEST_F(MeshPool, BadMeshKeysAreReportedWithTheirLine) {
  const std::string ball = "          object_mesh: meshes/ball.off\n          object_point: [0.0, 0.0, 0.02]\n";
  expect_rejected("          object_mesh: meshes/none.off\n          object_point: [0.0, 0.0, 0.02]\n", "object_mesh:",
                  "none.off: cannot read mesh: no such file");
  expect_rejected(ball + "          object_radii: [0.02, 0.02]\n", "object_mesh:", "not both");
  expect_rejected("          object_mesh: meshes/ball.off\n", "model: winkler", "missing required key 'object_point'");
  expect_rejected("          object_mesh: meshes/ball.off\n          object_point: [0.0, 0.0, 0.05]\n", "object_point:",
                  "off_surface");
  expect_rejected(ball + "          object_patch_vertices: 3\n", "object_patch_vertices:", "at least 6");
  expect_rejected(ball + "          object_patch_radius: 0.003\n          object_patch_vertices: 30\n",
                  "object_patch_vertices:", "not both");
  expect_rejected(ball + "          object_patch_radius: -0.003\n", "object_patch_radius:", "must be positive");
  expect_rejected(ball + "          angle: 0.1\n          finger_direction: [1.0, 0.0, 0.0]\n", "finger_direction:", "not both");
  expect_rejected(ball + "          finger_direction: [0.0, 0.0, 1.0]\n", "finger_direction:", "surface normal");
  expect_rejected("          object_radii: [0.02, 0.02]\n          object_point: [0.0, 0.0, 0.02]\n", "object_point:",
                  "needs 'object_mesh'");
  expect_rejected("", "model: winkler", "'object_radii' (the object's principal radii) or 'object_mesh'");
}
