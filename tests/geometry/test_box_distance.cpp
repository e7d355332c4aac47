// The box-link distance (geometry/box_triangle_distance.hpp,
// MeshQuery::nearest_to_box, the box path of geometry::proximity) against
// hand-derived cases and against FCL's mesh-mesh distance
// (geometry::proximity_fcl) on seeded random boxes around the shipped objects.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lib/geometry/box_triangle_distance.hpp"
#include "lib/geometry/collision.hpp"
#include "lib/geometry/contact_patch.hpp"
#include "lib/geometry/mesh.hpp"
#include "lib/geometry/primitives.hpp"
#include "tests/support/fixtures.hpp"

namespace eigenhand::geometry {
namespace {

OrientedBox unit_box() {
  OrientedBox b;
  b.half << 1, 1, 1;
  return b;
}

TEST(BoxTriangleDistance, TriangleAboveAFace) {
  // A triangle in the plane z = 3 over the box [-1, 1]^3: distance 2, the
  // nearest points straight below one another.
  const BoxTriangleDistance d = box_triangle_distance(unit_box(), {-5, -5, 3}, {5, -5, 3}, {0, 5, 3});
  ASSERT_FALSE(d.overlapping);
  EXPECT_NEAR(d.distance, 2.0, 1e-15);
  EXPECT_NEAR(d.on_box.z(), 1.0, 1e-15);
  EXPECT_NEAR(d.on_triangle.z(), 3.0, 1e-15);
  EXPECT_NEAR((d.on_triangle - d.on_box).head<2>().norm(), 0.0, 1e-15);
}

TEST(BoxTriangleDistance, SmallTiltedTriangleBeyondOneFace) {
  // All corners beyond the -y face: the distance is the least corner's
  // height over it, 1.2 - 1, at the corner (0.5, -1.2, -0.3).
  const BoxTriangleDistance d = box_triangle_distance(unit_box(), {0.1, -1.5, 0.2}, {0.5, -1.2, -0.3}, {-0.4, -2, 0.6});
  ASSERT_FALSE(d.overlapping);
  EXPECT_NEAR(d.distance, 0.2, 1e-15);
  EXPECT_LT((d.on_box - Eigen::Vector3d(0.5, -1, -0.3)).norm(), 1e-15);
  EXPECT_LT((d.on_triangle - Eigen::Vector3d(0.5, -1.2, -0.3)).norm(), 1e-15);
  // Corners beyond -y and beyond +x (the general path): the nearest box
  // point is on the edge x = 1, y = -1, nearer than any corner.
  const BoxTriangleDistance e = box_triangle_distance(unit_box(), {0.9, -1.1, 0.0}, {1.3, -0.9, 0.0}, {1.0, -2, 0.5});
  ASSERT_FALSE(e.overlapping);
  // |(0.1, 0.1) x (0.4, 0.2)| / |(0.4, 0.2)|: the edge's distance from the line in z = 0.
  EXPECT_NEAR(e.distance, 0.02 / std::sqrt(0.2), 1e-14);
  EXPECT_LT((e.on_box - Eigen::Vector3d(1, -1, 0)).norm(), 1e-14);
}

TEST(BoxTriangleDistance, TrianglesBeyondOneEdgeAndBeyondOneCorner) {
  // Every corner beyond x = 1 and y = 1 with |z| <= 1 (the region of the
  // edge along z): the distance is that of (1, 1) from the triangle's
  // projection on z = 0, nearest on its edge x + y = 2.7, at its middle:
  // 0.7 / sqrt 2, at (1.35, 1.35, 0.25) on the triangle (the middle of its
  // first edge) and (1, 1, 0.25) on the box.
  const BoxTriangleDistance d = box_triangle_distance(unit_box(), {1.5, 1.2, 0}, {1.2, 1.5, 0.5}, {2, 2, -0.5});
  ASSERT_FALSE(d.overlapping);
  EXPECT_NEAR(d.distance, 0.7 / std::sqrt(2.0), 1e-15);
  EXPECT_LT((d.on_triangle - Eigen::Vector3d(1.35, 1.35, 0.25)).norm(), 1e-15);
  EXPECT_LT((d.on_box - Eigen::Vector3d(1, 1, 0.25)).norm(), 1e-15);
  // Beyond x = -1 and z = 1, the triangle's projection an edge-on segment
  // (it lies in the plane y = 0.3): nearest at its corner (-1.2, 0.3, 1.1).
  const BoxTriangleDistance f = box_triangle_distance(unit_box(), {-1.2, 0.3, 1.1}, {-1.5, 0.3, 1.1}, {-1.4, 0.3, 1.9});
  ASSERT_FALSE(f.overlapping);
  EXPECT_NEAR(f.distance, std::hypot(0.2, 0.1), 1e-15);
  EXPECT_LT((f.on_box - Eigen::Vector3d(-1, 0.3, 1)).norm(), 1e-15);
  // Every corner beyond the corner (1, 1, 1): the distance is that corner's
  // from the plane x + y + z = 5, 2 / sqrt 3, met at the triangle's centroid.
  const BoxTriangleDistance c = box_triangle_distance(unit_box(), {2, 1.5, 1.5}, {1.5, 2, 1.5}, {1.5, 1.5, 2});
  ASSERT_FALSE(c.overlapping);
  EXPECT_NEAR(c.distance, 2 / std::sqrt(3.0), 1e-15);
  EXPECT_LT((c.on_triangle - Eigen::Vector3d::Constant(5.0 / 3)).norm(), 1e-15);
  EXPECT_LT((c.on_box - Eigen::Vector3d::Ones()).norm(), 1e-15);
}

TEST(BoxTriangleDistance, TrianglesBeyondOneFacePlaneAcrossRegions) {
  // Corners in different outer regions, all beyond the plane z = 1 (the
  // face-only path). Rising from (0.5, 0.5, 1.5), over the face: its
  // nearest point is that corner, 0.5 above the face.
  const BoxTriangleDistance d = box_triangle_distance(unit_box(), {0.5, 0.5, 1.5}, {3, 0, 2}, {0, 3, 2.5});
  ASSERT_FALSE(d.overlapping);
  EXPECT_NEAR(d.distance, 0.5, 1e-15);
  EXPECT_LT((d.on_box - Eigen::Vector3d(0.5, 0.5, 1)).norm(), 1e-15);
  EXPECT_LT((d.on_triangle - Eigen::Vector3d(0.5, 0.5, 1.5)).norm(), 1e-15);
  // An edge at x = 1.5, z = 2 over the box's edge x = 1, z = 1, the third
  // corner over the face at z = 5: the edges are nearest, sqrt(0.5^2 + 1^2)
  // apart (the face under the triangle's part with x < 1 is 2.5 below it).
  const BoxTriangleDistance e = box_triangle_distance(unit_box(), {1.5, -5, 2}, {1.5, 5, 2}, {0.5, 0, 5});
  ASSERT_FALSE(e.overlapping);
  EXPECT_NEAR(e.distance, std::sqrt(1.25), 1e-15);
  EXPECT_NEAR((e.on_triangle - e.on_box).norm(), e.distance, 1e-15);
  EXPECT_NEAR(e.on_box.x(), 1.0, 1e-15);
  EXPECT_NEAR(e.on_box.z(), 1.0, 1e-15);
  // The same below the -y face of a rotated, shifted box.
  OrientedBox r = unit_box();
  r.axes = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  r.centre << 0.3, -0.2, 0.9;
  auto world = [&](double x, double y, double z) { return Eigen::Vector3d(r.centre + r.axes * Eigen::Vector3d(x, y, z)); };
  const BoxTriangleDistance f = box_triangle_distance(r, world(0.5, -1.5, 0.5), world(3, -2, 0), world(0, -2.5, 3));
  ASSERT_FALSE(f.overlapping);
  EXPECT_NEAR(f.distance, 0.5, 1e-14);
  EXPECT_LT((f.on_box - world(0.5, -1, 0.5)).norm(), 1e-14);
}

TEST(BoxTriangleDistance, EdgeAgainstEdge) {
  // The box edge along x at y = z = 1 and a triangle edge along (0, 1, -1)
  // (perpendicular to it) passing at distance g along (0, 1, 1)/sqrt 2, the
  // triangle leaning away from the box along x as well: the nearest points
  // are interior to both edges, (0, 1, 1) and (0, 1, 1) + g (0, 1, 1)/sqrt 2.
  const double g = 0.3;
  const Eigen::Vector3d u = Eigen::Vector3d(0, 1, 1).normalized(), w = Eigen::Vector3d(0, 1, -1).normalized();
  const Eigen::Vector3d m = Eigen::Vector3d(0, 1, 1) + g * u;
  const Eigen::Vector3d a = m + 2 * w, b = m - 2 * w, c = m + 3 * u + Eigen::Vector3d(0.5, 0, 0);
  const BoxTriangleDistance d = box_triangle_distance(unit_box(), a, b, c);
  ASSERT_FALSE(d.overlapping);
  EXPECT_NEAR(d.distance, g, 1e-14);
  EXPECT_LT((d.on_box - Eigen::Vector3d(0, 1, 1)).norm(), 1e-14);
  EXPECT_LT((d.on_triangle - m).norm(), 1e-14);
  // A search whose best so far is nearer learns only that this triangle is
  // farther (a lower bound above its bound, at most the distance); one
  // whose best is farther gets the exact answer.
  const BoxTriangleDistance far = box_triangle_distance(unit_box(), a, b, c, 0.2);
  EXPECT_TRUE(far.beyond);
  EXPECT_GT(far.distance, 0.2);
  EXPECT_LE(far.distance, g + 1e-14);
  const BoxTriangleDistance exact = box_triangle_distance(unit_box(), a, b, c, 0.5);
  EXPECT_FALSE(exact.beyond);
  EXPECT_EQ(exact.distance, d.distance);
}

TEST(BoxTriangleDistance, CornerAgainstAFaceOfARotatedBox) {
  // The box turned so that its corner (1, 1, 1) points up z: that corner is
  // sqrt 3 above the centre; a triangle in z = 2 is 2 - sqrt 3 away.
  OrientedBox b = unit_box();
  b.axes = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d(1, 1, 1).normalized(), Eigen::Vector3d::UnitZ())
               .toRotationMatrix();
  b.centre << 0.1, -0.2, 0.0;
  const BoxTriangleDistance d = box_triangle_distance(b, {-4, -4, 2}, {4, -4, 2}, {0, 4, 2});
  ASSERT_FALSE(d.overlapping);
  EXPECT_NEAR(d.distance, 2 - std::sqrt(3.0), 1e-14);
  EXPECT_LT((d.on_box - (b.centre + Eigen::Vector3d(0, 0, std::sqrt(3.0)))).norm(), 1e-14);
  // Through the box: overlapping.
  EXPECT_TRUE(box_triangle_distance(b, {-4, -4, 0.5}, {4, -4, 0.5}, {0, 4, 0.5}).overlapping);
}

TEST(BoxTriangleDistance, SegmentsParallelAndDegenerate) {
  double s = -1, t = -1;
  // Parallel, overlapping in extent, 0.5 apart.
  EXPECT_NEAR(segment_segment_closest({0, 0, 0}, {2, 0, 0}, {1, 0.5, 0}, {3, 0.5, 0}, &s, &t), 0.25, 1e-15);
  // A point against a segment, and two points.
  EXPECT_NEAR(segment_segment_closest({1, 1, 0}, {1, 1, 0}, {0, 0, 0}, {2, 0, 0}, &s, &t), 1.0, 1e-15);
  EXPECT_NEAR(t, 0.5, 1e-15);
  EXPECT_NEAR(segment_segment_closest({0, 0, 0}, {0, 0, 0}, {0, 3, 4}, {0, 3, 4}, &s, &t), 25.0, 1e-12);
  // Skew: x axis against the line z = 1 along y, crossing above x = 0.4.
  EXPECT_NEAR(segment_segment_closest({0, 0, 0}, {1, 0, 0}, {0.4, -1, 1}, {0.4, 1, 1}, &s, &t), 1.0, 1e-15);
  EXPECT_NEAR(s, 0.4, 1e-15);
  EXPECT_NEAR(t, 0.5, 1e-15);
}

Eigen::Isometry3d random_pose(std::mt19937_64& rng, double spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = q.normalized().toRotationMatrix();
  t.translation() << spread * u(rng), spread * u(rng), spread * u(rng);
  return t;
}

double distance_to_triangle(const Mesh& m, int t, const Eigen::Vector3d& p) {
  const Eigen::Vector3d a = m.vertices.row(m.triangles(t, 0)).transpose(), b = m.vertices.row(m.triangles(t, 1)).transpose(),
                        c = m.vertices.row(m.triangles(t, 2)).transpose();
  return (closest_point_on_triangle(p, a, b, c) - p).norm();
}

TEST(BoxProximity, AgreesWithFclAroundTheShippedObjects) {
  // Boxes the size of finger links in random poses near each object (the
  // mug's handle and the airplane's overlapping shells: non-convex solids),
  // in a rotated, shifted object frame: the distance to 1e-9 m (FCL's and
  // ours are both exact), the nearest points on the two bodies and that far
  // apart, the same collision verdict.
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const char* name : {"pools/objects/glass.obj", "pools/objects/mug.obj", "pools/objects/phone.obj",
                           "pools/objects/airplane.obj", "pools/objects/sphere.obj"}) {
    const Mesh object = load_mesh(test::data(name));
    const CollisionMesh body(object);
    ASSERT_NE(body.query(), nullptr);
    const Eigen::Vector3d centre = 0.5 * (body.lower() + body.upper());
    const Eigen::Isometry3d object_pose = random_pose(rng, 0.2);
    int apart = 0, touching = 0;
    for (int i = 0; i < 400; ++i) {
      const Eigen::Vector3d size(0.005 + 0.025 * u(rng), 0.01 + 0.04 * u(rng), 0.005 + 0.025 * u(rng));
      const CollisionMesh link(box_mesh(size));
      ASSERT_NE(link.box(), nullptr);
      Eigen::Isometry3d local = random_pose(rng, 0.08);
      local.translation() += centre;
      const Eigen::Isometry3d link_pose = object_pose * local;
      const Proximity ours = proximity(link, link_pose, body, object_pose);
      const Proximity ref = proximity_fcl(link, link_pose, body, object_pose);
      ASSERT_EQ(ours.colliding, ref.colliding) << name << " " << i;
      if (ours.colliding) {
        ++touching;
        continue;
      }
      ++apart;
      EXPECT_NEAR(ours.distance, ref.distance, 1e-9) << name << " " << i;
      EXPECT_NEAR((ours.point_b - ours.point_a).norm(), ours.distance, 1e-9) << name << " " << i;
      // point_a on the box's surface, point_b on its triangle.
      const Eigen::Vector3d in_box = (link_pose.inverse() * ours.point_a).cwiseAbs().cwiseQuotient(0.5 * size);
      EXPECT_NEAR(in_box.maxCoeff(), 1.0, 1e-9) << name << " " << i;
      ASSERT_GE(ours.triangle_b, 0);
      EXPECT_LT(distance_to_triangle(object, ours.triangle_b, object_pose.inverse() * ours.point_b), 1e-9)
          << name << " " << i;
      // Swapped arguments: the same answer with the sides swapped.
      const Proximity swapped = proximity(body, object_pose, link, link_pose);
      EXPECT_EQ(swapped.distance, ours.distance);
      EXPECT_EQ(swapped.point_a, ours.point_b);
      EXPECT_EQ(swapped.triangle_a, ours.triangle_b);
    }
    EXPECT_GT(apart, 100) << name;
    EXPECT_GT(touching, 20) << name;
  }
}

// The hint (a triangle to measure first) changes only the order of the
// search, never its answer, bit for bit: on random boxes around the mug and
// on boxes whose face lies parallel to a face of the box mesh (one distance
// tied across both triangles of that face and its neighbours' edges), from
// every triangle as hint, and from the answer's own.
TEST(BoxProximity, TheHintNeverChangesTheAnswer) {
  auto same = [](const Proximity& a, const Proximity& b) {
    return a.colliding == b.colliding && a.distance == b.distance && a.point_a == b.point_a &&
           a.point_b == b.point_b && a.triangle_b == b.triangle_b;
  };
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  {
    const CollisionMesh body(load_mesh(test::data("pools/objects/mug.obj")));
    const Eigen::Vector3d centre = 0.5 * (body.lower() + body.upper());
    const int triangles = body.query()->triangle_count();
    for (int i = 0; i < 100; ++i) {
      const CollisionMesh link(box_mesh({0.02, 0.04, 0.02}));
      Eigen::Isometry3d pose = random_pose(rng, 0.08);
      pose.translation() += centre;
      const Proximity ref = proximity(link, pose, body, Eigen::Isometry3d::Identity());
      for (const int hint : {ref.triangle_b, 0, triangles - 1, static_cast<int>(u(rng) * triangles), triangles, -7})
        EXPECT_TRUE(same(proximity(link, pose, body, Eigen::Isometry3d::Identity(), hint), ref)) << i << " " << hint;
    }
  }
  // Ties: a 2 cm cube's +x face 1 mm beyond a 10 cm cube's +x face, shifted
  // so that it covers parts of both triangles of that face. The answer is
  // the lowest-numbered triangle at the least distance, whatever the hint.
  const Mesh big = box_mesh({0.1, 0.1, 0.1});
  const CollisionMesh body(big);
  const CollisionMesh link(box_mesh({0.02, 0.02, 0.02}));
  for (const Eigen::Vector3d& at : {Eigen::Vector3d(0.061, 0.0, 0.0), Eigen::Vector3d(0.061, 0.03, -0.02),
                                    Eigen::Vector3d(0.061, 0.045, 0.045)}) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = at;
    const Proximity ref = proximity(link, pose, body, Eigen::Isometry3d::Identity(), 0);
    ASSERT_FALSE(ref.colliding);
    EXPECT_NEAR(ref.distance, 0.001, 1e-15);
    for (int hint = -1; hint < static_cast<int>(big.triangles.rows()); ++hint)
      EXPECT_TRUE(same(proximity(link, pose, body, Eigen::Isometry3d::Identity(), hint), ref))
          << at.transpose() << " hint " << hint << ": triangle " << ref.triangle_b;
  }
}

TEST(BoxProximity, OnlyBoxesTakeTheBoxPath) {
  EXPECT_NE(CollisionMesh(box_mesh({0.01, 0.02, 0.03})).box(), nullptr);
  EXPECT_EQ(CollisionMesh(cylinder_mesh(0.01, 0.02, 16)).box(), nullptr);
  EXPECT_EQ(CollisionMesh().query(), nullptr);
}

}  // namespace
}  // namespace eigenhand::geometry
