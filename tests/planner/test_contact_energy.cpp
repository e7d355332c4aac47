// The contact-distance quality (thesis (4.5)-(4.6)) on a hand-computed case,
// and the mesh queries behind it against FCL.
#include <gtest/gtest.h>

#include "lib/geometry/collision.hpp"
#include "lib/geometry/contact_patch.hpp"
#include "lib/geometry/mesh.hpp"
#include "lib/geometry/primitives.hpp"
#include "lib/planner/random.hpp"
#include "lib/planner/contact_energy.hpp"
#include "lib/geometry/mesh_query.hpp"
#include "tests/support/fixtures.hpp"

using namespace eigenhand;

TEST(ContactEnergy, HandComputedCase) {
  // A cube of side 0.02 m centred at the origin.
  const geometry::MeshQuery cube(geometry::box_mesh(Eigen::Vector3d::Constant(0.02)));
  // Contact A, 0.01 m above the top face, its normal 60 degrees off the
  // direction to the face: o = (0, 0, -0.01), n.o/|o| = cos 60 = 0.5, so
  // Delta = 0.01/0.05 + (1 - 0.5) = 0.7.
  const Eigen::Vector3d pa(0, 0, 0.02), na(std::sin(M_PI / 3), 0, -std::cos(M_PI / 3));
  // Contact B beside the vertical edge x = y = 0.01: the nearest point is on
  // the edge, o = (-0.003, -0.004, 0), |o| = 0.005, n = -x gives n.o/|o| = 0.6,
  // so Delta = 0.005/0.05 + (1 - 0.6) = 0.5.
  const Eigen::Vector3d pb(0.013, 0.014, 0.0), nb(-1, 0, 0);
  const planner::ContactQuality q = planner::contact_quality({pa, pb}, {na, nb}, cube);
  ASSERT_EQ(q.deltas.size(), 2u);
  EXPECT_NEAR(q.distances[0], 0.01, 1e-15);
  EXPECT_NEAR(q.distances[1], 0.005, 1e-15);
  EXPECT_NEAR(q.deltas[0], 0.7, 1e-12);
  EXPECT_NEAR(q.deltas[1], 0.5, 1e-12);
  EXPECT_NEAR(q.q, (1 - 0.7) + (1 - 0.5), 1e-12);
  // gamma scales only the distance term.
  EXPECT_NEAR(planner::contact_quality({pa}, {na}, cube, 0.01).deltas[0], 1.0 + 0.5, 1e-12);
  // A contact on the surface facing it: Delta = 0 (no direction to judge).
  EXPECT_EQ(planner::contact_delta(Eigen::Vector3d::Zero(), nb), 0.0);
  // Facing away doubles the angular term's worst case: n = -o/|o| gives 2.
  EXPECT_NEAR(planner::contact_delta(Eigen::Vector3d(0, 0, -0.01), Eigen::Vector3d(0, 0, 1)), 0.2 + 2.0, 1e-12);
}

TEST(MeshQuery, NearestAgreesWithFcl) {
  const geometry::Mesh mug = geometry::load_mesh(test::data("pools/objects/mug.obj"));
  const geometry::MeshQuery q(mug);
  const geometry::CollisionMesh fcl(mug);
  planner::Random rng(7);
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3d p(rng.uniform(-0.1, 0.1), rng.uniform(-0.08, 0.08), rng.uniform(-0.08, 0.08));
    Eigen::Vector3d near;
    int t = -1;
    const double d = q.nearest(p, &near, &t);
    const double ref = geometry::point_distance(fcl, Eigen::Isometry3d::Identity(), p);
    EXPECT_NEAR(d, ref, 2e-9) << i;  // point_distance probes with a 1e-9 m triangle
    EXPECT_NEAR((near - p).norm(), d, 1e-15);
    ASSERT_GE(t, 0);
    const Eigen::Vector3d on = geometry::closest_point_on_triangle(
        p, mug.vertices.row(mug.triangles(t, 0)).transpose(), mug.vertices.row(mug.triangles(t, 1)).transpose(),
        mug.vertices.row(mug.triangles(t, 2)).transpose());
    EXPECT_NEAR((on - p).norm(), d, 1e-15);
  }
}

TEST(MeshQuery, HintsDoNotChangeTheAnswer) {
  const geometry::Mesh glass = geometry::load_mesh(test::data("pools/objects/glass.obj"));
  const geometry::MeshQuery q(glass);
  planner::Random rng(8);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 300; ++i) points.emplace_back(rng.uniform(-0.08, 0.08), rng.uniform(-0.08, 0.08), rng.uniform(-0.1, 0.1));
  // On the glass' axis every rim triangle ties: the lowest index wins.
  points.emplace_back(0, 0, 0.2);
  points.emplace_back(0, 0, 0);
  for (const Eigen::Vector3d& p : points) {
    Eigen::Vector3d a, b;
    int ta = -1, tb = -1;
    const double da = q.nearest(p, &a, &ta);
    for (const int hint : {0, 17, q.triangle_count() - 1, static_cast<int>(rng.uniform(0, q.triangle_count())), ta}) {
      const double db = q.nearest(p, &b, &tb, hint);
      EXPECT_EQ(da, db);
      EXPECT_EQ(ta, tb);
      EXPECT_EQ(a, b);
    }
  }
}

TEST(MeshQuery, InsideByWindingNumber) {
  const geometry::MeshQuery sphere(geometry::load_mesh(test::data("pools/objects/sphere.obj")));  // r = 0.04
  EXPECT_TRUE(sphere.inside(Eigen::Vector3d(0, 0, 0)));
  EXPECT_TRUE(sphere.inside(Eigen::Vector3d(0.02, -0.015, 0.01)));
  EXPECT_FALSE(sphere.inside(Eigen::Vector3d(0.05, 0, 0)));
  EXPECT_FALSE(sphere.inside(Eigen::Vector3d(-0.03, 0.03, 0.03)));  // 0.052 from the centre
  // The mug: inside its 4 mm wall, not in the cup's hollow or far away.
  // The body (outer radius 0.04) starts at the box's -x side; the handle is on +x.
  const geometry::MeshQuery mug(geometry::load_mesh(test::data("pools/objects/mug.obj")));
  const double x0 = mug.lower().x();
  EXPECT_NEAR(x0, -0.055, 1e-6);
  EXPECT_TRUE(mug.inside(Eigen::Vector3d(x0 + 0.002, 0, 0)));   // in the wall
  EXPECT_FALSE(mug.inside(Eigen::Vector3d(x0 + 0.04, 0, 0)));   // on the axis, in the hollow
  EXPECT_FALSE(mug.inside(Eigen::Vector3d(x0 - 0.005, 0, 0)));  // beside it
  EXPECT_TRUE(mug.inside(Eigen::Vector3d(x0 + 0.04, 0, -0.044)));  // in the 8 mm base
  // Two overlapping cubes (one file, two shells): the overlap is inside,
  // where a crossing parity would say outside.
  geometry::Mesh two;
  const geometry::Mesh cube = geometry::box_mesh(Eigen::Vector3d::Constant(0.02));
  Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
  geometry::append_mesh(two, cube, shift);
  shift.translation() = Eigen::Vector3d(0.01, 0, 0);
  geometry::append_mesh(two, cube, shift);
  const geometry::MeshQuery both(two);
  EXPECT_TRUE(both.inside(Eigen::Vector3d(0.005, 0.001, 0.002)));  // in both
  EXPECT_TRUE(both.inside(Eigen::Vector3d(-0.007, 0, 0)));         // in the first only
  EXPECT_TRUE(both.inside(Eigen::Vector3d(0.017, 0, 0)));          // in the second only
  EXPECT_FALSE(both.inside(Eigen::Vector3d(0.025, 0, 0)));
}
