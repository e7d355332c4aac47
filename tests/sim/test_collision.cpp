// FCL-backed distance queries and tessellated shapes against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lib/geometry/collision.hpp"
#include "lib/geometry/contact_patch.hpp"
#include "lib/geometry/primitives.hpp"

namespace eigenhand::geometry {
namespace {

double volume(const Mesh& m) {  // divergence theorem; > 0 for outward winding
  double v = 0;
  for (int t = 0; t < m.triangle_count(); ++t)
    v += Eigen::Vector3d(m.vertices.row(m.triangles(t, 0)))
             .dot(Eigen::Vector3d(m.vertices.row(m.triangles(t, 1))).cross(Eigen::Vector3d(m.vertices.row(m.triangles(t, 2))))) / 6;
  return v;
}

TEST(Shapes, VolumesMatchTheClosedFormsOfTheInscribedSolids) {
  EXPECT_NEAR(volume(box_mesh({0.01, 0.02, 0.03})), 6e-6, 1e-18);
  const int n = 32;
  // A prism over the inscribed regular n-gon: (n/2) r^2 sin(2 pi/n) h.
  EXPECT_NEAR(volume(cylinder_mesh(0.02, 0.05, n)), 0.5 * n * 0.02 * 0.02 * std::sin(2 * M_PI / n) * 0.05, 1e-15);
  const Mesh s = sphere_mesh(0.03, 2);
  EXPECT_EQ(s.triangle_count(), 320);
  for (int i = 0; i < s.vertex_count(); ++i) EXPECT_NEAR(s.vertices.row(i).norm(), 0.03, 1e-15);
  const double v = volume(s), exact = 4.0 / 3 * M_PI * 0.03 * 0.03 * 0.03;
  EXPECT_LT(v, exact);
  EXPECT_GT(v, 0.95 * exact);
}

TEST(Collision, BoxDistanceAndNearestPointsInTheCommonFrame) {
  const CollisionMesh a(box_mesh({0.02, 0.02, 0.02})), b(box_mesh({0.04, 0.01, 0.02}));
  // Rotate both about z by the same angle: the gap along the rotated x axis stays 0.005.
  Eigen::Isometry3d R = Eigen::Isometry3d::Identity();
  R.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  R.pretranslate(Eigen::Vector3d(0.1, -0.2, 0.3));
  Eigen::Isometry3d ta = R, tb = R;
  tb.translate(Eigen::Vector3d(0.01 + 0.005 + 0.02, 0.0, 0.0));
  const Proximity p = proximity(a, ta, b, tb);
  EXPECT_FALSE(p.colliding);
  EXPECT_NEAR(p.distance, 0.005, 1e-12);
  EXPECT_NEAR((p.point_b - p.point_a).norm(), 0.005, 1e-12);
  // point_a on a's +x face, point_b on b's -x face, in the common frame.
  EXPECT_NEAR((ta.inverse() * p.point_a).x(), 0.01, 1e-12);
  EXPECT_NEAR((tb.inverse() * p.point_b).x(), -0.02, 1e-12);
  EXPECT_FALSE(collides(a, ta, b, tb));
  tb.translate(Eigen::Vector3d(-0.006, 0.0, 0.0));
  EXPECT_TRUE(collides(a, ta, b, tb));
  EXPECT_TRUE(proximity(a, ta, b, tb).colliding);
  EXPECT_TRUE(std::isinf(proximity(CollisionMesh(), ta, b, tb).distance));
}

TEST(Collision, SphereAgainstBoxFaceWithinTheTessellationBound) {
  const double r = 0.03;
  const CollisionMesh s(sphere_mesh(r, 3)), b(box_mesh({0.1, 0.1, 0.01}));
  Eigen::Isometry3d ts = Eigen::Isometry3d::Identity(), tb = Eigen::Isometry3d::Identity();
  ts.translation() << 0.013, -0.007, 0.005 + r + 0.002;  // 2 mm above the box's top face
  const Proximity p = proximity(s, ts, b, tb);
  // The inscribed polyhedron is at most r (1 - cos(edge angle)) inside the sphere.
  EXPECT_GE(p.distance, 0.002 - 1e-12);
  EXPECT_LE(p.distance, 0.002 + r * 0.01);
  EXPECT_NEAR(p.point_b.z(), 0.005, 1e-12);
}


// Our point-triangle query (used by contact_patch) against FCL's mesh
// distance through point_distance(), over random points and triangles, both
// near (within a triangle's size) and far: same distance to 2e-9 m (the
// size of the probe triangle point_distance uses).
TEST(ContactPatch, ClosestPointOnTriangleAgreesWithFcl) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  auto vec = [&] { return Eigen::Vector3d(u(rng), u(rng), u(rng)); };
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d a = vec(), b = vec(), c = vec();
    Eigen::MatrixX3d v(3, 3);
    v << a.transpose(), b.transpose(), c.transpose();
    Eigen::MatrixX3i t(1, 3);
    t << 0, 1, 2;
    const CollisionMesh tri(make_mesh(v, t));
    const Eigen::Vector3d p = (trial % 2 ? 4.0 : 1.0) * vec();
    const Eigen::Vector3d q = closest_point_on_triangle(p, a, b, c);
    const double fcl = point_distance(tri, Eigen::Isometry3d::Identity(), p);
    EXPECT_NEAR((q - p).norm(), fcl, 2e-9) << trial;  // point_distance probes with a 1e-9 m triangle
    // q lies on the triangle: in its plane, with barycentric coordinates in
    // [0, 1] (areas of the sub-triangles over the whole, signed along n).
    const Eigen::Vector3d n = (b - a).cross(c - a);
    EXPECT_NEAR((q - a).dot(n.normalized()), 0.0, 1e-12);
    const double wa = (c - b).cross(q - b).dot(n) / n.squaredNorm();
    const double wb = (a - c).cross(q - c).dot(n) / n.squaredNorm();
    const double wc = (b - a).cross(q - a).dot(n) / n.squaredNorm();
    EXPECT_NEAR(wa + wb + wc, 1.0, 1e-9) << trial;
    for (const double w : {wa, wb, wc}) {
      EXPECT_GE(w, -1e-9) << trial;
      EXPECT_LE(w, 1.0 + 1e-9) << trial;
    }
  }
}

// Contact regions reduce to the corners that shape them: a box face resting
// on a larger box face keeps the four corners of the smaller face; a box
// lying on a cylinder's side keeps the two ends of the contact segment.
TEST(ContactPatch, FaceOnFaceKeepsFourCornersAndLineContactTwoEnds) {
  const CollisionMesh small(box_mesh({0.02, 0.04, 0.01}));
  const CollisionMesh big(box_mesh({0.2, 0.2, 0.02}));
  Eigen::Isometry3d pa = Eigen::Isometry3d::Identity(), pb = Eigen::Isometry3d::Identity();
  pa.translation() << 0.01, -0.02, 0.005 + 5e-5;  // small box 50 um above the big one's top face (z = 0)
  pb.translation() << 0, 0, -0.01;
  const Proximity p = proximity(small, pa, big, pb);
  ASSERT_NEAR(p.distance, 5e-5, 1e-12);
  PatchSettings ps;
  ps.band = 2e-4;
  std::vector<Eigen::Vector3d> pts = contact_patch(small, pa, big, pb, p, Eigen::Vector3d(0, 0, -1), ps);
  ASSERT_EQ(pts.size(), 4u);
  for (const auto& x : pts) {
    EXPECT_NEAR(x.z(), 5e-5, 1e-12);
    EXPECT_NEAR(std::abs(x.x() - 0.01), 0.01, 1e-12);
    EXPECT_NEAR(std::abs(x.y() + 0.02), 0.02, 1e-12);
  }
  // A cylinder (axis y, r 0.03, 64 sides, a vertex row at its top) under a
  // box 0.1 long along y: the contact is the segment where they meet.
  Mesh cm = cylinder_mesh(0.03, 0.2, 64);
  const CollisionMesh cyl(cm);
  Eigen::Isometry3d pc = Eigen::Isometry3d::Identity();
  pc.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  const CollisionMesh bar(box_mesh({0.02, 0.1, 0.01}));
  double top = -1;
  for (int i = 0; i < cm.vertex_count(); ++i) top = std::max(top, (pc * Eigen::Vector3d(cm.vertices.row(i).transpose())).z());
  Eigen::Isometry3d pbar = Eigen::Isometry3d::Identity();
  pbar.translation() << 0, 0.01, top + 0.005 + 5e-5;
  const Proximity q = proximity(bar, pbar, cyl, pc);
  ASSERT_NEAR(q.distance, 5e-5, 1e-9);
  // (The neighbouring vertex rows are r (1 - cos(2 pi / 64)) = 0.14 mm lower:
  // outside a 0.1 mm band.)
  ps.band = 1e-4;
  pts = contact_patch(bar, pbar, cyl, pc, q, Eigen::Vector3d(0, 0, -1), ps);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_NEAR(std::abs(pts[0].y() - pts[1].y()), 0.1, 1e-9);  // the bar's whole length
  for (const auto& x : pts) EXPECT_NEAR(x.z(), top + 5e-5, 1e-9);
}

}  // namespace
}  // namespace eigenhand::geometry
