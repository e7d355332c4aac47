// Soft contacts whose object radii come from a mesh, fitted as a step after
// reading the pool (lib/contact/mesh_soft_contacts.hpp): reading opens no
// mesh; the step gives the torsion of the fit and the soft-finger model
// composed by hand, and the radii of the surface's closed form; each mesh is
// loaded once, and a mesh given in memory is used instead of a file.
//
// Tolerance of the closed-form checks: a quadric fitted over a patch of
// radius rho misses a surface's quartic terms; on a sphere of radius R it
// gives the curvature (1/R) (1 + (rho/R)^2 / 4) (lib/geometry/curvature.hpp),
// which the sphere's expected radii include; 1.5 % is left for the rest of
// the fit (0.4 % with the default 40 vertices on a sphere, tests/geometry/
// test_curvature.cpp) and for the ellipsoid's faster-changing curvature.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "lib/contact/mesh_soft_contacts.hpp"
#include "lib/geometry/curvature.hpp"
#include "lib/geometry/mesh.hpp"
#include "lib/io/input_error.hpp"
#include "lib/pool/pool.hpp"
#include "tests/geometry/synthetic_meshes.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/one_contact_pool.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

namespace {

// The shipped soft-model pool (grasps with given radii, with mesh-fitted
// ones, with torsion given), copied into `dir` next to which meshes/ball.off
// is or is not written.
std::string copy_soft_models_pool(const test::TempDir& dir) {
  std::ifstream in(EIGENHAND_DATA_DIR "/tests/fuzz/seeds/pool/soft-models.yaml");
  std::stringstream text;
  text << in.rdbuf();
  return dir.write("soft-models.yaml", text.str());
}

// What the pool asks for, composed by hand: the fit, its radii and angle,
// the soft-finger model's torsion; *patch_radius the fit's patch radius.
double torsion_by_hand(const geometry::Mesh& mesh, const contact::ObjectMeshFit& fit, contact::SoftFingerInput in,
                       double* patch_radius) {
  const geometry::CurvatureResult r = geometry::principal_curvatures(mesh, fit.point, fit.settings);
  *patch_radius = r.patch_radius;
  EXPECT_TRUE(r.ok()) << r.message;
  in.object_radii = geometry::principal_radii(r);
  if (fit.finger_direction) in.angle = geometry::angle_to_first_direction(r, *fit.finger_direction);
  const contact::SoftFingerResult s = contact::soft_finger_model(in);
  EXPECT_TRUE(s.ok()) << s.message;
  return s.torsion;
}

TEST(MeshSoftContacts, ReadingOpensNoMesh) {
  test::TempDir dir;
  const std::string path = copy_soft_models_pool(dir);  // no meshes/ball.off beside it
  const pool::Pool p = pool::read_pool(path, test::gripper2f());
  ASSERT_EQ(p.grasps.size(), 2u);
  const auto& mesh_grasp = p.grasps[1].contacts;
  ASSERT_EQ(mesh_grasp.size(), 3u);
  for (const std::size_t i : {0u, 2u}) {
    ASSERT_TRUE(mesh_grasp[i].object_mesh) << i;
    EXPECT_EQ(mesh_grasp[i].object_mesh->mesh, (dir.path() / "meshes/ball.off").string());
    EXPECT_EQ(mesh_grasp[i].torsion, 0.0);  // not derived yet
  }
  const contact::ObjectMeshFit& first = *mesh_grasp[0].object_mesh;
  EXPECT_EQ(first.point, Eigen::Vector3d(0.02, 0.0, 0.0));
  EXPECT_EQ(first.settings.vertex_count, 30);
  ASSERT_TRUE(first.finger_direction);
  EXPECT_EQ(*first.finger_direction, Eigen::Vector3d(0.0, 0.0, 1.0));
  EXPECT_EQ(mesh_grasp[2].object_mesh->settings.radius, 0.01);
  EXPECT_FALSE(mesh_grasp[2].object_mesh->finger_direction);
  // Contacts given radii or a torsion are complete after reading.
  EXPECT_FALSE(p.grasps[0].contacts[0].object_mesh);
  EXPECT_GT(p.grasps[0].contacts[0].torsion, 0.0);
  EXPECT_EQ(mesh_grasp[1].torsion, 0.002);
  // The step is what opens the mesh: missing, it is an error at object_mesh's line.
  try {
    pool::load_pool(path, test::gripper2f());
    ADD_FAILURE() << "loaded without its mesh";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.line(), first.mesh_at.line);
    EXPECT_NE(std::string(e.what()).find("cannot read mesh"), std::string::npos) << e.what();
  }
}

TEST(MeshSoftContacts, StepGivesTheFitAndTheModelComposedByHand) {
  test::TempDir dir;
  const std::string path = copy_soft_models_pool(dir);
  std::filesystem::create_directories(dir.path() / "meshes");
  const geometry::Mesh ball = test::ellipsoid_mesh(0.02, 0.02, 0.02, 5);
  geometry::write_off(ball, dir.file("meshes/ball.off"));
  const geometry::Mesh read_back = geometry::load_mesh(dir.file("meshes/ball.off"));
  const pool::Pool before = pool::read_pool(path, test::gripper2f());
  const pool::Pool after = pool::load_pool(path, test::gripper2f());
  ASSERT_EQ(after.grasps.size(), before.grasps.size());
  int fitted = 0;
  for (std::size_t g = 0; g < after.grasps.size(); ++g)
    for (std::size_t c = 0; c < after.grasps[g].contacts.size(); ++c) {
      const pool::Contact& b = before.grasps[g].contacts[c];
      const pool::Contact& a = after.grasps[g].contacts[c];
      if (!b.object_mesh) {  // untouched by the step
        EXPECT_EQ(a.torsion, b.torsion);
        continue;
      }
      ++fitted;
      ASSERT_TRUE(a.soft_model);
      double rho = 0;
      EXPECT_EQ(a.torsion, torsion_by_hand(read_back, *b.object_mesh, *b.soft_model, &rho));
      // A sphere of 20 mm: both radii 20 mm, less the quadric's bias over the patch.
      const double expected = 0.02 / (1 + (rho / 0.02) * (rho / 0.02) / 4);
      EXPECT_NEAR(a.soft_model->object_radii[0], expected, expected * 0.015) << "patch radius " << rho;
      EXPECT_NEAR(a.soft_model->object_radii[1], expected, expected * 0.015) << "patch radius " << rho;
      EXPECT_GT(a.torsion, 0.0);
    }
  EXPECT_EQ(fitted, 2);
}

TEST(MeshSoftContacts, EachMeshLoadsOnceAndAGivenMeshNeedsNoFile) {
  test::TempDir dir;
  // An ellipsoid of semi-axes 30, 20, 20 mm, touched at the end of its long
  // axis, where both principal radii are b^2/a = c^2/a = 13.33 mm. Two
  // contacts name the same mesh, which is no file: it is given.
  const std::string keys =
      "        model: soft\n"
      "        soft_model:\n"
      "          model: winkler\n"
      "          load: 0.1\n"
      "          finger_radii: [0.01, .inf]\n"
      "          object_mesh: meshes/own.off\n"
      "          object_point: [0.03, 0.0, 0.0]\n"
      "          depth: 0.002\n"
      "          modulus: 1.0e6\n";
  std::string text = test::one_contact_pool(keys);
  text.replace(text.find("      - {link: right_3"), std::string::npos,
               "      - link: right_3\n"
               "        position: [-0.006, 0.02, 0.0]\n"
               "        normal: [-1.0, 0.0, 0.0]\n"
               "        friction: 0.5\n" +
                   keys);
  pool::Pool p = pool::read_pool(dir.write("own.yaml", text), test::gripper2f());
  const geometry::Mesh own = test::ellipsoid_mesh(0.03, 0.02, 0.02, 5);
  contact::ObjectMeshes meshes;
  meshes.add((dir.path() / "meshes/own.off").string(), own);
  pool::resolve_mesh_soft_contacts(p, meshes);
  EXPECT_EQ(meshes.size(), 1u);
  const double r = 0.02 * 0.02 / 0.03;
  for (const pool::Contact& c : p.grasps.at(0).contacts) {
    ASSERT_TRUE(c.object_mesh);
    EXPECT_NEAR(c.soft_model->object_radii[0], r, r * 0.015);
    EXPECT_NEAR(c.soft_model->object_radii[1], r, r * 0.015);
    // The same geometry: e_z differs only by the friction it is proportional to.
    EXPECT_NEAR(c.torsion / c.friction, p.grasps[0].contacts[0].torsion / p.grasps[0].contacts[0].friction,
                1e-12 * c.torsion / c.friction);
  }
  // The given mesh answers as the same mesh read from a file does (OFF goes
  // through assimp, which keeps vertices as floats: 1e-7 relative, seen here
  // at most amplified by the fit).
  std::filesystem::create_directories(dir.path() / "meshes");
  geometry::write_off(own, dir.file("meshes/own.off"));
  const pool::Pool from_file = pool::load_pool(dir.file("own.yaml"), test::gripper2f());
  EXPECT_NEAR(from_file.grasps[0].contacts[0].torsion, p.grasps[0].contacts[0].torsion,
              1e-4 * p.grasps[0].contacts[0].torsion);
}

}  // namespace
